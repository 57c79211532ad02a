//! The human reference curves: a human walk's inverse dynamics cut into gait cycles and averaged the
//! way the robot's walks are (`analysis`): a uniform 1 kHz grid, cycles from one initial contact of
//! the leg to the next, each resampled to 0-100 % (101 points), mean ± SD over cycles.
//!
//! The cycles start at the force plate's initial contact (the vertical force rising through 2 % of
//! body weight, the robot's toe-off threshold), as the paper's human curves (Perry) do. The robot's
//! touch-down, the start of the ankle's dorsiflexion after swing, cannot be used here: a human's
//! ankle dorsiflexes in swing too (to clear the toe), which that rule would take for a landing.

use serde::{Deserialize, Serialize};

use super::inverse_dynamics::{GRAVITY, HumanDataError, InverseDynamics};
use crate::analysis::cycle_figures::cycle_figures;
use crate::analysis::resample::interpolate;
use crate::analysis::{CYCLE_POINTS, Curves, CycleCurve, GRID_HZ, TOE_OFF_SHARE_OF_WEIGHT, curve, cycles};

/// The human's cycle-averaged curves and the figures read off them (angles in degrees at this edge,
/// ankle power in W per kg of body mass).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HumanReference {
    /// Where the data come from (shown beside the curves).
    pub source: String,
    pub body_mass_kg: f64,
    /// The averaged cycle in the analysis' own form, for a body of 1 kg: its `ankle_power_w` is the
    /// human's ankle power per kg of body mass (W/kg; [`HumanReference::curves_for`] scales it), its
    /// `touch_down_s` the initial contacts of the cycles used.
    pub per_kg: Curves,
    pub cycles: usize,
    pub stride_time_s: f64,
    pub toe_off_percent: f64,
    pub figures: HumanFigures,
}

impl HumanReference {
    /// The averaged cycle with the ankle power of a body of `mass_kg` (the human's per kg times it),
    /// to draw beside a robot's.
    pub fn curves_for(&self, mass_kg: f64) -> Curves {
        let c = &self.per_kg;
        let scaled = |v: &[f64]| v.iter().map(|x| x * mass_kg).collect();
        Curves {
            ankle_power_w: CycleCurve { mean: scaled(&c.ankle_power_w.mean), sd: scaled(&c.ankle_power_w.sd) },
            ..c.clone()
        }
    }
}

/// The paper's figures of the human's averaged cycle, as the robot's (`analysis::cycle_figures`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HumanFigures {
    pub positive_ankle_power_peak_w_per_kg: f64,
    pub positive_ankle_power_peak_percent: f64,
    pub negative_ankle_power_peak_w_per_kg: f64,
    pub negative_ankle_power_peak_percent: f64,
    pub ankle_power_amplification: f64,
    pub knee_at_push_off_start_deg: f64,
    pub ankle_at_knee_flexion_start_deg: f64,
}

/// Cuts `id` into cycles and averages them; `source` names the data.
pub fn reference(id: &InverseDynamics, body_mass_kg: f64, source: &str) -> Result<HumanReference, HumanDataError> {
    let t0 = id.time_s[0];
    let n = ((id.time_s[id.time_s.len() - 1] - t0) * GRID_HZ).floor() as usize + 1;
    let grid: Vec<f64> = (0..n).map(|k| t0 + k as f64 / GRID_HZ).collect();
    let g = |v: &[f64]| interpolate(&id.time_s, v, &grid);
    let force = g(&id.vertical_force_n_per_kg);
    let threshold = TOE_OFF_SHARE_OF_WEIGHT * GRAVITY;
    let contacts: Vec<usize> = (1..n).filter(|&k| force[k - 1] < threshold && force[k] >= threshold).collect();
    let pairs: Vec<(usize, usize)> = contacts.windows(2).map(|w| (w[0], w[1])).collect();
    if pairs.is_empty() {
        return Err(HumanDataError::NoCycles);
    }
    let deg = |v: &[f64]| v.iter().map(|a| a.to_degrees()).collect::<Vec<_>>();
    let (knee_rad, ankle_rad) = (g(&id.angle_rad[1]), g(&id.angle_rad[2]));
    let (hip, knee, ankle) = (deg(&g(&id.angle_rad[0])), deg(&knee_rad), deg(&ankle_rad));
    let power = g(&id.power_w_per_kg(2));
    let finite = |v: &[f64]| pairs.iter().all(|&(a, b)| v[a..=b].iter().all(|x| x.is_finite()));
    if !(finite(&hip) && finite(&knee) && finite(&ankle)) {
        return Err(HumanDataError::NotFinite("joint angles"));
    }
    if !finite(&power) {
        return Err(HumanDataError::NotFinite("ankle power"));
    }
    let norm = |v: &[f64]| pairs.iter().map(|&(a, b)| cycles::normalise(v, a, b, CYCLE_POINTS)).collect::<Vec<_>>();
    // Toe-off as the robot's (`cycles::toe_off`): the last drop of the vertical force through the
    // threshold before the knee's swing peak.
    let toe_offs: Vec<f64> = pairs
        .iter()
        .map(|&(a, b)| {
            let to = cycles::toe_off(a, b, &knee_rad, &ankle_rad, Some(&force), threshold);
            100.0 * (to - a) as f64 / (b - a) as f64
        })
        .collect();
    let toe_off_percent = toe_offs.iter().sum::<f64>() / toe_offs.len() as f64;
    let (knee_cycles, ankle_cycles) = (norm(&knee), norm(&ankle));
    let (hip_deg, knee_deg, ankle_deg, power_curve) =
        (curve(&norm(&hip)), curve(&knee_cycles), curve(&ankle_cycles), curve(&norm(&power)));
    let f = cycle_figures(&power_curve.mean, &ankle_deg.mean, &knee_deg.mean, toe_off_percent);
    let (first, last) = (contacts[0], contacts[pairs.len()]);
    Ok(HumanReference {
        source: source.to_string(),
        body_mass_kg,
        per_kg: Curves {
            percent: (0..CYCLE_POINTS).map(|k| k as f64 * 100.0 / (CYCLE_POINTS - 1) as f64).collect(),
            hip_deg,
            knee_deg,
            ankle_deg,
            ankle_power_w: power_curve,
            knee_cycles_deg: knee_cycles,
            ankle_cycles_deg: ankle_cycles,
            touch_down_s: contacts.iter().map(|&k| grid[k]).collect(),
        },
        cycles: pairs.len(),
        stride_time_s: (grid[last] - grid[first]) / pairs.len() as f64,
        toe_off_percent,
        figures: HumanFigures {
            positive_ankle_power_peak_w_per_kg: f.positive_ankle_power_peak_w,
            positive_ankle_power_peak_percent: f.positive_ankle_power_peak_percent,
            negative_ankle_power_peak_w_per_kg: f.negative_ankle_power_peak_w,
            negative_ankle_power_peak_percent: f.negative_ankle_power_peak_percent,
            ankle_power_amplification: f.ankle_power_amplification,
            knee_at_push_off_start_deg: f.knee_at_push_off_start_deg,
            ankle_at_knee_flexion_start_deg: f.ankle_at_knee_flexion_start_deg,
        },
    })
}
