//! A configuration (a paper preset or a user's file) set on an FMU as its parameters: `configuration`
//! first (the paper configuration the others start from), then every configuration key the FMU
//! exposes (`section.field`); after initialisation (FMI 2.0 allows no reads before) each is read back
//! and compared bit for bit. A key of a section the FMU must hold that it lacks, refuses or changes
//! is an error: the FMU would not run that configuration.

use ecowalker_model::conventions::{Joint, Side};
use ecowalker_model::keys;
use ecowalker_model::recording::channels;
use ecowalker_model::{Config, presets};

use crate::slave::{HostError, Slave};

/// What was set, to be read back once the FMU is initialised ([`Settings::verify`]).
#[derive(Debug, Default)]
pub struct Settings {
    reals: Vec<(String, u32, f64)>,
    bools: Vec<(String, u32, bool)>,
}

/// Sets `config` on `slave`: `configuration` (the paper configuration of `config`'s name, else
/// gas-sol: every key is set next, so it only decides where the FMU starts from), then every key of
/// `config` that `slave` has as a parameter. Every key of `required` sections must be a parameter
/// of `slave`.
pub fn set_configuration(slave: &mut Slave, config: &Config, required: &[&str]) -> Result<Settings, HostError> {
    slave.set_integer("configuration", configuration_index(config))?;
    let (mut reals, mut bools) = (Vec::new(), Vec::new());
    for key in keys::all::<Config>() {
        let section = key.path.split('.').next().unwrap_or_default();
        let vr = match slave.var(key.path) {
            Ok(v) if v.causality == "parameter" => v.vr,
            _ if required.contains(&section) => {
                return Err(mismatch(slave, format!("no parameter `{}`: it cannot run this configuration", key.path)));
            }
            _ => continue,
        };
        let value = (key.get)(config);
        if key.is_switch() {
            bools.push((key.path.to_string(), vr, value != 0.0));
        } else {
            reals.push((key.path.to_string(), vr, value));
        }
    }
    set_reals(slave, &reals)?;
    let vrs: Vec<u32> = bools.iter().map(|b| b.1).collect();
    let values: Vec<bool> = bools.iter().map(|b| b.2).collect();
    slave.set_booleans(&vrs, &values)?;
    Ok(Settings { reals, bools })
}

/// Sets `(key, value reference, value)` rows.
fn set_reals(slave: &mut Slave, reals: &[(String, u32, f64)]) -> Result<(), HostError> {
    let vrs: Vec<u32> = reals.iter().map(|r| r.1).collect();
    let values: Vec<f64> = reals.iter().map(|r| r.2).collect();
    slave.set_reals(&vrs, &values)
}

impl Settings {
    /// Adds real parameters `(name, value)`, set now by name.
    pub fn set_named_reals(&mut self, slave: &mut Slave, parameters: &[(String, f64)]) -> Result<(), HostError> {
        let mut reals = Vec::with_capacity(parameters.len());
        for (name, value) in parameters {
            let v = slave.var(name)?;
            if v.causality != "parameter" {
                return Err(mismatch(slave, format!("`{name}` is not a parameter")));
            }
            reals.push((name.clone(), v.vr, *value));
        }
        set_reals(slave, &reals)?;
        self.reals.extend(reals);
        Ok(())
    }

    /// Reads every parameter back (after initialisation) and compares it with what was set.
    pub fn verify(&self, slave: &mut Slave) -> Result<(), HostError> {
        let vrs: Vec<u32> = self.reals.iter().map(|r| r.1).collect();
        let mut back = vec![0.0; vrs.len()];
        slave.get_reals(&vrs, &mut back)?;
        for ((key, _, want), got) in self.reals.iter().zip(&back) {
            if want.to_bits() != got.to_bits() {
                return Err(mismatch(slave, format!("holds {key} = {got} after being set to {want}")));
            }
        }
        let vrs: Vec<u32> = self.bools.iter().map(|b| b.1).collect();
        let mut back = vec![false; vrs.len()];
        slave.get_booleans(&vrs, &mut back)?;
        for ((key, _, want), got) in self.bools.iter().zip(&back) {
            if want != got {
                return Err(mismatch(slave, format!("holds {key} = {got} after being set to {want}")));
            }
        }
        Ok(())
    }
}

/// The FMUs' `configuration` for `config`: its paper configuration (1 = gas-sol, 2 = sol, 3 = gas),
/// else gas-sol (every key is set after it, so it only decides where the FMU starts from).
pub fn configuration_index(config: &Config) -> i32 {
    presets::number_of(&config.name).unwrap_or(1)
}

/// The plant FMU's start angles for `config`: its documented start pose (the CPG's references at
/// the controller's initial phases), rad, so that the plant starts where `simulate` does, exactly.
pub fn start_pose(config: &Config) -> Vec<(String, f64)> {
    let joints = ecowalker_model::simulate::start_joints(config);
    let mut out = Vec::new();
    for side in Side::BOTH {
        for joint in [Joint::Hip, Joint::Knee] {
            out.push((channels::start_angle(side, joint), joints[side.index()][joint.index()]));
        }
    }
    out
}

fn mismatch(slave: &Slave, message: String) -> HostError {
    HostError::Configuration { fmu: slave.label.clone(), message }
}
