//! HydropneumaticIsolator FMU: the base-excited single-DOF rig of Fig. 2.5b
//! (`crate::physics::isolator`), with the hydropneumatic strut or the linear comparator, driven
//! by an analytic excitation (Ch. 3.3) or by the base-motion inputs z_o, v_o, a_o.

use crate::model::{state_bytes, Experiment, InputSignal, Log, Model, ModelError, ModelInfo, Values, VarInfo};
use crate::models::groups;
use crate::models::strut::{get_solver, put_solver, solve_error, HeldInputs, Watch};
use crate::physics::excitation::{BaseMotion, BaseState, Excitation, LinearBase};
use crate::physics::isolator::{
    Isolator as IsolatorPhysics, Isolator1Dof, IsolatorCompressible, IsolatorOutputs, Spring,
};
use crate::physics::scalar::jet;
use crate::physics::strut::DomainError;
use crate::solver::{OdeSystem, Settings, SolverState};

#[allow(clippy::all)]
pub mod gen {
    include!(concat!(env!("OUT_DIR"), "/HydropneumaticIsolator.rs"));
}

/// Where the base motion comes from during a step.
enum Base {
    Analytic(Excitation),
    Inputs(LinearBase),
}

impl BaseMotion for Base {
    #[inline]
    fn at(&self, t: f64) -> BaseState {
        match self {
            Base::Analytic(e) => e.at(t),
            Base::Inputs(l) => l.at(t),
        }
    }
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        match self {
            Base::Analytic(e) => e.next_breakpoint(t),
            Base::Inputs(_) => None,
        }
    }
    fn jerk(&self, t: f64) -> f64 {
        match self {
            Base::Analytic(e) => e.jerk(t),
            Base::Inputs(l) => l.jerk(t),
        }
    }
}

// Unboxed on purpose: the state is copied into the FMU state image and read every step.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy)]
enum State {
    /// Incompressible or linear spring: (z_p, v_p).
    OneDof(SolverState<2>),
    /// Compressible fluid: (z_p, v_p, z_fp, u_fp, p_1, p_2).
    Compressible(SolverState<6>),
}

impl State {
    fn t(&self) -> f64 {
        match self {
            State::OneDof(s) => s.t,
            State::Compressible(s) => s.t,
        }
    }
}

/// The HydropneumaticIsolator model.
#[derive(Debug, Clone)]
pub struct Isolator {
    iso: IsolatorPhysics,
    /// `None`: base motion from the inputs.
    excitation: Option<Excitation>,
    settings: Settings,
    state: State,
    /// Inputs (z_o, v_o, a_o).
    held: HeldInputs<3>,
    watch: Watch,
    /// The analytic excitation's amplitude exceeds the strut's travel between its stops
    /// (`excitation.beyond_travel`, set from the parameters at initialization).
    beyond_travel: bool,
    /// Outputs at the current state with the held inputs, evaluated once per step (not
    /// serialised: re-evaluating them gives the same bits).
    current: Option<IsolatorOutputs>,
}

/// An analytic excitation of amplitude |Z| beyond the strut's travel between its stops
/// (d_1 + d_2, eq. 2.18) drives it deep into them whatever the mass does: the response is then
/// set by the stops' linear stiffness K_s, far outside the thesis's runs (|Z| ≤ 0.1 m with
/// d_1 = d_2 = 0.1 m) and any real strut; say so up front.
/// Returns whether it does (the output `excitation.beyond_travel`).
fn warn_excitation_beyond_travel(excitation: &Option<Excitation>, d_1: f64, d_2: f64, log: &mut dyn Log) -> bool {
    let z = match excitation {
        Some(
            Excitation::RoundedStep { z, .. } | Excitation::RoundedPulse { z, .. } | Excitation::Harmonic { z, .. },
        ) => *z,
        _ => return false,
    };
    let beyond = z.abs() > d_1 + d_2;
    if beyond {
        log.warning(&format!(
            "excitation.Z = {z} m exceeds the strut's travel between its stops, strut.d_1 + strut.d_2 = {} m: the \
             strut cannot follow it and the response is set by the bump stops (strut.K_s), outside the model's \
             validity",
            d_1 + d_2
        ));
    }
    beyond
}

impl Isolator {
    fn inputs_now(&self, values: &Values) -> [f64; 3] {
        let r = &values.reals;
        self.held.current([r[gen::real::Z_O], r[gen::real::V_O], r[gen::real::A_O]])
    }

    /// Base motion at the time of `state`, the inputs being `u` when the excitation comes from
    /// them.
    fn base_at(&self, state: &State, u: [f64; 3]) -> BaseState {
        match &self.excitation {
            Some(e) => e.at(state.t()),
            None => BaseState { z: u[0], v: u[1], a: u[2] },
        }
    }

    /// Outputs of the current state with the inputs of the store.
    fn eval(&self, values: &Values) -> Result<IsolatorOutputs, DomainError> {
        self.eval_state(&self.state, self.inputs_now(values))
    }

    /// Outputs of `state` with inputs `u` (see [`Isolator::base_at`]).
    fn eval_state(&self, state: &State, u: [f64; 3]) -> Result<IsolatorOutputs, DomainError> {
        let b = self.base_at(state, u);
        match state {
            State::OneDof(st) => self.iso.outputs_1dof(&st.y, &b),
            State::Compressible(st) => self.iso.outputs_compressible(&st.y, &b),
        }
    }

    /// The time rates of the outputs now: the state moves along its own rates, the base along
    /// (v, a, jerk), the jerk the excitation's closed form or the derivative of `a_o` in force
    /// now (`ders`, by slot; for `output_derivative`).
    fn output_rates(&self, values: &Values, ders: &[f64]) -> Result<IsolatorOutputs, DomainError> {
        let b0 = self.base_at(&self.state, self.inputs_now(values));
        let jerk = match &self.excitation {
            Some(e) => e.jerk(self.state.t()),
            None => ders[gen::real::A_O],
        };
        let b = b0.with_rates(jerk);
        let o = match &self.state {
            State::OneDof(st) => {
                let y = st.y;
                let a = self.iso.accel_1dof(&y, &b0)?;
                self.iso.outputs_1dof(&[jet(y[0], y[1]), jet(y[1], a)], &b)?
            }
            State::Compressible(st) => {
                let y = st.y;
                let base = Base::Inputs(LinearBase { t_c: 0.0, at_c: b0, der: BaseState::default() });
                let mut dy = [0.0; 6];
                IsolatorCompressible::new(&self.iso, &base).rhs(0.0, &y, &mut dy)?;
                self.iso.outputs_compressible(&std::array::from_fn(|i| jet(y[i], dy[i])), &b)?
            }
        };
        Ok(o.rates())
    }

    /// The outputs evaluated at the last step hold while the store's inputs are those the
    /// step was taken with (the analytic excitation does not read them).
    fn cached_outputs(&self, values: &Values) -> Option<IsolatorOutputs> {
        let r = &values.reals;
        let unchanged =
            self.excitation.is_some() || [r[gen::real::Z_O], r[gen::real::V_O], r[gen::real::A_O]] == self.held.raw;
        self.current.filter(|_| unchanged)
    }
}

impl Model for Isolator {
    fn info() -> &'static ModelInfo {
        &gen::INFO
    }

    fn initialize(values: &Values, experiment: &Experiment, log: &mut dyn Log) -> Result<Self, ModelError> {
        use gen::enums::spring;
        let slots = &gen::groups::STRUT_PARAMS;
        let params = groups::strut::params(&gen::INFO, slots, values)?;
        let spring = match values.integers[gen::integer::SPRING] {
            x if x == spring::HYDROPNEUMATIC => Spring::Hydropneumatic,
            x if x == spring::LINEAR => Spring::Linear,
            x => {
                return Err(ModelError::error(format!(
                    "parameter spring = {x} is invalid: valid items 1 (hydropneumatic), 2 (linear)"
                )))
            }
        };
        let m = values.reals[gen::real::M];
        let (iso, warnings) = IsolatorPhysics::new(m, &params, spring)
            .map_err(|e| groups::strut::param_error(&gen::INFO, slots, &e, &[("M", "M")]))?;
        for w in &warnings {
            log.warning(w);
        }
        let excitation = groups::excitation::excitation(&gen::INFO, &gen::groups::EXCITATION, values)?;
        let beyond_travel = warn_excitation_beyond_travel(&excitation, params.d_1, params.d_2, log);
        let settings =
            groups::solver::settings(&gen::INFO, &gen::groups::SOLVER, values, experiment, iso.is_compressible())?;
        if iso.is_compressible() {
            crate::models::strut::warn_rk4_stability(&iso.strut, &settings, log);
        }
        let t0 = experiment.start_time;
        let state = if iso.is_compressible() {
            State::Compressible(SolverState::new(t0, iso.rest_state_compressible()))
        } else {
            State::OneDof(SolverState::new(t0, [0.0; 2]))
        };
        let r = &values.reals;
        let u = [r[gen::real::Z_O], r[gen::real::V_O], r[gen::real::A_O]];
        let mut model = Isolator {
            iso,
            excitation,
            settings,
            state,
            held: HeldInputs { raw: u, end: u, der: [0.0; 3] },
            watch: Watch::default(),
            beyond_travel,
            current: None,
        };
        let o = model.eval(values).map_err(|e| ModelError::error(format!("at the initial state: {e}")))?;
        model.watch.update(t0, &o.strut, log);
        model.current = Some(o);
        Ok(model)
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        _values: &Values,
        inputs: &InputSignal<'_>,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        use gen::real as r;
        let t_end = t + h;
        let held = HeldInputs::sample(inputs, [r::Z_O, r::V_O, r::A_O], t_end);
        let HeldInputs { raw, end, der } = held;
        let base = match self.excitation {
            Some(e) => Base::Analytic(e),
            None => {
                held.check_finite(t_end)?;
                Base::Inputs(LinearBase {
                    t_c: inputs.t_c,
                    at_c: BaseState { z: raw[0], v: raw[1], a: raw[2] },
                    der: BaseState { z: der[0], v: der[1], a: der[2] },
                })
            }
        };
        // The same system as in the last step: the analytic excitation, or inputs that are
        // the exact continuation of the last step's (values at the step's end, same
        // derivatives). Then the integration continues from its front.
        let settings = Settings {
            same_system: self.excitation.is_some() || (raw == self.held.end && der == self.held.der),
            ..self.settings
        };
        let mut state = self.state;
        match &mut state {
            State::OneDof(st) => {
                st.t = t;
                st.integrate_to(&Isolator1Dof::new(&self.iso, &base), &settings, t_end).map_err(solve_error)?;
            }
            State::Compressible(st) => {
                st.t = t;
                st.integrate_to(&IsolatorCompressible::new(&self.iso, &base), &settings, t_end).map_err(solve_error)?;
            }
        }
        let o = self.eval_state(&state, end).map_err(|e| ModelError::discard(format!("at t = {t_end} s: {e}")))?;
        self.state = state;
        self.held = held;
        self.current = Some(o);
        self.watch.update(t_end, &o.strut, log);
        Ok(())
    }

    fn outputs(&self, values: &mut Values) {
        use gen::real as r;
        let Some(o) = self.cached_outputs(values).or_else(|| self.eval(values).ok()) else {
            return;
        };
        let design = self.iso.strut.design_flags();
        let rk4 =
            self.iso.is_compressible() && crate::models::strut::rk4_beyond_stability(&self.iso.strut, &self.settings);
        groups::strut::write_outputs(&gen::groups::STRUT_OUTPUTS, values, &o.strut, o.s, o.v, design, rk4);
        values.booleans[gen::boolean::EXCITATION_BEYOND_TRAVEL] = self.beyond_travel;
        let v = &mut values.reals;
        v[r::Z_P] = o.z_p;
        v[r::V_P] = o.v_p;
        v[r::A_P] = o.a_p;
        v[r::Z_BASE] = o.base.z;
        v[r::V_BASE] = o.base.v;
        v[r::A_BASE] = o.base.a;
    }

    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        use gen::real as r;
        let pick = |o: &IsolatorOutputs| -> Option<f64> {
            match var.slot {
                r::Z_P => Some(o.z_p),
                r::V_P => Some(o.v_p),
                r::A_P => Some(o.a_p),
                r::Z_BASE => Some(o.base.z),
                r::V_BASE => Some(o.base.v),
                r::A_BASE => Some(o.base.a),
                slot => groups::strut::output_at(&gen::groups::STRUT_OUTPUTS, slot, &o.strut, o.s, o.v),
            }
        };
        pick(&self.output_rates(values, ders).ok()?)
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        match &self.state {
            State::OneDof(st) => {
                state_bytes::put_u64(out, 2);
                put_solver(out, st);
            }
            State::Compressible(st) => {
                state_bytes::put_u64(out, 6);
                put_solver(out, st);
            }
        }
        self.held.write(out);
        self.watch.write(out);
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = state_bytes::Reader::new(bytes);
        let n = r.u64()?;
        let state = match (n, &self.state) {
            (2, State::OneDof(_)) => State::OneDof(get_solver::<2>(&mut r)?),
            (6, State::Compressible(_)) => State::Compressible(get_solver::<6>(&mut r)?),
            _ => {
                return Err(ModelError::error(format!(
                    "serialized FMU state holds {n} state variables, which does not match the restored parameters"
                )))
            }
        };
        let held = HeldInputs::read(&mut r)?;
        let watch = Watch::read(&mut r)?;
        r.finish()?;
        self.state = state;
        self.held = held;
        self.watch = watch;
        self.current = None;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
