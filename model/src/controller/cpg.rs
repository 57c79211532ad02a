//! The paper's central pattern generator (Methods, eqs. 1-6), exactly as written.
//!
//! Two phase oscillators, one per leg: `dPhi_i/dt = 2 pi f + sum_j alpha C_ij sin(Phi_j - Phi_i - Phi^d_ij)`
//! with `C = [[0, 1], [1, 0]]` and `Phi^d_12 = -Phi^d_21 = ` the desired phase difference (pi).
//! Hip: `theta = A_hip cos(phi) + offset_hip` with the three-piece map [`hip_phase`];
//! knee: `theta = A_knee sin(phi) + offset_knee` with the two-piece map [`knee_phase`].

use std::f64::consts::{PI, TAU};

// The model's own sine and cosine, not the platform's libm (whose last bits differ between glibc and
// Windows' C runtime): the controller FMU computes the same references on every platform.
use crate::trig::{cos, sin};

/// CPG parameters in SI (rad, Hz, 1/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CpgParams {
    pub frequency: f64,
    pub hip_duty: f64,
    pub knee_duty: f64,
    pub hip_amplitude: f64,
    pub knee_amplitude: f64,
    pub hip_offset: f64,
    pub knee_offset: f64,
    pub hip_swing_steady: f64,
    pub coupling: f64,
    /// Desired phase of the right oscillator ahead of the left, rad.
    pub phase_difference: f64,
}

/// The hip's phase map `phi(Phi)` for `Phi` in `[0, 2 pi)` (eq. 4).
pub fn hip_phase(phase: f64, duty: f64, steady: f64) -> f64 {
    if phase < TAU * duty {
        phase / (2.0 * duty)
    } else if phase < TAU * (1.0 - steady) {
        (phase + TAU * (1.0 - 2.0 * duty - steady)) / (2.0 * (1.0 - duty - steady))
    } else {
        TAU
    }
}

/// The knee's phase map `phi(Phi)` for `Phi` in `[0, 2 pi)` (eq. 6).
pub fn knee_phase(phase: f64, duty: f64) -> f64 {
    if phase < TAU * duty { 0.0 } else { (phase - TAU * duty) / (2.0 * (1.0 - duty)) }
}

impl CpgParams {
    /// Hip and knee reference angles of one leg at oscillator phase `phase`, rad.
    pub fn references(&self, phase: f64) -> [f64; 2] {
        let p = wrap_tau(phase);
        let hip = self.hip_amplitude * cos(hip_phase(p, self.hip_duty, self.hip_swing_steady)) + self.hip_offset;
        let knee = self.knee_amplitude * sin(knee_phase(p, self.knee_duty)) + self.knee_offset;
        [hip, knee]
    }

    /// Phase rates of the two coupled oscillators (eq. 2).
    pub fn phase_rates(&self, phase: [f64; 2]) -> [f64; 2] {
        let w = TAU * self.frequency;
        let d = self.phase_difference;
        // The two coupling terms are sin(x) and sin(-x): one sine (x and -x round alike, sin is odd).
        let coupling = self.coupling * sin(phase[1] - phase[0] - d);
        [w + coupling, w - coupling]
    }

    /// Advances the phases by `h` with one classical Runge-Kutta step; phases wrapped to `[0, 2 pi)`.
    pub fn advance(&self, phase: [f64; 2], h: f64) -> [f64; 2] {
        let add = |p: [f64; 2], k: [f64; 2], s: f64| [p[0] + s * k[0], p[1] + s * k[1]];
        let k1 = self.phase_rates(phase);
        let k2 = self.phase_rates(add(phase, k1, h / 2.0));
        let k3 = self.phase_rates(add(phase, k2, h / 2.0));
        let k4 = self.phase_rates(add(phase, k3, h));
        std::array::from_fn(|i| wrap_tau(phase[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])))
    }
}

/// `x.rem_euclid(2 pi)`, bit for bit, without its division for the phases of one step, which lie
/// within a turn of `[0, 2 pi)` (`x - 2 pi` is exact there).
#[inline]
pub fn wrap_tau(x: f64) -> f64 {
    if (0.0..TAU).contains(&x) {
        x
    } else if (TAU..2.0 * TAU).contains(&x) {
        x - TAU
    } else if x < 0.0 && x > -TAU {
        x + TAU
    } else {
        x.rem_euclid(TAU)
    }
}

/// Phase difference wrapped to `(-pi, pi]`.
pub fn wrap_pi(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(TAU) - PI;
    if y == -PI { PI } else { y }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> CpgParams {
        CpgParams {
            frequency: 1.0,
            hip_duty: 0.65,
            knee_duty: 0.65,
            hip_amplitude: 30f64.to_radians(),
            knee_amplitude: 70f64.to_radians(),
            hip_offset: 5f64.to_radians(),
            knee_offset: 2f64.to_radians(),
            hip_swing_steady: 0.05,
            coupling: 5.0,
            phase_difference: PI,
        }
    }

    #[test]
    fn wrap_tau_is_rem_euclid_bit_for_bit() {
        let edges = [0.0, -0.0, TAU, -TAU, 2.0 * TAU, -2.0 * TAU, 1e-300, -1e-300, 3e5, -3e5];
        let near = edges.iter().flat_map(|&e: &f64| [e, e.next_up(), e.next_down()]);
        let grid = (-40_000..40_000).map(|i| i as f64 * 4.1e-4);
        for x in near.chain(grid) {
            assert_eq!(wrap_tau(x).to_bits(), x.rem_euclid(TAU).to_bits(), "at {x:e}");
        }
        assert!(wrap_tau(f64::NAN).is_nan());
    }

    #[test]
    fn oscillators_lock_half_a_cycle_apart_from_any_start() {
        let p = params();
        // Every start on a grid, including ones a hair from the unstable in-phase equilibrium.
        // Start 0 (exactly in phase) is the unstable equilibrium, tested below.
        let starts = (1..24).map(|k| k as f64 / 24.0 * TAU).chain([1e-3, -1e-3, PI + 1e-6]);
        for start in starts {
            let mut ph = [0.3, (0.3 + start).rem_euclid(TAU)];
            for _ in 0..20_000 {
                ph = p.advance(ph, 1e-3);
            }
            let diff = wrap_pi(ph[1] - ph[0]);
            assert!((diff.abs() - PI).abs() < 1e-6, "start {start}: locked at {diff}");
        }
    }

    #[test]
    fn in_phase_start_is_the_unstable_equilibrium() {
        // Documented: the exactly in-phase start never leaves; any disturbance does (test above).
        let p = params();
        let mut ph = [1.0, 1.0];
        for _ in 0..5000 {
            ph = p.advance(ph, 1e-3);
        }
        assert!(wrap_pi(ph[1] - ph[0]).abs() < 1e-9);
    }

    #[test]
    fn locked_oscillators_run_at_the_gait_frequency() {
        let p = params();
        let mut ph = [0.0, PI];
        let mut unwrapped = 0.0;
        for _ in 0..1000 {
            let next = p.advance(ph, 1e-3);
            unwrapped += wrap_pi(next[0] - ph[0]);
            ph = next;
        }
        assert!((unwrapped - TAU).abs() < 1e-9, "{unwrapped}");
    }

    #[test]
    fn phase_maps_are_continuous_where_the_paper_says() {
        let p = params();
        let eps = 1e-9;
        // Hip: at 2 pi D, at 2 pi (1 - phi_hip) and across the wrap at 2 pi.
        for b in [TAU * p.hip_duty, TAU * (1.0 - p.hip_swing_steady)] {
            let l = hip_phase(b - eps, p.hip_duty, p.hip_swing_steady);
            let r = hip_phase(b, p.hip_duty, p.hip_swing_steady);
            assert!((l - r).abs() < 1e-6, "hip map jumps at {b}: {l} vs {r}");
        }
        let end = p.references(TAU - eps);
        let start = p.references(0.0);
        assert!((end[0] - start[0]).abs() < 1e-6 && (end[1] - start[1]).abs() < 1e-6);
        // Knee: at 2 pi D_knee.
        let b = TAU * p.knee_duty;
        assert!((knee_phase(b - eps, p.knee_duty) - knee_phase(b, p.knee_duty)).abs() < 1e-6);
        // The maps' ranges: hip 0..2 pi, knee 0..pi.
        assert!((hip_phase(TAU * p.hip_duty, p.hip_duty, p.hip_swing_steady) - PI).abs() < 1e-12);
        assert!((knee_phase(TAU - eps, p.knee_duty) - PI).abs() < 1e-6);
    }

    #[test]
    fn trajectories_have_the_papers_extremes() {
        let p = params();
        let hips: Vec<f64> = (0..10_000).map(|k| p.references(k as f64 / 10_000.0 * TAU)[0]).collect();
        let knees: Vec<f64> = (0..10_000).map(|k| p.references(k as f64 / 10_000.0 * TAU)[1]).collect();
        let max = |v: &[f64]| v.iter().cloned().fold(f64::MIN, f64::max).to_degrees();
        let min = |v: &[f64]| v.iter().cloned().fold(f64::MAX, f64::min).to_degrees();
        assert!((max(&hips) - 35.0).abs() < 1e-6 && (min(&hips) + 25.0).abs() < 1e-3);
        assert!((max(&knees) - 72.0).abs() < 1e-3 && (min(&knees) - 2.0).abs() < 1e-9);
    }
}
