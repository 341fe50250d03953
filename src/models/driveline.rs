//! Driveline FMU: the longitudinal dynamics of `crate::physics::driveline` (distance, speed and
//! the speed controller's integrator), integrated over each communication step by the crate's
//! solvers. Its output `v_x` drives the TrackedVehicle FMU's `v_x` input.
//!
//! Output derivatives (`fmi2GetRealOutputDerivatives`) are exact: the outputs evaluated on dual
//! numbers ([`crate::physics::scalar`]) with the state's rates from the ODE's right-hand side,
//! the time's rate 1 and the throttle input's rate its derivative over the step. At a kink of
//! the laws (the throttle's saturation, the traction law's corner and floor, the rolling band's
//! edges, the ramp's start and end) a derivative is the one-sided rate of the active branch.

use crate::model::{state_bytes, Experiment, InputSignal, Log, Model, ModelError, ModelInfo, Values, VarInfo};
use crate::models::groups::{self, invalid};
use crate::models::strut::{get_solver, put_solver, HeldInputs};
use crate::physics::driveline::{
    DrivelineOutputs, DrivelineParams, Longitudinal, SpeedController, SpeedSchedule, ThrottleSource,
};
use crate::physics::scalar::{jet, Scalar};
use crate::solver::{OdeSystem, Settings, SolveError, SolverState};

#[allow(clippy::all)]
pub mod gen {
    include!(concat!(env!("OUT_DIR"), "/Driveline.rs"));
}

use gen::real;

/// The Driveline model.
#[derive(Debug, Clone)]
pub struct Driveline {
    params: DrivelineParams,
    /// `None`: throttle from the input.
    speed: Option<(SpeedSchedule, SpeedController)>,
    settings: Settings,
    /// (x, v, I).
    state: SolverState<3>,
    /// The throttle input.
    held: HeldInputs<1>,
}

fn finite(info: &ModelInfo, slot: usize, values: &Values) -> Result<f64, ModelError> {
    let x = values.reals[slot];
    if x.is_finite() {
        Ok(x)
    } else {
        Err(invalid(groups::real_name(info, slot), x, "finite"))
    }
}

impl Driveline {
    /// The ODE with the throttle input `tau_c` (derivative `dtau`) set at `t_c`.
    fn system(&self, t_c: f64, tau_c: f64, dtau: f64) -> Longitudinal {
        let source = match self.speed {
            Some((schedule, controller)) => ThrottleSource::Speed { schedule, controller },
            None => ThrottleSource::Input { t_c, tau_c, dtau },
        };
        Longitudinal { params: self.params, source }
    }

    /// The ODE at the current point, the throttle input being the store's with its derivative
    /// `dtau` (the value is read at the current time: the derivative only moves the rates).
    fn current_system(&self, values: &Values, dtau: f64) -> Longitudinal {
        let tau = self.held.current([values.reals[real::THROTTLE_COMMAND]])[0];
        self.system(self.state.t, tau, dtau)
    }

    /// The outputs of `sys` at time `t` and state `y` (values, or values and rates); without a
    /// schedule v_ref reports the speed.
    fn outputs_of<S: Scalar>(&self, sys: &Longitudinal, t: S, y: &[S; 3]) -> DrivelineOutputs<S> {
        let mut o = sys.outputs(t, y);
        if self.speed.is_none() {
            o.v_ref = o.v;
        }
        o
    }
}

impl Model for Driveline {
    fn info() -> &'static ModelInfo {
        &gen::INFO
    }

    fn initialize(values: &Values, experiment: &Experiment, _log: &mut dyn Log) -> Result<Self, ModelError> {
        use gen::enums::driveline_mode;
        let info = &gen::INFO;
        let r = &values.reals;
        let params = DrivelineParams {
            m: r[real::M],
            f_max: r[real::F_MAX],
            p_max: r[real::P_MAX],
            v_eps: r[real::V_EPS],
            f_r: r[real::F_R],
            grade: r[real::GRADE],
            c_d_a: r[real::C_D_A],
            rho_air: r[real::RHO_AIR],
        };
        params.validate().map_err(|e| invalid(e.name, e.value, e.range))?;
        let v_0 = finite(info, real::V_0, values)?;
        let speed_control = groups::choose(
            groups::integer_name(info, gen::integer::MODE),
            values.integers[gen::integer::MODE],
            &[
                (driveline_mode::THROTTLE_INPUT, "throttle_input", false),
                (driveline_mode::SPEED_CONTROL, "speed_control", true),
            ],
        )?;
        let speed = if speed_control {
            let a_ref = r[real::SCHEDULE_A_REF];
            if !(a_ref > 0.0 && a_ref.is_finite()) {
                return Err(invalid("schedule.a_ref", a_ref, "> 0 m/s2 (finite)"));
            }
            let schedule = SpeedSchedule {
                v_0,
                v_target: finite(info, real::SCHEDULE_V_TARGET, values)?,
                a_ref,
                t_start: finite(info, real::SCHEDULE_T_START, values)?,
            };
            let controller = SpeedController { k_p: r[real::CONTROLLER_K_P], k_i: r[real::CONTROLLER_K_I] };
            for (name, k) in [("controller.k_p", controller.k_p), ("controller.k_i", controller.k_i)] {
                if !(k >= 0.0 && k.is_finite()) {
                    return Err(invalid(name, k, ">= 0 (finite)"));
                }
            }
            if controller.k_p == 0.0 && controller.k_i == 0.0 {
                return Err(invalid("controller.k_p", 0.0, "> 0 when controller.k_i = 0 (no control at all)"));
            }
            Some((schedule, controller))
        } else {
            None
        };
        let settings = groups::solver::settings(info, &gen::groups::SOLVER, values, experiment, false)?;
        let tau = finite(info, real::THROTTLE_COMMAND, values)?;
        Ok(Driveline {
            params,
            speed,
            settings,
            state: SolverState::new(experiment.start_time, [0.0, v_0, 0.0]),
            held: HeldInputs { raw: [tau], end: [tau], der: [0.0] },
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
        let raw = [inputs.reals[real::THROTTLE_COMMAND]];
        let der = [inputs.der(real::THROTTLE_COMMAND)];
        let end = [inputs.real(real::THROTTLE_COMMAND, t_end)];
        if !end[0].is_finite() {
            return Err(ModelError::error(format!("throttle_command extrapolated to t = {t_end} s is not finite")));
        }
        let sys = self.system(inputs.t_c, raw[0], der[0]);
        // The speed controller's system never changes; a throttle input continues the last
        // step's when it is its exact continuation.
        let settings = Settings {
            same_system: self.speed.is_some() || (raw == self.held.end && der == self.held.der),
            ..self.settings
        };
        let mut state = self.state;
        state.t = t;
        state.integrate_to(&sys, &settings, t_end).map_err(|e| match e {
            SolveError::InvalidRequest(m) => ModelError::error(m),
            other => ModelError::discard(other.to_string()),
        })?;
        if !state.y.iter().all(|x| x.is_finite()) {
            return Err(ModelError::discard(format!("at t = {t_end} s the state is not finite")));
        }
        self.state = state;
        self.held = HeldInputs { raw, end, der };
        Ok(())
    }

    fn outputs(&self, values: &mut Values) {
        let o = self.outputs_of(&self.current_system(values, self.held.der[0]), self.state.t, &self.state.y);
        let v = &mut values.reals;
        v[real::V_X] = o.v;
        v[real::X] = o.x;
        v[real::A_X] = o.a;
        v[real::F_TRACTIVE] = o.f_tractive;
        v[real::F_RESISTANCE] = o.f_resistance;
        v[real::THROTTLE] = o.throttle;
        v[real::V_REF] = o.v_ref;
    }

    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        let sys = self.current_system(values, ders[real::THROTTLE_COMMAND]);
        let (t, y) = (self.state.t, self.state.y);
        let mut dy = [0.0; 3];
        let Ok(()) = sys.rhs(t, &y, &mut dy);
        let o = self.outputs_of(&sys, jet(t, 1.0), &std::array::from_fn(|k| jet(y[k], dy[k])));
        Some(
            match var.slot {
                real::V_X => o.v,
                real::X => o.x,
                real::A_X => o.a,
                real::F_TRACTIVE => o.f_tractive,
                real::F_RESISTANCE => o.f_resistance,
                real::THROTTLE => o.throttle,
                real::V_REF => o.v_ref,
                _ => return None,
            }
            .eps,
        )
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        put_solver(out, &self.state);
        self.held.write(out);
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = state_bytes::Reader::new(bytes);
        let state = get_solver::<3>(&mut r)?;
        let held = HeldInputs::read(&mut r)?;
        r.finish()?;
        self.state = state;
        self.held = held;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
