//! A candidate's walks: each base configuration with the candidate's values, walked and checked
//! against the hard constraints (walks forwards without falling, no swing-foot contact, and the
//! same at the other physics steps and from the perturbed starts). A candidate that breaks one is
//! failed with the reason, never scored as a walk.

use ecowalker_model::analysis::Curves;
use ecowalker_model::{Config, keys};

use super::spec::{Calibration, SearchProtocol};
use super::targets::{self, Loaded};
use crate::evaluate::{Evaluation, PointOutcome, evaluate_with_curves};

/// A failed candidate's score: above any walk's (the squared residuals of a walk that comes near
/// the targets are of order 1), plus the number of checks it failed, so that the search still
/// moves from worse failures to lesser ones.
pub const FAILED_SCORE: f64 = 1e6;

/// What a candidate gave.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The term values (targets::terms' order).
    pub values: Vec<Option<f64>>,
    /// The first broken constraint, in words; None when every check passed.
    pub failed: Option<String>,
    /// Every check's result ([`check_names`]' order): [`PASSED`], [`SKIPPED`] (an earlier check
    /// broke, or the sensitivities' walks, which take none) or why it broke.
    pub checks: Vec<String>,
    pub checks_failed: usize,
    pub score: f64,
    pub wall_time_s: f64,
    /// The main walks (one per base configuration).
    pub walks: Vec<(Evaluation, Option<Curves>)>,
}

/// A check's result when it passed, and when it was not walked.
pub const PASSED: &str = "ok";
pub const SKIPPED: &str = "skipped";

/// The hard constraints' checks, in order: each base configuration's walk (forwards, no fall, a
/// gait, no swing-foot contact when asked), every term a number, then per base configuration each
/// other physics step and each perturbed start.
pub fn check_names(cal: &Calibration) -> Vec<String> {
    let c = &cal.spec.constraints;
    let mut names: Vec<String> = cal.spec.configs.iter().map(|n| format!("{n} walks")).collect();
    names.push("figures are numbers".into());
    for n in &cal.spec.configs {
        names.extend(c.other_physics_dt_s.iter().map(|dt| format!("{n} at a {} ms step", dt * 1e3)));
        names.extend((1..=c.perturbed_starts).map(|k| format!("{n} from perturbed start {k}")));
    }
    names
}

/// `base` with the fitted `values` (the spec's parameter order; None: as it is) and, if given, the
/// search's protocol instead of its own.
pub fn configure(
    cal: &Calibration,
    base: &Config,
    values: Option<&[f64]>,
    protocol: Option<SearchProtocol>,
) -> Result<Config, String> {
    let mut c = match values {
        Some(values) => {
            let sets: Vec<(&str, f64)> =
                cal.spec.parameters.iter().zip(values).map(|(p, v)| (p.key.as_str(), *v)).collect();
            keys::with_values(base, &sets).map_err(|e| e.to_string())?
        }
        None => base.clone(),
    };
    // `with_values` validated the values; the search's protocol is checked here.
    if let Some(p) = protocol {
        c.protocol.duration_s = p.duration_s;
        c.protocol.transient_s = p.transient_s;
        c.validate().map_err(|e| e.to_string())?;
    }
    Ok(c)
}

/// Why `e` (the walk of `label`) breaks a constraint, if it does.
/// Walks per candidate that passes every check: one per check but "figures are numbers".
pub fn walks_per_candidate(cal: &Calibration) -> usize {
    check_names(cal).len() - 1
}

fn broken(e: &Evaluation, label: &str, no_swing_contact: bool) -> Option<String> {
    match e.outcome {
        PointOutcome::Fell | PointOutcome::Diverged => {
            return Some(format!("{label} {} at {:.1} s", e.outcome.name(), e.fall_time_s.unwrap_or(0.0)));
        }
        PointOutcome::NoGait => return Some(format!("{label}: no gait")),
        PointOutcome::Walked => {}
    }
    let s = e.summary.as_ref()?;
    if s.speed_mps <= 0.0 {
        return Some(format!("{label} walks backwards ({:.2} m/s)", s.speed_mps));
    }
    if no_swing_contact && let Some(n) = s.swing_clearance.map(|c| c.contacts).filter(|n| *n > 0) {
        return Some(format!("{label}: its swing foot touches the ground {n} times"));
    }
    None
}

/// Walks the candidate `values` (None: the base configurations as they are): the main walks (the
/// search's protocol, or each base's own with `protocol` None), their terms, and, if they pass,
/// the extra checks (`checks`: false skips them, for the sensitivities).
pub fn walk(
    cal: &Calibration,
    loaded: &Loaded,
    values: Option<&[f64]>,
    protocol: Option<SearchProtocol>,
    checks: bool,
) -> Outcome {
    let started = std::time::Instant::now();
    let terms = &loaded.terms;
    let human_config = loaded.human.as_ref().map(|(h, _)| cal.base_index(&h.config));
    let c = &cal.spec.constraints;
    let names = check_names(cal);
    let mut results: Vec<String> = vec![SKIPPED.to_string(); names.len()];
    let verdict = |why: Option<String>| why.unwrap_or_else(|| PASSED.to_string());
    let mut walks = Vec::new();
    let mut configs = Vec::new();
    for (i, base) in cal.bases.iter().enumerate() {
        match configure(cal, base, values, protocol) {
            Ok(config) => {
                let human = if human_config == Some(i) { loaded.human.as_ref().map(|(_, r)| r) } else { None };
                let (e, curves) = evaluate_with_curves(&config, human);
                results[i] = verdict(broken(&e, &cal.spec.configs[i], c.no_swing_contact));
                walks.push((e, curves));
                configs.push(Some(config));
            }
            Err(e) => {
                results[i] = format!("{}: {e}", cal.spec.configs[i]);
                walks.push((invalid(), None));
                configs.push(None);
            }
        }
    }
    let n = cal.bases.len();
    let values_now = targets::values(cal, loaded, &walks);
    let walked = results[..n].iter().all(|r| r == PASSED);
    if walked {
        results[n] =
            verdict(values_now.iter().position(Option::is_none).map(|k| format!("{} is not a number", terms[k].name)));
    }
    if walked && results[n] == PASSED && checks {
        let mut at = n + 1;
        for (i, config) in configs.iter().enumerate() {
            let Some(config) = config else { continue };
            let name = &cal.spec.configs[i];
            for dt in &c.other_physics_dt_s {
                let mut other = config.clone();
                other.protocol.physics_dt_s = *dt;
                let e = crate::evaluate::evaluate(&other);
                results[at] = verdict(broken(&e, &format!("{name} at a {} ms step", dt * 1e3), c.no_swing_contact));
                at += 1;
            }
            for k in 0..c.perturbed_starts {
                let start = crate::robustness::perturbed_start(config, c.seed, k);
                let label = format!("{name} from perturbed start {}", k + 1);
                results[at] = match keys::with_values(config, &start) {
                    Ok(pushed) => verdict(broken(&crate::evaluate::evaluate(&pushed), &label, c.no_swing_contact)),
                    Err(e) => format!("{label}: {e}"),
                };
                at += 1;
            }
        }
    }
    let failures: Vec<&String> = results.iter().filter(|r| *r != PASSED && *r != SKIPPED).collect();
    let score = if failures.is_empty() {
        targets::score(terms, &values_now).unwrap_or(FAILED_SCORE)
    } else {
        FAILED_SCORE + failures.len() as f64
    };
    Outcome {
        values: values_now,
        checks_failed: failures.len(),
        failed: failures.first().map(|f| f.to_string()),
        checks: results,
        score,
        wall_time_s: started.elapsed().as_secs_f64(),
        walks,
    }
}

fn invalid() -> Evaluation {
    Evaluation {
        outcome: PointOutcome::NoGait,
        fall_time_s: None,
        simulated_s: 0.0,
        summary: None,
        analysis_error: Some("invalid configuration".into()),
        wall_time_s: 0.0,
    }
}
