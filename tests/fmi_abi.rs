//! The FMI 2.0 C ABI of the built library, driven as a host drives it: exported symbols,
//! instantiation arguments, null pointers, the full life cycle and the illegal-call matrix
//! generated from the state table, for every registered model.

#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

use crate::common;

use std::ffi::{c_char, CStr, CString};

use common::*;
use hydropneumatic::fmi2::guard::{illegal_call_message, FmiState, Func, RULES};
use hydropneumatic::model::{Causality, VarType, Variability};
use hydropneumatic::models::Entry;

#[test]
fn every_common_and_co_simulation_function_is_exported() {
    let api = api(); // panics naming the first missing symbol
                     // SAFETY: the layer passes NUL-terminated strings that live during the callback.
    assert_eq!(unsafe { CStr::from_ptr((api.GetVersion)()) }.to_str().unwrap(), "2.0");
    // SAFETY: the layer passes NUL-terminated strings that live during the callback.
    assert_eq!(unsafe { CStr::from_ptr((api.GetTypesPlatform)()) }.to_str().unwrap(), "default");
    // The state table names exactly these functions.
    let mut table: Vec<_> = RULES.iter().map(|r| r.name).collect();
    let mut names = FUNCTION_NAMES.to_vec();
    table.sort();
    names.sort();
    assert_eq!(table, names);
}

#[test]
fn a_null_instance_is_an_error_everywhere() {
    let a = api();
    let n = std::ptr::null_mut();
    let (mut x, mut i) = (0.0, 0);
    let mut s = std::ptr::null_mut();
    let mut p: *const c_char = std::ptr::null();
    let mut size = 0usize;
    // SAFETY: `n` is NULL, which every function checks first; other pointers are NULL or locals.
    unsafe {
        let all = [
            (a.SetDebugLogging)(n, 1, 0, std::ptr::null()),
            (a.SetupExperiment)(n, 0, 0.0, 0.0, 0, 0.0),
            (a.EnterInitializationMode)(n),
            (a.ExitInitializationMode)(n),
            (a.Terminate)(n),
            (a.Reset)(n),
            (a.GetReal)(n, &1, 1, &mut x),
            (a.GetInteger)(n, &1, 1, &mut i),
            (a.GetBoolean)(n, &1, 1, &mut i),
            (a.GetString)(n, &1, 1, &mut p),
            (a.SetReal)(n, &1, 1, &x),
            (a.SetInteger)(n, &1, 1, &i),
            (a.SetBoolean)(n, &1, 1, &i),
            (a.SetString)(n, &1, 1, &p),
            (a.GetFMUstate)(n, &mut s),
            (a.SetFMUstate)(n, s),
            (a.FreeFMUstate)(n, &mut s),
            (a.SerializedFMUstateSize)(n, s, &mut size),
            (a.SerializeFMUstate)(n, s, std::ptr::null_mut(), 0),
            (a.DeSerializeFMUstate)(n, std::ptr::null(), 0, &mut s),
            (a.GetDirectionalDerivative)(n, &1, 1, &1, 1, &x, &mut x.clone()),
            (a.SetRealInputDerivatives)(n, &1, 1, &1, &x),
            (a.GetRealOutputDerivatives)(n, &1, 1, &1, &mut x),
            (a.DoStep)(n, 0.0, 1e-3, 0),
            (a.CancelStep)(n),
            (a.GetStatus)(n, 0, &mut i),
            (a.GetRealStatus)(n, 2, &mut x),
            (a.GetIntegerStatus)(n, 2, &mut i),
            (a.GetBooleanStatus)(n, 3, &mut i),
            (a.GetStringStatus)(n, 1, &mut p),
        ];
        assert!(all.iter().all(|s| *s == ERROR), "{all:?}");
        (a.FreeInstance)(n);
    }
}

#[test]
fn a_wrong_guid_gives_null_and_says_why() {
    let info = MODELS_OR_ANY();
    let err = Fmu::try_new("{not-a-guid}", info, CO_SIMULATION).err().expect("NULL for a wrong GUID");
    assert_eq!(err.len(), 1);
    assert_eq!(err[0].status, ERROR);
    assert!(
        err[0].text.starts_with("fmi2Instantiate: GUID {not-a-guid} is not a model of this binary (it serves: "),
        "{err:?}"
    );
    for e in hydropneumatic::models::MODELS {
        assert!(err[0].text.contains(e.info.guid), "the message lists {}", e.info.identifier);
    }
}

/// Some ModelInfo for the wrong-GUID test (any will do: the instance is never created).
#[allow(non_snake_case)]
fn MODELS_OR_ANY() -> &'static hydropneumatic::model::ModelInfo {
    hydropneumatic::models::MODELS.first().map(|e| e.info).unwrap_or(&EMPTY)
}
static EMPTY: hydropneumatic::model::ModelInfo = hydropneumatic::model::ModelInfo {
    identifier: "none",
    guid: "{none}",
    variables: &[],
    n_reals: 0,
    n_integers: 0,
    n_booleans: 0,
    n_strings: 0,
    string_starts: &[],
    default_tolerance: 1e-6,
    log_categories: &[],
};

#[test]
fn null_callbacks_and_null_names_give_null() {
    let a = api();
    for e in hydropneumatic::models::MODELS {
        let guid = CString::new(e.info.guid).unwrap();
        let name = CString::new("x").unwrap();
        // SAFETY: the strings are NUL-terminated locals (or NULL) and the callbacks a local, all outliving the call.
        unsafe {
            assert!((a.Instantiate)(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null());
        }
        let host = Host::default();
        let cb = Callbacks {
            logger: Some(logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            env: &host as *const Host as *mut _,
        };
        // SAFETY: the strings are NUL-terminated locals (or NULL) and the callbacks a local, all outliving the call.
        unsafe {
            assert!(
                (a.Instantiate)(std::ptr::null(), CO_SIMULATION, guid.as_ptr(), std::ptr::null(), &cb, 0, 0).is_null()
            );
        }
        assert!(host.records.lock().unwrap()[0].text.contains("instanceName is NULL"));
        // A NULL logger is allowed (and never called); NULL resource location too.
        let quiet = Callbacks { logger: None, ..cb };
        // SAFETY: `c` is a live test instance; pointers are NULL or locals that outlive the call.
        let c = unsafe { (a.Instantiate)(name.as_ptr(), CO_SIMULATION, guid.as_ptr(), std::ptr::null(), &quiet, 0, 0) };
        assert!(!c.is_null());
        // SAFETY: `c` is a live test instance; pointers are NULL or locals that outlive the call.
        unsafe {
            assert_eq!((a.DoStep)(c, 0.0, 1.0, 0), ERROR);
            (a.FreeInstance)(c);
        }
    }
}

#[test]
fn model_exchange_is_refused() {
    for e in models() {
        let err = Fmu::try_new(e.info.guid, e.info, MODEL_EXCHANGE).err().expect("NULL for ModelExchange");
        assert!(err[0].text.contains("fmuType fmi2ModelExchange is not supported"), "{err:?}");
    }
}

#[test]
fn full_life_cycle() {
    for e in models() {
        let f = Fmu::new(e);
        let outputs = vrs(e.info, VarType::Real, Causality::Output);
        assert!(!outputs.is_empty(), "{} has no real outputs", e.info.identifier);
        assert_eq!(f.setup(), OK);
        assert_eq!(f.enter(), OK);
        // Initial unknowns answer in initialization mode.
        let initial = f.get_reals(&outputs);
        assert!(initial.iter().all(|x| x.is_finite()), "{}: {initial:?}", e.info.identifier);
        let st = f.exit();
        assert!(st == OK || st == WARNING, "{}: {:?}", e.info.identifier, f.records());
        assert_eq!(
            f.get_reals(&outputs),
            initial,
            "{}: initial unknowns = outputs after initialization",
            e.info.identifier
        );
        let (t, bits) = run(&f, 0.0, 200, 1e-3);
        assert!(bits.iter().all(|b| f64::from_bits(*b).is_finite()));
        assert_eq!(f.last_successful_time(), t);
        let mut term = -1;
        // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
        assert_eq!(unsafe { (api().GetBooleanStatus)(f.c, TERMINATED, &mut term) }, OK);
        assert_eq!(term, 0);
        // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
        assert_eq!(unsafe { (api().Terminate)(f.c) }, OK);
        // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
        assert_eq!(unsafe { (api().GetBooleanStatus)(f.c, TERMINATED, &mut term) }, OK);
        assert_eq!(term, 1);
        assert_eq!(f.get_reals(&outputs).len(), outputs.len(), "outputs readable after terminate");
        // Reset: the same run again gives the same numbers.
        // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
        assert_eq!(unsafe { (api().Reset)(f.c) }, OK);
        f.init();
        assert_eq!(run(&f, 0.0, 200, 1e-3).1, bits, "{}: a reset instance repeats its run", e.info.identifier);
    }
}

#[test]
fn misuse_of_variables_is_named() {
    for e in models() {
        let f = Fmu::new(e);
        let fixed = e
            .info
            .variables
            .iter()
            .find(|v| {
                v.ty == VarType::Real && v.causality == Causality::Parameter && v.variability == Variability::Fixed
            })
            .expect("a fixed real parameter");
        let output =
            e.info.variables.iter().find(|v| v.causality == Causality::Output && v.ty == VarType::Real).unwrap();
        f.init();
        assert_eq!(f.set_reals(&[fixed.vr], &[fixed.start]), ERROR);
        assert!(f.logged(&format!("fmi2SetReal: {} is a fixed parameter", fixed.name)), "{:?}", f.records());
        assert_eq!(f.set_reals(&[output.vr], &[0.0]), ERROR);
        assert!(f.logged(&format!("fmi2SetReal: {} is an output and cannot be set", output.name)));
        let unknown = e.info.variables.iter().map(|v| v.vr).max().unwrap() + 1000;
        assert_eq!(f.set_reals(&[unknown], &[0.0]), ERROR);
        assert!(f.logged(&format!("fmi2SetReal: unknown value reference {unknown}")));
        if let Some(input) = e.info.variables.iter().find(|v| v.causality == Causality::Input && v.ty == VarType::Real)
        {
            assert_eq!(f.set_reals(&[input.vr], &[f64::NAN]), ERROR);
            assert!(f.logged(&format!("fmi2SetReal: {} = NaN is not a finite number", input.name)));
        }
        let mut x = 0.0;
        // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
        unsafe {
            assert_eq!((api().GetReal)(f.c, std::ptr::null(), 1, &mut x), ERROR);
            assert!(f.logged("fmi2GetReal: vr is NULL but its length is 1"));
            assert_eq!((api().GetReal)(f.c, &output.vr, 1, std::ptr::null_mut()), ERROR);
            assert_eq!((api().SetReal)(f.c, &output.vr, 3, std::ptr::null()), ERROR);
            let mut p: *const c_char = std::ptr::null();
            assert_eq!((api().GetString)(f.c, &output.vr, 1, &mut p), ERROR);
            assert!(f.logged(&format!(
                "fmi2GetString: value reference {} ({}) is a Real, not a String",
                output.vr, output.name
            )));
        }
        // Still usable after all that.
        assert_eq!(f.step(0.0, 1e-3), OK, "{:?}", f.records());
        assert!(f.get_reals(&[output.vr])[0].is_finite());
    }
}

/// An instance of `e` in `state`, reached by legal calls only; `None` when this model offers
/// no generic way there (the synchronous FMU never enters stepInProgress or stepCanceled).
fn in_state(e: &Entry, state: FmiState) -> Option<Fmu> {
    let f = Fmu::new(e);
    match state {
        FmiState::Instantiated => {}
        FmiState::InitializationMode => {
            f.setup();
            f.enter();
        }
        FmiState::StepComplete => f.init(),
        FmiState::Terminated => {
            f.init();
            // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
            assert_eq!(unsafe { (api().Terminate)(f.c) }, OK);
        }
        FmiState::Error => {
            // The first fixed real parameter that the model rejects at 0 (its bounds allow it).
            return e
                .info
                .variables
                .iter()
                .filter(|v| {
                    v.ty == VarType::Real && v.causality == Causality::Parameter && v.variability == Variability::Fixed
                })
                .find_map(|v| {
                    let g = Fmu::new(e);
                    (g.set_reals(&[v.vr], &[0.0]) == OK && g.setup() == OK && g.enter() == OK && g.exit() == ERROR)
                        .then_some(g)
                });
        }
        FmiState::StepFailed => {
            // A real input driven far out of range, if that makes this model discard.
            return vrs(e.info, VarType::Real, Causality::Input).into_iter().find_map(|vr| {
                [10.0, -10.0].into_iter().find_map(|x| {
                    let g = Fmu::new(e);
                    g.init();
                    (g.set_reals(&[vr], &[x]) == OK && g.step(0.0, 0.1) == DISCARD).then_some(g)
                })
            });
        }
        FmiState::StepInProgress | FmiState::StepCanceled | FmiState::StartAndEnd => return None,
    }
    Some(f)
}

/// A call of `func` with harmless arguments; frees the instance when `func` is
/// fmi2FreeInstance (the caller must then forget it).
fn call(func: Func, f: &Fmu, snap: FmuState, blob: &[u8]) -> Status {
    let a = api();
    let c = f.c;
    let info = f.info;
    let first = |want: &[VarType]| info.variables.iter().find(|v| want.contains(&v.ty)).map_or(u32::MAX, |v| v.vr);
    let real_in = vrs(info, VarType::Real, Causality::Input).first().copied().unwrap_or(first(&[VarType::Real]));
    let real_out = vrs(info, VarType::Real, Causality::Output)[0];
    let int = first(&[VarType::Integer, VarType::Enumeration]);
    let boolean = first(&[VarType::Boolean]);
    let (mut x, mut i, mut b) = (0.0, 1, 0);
    let mut s: FmuState = std::ptr::null_mut();
    let mut p: *const c_char = std::ptr::null();
    let mut size = 0usize;
    let cats = [c"logEvents".as_ptr()];
    // SAFETY: `c` is a live test instance; pointers are NULL or locals that outlive the call.
    unsafe {
        match func {
            Func::GetTypesPlatform | Func::GetVersion | Func::Instantiate => unreachable!(),
            Func::SetDebugLogging => (a.SetDebugLogging)(c, 1, 1, cats.as_ptr()),
            Func::FreeInstance => {
                (a.FreeInstance)(c);
                OK
            }
            Func::SetupExperiment => (a.SetupExperiment)(c, 1, 1e-6, 0.0, 0, 0.0),
            Func::EnterInitializationMode => (a.EnterInitializationMode)(c),
            Func::ExitInitializationMode => (a.ExitInitializationMode)(c),
            Func::Terminate => (a.Terminate)(c),
            Func::Reset => (a.Reset)(c),
            Func::GetReal => (a.GetReal)(c, &real_out, 1, &mut x),
            Func::GetInteger => (a.GetInteger)(c, &int, 1, &mut i),
            Func::GetBoolean => (a.GetBoolean)(c, &boolean, 1, &mut b),
            Func::GetString => (a.GetString)(c, &real_in, 0, &mut p),
            Func::SetReal => {
                let start = info.lookup(real_in).map_or(0.0, |v| v.start);
                (a.SetReal)(c, &real_in, 1, &start)
            }
            Func::SetInteger => (a.SetInteger)(c, &int, 0, &i),
            Func::SetBoolean => (a.SetBoolean)(c, &boolean, 0, &b),
            Func::SetString => (a.SetString)(c, &real_in, 0, &p),
            Func::GetFMUstate => {
                let st = (a.GetFMUstate)(c, &mut s);
                if !s.is_null() {
                    (a.FreeFMUstate)(c, &mut s);
                }
                st
            }
            Func::SetFMUstate => (a.SetFMUstate)(c, snap),
            Func::FreeFMUstate => {
                let mut null: FmuState = std::ptr::null_mut();
                (a.FreeFMUstate)(c, &mut null)
            }
            Func::SerializedFMUstateSize => (a.SerializedFMUstateSize)(c, snap, &mut size),
            Func::SerializeFMUstate => {
                let mut buf = vec![0 as c_char; blob.len()];
                (a.SerializeFMUstate)(c, snap, buf.as_mut_ptr(), buf.len())
            }
            Func::DeSerializeFMUstate => {
                let st = (a.DeSerializeFMUstate)(c, blob.as_ptr() as *const c_char, blob.len(), &mut s);
                if !s.is_null() {
                    (a.FreeFMUstate)(c, &mut s);
                }
                st
            }
            Func::GetDirectionalDerivative => (a.GetDirectionalDerivative)(c, &real_out, 1, &real_in, 1, &1.0, &mut x),
            Func::SetRealInputDerivatives => (a.SetRealInputDerivatives)(c, &real_in, 1, &1, &0.0),
            Func::GetRealOutputDerivatives => (a.GetRealOutputDerivatives)(c, &real_out, 1, &1, &mut x),
            Func::DoStep => (a.DoStep)(c, f.last_time(), 1e-3, 0),
            Func::CancelStep => (a.CancelStep)(c),
            Func::GetStatus => (a.GetStatus)(c, 0, &mut i),
            Func::GetRealStatus => (a.GetRealStatus)(c, LAST_SUCCESSFUL_TIME, &mut x),
            Func::GetIntegerStatus => (a.GetIntegerStatus)(c, LAST_SUCCESSFUL_TIME, &mut i),
            Func::GetBooleanStatus => (a.GetBooleanStatus)(c, TERMINATED, &mut b),
            Func::GetStringStatus => (a.GetStringStatus)(c, 1, &mut p),
        }
    }
}

trait LastTime {
    fn last_time(&self) -> f64;
}
impl LastTime for Fmu {
    /// The instance's time where the status getter answers, else 0.
    fn last_time(&self) -> f64 {
        let mut t = 0.0;
        // SAFETY: `self.c` is a live test instance; pointers are NULL or locals that outlive the call.
        unsafe { (api().GetRealStatus)(self.c, LAST_SUCCESSFUL_TIME, &mut t) };
        t
    }
}

#[test]
fn illegal_call_matrix_from_the_state_table() {
    for e in models() {
        let mut reached = Vec::new();
        for state in FmiState::INSTANCE_STATES {
            for rule in RULES.iter().filter(|r| r.takes_instance()) {
                let Some(f) = in_state(e, state) else { break };
                if !reached.contains(&state) {
                    reached.push(state);
                }
                let snap = f.get_state();
                let blob = f.serialize_now();
                f.clear_log();
                let st = call(rule.func, &f, snap, &blob);
                let msg = illegal_call_message(rule.func, state);
                if rule.func == Func::FreeInstance && rule.allows(state) {
                    // Freed by the call, with the FMU state it handed out.
                    std::mem::forget(f);
                    continue;
                }
                if rule.allows(state) {
                    assert!(!f.logged("illegal call sequence"), "{}: {msg}: {:?}", e.info.identifier, f.records());
                } else {
                    if rule.func != Func::FreeInstance {
                        assert_eq!(st, ERROR, "{}: {msg}", e.info.identifier);
                    }
                    let rec = f.records().into_iter().find(|r| r.text == msg);
                    let rec =
                        rec.unwrap_or_else(|| panic!("{}: {msg} not logged: {:?}", e.info.identifier, f.records()));
                    assert_eq!((rec.status, rec.category.as_str()), (ERROR, "logStatusError"));
                }
                f.free_state(snap);
            }
        }
        let names: Vec<_> = reached.iter().map(|s| s.name()).collect();
        eprintln!("{}: illegal-call matrix over the states {}", e.info.identifier, names.join(", "));
        for must in [
            FmiState::Instantiated,
            FmiState::InitializationMode,
            FmiState::StepComplete,
            FmiState::Terminated,
            FmiState::Error,
        ] {
            assert!(reached.contains(&must), "{}: state {} not reached", e.info.identifier, must.name());
        }
    }
}

/// String parameters (`terrain.file`): set before initialization, read back as set (the
/// pointer alive after the call), NULL refused, fixed after fmi2ExitInitializationMode.
#[test]
fn string_parameters_are_set_and_read_back() {
    for e in models() {
        let Some(var) = e.info.variables.iter().find(|v| v.ty == VarType::String) else { continue };
        let f = Fmu::new(e);
        let text = std::ffi::CString::new("profiles/über run.csv").unwrap();
        let mut p: *const c_char = text.as_ptr();
        // SAFETY: `f.c` is a live test instance; pointers are NULL or locals that outlive the call.
        unsafe {
            assert_eq!((api().SetString)(f.c, &var.vr, 1, &p), OK, "{:?}", f.records());
        }
        assert_eq!(f.setup(), OK);
        assert_eq!(f.enter(), OK);
        // SAFETY: as above.
        unsafe {
            let mut got: *const c_char = std::ptr::null();
            assert_eq!((api().GetString)(f.c, &var.vr, 1, &mut got), OK);
            assert_eq!(std::ffi::CStr::from_ptr(got).to_str().unwrap(), "profiles/über run.csv");
            p = std::ptr::null();
            assert_eq!((api().SetString)(f.c, &var.vr, 1, &p), ERROR);
            assert!(f.logged(&format!("{} = NULL: a String value must not be NULL", var.name)));
            let empty = std::ffi::CString::new("").unwrap();
            p = empty.as_ptr();
            assert_eq!((api().SetString)(f.c, &var.vr, 1, &p), OK);
        }
        assert_eq!(f.exit(), OK, "{:?}", f.records());
        let text = std::ffi::CString::new("late.csv").unwrap();
        let p: *const c_char = text.as_ptr();
        // SAFETY: as above.
        unsafe {
            assert_eq!((api().SetString)(f.c, &var.vr, 1, &p), ERROR);
        }
        assert!(f.logged(&format!("{} is a fixed parameter", var.name)));
    }
}

/// The companion FMUs (Driveline, SkyhookController, RoadProfile) answer
/// fmi2GetRealOutputDerivatives of order 1 for every real output through the C ABI, and refuse
/// order 2 (maxOutputDerivativeOrder = 1), naming the variable, as before their derivatives
/// became exact.
#[test]
fn companions_give_first_output_derivatives_and_refuse_the_second() {
    for id in ["Driveline", "SkyhookController", "RoadProfile"] {
        let e = models().iter().find(|e| e.info.identifier == id).expect("a registered companion");
        let f = Fmu::new(e);
        f.init();
        run(&f, 0.0, 20, 1e-2);
        let outputs = vrs(e.info, VarType::Real, Causality::Output);
        let mut d = vec![f64::NAN; outputs.len()];
        let first = vec![1; outputs.len()];
        // SAFETY: `f.c` is a live test instance; the arrays are locals of `outputs.len()` elements.
        let st = unsafe {
            (api().GetRealOutputDerivatives)(f.c, outputs.as_ptr(), outputs.len(), first.as_ptr(), d.as_mut_ptr())
        };
        assert_eq!(st, OK, "{id}: {:?}", f.records());
        assert!(d.iter().all(|x| x.is_finite()), "{id}: {d:?}");
        for &vr in &outputs {
            let name = e.info.variables.iter().find(|v| v.vr == vr).unwrap().name;
            let mut x = f64::NAN;
            // SAFETY: `f.c` is a live test instance; pointers are locals that outlive the call.
            let st = unsafe { (api().GetRealOutputDerivatives)(f.c, &vr, 1, &2, &mut x) };
            assert_eq!(st, ERROR, "{id}: order 2 of {name}");
            assert!(
                f.logged(&format!("derivative order 2 of {name} is not supported (maxOutputDerivativeOrder = 1)")),
                "{id}: {:?}",
                f.records()
            );
        }
    }
}
