//! The plant's state: exactly what an FMU saves and restores (MuJoCo's `mjtState`).

use serde::{Deserialize, Serialize};

use crate::conventions::Side;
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

    /// The joint angles (hip, knee, ankle, toe) of one leg, rad.
    pub fn leg_angles(&self, side: Side) -> [f64; 4] {
        let o = 2 + 4 * side.index();
        [self.q[o], self.q[o + 1], self.q[o + 2], self.q[o + 3]]
    }

    /// The joint rates (hip, knee, ankle, toe) of one leg, rad/s.
    pub fn leg_rates(&self, side: Side) -> [f64; 4] {
        let o = 2 + 4 * side.index();
        [self.v[o], self.v[o + 1], self.v[o + 2], self.v[o + 3]]
    }

    /// True when every number of the state is finite.
    pub fn is_finite(&self) -> bool {
        self.t.is_finite() && self.q.iter().chain(self.v.iter()).all(|x| x.is_finite())
    }
}
