//! `ecowalker simulate`: the paper's protocol (or any configuration), table, CSV and JSON summary.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ecowalker_model::analysis;
use ecowalker_model::simulate::{self, Outcome};
use ecowalker_model::{Config, Model, Recording};

use crate::commands::view::{Loaded, show};
use crate::config_arg::ConfigArgs;
use crate::human_arg::{Human, HumanArgs};
use crate::output::write_json;
use crate::report;
use ecowalker_viewer::{Destination, LiveRun};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub config: ConfigArgs,
    #[command(flatten)]
    pub human: HumanArgs,
    /// Walk duration in seconds (default: the configuration's protocol, 120 s).
    #[arg(long, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Start-up transient left out of the analysis, in seconds (default: the configuration's, 20 s, but at
    /// most a quarter of a shorter walk).
    #[arg(long)]
    pub transient: Option<f64>,
    /// Recording to write (CSV, SI units in the column names; about 1 MB per simulated second, so
    /// none unless asked for). An existing file is replaced.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Record only what the analysis reads (the default without --out, --rrd or --rerun; kept for
    /// scripts that say so).
    #[arg(long, conflicts_with = "out")]
    pub no_recording: bool,
    /// JSON summary to write.
    #[arg(long, value_name = "FILE.json")]
    pub json: Option<PathBuf>,
    /// JSON of the cycle-averaged curves (mean and SD over 0-100 % of the cycle) to write.
    #[arg(long)]
    pub curves_json: Option<PathBuf>,
    /// Also write a Rerun recording of the walk (open it with `rerun FILE.rrd`).
    #[arg(long, value_name = "FILE.rrd")]
    pub rrd: Option<PathBuf>,
    /// Rate of the time series sent to Rerun, Hz (see `ecowalker view --help`).
    #[arg(long, default_value_t = ecowalker_viewer::series::DEFAULT_RATE_HZ)]
    pub series_rate_hz: f64,
    /// Stream the walk live to a running Rerun viewer while it simulates.
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = ecowalker_viewer::LOCAL_VIEWER_URL)]
    pub rerun: Option<String>,
}

pub fn run(args: Args) -> Result<()> {
    let mut config = args.config.load()?;
    if let Some(d) = args.duration {
        if !(d.is_finite() && d > 0.0) {
            return Err(crate::bad_input!("--duration must be a positive number of seconds, got {d}"));
        }
        config.protocol.duration_s = d;
        config.validate()?;
    }
    let duration = config.protocol.duration_s;
    // A named human reference that cannot be read is refused before the walk.
    let human = args.human.load()?;
    check_outputs(&args)?;
    let bar = report::seconds_bar(duration, format!("simulating {}", config.name));
    // A live viewer is checked before the walk starts, and gets the data as it is simulated.
    let name = ecowalker_viewer::path_safe(&config.name);
    let mut live = match &args.rerun {
        Some(url) => Some(start_live(url, &name, &config, args.series_rate_hz, &human)?),
        None => None,
    };
    let mut live_error = None;
    let started = std::time::Instant::now();
    // Without a CSV or a view, only the columns the analysis reads are recorded (the same analysis,
    // tested; a fifth of the channels).
    let lean = args.out.is_none() && args.rrd.is_none() && live.is_none();
    let recording = if lean { Recording::with_columns(analysis::read_columns()) } else { Recording::simulated() };
    let walk = simulate::run_into(&config, duration, recording, &mut |rec, t| {
        bar.set_position(t as u64);
        if let (Some(l), None) = (&mut live, &live_error)
            && let Err(e) = l.push(rec)
        {
            live_error = Some(e);
        }
    });
    bar.finish_and_clear();
    if let Some(e) = live_error {
        return Err(e).context("streaming to the viewer");
    }
    say_outcome(&config, &walk, started.elapsed().as_secs_f64());

    if let Some(out) = &args.out {
        report::write_recording(&walk.recording, &config, out)?;
    }
    let result = report::analyse(
        &config,
        &walk.recording,
        &walk.outcome,
        duration,
        args.transient,
        args.json.as_deref(),
        &human,
    )?;
    if let (Some(path), Ok(a)) = (&args.curves_json, &result) {
        write_json(path, &a.curves)?;
    }
    if live.is_some() || args.rrd.is_some() {
        let loaded = Loaded {
            name,
            config: config.clone(),
            recording: walk.recording,
            model: Model::from_config(&config),
            analysis: result.map_err(|e| e.to_string()),
        };
        if let Some(l) = live {
            l.finish(&loaded.view(0))?;
        }
        if let Some(path) = &args.rrd {
            let options = ecowalker_viewer::Options {
                series_rate_hz: args.series_rate_hz,
                human: human.reference().cloned(),
                ..Default::default()
            };
            show(std::slice::from_ref(&loaded), &Destination::Save(path.clone()), &options)?;
            eprintln!("rerun recording: {} (open it with: rerun {})", path.display(), path.display());
        }
    }
    Ok(())
}

/// The outputs' folders and the series rate, refused before a long walk, not after it.
fn check_outputs(args: &Args) -> Result<()> {
    let outputs = [args.out.as_ref(), args.json.as_ref(), args.curves_json.as_ref(), args.rrd.as_ref()];
    for path in outputs.into_iter().flatten() {
        let dir = ecowalker_io::atomic::directory_of(path);
        if !dir.is_dir() {
            return Err(crate::bad_input!("cannot write {}: no directory {}", path.display(), dir.display()));
        }
    }
    if !(args.series_rate_hz.is_finite() && args.series_rate_hz > 0.0) {
        return Err(crate::bad_input!("--series-rate-hz must be a positive number, got {}", args.series_rate_hz));
    }
    Ok(())
}

/// How long the walk took and how it ended, on standard error.
fn say_outcome(config: &Config, walk: &simulate::Run, wall: f64) {
    eprintln!(
        "simulated {:.1} s of {} in {:.2} s wall ({:.0}x real time): {}",
        walk.recording.len() as f64 / config.controller.rate_hz,
        config.name,
        wall,
        config.protocol.duration_s / wall,
        walk.outcome.name()
    );
    match walk.outcome {
        Outcome::Walked => {}
        Outcome::Fell { t, hip_height } => {
            eprintln!(
                "FELL: the hip dropped to {hip_height:.3} m at t = {t:.3} s (fall height {} m)",
                config.protocol.fall_hip_height_m
            )
        }
        Outcome::Diverged { t, error } => eprintln!("DIVERGED at t = {t:.3} s: {error}"),
    }
}

/// A live run streamed to the viewer at `url` (checked before the walk starts).
fn start_live(url: &str, name: &str, config: &Config, series_rate_hz: f64, human: &Human) -> Result<LiveRun> {
    let color = ecowalker_viewer::style::run_color(&config.name, 0);
    let stride = ecowalker_viewer::series::stride_for(config.controller.rate_hz, series_rate_hz);
    Ok(LiveRun::start(&Destination::Connect(url.to_string()), name, color, stride)?
        .with_human(human.reference().cloned()))
}
