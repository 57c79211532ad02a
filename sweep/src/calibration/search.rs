//! The search: CMA-ES (the sweep crate's) in the unit box of the fitted parameters, restarted
//! with a doubled population from the best candidate so far whenever it converges or stalls,
//! until the budget of candidates is spent. Each generation's candidates walk on all cores; every
//! candidate is a row of the log (Parquet, rewritten after each generation), so a run that stops
//! resumes: CMA-ES is seeded, so the same log gives the same candidates again, which are read
//! from the log instead of walked, and the search goes on from where it stopped.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::DVector;
use rayon::prelude::*;
use sha2::{Digest, Sha256};

use super::spec::Calibration;
use super::targets::Loaded;
use super::walks::{self, Outcome};
use crate::cmaes::Cmaes;
use crate::error::Error;
use crate::parquet_table::{Cell, Kind, Table};

/// The log's columns: ids, the parameters' values, each term's value, each constraint check's
/// result (`ok`, `skipped`, or why it broke), the score, the first broken constraint (null when
/// none), how many broke, and the candidate's wall time.
pub fn log_columns(cal: &Calibration, loaded: &Loaded) -> Vec<(String, Kind)> {
    let mut c: Vec<(String, Kind)> =
        ["eval_id", "restart", "generation", "candidate"].iter().map(|n| (n.to_string(), Kind::Int)).collect();
    c.extend(cal.spec.parameters.iter().map(|p| (p.key.clone(), Kind::Float)));
    c.extend(loaded.terms.iter().map(|t| (t.name.clone(), Kind::OptFloat)));
    c.extend(walks::check_names(cal).into_iter().map(|n| (format!("check: {n}"), Kind::Text)));
    c.push(("score".into(), Kind::Float));
    c.push(("failed".into(), Kind::OptText));
    c.push(("checks_failed".into(), Kind::Int));
    c.push(("wall_time_s".into(), Kind::Float));
    c
}

/// The hash of what decides the candidates and their scores: the spec (but its budget, so that a
/// finished calibration can be given more candidates), its summary targets, and each recording's
/// bytes. A log is resumed only by the calibration that wrote it.
pub fn spec_hash(cal: &Calibration, loaded: &Loaded) -> String {
    let mut spec = cal.spec.clone();
    spec.search.candidates = 0;
    let mut h = Sha256::new();
    h.update(serde_json::to_string(&spec).unwrap_or_default().as_bytes());
    h.update(serde_json::to_string(&cal.summary).unwrap_or_default().as_bytes());
    for digest in &loaded.recording_sha256 {
        h.update(digest);
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// How the search runs.
#[derive(Debug, Clone)]
pub struct SearchOptions {
    pub threads: usize,
    /// Added to the spec's seed (a shard of N independent searches).
    pub seed_offset: u64,
    pub program: String,
}

/// One generation done.
#[derive(Debug, Clone)]
pub struct Generation {
    pub restart: usize,
    pub generation: usize,
    pub candidates_used: usize,
    pub best_score: f64,
    /// Candidates of this generation read from the log (a resume) rather than walked.
    pub resumed: usize,
}

/// The best candidate found.
#[derive(Debug, Clone)]
pub struct Found {
    pub unit: Vec<f64>,
    pub values: Vec<f64>,
    pub score: f64,
    pub failed: Option<String>,
    pub log: Table,
    pub candidates: usize,
    pub restarts: usize,
    /// Candidates read from an earlier run's log.
    pub resumed: usize,
}

/// A row of the log read back: the parameters (checked bit for bit) and the outcome's columns.
#[derive(Clone)]
struct Logged {
    values: Vec<f64>,
    terms: Vec<Option<f64>>,
    checks: Vec<String>,
    score: f64,
    failed: Option<String>,
    checks_failed: usize,
    wall_time_s: f64,
}

fn read_log(path: &Path, cal: &Calibration, loaded: &Loaded, hash: &str) -> Result<HashMap<i64, Logged>, Error> {
    let mut out = HashMap::new();
    if !path.exists() {
        return Ok(out);
    }
    let t = Table::read(path)?;
    if t.meta("ecowalker.calibration_spec_sha256") != Some(hash) {
        return Err(Error::Input(format!(
            "{} is the log of another calibration (its spec differs): remove it or use another --out",
            path.display()
        )));
    }
    let col = |name: &str| t.column(name).ok_or_else(|| Error::Other(format!("{}: no column {name}", path.display())));
    let id = col("eval_id")?;
    let params: Vec<usize> = cal.spec.parameters.iter().map(|p| col(&p.key)).collect::<Result<_, _>>()?;
    let terms: Vec<usize> = loaded.terms.iter().map(|x| col(&x.name)).collect::<Result<_, _>>()?;
    let check_cols: Vec<usize> =
        walks::check_names(cal).iter().map(|n| col(&format!("check: {n}"))).collect::<Result<_, _>>()?;
    let (score, failed, checks, wall) = (col("score")?, col("failed")?, col("checks_failed")?, col("wall_time_s")?);
    for row in &t.rows {
        let Cell::Int(i) = row[id] else { continue };
        let f = |k: usize| row[k].as_f64();
        out.insert(
            i,
            Logged {
                values: params.iter().map(|&k| f(k).unwrap_or(f64::NAN)).collect(),
                terms: terms.iter().map(|&k| f(k)).collect(),
                checks: check_cols.iter().map(|&k| row[k].as_str().unwrap_or_default().to_string()).collect(),
                score: f(score).unwrap_or(f64::NAN),
                failed: row[failed].as_str().map(str::to_string),
                checks_failed: match row[checks] {
                    Cell::Int(n) => n as usize,
                    _ => 0,
                },
                wall_time_s: f(wall).unwrap_or(0.0),
            },
        );
    }
    Ok(out)
}

/// An empty search log whose metadata say what made it (the program, the spec and its hash, the seed).
fn new_log(cal: &Calibration, loaded: &Loaded, o: &SearchOptions, hash: String) -> Table {
    let metadata = vec![
        ("ecowalker.program".to_string(), o.program.clone()),
        ("ecowalker.calibration".into(), cal.spec.name.clone()),
        ("ecowalker.calibration_spec_sha256".into(), hash),
        ("ecowalker.calibration_spec".into(), cal.text.clone()),
        ("ecowalker.seed".into(), (cal.spec.search.seed.wrapping_add(o.seed_offset)).to_string()),
    ];
    Table::new(log_columns(cal, loaded), metadata)
}

/// Where the search starts, in the unit box: the first configuration's values (a key it lacks:
/// the box's middle).
fn start_point(cal: &Calibration) -> Vec<f64> {
    cal.spec
        .parameters
        .iter()
        .map(|p| p.unit(ecowalker_model::keys::get(&cal.bases[0], &p.key).unwrap_or(0.5 * (p.lo + p.hi))))
        .collect()
}

/// Runs the search, logging to `log_path` (resuming from it if it exists).
pub fn search(
    cal: &Calibration,
    loaded: &Loaded,
    o: &SearchOptions,
    log_path: &Path,
    on_generation: &mut dyn FnMut(&Generation),
) -> Result<Found, Error> {
    let hash = spec_hash(cal, loaded);
    let previous = read_log(log_path, cal, loaded, &hash)?;
    let mut log = new_log(cal, loaded, o, hash);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(o.threads)
        .build()
        .map_err(|e| Error::Other(format!("cannot start the worker threads: {e}")))?;
    let params = &cal.spec.parameters;
    let first = start_point(cal);
    let budget = cal.spec.search.candidates;
    let seed = cal.spec.search.seed.wrapping_add(o.seed_offset);
    let mut best: Option<Best> = None;
    let (mut used, mut restart, mut lambda, mut resumed_total) = (0usize, 0usize, 0usize, 0usize);
    'restarts: loop {
        let mean = best.as_ref().map_or(first.clone(), |b| b.unit.clone());
        let mut es = Cmaes::new(
            DVector::from_vec(mean),
            cal.spec.search.sigma0,
            lambda,
            seed.wrapping_add(1000 * restart as u64),
        );
        es.tol_sigma = 1e-3;
        lambda = es.lambda;
        loop {
            if used + es.lambda > budget {
                break 'restarts;
            }
            let xs = es.ask();
            let generation = es.generation;
            let values: Vec<Vec<f64>> =
                xs.iter().map(|x| params.iter().zip(x.iter()).map(|(p, u)| p.value(*u)).collect()).collect();
            let ids: Vec<i64> = (0..xs.len()).map(|c| (used + c) as i64).collect();
            check_resumable(&previous, &ids, &values, log_path)?;
            let results = walk_generation(&pool, cal, loaded, &previous, &ids, &values);
            let resumed = ids.iter().filter(|id| previous.contains_key(id)).count();
            let mut fitness = Vec::with_capacity(xs.len());
            for (c, r) in results.iter().enumerate() {
                let outside: f64 = xs[c].iter().map(|u| (u - u.clamp(0.0, 1.0)).powi(2)).sum();
                fitness.push(r.score + 10.0 * outside);
                log.rows.push(log_row(r, ids[c], restart, generation, c));
                let unit: Vec<f64> = xs[c].iter().map(|u| u.clamp(0.0, 1.0)).collect();
                if best.as_ref().is_none_or(|b| r.score < b.score) {
                    best = Some(Best { score: r.score, unit, values: r.values.clone(), failed: r.failed.clone() });
                }
            }
            used += xs.len();
            resumed_total += resumed;
            if resumed < xs.len() {
                log.write(log_path)?;
            }
            on_generation(&Generation {
                restart,
                generation,
                candidates_used: used,
                best_score: best.as_ref().map_or(f64::INFINITY, |b| b.score),
                resumed,
            });
            if es.tell(&fitness).is_some() {
                restart += 1;
                lambda *= 2;
                continue 'restarts;
            }
        }
    }
    if !log.rows.is_empty() {
        log.write(log_path)?;
    }
    let Best { score, unit, values, failed } =
        best.ok_or_else(|| Error::Input(format!("a budget of {budget} candidates is less than one generation")))?;
    Ok(Found { unit, values, score, failed, log, candidates: used, restarts: restart, resumed: resumed_total })
}

/// A resumed log must be this run's: each logged candidate's values those this run draws.
fn check_resumable(
    previous: &HashMap<i64, Logged>,
    ids: &[i64],
    values: &[Vec<f64>],
    log_path: &Path,
) -> Result<(), Error> {
    for (c, id) in ids.iter().enumerate() {
        if let Some(l) = previous.get(id)
            && !l.values.iter().zip(&values[c]).all(|(a, b)| a.to_bits() == b.to_bits())
        {
            return Err(Error::Input(format!(
                "{}: candidate {id} differs from this run's (the log was written by another build or seed); \
                 remove it or use another --out",
                log_path.display()
            )));
        }
    }
    Ok(())
}

/// Each candidate of a generation: read from the resumed log, or walked now on all cores.
fn walk_generation(
    pool: &rayon::ThreadPool,
    cal: &Calibration,
    loaded: &Loaded,
    previous: &HashMap<i64, Logged>,
    ids: &[i64],
    values: &[Vec<f64>],
) -> Vec<Logged> {
    let todo: Vec<usize> = (0..ids.len()).filter(|c| !previous.contains_key(&ids[*c])).collect();
    let walked: Vec<(usize, Outcome)> = pool.install(|| {
        todo.par_iter()
            .with_max_len(1)
            .map(|&c| (c, walks::walk(cal, loaded, Some(&values[c]), Some(cal.spec.protocol), true)))
            .collect()
    });
    let mut results: Vec<Option<Logged>> = ids.iter().map(|id| previous.get(id).cloned()).collect();
    for (c, out) in walked {
        results[c] = Some(Logged {
            values: values[c].clone(),
            terms: out.values,
            checks: out.checks,
            score: out.score,
            failed: out.failed,
            checks_failed: out.checks_failed,
            wall_time_s: out.wall_time_s,
        });
    }
    results.into_iter().map(|r| r.expect("every candidate walked or read")).collect()
}

/// The log's row of candidate `c` of a generation.
fn log_row(r: &Logged, id: i64, restart: usize, generation: usize, c: usize) -> Vec<Cell> {
    let mut row = vec![Cell::Int(id), Cell::Int(restart as i64), Cell::Int(generation as i64), Cell::Int(c as i64)];
    row.extend(r.values.iter().map(|v| Cell::Float(*v)));
    row.extend(r.terms.iter().map(|v| Cell::OptFloat(*v)));
    row.extend(r.checks.iter().map(|v| Cell::Text(v.clone())));
    row.push(Cell::Float(r.score));
    row.push(Cell::OptText(r.failed.clone()));
    row.push(Cell::Int(r.checks_failed as i64));
    row.push(Cell::Float(r.wall_time_s));
    row
}

/// The best candidate so far: its score, point in the unit box, values and broken constraint.
struct Best {
    score: f64,
    unit: Vec<f64>,
    values: Vec<f64>,
    failed: Option<String>,
}
