//! FMU states through the C ABI: get/set continuation, serialization into a fresh instance
//! and into another process, rejection of truncated and corrupted blobs.

#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

use crate::common;

use common::*;

const H: f64 = 1e-3;

#[test]
fn get_set_state_continues_bit_identically() {
    for e in models() {
        let f = Fmu::new(e);
        f.init();
        let (t, _) = run(&f, 0.0, 100, H);
        let snap = f.get_state();
        let (t_end, uninterrupted) = run(&f, t, 200, H);
        f.set_state(snap);
        assert_eq!(f.last_successful_time(), t);
        let (t_again, replayed) = run(&f, t, 200, H);
        assert_eq!(t_again.to_bits(), t_end.to_bits());
        assert_eq!(replayed, uninterrupted, "{}: restored run differs", e.info.identifier);
        f.free_state(snap);
    }
}

#[test]
fn serialized_state_continues_in_a_fresh_instance() {
    for e in models() {
        let f = Fmu::new(e);
        f.init();
        let (t, _) = run(&f, 0.0, 100, H);
        let blob = f.serialize_now();
        let (_, uninterrupted) = run(&f, t, 200, H);

        let g = Fmu::new(e);
        assert_eq!(g.restore(&blob), OK, "{}: {:?}", e.info.identifier, g.records());
        assert_eq!(g.last_successful_time(), t);
        assert_eq!(run(&g, t, 200, H).1, uninterrupted, "{}: deserialized run differs", e.info.identifier);
    }
}

const CHILD_ENV: &str = "HYDROPNEUMATIC_STATE_CHILD_DIR";

/// Runs only when `serialized_state_restores_in_another_process` starts this executable
/// again: restores the blob the parent wrote and writes the continued outputs back.
#[test]
#[ignore = "child half of serialized_state_restores_in_another_process"]
fn child_restores_a_state_from_the_parent() {
    let dir = std::path::PathBuf::from(std::env::var(CHILD_ENV).expect("started by the parent test"));
    for (k, e) in models().iter().enumerate() {
        let blob = std::fs::read(dir.join(format!("{k}.state"))).unwrap();
        let t: f64 = std::fs::read_to_string(dir.join(format!("{k}.time"))).unwrap().parse().unwrap();
        let g = Fmu::new(e);
        assert_eq!(g.restore(&blob), OK, "{:?}", g.records());
        let bits = run(&g, t, 200, H).1;
        let text: Vec<String> = bits.iter().map(|b| b.to_string()).collect();
        std::fs::write(dir.join(format!("{k}.out")), text.join("\n")).unwrap();
    }
}

#[test]
fn serialized_state_restores_in_another_process() {
    let dir = std::env::temp_dir().join(format!("hp-fmi-state-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut expected = Vec::new();
    for (k, e) in models().iter().enumerate() {
        let f = Fmu::new(e);
        f.init();
        let (t, _) = run(&f, 0.0, 100, H);
        std::fs::write(dir.join(format!("{k}.state")), f.serialize_now()).unwrap();
        std::fs::write(dir.join(format!("{k}.time")), format!("{t:?}")).unwrap();
        expected.push(run(&f, t, 200, H).1);
    }
    // the child test's name as the harness knows it: its module path without the crate's name
    let child = match module_path!().split_once("::") {
        Some((_, module)) => format!("{module}::child_restores_a_state_from_the_parent"),
        None => "child_restores_a_state_from_the_parent".to_string(),
    };
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--ignored", "--exact", &child, "--test-threads", "1"])
        .env(CHILD_ENV, &dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "child failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("1 passed"), "the child ran its test");
    for (k, want) in expected.iter().enumerate() {
        let got: Vec<u64> = std::fs::read_to_string(dir.join(format!("{k}.out")))
            .unwrap()
            .lines()
            .map(|l| l.parse().unwrap())
            .collect();
        assert_eq!(&got, want, "{}: the other process continued differently", models()[k].info.identifier);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn truncated_or_corrupted_blobs_are_rejected() {
    for e in models() {
        let f = Fmu::new(e);
        f.init();
        run(&f, 0.0, 50, H);
        let blob = f.serialize_now();
        let g = Fmu::new(e);
        for n in 0..blob.len() {
            assert_eq!(g.restore(&blob[..n]), ERROR, "{}: truncated to {n}", e.info.identifier);
        }
        for i in 0..blob.len() {
            let mut bad = blob.clone();
            bad[i] ^= 0x10;
            g.clear_log();
            assert_eq!(g.restore(&bad), ERROR, "{}: byte {i} flipped", e.info.identifier);
            assert!(g.logged("fmi2DeSerializeFMUstate: serialized FMU state rejected: "), "{:?}", g.records());
        }
        // After all that, the intact blob still restores and the instance runs.
        assert_eq!(g.restore(&blob), OK);
        run(&g, g.last_successful_time(), 10, H);
    }
}

#[test]
fn a_state_of_one_model_is_refused_by_another() {
    let ms = models();
    for (a, b) in ms.iter().zip(ms.iter().skip(1)) {
        let f = Fmu::new(a);
        f.init();
        let blob = f.serialize_now();
        let g = Fmu::new(b);
        assert_eq!(g.restore(&blob), ERROR);
        assert!(g.logged(&format!("it was written by a model with GUID {}", a.info.guid)), "{:?}", g.records());
        let snap = f.get_state();
        // SAFETY: `g.c` is a live test instance; pointers are NULL or locals that outlive the call.
        assert_eq!(unsafe { (api().SetFMUstate)(g.c, snap) }, ERROR);
        assert!(g.logged(&format!("FMUstate {snap:p} is not an FMU state of this instance")), "{:?}", g.records());
        f.free_state(snap);
    }
}

/// The vehicle's ride filters and metrics are part of its state: serialized on the bump (where
/// they are non-zero) and restored into a fresh instance, every output, `ride.*` included,
/// continues bit-identically.
#[test]
fn vehicle_ride_metrics_travel_with_the_state() {
    let e = models().iter().find(|e| e.info.identifier == "TrackedVehicle").expect("TrackedVehicle");
    let f = Fmu::new(e);
    f.init();
    let (t, _) = run(&f, 0.0, 700, H);
    let vr = |name: &str| e.info.variables.iter().find(|v| v.name == name).unwrap().vr;
    let metrics = [vr("ride.a_wz_overall"), vr("ride.vdv_z"), vr("ride.mtvv_z"), vr("ride.alpha_we_overall")];
    assert!(f.get_reals(&metrics).iter().all(|&m| m > 0.0), "{:?}", f.get_reals(&metrics));
    let blob = f.serialize_now();
    let (_, uninterrupted) = run(&f, t, 100, H);
    let g = Fmu::new(e);
    assert_eq!(g.restore(&blob), OK, "{:?}", g.records());
    assert_eq!(run(&g, t, 100, H).1, uninterrupted, "deserialized vehicle run differs");
}
