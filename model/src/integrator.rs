//! Time integration (stage 6): BDF2, linearly implicit in the smooth stiff terms, with the one-sided
//! forces (ground contact, joint stops) evaluated at the end of the step by an active-set iteration.
//!
//! Both schemes have the form `q1 = qa + b v1`, `M (v1 - va) = b F(q1, v1)`:
//! implicit Euler `qa = q0`, `va = v0`, `b = h`; BDF2 `qa = (4 q0 - q_1) / 3`, `va = (4 v0 - v_1) / 3`,
//! `b = 2 h / 3` with the previous step's `q_1`, `v_1` (the first step, and any step of another length
//! than the last, is implicit Euler). `F` is
//! - the springs, joint and boom friction, linearised: `f_s + K (q1 - q0) + D (v1 - v0)`;
//! - gravity and velocity products, explicit (BDF2 extrapolates them and the mass
//!   matrix to the end of the step, `2 x0 - x_1`, which keeps the scheme second order);
//! - the motor torques, held over the controller period;
//! - each contact point and joint stop with its own law at the end of the step, the contact's
//!   kinematics linearised at the start: normal `F_n = -k z1 - c z1'`, friction
//!   `F_t = -mu s(u1) F_n` (linearised in `u1` and `F_n`), a stop `k (q_min - q1) - c q1'`, each only while
//!   it pushes. Which elements push at the end is not known in advance: the step is solved with the
//!   elements that pushed at its start, every element's force at the end is checked, and the step is
//!   solved again with the corrected set until no element changes (a few times at most). A contact
//!   therefore acts from the step it touches in, and never pulls at the end of a step.
//!
//! The matrix `M - b D - b^2 K` plus the elements' terms keeps the robot's block-arrow shape; friction
//! makes it unsymmetric, so each leg's block is solved by LU (`block::Arrow`).

use crate::block::{Arrow, BlockArrow};
use crate::contact;
use crate::dynamics::{Evaluated, VecN};
use crate::error::StepError;
use crate::model::Model;
use crate::passive;
use crate::state::{Previous, State, all_finite};

/// Active-set passes per step before the last one is accepted (it settles in 1-3 passes).
const MAX_PASSES: usize = 8;

/// What BDF2 needs of the previous step besides its state: its explicit force and mass matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreviousTerms {
    pub explicit_force: VecN,
    pub mass: BlockArrow,
}

impl PreviousTerms {
    pub fn of(eval: &Evaluated) -> Self {
        PreviousTerms { explicit_force: eval.explicit_force, mass: eval.mass }
    }
}

/// Advances `state` by `h` with generalised motor torques `tau`; `previous` holds the terms of the
/// step that led to `state` (BDF2 when it matches `state.previous` and `h`, implicit Euler otherwise).
/// Records the step in `state.previous`.
pub fn step(
    model: &Model,
    eval: &Evaluated,
    tau: &VecN,
    state: &mut State,
    h: f64,
    previous: Option<&PreviousTerms>,
) -> Result<(), StepError> {
    let (q0, v0) = (state.q, state.v);
    let bdf2 = match (&state.previous, previous) {
        (Some(p), Some(terms)) if p.h == h => Some((p, terms)),
        _ => None,
    };
    let (qa, va, b, force, mass) = match bdf2 {
        Some((p, terms)) => (
            (q0 * 4.0 - p.q) / 3.0,
            (v0 * 4.0 - p.v) / 3.0,
            2.0 * h / 3.0,
            eval.linearised_force + eval.explicit_force * 2.0 - terms.explicit_force + tau,
            eval.mass.extrapolate(&terms.mass),
        ),
        None => (q0, v0, h, eval.linearised_force + eval.explicit_force + tau, eval.mass),
    };
    let guess = state.previous.map(|p| p.active);
    let (dv, active) =
        solve(model, eval, &q0, &v0, &qa, &va, b, &force, &mass, guess).ok_or(StepError::Singular { t: state.t })?;
    state.v = v0 + dv;
    state.q = qa + state.v * b;
    state.previous = Some(Previous { q: q0, v: v0, h, active });
    if !all_finite(&state.q, &state.v) {
        return Err(StepError::NonFinite { t: state.t });
    }
    Ok(())
}

/// One contact point in the step's terms: its rows of the Jacobian over (x, z | leg), height, slip
/// and normal force at the start.
struct Point {
    side: usize,
    gx: [f64; 6],
    gz: [f64; 6],
    z0: f64,
    slip0: f64,
    normal0: f64,
}

/// `g . v` over (x, z | leg `side`).
#[inline]
fn rate(g: &[f64; 6], v: &VecN, side: usize) -> f64 {
    let o = 2 + 4 * side;
    g[0] * v[0] + g[1] * v[1] + g[2] * v[o] + g[3] * v[o + 1] + g[4] * v[o + 2] + g[5] * v[o + 3]
}

/// The joint stops in `passive`'s order: (side, joint, lower?).
const STOPS: [(usize, usize, bool); 16] = {
    let mut t = [(0, 0, false); 16];
    let mut i = 0;
    while i < 16 {
        t[i] = (i / 8, (i % 8) / 2, i % 2 == 0);
        i += 1;
    }
    t
};

/// The one-sided elements that act (bits: contact points 0-5, stops 6-21) when the state moves from
/// `q0` by `dq` to the velocity `v1`, the points' kinematics linearised at the start.
fn acting(model: &Model, points: &[Point; 6], q0: &VecN, dq: &VecN, v1: &VecN) -> u32 {
    let mut bits = 0u32;
    for (i, p) in points.iter().enumerate() {
        if contact::normal(model, p.z0 + rate(&p.gz, dq, p.side), rate(&p.gz, v1, p.side)).1 {
            bits |= 1 << i;
        }
    }
    for (i, &(side, joint, lower)) in STOPS.iter().enumerate() {
        let j = 2 + 4 * side + joint;
        if passive::stop(model, joint, lower, q0[j] + dq[j], v1[j]).1 {
            bits |= 1 << (6 + i);
        }
    }
    bits
}

/// Solves the step for `dv = v1 - v0` (see the module's equations), iterating the active set from
/// `guess` (the last step's, else the elements pushing now); returns `dv` and the final set.
#[allow(clippy::too_many_arguments)]
fn solve(
    model: &Model,
    eval: &Evaluated,
    q0: &VecN,
    v0: &VecN,
    qa: &VecN,
    va: &VecN,
    b: f64,
    force: &VecN,
    mass: &BlockArrow,
    guess: Option<u32>,
) -> Option<(VecN, u32)> {
    let (k, c, mu, eps) = (model.contact_stiffness, model.contact_damping, model.friction, model.friction_velocity);
    // q1 - q0 = dq0 + b dv.
    let dq0 = qa - q0 + v0 * b;
    let stiffness = [&eval.passive[0].stiffness, &eval.passive[1].stiffness];
    let base = Arrow::combine(mass, &eval.damping, -b, stiffness, -b * b);
    let mut k_dq0 = VecN::zeros();
    for (s, k_leg) in stiffness.iter().enumerate() {
        let o = 2 + 4 * s;
        let f = *k_leg * nalgebra::Vector4::new(dq0[o], dq0[o + 1], dq0[o + 2], dq0[o + 3]);
        for i in 0..4 {
            k_dq0[o + i] = f[i];
        }
    }
    let rhs_base = (force + k_dq0) * b - mass.mul(&(v0 - va));

    let points: [Point; 6] = std::array::from_fn(|i| {
        let (side, n) = (i / 3, i % 3);
        let site = eval.legs[side].contacts()[n];
        let j = &site.jac;
        Point {
            side,
            gx: [1.0, 0.0, j[(0, 0)], j[(0, 1)], j[(0, 2)], j[(0, 3)]],
            gz: [0.0, 1.0, j[(1, 0)], j[(1, 1)], j[(1, 2)], j[(1, 3)]],
            z0: site.pos.y,
            slip0: site.vel.x + eval.belt_speed,
            normal0: eval.contacts[side][n].force.y,
        }
    });
    let mut active = match guess {
        Some(bits) => bits,
        // The elements that act now.
        None => acting(model, &points, q0, &VecN::zeros(), v0),
    };

    let mut dv = VecN::zeros();
    let (ak, aks) = (k * b + c, model.stop_stiffness * b + model.stop_damping);
    for _ in 0..MAX_PASSES {
        let mut a = base;
        let mut rhs = rhs_base;
        for (i, p) in points.iter().enumerate() {
            if active & (1 << i) == 0 {
                continue;
            }
            let root = (p.slip0 * p.slip0 + eps * eps).sqrt();
            let s0 = p.slip0 / root;
            let ds = eps * eps / (root * root * root);
            // F_n(dv) = f_star - ak (gz . dv); the force acts along w = gz - mu s0 gx.
            let (f_star, _) = contact::normal(model, p.z0 + rate(&p.gz, &dq0, p.side), rate(&p.gz, v0, p.side));
            let w: [f64; 6] = std::array::from_fn(|r| p.gz[r] - mu * s0 * p.gx[r]);
            let o = 2 + 4 * p.side;
            rhs[0] += b * f_star * w[0];
            rhs[1] += b * f_star * w[1];
            for r in 0..4 {
                rhs[o + r] += b * f_star * w[2 + r];
            }
            a.add_outer(p.side, &w, &p.gz, b * ak);
            // Friction's slope in the slip, at the normal force of the start.
            if p.normal0 > 0.0 {
                a.add_outer(p.side, &p.gx, &p.gx, b * mu * p.normal0 * ds);
            }
        }
        for (i, &(side, joint, lower)) in STOPS.iter().enumerate() {
            if active & (1 << (6 + i)) == 0 {
                continue;
            }
            let j = 2 + 4 * side + joint;
            let (t_star, _) = passive::stop(model, joint, lower, q0[j] + dq0[j], v0[j]);
            rhs[j] += b * t_star;
            a.l[side][joint][joint] += b * aks;
        }
        dv = a.solve(&rhs)?;
        let now = acting(model, &points, q0, &(dq0 + dv * b), &(v0 + dv));
        let changed = now != active;
        active = now;
        if !changed {
            break;
        }
    }
    Some((dv, active))
}
