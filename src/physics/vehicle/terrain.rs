//! Terrain under each road wheel (Ch. 3.3, 6.3, 6.4; note N18, N19).
//!
//! - `Bump`: the semicircular obstacle of radius r_B. Wheel i is at x_i(t) = x_o + (L_i − L_1)
//!   − X(t) from the bump centre, X(t) = ∫ v_x dt the distance travelled, and sees
//!   y_Ri = sqrt(r_B² − x_i²) for |x_i| < r_B (N18). The profile has infinite slope at its
//!   edges: [`Bump::event_distances`] gives the distances at which a wheel enters, crosses the
//!   centre of, and leaves the bump, so that the integrator stops there.
//! - `Harmonic`: y_Ri = Y w(t − t_0) sin(2π f (t − t_0)), in phase at all wheels (N19), from rest
//!   at t_0; the envelope w is 1, or a raised cosine rising from 0 to 1 over t_ramp.
//! - `Input`: the elevations are supplied from outside (a terrain model).
//! - `Path`: a road profile y(s) of the distance along the path ([`crate::physics::road`]: an
//!   ISO 8608 random profile or a measured table); wheel i at s_i = s_o + X(t) − (L_i − L_1)
//!   sees y(s_i), the same profile under every wheel delayed by the wheel spacing.

use std::sync::Arc;

use super::geometry::N_STATIONS;
use super::ParamError;
use crate::physics::road::{RandomProfile, RoadProfile, TableProfile, TabulatedProfile};

/// Semicircle of radius `r_b` centred at 0, evaluated at signed distance `x` (m).
#[inline]
pub fn semicircle(r_b: f64, x: f64) -> f64 {
    let s = r_b * r_b - x * x;
    if s > 0.0 {
        s.sqrt()
    } else {
        0.0
    }
}

/// The semicircular bump (N18).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bump {
    /// Bump radius r_B (m).
    pub r_b: f64,
    /// Distance from wheel 1's contact point to the bump centre at the start, x_o (m).
    pub x_o: f64,
    /// L_i − L_1 (m): how far wheel i trails wheel 1.
    pub offsets: [f64; N_STATIONS],
}

impl Bump {
    pub fn new(r_b: f64, x_o: f64, l: &[f64; N_STATIONS]) -> Result<Self, ParamError> {
        Self::with_offsets(r_b, x_o, trailing_offsets(l))
    }

    /// The bump seen by contact points trailing the first one by `offsets` (m).
    pub fn with_offsets(r_b: f64, x_o: f64, offsets: [f64; N_STATIONS]) -> Result<Self, ParamError> {
        if !(r_b.is_finite() && r_b > 0.0) {
            return Err(ParamError::range("r_B", r_b, "> 0 m"));
        }
        if !x_o.is_finite() {
            return Err(ParamError::range("x_o", x_o, "finite (m)"));
        }
        Ok(Bump { r_b, x_o, offsets })
    }

    /// Wheel i's position relative to the bump centre after travelling `distance` (m).
    #[inline]
    pub fn wheel_position(&self, i: usize, distance: f64) -> f64 {
        self.x_o + self.offsets[i] - distance
    }

    /// Elevation under each wheel after travelling `distance` (m).
    #[inline]
    pub fn elevations(&self, distance: f64) -> [f64; N_STATIONS] {
        let mut y = [0.0; N_STATIONS];
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = semicircle(self.r_b, self.wheel_position(i, distance));
        }
        y
    }

    /// Rate of the elevation under each wheel at speed `v_x` (m/s): y_Ri = √(r_B² − x_i²) with
    /// ẋ_i = −v_x gives ẏ_Ri = x_i v_x / y_Ri on the bump, 0 off it (infinite at the edges,
    /// where the semicircle is vertical).
    pub fn elevation_rates(&self, distance: f64, v_x: f64) -> [f64; N_STATIONS] {
        let mut dy = [0.0; N_STATIONS];
        for (i, d) in dy.iter_mut().enumerate() {
            let x = self.wheel_position(i, distance);
            let y = semicircle(self.r_b, x);
            if y > 0.0 {
                *d = x * v_x / y;
            }
        }
        dy
    }

    /// Time rate of the slope along the path under each wheel at speed `v_x` (1/s; the slope
    /// dy_Ri/dX = x_i / y_Ri, X the distance travelled): from y_Ri = √(r_B² − x_i²) (N18) and
    /// ẋ_i = −v_x, d/dt (x_i / y_Ri) = −v_x (y_Ri² + x_i²) / y_Ri³ = −r_B² v_x / y_Ri³ on the
    /// bump, 0 off it (where the slope is 0; infinite at the edges).
    pub fn slope_rates(&self, distance: f64, v_x: f64) -> [f64; N_STATIONS] {
        let mut rate = [0.0; N_STATIONS];
        for (r, y) in rate.iter_mut().zip(self.elevations(distance)) {
            if y > 0.0 {
                *r = -self.r_b * self.r_b * v_x / (y * y * y);
            }
        }
        rate
    }

    /// Distances travelled at which some wheel is at the bump's entry edge, centre or exit
    /// edge (x_i = +r_B, 0, −r_B), ascending.
    pub fn event_distances(&self) -> [f64; 3 * N_STATIONS] {
        let mut d = [0.0; 3 * N_STATIONS];
        for i in 0..N_STATIONS {
            let c = self.x_o + self.offsets[i];
            d[3 * i] = c - self.r_b;
            d[3 * i + 1] = c;
            d[3 * i + 2] = c + self.r_b;
        }
        d.sort_by(f64::total_cmp);
        d
    }
}

/// L_i − L_1 (m): how far wheel i trails wheel 1.
pub fn trailing_offsets(l: &[f64; N_STATIONS]) -> [f64; N_STATIONS] {
    let mut offsets = [0.0; N_STATIONS];
    for i in 0..N_STATIONS {
        offsets[i] = l[i] - l[0];
    }
    offsets
}

/// A road profile along the path: the random one tabulated on a grid (cubic Hermite between
/// exact nodes, filled as the wheels advance; [`TabulatedProfile`]), shared by the wheels.
#[derive(Debug, Clone, PartialEq)]
pub enum PathProfile {
    Random(TabulatedProfile),
    Table(TableProfile),
}

/// A road profile y(s) under contact points trailing the first one by fixed offsets: point i
/// at s_i = s_o + X − offsets[i] after travelling X.
#[derive(Debug, Clone, PartialEq)]
pub struct PathTerrain {
    /// Shared between copies of an instance (FMU states): the profile is immutable (the random
    /// profile's grid is a cache of a pure function of it).
    profile: Arc<PathProfile>,
    /// s_o: the profile distance under the first point at the start (m).
    pub s_o: f64,
    pub offsets: [f64; N_STATIONS],
}

impl PathTerrain {
    /// A random profile under points trailing by `offsets` (m), first point at `s_o` (m).
    pub fn random(profile: RandomProfile, s_o: f64, offsets: [f64; N_STATIONS]) -> Result<Self, ParamError> {
        Self::check(s_o, &offsets)?;
        let tab = TabulatedProfile::new(profile);
        Ok(PathTerrain { profile: Arc::new(PathProfile::Random(tab)), s_o, offsets })
    }

    /// A measured profile under points trailing by `offsets` (m), first point at `s_o` (m).
    pub fn table(table: TableProfile, s_o: f64, offsets: [f64; N_STATIONS]) -> Result<Self, ParamError> {
        Self::check(s_o, &offsets)?;
        Ok(PathTerrain { profile: Arc::new(PathProfile::Table(table)), s_o, offsets })
    }

    fn check(s_o: f64, offsets: &[f64; N_STATIONS]) -> Result<(), ParamError> {
        if !s_o.is_finite() {
            return Err(ParamError::range("x_start", s_o, "finite (m)"));
        }
        if let Some(o) = offsets.iter().find(|o| !o.is_finite()) {
            return Err(ParamError::range("offset", *o, "finite (m)"));
        }
        Ok(())
    }

    pub fn profile(&self) -> &PathProfile {
        &self.profile
    }

    /// Elevation (m) and slope dy/ds under every point after travelling `distance` (m).
    #[inline]
    pub fn eval(&self, distance: f64) -> ([f64; N_STATIONS], [f64; N_STATIONS]) {
        let s = self.s_o + distance;
        let (mut y, mut dy) = ([0.0; N_STATIONS], [0.0; N_STATIONS]);
        match &*self.profile {
            PathProfile::Random(tab) => tab.eval_at_offsets(s, &self.offsets, &mut y, &mut dy),
            PathProfile::Table(t) => t.eval_at_offsets(s, &self.offsets, &mut y, &mut dy),
        }
        (y, dy)
    }
}

/// Harmonic terrain in phase at all wheels (N19).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Amplitude Y (m).
    pub y: f64,
    /// Frequency f (Hz).
    pub f: f64,
    /// Time at which the excitation starts from zero (s).
    pub t_0: f64,
    /// Duration t_ramp (s) of the raised-cosine amplitude envelope
    /// w(τ) = (1 − cos(π τ / t_ramp)) / 2 for 0 ≤ τ = t − t_0 < t_ramp, 1 after; 0: no envelope.
    pub t_ramp: f64,
}

impl Harmonic {
    pub fn new(y: f64, f: f64, t_0: f64) -> Result<Self, ParamError> {
        if !y.is_finite() {
            return Err(ParamError::range("Y", y, "finite (m)"));
        }
        if !(f.is_finite() && f >= 0.0) {
            return Err(ParamError::range("f", f, ">= 0 Hz"));
        }
        Ok(Harmonic { y, f, t_0, t_ramp: 0.0 })
    }

    /// The same terrain with its amplitude rising over `t_ramp` (s, finite, >= 0; 0: at once).
    pub fn with_ramp(self, t_ramp: f64) -> Result<Self, ParamError> {
        if !(t_ramp.is_finite() && t_ramp >= 0.0) {
            return Err(ParamError::range("t_ramp", t_ramp, "finite, >= 0 s"));
        }
        Ok(Harmonic { t_ramp, ..self })
    }

    /// The envelope w and its rate dw/dt at time `t`, while it rises (`None` once it is 1).
    #[inline]
    fn envelope(&self, t: f64) -> Option<(f64, f64)> {
        let tau = t - self.t_0;
        if self.t_ramp <= 0.0 || tau >= self.t_ramp {
            return None;
        }
        let a = std::f64::consts::PI / self.t_ramp;
        let x = a * tau.max(0.0);
        Some((0.5 * (1.0 - x.cos()), 0.5 * a * x.sin()))
    }

    /// Elevation (the same under every wheel) at time `t` (s).
    #[inline]
    pub fn elevation(&self, t: f64) -> f64 {
        let y = self.y * (2.0 * std::f64::consts::PI * self.f * (t - self.t_0)).sin();
        match self.envelope(t) {
            Some((w, _)) => w * y,
            None => y,
        }
    }

    /// Rate of the elevation at time `t`: 2π f Y cos(2π f (t − t_0)), times w, plus w' Y sin(…)
    /// while the envelope rises.
    pub fn elevation_rate(&self, t: f64) -> f64 {
        let w = 2.0 * std::f64::consts::PI * self.f;
        let rate = w * self.y * (w * (t - self.t_0)).cos();
        match self.envelope(t) {
            Some((e, de)) => e * rate + de * self.y * (w * (t - self.t_0)).sin(),
            None => rate,
        }
    }
}

/// Terrain elevations from outside, linear over a communication step:
/// y_Ri(t) = y[i] + dy[i] (t − t_c).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadInput {
    pub t_c: f64,
    pub y: [f64; N_STATIONS],
    pub dy: [f64; N_STATIONS],
}

impl RoadInput {
    pub const FLAT: RoadInput = RoadInput { t_c: 0.0, y: [0.0; N_STATIONS], dy: [0.0; N_STATIONS] };

    #[inline]
    pub fn at(&self, t: f64) -> [f64; N_STATIONS] {
        let mut y = self.y;
        for (y, dy) in y.iter_mut().zip(&self.dy) {
            *y += dy * (t - self.t_c);
        }
        y
    }
}

/// Which terrain the wheels see.
#[derive(Debug, Clone, PartialEq)]
pub enum Terrain {
    Input,
    Bump(Bump),
    Harmonic(Harmonic),
    Path(PathTerrain),
}

impl Terrain {
    /// Elevations under the wheels at time `t` after travelling `distance`.
    #[inline(always)]
    pub fn elevations(&self, t: f64, distance: f64, input: &RoadInput) -> [f64; N_STATIONS] {
        match self {
            Terrain::Input => input.at(t),
            Terrain::Bump(b) => b.elevations(distance),
            Terrain::Harmonic(h) => [h.elevation(t); N_STATIONS],
            Terrain::Path(p) => p.eval(distance).0,
        }
    }

    /// Rates of [`Terrain::elevations`] at forward speed `v_x`.
    pub fn elevation_rates(&self, t: f64, distance: f64, v_x: f64, input: &RoadInput) -> [f64; N_STATIONS] {
        match self {
            Terrain::Input => input.dy,
            Terrain::Bump(b) => b.elevation_rates(distance, v_x),
            Terrain::Harmonic(h) => [h.elevation_rate(t); N_STATIONS],
            Terrain::Path(p) => p.eval(distance).1.map(|s| s * v_x),
        }
    }
}

/// Forward motion over one communication step: v_x(t) = v_c + a_c (t − t_c) (an input,
/// linear over the step), so the distance travelled X(t) is exactly quadratic in time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    pub t_c: f64,
    /// Distance travelled at t_c (m).
    pub x_c: f64,
    /// Forward speed at t_c (m/s).
    pub v_c: f64,
    /// Forward acceleration over the step (m/s²).
    pub a_c: f64,
}

impl Drive {
    /// Distance travelled at time `t`.
    #[inline]
    pub fn distance(&self, t: f64) -> f64 {
        let tau = t - self.t_c;
        self.x_c + tau * (self.v_c + 0.5 * self.a_c * tau)
    }

    /// Forward speed at time `t`.
    #[inline]
    pub fn speed(&self, t: f64) -> f64 {
        self.v_c + self.a_c * (t - self.t_c)
    }

    /// Every time in (t_c, t_c + h) at which the distance travelled equals one of `marks` (at
    /// most [`Crossings::CAPACITY`]/2 of them), ascending — the breakpoints of the step
    /// (distance events become time events because the speed is known over the step).
    pub fn crossing_times(&self, h: f64, marks: &[f64]) -> Crossings {
        assert!(2 * marks.len() <= Crossings::CAPACITY, "too many distance marks");
        let mut out = Crossings::default();
        for &m in marks {
            // x_c + v τ + ½ a τ² = m  ⇔  ½ a τ² + v τ − (m − x_c) = 0.
            let c = self.x_c - m;
            let (a, b) = (0.5 * self.a_c, self.v_c);
            let mut push = |tau: f64| {
                if tau > 0.0 && tau < h && tau.is_finite() {
                    out.push(self.t_c + tau);
                }
            };
            if a.abs() * h <= 1e-12 * b.abs().max(1e-300) || a == 0.0 {
                // Constant speed: a mark ahead within reach of the step (no division else).
                if -c * b > 0.0 && c.abs() < (b * h).abs() {
                    push(-c / b);
                }
            } else {
                let disc = b * b - 4.0 * a * c;
                if disc >= 0.0 {
                    // Numerically stable roots.
                    let s = disc.sqrt();
                    let qq = -0.5 * (b + s.copysign(b));
                    if qq != 0.0 {
                        push(c / qq);
                        push(qq / a);
                    } else {
                        push(0.0);
                    }
                }
            }
        }
        out.sort_dedup();
        out
    }
}

/// Breakpoint times of a step, ascending, without allocation (a step computes them anew).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossings {
    times: [f64; Crossings::CAPACITY],
    len: usize,
}

impl Crossings {
    /// Two crossings (a speed reversal) of each of the bump's 3 marks per wheel.
    pub const CAPACITY: usize = 6 * N_STATIONS;

    fn push(&mut self, t: f64) {
        self.times[self.len] = t;
        self.len += 1;
    }

    fn sort_dedup(&mut self) {
        let v = &mut self.times[..self.len];
        v.sort_unstable_by(f64::total_cmp);
        let mut n = 0;
        for i in 0..v.len() {
            if n == 0 || (v[i] - v[n - 1]).abs() > 1e-12 * v[i].abs().max(1.0) {
                v[n] = v[i];
                n += 1;
            }
        }
        self.len = n;
    }
}

impl Default for Crossings {
    fn default() -> Self {
        Crossings { times: [0.0; Crossings::CAPACITY], len: 0 }
    }
}

impl std::ops::Deref for Crossings {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.times[..self.len]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: [f64; 5] = [0.362, 1.028, 1.695, 2.362, 3.029];

    #[test]
    fn each_wheel_sees_the_bump_at_its_own_position() {
        let b = Bump::new(0.2032, 2.5, &L).unwrap();
        // Wheel 1 is over the centre after 2.5 m; wheel 5 after 2.5 + (3.029 − 0.362) = 5.167 m.
        let y = b.elevations(2.5);
        assert!((y[0] - 0.2032).abs() < 1e-15);
        assert_eq!(y[4], 0.0);
        let y = b.elevations(5.167);
        assert!((y[4] - 0.2032).abs() < 1e-12);
        assert_eq!(y[0], 0.0);
        // Half-way up the front face of wheel 3's bump.
        let x3 = 2.5 + (1.695 - 0.362) - 0.1;
        assert!((b.elevations(x3)[2] - (0.2032f64.powi(2) - 0.01).sqrt()).abs() < 1e-12);
    }

    /// The slope's rate against a central difference of the slope (the elevation's rate at unit
    /// speed, x_i / y_Ri) over the distance, times the speed: on both faces of the bump, near
    /// its centre and off it.
    #[test]
    fn slope_rates_match_differences_of_the_slope() {
        let b = Bump::new(0.2032, 2.5, &L).unwrap();
        let slope = |d: f64| b.elevation_rates(d, 1.0);
        let (v, h) = (4.17, 1e-6);
        for d in [2.35, 2.45, 2.5, 2.62, 2.68, 3.9, 4.0] {
            let (up, down, exact) = (slope(d + h), slope(d - h), b.slope_rates(d, v));
            for i in 0..N_STATIONS {
                let fd = (up[i] - down[i]) / (2.0 * h) * v;
                assert!(
                    (exact[i] - fd).abs() <= 1e-6 * fd.abs() + 1e-9,
                    "d = {d}, wheel {}: {} vs {fd}",
                    i + 1,
                    exact[i]
                );
            }
        }
        // Wheel 1 over the centre: the curvature 1/r_B, the slope's rate −v/r_B.
        assert!((b.slope_rates(2.5, v)[0] + v / 0.2032).abs() < 1e-12);
        assert_eq!(b.slope_rates(2.0, v), [0.0; N_STATIONS]);
    }

    #[test]
    fn event_distances_are_entry_centre_exit_of_every_wheel() {
        let b = Bump::new(0.3048, 2.5, &L).unwrap();
        let d = b.event_distances();
        assert!((d[0] - (2.5 - 0.3048)).abs() < 1e-12);
        assert!((d[14] - (2.5 + 2.667 + 0.3048)).abs() < 1e-12);
        assert!(d.windows(2).all(|w| w[0] <= w[1]));
    }

    #[test]
    fn crossing_times_for_constant_and_varying_speed() {
        let dr = Drive { t_c: 1.0, x_c: 2.0, v_c: 4.17, a_c: 0.0 };
        let t = dr.crossing_times(0.2, &[2.5, 2.0, 10.0]);
        assert_eq!(t.len(), 1);
        assert!((t[0] - (1.0 + 0.5 / 4.17)).abs() < 1e-15);
        let dr = Drive { t_c: 0.0, x_c: 0.0, v_c: 1.0, a_c: 2.0 };
        // x = τ + τ² = 0.75 at τ = 0.5.
        let t = dr.crossing_times(1.0, &[0.75]);
        assert_eq!(t.len(), 1);
        assert!((t[0] - 0.5).abs() < 1e-15);
        assert!((dr.distance(t[0]) - 0.75).abs() < 1e-15);
        // Decelerating through a mark and back: two crossings.
        let dr = Drive { t_c: 0.0, x_c: 0.0, v_c: 1.0, a_c: -2.0 };
        let t = dr.crossing_times(1.0, &[0.1875]);
        assert_eq!(t.len(), 2, "{t:?}");
        assert!((t[0] - 0.25).abs() < 1e-14 && (t[1] - 0.75).abs() < 1e-14, "{t:?}");
    }

    #[test]
    fn harmonic_ramp_is_the_raised_cosine_envelope() {
        let (y, f, t_0, t_r) = (0.05, 3.0, 0.5, 2.0);
        let h = Harmonic::new(y, f, t_0).unwrap().with_ramp(t_r).unwrap();
        let w = 2.0 * std::f64::consts::PI * f;
        for k in 0..=400 {
            let tau = 3.0 * k as f64 / 400.0;
            // closed form: Y (1 - cos(pi tau / t_r)) / 2 sin(w tau) while tau < t_r, then Y sin(w tau)
            let (e, de) = if tau < t_r {
                let x = std::f64::consts::PI * tau / t_r;
                ((1.0 - x.cos()) / 2.0, std::f64::consts::PI / (2.0 * t_r) * x.sin())
            } else {
                (1.0, 0.0)
            };
            let want = y * e * (w * tau).sin();
            let want_rate = y * (de * (w * tau).sin() + e * w * (w * tau).cos());
            assert!((h.elevation(t_0 + tau) - want).abs() < 1e-15, "tau = {tau}");
            assert!((h.elevation_rate(t_0 + tau) - want_rate).abs() < 1e-13, "tau = {tau}");
        }
        // the rate is the derivative of the elevation (central difference), across the ramp's end too
        for tau in [0.3, 1.0, 1.999, 2.0, 2.4] {
            let d = 1e-6;
            let fd = (h.elevation(t_0 + tau + d) - h.elevation(t_0 + tau - d)) / (2.0 * d);
            assert!((fd - h.elevation_rate(t_0 + tau)).abs() < 1e-7, "tau = {tau}: {fd}");
        }
        // continuous at the ramp's end, and the same as the terrain without a ramp after it
        let plain = Harmonic::new(y, f, t_0).unwrap();
        assert!((h.elevation(t_0 + t_r - 1e-12) - plain.elevation(t_0 + t_r)).abs() < 1e-11);
        assert_eq!(h.elevation(t_0 + 2.7), plain.elevation(t_0 + 2.7));
        assert_eq!(h.elevation_rate(t_0 + 2.7), plain.elevation_rate(t_0 + 2.7));
        // t_ramp = 0 is the terrain without a ramp, bit for bit
        let zero = plain.with_ramp(0.0).unwrap();
        for t in [0.5, 0.51, 0.7, 1.3] {
            assert_eq!(zero.elevation(t).to_bits(), plain.elevation(t).to_bits());
            assert_eq!(zero.elevation_rate(t).to_bits(), plain.elevation_rate(t).to_bits());
        }
        assert!(plain.with_ramp(-1.0).is_err() && plain.with_ramp(f64::NAN).is_err());
    }

    #[test]
    fn harmonic_starts_from_zero_in_phase() {
        let h = Harmonic::new(0.025, 2.0, 0.5).unwrap();
        assert_eq!(h.elevation(0.5), 0.0);
        assert!((h.elevation(0.625) - 0.025).abs() < 1e-15);
    }
}
