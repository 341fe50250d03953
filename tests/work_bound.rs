//! Bounded work and physical input ranges through the C ABI: the reproducers of an audit of
//! calls that ran away or absurd values accepted silently. Each call returns the documented
//! status with a message saying why and what to do; the bound is by construction (the work
//! budget `solver.max_evaluations`, refusals before any work), so nothing here is timed.

use crate::common;

use common::*;
use hydropneumatic::models::Entry;
use std::ffi::c_int;

fn entry(identifier: &str) -> &'static Entry {
    models().iter().find(|e| e.info.identifier == identifier).expect("model registered")
}

fn vr(f: &Fmu, name: &str) -> u32 {
    f.info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

fn set_int(f: &Fmu, name: &str, x: c_int) {
    let r = vr(f, name);
    assert_eq!(unsafe { (api().SetInteger)(f.c, &r, 1, &x) }, OK, "{name}: {:?}", f.records());
}

fn set_real(f: &Fmu, name: &str, x: f64) -> Status {
    f.set_reals(&[vr(f, name)], &[x])
}

/// The last message logged with `status`.
fn last_message(f: &Fmu, status: Status) -> String {
    f.records().iter().rev().find(|r| r.status == status).map(|r| r.text.clone()).unwrap_or_default()
}

/// An initialized instance (no stop time) with integer parameters set first.
fn started(identifier: &str, ints: &[(&str, c_int)], reals: &[(&str, f64)]) -> Fmu {
    let f = Fmu::new(entry(identifier));
    for &(n, x) in ints {
        set_int(&f, n, x);
    }
    for &(n, x) in reals {
        assert_eq!(set_real(&f, n, x), OK, "{n}: {:?}", f.records());
    }
    f.init();
    f
}

/// A fresh instance of `identifier` steps by `h` from 0: the step is discarded with a message
/// containing `needles`, and the instance keeps its time and state (a host may restore a
/// state or terminate).
fn assert_discarded(identifier: &str, ints: &[(&str, c_int)], reals: &[(&str, f64)], h: f64, needles: &[&str]) {
    let f = started(identifier, ints, reals);
    assert_eq!(f.step(0.0, h), DISCARD, "{identifier}, h = {h}: {:?}", f.records());
    let msg = last_message(&f, DISCARD);
    for n in needles {
        assert!(msg.contains(n), "{identifier}, h = {h}: message lacks {n:?}: {msg}");
    }
    assert_eq!(f.last_successful_time(), 0.0);
}

const ISO: &str = "HydropneumaticIsolator";

#[test]
fn rk4_refuses_a_step_beyond_its_budget_without_overflow() {
    // 1e5 s is 1e9 steps of h_rk4 = 1e-4 s; 1e20 s is 1e24, beyond 2^64: the count is not
    // saturated, and the message states it.
    let rk4 = [("solver.method", 2)];
    let common = ["too long for RK4", "solver.h_rk4 = 0.0001 s", "at most 2.500 s", "solver.max_evaluations"];
    assert_discarded(ISO, &rk4, &[], 1e5, &[&common[..], &["needs 1.000e9 steps"]].concat());
    assert_discarded(ISO, &rk4, &[], 1e20, &[&common[..], &["needs 1.000e24 steps"]].concat());
    // Within the budget the step is taken (25 000 RK4 steps = 100 000 evaluations).
    let f = started(ISO, &rk4, &[]);
    assert_eq!(f.step(0.0, 2.5), OK, "{:?}", f.records());
}

#[test]
fn adaptive_steps_longer_than_the_budget_allows_are_refused_up_front() {
    // h_max = 10 ms: a 1e30 s step needs at least 1e32 steps (1e30 / 0.01, less the first step's
    // share); with the isolator's default h_max = 50 ms, 2e31.
    for fluid in [1, 2] {
        let needles = ["needs at least 9.999e31 integrator steps", "solver.h_max = 0.01 s", "solver.max_evaluations"];
        assert_discarded(ISO, &[("strut.fluid", fluid)], &[("solver.h_max", 0.01)], 1e30, &needles);
        let needles = ["needs at least 2.000e31 integrator steps", "solver.h_max = 0.05 s"];
        assert_discarded(ISO, &[("strut.fluid", fluid)], &[], 1e30, &needles);
    }
}

#[test]
fn adaptive_work_is_bounded_by_the_budget_without_h_max() {
    // Without a step-size cap the integration runs until the budget is spent.
    for fluid in [1, 2] {
        let needles = ["work budget of 100000 right-hand-side evaluations per call is spent"];
        assert_discarded(ISO, &[("strut.fluid", fluid)], &[("solver.h_max", 1e300)], 1e30, &needles);
    }
    // The budget is the parameter.
    let ints = [("solver.max_evaluations", 600)];
    assert_discarded(ISO, &ints, &[("solver.h_max", 1e300)], 1e30, &["work budget of 600 right-hand-side evaluations"]);
}

#[test]
fn the_vehicle_is_bounded_by_the_budget() {
    let v = "TrackedVehicle";
    assert_discarded(v, &[], &[], 1e30, &["needs at least", "solver.h_max"]);
    assert_discarded(v, &[("solver.method", 2)], &[], 1e20, &["too long for RK4"]);
}

/// A value beyond an input's declared range is refused with fmi2Error naming the variable,
/// its value and its range, and changes nothing (the instance steps on with the old value).
fn assert_refused(f: &Fmu, name: &str, x: f64, range: &str) {
    f.clear_log();
    assert_eq!(set_real(f, name, x), ERROR, "{name} = {x}");
    let msg = last_message(f, ERROR);
    for n in [name, &format!("{x}"), range] {
        assert!(msg.contains(n), "{name} = {x}: message lacks {n:?}: {msg}");
    }
}

#[test]
fn strut_inputs_beyond_their_physical_range_are_refused() {
    let f = started("HydropneumaticStrut", &[], &[]);
    let before = f.get_reals(&[vr(&f, "strut.F")]);
    assert_refused(&f, "a", 1e30, "[-10000, 10000]");
    assert_refused(&f, "s", -1e30, "[-1, 1]");
    assert_refused(&f, "v", 21.0, "[-20, 20]");
    // Nothing changed: the outputs are those of the last valid inputs.
    assert_eq!(f.get_reals(&[vr(&f, "strut.F")]), before);
    assert_eq!(f.step(0.0, 0.01), OK);
    // The bounds themselves are legal.
    assert_eq!(set_real(&f, "a", 1e4), OK);
}

#[test]
fn terrain_elevations_beyond_their_range_are_refused() {
    let f = started("TrackedVehicle", &[("terrain.kind", 1)], &[]);
    let mut t = 0.0;
    while t < 0.1 - 1e-9 {
        assert_eq!(f.step(t, 1e-3), OK);
        t += 1e-3;
    }
    assert_refused(&f, "y_R[4]", 1e30, "[-1, 1]");
    assert_refused(&f, "v_x", 1e3, "[-30, 30]");
    assert_refused(&f, "station[2].u_orifice", 1e3, "[0, 10]");
    let y_h = f.get_reals(&[vr(&f, "y_h")])[0];
    assert!(y_h.abs() < 0.1, "y_h = {y_h} m");
    assert_eq!(f.step(t, 1e-3), OK);
}

#[test]
fn an_absurd_hull_mount_is_refused_at_initialization() {
    // The audit's reproducer: station[4].L_s = 1e300 gave station[4].s = -1.8e298 m with fmi2OK.
    let f = Fmu::new(entry("TrackedVehicle"));
    assert_eq!(set_real(&f, "station[4].L_s", 1e300), OK);
    assert_eq!(f.setup(), OK);
    let st = match f.enter() {
        OK => f.exit(),
        st => st,
    };
    assert_eq!(st, ERROR, "{:?}", f.records());
    let msg = last_message(&f, ERROR);
    for n in ["station[4].L_s", "1e300", "[0, 3.976] m", "sprocket", "idler"] {
        assert!(msg.contains(n), "message lacks {n:?}: {msg}");
    }
}

#[test]
fn every_input_declares_a_finite_range() {
    for e in models() {
        for v in e.info.variables.iter().filter(|v| v.causality == hydropneumatic::model::Causality::Input) {
            let (lo, hi) = (v.min.unwrap_or(f64::NEG_INFINITY), v.max.unwrap_or(f64::INFINITY));
            assert!(
                lo.is_finite() && hi.is_finite() && lo <= v.start && v.start <= hi,
                "{}: {}",
                e.info.identifier,
                v.name
            );
        }
    }
}

#[test]
fn inputs_carried_beyond_their_range_by_their_derivatives_are_refused() {
    let f = started("TrackedVehicle", &[("terrain.kind", 1)], &[]);
    let (r, order, d) = (vr(&f, "y_R[4]"), 1 as c_int, 1e30);
    assert_eq!(unsafe { (api().SetRealInputDerivatives)(f.c, &r, 1, &order, &d) }, OK);
    f.clear_log();
    assert_eq!(f.step(0.0, 1e-3), ERROR);
    let msg = last_message(&f, ERROR);
    assert!(msg.contains("y_R[4] = 1000000000000000000000000000 is outside its range [-1, 1]"), "{msg}");
    assert!(msg.contains("derivative"), "{msg}");
    // Refused before any work: the instance steps on with a derivative that stays in range.
    let d = 1.0;
    assert_eq!(unsafe { (api().SetRealInputDerivatives)(f.c, &r, 1, &order, &d) }, OK);
    assert_eq!(f.step(0.0, 1e-3), OK, "{:?}", f.records());
}
