//! Gait stability (docs/stability.md): the walk's return map on a section at a fixed phase of the
//! left leg's oscillator, its fixed point, the Floquet multipliers of a finite-difference Jacobian
//! over the whole state of plant and controller, and a sampled basin of attraction.
//!
//! The section is a phase of the CPG because the CPG is a clock: the controller's oscillators take
//! no feedback from the body, so every perturbation of the body reaches the section at the same
//! tick, and the section needs no event of the walk (a touch-down, which a perturbation can move
//! or remove).

pub mod basin;
pub mod clocked;
pub mod floquet;
pub mod return_map;

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

use crate::config::Config;
use crate::simulate::Simulation;
use clocked::Clocked;
use return_map::NoReturn;

/// How the analysis runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Options {
    /// The section: the left oscillator's phase, cycles in `[0, 1)`.
    pub section_phase_cycles: f64,
    /// Walked before the analysis (the start-up ramp and the approach to the gait), s.
    pub transient_s: f64,
    /// Returns iterated from there to settle on the fixed point.
    pub settle_cycles: usize,
    /// Returns after those whose states on the section are compared (periodic or not) and kept as
    /// the gait's states for the basin.
    pub sample_cycles: usize,
    /// The finite differences' step, a fraction of each coordinate's scale.
    pub step: f64,
}

impl Options {
    /// The section's phase, rad.
    pub fn section_phase_rad(&self) -> f64 {
        self.section_phase_cycles * std::f64::consts::TAU
    }
}

impl Default for Options {
    fn default() -> Self {
        Options { section_phase_cycles: 0.0, transient_s: 60.0, settle_cycles: 20, sample_cycles: 20, step: 1e-6 }
    }
}

/// A gait counts as periodic when its states on the section after settling differ by less than
/// this (largest coordinate, in the units of [`Clocked::scales`]): the rounding of a cycle of
/// thousands of steps, far below any physical difference.
pub const PERIODIC_TOLERANCE: f64 = 1e-8;

/// Returns the tangent vector of the Lyapunov multiplier is carried through, and those of them
/// not counted (the vector turning into the leading direction).
pub const LYAPUNOV_RETURNS: usize = 60;
pub const LYAPUNOV_WARM_UP: usize = 10;

/// One multiplier.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Multiplier {
    pub re: f64,
    pub im: f64,
    pub modulus: f64,
}

impl From<Complex<f64>> for Multiplier {
    fn from(c: Complex<f64>) -> Self {
        Multiplier { re: c.re, im: c.im, modulus: c.norm() }
    }
}

/// The Floquet multipliers of a periodic gait.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Floquet {
    pub step: f64,
    /// Largest modulus first.
    pub multipliers: Vec<Multiplier>,
    /// The same with half the step.
    pub multipliers_half_step: Vec<Multiplier>,
    pub largest_modulus: f64,
    /// |largest at half the step - largest| / largest.
    pub halving_change: f64,
    /// The largest multiplier's eigenvector's main components (name, |component| of the unit vector).
    pub largest_direction: Vec<(String, f64)>,
}

/// The analysis of one gait.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stability {
    pub section_phase_cycles: f64,
    /// The time of one return, s.
    pub return_time_s: f64,
    /// The largest difference between the states on the section of `sample_cycles` returns
    /// (scaled units); periodic when below [`PERIODIC_TOLERANCE`].
    pub spread: f64,
    pub periodic: bool,
    /// The multipliers; none for a gait that is not periodic (its return map has no fixed point).
    pub floquet: Option<Floquet>,
    /// The largest Lyapunov multiplier of the return map along the gait (periodic or not), over
    /// [`LYAPUNOV_RETURNS`] returns: for a periodic gait the largest multiplier's modulus again.
    pub lyapunov_multiplier: f64,
    /// Every coordinate's name and its value on the section (SI).
    pub coordinates: Vec<(String, f64)>,
}

/// Why an analysis could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StabilityError {
    #[error("the walk did not reach a gait: {0}")]
    NoGait(NoReturn),
    #[error("a perturbed return for the Jacobian did not happen: {0}")]
    Jacobian(NoReturn),
    #[error("bad option: {0}")]
    Option(String),
}

/// A gait on the section: its state after settling and the states of the returns that follow.
#[derive(Debug, Clone)]
pub struct Gait<S> {
    pub fixed: return_map::FixedPoint<S>,
    /// The coordinates on the section of `sample_cycles` returns after `fixed`.
    pub samples: Vec<Vec<f64>>,
    pub spread: f64,
}

/// `config`'s walk, the transient walked, on the section.
pub fn walk_to_gait(config: &Config, o: &Options) -> Result<Gait<Simulation>, StabilityError> {
    check(o)?;
    let mut sim = Simulation::new(config);
    let ticks = (o.transient_s / sim.controller.settings.period).round() as u64;
    for _ in 0..ticks {
        Clocked::tick(&mut sim).map_err(|e| StabilityError::NoGait(NoReturn::Stopped(e)))?;
    }
    settle(&sim, o)
}

/// `start` settled on the section and sampled.
pub fn settle<S: Clocked>(start: &S, o: &Options) -> Result<Gait<S>, StabilityError> {
    check(o)?;
    let phase = o.section_phase_rad();
    let fixed = return_map::fixed_point(start, phase, o.settle_cycles).map_err(StabilityError::NoGait)?;
    let scales = start.scales();
    let mut samples = vec![fixed.state.coordinates()];
    let mut s = fixed.state.clone();
    for _ in 0..o.sample_cycles {
        s = return_map::next_crossing(&s, phase).map_err(StabilityError::NoGait)?.state;
        samples.push(s.coordinates());
    }
    let spread =
        samples.iter().flat_map(|a| samples.iter().map(|b| return_map::distance(a, b, &scales))).fold(0.0, f64::max);
    Ok(Gait { fixed, samples, spread })
}

/// The configuration the multipliers are taken of: `config` with ideal encoders. The encoders'
/// rounding (a step of 3.5e-5 rad) makes the return map a staircase: a perturbation smaller than a
/// step changes nothing the controller sees and a larger one jumps, so a finite difference of the
/// real map is either zero or a jump, never the gait's linear response, and the map is linear only
/// for perturbations far below a step (docs/stability.md shows the scan).
pub fn linearisable(config: &Config) -> Config {
    let mut c = config.clone();
    c.controller.encoder_counts_per_joint_rev = 0.0;
    c
}

/// Checks the options: the section's phase in [0, 1), the step in (0, 0.1], the transient finite.
pub fn check(o: &Options) -> Result<(), StabilityError> {
    if !(0.0..1.0).contains(&o.section_phase_cycles) {
        return Err(StabilityError::Option(format!(
            "the section's phase is {} cycles; it must be in [0, 1)",
            o.section_phase_cycles
        )));
    }
    if !(o.step > 0.0 && o.step <= 0.1) {
        return Err(StabilityError::Option(format!("the step is {}; it must be in (0, 0.1]", o.step)));
    }
    if !(o.transient_s >= 0.0 && o.transient_s.is_finite()) {
        return Err(StabilityError::Option(format!("the transient is {} s; it must be 0 or more", o.transient_s)));
    }
    Ok(())
}

/// The stability of `gait` (a system settled on the section `o.section_phase_cycles`): periodic or
/// not, and for a periodic one its multipliers at `o.step` and at half of it.
pub fn analyse<S: Clocked>(gait: &Gait<S>, o: &Options) -> Result<Stability, StabilityError> {
    check(o)?;
    let s = &gait.fixed.state;
    let periodic = gait.spread < PERIODIC_TOLERANCE;
    let floquet = if periodic { Some(floquet_of(s, o)?) } else { None };
    let phase = o.section_phase_rad();
    let lyapunov_multiplier = floquet::lyapunov_multiplier(s, phase, o.step, LYAPUNOV_RETURNS, LYAPUNOV_WARM_UP)
        .map_err(StabilityError::Jacobian)?;
    Ok(Stability {
        section_phase_cycles: o.section_phase_cycles,
        return_time_s: gait.fixed.return_ticks * s.period(),
        spread: gait.spread,
        periodic,
        floquet,
        lyapunov_multiplier,
        coordinates: s.names().into_iter().zip(s.coordinates()).collect(),
    })
}

fn floquet_of<S: Clocked>(s: &S, o: &Options) -> Result<Floquet, StabilityError> {
    let phase = o.section_phase_rad();
    let j = floquet::jacobian(s, phase, o.step).map_err(StabilityError::Jacobian)?;
    let half = floquet::jacobian(s, phase, o.step / 2.0).map_err(StabilityError::Jacobian)?;
    let m = floquet::multipliers(&j);
    let mh = floquet::multipliers(&half);
    let largest = m.first().map_or(0.0, |c| c.norm());
    let largest_half = mh.first().map_or(0.0, |c| c.norm());
    let names = s.names();
    let direction = m.first().map(|&l| floquet::in_words(&floquet::eigenvector(&j, l), &names, 3)).unwrap_or_default();
    Ok(Floquet {
        step: o.step,
        multipliers: m.into_iter().map(Multiplier::from).collect(),
        multipliers_half_step: mh.into_iter().map(Multiplier::from).collect(),
        largest_modulus: largest,
        halving_change: if largest > 0.0 { (largest_half - largest).abs() / largest } else { 0.0 },
        largest_direction: direction,
    })
}

#[cfg(test)]
mod tests {
    use super::clocked::Oscillators;
    use super::*;
    use crate::controller::cpg::CpgParams;
    use std::f64::consts::PI;

    fn oscillators(coupling: f64, frequency: f64) -> Oscillators {
        let cpg = CpgParams {
            frequency,
            hip_duty: 0.65,
            knee_duty: 0.65,
            hip_amplitude: 0.5,
            knee_amplitude: 1.0,
            hip_offset: 0.0,
            knee_offset: 0.0,
            hip_swing_steady: 0.05,
            coupling,
            phase_difference: PI,
        };
        Oscillators { cpg, phase: [0.3, 0.3 + PI + 0.2], period: 1e-3 }
    }

    /// The oscillator pair's one multiplier is exp(-2 K / f) (the phase difference's deviation
    /// decays at 2 K): the analysis gives it to 1e-6, on two sections, at frequencies whose cycle
    /// is and is not a whole number of ticks.
    #[test]
    fn the_oscillator_pairs_multiplier_is_known() {
        for (coupling, frequency) in [(0.2, 1.0), (0.5, 0.8), (0.3, 0.7345)] {
            for section in [0.0, 0.37] {
                let o = Options { section_phase_cycles: section, settle_cycles: 400, step: 1e-3, ..Options::default() };
                let gait = settle(&oscillators(coupling, frequency), &o).unwrap();
                let s = analyse(&gait, &o).unwrap();
                let want = (-2.0 * coupling / frequency).exp();
                let f = s.floquet.expect("the oscillators settle on a periodic orbit");
                assert_eq!(f.multipliers.len(), 1);
                let got = f.multipliers[0];
                assert!(
                    (got.re - want).abs() < 1e-6 && got.im == 0.0,
                    "K {coupling}, f {frequency}, section {section}: {got:?}, want {want}"
                );
                assert!((s.return_time_s - 1.0 / frequency).abs() < 1e-9, "{}", s.return_time_s);
            }
        }
    }
}
