//! The plant: static model + state + inputs, stepped between two calls that set the inputs
//! (MuJoCo's `mj_step1`/`mj_step2` split: the native loop, the FMU and the virtual robot all set
//! motor currents at the same point).

use crate::conventions::{MOTORS, Side, VecN, X, Z, q_index};
use crate::error::StepError;
use crate::physics::actuation;
use crate::physics::dynamics::{self, Evaluated};
use crate::physics::integrator;
use crate::physics::kinematics::{self, V2};
use crate::physics::passive::{self, SpringForces};
use crate::physics::state::State;
use crate::physics::static_model::Model;

pub use crate::error::DIVERGED_RATE;

/// How far from a whole number of physics steps (in steps) a communication step may be and still be
/// taken as that whole number: far above a master clock's rounding (1e-16 s .. 1e-12 s on steps of
/// 0.5 ms), far below any step a master means to take.
pub const GRID_TOLERANCE: f64 = 1e-6;

/// What the plant is driven by.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Inputs {
    /// Motor current commands, motor order of [`MOTORS`], A.
    pub currents: [f64; 4],
    /// Treadmill belt speed, m/s (0 = overground).
    pub belt_speed: f64,
}

/// Everything the plant reports at one instant, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    pub t: f64,
    pub trunk_pos: [f64; 2],
    pub trunk_vel: [f64; 2],
    pub belt_speed: f64,
    /// Per leg (left, right): hip, knee, ankle, toe angles, rad.
    pub angles: [[f64; 4]; 2],
    pub rates: [[f64; 4]; 2],
    /// Achieved currents, motor order, A.
    pub currents: [f64; 4],
    pub motor_torques: [f64; 4],
    /// Electrical power per motor, W (negative while regenerating).
    pub motor_power: [f64; 4],
    /// Sum of the motors' electrical power plus the drivers' standby power, W.
    pub total_power: f64,
    /// Ground reaction force per foot (fore-aft, vertical), N.
    pub grf: [[f64; 2]; 2],
    pub springs: [SpringForces; 2],
    /// Stored energy per leg: SOL, GAS, VAS, toe spring, toe tendon, J.
    pub spring_energy: [[f64; 5]; 2],
    /// Ankle power by the paper's formula, W.
    pub ankle_power_paper: [f64; 2],
    /// Ankle power as SOL+GAS torque times ankle velocity, W.
    pub ankle_power_spring: [f64; 2],
    /// Per foot: height of the heel, toe joint and toe tip above the ground, m.
    pub foot_heights: [[f64; 3]; 2],
    /// Kinetic plus gravitational energy, J.
    pub mechanical_energy: f64,
}

/// A plant instance.
#[derive(Debug, Clone)]
pub struct Plant {
    pub model: Model,
    state: State,
    inputs: Inputs,
    /// Two evaluations, never serialised: `evals[now]` at `state` (valid while `fresh`), the other
    /// at the start of the step that led to `state` (BDF2's previous terms; valid while
    /// `previous_fresh`, recomputed from `state.previous` after `set_state`). A step swaps them
    /// instead of copying.
    evals: Box<[Evaluated; 2]>,
    now: usize,
    fresh: bool,
    previous_fresh: bool,
}

impl Plant {
    pub fn new(model: Model, state: State) -> Self {
        let evals = Box::new([dynamics::evaluate(&model, &state, 0.0), Evaluated::default()]);
        Plant { model, state, inputs: Inputs::default(), evals, now: 0, fresh: true, previous_fresh: false }
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The current inputs.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// Sets the time without touching the rest of the state (the loop's `t = n T`).
    pub fn set_time(&mut self, t: f64) {
        self.state.t = t;
    }

    /// Sets the state (an FMU's `setFMUstate`); derived values are recomputed on demand.
    pub fn set_state(&mut self, state: State) {
        self.state = state;
        self.fresh = false;
        self.previous_fresh = false;
    }

    /// The evaluation at the current state, computed if it is not yet (by outputs, then the next
    /// step takes it as its first).
    #[inline(always)]
    fn evaluated(&mut self) -> &Evaluated {
        if !self.fresh {
            dynamics::evaluate_into(&self.model, &self.state, self.inputs.belt_speed, &mut self.evals[self.now]);
            self.fresh = true;
        }
        &self.evals[self.now]
    }

    /// Sets the inputs for the next step; the belt speed changes the contact forces, so it drops the
    /// evaluation at `state` (the previous one stays: BDF2 reads only its mass and explicit force,
    /// which the belt does not touch).
    pub fn set_inputs(&mut self, inputs: Inputs) {
        if inputs.belt_speed != self.inputs.belt_speed {
            self.fresh = false;
        }
        self.inputs = inputs;
    }

    #[inline(always)]
    fn motor_torques(&self) -> (VecN, [f64; 4]) {
        let mut tau = VecN::zeros();
        let mut currents = [0.0; 4];
        for (m, &(side, joint)) in MOTORS.iter().enumerate() {
            let k = q_index(side, joint);
            let i = actuation::achieved_current(&self.model.motor, self.inputs.currents[m], self.state.v[k]);
            currents[m] = i;
            tau[k] = actuation::joint_torque(&self.model.motor, i);
        }
        (tau, currents)
    }

    /// The physics steps that advance by `h`: `h` a whole number of the model's steps (to
    /// [`GRID_TOLERANCE`]) is that many steps of exactly the model's length, so that a step passed as
    /// `t_(k+1) - t_k` of a master's clock, which differs from `h` in its last bits, gives the same
    /// steps, bit for bit; any other `h` is cut into equal steps no longer than the model's.
    #[inline(always)]
    pub fn substeps(&self, h: f64) -> (usize, f64) {
        let dt = self.model.dt;
        let whole = (h / dt).round();
        if whole >= 1.0 && (h / dt - whole).abs() <= GRID_TOLERANCE {
            return (whole as usize, dt);
        }
        let n = (h / dt - GRID_TOLERANCE).ceil().max(1.0) as usize;
        (n, h / n as f64)
    }

    /// Advances by `h` seconds in the physics steps of [`Self::substeps`].
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        step_widest(self, h)
    }

    /// [`Self::step`] always in the build target's baseline instructions, whatever the CPU has: for
    /// checking that the versions [`Self::step`] chooses from agree bit for bit.
    pub fn step_portable(&mut self, h: f64) -> Result<(), StepError> {
        self.steps(h)
    }

    /// [`Self::step`]'s work, inlined whole (with everything a physics step calls) into each of
    /// [`step_widest`]'s versions and into [`Self::step_portable`].
    #[inline(always)]
    fn steps(&mut self, h: f64) -> Result<(), StepError> {
        if !self.inputs.currents.iter().all(|c| c.is_finite()) || !self.inputs.belt_speed.is_finite() {
            return Err(StepError::NonFiniteInput { t: self.state.t });
        }
        let (n, dt) = self.substeps(h);
        let t0 = self.state.t;
        for k in 0..n {
            self.evaluated();
            let (tau, _) = self.motor_torques();
            let before = 1 - self.now;
            if let (Some(p), false) = (&self.state.previous, self.previous_fresh) {
                let at = State { t: self.state.t, q: p.q, v: p.v, previous: None };
                dynamics::evaluate_into(&self.model, &at, self.inputs.belt_speed, &mut self.evals[before]);
                self.previous_fresh = true;
            }
            let previous = self.previous_fresh.then_some(&self.evals[before]);
            let result = integrator::step(&self.model, &self.evals[self.now], &tau, &mut self.state, dt, previous);
            // The evaluation at the step's start is the next step's previous one.
            self.now = before;
            self.fresh = false;
            self.previous_fresh = result.is_ok();
            result?;
            // Time as t0 + k h, never accumulated.
            self.state.t = t0 + (k + 1) as f64 * dt;
        }
        self.state.t = t0 + h;
        // Once per call (a controller period), not per physics step.
        if let Some(&rate) = self.state.v.iter().find(|v| v.abs() > DIVERGED_RATE) {
            return Err(StepError::Diverged { t: self.state.t, rate });
        }
        Ok(())
    }

    /// The outputs at the current state and inputs.
    pub fn outputs(&mut self) -> Outputs {
        outputs_widest(self)
    }

    /// [`Self::outputs`]' work, inlined whole into each of [`outputs_widest`]'s versions.
    #[inline(always)]
    fn outputs_in(&mut self) -> Outputs {
        self.evaluated();
        let (_, currents) = self.motor_torques();
        let model = &self.model;
        let eval = &self.evals[self.now];
        let st = &self.state;
        let mut angles = [[0.0; 4]; 2];
        let mut rates = [[0.0; 4]; 2];
        let mut grf = [[0.0; 2]; 2];
        let mut ankle_power_paper = [0.0; 2];
        let mut ankle_power_spring = [0.0; 2];
        let mut foot_heights = [[0.0; 3]; 2];
        for side in Side::BOTH {
            let s = side.index();
            angles[s] = st.leg_angles(side);
            rates[s] = st.leg_rates(side);
            for c in &eval.contacts[s] {
                grf[s][0] += c.force.x;
                grf[s][1] += c.force.y;
            }
            ankle_power_paper[s] = passive::ankle_power_paper(model, angles[s][1], angles[s][2], rates[s][2]);
            ankle_power_spring[s] = eval.passive[s].ankle_spring_torque * rates[s][2];
            foot_heights[s] = eval.legs[s].contacts().map(|site| site.pos.y);
        }
        let mut motor_torques = [0.0; 4];
        let mut motor_power = [0.0; 4];
        for (m, &(side, joint)) in MOTORS.iter().enumerate() {
            let rate = st.v[q_index(side, joint)];
            motor_torques[m] = actuation::joint_torque(&model.motor, currents[m]);
            motor_power[m] = actuation::electrical_power(&model.motor, currents[m], rate);
        }
        let mechanical_energy = dynamics::kinetic_energy(eval, &st.v) + dynamics::potential_energy(model, eval, st);
        Outputs {
            t: st.t,
            trunk_pos: [st.q[X], st.q[Z]],
            trunk_vel: [st.v[X], st.v[Z]],
            belt_speed: self.inputs.belt_speed,
            angles,
            rates,
            currents,
            motor_torques,
            total_power: motor_power.iter().sum::<f64>() + model.motor.standby_power,
            motor_power,
            grf,
            springs: [eval.passive[0].forces, eval.passive[1].forces],
            spring_energy: [eval.passive[0].energy, eval.passive[1].energy],
            ankle_power_paper,
            ankle_power_spring,
            foot_heights,
            mechanical_energy,
        }
    }
}

/// [`Plant::step`], compiled twice: for x86-64 with AVX and AVX2 (chosen at run time when the CPU
/// has them; the plant's 4x4 blocks then take four doubles per instruction, a closed loop about a
/// fifth faster, measured), and for the baseline of the build target. The two give the same results
/// bit for bit: the same operations in the same order, only wider registers (Rust never fuses a
/// multiply and an add on its own, and FMA is not enabled), as the tests check (`model/tests/simd.rs`).
#[multiversion::multiversion(targets("x86_64+avx+avx2+bmi1+bmi2+lzcnt+popcnt"))]
fn step_widest(plant: &mut Plant, h: f64) -> Result<(), StepError> {
    plant.steps(h)
}

/// [`Plant::outputs`], compiled as [`step_widest`] is (a recorded walk evaluates each controller
/// period's first physics step in its outputs).
#[multiversion::multiversion(targets("x86_64+avx+avx2+bmi1+bmi2+lzcnt+popcnt"))]
fn outputs_widest(plant: &mut Plant) -> Outputs {
    plant.outputs_in()
}

/// A resting state with the given joint angles (per leg: hip, knee, ankle, toe), the trunk placed so
/// that the lowest contact point is `clearance` above the ground, moving forward at `speed`.
pub fn standing_state(model: &Model, joints: [[f64; 4]; 2], clearance: f64, speed: f64) -> State {
    let mut state = State::zeros();
    for side in Side::BOTH {
        for (j, &angle) in joints[side.index()].iter().enumerate() {
            state.q[2 + 4 * side.index() + j] = angle;
        }
    }
    // The contact points (a rocker sole's lowest point, not its ends).
    let lowest = Side::BOTH
        .iter()
        .flat_map(|&side| {
            let mut kin = kinematics::LegKinematics::default();
            kinematics::leg_into(model, V2::zeros(), V2::zeros(), state.leg_angles(side), [0.0; 4], &mut kin);
            kin.contacts().map(|site| site.pos.y)
        })
        .fold(f64::INFINITY, f64::min);
    state.q[Z] = clearance - lowest;
    state.v[X] = speed;
    state
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A belt change keeps the cached evaluation of the previous step: stepping on from it gives the
    /// same states, bit for bit, as recomputing both evaluations (`set_state`).
    #[test]
    fn a_belt_change_keeps_the_previous_evaluation_valid() {
        let config = crate::presets::preset("gas-sol").unwrap();
        let mut cached = crate::simulate::start_plant(&config);
        let inputs = |belt| Inputs { currents: [0.5, -0.3, 0.2, 0.4], belt_speed: belt };
        cached.set_inputs(inputs(0.0));
        for _ in 0..200 {
            cached.step(1e-3).unwrap();
        }
        let mut fresh = cached.clone();
        fresh.set_state(cached.state().clone());
        for k in 0..200 {
            let belt = 0.1 + 0.001 * k as f64;
            cached.set_inputs(inputs(belt));
            fresh.set_inputs(inputs(belt));
            cached.step(1e-3).unwrap();
            fresh.step(1e-3).unwrap();
            // Recomputing every time: set_state drops both evaluations.
            fresh.set_state(fresh.state().clone());
        }
        assert_eq!(cached.state(), fresh.state());
        assert!(cached.state().previous.is_some());
    }
}
