//! Polytropic gas spring (chamber III): static state (eqs. 2.5–2.10) and the instantaneous
//! pressure–volume law (eqs. 2.30–2.33).

use super::scalar::Scalar;

/// Static state of the gas charge under a static strut load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticGas {
    /// Static load carried by the strut, N.
    pub f_static: f64,
    /// Static absolute gas pressure P3φ, Pa (eq. 2.5 with the load in place of M g).
    pub p_3phi: f64,
    /// Static gas volume V3φ, m³ (eq. 2.7).
    pub v_3phi: f64,
    /// Static deflection of the floating piston from the precharge state z_s2, m (eq. 2.9).
    pub z_s2: f64,
    /// Static deflection of the main piston z_s1, m (eq. 2.10, incompressible fluid).
    pub z_s1: f64,
}

impl StaticGas {
    /// Static gas state of a strut with main-piston area `a_p` (m²), floating-piston area `a_fp`
    /// (m²), precharge `p_g1` (Pa, absolute) and `v_g1` (m³), polytropic exponent `gamma`,
    /// atmospheric pressure `p_at` (Pa) under the static load `f_static` (N).
    /// The floating piston's weight is neglected, as in eqs. 2.1–2.5 (note N7).
    pub fn new(a_p: f64, a_fp: f64, p_g1: f64, v_g1: f64, gamma: f64, p_at: f64, f_static: f64) -> Self {
        let p_3phi = f_static / a_p + p_at; // eq. (2.5)
        let v_3phi = v_g1 * (p_g1 / p_3phi).powf(1.0 / gamma); // eq. (2.7)
        let z_s2 = (v_g1 - v_3phi) / a_fp; // eq. (2.9)
        let z_s1 = a_fp / a_p * z_s2; // eq. (2.10)
        StaticGas { f_static, p_3phi, v_3phi, z_s2, z_s1 }
    }
}

/// Polytropic gas spring about its static state: P3·V3^γ = P3φ·V3φ^γ (eq. 2.30).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GasSpring {
    /// Static absolute pressure P3φ, Pa.
    pub p_3phi: f64,
    /// Static volume V3φ, m³.
    pub v_3phi: f64,
    /// Polytropic exponent γ.
    pub gamma: f64,
    /// Floating-piston area A_fp, m².
    pub a_fp: f64,
}

impl GasSpring {
    /// Gas volume for a floating-piston travel `z_fp` (m, positive into the gas) from the static
    /// position (eq. 2.31).
    #[inline]
    pub fn volume<S: Scalar>(&self, z_fp: S) -> S {
        S::from(self.v_3phi) - z_fp * self.a_fp // eq. (2.31)
    }

    /// Absolute gas pressure at volume `v_gas` (m³, must be > 0), Pa (eq. 2.32).
    #[inline]
    pub fn pressure<S: Scalar>(&self, v_gas: S) -> S {
        // (V3φ/V)^γ as exp(γ ln(V3φ/V)): half the cost of powf, exact (= 1) at the static point.
        ((S::from(self.v_3phi) / v_gas).ln() * self.gamma).exp() * self.p_3phi // eq. (2.30), (2.32)
    }

    /// Small-displacement gas spring rate at the static state, referred to a piston of area
    /// `a_e`: K = γ P3φ A_e² / V3φ, N/m (eq. 2.14; with the absolute static pressure, N8).
    pub fn static_rate(&self, a_e: f64) -> f64 {
        self.gamma * self.p_3phi * a_e * a_e / self.v_3phi // eq. (2.14), (3.25)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_state_table_2_1_by_hand() {
        // Table 2.1: M = 500 kg, A_p = A_fp = 0.006 m², P_g1 = 0.9 MPa, V_g1 = 1.5 l, γ = 1.4.
        let s = StaticGas::new(0.006, 0.006, 900_000.0, 1.5e-3, 1.4, 101_300.0, 500.0 * 9.81);
        // eq. 2.5: 4905 / 0.006 + 101300 = 817500 + 101300
        assert!((s.p_3phi - 918_800.0).abs() < 1e-6);
        // eq. 2.7: 1.5e-3 · (900000/918800)^(1/1.4)
        let v = 1.5e-3 * (900_000.0f64 / 918_800.0).powf(1.0 / 1.4);
        assert!((s.v_3phi - v).abs() < 1e-15);
        assert!((s.v_3phi - 1.478012e-3).abs() < 1e-9, "V3φ = {}", s.v_3phi);
        // eqs. 2.9, 2.10 with equal areas: (1.5e-3 − V3φ)/0.006 ≈ 3.665 mm
        assert!((s.z_s2 - (1.5e-3 - v) / 0.006).abs() < 1e-15);
        assert!((s.z_s1 - 3.6646e-3).abs() < 1e-7, "z_s1 = {}", s.z_s1);
        assert_eq!(s.z_s1, s.z_s2);
    }

    #[test]
    fn area_ratio_scales_piston_deflections() {
        // α = A_p/A_fp = 2: by eq. 2.10 the main piston moves A_fp/A_p = 1/2 times as far as
        // the floating piston, which alone sets the gas volume (eq. 2.9).
        let s = StaticGas::new(0.006, 0.003, 900_000.0, 1.5e-3, 1.4, 101_300.0, 4905.0);
        assert!((s.z_s1 - 0.5 * s.z_s2).abs() < 1e-15);
        assert!((s.z_s2 * 0.003 - (1.5e-3 - s.v_3phi)).abs() < 1e-18);
    }

    #[test]
    fn polytropic_law_and_rate() {
        let g = GasSpring { p_3phi: 918_800.0, v_3phi: 1.478011e-3, gamma: 1.4, a_fp: 0.006 };
        assert_eq!(g.pressure(g.volume(0.0)), 918_800.0);
        // Halving the volume raises the pressure by 2^1.4 = 2.639.
        assert!((g.pressure(0.5 * g.v_3phi) / 918_800.0 - 2f64.powf(1.4)).abs() < 1e-12);
        // K_lin of N8: 31,330.9 N/m for Table 2.1.
        assert!((g.static_rate(0.006) - 31_330.9).abs() < 0.1, "K = {}", g.static_rate(0.006));
        // The rate is the slope of A_fp·P3 with respect to z_fp at the static point.
        let dz = 1e-7;
        let k_fd = 0.006 * (g.pressure(g.volume(dz)) - g.pressure(g.volume(-dz))) / (2.0 * dz);
        assert!((k_fd / g.static_rate(0.006) - 1.0).abs() < 1e-6);
    }
}
