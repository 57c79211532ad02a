//! A run streamed while it is simulated: the layout first, the time series as they come, the
//! figures, animation and summary once the walk (and its analysis) is complete.

use ecowalker_model::Recording;

use crate::{Destination, Output, RunView, ViewerError, animation, layout, log_summary, paper_plots, series};

/// An open live stream of one run.
pub struct LiveRun {
    out: Output,
    name: String,
    color: [u8; 3],
    stride: usize,
    sent: usize,
    human: Option<ecowalker_model::human::HumanReference>,
}

impl LiveRun {
    /// Opens `destination` (a viewer is checked for at once) and sends the layout.
    pub fn start(destination: &Destination, name: &str, color: [u8; 3], stride: usize) -> Result<Self, ViewerError> {
        let out = Output::open(destination)?;
        layout::send(out.stream(), None, false)?;
        paper_plots::log_axes(out.stream())?;
        Ok(LiveRun { out, name: name.to_string(), color, stride: stride.max(1), sent: 0, human: None })
    }

    /// Draws `human` in gray beside the run's cycle figures when they are sent.
    pub fn with_human(mut self, human: Option<ecowalker_model::human::HumanReference>) -> Self {
        self.human = human;
        self
    }

    /// Sends the rows of `recording` not sent yet (the series' styles with the first ones).
    pub fn push(&mut self, recording: &Recording) -> Result<(), ViewerError> {
        if self.sent == 0 {
            series::log_styles(self.out.stream(), recording, &self.name, self.color)?;
            animation::log_label(self.out.stream(), &self.name, self.color, 0)?;
        }
        series::log(self.out.stream(), recording, &self.name, self.sent..recording.len(), self.stride)?;
        self.sent = recording.len();
        Ok(())
    }

    /// Sends the rest of the walk, its figures, animation and summary, and completes the stream.
    pub fn finish(mut self, run: &RunView) -> Result<(), ViewerError> {
        self.push(run.recording)?;
        let rec = self.out.stream();
        if let Some(h) = &self.human {
            paper_plots::log_human(rec, h, run.model.total_mass_kg(), 1)?;
        }
        if let Some(a) = run.analysis {
            paper_plots::log_run(rec, a, &self.name, self.color, 0)?;
        }
        animation::log(rec, run.recording, run.model, &self.name, self.color, 0)?;
        log_summary(rec, std::slice::from_ref(run))?;
        self.out.finish()
    }

    /// Completes the stream after the last [`push`](Self::push) with the gait figures of `analysis`
    /// (when the recording had what the analysis needs) but no animation: for a robot's recording,
    /// which has no trunk height, toe angles or forces to draw the robot from.
    pub fn finish_series(self, analysis: Option<&ecowalker_model::analysis::Analysis>) -> Result<(), ViewerError> {
        if let Some(a) = analysis {
            paper_plots::log_run(self.out.stream(), a, &self.name, self.color, 0)?;
        }
        self.out.finish()
    }
}
