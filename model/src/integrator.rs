//! Time integration (stage 6): linearly implicit Euler in the stiff terms.
//!
//! `(M - h D - h^2 K) dv = h (f + tau + h K v)`, then `v += dv`, `q += h v` (velocity first, so the
//! scheme is semi-implicit in q). `K` and `D` hold only the stiff, dissipative derivatives (springs,
//! stops, contact, friction), which keeps the matrix symmetric positive definite: the step is stable
//! for the stiff contacts and stops at steps the explicit part allows (gravity, motors, Coriolis).

use crate::dynamics::{Evaluated, VecN};
use crate::error::StepError;
use crate::state::State;

/// Advances `state` by `h` with generalised motor torques `tau`.
pub fn step(eval: &Evaluated, tau: &VecN, state: &mut State, h: f64) -> Result<(), StepError> {
    let a = eval.mass.add_scaled(&eval.damping, -h).add_scaled(&eval.stiffness, -h * h);
    let rhs = (eval.force + tau + eval.stiffness.mul(&state.v) * h) * h;
    let dv = a.solve(&rhs).ok_or(StepError::Singular { t: state.t })?;
    state.v += dv;
    state.q += state.v * h;
    if !state.is_finite() {
        return Err(StepError::NonFinite { t: state.t });
    }
    Ok(())
}
