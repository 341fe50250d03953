//! The host-style integration tests, one module per file of `tests/`, linked into one test binary
//! (one link of the library and its dependencies instead of one per file). Three files stay
//! binaries of their own (`[[test]]` in Cargo.toml): `fmi_alloc.rs` installs a counting global
//! allocator, `fmi_memory.rs` reads the whole process's heap, and `generated_code.rs` includes the
//! generated code, which names `crate::model`, at its crate root. Each module keeps its own lints.

#[deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
mod common;

mod annotations;
mod feedthrough;
mod fmi_abi;
mod fmi_state;
mod fmi_status;
mod fmi_threads;
mod mode_selectors;
mod model_description;
mod properties;
mod resource_uri;
mod validity;
mod work_bound;

/// Every file of `tests/` runs: a module above, or a `[[test]]` of its own in Cargo.toml (cargo
/// discovers no test file by itself, `autotests = false`).
#[test]
fn every_test_file_is_compiled() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let this = std::fs::read_to_string(root.join("tests/integration.rs")).unwrap();
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let mut missing = Vec::new();
    for entry in std::fs::read_dir(root.join("tests")).unwrap() {
        let path = entry.unwrap().path();
        let (Some(stem), Some("rs")) =
            (path.file_stem().and_then(|s| s.to_str()), path.extension().and_then(|s| s.to_str()))
        else {
            continue;
        };
        let module = this.lines().any(|l| l.trim() == format!("mod {stem};"));
        let binary = manifest.lines().any(|l| l.trim() == format!("path = \"tests/{stem}.rs\""));
        if !(module || binary || stem == "integration") {
            missing.push(stem.to_string());
        }
    }
    assert!(
        missing.is_empty(),
        "tests/{{{}}}.rs: neither a module of tests/integration.rs nor a [[test]]",
        missing.join(",")
    );
}
