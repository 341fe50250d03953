//! Damper-plate orifice flow between hydraulic chambers I and II (eqs. 2.20–2.23, 2.42, 3.9).

use super::scalar::Scalar;

/// The damper plate: `n` equal orifices of area `a_o` and discharge coefficient `c_d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orifice {
    /// Flow coefficient K_o = n C_d A_o sqrt(2/ρ), m³/s per sqrt(Pa) (eq. 2.42).
    pub k_o: f64,
    /// Half density over the squared total effective area: Δp = (ρ/2)·(Q/(n C_d A_o))², Pa s²/m⁶
    /// (eq. 2.22).
    pub r_turb: f64,
    /// Threshold Δp_t of the laminar region of the compressible-fluid law, Pa (note N5).
    pub dp_laminar: f64,
    /// Flow at the threshold, K_o·sqrt(Δp_t), m³/s.
    q_laminar: f64,
}

impl Orifice {
    /// `n` orifices of area `a_o` (m²), discharge coefficient `c_d`, fluid density `rho`
    /// (kg/m³), laminar threshold `dp_laminar` (Pa).
    pub fn new(n: u32, c_d: f64, a_o: f64, rho: f64, dp_laminar: f64) -> Self {
        let a_eff = n as f64 * c_d * a_o;
        let k_o = a_eff * (2.0 / rho).sqrt(); // eq. (2.42)
        Orifice { k_o, r_turb: 0.5 * rho / (a_eff * a_eff), dp_laminar, q_laminar: k_o * dp_laminar.sqrt() }
    }

    /// Pressure drop p_1 − p_2 (Pa) that drives the volume flow `q` (m³/s, positive from chamber I
    /// to II) through the plate: turbulent law, not regularised (eq. 2.22, note N5).
    #[inline]
    pub fn pressure_drop<S: Scalar>(&self, q: S) -> S {
        q * self.r_turb * q.abs() // eq. (2.22)
    }

    /// Volume flow (m³/s, positive from I to II) driven by the pressure difference
    /// `dp = p_1 − p_2` (Pa): turbulent law of eq. 2.42 above Δp_t, linear below, continuous at
    /// the threshold (note N5).
    #[inline]
    pub fn flow<S: Scalar>(&self, dp: S) -> S {
        let a = dp.abs();
        if a >= self.dp_laminar {
            a.sqrt() * self.k_o * dp.signum() // eq. (2.42)
        } else {
            dp * self.q_laminar / self.dp_laminar // N5: laminar below the threshold
        }
    }

    /// Slope dQ/dΔp of [`Orifice::flow`], m³/(s Pa).
    #[inline]
    pub fn flow_slope(&self, dp: f64) -> f64 {
        let a = dp.abs();
        if a >= self.dp_laminar {
            0.5 * self.k_o / a.sqrt()
        } else {
            self.q_laminar / self.dp_laminar
        }
    }

    /// Velocity-squared damping coefficient of a piston of area `a_p` (m²) pushing its whole
    /// displaced volume through the plate: C_v = A_p (ρ/2) (A_p/(n C_d A_o))², N s²/m² (eq. 3.9).
    pub fn damping_coefficient(&self, a_p: f64) -> f64 {
        self.r_turb * a_p * a_p * a_p // eq. (3.9)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table_2_1() -> Orifice {
        Orifice::new(4, 0.8, 3.17e-5, 797.68, 10.0)
    }

    #[test]
    fn damping_coefficient_eq_3_9() {
        // C_v = 0.006 · 797.68/2 · (0.006/(4·0.8·3.17e-5))² = 8372.09 N s²/m² (N5).
        let c_v = table_2_1().damping_coefficient(0.006);
        assert!((c_v - 8372.09).abs() < 0.01, "C_v = {c_v}");
    }

    #[test]
    fn flow_inverts_pressure_drop_above_threshold() {
        let o = table_2_1();
        for &q in &[-2e-3f64, -1e-4, 3e-5, 5e-4, 4e-3] {
            let dp = o.pressure_drop(q);
            assert!(dp.abs() > o.dp_laminar);
            assert!((o.flow(dp) / q - 1.0).abs() < 1e-12, "q = {q}");
        }
        // 1 bar across the plate: Q = K_o·sqrt(1e5) with K_o = 4·0.8·3.17e-5·sqrt(2/797.68).
        let k_o = 4.0 * 0.8 * 3.17e-5 * (2.0f64 / 797.68).sqrt();
        assert!((o.flow(1e5) - k_o * 1e5f64.sqrt()).abs() < 1e-15);
        assert!((o.flow(-1e5) + k_o * 1e5f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn laminar_region_is_continuous_at_threshold() {
        let o = table_2_1();
        let dp_t: f64 = 10.0;
        let q_t = o.k_o * dp_t.sqrt();
        let below = o.flow(dp_t * (1.0 - 1e-12));
        let above = o.flow(dp_t * (1.0 + 1e-12));
        assert!((below - q_t).abs() < 1e-11 * q_t && (above - q_t).abs() < 1e-11 * q_t);
        assert!((o.flow(-dp_t * (1.0 - 1e-12)) + q_t).abs() < 1e-11 * q_t);
        // Linear below: half the threshold gives half the threshold flow, zero gives zero.
        assert!((o.flow(0.5 * dp_t) - 0.5 * q_t).abs() < 1e-18);
        assert_eq!(o.flow(0.0), 0.0);
        // Slopes: the secant slope q_t/Δp_t inside, half of it (d sqrt) just above: finite,
        // positive, and the turbulent slope falls off as 1/sqrt(Δp).
        assert!((o.flow_slope(1.0) - q_t / dp_t).abs() < 1e-18);
        assert!((o.flow_slope(dp_t) - 0.5 * q_t / dp_t).abs() < 1e-18);
        assert!((o.flow_slope(4.0 * dp_t) - 0.25 * q_t / dp_t).abs() < 1e-18);
        let h = 1e-6;
        let fd = (o.flow(40.0 + h) - o.flow(40.0 - h)) / (2.0 * h);
        assert!((fd / o.flow_slope(40.0) - 1.0).abs() < 1e-6);
        // Monotone across the threshold.
        let mut prev = f64::NEG_INFINITY;
        for i in -200..=200 {
            let q = o.flow(i as f64 * 0.1);
            assert!(q > prev);
            prev = q;
        }
    }
}
