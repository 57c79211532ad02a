//! The README's stability table: `ecowalker stability` of each paper configuration with its
//! defaults (section at the left oscillator's phase 0, 60 s transient, step 1e-6; the basin's
//! 256-point Sobol set of seed 1), without the picture's grid.

use anyhow::Result;

pub fn table() -> Result<String> {
    ecowalker_sweep::stability::markdown_table(&["gas-sol", "sol", "gas"]).map_err(anyhow::Error::msg)
}

/// The README's example: what `ecowalker stability --config sol` prints (its table; the PNG aside).
pub fn example() -> Result<String> {
    use ecowalker_model::stability::Options;
    use ecowalker_sweep::basin::BasinOptions;
    let config = ecowalker_model::presets::preset("sol")?;
    let r = ecowalker_sweep::stability::analyse(
        &config,
        false,
        &Options::default(),
        &BasinOptions::default(),
        0,
        &|_, _| {},
    )
    .map_err(anyhow::Error::msg)?;
    let text = crate::commands::stability::render(&r);
    Ok(format!("    $ ecowalker stability --config sol --png docs/img/basin-sol.png\n{}", indent(&text)))
}

fn indent(text: &str) -> String {
    text.lines().map(|l| format!("    {l}\n")).collect()
}
