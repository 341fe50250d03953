//! The base-excited single-DOF isolator of Fig. 2.5b: a mass M on one strut whose cylinder
//! rides on a base with prescribed motion z_o(t). Upward positive from static equilibrium
//! (N1); strut compression s = z_o − z_p; the strut force pushes the mass up.
//!
//! Variants:
//! - hydropneumatic, incompressible fluid: state (z_p, v_p);
//!   (M + α² M_fp) z̈_p = F_0(s, ṡ) + α M_fp (α − 1) z̈_o (eqs. 2.36–2.38 with N7);
//! - hydropneumatic, compressible fluid: state (z_p, v_p, z_fp, u_fp, p_1, p_2);
//!   M z̈_p = A_p (p_1 − P3φ) + F_c + F_s, the strut's internal ODE (eqs. 2.40–2.49, N6).
//!   z_fp is the floating piston's travel relative to the cylinder (into the gas, i.e. down),
//!   u_fp its *absolute* velocity in the same downward sense: ż_fp = u_fp + ż_o. In these
//!   coordinates the piston's momentum stays continuous when the base velocity jumps (the
//!   harmonic excitation starts from rest with a velocity jump, whose impulse a finite z̈_o
//!   acting in relative coordinates would miss);
//! - linear comparator: state (z_p, v_p); M z̈_p = K_lin s + C_v ṡ|ṡ| + F_c + F_s (eq. 3.26, N8).

use super::comparator::LinearComparator;
use super::excitation::{BaseMotion, BaseState};
use super::scalar::{Dual64, Scalar};
use super::strut::{DomainError, Fluid, ParamError, Strut, StrutOutputs, StrutParams, G};
use crate::solver::OdeSystem;
use std::cell::Cell;

/// The isolator's spring (`spring` of the FMU).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spring {
    Hydropneumatic,
    /// The Ch. 3.5 comparator.
    Linear,
}

/// Error magnitudes: the mass coordinates are judged by the strut's relative motion (the
/// friction band and the orifice law act at small relative velocity), with floors of 1 cm and
/// 5 cm/s (1 cm at about 1 Hz; see docs/integrators.md).
const Z_SCALE: f64 = 0.01;
const V_SCALE: f64 = 0.05;

#[inline]
fn relative_magnitudes(b: &BaseState, z_p: f64, v_p: f64) -> (f64, f64) {
    (Z_SCALE + (b.z - z_p).abs(), V_SCALE + (b.v - v_p).abs())
}

/// Isolator parameters and the strut at its static state under M g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isolator {
    /// Isolated mass M, kg.
    pub m: f64,
    pub strut: Strut,
    pub spring: Spring,
    pub comparator: LinearComparator,
    /// 1/(M + α² M_fp) (hydropneumatic) or 1/M (linear), 1/kg.
    inv_m_eff: f64,
}

/// Outputs of the isolator at one instant (over [`Dual64`]: each with its time rate).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct IsolatorOutputs<S = f64> {
    /// Mass displacement, velocity and acceleration, upward from static (m, m/s, m/s²).
    pub z_p: S,
    pub v_p: S,
    pub a_p: S,
    /// Base motion applied.
    pub base: BaseState<S>,
    /// Strut compression and rate (m, m/s).
    pub s: S,
    pub v: S,
    pub strut: StrutOutputs<S>,
}

impl IsolatorOutputs<Dual64> {
    /// The time rates of the outputs.
    pub fn rates(&self) -> IsolatorOutputs {
        let r = |d: Dual64| d.eps;
        IsolatorOutputs {
            z_p: r(self.z_p),
            v_p: r(self.v_p),
            a_p: r(self.a_p),
            base: BaseState { z: r(self.base.z), v: r(self.base.v), a: r(self.base.a) },
            s: r(self.s),
            v: r(self.v),
            strut: self.strut.rates(),
        }
    }
}

impl Isolator {
    /// Validate and build; the static load is M g. Returns the design warnings of the strut.
    pub fn new(m: f64, params: &StrutParams, spring: Spring) -> Result<(Self, Vec<String>), ParamError> {
        if !(m > 0.0 && m.is_finite()) {
            return Err(ParamError { name: "M", value: m, range: "> 0 kg" });
        }
        let (strut, warnings) = Strut::new(params, m * G)?;
        let m_eff = if spring == Spring::Linear { m } else { m + strut.fp_effective_mass() };
        Ok((Isolator { m, strut, spring, comparator: LinearComparator::new(&strut), inv_m_eff: 1.0 / m_eff }, warnings))
    }

    /// True when the state is the 6-component compressible one.
    pub fn is_compressible(&self) -> bool {
        self.spring == Spring::Hydropneumatic && self.strut.params.fluid == Fluid::Compressible
    }

    /// Static equilibrium of the compressible variant (z_p, v_p, z_fp, u_fp, p_1, p_2).
    pub fn rest_state_compressible(&self) -> [f64; 6] {
        let x = self.strut.compressible_static_state();
        [0.0, 0.0, x[0], x[1], x[2], x[3]]
    }

    /// Mass acceleration of the 1-DOF variants (incompressible, linear), m/s².
    #[inline]
    pub fn accel_1dof<S: Scalar>(&self, y: &[S; 2], b: &BaseState<S>) -> Result<S, DomainError> {
        let s = b.z - y[0];
        let v = b.v - y[1];
        match self.spring {
            Spring::Linear => Ok(self.comparator.force_dyn(&self.strut, s, v) * self.inv_m_eff), // eq. (3.26)
            Spring::Hydropneumatic => {
                let st = &self.strut;
                let alpha = st.params.alpha;
                let f0 = st.incompressible_force_dyn(s, v)?;
                // eq. (2.38) with N7: effective mass M(1 + μα²), base-inertia term of 2.37.
                Ok((f0 + b.a * (alpha * st.params.m_fp * (alpha - 1.0))) * self.inv_m_eff)
            }
        }
    }

    /// Outputs of the 1-DOF variants (over dual numbers: with their rates, `y` and `b` carrying
    /// theirs).
    pub fn outputs_1dof<S: Scalar>(&self, y: &[S; 2], b: &BaseState<S>) -> Result<IsolatorOutputs<S>, DomainError> {
        let a_p = self.accel_1dof(y, b)?;
        let (s, v) = (b.z - y[0], b.v - y[1]);
        let strut = match self.spring {
            Spring::Linear => self.comparator.outputs(&self.strut, s, v),
            Spring::Hydropneumatic => self.strut.incompressible(s, v, b.a - a_p, b.a)?,
        };
        Ok(IsolatorOutputs { z_p: y[0], v_p: y[1], a_p, base: *b, s, v, strut })
    }

    /// Outputs of the compressible variant (over dual numbers: with their rates).
    pub fn outputs_compressible<S: Scalar>(
        &self,
        y: &[S; 6],
        b: &BaseState<S>,
    ) -> Result<IsolatorOutputs<S>, DomainError> {
        let (s, v) = (b.z - y[0], b.v - y[1]);
        let x = [y[2], y[3] + b.v, y[4], y[5]];
        let strut = self.strut.compressible(s, v, &x)?;
        Ok(IsolatorOutputs { z_p: y[0], v_p: y[1], a_p: strut.f_dyn / self.m, base: *b, s, v, strut })
    }
}

/// The base motion with its last evaluation remembered: several stages of a step, the error
/// magnitudes and the next step's first stage share a time.
struct MemoBase<'a, B: BaseMotion> {
    base: &'a B,
    last: Cell<(f64, BaseState)>,
}

impl<'a, B: BaseMotion> MemoBase<'a, B> {
    fn new(base: &'a B) -> Self {
        MemoBase { base, last: Cell::new((f64::NAN, BaseState::default())) }
    }
    #[inline]
    fn at(&self, t: f64) -> BaseState {
        let (tl, bl) = self.last.get();
        if tl == t {
            return bl;
        }
        let b = self.base.at(t);
        self.last.set((t, b));
        b
    }
}

/// The incompressible or linear-spring isolator as an ODE in (z_p, v_p).
pub struct Isolator1Dof<'a, B: BaseMotion> {
    pub iso: &'a Isolator,
    base: MemoBase<'a, B>,
}

impl<'a, B: BaseMotion> Isolator1Dof<'a, B> {
    pub fn new(iso: &'a Isolator, base: &'a B) -> Self {
        Isolator1Dof { iso, base: MemoBase::new(base) }
    }
}

impl<B: BaseMotion> OdeSystem<2> for Isolator1Dof<'_, B> {
    type Error = DomainError;
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), DomainError> {
        let b = self.base.at(t);
        dy[0] = y[1];
        dy[1] = self.iso.accel_1dof(y, &b)?;
        if !dy[1].is_finite() {
            return Err(DomainError::NonFinite);
        }
        Ok(())
    }
    fn scales(&self) -> [f64; 2] {
        [Z_SCALE, V_SCALE]
    }
    #[inline]
    fn error_magnitudes(&self, t: f64, y: &[f64; 2], m: &mut [f64; 2]) {
        (m[0], m[1]) = relative_magnitudes(&self.base.at(t), y[0], y[1]);
    }
    #[inline]
    fn step_limit(&self, t: f64, y: &[f64; 2], dy: &[f64; 2]) -> f64 {
        let b = self.base.at(t);
        self.iso.strut.time_to_kink(b.z - y[0], b.v - y[1], b.a - dy[1])
    }
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.base.base.next_breakpoint(t)
    }
}

/// The compressible-fluid isolator as an ODE in (z_p, v_p, z_fp, v_fp, p_1, p_2).
pub struct IsolatorCompressible<'a, B: BaseMotion> {
    pub iso: &'a Isolator,
    base: MemoBase<'a, B>,
}

impl<'a, B: BaseMotion> IsolatorCompressible<'a, B> {
    pub fn new(iso: &'a Isolator, base: &'a B) -> Self {
        IsolatorCompressible { iso, base: MemoBase::new(base) }
    }
}

impl<B: BaseMotion> OdeSystem<6> for IsolatorCompressible<'_, B> {
    type Error = DomainError;
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 6], dy: &mut [f64; 6]) -> Result<(), DomainError> {
        let b = self.base.at(t);
        let st = &self.iso.strut;
        let (s, v) = (b.z - y[0], b.v - y[1]);
        // y[3] is the floating piston's absolute velocity: its relative one is y[3] + v_o, and
        // in these coordinates the frame acceleration drops out (see `Isolator`).
        let x = [y[2], y[3] + b.v, y[4], y[5]];
        let mut dx = [0.0; 4];
        st.compressible_rates(s, v, 0.0, &x, &mut dx)?;
        dy[0] = y[1];
        dy[1] = st.compressible_force_dyn(s, v, y[4]) / self.iso.m; // eq. (2.40)
        dy[2..].copy_from_slice(&dx);
        if !dy.iter().all(|d| d.is_finite()) {
            return Err(DomainError::NonFinite);
        }
        Ok(())
    }
    fn scales(&self) -> [f64; 6] {
        let st = &self.iso.strut;
        let p = st.stat.p_3phi;
        let (zf, vf) = st.fp_error_scales();
        [Z_SCALE, V_SCALE, zf, vf, p, p]
    }
    fn jacobian(&self, t: f64, y: &[f64; 6], jac: &mut [[f64; 6]; 6]) -> bool {
        let b = self.base.at(t);
        let st = &self.iso.strut;
        let (s, v) = (b.z - y[0], b.v - y[1]);
        let x = [y[2], y[3] + b.v, y[4], y[5]];
        let Ok((dx, ds, dv)) = st.compressible_partials(s, v, &x) else {
            return false; // let the differences find the domain edge
        };
        *jac = [[0.0; 6]; 6];
        let p = &st.params;
        let inv_m = 1.0 / self.iso.m;
        // ż_p = v_p; v̇_p = (A_p (p_1 − P3φ) + F_c(v) + F_s(s))/M with s = z_o − z_p, v = ż_o − v_p.
        jac[0][1] = 1.0;
        let fc_slope = if p.f_f > 0.0 && v.abs() < p.dv_p { p.f_f / p.dv_p } else { 0.0 };
        let fs_slope = if s > p.d_1 || s < -p.d_2 { p.k_s } else { 0.0 };
        jac[1][0] = -fs_slope * inv_m;
        jac[1][1] = -fc_slope * inv_m;
        jac[1][4] = p.a_p * inv_m;
        // The strut's internal rows: x = (y2, y3 + ż_o, y4, y5), ∂s/∂z_p = ∂v/∂v_p = −1.
        for i in 0..4 {
            for j in 0..4 {
                jac[2 + i][2 + j] = dx[i][j];
            }
            jac[2 + i][0] = -ds[i];
            jac[2 + i][1] = -dv[i];
        }
        true
    }
    #[inline]
    fn step_limit(&self, t: f64, y: &[f64; 6], dy: &[f64; 6]) -> f64 {
        let b = self.base.at(t);
        self.iso.strut.time_to_kink(b.z - y[0], b.v - y[1], b.a - dy[1])
    }
    #[inline]
    fn error_magnitudes(&self, t: f64, y: &[f64; 6], m: &mut [f64; 6]) {
        (m[0], m[1]) = relative_magnitudes(&self.base.at(t), y[0], y[1]);
        let s = self.scales();
        for i in 2..6 {
            m[i] = s[i] + y[i].abs();
        }
    }
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.base.base.next_breakpoint(t)
    }
}

#[cfg(test)]
mod tests;
