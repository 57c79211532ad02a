//! Error types of the model library. A leaf: what a message needs travels inside the error.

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
    /// A path that names no key, with the key nearest to it, if one is near.
    #[error("unknown configuration key `{key}`{}", nearest.as_ref().map_or(String::new(), |k| format!(" (did you mean `{k}`?)")))]
    UnknownKey { key: String, nearest: Option<String> },
    #[error("{}", format_ranges(.0))]
    OutOfRange(Vec<(String, String)>),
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
        "the state diverged at t = {t} s (a generalised velocity of {rate:.3e} exceeds {limit} m/s or rad/s: physics step too coarse for the stiffness?)"
    )]
    Diverged { t: f64, rate: f64, limit: f64 },
}
