//! The paper's three configurations walked under the paper's protocol, once per `figures` run:
//! several tables show them (results, Table IV's errors, the tuning table's paper column).

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use anyhow::{Context, Result};
use ecowalker_model::presets;
use ecowalker_sweep::evaluate::{Evaluation, evaluate};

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
