use super::*;
use crate::physics::orifice::Orifice;

fn params(law: Law, variant: Variant) -> SkyhookParams {
    SkyhookParams { law, variant, c_sky: 20_000.0, c_gnd: 10_000.0, alpha: 0.5, c_v: 66_975.0, u_min: 0.5, u_max: 3.0 }
}

#[test]
fn passive_commands_one_whatever_the_motion() {
    for variant in [Variant::OnOff, Variant::Continuous] {
        let p = params(Law::Passive, variant);
        for (v, vs, vu) in [(0.3, -0.2, 0.1), (-1.0, 2.0, -3.0), (0.0, 0.0, 0.0)] {
            assert_eq!(p.command(v, vs, vu), 1.0);
        }
    }
}

#[test]
fn on_off_skyhook_damps_hard_exactly_when_the_hull_force_has_the_wanted_sign() {
    let p = params(Law::Skyhook, Variant::OnOff);
    // Compressing (v > 0) pushes the hull up: wanted when the hull moves down (v_s < 0).
    assert_eq!(p.command(0.2, -0.1, 0.0), p.u_min);
    assert_eq!(p.command(-0.2, 0.1, 0.0), p.u_min);
    // Same signs: the damper would push the hull along its motion → softest.
    assert_eq!(p.command(0.2, 0.1, 0.0), p.u_max);
    assert_eq!(p.command(-0.2, -0.1, 0.0), p.u_max);
    assert_eq!(p.command(0.0, -0.1, 0.0), p.u_max);
    // The wheel's motion does not enter.
    assert_eq!(p.command(0.2, -0.1, 5.0), p.command(0.2, -0.1, -5.0));
}

#[test]
fn on_off_groundhook_damps_hard_exactly_when_the_wheel_force_has_the_wanted_sign() {
    let p = params(Law::Groundhook, Variant::OnOff);
    // Compressing pushes the wheel down: wanted when the wheel moves up (v_u > 0).
    assert_eq!(p.command(0.2, 0.0, 0.1), p.u_min);
    assert_eq!(p.command(-0.2, 0.0, -0.1), p.u_min);
    assert_eq!(p.command(0.2, 0.0, -0.1), p.u_max);
    assert_eq!(p.command(-0.2, 0.0, 0.1), p.u_max);
    assert_eq!(p.command(0.2, -7.0, -0.1), p.u_max, "the hull's motion does not enter");
}

#[test]
fn continuous_skyhook_gives_the_requested_force_through_the_orifice_law() {
    let p = params(Law::Skyhook, Variant::Continuous);
    let (v, v_s) = (0.3, -0.3);
    let u = p.command(v, v_s, 0.0);
    assert!(u > p.u_min && u < p.u_max, "{u}");
    // The orifice force at u, (C_v/u²) v² (eq. 3.9 with area u A_o), equals c_sky |v_s|.
    let f = p.c_v / (u * u) * v * v;
    assert!((f - p.c_sky * v_s.abs()).abs() < 1e-9 * f);
    // A bigger request (faster hull) → a smaller orifice.
    assert!(p.command(v, 2.0 * v_s, 0.0) < u);
    // Nothing requested → softest.
    assert_eq!(p.command(v, -v_s, 0.0), p.u_max);
}

#[test]
fn continuous_commands_are_clamped_to_the_range() {
    let p = params(Law::Skyhook, Variant::Continuous);
    // A tiny rate with a large request: the orifice would have to close → u_min.
    assert_eq!(p.command(1e-6, -1.0, 0.0), p.u_min);
    // A fast rate with a tiny request: the orifice would have to open wide → u_max.
    assert_eq!(p.command(2.0, -1e-6, 0.0), p.u_max);
    let g = params(Law::Groundhook, Variant::Continuous);
    for k in 0..200 {
        let x = k as f64 / 20.0 - 5.0;
        let u = g.command(0.37 * x, -x, 0.21 * x + 0.01);
        assert!((g.u_min..=g.u_max).contains(&u), "{u}");
    }
}

#[test]
fn hybrid_weights_the_skyhook_and_groundhook_requests() {
    let p = params(Law::Hybrid, Variant::Continuous);
    let sky = params(Law::Skyhook, Variant::Continuous);
    let gnd = params(Law::Groundhook, Variant::Continuous);
    // Both active: v > 0, v_s < 0, v_u > 0.
    let (v, vs, vu) = (0.2f64, -0.3, 0.4);
    let f = p.requested_force(v, vs, vu);
    let expected = 0.5 * 20_000.0 * 0.3 + 0.5 * 10_000.0 * 0.4;
    assert!((f - expected).abs() < 1e-9);
    assert_eq!(f, 0.5 * sky.requested_force(v, vs, vu) + 0.5 * gnd.requested_force(v, vs, vu));
    // α = 1 is skyhook, α = 0 groundhook.
    let a1 = SkyhookParams { alpha: 1.0, ..p };
    let a0 = SkyhookParams { alpha: 0.0, ..p };
    for (v, vs, vu) in [(0.2, -0.3, 0.4), (0.2, 0.3, 0.4), (-0.1, 0.2, -0.5), (0.3, -0.1, -0.2)] {
        assert_eq!(a1.command(v, vs, vu), sky.command(v, vs, vu));
        assert_eq!(a0.command(v, vs, vu), gnd.command(v, vs, vu));
    }
    // On-off hybrid: hard while either weighted law requests.
    let h = SkyhookParams { variant: Variant::OnOff, ..p };
    assert_eq!(h.command(0.2, 0.3, 0.4), h.u_min, "groundhook side alone");
    assert_eq!(h.command(0.2, 0.3, -0.4), h.u_max, "neither");
}

#[test]
fn the_default_c_v_is_eq_3_9_for_the_vehicle_strut() {
    // Table 4.2 strut of the tracked vehicle: n = 4, C_d = 0.8, A_o = 3.17e-5 m², ρ = 797.68
    // kg/m³, A_p = 0.012 m² (modelDescription/TrackedVehicle.xml starts).
    let c_v = Orifice::new(4, 0.8, 3.17e-5, 797.68, 10.0).damping_coefficient(0.012);
    // Closed form of eq. 3.9: A_p (ρ/2) (A_p/(n C_d A_o))².
    let closed = 0.012 * (797.68 / 2.0) * (0.012f64 / (4.0 * 0.8 * 3.17e-5)).powi(2);
    assert!((c_v - closed).abs() < 1e-9 * closed);
    let default =
        crate::models::skyhook::gen::INFO.variables.iter().find(|v| v.name == "C_v").map(|v| v.start).unwrap();
    assert!((default - c_v).abs() < 1e-4 * c_v, "C_v start {default} vs eq. 3.9 {c_v}");
}

#[test]
fn validation_names_the_parameter() {
    let ok = params(Law::Skyhook, Variant::OnOff);
    assert!(ok.validate().is_ok());
    assert_eq!(SkyhookParams { u_min: 0.0, ..ok }.validate().unwrap_err().name, "u_min");
    assert_eq!(SkyhookParams { u_max: 0.4, ..ok }.validate().unwrap_err().name, "u_max");
    assert_eq!(SkyhookParams { u_max: 11.0, ..ok }.validate().unwrap_err().name, "u_max");
    assert_eq!(SkyhookParams { alpha: 1.5, ..ok }.validate().unwrap_err().name, "alpha");
    assert_eq!(SkyhookParams { c_sky: f64::NAN, ..ok }.validate().unwrap_err().name, "c_sky");
    assert_eq!(SkyhookParams { c_v: 0.0, ..ok }.validate().unwrap_err().name, "C_v");
}

/// On dual numbers the laws' real parts are the `f64` values to within a few ulps (num-dual
/// divides by multiplying with the reciprocal; the FMU's values come from the `f64` path), on
/// every law, variant and branch.
#[test]
fn dual_values_are_the_f64_values() {
    use crate::physics::scalar::jet;
    for law in [Law::Passive, Law::Skyhook, Law::Groundhook, Law::Hybrid] {
        for variant in [Variant::OnOff, Variant::Continuous] {
            let p = params(law, variant);
            for i in 0..500 {
                let x = i as f64;
                let (v, vs, vu) = ((0.37 * x).sin() * 0.5, (0.23 * x).cos() * 0.4, (0.11 * x).sin() * 0.3);
                let (dv, dvs, dvu) = (jet(v, 0.3), jet(vs, -0.2), jet(vu, 0.1));
                for (a, b) in [
                    (p.command(v, vs, vu), p.command(dv, dvs, dvu).re),
                    (p.requested_force(v, vs, vu), p.requested_force(dv, dvs, dvu).re),
                ] {
                    assert!((a - b).abs() <= 4.0 * f64::EPSILON * a.abs(), "{law:?} {variant:?}: {a} vs {b}");
                }
            }
        }
    }
}
