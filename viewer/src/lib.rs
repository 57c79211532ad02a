//! EcoWalker in Rerun. Loads recordings (simulated or from the robot: the same columns) and logs
//! them with a blueprint: joint angles with the CPG references, motor currents and power, ground
//! reaction and spring forces, ankle power over time and over the gait cycle (the paper's Figs. 2-3),
//! the knee-vs-ankle phase plot (Fig. 4), the animated robot, and a summary beside the paper.
//!
//! Entity paths and timelines are defined once in [`paths`]. Several runs overlay, each in its
//! colour ([`style`]). The model knows nothing of Rerun; this crate only reads its types.

pub mod animation;
pub mod blueprint;
pub mod error;
pub mod layout;
pub mod live;
pub mod paper_plots;
pub mod paths;
pub mod runs;
pub mod series;
pub mod sink;
pub mod style;
pub mod summary;
pub mod sweep_map;

pub use error::ViewerError;
pub use live::LiveRun;
pub use paths::path_safe;
pub use runs::{Options, RunView, log_runs, log_summary};
pub use sink::{Destination, LOCAL_VIEWER_URL, Output};
