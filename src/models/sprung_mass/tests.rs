use super::*;
use crate::model::{InputSignal, Values};
use crate::models::strut::tests::{experiment, Capture};
use gen::real as r;

fn values() -> Values {
    Values::from_start(&gen::INFO)
}

/// `n` steps of `h` from t = 0; `force(t)` is the input F set at each communication point,
/// with derivative `df`.
fn run(v: &mut Values, n: usize, h: f64, force: impl Fn(f64) -> f64, df: f64) -> SprungMass {
    let mut m = SprungMass::initialize(v, &experiment(), &mut Capture::default()).unwrap();
    for k in 0..n {
        let t = k as f64 * h;
        v.reals[r::F] = force(t);
        let mut ders = vec![0.0; v.reals.len()];
        ders[r::F] = df;
        let inputs = InputSignal { t_c: t, reals: &v.reals.clone(), ders: &ders };
        m.do_step(t, h, &v.clone(), &inputs, &mut Capture::default()).unwrap();
        m.outputs(v);
    }
    m
}

#[test]
fn rests_on_its_static_load_whatever_the_base_does() {
    let mut v = values();
    v.integers[gen::integer::EXCITATION_KIND] = gen::enums::excitation_kind::ROUNDED_STEP;
    run(&mut v, 100, 0.01, |_| 500.0 * 9.81, 0.0);
    assert_eq!((v.reals[r::Z_P], v.reals[r::V_P], v.reals[r::A_P]), (0.0, 0.0, 0.0));
    // The base moved: the strut compresses by exactly the base's motion (eq. 3.5).
    let e = Excitation::RoundedStep { z: 0.05, nu: 15.0, omega_o: 7.9159, t_0: 0.0 };
    let b = e.at(1.0);
    assert!((v.reals[r::Z_BASE] - b.z).abs() < 1e-15 && (v.reals[r::S] - b.z).abs() < 1e-15);
    assert!((v.reals[r::V] - b.v).abs() < 1e-15 && (v.reals[r::A] - b.a).abs() < 1e-15);
}

#[test]
fn falls_freely_without_strut_force() {
    let mut v = values();
    run(&mut v, 50, 0.01, |_| 0.0, 0.0);
    let t: f64 = 0.5;
    assert!((v.reals[r::Z_P] + 9.81 * t * t / 2.0).abs() < 1e-12);
    assert!((v.reals[r::V_P] + 9.81 * t).abs() < 1e-12);
    assert_eq!(v.reals[r::A_P], -9.81);
    // Harmonic base (the default): a = a_o − a_p.
    let w = 2.0 * std::f64::consts::PI;
    let a_o = -0.05 * w * w * (w * t).sin();
    assert!((v.reals[r::A] - (a_o + 9.81)).abs() < 1e-9);
}

#[test]
fn force_ramp_with_input_derivative_is_integrated_exactly() {
    // F − M g = k t over the run, given at each point with its derivative: z_p = k t³/(6M).
    let (k, m) = (600.0, 500.0);
    let mut v = values();
    run(&mut v, 40, 0.025, |t| m * 9.81 + k * t, k);
    let t: f64 = 1.0;
    assert!((v.reals[r::Z_P] - k * t * t * t / (6.0 * m)).abs() < 1e-12);
    assert!((v.reals[r::V_P] - k * t * t / (2.0 * m)).abs() < 1e-12);
    // After the step the outputs are those at its end: F extrapolated to t.
    assert!((v.reals[r::A_P] - k * t / m).abs() < 1e-12);
}

#[test]
fn base_follows_the_inputs_in_input_mode() {
    let mut v = values();
    v.integers[gen::integer::EXCITATION_KIND] = gen::enums::excitation_kind::INPUT;
    (v.reals[r::Z_O], v.reals[r::V_O], v.reals[r::A_O]) = (0.02, -0.3, 4.0);
    let m = run(&mut v, 3, 0.01, |_| 500.0 * 9.81 + 500.0, 0.0);
    let (z, vel) = (0.5 * 0.03 * 0.03, 0.03);
    assert!((v.reals[r::Z_P] - z).abs() < 1e-15 && (v.reals[r::V_P] - vel).abs() < 1e-15);
    assert_eq!((v.reals[r::Z_BASE], v.reals[r::V_BASE], v.reals[r::A_BASE]), (0.02, -0.3, 4.0));
    assert!((v.reals[r::S] - (0.02 - z)).abs() < 1e-15);
    assert!((v.reals[r::V] - (-0.3 - vel)).abs() < 1e-15);
    assert!((v.reals[r::A] - 3.0).abs() < 1e-12);
    // The time derivative of s is v (central differences of the closed form).
    let var = gen::INFO.variables.iter().find(|x| x.name == "s").unwrap();
    let ds = m.output_derivative(var, &v, &vec![0.0; v.reals.len()]).unwrap();
    assert!((ds - v.reals[r::V]).abs() < 1e-6, "{ds}");
}

#[test]
fn a_new_force_acts_at_once_on_the_accelerations() {
    // Direct feedthrough F → a_p, a without a step.
    let mut v = values();
    let m = run(&mut v, 2, 0.01, |_| 500.0 * 9.81, 0.0);
    v.reals[r::F] = 500.0 * 9.81 + 1000.0;
    m.outputs(&mut v);
    assert!((v.reals[r::A_P] - 2.0).abs() < 1e-12);
    let w = 2.0 * std::f64::consts::PI;
    assert!((v.reals[r::A] - (-0.05 * w * w * (w * 0.02).sin() - 2.0)).abs() < 1e-9);
}

#[test]
fn state_round_trips_and_corrupt_state_is_refused() {
    let mut v = values();
    let m = run(&mut v, 7, 0.01, |_| 4000.0, 0.0);
    let mut bytes = Vec::new();
    m.write_state(&mut bytes);
    let mut fresh = SprungMass::initialize(&values(), &experiment(), &mut Capture::default()).unwrap();
    fresh.read_state(&bytes).unwrap();
    assert_eq!((fresh.t, fresh.state), (m.t, m.state));
    let mut bad = bytes.clone();
    bad[8..16].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(fresh.read_state(&bad).is_err());
    assert!(fresh.read_state(&bytes[..bytes.len() - 1]).is_err());
}

#[test]
fn invalid_mass_is_refused_by_name() {
    for m in [0.0, -5.0, f64::NAN] {
        let mut v = values();
        v.reals[r::M] = m;
        let e = SprungMass::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
        assert!(e.to_string().contains("parameter M = "), "{e}");
    }
}

#[test]
fn output_derivatives_at_the_harmonic_start_are_right_sided() {
    // The harmonic starts from rest with a velocity jump at t = 0 (Ch. 3.3): over the first
    // step z_base changes at 2π f Z, not at the jump's central difference.
    let v = values();
    let m = SprungMass::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    let var = |n: &str| gen::INFO.variables.iter().find(|x| x.name == n).unwrap();
    let w = 2.0 * std::f64::consts::PI;
    let ders = vec![0.0; v.reals.len()];
    let dz = m.output_derivative(var("z_base"), &v, &ders).unwrap();
    assert!((dz - 0.05 * w).abs() < 1e-6, "{dz}");
    let dv = m.output_derivative(var("v"), &v, &ders).unwrap();
    assert!(dv.abs() < 1e-3, "{dv}");
}

#[test]
fn linear_force_extrapolation_integrates_a_ramp_exactly_after_the_first_step() {
    // F − M g = k t set at each point without its derivative. Held (hold), the mass lags the
    // ramp by a step; extrapolated along the last two points (linear), every step after the
    // first (which has no slope yet and holds F = M g) sees the exact ramp.
    let (k, m, h, n) = (600.0, 500.0, 0.025, 40);
    let force = |t: f64| m * 9.81 + k * t;
    let mut held = values();
    run(&mut held, n, h, force, 0.0);
    let mut lin = values();
    lin.integers[gen::integer::F_EXTRAPOLATION] = gen::enums::force_extrapolation::LINEAR;
    run(&mut lin, n, h, force, 0.0);
    let t = n as f64 * h;
    // At rest over [0, h]; from t = h on, F − M g = k t from rest: v = k (t² − h²)/(2M) and
    // z = k (t³ − h³)/(6M) − k h² (t − h)/(2M).
    let exact_z = k * (t * t * t - h * h * h) / (6.0 * m) - k * h * h * (t - h) / (2.0 * m);
    let exact_v = k * (t * t - h * h) / (2.0 * m);
    assert!((lin.reals[r::Z_P] - exact_z).abs() < 1e-12, "{} vs {exact_z}", lin.reals[r::Z_P]);
    assert!((lin.reals[r::V_P] - exact_v).abs() < 1e-12);
    // Held: the force lags by one step each step, a velocity deficit of k t h/(2M) or so.
    let held_v_err = (held.reals[r::V_P] - k * t * t / (2.0 * m)).abs();
    let lin_v_err = (lin.reals[r::V_P] - k * t * t / (2.0 * m)).abs();
    assert!(lin_v_err < held_v_err / 10.0, "{lin_v_err} vs {held_v_err}");
}

#[test]
fn linear_force_extrapolation_ignores_host_derivatives_and_survives_a_state_round_trip() {
    let (k, m, h) = (600.0, 500.0, 0.01);
    let force = |t: f64| m * 9.81 + k * t;
    let mut a = values();
    a.integers[gen::integer::F_EXTRAPOLATION] = gen::enums::force_extrapolation::LINEAR;
    let mut b = a.clone();
    let ma = run(&mut a, 10, h, force, 0.0);
    // A wrong host derivative changes nothing: the slope comes from the points.
    let mb = run(&mut b, 10, h, force, -1e6);
    assert_eq!((ma.state, ma.last_f), (mb.state, mb.last_f));
    // The force history is part of the state.
    let mut bytes = Vec::new();
    ma.write_state(&mut bytes);
    let mut fresh = SprungMass::initialize(&a, &experiment(), &mut Capture::default()).unwrap();
    fresh.read_state(&bytes).unwrap();
    assert_eq!(fresh.last_f, Some((9.0 * h, force(9.0 * h))));
    let mut bad = bytes.clone();
    let n = bad.len();
    bad[n - 24..n - 16].copy_from_slice(&0.5f64.to_le_bytes());
    let e = fresh.read_state(&bad).unwrap_err();
    assert!(e.to_string().contains("F_extrapolation"), "{e}");
}

#[test]
fn unknown_force_extrapolation_code_is_refused_by_name() {
    let mut v = values();
    v.integers[gen::integer::F_EXTRAPOLATION] = 3;
    let e = SprungMass::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.to_string().contains("F_extrapolation = 3") && e.to_string().contains("linear"), "{e}");
}

/// Every real output's derivative against central differences of the output along a simulated
/// trajectory ([`crate::models::rate_check`]) mid-run on each excitation (and the base inputs,
/// z_o quadratic in t, given with their derivatives), under a force ramp given with its
/// derivative; and the force's rate reaching the body's jerk exactly, ȧ_p = Ḟ/M.
#[test]
fn output_derivatives_are_exact_and_match_differences_of_the_motion() {
    use crate::models::rate_check::{along_trajectory, assert_all, get};
    let (k, m) = (600.0, 500.0);
    let input = |t: f64, v: &mut Values, d: &mut [f64]| {
        (v.reals[r::F], d[r::F]) = (m * 9.81 + k * t, k);
        (v.reals[r::Z_O], v.reals[r::V_O], v.reals[r::A_O]) = (0.02 - 0.3 * t + 2.0 * t * t, -0.3 + 4.0 * t, 4.0);
        (d[r::Z_O], d[r::V_O], d[r::A_O]) = (-0.3 + 4.0 * t, 4.0, 0.0);
    };
    let delta = 1e-5;
    for kind in [1, 2, 3, 4] {
        let mut v = values();
        v.integers[gen::integer::EXCITATION_KIND] = kind;
        let s = along_trajectory::<SprungMass>(&v, &input, 0.07, 0.01, delta, 1e-6);
        assert_all(&format!("excitation kind {kind}"), &s, delta, 1e-6);
        assert_eq!(get(&s, "a_p").exact, k / m);
        assert!(s.iter().filter(|x| x.exact.abs() > 0.1).count() >= 4, "kind {kind}: the outputs move");
    }
}

/// An input derivative set after a step, with no step since, moves the output derivatives by
/// the chain rule: Ḟ changed to −2000 N/s moves ȧ_p by ΔḞ/M and ȧ (= ȧ_o − ȧ_p) by its
/// negative; the base inputs' jerk changed moves ȧ_base.
#[test]
fn output_derivatives_follow_an_input_derivative_set_after_the_step() {
    use crate::models::rate_check::{assert_follows_input_derivative, run_to};
    let mut v = values();
    v.integers[gen::integer::EXCITATION_KIND] = gen::enums::excitation_kind::INPUT;
    let input = |t: f64, v: &mut Values, d: &mut [f64]| {
        (v.reals[r::F], d[r::F]) = (500.0 * 9.81 + 600.0 * t, 600.0);
        (v.reals[r::Z_O], v.reals[r::V_O], v.reals[r::A_O]) = (0.02 - 0.3 * t + 2.0 * t * t, -0.3 + 4.0 * t, 4.0);
        (d[r::Z_O], d[r::V_O], d[r::A_O]) = (-0.3 + 4.0 * t, 4.0, 0.0);
    };
    let (m, v, ders) = run_to::<SprungMass>(&v, &input, 0.07, 0.01, 1e-6);
    assert_eq!(assert_follows_input_derivative(&m, &v, &ders, r::F, -2000.0, 1.0, 1e-9), 2);
    assert_eq!(assert_follows_input_derivative(&m, &v, &ders, r::A_O, 7.0, 1e-6, 1e-9), 2);
    let var = gen::INFO.variables.iter().find(|x| x.name == "a_p").unwrap();
    let mut changed = ders.clone();
    changed[r::F] = -2000.0;
    assert_eq!(m.output_derivative(var, &v, &changed), Some(-2000.0 / 500.0));
}
