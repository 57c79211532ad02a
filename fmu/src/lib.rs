//! EcoWalker's plant and controller as FMI co-simulation FMUs, FMI 2.0 and 3.0 from one shared
//! library (the instantiation token picks the component). Nothing here adds physics: the plant and
//! the controller are `ecowalker-model`'s, behind the standard's C ABI.
//!
//! Files: [`variables`] (the table every description and dispatch comes from), [`parameters`] (the
//! configuration as parameters), [`plant`] and [`controller`] (the two components), [`instance`]
//! (FMI's state machine, once for both standards), `state_calls` (the FMU-state calls, likewise),
//! [`fmi2`] / [`fmi3`] (the C ABIs), [`description`]
//! (modelDescription.xml), [`platform`] (the binaries' platforms), [`package`] (the .fmu and .ssp
//! archives), [`dist`] (the downloadable set: archives, a README for FMU users, SHA-256 sums).

pub mod controller;
pub mod description;
pub mod dist;
mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod package;
pub mod parameters;
mod params_vars;
pub mod plant;
pub mod platform;
mod state_bytes;
mod state_calls;
pub mod variables;

/// The variable tables of both components.
pub fn components() -> [variables::Component; 2] {
    [plant::Table::new().component, controller::Table::new().component]
}
