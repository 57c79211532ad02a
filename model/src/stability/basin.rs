//! The basin of the gait, sampled: the gait's state on the section, perturbed (a push, a jump of
//! the controller's phases against the body, both ankles bent), walked on for a number of cycles;
//! it has returned when its state on the section is within a tolerance of the gait's.

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

use crate::conventions::{Joint, Side, X, q_index};
use crate::simulate::{Outcome, Simulation};

use super::clocked::{Clocked, position_coordinate, velocity_coordinate};
use super::return_map::{NoReturn, distance, next_crossing};

/// One perturbation of the gait's state on the section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Perturbation {
    /// Added to the whole robot's forward speed, m/s.
    pub push_mps: f64,
    /// Added to both oscillators' phases (the controller jumps ahead of the body), cycles.
    pub phase_cycles: f64,
    /// Added to both ankle angles (dorsiflexion positive), deg.
    pub ankle_deg: f64,
}

/// What became of a perturbed gait.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "fate", rename_all = "snake_case")]
pub enum Fate {
    /// Back within the tolerance of the gait on the section after `cycles` returns.
    Returned { cycles: usize },
    /// Walked every cycle asked for but is still `distance` (in scaled units) from the gait.
    Away { distance: f64 },
    /// Fell (or diverged) at `t` s of its walk.
    Fell { t: f64 },
}

impl Fate {
    pub fn returned(&self) -> bool {
        matches!(self, Fate::Returned { .. })
    }
    pub fn name(&self) -> &'static str {
        match self {
            Fate::Returned { .. } => "returned",
            Fate::Away { .. } => "away",
            Fate::Fell { .. } => "fell",
        }
    }
}

/// `gait` (on the section) perturbed by `p`; the integrator's memory moves with the state.
pub fn perturbed(gait: &Simulation, p: &Perturbation) -> Simulation {
    let mut s = gait.clone();
    let mut y = s.coordinates();
    y[velocity_coordinate(X)] += p.push_mps;
    for side in Side::BOTH {
        y[position_coordinate(q_index(side, Joint::Ankle))] += p.ankle_deg.to_radians();
    }
    s.set_coordinates(&y);
    s.set_clock(s.clock() + TAU * p.phase_cycles);
    s
}

/// Walks `gait` perturbed by `p` for up to `cycles` returns to the section `phase`; returned when
/// the state on the section is within `tolerance` (largest coordinate difference, in the units of
/// [`Clocked::scales`]) of one of the gait's own states there, `targets` (one for a periodic gait;
/// a gait that is not periodic visits many).
pub fn fate(
    gait: &Simulation,
    targets: &[Vec<f64>],
    phase: f64,
    p: &Perturbation,
    cycles: usize,
    tolerance: f64,
) -> Fate {
    let scales = gait.scales();
    let mut s = perturbed(gait, p);
    let mut d = f64::INFINITY;
    for k in 1..=cycles {
        match next_crossing(&s, phase) {
            Ok(c) => s = c.state,
            Err(NoReturn::Stopped(o)) => {
                let t = match o {
                    Outcome::Fell { t, .. } | Outcome::Diverged { t, .. } => t,
                    Outcome::Walked => f64::NAN,
                };
                return Fate::Fell { t: t - gait.plant.state().t };
            }
            Err(NoReturn::NoCrossing { .. }) => return Fate::Away { distance: d },
        }
        let y = s.coordinates();
        d = targets.iter().map(|t| distance(&y, t, &scales)).fold(f64::INFINITY, f64::min);
        if d < tolerance {
            return Fate::Returned { cycles: k };
        }
    }
    Fate::Away { distance: d }
}
