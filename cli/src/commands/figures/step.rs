//! The README's step table: the three paper configurations walked at 1, 0.5, 0.25 and 0.125 ms
//! (`ecowalker_sweep::convergence`), with the change of speed and CoT when the step is halved; the
//! default step in bold.

use anyhow::Result;
use ecowalker_model::presets;
use ecowalker_sweep::convergence;

pub fn table() -> Result<String> {
    let configs: Vec<String> = presets::PRESET_NAMES.iter().map(|s| s.to_string()).collect();
    let default_dt = presets::preset("gas-sol")?.protocol.physics_dt_s;
    let rows =
        convergence::study(&configs, &[1e-3, 5e-4, 2.5e-4, 1.25e-4], 120.0, &[], 0).map_err(anyhow::Error::msg)?;
    let mut t = String::from(
        "| config | step [ms] | speed [m/s] | CoT | halving changes speed, CoT |\n|---|---|---|---|---|\n",
    );
    for r in rows {
        let bold = |s: String| if r.dt_s == default_dt { format!("**{s}**") } else { s };
        let show = |v: Option<f64>| v.map_or(format!("{} (no gait)", r.outcome), |v| format!("{v:.4}"));
        let change =
            r.halving_change.map_or(String::new(), |(v, c)| bold(format!("{:.2} %, {:.2} %", 100.0 * v, 100.0 * c)));
        t.push_str(&format!(
            "| {} | {} | {} | {} | {change} |\n",
            r.config.to_uppercase().replace('-', "+"),
            bold(format!("{}", r.dt_s * 1e3)),
            show(r.speed_mps),
            show(r.cot_total),
        ));
    }
    Ok(t)
}
