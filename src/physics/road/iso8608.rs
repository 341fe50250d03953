//! ISO 8608 random road profiles: displacement PSD G_d(n) = G_d(n0) (n/n0)^−w, n0 = 0.1
//! cycles/m, realised as a sum of harmonics with random phases (Shinozuka & Jan, 1972):
//!
//!   y(x) = Σ_k A_k cos(2π n_k x + φ_k),  dy/dx = −Σ_k 2π n_k A_k sin(2π n_k x + φ_k),
//!
//! with the band [n_min, n_max] cut into N bins of equal width in log n, one harmonic per bin
//! at a log-uniform random n_k inside it, A_k = √(2 ∫_bin G_d dn) (so the band's variance is
//! exactly ∫ G_d dn) and φ_k uniform in [0, 2π). Why this form: it is C∞ and is evaluated in
//! closed form at any distance with its exact slope (an error-controlled integrator sees no
//! kinks and no interpolation error); it never repeats (incommensurate n_k, where a uniform
//! grid Δn repeats every 1/Δn: 91 m for Δn = 0.011); and the log grid spends the harmonics
//! evenly over the octaves, N/8 per octave for the default band (0.011–2.83 cycles/m, 8
//! octaves): a relative resolution Δn/n = (n_max/n_min)^{1/N} − 1, 2.2 % for N = 256.
//! Cost: one sin_cos per harmonic and distance. The FMUs evaluate the cheaper tabulated form,
//! [`super::TabulatedProfile`] (exact nodes, cubic Hermite between, shared by the wheels).
//!
//! Reproducible from a u64 seed on every platform: the ChaCha20 key stream with the seed's
//! little-endian bytes as key, its u64 words mapped to [0, 1) by their top 53 bits.

use super::RoadProfile;
use crate::physics::vehicle::ParamError;
use rand_chacha::ChaCha20Rng;
use rand_core::{RngCore, SeedableRng};
use std::f64::consts::PI;

/// Reference spatial frequency n0 of ISO 8608 (cycles/m).
pub const N0: f64 = 0.1;
/// Default band of the generated profile (cycles/m): the standard's 0.011–2.83.
pub const N_MIN_DEFAULT: f64 = 0.011;
pub const N_MAX_DEFAULT: f64 = 2.83;
/// Default waviness w.
pub const W_DEFAULT: f64 = 2.0;
/// Default number of harmonics (32 per octave over the default band).
pub const N_HARMONICS_DEFAULT: usize = 256;

/// ISO 8608 road classes A–H by the geometric mean of their G_d(n0) range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadClass {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
}

impl RoadClass {
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// Class from its code 1–8 (A–H), as `terrain.iso_class`.
    pub fn from_code(code: i64) -> Option<RoadClass> {
        usize::try_from(code).ok().and_then(|c| c.checked_sub(1)).and_then(|i| Self::ALL.get(i).copied())
    }

    /// Geometric-mean G_d(n0) (m³): 16·10⁻⁶ m³ for A, ×4 per class up to 262144·10⁻⁶ for H.
    pub fn gd_n0(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }
}

/// Parameters of a random profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iso8608Spec {
    /// G_d(n0) (m³).
    pub gd_n0: f64,
    /// Waviness w (the PSD's slope in log–log).
    pub w: f64,
    /// Band (cycles/m), 0 < n_min < n_max.
    pub n_min: f64,
    pub n_max: f64,
    /// Number of harmonics N ≥ 1.
    pub n_harmonics: usize,
    pub seed: u64,
}

impl Iso8608Spec {
    /// A class's profile with the default w, band and harmonics.
    pub fn class(class: RoadClass, seed: u64) -> Self {
        Iso8608Spec {
            gd_n0: class.gd_n0(),
            w: W_DEFAULT,
            n_min: N_MIN_DEFAULT,
            n_max: N_MAX_DEFAULT,
            n_harmonics: N_HARMONICS_DEFAULT,
            seed,
        }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        if !(self.gd_n0.is_finite() && self.gd_n0 >= 0.0) {
            return Err(ParamError::range("Gd_n0", self.gd_n0, ">= 0 m3 (finite)"));
        }
        if !self.w.is_finite() {
            return Err(ParamError::range("w", self.w, "finite"));
        }
        if !(self.n_min.is_finite() && self.n_min > 0.0) {
            return Err(ParamError::range("n_min", self.n_min, "> 0 cycles/m (finite)"));
        }
        if !(self.n_max.is_finite() && self.n_max > self.n_min) {
            return Err(ParamError::range("n_max", self.n_max, format!("> n_min = {} cycles/m (finite)", self.n_min)));
        }
        if self.n_harmonics == 0 || self.n_harmonics > 1 << 20 {
            return Err(ParamError::range("n_harmonics", self.n_harmonics as f64, "1 ..= 2^20"));
        }
        Ok(())
    }

    /// G_d(n) (m³) inside the band, 0 outside.
    pub fn psd(&self, n: f64) -> f64 {
        if n < self.n_min || n > self.n_max {
            0.0
        } else {
            self.gd_n0 * (n / N0).powf(-self.w)
        }
    }

    /// ∫_a^b G_d dn (m²) in closed form, a, b inside the band.
    pub fn band_variance(&self, a: f64, b: f64) -> f64 {
        let c = self.gd_n0 * N0.powf(self.w);
        let e = 1.0 - self.w;
        if e.abs() < 1e-12 {
            c * (b / a).ln()
        } else {
            c * (b.powf(e) - a.powf(e)) / e
        }
    }

    /// The profile's r.m.s. elevation (m): √∫_{n_min}^{n_max} G_d dn.
    pub fn rms(&self) -> f64 {
        self.band_variance(self.n_min, self.n_max).sqrt()
    }
}

/// Uniform [0, 1) from a u64's top 53 bits (exact, platform-independent).
#[inline]
fn unit(u: u64) -> f64 {
    (u >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A realised random profile: the tables of wavenumbers, amplitudes and phases.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomProfile {
    spec: Iso8608Spec,
    /// 2π n_k (rad/m).
    k: Vec<f64>,
    /// A_k (m).
    a: Vec<f64>,
    /// φ_k (rad).
    phi: Vec<f64>,
}

impl RandomProfile {
    pub fn new(spec: Iso8608Spec) -> Result<Self, ParamError> {
        spec.validate()?;
        let mut key = [0u8; 32];
        key[..8].copy_from_slice(&spec.seed.to_le_bytes());
        let mut rng = ChaCha20Rng::from_seed(key);
        let n = spec.n_harmonics;
        let ratio = spec.n_max / spec.n_min;
        let edge = |j: usize| spec.n_min * ratio.powf(j as f64 / n as f64);
        let (mut k, mut a, mut phi) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
        for j in 0..n {
            let (lo, hi) = (edge(j), if j + 1 == n { spec.n_max } else { edge(j + 1) });
            let u_n = unit(rng.next_u64());
            let u_phi = unit(rng.next_u64());
            k.push(2.0 * PI * lo * (hi / lo).powf(u_n));
            a.push((2.0 * spec.band_variance(lo, hi)).sqrt());
            phi.push(2.0 * PI * u_phi);
        }
        Ok(RandomProfile { spec, k, a, phi })
    }

    pub fn spec(&self) -> &Iso8608Spec {
        &self.spec
    }

    /// The harmonics' spatial frequencies n_k (cycles/m).
    pub fn frequencies(&self) -> impl Iterator<Item = f64> + '_ {
        self.k.iter().map(|k| k / (2.0 * PI))
    }

    /// 2π n_k (rad/m) of every harmonic.
    pub fn wavenumbers(&self) -> impl Iterator<Item = f64> + '_ {
        self.k.iter().copied()
    }

    /// A_k (m) of every harmonic.
    pub fn amplitudes(&self) -> impl Iterator<Item = f64> + '_ {
        self.a.iter().copied()
    }

    /// φ_k (rad) of every harmonic.
    pub fn phases(&self) -> impl Iterator<Item = f64> + '_ {
        self.phi.iter().copied()
    }

    /// The profile averaged over a contact length `l` (m) centred on the contact point,
    /// y_b(x) = 1/l ∫_{x−l/2}^{x+l/2} y dx': a linear model of the bridging of short wavelengths
    /// by a road wheel's or track pad's footprint. Exact per harmonic: A_k → A_k sinc(n_k l),
    /// sinc(u) = sin(πu)/(πu) (zero at wavelengths l/m, sign-reversed between). l = 0: unchanged.
    pub fn averaged(&self, l: f64) -> Result<RandomProfile, ParamError> {
        if !(l.is_finite() && l >= 0.0) {
            return Err(ParamError::range("l_contact", l, ">= 0 m (finite)"));
        }
        let mut p = self.clone();
        for (a, k) in p.a.iter_mut().zip(&p.k) {
            let u = 0.5 * k * l;
            if u != 0.0 {
                *a *= u.sin() / u;
            }
        }
        Ok(p)
    }

    /// Elevation y (m) and slope dy/dx at distance `x` (m): N sin_cos.
    pub fn eval(&self, x: f64) -> (f64, f64) {
        let (mut y, mut dy) = (0.0, 0.0);
        for ((k, a), phi) in self.k.iter().zip(&self.a).zip(&self.phi) {
            let (s, c) = (k * x + phi).sin_cos();
            y += a * c;
            dy -= a * k * s;
        }
        (y, dy)
    }

    /// y and dy/dx at x0 + j dx, j = 0..len, by rotating each harmonic's phasor from sample to
    /// sample (no trigonometry inside a block; each block of 1024 starts from sin_cos, so the
    /// round-off of the rotation stays ~10⁻¹³ of the amplitude). For spectra and tables.
    pub fn sample(&self, x0: f64, dx: f64, len: usize) -> (Vec<f64>, Vec<f64>) {
        const BLOCK: usize = 1024;
        let mut nodes = vec![(0.0, 0.0); len];
        for (b, run) in nodes.chunks_mut(BLOCK).enumerate() {
            self.add_by_rotation(x0 + (b * BLOCK) as f64 * dx, dx, run);
        }
        nodes.into_iter().unzip()
    }

    /// Adds (y, dy/dx) at x_start + j dx to `out[j]`, j = 0..out.len(): each harmonic's phasor
    /// starts from `sin_cos` at x_start and is rotated from node to node by one complex
    /// multiplication (by e^{i k dx}); each node sums the harmonics in their order. The one
    /// implementation of [`Self::sample`] and of the tabulated profile's blocks
    /// ([`super::TabulatedProfile`]).
    pub fn add_by_rotation(&self, x_start: f64, dx: f64, out: &mut [(f64, f64)]) {
        for ((k, a), phi) in self.k.iter().zip(&self.a).zip(&self.phi) {
            let (rs, rc) = (k * dx).sin_cos();
            let (mut s, mut c) = (k * x_start + phi).sin_cos();
            let ak = a * k;
            for node in out.iter_mut() {
                node.0 += a * c;
                node.1 -= ak * s;
                (c, s) = (c * rc - s * rs, s * rc + c * rs);
            }
        }
    }
}

impl RoadProfile for RandomProfile {
    fn eval(&self, x: f64) -> (f64, f64) {
        RandomProfile::eval(self, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rustfft::{num_complex::Complex, FftPlanner};

    #[test]
    fn classes_geometric_mean() {
        let want = [16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0];
        for (c, w) in RoadClass::ALL.iter().zip(want) {
            assert!((c.gd_n0() / (w * 1e-6) - 1.0).abs() < 1e-15, "{c:?}");
        }
        assert_eq!(RoadClass::from_code(4), Some(RoadClass::D));
        assert_eq!(RoadClass::from_code(0), None);
        assert_eq!(RoadClass::from_code(9), None);
    }

    #[test]
    fn bad_parameters_are_named() {
        let mut s = Iso8608Spec::class(RoadClass::C, 1);
        s.n_max = 0.005;
        assert!(matches!(RandomProfile::new(s).unwrap_err(), ParamError::Range { name: "n_max", .. }));
        let mut s = Iso8608Spec::class(RoadClass::C, 1);
        s.gd_n0 = f64::NAN;
        assert!(matches!(RandomProfile::new(s).unwrap_err(), ParamError::Range { name: "Gd_n0", .. }));
    }

    #[test]
    fn same_seed_bit_identical_other_seed_different() {
        let a = RandomProfile::new(Iso8608Spec::class(RoadClass::D, 42)).unwrap();
        let b = RandomProfile::new(Iso8608Spec::class(RoadClass::D, 42)).unwrap();
        let c = RandomProfile::new(Iso8608Spec::class(RoadClass::D, 43)).unwrap();
        for x in [0.0, 1.234, 77.7, 1234.5] {
            assert_eq!(a.eval(x).0.to_bits(), b.eval(x).0.to_bits());
            assert_eq!(a.eval(x).1.to_bits(), b.eval(x).1.to_bits());
            assert_ne!(a.eval(x).0, c.eval(x).0);
        }
        assert_eq!(a, b);
    }

    #[test]
    fn slope_is_the_derivative_of_the_elevation() {
        let p = RandomProfile::new(Iso8608Spec::class(RoadClass::E, 7)).unwrap();
        let h = 1e-5;
        for x in [0.3, 12.0, 345.6] {
            let fd = (p.eval(x + h).0 - p.eval(x - h).0) / (2.0 * h);
            let (_, dy) = p.eval(x);
            assert!((fd - dy).abs() < 1e-6 * dy.abs().max(1e-3), "{fd} vs {dy}");
        }
    }

    /// Against Simpson's rule on the unaveraged profile over [x − l/2, x + l/2].
    #[test]
    fn averaged_profile_is_the_moving_average() {
        let p = RandomProfile::new(Iso8608Spec::class(RoadClass::E, 9)).unwrap();
        let l = 0.4;
        let b = p.averaged(l).unwrap();
        for x in [1.0, 33.3, 250.0] {
            let m = 2000;
            let h = l / m as f64;
            let mut s = p.eval(x - 0.5 * l).0 + p.eval(x + 0.5 * l).0;
            for j in 1..m {
                s += if j % 2 == 1 { 4.0 } else { 2.0 } * p.eval(x - 0.5 * l + j as f64 * h).0;
            }
            let avg = s * h / 3.0 / l;
            assert!((b.eval(x).0 - avg).abs() < 1e-9, "{x}: {} vs {avg}", b.eval(x).0);
        }
        assert_eq!(p.averaged(0.0).unwrap(), p);
        assert!(p.averaged(-1.0).is_err());
    }

    #[test]
    fn sampling_by_rotation_equals_direct_evaluation() {
        let p = RandomProfile::new(Iso8608Spec::class(RoadClass::C, 11)).unwrap();
        let (y, dy) = p.sample(10.0, 0.05, 3000);
        for j in [0, 1, 1023, 1024, 2999] {
            let (yy, ddy) = p.eval(10.0 + j as f64 * 0.05);
            assert!((y[j] - yy).abs() < 1e-12 * p.spec().rms().max(1.0), "{j}");
            assert!((dy[j] - ddy).abs() < 1e-10, "{j}");
        }
    }

    /// Welch's estimate (Hann, 2.46 km segments, 50 % overlap, 24 segments: a 31 km profile),
    /// averaged per octave band from n_min, against the band average of G_d. Expected scatter:
    /// (1) the χ² scatter of an average of M bins over K segments, σ ≈ 1/√(M K_eff), K_eff ≈
    /// 0.9 K for 50 %-overlapped Hann; (2) the window's main lobe (±2 bins) carries part of a
    /// harmonic that lies close to a band edge across it: at most half the power of each of the
    /// four harmonics next to the two edges (their power from the closed-form bin integrals).
    /// Tolerance: 4 σ + (2).
    #[test]
    fn welch_psd_matches_the_class_psd_per_octave() {
        for (class, seed) in [(RoadClass::D, 2024), (RoadClass::A, 5)] {
            let spec = Iso8608Spec::class(class, seed);
            let p = RandomProfile::new(spec).unwrap();
            let (dx, seg) = (0.15, 1usize << 14);
            let hop = seg / 2;
            let n_seg = 24;
            let len = hop * (n_seg + 1);
            let (y, _) = p.sample(0.0, dx, len);
            let win: Vec<f64> = (0..seg).map(|j| 0.5 - 0.5 * (2.0 * PI * j as f64 / seg as f64).cos()).collect();
            let w2: f64 = win.iter().map(|w| w * w).sum();
            let fft = FftPlanner::new().plan_fft_forward(seg);
            let mut g = vec![0.0; seg / 2];
            for s in 0..n_seg {
                let mut buf: Vec<Complex<f64>> = (0..seg).map(|j| Complex::new(y[s * hop + j] * win[j], 0.0)).collect();
                fft.process(&mut buf);
                for (m, gm) in g.iter_mut().enumerate().skip(1) {
                    *gm += 2.0 * dx / w2 * buf[m].norm_sqr() / n_seg as f64;
                }
            }
            let dn = 1.0 / (seg as f64 * dx);
            let (mut worst, mut worst_tol) = (0.0f64, 0.0f64);
            let mut lo = spec.n_min;
            while lo * 2.0 <= spec.n_max {
                let hi = lo * 2.0;
                let bins: Vec<usize> =
                    (1..seg / 2).filter(|&m| (m as f64 * dn) >= lo && (m as f64 * dn) < hi).collect();
                let est = bins.iter().map(|&m| g[m]).sum::<f64>() / bins.len() as f64;
                let want = spec.band_variance(lo, hi) / (hi - lo);
                let sigma = 1.0 / ((bins.len() as f64) * 0.9 * n_seg as f64).sqrt();
                let near = |n: f64| (n - lo).abs() < 2.0 * dn || (n - hi).abs() < 2.0 * dn;
                let edge =
                    p.k.iter().zip(&p.a).filter(|(k, _)| near(*k / (2.0 * PI))).map(|(_, a)| a * a / 4.0).sum::<f64>()
                        / spec.band_variance(lo, hi);
                let tol = 4.0 * sigma + edge;
                let e = est / want - 1.0;
                worst = worst.max(e.abs());
                worst_tol = worst_tol.max(tol);
                eprintln!("  octave {lo:.4}-{hi:.4} cycles/m: {e:+.4} (tolerance {tol:.4})");
                assert!(e.abs() < tol, "{class:?} octave {lo:.4}-{hi:.4}: {est:e} vs {want:e} ({e:+.3}, tol {tol:.3})");
                lo = hi;
            }
            eprintln!("{class:?}: worst octave-band PSD deviation {worst:.4} (worst tolerance used {worst_tol:.4})");
            // The sampled variance against ∫ G_d dn.
            let var = y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64;
            let e = var / spec.rms().powi(2) - 1.0;
            assert!(e.abs() < 0.1, "{class:?} variance {var:e} vs {:e} ({e:+.3})", spec.rms().powi(2));
        }
    }
}
