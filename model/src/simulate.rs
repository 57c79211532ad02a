//! The closed loop of the paper's protocol: plant + sensors + controller at the controller rate.
//!
//! Each controller sample at `t_n = n T`: read the (quantised) hip and knee angles, run the controller,
//! hold its currents for one period while the plant takes its physics steps, and record the outputs
//! at `t_n`. The walk ends early when the robot falls (hip below `fall_hip_height_m`) or diverges.

use crate::config::Config;
use crate::controller::{Controller, ControllerOutput, ControllerSettings, quantise};
use crate::conventions::{MOTORS, Side, q_index};
use crate::error::StepError;
use crate::physics::plant::{Inputs, Outputs, Plant, standing_state};
use crate::physics::static_model::Model;
use crate::recording::{Recording, channels};

/// The names of the ways a walk ends, as every output writes them (summaries, sweep tables, logs).
pub mod outcome_names {
    pub const WALKED: &str = "walked";
    pub const FELL: &str = "fell";
    pub const DIVERGED: &str = "diverged";
    /// Walked the whole protocol without falling, but the analysis found no gait.
    pub const NO_GAIT: &str = "no_gait";
}

/// How a walk ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Walked the whole duration.
    Walked,
    /// The hip dropped below the fall height at `t`.
    Fell { t: f64, hip_height: f64 },
    /// The state stopped being finite.
    Diverged { t: f64, error: StepError },
}

impl Outcome {
    pub fn fell(&self) -> bool {
        !matches!(self, Outcome::Walked)
    }
    pub fn name(&self) -> &'static str {
        match self {
            Outcome::Walked => outcome_names::WALKED,
            Outcome::Fell { .. } => outcome_names::FELL,
            Outcome::Diverged { .. } => outcome_names::DIVERGED,
        }
    }
}

/// The documented start pose, rad, per side (hip, knee, ankle, toe): hips and knees at the CPG's
/// references for its initial phases, ankles at `initial_ankle_deg`, toes at 0; each joint moved onto
/// its nearer stop where that is outside its range (a knee reference below the knee's extension
/// stop starts on the stop: a robot cannot be held with a joint past its stop).
pub fn start_joints(config: &Config) -> [[f64; 4]; 2] {
    let settings = ControllerSettings::from_config(&config.controller);
    let ankle = config.protocol.initial_ankle_deg.to_radians();
    let ranges = config.stops.ranges_rad();
    Side::BOTH.map(|side| {
        let [hip, knee] = settings.cpg.references(settings.initial_phase[side.index()]);
        let pose = [hip, knee, ankle, 0.0];
        // max/min, not clamp: no panic on an unvalidated range.
        std::array::from_fn(|j| pose[j].max(ranges[j].0).min(ranges[j].1))
    })
}

/// A running closed-loop simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    pub plant: Plant,
    pub controller: Controller,
    pub(crate) ticks: u64,
    /// `protocol.command_latency_samples`, and the commands on their way to the motors.
    pub(crate) latency: usize,
    pub(crate) in_flight: std::collections::VecDeque<[f64; 4]>,
}

/// The plant of `config` in its documented start state, the belt at the protocol's speed (the
/// plant of `simulate`, of the plant FMU and of the virtual robot).
pub fn start_plant(config: &Config) -> Plant {
    plant_in_pose(config, start_joints(config))
}

/// The plant of `config` standing in `joints` (rad, per side: hip, knee, ankle, toe), placed and
/// pushed as the documented start state is, the belt at the protocol's speed.
pub fn plant_in_pose(config: &Config, joints: [[f64; 4]; 2]) -> Plant {
    let model = Model::from_config(config);
    let p = &config.protocol;
    let state = standing_state(&model, joints, p.initial_clearance_m, p.initial_speed_mps);
    let mut plant = Plant::new(model, state);
    plant.set_inputs(Inputs { currents: [0.0; 4], belt_speed: p.belt_speed_mps });
    plant
}

impl Simulation {
    /// A simulation of `config` from its start state (the config must be validated).
    pub fn new(config: &Config) -> Self {
        Simulation {
            plant: start_plant(config),
            controller: Controller::new(ControllerSettings::from_config(&config.controller)),
            ticks: 0,
            latency: config.protocol.command_latency_samples as usize,
            in_flight: Default::default(),
        }
    }

    /// The measured hip and knee angles, motor order.
    pub fn measured(&self) -> [f64; 4] {
        let counts = self.plant.model.config.controller.encoder_counts_per_joint_rev;
        MOTORS.map(|(side, joint)| quantise(self.plant.state().q[q_index(side, joint)], counts))
    }

    /// One controller period; returns the outputs and controller sample at its start.
    /// With `want_outputs` false the outputs are not computed (faster).
    pub fn tick(&mut self, want_outputs: bool) -> Result<Option<(Outputs, ControllerOutput)>, StepError> {
        let ctrl = self.controller.step(self.measured());
        let belt = self.plant.inputs().belt_speed;
        let currents = if self.latency == 0 {
            ctrl.currents
        } else {
            if self.in_flight.is_empty() {
                self.in_flight.extend(std::iter::repeat_n(ctrl.currents, self.latency));
            }
            self.in_flight.push_back(ctrl.currents);
            self.in_flight.pop_front().expect("latency commands in flight")
        };
        self.plant.set_inputs(Inputs { currents, belt_speed: belt });
        let out = want_outputs.then(|| self.plant.outputs());
        let period = self.controller.settings.period;
        self.ticks += 1;
        self.plant.step(period)?;
        // Time as n T, never accumulated.
        self.plant.set_time(self.ticks as f64 * period);
        Ok(out.map(|o| (o, ctrl)))
    }

    /// Hip height now, m.
    pub fn hip_height(&self) -> f64 {
        self.plant.state().q[crate::conventions::Z]
    }
}

/// The result of a walk.
#[derive(Debug, Clone)]
pub struct Run {
    pub recording: Recording,
    pub outcome: Outcome,
    /// Simulated time actually walked (shorter than asked after a fall), s.
    pub simulated_s: f64,
}

/// Walks `config` for `duration` seconds, recording every controller sample if `record`.
/// `progress` is called about every simulated second with the recording so far and the simulated time
/// (so that a live view can send what is new).
pub fn run(config: &Config, duration: f64, record: bool, progress: &mut dyn FnMut(&Recording, f64)) -> Run {
    let recording = if record { Recording::simulated() } else { Recording::default() };
    run_into(config, duration, recording, progress)
}

/// [`run`], recording the columns `recording` has (any of [`crate::recording::channels::all`]; none = nothing), in its
/// memory: emptied first, its capacity kept, so that many walks in a row (a sweep) allocate and fault
/// in their recording once.
pub fn run_into(
    config: &Config,
    duration: f64,
    mut recording: Recording,
    progress: &mut dyn FnMut(&Recording, f64),
) -> Run {
    let mut sim = Simulation::new(config);
    let period = sim.controller.settings.period;
    let ticks = (duration / period).round() as u64;
    let selected = recording.selection();
    let filled = selected.len();
    assert_eq!(filled, recording.names.len(), "every column of the recording must be a simulated channel");
    // Every channel, each in its own column: the row is pushed whole.
    let every_channel = filled == channels::COUNT && selected.iter().all(|&(k, c)| k == c);
    recording.clear();
    recording.reserve(ticks as usize + 1);
    let fall_height = config.protocol.fall_hip_height_m;
    let every = (1.0 / period).round().max(1.0) as u64;
    let mut outcome = Outcome::Walked;
    let mut done = 0;
    for n in 0..ticks {
        done = n + 1;
        match sim.tick(filled > 0) {
            Ok(Some((out, ctrl))) if every_channel => recording.push_sample(&out, &ctrl),
            Ok(Some((out, ctrl))) => recording.push_selected(&selected, &out, &ctrl),
            Ok(None) => {}
            Err(error) => {
                outcome = Outcome::Diverged { t: sim.plant.state().t, error };
                break;
            }
        }
        let z = sim.hip_height();
        if z < fall_height {
            outcome = Outcome::Fell { t: sim.plant.state().t, hip_height: z };
            break;
        }
        if n % every == 0 {
            progress(&recording, n as f64 * period);
        }
    }
    Run { recording, outcome, simulated_s: done as f64 * period }
}
