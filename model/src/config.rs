//! The configuration: every parameter of the robot, the controller and the protocol, as data.
//!
//! Units follow the paper's tables at this edge (N/mm, degrees, named `_n_per_mm`, `_deg`, ...);
//! [`crate::Model::from_config`] converts everything to SI once. Each key is declared here, once:
//! its field's doc comment is its text (docs/parameters.md, the FMUs' descriptions and
//! `config --explain` print it), beside its origin (*paper*, *derived* from the paper's ratios,
//! *assumed*, *calibrated* or *protocol*) and its range. [`crate::keys`] reads and writes them.
//!
//! A configuration is validated as a whole ([`Config::validate`]) and every error names its key.

use crate::controller::schedule::{GainSchedule, GainWindow, window_length, windows_overlap};
use crate::declare_config;
use crate::error::ConfigError;
use crate::keys::Range::{Between, NonNegative, Positive, Switch};
use crate::keys::{Key, Keyed};

/// The key of a configuration field, `key_path!(springs.k_sol_n_per_mm)` = `"springs.k_sol_n_per_mm"`,
/// checked at compile time: a path that names no field does not build.
#[macro_export]
macro_rules! key_path {
    ($section:ident . $field:ident) => {{
        const _: fn(&$crate::Config) -> f64 = |c| $crate::keys::Number::to_number(&c.$section.$field);
        concat!(stringify!($section), ".", stringify!($field))
    }};
}

declare_config! {
    /// The whole configuration of one run.
    pub struct Config {
        /// Masses, lengths and inertias of the segments, and the boom that holds the trunk.
        body: BodyParams {
            /// Trunk mass (derived: 9.42 foot units of 0.07845 kg).
            trunk_mass_kg: f64 = (Derived, Positive),
            /// Thigh mass, each leg (derived: 6.68 foot units; carries the knee motor).
            thigh_mass_kg: f64 = (Derived, Positive),
            /// Shank mass, each leg (derived: 1.76 foot units; minus 0.085 kg without one tendon set,
            /// assumed).
            shank_mass_kg: f64 = (Assumed, Positive),
            /// Foot mass including the toe segment, each leg (derived: 1 foot unit).
            foot_mass_kg: f64 = (Derived, Positive),
            /// Share of the foot mass in the toe segment (assumed).
            toe_mass_fraction: f64 = (Calibrated, Between(0.01, 0.99)),
            /// Trunk length, hip to top (derived: 5.09 foot heights). Drawing only: trunk rotation is
            /// locked.
            trunk_length_m: f64 = (Derived, Positive),
            /// Hip to knee (paper).
            thigh_length_m: f64 = (Paper, Between(0.01, 2.0)),
            /// Knee to ankle (paper).
            shank_length_m: f64 = (Paper, Between(0.01, 2.0)),
            /// Heel contact point behind the ankle, along the sole: the paper's l_heel = 48 mm read as
            /// the heel's lever (assumed, calibrated between 24 and 48 mm; docs/calibration.md).
            heel_behind_ankle_m: f64 = (Calibrated, Between(0.0, 0.5)),
            /// Ankle to toe joint along the sole: the 72 mm rear foot (the derived 96 mm foot less the
            /// paper's 24 mm toe) less the heel's lever (assumed, calibrated).
            ankle_to_toe_joint_m: f64 = (Calibrated, Between(0.001, 0.5)),
            /// Toe joint to toe tip (paper: l_toe).
            toe_length_m: f64 = (Paper, Between(0.001, 0.5)),
            /// Ankle axis above the sole (derived: foot height 1 unit = 27.5 mm).
            ankle_height_m: f64 = (Derived, Between(0.0, 0.5)),
            /// Radius of a rocker sole: a circular arc through the heel and the toe joint, bulging
            /// below them; its lowest point is the foot's contact from the heel to the toe joint
            /// (assumed; the paper gives the foot's lengths, not its shape; 0 = flat; fitted by the
            /// rocker searches of docs/calibration.md).
            sole_radius_m: f64 = (Calibrated, Between(0.0, 10.0)),
            /// Thigh centre of mass as a fraction of its length from the hip (assumed; 0.5 = uniform;
            /// the knee motor of a SOLO-style leg sits near the hip, which moves it up).
            thigh_com_fraction: f64 = (Calibrated, Between(0.0, 1.0)),
            /// Shank centre of mass as a fraction of its length from the knee (assumed, calibrated; 0.5
            /// = uniform).
            shank_com_fraction: f64 = (Calibrated, Between(0.0, 1.0)),
            /// Radius of gyration about the centre of mass, as a fraction of segment length (assumed
            /// uniform rod: 1/sqrt(12)).
            gyration_ratio: f64 = (Assumed, Between(0.01, 1.0)),
            /// Pitch at which the boom locks the trunk, positive leaning forward (assumed; the hip
            /// angle is measured against the trunk axis, so this rotates the whole leg pattern).
            trunk_pitch_deg: f64 = (Calibrated, Between(-45.0, 45.0)),
            /// Boom mass that moves with the trunk fore-aft (assumed; its weight is taken as
            /// counterbalanced).
            boom_mass_x_kg: f64 = (Calibrated, NonNegative),
            /// Boom mass that moves with the trunk up-down (assumed; weight counterbalanced).
            boom_mass_z_kg: f64 = (Assumed, NonNegative),
            /// Viscous friction of the boom's fore-aft slider (assumed).
            boom_friction_x_ns_per_m: f64 = (Calibrated, NonNegative),
            /// Viscous friction of the boom's vertical guide (assumed).
            boom_friction_z_ns_per_m: f64 = (Assumed, NonNegative),
            /// Gravitational acceleration (paper: 9.81).
            gravity_mps2: f64 = (Paper, Between(0.0, 100.0)),
        }
        /// Spring-tendons, their stiffness, pulley radii and the angles at which they engage.
        springs: SpringParams {
            /// Soleus spring stiffness (paper, Table II).
            k_sol_n_per_mm: f64 = (Paper, Between(0.0, 1000.0)),
            /// Gastrocnemius spring stiffness (paper, Table II).
            k_gas_n_per_mm: f64 = (Paper, Between(0.0, 1000.0)),
            /// SOL pulley radius at the ankle (paper).
            r_sol_m: f64 = (Paper, Between(0.0, 0.2)),
            /// GAS pulley radius at the ankle (paper).
            r_gas_ankle_m: f64 = (Paper, Between(0.0, 0.2)),
            /// GAS pulley radius at the knee (paper).
            r_gas_knee_m: f64 = (Paper, Between(0.0, 0.2)),
            /// Ankle angle from which SOL is stretched (paper: max plantarflexion).
            sol_rest_ankle_deg: f64 = (Paper, Between(-90.0, 90.0)),
            /// Ankle angle at which GAS is at rest with the knee at `gas_rest_knee_deg` (paper).
            gas_rest_ankle_deg: f64 = (Paper, Between(-90.0, 90.0)),
            /// Knee angle at which GAS is at rest with the ankle at `gas_rest_ankle_deg` (assumed,
            /// calibrated; 0 = straight knee).
            gas_rest_knee_deg: f64 = (Calibrated, Between(-10.0, 150.0)),
            /// Vasti spring stiffness (paper).
            k_vas_n_per_mm: f64 = (Paper, Between(0.0, 1000.0)),
            /// VAS pulley radius (paper).
            r_vas_m: f64 = (Paper, Between(0.0, 0.2)),
            /// Knee angle from which VAS is stretched (paper: 0, straight).
            vas_rest_knee_deg: f64 = (Paper, Between(-10.0, 150.0)),
            /// Rotational toe spring stiffness (paper).
            k_toe_nmm_per_deg: f64 = (Paper, Between(0.0, 1000.0)),
            /// Toe angle from which the toe spring is loaded (paper: 15 deg).
            toe_spring_rest_deg: f64 = (Paper, Between(-45.0, 90.0)),
            /// Toe tendon stiffness (paper: 60 N/mm, no spring).
            k_toe_tendon_n_per_mm: f64 = (Paper, Between(0.0, 10000.0)),
            /// Toe tendon effective radius at the knee (assumed).
            toe_tendon_r_knee_m: f64 = (Assumed, Between(0.0, 0.2)),
            /// Toe tendon effective radius at the toe joint (assumed).
            toe_tendon_r_toe_m: f64 = (Assumed, Between(0.0, 0.2)),
            /// Toe tendon effective radius at the ankle, which it crosses on the way from thigh to toe
            /// (assumed; dorsiflexion slackens it, so it lifts the foot in swing). 0 = routed through
            /// the axis.
            toe_tendon_r_ankle_m: f64 = (Calibrated, Between(0.0, 0.2)),
            /// Knee flexion beyond which the toe tendon tightens with the ankle at 0 and the toe on its
            /// lower stop, where it rests in swing (paper: 20 deg).
            toe_tendon_slack_knee_deg: f64 = (Paper, Between(-10.0, 150.0)),
        }
        /// Mechanical joint stops: joint ranges and the stiff, damped, one-sided stops at their ends.
        stops: StopParams {
            /// Hip extension limit (assumed).
            hip_min_deg: f64 = (Assumed, Between(-180.0, 180.0)),
            /// Hip flexion limit (assumed).
            hip_max_deg: f64 = (Assumed, Between(-180.0, 180.0)),
            /// Knee limit at full extension: a fitted value, not the straight knee (0), 5 deg, on the
            /// upper bound of the 0-5 deg box of the search that chose the defaults
            /// (docs/calibration.md).
            knee_min_deg: f64 = (Calibrated, Between(-180.0, 180.0)),
            /// Knee flexion limit (assumed).
            knee_max_deg: f64 = (Assumed, Between(-180.0, 180.0)),
            /// Maximum plantarflexion (paper: -22).
            ankle_min_deg: f64 = (Paper, Between(-180.0, 180.0)),
            /// Maximum dorsiflexion (paper: +15).
            ankle_max_deg: f64 = (Paper, Between(-180.0, 180.0)),
            /// Toe lower limit, where the unloaded toe rests and the toe tendon is mounted (assumed; 0
            /// = in line with the foot).
            toe_min_deg: f64 = (Assumed, Between(-180.0, 180.0)),
            /// Toe upper limit (paper: 45).
            toe_max_deg: f64 = (Paper, Between(-180.0, 180.0)),
            /// Stop stiffness (assumed).
            stiffness_nm_per_rad: f64 = (Calibrated, NonNegative),
            /// Stop damping, active only while the stop is penetrated, never pulling (assumed).
            damping_nms_per_rad: f64 = (Assumed, NonNegative),
            /// Viscous joint friction of the hip and knee, joint side, including the transmission
            /// (assumed).
            actuated_joint_damping_nms_per_rad: f64 = (Calibrated, NonNegative),
            /// Viscous joint friction of the passive ankle, with the bearing and the tendons' sliding
            /// (assumed, calibrated; it damps the unloaded foot's swing ringing).
            ankle_damping_nms_per_rad: f64 = (Calibrated, NonNegative),
            /// Viscous joint friction of the passive toe (assumed).
            toe_damping_nms_per_rad: f64 = (Assumed, NonNegative),
        }
        /// Compliant ground contact at heel, toe joint and toe tip of each foot.
        contact: ContactParams {
            /// Normal stiffness per contact point: sole and belt compliance (assumed).
            stiffness_n_per_m: f64 = (Calibrated, Between(1.0, 1e8)),
            /// Normal damping per contact point; the normal force is clipped at zero so it never pulls
            /// (assumed).
            damping_ns_per_m: f64 = (Calibrated, NonNegative),
            /// Coulomb friction coefficient sole-belt (assumed: a rubber sole on a treadmill belt, 0.8;
            /// the model walks from 0.5 to 1.2, `ecowalker robustness`).
            friction_coefficient: f64 = (Assumed, Between(0.0, 10.0)),
            /// Slip speed at which regularised friction reaches 71 % of its Coulomb value (assumed).
            friction_regularisation_mps: f64 = (Assumed, Between(1e-6, 10.0)),
        }
        /// SOLO actuator modules (hip and knee).
        motor: MotorParams {
            /// Motor torque constant, motor side (paper / ODRI).
            torque_constant_nm_per_a: f64 = (Paper, Positive),
            /// Belt transmission ratio (paper).
            gear_ratio: f64 = (Paper, Positive),
            /// Current saturation of the driver (ODRI default).
            current_limit_a: f64 = (Paper, Positive),
            /// Phase resistance (ODRI).
            phase_resistance_ohm: f64 = (Paper, Positive),
            /// Bus voltage (ODRI).
            bus_voltage_v: f64 = (Paper, Positive),
            /// Rotor inertia, motor side; reflected to the joint times gear_ratio squared (assumed).
            rotor_inertia_kgm2: f64 = (Calibrated, NonNegative),
            /// Limit the current by the voltage left over after back-EMF (derived from kt and the bus
            /// voltage).
            back_emf_limit: bool = (Derived, Switch),
            /// Standby power of the drivers and master board (paper: about 9 W).
            standby_power_w: f64 = (Paper, NonNegative),
        }
        /// The CPG, the PD law and the controller's sampling.
        controller: ControllerParams {
            /// Controller sampling rate (1 kHz, the master board's loop).
            rate_hz: f64 = (Protocol, Between(10.0, 100000.0)),
            /// Gait frequency f (paper, Table III).
            frequency_hz: f64 = (Paper, Between(0.01, 20.0)),
            /// Hip duty factor D_hip (paper, Table III).
            hip_duty_factor: f64 = (Paper, Between(0.01, 0.99)),
            /// Knee duty factor D_knee (paper, Table III).
            knee_duty_factor: f64 = (Paper, Between(0.0, 0.99)),
            /// Hip amplitude (paper, Table III).
            hip_amplitude_deg: f64 = (Paper, Between(0.0, 90.0)),
            /// Knee amplitude (paper, Table III).
            knee_amplitude_deg: f64 = (Paper, Between(0.0, 150.0)),
            /// Hip offset (paper, Table III).
            hip_offset_deg: f64 = (Paper, Between(-90.0, 90.0)),
            /// Knee offset (paper, Table III).
            knee_offset_deg: f64 = (Paper, Between(-30.0, 150.0)),
            /// Hip swing steady phi_hip, fraction of a cycle (paper, Table III).
            hip_swing_steady: f64 = (Paper, Between(0.0, 0.98)),
            /// Coupling constant alpha_dyn of the oscillator network, 1/s (paper: 5).
            coupling_per_s: f64 = (Paper, Between(0.0, 1000.0)),
            /// Desired phase difference between the legs, in cycles (paper: pi = 0.5 cycle).
            phase_difference_cycles: f64 = (Paper, Between(-1.0, 1.0)),
            /// Initial oscillator phase of the left leg, in cycles (assumed start state).
            left_initial_phase_cycles: f64 = (Assumed, Between(0.0, 1.0)),
            /// Initial oscillator phase of the right leg, in cycles (assumed start state).
            right_initial_phase_cycles: f64 = (Assumed, Between(0.0, 1.0)),
            /// Hip PD proportional gain (paper: 30; unit assumed A/rad).
            hip_kp_a_per_rad: f64 = (Assumed, Between(0.0, 1000.0)),
            /// Hip PD derivative gain (paper: 0.2; unit assumed A s/rad).
            hip_kd_as_per_rad: f64 = (Assumed, Between(0.0, 100.0)),
            /// Knee PD proportional gain (paper: 15).
            knee_kp_a_per_rad: f64 = (Paper, Between(0.0, 1000.0)),
            /// Knee PD derivative gain (paper: 0.2).
            knee_kd_as_per_rad: f64 = (Paper, Between(0.0, 100.0)),
            /// Start-up ramp: the hip and knee amplitudes grow linearly to their values over this time,
            /// from `startup_amplitude_fraction` of them (assumed protocol; 0 = full amplitudes from
            /// the first sample). The paper does not say how walks started; from rest, full amplitudes
            /// make the robot trip in its first steps. 12 s: longer ramps leave fewer falls in the
            /// start-up (docs/calibration.md); the steady gait after the protocol's 20 s transient is
            /// the same.
            startup_ramp_s: f64 = (Calibrated, Between(0.0, 1e4)),
            /// Share of the hip and knee amplitudes at the first sample; the start-up ramp grows them
            /// linearly from it to 1 (assumed protocol; 0 = from zero). 0.6: from zero every
            /// configuration walked backwards at half amplitudes during the ramp before it turned
            /// forwards, where the start-ups that fell went wrong (docs/calibration.md).
            #[serde(default)]
            startup_amplitude_fraction: f64 = (Calibrated, Between(0.0, 1.0)),
            /// Encoder counts per joint revolution used to quantise measured angles (0 = ideal; SOLO:
            /// 20000 x 9).
            encoder_counts_per_joint_rev: f64 = (Protocol, Between(0.0, 1e9)),
            /// Start of the hip's low-gain window, as a fraction of its leg's oscillator cycle (0 at
            /// the CPG's phase 0); the window runs to `hip_low_gain_end_cycles`, across 1 if it ends
            /// before it starts; start = end: no window, the paper's controller.
            #[serde(default)]
            hip_low_gain_start_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// End of the hip's low-gain window, fraction of the cycle.
            #[serde(default)]
            hip_low_gain_end_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the hip's kp inside its window (1 = unchanged, 0 = no proportional current).
            #[serde(default = "one")]
            hip_low_gain_kp_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the hip's kd inside its window (1 = unchanged, 0 = no damping current).
            #[serde(default = "one")]
            hip_low_gain_kd_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Start of the knee's low-gain window, as a fraction of its leg's oscillator cycle; the
            /// window runs to `knee_low_gain_end_cycles`, across 1 if it ends before it starts;
            /// start = end: no window, the paper's controller.
            #[serde(default)]
            knee_low_gain_start_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// End of the knee's low-gain window, fraction of the cycle.
            #[serde(default)]
            knee_low_gain_end_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the knee's kp inside its window (1 = unchanged, 0 = no proportional current).
            #[serde(default = "one")]
            knee_low_gain_kp_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the knee's kd inside its window (1 = unchanged, 0 = no damping current).
            #[serde(default = "one")]
            knee_low_gain_kd_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Start of the hip's second low-gain window, fraction of the cycle (as the first; it may
            /// not overlap the first; start = end: none).
            #[serde(default)]
            hip_low_gain_2_start_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// End of the hip's second low-gain window, fraction of the cycle.
            #[serde(default)]
            hip_low_gain_2_end_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the hip's kp inside its second window.
            #[serde(default = "one")]
            hip_low_gain_2_kp_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the hip's kd inside its second window.
            #[serde(default = "one")]
            hip_low_gain_2_kd_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Start of the knee's second low-gain window, fraction of the cycle (as the first; it may
            /// not overlap the first; start = end: none).
            #[serde(default)]
            knee_low_gain_2_start_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// End of the knee's second low-gain window, fraction of the cycle.
            #[serde(default)]
            knee_low_gain_2_end_cycles: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the knee's kp inside its second window.
            #[serde(default = "one")]
            knee_low_gain_2_kp_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Factor on the knee's kd inside its second window.
            #[serde(default = "one")]
            knee_low_gain_2_kd_factor: f64 = (Protocol, Between(0.0, 1.0)),
            /// Length of the smooth (raised-cosine) change of the gains at each edge of a low-gain
            /// window, inside it, fraction of the cycle (0 = stepped gains).
            #[serde(default)]
            gain_transition_cycles: f64 = (Protocol, Between(0.0, 0.5)),
        }
        /// The simulation protocol: steps, duration, start state and the analysis window.
        protocol: ProtocolParams {
            /// Physics step; the controller period must be a whole multiple of it (0.5 ms: halving it
            /// changes speed and CoT by under 1 %: docs/results.md).
            physics_dt_s: f64 = (Protocol, Between(1e-6, 0.01)),
            /// Walk duration (paper: 120 s).
            duration_s: f64 = (Paper, Between(0.0, 1e6)),
            /// Start-up transient removed before analysis (paper: 120 s walk, steady 100 s kept).
            transient_s: f64 = (Paper, Between(0.0, 1e6)),
            /// Treadmill belt speed, belt surface moving backwards (0 = overground).
            belt_speed_mps: f64 = (Protocol, Between(-10.0, 10.0)),
            /// The robot has fallen when the hip drops below this height: legs collapsed (standing 0.35
            /// m, walking above 0.30 m; with its motors off the robot sits down to about 0.21 m).
            fall_hip_height_m: f64 = (Protocol, Between(0.0, 2.0)),
            /// Ankle angle at the start, both legs (assumed start state).
            initial_ankle_deg: f64 = (Assumed, Between(-90.0, 90.0)),
            /// Initial fore-aft trunk speed (assumed start state).
            initial_speed_mps: f64 = (Assumed, Between(-10.0, 10.0)),
            /// Height of the lowest contact point above the ground at the start.
            initial_clearance_m: f64 = (Protocol, Between(0.0, 1.0)),
            /// Controller samples between a measurement and its command reaching the motors (0 = at
            /// once, as the model's reference loop; a Jacobi co-simulation master imposes 1). Before
            /// the first command arrives, the first one is applied.
            command_latency_samples: f64 = (Protocol, Between(0.0, 1000.0)),
        }
    }
}

/// The default of a factor that leaves a value as it is.
fn one() -> f64 {
    1.0
}

impl Keyed for Config {
    fn keys() -> &'static [Key<Config>] {
        KEYS
    }

    fn validate(&self) -> Result<(), ConfigError> {
        Config::validate(self)
    }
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

impl Config {
    /// Checks every key against its range and the keys that depend on each other; the error lists
    /// every bad key.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let mut errors: Vec<(String, String)> =
            KEYS.iter().filter_map(|k| k.range.refuse((k.get)(self)).map(|why| (k.path.to_string(), why))).collect();
        self.check_together(&mut errors);
        if errors.is_empty() { Ok(()) } else { Err(ConfigError::OutOfRange(errors)) }
    }

    /// The checks of keys against each other: the sole's arc, each stop's min below its max, the
    /// hip's duty factor and steady part, the gain schedule's windows, the physics step dividing
    /// the controller period.
    fn check_together(&self, errors: &mut Vec<(String, String)>) {
        let mut fail = |key: &str, why: String| errors.push((key.to_string(), why));
        let b = &self.body;
        let half_sole = (b.heel_behind_ankle_m + b.ankle_to_toe_joint_m) / 2.0;
        if b.sole_radius_m > 0.0 && b.sole_radius_m < half_sole {
            let why = format!(
                "{} m: an arc through the heel and the toe joint needs at least half the sole, {half_sole} m (or 0: flat)",
                b.sole_radius_m
            );
            fail("body.sole_radius_m", why);
        }
        let st = &self.stops;
        for (name, lo, hi) in [
            ("stops.hip", st.hip_min_deg, st.hip_max_deg),
            ("stops.knee", st.knee_min_deg, st.knee_max_deg),
            ("stops.ankle", st.ankle_min_deg, st.ankle_max_deg),
            ("stops.toe", st.toe_min_deg, st.toe_max_deg),
        ] {
            if lo.is_finite() && hi.is_finite() && lo >= hi {
                fail(&format!("{name}_min_deg"), format!("{lo} must be below {name}_max_deg = {hi}"));
            }
        }
        let k = &self.controller;
        if k.hip_duty_factor.is_finite()
            && k.hip_swing_steady.is_finite()
            && k.hip_duty_factor + k.hip_swing_steady >= 1.0
        {
            let why = format!(
                "hip_duty_factor + hip_swing_steady = {} leaves no hip swing (must be < 1)",
                k.hip_duty_factor + k.hip_swing_steady
            );
            fail("controller.hip_swing_steady", why);
        }
        check_schedule(k, &mut fail);
        let p = &self.protocol;
        if p.command_latency_samples.fract() != 0.0 {
            fail("protocol.command_latency_samples", "must be a whole number of samples".into());
        }
        if p.physics_dt_s.is_finite() && k.rate_hz.is_finite() && p.physics_dt_s > 0.0 && k.rate_hz > 0.0 {
            let ratio = 1.0 / (k.rate_hz * p.physics_dt_s);
            if (ratio - ratio.round()).abs() > 1e-6 || ratio.round() < 1.0 {
                let why = format!(
                    "{} s does not divide the controller period 1/{} s into whole steps",
                    p.physics_dt_s, k.rate_hz
                );
                fail("protocol.physics_dt_s", why);
            }
        }
    }
}

impl ControllerParams {
    /// The gain schedule these keys describe: each joint's two windows and their transitions.
    pub fn gain_schedule(&self) -> GainSchedule {
        let window = |start, end, kp_factor, kd_factor| GainWindow { start, end, kp_factor, kd_factor };
        GainSchedule {
            hip: [
                window(
                    self.hip_low_gain_start_cycles,
                    self.hip_low_gain_end_cycles,
                    self.hip_low_gain_kp_factor,
                    self.hip_low_gain_kd_factor,
                ),
                window(
                    self.hip_low_gain_2_start_cycles,
                    self.hip_low_gain_2_end_cycles,
                    self.hip_low_gain_2_kp_factor,
                    self.hip_low_gain_2_kd_factor,
                ),
            ],
            knee: [
                window(
                    self.knee_low_gain_start_cycles,
                    self.knee_low_gain_end_cycles,
                    self.knee_low_gain_kp_factor,
                    self.knee_low_gain_kd_factor,
                ),
                window(
                    self.knee_low_gain_2_start_cycles,
                    self.knee_low_gain_2_end_cycles,
                    self.knee_low_gain_2_kp_factor,
                    self.knee_low_gain_2_kd_factor,
                ),
            ],
            transition: self.gain_transition_cycles,
        }
    }
}

/// The gain schedule's checks: each window at least as long as its two transitions, a joint's
/// second window apart from its first.
fn check_schedule(k: &ControllerParams, fail: &mut impl FnMut(&str, String)) {
    let schedule = k.gain_schedule();
    for (joint, windows) in [("hip", schedule.hip), ("knee", schedule.knee)] {
        for (n, w) in windows.iter().enumerate() {
            let length = window_length(w.start, w.end);
            let which = if n == 0 { "" } else { "2_" };
            if length > 0.0 && 2.0 * schedule.transition > length {
                let why = format!(
                    "the {joint}'s low-gain window is {length} cycles long, shorter than its two transitions of gain_transition_cycles = {}",
                    schedule.transition
                );
                fail(&format!("controller.{joint}_low_gain_{which}end_cycles"), why);
            }
        }
        let [a, b] = windows;
        if windows_overlap((a.start, a.end), (b.start, b.end)) {
            let why = format!(
                "the {joint}'s second low-gain window {}-{} overlaps its first {}-{} (fractions of the cycle)",
                b.start, b.end, a.start, a.end
            );
            fail(&format!("controller.{joint}_low_gain_2_start_cycles"), why);
        }
    }
}
