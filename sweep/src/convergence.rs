//! The step-convergence study: each configuration walked at several physics steps, with speed,
//! cost of transport and their change from each step to the next finer one (the README's evidence
//! for the default step; `ecowalker figures --table step` and `examples/convergence.rs` print it).

use ecowalker_model::presets;

use crate::evaluate::evaluate;
use rayon::prelude::*;

/// One walk of the study.
#[derive(Debug, Clone)]
pub struct StepRow {
    pub config: String,
    pub dt_s: f64,
    pub outcome: &'static str,
    pub speed_mps: Option<f64>,
    pub cot_total: Option<f64>,
    /// Relative change of speed and CoT to the walk at half this step, if there is one.
    pub halving_change: Option<(f64, f64)>,
    /// Wall time of the walk and its analysis, s.
    pub wall_s: f64,
}

/// Walks every configuration of `configs` at every step of `steps_s` (coarsest first in the
/// result), `duration_s` each, with `extra` overrides, on `threads` threads (0 = every core).
pub fn study(
    configs: &[String],
    steps_s: &[f64],
    duration_s: f64,
    extra: &[String],
    threads: usize,
) -> Result<Vec<StepRow>, String> {
    let mut steps = steps_s.to_vec();
    steps.sort_by(|a, b| b.total_cmp(a));
    let cases: Vec<(String, f64)> = configs.iter().flat_map(|n| steps.iter().map(move |&d| (n.clone(), d))).collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| e.to_string())?;
    let mut rows: Vec<StepRow> = pool.install(|| {
        cases.par_iter().map(|(name, dt)| walk(name, *dt, duration_s, extra)).collect::<Result<Vec<_>, String>>()
    })?;
    for i in 0..rows.len() {
        let finer = rows.iter().find(|r| r.config == rows[i].config && r.dt_s * 2.0 == rows[i].dt_s);
        let change = match (finer, rows[i].speed_mps, rows[i].cot_total) {
            (Some(f), Some(v), Some(c)) => {
                f.speed_mps.zip(f.cot_total).map(|(fv, fc)| ((v / fv - 1.0).abs(), (c / fc - 1.0).abs()))
            }
            _ => None,
        };
        rows[i].halving_change = change;
    }
    Ok(rows)
}

fn walk(name: &str, dt: f64, duration: f64, extra: &[String]) -> Result<StepRow, String> {
    let base = presets::preset(name).map_err(|e| e.to_string())?;
    let mut sets = vec![format!("protocol.physics_dt_s={dt}"), format!("protocol.duration_s={duration}")];
    sets.extend(extra.iter().cloned());
    let c = presets::apply_overrides(&base, &sets).map_err(|e| e.to_string())?;
    let e = evaluate(&c);
    Ok(StepRow {
        config: name.to_string(),
        dt_s: dt,
        outcome: e.outcome.name(),
        speed_mps: e.summary.as_ref().map(|s| s.speed_mps),
        cot_total: e.summary.as_ref().map(|s| s.cot_total),
        halving_change: None,
        wall_s: e.wall_time_s,
    })
}
