//! The configuration: every parameter of the robot, the controller and the protocol, as data.
//!
//! Units follow the paper's tables at this edge (N/mm, degrees, named `_n_per_mm`, `_deg`, ...);
//! [`crate::Model::from_config`] converts everything to SI once. Each field's doc says its source:
//! *paper*, *derived* (from the paper's ratios) or *assumed* (not reported; see `docs/parameters.md`).
//!
//! A configuration is validated as a whole ([`Config::validate`]) and every error names its key.

use serde::{Deserialize, Serialize};

use crate::error::ConfigError;

/// The whole configuration of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Short name, e.g. `gas-sol`.
    pub name: String,
    pub body: BodyParams,
    pub springs: SpringParams,
    pub stops: StopParams,
    pub contact: ContactParams,
    pub motor: MotorParams,
    pub controller: ControllerParams,
    pub protocol: ProtocolParams,
}

/// Masses, lengths and inertias of the segments, and the boom that holds the trunk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyParams {
    /// Trunk mass (derived: 9.42 foot units of 0.07845 kg).
    pub trunk_mass_kg: f64,
    /// Thigh mass, each leg (derived: 6.68 foot units; carries the knee motor).
    pub thigh_mass_kg: f64,
    /// Shank mass, each leg (derived: 1.76 foot units; minus 0.085 kg without one tendon set, assumed).
    pub shank_mass_kg: f64,
    /// Foot mass including the toe segment, each leg (derived: 1 foot unit).
    pub foot_mass_kg: f64,
    /// Share of the foot mass in the toe segment (assumed).
    pub toe_mass_fraction: f64,
    /// Trunk length, hip to top (derived: 5.09 foot heights). Drawing only: trunk rotation is locked.
    pub trunk_length_m: f64,
    /// Hip to knee (paper).
    pub thigh_length_m: f64,
    /// Knee to ankle (paper).
    pub shank_length_m: f64,
    /// Heel contact point behind the ankle, along the sole (assumed).
    pub heel_behind_ankle_m: f64,
    /// Ankle to toe joint along the sole, the paper's l_heel (paper value, layout assumed).
    pub ankle_to_toe_joint_m: f64,
    /// Toe joint to toe tip (paper: l_toe).
    pub toe_length_m: f64,
    /// Ankle axis above the sole (derived: foot height 1 unit = 27.5 mm).
    pub ankle_height_m: f64,
    /// Radius of the sole between the heel and the toe joint, a rocker through both that bulges
    /// below them (assumed; 0 = a flat sole touching at the heel and the toe joint only).
    pub sole_radius_m: f64,
    /// Thigh centre of mass as a fraction of its length from the hip (assumed; 0.5 = uniform; the
    /// knee motor of a SOLO-style leg sits near the hip, which moves it up).
    pub thigh_com_fraction: f64,
    /// Shank centre of mass as a fraction of its length from the knee (assumed uniform).
    pub shank_com_fraction: f64,
    /// Radius of gyration about the centre of mass, as a fraction of segment length (assumed uniform rod: 1/sqrt(12)).
    pub gyration_ratio: f64,
    /// Pitch at which the boom locks the trunk, positive leaning forward (assumed; the hip angle is measured
    /// against the trunk axis, so this rotates the whole leg pattern).
    pub trunk_pitch_deg: f64,
    /// Boom mass that moves with the trunk fore-aft (assumed; its weight is taken as counterbalanced).
    pub boom_mass_x_kg: f64,
    /// Boom mass that moves with the trunk up-down (assumed; weight counterbalanced).
    pub boom_mass_z_kg: f64,
    /// Viscous friction of the boom's fore-aft slider (assumed).
    pub boom_friction_x_ns_per_m: f64,
    /// Viscous friction of the boom's vertical guide (assumed).
    pub boom_friction_z_ns_per_m: f64,
    /// Gravitational acceleration (paper: 9.81).
    pub gravity_mps2: f64,
}

/// Spring-tendons, their stiffness, pulley radii and the angles at which they engage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringParams {
    /// Soleus spring stiffness (paper, Table II).
    pub k_sol_n_per_mm: f64,
    /// Gastrocnemius spring stiffness (paper, Table II).
    pub k_gas_n_per_mm: f64,
    /// SOL pulley radius at the ankle (paper).
    pub r_sol_m: f64,
    /// GAS pulley radius at the ankle (paper).
    pub r_gas_ankle_m: f64,
    /// GAS pulley radius at the knee (paper).
    pub r_gas_knee_m: f64,
    /// Ankle angle from which SOL is stretched (paper: max plantarflexion).
    pub sol_rest_ankle_deg: f64,
    /// Ankle angle at which GAS is at rest with the knee at `gas_rest_knee_deg` (paper).
    pub gas_rest_ankle_deg: f64,
    /// Knee angle at which GAS is at rest (assumed: straight knee).
    pub gas_rest_knee_deg: f64,
    /// Vasti spring stiffness (paper).
    pub k_vas_n_per_mm: f64,
    /// VAS pulley radius (paper).
    pub r_vas_m: f64,
    /// Knee angle from which VAS is stretched (paper: 0, straight).
    pub vas_rest_knee_deg: f64,
    /// Rotational toe spring stiffness (paper).
    pub k_toe_nmm_per_deg: f64,
    /// Toe angle from which the toe spring is loaded (paper: 15 deg).
    pub toe_spring_rest_deg: f64,
    /// Toe tendon stiffness (paper: 60 N/mm, no spring).
    pub k_toe_tendon_n_per_mm: f64,
    /// Toe tendon effective radius at the knee (assumed).
    pub toe_tendon_r_knee_m: f64,
    /// Toe tendon effective radius at the toe joint (assumed).
    pub toe_tendon_r_toe_m: f64,
    /// Toe tendon effective radius at the ankle, which it crosses on the way from thigh to toe
    /// (assumed; dorsiflexion slackens it, so it lifts the foot in swing). 0 = routed through the axis.
    pub toe_tendon_r_ankle_m: f64,
    /// Knee flexion beyond which the toe tendon tightens with the ankle at 0 and the toe on its
    /// lower stop, where it rests in swing (paper: 20 deg).
    pub toe_tendon_slack_knee_deg: f64,
}

/// Mechanical joint stops: joint ranges and the stiff, damped, one-sided stops at their ends.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StopParams {
    /// Hip extension limit (assumed).
    pub hip_min_deg: f64,
    /// Hip flexion limit (assumed).
    pub hip_max_deg: f64,
    /// Knee limit at full extension (assumed: straight).
    pub knee_min_deg: f64,
    /// Knee flexion limit (assumed).
    pub knee_max_deg: f64,
    /// Maximum plantarflexion (paper: -22).
    pub ankle_min_deg: f64,
    /// Maximum dorsiflexion (paper: +15).
    pub ankle_max_deg: f64,
    /// Toe lower limit, where the unloaded toe rests (assumed; 0 = in line with the foot).
    pub toe_min_deg: f64,
    /// Toe upper limit (paper: 45).
    pub toe_max_deg: f64,
    /// Stop stiffness (assumed).
    pub stiffness_nm_per_rad: f64,
    /// Stop damping, active only while the stop is penetrated, never pulling (assumed).
    pub damping_nms_per_rad: f64,
    /// Viscous joint friction of the hip and knee, joint side, including the transmission (assumed).
    pub actuated_joint_damping_nms_per_rad: f64,
    /// Viscous joint friction of the passive ankle (assumed).
    pub ankle_damping_nms_per_rad: f64,
    /// Viscous joint friction of the passive toe (assumed).
    pub toe_damping_nms_per_rad: f64,
}

impl StopParams {
    /// Each joint's range (hip, knee, ankle, toe), rad: (lower stop, upper stop).
    pub fn ranges_rad(&self) -> [(f64, f64); 4] {
        [
            (self.hip_min_deg, self.hip_max_deg),
            (self.knee_min_deg, self.knee_max_deg),
            (self.ankle_min_deg, self.ankle_max_deg),
            (self.toe_min_deg, self.toe_max_deg),
        ]
        .map(|(lo, hi)| (lo.to_radians(), hi.to_radians()))
    }
}

/// Compliant ground contact at heel, toe joint and toe tip of each foot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactParams {
    /// Normal stiffness per contact point: sole and belt compliance (assumed).
    pub stiffness_n_per_m: f64,
    /// Normal damping per contact point; the normal force is clipped at zero so it never pulls (assumed).
    pub damping_ns_per_m: f64,
    /// Coulomb friction coefficient sole-belt (assumed).
    pub friction_coefficient: f64,
    /// Slip speed at which regularised friction reaches 71 % of its Coulomb value (assumed).
    pub friction_regularisation_mps: f64,
}

/// SOLO actuator modules (hip and knee).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorParams {
    /// Motor torque constant, motor side (paper / ODRI).
    pub torque_constant_nm_per_a: f64,
    /// Belt transmission ratio (paper).
    pub gear_ratio: f64,
    /// Current saturation of the driver (ODRI default).
    pub current_limit_a: f64,
    /// Phase resistance (ODRI).
    pub phase_resistance_ohm: f64,
    /// Bus voltage (ODRI).
    pub bus_voltage_v: f64,
    /// Rotor inertia, motor side; reflected to the joint times gear_ratio squared (assumed).
    pub rotor_inertia_kgm2: f64,
    /// Limit the current by the voltage left over after back-EMF (derived from kt and the bus voltage).
    pub back_emf_limit: bool,
    /// Standby power of the drivers and master board (paper: about 9 W).
    pub standby_power_w: f64,
}

/// The CPG, the PD law and the controller's sampling.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerParams {
    /// Controller sampling rate (1 kHz, the master board's loop).
    pub rate_hz: f64,
    /// Gait frequency f (paper, Table III).
    pub frequency_hz: f64,
    /// Hip duty factor D_hip (paper, Table III).
    pub hip_duty_factor: f64,
    /// Knee duty factor D_knee (paper, Table III).
    pub knee_duty_factor: f64,
    /// Hip amplitude (paper, Table III).
    pub hip_amplitude_deg: f64,
    /// Knee amplitude (paper, Table III).
    pub knee_amplitude_deg: f64,
    /// Hip offset (paper, Table III).
    pub hip_offset_deg: f64,
    /// Knee offset (paper, Table III).
    pub knee_offset_deg: f64,
    /// Hip swing steady phi_hip, fraction of a cycle (paper, Table III).
    pub hip_swing_steady: f64,
    /// Coupling constant alpha_dyn of the oscillator network, 1/s (paper: 5).
    pub coupling_per_s: f64,
    /// Desired phase difference between the legs, in cycles (paper: pi = 0.5 cycle).
    pub phase_difference_cycles: f64,
    /// Initial oscillator phase of the left leg, in cycles (assumed start state).
    pub left_initial_phase_cycles: f64,
    /// Initial oscillator phase of the right leg, in cycles (assumed start state).
    pub right_initial_phase_cycles: f64,
    /// Hip PD proportional gain (paper: 30; unit assumed A/rad).
    pub hip_kp_a_per_rad: f64,
    /// Hip PD derivative gain (paper: 0.2; unit assumed A s/rad).
    pub hip_kd_as_per_rad: f64,
    /// Knee PD proportional gain (paper: 15).
    pub knee_kp_a_per_rad: f64,
    /// Knee PD derivative gain (paper: 0.2).
    pub knee_kd_as_per_rad: f64,
    /// Start-up ramp: the hip and knee amplitudes grow linearly to their values over this time, from
    /// `startup_amplitude_fraction` of them (assumed protocol; 0 = full amplitudes from the first
    /// sample). The paper does not say how walks started; from rest, full amplitudes make the robot
    /// trip in its first steps.
    pub startup_ramp_s: f64,
    /// Share of the hip and knee amplitudes at the first sample, from which the start-up ramp grows
    /// them linearly to 1 (assumed protocol; 0 = from zero; the paper's configurations: 0.6). Files
    /// that predate it start from zero.
    #[serde(default)]
    pub startup_amplitude_fraction: f64,
    /// Encoder counts per joint revolution used to quantise measured angles (0 = ideal; SOLO: 20000 x 9).
    pub encoder_counts_per_joint_rev: f64,
}

/// The simulation protocol: steps, duration, start state and the analysis window.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProtocolParams {
    /// Physics step; the controller period must be a whole multiple of it.
    pub physics_dt_s: f64,
    /// Walk duration (paper: 120 s).
    pub duration_s: f64,
    /// Start-up transient removed before analysis (paper: 120 s walk, steady 100 s kept).
    pub transient_s: f64,
    /// Treadmill belt speed, belt surface moving backwards (0 = overground).
    pub belt_speed_mps: f64,
    /// The robot has fallen when the hip drops below this height: legs collapsed (standing 0.35 m,
    /// walking above 0.30 m; with its motors off the robot sits down to about 0.21 m).
    pub fall_hip_height_m: f64,
    /// Ankle angle at the start, both legs (assumed start state).
    pub initial_ankle_deg: f64,
    /// Initial fore-aft trunk speed (assumed start state).
    pub initial_speed_mps: f64,
    /// Height of the lowest contact point above the ground at the start.
    pub initial_clearance_m: f64,
    /// Controller samples between a measurement and its command reaching the motors (0 = at once, as
    /// the model's reference loop; a Jacobi co-simulation master imposes 1). Before the first command
    /// arrives, the first one is applied.
    pub command_latency_samples: f64,
}

impl Config {
    /// Checks every value against its physical range; the error names the key.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let mut c = Checker::default();
        self.check(&mut c);
        c.finish()
    }

    /// Each key's accepted range on its own, `(key, min, max)` inclusive (a value that must be
    /// positive has the smallest positive number as its minimum). Keys checked against each other
    /// (a stop's min below its max, the hip's duty factor and steady part, the physics step dividing
    /// the controller period) also have to pass [`Config::validate`].
    pub fn ranges() -> Vec<(String, f64, f64)> {
        let mut c = Checker { ranges: Some(Vec::new()), ..Checker::default() };
        crate::presets::preset("gas-sol").expect("the built-in configuration").check(&mut c);
        c.ranges.unwrap_or_default()
    }

    fn check(&self, c: &mut Checker) {
        let b = &self.body;
        c.positive("body.trunk_mass_kg", b.trunk_mass_kg);
        c.positive("body.thigh_mass_kg", b.thigh_mass_kg);
        c.positive("body.shank_mass_kg", b.shank_mass_kg);
        c.positive("body.foot_mass_kg", b.foot_mass_kg);
        c.range("body.toe_mass_fraction", b.toe_mass_fraction, 0.01, 0.99);
        c.positive("body.trunk_length_m", b.trunk_length_m);
        c.range("body.thigh_length_m", b.thigh_length_m, 0.01, 2.0);
        c.range("body.shank_length_m", b.shank_length_m, 0.01, 2.0);
        c.range("body.heel_behind_ankle_m", b.heel_behind_ankle_m, 0.0, 0.5);
        c.range("body.ankle_to_toe_joint_m", b.ankle_to_toe_joint_m, 0.001, 0.5);
        c.range("body.toe_length_m", b.toe_length_m, 0.001, 0.5);
        c.range("body.ankle_height_m", b.ankle_height_m, 0.0, 0.5);
        c.range("body.sole_radius_m", b.sole_radius_m, 0.0, 10.0);
        let half_sole = (b.heel_behind_ankle_m + b.ankle_to_toe_joint_m) / 2.0;
        if b.sole_radius_m > 0.0 && b.sole_radius_m < half_sole {
            let why = format!(
                "{} m: an arc through the heel and the toe joint needs at least half the sole, {half_sole} m (or 0: flat)",
                b.sole_radius_m
            );
            c.fail("body.sole_radius_m".into(), why);
        }
        c.range("body.thigh_com_fraction", b.thigh_com_fraction, 0.0, 1.0);
        c.range("body.shank_com_fraction", b.shank_com_fraction, 0.0, 1.0);
        c.range("body.gyration_ratio", b.gyration_ratio, 0.01, 1.0);
        c.range("body.trunk_pitch_deg", b.trunk_pitch_deg, -45.0, 45.0);
        c.non_negative("body.boom_mass_x_kg", b.boom_mass_x_kg);
        c.non_negative("body.boom_mass_z_kg", b.boom_mass_z_kg);
        c.non_negative("body.boom_friction_x_ns_per_m", b.boom_friction_x_ns_per_m);
        c.non_negative("body.boom_friction_z_ns_per_m", b.boom_friction_z_ns_per_m);
        c.range("body.gravity_mps2", b.gravity_mps2, 0.0, 100.0);

        let s = &self.springs;
        c.range("springs.k_sol_n_per_mm", s.k_sol_n_per_mm, 0.0, 1000.0);
        c.range("springs.k_gas_n_per_mm", s.k_gas_n_per_mm, 0.0, 1000.0);
        c.range("springs.r_sol_m", s.r_sol_m, 0.0, 0.2);
        c.range("springs.r_gas_ankle_m", s.r_gas_ankle_m, 0.0, 0.2);
        c.range("springs.r_gas_knee_m", s.r_gas_knee_m, 0.0, 0.2);
        c.range("springs.sol_rest_ankle_deg", s.sol_rest_ankle_deg, -90.0, 90.0);
        c.range("springs.gas_rest_ankle_deg", s.gas_rest_ankle_deg, -90.0, 90.0);
        c.range("springs.gas_rest_knee_deg", s.gas_rest_knee_deg, -10.0, 150.0);
        c.range("springs.k_vas_n_per_mm", s.k_vas_n_per_mm, 0.0, 1000.0);
        c.range("springs.r_vas_m", s.r_vas_m, 0.0, 0.2);
        c.range("springs.vas_rest_knee_deg", s.vas_rest_knee_deg, -10.0, 150.0);
        c.range("springs.k_toe_nmm_per_deg", s.k_toe_nmm_per_deg, 0.0, 1000.0);
        c.range("springs.toe_spring_rest_deg", s.toe_spring_rest_deg, -45.0, 90.0);
        c.range("springs.k_toe_tendon_n_per_mm", s.k_toe_tendon_n_per_mm, 0.0, 10000.0);
        c.range("springs.toe_tendon_r_knee_m", s.toe_tendon_r_knee_m, 0.0, 0.2);
        c.range("springs.toe_tendon_r_toe_m", s.toe_tendon_r_toe_m, 0.0, 0.2);
        c.range("springs.toe_tendon_r_ankle_m", s.toe_tendon_r_ankle_m, 0.0, 0.2);
        c.range("springs.toe_tendon_slack_knee_deg", s.toe_tendon_slack_knee_deg, -10.0, 150.0);

        let st = &self.stops;
        for (name, lo, hi) in [
            ("stops.hip", st.hip_min_deg, st.hip_max_deg),
            ("stops.knee", st.knee_min_deg, st.knee_max_deg),
            ("stops.ankle", st.ankle_min_deg, st.ankle_max_deg),
            ("stops.toe", st.toe_min_deg, st.toe_max_deg),
        ] {
            c.range(&format!("{name}_min_deg"), lo, -180.0, 180.0);
            c.range(&format!("{name}_max_deg"), hi, -180.0, 180.0);
            if lo.is_finite() && hi.is_finite() && lo >= hi {
                c.fail(format!("{name}_min_deg"), format!("{lo} must be below {name}_max_deg = {hi}"));
            }
        }
        c.non_negative("stops.stiffness_nm_per_rad", st.stiffness_nm_per_rad);
        c.non_negative("stops.damping_nms_per_rad", st.damping_nms_per_rad);
        c.non_negative("stops.actuated_joint_damping_nms_per_rad", st.actuated_joint_damping_nms_per_rad);
        c.non_negative("stops.ankle_damping_nms_per_rad", st.ankle_damping_nms_per_rad);
        c.non_negative("stops.toe_damping_nms_per_rad", st.toe_damping_nms_per_rad);

        let ct = &self.contact;
        c.range("contact.stiffness_n_per_m", ct.stiffness_n_per_m, 1.0, 1e8);
        c.non_negative("contact.damping_ns_per_m", ct.damping_ns_per_m);
        c.range("contact.friction_coefficient", ct.friction_coefficient, 0.0, 10.0);
        c.range("contact.friction_regularisation_mps", ct.friction_regularisation_mps, 1e-6, 10.0);

        let m = &self.motor;
        c.positive("motor.torque_constant_nm_per_a", m.torque_constant_nm_per_a);
        c.positive("motor.gear_ratio", m.gear_ratio);
        c.positive("motor.current_limit_a", m.current_limit_a);
        c.positive("motor.phase_resistance_ohm", m.phase_resistance_ohm);
        c.positive("motor.bus_voltage_v", m.bus_voltage_v);
        c.non_negative("motor.rotor_inertia_kgm2", m.rotor_inertia_kgm2);
        c.non_negative("motor.standby_power_w", m.standby_power_w);

        let k = &self.controller;
        c.range("controller.rate_hz", k.rate_hz, 10.0, 100_000.0);
        c.range("controller.frequency_hz", k.frequency_hz, 0.01, 20.0);
        c.range("controller.hip_duty_factor", k.hip_duty_factor, 0.01, 0.99);
        c.range("controller.knee_duty_factor", k.knee_duty_factor, 0.0, 0.99);
        c.range("controller.hip_amplitude_deg", k.hip_amplitude_deg, 0.0, 90.0);
        c.range("controller.knee_amplitude_deg", k.knee_amplitude_deg, 0.0, 150.0);
        c.range("controller.hip_offset_deg", k.hip_offset_deg, -90.0, 90.0);
        c.range("controller.knee_offset_deg", k.knee_offset_deg, -30.0, 150.0);
        c.range("controller.hip_swing_steady", k.hip_swing_steady, 0.0, 0.98);
        if k.hip_duty_factor.is_finite()
            && k.hip_swing_steady.is_finite()
            && k.hip_duty_factor + k.hip_swing_steady >= 1.0
        {
            c.fail(
                "controller.hip_swing_steady".into(),
                format!(
                    "hip_duty_factor + hip_swing_steady = {} leaves no hip swing (must be < 1)",
                    k.hip_duty_factor + k.hip_swing_steady
                ),
            );
        }
        c.range("controller.coupling_per_s", k.coupling_per_s, 0.0, 1000.0);
        c.range("controller.phase_difference_cycles", k.phase_difference_cycles, -1.0, 1.0);
        c.range("controller.left_initial_phase_cycles", k.left_initial_phase_cycles, 0.0, 1.0);
        c.range("controller.right_initial_phase_cycles", k.right_initial_phase_cycles, 0.0, 1.0);
        c.range("controller.hip_kp_a_per_rad", k.hip_kp_a_per_rad, 0.0, 1000.0);
        c.range("controller.hip_kd_as_per_rad", k.hip_kd_as_per_rad, 0.0, 100.0);
        c.range("controller.knee_kp_a_per_rad", k.knee_kp_a_per_rad, 0.0, 1000.0);
        c.range("controller.knee_kd_as_per_rad", k.knee_kd_as_per_rad, 0.0, 100.0);
        c.range("controller.startup_ramp_s", k.startup_ramp_s, 0.0, 1e4);
        c.range("controller.startup_amplitude_fraction", k.startup_amplitude_fraction, 0.0, 1.0);
        c.range("controller.encoder_counts_per_joint_rev", k.encoder_counts_per_joint_rev, 0.0, 1e9);

        let p = &self.protocol;
        c.range("protocol.physics_dt_s", p.physics_dt_s, 1e-6, 0.01);
        c.range("protocol.command_latency_samples", p.command_latency_samples, 0.0, 1000.0);
        if p.command_latency_samples.fract() != 0.0 {
            c.errors.push(("protocol.command_latency_samples".into(), "must be a whole number of samples".into()));
        }
        c.range("protocol.duration_s", p.duration_s, 0.0, 1e6);
        c.range("protocol.transient_s", p.transient_s, 0.0, 1e6);
        c.range("protocol.belt_speed_mps", p.belt_speed_mps, -10.0, 10.0);
        c.range("protocol.fall_hip_height_m", p.fall_hip_height_m, 0.0, 2.0);
        c.range("protocol.initial_ankle_deg", p.initial_ankle_deg, -90.0, 90.0);
        c.range("protocol.initial_speed_mps", p.initial_speed_mps, -10.0, 10.0);
        c.range("protocol.initial_clearance_m", p.initial_clearance_m, 0.0, 1.0);
        if p.physics_dt_s.is_finite() && k.rate_hz.is_finite() && p.physics_dt_s > 0.0 && k.rate_hz > 0.0 {
            let ratio = 1.0 / (k.rate_hz * p.physics_dt_s);
            if (ratio - ratio.round()).abs() > 1e-6 || ratio.round() < 1.0 {
                c.fail(
                    "protocol.physics_dt_s".into(),
                    format!(
                        "{} s does not divide the controller period 1/{} s into whole steps",
                        p.physics_dt_s, k.rate_hz
                    ),
                );
            }
        }
    }
}

/// Collects range errors so that one message lists every bad key, and, when asked for
/// ([`Config::ranges`]; not on every validation), every key's range.
#[derive(Default)]
struct Checker {
    errors: Vec<(String, String)>,
    ranges: Option<Vec<(String, f64, f64)>>,
}

impl Checker {
    fn note_range(&mut self, key: &str, lo: f64, hi: f64) {
        if let Some(r) = self.ranges.as_mut() {
            r.push((key.to_string(), lo, hi));
        }
    }
    fn range(&mut self, key: &str, v: f64, lo: f64, hi: f64) {
        self.note_range(key, lo, hi);
        if !v.is_finite() || v < lo || v > hi {
            self.fail(key.to_string(), format!("{v} is outside [{lo}, {hi}]"));
        }
    }
    fn positive(&mut self, key: &str, v: f64) {
        self.note_range(key, f64::MIN_POSITIVE, f64::MAX);
        if !v.is_finite() || v <= 0.0 {
            self.fail(key.to_string(), format!("{v} must be positive and finite"));
        }
    }
    fn non_negative(&mut self, key: &str, v: f64) {
        self.note_range(key, 0.0, f64::MAX);
        if !v.is_finite() || v < 0.0 {
            self.fail(key.to_string(), format!("{v} must be zero or positive and finite"));
        }
    }
    fn fail(&mut self, key: String, why: String) {
        self.errors.push((key, why));
    }
    fn finish(self) -> Result<(), ConfigError> {
        if self.errors.is_empty() { Ok(()) } else { Err(ConfigError::OutOfRange(self.errors)) }
    }
}
