//! `robot.json`: how the robot's four actuated joints map onto the master board's motors, and the
//! limits the bridge enforces. Motor side: turns, krpm, A; joint side: rad, rad/s, A (the motor
//! current is the joint's current, with the polarity).

use std::f64::consts::TAU;

use ecowalker_model::conventions::{Joint, Side};
use ecowalker_model::recording::channels;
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
    /// +1 or -1: the motor turns positive when the joint angle grows (the sign conventions of docs/model.md).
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
    /// Sets the offset so that `motor_turns` reads as the start angle (the zero-pose calibration).
    pub fn calibrate(&mut self, motor_turns: f64) {
        self.offset_rad = 0.0;
        self.offset_rad = self.start_rad - self.joint_angle(motor_turns);
    }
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

/// An encoder channel that is read but not driven (a spare motor channel of a driver board): the
/// ankles' angle encoders and the boom's fore-aft encoder, without which a real run has no ankle
/// power and no walking speed to analyse.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorMap {
    pub name: SensorKind,
    pub driver: usize,
    pub motor: usize,
    /// +1 or -1: the encoder turns positive when the value grows.
    pub polarity: f64,
    /// Value per encoder turn: rad per turn for an ankle (2 pi for an encoder on the axis), metres per
    /// turn for the boom (2 pi times its arm for an encoder at the pivot). The board's position field
    /// holds +-128 turns.
    pub units_per_turn: f64,
    /// Value at encoder position 0 (replaced in the zero-pose mode).
    pub offset: f64,
    /// Value in the start pose (the zero-pose mode calibrates the offset to it).
    pub start: f64,
}

/// Arm of the boom from its pivot to the trunk in the default robot.json (assumed), m.
pub const BOOM_ARM_M: f64 = 1.5;

/// What an encoder-only channel measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorKind {
    /// Ankle angle, rad, the sign conventions of docs/model.md (dorsiflexion positive).
    LeftAnkle,
    RightAnkle,
    /// Trunk fore-aft position, m.
    BoomX,
}

impl SensorKind {
    pub const ALL: [SensorKind; 3] = [SensorKind::LeftAnkle, SensorKind::RightAnkle, SensorKind::BoomX];

    /// The recording column (`simulate`'s name) of what it measures.
    pub fn column(self) -> String {
        match self {
            SensorKind::LeftAnkle => channels::angle(Side::Left, Joint::Ankle),
            SensorKind::RightAnkle => channels::angle(Side::Right, Joint::Ankle),
            SensorKind::BoomX => channels::TRUNK_X.to_string(),
        }
    }

    /// Its name in robot.json.
    pub fn name(self) -> &'static str {
        match self {
            SensorKind::LeftAnkle => "left_ankle",
            SensorKind::RightAnkle => "right_ankle",
            SensorKind::BoomX => "boom_x",
        }
    }
}

impl SensorMap {
    /// Sets the offset so that `turns` reads as the start value (the zero-pose calibration).
    pub fn calibrate(&mut self, turns: f64) {
        self.offset = 0.0;
        self.offset = self.start - self.value(turns);
    }
    pub fn value(&self, turns: f64) -> f64 {
        self.polarity * turns * self.units_per_turn + self.offset
    }
    pub fn turns(&self, value: f64) -> f64 {
        self.polarity * (value - self.offset) / self.units_per_turn
    }
    pub fn rate(&self, krpm: f64) -> f64 {
        self.polarity * krpm * 1000.0 / 60.0 * self.units_per_turn
    }
    pub fn krpm(&self, rate: f64) -> f64 {
        self.polarity * rate / self.units_per_turn * 60.0 / 1000.0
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
    /// Encoder channels read but not driven (ankles, boom); none = only the actuated joints are recorded.
    #[serde(default)]
    pub sensors: Vec<SensorMap>,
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
    /// The master board has a power board (bus voltage, current and energy in every sensor packet).
    /// Without one, or when it reads no voltage, the recording's bus columns are NaN and the cost
    /// of transport comes from the motor equation.
    #[serde(default = "yes")]
    pub power_board: bool,
}

fn yes() -> bool {
    true
}

/// The joint names in the controller FMU's motor order.
pub const JOINTS: [&str; 4] = ["left_hip", "left_knee", "right_hip", "right_knee"];

impl Robot {
    /// EcoWalker's default wiring: hips on driver 0, knees on driver 1, no reversed motors, limits of
    /// the model's joint stops, started in the CPG's start pose of gas-sol with the ankles at
    /// `ankle_start_rad`; ankle encoders on driver 2 (on the axes) and the boom's encoder at its pivot
    /// on driver 3 (a 1.5 m arm: 9.42 m of walk per turn, so that the board's +-128-turn position field
    /// holds 1.2 km), an assumed wiring: edit it to the robot's.
    pub fn default_for(start: [f64; 4], ankle_start_rad: f64) -> Robot {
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
        let sensor = |name, driver, motor, units_per_turn, start| SensorMap {
            name,
            driver,
            motor,
            polarity: 1.0,
            units_per_turn,
            offset: 0.0,
            start,
        };
        let sensors = vec![
            sensor(SensorKind::LeftAnkle, 2, 0, TAU, ankle_start_rad),
            sensor(SensorKind::RightAnkle, 2, 1, TAU, ankle_start_rad),
            sensor(SensorKind::BoomX, 3, 0, TAU * BOOM_ARM_M, 0.0),
        ];
        Robot {
            joints,
            calibration: Calibration::ZeroPose,
            sensors,
            current_limit_a: 8.0,
            velocity_limit_radps: 80.0,
            safe_damping_a_per_krpm: 0.3,
            safe_hold_s: 0.2,
            sensor_timeout_s: 0.02,
            deadline_miss_burst: 5,
            driver_timeout_ms: 5,
            startup_timeout_s: 3.0,
            power_board: true,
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
        let mut channels: Vec<(usize, usize)> = self.joints.iter().map(|j| (j.driver, j.motor)).collect();
        for (i, sensor) in self.sensors.iter().enumerate() {
            let name = sensor.name.name();
            if self.sensors[..i].iter().any(|o| o.name == sensor.name) {
                return Err(format!("sensors.{name}: named twice"));
            }
            if sensor.driver >= crate::protocol::DRIVERS || sensor.motor > 1 {
                return Err(format!("sensors.{name}: driver must be 0..5 and motor 0 or 1"));
            }
            if channels.contains(&(sensor.driver, sensor.motor)) {
                return Err(format!("sensors.{name}: driver {} motor {} is already used", sensor.driver, sensor.motor));
            }
            channels.push((sensor.driver, sensor.motor));
            if sensor.polarity.abs() != 1.0 {
                return Err(format!("sensors.{name}.polarity must be 1 or -1"));
            }
            if !(sensor.units_per_turn.is_finite() && sensor.units_per_turn != 0.0) {
                return Err(format!("sensors.{name}.units_per_turn must be a non-zero number"));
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

    /// The SPI mask of the drivers this robot uses (joints and sensors).
    pub fn drivers_mask(&self) -> u8 {
        let drivers = self.joints.iter().map(|j| j.driver).chain(self.sensors.iter().map(|s| s.driver));
        drivers.map(|d| 1u8 << d).fold(0, |a, b| a | b)
    }

    /// The channel of `sensor`, if wired.
    pub fn sensor(&self, sensor: SensorKind) -> Option<&SensorMap> {
        self.sensors.iter().find(|s| s.name == sensor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robot() -> Robot {
        Robot::default_for([0.1, 0.2, -0.1, 0.3], 0.0)
    }

    #[test]
    fn the_default_robot_is_valid_and_wires_ankles_and_boom() {
        let r = robot();
        r.validate().unwrap();
        assert_eq!(r.sensors.iter().map(|s| s.name).collect::<Vec<_>>(), SensorKind::ALL);
        assert_eq!(r.drivers_mask(), 0b1111);
        let boom = r.sensor(SensorKind::BoomX).unwrap();
        assert!((boom.value(boom.turns(12.5)) - 12.5).abs() < 1e-12);
        assert!(boom.turns(1000.0) < 128.0, "a kilometre of walk fits the position field");
        let ankle = r.sensor(SensorKind::LeftAnkle).unwrap();
        assert!((ankle.rate(ankle.krpm(3.0)) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn bad_sensors_are_refused_by_name() {
        let json = serde_json::to_string(&robot()).unwrap().replace("boom_x", "boom_y");
        assert!(serde_json::from_str::<Robot>(&json).unwrap_err().to_string().contains("boom_y"));
        let mut r = robot();
        r.sensors[1].name = SensorKind::LeftAnkle;
        assert!(r.validate().unwrap_err().contains("named twice"));
        let mut r = robot();
        r.sensors[0].driver = 0; // the left hip's motor
        r.sensors[0].motor = 0;
        assert!(r.validate().unwrap_err().contains("already used"));
        let mut r = robot();
        r.sensors[0].units_per_turn = 0.0;
        assert!(r.validate().unwrap_err().contains("units_per_turn"));
        let mut r = robot();
        r.sensors.clear();
        r.validate().unwrap();
        let old: Robot =
            serde_json::from_str(&serde_json::to_string(&r).unwrap().replace(r#","sensors":[]"#, "")).unwrap();
        assert!(old.sensors.is_empty(), "a robot.json without sensors still reads");
    }
}
