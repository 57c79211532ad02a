//! A human reference beside the robot: a person's sagittal walk (markers and a force plate) through
//! 2D inverse dynamics ([`inverse_dynamics`], with its filter in [`filter`]), averaged over gait
//! cycles as the robot's walks are ([`reference`]), and the robot's human-likeness against it
//! ([`likeness`]). Pure: the data are read by the `io` crate; docs/human.md says where they come from.

pub mod filter;
pub mod inverse_dynamics;
pub mod likeness;
pub mod reference;

pub use crate::analysis::HumanLikeness;
pub use inverse_dynamics::{Anthropometry, HumanDataError, InverseDynamics, MarkerWalk, inverse_dynamics};
pub use likeness::{add_likeness, human_likeness};
pub use reference::{HumanFigures, HumanReference, reference};

/// The low-pass cut-off of markers and force plate, Hz (the toolkit's test of its 2D inverse
/// dynamics uses 6 Hz).
pub const CUTOFF_HZ: f64 = 6.0;
