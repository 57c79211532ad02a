//! Assembly of the equations of motion at one state (stage 5): `M(q) q'' = f(q, q') + tau_motor`,
//! with the derivatives `D = df/dq'` (here) and `K = df/dq` (per leg, `passive`) of the smooth stiff terms
//! for the implicit integrator.
//!
//! `M = sum_b m_b J_b^T J_b + I_b s_b^T s_b` over the eight leg segments (plus the trunk and boom in x, z
//! and the motors' reflected rotor inertia on hip and knee). `f` is kept in the parts the integrator
//! treats differently: the explicit force (gravity minus velocity-product terms
//! `-sum_b m_b J_b^T (J_b' q')`), the linearised force (springs, joint and boom friction, with `K`
//! and `D`), and the one-sided ground contacts and joint stops, which the integrator
//! evaluates at the end of its step from the contact points' kinematics here (the contact forces and
//! stop torques at this state are kept for outputs). Motor torques are added by the integrator because
//! they depend on the inputs, not on the state alone.

use nalgebra::SVector;

use crate::block::BlockArrow;
use crate::contact::{self, ContactForce};
use crate::conventions::{NQ, SEGMENT_ANGLE_ROWS, Side, X, Z};
use crate::kinematics::{self, LegKinematics, V2};
use crate::model::Model;
use crate::passive::{self, PassiveLeg};
use crate::state::State;

pub type VecN = SVector<f64, NQ>;

/// Everything that depends on the state alone, evaluated once per step and reused for outputs.
#[derive(Debug, Clone, Default)]
pub struct Evaluated {
    pub legs: [LegKinematics; 2],
    pub passive: [PassiveLeg; 2],
    /// Per leg: heel, toe joint, toe tip.
    pub contacts: [[ContactForce; 3]; 2],
    pub mass: BlockArrow,
    /// Gravity and velocity products.
    pub explicit_force: VecN,
    /// Springs, joint and boom friction (what the legs' `passive[s].stiffness` and `damping` linearise).
    pub linearised_force: VecN,
    pub damping: BlockArrow,
    /// The belt speed the contacts were evaluated with, m/s.
    pub belt_speed: f64,
}

/// Adds one segment's `m J^T J + I r^T r` to a leg block (`r`: the segment angle's row). Only the
/// lower triangle is computed and then mirrored: the block is symmetric, and each element is the same
/// product either way, so this is the full product's result bit for bit at about half the work.
#[inline]
// Index loops read as the linear algebra they are.
#[allow(clippy::needless_range_loop)]
fn add_body_mass(l: &mut nalgebra::Matrix4<f64>, jac: &nalgebra::Matrix2x4<f64>, m: f64, row: &[f64; 4], inertia: f64) {
    for j in 0..4 {
        for i in j..4 {
            let e = (jac[(0, i)] * jac[(0, j)] + jac[(1, i)] * jac[(1, j)]) * m + row[i] * row[j] * inertia;
            l[(i, j)] += e;
            if i != j {
                l[(j, i)] += e;
            }
        }
    }
}

/// Evaluates kinematics, mass matrix and state-dependent forces.
pub fn evaluate(model: &Model, state: &State, belt_speed: f64) -> Evaluated {
    let mut out = Evaluated::default();
    evaluate_into(model, state, belt_speed, &mut out);
    out
}

/// [`evaluate`] into an existing buffer (the hot path: no copies of the result).
pub fn evaluate_into(model: &Model, state: &State, belt_speed: f64, out: &mut Evaluated) {
    let Evaluated {
        legs,
        passive: passives,
        contacts,
        mass,
        explicit_force: force,
        linearised_force,
        damping,
        belt_speed: belt,
    } = out;
    *belt = belt_speed;
    let q = &state.q;
    let v = &state.v;
    let hip_pos = V2::new(q[X], q[Z]);
    let hip_vel = V2::new(v[X], v[Z]);
    *mass = BlockArrow::zeros();
    *force = VecN::zeros();
    *linearised_force = VecN::zeros();
    *damping = BlockArrow::zeros();
    *contacts = [[ContactForce::default(); 3]; 2];
    let g = V2::new(0.0, -model.gravity);
    let seg = &model.seg;

    mass.c[(0, 0)] += model.mass_x;
    mass.c[(1, 1)] += model.mass_z;
    force[Z] -= model.trunk_mass * model.gravity;
    linearised_force[X] -= model.boom_friction[0] * v[X];
    linearised_force[Z] -= model.boom_friction[1] * v[Z];
    damping.c[(0, 0)] -= model.boom_friction[0];
    damping.c[(1, 1)] -= model.boom_friction[1];

    for side in Side::BOTH {
        let s = side.index();
        let o = 2 + 4 * s;
        let (ql, vl) = (state.leg_angles(side), state.leg_rates(side));
        kinematics::leg_into(model, hip_pos, hip_vel, ql, vl, &mut legs[s]);
        let kin = &legs[s];
        let bodies = [
            (&kin.thigh_com, seg.thigh_mass, seg.thigh_inertia),
            (&kin.shank_com, seg.shank_mass, seg.shank_inertia),
            (&kin.foot_com, seg.foot_mass, seg.foot_inertia),
            (&kin.toe_com, seg.toe_mass, seg.toe_inertia),
        ];
        for (b, (site, m, inertia)) in bodies.into_iter().enumerate() {
            add_body_mass(&mut mass.l[s], &site.jac, m, &SEGMENT_ANGLE_ROWS[b], inertia);
            mass.b[s] += site.jac * m;
            mass.c[(0, 0)] += m;
            mass.c[(1, 1)] += m;
            let fb = (g - site.bias) * m;
            force[X] += fb.x;
            force[Z] += fb.y;
            let fl = site.jac.transpose() * fb;
            for i in 0..4 {
                force[o + i] += fl[i];
            }
        }
        mass.l[s][(0, 0)] += model.motor.armature;
        mass.l[s][(1, 1)] += model.motor.armature;

        passives[s] = passive::leg(model, ql, vl);
        let pas = &passives[s];
        let tau = pas.smooth();
        for i in 0..4 {
            linearised_force[o + i] += tau[i];
        }
        damping.l[s] += pas.damping;

        for (c, site) in kin.contacts().into_iter().enumerate() {
            contacts[s][c] = contact::point(model, site, belt_speed);
        }
    }
}

/// Kinetic energy `1/2 q'^T M q'`, J.
pub fn kinetic_energy(eval: &Evaluated, v: &VecN) -> f64 {
    0.5 * v.dot(&eval.mass.mul(v))
}

/// Gravitational potential energy of trunk and segments relative to z = 0, J.
pub fn potential_energy(model: &Model, eval: &Evaluated, state: &State) -> f64 {
    let seg = &model.seg;
    let mut e = model.trunk_mass * model.gravity * state.q[Z];
    for leg in &eval.legs {
        e += model.gravity
            * (seg.thigh_mass * leg.thigh_com.pos.y
                + seg.shank_mass * leg.shank_com.pos.y
                + seg.foot_mass * leg.foot_com.pos.y
                + seg.toe_mass * leg.toe_com.pos.y);
    }
    e
}
