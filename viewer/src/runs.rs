//! Runs as the viewer shows them: each with its recording, model and analysis, logged with the
//! blueprint, the paper's figures, the summary, the animated robot and the time series.

use ecowalker_model::analysis::Analysis;
use ecowalker_model::human::HumanReference;
use ecowalker_model::{Model, Recording};
use rerun::RecordingStream;

use crate::error::ViewerError;
use crate::{animation, layout, paper_plots, series, summary};

/// One run to show.
pub struct RunView<'a> {
    /// Name in paths and legends (a file stem, say); no `/`.
    pub name: String,
    /// Configuration name, for the paper's colour and values.
    pub config: String,
    pub recording: &'a Recording,
    pub model: &'a Model,
    /// The run's analysis, when it has a gait to analyse.
    pub analysis: Option<&'a Analysis>,
    pub color: [u8; 3],
    /// Why there is no analysis (shown in the summary).
    pub note: Option<String>,
}

/// How to show runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Rate of the time series, Hz (cycle averages always use every sample).
    pub series_rate_hz: f64,
    /// The tab the viewer opens with (one of [`layout::TABS`]).
    pub first_tab: Option<String>,
    /// A human reference to draw in gray in the cycle figures (Figs. 2-4), as the paper does.
    pub human: Option<HumanReference>,
    /// Hide the viewer's panels (top bar, blueprint, selection, time): only the views, for
    /// screenshots and talks.
    pub views_only: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options { series_rate_hz: series::DEFAULT_RATE_HZ, first_tab: None, human: None, views_only: false }
    }
}

/// Logs runs, with the blueprint, figures and summary.
pub fn log_runs(rec: &RecordingStream, runs: &[RunView], options: &Options) -> Result<(), ViewerError> {
    let series_rate_hz = options.series_rate_hz;
    layout::send(rec, options.first_tab.as_deref(), options.views_only)?;
    // The small static parts first (a viewer opening the file shows them at once), then the animation
    // and the long time series.
    paper_plots::log_axes(rec)?;
    if let (Some(h), Some(run)) = (&options.human, runs.first()) {
        paper_plots::log_human(rec, h, run.model.total_mass_kg(), runs.len())?;
    }
    for (slot, run) in runs.iter().enumerate() {
        if let Some(a) = run.analysis {
            paper_plots::log_run(rec, a, &run.name, run.color, slot)?;
        }
    }
    log_summary(rec, runs)?;
    for (i, run) in runs.iter().enumerate() {
        series::log_styles(rec, run.recording, &run.name, run.color)?;
        animation::log_label(rec, &run.name, run.color, i)?;
    }
    rec.flush_blocking().map_err(|e| ViewerError::Io(format!("flushing the recording: {e}")))?;
    for (i, run) in runs.iter().enumerate() {
        animation::log(rec, run.recording, run.model, &run.name, run.color, i)?;
    }
    for run in runs {
        let stride = series::stride(run.recording, series_rate_hz);
        series::log(rec, run.recording, &run.name, 0..run.recording.len(), stride)?;
    }
    Ok(())
}

/// The summary panel of `runs`.
pub fn log_summary(rec: &RecordingStream, runs: &[RunView]) -> Result<(), ViewerError> {
    let lines: Vec<summary::Line> = runs
        .iter()
        .map(|r| summary::Line {
            run: &r.name,
            config: &r.config,
            summary: r.analysis.map(|a| &a.summary),
            note: r.note.clone(),
        })
        .collect();
    summary::log(rec, &lines)
}
