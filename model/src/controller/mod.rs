//! The controller that runs on the robot's computer: the CPG and the PD law, sampled at a fixed rate,
//! with the measured hip and knee angles as its only input (so the same code drives the real robot).

pub mod cpg;
pub mod pd;
pub mod schedule;

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use crate::config::ControllerParams;
use cpg::CpgParams;
use pd::PdGains;
use schedule::GainSchedule;

/// Controller settings in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerSettings {
    pub cpg: CpgParams,
    pub hip: PdGains,
    pub knee: PdGains,
    pub period: f64,
    pub initial_phase: [f64; 2],
    /// Time over which the hip and knee amplitudes ramp up from `startup_fraction` of them, s (0 = no ramp).
    pub startup_ramp: f64,
    /// Share of the amplitudes at the first sample, from which the ramp starts.
    pub startup_fraction: f64,
    /// The hip's and knee's low-gain windows (empty: the paper's controller).
    pub schedule: GainSchedule,
}

impl ControllerSettings {
    pub fn from_config(c: &ControllerParams) -> Self {
        ControllerSettings {
            cpg: CpgParams {
                frequency: c.frequency_hz,
                hip_duty: c.hip_duty_factor,
                knee_duty: c.knee_duty_factor,
                hip_amplitude: c.hip_amplitude_deg.to_radians(),
                knee_amplitude: c.knee_amplitude_deg.to_radians(),
                hip_offset: c.hip_offset_deg.to_radians(),
                knee_offset: c.knee_offset_deg.to_radians(),
                hip_swing_steady: c.hip_swing_steady,
                coupling: c.coupling_per_s,
                phase_difference: c.phase_difference_cycles * TAU,
            },
            hip: PdGains { kp: c.hip_kp_a_per_rad, kd: c.hip_kd_as_per_rad },
            knee: PdGains { kp: c.knee_kp_a_per_rad, kd: c.knee_kd_as_per_rad },
            period: 1.0 / c.rate_hz,
            initial_phase: [c.left_initial_phase_cycles * TAU, c.right_initial_phase_cycles * TAU],
            startup_ramp: c.startup_ramp_s,
            startup_fraction: c.startup_amplitude_fraction,
            schedule: c.gain_schedule(),
        }
    }
}

/// The controller's state: what an FMU saves and restores.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    pub phase: [f64; 2],
    pub previous_error: Option<[f64; 4]>,
    pub ticks: u64,
}

/// One sample's result. Motor order: left hip, left knee, right hip, right knee.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ControllerOutput {
    pub currents: [f64; 4],
    pub references: [f64; 4],
    /// Oscillator phases (left, right) at this sample, rad in `[0, 2 pi)`.
    pub phases: [f64; 2],
    /// The gain schedule's factors on each motor's kp and kd at this sample (1: the paper's gains).
    pub kp_factors: [f64; 4],
    pub kd_factors: [f64; 4],
}

/// The CPG + PD controller.
#[derive(Debug, Clone)]
pub struct Controller {
    pub settings: ControllerSettings,
    pub state: ControllerState,
}

impl Controller {
    pub fn new(settings: ControllerSettings) -> Self {
        let state = ControllerState { phase: settings.initial_phase, previous_error: None, ticks: 0 };
        Controller { settings, state }
    }

    /// The CPG parameters in force now: during the start-up ramp both amplitudes are scaled down.
    pub fn cpg_now(&self) -> cpg::CpgParams {
        let mut p = self.settings.cpg;
        if self.settings.startup_ramp > 0.0 {
            let t = self.state.ticks as f64 * self.settings.period;
            let f0 = self.settings.startup_fraction;
            let s = f0 + (1.0 - f0) * (t / self.settings.startup_ramp).min(1.0);
            p.hip_amplitude *= s;
            p.knee_amplitude *= s;
        }
        p
    }

    /// Reference angles (motor order) at the current phases.
    pub fn references(&self) -> [f64; 4] {
        let p = self.cpg_now();
        let l = p.references(self.state.phase[0]);
        let r = p.references(self.state.phase[1]);
        [l[0], l[1], r[0], r[1]]
    }

    /// The sample the controller would take now from `measured` (motor order), without advancing:
    /// what a co-simulation master reads between setting the inputs and the next `doStep`.
    pub fn sample(&self, measured: [f64; 4]) -> (ControllerOutput, [f64; 4]) {
        let s = &self.settings;
        let references = self.references();
        let error: [f64; 4] = std::array::from_fn(|i| references[i] - measured[i]);
        let factors = s.schedule.motor_factors(self.state.phase);
        let currents = std::array::from_fn(|i| {
            let gains = if i % 2 == 0 { s.hip } else { s.knee };
            let (kp, kd) = factors[i];
            let gains = PdGains { kp: gains.kp * kp, kd: gains.kd * kd };
            pd::current(gains, error[i], self.state.previous_error.map(|p| p[i]), s.period)
        });
        let output = ControllerOutput {
            currents,
            references,
            phases: self.state.phase,
            kp_factors: factors.map(|f| f.0),
            kd_factors: factors.map(|f| f.1),
        };
        (output, error)
    }

    /// One controller sample: measured angles (motor order) in, currents out; then the CPG advances one period.
    pub fn step(&mut self, measured: [f64; 4]) -> ControllerOutput {
        let (out, error) = self.sample(measured);
        self.state.previous_error = Some(error);
        self.state.phase = self.settings.cpg.advance(self.state.phase, self.settings.period);
        self.state.ticks += 1;
        out
    }
}

/// The angle an encoder with `counts` per joint revolution reports (0 = ideal): what the controller measures.
pub fn quantise(angle: f64, counts: f64) -> f64 {
    if counts <= 0.0 {
        return angle;
    }
    let step = TAU / counts;
    (angle / step).round() * step
}
