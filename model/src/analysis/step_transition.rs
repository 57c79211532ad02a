//! The step-to-step transition of each leg's cycle: where the other foot lands (% of the cycle) and,
//! between that touch-down and this foot's toe-off (the double support; or, when this foot leaves
//! first, the gap until the other lands), the change of this trailing leg's horizontal momentum and
//! of the whole robot's: the figures the EcoWalker-2 study compares between active and passive knee
//! flexion initiation (docs/model.md#analysis-analysis).

use serde::{Deserialize, Serialize};

use crate::physics::kinematics::{V2, leg_momentum};
use crate::physics::static_model::Model;

/// One leg's mean step-to-step transition over its cycles.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StepTransition {
    /// Cycles with both events (the other foot landing inside the cycle).
    pub cycles: usize,
    /// From the other foot's touch-down to this foot's toe-off, % of the cycle: the double support,
    /// negative when this foot leaves before the other lands (no double support).
    pub double_support_percent: f64,
    /// This leg's horizontal momentum at the later of the two events less at the earlier, kg m/s.
    pub trailing_leg_momentum_change_kg_mps: f64,
    /// The robot's (trunk and both legs, without the boom) horizontal momentum over the same
    /// interval, kg m/s.
    pub com_momentum_change_kg_mps: f64,
}

/// Horizontal momenta on the analysis grid, kg m/s: each leg's and the whole robot's.
pub struct Momenta {
    pub legs: [Vec<f64>; 2],
    pub robot: Vec<f64>,
}

/// The velocity columns the momenta are computed from, window samples: the trunk's (x, z) and each
/// leg's joint angles and rates (hip, knee, ankle, toe).
pub struct BodyColumns<'a> {
    pub trunk_v: [&'a [f64]; 2],
    pub angles: [[&'a [f64]; 4]; 2],
    pub rates: [[&'a [f64]; 4]; 2],
}

impl Momenta {
    pub fn of(model: &Model, c: &BodyColumns) -> Momenta {
        let n = c.trunk_v[0].len();
        let leg = |s: usize| -> Vec<f64> {
            (0..n)
                .map(|i| {
                    let hip_vel = V2::new(c.trunk_v[0][i], c.trunk_v[1][i]);
                    let q = c.angles[s].map(|col| col[i]);
                    let v = c.rates[s].map(|col| col[i]);
                    leg_momentum(model, hip_vel, q, v).x
                })
                .collect()
        };
        let legs = [leg(0), leg(1)];
        let robot = (0..n).map(|i| model.trunk_mass * c.trunk_v[0][i] + legs[0][i] + legs[1][i]).collect();
        Momenta { legs, robot }
    }
}

/// Each cycle's other-foot touch-down, % of the cycle: the first of `other` inside `(p, q)`; `None`
/// for a cycle without one.
pub fn other_touch_downs(pairs: &[(usize, usize)], other: &[usize]) -> Vec<Option<f64>> {
    pairs
        .iter()
        .map(|&(p, q)| {
            let i = other.partition_point(|&t| t <= p);
            other.get(i).filter(|&&t| t < q).map(|&t| 100.0 * (t - p) as f64 / (q - p) as f64)
        })
        .collect()
}

/// The mean transition of one leg with cycles `pairs`, toe-offs `toe_offs` and the other leg's
/// touch-downs `other` (window samples), `side` 0 (left) or 1 (right) of `momenta`.
pub fn step_transition(
    pairs: &[(usize, usize)],
    toe_offs: &[usize],
    other: &[usize],
    momenta: &Momenta,
    side: usize,
) -> StepTransition {
    let mut sum = StepTransition::default();
    for (&(p, q), &to) in pairs.iter().zip(toe_offs) {
        // The other foot's landing in this cycle nearest to this foot's toe-off.
        let Some(&td) = other.iter().filter(|&&t| t > p && t < q).min_by_key(|&&t| t.abs_diff(to)) else {
            continue;
        };
        let (first, last) = (td.min(to), td.max(to));
        sum.cycles += 1;
        sum.double_support_percent += 100.0 * (to as f64 - td as f64) / (q - p) as f64;
        sum.trailing_leg_momentum_change_kg_mps += momenta.legs[side][last] - momenta.legs[side][first];
        sum.com_momentum_change_kg_mps += momenta.robot[last] - momenta.robot[first];
    }
    if sum.cycles == 0 {
        let nan = f64::NAN;
        return StepTransition {
            cycles: 0,
            double_support_percent: nan,
            trailing_leg_momentum_change_kg_mps: nan,
            com_momentum_change_kg_mps: nan,
        };
    }
    let n = sum.cycles as f64;
    StepTransition {
        cycles: sum.cycles,
        double_support_percent: sum.double_support_percent / n,
        trailing_leg_momentum_change_kg_mps: sum.trailing_leg_momentum_change_kg_mps / n,
        com_momentum_change_kg_mps: sum.com_momentum_change_kg_mps / n,
    }
}

/// The mean of both legs' transitions, weighted by their cycles.
pub fn pooled(l: &StepTransition, r: &StepTransition) -> StepTransition {
    let n = (l.cycles + r.cycles) as f64;
    let mean = |a: f64, b: f64| (a * l.cycles as f64 + b * r.cycles as f64) / n;
    if l.cycles == 0 {
        return *r;
    }
    if r.cycles == 0 {
        return *l;
    }
    StepTransition {
        cycles: l.cycles + r.cycles,
        double_support_percent: mean(l.double_support_percent, r.double_support_percent),
        trailing_leg_momentum_change_kg_mps: mean(
            l.trailing_leg_momentum_change_kg_mps,
            r.trailing_leg_momentum_change_kg_mps,
        ),
        com_momentum_change_kg_mps: mean(l.com_momentum_change_kg_mps, r.com_momentum_change_kg_mps),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transition_runs_from_the_other_landing_to_this_toe_off() {
        // Cycles of 100 samples from 0; toe-off at 60; the other foot lands at 50 of each cycle.
        let pairs = [(0, 100), (100, 200)];
        let toe_offs = [60, 160];
        let other = [50, 150, 250];
        assert_eq!(other_touch_downs(&pairs, &other), vec![Some(50.0), Some(50.0)]);
        let ramp: Vec<f64> = (0..300).map(|i| i as f64 * 0.01).collect();
        let m = Momenta { legs: [ramp.clone(), vec![0.0; 300]], robot: ramp.iter().map(|x| 2.0 * x).collect() };
        let t = step_transition(&pairs, &toe_offs, &other, &m, 0);
        assert_eq!(t.cycles, 2);
        assert!((t.double_support_percent - 10.0).abs() < 1e-12);
        assert!((t.trailing_leg_momentum_change_kg_mps - 0.1).abs() < 1e-12);
        assert!((t.com_momentum_change_kg_mps - 0.2).abs() < 1e-12);
        // The other foot lands after this one's toe-off: no double support, the gap between them.
        let gap = step_transition(&pairs, &toe_offs, &[70, 170], &m, 0);
        assert_eq!(gap.cycles, 2);
        assert!((gap.double_support_percent + 10.0).abs() < 1e-12);
        assert!((gap.trailing_leg_momentum_change_kg_mps - 0.1).abs() < 1e-12);
        // No landing of the other foot inside the cycles: nothing to average.
        let none = step_transition(&pairs, &toe_offs, &[250], &m, 0);
        assert_eq!(none.cycles, 0);
        assert!(none.trailing_leg_momentum_change_kg_mps.is_nan());
    }
}
