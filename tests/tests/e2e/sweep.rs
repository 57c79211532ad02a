//! `ecowalker sweep` and `ecowalker tune` as a user runs them: Parquet that pandas and polars read,
//! the same numbers as `simulate`, resume after an interruption, status, Slurm script, the map, and
//! a small tuning run whose result `simulate` accepts.

use std::path::Path;
use std::process::{Command, Stdio};

use std::time::{Duration, Instant};

use ecowalker_tests::{
    SWEEP_SPEC as SPEC, assert_same_sweep_results, ecowalker, python_stdout as py, read_json, rerun_cli, run_err,
    run_ok,
};

fn write_spec(dir: &Path, text: &str) -> std::path::PathBuf {
    let p = dir.join("spec.json");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn sweep_parquet_is_read_by_pandas_and_polars_and_matches_simulate() {
    let dir = tempfile::tempdir().unwrap();
    let spec = write_spec(dir.path(), SPEC);
    let out = dir.path().join("out");
    run_ok(ecowalker().args(["sweep", "--spec"]).arg(&spec).arg("--out-dir").arg(&out));
    let check = py(&format!(
        r#"
import json, pandas as pd, polars as pl, pyarrow.parquet as pq
folder = {out:?}
df = pd.read_parquet(folder).sort_values("point_id")
pf = pl.read_parquet(folder + "/*.parquet").sort("point_id")
assert len(df) == 6 and pf.height == 6, (len(df), pf.height)
assert list(df.point_id) == list(range(6))
assert (df["speed_mps"].fillna(-1).values == pf["speed_mps"].fill_null(-1).to_numpy()).all()
meta = pq.read_metadata(folder + "/shard-0000-of-0001.parquet").metadata
keys = {{k.decode(): v.decode() for k, v in meta.items() if k.startswith(b"ecowalker.")}}
row = df.iloc[4]
print(json.dumps({{"columns": list(df.columns), "meta": keys, "row4": {{k: (None if pd.isna(v) else getattr(v, "item", lambda: v)()) for k, v in row.items()}}}}))
"#,
        out = out.display().to_string()
    ));
    let v: serde_json::Value = serde_json::from_str(check.trim()).unwrap();
    let columns: Vec<&str> = v["columns"].as_array().unwrap().iter().map(|c| c.as_str().unwrap()).collect();
    for c in ["point_id", "ankle.k_total_n_per_mm", "ankle.sol_fraction", "outcome", "speed_mps", "cot_total"] {
        assert!(columns.contains(&c), "{c} in {columns:?}");
    }
    for c in ["cot_net", "ankle_power_amplification", "fall_time_s", "wall_time_s"] {
        assert!(columns.contains(&c), "{c} in {columns:?}");
    }
    let meta = &v["meta"];
    assert_eq!(meta["ecowalker.seed"], "0");
    assert!(meta["ecowalker.program"].as_str().unwrap().starts_with("ecowalker "));
    assert_eq!(meta["ecowalker.spec_hash"].as_str().unwrap().len(), 64);

    // Point 4 = k_total 7, sol fraction 0.75: `simulate` with those springs gives the same numbers.
    let row = &v["row4"];
    assert_eq!(row["ankle.k_total_n_per_mm"], 7.0);
    assert_eq!(row["ankle.sol_fraction"], 0.75);
    assert_eq!(row["outcome"], "walked", "{row}");
    let summary = dir.path().join("s.json");
    run_ok(
        ecowalker()
            .args(["simulate", "--config", "sol", "--duration", "12", "--no-recording"])
            .args(["--set", "protocol.transient_s=6", "--set", "controller.startup_ramp_s=9.3293"])
            .args(["--set", "springs.k_sol_n_per_mm=5.25"])
            .args(["--set", "springs.k_gas_n_per_mm=1.75", "--json"])
            .arg(&summary),
    );
    let s = read_json(&summary);
    for key in ["speed_mps", "cot_total", "cot_net", "ankle_power_amplification"] {
        assert_eq!(s[key].as_f64(), row[key].as_f64(), "{key}");
    }
}

#[test]
fn an_interrupted_sweep_resumes_where_it_stopped() {
    let dir = tempfile::tempdir().unwrap();
    let spec = write_spec(
        dir.path(),
        &SPEC.replace(r#""values": [4.0, 7.0]"#, r#""values": [3.0, 4.0, 5.0, 6.0, 7.0, 8.0]"#).replace("12.0", "20.0"),
    );
    let out = dir.path().join("out");
    let mut child = ecowalker()
        .args(["sweep", "--threads", "1", "--save-every", "2", "--spec"])
        .arg(&spec)
        .arg("--out-dir")
        .arg(&out)
        .stderr(Stdio::null())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let progress = out.join(".progress");
    let started = Instant::now();
    let saved = || {
        std::fs::read_dir(&progress).map_or(0, |d| {
            d.filter_map(Result::ok).filter(|e| !e.file_name().to_string_lossy().starts_with('.')).count()
        })
    };
    while saved() == 0 {
        assert!(started.elapsed() < Duration::from_secs(60), "no progress saved");
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended before it could be interrupted");
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();

    let status = |extra: &[&str]| {
        let o = ecowalker()
            .args(["sweep", "status", "--json", "-", "--spec"])
            .arg(&spec)
            .arg("--out-dir")
            .arg(&out)
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    let s = status(&[]);
    let done = s["done"].as_u64().unwrap();
    assert_eq!(s["points"], 18);
    assert!((2..18).contains(&done), "{s}");
    assert_eq!(s["missing"].as_u64().unwrap(), 18 - done);

    let log = run_ok(ecowalker().args(["sweep", "--spec"]).arg(&spec).arg("--out-dir").arg(&out));
    assert!(log.contains(&format!("computed {} points", 18 - done)), "{log}");
    assert!(log.contains(&format!("({done} already done)")), "{log}");
    assert_eq!(status(&[])["missing"], 0);
    let per_shard = status(&["--shards", "3"]);
    assert_eq!(per_shard["shards"].as_array().unwrap().len(), 3);
    // The folder alone is enough: the sweep saved its spec there (the spec file may have moved).
    let moved = dir.path().join("moved.json");
    std::fs::rename(&spec, &moved).unwrap();
    let o = ecowalker().args(["sweep", "status", "--json", "-", "--out-dir"]).arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let from_folder: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(from_folder["spec_hash"], per_shard["spec_hash"]);
    assert_eq!(from_folder["missing"], 0);
    std::fs::rename(&moved, &spec).unwrap();

    // The resumed folder holds what an uninterrupted run gives (all but the wall time).
    let whole = dir.path().join("whole");
    run_ok(ecowalker().args(["sweep", "--spec"]).arg(&spec).arg("--out-dir").arg(&whole));
    let (points, _) = assert_same_sweep_results(&out, &whole);
    assert_eq!(points, 18);
}

#[test]
fn bad_specs_and_arguments_fail_with_the_key_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let e = run_err(
        ecowalker()
            .args(["sweep", "--spec"])
            .arg(write_spec(dir.path(), &SPEC.replace("sol_fraction", "sol_fractoin")))
            .arg("--out-dir")
            .arg(&out),
    );
    assert!(e.contains("ankle.sol_fractoin"), "{e}");
    assert!(!out.exists(), "nothing written for a refused spec");
    let spec = write_spec(dir.path(), SPEC);
    let e = run_err(ecowalker().args(["sweep", "--shard", "3/3", "--spec"]).arg(&spec));
    assert!(e.contains("0 <= I < N"), "{e}");
    let e = run_err(ecowalker().args(["sweep", "--spec"]).arg(dir.path().join("missing.json")));
    assert!(e.contains("missing.json"), "{e}");
    let e = run_err(ecowalker().args(["sweep", "slurm-script", "--shards", "0", "--spec"]).arg(&spec));
    assert!(e.contains("--shards"), "{e}");
}

#[test]
fn slurm_script_runs_the_shards_of_an_array() {
    let dir = tempfile::tempdir().unwrap();
    let spec = write_spec(dir.path(), SPEC);
    let out = dir.path().join("out");
    let o = ecowalker()
        .args(["sweep", "slurm-script", "--shards", "4", "--cpus-per-task", "3", "--spec"])
        .arg(&spec)
        .arg("--out-dir")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success());
    let script = String::from_utf8(o.stdout).unwrap();
    assert!(script.starts_with("#!/bin/bash\n"));
    assert!(script.contains("#SBATCH --array=0-3\n") && script.contains("#SBATCH --cpus-per-task=3\n"), "{script}");
    assert!(script.contains("--shard \"${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}\""), "{script}");
    // The script's command, with Slurm's variables set by hand, runs a shard.
    let path = dir.path().join("job.sh");
    std::fs::write(&path, script).unwrap();
    let o = Command::new("bash")
        .arg(&path)
        .env("SLURM_ARRAY_TASK_ID", "1")
        .env("SLURM_ARRAY_TASK_COUNT", "4")
        .env("SLURM_CPUS_PER_TASK", "1")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.join("shard-0001-of-0004.parquet").exists());
}

#[test]
fn the_map_is_drawn_as_png_and_in_rerun() {
    let dir = tempfile::tempdir().unwrap();
    let spec = write_spec(dir.path(), SPEC);
    let out = dir.path().join("out");
    run_ok(ecowalker().args(["sweep", "--spec"]).arg(&spec).arg("--out-dir").arg(&out));
    let (png, rrd) = (dir.path().join("map.png"), dir.path().join("map.rrd"));
    run_ok(
        ecowalker()
            .args(["sweep", "map", "--spec"])
            .arg(&spec)
            .arg("--out-dir")
            .arg(&out)
            .arg("--png")
            .arg(&png)
            .arg("--rrd")
            .arg(&rrd),
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let o = Command::new(rerun_cli()).args(["rrd", "verify"]).arg(&rrd).output().unwrap();
    assert!(o.status.success(), "rerun rrd verify: {}", String::from_utf8_lossy(&o.stderr));
    let e = run_err(
        ecowalker()
            .args(["sweep", "map", "--metrics", "speed", "--spec"])
            .arg(&spec)
            .arg("--out-dir")
            .arg(&out)
            .arg("--png")
            .arg(&png),
    );
    assert!(e.contains("unknown metric `speed`"), "{e}");
}

#[test]
fn a_small_tuning_run_gives_a_configuration_simulate_accepts() {
    let dir = tempfile::tempdir().unwrap();
    let tuned = dir.path().join("tuned.json");
    let o = ecowalker()
        .args(["tune", "--config", "gas", "--objective", "cot", "--evals", "20", "--starts", "2"])
        .args(["--duration", "12", "--transient", "6", "--out"])
        .arg(&tuned)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.contains("frequency_hz") && table.contains("mean cot"), "{table}");
    let summary = read_json(&dir.path().join("tuned.summary.json"));
    assert_eq!(summary["objective"], "cot");
    assert!(summary["evals_used"].as_u64().unwrap() <= 20);
    assert_eq!(summary["paper"]["per_start"].as_array().unwrap().len(), 2);
    let log = py(&format!(
        "import pandas as pd; d = pd.read_parquet({:?}); print(len(d), d['start'].max(), d['controller.frequency_hz'].nunique())",
        dir.path().join("tuned.log.parquet").display().to_string()
    ));
    let nums: Vec<u64> = log.split_whitespace().map(|x| x.parse().unwrap()).collect();
    assert_eq!(nums[0], summary["evals_used"].as_u64().unwrap(), "every walk is logged");
    assert_eq!(nums[1], 1);
    assert!(nums[2] > 1, "candidates differ");
    let config = read_json(&tuned);
    assert_eq!(config["name"], "gas-tuned-cot");
    let s = dir.path().join("s.json");
    run_ok(
        ecowalker()
            .args(["simulate", "--duration", "12", "--no-recording", "--config"])
            .arg(&tuned)
            .arg("--json")
            .arg(&s),
    );
    let e = run_err(
        ecowalker().args(["tune", "--config", "gas", "--objective", "cot", "--evals", "1", "--out"]).arg(&tuned),
    );
    assert!(e.contains("--evals"), "{e}");
}

/// `tune --parameters knee-schedule` searches the knee's low-gain window from the configuration's
/// own, logs its four values, and writes a schedule that `simulate` walks with; the CPG is left as
/// it was.
#[test]
fn a_tuning_run_over_the_knee_schedule_tunes_only_the_window() {
    let dir = tempfile::tempdir().unwrap();
    let tuned = dir.path().join("knee.json");
    let o = ecowalker()
        .args(["tune", "--config", "passive-knee-flexion", "--parameters", "knee-schedule", "--objective", "cot"])
        .args(["--evals", "16", "--starts", "2", "--duration", "12", "--transient", "6", "--out"])
        .arg(&tuned)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.contains("knee_low_gain_start_cycles") && table.contains("given"), "{table}");
    assert!(!table.contains("frequency_hz"), "{table}");
    let summary = read_json(&dir.path().join("knee.summary.json"));
    assert_eq!(summary["parameters"], "knee-schedule");
    let given = &summary["paper"]["parameters"];
    assert_eq!(given[0][0], "controller.knee_low_gain_start_cycles");
    assert_eq!(given[0][1].as_f64(), Some(0.55), "the search starts from the configuration's window");
    let log = py(&format!(
        "import pandas as pd; d = pd.read_parquet({:?}); print(d['controller.knee_low_gain_kp_factor'].nunique(), 'controller.frequency_hz' in d)",
        dir.path().join("knee.log.parquet").display().to_string()
    ));
    assert!(log.trim().ends_with("False") && !log.starts_with("1 "), "{log}");
    let config = read_json(&tuned);
    assert_eq!(config["name"], "gas-sol+passive-knee-flexion-tuned-knee-schedule-cot");
    let base = read_json(&ecowalker_tests::repo().join("model/configs/gas-sol.json"));
    assert_eq!(config["controller"]["frequency_hz"], base["controller"]["frequency_hz"]);
    let (start, end) = (
        config["controller"]["knee_low_gain_start_cycles"].as_f64().unwrap(),
        config["controller"]["knee_low_gain_end_cycles"].as_f64().unwrap(),
    );
    assert!((0.40..=0.62).contains(&start) && (0.63..=0.90).contains(&end), "{start}-{end}");
    run_ok(ecowalker().args(["simulate", "--duration", "12", "--no-recording", "--config"]).arg(&tuned));
}
