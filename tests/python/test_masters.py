"""The FMUs in two FMI masters of the Open Simulation Platform's family that nobody here wrote:
DNV's libcosim (``libcosimpy``) and ecos (``ecospy``). Each run is a child process
(``masters.py``, through ``systems.run_master``). For each FMU a mode selector (an Integer
parameter: neither master imports FMI Enumeration variables) is set through the master, and the
response must change as that mode says: the isolator takes its base motion from another model
through its inputs, the vehicle rolls on harmonic terrain, the strut's floating piston decouples with compressible oil.
The vehicle's harmonic terrain with its raised-cosine rise is checked against the closed form and
against fmpy bit for bit, and no run of a master leaves a temporary directory behind.
"""

from __future__ import annotations

import importlib.util
import math
import os
import pathlib
import shutil
import stat
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from conftest import fmu_path
from hydropneumatic_repro.fmu import Instance
from systems import child_tmpdir, finish, run_master, start

H = 0.005  # communication step, s
STEPS = 300  # 1.5 s


def ecos_binaries() -> pathlib.Path:
    spec = importlib.util.find_spec("ecospy")
    if spec is None or not spec.submodule_search_locations:
        pytest.fail("ecospy is not installed (tests/python/requirements.txt)")
    return pathlib.Path(list(spec.submodule_search_locations)[0]) / "binaries"


def has_libtbb() -> bool:
    out = subprocess.run(["ldconfig", "-p"], capture_output=True, text=True).stdout
    return "libtbb.so.12" in out


@pytest.fixture(scope="module")
def ecos_ready():
    """What ecos needs on a fresh machine: Debian's libtbb12 (its library links against it) and
    the run bit on its bundled executables (the wheel ships them without it)."""
    binaries = ecos_binaries()
    for name in ("ecos", "proxyfmu"):
        exe = binaries / name
        if exe.is_file() and not os.access(exe, os.X_OK):
            exe.chmod(exe.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    if not has_libtbb():
        if os.name == "posix" and os.geteuid() == 0 and shutil.which("apt-get"):
            env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
            install = ["apt-get", "install", "-y", "--no-install-recommends", "libtbb12"]
            if subprocess.run(install, env=env).returncode != 0:
                subprocess.run(["apt-get", "update"], env=env, check=True)
                subprocess.run(install, env=env, check=True)
        if not has_libtbb():
            pytest.fail("ecos needs the TBB runtime: install Debian's libtbb12 (apt-get install libtbb12)")


@pytest.fixture(params=["libcosim", "ecos"])
def master(request):
    if request.param == "ecos":
        request.getfixturevalue("ecos_ready")
    return request.param


def run(master: str, spec: dict, tmp_path: pathlib.Path) -> dict:
    spec = {"step": H, "steps": STEPS} | spec
    spec["models"] = {k: str(v) for k, v in spec["models"].items()}
    return run_master(master, spec, tmp_path)


def max_abs_diff(a, b) -> float:
    return max(abs(x - y) for x, y in zip(a, b, strict=True))


#: Samples between an output and the input it is connected to, as each master shows them after a
#: step: libcosim's observer reads the outputs before it passes them on; ecos passes them right
#: after the step, and an output with direct feedthrough (declared in ModelStructure) follows its
#: input without a step.
LAG = {"libcosim": 1, "ecos": 0}


def max_abs_diff_lagged(follower, leader, lag: int) -> float:
    return max_abs_diff(follower[lag:], leader[: len(leader) - lag])


@pytest.mark.parametrize("kind", [1, 4], ids=["input", "harmonic"])
def test_isolator_follows_a_base_motion_from_another_model(master, kind, tmp_path):
    """Two isolators: the driver on its default 0.05 m, 1 Hz harmonic base; the follower's base is
    the driver's mass (z_p, v_p, a_p -> z_o, v_o, a_o). With excitation.kind = input (1) the
    follower's applied base motion is the driver's mass motion as the master passes it (see
    LAG); with harmonic (4) it ignores its inputs and applies its own harmonic, the same as the
    driver's base."""
    iso = fmu_path("HydropneumaticIsolator")
    r = run(
        master,
        {
            "models": {"driver": iso, "follower": iso},
            "integers": {"follower::excitation.kind": kind},
            "connections": [
                [f"driver::{y}", f"follower::{u}"] for y, u in (("z_p", "z_o"), ("v_p", "v_o"), ("a_p", "a_o"))
            ],
            "observe": ["driver::z_p", "driver::z_base", "follower::z_base", "follower::v_base", "follower::z_p"],
        },
        tmp_path,
    )
    driver_zp, driver_base, base = r["driver::z_p"], r["driver::z_base"], r["follower::z_base"]
    assert max(abs(x) for x in driver_zp) > 0.02  # the driver's mass does move
    if kind == 1:
        assert max_abs_diff_lagged(base, driver_zp, LAG[master]) < 1e-12
        assert max_abs_diff(base, driver_base) > 1e-2
    else:
        assert max_abs_diff(base, driver_base) < 1e-12
        assert max_abs_diff_lagged(base, driver_zp, LAG[master]) > 1e-2
    # the follower's mass responds to the base it applies
    assert max(abs(x) for x in r["follower::z_p"]) > 1e-2


@pytest.mark.parametrize("kind", [3, 2], ids=["harmonic", "bump"])
def test_vehicle_rolls_on_the_terrain_its_mode_selects(master, kind, tmp_path):
    """terrain.kind = harmonic (3): every wheel's terrain is terrain.Y sin(2 pi terrain.f t) from
    t = 0 (the item's definition); on the default bump (2), 2.5 m ahead of wheel 1 at 4.17 m/s,
    the ground stays flat until the first wheel reaches it."""
    Y, f = 0.03, 1.5
    r = run(
        master,
        {
            "models": {"vehicle": fmu_path("TrackedVehicle")},
            "integers": {"vehicle::terrain.kind": kind},
            "reals": {"vehicle::terrain.Y": Y, "vehicle::terrain.f": f},
            "observe": ["vehicle::wheel[1].y_R", "vehicle::wheel[5].y_R", "vehicle::y_h", "vehicle::a_h"],
        },
        tmp_path,
    )
    expected = [Y * math.sin(2 * math.pi * f * t) for t in r["time"]]
    for wheel in (1, 5):
        y_R = r[f"vehicle::wheel[{wheel}].y_R"]
        if kind == 3:
            assert max_abs_diff(y_R, expected) < 1e-12
        else:
            assert all(y == 0.0 for y, t in zip(y_R, r["time"]) if t < 0.4)
            assert max_abs_diff(y_R, expected) > 0.01
    if kind == 3:
        assert max(abs(a) for a in r["vehicle::a_h"]) > 0.1  # the hull feels it


def communication_points(master: str, steps: int) -> list[tuple[float, float]]:
    """The (t_k, h_k) of each fmi2DoStep as the master computes them: libcosim counts time in
    integer nanoseconds and passes t_k = n_k / 1e9 and h_k = t_(k+1) - t_k (libcosim's
    ``to_double_time_point`` and ``to_double_duration``); ecos adds the step to a double,
    t_(k+1) = t_k + h."""
    if master == "libcosim":
        ns = round(H * 1e9)
        t = [k * ns / 1e9 for k in range(steps + 1)]
    else:
        t = [0.0]
        for _ in range(steps):
            t.append(t[-1] + H)
    return [(t[k], t[k + 1] - t[k] if master == "libcosim" else H) for k in range(steps)]


def raised_cosine_harmonic(Y: float, f: float, t_ramp: float, t: np.ndarray) -> np.ndarray:
    """y_R = Y w(t) sin(2 pi f t) with the envelope w = (1 - cos(pi t / t_ramp)) / 2 for
    t < t_ramp, 1 after (the model description's terrain.t_ramp, docs/vehicle-model.md; N19: in
    phase at all wheels, so no delay between them), from rest at t = 0."""
    w = np.where(t < t_ramp, 0.5 * (1.0 - np.cos(np.pi * np.minimum(t, t_ramp) / t_ramp)), 1.0)
    return Y * w * np.sin(2.0 * np.pi * f * t)


def test_vehicle_harmonic_terrain_rises_over_t_ramp_as_the_closed_form_and_as_in_fmpy(master, tmp_path):
    """terrain.kind = harmonic (3) with the raised-cosine rise terrain.t_ramp, all set through the
    master: every wheel's terrain output follows Y w(t) sin(2 pi f t) at the time the FMU reaches
    (t_k + h_k), in phase at all wheels, to 8 units in the last place of Y; and the whole
    response equals fmpy's (the package's fmpy host) bit for bit when fmpy steps at the master's
    communication points. Those are not k h: of the 300, libcosim's differ from k h at 35 and
    ecos's at 287 in the last bits, and stepping fmpy at k h instead changes the outputs by up to
    1e-16 m (libcosim) and 2e-15 m (ecos)."""
    Y, f, t_ramp = 0.03, 1.5, 0.8
    wheels = [f"wheel[{i}].y_R" for i in range(1, 6)]
    hull = ["y_h", "v_h", "a_h", "phi_h", "omega_h"] + [f"wheel[{i}].y" for i in range(1, 6)]
    params = {"terrain.Y": Y, "terrain.f": f, "terrain.t_ramp": t_ramp}
    r = run(
        master,
        {
            "models": {"vehicle": fmu_path("TrackedVehicle")},
            "integers": {"vehicle::terrain.kind": 3},
            "reals": {f"vehicle::{k}": v for k, v in params.items()},
            "observe": [f"vehicle::{n}" for n in wheels + hull],
        },
        tmp_path,
    )
    points = communication_points(master, STEPS)
    t_fmu = np.array([t + h for t, h in points])  # where the FMU's step ends: t_k + h_k
    # the master reports that time: ecos its own double, libcosim as nanoseconds (x 1e-9 here)
    if master == "ecos":
        assert r["time"] == t_fmu.tolist()
    assert np.max(np.abs(np.array(r["time"]) - t_fmu)) < 1e-15
    expected = raised_cosine_harmonic(Y, f, t_ramp, t_fmu)
    for name in wheels:
        # 8 units in the last place of Y (2.8e-17 m): the two evaluations round differently
        assert np.max(np.abs(np.array(r[f"vehicle::{name}"]) - expected)) < 8 * np.spacing(Y), name
    # The envelope does shape the run: over its first tenth the terrain stays within w(0.08 s)
    # = 2.4 % of Y, where the plain sine reaches 68 % of it; after t_ramp it is the plain sine.
    y_1 = np.array(r["vehicle::wheel[1].y_R"])
    early, late = t_fmu <= 0.1 * t_ramp, t_fmu >= t_ramp
    assert np.max(np.abs(y_1[early])) < 0.025 * Y
    assert np.max(np.abs(Y * np.sin(2 * np.pi * f * t_fmu[early]))) > 0.6 * Y
    assert np.max(np.abs(y_1[late] - Y * np.sin(2 * np.pi * f * t_fmu[late]))) < 8 * np.spacing(Y)
    assert np.max(np.abs(y_1[late])) > 0.99 * Y
    assert max(abs(a) for a in r["vehicle::a_h"]) > 0.1  # the hull feels it

    inst = Instance(fmu_path("TrackedVehicle"), "vehicle")
    try:
        inst.start({"terrain.kind": 3} | params)
        host = {n: [] for n in wheels + hull}
        for t, h in points:
            inst.step(t, h)
            for n, v in inst.get(wheels + hull).items():
                host[n].append(v)
    finally:
        inst.free()
    for n in wheels + hull:
        got, want = np.array(r[f"vehicle::{n}"]), np.array(host[n])
        assert got.tobytes() == want.tobytes(), (n, np.max(np.abs(got - want)))


@pytest.mark.parametrize("fluid", [1, 2], ids=["incompressible", "compressible"])
def test_strut_floating_piston_follows_its_fluid_model(master, fluid, tmp_path):
    """The strut driven by the motion of an isolator's strut (s, v). strut.fluid = incompressible
    (1): the floating piston moves with the main piston, z_fp = alpha s (constraint 2.25, alpha = 1
    by default); compressible (2): the oil column is a spring and z_fp lags s."""
    r = run(
        master,
        {
            "models": {"rig": fmu_path("HydropneumaticIsolator"), "strut": fmu_path("HydropneumaticStrut")},
            "integers": {"strut::strut.fluid": fluid},
            "connections": [["rig::strut.s", "strut::s"], ["rig::strut.v", "strut::v"]],
            "observe": ["strut::strut.s", "strut::strut.z_fp", "rig::strut.s"],
        },
        tmp_path,
    )
    s, z_fp = r["strut::strut.s"], r["strut::strut.z_fp"]
    assert max(abs(x) for x in s) > 0.01
    assert max_abs_diff_lagged(s, r["rig::strut.s"], LAG[master]) < 1e-12  # its input is the rig's motion
    if fluid == 1:
        assert max_abs_diff(z_fp, s) < 1e-15
    else:
        assert max_abs_diff(z_fp, s) > 1e-6


def test_vehicle_reads_a_measured_profile_named_by_a_string_parameter(master, tmp_path):
    """terrain.kind = table (5) with terrain.file, a String parameter set through the master: a
    table of the thesis bump (the semicircle of radius 0.2032 m, 2.5 m ahead of wheel 1) gives
    wheel 1 the circle itself, within the table's chord error, as the vehicle travels at its
    default 4.17 m/s."""
    r_b, x_o, n, v_x = 0.2032, 2.5, 2000, 4.17
    th = np.pi * (1 - np.arange(n + 1) / n)
    x = np.concatenate([[-5.0], x_o + r_b * np.cos(th), [20.0]])
    y = np.concatenate([[0.0], np.maximum(r_b * np.sin(th), 0.0), [0.0]])
    table = tmp_path / "bump.csv"
    np.savetxt(table, np.column_stack([x, y]), header="distance m, elevation m")
    chord = r_b * (1 - np.cos(np.pi / n / 2))
    r = run(
        master,
        {
            "steps": 120,
            "models": {"vehicle": fmu_path("TrackedVehicle")},
            "integers": {"vehicle::terrain.kind": 5},
            "strings": {"vehicle::terrain.file": str(table)},
            "observe": ["vehicle::wheel[1].y_R", "vehicle::y_h"],
        },
        tmp_path,
    )
    t = np.array(r["time"])
    y_r = np.array(r["vehicle::wheel[1].y_R"])
    # The table's linear interpolation (terrain.interpolation's default), here numpy's ...
    assert np.max(np.abs(y_r - np.interp(v_x * t, x, y))) < 1e-12
    # ... and the circle itself, within the chords' sag (radially r_b (1 - cos(pi / 4n)); steeper
    # near the bump's edges when measured vertically).
    circle = np.sqrt(np.maximum(r_b**2 - (v_x * t - x_o) ** 2, 0.0))
    assert np.max(np.abs(y_r - circle)) < 10 * chord
    assert max(circle) > 0.9 * r_b  # the run crosses the bump's top
    assert max(abs(z) for z in r["vehicle::y_h"]) > 1e-3  # and the hull feels it


def test_road_profile_fmu_drives_the_vehicle(master, tmp_path):
    """RoadProfile (ISO 8608 class D random terrain by default) feeds the vehicle's terrain inputs
    (terrain.kind = input): each wheel applies the profile point it is connected to, one
    communication step later (the vehicle holds its inputs over a step and its wheel[i].y_R
    output is the input applied), the points trail each other by the wheel spacing, and the hull
    responds."""
    v_x = 4.17
    r = run(
        master,
        {
            "steps": 200,
            "models": {"road": fmu_path("RoadProfile"), "vehicle": fmu_path("TrackedVehicle")},
            "integers": {"vehicle::terrain.kind": 1},
            "reals": {"road::v_x": v_x, "vehicle::v_x": v_x},
            "connections": [[f"road::y_R[{i}]", f"vehicle::y_R[{i}]"] for i in range(1, 6)],
            "observe": [f"road::y_R[{i}]" for i in (1, 5)]
            + [f"vehicle::wheel[{i}].y_R" for i in (1, 5)]
            + ["vehicle::y_h"],
        },
        tmp_path,
    )
    for i in (1, 5):
        road, wheel = r[f"road::y_R[{i}]"], r[f"vehicle::wheel[{i}].y_R"]
        assert max(abs(z) for z in road) > 1e-3  # a rough road
        assert max_abs_diff_lagged(wheel, road, 1) < 1e-15
    assert max(abs(z) for z in r["vehicle::y_h"]) > 1e-4


@pytest.mark.parametrize("mode", [1, 2], ids=["throttle_input", "speed_control"])
def test_driveline_drives_as_its_mode_selects(master, mode, tmp_path):
    """Driveline from rest. mode = throttle_input (1) with the default throttle_command 0: no
    traction, and at rest the rolling resistance is zero (it saturates with v/v_eps), so the
    vehicle stays exactly at rest. mode = speed_control (2, the default): the schedule's ramp
    v_ref = min(a_ref t, v_target) (1 m/s2 up to 6.94 m/s) is followed by the PI controller."""
    r = run(
        master,
        {
            "steps": 600,
            "models": {"driveline": fmu_path("Driveline")},
            "integers": {"driveline::mode": mode},
            "observe": ["driveline::v_x", "driveline::x", "driveline::v_ref"],
        },
        tmp_path,
    )
    t = np.array(r["time"])
    v_x, v_ref = np.array(r["driveline::v_x"]), np.array(r["driveline::v_ref"])
    if mode == 1:
        assert np.all(v_x == 0.0) and np.all(np.array(r["driveline::x"]) == 0.0)
    else:
        assert np.max(np.abs(v_ref - np.minimum(t, 6.94))) < 1e-12
        # The vehicle accelerates all along and, 3 s in, is within 10 % of the ramp.
        assert np.all(np.diff(v_x) > 0) and v_x[-1] > 0.9 * v_ref[-1]


def test_road_profile_gives_the_terrain_its_kind_selects(master, tmp_path):
    """RoadProfile's terrain.kind = harmonic (3): every contact point sees terrain.Y
    sin(2 pi terrain.f t) from t = 0, in phase (the item's definition)."""
    Y, f = 0.03, 1.5
    r = run(
        master,
        {
            "models": {"road": fmu_path("RoadProfile")},
            "integers": {"road::terrain.kind": 3},
            "reals": {"road::terrain.Y": Y, "road::terrain.f": f},
            "observe": [f"road::y_R[{i}]" for i in (1, 3, 5)],
        },
        tmp_path,
    )
    expected = [Y * math.sin(2 * math.pi * f * t) for t in r["time"]]
    for i in (1, 3, 5):
        assert max_abs_diff(r[f"road::y_R[{i}]"], expected) < 1e-12


def start_values(fmu: pathlib.Path) -> dict[str, float]:
    """The Real parameters' start values of a packaged model description."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return {
        v.get("name"): float(r.get("start"))
        for v in root.iter("ScalarVariable")
        if (r := v.find("Real")) is not None and r.get("start") is not None
    }


@pytest.mark.parametrize("side", [-1, 1], ids=["below", "beyond"])
def test_strut_validity_flag_reads_back_through_the_master(master, side, tmp_path):
    """The Boolean validity output strut.chamber_1_can_empty (VR 520) through the master: with the
    compressible fluid (strut.fluid = 2) it is true exactly when the compression stop lies beyond
    chamber I's static volume, A_p d_1 >= V_1 (eq. 2.18, note N4). The threshold d_1 = V_1/A_p is
    computed here from the model description's start values, and d_1 set 1e-9 below or beyond it;
    chamber II's flag (A_p d_2 >= V_2, d_2 at its start value) stays false. A condition of the
    parameters: the same after every step."""
    fmu = fmu_path("HydropneumaticStrut")
    p = start_values(fmu)
    d_1 = p["strut.V_1"] / p["strut.A_p"] * (1 + side * 1e-9)
    assert p["strut.A_p"] * p["strut.d_2"] < p["strut.V_2"]  # chamber II's condition does not hold
    flags = ["strut::strut.chamber_1_can_empty", "strut::strut.chamber_2_can_empty"]
    r = run(
        master,
        {
            "steps": 20,
            "models": {"strut": fmu},
            "integers": {"strut::strut.fluid": 2},
            "reals": {"strut::strut.d_1": d_1},
            "observe": ["strut::strut.s"],
            "observe_booleans": flags,
        },
        tmp_path,
    )
    assert r[flags[0]] == [side > 0] * 20
    assert r[flags[1]] == [False] * 20


@pytest.mark.parametrize(
    "engine,system",
    [("libcosim", "ssp"), ("ecos", "ssp"), ("fmpy", "ssp"), ("libcosim", "fmus"), ("ecos", "fmus")],
)
def test_a_master_run_leaves_no_temporary_directory_behind(engine, system, tmp_path, request):
    """A run of StrutIsolator (the SSP file, or its two FMUs coupled by the spec) in a child
    process whose TMPDIR is a fresh directory: the master unpacks into the run's own directory
    there (ecos's SSP folder ecos_ssp_<uuid>, which ecos itself never removes, is among what the
    run left), and after the run nothing is left, of any master."""
    if engine == "ecos":
        request.getfixturevalue("ecos_ready")
    spec: dict = {"step": H, "steps": 20, "observe": ["mass.z_p"], "list_temporary": True}
    if system == "ssp":
        spec["ssp"] = str(fmu_path("HydropneumaticStrut").with_name("StrutIsolator.ssp"))
    else:
        spec["models"] = {"strut": str(fmu_path("HydropneumaticStrut")), "mass": str(fmu_path("SprungMass"))}
        spec["reals"] = {"strut::F_static": 500.0 * 9.81, "mass::M": 500.0}  # the SSD's bindings
        spec["connections"] = [[f"mass::{y}", f"strut::{y}"] for y in ("s", "v", "a")]
        spec["connections"] += [["strut::strut.F", "mass::F"]]
    r = finish(engine, start(engine, spec, tmp_path))
    assert max(abs(z) for z in r["mass.z_p"]) > 0  # the system ran
    if (engine, system) == ("ecos", "ssp"):
        assert any(name.startswith("ecos_ssp_") for name in r["temporary"]), r["temporary"]
    assert list(child_tmpdir(engine, tmp_path).iterdir()) == []
