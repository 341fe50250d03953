//! Elastic travel-limiting bump stops (eq. 2.18).

use super::scalar::Scalar;

/// Bump-stop force (N, positive pushing the mounts apart) at strut compression `s` (m): zero
/// in the dead band −`d_2` ≤ s ≤ `d_1`, slope `k_s` (N/m) beyond (eq. 2.18).
/// Generic over the [`Scalar`] (rate: `k_s` times the compression rate when engaged).
#[inline]
pub fn bump_stop<S: Scalar>(k_s: f64, d_1: f64, d_2: f64, s: S) -> S {
    if s > d_1 {
        (s - d_1) * k_s // eq. (2.18), compression stop
    } else if s < -d_2 {
        (s + d_2) * k_s // eq. (2.18), extension (rebound) stop
    } else {
        S::from(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dead_band_and_slopes() {
        let (k, d1, d2) = (3e7, 0.1, 0.08f64);
        for &s in &[-0.08, -0.05, 0.0, 0.05, 0.1] {
            assert_eq!(bump_stop(k, d1, d2, s), 0.0, "s = {s}");
        }
        // 1 mm into the compression stop pushes apart with 30 kN; into the rebound stop pulls.
        assert!((bump_stop(k, d1, d2, 0.101f64) - 3e4).abs() < 1e-6);
        assert!((bump_stop(k, d1, d2, -0.081f64) + 3e4).abs() < 1e-6);
        let h = 1e-5;
        let slope_c = (bump_stop(k, d1, d2, 0.12 + h) - bump_stop(k, d1, d2, 0.12)) / h;
        let slope_e = (bump_stop(k, d1, d2, -0.1 + h) - bump_stop(k, d1, d2, -0.1)) / h;
        assert!((slope_c / k - 1.0).abs() < 1e-6 && (slope_e / k - 1.0).abs() < 1e-6);
        // Asymmetric travels are honoured separately.
        assert!(bump_stop(k, d1, d2, -0.09) < 0.0 && bump_stop(k, d1, d2, 0.09) == 0.0);
    }
}
