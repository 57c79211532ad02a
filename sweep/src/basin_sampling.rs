//! The gait's basin of attraction, sampled on all cores: a seeded Sobol set of perturbations (push,
//! phase, ankles) in a box around the gait's state on the section, whose returned fraction is the
//! basin estimate, and a grid of push x phase (ankles unmoved) for the picture, drawn as a sweep's
//! map (cells coloured by the cycles taken to return; grey with a cross: fell or did not return).

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use ecowalker_model::simulate::Simulation;
use ecowalker_model::stability::Gait;
use ecowalker_model::stability::basin::{Fate, Perturbation, fate};

use crate::heatmap::Map;

/// The basin's box (half-widths around the gait), its sets and the return test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BasinOptions {
    /// Push added to the forward speed: from -push_mps to +push_mps, m/s.
    pub push_mps: f64,
    /// Jump of both oscillators' phases, cycles.
    pub phase_cycles: f64,
    /// Both ankles bent by up to this, deg.
    pub ankle_deg: f64,
    /// Perturbations of the Sobol set.
    pub samples: usize,
    /// Points per axis of the picture's grid (0: no grid).
    pub grid: usize,
    /// Returns to the section within which the gait must come back.
    pub cycles: usize,
    /// Back means within this of one of the gait's states on the section (largest coordinate, in
    /// the units of the stability analysis: 1 rad, 0.1 m, 10 rad/s, 1 m/s).
    pub tolerance: f64,
    pub seed: u32,
}

impl Default for BasinOptions {
    fn default() -> Self {
        BasinOptions {
            push_mps: 0.4,
            phase_cycles: 0.25,
            ankle_deg: 10.0,
            samples: 256,
            grid: 21,
            cycles: 20,
            tolerance: 0.02,
            seed: 1,
        }
    }
}

impl BasinOptions {
    pub fn check(&self) -> Result<(), String> {
        let ok = |x: f64| x.is_finite() && x >= 0.0;
        if !(ok(self.push_mps) && ok(self.phase_cycles) && ok(self.ankle_deg)) {
            return Err("the basin's half-widths must be finite and not negative".into());
        }
        if self.phase_cycles > 0.5 {
            return Err(format!(
                "a phase jump of {} cycles: at most 0.5 (a jump of a whole cycle is none)",
                self.phase_cycles
            ));
        }
        if self.cycles == 0 {
            return Err("the basin needs at least one cycle to return in".into());
        }
        if !(self.tolerance > 0.0 && self.tolerance.is_finite()) {
            return Err(format!("the return tolerance is {}; it must be above 0", self.tolerance));
        }
        if self.grid == 1 {
            return Err("a grid of 1 point per axis draws nothing: 0 (none) or 2 or more".into());
        }
        Ok(())
    }
}

/// One perturbation and what became of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trial {
    pub perturbation: Perturbation,
    pub fate: Fate,
}

/// The basin's two sets, walked.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Basin {
    pub options: BasinOptions,
    pub samples: Vec<Trial>,
    /// Returned / samples.
    pub fraction: f64,
    pub grid_push_mps: Vec<f64>,
    pub grid_phase_cycles: Vec<f64>,
    /// Row-major: phase (rows) by push (columns).
    pub grid: Vec<Trial>,
}

/// The Sobol set: `samples` points of the box, scrambled by `seed`.
pub fn sample_set(o: &BasinOptions) -> Vec<Perturbation> {
    let at = |i: usize, d: u32, half: f64| half * (2.0 * sobol_burley::sample(i as u32, d, o.seed) as f64 - 1.0);
    (0..o.samples)
        .map(|i| Perturbation {
            push_mps: at(i, 0, o.push_mps),
            phase_cycles: at(i, 1, o.phase_cycles),
            ankle_deg: at(i, 2, o.ankle_deg),
        })
        .collect()
}

fn axis(half: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| -half + 2.0 * half * k as f64 / (n - 1).max(1) as f64).collect()
}

/// The picture's grid: push (columns) x phase (rows), ankles unmoved.
pub fn grid_set(o: &BasinOptions) -> (Vec<f64>, Vec<f64>, Vec<Perturbation>) {
    if o.grid == 0 {
        return (Vec::new(), Vec::new(), Vec::new());
    }
    let (push, phase) = (axis(o.push_mps, o.grid), axis(o.phase_cycles, o.grid));
    let set = phase
        .iter()
        .flat_map(|&ph| push.iter().map(move |&p| Perturbation { push_mps: p, phase_cycles: ph, ankle_deg: 0.0 }))
        .collect();
    (push, phase, set)
}

/// Walks both sets from `gait` (settled on the section `phase`, rad) on `threads` threads (0 =
/// every core), calling `progress` with the count done of the total.
pub fn run(
    gait: &Gait<Simulation>,
    phase: f64,
    o: &BasinOptions,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Basin, String> {
    o.check()?;
    let samples = sample_set(o);
    let (grid_push, grid_phase, grid) = grid_set(o);
    let all: Vec<Perturbation> = samples.iter().chain(&grid).copied().collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| e.to_string())?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let fates: Vec<Fate> = pool.install(|| {
        all.par_iter()
            .with_max_len(1)
            .map(|p| {
                let f = fate(&gait.fixed.state, &gait.samples, phase, p, o.cycles, o.tolerance);
                progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, all.len());
                f
            })
            .collect()
    });
    let trials: Vec<Trial> =
        all.into_iter().zip(fates).map(|(perturbation, fate)| Trial { perturbation, fate }).collect();
    let (samples, grid) = trials.split_at(samples.len());
    let returned = samples.iter().filter(|t| t.fate.returned()).count();
    Ok(Basin {
        options: *o,
        fraction: if samples.is_empty() { 0.0 } else { returned as f64 / samples.len() as f64 },
        samples: samples.to_vec(),
        grid_push_mps: grid_push,
        grid_phase_cycles: grid_phase,
        grid: grid.to_vec(),
    })
}

/// The name of the grid's metric in its picture.
pub const MAP_METRIC: &str = "cycles to return";

/// The grid as a map: cycles to return where the gait returned ("walked" in the map's terms), the
/// fate's name elsewhere.
pub fn grid_map(b: &Basin) -> Option<Map> {
    let n = b.grid_push_mps.len();
    if n == 0 {
        return None;
    }
    let rows: Vec<&[Trial]> = b.grid.chunks(n).collect();
    Some(Map {
        metric: MAP_METRIC.to_string(),
        x_name: "push [m/s]".into(),
        y_name: "phase jump [cycles]".into(),
        x: b.grid_push_mps.clone(),
        y: b.grid_phase_cycles.clone(),
        values: rows
            .iter()
            .map(|r| {
                r.iter()
                    .map(|t| match t.fate {
                        Fate::Returned { cycles } => Some(cycles as f64),
                        _ => None,
                    })
                    .collect()
            })
            .collect(),
        outcomes: rows
            .iter()
            .map(|r| {
                r.iter()
                    .map(|t| {
                        if t.fate.returned() {
                            crate::evaluate::PointOutcome::Walked.name().to_string()
                        } else {
                            t.fate.name().to_string()
                        }
                    })
                    .collect()
            })
            .collect(),
    })
}

/// Of the samples: returned, fell, away.
pub fn tally(b: &Basin) -> (usize, usize, usize) {
    let count = |name: &str| b.samples.iter().filter(|t| t.fate.name() == name).count();
    (count("returned"), count("fell"), count("away"))
}
