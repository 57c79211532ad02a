//! Helpers shared by the end-to-end tests.

use std::path::{Path, PathBuf};
use std::process::Command;

use assert_cmd::cargo::CommandCargoExt;

/// The `ecowalker` program of this build.
pub fn ecowalker() -> Command {
    Command::cargo_bin("ecowalker").expect("ecowalker is built")
}

/// Runs a command that must succeed; returns its standard error.
pub fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(out.status.success(), "failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Runs a command that must fail; returns its standard error.
pub fn run_err(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(!out.status.success(), "expected a failure, got success: {}", String::from_utf8_lossy(&out.stdout));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The `rerun` program of the project's virtual environment (scripts/test-all.sh installs it).
pub fn rerun_cli() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin/rerun");
    assert!(p.exists(), "{} is missing: run scripts/test-all.sh, which installs tests/requirements.txt", p.display());
    p
}

/// A program of the project's virtual environment (scripts/test-all.sh installs fmpy and ecospy into it).
pub fn venv_bin(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin").join(name);
    assert!(p.exists(), "{} is missing: run scripts/test-all.sh, which installs tests/requirements.txt", p.display());
    p
}

/// The Python of the project's virtual environment.
pub fn python() -> PathBuf {
    venv_bin("python")
}

/// A JSON file's value.
pub fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))).unwrap()
}

/// `ecowalker analyze CSV ARGS... --summary-json`: the summary, written beside the recording.
pub fn analyze_summary(csv: &Path, args: &[&str]) -> serde_json::Value {
    let json = csv.with_extension("json");
    run_ok(ecowalker().arg("analyze").arg(csv).args(args).arg("--summary-json").arg(&json));
    read_json(&json)
}
