//! HydropneumaticStrut FMU: the strut of `crate::physics::strut` as a force element between
//! two bodies of the host's model, driven by its compression `s`, rate `v` and acceleration `a`.
//!
//! Incompressible fluid: the outputs are algebraic in the inputs (no internal state).
//! Compressible fluid: the floating piston and both chamber pressures are integrated over each
//! communication step with the inputs extrapolated linearly (`fmi2SetRealInputDerivatives`).
//! The cylinder is taken as an inertial frame (the strut does not know its mounts' motion).

use crate::model::{
    state_bytes, Experiment, InputSignal, Log, LogCategory, Model, ModelError, ModelInfo, Values, VarInfo,
};
use crate::models::groups;
use crate::physics::scalar::{jet, Scalar};
use crate::physics::strut::{DomainError, Fluid, Strut as StrutPhysics, StrutOutputs, StrutParams};
use crate::physics::strut_ode::{CompressibleStrutOde, LinearStrutMotion};
use crate::solver::{Method, Settings, SolveError, SolverState};

#[allow(clippy::all)]
pub mod gen {
    include!(concat!(env!("OUT_DIR"), "/HydropneumaticStrut.rs"));
}

/// Cavitation (N21) and bump-stop bookkeeping shared by the FMUs: a warning once per run, events
/// when a condition starts or ends.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Watch {
    pub cavitation_warned: bool,
    pub cavitating: bool,
    /// −1 on the rebound stop, 0 free, +1 on the compression stop.
    pub on_stop: i8,
}

impl Watch {
    pub fn update(&mut self, t: f64, o: &StrutOutputs, log: &mut dyn Log) {
        if o.cavitation && !self.cavitation_warned {
            self.cavitation_warned = true;
            log.warning(&format!(
                "at t = {t} s a hydraulic chamber's absolute pressure is below zero (p_1 = {:.6e} Pa, p_2 = {:.6e} Pa): \
                 the oil would cavitate, which the thesis model does not represent; results are outside its physical \
                 validity while strut.cavitation is true (note N21). Warned once per run.",
                o.p_1, o.p_2
            ));
        } else if o.cavitation != self.cavitating && log.enabled(LogCategory::Events) {
            let what = if o.cavitation { "starts again" } else { "has ended" };
            log.log(LogCategory::Events, &format!("at t = {t} s cavitation {what} (p_1 = {:.6e} Pa)", o.p_1));
        }
        self.cavitating = o.cavitation;
        let stop = (o.f_bumpstop > 0.0) as i8 - (o.f_bumpstop < 0.0) as i8;
        if stop != self.on_stop && log.enabled(LogCategory::Events) {
            let what = match stop {
                1 => "the compression bump stop engaged",
                -1 => "the rebound bump stop engaged",
                _ => "the strut left its bump stop",
            };
            log.log(LogCategory::Events, &format!("at t = {t} s {what} (F_bumpstop = {:.6e} N)", o.f_bumpstop));
        }
        self.on_stop = stop;
    }

    pub fn write(&self, out: &mut Vec<u8>) {
        state_bytes::put_bool(out, self.cavitation_warned);
        state_bytes::put_bool(out, self.cavitating);
        state_bytes::put_f64(out, self.on_stop as f64);
    }

    pub fn read(r: &mut state_bytes::Reader<'_>) -> Result<Self, ModelError> {
        let cavitation_warned = r.bool()?;
        let cavitating = r.bool()?;
        let s = r.f64()?;
        if ![-1.0, 0.0, 1.0].contains(&s) {
            return Err(ModelError::error("serialized FMU state is corrupted (bump-stop flag)"));
        }
        Ok(Watch { cavitation_warned, cavitating, on_stop: s as i8 })
    }
}

/// Write a solver state image (length-checked on read).
pub(crate) fn put_solver<const N: usize>(out: &mut Vec<u8>, st: &SolverState<N>) {
    for x in st.to_f64s() {
        state_bytes::put_f64(out, x);
    }
}

pub(crate) fn get_solver<const N: usize>(r: &mut state_bytes::Reader<'_>) -> Result<SolverState<N>, ModelError> {
    let v = (0..crate::solver::state_image_len(N)).map(|_| r.f64()).collect::<Result<Vec<f64>, _>>()?;
    SolverState::from_f64s(&v).ok_or_else(|| ModelError::error("serialized FMU state is corrupted (integrator state)"))
}

/// The compressible strut integrated by RK4 with a step beyond its explicit stability limit,
/// h_rk4 > [`StrutPhysics::rk4_stability_limit`] (the `strut.rk4_beyond_stability` output).
pub(crate) fn rk4_beyond_stability(strut: &StrutPhysics, settings: &Settings) -> bool {
    strut.params.fluid == Fluid::Compressible
        && settings.method == Method::Rk4
        && settings.h_rk4 > strut.rk4_stability_limit()
}

/// RK4 with a step beyond the compressible strut's stability limit makes the chamber pressures
/// chatter near flow reversals (the instability is bounded by the turbulent law, so it does not
/// diverge but is wrong): say so up front.
pub(crate) fn warn_rk4_stability(strut: &StrutPhysics, settings: &Settings, log: &mut dyn Log) {
    let limit = strut.rk4_stability_limit();
    if rk4_beyond_stability(strut, settings) {
        log.warning(&format!(
            "solver.method = rk4 with solver.h_rk4 = {} s exceeds the explicit stability limit {limit:.3e} s of the \
             compressible strut (pressure equalisation through the laminar orifice): the chamber pressures will \
             chatter near flow reversals and the results can be wrong by percents; use solver.method = adaptive \
             (a stiff Rosenbrock method) or solver.h_rk4 < {limit:.3e} s",
            settings.h_rk4
        ));
    }
}

/// Message of a failed integration, naming the physical condition.
pub(crate) fn solve_error(e: SolveError<DomainError>) -> ModelError {
    match e {
        SolveError::InvalidRequest(m) => ModelError::error(m),
        other => ModelError::discard(other.to_string()),
    }
}

/// Inputs as the host set them at the last communication point and as extrapolated to its end:
/// the outputs after a step are those at the step's end; once the host sets new inputs the
/// outputs follow them (direct feedthrough).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct HeldInputs<const K: usize> {
    pub raw: [f64; K],
    pub end: [f64; K],
    /// Input derivatives during the last step (whether the next step continues it; the output
    /// derivatives read those in force now, which the host may have set since).
    pub der: [f64; K],
}

impl<const K: usize> HeldInputs<K> {
    /// The inputs at `slots` over a step ending at `t_end`: values and derivatives at the
    /// communication point, values extrapolated to the step's end.
    pub fn sample(inputs: &InputSignal<'_>, slots: [usize; K], t_end: f64) -> Self {
        HeldInputs {
            raw: slots.map(|s| inputs.reals[s]),
            end: slots.map(|s| inputs.real(s, t_end)),
            der: slots.map(|s| inputs.der(s)),
        }
    }

    /// Refuses a step whose inputs, extrapolated to its end `t_end`, are not finite.
    pub fn check_finite(&self, t_end: f64) -> Result<(), ModelError> {
        if self.end.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(ModelError::error(format!("the inputs extrapolated to t = {t_end} s are not finite")))
        }
    }

    /// [`Self::sample`], refused by [`Self::check_finite`].
    pub fn over_step(inputs: &InputSignal<'_>, slots: [usize; K], t_end: f64) -> Result<Self, ModelError> {
        let held = Self::sample(inputs, slots, t_end);
        held.check_finite(t_end)?;
        Ok(held)
    }

    /// Moves input `i` along `der` (its rate over the step) instead of the host's derivative:
    /// the input extrapolation options of the strut and the sprung mass.
    pub fn extrapolate(&mut self, i: usize, der: f64, h: f64) {
        self.der[i] = der;
        self.end[i] = self.raw[i] + der * h;
    }

    pub fn current(&self, now: [f64; K]) -> [f64; K] {
        if now == self.raw {
            self.end
        } else {
            now
        }
    }
    pub fn write(&self, out: &mut Vec<u8>) {
        for x in self.raw.iter().chain(&self.end).chain(&self.der) {
            state_bytes::put_f64(out, *x);
        }
    }
    pub fn read(r: &mut state_bytes::Reader<'_>) -> Result<Self, ModelError> {
        let mut h = HeldInputs { raw: [0.0; K], end: [0.0; K], der: [0.0; K] };
        for x in h.raw.iter_mut().chain(h.end.iter_mut()).chain(h.der.iter_mut()) {
            *x = r.f64()?;
            if !x.is_finite() {
                return Err(ModelError::error("serialized FMU state is corrupted (non-finite input)"));
            }
        }
        Ok(h)
    }
}

/// The HydropneumaticStrut model.
#[derive(Debug, Clone)]
pub struct Strut {
    strut: StrutPhysics,
    settings: Settings,
    /// Compressible fluid: (z_fp, v_fp, p_1, p_2) and the integrator's memory.
    fluid_state: SolverState<4>,
    /// Inputs (s, v, a).
    held: HeldInputs<3>,
    /// `input_extrapolation = kinematic`: s moves along v and v along a over a step.
    kinematic: bool,
    watch: Watch,
}

impl Strut {
    fn inputs_now(&self, values: &Values) -> [f64; 3] {
        let r = &values.reals;
        self.held.current([r[gen::real::S], r[gen::real::V], r[gen::real::A]])
    }

    /// Strut outputs at inputs `u` = (s, v, a) and internal state `x` (values, or values with
    /// their rates).
    fn eval<S: Scalar>(&self, u: [S; 3], x: &[S; 4]) -> Result<StrutOutputs<S>, DomainError> {
        match self.strut.params.fluid {
            Fluid::Incompressible => self.strut.incompressible(u[0], u[1], u[2], S::from(0.0)),
            Fluid::Compressible => self.strut.compressible(u[0], u[1], x),
        }
    }

    /// The time rates of the outputs now: the inputs (s, v, a) move along (v, a, ȧ), ȧ the
    /// derivative of `a` in force now (`ders`, by slot), and the internal state along its own
    /// rates (for `output_derivative`).
    fn output_rates(&self, u: [f64; 3], ders: &[f64]) -> Option<StrutOutputs> {
        let a_dot = ders[gen::real::A];
        let uj = [jet(u[0], u[1]), jet(u[1], u[2]), jet(u[2], a_dot)];
        let y = self.fluid_state.y;
        let mut dx = [0.0; 4];
        if self.strut.params.fluid == Fluid::Compressible {
            self.strut.compressible_rates(u[0], u[1], 0.0, &y, &mut dx).ok()?;
        }
        let x = std::array::from_fn(|i| jet(y[i], dx[i]));
        Some(self.eval(uj, &x).ok()?.rates())
    }

    fn write_outputs(&self, values: &mut Values, o: &StrutOutputs, u: [f64; 3]) {
        let design = self.strut.design_flags();
        let rk4 = rk4_beyond_stability(&self.strut, &self.settings);
        groups::strut::write_outputs(&gen::groups::STRUT_OUTPUTS, values, o, u[0], u[1], design, rk4);
        values.reals[gen::real::F_DYN] = o.f - self.strut.f_static();
    }
}

impl Model for Strut {
    fn info() -> &'static ModelInfo {
        &gen::INFO
    }

    fn initialize(values: &Values, experiment: &Experiment, log: &mut dyn Log) -> Result<Self, ModelError> {
        let slots = &gen::groups::STRUT_PARAMS;
        let params: StrutParams = groups::strut::params(&gen::INFO, slots, values)?;
        let f_static = values.reals[gen::real::F_STATIC];
        let (strut, warnings) = StrutPhysics::new(&params, f_static)
            .map_err(|e| groups::strut::param_error(&gen::INFO, slots, &e, &[("F_static", "F_static")]))?;
        for w in &warnings {
            log.warning(w);
        }
        let compressible = params.fluid == Fluid::Compressible;
        let settings = groups::solver::settings(&gen::INFO, &gen::groups::SOLVER, values, experiment, compressible)?;
        if params.fluid == Fluid::Compressible {
            warn_rk4_stability(&strut, &settings, log);
        }
        let kinematic = {
            use gen::enums::input_extrapolation as e;
            let code = values.integers[gen::integer::INPUT_EXTRAPOLATION];
            groups::choose("input_extrapolation", code, &[(e::HOLD, "hold", false), (e::KINEMATIC, "kinematic", true)])?
        };
        let r = &values.reals;
        let u = [r[gen::real::S], r[gen::real::V], r[gen::real::A]];
        // Compressible: the internal state starts consistent with the initial motion.
        let x0 = match params.fluid {
            Fluid::Compressible => strut
                .compressible_start_state(u[0], u[1])
                .map_err(|e| ModelError::error(format!("at the initial inputs (s = {} m): {e}", u[0])))?,
            Fluid::Incompressible => strut.compressible_static_state(),
        };
        let mut m = Strut {
            strut,
            settings,
            fluid_state: SolverState::new(experiment.start_time, x0),
            held: HeldInputs { raw: u, end: u, der: [0.0; 3] },
            kinematic,
            watch: Watch::default(),
        };
        // The initial inputs must lie in the gas spring's domain.
        let o = m
            .eval(u, &m.fluid_state.y)
            .map_err(|e| ModelError::error(format!("at the initial inputs (s = {} m): {e}", u[0])))?;
        m.watch.update(experiment.start_time, &o, log);
        Ok(m)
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
        let mut held = HeldInputs::over_step(inputs, [r::S, r::V, r::A], t_end)?;
        if self.kinematic {
            // ds/dt = v and dv/dt = a by the inputs' definition: a master that holds its outputs
            // then drives the strut with a first-order motion, and strut.F at the step's end no
            // longer lags the motion by a step.
            let (v, a) = (held.raw[1], held.raw[2]);
            held.extrapolate(0, v, h);
            held.extrapolate(1, a, h);
            held.check_finite(t_end)?;
        }
        let HeldInputs { raw, end, der } = held;
        let mut fluid_state = self.fluid_state;
        if self.strut.params.fluid == Fluid::Compressible {
            let motion = LinearStrutMotion {
                t_c: inputs.t_c,
                s: raw[0],
                ds: der[0],
                v: raw[1],
                dv: der[1],
                a_cyl: 0.0,
                da_cyl: 0.0,
            };
            let ode = CompressibleStrutOde { strut: &self.strut, motion: &motion };
            // Inputs that continue the last step's extrapolation exactly (held at rest, or
            // a host setting consistent derivatives): the integration continues from its front.
            let settings = Settings { same_system: raw == self.held.end && der == self.held.der, ..self.settings };
            fluid_state.t = t;
            fluid_state.integrate_to(&ode, &settings, t_end).map_err(solve_error)?;
        }
        let o = self.eval(end, &fluid_state.y).map_err(|e| {
            ModelError::discard(format!("at t = {t_end} s (s = {} m, v = {} m/s): {e}", end[0], end[1]))
        })?;
        self.fluid_state = fluid_state;
        self.held = HeldInputs { raw, end, der };
        self.watch.update(t_end, &o, log);
        Ok(())
    }

    fn outputs(&self, values: &mut Values) {
        let u = self.inputs_now(values);
        // Inputs outside the domain after a set: keep the last valid outputs (the next step
        // reports the condition).
        if let Ok(o) = self.eval(u, &self.fluid_state.y) {
            self.write_outputs(values, &o, u);
        }
    }

    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        let u = self.inputs_now(values);
        let rates = self.output_rates(u, ders)?;
        if var.slot == gen::real::F_DYN {
            return Some(rates.f_dyn);
        }
        groups::strut::output_at(&gen::groups::STRUT_OUTPUTS, var.slot, &rates, u[1], u[2])
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        put_solver(out, &self.fluid_state);
        self.held.write(out);
        self.watch.write(out);
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = state_bytes::Reader::new(bytes);
        let fluid_state = get_solver::<4>(&mut r)?;
        let held = HeldInputs::read(&mut r)?;
        let watch = Watch::read(&mut r)?;
        r.finish()?;
        self.fluid_state = fluid_state;
        self.held = held;
        self.watch = watch;
        Ok(())
    }
}

#[cfg(test)]
pub(crate) mod tests;
