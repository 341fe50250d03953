//! SprungMass FMU: the mass of the isolator of Fig. 2.5b alone (`crate::physics::sprung_mass`),
//! carried by the strut force input `F` from a HydropneumaticStrut of the host's system, its base
//! driven by the isolator's analytic excitation (Ch. 3.3) or by the base-motion inputs z_o, v_o,
//! a_o. It outputs the strut's motion (s, v, a) that drives the strut FMU, so the two FMUs
//! together are the isolator.

use crate::model::{state_bytes, Experiment, InputSignal, Log, Model, ModelError, ModelInfo, Values, VarInfo};
use crate::models::groups;
use crate::models::strut::HeldInputs;
use crate::physics::excitation::{BaseMotion, BaseState, Excitation};
use crate::physics::sprung_mass::{BodyState, SprungMass as Body, StrutMotion};

#[allow(clippy::all)]
pub mod gen {
    include!(concat!(env!("OUT_DIR"), "/SprungMass.rs"));
}

/// Every output at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Outputs {
    body: BodyState,
    a_p: f64,
    base: BaseState,
    strut: StrutMotion,
}

/// The SprungMass model.
#[derive(Debug, Clone)]
pub struct SprungMass {
    body: Body,
    /// `None`: base motion from the inputs.
    excitation: Option<Excitation>,
    /// Time of `state`, s.
    t: f64,
    state: BodyState,
    /// Inputs (F, z_o, v_o, a_o).
    held: HeldInputs<4>,
    /// `F_extrapolation = linear`.
    linear_f: bool,
    /// Time (s) and value (N) of F at the last communication point a step started from: the
    /// slope of the linear extrapolation.
    last_f: Option<(f64, f64)>,
}

fn input_slots() -> [usize; 4] {
    use gen::real as r;
    [r::F, r::Z_O, r::V_O, r::A_O]
}

impl SprungMass {
    fn inputs_now(&self, values: &Values) -> [f64; 4] {
        self.held.current(input_slots().map(|s| values.reals[s]))
    }

    /// Outputs `dt` seconds from the current state with inputs `u` moved along (F: its
    /// derivative; base inputs: z_o along v_o, v_o along a_o, a_o along its derivative).
    fn eval(&self, u: [f64; 4], dt: f64) -> Outputs {
        let der = self.held.der;
        let base = match &self.excitation {
            Some(e) => e.at(self.t + dt),
            None => BaseState { z: u[1] + u[2] * dt, v: u[2] + u[3] * dt, a: u[3] + der[3] * dt },
        };
        let body = if dt == 0.0 { self.state } else { self.body.advance(&self.state, u[0], der[0], dt) };
        let a_p = self.body.accel(u[0] + der[0] * dt);
        Outputs { body, a_p, base, strut: Body::strut_motion(&base, &body, a_p) }
    }
}

impl Model for SprungMass {
    fn info() -> &'static ModelInfo {
        &gen::INFO
    }

    fn initialize(values: &Values, experiment: &Experiment, _log: &mut dyn Log) -> Result<Self, ModelError> {
        let m = values.reals[gen::real::M];
        let body = Body::new(m).map_err(|e| groups::invalid("M", e.value, e.range))?;
        let excitation = groups::excitation::excitation(&gen::INFO, &gen::groups::EXCITATION, values)?;
        let linear_f = {
            use gen::enums::force_extrapolation as e;
            let code = values.integers[gen::integer::F_EXTRAPOLATION];
            groups::choose("F_extrapolation", code, &[(e::HOLD, "hold", false), (e::LINEAR, "linear", true)])?
        };
        let u = input_slots().map(|s| values.reals[s]);
        Ok(SprungMass {
            body,
            excitation,
            t: experiment.start_time,
            state: BodyState::default(),
            held: HeldInputs { raw: u, end: u, der: [0.0; 4] },
            linear_f,
            last_f: None,
        })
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
        let mut held = HeldInputs::over_step(inputs, input_slots(), t_end)?;
        let mut last_f = self.last_f;
        if self.linear_f {
            // Second-order coupling for a master that holds its outputs: F continues the slope
            // of the last two communication points (held over the first step).
            let slope = match last_f {
                Some((t_0, f_0)) if t > t_0 => (held.raw[0] - f_0) / (t - t_0),
                _ => 0.0,
            };
            held.extrapolate(0, slope, h);
            held.check_finite(t_end)?;
            last_f = Some((t, held.raw[0]));
        }
        let state = self.body.advance(&self.state, held.raw[0], held.der[0], h);
        if !(state.z_p.is_finite() && state.v_p.is_finite()) {
            return Err(ModelError::discard(format!("at t = {t_end} s the motion of the mass is not finite")));
        }
        self.t = t_end;
        self.state = state;
        self.held = held;
        self.last_f = last_f;
        Ok(())
    }

    fn outputs(&self, values: &mut Values) {
        use gen::real as r;
        let o = self.eval(self.inputs_now(values), 0.0);
        let v = &mut values.reals;
        v[r::Z_P] = o.body.z_p;
        v[r::V_P] = o.body.v_p;
        v[r::A_P] = o.a_p;
        v[r::Z_BASE] = o.base.z;
        v[r::V_BASE] = o.base.v;
        v[r::A_BASE] = o.base.a;
        v[r::S] = o.strut.s;
        v[r::V] = o.strut.v;
        v[r::A] = o.strut.a;
    }

    /// Exact: the body's rates are its own state derivatives (ż_p = v_p, v̇_p = a_p, ȧ_p = Ḟ/M
    /// with Ḟ the force's rate over the step), the base's those of its closed form (or of the
    /// base inputs along their derivatives), and the strut's motion their difference. At the
    /// excitation's start (the harmonic's velocity jumps there) they are right-sided, like the
    /// motion itself.
    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        use gen::real as r;
        let u = self.inputs_now(values);
        let o = self.eval(u, 0.0);
        let (dz_o, dv_o, da_o) = match &self.excitation {
            Some(e) => (o.base.v, o.base.a, e.jerk(self.t)),
            None => (u[2], u[3], ders[r::A_O]),
        };
        // F's rate: the slope the linear extrapolation moves it along, else the derivative in
        // force now.
        let df = if self.linear_f { self.held.der[0] } else { ders[r::F] };
        let da_p = df / self.body.m;
        Some(match var.slot {
            r::Z_P => o.body.v_p,
            r::V_P => o.a_p,
            r::A_P => da_p,
            r::Z_BASE => dz_o,
            r::V_BASE => dv_o,
            r::A_BASE => da_o,
            r::S => dz_o - o.body.v_p,
            r::V => dv_o - o.a_p,
            r::A => da_o - da_p,
            _ => return None,
        })
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        for x in [self.t, self.state.z_p, self.state.v_p] {
            state_bytes::put_f64(out, x);
        }
        self.held.write(out);
        let (known, t_0, f_0) = match self.last_f {
            Some((t_0, f_0)) => (1.0, t_0, f_0),
            None => (0.0, 0.0, 0.0),
        };
        for x in [known, t_0, f_0] {
            state_bytes::put_f64(out, x);
        }
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = state_bytes::Reader::new(bytes);
        let (t, z_p, v_p) = (r.f64()?, r.f64()?, r.f64()?);
        if !(t.is_finite() && z_p.is_finite() && v_p.is_finite()) {
            return Err(ModelError::error("serialized FMU state is corrupted (non-finite motion of the mass)"));
        }
        let held = HeldInputs::read(&mut r)?;
        let (known, t_0, f_0) = (r.f64()?, r.f64()?, r.f64()?);
        let last_f = if known == 0.0 {
            None
        } else if known == 1.0 && t_0.is_finite() && f_0.is_finite() {
            Some((t_0, f_0))
        } else {
            return Err(ModelError::error("serialized FMU state is corrupted (the force history of F_extrapolation)"));
        };
        r.finish()?;
        self.t = t;
        self.state = BodyState { z_p, v_p };
        self.held = held;
        self.last_f = last_f;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
