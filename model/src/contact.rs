//! Compliant ground contact of one point on a treadmill belt (stage 3).
//!
//! Normal: `F_n = max(0, k d + c d')` for penetration `d = -z > 0`; the clip keeps the damper from
//! pulling the foot down as it leaves. Tangential: regularised Coulomb friction against the belt,
//! `F_t = -mu F_n u / sqrt(u^2 + eps^2)` with slip `u = x' + v_belt` (the belt surface moves backwards
//! at `v_belt`). This is the law at one state, for outputs; the integrator applies the same law at the
//! end of its step (`integrator`).

use crate::kinematics::{Site, V2};
use crate::model::Model;

/// Force on one contact point.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactForce {
    /// (tangential, normal) force on the foot, N.
    pub force: V2,
}

/// Contact force on a point of a foot at `site` with the belt moving at `belt_speed`.
#[inline]
pub fn point(model: &Model, site: &Site, belt_speed: f64) -> ContactForce {
    let depth = -site.pos.y;
    if depth <= 0.0 {
        return ContactForce::default();
    }
    let fn_raw = model.contact_stiffness * depth - model.contact_damping * site.vel.y;
    if fn_raw <= 0.0 {
        return ContactForce::default();
    }
    let slip = site.vel.x + belt_speed;
    let eps = model.friction_velocity;
    let root = (slip * slip + eps * eps).sqrt();
    let mu_fn = model.friction * fn_raw;
    ContactForce { force: V2::new(-mu_fn * slip / root, fn_raw) }
}
