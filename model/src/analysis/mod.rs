//! Gait analysis as the paper's Methods define it, on any recording with the standard columns
//! (simulated or from the real robot): uniform 1 kHz grid, start-up transient removed, cycles from
//! touch-down, mean ± SD over cycles on 0-100 %, toe-off, ankle power amplification, speed, cost of
//! transport (total and net positive power), cadence, stride length and the timing of power peaks.
//!
//! Cycles are those of the left leg. Ankle power is the paper's formula evaluated on the recorded
//! angles, with the ankle velocity differentiated from the ankle angle (as from real encoders).

pub mod cycles;
pub mod resample;

use serde::{Deserialize, Serialize};

use crate::conventions::{Joint, MOTORS, Side};
use crate::error::AnalysisError;
use crate::model::Model;
use crate::passive;
use crate::recording::{Recording, channels};

/// Analysis grid, Hz (the paper's interpolation rate).
pub const GRID_HZ: f64 = 1000.0;
/// Points of a normalised cycle (0, 1, ..., 100 %).
pub const CYCLE_POINTS: usize = 101;
/// Share of the ankle's range (5th to 95th percentile) that a dorsiflexion must rise to count as the
/// stance's: small bumps of the unloaded ankle in swing (a few degrees as the knee extends) do not.
const TOUCH_DOWN_RISE_OF_RANGE: f64 = 0.25;
/// Cycles shorter or longer than this factor of the median are dropped as mis-detections.
const CYCLE_TOLERANCE: f64 = 0.5;

/// The paper's measures of one walk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub speed_mps: f64,
    pub cot_total: f64,
    pub cot_net: f64,
    pub ankle_power_amplification: f64,
    /// Mean total positive electrical power including standby, W.
    pub mean_power_w: f64,
    /// Mean positive electrical power of the four motors, W.
    pub mean_motor_power_w: f64,
    pub cycles: usize,
    pub stride_time_s: f64,
    pub stride_length_m: f64,
    pub cadence_steps_per_min: f64,
    pub toe_off_percent: f64,
    pub positive_ankle_power_peak_w: f64,
    pub positive_ankle_power_peak_percent: f64,
    pub negative_ankle_power_peak_w: f64,
    pub negative_ankle_power_peak_percent: f64,
    /// Knee flexion when the ankle push-off starts (the ankle's peak dorsiflexion in stance), deg.
    pub knee_at_push_off_start_deg: f64,
    /// Ankle dorsiflexion when the knee starts flexing in late stance (the knee's last stance
    /// minimum before toe-off), deg.
    pub ankle_at_knee_flexion_start_deg: f64,
    /// Start and end of the analysed window, s.
    pub window_s: [f64; 2],
}

/// Mean and standard deviation of one signal over the normalised cycle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CycleCurve {
    pub mean: Vec<f64>,
    pub sd: Vec<f64>,
}

/// Cycle-averaged curves of the left leg (angles in degrees at this edge, power in W).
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
    pub curves: Curves,
}

/// Analyses a recording with the robot described by `model`, skipping the first `transient_s`.
pub fn analyze(rec: &Recording, model: &Model, transient_s: f64) -> Result<Analysis, AnalysisError> {
    check_columns(rec)?;
    let rec = resample::to_uniform(rec, GRID_HZ)?;
    let time = rec.get(channels::TIME)?;
    let start = time[0] + transient_s;
    let first = time.partition_point(|&t| t < start);
    if time.len() - first < 3 * GRID_HZ as usize {
        return Err(AnalysisError::TooShort(format!(
            "{:.2} s after the {transient_s} s transient; at least 3 s are needed",
            time[time.len() - 1] - start
        )));
    }
    let col = |name: &str| rec.get(name).map(|c| &c[first..]);
    let t = col(channels::TIME)?;
    let knee = col(&channels::angle(Side::Left, Joint::Knee))?;
    let ankle = col(&channels::angle(Side::Left, Joint::Ankle))?;
    let hip = col(&channels::angle(Side::Left, Joint::Hip))?;
    let grf = rec.get(&channels::grf_z(Side::Left)).ok().map(|c| &c[first..]);

    let tds = touch_downs_filtered(knee, ankle);
    if tds.len() < 3 {
        return Err(AnalysisError::NoCycles(format!(
            "{} touch-downs of the left leg in {:.1} s (the robot does not walk?)",
            tds.len(),
            t[t.len() - 1] - t[0]
        )));
    }
    let (a, b) = (tds[0], tds[tds.len() - 1]);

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
    let curve = |c: &[Vec<f64>]| {
        let (mean, sd) = cycles::mean_sd(c);
        CycleCurve { mean, sd }
    };
    let knee_cycles = norm(&deg(knee));
    let ankle_cycles = norm(&deg(ankle));
    let ankle_power_w = curve(&norm(&power));
    let threshold = 0.02 * model.total_mass_kg() * model.gravity;
    let toe_off_percent = pairs
        .iter()
        .map(|&(p, q)| 100.0 * (cycles::toe_off(p, q, knee, ankle, grf, threshold) - p) as f64 / (q - p) as f64)
        .sum::<f64>()
        / pairs.len() as f64;

    // Speed over the whole cycles: trunk displacement plus belt.
    let x = col(channels::TRUNK_X)?;
    let duration = t[b] - t[a];
    let belt = rec.get(channels::BELT).ok().map(|c| &c[first..]);
    let belt_mean = belt.map_or(0.0, |v| v[a..b].iter().sum::<f64>() / (b - a) as f64);
    let speed = (x[b] - x[a]) / duration + belt_mean;

    // Positive electrical power: each motor's negative (regenerating) power removed, plus standby.
    let mut motor_power = 0.0;
    for &(side, joint) in &MOTORS {
        let p = col(&channels::power(side, joint))?;
        motor_power += p[a..b].iter().map(|v| v.max(0.0)).sum::<f64>() / (b - a) as f64;
    }
    let total_power = motor_power + model.motor.standby_power;
    let weight = model.total_mass_kg() * model.gravity;

    let mean_p = &ankle_power_w.mean;
    let (pos_i, pos) = argmax(mean_p);
    let (neg_i, neg) = argmin(mean_p);
    let stride_time = duration / pairs.len() as f64;
    let ankle_mean = curve(&ankle_cycles);
    let knee_mean = curve(&knee_cycles);
    // Push-off starts at the ankle's peak dorsiflexion in stance (before toe-off).
    let to = (toe_off_percent.round() as usize).clamp(1, CYCLE_POINTS - 1);
    let (push_i, _) = argmax(&ankle_mean.mean[..to]);
    // The knee starts flexing in late stance where it leaves its stance minimum for the last time.
    let knee_stance = &knee_mean.mean[..to];
    let low = knee_stance.iter().cloned().fold(f64::INFINITY, f64::min);
    let flex_i = knee_stance.iter().rposition(|&k| k <= low + 0.5).unwrap_or(0);

    // Cost of transport is undefined for a robot that does not move forward: NaN (JSON null).
    let cot = |p: f64| if speed > 0.0 { p / (weight * speed) } else { f64::NAN };
    let summary = Summary {
        speed_mps: speed,
        cot_total: cot(total_power),
        cot_net: cot(motor_power),
        ankle_power_amplification: pos / neg.abs(),
        mean_power_w: total_power,
        mean_motor_power_w: motor_power,
        cycles: pairs.len(),
        stride_time_s: stride_time,
        stride_length_m: speed * stride_time,
        cadence_steps_per_min: 2.0 * 60.0 / stride_time,
        toe_off_percent,
        positive_ankle_power_peak_w: pos,
        positive_ankle_power_peak_percent: pos_i as f64,
        negative_ankle_power_peak_w: neg,
        negative_ankle_power_peak_percent: neg_i as f64,
        knee_at_push_off_start_deg: knee_mean.mean[push_i],
        ankle_at_knee_flexion_start_deg: ankle_mean.mean[flex_i],
        window_s: [t[a], t[b]],
    };
    let curves = Curves {
        percent: (0..CYCLE_POINTS).map(|k| k as f64 * 100.0 / (CYCLE_POINTS - 1) as f64).collect(),
        hip_deg: curve(&norm(&deg(hip))),
        knee_deg: knee_mean,
        ankle_deg: ankle_mean,
        ankle_power_w,
        knee_cycles_deg: knee_cycles,
        ankle_cycles_deg: ankle_cycles,
        touch_down_s: tds.iter().map(|&i| t[i]).collect(),
    };
    Ok(Analysis { summary, curves })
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

/// Every column the analysis reads: the required ones, and the belt speed and the left foot's
/// vertical force when present (a sweep records only these).
pub fn read_columns() -> Vec<String> {
    let mut v = required_columns();
    v.push(channels::BELT.to_string());
    v.push(channels::grf_z(Side::Left));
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

fn argmax(v: &[f64]) -> (usize, f64) {
    v.iter().cloned().enumerate().fold((0, f64::MIN), |m, (i, x)| if x > m.1 { (i, x) } else { m })
}

fn argmin(v: &[f64]) -> (usize, f64) {
    v.iter().cloned().enumerate().fold((0, f64::MAX), |m, (i, x)| if x < m.1 { (i, x) } else { m })
}
