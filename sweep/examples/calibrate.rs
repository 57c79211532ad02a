//! The calibration of the *assumed* physical parameters (never the paper's values, never the CPG):
//! CMA-ES over a box of plausible values, each candidate walked in all three configurations, scored
//! as docs/calibration.md describes (falls and swing-foot contacts across a robustness subset, the
//! paper's orderings, the 15 numbers of Table IV, the timing of the push-off peak and the knee angle
//! at push-off). Prints every improvement with its `--set` overrides and its figures.
//!
//! cargo run --release -p ecowalker-sweep --example calibrate -- [GENERATIONS=40] [SEED=1] [NAME=VALUE ...]
//!
//! Extra `NAME=VALUE` arguments are fixed overrides of every walk (for example the friction).
use nalgebra::DVector;
use rayon::prelude::*;

use ecowalker_model::analysis::Summary;
use ecowalker_model::{Config, paper, presets};
use ecowalker_sweep::cmaes::Cmaes;
use ecowalker_sweep::evaluate::{PointOutcome, evaluate};

const CONFIGS: [&str; 3] = ["gas-sol", "sol", "gas"];

/// A searched parameter: key, bounds, log scale.
struct Dim {
    key: &'static str,
    lo: f64,
    hi: f64,
    log: bool,
}

const fn dim(key: &'static str, lo: f64, hi: f64, log: bool) -> Dim {
    Dim { key, lo, hi, log }
}

/// The box. The heel's lever behind the ankle decides the foot layout: the rear foot (heel to toe
/// joint) keeps the paper's 72 mm (96 mm foot less the 24 mm toe), so the toe joint is 72 mm less it
/// ahead of the ankle.
const DIMS: [Dim; 16] = [
    dim("body.heel_behind_ankle_m", 0.024, 0.048, false),
    dim("body.trunk_pitch_deg", -8.0, 8.0, false),
    dim("body.thigh_com_fraction", 0.15, 0.5, false),
    dim("contact.stiffness_n_per_m", 1.5e4, 8e4, true),
    dim("contact.damping_ns_per_m", 50.0, 400.0, true),
    dim("springs.toe_tendon_r_ankle_m", 0.0, 0.015, false),
    dim("body.boom_mass_x_kg", 0.0, 3.0, false),
    dim("body.boom_friction_x_ns_per_m", 0.0, 3.0, false),
    dim("controller.startup_ramp_s", 2.0, 10.0, false),
    dim("stops.actuated_joint_damping_nms_per_rad", 0.0, 0.08, false),
    dim("motor.rotor_inertia_kgm2", 3e-6, 2e-5, true),
    dim("stops.stiffness_nm_per_rad", 100.0, 1000.0, true),
    dim("stops.ankle_damping_nms_per_rad", 0.001, 0.05, true),
    dim("body.toe_mass_fraction", 0.1, 0.4, false),
    dim("springs.gas_rest_knee_deg", -10.0, 15.0, false),
    dim("body.shank_com_fraction", 0.3, 0.6, false),
];

fn to_value(d: &Dim, u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    if d.log { (d.lo.ln() + u * (d.hi.ln() - d.lo.ln())).exp() } else { d.lo + u * (d.hi - d.lo) }
}

fn to_unit(d: &Dim, v: f64) -> f64 {
    if d.log { (v.ln() - d.lo.ln()) / (d.hi.ln() - d.lo.ln()) } else { (v - d.lo) / (d.hi - d.lo) }
}

/// The overrides of a point of the unit box (values rounded to 4 significant digits, so that the
/// printed set is the walked one).
fn sets_of(u: &DVector<f64>) -> Vec<String> {
    let mut sets = Vec::new();
    for (d, &x) in DIMS.iter().zip(u.iter()) {
        let v: f64 = format!("{:.4e}", to_value(d, x)).parse().unwrap();
        sets.push(format!("{}={v:?}", d.key));
        if d.key == "body.heel_behind_ankle_m" {
            let toe: f64 = format!("{:.4e}", 0.072 - v).parse().unwrap();
            sets.push(format!("body.ankle_to_toe_joint_m={toe:?}"));
        }
    }
    sets
}

/// The walks of one candidate: per configuration the nominal protocol, then the robustness subset
/// (friction 0.5, 1.2 and 1.0, a 1 ms step, two perturbed starts), each a (configuration, extra
/// sets) pair.
fn walks() -> Vec<(usize, Vec<String>)> {
    let mut out = Vec::new();
    for n in 0..3 {
        out.push((n, vec![]));
        out.push((n, vec!["contact.friction_coefficient=0.5".into()]));
        out.push((n, vec!["contact.friction_coefficient=1.2".into()]));
        out.push((n, vec!["protocol.physics_dt_s=0.001".into()]));
        out.push((n, vec!["contact.friction_coefficient=1.0".into()]));
        for mu in extra_frictions() {
            out.push((n, vec![format!("contact.friction_coefficient={mu}")]));
        }
        out.push((
            n,
            vec![
                "controller.left_initial_phase_cycles=0.07".into(),
                "controller.right_initial_phase_cycles=0.45".into(),
                "protocol.initial_speed_mps=0.15".into(),
                "protocol.initial_ankle_deg=-4".into(),
            ],
        ));
        out.push((
            n,
            vec![
                "controller.left_initial_phase_cycles=0.93".into(),
                "controller.right_initial_phase_cycles=0.56".into(),
                "protocol.initial_speed_mps=-0.1".into(),
                "protocol.initial_ankle_deg=3".into(),
            ],
        ));
    }
    out
}

/// More friction coefficients to walk at, from `CALIBRATE_EXTRA_FRICTIONS` (comma-separated).
fn extra_frictions() -> Vec<f64> {
    std::env::var("CALIBRATE_EXTRA_FRICTIONS")
        .map(|v| v.split(',').map(|x| x.trim().parse().expect("CALIBRATE_EXTRA_FRICTIONS: numbers")).collect())
        .unwrap_or_default()
}

struct Walked {
    n: usize,
    nominal: bool,
    ok: bool,
    summary: Option<Summary>,
}

fn walk(fixed: &[String], sets: &[String], n: usize, extra: &[String]) -> Walked {
    let mut all: Vec<String> = fixed.to_vec();
    all.extend(sets.iter().cloned());
    all.extend(extra.iter().cloned());
    let config: Config = presets::apply_overrides(&presets::preset(CONFIGS[n]).unwrap(), &all).unwrap();
    let e = evaluate(&config);
    let contacts = e.summary.as_ref().and_then(|s| s.swing_clearance).map_or(0, |c| c.contacts);
    let ok =
        e.outcome == PointOutcome::Walked && e.summary.as_ref().is_some_and(|s| s.speed_mps > 0.0) && contacts == 0;
    Walked { n, nominal: extra.is_empty(), ok, summary: e.summary }
}

/// Relative error.
fn rel(model: f64, paper: f64) -> f64 {
    (model - paper).abs() / paper.abs()
}

/// The score (lower is better) and a one-line report per configuration.
fn score(results: &[Walked]) -> (f64, Vec<String>) {
    let mut s = 0.0;
    let mut lines = Vec::new();
    let failed = results.iter().filter(|w| !w.ok).count();
    s += 5.0 * failed as f64;
    let nominal: Vec<Option<&Summary>> =
        (0..3).map(|n| results.iter().find(|w| w.n == n && w.nominal).and_then(|w| w.summary.as_ref())).collect();
    if nominal.iter().any(Option::is_none) {
        return (s + 100.0, vec![format!("{failed} walks failed; a nominal walk has no gait")]);
    }
    let m: Vec<&Summary> = nominal.into_iter().map(Option::unwrap).collect();
    let mut within = 0;
    for n in 0..3 {
        let p = paper::results(CONFIGS[n]).unwrap();
        let x = m[n];
        let pairs = [
            (x.speed_mps, p.speed_mps),
            (x.cot_total, p.cot_total),
            (x.cot_net, p.cot_net),
            (x.ankle_power_amplification, p.ankle_power_amplification),
            (x.mean_power_w, p.total_power_w),
        ];
        for (a, b) in pairs {
            let e = if a.is_finite() { rel(a, b) } else { 1.0 };
            s += e.min(1.0);
            if e <= 0.15 {
                within += 1;
            }
        }
        s += ((x.positive_ankle_power_peak_percent - p.positive_peak_percent).abs() - 5.0).max(0.0) / 10.0;
        s += ((x.knee_at_push_off_start_deg - p.knee_at_push_off_start_deg).abs() - 5.0).max(0.0) / 10.0;
        lines.push(format!(
            "{:8} v {:.3} CoT {:.2}/{:.2} amp {:.2} P {:.1} peak {:.0} % knee@PO {:.1} hips {:.1}/{:.1} W",
            CONFIGS[n],
            x.speed_mps,
            x.cot_total,
            x.cot_net,
            x.ankle_power_amplification,
            x.mean_power_w,
            x.positive_ankle_power_peak_percent,
            x.knee_at_push_off_start_deg,
            x.legs[0].hip_motor_power_w,
            x.legs[1].hip_motor_power_w,
        ));
    }
    s += 0.2 * (15 - within) as f64;
    let (gs, sol, gas) = (m[0], m[1], m[2]);
    let orderings = [
        sol.speed_mps >= gs.speed_mps,
        gs.speed_mps > gas.speed_mps,
        sol.ankle_power_amplification > gs.ankle_power_amplification,
        gs.ankle_power_amplification > 1.0,
        1.0 > gas.ankle_power_amplification,
        gas.cot_total > gs.cot_total && gas.cot_total > sol.cot_total,
        rel(gs.cot_total, sol.cot_total) <= 0.05,
    ];
    let broken = orderings.iter().filter(|&&o| !o).count();
    s += broken as f64;
    lines.push(format!(
        "{failed} of {} walks failed; {within} of 15 Table IV numbers within 15 %; {broken} orderings broken",
        results.len()
    ));
    (s, lines)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let generations: usize = args.first().map_or(40, |v| v.parse().expect("GENERATIONS"));
    let seed: u64 = args.get(1).map_or(1, |v| v.parse().expect("SEED"));
    let fixed: Vec<String> = args.iter().skip(2).cloned().collect();
    // The start: the defaults, read from the gas-sol file.
    let base = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &fixed).unwrap();
    let start = DVector::from_iterator(
        DIMS.len(),
        DIMS.iter().map(|d| to_unit(d, ecowalker_model::keys::get(&base, d.key).unwrap()).clamp(0.0, 1.0)),
    );
    let plan = walks();
    let evaluate_all = |points: &[DVector<f64>]| -> Vec<(f64, Vec<String>, Vec<String>)> {
        let sets: Vec<Vec<String>> = points.iter().map(sets_of).collect();
        let jobs: Vec<(usize, usize)> = (0..points.len()).flat_map(|c| (0..plan.len()).map(move |w| (c, w))).collect();
        let walked: Vec<(usize, Walked)> =
            jobs.par_iter().map(|&(c, w)| (c, walk(&fixed, &sets[c], plan[w].0, &plan[w].1))).collect();
        let mut by: Vec<Vec<Walked>> = (0..points.len()).map(|_| Vec::new()).collect();
        for (c, w) in walked {
            by[c].push(w);
        }
        by.iter()
            .zip(sets)
            .map(|(r, s)| {
                let (score, lines) = score(r);
                (score, lines, s)
            })
            .collect()
    };
    let first = evaluate_all(std::slice::from_ref(&start));
    println!("start score {:.3}\n  sets: {}\n  {}", first[0].0, first[0].2.join(" "), first[0].1.join("\n  "));
    let mut best = first[0].0;
    let sigma: f64 = std::env::var("CALIBRATE_SIGMA").ok().and_then(|s| s.parse().ok()).unwrap_or(0.15);
    let mut es = Cmaes::new(start, sigma, 12, seed);
    let t0 = std::time::Instant::now();
    for g in 0..generations {
        let points: Vec<DVector<f64>> = es.ask().into_iter().map(|p| p.map(|x| x.clamp(0.0, 1.0))).collect();
        let results = evaluate_all(&points);
        let fitness: Vec<f64> = results.iter().map(|r| r.0).collect();
        for (score, lines, sets) in &results {
            if *score < best {
                best = *score;
                println!(
                    "gen {g} score {score:.3} ({:.0} s)\n  sets: {}\n  {}",
                    t0.elapsed().as_secs_f64(),
                    sets.join(" "),
                    lines.join("\n  ")
                );
            }
        }
        eprintln!(
            "gen {g}: best of generation {:.3}, best {best:.3}, sigma {:.3}",
            fitness.iter().copied().fold(f64::INFINITY, f64::min),
            es.sigma
        );
        if es.tell(&fitness).is_some() {
            eprintln!("converged");
            break;
        }
    }
}
