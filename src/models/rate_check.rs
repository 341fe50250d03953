//! Test support: every real output's derivative (`Model::output_derivative`) against central
//! differences of the output along a simulated trajectory, the second computation being the
//! model's own stepping and outputs (no use of its derivative code).

use crate::model::{Causality, Experiment, InputSignal, Model, NoLog, Values, VarType};

/// One output: its exact derivative at t_m and its values at t_m + kδ, k = −2 … 2 (k = ±1, 0
/// reached in steps of δ, k = 2 in steps of 2δ: see [`along_trajectory`]).
#[derive(Debug, Clone, Copy)]
pub struct Sampled {
    pub name: &'static str,
    pub exact: f64,
    pub y: [f64; 5],
}

impl Sampled {
    /// Central differences over ±δ and ±2δ.
    pub fn differences(&self, delta: f64) -> (f64, f64) {
        let y = &self.y;
        ((y[3] - y[1]) / (2.0 * delta), (y[4] - y[0]) / (4.0 * delta))
    }

    /// |exact − D(δ)|, and the bound it must meet: the difference's truncation error is c δ²
    /// (smooth output), so |D(δ) − y'| ≈ |D(2δ) − D(δ)| / 3 (Richardson); allowed 3 times that
    /// plus the round-off of differencing the stored values (8 ε max|y| / δ) plus 10⁻¹⁰ |y'|.
    pub fn error_and_bound(&self, delta: f64) -> (f64, f64) {
        let (d1, d2) = self.differences(delta);
        let big = self.y.iter().fold(0.0f64, |m, y| m.max(y.abs()));
        let bound = (d2 - d1).abs() + 8.0 * f64::EPSILON * big / delta + 1e-10 * self.exact.abs();
        ((self.exact - d1).abs(), bound)
    }
}

/// Runs `M` from `values` (start time 0, relative tolerance `rtol`: tight where the outputs
/// between steps come from an integrator's continuous extension, whose slope differs from the
/// state's rate by about the tolerance) in steps of at most `h` to t_m − 2δ; from there once in
/// four steps of δ (the samples at t_m − δ … t_m + δ, the derivatives at t_m) and once in two
/// steps of 2δ (the sample at t_m + 2δ). `inputs(t, values, ders)` sets the inputs and their
/// derivatives at each communication point t, after the step that reaches it and before the
/// outputs there are read (as a master does). Returns every real output sampled at t_m + kδ
/// with its derivative at t_m.
///
/// Why the ±2δ difference comes from steps of 2δ: over a step the model sees each input along
/// its linear extrapolation u + u̇ τ, which misses the input's curvature by ½ ü τ² and jumps back
/// onto the set value at the next point. The state integrated over a step of length τ therefore
/// carries an error ∝ τ³, and the central difference over ±δ built from steps of δ one ∝ δ²,
/// the order of its own truncation error. Differences over ±2δ from the same steps of δ would
/// carry the same input error as over ±δ (not four times it), so |D(2δ) − D(δ)| would miss it
/// and the Richardson bound fail where an output responds stiffly to the state (the isolator's
/// chamber pressure p_1 under a base driven through its inputs, at δ = 0.1 ms: an error of
/// 0.15 Pa/s against a bound of 0.12). With the difference step equal to the communication step both errors scale as δ²
/// and the bound holds. The derivatives at t_m are read after the inputs and their derivatives
/// there are set, so they move along those (a rate taken from the previous step's input
/// derivatives would be off by O(δ), beyond any such bound).
pub fn along_trajectory<M: Model>(
    values: &Values,
    inputs: &dyn Fn(f64, &mut Values, &mut [f64]),
    t_m: f64,
    h: f64,
    delta: f64,
    rtol: f64,
) -> Vec<Sampled> {
    along_trajectory_refusing::<M>(values, inputs, t_m, h, delta, rtol, &[])
}

/// [`along_trajectory`] for a model that refuses the derivatives of the outputs named in
/// `refused` by design (outputs without a continuous rate): asserts that it refuses exactly
/// those, and samples the others.
pub fn along_trajectory_refusing<M: Model>(
    values: &Values,
    inputs: &dyn Fn(f64, &mut Values, &mut [f64]),
    t_m: f64,
    h: f64,
    delta: f64,
    rtol: f64,
    refused: &[&str],
) -> Vec<Sampled> {
    let info = M::info();
    let outputs: Vec<_> =
        info.variables.iter().filter(|v| v.ty == VarType::Real && v.causality == Causality::Output).collect();
    for name in refused {
        assert!(outputs.iter().any(|v| v.name == *name), "{name} is not a real output");
    }
    let experiment = Experiment { start_time: 0.0, tolerance: rtol, stop_time: None, resource_dir: None };
    let mut v = values.clone();
    let mut ders = vec![0.0; v.reals.len()];
    inputs(0.0, &mut v, &mut ders);
    let mut m = M::initialize(&v, &experiment, &mut NoLog).expect("initialize");
    let step = |m: &mut M, v: &mut Values, ders: &mut Vec<f64>, t: f64, t_next: f64| {
        let signal = InputSignal { t_c: t, reals: &v.reals.clone(), ders: &ders.clone() };
        m.do_step(t, t_next - t, &v.clone(), &signal, &mut NoLog).expect("step");
        // As a master does: the inputs at the new point, then the outputs there.
        inputs(t_next, v, ders);
        m.outputs(v);
    };
    let t0 = t_m - 2.0 * delta;
    let n = ((t0 / h).ceil() as usize).max(1);
    for k in 0..n {
        step(&mut m, &mut v, &mut ders, t0 * k as f64 / n as f64, t0 * (k + 1) as f64 / n as f64);
    }
    let mut samples: Vec<Sampled> = outputs
        .iter()
        .filter(|var| !refused.contains(&var.name))
        .map(|var| Sampled {
            name: var.name,
            exact: f64::NAN,
            y: [v.reals[var.slot], f64::NAN, f64::NAN, f64::NAN, f64::NAN],
        })
        .collect();
    let slot = |name: &str| outputs.iter().find(|var| var.name == name).expect("an output");
    // Steps of 2δ: the sample at t_m + 2δ.
    let (mut m2, mut v2, mut ders2) = (m.clone(), v.clone(), ders.clone());
    step(&mut m2, &mut v2, &mut ders2, t0, t_m);
    step(&mut m2, &mut v2, &mut ders2, t_m, t_m + 2.0 * delta);
    for s in samples.iter_mut() {
        s.y[4] = v2.reals[slot(s.name).slot];
    }
    // Steps of δ: the samples at t_m − δ, t_m, t_m + δ and the derivatives at t_m.
    for k in 1..=3 {
        step(&mut m, &mut v, &mut ders, t0 + (k - 1) as f64 * delta, t0 + k as f64 * delta);
        for s in samples.iter_mut() {
            let var = slot(s.name);
            s.y[k] = v.reals[var.slot];
            if k == 2 {
                s.exact = m.output_derivative(var, &v, &ders).expect("an output derivative");
            }
        }
        if k == 2 {
            for name in refused {
                assert_eq!(m.output_derivative(slot(name), &v, &ders), None, "{name} is refused by design");
            }
        }
    }
    samples
}

/// Asserts every sample within its bound; prints each (name, exact, error) and returns the
/// largest error relative to max(|y'|, `floor`).
pub fn assert_all(case: &str, samples: &[Sampled], delta: f64, floor: f64) -> f64 {
    let mut worst = 0.0f64;
    for s in samples {
        let (err, bound) = s.error_and_bound(delta);
        println!("{case}: {} rate {:.9e}, error {err:.2e} (bound {bound:.2e})", s.name, s.exact);
        assert!(
            s.exact.is_finite() && err <= bound,
            "{case}: {} rate {} vs differences {:?}",
            s.name,
            s.exact,
            s.differences(delta)
        );
        worst = worst.max(err / s.exact.abs().max(floor));
    }
    println!("{case}: worst relative error {worst:.2e}");
    worst
}

/// The sample of the output `name`.
pub fn get<'a>(samples: &'a [Sampled], name: &str) -> &'a Sampled {
    samples.iter().find(|s| s.name == name).unwrap_or_else(|| panic!("no output {name}"))
}

/// Runs `M` from `values` (start time 0, relative tolerance `rtol`) in steps of at most `h` to
/// `t_end`, `inputs` setting the inputs and their derivatives at each communication point (at
/// `t_end` too, after the last step), then the outputs there. Returns the model, the store and
/// the input derivatives in force.
pub fn run_to<M: Model>(
    values: &Values,
    inputs: &dyn Fn(f64, &mut Values, &mut [f64]),
    t_end: f64,
    h: f64,
    rtol: f64,
) -> (M, Values, Vec<f64>) {
    let experiment = Experiment { start_time: 0.0, tolerance: rtol, stop_time: None, resource_dir: None };
    let mut v = values.clone();
    let mut ders = vec![0.0; v.reals.len()];
    inputs(0.0, &mut v, &mut ders);
    let mut m = M::initialize(&v, &experiment, &mut NoLog).expect("initialize");
    let n = ((t_end / h).ceil() as usize).max(1);
    for k in 0..n {
        let (t, t_next) = (t_end * k as f64 / n as f64, t_end * (k + 1) as f64 / n as f64);
        let signal = InputSignal { t_c: t, reals: &v.reals.clone(), ders: &ders };
        m.do_step(t, t_next - t, &v.clone(), &signal, &mut NoLog).expect("step");
        inputs(t_next, &mut v, &mut ders);
    }
    m.outputs(&mut v);
    (m, v, ders)
}

/// The host sets the derivative of the input at `slot` to `d2` after a step, without stepping
/// again: each real output's derivative must move by ∂y/∂u · (d2 − d1) (the chain rule; d1 the
/// derivative in force before), ∂y/∂u the central difference over ±`eps` of the outputs in the
/// input's value (direct feedthrough: the outputs follow an input set after a step). Checked
/// within 10⁻⁶ relative (the difference's truncation), its round-off (4 ε max|y| / eps · |d2 −
/// d1|) and `abs`; returns the number of outputs whose derivative moved.
pub fn assert_follows_input_derivative<M: Model>(
    m: &M,
    v: &Values,
    ders: &[f64],
    slot: usize,
    d2: f64,
    eps: f64,
    abs: f64,
) -> usize {
    let mut changed = ders.to_vec();
    changed[slot] = d2;
    let mut moved = 0;
    let at = |u: f64| {
        let mut w = v.clone();
        w.reals[slot] = u;
        m.outputs(&mut w);
        w
    };
    let (up, down) = (at(v.reals[slot] + eps), at(v.reals[slot] - eps));
    for var in M::info().variables.iter().filter(|x| x.ty == VarType::Real && x.causality == Causality::Output) {
        let (Some(d_old), Some(d_new)) = (m.output_derivative(var, v, ders), m.output_derivative(var, v, &changed))
        else {
            continue;
        };
        let dy_du = (up.reals[var.slot] - down.reals[var.slot]) / (2.0 * eps);
        let expected = dy_du * (d2 - ders[slot]);
        let err = (d_new - d_old - expected).abs();
        let big = up.reals[var.slot].abs().max(down.reals[var.slot].abs());
        let round_off = 4.0 * f64::EPSILON * big / eps * (d2 - ders[slot]).abs();
        println!("{}: moved {:.6e}, chain rule {expected:.6e}", var.name, d_new - d_old);
        assert!(
            err <= 1e-6 * expected.abs().max((d_new - d_old).abs()) + round_off + abs,
            "{}: the derivative moved by {} for the chain rule's {expected}",
            var.name,
            d_new - d_old
        );
        if (d_new - d_old).abs() > abs {
            moved += 1;
        }
    }
    moved
}
