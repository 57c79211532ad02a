//! The README's human-likeness table: the three paper configurations and the human-likeness tuned
//! file of `sweeps/tuned/` walked under the paper's protocol and compared with the human reference
//! walk (docs/human.md), beside the human's own figures.

use std::path::Path;

use anyhow::{Context, Result};
use ecowalker_io::human_data;
use ecowalker_model::human::HumanReference;
use ecowalker_model::{Config, Model, presets};
use ecowalker_sweep::evaluate::{PointOutcome, evaluate_against};

/// The tuned file the table shows beside the paper's three, relative to the repository.
pub const TUNED: &str = "sweeps/tuned/tuned-gas-sol-human-likeness.json";

/// The human reference, from the per-user data folder (fetched there on first use).
pub(super) fn reference() -> Result<HumanReference> {
    Ok(human_data::load_reference(
        &crate::human_arg::fetched_reference()?,
        human_data::TOOLKIT_SUBJECT_MASS_KG,
        ecowalker_model::human::CUTOFF_HZ,
    )?)
}

/// The Markdown table.
pub fn table(root: &Path) -> Result<String> {
    let human = reference()?;
    let tuned_path = root.join(TUNED);
    let tuned = presets::from_json_str(
        &std::fs::read_to_string(&tuned_path).with_context(|| format!("reading {}", tuned_path.display()))?,
    )
    .with_context(|| format!("{}", tuned_path.display()))?;
    let mut configs: Vec<(String, Config)> = ["gas-sol", "sol", "gas"]
        .iter()
        .map(|c| Ok((c.to_uppercase().replace('-', "+"), presets::preset(c)?)))
        .collect::<Result<_>>()?;
    configs.push(("GAS+SOL, CPG tuned for human-likeness".into(), tuned));
    let walks: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = configs.iter().map(|(_, c)| s.spawn(|| evaluate_against(c, Some(&human)))).collect();
        handles.into_iter().map(|h| h.join().expect("a walk panicked")).collect()
    });
    let mut t = String::from(
        "| configuration | hip RMS [deg] | knee RMS [deg] | ankle RMS [deg] | ankle power RMS [W/kg] | \
         stance loop overlap | human-likeness error | push-off peak [W/kg] | at [% cycle] | toe-off [% cycle] |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for ((name, config), e) in configs.iter().zip(&walks) {
        let mass = Model::from_config(config).total_mass_kg();
        match (e.outcome, e.summary.as_ref().and_then(|s| s.human_likeness.map(|h| (s, h)))) {
            (PointOutcome::Walked, Some((s, h))) => t.push_str(&format!(
                "| {name} | {:.1} | {:.1} | {:.1} | {:.2} | {:.2} | {:.3} | {:.2} | {:.0} | {:.1} |\n",
                h.hip_rms_deg,
                h.knee_rms_deg,
                h.ankle_rms_deg,
                h.ankle_power_rms_w_per_kg,
                h.phase_overlap,
                h.error,
                s.positive_ankle_power_peak_w / mass,
                s.positive_ankle_power_peak_percent,
                s.toe_off_percent
            )),
            (outcome, _) => t.push_str(&format!("| {name} | {} | | | | | | | | |\n", outcome.name())),
        }
    }
    let f = &human.figures;
    t.push_str(&format!(
        "| human ({} cycles, {} kg) | 0 | 0 | 0 | 0 | 1 | 0 | {:.2} | {:.0} | {:.1} |\n",
        human.cycles,
        human.body_mass_kg,
        f.positive_ankle_power_peak_w_per_kg,
        f.positive_ankle_power_peak_percent,
        human.toe_off_percent
    ));
    Ok(t)
}
