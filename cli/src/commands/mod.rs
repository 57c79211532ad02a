//! One module per subcommand.

pub mod analyze;
pub mod bench;
pub mod bridge;
pub mod calibrate;
pub mod compare;
pub mod config;
pub mod figures;
pub mod fmu;
pub mod human;
pub mod robustness;
pub mod simulate;
pub mod stability;
pub mod sweep;
pub mod tune;
pub mod view;
