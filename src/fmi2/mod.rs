//! Generic FMI 2.0 co-simulation layer: one implementation of the C ABI for every model.
//!
//! - [`exports`]: the [`fmi2_export!`](crate::fmi2_export) macro that defines the 34
//!   `extern "C"` functions, one line each, over a registry of models;
//! - [`guard`]: the state table and the guard (null instance, state, `catch_unwind`);
//! - [`instance`]: `fmi2Instantiate`/`fmi2FreeInstance`, what an instance owns;
//! - [`logger`]: the host's logger callback, categories, escaping;
//! - [`slave`]: the variable store and life cycle (setup, initialization, reset);
//! - [`vars`]: get/set with causality, variability, bounds and type checks;
//! - [`step`]: `fmi2DoStep`, input/output derivatives, status getters;
//! - [`state`]: FMU state snapshots and their serialization;
//! - [`types`]: the C types.
//!
//! The layer reaches a model only through [`DynModel`], the object-safe face of
//! [`crate::model::Model`], made by the [`Factory`] of a registry [`Entry`]. It knows no model:
//! the registry is passed in from above (the crate root exports the functions over the FMUs'
//! registry, `MODELS` of the `models` module; the layer's own tests over their test model).

pub mod exports;
pub mod guard;
pub mod instance;
pub mod logger;
pub mod slave;
pub mod state;
pub mod step;
pub mod types;
pub mod vars;

#[cfg(test)]
mod tests;

use crate::model::{Experiment, InputSignal, Log, Model, ModelError, ModelInfo, Values, VarInfo};

/// Builds the (not yet initialized) model of one registry entry.
pub type Factory = fn() -> Box<dyn DynModel>;

/// One FMU served by a library: `fmi2Instantiate` picks the entry whose GUID the host passes.
pub struct Entry {
    pub info: &'static ModelInfo,
    /// The final modelDescription.xml text that goes into the FMU.
    pub model_description: &'static str,
    pub factory: Factory,
}

/// The models one FMU library serves.
pub type Registry = &'static [Entry];

/// The [`Factory`] of model `M`: `crate::fmi2::factory::<strut::Strut>`.
pub fn factory<M: Model>() -> Box<dyn DynModel> {
    Box::new(Slot::<M>(None))
}

/// A model behind a vtable, empty until [`DynModel::initialize`] succeeds. The FMI layer owns
/// everything else (values, time, state machine), so this is a thin adapter over [`Model`].
pub trait DynModel: Send {
    fn info(&self) -> &'static ModelInfo;
    /// Deep copy (`fmi2GetFMUstate`).
    fn clone_box(&self) -> Box<dyn DynModel>;
    /// An empty model of the same type (scratch initialization, deserialization).
    fn fresh(&self) -> Box<dyn DynModel>;
    fn is_initialized(&self) -> bool;
    /// Back to empty (`fmi2Reset`).
    fn clear(&mut self);
    /// [`Model::initialize`]; on success the model is held, on error it stays as it was.
    fn initialize(&mut self, values: &Values, experiment: &Experiment, log: &mut dyn Log) -> Result<(), ModelError>;
    fn check_set_real(&self, var: &VarInfo, value: f64) -> Result<(), ModelError>;
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &Values,
        inputs: &InputSignal<'_>,
        log: &mut dyn Log,
    ) -> Result<(), ModelError>;
    /// No-op when empty.
    fn outputs(&self, values: &mut Values);
    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64>;
    /// Nothing when empty.
    fn write_state(&self, out: &mut Vec<u8>);
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}

struct Slot<M: Model>(Option<M>);

const NOT_INITIALIZED: &str = "the model is not initialized (fmi2ExitInitializationMode has not succeeded)";

impl<M: Model> DynModel for Slot<M> {
    fn info(&self) -> &'static ModelInfo {
        M::info()
    }
    fn clone_box(&self) -> Box<dyn DynModel> {
        Box::new(Slot(self.0.clone()))
    }
    fn fresh(&self) -> Box<dyn DynModel> {
        Box::new(Slot::<M>(None))
    }
    fn is_initialized(&self) -> bool {
        self.0.is_some()
    }
    fn clear(&mut self) {
        self.0 = None;
    }
    fn initialize(&mut self, values: &Values, experiment: &Experiment, log: &mut dyn Log) -> Result<(), ModelError> {
        self.0 = Some(M::initialize(values, experiment, log)?);
        Ok(())
    }
    fn check_set_real(&self, var: &VarInfo, value: f64) -> Result<(), ModelError> {
        M::check_set_real(var, value)
    }
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &Values,
        inputs: &InputSignal<'_>,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        match &mut self.0 {
            Some(m) => m.do_step(t, h, values, inputs, log),
            None => Err(ModelError::error(NOT_INITIALIZED)),
        }
    }
    fn outputs(&self, values: &mut Values) {
        if let Some(m) = &self.0 {
            m.outputs(values)
        }
    }
    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        self.0.as_ref()?.output_derivative(var, values, ders)
    }
    fn write_state(&self, out: &mut Vec<u8>) {
        if let Some(m) = &self.0 {
            m.write_state(out)
        }
    }
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        match &mut self.0 {
            Some(m) => m.read_state(bytes),
            None => Err(ModelError::error(NOT_INITIALIZED)),
        }
    }
}
