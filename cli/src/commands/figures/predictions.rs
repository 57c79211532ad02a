//! What the model predicts apart from what it was fitted to: every figure the paper states for the
//! three configurations' walks beside the model's, each marked fitted (a target of the search that
//! chose the defaults) or predicted; and that search's view of the adopted defaults: their
//! identifiability and, for each value on a bound of its box, what moving the bound does.

use std::path::Path;

use anyhow::{Context, Result};
use ecowalker_model::{paper, presets};
use ecowalker_sweep::calibration::at_defaults::{self, at_defaults};
use ecowalker_sweep::calibration::identifiability::PINNED;
use ecowalker_sweep::calibration::{spec::Calibration, targets};

const CONFIGS: [&str; 3] = ["gas-sol", "sol", "gas"];

/// The search whose fitted values are the defaults (docs/calibration.md).
pub const DEFAULTS_SEARCH: &str = "sweeps/calibration/twin-rocker-sym.json";

/// The Markdown table of the paper's figures, fitted and predicted (the three paper walks).
pub fn table() -> Result<String> {
    let mut summaries = Vec::new();
    for c in CONFIGS {
        let e = super::paper_walks::preset(c)?;
        summaries.push(e.forward_summary().cloned().with_context(|| format!("{c} does not walk"))?);
    }
    let mut t = String::from("| figure | | GAS+SOL paper | model | SOL paper | model | GAS paper | model |\n");
    t.push_str("|---|---|---|---|---|---|---|---|\n");
    for f in paper::FIGURES {
        t.push_str(&format!("| {} | {} |", f.label, f.standing.name()));
        for (c, s) in CONFIGS.iter().zip(&summaries) {
            let p = paper::results(c).with_context(|| format!("the paper's results of {c}"))?;
            t.push_str(&format!(" {:.*} | {:.*} |", f.digits, (f.paper)(&p), f.model_digits, (f.model)(s)));
        }
        t.push('\n');
    }
    let df = |s: &ecowalker_model::analysis::Summary| s.ankle_at_knee_flexion_start_deg;
    let gas_less = df(&summaries[2]) - (df(&summaries[0]) + df(&summaries[1])) / 2.0;
    t.push_str(&format!(
        "| GAS's ankle DF as the knee starts flexing, less the other two's mean [deg] | predicted | | | | | {:.0} | {gas_less:.1} |\n",
        paper::GAS_KNEE_FLEXION_DF_DIFFERENCE_DEG
    ));
    Ok(t)
}

/// The defaults seen by the search that made them: score, singular values, the combinations it
/// does not pin down, and the values on a bound with what moving it does.
pub fn defaults_fit(root: &Path) -> Result<String> {
    let path = root.join(DEFAULTS_SEARCH);
    let cal = Calibration::read(&path).with_context(|| format!("{}", path.display()))?;
    let loaded = targets::load(&cal, None).map_err(anyhow::Error::msg)?;
    let defaults = presets::preset("gas-sol")?;
    let a = at_defaults(&cal, &loaded, &defaults, 0).map_err(anyhow::Error::msg)?;
    let id = &a.identifiability;
    let mut t = format!(
        "The search's score at the defaults: {:.2} ({}); {} targets, {} parameters.\n\n",
        a.score,
        a.failed.as_deref().map_or("every constraint holds".to_string(), |f| format!("broken: {f}")),
        id.terms.len(),
        id.parameters.len()
    );
    let values: Vec<String> = id.singular_values.iter().map(|s| format!("{s:.3}")).collect();
    t.push_str(&format!("Singular values of the sensitivities (largest first): {}.\n\n", values.join(", ")));
    if id.not_pinned.is_empty() {
        t.push_str(&format!("Every combination moves the targets by at least {PINNED} tolerance over its box.\n\n"));
    } else {
        t.push_str(&format!("Not pinned down (singular value below {PINNED}):\n\n"));
        for n in &id.not_pinned {
            t.push_str(&format!("- {n}\n"));
        }
        t.push('\n');
    }
    if !id.failed_moves.is_empty() {
        t.push_str(&format!("Moves whose walks failed (left out): {}.\n\n", id.failed_moves.join(", ")));
    }
    t.push_str(&format!(
        "| on a bound | default | bound | moved {} of its box beyond | score there | constraints there | past the bound |\n",
        at_defaults::BEYOND
    ));
    t.push_str("|---|---|---|---|---|---|---|\n");
    for b in &a.at_bounds {
        let verdict = match (&b.failed, b.score < a.score) {
            (Some(_), _) => "the gait breaks a constraint",
            (None, true) => "a better score: the targets pull past the bound",
            (None, false) => "a worse score: the fit stays at the bound",
        };
        t.push_str(&format!(
            "| `{}` | {} | {} | {} | {:.2} | {} | {verdict} |\n",
            b.key,
            short(b.value),
            b.bound,
            short(b.moved),
            b.score,
            b.failed.as_deref().unwrap_or("hold")
        ));
    }
    Ok(t)
}

/// Four significant digits (scientific below a thousandth).
fn short(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if x.abs() < 1e-3 {
        return format!("{x:.3e}");
    }
    let scale = 10f64.powi(3 - x.abs().log10().floor() as i32);
    format!("{}", (x * scale).round() / scale)
}
