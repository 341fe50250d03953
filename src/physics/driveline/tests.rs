use super::*;
use crate::solver::{Method, Settings, SolverState};

/// The defaults of modelDescription/Driveline.xml without resistances, to test the traction
/// law against its closed forms.
fn bare() -> DrivelineParams {
    DrivelineParams {
        m: 10_004.0,
        f_max: 50_000.0,
        p_max: 120_000.0,
        v_eps: 0.01,
        f_r: 0.0,
        grade: 0.0,
        c_d_a: 0.0,
        rho_air: 1.2,
    }
}

fn settings() -> Settings {
    Settings { method: Method::DormandPrince, rtol: 1e-9, h_max: 0.1, ..Settings::default() }
}

fn run(sys: &Longitudinal, y0: [f64; 3], t_end: f64) -> [f64; 3] {
    let mut st = SolverState::new(0.0, y0);
    st.integrate_to(sys, &settings(), t_end).unwrap();
    st.y
}

#[test]
fn traction_is_force_limited_below_the_corner_speed_and_power_limited_above() {
    let p = bare();
    let corner = p.p_max / p.f_max; // 2.4 m/s
    assert_eq!(p.traction_limit(0.0), p.f_max);
    assert_eq!(p.traction_limit(0.5 * corner), p.f_max);
    for v in [3.0f64, 6.94, 20.0, -6.94] {
        // Constant power: F v = P_max.
        assert!((p.traction_limit(v) * v.abs() - p.p_max).abs() < 1e-9 * p.p_max);
    }
    assert_eq!(p.tractive_force(2.0, 10.0), p.tractive_force(1.0, 10.0), "throttle is clamped to 1");
    assert_eq!(p.tractive_force(-0.5, 10.0), -0.5 * p.p_max / 10.0, "negative throttle brakes");
}

#[test]
fn resistances_follow_their_laws() {
    let p = DrivelineParams { f_r: 0.03, grade: 0.05, c_d_a: 3.0, ..bare() };
    let w = p.m * G_ACC;
    assert_eq!(p.rolling_resistance(0.0), 0.0, "no rolling resistance at rest");
    assert!((p.rolling_resistance(5.0) - 0.03 * w * 0.05f64.cos()).abs() < 1e-9);
    assert!((p.rolling_resistance(-5.0) + 0.03 * w * 0.05f64.cos()).abs() < 1e-9);
    // Linear inside the band: half of it at half the band speed.
    assert!((p.rolling_resistance(0.005f64) - 0.5 * p.rolling_resistance(1.0)).abs() < 1e-9);
    assert!((p.grade_resistance() - w * 0.05f64.sin()).abs() < 1e-9);
    assert!((p.aero_drag(10.0f64) - 0.5 * 1.2 * 3.0 * 100.0).abs() < 1e-12);
    assert!((p.aero_drag(-10.0f64) + 0.5 * 1.2 * 3.0 * 100.0).abs() < 1e-12);
}

#[test]
fn full_throttle_from_rest_matches_the_closed_form_of_both_regimes() {
    let p = bare();
    let sys = Longitudinal { params: p, source: ThrottleSource::Input { t_c: 0.0, tau_c: 1.0, dtau: 0.0 } };
    // Force-limited: v = F_max t/m until the corner speed P_max/F_max.
    let t_c = p.p_max / p.f_max * p.m / p.f_max;
    let y = run(&sys, [0.0; 3], 0.5 * t_c);
    let v = p.f_max / p.m * 0.5 * t_c;
    assert!((y[1] - v).abs() < 1e-7, "{} vs {v}", y[1]);
    assert!((y[0] - 0.5 * v * 0.5 * t_c).abs() < 1e-6);
    // Power-limited: m v dv/dt = P_max, v² = v_c² + 2 P_max (t − t_c)/m.
    let t = t_c + 10.0;
    let y = run(&sys, [0.0; 3], t);
    let v_c = p.p_max / p.f_max;
    let v = (v_c * v_c + 2.0 * p.p_max * (t - t_c) / p.m).sqrt();
    assert!((y[1] - v).abs() < 1e-6 * v, "{} vs {v}", y[1]);
}

#[test]
fn coasting_against_drag_matches_the_closed_form() {
    // m dv/dt = −k v², k = ½ ρ C_d A: v = v_0 / (1 + k v_0 t / m).
    let p = DrivelineParams { c_d_a: 5.0, ..bare() };
    let sys = Longitudinal { params: p, source: ThrottleSource::Input { t_c: 0.0, tau_c: 0.0, dtau: 0.0 } };
    let (v_0, t) = (20.0, 30.0);
    let y = run(&sys, [0.0, v_0, 0.0], t);
    let k = 0.5 * p.rho_air * p.c_d_a;
    let v = v_0 / (1.0 + k * v_0 * t / p.m);
    assert!((y[1] - v).abs() < 1e-7 * v, "{} vs {v}", y[1]);
    // Distance: (m/k) ln(1 + k v_0 t/m).
    let x = p.m / k * (1.0 + k * v_0 * t / p.m).ln();
    assert!((y[0] - x).abs() < 1e-6 * x);
}

#[test]
fn a_vehicle_at_rest_on_the_level_with_zero_throttle_stays_at_rest() {
    let p = DrivelineParams { f_r: 0.03, ..bare() };
    let sys = Longitudinal { params: p, source: ThrottleSource::Input { t_c: 0.0, tau_c: 0.0, dtau: 0.0 } };
    assert_eq!(run(&sys, [0.0; 3], 10.0), [0.0; 3]);
}

#[test]
fn schedule_ramps_to_the_target_and_holds_it() {
    let s = SpeedSchedule { v_0: 0.0, v_target: 6.94, a_ref: 2.0, t_start: 1.0 };
    assert_eq!(s.v_ref(0.0), 0.0);
    assert_eq!(s.v_ref(1.0), 0.0);
    assert!((s.v_ref(2.0f64) - 2.0).abs() < 1e-15);
    assert_eq!(s.v_ref(10.0), 6.94);
    assert!((s.t_end() - 4.47).abs() < 1e-12);
    assert_eq!(s.next_breakpoint(0.0), Some(1.0));
    assert_eq!(s.next_breakpoint(1.0), Some(s.t_end()));
    assert_eq!(s.next_breakpoint(5.0), None);
    // Downward ramp.
    let d = SpeedSchedule { v_0: 10.0, v_target: 4.0, a_ref: 1.0, t_start: 0.0 };
    assert!((d.v_ref(2.0f64) - 8.0).abs() < 1e-15);
    assert_eq!(d.v_ref(100.0), 4.0);
}

#[test]
fn pi_controller_clamps_and_its_back_calculation_stops_windup() {
    let c = SpeedController { k_p: 1.0, k_i: 0.5 };
    assert_eq!(c.throttle(0.3, 0.2), (0.5, 0.5));
    assert_eq!(c.throttle(5.0, 0.0), (1.0, 5.0));
    assert_eq!(c.throttle(-5.0, 0.0), (-1.0, -5.0));
    // Unsaturated: dI/dt = k_i e.
    assert_eq!(c.integrator_rate(0.3, 0.2), 0.15);
    // Saturated: dI/dt = k_i e + (τ_sat − k_p e − I) k_i/k_p = (k_i/k_p)(τ_sat − I): with the
    // tracking time T_t = T_i the integrator relaxes to the saturation limit, never beyond.
    assert_eq!(c.integrator_rate(5.0, 0.0), 0.5 * (1.0 - 0.0));
    assert_eq!(c.integrator_rate(5.0, 1.0), 0.0);
    assert_eq!(c.integrator_rate(-5.0, 3.0), 0.5 * (-1.0 - 3.0));
    assert_eq!(SpeedController { k_p: 1.0, k_i: 0.0 }.integrator_rate(5.0, 0.0), 0.0);
}

#[test]
fn speed_control_settles_on_the_target_with_the_throttle_that_balances_the_resistance() {
    let p = DrivelineParams { f_r: 0.03, grade: 0.02, c_d_a: 4.0, ..bare() };
    let schedule = SpeedSchedule { v_0: 0.0, v_target: 6.94, a_ref: 1.0, t_start: 0.0 };
    let sys = Longitudinal {
        params: p,
        source: ThrottleSource::Speed { schedule, controller: SpeedController { k_p: 1.0, k_i: 0.5 } },
    };
    let y = run(&sys, [0.0; 3], 60.0);
    assert!((y[1] - 6.94).abs() < 1e-6, "speed {}", y[1]);
    // Steady state: τ · P_max/v = F_r + F_g + F_a at v = v_target (integral action, zero error).
    let o = sys.outputs(60.0, &y);
    let tau = p.resistance(6.94) / (p.p_max / 6.94);
    assert!((o.throttle - tau).abs() < 1e-6, "{} vs {tau}", o.throttle);
    assert!(o.a.abs() < 1e-6);
    assert_eq!(o.v_ref, 6.94);
}

#[test]
fn steps_land_near_the_traction_corner_with_the_default_tolerance() {
    // The corner of min(F_max, P_max/v) is a kink the error estimate alone may step across;
    // the step limit makes the integration as accurate there as elsewhere.
    let p = bare();
    let sys = Longitudinal { params: p, source: ThrottleSource::Input { t_c: 0.0, tau_c: 1.0, dtau: 0.0 } };
    let s = Settings { rtol: 1e-6, h_max: 0.1, same_system: true, ..Settings::default() };
    let mut st = SolverState::new(0.0, [0.0; 3]);
    let v_c = p.p_max / p.f_max;
    let t_c = p.m * v_c / p.f_max;
    let mut worst: f64 = 0.0;
    for k in 1..=2000 {
        let t = k as f64 * 0.01;
        st.integrate_to(&sys, &s, t).unwrap();
        let v = if t < t_c { p.f_max * t / p.m } else { (v_c * v_c + 2.0 * p.p_max * (t - t_c) / p.m).sqrt() };
        worst = worst.max((st.y[1] - v).abs());
    }
    assert!(worst < 1e-5, "largest speed error {worst} m/s");
}

#[test]
fn the_step_limit_predicts_the_corner_and_the_throttle_saturation() {
    let p = bare();
    let sys = Longitudinal { params: p, source: ThrottleSource::Input { t_c: 0.0, tau_c: 1.0, dtau: 0.0 } };
    let y = [0.0, 1.0, 0.0];
    let mut dy = [0.0; 3];
    crate::solver::OdeSystem::rhs(&sys, 0.0, &y, &mut dy).unwrap();
    // From 1 m/s at F_max/M to the corner 2.4 m/s.
    let expected = (2.4 - 1.0) / (p.f_max / p.m);
    assert!((crate::solver::OdeSystem::step_limit(&sys, 0.0, &y, &dy) - expected).abs() < 1e-12);
    // Speed control at rest before a step of the reference: τ_u = k_p e reaches 1 when the
    // error term does; from τ_u = k_p e = 0.5 (e = 0.5 m/s, k_p = 1) with I rising at
    // k_i e = 0.125/s it takes (1 − 0.5)/0.125 = 4 s.
    let schedule = SpeedSchedule { v_0: 0.5, v_target: 0.5, a_ref: 1.0, t_start: 0.0 };
    let speed = Longitudinal {
        params: DrivelineParams { v_eps: 1e-3, ..p },
        source: ThrottleSource::Speed { schedule, controller: SpeedController { k_p: 1.0, k_i: 0.25 } },
    };
    let (y, dy) = ([0.0, 0.0, 0.0], [0.0, 0.0, 0.25 * 0.5]);
    assert!((crate::solver::OdeSystem::step_limit(&speed, 1.0, &y, &dy) - 4.0).abs() < 1e-12);
}

/// On dual numbers the outputs' real parts are the `f64` outputs (one formula for the value and
/// its rate) to within a few ulps (num-dual divides by multiplying with the reciprocal; the
/// FMU's values come from the `f64` path), over every branch: throttle input inside and beyond ±1, speeds on
/// both sides of the corner and inside the rolling band, the schedule before, on and after its
/// ramp, the controller saturated and not.
#[test]
fn dual_values_are_the_f64_values() {
    use crate::physics::scalar::jet;
    let p = DrivelineParams { f_r: 0.03, grade: 0.05, c_d_a: 3.0, ..bare() };
    let schedule = SpeedSchedule { v_0: 1.0, v_target: -3.0, a_ref: 0.7, t_start: 1.0 };
    let controller = SpeedController { k_p: 0.8, k_i: 0.2 };
    for source in [
        ThrottleSource::Input { t_c: 0.5, tau_c: 0.4, dtau: 0.9 },
        ThrottleSource::Input { t_c: 0.5, tau_c: -1.3, dtau: 0.2 },
        ThrottleSource::Speed { schedule, controller },
    ] {
        let sys = Longitudinal { params: p, source };
        for i in 0..400 {
            let t = i as f64 * 0.02;
            let y = [0.3 * t, -8.0 + 0.041 * i as f64, 0.5 - 0.003 * i as f64];
            let o = sys.outputs(t, &y);
            let d = sys.outputs(jet(t, 1.0), &y.map(|x| jet(x, 0.7)));
            for (a, b) in [
                (o.x, d.x),
                (o.v, d.v),
                (o.a, d.a),
                (o.throttle, d.throttle),
                (o.f_tractive, d.f_tractive),
                (o.f_resistance, d.f_resistance),
                (o.v_ref, d.v_ref),
            ] {
                let same = a.to_bits() == b.re.to_bits() || (a - b.re).abs() <= 4.0 * f64::EPSILON * a.abs();
                assert!(same, "{source:?} at t = {t}, y = {y:?}: {a} vs {}", b.re);
            }
        }
    }
}
