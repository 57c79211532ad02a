//! The plant's state: exactly what an FMU saves and restores (MuJoCo's `mjtState`).

use serde::{Deserialize, Serialize};

use crate::dynamics::VecN;

/// Time, generalised positions and velocities (see [`crate::conventions`] for their order and signs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct State {
    pub t: f64,
    pub q: VecN,
    pub v: VecN,
}

impl State {
    pub fn zeros() -> Self {
        State { t: 0.0, q: VecN::zeros(), v: VecN::zeros() }
    }

    /// True when every number of the state is finite.
    pub fn is_finite(&self) -> bool {
        self.t.is_finite() && self.q.iter().chain(self.v.iter()).all(|x| x.is_finite())
    }
}
