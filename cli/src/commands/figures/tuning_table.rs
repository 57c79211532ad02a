//! The README's tuning table: each tuned configuration of `sweeps/tuned/` (what `ecowalker tune`
//! wrote) walked now under the paper's protocol from the documented start, beside the paper's CPG
//! on the same robot, with its tuned CPG values and how many of the robustness set's 20 perturbed
//! starts (`ecowalker robustness`, seed 1: held out from the tuning's own starts) it walks from.
//! Walked, not read from the tuning's summary, so the table is stale as soon as the model moves.

use std::path::Path;

use anyhow::{Context, Result};
use ecowalker_model::presets;
use ecowalker_sweep::evaluate::{Evaluation, evaluate};
use ecowalker_sweep::robustness::{self, Family, SetOptions};
use ecowalker_sweep::tuning::BOUNDS;

const CONFIGS: [&str; 3] = ["gas-sol", "sol", "gas"];
const OBJECTIVES: [&str; 2] = ["speed", "cot"];

/// The objective's figure of a walk that did not fall and went forwards.
fn objective(objective: &str, e: &Evaluation) -> Option<f64> {
    let s = e.forward_summary()?;
    Some(if objective == "speed" { s.speed_mps } else { s.cot_total })
}

/// One row's figures, walked.
struct Row {
    paper: Option<f64>,
    tuned: Option<f64>,
    values: Vec<f64>,
    perturbed: (usize, usize),
}

fn row(dir: &Path, config: &str, objective_name: &str) -> Result<Row> {
    let path = dir.join(format!("tuned-{config}-{objective_name}.json"));
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let tuned = presets::from_json_str(&text).with_context(|| format!("{}", path.display()))?;
    let values = BOUNDS.iter().map(|b| ecowalker_model::keys::get(&tuned, b.key)).collect::<Result<Vec<f64>, _>>()?;
    let cases: Vec<_> = robustness::cases(&tuned, &SetOptions::default())
        .map_err(anyhow::Error::msg)?
        .into_iter()
        .filter(|c| c.family == Family::Start)
        .collect();
    let results = robustness::run(&tuned, &cases, 0, &|_| {}).map_err(anyhow::Error::msg)?;
    Ok(Row {
        paper: objective(objective_name, &super::paper_walks::preset(config)?),
        tuned: objective(objective_name, &evaluate(&tuned)),
        values,
        perturbed: robustness::tally(&results, Family::Start),
    })
}

/// The Markdown table of the six tuned configurations in `dir`.
pub fn table(dir: &Path) -> Result<String> {
    let mut t = String::from(
        "| configuration | objective | paper's CPG | tuned | change | perturbed starts walked | tuned f [Hz], D_hip, D_knee, A_hip, A_knee, hip offset, knee offset [deg], hip swing steady |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for config in CONFIGS {
        for objective_name in OBJECTIVES {
            let r = row(dir, config, objective_name)?;
            let (digits, unit) = if objective_name == "speed" { (3, "speed [m/s]") } else { (3, "CoT") };
            let show = |v: Option<f64>| v.map_or("falls".to_string(), |v| format!("{v:.digits$}"));
            let change = match (r.paper, r.tuned) {
                (Some(p), Some(t)) => format!("{:+.0} %", 100.0 * (t - p) / p),
                _ => "-".into(),
            };
            let bound = |i: usize, v: f64| {
                let b = &BOUNDS[i];
                // Within a thousandth of the box: CMA-ES's samples are clipped to it, not set on it.
                let on = (v - b.lo).abs() < 1e-3 * (b.hi - b.lo) || (v - b.hi).abs() < 1e-3 * (b.hi - b.lo);
                if on { format!("{v:.2} (bound)") } else { format!("{v:.2}") }
            };
            let values: Vec<String> = r.values.iter().enumerate().map(|(i, &v)| bound(i, v)).collect();
            t.push_str(&format!(
                "| {} | {unit} | {} | {} | {change} | {} / {} | {} |\n",
                config.to_uppercase().replace('-', "+"),
                show(r.paper),
                show(r.tuned),
                r.perturbed.0,
                r.perturbed.1,
                values.join(", ")
            ));
        }
    }
    Ok(t)
}
