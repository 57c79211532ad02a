//! Runs the missing points of one shard on all cores (rayon), saving finished points every few
//! seconds so that an interrupted run loses at most those in flight.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::error::{Error, StoreError};
use crate::evaluate::{PointOutcome, evaluate};
use crate::parquet_table::{Cell, Table};
use crate::store::{self, Shard};
use crate::sweep_spec::Sweep;

#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Worker threads (0 = all cores).
    pub threads: usize,
    /// Program name and version, for the files' metadata.
    pub program: String,
    /// Save finished points after this many of them...
    pub save_every_points: usize,
    /// ...or after this long.
    pub save_every: Duration,
}

impl RunOptions {
    pub fn new(threads: usize, program: &str) -> Self {
        RunOptions { threads, program: program.into(), save_every_points: 64, save_every: Duration::from_secs(10) }
    }
}

/// Where a run stands (after each point).
#[derive(Debug, Clone, Default)]
pub struct Progress {
    /// Points of the shard already on disk when the run started.
    pub already_done: u64,
    /// Points computed by this run so far.
    pub computed: u64,
    /// Points of the shard.
    pub total: u64,
    pub walked: u64,
    pub fell: u64,
    pub other: u64,
}

/// What a run did.
#[derive(Debug, Clone)]
pub struct Report {
    pub shard: Shard,
    pub progress: Progress,
    /// The shard's file, when this run completed it (None: nothing was missing).
    pub file: Option<PathBuf>,
    pub wall_s: f64,
}

/// Computes the points of `shard` that `dir` does not hold yet and writes the shard's file.
pub fn run_shard(
    sweep: &Sweep,
    dir: &Path,
    shard: Shard,
    options: &RunOptions,
    on_progress: &mut dyn FnMut(&Progress),
) -> Result<Report, Error> {
    let started = Instant::now();
    let progress_dir = dir.join(store::PROGRESS_DIR);
    std::fs::create_dir_all(&progress_dir).map_err(|e| StoreError::io(&progress_dir, e))?;
    let contents = store::scan(dir, sweep)?;
    let ids: Vec<u64> = shard.ids(sweep.len()).collect();
    let todo: Vec<u64> = ids.iter().copied().filter(|id| !contents.done.contains(id)).collect();
    let mut progress =
        Progress { already_done: (ids.len() - todo.len()) as u64, total: ids.len() as u64, ..Default::default() };
    on_progress(&progress);

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads)
        .build()
        .map_err(|e| Error::Other(format!("cannot start the worker threads: {e}")))?;
    let (tx, rx) = mpsc::channel::<Result<Vec<Cell>, Error>>();
    let columns = store::columns(sweep);
    let metadata = store::metadata(sweep, shard, &options.program);
    let mut pending = Table::new(columns.clone(), metadata.clone());
    let mut last_save = Instant::now();
    let save = |pending: &mut Table| -> Result<(), Error> {
        if pending.rows.is_empty() {
            return Ok(());
        }
        let first = pending.rows.iter().filter_map(|r| r[0].as_f64()).fold(f64::INFINITY, f64::min) as u64;
        pending.write(&store::chunk_path(dir, shard, first))?;
        pending.rows.clear();
        Ok(())
    };
    let outcome_col = 1 + sweep.parameters.len();
    std::thread::scope(|scope| -> Result<(), Error> {
        scope.spawn(|| {
            pool.install(|| {
                // One point per task: walks last 0.03 s (a fall) to 0.5 s, and rayon's default
                // splitting left one core idle for a fifth of a 441-point sweep.
                todo.par_iter().with_max_len(1).for_each_with(tx, |tx, &id| {
                    let result = sweep.config(id).map_err(Error::from).map(|config| {
                        let e = evaluate(&config);
                        store::row(sweep, id, &e)
                    });
                    // The receiver only goes away on an error, after which nothing is kept.
                    let _ = tx.send(result);
                })
            })
        });
        for result in rx {
            let row = result?;
            match row[outcome_col].as_str() {
                Some(o) if o == PointOutcome::Walked.name() => progress.walked += 1,
                Some(o) if o == PointOutcome::Fell.name() => progress.fell += 1,
                _ => progress.other += 1,
            }
            progress.computed += 1;
            pending.rows.push(row);
            if pending.rows.len() >= options.save_every_points || last_save.elapsed() >= options.save_every {
                save(&mut pending)?;
                last_save = Instant::now();
            }
            on_progress(&progress);
        }
        save(&mut pending)
    })?;
    let file = store::finish_shard(dir, sweep, shard, &options.program)?;
    Ok(Report { shard, progress, file, wall_s: started.elapsed().as_secs_f64() })
}
