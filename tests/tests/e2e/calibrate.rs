//! `ecowalker calibrate` as a user runs it: a planted problem recovered, an interrupted run
//! resumed to the same result, the fitted file reproducing the report in `simulate`, shards,
//! the human reference as a target, and bad specs refused with the key named.

use std::path::Path;
use std::process::Command;

use ecowalker_tests::{ecowalker, python_stdout, read_json, run_err, run_ok};

/// SOL with three parameters moved by known amounts.
const PLANTED: &str = r#"{"base": "sol", "controller": {"hip_offset_deg": 4.0}, "springs": {"k_sol_n_per_mm": 7.5}, "body": {"trunk_pitch_deg": -1.0}}"#;
const TRUTH: [(&str, f64, f64, f64); 3] = [
    // key, planted value, box
    ("controller.hip_offset_deg", 4.0, 0.0, 6.0),
    ("springs.k_sol_n_per_mm", 7.5, 4.0, 10.0),
    ("body.trunk_pitch_deg", -1.0, -5.0, 2.0),
];

/// The planted problem's spec: the three parameters in their boxes from the preset's values, the
/// planted walk's recording as the target, `candidates` of budget.
fn planted_spec(candidates: usize) -> String {
    let params: Vec<String> =
        TRUTH.iter().map(|(k, _, lo, hi)| format!(r#"{{"key": "{k}", "lo": {lo}, "hi": {hi}}}"#)).collect();
    format!(
        r#"{{"name": "planted", "configs": ["sol"], "parameters": [{}],
            "targets": {{"recordings": [{{"config": "sol", "file": "walk.csv", "transient_s": 20}}]}},
            "constraints": {{"other_physics_dt_s": [], "perturbed_starts": 0}},
            "search": {{"candidates": {candidates}, "sigma0": 0.25, "seed": 1}}}}"#,
        params.join(", ")
    )
}

/// A folder with the planted walk (40 s, what the spec's protocol walks) and the spec.
fn planted_dir(candidates: usize) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("planted.json"), PLANTED).unwrap();
    run_ok(
        ecowalker()
            .args(["simulate", "--config"])
            .arg(dir.path().join("planted.json"))
            .args(["--duration", "40", "--transient", "20", "--out"])
            .arg(dir.path().join("walk.csv")),
    );
    std::fs::write(dir.path().join("spec.json"), planted_spec(candidates)).unwrap();
    dir
}

fn calibrate(dir: &Path) -> Command {
    let mut c = ecowalker();
    c.args(["calibrate", "--spec"]).arg(dir.join("spec.json")).arg("--out-dir").arg(dir.join("out"));
    c
}

/// The three planted values come back within 5 % of their boxes and the fit scores far below the
/// preset's. The identifiability finds the one near-degeneracy the physics has: the hip angle is
/// measured against the trunk, so a trunk pitched forward and a hip offset flexed as much swing the
/// thigh alike; their sum is the least pinned-down combination, the other two are well pinned.
#[test]
fn a_planted_problem_is_recovered() {
    let dir = planted_dir(250);
    run_ok(&mut calibrate(dir.path()));
    let r = read_json(&dir.path().join("out/calibration-report.json"));
    for (p, (key, planted, lo, hi)) in r["parameters"].as_array().unwrap().iter().zip(TRUTH) {
        assert_eq!(p["key"], key);
        let fitted = p["fitted"].as_f64().unwrap();
        assert!((fitted - planted).abs() / (hi - lo) < 0.05, "{key}: fitted {fitted}, planted {planted}");
    }
    let (before, after) = (r["score_before"].as_f64().unwrap(), r["score_after"].as_f64().unwrap());
    assert!(after < 0.1 * before, "score {before} -> {after}");
    let id = &r["identifiability"];
    let sv: Vec<f64> = id["singular_values"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(sv.len(), 3);
    assert!(sv[1] > 2.0 && sv[2] < 0.5 * sv[1], "singular values {sv:?}");
    // Parameter order: hip offset, k_sol, trunk pitch.
    let weakest: Vec<f64> = id["combinations"][2].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert!(
        weakest[0].abs() > 0.5 && weakest[2].abs() > 0.5 && weakest[0] * weakest[2] > 0.0 && weakest[1].abs() < 0.4,
        "the weakest combination {weakest:?} is not hip offset + trunk pitch: {id}"
    );
    // The held-out figures are reported beside the fitted ones.
    assert!(r["held_out"].as_array().unwrap().iter().any(|h| h["figure"] == "knee_at_push_off_start_deg"));
}

/// A run killed mid-search and run again ends where an uninterrupted run ends: the same fitted
/// file, byte for byte, and the same log but for the wall times.
#[test]
fn an_interrupted_calibration_resumes_to_the_same_result() {
    let whole = planted_dir(84);
    run_ok(&mut calibrate(whole.path()));
    let cut = planted_dir(84);
    let mut child = calibrate(cut.path()).stderr(std::process::Stdio::null()).spawn().unwrap();
    let log = cut.path().join("out/calibration.parquet");
    let t0 = std::time::Instant::now();
    while !log.exists() && t0.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(log.exists(), "no generation was logged within 60 s");
    assert!(!cut.path().join("out/calibration-report.json").exists(), "the run finished before it was killed");
    let err = run_ok(&mut calibrate(cut.path()));
    let r = read_json(&cut.path().join("out/calibration-report.json"));
    let resumed = r["resumed"].as_u64().unwrap();
    assert!(resumed > 0 && resumed < 84, "resumed {resumed}: {err}");
    let a = std::fs::read(whole.path().join("out/fitted-sol.json")).unwrap();
    let b = std::fs::read(cut.path().join("out/fitted-sol.json")).unwrap();
    assert!(a == b, "the fitted files differ");
    let same = python_stdout(&format!(
        "import pandas as pd, polars as pl\n\
         a = pd.read_parquet({:?}).drop(columns=['wall_time_s'])\n\
         b = pd.read_parquet({:?}).drop(columns=['wall_time_s'])\n\
         assert pl.read_parquet({:?}).height == len(a)\n\
         print(a.shape, a.equals(b))",
        whole.path().join("out/calibration.parquet"),
        log,
        log
    ));
    assert!(same.trim().ends_with("True"), "{same}");
}

/// The fitted file is a configuration `simulate` takes, and gives the report's "after" figures
/// bit for bit; a shard writes its own files with its own seed.
#[test]
fn the_fitted_file_reproduces_the_report_in_simulate() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("spec.json"),
        r#"{"name": "speed", "configs": ["sol"],
            "parameters": [{"key": "controller.hip_offset_deg", "lo": 0.0, "hi": 6.0}],
            "targets": {"summary": [{"config": "sol", "figure": "speed_mps", "value": 0.6, "tolerance": 0.05}]},
            "constraints": {"other_physics_dt_s": [0.001], "perturbed_starts": 1},
            "search": {"candidates": 20, "sigma0": 0.3, "seed": 1}}"#,
    )
    .unwrap();
    let out = run_ok(&mut calibrate(dir.path()));
    let r = read_json(&dir.path().join("out/calibration-report.json"));
    let fitted = dir.path().join("out/fitted-sol.json");
    assert!(out.contains("fitted-sol.json"), "{out}");
    let summary = dir.path().join("s.json");
    run_ok(ecowalker().args(["simulate", "--config"]).arg(&fitted).arg("--json").arg(&summary));
    let s = read_json(&summary);
    let after = r["terms"][0]["after"].as_f64().unwrap();
    assert_eq!(
        s["speed_mps"].as_f64().unwrap().to_bits(),
        after.to_bits(),
        "simulate {} vs report {after}",
        s["speed_mps"]
    );
    let c = read_json(&fitted);
    assert_eq!(c["controller"]["hip_offset_deg"].as_f64(), r["parameters"][0]["fitted"].as_f64());
    // Every constraint check is a column of the log, "ok", "skipped" or why it broke.
    let checks = python_stdout(&format!(
        "import pandas as pd\n\
         d = pd.read_parquet({:?})\n\
         cols = [c for c in d.columns if c.startswith('check: ')]\n\
         print(cols)\n\
         print(sorted(set(v for c in cols for v in d[c] if v in ('ok', 'skipped'))), (d['failed'].isna() == (d['checks_failed'] == 0)).all())",
        dir.path().join("out/calibration.parquet")
    ));
    for col in [
        "check: sol walks",
        "check: figures are numbers",
        "check: sol at a 1 ms step",
        "check: sol from perturbed start 1",
    ] {
        assert!(checks.contains(col), "no column `{col}`: {checks}");
    }
    assert!(checks.contains("'ok'") && checks.trim().ends_with("True"), "{checks}");
    // Shard 1 of 2: its own log and files, another seed's search.
    run_ok(calibrate(dir.path()).args(["--search", "1/2"]));
    let shard = dir.path().join("out/calibration-shard-0001-of-0002.parquet");
    assert!(shard.exists() && dir.path().join("out/fitted-sol-shard-0001-of-0002.json").exists());
    let seeds = python_stdout(&format!(
        "import pyarrow.parquet as pq\n\
         print(pq.read_schema({:?}).metadata[b'ecowalker.seed'].decode(), pq.read_schema({:?}).metadata[b'ecowalker.seed'].decode())",
        dir.path().join("out/calibration.parquet"),
        shard
    ));
    assert_eq!(seeds.split_whitespace().collect::<Vec<_>>(), ["1", "2"], "{seeds}");
}

/// The human reference walk as a target (#18): its human-likeness error is a term of the fit.
#[test]
fn the_human_reference_is_a_calibration_target() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("spec.json"),
        r#"{"name": "human", "configs": ["gas-sol"],
            "parameters": [{"key": "controller.knee_offset_deg", "lo": 0.0, "hi": 10.0}],
            "targets": {"human": {"config": "gas-sol", "tolerance": 0.1}},
            "constraints": {"other_physics_dt_s": [], "perturbed_starts": 0},
            "search": {"candidates": 10, "sigma0": 0.3, "seed": 1}}"#,
    )
    .unwrap();
    // The default data are the per-user copy, found from any working directory.
    run_ok(calibrate(dir.path()).current_dir(dir.path()));
    let r = read_json(&dir.path().join("out/calibration-report.json"));
    let t = &r["terms"][0];
    assert_eq!(t["name"], "gas-sol human-likeness error");
    let (before, after) = (t["before"].as_f64().unwrap(), t["after"].as_f64().unwrap());
    assert!(before > 0.2 && before < 1.0 && after <= before + 1e-9, "human-likeness error {before} -> {after}");
}

#[test]
fn bad_calibration_specs_are_refused_with_the_key_named() {
    let dir = tempfile::tempdir().unwrap();
    let ok_param = r#"{"key": "controller.hip_offset_deg", "lo": 0.0, "hi": 6.0}"#;
    let ok_target = r#"{"summary": [{"config": "sol", "figure": "speed_mps", "value": 0.6, "tolerance": 0.05}]}"#;
    let spec = |params: &str, targets: &str, extra: &str| {
        format!(r#"{{"name": "x", "configs": ["sol"], "parameters": [{params}], "targets": {targets}{extra}}}"#)
    };
    for (text, named) in [
        (
            spec(r#"{"key": "controller.hip_ofset_deg", "lo": 0, "hi": 1}"#, ok_target, ""),
            "did you mean `controller.hip_offset_deg`",
        ),
        (spec(r#"{"key": "controller.hip_offset_deg", "lo": 2, "hi": 1}"#, ok_target, ""), "lo < hi"),
        (spec(r#"{"key": "contact.stiffness_n_per_m", "lo": 0, "hi": 1, "log": true}"#, ok_target, ""), "log scale"),
        (
            spec(ok_param, r#"{"summary": [{"config": "sol", "figure": "sped", "value": 1, "tolerance": 1}]}"#, ""),
            "unknown figure `sped`",
        ),
        (
            spec(
                ok_param,
                r#"{"summary": [{"config": "gas", "figure": "speed_mps", "value": 1, "tolerance": 1}]}"#,
                "",
            ),
            "`gas` is not one of",
        ),
        (spec(ok_param, r#"{"summary": []}"#, ""), "names no target"),
        (
            spec(ok_param, r#"{"recordings": [{"config": "sol", "file": "missing.csv", "transient_s": 1}]}"#, ""),
            "missing.csv",
        ),
        (spec(ok_param, ok_target, r#", "serch": {}"#), "serch"),
        (spec(ok_param, ok_target, r#", "search": {"candidates": 0, "sigma0": 0.2, "seed": 1}"#), "search"),
    ] {
        std::fs::write(dir.path().join("spec.json"), &text).unwrap();
        let err = run_err(&mut calibrate(dir.path()));
        assert!(err.contains(named), "{text}\n-> {err}");
    }
    let err = run_err(ecowalker().args(["calibrate", "--spec"]).arg(dir.path().join("none.json")));
    assert!(err.contains("none.json"), "{err}");
    std::fs::write(dir.path().join("spec.json"), spec(ok_param, ok_target, "")).unwrap();
    let err = run_err(calibrate(dir.path()).args(["--search", "2/2"]));
    assert!(err.contains("--search"), "{err}");
}
