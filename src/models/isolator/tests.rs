use super::*;
use crate::model::{InputSignal, Values};
use crate::models::strut::tests::{experiment, Capture};
use crate::physics::excitation::BaseMotion;

fn values() -> Values {
    Values::from_start(&gen::INFO)
}

fn run(v: &mut Values, t_end: f64, h: f64, mut each: impl FnMut(f64, &Values)) -> Isolator {
    let mut m = Isolator::initialize(v, &experiment(), &mut Capture::default()).unwrap();
    m.outputs(v);
    let ders = vec![0.0; v.reals.len()];
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        let inputs = InputSignal { t_c: t, reals: &v.reals.clone(), ders: &ders };
        m.do_step(t, h, &v.clone(), &inputs, &mut Capture::default()).unwrap();
        m.outputs(v);
        each(t + h, v);
    }
    m
}

#[test]
fn default_experiment_runs_ten_seconds_and_matches_the_physics() {
    let mut v = values();
    let mut peak: f64 = 0.0;
    run(&mut v, 10.0, 0.01, |_, v| peak = peak.max(v.reals[gen::real::Z_P].abs()));
    use gen::real as r;
    let z = v.reals[r::Z_P];
    // The physics integrated directly with the same settings (the FMU's default h_max; the
    // analytic excitation makes every call continue the same system).
    let iso =
        IsolatorPhysics::new(500.0, &crate::physics::strut::StrutParams::default(), Spring::Hydropneumatic).unwrap().0;
    let exc = Excitation::Harmonic { z: 0.05, f: 1.0, t_0: 0.0 };
    let sys = Isolator1Dof::new(&iso, &exc);
    let h_max = v.reals[gen::real::SOLVER_H_MAX];
    let s = Settings { rtol: 1e-6, h_max, same_system: true, ..Settings::default() };
    let mut st = SolverState::new(0.0, [0.0; 2]);
    for k in 1..=1000 {
        st.integrate_to(&sys, &s, k as f64 * 0.01).unwrap();
    }
    assert!((z - st.y[0]).abs() < 1e-12, "{z} vs {}", st.y[0]);
    // Near resonance: the mass moves more than the base.
    assert!(peak > 0.07, "peak {peak}");
    assert!((v.reals[r::Z_BASE] - exc.at(10.0).z).abs() < 1e-15);
    assert!((v.reals[r::STRUT_S] - (v.reals[r::Z_BASE] - z)).abs() < 1e-15);
    // M a_p is the dynamic strut force.
    assert!((500.0 * v.reals[r::A_P] - (v.reals[r::STRUT_F] - 4905.0)).abs() < 1e-6);
}

#[test]
fn strut_fmu_driven_by_the_isolators_relative_motion_reproduces_its_force() {
    use crate::models::strut::{gen as sg, Strut};
    for m_fp in [0.0, 1.0] {
        let mut v = values();
        v.reals[gen::real::STRUT_M_FP] = m_fp;
        let mut sv = Values::from_start(&sg::INFO);
        sv.reals[sg::real::STRUT_M_FP] = m_fp;
        let strut = Strut::initialize(&sv, &experiment(), &mut Capture::default()).unwrap();
        let mut worst: f64 = 0.0;
        run(&mut v, 3.0, 0.01, |_, v| {
            use gen::real as r;
            let (s, vel) = (v.reals[r::Z_BASE] - v.reals[r::Z_P], v.reals[r::V_BASE] - v.reals[r::V_P]);
            let a = v.reals[r::A_BASE] - v.reals[r::A_P];
            sv.reals[sg::real::S] = s;
            sv.reals[sg::real::V] = vel;
            sv.reals[sg::real::A] = a;
            strut.outputs(&mut sv);
            // The strut FMU's cylinder is inertial; the isolator's rides on the base: the
            // floating piston's inertia differs by α M_fp a_o (N7).
            let expected = v.reals[r::STRUT_F] + m_fp * v.reals[r::A_BASE];
            worst = worst.max((sv.reals[sg::real::STRUT_F] - expected).abs());
        });
        assert!(worst < 1e-8, "M_fp = {m_fp}: {worst:e} N");
    }
}

#[test]
fn compressible_linear_and_rk4_variants_run() {
    use gen::enums;
    for (fluid, spring, method) in [
        (enums::fluid::COMPRESSIBLE, enums::spring::HYDROPNEUMATIC, enums::solver_method::ADAPTIVE),
        (enums::fluid::INCOMPRESSIBLE, enums::spring::LINEAR, enums::solver_method::ADAPTIVE),
        (enums::fluid::INCOMPRESSIBLE, enums::spring::HYDROPNEUMATIC, enums::solver_method::RK4),
    ] {
        let mut v = values();
        v.integers[gen::integer::STRUT_FLUID] = fluid;
        v.integers[gen::integer::SPRING] = spring;
        v.integers[gen::integer::SOLVER_METHOD] = method;
        let mut peak: f64 = 0.0;
        run(&mut v, 3.0, 0.01, |_, v| peak = peak.max(v.reals[gen::real::Z_P].abs()));
        assert!(peak > 0.05 && peak < 0.2, "{fluid} {spring} {method}: {peak}");
    }
}

#[test]
fn input_excitation_follows_the_inputs_and_derivatives() {
    use gen::real as r;
    let mut v = values();
    v.integers[gen::integer::EXCITATION_KIND] = gen::enums::excitation_kind::INPUT;
    let mut m = Isolator::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    let exc = Excitation::RoundedStep { z: 0.05, nu: 15.0, omega_o: 7.9159, t_0: 0.0 };
    let mut ders = vec![0.0; v.reals.len()];
    for k in 0..100 {
        let t = k as f64 * 0.01;
        let b = exc.at(t);
        v.reals[r::Z_O] = b.z;
        v.reals[r::V_O] = b.v;
        v.reals[r::A_O] = b.a;
        ders[r::Z_O] = b.v;
        ders[r::V_O] = b.a;
        let inputs = InputSignal { t_c: t, reals: &v.reals.clone(), ders: &ders };
        m.do_step(t, 0.01, &v.clone(), &inputs, &mut Capture::default()).unwrap();
        m.outputs(&mut v);
        // After the step the base is the input extrapolated to the step's end.
        assert!((v.reals[r::Z_BASE] - (b.z + 0.01 * b.v)).abs() < 1e-15);
    }
    // The mass has followed the 5 cm step up.
    assert!(v.reals[r::Z_P] > 0.03, "{}", v.reals[r::Z_P]);
    let var = gen::INFO.lookup(gen::vr::Z_P).unwrap();
    let d = m.output_derivative(var, &v, &ders).unwrap();
    assert!((d - v.reals[r::V_P]).abs() < 1e-6 * (1.0 + d.abs()), "{d} vs {}", v.reals[r::V_P]);
}

#[test]
fn state_round_trip_continues_identically() {
    let mut v = values();
    v.integers[gen::integer::STRUT_FLUID] = gen::enums::fluid::COMPRESSIBLE;
    let mut a = Isolator::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    let ders = vec![0.0; v.reals.len()];
    let mut va = v.clone();
    let stepper = |m: &mut Isolator, vals: &mut Values, t: f64| {
        let inputs = InputSignal { t_c: t, reals: &vals.reals.clone(), ders: &ders };
        m.do_step(t, 0.01, &vals.clone(), &inputs, &mut Capture::default()).unwrap();
        m.outputs(vals);
    };
    for k in 0..50 {
        stepper(&mut a, &mut va, k as f64 * 0.01);
    }
    let mut blob = Vec::new();
    a.write_state(&mut blob);
    let mut b = Isolator::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    b.read_state(&blob).unwrap();
    let mut vb = va.clone();
    for k in 50..100 {
        stepper(&mut a, &mut va, k as f64 * 0.01);
        stepper(&mut b, &mut vb, k as f64 * 0.01);
    }
    assert_eq!(va, vb);
    // A blob of the 1-DOF variant does not restore into the compressible one.
    let one = Isolator::initialize(&values(), &experiment(), &mut Capture::default()).unwrap();
    let mut blob1 = Vec::new();
    one.write_state(&mut blob1);
    assert!(b.read_state(&blob1).is_err());
}

#[test]
fn invalid_excitation_parameters_are_named() {
    let mut v = values();
    v.reals[gen::real::EXCITATION_F] = 0.0;
    let e = Isolator::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.message.contains("excitation.f = 0"), "{}", e.message);
    let mut v = values();
    v.reals[gen::real::M] = 0.0;
    let e = Isolator::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.message.contains("parameter M = 0"), "{}", e.message);
}

#[test]
fn rk4_beyond_the_compressible_stability_limit_warns() {
    use crate::model::LogCategory;
    let z_p_at_2s = |method: i32, h_rk4: f64, log: &mut Capture| {
        let mut v = values();
        v.integers[gen::integer::STRUT_FLUID] = gen::enums::fluid::COMPRESSIBLE;
        v.integers[gen::integer::SOLVER_METHOD] = method;
        v.reals[gen::real::SOLVER_H_RK4] = h_rk4;
        let mut m = Isolator::initialize(&v, &experiment(), log).unwrap();
        let ders = vec![0.0; v.reals.len()];
        for k in 0..200 {
            let t = k as f64 * 0.01;
            let inputs = InputSignal { t_c: t, reals: &v.reals.clone(), ders: &ders };
            m.do_step(t, 0.01, &v.clone(), &inputs, &mut Capture::default()).unwrap();
        }
        m.outputs(&mut v);
        v.reals[gen::real::Z_P]
    };
    use gen::enums::solver_method::{ADAPTIVE, RK4};
    let reference = z_p_at_2s(ADAPTIVE, 1e-4, &mut Capture::default());
    // The default h_rk4 = 0.1 ms is far beyond the laminar orifice's limit (7.6e-7 s): the
    // chamber pressures chatter and z_p is percent-wrong. The warning says so.
    let mut log = Capture::default();
    let coarse = z_p_at_2s(RK4, 1e-4, &mut log);
    assert!(log.0.iter().any(|(c, s)| *c == LogCategory::Warning && s.contains("stability limit")), "{:?}", log.0);
    assert!((coarse - reference).abs() > 0.01 * reference.abs(), "{coarse} vs {reference}");
    // Within the limit: no warning, and RK4 agrees with the adaptive method.
    let mut log = Capture::default();
    let fine = z_p_at_2s(RK4, 5e-7, &mut log);
    assert!(log.0.is_empty(), "{:?}", log.0);
    assert!((fine - reference).abs() < 1e-6, "{fine} vs {reference}");
}

/// With the base at rest (inputs held at 0) every variant stays exactly at rest: the outputs
/// keep their bits step after step (no drift, no decay into subnormal numbers).
#[test]
fn at_rest_the_outputs_keep_their_bits() {
    use gen::enums;
    for (fluid, spring) in [
        (enums::fluid::INCOMPRESSIBLE, enums::spring::HYDROPNEUMATIC),
        (enums::fluid::COMPRESSIBLE, enums::spring::HYDROPNEUMATIC),
        (enums::fluid::INCOMPRESSIBLE, enums::spring::LINEAR),
    ] {
        let mut v = values();
        v.integers[gen::integer::EXCITATION_KIND] = enums::excitation_kind::INPUT;
        v.integers[gen::integer::STRUT_FLUID] = fluid;
        v.integers[gen::integer::SPRING] = spring;
        let mut first = None;
        run(&mut v, 20.0, 1e-3, |_, v| {
            let bits: Vec<u64> = v.reals.iter().map(|x| x.to_bits()).collect();
            match &first {
                None => first = Some(bits),
                Some(f) => {
                    let moved: Vec<String> = gen::INFO
                        .variables
                        .iter()
                        .filter(|var| var.ty == crate::model::VarType::Real && f[var.slot] != bits[var.slot])
                        .map(|var| format!("{} {:e} -> {:e}", var.name, f64::from_bits(f[var.slot]), v.reals[var.slot]))
                        .collect();
                    assert!(moved.is_empty(), "{fluid} {spring}: {moved:?}");
                }
            }
        });
    }
}

/// An excitation beyond the strut's stroke between its stops (d_1 + d_2 = 0.2 m by default) is
/// a warning at initialization naming the parameters; the thesis's amplitudes are not.
#[test]
fn excitation_beyond_the_strut_travel_warns() {
    let warned = |z: f64| {
        let mut v = values();
        v.integers[gen::integer::EXCITATION_KIND] = gen::enums::excitation_kind::ROUNDED_STEP;
        v.reals[gen::real::EXCITATION_Z] = z;
        let mut log = Capture::default();
        Isolator::initialize(&v, &experiment(), &mut log).unwrap();
        log.0.iter().any(|(_, m)| m.contains("excitation.Z") && m.contains("strut.d_1 + strut.d_2 = 0.2 m"))
    };
    assert!(warned(5.6));
    assert!(warned(-0.25));
    assert!(!warned(-0.1));
    assert!(!warned(0.2));
}

/// `excitation.beyond_travel` is on exactly when |Z| > d_1 + d_2 (0.2 m by default) for an
/// analytic excitation, off for the base-motion inputs (no amplitude known in advance); the
/// strut's design outputs are off for the default design.
#[test]
fn excitation_beyond_travel_output_follows_its_condition() {
    use gen::{boolean as b, enums::excitation_kind as kind, integer, real as r};
    let flag = |k: i32, z: f64, d_2: f64| {
        let mut v = values();
        v.integers[integer::EXCITATION_KIND] = k;
        v.reals[r::EXCITATION_Z] = z;
        v.reals[r::STRUT_D_2] = d_2;
        let mut steps = Vec::new();
        run(&mut v, 0.05, 0.01, |_, v| steps.push(v.booleans[b::EXCITATION_BEYOND_TRAVEL]));
        assert!(steps.iter().all(|x| *x == steps[0]), "constant over the run: {steps:?}");
        assert!(!v.booleans[b::STRUT_STOP_BEYOND_GAS] && !v.booleans[b::STRUT_PRECHARGE_ABOVE_STATIC]);
        steps[0]
    };
    assert!(flag(kind::ROUNDED_STEP, 0.25, 0.1));
    assert!(flag(kind::HARMONIC, -0.21, 0.1));
    assert!(!flag(kind::HARMONIC, 0.2, 0.1));
    assert!(!flag(kind::ROUNDED_PULSE, 0.25, 0.2));
    assert!(!flag(kind::INPUT, 5.6, 0.1));
    // The default experiment (harmonic, Z = 0.05 m).
    let mut v = values();
    let mut any = false;
    run(&mut v, 1.0, 0.01, |_, v| any |= v.booleans[b::EXCITATION_BEYOND_TRAVEL]);
    assert!(!any);
}

/// The strut's design outputs in the isolator: the precharge 200 % of the Ch. 5 study is above
/// the static pressure P3φ = M g/A_p + P_at = 918 800 Pa (eq. 2.5).
#[test]
fn strut_design_outputs_in_the_isolator() {
    use gen::{boolean as b, real as r};
    let mut v = values();
    v.reals[r::STRUT_P_G1] = 1.8e6;
    run(&mut v, 0.02, 0.01, |_, _| {});
    assert!(v.booleans[b::STRUT_PRECHARGE_ABOVE_STATIC] && !v.booleans[b::STRUT_STOP_BEYOND_GAS]);
}

/// Every real output's derivative against central differences of the output along a simulated
/// trajectory ([`crate::models::rate_check`]) at t = 0.83 s of a 1 Hz, 5 cm harmonic base
/// motion, analytic or fed through the inputs with their derivatives.
///
/// δ = 10 µs with the analytic base: at 0.1 ms the compressible strut's V_gas and Q_orifice
/// exceed the Richardson bound (by up to 35 %; the chamber pressures equalise through the
/// orifice fast enough that terms beyond δ² count at that step), at 10 µs the δ² term the bound
/// assumes dominates. The base driven through the inputs: over each step the model sees the
/// inputs along their linear extrapolation, off by ½ ü τ², and the compressible strut's
/// pressures follow that error at once; `rate_check` differences over ±2δ from steps of 2δ, so
/// the error scales as δ² like the differences' truncation and stays inside the bound (the
/// difference over ±δ then deviates from the exact rate of p_1 by 1.5 % at δ = 10 µs, 1.2·10⁻⁴
/// at 1 µs: hence 1 µs here; the incompressible strut's outputs agree within 4·10⁻¹⁰).
fn output_derivatives_match_the_trajectory(spring: i32, fluid: i32, from_inputs: bool) {
    use crate::models::rate_check::{along_trajectory, assert_all};
    use gen::real as r;
    let mut v = values();
    v.integers[gen::integer::SPRING] = spring;
    v.integers[gen::integer::STRUT_FLUID] = fluid;
    v.reals[r::STRUT_F_CF] = 20.0;
    v.integers[gen::integer::EXCITATION_KIND] =
        if from_inputs { gen::enums::excitation_kind::INPUT } else { gen::enums::excitation_kind::HARMONIC };
    v.reals[r::EXCITATION_Z] = 0.05;
    v.reals[r::EXCITATION_F] = 1.0;
    let exc = Excitation::Harmonic { z: 0.05, f: 1.0, t_0: 0.0 };
    let set = |t: f64, v: &mut Values, ders: &mut [f64]| {
        let b = exc.at(t);
        (v.reals[r::Z_O], v.reals[r::V_O], v.reals[r::A_O]) = (b.z, b.v, b.a);
        (ders[r::Z_O], ders[r::V_O], ders[r::A_O]) = (b.v, b.a, exc.jerk(t));
    };
    let delta = if from_inputs { 1e-6 } else { 1e-5 };
    let samples = along_trajectory::<Isolator>(&v, &set, 0.83, 1e-2, delta, 1e-12);
    assert_all(&format!("spring {spring}, fluid {fluid}, base from inputs {from_inputs}"), &samples, delta, 1e-6);
    // The FMU's outputs move: a check that cannot pass on zeros.
    assert!(samples.iter().filter(|s| s.exact.abs() > 0.1).count() >= 8);
}

#[test]
fn output_derivatives_are_exact_incompressible() {
    use gen::enums::{fluid, spring};
    output_derivatives_match_the_trajectory(spring::HYDROPNEUMATIC, fluid::INCOMPRESSIBLE, false);
    output_derivatives_match_the_trajectory(spring::HYDROPNEUMATIC, fluid::INCOMPRESSIBLE, true);
}

#[test]
fn output_derivatives_are_exact_compressible() {
    use gen::enums::{fluid, spring};
    output_derivatives_match_the_trajectory(spring::HYDROPNEUMATIC, fluid::COMPRESSIBLE, false);
    output_derivatives_match_the_trajectory(spring::HYDROPNEUMATIC, fluid::COMPRESSIBLE, true);
}

#[test]
fn output_derivatives_are_exact_linear_spring() {
    use gen::enums::{fluid, spring};
    output_derivatives_match_the_trajectory(spring::LINEAR, fluid::INCOMPRESSIBLE, false);
    output_derivatives_match_the_trajectory(spring::LINEAR, fluid::INCOMPRESSIBLE, true);
}

/// An input derivative set after a step, with no step since, moves the output derivatives by
/// the chain rule: the base driven by the inputs (the harmonic's motion), the jerk of a_o
/// changed to 3 m/s³ at t = 0.83 s. a_base moves by exactly the change; the strut's
/// acceleration by its negative.
#[test]
fn output_derivatives_follow_an_input_derivative_set_after_the_step() {
    use crate::models::rate_check::{assert_follows_input_derivative, run_to};
    use gen::real as r;
    for fluid in [gen::enums::fluid::INCOMPRESSIBLE, gen::enums::fluid::COMPRESSIBLE] {
        let mut v = values();
        v.integers[gen::integer::STRUT_FLUID] = fluid;
        v.integers[gen::integer::EXCITATION_KIND] = gen::enums::excitation_kind::INPUT;
        let exc = Excitation::Harmonic { z: 0.05, f: 1.0, t_0: 0.0 };
        let set = |t: f64, v: &mut Values, ders: &mut [f64]| {
            let b = exc.at(t);
            (v.reals[r::Z_O], v.reals[r::V_O], v.reals[r::A_O]) = (b.z, b.v, b.a);
            (ders[r::Z_O], ders[r::V_O], ders[r::A_O]) = (b.v, b.a, exc.jerk(t));
        };
        let (m, v, ders) = run_to::<Isolator>(&v, &set, 0.83, 1e-3, 1e-10);
        let moved = assert_follows_input_derivative(&m, &v, &ders, r::A_O, 3.0, 1e-4, 1e-9);
        assert!(moved >= 1, "fluid {fluid}: no output derivative depends on the derivative of a_o");
        let d = |var: &str, ders: &[f64]| {
            let x = gen::INFO.variables.iter().find(|x| x.name == var).unwrap();
            m.output_derivative(x, &v, ders).unwrap()
        };
        let mut changed = ders.clone();
        changed[r::A_O] = 3.0;
        assert_eq!(d("a_base", &changed), 3.0);
        assert_eq!(d("a_base", &ders), exc.jerk(0.83));
    }
}
