//! The return map on the section `clock = phase`: from a state on the section, the ticks until the
//! clock comes round to the section again, and the state there. The section falls between two
//! ticks; the state on it is the linear interpolation of the two ticks' coordinates at the
//! fraction of the tick where the clock passes the section (the clock advances almost uniformly,
//! so the fraction is that of time), and the system restarts from there.

use std::f64::consts::TAU;

use crate::controller::cpg::{wrap_pi, wrap_tau};
use crate::simulate::Outcome;

use super::clocked::Clocked;

/// Why a return did not happen.
#[derive(Debug, Clone, PartialEq)]
pub enum NoReturn {
    /// The robot fell or the state diverged on the way.
    Stopped(Outcome),
    /// The clock did not come round within `ticks` (it does not advance).
    NoCrossing { ticks: u64 },
}

impl std::fmt::Display for NoReturn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NoReturn::Stopped(Outcome::Fell { t, hip_height }) => {
                write!(f, "the robot fell at {t:.3} s (hip {hip_height:.3} m)")
            }
            NoReturn::Stopped(Outcome::Diverged { t, error }) => write!(f, "the state diverged at {t:.3} s: {error}"),
            NoReturn::Stopped(Outcome::Walked) => write!(f, "stopped"),
            NoReturn::NoCrossing { ticks } => write!(f, "the clock did not reach the section within {ticks} ticks"),
        }
    }
}

/// A state on the section after a run of ticks.
#[derive(Debug, Clone)]
pub struct Crossing<S> {
    /// The system on the section: its clock at the section's phase exactly.
    pub state: S,
    /// Ticks from the start to the section (the fractional part is where between two ticks).
    pub ticks: f64,
}

/// Runs `start` until its clock next reaches `phase` (rad; at least a tick ahead: a state on the
/// section returns after a whole turn) and returns the interpolated state there.
pub fn next_crossing<S: Clocked>(start: &S, phase: f64) -> Result<Crossing<S>, NoReturn> {
    let mut need = wrap_tau(phase - start.clock());
    if need < 1e-12 {
        need = TAU;
    }
    let mut s = start.clone();
    let mut advanced = 0.0;
    // A turn takes 1/f; ten turns' worth of ticks means the clock is stuck.
    let limit = 1_000_000u64;
    for n in 0..limit {
        let before = s.save();
        let clock0 = s.clock();
        s.tick().map_err(NoReturn::Stopped)?;
        let step = wrap_pi(s.clock() - clock0);
        if advanced + step >= need {
            let fraction = (need - advanced) / step;
            let y1 = s.coordinates();
            // Back to the tick before the section, and from there to the section.
            s.restore(before);
            let y: Vec<f64> = s.coordinates().iter().zip(&y1).map(|(a, b)| a + fraction * (b - a)).collect();
            s.set_coordinates(&y);
            s.set_clock(phase);
            return Ok(Crossing { state: s, ticks: n as f64 + fraction });
        }
        advanced += step;
    }
    Err(NoReturn::NoCrossing { ticks: limit })
}

/// The return map in coordinates: `y` placed on the section of `base` (its clock set to `phase`),
/// run round once.
pub fn map<S: Clocked>(base: &S, phase: f64, y: &[f64]) -> Result<Vec<f64>, NoReturn> {
    let mut s = base.clone();
    s.set_clock(phase);
    s.set_coordinates(y);
    Ok(next_crossing(&s, phase)?.state.coordinates())
}

/// The map's fixed point, if the gait has one, found by iterating the map from `start` (the gait
/// is the attractor, so the iterates converge to it at the rate of the largest multiplier): the
/// state on the section after `cycles` returns and the length of the last return (ticks). Whether
/// it is fixed, the returns after it say (`settle`'s spread).
#[derive(Debug, Clone)]
pub struct FixedPoint<S> {
    pub state: S,
    pub return_ticks: f64,
}

pub fn fixed_point<S: Clocked>(start: &S, phase: f64, cycles: usize) -> Result<FixedPoint<S>, NoReturn> {
    let mut c = next_crossing(start, phase)?;
    for _ in 0..cycles.max(1) {
        c = next_crossing(&c.state, phase)?;
    }
    Ok(FixedPoint { state: c.state, return_ticks: c.ticks })
}

/// The largest coordinate difference of `a` and `b`, each in its unit of `scales`.
pub fn distance(a: &[f64], b: &[f64], scales: &[f64]) -> f64 {
    a.iter().zip(b).zip(scales).map(|((x, y), s)| ((x - y) / s).abs()).fold(0.0, f64::max)
}
