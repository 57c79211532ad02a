//! The studies that walk the EcoWalker model many times, each on all cores:
//!
//! - **sweeps**: a spec ([`sweep_spec`]) resolved into points ([`design`], [`derived`]), each walked and
//!   analysed ([`evaluate`]) on all cores ([`runner`]) and stored as Parquet ([`parquet_table`],
//!   [`store`]), one file per shard, resumable; [`slurm`] writes job-array scripts for clusters and
//!   [`heatmap`] draws a two-parameter map as a PNG;
//! - **tuning**: [`tuning`] optimises the CPG with CMA-ES ([`cmaes`]) against speed, CoT or
//!   human-likeness;
//! - **calibration**: [`calibration`] fits the assumed values to the paper's figures under the
//!   robustness constraint, with its identifiability (docs/calibration.md);
//! - **robustness**: [`robustness`] walks a configuration's robustness set (friction, perturbed
//!   starts, assumed parameters, physics steps);
//! - **stability**: [`basin_sampling`] samples a gait's basin of attraction and [`stability_study`]
//!   runs the whole analysis of `ecowalker stability` (docs/stability.md);
//! - **gain schedules**: [`schedule_comparison`] walks the paper's controller against a schedule
//!   (passive knee flexion initiation) on each configuration.

pub mod basin_sampling;
pub mod calibration;
pub mod cmaes;
pub mod convergence;
pub mod derived;
pub mod design;
pub mod error;
pub mod evaluate;
pub mod heatmap;
pub mod parquet_table;
pub mod robustness;
pub mod runner;
pub mod schedule_comparison;
pub mod slurm;
pub mod stability_study;
pub mod store;
pub mod sweep_spec;
pub mod tuning;

pub use error::{Error, SpecError, StoreError};
pub use store::Shard;
pub use sweep_spec::{Spec, Sweep};
