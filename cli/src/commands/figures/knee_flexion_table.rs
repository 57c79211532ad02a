//! docs/results.md's comparison of active and passive knee flexion initiation: what `ecowalker
//! compare` prints for the three configurations, with their full robustness sets (588 walks, the
//! paper configurations' shared with the robustness table), as Markdown; and the tuned knee
//! schedule beside them.

use anyhow::Result;
use ecowalker_model::presets;
use ecowalker_sweep::evaluate::evaluate_against;
use ecowalker_sweep::schedule_comparison::{self, Comparison};

use crate::commands::compare;

pub fn table() -> Result<String> {
    let human = super::human_table::reference()?;
    let mut comparisons = Vec::new();
    for c in ["gas-sol", "sol", "gas"] {
        let arm = |name: &str| -> Result<schedule_comparison::Arm> {
            let config = presets::preset(name)?;
            let e = evaluate_against(&config, Some(&human));
            Ok(schedule_comparison::arm(&config, &e, &super::paper_walks::robustness(name)?))
        };
        let (active, passive) = (arm(c)?, arm(&format!("{c}+passive-knee-flexion"))?);
        comparisons.push(Comparison { configuration: c.to_string(), active, passive });
    }
    let rows = compare::cells(&comparisons);
    let mut t = String::new();
    for (i, row) in rows.iter().enumerate() {
        t.push_str(&format!("| {} |\n", row.join(" | ")));
        if i == 0 {
            t.push_str(&format!("|{}\n", "---|".repeat(row.len())));
        }
    }
    let failing: Vec<String> = comparisons
        .iter()
        .flat_map(|c| [&c.active, &c.passive])
        .filter(|a| !a.robustness_failures.is_empty())
        .map(|a| format!("- {}: {}", a.config, a.robustness_failures.join("; ")))
        .collect();
    t.push_str(&super::robustness_table::not_walking(&failing));
    Ok(t)
}

/// The tuned knee schedule of `sweeps/tuned/` (what `ecowalker tune --parameters knee-schedule`
/// wrote), relative to the repository.
pub const TUNED: &str = "sweeps/tuned/tuned-gas-sol-knee-schedule-cot.json";

/// GAS+SOL's knee schedule tuned for CoT, walked now beside the built-in schedule and the paper's
/// controller, with its window and its robustness set (about 300 walks).
pub fn tuned(root: &std::path::Path) -> Result<String> {
    use anyhow::Context;
    use ecowalker_model::keys;
    use ecowalker_sweep::evaluate::evaluate;
    use ecowalker_sweep::robustness::{self, SetOptions};
    use ecowalker_sweep::tuning::KNEE_SCHEDULE_BOUNDS;

    let path = root.join(TUNED);
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let tuned = presets::from_json_str(&text).with_context(|| format!("{}", path.display()))?;
    let mut t = String::from(
        "| GAS+SOL | window [cycle] | kp, kd factors | speed [m/s] | CoT | amplification | robustness cases that walk |\n",
    );
    t.push_str("|---|---|---|---|---|---|---|\n");
    // The built-in two's robustness sets are the knee flexion table's (walked once a run).
    for (label, name, config) in [
        ("the paper's controller", Some("gas-sol"), presets::preset("gas-sol")?),
        (
            "passive-knee-flexion",
            Some("gas-sol+passive-knee-flexion"),
            presets::preset("gas-sol+passive-knee-flexion")?,
        ),
        ("tuned for CoT", None, tuned),
    ] {
        let v = KNEE_SCHEDULE_BOUNDS.iter().map(|b| keys::get(&config, b.key)).collect::<Result<Vec<f64>, _>>()?;
        let window = if v[0] == v[1] { "none".to_string() } else { format!("{:.3}-{:.3}", v[0], v[1]) };
        let factors = if v[0] == v[1] { "-".to_string() } else { format!("{:.2}, {:.2}", v[2], v[3]) };
        let e = evaluate(&config);
        let s = e.forward_summary().with_context(|| format!("{label} does not walk"))?;
        let results = match name {
            Some(name) => super::paper_walks::robustness(name)?,
            None => robustness::run(
                &config,
                &robustness::cases(&config, &SetOptions::default()).map_err(anyhow::Error::msg)?,
                0,
                &|_| {},
            )
            .map_err(anyhow::Error::msg)?,
        };
        t.push_str(&format!(
            "| {label} | {window} | {factors} | {:.3} | {:.3} | {:.2} | {}/{} |\n",
            s.speed_mps,
            s.cot_total,
            s.ankle_power_amplification,
            results.iter().filter(|r| r.walks).count(),
            results.len()
        ));
    }
    Ok(t)
}
