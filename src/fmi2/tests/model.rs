//! A small model for the layer's own tests: `x' = u(t) − k·x` by `n` RK4 substeps,
//! `y = gain·k·x + u`, with switches that make it warn, discard, fail or panic on demand.

use crate::fmi2::{factory, Entry};
use crate::model::{
    state_bytes, Causality, Experiment, Initial, InputSignal, Log, LogCategory, Model, ModelError, ModelInfo, Values,
    VarInfo, VarType, Variability,
};

pub mod vr {
    pub const K: u32 = 0;
    pub const U: u32 = 1;
    pub const Y: u32 = 2;
    pub const GAIN: u32 = 3;
    pub const K2: u32 = 4;
    pub const MODE: u32 = 5;
    pub const N: u32 = 6;
    pub const SATURATED: u32 = 7;
    pub const X_MAX: u32 = 8;
    pub const ENABLED: u32 = 9;
    pub const X: u32 = 10;
    pub const X0: u32 = 11;
    pub const TOL_USED: u32 = 12;
}

/// `mode` enumeration items.
pub mod mode {
    pub const PANIC_IN_STEP: i32 = 2;
    pub const PANIC_IN_INITIALIZE: i32 = 3;
}

mod real {
    pub const K: usize = 0;
    pub const U: usize = 1;
    pub const Y: usize = 2;
    pub const GAIN: usize = 3;
    pub const K2: usize = 4;
    pub const X_MAX: usize = 5;
    pub const X: usize = 6;
    pub const X0: usize = 7;
    pub const TOL_USED: usize = 8;
}

#[allow(clippy::too_many_arguments)]
const fn var(
    name: &'static str,
    vr: u32,
    ty: VarType,
    causality: Causality,
    variability: Variability,
    initial: Initial,
    slot: usize,
    start: f64,
    min: Option<f64>,
    max: Option<f64>,
) -> VarInfo {
    VarInfo { name, vr, ty, causality, variability, initial, slot, start, min, max, unit: "", description: "" }
}

use Causality as C;
use Initial as I;
use VarType as T;
use Variability as V;

pub static VARIABLES: [VarInfo; 13] = [
    var("k", vr::K, T::Real, C::Parameter, V::Fixed, I::Exact, real::K, 2.0, Some(0.0), Some(100.0)),
    var("u", vr::U, T::Real, C::Input, V::Continuous, I::Exact, real::U, 0.0, None, None),
    var("y", vr::Y, T::Real, C::Output, V::Continuous, I::Calculated, real::Y, 0.0, None, None),
    var("gain", vr::GAIN, T::Real, C::Parameter, V::Tunable, I::Exact, real::GAIN, 1.0, None, None),
    var("k2", vr::K2, T::Real, C::CalculatedParameter, V::Fixed, I::Calculated, real::K2, 0.0, None, None),
    var("mode", vr::MODE, T::Enumeration, C::Parameter, V::Fixed, I::Exact, 0, 1.0, Some(1.0), Some(3.0)),
    var("n", vr::N, T::Integer, C::Parameter, V::Fixed, I::Exact, 1, 3.0, Some(1.0), Some(10.0)),
    var("saturated", vr::SATURATED, T::Boolean, C::Output, V::Discrete, I::Calculated, 0, 0.0, None, None),
    var("x_max", vr::X_MAX, T::Real, C::Parameter, V::Fixed, I::Exact, real::X_MAX, 10.0, Some(0.0), None),
    var("enabled", vr::ENABLED, T::Boolean, C::Parameter, V::Fixed, I::Exact, 1, 1.0, None, None),
    var("x", vr::X, T::Real, C::Output, V::Continuous, I::Calculated, real::X, 0.0, None, None),
    var("x0", vr::X0, T::Real, C::Parameter, V::Fixed, I::Exact, real::X0, 0.5, None, None),
    var(
        "tol_used",
        vr::TOL_USED,
        T::Real,
        C::CalculatedParameter,
        V::Fixed,
        I::Calculated,
        real::TOL_USED,
        0.0,
        None,
        None,
    ),
];

pub static INFO: ModelInfo = ModelInfo {
    identifier: "LayerTestModel",
    guid: "{00000000-test-0000-0000-000000000001}",
    variables: &VARIABLES,
    n_reals: 9,
    n_integers: 2,
    n_booleans: 2,
    n_strings: 0,
    string_starts: &[],
    default_tolerance: 1e-6,
    log_categories: &["logEvents", "logStatusWarning", "logStatusDiscard", "logStatusError", "logAll"],
};

/// Same interface under another GUID: a "foreign" model for cross-model checks.
pub static OTHER_INFO: ModelInfo = ModelInfo {
    identifier: "OtherTestModel",
    guid: "{00000000-test-0000-0000-000000000002}",
    variables: &VARIABLES,
    n_reals: 9,
    n_integers: 2,
    n_booleans: 2,
    n_strings: 0,
    string_starts: &[],
    default_tolerance: 1e-4,
    log_categories: &["logStatusError"],
};

#[derive(Clone)]
pub struct TestModel {
    x: f64,
    steps: u64,
    saturated: bool,
    tolerance: f64,
    mode: i32,
}

#[derive(Clone)]
pub struct OtherModel(TestModel);

pub static REGISTRY: [Entry; 2] = [
    Entry { info: &INFO, model_description: "", factory: factory::<TestModel> },
    Entry { info: &OTHER_INFO, model_description: "", factory: factory::<OtherModel> },
];

/// `x' = u − k·x` at time `t`.
fn rhs(x: f64, t: f64, k: f64, inputs: &InputSignal<'_>) -> f64 {
    inputs.real(real::U, t) - k * x
}

impl Model for TestModel {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn initialize(values: &Values, experiment: &Experiment, log: &mut dyn Log) -> Result<Self, ModelError> {
        let k = values.reals[real::K];
        if k <= 0.0 {
            return Err(ModelError::error(format!("k = {k} must be > 0")));
        }
        if k > 50.0 {
            log.warning(&format!("k = {k} is suspiciously stiff (> 50)"));
        }
        let mode = values.integers[0];
        if mode == mode::PANIC_IN_INITIALIZE {
            panic!("test model asked to panic in initialize");
        }
        let x = values.reals[real::X0];
        Ok(TestModel { x, steps: 0, saturated: false, tolerance: experiment.tolerance, mode })
    }

    fn check_set_real(var: &VarInfo, value: f64) -> Result<(), ModelError> {
        if var.vr == vr::U && value.abs() > 1e6 {
            return Err(ModelError::error(format!("u = {value} exceeds the test model's limit 1e6")));
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &Values,
        inputs: &InputSignal<'_>,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        if self.mode == mode::PANIC_IN_STEP {
            panic!("test model asked to panic in do_step at t = {t}");
        }
        let k = values.reals[real::K];
        let n = values.integers[1].max(1);
        let dt = h / n as f64;
        let mut x = self.x;
        if values.booleans[1] {
            for i in 0..n {
                let t0 = t + i as f64 * dt;
                let k1 = rhs(x, t0, k, inputs);
                let k2 = rhs(x + 0.5 * dt * k1, t0 + 0.5 * dt, k, inputs);
                let k3 = rhs(x + 0.5 * dt * k2, t0 + 0.5 * dt, k, inputs);
                let k4 = rhs(x + dt * k3, t0 + dt, k, inputs);
                x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
        }
        let x_max = values.reals[real::X_MAX];
        if x.abs() > 2.0 * x_max {
            return Err(ModelError::discard(format!("x = {x} left the domain |x| <= 2·x_max = {}", 2.0 * x_max)));
        }
        let saturated = x.abs() > x_max;
        if saturated != self.saturated {
            log.log(LogCategory::Events, &format!("saturated = {saturated} at t = {}", t + h));
        }
        log.log(LogCategory::All, &format!("step {} done: 100% of h = {h}", self.steps + 1));
        self.x = x;
        self.saturated = saturated;
        self.steps += 1;
        Ok(())
    }

    fn outputs(&self, values: &mut Values) {
        let k = values.reals[real::K];
        values.reals[real::Y] = values.reals[real::GAIN] * k * self.x + values.reals[real::U];
        values.reals[real::X] = self.x;
        values.reals[real::K2] = 2.0 * k;
        values.reals[real::TOL_USED] = self.tolerance;
        values.booleans[0] = self.saturated;
    }

    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        let k = values.reals[real::K];
        let u = values.reals[real::U];
        let x_dot = u - k * self.x;
        match var.vr {
            vr::X => Some(x_dot),
            // y = gain·k·x + u: ẏ = gain·k·ẋ + u̇.
            vr::Y => Some(values.reals[real::GAIN] * k * x_dot + ders[real::U]),
            _ => None,
        }
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        state_bytes::put_f64(out, self.x);
        state_bytes::put_u64(out, self.steps);
        state_bytes::put_bool(out, self.saturated);
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = state_bytes::Reader::new(bytes);
        self.x = r.f64()?;
        self.steps = r.u64()?;
        self.saturated = r.bool()?;
        r.finish()
    }
}

impl Model for OtherModel {
    fn info() -> &'static ModelInfo {
        &OTHER_INFO
    }
    fn initialize(values: &Values, experiment: &Experiment, log: &mut dyn Log) -> Result<Self, ModelError> {
        TestModel::initialize(values, experiment, log).map(OtherModel)
    }
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &Values,
        inputs: &InputSignal<'_>,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        self.0.do_step(t, h, values, inputs, log)
    }
    fn outputs(&self, values: &mut Values) {
        self.0.outputs(values)
    }
    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        self.0.output_derivative(var, values, ders)
    }
    fn write_state(&self, out: &mut Vec<u8>) {
        self.0.write_state(out)
    }
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        self.0.read_state(bytes)
    }
}
