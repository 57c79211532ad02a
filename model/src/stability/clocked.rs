//! A system driven by a clock, as the stability analysis sees it: its state as a vector of
//! coordinates beside the clock's phase, one controller tick at a time. The walking robot
//! ([`Simulation`]) is one; the CPG's oscillator pair alone ([`Oscillators`]) is another, whose
//! multiplier is known in closed form (the analysis's test).

use std::collections::VecDeque;

use crate::controller::ControllerState;
use crate::controller::cpg::{CpgParams, wrap_pi, wrap_tau};
use crate::conventions::{Joint, MOTORS, NQ, Side, X, Z, q_index};
use crate::physics::state::State;
use crate::simulate::{Outcome, Simulation};

/// A clocked system: `clock` is the phase that defines the section (rad, in `[0, 2 pi)`), the
/// coordinates are everything else that the next ticks depend on.
pub trait Clocked: Clone {
    /// What one tick changes, saved before it so that the state before the tick can be put back
    /// (the section lies between two ticks). Cheap: a tick's worth, not a copy of the system.
    type Saved;
    fn save(&self) -> Self::Saved;
    fn restore(&mut self, saved: Self::Saved);
    /// The coordinates, in the order of [`Clocked::names`].
    fn coordinates(&self) -> Vec<f64>;
    /// Sets the coordinates, the clock kept.
    fn set_coordinates(&mut self, y: &[f64]);
    /// The clock's phase, rad in `[0, 2 pi)`.
    fn clock(&self) -> f64;
    /// Sets the clock's phase, the coordinates kept.
    fn set_clock(&mut self, phase: f64);
    /// One tick of the system; a fall or a divergence ends it.
    fn tick(&mut self) -> Result<(), Outcome>;
    /// The coordinates' names, in words ("left ankle angle").
    fn names(&self) -> Vec<String>;
    /// Each coordinate's unit of size (the finite differences' steps are a fraction of it and the
    /// Jacobian is taken in these units, so that an angle, a height and a rate compare).
    fn scales(&self) -> Vec<f64>;
    /// The tick's length, s.
    fn period(&self) -> f64;
}

/// Units of size of the robot's coordinates: 1 rad for an angle, 0.1 m for the trunk's height,
/// 10 rad/s for a joint rate, 1 m/s for a trunk speed (a joint's swing and its rate over a cycle
/// of about 1 s are of those sizes).
pub const ANGLE_SCALE_RAD: f64 = 1.0;
pub const HEIGHT_SCALE_M: f64 = 0.1;
pub const RATE_SCALE_RAD_PER_S: f64 = 10.0;
pub const SPEED_SCALE_M_PER_S: f64 = 1.0;
/// Units of size of a motor current in flight (a command delayed by the protocol's latency), A.
pub const CURRENT_SCALE_A: f64 = 1.0;

/// Where generalised position `i` (not `x`) is among the robot's coordinates.
pub const fn position_coordinate(i: usize) -> usize {
    i - Z
}

/// Where generalised velocity `i` is among the robot's coordinates.
pub const fn velocity_coordinate(i: usize) -> usize {
    NQ - Z + i
}

/// Where the CPG's phase difference is; the PD memories and the commands in flight follow it.
const PHASE_COORDINATE: usize = velocity_coordinate(NQ);

/// The robot's coordinates: the trunk's height and the eight joint angles; the trunk's two speeds
/// and the eight joint rates; the CPG's phase difference (right minus left, minus the desired one);
/// the PD law's previous errors (motor order); and, with a command latency, the currents in flight.
/// Left out: the trunk's fore-aft position `x` (nothing depends on where on the belt the robot is,
/// so its multiplier is 1 and says nothing), the left oscillator's phase (the clock), and the
/// integrator's memory of the last step, which moves with the state it belongs to.
impl Clocked for Simulation {
    /// The plant's state, the controller's, the loop's tick count and the commands in flight (empty
    /// without a latency): everything a tick changes that matters to the next (the plant's inputs
    /// are set again by the next tick; its derived values are recomputed after a restore).
    type Saved = (State, ControllerState, u64, VecDeque<[f64; 4]>);

    fn save(&self) -> Self::Saved {
        (self.plant.state().clone(), self.controller.state.clone(), self.ticks, self.in_flight.clone())
    }

    fn restore(&mut self, (state, controller, ticks, in_flight): Self::Saved) {
        self.plant.set_state(state);
        self.controller.state = controller;
        self.ticks = ticks;
        self.in_flight = in_flight;
    }

    fn coordinates(&self) -> Vec<f64> {
        let s = self.plant.state();
        let c = &self.controller;
        let mut y: Vec<f64> = (Z..NQ).map(|i| s.q[i]).collect();
        y.extend(s.v.iter());
        y.push(wrap_pi(c.state.phase[1] - c.state.phase[0] - c.settings.cpg.phase_difference));
        y.extend(c.state.previous_error.unwrap_or([0.0; 4]));
        for command in &self.in_flight {
            y.extend(command);
        }
        y
    }

    fn set_coordinates(&mut self, y: &[f64]) {
        let mut state = self.plant.state().clone();
        let mut dq = state.q * 0.0;
        let mut dv = state.v * 0.0;
        for i in Z..NQ {
            dq[i] = y[position_coordinate(i)] - state.q[i];
        }
        for i in 0..NQ {
            dv[i] = y[velocity_coordinate(i)] - state.v[i];
        }
        state.q += dq;
        state.v += dv;
        // The two-step integrator's memory moves with the state, so that the next step's
        // history is the perturbed motion's and not a jump.
        if let Some(p) = state.previous.as_mut() {
            p.q += dq;
            p.v += dv;
        }
        self.plant.set_state(state);
        let o = PHASE_COORDINATE;
        let c = &mut self.controller;
        c.state.phase[1] = wrap_tau(c.state.phase[0] + c.settings.cpg.phase_difference + y[o]);
        c.state.previous_error = Some([y[o + 1], y[o + 2], y[o + 3], y[o + 4]]);
        for (k, command) in self.in_flight.iter_mut().enumerate() {
            let at = o + 5 + 4 * k;
            command.copy_from_slice(&y[at..at + 4]);
        }
    }

    fn clock(&self) -> f64 {
        self.controller.state.phase[0]
    }

    fn set_clock(&mut self, phase: f64) {
        let p = &mut self.controller.state.phase;
        let difference = p[1] - p[0];
        p[0] = wrap_tau(phase);
        p[1] = wrap_tau(phase + difference);
    }

    fn tick(&mut self) -> Result<(), Outcome> {
        Simulation::tick(self, false).map_err(|error| Outcome::Diverged { t: self.plant.state().t, error })?;
        let z = self.hip_height();
        if z < self.plant.model.config.protocol.fall_hip_height_m {
            return Err(Outcome::Fell { t: self.plant.state().t, hip_height: z });
        }
        Ok(())
    }

    fn names(&self) -> Vec<String> {
        let joints: Vec<String> = Side::BOTH
            .iter()
            .flat_map(|side| Joint::ALL.iter().map(move |joint| format!("{} {}", side.name(), joint.name())))
            .collect();
        debug_assert_eq!(q_index(Side::Right, Joint::Toe), NQ - 1);
        let mut names = vec!["trunk height".to_string()];
        names.extend(joints.iter().map(|j| format!("{j} angle")));
        names.push("trunk forward speed".into());
        names.push("trunk vertical speed".into());
        names.extend(joints.iter().map(|j| format!("{j} rate")));
        names.push("CPG phase difference".into());
        names.extend(MOTORS.iter().map(|(side, joint)| format!("{} {} PD error memory", side.name(), joint.name())));
        for k in 0..self.in_flight.len() {
            names.extend(
                MOTORS
                    .iter()
                    .map(|(side, joint)| format!("{} {} current in flight {}", side.name(), joint.name(), k + 1)),
            );
        }
        names
    }

    fn scales(&self) -> Vec<f64> {
        let mut s = vec![HEIGHT_SCALE_M];
        s.extend([ANGLE_SCALE_RAD; 8]);
        s.extend([SPEED_SCALE_M_PER_S; 2]);
        s.extend([RATE_SCALE_RAD_PER_S; 8]);
        s.push(ANGLE_SCALE_RAD);
        s.extend([ANGLE_SCALE_RAD; 4]);
        s.extend(std::iter::repeat_n(CURRENT_SCALE_A, 4 * self.in_flight.len()));
        debug_assert_eq!(X, 0);
        s
    }

    fn period(&self) -> f64 {
        self.controller.settings.period
    }
}

/// The CPG's two coupled oscillators alone (no body): the clock is the left one's phase, the one
/// coordinate the phase difference's deviation from the desired one. Linearised, the deviation
/// decays as `exp(-2 K t)` (`K` the coupling), so the return map's one multiplier is
/// `exp(-2 K / f)` to the Runge-Kutta step's error.
#[derive(Debug, Clone, PartialEq)]
pub struct Oscillators {
    pub cpg: CpgParams,
    pub phase: [f64; 2],
    pub period: f64,
}

impl Clocked for Oscillators {
    type Saved = [f64; 2];
    fn save(&self) -> [f64; 2] {
        self.phase
    }
    fn restore(&mut self, phase: [f64; 2]) {
        self.phase = phase;
    }
    fn coordinates(&self) -> Vec<f64> {
        vec![wrap_pi(self.phase[1] - self.phase[0] - self.cpg.phase_difference)]
    }
    fn set_coordinates(&mut self, y: &[f64]) {
        self.phase[1] = wrap_tau(self.phase[0] + self.cpg.phase_difference + y[0]);
    }
    fn clock(&self) -> f64 {
        self.phase[0]
    }
    fn set_clock(&mut self, phase: f64) {
        let difference = self.phase[1] - self.phase[0];
        self.phase = [wrap_tau(phase), wrap_tau(phase + difference)];
    }
    fn tick(&mut self) -> Result<(), Outcome> {
        self.phase = self.cpg.advance(self.phase, self.period);
        Ok(())
    }
    fn names(&self) -> Vec<String> {
        vec!["CPG phase difference".into()]
    }
    fn scales(&self) -> Vec<f64> {
        vec![ANGLE_SCALE_RAD]
    }
    fn period(&self) -> f64 {
        self.period
    }
}
