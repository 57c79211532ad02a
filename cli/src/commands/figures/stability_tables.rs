//! The README's stability tables: `ecowalker stability` of each paper configuration with its
//! defaults (section at the left oscillator's phase 0, 60 s transient, step 1e-6; the basin's
//! 256-point Sobol set of seed 1), and SOL's as the command prints it. SOL is analysed once for
//! both, with the picture's grid (which the table does not read).

use std::sync::OnceLock;

use anyhow::Result;
use ecowalker_sweep::stability_study::{Report, markdown_table, paper_reports};

/// The three configurations' reports (SOL's with the grid), once per `figures` run.
fn reports() -> Result<&'static [Report]> {
    static REPORTS: OnceLock<Result<Vec<Report>, String>> = OnceLock::new();
    let r = REPORTS.get_or_init(|| paper_reports(Some("sol")));
    r.as_deref().map_err(|e| anyhow::anyhow!("{e}"))
}

pub fn table() -> Result<String> {
    Ok(markdown_table(reports()?))
}

/// The README's example: what `ecowalker stability --config sol` prints (its table; the PNG aside).
pub fn example() -> Result<String> {
    let sol = &reports()?[1];
    let text = crate::commands::stability::render(sol);
    Ok(format!("    $ ecowalker stability --config sol --png docs/img/basin-sol.png\n{}", indent(&text)))
}

fn indent(text: &str) -> String {
    text.lines().map(|l| format!("    {l}\n")).collect()
}
