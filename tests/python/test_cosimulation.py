"""System (a) of issue 9: ``StrutIsolator.ssp`` (HydropneumaticStrut + SprungMass) against the
monolithic HydropneumaticIsolator, in three engines: libcosim and ecos load the SSP, fmpy reads it
and runs it with the fixed-step master of ``hydropneumatic_repro.ssp``. Each engine runs in a child
process (``masters.py``).

As the communication step h shrinks the peak displacement of the mass converges to the
isolator's, on the 1 Hz harmonic and on the rounded step (eq. 3.5). Both are a mass of 500 kg on
the same strut; what differs is the coupling: the strut force is held (or, with input
derivatives, extrapolated) over a step, and the strut's floating-piston inertia, which depends
on the mass's acceleration, closes an algebraic loop through the `a` input that the engines
break with the previous communication point's value. The table goes to docs/cosimulation.md.
"""

from __future__ import annotations

import pathlib

import numpy as np
import pytest
from conftest import fmu_path, ssp_path
from fmpy import simulate_fmu
from systems import run_master

STEPS_MS = (10, 5, 2, 1, 0.5)  # communication steps, ms
#: Excitation cases: (isolator / SprungMass parameter overrides, horizon in s covering the peak).
CASES = {
    "harmonic": ({"excitation.kind": 4}, 3.0),
    "rounded_step": ({"excitation.kind": 2}, 1.0),
}
REF_DT = 0.5e-3  # the reference's output grid, s: every h is a multiple of it


def reference(case: str, strut: dict) -> np.ndarray:
    """Mass displacement of the monolithic isolator on the REF_DT grid (its own error-controlled
    integrator, the analytic excitation: independent of the output grid)."""
    params, horizon = CASES[case]
    r = simulate_fmu(
        str(fmu_path("HydropneumaticIsolator")),
        stop_time=horizon,
        output_interval=REF_DT,
        start_values=params | strut,
        output=["z_p"],
    )
    return r["z_p"]


def engine_runs(engine: str, runs: list[dict], tmp_path: pathlib.Path) -> list[dict]:
    return run_master(engine, {"runs": runs}, tmp_path)["runs"]


def peak_error(z: list[float], ref: np.ndarray, h: float) -> float:
    """Relative error of the peak |z_p| over the communication points, against the reference
    sampled at the same points (the sampling of the peak is then the same for both)."""
    k = round(h / REF_DT)
    ref_on_grid = ref[k::k][: len(z)]
    assert len(ref_on_grid) == len(z)
    peak = np.max(np.abs(ref_on_grid))
    return abs(np.max(np.abs(z)) - peak) / peak


#: Engine variants: engine, fmpy master options (input derivatives, transfer iterations at each
#: communication point), strut parameters of both the system and the reference (the same names in
#: both FMUs), and the coupling: "extrapolated" is the system as shipped (the strut moves its held
#: inputs kinematically, the mass extrapolates the force linearly), "hold" a copy of it that binds
#: both FMUs' extrapolation to FMI's default, inputs held over the step.
VARIANTS = {
    "libcosim": ("libcosim", {}, {}, "hold"),
    "ecos": ("ecos", {}, {}, "hold"),
    "fmpy": ("fmpy", {}, {}, "hold"),
    "fmpy+der": ("fmpy", {"derivatives": True}, {}, "hold"),
    "fmpy+iter": ("fmpy", {"iterations": 3}, {}, "hold"),
    # Without floating-piston mass the strut's force does not depend on `a`: no algebraic loop.
    "libcosim M_fp=0": ("libcosim", {}, {"strut.M_fp": 0.0}, "hold"),
    "libcosim+extrap": ("libcosim", {}, {}, "extrapolated"),
    "ecos+extrap": ("ecos", {}, {}, "extrapolated"),
    "fmpy+extrap": ("fmpy", {}, {}, "extrapolated"),
}
#: The SSD bindings that turn the shipped system's extrapolation off.
HOLD = {"input_extrapolation": '<ssv:Integer value="1"/>', "F_extrapolation": '<ssv:Integer value="1"/>'}


@pytest.fixture(scope="module")
def table(request, tmp_path_factory) -> dict:
    """Peak-displacement error {(variant, case): [error at each of STEPS_MS]}."""
    request.getfixturevalue("ecos_ready")
    tmp = tmp_path_factory.mktemp("cosim")
    ssps = {
        "extrapolated": str(ssp_path("StrutIsolator")),
        "hold": str(rebound(ssp_path("StrutIsolator"), tmp / "StrutIsolator-hold.ssp", HOLD)),
    }
    refs = {}
    specs = {}
    for variant, (engine, options, strut, coupling) in VARIANTS.items():
        for case, (params, horizon) in CASES.items():
            key = (case, tuple(sorted(strut.items())))
            if key not in refs:
                refs[key] = reference(case, strut)
            for ms in STEPS_MS:
                h = ms * 1e-3
                run = {
                    "ssp": ssps[coupling],
                    "step": h,
                    "steps": round(horizon / h),
                    "integers": {f"mass.{k}": v for k, v in params.items()},
                    "reals": {f"strut.{k}": v for k, v in strut.items()},
                    "observe": ["mass.z_p"],
                } | options
                specs.setdefault(engine, []).append(((variant, case, ms, key), run))
    out: dict = {}
    for engine, runs in specs.items():
        results = engine_runs(engine, [r for _, r in runs], tmp)
        for ((variant, case, ms, key), _), res in zip(runs, results):
            h = ms * 1e-3
            if "error" in res:
                out.setdefault((variant, case), []).append(float("nan"))
                print(f"{variant} {case} {ms} ms: {res['error']}")
                continue
            assert res["time"][-1] == pytest.approx(CASES[case][1], abs=1e-9)
            out.setdefault((variant, case), []).append(peak_error(res["mass.z_p"], refs[key], h))
    lines = ["| engine | excitation | " + " | ".join(f"{ms} ms" for ms in STEPS_MS) + " |"]
    for (variant, case), errs in sorted(out.items()):
        lines.append(f"| {variant} | {case} | " + " | ".join(f"{100 * e:.3f} %" for e in errs) + " |")
    print("\n" + "\n".join(lines))
    return out


from test_masters import ecos_ready  # noqa: E402,F401  (the fixture that readies ecos)


def errors(table: dict, variant: str, case: str) -> dict:
    return dict(zip(STEPS_MS, table[(variant, case)]))


JACOBI = ("libcosim", "ecos", "fmpy", "libcosim M_fp=0")


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("variant", JACOBI + ("fmpy+iter",))
def test_held_inputs_converge(table, variant, case):
    # The error falls with h from 5 ms down (at 10 ms the step is longer than the rounded step's
    # rise, and errors of both signs partly cancel).
    e = errors(table, variant, case)
    assert e[5] > e[2] > e[1] > e[0.5], e


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("variant", JACOBI)
def test_held_inputs_converge_at_first_order(table, variant, case):
    # A force held over the step (zero-order hold) is a first-order coupling: the error halves
    # with each halving of the step (between 1 and 0.5 ms the ratio is 2 for an O(h) error, 4
    # for O(h^2)).
    e = errors(table, variant, case)
    assert 1.6 < e[1] / e[0.5] < 2.9, e


@pytest.mark.parametrize("variant", JACOBI + ("fmpy+iter", "fmpy+der"))
def test_harmonic_is_within_one_percent_at_1_ms(table, variant):
    e = errors(table, variant, "harmonic")
    assert e[1] < 0.01, e


@pytest.mark.parametrize("variant", JACOBI)
def test_rounded_step_needs_half_a_millisecond_with_held_inputs(table, variant):
    # The nu = 15 rounded step (eq. 3.5) accelerates the base on a time scale 1/(nu omega_o) =
    # 8.4 ms: the engines that hold the previous point's force (libcosim, ecos, and fmpy's
    # Jacobi master, which lag the strut force by 1.5 steps on average) reach 1 % at 0.5 ms.
    e = errors(table, variant, "rounded_step")
    assert e[0.5] < 0.01 < e[1], e


@pytest.mark.parametrize("variant", ("fmpy+iter", "fmpy+der"))
def test_rounded_step_is_within_one_percent_at_1_ms_with_a_better_coupling(table, variant):
    # Re-reading the feedthrough outputs at each communication point (the algebraic loop solved,
    # lag h/2) or extrapolating the inputs along their derivatives.
    e = errors(table, variant, "rounded_step")
    assert e[1] < 0.01, e


EXTRAPOLATED = ("libcosim+extrap", "ecos+extrap", "fmpy+extrap")


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("variant", EXTRAPOLATED)
def test_the_shipped_system_is_within_one_percent_at_1_ms(table, variant, case):
    # The target, in every engine, with the system as `cargo xtask dist` writes it.
    e = errors(table, variant, case)
    assert e[1] < 0.01 and e[0.5] < 0.01, e


@pytest.mark.parametrize("variant", EXTRAPOLATED)
def test_extrapolation_is_a_second_order_coupling(table, variant):
    held = errors(table, variant.replace("+extrap", ""), "harmonic")
    ext = errors(table, variant, "harmonic")
    # Harmonic: below the held coupling at every step, by 5x at 1 ms, and converging at second
    # order down to the split's physical floor (the floating piston's base-acceleration term
    # that the fixed-cylinder strut FMU does not see; e[0.5] stands for it): halving the step
    # from 10 to 5 ms divides the error above the floor by more than 3 (2 for first order).
    assert all(ext[ms] < held[ms] for ms in STEPS_MS), (ext, held)
    assert ext[1] < held[1] / 5, (ext, held)
    assert (ext[10] - ext[0.5]) / (ext[5] - ext[0.5]) > 3, ext
    held, ext = errors(table, variant.replace("+extrap", ""), "rounded_step"), errors(table, variant, "rounded_step")
    # Rounded step: below held at 1 ms and 0.5 ms, converging faster than first order ...
    assert all(ext[ms] < held[ms] / 2 for ms in (1, 0.5)), (ext, held)
    assert ext[1] / ext[0.5] > 3, ext
    # ... but extrapolating over steps as long as the shock's rise (1/(nu omega_o) = 8.4 ms)
    # overshoots: above held at 5 ms; at 10 ms the run leaves the strut's input range (the FMU
    # refuses it by name) or is worse than held. Hence the step guidance of docs/cosimulation.md.
    assert ext[5] > held[5], (ext, held)
    assert np.isnan(ext[10]) or ext[10] > held[10], (ext, held)


@pytest.mark.parametrize("case", sorted(CASES))
def test_engines_agree_with_extrapolation(table, case):
    a, b, c = (np.array(table[(v, case)]) for v in EXTRAPOLATED)
    # Where libcosim runs (at 10 ms on the rounded step the strut refuses the extrapolated motion
    # and libcosim and fmpy stop; ecos carries on past the refused fmi2SetReal and diverges).
    ok = ~np.isnan(a)
    assert np.array_equal(ok, ~np.isnan(c)), (a, c)
    assert all(np.isnan(x) or x > 1.0 for x in b[~ok]), b
    # fmpy's Jacobi master is libcosim's scheme; ecos differs by its time rounding, which the
    # force slope (F(t_n) - F(t_n-1))/(t_n - t_n-1) carries: within 1 % of the error itself.
    assert np.allclose(a[ok], c[ok], rtol=0, atol=1e-6), (a, c)
    assert np.allclose(a[ok], b[ok], rtol=1e-2, atol=0), (a, b)


def test_input_derivatives_reduce_the_error_at_fine_steps(table):
    held, der = errors(table, "fmpy", "harmonic"), errors(table, "fmpy+der", "harmonic")
    # Harmonic: smaller at every step, by more than 5x at 1 ms (second order down to the
    # physical difference of the split, the floating piston's base-acceleration term).
    assert all(der[ms] < held[ms] for ms in STEPS_MS), (der, held)
    assert der[1] < held[1] / 5, (der, held)
    held, der = errors(table, "fmpy", "rounded_step"), errors(table, "fmpy+der", "rounded_step")
    # Rounded step: smaller at 2 ms and below, and converging faster than first order ...
    assert all(der[ms] < held[ms] for ms in (1, 0.5)), (der, held)
    assert der[1] / der[0.5] > 3, der
    # ... but extrapolating over steps as long as the shock itself overshoots: at 5 ms the error
    # is larger than with held inputs, at 10 ms the run leaves the strut's input range.
    assert der[5] > held[5], (der, held)
    assert np.isnan(der[10]) or der[10] > held[10], (der, held)


def test_the_algebraic_loop_costs_little(table):
    # Without floating-piston mass (no loop through `a`) the Jacobi engine's error is within
    # 0.1 percentage point of the error with the loop broken at the previous point's `a`, at
    # 2 ms and below: the loop gain alpha^2 M_fp / M is 0.002.
    for case in CASES:
        with_loop, without = errors(table, "libcosim", case), errors(table, "libcosim M_fp=0", case)
        assert all(abs(with_loop[ms] - without[ms]) < 1e-3 for ms in (2, 1, 0.5)), (with_loop, without)


@pytest.mark.parametrize("case", sorted(CASES))
def test_engines_without_derivatives_agree(table, case):
    # The same fixed-step Jacobi scheme with held inputs: libcosim, ecos and fmpy's master give
    # the same peaks (ecos to its time rounding).
    a, b, c = (np.array(table[(v, case)]) for v in ("libcosim", "ecos", "fmpy"))
    assert np.allclose(a, b, rtol=0, atol=1e-4) and np.allclose(a, c, rtol=0, atol=1e-6), (a, b, c)


def rebound(ssp: pathlib.Path, out: pathlib.Path, values: dict[str, str]) -> pathlib.Path:
    """A copy of ``ssp`` whose SSD binds other parameter values (name → SSV element text)."""
    import re
    import zipfile

    with zipfile.ZipFile(ssp) as z, zipfile.ZipFile(out, "w") as w:
        for name in z.namelist():
            data = z.read(name)
            if name == "SystemStructure.ssd":
                text = data.decode()
                for param, element in values.items():
                    text, n = re.subn(
                        rf'(<ssv:Parameter name="{re.escape(param)}">)<ssv:\w+ value="[^"]*"/>',
                        rf"\g<1>{element}",
                        text,
                    )
                    assert n == 1, param
                data = text.encode()
            w.writestr(name, data)
    return out


@pytest.mark.parametrize("engine", ["libcosim", "ecos", "fmpy"])
def test_each_engine_applies_the_ssd_parameter_bindings(engine, tmp_path, request):
    # The SSD's inline parameter sets reach the FMUs: a 250 kg mass on a strut for 250 kg, read
    # back through the engine (a 2 Hz harmonic set through the engine as well).
    if engine == "ecos":
        request.getfixturevalue("ecos_ready")
    ssp = rebound(
        ssp_path("StrutIsolator"),
        tmp_path / "StrutIsolator.ssp",
        {
            "M": '<ssv:Real value="250.0"/>',
            "F_static": '<ssv:Real value="2452.5"/>',
        },
    )
    run = {
        "ssp": str(ssp),
        "step": 1e-3,
        "steps": 125,
        "reals": {"mass.excitation.f": 2.0},
        "observe": ["mass.M", "strut.F_static", "mass.z_base"],
    }
    (res,) = engine_runs(engine, [run], tmp_path)
    assert "error" not in res, res
    assert res["mass.M"][-1] == 250.0 and res["strut.F_static"][-1] == 2452.5
    # At t = 0.125 s a 2 Hz harmonic of 0.05 m is at its crest (1 Hz: 0.05 sin(pi/4)).
    assert res["mass.z_base"][-1] == pytest.approx(0.05, abs=1e-9)
