//! doStep overhead through the C ABI: the built cdylib loaded with libloading, as a host
//! loads it, each registered model at rest (inputs at their start values, no excitation, the
//! vehicle on flat ground), communication step h = 1 ms.

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use criterion::{criterion_group, criterion_main, Criterion};
use hydropneumatic::model::VarType;

/// Put the model at rest: an isolator's built-in excitation and the vehicle's built-in bump are
/// switched to the (zero) inputs (`input` = 1 in both enumerations).
fn at_rest(f: &Fmu) {
    for name in ["excitation.kind", "terrain.kind"] {
        if let Some(kind) = f.info.variables.iter().find(|v| v.name == name && v.ty == VarType::Enumeration) {
            let input = 1;
            assert_eq!(unsafe { (api().SetInteger)(f.c, &kind.vr, 1, &input) }, OK);
        }
    }
}

fn do_step_at_rest(c: &mut Criterion) {
    let h = 1e-3;
    for e in hydropneumatic::models::MODELS {
        // As hosts run: debug logging off.
        let f = Fmu::quiet(e);
        at_rest(&f);
        f.init();
        let mut t = 0.0;
        c.bench_function(&format!("{}/doStep at rest, h = 1 ms", e.info.identifier), |b| {
            b.iter(|| {
                let st = unsafe { (api().DoStep)(f.c, t, h, 0) };
                assert_eq!(st, OK);
                t += h;
            })
        });
    }
}

/// The vehicle over its default bump and then on for as long as criterion runs (simulated
/// hours): the motion decays towards rest, through ever smaller numbers (the integrator takes
/// states below 1e-100 of their scale to exact rest rather than through subnormal numbers).
fn do_step_decaying(c: &mut Criterion) {
    let h = 1e-3;
    let e = hydropneumatic::models::MODELS.iter().find(|e| e.info.identifier == "TrackedVehicle").expect("registered");
    let f = Fmu::quiet(e);
    f.init();
    let mut t = 0.0;
    c.bench_function("TrackedVehicle/doStep over the bump and decaying, h = 1 ms", |b| {
        b.iter(|| {
            let st = unsafe { (api().DoStep)(f.c, t, h, 0) };
            assert_eq!(st, OK);
            t += h;
        })
    });
}

criterion_group!(benches, do_step_at_rest, do_step_decaying);
criterion_main!(benches);
