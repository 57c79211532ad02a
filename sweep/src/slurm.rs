//! The `sbatch --array` script of a sweep: task I of N runs shard I/N with the task's CPUs.

use std::path::PathBuf;

use crate::error::Error;

#[derive(Debug, Clone)]
pub struct ScriptOptions {
    /// The `ecowalker` executable the tasks run (absolute path on the cluster's shared file system).
    pub program: PathBuf,
    pub spec: PathBuf,
    pub out: PathBuf,
    pub logs: PathBuf,
    pub shards: u64,
    pub cpus_per_task: u32,
    /// Slurm's time format, e.g. `01:00:00`.
    pub time: String,
    pub partition: Option<String>,
    pub job_name: String,
}

/// Single-quotes a word for the shell.
fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', r"'\''"))
}

fn path(p: &std::path::Path) -> Result<String, Error> {
    p.to_str().map(quote).ok_or_else(|| Error::Other(format!("{} is not valid UTF-8", p.display())))
}

fn token(name: &str, value: &str) -> Result<(), Error> {
    if value.is_empty() || value.chars().any(|c| c.is_whitespace() || c == '#' || c == '\'' || c == '"') {
        return Err(Error::Input(format!("--{name} `{value}` cannot go into an #SBATCH line")));
    }
    Ok(())
}

/// The script's text. The logs folder must exist before `sbatch` (Slurm does not create it).
pub fn script(o: &ScriptOptions) -> Result<String, Error> {
    if o.shards == 0 {
        return Err(Error::Input("a Slurm array needs at least one shard".into()));
    }
    if o.cpus_per_task == 0 {
        return Err(Error::Input("--cpus-per-task must be at least 1".into()));
    }
    token("time", &o.time)?;
    token("job-name", &o.job_name)?;
    let logs = o.logs.to_str().ok_or_else(|| Error::Other(format!("{} is not valid UTF-8", o.logs.display())))?;
    token("logs", logs)?;
    let mut s = String::new();
    s.push_str("#!/bin/bash\n");
    s.push_str(&format!("#SBATCH --job-name={}\n", o.job_name));
    s.push_str(&format!("#SBATCH --array=0-{}\n", o.shards - 1));
    s.push_str("#SBATCH --ntasks=1\n");
    s.push_str(&format!("#SBATCH --cpus-per-task={}\n", o.cpus_per_task));
    s.push_str(&format!("#SBATCH --time={}\n", o.time));
    s.push_str(&format!("#SBATCH --output={logs}/%x-%A_%a.out\n"));
    if let Some(p) = &o.partition {
        token("partition", p)?;
        s.push_str(&format!("#SBATCH --partition={p}\n"));
    }
    s.push_str("# Written by `ecowalker sweep slurm-script`. Each task runs one shard; rerunning a task (or the\n");
    s.push_str("# whole array) computes only the points its shard still misses. Threads: $SLURM_CPUS_PER_TASK.\n");
    s.push_str("set -euo pipefail\n");
    s.push_str(&format!(
        "exec {} sweep --spec {} --out-dir {} --shard \"${{SLURM_ARRAY_TASK_ID}}/${{SLURM_ARRAY_TASK_COUNT}}\"\n",
        path(&o.program)?,
        path(&o.spec)?,
        path(&o.out)?
    ));
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options() -> ScriptOptions {
        ScriptOptions {
            program: "/opt/eco walker/ecowalker".into(),
            spec: "/home/u/it's.json".into(),
            out: "/scratch/out".into(),
            logs: "/scratch/logs".into(),
            shards: 8,
            cpus_per_task: 4,
            time: "00:30:00".into(),
            partition: Some("short".into()),
            job_name: "ecowalker-sweep".into(),
        }
    }

    #[test]
    fn array_and_shard_arguments() {
        let s = script(&options()).unwrap();
        assert!(s.contains("#SBATCH --array=0-7\n"));
        assert!(s.contains("#SBATCH --cpus-per-task=4\n"));
        assert!(s.contains("#SBATCH --partition=short\n"));
        assert!(s.contains("--shard \"${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}\""));
        assert!(s.contains("exec '/opt/eco walker/ecowalker' sweep --spec '/home/u/it'\\''s.json'"), "{s}");
    }

    #[test]
    fn refuses_what_cannot_be_written() {
        assert!(script(&ScriptOptions { shards: 0, ..options() }).is_err());
        assert!(script(&ScriptOptions { time: "1 hour".into(), ..options() }).is_err());
        assert!(script(&ScriptOptions { logs: "/my logs".into(), ..options() }).is_err());
    }
}
