//! Base excitations of Ch. 3.3 (note N9): rounded step (eq. 3.5), rounded pulse
//! (eq. 3.6 with N9's corrected velocity), harmonic; displacement, velocity and acceleration in
//! closed form. Upward positive: a positive amplitude raises the base (the thesis's z points
//! down, so its positive step lowers the base: that is a negative amplitude here).

use super::scalar::{jet, Dual64};

/// Base displacement (m), velocity (m/s) and acceleration (m/s²), upward positive; over
/// [`Dual64`] each with its time rate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BaseState<S = f64> {
    pub z: S,
    pub v: S,
    pub a: S,
}

impl BaseState {
    /// The motion with its rates: z moves along v, v along a, a along `jerk` (m/s³).
    pub fn with_rates(&self, jerk: f64) -> BaseState<Dual64> {
        BaseState { z: jet(self.z, self.v), v: jet(self.v, self.a), a: jet(self.a, jerk) }
    }
}

/// A prescribed base motion.
pub trait BaseMotion {
    /// Motion at time `t` (s). Right-continuous at breakpoints.
    fn at(&self, t: f64) -> BaseState;
    /// First time strictly after `t` where the motion has a jump or kink in any of z, v, a.
    fn next_breakpoint(&self, _t: f64) -> Option<f64> {
        None
    }
    /// Jerk da/dt at `t` (m/s³), right-sided at breakpoints like [`BaseMotion::at`].
    fn jerk(&self, t: f64) -> f64;
}

/// The analytic excitations; each is zero before its start time `t_0` (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Excitation {
    /// The base stays at rest.
    None,
    /// z_o = Z [1 − e^(−νω_o τ)(1 + νω_o τ)], τ = t − t_0 (eq. 3.5).
    RoundedStep { z: f64, nu: f64, omega_o: f64, t_0: f64 },
    /// z_o = Z (e²/4)(νω_o τ)² e^(−νω_o τ) (eq. 3.6); peak Z at νω_o τ = 2.
    RoundedPulse { z: f64, nu: f64, omega_o: f64, t_0: f64 },
    /// z_o = Z sin(2π f τ), starting from rest at τ = 0 (its velocity jumps to 2π f Z).
    Harmonic { z: f64, f: f64, t_0: f64 },
}

impl Excitation {
    fn t_0(&self) -> Option<f64> {
        match *self {
            Excitation::None => None,
            Excitation::RoundedStep { t_0, .. }
            | Excitation::RoundedPulse { t_0, .. }
            | Excitation::Harmonic { t_0, .. } => Some(t_0),
        }
    }
}

impl BaseMotion for Excitation {
    fn at(&self, t: f64) -> BaseState {
        let tau = match self.t_0() {
            Some(t_0) if t >= t_0 => t - t_0,
            _ => return BaseState::default(),
        };
        match *self {
            Excitation::None => BaseState::default(),
            Excitation::RoundedStep { z, nu, omega_o, .. } => {
                let w = nu * omega_o;
                let e = (-w * tau).exp();
                BaseState {
                    z: z * (1.0 - e * (1.0 + w * tau)), // eq. (3.5)
                    v: z * w * w * tau * e,             // eq. (3.5)
                    a: z * w * w * e * (1.0 - w * tau),
                }
            }
            Excitation::RoundedPulse { z, nu, omega_o, .. } => {
                let w = nu * omega_o;
                let x = w * tau;
                let c = z * std::f64::consts::E.powi(2) / 4.0 * (-x).exp();
                BaseState {
                    z: c * x * x,             // eq. (3.6)
                    v: c * w * x * (2.0 - x), // eq. (3.6) as corrected by N9
                    a: c * w * w * (2.0 - 4.0 * x + x * x),
                }
            }
            Excitation::Harmonic { z, f, .. } => {
                let w = 2.0 * std::f64::consts::PI * f;
                let (sn, cs) = (w * tau).sin_cos();
                BaseState { z: z * sn, v: z * w * cs, a: -z * w * w * sn }
            }
        }
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.t_0().filter(|&t_0| t_0 > t)
    }

    fn jerk(&self, t: f64) -> f64 {
        let tau = match self.t_0() {
            Some(t_0) if t >= t_0 => t - t_0,
            _ => return 0.0,
        };
        match *self {
            Excitation::None => 0.0,
            Excitation::RoundedStep { z, nu, omega_o, .. } => {
                // d/dτ of a = Z w² e^(−wτ) (1 − wτ), eq. (3.5) differentiated thrice.
                let w = nu * omega_o;
                z * w * w * w * (-w * tau).exp() * (w * tau - 2.0)
            }
            Excitation::RoundedPulse { z, nu, omega_o, .. } => {
                // d/dτ of a = c w² (2 − 4x + x²), c = Z (e²/4) e^(−x), x = wτ (eq. 3.6, N9).
                let w = nu * omega_o;
                let x = w * tau;
                let c = z * std::f64::consts::E.powi(2) / 4.0 * (-x).exp();
                c * w * w * w * (-x * x + 6.0 * x - 6.0)
            }
            Excitation::Harmonic { z, f, .. } => {
                let w = 2.0 * std::f64::consts::PI * f;
                -z * w * w * w * (w * tau).cos()
            }
        }
    }
}

/// A base motion given as values and first derivatives at `t_c`, extrapolated linearly
/// (how an FMU receives its inputs over a communication step).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinearBase {
    pub t_c: f64,
    pub at_c: BaseState,
    /// Time derivatives of (z, v, a) at `t_c`.
    pub der: BaseState,
}

impl BaseMotion for LinearBase {
    #[inline]
    fn at(&self, t: f64) -> BaseState {
        let dt = t - self.t_c;
        BaseState {
            z: self.at_c.z + self.der.z * dt,
            v: self.at_c.v + self.der.v * dt,
            a: self.at_c.a + self.der.a * dt,
        }
    }

    #[inline]
    fn jerk(&self, _t: f64) -> f64 {
        self.der.a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences of z and v against the closed-form v and a; `v_ref`, `a_ref`:
    /// typical magnitudes of the excitation's velocity and acceleration.
    fn check_derivatives(e: &Excitation, t: f64, v_ref: f64, a_ref: f64) {
        let h = 1e-7;
        let (m, p) = (e.at(t - h), e.at(t + h));
        let x = e.at(t);
        assert!(((p.z - m.z) / (2.0 * h) - x.v).abs() < 1e-6 * v_ref, "v at {t}");
        assert!(((p.v - m.v) / (2.0 * h) - x.a).abs() < 1e-6 * a_ref, "a at {t}");
        // The jerk against the difference of a; its scale a_ref times the rate a_ref / v_ref.
        let j_ref = a_ref * a_ref / v_ref;
        assert!(((p.a - m.a) / (2.0 * h) - e.jerk(t)).abs() < 1e-6 * j_ref, "jerk at {t}");
    }

    #[test]
    fn rounded_step_shape_and_derivatives() {
        let e = Excitation::RoundedStep { z: 0.1, nu: 15.0, omega_o: 7.9159, t_0: 0.5 };
        assert_eq!(e.at(0.49), BaseState::default());
        assert_eq!(e.at(0.5).z, 0.0);
        assert!((e.at(10.0).z - 0.1).abs() < 1e-12);
        // At νω_o τ = 1: z = Z (1 − 2/e).
        let tau = 1.0 / (15.0 * 7.9159);
        assert!((e.at(0.5 + tau).z - 0.1 * (1.0 - 2.0 / std::f64::consts::E)).abs() < 1e-14);
        let w = 15.0 * 7.9159;
        for &t in &[0.51, 0.55, 0.6, 1.0] {
            check_derivatives(&e, t, 0.1 * w, 0.1 * w * w);
        }
        assert_eq!(e.next_breakpoint(0.0), Some(0.5));
        assert_eq!(e.next_breakpoint(0.5), None);
    }

    #[test]
    fn rounded_pulse_peak_and_corrected_velocity() {
        let (zm, w) = (-0.1, 15.0 * 7.9159);
        let e = Excitation::RoundedPulse { z: zm, nu: 15.0, omega_o: 7.9159, t_0: 0.0 };
        // Peak Z at νω_o t = 2 with zero velocity there (N9's corrected eq. 3.6).
        let tp = 2.0 / w;
        assert!((e.at(tp).z - zm).abs() < 1e-15);
        assert!(e.at(tp).v.abs() < 1e-15);
        for &t in &[0.005, tp, 0.03, 0.1] {
            check_derivatives(&e, t, 0.1 * w, 0.1 * w * w);
        }
        // Negative amplitude lowers the base.
        assert!(e.at(0.01).z < 0.0);
    }

    #[test]
    fn harmonic_from_rest() {
        let e = Excitation::Harmonic { z: 0.05, f: 1.0, t_0: 0.2 };
        assert_eq!(e.at(0.1), BaseState::default());
        let s = e.at(0.2);
        assert_eq!(s.z, 0.0);
        assert!((s.v - 0.05 * 2.0 * std::f64::consts::PI).abs() < 1e-15);
        assert!((e.at(0.45).z - 0.05).abs() < 1e-15);
        assert!((e.at(0.45).a + 0.05 * (2.0 * std::f64::consts::PI).powi(2)).abs() < 1e-12);
        check_derivatives(&e, 0.7, 0.3, 2.0);
    }

    #[test]
    fn linear_base_extrapolates() {
        let b = LinearBase {
            t_c: 1.0,
            at_c: BaseState { z: 0.01, v: 0.2, a: -1.0 },
            der: BaseState { z: 0.2, v: -1.0, a: 3.0 },
        };
        let x = b.at(1.5);
        assert!((x.z - 0.11).abs() < 1e-15 && (x.v + 0.3).abs() < 1e-15 && (x.a - 0.5).abs() < 1e-15);
    }
}
