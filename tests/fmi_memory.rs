//! 2,000 instantiate/free cycles with FMU states do not grow the heap (its own test
//! executable, so no other test allocates meanwhile). The heap in use is glibc's own count
//! (`mallinfo2`), which sees the loaded library's allocations as well as ours, to the byte.

#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]
#![cfg(all(target_os = "linux", target_env = "gnu"))]

mod common;

use std::ffi::c_char;

use common::*;

/// `struct mallinfo2` of glibc ≥ 2.33 (every field a `size_t`).
#[repr(C)]
struct Mallinfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

extern "C" {
    fn mallinfo2() -> Mallinfo2;
}

/// Bytes the process holds from malloc: allocated chunks of every arena plus mmapped blocks.
fn heap_in_use() -> usize {
    // SAFETY: `mallinfo2` takes nothing and returns a plain struct by value.
    let m = unsafe { mallinfo2() };
    m.uordblks + m.hblkhd
}

/// Enough for a leak of 10 B per cycle to exceed the bound (the heap of a clean run moves by a few
/// kB at most, once: the vehicle's 4 kB); 10,000 cycles took 21 s of the test run for nothing more.
const CYCLES: usize = 2_000;
/// A leak of 100 B per cycle is 200 kB over the run: ten times this bound.
const BOUND: usize = 20_000;

#[test]
fn instantiate_free_cycles_do_not_leak() {
    // The measure itself: a leak of 100 B per cycle is seen and exceeds the bound. The
    // allocation goes through `black_box`, which the optimizer must treat as reading it and
    // letting it escape: without it a release build removes the unused, forgotten allocation
    // and the self-check reads 0 B.
    let before = heap_in_use();
    for _ in 0..CYCLES {
        std::mem::forget(std::hint::black_box(vec![0u8; 100]));
    }
    let leaked = heap_in_use().saturating_sub(before);
    const { assert!(100 * CYCLES > BOUND) };
    assert!(leaked >= 100 * CYCLES, "a 100 B leak per cycle shows as {leaked} B");
    for e in models() {
        let cycle = || {
            let f = Fmu::new(e);
            f.init();
            assert_eq!(f.step(0.0, 1e-3), OK);
            let mut s = f.get_state();
            let blob = f.serialize_now();
            // Into the state held, as fmpy and the Reference FMUs do.
            // SAFETY: `f.c` is live; `blob` has `blob.len()` bytes; `s` is its state.
            let st = unsafe { (api().DeSerializeFMUstate)(f.c, blob.as_ptr() as *const c_char, blob.len(), &mut s) };
            assert_eq!(st, OK, "{:?}", f.records());
            f.free_state(s);
            // One state left to fmi2FreeInstance.
            f.get_state();
        };
        for _ in 0..200 {
            cycle(); // first-use allocations
        }
        let before = heap_in_use();
        for _ in 0..CYCLES {
            cycle();
        }
        let growth = heap_in_use().saturating_sub(before);
        eprintln!("{}: heap grew by {growth} B over {CYCLES} cycles", e.info.identifier);
        assert!(growth < BOUND, "{}: heap grew by {growth} B over {CYCLES} cycles", e.info.identifier);
    }
}
