//! 2D inverse dynamics of one human leg from sagittal markers and a force plate (Winter 2005, as
//! GaitAnalysisToolKit's `leg2d.m` implements it): segment kinematics from marker pairs, then the
//! Newton-Euler equations of the foot, shank and thigh from the ground up, each segment's mass,
//! centre of mass and radius of gyration from Winter's anthropometric table.
//!
//! Outputs are in this project's sign conventions (`conventions`): hip and knee flexion and ankle
//! dorsiflexion positive, the ankle at 0 when the heel-to-fifth-metatarsal line is at right angles
//! to the knee-to-malleolus line. Moments and forces are per kg of body mass.

use super::filter;
use crate::analysis::resample;

/// Markers, in the order of the data's columns.
pub const MARKERS: [&str; 6] =
    ["shoulder", "greater trochanter", "lateral knee epicondyle", "lateral malleolus", "heel", "fifth metatarsal head"];
const SHOULDER: usize = 0;
const TROCHANTER: usize = 1;
const KNEE: usize = 2;
const MALLEOLUS: usize = 3;
const HEEL: usize = 4;
const TOE: usize = 5;

/// Gravity of the toolkit's analysis, m/s^2.
pub const GRAVITY: f64 = 9.81;

/// Winter's (2005) anthropometric table for the thigh, shank and foot (the toolkit's values): each
/// segment's mass as a fraction of body mass, its centre of mass as a fraction of its axis from the
/// proximal marker, and its radius of gyration about the centre of mass as a fraction of the axis
/// length. The foot's axis is the heel-to-toe line, parallel to the sole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anthropometry {
    pub mass_fraction: [f64; 3],
    pub com_fraction: [f64; 3],
    pub gyration_fraction: [f64; 3],
}

impl Anthropometry {
    /// Winter (2005), as GaitAnalysisToolKit's `leg2d.m` lists it: thigh, shank, foot.
    pub const WINTER: Anthropometry = Anthropometry {
        mass_fraction: [0.100, 0.0465, 0.0145],
        com_fraction: [0.433, 0.433, 0.500],
        gyration_fraction: [0.323, 0.302, 0.475],
    };
}

/// A segment: the markers that define its axis (proximal to distal) and the marker of its
/// proximal joint (for the trunk, whose proximal joint is not analysed: its proximal marker).
struct Segment {
    proximal: usize,
    distal: usize,
    joint: usize,
}

/// Head-arms-trunk, thigh, shank, foot.
const SEGMENTS: [Segment; 4] = [
    Segment { proximal: SHOULDER, distal: TROCHANTER, joint: SHOULDER },
    Segment { proximal: TROCHANTER, distal: KNEE, joint: TROCHANTER },
    Segment { proximal: KNEE, distal: MALLEOLUS, joint: KNEE },
    Segment { proximal: HEEL, distal: TOE, joint: MALLEOLUS },
];

/// One walk's raw data: sagittal markers and the force plate under the leg.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkerWalk {
    /// Sample times, s (strictly increasing).
    pub time_s: Vec<f64>,
    /// Each marker's position per sample, [x forward, y up] in m; NaN where the marker was not seen.
    pub markers: [Vec<[f64; 2]>; 6],
    /// The force plate's load on the foot per sample: Fx, Fy (N) and the moment Mz about the
    /// laboratory's origin (N m).
    pub plate: Vec<[f64; 3]>,
    pub body_mass_kg: f64,
}

/// Why a walk could not be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HumanDataError {
    #[error("the human data have {0} samples; at least 10 are needed")]
    TooShort(usize),
    #[error("the human data's time must increase strictly (sample {0})")]
    TimeNotIncreasing(usize),
    #[error("the human data's columns have different lengths ({0})")]
    Lengths(String),
    #[error("marker `{0}` is never seen")]
    MarkerMissing(&'static str),
    #[error("the force plate has a non-finite value at sample {0}")]
    PlateNotFinite(usize),
    #[error("body mass must be positive and finite (got {0} kg)")]
    BodyMass(f64),
    #[error("the human walk has no whole gait cycle on the force plate (two initial contacts)")]
    NoCycles,
    #[error("the human data's {0} are not finite within a gait cycle (a marker unseen at the data's edge?)")]
    NotFinite(&'static str),
}

/// Joint angles, rates and loads per sample: hip, knee, ankle in this project's conventions.
#[derive(Debug, Clone, PartialEq)]
pub struct InverseDynamics {
    pub time_s: Vec<f64>,
    pub angle_rad: [Vec<f64>; 3],
    pub rate_rad_per_s: [Vec<f64>; 3],
    /// The moment the proximal segment exerts on the distal one at the joint, positive in the
    /// direction of flexion / dorsiflexion, N m per kg of body mass.
    pub moment_nm_per_kg: [Vec<f64>; 3],
    /// The force on the distal segment at the joint, [x, y], N per kg of body mass.
    pub force_n_per_kg: [Vec<[f64; 2]>; 3],
    /// The filtered vertical ground force under the foot, N per kg of body mass.
    pub vertical_force_n_per_kg: Vec<f64>,
}

impl InverseDynamics {
    /// Joint power, moment times angular velocity, W per kg (the same in either sign convention).
    pub fn power_w_per_kg(&self, joint: usize) -> Vec<f64> {
        self.moment_nm_per_kg[joint].iter().zip(&self.rate_rad_per_s[joint]).map(|(m, w)| m * w).collect()
    }
}

fn check(walk: &MarkerWalk) -> Result<(), HumanDataError> {
    let n = walk.time_s.len();
    if n < 10 {
        return Err(HumanDataError::TooShort(n));
    }
    if let Some(i) = walk.time_s.windows(2).position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater)) {
        return Err(HumanDataError::TimeNotIncreasing(i + 1));
    }
    if walk.markers.iter().any(|m| m.len() != n) || walk.plate.len() != n {
        return Err(HumanDataError::Lengths(format!("time {n}, plate {}", walk.plate.len())));
    }
    for (m, name) in walk.markers.iter().zip(MARKERS) {
        if m.iter().filter(|p| p[0].is_finite() && p[1].is_finite()).count() < 2 {
            return Err(HumanDataError::MarkerMissing(name));
        }
    }
    if let Some(i) = walk.plate.iter().position(|p| p.iter().any(|v| !v.is_finite())) {
        return Err(HumanDataError::PlateNotFinite(i));
    }
    if !(walk.body_mass_kg.is_finite() && walk.body_mass_kg > 0.0) {
        return Err(HumanDataError::BodyMass(walk.body_mass_kg));
    }
    Ok(())
}

/// Linear interpolation of `(t, v)` at `at`, NaN outside `t`'s span (as Octave's `interp1`).
fn interpolate(t: &[f64], v: &[f64], at: &[f64]) -> Vec<f64> {
    let inside = resample::interpolate(t, v, at);
    at.iter().zip(inside).map(|(&x, y)| if x < t[0] || x > t[t.len() - 1] { f64::NAN } else { y }).collect()
}

/// A marker's filtered position, velocity and acceleration: [x, y] per sample.
struct MarkerMotion {
    pos: Vec<[f64; 2]>,
    vel: Vec<[f64; 2]>,
    acc: Vec<[f64; 2]>,
}

/// Filters the frames where the marker was seen, then interpolates over the gaps (after filtering).
fn marker_motion(time: &[f64], marker: &[[f64; 2]], cutoff_hz: f64) -> MarkerMotion {
    let seen: Vec<usize> = (0..time.len()).filter(|&k| marker[k][0].is_finite()).collect();
    let t: Vec<f64> = seen.iter().map(|&k| time[k]).collect();
    let rows: Vec<Vec<f64>> = seen.iter().map(|&k| marker[k].to_vec()).collect();
    let f = filter::dual_pass(&t, &rows, cutoff_hz);
    let resample = |rows: &[Vec<f64>]| -> Vec<[f64; 2]> {
        let x = interpolate(&t, &rows.iter().map(|r| r[0]).collect::<Vec<_>>(), time);
        let y = interpolate(&t, &rows.iter().map(|r| r[1]).collect::<Vec<_>>(), time);
        x.into_iter().zip(y).map(|(x, y)| [x, y]).collect()
    };
    MarkerMotion { pos: resample(&f.value), vel: resample(&f.rate), acc: resample(&f.acceleration) }
}

/// Removes jumps of more than pi between consecutive angles (Octave's `unwrap`).
fn unwrap(a: &mut [f64]) {
    let tau = std::f64::consts::TAU;
    let mut shift = 0.0;
    let mut previous = a.first().copied().unwrap_or(0.0);
    for v in a.iter_mut().skip(1) {
        let raw = *v;
        let d = raw - previous;
        if d.abs() > std::f64::consts::PI {
            shift += (d.abs() / tau).round() * tau * d.signum();
        }
        previous = raw;
        *v = raw - shift;
    }
}

/// A segment's kinematics per sample: centre of mass acceleration, axis angle and its rates.
struct SegmentMotion {
    com: Vec<[f64; 2]>,
    com_acc: Vec<[f64; 2]>,
    angle: Vec<f64>,
    rate: Vec<f64>,
    acc: Vec<f64>,
    length: f64,
}

/// The segment's kinematics, its centre of mass at `c` of its axis from the proximal marker.
fn segment_motion(s: &Segment, c: f64, m: &[MarkerMotion]) -> SegmentMotion {
    let (p, d) = (&m[s.proximal], &m[s.distal]);
    let n = p.pos.len();
    let mut out = SegmentMotion {
        com: Vec::with_capacity(n),
        com_acc: Vec::with_capacity(n),
        angle: Vec::with_capacity(n),
        rate: Vec::with_capacity(n),
        acc: Vec::with_capacity(n),
        length: 0.0,
    };
    let mut length_sum = 0.0;
    for k in 0..n {
        let r = [d.pos[k][0] - p.pos[k][0], d.pos[k][1] - p.pos[k][1]];
        let rd = [d.vel[k][0] - p.vel[k][0], d.vel[k][1] - p.vel[k][1]];
        let rdd = [d.acc[k][0] - p.acc[k][0], d.acc[k][1] - p.acc[k][1]];
        out.com.push([p.pos[k][0] + c * r[0], p.pos[k][1] + c * r[1]]);
        out.com_acc.push([p.acc[k][0] + c * rdd[0], p.acc[k][1] + c * rdd[1]]);
        out.angle.push(r[1].atan2(r[0]));
        let r2 = r[1] * r[1] + r[0] * r[0];
        let cross = r[0] * rd[1] - r[1] * rd[0];
        out.rate.push(cross / r2);
        out.acc.push((r[0] * rdd[1] - r[1] * rdd[0]) / r2 - 2.0 * cross * (r[1] * rd[1] + r[0] * rd[0]) / (r2 * r2));
        length_sum += r2.sqrt();
    }
    unwrap(&mut out.angle);
    out.length = length_sum / n as f64;
    out
}

/// Runs the 2D inverse dynamics of `walk` with markers and force plate low-pass filtered at
/// `cutoff_hz` (the toolkit's test: 6 Hz) and the segments of `body`.
pub fn inverse_dynamics(
    walk: &MarkerWalk,
    cutoff_hz: f64,
    body: &Anthropometry,
) -> Result<InverseDynamics, HumanDataError> {
    check(walk)?;
    let time = &walk.time_s;
    let n = time.len();
    let motion: Vec<MarkerMotion> = walk.markers.iter().map(|m| marker_motion(time, m, cutoff_hz)).collect();
    let plate_rows: Vec<Vec<f64>> =
        walk.plate.iter().map(|p| p.iter().map(|v| v / walk.body_mass_kg).collect()).collect();
    let plate = filter::dual_pass(time, &plate_rows, cutoff_hz).value;
    let seg: Vec<SegmentMotion> = SEGMENTS
        .iter()
        .enumerate()
        .map(|(i, s)| segment_motion(s, if i == 0 { 0.0 } else { body.com_fraction[i - 1] }, &motion))
        .collect();

    let mut out = InverseDynamics {
        time_s: time.clone(),
        angle_rad: Default::default(),
        rate_rad_per_s: Default::default(),
        moment_nm_per_kg: Default::default(),
        force_n_per_kg: Default::default(),
        vertical_force_n_per_kg: plate.iter().map(|p| p[1]).collect(),
    };
    // From the foot up: the load at each segment's distal joint is minus the proximal load of the
    // segment below it (for the foot: the force plate's, applied at the laboratory's origin).
    let mut proximal: Vec<([f64; 2], f64)> = vec![([0.0; 2], 0.0); n];
    for i in (1..SEGMENTS.len()).rev() {
        let s = &SEGMENTS[i];
        let g = &seg[i];
        let m = body.mass_fraction[i - 1];
        let inertia = m * (body.gyration_fraction[i - 1] * g.length).powi(2);
        // Toolkit convention: +1 where a positive joint angle turns the distal segment counterclockwise.
        let sign = if i == 1 { 1.0 } else { -1.0 };
        let j = i - 1;
        for k in 0..n {
            let joint = motion[s.joint].pos[k];
            let (px, py) = (joint[0] - g.com[k][0], joint[1] - g.com[k][1]);
            let ((dx, dy), (fdx, fdy), md) = if i + 1 < SEGMENTS.len() {
                let below = motion[SEGMENTS[i + 1].joint].pos[k];
                let (f, mp) = proximal[k];
                ((below[0] - g.com[k][0], below[1] - g.com[k][1]), (-f[0], -f[1]), -mp)
            } else {
                ((-g.com[k][0], -g.com[k][1]), (plate[k][0], plate[k][1]), plate[k][2])
            };
            let fpx = m * g.com_acc[k][0] - fdx;
            let fpy = m * g.com_acc[k][1] - fdy + m * GRAVITY;
            let mp = inertia * g.acc[k] - md - (dx * fdy - dy * fdx) - (px * fpy - py * fpx);
            proximal[k] = ([fpx, fpy], mp);
            let relative = g.angle[k] - seg[i - 1].angle[k];
            let rate = g.rate[k] - seg[i - 1].rate[k];
            // This project's conventions: the toolkit's hip and knee are ours; its ankle is
            // plantarflexion from the foot along the shank, ours dorsiflexion from right angles.
            let (angle, rate, moment) = if j == 2 {
                (relative - std::f64::consts::FRAC_PI_2, rate, -sign * mp)
            } else {
                (sign * relative, sign * rate, sign * mp)
            };
            out.angle_rad[j].push(angle);
            out.rate_rad_per_s[j].push(rate);
            out.moment_nm_per_kg[j].push(moment);
            out.force_n_per_kg[j].push([fpx, fpy]);
        }
    }
    Ok(out)
}
