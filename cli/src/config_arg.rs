//! `--config NAME|FILE.json` and `--set NAME=VALUE`: the configuration a command runs with.

use std::path::Path;

use anyhow::{Context, Result};
use clap::Args as ClapArgs;
use ecowalker_model::{Config, presets};

/// Configuration selection shared by the commands.
#[derive(ClapArgs, Debug, Clone)]
pub struct ConfigArgs {
    /// A paper configuration (gas-sol, sol, gas) or a JSON file (whole, or partial with "base": "sol").
    #[arg(long, default_value = "gas-sol")]
    pub config: String,
    /// Override one parameter, e.g. --set springs.k_sol_n_per_mm=5.0 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub sets: Vec<String>,
}

impl ConfigArgs {
    pub fn load(&self) -> Result<Config> {
        let base = if presets::preset_json(&self.config).is_some() {
            presets::preset(&self.config)?
        } else if self.config.ends_with(".json") || Path::new(&self.config).exists() {
            let text = std::fs::read_to_string(&self.config)
                .with_context(|| format!("cannot read configuration file {}", self.config))?;
            presets::from_json_str(&text).with_context(|| format!("in configuration file {}", self.config))?
        } else {
            return Err(ecowalker_model::ConfigError::UnknownPreset(self.config.clone()).into());
        };
        Ok(presets::apply_overrides(&base, &self.sets)?)
    }
}
