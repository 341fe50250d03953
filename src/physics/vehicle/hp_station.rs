//! A hydropneumatic station (Ch. 4.2, 6.1, App. A; note N16, N17): the strut of the
//! strut FMUs (`crate::physics::strut`, one implementation) acting along the shock axis between
//! mounts A_i and B_i, in place of torsion bar, arm stop and damper.
//!
//! The strut sees the axis compression δ and its rate δ̇; its dynamic force F − F_static enters
//! the equations of motion (the static force balances gravity, N1). The cylinder's own
//! acceleration along the axis is not modelled (a_cyl = 0): the floating piston's inertia acts
//! through its motion relative to the cylinder only — with the incompressible fluid as the
//! constant effective mass α² M_fp on δ̈, which belongs in the mass matrix; with the compressible
//! fluid through its own equation of motion (eq. 2.40) and the internal state
//! x = (z_fp, v_fp, p_1, p_2). Table 4.2 gives no floating-piston mass: 0 kg by default (N16).
//!
//! `u` (dimensionless, > 0) scales the orifice area, A_o → u·A_o: a semi-active command.

use crate::physics::orifice::Orifice;
use crate::physics::scalar::Scalar;
use crate::physics::strut::{DomainError, Fluid, Strut, StrutOutputs, StrutParams};

use super::geometry::Kinematics;
use super::ParamError;

/// Number of internal states of a compressible strut.
pub const N_COMPRESSIBLE: usize = 4;

/// How the static gas state is sized (`strut.sizing`, N17).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sizing {
    /// F_static = W/G: exact virtual work of the wheel load W = M_h g/5 through the linkage.
    Equilibrium,
    /// F_static = W (R/r_s) cos θ_o: eq. A.5 as printed (the thesis's own sizing).
    ThesisA5,
}

/// Static strut force of a station carrying W = M_h g/5 (Appendix A: equal wheel loads), N.
pub fn static_force(sizing: Sizing, m_h: f64, kin: &Kinematics, r_arm: f64, r_s: f64, theta_o: f64) -> f64 {
    let w = m_h * super::G_ACC / 5.0;
    match sizing {
        Sizing::Equilibrium => w / kin.gain,
        Sizing::ThesisA5 => w * r_arm / r_s * theta_o.cos(), // eq. (A.5) as printed
    }
}

/// The strut at one station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HpStation {
    pub strut: Strut,
}

impl HpStation {
    /// Build the strut at its static state under `f_static`; returns its design warnings.
    pub fn new(params: &StrutParams, f_static: f64) -> Result<(Self, Vec<String>), ParamError> {
        if params.fluid == Fluid::Compressible && !(params.m_fp > 0.0) {
            return Err(ParamError::Strut(crate::physics::strut::ParamError {
                name: "M_fp",
                value: params.m_fp,
                range: "> 0 kg: the compressible strut's floating piston is a body and needs a mass (eq. 2.40)",
            }));
        }
        let (strut, warnings) = Strut::new(params, f_static).map_err(ParamError::Strut)?;
        Ok((HpStation { strut }, warnings))
    }

    pub fn compressible(&self) -> bool {
        self.strut.params.fluid == Fluid::Compressible
    }

    /// Number of internal states.
    pub fn n_states(&self) -> usize {
        if self.compressible() {
            N_COMPRESSIBLE
        } else {
            0
        }
    }

    /// Internal state at static equilibrium.
    pub fn static_state(&self) -> [f64; N_COMPRESSIBLE] {
        self.strut.compressible_static_state()
    }

    /// Effective mass on δ̈ to fold into the vehicle's mass matrix (incompressible only), kg.
    pub fn axial_inertia(&self) -> f64 {
        if self.compressible() {
            0.0
        } else {
            self.strut.fp_effective_mass()
        }
    }

    /// `f` applied to the strut with its orifice area scaled by `u` (the strut itself, not a
    /// copy, at the usual u = 1).
    #[inline(always)]
    fn with_scaled<R>(&self, u: f64, f: impl FnOnce(&Strut) -> R) -> R {
        if u == 1.0 {
            return f(&self.strut);
        }
        let p = &self.strut.params;
        let orifice = Orifice::new(p.n_orifices as u32, p.c_d, u * p.a_o, p.rho, p.dp_laminar);
        let c_v = orifice.damping_coefficient(p.a_p);
        f(&Strut { orifice, c_v, ..self.strut })
    }

    /// Dynamic axial force (N) at compression `s`, rate `v`, orifice factor `u`, and — for the
    /// compressible strut — the internal state `x`, whose rates are written to `dx` when given.
    /// Over dual numbers, with its rate ([`Self::orifice_factor_rate`] adds u's own).
    #[inline]
    pub fn force_dyn<S: Scalar>(&self, s: S, v: S, u: S, x: &[S], dx: Option<&mut [f64]>) -> Result<S, DomainError> {
        let compressible = self.compressible();
        self.with_scaled(u.re(), |strut| {
            if compressible {
                let xs: [S; N_COMPRESSIBLE] = std::array::from_fn(|k| x[k]);
                if let Some(dx) = dx {
                    let dxs: &mut [f64; N_COMPRESSIBLE] =
                        (&mut dx[..N_COMPRESSIBLE]).try_into().expect("four internal states");
                    strut.compressible_rates(s.re(), v.re(), 0.0, &xs.map(|c| c.re()), dxs)?;
                }
                Ok(strut.compressible_force_dyn(s, v, xs[2]))
            } else {
                let f = strut.incompressible_force_dyn(s, v)?;
                let damping = (v * strut.c_v * v.abs()).re(); // eq. (3.8)
                Ok(f.plus_rate(Self::orifice_factor_rate(u) * -2.0 * damping))
            }
        })
    }

    /// Every strut output at compression `s`, rate `v`, acceleration `a` (incompressible
    /// floating-piston inertia), orifice factor `u`, internal state `x`; over dual numbers
    /// with their rates, u's own included.
    pub fn outputs<S: Scalar>(&self, s: S, v: S, a: S, u: S, x: &[S]) -> Result<StrutOutputs<S>, DomainError> {
        let compressible = self.compressible();
        let r = Self::orifice_factor_rate(u);
        self.with_scaled(u.re(), |strut| {
            if compressible {
                let xs: [S; N_COMPRESSIBLE] = std::array::from_fn(|k| x[k]);
                let mut o = strut.compressible(s, v, &xs)?;
                // Q ∝ u (both the turbulent and the laminar law scale with the area, eq. 2.42, N5).
                o.q_orifice = o.q_orifice.plus_rate(r * o.q_orifice.re());
                Ok(o)
            } else {
                let mut o = strut.incompressible(s, v, a, S::from(0.0))?;
                // p_1 − p_2 ∝ 1/u² at a given flow (eq. 2.22 with the area u A_o).
                let d = r * -2.0 * (o.p_1 - o.p_2).re();
                let df = d * strut.params.a_p;
                o.p_1 = o.p_1.plus_rate(d);
                o.f_damping = o.f_damping.plus_rate(df);
                o.f_dyn = o.f_dyn.plus_rate(df);
                o.f = o.f.plus_rate(df);
                Ok(o)
            }
        })
    }

    /// The orifice factor's relative rate u̇/u (1/s; 0 over `f64`). The orifice coefficients
    /// scale with the area u A_o in closed form (eqs. 2.22, 2.42, 3.9: C_v and the turbulent
    /// drop ∝ 1/u², the flow ∝ u), so u's rate enters by that chain rule rather than through a
    /// strut rebuilt on dual numbers.
    #[inline(always)]
    fn orifice_factor_rate<S: Scalar>(u: S) -> f64 {
        let du = u.rate();
        if du == 0.0 {
            0.0
        } else {
            du / u.re()
        }
    }

    /// Static axial rate of the gas spring γ P3φ A_p²/V3φ (N/m), for the modal analysis.
    pub fn static_rate(&self) -> f64 {
        self.strut.k_lin()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::scalar::jet;

    /// The rates of the force and of every output against central differences along a motion
    /// in which s, v, a and the orifice factor u all change (both fluids).
    #[test]
    fn rates_over_dual_numbers_match_differences_with_a_moving_orifice_factor() {
        for fluid in [Fluid::Incompressible, Fluid::Compressible] {
            let p = StrutParams { fluid, m_fp: 2.0, f_cf: 20.0, ..Default::default() };
            let st = HpStation::new(&p, 60_000.0).unwrap().0;
            // s(t), v(t), a(t), u(t) and the internal state x(t) along a made-up smooth motion.
            let path = |t: f64| {
                let (s, v, a, j) = (0.02 * t.sin(), 0.02 * t.cos(), -0.02 * t.sin(), -0.02 * t.cos());
                let (u, du) = (1.3 + 0.4 * t, 0.4);
                let x = [0.01 + 0.003 * t, 0.2 - 0.1 * t, 1.2e6 + 3e5 * t, 1.0e6 - 2e5 * t];
                let dx = [0.003, -0.1, 3e5, -2e5];
                (s, v, a, j, u, du, x, dx)
            };
            let t = 0.4;
            let (s, v, a, j, u, du, x, dx) = path(t);
            let xj: Vec<_> = (0..4).map(|k| jet(x[k], dx[k])).collect();
            let (sj, vj, aj, uj) = (jet(s, v), jet(v, a), jet(a, j), jet(u, du));
            let o = st.outputs(sj, vj, aj, uj, &xj).unwrap().rates();
            let f = st.force_dyn(sj, vj, uj, &xj, None).unwrap().eps;
            let at = |t: f64| {
                let (s, v, a, _, u, _, x, _) = path(t);
                (st.outputs(s, v, a, u, &x).unwrap(), st.force_dyn(s, v, u, &x, None).unwrap())
            };
            let h = 1e-6;
            let ((op, fp), (om, fm)) = (at(t + h), at(t - h));
            let d = |p: f64, m: f64| (p - m) / (2.0 * h);
            for (name, exact, fd) in [
                ("force_dyn", f, d(fp, fm)),
                ("p_1", o.p_1, d(op.p_1, om.p_1)),
                ("p_2", o.p_2, d(op.p_2, om.p_2)),
                ("p_gas", o.p_gas, d(op.p_gas, om.p_gas)),
                ("q_orifice", o.q_orifice, d(op.q_orifice, om.q_orifice)),
                ("f", o.f, d(op.f, om.f)),
                ("f_damping", o.f_damping, d(op.f_damping, om.f_damping)),
                ("f_inertia", o.f_inertia, d(op.f_inertia, om.f_inertia)),
            ] {
                assert!((exact - fd).abs() <= 1e-5 * exact.abs().max(1.0), "{fluid:?} {name}: {exact} against {fd}");
            }
        }
    }
}
