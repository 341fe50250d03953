use super::*;
use crate::model::{InputSignal, Values};
use crate::models::strut::tests::{experiment, Capture};

fn values() -> Values {
    Values::from_start(&gen::INFO)
}

fn set_station(v: &mut Values, i: usize, rate: f64, mount: f64, wheel: f64) {
    v.reals[real::STATION_V[i]] = rate;
    v.reals[real::STATION_V_MOUNT[i]] = mount;
    v.reals[real::WHEEL_V[i]] = wheel;
}

#[test]
fn every_station_gets_its_own_command_within_the_range() {
    let mut v = values();
    // Continuous skyhook (the default): station 1 requests, station 2 does not.
    set_station(&mut v, 0, 0.3, -0.3, 0.0);
    set_station(&mut v, 1, 0.1, 0.3, 0.0);
    let m = Skyhook::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    m.outputs(&mut v);
    let u1 = v.reals[real::STATION_U_ORIFICE[0]];
    // u = |v| sqrt(C_v / (c_sky |v_s|)) with the defaults C_v = 66977, c_sky = 20000.
    let expected = 0.3 * (66_977.0f64 / (20_000.0 * 0.3)).sqrt();
    assert!((u1 - expected).abs() < 1e-12, "{u1} vs {expected}");
    assert!((v.reals[real::STATION_F_REQUEST[0]] - 6000.0).abs() < 1e-9);
    assert_eq!(v.reals[real::STATION_U_ORIFICE[1]], 2.0, "u_max when nothing is requested");
    assert_eq!(v.reals[real::STATION_F_REQUEST[1]], 0.0);
}

#[test]
fn passive_mode_outputs_one_at_every_station() {
    let mut v = values();
    v.integers[gen::integer::MODE] = gen::enums::control_law::PASSIVE;
    for i in 0..N {
        set_station(&mut v, i, 0.1 * i as f64 - 0.2, -0.3, 0.2);
    }
    let m = Skyhook::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    m.outputs(&mut v);
    for i in 0..N {
        assert_eq!(v.reals[real::STATION_U_ORIFICE[i]], 1.0);
    }
}

#[test]
fn after_a_step_the_outputs_follow_the_extrapolated_inputs() {
    let mut v = values();
    v.integers[gen::integer::VARIANT] = gen::enums::control_variant::ON_OFF;
    set_station(&mut v, 0, 0.1, 0.05, 0.0);
    let mut m = Skyhook::initialize(&v, &experiment(), &mut Capture::default()).unwrap();
    m.outputs(&mut v);
    assert_eq!(v.reals[real::STATION_U_ORIFICE[0]], 2.0, "v v_s > 0: soft");
    // The mount velocity falls at 1 m/s²: after 0.1 s it is −0.05 m/s, so the law switches on.
    let mut ders = vec![0.0; v.reals.len()];
    ders[real::STATION_V_MOUNT[0]] = -1.0;
    let inputs = InputSignal { t_c: 0.0, reals: &v.reals.clone(), ders: &ders };
    m.do_step(0.0, 0.1, &v.clone(), &inputs, &mut Capture::default()).unwrap();
    m.outputs(&mut v);
    assert_eq!(v.reals[real::STATION_U_ORIFICE[0]], 0.5, "v v_s < 0 at the step's end: hard");
}

#[test]
fn invalid_parameters_are_refused_naming_them() {
    for (slot, x, name) in [(real::U_MIN, 0.0, "u_min"), (real::U_MAX, 0.1, "u_max"), (real::C_V, 0.0, "C_v")] {
        let mut v = values();
        v.reals[slot] = x;
        let e = Skyhook::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
        assert!(e.message.contains(&format!("parameter {name} = ")), "{}", e.message);
    }
    let mut v = values();
    v.integers[gen::integer::VARIANT] = 0;
    let e = Skyhook::initialize(&v, &experiment(), &mut Capture::default()).unwrap_err();
    assert!(e.message.contains("variant = 0"), "{}", e.message);
}

/// Every real output's derivative against central differences of the output along a simulated
/// trajectory ([`crate::models::rate_check`]): inputs linear in time (so that the held inputs'
/// extrapolation is exact), every law and variant, the five stations in different branches
/// (a request inside the command range, clamped at u_min, clamped at u_max, no request).
#[test]
fn output_derivatives_match_differences_along_the_trajectory() {
    use crate::models::rate_check::{along_trajectory, assert_all, get};
    use gen::enums::{control_law, control_variant};
    // (v, v_mount, wheel v) at t_m = 0.5 s and their rates.
    let at: [[f64; 3]; N] =
        [[0.3, -0.3, 0.2], [-0.2, -0.1, 0.4], [0.05, -0.5, 0.1], [-0.4, 0.2, -0.3], [-0.15, 0.25, -0.05]];
    let rate: [[f64; 3]; N] =
        [[0.5, -0.4, 0.3], [0.2, 0.1, -0.3], [-0.1, 0.6, 0.2], [0.3, -0.2, 0.4], [0.4, -0.3, 0.1]];
    let t_m = 0.5;
    let input = |t: f64, v: &mut Values, d: &mut [f64]| {
        for i in 0..N {
            for (k, slot) in [real::STATION_V[i], real::STATION_V_MOUNT[i], real::WHEEL_V[i]].into_iter().enumerate() {
                v.reals[slot] = at[i][k] + rate[i][k] * (t - t_m);
                d[slot] = rate[i][k];
            }
        }
    };
    let delta = 1e-4;
    let mut worst = 0.0f64;
    for (law, law_name) in [
        (control_law::PASSIVE, "passive"),
        (control_law::SKYHOOK, "skyhook"),
        (control_law::GROUNDHOOK, "groundhook"),
        (control_law::HYBRID, "hybrid"),
    ] {
        for (variant, variant_name) in
            [(control_variant::ON_OFF, "on-off"), (control_variant::CONTINUOUS, "continuous")]
        {
            let mut v = values();
            v.integers[gen::integer::MODE] = law;
            v.integers[gen::integer::VARIANT] = variant;
            let case = format!("{law_name} {variant_name}");
            let s = along_trajectory::<Skyhook>(&v, &input, t_m, 0.05, delta, 1e-6);
            worst = worst.max(assert_all(&case, &s, delta, 1.0));
            if law == control_law::SKYHOOK {
                // Station 1 requests F = c_sky |v_s| (v_s < 0): dF/dt = −c_sky v_s'.
                assert_eq!(get(&s, "station[1].F_request").exact, -20_000.0 * rate[0][1]);
                // Continuous: u = |v| √(C_v / F), so du/dt = u (v'/v − v_s'/(2 v_s)); on-off: 0.
                let u = get(&s, "station[1].u_orifice");
                let want = if variant == control_variant::CONTINUOUS {
                    u.y[2] * (rate[0][0] / at[0][0] - 0.5 * rate[0][1] / at[0][1])
                } else {
                    0.0
                };
                assert!((u.exact - want).abs() <= 1e-12 * want.abs(), "{case}: {} vs {want}", u.exact);
            }
        }
    }
    println!("worst relative error {worst:.2e}");
}

/// An input derivative set after a step, with no step since, moves the output derivatives by
/// the chain rule: the mount's velocity at station 1 under the continuous skyhook law.
#[test]
fn output_derivatives_follow_an_input_derivative_set_after_the_step() {
    use crate::models::rate_check::{assert_follows_input_derivative, run_to};
    use gen::enums::{control_law, control_variant};
    let mut v = values();
    v.integers[gen::integer::MODE] = control_law::SKYHOOK;
    v.integers[gen::integer::VARIANT] = control_variant::CONTINUOUS;
    let input = |t: f64, v: &mut Values, d: &mut [f64]| {
        for i in 0..N {
            let slots = [real::STATION_V[i], real::STATION_V_MOUNT[i], real::WHEEL_V[i]];
            for (k, slot) in slots.into_iter().enumerate() {
                let (x, dx) = ([0.3, -0.3, 0.2][k], [0.5, -0.4, 0.3][k]);
                (v.reals[slot], d[slot]) = (x + dx * (t - 0.5), dx);
            }
        }
    };
    let (m, v, ders) = run_to::<Skyhook>(&v, &input, 0.5, 0.05, 1e-6);
    let moved = assert_follows_input_derivative(&m, &v, &ders, real::STATION_V_MOUNT[0], 2.0, 1e-7, 1e-9);
    assert!(moved >= 1, "{moved}");
}
