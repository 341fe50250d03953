use super::*;
use crate::model::NoLog;
use crate::physics::road::{Iso8608Spec, RandomProfile, RoadClass, TabulatedProfile};

fn experiment() -> Experiment {
    Experiment { start_time: 0.0, tolerance: 1e-6, stop_time: None, resource_dir: None }
}

fn values() -> Values {
    Values::from_start(&gen::INFO)
}

fn var(slot: usize) -> &'static VarInfo {
    gen::INFO.variables.iter().find(|v| v.ty == crate::model::VarType::Real && v.slot == slot).unwrap()
}

/// Steps of `h` at constant inputs `v`, derivatives `ders`.
fn run(v: &Values, ders: &[f64], n: usize, h: f64) -> (RoadProfile, Values) {
    let mut m = RoadProfile::initialize(v, &experiment(), &mut NoLog).unwrap();
    for k in 0..n {
        let t = k as f64 * h;
        let inputs = InputSignal { t_c: t, reals: &v.reals, ders };
        m.do_step(t, h, v, &inputs, &mut NoLog).unwrap();
    }
    let mut out = v.clone();
    m.outputs(&mut out);
    (m, out)
}

/// The default: class D from seed 1 under the thesis vehicle's wheel spacing, against the
/// profile's direct sum at x_start + x − offset[i], within the tabulation's stated error bound
/// (the FMU evaluates the tabulated profile: `TabulatedProfile`).
#[test]
fn random_profile_at_each_offset() {
    let mut v = values();
    v.integers[integer::TERRAIN_SEED] = 9;
    v.reals[real::TERRAIN_X_START] = 3.0;
    let ders = vec![0.0; v.reals.len()];
    let (m, out) = run(&v, &ders, 250, 2e-3);
    let x = 10.0 * 0.5;
    let p = RandomProfile::new(Iso8608Spec::class(RoadClass::D, 9)).unwrap();
    let (ey, ed) = TabulatedProfile::new(p.clone()).error_bound();
    assert!(ey < 2e-9 && ed < 1e-6, "{ey:e} {ed:e}");
    for i in 0..N_POINTS {
        let (y, s) = p.eval(3.0 + x - v.reals[real::OFFSET[i]]);
        assert!((out.reals[real::Y_R[i]] - y).abs() <= ey + 1e-12, "point {}", i + 1);
        assert!((out.reals[real::DY_R[i]] - s).abs() <= ed + 1e-10, "point {}", i + 1);
        // The time rate at 10 m/s.
        let rate = m.output_derivative(var(real::Y_R[i]), &out, &ders).unwrap();
        assert!((rate - 10.0 * s).abs() <= 10.0 * ed + 1e-9, "point {}", i + 1);
    }
}

/// x_source = speed with a ramp: x = v0 T + a T²/2 exactly; the bump (r_B, x_o) under point 1
/// is √(r_B² − (x_o − x)²), and its slope (x_o − x)/y.
#[test]
fn speed_ramp_integrates_to_the_distance_on_the_bump() {
    let mut v = values();
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::BUMP;
    v.reals[real::V_X] = 2.0;
    let mut ders = vec![0.0; v.reals.len()];
    ders[real::V_X] = 1.0;
    // Inputs at each step's start: v(t) = 2 + t.
    let mut m = RoadProfile::initialize(&v, &experiment(), &mut NoLog).unwrap();
    let h = 0.01;
    let mut vv = v.clone();
    for k in 0..100 {
        let t = k as f64 * h;
        vv.reals[real::V_X] = 2.0 + t;
        let inputs = InputSignal { t_c: t, reals: &vv.reals, ders: &ders };
        m.do_step(t, h, &vv, &inputs, &mut NoLog).unwrap();
    }
    let x = 2.0 * 1.0 + 0.5 * 1.0;
    assert!((m.x - x).abs() < 1e-12, "{} vs {x}", m.x);
    let mut out = vv.clone();
    m.outputs(&mut out);
    let (r, xo) = (v.reals[real::TERRAIN_R_B], v.reals[real::TERRAIN_X_O]);
    let y = (r * r - (xo - x) * (xo - x)).sqrt();
    assert!((out.reals[real::Y_R[0]] - y).abs() < 1e-12);
    assert!((out.reals[real::DY_R[0]] - (xo - x) / y).abs() < 1e-9);
    assert_eq!(out.reals[real::Y_R[4]], 0.0, "point 5 is 2.667 m behind, off the bump");
}

/// x_source = distance: the outputs follow the input x at once (feedthrough).
#[test]
fn distance_input_feeds_through() {
    let mut v = values();
    v.integers[integer::X_SOURCE] = enums::xsource::DISTANCE;
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::BUMP;
    let m = RoadProfile::initialize(&v, &experiment(), &mut NoLog).unwrap();
    let mut out = v.clone();
    out.reals[real::X] = v.reals[real::TERRAIN_X_O];
    m.outputs(&mut out);
    assert_eq!(out.reals[real::Y_R[0]], v.reals[real::TERRAIN_R_B]);
}

#[test]
fn bad_parameters_are_named() {
    type Case<'a> = (&'a dyn Fn(&mut Values), &'a str);
    let cases: [Case; 4] = [
        (&|v| v.integers[integer::TERRAIN_KIND] = 1, "parameter terrain.kind = 1 (input) is the vehicle's code"),
        (&|v| v.integers[integer::TERRAIN_ISO_CLASS] = 12, "parameter terrain.iso_class = 12 is invalid"),
        (
            &|v| v.reals[real::TERRAIN_N_MIN] = 5.0,
            "parameter terrain.n_max = 2.83 is invalid: valid range > terrain.n_min",
        ),
        (&|v| v.reals[real::OFFSET[3]] = f64::NAN, "parameter offset[4] = NaN is invalid"),
    ];
    for (set, want) in cases {
        let mut v = values();
        set(&mut v);
        let e = RoadProfile::initialize(&v, &experiment(), &mut NoLog).err().expect(want);
        assert!(e.message.starts_with(want), "{} (wanted {want})", e.message);
    }
}

#[test]
fn state_round_trip_and_corruption() {
    let v = values();
    let ders = vec![0.0; v.reals.len()];
    let (m, _) = run(&v, &ders, 10, 0.1);
    let mut bytes = Vec::new();
    m.write_state(&mut bytes);
    let mut fresh = RoadProfile::initialize(&v, &experiment(), &mut NoLog).unwrap();
    fresh.read_state(&bytes).unwrap();
    assert_eq!((fresh.t, fresh.x, fresh.v), (m.t, m.x, m.v));
    assert!(fresh.read_state(&bytes[..20]).is_err());
    let mut bad = bytes.clone();
    bad[8..16].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(fresh.read_state(&bad).is_err());
}

/// Every real output's derivative (elevations and slopes) against central differences of the
/// output along a simulated trajectory ([`crate::models::rate_check`]), on every terrain (bump
/// with point 1 on its face, harmonic, random, table linear and spline) and both sources of the
/// distance (the speed ramping, integrated; the distance as input).
#[test]
fn output_derivatives_match_differences_along_the_trajectory() {
    use crate::models::rate_check::{along_trajectory, assert_all, get};
    let dir = std::env::temp_dir().join(format!("road-profile-rates-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("profile.csv");
    let table: String = (0..=80)
        .map(|j| j as f64 * 0.5)
        .map(|x| format!("{x} {}\n", 0.05 * (1.3 * x).sin() + 0.02 * (0.4 * x).cos()))
        .collect();
    std::fs::write(&file, table).unwrap();
    // The speed v(t) = 2 + t m/s: x(t) = 2 t + t²/2.
    let ramp = |t: f64, v: &mut Values, d: &mut [f64]| {
        v.reals[real::V_X] = 2.0 + t;
        d[real::V_X] = 1.0;
    };
    // The distance x(t) = 3 + 1.5 t m.
    let distance = |t: f64, v: &mut Values, d: &mut [f64]| {
        v.reals[real::X] = 3.0 + 1.5 * t;
        d[real::X] = 1.5;
    };
    type Input<'a> = &'a dyn Fn(f64, &mut Values, &mut [f64]);
    let (speed, dist) = (enums::xsource::SPEED, enums::xsource::DISTANCE);
    let (linear, spline) = (enums::interpolation::LINEAR, enums::interpolation::SPLINE);
    let (bump, harmonic, random, table) = (
        enums::terrain_kind::BUMP,
        enums::terrain_kind::HARMONIC,
        enums::terrain_kind::RANDOM,
        enums::terrain_kind::TABLE,
    );
    let cases: [(&str, i32, i32, i32, Input, f64); 7] = [
        // At 0.95 s point 1 is 0.149 m before the bump's centre (x_o = 2.5 m, r_B = 0.2032 m).
        ("bump", bump, linear, speed, &ramp, 0.95),
        ("harmonic", harmonic, linear, speed, &ramp, 0.3),
        ("random", random, linear, speed, &ramp, 1.7),
        ("random, distance input", random, linear, dist, &distance, 0.4),
        ("table, linear", table, linear, speed, &ramp, 1.3),
        ("table, spline", table, spline, speed, &ramp, 1.3),
        ("table, spline, distance input", table, spline, dist, &distance, 0.4),
    ];
    // 10 µs: the windows (±20 µs at ≤ 4 m/s, 0.08 mm) stay between the random profile's grid
    // nodes (5.5 mm apart), where the slope's derivative of its interpolant jumps.
    let delta = 1e-5;
    let mut worst = 0.0f64;
    for (case, kind, interpolation, source, input, t_m) in cases {
        let mut v = values();
        v.integers[integer::TERRAIN_KIND] = kind;
        v.integers[integer::TERRAIN_INTERPOLATION] = interpolation;
        v.strings[gen::string::TERRAIN_FILE] = file.to_string_lossy().into_owned();
        v.integers[integer::X_SOURCE] = source;
        let s = along_trajectory::<RoadProfile>(&v, input, t_m, 0.01, delta, 1e-6);
        worst = worst.max(assert_all(case, &s, delta, 1e-3));
        if kind == bump {
            // d/dt of the slope x_1/y on the bump: −r_B² v / y³ (v = 2.95 m/s).
            let (y, r) = (get(&s, "y_R[1]").y[2], v.reals[real::TERRAIN_R_B]);
            let want = -r * r * 2.95 / (y * y * y);
            assert!((get(&s, "dy_R[1]").exact - want).abs() < 1e-12 * want.abs(), "{case}: {want}");
        }
        if kind == random || (kind == table && interpolation == spline) {
            assert!(get(&s, "dy_R[3]").exact.abs() > 1e-3, "{case}: a slope that moves");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    println!("worst relative error {worst:.2e}");
}

/// With the distance as input, its derivative set after a step (no step since) is the speed
/// the output derivatives use: dy_R[i]/dt = slope · v, by the chain rule.
#[test]
fn output_derivatives_follow_an_input_derivative_set_after_the_step() {
    use crate::models::rate_check::{assert_follows_input_derivative, run_to};
    let mut v = values();
    v.integers[integer::TERRAIN_KIND] = enums::terrain_kind::RANDOM;
    v.integers[integer::X_SOURCE] = enums::xsource::DISTANCE;
    let distance = |t: f64, v: &mut Values, d: &mut [f64]| {
        v.reals[real::X] = 3.0 + 1.5 * t;
        d[real::X] = 1.5;
    };
    let (m, v, ders) = run_to::<RoadProfile>(&v, &distance, 0.4, 0.01, 1e-6);
    let moved = assert_follows_input_derivative(&m, &v, &ders, real::X, 4.0, 1e-7, 1e-9);
    assert!(moved >= N_POINTS, "{moved}");
}
