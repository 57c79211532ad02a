//! The FMUs through third-party importers: fmpy (validate, simulate, a Python master, state and
//! bad-call checks), ecospy with the SSP archive, and the Rust `fmi` crate (`ecowalker fmu cosim`),
//! each compared with the native `ecowalker simulate`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use ecowalker_tests::{analyze_summary, ecowalker, fixture_dir, python, read_json, read_recording, run_ok, venv_bin};

/// The FMUs and the SSP, built once for all tests.
fn fmu_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = fixture_dir("e2e-fmus");
        run_ok(ecowalker().args(["fmu", "build", "--out-dir"]).arg(&dir));
        dir
    })
}

/// The native 120 s walk of gas-sol: recording and summary.
fn native() -> &'static (Csv, serde_json::Value) {
    static NATIVE: OnceLock<(Csv, serde_json::Value)> = OnceLock::new();
    NATIVE.get_or_init(|| {
        let dir = fixture_dir("e2e-native");
        let (csv, json) = (dir.join("native.csv"), dir.join("native.json"));
        run_ok(ecowalker().args(["simulate", "--out"]).arg(&csv).arg("--json").arg(&json));
        (read_recording(&csv), read_json(&json))
    })
}

fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fmu").join(name)
}

/// A recording read back, with its columns by name.
type Csv = ecowalker_model::Recording;

/// A recording's column that must be there.
trait Col {
    fn col(&self, name: &str) -> &[f64];
}

impl Col for Csv {
    fn col(&self, name: &str) -> &[f64] {
        self.get(name).unwrap_or_else(|e| panic!("{e}"))
    }
}

/// Analyses a co-simulated recording with the same analysis as `simulate` (gas-sol).
fn analyze(csv: &Path) -> serde_json::Value {
    analyze_summary(csv, &["--config", "gas-sol"])
}

/// A Gauss-Seidel master (docs/fmu.md) reproduces `simulate` bit for bit: every column both
/// recordings have, over the whole 120 s, and so the summary's figures.
fn assert_reproduces_native(what: &str, csv: &Path) {
    let (native_csv, native_json) = native();
    let run = read_recording(csv);
    let mut compared = 0;
    for name in native_csv.names.iter().filter(|n| run.get(n).is_ok()) {
        assert_eq!(run.col(name), native_csv.col(name), "{what}: {name} differs from simulate");
        compared += 1;
    }
    assert!(compared >= 20 && run.col("time_s").len() == 120_000, "{what}: {compared} columns compared");
    let summary = analyze(csv);
    for key in ["speed_mps", "cot_total", "cot_net", "ankle_power_amplification"] {
        assert_eq!(summary[key], native_json[key], "{what}: {key}");
    }
    eprintln!("{what}: {compared} columns equal simulate's bit for bit over 120 s");
}

fn columns_of_native() -> String {
    native().0.names.join(",")
}

#[test]
fn fmpy_validate_passes_on_all_four_fmus() {
    for standard in ["fmi2", "fmi3"] {
        for component in ["EcoWalkerPlant", "EcoWalkerController"] {
            let fmu = fmu_dir().join(standard).join(format!("{component}.fmu"));
            let out = Command::new(venv_bin("fmpy")).arg("validate").arg(&fmu).output().unwrap();
            let text = String::from_utf8_lossy(&out.stdout);
            assert!(out.status.success() && text.contains("No problems found"), "{}: {text}", fmu.display());
        }
    }
}

#[test]
fn fmpy_simulates_each_fmu_alone_from_an_input_file() {
    let dir = tempfile::tempdir().unwrap();
    // Plant: 1 A on the left hip, nothing else; the joint torque is kt * 9 * 1 A while the motor is slow.
    let plant_in = dir.path().join("plant_in.csv");
    std::fs::write(
        &plant_in,
        "time,left_hip_current_command_a,left_knee_current_command_a,right_hip_current_command_a,right_knee_current_command_a,belt_speed_mps\n0,1,0,0,0,0\n2,1,0,0,0,0\n",
    )
    .unwrap();
    // Controller: all angles at 0.
    let ctrl_in = dir.path().join("ctrl_in.csv");
    std::fs::write(
        &ctrl_in,
        "time,left_hip_angle_rad,left_knee_angle_rad,right_hip_angle_rad,right_knee_angle_rad\n0,0,0,0,0\n2,0,0,0,0\n",
    )
    .unwrap();
    for standard in ["fmi2", "fmi3"] {
        for (component, input) in [("EcoWalkerPlant", &plant_in), ("EcoWalkerController", &ctrl_in)] {
            let fmu = fmu_dir().join(standard).join(format!("{component}.fmu"));
            let out_csv = dir.path().join(format!("{standard}-{component}.csv"));
            let out = Command::new(venv_bin("fmpy"))
                .arg("simulate")
                .arg(&fmu)
                .arg("--input-file")
                .arg(input)
                .args(["--stop-time", "2", "--output-interval", "0.001", "--output-file"])
                .arg(&out_csv)
                .output()
                .unwrap();
            assert!(out.status.success(), "{}: {}", fmu.display(), String::from_utf8_lossy(&out.stderr));
            let r = read_recording(&out_csv);
            assert_eq!(r.col("time").len(), 2001, "{component}: 2 s at 1 ms");
            assert!(r.columns.iter().all(|c| c.iter().all(|x| x.is_finite())), "{component}: non-finite output");
            if component == "EcoWalkerPlant" {
                let torque = r.col("left_hip_motor_torque_nm")[0];
                assert!((torque - 0.025 * 9.0).abs() < 1e-12, "{standard}: 1 A gives {torque} N m, expected 0.225");
            } else {
                // At the first sample (phase 0, cos = 1) the hip reference is the start-up's share of
                // the amplitude plus the offset; kp times it, with the measured angle at 0.
                let k = ecowalker_model::presets::preset("gas-sol").unwrap().controller;
                let reference = (k.startup_amplitude_fraction * k.hip_amplitude_deg + k.hip_offset_deg).to_radians();
                let current = r.col("left_hip_current_command_a")[0];
                assert!((current - k.hip_kp_a_per_rad * reference).abs() < 1e-9, "{standard}: hip current {current}");
            }
        }
    }
}

/// tests/fmu/fmpy_loop.py on the FMUs of `standard` for `duration` s into `out`, with `args`.
fn run_fmpy_loop(standard: &str, duration: &str, out: &Path, args: &[&std::ffi::OsStr]) {
    let d = fmu_dir().join(standard);
    let status = Command::new(python())
        .arg(script("fmpy_loop.py"))
        .arg(d.join("EcoWalkerPlant.fmu"))
        .arg(d.join("EcoWalkerController.fmu"))
        .arg(duration)
        .arg(out)
        .args(args)
        .status()
        .unwrap();
    assert!(status.success(), "fmpy loop ({standard}, {args:?}) failed");
}

/// The fmpy loop of `standard` over 120 s, written to `dir`.
fn fmpy_loop(standard: &str, dir: &Path) -> PathBuf {
    let out = dir.join(format!("loop-{standard}.csv"));
    run_fmpy_loop(standard, "120", &out, &["--columns".as_ref(), columns_of_native().as_ref()]);
    out
}

#[test]
fn fmpy_master_reproduces_native_fmi2_and_fmi3_agree() {
    let dir = tempfile::tempdir().unwrap();
    let a = fmpy_loop("fmi2", dir.path());
    assert_reproduces_native("fmpy master, FMI 2.0", &a);
    let b = fmpy_loop("fmi3", dir.path());
    assert_reproduces_native("fmpy master, FMI 3.0", &b);
    let (a, b) = (read_recording(&a), read_recording(&b));
    for name in &a.names {
        assert_eq!(a.col(name), b.col(name), "FMI 2.0 and FMI 3.0 disagree on {name}");
    }
}

/// What a master cannot change: constant steps, steps passed as differences of grid times
/// (`(k+1) h - k h`, different from `h` in the last bits on most steps) and a run restarted at 1 s
/// from serialised states in new instances give the same recording, bit for bit, over 11 s of walking
/// (FMI 2.0 and 3.0; every output of both FMUs).
#[test]
fn grid_stepping_and_a_restart_from_saved_states_change_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for standard in ["fmi2", "fmi3"] {
        let run = |name: &str, args: &[&str]| {
            let out = dir.path().join(format!("{standard}-{name}.csv"));
            let args: Vec<&std::ffi::OsStr> = args.iter().map(|a| a.as_ref()).collect();
            run_fmpy_loop(standard, "11", &out, &args);
            read_recording(&out)
        };
        let constant = run("constant", &["--stepping", "constant"]);
        let grid = run("grid", &["--stepping", "grid"]);
        let restarted = run("restarted", &["--stepping", "grid", "--restart-at", "1"]);
        assert_eq!(constant.col("time_s").len(), 11_000, "{standard}: the walk must last the 11 s");
        let z = constant.col("trunk_z_m");
        assert!(z[z.len() - 1] > 0.3, "{standard}: the robot must still walk");
        for name in &constant.names {
            assert_eq!(constant.col(name), grid.col(name), "{standard}: grid steps change {name}");
            assert_eq!(constant.col(name), restarted.col(name), "{standard}: the restart changes {name}");
        }
    }
}

#[test]
fn a_tuned_configuration_file_runs_in_the_fmus_as_in_simulate() {
    // The committed result of `ecowalker tune --config sol --objective speed`.
    let tuned = Path::new(env!("CARGO_MANIFEST_DIR")).join("../sweeps/tuned/tuned-sol-speed.json");
    let native_csv = runs_in_the_fmus_as_in_simulate(tuned.as_os_str(), &|n| n.starts_with("trunk_"));
    // And it is not the preset's walk: the tuned CPG is much faster.
    let x = native_csv.col("trunk_x_m");
    assert!(x[x.len() - 1] > 15.0, "the tuned walk covers {} m in 20 s", x[x.len() - 1]);
}

#[test]
fn rust_fmi_importer_reproduces_native_fmi2_and_fmi3() {
    for standard in ["fmi2", "fmi3"] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("cosim.csv");
        let d = fmu_dir().join(standard);
        run_ok(
            ecowalker()
                .args(["fmu", "cosim", "--plant"])
                .arg(d.join("EcoWalkerPlant.fmu"))
                .arg("--controller")
                .arg(d.join("EcoWalkerController.fmu"))
                .arg("--out")
                .arg(&out),
        );
        assert_reproduces_native(&format!("Rust fmi importer, {standard}"), &out);
    }
}

/// The native 120 s walk of gas-sol with one sample of command latency (what a Jacobi master imposes).
fn native_latency_1() -> &'static (Csv, serde_json::Value) {
    static NATIVE: OnceLock<(Csv, serde_json::Value)> = OnceLock::new();
    NATIVE.get_or_init(|| {
        let dir = fixture_dir("e2e-native-latency");
        let (csv, json) = (dir.join("native-latency.csv"), dir.join("native-latency.json"));
        run_ok(
            ecowalker()
                .args(["simulate", "--set", "protocol.command_latency_samples=1", "--out"])
                .arg(&csv)
                .arg("--json")
                .arg(&json),
        );
        (read_recording(&csv), read_json(&json))
    })
}

/// ecos is a Jacobi master (it steps every FMU, then reads every output, then passes them on), so
/// the controller's commands reach the plant one communication step late: ecospy with the SSP must
/// reproduce the native loop with that latency (speed and CoT within 0.5 %, angles within 0.1 deg
/// over 10 s); how far that loop is from the zero-latency one is printed.
#[test]
fn ecospy_runs_the_ssp_and_reproduces_the_native_loop_with_its_latency() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ecos.csv");
    let status = Command::new(python())
        .arg(script("ecospy_loop.py"))
        .arg(fmu_dir().join("EcoWalker.ssp"))
        .arg("120")
        .arg(&out)
        .arg(columns_of_native())
        .status()
        .unwrap();
    assert!(status.success(), "ecospy failed");
    let summary = analyze(&out);
    assert_eq!(summary["outcome"], "walked", "{summary}");
    let (reference_csv, reference) = native_latency_1();
    for key in ["speed_mps", "cot_total", "cot_net"] {
        let (a, b) = (summary[key].as_f64().unwrap(), reference[key].as_f64().unwrap());
        let rel = (a - b).abs() / b.abs();
        assert!(rel < 0.005, "ecospy: {key} {a} vs native with one sample of latency {b} ({:.3} %)", 100.0 * rel);
        let zero = native().1[key].as_f64().unwrap();
        eprintln!(
            "ecospy: {key} {a}, native with latency 1: {b}, native (no latency): {zero} ({:+.2} %)",
            100.0 * (a - zero) / zero
        );
    }
    let run = read_recording(&out);
    for name in reference_csv.names.iter().filter(|n| n.ends_with("_angle_rad")) {
        let (a, b) = (&run.col(name)[..10_000], &reference_csv.col(name)[..10_000]);
        let worst = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max).to_degrees();
        assert!(worst < 0.1, "ecospy: {name} differs by {worst} deg in the first 10 s");
    }
}

fn checks(mode: &str) {
    let out = Command::new(python()).arg(script("fmu_checks.py")).arg(mode).arg(fmu_dir()).output().unwrap();
    eprintln!("{}", String::from_utf8_lossy(&out.stdout));
    assert!(
        out.status.success(),
        "{mode}: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Every output's declared dependencies (FMI 2.0 and 3.0, plant and controller) are what a scan
/// finds: mid-walk, right after a step, each input is moved alone and the outputs that change are
/// its dependants.
#[test]
fn declared_dependencies_are_the_real_ones() {
    checks("dependencies");
}

/// With logging on, the FMUs say at initialisation what they set up (configuration, parameters
/// changed from it, the step) in a declared category; with logging off, nothing.
#[test]
fn initialisation_is_logged_when_logging_is_on() {
    checks("logging");
}

#[test]
fn saved_and_serialised_states_restore_exactly() {
    checks("state");
}

#[test]
fn several_instances_in_one_process_do_not_share_state() {
    checks("instances");
}

#[test]
fn variable_communication_steps_are_handled() {
    checks("steps");
}

#[test]
fn every_bad_call_returns_an_error_with_a_logged_message() {
    checks("bad-calls");
}

#[test]
fn cosim_refuses_bad_arguments_and_files() {
    let err = ecowalker_tests::run_err(ecowalker().args(["fmu", "cosim", "--plant", "/nonexistent.fmu"]));
    assert!(err.contains("/nonexistent.fmu"), "{err}");
    let err = ecowalker_tests::run_err(ecowalker().args(["fmu", "cosim", "--duration=-1"]));
    assert!(err.contains("--duration"), "{err}");
    let err =
        ecowalker_tests::run_err(ecowalker().args(["fmu", "build", "--lib", "/nonexistent.so", "--out-dir", "/tmp/x"]));
    assert!(err.contains("/nonexistent.so"), "{err}");
}

/// `fmu cosim --no-recording` writes no CSV but still analyses the walk and writes its summary,
/// the same as `simulate`'s (it records the columns the analysis reads).
#[test]
fn cosim_without_a_recording_still_writes_its_summary() {
    let dir = tempfile::tempdir().unwrap();
    let d = fmu_dir().join("fmi2");
    let (cosim, native) = (dir.path().join("cosim.json"), dir.path().join("native.json"));
    run_ok(
        ecowalker()
            .current_dir(dir.path())
            .args(["fmu", "cosim", "--duration", "12", "--no-recording", "--plant"])
            .arg(d.join("EcoWalkerPlant.fmu"))
            .arg("--controller")
            .arg(d.join("EcoWalkerController.fmu"))
            .arg("--json")
            .arg(&cosim),
    );
    run_ok(ecowalker().args(["simulate", "--duration", "12", "--json"]).arg(&native));
    let (a, b) = (read_json(&cosim), read_json(&native));
    for key in ["outcome", "speed_mps", "cot_total", "ankle_power_amplification", "cycles"] {
        assert_eq!(a[key], b[key], "{key}");
    }
    let files: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(files.len(), 2, "only the two summaries: {files:?}");
}

/// `config` (a file or a built-in name) walked 20 s by `simulate`, by fmpy's loop of the FMUs with
/// the parameters `fmu parameters` gives for it, and by `fmu cosim --config`: every joint angle, and
/// every column `also` picks, the same bit for bit. The native recording.
fn runs_in_the_fmus_as_in_simulate(
    config: &std::ffi::OsStr,
    also: &dyn Fn(&str) -> bool,
) -> ecowalker_model::Recording {
    let dir = tempfile::tempdir().unwrap();
    let native = dir.path().join("native.csv");
    run_ok(ecowalker().args(["simulate", "--duration", "20", "--config"]).arg(config).arg("--out").arg(&native));
    let native_csv = read_recording(&native);
    let compared = |n: &str| n.ends_with("_angle_rad") || also(n);
    // The FMUs' parameters for the file, as a user of another tool gets them.
    let parameters = |component: &str| {
        let out = ecowalker().args(["fmu", "parameters", "--component", component, "--config"]).arg(config).output();
        let out = out.unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let path = dir.path().join(format!("{component}-parameters.json"));
        std::fs::write(&path, &out.stdout).unwrap();
        path
    };
    let (plant_parameters, controller_parameters) = (parameters("plant"), parameters("controller"));
    let set: serde_json::Value = serde_json::from_slice(&std::fs::read(&plant_parameters).unwrap()).unwrap();
    assert!(set.get("start.left_hip_rad").is_some() && set.get("controller.frequency_hz").is_none(), "{set}");
    for standard in ["fmi2", "fmi3"] {
        let out = dir.path().join(format!("{standard}.csv"));
        let columns = native_csv.names.join(",");
        let args = [
            "--plant-parameters".as_ref(),
            plant_parameters.as_os_str(),
            "--controller-parameters".as_ref(),
            controller_parameters.as_os_str(),
            "--columns".as_ref(),
            columns.as_ref(),
        ];
        run_fmpy_loop(standard, "20", &out, &args);
        let run = read_recording(&out);
        for name in native_csv.names.iter().filter(|n| compared(n)) {
            assert_eq!(run.col(name), native_csv.col(name), "{standard}: {name} differs from simulate");
        }
    }
    // The Rust importer (`fmu cosim --config FILE`) sets the file on both FMUs key by key.
    for standard in ["fmi2", "fmi3"] {
        let out = dir.path().join(format!("cosim-{standard}.csv"));
        let d = fmu_dir().join(standard);
        run_ok(
            ecowalker()
                .args(["fmu", "cosim", "--duration", "20", "--config"])
                .arg(config)
                .arg("--plant")
                .arg(d.join("EcoWalkerPlant.fmu"))
                .arg("--controller")
                .arg(d.join("EcoWalkerController.fmu"))
                .arg("--out")
                .arg(&out),
        );
        let run = read_recording(&out);
        for name in native_csv.names.iter().filter(|n| compared(n)) {
            assert_eq!(run.col(name), native_csv.col(name), "fmu cosim {standard}: {name} differs from simulate");
        }
    }
    native_csv
}

/// The passive knee flexion schedule runs in the FMUs as in `simulate`: its low-gain windows (the
/// controller FMU's gain factors) and the knees' currents are simulate's, bit for bit, and the
/// knee's factor is 0 over about 17 % of the walk.
#[test]
fn a_gain_schedule_runs_in_the_fmus_as_in_simulate() {
    let native = runs_in_the_fmus_as_in_simulate("passive-knee-flexion".as_ref(), &|n| {
        n.starts_with("trunk_") || n.ends_with("_factor") || n.ends_with("_knee_current_a")
    });
    let kp = native.col("left_knee_kp_factor");
    let off = kp.iter().filter(|k| **k == 0.0).count() as f64 / kp.len() as f64;
    assert!((0.15..0.19).contains(&off), "the knee's kp factor is 0 over {:.1} % of the walk", 100.0 * off);
}
