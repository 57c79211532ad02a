//! The plant's state: exactly what an FMU saves and restores (MuJoCo's `mjtState`).

use serde::{Deserialize, Serialize};

use crate::conventions::NQ;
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

    /// The state as `1 + 2 NQ` numbers: t, q, v.
    pub fn to_vec(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(1 + 2 * NQ);
        out.push(self.t);
        out.extend(self.q.iter());
        out.extend(self.v.iter());
        out
    }

    /// The inverse of [`State::to_vec`]; `None` for a wrong length.
    pub fn from_slice(data: &[f64]) -> Option<Self> {
        (data.len() == 1 + 2 * NQ).then(|| State {
            t: data[0],
            q: VecN::from_column_slice(&data[1..1 + NQ]),
            v: VecN::from_column_slice(&data[1 + NQ..]),
        })
    }
}
