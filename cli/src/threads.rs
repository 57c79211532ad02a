//! `--threads N`, the same in every command that walks in parallel (sweep, tune, robustness).

use anyhow::{Context, Result};

#[derive(clap::Args, Debug, Clone)]
pub struct Threads {
    /// Worker threads, at least 1 (default: $SLURM_CPUS_PER_TASK inside a Slurm job, else every core).
    #[arg(long = "threads", value_name = "N")]
    asked: Option<usize>,
}

impl Threads {
    /// The number of worker threads for rayon (0 there means every core).
    pub fn count(&self) -> Result<usize> {
        if let Some(n) = self.asked {
            if n == 0 {
                return Err(crate::bad_input!("--threads must be at least 1"));
            }
            return Ok(n);
        }
        match std::env::var("SLURM_CPUS_PER_TASK") {
            Ok(v) => v.trim().parse().with_context(|| format!("SLURM_CPUS_PER_TASK={v} is not a whole number")),
            Err(_) => Ok(0),
        }
    }
}
