//! EcoWalkerPlant: the robot's physics as a co-simulation component. Inputs: the four motor
//! current commands and the belt speed; outputs: every channel of a simulated recording that the
//! plant computes (same names as `simulate`'s CSV columns, SI units); parameters: every physical
//! value of the configuration and the start pose of hips and knees (`start.*`, which default to
//! the configuration's documented start). A communication step that is a whole number of physics steps (to a
//! millionth of a step: a master's `t_(k+1) - t_k` rounding does not matter) is taken as that many
//! steps of exactly `protocol.physics_dt_s`; any other in equal sub-steps no longer than it, with the
//! variable-step BDF2 coefficients (`ecowalker_model::physics::plant::Plant::substeps`).

use std::sync::Arc;

use ecowalker_model::conventions::{Joint, MOTORS, Side, X, Z, q_index};
use ecowalker_model::recording::channels;
use ecowalker_model::simulate::{plant_in_pose, start_joints};
use ecowalker_model::{Inputs, Outputs, Plant, State};

use crate::instance::Core;
use crate::parameters::{self, Param, ParamValues};
use crate::params_vars;
use crate::state_bytes::{Reader, Writer};
use crate::variables::{Causality, Component, Variable};
use ecowalker_model::units;

pub const MODEL_IDENTIFIER: &str = "EcoWalkerPlant";
const KIND: u8 = 1;
const FIRST_INPUT_VR: u32 = 10;
const FIRST_OUTPUT_VR: u32 = 100;
/// Value reference of the first start-pose parameter.
const FIRST_START_VR: u32 = 50;

/// The joints whose start angle is a parameter (`start.left_hip_rad`, ...); the ankles' is
/// `protocol.initial_ankle_deg`, the toes start at their stop.
const START_JOINTS: [(Side, Joint); 4] =
    [(Side::Left, Joint::Hip), (Side::Left, Joint::Knee), (Side::Right, Joint::Hip), (Side::Right, Joint::Knee)];

fn start_key((side, joint): (Side, Joint)) -> String {
    channels::start_angle(side, joint)
}

/// The start pose's parameters, rad; each one not set is the configuration's documented start
/// (the CPG's reference at its initial phase, the pose `simulate` starts from).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct StartPose([Option<f64>; 4]);

impl StartPose {
    /// The pose, rad, per side (hip, knee, ankle, toe).
    fn joints(&self, config: &ecowalker_model::Config) -> [[f64; 4]; 2] {
        let mut joints = start_joints(config);
        for (&(side, joint), set) in START_JOINTS.iter().zip(self.0) {
            if let Some(angle) = set {
                joints[side.index()][joint.index()] = angle;
            }
        }
        joints
    }

    /// Start angle `i` of [`START_JOINTS`], rad, given the documented start pose `documented`.
    fn get(&self, documented: &[[f64; 4]; 2], i: usize) -> f64 {
        let (side, joint) = START_JOINTS[i];
        self.0[i].unwrap_or(documented[side.index()][joint.index()])
    }
}

/// Protocol keys that describe a run, not the plant (the belt speed is an input here).
/// (The command latency is the master's: a Jacobi master imposes it, a Gauss-Seidel one does not.)
const NOT_PLANT_KEYS: [&str; 5] = [
    "protocol.duration_s",
    "protocol.transient_s",
    "protocol.belt_speed_mps",
    "protocol.fall_hip_height_m",
    "protocol.command_latency_samples",
];

/// What a plant output reads.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Out {
    TrunkPos(usize),
    TrunkVel(usize),
    Angle(Side, Joint),
    Rate(Side, Joint),
    Current(usize),
    Torque(usize),
    Power(usize),
    TotalPower,
    GrfX(Side),
    GrfZ(Side),
    Spring(Side, usize),
    Energy(Side, usize),
    AnklePowerPaper(Side),
    AnklePowerSpring(Side),
    FootHeight(Side, usize),
    MechanicalEnergy,
}

impl Out {
    /// Read from the state alone (no force evaluation needed).
    fn read_state(self, s: &State) -> Option<f64> {
        Some(match self {
            Out::TrunkPos(0) => s.q[X],
            Out::TrunkPos(_) => s.q[Z],
            Out::TrunkVel(0) => s.v[X],
            Out::TrunkVel(_) => s.v[Z],
            Out::Angle(side, joint) => s.q[q_index(side, joint)],
            Out::Rate(side, joint) => s.v[q_index(side, joint)],
            _ => return None,
        })
    }

    fn read_outputs(self, o: &Outputs) -> f64 {
        match self {
            Out::Current(m) => o.currents[m],
            Out::Torque(m) => o.motor_torques[m],
            Out::Power(m) => o.motor_power[m],
            Out::TotalPower => o.total_power,
            Out::GrfX(side) => o.grf[side.index()][0],
            Out::GrfZ(side) => o.grf[side.index()][1],
            Out::Spring(side, k) => {
                let f = &o.springs[side.index()];
                [f.sol, f.gas, f.vas, f.toe_spring_torque, f.toe_tendon][k]
            }
            Out::Energy(side, k) => o.spring_energy[side.index()][k],
            Out::AnklePowerPaper(side) => o.ankle_power_paper[side.index()],
            Out::AnklePowerSpring(side) => o.ankle_power_spring[side.index()],
            Out::FootHeight(side, k) => o.foot_heights[side.index()][k],
            Out::MechanicalEnergy => o.mechanical_energy,
            Out::TrunkPos(_) | Out::TrunkVel(_) | Out::Angle(..) | Out::Rate(..) => unreachable!("state outputs"),
        }
    }
}

/// The plant's variable table and what each output reads.
pub struct Table {
    pub component: Component,
    params: Vec<Param>,
    outputs: Vec<Out>,
}

pub use ecowalker_model::recording::channels::current_command;

fn output_rows() -> Vec<(String, Out, String)> {
    let mut rows = vec![
        (channels::TRUNK_X.to_string(), Out::TrunkPos(0), "Hip (trunk) position fore-aft, from the start".into()),
        (channels::TRUNK_Z.to_string(), Out::TrunkPos(1), "Hip (trunk) height above the ground".into()),
        (channels::TRUNK_VX.to_string(), Out::TrunkVel(0), "Trunk velocity fore-aft".into()),
        (channels::TRUNK_VZ.to_string(), Out::TrunkVel(1), "Trunk velocity up".into()),
    ];
    for side in Side::BOTH {
        for joint in Joint::ALL {
            let what = format!("{} {} joint angle (sign conventions of docs/model.md)", side.name(), joint.name());
            rows.push((channels::angle(side, joint), Out::Angle(side, joint), what));
        }
        for joint in Joint::ALL {
            let what = format!("{} {} joint angular velocity", side.name(), joint.name());
            rows.push((channels::velocity(side, joint), Out::Rate(side, joint), what));
        }
    }
    for (m, &(side, joint)) in MOTORS.iter().enumerate() {
        let n = format!("{} {}", side.name(), joint.name());
        rows.push((
            channels::current(side, joint),
            Out::Current(m),
            format!("{n} motor current achieved (after saturation and the back-EMF limit)"),
        ));
        rows.push((channels::torque(side, joint), Out::Torque(m), format!("{n} motor torque at the joint")));
        rows.push((
            channels::power(side, joint),
            Out::Power(m),
            format!("{n} motor electrical power (negative when regenerating)"),
        ));
    }
    rows.push((
        channels::TOTAL_POWER.to_string(),
        Out::TotalPower,
        "Electrical power of all motors plus the drivers' standby power".into(),
    ));
    for side in Side::BOTH {
        let s = side.name();
        rows.push((channels::grf_x(side), Out::GrfX(side), format!("{s} foot ground reaction force, fore-aft")));
        rows.push((channels::grf_z(side), Out::GrfZ(side), format!("{s} foot ground reaction force, vertical")));
        let springs = ["SOL force", "GAS force", "VAS force", "toe spring torque", "toe tendon force"];
        for (k, name) in channels::springs(side).into_iter().enumerate() {
            rows.push((name, Out::Spring(side, k), format!("{s} {} (one-sided)", springs[k])));
        }
        let energies = ["SOL", "GAS", "VAS", "toe spring", "toe tendon"];
        for (k, name) in channels::spring_energies(side).into_iter().enumerate() {
            rows.push((name, Out::Energy(side, k), format!("{s} {} stored energy", energies[k])));
        }
        rows.push((
            channels::ankle_power_paper(side),
            Out::AnklePowerPaper(side),
            format!("{s} ankle power by the paper's formula"),
        ));
        rows.push((
            channels::ankle_power_spring(side),
            Out::AnklePowerSpring(side),
            format!("{s} ankle power as SOL+GAS torque times ankle velocity"),
        ));
        let points = ["heel", "toe joint", "toe tip"];
        for (k, name) in channels::foot_heights(side).into_iter().enumerate() {
            let what = format!("{s} {} height above the ground (negative: pressed into the sole)", points[k]);
            rows.push((name, Out::FootHeight(side, k), what));
        }
    }
    rows.push((
        channels::MECHANICAL_ENERGY.to_string(),
        Out::MechanicalEnergy,
        "Kinetic plus gravitational energy".into(),
    ));
    rows
}

impl Table {
    pub fn new() -> Self {
        let params = parameters::table(&["body", "springs", "stops", "contact", "motor", "protocol"], &NOT_PLANT_KEYS);
        let mut variables = params_vars::rows(&params);
        let preset = ParamValues::default().config().expect("the built-in configuration is valid");
        for (i, &(side, joint)) in START_JOINTS.iter().enumerate() {
            let mut v = Variable::real(
                start_key((side, joint)),
                FIRST_START_VR + i as u32,
                Causality::Parameter,
                Some("rad"),
            )
            .describe(format!(
                "{} {} angle at the start (the paper's signs); by default the configuration's documented start pose, \
                     the CPG's reference at its initial phase (as `ecowalker simulate` starts)",
                side.name(),
                joint.name()
            ))
            .start(StartPose::default().get(&start_joints(&preset), i));
            // Declared as wide as any configuration's stops may be (a file's stops can differ from the
            // defaults', and may be set after the pose): the pose is checked against the stops of the
            // configuration at initialisation.
            (v.min, v.max) = (Some(-std::f64::consts::PI), Some(std::f64::consts::PI));
            variables.push(v);
        }
        for (m, &(side, joint)) in MOTORS.iter().enumerate() {
            variables.push(
                Variable::real(current_command(side, joint), FIRST_INPUT_VR + m as u32, Causality::Input, Some("A"))
                    .describe(format!(
                        "{} {} motor current command (saturated by the motor model)",
                        side.name(),
                        joint.name()
                    ))
                    .start(0.0),
            );
        }
        variables.push(
            Variable::real(channels::BELT, FIRST_INPUT_VR + 4, Causality::Input, Some("m/s"))
                .describe("Treadmill belt speed, backwards under the robot (0 = overground)")
                .start(0.0),
        );
        let mut outputs = Vec::new();
        for (i, (name, out, what)) in output_rows().into_iter().enumerate() {
            let unit = units::of_channel(&name);
            let mut v = Variable::real(name, FIRST_OUTPUT_VR + i as u32, Causality::Output, unit).describe(what);
            // The achieved current (and what follows from it) is the saturated command of that motor;
            // the friction of a foot on the ground acts against its slip over the belt.
            v.depends_on = match out {
                Out::Current(m) | Out::Torque(m) | Out::Power(m) => vec![FIRST_INPUT_VR + m as u32],
                Out::TotalPower => (0..4).map(|m| FIRST_INPUT_VR + m).collect(),
                Out::GrfX(_) => vec![FIRST_INPUT_VR + 4],
                _ => Vec::new(),
            };
            variables.push(v);
            outputs.push(out);
        }
        let component = Component::new(
            MODEL_IDENTIFIER,
            "EcoWalker planar biped with spring-tendon ankles: multibody dynamics, springs, stops, ground contact, motors. It starts in the pose of its start.* parameters (by default the configuration's documented start).",
            variables,
            1e-3,
        );
        Table { component, params, outputs }
    }
}

impl Default for Table {
    fn default() -> Self {
        Self::new()
    }
}

/// One plant instance's data.
#[derive(Clone)]
pub struct PlantCore {
    table: Arc<Table>,
    params: ParamValues,
    start: StartPose,
    /// The configuration's documented start pose, computed when first read after the parameters
    /// changed (importers read every parameter at every step; a configuration is not rebuilt each time).
    documented_pose: Option<[[f64; 4]; 2]>,
    inputs: Inputs,
    /// The plant and the parameters and start pose it was built from (after `initialize`).
    plant: Option<(Plant, ParamValues, StartPose)>,
    start_time: f64,
    outputs: Option<Outputs>,
}

impl PlantCore {
    pub fn new(table: Arc<Table>) -> Self {
        PlantCore {
            table,
            params: ParamValues::default(),
            start: StartPose::default(),
            documented_pose: None,
            inputs: Inputs::default(),
            plant: None,
            start_time: 0.0,
            outputs: None,
        }
    }

    fn plant(&mut self) -> Result<&mut Plant, String> {
        self.plant.as_mut().map(|(p, ..)| p).ok_or_else(|| "the plant is built on entering initialisation mode".into())
    }

    fn build(params: &ParamValues, start: &StartPose, start_time: f64) -> Result<Plant, String> {
        let config = params.config().map_err(|e| e.to_string())?;
        let ranges = config.stops.ranges_rad();
        for (&(side, joint), set) in START_JOINTS.iter().zip(start.0) {
            let (lo, hi) = ranges[joint.index()];
            if let Some(angle) = set
                && !(lo..=hi).contains(&angle)
            {
                let name = joint.name();
                return Err(format!(
                    "parameter {} = {angle} rad is outside the joint's stops of the configuration, [{lo}, {hi}] rad \
                     (stops.{name}_min_deg, stops.{name}_max_deg)",
                    start_key((side, joint)),
                ));
            }
        }
        let mut plant = plant_in_pose(&config, start.joints(&config));
        plant.set_time(start_time);
        Ok(plant)
    }
}

impl Core for PlantCore {
    fn component(&self) -> &Component {
        &self.table.component
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        if vr == 0 {
            return Ok(self.time());
        }
        if let Some(p) = params_vars::param(&self.table.params, vr) {
            return Ok(self.params.value(p));
        }
        if let Some(i) = start_index(vr) {
            let documented = match self.documented_pose {
                Some(pose) => pose,
                None => *self.documented_pose.insert(start_joints(&self.params.config().map_err(|e| e.to_string())?)),
            };
            return Ok(self.start.get(&documented, i));
        }
        if (FIRST_INPUT_VR..FIRST_INPUT_VR + 4).contains(&vr) {
            return Ok(self.inputs.currents[(vr - FIRST_INPUT_VR) as usize]);
        }
        if vr == FIRST_INPUT_VR + 4 {
            return Ok(self.inputs.belt_speed);
        }
        let out = *vr
            .checked_sub(FIRST_OUTPUT_VR)
            .and_then(|i| self.table.outputs.get(i as usize))
            .ok_or_else(|| format!("unknown value reference {vr}"))?;
        let plant = self.plant()?;
        if let Some(x) = out.read_state(plant.state()) {
            return Ok(x);
        }
        if self.outputs.is_none() {
            let o = self.plant()?.outputs();
            self.outputs = Some(o);
        }
        Ok(out.read_outputs(self.outputs.as_ref().expect("just computed")))
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if let Some(p) = params_vars::param(&self.table.params, vr) {
            let p = p.clone();
            self.documented_pose = None;
            return self.params.set(&p, value);
        }
        if let Some(i) = start_index(vr) {
            let v = self.table.component.by_vr(vr).expect("a start parameter");
            let (lo, hi) = (v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX));
            if !(value.is_finite() && (lo..=hi).contains(&value)) {
                return Err(format!(
                    "parameter {} must lie in [{lo}, {hi}] rad (and within the joint's stops), got {value}",
                    v.name
                ));
            }
            self.start.0[i] = Some(value);
            return Ok(());
        }
        let name = self.table.component.by_vr(vr).map_or("?", |v| v.name.as_str()).to_string();
        if !value.is_finite() {
            return Err(format!("input {name} must be finite, got {value}"));
        }
        match vr.checked_sub(FIRST_INPUT_VR) {
            Some(m @ 0..4) => self.inputs.currents[m as usize] = value,
            Some(4) => self.inputs.belt_speed = value,
            _ => return Err(format!("{name} cannot be set")),
        }
        let inputs = self.inputs;
        if let Some((plant, ..)) = self.plant.as_mut() {
            plant.set_inputs(inputs);
        }
        self.outputs = None;
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        params_vars::get_integer(&self.params, vr)
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.documented_pose = None;
        params_vars::set_integer(&mut self.params, vr, value)
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        params_vars::get_boolean(&self.table.params, &self.params, vr)
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.documented_pose = None;
        params_vars::set_boolean(&self.table.params, &mut self.params, vr, value)
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        let same = self.plant.as_ref().is_some_and(|(_, built, pose)| *built == self.params && *pose == self.start)
            && self.start_time == start_time;
        if !same {
            let mut plant = Self::build(&self.params, &self.start, start_time)?;
            plant.set_inputs(self.inputs);
            self.plant = Some((plant, self.params.clone(), self.start));
            self.start_time = start_time;
            self.outputs = None;
        }
        Ok(())
    }

    fn setup(&self) -> String {
        let dt = self.params.current().protocol.physics_dt_s;
        let set: Vec<String> = START_JOINTS
            .iter()
            .zip(self.start.0)
            .filter_map(|(&j, v)| v.map(|v| format!("{} = {v} rad", start_key(j))))
            .collect();
        let pose = if set.is_empty() { "the documented start pose".to_string() } else { set.join(", ") };
        format!(
            "{}; starting from {pose}; physics step {dt} s (a communication step that is a whole number of them is taken as exactly that many; any other in equal sub-steps no longer than it)",
            self.params.describe()
        )
    }

    fn time(&self) -> f64 {
        self.plant.as_ref().map_or(self.start_time, |(p, ..)| p.state().t)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.outputs = None;
        let plant = self.plant()?;
        plant.step(h).map_err(|e| e.to_string())?;
        // The master's clock, not an accumulated one.
        plant.set_time(t + h);
        Ok(())
    }

    fn reset(&mut self) {
        *self = PlantCore::new(self.table.clone());
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.params(KIND, &self.params);
        write_pose(&mut w, &self.start);
        w.f64(self.start_time).f64s(&self.inputs.currents).f64(self.inputs.belt_speed);
        match &self.plant {
            Some((plant, built, pose)) => {
                w.u8(1);
                w.params(KIND, built);
                write_pose(&mut w, pose);
                // The two-step integrator's memory is part of the state: without it a restored run
                // would differ.
                w.state(plant.state());
            }
            None => {
                w.u8(0);
            }
        }
        w.0
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = Reader::new(bytes);
        let params = r.params(KIND)?;
        let start = read_pose(&mut r)?;
        let start_time = r.f64()?;
        let inputs = Inputs { currents: r.f64s::<4>()?, belt_speed: r.f64()? };
        let plant = if r.u8()? == 1 {
            let built = r.params(KIND)?;
            let pose = read_pose(&mut r)?;
            let mut plant = Self::build(&built, &pose, start_time)?;
            let state = r.state()?;
            plant.set_state(state);
            plant.set_inputs(inputs);
            Some((plant, built, pose))
        } else {
            None
        };
        r.finish()?;
        *self = PlantCore {
            table: self.table.clone(),
            params,
            start,
            documented_pose: None,
            inputs,
            plant,
            start_time,
            outputs: None,
        };
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn Core> {
        Box::new(self.clone())
    }
}

/// The start parameter behind `vr`, as an index into [`START_JOINTS`].
fn start_index(vr: u32) -> Option<usize> {
    vr.checked_sub(FIRST_START_VR).map(|i| i as usize).filter(|&i| i < START_JOINTS.len())
}

/// A start pose in a saved state: per joint, 0 (the documented start) or 1 and the angle.
fn write_pose(w: &mut Writer, pose: &StartPose) {
    for v in pose.0 {
        match v {
            Some(angle) => w.u8(1).f64(angle),
            None => w.u8(0),
        };
    }
}

fn read_pose(r: &mut Reader) -> Result<StartPose, String> {
    let mut pose = StartPose::default();
    for slot in &mut pose.0 {
        *slot = match r.u8()? {
            0 => None,
            1 => Some(r.f64()?),
            _ => return Err("saved state has an invalid start pose".into()),
        };
    }
    Ok(pose)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ecowalker_model::presets;

    fn vr(core: &PlantCore, name: &str) -> u32 {
        core.component().by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
    }

    /// The plant's own start angles: by default the configuration's documented start (the pose
    /// `simulate` starts from, bit for bit), following `configuration`; set, the plant starts there.
    #[test]
    fn the_start_pose_is_the_plants_own_parameters() {
        let mut core = PlantCore::new(Arc::new(Table::new()));
        assert!(core.component().by_name("controller.left_initial_phase_cycles").is_none(), "no controller keys");
        let hip = vr(&core, "start.left_hip_rad");
        let knee = vr(&core, "start.right_knee_rad");
        let gas_sol = start_joints(&presets::preset("gas-sol").unwrap());
        assert_eq!(core.get_real(hip).unwrap().to_bits(), gas_sol[0][0].to_bits());
        assert_eq!(core.get_real(knee).unwrap().to_bits(), gas_sol[1][1].to_bits());
        // Follows the configuration while not set (SOL's hip offset is 2.5 deg, GAS+SOL's 5).
        core.set_integer(params_vars::CONFIGURATION_VR, 2).unwrap();
        let sol = start_joints(&presets::preset("sol").unwrap());
        assert_eq!(core.get_real(hip).unwrap().to_bits(), sol[0][0].to_bits());
        core.set_integer(params_vars::CONFIGURATION_VR, 1).unwrap();
        // Left at its defaults, the plant starts as simulate's does.
        core.initialize(0.0).unwrap();
        let native = ecowalker_model::simulate::start_plant(&presets::preset("gas-sol").unwrap());
        assert_eq!(core.plant().unwrap().state().q, native.state().q);
        // Set, it starts there; beyond any joint's range it is refused and the old value kept; out
        // of this configuration's stops, the initialisation refuses it (the stops may be set after
        // the pose).
        core.set_real(hip, 0.2).unwrap();
        let e = core.set_real(hip, 4.0).unwrap_err();
        assert!(e.contains("start.left_hip_rad") && e.contains("stops"), "{e}");
        assert!(core.set_real(hip, f64::NAN).is_err());
        assert_eq!(core.get_real(hip).unwrap(), 0.2);
        core.set_real(hip, 2.0).unwrap();
        let e = core.initialize(0.0).unwrap_err();
        assert!(e.contains("start.left_hip_rad") && e.contains("stops.hip_max_deg"), "{e}");
        core.set_real(hip, 0.2).unwrap();
        let saved = core.serialize();
        core.initialize(0.0).unwrap();
        let angle = vr(&core, &channels::angle(Side::Left, Joint::Hip));
        assert_eq!(core.get_real(angle).unwrap(), 0.2);
        // A saved state carries the pose.
        let mut restored = PlantCore::new(Arc::new(Table::new()));
        restored.deserialize(&saved).unwrap();
        assert_eq!(restored.get_real(hip).unwrap(), 0.2);
        restored.initialize(0.0).unwrap();
        assert_eq!(restored.plant().unwrap().state().q, core.plant().unwrap().state().q);
    }
}
