//! Project tasks, run as `cargo xtask <command>` (alias in `.cargo/config.toml`):
//! - `dist`: release build of the FMU library, then every FMU and SSP system written to `dist/`;
//! - `test`: every check: fmt, clippy (the Python venv set up meanwhile), ruff, `dist`, then pytest on
//!   the packaged FMUs with `cargo test --workspace` beside it (the venv: the pinned requirements
//!   with the package installed editable);
//! - `snapshots`: rewrite `tests/python/snapshots.json` (the claim verdicts' regression snapshot).

mod dist;
mod doc;
mod models;
mod reproduce;
mod snapshots;
mod ssp;
mod test;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::{Command, ExitCode};
use std::sync::OnceLock;
use std::time::Instant;

#[derive(Parser)]
#[command(name = "cargo xtask", about = "Build, package and test the hydropneumatic FMUs")]
struct Cli {
    #[command(subcommand)]
    command: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Build the release library and write every FMU to dist/
    Dist,
    /// Run every test: fmt, clippy, ruff, dist, then pytest on the FMUs (in .venv) beside cargo test
    Test {
        /// Extra arguments passed to pytest (e.g. `-- -k validate`)
        #[arg(last = true)]
        pytest_args: Vec<String>,
    },
    /// Build the FMUs, then rewrite tests/python/snapshots.json (every claim verdict's statements and
    /// numbers on the test data sets), which tests/python/test_snapshots.py compares against
    Snapshots,
    /// Build the FMUs, then run every experiment of thesis Chapters 5 and 6 and write
    /// target/reproduction/index.html (extra arguments go to the report, e.g. `-- --quick`)
    Reproduce {
        #[arg(last = true)]
        report_args: Vec<String>,
    },
}

/// Failure of a task, with the message to print.
pub type Result<T = ()> = std::result::Result<T, String>;

/// When the task started (the time shown on each progress line).
static START: OnceLock<Instant> = OnceLock::new();

fn main() -> ExitCode {
    START.get_or_init(Instant::now);
    let cli = Cli::parse();
    let outcome = match cli.command {
        Task::Dist => dist::run().map(|_| ()),
        Task::Test { pytest_args } => test::run(&pytest_args),
        Task::Snapshots => snapshots::run(),
        Task::Reproduce { report_args } => reproduce::run(&report_args),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (the parent of this package).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the workspace").to_path_buf()
}

/// Cargo's target directory (`CARGO_TARGET_DIR`, else `<root>/target`).
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => {
            let dir = PathBuf::from(dir);
            if dir.is_absolute() {
                dir
            } else {
                root().join(dir)
            }
        }
        None => root().join("target"),
    }
}

/// Print a progress line, with the minutes and seconds since the task started (a CI log then
/// shows what each phase took).
pub fn step(message: &str) {
    let t = START.get_or_init(Instant::now).elapsed().as_secs();
    println!("==> [{:02}:{:02}] {message}", t / 60, t % 60);
}

/// Run `cmd` in the workspace root, echoing it; an error names the command and its exit status.
pub fn run_command(cmd: &mut Command) -> Result {
    let shown = format!(
        "{} {}",
        cmd.get_program().to_string_lossy(),
        cmd.get_args().map(|a| a.to_string_lossy()).collect::<Vec<_>>().join(" ")
    );
    println!("    $ {shown}");
    let status = cmd.current_dir(root()).status().map_err(|e| format!("cannot run `{shown}`: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`{shown}` failed ({status})"))
    }
}

/// The cargo that runs us (so `cargo +toolchain xtask` stays on that toolchain).
pub fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}
