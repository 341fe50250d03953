//! `TrackedVehicle` FMU: the 7-DOF pitch-plane tracked vehicle (Ch. 4, 6, App. A) glued to the
//! model contract. Physics: `crate::physics::vehicle` (and `crate::physics::strut` at
//! hydropneumatic stations); integrators: `crate::solver`.
//!
//! The forward speed `v_x` is an input, linear over a communication step (first-order input
//! derivatives), so the distance travelled is known in closed form over the step; the times at
//! which a wheel reaches an edge or the centre of the bump are then known in advance and become
//! breakpoints of the integration (note N18).
//!
//! Files: this one the instance and the model contract; [`params`] the parameters into the
//! physics's types and its errors named by the FMU's variables; [`step`] the step planning
//! (continue or restart, breakpoints) and the step; [`outputs`] the outputs and their
//! derivatives; [`state`] the state image; `tests.rs` the tests.

mod outputs;
mod params;
mod ride;
mod state;
mod step;

use std::sync::Arc;

use crate::model::{Causality, Experiment, InputSignal, Log, Model, ModelError, ModelInfo, Values, VarInfo};
use crate::models::groups;
use crate::physics::vehicle::dynamics::{StationModel, N_MECH};
use crate::physics::vehicle::geometry::{N_DOF, N_STATIONS, PHI, YH};
use crate::physics::vehicle::hull_point::HullPoint;
use crate::physics::vehicle::ode::{OrificeInput, N_MAX};
use crate::physics::vehicle::terrain::{RoadInput, Terrain};
use crate::physics::vehicle::{StationKind, StationState, Vehicle as VehiclePhysics};
use crate::solver::{Settings, SolverState, Stats};

/// Generated interface (build.rs from modelDescription/TrackedVehicle.xml).
pub mod gen {
    include!(concat!(env!("OUT_DIR"), "/TrackedVehicle.rs"));
}

use gen::real;

/// Arm rotation beyond which the small-angle model is far outside its validity (N20).
pub const THETA_WARN: f64 = 0.6;

/// Mechanical states only (no compressible strut).
const N_SMALL: usize = N_MECH;

/// The integration state, sized for the configuration: the explicit method's arithmetic on 14
/// states when no strut is compressible (the benchmark case), else padded to [`N_MAX`] (boxed:
/// the enum stays the size of the small state, which a step copies).
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // the small state inline on purpose: no allocation per copy
enum Integ {
    Small(SolverState<N_SMALL>),
    Full(Box<SolverState<N_MAX>>),
}

impl Integ {
    fn y(&self) -> &[f64] {
        match self {
            Integ::Small(s) => &s.y,
            Integ::Full(s) => &s.y,
        }
    }
    fn to_f64s(&self) -> Vec<f64> {
        match self {
            Integ::Small(s) => s.to_f64s(),
            Integ::Full(s) => s.to_f64s(),
        }
    }
}

/// The TrackedVehicle model instance.
#[derive(Clone)]
pub struct Vehicle {
    /// Immutable physics (kinematics, factored mass matrix, stations), shared between copies.
    phys: Arc<VehiclePhysics>,
    terrain: Terrain,
    /// The driver's seat and the shock-absorber hull mounts, as hull points.
    driver: HullPoint,
    mounts: [HullPoint; N_STATIONS],
    /// The bump's event distances (entry, centre, exit of every wheel), ascending.
    bump_events: [f64; 3 * N_STATIONS],
    settings: Settings,
    /// Time, state y = (q, q̇, internal states) and step-size memory.
    integ: Integ,
    /// Distance travelled at the current time (m).
    x: f64,
    /// Forward speed, terrain input and orifice factors at the current time (for the outputs).
    v_x: f64,
    /// Forward acceleration (the derivative of the v_x input) during the last step.
    a_x: f64,
    road: RoadInput,
    orifice: OrificeInput,
    warned_theta: bool,
    warned_cavitation: bool,
    /// The ride filters and metrics at the driver, sampled up to the current time.
    ride: ride::Ride,
    /// Accelerations, station states and terrain at the current time, evaluated once per step
    /// (the warnings and the outputs both need them).
    current: Option<Evaluation>,
}

/// Accelerations, station states and terrain elevations at one instant.
#[derive(Clone, Copy, Debug, Default)]
struct Evaluation {
    acc: [f64; N_DOF],
    stations: [StationState; N_STATIONS],
    y_r: [f64; N_STATIONS],
}

impl Vehicle {
    /// Current time (s).
    pub fn time(&self) -> f64 {
        match &self.integ {
            Integ::Small(s) => s.t,
            Integ::Full(s) => s.t,
        }
    }

    /// Current state y (q, q̇, strut internal states).
    pub fn state(&self) -> &[f64] {
        &self.integ.y()[..self.phys.n_states()]
    }

    /// The integrator's counters since the start (diagnostics; not part of the FMU state).
    pub fn solver_stats(&self) -> Stats {
        match &self.integ {
            Integ::Small(s) => s.stats,
            Integ::Full(s) => s.stats,
        }
    }

    /// The physics behind this instance.
    pub fn physics(&self) -> &VehiclePhysics {
        &self.phys
    }

    fn elevations(&self, t: f64) -> [f64; N_STATIONS] {
        self.terrain.elevations(t, self.x, &self.road)
    }
}

impl Model for Vehicle {
    fn info() -> &'static ModelInfo {
        &gen::INFO
    }

    fn initialize(values: &Values, experiment: &Experiment, log: &mut dyn Log) -> Result<Self, ModelError> {
        let kinds = params::kinds_of(values)?;
        let p = params::vehicle_params(values, kinds)?;
        let (phys, warnings) = VehiclePhysics::new(&p).map_err(|e| params::param_error(&e))?;
        for w in warnings {
            log.warning(&format!("hydropneumatic stations: {w}"));
        }
        let terrain = params::terrain_of(values, &p.geometry.l, experiment)?;
        let driver = params::driver_of(values, &p.geometry)?;
        let mounts = HullPoint::mounts(&p.geometry);
        let hp = kinds.contains(&StationKind::Hydropneumatic);
        let stiff = phys.stations.iter().any(|m| matches!(m, StationModel::Hydropneumatic(h, _) if h.compressible()));
        let settings = groups::solver::settings(&gen::INFO, &gen::groups::SOLVER, values, experiment, stiff)?;
        let v_x = values.reals[real::V_X];
        if !v_x.is_finite() {
            return Err(ModelError::error(format!("v_x = {v_x} m/s is not finite")));
        }
        let t0 = experiment.start_time;
        let mut road = RoadInput { t_c: t0, y: [0.0; N_STATIONS], dy: [0.0; N_STATIONS] };
        let mut orifice = OrificeInput { t_c: t0, u: [1.0; N_STATIONS], du: [0.0; N_STATIONS] };
        for i in 0..N_STATIONS {
            road.y[i] = values.reals[real::Y_R[i]];
            if !road.y[i].is_finite() {
                return Err(ModelError::error(format!("y_R[{}] = {} m is not finite", i + 1, road.y[i])));
            }
            let u = values.reals[real::STATION_U_ORIFICE[i]];
            if hp {
                params::check_u_orifice(i, u)?;
            }
            orifice.u[i] = if u.is_finite() && u > 0.0 { u } else { 1.0 };
        }
        let y0 = phys.static_state();
        let integ = if phys.n_states() <= N_SMALL {
            let mut y = [0.0; N_SMALL];
            y[..y0.len()].copy_from_slice(&y0);
            Integ::Small(SolverState::new(t0, y))
        } else {
            let mut y = [0.0; N_MAX];
            y[..y0.len()].copy_from_slice(&y0);
            Integ::Full(Box::new(SolverState::new(t0, y)))
        };
        let bump_events = match &terrain {
            Terrain::Bump(b) => b.event_distances(),
            _ => [0.0; 3 * N_STATIONS],
        };
        let ride = {
            let mut acc = [0.0; N_DOF];
            let mut st = [StationState::default(); N_STATIONS];
            let y_r = terrain.elevations(t0, 0.0, &road);
            // At rest unless the start state is not in equilibrium (then the filter starts from it).
            match phys.evaluate_into(&y0, &y_r, &orifice.at(t0), &mut acc, &mut st) {
                Ok(()) => ride::Ride::new(t0, driver.vertical_acceleration(acc[YH], acc[PHI]), acc[PHI]),
                Err(_) => ride::Ride::new(t0, 0.0, 0.0),
            }
        };
        Ok(Vehicle {
            phys: Arc::new(phys),
            terrain,
            driver,
            mounts,
            bump_events,
            settings,
            integ,
            x: 0.0,
            v_x,
            a_x: 0.0,
            road,
            orifice,
            warned_theta: false,
            warned_cavitation: false,
            ride,
            current: None,
        })
        .map(|mut m: Vehicle| {
            m.current = m.evaluate_now().ok();
            m
        })
    }

    /// The orifice commands' range (the FMI layer has refused non-finite values already).
    fn check_set_real(var: &VarInfo, value: f64) -> Result<(), ModelError> {
        if let Some(i) = real::STATION_U_ORIFICE.iter().position(|&s| s == var.slot) {
            if var.causality == Causality::Input {
                return params::check_u_orifice(i, value);
            }
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        _values: &Values,
        inputs: &InputSignal<'_>,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        self.step(t, h, inputs, log)
    }

    fn outputs(&self, values: &mut Values) {
        self.write_outputs(values)
    }

    fn output_derivative(&self, var: &VarInfo, _values: &Values, ders: &[f64]) -> Option<f64> {
        self.output_derivative_of(var, ders)
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        self.write_state_image(out)
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        self.read_state_image(bytes)
    }
}

#[cfg(test)]
mod tests;
