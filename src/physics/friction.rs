//! Seal friction: ideal Coulomb friction with a narrow viscous band (eqs. 2.16, 2.17).

use super::scalar::Scalar;

/// Friction force (N) of magnitude `f_f` (N) opposing the relative velocity `v` (m/s), linear
/// within the viscous band |v| < `dv_p` (m/s) (eq. 2.17). For a strut, `v` is the compression
/// rate and the result is positive (pushing the mounts apart) while the strut shortens.
/// Generic over the [`Scalar`]: on a dual number the rate is the active branch's (0 saturated,
/// the band's slope inside).
#[inline]
pub fn seal_friction<S: Scalar>(f_f: f64, dv_p: f64, v: S) -> S {
    if v.abs() >= dv_p {
        v.signum() * f_f // eq. (2.16), (2.17)
    } else {
        v * (f_f / dv_p) // eq. (2.17): viscous band
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn continuous_at_band_edges_and_saturated_beyond() {
        let (f, dv) = (50.0, 1e-3);
        for &edge in &[dv, -dv] {
            let inside = seal_friction(f, dv, edge * (1.0 - 1e-12));
            let outside = seal_friction(f, dv, edge * (1.0 + 1e-12));
            assert!((inside - outside).abs() < 1e-9, "jump at {edge}: {inside} vs {outside}");
            assert!((outside.abs() - 50.0).abs() < 1e-12);
        }
        assert_eq!(seal_friction(f, dv, 0.0), 0.0);
        assert!((seal_friction(f, dv, 0.25e-3f64) - 12.5).abs() < 1e-12); // slope F_f/δv_p
        assert_eq!(seal_friction(f, dv, 2.0), 50.0);
        assert_eq!(seal_friction(f, dv, -0.3), -50.0);
    }
}
