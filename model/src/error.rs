//! Error types of the model library. A leaf: what a message needs travels inside the error.

use thiserror::Error;

/// Why a configuration could not be built.
#[derive(Debug, Error)]
pub enum ConfigError {
    #[error(
        "unknown configuration `{0}` (known: gas-sol, sol, gas, each with a gain schedule as `sol+passive-knee-flexion` (alone: over gas-sol), or a path to a .json file)"
    )]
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

/// A generalised velocity beyond this (m/s or rad/s) means the integration blew up: finite, but not
/// physics (the fastest joint of a walk turns at tens of rad/s). Defined with the error it names.
pub const DIVERGED_RATE: f64 = 1e4;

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
        "the state diverged at t = {t} s (a generalised velocity of {rate:.3e} exceeds {DIVERGED_RATE} m/s or rad/s: physics step too coarse for the stiffness?)"
    )]
    Diverged { t: f64, rate: f64 },
}

/// Why saved state bytes could not be read back.
#[derive(Debug, Error, Clone, Copy, PartialEq, Eq)]
pub enum StateBytesError {
    #[error("saved state is truncated")]
    Truncated,
    #[error("saved state has an invalid active set")]
    ActiveSet,
    #[error("saved state is corrupt (a previous-step flag other than 0 or 1)")]
    Flag,
    #[error("saved state is not finite")]
    NonFinite,
}
