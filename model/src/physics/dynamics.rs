//! Assembly of the equations of motion at one state (stage 5): `M(q) q'' = f(q, q') + tau_motor`,
//! with the stiffness `K = df/dq` of the springs (per leg, `passive`) for the implicit integrator; the
//! friction's `df/dq'` is the constant [`Model::viscous_friction`].
//!
//! The mass matrix and forces are the closed form of a planar chain (docs/model.md#equations-of-motion).
//! Over a leg's absolute segment angles `a_k` (thigh, shank, foot, toe), with segment k's vector `e_k`
//! to the next segment and its carried mass moment `D_k` ([`crate::physics::static_model::Chain`]):
//! - mass: `A_kk = sum_b m_b |c_bk|^2 + I_k` (constant), `A_kl = e_k . D_l` for `k < l`;
//!   trunk-leg coupling `perp(D_k)`; trunk `m_total` on x and z;
//! - gravity: `-g D_k.x` on `a_k`, `m g` on the trunk;
//! - velocity products: `sum_l a_l'^2 (e_k x D_l)` on `a_k` (antisymmetric in k, l), `sum_l a_l'^2 D_l`
//!   on the trunk.
//!
//! The joint coordinates follow by `M_joint = T^T A T`, `f_joint = T^T f_abs` with the constant
//! `a = T q` ([`kinematics::joint_columns`]); the hip and knee add the motors' reflected rotor
//! inertia. `f` is kept in the parts the integrator treats differently: the explicit force (gravity
//! and velocity products), the linearised force (springs, joint and boom friction), and the one-sided
//! ground contacts and joint stops, which the integrator evaluates at the end of its step from the
//! contact points' kinematics here (the contact forces at this state are kept for outputs). Motor
//! torques are added by the integrator because they depend on the inputs, not on the state alone.

use nalgebra::{Matrix2x4, Matrix4, Vector4};

use crate::conventions::{NQ, Side, VecN, X, Z};
use crate::physics::block_arrow::BlockArrow;
use crate::physics::contact::{self, ContactForce};
use crate::physics::kinematics::{self, LegKinematics, V2, joint_columns, perp};
use crate::physics::passive::{self, PassiveLeg};
use crate::physics::state::State;
use crate::physics::static_model::Model;

/// Everything that depends on the state alone, evaluated once per step and reused for outputs.
#[derive(Debug, Clone, Default)]
pub struct Evaluated {
    pub legs: [LegKinematics; 2],
    /// Per leg: the carried mass moments `D_k` of the thigh, shank, foot and toe, kg m.
    pub moments: [[V2; 4]; 2],
    pub passive: [PassiveLeg; 2],
    /// Per leg: heel, toe joint, toe tip.
    pub contacts: [[ContactForce; 3]; 2],
    pub mass: BlockArrow,
    /// Gravity and velocity products.
    pub explicit_force: VecN,
    /// Springs, joint and boom friction (what the legs' `passive[s].stiffness` and the model's
    /// `viscous_friction` linearise).
    pub linearised_force: VecN,
    /// The belt speed the contacts were evaluated with, m/s.
    pub belt_speed: f64,
}

#[inline(always)]
fn cross(a: V2, b: V2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Evaluates kinematics, mass matrix and state-dependent forces.
pub fn evaluate(model: &Model, state: &State, belt_speed: f64) -> Evaluated {
    let mut out = Evaluated::default();
    evaluate_into(model, state, belt_speed, &mut out);
    out
}

/// [`evaluate`] into an existing buffer (the hot path: no copies of the result).
#[inline(always)]
pub fn evaluate_into(model: &Model, state: &State, belt_speed: f64, out: &mut Evaluated) {
    let q = &state.q;
    let v = &state.v;
    let hip_pos = V2::new(q[X], q[Z]);
    let hip_vel = V2::new(v[X], v[Z]);
    let (chain, gravity) = (&model.chain, model.gravity);
    out.belt_speed = belt_speed;
    let legs_mass = 2.0 * chain.leg_mass;
    out.mass.c = nalgebra::Matrix2::new(model.mass_x + legs_mass, 0.0, 0.0, model.mass_z + legs_mass);
    let mut trunk_force = V2::new(0.0, -(model.trunk_mass + legs_mass) * gravity);
    for i in 0..NQ {
        out.linearised_force[i] = -model.viscous_friction[i] * v[i];
    }

    for side in Side::BOTH {
        let s = side.index();
        let o = 2 + 4 * s;
        let (ql, vl) = (state.leg_angles(side), state.leg_rates(side));
        let kin = &mut out.legs[s];
        kinematics::leg_into(model, hip_pos, hip_vel, ql, vl, kin);
        let u = kin.dirs;
        let d =
            [u[0] * chain.moment[0], u[1] * chain.moment[1], kin.in_foot(chain.foot_moment), u[3] * chain.moment[3]];
        let e = kin.segments;
        let w2 = kin.segment_rates.map(|w| w * w);

        // Mass over the absolute angles, then over the joints: T^T A T, one transform per side.
        let i = &chain.inertia;
        let (m01, m02, m03) = (e[0].dot(&d[1]), e[0].dot(&d[2]), e[0].dot(&d[3]));
        let (m12, m13, m23) = (e[1].dot(&d[2]), e[1].dot(&d[3]), e[2].dot(&d[3]));
        let abs = [
            Vector4::new(i[0], m01, m02, m03),
            Vector4::new(m01, i[1], m12, m13),
            Vector4::new(m02, m12, i[2], m23),
            Vector4::new(m03, m13, m23, i[3]),
        ];
        let half = Matrix4::from_columns(&joint_columns(abs)).transpose();
        let mut leg = Matrix4::from_columns(&joint_columns([0, 1, 2, 3].map(|k| half.column(k).into_owned())));
        leg[(0, 0)] += model.motor.armature;
        leg[(1, 1)] += model.motor.armature;
        out.mass.l[s] = leg;
        out.mass.b[s] = Matrix2x4::from_columns(&joint_columns(d.map(perp)));

        // Gravity and velocity products.
        let (x01, x02, x03) = (cross(e[0], d[1]), cross(e[0], d[2]), cross(e[0], d[3]));
        let (x12, x13, x23) = (cross(e[1], d[2]), cross(e[1], d[3]), cross(e[2], d[3]));
        let f_abs = [
            -gravity * d[0].x + w2[1] * x01 + w2[2] * x02 + w2[3] * x03,
            -gravity * d[1].x - w2[0] * x01 + w2[2] * x12 + w2[3] * x13,
            -gravity * d[2].x - w2[0] * x02 - w2[1] * x12 + w2[3] * x23,
            -gravity * d[3].x - w2[0] * x03 - w2[1] * x13 - w2[2] * x23,
        ];
        let f_leg = joint_columns(f_abs);
        trunk_force += d[0] * w2[0] + d[1] * w2[1] + d[2] * w2[2] + d[3] * w2[3];
        out.moments[s] = d;

        let pas = &mut out.passive[s];
        passive::leg_into(model, ql, pas);
        for (k, (f, t)) in f_leg.iter().zip(&pas.tau_springs).enumerate() {
            out.explicit_force[o + k] = *f;
            out.linearised_force[o + k] += t;
        }
        let kin = &out.legs[s];
        for (c, site) in kin.contacts().into_iter().enumerate() {
            out.contacts[s][c] = contact::point(model, site, belt_speed);
        }
        // A rocker sole's point stands for its toe joint too (see `integrator::acting`).
        if model.seg.is_rocker() {
            out.contacts[s][1] = ContactForce::default();
        }
    }
    out.explicit_force[X] = trunk_force.x;
    out.explicit_force[Z] = trunk_force.y;
}

/// Kinetic energy `1/2 q'^T M q'`, J.
#[inline(always)]
pub fn kinetic_energy(eval: &Evaluated, v: &VecN) -> f64 {
    0.5 * v.dot(&eval.mass.mul(v))
}

/// Gravitational potential energy of trunk and segments relative to z = 0, J: each leg's is
/// `g (m_leg z_hip + sum_k D_k.z)`.
#[inline(always)]
pub fn potential_energy(model: &Model, eval: &Evaluated, state: &State) -> f64 {
    let mut e = model.trunk_mass * model.gravity * state.q[Z];
    for d in &eval.moments {
        e += model.gravity * (model.chain.leg_mass * state.q[Z] + d[0].y + d[1].y + d[2].y + d[3].y);
    }
    e
}

#[cfg(test)]
mod tests {
    //! The closed form against the equations of motion derived body by body (numerically).
    use super::*;
    use crate::conventions::segment_angles;
    use nalgebra::SMatrix;

    fn model() -> Model {
        Model::from_config(&crate::presets::preset("gas-sol").unwrap())
    }

    /// A state with every coordinate and rate away from zero.
    fn state() -> State {
        let mut s = State::zeros();
        for i in 0..NQ {
            s.q[i] = 0.3 * ((i as f64) * 1.7).sin() + if i == Z { 0.5 } else { 0.0 };
            s.v[i] = 2.0 * ((i as f64) * 0.9 + 0.4).cos();
        }
        s
    }

    /// Each body's centre of mass, mass, inertia and absolute angle's row over q, from the
    /// segments directly (not from `Chain`).
    fn bodies(model: &Model, q: &VecN) -> Vec<(V2, f64, f64, [f64; NQ])> {
        let seg = &model.seg;
        let dir = |a: f64| V2::new(a.sin(), -a.cos());
        let mut out = vec![];
        for s in 0..2 {
            let o = 2 + 4 * s;
            let a = segment_angles(model.pitch, [q[o], q[o + 1], q[o + 2], q[o + 3]]);
            let hip = V2::new(q[X], q[Z]);
            let knee = hip + dir(a[0]) * seg.thigh_length;
            let ankle = knee + dir(a[1]) * seg.shank_length;
            let (fwd, up) = (dir(a[2]), perp(dir(a[2])));
            let foot = |p: [f64; 2]| ankle + fwd * p[0] + up * p[1];
            let coms = [
                hip + dir(a[0]) * (seg.thigh_com_fraction * seg.thigh_length),
                knee + dir(a[1]) * (seg.shank_com_fraction * seg.shank_length),
                foot(seg.foot_com),
                foot(seg.toe_joint) + dir(a[3]) * (seg.toe_length / 2.0),
            ];
            let masses = [seg.thigh_mass, seg.shank_mass, seg.foot_mass, seg.toe_mass];
            let inertias = [seg.thigh_inertia, seg.shank_inertia, seg.foot_inertia, seg.toe_inertia];
            for b in 0..4 {
                let mut row = [0.0; NQ];
                row[o..o + 4].copy_from_slice(&crate::conventions::SEGMENT_ANGLE_ROWS[b]);
                out.push((coms[b], masses[b], inertias[b], row));
            }
        }
        out
    }

    fn reference_mass(model: &Model, q: &VecN) -> SMatrix<f64, NQ, NQ> {
        let eps = 1e-6;
        let mut m = SMatrix::<f64, NQ, NQ>::zeros();
        m[(0, 0)] = model.mass_x;
        m[(1, 1)] = model.mass_z;
        for o in [2, 6] {
            m[(o, o)] += model.motor.armature;
            m[(o + 1, o + 1)] += model.motor.armature;
        }
        let at = bodies(model, q);
        for (b, (_, mass, inertia, row)) in at.iter().enumerate() {
            let mut jac = SMatrix::<f64, 2, NQ>::zeros();
            for i in 0..NQ {
                let (mut qp, mut qm) = (*q, *q);
                qp[i] += eps;
                qm[i] -= eps;
                let d = (bodies(model, &qp)[b].0 - bodies(model, &qm)[b].0) / (2.0 * eps);
                jac[(0, i)] = d.x;
                jac[(1, i)] = d.y;
            }
            let r = SMatrix::<f64, 1, NQ>::from_row_slice(row);
            m += jac.transpose() * jac * *mass + r.transpose() * r * *inertia;
        }
        m
    }

    #[test]
    fn mass_matrix_equals_the_sum_over_bodies() {
        let (model, st) = (model(), state());
        let got = evaluate(&model, &st, 0.0).mass.to_dense();
        let want = reference_mass(&model, &st.q);
        let err = (got - want).abs().max() / want.abs().max();
        assert!(err < 1e-8, "mass matrix off by {err:e} of its largest entry\n{got}\n{want}");
    }

    #[test]
    fn explicit_force_is_gravity_and_the_velocity_products_of_the_lagrangian() {
        let (model, st) = (model(), state());
        let eps = 1e-6;
        let eval = evaluate(&model, &st, 0.0);
        let mass_at = |q: VecN| evaluate(&model, &State { q, ..st.clone() }, 0.0).mass.to_dense();
        let potential = |q: VecN| {
            let bodies: f64 = bodies(&model, &q).iter().map(|(p, m, _, _)| m * p.y).sum();
            model.gravity * (bodies + model.trunk_mass * q[Z])
        };
        let v = st.v;
        let m_dot_v = (mass_at(st.q + v * eps) - mass_at(st.q - v * eps)) / (2.0 * eps) * v;
        let mut want = VecN::zeros();
        for i in 0..NQ {
            let (mut qp, mut qm) = (st.q, st.q);
            qp[i] += eps;
            qm[i] -= eps;
            let dv_dq = (potential(qp) - potential(qm)) / (2.0 * eps);
            let dt_dq = 0.5 * (v.dot(&(mass_at(qp) * v)) - v.dot(&(mass_at(qm) * v))) / (2.0 * eps);
            want[i] = -dv_dq - m_dot_v[i] + dt_dq;
        }
        let err = (eval.explicit_force - want).abs().max() / want.abs().max();
        assert!(err < 1e-6, "explicit force off by {err:e}\n{}\n{want}", eval.explicit_force);
        let pe = potential_energy(&model, &eval, &st);
        assert!((pe - potential(st.q)).abs() < 1e-12 * pe.abs(), "potential energy {pe} vs {}", potential(st.q));
    }
}
