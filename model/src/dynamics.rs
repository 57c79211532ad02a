//! Assembly of the equations of motion at one state (stage 5): `M(q) q'' = f(q, q') + tau_motor`,
//! with the derivatives `K = df/dq`, `D = df/dq'` of the stiff terms for the implicit integrator.
//!
//! `M = sum_b m_b J_b^T J_b + I_b s_b^T s_b` over the eight leg segments (plus the trunk and boom in x, z
//! and the motors' reflected rotor inertia on hip and knee), `f` = gravity minus velocity-product terms
//! (`-sum_b m_b J_b^T (J_b' q')`) plus passive and contact forces. Motor torques are added by the
//! integrator because they depend on the inputs, not on the state alone.

use nalgebra::{SMatrix, SVector};

use crate::contact::{self, ContactForce};
use crate::conventions::{NQ, SEGMENT_ANGLE_ROWS, Side, X, Z};
use crate::kinematics::{self, LegKinematics, Site, V2};
use crate::model::Model;
use crate::passive::{self, PassiveLeg};
use crate::state::State;

pub type MatN = SMatrix<f64, NQ, NQ>;
pub type VecN = SVector<f64, NQ>;

/// Everything that depends on the state alone, evaluated once per step and reused for outputs.
#[derive(Debug, Clone)]
pub struct Evaluated {
    pub legs: [LegKinematics; 2],
    pub passive: [PassiveLeg; 2],
    /// Per leg: heel, toe joint, toe tip.
    pub contacts: [[ContactForce; 3]; 2],
    pub mass: MatN,
    pub force: VecN,
    pub stiffness: MatN,
    pub damping: MatN,
}

#[inline]
fn leg_cols(side: Side) -> [usize; 6] {
    let o = 2 + 4 * side.index();
    [X, Z, o, o + 1, o + 2, o + 3]
}

/// Row `row` of a site's full Jacobian over (x, z, hip, knee, ankle, toe).
#[inline]
fn full_row(site: &Site, row: usize) -> [f64; 6] {
    let j = &site.jac;
    [if row == 0 { 1.0 } else { 0.0 }, if row == 1 { 1.0 } else { 0.0 }, j[(row, 0)], j[(row, 1)], j[(row, 2)], j[(row, 3)]]
}

#[inline]
fn rank_one(mat: &mut MatN, cols: &[usize; 6], r: &[f64; 6], scale: f64) {
    for a in 0..6 {
        let sa = scale * r[a];
        if sa == 0.0 {
            continue;
        }
        for b in 0..6 {
            mat[(cols[a], cols[b])] += sa * r[b];
        }
    }
}

/// Evaluates kinematics, mass matrix and state-dependent forces.
pub fn evaluate(model: &Model, state: &State, belt_speed: f64) -> Evaluated {
    let q = &state.q;
    let v = &state.v;
    let hip_pos = V2::new(q[X], q[Z]);
    let hip_vel = V2::new(v[X], v[Z]);
    let mut mass = MatN::zeros();
    let mut force = VecN::zeros();
    let mut stiffness = MatN::zeros();
    let mut damping = MatN::zeros();
    let g = V2::new(0.0, -model.gravity);
    let seg = &model.seg;

    mass[(X, X)] += model.mass_x;
    mass[(Z, Z)] += model.mass_z;
    force[Z] -= model.trunk_mass * model.gravity;
    force[X] -= model.boom_friction[0] * v[X];
    force[Z] -= model.boom_friction[1] * v[Z];
    damping[(X, X)] -= model.boom_friction[0];
    damping[(Z, Z)] -= model.boom_friction[1];

    let mut legs = [None, None];
    let mut passives = [None, None];
    let mut contacts = [[ContactForce::default(); 3]; 2];
    for side in Side::BOTH {
        let s = side.index();
        let o = 2 + 4 * s;
        let ql = [q[o], q[o + 1], q[o + 2], q[o + 3]];
        let vl = [v[o], v[o + 1], v[o + 2], v[o + 3]];
        let kin = kinematics::leg(model, hip_pos, hip_vel, ql, vl);
        let bodies = [
            (&kin.thigh_com, seg.thigh_mass, seg.thigh_inertia),
            (&kin.shank_com, seg.shank_mass, seg.shank_inertia),
            (&kin.foot_com, seg.foot_mass, seg.foot_inertia),
            (&kin.toe_com, seg.toe_mass, seg.toe_inertia),
        ];
        for (b, (site, m, inertia)) in bodies.into_iter().enumerate() {
            let jt_j = site.jac.transpose() * site.jac;
            let row = &SEGMENT_ANGLE_ROWS[b];
            for i in 0..4 {
                for j in 0..4 {
                    mass[(o + i, o + j)] += m * jt_j[(i, j)] + inertia * row[i] * row[j];
                }
                mass[(X, o + i)] += m * site.jac[(0, i)];
                mass[(Z, o + i)] += m * site.jac[(1, i)];
            }
            mass[(X, X)] += m;
            mass[(Z, Z)] += m;
            let fb = (g - site.bias) * m;
            force[X] += fb.x;
            force[Z] += fb.y;
            let fl = site.jac.transpose() * fb;
            for i in 0..4 {
                force[o + i] += fl[i];
            }
        }
        for i in 0..4 {
            mass[(o + i, X)] = mass[(X, o + i)];
            mass[(o + i, Z)] = mass[(Z, o + i)];
        }
        mass[(o, o)] += model.motor.armature;
        mass[(o + 1, o + 1)] += model.motor.armature;

        let pas = passive::leg(model, ql, vl);
        let tau = pas.total();
        for i in 0..4 {
            force[o + i] += tau[i];
            for j in 0..4 {
                stiffness[(o + i, o + j)] += pas.stiffness[(i, j)];
                damping[(o + i, o + j)] += pas.damping[(i, j)];
            }
        }

        let cols = leg_cols(side);
        for (c, site) in kin.contacts().into_iter().enumerate() {
            let cf = contact::point(model, site, belt_speed);
            if cf.force.y == 0.0 {
                continue;
            }
            force[X] += cf.force.x;
            force[Z] += cf.force.y;
            let fl = site.jac.transpose() * cf.force;
            for i in 0..4 {
                force[o + i] += fl[i];
            }
            let rt = full_row(site, 0);
            let rn = full_row(site, 1);
            rank_one(&mut stiffness, &cols, &rn, cf.dfn_dz);
            rank_one(&mut damping, &cols, &rn, cf.dfn_dvz);
            rank_one(&mut damping, &cols, &rt, cf.dft_dvx);
            contacts[s][c] = cf;
        }
        legs[s] = Some(kin);
        passives[s] = Some(pas);
    }
    let [Some(l0), Some(l1)] = legs else { unreachable!("both legs evaluated") };
    let [Some(p0), Some(p1)] = passives else { unreachable!("both legs evaluated") };
    Evaluated { legs: [l0, l1], passive: [p0, p1], contacts, mass, force, stiffness, damping }
}

/// Kinetic energy `1/2 q'^T M q'`, J.
pub fn kinetic_energy(eval: &Evaluated, v: &VecN) -> f64 {
    0.5 * v.dot(&(eval.mass * v))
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
