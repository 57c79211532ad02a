//! The README's stiffness-map figures: the sweep `sweeps/stiffness-map.json` (of the repository
//! of the Markdown file) walked now, point by point as `ecowalker sweep` walks it, and summarised: how many points
//! walk, fall or walk backwards; the ankle power amplification by SOL share; speed and CoT at soft,
//! the paper's and stiff ankles.

use std::path::Path;

use anyhow::{Context, Result};
use ecowalker_sweep::evaluate::{Evaluation, PointOutcome, evaluate};
use ecowalker_sweep::sweep_spec::Spec;
use rayon::prelude::*;

/// A walked point: total stiffness, SOL share, and how it went.
struct Point {
    k: f64,
    share: f64,
    e: Evaluation,
}

impl Point {
    fn forward(&self) -> Option<&ecowalker_model::analysis::Summary> {
        self.e.forward_summary()
    }
}

pub fn table(root: &Path) -> Result<String> {
    let path = root.join("sweeps/stiffness-map.json");
    let (spec, spec_dir) = Spec::read(&path).with_context(|| format!("{}", path.display()))?;
    let sweep = spec.resolve(&spec_dir)?;
    let k_index = sweep.parameters.iter().position(|p| p == "ankle.k_total_n_per_mm").context("no k_total axis")?;
    let s_index = sweep.parameters.iter().position(|p| p == "ankle.sol_fraction").context("no SOL share axis")?;
    let points: Vec<Point> = (0..sweep.len())
        .into_par_iter()
        .map(|id| {
            let v = sweep.values(id);
            sweep.config(id).map(|c| Point { k: v[k_index], share: v[s_index], e: evaluate(&c) })
        })
        .collect::<Result<_, _>>()?;
    let n = points.len();
    let fell: Vec<&Point> = points.iter().filter(|p| p.e.outcome != PointOutcome::Walked).collect();
    let backwards = points.iter().filter(|p| p.e.summary.as_ref().is_some_and(|s| s.speed_mps <= 0.0)).count();
    let forward = points.iter().filter(|p| p.forward().is_some()).count();
    let mut t = String::from("| stiffness map | |\n|---|---|\n");
    t.push_str(&format!("| points walking forwards the 120 s | {forward} of {n} |\n"));
    let where_fell: Vec<String> = fell.iter().map(|p| format!("{:.1} N/mm at {:.2}", p.k, p.share)).collect();
    t.push_str(&format!(
        "| points that fall | {}{} |\n",
        fell.len(),
        if where_fell.is_empty() { String::new() } else { format!(" ({})", where_fell.join(", ")) }
    ));
    t.push_str(&format!("| points that walk backwards | {backwards} |\n"));
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    let amp: Vec<String> = [0.0, 0.25, 0.5, 0.75, 1.0]
        .iter()
        .map(|&share| {
            let v: Vec<f64> = points
                .iter()
                .filter(|p| near(p.share, share))
                .filter_map(|p| p.forward().map(|s| s.ankle_power_amplification))
                .collect();
            let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
            format!("{mean:.1} at {share}")
        })
        .collect();
    t.push_str(&format!(
        "| mean ankle power amplification over the walking points, by SOL share | {} |\n",
        amp.join(", ")
    ));
    for k in [1.0, 6.0, 11.0] {
        let at: Vec<&ecowalker_model::analysis::Summary> =
            points.iter().filter(|p| near(p.k, k)).filter_map(Point::forward).collect();
        let range = |f: fn(&ecowalker_model::analysis::Summary) -> f64, d: usize| {
            let (lo, hi) = at.iter().map(|s| f(s)).fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
            if at.is_empty() { "-".to_string() } else { format!("{lo:.d$}-{hi:.d$}") }
        };
        t.push_str(&format!(
            "| at {k} N/mm, every SOL share: speed [m/s], CoT | {}, {} |\n",
            range(|s| s.speed_mps, 2),
            range(|s| s.cot_total, 2)
        ));
    }
    // The paper's robot: 5.9 N/mm at 0.76, the grid's nearest point 6.0 at 0.75.
    if let Some(s) = points.iter().find(|p| near(p.k, 6.0) && near(p.share, 0.75)).and_then(Point::forward) {
        t.push_str(&format!(
            "| the paper's robot's grid point (6.0 N/mm at 0.75): speed [m/s], CoT, amplification | {:.3}, {:.2}, {:.2} |\n",
            s.speed_mps, s.cot_total, s.ankle_power_amplification
        ));
    }
    Ok(t)
}
