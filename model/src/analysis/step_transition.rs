//! The step-to-step transition of each leg's cycle: where the other foot lands (% of the cycle) and,
//! between that touch-down and this foot's toe-off (the double support; or, when this foot leaves
//! first, the gap until the other lands), the change of this trailing leg's horizontal momentum and
//! of the whole robot's: the figures the EcoWalker-2 study compares between active and passive knee
//! flexion initiation (docs/model.md#analysis-analysis).

use serde::{Deserialize, Serialize};

use crate::physics::kinematics::{V2, leg_momentum};
use crate::physics::static_model::Model;

/// The mean step-to-step transition over cycles (one leg's, or both legs' pooled).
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

/// One cycle's events, window samples: the cycle from `start` to `end`, this foot's toe-off and
/// the other foot's landing in the cycle nearest to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// 0 for the left leg, 1 for the right (whose momentum is the trailing leg's).
    pub side: usize,
    pub start: usize,
    pub end: usize,
    pub toe_off: usize,
    pub landing: usize,
}

impl Transition {
    fn percent(&self, i: usize) -> f64 {
        100.0 * (i as f64 - self.start as f64) / (self.end - self.start) as f64
    }

    /// The other foot's landing, % of the cycle.
    pub fn landing_percent(&self) -> f64 {
        self.percent(self.landing)
    }
}

/// The transitions of one leg (`side`) with cycles `pairs` and toe-offs `toe_offs`, against the
/// other leg's touch-downs `other`; a cycle the other foot does not land in has none.
pub fn transitions(side: usize, pairs: &[(usize, usize)], toe_offs: &[usize], other: &[usize]) -> Vec<Transition> {
    pairs
        .iter()
        .zip(toe_offs)
        .filter_map(|(&(start, end), &toe_off)| {
            let landing = *other.iter().filter(|&&t| t > start && t < end).min_by_key(|&&t| t.abs_diff(toe_off))?;
            Some(Transition { side, start, end, toe_off, landing })
        })
        .collect()
}

/// The velocity columns the momenta are computed from, window samples: the trunk's (x, z) and each
/// leg's joint angles and rates (hip, knee, ankle, toe).
pub struct BodyColumns<'a> {
    pub trunk_v: [&'a [f64]; 2],
    pub angles: [[&'a [f64]; 4]; 2],
    pub rates: [[&'a [f64]; 4]; 2],
}

/// Horizontal momenta at a sample, kg m/s, computed where they are asked for (a few samples a
/// cycle), never over the whole window.
pub struct Momenta<'a> {
    pub model: &'a Model,
    pub columns: BodyColumns<'a>,
}

impl Momenta<'_> {
    /// Leg `side`'s at sample `i`.
    pub fn leg(&self, side: usize, i: usize) -> f64 {
        let c = &self.columns;
        let hip_vel = V2::new(c.trunk_v[0][i], c.trunk_v[1][i]);
        leg_momentum(self.model, hip_vel, c.angles[side].map(|col| col[i]), c.rates[side].map(|col| col[i])).x
    }

    /// The robot's (trunk and both legs) at sample `i`.
    pub fn robot(&self, i: usize) -> f64 {
        self.model.trunk_mass * self.columns.trunk_v[0][i] + self.leg(0, i) + self.leg(1, i)
    }
}

/// The mean over `transitions` (of one leg or both), with the horizontal momenta `leg(side, i)`
/// and `robot(i)`; NaN figures when there are none.
pub fn mean(
    transitions: &[Transition],
    leg: impl Fn(usize, usize) -> f64,
    robot: impl Fn(usize) -> f64,
) -> StepTransition {
    let n = transitions.len() as f64;
    let mut sum = [0.0; 3];
    for t in transitions {
        let (first, last) = (t.landing.min(t.toe_off), t.landing.max(t.toe_off));
        sum[0] += t.percent(t.toe_off) - t.landing_percent();
        sum[1] += leg(t.side, last) - leg(t.side, first);
        sum[2] += robot(last) - robot(first);
    }
    let [double_support, leg, robot] = sum.map(|s| if transitions.is_empty() { f64::NAN } else { s / n });
    StepTransition {
        cycles: transitions.len(),
        double_support_percent: double_support,
        trailing_leg_momentum_change_kg_mps: leg,
        com_momentum_change_kg_mps: robot,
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
        let ts = transitions(0, &pairs, &toe_offs, &other);
        assert_eq!(ts.iter().map(Transition::landing_percent).collect::<Vec<_>>(), vec![50.0, 50.0]);
        let leg = |_: usize, i: usize| i as f64 * 0.01;
        let robot = |i: usize| 2.0 * leg(0, i);
        let t = mean(&ts, leg, robot);
        assert_eq!(t.cycles, 2);
        assert!((t.double_support_percent - 10.0).abs() < 1e-12);
        assert!((t.trailing_leg_momentum_change_kg_mps - 0.1).abs() < 1e-12);
        assert!((t.com_momentum_change_kg_mps - 0.2).abs() < 1e-12);
        // The other foot lands after this one's toe-off: no double support, the gap between them.
        let gap = mean(&transitions(0, &pairs, &toe_offs, &[70, 170]), leg, robot);
        assert_eq!(gap.cycles, 2);
        assert!((gap.double_support_percent + 10.0).abs() < 1e-12);
        assert!((gap.trailing_leg_momentum_change_kg_mps - 0.1).abs() < 1e-12);
        // No landing of the other foot inside the cycles: nothing to average.
        let none = mean(&transitions(0, &pairs, &toe_offs, &[250]), leg, robot);
        assert_eq!(none.cycles, 0);
        assert!(none.trailing_leg_momentum_change_kg_mps.is_nan());
    }
}
