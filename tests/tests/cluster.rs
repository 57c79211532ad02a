//! Sweeps through existing cluster engines, for real: a one-node Slurm (scripts/slurm-up.sh brings
//! it up: munge, slurmctld, slurmd as root) running an `sbatch --array` script, and a Dask scheduler
//! with two workers on loopback running the shards through scripts/dask_sweep.py. Each result folder
//! must equal a local run of the same spec (every column but the wall time).

use std::path::Path;
use std::process::{Child, Command, Stdio};

use ecowalker_tests::{
    SWEEP_SPEC as SPEC, assert_same_sweep_results, ecowalker, repo, run_stdout as ok, venv_bin as venv,
};

/// A local run of the spec, and the check that `folder` holds the same results.
fn assert_same_as_local(dir: &Path, spec: &Path, folder: &Path) {
    let local = dir.join("local");
    ok(ecowalker().args(["sweep", "--spec"]).arg(spec).arg("--out-dir").arg(&local));
    let (points, walked) = assert_same_sweep_results(&local, folder);
    assert_eq!(points, 6);
    eprintln!("{}: {points} points ({walked} walked) equal to the local run", folder.display());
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
        .arg("--out-dir")
        .arg(&out)
        .arg("--logs-dir")
        .arg(&logs)
        .arg("--out")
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
    // Dask keeps a scratch space in the temporary directory (and these processes are killed): the
    // test's own directory holds it.
    let quiet = |c: &mut Command| {
        c.stdout(Stdio::null()).stderr(Stdio::null()).env("TMPDIR", dir.path());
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
        .arg("--out-dir")
        .arg(&out)
        .args(["--shards", "4", "--wait-workers", "2", "--scheduler", &address, "--ecowalker"])
        .arg(ecowalker().get_program()));
    assert!(printed.contains("6/6 points done, 0 missing"), "{printed}");
    assert_eq!(printed.matches("shard ").count(), 4, "{printed}");
    assert_same_as_local(dir.path(), &spec, &out);
    drop(procs);
}
