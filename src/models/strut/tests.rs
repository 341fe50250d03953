use super::*;
use crate::model::{Experiment, InputSignal, LogCategory, Severity, Values};

/// A logger that keeps what it gets.
#[derive(Default)]
pub(crate) struct Capture(pub Vec<(LogCategory, String)>);
impl Log for Capture {
    fn log(&mut self, category: LogCategory, message: &str) {
        self.0.push((category, message.to_string()));
    }
}

pub(crate) fn experiment() -> Experiment {
    Experiment { start_time: 0.0, tolerance: 1e-6, stop_time: Some(10.0), resource_dir: None }
}

fn values() -> Values {
    Values::from_start(&gen::INFO)
}

/// One step with inputs (s, v, a) and derivatives (ds, dv, da) set at `t`.
fn step(
    m: &mut Strut,
    v: &mut Values,
    t: f64,
    h: f64,
    u: [f64; 3],
    du: [f64; 3],
    log: &mut dyn Log,
) -> Result<(), ModelError> {
    use gen::real as r;
    v.reals[r::S] = u[0];
    v.reals[r::V] = u[1];
    v.reals[r::A] = u[2];
    let mut ders = vec![0.0; v.reals.len()];
    ders[r::S] = du[0];
    ders[r::V] = du[1];
    ders[r::A] = du[2];
    let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
    m.do_step(t, h, &v.clone(), &inputs, log)?;
    m.outputs(v);
    Ok(())
}

#[test]
fn static_outputs_at_rest() {
    let v0 = values();
    let m = Strut::initialize(&v0, &experiment(), &mut Capture::default()).unwrap();
    let mut v = v0.clone();
    m.outputs(&mut v);
    use gen::real as r;
    assert_eq!(v.reals[r::STRUT_F], 4905.0);
    assert_eq!(v.reals[r::F_DYN], 0.0);
    assert_eq!(v.reals[r::STRUT_P_GAS], 918_800.0);
    assert!((v.reals[r::STRUT_V_GAS] - 1.478012e-3).abs() < 1e-9);
    assert!(!v.booleans[gen::boolean::STRUT_CAVITATION]);
}

#[test]
fn invalid_parameters_fail_initialization_naming_them() {
    let mut v = values();
    v.reals[gen::real::STRUT_GAMMA] = 0.5;
    let e = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert_eq!(e.severity, Severity::Error);
    assert!(e.message.contains("strut.gamma = 0.5") && e.message.contains(">= 1"), "{}", e.message);
    let mut v = values();
    v.integers[gen::integer::STRUT_FLUID] = gen::enums::fluid::COMPRESSIBLE;
    v.reals[gen::real::STRUT_M_FP] = 0.0;
    let e = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.message.contains("strut.M_fp = 0"), "{}", e.message);
    let mut v = values();
    v.reals[gen::real::SOLVER_H_MAX] = 0.0;
    let e = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.message.contains("solver.h_max = 0"), "{}", e.message);
}

#[test]
fn precharge_warning_at_initialization() {
    let mut v = values();
    v.reals[gen::real::STRUT_P_G1] = 1.8e6;
    let mut log = Capture::default();
    Strut::initialize(&v, &experiment(), &mut log).unwrap();
    assert_eq!(log.0.len(), 1);
    assert_eq!(log.0[0].0, LogCategory::Warning);
    assert!(log.0[0].1.contains("precharge"), "{}", log.0[0].1);
}

#[test]
fn compressing_past_the_gas_column_discards_and_keeps_outputs() {
    let mut v = values();
    let mut m = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    step(&mut m, &mut v, 0.0, 0.01, [0.05, 0.0, 0.0], [0.0; 3], &mut Capture::default()).unwrap();
    let f = v.reals[gen::real::STRUT_F];
    let saved = m.clone();
    // V3φ/A_p = 0.2463 m of gas column.
    let e = step(&mut m, &mut v, 0.01, 0.01, [0.3, 0.0, 0.0], [0.0; 3], &mut Capture::default()).unwrap_err();
    assert_eq!(e.severity, Severity::Discard);
    assert!(e.message.contains("gas volume"), "{}", e.message);
    assert_eq!(m.held, saved.held);
    assert!(f > 4905.0);
}

#[test]
fn cavitation_is_flagged_and_warned_once() {
    let mut v = values();
    let mut log = Capture::default();
    let mut m = Strut::initialize(&v, &experiment(), &mut log).unwrap();
    for k in 0..5 {
        step(&mut m, &mut v, k as f64 * 0.01, 0.01, [0.0, -3.5, 0.0], [0.0; 3], &mut log).unwrap();
        assert!(v.booleans[gen::boolean::STRUT_CAVITATION]);
        assert!(v.reals[gen::real::STRUT_P_1] < 0.0);
    }
    let warnings = log.0.iter().filter(|(c, _)| *c == LogCategory::Warning).count();
    assert_eq!(warnings, 1, "{:?}", log.0);
    step(&mut m, &mut v, 0.05, 0.01, [0.0, 0.1, 0.0], [0.0; 3], &mut log).unwrap();
    assert!(!v.booleans[gen::boolean::STRUT_CAVITATION]);
    assert!(log.0.iter().any(|(c, m)| *c == LogCategory::Events && m.contains("cavitation has ended")));
}

#[test]
fn outputs_follow_extrapolated_inputs_then_new_inputs() {
    let mut v = values();
    let mut m = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    // s = 0.01 + 0.2 (t − 0) over the step: at its end s = 0.012.
    step(&mut m, &mut v, 0.0, 0.01, [0.01, 0.2, 0.0], [0.2, 0.0, 0.0], &mut Capture::default()).unwrap();
    assert!((v.reals[gen::real::STRUT_S] - 0.012).abs() < 1e-15);
    // The host then sets s = 0.02: the outputs follow (direct feedthrough).
    v.reals[gen::real::S] = 0.02;
    m.outputs(&mut v);
    assert_eq!(v.reals[gen::real::STRUT_S], 0.02);
    // Output derivative of F: ∂F/∂s·v + ∂F/∂v·a, here with a = 0 the gas rate·v.
    let var = gen::INFO.lookup(gen::vr::STRUT_F_SPRING).unwrap();
    let d = m.output_derivative(var, &v, &vec![0.0; v.reals.len()]).unwrap();
    let st = m.strut;
    let k = |s: f64| st.incompressible(s, 0.2, 0.0, 0.0).unwrap().f_spring;
    let fd = (k(0.02 + 1e-6) - k(0.02 - 1e-6)) / 2e-6 * 0.2;
    assert!((d / fd - 1.0).abs() < 1e-5, "{d} vs {fd}");
}

#[test]
fn compressible_state_round_trips() {
    let mut v = values();
    v.integers[gen::integer::STRUT_FLUID] = gen::enums::fluid::COMPRESSIBLE;
    let mut a = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    let mut va = v.clone();
    for k in 0..30 {
        let t = k as f64 * 0.01;
        let s = 0.03 * (6.0 * t).sin();
        let sv = 0.18 * (6.0 * t).cos();
        step(&mut a, &mut va, t, 0.01, [s, sv, 0.0], [sv, -1.08 * (6.0 * t).sin(), 0.0], &mut Capture::default())
            .unwrap();
    }
    let mut blob = Vec::new();
    a.write_state(&mut blob);
    let mut b = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    b.read_state(&blob).unwrap();
    let mut vb = va.clone();
    for k in 30..60 {
        let t = k as f64 * 0.01;
        let s = 0.03 * (6.0 * t).sin();
        let sv = 0.18 * (6.0 * t).cos();
        let du = [sv, -1.08 * (6.0 * t).sin(), 0.0];
        step(&mut a, &mut va, t, 0.01, [s, sv, 0.0], du, &mut Capture::default()).unwrap();
        step(&mut b, &mut vb, t, 0.01, [s, sv, 0.0], du, &mut Capture::default()).unwrap();
    }
    assert_eq!(va, vb, "restored state must continue bit-identically");
    assert!(b.read_state(&blob[..blob.len() - 3]).is_err());
    let mut bad = blob.clone();
    bad.push(0);
    assert!(b.read_state(&bad).is_err());
}

#[test]
fn compressible_starts_consistent_with_the_initial_motion_and_warns_about_rk4() {
    use gen::real as r;
    let mut v = values();
    v.integers[gen::integer::STRUT_FLUID] = gen::enums::fluid::COMPRESSIBLE;
    v.reals[r::S] = 0.02;
    v.reals[r::V] = 0.3;
    let m = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    let mut out = v.clone();
    m.outputs(&mut out);
    // Floating piston at α s, both chambers at the gas pressure there: no orifice force yet.
    let inc = m.strut.incompressible(0.02, 0.3, 0.0, 0.0).unwrap();
    assert_eq!(out.reals[r::STRUT_Z_FP], 0.02);
    assert_eq!(out.reals[r::STRUT_P_1], inc.p_gas);
    assert_eq!(out.reals[r::STRUT_F_DAMPING], 0.0);
    // RK4 with the default 0.1 ms step on the compressible fluid: a warning naming the limit.
    v.integers[gen::integer::SOLVER_METHOD] = gen::enums::solver_method::RK4;
    let mut log = Capture::default();
    Strut::initialize(&v, &experiment(), &mut log).unwrap();
    assert!(log.0.iter().any(|(c, s)| *c == LogCategory::Warning && s.contains("solver.h_rk4")), "{:?}", log.0);
    // Beyond the gas column at the start: an error naming the gas volume.
    v.reals[r::S] = 0.3;
    let e = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.message.contains("gas volume"), "{}", e.message);
}

/// The design's validity outputs against the closed form of the static state: the static gas
/// pressure P3φ = F_static/A_p + P_at = 918 800 Pa (eq. 2.5) and volume
/// V3φ = V_g1 (P_g1/P3φ)^(1/γ) = 1.478 l (eq. 2.7), so the compression stop d_1 reaches the end
/// of the gas column at V3φ/A_p = 0.2463 m.
#[test]
fn design_validity_outputs_turn_on_exactly_with_their_conditions() {
    use gen::boolean as b;
    let flags = |set: &dyn Fn(&mut Values)| {
        let mut v = values();
        set(&mut v);
        let m = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
        m.outputs(&mut v);
        (v.booleans[b::STRUT_STOP_BEYOND_GAS], v.booleans[b::STRUT_PRECHARGE_ABOVE_STATIC])
    };
    assert_eq!(flags(&|_| {}), (false, false));
    assert_eq!(flags(&|v| v.reals[gen::real::STRUT_P_G1] = 918_900.0), (false, true));
    assert_eq!(flags(&|v| v.reals[gen::real::STRUT_P_G1] = 918_700.0), (false, false));
    assert_eq!(flags(&|v| v.reals[gen::real::STRUT_D_1] = 0.25), (true, false));
    assert_eq!(flags(&|v| v.reals[gen::real::STRUT_D_1] = 0.24), (false, false));
    // The outputs stay as they are while the strut moves (conditions of the parameters).
    let mut v = values();
    v.reals[gen::real::STRUT_D_1] = 0.25;
    let mut m = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    step(&mut m, &mut v, 0.0, 0.01, [0.05, 0.5, 0.0], [0.0; 3], &mut Capture::default()).unwrap();
    assert!(v.booleans[b::STRUT_STOP_BEYOND_GAS] && !v.booleans[b::STRUT_PRECHARGE_ABOVE_STATIC]);
}

#[test]
fn kinematic_input_extrapolation_moves_s_along_v_and_v_along_a() {
    // Held inputs (s, v, a) = (0.01, 0.2, 3) over h = 0.01: kinematic gives at the step's end
    // s = 0.01 + 0.2 h, v = 0.2 + 3 h (ds/dt = v, dv/dt = a), whatever derivatives the host set;
    // hold keeps them.
    let h = 0.01;
    let u = [0.01, 0.2, 3.0];
    let mut v = values();
    let mut held = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    step(&mut held, &mut v, 0.0, h, u, [0.0; 3], &mut Capture::default()).unwrap();
    assert_eq!((v.reals[gen::real::STRUT_S], v.reals[gen::real::STRUT_V]), (u[0], u[1]));
    let mut v = values();
    v.integers[gen::integer::INPUT_EXTRAPOLATION] = gen::enums::input_extrapolation::KINEMATIC;
    let mut kin = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    step(&mut kin, &mut v, 0.0, h, u, [5.0, -7.0, 0.0], &mut Capture::default()).unwrap();
    assert!((v.reals[gen::real::STRUT_S] - (u[0] + u[1] * h)).abs() < 1e-16);
    assert!((v.reals[gen::real::STRUT_V] - (u[1] + u[2] * h)).abs() < 1e-15);
    // The force is the strut's at the extrapolated motion (eq. 2.38 through `incompressible`).
    let f = kin.strut.incompressible(u[0] + u[1] * h, u[1] + u[2] * h, u[2], 0.0).unwrap().f;
    assert_eq!(v.reals[gen::real::STRUT_F], f);
}

#[test]
fn unknown_input_extrapolation_code_is_refused_by_name() {
    let mut v = values();
    v.integers[gen::integer::INPUT_EXTRAPOLATION] = 0;
    let e = Strut::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.to_string().contains("input_extrapolation = 0") && e.to_string().contains("kinematic"), "{e}");
}

/// Every real output's derivative against central differences of the output along a simulated
/// trajectory ([`crate::models::rate_check`]): s a cubic in t, its rate and acceleration as
/// inputs with their derivatives, outside the friction band and the stops at t = 0.31 s. (A
/// cubic: its jerk is constant, the derivative of `a` the same at every point.)
fn output_derivatives_match_the_trajectory(fluid: i32) {
    use crate::models::rate_check::{along_trajectory, assert_all};
    use gen::real as r;
    let mut v = values();
    v.integers[gen::integer::STRUT_FLUID] = fluid;
    v.reals[r::STRUT_F_CF] = 20.0; // the floating piston's friction enters the rates too
    let inputs = |t: f64, v: &mut Values, d: &mut [f64]| {
        let u = [0.02 + 0.1 * t - 0.2 * t * t + 0.3 * t.powi(3), 0.1 - 0.4 * t + 0.9 * t * t, -0.4 + 1.8 * t];
        let du = [u[1], u[2], 1.8];
        for (k, slot) in [r::S, r::V, r::A].into_iter().enumerate() {
            (v.reals[slot], d[slot]) = (u[k], du[k]);
        }
    };
    let delta = 1e-5;
    let samples = along_trajectory::<Strut>(&v, &inputs, 0.31, 1e-3, delta, 1e-12);
    assert_all(&format!("fluid {fluid}"), &samples, delta, 1e-6);
    // The FMU's outputs move: a check that cannot pass on zeros.
    assert!(samples.iter().filter(|x| x.exact.abs() > 1.0).count() >= 5);
}

#[test]
fn output_derivatives_are_exact_incompressible() {
    output_derivatives_match_the_trajectory(gen::enums::fluid::INCOMPRESSIBLE);
}

#[test]
fn output_derivatives_are_exact_compressible() {
    output_derivatives_match_the_trajectory(gen::enums::fluid::COMPRESSIBLE);
}

/// An input derivative set after a step, with no step since, moves the output derivatives by
/// the chain rule: on the cubic motion above, ȧ changes from 1.8 to −5 m/s³ at t = 0.31 s; the
/// incompressible strut's force feels a through the fluid's inertia.
#[test]
fn output_derivatives_follow_an_input_derivative_set_after_the_step() {
    use crate::models::rate_check::{assert_follows_input_derivative, run_to};
    use gen::real as r;
    let mut v = values();
    v.integers[gen::integer::STRUT_FLUID] = gen::enums::fluid::INCOMPRESSIBLE;
    let inputs = |t: f64, v: &mut Values, d: &mut [f64]| {
        let u = [0.02 + 0.1 * t - 0.2 * t * t + 0.3 * t.powi(3), 0.1 - 0.4 * t + 0.9 * t * t, -0.4 + 1.8 * t];
        let du = [u[1], u[2], 1.8];
        for (k, slot) in [r::S, r::V, r::A].into_iter().enumerate() {
            (v.reals[slot], d[slot]) = (u[k], du[k]);
        }
    };
    let (m, v, ders) = run_to::<Strut>(&v, &inputs, 0.31, 1e-3, 1e-12);
    let moved = assert_follows_input_derivative(&m, &v, &ders, r::A, -5.0, 1e-4, 1e-9);
    assert!(moved >= 1, "no output derivative depends on the derivative of a");
}
