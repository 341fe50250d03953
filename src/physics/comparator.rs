//! The linear-spring comparator of Ch. 3.5 (eqs. 3.24–3.26, note N8): the gas spring
//! replaced by its static rate K_lin = γ P3φ A_p²/V3φ (eq. 3.25 with the static absolute
//! pressure); same orifice, main-piston friction and bump stops; no floating-piston inertia.

use super::scalar::Scalar;
use super::strut::{Strut, StrutOutputs};

/// Linear spring of the comparator, built from the strut it replaces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearComparator {
    /// Spring rate K_lin, N/m (eq. 3.25).
    pub k_lin: f64,
}

impl LinearComparator {
    pub fn new(strut: &Strut) -> Self {
        LinearComparator { k_lin: strut.k_lin() } // eq. (3.25), N8
    }

    /// Dynamic force at compression `s` (m) and rate `v` (m/s):
    /// K_lin s + C_v v|v| + F_c(v) + F_s(s), N (eq. 3.26 with a restoring spring, N8).
    #[inline]
    pub fn force_dyn<S: Scalar>(&self, strut: &Strut, s: S, v: S) -> S {
        s * self.k_lin // eq. (3.24)
            + v * strut.c_v * v.abs() // eq. (3.8)
            + strut.friction_main(v) // eq. (2.17)
            + strut.bump_stop(s) // eq. (2.18)
    }

    /// Outputs in the strut's terms. The spring carries F_static + K_lin s; `p_gas` reports
    /// the pressure that would carry that force, P_at + F_spring/A_p, and `v_gas` the gas volume
    /// the same compression would leave, V3φ − A_p s (both only for comparison: a linear spring
    /// has no gas). Chamber II is at `p_gas`, chamber I above it by the orifice drop.
    pub fn outputs<S: Scalar>(&self, strut: &Strut, s: S, v: S) -> StrutOutputs<S> {
        let p = &strut.params;
        let f_spring = s * self.k_lin + strut.f_static();
        let p_gas = f_spring / p.a_p + p.p_at;
        let q = v * p.a_p;
        let p_2 = p_gas;
        let p_1 = p_2 + strut.orifice.pressure_drop(q);
        let f_damping = (p_1 - p_2) * p.a_p;
        let f_friction = strut.friction_main(v);
        let f_bumpstop = strut.bump_stop(s);
        let f_dyn = self.force_dyn(strut, s, v);
        StrutOutputs {
            p_gas,
            p_1,
            p_2,
            q_orifice: q,
            v_gas: S::from(strut.stat.v_3phi) - s * p.a_p,
            z_fp: S::from(0.0),
            f: f_dyn + strut.f_static(),
            f_dyn,
            f_spring,
            f_damping,
            f_friction,
            f_bumpstop,
            f_inertia: S::from(0.0),
            cavitation: p_1 < 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::strut::StrutParams;

    #[test]
    fn k_lin_and_force_law() {
        let strut = Strut::new(&StrutParams::default(), 4905.0).unwrap().0;
        let c = LinearComparator::new(&strut);
        assert!((c.k_lin - 31_330.9).abs() < 0.1, "K_lin = {}", c.k_lin);
        // 1 cm compression at rest: 313.3 N of restoring force, nothing else.
        assert!((c.force_dyn(&strut, 0.01f64, 0.0) - 313.309).abs() < 1e-3);
        // Slow extension at 0.2 m/s: −C_v·0.04 − F_f.
        assert!((c.force_dyn(&strut, 0.0f64, -0.2) + 8372.09 * 0.04 + 50.0).abs() < 1e-2);
        // Past the compression stop the 3e7 N/m stop adds in.
        assert!((c.force_dyn(&strut, 0.11f64, 0.0) - (31_330.9 * 0.11 + 3e7 * 0.01)).abs() < 0.1);
        let o = c.outputs(&strut, 0.01f64, 0.1);
        assert!((o.f - (o.f_spring + o.f_damping + o.f_friction + o.f_bumpstop)).abs() < 1e-9);
        assert!((o.f - 4905.0 - o.f_dyn).abs() < 1e-9);
    }
}
