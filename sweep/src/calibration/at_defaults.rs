//! A calibration's view of given values (the model's adopted defaults) rather than of its own
//! optimum: their score and constraints, their identifiability (the sensitivities' singular values
//! at them), and, for each value on a bound of its box, what moving the bound does: the score and
//! the constraints with the value a tenth of the box beyond it (docs/calibration.md).

use serde::Serialize;

use ecowalker_model::{Config, keys};

use super::identifiability::{Identifiability, identifiability};
use super::spec::Calibration;
use super::targets::Loaded;
use super::walks;

/// How close to a bound (in box units) a value sits on it.
pub const ON_BOUND: f64 = 0.005;
/// How far beyond its bound a value on one is moved, in box units.
pub const BEYOND: f64 = 0.1;

/// A value on a bound, and the walk with it moved beyond.
#[derive(Debug, Clone, Serialize)]
pub struct BoundMove {
    pub key: String,
    pub value: f64,
    /// `lower` or `upper`.
    pub bound: &'static str,
    /// The value a tenth of the box beyond the bound.
    pub moved: f64,
    /// The calibration's score there (lower is better; [`walks::FAILED_SCORE`] and more when a
    /// constraint broke).
    pub score: f64,
    /// The first broken constraint there, in words.
    pub failed: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct AtDefaults {
    pub values: Vec<f64>,
    /// Each value's place in its box (0 = lower bound, 1 = upper).
    pub unit: Vec<f64>,
    pub score: f64,
    pub failed: Option<String>,
    pub identifiability: Identifiability,
    pub at_bounds: Vec<BoundMove>,
}

/// `cal`'s view of the values `defaults` gives its parameters.
pub fn at_defaults(
    cal: &Calibration,
    loaded: &Loaded,
    defaults: &Config,
    threads: usize,
) -> Result<AtDefaults, String> {
    let params = &cal.spec.parameters;
    let values: Vec<f64> =
        params.iter().map(|p| keys::get(defaults, &p.key).map_err(|e| e.to_string())).collect::<Result<_, _>>()?;
    let unit: Vec<f64> = params.iter().zip(&values).map(|(p, v)| p.unit(*v)).collect();
    let protocol = Some(cal.spec.protocol);
    let own = walks::walk(cal, loaded, Some(&values), protocol, true);
    let identifiability = identifiability(cal, loaded, &unit, threads);
    let mut at_bounds = Vec::new();
    for (j, p) in params.iter().enumerate() {
        let upper = unit[j] >= 1.0 - ON_BOUND;
        if !(upper || unit[j] <= ON_BOUND) {
            continue;
        }
        let mut moved = values.clone();
        moved[j] = p.extrapolated(if upper { 1.0 + BEYOND } else { -BEYOND });
        let out = walks::walk(cal, loaded, Some(&moved), protocol, true);
        at_bounds.push(BoundMove {
            key: p.key.clone(),
            value: values[j],
            bound: if upper { "upper" } else { "lower" },
            moved: moved[j],
            score: out.score,
            failed: out.failed,
        });
    }
    Ok(AtDefaults { values, unit, score: own.score, failed: own.failed, identifiability, at_bounds })
}
