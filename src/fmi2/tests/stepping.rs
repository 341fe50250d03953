//! doStep: communication point tolerance, exact landing of variable steps, invalid steps,
//! stop time, discard, warnings, input/output derivatives and the status getters.

use super::model::vr;
use super::*;
use crate::fmi2::step::time_matches;

#[test]
fn setup_experiment_tolerance_reaches_the_model() {
    let f = Fmu::new();
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2SetupExperiment(f.c, FMI2_TRUE, 1e-8, 0.0, FMI2_FALSE, 123.0) };
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2EnterInitializationMode(f.c) };
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2ExitInitializationMode(f.c) };
    assert_eq!(f.get_real(vr::TOL_USED), 1e-8);
    // Undefined tolerance → DefaultExperiment's.
    let g = Fmu::new();
    // SAFETY: `g.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2SetupExperiment(g.c, FMI2_FALSE, 1e-8, 0.0, FMI2_FALSE, 0.0) };
    // SAFETY: `g.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2EnterInitializationMode(g.c) };
    // SAFETY: `g.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2ExitInitializationMode(g.c) };
    assert_eq!(g.get_real(vr::TOL_USED), 1e-6);
    // Without fmi2SetupExperiment at all: start 0, default tolerance.
    let h = Fmu::new();
    // SAFETY: `h.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2EnterInitializationMode(h.c) };
    // SAFETY: `h.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, Status::Ok);
    assert_eq!(h.get_real(vr::TOL_USED), 1e-6);
    assert_eq!(h.step(0.0, 0.5), Status::Ok);
}

#[test]
fn invalid_experiments_are_rejected() {
    let f = Fmu::new();
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, FMI2_TRUE, -1.0, 0.0, FMI2_FALSE, 0.0), Status::Error);
        assert!(f.logged("fmi2SetupExperiment: tolerance = -1 must be positive and finite"));
        assert_eq!(fmi2SetupExperiment(f.c, FMI2_FALSE, 0.0, f64::NAN, FMI2_FALSE, 0.0), Status::Error);
        assert_eq!(fmi2SetupExperiment(f.c, FMI2_FALSE, 0.0, 2.0, FMI2_TRUE, 1.0), Status::Error);
        assert!(f.logged("stopTime = 1 must be finite and not before startTime = 2"));
    }
}

#[test]
fn communication_point_tolerance() {
    assert!(time_matches(1.0 + 5e-10, 1.0));
    assert!(!time_matches(1.0 + 2e-9, 1.0));
    assert!(time_matches(5e-13, 0.0));
    assert!(!time_matches(2e-12, 0.0));
    assert!(time_matches(1e6 * (1.0 + 5e-10), 1e6));

    let f = in_state(FmiState::StepComplete);
    assert_eq!(f.step(0.0, 0.1), Status::Ok);
    // 0.1 + 1e-11 is within 1e-9 relative of 0.1.
    assert_eq!(f.step(0.1 + 1e-11, 0.1), Status::Ok);
    assert_eq!(f.last_successful_time(), 0.1 + 1e-11 + 0.1, "time snaps to the host's t_c + h");
    let t = f.last_successful_time();
    assert_eq!(f.step(t + 1e-6, 0.1), Status::Error);
    assert!(
        f.logged(&format!(
            "fmi2DoStep: currentCommunicationPoint = {} s does not match the instance's time {t} s",
            t + 1e-6
        )),
        "{:?}",
        f.texts()
    );
    assert_eq!(f.last_successful_time(), t);
    assert_eq!(f.step(t, 0.1), Status::Ok, "a rejected step leaves the instance usable");
}

#[test]
fn variable_steps_land_exactly_on_the_hosts_time() {
    let f = in_state(FmiState::StepComplete);
    let steps = [0.1, 0.013, 1e-3, 0.37, 1.0 / 3.0, 0.7e-4, 0.25, std::f64::consts::PI / 100.0];
    let mut t = 0.0f64;
    for k in 0..200 {
        let h = steps[k % steps.len()];
        assert_eq!(f.step(t, h), Status::Ok);
        t += h;
        assert_eq!(f.last_successful_time().to_bits(), t.to_bits(), "after step {k}");
    }
    // A host computing t = n·h instead of accumulating lands within the tolerance.
    let g = in_state(FmiState::StepComplete);
    let h = 1e-3;
    for n in 0..5000u32 {
        let t_c = n as f64 * h;
        assert_eq!(g.step(t_c, h), Status::Ok, "step {n}: {:?}", g.texts());
    }
}

#[test]
fn non_positive_or_non_finite_steps_are_errors() {
    let f = in_state(FmiState::StepComplete);
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(f.step(0.0, h), Status::Error, "h = {h}");
    }
    assert!(f.logged("fmi2DoStep: communicationStepSize = 0 must be positive and finite"));
    assert!(f.logged("fmi2DoStep: communicationStepSize = -0.001 must be positive and finite"));
    assert!(f.logged("fmi2DoStep: communicationStepSize = NaN must be positive and finite"));
    assert_eq!(f.step(f64::NAN, 0.1), Status::Error);
    assert_eq!(f.last_successful_time(), 0.0);
}

#[test]
fn no_step_past_a_defined_stop_time() {
    let mut f = Fmu::new();
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2SetupExperiment(f.c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0) };
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2EnterInitializationMode(f.c) };
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2ExitInitializationMode(f.c) };
    assert_eq!(f.step(0.0, 0.6), Status::Ok);
    assert_eq!(f.step(0.6, 0.6), Status::Error);
    assert!(f.logged("fmi2DoStep: the step to t = 1.2 s goes past stopTime = 1 s"));
    let mut term = -1;
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut term) }, Status::Ok);
    assert_eq!(term, FMI2_FALSE);
    assert_eq!(f.step(0.6, 0.4), Status::Ok, "landing on the stop time is fine");
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut term) }, Status::Ok);
    assert_eq!(term, FMI2_TRUE, "the stop time is reached");
    assert_eq!(f.state(), FmiState::StepComplete);
}

#[test]
fn a_discarded_step_keeps_outputs_and_time() {
    let mut f = in_state(FmiState::StepComplete);
    assert_eq!(f.set_real(vr::U, 1.0), Status::Ok);
    assert_eq!(f.step(0.0, 0.5), Status::Ok);
    let (y, x) = (f.get_real(vr::Y), f.get_real(vr::X));
    let mut snap: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut snap) }, Status::Ok);
    assert_eq!(f.set_real(vr::U, 1000.0), Status::Ok);
    let y_new_u = f.get_real(vr::Y);
    f.clear_log();
    assert_eq!(f.step(0.5, 1.0), Status::Discard);
    let rec = f.records().into_iter().find(|r| r.status == Status::Discard as i32).expect("discard logged");
    assert_eq!(rec.category, "logStatusDiscard");
    assert!(rec.text().starts_with("fmi2DoStep: step from t = 0.5 s by h = 1 s: x = "), "{}", rec.text());
    assert!(rec.text().ends_with("the outputs keep their values at t = 0.5 s"));
    assert_eq!(f.state(), FmiState::StepFailed);
    assert_eq!(f.get_real(vr::X), x);
    assert_eq!(f.get_real(vr::Y), y_new_u);
    assert_eq!(f.last_successful_time(), 0.5);
    let mut term = -1;
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut term) }, Status::Ok);
    assert_eq!(term, FMI2_FALSE);
    // Roll back and take a gentler path.
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, snap) }, Status::Ok);
    assert_eq!(f.state(), FmiState::StepComplete);
    assert_eq!(f.get_real(vr::Y), y);
    assert_eq!(f.step(0.5, 0.5), Status::Ok);
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut snap) }, Status::Ok);
    // Terminate from stepFailed is allowed.
    let mut g = in_state(FmiState::StepFailed);
    // SAFETY: `g.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2Terminate(g.c) }, Status::Ok);
    assert_eq!(g.state(), FmiState::Terminated);
    // SAFETY: `g.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2GetBooleanStatus(g.c, FMI2_TERMINATED, &mut term) }, Status::Ok);
    assert_eq!(term, FMI2_TRUE);
}

/// A model warning is a message (under logStatusWarning, with the message status fmi2Warning),
/// never the call's status: that must not depend on whether the host reads the log.
#[test]
fn model_warnings_are_messages_not_statuses() {
    let f = Fmu::new();
    assert_eq!(f.set_real(vr::K, 60.0), Status::Ok);
    f.setup(0.0);
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2EnterInitializationMode(f.c) };
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, Status::Ok);
    let rec = f.records().into_iter().find(|r| r.status == Status::Warning as i32).unwrap();
    assert_eq!(rec.category, "logStatusWarning");
    assert_eq!(rec.text(), "k = 60 is suspiciously stiff (> 50)");
    assert_eq!(f.step(0.0, 0.01), Status::Ok);
}

#[test]
fn input_derivatives_ramp_the_input_over_the_step() {
    let f = in_state(FmiState::StepComplete);
    let (u0, du, h) = (0.5, 2.0, 0.25);
    assert_eq!(f.set_real(vr::U, u0), Status::Ok);
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &vr::U, 1, &1, &du) }, Status::Ok);
    assert_eq!(f.step(0.0, h), Status::Ok);
    assert_eq!(f.get_real(vr::U), u0 + du * h, "the input is carried to the end of the step");
    // The same step with the ramp integrated by hand: x' = u0 + du·t − k·x.
    let g = in_state(FmiState::StepComplete);
    assert_eq!(g.set_real(vr::U, u0), Status::Ok);
    assert_eq!(g.step(0.0, h), Status::Ok);
    let (x_ramp, x_const) = (f.get_real(vr::X), g.get_real(vr::X));
    let k: f64 = 2.0;
    let exact = |du: f64| {
        // x(t) for x' = a + b t − k x, x(0) = 0.5.
        let (a, b, x0) = (u0, du, 0.5);
        let p = |t: f64| a / k + b * (t / k - 1.0 / (k * k));
        p(h) + (x0 - p(0.0)) * (-k * h).exp()
    };
    // 3 RK4 substeps of h/3: error ~ 1e-6.
    assert!((x_ramp - exact(du)).abs() < 1e-5, "{x_ramp} vs {}", exact(du));
    assert!((x_const - exact(0.0)).abs() < 1e-5);
    assert!((x_ramp - x_const).abs() > 1e-3, "the derivative must matter");
}

#[test]
fn input_derivative_misuse_is_rejected() {
    let f = in_state(FmiState::StepComplete);
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe {
        assert_eq!(fmi2SetRealInputDerivatives(f.c, &vr::U, 1, &2, &1.0), Status::Error);
        assert!(f.logged("fmi2SetRealInputDerivatives: derivative order 2 of u is not supported (only order 1"));
        assert_eq!(fmi2SetRealInputDerivatives(f.c, &vr::K, 1, &1, &1.0), Status::Error);
        assert!(f.logged("k is not an input: only inputs have input derivatives"));
        assert_eq!(fmi2SetRealInputDerivatives(f.c, &vr::U, 1, &1, &f64::NAN), Status::Error);
        assert!(f.logged("derivative of u = NaN is not a finite number"));
        assert_eq!(fmi2SetRealInputDerivatives(f.c, &vr::MODE, 1, &1, &1.0), Status::Error);
    }
}

#[test]
fn output_derivatives_of_order_one() {
    let f = in_state(FmiState::StepComplete);
    assert_eq!(f.set_real(vr::U, 1.5), Status::Ok);
    assert_eq!(f.step(0.0, 0.1), Status::Ok);
    let (x, u, k) = (f.get_real(vr::X), 1.5, 2.0);
    let r = [vr::X, vr::Y];
    let o = [1, 1];
    let mut d = [0.0; 2];
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    assert_eq!(unsafe { fmi2GetRealOutputDerivatives(f.c, r.as_ptr(), 2, o.as_ptr(), d.as_mut_ptr()) }, Status::Ok);
    assert_eq!(d[0], u - k * x);
    assert_eq!(d[1], k * (u - k * x));
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe {
        assert_eq!(fmi2GetRealOutputDerivatives(f.c, &vr::Y, 1, &2, d.as_mut_ptr()), Status::Error);
        assert!(f.logged("derivative order 2 of y is not supported (maxOutputDerivativeOrder = 1)"));
        assert_eq!(fmi2GetRealOutputDerivatives(f.c, &vr::U, 1, &1, d.as_mut_ptr()), Status::Error);
        assert!(f.logged("fmi2GetRealOutputDerivatives: u is not an output"));
    }
}

/// The output derivatives see the input derivatives in force now: one set after the step (and
/// before any other) moves ẏ = gain·k·ẋ + u̇ by exactly the new u̇, while x, which the input
/// does not feed through, keeps its rate.
#[test]
fn output_derivatives_follow_input_derivatives_set_after_the_step() {
    let f = in_state(FmiState::StepComplete);
    assert_eq!(f.set_real(vr::U, 1.5), Status::Ok);
    // SAFETY: `f.c` is a live test instance; pointers are locals that outlive the call.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &vr::U, 1, &1, &0.25) }, Status::Ok);
    assert_eq!(f.step(0.0, 0.1), Status::Ok);
    let get = |v: u32| {
        let mut d = 0.0;
        // SAFETY: `f.c` is a live test instance; pointers are locals that outlive the call.
        assert_eq!(unsafe { fmi2GetRealOutputDerivatives(f.c, &v, 1, &1, &mut d) }, Status::Ok);
        d
    };
    let (x, u, k) = (f.get_real(vr::X), f.get_real(vr::U), 2.0);
    assert_eq!(u, 1.5 + 0.25 * 0.1);
    assert_eq!(get(vr::Y), k * (u - k * x) + 0.25);
    // SAFETY: `f.c` is a live test instance; pointers are locals that outlive the call.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &vr::U, 1, &1, &-3.0) }, Status::Ok);
    assert_eq!(get(vr::X), u - k * x);
    assert_eq!(get(vr::Y), k * (u - k * x) - 3.0);
}

#[test]
fn status_getters() {
    let f = in_state(FmiState::StepComplete);
    let mut st = Status::Ok;
    let (mut x, mut i, mut b) = (0.0, 0, -1);
    let mut s: fmi2String = std::ptr::null();
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe {
        assert_eq!(fmi2GetStatus(f.c, FMI2_DO_STEP_STATUS, &mut st), Status::Error);
        assert!(f.logged("fmi2GetStatus: fmi2DoStepStatus is only defined while an asynchronous fmi2DoStep is pending"));
        assert_eq!(fmi2GetRealStatus(f.c, FMI2_TERMINATED, &mut x), Status::Error);
        assert!(f.logged("fmi2GetRealStatus: fmi2Terminated is not a Real-valued status kind"));
        assert_eq!(fmi2GetIntegerStatus(f.c, FMI2_DO_STEP_STATUS, &mut i), Status::Error);
        assert_eq!(fmi2GetStringStatus(f.c, FMI2_PENDING_STATUS, &mut s), Status::Error);
        assert_eq!(fmi2GetBooleanStatus(f.c, 42, &mut b), Status::Error);
        assert!(f.logged("fmi2StatusKind 42 is not a Boolean-valued status kind"));
        assert_eq!(fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut b), Status::Ok);
        assert_eq!(b, FMI2_FALSE);
        assert_eq!(f.step(0.0, 0.125), Status::Ok);
        assert_eq!(fmi2GetRealStatus(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut x), Status::Ok);
        assert_eq!(x, 0.125);
    }
}

#[test]
fn start_time_other_than_zero() {
    let f = Fmu::new();
    assert_eq!(f.setup(10.0), Status::Ok);
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2EnterInitializationMode(f.c) };
    // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe { fmi2ExitInitializationMode(f.c) };
    assert_eq!(f.last_successful_time(), 10.0);
    assert_eq!(f.step(0.0, 0.1), Status::Error);
    assert_eq!(f.step(10.0, 0.1), Status::Ok);
    assert_eq!(f.last_successful_time(), 10.1);
}
