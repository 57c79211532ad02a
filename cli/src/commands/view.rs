//! `ecowalker view`: recordings into Rerun, overlaid in the paper's colours.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ecowalker_model::analysis::{self, Analysis};
use ecowalker_model::{Config, Model, Recording};
use ecowalker_viewer::{Destination, Output, RunView, style};

use crate::config_arg::{ConfigArgs, sidecar};
use crate::human_arg::{Human, HumanArgs};

#[derive(clap::Args)]
pub struct Args {
    /// Recordings (CSV, as `simulate` or the hardware bridge write them).
    #[arg(required = true)]
    pub recordings: Vec<PathBuf>,
    #[command(flatten)]
    pub config: ConfigArgs,
    /// Start-up transient left out of the cycle analysis, in seconds (default: the configuration's, but at
    /// most a quarter of a shorter recording).
    #[arg(long)]
    pub transient: Option<f64>,
    #[command(flatten)]
    pub destination: DestinationArgs,
    #[command(flatten)]
    pub human: HumanArgs,
}

/// Where the Rerun data goes (default: a viewer spawned for it, the `rerun` program on the PATH).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct DestinationArgs {
    /// Write a Rerun file instead of showing it (open it with `rerun FILE.rrd`).
    #[arg(long, value_name = "FILE.rrd", conflicts_with = "rerun")]
    pub out: Option<PathBuf>,
    /// Stream to a running viewer (default URL: the local viewer's, rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = ecowalker_viewer::LOCAL_VIEWER_URL)]
    pub rerun: Option<String>,
    /// Rate of the time series sent to Rerun, Hz (the recording's rate at most; 1000 for every sample
    /// of a 1 kHz recording, about 95 MB for 120 s). Cycle averages always use every sample.
    #[arg(long, default_value_t = ecowalker_viewer::series::DEFAULT_RATE_HZ)]
    pub series_rate_hz: f64,
    /// The tab the viewer opens with: "Gait cycle" (the default), "Ankle power", Joints, "Motors & forces", Robot.
    #[arg(long, value_name = "TAB")]
    pub tab: Option<String>,
    /// Hide the viewer's panels (top bar, blueprint, selection, time): only the views, for
    /// screenshots and talks.
    #[arg(long)]
    pub views_only: bool,
}

impl DestinationArgs {
    /// The viewer's options, with the human reference's gray curves when there is one.
    pub fn options(&self, human: &Human) -> ecowalker_viewer::Options {
        ecowalker_viewer::Options {
            series_rate_hz: self.series_rate_hz,
            first_tab: self.tab.clone(),
            human: human.reference().cloned(),
            views_only: self.views_only,
        }
    }
}

impl DestinationArgs {
    pub fn destination(&self) -> Destination {
        match (&self.out, &self.rerun) {
            (Some(p), _) => Destination::Save(p.clone()),
            (None, Some(url)) => Destination::Connect(url.clone()),
            (None, None) => Destination::Spawn,
        }
    }
}

/// A recording with everything needed to show it.
pub struct Loaded {
    pub name: String,
    pub config: Config,
    pub recording: Recording,
    pub model: Model,
    pub analysis: Result<Analysis, String>,
}

impl Loaded {
    /// Loads a run and analyses it, with its human-likeness when there is a human reference.
    pub fn new(name: String, config: Config, recording: Recording, transient: f64, human: &Human) -> Self {
        let model = Model::from_config(&config);
        let mut analysis = analysis::analyze(&recording, &model, transient).map_err(|e| e.to_string());
        if let Ok(a) = &mut analysis {
            ecowalker_model::human::add_likeness(a, &model, human.reference());
        }
        Loaded { name, config, recording, model, analysis }
    }

    pub fn view(&self, index: usize) -> RunView<'_> {
        RunView {
            name: self.name.clone(),
            config: self.config.name.clone(),
            recording: &self.recording,
            model: &self.model,
            analysis: self.analysis.as_ref().ok(),
            color: style::run_color(&self.config.name, index),
            note: self.analysis.as_ref().err().map(|e| format!("no gait cycles to average: {e}")),
        }
    }
}

/// Logs loaded runs to a destination, completing it only if everything was logged.
pub fn show(runs: &[Loaded], destination: &Destination, options: &ecowalker_viewer::Options) -> Result<()> {
    if !(options.series_rate_hz.is_finite() && options.series_rate_hz > 0.0) {
        return Err(crate::bad_input!("--series-rate-hz must be a positive number, got {}", options.series_rate_hz));
    }
    let out = Output::open(destination)?;
    let views: Vec<RunView> = runs.iter().enumerate().map(|(i, r)| r.view(i)).collect();
    ecowalker_viewer::log_runs(out.stream(), &views, options)?;
    out.finish()?;
    Ok(())
}

pub fn run(args: Args) -> Result<()> {
    // Everything is read and checked before a destination is opened: bad input leaves nothing behind.
    let human = args.human.load()?;
    if let Human::Missing(why) = &human {
        eprintln!("{why}: the figures show no human curves");
    }
    let mut runs = Vec::new();
    for path in &args.recordings {
        let recording = ecowalker_io::recording_csv::read(path)?;
        let car = sidecar(path);
        let config = args.config.load_or(car.exists().then_some(car.as_path()))?;
        let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "run".into());
        let mut name = ecowalker_viewer::path_safe(&stem);
        if runs.iter().any(|r: &Loaded| r.name == name) {
            name = format!("{name}_{}", runs.len() + 1);
        }
        ecowalker_model::analysis::check_columns(&recording).with_context(|| format!("{}", path.display()))?;
        let transient =
            args.transient.unwrap_or_else(|| analysis::default_transient_s(config.protocol.transient_s, &recording));
        let loaded = Loaded::new(name, config, recording, transient, &human);
        if let Err(e) = &loaded.analysis {
            eprintln!("{}: {e} (showing the time series only)", path.display());
        }
        runs.push(loaded);
    }
    if runs.is_empty() {
        return Err(crate::bad_input!("no recording given"));
    }
    let destination = args.destination.destination();
    let started = std::time::Instant::now();
    show(&runs, &destination, &args.destination.options(&human))?;
    let rows: usize = runs.iter().map(|r| r.recording.len()).sum();
    eprintln!("logged {} run(s), {rows} samples, in {:.2} s", runs.len(), started.elapsed().as_secs_f64());
    if let Destination::Save(p) = &destination {
        let size = std::fs::metadata(p).map(|m| m.len()).unwrap_or(0);
        eprintln!("wrote {} ({:.1} MB); open it with: rerun {}", p.display(), size as f64 / 1e6, p.display());
    }
    Ok(())
}
