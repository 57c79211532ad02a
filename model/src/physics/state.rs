//! The plant's state: exactly what an FMU saves and restores (MuJoCo's `mjtState`).

use serde::{Deserialize, Serialize};

use crate::conventions::{Side, VecN};

/// Time, generalised positions and velocities (see [`crate::conventions`] for their order and signs),
/// and the step that led here (the two-step integrator's memory).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct State {
    pub t: f64,
    pub q: VecN,
    pub v: VecN,
    /// The previous step's start and length; `None` at a start (the next step is then implicit Euler).
    #[serde(default)]
    pub previous: Option<Previous>,
}

/// Positions and velocities at the start of the last step, its length, and which one-sided elements
/// pushed at its end (the next step's first guess; bits 0-5 contact points, 6-21 joint stops).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Previous {
    pub q: VecN,
    pub v: VecN,
    pub h: f64,
    pub active: u32,
}

impl State {
    pub fn zeros() -> Self {
        State { t: 0.0, q: VecN::zeros(), v: VecN::zeros(), previous: None }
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
        self.t.is_finite()
            && all_finite(&self.q, &self.v)
            && self.previous.as_ref().is_none_or(|p| p.h.is_finite() && all_finite(&p.q, &p.v))
    }
}

/// True when every number of `q` and `v` is finite (the physics step's check, once a step).
#[inline]
pub fn all_finite(q: &VecN, v: &VecN) -> bool {
    // x * 0 is 0 for every finite x, NaN otherwise.
    (q * 0.0).sum() + (v * 0.0).sum() == 0.0
}
