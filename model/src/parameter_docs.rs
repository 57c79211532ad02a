//! What every configuration key means and where its value comes from. This table is the source:
//! docs/parameters.md is generated from it (`ecowalker figures --update docs/parameters.md`), the
//! FMUs' parameter descriptions and `ecowalker config --explain` read it, and the robustness set's
//! list of assumed values is checked against it.

use serde_json::Value;

use crate::presets;

/// Where a parameter's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// Reported by the paper (Kiss et al. 2022, Tables II-III and text, or its ODRI actuators' figures).
    Paper,
    /// Computed from the paper's segment length and weight ratios.
    Derived,
    /// Not reported; chosen by us (the calibrated ones by the search docs/calibration.md describes).
    Assumed,
    /// How a run is made, not a property of the robot.
    Protocol,
}

impl Source {
    pub fn name(self) -> &'static str {
        match self {
            Source::Paper => "paper",
            Source::Derived => "derived",
            Source::Assumed => "assumed",
            Source::Protocol => "protocol",
        }
    }
}

/// One configuration key's documentation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParameterDoc {
    /// `section.key`, as in the configuration files and `--set`.
    pub key: &'static str,
    pub source: Source,
    /// An assumed value chosen by the calibration search.
    pub calibrated: bool,
    /// What it is, with the reason for its value where it is not the paper's.
    pub meaning: &'static str,
}

impl ParameterDoc {
    /// "paper", "assumed", or "assumed, calibrated".
    pub fn source_text(&self) -> String {
        if self.calibrated { format!("{}, calibrated", self.source.name()) } else { self.source.name().to_string() }
    }
}

const fn p(key: &'static str, source: Source, meaning: &'static str) -> ParameterDoc {
    ParameterDoc { key, source, calibrated: false, meaning }
}

const fn calibrated(key: &'static str, meaning: &'static str) -> ParameterDoc {
    ParameterDoc { key, source: Source::Assumed, calibrated: true, meaning }
}

use Source::{Assumed, Derived, Paper, Protocol};

/// Every configuration key (but `name`), in the configuration's order.
pub const PARAMETERS: &[ParameterDoc] = &[
    p("body.trunk_mass_kg", Derived, "Trunk mass (derived: 9.42 foot units of 0.07845 kg)."),
    p("body.thigh_mass_kg", Derived, "Thigh mass, each leg (derived: 6.68 foot units; carries the knee motor)."),
    p(
        "body.shank_mass_kg",
        Assumed,
        "Shank mass, each leg (derived: 1.76 foot units; minus 0.085 kg without one tendon set, assumed).",
    ),
    p("body.foot_mass_kg", Derived, "Foot mass including the toe segment, each leg (derived: 1 foot unit)."),
    calibrated("body.toe_mass_fraction", "Share of the foot mass in the toe segment (assumed)."),
    p(
        "body.trunk_length_m",
        Derived,
        "Trunk length, hip to top (derived: 5.09 foot heights). Drawing only: trunk rotation is locked.",
    ),
    p("body.thigh_length_m", Paper, "Hip to knee (paper)."),
    p("body.shank_length_m", Paper, "Knee to ankle (paper)."),
    calibrated(
        "body.heel_behind_ankle_m",
        "Heel contact point behind the ankle, along the sole: the paper's l_heel = 48 mm read as the heel's lever (assumed, calibrated between 24 and 48 mm; docs/calibration.md).",
    ),
    calibrated(
        "body.ankle_to_toe_joint_m",
        "Ankle to toe joint along the sole: the 72 mm rear foot (the derived 96 mm foot less the paper's 24 mm toe) less the heel's lever (assumed, calibrated).",
    ),
    p("body.toe_length_m", Paper, "Toe joint to toe tip (paper: l_toe)."),
    p("body.ankle_height_m", Derived, "Ankle axis above the sole (derived: foot height 1 unit = 27.5 mm)."),
    calibrated(
        "body.sole_radius_m",
        "Radius of a rocker sole: a circular arc through the heel and the toe joint, bulging below them; its lowest point is the foot's contact from the heel to the toe joint (assumed; the paper gives the foot's lengths, not its shape; 0 = flat; fitted by the rocker searches of docs/calibration.md).",
    ),
    calibrated(
        "body.thigh_com_fraction",
        "Thigh centre of mass as a fraction of its length from the hip (assumed; 0.5 = uniform; the knee motor of a SOLO-style leg sits near the hip, which moves it up).",
    ),
    calibrated(
        "body.shank_com_fraction",
        "Shank centre of mass as a fraction of its length from the knee (assumed, calibrated; 0.5 = uniform).",
    ),
    p(
        "body.gyration_ratio",
        Assumed,
        "Radius of gyration about the centre of mass, as a fraction of segment length (assumed uniform rod: 1/sqrt(12)).",
    ),
    calibrated(
        "body.trunk_pitch_deg",
        "Pitch at which the boom locks the trunk, positive leaning forward (assumed; the hip angle is measured against the trunk axis, so this rotates the whole leg pattern).",
    ),
    calibrated(
        "body.boom_mass_x_kg",
        "Boom mass that moves with the trunk fore-aft (assumed; its weight is taken as counterbalanced).",
    ),
    p("body.boom_mass_z_kg", Assumed, "Boom mass that moves with the trunk up-down (assumed; weight counterbalanced)."),
    calibrated("body.boom_friction_x_ns_per_m", "Viscous friction of the boom's fore-aft slider (assumed)."),
    p("body.boom_friction_z_ns_per_m", Assumed, "Viscous friction of the boom's vertical guide (assumed)."),
    p("body.gravity_mps2", Paper, "Gravitational acceleration (paper: 9.81)."),
    p("springs.k_sol_n_per_mm", Paper, "Soleus spring stiffness (paper, Table II)."),
    p("springs.k_gas_n_per_mm", Paper, "Gastrocnemius spring stiffness (paper, Table II)."),
    p("springs.r_sol_m", Paper, "SOL pulley radius at the ankle (paper)."),
    p("springs.r_gas_ankle_m", Paper, "GAS pulley radius at the ankle (paper)."),
    p("springs.r_gas_knee_m", Paper, "GAS pulley radius at the knee (paper)."),
    p("springs.sol_rest_ankle_deg", Paper, "Ankle angle from which SOL is stretched (paper: max plantarflexion)."),
    p(
        "springs.gas_rest_ankle_deg",
        Paper,
        "Ankle angle at which GAS is at rest with the knee at `gas_rest_knee_deg` (paper).",
    ),
    calibrated(
        "springs.gas_rest_knee_deg",
        "Knee angle at which GAS is at rest with the ankle at `gas_rest_ankle_deg` (assumed, calibrated; 0 = straight knee).",
    ),
    p("springs.k_vas_n_per_mm", Paper, "Vasti spring stiffness (paper)."),
    p("springs.r_vas_m", Paper, "VAS pulley radius (paper)."),
    p("springs.vas_rest_knee_deg", Paper, "Knee angle from which VAS is stretched (paper: 0, straight)."),
    p("springs.k_toe_nmm_per_deg", Paper, "Rotational toe spring stiffness (paper)."),
    p("springs.toe_spring_rest_deg", Paper, "Toe angle from which the toe spring is loaded (paper: 15 deg)."),
    p("springs.k_toe_tendon_n_per_mm", Paper, "Toe tendon stiffness (paper: 60 N/mm, no spring)."),
    p("springs.toe_tendon_r_knee_m", Assumed, "Toe tendon effective radius at the knee (assumed)."),
    p("springs.toe_tendon_r_toe_m", Assumed, "Toe tendon effective radius at the toe joint (assumed)."),
    calibrated(
        "springs.toe_tendon_r_ankle_m",
        "Toe tendon effective radius at the ankle, which it crosses on the way from thigh to toe (assumed; dorsiflexion slackens it, so it lifts the foot in swing). 0 = routed through the axis.",
    ),
    p(
        "springs.toe_tendon_slack_knee_deg",
        Paper,
        "Knee flexion beyond which the toe tendon tightens with the ankle at 0 and the toe on its lower stop, where it rests in swing (paper: 20 deg).",
    ),
    p("stops.hip_min_deg", Assumed, "Hip extension limit (assumed)."),
    p("stops.hip_max_deg", Assumed, "Hip flexion limit (assumed)."),
    p("stops.knee_min_deg", Assumed, "Knee limit at full extension (assumed: straight)."),
    p("stops.knee_max_deg", Assumed, "Knee flexion limit (assumed)."),
    p("stops.ankle_min_deg", Paper, "Maximum plantarflexion (paper: -22)."),
    p("stops.ankle_max_deg", Paper, "Maximum dorsiflexion (paper: +15)."),
    p(
        "stops.toe_min_deg",
        Assumed,
        "Toe lower limit, where the unloaded toe rests and the toe tendon is mounted (assumed; 0 = in line with the foot).",
    ),
    p("stops.toe_max_deg", Paper, "Toe upper limit (paper: 45)."),
    calibrated("stops.stiffness_nm_per_rad", "Stop stiffness (assumed)."),
    p(
        "stops.damping_nms_per_rad",
        Assumed,
        "Stop damping, active only while the stop is penetrated, never pulling (assumed).",
    ),
    calibrated(
        "stops.actuated_joint_damping_nms_per_rad",
        "Viscous joint friction of the hip and knee, joint side, including the transmission (assumed).",
    ),
    calibrated(
        "stops.ankle_damping_nms_per_rad",
        "Viscous joint friction of the passive ankle, with the bearing and the tendons' sliding (assumed, calibrated; it damps the unloaded foot's swing ringing).",
    ),
    p("stops.toe_damping_nms_per_rad", Assumed, "Viscous joint friction of the passive toe (assumed)."),
    calibrated("contact.stiffness_n_per_m", "Normal stiffness per contact point: sole and belt compliance (assumed)."),
    calibrated(
        "contact.damping_ns_per_m",
        "Normal damping per contact point; the normal force is clipped at zero so it never pulls (assumed).",
    ),
    p(
        "contact.friction_coefficient",
        Assumed,
        "Coulomb friction coefficient sole-belt (assumed: a rubber sole on a treadmill belt, 0.8; the model walks from 0.5 to 1.2, `ecowalker robustness`).",
    ),
    p(
        "contact.friction_regularisation_mps",
        Assumed,
        "Slip speed at which regularised friction reaches 71 % of its Coulomb value (assumed).",
    ),
    p("motor.torque_constant_nm_per_a", Paper, "Motor torque constant, motor side (paper / ODRI)."),
    p("motor.gear_ratio", Paper, "Belt transmission ratio (paper)."),
    p("motor.current_limit_a", Paper, "Current saturation of the driver (ODRI default)."),
    p("motor.phase_resistance_ohm", Paper, "Phase resistance (ODRI)."),
    p("motor.bus_voltage_v", Paper, "Bus voltage (ODRI)."),
    calibrated(
        "motor.rotor_inertia_kgm2",
        "Rotor inertia, motor side; reflected to the joint times gear_ratio squared (assumed).",
    ),
    p(
        "motor.back_emf_limit",
        Derived,
        "Limit the current by the voltage left over after back-EMF (derived from kt and the bus voltage).",
    ),
    p("motor.standby_power_w", Paper, "Standby power of the drivers and master board (paper: about 9 W)."),
    p("controller.rate_hz", Protocol, "Controller sampling rate (1 kHz, the master board's loop)."),
    p("controller.frequency_hz", Paper, "Gait frequency f (paper, Table III)."),
    p("controller.hip_duty_factor", Paper, "Hip duty factor D_hip (paper, Table III)."),
    p("controller.knee_duty_factor", Paper, "Knee duty factor D_knee (paper, Table III)."),
    p("controller.hip_amplitude_deg", Paper, "Hip amplitude (paper, Table III)."),
    p("controller.knee_amplitude_deg", Paper, "Knee amplitude (paper, Table III)."),
    p("controller.hip_offset_deg", Paper, "Hip offset (paper, Table III)."),
    p("controller.knee_offset_deg", Paper, "Knee offset (paper, Table III)."),
    p("controller.hip_swing_steady", Paper, "Hip swing steady phi_hip, fraction of a cycle (paper, Table III)."),
    p("controller.coupling_per_s", Paper, "Coupling constant alpha_dyn of the oscillator network, 1/s (paper: 5)."),
    p(
        "controller.phase_difference_cycles",
        Paper,
        "Desired phase difference between the legs, in cycles (paper: pi = 0.5 cycle).",
    ),
    p(
        "controller.left_initial_phase_cycles",
        Assumed,
        "Initial oscillator phase of the left leg, in cycles (assumed start state).",
    ),
    p(
        "controller.right_initial_phase_cycles",
        Assumed,
        "Initial oscillator phase of the right leg, in cycles (assumed start state).",
    ),
    p("controller.hip_kp_a_per_rad", Assumed, "Hip PD proportional gain (paper: 30; unit assumed A/rad)."),
    p("controller.hip_kd_as_per_rad", Assumed, "Hip PD derivative gain (paper: 0.2; unit assumed A s/rad)."),
    p("controller.knee_kp_a_per_rad", Paper, "Knee PD proportional gain (paper: 15)."),
    p("controller.knee_kd_as_per_rad", Paper, "Knee PD derivative gain (paper: 0.2)."),
    calibrated(
        "controller.startup_ramp_s",
        "Start-up ramp: the hip and knee amplitudes grow linearly to their values over this time, from `startup_amplitude_fraction` of them (assumed protocol; 0 = full amplitudes from the first sample). The paper does not say how walks started; from rest, full amplitudes make the robot trip in its first steps. 12 s: longer ramps leave fewer falls in the start-up (docs/calibration.md); the steady gait after the protocol's 20 s transient is the same.",
    ),
    calibrated(
        "controller.startup_amplitude_fraction",
        "Share of the hip and knee amplitudes at the first sample; the start-up ramp grows them linearly from it to 1 (assumed protocol; 0 = from zero). 0.6: from zero every configuration walked backwards at half amplitudes during the ramp before it turned forwards, where the start-ups that fell went wrong (docs/calibration.md).",
    ),
    p(
        "controller.encoder_counts_per_joint_rev",
        Protocol,
        "Encoder counts per joint revolution used to quantise measured angles (0 = ideal; SOLO: 20000 x 9).",
    ),
    p(
        "protocol.physics_dt_s",
        Protocol,
        "Physics step; the controller period must be a whole multiple of it (0.5 ms: halving it changes speed and CoT by under 1 %: docs/results.md).",
    ),
    p("protocol.duration_s", Paper, "Walk duration (paper: 120 s)."),
    p(
        "protocol.transient_s",
        Paper,
        "Start-up transient removed before analysis (paper: 120 s walk, steady 100 s kept).",
    ),
    p("protocol.belt_speed_mps", Protocol, "Treadmill belt speed, belt surface moving backwards (0 = overground)."),
    p(
        "protocol.fall_hip_height_m",
        Protocol,
        "The robot has fallen when the hip drops below this height: legs collapsed (standing 0.35 m, walking above 0.30 m; with its motors off the robot sits down to about 0.21 m).",
    ),
    p("protocol.initial_ankle_deg", Assumed, "Ankle angle at the start, both legs (assumed start state)."),
    p("protocol.initial_speed_mps", Assumed, "Initial fore-aft trunk speed (assumed start state)."),
    p("protocol.initial_clearance_m", Protocol, "Height of the lowest contact point above the ground at the start."),
    p(
        "protocol.command_latency_samples",
        Protocol,
        "Controller samples between a measurement and its command reaching the motors (0 = at once, as the model's reference loop; a Jacobi co-simulation master imposes 1). Before the first command arrives, the first one is applied.",
    ),
];

/// The documentation of `key` (`section.key`).
pub fn doc(key: &str) -> Option<&'static ParameterDoc> {
    PARAMETERS.iter().find(|d| d.key == key)
}

/// Every numeric or boolean key of a configuration as JSON, with its value (in key order).
pub fn leaves(config: &Value) -> Vec<(String, Value)> {
    fn walk(v: &Value, prefix: &str, out: &mut Vec<(String, Value)>) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    let p = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                    walk(x, &p, out);
                }
            }
            Value::String(_) => {}
            _ => out.push((prefix.to_string(), v.clone())),
        }
    }
    let mut out = Vec::new();
    walk(config, "", &mut out);
    out
}

/// The Markdown table of docs/parameters.md: every key with its value in the three paper
/// configurations, its source and its meaning, in the table's order (the configuration's); a key
/// without documentation comes last and says so.
pub fn markdown_table() -> String {
    let values: Vec<Vec<(String, Value)>> = presets::PRESET_NAMES
        .iter()
        .map(|n| {
            let config = presets::preset(n).expect("the built-in configurations are valid");
            leaves(&serde_json::to_value(config).expect("a configuration serialises"))
        })
        .collect();
    let value = |preset: usize, key: &str| {
        values[preset].iter().find(|(k, _)| k == key).map_or("-".to_string(), |(_, v)| v.to_string())
    };
    let undocumented = values[0].iter().map(|(k, _)| k.as_str()).filter(|k| doc(k).is_none());
    let keys: Vec<&str> = PARAMETERS.iter().map(|d| d.key).chain(undocumented).collect();
    let mut out =
        format!("| key | {} | source | meaning |\n|---|---|---|---|---|---|\n", presets::PRESET_NAMES.join(" | "));
    for key in keys {
        let cells: Vec<String> = (0..values.len()).map(|i| value(i, key)).collect();
        let (source, meaning) = match doc(key) {
            Some(d) if d.calibrated => (format!("{}, *calibrated*", d.source.name()), d.meaning),
            Some(d) => (d.source.name().to_string(), d.meaning),
            None => ("-".to_string(), "(undocumented)"),
        };
        out.push_str(&format!("| `{key}` | {} | {source} | {meaning} |\n", cells.join(" | ")));
    }
    out
}
