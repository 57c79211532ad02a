//! The one place that defines coordinates and sign conventions (the paper's figures: flexion and dorsiflexion positive).
//!
//! The plane is the robot's sagittal plane seen from its right side: `x` forward (walking direction),
//! `z` up. Joint angles, in radians:
//! - hip: positive = flexion (thigh forward of the trunk axis), measured against the trunk;
//! - knee: positive = flexion, 0 = straight;
//! - ankle: positive = dorsiflexion (toes towards the shin), 0 = foot at right angles to the shank;
//! - toe: positive = toe extension (toe segment bent up against the foot), 0 = in line with the foot.
//!
//! Absolute segment angles are measured from the downward vertical, positive when the segment's
//! distal end points forward. With the trunk locked at pitch `p` (positive leaning forward):
//! `a_thigh = hip - p`, `a_shank = a_thigh - knee`, `a_foot = a_shank + pi/2 + ankle` (the foot's
//! forward direction), `a_toe = a_foot + toe`. Unit direction of an absolute angle: `(sin a, -cos a)`.

/// Number of generalised coordinates: trunk x, z, and per leg hip, knee, ankle, toe.
pub const NQ: usize = 10;
/// A vector over the generalised coordinates (positions, velocities, forces), in the order above.
pub type VecN = nalgebra::SVector<f64, NQ>;
/// Index of the trunk's fore-aft position (hip joint), m.
pub const X: usize = 0;
/// Index of the trunk's height (hip joint above the ground), m.
pub const Z: usize = 1;

/// A leg.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];
    pub fn index(self) -> usize {
        self as usize
    }
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// A joint of one leg.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Joint {
    Hip,
    Knee,
    Ankle,
    Toe,
}

impl Joint {
    pub const ALL: [Joint; 4] = [Joint::Hip, Joint::Knee, Joint::Ankle, Joint::Toe];
    pub fn index(self) -> usize {
        self as usize
    }
    pub fn name(self) -> &'static str {
        match self {
            Joint::Hip => "hip",
            Joint::Knee => "knee",
            Joint::Ankle => "ankle",
            Joint::Toe => "toe",
        }
    }
}

/// Index of a joint in the generalised coordinates.
pub const fn q_index(side: Side, joint: Joint) -> usize {
    2 + 4 * side as usize + joint as usize
}

/// The actuated joints in motor order: left hip, left knee, right hip, right knee.
pub const MOTORS: [(Side, Joint); 4] =
    [(Side::Left, Joint::Hip), (Side::Left, Joint::Knee), (Side::Right, Joint::Hip), (Side::Right, Joint::Knee)];

/// How each segment's absolute angle depends on (hip, knee, ankle, toe): rows thigh, shank, foot, toe.
pub const SEGMENT_ANGLE_ROWS: [[f64; 4]; 4] =
    [[1.0, 0.0, 0.0, 0.0], [1.0, -1.0, 0.0, 0.0], [1.0, -1.0, 1.0, 0.0], [1.0, -1.0, 1.0, 1.0]];

/// Absolute segment angles (thigh, shank, foot, toe) from the joint angles and the trunk pitch.
pub fn segment_angles(pitch: f64, joints: [f64; 4]) -> [f64; 4] {
    let thigh = joints[0] - pitch;
    let shank = thigh - joints[1];
    let foot = shank + std::f64::consts::FRAC_PI_2 + joints[2];
    [thigh, shank, foot, foot + joints[3]]
}
