//! `ecowalker analyze`: the paper's analysis on an existing recording.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ecowalker_model::recording::channels;
use ecowalker_model::simulate::Outcome;
use ecowalker_model::{Model, analysis};

use crate::config_arg::ConfigArgs;
use crate::human_arg::HumanArgs;
use crate::output::write_json;
use crate::table;

#[derive(clap::Args)]
pub struct Args {
    /// Recording (CSV with the columns `simulate` writes; at least those the analysis needs).
    pub recording: PathBuf,
    #[command(flatten)]
    pub config: ConfigArgs,
    #[command(flatten)]
    pub human: HumanArgs,
    /// Start-up transient to skip, in seconds (default: the configuration's, 20 s, but at most a quarter of a
    /// shorter recording).
    #[arg(long)]
    pub transient: Option<f64>,
    /// JSON summary to write.
    #[arg(long, value_name = "FILE.json")]
    pub json: Option<PathBuf>,
    /// JSON of the cycle-averaged curves (mean and SD over 0-100 % of the cycle) to write.
    #[arg(long)]
    pub curves_json: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<()> {
    let sidecar = crate::config_arg::sidecar(&args.recording);
    let config = args.config.load_or(sidecar.exists().then_some(sidecar.as_path()))?;
    let rec = ecowalker_io::recording_csv::read(&args.recording)?;
    let model = Model::from_config(&config);
    let transient = args.transient.unwrap_or_else(|| analysis::default_transient_s(config.protocol.transient_s, &rec));
    let human = args.human.load()?;
    let mut a = analysis::analyze(&rec, &model, transient)
        .with_context(|| format!("analysing {}", args.recording.display()))?;
    ecowalker_model::human::add_likeness(&mut a, &model, human.reference());
    // A recording shows a fall as the hip below the fall height.
    let z = rec.get(channels::TRUNK_Z).ok();
    let t = rec.get(channels::TIME)?;
    let fall = z.and_then(|z| z.iter().position(|&v| v < config.protocol.fall_hip_height_m));
    let outcome = match fall {
        Some(i) => Outcome::Fell { t: t[i], hip_height: z.map_or(f64::NAN, |z| z[i]) },
        None => Outcome::Walked,
    };
    table::print(&config, &a.summary, &human)?;
    if let Some(path) = &args.json {
        let duration = t[t.len() - 1] - t[0];
        write_json(path, &table::summary_json(&config, &outcome, duration, Some(&a.summary), None))?;
    }
    if let Some(path) = &args.curves_json {
        write_json(path, &a.curves)?;
    }
    Ok(())
}
