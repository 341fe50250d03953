//! One file per FMU: glue between physics and the model contract.

pub mod generated;

use crate::model::ModelInfo;

/// One FMU served by this library: `fmi2Instantiate` picks the entry whose GUID the host passes.
pub struct Entry {
    pub info: &'static ModelInfo,
    pub model_description: &'static str,
    pub factory: crate::fmi2::Factory,
}

pub static MODELS: &[Entry] = &[];
