//! Parameter sweeps and controller tuning over the EcoWalker model.
//!
//! A sweep is a spec ([`spec`]) resolved into points ([`design`]), each walked and analysed
//! ([`evaluate`]) on all cores ([`runner`]) and stored as Parquet ([`table`], [`store`]), one file per
//! shard, resumable. [`slurm`] writes job-array scripts for clusters, [`tune`] optimises the CPG with
//! CMA-ES ([`cmaes`]), [`heatmap`] draws a two-parameter map as a PNG, and [`robustness`] walks a
//! configuration's robustness set (friction, perturbed starts, assumed parameters, physics steps).
//! [`basin`] samples a gait's basin of attraction (docs/stability.md).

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
pub mod slurm;
pub mod spec;
pub mod stability_study;
pub mod store;
pub mod tuning;

pub use error::{Error, SpecError, StoreError};
pub use spec::{Spec, Sweep};
pub use store::Shard;
