//! Checks of the code build.rs generates from `modelDescription/`, and the way to include it:
//! inside a module, with `crate::model` pointing at the contract (models do
//! `mod generated { include!(concat!(env!("OUT_DIR"), "/HydropneumaticIsolator.rs")); }`).

/// The generated code names `crate::model::…`; in this test crate that is the library's module.
mod model {
    pub use hydropneumatic::model::*;
}

mod strut {
    include!(concat!(env!("OUT_DIR"), "/HydropneumaticStrut.rs"));
}

mod isolator {
    include!(concat!(env!("OUT_DIR"), "/HydropneumaticIsolator.rs"));
}

use hydropneumatic::model::{Causality, Initial, ModelInfo, Values, VarType, Variability};

fn infos() -> [&'static ModelInfo; 2] {
    [&strut::INFO, &isolator::INFO]
}

#[test]
fn variables_are_sorted_by_value_reference_and_slots_are_dense() {
    for info in infos() {
        assert!(info.variables.windows(2).all(|w| w[0].vr < w[1].vr), "{}: not sorted by vr", info.identifier);
        for (ty, n) in
            [(VarType::Real, info.n_reals), (VarType::Integer, info.n_integers), (VarType::Boolean, info.n_booleans)]
        {
            let mut slots: Vec<usize> = info
                .variables
                .iter()
                .filter(|v| v.ty == ty || (ty == VarType::Integer && v.ty == VarType::Enumeration))
                .map(|v| v.slot)
                .collect();
            slots.sort();
            assert_eq!(slots, (0..n).collect::<Vec<_>>(), "{}: {ty:?} slots", info.identifier);
        }
        for v in info.variables {
            assert!(std::ptr::eq(info.lookup(v.vr).unwrap(), v));
        }
        assert!(info.lookup(999_999).is_none());
    }
}

#[test]
fn counts_match_the_interface_of_issue_2() {
    // 22 strut parameters + 4 solver + 19 strut outputs (13 Real, 6 Boolean: cavitation, the
    // design's four validity conditions and the RK4 stability condition), plus the model's own
    // (the isolator's `excitation.beyond_travel` among them; the strut's `input_extrapolation`
    // selector).
    assert_eq!(strut::INFO.variables.len(), 22 + 4 + 19 + 1 + 3 + 1 + 1);
    assert_eq!(isolator::INFO.variables.len(), 22 + 4 + 19 + 8 + 3 + 7);
    assert_eq!((strut::INFO.n_integers, strut::INFO.n_booleans), (5, 6));
    assert_eq!((isolator::INFO.n_integers, isolator::INFO.n_booleans), (6, 7));
    assert_eq!(strut::INFO.n_reals, strut::INFO.variables.len() - 11);
}

#[test]
fn guid_has_uuid_form_and_differs_between_models() {
    for info in infos() {
        let g = info.guid.as_bytes();
        assert_eq!(g.len(), 38, "{}", info.guid);
        assert_eq!((g[0], g[37]), (b'{', b'}'));
        for (i, &c) in g[1..37].iter().enumerate() {
            if [8, 13, 18, 23].contains(&i) {
                assert_eq!(c, b'-', "{}", info.guid);
            } else {
                assert!(c.is_ascii_hexdigit() && !c.is_ascii_uppercase(), "{}", info.guid);
            }
        }
        assert_eq!(g[15], b'8', "UUID version 8: {}", info.guid);
    }
    assert_ne!(strut::INFO.guid, isolator::INFO.guid);
}

#[test]
fn model_description_is_the_final_xml() {
    for (info, md) in [(&strut::INFO, strut::MODEL_DESCRIPTION), (&isolator::INFO, isolator::MODEL_DESCRIPTION)] {
        assert!(md.contains(&format!("guid=\"{}\"", info.guid)), "{}", info.identifier);
        assert!(md.contains(&format!("modelIdentifier=\"{}\"", info.identifier)));
        assert!(md.contains("<ModelStructure>") && md.contains("<Outputs>") && md.contains("<InitialUnknowns>"));
        assert_eq!(md.matches("<fmiModelDescription").count(), 1);
        assert!(md.trim_end().ends_with("</fmiModelDescription>"));
        // One <Unknown> per output in Outputs and again in InitialUnknowns (outputs are calculated).
        let outputs = info.variables.iter().filter(|v| v.causality == Causality::Output).count();
        assert_eq!(md.matches("<Unknown index=").count(), 2 * outputs, "{}", info.identifier);
        // Every variable appears once, with its value reference.
        for v in info.variables {
            let decl = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
            assert_eq!(md.matches(&decl).count(), 1, "{}: {decl}", info.identifier);
        }
    }
}

#[test]
fn constants_follow_the_naming_convention() {
    assert_eq!(isolator::vr::STRUT_A_P, 1);
    assert_eq!(isolator::INFO.lookup(isolator::vr::STRUT_A_P).unwrap().name, "strut.A_p");
    assert_eq!(isolator::INFO.lookup(isolator::vr::EXCITATION_T_0).unwrap().name, "excitation.t_0");
    assert_eq!(isolator::INFO.lookup(isolator::vr::A_P).unwrap().name, "a_p");
    assert_eq!(strut::INFO.lookup(strut::vr::F_DYN).unwrap().name, "F_dyn");
    // Slot constants index the store of their type.
    let v = isolator::INFO.lookup(isolator::vr::Z_P).unwrap();
    assert_eq!((v.ty, v.slot), (VarType::Real, isolator::real::Z_P));
    let v = isolator::INFO.lookup(isolator::vr::STRUT_N_ORIFICES).unwrap();
    assert_eq!((v.ty, v.slot), (VarType::Integer, isolator::integer::STRUT_N_ORIFICES));
    let v = isolator::INFO.lookup(isolator::vr::SPRING).unwrap();
    // Mode selectors are Integers (libcosim and ecos ignore Enumeration variables).
    assert_eq!((v.ty, v.slot), (VarType::Integer, isolator::integer::SPRING));
    let v = strut::INFO.lookup(strut::vr::STRUT_CAVITATION).unwrap();
    assert_eq!(
        (v.ty, v.slot, v.variability),
        (VarType::Boolean, strut::boolean::STRUT_CAVITATION, Variability::Discrete)
    );
    assert_eq!(isolator::enums::excitation_kind::HARMONIC, 4);
    assert_eq!(isolator::enums::spring::LINEAR, 2);
    assert_eq!(strut::enums::fluid::COMPRESSIBLE, 2);
    assert_eq!(strut::enums::solver_method::RK4, 2);
}

#[test]
fn start_values_are_the_documented_defaults() {
    let values = Values::from_start(&isolator::INFO);
    use isolator::{enums, integer, real};
    assert_eq!(values.reals[real::STRUT_A_P], 0.006);
    assert_eq!(values.reals[real::STRUT_D_1], 0.1); // note N2
    assert_eq!(values.reals[real::STRUT_F_CF], 0.0); // N3
    assert_eq!(values.reals[real::STRUT_V_1], 1.2e-3); // N4
    assert_eq!(values.reals[real::STRUT_DP_LAMINAR], 10.0); // N5
    assert_eq!(values.reals[real::STRUT_BETA], 1.374e9);
    assert_eq!(values.reals[real::M], 500.0);
    assert_eq!(values.reals[real::EXCITATION_OMEGA_O], 7.9159);
    assert_eq!(values.integers[integer::STRUT_N_ORIFICES], 4);
    assert_eq!(values.integers[integer::STRUT_FLUID], enums::fluid::INCOMPRESSIBLE);
    assert_eq!(values.integers[integer::EXCITATION_KIND], enums::excitation_kind::HARMONIC);
    assert_eq!(values.integers[integer::SOLVER_METHOD], enums::solver_method::ADAPTIVE);
    let s = Values::from_start(&strut::INFO);
    assert_eq!(s.reals[strut::real::F_STATIC], 4905.0);
    assert_eq!(isolator::INFO.default_tolerance, 1e-6);
}

#[test]
fn causality_rules_are_carried_over() {
    for info in infos() {
        for v in info.variables {
            match v.causality {
                Causality::Parameter => {
                    assert_eq!((v.variability, v.initial), (Variability::Fixed, Initial::Exact), "{}", v.name)
                }
                Causality::Input => assert_eq!(v.variability, Variability::Continuous, "{}", v.name),
                Causality::Output => assert_eq!(v.initial, Initial::Calculated, "{}", v.name),
                other => panic!("{}: unexpected causality {other:?}", v.name),
            }
        }
        let e = info.variables.iter().find(|v| v.name == "solver.method").unwrap();
        assert_eq!((e.min, e.max), (Some(1.0), Some(2.0)), "enumeration range from its items");
        let c = info.variables.iter().find(|v| v.name == "strut.C_d").unwrap();
        assert_eq!((c.min, c.max), (Some(0.0), Some(1.0)));
    }
}
