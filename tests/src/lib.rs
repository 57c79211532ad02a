//! What the workspace's end-to-end tests (tests/tests/) share: running the `ecowalker` program and
//! the project's Python tools, fixtures, reading what they write, and the sources' layout check.

pub mod source_layout;

use std::path::{Path, PathBuf};
use std::process::Command;

use assert_cmd::cargo::CommandCargoExt;

/// The `ecowalker` program of this build.
pub fn ecowalker() -> Command {
    Command::cargo_bin("ecowalker").expect("ecowalker is built")
}

/// The directory `name` for a fixture that the tests of one run share from a static (statics are never
/// dropped, so a temporary directory there would outlive the run). It lies under cargo's `target/tmp`
/// and is emptied when made: each run replaces the last run's fixture instead of leaving one behind.
pub fn fixture_dir(name: &str) -> PathBuf {
    let dir = target_tmp_dir().join("fixtures").join(name);
    match std::fs::remove_dir_all(&dir) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => panic!("cannot empty {}: {e}", dir.display()),
    }
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    dir
}

/// Runs a command that must succeed; returns its standard error.
pub fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(out.status.success(), "failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Runs a command that must fail; returns its standard error.
/// Runs a command that must be refused as bad input (exit code 2); returns its standard error.
pub fn run_err(cmd: &mut Command) -> String {
    run_code(cmd, 2)
}

/// Runs a command that must fail with exit `code` (1 a runtime failure, 2 bad input, 3 a safety
/// stop); returns its standard error.
pub fn run_code(cmd: &mut Command, code: i32) -> String {
    let out = cmd.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(code), "{cmd:?}: expected exit code {code}: {err}");
    err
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

/// `ecowalker analyze CSV ARGS... --json`: the summary, written beside the recording.
pub fn analyze_summary(csv: &Path, args: &[&str]) -> serde_json::Value {
    let json = csv.with_extension("json");
    run_ok(ecowalker().arg("analyze").arg(csv).args(args).arg("--json").arg(&json));
    read_json(&json)
}

/// Runs a command that must succeed; returns its standard output.
pub fn run_stdout(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Runs a Python script in the project's environment; returns what it printed.
pub fn python_stdout(script: &str) -> String {
    run_stdout(Command::new(python()).arg("-c").arg(script))
}

/// A 2 x 3 sweep grid of 12 s walks (the last 6 s analysed, the 9.33 s start-up ramp they were written with): a few seconds in all.
pub const SWEEP_SPEC: &str = r#"{
    "name": "e2e grid",
    "config": "sol",
    "set": { "protocol.duration_s": 12.0, "protocol.transient_s": 6.0, "controller.startup_ramp_s": 9.3293 },
    "grid": [
        { "parameter": "ankle.k_total_n_per_mm", "values": [4.0, 7.0] },
        { "parameter": "ankle.sol_fraction", "values": [0.5, 0.75, 1.0] }
    ]
}"#;

/// Asserts (pandas, exactly) that two sweep folders hold the same results but for the wall time;
/// returns the number of points and of walks that walked.
pub fn assert_same_sweep_results(a: &Path, b: &Path) -> (usize, usize) {
    let printed = python_stdout(&format!(
        r#"
import pandas as pd
a = pd.read_parquet({a:?}).sort_values("point_id").drop(columns="wall_time_s").reset_index(drop=True)
b = pd.read_parquet({b:?}).sort_values("point_id").drop(columns="wall_time_s").reset_index(drop=True)
pd.testing.assert_frame_equal(a, b, check_exact=True)
print(len(a), (a.outcome == "walked").sum())
"#,
        a = a.display().to_string(),
        b = b.display().to_string()
    ));
    let n: Vec<usize> = printed.split_whitespace().map(|x| x.parse().unwrap()).collect();
    (n[0], n[1])
}

/// Cargo's `target/tmp` of this build (what `CARGO_TARGET_TMPDIR` names for a test binary; a library
/// has no such variable): the test binaries run from `target/PROFILE/deps/`.
fn target_tmp_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    exe.ancestors().nth(3).expect("target/PROFILE/deps/BINARY").join("tmp")
}

/// A recording (a CSV of `simulate`, the bridge or an importer) read back; a file that cannot be
/// read fails the test with its reason.
pub fn read_recording(path: &Path) -> ecowalker_model::Recording {
    ecowalker_io::recording_csv::read(path).unwrap_or_else(|e| panic!("{e}"))
}

/// The repository's root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `--platform-lib PLATFORM=PATH` arguments for the Windows and Linux aarch64 FMU libraries, built
/// once per run by scripts/build-fmu-platforms.sh (a no-op when they are fresh; scripts/test-all.sh
/// runs it before the suite).
pub fn foreign_platform_libs() -> &'static [String] {
    static ARGS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    ARGS.get_or_init(|| {
        let libs = run_stdout(&mut Command::new(repo().join("scripts/build-fmu-platforms.sh")));
        let mut args = Vec::new();
        for line in libs.lines().filter(|l| l.contains('=')) {
            let (platform, path) = line.split_once('=').unwrap();
            args.push("--platform-lib".to_string());
            args.push(format!("{platform}={}", repo().join(path).display()));
        }
        assert_eq!(args.len(), 4, "build-fmu-platforms.sh printed {libs}");
        args
    })
}

/// A pinned version of tests/requirements.txt (one source for the version a test installs).
pub fn pinned(package: &str) -> String {
    let text = std::fs::read_to_string(repo().join("tests/requirements.txt")).unwrap();
    let line = text
        .lines()
        .find(|l| l.split("==").next() == Some(package))
        .unwrap_or_else(|| panic!("{package} is not pinned in tests/requirements.txt"));
    line.trim().to_string()
}
