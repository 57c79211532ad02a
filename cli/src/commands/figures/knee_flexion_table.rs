//! docs/results.md's comparison of active and passive knee flexion initiation: what `ecowalker
//! compare` prints for the three configurations, with their full robustness sets (588 walks), as
//! Markdown.

use anyhow::Result;
use ecowalker_sweep::robustness::SetOptions;
use ecowalker_sweep::schedule_comparison::{self, Options};

use crate::commands::compare;

pub fn table() -> Result<String> {
    let human = super::human_table::reference()?;
    let options = Options {
        configs: ["gas-sol", "sol", "gas"].map(String::from).into(),
        schedule: "passive-knee-flexion".into(),
        robustness: SetOptions::default(),
        threads: 0,
    };
    let comparisons = schedule_comparison::compare(&options, Some(&human), &|_| {}).map_err(anyhow::Error::msg)?;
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
    t.push('\n');
    if failing.is_empty() {
        t.push_str("Every robustness case walks.\n");
    } else {
        t.push_str("The robustness cases that do not walk:\n\n");
        t.push_str(&failing.join("\n"));
        t.push('\n');
    }
    Ok(t)
}

/// The tuned knee schedule of `sweeps/tuned/` (what `ecowalker tune --parameters knee-schedule`
/// wrote), relative to the repository.
pub const TUNED: &str = "sweeps/tuned/tuned-gas-sol-knee-schedule-cot.json";

/// GAS+SOL's knee schedule tuned for CoT, walked now beside the built-in schedule and the paper's
/// controller, with its window and its robustness set (about 300 walks).
pub fn tuned(root: &std::path::Path) -> Result<String> {
    use anyhow::Context;
    use ecowalker_model::{keys, presets};
    use ecowalker_sweep::evaluate::evaluate;
    use ecowalker_sweep::robustness;
    use ecowalker_sweep::tuning::KNEE_SCHEDULE_BOUNDS;

    let path = root.join(TUNED);
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let tuned = presets::from_json_str(&text).with_context(|| format!("{}", path.display()))?;
    let mut t = String::from(
        "| GAS+SOL | window [cycle] | kp, kd factors | speed [m/s] | CoT | amplification | robustness cases that walk |\n",
    );
    t.push_str("|---|---|---|---|---|---|---|\n");
    for (label, config) in [
        ("the paper's controller", presets::preset("gas-sol")?),
        ("passive-knee-flexion", presets::preset("passive-knee-flexion")?),
        ("tuned for CoT", tuned),
    ] {
        let v = KNEE_SCHEDULE_BOUNDS.iter().map(|b| keys::get(&config, b.key)).collect::<Result<Vec<f64>, _>>()?;
        let window = if v[0] == v[1] { "none".to_string() } else { format!("{:.3}-{:.3}", v[0], v[1]) };
        let factors = if v[0] == v[1] { "-".to_string() } else { format!("{:.2}, {:.2}", v[2], v[3]) };
        let e = evaluate(&config);
        let s = e.forward_summary().with_context(|| format!("{label} does not walk"))?;
        let cases = robustness::cases(&config, &SetOptions::default()).map_err(anyhow::Error::msg)?;
        let results = robustness::run(&config, &cases, 0, &|_| {}).map_err(anyhow::Error::msg)?;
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
