//! Pitch-plane geometry of the tracked vehicle (Table 4.1, Fig. 4.4, 4.6, A.3; note N12)
//! and the small-motion kinematics of each trailing-arm station: the linear maps from the
//! generalized coordinates q = (y_h, φ_h, y_w1 … y_w5) to the arm rotation θ_i (A.14), the
//! torsion-bar twist ρ_i = θ_i − φ_h, the wheel's longitudinal motion x_wi (A.15) and the
//! shock-axis compression δ_i = D_Ai − D_Bi (4.6, 4.7, A.26).
//!
//! Frame: origin at the front (sprocket end), x rearward, y up, trailing-arm pivots at height 0.
//! A hull point at (X, Y) moves by (dx, dy) = ((Y − H_cg)·φ_h, y_h − (X − L_cg)·φ_h): positive
//! pitch raises the front (A.18).

use super::ParamError;
use crate::physics::scalar::Scalar;

/// Number of road-wheel stations per side.
pub const N_STATIONS: usize = 5;
/// Number of generalized coordinates: y_h, φ_h, y_w1 … y_w5.
pub const N_DOF: usize = 2 + N_STATIONS;
/// Index of hull bounce y_h in q.
pub const YH: usize = 0;
/// Index of hull pitch φ_h in q.
pub const PHI: usize = 1;
/// Index of road-wheel bounce y_wi (i = 0 … 4) in q.
#[inline]
pub const fn yw(i: usize) -> usize {
    2 + i
}

/// Table 4.1 geometry (SI: m, rad).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleGeometry {
    /// Horizontal distance origin → hull c.g., L_cg (m).
    pub l_cg: f64,
    /// Vertical distance origin → hull c.g., H_cg (m).
    pub h_cg: f64,
    /// Origin → trailing-arm (torsion bar) pivot i, L_i (m).
    pub l: [f64; N_STATIONS],
    /// Origin → shock-absorber hull mount B_i, L_si (m).
    pub l_s: [f64; N_STATIONS],
    /// Origin → shock-absorber hull mounts, vertical, H_s (m).
    pub h_s: f64,
    /// Hull c.g. → sprocket, horizontal, L_sp (m).
    pub l_sp: f64,
    /// Hull c.g. → idler, horizontal, L_ID (m).
    pub l_id: f64,
    /// Trailing-arm length R (m).
    pub r_arm: f64,
    /// Pivot → shock mount A_i, r_s (m).
    pub r_s: f64,
    /// Inclination of the line pivot → A_i below horizontal, θ_o (rad).
    pub theta_o: f64,
    /// Shock-absorber inclination to horizontal, λ (rad).
    pub lambda: f64,
    /// Angle between the arm axis and the line pivot → A_i, ζ (rad).
    pub zeta: f64,
}

impl VehicleGeometry {
    /// Table 4.1 of the thesis.
    pub fn thesis() -> Self {
        VehicleGeometry {
            l_cg: 1.939,
            h_cg: 0.606,
            l: [0.362, 1.028, 1.695, 2.362, 3.029],
            l_s: [0.891, 1.557, 2.224, 2.891, 3.558],
            h_s: 0.10,
            l_sp: 1.939,
            l_id: 2.037,
            r_arm: 0.3175,
            r_s: 0.264,
            theta_o: 1.125,
            lambda: 0.698,
            zeta: 0.724,
        }
    }
}

/// Largest static arm angle |θ_o − ζ| below horizontal (rad): the arm must stay clear of
/// vertical (where A.14 divides by zero) over the rotations |θ_i| ≤ 0.6 rad the small-angle
/// model is flagged valid for (N20), i.e. π/2 − 0.6.
pub const MAX_ARM_ANGLE: f64 = std::f64::consts::FRAC_PI_2 - 0.6;
/// Largest horizontal distance from the hull c.g. to the sprocket or the idler (m): 25 m,
/// beyond any tracked vehicle (Table 4.1: 1.939 and 2.037 m).
pub const MAX_TRACK_HALF_LENGTH: f64 = 25.0;
/// Largest angle (rad) between the printed shock axis λ and the line from the arm mount A_i to
/// the hull mount B_i: the model projects the mounts' motions on λ (4.6, 4.7), which no longer
/// describes the absorber the mounts define beyond 30° (Table 4.1 agrees to 0.014 rad).
pub const MAX_AXIS_MISALIGNMENT: f64 = std::f64::consts::FRAC_PI_6;

/// The geometry's consistency (Table 4.1, Fig. 4.4, 4.6): the wheel stations ordered from the
/// front and, with the shock mounts, between the sprocket and the idler; lengths and heights
/// positive and within the hull's length; angles within a half turn (a value in degrees is
/// refused); the static arm clear of vertical; each shock axis along its mounts.
fn check_consistency(g: &VehicleGeometry) -> Result<(), ParamError> {
    for (name, v) in [("L_sp", g.l_sp), ("L_ID", g.l_id)] {
        if !(v > 0.0 && v <= MAX_TRACK_HALF_LENGTH) {
            return Err(ParamError::range(
                name,
                v,
                format!("(0, {MAX_TRACK_HALF_LENGTH}] m (sprocket ahead of, idler behind the hull c.g.)"),
            ));
        }
    }
    // Sprocket and idler, x rearward from the origin: the track's span.
    let (x_sp, x_id) = (g.l_cg - g.l_sp, g.l_cg + g.l_id);
    let length = g.l_sp + g.l_id;
    let span = format!("[{x_sp}, {x_id}] m (between the sprocket, L_cg − L_sp, and the idler, L_cg + L_ID)");
    for i in 0..N_STATIONS {
        for (name, v) in [("L", g.l[i]), ("L_s", g.l_s[i])] {
            if !(x_sp..=x_id).contains(&v) {
                return Err(ParamError::station(name, i, v, span.clone()));
            }
        }
        if i > 0 && g.l[i] <= g.l[i - 1] {
            let range = format!("> L_{i} = {} m (the stations are numbered from the front)", g.l[i - 1]);
            return Err(ParamError::station("L", i, g.l[i], range));
        }
    }
    for (name, v) in [("R", g.r_arm), ("r_s", g.r_s)] {
        if !(v > 0.0 && v <= length) {
            return Err(ParamError::range(
                name,
                v,
                format!("(0, {length}] m (at most the track's length L_sp + L_ID)"),
            ));
        }
    }
    for (name, v) in [("H_cg", g.h_cg), ("H_s", g.h_s)] {
        if v.abs() > length {
            return Err(ParamError::range(name, v, format!("[-{length}, {length}] m (at most the track's length)")));
        }
    }
    let pi = std::f64::consts::PI;
    for (name, v) in [("theta_o", g.theta_o), ("lambda", g.lambda), ("zeta", g.zeta)] {
        if v.abs() > pi {
            return Err(ParamError::range(name, v, "[-pi, pi] rad (an angle in radians, not degrees)"));
        }
    }
    let arm_angle = g.theta_o - g.zeta;
    if arm_angle.abs() > MAX_ARM_ANGLE {
        return Err(ParamError::Design {
            names: &["theta_o", "zeta"],
            station: None,
            why: format!(
                "the trailing arm's static angle theta_o − zeta = {arm_angle} rad is outside \
                 [-{MAX_ARM_ANGLE:.3}, {MAX_ARM_ANGLE:.3}] rad: within the arm rotations of the small-angle model \
                 (0.6 rad, N20) the arm would turn vertical, where the wheel has no vertical travel (A.14)"
            ),
        });
    }
    let axis = [g.lambda.cos(), g.lambda.sin()];
    for i in 0..N_STATIONS {
        // N12: A_i = pivot + r_s (cos θ_o, −sin θ_o), B_i = (L_si, H_s).
        let ab = [g.l_s[i] - g.l[i] - g.r_s * g.theta_o.cos(), g.h_s + g.r_s * g.theta_o.sin()];
        let d = ab[0].hypot(ab[1]);
        let misalignment = (ab[0] * axis[1] - ab[1] * axis[0]).atan2(ab[0] * axis[0] + ab[1] * axis[1]).abs();
        if !(d > 0.0 && misalignment <= MAX_AXIS_MISALIGNMENT) {
            return Err(ParamError::Design {
                names: &["L", "L_s", "H_s", "r_s", "theta_o", "lambda"],
                station: Some(i),
                why: format!(
                    "the shock-absorber mounts A_i → B_i ({d:.4} m apart) make {misalignment:.3} rad with the \
                     shock axis lambda, more than {MAX_AXIS_MISALIGNMENT:.3} rad (4.6, 4.7)"
                ),
            });
        }
    }
    Ok(())
}

/// Sparse linear form over q touching only y_h, φ_h and the station's own wheel:
/// value = c_yh·y_h + c_phi·φ_h + c_yw·y_wi.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationForm {
    pub c_yh: f64,
    pub c_phi: f64,
    pub c_yw: f64,
}

impl StationForm {
    /// Value of the form at (y_h, φ_h, y_wi).
    #[inline]
    pub fn eval<S: Scalar>(&self, y_h: S, phi: S, y_w: S) -> S {
        y_h * self.c_yh + phi * self.c_phi + y_w * self.c_yw
    }
    /// The form as a dense row over q for station `i`.
    pub fn dense(&self, i: usize) -> [f64; N_DOF] {
        let mut r = [0.0; N_DOF];
        r[YH] = self.c_yh;
        r[PHI] = self.c_phi;
        r[yw(i)] = self.c_yw;
        r
    }
}

/// Derived geometry of one station (N12) and its kinematic forms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationKinematics {
    /// c_i = L_cg − L_i (m): pivot ahead of the c.g. when positive.
    pub c: f64,
    /// d_i = sqrt(H_cg² + c_i²) (m), hull c.g. → pivot.
    pub d: f64,
    pub cos_alpha: f64,
    pub sin_alpha: f64,
    /// d_si (m), hull c.g. → hull mount B_i.
    pub d_s: f64,
    pub cos_beta: f64,
    pub sin_beta: f64,
    /// Arm rotation θ_i (A.14), rad.
    pub theta: StationForm,
    /// Torsion-bar twist ρ_i = θ_i − φ_h, rad.
    pub rho: StationForm,
    /// Longitudinal wheel displacement x_wi (A.15), m (rearward positive).
    pub x_w: StationForm,
    /// Shock-axis compression δ_i = D_Ai − D_Bi (4.6, 4.7), m (positive when the mounts close).
    pub delta: StationForm,
}

/// Geometry derived once from Table 4.1: every constant of the small-motion kinematics.
#[derive(Debug, Clone, PartialEq)]
pub struct Kinematics {
    /// Arm axis angle below horizontal, θ_o − ζ (rad).
    pub arm_angle: f64,
    /// tan(θ_o − ζ).
    pub tan_arm: f64,
    /// Linkage gain G = ∂δ/∂y_w = r_s sin(θ_o + λ) / (R cos(θ_o − ζ)) (N13).
    pub gain: f64,
    pub l_sp: f64,
    pub l_id: f64,
    pub stations: [StationKinematics; N_STATIONS],
}

impl Kinematics {
    /// Derive the kinematics; rejects geometries the small-motion model cannot represent.
    pub fn new(g: &VehicleGeometry) -> Result<Self, ParamError> {
        for (name, v) in [
            ("L_cg", g.l_cg),
            ("H_cg", g.h_cg),
            ("H_s", g.h_s),
            ("L_sp", g.l_sp),
            ("L_ID", g.l_id),
            ("R", g.r_arm),
            ("r_s", g.r_s),
            ("theta_o", g.theta_o),
            ("lambda", g.lambda),
            ("zeta", g.zeta),
        ] {
            if !v.is_finite() {
                return Err(ParamError::range(name, v, "finite"));
            }
        }
        for i in 0..N_STATIONS {
            for (name, v) in [("L", g.l[i]), ("L_s", g.l_s[i])] {
                if !v.is_finite() {
                    return Err(ParamError::station(name, i, v, "finite"));
                }
            }
        }
        check_consistency(g)?;
        let arm_angle = g.theta_o - g.zeta;
        let cos_arm = arm_angle.cos();
        let tan_arm = arm_angle.tan();
        let r_cos = g.r_arm * cos_arm;
        // N13: ∂δ/∂y_w = r_s sin(θ_o + λ) / (R cos(θ_o − ζ)).
        let gain = g.r_s * (g.theta_o + g.lambda).sin() / r_cos;
        // A rising wheel must compress the shock axis, or no damper or strut can carry the
        // wheel load (N17: F_static = W/G).
        if !(gain > 0.0) {
            return Err(ParamError::Design {
                names: &["theta_o", "lambda", "zeta"],
                station: None,
                why: format!(
                    "the linkage gain G = r_s sin(theta_o + lambda) / (R cos(theta_o − zeta)) = {gain:.3e} \
                     is not > 0: a rising wheel does not compress the shock absorber (N13)"
                ),
            });
        }
        let (sin_l, cos_l) = g.lambda.sin_cos();

        let mut stations = [StationKinematics {
            c: 0.0,
            d: 0.0,
            cos_alpha: 0.0,
            sin_alpha: 0.0,
            d_s: 0.0,
            cos_beta: 0.0,
            sin_beta: 0.0,
            theta: StationForm { c_yh: 0.0, c_phi: 0.0, c_yw: 0.0 },
            rho: StationForm { c_yh: 0.0, c_phi: 0.0, c_yw: 0.0 },
            x_w: StationForm { c_yh: 0.0, c_phi: 0.0, c_yw: 0.0 },
            delta: StationForm { c_yh: 0.0, c_phi: 0.0, c_yw: 0.0 },
        }; N_STATIONS];
        for (i, st) in stations.iter_mut().enumerate() {
            // N12: pivot i at (L_i, 0), hull mount B_i at (L_si, H_s).
            let c = g.l_cg - g.l[i];
            let d = c.hypot(g.h_cg);
            let c_s = g.l_cg - g.l_s[i];
            let h_b = g.h_cg - g.h_s;
            let d_s = c_s.hypot(h_b);
            if d == 0.0 || d_s == 0.0 {
                return Err(ParamError::Design {
                    names: &["L_cg", "H_cg", "L", "L_s", "H_s"],
                    station: Some(i),
                    why: "the hull c.g. coincides with the arm pivot or the hull mount".into(),
                });
            }
            let (cos_alpha, sin_alpha) = (c / d, g.h_cg / d);
            let (cos_beta, sin_beta) = (c_s / d_s, h_b / d_s);
            // A.14: θ_i = (y_h + d_i cos α_i φ_h − y_wi) / (R cos(θ_o − ζ)); d_i cos α_i = c_i.
            let theta = StationForm { c_yh: 1.0 / r_cos, c_phi: c / r_cos, c_yw: -1.0 / r_cos };
            // N12: the bar twists by θ_i − φ_h.
            let rho = StationForm { c_phi: theta.c_phi - 1.0, ..theta };
            // A.15: x_wi = −d_i sin α_i φ_h − tan(θ_o − ζ)(y_h + d_i cos α_i φ_h − y_wi).
            let x_w = StationForm { c_yh: -tan_arm, c_phi: -d * sin_alpha - tan_arm * c, c_yw: tan_arm };
            // 4.6, 4.7 (N13): δ = G (y_w − y_h − d cos α φ) + d sin(λ − α) φ − d_s sin(λ − β) φ.
            let sin_l_minus_a = sin_l * cos_alpha - cos_l * sin_alpha;
            let sin_l_minus_b = sin_l * cos_beta - cos_l * sin_beta;
            let delta =
                StationForm { c_yh: -gain, c_phi: d * sin_l_minus_a - gain * c - d_s * sin_l_minus_b, c_yw: gain };
            *st = StationKinematics { c, d, cos_alpha, sin_alpha, d_s, cos_beta, sin_beta, theta, rho, x_w, delta };
        }
        Ok(Kinematics { arm_angle, tan_arm, gain, l_sp: g.l_sp, l_id: g.l_id, stations })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Point displacement of a hull-fixed point (X, Y) under (y_h, φ) and of a point on arm i at
    /// angle `psi` below horizontal and distance `r` from the pivot, by finite rigid-body motion
    /// linearised numerically: checks the closed forms of δ against the exact geometry.
    fn mount_positions(g: &VehicleGeometry, i: usize, y_h: f64, phi: f64, theta: f64) -> ([f64; 2], [f64; 2]) {
        // Exact planar rigid motion of the hull: rotate about the c.g. by −φ (x rearward, y up:
        // positive φ raises the front), then translate by y_h.
        let rot = |x: f64, y: f64| {
            let (rx, ry) = (x - g.l_cg, y - g.h_cg);
            let (s, c) = (-phi).sin_cos();
            [g.l_cg + c * rx - s * ry, g.h_cg + y_h + s * rx + c * ry]
        };
        let pivot = rot(g.l[i], 0.0);
        let b = rot(g.l_s[i], g.h_s);
        // θ is the absolute increase of the arm's angle below horizontal.
        let a = [pivot[0] + g.r_s * (g.theta_o + theta).cos(), pivot[1] - g.r_s * (g.theta_o + theta).sin()];
        (a, b)
    }

    #[test]
    fn gain_matches_note_n13() {
        let k = Kinematics::new(&VehicleGeometry::thesis()).unwrap();
        assert!((k.gain - 0.874570).abs() < 5e-5, "G = {}", k.gain);
    }

    #[test]
    fn compression_form_matches_exact_mount_geometry() {
        // δ = −(change in |B − A|), evaluated with the exact rigid-body geometry for a tiny motion,
        // must equal the linear form built from N13's partial derivatives — checks signs and the
        // c_phi coefficient independently of the printed equations.
        let g = VehicleGeometry::thesis();
        let k = Kinematics::new(&g).unwrap();
        let eps = 1e-7;
        for i in 0..N_STATIONS {
            let st = &k.stations[i];
            let length = |y_h: f64, phi: f64, y_w: f64| {
                let theta = st.theta.eval(y_h, phi, y_w);
                let (a, b) = mount_positions(&g, i, y_h, phi, theta);
                ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt()
            };
            let l0 = length(0.0, 0.0, 0.0);
            // The mounts must lie along the shock axis λ to within the table's rounding.
            let (a, b) = mount_positions(&g, i, 0.0, 0.0, 0.0);
            let axis = (b[1] - a[1]).atan2(b[0] - a[0]);
            assert!((axis - g.lambda).abs() < 0.03, "station {i}: axis {axis} vs λ {}", g.lambda);
            for (dq, c) in
                [((eps, 0.0, 0.0), st.delta.c_yh), ((0.0, eps, 0.0), st.delta.c_phi), ((0.0, 0.0, eps), st.delta.c_yw)]
            {
                let dl = length(dq.0, dq.1, dq.2) - l0;
                // The printed λ is the design axis; the exact axis differs by < 0.03 rad, so the
                // projected compression agrees to cos(0.03) ≈ 1 − 4.5e-4 of the largest coefficient.
                let exact = -dl / eps;
                assert!((exact - c).abs() < 0.03 * k.gain, "station {i}: exact {exact} vs form {c}");
            }
        }
    }

    #[test]
    fn compression_form_with_exact_axis_is_exact() {
        // With λ replaced by the exact mount-to-mount angle, the form equals the exact geometry
        // to first order: the derivation of 4.6/4.7 (N13) has no sign error.
        let mut g = VehicleGeometry::thesis();
        let i = 2;
        let (a, b) = mount_positions(&g, i, 0.0, 0.0, 0.0);
        g.lambda = (b[1] - a[1]).atan2(b[0] - a[0]);
        let k = Kinematics::new(&g).unwrap();
        let st = &k.stations[i];
        let eps = 1e-7;
        let length = |y_h: f64, phi: f64, y_w: f64| {
            let theta = st.theta.eval(y_h, phi, y_w);
            let (a, b) = mount_positions(&g, i, y_h, phi, theta);
            ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt()
        };
        let l0 = length(0.0, 0.0, 0.0);
        for (dq, c) in
            [((eps, 0.0, 0.0), st.delta.c_yh), ((0.0, eps, 0.0), st.delta.c_phi), ((0.0, 0.0, eps), st.delta.c_yw)]
        {
            let exact = -(length(dq.0, dq.1, dq.2) - l0) / eps;
            assert!((exact - c).abs() < 1e-6, "exact {exact} vs form {c}");
        }
    }

    #[test]
    fn arm_rotation_and_wheel_travel_match_exact_geometry() {
        // A.13/A.15: moving the wheel by the exact arm rotation reproduces y_w and x_w to first order.
        let g = VehicleGeometry::thesis();
        let k = Kinematics::new(&g).unwrap();
        let a = g.theta_o - g.zeta;
        let eps = 1e-7;
        for i in [0, 4] {
            let st = &k.stations[i];
            for (y_h, phi, y_w) in [(eps, 0.0, 0.0), (0.0, eps, 0.0), (0.0, 0.0, eps)] {
                let theta = st.theta.eval(y_h, phi, y_w);
                // Wheel centre = rotated pivot + R(cos(a + θ), −sin(a + θ)).
                let (s, c) = (-phi).sin_cos();
                let (rx, ry) = (g.l[i] - g.l_cg, -g.h_cg);
                let px = g.l_cg + c * rx - s * ry;
                let py = g.h_cg + y_h + s * rx + c * ry;
                let wx = px + g.r_arm * (a + theta).cos() - (g.l[i] + g.r_arm * a.cos());
                let wy = py - g.r_arm * (a + theta).sin() - (-g.r_arm * a.sin());
                assert!((wy - y_w).abs() < 1e-12, "station {i}: wheel y {wy} vs {y_w}");
                let xw = st.x_w.eval(y_h, phi, y_w);
                assert!((wx - xw).abs() < 1e-12, "station {i}: wheel x {wx} vs {xw}");
            }
        }
    }

    #[test]
    fn vertical_arm_is_rejected() {
        let mut g = VehicleGeometry::thesis();
        g.zeta = g.theta_o - std::f64::consts::FRAC_PI_2;
        match Kinematics::new(&g).unwrap_err() {
            ParamError::Design { names, why, .. } => {
                assert_eq!(names, ["theta_o", "zeta"]);
                assert!(why.contains("vertical"), "{why}");
            }
            e => panic!("{e}"),
        }
    }

    #[test]
    fn inconsistent_geometries_are_refused_naming_their_parameters() {
        type Case = (fn(&mut VehicleGeometry), &'static str, Option<usize>);
        let cases: [Case; 9] = [
            (|g| g.l_s[3] = 1e300, "L_s", Some(3)),
            (|g| g.l[0] = -0.5, "L", Some(0)),
            (|g| g.l[2] = g.l[1], "L", Some(2)),
            (|g| g.l_sp = -1.0, "L_sp", None),
            (|g| g.l_id = 1e6, "L_ID", None),
            (|g| g.r_arm = 10.0, "R", None),
            (|g| g.r_s = 0.0, "r_s", None),
            (|g| g.h_cg = 100.0, "H_cg", None),
            (|g| g.theta_o = 64.5, "theta_o", None),
        ];
        for (set, want, at) in cases {
            let mut g = VehicleGeometry::thesis();
            set(&mut g);
            match Kinematics::new(&g).unwrap_err() {
                ParamError::Range { name, station, .. } => assert_eq!((name, station), (want, at)),
                e => panic!("{want}: {e}"),
            }
        }
        // A hull mount 0.5 m ahead of its place: the mounts no longer lie along λ.
        let mut g = VehicleGeometry::thesis();
        g.l_s[1] -= 0.5;
        match Kinematics::new(&g).unwrap_err() {
            ParamError::Design { names, station, .. } => {
                assert!(names.contains(&"L_s") && names.contains(&"lambda"));
                assert_eq!(station, Some(1));
            }
            e => panic!("{e}"),
        }
        // A shock axis that the rising wheel extends.
        let mut g = VehicleGeometry::thesis();
        g.lambda = -g.theta_o - 0.1;
        assert!(Kinematics::new(&g).is_err());
    }

    #[test]
    fn the_thesis_geometry_is_well_inside_the_bounds() {
        let g = VehicleGeometry::thesis();
        assert!(Kinematics::new(&g).is_ok());
        assert!((g.theta_o - g.zeta).abs() < MAX_ARM_ANGLE);
    }
}
