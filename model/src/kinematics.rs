//! Positions, velocities and Jacobians of the points of one leg (stage 1 of a step).
//!
//! Every point of a leg is the hip position plus one vector per segment, each fixed in its segment's
//! frame: `p = H + c_thigh + c_shank + c_foot + c_toe`. Rotating segment k by its absolute angle `a_k`
//! moves `c_k` by `perp(c_k) da_k`, so the Jacobian and the velocity-product acceleration
//! (`-sum c_k da_k^2`, planar) follow from the same vectors with no further trigonometry.

use nalgebra::{Matrix2x4, Vector2, Vector4};

use crate::conventions::segment_angles;
use crate::model::Model;

pub type V2 = Vector2<f64>;

/// A point of a leg: position, velocity, Jacobian w.r.t. (hip, knee, ankle, toe) — the trunk's x and z
/// columns are the identity — and the acceleration bias `J' q'`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Site {
    pub pos: V2,
    pub vel: V2,
    pub jac: Matrix2x4<f64>,
    pub bias: V2,
}

/// One leg's kinematics at the current state.
#[derive(Debug, Clone, Copy, Default)]
pub struct LegKinematics {
    pub thigh_com: Site,
    pub shank_com: Site,
    pub foot_com: Site,
    pub toe_com: Site,
    pub heel: Site,
    pub toe_joint: Site,
    pub toe_tip: Site,
    /// Absolute segment angular velocities (thigh, shank, foot, toe), rad/s.
    pub segment_rates: [f64; 4],
}

impl LegKinematics {
    /// The contact points in the order heel, toe joint, toe tip.
    pub fn contacts(&self) -> [&Site; 3] {
        [&self.heel, &self.toe_joint, &self.toe_tip]
    }
}

#[inline]
fn dir(a: f64) -> V2 {
    let (s, c) = a.sin_cos();
    V2::new(s, -c)
}

#[inline]
fn perp(v: V2) -> V2 {
    V2::new(-v.y, v.x)
}

/// Kinematics of one leg with hip at `hip_pos` moving at `hip_vel`; `q`, `v` are (hip, knee, ankle,
/// toe), written into `out` (the physics step's hot path: no copy of the result).
pub fn leg_into(model: &Model, hip_pos: V2, hip_vel: V2, q: [f64; 4], v: [f64; 4], out: &mut LegKinematics) {
    let seg = &model.seg;
    let a = segment_angles(model.pitch, q);
    let rates = [v[0], v[0] - v[1], v[0] - v[1] + v[2], v[0] - v[1] + v[2] + v[3]];
    let u_thigh = dir(a[0]);
    let u_shank = dir(a[1]);
    let fwd = dir(a[2]);
    let up = perp(fwd);
    let u_toe = dir(a[3]);
    let thigh = u_thigh * seg.thigh_length;
    let shank = u_shank * seg.shank_length;
    let in_foot = |p: [f64; 2]| fwd * p[0] + up * p[1];
    let ball = in_foot(seg.toe_joint);
    let qv = Vector4::from(v);
    let site = |c: [V2; 4]| {
        let p = [perp(c[0]), perp(c[1]), perp(c[2]), perp(c[3])];
        let jac = Matrix2x4::from_columns(&[p[0] + p[1] + p[2] + p[3], -(p[1] + p[2] + p[3]), p[2] + p[3], p[3]]);
        let bias = -(c[0] * (rates[0] * rates[0])
            + c[1] * (rates[1] * rates[1])
            + c[2] * (rates[2] * rates[2])
            + c[3] * (rates[3] * rates[3]));
        Site { pos: hip_pos + c[0] + c[1] + c[2] + c[3], vel: hip_vel + jac * qv, jac, bias }
    };
    let zero = V2::zeros();
    out.thigh_com = site([thigh * seg.thigh_com_fraction, zero, zero, zero]);
    out.shank_com = site([thigh, shank * seg.shank_com_fraction, zero, zero]);
    out.foot_com = site([thigh, shank, in_foot(seg.foot_com), zero]);
    out.toe_com = site([thigh, shank, ball, u_toe * (seg.toe_length / 2.0)]);
    out.heel = site([thigh, shank, in_foot(seg.heel), zero]);
    out.toe_joint = site([thigh, shank, ball, zero]);
    out.toe_tip = site([thigh, shank, ball, u_toe * seg.toe_length]);
    out.segment_rates = rates;
}

/// Positions of the joints and foot points of one leg, for drawing and outputs:
/// hip, knee, ankle, heel, toe joint, toe tip.
pub fn leg_points(model: &Model, hip_pos: V2, q: [f64; 4]) -> [V2; 6] {
    let seg = &model.seg;
    let a = segment_angles(model.pitch, q);
    let knee = hip_pos + dir(a[0]) * seg.thigh_length;
    let ankle = knee + dir(a[1]) * seg.shank_length;
    let fwd = dir(a[2]);
    let up = perp(fwd);
    let heel = ankle + fwd * seg.heel[0] + up * seg.heel[1];
    let ball = ankle + fwd * seg.toe_joint[0] + up * seg.toe_joint[1];
    let tip = ball + dir(a[3]) * seg.toe_length;
    [hip_pos, knee, ankle, heel, ball, tip]
}
