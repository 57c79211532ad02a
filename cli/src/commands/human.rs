//! `ecowalker human`: the human reference walk on its own: its 2D inverse dynamics and its
//! cycle-averaged figures, beside the robot's units (docs/human.md).

use std::path::PathBuf;

use anyhow::Result;
use ecowalker_io::human_data;
use ecowalker_model::Recording;
use ecowalker_model::human::{self, HumanReference};

use crate::output::write_json;

#[derive(clap::Args)]
pub struct Args {
    /// The raw data (GaitAnalysisToolKit's rawdata.txt; default: the per-user data folder's copy,
    /// fetched from PyPI with pip on first use).
    #[arg(long, value_name = "RAWDATA_TXT")]
    pub data: Option<PathBuf>,
    /// Only fetch the reference into the per-user data folder (if it is not there yet) and print
    /// its folder.
    #[arg(long, conflicts_with_all = ["data", "out", "json"])]
    pub fetch: bool,
    /// The subject's body mass, kg (the toolkit's subject: 67.2 kg).
    #[arg(long, default_value_t = human_data::TOOLKIT_SUBJECT_MASS_KG)]
    pub body_mass_kg: f64,
    /// Low-pass cut-off of markers and force plate, Hz (the toolkit's test.m: 6 Hz; its reference
    /// results were made at 4 Hz, docs/human.md).
    #[arg(long, default_value_t = human::CUTOFF_HZ)]
    pub cutoff_hz: f64,
    /// CSV of the inverse dynamics per sample (this project's sign conventions; angles in rad,
    /// moments and forces per kg of body mass).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// JSON of the cycle-averaged reference (curves and figures).
    #[arg(long, value_name = "FILE.json")]
    pub json: Option<PathBuf>,
}

const JOINTS: [&str; 3] = ["hip", "knee", "ankle"];

fn per_sample(id: &human::InverseDynamics) -> Recording {
    let mut names = vec!["time_s".to_string()];
    let mut columns = vec![id.time_s.clone()];
    for (j, name) in JOINTS.iter().enumerate() {
        names.push(format!("{name}_angle_rad"));
        columns.push(id.angle_rad[j].clone());
        names.push(format!("{name}_rate_rad_per_s"));
        columns.push(id.rate_rad_per_s[j].clone());
        names.push(format!("{name}_moment_nm_per_kg"));
        columns.push(id.moment_nm_per_kg[j].clone());
        for (axis, c) in ["x", "y"].iter().enumerate() {
            names.push(format!("{name}_force_{c}_n_per_kg"));
            columns.push(id.force_n_per_kg[j].iter().map(|f| f[axis]).collect());
        }
        names.push(format!("{name}_power_w_per_kg"));
        columns.push(id.power_w_per_kg(j));
    }
    names.push("vertical_ground_force_n_per_kg".into());
    columns.push(id.vertical_force_n_per_kg.clone());
    Recording { names, columns }
}

fn print(r: &HumanReference) -> Result<()> {
    let f = &r.figures;
    outln!("human reference: {}", r.source)?;
    outln!("{:<44} {:>10}", "cycles (initial contact to initial contact)", r.cycles)?;
    outln!("{:<44} {:>10.3}", "stride time [s]", r.stride_time_s)?;
    outln!("{:<44} {:>10.1}", "toe-off [% cycle]", r.toe_off_percent)?;
    outln!("{:<44} {:>10.2}", "ankle push-off peak [W/kg]", f.positive_ankle_power_peak_w_per_kg)?;
    outln!("{:<44} {:>10.0}", "  at [% cycle]", f.positive_ankle_power_peak_percent)?;
    outln!("{:<44} {:>10.2}", "ankle storage peak in stance [W/kg]", f.negative_ankle_power_peak_w_per_kg)?;
    outln!("{:<44} {:>10.0}", "  at [% cycle]", f.negative_ankle_power_peak_percent)?;
    outln!("{:<44} {:>10.2}", "ankle power amplification", f.ankle_power_amplification)?;
    outln!("{:<44} {:>10.1}", "knee flexion at push-off start [deg]", f.knee_at_push_off_start_deg)?;
    outln!("{:<44} {:>10.1}", "ankle DF at knee flexion start [deg]", f.ankle_at_knee_flexion_start_deg)?;
    let span = |v: &[f64]| {
        (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(f64::NEG_INFINITY, f64::max))
    };
    for (name, c) in [
        ("hip flexion", &r.per_kg.hip_deg),
        ("knee flexion", &r.per_kg.knee_deg),
        ("ankle dorsiflexion", &r.per_kg.ankle_deg),
    ] {
        let (lo, hi) = span(&c.mean);
        outln!("{:<44} {:>10}", format!("{name} range [deg]"), format!("{lo:.1} to {hi:.1}"))?;
    }
    Ok(())
}

pub fn run(args: Args) -> Result<()> {
    let path = match args.data {
        Some(p) => p,
        None => crate::human_arg::fetched_reference()?,
    };
    if args.fetch {
        return Ok(outln!("{}", path.parent().unwrap_or(&path).display())?);
    }
    let (id, r) = human_data::analyse(&path, args.body_mass_kg, args.cutoff_hz)?;
    if let Some(csv) = &args.out {
        ecowalker_io::recording_csv::write(&per_sample(&id), csv)?;
    }
    print(&r)?;
    if let Some(json) = &args.json {
        write_json(json, &r)?;
    }
    Ok(())
}
