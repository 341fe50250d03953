//! Semi-active damping laws for the hydropneumatic stations: what orifice-area factor u the
//! controller commands from the measured velocities.
//!
//! Sign conventions (those of the tracked vehicle's outputs, note N1): `v` is the strut's
//! compression rate along its axis, positive when the mounts close (the wheel rises relative to
//! the hull); `v_s` the absolute vertical velocity of the hull at the strut's mount and `v_u`
//! that of the road wheel, both up positive. A compressing strut's damping force pushes the hull
//! up and the wheel down, so a damper force of the wanted direction on the hull exists when
//! v · v_s < 0 and on the wheel when v · v_u > 0.
//!
//! Laws: each gives the magnitude of the damping force it requests, F_req ≥ 0 (N, along the
//! strut axis):
//! - skyhook (Karnopp, Crosby & Harwood, "Vibration control using semi-active force
//!   generators", ASME J. Eng. Ind. 96(2), 619–626, 1974): a damper c_sky to the inertial "sky"
//!   on the hull, F_req = c_sky |v_s| when v · v_s < 0, else 0;
//! - groundhook (Valášek, Novák, Šika & Vaculín, "Extended ground-hook — new concept of
//!   semi-active control of truck's suspension", Vehicle System Dynamics 27(5–6), 289–303, 1997;
//!   Koo, Ahmadian, Setareh & Murray, "In search of suitable control methods for semi-active
//!   tuned vibration absorbers", J. Vib. Control 10(2), 163–174, 2004, velocity-based
//!   groundhook): a damper c_gnd from the wheel to the ground,
//!   F_req = c_gnd |v_u| when v · v_u > 0, else 0;
//! - hybrid (Goncalves & Ahmadian, "A hybrid control policy for semi-active vehicle
//!   suspensions", Shock and Vibration 10(1), 59–69, 2003): F_req = α F_sky + (1 − α) F_gnd.
//!
//! Variants: **on-off** (Karnopp's two-state damper): the strongest damping u_min while a law
//! requests a force, the weakest u_max otherwise; **continuous**: the u whose orifice gives the
//! requested force at the present rate. The orifice's damping force grows as the inverse square
//! of its area (eq. 3.9: C_v = A_p (ρ/2) (A_p/(n C_d u A_o))²), so F = (C_v/u²) v² and
//! u = |v| √(C_v / F_req), clamped to [u_min, u_max] (u_max when nothing is requested).
//! Passive: u = 1, the strut as designed.
//!
//! The controller is static (algebraic): u follows its inputs at once (direct feedthrough).
//!
//! The laws are generic over the [`Scalar`] (`physics::scalar`): on dual numbers carrying the
//! velocities' rates they give the exact rates of F_req and u. The laws switch (a sign condition
//! turning a request on or off, the on-off variant's two states, the continuous variant's
//! clamp): the rate is then the one-sided rate of the active branch, the one whose condition
//! holds at the point itself, so 0 for the on-off command everywhere, 0 for a request that is
//! off (v · v_s ≥ 0 for skyhook, v · v_u ≤ 0 for groundhook, the switching point included), and
//! 0 for a command held at u_min or u_max.

use super::scalar::{self, Scalar};

/// Which damping law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    Passive,
    Skyhook,
    Groundhook,
    Hybrid,
}

/// How a requested force becomes a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    OnOff,
    Continuous,
}

/// Controller parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkyhookParams {
    pub law: Law,
    pub variant: Variant,
    /// Skyhook damping c_sky, N s/m.
    pub c_sky: f64,
    /// Groundhook damping c_gnd, N s/m.
    pub c_gnd: f64,
    /// Hybrid weight α ∈ [0, 1] (1: pure skyhook, 0: pure groundhook).
    pub alpha: f64,
    /// Velocity-squared damping coefficient of the strut at u = 1, C_v, N s²/m² (eq. 3.9).
    pub c_v: f64,
    /// Command range: u_min (strongest damping) ≤ u_max (weakest).
    pub u_min: f64,
    pub u_max: f64,
}

/// A parameter outside its valid range: (name, value, valid range).
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    pub range: String,
}

impl SkyhookParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        let bad = |name, value: f64, range: &str| Err(ParamError { name, value, range: range.to_string() });
        for (name, x) in [("c_sky", self.c_sky), ("c_gnd", self.c_gnd)] {
            if !(x >= 0.0 && x.is_finite()) {
                return bad(name, x, ">= 0 N.s/m (finite)");
            }
        }
        if !(0.0..=1.0).contains(&self.alpha) {
            return bad("alpha", self.alpha, "[0, 1]");
        }
        if !(self.c_v > 0.0 && self.c_v.is_finite()) {
            return bad("C_v", self.c_v, "> 0 N.s2/m2 (finite)");
        }
        // The vehicle requires u > 0 and at most 10 (its station[i].u_orifice input).
        if !(self.u_min > 0.0 && self.u_min <= U_LIMIT) {
            return bad("u_min", self.u_min, "(0, 10]");
        }
        if !(self.u_max >= self.u_min && self.u_max <= U_LIMIT) {
            return Err(ParamError {
                name: "u_max",
                value: self.u_max,
                range: format!("[u_min = {}, 10]", self.u_min),
            });
        }
        Ok(())
    }

    /// Requested damping-force magnitude F_req ≥ 0, N, from the strut rate `v`, the hull's
    /// velocity `v_s` at the mount and the wheel's `v_u` (see the module's conventions).
    pub fn requested_force<S: Scalar>(&self, v: S, v_s: S, v_u: S) -> S {
        let zero = S::from(0.0);
        let sky = if v * v_s < 0.0 { v_s.abs() * self.c_sky } else { zero };
        let gnd = if v * v_u > 0.0 { v_u.abs() * self.c_gnd } else { zero };
        match self.law {
            Law::Passive => zero,
            Law::Skyhook => sky,
            Law::Groundhook => gnd,
            Law::Hybrid => sky * self.alpha + gnd * (1.0 - self.alpha),
        }
    }

    /// Orifice-area factor u commanded at (v, v_s, v_u).
    pub fn command<S: Scalar>(&self, v: S, v_s: S, v_u: S) -> S {
        if self.law == Law::Passive {
            return S::from(1.0);
        }
        let f = self.requested_force(v, v_s, v_u);
        if !(f > 0.0) {
            return S::from(self.u_max);
        }
        match self.variant {
            Variant::OnOff => S::from(self.u_min),
            // F = (C_v/u²) v² (eq. 3.9 with A_o → u A_o) solved for u.
            Variant::Continuous => scalar::clamp(v.abs() * (S::from(self.c_v) / f).sqrt(), self.u_min, self.u_max),
        }
    }
}

/// Largest orifice-area factor the vehicle accepts (TrackedVehicle `station[i].u_orifice`).
pub const U_LIMIT: f64 = 10.0;

#[cfg(test)]
mod tests;
