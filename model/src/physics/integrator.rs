//! Time integration (stage 6): BDF2, linearly implicit in the smooth stiff terms, with the one-sided
//! forces (ground contact, joint stops) evaluated at the end of the step by an active-set iteration.
//!
//! Both schemes have the form `q1 = qa + b v1`, `M (v1 - va) = b F(q1, v1)`:
//! implicit Euler `qa = q0`, `va = v0`, `b = h`; BDF2 `qa = (4 q0 - q_1) / 3`, `va = (4 v0 - v_1) / 3`,
//! `b = 2 h / 3` with the previous step's `q_1`, `v_1`; a step `w` times as long as the previous one
//! takes the variable-step coefficients of [`bdf2_start`] (the first step, and a step more than
//! [`MAX_STEP_RATIO`] times the last, is implicit Euler). `F` is
//! - the springs, joint and boom friction, linearised: `f_s + K (q1 - q0) + D (v1 - v0)`;
//! - gravity and velocity products, explicit (BDF2 extrapolates them and the mass
//!   matrix to the end of the step, `2 x0 - x_1`, which keeps the scheme second order);
//! - the motor torques, held over the controller period;
//! - each contact point and joint stop with its own law at the end of the step, the contact's
//!   kinematics linearised at the start: normal `F_n = -k z1 - c z1'`, friction
//!   `F_t = -mu s(u1) F_n` (linearised in `F_n`, and in `u1` by the secant `s(u0) u1 / u0` through
//!   zero slip, which cannot overshoot it), a stop `k (q_min - q1) - c q1'`, each only while
//!   it pushes. Which elements push at the end is not known in advance: the step is solved with the
//!   elements that pushed at its start, every element's force at the end is checked, and the step is
//!   solved again with the corrected set until no element changes, or until it alternates between
//!   two sets (an element at the edge of acting; the second is taken). A contact therefore acts from
//!   the step it touches in, and never pulls at the end of a step.
//!
//! The matrix `M - b D - b^2 K` plus the elements' terms keeps the robot's block-arrow shape; friction
//! makes it unsymmetric, so each leg's block is solved by LU (`block_arrow::Arrow`).

use crate::conventions::VecN;
use crate::error::StepError;
use crate::physics::block_arrow::{Arrow, BlockArrow, ahead};
use crate::physics::contact;
use crate::physics::dynamics::Evaluated;
use crate::physics::kinematics::Site;
use crate::physics::passive;
use crate::physics::state::{Previous, State, all_finite};
use crate::physics::static_model::Model;

/// Active-set passes per step before the last one is accepted (it settles or alternates between two
/// sets within 1-3 passes).
const MAX_PASSES: usize = 8;

/// The largest ratio of a step to the previous one that BDF2 takes; a longer step restarts with
/// implicit Euler. Variable-step BDF2 is zero-stable for ratios below 1 + sqrt 2 (Grigorieff 1983);
/// 2 keeps a margin.
pub const MAX_STEP_RATIO: f64 = 2.0;

/// The known part `qa`, `va` and the factor `b` of a BDF2 step of length `h`, `w` times the previous
/// one (which started at `q_1`, `v_1`): `x1 = ((1 + w)^2 x0 - w^2 x_1) / (1 + 2w) + b x1'` with
/// `b = h (1 + w) / (1 + 2w)`. `w = 1` is computed as the constant-step formula
/// `(4 x0 - x_1) / 3`, `b = 2h / 3`, which every step of a constant length takes.
#[inline(always)]
fn bdf2_start(q0: &VecN, v0: &VecN, q_1: &VecN, v_1: &VecN, h: f64, w: f64) -> (VecN, VecN, f64) {
    if w == 1.0 {
        return ((q0 * 4.0 - q_1) / 3.0, (v0 * 4.0 - v_1) / 3.0, 2.0 * h / 3.0);
    }
    let d = 1.0 + 2.0 * w;
    let (a0, a1) = ((1.0 + w) * (1.0 + w) / d, w * w / d);
    (q0 * a0 - q_1 * a1, v0 * a0 - v_1 * a1, h * (1.0 + w) / d)
}

/// Advances `state` by `h` with generalised motor torques `tau`; `eval` is the evaluation at `state`
/// and `previous` the one at `state.previous` (BDF2 when there is one, implicit Euler otherwise).
/// Records the step in `state.previous`.
#[inline(always)]
pub fn step(
    model: &Model,
    eval: &Evaluated,
    tau: &VecN,
    state: &mut State,
    h: f64,
    previous: Option<&Evaluated>,
) -> Result<(), StepError> {
    let (q0, v0) = (state.q, state.v);
    // BDF2 with the ratio w of this step to the previous one; beyond MAX_STEP_RATIO the two-step
    // method is not zero-stable enough, and a fresh start is taken.
    let bdf2 = match (&state.previous, previous) {
        (Some(p), Some(terms)) if p.h > 0.0 && h / p.h <= MAX_STEP_RATIO => Some((p, terms, h / p.h)),
        _ => None,
    };
    let extrapolated;
    let (qa, va, b, force, mass) = match bdf2 {
        Some((p, terms, w)) => {
            extrapolated = eval.mass.extrapolate(&terms.mass, w);
            let (qa, va, b) = bdf2_start(&q0, &v0, &p.q, &p.v, h, w);
            let explicit = ahead(eval.explicit_force, terms.explicit_force, w);
            (qa, va, b, eval.linearised_force + explicit + tau, &extrapolated)
        }
        None => (q0, v0, h, eval.linearised_force + eval.explicit_force + tau, &eval.mass),
    };
    let guess = state.previous.map(|p| p.active);
    let (dv, active) =
        solve(model, eval, &q0, &v0, &qa, &va, b, &force, mass, guess).ok_or(StepError::Singular { t: state.t })?;
    state.v = v0 + dv;
    state.q = qa + state.v * b;
    state.previous = Some(Previous { q: q0, v: v0, h, active });
    if !all_finite(&state.q, &state.v) {
        return Err(StepError::NonFinite { t: state.t });
    }
    Ok(())
}

/// The contact points in bit order (left heel, toe joint, toe tip, then the right's).
#[inline(always)]
fn point(eval: &Evaluated, i: usize) -> (usize, &Site) {
    let side = i / 3;
    (side, eval.legs[side].contacts()[i % 3])
}

/// A point's vertical motion `gz . x` over (x, z | its leg), for a state change or a velocity `x`.
#[inline(always)]
fn vertical(site: &Site, x: &VecN, side: usize) -> f64 {
    let (j, o) = (&site.jac, 2 + 4 * side);
    x[1] + j[(1, 0)] * x[o] + j[(1, 1)] * x[o + 1] + j[(1, 2)] * x[o + 2] + j[(1, 3)] * x[o + 3]
}

/// The one-sided elements that act (bits: contact points 0-5, then per leg and joint the lower and
/// the upper stop, 6-21) when the state moves from `q0` by `dq` to the velocity `v1`, the points'
/// kinematics linearised at the start.
#[inline(always)]
fn acting(model: &Model, eval: &Evaluated, q0: &VecN, dq: &VecN, v1: &VecN) -> u32 {
    let mut bits = 0u32;
    for (side, leg) in eval.legs.iter().enumerate() {
        for (n, site) in leg.contacts().into_iter().enumerate() {
            let z1 = site.pos.y + vertical(site, dq, side);
            // Only a point below the ground can push (the law checks it again); the others'
            // velocity is not worth computing.
            if z1 < 0.0 && contact::normal(model, z1, vertical(site, v1, side)).1 {
                bits |= 1 << (3 * side + n);
            }
        }
        for joint in 0..4 {
            let k = 2 + 4 * side + joint;
            let (q1, bit) = (q0[k] + dq[k], 6 + 8 * side + 2 * joint);
            // Only a joint past a limit can be stopped (the laws check it again).
            if q1 < model.joint_min[joint] && passive::stop(model, joint, true, q1, v1[k]).1 {
                bits |= 1 << bit;
            }
            if q1 > model.joint_max[joint] && passive::stop(model, joint, false, q1, v1[k]).1 {
                bits |= 1 << (bit + 1);
            }
        }
    }
    // A rocker sole's point (the heel's slot) stands for its toe joint too. Cleared here, not
    // skipped in the loop: a test in it keeps the loop from unrolling.
    if model.seg.is_rocker() {
        bits &= !(1 << 1 | 1 << 4);
    }
    bits
}

/// Solves the step for `dv = v1 - v0` (see the module's equations), iterating the active set from
/// `guess` (the last step's, else the elements pushing now); returns `dv` and the final set.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
// Long because: the active-set iteration of one step shares the step's matrices and buffers;
// split, the hot loop would pass them between functions at every iteration.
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
    // The springs' force at the end of the step without dv: f + K dq0.
    let mut spring_force = *force;
    for (s, k_leg) in stiffness.iter().enumerate() {
        let o = 2 + 4 * s;
        let f = *k_leg * nalgebra::Vector4::new(dq0[o], dq0[o + 1], dq0[o + 2], dq0[o + 3]);
        for i in 0..4 {
            spring_force[o + i] += f[i];
        }
    }
    let rhs_base = spring_force * b - mass.mul(&(v0 - va));

    let mut active = match guess {
        Some(bits) => bits,
        // The elements that act now.
        None => acting(model, eval, q0, &VecN::zeros(), v0),
    };

    let mut dv = VecN::zeros();
    let (ak, aks) = (k * b + c, model.stop_stiffness * b + model.stop_damping);
    let mut before = None;
    for _ in 0..MAX_PASSES {
        let mut a = Arrow::combine(mass, &model.viscous_friction, b, stiffness, -b * b);
        let mut rhs = rhs_base;
        let mut bits = active & 0x3f;
        while bits != 0 {
            let i = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let (side, site) = point(eval, i);
            let start = &eval.contacts[side][i % 3];
            // The friction's direction and slope at the start (computed there for a point in contact).
            let (s0, slope) = if start.force.y > 0.0 {
                (start.slip_direction, b * mu * start.force.y * start.slip_secant)
            } else {
                let slip0 = site.vel.x + eval.belt_speed;
                (slip0 / (slip0 * slip0 + eps * eps).sqrt(), 0.0)
            };
            // F_n(dv) = f_star - ak (gz . dv); the force acts along gz - mu s0 gx.
            let z = site.pos.y + vertical(site, &dq0, side);
            let (f_star, _) = contact::normal(model, z, vertical(site, v0, side));
            a.add_contact(side, &site.jac, [[slope, -b * ak * mu * s0], [0.0, b * ak]]);
            let (fx, fz) = (-b * f_star * mu * s0, b * f_star);
            let (j, o) = (&site.jac, 2 + 4 * side);
            rhs[0] += fx;
            rhs[1] += fz;
            for r in 0..4 {
                rhs[o + r] += fx * j[(0, r)] + fz * j[(1, r)];
            }
        }
        let mut bits = active >> 6;
        while bits != 0 {
            let i = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let (j, joint, lower) = (2 + i / 2, (i / 2) % 4, i.is_multiple_of(2));
            let (t_star, _) = passive::stop(model, joint, lower, q0[j] + dq0[j], v0[j]);
            rhs[j] += b * t_star;
            a.l[(j - 2) / 4][joint][joint] += b * aks;
        }
        dv = a.solve(&rhs)?;
        let now = acting(model, eval, q0, &(dq0 + dv * b), &(v0 + dv));
        // Settled, or alternating between two sets: an element at the edge of acting (a point that
        // its contact's damping pushes back above the ground within the step, or a stop's joint
        // back inside its range) acts in one solve and is clear in the other. Further passes would
        // only alternate, so this pass's solve is taken (and the other set is the next step's
        // first guess).
        let settled = now == active || before == Some(now);
        before = Some(active);
        active = now;
        if settled {
            break;
        }
    }
    Some((dv, active))
}
