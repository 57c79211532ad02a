//! EcoWalker's model: planar multibody dynamics of the robot with its spring-tendons, joint stops,
//! ground contact and motors; the paper's CPG + PD controller; the paper's three configurations; and
//! the gait analysis of the paper's Methods. Pure and deterministic: no I/O, no FMI, no Rerun.
//!
//! Pipeline of one physics step (one file per stage): [`kinematics`] → [`passive`] → [`contact`] →
//! [`actuation`] → [`dynamics`] → [`integrator`]. [`plant::Plant`] holds model, state and inputs;
//! [`simulate`] closes the loop with [`controller`]; [`analysis`] turns a [`recording`] into the
//! paper's measures. Sign conventions are defined once, in [`conventions`].

pub mod actuation;
pub mod analysis;
pub mod block;
pub mod config;
pub mod contact;
pub mod controller;
pub mod conventions;
pub mod dynamics;
pub mod error;
pub mod human;
pub mod integrator;
pub mod kinematics;
pub mod model;
pub mod paper;
pub mod parameter_docs;
pub mod passive;
pub mod plant;
pub mod presets;
pub mod recording;
pub mod simulate;
pub mod stability;
pub mod state;
pub mod trig;
pub mod units;

pub use config::Config;
pub use error::{AnalysisError, ConfigError, StepError};
pub use model::Model;
pub use plant::{Inputs, Outputs, Plant};
pub use recording::Recording;
pub use state::State;
