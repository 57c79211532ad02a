//! Calibration (docs/calibration.md, "ecowalker calibrate"): fit configuration parameters to a
//! robot's measurements. A spec ([`sweep_spec`]) names the parameters with their bounds, the base
//! configurations that share them, the targets ([`targets`]: summary figures, recordings, the human
//! reference) and the hard constraints ([`walks`]); CMA-ES with restarts searches the box on all
//! cores with every candidate logged to Parquet and a resume from the log ([`search`]); at the
//! optimum the sensitivities and their singular values say what the targets pin down
//! ([`identifiability`]). The report holds every target before and after, the held-out figures,
//! and writes the fitted configuration files.

pub mod at_defaults;
pub mod identifiability;
pub mod search;
pub mod spec;
pub mod targets;
pub mod walks;

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::error::Error;
use crate::evaluate::METRICS;
use crate::store::Shard;
use identifiability::Identifiability;
use search::{Generation, SearchOptions};
use spec::Calibration;
use targets::Loaded;

/// How a calibration runs and where it writes.
#[derive(Debug, Clone)]
pub struct CalibrateOptions {
    pub threads: usize,
    pub shard: Shard,
    pub out_dir: PathBuf,
    pub program: String,
    /// The human reference's data, for a human target that names none.
    pub default_human: Option<PathBuf>,
}

/// A fitted parameter.
#[derive(Debug, Clone, Serialize)]
pub struct FittedParameter {
    pub key: String,
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    /// The first base configuration's value.
    pub before: Option<f64>,
    pub fitted: f64,
}

/// One term before and after (the base configurations' own protocols).
#[derive(Debug, Clone, Serialize)]
pub struct TermReport {
    pub name: String,
    pub target: f64,
    pub tolerance: f64,
    pub before: Option<f64>,
    pub after: Option<f64>,
}

/// A figure not fitted, before and after, with the paper's value where the paper gives one.
#[derive(Debug, Clone, Serialize)]
pub struct HeldOut {
    pub config: String,
    pub figure: String,
    pub before: Option<f64>,
    pub after: Option<f64>,
    pub paper: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub name: String,
    pub shard: String,
    pub parameters: Vec<FittedParameter>,
    pub terms: Vec<TermReport>,
    /// Mean squared residual, the base configurations' protocols (None: a constraint broke).
    pub score_before: Option<f64>,
    pub score_after: Option<f64>,
    /// The best candidate's score in the search (the search's shorter protocol).
    pub search_score: f64,
    /// The first constraint each breaks with its own protocol (None: none).
    pub constraint_before: Option<String>,
    pub constraint_after: Option<String>,
    pub held_out: Vec<HeldOut>,
    pub identifiability: Identifiability,
    pub candidates: usize,
    pub restarts: usize,
    /// Candidates read from an earlier run's log.
    pub resumed: usize,
    pub log: PathBuf,
    pub fitted_files: Vec<PathBuf>,
    pub wall_time_s: f64,
}

/// The file names of shard `s` (one search; `calibration.parquet` when unsharded).
pub fn file_stem(s: Shard) -> String {
    format!("calibration{}", shard_suffix(s))
}

/// What the files of shard `s` carry after their names: nothing unsharded, else `-shard-000I-of-000N`.
fn shard_suffix(s: Shard) -> String {
    if s == Shard::ALL { String::new() } else { format!("-shard-{:04}-of-{:04}", s.index, s.count) }
}

/// Runs the calibration: search, the before/after walks, identifiability, the fitted files.
pub fn calibrate(
    cal: &Calibration,
    o: &CalibrateOptions,
    on_generation: &mut dyn FnMut(&Generation),
) -> Result<Report, Error> {
    let started = std::time::Instant::now();
    let loaded = targets::load(cal, o.default_human.clone()).map_err(Error::Input)?;
    std::fs::create_dir_all(&o.out_dir).map_err(|e| Error::Other(format!("creating {}: {e}", o.out_dir.display())))?;
    let stem = file_stem(o.shard);
    let log = o.out_dir.join(format!("{stem}.parquet"));
    let so = SearchOptions { threads: o.threads, seed_offset: o.shard.index, program: o.program.clone() };
    let found = search::search(cal, &loaded, &so, &log, on_generation)?;
    if let Some(why) = &found.failed {
        return Err(Error::Other(format!(
            "no candidate of {} met the constraints (the best broke: {why}); the log is {}",
            found.candidates,
            log.display()
        )));
    }
    let report = finish(cal, &loaded, o, &found, &log, started)?;
    Ok(report)
}

/// The held-out figures of each configuration before and after the fit, beside the paper's.
fn held_out(cal: &Calibration, before: &walks::Outcome, after: &walks::Outcome) -> Vec<HeldOut> {
    let mut held_out = Vec::new();
    for (i, name) in cal.spec.configs.iter().enumerate() {
        for f in &cal.held_out {
            let metric = METRICS.iter().find(|(m, _)| m == f).map(|(_, m)| *m).expect("checked in parse");
            let get = |w: &walks::Outcome| w.walks[i].0.forward_summary().map(metric).filter(|x| x.is_finite());
            held_out.push(HeldOut {
                config: name.clone(),
                figure: f.clone(),
                before: get(before),
                after: get(after),
                paper: paper_value(name, f),
            });
        }
    }
    held_out
}

/// Each configuration with the fitted values, written as `fitted-NAME.json` in the output folder.
fn write_fitted(cal: &Calibration, o: &CalibrateOptions, values: &[f64]) -> Result<Vec<PathBuf>, Error> {
    let mut fitted_files = Vec::new();
    for (i, base) in cal.bases.iter().enumerate() {
        let mut c = walks::configure(cal, base, Some(values), None).map_err(Error::Other)?;
        c.name = format!("{}-{}", base.name, cal.spec.name);
        let name = cal.spec.configs[i].replace(['/', '.'], "_");
        let path = o.out_dir.join(format!("fitted-{name}{}.json", shard_suffix(o.shard)));
        let text = serde_json::to_string_pretty(&c).map_err(|e| Error::Other(e.to_string()))? + "\n";
        ecowalker_io::atomic::write_bytes(&path, text.as_bytes()).map_err(|e| Error::Other(e.to_string()))?;
        fitted_files.push(path);
    }
    Ok(fitted_files)
}

fn finish(
    cal: &Calibration,
    loaded: &Loaded,
    o: &CalibrateOptions,
    found: &search::Found,
    log: &Path,
    started: std::time::Instant,
) -> Result<Report, Error> {
    let pool =
        rayon::ThreadPoolBuilder::new().num_threads(o.threads).build().map_err(|e| Error::Other(e.to_string()))?;
    let (before, after) = pool.join(
        || walks::walk(cal, loaded, None, None, true),
        || walks::walk(cal, loaded, Some(&found.values), None, true),
    );
    let identifiability = identifiability::identifiability(cal, loaded, &found.unit, o.threads);
    let term_reports = loaded
        .terms
        .iter()
        .zip(before.values.iter().zip(&after.values))
        .map(|(t, (b, a))| TermReport {
            name: t.name.clone(),
            target: t.target,
            tolerance: t.tolerance,
            before: *b,
            after: *a,
        })
        .collect();
    let held_out = held_out(cal, &before, &after);
    let fitted_files = write_fitted(cal, o, &found.values)?;
    let ok = |w: &walks::Outcome| w.failed.is_none().then_some(w.score);
    Ok(Report {
        name: cal.spec.name.clone(),
        shard: format!("{}/{}", o.shard.index, o.shard.count),
        parameters: cal
            .spec
            .parameters
            .iter()
            .zip(&found.values)
            .map(|(p, v)| FittedParameter {
                key: p.key.clone(),
                lo: p.lo,
                hi: p.hi,
                log: p.log,
                before: ecowalker_model::keys::get(&cal.bases[0], &p.key).ok(),
                fitted: *v,
            })
            .collect(),
        terms: term_reports,
        score_before: ok(&before),
        score_after: ok(&after),
        search_score: found.score,
        constraint_before: before.failed.clone(),
        constraint_after: after.failed.clone(),
        held_out,
        identifiability,
        candidates: found.candidates,
        restarts: found.restarts,
        resumed: found.resumed,
        log: log.to_path_buf(),
        fitted_files,
        wall_time_s: started.elapsed().as_secs_f64(),
    })
}

/// The paper's value of `figure` for the paper configuration `config` (its text's and Table IV's).
fn paper_value(config: &str, figure: &str) -> Option<f64> {
    let p = ecowalker_model::paper::results(config)?;
    Some(match figure {
        "speed_mps" => p.speed_mps,
        "cot_total" => p.cot_total,
        "cot_net" => p.cot_net,
        "ankle_power_amplification" => p.ankle_power_amplification,
        "mean_power_w" => p.total_power_w,
        "positive_ankle_power_peak_percent" => p.positive_peak_percent,
        "negative_ankle_power_peak_percent" => p.negative_peak_percent,
        "knee_at_push_off_start_deg" => p.knee_at_push_off_start_deg,
        "ankle_at_knee_flexion_start_deg" => p.ankle_at_knee_flexion_start_deg,
        _ => return None,
    })
}
