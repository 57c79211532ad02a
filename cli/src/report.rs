//! What every walking command does around its walk: a progress bar over simulated seconds, the
//! recording written with its configuration beside it, the analysis printed as the paper's table
//! and written as the JSON summary (`simulate`, `fmu cosim`, `bridge virtual-robot`).

use std::path::Path;

use anyhow::Result;
use ecowalker_model::AnalysisError;
use ecowalker_model::analysis::{self, Analysis};
use ecowalker_model::simulate::Outcome;
use ecowalker_model::{Config, Model, Recording};
use indicatif::{ProgressBar, ProgressStyle};

use crate::human_arg::Human;
use crate::output::write_json;
use crate::{config_arg, table};
use ecowalker_model::human::add_likeness;

/// A progress bar over `len` units (`s`, `points`, `walks`); hidden when stderr is not a terminal.
fn bar(len: u64, unit: &str, message: String) -> ProgressBar {
    let bar = ProgressBar::new(len);
    let template = format!("{{msg}} [{{bar:40}}] {{pos}}/{{len}} {unit} ({{eta}})");
    bar.set_style(ProgressStyle::with_template(&template).expect("valid template"));
    bar.set_message(message);
    bar
}

/// A progress bar over `seconds` of simulated time.
pub fn seconds_bar(seconds: f64, message: String) -> ProgressBar {
    bar(seconds.ceil() as u64, "s", message)
}

/// Progress of a long batch (a sweep, a tuning run): a bar on a terminal; in a batch log, where a
/// bar would be noise, one line per tenth of the work.
pub struct BatchProgress {
    bar: Option<ProgressBar>,
    next_line: u64,
}

impl BatchProgress {
    pub fn new(unit: &str) -> Self {
        let terminal = std::io::IsTerminal::is_terminal(&std::io::stderr());
        BatchProgress { bar: terminal.then(|| bar(0, unit, String::new())), next_line: 0 }
    }

    /// `done` of `total`; `status` is the bar's message, or the log line.
    pub fn update(&mut self, done: u64, total: u64, status: impl FnOnce() -> String) {
        match &self.bar {
            Some(bar) => {
                bar.set_length(total);
                bar.set_position(done);
                bar.set_message(status());
            }
            None if done >= self.next_line || done == total => {
                eprintln!("{done}/{total} {}", status());
                self.next_line = done + (total / 10).max(1);
            }
            None => {}
        }
    }

    pub fn finish(self) {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
    }
}

/// Writes `recording` to `out` and the configuration beside it (so that `analyze` and `view` use
/// the same robot).
pub fn write_recording(recording: &Recording, config: &Config, out: &Path) -> Result<()> {
    ecowalker_io::recording_csv::write(recording, out)?;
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
    transient_s: Option<f64>,
    summary_json: Option<&Path>,
    human: &Human,
) -> Result<Result<Analysis, AnalysisError>> {
    let model = Model::from_config(config);
    let transient =
        transient_s.unwrap_or_else(|| analysis::default_transient_s(config.protocol.transient_s, recording));
    if transient < config.protocol.transient_s && transient_s.is_none() {
        eprintln!(
            "a short walk: the analysis leaves out its first {transient:.2} s (a quarter), not the protocol's {} s",
            config.protocol.transient_s
        );
    }
    let mut result = analysis::analyze(recording, &model, transient);
    if let Ok(a) = &mut result {
        add_likeness(a, &model, human.reference());
    }
    let (summary, error) = match &result {
        Ok(a) => {
            table::print(config, &a.summary, human)?;
            (Some(&a.summary), None)
        }
        Err(e) => {
            outln!("no gait to analyse: {e}")?;
            (None, Some(e.to_string()))
        }
    };
    if let Some(path) = summary_json {
        write_json(path, &table::summary_json(config, outcome, duration_s, summary, error))?;
    }
    Ok(result)
}
