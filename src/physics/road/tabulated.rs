//! A random profile tabulated on a uniform spatial grid and interpolated by cubic Hermite
//! polynomials from the exact elevations and slopes at the nodes: the cheap form of
//! [`RandomProfile`] for a model's right-hand side (a few ns per contact point instead of N
//! `sin_cos`). Docs: docs/terrain-and-ride.md, "Tabulation ahead of the wheels".
//!
//! - **Grid.** Nodes x_j = j h, j ∈ ℤ, h = 1 / ([`NODES_PER_WAVELENGTH`] n_max): 64 nodes per
//!   shortest wavelength (h = 5.5 mm for the default n_max = 2.83 cycles/m). At each node the
//!   exact harmonic sum gives y_j = y(x_j) and y′_j = y′(x_j).
//! - **Blocks, filled lazily.** The nodes are filled in blocks of [`BLOCK`] intervals, block b
//!   holding the nodes j = b·BLOCK … (b+1)·BLOCK, when a contact point first enters it, by
//!   rotating each harmonic's phasor from node to node (one complex multiplication per harmonic
//!   and node) from `sin_cos` at the block's first node; its last node is evaluated directly, by
//!   the same code that starts block b+1, so adjacent blocks share that node bit for bit. A block
//!   is a pure function of the profile (its seed) and b: the tabulated profile is the same bits
//!   whatever the order in which blocks are filled, and so reproducible from the seed. At most
//!   [`MAX_BLOCKS`] are kept (the farthest from the newest is dropped, and refilled identically
//!   if it is needed again), so memory stays bounded on long runs.
//! - **Interpolation.** On [x_j, x_j+1], t = (x − x_j)/h, the cubic Hermite polynomial through
//!   (y_j, y′_j) and (y_j+1, y′_j+1), and its derivative as the slope. The interpolant is C¹: y
//!   and y′ are continuous everywhere (across blocks too), y″ jumps at the nodes by at most
//!   h²/6·max|y⁗| (see the bound below): the vehicle's ground forces, functions of y and y′ v,
//!   are continuous, and the integrator's step-size control sees no kinks.
//! - **Error bound** against the exact sum (the classical bounds for cubic Hermite
//!   interpolation of a C⁴ function, e.g. Birkhoff & Priver 1967):
//!   |y − p| ≤ h⁴/384 · M4 and |y′ − p′| ≤ √3/216 · h³ · M4, with
//!   M4 = Σ_k (2π n_k)⁴ |A_k| ≥ max|y⁗|; plus the nodes' round-off from the rotation (≲ 10⁻¹³ of
//!   Σ|A_k|). [`TabulatedProfile::error_bound`] returns both. For 64 nodes per shortest
//!   wavelength each harmonic's relative error is below (2π/64)⁴/384 = 2.4·10⁻⁷ (elevation) and
//!   √3/216·(2π/64)³ = 7.6·10⁻⁶ (slope).
//! - **Rates.** [`TabulatedProfile::eval`] is generic over the [`Scalar`]: a distance carrying
//!   its rate v gives the slope's time rate p″ v (p″ linear on each interval, one-sided from the
//!   right at a node).

use super::{RandomProfile, RoadProfile};
use crate::physics::scalar::Scalar;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Grid nodes per shortest wavelength 1/n_max.
pub const NODES_PER_WAVELENGTH: f64 = 64.0;
/// Intervals per block (a block holds BLOCK + 1 nodes).
pub const BLOCK: usize = 1024;
/// Blocks kept at once: 64 × 1025 nodes × 16 bytes = 1 MB, 362 m of the default grid.
pub const MAX_BLOCKS: usize = 64;

/// (y_j, y′_j) at the BLOCK + 1 nodes of one block.
type Block = Arc<[(f64, f64)]>;

/// A [`RandomProfile`] tabulated on a grid of spacing h, cubic Hermite between the nodes (see
/// the module). Evaluation takes `&self`: the blocks are a cache behind a mutex, shared by
/// clones of an FMU instance's terrain (a pure function of the profile, so sharing is sound).
#[derive(Debug)]
pub struct TabulatedProfile {
    profile: RandomProfile,
    /// Grid spacing h (m).
    h: f64,
    blocks: Mutex<HashMap<i64, Block>>,
}

impl Clone for TabulatedProfile {
    fn clone(&self) -> Self {
        TabulatedProfile::with_spacing(self.profile.clone(), self.h)
    }
}

impl PartialEq for TabulatedProfile {
    fn eq(&self, other: &Self) -> bool {
        self.profile == other.profile && self.h.to_bits() == other.h.to_bits()
    }
}

impl TabulatedProfile {
    /// The profile on the default grid, h = 1 / (64 n_max).
    pub fn new(profile: RandomProfile) -> Self {
        let h = 1.0 / (NODES_PER_WAVELENGTH * profile.spec().n_max);
        Self::with_spacing(profile, h)
    }

    /// The profile on a grid of spacing `h` (m, > 0 and finite).
    pub fn with_spacing(profile: RandomProfile, h: f64) -> Self {
        assert!(h.is_finite() && h > 0.0, "grid spacing {h} m");
        TabulatedProfile { profile, h, blocks: Mutex::new(HashMap::new()) }
    }

    /// The exact profile (the harmonic sum) that is tabulated.
    pub fn exact(&self) -> &RandomProfile {
        &self.profile
    }

    /// Grid spacing h (m).
    pub fn spacing(&self) -> f64 {
        self.h
    }

    /// Bounds of the interpolation error against the exact sum, (elevation m, slope m/m):
    /// h⁴/384·M4 and √3/216·h³·M4 with M4 = Σ (2π n_k)⁴ |A_k|, each plus 10⁻¹² Σ|A_k| (resp.
    /// 10⁻¹² Σ 2π n_k |A_k|) for the round-off of the nodes.
    pub fn error_bound(&self) -> (f64, f64) {
        let (mut m4, mut a1, mut k1) = (0.0, 0.0, 0.0);
        for (k, a) in self.profile.wavenumbers().zip(self.profile.amplitudes()) {
            m4 += k.powi(4) * a.abs();
            a1 += a.abs();
            k1 += k * a.abs();
        }
        let h = self.h;
        (h.powi(4) / 384.0 * m4 + 1e-12 * a1, 3f64.sqrt() / 216.0 * h.powi(3) * m4 + 1e-12 * k1)
    }

    /// Nodes j0 … j0 + BLOCK of block `b`: rotation from the first node, the last evaluated
    /// directly (the first node of block b + 1, the same code and the same x), both by
    /// [`RandomProfile::add_by_rotation`].
    fn fill(&self, b: i64) -> Block {
        let j0 = b * BLOCK as i64;
        let mut nodes = vec![(0.0, 0.0); BLOCK + 1];
        let (run, last) = nodes.split_at_mut(BLOCK);
        self.profile.add_by_rotation(j0 as f64 * self.h, self.h, run);
        self.profile.add_by_rotation((j0 + BLOCK as i64) as f64 * self.h, self.h, last);
        nodes.into()
    }

    fn block<'a>(&self, map: &'a mut HashMap<i64, Block>, b: i64) -> &'a Block {
        if !map.contains_key(&b) {
            if map.len() >= MAX_BLOCKS {
                // drop the block farthest from the new one (a vehicle moves on)
                if let Some(&far) = map.keys().max_by_key(|&&k| (k - b).unsigned_abs()) {
                    map.remove(&far);
                }
            }
            map.insert(b, self.fill(b));
        }
        &map[&b]
    }

    /// y(x_i) and dy/dx(x_i) for every x_i of `xs` into `y`, `dy` (one lock for all points).
    pub fn eval_many(&self, xs: &[f64], y: &mut [f64], dy: &mut [f64]) {
        let mut map = self.lock();
        for (i, &x) in xs.iter().enumerate() {
            (y[i], dy[i]) = self.interpolate(&mut map, x);
        }
    }

    /// y(x) and dy/dx(x) at one distance, on any [`Scalar`]: with `x` a dual number carrying
    /// the rate ds/dt = v, the slope carries its time rate y″(x) v (y″ of the interpolant:
    /// linear on each interval, so at a node, where y″ jumps, the rate is that of the interval
    /// to the right). The same bits as [`Self::eval_many`] on `f64`.
    pub fn eval<S: Scalar>(&self, x: S) -> (S, S) {
        self.interpolate(&mut self.lock(), x)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<i64, Block>> {
        // A poisoned lock still holds a consistent map (blocks are inserted whole).
        self.blocks.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The cubic Hermite interpolant and its derivative at `x`, generic over the [`Scalar`]
    /// (constants on the right: the `f64` path is the plain formula's bits).
    #[inline]
    fn interpolate<S: Scalar>(&self, map: &mut HashMap<i64, Block>, x: S) -> (S, S) {
        let u = x / self.h;
        let jf = u.re().floor();
        let t = u - jf;
        let j = jf as i64;
        let (b, l) = (j.div_euclid(BLOCK as i64), j.rem_euclid(BLOCK as i64) as usize);
        let nodes = self.block(map, b);
        let ((y0, d0), (y1, d1)) = (nodes[l], nodes[l + 1]);
        let h = self.h;
        // cubic Hermite basis on [0, 1] and its derivative
        let one = S::from(1.0);
        let t2 = t * t;
        let (h00, h10, h01, h11) = (
            (t * 2.0 + 1.0) * (one - t) * (one - t),
            t * (one - t) * (one - t),
            t2 * (S::from(3.0) - t * 2.0),
            t2 * (t - 1.0),
        );
        let y = h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1;
        let (g00, g10, g11) = ((t2 - t) * 6.0, t2 * 3.0 - t * 4.0 + 1.0, t2 * 3.0 - t * 2.0);
        let dy = g00 * (y0 - y1) / h + g10 * d0 + g11 * d1;
        (y, dy)
    }

    /// The blocks held now (for tests of the bounded cache).
    pub fn blocks_held(&self) -> usize {
        self.blocks.lock().unwrap_or_else(|e| e.into_inner()).len()
    }
}

impl RoadProfile for TabulatedProfile {
    fn eval(&self, x: f64) -> (f64, f64) {
        TabulatedProfile::eval(self, x)
    }

    fn eval_at_offsets(&self, x: f64, offsets: &[f64], y: &mut [f64], dy: &mut [f64]) {
        let mut xs = [0.0; 8];
        if offsets.len() <= xs.len() {
            for (xi, l) in xs.iter_mut().zip(offsets) {
                *xi = x - l;
            }
            self.eval_many(&xs[..offsets.len()], y, dy);
        } else {
            for (i, l) in offsets.iter().enumerate() {
                (y[i], dy[i]) = self.eval(x - l);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::road::{Iso8608Spec, RoadClass};

    fn profile(class: RoadClass, seed: u64) -> RandomProfile {
        RandomProfile::new(Iso8608Spec::class(class, seed)).unwrap()
    }

    /// Against the exact harmonic sum (RandomProfile::eval, N sin_cos per point): the error at
    /// 20 000 points (at nodes, mid-intervals and pseudo-random positions, negative distances
    /// and block edges included) stays within the stated bound, and the bound is tight to within
    /// the triangle inequality (the worst error is not far below it for a single harmonic).
    #[test]
    fn interpolation_error_within_the_stated_bound() {
        for (class, seed) in [(RoadClass::D, 1), (RoadClass::H, 77), (RoadClass::A, 5)] {
            let p = profile(class, seed);
            let tab = TabulatedProfile::new(p.clone());
            let (ey, ed) = tab.error_bound();
            let h = tab.spacing();
            let (mut wy, mut wd) = (0.0f64, 0.0f64);
            let mut state = 0x9e3779b97f4a7c15u64;
            for i in 0..20_000 {
                let x = match i % 4 {
                    0 => (i as f64 - 10_000.0) * h,                    // nodes
                    1 => (i as f64 - 9_000.5) * h,                     // mid-intervals
                    2 => (BLOCK as f64 * (i / 400) as f64 - 0.25) * h, // just before block edges
                    _ => {
                        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                        -30.0 + 200.0 * ((state >> 11) as f64 / (1u64 << 53) as f64)
                    }
                };
                let (y, dy) = RoadProfile::eval(&tab, x);
                let (ye, dye) = p.eval(x);
                wy = wy.max((y - ye).abs());
                wd = wd.max((dy - dye).abs());
            }
            println!(
                "{class:?}: h {h:.3e} m, elevation error {wy:.2e} (bound {ey:.2e}), slope {wd:.2e} (bound {ed:.2e})"
            );
            assert!(wy <= ey, "{class:?}: elevation error {wy:e} > bound {ey:e}");
            assert!(wd <= ed, "{class:?}: slope error {wd:e} > bound {ed:e}");
            // the bound itself is small against the profile: r.m.s. elevation and slope
            let rms = p.spec().rms();
            let slope_rms =
                (p.wavenumbers().zip(p.amplitudes()).map(|(k, a)| 0.5 * (k * a).powi(2)).sum::<f64>()).sqrt();
            assert!(ey < 1e-6 * rms, "{class:?}: {ey:e} vs rms {rms:e}");
            assert!(ed < 1e-4 * slope_rms, "{class:?}: {ed:e} vs slope rms {slope_rms:e}");
        }
    }

    /// One harmonic, A cos(k x + φ), on a coarse grid (16 nodes per wavelength, so that the
    /// interpolation error stands far above round-off): the worst error at mid-intervals over
    /// 40 wavelengths is at most the bound and more than half of it (at a mid-interval the
    /// error is y⁗(ξ)/384 h⁴ with ξ in the interval: the bound is attained near a crest).
    #[test]
    fn single_harmonic_error_close_to_the_bound() {
        let mut spec = Iso8608Spec::class(RoadClass::D, 3);
        spec.n_harmonics = 1;
        let p = RandomProfile::new(spec).unwrap();
        let n1 = p.frequencies().next().unwrap();
        let tab = TabulatedProfile::with_spacing(p.clone(), 1.0 / (16.0 * n1));
        let (ey, ed) = tab.error_bound();
        let h = tab.spacing();
        let (mut wy, mut wd) = (0.0f64, 0.0f64);
        for j in 0..640 {
            let x = (j as f64 + 0.5) * h;
            wy = wy.max((RoadProfile::eval(&tab, x).0 - p.eval(x).0).abs());
            for t in [0.2113, 0.7887] {
                // the slope error peaks near t = 1/2 ± 1/(2√3)
                let xs = (j as f64 + t) * h;
                wd = wd.max((RoadProfile::eval(&tab, xs).1 - p.eval(xs).1).abs());
            }
        }
        println!("one harmonic: elevation {wy:.3e} (bound {ey:.3e}), slope {wd:.3e} (bound {ed:.3e})");
        assert!(wy <= ey && wy > 0.5 * ey, "elevation {wy:e} vs bound {ey:e}");
        assert!(wd <= ed && wd > 0.5 * ed, "slope {wd:e} vs bound {ed:e}");
    }

    #[test]
    fn continuous_across_nodes_and_blocks_and_bit_reproducible() {
        let p = profile(RoadClass::D, 42);
        let a = TabulatedProfile::new(p.clone());
        let h = a.spacing();
        // at a node, the interpolant from either side equals the node's value: C¹
        for j in [1i64, 1023, 1024, 2048, -1, -1024, -1025] {
            let x = j as f64 * h;
            let (yl, dl) = RoadProfile::eval(&a, x - 1e-9 * h);
            let (yr, dr) = RoadProfile::eval(&a, x);
            assert!((yl - yr).abs() < 1e-12 && (dl - dr).abs() < 1e-9, "node {j}: {yl} {yr} {dl} {dr}");
        }
        // blocks filled in another order, or refilled after being dropped: the same bits
        let b = TabulatedProfile::new(p.clone());
        let xs: Vec<f64> = (0..200).map(|i| 3.7 * i as f64 - 100.0).collect();
        let first: Vec<(f64, f64)> = xs.iter().map(|&x| RoadProfile::eval(&a, x)).collect();
        let second: Vec<(f64, f64)> = xs.iter().rev().map(|&x| RoadProfile::eval(&b, x)).collect();
        for (u, v) in first.iter().zip(second.iter().rev()) {
            assert_eq!(u.0.to_bits(), v.0.to_bits());
            assert_eq!(u.1.to_bits(), v.1.to_bits());
        }
        assert!(a.blocks_held() <= MAX_BLOCKS);
        // same seed, another instance: same bits; another seed: another profile
        let c = TabulatedProfile::new(profile(RoadClass::D, 43));
        assert_ne!(RoadProfile::eval(&c, 1.0).0, first[0].0);
    }

    #[test]
    fn offsets_see_the_same_profile_shifted() {
        let tab = TabulatedProfile::new(profile(RoadClass::E, 9));
        let l = [0.0, 0.666, 1.333, 2.0, 2.667];
        let (mut y, mut dy) = ([0.0; 5], [0.0; 5]);
        for x in [0.0, 5.0, 123.4] {
            tab.eval_at_offsets(x, &l, &mut y, &mut dy);
            for i in 0..5 {
                let (yy, dd) = RoadProfile::eval(&tab, x - l[i]);
                assert_eq!((y[i].to_bits(), dy[i].to_bits()), (yy.to_bits(), dd.to_bits()));
            }
        }
    }

    /// On a dual number the real part is the `f64` evaluation bit for bit, and the slope's rate
    /// is p″ v: against the exact profile's y″ = −Σ k² A_k cos(k x + φ_k) within the cubic
    /// Hermite interpolant's error of the second derivative, h²/12 · M4 (M4 = Σ k⁴ |A_k|; the
    /// classical bound for p″ of a C⁴ function, e.g. Birkhoff & Priver 1967, is below it).
    #[test]
    fn dual_evaluation_gives_the_same_values_and_the_slope_rate() {
        use crate::physics::scalar::jet;
        let p = profile(RoadClass::D, 42);
        let tab = TabulatedProfile::new(p.clone());
        let h = tab.spacing();
        let m4: f64 = p.wavenumbers().zip(p.amplitudes()).map(|(k, a)| k.powi(4) * a.abs()).sum();
        let v = 3.5;
        for i in 0..2000 {
            let x = -20.0 + i as f64 * 0.0771;
            let (y, dy) = RoadProfile::eval(&tab, x);
            let (yd, dyd) = tab.eval(jet(x, v));
            assert_eq!((y.to_bits(), dy.to_bits()), (yd.re.to_bits(), dyd.re.to_bits()), "x = {x}");
            // The elevation's rate is the slope times v, up to the round-off of the two forms
            // of the interpolant's derivative (ε (|y_j|/h + |y′_j|) v ≈ 10⁻¹⁴ here).
            assert!((yd.eps - dy * v).abs() <= 1e-12 * v, "x = {x}: {} vs {}", yd.eps, dy * v);
            let exact: f64 = p
                .wavenumbers()
                .zip(p.amplitudes().zip(p.phases()))
                .map(|(k, (a, phi))| -k * k * a * (k * x + phi).cos())
                .sum();
            assert!((dyd.eps - exact * v).abs() <= h * h / 12.0 * m4 * v, "x = {x}: {} vs {}", dyd.eps, exact * v);
        }
    }
}
