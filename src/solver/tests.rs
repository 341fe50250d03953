use super::*;

/// Harmonic oscillator with forcing: y'' + y = cos(2t), y(0) = 1, y'(0) = 0;
/// exact y = (4/3) cos t − (1/3) cos 2t.
struct Forced;
impl OdeSystem<2> for Forced {
    type Error = ();
    fn rhs(&self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), ()> {
        dy[0] = y[1];
        dy[1] = -y[0] + (2.0 * t).cos();
        Ok(())
    }
    fn scales(&self) -> [f64; 2] {
        [1.0, 1.0]
    }
}
fn forced_exact(t: f64) -> f64 {
    4.0 / 3.0 * t.cos() - (2.0 * t).cos() / 3.0
}

/// Prothero–Robinson: y' = −λ (y − cos t) − sin t, exact y = cos t; stiff for large λ.
struct Prothero(f64);
impl OdeSystem<1> for Prothero {
    type Error = ();
    fn rhs(&self, t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
        dy[0] = -self.0 * (y[0] - t.cos()) - t.sin();
        Ok(())
    }
    fn scales(&self) -> [f64; 1] {
        [1.0]
    }
}

/// y' = 1 for t ≥ t_b, 0 before; optionally announcing the breakpoint. Domain: y < y_max.
struct Ramp {
    t_b: f64,
    announce: bool,
    y_max: f64,
}
impl OdeSystem<1> for Ramp {
    type Error = &'static str;
    fn rhs(&self, t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), &'static str> {
        if y[0] >= self.y_max {
            return Err("y beyond y_max");
        }
        dy[0] = if t >= self.t_b { 1.0 } else { 0.0 };
        Ok(())
    }
    fn scales(&self) -> [f64; 1] {
        [1.0]
    }
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        (self.announce && self.t_b > t).then_some(self.t_b)
    }
}

/// y' = −y: decays towards rest at 0 forever.
struct Decay;
impl OdeSystem<1> for Decay {
    type Error = ();
    fn rhs(&self, _t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
        dy[0] = -y[0];
        Ok(())
    }
    fn scales(&self) -> [f64; 1] {
        [1.0]
    }
}

fn settings(method: Method, rtol: f64) -> Settings {
    Settings { method, rtol, h_rk4: 1e-3, ..Settings::default() }
}

#[test]
fn adaptive_methods_meet_tolerance_on_a_smooth_problem() {
    for (method, tol) in [
        (Method::DormandPrince, 1e-6),
        (Method::DormandPrince, 1e-9),
        (Method::Rosenbrock, 1e-6),
        (Method::Rosenbrock, 1e-9),
    ] {
        let mut st = SolverState::new(0.0, [1.0, 0.0]);
        st.integrate_to(&Forced, &settings(method, tol), 10.0).unwrap();
        assert_eq!(st.t, 10.0);
        let err = (st.y[0] - forced_exact(10.0)).abs();
        assert!(err < 50.0 * tol, "{method:?} rtol {tol}: error {err:e}");
        // And not absurdly over-resolved: a global error well above round-off.
        assert!(st.stats.steps < if tol > 1e-7 { 400 } else { 2000 }, "{method:?}: {} steps", st.stats.steps);
    }
}

#[test]
fn rk4_is_fourth_order() {
    let run = |h: f64| {
        let mut st = SolverState::new(0.0, [1.0, 0.0]);
        let s = Settings { method: Method::Rk4, h_rk4: h, ..Settings::default() };
        st.integrate_to(&Forced, &s, 5.0).unwrap();
        assert_eq!(st.stats.steps, (5.0 / h).round() as u64);
        (st.y[0] - forced_exact(5.0)).abs()
    };
    let (e1, e2) = (run(0.05), run(0.025));
    let order = (e1 / e2).log2();
    assert!((order - 4.0).abs() < 0.2, "observed order {order}");
}

#[test]
fn rk4_subdivides_each_call_into_equal_steps_landing_exactly() {
    let mut st = SolverState::new(0.0, [1.0, 0.0]);
    let s = Settings { method: Method::Rk4, h_rk4: 1e-3, ..Settings::default() };
    st.integrate_to(&Forced, &s, 0.01).unwrap();
    assert_eq!(st.stats.steps, 10); // 0.01/0.001 is 10.000000000000002 in floating point
    st.integrate_to(&Forced, &s, 0.0173).unwrap();
    assert_eq!(st.stats.steps, 18); // ceil(7.3) = 8 more
    assert_eq!(st.t, 0.0173);
}

#[test]
fn rosenbrock_is_efficient_on_a_stiff_problem_where_explicit_is_not() {
    let sys = Prothero(1e6);
    let mut st = SolverState::new(0.0, [1.0]);
    st.integrate_to(&sys, &settings(Method::Rosenbrock, 1e-6), 10.0).unwrap();
    assert!((st.y[0] - 10f64.cos()).abs() < 1e-5, "y = {}", st.y[0]);
    assert!(st.stats.steps < 300, "{} steps", st.stats.steps);
    // Dormand–Prince is stability-limited to h ≈ 3.3/λ: it needs ~ 3e5 steps per second.
    let mut st = SolverState::new(0.0, [1.0]);
    let s = Settings { max_evals: 300_000, ..settings(Method::DormandPrince, 1e-6) };
    assert!(matches!(st.integrate_to(&sys, &s, 1.0), Err(SolveError::TooManySteps { .. })));
    assert_eq!(st.t, 0.0, "failed call must not advance the state");
}

#[test]
fn call_intervals_do_not_change_the_result() {
    for (method, same_system) in [
        (Method::DormandPrince, false),
        (Method::Rosenbrock, false),
        (Method::DormandPrince, true),
        (Method::Rosenbrock, true),
    ] {
        let s = Settings { same_system, ..settings(method, 1e-8) };
        let mut one = SolverState::new(0.0, [1.0, 0.0]);
        one.integrate_to(&Forced, &s, 7.3).unwrap();
        let mut many = SolverState::new(0.0, [1.0, 0.0]);
        for i in 1..=730 {
            many.integrate_to(&Forced, &s, i as f64 * 0.01).unwrap();
        }
        let mut odd = SolverState::new(0.0, [1.0, 0.0]);
        let mut t: f64 = 0.0;
        let mut k = 0;
        while t < 7.3 {
            t = (t + [0.0073, 0.031, 0.0011][k % 3]).min(7.3);
            odd.integrate_to(&Forced, &s, t).unwrap();
            k += 1;
        }
        assert_eq!((many.t, odd.t), (7.3, 7.3));
        let ex = forced_exact(7.3);
        for st in [&one, &many, &odd] {
            assert!((st.y[0] - ex).abs() < 1e-6, "{method:?}: {}", st.y[0] - ex);
        }
    }
}

#[test]
fn breakpoints_are_not_stepped_across() {
    for method in [Method::DormandPrince, Method::Rosenbrock, Method::Rk4] {
        let sys = Ramp { t_b: 0.3, announce: true, y_max: f64::INFINITY };
        let mut st = SolverState::new(0.0, [0.0]);
        st.integrate_to(&sys, &settings(method, 1e-6), 1.0).unwrap();
        // The ramp is integrated exactly (piecewise polynomial of degree 1).
        assert!((st.y[0] - 0.7).abs() < 1e-12, "{method:?}: {}", st.y[0]);
        assert_eq!(st.stats.rejected, 0, "{method:?}");
        // A breakpoint exactly at t_end: the next call starts on the right-hand side.
        let mut st = SolverState::new(0.0, [0.0]);
        st.integrate_to(&sys, &settings(method, 1e-6), 0.3).unwrap();
        assert_eq!(st.y[0], 0.0, "{method:?}");
        st.integrate_to(&sys, &settings(method, 1e-6), 0.5).unwrap();
        assert!((st.y[0] - 0.2).abs() < 1e-12, "{method:?}");
    }
    // Without announcing it, the error control still copes but must reject steps.
    let sys = Ramp { t_b: 0.3, announce: false, y_max: f64::INFINITY };
    let mut st = SolverState::new(0.0, [0.0]);
    st.h = 0.1;
    st.integrate_to(&sys, &settings(Method::DormandPrince, 1e-6), 1.0).unwrap();
    assert!((st.y[0] - 0.7).abs() < 1e-5);
    assert!(st.stats.rejected > 0);
}

#[test]
fn leaving_the_domain_is_reported_and_the_state_is_kept() {
    for (method, same_system) in [
        (Method::DormandPrince, false),
        (Method::Rosenbrock, false),
        (Method::Rk4, false),
        (Method::DormandPrince, true),
        (Method::Rosenbrock, true),
    ] {
        let sys = Ramp { t_b: 0.0, announce: false, y_max: 0.5 };
        let s = Settings { same_system, ..settings(method, 1e-6) };
        let mut st = SolverState::new(0.0, [0.0]);
        st.integrate_to(&sys, &s, 0.25).unwrap();
        let saved = st;
        match st.integrate_to(&sys, &s, 1.0) {
            Err(SolveError::Domain { t, error }) => {
                assert_eq!(error, "y beyond y_max");
                assert!(t > 0.25 && t <= 0.5 + 1e-9, "{method:?}: at {t}");
            }
            other => panic!("{method:?}: {other:?}"),
        }
        assert_eq!(st, saved, "{method:?}");
        // Still usable afterwards.
        st.integrate_to(&sys, &s, 0.4).unwrap();
        assert!((st.y[0] - 0.4).abs() < 1e-12);
    }
}

#[test]
fn state_round_trips_through_plain_f64s() {
    for (method, same_system) in [
        (Method::DormandPrince, false),
        (Method::DormandPrince, true),
        (Method::Rosenbrock, true),
        (Method::Rk4, false),
    ] {
        let s = Settings { same_system, ..settings(method, 1e-6) };
        let mut a = SolverState::new(0.0, [1.0, 0.0]);
        a.integrate_to(&Forced, &s, 1.234).unwrap();
        if same_system {
            assert!(a.t_f > a.t, "{method:?}: the last step ran past the call's end");
        }
        let img = a.to_f64s();
        assert_eq!(img.len(), state_image_len(2));
        let mut b = SolverState::<2>::from_f64s(&img).unwrap();
        assert_eq!(b.to_f64s(), img);
        for k in 1..=100 {
            let t = 1.234 + k as f64 * 0.0177;
            a.integrate_to(&Forced, &s, t).unwrap();
            b.integrate_to(&Forced, &s, t).unwrap();
        }
        assert_eq!(a.y, b.y, "{method:?}: restored state must continue bit-identically");
        assert_eq!((a.h, a.t_f, a.y_f), (b.h, b.t_f, b.y_f));
        assert!(SolverState::<2>::from_f64s(&img[..img.len() - 1]).is_none());
        let mut bad = img.clone();
        bad[STATE_HEADER_LEN] = f64::NAN;
        assert!(SolverState::<2>::from_f64s(&bad).is_none());
        let mut bad = img.clone();
        bad[1] = -1.0;
        assert!(SolverState::<2>::from_f64s(&bad).is_none());
        // A front behind the reported point, or ahead of it without an extension.
        let mut bad = img.clone();
        bad[5] = bad[0] - 0.1;
        assert!(SolverState::<2>::from_f64s(&bad).is_none());
        let mut bad = img.clone();
        bad[5] = bad[0] + 0.1;
        bad[6] = 0.0;
        assert!(SolverState::<2>::from_f64s(&bad).is_none());
        let mut bad = img.clone();
        bad[6] = 3.0;
        assert!(SolverState::<2>::from_f64s(&bad).is_none());
        let mut bad = img;
        bad[10] = -2.0;
        assert!(SolverState::<2>::from_f64s(&bad).is_none());
    }
}

/// The continuous extensions, sampled at 1 ms calls far shorter than the natural step, stay
/// within the tolerance of the exact solution; most calls take no step at all.
#[test]
fn continuous_extension_meets_tolerance_between_steps() {
    for (method, tol, max_steps) in [
        (Method::DormandPrince, 1e-6, 400),
        (Method::DormandPrince, 1e-9, 2000),
        (Method::Rosenbrock, 1e-6, 400),
        (Method::Rosenbrock, 1e-9, 2000),
    ] {
        let s = Settings { same_system: true, ..settings(method, tol) };
        let mut st = SolverState::new(0.0, [1.0, 0.0]);
        let mut worst: f64 = 0.0;
        for k in 1..=10_000 {
            let t = k as f64 * 1e-3;
            st.integrate_to(&Forced, &s, t).unwrap();
            assert_eq!(st.t, t);
            assert!(st.t_f >= t);
            worst = worst.max((st.y[0] - forced_exact(t)).abs());
        }
        assert!(worst < 5.0 * tol, "{method:?} rtol {tol}: worst error {worst:e}");
        assert!(st.stats.steps < max_steps, "{method:?}: {} steps", st.stats.steps);
        assert!(
            st.stats.interpolated_calls > 10_000 - st.stats.steps,
            "{method:?}: {} calls interpolated",
            st.stats.interpolated_calls
        );
    }
}

/// Without `same_system` the front is discarded: the call restarts from the reported point
/// exactly as a fresh state with the same controller memory would.
#[test]
fn a_changed_system_restarts_from_the_reported_point() {
    for method in [Method::DormandPrince, Method::Rosenbrock] {
        let cont = Settings { same_system: true, ..settings(method, 1e-6) };
        let mut st = SolverState::new(0.0, [1.0, 0.0]);
        st.integrate_to(&Forced, &cont, 0.5).unwrap();
        assert!(st.t_f > 0.5, "{method:?}");
        let mut fresh = SolverState::new(st.t, st.y);
        (fresh.h, fresh.err_old, fresh.h_acc, fresh.err_acc) = (st.h, st.err_old, st.h_acc, st.err_acc);
        let changed = settings(method, 1e-6);
        st.integrate_to(&Forced, &changed, 0.75).unwrap();
        fresh.integrate_to(&Forced, &changed, 0.75).unwrap();
        assert_eq!(st.y, fresh.y, "{method:?}");
        // Landed exactly: no front ahead.
        assert_eq!((st.t_f, st.y_f), (0.75, st.y), "{method:?}");
    }
}

/// The front never passes a breakpoint nor runs a step longer than h_max.
#[test]
fn the_front_stops_at_breakpoints_and_respects_h_max() {
    for method in [Method::DormandPrince, Method::Rosenbrock] {
        let sys = Ramp { t_b: 0.3, announce: true, y_max: f64::INFINITY };
        let s = Settings { same_system: true, h_max: 0.05, ..settings(method, 1e-6) };
        let mut st = SolverState::new(0.0, [0.0]);
        for k in 1..=100 {
            let t = k as f64 * 0.01;
            st.integrate_to(&sys, &s, t).unwrap();
            if t < 0.3 {
                assert!(st.t_f <= 0.3, "{method:?}: front {} past the breakpoint", st.t_f);
            }
            assert!(st.t_f - t < 0.05 && st.dense.h <= 0.05, "{method:?}");
            let exact = (t - 0.3).max(0.0);
            assert!((st.y[0] - exact).abs() < 1e-12, "{method:?}: {} at {t}", st.y[0]);
        }
        assert_eq!(st.stats.rejected, 0, "{method:?}");
    }
}
/// A state the caller refuses at t_end is not committed, whether the call stepped or only
/// interpolated; an accepted one is, and the caller's value is passed on.
#[test]
fn a_refused_reported_state_is_not_committed() {
    let s = Settings { same_system: true, ..settings(Method::DormandPrince, 1e-6) };
    let mut st = SolverState::new(0.0, [1.0, 0.0]);
    st.integrate_to(&Forced, &s, 0.1).unwrap();
    let saved = st;
    // Stepping (past the front) and interpolating (inside it) calls.
    for t_end in [saved.t_f + 0.2, 0.5 * (saved.t + saved.t_f)] {
        let r = st.integrate_to_checked(&Forced, &s, t_end, |y| Err::<(), f64>(y[0]));
        assert!(matches!(r, Ok(Err(_))), "{r:?}");
        assert_eq!(st, saved);
    }
    let t_end = 0.5 * (saved.t + saved.t_f);
    let v = st.integrate_to_checked(&Forced, &s, t_end, |y| Ok::<f64, ()>(y[0]));
    assert_eq!(v, Ok(Ok(st.y[0])));
    assert_eq!(st.t, t_end);
    assert!((st.y[0] - forced_exact(t_end)).abs() < 1e-5);
}

/// A decaying motion reaches exact rest instead of passing through subnormal numbers (whose
/// arithmetic is slow): e^(−t) would be subnormal for t in 708 … 745 s.
#[test]
fn a_decaying_state_comes_exactly_to_rest() {
    for (method, same_system) in [
        (Method::DormandPrince, true),
        (Method::DormandPrince, false),
        (Method::Rosenbrock, true),
        (Method::Rk4, false),
    ] {
        let s = Settings { same_system, h_max: 0.5, h_rk4: 0.05, ..settings(method, 1e-6) };
        let mut st = SolverState::new(0.0, [1.0]);
        for k in 1..=800 {
            st.integrate_to(&Decay, &s, k as f64).unwrap();
            let y = st.y[0];
            assert!(y == 0.0 || y.is_normal(), "{method:?} at {k} s: {y:e}");
            assert!((y - (-(k as f64)).exp()).abs() < 1e-5, "{method:?} at {k} s: {y:e}");
        }
        assert_eq!(st.y[0], 0.0, "{method:?}");
        if same_system {
            assert!(st.f_cache.is_none_or(|f| f == [0.0]), "{method:?}");
        }
    }
}

#[test]
fn invalid_requests_are_rejected() {
    let mut st = SolverState::new(1.0, [1.0, 0.0]);
    let s = settings(Method::DormandPrince, 1e-6);
    assert!(matches!(st.integrate_to(&Forced, &s, 0.5), Err(SolveError::InvalidRequest(_))));
    assert!(matches!(st.integrate_to(&Forced, &s, f64::NAN), Err(SolveError::InvalidRequest(_))));
    let bad = Settings { rtol: 0.0, ..s };
    assert!(matches!(st.integrate_to(&Forced, &bad, 2.0), Err(SolveError::InvalidRequest(_))));
    let bad = Settings { method: Method::Rk4, h_rk4: 0.0, ..s };
    assert!(matches!(st.integrate_to(&Forced, &bad, 2.0), Err(SolveError::InvalidRequest(_))));
    st.integrate_to(&Forced, &s, 1.0).unwrap();
    assert_eq!(st.stats.steps, 0);
}

#[test]
fn controller_power_is_accurate_enough() {
    for &x in &[1e-12, 3.7e-5, 0.01, 0.5, 0.99, 1.0, 1.7, 42.0, 1e9] {
        for &p in &[0.17, 0.04, 0.25, 0.5] {
            let (a, b) = (pow_fast(x, p), x.powf(p));
            assert!((a / b - 1.0).abs() < 1e-6, "{x}^{p}: {a} vs {b}");
        }
    }
    assert_eq!(pow_fast(0.0, 0.25), 0.0);
}

/// The work of one call is bounded by `max_evals` whatever the span: RK4 refuses a span
/// needing more steps before any work (its step count, 1e24 here, beyond 2^64, is not
/// saturated), the error-controlled methods refuse one needing more than the budget's steps of
/// h_max, and stop when the budget is spent; the state is unchanged.
#[test]
fn work_per_call_is_bounded_by_the_budget() {
    let rk4 = Settings { h_rk4: 1e-4, ..settings(Method::Rk4, 1e-6) };
    let mut st = SolverState::new(0.0, [1.0, 0.0]);
    match st.integrate_to(&Forced, &rk4, 1e20) {
        Err(SolveError::TooManySteps { overrun: Overrun::Rk4 { steps, .. }, budget, .. }) => {
            assert_eq!(budget, DEFAULT_MAX_EVALS);
            assert!((steps / 1e24 - 1.0).abs() < 1e-9, "{steps:e}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!((st.t, st.stats.steps, st.stats.rhs_evals), (0.0, 0, 0));
    // At the budget's edge the step is taken, in steps no longer than h_rk4.
    let span = (DEFAULT_MAX_EVALS / 4) as f64 * 1e-4;
    st.integrate_to(&Forced, &rk4, span).unwrap();
    assert_eq!(st.stats.rhs_evals, DEFAULT_MAX_EVALS);
    assert!(span / st.stats.steps as f64 <= 1e-4 * (1.0 + 1e-12));
    // One step more is refused.
    let mut st = SolverState::new(0.0, [1.0, 0.0]);
    assert!(matches!(st.integrate_to(&Forced, &rk4, span + 1e-4), Err(SolveError::TooManySteps { .. })));

    for method in [Method::DormandPrince, Method::Rosenbrock] {
        let capped = Settings { h_max: 0.01, ..settings(method, 1e-6) };
        let mut st = SolverState::new(0.0, [1.0, 0.0]);
        let e = st.integrate_to(&Forced, &capped, 1e30).unwrap_err();
        assert!(matches!(e, SolveError::TooManySteps { overrun: Overrun::HMax { .. }, .. }), "{e:?}");
        assert_eq!(st.stats.rhs_evals, 0);
        let free = Settings { max_evals: 600, ..settings(method, 1e-6) };
        let e = st.integrate_to(&Forced, &free, 1e30).unwrap_err();
        assert!(matches!(e, SolveError::TooManySteps { overrun: Overrun::Spent { stiff: None, .. }, .. }), "{e:?}");
        assert_eq!(st.t, 0.0);
    }
}

/// Hairer's stiffness test names a stiff problem when the explicit method's budget is spent:
/// on Prothero–Robinson its estimate h·ρ is h λ exactly (a linear problem), beyond DOPRI5's
/// stability boundary ≈ 3.3.
#[test]
fn a_stiff_problem_is_named_when_the_explicit_budget_is_spent() {
    let lambda = 1e6;
    let mut st = SolverState::new(0.0, [1.0]);
    let e = st.integrate_to(&Prothero(lambda), &settings(Method::DormandPrince, 1e-6), 1.0).unwrap_err();
    match e {
        SolveError::TooManySteps { overrun: Overrun::Spent { stiff: Some(h_rho), h, .. }, .. } => {
            assert!(h_rho > 3.25 && h_rho < 5.0, "h·ρ = {h_rho}");
            assert!(h * lambda < 10.0, "h = {h:e}");
        }
        other => panic!("{other:?}"),
    }
    let e: SolveError<&str> = match e {
        SolveError::TooManySteps { t, budget, overrun } => SolveError::TooManySteps { t, budget, overrun },
        other => panic!("{other:?}"),
    };
    assert!(e.to_string().contains("stiff for the explicit method"), "{e}");
}

/// Records the pieces an observed integration hands out.
#[derive(Default)]
struct Pieces(Vec<Dense<2>>);
impl StepObserver<2> for Pieces {
    fn piece(&mut self, piece: &Dense<2>) {
        self.0.push(*piece);
    }
}

/// An observer changes nothing (the same bits with and without one, for every method, over
/// calls that continue and calls that restart), and its pieces cover each call without gaps,
/// in time order, with values and rates of the forced oscillator's exact solution.
#[test]
fn observed_integration_is_the_same_bits_and_its_pieces_cover_the_calls() {
    for method in [Method::DormandPrince, Method::Rosenbrock, Method::Rk4] {
        let mut plain = SolverState::new(0.0, [1.0, 0.0]);
        let mut seen = plain;
        let mut pieces = Pieces::default();
        let mut covered = 0.0;
        for k in 0..40 {
            let settings = Settings { method, rtol: 1e-8, same_system: k % 7 != 3, ..Settings::default() };
            let t_end = 0.05 * (k + 1) as f64;
            plain.integrate_to(&Forced, &settings, t_end).unwrap();
            pieces.0.clear();
            let v = seen.integrate_to_observed(&Forced, &settings, t_end, |_| Ok::<(), ()>(()), &mut pieces).unwrap();
            assert!(v.is_ok());
            assert_eq!(plain.to_f64s(), seen.to_f64s(), "{method:?} call {k}");
            assert!(!pieces.0.is_empty());
            // Contiguous from the call's start (or earlier) to its end (or later).
            assert!(pieces.0[0].t0 <= covered + 1e-15, "{method:?} call {k}");
            for w in pieces.0.windows(2) {
                assert!((w[1].t0 - (w[0].t0 + w[0].h)).abs() <= 1e-12, "{method:?} call {k}");
            }
            let last = pieces.0.last().unwrap();
            assert!(last.t0 + last.h >= t_end - 1e-12);
            covered = t_end;
            for p in &pieces.0 {
                let t = p.t0 + 0.37 * p.h;
                let tol = if method == Method::Rk4 { 1e-5 } else { 1e-6 };
                assert!((p.value(t, 0) - forced_exact(t)).abs() < tol, "{method:?} value at {t}");
                let rate = -4.0 / 3.0 * t.sin() + 2.0 / 3.0 * (2.0 * t).sin();
                assert!(
                    (p.rate(t, 0) - rate).abs() < 100.0 * tol,
                    "{method:?} rate at {t}: {} vs {rate}",
                    p.rate(t, 0)
                );
            }
        }
    }
}

#[test]
fn time_to_edge_is_distance_over_rate_towards_the_edge_only() {
    use super::time_to_edge;
    assert_eq!(time_to_edge(0.0, 2.0, 1.0, 0.0), 0.5);
    assert_eq!(time_to_edge(0.0, -2.0, -1.0, 0.0), 0.5);
    // Moving away, or not moving: no kink ahead.
    assert_eq!(time_to_edge(0.0, -2.0, 1.0, 0.0), f64::INFINITY);
    assert_eq!(time_to_edge(0.0, 0.0, 1.0, 0.0), f64::INFINITY);
    // Close to the edge the floor holds; on the edge and moving, the floor.
    assert_eq!(time_to_edge(0.999, 2.0, 1.0, 0.01), 0.01);
    assert_eq!(time_to_edge(1.0, 2.0, 1.0, 0.01), 0.01);
    assert_eq!(time_to_edge(1.0, 0.0, 1.0, 0.01), f64::INFINITY);
}
