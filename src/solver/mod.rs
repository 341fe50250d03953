//! Integrators for the strut, isolator and vehicle ODEs, knowing nothing of FMI.
//!
//! - [`Method::DormandPrince`]: explicit Runge–Kutta 5(4) with PI step control and its
//!   4th-order continuous extension, for the non-stiff incompressible and linear-spring models;
//! - [`Method::Rosenbrock`]: RODAS4 (Hairer–Wanner), a stiffly accurate, L-stable Rosenbrock
//!   method of order 4(3) with an analytic or finite-difference Jacobian, a dense LU and its
//!   3rd-order continuous extension, for the stiff compressible-fluid strut;
//! - [`Method::Rk4`]: classical fixed-step Runge–Kutta (the thesis's method).
//!
//! Why these, and not a crate: see `docs/integrators.md`. In short, co-simulation needs
//! "report the state exactly at t_end, atomically, with the step size carried across calls, the
//! whole state plain f64s, and never step blindly across an input breakpoint"; the Rust ODE
//! crates own their loop and state, so the coupling is ours and the methods are short.
//!
//! A system is an [`OdeSystem`] of fixed dimension `N`; the integration state is a
//! [`SolverState`] (the reported point, the front of the integration with the continuous
//! extension of its last step, step-size memory) that is `Copy`, serialisable to plain f64s,
//! and advanced by [`SolverState::integrate_to`], which commits only on success. For a system
//! unchanged since the previous call ([`Settings::same_system`]) the last step runs past the
//! call's end with its natural size and the state there is interpolated.

// `!(x > 0.0)` is deliberate throughout: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod dopri5;
mod rk4;
mod rodas;

use nalgebra::{Const, DimMin};
use std::convert::Infallible;
use std::fmt;

/// Time for `x`, moving at `rate`, to reach `edge`: the building block of
/// [`OdeSystem::step_limit`] predictions. Never below `floor` (a kink approached ever more
/// slowly must not stall the integrator); `floor` when `x` sits on the edge and moves; infinite
/// when it moves away or not at all.
#[inline]
pub fn time_to_edge(x: f64, rate: f64, edge: f64, floor: f64) -> f64 {
    let d = edge - x;
    if d * rate > 0.0 {
        (d / rate).max(floor)
    } else if d == 0.0 && rate != 0.0 {
        floor
    } else {
        f64::INFINITY
    }
}

/// A first-order ODE y' = f(t, y) of dimension `N`.
pub trait OdeSystem<const N: usize> {
    /// Why the right-hand side could not be evaluated (the state left the model's domain).
    type Error: Clone + fmt::Debug;

    /// Evaluate f(t, y) into `dy`. Must not allocate. An error rejects the trial step (the
    /// integrator retries with a smaller step, and reports the error when it cannot).
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) -> Result<(), Self::Error>;

    /// Typical magnitude of each component (absolute tolerance `rtol · scale`; also sizes the
    /// finite-difference increments of the Jacobian).
    fn scales(&self) -> [f64; N];

    /// Magnitudes to which the relative tolerance applies at (t, y): the local error of
    /// component i must stay below `rtol · m_i`. Default `scale_i + |y_i|`. A system overrides
    /// it when an error is better judged on a derived quantity (the isolator judges its mass
    /// coordinates by the strut's relative motion, whose small values matter).
    fn error_magnitudes(&self, _t: f64, y: &[f64; N], m: &mut [f64; N]) {
        let s = self.scales();
        for i in 0..N {
            m[i] = s[i] + y[i].abs();
        }
    }

    /// Analytic Jacobian ∂f/∂y at (t, y) into `jac[i][j] = ∂f_i/∂y_j`, if the system has one
    /// (`true`); the Rosenbrock method otherwise takes forward differences (N evaluations).
    fn jacobian(&self, _t: f64, _y: &[f64; N], _jac: &mut [[f64; N]; N]) -> bool {
        false
    }

    /// Longest step the system advises from (t, y) with derivative `dy`: a prediction of the
    /// time to the next kink of f in y (a friction band edge, a stop contact), so that a step
    /// does not straddle it unseen (error estimators can be fooled by a kink near a step's
    /// end). Default: no limit.
    fn step_limit(&self, _t: f64, _y: &[f64; N], _dy: &[f64; N]) -> f64 {
        f64::INFINITY
    }

    /// First time strictly after `t` at which f has a jump or kink in t (input breakpoints).
    /// Steps end exactly there; the last stage of such a step sees the left limit.
    fn next_breakpoint(&self, _t: f64) -> Option<f64> {
        None
    }
}

/// Integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    DormandPrince,
    Rosenbrock,
    Rk4,
}

/// Integrator settings (not part of the state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub method: Method,
    /// Relative tolerance of the error-controlled methods.
    pub rtol: f64,
    /// Largest step of the error-controlled methods, s.
    pub h_max: f64,
    /// Internal step of [`Method::Rk4`], s.
    pub h_rk4: f64,
    /// Work budget of one `integrate_to` call: at most this many evaluations of the right-hand
    /// side (an RK4 step costs 4, a Dormand–Prince step 6, a RODAS4 step 6 plus N + 2 when it
    /// forms a new Jacobian). A call that needs more fails with
    /// [`SolveError::TooManySteps`] before it starts (RK4; a step longer than the budget's
    /// steps of `h_max`) or when the budget is spent, so that its work is bounded whatever the
    /// step, stop time and parameters.
    pub max_evals: u64,
    /// The system is the same function as in the previous call (no input changed, or the
    /// inputs are the exact continuation of the previous ones). Then the integration continues
    /// from its front (the end of the last step, which may lie beyond the previous call's end)
    /// with the derivative there, and the error-controlled methods let their last step run past
    /// `t_end` with its natural size, reporting the state at `t_end` from the method's
    /// continuous extension. When false the front is discarded and the integration restarts at
    /// the reported point (t, y), landing exactly on `t_end`.
    pub same_system: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            method: Method::DormandPrince,
            rtol: 1e-6,
            h_max: f64::INFINITY,
            h_rk4: 1e-4,
            max_evals: DEFAULT_MAX_EVALS,
            same_system: false,
        }
    }
}

/// Default of [`Settings::max_evals`], and the strut's and isolator's default
/// `solver.max_evaluations`: ≈ 0.1 s of work for them (their evaluations cost ≈ 0.1–0.3 µs;
/// the vehicle's, 10× more, default to 20 000 in its modelDescription), while a communication
/// step of the default experiments needs at most a few hundred, and RK4 below the compressible
/// strut's stability limit (h_rk4 < 7.6e-7 s) 53 000 per 10 ms.
pub const DEFAULT_MAX_EVALS: u64 = 100_000;

/// Why a call exceeds its work budget ([`SolveError::TooManySteps`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Overrun {
    /// RK4 would need `steps` steps of at most `h_rk4` (found before any work).
    Rk4 { t_end: f64, steps: f64, h_rk4: f64 },
    /// An error-controlled method would need at least `steps` steps of at most `h_max` (found
    /// before any work).
    HMax { t_end: f64, steps: f64, h_max: f64 },
    /// The budget was spent at step size `h`; `stiff`: Hairer's stiffness test of the explicit
    /// method held over the last steps, with the estimate h·ρ of the step times the dominant
    /// eigenvalue (stability-limited above ≈ 3.3).
    Spent { t_end: f64, steps: u64, h: f64, stiff: Option<f64> },
}

/// Why an integration failed; the caller's state is unchanged.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveError<E> {
    /// The system reported leaving its domain at time `t` and no smaller step avoids it.
    Domain { t: f64, error: E },
    /// The state or its derivative became non-finite at time `t`.
    NonFinite { t: f64 },
    /// The step size fell below the resolution of time at `t`.
    StepSizeUnderflow { t: f64, h: f64 },
    /// The call needs more work than [`Settings::max_evals`] allows.
    TooManySteps { t: f64, budget: u64, overrun: Overrun },
    /// `t_end` is before the current time or not finite, or settings are invalid.
    InvalidRequest(String),
}

impl<E: fmt::Display> fmt::Display for SolveError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Domain { t, error } => write!(f, "at t = {t} s: {error}"),
            SolveError::NonFinite { t } => {
                write!(f, "at t = {t} s: the state became non-finite (diverged)")
            }
            SolveError::StepSizeUnderflow { t, h } => {
                write!(f, "at t = {t} s: integrator step size {h:e} s fell below the time resolution")
            }
            SolveError::TooManySteps { t, budget, overrun } => overrun_message(f, *t, *budget, overrun),
            SolveError::InvalidRequest(m) => f.write_str(m),
        }
    }
}

/// The message of [`SolveError::TooManySteps`]: why, and what the user can do.
fn overrun_message(f: &mut fmt::Formatter<'_>, t: f64, budget: u64, o: &Overrun) -> fmt::Result {
    const RAISE: &str = "or raise the work budget solver.max_evaluations";
    let what = format!("the work budget of {budget} right-hand-side evaluations per call");
    match *o {
        Overrun::Rk4 { t_end, steps, h_rk4 } => write!(
            f,
            "the step from t = {t} s to t = {t_end} s is too long for RK4 at solver.h_rk4 = {h_rk4} s: it needs \
             {} steps, beyond {what}; use communication steps of at most {} s, the adaptive method, {RAISE}",
            short(steps),
            short((budget / 4) as f64 * h_rk4)
        ),
        Overrun::HMax { t_end, steps, h_max } => write!(
            f,
            "the step from t = {t} s to t = {t_end} s needs at least {} integrator steps of at most \
             solver.h_max = {h_max} s, beyond {what}; use communication steps of at most {} s, a larger \
             solver.h_max, {RAISE}",
            short(steps),
            short((budget / 6) as f64 * h_max)
        ),
        Overrun::Spent { t_end, steps, h, stiff: Some(hl) } => write!(
            f,
            "at t = {t} s, short of t = {t_end} s: {what} is spent after {steps} steps, the last of {h:.3e} s: \
             the problem is stiff for the explicit method at this tolerance (its step size is limited by \
             stability, h·ρ ≈ {hl:.2}, not by accuracy; look for a stiffness or a mass far from its design \
             value); use the Rosenbrock method where the model offers it (solver.method = adaptive with the \
             compressible fluid), shorter communication steps, {RAISE}"
        ),
        Overrun::Spent { t_end, steps, h, stiff: None } => write!(
            f,
            "at t = {t} s, short of t = {t_end} s: {what} is spent after {steps} steps, the last of {h:.3e} s; use \
             shorter communication steps {RAISE}"
        ),
    }
}

/// `x` with 4 significant digits, in plain notation where that is short.
fn short(x: f64) -> String {
    if (1e-3..1e7).contains(&x.abs()) {
        let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.3e}")
    }
}

/// The work done so far in one call against [`Settings::max_evals`], and Hairer's stiffness
/// test of the explicit method over its accepted steps (*Solving ODEs II*, IV.2, as in DOPRI5:
/// h·ρ > 3.25 on 15 accepted steps in a row, cleared by 6 in a row below).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Work {
    pub budget: u64,
    pub used: u64,
    pub steps: u64,
    stiff_run: u32,
    nonstiff_run: u32,
    pub h_rho: f64,
}

impl Work {
    pub fn new(budget: u64) -> Self {
        Work { budget, used: 0, steps: 0, stiff_run: 0, nonstiff_run: 0, h_rho: 0.0 }
    }

    /// Account for a step of `evals` evaluations from `t` (step size `h`), or the error when
    /// the budget does not cover it.
    #[inline]
    pub fn take<E>(&mut self, evals: u64, t: f64, t_end: f64, h: f64) -> Result<(), SolveError<E>> {
        if evals > self.budget - self.used {
            let stiff = (self.stiff_run >= 15).then_some(self.h_rho);
            return Err(SolveError::TooManySteps {
                t,
                budget: self.budget,
                overrun: Overrun::Spent { t_end, steps: self.steps, h, stiff },
            });
        }
        self.used += evals;
        self.steps += 1;
        Ok(())
    }

    /// Record the stiffness estimate h·ρ of an accepted explicit step.
    #[inline]
    pub fn stiffness(&mut self, h_rho: f64) {
        if h_rho > 3.25 {
            self.nonstiff_run = 0;
            self.stiff_run = self.stiff_run.saturating_add(1);
            self.h_rho = h_rho;
        } else {
            self.nonstiff_run += 1;
            if self.nonstiff_run >= 6 {
                self.stiff_run = 0;
            }
        }
    }
}

/// Counters (diagnostics only; not part of the serialised state).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    pub steps: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
    pub jacobians: u64,
    /// Calls answered from the continuous extension of a step taken earlier (no step).
    pub interpolated_calls: u64,
}

/// Which continuous extension [`Dense`] holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DenseKind {
    /// None: the front is the reported point.
    None,
    /// Dormand–Prince's 4th-order extension (Hairer's DOPRI5 `CONTD5`).
    DormandPrince,
    /// RODAS4's 3rd-order extension (Hairer's RODAS `CONTRO`).
    Rosenbrock,
}

impl DenseKind {
    fn code(self) -> f64 {
        match self {
            DenseKind::None => 0.0,
            DenseKind::DormandPrince => 1.0,
            DenseKind::Rosenbrock => 2.0,
        }
    }
    fn from_code(c: f64) -> Option<Self> {
        match c {
            0.0 => Some(DenseKind::None),
            1.0 => Some(DenseKind::DormandPrince),
            2.0 => Some(DenseKind::Rosenbrock),
            _ => None,
        }
    }
}

/// Continuous extension of the last step [t0, t0 + h]: with θ = (t − t0)/h,
/// y(t) = c0 + θ (c1 + (1−θ) (c2 + θ (c3 + (1−θ) c4))), c0 = y(t0) and c1 = y(t0 + h) − y(t0)
/// (Hairer's form for DOPRI5's `CONTD5`; RODAS's `CONTRO` is the same with c4 = 0 once its
/// (1−θ) y0 + θ y1 is written y0 + θ (y1 − y0), which keeps a constant component exactly
/// constant).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dense<const N: usize> {
    pub kind: DenseKind,
    pub t0: f64,
    pub h: f64,
    pub c: [[f64; N]; 5],
}

impl<const N: usize> Dense<N> {
    pub const NONE: Dense<N> = Dense { kind: DenseKind::None, t0: 0.0, h: 0.0, c: [[0.0; N]; 5] };

    /// y(t) for t in the step, into `out`.
    #[inline]
    pub fn eval(&self, t: f64, out: &mut [f64; N]) {
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        let c = &self.c;
        for i in 0..N {
            out[i] = c[0][i] + th * (c[1][i] + th1 * (c[2][i] + th * (c[3][i] + th1 * c[4][i])));
        }
    }
}

impl<const N: usize> Dense<N> {
    /// dy_i/dt at t in the step: the derivative of the extension's polynomial in θ, / h.
    #[inline]
    pub fn rate(&self, t: f64, i: usize) -> f64 {
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        let c = &self.c;
        let g = c[2][i] + th * (c[3][i] + th1 * c[4][i]);
        let dg = c[3][i] + (th1 - th) * c[4][i];
        let q = c[1][i] + th1 * g;
        let dq = -g + th1 * dg;
        (q + th * dq) / self.h
    }

    /// y_i(t) for t in the step.
    #[inline]
    pub fn value(&self, t: f64, i: usize) -> f64 {
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        let c = &self.c;
        c[0][i] + th * (c[1][i] + th1 * (c[2][i] + th * (c[3][i] + th1 * c[4][i])))
    }
}

/// Sees the trajectory of a call as it is integrated, without changing it: the continuous
/// extension of every accepted step, and first of the earlier step a continued call starts in,
/// so that the pieces cover the call's whole interval (t, t_end] in time order (the last may
/// run past t_end). A model samples its trajectory with it (the vehicle's ride filters). Pieces
/// of a call that fails are seen too: an observer commits what it saw only if the call succeeds.
pub trait StepObserver<const N: usize> {
    /// Whether pieces are wanted (false: the methods skip building them).
    fn active(&self) -> bool {
        true
    }
    /// Whether the step [t0, t1] is wanted (false: its piece is not built); default all.
    #[inline]
    fn wants(&self, _t0: f64, _t1: f64) -> bool {
        true
    }
    /// The piece [piece.t0, piece.t0 + piece.h]: Dormand–Prince's 4th-order and RODAS4's
    /// 3rd-order extension, RK4's quadratic through y0, y1 with the slope f(y0) at y0.
    fn piece(&mut self, piece: &Dense<N>);
}

/// No observer.
impl<const N: usize> StepObserver<N> for () {
    #[inline]
    fn active(&self) -> bool {
        false
    }
    #[inline]
    fn piece(&mut self, _: &Dense<N>) {}
}

/// The integration state: the reported point (t, y), the front of the integration (t_f, y_f)
/// with the continuous extension of the step that reached it, and the step-size controller's
/// memory.
///
/// The front is where the last accepted step ended; t ≤ t_f. When t < t_f the reported state
/// y was interpolated in that step (the system being the same across calls, the last step ran
/// past the call's end). When t = t_f, y = y_f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverState<const N: usize> {
    /// Reported time, s.
    pub t: f64,
    /// Reported state, at `t`.
    pub y: [f64; N],
    /// Step size to try next (0: not yet known, estimated at the next call), s.
    pub h: f64,
    /// PI controller memory (Dormand–Prince: previous accepted error).
    pub err_old: f64,
    /// Gustafsson controller memory (Rosenbrock: previous accepted step and error).
    pub h_acc: f64,
    pub err_acc: f64,
    /// Front of the integration (end of the last accepted step), s; ≥ `t`.
    pub t_f: f64,
    /// State at the front.
    pub y_f: [f64; N],
    /// Continuous extension of the step that ended at `t_f` (valid when t < t_f).
    pub dense: Dense<N>,
    /// Counters (not serialised, not compared meaningfully).
    pub stats: Stats,
    /// f(t_f, y_f) when known from the last step (serialised: a restored state must continue
    /// bit-identically, and recomputing it with the next call's system need not give the same
    /// bits).
    pub f_cache: Option<[f64; N]>,
    /// The system's step limit at the front ([`OdeSystem::step_limit`] at (t_f, y_f,
    /// f_cache)) when `f_cache` is known (serialised with it).
    pub limit_cache: f64,
}

/// Number of f64 in [`SolverState::to_f64s`] besides the 8 vectors of length N (y, y_f,
/// f_cache and the 5 dense coefficients).
pub const STATE_HEADER_LEN: usize = 11;

/// Length of [`SolverState::to_f64s`] for dimension `n`.
pub const fn state_image_len(n: usize) -> usize {
    STATE_HEADER_LEN + 8 * n
}

impl<const N: usize> SolverState<N> {
    pub fn new(t: f64, y: [f64; N]) -> Self {
        SolverState {
            t,
            y,
            h: 0.0,
            err_old: 1e-4,
            h_acc: 0.0,
            err_acc: 1e-2,
            t_f: t,
            y_f: y,
            dense: Dense::NONE,
            stats: Stats::default(),
            f_cache: None,
            limit_cache: f64::INFINITY,
        }
    }

    /// Plain-f64 image: `[t, h, err_old, h_acc, err_acc, t_f, dense kind, dense t0, dense h,
    /// f_cache known (0/1), limit_cache, y, y_f, f_cache, dense c0 … c4]` (each vector N
    /// long; an unknown f_cache and an absent extension are written as zeros; an infinite
    /// step limit as −1).
    pub fn to_f64s(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(state_image_len(N));
        v.extend_from_slice(&[
            self.t,
            self.h,
            self.err_old,
            self.h_acc,
            self.err_acc,
            self.t_f,
            self.dense.kind.code(),
            self.dense.t0,
            self.dense.h,
            self.f_cache.is_some() as u8 as f64,
            if self.limit_cache.is_finite() { self.limit_cache } else { -1.0 },
        ]);
        v.extend_from_slice(&self.y);
        v.extend_from_slice(&self.y_f);
        v.extend_from_slice(&self.f_cache.unwrap_or([0.0; N]));
        for c in &self.dense.c {
            v.extend_from_slice(c);
        }
        v
    }

    /// Inverse of [`SolverState::to_f64s`]; `None` if the length is wrong, a value is
    /// non-finite or out of range, or the front is inconsistent with the reported point.
    pub fn from_f64s(v: &[f64]) -> Option<Self> {
        if v.len() != state_image_len(N) || !v.iter().all(|x| x.is_finite()) {
            return None;
        }
        if v[1] < 0.0 || v[2] <= 0.0 || v[3] < 0.0 || v[4] <= 0.0 {
            return None;
        }
        let vec_at = |k: usize| {
            let mut a = [0.0; N];
            a.copy_from_slice(&v[STATE_HEADER_LEN + k * N..STATE_HEADER_LEN + (k + 1) * N]);
            a
        };
        let (t, t_f) = (v[0], v[5]);
        let kind = DenseKind::from_code(v[6])?;
        let (t0, hd) = (v[7], v[8]);
        let f_known = match v[9] {
            0.0 => false,
            1.0 => true,
            _ => return None,
        };
        let limit_cache = match v[10] {
            -1.0 => f64::INFINITY,
            x if x >= 0.0 => x,
            _ => return None,
        };
        let mut dense = Dense { kind, t0, h: hd, c: [[0.0; N]; 5] };
        for (k, c) in dense.c.iter_mut().enumerate() {
            *c = vec_at(3 + k);
        }
        let (y, y_f) = (vec_at(0), vec_at(1));
        // The front: at the reported point, or ahead of it inside the extended step.
        let consistent = if t_f == t { y_f == y } else { t_f > t && kind != DenseKind::None && hd > 0.0 && t0 <= t };
        if !consistent {
            return None;
        }
        Some(SolverState {
            t,
            y,
            h: v[1],
            err_old: v[2],
            h_acc: v[3],
            err_acc: v[4],
            t_f,
            y_f,
            dense,
            stats: Stats::default(),
            f_cache: f_known.then(|| vec_at(2)),
            limit_cache,
        })
    }

    /// True when the front lies ahead of the reported point with an extension covering it.
    #[inline]
    fn has_front_ahead(&self) -> bool {
        self.t_f > self.t && self.dense.kind != DenseKind::None && self.dense.t0 <= self.t
    }

    /// Forget the front: the integration restarts at the reported point.
    #[inline]
    fn restart_at_reported(&mut self) {
        self.t_f = self.t;
        self.y_f = self.y;
        self.f_cache = None;
        self.dense.kind = DenseKind::None;
    }

    /// Integrate from `self.t` to exactly `t_end`. On success the reported state is at `t_end`
    /// (stepped onto, or interpolated in a step that ran past it, see
    /// [`Settings::same_system`]); on error the state is unchanged (the work is done on a copy
    /// and committed at the end).
    pub fn integrate_to<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        settings: &Settings,
        t_end: f64,
    ) -> Result<(), SolveError<S::Error>>
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        match self.integrate_to_checked(sys, settings, t_end, |_| Ok::<(), Infallible>(()))? {
            Ok(()) => Ok(()),
            Err(never) => match never {},
        }
    }

    /// [`SolverState::integrate_to`], committing only when `accept` approves the state
    /// reported at `t_end` (a model checking that its outputs can be evaluated there, say);
    /// `accept`'s value is passed on. On `Err` or `Ok(Err(_))` the state is unchanged.
    pub fn integrate_to_checked<S: OdeSystem<N>, T, R>(
        &mut self,
        sys: &S,
        settings: &Settings,
        t_end: f64,
        accept: impl FnOnce(&[f64; N]) -> Result<T, R>,
    ) -> Result<Result<T, R>, SolveError<S::Error>>
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        self.integrate_to_observed(sys, settings, t_end, accept, &mut ())
    }

    /// [`SolverState::integrate_to_checked`] with an observer of the trajectory
    /// ([`StepObserver`]); the integration is the same bits with or without one.
    pub fn integrate_to_observed<S: OdeSystem<N>, T, R, O: StepObserver<N>>(
        &mut self,
        sys: &S,
        settings: &Settings,
        t_end: f64,
        accept: impl FnOnce(&[f64; N]) -> Result<T, R>,
        obs: &mut O,
    ) -> Result<Result<T, R>, SolveError<S::Error>>
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        if !(t_end.is_finite() && t_end >= self.t) {
            return Err(SolveError::InvalidRequest(format!(
                "cannot integrate from t = {} s to t = {} s",
                self.t, t_end
            )));
        }
        let ok_tol = settings.rtol > 0.0 && settings.rtol < 1.0 && settings.h_max > 0.0;
        if !ok_tol || !(settings.method != Method::Rk4 || (settings.h_rk4 > 0.0 && settings.h_rk4.is_finite())) {
            return Err(SolveError::InvalidRequest(format!(
                "invalid integrator settings: rtol = {}, h_max = {}, h_rk4 = {}",
                settings.rtol, settings.h_max, settings.h_rk4
            )));
        }
        if t_end == self.t {
            return Ok(accept(&self.y));
        }
        // Continue from the front only for the same system, and only from a front that is
        // consistent with the reported point (a caller may have moved `t` to its own clock).
        let keep_front = settings.same_system
            && settings.method != Method::Rk4
            && (self.has_front_ahead() || (self.t_f == self.t && self.y_f == self.y));
        if keep_front && self.has_front_ahead() && obs.active() && obs.wants(self.t, self.t_f) {
            obs.piece(&self.dense);
        }
        if keep_front && self.t_f >= t_end {
            // Inside the step taken earlier: nothing to integrate.
            let mut y = self.y_f;
            if self.t_f != t_end {
                self.dense.eval(t_end, &mut y);
            }
            let verdict = accept(&y);
            if verdict.is_ok() {
                self.t = t_end;
                self.y = y;
                self.stats.interpolated_calls += 1;
            }
            return Ok(verdict);
        }
        let mut work = *self;
        if !keep_front {
            work.restart_at_reported();
        }
        // The last step may run past t_end (to a breakpoint at most) when the next call is
        // expected to continue it.
        let run_past = settings.same_system && settings.method != Method::Rk4;
        let mut budget = Work::new(settings.max_evals);
        if let Some(overrun) = lower_bound_overrun(settings, t_end - work.t_f, t_end) {
            return Err(SolveError::TooManySteps { t: work.t_f, budget: settings.max_evals, overrun });
        }
        // Split at breakpoints: within a segment f is smooth in t.
        while work.t_f < t_end {
            let t0 = work.t_f;
            // A breakpoint within the time resolution of the front has been reached (a system
            // recomputing its breakpoints each call may place one a few ulps off).
            let mut bp = sys.next_breakpoint(t0);
            while let Some(b) = bp {
                if b - t0 > h_min(t0) {
                    break;
                }
                bp = sys.next_breakpoint(b);
            }
            let (seg_end, is_bp) = match bp {
                Some(b) if b <= t_end || run_past => (b, true),
                None if run_past => (f64::INFINITY, false),
                _ => (t_end, false),
            };
            let seg =
                Segment { end: seg_end, t_last_stage: if is_bp { seg_end.next_down() } else { seg_end }, t_out: t_end };
            match settings.method {
                Method::DormandPrince => dopri5::integrate(&mut work, sys, settings, seg, &mut budget, obs)?,
                Method::Rosenbrock => rodas::integrate(&mut work, sys, settings, seg, &mut budget, obs)?,
                Method::Rk4 => rk4::integrate(&mut work, sys, settings, seg, &mut budget, obs)?,
            }
        }
        if work.t_f == t_end {
            work.y = work.y_f;
            work.dense.kind = DenseKind::None;
        } else {
            work.dense.eval(t_end, &mut work.y);
        }
        work.t = t_end;
        let verdict = accept(&work.y);
        if verdict.is_ok() {
            *self = work;
        }
        Ok(verdict)
    }
}

/// The call's work before it starts: RK4 needs ceil(span/h_rk4) steps, an error-controlled
/// method at least span/h_max; beyond the budget the call would fail anyway once it is spent
/// (so this refuses nothing that could succeed), and refusing up front bounds the work of any
/// step length and keeps the RK4 step count from overflowing.
fn lower_bound_overrun(settings: &Settings, span: f64, t_end: f64) -> Option<Overrun> {
    let budget = settings.max_evals as f64;
    match settings.method {
        Method::Rk4 => {
            let steps = rk4::steps_for(span, settings.h_rk4);
            (4.0 * steps > budget).then_some(Overrun::Rk4 { t_end, steps, h_rk4: settings.h_rk4 })
        }
        // A landing step may be stretched by 1e-4 beyond h_max (`plan_step`).
        _ => {
            let steps = (span / (1.0001 * settings.h_max)).floor();
            (6.0 * steps > budget).then_some(Overrun::HMax { t_end, steps, h_max: settings.h_max })
        }
    }
}

/// A stretch of time on which f is smooth; a stage at its end is evaluated at `t_last_stage`
/// (the left limit when the end is a breakpoint). The method steps until its front reaches
/// `t_out` (the call's end) or the segment's end, whichever comes first; a segment may end
/// after `t_out` (or never: `end` = ∞) when the last step may run past the call's end.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Segment {
    pub end: f64,
    pub t_last_stage: f64,
    pub t_out: f64,
}

impl Segment {
    /// Where the method stops stepping: once its front is at or beyond this time.
    #[inline]
    pub fn stop(&self) -> f64 {
        self.end.min(self.t_out)
    }

    /// Time of a stage at `t + c·h`, kept inside the segment (`landing`: this step ends at the
    /// segment end).
    #[inline]
    pub fn stage_time(&self, t: f64, c: f64, h: f64, landing: bool) -> f64 {
        if landing && c == 1.0 {
            self.t_last_stage
        } else {
            (t + c * h).min(self.t_last_stage)
        }
    }
}

/// RMS norm of `e` weighted by `rtol · max(m0, m1)` (error magnitudes at both ends of a step).
#[inline]
pub(crate) fn error_norm<const N: usize>(e: &[f64; N], m0: &[f64; N], m1: &[f64; N], rtol: f64) -> f64 {
    let mut acc = 0.0;
    for i in 0..N {
        let r = e[i] / (rtol * m0[i].max(m1[i]));
        acc += r * r;
    }
    (acc / N as f64).sqrt()
}

/// `x^p` for x > 0 to about 1e-7 relative, for the step-size controllers: they need no
/// accuracy, only determinism, and libm's pow would cost as much as the model's own
/// transcendental functions.
#[inline]
pub(crate) fn pow_fast(x: f64, p: f64) -> f64 {
    use std::f64::consts::{LN_2, LOG2_E, SQRT_2};
    if !(x.is_normal() && x > 0.0) {
        return x.powf(p);
    }
    // ln x = e ln 2 + ln m, m in [1/√2, √2), ln m = 2 atanh((m − 1)/(m + 1)).
    let bits = x.to_bits();
    let mut e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    if m > SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    let u = (m - 1.0) / (m + 1.0);
    let u2 = u * u;
    const L: [f64; 5] = [1.0, 1.0 / 3.0, 1.0 / 5.0, 1.0 / 7.0, 1.0 / 9.0];
    let ln_m = 2.0 * u * (L[0] + u2 * (L[1] + u2 * (L[2] + u2 * (L[3] + u2 * L[4]))));
    let y = p * (e as f64 * LN_2 + ln_m);
    if !(y.abs() < 700.0) {
        return y.exp();
    }
    // e^y = 2^k e^r, |r| ≤ ln2/2 (truncating conversion: `round` is a libm call on baseline
    // x86-64).
    let k = (y * LOG2_E + if y >= 0.0 { 0.5 } else { -0.5 }) as i64;
    let r = y - k as f64 * LN_2;
    const C: [f64; 8] = [1.0, 1.0, 1.0 / 2.0, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 720.0, 1.0 / 5040.0];
    let er = C[0] + r * (C[1] + r * (C[2] + r * (C[3] + r * (C[4] + r * (C[5] + r * (C[6] + r * C[7]))))));
    er * f64::from_bits(((k + 1023) as u64) << 52)
}

/// A state component below `FLUSH · scale` is set to exactly 0 when a step is accepted: a
/// motion decaying towards rest would otherwise pass through subnormal numbers, whose
/// arithmetic is up to ~100× slower on common CPUs, and never reach rest. The change is 94
/// orders of magnitude below the absolute tolerance (rtol · scale); a state at exact rest
/// (f = 0 there) then stays there exactly.
pub(crate) const FLUSH: f64 = 1e-100;

/// Flush the components of `y` below `FLUSH · scale` to 0 (see [`FLUSH`]).
#[inline]
pub(crate) fn flush_tiny<const N: usize>(y: &mut [f64; N], scales: &[f64; N]) {
    for i in 0..N {
        if y[i].abs() < FLUSH * scales[i] {
            y[i] = 0.0;
        }
    }
}

/// The step size collapsed at (t, y): when the system leaves its domain just ahead (a
/// prescribed motion driving it out, say), report that instead of the bare underflow.
pub(crate) fn underflow<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> SolveError<S::Error> {
    let mut d = [0.0; N];
    let probe = 1e-9 * t.abs().max(1.0);
    match sys.rhs(t + probe, y, &mut d) {
        Err(error) => SolveError::Domain { t, error },
        Ok(()) => SolveError::StepSizeUnderflow { t, h },
    }
}

/// The size of the next trial step of an error-controlled method, shared by Dormand–Prince and
/// RODAS4: `h` capped by `h_max`, shortened (not the proposal) by the system's kink prediction
/// `limit`, and stretched to land on the segment end when it nearly reaches it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StepPlan {
    /// The controller's proposal after the h_max cap (what the next step starts from).
    pub h: f64,
    /// The step actually tried.
    pub hs: f64,
    /// The step ends exactly at the segment end.
    pub landing: bool,
}

/// Plan the next trial step from (t, y); an error when the proposal fell below [`h_min`]
/// (the last domain error if a rejected trial left one, else [`underflow`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn plan_step<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    h: f64,
    h_max: f64,
    limit: f64,
    seg_end: f64,
    last_error: &mut Option<S::Error>,
) -> Result<StepPlan, SolveError<S::Error>> {
    let h = h.min(h_max);
    if h < h_min(t) {
        return Err(match last_error.take() {
            Some(error) => SolveError::Domain { t, error },
            None => underflow(sys, t, y, h),
        });
    }
    let rem = seg_end - t;
    let h_try = h.min(limit.max(h_min(t)));
    let landing = h_try * 1.0001 >= rem;
    let hs = if landing { rem } else { h_try };
    Ok(StepPlan { h, hs, landing })
}

/// Smallest step allowed at time `t`.
#[inline]
pub(crate) fn h_min(t: f64) -> f64 {
    1e-14 * t.abs().max(1e-3)
}

#[cfg(test)]
mod tests;
