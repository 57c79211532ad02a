//! Phase-scheduled gains: for each of hip and knee, a window of its leg's oscillator cycle in which
//! the PD gains are scaled (down to zero current), with stepped or raised-cosine transitions. The
//! paper's controller is the empty schedule: every factor is exactly 1, so its currents are bit for
//! bit those without a schedule. What the paper proposes as its next step ("switching knee and hip
//! actuators to low gain control in selected parts of the gait cycle"), docs/model.md.

use std::f64::consts::{PI, TAU};

/// One joint's low-gain window: from `start` to `end` (fractions of the cycle, across 1 when `end`
/// is before `start`; equal: no window), with `kp` and `kd` multiplied by the factors inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainWindow {
    pub start: f64,
    pub end: f64,
    pub kp_factor: f64,
    pub kd_factor: f64,
}

/// Both joints' windows (up to two each, not overlapping) and the length of their transitions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainSchedule {
    pub hip: [GainWindow; 2],
    pub knee: [GainWindow; 2],
    /// Length of the change of the gains at each edge, inside the window, fraction of the cycle
    /// (0 = stepped).
    pub transition: f64,
}

impl GainSchedule {
    /// The factors (kp, kd) of a joint's `windows` at `cycle` (the leg's phase as a fraction of its
    /// cycle): those of the window `cycle` is in, exactly 1 outside every window.
    pub fn factors(&self, windows: &[GainWindow; 2], cycle: f64) -> (f64, f64) {
        let [first, second] = windows;
        let inside = self.window_factors(first, cycle);
        if inside == (1.0, 1.0) { self.window_factors(second, cycle) } else { inside }
    }

    /// The factors (kp, kd) of one `window` at `cycle`: exactly 1 outside it.
    pub fn window_factors(&self, window: &GainWindow, cycle: f64) -> (f64, f64) {
        // The paper's controller pays nothing for the schedule it does not have.
        if window.start == window.end {
            return (1.0, 1.0);
        }
        let w = self.weight(window, cycle);
        if w == 0.0 {
            return (1.0, 1.0);
        }
        (1.0 + w * (window.kp_factor - 1.0), 1.0 + w * (window.kd_factor - 1.0))
    }

    /// Each motor's factors (kp, kd), motor order (left hip, left knee, right hip, right knee), at
    /// the oscillators' `phases` (left, right; rad).
    pub fn motor_factors(&self, phases: [f64; 2]) -> [(f64, f64); 4] {
        std::array::from_fn(|i| {
            let window = if i % 2 == 0 { &self.hip } else { &self.knee };
            self.factors(window, phases[i / 2] / TAU)
        })
    }

    /// How far into the window `cycle` is: 0 outside, 1 inside but for the transitions, which rise
    /// as a raised cosine over `transition` from each edge.
    pub fn weight(&self, window: &GainWindow, cycle: f64) -> f64 {
        let length = window_length(window.start, window.end);
        let into = (cycle - window.start).rem_euclid(1.0);
        if into >= length {
            return 0.0;
        }
        if self.transition <= 0.0 {
            return 1.0;
        }
        let edge = (into.min(length - into) / self.transition).min(1.0);
        0.5 - 0.5 * crate::trig::cos(PI * edge)
    }
}

/// Whether two windows `(start, end)` (fractions of the cycle, each across 1 when its end is before
/// its start) share any part of the cycle; an empty window overlaps nothing.
pub fn windows_overlap(a: (f64, f64), b: (f64, f64)) -> bool {
    let (la, lb) = (window_length(a.0, a.1), window_length(b.0, b.1));
    if la == 0.0 || lb == 0.0 {
        return false;
    }
    // Each starts inside the other, or the other way round.
    (b.0 - a.0).rem_euclid(1.0) < la || (a.0 - b.0).rem_euclid(1.0) < lb
}

/// The length of the window from `start` to `end` (fractions of the cycle, across 1 when `end` is
/// before `start`), what the configuration's check and the schedule both read.
pub fn window_length(start: f64, end: f64) -> f64 {
    (end - start).rem_euclid(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const NONE: GainWindow = GainWindow { start: 0.0, end: 0.0, kp_factor: 1.0, kd_factor: 1.0 };

    fn schedule(start: f64, end: f64, transition: f64) -> GainSchedule {
        let knee = GainWindow { start, end, kp_factor: 0.0, kd_factor: 0.25 };
        GainSchedule { hip: [NONE; 2], knee: [knee, NONE], transition }
    }

    #[test]
    fn a_stepped_window_scales_inside_only_and_may_cross_the_cycles_end() {
        let s = schedule(0.55, 0.75, 0.0);
        assert_eq!(s.factors(&s.knee, 0.54), (1.0, 1.0));
        assert_eq!(s.factors(&s.knee, 0.55), (0.0, 0.25));
        assert_eq!(s.factors(&s.knee, 0.7), (0.0, 0.25));
        assert_eq!(s.factors(&s.knee, 0.75), (1.0, 1.0));
        assert_eq!(s.factors(&s.hip, 0.6), (1.0, 1.0), "the empty window");
        let across = schedule(0.9, 0.1, 0.0);
        assert_eq!(across.factors(&across.knee, 0.95), (0.0, 0.25));
        assert_eq!(across.factors(&across.knee, 0.05), (0.0, 0.25));
        assert_eq!(across.factors(&across.knee, 0.5), (1.0, 1.0));
    }

    #[test]
    fn a_smooth_window_ramps_over_its_transitions() {
        let s = schedule(0.5, 0.8, 0.05);
        let w = &s.knee[0];
        assert_eq!(s.weight(w, 0.5), 0.0);
        assert!((s.weight(w, 0.525) - 0.5).abs() < 1e-12);
        assert_eq!(s.weight(w, 0.6), 1.0);
        assert!((s.weight(w, 0.775) - 0.5).abs() < 1e-9);
        let (kp, kd) = s.factors(&s.knee, 0.525);
        assert!((kp - 0.5).abs() < 1e-12 && (kd - 0.625).abs() < 1e-12, "{kp} {kd}");
    }

    #[test]
    fn a_joints_second_window_has_its_own_factors() {
        let mut s = schedule(0.55, 0.7, 0.0);
        s.knee[1] = GainWindow { start: 0.9, end: 0.05, kp_factor: 0.5, kd_factor: 1.0 };
        assert_eq!(s.factors(&s.knee, 0.6), (0.0, 0.25));
        assert_eq!(s.factors(&s.knee, 0.95), (0.5, 1.0));
        assert_eq!(s.factors(&s.knee, 0.02), (0.5, 1.0));
        assert_eq!(s.factors(&s.knee, 0.8), (1.0, 1.0));
        let f = s.motor_factors([0.6 * TAU, 0.95 * TAU]);
        assert_eq!(f, [(1.0, 1.0), (0.0, 0.25), (1.0, 1.0), (0.5, 1.0)]);
    }

    #[test]
    fn overlapping_windows_are_told_apart_from_neighbours() {
        assert!(windows_overlap((0.5, 0.7), (0.6, 0.8)));
        assert!(windows_overlap((0.5, 0.7), (0.4, 0.9)), "one inside the other");
        assert!(windows_overlap((0.9, 0.1), (0.05, 0.2)), "across the cycle's end");
        assert!(!windows_overlap((0.5, 0.7), (0.7, 0.9)), "end to start");
        assert!(!windows_overlap((0.9, 0.1), (0.1, 0.9)));
        assert!(!windows_overlap((0.5, 0.7), (0.0, 0.0)), "an empty window");
    }
}
