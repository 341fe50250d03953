//! The status of every call does not depend on what the host chose to read: the default
//! experiment of each FMU, and the hydropneumatic vehicle (station kinds 3,1,1,1,3), run with
//! logging off and with every category on give the same statuses (fmi2OK throughout: the
//! validity conditions these runs meet are messages and outputs, not statuses) and
//! bit-identical outputs.

#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

use crate::common;

use common::*;
use hydropneumatic::model::{Causality, VarType};
use hydropneumatic::models::Entry;

/// What a run showed the host.
#[derive(Debug, PartialEq)]
struct Run {
    /// The status of every call, with the call's name and time.
    statuses: Vec<(String, Status)>,
    /// Bits of every real and boolean output after every call that changes them.
    outputs: Vec<u64>,
    /// How many messages the logger received.
    messages: usize,
}

/// The default experiment of `entry` after `setup` (parameters set in instantiated mode).
fn default_run(entry: &Entry, logging: bool, setup: &dyn Fn(&Fmu) -> Vec<(String, Status)>) -> Run {
    let (t0, stop, h) = default_experiment(entry);
    let f = if logging { Fmu::new(entry) } else { Fmu::quiet(entry) };
    let mut statuses = Vec::new();
    if logging {
        statuses.push(("fmi2SetDebugLogging".to_string(), f.log_every_category()));
    }
    statuses.extend(setup(&f));
    // SAFETY: `f.c` is a live instance of the library the api was loaded from.
    let st = unsafe { (api().SetupExperiment)(f.c, 1, 1e-6, t0, 1, stop) };
    statuses.push(("fmi2SetupExperiment".into(), st));
    statuses.push(("fmi2EnterInitializationMode".into(), f.enter()));
    statuses.push(("fmi2ExitInitializationMode".into(), f.exit()));
    let reals = vrs(f.info, VarType::Real, Causality::Output);
    let booleans = vrs(f.info, VarType::Boolean, Causality::Output);
    let mut outputs = Vec::new();
    let mut read = |f: &Fmu| {
        outputs.extend(f.get_reals(&reals).iter().map(|x| x.to_bits()));
        outputs.extend(f.get_booleans(&booleans).iter().map(|b| *b as u64));
    };
    read(&f);
    let n = ((stop - t0) / h).round() as usize;
    for k in 0..n {
        let t = t0 + k as f64 * h;
        let st = f.step(t, h);
        statuses.push((format!("fmi2DoStep at t = {t} s"), st));
        if st != OK {
            break;
        }
        read(&f);
    }
    // SAFETY: as above.
    statuses.push(("fmi2Terminate".into(), unsafe { (api().Terminate)(f.c) }));
    Run { statuses, outputs, messages: f.records().len() }
}

/// Both runs, with their statuses all fmi2OK and their outputs identical.
fn check_independent(entry: &Entry, what: &str, setup: &dyn Fn(&Fmu) -> Vec<(String, Status)>) {
    let quiet = default_run(entry, false, setup);
    let mut loud = default_run(entry, true, setup);
    assert_eq!(loud.statuses.remove(0), ("fmi2SetDebugLogging".to_string(), OK));
    let not_ok: Vec<_> = loud.statuses.iter().chain(&quiet.statuses).filter(|(_, st)| *st != OK).collect();
    assert!(not_ok.is_empty(), "{what}: not fmi2OK: {not_ok:?}");
    assert_eq!(quiet.statuses, loud.statuses, "{what}: statuses depend on logging");
    assert!(quiet.outputs == loud.outputs, "{what}: outputs depend on logging");
    assert_eq!(quiet.messages, 0, "{what}: a message with logging off (no call failed)");
    eprintln!(
        "{what}: {} calls fmi2OK, {} output values identical, {} messages with every category on",
        quiet.statuses.len(),
        quiet.outputs.len(),
        loud.messages
    );
}

#[test]
fn default_experiments_give_the_same_statuses_and_outputs_with_and_without_logging() {
    for e in models() {
        check_independent(e, e.info.identifier, &|_| Vec::new());
    }
}

#[test]
fn hydropneumatic_vehicle_gives_the_same_statuses_and_outputs_with_and_without_logging() {
    let e = models().iter().find(|e| e.info.identifier == "TrackedVehicle").expect("the vehicle is registered");
    let kinds: Vec<u32> = (1..=5)
        .map(|i| {
            let name = format!("station[{i}].kind");
            e.info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}")).vr
        })
        .collect();
    check_independent(e, "TrackedVehicle with station kinds 3,1,1,1,3", &|f| {
        vec![("fmi2SetInteger station[i].kind".to_string(), f.set_integers(&kinds, &[3, 1, 1, 1, 3]))]
    });
}
