//! Road profiles as functions of distance: y(x) (m, up) and its slope dy/dx, for any model
//! whose contact points follow a path (the tracked vehicle's wheels, a quarter car). A wheel
//! that trails a reference point by L_i sees y(x − L_i). Docs: docs/terrain-and-ride.md.
//! (The thesis's bump and harmonic terrains are in [`crate::physics::vehicle::terrain`].)
//!
//! - [`iso8608`]: random profiles of ISO 8608 classes A–H or a given G_d(n0), w;
//! - [`table`]: a measured profile from a two-column table, linear or spline;
//! - [`tabulated`]: a random profile on a grid, cubic Hermite between the nodes (the cheap form
//!   the FMUs evaluate).

pub mod iso8608;
pub mod table;
pub mod tabulated;

pub use iso8608::{Iso8608Spec, RandomProfile, RoadClass};
pub use table::{Interpolation, TableError, TableProfile};
pub use tabulated::TabulatedProfile;

/// A road profile: elevation (m) and slope (m/m) at distance `x` (m).
pub trait RoadProfile {
    fn eval(&self, x: f64) -> (f64, f64);

    /// y(x − L_i), dy/dx(x − L_i) for each offset L_i (m) into `y`, `dy`.
    fn eval_at_offsets(&self, x: f64, offsets: &[f64], y: &mut [f64], dy: &mut [f64]) {
        for (i, l) in offsets.iter().enumerate() {
            (y[i], dy[i]) = self.eval(x - l);
        }
    }
}
