//! The hydropneumatic strut (thesis Ch. 2, Fig. 2.5a) as a force element between two mounts.
//!
//! Conventions (note N1): compression `s` (m) is positive when the strut shortens, `v`
//! (m/s) and `a` (m/s²) are its first and second time derivatives, all measured from the static
//! length; the force is positive when the strut pushes its mounts apart; pressures are absolute
//! (Pa). The floating-piston travel `z_fp` (m) is measured relative to the cylinder from its
//! static position, positive into the gas (the sense in which compression moves it).
//!
//! Two fluid models:
//! - incompressible (eqs. 2.19–2.38): no internal state; the floating piston follows the main
//!   piston, z_fp = α s (constraint 2.25), and its inertia enters as α M_fp (α a − a_cyl);
//! - compressible (eqs. 2.40–2.49): the floating piston is a second body and both chamber
//!   pressures are states, x = (z_fp, v_fp, p_1, p_2); see [`Strut::compressible_rates`].
//!
//! `a_cyl` (m/s²) is the acceleration of the cylinder (the body carrying the gas chamber) along
//! the strut axis, positive pointing from the cylinder toward the main-piston mount (in the
//! isolator of Fig. 2.5b: the base acceleration, upward). Pass 0 when it is not known.

use super::bump_stop::bump_stop;
use super::friction::seal_friction;
use super::gas::{GasSpring, StaticGas};
use super::orifice::Orifice;
use super::scalar::{Dual64, Scalar};
use std::fmt;

/// Standard gravity, m/s² (note N1).
pub const G: f64 = 9.81;

/// Hydraulic fluid model (`strut.fluid`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fluid {
    /// Infinite bulk modulus, 1-DOF strut with the floating piston folded in (Ch. 2.3.2).
    Incompressible,
    /// Finite bulk modulus β, floating piston as a second body (Ch. 2.3.3).
    Compressible,
}

/// Strut parameters (names of Table 2.1; `strut.*` variables of the FMUs). SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrutParams {
    /// Main-piston area A_p, m².
    pub a_p: f64,
    /// Piston area ratio α = A_p/A_fp.
    pub alpha: f64,
    /// Floating-piston mass M_fp, kg.
    pub m_fp: f64,
    /// Hydraulic fluid density ρ, kg/m³.
    pub rho: f64,
    /// Number of damper-plate orifices n.
    pub n_orifices: i32,
    /// Orifice discharge coefficient C_d.
    pub c_d: f64,
    /// Area of one orifice A_o, m².
    pub a_o: f64,
    /// Main-piston seal friction F_f, N.
    pub f_f: f64,
    /// Floating-piston seal friction F_cf, N (note N3).
    pub f_cf: f64,
    /// Viscous band half-width of the friction law δv_p, m/s (eq. 2.17).
    pub dv_p: f64,
    /// Precharge absolute pressure P_g1, Pa.
    pub p_g1: f64,
    /// Precharge gas volume V_g1, m³.
    pub v_g1: f64,
    /// Polytropic exponent γ.
    pub gamma: f64,
    /// Atmospheric pressure P_at, Pa.
    pub p_at: f64,
    /// Bump-stop stiffness K_s, N/m.
    pub k_s: f64,
    /// Compression travel from the static position before the compression stop d_1, m (N2).
    pub d_1: f64,
    /// Extension travel from the static position before the rebound stop d_2, m (N2).
    pub d_2: f64,
    /// Fluid model.
    pub fluid: Fluid,
    /// Bulk modulus β, Pa (compressible fluid).
    pub beta: f64,
    /// Static volume of chamber I V_1, m³ (compressible fluid, N4).
    pub v_1: f64,
    /// Static volume of chamber II V_2, m³ (compressible fluid, N4).
    pub v_2: f64,
    /// Laminar threshold of the compressible orifice law Δp_t, Pa (N5).
    pub dp_laminar: f64,
}

impl Default for StrutParams {
    /// Table 2.1 with notes N2–N5 (d = 0.1 m, F_cf = 0, V_1 = V_2 = 1.2 l, Δp_t = 10 Pa)
    /// and β = 1.374e9 Pa (Ch. 2.3.3).
    fn default() -> Self {
        StrutParams {
            a_p: 0.006,
            alpha: 1.0,
            m_fp: 1.0,
            rho: 797.68,
            n_orifices: 4,
            c_d: 0.8,
            a_o: 3.17e-5,
            f_f: 50.0,
            f_cf: 0.0,
            dv_p: 1.0e-3,
            p_g1: 900_000.0,
            v_g1: 1.5e-3,
            gamma: 1.4,
            p_at: 101_300.0,
            k_s: 3.0e7,
            d_1: 0.1,
            d_2: 0.1,
            fluid: Fluid::Incompressible,
            beta: 1.374e9,
            v_1: 1.2e-3,
            v_2: 1.2e-3,
            dp_laminar: 10.0,
        }
    }
}

/// A parameter outside its valid range.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// Parameter name without prefix, e.g. `A_p` (the FMUs call it `strut.A_p`).
    pub name: &'static str,
    pub value: f64,
    /// Valid range in words, e.g. `> 0 m2`.
    pub range: &'static str,
}

impl ParamError {
    /// Message with the variable name prefixed, e.g. `prefix = "strut."`.
    pub fn message(&self, prefix: &str) -> String {
        format!("parameter {}{} = {} is invalid: valid range {}", prefix, self.name, self.value, self.range)
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(""))
    }
}

impl std::error::Error for ParamError {}

fn check(ok: bool, name: &'static str, value: f64, range: &'static str) -> Result<(), ParamError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParamError { name, value, range })
    }
}

impl StrutParams {
    /// Check every parameter against its physical range (finite values only).
    pub fn validate(&self) -> Result<(), ParamError> {
        let p = self;
        check(p.a_p > 0.0, "A_p", p.a_p, "> 0 m2")?;
        check(p.alpha > 0.0, "alpha", p.alpha, "> 0")?;
        check(p.m_fp >= 0.0, "M_fp", p.m_fp, ">= 0 kg")?;
        check(p.rho > 0.0, "rho", p.rho, "> 0 kg/m3")?;
        check(p.n_orifices >= 1, "n_orifices", p.n_orifices as f64, ">= 1")?;
        check(p.c_d > 0.0 && p.c_d <= 1.0, "C_d", p.c_d, "(0, 1]")?;
        check(p.a_o > 0.0, "A_o", p.a_o, "> 0 m2")?;
        check(p.f_f >= 0.0, "F_f", p.f_f, ">= 0 N")?;
        check(p.f_cf >= 0.0, "F_cf", p.f_cf, ">= 0 N")?;
        check(p.dv_p > 0.0, "dv_p", p.dv_p, "> 0 m/s")?;
        check(p.p_g1 > 0.0, "P_g1", p.p_g1, "> 0 Pa (absolute)")?;
        check(p.v_g1 > 0.0, "V_g1", p.v_g1, "> 0 m3")?;
        check(p.gamma >= 1.0, "gamma", p.gamma, ">= 1")?;
        check(p.p_at > 0.0, "P_at", p.p_at, "> 0 Pa (absolute)")?;
        check(p.k_s >= 0.0, "K_s", p.k_s, ">= 0 N/m")?;
        check(p.d_1 >= 0.0, "d_1", p.d_1, ">= 0 m")?;
        check(p.d_2 >= 0.0, "d_2", p.d_2, ">= 0 m")?;
        if p.fluid == Fluid::Compressible {
            check(p.m_fp > 0.0, "M_fp", p.m_fp, "> 0 kg with the compressible fluid (the floating piston is a body)")?;
            check(p.beta > 0.0, "beta", p.beta, "> 0 Pa")?;
            check(p.v_1 > 0.0, "V_1", p.v_1, "> 0 m3")?;
            check(p.v_2 > 0.0, "V_2", p.v_2, "> 0 m3")?;
            check(p.dp_laminar > 0.0, "dp_laminar", p.dp_laminar, "> 0 Pa")?;
        }
        Ok(())
    }
}

/// The state left the model's domain (a trial step may do so; the integrator retries smaller).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DomainError {
    /// Gas volume V3 ≤ 0 (eq. 2.31): the gas column is compressed away.
    GasVolume { v_gas: f64 },
    /// A hydraulic chamber volume ≤ 0 (compressible model): `chamber` is 1 or 2.
    ChamberVolume { chamber: u8, volume: f64 },
    /// A non-finite input, state or derivative.
    NonFinite,
}

impl fmt::Display for DomainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            DomainError::GasVolume { v_gas } => write!(
                f,
                "gas volume V_gas = {v_gas:e} m3 is not positive: the strut has compressed its gas column away (outside the gas spring's domain)"
            ),
            DomainError::ChamberVolume { chamber, volume } => write!(
                f,
                "volume of hydraulic chamber {} = {volume:e} m3 is not positive (outside the compressible model's domain)",
                if chamber == 1 { "I" } else { "II" }
            ),
            DomainError::NonFinite => f.write_str("the strut state or its derivative is not finite"),
        }
    }
}

impl std::error::Error for DomainError {}

/// Everything the FMUs report about a strut at one instant.
///
/// `f = f_spring + f_damping + f_friction + f_bumpstop + f_inertia` and `f = f_static + f_dyn`.
/// Over `f64` (the default) the values; over [`Dual64`] each value with its time rate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StrutOutputs<S = f64> {
    /// Absolute gas pressure P3, Pa.
    pub p_gas: S,
    /// Absolute pressure of chamber I (main piston side), Pa.
    pub p_1: S,
    /// Absolute pressure of chamber II (floating piston side), Pa.
    pub p_2: S,
    /// Orifice volume flow, positive from chamber I to II, m³/s.
    pub q_orifice: S,
    /// Gas volume V3, m³.
    pub v_gas: S,
    /// Floating-piston travel relative to the cylinder from static, positive into the gas, m.
    pub z_fp: S,
    /// Total force on the main-piston mount (static + dynamic), N.
    pub f: S,
    /// Dynamic force f − F_static, N.
    pub f_dyn: S,
    /// Gas spring force A_p (P3 − P_at), N (includes the static load).
    pub f_spring: S,
    /// Orifice force A_p (p_1 − p_2), N.
    pub f_damping: S,
    /// Seal friction of the main piston plus that of the floating piston carried through the
    /// fluid (α F_cf), N.
    pub f_friction: S,
    /// Bump-stop force, N.
    pub f_bumpstop: S,
    /// Floating-piston inertia carried through the fluid (and, compressible, the fluid's own
    /// compliance between the two pistons), N.
    pub f_inertia: S,
    /// A hydraulic chamber's absolute pressure is below zero (note N21).
    pub cavitation: bool,
}

impl<S: Copy> StrutOutputs<S> {
    /// Every number mapped through `f` (the flag kept).
    pub fn map<T>(&self, f: impl Fn(S) -> T) -> StrutOutputs<T> {
        StrutOutputs {
            p_gas: f(self.p_gas),
            p_1: f(self.p_1),
            p_2: f(self.p_2),
            q_orifice: f(self.q_orifice),
            v_gas: f(self.v_gas),
            z_fp: f(self.z_fp),
            f: f(self.f),
            f_dyn: f(self.f_dyn),
            f_spring: f(self.f_spring),
            f_damping: f(self.f_damping),
            f_friction: f(self.f_friction),
            f_bumpstop: f(self.f_bumpstop),
            f_inertia: f(self.f_inertia),
            cavitation: self.cavitation,
        }
    }
}

impl StrutOutputs<Dual64> {
    /// The time rates of the outputs.
    pub fn rates(&self) -> StrutOutputs {
        self.map(|d| d.eps)
    }
}

/// Validity conditions of a strut design under its static load: legal, but the thesis model
/// then describes a strut other than the intended one (each also a design warning).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DesignFlags {
    /// The compression stop lies beyond the static gas column, A_p d_1 ≥ V3φ (eqs. 2.7, 2.18):
    /// the gas, not the stop, limits compression.
    pub stop_beyond_gas: bool,
    /// Precharge above the static gas pressure, P_g1 > P3φ (eq. 2.5): the real strut would rest
    /// on its rebound stop; the model follows eq. 2.7.
    pub precharge_above_static: bool,
    /// Compressible fluid: the compression stop lies beyond the static volume of chamber I,
    /// A_p d_1 ≥ V_1 (eq. 2.18; V_I = V_1 − A_p s, eqs. 2.43–2.46; N4): the chamber can empty
    /// (volume ≤ 0, outside the model's domain) before the stop engages. False for the
    /// incompressible fluid.
    pub chamber_1_can_empty: bool,
    /// Compressible fluid: the rebound stop lies beyond the static volume of chamber II,
    /// A_p d_2 ≥ V_2 (eq. 2.18; V_II = V_2 + A_fp z_fp with A_fp z_fp ≈ A_p s, eqs. 2.47–2.49;
    /// N4). False for the incompressible fluid.
    pub chamber_2_can_empty: bool,
}

/// A strut with validated parameters at its static state under a given static load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Strut {
    pub params: StrutParams,
    /// Static gas state (eqs. 2.5–2.10).
    pub stat: StaticGas,
    pub gas: GasSpring,
    pub orifice: Orifice,
    /// Floating-piston area A_fp = A_p/α, m².
    pub a_fp: f64,
    /// Velocity-squared damping coefficient C_v, N s²/m² (eq. 3.9).
    pub c_v: f64,
}

impl Strut {
    /// Validate `params` and build the strut at its static state under the static load
    /// `f_static` (N, compressive positive). Returns the strut and the design warnings (legal but
    /// suspicious designs, each naming its numbers).
    pub fn new(params: &StrutParams, f_static: f64) -> Result<(Strut, Vec<String>), ParamError> {
        params.validate()?;
        let p = *params;
        let a_fp = p.a_p / p.alpha;
        let p_3phi = f_static / p.a_p + p.p_at;
        if !(f_static.is_finite() && p_3phi > 0.0) {
            return Err(ParamError {
                name: "F_static",
                value: f_static,
                range: "finite, with F_static/A_p + P_at > 0 (positive static gas pressure, eq. 2.5)",
            });
        }
        let stat = StaticGas::new(p.a_p, a_fp, p.p_g1, p.v_g1, p.gamma, p.p_at, f_static);
        let gas = GasSpring { p_3phi: stat.p_3phi, v_3phi: stat.v_3phi, gamma: p.gamma, a_fp };
        let orifice = Orifice::new(p.n_orifices as u32, p.c_d, p.a_o, p.rho, p.dp_laminar);
        let c_v = orifice.damping_coefficient(p.a_p);
        let strut = Strut { params: p, stat, gas, orifice, a_fp, c_v };
        let warnings = strut.design_warnings();
        Ok((strut, warnings))
    }

    /// The design's validity conditions (legal but outside what the model represents well).
    pub fn design_flags(&self) -> DesignFlags {
        let p = &self.params;
        DesignFlags {
            stop_beyond_gas: p.a_p * p.d_1 >= self.stat.v_3phi,
            precharge_above_static: p.p_g1 > self.stat.p_3phi,
            chamber_1_can_empty: p.fluid == Fluid::Compressible && p.a_p * p.d_1 >= p.v_1,
            chamber_2_can_empty: p.fluid == Fluid::Compressible && p.a_p * p.d_2 >= p.v_2,
        }
    }

    fn design_warnings(&self) -> Vec<String> {
        let p = &self.params;
        let flags = self.design_flags();
        let mut w = Vec::new();
        let swept = p.a_p * p.d_1;
        if flags.stop_beyond_gas {
            w.push(format!(
                "compression stop beyond the static gas column: A_p*d_1 = {:.6e} m3 (d_1 = {} m) is not less than the static gas volume V3phi = {:.6e} m3 (compression of {:.6} m empties it); the gas, not the stop, limits compression",
                swept, p.d_1, self.stat.v_3phi, self.stat.v_3phi / p.a_p
            ));
        }
        if flags.precharge_above_static {
            w.push(format!(
                "precharge above the static pressure: P_g1 = {} Pa exceeds P3phi = {:.6e} Pa (static load {} N): the strut would rest on its rebound stop; the model follows eq. 2.7 (V3phi = {:.6e} m3 > V_g1 = {} m3, static deflection {:.6e} m)",
                p.p_g1, self.stat.p_3phi, self.stat.f_static, self.stat.v_3phi, p.v_g1, self.stat.z_s1
            ));
        }
        if flags.chamber_1_can_empty {
            w.push(format!(
                "chamber I can empty before the compression stop: A_p*d_1 = {:.6e} m3 >= V_1 = {} m3",
                p.a_p * p.d_1,
                p.v_1
            ));
        }
        if flags.chamber_2_can_empty {
            w.push(format!(
                "chamber II can empty before the rebound stop: A_p*d_2 = {:.6e} m3 >= V_2 = {} m3",
                p.a_p * p.d_2,
                p.v_2
            ));
        }
        w
    }

    /// Static load F_static, N.
    #[inline]
    pub fn f_static(&self) -> f64 {
        self.stat.f_static
    }

    /// Linearised static rate of the gas spring at the main piston, K = γ P3φ A_p²/V3φ, N/m
    /// (eqs. 2.14, 3.25; note N8).
    pub fn k_lin(&self) -> f64 {
        self.gas.static_rate(self.params.a_p)
    }

    /// Bump-stop force at compression `s`, N (eq. 2.18).
    #[inline]
    pub fn bump_stop<S: Scalar>(&self, s: S) -> S {
        bump_stop(self.params.k_s, self.params.d_1, self.params.d_2, s)
    }

    /// Main-piston seal friction at compression rate `v`, N (eq. 2.17).
    #[inline]
    pub fn friction_main<S: Scalar>(&self, v: S) -> S {
        seal_friction(self.params.f_f, self.params.dv_p, v)
    }

    /// Floating-piston seal friction at its relative velocity `v_fp`, N (eq. 2.17, N3).
    #[inline]
    pub fn friction_fp<S: Scalar>(&self, v_fp: S) -> S {
        seal_friction(self.params.f_cf, self.params.dv_p, v_fp)
    }

    /// Predicted time (s) until compression `s` and rate `v`, moving with rate `v` and
    /// acceleration `a`, reach the next kink of the strut's force law: the edges ±δv_p of the
    /// friction band (eq. 2.17) and the stop contacts d_1, −d_2 (eq. 2.18). Linear prediction,
    /// floored at a quarter of the band-crossing time (or 0.1 mm of travel) so that steps stay
    /// finite right at an edge; ∞ when nothing is ahead. For [`crate::solver::OdeSystem::step_limit`].
    #[inline]
    pub fn time_to_kink(&self, s: f64, v: f64, a: f64) -> f64 {
        use crate::solver::time_to_edge as ahead;
        let p = &self.params;
        let mut tau = f64::INFINITY;
        if p.f_f > 0.0 && a != 0.0 {
            let floor = 0.5 * p.dv_p / a.abs();
            tau = tau.min(ahead(v, a, p.dv_p, floor)).min(ahead(v, a, -p.dv_p, floor));
        }
        if p.k_s > 0.0 && v != 0.0 {
            let floor = 1e-4 / v.abs();
            tau = tau.min(ahead(s, v, p.d_1, floor)).min(ahead(s, v, -p.d_2, floor));
        }
        tau
    }

    // ---------------------------------------------------------------- incompressible fluid

    /// Effective floating-piston mass on the compression acceleration, α² M_fp, kg (eq. 2.38:
    /// the isolator's effective mass is M (1 + μ α²), note N7).
    #[inline]
    pub fn fp_effective_mass(&self) -> f64 {
        self.params.alpha * self.params.alpha * self.params.m_fp
    }

    /// Floating-piston inertia force at the main piston, α M_fp (α a − a_cyl), N
    /// (eqs. 2.27–2.29; weight neglected, N7).
    #[inline]
    pub fn fp_inertia<S: Scalar>(&self, a: S, a_cyl: S) -> S {
        let alpha = self.params.alpha;
        (a * alpha - a_cyl) * (alpha * self.params.m_fp)
    }

    /// Dynamic force (total − static) of the incompressible strut at compression `s` and rate
    /// `v`, without the floating-piston inertia ([`Strut::fp_inertia`]), N:
    /// A_p (P3(s) − P3φ) + C_v v|v| + F_c(v) + α F_cf(α v) + F_s(s) (eqs. 2.33–2.36, 3.9).
    #[inline]
    pub fn incompressible_force_dyn<S: Scalar>(&self, s: S, v: S) -> Result<S, DomainError> {
        let p = &self.params;
        let v_gas = S::from(self.stat.v_3phi) - s * p.a_p; // eqs. (2.31), (2.25): A_fp z_fp = A_p s
        if !(v_gas > 0.0) {
            let v_gas = v_gas.re();
            return Err(if v_gas.is_nan() { DomainError::NonFinite } else { DomainError::GasVolume { v_gas } });
        }
        let p_gas = self.gas.pressure(v_gas); // eq. (2.33)
        Ok((p_gas - self.stat.p_3phi) * p.a_p // gas spring about static (N1, eq. 3.19)
            + v * self.c_v * v.abs() // eq. (2.23), (3.8)
            + self.friction_main(v) // eq. (2.17)
            + self.friction_fp(v * p.alpha) * p.alpha // eq. (2.29): F_cf through chamber II
            + self.bump_stop(s)) // eq. (2.18)
    }

    /// All outputs of the incompressible strut at compression `s`, rate `v`, acceleration `a`
    /// and cylinder acceleration `a_cyl` (eqs. 2.19–2.36).
    ///
    /// Over dual numbers (each input with its time rate) every output carries its exact rate.
    pub fn incompressible<S: Scalar>(&self, s: S, v: S, a: S, a_cyl: S) -> Result<StrutOutputs<S>, DomainError> {
        if ![s, v, a, a_cyl].iter().all(|x| x.re().is_finite()) {
            return Err(DomainError::NonFinite);
        }
        let p = &self.params;
        let z_fp = s * p.alpha; // constraint (2.25)
        let v_gas = self.gas.volume(z_fp); // eq. (2.31)
        if !(v_gas > 0.0) {
            return Err(DomainError::GasVolume { v_gas: v_gas.re() });
        }
        let p_gas = self.gas.pressure(v_gas); // eq. (2.32)
        let v_fp = v * p.alpha;
        let f_cf = self.friction_fp(v_fp);
        let f_in_fp = self.fp_inertia(a, a_cyl);
        // Floating piston, eq. (2.26)/(2.29) with the weight neglected (N7).
        let p_2 = p_gas + (f_in_fp / p.alpha + f_cf) / self.a_fp;
        let q = v * p.a_p; // eq. (2.19): chamber I shrinks as the strut compresses
        let p_1 = p_2 + self.orifice.pressure_drop(q); // eq. (2.22), (2.23)
        let f_spring = (p_gas - p.p_at) * p.a_p;
        let f_damping = (p_1 - p_2) * p.a_p;
        let f_friction = self.friction_main(v) + f_cf * p.alpha;
        let f_bumpstop = self.bump_stop(s);
        let f_dyn = (p_gas - self.stat.p_3phi) * p.a_p + f_damping + f_friction + f_bumpstop + f_in_fp;
        Ok(StrutOutputs {
            p_gas,
            p_1,
            p_2,
            q_orifice: q,
            v_gas,
            z_fp,
            f: f_dyn + self.stat.f_static,
            f_dyn,
            f_spring,
            f_damping,
            f_friction,
            f_bumpstop,
            f_inertia: f_in_fp,
            cavitation: p_1 < 0.0 || p_2 < 0.0,
        })
    }

    // ---------------------------------------------------------------- compressible fluid

    /// Static internal state x = (z_fp, v_fp, p_1, p_2) of the compressible strut: both chambers
    /// at the static gas pressure (eqs. 2.1–2.5), floating piston at rest.
    pub fn compressible_static_state(&self) -> [f64; 4] {
        [0.0, 0.0, self.stat.p_3phi, self.stat.p_3phi]
    }

    /// Internal state of a compressible strut whose motion starts at compression `s` with rate
    /// `v`: the floating piston follows the main piston kinematically (z_fp = α s,
    /// v_fp = α v, as the constraint 2.25 would have it) and both chambers are at the gas
    /// pressure, the orifice flow not yet established (what a base-excited strut starting from
    /// rest sees at a velocity jump). The static state for s = v = 0.
    pub fn compressible_start_state(&self, s: f64, v: f64) -> Result<[f64; 4], DomainError> {
        let alpha = self.params.alpha;
        let v_gas = self.gas.volume(alpha * s);
        if !(v_gas > 0.0) {
            return Err(if v_gas.is_nan() { DomainError::NonFinite } else { DomainError::GasVolume { v_gas } });
        }
        let p = if s == 0.0 { self.stat.p_3phi } else { self.gas.pressure(v_gas) };
        Ok([alpha * s, alpha * v, p, p])
    }

    /// Time derivative `dx` of the compressible strut's internal state x = (z_fp, v_fp, p_1, p_2)
    /// (m, m/s, Pa, Pa) at compression `s`, rate `v` and cylinder acceleration `a_cyl`:
    ///
    /// - floating piston (eq. 2.40, weight neglected as in N7):
    ///   M_fp (v̇_fp − a_cyl) = A_fp (p_2 − P3) − F_cf(v_fp), P3 from eq. 2.41;
    /// - chamber I (eqs. 2.43–2.46 with N6's mass balance): ṗ_1 = β/V_I (A_p v − Q ρ_up/ρ_1),
    ///   V_I = V_1 − A_p s;
    /// - chamber II (eqs. 2.47–2.49 with N6): ṗ_2 = β/V_II (Q ρ_up/ρ_2 − A_fp v_fp),
    ///   V_II = V_2 + A_fp z_fp;
    ///
    /// where Q = Q(p_1 − p_2) is the orifice volume flow at upstream density (eq. 2.42 with the
    /// laminar region of N5) and ρ ∝ exp(p/β).
    #[inline]
    pub fn compressible_rates(
        &self,
        s: f64,
        v: f64,
        a_cyl: f64,
        x: &[f64; 4],
        dx: &mut [f64; 4],
    ) -> Result<(), DomainError> {
        let p = &self.params;
        let [z_fp, v_fp, p_1, p_2] = *x;
        let v_gas = self.gas.volume(z_fp); // eq. (2.41)
        if !(v_gas > 0.0) {
            return Err(if v_gas.is_nan() { DomainError::NonFinite } else { DomainError::GasVolume { v_gas } });
        }
        let v_i = p.v_1 - p.a_p * s;
        if !(v_i > 0.0) {
            return Err(if v_i.is_nan() {
                DomainError::NonFinite
            } else {
                DomainError::ChamberVolume { chamber: 1, volume: v_i }
            });
        }
        let v_ii = p.v_2 + self.a_fp * z_fp;
        if !(v_ii > 0.0) {
            return Err(DomainError::ChamberVolume { chamber: 2, volume: v_ii });
        }
        let p_gas = self.gas.pressure(v_gas);
        dx[0] = v_fp;
        dx[1] = (self.a_fp * (p_2 - p_gas) - self.friction_fp(v_fp)) / p.m_fp + a_cyl; // eq. (2.40)
        let dp = p_1 - p_2;
        let q = self.orifice.flow(dp); // eq. (2.42), N5
                                       // N6: the downstream chamber receives the upstream mass, Q·ρ_up/ρ_down.
        let r = (-dp.abs() / p.beta).exp(); // ρ_down/ρ_up ≤ 1
        let (q_out_1, q_in_2) = if dp >= 0.0 { (q, q / r) } else { (q / r, q) };
        dx[2] = p.beta / v_i * (p.a_p * v - q_out_1); // eq. (2.46), N6
        dx[3] = p.beta / v_ii * (q_in_2 - self.a_fp * v_fp); // eq. (2.49), N6
        Ok(())
    }

    /// Largest step (s) with which classical RK4 stays stable on the compressible strut: its
    /// fastest mode is the pressure equalisation through the laminar orifice,
    /// λ = −β G (1/V_1 + 1/V_2) with G = dQ/dΔp below Δp_t, and RK4's real stability interval
    /// is |h λ| ≤ 2.785. (The floating piston's oscillation, ω² = β A_fp²/(V_2 M_fp), allows
    /// larger steps.)
    pub fn rk4_stability_limit(&self) -> f64 {
        let p = &self.params;
        let g = self.orifice.flow_slope(0.0);
        let lam = p.beta * g * (1.0 / p.v_1 + 1.0 / p.v_2);
        let omega = (p.beta * self.a_fp * self.a_fp / (p.v_2 * p.m_fp)).sqrt();
        (2.785 / lam).min(2.828 / omega)
    }

    /// Error scales of the floating piston's travel (m) and velocity (m/s) consistent with a
    /// pressure scale P3φ through the piston-on-oil oscillator (stiffness K_f = β A_fp²/V_2,
    /// mass M_fp): A_fp P3φ/K_f and A_fp P3φ/sqrt(K_f M_fp) (see docs/integrators.md).
    pub fn fp_error_scales(&self) -> (f64, f64) {
        let p = &self.params;
        let k_f = p.beta * self.a_fp * self.a_fp / p.v_2;
        let f = self.a_fp * self.stat.p_3phi;
        (f / k_f, f / (k_f * p.m_fp).sqrt())
    }

    /// Partial derivatives of [`Strut::compressible_rates`] (cylinder acceleration 0): `dx[i][j]`
    /// = ∂ẋ_i/∂x_j for x = (z_fp, v_fp, p_1, p_2), and `ds[i]`, `dv[i]` = ∂ẋ_i/∂s, ∂ẋ_i/∂v.
    /// For the Rosenbrock method's Jacobian (six evaluations fewer per step than differences).
    #[allow(clippy::type_complexity)]
    pub fn compressible_partials(
        &self,
        s: f64,
        v: f64,
        x: &[f64; 4],
    ) -> Result<([[f64; 4]; 4], [f64; 4], [f64; 4]), DomainError> {
        let p = &self.params;
        let [z_fp, v_fp, p_1, p_2] = *x;
        let mut rates = [0.0; 4];
        self.compressible_rates(s, v, 0.0, x, &mut rates)?;
        let v_gas = self.gas.volume(z_fp);
        let p_gas = self.gas.pressure(v_gas);
        let v_i = p.v_1 - p.a_p * s;
        let v_ii = p.v_2 + self.a_fp * z_fp;
        let mut dx = [[0.0; 4]; 4];
        let (mut ds, mut dv) = ([0.0; 4], [0.0; 4]);
        // ż_fp = v_fp
        dx[0][1] = 1.0;
        // v̇_fp = (A_fp (p_2 − P3(z_fp)) − F_cf(v_fp))/M_fp, dP3/dz_fp = γ P3 A_fp/V3
        let fcf_slope = if p.f_cf > 0.0 && v_fp.abs() < p.dv_p { p.f_cf / p.dv_p } else { 0.0 };
        dx[1][0] = -self.a_fp * p.gamma * p_gas * self.a_fp / v_gas / p.m_fp;
        dx[1][1] = -fcf_slope / p.m_fp;
        dx[1][3] = self.a_fp / p.m_fp;
        // Orifice terms: q_1 leaves chamber I, q_2 enters chamber II (N6).
        let dp = p_1 - p_2;
        let q = self.orifice.flow(dp);
        let g = self.orifice.flow_slope(dp);
        let inv_r = (dp.abs() / p.beta).exp(); // ρ_up/ρ_down ≥ 1
        let (dq1, dq2) = if dp >= 0.0 { (g, (g + q / p.beta) * inv_r) } else { ((g - q / p.beta) * inv_r, g) };
        // ṗ_1 = β/V_I (A_p v − q_1), V_I = V_1 − A_p s
        dx[2][2] = -p.beta / v_i * dq1;
        dx[2][3] = p.beta / v_i * dq1;
        ds[2] = rates[2] * p.a_p / v_i;
        dv[2] = p.beta / v_i * p.a_p;
        // ṗ_2 = β/V_II (q_2 − A_fp v_fp), V_II = V_2 + A_fp z_fp
        dx[3][0] = -rates[3] * self.a_fp / v_ii;
        dx[3][1] = -p.beta / v_ii * self.a_fp;
        dx[3][2] = p.beta / v_ii * dq2;
        dx[3][3] = -p.beta / v_ii * dq2;
        Ok((dx, ds, dv))
    }

    /// Dynamic force (total − static) of the compressible strut on the main-piston mount, N:
    /// A_p (p_1 − P3φ) + F_c(v) + F_s(s) (eq. 2.40, first equation; N1).
    #[inline]
    pub fn compressible_force_dyn<S: Scalar>(&self, s: S, v: S, p_1: S) -> S {
        (p_1 - self.stat.p_3phi) * self.params.a_p + self.friction_main(v) + self.bump_stop(s)
    }

    /// All outputs of the compressible strut at compression `s`, rate `v` and internal state `x`.
    ///
    /// Over dual numbers (inputs and state with their time rates) every output carries its rate.
    pub fn compressible<S: Scalar>(&self, s: S, v: S, x: &[S; 4]) -> Result<StrutOutputs<S>, DomainError> {
        if !(s.re().is_finite() && v.re().is_finite() && x.iter().all(|c| c.re().is_finite())) {
            return Err(DomainError::NonFinite);
        }
        let p = &self.params;
        let [z_fp, v_fp, p_1, p_2] = *x;
        let v_gas = self.gas.volume(z_fp);
        if !(v_gas > 0.0) {
            return Err(DomainError::GasVolume { v_gas: v_gas.re() });
        }
        let p_gas = self.gas.pressure(v_gas);
        let f_spring = (p_gas - p.p_at) * p.a_p;
        let f_damping = (p_1 - p_2) * p.a_p;
        let f_cf = self.friction_fp(v_fp) * p.alpha;
        let f_friction = self.friction_main(v) + f_cf;
        let f_bumpstop = self.bump_stop(s);
        let f_inertia = (p_2 - p_gas) * p.a_p - f_cf;
        let f_dyn = self.compressible_force_dyn(s, v, p_1);
        Ok(StrutOutputs {
            p_gas,
            p_1,
            p_2,
            q_orifice: self.orifice.flow(p_1 - p_2),
            v_gas,
            z_fp,
            f: f_dyn + self.stat.f_static,
            f_dyn,
            f_spring,
            f_damping,
            f_friction,
            f_bumpstop,
            f_inertia,
            cavitation: p_1 < 0.0 || p_2 < 0.0,
        })
    }

    /// Mass of oil in both chambers relative to ρ(P3φ)·(V_1 + V_2) (m³ at static density):
    /// conserved exactly by [`Strut::compressible_rates`] (N6).
    pub fn oil_mass_volume(&self, s: f64, x: &[f64; 4]) -> f64 {
        let p = &self.params;
        let rel = |pr: f64| ((pr - self.stat.p_3phi) / p.beta).exp();
        (p.v_1 - p.a_p * s) * rel(x[2]) + (p.v_2 + self.a_fp * x[0]) * rel(x[3])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> Strut {
        Strut::new(&StrutParams::default(), 500.0 * G).unwrap().0
    }

    #[test]
    fn default_design_has_no_warning_and_table_2_1_constants() {
        let (s, w) = Strut::new(&StrutParams::default(), 4905.0).unwrap();
        assert!(w.is_empty(), "{w:?}");
        assert!((s.stat.p_3phi - 918_800.0).abs() < 1e-6);
        assert!((s.c_v - 8372.09).abs() < 0.01);
        assert!((s.k_lin() - 31_330.9).abs() < 0.1);
        // Static natural frequency of the comparator: sqrt(K_lin/M)/(2π) = 1.26 Hz (N8).
        let f_n = (s.k_lin() / 500.0).sqrt() / (2.0 * std::f64::consts::PI);
        assert!((f_n - 1.26).abs() < 0.005, "f_n = {f_n}");
        assert!(((s.k_lin() / 500.0).sqrt() - 7.9159).abs() < 1e-4);
    }

    #[test]
    fn invalid_parameters_are_named_with_value_and_range() {
        type Case = (fn(&mut StrutParams), &'static str);
        let cases: Vec<Case> = vec![
            (|p| p.a_p = 0.0, "A_p"),
            (|p| p.m_fp = -1.0, "M_fp"),
            (|p| p.gamma = 0.9, "gamma"),
            (|p| p.n_orifices = 0, "n_orifices"),
            (|p| p.c_d = 1.2, "C_d"),
            (|p| p.c_d = 0.0, "C_d"),
            (|p| p.d_1 = -0.01, "d_1"),
            (|p| p.f_f = -1.0, "F_f"),
            (|p| p.p_at = 0.0, "P_at"),
            (|p| p.v_g1 = f64::NAN, "V_g1"),
            (|p| p.rho = f64::INFINITY, "rho"),
            (
                |p| {
                    p.fluid = Fluid::Compressible;
                    p.m_fp = 0.0
                },
                "M_fp",
            ),
            (
                |p| {
                    p.fluid = Fluid::Compressible;
                    p.v_2 = -1e-3
                },
                "V_2",
            ),
        ];
        for (set, name) in cases {
            let mut p = StrutParams::default();
            set(&mut p);
            let e = Strut::new(&p, 4905.0).unwrap_err();
            assert_eq!(e.name, name);
            let msg = e.message("strut.");
            assert!(msg.contains(&format!("strut.{name} = ")) && msg.contains("valid range"), "{msg}");
        }
        // M_fp = 0 is legal for the incompressible fluid.
        let p = StrutParams { m_fp: 0.0, ..Default::default() };
        assert!(Strut::new(&p, 4905.0).is_ok());
        let e = Strut::new(&StrutParams::default(), -1e4).unwrap_err();
        assert_eq!(e.name, "F_static");
    }

    #[test]
    fn suspicious_designs_warn_with_numbers() {
        // Precharge 200 % (Ch. 5 study): P_g1 = 1.8 MPa > P3φ = 0.9188 MPa.
        let p = StrutParams { p_g1: 1.8e6, ..Default::default() };
        let (s, w) = Strut::new(&p, 4905.0).unwrap();
        assert_eq!(w.len(), 1);
        assert!(w[0].contains("precharge") && w[0].contains("1800000") && w[0].contains("9.188"), "{}", w[0]);
        assert!(s.stat.z_s1 < 0.0 && s.stat.v_3phi > p.v_g1);
        // Stop beyond the gas column: d_1 = 0.3 m sweeps 1.8 l > V3φ = 1.478 l.
        let p = StrutParams { d_1: 0.3, ..Default::default() };
        let w = Strut::new(&p, 4905.0).unwrap().1;
        assert_eq!(w.len(), 1);
        assert!(w[0].contains("compression stop") && w[0].contains("1.8") && w[0].contains("1.478"), "{}", w[0]);
    }

    #[test]
    fn design_flags_follow_their_conditions() {
        // P3φ = F_static/A_p + P_at = 4905/0.006 + 101300 = 918800 Pa (eq. 2.5).
        let flags = |p: StrutParams| Strut::new(&p, 4905.0).unwrap().0.design_flags();
        assert_eq!(flags(StrutParams::default()), DesignFlags::default());
        let at = |p_g1| flags(StrutParams { p_g1, ..Default::default() }).precharge_above_static;
        assert!(at(918_801.0) && !at(918_800.0));
        // The stop's edge: A_p d_1 = V3φ of the default design (d_1 does not change V3φ).
        let s = table();
        let d_edge = s.stat.v_3phi / 0.006;
        let stop = |d_1| flags(StrutParams { d_1, ..Default::default() }).stop_beyond_gas;
        assert!(stop(d_edge * (1.0 + 1e-9)) && !stop(d_edge * (1.0 - 1e-9)));
    }

    #[test]
    fn incompressible_static_point_is_force_free_and_consistent() {
        let s = table();
        let o = s.incompressible(0.0f64, 0.0, 0.0, 0.0).unwrap();
        assert_eq!(o.f_dyn, 0.0);
        assert_eq!(o.f, 4905.0);
        assert_eq!(o.p_gas, 918_800.0);
        assert_eq!((o.p_1, o.p_2), (918_800.0, 918_800.0));
        assert!((o.f_spring - 4905.0).abs() < 1e-9);
        assert_eq!(s.incompressible_force_dyn(0.0, 0.0).unwrap(), 0.0);
    }

    #[test]
    fn incompressible_force_components() {
        let s = table();
        let (x, v, a) = (0.02, 0.3, 4.0);
        let o = s.incompressible(x, v, a, 1.0).unwrap();
        // Gas: P3 = P3φ (V3φ/(V3φ − A_p x))^1.4.
        let v_gas = s.stat.v_3phi - 0.006 * x;
        let p3 = 918_800.0 * (s.stat.v_3phi / v_gas).powf(1.4);
        assert!((o.p_gas - p3).abs() < 1e-6 && (o.v_gas - v_gas).abs() < 1e-18);
        // Orifice: C_v v² = 8372.09 · 0.09 = 753.49 N.
        assert!((o.f_damping - 8372.09 * 0.09).abs() < 1e-3);
        assert!((o.q_orifice - 0.0018).abs() < 1e-15);
        assert_eq!(o.f_friction, 50.0);
        assert_eq!(o.f_bumpstop, 0.0);
        // Floating piston (α = 1, M_fp = 1): inertia α M_fp (α a − a_cyl) = 3 N.
        assert!((o.f_inertia - 3.0).abs() < 1e-12);
        let sum = o.f_spring + o.f_damping + o.f_friction + o.f_bumpstop + o.f_inertia;
        assert!((o.f - sum).abs() < 1e-8, "{} vs {}", o.f, sum);
        assert!((o.f_dyn - s.incompressible_force_dyn(x, v).unwrap() - o.f_inertia).abs() < 1e-8);
        assert!((o.f - o.f_static_check()).abs() < 1e-8);
        assert!(!o.cavitation);
    }

    impl StrutOutputs {
        fn f_static_check(&self) -> f64 {
            // F = A_p (p_1 − P_at) + F_c + F_s  (eq. 2.15 with absolute pressure).
            0.006 * (self.p_1 - 101_300.0) + 50.0 + self.f_bumpstop
        }
    }

    #[test]
    fn cavitation_flag_when_chamber_pressure_negative() {
        let s = table();
        // Rebound at 3.5 m/s: orifice drop C_v v²/A_p ≈ 17 MPa ≫ 0.92 MPa → p_1 < 0.
        let o = s.incompressible(0.0, -3.5, 0.0, 0.0).unwrap();
        assert!(o.p_1 < 0.0 && o.cavitation, "p_1 = {}", o.p_1);
        let o = s.incompressible(0.0, -0.5, 0.0, 0.0).unwrap();
        assert!(o.p_1 > 0.0 && !o.cavitation);
        let mut p = StrutParams { fluid: Fluid::Compressible, ..Default::default() };
        p.beta = 1.374e9;
        let c = Strut::new(&p, 4905.0).unwrap().0;
        let o = c.compressible(0.0, 0.0, &[0.0, 0.0, -1.0e5, 9e5]).unwrap();
        assert!(o.cavitation);
        let o = c.compressible(0.0, 0.0, &[0.0, 0.0, 1.0e5, 9e5]).unwrap();
        assert!(!o.cavitation);
    }

    #[test]
    fn gas_domain_errors() {
        let s = table();
        let full = s.stat.v_3phi / 0.006;
        assert!(matches!(s.incompressible_force_dyn(full + 1e-6, 0.0), Err(DomainError::GasVolume { .. })));
        assert!(matches!(s.incompressible(full, 0.0, 0.0, 0.0), Err(DomainError::GasVolume { .. })));
        assert!(matches!(s.incompressible(f64::NAN, 0.0, 0.0, 0.0), Err(DomainError::NonFinite)));
        let msg = DomainError::GasVolume { v_gas: -1e-6 }.to_string();
        assert!(msg.contains("gas volume") && msg.contains("-1e-6"), "{msg}");
    }

    #[test]
    fn compressible_rest_is_stationary_and_mass_is_conserved() {
        let p = StrutParams { fluid: Fluid::Compressible, ..Default::default() };
        let s = Strut::new(&p, 4905.0).unwrap().0;
        let x0 = s.compressible_static_state();
        let mut dx = [1.0; 4];
        s.compressible_rates(0.0, 0.0, 0.0, &x0, &mut dx).unwrap();
        assert_eq!(dx, [0.0; 4]);
        assert_eq!(s.compressible_force_dyn(0.0, 0.0, x0[2]), 0.0);
        // d/dt of the oil mass vanishes for any state and motion (N6).
        for &(xs, v, x) in &[
            (0.01, 0.3, [0.008, 0.25, 1.3e6, 1.1e6]),
            (-0.02, -0.4, [-0.015, -0.3, 0.4e6, 0.9e6]),
            (0.0, 0.01, [0.0, 0.0, 918_805.0, 918_800.0]),
        ] {
            s.compressible_rates(xs, v, 0.3, &x, &mut dx).unwrap();
            let h = 1e-7;
            let x2 = [x[0] + h * dx[0], x[1], x[2] + h * dx[2], x[3] + h * dx[3]];
            let x1 = [x[0] - h * dx[0], x[1], x[2] - h * dx[2], x[3] - h * dx[3]];
            let dm = (s.oil_mass_volume(xs + h * v, &x2) - s.oil_mass_volume(xs - h * v, &x1)) / (2.0 * h);
            // Compare with the flow scale A_p v.
            assert!(dm.abs() < 1e-9 * (0.006 * v).abs(), "dm/dt = {dm}");
        }
    }

    #[test]
    fn compressible_partials_match_differences() {
        let p = StrutParams { fluid: Fluid::Compressible, f_cf: 20.0, ..Default::default() };
        let st = Strut::new(&p, 4905.0).unwrap().0;
        for &(s, v, x) in &[
            (0.01, 0.3, [0.008, 0.25, 1.3e6, 1.1e6]),
            (-0.02, -0.4, [-0.015, -0.3, 0.4e6, 0.9e6]),
            (0.0, 0.01, [0.0, 0.0005, 918_804.0, 918_800.0]), // laminar, in the friction band
        ] {
            let (dx, ds, dv) = st.compressible_partials(s, v, &x).unwrap();
            let f = |s: f64, v: f64, x: &[f64; 4]| {
                let mut d = [0.0; 4];
                st.compressible_rates(s, v, 0.0, x, &mut d).unwrap();
                d
            };
            let h = [1e-9, 1e-9, 1e-4, 1e-4];
            for j in 0..4 {
                let (mut xp, mut xm) = (x, x);
                xp[j] += h[j];
                xm[j] -= h[j];
                let (fp, fm) = (f(s, v, &xp), f(s, v, &xm));
                for i in 0..4 {
                    let fd = (fp[i] - fm[i]) / (2.0 * h[j]);
                    assert!((fd - dx[i][j]).abs() <= 1e-5 * fd.abs().max(1.0), "∂{i}/∂{j}: {} vs {fd}", dx[i][j]);
                }
            }
            for (k, (hs, hv)) in [(1e-9, 0.0), (0.0, 1e-9)].into_iter().enumerate() {
                let (fp, fm) = (f(s + hs, v + hv, &x), f(s - hs, v - hv, &x));
                for i in 0..4 {
                    let fd = (fp[i] - fm[i]) / (2.0 * (hs + hv));
                    let an = if k == 0 { ds[i] } else { dv[i] };
                    assert!((fd - an).abs() <= 1e-5 * fd.abs().max(1.0), "∂{i}/∂(s,v)[{k}]: {an} vs {fd}");
                }
            }
        }
    }

    #[test]
    fn rk4_stability_limit_of_the_laminar_orifice() {
        let p = StrutParams { fluid: Fluid::Compressible, ..Default::default() };
        let s = Strut::new(&p, 4905.0).unwrap().0;
        // G = K_o/sqrt(10 Pa) = 1.606e-6 m³/(s Pa); λ = 1.374e9·G·(2/1.2e-3) = 3.68e6 /s.
        let g = 4.0 * 0.8 * 3.17e-5 * (2.0f64 / 797.68).sqrt() / 10f64.sqrt();
        let lam = 1.374e9 * g * 2.0 / 1.2e-3;
        assert!((s.rk4_stability_limit() - 2.785 / lam).abs() < 1e-12, "{}", s.rk4_stability_limit());
        assert!((s.rk4_stability_limit() - 7.57e-7).abs() < 1e-8);
    }

    #[test]
    fn compressible_outputs_decompose_force() {
        let p = StrutParams { fluid: Fluid::Compressible, f_cf: 20.0, ..Default::default() };
        let s = Strut::new(&p, 4905.0).unwrap().0;
        let x = [0.01f64, 0.2, 1.2e6, 1.1e6];
        let o = s.compressible(0.012, 0.25, &x).unwrap();
        let sum = o.f_spring + o.f_damping + o.f_friction + o.f_bumpstop + o.f_inertia;
        assert!((o.f - sum).abs() < 1e-8);
        assert!((o.f - (0.006 * (1.2e6 - 101_300.0) + 50.0)).abs() < 1e-8);
        assert!((o.f_friction - 70.0).abs() < 1e-12);
        assert!((o.q_orifice - s.orifice.flow(1e5)).abs() < 1e-18);
        assert_eq!(o.z_fp, 0.01);
    }
}
