//! The paper's three configurations walked under the paper's protocol, and the built-in
//! configurations' robustness sets, once per `figures` run: several tables show them (results,
//! Table IV's errors, the tuning table's paper column; robustness, knee flexion, schedule tuning).

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use anyhow::{Context, Result};
use ecowalker_model::presets;
use ecowalker_sweep::evaluate::{Evaluation, evaluate};
use ecowalker_sweep::robustness::{self, CaseResult, SetOptions};

/// The paper's configuration `name` walked and analysed as `sweep` and `tune` do (the first call
/// walks it; later ones reuse the walk).
pub fn preset(name: &str) -> Result<Evaluation> {
    static WALKS: OnceLock<Mutex<HashMap<String, Evaluation>>> = OnceLock::new();
    let walks = WALKS.get_or_init(Default::default);
    if let Some(e) = walks.lock().unwrap_or_else(|p| p.into_inner()).get(name) {
        return Ok(e.clone());
    }
    let config = presets::preset(name).with_context(|| format!("the preset {name}"))?;
    let e = evaluate(&config);
    walks.lock().unwrap_or_else(|p| p.into_inner()).insert(name.to_string(), e.clone());
    Ok(e)
}

/// The full robustness set (`ecowalker robustness`'s, seed 1) of the built-in configuration `name`
/// walked, once per `figures` run: the robustness, knee flexion and schedule tuning tables share
/// them.
pub fn robustness(name: &str) -> Result<Vec<CaseResult>> {
    static SETS: OnceLock<Mutex<HashMap<String, Vec<CaseResult>>>> = OnceLock::new();
    let sets = SETS.get_or_init(Default::default);
    if let Some(r) = sets.lock().unwrap_or_else(|p| p.into_inner()).get(name) {
        return Ok(r.clone());
    }
    let config = presets::preset(name).with_context(|| format!("the preset {name}"))?;
    let cases = robustness::cases(&config, &SetOptions::default()).map_err(anyhow::Error::msg)?;
    let results = robustness::run(&config, &cases, 0, &|_| {}).map_err(anyhow::Error::msg)?;
    sets.lock().unwrap_or_else(|p| p.into_inner()).insert(name.to_string(), results.clone());
    Ok(results)
}
