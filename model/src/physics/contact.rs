//! Compliant ground contact of one point on a treadmill belt (stage 3).
//!
//! Normal: `F_n = max(0, k d + c d')` for penetration `d = -z > 0`; the clip keeps the damper from
//! pulling the foot down as it leaves. Tangential: regularised Coulomb friction against the belt,
//! `F_t = -mu F_n u / sqrt(u^2 + eps^2)` with slip `u = x' + v_belt` (the belt surface moves backwards
//! at `v_belt`). This is the law at one state, for outputs; the integrator applies the same law at the
//! end of its step (`integrator`), linearised in the slip by its secant through zero slip: a sliding
//! point then meets an implicit damper that stops it at zero slip instead of a force fixed over the
//! step, which overshot and flipped the friction every step after a landing.

use crate::physics::kinematics::{Site, V2};
use crate::physics::static_model::Model;

/// Force on one contact point.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactForce {
    /// (tangential, normal) force on the foot, N.
    pub force: V2,
    /// While in contact: the friction's direction `s(u) = u / sqrt(u^2 + eps^2)` and its secant
    /// slope through zero slip `s(u) / u = 1 / sqrt(u^2 + eps^2)`, 1/(m/s) (the integrator's
    /// linearisation); zero otherwise.
    pub slip_direction: f64,
    pub slip_secant: f64,
}

/// The normal law at height `z` and vertical velocity `vz`: `F_n = -k z - c z'`, and whether it acts
/// (the point is below the ground and the force pushes). [`point`] reports it at a state; the
/// integrator applies it at the end of its step.
#[inline(always)]
pub fn normal(model: &Model, z: f64, vz: f64) -> (f64, bool) {
    let f = model.contact_stiffness * -z - model.contact_damping * vz;
    (f, z < 0.0 && f > 0.0)
}

/// Contact force on a point of a foot at `site` with the belt moving at `belt_speed`.
#[inline(always)]
pub fn point(model: &Model, site: &Site, belt_speed: f64) -> ContactForce {
    let (fn_raw, true) = normal(model, site.pos.y, site.vel.y) else {
        return ContactForce::default();
    };
    let slip = site.vel.x + belt_speed;
    let eps = model.friction_velocity;
    let inv_root = 1.0 / (slip * slip + eps * eps).sqrt();
    let slip_direction = slip * inv_root;
    ContactForce {
        force: V2::new(-model.friction * fn_raw * slip_direction, fn_raw),
        slip_direction,
        slip_secant: inv_root,
    }
}
