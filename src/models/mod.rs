//! One file per FMU: glue between physics and the model contract, and the registry through
//! which the single FMU library serves every model (the crate root exports the FMI layer over
//! [`MODELS`]).

pub mod driveline;
pub mod groups;
pub mod isolator;
#[cfg(test)]
pub(crate) mod rate_check;
pub mod road_profile;
pub mod skyhook;
pub mod sprung_mass;
pub mod strut;
pub mod vehicle;

pub use crate::fmi2::Entry;

/// Every FMU this crate builds (the xtask packages one `.fmu` per entry).
pub static MODELS: &[Entry] = &[
    Entry {
        info: &strut::gen::INFO,
        model_description: strut::gen::MODEL_DESCRIPTION,
        factory: crate::fmi2::factory::<strut::Strut>,
    },
    Entry {
        info: &isolator::gen::INFO,
        model_description: isolator::gen::MODEL_DESCRIPTION,
        factory: crate::fmi2::factory::<isolator::Isolator>,
    },
    Entry {
        info: &vehicle::gen::INFO,
        model_description: vehicle::gen::MODEL_DESCRIPTION,
        factory: crate::fmi2::factory::<vehicle::Vehicle>,
    },
    Entry {
        info: &driveline::gen::INFO,
        model_description: driveline::gen::MODEL_DESCRIPTION,
        factory: crate::fmi2::factory::<driveline::Driveline>,
    },
    Entry {
        info: &skyhook::gen::INFO,
        model_description: skyhook::gen::MODEL_DESCRIPTION,
        factory: crate::fmi2::factory::<skyhook::Skyhook>,
    },
    Entry {
        info: &sprung_mass::gen::INFO,
        model_description: sprung_mass::gen::MODEL_DESCRIPTION,
        factory: crate::fmi2::factory::<sprung_mass::SprungMass>,
    },
    Entry {
        info: &road_profile::gen::INFO,
        model_description: road_profile::gen::MODEL_DESCRIPTION,
        factory: crate::fmi2::factory::<road_profile::RoadProfile>,
    },
];
