//! Black-box tuning of the controller: CMA-ES with restarts (each restart doubles the population and
//! starts from the best point so far) over the eight Table III parameters ([`BOUNDS`]) or the knee's
//! low-gain window ([`KNEE_SCHEDULE_BOUNDS`]), scaled to [0, 1] within their bounds. Each candidate walks from several start states (the documented one and
//! seeded perturbations of it, the same for every candidate); a fall scores a finite penalty graded by
//! how early it came. The best candidates are walked again with the full protocol, beside the
//! configuration's own (the paper's) parameters on the same starts.

use std::time::Instant;

use ecowalker_model::{Config, key_path, keys};
use nalgebra::DVector;
use rayon::prelude::*;
use serde::Serialize;

use crate::cmaes::{Cmaes, Stop};
use crate::error::Error;
use crate::evaluate::{Evaluation, PointOutcome, evaluate_against};
use crate::parquet_table::{Cell, Kind, Table};
use ecowalker_model::human::HumanReference;

/// A tuned parameter and its bounds.
#[derive(Debug, Clone, Copy)]
pub struct Bound {
    pub key: &'static str,
    pub lo: f64,
    pub hi: f64,
}

/// The CPG parameters tuned (Table III) and their bounds: the paper's values of all three
/// configurations lie well inside, and so does a walk-like gait (0.6-1.6 strides per second).
pub const BOUNDS: [Bound; 8] = [
    Bound { key: key_path!(controller.frequency_hz), lo: 0.6, hi: 1.6 },
    Bound { key: key_path!(controller.hip_duty_factor), lo: 0.5, hi: 0.8 },
    Bound { key: key_path!(controller.knee_duty_factor), lo: 0.45, hi: 0.8 },
    Bound { key: key_path!(controller.hip_amplitude_deg), lo: 15.0, hi: 40.0 },
    Bound { key: key_path!(controller.knee_amplitude_deg), lo: 40.0, hi: 90.0 },
    Bound { key: key_path!(controller.hip_offset_deg), lo: -5.0, hi: 12.0 },
    Bound { key: key_path!(controller.knee_offset_deg), lo: 0.0, hi: 10.0 },
    Bound { key: key_path!(controller.hip_swing_steady), lo: 0.0, hi: 0.15 },
];

/// The knee's low-gain window (passive knee flexion initiation, docs/model.md): from late stance
/// (0.40-0.62 of its cycle) to early swing (0.63-0.90), its kp and kd factors down to 0.
pub const KNEE_SCHEDULE_BOUNDS: [Bound; 4] = [
    Bound { key: key_path!(controller.knee_low_gain_start_cycles), lo: 0.40, hi: 0.62 },
    Bound { key: key_path!(controller.knee_low_gain_end_cycles), lo: 0.63, hi: 0.90 },
    Bound { key: key_path!(controller.knee_low_gain_kp_factor), lo: 0.0, hi: 1.0 },
    Bound { key: key_path!(controller.knee_low_gain_kd_factor), lo: 0.0, hi: 1.0 },
];

/// Which of the controller's values a tuning searches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Space {
    /// The CPG's eight Table III parameters.
    Cpg,
    /// The knee's low-gain window and its factors.
    KneeSchedule,
}

impl Space {
    pub fn name(self) -> &'static str {
        match self {
            Space::Cpg => "cpg",
            Space::KneeSchedule => "knee-schedule",
        }
    }

    pub fn bounds(self) -> &'static [Bound] {
        match self {
            Space::Cpg => &BOUNDS,
            Space::KneeSchedule => &KNEE_SCHEDULE_BOUNDS,
        }
    }
}

/// What to optimise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Objective {
    /// Walking speed, maximised.
    Speed,
    /// Total cost of transport, minimised.
    Cot,
    /// The human-likeness error against a human reference (`human::likeness`), minimised.
    HumanLikeness,
}

impl Objective {
    pub fn name(self) -> &'static str {
        match self {
            Objective::Speed => "speed",
            Objective::Cot => "cot",
            Objective::HumanLikeness => "human-likeness",
        }
    }

    /// The metric, as reported (speed m/s, CoT -, human-likeness error -).
    pub fn metric(self, e: &Evaluation) -> Option<f64> {
        let s = e.summary.as_ref()?;
        match self {
            Objective::Speed => Some(s.speed_mps),
            Objective::Cot => Some(s.cot_total),
            Objective::HumanLikeness => s.human_likeness.map(|h| h.error),
        }
    }

    /// Whether a larger metric is better.
    fn maximised(self) -> bool {
        self == Objective::Speed
    }

    /// Scores bounding the penalties: every walk scores below `base`; a fall scores from `fall` (at
    /// once) down to `base` (at the very end).
    fn penalties(self) -> (f64, f64) {
        match self {
            Objective::Speed => (1.0, 2.0),
            Objective::Cot => (10.0, 20.0),
            Objective::HumanLikeness => (1.0, 2.0),
        }
    }

    /// The score, minimised, of a walk (`None`: its configuration was invalid, scored as a fall at
    /// once): the objective of a walk (speed negated, CoT capped at the base), a graded penalty for
    /// a fall, the base for no gait.
    pub fn score(self, e: Option<&Evaluation>, duration_s: f64) -> f64 {
        let (base, fall) = self.penalties();
        let Some(e) = e else { return fall };
        match (e.outcome, self.metric(e)) {
            // Walking backwards is not this robot's gait: scored as no gait.
            (PointOutcome::Walked, Some(_)) if !e.walked_forwards() => base,
            (PointOutcome::Walked, Some(m)) if m.is_finite() => match self {
                Objective::Speed => -m,
                Objective::Cot | Objective::HumanLikeness => m.min(base),
            },
            (PointOutcome::Fell | PointOutcome::Diverged, _) => {
                let walked = e.fall_time_s.unwrap_or(0.0).clamp(0.0, duration_s) / duration_s;
                base + (fall - base) * (1.0 - walked)
            }
            _ => base,
        }
    }

    /// The objective a fitness stands for, if it is a walk's (not a penalty).
    fn objective_of(self, fitness: f64) -> Option<f64> {
        let (base, _) = self.penalties();
        match self {
            Objective::Speed if fitness < 0.0 => Some(-fitness),
            Objective::Cot | Objective::HumanLikeness if fitness < base => Some(fitness),
            _ => None,
        }
    }
}

#[derive(Debug, Clone)]
pub struct TuneOptions {
    pub objective: Objective,
    pub space: Space,
    /// Budget of walks (candidates x starts).
    pub evals: usize,
    pub seed: u64,
    /// Start states per candidate (the documented one first).
    pub starts: usize,
    /// Walk and transient of each candidate's walks (the full protocol is used for the final check).
    pub duration_s: f64,
    pub transient_s: f64,
    /// Initial step in the scaled space.
    pub sigma0: f64,
    pub threads: usize,
    pub program: String,
    /// The human reference, for `Objective::HumanLikeness`.
    pub human: Option<HumanReference>,
}

/// One walk of a generation: candidate, start, the candidate's values, and the walk (or why its
/// configuration is invalid).
type Walk = (usize, usize, Vec<(String, f64)>, Result<Evaluation, String>);

/// The best candidates re-walked with the full protocol.
const FINALISTS: usize = 3;

/// One configuration walked from every start with the full protocol.
#[derive(Debug, Clone, Serialize)]
pub struct Check {
    pub parameters: Vec<(String, f64)>,
    /// Objective per start (None: fell, no gait, or walked backwards).
    pub per_start: Vec<Option<f64>>,
    pub outcomes: Vec<String>,
    pub falls: usize,
    /// Mean objective over the starts (None if any start fell).
    pub mean: Option<f64>,
}

/// Progress after each generation.
#[derive(Debug, Clone)]
pub struct Generation {
    pub restart: usize,
    pub generation: usize,
    pub evals_used: usize,
    pub best_fitness: f64,
    pub best_objective: Option<f64>,
}

/// What a tuning run found.
#[derive(Debug, Clone)]
pub struct Tuning {
    pub config: Config,
    pub paper: Check,
    pub tuned: Check,
    /// Whether the tuned parameters beat the paper's on the full protocol without a fall.
    pub improved: bool,
    pub log: Table,
    pub evals_used: usize,
    pub restarts: usize,
    pub wall_s: f64,
}

/// The start states: the documented one, then seeded perturbations drawn as the robustness set's
/// perturbed starts are (`robustness::perturbed_start`: phases +-0.1 cycle, a push of +-0.2 m/s,
/// ankles +-5 deg), so that a tuned gait is one that walks from the starts the robustness check
/// walks it from (with its own seed, so that check stays a held-out one).
pub fn starts(base: &Config, count: usize, seed: u64) -> Vec<Vec<(String, f64)>> {
    (0..count)
        .map(|k| {
            if k == 0 {
                return Vec::new();
            }
            crate::robustness::perturbed_start(base, seed, k - 1).iter().map(|(key, v)| (key.to_string(), *v)).collect()
        })
        .collect()
}

/// The configuration's values of `bounds`, scaled to [0, 1].
pub fn scaled(config: &Config, bounds: &[Bound]) -> Result<Vec<f64>, Error> {
    bounds
        .iter()
        .map(|b| {
            let v = keys::get(config, b.key).map_err(|e| Error::Other(e.to_string()))?;
            Ok(((v - b.lo) / (b.hi - b.lo)).clamp(0.0, 1.0))
        })
        .collect()
}

/// Physical values of a scaled point (clamped into the bounds).
pub fn unscaled(x: &[f64], bounds: &[Bound]) -> Vec<(String, f64)> {
    bounds.iter().zip(x).map(|(b, &u)| (b.key.to_string(), b.lo + (b.hi - b.lo) * u.clamp(0.0, 1.0))).collect()
}

fn with_values(base: &Config, values: &[(String, f64)], extra: &[(String, f64)]) -> Result<Config, Error> {
    let sets: Vec<(String, f64)> = values.iter().chain(extra).cloned().collect();
    keys::with_values(base, &sets).map_err(|e| Error::Other(e.to_string()))
}

fn log_columns(bounds: &[Bound]) -> Vec<(String, Kind)> {
    let mut c: Vec<(String, Kind)> =
        ["eval_id", "restart", "generation", "candidate", "start"].iter().map(|n| (n.to_string(), Kind::Int)).collect();
    c.extend(bounds.iter().map(|b| (b.key.to_string(), Kind::Float)));
    c.push(("outcome".into(), Kind::Text));
    c.push(("fall_time_s".into(), Kind::OptFloat));
    for m in ["speed_mps", "cot_total", "cot_net", "ankle_power_amplification"] {
        c.push((m.into(), Kind::OptFloat));
    }
    c.push(("score".into(), Kind::Float));
    c.push(("candidate_fitness".into(), Kind::Float));
    c.push(("wall_time_s".into(), Kind::Float));
    c
}

/// Runs the tuning of `base` (its CPG values are the first mean).
pub fn tune(base: &Config, o: &TuneOptions, on_generation: &mut dyn FnMut(&Generation)) -> Result<Tuning, Error> {
    if o.starts == 0 || o.evals < o.starts {
        return Err(Error::Input(format!(
            "--evals ({}) must allow at least one candidate of {} starts",
            o.evals, o.starts
        )));
    }
    let started = Instant::now();
    let mut short = base.clone();
    short.protocol.duration_s = o.duration_s;
    short.protocol.transient_s = o.transient_s;
    short.validate().map_err(|e| Error::Input(format!("the tuning protocol: {e}")))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(o.threads)
        .build()
        .map_err(|e| Error::Other(format!("cannot start the worker threads: {e}")))?;
    let metadata = vec![
        ("ecowalker.program".to_string(), o.program.clone()),
        ("ecowalker.base_config".into(), serde_json::to_string(base).unwrap_or_default()),
        ("ecowalker.objective".into(), o.objective.name().into()),
        ("ecowalker.space".into(), o.space.name().into()),
        ("ecowalker.seed".into(), o.seed.to_string()),
        ("ecowalker.starts".into(), o.starts.to_string()),
    ];
    let mut search = Search {
        o,
        short: &short,
        start_sets: starts(base, o.starts, o.seed),
        pool: &pool,
        log: Table::new(log_columns(o.space.bounds()), metadata),
        best: Vec::new(),
        evals_used: 0,
    };
    let bounds = o.space.bounds();
    let restarts = search.run(&DVector::from_vec(scaled(base, bounds)?), on_generation);
    if search.best.is_empty() {
        return Err(Error::Input(format!("--evals {} is too small for one generation", o.evals)));
    }

    // The finalists (best distinct candidates) and the paper's values, full protocol, same starts.
    let mut best = std::mem::take(&mut search.best);
    best.sort_by(|a, b| a.0.total_cmp(&b.0));
    best.dedup_by(|a, b| a.1 == b.1);
    let paper = search.check(base, &unscaled(&scaled(base, bounds)?, bounds))?;
    let mut tuned: Option<Check> = None;
    for (_, x) in best.iter().take(FINALISTS) {
        let c = search.check(base, &unscaled(x, bounds))?;
        if tuned.as_ref().is_none_or(|t| better(o.objective, c.mean, t.mean)) {
            tuned = Some(c);
        }
    }
    let tuned = tuned.expect("one finalist at least");
    let improved = tuned.falls == 0 && better(o.objective, tuned.mean, paper.mean);
    let mut config = with_values(base, &tuned.parameters, &[])?;
    config.name = match o.space {
        Space::Cpg => format!("{}-tuned-{}", base.name, o.objective.name()),
        space => format!("{}-tuned-{}-{}", base.name, space.name(), o.objective.name()),
    };
    Ok(Tuning {
        config,
        paper,
        tuned,
        improved,
        log: search.log,
        evals_used: search.evals_used,
        restarts,
        wall_s: started.elapsed().as_secs_f64(),
    })
}

/// Whether objective value `a` beats `b` (a value beats none).
fn better(objective: Objective, a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => {
            if objective.maximised() {
                a > b
            } else {
                a < b
            }
        }
        (Some(_), None) => true,
        _ => false,
    }
}

/// The CMA-ES search with restarts: what it walks and what it found.
struct Search<'a> {
    o: &'a TuneOptions,
    /// The base configuration with the search's short protocol.
    short: &'a Config,
    start_sets: Vec<Vec<(String, f64)>>,
    pool: &'a rayon::ThreadPool,
    log: Table,
    /// Every candidate: (fitness, scaled x clamped into the box).
    best: Vec<(f64, Vec<f64>)>,
    evals_used: usize,
}

impl Search<'_> {
    /// Runs CMA-ES from `first`, restarting with twice the population each time it converges,
    /// until the budget of walks is spent; the number of restarts.
    fn run(&mut self, first: &DVector<f64>, on_generation: &mut dyn FnMut(&Generation)) -> usize {
        let o = self.o;
        let (mut restart, mut lambda) = (0, 0);
        loop {
            let mean = self
                .best
                .iter()
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map_or(first.clone(), |b| DVector::from_vec(b.1.clone()));
            let mut es = Cmaes::new(mean, o.sigma0, lambda, o.seed.wrapping_add(restart as u64));
            es.tol_sigma = 1e-3;
            lambda = es.lambda;
            loop {
                if self.evals_used + es.lambda * o.starts > o.evals {
                    return restart;
                }
                let xs = es.ask();
                let fitness = self.generation(&xs, restart, es.generation);
                for (x, f) in xs.iter().zip(&fitness) {
                    self.best.push((*f, x.iter().map(|u| u.clamp(0.0, 1.0)).collect()));
                }
                let stop = es.tell(&fitness);
                let (bf, _) = self.best.iter().min_by(|a, b| a.0.total_cmp(&b.0)).expect("one candidate at least");
                on_generation(&Generation {
                    restart,
                    generation: es.generation,
                    evals_used: self.evals_used,
                    best_fitness: *bf,
                    best_objective: o.objective.objective_of(*bf),
                });
                if let Some(Stop::Converged | Stop::Stagnated | Stop::Conditioning) = stop {
                    break;
                }
            }
            restart += 1;
            lambda *= 2;
        }
    }

    /// Walks every candidate of a generation from every start on all cores, logs each walk, and
    /// returns each candidate's fitness (its mean score plus a penalty for leaving the box).
    fn generation(&mut self, xs: &[DVector<f64>], restart: usize, generation: usize) -> Vec<f64> {
        let o = self.o;
        let jobs: Vec<(usize, usize)> = (0..xs.len()).flat_map(|c| (0..o.starts).map(move |s| (c, s))).collect();
        let (short, start_sets) = (self.short, &self.start_sets);
        let results: Vec<Walk> = self.pool.install(|| {
            jobs.par_iter()
                .map(|&(c, s)| {
                    let values = unscaled(xs[c].as_slice(), o.space.bounds());
                    let walk =
                        with_values(short, &values, &start_sets[s]).map(|cfg| evaluate_against(&cfg, o.human.as_ref()));
                    (c, s, values, walk.map_err(|e| e.to_string()))
                })
                .collect()
        });
        let mut fitness: Vec<f64> =
            xs.iter().map(|x| 10.0 * x.iter().map(|u| (u - u.clamp(0.0, 1.0)).powi(2)).sum::<f64>()).collect();
        let scores: Vec<f64> =
            results.iter().map(|(_, _, _, r)| o.objective.score(r.as_ref().ok(), o.duration_s)).collect();
        for ((c, _, _, _), score) in results.iter().zip(&scores) {
            fitness[*c] += score / o.starts as f64;
        }
        for (walk, score) in results.iter().zip(&scores) {
            self.log_walk(walk, *score, fitness[walk.0], restart, generation);
        }
        self.evals_used += jobs.len();
        fitness
    }

    /// The log's row of one walk.
    fn log_walk(&mut self, walk: &Walk, score: f64, fitness: f64, restart: usize, generation: usize) {
        let (c, s, values, r) = walk;
        let mut row = vec![
            Cell::Int((self.evals_used + c * self.o.starts + s) as i64),
            Cell::Int(restart as i64),
            Cell::Int(generation as i64),
            Cell::Int(*c as i64),
            Cell::Int(*s as i64),
        ];
        row.extend(values.iter().map(|(_, v)| Cell::Float(*v)));
        let (outcome, fall, summary, wall) = match r {
            Ok(e) => (e.outcome.name().to_string(), e.fall_time_s, e.summary.clone(), e.wall_time_s),
            Err(_) => ("invalid".to_string(), None, None, 0.0),
        };
        row.push(Cell::Text(outcome));
        row.push(Cell::OptFloat(fall));
        row.push(Cell::OptFloat(summary.as_ref().map(|s| s.speed_mps)));
        row.push(Cell::OptFloat(summary.as_ref().map(|s| s.cot_total)));
        row.push(Cell::OptFloat(summary.as_ref().map(|s| s.cot_net)));
        row.push(Cell::OptFloat(summary.as_ref().map(|s| s.ankle_power_amplification)));
        row.push(Cell::Float(score));
        row.push(Cell::Float(fitness));
        row.push(Cell::Float(wall));
        self.log.rows.push(row);
    }

    /// `values` on `base` with the full protocol, from the same starts as the search.
    fn check(&self, base: &Config, values: &[(String, f64)]) -> Result<Check, Error> {
        let o = self.o;
        let walks: Vec<Result<Evaluation, Error>> = self.pool.install(|| {
            self.start_sets
                .par_iter()
                .map(|extra| with_values(base, values, extra).map(|c| evaluate_against(&c, o.human.as_ref())))
                .collect()
        });
        let walks = walks.into_iter().collect::<Result<Vec<_>, _>>()?;
        let per_start: Vec<Option<f64>> = walks
            .iter()
            // A walk backwards is no gait of this robot's, as in the search's score.
            .map(|e| if e.walked_forwards() { o.objective.metric(e) } else { None })
            .collect();
        let falls = walks.iter().filter(|e| matches!(e.outcome, PointOutcome::Fell | PointOutcome::Diverged)).count();
        let mean =
            per_start.iter().copied().collect::<Option<Vec<f64>>>().map(|v| v.iter().sum::<f64>() / v.len() as f64);
        Ok(Check {
            parameters: values.to_vec(),
            per_start,
            outcomes: walks.iter().map(|e| e.outcome.name().to_string()).collect(),
            falls,
            mean,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ecowalker_model::presets;

    #[test]
    fn the_paper_values_lie_inside_the_bounds() {
        for name in presets::PRESET_NAMES {
            let c = presets::preset(name).unwrap();
            let x = scaled(&c, &BOUNDS).unwrap();
            assert!(x.iter().all(|u| *u > 0.0 && *u < 1.0), "{name}: {x:?}");
            let back = with_values(&c, &unscaled(&x, &BOUNDS), &[]).unwrap();
            assert!((back.controller.frequency_hz - c.controller.frequency_hz).abs() < 1e-12);
        }
    }

    /// The built-in passive knee flexion schedule lies inside the knee schedule's box (its factors of
    /// 0 on the box's edge), and every point of the box is a valid schedule (start before end).
    #[test]
    fn the_knee_schedule_box_holds_the_built_in_schedule() {
        let c = presets::preset("passive-knee-flexion").unwrap();
        let x = scaled(&c, &KNEE_SCHEDULE_BOUNDS).unwrap();
        assert!(x[..2].iter().all(|u| *u > 0.0 && *u < 1.0), "{x:?}");
        for corner in [[0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0], [1.0, 0.0, 0.5, 0.5]] {
            let values = unscaled(&corner, &KNEE_SCHEDULE_BOUNDS);
            let back = with_values(&c, &values, &[]).unwrap();
            assert!(back.controller.knee_low_gain_start_cycles < back.controller.knee_low_gain_end_cycles);
        }
    }

    #[test]
    fn falls_score_worse_than_walks_and_earlier_falls_worse() {
        let walk = |speed| Evaluation {
            outcome: PointOutcome::Walked,
            fall_time_s: None,
            simulated_s: 60.0,
            summary: Some(ecowalker_model::analysis::Summary {
                speed_mps: speed,
                cot_total: 3.0,
                human_likeness: Some(ecowalker_model::human::HumanLikeness { error: 0.4, ..Default::default() }),
                ..dummy()
            }),
            analysis_error: None,
            wall_time_s: 0.0,
        };
        let fall = |t| Evaluation { outcome: PointOutcome::Fell, fall_time_s: Some(t), summary: None, ..walk(0.0) };
        for o in [Objective::Speed, Objective::Cot, Objective::HumanLikeness] {
            let w = o.score(Some(&walk(0.5)), 60.0);
            let late = o.score(Some(&fall(50.0)), 60.0);
            let early = o.score(Some(&fall(5.0)), 60.0);
            assert!(w < late && late < early && early.is_finite(), "{o:?}: {w} {late} {early}");
        }
        assert!(Objective::Speed.score(Some(&walk(0.6)), 60.0) < Objective::Speed.score(Some(&walk(0.5)), 60.0));
    }

    fn dummy() -> ecowalker_model::analysis::Summary {
        ecowalker_model::analysis::Summary::default()
    }

    #[test]
    fn a_converged_strategy_restarts_with_twice_the_population() {
        // sigma0 below the stop tolerance: every run converges after one generation and restarts.
        let base = presets::preset("sol").unwrap();
        let o = TuneOptions {
            objective: Objective::Speed,
            space: Space::Cpg,
            evals: 69,
            seed: 1,
            starts: 1,
            duration_s: 8.0,
            transient_s: 4.0,
            sigma0: 1e-4,
            threads: 2,
            program: "test".into(),
            human: None,
        };
        let t = tune(&base, &o, &mut |_| {}).unwrap();
        assert_eq!(t.restarts, 2, "10 + 20 walks, then 40 do not fit in 69");
        assert_eq!(t.evals_used, 30);
        let (restart, candidate) = (t.log.column("restart").unwrap(), t.log.column("candidate").unwrap());
        let per_restart = |r: i64| t.log.rows.iter().filter(|row| row[restart] == Cell::Int(r)).count();
        assert_eq!((per_restart(0), per_restart(1)), (10, 20));
        assert!(t.log.rows.iter().any(|row| row[candidate] == Cell::Int(19)));
    }

    #[test]
    fn starts_are_seeded_and_the_first_is_the_documented_one() {
        let c = presets::preset("sol").unwrap();
        let a = starts(&c, 3, 5);
        assert!(a[0].is_empty());
        assert_eq!(a, starts(&c, 3, 5));
        assert_ne!(a[1], starts(&c, 3, 6)[1]);
        for s in &a[1..] {
            with_values(&c, &[], s).unwrap();
        }
    }
}
