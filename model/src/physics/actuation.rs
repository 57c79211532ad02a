//! The SOLO actuator: current command to joint torque, and electrical power (stage 4).
//!
//! The driver's current loop is taken as ideal (it runs at tens of kHz): the current follows the
//! command, saturated at the current limit and, with `back_emf_limit`, at what the bus voltage can
//! drive against the back-EMF: `|R i + k_e w_m| <= V_bus / sqrt 3`, `w_m = N q'`.
//! Joint torque `tau = N k_t i`. Electrical power `P = N k_t i q' + 1.5 R i^2` (FOC, amplitude-invariant).

use crate::physics::static_model::Motor;

/// The current the driver achieves for `command` at joint velocity `joint_rate`, A.
#[inline(always)]
pub fn achieved_current(motor: &Motor, command: f64, joint_rate: f64) -> f64 {
    // A NaN command gives no current (a driver would reject it); the caller reports non-finite inputs.
    let mut i = if command.is_nan() { 0.0 } else { command.clamp(-motor.current_limit, motor.current_limit) };
    if motor.back_emf_limit {
        let emf = motor.back_emf_constant * motor.gear * joint_rate;
        // The resistance is positive (validated), so lo < hi; max/min, not clamp: no panic on a NaN rate.
        let hi = (motor.voltage_limit - emf) * motor.conductance;
        let lo = (-motor.voltage_limit - emf) * motor.conductance;
        i = i.max(lo).min(hi);
    }
    i
}

/// Joint torque of a current, N m.
#[inline(always)]
pub fn joint_torque(motor: &Motor, current: f64) -> f64 {
    motor.gear * motor.kt * current
}

/// Electrical power drawn by one motor, W (negative while it regenerates).
#[inline(always)]
pub fn electrical_power(motor: &Motor, current: f64, joint_rate: f64) -> f64 {
    motor.gear * motor.kt * current * joint_rate + 1.5 * motor.resistance * current * current
}
