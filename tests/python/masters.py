"""Run one co-simulation in an FMI master that nobody here wrote, as a user of that master would:
DNV's libcosim (PyPI ``libcosimpy``) or ecos (PyPI ``ecospy``).

Used by ``test_masters.py``, which starts it in a child process (a master's native library
stays out of pytest's process; a crash there fails one test, not the session):

    python masters.py {libcosim|ecos} SPEC.json RESULT.json

SPEC: ``{"step": h [s], "steps": n, "models": {instance: fmu_path}, "integers": {"inst::var": v},
"reals": {"inst::var": v}, "strings": {"inst::var": text}, "connections": [["inst::out", "inst::in"], ...],
"observe": ["inst::var"]}``.
Result: ``{"time": [...], "inst::var": [...], ...}``, one sample after each step.
"""

from __future__ import annotations

import json
import sys


def split(key: str) -> tuple[str, str]:
    instance, _, variable = key.partition("::")
    return instance, variable


def run_libcosim(spec: dict) -> dict:
    from libcosimpy._internal import get_last_error_message
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    # libcosim counts time in integer nanoseconds.
    ex = CosimExecution.from_step_size(step_size=round(spec["step"] * 1e9))
    index, refs = {}, {}
    for name, path in spec["models"].items():
        index[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=name))
        refs[name] = {
            v.name.decode(): (v.reference, CosimVariableType(v.type)) for v in ex.slave_variables(index[name])
        }

    def ref(key: str, expected: CosimVariableType) -> tuple[int, int]:
        inst, var = split(key)
        if var not in refs[inst]:
            raise KeyError(f"libcosim does not offer variable {var!r} of {inst} (ignored by its FMI import?)")
        vr, ty = refs[inst][var]
        if ty != expected:
            raise TypeError(f"libcosim sees {key} as {ty}, not {expected}")
        return index[inst], vr

    for key, value in spec.get("integers", {}).items():
        assert ex.integer_initial_value(*ref(key, CosimVariableType.INTEGER), int(value)), (
            key,
            get_last_error_message(),
        )
    for key, value in spec.get("reals", {}).items():
        assert ex.real_initial_value(*ref(key, CosimVariableType.REAL), float(value)), (key, get_last_error_message())
    for key, value in spec.get("strings", {}).items():
        assert ex.string_initial_value(*ref(key, CosimVariableType.STRING), str(value)), (key, get_last_error_message())
    for src, dst in spec.get("connections", []):
        # returns the C status: 0 on success
        status = ex.connect_real_variables(*ref(src, CosimVariableType.REAL), *ref(dst, CosimVariableType.REAL))
        assert status == 0, (src, dst, get_last_error_message())
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    watched = [(key, *ref(key, CosimVariableType.REAL)) for key in spec["observe"]]
    out: dict = {"time": []} | {key: [] for key in spec["observe"]}
    for _ in range(spec["steps"]):
        assert ex.step(), f"libcosim step failed: {get_last_error_message()}"
        out["time"].append(ex.status().current_time * 1e-9)
        for key, slave, vr in watched:
            out[key].append(observer.last_real_values(slave, [vr])[0])
    return out


def run_ecos(spec: dict) -> dict:
    from ecospy import EcosSimulation, EcosSimulationStructure

    structure = EcosSimulationStructure()
    for name, path in spec["models"].items():
        structure.add_model(name, path)
    for src, dst in spec.get("connections", []):
        structure.make_real_connection(src, dst)
    params = {k: int(v) for k, v in spec.get("integers", {}).items()}
    params |= {k: float(v) for k, v in spec.get("reals", {}).items()}
    params |= {k: str(v) for k, v in spec.get("strings", {}).items()}
    structure.add_parameter_set("spec", params)
    sim = EcosSimulation(structure=structure, step_size=spec["step"])
    sim.init(parameter_set="spec")
    out: dict = {"time": []} | {key: [] for key in spec["observe"]}
    for _ in range(spec["steps"]):
        sim.step()
        out["time"].append(sim.get_time())
        for key in spec["observe"]:
            out[key].append(sim.get_real(key))
    sim.terminate()
    return out


if __name__ == "__main__":
    master, spec_path, result_path = sys.argv[1:4]
    with open(spec_path) as f:
        spec = json.load(f)
    result = {"libcosim": run_libcosim, "ecos": run_ecos}[master](spec)
    # A file, not stdout: the masters write their own log lines there.
    with open(result_path, "w") as f:
        json.dump(result, f)
