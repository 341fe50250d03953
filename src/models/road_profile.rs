//! `RoadProfile` FMU: the terrain of `TrackedVehicle` (bump, harmonic, ISO 8608 random) under
//! up to five contact points as outputs, so that a terrain can be swapped in a system or used
//! with another vehicle model. The same `terrain.*` group and physics as the vehicle
//! ([`crate::models::groups::terrain`], [`crate::physics::vehicle::terrain`]): connected to the
//! vehicle's inputs `y_R[i]` it gives the vehicle's own terrain at the communication points.
//!
//! The distance travelled x is the input `x`, or the integral of the input `v_x` (linear over a
//! step: x advances by v h + a h²/2 exactly). Outputs at x: y_R[i] = y(x) and dy_R[i] = dy/dx
//! at point i; the output derivative of y_R[i] is its time rate (dy/dx · v, or the harmonic's
//! rate), which a master passes on as the vehicle's input derivative.
//!
//! The output derivative of the slope dy_R[i] is exact, d/dt (dy/dx) = y″(x_i) v: for a road
//! profile (random or table) the profile evaluated on a dual number carrying the distance's rate
//! v ([`crate::physics::scalar`]; the tabulated random profile's and the table's interpolants
//! are piecewise polynomials, so y″ is that of the interval to the right at a node), for the
//! bump the semicircle's closed form (−r_B² v / y³,
//! [`crate::physics::vehicle::terrain::Bump::slope_rates`]), for the harmonic terrain 0 (its
//! slope is 0).

use crate::model::{state_bytes, Experiment, InputSignal, Log, Model, ModelError, ModelInfo, Values, VarInfo};
use crate::models::groups;
use crate::physics::scalar::jet;
use crate::physics::vehicle::geometry::N_STATIONS;
use crate::physics::vehicle::terrain::{PathProfile, RoadInput, Terrain};

/// Generated interface (build.rs from modelDescription/RoadProfile.xml).
pub mod gen {
    include!(concat!(env!("OUT_DIR"), "/RoadProfile.rs"));
}

use gen::{enums, integer, real};

/// Number of contact points (the outputs' fixed size).
pub const N_POINTS: usize = N_STATIONS;

/// The RoadProfile model instance.
#[derive(Clone)]
pub struct RoadProfile {
    terrain: Terrain,
    /// From the input `x` (else integrated from `v_x`).
    from_distance: bool,
    /// Time (s), distance travelled (m) and speed (m/s) at the current communication point.
    t: f64,
    x: f64,
    v: f64,
}

impl RoadProfile {
    /// Distance and speed at the current point: the input `x` (and its derivative) when the
    /// distance is an input, else the integrated state.
    fn drive(&self, values: &Values, ders: Option<&[f64]>) -> (f64, f64) {
        if self.from_distance {
            (values.reals[real::X], ders.map_or(self.v, |d| d[real::X]))
        } else {
            (self.x, self.v)
        }
    }

    /// Elevations, slopes and rates under the points at distance `x`, speed `v`.
    fn eval(&self, x: f64, v: f64) -> ([f64; N_POINTS], [f64; N_POINTS], [f64; N_POINTS]) {
        let flat = RoadInput::FLAT;
        let y = self.terrain.elevations(self.t, x, &flat);
        let rate = self.terrain.elevation_rates(self.t, x, v, &flat);
        let slope = match self.terrain {
            // A function of time, not of the distance.
            Terrain::Harmonic(_) => [0.0; N_POINTS],
            // Functions of the distance: the rate at unit speed.
            _ => self.terrain.elevation_rates(self.t, x, 1.0, &flat),
        };
        (y, slope, rate)
    }
}

impl RoadProfile {
    /// Time rate of the slope dy_R[i] at distance `x`, speed `v` (see the module).
    fn slope_rate(&self, i: usize, x: f64, v: f64) -> f64 {
        match &self.terrain {
            Terrain::Path(p) => {
                // The distance under point i as the path terrain computes it, carrying its rate v.
                let s = jet(p.s_o + x, v) - p.offsets[i];
                match p.profile() {
                    PathProfile::Random(tab) => tab.eval(s).1.eps,
                    PathProfile::Table(table) => table.eval(s).1.eps,
                }
            }
            Terrain::Bump(b) => b.slope_rates(x, v)[i],
            // The harmonic's slope is 0; an input terrain is refused at initialization.
            Terrain::Harmonic(_) | Terrain::Input => 0.0,
        }
    }
}

impl Model for RoadProfile {
    fn info() -> &'static ModelInfo {
        &gen::INFO
    }

    fn initialize(values: &Values, experiment: &Experiment, _log: &mut dyn Log) -> Result<Self, ModelError> {
        let from_distance = groups::choose(
            groups::integer_name(&gen::INFO, integer::X_SOURCE),
            values.integers[integer::X_SOURCE],
            &[(enums::xsource::SPEED, "speed", false), (enums::xsource::DISTANCE, "distance", true)],
        )?;
        let offsets = real::OFFSET.map(|s| values.reals[s]);
        if let Some(i) = offsets.iter().position(|o| !o.is_finite()) {
            return Err(groups::invalid(groups::real_name(&gen::INFO, real::OFFSET[i]), offsets[i], "finite (m)"));
        }
        if values.integers[integer::TERRAIN_KIND] == enums::terrain_kind::INPUT {
            return Err(ModelError::error(format!(
                "parameter terrain.kind = {} (input) is the vehicle's code for a terrain from outside, such as this \
                 FMU's: choose bump ({}), harmonic ({}), random ({}) or table ({})",
                enums::terrain_kind::INPUT,
                enums::terrain_kind::BUMP,
                enums::terrain_kind::HARMONIC,
                enums::terrain_kind::RANDOM,
                enums::terrain_kind::TABLE
            )));
        }
        let terrain = groups::terrain::terrain(
            &gen::INFO,
            &gen::groups::TERRAIN,
            values,
            offsets,
            experiment.start_time,
            experiment.resource_dir.as_deref(),
        )?;
        let (x, v) = (values.reals[real::X], values.reals[real::V_X]);
        if !(x.is_finite() && v.is_finite()) {
            return Err(ModelError::error(format!("inputs x = {x} m, v_x = {v} m/s must be finite")));
        }
        let x = if from_distance { x } else { 0.0 };
        Ok(RoadProfile { terrain, from_distance, t: experiment.start_time, x, v })
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        _values: &Values,
        inputs: &InputSignal<'_>,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let (x, v) = if self.from_distance {
            (inputs.real(real::X, t + h), inputs.der(real::X))
        } else {
            let (v, a) = (inputs.real(real::V_X, t), inputs.der(real::V_X));
            (self.x + h * (v + 0.5 * a * h), v + a * h)
        };
        if !(x.is_finite() && v.is_finite()) {
            return Err(ModelError::error(format!(
                "at t = {} s the distance {x} m or speed {v} m/s is not finite",
                t + h
            )));
        }
        (self.t, self.x, self.v) = (t + h, x, v);
        Ok(())
    }

    fn outputs(&self, values: &mut Values) {
        let (x, v) = self.drive(values, None);
        let (y, slope, _) = self.eval(x, v);
        for i in 0..N_POINTS {
            values.reals[real::Y_R[i]] = y[i];
            values.reals[real::DY_R[i]] = slope[i];
        }
    }

    fn output_derivative(&self, var: &VarInfo, values: &Values, ders: &[f64]) -> Option<f64> {
        let (x, v) = self.drive(values, Some(ders));
        if let Some(i) = real::Y_R.iter().position(|&s| s == var.slot) {
            return Some(self.eval(x, v).2[i]);
        }
        let i = real::DY_R.iter().position(|&s| s == var.slot)?;
        Some(self.slope_rate(i, x, v))
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        for x in [self.t, self.x, self.v] {
            state_bytes::put_f64(out, x);
        }
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut rd = state_bytes::Reader::new(bytes);
        let (t, x, v) = (rd.f64()?, rd.f64()?, rd.f64()?);
        rd.finish()?;
        if !(t.is_finite() && x.is_finite() && v.is_finite()) {
            return Err(ModelError::error("serialized road profile state holds non-finite numbers"));
        }
        (self.t, self.x, self.v) = (t, x, v);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
