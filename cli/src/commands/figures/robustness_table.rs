//! The README's robustness table: the full robustness set of each paper configuration (what
//! `ecowalker robustness` walks: 15 frictions, 20 perturbed starts of seed 1, 54 assumed-parameter
//! changes, 2 steps), walked now, with every case that does not walk listed.

use anyhow::Result;
use ecowalker_sweep::robustness::{self, Family};

const CONFIGS: [&str; 3] = ["gas-sol", "sol", "gas"];

pub fn table() -> Result<String> {
    let mut t = String::from("| | friction | starts | parameters | steps | all |\n|---|---|---|---|---|---|\n");
    let mut failing = Vec::new();
    for c in CONFIGS {
        let results = super::paper_walks::robustness(c)?;
        let cell = |f: Family| {
            let (ok, n) = robustness::tally(&results, f);
            format!("{ok}/{n}")
        };
        let all = results.iter().filter(|r| r.walks).count();
        let name = c.to_uppercase().replace('-', "+");
        t.push_str(&format!(
            "| {name} | {} | {} | {} | {} | {all}/{} |\n",
            cell(Family::Friction),
            cell(Family::Start),
            cell(Family::Parameter),
            cell(Family::Step),
            results.len()
        ));
        for r in results.iter().filter(|r| !r.walks) {
            let why = match (r.fall_time_s, r.speed_mps, r.swing_contacts) {
                (Some(t), ..) => format!("{} at {t:.0} s", r.outcome),
                (None, Some(v), _) if v <= 0.0 => format!("walks backwards ({v:.2} m/s)"),
                (None, _, Some(n)) if n > 0 => format!("its swing foot touches the ground {n} times"),
                _ => r.outcome.replace('_', " "),
            };
            failing.push(format!("- {name}, {}: {why}", r.case.label));
        }
    }
    t.push_str(&not_walking(&failing));
    Ok(t)
}

/// The paragraph under a robustness tally: every case walks, or the list of `failing` (Markdown
/// list items).
pub(super) fn not_walking(failing: &[String]) -> String {
    if failing.is_empty() {
        "\nEvery case walks.\n".into()
    } else {
        format!("\nThe cases that do not walk:\n\n{}\n", failing.join("\n"))
    }
}
