"""The README's "Using the FMUs in a system" snippets, run as a user would: each in its own Python
process from a directory holding ``StrutIsolator.ssp``. Each prints the peak |z_p| of 3 s of the
default 1 Hz harmonic at a 1 ms step, which must be the monolithic isolator's within 0.3 %
(the convergence study of ``test_cosimulation.py`` puts the shipped system's error at 0.06 % in
every engine at that step). System (b)'s and (c)'s snippets are checked below against the
vehicle FMU alone."""

from __future__ import annotations

import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest
from conftest import fmu_path, ssp_path
from fmpy import simulate_fmu

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"
PACKAGE = pathlib.Path(__file__).resolve().parents[2] / "python"


def snippet(system: str, engine: str) -> str:
    m = re.search(rf"<!-- system-{system}: {engine} -->\n```python\n(.*?)```", README.read_text(), re.DOTALL)
    assert m, f"README has no system ({system}) snippet for {engine}"
    return m.group(1)


def run_snippet(system: str, engine: str, ssp: str, tmp_path: pathlib.Path, request) -> str:
    """Run the README's snippet of ``system`` for ``engine`` in its own Python, from a directory
    holding ``ssp`` as the user would; its standard output."""
    if engine == "ecos":
        request.getfixturevalue("ecos_ready")
    (tmp_path / f"{ssp}.ssp").symlink_to(ssp_path(ssp))
    # The snippets run as a user's would, so ecos leaves its SSP folder in the temporary
    # directory (README): here one under pytest's, not the system's.
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    env = dict(
        os.environ,
        PYTHONPATH=os.pathsep.join([str(PACKAGE), os.environ.get("PYTHONPATH", "")]),
        TMPDIR=str(tmp),
    )
    p = subprocess.run(
        [sys.executable, "-c", snippet(system, engine)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
    )
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    return p.stdout


@pytest.fixture(scope="module")
def isolator_peak() -> float:
    r = simulate_fmu(str(fmu_path("HydropneumaticIsolator")), stop_time=3.0, output_interval=1e-3, output=["z_p"])
    return float(np.max(np.abs(r["z_p"])))


from test_masters import ecos_ready  # noqa: E402,F401  (the fixture that readies ecos)


@pytest.mark.parametrize("engine", ["libcosim", "ecos", "fmpy"])
def test_readme_snippet_runs_system_a(engine, tmp_path, isolator_peak, request):
    out = run_snippet("a", engine, "StrutIsolator", tmp_path, request)
    m = re.search(r"peak z_p = ([0-9.]+) m", out)
    assert m, out[-2000:]
    assert abs(float(m.group(1)) - isolator_peak) < 3e-3 * isolator_peak, (m.group(1), isolator_peak)


@pytest.mark.parametrize("engine", ["libcosim", "ecos", "fmpy"])
def test_readme_snippet_runs_system_c(engine, tmp_path, request):
    # Passive is the vehicle FMU alone (u = 1); skyhook lowers the hull's bounce acceleration
    # (docs/cosimulation.md: -18 % on this bump, asserted there in all three engines).
    out = run_snippet("c", engine, "SkyhookVehicle", tmp_path, request)
    got = dict(re.findall(r"mode (\d): a_h rms = ([0-9.]+) m/s2", out))
    assert set(got) == {"1", "2"}, out[-2000:]
    passive = simulate_fmu(
        str(fmu_path("TrackedVehicle")),
        stop_time=4.0,
        output_interval=1e-3,
        start_values={f"station[{i}].kind": k for i, k in zip(range(1, 6), (3, 1, 1, 1, 3))} | {"terrain.r_B": 0.3048},
        output=["a_h"],
    )["a_h"][1:]
    assert float(got["1"]) == pytest.approx(float(np.sqrt(np.mean(passive**2))), rel=1e-3)
    assert float(got["2"]) < 0.9 * float(got["1"])


@pytest.fixture(scope="module")
def constant_speed_peak() -> float:
    """The same hydropneumatic vehicle alone at the constant 6.94 m/s over the same bump (placed
    2.5 m ahead, the thesis's set-up): the independent reference of system (b)'s hull bounce."""
    r = simulate_fmu(
        str(fmu_path("TrackedVehicle")),
        stop_time=5.0,
        output_interval=1e-3,
        start_values={f"station[{i}].kind": k for i, k in zip(range(1, 6), (3, 1, 1, 1, 3))}
        | {"terrain.r_B": 0.3048, "terrain.x_o": 2.5, "v_x": 6.94},
        output=["y_h"],
    )
    return float(np.max(np.abs(r["y_h"])))


@pytest.mark.parametrize("engine", ["libcosim", "ecos", "fmpy"])
def test_readme_snippet_runs_system_b(engine, tmp_path, constant_speed_peak, request):
    # The driveline's PI controller has settled on its setpoint, the thesis's bump speed, before
    # the bump; the hull's bounce over the bump is then the constant-speed vehicle's.
    out = run_snippet("b", engine, "DrivelineVehicle", tmp_path, request)
    speed = re.search(r"speed at the bump = ([0-9.]+) m/s", out)
    peak = re.search(r"peak y_h = ([0-9.]+) m", out)
    assert speed and peak, out[-2000:]
    assert float(speed.group(1)) == pytest.approx(6.94, abs=1e-3)
    assert float(peak.group(1)) == pytest.approx(constant_speed_peak, rel=1e-3)
