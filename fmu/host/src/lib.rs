//! The importer side of EcoWalker's FMUs: [`slave`] loads an FMU (FMI 2.0 or 3.0) with the `fmi`
//! crate and talks to it by variable name; [`cosim`] closes the controller-plant loop between two
//! such FMUs the way the native simulation does; [`configure`] sets a configuration on an FMU as its
//! parameters and checks it. Used by `ecowalker fmu cosim` and, for the
//! controller alone, by the hardware bridge: neither knows the FMUs' internals, only their files.

pub mod configure;
pub mod cosim;
pub mod fmu_log;
pub mod slave;

pub use slave::{HostError, Slave};
