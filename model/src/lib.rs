//! EcoWalker's model: planar multibody dynamics of the robot with its spring-tendons, joint stops,
//! ground contact and motors; the paper's CPG + PD controller; the paper's three configurations; and
//! the gait analysis of the paper's Methods. Pure and deterministic: no I/O, no FMI, no Rerun.
//!
//! Data flows one way through the modules:
//! - [`config`] (the parameters as data, with [`keys`] reading and writing them by dotted key) and
//!   [`presets`] (the paper's three configurations) →
//! - [`physics`] (a static model built once from the configuration, a state, and one file per stage
//!   of a step; [`physics::plant::Plant`] is what is stepped) and [`controller`] (CPG and PD) →
//! - [`simulate`] (the closed loop at the controller's rate) → a [`recording`] →
//! - [`analysis`] (the paper's measures), [`human`] (the human reference and likeness) and
//!   [`stability`] (return maps and Floquet multipliers of the closed loop).
//!
//! Sign conventions are defined once, in [`conventions`]; units at the configuration's edge in [`units`].

pub mod analysis;
pub mod config;
pub mod controller;
pub mod conventions;
pub mod error;
pub mod human;
pub mod keys;
pub mod paper;
pub mod physics;
pub mod presets;
pub mod recording;
pub mod simulate;
pub mod stability;
pub mod trig;
pub mod units;

pub use config::Config;
pub use error::{AnalysisError, ConfigError, StateBytesError, StepError};
pub use physics::plant::{Inputs, Outputs, Plant};
pub use physics::state::State;
pub use physics::static_model::Model;
pub use recording::Recording;
