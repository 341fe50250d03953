//! Step planning: the inputs of a communication step, whether the integration continues from its
//! front or restarts, the bump's crossings as breakpoints (N18), and the committed step.

use super::gen::real;
use super::params::check_u_orifice;
use super::ride::RideSampler;
use super::{Evaluation, Integ, Vehicle};
use crate::model::{InputSignal, Log, ModelError};
use crate::physics::vehicle::dynamics::StationModel;
use crate::physics::vehicle::geometry::N_STATIONS;
use crate::physics::vehicle::ode::{OrificeInput, VehicleOde};
use crate::physics::vehicle::terrain::{Crossings, Drive, RoadInput, Terrain};
use crate::physics::vehicle::StationDomainError;
use crate::solver::{Settings, SolveError};

/// The inputs of one communication step from `t`: forward speed `v_c` and acceleration `a_c` at
/// `t`, terrain inputs and orifice factors (value at `t` and derivative).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct StepInputs {
    pub v_c: f64,
    pub a_c: f64,
    pub road: RoadInput,
    pub orifice: OrificeInput,
}

impl Vehicle {
    pub(super) fn hydropneumatic(&self, i: usize) -> bool {
        matches!(self.phys.stations[i], StationModel::Hydropneumatic(..))
    }

    /// Whether the bump may be under a wheel within `reach` seconds of now, at the larger of the
    /// last step's and the new step's speed and acceleration (`v_c`, `a_c`).
    pub(super) fn bump_near(&self, v_c: f64, a_c: f64, reach: f64) -> bool {
        let (first, last) = (self.bump_events[0], self.bump_events[3 * N_STATIONS - 1]);
        let span = reach * (v_c.abs().max(self.v_x.abs()) + 0.5 * a_c.abs().max(self.a_x.abs()) * reach);
        matches!(self.terrain, Terrain::Bump(_)) && first <= self.x + span && last >= self.x - span
    }

    /// Whether the step from `t` with inputs `new` integrates the same system as the last step,
    /// so the integration continues from its front (its last step may run up to `h_max` past the
    /// step's end) instead of restarting. True when every input that enters the right-hand side
    /// is the exact continuation of the last step's:
    ///
    /// 1. the forward speed (v_x and its derivative) is the last step's, or
    /// 2. the bump is out of reach over the horizon `h + h_max` at the old and the new speed
    ///    (flat ground, or a harmonic or input terrain: the speed enters only through the bump's
    ///    position under the wheels, so a driveline may change v_x at every step); a road
    ///    profile (random, table) is under the wheels everywhere, so only 1. continues it;
    /// 3. at every hydropneumatic station the orifice factor continues the last step's: its
    ///    value at `t` is the last step's extrapolation to `t`, and
    /// 4. its derivative is the last step's;
    /// 5. with terrain inputs, the inputs continue the last step's: values at `t`, and
    /// 6. derivatives;
    /// 7. every hydropneumatic station's orifice factor stays > 0 up to the horizon (the
    ///    continued integration evaluates it there).
    pub(super) fn continues(&self, t: f64, h: f64, new: &StepInputs) -> bool {
        let horizon = h + self.settings.h_max;
        let same_speed = new.v_c == self.v_x && new.a_c == self.a_x;
        let (u_prev, y_prev) = (self.orifice.at(t), self.road.at(t));
        let hp = |i: usize| self.hydropneumatic(i);
        let path = matches!(self.terrain, Terrain::Path(_));
        let speed_ok = same_speed || (!path && !self.bump_near(new.v_c, new.a_c, horizon));
        let orifice_ok = (0..N_STATIONS)
            .all(|i| !hp(i) || (new.orifice.u[i] == u_prev[i] && new.orifice.du[i] == self.orifice.du[i]));
        let road_ok = self.terrain != Terrain::Input || (new.road.y == y_prev && new.road.dy == self.road.dy);
        if !(speed_ok && orifice_ok && road_ok) {
            return false;
        }
        let u_far = new.orifice.at(t + horizon);
        (0..N_STATIONS).all(|i| !hp(i) || u_far[i] > 0.0)
    }

    /// The step's inputs from the host's, checked (finite; orifice factors > 0 over the step).
    fn step_inputs(&self, t: f64, h: f64, inputs: &InputSignal<'_>) -> Result<StepInputs, ModelError> {
        let v_c = inputs.real(real::V_X, t);
        let a_c = inputs.der(real::V_X);
        if !(v_c.is_finite() && a_c.is_finite()) {
            return Err(ModelError::error(format!("v_x = {v_c} m/s (derivative {a_c} m/s2) is not finite")));
        }
        let mut orifice = OrificeInput { t_c: t, u: [1.0; N_STATIONS], du: [0.0; N_STATIONS] };
        for (i, &u_in) in real::STATION_U_ORIFICE.iter().enumerate() {
            if self.hydropneumatic(i) {
                // Linear over the step: positive at both ends means positive throughout.
                check_u_orifice(i, inputs.real(u_in, t))?;
                check_u_orifice(i, inputs.real(u_in, t + h))?;
                orifice.u[i] = inputs.real(u_in, t);
                orifice.du[i] = inputs.der(u_in);
            }
        }
        let mut road = RoadInput { t_c: t, y: [0.0; N_STATIONS], dy: [0.0; N_STATIONS] };
        for (i, &y_in) in real::Y_R.iter().enumerate() {
            road.y[i] = inputs.real(y_in, t);
            road.dy[i] = inputs.der(y_in);
            if !(road.y[i].is_finite() && road.dy[i].is_finite()) {
                return Err(ModelError::error(format!(
                    "y_R[{}] = {} m (derivative {}) is not finite",
                    i + 1,
                    road.y[i],
                    road.dy[i]
                )));
            }
        }
        Ok(StepInputs { v_c, a_c, road, orifice })
    }

    /// [`crate::model::Model::do_step`]: integrate from `t` to `t + h`, committing only a state
    /// whose outputs can be evaluated.
    pub(super) fn step(
        &mut self,
        t: f64,
        h: f64,
        inputs: &InputSignal<'_>,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let new = self.step_inputs(t, h, inputs)?;
        let StepInputs { v_c, a_c, road, orifice } = new;
        let continues = self.continues(t, h, &new);
        let settings = Settings { same_system: continues, ..self.settings };
        let drive = Drive { t_c: t, x_c: self.x, v_c, a_c };
        // Distance events (bump entry, centre, exit of every wheel) as time breakpoints (N18),
        // unless the bump is out of reach of this step (behind the vehicle, or far ahead); over
        // the horizon of a continued integration.
        let reach = if continues { h + self.settings.h_max } else { h };
        let breaks = if self.bump_near(v_c, a_c, reach) {
            drive.crossing_times(reach, &self.bump_events)
        } else {
            Crossings::default()
        };
        let t_end = t + h;
        let x_end = drive.distance(t_end);
        let ode = VehicleOde { vehicle: &self.phys, terrain: &self.terrain, drive, road, orifice, breaks: &breaks };
        // Commit only a state whose outputs can be evaluated (they are, once, here, in place).
        let (phys, terrain, n) = (&*self.phys, &self.terrain, self.phys.n_states());
        let e = self.current.get_or_insert_with(Evaluation::default);
        let mut outputs_at = |y: &[f64]| -> Result<(), StationDomainError> {
            e.y_r = terrain.elevations(t_end, x_end, &road);
            phys.evaluate_into(&y[..n], &e.y_r, &orifice.at(t_end), &mut e.acc, &mut e.stations)
        };
        // The ride filters sample the trajectory into a copy, committed with the step.
        let mut ride = self.ride.clone();
        let mut sampler = RideSampler { ride: &mut ride, driver: &self.driver, t_end };
        let verdict = match &mut self.integ {
            Integ::Small(s) => s.integrate_to_observed(&ode, &settings, t_end, |y| outputs_at(y), &mut sampler),
            Integ::Full(s) => s.integrate_to_observed(&ode, &settings, t_end, |y| outputs_at(y), &mut sampler),
        };
        let failure = match verdict {
            Err(e) => Some(domain_message(e)),
            Ok(Err(e)) => Some(ModelError::discard(format!("at t = {t_end} s the {e}"))),
            Ok(Ok(())) => None,
        };
        if let Some(m) = failure {
            // The state is unchanged; its outputs are evaluated anew when asked for.
            self.current = None;
            return Err(m);
        }
        self.x = x_end;
        self.v_x = drive.speed(t_end);
        self.a_x = a_c;
        self.road = road;
        self.orifice = orifice;
        self.ride = ride;
        self.warn_validity(log);
        Ok(())
    }
}

/// The message of a failed integration, naming the physical condition.
fn domain_message(e: SolveError<StationDomainError>) -> ModelError {
    match e {
        SolveError::Domain { t, error } => {
            ModelError::discard(format!("at t = {t} s the {error}; the state left the model's physical domain"))
        }
        SolveError::NonFinite { t } => {
            ModelError::discard(format!("at t = {t} s the vehicle state became non-finite (diverged)"))
        }
        SolveError::StepSizeUnderflow { t, h } => {
            ModelError::discard(format!("at t = {t} s the integrator step {h:e} s fell below the time resolution"))
        }
        e @ SolveError::TooManySteps { .. } => ModelError::discard(e.to_string()),
        SolveError::InvalidRequest(m) => ModelError::error(m),
    }
}
