//! The `ecowalker` program end to end: outputs, determinism and bad input.

use std::path::Path;

use ecowalker_tests::{ecowalker, read_json, run_code, run_err, run_ok, run_stdout};

/// A short walk: 12 s with the first 5 s dropped.
fn short_walk(dir: &Path, name: &str, extra: &[&str]) -> (std::path::PathBuf, serde_json::Value) {
    let csv = dir.join(format!("{name}.csv"));
    let json = dir.join(format!("{name}.json"));
    let out = ecowalker()
        .args([
            "simulate",
            "--duration",
            "12",
            "--set",
            "protocol.transient_s=5",
            "--set",
            "controller.startup_ramp_s=2",
        ])
        .args(extra)
        .arg("--out")
        .arg(&csv)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert!(out.status.success(), "simulate failed: {}", String::from_utf8_lossy(&out.stderr));
    let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    (csv, summary)
}

#[test]
fn simulate_writes_recording_and_summary_and_analyze_agrees() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, summary) = short_walk(dir.path(), "walk", &[]);
    for key in ["speed_mps", "cot_total", "cot_net", "ankle_power_amplification", "mean_power_w", "cycles", "fell"] {
        assert!(summary.get(key).is_some(), "summary lacks {key}: {summary}");
    }
    assert_eq!(summary["fell"], false, "{summary}");
    assert!(summary["cycles"].as_u64().unwrap() >= 4, "{summary}");
    let names = ecowalker_io::recording_csv::read(&csv).unwrap().names;
    for col in ["time_s", "left_knee_angle_rad", "right_ankle_power_paper_w", "left_grf_z_n", "left_sol_force_n"] {
        assert!(names.iter().any(|c| c == col), "no column {col}");
    }
    // The same analysis from the written file gives the same numbers.
    let json2 = dir.path().join("again.json");
    let out = ecowalker().arg("analyze").arg(&csv).args(["--transient", "5", "--json"]).arg(&json2).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let again: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json2).unwrap()).unwrap();
    for key in ["speed_mps", "cot_total", "ankle_power_amplification", "cycles"] {
        assert_eq!(summary[key], again[key], "{key}");
    }
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("walking speed") && table.contains("paper"), "{table}");
}

#[test]
fn same_configuration_gives_bit_identical_recordings() {
    let dir = tempfile::tempdir().unwrap();
    let (a, _) = short_walk(dir.path(), "a", &["--config", "sol"]);
    let (b, _) = short_walk(dir.path(), "b", &["--config", "sol"]);
    assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
}

#[test]
fn analyze_uses_the_configuration_saved_beside_the_recording() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, _) = short_walk(dir.path(), "gas", &["--config", "gas"]);
    assert!(dir.path().join("gas.config.json").exists());
    let out = ecowalker().arg("analyze").arg(&csv).args(["--transient", "5"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(
        String::from_utf8_lossy(&out.stdout).starts_with("EcoWalker gas "),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
}

#[test]
fn unknown_configuration_is_refused() {
    let e = run_err(ecowalker().args(["simulate", "--config", "soleus", "--no-recording"]));
    assert!(e.contains("unknown configuration `soleus`"), "{e}");
}

#[test]
fn malformed_json_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bad.json");
    std::fs::write(&f, "{ \"base\": \"sol\", ").unwrap();
    let e = run_err(ecowalker().args(["simulate", "--no-recording", "--config"]).arg(&f));
    assert!(e.contains("malformed configuration JSON"), "{e}");
    std::fs::write(&f, r#"{"base": "sol", "springs": {"k_sol": 3}}"#).unwrap();
    let e = run_err(ecowalker().args(["simulate", "--no-recording", "--config"]).arg(&f));
    assert!(e.contains("springs.k_sol"), "{e}");
}

#[test]
fn negative_duration_is_refused() {
    let e = run_err(ecowalker().args(["simulate", "--no-recording", "--duration", "-3"]));
    assert!(e.contains("--duration"), "{e}");
}

#[test]
fn negative_stiffness_is_refused_with_its_key() {
    let e = run_err(ecowalker().args(["simulate", "--no-recording", "--set", "springs.k_gas_n_per_mm=-1.4"]));
    assert!(e.contains("springs.k_gas_n_per_mm"), "{e}");
    let e = run_err(ecowalker().args(["simulate", "--no-recording", "--set", "springs.k_gass=1"]));
    assert!(e.contains("unknown configuration key `springs.k_gass`"), "{e}");
}

#[test]
fn recording_with_missing_or_bad_columns_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("r.csv");
    std::fs::write(&f, "time_s,trunk_x_m\n0,0\n0.001,0\n").unwrap();
    let e = run_err(ecowalker().arg("analyze").arg(&f));
    assert!(e.contains("left_hip_angle_rad"), "{e}");
    std::fs::write(&f, "time_s,trunk_x_m\n0,zero\n").unwrap();
    let e = run_err(ecowalker().arg("analyze").arg(&f));
    assert!(e.contains("trunk_x_m") && e.contains("not a number"), "{e}");
    let e = run_err(ecowalker().arg("analyze").arg(dir.path().join("missing.csv")));
    assert!(e.contains("missing.csv"), "{e}");
}

#[test]
fn an_output_folder_that_does_not_exist_is_refused_before_the_walk() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("no-such-dir").join("run.csv");
    let e = run_err(ecowalker().args(["simulate", "--duration", "1", "--out"]).arg(&target));
    assert!(e.contains("no-such-dir"), "{e}");
    // Refused before simulating: no walk was reported.
    assert!(!e.contains("simulated"), "{e}");
}

/// A write that fails at its end (the target's name is taken by a folder, so the finished file
/// cannot be renamed into place) is a runtime failure that leaves nothing behind: no partial file,
/// no temporary one.
#[test]
fn a_failed_write_leaves_nothing_behind() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("run.csv");
    std::fs::create_dir(&target).unwrap();
    std::fs::write(target.join("keep"), "x").unwrap();
    let e = ecowalker_tests::run_code(ecowalker().args(["simulate", "--duration", "1", "--out"]).arg(&target), 1);
    assert!(e.contains("run.csv"), "{e}");
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(left, vec![std::ffi::OsString::from("run.csv")], "left behind: {left:?}");
    assert!(target.join("keep").exists(), "the folder in the way is untouched");
}

/// The quick subset of the robustness set (three friction coefficients from 0.5 to 1.2, three
/// perturbed starts, three assumed parameters -10 %/+10 %, the 0.25 ms and 1 ms steps; all three
/// configurations, the full 120 s protocol each): every case walks with its swing feet clear of the
/// ground. `ecowalker robustness` runs the whole set (README).
#[test]
fn the_quick_robustness_set_walks() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("robustness.json");
    let out = ecowalker().args(["robustness", "--quick", "--json"]).arg(&json).output().unwrap();
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let configs = report["configs"].as_array().unwrap();
    assert_eq!(configs.len(), 3, "{report}");
    for c in configs {
        let results = c["results"].as_array().unwrap();
        assert_eq!(results.len(), 3 + 3 + 2 * 3 + 2, "{}: the quick set", c["config"]);
        for r in results {
            assert_eq!(r["walks"], true, "{}: {} does not walk\n{table}", c["config"], r["case"]["label"]);
            assert_eq!(r["swing_contacts"], 0, "{}: {}", c["config"], r["case"]["label"]);
        }
    }
}

/// The paper's Table IV stands beside the paper's configuration only (a walk's duration and
/// transient do not change the robot); a modified one says so and shows none. A short walk is
/// analysed after a quarter of it instead of the protocol's 20 s.
#[test]
fn the_paper_column_stands_only_beside_the_paper_configuration() {
    let dir = tempfile::tempdir().unwrap();
    let walk = |name: &str, extra: &[&str]| {
        let json = dir.path().join(format!("{name}.json"));
        let out = ecowalker()
            .args(["simulate", "--duration", "12", "--no-recording"])
            .args(extra)
            .arg("--json")
            .arg(&json)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        (String::from_utf8_lossy(&out.stdout).into_owned(), summary, String::from_utf8_lossy(&out.stderr).into_owned())
    };
    let (table, summary, said) = walk("paper", &[]);
    assert_eq!(summary["paper"]["ankle_power_amplification"], 2.73, "{summary}");
    assert!(table.contains("2.73") && !table.contains("modified"), "{table}");
    // 12 s: the analysis leaves out a quarter of the walk, and says so.
    assert!(said.contains("leaves out its first 3.00 s"), "{said}");
    assert!(summary["analysis"]["window_s"][0].as_f64().unwrap() >= 3.0, "{summary}");
    let (table, summary, _) = walk("modified", &["--set", "springs.k_sol_n_per_mm=2"]);
    assert!(summary["paper"].is_null(), "{summary}");
    assert!(table.contains("gas-sol (modified)") && !table.contains("2.73"), "{table}");
    // An explicit transient is kept.
    let (_, summary, said) = walk("transient", &["--transient", "6"]);
    assert!(!said.contains("leaves out"), "{said}");
    assert!(summary["analysis"]["window_s"][0].as_f64().unwrap() >= 6.0, "{summary}");
}

/// The README's first command on a machine without libclang (here: `dpkg` says libclang-dev is
/// not installed) installs it before building, then runs the main job; `apt-get` and `cargo` are
/// stand-ins that record what they were asked.
#[test]
fn the_first_command_installs_libclang_on_a_machine_without_it() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    let log = dir.path().join("calls.log");
    let stub = |name: &str, body: &str| {
        let p = bin.join(name);
        std::fs::write(&p, format!("#!/bin/sh\n{body}\n")).unwrap();
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
    };
    stub("dpkg", "[ \"$2\" = libclang-dev ] && exit 1; exec /usr/bin/dpkg \"$@\"");
    stub("apt-get", &format!("echo apt-get \"$@\" >> {}", log.display()));
    stub("cargo", &format!("echo cargo \"$@\" >> {}", log.display()));
    stub("sudo", "exec \"$@\"");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/simulate.sh");
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap());
    let out = std::process::Command::new(&script).args(["--rrd", "run.rrd"]).env("PATH", path).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let calls = std::fs::read_to_string(&log).unwrap();
    let lines: Vec<&str> = calls.lines().collect();
    assert_eq!(lines.len(), 3, "{calls}");
    assert!(lines[1].starts_with("apt-get install") && lines[1].ends_with("libclang-dev"), "{calls}");
    assert_eq!(lines[2], "cargo run --release -p ecowalker -- simulate --rrd run.rrd", "{calls}");
}

/// `--threads` means the same in every command that walks in parallel: at least 1.
#[test]
fn threads_is_refused_at_zero_everywhere() {
    const SPEC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../sweeps/stiffness-map.json");
    for args in [
        &["robustness", "--quick", "--threads", "0"][..],
        &["tune", "--config", "gas", "--objective", "cot", "--out", "/tmp/never.json", "--threads", "0"][..],
        &["sweep", "--spec", SPEC, "--out-dir", "/tmp/never-swept", "--threads", "0"][..],
    ] {
        let e = run_err(ecowalker().args(args));
        assert!(e.contains("--threads must be at least 1"), "{args:?}: {e}");
    }
}

/// `config --explain`: every key with its value, unit, range, meaning and source; and a reader that
/// stops early (`| head -1`) ends the output without a panic.
#[test]
fn config_explains_every_key_and_survives_a_closed_pipe() {
    let out = ecowalker().args(["config", "--config", "sol", "--explain"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let json = ecowalker().args(["config", "--config", "sol"]).output().unwrap();
    let config: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    let keys: usize = config.as_object().unwrap().values().filter_map(|v| v.as_object()).map(|o| o.len()).sum();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), keys, "one row per key");
    assert!(rows.iter().all(|r| r.contains("Source:")), "every key has its source");
    let k_sol = rows.iter().find(|r| r.starts_with("springs.k_sol_n_per_mm")).unwrap();
    assert!(k_sol.contains("6.1") && k_sol.contains("N/mm") && k_sol.contains("paper"), "{k_sol}");
    // A closed pipe: the program ends quietly.
    assert_quiet_on_a_closed_pipe(&["config", "--explain"]);
}

/// Runs `ecowalker ARGS` with its output's reader gone at once: it must end with 0 and no panic.
fn assert_quiet_on_a_closed_pipe(args: &[&str]) {
    let mut child = ecowalker()
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let done = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&done.stderr);
    assert!(done.status.success() && !err.contains("panicked"), "{args:?}: {:?} {err}", done.status);
}

/// Every command that prints to standard output ends quietly (exit 0, no panic) when its reader has
/// gone, as `| head` does: the table of `simulate`, a description, completions.
#[test]
fn a_closed_pipe_ends_every_printing_command_quietly() {
    let runs: [&[&str]; 3] = [
        &["simulate", "--duration", "4", "--transient", "1"],
        &["fmu", "description", "--component", "controller"],
        &["completions", "bash"],
    ];
    for args in runs {
        assert_quiet_on_a_closed_pipe(args);
    }
}

/// Shell completions and man pages, generated from the same command-line definition.
#[test]
fn completions_and_man_pages_are_generated_from_the_commands() {
    for shell in ["bash", "zsh", "fish"] {
        let out = ecowalker().args(["completions", shell]).output().unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success() && text.contains("simulate") && text.contains("robustness"), "{shell}");
    }
    let dir = tempfile::tempdir().unwrap();
    let out = ecowalker().args(["man", "--out-dir"]).arg(dir.path()).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for page in ["ecowalker.1", "ecowalker-simulate.1", "ecowalker-bridge.1", "ecowalker-sweep-map.1"] {
        let text = std::fs::read_to_string(dir.path().join(page)).unwrap_or_else(|e| panic!("{page}: {e}"));
        assert!(text.contains(".TH"), "{page} is not a man page");
    }
    let simulate = std::fs::read_to_string(dir.path().join("ecowalker-simulate.1")).unwrap();
    assert!(simulate.contains("transient"), "the simulate page lists its options");
}

/// Every generated table of the README and the docs is the model's: one `figures --check` over the
/// files regenerates them all (the results and Table IV from the three 120 s walks, the robustness
/// set, the step study, the stiffness map, the tuned files walked, the human table, stability,
/// the calibration example, the first run's output, the command list) and fails on any figure that
/// moved past the digits shown; and it can fail: a results table with one figure changed is
/// refused, and `--update` restores it.
#[test]
fn the_generated_tables_are_not_stale() {
    let root = ecowalker_tests::repo();
    let expected: [(&str, &[&str]); 8] = [
        ("README.md", &["first-run", "human"]),
        (
            "docs/results.md",
            &["results", "table-iv", "robustness", "predictions", "knee-flexion", "knee-schedule-tuning", "step"],
        ),
        ("docs/sweeps.md", &["stiffness-map", "tuning"]),
        ("docs/stability.md", &["stability-example", "stability"]),
        ("docs/calibration.md", &["defaults-fit", "calibration-example"]),
        ("docs/human.md", &["human"]),
        ("docs/cli.md", &["commands"]),
        ("docs/parameters.md", &["parameters"]),
    ];
    let files: Vec<_> = expected.iter().map(|(f, _)| root.join(f)).collect();
    let out = ecowalker().args(["figures", "--check"]).args(&files).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    for (file, tables) in expected {
        for table in tables {
            assert!(
                err.contains(&format!("{file}: the {table} table is up to date")),
                "{file}: {table} not checked: {err}"
            );
        }
    }
    // The results table alone, in a file of its own, with one figure moved by its last digit.
    let text = std::fs::read_to_string(root.join("docs/results.md")).unwrap();
    let begin = text.find("<!-- figures:results begin").unwrap();
    let end_marker = "<!-- figures:results end -->";
    let end = text.find(end_marker).unwrap() + end_marker.len();
    let section = format!("{}\n", &text[begin..end]);
    let speed = section.lines().find(|l| l.starts_with("| walking speed [m/s] |")).expect("a speed row");
    let cell = speed.split('|').nth(2).unwrap().trim().to_string();
    let moved = format!("{:.3}", cell.parse::<f64>().unwrap() + 0.001);
    let stale = section.replacen(speed, &speed.replacen(&cell, &moved, 1), 1);
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("results.md");
    std::fs::write(&copy, stale).unwrap();
    let err = ecowalker_tests::run_code(ecowalker().args(["figures", "--check"]).arg(&copy), 1);
    assert!(err.contains("is stale") && err.contains(&moved), "{err}");
    // --update repairs it.
    run_ok(ecowalker().args(["figures", "--update"]).arg(&copy));
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), section);
}

/// docs/model.md's drawing of the robot is the model's geometry: the committed SVG is what
/// `figures --table robot-drawing` draws now.
#[test]
fn the_robot_drawing_is_the_models() {
    let root = ecowalker_tests::repo();
    let now = run_stdout(ecowalker().args(["figures", "--table", "robot-drawing"]));
    let committed = std::fs::read_to_string(root.join("docs/img/robot.svg")).unwrap();
    assert!(
        now == committed,
        "docs/img/robot.svg is stale: ecowalker figures --table robot-drawing > docs/img/robot.svg"
    );
    for label in
        ["SOL", "GAS", "VAS", "toe tendon", "toe spring", "heel", "toe tip", "rocker sole", "hip", "knee", "ankle"]
    {
        assert!(now.contains(label), "the drawing names {label}");
    }
}

/// Every command a user runs shows an example in its help, and the maintainers' `figures` is not
/// in the user's help.
#[test]
fn every_users_command_shows_an_example() {
    let top = run_stdout(ecowalker().arg("--help"));
    assert!(!top.lines().any(|l| l.trim_start().starts_with("figures ")), "{top}");
    let commands: [&[&str]; 25] = [
        &["simulate"],
        &["analyze"],
        &["bench"],
        &["config"],
        &["view"],
        &["fmu"],
        &["fmu", "build"],
        &["fmu", "cosim"],
        &["fmu", "parameters"],
        &["fmu", "description"],
        &["bridge", "run"],
        &["bridge", "virtual-robot"],
        &["bridge", "robot-json"],
        &["sweep"],
        &["sweep", "status"],
        &["sweep", "slurm-script"],
        &["sweep", "map"],
        &["tune"],
        &["robustness"],
        &["human"],
        &["stability"],
        &["calibrate"],
        &["completions"],
        &["man"],
        &["bridge"],
    ];
    for args in commands {
        let help = run_stdout(ecowalker().args(args).arg("--help"));
        let listed = args.len() == 1 && help.contains("Commands:");
        assert!(help.contains("Example") || listed, "ecowalker {} --help shows no example:\n{help}", args.join(" "));
    }
}

/// docs/parameters.md's table is generated from the model's parameter table: `figures --check`
/// fails on a copy where one meaning was edited by hand, and `--update` restores it.
#[test]
fn the_parameter_table_in_the_docs_is_the_codes() {
    let doc = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/parameters.md");
    run_ok(ecowalker().args(["figures", "--check"]).arg(&doc));
    let text = std::fs::read_to_string(&doc).unwrap();
    let edited = text.replacen("Soleus spring stiffness", "SOL spring stiffness", 1);
    assert_ne!(edited, text);
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("parameters.md");
    std::fs::write(&copy, &edited).unwrap();
    let err = ecowalker_tests::run_code(ecowalker().args(["figures", "--check"]).arg(&copy), 1);
    assert!(err.contains("parameters table") && err.contains("is stale"), "{err}");
    run_ok(ecowalker().args(["figures", "--update"]).arg(&copy));
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), text);
    // A file without markers, or with an unknown table, is bad input.
    std::fs::write(&copy, "no tables here\n").unwrap();
    ecowalker_tests::run_code(ecowalker().args(["figures", "--check"]).arg(&copy), 2);
    std::fs::write(&copy, "<!-- figures:nonsense begin -->\n<!-- figures:nonsense end -->\n").unwrap();
    let err = ecowalker_tests::run_code(ecowalker().args(["figures", "--check"]).arg(&copy), 2);
    assert!(err.contains("unknown generated table `nonsense`"), "{err}");
}

/// `compare` sets each configuration's paper controller against its passive knee flexion schedule:
/// both arms walk, the schedule's arm is named for it, the knee starts flexing earlier, every figure
/// of the table is in the JSON, and the robustness sets are walked; bad names are refused.
#[test]
fn compare_sets_the_schedule_against_the_papers_controller() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("compare.json");
    let out =
        run_stdout(ecowalker().args(["compare", "--configs", "sol", "--quick", "--no-human", "--json"]).arg(&json));
    assert!(out.contains("SOL active") && out.contains("SOL passive") && out.contains("robustness cases"), "{out}");
    let report = read_json(&json);
    assert_eq!(report["schedule"], "passive-knee-flexion");
    let c = &report["comparisons"][0];
    assert_eq!(c["active"]["config"], "sol");
    assert_eq!(c["passive"]["config"], "sol+passive-knee-flexion");
    for arm in ["active", "passive"] {
        let a = &c[arm];
        assert_eq!(a["outcome"], "walked", "{arm}: {a}");
        assert_eq!(a["robustness_cases"], 14, "{arm}: the quick set");
        let s = &a["summary"];
        for key in ["ankle_plantarflexion_onset_percent", "knee_flexion_onset_percent", "other_touch_down_percent"] {
            assert!(s[key].as_f64().is_some_and(|v| (0.0..100.0).contains(&v)), "{arm} {key}: {s}");
        }
        let t = &s["step_transition"];
        assert!(t["trailing_leg_momentum_change_kg_mps"].as_f64().is_some_and(f64::is_finite), "{arm}: {t}");
        assert!(t["cycles"].as_u64().unwrap() > 100, "{arm}: both legs' cycles: {t}");
    }
    let onset = |arm: &str| c[arm]["summary"]["knee_flexion_onset_percent"].as_f64().unwrap();
    assert!(onset("passive") < onset("active") - 3.0, "the knee flexes earlier without current");
    let e = run_code(ecowalker().args(["compare", "--schedule", "nope"]), 2);
    assert!(e.contains("nope") && e.contains("passive-knee-flexion"), "{e}");
    let e = run_code(ecowalker().args(["compare", "--configs", "sol+passive-knee-flexion"]), 2);
    assert!(e.contains("not a paper configuration"), "{e}");
}

/// `simulate`'s table and JSON mark each of the paper's figures as fitted or predicted.
#[test]
fn simulate_marks_each_paper_figure_fitted_or_predicted() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("s.json");
    let out = run_stdout(
        ecowalker().args(["simulate", "--duration", "30", "--no-recording", "--no-human", "--json"]).arg(&json),
    );
    let line = |label: &str| out.lines().find(|l| l.starts_with(label)).unwrap_or_else(|| panic!("no {label}: {out}"));
    assert!(line("walking speed").ends_with("fitted"), "{out}");
    assert!(line("storage ankle power peak [%").ends_with("predicted"), "{out}");
    assert!(line("ankle DF at knee flexion onset").ends_with("predicted"), "{out}");
    let comparisons = read_json(&json)["paper"]["comparisons"].as_array().unwrap().clone();
    assert_eq!(comparisons.len(), ecowalker_model::paper::FIGURES.len());
    let speed = comparisons.iter().find(|c| c["figure"] == "speed_mps").unwrap();
    assert_eq!(speed["standing"], "fitted");
    assert_eq!(speed["paper"], 0.55);
    assert!(speed["simulated"].as_f64().unwrap() > 0.4);
    let after = comparisons.iter().find(|c| c["figure"] == "ankle_dorsiflexion_after_knee_flexion_deg").unwrap();
    assert_eq!(after["standing"], "predicted");
}
