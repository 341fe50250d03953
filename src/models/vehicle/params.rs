//! The vehicle's parameters from the store into the physics's types, and the physics's
//! parameter errors named by the FMU's variables (from the generated slot tables).

use super::gen::groups::{STRUT_PARAMS, TERRAIN};
use super::gen::INFO;
use super::gen::{enums, integer, real};
use crate::model::{Experiment, ModelError, Values};
use crate::models::groups::{self, number, real_name};
use crate::physics::vehicle::damper::Damper;
use crate::physics::vehicle::dynamics::VehicleParams;
use crate::physics::vehicle::geometry::{VehicleGeometry, N_STATIONS};
use crate::physics::vehicle::hp_station::Sizing;
use crate::physics::vehicle::hull_point::HullPoint;
use crate::physics::vehicle::mass_matrix::Inertia;
use crate::physics::vehicle::terrain::{trailing_offsets, Terrain};
use crate::physics::vehicle::torsion_bar::TorsionBar;
use crate::physics::vehicle::track::TrackParams;
use crate::physics::vehicle::{ParamError, StationKind};

/// The station kind of every station (`station[i].kind`); an unknown code is refused naming
/// the station's variable and every valid item.
pub(super) fn kinds_of(values: &Values) -> Result<[StationKind; N_STATIONS], ModelError> {
    let mut kinds = [StationKind::TorsionBar; N_STATIONS];
    for (kind, &slot) in kinds.iter_mut().zip(&integer::STATION_KIND) {
        *kind = groups::choose(
            groups::integer_name(&INFO, slot),
            values.integers[slot],
            &[
                (enums::station_kind::TORSION_BAR, "torsion_bar", StationKind::TorsionBar),
                (enums::station_kind::TORSION_BAR_DAMPER, "torsion_bar_damper", StationKind::TorsionBarDamper),
                (enums::station_kind::HYDROPNEUMATIC, "hydropneumatic", StationKind::Hydropneumatic),
            ],
        )?;
    }
    Ok(kinds)
}

/// The reals at `slots`, one per station.
fn per_station(values: &Values, slots: &[usize; N_STATIONS]) -> [f64; N_STATIONS] {
    slots.map(|s| values.reals[s])
}

/// The vehicle's parameters; the strut's through the shared `strut.*` group (an unknown
/// `strut.fluid` or `strut.sizing` code is an error).
pub(super) fn vehicle_params(values: &Values, kinds: [StationKind; N_STATIONS]) -> Result<VehicleParams, ModelError> {
    let r = &values.reals;
    let sizing = groups::choose(
        groups::integer_name(&INFO, integer::STRUT_SIZING),
        values.integers[integer::STRUT_SIZING],
        &[
            (enums::strut_sizing::EQUILIBRIUM, "equilibrium", Sizing::Equilibrium),
            (enums::strut_sizing::THESIS_A5, "thesis_A5", Sizing::ThesisA5),
        ],
    )?;
    Ok(VehicleParams {
        geometry: VehicleGeometry {
            l_cg: r[real::HULL_L_CG],
            h_cg: r[real::HULL_H_CG],
            l: per_station(values, &real::STATION_L),
            l_s: per_station(values, &real::STATION_L_S),
            h_s: r[real::HULL_H_S],
            l_sp: r[real::TRACK_L_SP],
            l_id: r[real::TRACK_L_ID],
            r_arm: r[real::ARM_R],
            r_s: r[real::ARM_R_S],
            theta_o: r[real::ARM_THETA_O],
            lambda: r[real::ARM_LAMBDA],
            zeta: r[real::ARM_ZETA],
        },
        inertia: Inertia { m_h: r[real::HULL_M_H], j_h: r[real::HULL_J_H], m_w: per_station(values, &real::WHEEL_M_W) },
        track: TrackParams {
            k_w: r[real::TRACK_K_W],
            k_p: r[real::TRACK_K_P],
            mu_s: r[real::TRACK_MU_S],
            mu_w: r[real::TRACK_MU_W],
            mu_id: r[real::TRACK_MU_ID],
        },
        torsion_bar: TorsionBar {
            k_t: r[real::TORSION_BAR_K_T],
            k_t_stop: r[real::TORSION_BAR_K_T_STOP],
            theta_b: r[real::TORSION_BAR_THETA_B],
        },
        damper: Damper {
            c_bleed_compression: r[real::DAMPER_C_BLEED_COMPRESSION],
            c_bleed_extension: r[real::DAMPER_C_BLEED_EXTENSION],
            c_blowoff_compression: r[real::DAMPER_C_BLOWOFF_COMPRESSION],
            c_blowoff_extension: r[real::DAMPER_C_BLOWOFF_EXTENSION],
            v_break: r[real::DAMPER_V_BREAK],
        },
        kinds,
        strut: groups::strut::params(&INFO, &STRUT_PARAMS, values)?,
        sizing,
    })
}

/// The terrain under the wheels (`terrain.*`), wheel i trailing wheel 1 by L_i − L_1.
pub(super) fn terrain_of(
    values: &Values,
    l: &[f64; N_STATIONS],
    experiment: &Experiment,
) -> Result<Terrain, ModelError> {
    let resources = experiment.resource_dir.as_deref();
    match groups::terrain::terrain(&INFO, &TERRAIN, values, trailing_offsets(l), experiment.start_time, resources)? {
        // the vehicle's own member of the terrain: the harmonic amplitude's rise (`terrain.t_ramp`)
        Terrain::Harmonic(h) => {
            Ok(Terrain::Harmonic(h.with_ramp(values.reals[real::TERRAIN_T_RAMP]).map_err(|e| param_error(&e))?))
        }
        terrain => Ok(terrain),
    }
}

/// An orifice-area factor must be finite and > 0 (`station[i].u_orifice`, i = `i + 1`).
pub(super) fn check_u_orifice(i: usize, u: f64) -> Result<(), ModelError> {
    if u.is_finite() && u > 0.0 {
        Ok(())
    } else {
        Err(ModelError::error(format!(
            "{} = {u} must be finite and > 0 (orifice-area factor)",
            real_name(&INFO, real::STATION_U_ORIFICE[i])
        )))
    }
}

/// The vehicle physics's symbols of its scalar parameters (thesis nomenclature) and the reals
/// slot of the FMU variable holding each.
const SCALARS: [(&str, usize); 31] = [
    ("M_h", real::HULL_M_H),
    ("J_h", real::HULL_J_H),
    ("L_cg", real::HULL_L_CG),
    ("H_cg", real::HULL_H_CG),
    ("H_s", real::HULL_H_S),
    ("L_sp", real::TRACK_L_SP),
    ("L_ID", real::TRACK_L_ID),
    ("K_w", real::TRACK_K_W),
    ("K_p", real::TRACK_K_P),
    ("mu_s", real::TRACK_MU_S),
    ("mu_w", real::TRACK_MU_W),
    ("mu_ID", real::TRACK_MU_ID),
    ("R", real::ARM_R),
    ("r_s", real::ARM_R_S),
    ("theta_o", real::ARM_THETA_O),
    ("lambda", real::ARM_LAMBDA),
    ("zeta", real::ARM_ZETA),
    ("K_t", real::TORSION_BAR_K_T),
    ("K_t_stop", real::TORSION_BAR_K_T_STOP),
    ("theta_b", real::TORSION_BAR_THETA_B),
    ("C_bleed_compression", real::DAMPER_C_BLEED_COMPRESSION),
    ("C_bleed_extension", real::DAMPER_C_BLEED_EXTENSION),
    ("C_blowoff_compression", real::DAMPER_C_BLOWOFF_COMPRESSION),
    ("C_blowoff_extension", real::DAMPER_C_BLOWOFF_EXTENSION),
    ("v_break", real::DAMPER_V_BREAK),
    ("r_B", real::TERRAIN_R_B),
    ("x_o", real::TERRAIN_X_O),
    ("Y", real::TERRAIN_Y),
    ("t_ramp", real::TERRAIN_T_RAMP),
    ("L_d", real::DRIVER_L),
    ("H_d", real::DRIVER_H),
];

/// The per-station parameters: symbol and the slots of `station[i]`/`wheel[i]`.
const PER_STATION: [(&str, [usize; N_STATIONS]); 3] =
    [("L", real::STATION_L), ("L_s", real::STATION_L_S), ("m_w", real::WHEEL_M_W)];

/// The FMU variable of physics symbol `name` (of station `station`, 0-based); the terrain
/// frequency `f` is `terrain.f`.
pub(super) fn variable_of(name: &'static str, station: Option<usize>) -> &'static str {
    let slot = match station {
        Some(i) => PER_STATION.iter().find(|(n, _)| *n == name).map(|(_, s)| s[i]),
        None if name == "f" => Some(real::TERRAIN_F),
        None => SCALARS.iter().find(|(n, _)| *n == name).map(|(_, s)| *s),
    };
    slot.map_or(name, |s| real_name(&INFO, s))
}

/// A vehicle physics parameter error as the FMU's message, naming the variables.
pub(super) fn param_error(e: &ParamError) -> ModelError {
    match e {
        ParamError::Range { name, station, value, range } => {
            groups::invalid(variable_of(name, *station), number(*value), range)
        }
        ParamError::Design { names, station, why } => {
            let vars: Vec<&str> = names
                .iter()
                .map(|n| variable_of(n, if PER_STATION.iter().any(|(p, _)| p == n) { *station } else { None }))
                .collect();
            let at = station.map(|i| format!("station[{}]: ", i + 1)).unwrap_or_default();
            if vars.is_empty() {
                ModelError::error(format!("{at}{why}"))
            } else {
                ModelError::error(format!("{at}{why} (parameters {})", vars.join(", ")))
            }
        }
        ParamError::Strut(e) => groups::strut::param_error(&INFO, &STRUT_PARAMS, e, &[("F_static", "strut.F_static")]),
    }
}

/// The driver's seat on the hull (`driver.L`, `driver.H`).
pub(super) fn driver_of(values: &Values, g: &VehicleGeometry) -> Result<HullPoint, ModelError> {
    HullPoint::driver(values.reals[real::DRIVER_L], values.reals[real::DRIVER_H], g).map_err(|e| param_error(&e))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The items `(value, name)` of the enumeration type `ty` in the packaged model description.
    fn xml_items(ty: &str) -> Vec<(i32, String)> {
        let xml = super::super::gen::MODEL_DESCRIPTION;
        let start = xml.find(&format!("<SimpleType name=\"{ty}\"")).expect("the type");
        let block = &xml[start..start + xml[start..].find("</SimpleType>").unwrap()];
        block
            .split("<Item ")
            .skip(1)
            .map(|item| {
                let attr = |a: &str| item.split(&format!("{a}=\"")).nth(1).unwrap().split('"').next().unwrap();
                (attr("value").parse().unwrap(), attr("name").to_string())
            })
            .collect()
    }

    fn message_listing(name: &str, code: i32, items: &[(i32, String)]) -> String {
        let items: Vec<String> = items.iter().map(|(c, n)| format!("{c} ({n})")).collect();
        format!("parameter {name} = {code} is invalid: valid items {}", items.join(", "))
    }

    /// Every station kind item of the XML gives the physics's kind of its name; an unknown code
    /// is refused naming the station's variable and every item as the XML names them.
    #[test]
    fn station_kinds_through_choose_name_every_item() {
        let items = xml_items("StationKind");
        assert_eq!(items.len(), 3);
        for (code, name) in &items {
            let mut v = Values::from_start(&INFO);
            v.integers[integer::STATION_KIND[2]] = *code;
            let want = match name.as_str() {
                "torsion_bar" => StationKind::TorsionBar,
                "torsion_bar_damper" => StationKind::TorsionBarDamper,
                "hydropneumatic" => StationKind::Hydropneumatic,
                other => panic!("an item {other} the glue does not know"),
            };
            assert_eq!(kinds_of(&v).unwrap()[2], want);
        }
        for (station, bad) in [(0, 0), (3, 7)] {
            let mut v = Values::from_start(&INFO);
            v.integers[integer::STATION_KIND[station]] = bad;
            let e = kinds_of(&v).unwrap_err();
            assert_eq!(e.message, message_listing(&format!("station[{}].kind", station + 1), bad, &items));
        }
    }

    /// `strut.sizing`: each XML item gives the sizing of its name; an unknown code is refused
    /// listing the items as the XML names them.
    #[test]
    fn strut_sizing_through_choose_names_every_item() {
        let items = xml_items("StrutSizing");
        let kinds = [StationKind::Hydropneumatic; N_STATIONS];
        for (code, name) in &items {
            let mut v = Values::from_start(&INFO);
            v.integers[integer::STRUT_SIZING] = *code;
            let want = match name.as_str() {
                "equilibrium" => Sizing::Equilibrium,
                "thesis_A5" => Sizing::ThesisA5,
                other => panic!("an item {other} the glue does not know"),
            };
            assert_eq!(vehicle_params(&v, kinds).unwrap().sizing, want);
        }
        let mut v = Values::from_start(&INFO);
        v.integers[integer::STRUT_SIZING] = 3;
        let e = vehicle_params(&v, kinds).unwrap_err();
        assert_eq!(e.message, message_listing("strut.sizing", 3, &items));
    }
}
