//! `robot.json`: how the robot's four actuated joints map onto the master board's motors, and the
//! limits the bridge enforces. Motor side: turns, krpm, A; joint side: rad, rad/s, A (the motor
//! current is the joint's current, with the polarity).

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

/// One joint on one motor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointMap {
    /// `left_hip`, `left_knee`, `right_hip`, `right_knee` (the controller FMU's motor order).
    pub name: String,
    /// Driver board (0..6) and motor on it (0 or 1).
    pub driver: usize,
    pub motor: usize,
    /// +1 or -1: the motor turns positive when the joint angle grows (ROBOT.md's signs).
    pub polarity: f64,
    pub gear_ratio: f64,
    /// Joint angle at motor position 0, rad (from calibration; replaced in the zero-pose mode).
    pub offset_rad: f64,
    /// Joint range; outside it the safety latches.
    pub min_rad: f64,
    pub max_rad: f64,
    /// Joint angle in which the robot is started (the zero-pose mode calibrates the offset to it).
    pub start_rad: f64,
}

impl JointMap {
    pub fn joint_angle(&self, motor_turns: f64) -> f64 {
        self.polarity * motor_turns * TAU / self.gear_ratio + self.offset_rad
    }
    pub fn motor_turns(&self, joint_rad: f64) -> f64 {
        self.polarity * (joint_rad - self.offset_rad) * self.gear_ratio / TAU
    }
    pub fn joint_rate(&self, motor_krpm: f64) -> f64 {
        self.polarity * motor_krpm * 1000.0 * TAU / 60.0 / self.gear_ratio
    }
    pub fn motor_krpm(&self, joint_radps: f64) -> f64 {
        self.polarity * joint_radps * self.gear_ratio * 60.0 / TAU / 1000.0
    }
    /// Motor current for a joint current (the same current, with the polarity).
    pub fn motor_current(&self, joint_a: f64) -> f64 {
        self.polarity * joint_a
    }
    pub fn joint_current(&self, motor_a: f64) -> f64 {
        self.polarity * motor_a
    }
}

/// How joint offsets are found at start.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Calibration {
    /// The robot is started in `start_rad` of every joint; the first reading defines the offsets.
    ZeroPose,
    /// The offsets of robot.json are used as they are (encoders already referenced).
    Offsets,
}

/// The whole robot description.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Robot {
    pub joints: Vec<JointMap>,
    pub calibration: Calibration,
    /// Currents are clamped to this before encoding, and the drivers saturate at it too, A.
    pub current_limit_a: f64,
    /// Joint speed beyond which the safety latches, rad/s.
    pub velocity_limit_radps: f64,
    /// On-board damping of the safe mode, A/krpm motor side (the board packs at most ~0.306).
    pub safe_damping_a_per_krpm: f64,
    /// Time in the safe mode before the drivers are disabled, s.
    pub safe_hold_s: f64,
    /// No sensor packet for this long latches the safety, s.
    pub sensor_timeout_s: f64,
    /// This many consecutive loop iterations over the 1 ms deadline latch the safety.
    pub deadline_miss_burst: u32,
    /// Driver-side command timeout written into every command, ms (odri uses 5).
    pub driver_timeout_ms: u8,
    /// Time allowed for the handshake and for the motors to report ready, s.
    pub startup_timeout_s: f64,
}

/// The joint names in the controller FMU's motor order.
pub const JOINTS: [&str; 4] = ["left_hip", "left_knee", "right_hip", "right_knee"];

impl Robot {
    /// EcoWalker's default wiring: hips on driver 0, knees on driver 1, no reversed motors, limits of
    /// the model's joint stops, started in the CPG's start pose of gas-sol.
    pub fn default_for(start: [f64; 4]) -> Robot {
        let limits = [(-45f64, 60f64), (0.0, 110.0)];
        let joints = JOINTS
            .iter()
            .enumerate()
            .map(|(i, name)| {
                let (lo, hi) = limits[i % 2];
                JointMap {
                    name: name.to_string(),
                    driver: i % 2,
                    motor: i / 2,
                    polarity: 1.0,
                    gear_ratio: 9.0,
                    offset_rad: 0.0,
                    min_rad: (lo - 5.0).to_radians(),
                    max_rad: (hi + 5.0).to_radians(),
                    start_rad: start[i],
                }
            })
            .collect();
        Robot {
            joints,
            calibration: Calibration::ZeroPose,
            current_limit_a: 8.0,
            velocity_limit_radps: 80.0,
            safe_damping_a_per_krpm: 0.3,
            safe_hold_s: 0.2,
            sensor_timeout_s: 0.02,
            deadline_miss_burst: 5,
            driver_timeout_ms: 5,
            startup_timeout_s: 3.0,
        }
    }

    /// Checks the description; the error names the field.
    pub fn validate(&self) -> Result<(), String> {
        if self.joints.len() != 4 {
            return Err(format!(
                "joints: expected 4 (left_hip, left_knee, right_hip, right_knee), got {}",
                self.joints.len()
            ));
        }
        for (j, name) in self.joints.iter().zip(JOINTS) {
            if j.name != name {
                return Err(format!("joints: expected {name} in this position, got {}", j.name));
            }
            if j.driver >= crate::protocol::DRIVERS || j.motor > 1 {
                return Err(format!("joints.{name}: driver must be 0..5 and motor 0 or 1"));
            }
            if j.polarity.abs() != 1.0 {
                return Err(format!("joints.{name}.polarity must be 1 or -1"));
            }
            if j.gear_ratio.is_nan() || j.gear_ratio <= 0.0 || j.min_rad.is_nan() || j.min_rad >= j.max_rad {
                return Err(format!("joints.{name}: gear_ratio must be positive and min_rad < max_rad"));
            }
        }
        for (k, v) in [
            ("current_limit_a", self.current_limit_a),
            ("velocity_limit_radps", self.velocity_limit_radps),
            ("sensor_timeout_s", self.sensor_timeout_s),
            ("startup_timeout_s", self.startup_timeout_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{k} must be positive, got {v}"));
            }
        }
        if !(0.0..=0.306).contains(&self.safe_damping_a_per_krpm) {
            return Err(format!(
                "safe_damping_a_per_krpm must be within the board's 0..0.306, got {}",
                self.safe_damping_a_per_krpm
            ));
        }
        if self.current_limit_a > 15.9 {
            return Err("current_limit_a above what the i_sat field can hold (15.9 A)".into());
        }
        Ok(())
    }
}
