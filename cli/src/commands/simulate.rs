//! `ecowalker simulate`: the paper's protocol (or any configuration), table, CSV and JSON summary.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use ecowalker_model::simulate::{self, Outcome};
use ecowalker_model::{Model, analysis};
use indicatif::{ProgressBar, ProgressStyle};

use crate::config_arg::ConfigArgs;
use crate::{csv_io, table};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub config: ConfigArgs,
    /// Walk duration in seconds (default: the configuration's protocol, 120 s).
    #[arg(long, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Recording to write (CSV, SI units in the column names).
    #[arg(long, default_value = "run.csv")]
    pub out: PathBuf,
    /// Do not write the recording.
    #[arg(long, conflicts_with = "out")]
    pub no_recording: bool,
    /// JSON summary to write.
    #[arg(long)]
    pub summary_json: Option<PathBuf>,
    /// JSON of the cycle-averaged curves (mean and SD over 0-100 % of the cycle) to write.
    #[arg(long)]
    pub curves_json: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<()> {
    let mut config = args.config.load()?;
    if let Some(d) = args.duration {
        if !(d.is_finite() && d > 0.0) {
            bail!("--duration must be a positive number of seconds, got {d}");
        }
        config.protocol.duration_s = d;
        config.validate()?;
    }
    let duration = config.protocol.duration_s;
    let bar = ProgressBar::new(duration.ceil() as u64);
    bar.set_style(ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} s ({eta})").expect("valid template"));
    bar.set_message(format!("simulating {}", config.name));
    let started = std::time::Instant::now();
    let walk = simulate::run(&config, duration, true, &mut |t| bar.set_position(t as u64));
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    eprintln!(
        "simulated {:.1} s of {} in {:.2} s wall ({:.0}x real time): {}",
        walk.recording.len() as f64 / config.controller.rate_hz,
        config.name,
        wall,
        duration / wall,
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

    if !args.no_recording {
        csv_io::write(&walk.recording, &args.out).with_context(|| format!("writing {}", args.out.display()))?;
        // The configuration beside the recording, so that `analyze` and `view` use the same robot.
        let sidecar = crate::config_arg::sidecar(&args.out);
        write_json(&sidecar, &config)?;
        eprintln!(
            "recording: {} ({} samples), configuration: {}",
            args.out.display(),
            walk.recording.len(),
            sidecar.display()
        );
    }

    let model = Model::from_config(&config);
    let result = analysis::analyze(&walk.recording, &model, config.protocol.transient_s);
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
    if let Some(path) = &args.summary_json {
        let json = table::summary_json(&config.name, &walk.outcome, duration, summary, error);
        write_json(path, &json)?;
    }
    if let (Some(path), Ok(a)) = (&args.curves_json, &result) {
        write_json(path, &a.curves)?;
    }
    Ok(())
}

/// Writes JSON atomically (temporary file, then rename).
pub fn write_json(path: &std::path::Path, value: &impl serde::Serialize) -> Result<()> {
    crate::atomic::write_file(path, |file| Ok(serde_json::to_writer_pretty(file, value)?))
}
