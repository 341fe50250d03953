//! Many instances in one process, in different threads, agree bit for bit with serial runs.

#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

use crate::common;

use common::*;

#[test]
fn eight_instances_in_eight_threads_match_serial_runs() {
    for e in models() {
        // Different run lengths and step sizes per instance, so that no two share a result.
        let job = move |k: usize| {
            let f = Fmu::new(e);
            f.init();
            run(&f, 0.0, 300 + 25 * k, 1e-3 * (1.0 + k as f64 / 8.0)).1
        };
        let serial: Vec<Vec<u64>> = (0..8).map(job).collect();
        let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..8).map(|k| s.spawn(move || job(k))).collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(parallel, serial, "{}", e.info.identifier);
        assert_ne!(serial[0], serial[1]);
    }
}
