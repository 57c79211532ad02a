//! The static model: every parameter in SI, derived once from a validated [`Config`].
//! Nothing here changes while a simulation runs (MuJoCo's `mjModel`).

use crate::config::Config;
use crate::conventions::NQ;
use crate::units;

/// Per-leg segment data in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Segments {
    pub thigh_mass: f64,
    pub shank_mass: f64,
    pub foot_mass: f64,
    pub toe_mass: f64,
    pub thigh_inertia: f64,
    pub shank_inertia: f64,
    pub foot_inertia: f64,
    pub toe_inertia: f64,
    pub thigh_length: f64,
    pub shank_length: f64,
    pub toe_length: f64,
    pub thigh_com_fraction: f64,
    pub shank_com_fraction: f64,
    /// Points in the foot frame (forward, up) relative to the ankle, m.
    pub heel: [f64; 2],
    pub toe_joint: [f64; 2],
    pub foot_com: [f64; 2],
    /// The rocker sole through the heel and the toe joint (radius 0: flat): its radius, m; its
    /// centre in the foot frame, m; and half its chord over the radius (the sine of half its arc).
    pub sole_radius: f64,
    pub sole_centre: [f64; 2],
    pub sole_half_arc_sine: f64,
}

impl Segments {
    /// The sole is a rocker (`sole_radius` > 0): the heel's contact point rolls along it and the toe
    /// joint has no contact of its own.
    #[inline]
    pub fn is_rocker(&self) -> bool {
        self.sole_radius > 0.0
    }
}

/// How a leg's mass is distributed along its chain of segments (derived from [`Segments`]): what
/// the closed-form mass matrix and forces of `dynamics` need (docs/model.md#equations-of-motion).
///
/// Segment k carries the bodies b from k down to the toe; body b's position from the hip is the sum
/// of one vector per segment it hangs from, `c_bk` (the whole segment, or up to b's centre of mass on b's
/// own segment). `D_k = sum_b m_b c_bk` is a fixed length along the segment for the thigh, shank and
/// toe, and a fixed vector in the foot's frame for the foot.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// `|D_k|` of the thigh, shank and toe (entry 2, the foot's, is unused: see `foot_moment`), kg m.
    pub moment: [f64; 4],
    /// `D_foot` in the foot's frame (forward, up) from the ankle, kg m.
    pub foot_moment: [f64; 2],
    /// `sum_b m_b |c_bk|^2 + I_k`: the diagonal of the mass matrix over absolute segment angles, kg m^2.
    pub inertia: [f64; 4],
    /// Mass of one leg, kg.
    pub leg_mass: f64,
}

impl Chain {
    pub fn of(seg: &Segments) -> Self {
        let norm2 = |p: [f64; 2]| p[0] * p[0] + p[1] * p[1];
        let (lt, ls) = (seg.thigh_length, seg.shank_length);
        let (ct, cs, ctoe) = (seg.thigh_com_fraction * lt, seg.shank_com_fraction * ls, seg.toe_length / 2.0);
        let below_thigh = seg.shank_mass + seg.foot_mass + seg.toe_mass;
        let below_shank = seg.foot_mass + seg.toe_mass;
        Chain {
            moment: [
                seg.thigh_mass * ct + below_thigh * lt,
                seg.shank_mass * cs + below_shank * ls,
                0.0,
                seg.toe_mass * ctoe,
            ],
            foot_moment: [0, 1].map(|i| seg.foot_mass * seg.foot_com[i] + seg.toe_mass * seg.toe_joint[i]),
            inertia: [
                seg.thigh_mass * ct * ct + below_thigh * lt * lt + seg.thigh_inertia,
                seg.shank_mass * cs * cs + below_shank * ls * ls + seg.shank_inertia,
                seg.foot_mass * norm2(seg.foot_com) + seg.toe_mass * norm2(seg.toe_joint) + seg.foot_inertia,
                seg.toe_mass * ctoe * ctoe + seg.toe_inertia,
            ],
            leg_mass: seg.thigh_mass + below_thigh,
        }
    }
}

/// Spring-tendons in SI (N/m, m, rad, N m/rad).
#[derive(Debug, Clone, PartialEq)]
pub struct Springs {
    pub k_sol: f64,
    pub k_gas: f64,
    pub r_sol: f64,
    pub r_gas_ankle: f64,
    pub r_gas_knee: f64,
    pub sol_rest_ankle: f64,
    pub gas_rest_ankle: f64,
    pub gas_rest_knee: f64,
    pub k_vas: f64,
    pub r_vas: f64,
    pub vas_rest_knee: f64,
    pub k_toe: f64,
    pub toe_rest: f64,
    pub k_toe_tendon: f64,
    pub toe_tendon_r_knee: f64,
    pub toe_tendon_r_toe: f64,
    pub toe_tendon_r_ankle: f64,
    pub toe_tendon_slack_knee: f64,
}

/// Motor and driver model in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Motor {
    pub kt: f64,
    pub gear: f64,
    pub current_limit: f64,
    pub resistance: f64,
    /// `1 / resistance`, S (the back-EMF limit divides by the resistance every physics step).
    pub conductance: f64,
    /// Largest phase voltage the driver can apply (space-vector modulation: bus / sqrt 3), V.
    pub voltage_limit: f64,
    /// Back-EMF constant, phase peak, V s/rad (kt / 1.5 for amplitude-invariant FOC).
    pub back_emf_constant: f64,
    pub back_emf_limit: bool,
    pub standby_power: f64,
    /// Rotor inertia reflected to the joint, kg m^2.
    pub armature: f64,
}

/// The whole static model.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub config: Config,
    pub seg: Segments,
    pub chain: Chain,
    pub springs: Springs,
    pub motor: Motor,
    pub trunk_mass: f64,
    /// Translational inertia of the trunk and the boom in x and z, kg (the dynamics adds the legs').
    pub mass_x: f64,
    pub mass_z: f64,
    pub pitch: f64,
    pub gravity: f64,
    /// Joint ranges (hip, knee, ankle, toe), rad.
    pub joint_min: [f64; 4],
    pub joint_max: [f64; 4],
    pub stop_stiffness: f64,
    pub stop_damping: f64,
    /// Viscous friction coefficient per generalised coordinate, `f_i = -d_i q'_i` (the boom on x and
    /// z, N s/m; the joints, N m s/rad).
    pub viscous_friction: [f64; NQ],
    pub contact_stiffness: f64,
    pub contact_damping: f64,
    pub friction: f64,
    pub friction_velocity: f64,
    pub dt: f64,
    pub control_period: f64,
    pub substeps: usize,
}

impl Segments {
    /// The segments' masses, inertias and geometry in SI from the configuration's body.
    fn of(b: &crate::config::BodyParams) -> Self {
        let g = b.gyration_ratio;
        let toe_mass = b.foot_mass_kg * b.toe_mass_fraction;
        let foot_mass = b.foot_mass_kg - toe_mass;
        let foot_len = b.heel_behind_ankle_m + b.ankle_to_toe_joint_m;
        // Midway between the heel and the toe joint, along the sole.
        let mid_sole = (b.ankle_to_toe_joint_m - b.heel_behind_ankle_m) / 2.0;
        Segments {
            thigh_mass: b.thigh_mass_kg,
            shank_mass: b.shank_mass_kg,
            foot_mass,
            toe_mass,
            thigh_inertia: b.thigh_mass_kg * (g * b.thigh_length_m).powi(2),
            shank_inertia: b.shank_mass_kg * (g * b.shank_length_m).powi(2),
            foot_inertia: foot_mass * g * g * (foot_len.powi(2) + b.ankle_height_m.powi(2)),
            toe_inertia: toe_mass * (g * b.toe_length_m).powi(2),
            thigh_length: b.thigh_length_m,
            shank_length: b.shank_length_m,
            toe_length: b.toe_length_m,
            thigh_com_fraction: b.thigh_com_fraction,
            shank_com_fraction: b.shank_com_fraction,
            heel: [-b.heel_behind_ankle_m, -b.ankle_height_m],
            toe_joint: [b.ankle_to_toe_joint_m, -b.ankle_height_m],
            foot_com: [mid_sole, -b.ankle_height_m / 2.0],
            sole_radius: b.sole_radius_m,
            sole_centre: [
                mid_sole,
                -b.ankle_height_m + (b.sole_radius_m.powi(2) - (foot_len / 2.0).powi(2)).max(0.0).sqrt(),
            ],
            sole_half_arc_sine: if b.sole_radius_m > 0.0 { foot_len / 2.0 / b.sole_radius_m } else { 0.0 },
        }
    }
}

impl Springs {
    /// The spring-tendons in SI from the configuration's springs.
    fn of(s: &crate::config::SpringParams) -> Self {
        Springs {
            k_sol: units::n_per_mm(s.k_sol_n_per_mm),
            k_gas: units::n_per_mm(s.k_gas_n_per_mm),
            r_sol: s.r_sol_m,
            r_gas_ankle: s.r_gas_ankle_m,
            r_gas_knee: s.r_gas_knee_m,
            sol_rest_ankle: s.sol_rest_ankle_deg.to_radians(),
            gas_rest_ankle: s.gas_rest_ankle_deg.to_radians(),
            gas_rest_knee: s.gas_rest_knee_deg.to_radians(),
            k_vas: units::n_per_mm(s.k_vas_n_per_mm),
            r_vas: s.r_vas_m,
            vas_rest_knee: s.vas_rest_knee_deg.to_radians(),
            // N mm / deg -> N m / rad
            k_toe: units::nmm_per_deg(s.k_toe_nmm_per_deg),
            toe_rest: s.toe_spring_rest_deg.to_radians(),
            k_toe_tendon: units::n_per_mm(s.k_toe_tendon_n_per_mm),
            toe_tendon_r_knee: s.toe_tendon_r_knee_m,
            toe_tendon_r_toe: s.toe_tendon_r_toe_m,
            toe_tendon_r_ankle: s.toe_tendon_r_ankle_m,
            toe_tendon_slack_knee: s.toe_tendon_slack_knee_deg.to_radians(),
        }
    }
}

impl Motor {
    /// The actuator in SI from the configuration's motor.
    fn of(m: &crate::config::MotorParams) -> Self {
        Motor {
            kt: m.torque_constant_nm_per_a,
            gear: m.gear_ratio,
            current_limit: m.current_limit_a,
            resistance: m.phase_resistance_ohm,
            conductance: 1.0 / m.phase_resistance_ohm,
            voltage_limit: m.bus_voltage_v / 3f64.sqrt(),
            back_emf_constant: m.torque_constant_nm_per_a / 1.5,
            back_emf_limit: m.back_emf_limit,
            standby_power: m.standby_power_w,
            armature: m.rotor_inertia_kgm2 * m.gear_ratio * m.gear_ratio,
        }
    }
}

impl Model {
    /// Builds the model from a configuration (validate it first: [`Config::validate`]).
    pub fn from_config(c: &Config) -> Self {
        let b = &c.body;
        let seg = Segments::of(b);
        let springs = Springs::of(&c.springs);
        let motor = Motor::of(&c.motor);
        let st = &c.stops;
        let ranges = st.ranges_rad();
        let control_period = 1.0 / c.controller.rate_hz;
        let substeps = (control_period / c.protocol.physics_dt_s).round().max(1.0) as usize;
        let joint_damping = [
            st.actuated_joint_damping_nms_per_rad,
            st.actuated_joint_damping_nms_per_rad,
            st.ankle_damping_nms_per_rad,
            st.toe_damping_nms_per_rad,
        ];
        let boom_friction = [b.boom_friction_x_ns_per_m, b.boom_friction_z_ns_per_m];
        let mut viscous_friction = [0.0; NQ];
        viscous_friction[..2].copy_from_slice(&boom_friction);
        viscous_friction[2..6].copy_from_slice(&joint_damping);
        viscous_friction[6..].copy_from_slice(&joint_damping);
        Model {
            chain: Chain::of(&seg),
            seg,
            springs,
            motor,
            trunk_mass: b.trunk_mass_kg,
            mass_x: b.trunk_mass_kg + b.boom_mass_x_kg,
            mass_z: b.trunk_mass_kg + b.boom_mass_z_kg,
            pitch: b.trunk_pitch_deg.to_radians(),
            gravity: b.gravity_mps2,
            joint_min: ranges.map(|r| r.0),
            joint_max: ranges.map(|r| r.1),
            stop_stiffness: st.stiffness_nm_per_rad,
            stop_damping: st.damping_nms_per_rad,
            viscous_friction,
            contact_stiffness: c.contact.stiffness_n_per_m,
            contact_damping: c.contact.damping_ns_per_m,
            friction: c.contact.friction_coefficient,
            friction_velocity: c.contact.friction_regularisation_mps,
            dt: control_period / substeps as f64,
            control_period,
            substeps,
            config: c.clone(),
        }
    }

    /// Mass of the robot (trunk and both legs, without the boom), kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.trunk_mass + 2.0 * (self.seg.thigh_mass + self.seg.shank_mass + self.seg.foot_mass + self.seg.toe_mass)
    }
}
