use super::*;
use crate::model::{Causality, NoLog, Values, VarType};
use gen::{enums, integer};

fn experiment() -> Experiment {
    Experiment { start_time: 0.0, tolerance: 1e-6, stop_time: None, resource_dir: None }
}

fn values() -> Values {
    Values::from_start(&gen::INFO)
}

fn run(values: &Values, t_end: f64, h: f64) -> (Vehicle, Values) {
    let mut m = Vehicle::initialize(values, &experiment(), &mut NoLog).unwrap();
    let ders = vec![0.0; values.reals.len()];
    let mut v = values.clone();
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        let inputs = InputSignal { t_c: t, reals: &values.reals, ders: &ders };
        m.do_step(t, h, values, &inputs, &mut NoLog).unwrap();
    }
    m.outputs(&mut v);
    (m, v)
}

struct Collect(Vec<String>);
impl Log for Collect {
    fn log(&mut self, _: crate::model::LogCategory, message: &str) {
        self.0.push(message.to_string());
    }
}

#[test]
fn large_arm_rotation_and_cavitation_warn_once_per_run() {
    // 0.3048 m bump at 4.17 m/s, hydropneumatic vehicle: station 3's arm turns ~0.72 rad
    // (N20) and strut 1's chamber I falls below zero absolute pressure on rebound (N21).
    let mut v = values();
    v.integers[integer::STATION_1_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.integers[integer::STATION_5_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.reals[real::TERRAIN_R_B] = 0.3048;
    let mut log = Collect(Vec::new());
    let mut m = Vehicle::initialize(&v, &experiment(), &mut log).unwrap();
    let ders = vec![0.0; v.reals.len()];
    let mut max_theta: f64 = 0.0;
    let mut large_steps = [0usize; N_STATIONS];
    let mut out = v.clone();
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
        m.do_step(t, 1e-3, &v, &inputs, &mut log).unwrap();
        m.outputs(&mut out);
        max_theta = max_theta.max(out.reals[real::STATION_3_THETA].abs());
        // station[i].large_angle is on exactly while |theta_i| > 0.6 rad.
        for (i, n) in large_steps.iter_mut().enumerate() {
            let large = out.reals[real::STATION_THETA[i]].abs() > 0.6;
            assert_eq!(out.booleans[gen::boolean::STATION_LARGE_ANGLE[i]], large, "station {} at t = {t}", i + 1);
            *n += large as usize;
        }
    }
    assert!(max_theta > THETA_WARN, "{max_theta}");
    assert!(large_steps[2] > 0, "{large_steps:?}");
    let theta_warnings = log.0.iter().filter(|m| m.contains("small-angle")).count();
    let cavitation_warnings = log.0.iter().filter(|m| m.contains("cavitate")).count();
    assert_eq!(theta_warnings, 1, "{:?}", log.0);
    assert_eq!(cavitation_warnings, 1, "{:?}", log.0);
}

#[test]
fn the_fmi_layer_accepts_the_model() {
    let m = crate::fmi2::factory::<Vehicle>();
    assert_eq!(m.info().identifier, "TrackedVehicle");
    // station[i].cavitation, station[i].large_angle and the strut design's four conditions
    // (stop_beyond_gas, precharge_above_static, chamber_1_can_empty, chamber_2_can_empty).
    assert_eq!(m.info().n_booleans, 5 * 6);
}

#[test]
fn bad_station_kind_is_an_error_naming_it() {
    let mut v = values();
    v.integers[integer::STATION_4_KIND] = 7;
    let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().unwrap();
    assert!(e.message.contains("station[4].kind = 7"), "{}", e.message);
}

#[test]
fn bad_orifice_factor_is_an_error_naming_it() {
    let mut v = values();
    v.integers[integer::STATION_1_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.reals[real::STATION_1_U_ORIFICE] = 0.0;
    let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().unwrap();
    assert!(e.message.contains("station[1].u_orifice"), "{}", e.message);
    let var = gen::INFO.lookup(gen::vr::STATION_2_U_ORIFICE).unwrap();
    assert!(Vehicle::check_set_real(var, -0.5).is_err());
    assert!(Vehicle::check_set_real(var, f64::NAN).is_err());
    assert!(Vehicle::check_set_real(var, 0.5).is_ok());
}

#[test]
fn compressible_strut_without_mass_is_an_error_naming_it() {
    let mut v = values();
    v.integers[integer::STATION_5_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.integers[integer::STRUT_FLUID] = enums::fluid::COMPRESSIBLE;
    v.reals[real::STRUT_M_FP] = 0.0;
    let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().unwrap();
    assert!(e.message.contains("strut.M_fp"), "{}", e.message);
}

#[test]
fn singular_mass_matrix_is_an_error_naming_the_cause() {
    let mut v = values();
    v.reals[real::HULL_J_H] = 0.0;
    let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().unwrap();
    assert!(e.message.contains("hull.J_h") && e.message.contains("singular"), "{}", e.message);
}

/// The default experiment (0.2032 m bump, torsion bars): `station[i].large_angle` is on exactly
/// at the steps where |theta_i| > 0.6 rad, and some step has it exactly when the small-angle
/// warning is logged. (The undamped middle stations of this run do pass 0.6 rad, N20: station 4
/// from t = 1.072 s, where a strict master stopped on the former warning status.)
#[test]
fn large_angle_outputs_match_their_condition_in_the_default_experiment() {
    let v = values();
    let mut log = Collect(Vec::new());
    let mut m = Vehicle::initialize(&v, &experiment(), &mut log).unwrap();
    let ders = vec![0.0; v.reals.len()];
    let mut out = v.clone();
    let mut any = false;
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
        m.do_step(t, 1e-3, &v, &inputs, &mut log).unwrap();
        m.outputs(&mut out);
        for i in 0..N_STATIONS {
            let large = out.reals[real::STATION_THETA[i]].abs() > 0.6;
            assert_eq!(out.booleans[gen::boolean::STATION_LARGE_ANGLE[i]], large, "station {} at t = {t}", i + 1);
            any |= large;
        }
    }
    assert_eq!(any, log.0.iter().any(|m| m.contains("small-angle")), "{:?}", log.0);
}

#[test]
fn default_experiment_runs_the_classic_bump() {
    // 0.2032 m bump at 4.17 m/s, x_o = 2.5 m: wheel 1 reaches the bump centre at 0.5995 s.
    let (m, out) = run(&values(), 0.6, 1e-3);
    assert!((out.reals[real::X] - 2.502).abs() < 1e-9, "x = {}", out.reals[real::X]);
    assert!(out.reals[real::WHEEL_1_Y_R] > 0.2, "{}", out.reals[real::WHEEL_1_Y_R]);
    assert!(out.reals[real::WHEEL_1_Y] > 0.05, "wheel 1 rides up: {}", out.reals[real::WHEEL_1_Y]);
    assert_eq!(out.reals[real::WHEEL_5_Y_R], 0.0);
    assert!(m.time() == 0.6 || (m.time() - 0.6).abs() < 1e-12);
    // Damper at station 1 pushes: force along the axis is reported, bare bars report 0.
    assert!(out.reals[real::STATION_1_F].abs() > 1.0);
    assert_eq!(out.reals[real::STATION_3_F], 0.0);
}

#[test]
fn state_serialization_round_trip_continues_bit_identically() {
    let mut v = values();
    v.integers[integer::STATION_1_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.integers[integer::STATION_5_KIND] = enums::station_kind::HYDROPNEUMATIC;
    let (mut a, _) = run(&v, 0.55, 1e-3);
    let mut blob = Vec::new();
    a.write_state(&mut blob);
    let mut b = Vehicle::initialize(&v, &experiment(), &mut NoLog).unwrap();
    b.read_state(&blob).unwrap();
    let ders = vec![0.0; v.reals.len()];
    for k in 0..50 {
        let t = 0.55 + k as f64 * 1e-3;
        let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
        a.do_step(t, 1e-3, &v, &inputs, &mut NoLog).unwrap();
        b.do_step(t, 1e-3, &v, &inputs, &mut NoLog).unwrap();
    }
    assert_eq!(a.state(), b.state());
    // The ride filters and metrics travel with the state: every output the same bits.
    let (mut oa, mut ob) = (v.clone(), v.clone());
    a.outputs(&mut oa);
    b.outputs(&mut ob);
    assert!(oa.reals[real::RIDE_A_WZ_OVERALL] > 0.0 && oa.reals[real::RIDE_VDV_Z] > 0.0);
    assert_eq!(
        oa.reals.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        ob.reals.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    assert!(b.read_state(&blob[..blob.len() - 3]).is_err());
    // A ride metric no run can reach (the pitch channel's sample count 0.5) is refused by name.
    let mut bad = blob.clone();
    let at = bad.len() - 4 * 8;
    bad[at..at + 8].copy_from_slice(&0.5f64.to_le_bytes());
    let e = b.read_state(&bad).unwrap_err();
    assert!(e.message.contains("ride"), "{}", e.message);
}

/// Hull bounce, pitch and wheel 1 every 10 ms over the 0.3048 m bump at 6.94 m/s, for
/// communication step `h` and tolerance `rtol`.
fn bump_trajectory(kinds: [i32; 5], h: f64, rtol: f64) -> Vec<[f64; 3]> {
    let mut v = values();
    for (slot, k) in gen::integer::STATION_KIND.iter().zip(kinds) {
        v.integers[*slot] = k;
    }
    v.reals[real::TERRAIN_R_B] = 0.3048;
    v.reals[real::V_X] = 6.94;
    let exp = Experiment { tolerance: rtol, ..experiment() };
    let mut m = Vehicle::initialize(&v, &exp, &mut NoLog).unwrap();
    let ders = vec![0.0; v.reals.len()];
    let mut out = v.clone();
    let per = (0.01 / h).round() as usize;
    let mut traj = Vec::new();
    for k in 0..(2.0 / h).round() as usize {
        let t = k as f64 * h;
        let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
        m.do_step(t, h, &v, &inputs, &mut NoLog).unwrap();
        if (k + 1) % per == 0 {
            m.outputs(&mut out);
            traj.push([out.reals[real::Y_H], out.reals[real::PHI_H], out.reals[real::WHEEL_1_Y]]);
        }
    }
    traj
}

/// A run whose forward speed is set anew at every communication step, as a driveline FMU
/// would, with the derivative `dv_x` passed as the input derivative (0: none, the speed
/// held over the step): outputs every 10 ms and the solver's counters.
fn driven_run(v: &Values, speed: impl Fn(f64) -> f64, dv_x: f64, t_end: f64) -> (Vec<Vec<f64>>, Stats) {
    let h = 1e-3;
    let mut v = v.clone();
    let mut m = Vehicle::initialize(&v, &experiment(), &mut NoLog).unwrap();
    let mut ders = vec![0.0; v.reals.len()];
    ders[real::V_X] = dv_x;
    let mut out = v.clone();
    let mut traj = Vec::new();
    for k in 0..(t_end / h).round() as usize {
        let t = k as f64 * h;
        v.reals[real::V_X] = speed(t);
        let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
        m.do_step(t, h, &v, &inputs, &mut NoLog).unwrap();
        if (k + 1) % 10 == 0 {
            m.outputs(&mut out);
            traj.push(out.reals.clone());
        }
    }
    (traj, m.solver_stats())
}

#[test]
fn a_driveline_speed_does_not_restart_the_integration_where_it_cannot_matter() {
    // Harmonic terrain (time-based, the same at every wheel): the speed changes only the
    // distance travelled, so the motion is bit for bit that of a constant speed, and the
    // integration continues across the communication points.
    let mut v = values();
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::HARMONIC;
    v.reals[real::TERRAIN_Y] = 0.02;
    v.reals[real::TERRAIN_F] = 2.0;
    let (steady, s0) = driven_run(&v, |_| 4.17, 0.0, 2.0);
    let (driven, s1) = driven_run(&v, |t| 4.17 + 2.0 * t + 0.3 * (7.0 * t).sin(), 0.0, 2.0);
    for (a, b) in steady.iter().zip(&driven) {
        for var in gen::INFO.variables.iter().filter(|var| var.ty == crate::model::VarType::Real) {
            if var.name != "x" && var.name != "v_x" {
                assert_eq!(a[var.slot].to_bits(), b[var.slot].to_bits(), "{}", var.name);
            }
        }
    }
    assert!(driven.last().unwrap()[real::X] > steady.last().unwrap()[real::X] + 3.0);
    assert_eq!(s0, s1);
    assert!(s1.interpolated_calls > 1000, "{s1:?}");
    // Over the bump the speed moves the bump under the wheels: the integration restarts at
    // every communication point while the bump is within reach, and continues once it is
    // behind the vehicle. Same motion as the speed given with its exact derivative
    // (fmi2SetRealInputDerivatives), to the tolerance.
    let mut v = values();
    v.reals[real::TERRAIN_X_O] = 1.0;
    let (driven, s) = driven_run(&v, |t| 4.17 + 0.5 * t, 0.0, 3.0);
    let (ramp, _) = driven_run(&v, |t| 4.17 + 0.5 * t, 0.5, 3.0);
    let peak = ramp.iter().map(|r| r[real::WHEEL_1_Y].abs()).fold(0.0, f64::max);
    assert!(peak > 0.1, "wheel 1 peak {peak}");
    // The held speed lags the ramp by up to one communication step (≤ 0.5 mm of travel).
    let worst =
        driven.iter().zip(&ramp).map(|(a, b)| (a[real::WHEEL_1_Y] - b[real::WHEEL_1_Y]).abs()).fold(0.0, f64::max);
    assert!(worst < 0.02 * peak, "{worst} of {peak}");
    assert!(s.interpolated_calls > 500, "{s:?}");
}

#[test]
fn communication_steps_agree_within_tolerance_over_the_bump() {
    // 1 ms and 10 ms steps (the integrator's steps running past the communication points,
    // the outputs interpolated) against a tight-tolerance run. Measured worst deviation at
    // rtol 1e-6: 6.5e-6 m conventional, 2.3e-6 m hydropneumatic, on motions of 0.1-0.3 m
    // (the steps stop short of the arm stops and the damper's break; without that, about
    // 2e-5 m).
    for kinds in [[2, 1, 1, 1, 2], [3, 1, 1, 1, 3]] {
        let reference = bump_trajectory(kinds, 1e-3, 1e-10);
        for h in [1e-3, 1e-2] {
            let traj = bump_trajectory(kinds, h, 1e-6);
            let worst = traj
                .iter()
                .zip(&reference)
                .flat_map(|(a, b)| (0..3).map(move |j| (a[j] - b[j]).abs()))
                .fold(0.0, f64::max);
            assert!(worst < 2e-5, "{kinds:?}, h = {h}: {worst:e}");
        }
    }
}

/// On flat ground (terrain inputs at 0) every configuration stays exactly at its static
/// state: the outputs keep their bits step after step (no drift, no decay into subnormal
/// numbers).
#[test]
fn at_rest_the_outputs_keep_their_bits() {
    for (kinds, fluid) in [
        ([2, 1, 1, 1, 2], enums::fluid::INCOMPRESSIBLE),
        ([3, 1, 1, 1, 3], enums::fluid::INCOMPRESSIBLE),
        ([3, 3, 3, 3, 3], enums::fluid::COMPRESSIBLE),
    ] {
        let mut v = values();
        for (slot, k) in gen::integer::STATION_KIND.iter().zip(kinds) {
            v.integers[*slot] = k;
        }
        v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::INPUT;
        v.integers[integer::STRUT_FLUID] = fluid;
        v.reals[real::STRUT_M_FP] = 1.0;
        let mut m = Vehicle::initialize(&v, &experiment(), &mut NoLog).unwrap();
        let ders = vec![0.0; v.reals.len()];
        let mut out = v.clone();
        m.outputs(&mut out);
        let first: Vec<u64> = out.reals.iter().map(|x| x.to_bits()).collect();
        for k in 0..2000 {
            let t = k as f64 * 1e-2;
            let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
            m.do_step(t, 1e-2, &v, &inputs, &mut NoLog).unwrap();
            m.outputs(&mut out);
            let bits: Vec<u64> = out.reals.iter().map(|x| x.to_bits()).collect();
            let moved: Vec<&str> = gen::INFO
                .variables
                .iter()
                .filter(|var| {
                    var.ty == crate::model::VarType::Real && bits[var.slot] != first[var.slot] && var.name != "x"
                })
                .map(|var| var.name)
                .collect();
            assert!(moved.is_empty(), "{kinds:?} at t = {}: {moved:?} moved", t + 1e-2);
        }
    }
}

#[test]
fn output_derivatives_match_the_motion() {
    let (m, v) = run(&values(), 0.7, 1e-3);
    let var = |vr| gen::INFO.lookup(vr).unwrap();
    let ders = vec![0.0; v.reals.len()];
    let a_h = m.output_derivative(var(gen::vr::V_H), &v, &ders).unwrap();
    assert!(
        (a_h - v.reals[real::A_H]).abs() < 1e-6 * v.reals[real::A_H].abs().max(1.0),
        "{a_h} vs {}",
        v.reals[real::A_H]
    );
    assert_eq!(m.output_derivative(var(gen::vr::Y_H), &v, &ders).unwrap(), v.reals[real::V_H]);
    assert!((m.output_derivative(var(gen::vr::X), &v, &ders).unwrap() - 4.17).abs() < 1e-12);
}

/// A vehicle with hydropneumatic stations 1 and 5 over `terrain_kind` (the bump `x_o` m ahead)
/// after 10 ms, and the inputs that continue its last step exactly.
fn continued(terrain_kind: i32, x_o: f64) -> (Vehicle, step::StepInputs, f64) {
    let mut v = values();
    v.integers[integer::STATION_1_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.integers[integer::STATION_5_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.integers[integer::TERRAIN_KIND] = terrain_kind;
    v.reals[real::TERRAIN_X_O] = x_o;
    let (m, _) = run(&v, 0.01, 1e-3);
    let t = m.time();
    let new = step::StepInputs {
        v_c: m.v_x,
        a_c: m.a_x,
        road: RoadInput { t_c: t, y: m.road.at(t), dy: m.road.dy },
        orifice: OrificeInput { t_c: t, u: m.orifice.at(t), du: m.orifice.du },
    };
    (m, new, t)
}

#[test]
fn the_restart_predicate_continues_exactly_the_same_system() {
    let h = 1e-3;
    // Bump far ahead (2.5 m): the exact continuation continues, and so does a new speed
    // (clauses 1, 2).
    let (m, new, t) = continued(enums::terrain_kind::BUMP, 2.5);
    assert!(m.continues(t, h, &new));
    assert!(m.continues(t, h, &step::StepInputs { v_c: new.v_c + 1.0, a_c: 3.0, ..new }));
    // Bump within reach: a new speed or acceleration restarts (clause 1 without 2).
    let (m, new, t) = continued(enums::terrain_kind::BUMP, 0.2);
    assert!(m.bump_near(new.v_c, new.a_c, h + m.settings.h_max));
    assert!(m.continues(t, h, &new));
    assert!(!m.continues(t, h, &step::StepInputs { v_c: new.v_c + 1e-9, ..new }));
    assert!(!m.continues(t, h, &step::StepInputs { a_c: 1e-9, ..new }));
    // Orifice factors of the hydropneumatic stations: value and derivative (clauses 3, 4);
    // those of a torsion-bar station do not enter.
    let mut o = new;
    o.orifice.u[0] += 1e-12;
    assert!(!m.continues(t, h, &o));
    let mut o = new;
    o.orifice.du[4] = 1e-3;
    assert!(!m.continues(t, h, &o));
    let mut o = new;
    o.orifice.u[2] = 0.5;
    o.orifice.du[2] = 7.0;
    assert!(m.continues(t, h, &o));
    // Terrain inputs: they enter only with terrain.kind = input (clauses 5, 6).
    let mut r = new;
    r.road.y[1] = 0.01;
    r.road.dy[3] = 0.2;
    assert!(m.continues(t, h, &r));
    let (m, new, t) = continued(enums::terrain_kind::INPUT, 2.5);
    assert!(m.continues(t, h, &new));
    let mut r = new;
    r.road.y[1] += 1e-12;
    assert!(!m.continues(t, h, &r));
    let mut r = new;
    r.road.dy[3] = 1e-6;
    assert!(!m.continues(t, h, &r));
    // An orifice factor that continues the last step's but reaches 0 within the horizon
    // (clause 7): u(t) = 1 falling at 1/(h + h_max / 2).
    let mut m = m;
    let fall = -1.0 / (h + 0.5 * m.settings.h_max);
    m.orifice = OrificeInput { t_c: t, u: [1.0; N_STATIONS], du: [fall; N_STATIONS] };
    let mut o = new;
    o.orifice = m.orifice;
    assert!(!m.continues(t, h, &o));
    m.orifice.du = [-1e-3; N_STATIONS];
    o.orifice = m.orifice;
    assert!(m.continues(t, h, &o));
}

#[test]
fn state_output_derivatives_are_the_models_own_rates() {
    // Closed forms: d/dt of y_h, phi_h, wheel[i].y is the state's rate; of v_h, omega_h,
    // wheel[i].v the accelerations the model reports (a_h, alpha_h); of x the speed. The
    // others (wheel 1 on the bump) against a one-sided difference of the outputs over the
    // next 50 and 100 µs.
    let mut v = values();
    v.integers[integer::STATION_1_KIND] = enums::station_kind::HYDROPNEUMATIC;
    let (m, out) = run(&v, 0.62, 1e-3);
    let var = |vr| gen::INFO.lookup(vr).unwrap();
    let ders = vec![0.0; out.reals.len()];
    let d = |vr| m.output_derivative(var(vr), &out, &ders).unwrap();
    assert_eq!(d(gen::vr::Y_H), out.reals[real::V_H]);
    assert_eq!(d(gen::vr::V_H), out.reals[real::A_H]);
    assert_eq!(d(gen::vr::PHI_H), out.reals[real::OMEGA_H]);
    assert_eq!(d(gen::vr::OMEGA_H), out.reals[real::ALPHA_H]);
    assert_eq!(d(gen::vr::WHEEL_3_Y), out.reals[real::WHEEL_3_V]);
    assert_eq!(d(gen::vr::DRIVER_V_Z), out.reals[real::DRIVER_A_Z]);
    for i in 0..N_STATIONS {
        let mount = m.mounts[i].vertical_acceleration(out.reals[real::A_H], out.reals[real::ALPHA_H]);
        assert_eq!(d(gen::vr::STATION_V_MOUNT[i]), mount);
    }
    let dt = 5e-5;
    let mut a = m.clone();
    let mut b = m.clone();
    let ders = vec![0.0; v.reals.len()];
    let t = m.time();
    let (mut oa, mut ob) = (out.clone(), out.clone());
    a.do_step(t, dt, &v, &InputSignal { t_c: t, reals: &v.reals, ders: &ders }, &mut NoLog).unwrap();
    b.do_step(t, 2.0 * dt, &v, &InputSignal { t_c: t, reals: &v.reals, ders: &ders }, &mut NoLog).unwrap();
    a.outputs(&mut oa);
    b.outputs(&mut ob);
    for (vr, slot) in [
        (gen::vr::WHEEL_V[0], real::WHEEL_V[0]),
        (gen::vr::STATION_THETA[2], real::STATION_THETA[2]),
        (gen::vr::STATION_S[0], real::STATION_S[0]),
        (gen::vr::STATION_V[0], real::STATION_V[0]),
        (gen::vr::STATION_V[2], real::STATION_V[2]),
        (gen::vr::WHEEL_Y_R[0], real::WHEEL_Y_R[0]),
    ] {
        // Second-order one-sided difference: (−3 f0 + 4 f1 − f2) / (2 dt).
        let fd = (-3.0 * out.reals[slot] + 4.0 * oa.reals[slot] - ob.reals[slot]) / (2.0 * dt);
        let exact = d(vr);
        assert!((exact - fd).abs() < 2e-2 * exact.abs().max(1e-2), "{}: {exact} vs {fd}", var(vr).name);
    }
}

#[test]
fn physics_errors_name_the_fmu_variables_with_their_station() {
    let hp = |v: &mut Values| {
        v.integers[integer::STATION_1_KIND] = enums::station_kind::HYDROPNEUMATIC;
    };
    type Case<'a> = (&'a dyn Fn(&mut Values), &'a str);
    let cases: [Case; 10] = [
        (&|v| v.reals[real::STATION_L[2]] = f64::NAN, "parameter station[3].L = NaN is invalid: valid range finite"),
        (&|v| v.reals[real::STATION_L_S[3]] = 1e300, "parameter station[4].L_s = 1e300 is invalid: valid range [0, "),
        (&|v| v.reals[real::STATION_L_S[1]] -= 0.5, "(parameters station[2].L, station[2].L_s, hull.H_s, arm.r_s"),
        (&|v| v.reals[real::WHEEL_M_W[1]] = -1.0, "parameter wheel[2].m_w = -1 is invalid: valid range > 0 kg"),
        (&|v| v.reals[real::TRACK_K_W] = -1.0, "parameter track.K_w = -1 is invalid"),
        (&|v| v.reals[real::TORSION_BAR_THETA_B] = -1.0, "parameter torsion_bar.theta_b = -1 is invalid"),
        (
            &|v| {
                v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::HARMONIC;
                v.reals[real::TERRAIN_F] = -1.0;
            },
            "parameter terrain.f = -1 is invalid",
        ),
        (
            &|v| {
                v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::HARMONIC;
                v.reals[real::TERRAIN_T_RAMP] = -1.0;
            },
            "parameter terrain.t_ramp = -1 is invalid",
        ),
        (
            &|v| v.reals[real::ARM_ZETA] = v.reals[real::ARM_THETA_O] - std::f64::consts::FRAC_PI_2,
            "(parameters arm.theta_o, arm.zeta)",
        ),
        (&|v| v.reals[real::STRUT_GAMMA] = 0.5, "parameter strut.gamma = 0.5 is invalid: valid range >= 1"),
    ];
    for (set, want) in cases {
        let mut v = values();
        hp(&mut v);
        set(&mut v);
        let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().unwrap();
        assert!(e.message.contains(want), "{want:?} not in {:?}", e.message);
    }
}

#[test]
fn every_physics_symbol_maps_to_its_variable() {
    // The variable holding a symbol is named by it after its prefix (hull.J_h, station[i].L).
    for name in ["M_h", "J_h", "L_cg", "H_cg", "H_s", "L_sp", "L_ID", "K_w", "K_p", "mu_s", "mu_w", "mu_ID", "R"] {
        assert!(params::variable_of(name, None).ends_with(&format!(".{name}")), "{name}");
    }
    for name in
        ["r_s", "theta_o", "lambda", "zeta", "K_t", "K_t_stop", "theta_b", "v_break", "r_B", "x_o", "Y", "f", "t_ramp"]
    {
        assert!(params::variable_of(name, None).ends_with(&format!(".{name}")), "{name}");
    }
    for name in ["C_bleed_compression", "C_bleed_extension", "C_blowoff_compression", "C_blowoff_extension"] {
        assert_eq!(params::variable_of(name, None), format!("damper.{name}"));
    }
    assert_eq!(params::variable_of("L", Some(4)), "station[5].L");
    assert_eq!(params::variable_of("L_s", Some(0)), "station[1].L_s");
    assert_eq!(params::variable_of("m_w", Some(2)), "wheel[3].m_w");
}

/// The outputs of the default experiment (0.2032 m bump at 4.17 m/s) every `h` for `n` steps,
/// with forward acceleration `dv_x` (input derivative of v_x) from v_x's start value.
fn record(v: &Values, h: f64, n: usize, dv_x: f64) -> Vec<Vec<f64>> {
    let mut m = Vehicle::initialize(v, &experiment(), &mut NoLog).unwrap();
    let mut ders = vec![0.0; v.reals.len()];
    ders[real::V_X] = dv_x;
    let mut vals = v.clone();
    let mut out = v.clone();
    let mut rec = Vec::with_capacity(n + 1);
    m.outputs(&mut out);
    rec.push(out.reals.clone());
    for k in 0..n {
        let t = k as f64 * h;
        vals.reals[real::V_X] = v.reals[real::V_X] + dv_x * t;
        let inputs = InputSignal { t_c: t, reals: &vals.reals, ders: &ders };
        m.do_step(t, h, &vals, &inputs, &mut NoLog).unwrap();
        m.outputs(&mut out);
        rec.push(out.reals.clone());
    }
    rec
}

/// Largest |rate − central difference of `of`| over the record, relative to the rate's peak
/// (`of` the time series whose derivative `rate` should be).
fn worst_difference(rec: &[Vec<f64>], h: f64, of: impl Fn(&[f64]) -> f64, rate: impl Fn(&[f64]) -> f64) -> f64 {
    let peak = rec.iter().map(|r| rate(r).abs()).fold(0.0, f64::max);
    assert!(peak > 0.0);
    (1..rec.len() - 1)
        .map(|k| (rate(&rec[k]) - (of(&rec[k + 1]) - of(&rec[k - 1])) / (2.0 * h)).abs() / peak)
        .fold(0.0, f64::max)
}

/// `station[i].v`, `station[i].v_mount`, `driver.v_z`, `driver.a_z`, `driver.a_x` on the default
/// bump run against central differences (0.1 ms) of the existing outputs `station[i].s`, `y_h`,
/// `phi_h`, `v_h`, `omega_h` and of `driver.v_z` itself, with the mounts' and the driver's
/// offsets from the parameters (hull-point motion y_h − l φ_h, A.18).
#[test]
fn rate_outputs_are_the_derivatives_of_the_existing_outputs_on_the_bump() {
    let v = values();
    let (h, n) = (1e-4, 20_000);
    let rec = record(&v, h, n, 0.0);
    let l_cg = v.reals[real::HULL_L_CG];
    let (l_d, h_d) = (v.reals[real::DRIVER_L], v.reals[real::DRIVER_H]);
    assert_eq!((l_d, h_d), (-1.5, 0.3));
    let point = |l: f64| move |r: &[f64]| r[real::Y_H] - l * r[real::PHI_H];
    let mut report = Vec::new();
    for i in 0..N_STATIONS {
        let e = worst_difference(&rec, h, |r| r[real::STATION_S[i]], |r| r[real::STATION_V[i]]);
        report.push((format!("station[{}].v", i + 1), e));
        let l = v.reals[real::STATION_L_S[i]] - l_cg;
        let e = worst_difference(&rec, h, point(l), |r| r[real::STATION_V_MOUNT[i]]);
        report.push((format!("station[{}].v_mount", i + 1), e));
    }
    report.push(("driver.v_z".into(), worst_difference(&rec, h, point(l_d), |r| r[real::DRIVER_V_Z])));
    report.push(("driver.a_z".into(), worst_difference(&rec, h, |r| r[real::DRIVER_V_Z], |r| r[real::DRIVER_A_Z])));
    let dvz = |r: &[f64]| r[real::V_H] - l_d * r[real::OMEGA_H];
    report.push(("driver.a_z (v_h, omega_h)".into(), worst_difference(&rec, h, dvz, |r| r[real::DRIVER_A_Z])));
    // Constant speed: the driver's longitudinal acceleration is the pitch term −H_d φ̈_h alone.
    let pitch_x = |r: &[f64]| -h_d * r[real::OMEGA_H];
    report.push(("driver.a_x".into(), worst_difference(&rec, h, pitch_x, |r| r[real::DRIVER_A_X])));
    eprintln!("worst |output − central difference| / peak: {report:?}");
    // The accelerations jump where a wheel meets the bump's edge or an arm stop engages: a
    // central difference straddling a jump is off by a fraction of it (measured 0.6 % of the
    // peak); the velocities are continuous (measured ≤ 1.2e-4).
    for (name, e) in &report {
        let tol = if name.starts_with("driver.a_") { 1e-2 } else { 1e-3 };
        assert!(*e < tol, "{name}: {e:e}");
    }
}

/// With the forward speed ramping (v_x's input derivative 0.8 m/s²), `driver.a_x` adds the
/// vehicle's own forward acceleration to the pitch term, exactly.
#[test]
fn driver_longitudinal_acceleration_adds_the_forward_acceleration() {
    let v = values();
    let dv = 0.8;
    let rec = record(&v, 1e-3, 1500, dv);
    let h_d = v.reals[real::DRIVER_H];
    for r in &rec[1..] {
        let want = dv - h_d * r[real::ALPHA_H];
        assert!((r[real::DRIVER_A_X] - want).abs() <= 1e-12 * want.abs().max(1.0), "{} vs {want}", r[real::DRIVER_A_X]);
        let az = r[real::A_H] - v.reals[real::DRIVER_L] * r[real::ALPHA_H];
        assert!((r[real::DRIVER_A_Z] - az).abs() <= 1e-12 * az.abs().max(1.0));
    }
}

/// `terrain.t_ramp`: the elevation under every wheel is Y (1 − cos(π t / t_ramp)) / 2 sin(2π f t)
/// while the amplitude rises and Y sin(2π f t) after it (closed form), and the motion after the
/// rise is smaller than that of the harmonic started at full amplitude (the wheel modes less excited).
#[test]
fn harmonic_terrain_rises_over_t_ramp() {
    use std::f64::consts::PI;
    let mut v = values();
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::HARMONIC;
    let (f, y, t_ramp) = (11.0, 0.025, 1.0);
    v.reals[real::TERRAIN_F] = f;
    v.reals[real::TERRAIN_Y] = y;
    let h = 1e-3;
    let abrupt = record(&v, h, 1_500, 0.0);
    v.reals[real::TERRAIN_T_RAMP] = t_ramp;
    let ramped = record(&v, h, 1_500, 0.0);
    for (k, r) in ramped.iter().enumerate() {
        let t = k as f64 * h;
        let e = if t < t_ramp { 0.5 * (1.0 - (PI * t / t_ramp).cos()) } else { 1.0 };
        let want = y * e * (2.0 * PI * f * t).sin();
        for slot in real::WHEEL_Y_R {
            assert!((r[slot] - want).abs() < 1e-15, "t = {t}: {} vs {want}", r[slot]);
        }
    }
    let swing = |rec: &[Vec<f64>]| rec[..200].iter().map(|r| r[real::WHEEL_3_Y].abs()).fold(0.0, f64::max);
    assert!(swing(&ramped) < 0.2 * swing(&abrupt), "{} vs {}", swing(&ramped), swing(&abrupt));
}

/// Harmonic terrain (in phase at every wheel, 2 Hz, 10 mm): after the transient the hull
/// motion is periodic, and the FMU's Wk-weighted r.m.s. over [6 s, 12 s] (from the overall
/// r.m.s. at both ends, ∫a_w² = T a_w,overall²) equals the closed-form weighting applied to
/// the driver's acceleration harmonic by harmonic, √(Σ |W(k f)|² a_k²/2) (a_k its Fourier
/// amplitudes at k f from the 1 ms output samples); for a sinusoid, |W(f)| a_rms.
#[test]
fn weighted_rms_of_a_periodic_hull_motion_is_the_weighting_times_its_rms() {
    use crate::physics::ride::Weighting;
    use std::f64::consts::PI;
    let mut v = values();
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::HARMONIC;
    let f = 2.0;
    v.reals[real::TERRAIN_F] = f;
    v.reals[real::TERRAIN_Y] = 0.01;
    let h = 1e-3;
    let rec = record(&v, h, 12_000, 0.0);
    let (k1, k2) = (6_000, 12_000);
    let ms = |k: usize, slot: usize| rec[k][slot].powi(2) * (k as f64 * h);
    let fmu = ((ms(k2, real::RIDE_A_WZ_OVERALL) - ms(k1, real::RIDE_A_WZ_OVERALL)) / ((k2 - k1) as f64 * h)).sqrt();
    let fmu_pitch =
        ((ms(k2, real::RIDE_ALPHA_WE_OVERALL) - ms(k1, real::RIDE_ALPHA_WE_OVERALL)) / ((k2 - k1) as f64 * h)).sqrt();
    let harmonics = |slot: usize| -> Vec<f64> {
        (1..=12)
            .map(|m| {
                let (mut a, mut b) = (0.0, 0.0);
                for (k, r) in rec.iter().enumerate().take(k2 + 1).skip(k1 + 1) {
                    let p = 2.0 * PI * m as f64 * f * k as f64 * h;
                    a += r[slot] * p.sin();
                    b += r[slot] * p.cos();
                }
                2.0 * (a * a + b * b).sqrt() / (k2 - k1) as f64
            })
            .collect()
    };
    let weighted = |amps: &[f64], w: Weighting| -> f64 {
        amps.iter().enumerate().map(|(i, a)| (w.magnitude((i + 1) as f64 * f) * a).powi(2) / 2.0).sum::<f64>().sqrt()
    };
    let az = harmonics(real::DRIVER_A_Z);
    let want = weighted(&az, Weighting::Wk);
    let fundamental = az[0].powi(2) / az.iter().map(|a| a * a).sum::<f64>();
    let pitch = harmonics(real::ALPHA_H);
    let want_pitch = weighted(&pitch, Weighting::We);
    eprintln!(
        "Wk: FMU {fmu} vs {want} ({:+.3e}); fundamental {fundamental:.4} of the power; |W(f)| a_rms = {}; \
         We: FMU {fmu_pitch} vs {want_pitch} ({:+.3e})",
        fmu / want - 1.0,
        Weighting::Wk.magnitude(f) * az[0] / 2f64.sqrt(),
        fmu_pitch / want_pitch - 1.0
    );
    assert!(fundamental > 0.95, "{fundamental}");
    assert!((fmu / want - 1.0).abs() < 2e-3, "{fmu} vs {want}");
    assert!((fmu_pitch / want_pitch - 1.0).abs() < 2e-3, "{fmu_pitch} vs {want_pitch}");
}

/// A driver's seat off the hull, or not a number, is refused naming the variable.
#[test]
fn a_driver_off_the_hull_is_an_error_naming_it() {
    for (slot, x, name) in [(real::DRIVER_L, 40.0, "driver.L"), (real::DRIVER_H, f64::NAN, "driver.H")] {
        let mut v = values();
        v.reals[slot] = x;
        let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().unwrap();
        assert!(e.message.contains(name), "{}", e.message);
    }
}
/// terrain.kind = random: wheel i sees the profile at x_start + x − (L_i − L_1), evaluated here
/// by the profile's direct sum (not the tabulated profile the FMU uses), within the tabulation's
/// stated error bound.
#[test]
fn random_terrain_under_each_wheel_at_its_spacing() {
    use crate::physics::road::{Iso8608Spec, RandomProfile, RoadClass, TabulatedProfile};
    let mut v = values();
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::RANDOM;
    v.integers[integer::TERRAIN_ISO_CLASS] = 4;
    v.integers[integer::TERRAIN_SEED] = 77;
    v.reals[real::TERRAIN_X_START] = 12.5;
    v.reals[real::V_X] = 10.0;
    let (m, out) = run(&v, 0.5, 1e-3);
    let p = RandomProfile::new(Iso8608Spec::class(RoadClass::D, 77)).unwrap();
    let (ey, _) = TabulatedProfile::new(p.clone()).error_bound();
    assert!(ey < 2e-9, "{ey:e}");
    let x = out.reals[real::X];
    assert!((x - 5.0).abs() < 1e-9);
    let l = real::STATION_L.map(|s| v.reals[s]);
    for i in 0..N_STATIONS {
        let want = p.eval(12.5 + x - (l[i] - l[0])).0;
        let got = out.reals[real::WHEEL_Y_R[i]];
        assert!((got - want).abs() <= ey + 1e-12, "wheel {}: {got} vs {want}", i + 1);
    }
    assert!(m.state().iter().all(|y| y.is_finite()));
}

#[test]
fn random_terrain_parameters_are_checked_by_name() {
    type Case<'a> = (&'a dyn Fn(&mut Values), &'a str);
    let cases: [Case; 5] = [
        (&|v| v.integers[integer::TERRAIN_ISO_CLASS] = 9, "parameter terrain.iso_class = 9 is invalid"),
        (
            &|v| v.reals[real::TERRAIN_N_MAX] = 0.005,
            "parameter terrain.n_max = 0.005 is invalid: valid range > terrain.n_min = 0.011",
        ),
        (&|v| v.reals[real::TERRAIN_N_MIN] = 0.0, "parameter terrain.n_min = 0 is invalid"),
        (
            &|v| {
                v.integers[integer::TERRAIN_ISO_CLASS] = 0;
                v.reals[real::TERRAIN_GD_N0] = -1e-6;
            },
            "parameter terrain.Gd_n0 = -1e-6 is invalid",
        ),
        (&|v| v.integers[integer::TERRAIN_SEED] = -3, "parameter terrain.seed = -3 is invalid"),
    ];
    for (set, want) in cases {
        let mut v = values();
        v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::RANDOM;
        set(&mut v);
        let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().expect(want);
        assert!(e.message.starts_with(want), "{} (wanted {want})", e.message);
    }
}

/// The bump as a measured profile (terrain.kind = table): the semicircle of terrain.r_B
/// centred terrain.x_o ahead of wheel 1, sampled at 2001 points uniform in angle (so the steep
/// edges are resolved), linear between them. The chords miss the circle by at most
/// r_B (1 − cos(Δθ/2)) ≈ r_B Δθ²/8 = 6.3e-8 m; the suspension passes a ground error to the hull
/// with a gain below 3 (its resonance peak). Both runs at tolerance 1e-10, so that the
/// integrators' global errors (the bump's breakpoints against the table's 2000 kinks: 1e-4
/// relative apart at 1e-6) stay below 1e-7 max|y_h|: |Δy_h| < 3 · 6.3e-8 m + 1e-7 max|y_h|.
#[test]
fn a_table_of_the_bump_gives_the_bump_run() {
    let (r, xo) = (0.2032, 2.5);
    let n = 2000;
    let mut text = String::from("# the thesis bump\n-5 0\n");
    for k in 0..=n {
        let th = std::f64::consts::PI * (1.0 - k as f64 / n as f64);
        text += &format!("{} {}\n", xo + r * th.cos(), (r * th.sin()).max(0.0));
    }
    text += "20 0\n";
    let dir = std::env::temp_dir().join(format!("terrain-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bump.csv");
    std::fs::write(&file, text).unwrap();
    let chord = r * (1.0 - (std::f64::consts::PI / n as f64 / 2.0).cos());
    let h = 1e-3;
    let mut bump = values();
    bump.reals[real::V_X] = 4.17;
    let mut table = bump.clone();
    table.integers[integer::TERRAIN_KIND] = enums::terrain_kind::TABLE;
    table.strings[gen::string::TERRAIN_FILE] = file.to_string_lossy().into_owned();
    let tight = Experiment { tolerance: 1e-10, ..experiment() };
    let (mut a, mut b) = (
        Vehicle::initialize(&bump, &tight, &mut NoLog).unwrap(),
        Vehicle::initialize(&table, &tight, &mut NoLog).unwrap(),
    );
    let ders = vec![0.0; bump.reals.len()];
    let (mut worst, mut amp) = (0.0f64, 0.0f64);
    let (mut oa, mut ob) = (bump.clone(), table.clone());
    for k in 0..2500 {
        let t = k as f64 * h;
        a.do_step(t, h, &bump, &InputSignal { t_c: t, reals: &bump.reals, ders: &ders }, &mut NoLog).unwrap();
        b.do_step(t, h, &table, &InputSignal { t_c: t, reals: &table.reals, ders: &ders }, &mut NoLog).unwrap();
        a.outputs(&mut oa);
        b.outputs(&mut ob);
        worst = worst.max((oa.reals[real::Y_H] - ob.reals[real::Y_H]).abs());
        amp = amp.max(oa.reals[real::Y_H].abs());
    }
    let tol = 3.0 * chord + 1e-7 * amp;
    eprintln!("table vs bump: max |dy_h| = {worst:e} m (tolerance {tol:e}, max |y_h| {amp:e} m)");
    assert!(amp > 0.01, "the bump moves the hull");
    assert!(worst < tol, "{worst:e} vs {tol:e}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_table_files_are_named() {
    let dir = std::env::temp_dir().join(format!("terrain-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    };
    let unsorted = write("unsorted.txt", "0 0\n2 0.1\n1 0\n");
    let word = write("word.txt", "0 0\n1 high\n");
    let missing = dir.join("missing.csv").to_string_lossy().into_owned();
    let cases = [
        (missing.clone(), format!("parameter terrain.file = \"{missing}\": cannot read road profile {missing}: ")),
        (
            unsorted.clone(),
            format!("parameter terrain.file = \"{unsorted}\": road profile line 3: distance 1 m is less than 2 m"),
        ),
        (
            word.clone(),
            format!("parameter terrain.file = \"{word}\": road profile line 2: elevation \"high\" is not a number"),
        ),
        (String::new(), "parameter terrain.file is empty".to_string()),
    ];
    for (file, want) in cases {
        let mut v = values();
        v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::TABLE;
        v.strings[gen::string::TERRAIN_FILE] = file;
        let e = Vehicle::initialize(&v, &experiment(), &mut NoLog).err().expect(&want);
        assert!(e.message.starts_with(&want), "{} (wanted {want})", e.message);
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A bare file name is looked up in the FMU's resources/ folder first.
#[test]
fn a_file_name_is_found_in_the_resources_folder() {
    let dir = std::env::temp_dir().join(format!("terrain-res-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("ramp.csv"), "0 0\n10 1\n").unwrap();
    let mut v = values();
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::TABLE;
    v.strings[gen::string::TERRAIN_FILE] = "ramp.csv".into();
    v.reals[real::TERRAIN_X_START] = 5.0;
    let exp = Experiment { resource_dir: Some(dir.as_path().into()), ..experiment() };
    let m = Vehicle::initialize(&v, &exp, &mut NoLog).unwrap();
    let mut out = v.clone();
    m.outputs(&mut out);
    // Wheel 1 at 5 m on a 0.1 m/m ramp; wheel 3 at 5 − (L_3 − L_1).
    assert!((out.reals[real::WHEEL_Y_R[0]] - 0.5).abs() < 1e-12);
    let l = real::STATION_L.map(|s| v.reals[s]);
    assert!((out.reals[real::WHEEL_Y_R[2]] - 0.1 * (5.0 - (l[2] - l[0]))).abs() < 1e-12);
    assert!(Vehicle::initialize(&v, &experiment(), &mut NoLog).is_err(), "not in the working directory");
    std::fs::remove_dir_all(&dir).ok();
}

/// Every real output's derivative against central differences of the output along a simulated
/// trajectory ([`crate::models::rate_check`]) at each of `times`, on the default bump, with the
/// orifice factors of the hydropneumatic stations driven as inputs with their derivatives,
/// u_i = 1 + 0.3 sin(3t + i). The ride metrics are sampled every 0.5 ms (ride.rs) and have no
/// continuous derivative: the FMU refuses them by name.
///
/// `rtol`: the states between the samples come from the adaptive integrator, whose error (about
/// the tolerance, relative) must stay below the differences' truncation error.
fn output_derivatives_match_the_trajectory(kinds: [i32; N_STATIONS], fluid: i32, m_fp: f64, times: &[f64], rtol: f64) {
    use crate::models::rate_check::{along_trajectory_refusing, assert_all};
    const RIDE: [&str; 6] =
        ["ride.a_wz", "ride.a_wz_rms", "ride.a_wz_overall", "ride.mtvv_z", "ride.vdv_z", "ride.alpha_we_overall"];
    let mut v = values();
    for (slot, k) in gen::integer::STATION_KIND.iter().zip(kinds) {
        v.integers[*slot] = k;
    }
    v.integers[integer::STRUT_FLUID] = fluid;
    v.reals[real::STRUT_M_FP] = m_fp;
    let set = |t: f64, v: &mut Values, ders: &mut [f64]| {
        for i in 0..N_STATIONS {
            let phase = 3.0 * t + i as f64;
            (v.reals[real::STATION_U_ORIFICE[i]], ders[real::STATION_U_ORIFICE[i]]) =
                (1.0 + 0.3 * phase.sin(), 0.9 * phase.cos());
        }
    };
    let delta = DELTA;
    let mut moving = 0;
    for &t_m in times {
        let s = along_trajectory_refusing::<Vehicle>(&v, &set, t_m, 0.01, delta, rtol, &RIDE);
        assert_all(&format!("t = {t_m}"), &s, delta, 1e-6);
        moving = moving.max(s.iter().filter(|x| x.exact.abs() > 1e-3).count());
    }
    assert!(moving > 20, "{moving} outputs move");
}
const DELTA: f64 = 1e-5;

#[test]
fn output_derivatives_are_exact_conventional() {
    let k = enums::station_kind::TORSION_BAR_DAMPER;
    let b = enums::station_kind::TORSION_BAR;
    // At 10⁻⁸ the integrator's error lets ω_h's difference at 0.77 s miss the bound (by 2·10⁻⁸
    // of 2.9 rad/s²); the conventional vehicle's steps are cheap.
    let times = [0.31, 0.77, 1.43];
    output_derivatives_match_the_trajectory([k, b, b, b, k], enums::fluid::INCOMPRESSIBLE, 0.0, &times, 1e-11);
}

#[test]
fn output_derivatives_are_exact_hydropneumatic_incompressible_with_orifice_commands() {
    let (h, b, d) = (
        enums::station_kind::HYDROPNEUMATIC,
        enums::station_kind::TORSION_BAR,
        enums::station_kind::TORSION_BAR_DAMPER,
    );
    let times = [0.31, 0.77, 1.43];
    output_derivatives_match_the_trajectory([h, d, b, h, h], enums::fluid::INCOMPRESSIBLE, 2.0, &times, 1e-11);
}

#[test]
fn output_derivatives_are_exact_hydropneumatic_compressible_with_orifice_commands() {
    let (h, b) = (enums::station_kind::HYDROPNEUMATIC, enums::station_kind::TORSION_BAR);
    // The compressible struts' pressures at 10⁻¹¹ take a hundred times the work (5 s of test).
    let times = [0.31, 0.77, 1.43];
    output_derivatives_match_the_trajectory([h, b, b, b, h], enums::fluid::COMPRESSIBLE, 2.0, &times, 1e-8);
}

/// Input derivatives set after a step, with no step since, move the output derivatives by the
/// chain rule. The orifice factor of station 1 (hydropneumatic, incompressible: its damping
/// enters the accelerations, forces and pressures at once): ∂y/∂u from central differences of
/// the outputs evaluated at u ± 10⁻⁶ (plain numbers, not the dual numbers of the derivative
/// code). An input terrain: the rate of wheel[i].y_R is the derivative of y_R[i] set last.
#[test]
fn output_derivatives_follow_input_derivatives_set_after_the_step() {
    let mut v = values();
    v.integers[integer::STATION_1_KIND] = enums::station_kind::HYDROPNEUMATIC;
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::INPUT;
    let mut m = Vehicle::initialize(&v, &experiment(), &mut NoLog).unwrap();
    let u = real::STATION_U_ORIFICE[0];
    let mut ders = vec![0.0; v.reals.len()];
    for k in 0..40 {
        let t = k as f64 * 0.005;
        (v.reals[u], ders[u]) = (1.0 + 0.5 * t, 0.5);
        for (i, &y) in real::Y_R.iter().enumerate() {
            (v.reals[y], ders[y]) = (0.01 * (i as f64 + 1.0) * t, 0.01 * (i as f64 + 1.0));
        }
        let inputs = InputSignal { t_c: t, reals: &v.reals, ders: &ders };
        m.do_step(t, 0.005, &v, &inputs, &mut NoLog).unwrap();
    }
    let mut out = v.clone();
    m.outputs(&mut out);
    let outputs: Vec<_> = gen::INFO
        .variables
        .iter()
        .filter(|x| x.causality == Causality::Output && x.ty == VarType::Real && !x.name.starts_with("ride."))
        .collect();
    let (d1, d2, eps) = (0.5, -4.0, 1e-6);
    let mut changed = ders.clone();
    changed[u] = d2;
    let at = |du: f64| {
        let mut p = m.clone();
        p.orifice.u[0] += du;
        p.current = None;
        let mut w = out.clone();
        p.write_outputs(&mut w);
        w
    };
    let (up, down) = (at(eps), at(-eps));
    let mut moved = 0;
    for x in &outputs {
        let (old, new) =
            (m.output_derivative(x, &out, &ders).unwrap(), m.output_derivative(x, &out, &changed).unwrap());
        let expected = (up.reals[x.slot] - down.reals[x.slot]) / (2.0 * eps) * (d2 - d1);
        let big = up.reals[x.slot].abs().max(down.reals[x.slot].abs());
        let bound = 1e-5 * expected.abs() + 4.0 * f64::EPSILON * big / eps * (d2 - d1).abs() + 1e-9;
        assert!((new - old - expected).abs() <= bound, "{}: moved {} for {expected}", x.name, new - old);
        if (new - old).abs() > 1e-6 {
            moved += 1;
        }
    }
    assert!(moved >= 5, "{moved} output derivatives follow u_orifice's");
    let mut terrain = ders.clone();
    terrain[real::Y_R[2]] = 0.75;
    let y_r3 = gen::INFO.variables.iter().find(|x| x.slot == real::WHEEL_Y_R[2] && x.ty == VarType::Real).unwrap();
    assert_eq!(m.output_derivative(y_r3, &out, &ders), Some(0.03));
    assert_eq!(m.output_derivative(y_r3, &out, &terrain), Some(0.75));
}
