//! What every walking command does around its walk: a progress bar over simulated seconds, the
//! recording written with its configuration beside it, the analysis printed as the paper's table
//! and written as the JSON summary (`simulate`, `fmu cosim`, `virtual-robot`).

use std::path::Path;

use anyhow::{Context, Result};
use ecowalker_model::AnalysisError;
use ecowalker_model::analysis::{self, Analysis};
use ecowalker_model::simulate::Outcome;
use ecowalker_model::{Config, Model, Recording};
use indicatif::{ProgressBar, ProgressStyle};

use crate::commands::simulate::write_json;
use crate::{config_arg, csv_io, table};

/// A progress bar over `seconds` of simulated time.
pub fn seconds_bar(seconds: f64, message: String) -> ProgressBar {
    let bar = ProgressBar::new(seconds.ceil() as u64);
    bar.set_style(ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} s ({eta})").expect("valid template"));
    bar.set_message(message);
    bar
}

/// Writes `recording` to `out` and the configuration beside it (so that `analyze` and `view` use
/// the same robot).
pub fn write_recording(recording: &Recording, config: &Config, out: &Path) -> Result<()> {
    csv_io::write(recording, out).with_context(|| format!("writing {}", out.display()))?;
    let sidecar = config_arg::sidecar(out);
    write_json(&sidecar, config)?;
    eprintln!("recording: {} ({} samples), configuration: {}", out.display(), recording.len(), sidecar.display());
    Ok(())
}

/// Analyses the walk, prints the table (or why there is no gait) and writes the summary JSON.
pub fn analyse(
    config: &Config,
    recording: &Recording,
    outcome: &Outcome,
    duration_s: f64,
    summary_json: Option<&Path>,
) -> Result<Result<Analysis, AnalysisError>> {
    let model = Model::from_config(config);
    let result = analysis::analyze(recording, &model, config.protocol.transient_s);
    let (summary, error) = match &result {
        Ok(a) => {
            table::print(&config.name, &a.summary);
            (Some(&a.summary), None)
        }
        Err(e) => {
            println!("no gait to analyse: {e}");
            (None, Some(e.to_string()))
        }
    };
    if let Some(path) = summary_json {
        write_json(path, &table::summary_json(&config.name, outcome, duration_s, summary, error))?;
    }
    Ok(result)
}
