//! Longitudinal dynamics of the tracked vehicle: the driveline that sets its forward speed.
//!
//! One translational degree of freedom (the vehicle as a point mass m on a grade θ):
//!
//! ```text
//! m dv/dt = F_t − F_r − F_g − F_a
//! F_t = τ · min(F_max, P_max / max(|v|, v_ε))          power-limited traction, τ ∈ [−1, 1]
//! F_r = f_r m g cos θ · sat(v / v_ε)                   rolling (motion) resistance
//! F_g = m g sin θ                                      grade
//! F_a = ½ ρ_air C_d A · v |v|                          aerodynamic drag
//! ```
//!
//! The traction law is the ideal power-limited characteristic of a vehicle with a continuously
//! variable transmission (Wong, *Theory of Ground Vehicles*, 4th ed., 2008, §3.1, the "ideal
//! tractive effort–speed characteristic": constant power above the corner speed P_max/F_max,
//! the force limited below it by adhesion or the transmission). The drive is taken as
//! four-quadrant (an electric or hydrostatic drive): a negative throttle brakes with the same
//! limits. The rolling resistance of a tracked vehicle on firm ground is a coefficient times the
//! normal load (Wong, §6.1, internal and external motion resistance of tracked vehicles); it is
//! Coulomb-like, so near rest it is made linear over a band |v| < v_ε (as the seal friction of
//! eqs. 2.16, 2.17) so that a vehicle at rest stays at rest.
//!
//! Throttle τ from an input, or from a PI speed controller tracking a speed schedule (a ramp
//! from v_0 to v_target at rate a_ref), with back-calculation anti-windup (Åström & Hägglund,
//! *Advanced PID Control*, ISA 2006, §3.5; Åström & Murray, *Feedback Systems*, 2008, §10.4):
//!
//! ```text
//! e = v_ref − v,  τ_u = k_p e + I,  τ = clamp(τ_u, −1, 1),  dI/dt = k_i e + (τ − τ_u)/T_i
//! ```
//! with T_i = k_p/k_i the integral time (the tracking time T_t = T_i).
//!
//! The force laws, the schedule, the controller's throttle and [`Longitudinal::outputs`] are
//! generic over the [`Scalar`] (`physics::scalar`): fed with the time and the state as dual
//! numbers carrying their rates (1 and the right-hand side), every output carries its exact time
//! derivative. At a kink (the power law's corner and floor, the rolling band's edges, the
//! throttle's saturation, the ramp's start and end) the rate is the one-sided rate of the active
//! branch, the one whose condition includes the kink (see [`scalar::clamp`], [`scalar::max`],
//! [`scalar::min`]).

use super::scalar::{self, Scalar};

/// Standard gravity, m/s².
pub const G_ACC: f64 = 9.80665;

/// The vehicle and its drive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrivelineParams {
    /// Total vehicle mass m, kg.
    pub m: f64,
    /// Largest tractive force F_max, N.
    pub f_max: f64,
    /// Power at the sprockets P_max, W.
    pub p_max: f64,
    /// Small speed v_ε: floor of the power law's speed and width of the rolling-resistance band, m/s.
    pub v_eps: f64,
    /// Rolling-resistance coefficient f_r (dimensionless).
    pub f_r: f64,
    /// Grade θ, rad, positive uphill.
    pub grade: f64,
    /// Drag area C_d A, m².
    pub c_d_a: f64,
    /// Air density ρ_air, kg/m³.
    pub rho_air: f64,
}

/// A parameter outside its valid range: (name of the field, value, valid range).
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    pub range: &'static str,
}

fn check(name: &'static str, value: f64, ok: bool, range: &'static str) -> Result<(), ParamError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParamError { name, value, range })
    }
}

impl DrivelineParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        check("M", self.m, self.m > 0.0, "> 0 kg")?;
        check("F_max", self.f_max, self.f_max > 0.0, "> 0 N")?;
        check("P_max", self.p_max, self.p_max > 0.0, "> 0 W")?;
        check("v_eps", self.v_eps, self.v_eps > 0.0, "> 0 m/s")?;
        check("f_r", self.f_r, self.f_r >= 0.0, ">= 0")?;
        let half_pi = std::f64::consts::FRAC_PI_2;
        check("grade", self.grade, self.grade.abs() < half_pi, "(-pi/2, pi/2) rad")?;
        check("C_d_A", self.c_d_a, self.c_d_a >= 0.0, ">= 0 m2")?;
        check("rho_air", self.rho_air, self.rho_air >= 0.0, ">= 0 kg/m3")
    }

    /// Largest tractive force at speed `v`: min(F_max, P_max / max(|v|, v_ε)), N.
    #[inline]
    pub fn traction_limit<S: Scalar>(&self, v: S) -> S {
        let speed = scalar::max(v.abs(), self.v_eps);
        // min(F_max, q) = min(q, F_max) (the same bits, NaN q giving F_max either way).
        scalar::min(S::from(self.p_max) / speed, self.f_max)
    }

    /// Tractive force at throttle `tau` (clamped to [−1, 1]) and speed `v`, N.
    #[inline]
    pub fn tractive_force<S: Scalar>(&self, tau: S, v: S) -> S {
        scalar::clamp(tau, -1.0, 1.0) * self.traction_limit(v)
    }

    /// Rolling resistance f_r m g cos θ · sat(v/v_ε), N (positive opposing forward motion).
    #[inline]
    pub fn rolling_resistance<S: Scalar>(&self, v: S) -> S {
        scalar::clamp(v / self.v_eps, -1.0, 1.0) * (self.f_r * self.m * G_ACC * self.grade.cos())
    }

    /// Grade resistance m g sin θ, N.
    #[inline]
    pub fn grade_resistance(&self) -> f64 {
        self.m * G_ACC * self.grade.sin()
    }

    /// Aerodynamic drag ½ ρ_air C_d A v|v|, N.
    #[inline]
    pub fn aero_drag<S: Scalar>(&self, v: S) -> S {
        v * (0.5 * self.rho_air * self.c_d_a) * v.abs()
    }

    /// Sum of the resistances at speed `v`, N.
    #[inline]
    pub fn resistance<S: Scalar>(&self, v: S) -> S {
        self.rolling_resistance(v) + self.grade_resistance() + self.aero_drag(v)
    }

    /// Acceleration dv/dt at throttle `tau`, speed `v`, m/s².
    #[inline]
    pub fn acceleration<S: Scalar>(&self, tau: S, v: S) -> S {
        (self.tractive_force(tau, v) - self.resistance(v)) / self.m
    }
}

/// The speed schedule: a ramp from v_0 to v_target at rate a_ref starting at t_start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedSchedule {
    pub v_0: f64,
    pub v_target: f64,
    /// Ramp rate, m/s², > 0.
    pub a_ref: f64,
    pub t_start: f64,
}

impl SpeedSchedule {
    /// Time at which the ramp reaches v_target, s.
    pub fn t_end(&self) -> f64 {
        self.t_start + (self.v_target - self.v_0).abs() / self.a_ref
    }

    /// Reference speed v_ref(t), m/s (rate ±a_ref on the ramp, its start and end included; 0
    /// before and after).
    pub fn v_ref<S: Scalar>(&self, t: S) -> S {
        let dv = self.v_target - self.v_0;
        let ramp = scalar::clamp((t - self.t_start) * self.a_ref, 0.0, dv.abs());
        // ramp.copysign(dv): |ramp| with the sign of dv.
        let ramp = if dv.is_sign_negative() { -ramp.abs() } else { ramp.abs() };
        ramp + self.v_0
    }

    /// Kinks of v_ref strictly after `t` (the ramp's start and end).
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        [self.t_start, self.t_end()].into_iter().find(|&b| b > t)
    }
}

/// PI speed controller with back-calculation anti-windup.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedController {
    /// Proportional gain k_p, 1/(m/s).
    pub k_p: f64,
    /// Integral gain k_i, 1/m.
    pub k_i: f64,
}

impl SpeedController {
    /// (applied throttle τ, unsaturated τ_u) at speed error `e` and integrator state `i`.
    #[inline]
    pub fn throttle<S: Scalar>(&self, e: S, i: S) -> (S, S) {
        let tau_u = e * self.k_p + i;
        (scalar::clamp(tau_u, -1.0, 1.0), tau_u)
    }

    /// dI/dt = k_i e + (τ − τ_u)/T_i with T_i = k_p/k_i (no integral action when k_i = 0).
    #[inline]
    pub fn integrator_rate(&self, e: f64, i: f64) -> f64 {
        if self.k_i == 0.0 {
            return 0.0;
        }
        let (tau, tau_u) = self.throttle(e, i);
        // (τ − τ_u)/T_i = (τ − τ_u) k_i / k_p; with k_p = 0 pure integral control saturates the
        // integrator itself, so track at rate k_i instead.
        let back = if self.k_p > 0.0 { self.k_i / self.k_p } else { 1.0 };
        self.k_i * e + (tau - tau_u) * back
    }
}

/// Where the throttle comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThrottleSource {
    /// τ(t) = τ_c + dτ (t − t_c) from the input (its derivative over a communication step).
    Input { t_c: f64, tau_c: f64, dtau: f64 },
    /// The PI controller tracking the schedule.
    Speed { schedule: SpeedSchedule, controller: SpeedController },
}

/// The longitudinal ODE, state y = (x, v, I): distance, speed, controller integrator.
#[derive(Debug, Clone, Copy)]
pub struct Longitudinal {
    pub params: DrivelineParams,
    pub source: ThrottleSource,
}

/// Everything a model reports at one instant (values, or values and rates on dual numbers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrivelineOutputs<S = f64> {
    pub x: S,
    pub v: S,
    pub a: S,
    pub throttle: S,
    pub f_tractive: S,
    pub f_resistance: S,
    pub v_ref: S,
}

impl Longitudinal {
    /// (throttle, v_ref) at time `t` and state `y`; v_ref is NaN without a schedule.
    #[inline]
    pub fn throttle<S: Scalar>(&self, t: S, y: &[S; 3]) -> (S, S) {
        match self.source {
            ThrottleSource::Input { t_c, tau_c, dtau } => {
                (scalar::clamp((t - t_c) * dtau + tau_c, -1.0, 1.0), S::from(f64::NAN))
            }
            ThrottleSource::Speed { schedule, controller } => {
                let v_ref = schedule.v_ref(t);
                (controller.throttle(v_ref - y[1], y[2]).0, v_ref)
            }
        }
    }

    /// The outputs at time `t` and state `y`. On dual numbers (`t` with rate 1, `y` with the
    /// right-hand side [`crate::solver::OdeSystem::rhs`] as rates) each output's rate is its
    /// exact time derivative along the trajectory.
    pub fn outputs<S: Scalar>(&self, t: S, y: &[S; 3]) -> DrivelineOutputs<S> {
        let (tau, v_ref) = self.throttle(t, y);
        let v = y[1];
        let f_t = self.params.tractive_force(tau, v);
        let f_res = self.params.resistance(v);
        DrivelineOutputs {
            x: y[0],
            v,
            a: (f_t - f_res) / self.params.m,
            throttle: tau,
            f_tractive: f_t,
            f_resistance: f_res,
            v_ref,
        }
    }
}

impl crate::solver::OdeSystem<3> for Longitudinal {
    type Error = std::convert::Infallible;

    fn rhs(&self, t: f64, y: &[f64; 3], dy: &mut [f64; 3]) -> Result<(), Self::Error> {
        let (tau, _) = self.throttle(t, y);
        dy[0] = y[1];
        dy[1] = self.params.acceleration(tau, y[1]);
        dy[2] = match self.source {
            ThrottleSource::Input { .. } => 0.0,
            ThrottleSource::Speed { schedule, controller } => {
                controller.integrator_rate(schedule.v_ref(t) - y[1], y[2])
            }
        };
        Ok(())
    }

    fn scales(&self) -> [f64; 3] {
        [1.0, 0.1, 0.01]
    }

    /// Time to the next kink of the right-hand side, so that no step straddles one unseen: the
    /// speed reaching the corner of the traction law (±P_max/F_max) or an edge of the rolling
    /// band (±v_ε), and the controller's unsaturated throttle reaching ±1.
    fn step_limit(&self, t: f64, y: &[f64; 3], dy: &[f64; 3]) -> f64 {
        use crate::solver::time_to_edge as ahead;
        let p = &self.params;
        let (v, a) = (y[1], dy[1]);
        let mut tau = f64::INFINITY;
        if a != 0.0 {
            let floor = 1e-3 * p.v_eps / a.abs();
            let corner = p.p_max / p.f_max;
            for edge in [corner, -corner, p.v_eps, -p.v_eps] {
                tau = tau.min(ahead(v, a, edge, floor));
            }
        }
        if let ThrottleSource::Speed { schedule, controller } = self.source {
            // dτ_u/dt = k_p (dv_ref/dt − a) + dI/dt.
            let ramping = t >= schedule.t_start && t < schedule.t_end();
            let dv_ref = if ramping { schedule.a_ref.copysign(schedule.v_target - schedule.v_0) } else { 0.0 };
            let rate = controller.k_p * (dv_ref - a) + dy[2];
            let (_, tau_u) = controller.throttle(schedule.v_ref(t) - v, y[2]);
            if rate != 0.0 {
                let floor = 1e-6 / rate.abs();
                tau = tau.min(ahead(tau_u, rate, 1.0, floor)).min(ahead(tau_u, rate, -1.0, floor));
            }
        }
        tau
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        match self.source {
            ThrottleSource::Input { .. } => None,
            ThrottleSource::Speed { schedule, .. } => schedule.next_breakpoint(t),
        }
    }
}

#[cfg(test)]
mod tests;
