//! SkyhookController FMU: the semi-active laws of `crate::physics::skyhook` applied to each of
//! the vehicle's five stations. Static (algebraic): no state but the inputs of the last
//! communication step, so that after a step the outputs are those of the inputs extrapolated to
//! its end (`fmi2SetRealInputDerivatives`) until the host sets new ones.
//!
//! Output derivatives are exact: the laws evaluated on dual numbers
//! ([`crate::physics::scalar`]) whose rates are the input derivatives the host set for the last
//! step. Where a law switches, the derivative is the one-sided rate of the active branch (0 for
//! the on-off command, see [`crate::physics::skyhook`]).

use crate::model::{Experiment, InputSignal, Log, Model, ModelError, ModelInfo, Values, VarInfo};
use crate::models::groups::{choose, invalid};
use crate::models::strut::HeldInputs;
use crate::physics::scalar::{jet, Scalar};
use crate::physics::skyhook::{Law, SkyhookParams, Variant};

#[allow(clippy::all)]
pub mod gen {
    include!(concat!(env!("OUT_DIR"), "/SkyhookController.rs"));
}

use gen::real;

/// Number of stations.
const N: usize = 5;
/// Inputs: v (5), v_mount (5), wheel v (5).
const K: usize = 3 * N;

/// The SkyhookController model.
#[derive(Debug, Clone)]
pub struct Skyhook {
    params: SkyhookParams,
    held: HeldInputs<K>,
}

/// The input slots in the order of [`K`].
fn input_slots() -> [usize; K] {
    let mut s = [0; K];
    for i in 0..N {
        s[i] = real::STATION_V[i];
        s[N + i] = real::STATION_V_MOUNT[i];
        s[2 * N + i] = real::WHEEL_V[i];
    }
    s
}

fn raw_inputs(values: &Values) -> [f64; K] {
    input_slots().map(|s| values.reals[s])
}

impl Skyhook {
    /// (u, F_request) of every station at the inputs `x` (values, or values and rates).
    fn eval<S: Scalar>(&self, x: &[S; K]) -> [(S, S); N] {
        std::array::from_fn(|i| {
            let (v, v_s, v_u) = (x[i], x[N + i], x[2 * N + i]);
            (self.params.command(v, v_s, v_u), self.params.requested_force(v, v_s, v_u))
        })
    }
}

impl Model for Skyhook {
    fn info() -> &'static ModelInfo {
        &gen::INFO
    }

    fn initialize(values: &Values, _experiment: &Experiment, _log: &mut dyn Log) -> Result<Self, ModelError> {
        use gen::enums::{control_law, control_variant};
        let law = choose(
            "mode",
            values.integers[gen::integer::MODE],
            &[
                (control_law::PASSIVE, "passive", Law::Passive),
                (control_law::SKYHOOK, "skyhook", Law::Skyhook),
                (control_law::GROUNDHOOK, "groundhook", Law::Groundhook),
                (control_law::HYBRID, "hybrid", Law::Hybrid),
            ],
        )?;
        let variant = choose(
            "variant",
            values.integers[gen::integer::VARIANT],
            &[
                (control_variant::ON_OFF, "on_off", Variant::OnOff),
                (control_variant::CONTINUOUS, "continuous", Variant::Continuous),
            ],
        )?;
        let r = &values.reals;
        let params = SkyhookParams {
            law,
            variant,
            c_sky: r[real::C_SKY],
            c_gnd: r[real::C_GND],
            alpha: r[real::ALPHA],
            c_v: r[real::C_V],
            u_min: r[real::U_MIN],
            u_max: r[real::U_MAX],
        };
        params.validate().map_err(|e| invalid(e.name, e.value, &e.range))?;
        let raw = raw_inputs(values);
        if let Some(k) = raw.iter().position(|x| !x.is_finite()) {
            let name =
                gen::INFO.variables.iter().find(|v| v.slot == input_slots()[k] && v.ty == crate::model::VarType::Real);
            return Err(ModelError::error(format!("{} = {} is not finite", name.map_or("?", |v| v.name), raw[k])));
        }
        Ok(Skyhook { params, held: HeldInputs { raw, end: raw, der: [0.0; K] } })
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        _values: &Values,
        inputs: &InputSignal<'_>,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let t_end = t + h;
        self.held = HeldInputs::over_step(inputs, input_slots(), t_end)?;
        Ok(())
    }

    fn outputs(&self, values: &mut Values) {
        let o = self.eval(&self.held.current(raw_inputs(values)));
        for (i, (u, f)) in o.into_iter().enumerate() {
            values.reals[real::STATION_U_ORIFICE[i]] = u;
            values.reals[real::STATION_F_REQUEST[i]] = f;
        }
    }

    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        let x = self.held.current(raw_inputs(values));
        let dx = input_slots().map(|s| ders[s]);
        let o = self.eval(&std::array::from_fn(|k| jet(x[k], dx[k])));
        if let Some(i) = real::STATION_U_ORIFICE.iter().position(|&s| s == var.slot) {
            Some(o[i].0.eps)
        } else {
            real::STATION_F_REQUEST.iter().position(|&s| s == var.slot).map(|i| o[i].1.eps)
        }
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        self.held.write(out);
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = crate::model::state_bytes::Reader::new(bytes);
        let held = HeldInputs::read(&mut r)?;
        r.finish()?;
        self.held = held;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
