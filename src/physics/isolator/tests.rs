use super::*;
use crate::physics::excitation::Excitation;
use crate::solver::{Method, Settings, SolverState};

const HARMONIC: Excitation = Excitation::Harmonic { z: 0.05, f: 1.0, t_0: 0.0 };

fn iso(fluid: Fluid, spring: Spring, tweak: impl Fn(&mut StrutParams)) -> Isolator {
    let mut p = StrutParams { fluid, ..Default::default() };
    tweak(&mut p);
    Isolator::new(500.0, &p, spring).unwrap().0
}

fn adaptive(iso: &Isolator, rtol: f64) -> Settings {
    let method = if iso.is_compressible() { Method::Rosenbrock } else { Method::DormandPrince };
    Settings { method, rtol, ..Settings::default() }
}

/// z_p at each call end (calls of `dt` up to `t_end`), any variant.
fn trajectory(iso: &Isolator, exc: &Excitation, s: &Settings, t_end: f64, dt: f64) -> Vec<(f64, f64)> {
    let n = (t_end / dt).round() as usize;
    let mut out = Vec::with_capacity(n);
    if iso.is_compressible() {
        let sys = IsolatorCompressible::new(iso, exc);
        let mut st = SolverState::new(0.0, iso.rest_state_compressible());
        for i in 1..=n {
            st.integrate_to(&sys, s, (i as f64 * dt).min(t_end)).unwrap();
            out.push((st.t, st.y[0]));
        }
    } else {
        let sys = Isolator1Dof::new(iso, exc);
        let mut st = SolverState::new(0.0, [0.0; 2]);
        for i in 1..=n {
            st.integrate_to(&sys, s, (i as f64 * dt).min(t_end)).unwrap();
            out.push((st.t, st.y[0]));
        }
    }
    out
}

fn max_diff(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            assert_eq!(x.0, y.0);
            (x.1 - y.1).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn at_rest_nothing_moves() {
    for (fluid, spring) in [
        (Fluid::Incompressible, Spring::Hydropneumatic),
        (Fluid::Compressible, Spring::Hydropneumatic),
        (Fluid::Incompressible, Spring::Linear),
    ] {
        let i = iso(fluid, spring, |_| {});
        for method in [Method::DormandPrince, Method::Rosenbrock, Method::Rk4] {
            for same_system in [false, true] {
                let s = Settings { method, h_rk4: 1e-3, same_system, ..Settings::default() };
                let tr = trajectory(&i, &Excitation::None, &s, 10.0, 0.01);
                let worst = tr.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
                assert!(worst == 0.0, "{fluid:?} {spring:?} {method:?}: {worst:e}");
            }
        }
    }
}

#[test]
fn rk4_and_adaptive_agree() {
    for (fluid, spring) in [(Fluid::Incompressible, Spring::Hydropneumatic), (Fluid::Incompressible, Spring::Linear)] {
        let i = iso(fluid, spring, |_| {});
        let a = trajectory(&i, &HARMONIC, &adaptive(&i, 1e-8), 5.0, 0.01);
        let r =
            trajectory(&i, &HARMONIC, &Settings { method: Method::Rk4, h_rk4: 5e-4, ..Settings::default() }, 5.0, 0.01);
        let d = max_diff(&a, &r);
        assert!(d < 1e-6, "{spring:?}: {d:e}");
    }
}

#[test]
fn call_intervals_agree_within_tolerance() {
    for (fluid, same_system) in [
        (Fluid::Incompressible, false),
        (Fluid::Compressible, false),
        (Fluid::Incompressible, true),
        (Fluid::Compressible, true),
    ] {
        let i = iso(fluid, Spring::Hydropneumatic, |_| {});
        let s = Settings { same_system, ..adaptive(&i, 1e-6) };
        let one = trajectory(&i, &HARMONIC, &s, 10.0, 10.0);
        let many = trajectory(&i, &HARMONIC, &s, 10.0, 0.01);
        let odd = trajectory(&i, &HARMONIC, &s, 10.0, 0.0073);
        let z_end = one[0].1;
        let d1 = (many.last().unwrap().1 - z_end).abs();
        let d2 = (odd.last().unwrap().1 - z_end).abs();
        assert_eq!(odd.last().unwrap().0, 10.0);
        // Global error budget: 1e-5 of the 0.05 m amplitude.
        assert!(d1 < 5e-7 && d2 < 5e-7, "{fluid:?}: {d1:e} {d2:e} (z = {z_end})");
        // At common instants (multiples of 0.73 s) the 10 ms and 7.3 ms runs agree as well.
        for k in 1..=13 {
            let t = 0.73 * k as f64;
            let a = many.iter().find(|p| (p.0 - t).abs() < 1e-9).unwrap().1;
            let b = odd.iter().find(|p| (p.0 - t).abs() < 1e-9).unwrap().1;
            assert!((a - b).abs() < 5e-7, "{fluid:?} at {t}: {:e}", a - b);
        }
    }
}

/// Over the whole trajectory, reported at every call (stepped onto, or interpolated when the
/// steps run past the calls), the error stays within the budget of 1e-5 of the 0.05 m
/// amplitude against a tight-tolerance reference.
#[test]
fn trajectory_matches_a_tight_reference() {
    for (fluid, rtol_ref) in [(Fluid::Incompressible, 1e-12), (Fluid::Compressible, 1e-10)] {
        let i = iso(fluid, Spring::Hydropneumatic, |_| {});
        for dt in [0.01, 0.001] {
            let reference = trajectory(&i, &HARMONIC, &adaptive(&i, rtol_ref), 4.0, dt);
            for same_system in [false, true] {
                let s = Settings { same_system, ..adaptive(&i, 1e-6) };
                let d = max_diff(&trajectory(&i, &HARMONIC, &s, 4.0, dt), &reference);
                assert!(d < 5e-7, "{fluid:?} dt {dt} same_system {same_system}: {d:e}");
            }
        }
    }
}

#[test]
fn stiff_compressible_matches_incompressible() {
    let inc = iso(Fluid::Incompressible, Spring::Hydropneumatic, |_| {});
    let com = iso(Fluid::Compressible, Spring::Hydropneumatic, |p| p.beta = 1e12);
    let a = trajectory(&inc, &HARMONIC, &adaptive(&inc, 1e-7), 5.0, 0.01);
    let b = trajectory(&com, &HARMONIC, &adaptive(&com, 1e-7), 5.0, 0.01);
    let d = max_diff(&a, &b);
    assert!(d < 1e-5 * 0.05, "{d:e}");
    // With the real oil (β = 1.374e9) the two differ visibly but stay close (C5.5).
    let c = iso(Fluid::Compressible, Spring::Hydropneumatic, |_| {});
    let e = max_diff(&a, &trajectory(&c, &HARMONIC, &adaptive(&c, 1e-7), 5.0, 0.01));
    assert!(e > 10.0 * d && e < 0.1 * 0.05, "{e:e}");
}

#[test]
fn compressible_reaches_periodic_steady_state_and_conserves_oil() {
    let i = iso(Fluid::Compressible, Spring::Hydropneumatic, |_| {});
    let sys = IsolatorCompressible::new(&i, &HARMONIC);
    let s = adaptive(&i, 1e-6);
    let mut st = SolverState::new(0.0, i.rest_state_compressible());
    let m0 = i.strut.oil_mass_volume(0.0, &[st.y[2], st.y[3], st.y[4], st.y[5]]);
    let mut means = Vec::new();
    for _period in 0..16 {
        let (mut sum_zp, mut sum_zfp) = (0.0, 0.0);
        let t0 = st.t;
        for k in 1..=100 {
            st.integrate_to(&sys, &s, t0 + k as f64 * 0.01).unwrap();
            sum_zp += st.y[0];
            sum_zfp += st.y[2];
            let b = HARMONIC.at(st.t);
            let m = i.strut.oil_mass_volume(b.z - st.y[0], &[st.y[2], st.y[3], st.y[4], st.y[5]]);
            // Conserved by the model exactly, by the integrator to its tolerance (a nonlinear
            // invariant); the literal volume balance of eqs. 2.46/2.49 loses ~|Δp|/β per stroke.
            assert!((m / m0 - 1.0).abs() < 1e-6, "oil mass drifted by {:e} at t = {}", m / m0 - 1.0, st.t);
        }
        means.push((sum_zp / 100.0, sum_zfp / 100.0));
    }
    // Period means settle: no sinking of the mass or of the floating piston.
    let (a, b) = (means[14], means[15]);
    assert!((a.0 - b.0).abs() < 1e-6 && (a.1 - b.1).abs() < 1e-6, "{a:?} {b:?}");
    // The mean rides above static (the progressive gas spring), as the incompressible
    // isolator's does, and at nearly the same height.
    let inc = iso(Fluid::Incompressible, Spring::Hydropneumatic, |_| {});
    let tr = trajectory(&inc, &HARMONIC, &adaptive(&inc, 1e-6), 16.0, 0.01);
    let mean_inc = tr[1500..].iter().map(|p| p.1).sum::<f64>() / 100.0;
    assert!(b.0 > 1e-3 && (b.0 - mean_inc).abs() < 2e-4, "mean z_p = {} vs incompressible {mean_inc}", b.0);
}

/// Steady-state peak-to-peak of z_p over one period after `settle` periods, divided by 2Z.
fn transmissibility(i: &Isolator, f: f64) -> f64 {
    let exc = Excitation::Harmonic { z: 0.05, f, t_0: 0.0 };
    let sys = Isolator1Dof::new(i, &exc);
    let s = adaptive(i, 1e-6);
    let mut st = SolverState::new(0.0, [0.0; 2]);
    let period = 1.0 / f;
    st.integrate_to(&sys, &s, 12.0 * period).unwrap();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let t0 = st.t;
    for k in 1..=200 {
        st.integrate_to(&sys, &s, t0 + k as f64 * period / 200.0).unwrap();
        lo = lo.min(st.y[0]);
        hi = hi.max(st.y[0]);
    }
    (hi - lo) / (2.0 * 0.05)
}

#[test]
fn hydropneumatic_resonance_near_one_hertz() {
    let i = iso(Fluid::Incompressible, Spring::Hydropneumatic, |_| {});
    let fs = [0.6, 0.8, 0.9, 0.95, 1.0, 1.1, 1.3, 1.6];
    let tr: Vec<f64> = fs.iter().map(|&f| transmissibility(&i, f)).collect();
    let (k, peak) = tr.iter().enumerate().fold((0, 0.0), |b, (k, &x)| if x > b.1 { (k, x) } else { b });
    assert!((0.9..=1.0).contains(&fs[k]), "peak at {} Hz: {tr:?}", fs[k]);
    assert!(peak > 1.5, "{tr:?}");
}

#[test]
fn comparator_static_natural_frequency() {
    // Free vibration from 1 mm without friction: period of the linear spring on 500 kg.
    let i = iso(Fluid::Incompressible, Spring::Linear, |p| p.f_f = 0.0);
    let sys = Isolator1Dof::new(&i, &Excitation::None);
    let s = adaptive(&i, 1e-9);
    let mut st = SolverState::new(0.0, [1e-3, 0.0]);
    let (mut crossings, mut prev) = (Vec::new(), st.y[0]);
    for k in 1..=5000 {
        st.integrate_to(&sys, &s, k as f64 * 1e-3).unwrap();
        if prev > 0.0 && st.y[0] <= 0.0 {
            crossings.push(st.t);
        }
        prev = st.y[0];
    }
    let f = (crossings.len() - 1) as f64 / (crossings.last().unwrap() - crossings[0]);
    assert!((f - 1.26).abs() < 0.005, "f = {f} Hz");
    // The hydropneumatic isolator linearises to nearly the same frequency (M_fp adds 1 kg).
    let i = iso(Fluid::Incompressible, Spring::Hydropneumatic, |p| p.f_f = 0.0);
    let sys = Isolator1Dof::new(&i, &Excitation::None);
    let mut st = SolverState::new(0.0, [1e-4, 0.0]);
    let (mut crossings, mut prev) = (Vec::new(), st.y[0]);
    for k in 1..=5000 {
        st.integrate_to(&sys, &s, k as f64 * 1e-3).unwrap();
        if prev > 0.0 && st.y[0] <= 0.0 {
            crossings.push(st.t);
        }
        prev = st.y[0];
    }
    let f_hp = (crossings.len() - 1) as f64 / (crossings.last().unwrap() - crossings[0]);
    assert!((f_hp - 1.26 * (500.0f64 / 501.0).sqrt()).abs() < 0.005, "f = {f_hp} Hz");
}

#[test]
fn outputs_are_consistent_with_the_equation_of_motion() {
    let i = iso(Fluid::Incompressible, Spring::Hydropneumatic, |p| p.alpha = 1.5);
    let b: BaseState = BaseState { z: 0.01, v: 0.2, a: 3.0 };
    let o = i.outputs_1dof(&[-0.005, -0.1], &b).unwrap();
    // M a_p equals the strut's dynamic force, with the floating piston's inertia included.
    assert!((500.0 * o.a_p - o.strut.f_dyn).abs() < 1e-9, "{} vs {}", 500.0 * o.a_p, o.strut.f_dyn);
    assert!((o.s - 0.015).abs() < 1e-15 && (o.v - 0.3).abs() < 1e-15);
    let c = iso(Fluid::Compressible, Spring::Hydropneumatic, |_| {});
    let o = c.outputs_compressible(&[0.0, 0.0, 0.0, 0.0, 1.0e6, 0.95e6], &BaseState::default()).unwrap();
    assert!((o.a_p - 0.006 * (1.0e6 - c.strut.stat.p_3phi) / 500.0).abs() < 1e-12);
}
