//! Track and road-wheel tire elasticity (eq. 4.8 / A.19, A.17, A.18; note N13, N18).
//!
//! Each wheel rests on the terrain through the track pad and the tire in series, a point
//! contact of stiffness K_peff = K_p K_w / (K_p + K_w) that never lifts off (the thesis's
//! continuous-belt assumption). Track tension is modelled as relative springs between the
//! sprocket and wheel 1 (μ_s), adjacent wheels (μ_w) and wheel 5 and the idler (μ_ID), with the
//! sprocket and idler heights y_s = y_h + L_sp φ_h, y_ID = y_h − L_ID φ_h (A.18).

use super::geometry::{yw, Kinematics, N_DOF, N_STATIONS, PHI, YH};
use super::mass_matrix::{add_rank1, Mat7};
use super::ParamError;
use crate::physics::scalar::Scalar;

/// Table 4.3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackParams {
    /// Road-wheel tire stiffness K_w (N/m).
    pub k_w: f64,
    /// Track-pad stiffness K_p (N/m).
    pub k_p: f64,
    /// Leading track portion, sprocket → wheel 1, μ_s (N/m).
    pub mu_s: f64,
    /// Track portion between adjacent wheels, μ_w (N/m).
    pub mu_w: f64,
    /// Trailing track portion, wheel 5 → idler, μ_ID (N/m).
    pub mu_id: f64,
}

impl TrackParams {
    /// Table 4.3.
    pub fn thesis() -> Self {
        TrackParams { k_w: 1_225_800.0, k_p: 3.0e6, mu_s: 210_150.0, mu_w: 131_344.0, mu_id: 103_245.0 }
    }
}

/// The track's elastic elements, ready to evaluate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Track {
    /// K_peff (4.8), N/m.
    pub k_peff: f64,
    pub mu_s: f64,
    pub mu_w: f64,
    pub mu_id: f64,
    pub l_sp: f64,
    pub l_id: f64,
}

impl Track {
    pub fn new(p: &TrackParams, kin: &Kinematics) -> Result<Self, ParamError> {
        for (name, v) in [("K_w", p.k_w), ("K_p", p.k_p)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamError::range(name, v, "> 0 N/m (eq. 4.8)"));
            }
        }
        for (name, v) in [("mu_s", p.mu_s), ("mu_w", p.mu_w), ("mu_ID", p.mu_id)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ParamError::range(name, v, ">= 0 N/m (A.17)"));
            }
        }
        Ok(Track {
            k_peff: p.k_p * p.k_w / (p.k_p + p.k_w), // eq. (4.8)
            mu_s: p.mu_s,
            mu_w: p.mu_w,
            mu_id: p.mu_id,
            l_sp: kin.l_sp,
            l_id: kin.l_id,
        })
    }

    /// Add the generalized forces −∂U_track/∂q (A.17) for terrain elevations `y_r` (m).
    #[inline]
    pub fn add_forces<S: Scalar>(&self, q: &[S; N_DOF], y_r: &[S; N_STATIONS], f: &mut [S; N_DOF]) {
        for i in 0..N_STATIONS {
            f[yw(i)] -= (q[yw(i)] - y_r[i]) * self.k_peff;
        }
        // Sprocket → wheel 1: stretch e_s = y_w1 − y_s, y_s = y_h + L_sp φ (A.18).
        let e_s = q[yw(0)] - q[YH] - q[PHI] * self.l_sp;
        f[yw(0)] -= e_s * self.mu_s;
        f[YH] += e_s * self.mu_s;
        f[PHI] += e_s * (self.mu_s * self.l_sp);
        for i in 0..N_STATIONS - 1 {
            let e = q[yw(i + 1)] - q[yw(i)];
            f[yw(i + 1)] -= e * self.mu_w;
            f[yw(i)] += e * self.mu_w;
        }
        // Wheel 5 → idler: e_id = y_ID − y_w5, y_ID = y_h − L_ID φ (A.18).
        let e_id = q[YH] - q[PHI] * self.l_id - q[yw(N_STATIONS - 1)];
        f[YH] -= e_id * self.mu_id;
        f[PHI] += e_id * (self.mu_id * self.l_id);
        f[yw(N_STATIONS - 1)] += e_id * self.mu_id;
    }

    /// Potential energy of the tires/pads and the track springs (A.17), J.
    pub fn energy(&self, q: &[f64; N_DOF], y_r: &[f64; N_STATIONS]) -> f64 {
        let mut u = 0.0;
        for i in 0..N_STATIONS {
            u += 0.5 * self.k_peff * (q[yw(i)] - y_r[i]).powi(2);
        }
        u += 0.5 * self.mu_s * (q[yw(0)] - q[YH] - self.l_sp * q[PHI]).powi(2);
        for i in 0..N_STATIONS - 1 {
            u += 0.5 * self.mu_w * (q[yw(i + 1)] - q[yw(i)]).powi(2);
        }
        u += 0.5 * self.mu_id * (q[YH] - self.l_id * q[PHI] - q[yw(N_STATIONS - 1)]).powi(2);
        u
    }

    /// Add the (constant) stiffness ∂²U_track/∂q² to `k`.
    pub fn add_stiffness(&self, k: &mut Mat7) {
        let mut rank1 = |coef: f64, v: [f64; N_DOF]| add_rank1(k, coef, &v);
        for i in 0..N_STATIONS {
            let mut v = [0.0; N_DOF];
            v[yw(i)] = 1.0;
            rank1(self.k_peff, v);
        }
        let mut v = [0.0; N_DOF];
        v[yw(0)] = 1.0;
        v[YH] = -1.0;
        v[PHI] = -self.l_sp;
        rank1(self.mu_s, v);
        for i in 0..N_STATIONS - 1 {
            let mut v = [0.0; N_DOF];
            v[yw(i + 1)] = 1.0;
            v[yw(i)] = -1.0;
            rank1(self.mu_w, v);
        }
        let mut v = [0.0; N_DOF];
        v[YH] = 1.0;
        v[PHI] = -self.l_id;
        v[yw(N_STATIONS - 1)] = -1.0;
        rank1(self.mu_id, v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::vehicle::geometry::VehicleGeometry;

    fn track() -> Track {
        Track::new(&TrackParams::thesis(), &Kinematics::new(&VehicleGeometry::thesis()).unwrap()).unwrap()
    }

    #[test]
    fn pad_and_tire_in_series() {
        // 3e6 · 1.2258e6 / 4.2258e6 = 870,225.76 N/m.
        assert!((track().k_peff - 870_225.756).abs() < 1e-2, "{}", track().k_peff);
    }

    #[test]
    fn forces_are_minus_the_energy_gradient() {
        let t = track();
        let q = [0.01, -0.02, 0.03, -0.01, 0.02, 0.005, -0.015];
        let y_r = [0.05, 0.0, 0.01, 0.0, -0.02];
        let mut f = [0.0; N_DOF];
        t.add_forces(&q, &y_r, &mut f);
        for k in 0..N_DOF {
            let h = 1e-6;
            let (mut qp, mut qm) = (q, q);
            qp[k] += h;
            qm[k] -= h;
            let g = (t.energy(&qp, &y_r) - t.energy(&qm, &y_r)) / (2.0 * h);
            assert!((f[k] + g).abs() < 1e-3, "dof {k}: f {} vs -dU {}", f[k], -g);
        }
    }

    #[test]
    fn wheel_end_terms_follow_n13() {
        // N13: wheel 1 sees μ_s(y_w1 − y_h − L_sp φ) + μ_w(y_w1 − y_w2), not μ_w(2 y_w1 − …).
        let t = track();
        let mut q = [0.0; N_DOF];
        q[yw(0)] = 0.01;
        let mut f = [0.0; N_DOF];
        t.add_forces(&q, &[0.0; 5], &mut f);
        let expect = -(t.k_peff + t.mu_s + t.mu_w) * 0.01;
        assert!((f[yw(0)] - expect).abs() < 1e-9);
        assert!((f[yw(1)] - t.mu_w * 0.01).abs() < 1e-9);
    }
}
