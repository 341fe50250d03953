use super::*;
use crate::model::{InputSignal, Values};
use crate::models::strut::tests::{experiment, Capture};

fn values() -> Values {
    Values::from_start(&gen::INFO)
}

fn run(v: &mut Values, t_end: f64, h: f64) -> Driveline {
    let mut m = Driveline::initialize(v, &experiment(), &mut Capture::default()).unwrap();
    m.outputs(v);
    let ders = vec![0.0; v.reals.len()];
    for k in 0..(t_end / h).round() as usize {
        let t = k as f64 * h;
        let inputs = InputSignal { t_c: t, reals: &v.reals.clone(), ders: &ders };
        m.do_step(t, h, &v.clone(), &inputs, &mut Capture::default()).unwrap();
        m.outputs(v);
    }
    m
}

#[test]
fn default_experiment_reaches_the_bump_speed_and_holds_it() {
    let mut v = values();
    run(&mut v, 20.0, 0.01);
    let r = &v.reals;
    assert!((r[real::V_X] - 6.94).abs() < 1e-4, "v_x = {}", r[real::V_X]);
    assert_eq!(r[real::V_REF], 6.94);
    // Holding speed: the tractive force balances the rolling resistance f_r M g.
    let f_rr = 0.03 * 10_004.0 * crate::physics::driveline::G_ACC;
    assert!((r[real::F_TRACTIVE] - f_rr).abs() < 1e-3 * f_rr, "{} vs {f_rr}", r[real::F_TRACTIVE]);
    assert!((r[real::F_RESISTANCE] - f_rr).abs() < 1e-9 * f_rr);
    assert!(r[real::A_X].abs() < 1e-4);
    // Throttle: the share of the power limit P_max/v that the resistance needs.
    assert!((r[real::THROTTLE] - f_rr / (120_000.0 / r[real::V_X])).abs() < 1e-3);
}

#[test]
fn full_throttle_input_follows_the_force_limited_closed_form() {
    let mut v = values();
    v.integers[gen::integer::MODE] = gen::enums::driveline_mode::THROTTLE_INPUT;
    v.reals[real::F_R] = 0.0;
    v.reals[real::THROTTLE_COMMAND] = 1.0;
    // 1 s at F_max = 50 kN (below the corner speed 2.4 m/s): v = F_max t / M.
    run(&mut v, 0.4, 0.01);
    let expected = 50_000.0 * 0.4 / 10_004.0;
    assert!((v.reals[real::V_X] - expected).abs() < 1e-8, "{}", v.reals[real::V_X]);
    assert!((v.reals[real::X] - 0.5 * expected * 0.4).abs() < 1e-8);
    assert_eq!(v.reals[real::THROTTLE], 1.0);
    assert_eq!(v.reals[real::F_TRACTIVE], 50_000.0);
    assert_eq!(v.reals[real::V_REF], v.reals[real::V_X]);
}

#[test]
fn invalid_parameters_are_refused_naming_them() {
    for (slot, x, name) in [
        (real::M, 0.0, "M"),
        (real::P_MAX, -1.0, "P_max"),
        (real::GRADE, 2.0, "grade"),
        (real::SCHEDULE_A_REF, 0.0, "schedule.a_ref"),
        (real::CONTROLLER_K_I, f64::NAN, "controller.k_i"),
    ] {
        let mut v = values();
        v.reals[slot] = x;
        let e = Driveline::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
        assert!(e.message.contains(&format!("parameter {name} = ")), "{}", e.message);
    }
    let mut v = values();
    v.integers[gen::integer::MODE] = 3;
    let e = Driveline::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    // Every item named as modelDescription/Driveline.xml's DrivelineMode names it.
    assert_eq!(e.message, "parameter mode = 3 is invalid: valid items 1 (throttle_input), 2 (speed_control)");
}

#[test]
fn output_derivatives_are_the_state_derivatives() {
    let mut v = values();
    let m = run(&mut v, 2.0, 0.01);
    let var = |slot: usize| {
        gen::INFO.variables.iter().find(|x| x.slot == slot && x.ty == crate::model::VarType::Real).unwrap()
    };
    let ders = vec![0.0; v.reals.len()];
    assert_eq!(m.output_derivative(var(real::X), &v, &ders), Some(v.reals[real::V_X]));
    assert_eq!(m.output_derivative(var(real::V_X), &v, &ders), Some(v.reals[real::A_X]));
    // During the ramp the reference rises at a_ref = 1 m/s².
    let dv_ref = m.output_derivative(var(real::V_REF), &v, &ders).unwrap();
    assert!((dv_ref - 1.0).abs() < 1e-6, "{dv_ref}");
}

/// Every real output's derivative against central differences of the output along a simulated
/// trajectory ([`crate::models::rate_check`]), on each mode and each branch of the laws: the
/// throttle input ramping inside [−1, 1] and saturated above it, at a speed above the traction
/// law's corner (power-limited) with drag and grade; the speed controller during the ramp below
/// the corner (force-limited) and above it, and settling after the ramp.
#[test]
fn output_derivatives_match_differences_along_the_trajectory() {
    use crate::models::rate_check::{along_trajectory, assert_all, get};
    use gen::enums::driveline_mode::{SPEED_CONTROL, THROTTLE_INPUT};
    let design = |mode: i32| {
        let mut v = values();
        v.integers[gen::integer::MODE] = mode;
        v.reals[real::C_D_A] = 3.0;
        v.reals[real::GRADE] = 0.05;
        // The second computation: RK4 at 10 µs, whose error (∝ h⁴) stays far below the
        // differences' truncation error.
        v.integers[gen::integer::SOLVER_METHOD] = gen::enums::solver_method::RK4;
        v.reals[real::SOLVER_H_RK4] = 1e-5;
        v
    };
    let delta = 1e-4;
    let mut worst = 0.0f64;
    for (tau_0, case) in [(0.3, "throttle input"), (1.1, "throttle input, saturated")] {
        let mut v = design(THROTTLE_INPUT);
        v.reals[real::V_0] = 5.0;
        let input = move |t: f64, v: &mut Values, d: &mut [f64]| {
            v.reals[real::THROTTLE_COMMAND] = tau_0 + 0.2 * t;
            d[real::THROTTLE_COMMAND] = 0.2;
        };
        let s = along_trajectory::<Driveline>(&v, &input, 1.0, 0.01, delta, 1e-6);
        worst = worst.max(assert_all(case, &s, delta, 1e-3));
        // Closed forms: dτ/dt = 0.2 inside the band, 0 saturated; F_t = τ P_max / v above the
        // corner, so dF_t/dt = P_max (τ' v − τ a) / v².
        let (tau, vx, a) = (get(&s, "throttle").y[2], get(&s, "v_x").y[2], get(&s, "a_x").y[2]);
        let dtau = get(&s, "throttle").exact;
        assert_eq!(dtau, if tau_0 < 1.0 { 0.2 } else { 0.0 }, "{case}");
        let want = 120_000.0 * (dtau * vx - tau * a) / (vx * vx);
        assert!((get(&s, "F_tractive").exact - want).abs() < 1e-9 * want.abs(), "{case}: {want}");
    }
    for (t_m, case) in
        [(2.0, "speed control, ramp, force-limited"), (5.0, "speed control, ramp"), (9.0, "speed control, settling")]
    {
        let s = along_trajectory::<Driveline>(&design(SPEED_CONTROL), &|_, _, _| {}, t_m, 0.01, delta, 1e-6);
        worst = worst.max(assert_all(case, &s, delta, 1e-3));
        assert_eq!(get(&s, "v_ref").exact, if t_m < 6.94 { 1.0 } else { 0.0 }, "{case}");
    }
    println!("worst relative error {worst:.2e}");
}

/// A throttle derivative set after a step, with no step since, moves the output derivatives by
/// the chain rule (the throttle output by exactly the change inside the band).
#[test]
fn output_derivatives_follow_an_input_derivative_set_after_the_step() {
    use crate::models::rate_check::{assert_follows_input_derivative, run_to};
    let mut v = values();
    v.integers[gen::integer::MODE] = gen::enums::driveline_mode::THROTTLE_INPUT;
    v.reals[real::V_0] = 5.0;
    let input = |t: f64, v: &mut Values, d: &mut [f64]| {
        v.reals[real::THROTTLE_COMMAND] = 0.3 + 0.2 * t;
        d[real::THROTTLE_COMMAND] = 0.2;
    };
    let (m, v, ders) = run_to::<Driveline>(&v, &input, 1.0, 0.01, 1e-8);
    let moved = assert_follows_input_derivative(&m, &v, &ders, real::THROTTLE_COMMAND, -0.7, 1e-6, 1e-9);
    assert!(moved >= 2, "{moved}");
    let var = gen::INFO.variables.iter().find(|x| x.name == "throttle").unwrap();
    let mut changed = ders.clone();
    changed[real::THROTTLE_COMMAND] = -0.7;
    assert_eq!(m.output_derivative(var, &v, &changed), Some(-0.7));
}
