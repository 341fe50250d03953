//! Direct feedthrough as a host sees it: for every FMU, set one input at a communication point
//! (and during initialization mode), read every output without stepping, and check that
//! exactly the outputs whose ModelStructure `dependencies` name that input can change. In
//! initialization mode the same for every parameter (the other knowns of the InitialUnknowns,
//! FMI 2.0 §2.2.8): exactly the initial unknowns (outputs and calculated parameters) whose
//! `dependencies` name it can change.
//!
//! The declared lists are read from the packaged modelDescription.xml (ModelStructure), not
//! from the generator: this is what a master that orders calls or detects algebraic loops uses.
//! Each FMU is probed in several configurations (fluid models, station kinds, bump stops
//! engaged), because a dependency holds if any parameter setting makes it real.

use crate::common;

use common::*;
use hydropneumatic::model::{Causality, ModelInfo, VarInfo, VarType};
use quick_xml::events::Event;
use std::collections::{BTreeMap, BTreeSet};

/// Unknown name → declared dependencies, inputs and parameters by name (`None`: attribute
/// absent, "depends on all").
type Deps = BTreeMap<String, Option<BTreeSet<String>>>;

/// Outputs and InitialUnknowns of the final XML, each with the knowns its `dependencies` name
/// (inputs; for initial unknowns also parameters, the knowns of initialization mode with
/// initial="exact").
fn declared(xml: &str) -> (Deps, Deps) {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut names: Vec<(String, String)> = Vec::new(); // (name, causality) in document order
    let (mut outputs, mut initial) = (Deps::new(), Deps::new());
    let mut section = "";
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attr = |n: &str| e.try_get_attribute(n).unwrap().map(|a| a.unescape_value().unwrap().into_owned());
                match e.name().as_ref() {
                    b"ScalarVariable" => {
                        names.push((attr("name").unwrap(), attr("causality").unwrap_or_else(|| "local".into())))
                    }
                    b"Outputs" => section = "Outputs",
                    b"InitialUnknowns" => section = "InitialUnknowns",
                    b"Derivatives" => section = "Derivatives",
                    b"Unknown" => {
                        let index: usize = attr("index").unwrap().parse().unwrap();
                        let deps = attr("dependencies").map(|d| {
                            d.split_whitespace()
                                .map(|i| names[i.parse::<usize>().unwrap() - 1].clone())
                                .filter(|(_, c)| c == "input" || c == "parameter")
                                .map(|(n, _)| n)
                                .collect()
                        });
                        let target = match section {
                            "Outputs" => &mut outputs,
                            "InitialUnknowns" => &mut initial,
                            _ => continue,
                        };
                        target.insert(names[index - 1].0.clone(), deps);
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    (outputs, initial)
}

/// (variable name, value) pairs: parameters of one configuration, or nominal inputs.
type Settings = Vec<(&'static str, f64)>;

/// Input name → outputs seen to change when it alone was perturbed.
type Seen = BTreeMap<String, BTreeSet<String>>;

/// A change beyond rounding: 1e-12 relative. An output computed as a difference of terms that
/// each depend on an input (a pressure drop from two chamber pressures) moves in its last bits
/// when that input moves although it does not depend on it; a real dependency on a 1e-3 relative
/// perturbation moves it by orders of magnitude more.
fn differs(a: f64, b: f64) -> bool {
    (a - b).abs() > 1e-12 * a.abs().max(b.abs()).max(1e-300)
}

struct Probe<'a> {
    f: Fmu,
    info: &'static ModelInfo,
    inputs: &'a [(&'a str, f64)],
}

impl Probe<'_> {
    fn vr(&self, name: &str) -> u32 {
        self.info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).vr
    }

    /// Every output and calculated parameter (booleans and integers as 0/1/code), by name.
    fn outputs(&self) -> BTreeMap<String, f64> {
        self.try_outputs().unwrap_or_else(|r| panic!("get: {r:?}"))
    }

    /// Every output, or the log if the FMU rejects the get (initialization mode: parameters it
    /// cannot initialize from).
    fn try_outputs(&self) -> Result<BTreeMap<String, f64>, Vec<Rec>> {
        let mut out = BTreeMap::new();
        let unknown = |v: &&VarInfo| matches!(v.causality, Causality::Output | Causality::CalculatedParameter);
        for v in self.info.variables.iter().filter(unknown) {
            let (st, x) = match v.ty {
                VarType::Real => {
                    let mut x = 0.0;
                    (unsafe { (api().GetReal)(self.f.c, &v.vr, 1, &mut x) }, x)
                }
                VarType::Boolean => {
                    let mut b = 0;
                    (unsafe { (api().GetBoolean)(self.f.c, &v.vr, 1, &mut b) }, f64::from(b))
                }
                VarType::Integer | VarType::Enumeration => {
                    let mut i = 0;
                    (unsafe { (api().GetInteger)(self.f.c, &v.vr, 1, &mut i) }, f64::from(i))
                }
                VarType::String => unreachable!("String variables are parameters only"),
            };
            if st != OK {
                let r = self.f.records();
                self.f.clear_log();
                return Err(r);
            }
            out.insert(v.name.to_string(), x);
        }
        Ok(out)
    }

    /// Set a Real or Integer parameter (or input) by name.
    fn set_any(&self, v: &VarInfo, x: f64) -> Status {
        match v.ty {
            VarType::Real => self.f.set_reals(&[v.vr], &[x]),
            _ => unsafe { (api().SetInteger)(self.f.c, &v.vr, 1, &(x as i32)) },
        }
    }

    /// The values a parameter is moved to: a Real by 1e-3 relative (1e-4 absolute at zero) up,
    /// or down at its `max`; an Integer to every other code of a short range (the mode
    /// selectors), else by one.
    fn moves(v: &VarInfo, x: f64) -> Vec<f64> {
        let (lo, hi) = (v.min.unwrap_or(f64::NEG_INFINITY), v.max.unwrap_or(f64::INFINITY));
        let inside = |y: &f64| *y >= lo && *y <= hi && *y != x;
        match v.ty {
            VarType::Real => {
                let dx = (1e-3 * x.abs()).max(1e-4);
                let up = x + dx;
                vec![if up <= hi { up } else { x - dx }].into_iter().filter(inside).collect()
            }
            _ if hi - lo <= 8.0 => (lo as i32..=hi as i32).map(f64::from).filter(inside).collect(),
            _ => [x + 1.0, x - 1.0].into_iter().filter(inside).take(1).collect(),
        }
    }

    /// Initialization mode: move each parameter alone from its value and record which outputs
    /// changed. Moves the FMU cannot initialize from (a mode that needs another parameter, a
    /// combination outside the model's domain) are listed in `rejected`.
    fn perturb_parameters(&self, seen: &mut Seen, rejected: &mut BTreeSet<String>) {
        let base = self.outputs();
        let params = self.info.variables.iter().filter(|v| v.causality == Causality::Parameter);
        for v in params.filter(|v| matches!(v.ty, VarType::Real | VarType::Integer)) {
            let x = match v.ty {
                VarType::Real => self.f.get_reals(&[v.vr])[0],
                _ => {
                    let mut i = 0;
                    assert_eq!(unsafe { (api().GetInteger)(self.f.c, &v.vr, 1, &mut i) }, OK);
                    f64::from(i)
                }
            };
            for y in Self::moves(v, x) {
                assert_eq!(self.set_any(v, y), OK, "set {} = {y}: {:?}", v.name, self.f.records());
                match self.try_outputs() {
                    Ok(now) => {
                        let changed = base.iter().filter(|(k, b)| differs(now[*k], **b)).map(|(k, _)| k.clone());
                        seen.entry(v.name.to_string()).or_default().extend(changed);
                    }
                    Err(_) => {
                        rejected.insert(format!("{} = {y}", v.name));
                    }
                }
                assert_eq!(self.set_any(v, x), OK);
                assert_eq!(self.outputs(), base, "outputs did not return when {} was set back", v.name);
            }
        }
    }

    fn set(&self, name: &str, x: f64) {
        assert_eq!(self.f.set_reals(&[self.vr(name)], &[x]), OK, "set {name}: {:?}", self.f.records());
    }

    /// Perturb each input alone from its nominal value and record what changed.
    fn perturb_each(&self, seen: &mut Seen) {
        let base = self.outputs();
        for &(name, x) in self.inputs {
            self.set(name, x + (1e-3 * x.abs()).max(1e-4));
            let now = self.outputs();
            let changed = base.iter().filter(|(k, b)| differs(now[*k], **b)).map(|(k, _)| k.clone());
            seen.entry(name.to_string()).or_default().extend(changed);
            self.set(name, x);
            assert_eq!(self.outputs(), base, "outputs did not return when {name} was set back");
        }
    }
}

/// Probe one configuration: initialization mode (each input, then each parameter), then after
/// some steps (each input).
fn probe(
    entry: &hydropneumatic::models::Entry,
    params: &[(&str, f64)],
    inputs: &[(&str, f64)],
    rejected: &mut BTreeSet<String>,
) -> (Seen, Seen) {
    // A configuration may move an input's nominal value (a stop engaged on rebound).
    let is_input = |n: &str| inputs.iter().any(|(i, _)| *i == n);
    let inputs: Settings = inputs
        .iter()
        .map(|&(n, x)| (n, params.iter().find(|(p, _)| *p == n).map_or(x, |(_, y)| *y)))
        .map(|(n, x)| (leak(n.to_string()), x))
        .collect();
    let params: Vec<(&str, f64)> = params.iter().copied().filter(|(n, _)| !is_input(n)).collect();
    let p = Probe { f: Fmu::quiet(entry), info: entry.info, inputs: &inputs };
    for &(name, x) in &params {
        let v = p.info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no parameter {name}"));
        let st = match v.ty {
            VarType::Real => p.f.set_reals(&[v.vr], &[x]),
            _ => unsafe { (api().SetInteger)(p.f.c, &v.vr, 1, &(x as i32)) },
        };
        assert_eq!(st, OK, "set {name}: {:?}", p.f.records());
    }
    for &(name, x) in &inputs {
        p.set(name, x);
    }
    let (mut at_init, mut at_step) = (Seen::new(), Seen::new());
    assert_eq!(p.f.setup(), OK);
    assert_eq!(p.f.enter(), OK);
    p.perturb_each(&mut at_init);
    p.perturb_parameters(&mut at_init, rejected);
    let st = p.f.exit();
    assert!(st == OK || st == WARNING, "exit: {st} {:?}", p.f.records());
    let h = 1e-3;
    for k in 0..20 {
        let st = p.f.step(k as f64 * h, h);
        assert!(st == OK || st == WARNING, "step {k}: {st} {:?}", p.f.records());
    }
    p.perturb_each(&mut at_step);
    (at_init, at_step)
}

/// Configurations (parameters, and inputs moved from their nominal values) and nominal inputs of
/// each FMU, chosen so that every input is used (the isolator's base motion from its inputs, the
/// vehicle on input terrain) and, at initialization, every parameter an initial unknown depends
/// on moves it in some configuration (both stops engaged, the compressible fluid, the terrain's
/// kinds under the wheels).
fn configurations(id: &str) -> (Vec<Settings>, Settings) {
    // Bump stops engaged at the nominal travel, so that their force depends on it; a viscous
    // friction band wide enough that the seal friction follows the nominal speed, with floating-
    // piston friction too.
    let stops = vec![("strut.d_1", 1e-3), ("strut.d_2", 1e-3)];
    let friction = vec![("strut.dv_p", 1.0), ("strut.F_cf", 20.0)];
    match id {
        "HydropneumaticStrut" => (
            vec![
                vec![],
                vec![("strut.fluid", 2.0)],
                vec![("strut.fluid", 2.0), ("strut.F_cf", 20.0), ("strut.dv_p", 1.0)],
                stops.clone(),
                // On the rebound stop, extending.
                [stops, vec![("s", -0.02), ("v", -0.1)]].concat(),
                friction,
            ],
            vec![("s", 0.02), ("v", 0.1), ("a", 1.0)],
        ),
        "HydropneumaticIsolator" => {
            let input = ("excitation.kind", 1.0);
            (
                vec![
                    vec![input],
                    vec![input, ("strut.fluid", 2.0)],
                    vec![input, ("spring", 2.0)],
                    // alpha != 1: the floating piston's inertia feels the base acceleration
                    vec![input, ("strut.alpha", 1.5)],
                    [vec![input], stops.clone()].concat(),
                    [vec![input], stops, vec![("z_o", -0.02), ("v_o", -0.1)]].concat(),
                    [vec![input], friction].concat(),
                    // The analytic excitations (no input) and their parameters.
                    vec![("excitation.kind", 2.0), ("excitation.t_0", -0.05)],
                    vec![("excitation.kind", 3.0), ("excitation.t_0", -0.05)],
                    vec![("excitation.kind", 4.0), ("excitation.t_0", -0.05)],
                ],
                vec![("z_o", 0.02), ("v_o", 0.1), ("a_o", 1.0)],
            )
        }
        "TrackedVehicle" => {
            let input = ("terrain.kind", 1.0);
            let hp: Vec<(&str, f64)> = vec![
                input,
                ("station[1].kind", 3.0),
                ("station[2].kind", 3.0),
                ("station[3].kind", 3.0),
                ("station[4].kind", 3.0),
                ("station[5].kind", 3.0),
            ];
            (
                vec![
                    vec![input],
                    hp.clone(),
                    [hp.clone(), vec![("strut.fluid", 2.0), ("strut.M_fp", 1.0)]].concat(),
                    [hp.clone(), vec![("strut.sizing", 2.0)]].concat(),
                    [hp.clone(), stops].concat(),
                    // The terrain under the wheels at the start: on the bump (under each wheel in
                    // turn: wheel i meets the bump centre x_o + L_i - L_1 into the run), random.
                    [hp, vec![("terrain.kind", 2.0), ("terrain.x_o", 0.05)]].concat(),
                    vec![("terrain.kind", 2.0), ("terrain.x_o", 0.05)],
                    vec![("terrain.kind", 2.0), ("terrain.x_o", 0.05 - 0.666)],
                    vec![("terrain.kind", 2.0), ("terrain.x_o", 0.05 - 1.333)],
                    vec![("terrain.kind", 2.0), ("terrain.x_o", 0.05 - 2.0)],
                    vec![("terrain.kind", 2.0), ("terrain.x_o", 0.05 - 2.667)],
                    vec![("terrain.kind", 4.0), ("terrain.x_start", 10.0)],
                    vec![("terrain.kind", 4.0), ("terrain.iso_class", 0.0), ("terrain.x_start", 10.0)],
                    vec![("terrain.kind", 4.0), ("terrain.l_contact", 0.2), ("terrain.x_start", 10.0)],
                ],
                vec![
                    ("v_x", 4.17),
                    ("y_R[1]", 0.010),
                    ("y_R[2]", 0.012),
                    ("y_R[3]", 0.014),
                    ("y_R[4]", 0.016),
                    ("y_R[5]", 0.018),
                    ("station[1].u_orifice", 1.0),
                    ("station[2].u_orifice", 1.1),
                    ("station[3].u_orifice", 1.2),
                    ("station[4].u_orifice", 1.3),
                    ("station[5].u_orifice", 1.4),
                ],
            )
        }
        "Driveline" => {
            // The throttle input drives the outputs only in mode throttle_input.
            (vec![vec![("mode", 1.0)], vec![]], vec![("throttle_command", 0.5)])
        }
        "SkyhookController" => {
            // Each station's rate is a few 1e-5 m/s below zero, so that the probe's 1e-4 m/s
            // step flips its sign (the laws' switching conditions); the mount and wheel
            // velocities make each law request a force there, and u_min = 1e-6 keeps the
            // continuous command unclamped so it follows them.
            let soft = ("u_min", 1e-6);
            let continuous = ("variant", 2.0);
            let mut inputs: Settings = Vec::new();
            for (i, name) in ["station[1]", "station[2]", "station[3]", "station[4]", "station[5]"].iter().enumerate() {
                let k = i as f64;
                inputs.push((leak(format!("{name}.v")), -5e-5 - 1e-6 * k));
                inputs.push((leak(format!("{name}.v_mount")), 0.3 + 0.01 * k));
                inputs.push((leak(format!("wheel[{}].v", i + 1)), -0.6 - 0.01 * k));
            }
            (
                vec![
                    vec![("mode", 2.0), continuous, soft],
                    vec![("mode", 3.0), continuous, soft],
                    vec![("mode", 4.0), continuous, soft],
                    vec![("mode", 2.0), ("variant", 1.0)],
                ],
                inputs,
            )
        }
        "SprungMass" => {
            (vec![vec![("excitation.kind", 1.0)]], vec![("F", 5000.0), ("z_o", 0.02), ("v_o", 0.1), ("a_o", 1.0)])
        }
        "RoadProfile" => (
            vec![
                vec![("x_source", 2.0)],
                vec![("x_source", 1.0)],
                vec![("x_source", 2.0), ("terrain.kind", 2.0)],
                // Each point in turn on the bump: point i is at x - offset[i].
                vec![("x_source", 2.0), ("terrain.kind", 2.0), ("x", 2.4 + 0.666)],
                vec![("x_source", 2.0), ("terrain.kind", 2.0), ("x", 2.4 + 1.333)],
                vec![("x_source", 2.0), ("terrain.kind", 2.0), ("x", 2.4 + 2.0)],
                vec![("x_source", 2.0), ("terrain.kind", 2.0), ("x", 2.4 + 2.667)],
                vec![("x_source", 2.0), ("terrain.kind", 3.0)],
                vec![("x_source", 2.0), ("terrain.kind", 4.0), ("terrain.x_start", 10.0)],
                vec![("x_source", 2.0), ("terrain.kind", 4.0), ("terrain.iso_class", 0.0), ("terrain.x_start", 10.0)],
            ],
            // Point 1 on the default bump (x_o = 2.5 m, r_B = 0.2032 m).
            vec![("v_x", 10.0), ("x", 2.4)],
        ),
        other => panic!("no feedthrough probe configured for {other}"),
    }
}

/// A variable name built at run time, for the `&'static str` of [`Settings`].
fn leak(name: String) -> &'static str {
    Box::leak(name.into_boxed_str())
}

/// Output → inputs, from input → outputs.
fn by_output(seen: &Seen, outputs: impl Iterator<Item = String>) -> BTreeMap<String, BTreeSet<String>> {
    outputs
        .map(|o| {
            let ins = seen.iter().filter(|(_, outs)| outs.contains(&o)).map(|(i, _)| i.clone()).collect();
            (o, ins)
        })
        .collect()
}

/// Parameters the probe does not move: the table terrain's file (a String) and interpolation
/// (used only with a table, which needs a file). The initial unknowns on path terrain
/// (those that depend on `terrain.x_start`) declare both; those declarations are not required
/// to be seen.
const UNPROBED: &[&str] = &["terrain.file", "terrain.interpolation"];

/// Compare seen against declared; `problems` gets one line per mismatch. Booleans only have to
/// stay unchanged when not declared (a small perturbation rarely flips a condition).
fn compare(what: &str, info: &ModelInfo, declared: &Deps, seen: &BTreeMap<String, BTreeSet<String>>) -> Vec<String> {
    let mut problems = Vec::new();
    for (output, ins) in seen {
        let Some(decl) = declared.get(output) else { continue };
        let Some(decl) = decl else {
            problems
                .push(format!("{what}: `{output}` declares no dependencies (depends on everything); seen: {ins:?}"));
            continue;
        };
        for i in ins.difference(decl) {
            problems.push(format!("{what}: `{output}` changed when `{i}` was set, but does not declare it"));
        }
        let real = info.variables.iter().any(|v| v.name == output && v.ty == VarType::Real);
        if real {
            for i in decl.difference(ins).filter(|i| !UNPROBED.contains(&i.as_str())) {
                problems.push(format!("{what}: `{output}` declares `{i}` but never changed when it was set"));
            }
        }
    }
    problems
}

#[test]
fn exactly_the_declared_outputs_follow_each_input_without_a_step() {
    let mut problems = Vec::new();
    let mut report = String::new();
    for entry in models() {
        let (outputs, initial) = declared(entry.model_description);
        assert!(!outputs.is_empty(), "{}: ModelStructure lists no output", entry.info.identifier);
        let (configs, inputs) = configurations(entry.info.identifier);
        let names: BTreeSet<String> = inputs.iter().map(|(n, _)| n.to_string()).collect();
        let declared_inputs: BTreeSet<String> = entry
            .info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name.to_string())
            .collect();
        assert_eq!(names, declared_inputs, "{}: the probe must set every input", entry.info.identifier);
        let (mut at_init, mut at_step) = (Seen::new(), Seen::new());
        let mut rejected = BTreeSet::new();
        for params in &configs {
            let (i, s) = probe(entry, params, &inputs, &mut rejected);
            for (k, v) in i {
                at_init.entry(k).or_default().extend(v);
            }
            for (k, v) in s {
                at_step.entry(k).or_default().extend(v);
            }
        }
        let id = entry.info.identifier;
        let step_seen = by_output(&at_step, outputs.keys().cloned());
        let init_seen = by_output(&at_init, initial.keys().cloned());
        problems.extend(compare(&format!("{id} Outputs"), entry.info, &outputs, &step_seen));
        problems.extend(compare(&format!("{id} InitialUnknowns"), entry.info, &initial, &init_seen));
        report.push_str(&format!("{id}:\n"));
        if !rejected.is_empty() {
            report.push_str(&format!("  (not initializable, skipped) {rejected:?}\n"));
        }
        for (o, ins) in &step_seen {
            report.push_str(&format!("  {o}: {}\n", ins.iter().cloned().collect::<Vec<_>>().join(" ")));
        }
        for (o, ins) in &init_seen {
            if step_seen.get(o) != Some(ins) {
                report.push_str(&format!(
                    "  (initialization) {o}: {}\n",
                    ins.iter().cloned().collect::<Vec<_>>().join(" ")
                ));
            }
        }
    }
    assert!(problems.is_empty(), "{} mismatch(es):\n{}\nseen:\n{report}", problems.len(), problems.join("\n"));
}
