//! Property test of every FMU through the C ABI, as a host drives it: random parameter sets
//! (a few parameters drawn away from their start values within their declared ranges, mode
//! selectors among their items) and random input sequences (within the inputs' `min`/`max`),
//! a few short communication steps each. Every call returns; after an `fmi2OK` (or warning)
//! no output is NaN or infinite; every refusal (`fmi2Error`, `fmi2Discard`) logs a message
//! naming a variable or the call. Seeded (ChaCha, fixed seed, no failure file): the same
//! cases on every run. The work of each call is bounded by construction: at most 5 steps of
//! at most 10 ms, and the work budget `solver.max_evaluations` drawn at 1–10 % of its default.

use crate::common;

use common::*;
use hydropneumatic::model::{Causality, ModelInfo, VarInfo, VarType, Variability};
use hydropneumatic::models::Entry;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

/// Cases per FMU.
const CASES: u32 = 500;
/// How many parameters a case perturbs on average.
const PERTURBED: f64 = 3.0;

/// The parameters a host may set before initialization.
fn parameters(info: &'static ModelInfo, ty: VarType) -> Vec<&'static VarInfo> {
    info.variables
        .iter()
        .filter(|v| v.ty == ty && v.causality == Causality::Parameter && v.variability != Variability::Constant)
        .collect()
}

fn inputs(info: &'static ModelInfo) -> Vec<&'static VarInfo> {
    info.variables.iter().filter(|v| v.ty == VarType::Real && v.causality == Causality::Input).collect()
}

/// A real parameter drawn from its start value: start × 10^e (e in [−1, 1]) for a non-zero
/// start, e itself for a zero start, within the declared range.
fn draw_real(v: &VarInfo, e: f64) -> f64 {
    let x = if v.start != 0.0 { v.start * 10f64.powf(e) } else { e };
    x.clamp(v.min.unwrap_or(f64::NEG_INFINITY), v.max.unwrap_or(f64::INFINITY))
}

/// An integer parameter: an item of a bounded selector, else (a count, the work budget)
/// start × 10^(−u) with u in [0, 1], within its minimum.
fn draw_integer(v: &VarInfo, u: f64) -> i32 {
    match (v.min, v.max) {
        (Some(lo), Some(hi)) => (lo + (u * (hi - lo + 1.0)).floor().min(hi - lo)) as i32,
        (lo, _) => ((v.start * 10f64.powf(-u)).round()).max(lo.unwrap_or(f64::MIN)) as i32,
    }
}

/// An input value: uniform over its declared range for u ≥ 0.5, otherwise a small excursion
/// about its start value.
fn draw_input(v: &VarInfo, u: f64, w: f64) -> f64 {
    let (lo, hi) = (v.min.expect("inputs declare min"), v.max.expect("inputs declare max"));
    if u >= 0.5 {
        lo + w * (hi - lo)
    } else {
        (v.start + 1e-3 * (hi - lo) * (2.0 * w - 1.0)).clamp(lo, hi)
    }
}

/// One case: which parameters move and where to, and the steps (log10 h, input draws).
#[derive(Debug, Clone)]
struct Case {
    pick: Vec<f64>,
    exponent: Vec<f64>,
    integer: Vec<f64>,
    steps: Vec<(f64, Vec<(f64, f64)>)>,
}

fn cases(n_real: usize, n_int: usize, n_in: usize) -> impl Strategy<Value = Case> {
    let steps = prop::collection::vec((-4.0f64..-2.0, prop::collection::vec((0.0f64..1.0, 0.0f64..1.0), n_in)), 1..=5);
    (
        prop::collection::vec(0.0f64..1.0, n_real + n_int),
        prop::collection::vec(-1.0f64..1.0, n_real),
        prop::collection::vec(0.0f64..1.0, n_int),
        steps,
    )
        .prop_map(|(pick, exponent, integer, steps)| Case { pick, exponent, integer, steps })
}

/// A refusal's message names a variable of the model or the call.
fn names_a_variable_or_call(f: &Fmu, status: Status, call: &str) -> Result<(), TestCaseError> {
    let recs = f.records();
    let msg = recs.iter().rev().find(|r| r.status == status).map(|r| r.text.clone());
    let Some(msg) = msg else {
        return Err(TestCaseError::fail(format!("{call}: status {status} without a message: {recs:?}")));
    };
    let named = msg.contains(call) || f.info.variables.iter().any(|v| msg.contains(v.name));
    prop_assert!(named, "{call}: status {status}, message names no variable nor the call: {msg}");
    Ok(())
}

/// What the cases ended in: refused while setting, at initialization, at a step; and runs
/// that took every step.
#[derive(Debug, Default)]
struct Tally {
    set: u32,
    init: u32,
    step: u32,
    ran: u32,
    steps: u32,
}

fn run_case(entry: &'static Entry, case: &Case, tally: &mut Tally) -> Result<(), TestCaseError> {
    let info = entry.info;
    let reals = parameters(info, VarType::Real);
    let ints: Vec<_> = [parameters(info, VarType::Integer), parameters(info, VarType::Enumeration)].concat();
    let ins = inputs(info);
    let p = PERTURBED / (reals.len() + ints.len()) as f64;
    let f = Fmu::new(entry);
    for (k, v) in ints.iter().enumerate() {
        // The work budget is always drawn low: it bounds each call of the test.
        let budget = v.name == "solver.max_evaluations";
        if budget || case.pick[reals.len() + k] < p {
            let x = if budget { draw_integer(v, 1.0 + case.integer[k]) } else { draw_integer(v, case.integer[k]) };
            let st = f.set_integers(&[v.vr], &[x]);
            if st != OK {
                tally.set += 1;
                return names_a_variable_or_call(&f, st, "fmi2SetInteger");
            }
        }
    }
    for (k, v) in reals.iter().enumerate() {
        if case.pick[k] < p {
            let st = f.set_reals(&[v.vr], &[draw_real(v, case.exponent[k])]);
            if st != OK {
                tally.set += 1;
                return names_a_variable_or_call(&f, st, "fmi2SetReal");
            }
        }
    }
    for (st, call) in [(f.setup(), "fmi2SetupExperiment"), (f.enter(), "fmi2EnterInitializationMode")] {
        if st != OK {
            tally.init += 1;
            return names_a_variable_or_call(&f, st, call);
        }
    }
    let st = f.exit();
    if st > WARNING {
        tally.init += 1;
        return names_a_variable_or_call(&f, st, "fmi2ExitInitializationMode");
    }
    let outputs = vrs(info, VarType::Real, Causality::Output);
    let mut t = 0.0;
    for (log_h, draws) in &case.steps {
        let values: Vec<f64> = ins.iter().zip(draws).map(|(v, &(u, w))| draw_input(v, u, w)).collect();
        let vr: Vec<u32> = ins.iter().map(|v| v.vr).collect();
        let st = f.set_reals(&vr, &values);
        if st != OK {
            tally.step += 1;
            return names_a_variable_or_call(&f, st, "fmi2SetReal");
        }
        let h = 10f64.powf(*log_h);
        let st = f.step(t, h);
        if st > WARNING {
            tally.step += 1;
            return names_a_variable_or_call(&f, st, "fmi2DoStep");
        }
        tally.steps += 1;
        t += h;
        for (vr, y) in outputs.iter().zip(f.get_reals(&outputs)) {
            let name = info.variables.iter().find(|v| v.vr == *vr).unwrap().name;
            prop_assert!(y.is_finite(), "{name} = {y} at t = {t} after status {st}: {:?}", f.records());
        }
    }
    tally.ran += 1;
    Ok(())
}

fn check(identifier: &str) {
    let entry = models().iter().find(|e| e.info.identifier == identifier).expect("model registered");
    let config =
        Config { cases: CASES, failure_persistence: None, rng_algorithm: RngAlgorithm::ChaCha, ..Config::default() };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let (n_real, n_int, n_in) = (
        parameters(entry.info, VarType::Real).len(),
        parameters(entry.info, VarType::Integer).len() + parameters(entry.info, VarType::Enumeration).len(),
        inputs(entry.info).len(),
    );
    let tally = std::cell::RefCell::new(Tally::default());
    if let Err(e) = runner.run(&cases(n_real, n_int, n_in), |case| run_case(entry, &case, &mut tally.borrow_mut())) {
        panic!("{identifier}: {e}");
    }
    // The cases must reach the steps, or the property says nothing about them.
    let tally = tally.into_inner();
    eprintln!("{identifier}: {tally:?}");
    assert!(tally.ran >= CASES / 4, "{identifier}: too few cases ran: {tally:?}");
}

#[test]
fn strut_calls_return_finite_outputs_or_named_refusals() {
    check("HydropneumaticStrut");
}

#[test]
fn isolator_calls_return_finite_outputs_or_named_refusals() {
    check("HydropneumaticIsolator");
}

#[test]
fn vehicle_calls_return_finite_outputs_or_named_refusals() {
    check("TrackedVehicle");
}

#[test]
fn driveline_calls_return_finite_outputs_or_named_refusals() {
    check("Driveline");
}

#[test]
fn skyhook_controller_calls_return_finite_outputs_or_named_refusals() {
    check("SkyhookController");
}

#[test]
fn sprung_mass_calls_return_finite_outputs_or_named_refusals() {
    check("SprungMass");
}

#[test]
fn road_profile_calls_return_finite_outputs_or_named_refusals() {
    check("RoadProfile");
}
