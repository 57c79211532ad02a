//! Error types of the model library.

use thiserror::Error;

/// Why a configuration could not be built.
#[derive(Debug, Error)]
pub enum ConfigError {
    #[error("unknown configuration `{0}` (known: gas-sol, sol, gas, or a path to a .json file)")]
    UnknownPreset(String),
    #[error("malformed configuration JSON: {0}")]
    Json(String),
    #[error("configuration key `{path}`: {message}")]
    Field { path: String, message: String },
    #[error("unknown configuration key `{0}`{hint}", hint = did_you_mean(.0))]
    UnknownKey(String),
    #[error("{}", format_ranges(.0))]
    OutOfRange(Vec<(String, String)>),
}

/// " (did you mean `KEY`?)" for the configuration key nearest to `key`, if one is near.
fn did_you_mean(key: &str) -> String {
    crate::presets::nearest_key(key).map_or(String::new(), |k| format!(" (did you mean `{k}`?)"))
}

fn format_ranges(errors: &[(String, String)]) -> String {
    let lines: Vec<String> = errors.iter().map(|(k, w)| format!("`{k}`: {w}")).collect();
    format!("invalid configuration value(s): {}", lines.join("; "))
}

/// Why a recording could not be analysed.
#[derive(Debug, Error, PartialEq)]
pub enum AnalysisError {
    #[error("recording has no column `{0}`")]
    MissingColumn(String),
    #[error("recording column `{name}` has a non-finite value at row {row}")]
    NonFinite { name: String, row: usize },
    #[error("recording time must increase strictly (row {0})")]
    TimeNotIncreasing(usize),
    #[error("recording too short: {0}")]
    TooShort(String),
    #[error("no gait cycles found: {0}")]
    NoCycles(String),
}

/// Why a physics step failed; the state is no longer usable.
#[derive(Debug, Error, Clone, Copy, PartialEq)]
pub enum StepError {
    #[error("the mass matrix stopped being positive definite at t = {t} s (the state diverged)")]
    Singular { t: f64 },
    #[error("the state stopped being finite at t = {t} s (the simulation diverged)")]
    NonFinite { t: f64 },
    #[error("non-finite input at t = {t} s")]
    NonFiniteInput { t: f64 },
    #[error(
        "the state diverged at t = {t} s (a generalised velocity of {rate:.3e} exceeds {} m/s or rad/s: physics step too coarse for the stiffness?)",
        crate::plant::DIVERGED_RATE
    )]
    Diverged { t: f64, rate: f64 },
}
