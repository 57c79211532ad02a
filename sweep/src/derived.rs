//! Sweep parameters that are not configuration keys but set two of them together: the SOL-GAS
//! split of the ankle's spring stiffness, the axes of the paper's "stiffness ratio" question.
//!
//! - `ankle.k_total_n_per_mm` = k_SOL + k_GAS, N/mm;
//! - `ankle.sol_fraction` = k_SOL / (k_SOL + k_GAS), in [0, 1] (1 = SOL only, 0 = GAS only).
//!
//! Either may be swept alone (the other is the base configuration's). Both springs act on the ankle
//! through pulleys of the same radius in the paper's robot, so this split is also the split of the
//! ankle's rotational stiffness.

use ecowalker_model::{Config, key_path};

use crate::error::SpecError;

pub const K_TOTAL: &str = "ankle.k_total_n_per_mm";
pub const SOL_FRACTION: &str = "ankle.sol_fraction";
const K_SOL: &str = key_path!(springs.k_sol_n_per_mm);
const K_GAS: &str = key_path!(springs.k_gas_n_per_mm);

fn is_derived(p: &str) -> bool {
    p == K_TOTAL || p == SOL_FRACTION
}

/// A derived parameter excludes setting or sweeping the two stiffnesses it determines.
pub fn check<'a>(parameters: &[String], fixed: impl Iterator<Item = &'a str>) -> Result<(), SpecError> {
    let Some(derived) = parameters.iter().find(|p| is_derived(p)) else {
        return Ok(());
    };
    let fixed: Vec<&str> = fixed.collect();
    for direct in [K_SOL, K_GAS] {
        if parameters.iter().any(|p| p == direct) {
            return Err(SpecError::contradiction(direct, &format!("is swept together with {derived}, which sets it")));
        }
        if fixed.contains(&direct) {
            return Err(SpecError::contradiction(
                direct,
                &format!("is fixed in `set` but {derived} is swept, which sets it"),
            ));
        }
    }
    Ok(())
}

/// The configuration keys and values of one point.
pub fn to_config_values(base: &Config, parameters: &[String], values: &[f64]) -> Result<Vec<(String, f64)>, SpecError> {
    let mut out = Vec::with_capacity(parameters.len() + 1);
    let s = &base.springs;
    let mut total = s.k_sol_n_per_mm + s.k_gas_n_per_mm;
    let mut fraction = if total > 0.0 { s.k_sol_n_per_mm / total } else { 0.5 };
    let mut any_derived = false;
    for (p, &v) in parameters.iter().zip(values) {
        match p.as_str() {
            K_TOTAL => {
                if v.is_nan() || v < 0.0 {
                    return Err(SpecError::Config { key: K_TOTAL.into(), message: format!("must be >= 0, got {v}") });
                }
                total = v;
                any_derived = true;
            }
            SOL_FRACTION => {
                if !(0.0..=1.0).contains(&v) {
                    return Err(SpecError::Config {
                        key: SOL_FRACTION.into(),
                        message: format!("must be within [0, 1], got {v}"),
                    });
                }
                fraction = v;
                any_derived = true;
            }
            _ => out.push((p.clone(), v)),
        }
    }
    if any_derived {
        out.push((K_SOL.into(), fraction * total));
        out.push((K_GAS.into(), (1.0 - fraction) * total));
    }
    Ok(out)
}
