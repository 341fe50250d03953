//! The group readers once, and per FMU that its generated groups are wired to its variables.

use super::*;
use crate::model::slots::{ExcitationSlots, SolverSlots, StrutOutputSlots, StrutParamSlots};
use crate::model::{Experiment, Values};
use crate::models::{isolator, strut as strut_fmu, vehicle};
use crate::physics::strut::Fluid;
use crate::solver::Method;

fn experiment() -> Experiment {
    Experiment { start_time: 0.0, tolerance: 1e-6, stop_time: None, resource_dir: None }
}

/// Every member's slot holds the variable `prefix + name` of the FMU.
fn assert_wired(info: &ModelInfo, prefix: &str, names: &[&str], slots: &[usize]) {
    for (name, &slot) in names.iter().zip(slots) {
        let want = format!("{prefix}{name}");
        let found = info.variables.iter().any(|v| v.slot == slot && v.name == want);
        assert!(found, "{}: {want} not at slot {slot}", info.identifier);
    }
}

#[test]
fn every_fmu_has_its_groups_wired_to_its_variables() {
    let p = StrutParamSlots::PREFIX;
    for (info, slots) in [
        (&strut_fmu::gen::INFO, strut_fmu::gen::groups::STRUT_PARAMS),
        (&isolator::gen::INFO, isolator::gen::groups::STRUT_PARAMS),
        (&vehicle::gen::INFO, vehicle::gen::groups::STRUT_PARAMS),
    ] {
        assert_wired(info, p, &StrutParamSlots::NAMES, &slots.slots());
    }
    for (info, slots) in [
        (&strut_fmu::gen::INFO, strut_fmu::gen::groups::SOLVER),
        (&isolator::gen::INFO, isolator::gen::groups::SOLVER),
        (&vehicle::gen::INFO, vehicle::gen::groups::SOLVER),
    ] {
        assert_wired(info, SolverSlots::PREFIX, &SolverSlots::NAMES, &slots.slots());
    }
    for (info, slots) in [
        (&strut_fmu::gen::INFO, strut_fmu::gen::groups::STRUT_OUTPUTS),
        (&isolator::gen::INFO, isolator::gen::groups::STRUT_OUTPUTS),
    ] {
        assert_wired(info, StrutOutputSlots::PREFIX, &StrutOutputSlots::NAMES, &slots.slots());
    }
    let slots = isolator::gen::groups::EXCITATION;
    assert_wired(&isolator::gen::INFO, ExcitationSlots::PREFIX, &ExcitationSlots::NAMES, &slots.slots());
}

#[test]
fn an_unknown_fluid_code_is_an_error_naming_it_in_every_fmu() {
    for (info, slots) in [
        (&strut_fmu::gen::INFO, strut_fmu::gen::groups::STRUT_PARAMS),
        (&isolator::gen::INFO, isolator::gen::groups::STRUT_PARAMS),
        (&vehicle::gen::INFO, vehicle::gen::groups::STRUT_PARAMS),
    ] {
        let mut v = Values::from_start(info);
        assert_eq!(strut::params(info, &slots, &v).unwrap().fluid, Fluid::Incompressible);
        v.integers[slots.fluid] = crate::model::slots::fluid::COMPRESSIBLE;
        assert_eq!(strut::params(info, &slots, &v).unwrap().fluid, Fluid::Compressible);
        v.integers[slots.fluid] = 3;
        let e = strut::params(info, &slots, &v).unwrap_err();
        assert!(e.message.contains("strut.fluid = 3 is invalid"), "{}: {}", info.identifier, e.message);
    }
}

#[test]
fn the_solver_settings_are_checked_alike_in_every_fmu() {
    for (info, slots) in [
        (&strut_fmu::gen::INFO, strut_fmu::gen::groups::SOLVER),
        (&isolator::gen::INFO, isolator::gen::groups::SOLVER),
        (&vehicle::gen::INFO, vehicle::gen::groups::SOLVER),
    ] {
        let v = Values::from_start(info);
        let s = solver::settings(info, &slots, &v, &experiment(), false).unwrap();
        assert_eq!(s.method, Method::DormandPrince);
        assert_eq!(solver::settings(info, &slots, &v, &experiment(), true).unwrap().method, Method::Rosenbrock);
        for (h_max, ok) in [(1e-3, true), (f64::INFINITY, false), (f64::NAN, false), (0.0, false), (-1.0, false)] {
            let mut w = v.clone();
            w.reals[slots.h_max] = h_max;
            let r = solver::settings(info, &slots, &w, &experiment(), false);
            assert_eq!(r.is_ok(), ok, "{}: h_max = {h_max}", info.identifier);
            if let Err(e) = r {
                assert!(e.message.contains(&format!("solver.h_max = {h_max}")), "{}", e.message);
            }
        }
        let mut w = v.clone();
        w.reals[slots.h_rk4] = f64::INFINITY;
        assert!(solver::settings(info, &slots, &w, &experiment(), false).is_err());
        let mut w = v.clone();
        w.integers[slots.method] = 9;
        let e = solver::settings(info, &slots, &w, &experiment(), false).unwrap_err();
        assert!(e.message.contains("solver.method = 9 is invalid: valid items 1 (adaptive), 2 (rk4)"), "{}", e.message);
        let tight = Experiment { tolerance: 1.0, ..experiment() };
        assert!(solver::settings(info, &slots, &v, &tight, false).is_err());
    }
}

#[test]
fn strut_physics_errors_name_the_fmus_variable() {
    use crate::physics::strut::ParamError;
    let e = ParamError { name: "gamma", value: 0.5, range: ">= 1" };
    let m = strut::param_error(&vehicle::gen::INFO, &vehicle::gen::groups::STRUT_PARAMS, &e, &[]);
    assert_eq!(m.message, "parameter strut.gamma = 0.5 is invalid: valid range >= 1");
    let e = ParamError { name: "F_static", value: -1.0, range: "> 0" };
    let m = strut::param_error(
        &strut_fmu::gen::INFO,
        &strut_fmu::gen::groups::STRUT_PARAMS,
        &e,
        &[("F_static", "F_static")],
    );
    assert_eq!(m.message, "parameter F_static = -1 is invalid: valid range > 0");
}

#[test]
fn a_mode_selector_maps_its_codes_and_refuses_others_listing_the_items() {
    let items = [(1, "hold", 'h'), (2, "linear", 'l')];
    assert_eq!(super::choose("F_extrapolation", 2, &items).unwrap(), 'l');
    assert_eq!(super::choose("F_extrapolation", 1, &items).unwrap(), 'h');
    let e = super::choose("F_extrapolation", 7, &items).unwrap_err().to_string();
    assert!(e.contains("parameter F_extrapolation = 7 is invalid: valid items 1 (hold), 2 (linear)"), "{e}");
}
