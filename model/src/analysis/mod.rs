//! Gait analysis as the paper's Methods define it, on any recording with the standard columns
//! (simulated or from the real robot): uniform 1 kHz grid, start-up transient removed, cycles from
//! touch-down, mean ± SD over cycles on 0-100 %, toe-off, ankle power amplification, speed, cost of
//! transport (total and net positive power), cadence, stride length and the timing of power peaks.
//!
//! Both legs are analysed, each over its own cycles; the summary's gait figures are those of both
//! legs' cycles pooled (the paper-style table), each leg's are in [`Summary::legs`], and
//! [`Summary::symmetry_index_percent`] compares them. Ankle power is the paper's formula evaluated on
//! the recorded angles, with the ankle velocity differentiated from the ankle angle (as from real
//! encoders). The amplification is push-off over the storage peak in stance (`cycle_figures`); the swing's
//! ankle power is reported apart. With ground forces and foot heights in the recording, the swing
//! clearance of each foot is measured (`clearance`).

pub mod clearance;
pub mod cycle_figures;
pub mod cycles;
pub mod resample;
pub mod step_transition;

use serde::{Deserialize, Serialize};

use crate::conventions::{Joint, MOTORS, Side};
use crate::error::AnalysisError;
use crate::physics::passive;
use crate::physics::static_model::Model;
use crate::recording::{Recording, channels};
pub use clearance::SwingClearance;
pub use step_transition::StepTransition;

/// Analysis grid, Hz (the paper's interpolation rate).
pub const GRID_HZ: f64 = 1000.0;
/// Points of a normalised cycle (0, 1, ..., 100 %).
pub const CYCLE_POINTS: usize = 101;
/// Share of the ankle's range (5th to 95th percentile) that a dorsiflexion must rise to count as the
/// stance's: small bumps of the unloaded ankle in swing (a few degrees as the knee extends) do not.
const TOUCH_DOWN_RISE_OF_RANGE: f64 = 0.25;
/// Cycles shorter or longer than this factor of the median are dropped as mis-detections.
const CYCLE_TOLERANCE: f64 = 0.5;
/// Toe-off is where the foot's vertical force drops below this share of the body weight.
pub const TOE_OFF_SHARE_OF_WEIGHT: f64 = 0.02;
/// A foot lands with the first contact after its knee's swing peak that carries this share of the
/// body weight (a scuff of the swing foot carries a few percent).
const LANDING_SHARE_OF_WEIGHT: f64 = 0.25;
/// ... within this time of the contact's start, s.
const LANDING_RISE_S: f64 = 0.02;

/// The paper's measures of one walk. The gait figures (stride, toe-off, power peaks, coordination)
/// are those of both legs' cycles pooled; speed and power are the whole robot's over the left leg's
/// whole cycles.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Summary {
    pub speed_mps: f64,
    /// Cost of transport of the mean positive power including standby (`power_source`'s).
    pub cot_total: f64,
    /// ... of the mean positive power less the standby.
    pub cot_net: f64,
    /// Where `cot_total`, `cot_net` and `mean_power_w` come from.
    pub power_source: PowerSource,
    /// The motor-equation figures (each motor's electrical power from its current and rate), also
    /// when a measured bus power is the headline.
    pub motor_equation: MotorEquation,
    /// Push-off peak over |storage peak| of the pooled averaged ankle power (the paper's Fig. 3).
    pub ankle_power_amplification: f64,
    /// Mean total positive electrical power including standby (`power_source`'s), W.
    pub mean_power_w: f64,
    /// Mean positive electrical power of the four motors, W.
    pub mean_motor_power_w: f64,
    /// Strides (cycles of the left leg) in the analysed window.
    pub cycles: usize,
    pub stride_time_s: f64,
    pub stride_length_m: f64,
    pub cadence_steps_per_min: f64,
    pub toe_off_percent: f64,
    /// Push-off: the largest ankle power in stance, W, and where in the cycle, %.
    pub positive_ankle_power_peak_w: f64,
    pub positive_ankle_power_peak_percent: f64,
    /// Storage: the most negative ankle power in stance before push-off, W, and where, %.
    pub negative_ankle_power_peak_w: f64,
    pub negative_ankle_power_peak_percent: f64,
    /// The largest |ankle power| in swing (the unloaded foot ringing on its springs and stops), W,
    /// and where, %: reported apart, never part of the amplification.
    pub swing_ankle_power_peak_w: f64,
    pub swing_ankle_power_peak_percent: f64,
    /// Knee flexion when the ankle push-off starts (where the ankle leaves its peak dorsiflexion in
    /// stance: the end of the plateau when it rests on its stop), deg.
    pub knee_at_push_off_start_deg: f64,
    /// Ankle dorsiflexion when the knee starts flexing in late stance (the knee's last stance
    /// minimum before toe-off), deg.
    pub ankle_at_knee_flexion_start_deg: f64,
    /// Gait events, % of the cycle (from its touch-down): the ankle's plantarflexion onset and the
    /// knee's flexion onset (of the averaged cycle, as the two figures above), the other foot's
    /// touch-down (mean over cycles; toe-off is `toe_off_percent`).
    #[serde(default)]
    pub ankle_plantarflexion_onset_percent: f64,
    #[serde(default)]
    pub knee_flexion_onset_percent: f64,
    #[serde(default)]
    pub other_touch_down_percent: f64,
    /// How much further the ankle dorsiflexes after the knee starts flexing (as in
    /// `cycle_figures`), deg.
    #[serde(default)]
    pub ankle_dorsiflexion_after_knee_flexion_deg: f64,
    /// The step-to-step transition, both legs pooled (`None` without the trunk's and the joints'
    /// velocities in the recording).
    #[serde(default)]
    pub step_transition: Option<StepTransition>,
    /// Both feet's swing clearance (`None` without ground forces in the recording).
    pub swing_clearance: Option<SwingClearance>,
    /// Each leg's own figures: left, right.
    pub legs: [LegSummary; 2],
    /// Left against right.
    pub symmetry_index_percent: Symmetry,
    /// Start and end of the analysed window, s.
    pub window_s: [f64; 2],
    /// Against a human reference walk, when one was given (`human::human_likeness`; the analysis
    /// itself leaves it `None`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub human_likeness: Option<HumanLikeness>,
}

/// The human-likeness of one walk (computed by `human::human_likeness` against a reference).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HumanLikeness {
    /// RMS over the cycle (101 points) of robot minus human mean curve, deg.
    pub hip_rms_deg: f64,
    pub knee_rms_deg: f64,
    pub ankle_rms_deg: f64,
    /// RMS of robot minus human ankle power, each per kg of its own body mass, W/kg.
    pub ankle_power_rms_w_per_kg: f64,
    /// The knee-vs-ankle stance loops' overlap: area of their intersection over area of their
    /// union (0: disjoint, 1: the same loop).
    pub phase_overlap: f64,
    /// The mean of the four RMS values, each divided by the human curve's range over the cycle, and
    /// of 1 - `phase_overlap`: 0 for the human's own curves, lower is more human-like.
    pub error: f64,
}

/// Where a summary's power figures come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PowerSource {
    /// Each motor's `N kt i q' + 1.5 R i^2`, its negative values removed, plus the standby.
    #[default]
    MotorEquation,
    /// The power board's measured bus power, its negative values removed.
    Bus,
}

/// The cost of transport from the motor equation (docs/model.md).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MotorEquation {
    /// Mean of the four motors' positive electrical power plus the standby, W.
    pub mean_power_w: f64,
    pub cot_total: f64,
    pub cot_net: f64,
}

/// One leg's figures, over its own cycles.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LegSummary {
    pub cycles: usize,
    pub stride_time_s: f64,
    pub toe_off_percent: f64,
    /// The figures of the leg's averaged cycle (the same names as in [`Summary`]).
    #[serde(flatten)]
    pub figures: cycle_figures::CycleFigures,
    /// Mean positive electrical power of this leg's hip and knee motors over the window, W.
    pub hip_motor_power_w: f64,
    pub knee_motor_power_w: f64,
    pub swing_clearance: Option<SwingClearance>,
    /// The other foot's touch-down, % of this leg's cycle (mean over cycles).
    #[serde(default)]
    pub other_touch_down_percent: f64,
    /// This leg as the trailing one (`None` without velocities in the recording).
    #[serde(default)]
    pub step_transition: Option<StepTransition>,
}

/// Symmetry indices, `100 (L - R) / ((L + R) / 2)` % (Robinson et al. 1987): 0 is a symmetric gait,
/// positive where the left leg's figure is the larger.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Symmetry {
    pub hip_motor_power: f64,
    pub knee_motor_power: f64,
    pub positive_ankle_power_peak: f64,
    pub ankle_power_amplification: f64,
    pub stride_time: f64,
    pub toe_off: f64,
}

fn symmetry_index(l: f64, r: f64) -> f64 {
    200.0 * (l - r) / (l + r)
}

/// Mean and standard deviation of one signal over the normalised cycle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CycleCurve {
    pub mean: Vec<f64>,
    pub sd: Vec<f64>,
}

/// Cycle-averaged curves (angles in degrees at this edge, power in W).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curves {
    pub percent: Vec<f64>,
    pub hip_deg: CycleCurve,
    pub knee_deg: CycleCurve,
    pub ankle_deg: CycleCurve,
    pub ankle_power_w: CycleCurve,
    /// Each cycle's knee and ankle angle (for phase plots), deg.
    pub knee_cycles_deg: Vec<Vec<f64>>,
    pub ankle_cycles_deg: Vec<Vec<f64>>,
    /// Touch-down times of the cycles used, s.
    pub touch_down_s: Vec<f64>,
}

/// The analysis of a walk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    pub summary: Summary,
    /// Curves over both legs' cycles pooled (touch-down times: the left leg's, then the right's).
    pub curves: Curves,
    /// Each leg's curves: left, right.
    pub legs: [Curves; 2],
}

/// One leg's cycles: touch-downs, the normalised cycles of its signals and its toe-offs.
struct LegCycles {
    touch_downs: Vec<usize>,
    /// Each cycle's first and last sample (consecutive touch-downs).
    pairs: Vec<(usize, usize)>,
    toe_offs: Vec<usize>,
    hip: Vec<Vec<f64>>,
    knee: Vec<Vec<f64>>,
    ankle: Vec<Vec<f64>>,
    power: Vec<Vec<f64>>,
    /// Each cycle's toe-off, % of the cycle.
    toe_off_percent: Vec<f64>,
    clearance: Option<SwingClearance>,
}

impl LegCycles {
    fn toe_off_mean(&self) -> f64 {
        self.toe_off_percent.iter().sum::<f64>() / self.toe_off_percent.len() as f64
    }
}

/// Mean +- SD over cycles, point by point.
pub(crate) fn curve(c: &[Vec<f64>]) -> CycleCurve {
    let (mean, sd) = cycles::mean_sd(c);
    CycleCurve { mean, sd }
}

fn curves_of(legs: &[&LegCycles], t: &[f64]) -> Curves {
    let pooled =
        |f: fn(&LegCycles) -> &Vec<Vec<f64>>| legs.iter().flat_map(|l| f(l).iter().cloned()).collect::<Vec<_>>();
    let knee_cycles = pooled(|l| &l.knee);
    let ankle_cycles = pooled(|l| &l.ankle);
    Curves {
        percent: (0..CYCLE_POINTS).map(|k| k as f64 * 100.0 / (CYCLE_POINTS - 1) as f64).collect(),
        hip_deg: curve(&pooled(|l| &l.hip)),
        knee_deg: curve(&knee_cycles),
        ankle_deg: curve(&ankle_cycles),
        ankle_power_w: curve(&pooled(|l| &l.power)),
        knee_cycles_deg: knee_cycles,
        ankle_cycles_deg: ankle_cycles,
        touch_down_s: legs.iter().flat_map(|l| l.touch_downs.iter().map(|&i| t[i])).collect(),
    }
}

/// The figures of averaged `curves` whose cycles have their toe-off at `toe_off_percent` on average.
fn figures_of(curves: &Curves, toe_off_percent: f64) -> cycle_figures::CycleFigures {
    cycle_figures::cycle_figures(
        &curves.ankle_power_w.mean,
        &curves.ankle_deg.mean,
        &curves.knee_deg.mean,
        toe_off_percent,
    )
}

/// The shortest window the analysis takes after the transient, s.
pub const MIN_WINDOW_S: f64 = 3.0;

/// The start-up transient to leave out when none is asked for: the protocol's (20 s of the paper's
/// 120 s) when it leaves the analysis its shortest window, else a quarter of the recording, so that
/// a short walk is still analysed.
pub fn default_transient_s(protocol_transient_s: f64, rec: &Recording) -> f64 {
    let recorded = rec.get(channels::TIME).ok().filter(|t| t.len() > 1).map_or(0.0, |t| t[t.len() - 1] - t[0]);
    if recorded - protocol_transient_s >= MIN_WINDOW_S { protocol_transient_s } else { 0.25 * recorded }
}

/// The analysis window of a recording on the uniform grid: its columns from the first sample after
/// the transient on.
struct Window<'a> {
    rec: &'a Recording,
    first: usize,
}

impl<'a> Window<'a> {
    fn col(&self, name: &str) -> Result<&'a [f64], AnalysisError> {
        self.rec.get(name).map(|c| &c[self.first..])
    }
}

/// Analyses a recording with the robot described by `model`, skipping the first `transient_s`:
/// each leg's cycles, then the walk's speed, power and cost of transport over the left leg's
/// whole cycles, then the figures of each leg's and of the pooled averaged cycle.
// Long because: the summary is one struct literal that names each of its figures; the legs,
// the power and the symmetry are computed apart.
pub fn analyze(rec: &Recording, model: &Model, transient_s: f64) -> Result<Analysis, AnalysisError> {
    check_columns(rec)?;
    let rec = resample::to_uniform(rec, GRID_HZ)?;
    let time = rec.get(channels::TIME)?;
    let start = time[0] + transient_s;
    let first = time.partition_point(|&t| t < start);
    if time.len() - first < (MIN_WINDOW_S * GRID_HZ) as usize {
        return Err(AnalysisError::TooShort(format!(
            "{:.2} s after the {transient_s} s transient; at least 3 s are needed",
            time[time.len() - 1] - start
        )));
    }
    let w = Window { rec: &rec, first };
    let t = w.col(channels::TIME)?;
    let weight = model.total_mass_kg() * model.gravity;
    let legs = [leg_cycles(&w, model, Side::Left)?, leg_cycles(&w, model, Side::Right)?];
    let (a, b) = (legs[0].touch_downs[0], legs[0].touch_downs[legs[0].touch_downs.len() - 1]);

    // Speed over the left leg's whole cycles: trunk displacement plus belt.
    let x = w.col(channels::TRUNK_X)?;
    let duration = t[b] - t[a];
    let belt = rec.get(channels::BELT).ok().map(|c| &c[first..]);
    let belt_mean = belt.map_or(0.0, |v| v[a..b].iter().sum::<f64>() / (b - a) as f64);
    let speed = (x[b] - x[a]) / duration + belt_mean;
    let power = Power::of(&w, model, a, b)?;

    let leg_curves = [curves_of(&[&legs[0]], t), curves_of(&[&legs[1]], t)];
    let momenta = body_columns(&w)?.map(|columns| step_transition::Momenta { model, columns });
    let transitions =
        [0, 1].map(|s| step_transition::transitions(s, &legs[s].pairs, &legs[s].toe_offs, &legs[1 - s].touch_downs));
    // The figures of some legs' transitions: the other foot's landing, and the momenta's changes.
    let landing = |ts: &[step_transition::Transition]| {
        mean(&ts.iter().map(step_transition::Transition::landing_percent).collect::<Vec<_>>())
    };
    let transition = |ts: &[step_transition::Transition]| {
        momenta.as_ref().map(|m| step_transition::mean(ts, |s, i| m.leg(s, i), |i| m.robot(i)))
    };
    let leg_summary = |s: usize| {
        let l = &legs[s];
        let toe_off_percent = l.toe_off_mean();
        let tds = &l.touch_downs;
        LegSummary {
            cycles: tds.len() - 1,
            stride_time_s: (t[tds[tds.len() - 1]] - t[tds[0]]) / (tds.len() - 1) as f64,
            toe_off_percent,
            figures: figures_of(&leg_curves[s], toe_off_percent),
            hip_motor_power_w: power.motor[s][0],
            knee_motor_power_w: power.motor[s][1],
            swing_clearance: l.clearance,
            other_touch_down_percent: landing(&transitions[s]),
            step_transition: transition(&transitions[s]),
        }
    };
    let per_leg = [leg_summary(0), leg_summary(1)];
    let [l, r] = &per_leg;
    let symmetry = Symmetry::of(l, r);

    // Both legs' cycles pooled.
    let curves = curves_of(&[&legs[0], &legs[1]], t);
    let both_transitions = transitions.concat();
    let all_toe_offs: Vec<f64> = legs.iter().flat_map(|l| l.toe_off_percent.iter().copied()).collect();
    let toe_off_percent = all_toe_offs.iter().sum::<f64>() / all_toe_offs.len() as f64;
    let f = figures_of(&curves, toe_off_percent);
    let stride_time = duration / per_leg[0].cycles as f64;
    let swing_clearance = match (l.swing_clearance, r.swing_clearance) {
        (Some(a), Some(b)) => Some(SwingClearance::combine(&a, &b)),
        _ => None,
    };

    // Cost of transport is undefined for a robot that does not move forward: NaN (JSON null).
    let cot = |p: f64| if speed > 0.0 { p / (weight * speed) } else { f64::NAN };
    let summary = Summary {
        speed_mps: speed,
        cot_total: cot(power.total),
        cot_net: cot(power.net),
        power_source: if power.bus.is_some() { PowerSource::Bus } else { PowerSource::MotorEquation },
        motor_equation: MotorEquation {
            mean_power_w: power.motor_equation,
            cot_total: cot(power.motor_equation),
            cot_net: cot(power.motors),
        },
        ankle_power_amplification: f.ankle_power_amplification,
        mean_power_w: power.total,
        mean_motor_power_w: power.motors,
        cycles: per_leg[0].cycles,
        stride_time_s: stride_time,
        stride_length_m: speed * stride_time,
        cadence_steps_per_min: 2.0 * 60.0 / stride_time,
        toe_off_percent,
        positive_ankle_power_peak_w: f.positive_ankle_power_peak_w,
        positive_ankle_power_peak_percent: f.positive_ankle_power_peak_percent,
        negative_ankle_power_peak_w: f.negative_ankle_power_peak_w,
        negative_ankle_power_peak_percent: f.negative_ankle_power_peak_percent,
        swing_ankle_power_peak_w: f.swing_ankle_power_peak_w,
        swing_ankle_power_peak_percent: f.swing_ankle_power_peak_percent,
        knee_at_push_off_start_deg: f.knee_at_push_off_start_deg,
        ankle_at_knee_flexion_start_deg: f.ankle_at_knee_flexion_start_deg,
        ankle_plantarflexion_onset_percent: f.ankle_plantarflexion_onset_percent,
        knee_flexion_onset_percent: f.knee_flexion_onset_percent,
        ankle_dorsiflexion_after_knee_flexion_deg: f.ankle_dorsiflexion_after_knee_flexion_deg,
        other_touch_down_percent: landing(&both_transitions),
        step_transition: transition(&both_transitions),
        swing_clearance,
        legs: per_leg,
        symmetry_index_percent: symmetry,
        window_s: [t[a], t[b]],
        human_likeness: None,
    };
    Ok(Analysis { summary, curves, legs: leg_curves })
}

/// One leg's cycles in the window: touch-downs, each cycle's normalised angles and ankle power,
/// toe-offs and, with a force column, the swing's clearance.
fn leg_cycles(w: &Window, model: &Model, side: Side) -> Result<LegCycles, AnalysisError> {
    let t = w.col(channels::TIME)?;
    let knee = w.col(&channels::angle(side, Joint::Knee))?;
    let ankle = w.col(&channels::angle(side, Joint::Ankle))?;
    let hip = w.col(&channels::angle(side, Joint::Hip))?;
    let grf = w.col(&channels::grf_z(side)).ok();
    let weight = model.total_mass_kg() * model.gravity;
    let tds = touch_downs_filtered(knee, ankle);
    if tds.len() < 3 {
        return Err(AnalysisError::NoCycles(format!(
            "{} touch-downs of the {} leg in {:.1} s (the robot does not walk?)",
            tds.len(),
            side.name(),
            t[t.len() - 1] - t[0]
        )));
    }
    // Ankle power (paper's formula) with the ankle velocity from the angle, central differences.
    let h = 1.0 / GRID_HZ;
    let power: Vec<f64> = (0..t.len())
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(1), (i + 1).min(t.len() - 1));
            let rate = (ankle[hi] - ankle[lo]) / ((hi - lo) as f64 * h);
            passive::ankle_power_paper(model, knee[i], ankle[i], rate)
        })
        .collect();
    let pairs: Vec<(usize, usize)> = tds.windows(2).map(|w| (w[0], w[1])).collect();
    let deg = |x: &[f64]| x.iter().map(|v| v.to_degrees()).collect::<Vec<f64>>();
    let norm = |s: &[f64]| pairs.iter().map(|&(p, q)| cycles::normalise(s, p, q, CYCLE_POINTS)).collect::<Vec<_>>();
    let threshold = TOE_OFF_SHARE_OF_WEIGHT * weight;
    let toe_offs: Vec<usize> = pairs.iter().map(|&(p, q)| cycles::toe_off(p, q, knee, ankle, grf, threshold)).collect();
    let toe_off_percent =
        pairs.iter().zip(&toe_offs).map(|(&(p, q), &to)| 100.0 * (to - p) as f64 / (q - p) as f64).collect();
    let clearance = grf.map(|f| leg_clearance(w, side, f, knee, &pairs, &toe_offs, weight));
    Ok(LegCycles {
        hip: norm(&deg(hip)),
        knee: norm(&deg(knee)),
        ankle: norm(&deg(ankle)),
        power: norm(&power),
        toe_off_percent,
        clearance,
        touch_downs: tds,
        pairs,
        toe_offs,
    })
}

/// The swing clearance of a leg with a vertical force column `f`: each swing from toe-off to its
/// landing, the landings' bounces, and the feet's heights when recorded.
fn leg_clearance(
    w: &Window,
    side: Side,
    f: &[f64],
    knee: &[f64],
    pairs: &[(usize, usize)],
    toe_offs: &[usize],
    weight: f64,
) -> SwingClearance {
    let landing_force = LANDING_SHARE_OF_WEIGHT * weight;
    let windows: Vec<(usize, usize)> = pairs
        .iter()
        .zip(toe_offs)
        .map(|(&(_, q), &to)| {
            let peak = (to..q).max_by(|&a, &b| knee[a].total_cmp(&knee[b])).unwrap_or(to);
            clearance::swing_window(f, to, peak, q, landing_force, (LANDING_RISE_S * GRID_HZ) as usize)
        })
        .collect();
    let bounces = pairs.iter().zip(&windows).map(|(&(_, q), &(_, land))| clearance::landing_bounces(f, land, q)).sum();
    let heights = channels::foot_heights(side).map(|name| w.col(&name).ok());
    let heights = match heights {
        [Some(a), Some(b), Some(c)] => Some([a, b, c]),
        _ => None,
    };
    clearance::swing_clearance(f, heights, &windows, bounces)
}

/// The mean of `v` (NaN when empty).
fn mean(v: &[f64]) -> f64 {
    if v.is_empty() { f64::NAN } else { v.iter().sum::<f64>() / v.len() as f64 }
}

/// The trunk's velocity and both legs' joint angles and rates, when the recording has them all.
fn body_columns<'a>(w: &Window<'a>) -> Result<Option<step_transition::BodyColumns<'a>>, AnalysisError> {
    if momentum_columns().iter().any(|c| w.rec.get(c).is_err()) {
        return Ok(None);
    }
    let leg = |side: Side, name: fn(Side, Joint) -> String| -> Result<[&'a [f64]; 4], AnalysisError> {
        let [a, b, c, d] = Joint::ALL.map(|j| w.col(&name(side, j)));
        Ok([a?, b?, c?, d?])
    };
    Ok(Some(step_transition::BodyColumns {
        trunk_v: [w.col(channels::TRUNK_VX)?, w.col(channels::TRUNK_VZ)?],
        angles: [leg(Side::Left, channels::angle)?, leg(Side::Right, channels::angle)?],
        rates: [leg(Side::Left, channels::velocity)?, leg(Side::Right, channels::velocity)?],
    }))
}

/// The columns the step-to-step transition's momenta need beside [`read_columns`]: the trunk's
/// velocity, the toes' angles and every joint's rate.
pub fn momentum_columns() -> Vec<String> {
    let mut v = vec![channels::TRUNK_VX.to_string(), channels::TRUNK_VZ.to_string()];
    for side in Side::BOTH {
        v.push(channels::angle(side, Joint::Toe));
        v.extend(Joint::ALL.map(|j| channels::velocity(side, j)));
    }
    v
}

/// The walk's mean powers over samples `a..b`, W.
struct Power {
    /// Each motor's positive electrical power (its regenerating power removed): [side][hip, knee].
    motor: [[f64; 2]; 2],
    /// The four motors' sum.
    motors: f64,
    /// The motors' sum plus the standby.
    motor_equation: f64,
    /// The measured bus power, when the recording has a finite one (its regenerating part removed).
    bus: Option<f64>,
    /// The headline: the bus power when measured (the paper's "all actuators and motor drivers"),
    /// else the motor equation's.
    total: f64,
    /// The total without the standby.
    net: f64,
}

impl Power {
    fn of(w: &Window, model: &Model, a: usize, b: usize) -> Result<Power, AnalysisError> {
        let mut motor = [[0.0; 2]; 2];
        for &(side, joint) in &MOTORS {
            let p = w.col(&channels::power(side, joint))?;
            motor[side.index()][usize::from(joint == Joint::Knee)] =
                p[a..b].iter().map(|v| v.max(0.0)).sum::<f64>() / (b - a) as f64;
        }
        let motors: f64 = motor.iter().flatten().sum();
        let motor_equation = motors + model.motor.standby_power;
        // A bus column with any non-finite value in the window (no power board, or one that read no
        // voltage) is no measurement.
        let bus = w
            .col(channels::BUS_POWER)
            .ok()
            .map(|c| &c[a..b])
            .filter(|w| w.iter().all(|v| v.is_finite()))
            .map(|w| w.iter().map(|v| v.max(0.0)).sum::<f64>() / w.len() as f64);
        let total = bus.unwrap_or(motor_equation);
        let net = bus.map_or(motors, |p| p - model.motor.standby_power);
        Ok(Power { motor, motors, motor_equation, bus, total, net })
    }
}

impl Symmetry {
    /// The symmetry indices of the two legs' figures.
    fn of(l: &LegSummary, r: &LegSummary) -> Symmetry {
        Symmetry {
            hip_motor_power: symmetry_index(l.hip_motor_power_w, r.hip_motor_power_w),
            knee_motor_power: symmetry_index(l.knee_motor_power_w, r.knee_motor_power_w),
            positive_ankle_power_peak: symmetry_index(
                l.figures.positive_ankle_power_peak_w,
                r.figures.positive_ankle_power_peak_w,
            ),
            ankle_power_amplification: symmetry_index(
                l.figures.ankle_power_amplification,
                r.figures.ankle_power_amplification,
            ),
            stride_time: symmetry_index(l.stride_time_s, r.stride_time_s),
            toe_off: symmetry_index(l.toe_off_percent, r.toe_off_percent),
        }
    }
}

/// The columns the analysis needs, each present and finite.
pub fn required_columns() -> Vec<String> {
    let mut v = vec![channels::TIME.to_string(), channels::TRUNK_X.to_string()];
    for side in Side::BOTH {
        v.push(channels::angle(side, Joint::Hip));
        v.push(channels::angle(side, Joint::Knee));
        v.push(channels::angle(side, Joint::Ankle));
    }
    v.extend(MOTORS.iter().map(|&(s, j)| channels::power(s, j)));
    v
}

/// Every column the analysis reads: the required ones, and the belt speed, the feet's vertical forces
/// and their contact points' heights when present (a sweep records only these).
pub fn read_columns() -> Vec<String> {
    let mut v = required_columns();
    v.push(channels::BELT.to_string());
    for side in Side::BOTH {
        v.push(channels::grf_z(side));
        v.extend(channels::foot_heights(side));
    }
    v
}

/// Checks that `rec` has every column the analysis needs, each finite.
pub fn check_columns(rec: &Recording) -> Result<(), AnalysisError> {
    for name in required_columns() {
        let c = rec.get(&name)?;
        if let Some(row) = c.iter().position(|v| !v.is_finite()) {
            return Err(AnalysisError::NonFinite { name, row });
        }
    }
    Ok(())
}

/// Touch-downs with mis-detected cycles (far from the median length) removed at the edges of gaps.
fn touch_downs_filtered(knee: &[f64], ankle: &[f64]) -> Vec<usize> {
    let tds = cycles::touch_downs(knee, ankle, TOUCH_DOWN_RISE_OF_RANGE * cycles::range_5_95(ankle));
    if tds.len() < 3 {
        return tds;
    }
    let mut lengths: Vec<usize> = tds.windows(2).map(|w| w[1] - w[0]).collect();
    lengths.sort_unstable();
    let median = lengths[lengths.len() / 2] as f64;
    // Keep the longest run of consecutive plausible cycles.
    let ok = |a: usize, b: usize| ((b - a) as f64 - median).abs() <= CYCLE_TOLERANCE * median;
    let (mut best, mut cur) = ((0, 0), 0);
    for i in 1..tds.len() {
        if !ok(tds[i - 1], tds[i]) {
            cur = i;
        }
        if i - cur > best.1 - best.0 {
            best = (cur, i);
        }
    }
    tds[best.0..=best.1].to_vec()
}
