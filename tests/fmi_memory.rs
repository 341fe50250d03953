//! 10,000 instantiate/free cycles do not grow the process (its own test executable, so no
//! other test allocates meanwhile).

mod common;

use common::*;

#[test]
fn ten_thousand_instantiate_free_cycles_do_not_leak() {
    for e in models() {
        let cycle = || {
            let f = Fmu::new(e);
            f.init();
            assert_eq!(f.step(0.0, 1e-3), OK);
            let s = f.get_state();
            f.serialize_now();
            f.free_state(s);
        };
        for _ in 0..200 {
            cycle(); // warm up the allocator
        }
        let before = rss_bytes();
        for _ in 0..10_000 {
            cycle();
        }
        let growth = rss_bytes().saturating_sub(before);
        assert!(growth < 4 << 20, "{}: RSS grew by {} kB over 10,000 cycles", e.info.identifier, growth >> 10);
    }
}
