//! The paper's controller (active knee flexion: the CPG holds the knee through stance) against a
//! gain schedule (by default passive knee flexion initiation) on each configuration: the walk's
//! figures, its gait events and step-to-step transition, its human-likeness, and how many of its
//! robustness cases walk (docs/results.md#active-and-passive-knee-flexion-initiation).

use serde::Serialize;

use ecowalker_model::Config;
use ecowalker_model::analysis::Summary;
use ecowalker_model::human::HumanReference;
use ecowalker_model::presets;

use crate::evaluate::{Evaluation, evaluate_against};
use crate::robustness::{self, CaseResult, SetOptions};

/// One controller on one configuration.
#[derive(Debug, Clone, Serialize)]
pub struct Arm {
    /// The configuration's name (`sol`, `sol+passive-knee-flexion`).
    pub config: String,
    pub outcome: &'static str,
    pub fall_time_s: Option<f64>,
    /// The walk's analysis (`None` when it fell or had no gait).
    pub summary: Option<Summary>,
    /// Robustness cases that walk, of how many.
    pub robustness_walks: usize,
    pub robustness_cases: usize,
    /// The labels of the cases that do not walk.
    pub robustness_failures: Vec<String>,
}

/// The paper's controller and the schedule on one configuration.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    pub configuration: String,
    pub active: Arm,
    pub passive: Arm,
}

/// What to compare.
#[derive(Debug, Clone)]
pub struct Options {
    /// Paper configurations (`gas-sol`, `sol`, `gas`).
    pub configs: Vec<String>,
    /// A built-in schedule (`passive-knee-flexion`).
    pub schedule: String,
    pub robustness: SetOptions,
    /// Worker threads (0 = every core).
    pub threads: usize,
}

/// One arm from its walk `e` and its robustness cases' `results`.
pub fn arm(config: &Config, e: &Evaluation, results: &[CaseResult]) -> Arm {
    Arm {
        config: config.name.clone(),
        outcome: e.outcome.name(),
        fall_time_s: e.fall_time_s,
        summary: e.forward_summary().cloned(),
        robustness_walks: results.iter().filter(|r| r.walks).count(),
        robustness_cases: results.len(),
        robustness_failures: results.iter().filter(|r| !r.walks).map(|r| r.case.label.clone()).collect(),
    }
}

/// How many walks [`compare`] takes: the robustness cases of both arms of each configuration, and
/// each arm's own walk.
pub fn walks(o: &Options) -> Result<usize, String> {
    let mut n = 0;
    for c in &o.configs {
        let base = presets::preset(c).map_err(|e| e.to_string())?;
        n += 2 * (1 + robustness::cases(&base, &o.robustness)?.len());
    }
    Ok(n)
}

/// Walks each configuration with the paper's controller and with the schedule, calling `progress`
/// with the walks done.
pub fn compare(
    o: &Options,
    human: Option<&HumanReference>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Comparison>, String> {
    let done = std::sync::atomic::AtomicUsize::new(0);
    let step = || progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
    let mut out = Vec::new();
    for c in &o.configs {
        if !presets::PRESET_NAMES.contains(&c.as_str()) {
            return Err(format!("`{c}` is not a paper configuration (gas-sol, sol, gas)"));
        }
        let arm = |name: &str| -> Result<Arm, String> {
            let config = presets::preset(name).map_err(|e| format!("{name}: {e}"))?;
            let e = evaluate_against(&config, human);
            step();
            let cases = robustness::cases(&config, &o.robustness)?;
            let results = robustness::run(&config, &cases, o.threads, &|_| step())?;
            Ok(arm(&config, &e, &results))
        };
        let active = arm(c)?;
        let passive = arm(&format!("{c}+{}", o.schedule))?;
        out.push(Comparison { configuration: c.clone(), active, passive });
    }
    Ok(out)
}
