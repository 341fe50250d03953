//! Torsion bar with elastic arm stops (Table 4.2, eq. 4.9, Fig. A.5; note N14).
//!
//! The stops are equivalent torsional springs in parallel with the bar: within ±θ_b of the
//! static position the torque is K_t ρ; beyond, the total slope is K_t_stop. Symmetric about the
//! static twist, ρ = θ_i − φ_h measured from static equilibrium.

use super::{kink_ahead, ParamError};
use crate::physics::scalar::Scalar;

/// Table 4.2 torsion-bar data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorsionBar {
    /// Rate within the normal travel, K_t (N m/rad).
    pub k_t: f64,
    /// Total rate on the stop, K_t_stop (N m/rad).
    pub k_t_stop: f64,
    /// Free rotation before the stop, θ_b (rad).
    pub theta_b: f64,
}

impl TorsionBar {
    /// Table 4.2.
    pub fn thesis() -> Self {
        TorsionBar { k_t: 19_768.0, k_t_stop: 300_000.0, theta_b: 0.401 }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        let ok = |name: &'static str, v: f64, min_incl: bool| {
            if v.is_finite() && (v > 0.0 || (min_incl && v == 0.0)) {
                Ok(())
            } else {
                Err(ParamError::range(name, v, if min_incl { ">= 0 (N14)" } else { "> 0 (N14)" }))
            }
        };
        ok("K_t", self.k_t, false)?;
        ok("K_t_stop", self.k_t_stop, true)?;
        ok("theta_b", self.theta_b, true)
    }

    /// Restoring torque T(ρ) (N m), positive for positive twist (N14).
    #[inline]
    pub fn torque<S: Scalar>(&self, rho: S) -> S {
        let a = rho.abs();
        if a <= self.theta_b {
            rho * self.k_t
        } else {
            // Beyond θ_b, ρ ≠ 0: the sign of ρ times the magnitude (exact as copysign).
            (S::from(self.k_t * self.theta_b) + (a - self.theta_b) * self.k_t_stop) * rho.signum()
        }
    }

    /// Predicted time (s) until the twist `rho`, changing at `rho_dot`, reaches a stop edge
    /// ±θ_b (the kink of the torque law). Linear prediction, floored at 1e-4 rad of travel so
    /// that steps stay finite at an edge; ∞ when no edge is ahead or there are no stops. For
    /// the integrator's step limit.
    #[inline]
    pub fn time_to_stop(&self, rho: f64, rho_dot: f64) -> f64 {
        if self.k_t_stop == self.k_t {
            return f64::INFINITY;
        }
        kink_ahead(rho, rho_dot, self.theta_b, 1e-4).min(kink_ahead(rho, rho_dot, -self.theta_b, 1e-4))
    }

    /// Slope dT/dρ (N m/rad).
    #[inline]
    pub fn rate(&self, rho: f64) -> f64 {
        if rho.abs() <= self.theta_b {
            self.k_t
        } else {
            self.k_t_stop
        }
    }

    /// Stored energy ∫₀^ρ T dρ (J).
    pub fn energy(&self, rho: f64) -> f64 {
        let a = rho.abs();
        if a <= self.theta_b {
            0.5 * self.k_t * a * a
        } else {
            let e = a - self.theta_b;
            0.5 * self.k_t * self.theta_b * self.theta_b + self.k_t * self.theta_b * e + 0.5 * self.k_t_stop * e * e
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_to_the_stop_edges() {
        let b = TorsionBar::thesis();
        // 0.3 rad moving out at 1 rad/s: the stop at 0.401 rad in 0.101 s.
        assert!((b.time_to_stop(0.3, 1.0) - 0.101).abs() < 1e-12);
        // Moving back in from beyond the stop: the same edge ahead.
        assert!((b.time_to_stop(-0.5, 2.0) - 0.099 / 2.0).abs() < 1e-12);
        // Right at the edge: the floor (1e-4 rad of travel), not zero.
        assert_eq!(b.time_to_stop(0.401, 0.5), 2e-4);
        assert_eq!(b.time_to_stop(0.2, 0.0), f64::INFINITY);
        let no_stop = TorsionBar { k_t_stop: b.k_t, ..b };
        assert_eq!(no_stop.time_to_stop(0.3, 1.0), f64::INFINITY);
    }

    #[test]
    fn continuous_at_the_stop_with_the_stop_slope_beyond() {
        let b = TorsionBar::thesis();
        let e = 1e-9;
        for s in [1.0, -1.0] {
            let below = b.torque(s * (b.theta_b - e));
            let above = b.torque(s * (b.theta_b + e));
            assert!((above - below).abs() < 1e-3, "jump {} at the stop", above - below);
            assert!((b.torque(s * b.theta_b) - s * 19_768.0 * 0.401).abs() < 1e-9);
        }
        // 0.1 rad onto the stop: 19,768·0.401 + 300,000·0.1 = 37,926.97 N m.
        assert!((b.torque(0.501) - 37_926.968).abs() < 1e-6, "{}", b.torque(0.501));
        assert!((b.torque(-0.501) + 37_926.968).abs() < 1e-6);
        assert_eq!(b.rate(0.3), 19_768.0);
        assert_eq!(b.rate(-0.45), 300_000.0);
    }

    #[test]
    fn energy_is_the_integral_of_the_torque() {
        let b = TorsionBar::thesis();
        for rho in [0.2, 0.5, -0.7] {
            let n = 20_000;
            let h = rho / n as f64;
            let trap: f64 = (0..n).map(|k| 0.5 * h * (b.torque(k as f64 * h) + b.torque((k + 1) as f64 * h))).sum();
            assert!((trap - b.energy(rho)).abs() < 1e-6 * b.energy(rho), "{trap} vs {}", b.energy(rho));
        }
    }

    #[test]
    fn bad_rate_is_named() {
        let b = TorsionBar { k_t: 0.0, ..TorsionBar::thesis() };
        let e = b.validate().unwrap_err();
        assert!(matches!(e, ParamError::Range { name: "K_t", value: 0.0, .. }), "{e}");
    }
}
