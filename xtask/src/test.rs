//! `cargo xtask test`: every check CI runs, in order of cost: Rust style and lints (the venv from the
//! pinned requirements, with the package installed editable, is set up meanwhile), Python style and
//! lints (ruff), packaging, then the Python tests (pytest + fmpy) against the packaged FMUs with the
//! Rust tests building and running beside them.

use crate::{cargo, dist, root, run_command, step, target_dir, Result};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const REQUIREMENTS: &str = "tests/python/requirements.txt";
/// The Python package (`pip install -e` of this directory) and its `pyproject.toml` (ruff's configuration).
const PACKAGE: &str = "python";
const PYPROJECT: &str = "python/pyproject.toml";
/// What ruff formats and lints.
const PYTHON_SOURCES: [&str; 2] = ["python", "tests/python"];

pub fn run(pytest_args: &[String]) -> Result {
    step("style: cargo fmt --all --check");
    run_command(cargo().args(["fmt", "--all", "--check"]))?;

    // The venv downloads and installs (network and disk) while clippy compiles (CPU).
    let venv_log = target_dir().join("venv-setup.log");
    let venv_job = std::thread::spawn({
        let log = venv_log.clone();
        move || venv_to(Some(&log))
    });
    step("lints: cargo clippy --workspace --all-targets -- -D warnings");
    let clippy = run_command(cargo().args(["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]));
    let python = venv_job.join().map_err(|_| "the venv set-up thread panicked".to_string())?;
    clippy?;
    let python = python.map_err(|e| format!("{e}\n{}", tail(&venv_log, 40)))?;

    step("Python style: ruff format --check");
    run_command(
        Command::new(&python).args(["-m", "ruff", "format", "--check", "--config", PYPROJECT]).args(PYTHON_SOURCES),
    )?;
    step("Python lints: ruff check");
    run_command(Command::new(&python).args(["-m", "ruff", "check", "--config", PYPROJECT]).args(PYTHON_SOURCES))?;

    dist::run()?;

    // The Rust tests build and run beside pytest: most of pytest keeps one core busy, the
    // build fills the other. Their output is kept in a log and shown when they end.
    let rust_log = target_dir().join("rust-tests.log");
    step(&format!("Rust tests (cargo test --workspace) started beside pytest; output in {}", rust_log.display()));
    let mut rust_tests = spawn_logged(cargo().args(["test", "--workspace"]), &rust_log)?;

    step("Python tests (pytest tests/python, one line per test, the 25 slowest timed)");
    let pytest = run_command(
        Command::new(&python)
            // -v: one line per test as it finishes (the Python suite runs for minutes).
            .args(["-m", "pytest", "tests/python", "-ra", "-v", "--durations=25"])
            .args(pytest_args)
            .env("HYDROPNEUMATIC_DIST", root().join("dist")),
    );
    step("waiting for the Rust tests");
    let rust_status = rust_tests.wait().map_err(|e| format!("cannot wait for cargo test: {e}"))?;
    let rust_output = fs::read_to_string(&rust_log).unwrap_or_default();
    if rust_status.success() {
        step("Rust tests: every test binary passed");
        for line in rust_output.lines().filter(|l| l.starts_with("test result:") || l.contains("Running ")) {
            println!("    {}", line.trim());
        }
    } else {
        println!("{rust_output}");
    }
    pytest?;
    if !rust_status.success() {
        return Err(format!("`cargo test --workspace` failed ({rust_status}); its output is above"));
    }
    step("all tests passed");
    Ok(())
}

/// Start `cmd` in the workspace root with stdout and stderr into `log`.
fn spawn_logged(cmd: &mut Command, log: &Path) -> Result<std::process::Child> {
    let file = fs::File::create(log).map_err(|e| format!("cannot create {}: {e}", log.display()))?;
    let err = file.try_clone().map_err(|e| format!("cannot open {}: {e}", log.display()))?;
    println!("    $ {}", shown(cmd));
    cmd.current_dir(root())
        .stdout(Stdio::from(file))
        .stderr(Stdio::from(err))
        .spawn()
        .map_err(|e| format!("cannot run `{}`: {e}", shown(cmd)))
}

/// Run `cmd` in the workspace root: output inherited, or appended to `log`.
fn run_maybe_logged(cmd: &mut Command, log: Option<&Path>) -> Result {
    let Some(log) = log else { return run_command(cmd) };
    let file = fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .map_err(|e| format!("cannot open {}: {e}", log.display()))?;
    let err = file.try_clone().map_err(|e| format!("cannot open {}: {e}", log.display()))?;
    let status = cmd
        .current_dir(root())
        .stdout(Stdio::from(file))
        .stderr(Stdio::from(err))
        .status()
        .map_err(|e| format!("cannot run `{}`: {e}", shown(cmd)))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`{}` failed ({status})", shown(cmd)))
    }
}

fn shown(cmd: &Command) -> String {
    format!(
        "{} {}",
        cmd.get_program().to_string_lossy(),
        cmd.get_args().map(|a| a.to_string_lossy()).collect::<Vec<_>>().join(" ")
    )
}

/// The last `n` lines of `log`, to show with an error.
fn tail(log: &Path, n: usize) -> String {
    let text = fs::read_to_string(log).unwrap_or_default();
    let lines: Vec<&str> = text.lines().collect();
    format!("last lines of {}:\n{}", log.display(), lines[lines.len().saturating_sub(n)..].join("\n"))
}

/// `.venv` with the pinned requirements and the package installed editable (`pip install -e python`);
/// (re)created when missing or when the requirements or the package's pyproject.toml changed since it
/// was built (a copy of both is kept inside it).
pub fn venv() -> Result<PathBuf> {
    venv_to(None)
}

/// [`venv`], with pip's output appended to `log` when given (the set-up then runs beside other work).
fn venv_to(log: Option<&Path>) -> Result<PathBuf> {
    let root = root();
    let venv = root.join(".venv");
    let python = venv.join(if cfg!(windows) { "Scripts/python.exe" } else { "bin/python" });
    let read = |file: &str| fs::read_to_string(root.join(file)).map_err(|e| format!("cannot read {file}: {e}"));
    let requirements = format!("{}\n# {PYPROJECT}\n{}", read(REQUIREMENTS)?, read(PYPROJECT)?);
    let stamp = venv.join("installed-requirements.txt");
    if python.exists() && fs::read_to_string(&stamp).ok().as_deref() == Some(requirements.as_str()) {
        step(&format!("Python venv {} is up to date", venv.display()));
        return Ok(python);
    }
    if let Some(log) = log {
        if let Some(dir) = log.parent() {
            fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        step(&format!("setting up the Python venv beside the next step; pip's output in {}", log.display()));
        fs::write(log, "").map_err(|e| format!("cannot write {}: {e}", log.display()))?;
    }
    if venv.exists() {
        step(&format!("requirements changed: recreating {}", venv.display()));
        fs::remove_dir_all(&venv).map_err(|e| format!("cannot remove {}: {e}", venv.display()))?;
    } else {
        step(&format!("creating the Python venv {}", venv.display()));
    }
    run_maybe_logged(Command::new(system_python()).args(["-m", "venv"]).arg(&venv), log)?;
    run_maybe_logged(
        Command::new(&python).args([
            "-m",
            "pip",
            "install",
            "--disable-pip-version-check",
            "--progress-bar",
            if log.is_some() { "off" } else { "on" },
            // pip compiles the bytecode at install (18 of its 30 CPU-seconds), and that stays:
            // with PYTHONDONTWRITEBYTECODE set, as on CI machines, Python would otherwise compile
            // numpy, pandas, scipy, distributed … from source in every process, every run
            // (`--no-compile` made a cold test run take 1,047 CPU-seconds instead of 599).
            "-r",
            REQUIREMENTS,
        ]),
        log,
    )?;
    // the dependencies are pinned above; the package itself links to the source tree
    run_maybe_logged(
        Command::new(&python).args([
            "-m",
            "pip",
            "install",
            "--disable-pip-version-check",
            "--quiet",
            "--no-deps",
            "--no-build-isolation",
            "-e",
            PACKAGE,
        ]),
        log,
    )?;
    if log.is_some() {
        step(&format!("Python venv {} ready", venv.display()));
    }
    write_stamp(&stamp, &requirements)?;
    Ok(python)
}

fn system_python() -> String {
    std::env::var("PYTHON").unwrap_or_else(|_| if cfg!(windows) { "python".into() } else { "python3".into() })
}

fn write_stamp(stamp: &Path, requirements: &str) -> Result {
    fs::write(stamp, requirements).map_err(|e| format!("cannot write {}: {e}", stamp.display()))
}
