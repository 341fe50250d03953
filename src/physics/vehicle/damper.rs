//! Piecewise-linear hydraulic shock absorber with bleed and blow-off control (Fig. 4.3,
//! Table 4.2; note N15), acting along the shock axis on its compression rate δ̇.
//!
//! Below the break velocity the bleed slopes act; above it the blow-off slopes, the
//! characteristic continuous at ±v_break. Force positive when it pushes the mounts apart, so it
//! opposes compression (δ̇ > 0) and extension (δ̇ < 0) alike.

use super::{kink_ahead, ParamError};
use crate::physics::scalar::Scalar;

/// Table 4.2 damper data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Damper {
    /// Bleed slope in compression (N s/m).
    pub c_bleed_compression: f64,
    /// Bleed slope in extension (N s/m).
    pub c_bleed_extension: f64,
    /// Blow-off slope in compression, beyond the break (N s/m).
    pub c_blowoff_compression: f64,
    /// Blow-off slope in extension, beyond the break (N s/m).
    pub c_blowoff_extension: f64,
    /// Break velocity v_p (m/s).
    pub v_break: f64,
}

impl Damper {
    /// Table 4.2.
    pub fn thesis() -> Self {
        Damper {
            c_bleed_compression: 45_000.0,
            c_bleed_extension: 45_000.0,
            c_blowoff_compression: 10_200.0,
            c_blowoff_extension: 8_300.0,
            v_break: 0.4064,
        }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("C_bleed_compression", self.c_bleed_compression),
            ("C_bleed_extension", self.c_bleed_extension),
            ("C_blowoff_compression", self.c_blowoff_compression),
            ("C_blowoff_extension", self.c_blowoff_extension),
            ("v_break", self.v_break),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError::range(name, v, ">= 0 (N15)"));
            }
        }
        Ok(())
    }

    /// Predicted time (s) until the compression rate `v`, changing at `a` = δ̈, reaches a kink
    /// of the characteristic: ±v_break, and 0 where the bleed slopes differ. Linear prediction,
    /// floored at 1 mm/s of change; ∞ when none is ahead. For the integrator's step limit.
    #[inline]
    pub fn time_to_kink(&self, v: f64, a: f64) -> f64 {
        let floor = 1e-3;
        let mut tau = f64::INFINITY;
        if self.c_blowoff_compression != self.c_bleed_compression {
            tau = tau.min(kink_ahead(v, a, self.v_break, floor));
        }
        if self.c_blowoff_extension != self.c_bleed_extension {
            tau = tau.min(kink_ahead(v, a, -self.v_break, floor));
        }
        if self.c_bleed_compression != self.c_bleed_extension {
            tau = tau.min(kink_ahead(v, a, 0.0, floor));
        }
        tau
    }

    /// Damper force (N) at compression rate `v` = δ̇ (m/s) (N15).
    #[inline]
    pub fn force<S: Scalar>(&self, v: S) -> S {
        if v >= 0.0 {
            if v <= self.v_break {
                v * self.c_bleed_compression
            } else {
                S::from(self.c_bleed_compression * self.v_break) + (v - self.v_break) * self.c_blowoff_compression
            }
        } else if v >= -self.v_break {
            v * self.c_bleed_extension
        } else {
            S::from(-self.c_bleed_extension * self.v_break) + (v + self.v_break) * self.c_blowoff_extension
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_to_the_break_velocity() {
        let d = Damper::thesis();
        // 0.2 m/s accelerating at 10 m/s²: the break at 0.4064 m/s in 0.02064 s.
        assert!((d.time_to_kink(0.2, 10.0) - 0.02064).abs() < 1e-12);
        // Decelerating in extension beyond the break: −v_break ahead.
        assert!((d.time_to_kink(-0.5, 5.0) - (0.5 - 0.4064) / 5.0).abs() < 1e-12);
        // Equal bleed slopes: v = 0 is no kink, the next one is −v_break.
        assert!((d.time_to_kink(0.1, -1.0) - 0.5064).abs() < 1e-12);
        assert_eq!(d.time_to_kink(0.1, 0.0), f64::INFINITY);
        let asym = Damper { c_bleed_extension: 30_000.0, ..d };
        assert!((asym.time_to_kink(0.1, -1.0) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn continuous_at_the_break_velocity() {
        let d = Damper::thesis();
        let e = 1e-10;
        for s in [1.0, -1.0] {
            let jump = d.force(s * (d.v_break + e)) - d.force(s * (d.v_break - e));
            assert!(jump.abs() < 1e-4, "jump {jump}");
        }
        // 45,000·0.4064 = 18,288 N at the break; 0.6 m/s compression: 18,288 + 10,200·0.1936.
        assert!((d.force(0.4064) - 18_288.0).abs() < 1e-9);
        assert!((d.force(0.6) - (18_288.0 + 10_200.0 * 0.1936)).abs() < 1e-9);
        assert!((d.force(-0.6) + (18_288.0 + 8_300.0 * 0.1936)).abs() < 1e-9);
        assert!((d.force(-0.1) + 4_500.0).abs() < 1e-9);
        assert_eq!(d.force(0.0), 0.0);
    }

    #[test]
    fn dissipates_in_both_directions() {
        let d = Damper::thesis();
        for v in [-2.0, -0.3, -1e-6, 1e-6, 0.3, 2.0] {
            assert!(d.force(v) * v > 0.0, "v = {v}: F = {}", d.force(v));
        }
    }
}
