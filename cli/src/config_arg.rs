//! `--config NAME|FILE.json` and `--set NAME=VALUE`: the configuration a command runs with.

use std::path::Path;

use anyhow::{Context, Result};
use clap::Args as ClapArgs;
use ecowalker_model::{Config, presets};

/// Configuration selection shared by the commands.
#[derive(ClapArgs, Debug, Clone)]
pub struct ConfigArgs {
    /// A paper configuration (gas-sol, sol, gas), one with a built-in gain schedule
    /// (sol+passive-knee-flexion; passive-knee-flexion alone is gas-sol's) or a JSON file (whole,
    /// or partial with "base": "sol"). Default: gas-sol (for `analyze`: the configuration saved beside the recording, if any).
    #[arg(long)]
    pub config: Option<String>,
    /// Override one parameter, e.g. --set springs.k_sol_n_per_mm=5.0 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub sets: Vec<String>,
}

impl ConfigArgs {
    /// The configuration: `--config`, else `fallback` if given, else gas-sol; then the `--set`s.
    pub fn load_or(&self, fallback: Option<&Path>) -> Result<Config> {
        let name = match (&self.config, fallback) {
            (Some(name), _) => name.clone(),
            (None, Some(path)) => path.display().to_string(),
            (None, None) => "gas-sol".to_string(),
        };
        let base = if presets::is_builtin(&name) {
            presets::preset(&name)?
        } else if name.ends_with(".json") || Path::new(&name).exists() {
            let text = std::fs::read_to_string(&name)
                .map_err(|e| crate::bad_input!("cannot read configuration file {name}: {e}"))?;
            presets::from_json_str(&text).with_context(|| format!("in configuration file {name}"))?
        } else {
            return Err(ecowalker_model::ConfigError::UnknownPreset(name).into());
        };
        Ok(presets::apply_overrides(&base, &self.sets)?)
    }

    pub fn load(&self) -> Result<Config> {
        self.load_or(None)
    }
}

/// Where `simulate` saves the configuration of a recording: `run.csv` -> `run.config.json`.
pub fn sidecar(recording: &Path) -> std::path::PathBuf {
    recording.with_extension("config.json")
}
