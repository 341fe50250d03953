//! The validity outputs of the design conditions, from the host side: each Boolean turns on
//! exactly when its closed-form condition holds. Each threshold is computed here from the
//! thesis equations and the parameters' start values in the model description, and the output
//! is read on both sides of it: in initialization mode, after fmi2ExitInitializationMode and
//! after steps (a condition of the parameters is constant over the run). Every call returns
//! fmi2OK with logging on, and the matching warning is logged exactly when the output is true.

use crate::common;

use common::*;
use hydropneumatic::model::{ModelInfo, VarInfo, VarType};
use hydropneumatic::models::Entry;

/// g of the isolator's static load M g, m/s² (the thesis's 4905 N = 500 kg × 9.81 m/s²).
const G: f64 = 9.81;
/// Relative distance from a threshold on either side: far above rounding, far below any
/// physical change.
const EPS: f64 = 1e-9;

fn entry(id: &str) -> &'static Entry {
    models().iter().find(|e| e.info.identifier == id).unwrap_or_else(|| panic!("no FMU {id}"))
}

fn var(info: &'static ModelInfo, name: &str) -> &'static VarInfo {
    info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{}: no {name}", info.identifier))
}

/// The start value of a parameter as the model description gives it.
fn start(info: &'static ModelInfo, name: &str) -> f64 {
    var(info, name).start
}

/// A condition's output and the text of its warning.
struct Condition {
    output: &'static str,
    warning: &'static str,
}

const STOP_BEYOND_GAS: Condition =
    Condition { output: "stop_beyond_gas", warning: "compression stop beyond the static gas column" };
const PRECHARGE: Condition =
    Condition { output: "precharge_above_static", warning: "precharge above the static pressure" };
const CHAMBER_1: Condition = Condition { output: "chamber_1_can_empty", warning: "chamber I can empty" };
const CHAMBER_2: Condition = Condition { output: "chamber_2_can_empty", warning: "chamber II can empty" };
const RK4: Condition = Condition { output: "rk4_beyond_stability", warning: "exceeds the explicit stability limit" };

/// Instantiate `entry` with logging on, set `params` (Reals and Integers by name), initialize
/// and step; return the Boolean `outputs` (asserted the same in initialization mode, after exit
/// and after each step) and whether `warning` was logged.
fn run(entry: &Entry, params: &[(&str, f64)], outputs: &[String], warning: &str, steps: usize) -> (Vec<bool>, bool) {
    let f = Fmu::new(entry);
    for &(name, x) in params {
        let v = var(entry.info, name);
        let st = match v.ty {
            VarType::Real => f.set_reals(&[v.vr], &[x]),
            _ => f.set_integers(&[v.vr], &[x as i32]),
        };
        assert_eq!(st, OK, "set {name} = {x}: {:?}", f.records());
    }
    let vrs: Vec<u32> = outputs.iter().map(|n| var(entry.info, n).vr).collect();
    let read = || f.get_booleans(&vrs).iter().map(|&b| b != 0).collect::<Vec<bool>>();
    assert_eq!(f.log_every_category(), OK);
    assert_eq!(f.setup(), OK);
    assert_eq!(f.enter(), OK);
    let at_init = read();
    assert_eq!(f.exit(), OK, "{params:?}: {:?}", f.records());
    assert_eq!(read(), at_init, "{params:?}: after exit");
    let h = 1e-4;
    for k in 0..steps {
        assert_eq!(f.step(k as f64 * h, h), OK, "{params:?}: step {k}: {:?}", f.records());
        assert_eq!(read(), at_init, "{params:?}: after step {k}");
    }
    let warned = f.records().iter().any(|r| r.category == "logStatusWarning" && r.text.contains(warning));
    (at_init, warned)
}

/// One condition of a one-strut FMU on both sides of its threshold: `below` and `above` are the
/// parameter sets just inside and just beyond it.
fn both_sides(entry: &Entry, c: &Condition, below: &[(&str, f64)], above: &[(&str, f64)], steps: usize) {
    let out = [format!("strut.{}", c.output)];
    for (params, expect) in [(below, false), (above, true)] {
        let (flags, warned) = run(entry, params, &out, c.warning, steps);
        assert_eq!(flags[0], expect, "{}: {} with {params:?}", entry.info.identifier, out[0]);
        assert_eq!(warned, expect, "{}: warning of {} with {params:?}", entry.info.identifier, out[0]);
    }
}

/// The strut's static gas state P3φ = F_static/A_p + P_at (eq. 2.5) and
/// V3φ = V_g1 (P_g1/P3φ)^(1/γ) (eq. 2.7), from the start values.
fn static_gas(info: &'static ModelInfo, f_static: f64, p_g1: f64) -> (f64, f64) {
    let p_3phi = f_static / start(info, "strut.A_p") + start(info, "strut.P_at");
    let v_3phi = start(info, "strut.V_g1") * (p_g1 / p_3phi).powf(1.0 / start(info, "strut.gamma"));
    (p_3phi, v_3phi)
}

/// RK4's stability limit on the compressible strut, min(2.785/λ, 2.828/ω): λ = β G (1/V_1 +
/// 1/V_2) with the laminar orifice conductance G = n C_d A_o sqrt(2/ρ)/sqrt(Δp_t) (eq. 2.42,
/// N5), ω² = β A_fp²/(V_2 M_fp) with A_fp = A_p/α; 2.785 and 2.828 are the ends of classical
/// RK4's stability interval on the negative real and the imaginary axis.
fn rk4_limit(info: &'static ModelInfo) -> f64 {
    let s = |n: &str| start(info, n);
    let g = s("strut.n_orifices") * s("strut.C_d") * s("strut.A_o") * (2.0 / s("strut.rho")).sqrt()
        / s("strut.dp_laminar").sqrt();
    let lambda = s("strut.beta") * g * (1.0 / s("strut.V_1") + 1.0 / s("strut.V_2"));
    let a_fp = s("strut.A_p") / s("strut.alpha");
    let omega = (s("strut.beta") * a_fp * a_fp / (s("strut.V_2") * s("strut.M_fp"))).sqrt();
    (2.785 / lambda).min(2.828 / omega)
}

/// Every design condition of the strut and the isolator, each on both sides of its threshold.
#[test]
fn strut_design_outputs_turn_on_exactly_at_their_thresholds() {
    for (id, f_static) in [
        ("HydropneumaticStrut", start(entry("HydropneumaticStrut").info, "F_static")),
        ("HydropneumaticIsolator", start(entry("HydropneumaticIsolator").info, "M") * G),
    ] {
        let e = entry(id);
        let info = e.info;
        let a_p = start(info, "strut.A_p");
        let p_g1 = start(info, "strut.P_g1");
        let (p_3phi, v_3phi) = static_gas(info, f_static, p_g1);
        // A_p d_1 ≥ V3φ: d_1 does not move V3φ.
        let d = v_3phi / a_p;
        both_sides(e, &STOP_BEYOND_GAS, &[("strut.d_1", d * (1.0 - EPS))], &[("strut.d_1", d * (1.0 + EPS))], 3);
        // P_g1 > P3φ: P_g1 does not move P3φ.
        both_sides(e, &PRECHARGE, &[("strut.P_g1", p_3phi * (1.0 - EPS))], &[("strut.P_g1", p_3phi * (1.0 + EPS))], 3);
        // Compressible: A_p d_1 ≥ V_1 and A_p d_2 ≥ V_2.
        let compressible = ("strut.fluid", 2.0);
        let d = start(info, "strut.V_1") / a_p;
        both_sides(
            e,
            &CHAMBER_1,
            &[compressible, ("strut.d_1", d * (1.0 - EPS))],
            &[compressible, ("strut.d_1", d * (1.0 + EPS))],
            3,
        );
        let d = start(info, "strut.V_2") / a_p;
        both_sides(
            e,
            &CHAMBER_2,
            &[compressible, ("strut.d_2", d * (1.0 - EPS))],
            &[compressible, ("strut.d_2", d * (1.0 + EPS))],
            3,
        );
        // The chambers are the compressible model's: beyond both thresholds, the incompressible
        // fluid has neither condition.
        let beyond =
            [("strut.d_1", 1.1 * start(info, "strut.V_1") / a_p), ("strut.d_2", 1.1 * start(info, "strut.V_2") / a_p)];
        let names = [CHAMBER_1.output, CHAMBER_2.output].map(|o| format!("strut.{o}"));
        let (flags, warned) = run(e, &beyond, &names, "can empty", 3);
        assert_eq!((flags, warned), (vec![false, false], false), "{id}: incompressible chambers");
        // RK4 beyond its stability limit on the compressible strut (one short step: RK4 at
        // 1e-4/h_rk4 substeps).
        let h = rk4_limit(info);
        let rk4 = ("solver.method", 2.0);
        both_sides(
            e,
            &RK4,
            &[compressible, rk4, ("solver.h_rk4", h * (1.0 - 1e-6))],
            &[compressible, rk4, ("solver.h_rk4", h * (1.0 + 1e-6))],
            1,
        );
        // The adaptive method, or the incompressible fluid, has no such limit.
        let names = [format!("strut.{}", RK4.output)];
        for params in [vec![compressible, ("solver.h_rk4", 2.0 * h)], vec![rk4, ("solver.h_rk4", 2.0 * h)]] {
            let (flags, warned) = run(e, &params, &names, RK4.warning, 1);
            assert_eq!((flags[0], warned), (false, false), "{id}: {params:?}");
        }
    }
}

/// The vehicle's per-station design conditions: true exactly at the hydropneumatic stations
/// (kinds 3,1,1,1,3) beyond each threshold, false at every station below it and at the
/// torsion-bar stations. The threshold uses the stations' static force `strut.F_static` (N17),
/// read from the FMU (its value is tested against N17 in the vehicle's own tests).
#[test]
fn vehicle_station_design_outputs_turn_on_exactly_at_their_thresholds() {
    let e = entry("TrackedVehicle");
    let info = e.info;
    let hp = [("station[1].kind", 3.0), ("station[5].kind", 3.0)];
    let f = Fmu::new(e);
    assert_eq!(f.set_integers(&[var(info, "station[1].kind").vr, var(info, "station[5].kind").vr], &[3, 3]), OK);
    assert_eq!(f.setup(), OK);
    assert_eq!(f.enter(), OK);
    let f_static = f.get_reals(&[var(info, "strut.F_static").vr])[0];
    drop(f);
    let a_p = start(info, "strut.A_p");
    let (p_3phi, v_3phi) = static_gas(info, f_static, start(info, "strut.P_g1"));
    let compressible = [("strut.fluid", 2.0), ("strut.M_fp", 1.0)];
    // (condition, further parameters, the parameter moved across the threshold, its edge)
    type Case<'a> = (&'a Condition, Vec<(&'a str, f64)>, &'a str, f64);
    let cases: Vec<Case> = vec![
        (&STOP_BEYOND_GAS, vec![], "strut.d_1", v_3phi / a_p),
        (&PRECHARGE, vec![], "strut.P_g1", p_3phi),
        (&CHAMBER_1, compressible.to_vec(), "strut.d_1", start(info, "strut.V_1") / a_p),
        (&CHAMBER_2, compressible.to_vec(), "strut.d_2", start(info, "strut.V_2") / a_p),
    ];
    for (c, extra, name, edge) in cases {
        let outputs: Vec<String> = (1..=5).map(|i| format!("station[{i}].{}", c.output)).collect();
        for (side, expect) in [(1.0 - EPS, false), (1.0 + EPS, true)] {
            let params: Vec<(&str, f64)> = [hp.to_vec(), extra.clone(), vec![(name, edge * side)]].concat();
            let (flags, warned) = run(e, &params, &outputs, c.warning, 3);
            assert_eq!(flags, vec![expect, false, false, false, expect], "{}: {params:?}", c.output);
            assert_eq!(warned, expect, "warning of {}: {params:?}", c.output);
            // Torsion bars everywhere: no strut, no condition.
            let (flags, _) = run(e, &[extra.clone(), vec![(name, edge * side)]].concat(), &outputs, c.warning, 1);
            assert_eq!(flags, vec![false; 5], "{} without hydropneumatic stations", c.output);
        }
    }
}
