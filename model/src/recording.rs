//! A recording: named columns of equal length, units in the names (`left_knee_angle_rad`).
//! The same columns come from `simulate` and, later, from the hardware bridge, so that the
//! analysis and the viewer read both. The column names are defined once, in [`channels`].

use crate::controller::ControllerOutput;
use crate::conventions::{Joint, MOTORS, Side};
use crate::error::AnalysisError;
use crate::physics::plant::Outputs;

/// Column names, in recording order.
pub mod channels {
    use super::*;

    pub const TIME: &str = "time_s";
    pub const TRUNK_X: &str = "trunk_x_m";
    pub const TRUNK_Z: &str = "trunk_z_m";
    pub const TRUNK_VX: &str = "trunk_vx_mps";
    pub const TRUNK_VZ: &str = "trunk_vz_mps";
    pub const BELT: &str = "belt_speed_mps";
    pub const TOTAL_POWER: &str = "total_electrical_power_w";
    pub const MECHANICAL_ENERGY: &str = "mechanical_energy_j";
    /// The power board's measurements (bridge recordings of a board with one): bus voltage,
    /// current, their product, and the board's energy count.
    pub const BUS_VOLTAGE: &str = "bus_voltage_v";
    pub const BUS_CURRENT: &str = "bus_current_a";
    pub const BUS_POWER: &str = "bus_power_w";
    pub const BUS_ENERGY: &str = "bus_energy_j";

    pub fn angle(side: Side, joint: Joint) -> String {
        format!("{}_{}_angle_rad", side.name(), joint.name())
    }
    /// The plant FMU's start angle parameter of a hip or knee (`start.left_hip_rad`; rad, so that
    /// the pose `simulate` computes passes through a master exactly).
    pub fn start_angle(side: Side, joint: Joint) -> String {
        format!("start.{}_{}_rad", side.name(), joint.name())
    }
    pub fn velocity(side: Side, joint: Joint) -> String {
        format!("{}_{}_velocity_radps", side.name(), joint.name())
    }
    pub fn reference(side: Side, joint: Joint) -> String {
        format!("{}_{}_reference_rad", side.name(), joint.name())
    }
    pub fn current(side: Side, joint: Joint) -> String {
        format!("{}_{}_current_a", side.name(), joint.name())
    }
    /// The controller's current command to a motor (the plant FMU's input, the bridge's command).
    pub fn current_command(side: Side, joint: Joint) -> String {
        format!("{}_{}_current_command_a", side.name(), joint.name())
    }
    pub fn torque(side: Side, joint: Joint) -> String {
        format!("{}_{}_motor_torque_nm", side.name(), joint.name())
    }
    pub fn power(side: Side, joint: Joint) -> String {
        format!("{}_{}_electrical_power_w", side.name(), joint.name())
    }
    /// The gain schedule's factor on a motor's kp (1: the paper's gain, 0: no proportional current).
    pub fn kp_factor(side: Side, joint: Joint) -> String {
        format!("{}_{}_kp_factor", side.name(), joint.name())
    }
    /// ... and on its kd.
    pub fn kd_factor(side: Side, joint: Joint) -> String {
        format!("{}_{}_kd_factor", side.name(), joint.name())
    }
    pub fn grf_x(side: Side) -> String {
        format!("{}_grf_x_n", side.name())
    }
    pub fn grf_z(side: Side) -> String {
        format!("{}_grf_z_n", side.name())
    }
    /// Spring-tendon force columns of one leg: SOL, GAS, VAS, toe spring (torque), toe tendon.
    pub fn springs(side: Side) -> [String; 5] {
        let s = side.name();
        [
            format!("{s}_sol_force_n"),
            format!("{s}_gas_force_n"),
            format!("{s}_vas_force_n"),
            format!("{s}_toe_spring_torque_nm"),
            format!("{s}_toe_tendon_force_n"),
        ]
    }
    /// Stored energy columns of one leg: SOL, GAS, VAS, toe spring, toe tendon.
    pub fn spring_energies(side: Side) -> [String; 5] {
        let s = side.name();
        ["sol", "gas", "vas", "toe_spring", "toe_tendon"].map(|e| format!("{s}_{e}_energy_j"))
    }
    pub fn ankle_power_paper(side: Side) -> String {
        format!("{}_ankle_power_paper_w", side.name())
    }
    pub fn ankle_power_spring(side: Side) -> String {
        format!("{}_ankle_power_spring_w", side.name())
    }
    /// Heights above the ground of one foot's contact points: heel, toe joint, toe tip (negative
    /// while a point presses into the sole and belt).
    pub fn foot_heights(side: Side) -> [String; 3] {
        let s = side.name();
        ["heel", "toe_joint", "toe_tip"].map(|p| format!("{s}_{p}_z_m"))
    }
    pub fn cpg_phase(side: Side) -> String {
        format!("{}_cpg_phase_rad", side.name())
    }

    /// How many columns a simulated recording has ([`all`]'s length).
    pub const COUNT: usize = 84;

    /// Every column of a simulated recording, in order.
    pub fn all() -> Vec<String> {
        let mut v: Vec<String> = [TIME, TRUNK_X, TRUNK_Z, TRUNK_VX, TRUNK_VZ, BELT].map(String::from).into();
        for side in Side::BOTH {
            for joint in Joint::ALL {
                v.push(angle(side, joint));
            }
            for joint in Joint::ALL {
                v.push(velocity(side, joint));
            }
        }
        for &(side, joint) in &MOTORS {
            v.push(reference(side, joint));
            v.push(current(side, joint));
            v.push(torque(side, joint));
            v.push(power(side, joint));
            v.push(kp_factor(side, joint));
            v.push(kd_factor(side, joint));
        }
        v.push(TOTAL_POWER.into());
        for side in Side::BOTH {
            v.push(grf_x(side));
            v.push(grf_z(side));
            v.extend(springs(side));
            v.extend(spring_energies(side));
            v.push(ankle_power_paper(side));
            v.push(ankle_power_spring(side));
            v.extend(foot_heights(side));
            v.push(cpg_phase(side));
        }
        v.push(MECHANICAL_ENERGY.into());
        v
    }
}

/// Named columns of equal length.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Recording {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl Recording {
    /// An empty recording with the given columns.
    pub fn with_columns(names: Vec<String>) -> Self {
        let columns = vec![Vec::new(); names.len()];
        Recording { names, columns }
    }

    /// An empty recording with every column that `simulate` writes.
    pub fn simulated() -> Self {
        Self::with_columns(channels::all())
    }

    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Removes every row, keeping the columns and their memory.
    pub fn clear(&mut self) {
        self.columns.iter_mut().for_each(Vec::clear);
    }

    /// Reserves room for `rows` more rows.
    pub fn reserve(&mut self, rows: usize) {
        for c in &mut self.columns {
            c.reserve(rows);
        }
    }

    /// The column called `name`.
    pub fn get(&self, name: &str) -> Result<&[f64], AnalysisError> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
            .ok_or_else(|| AnalysisError::MissingColumn(name.to_string()))
    }

    /// Appends one row of a simulated recording (columns as [`channels::all`]).
    pub fn push_sample(&mut self, out: &Outputs, ctrl: &ControllerOutput) {
        let mut row = self.columns.iter_mut();
        sample_values(out, ctrl, |x| row.next().expect("row matches channels::all").push(x));
    }

    /// The pairs (channel of [`channels::all`], column of this recording), in channel order, of the
    /// channels this recording records (a recording of some of the simulated channels, in any
    /// order), for [`Recording::push_selected`].
    pub fn selection(&self) -> Vec<(usize, usize)> {
        channels::all()
            .iter()
            .enumerate()
            .filter_map(|(k, c)| Some((k, self.names.iter().position(|n| n == c)?)))
            .collect()
    }

    /// Appends one row to a recording of some of the simulated channels (`selected` from
    /// [`Recording::selection`]).
    pub fn push_selected(&mut self, selected: &[(usize, usize)], out: &Outputs, ctrl: &ControllerOutput) {
        // The whole row on the stack, then only the chosen values: a test per channel and sample cost
        // more than the row (a fifth of the channels, the analysis' columns, is the common case).
        let mut row = [0.0; channels::COUNT];
        let mut k = 0;
        sample_values(out, ctrl, |x| {
            row[k] = x;
            k += 1;
        });
        for &(k, c) in selected {
            self.columns[c].push(row[k]);
        }
    }
}

/// Every channel's value of one sample, in [`channels::all`]'s order: the one place that order is
/// written.
fn sample_values(out: &Outputs, ctrl: &ControllerOutput, mut put: impl FnMut(f64)) {
    for x in [out.t, out.trunk_pos[0], out.trunk_pos[1], out.trunk_vel[0], out.trunk_vel[1], out.belt_speed] {
        put(x);
    }
    for s in 0..2 {
        out.angles[s].iter().for_each(|&x| put(x));
        out.rates[s].iter().for_each(|&x| put(x));
    }
    for m in 0..4 {
        put(ctrl.references[m]);
        put(out.currents[m]);
        put(out.motor_torques[m]);
        put(out.motor_power[m]);
        put(ctrl.kp_factors[m]);
        put(ctrl.kd_factors[m]);
    }
    put(out.total_power);
    for s in 0..2 {
        let f = &out.springs[s];
        for x in [out.grf[s][0], out.grf[s][1], f.sol, f.gas, f.vas, f.toe_spring_torque, f.toe_tendon] {
            put(x);
        }
        out.spring_energy[s].iter().for_each(|&e| put(e));
        put(out.ankle_power_paper[s]);
        put(out.ankle_power_spring[s]);
        out.foot_heights[s].iter().for_each(|&z| put(z));
        put(ctrl.phases[s]);
    }
    put(out.mechanical_energy);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;
    use crate::simulate::Simulation;

    #[test]
    fn a_selected_recording_holds_the_full_recordings_columns() {
        assert_eq!(channels::all().len(), channels::COUNT);
        let mut sim = Simulation::new(&presets::preset("gas-sol").unwrap());
        let mut full = Recording::simulated();
        // Out of channel order, and not every channel.
        let names =
            vec![channels::MECHANICAL_ENERGY.to_string(), channels::TIME.to_string(), channels::grf_z(Side::Right)];
        let mut some = Recording::with_columns(names.clone());
        let selected = some.selection();
        assert_eq!(selected.len(), 3);
        for _ in 0..50 {
            let (out, ctrl) = sim.tick(true).unwrap().unwrap();
            full.push_sample(&out, &ctrl);
            some.push_selected(&selected, &out, &ctrl);
        }
        for name in &names {
            assert_eq!(some.get(name).unwrap(), full.get(name).unwrap(), "{name}");
        }
    }
}
