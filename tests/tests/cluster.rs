//! Sweeps through existing cluster engines, for real: a one-node Slurm (scripts/slurm-up.sh brings
//! it up: munge, slurmctld, slurmd as root) running an `sbatch --array` script, and a Dask scheduler
//! with two workers on loopback running the shards through scripts/dask_sweep.py. Each result folder
//! must equal a local run of the same spec (every column but the wall time).

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

use assert_cmd::cargo::CommandCargoExt;

const SPEC: &str = r#"{
    "name": "cluster grid",
    "config": "gas-sol",
    "set": { "protocol.duration_s": 12.0, "protocol.transient_s": 6.0 },
    "grid": [
        { "parameter": "ankle.k_total_n_per_mm", "values": [3.0, 5.9] },
        { "parameter": "ankle.sol_fraction", "from": 0.5, "to": 1.0, "steps": 3 }
    ]
}"#;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn venv(name: &str) -> PathBuf {
    let p = repo().join(".venv/bin").join(name);
    assert!(p.exists(), "{} is missing: run scripts/test-all.sh, which installs tests/requirements.txt", p.display());
    p
}

fn ecowalker() -> Command {
    Command::cargo_bin("ecowalker").expect("ecowalker is built")
}

fn ecowalker_path() -> PathBuf {
    ecowalker().get_program().into()
}

fn ok(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{:?} failed: {}{}",
        cmd,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A local run of the spec, and the check that `folder` holds the same results.
fn assert_same_as_local(dir: &Path, spec: &Path, folder: &Path) {
    let local = dir.join("local");
    ok(ecowalker().args(["sweep", "--spec"]).arg(spec).arg("--out").arg(&local));
    let script = format!(
        r#"
import pandas as pd
a = pd.read_parquet({a:?}).sort_values("point_id").drop(columns="wall_time_s").reset_index(drop=True)
b = pd.read_parquet({b:?}).sort_values("point_id").drop(columns="wall_time_s").reset_index(drop=True)
assert len(a) == 6, len(a)
pd.testing.assert_frame_equal(a, b, check_exact=True)
print(len(a), (a.outcome == "walked").sum())
"#,
        a = local.display().to_string(),
        b = folder.display().to_string()
    );
    let counts = ok(Command::new(venv("python")).arg("-c").arg(script));
    eprintln!("{}: {} points (walked) equal to the local run", folder.display(), counts.trim());
}

/// Children killed when the test ends, however it ends.
struct Processes(Vec<Child>);

impl Drop for Processes {
    fn drop(&mut self) {
        for c in &mut self.0 {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

#[test]
fn a_slurm_job_array_equals_the_local_sweep() {
    let conf = ok(Command::new("bash").arg(repo().join("scripts/slurm-up.sh")));
    let conf = conf.trim().lines().last().unwrap().to_string();
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("spec.json");
    std::fs::write(&spec, SPEC).unwrap();
    let (out, logs, job) = (dir.path().join("slurm-out"), dir.path().join("logs"), dir.path().join("job.sh"));
    ok(ecowalker()
        .args(["sweep", "slurm-script", "--shards", "3", "--cpus-per-task", "1", "--time", "00:10:00", "--spec"])
        .arg(&spec)
        .arg("--out")
        .arg(&out)
        .arg("--logs")
        .arg(&logs)
        .arg("--script")
        .arg(&job));
    let submitted =
        ok(Command::new("timeout").arg("300").args(["sbatch", "--wait"]).arg(&job).env("SLURM_CONF", &conf));
    eprintln!("{}", submitted.trim());
    let mut logs_read: Vec<_> = std::fs::read_dir(&logs).unwrap().map(|e| e.unwrap().path()).collect();
    logs_read.sort();
    assert_eq!(logs_read.len(), 3, "one log per array task: {logs_read:?}");
    for log in &logs_read {
        let text = std::fs::read_to_string(log).unwrap();
        assert!(text.contains("computed 2 points"), "{}: {text}", log.display());
    }
    for i in 0..3 {
        assert!(out.join(format!("shard-{i:04}-of-0003.parquet")).exists());
    }
    assert_same_as_local(dir.path(), &spec, &out);
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

#[test]
fn a_dask_scheduler_with_two_workers_equals_the_local_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("spec.json");
    std::fs::write(&spec, SPEC).unwrap();
    let port = free_port();
    let address = format!("tcp://127.0.0.1:{port}");
    let quiet = |c: &mut Command| {
        c.stdout(Stdio::null()).stderr(Stdio::null());
    };
    let mut scheduler = Command::new(venv("dask"));
    scheduler.args(["scheduler", "--host", "127.0.0.1", "--port", &port.to_string(), "--no-dashboard"]);
    quiet(&mut scheduler);
    let mut procs = Processes(vec![scheduler.spawn().unwrap()]);
    for _ in 0..2 {
        let mut worker = Command::new(venv("dask"));
        worker.args(["worker", &address, "--nthreads", "1", "--no-dashboard"]);
        quiet(&mut worker);
        procs.0.push(worker.spawn().unwrap());
    }
    let out = dir.path().join("dask-out");
    let printed = ok(Command::new("timeout")
        .arg("300")
        .arg(venv("python"))
        .arg(repo().join("scripts/dask_sweep.py"))
        .arg("--spec")
        .arg(&spec)
        .arg("--out")
        .arg(&out)
        .args(["--shards", "4", "--wait-workers", "2", "--scheduler", &address, "--ecowalker"])
        .arg(ecowalker_path()));
    assert!(printed.contains("6/6 points done, 0 missing"), "{printed}");
    assert_eq!(printed.matches("shard ").count(), 4, "{printed}");
    assert_same_as_local(dir.path(), &spec, &out);
    drop(procs);
}
