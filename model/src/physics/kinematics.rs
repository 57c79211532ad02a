//! Geometry of one leg (stage 1 of a step): the segments' directions and the contact points'
//! positions, velocities and Jacobians.
//!
//! Every point of a leg is the hip position plus one vector per segment, each fixed in its segment's
//! frame: `p = H + c_thigh + c_shank + c_foot + c_toe`. Rotating segment k by its absolute angle `a_k`
//! moves `c_k` by `perp(c_k) da_k`, so a point's Jacobian over the absolute angles has the columns
//! `perp(c_k)`, and over the joint angles (`a = P S q`, see [`crate::conventions`]) the suffix sums of
//! those columns, the knee's with its sign flipped ([`joint_columns`]).

use nalgebra::{Matrix2x4, Vector2};

use crate::conventions::segment_angles;
use crate::physics::static_model::{Model, Segments};

pub type V2 = Vector2<f64>;

/// A contact point of a leg: position, velocity and Jacobian w.r.t. (hip, knee, ankle, toe) — the
/// trunk's x and z columns are the identity.
#[derive(Debug, Clone, Copy, Default)]
pub struct Site {
    pub pos: V2,
    pub vel: V2,
    pub jac: Matrix2x4<f64>,
}

/// One leg's geometry at the current state.
#[derive(Debug, Clone, Copy, Default)]
pub struct LegKinematics {
    /// Unit directions of the thigh, shank, foot (forward along the sole) and toe: `(sin a, -cos a)`.
    pub dirs: [V2; 4],
    /// The chain's vectors: hip to knee, knee to ankle, ankle to toe joint, m.
    pub segments: [V2; 3],
    /// Absolute segment angular velocities (thigh, shank, foot, toe), rad/s.
    pub segment_rates: [f64; 4],
    pub heel: Site,
    pub toe_joint: Site,
    pub toe_tip: Site,
}

impl LegKinematics {
    /// The contact points in the order heel, toe joint, toe tip.
    pub fn contacts(&self) -> [&Site; 3] {
        [&self.heel, &self.toe_joint, &self.toe_tip]
    }

    /// A point given in the foot's frame (forward, up) from the ankle, as a world vector.
    #[inline]
    pub fn in_foot(&self, p: [f64; 2]) -> V2 {
        in_foot(self.dirs[2], p)
    }
}

/// The unit direction of an absolute angle.
#[inline]
fn dir(a: f64) -> V2 {
    let (s, c) = crate::trig::sin_cos(a);
    V2::new(s, -c)
}

/// Absolute segment angular velocities (thigh, shank, foot, toe) from the joint rates `v` (hip,
/// knee, ankle, toe): the rates of [`segment_angles`]' sums, the knee's sign flipped.
#[inline]
fn segment_rates(v: [f64; 4]) -> [f64; 4] {
    [v[0], v[0] - v[1], v[0] - v[1] + v[2], v[0] - v[1] + v[2] + v[3]]
}

/// The vector turned a quarter to the left.
#[inline]
pub fn perp(v: V2) -> V2 {
    V2::new(-v.y, v.x)
}

#[inline]
fn in_foot(fwd: V2, p: [f64; 2]) -> V2 {
    fwd * p[0] + perp(fwd) * p[1]
}

/// Joint-angle columns (hip, knee, ankle, toe) from absolute-angle columns (thigh, shank, foot, toe):
/// `col_j = s_j sum_{k >= j} abs_k` with `s = (1, -1, 1, 1)`.
#[inline]
pub fn joint_columns<T>(abs: [T; 4]) -> [T; 4]
where
    T: Copy + std::ops::Add<Output = T> + std::ops::Neg<Output = T>,
{
    let toe = abs[3];
    let ankle = abs[2] + toe;
    let knee = abs[1] + ankle;
    [abs[0] + knee, -knee, ankle, toe]
}

/// A contact point whose chain vectors are `c` (per segment) and their left turns `p`.
#[inline]
fn site(base: V2, base_vel: V2, c: [V2; 4], p: [V2; 4], w: [f64; 4]) -> Site {
    let cols = joint_columns(p);
    Site {
        pos: base + c[0] + c[1] + c[2] + c[3],
        vel: base_vel + p[0] * w[0] + p[1] * w[1] + p[2] * w[2] + p[3] * w[3],
        jac: Matrix2x4::from_columns(&cols),
    }
}

/// Geometry of one leg with hip at `hip_pos` moving at `hip_vel`; `q`, `v` are (hip, knee, ankle,
/// toe), written into `out` (the physics step's hot path: no copy of the result).
#[inline(always)]
pub fn leg_into(model: &Model, hip_pos: V2, hip_vel: V2, q: [f64; 4], v: [f64; 4], out: &mut LegKinematics) {
    let seg = &model.seg;
    let a = segment_angles(model.pitch, q);
    let w = segment_rates(v);
    let dirs = [dir(a[0]), dir(a[1]), dir(a[2]), dir(a[3])];
    let thigh = dirs[0] * seg.thigh_length;
    let shank = dirs[1] * seg.shank_length;
    let heel = if seg.is_rocker() { sole_point(seg, dirs[2]) } else { in_foot(dirs[2], seg.heel) };
    let ball = in_foot(dirs[2], seg.toe_joint);
    let toe = dirs[3] * seg.toe_length;
    let zero = V2::zeros();
    let (pt, ps, pb) = (perp(thigh), perp(shank), perp(ball));
    out.heel = site(hip_pos, hip_vel, [thigh, shank, heel, zero], [pt, ps, perp(heel), zero], w);
    out.toe_joint = site(hip_pos, hip_vel, [thigh, shank, ball, zero], [pt, ps, pb, zero], w);
    out.toe_tip = site(hip_pos, hip_vel, [thigh, shank, ball, toe], [pt, ps, pb, perp(toe)], w);
    out.dirs = dirs;
    out.segments = [thigh, shank, ball];
    out.segment_rates = w;
}

/// The rocker sole's lowest point from the ankle (a world vector), for a foot pointing `fwd`: the
/// point of the arc whose normal points down, or the heel or the toe joint, its ends, when the foot
/// is pitched past them. Its contact stands for the whole arc, the toe joint's included.
#[inline]
fn sole_point(seg: &Segments, fwd: V2) -> V2 {
    // World-down in the foot's frame (forward, up).
    let (down_x, down_y) = (-fwd.y, -fwd.x);
    if down_y < 0.0 && down_x.abs() <= seg.sole_half_arc_sine {
        in_foot(fwd, seg.sole_centre) + V2::new(0.0, -seg.sole_radius)
    } else if down_x > 0.0 {
        in_foot(fwd, seg.toe_joint)
    } else {
        in_foot(fwd, seg.heel)
    }
}

/// Positions of the joints and foot points of one leg, for drawing and outputs:
/// hip, knee, ankle, heel, toe joint, toe tip.
pub fn leg_points(model: &Model, hip_pos: V2, q: [f64; 4]) -> [V2; 6] {
    let seg = &model.seg;
    let a = segment_angles(model.pitch, q);
    let knee = hip_pos + dir(a[0]) * seg.thigh_length;
    let ankle = knee + dir(a[1]) * seg.shank_length;
    let fwd = dir(a[2]);
    let heel = ankle + in_foot(fwd, seg.heel);
    let ball = ankle + in_foot(fwd, seg.toe_joint);
    let tip = ball + dir(a[3]) * seg.toe_length;
    [hip_pos, knee, ankle, heel, ball, tip]
}

/// One leg's linear momentum, kg m/s, its hip moving at `hip_vel`, with joint angles `q` and rates
/// `v` (hip, knee, ankle, toe): `m_leg H' + sum_k perp(D_k) w_k`, the chain's moments `D_k` (see
/// [`crate::physics::static_model::Chain`]) turned with their segments' absolute rates `w_k`.
pub fn leg_momentum(model: &Model, hip_vel: V2, q: [f64; 4], v: [f64; 4]) -> V2 {
    let chain = &model.chain;
    let a = segment_angles(model.pitch, q);
    let w = segment_rates(v);
    let moments = [
        dir(a[0]) * chain.moment[0],
        dir(a[1]) * chain.moment[1],
        in_foot(dir(a[2]), chain.foot_moment),
        dir(a[3]) * chain.moment[3],
    ];
    let turning: V2 = (0..4).map(|k| perp(moments[k]) * w[k]).sum();
    hip_vel * chain.leg_mass + turning
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    /// The leg's mass centre times its mass, from the drawn points and each segment's own mass.
    fn leg_mass_moment(model: &Model, hip: V2, q: [f64; 4]) -> V2 {
        let s = &model.seg;
        let [hip, knee, ankle, _, ball, tip] = leg_points(model, hip, q);
        let fwd = dir(segment_angles(model.pitch, q)[2]);
        let thigh = hip + (knee - hip) * s.thigh_com_fraction;
        let shank = knee + (ankle - knee) * s.shank_com_fraction;
        let foot = ankle + in_foot(fwd, s.foot_com);
        let toe = (ball + tip) / 2.0;
        thigh * s.thigh_mass + shank * s.shank_mass + foot * s.foot_mass + toe * s.toe_mass
    }

    #[test]
    fn the_legs_momentum_is_the_rate_of_its_mass_moment() {
        let model = Model::from_config(&presets::preset("gas-sol").unwrap());
        let (hip, hip_vel) = (V2::new(0.1, 0.45), V2::new(0.5, -0.05));
        let (q, v) = ([0.3, 0.5, -0.2, 0.1], [2.0, -3.0, 4.0, 1.5]);
        let h = 1e-6;
        let at = |t: f64| leg_mass_moment(&model, hip + hip_vel * t, std::array::from_fn(|k| q[k] + v[k] * t));
        let numeric = (at(h) - at(-h)) / (2.0 * h);
        let p = leg_momentum(&model, hip_vel, q, v);
        assert!((p - numeric).norm() < 1e-6, "{p} vs {numeric}");
        assert!(p.x.abs() > 0.1, "a moving leg has momentum: {p}");
    }
}
