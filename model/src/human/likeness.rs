//! How human-like a robot's walk is, against a human reference: the RMS difference over the cycle
//! between the robot's and the human's averaged curves for each joint (deg) and for the ankle power
//! per kg of body mass (W/kg), and the overlap of their knee-vs-ankle stance loops (the paper's
//! Fig. 4). One number for searches, `error`, combines them (docs/human.md).

use super::reference::HumanReference;
use crate::analysis::{Analysis, HumanLikeness};
use crate::physics::static_model::Model;

/// Cell size of the raster on which the phase loops' areas are measured, deg.
const PHASE_CELL_DEG: f64 = 0.25;

/// The RMS difference of two curves on the same grid.
pub fn rms(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

fn range(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max) - v.iter().copied().fold(f64::INFINITY, f64::min)
}

/// The stance part (touch-down to toe-off) of an averaged knee (y) vs ankle (x) loop, closed by
/// the straight line back to its start.
fn stance_loop(ankle: &[f64], knee: &[f64], toe_off_percent: f64) -> Vec<[f64; 2]> {
    let last = ((toe_off_percent / 100.0 * (ankle.len() - 1) as f64).round() as usize).clamp(2, ankle.len() - 1);
    (0..=last).map(|i| [ankle[i], knee[i]]).collect()
}

/// The closed polygon `p`'s edges that cross the row at height `y` (one end at or below it, the
/// other above): the only edges that can wind around a point of that row.
fn edges_crossing(p: &[[f64; 2]], y: f64) -> Vec<([f64; 2], [f64; 2])> {
    (0..p.len()).map(|i| (p[i], p[(i + 1) % p.len()])).filter(|(a, b)| (a[1] <= y) != (b[1] <= y)).collect()
}

/// Nonzero winding number around `q` of a closed polygon, from its edges that cross `q`'s row (a
/// loop that crosses itself counts each enclosed region once).
fn inside(edges: &[([f64; 2], [f64; 2])], q: [f64; 2]) -> bool {
    let mut winding = 0i32;
    for (a, b) in edges {
        let side = (b[0] - a[0]) * (q[1] - a[1]) - (q[0] - a[0]) * (b[1] - a[1]);
        if a[1] <= q[1] {
            if side > 0.0 {
                winding += 1;
            }
        } else if side < 0.0 {
            winding -= 1;
        }
    }
    winding != 0
}

/// Area of the intersection over area of the union of two closed polygons, measured on a raster
/// of `PHASE_CELL_DEG` cells (cell centres inside each).
pub fn overlap(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    let all = a.iter().chain(b);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in all {
        for d in 0..2 {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    if !(lo[0].is_finite() && hi[0].is_finite() && lo[1].is_finite() && hi[1].is_finite()) {
        return 0.0;
    }
    let nx = ((hi[0] - lo[0]) / PHASE_CELL_DEG).ceil() as usize + 1;
    let ny = ((hi[1] - lo[1]) / PHASE_CELL_DEG).ceil() as usize + 1;
    let (mut both, mut either) = (0usize, 0usize);
    // Row by row: only the few edges that cross a row are tested for its cells.
    for j in 0..ny {
        let y = lo[1] + (j as f64 + 0.5) * PHASE_CELL_DEG;
        let (ea, eb) = (edges_crossing(a, y), edges_crossing(b, y));
        for i in 0..nx {
            let q = [lo[0] + (i as f64 + 0.5) * PHASE_CELL_DEG, y];
            let (ia, ib) = (inside(&ea, q), inside(&eb, q));
            both += usize::from(ia && ib);
            either += usize::from(ia || ib);
        }
    }
    if either == 0 { 0.0 } else { both as f64 / either as f64 }
}

/// Writes the human-likeness of the walk `a` of the robot `model` against `human`, when there is
/// one, into `a.summary` (every command that compares a walk with the human does it so).
pub fn add_likeness(a: &mut Analysis, model: &Model, human: Option<&HumanReference>) {
    if let Some(h) = human {
        a.summary.human_likeness = Some(human_likeness(a, model.total_mass_kg(), h));
    }
}

/// The human-likeness of the robot's walk `a` (pooled curves; the robot weighs `robot_mass_kg`).
pub fn human_likeness(a: &Analysis, robot_mass_kg: f64, human: &HumanReference) -> HumanLikeness {
    let c = &a.curves;
    let robot_power: Vec<f64> = c.ankle_power_w.mean.iter().map(|p| p / robot_mass_kg).collect();
    let hip = rms(&c.hip_deg.mean, &human.per_kg.hip_deg.mean);
    let knee = rms(&c.knee_deg.mean, &human.per_kg.knee_deg.mean);
    let ankle = rms(&c.ankle_deg.mean, &human.per_kg.ankle_deg.mean);
    let power = rms(&robot_power, &human.per_kg.ankle_power_w.mean);
    let phase_overlap = overlap(
        &stance_loop(&c.ankle_deg.mean, &c.knee_deg.mean, a.summary.toe_off_percent),
        &stance_loop(&human.per_kg.ankle_deg.mean, &human.per_kg.knee_deg.mean, human.toe_off_percent),
    );
    let error = (hip / range(&human.per_kg.hip_deg.mean)
        + knee / range(&human.per_kg.knee_deg.mean)
        + ankle / range(&human.per_kg.ankle_deg.mean)
        + power / range(&human.per_kg.ankle_power_w.mean)
        + (1.0 - phase_overlap))
        / 5.0;
    HumanLikeness {
        hip_rms_deg: hip,
        knee_rms_deg: knee,
        ankle_rms_deg: ankle,
        ankle_power_rms_w_per_kg: power,
        phase_overlap,
        error,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{Curves, CycleCurve, Summary};

    fn curve(f: impl Fn(f64) -> f64) -> CycleCurve {
        CycleCurve { mean: (0..101).map(|k| f(k as f64 / 100.0)).collect(), sd: vec![0.0; 101] }
    }

    /// A human reference with a smooth gait (no data needed).
    fn human() -> HumanReference {
        let tau = std::f64::consts::TAU;
        let c = |f: &dyn Fn(f64) -> f64| curve(f);
        let figures = super::super::reference::HumanFigures {
            positive_ankle_power_peak_w_per_kg: 0.0,
            positive_ankle_power_peak_percent: 0.0,
            negative_ankle_power_peak_w_per_kg: 0.0,
            negative_ankle_power_peak_percent: 0.0,
            ankle_power_amplification: 0.0,
            knee_at_push_off_start_deg: 0.0,
            ankle_at_knee_flexion_start_deg: 0.0,
        };
        HumanReference {
            source: "test".into(),
            body_mass_kg: 70.0,
            per_kg: Curves {
                percent: (0..101).map(f64::from).collect(),
                hip_deg: c(&|p| 20.0 * (tau * p).cos()),
                knee_deg: c(&|p| 30.0 - 25.0 * (tau * p).cos()),
                ankle_deg: c(&|p| 10.0 * (tau * p).sin()),
                ankle_power_w: c(&|p| 3.0 * (tau * p).sin()),
                knee_cycles_deg: Vec::new(),
                ankle_cycles_deg: Vec::new(),
                touch_down_s: Vec::new(),
            },
            cycles: 2,
            stride_time_s: 1.2,
            toe_off_percent: 60.0,
            figures,
        }
    }

    /// A robot walk whose curves are the human's (its power per kg of `mass`), shifted by `dk` deg
    /// at the knee.
    fn robot_like(h: &HumanReference, mass: f64, dk: f64) -> Analysis {
        let mut curves = h.curves_for(mass);
        curves.knee_deg.mean.iter_mut().for_each(|v| *v += dk);
        let summary = Summary { toe_off_percent: h.toe_off_percent, ..Summary::default() };
        Analysis { summary, legs: [curves.clone(), curves.clone()], curves }
    }

    #[test]
    fn the_humans_own_curves_score_zero_and_a_shift_its_rms() {
        let h = human();
        let same = human_likeness(&robot_like(&h, 2.2, 0.0), 2.2, &h);
        assert_eq!((same.hip_rms_deg, same.knee_rms_deg, same.ankle_rms_deg), (0.0, 0.0, 0.0));
        assert!(same.ankle_power_rms_w_per_kg < 1e-12);
        assert_eq!(same.phase_overlap, 1.0);
        assert!(same.error < 1e-12, "{same:?}");
        // The knee 5 deg more flexed all the cycle: its RMS is 5 deg, the loops overlap less.
        let shifted = human_likeness(&robot_like(&h, 2.2, 5.0), 2.2, &h);
        assert!((shifted.knee_rms_deg - 5.0).abs() < 1e-12, "{shifted:?}");
        assert!(shifted.phase_overlap < 0.95 && shifted.error > 0.0, "{shifted:?}");
    }

    fn square(x0: f64, y0: f64, s: f64) -> Vec<[f64; 2]> {
        vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
    }

    #[test]
    fn overlap_of_known_squares() {
        let a = square(0.0, 0.0, 10.0);
        assert_eq!(overlap(&a, &a), 1.0);
        // Shifted by half its side: intersection 50, union 150.
        let b = square(5.0, 0.0, 10.0);
        assert!((overlap(&a, &b) - 1.0 / 3.0).abs() < 0.01, "{}", overlap(&a, &b));
        assert_eq!(overlap(&a, &square(20.0, 0.0, 10.0)), 0.0);
        // The same square traversed the other way round is the same region.
        let mut r = a.clone();
        r.reverse();
        assert_eq!(overlap(&a, &r), 1.0);
    }
}
