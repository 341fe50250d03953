"""The reproduction package driving the packaged isolator FMU: against an independent SciPy model,
instance reuse, parallel sweeps, the result cache and the steady-state criterion."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from hydropneumatic_repro import fmu as F
from hydropneumatic_repro import isolator
from hydropneumatic_repro.parallel import Cache
from hydropneumatic_repro.reference import ReferenceIsolator


@pytest.fixture(scope="module")
def iso_path():
    p = isolator.isolator_fmu()
    if not pathlib.Path(p).is_file():
        pytest.fail(f"{p} is missing: run `cargo xtask dist` first")
    return p


@pytest.mark.parametrize("spring", ["hydropneumatic", "linear"])
@pytest.mark.parametrize("kind,Z", [("step", -0.10), ("pulse", 0.10)])
def test_fmu_shock_matches_the_independent_scipy_model(iso_path, spring, kind, Z):
    r = isolator.run_shock(kind, Z, spring=spring, t_end=3.0, h=1e-3, fmu=iso_path)
    z_ref, _, _ = ReferenceIsolator(spring=spring).simulate(kind, Z, r.t)
    err = np.max(np.abs(r.z_p - z_ref)) / abs(Z)
    assert err < 1e-3, f"{spring} {kind}: largest |z_p - z_ref| = {err:.2e} |Z|"


def test_fmu_harmonic_matches_the_independent_scipy_model(iso_path):
    res = isolator.run_harmonic(1.0, history=True, max_periods=5, min_periods=5, fmu=iso_path)
    z_ref, _, a_ref = ReferenceIsolator().simulate("harmonic", 0.05, res.t, f=1.0)
    assert np.max(np.abs(res.z_p - z_ref)) < 1e-3 * 0.05
    assert np.max(np.abs(res.a_p - a_ref)) < 1e-3 * np.max(np.abs(a_ref))


def test_a_reset_instance_repeats_a_run_bit_for_bit(iso_path):
    inst = F.Instance(iso_path)
    runs = []
    for _ in range(2):
        inst.start({"excitation.kind": "rounded_step", "excitation.Z": -0.1})
        runs.append(inst.run(1.0, 1e-3, ["z_p", "a_p"])[1])
    inst.free()
    assert np.array_equal(runs[0], runs[1])


def test_enumeration_items_are_set_by_name(iso_path):
    inst = F.Instance(iso_path)
    inst.start({"spring": "linear", "strut.fluid": "compressible"})
    got = inst.fmu.getInteger([inst.model.var("spring").vr, inst.model.var("strut.fluid").vr])
    inst.free()
    assert got == [2, 2]
    with pytest.raises(ValueError, match="not one of"):
        F.load(iso_path).encode("spring", "leaf")


def test_harmonic_run_stops_at_the_n10_steady_state(iso_path):
    r = isolator.run_harmonic(1.0, fmu=iso_path)
    assert r.converged and r.change < 2e-5
    assert 3 <= r.periods < 400
    # one more period changes nothing beyond the criterion
    longer = isolator.run_harmonic(1.0, min_periods=r.periods + 1, max_periods=r.periods + 1, fmu=iso_path)
    assert abs(longer.DTR_expansion - r.DTR_expansion) < 2e-5 * max(1, r.DTR_expansion)


def test_parallel_sweep_equals_serial_sweep(iso_path):
    freqs = [0.5, 1.0, 3.0]
    a = isolator.frequency_sweep(freqs, fmu=iso_path, n_jobs=2, progress=False)
    b = isolator.frequency_sweep(freqs, fmu=iso_path, n_jobs=1, progress=False)
    assert list(a["f"]) == freqs
    np.testing.assert_array_equal(a["DTR_expansion"].to_numpy(), b["DTR_expansion"].to_numpy())


def test_cached_sweep_reruns_from_disk(iso_path, tmp_path):
    freqs = [0.7, 2.0]
    cache = Cache(tmp_path / "cache")
    first = isolator.frequency_sweep(freqs, fmu=iso_path, cache=cache, progress=False)
    assert cache.misses == 2 and cache.hits == 0
    second = isolator.frequency_sweep(freqs, fmu=iso_path, cache=cache, progress=False)
    assert cache.hits == 2
    assert first.equals(second)
    other = isolator.frequency_sweep(freqs, Z=0.04, fmu=iso_path, cache=cache, progress=False)
    assert cache.misses == 4  # another scenario is another key
    assert not np.allclose(other["DTR_expansion"], first["DTR_expansion"])


def test_cache_key_names_the_fmu_guid_and_binary(iso_path, tmp_path):
    m = F.load(iso_path)
    assert m.cache_key().startswith(m.guid)
    c = Cache(tmp_path)
    k1 = c.key(isolator.harmonic_task, m.cache_key(), {"f": 1.0})
    k2 = c.key(isolator.harmonic_task, m.guid + ":0000", {"f": 1.0})
    assert k1 != k2


LOGGER_ISOLATION = r"""
import gc
from fmpy import simulate_fmu
from hydropneumatic_repro import fmu as F
from hydropneumatic_repro.fmu import SimulationError

def provoke(inst):
    inst.start()
    try:
        inst.set({{"strut.A_p": float("nan")}})
    except SimulationError:
        return
    raise AssertionError("a NaN parameter was accepted")

a = F.Instance({path!r}, name="a")
b = F.Instance({path!r}, name="b")
provoke(a)
assert any("strut.A_p" in m for m in a.messages), a.messages
assert not any("strut.A_p" in m for m in b.messages), ("routed to the other instance", b.messages)
# A freed instance's logger must never be called again: b's logger is the last one created.
b.free()
del b
gc.collect()
provoke(a)
assert any("strut.A_p" in m for m in a.messages), a.messages
# fmpy's own default logger keeps working after our instances have come and gone.
del a
gc.collect()
r = simulate_fmu({path!r}, stop_time=0.5, output_interval=1e-3, output=["z_p"])
assert len(r) == 501
print("ok")
"""


def test_each_instance_gets_its_own_messages_and_a_freed_one_is_never_called(iso_path):
    # In a child process: the failure this guards against is a segfault of the whole process
    # (a dangling logger pointer), which must fail this test, not end the suite.
    import subprocess

    script = LOGGER_ISOLATION.format(path=str(iso_path))
    child = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert child.returncode == 0 and child.stdout.strip() == "ok", child.stdout + child.stderr


def test_escaped_percent_signs_arrive_as_written(iso_path):
    inst = F.Instance(iso_path)
    inst.log(None, b"repro", 1, b"logStatusWarning", b"gas volume below 5%% of static")
    inst.free()
    assert inst.messages == ["[Warning] logStatusWarning: gas volume below 5% of static"]


RUN_IN_CHILD = """
import multiprocessing, os, sys, tempfile
from hydropneumatic_repro import fmu


def run(path):
    inst = fmu.Instance(path)
    inst.start()
    inst.step(0.0, 1e-3)
    # while the FMU is loaded, its extracted copy is in the temporary directory
    print("during:", sorted(os.listdir(tempfile.gettempdir())), flush=True)


if __name__ == "__main__":
    if sys.argv[2] == "spawned":
        p = multiprocessing.get_context("spawn").Process(target=run, args=(sys.argv[1],))
        p.start()
        p.join()
        sys.exit(p.exitcode)
    run(sys.argv[1])
"""


@pytest.mark.parametrize("how", ["main", "spawned"])
def test_a_process_that_runs_an_fmu_leaves_no_extracted_copy_behind(iso_path, tmp_path, how):
    """A Python process that runs the FMU through the package (``main``), or a multiprocessing
    child that does (``spawned``, as a Dask LocalCluster's workers do), deletes the FMU's
    extracted copy when it exits: the temporary directory it ran with is empty after."""
    script, tmp = tmp_path / "child.py", tmp_path / "tmp"
    script.write_text(RUN_IN_CHILD)
    tmp.mkdir()
    p = subprocess.run(
        [sys.executable, str(script), str(iso_path), how],
        env=dict(os.environ, TMPDIR=str(tmp)),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    assert "during: ['tmp" in p.stdout, p.stdout  # fmpy extracted it there
    assert list(tmp.iterdir()) == []
