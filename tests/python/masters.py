"""Run one co-simulation in an FMI master, as a user of that master would: DNV's libcosim (PyPI
``libcosimpy``) and ecos (PyPI ``ecospy``), which nobody here wrote, either on FMUs coupled by
the spec or on an SSP system they load themselves; and, for SSP systems, fmpy (it reads the SSD
with ``fmpy.ssp.ssd`` and the package's fixed-step master on fmpy's FMU API runs it,
``hydropneumatic_repro.ssp``: fmpy's own ``simulate_ssp`` starts every connection at 0 and ignores
the SSD's parameter bindings).

The tests start it in a child process (``systems.run_master``; a master's native library stays
out of pytest's process, and a crash there fails one test, not the session):

    python masters.py {libcosim|ecos|fmpy} SPEC.json RESULT.json

SPEC: ``{"step": h [s], "steps": n, "integers": {"inst::var": v}, "reals": {"inst::var": v},
"strings": {"inst::var": text}, "observe": ["inst::var"], "observe_booleans": ["inst::var"]}``
(Real and Boolean outputs read after each step; the Booleans optional) with either ``"models": {instance:
fmu_path}`` and ``"connections": [["inst::out", "inst::in"], ...]`` (libcosim, ecos) or
``"ssp": path`` (every master). A key is the instance name, ``::`` (or the first dot) and the
variable name. fmpy only: ``derivatives`` passes first-order input derivatives, ``iterations``
transfers that many more times at each communication point.
Result: ``{"time": [...], "inst::var": [...], ...}`` (keys as given), one sample after each
step. A SPEC of the form ``{"runs": [spec, ...]}`` runs each in turn (one process start per
master) and gives ``{"runs": [result, ...]}``, a failed run as ``{"error": message}``.

Each run gets a temporary directory of its own as ``TMPDIR``, removed after it (see
:func:`private_tmpdir`): ecos (ecospy 0.7.2) unpacks an SSP file into
``$TMPDIR/ecos_ssp_<uuid>`` and leaves it there, even after ``ecos_simulation_destroy``.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import sys
import tempfile
from collections.abc import Iterator


def split(key: str) -> tuple[str, str]:
    instance, sep, variable = key.partition("::")
    if not sep:
        instance, _, variable = key.partition(".")
    return instance, variable


@contextlib.contextmanager
def private_tmpdir() -> Iterator[str]:
    """A fresh directory (under the process's temporary directory) made ``TMPDIR`` for the
    duration, then removed with what the master left in it. ecos and libcosim find their
    temporary directory through ``temp_directory_path`` (``std::filesystem``'s, and boost's in
    libcosim: ``TMPDIR`` first), read when they unpack: ecos its ``ecos_ssp_<uuid>`` (the SSP file, never removed) and
    ``ecos_<model>_<uuid>`` (each FMU, removed when the simulation is freed), libcosim its
    ``libcosim_<uuid>`` (removed when the execution is freed)."""
    d = tempfile.mkdtemp(prefix="master-run-")
    old = os.environ.get("TMPDIR")
    os.environ["TMPDIR"] = d
    try:
        yield d
    finally:
        if old is None:
            del os.environ["TMPDIR"]
        else:
            os.environ["TMPDIR"] = old
        shutil.rmtree(d, ignore_errors=True)


def run_libcosim(spec: dict) -> dict:
    from libcosimpy._internal import get_last_error_message
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    # libcosim counts time in integer nanoseconds.
    step = round(spec["step"] * 1e9)
    index = {}
    if "ssp" in spec:
        ex = CosimExecution.from_ssp_file(spec["ssp"], step_size=step)
    else:
        ex = CosimExecution.from_step_size(step_size=step)
        for name, path in spec["models"].items():
            index[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=name))
    refs = {}

    def ref(key: str, expected: CosimVariableType) -> tuple[int, int]:
        inst, var = split(key)
        if inst not in refs:
            if inst not in index:
                index[inst] = ex.slave_index_from_instance_name(inst)
            refs[inst] = {
                v.name.decode(): (v.reference, CosimVariableType(v.type)) for v in ex.slave_variables(index[inst])
            }
        if var not in refs[inst]:
            raise KeyError(f"libcosim does not offer variable {var!r} of {inst} (ignored by its FMI import?)")
        vr, ty = refs[inst][var]
        if ty != expected:
            raise TypeError(f"libcosim sees {key} as {ty}, not {expected}")
        return index[inst], vr

    setters = (
        ("integers", CosimVariableType.INTEGER, ex.integer_initial_value, int),
        ("reals", CosimVariableType.REAL, ex.real_initial_value, float),
        ("strings", CosimVariableType.STRING, ex.string_initial_value, str),
    )
    for group, ty, set_initial, convert in setters:
        for key, value in spec.get(group, {}).items():
            assert set_initial(*ref(key, ty), convert(value)), (key, get_last_error_message())
    for src, dst in spec.get("connections", []):
        # returns the C status: 0 on success
        status = ex.connect_real_variables(*ref(src, CosimVariableType.REAL), *ref(dst, CosimVariableType.REAL))
        assert status == 0, (src, dst, get_last_error_message())
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    watched = [(key, *ref(key, CosimVariableType.REAL)) for key in spec["observe"]]
    flags = [(key, *ref(key, CosimVariableType.BOOLEAN)) for key in spec.get("observe_booleans", [])]
    out: dict = {"time": []} | {key: [] for key in spec["observe"] + spec.get("observe_booleans", [])}
    for _ in range(spec["steps"]):
        assert ex.step(), f"libcosim step failed: {get_last_error_message()}"
        out["time"].append(ex.status().current_time * 1e-9)
        for key, slave, vr in watched:
            out[key].append(observer.last_real_values(slave, [vr])[0])
        for key, slave, vr in flags:
            out[key].append(bool(observer.last_boolean_values(slave, [vr])[0]))
    return out


def run_ecos(spec: dict) -> dict:
    from ecospy import EcosSimulation, EcosSimulationStructure

    def ident(key: str) -> str:
        return "::".join(split(key))

    params = {ident(k): int(v) for k, v in spec.get("integers", {}).items()}
    params |= {ident(k): float(v) for k, v in spec.get("reals", {}).items()}
    params |= {ident(k): str(v) for k, v in spec.get("strings", {}).items()}
    with contextlib.ExitStack() as stack:
        # freed (ecos_simulation_destroy) on the way out, failed runs too: the FMUs' folders go
        if "ssp" in spec:
            sim = stack.enter_context(EcosSimulation(step_size=spec["step"], ssp_path=spec["ssp"]))
            setters = {int: sim.set_integer, float: sim.set_real, str: sim.set_string}
            for key, value in params.items():
                setters[type(value)](key, value)
            # ecos applies the SSD's parameter sets of the name given here (xtask names them all
            # so), over the values set before.
            sim.init(parameter_set="default")
        else:
            structure = stack.enter_context(EcosSimulationStructure())
            for name, path in spec["models"].items():
                structure.add_model(name, path)
            for src, dst in spec.get("connections", []):
                structure.make_real_connection(ident(src), ident(dst))
            structure.add_parameter_set("spec", params)
            sim = stack.enter_context(EcosSimulation(structure=structure, step_size=spec["step"]))
            sim.init(parameter_set="spec")
        out: dict = {"time": []} | {key: [] for key in spec["observe"] + spec.get("observe_booleans", [])}
        for _ in range(spec["steps"]):
            sim.step()
            out["time"].append(sim.get_time())
            for key in spec["observe"]:
                out[key].append(sim.get_real(ident(key)))
            for key in spec.get("observe_booleans", []):
                out[key].append(bool(sim.get_bool(ident(key))))
        sim.terminate()
    return out


def run_fmpy(spec: dict) -> dict:
    from hydropneumatic_repro.ssp import run_ssp

    return run_ssp(spec)


def isolated(run, spec: dict) -> dict:
    """``run(spec)`` in a :func:`private_tmpdir`, removed after the run; with ``"list_temporary":
    true`` in the spec the result names what the run left there (``"temporary"``)."""
    with private_tmpdir() as d:
        result = run(spec)
        if spec.get("list_temporary"):
            result["temporary"] = sorted(os.listdir(d))
        return result


def attempt(run, spec: dict) -> dict:
    """One run of a list: a run the FMUs refuse (a diverging coupling drives an input out of its
    range) is reported as ``{"error": message}`` and the others go on."""
    try:
        return isolated(run, spec)
    except Exception as e:  # noqa: BLE001 (the master's own error types differ)
        return {"error": f"{type(e).__name__}: {e}"}


if __name__ == "__main__":
    master, spec_path, result_path = sys.argv[1:4]
    with open(spec_path) as f:
        spec = json.load(f)
    run = {"libcosim": run_libcosim, "ecos": run_ecos, "fmpy": run_fmpy}[master]
    result = {"runs": [attempt(run, r) for r in spec["runs"]]} if "runs" in spec else isolated(run, spec)
    # A file, not stdout: the masters write their own log lines there.
    with open(result_path, "w") as f:
        json.dump(result, f)
