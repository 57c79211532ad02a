//! The figures the paper reads off an averaged cycle: the ankle power peaks of push-off and of the
//! storage phase before it, the swing's power (reported apart), and the ankle-knee coordination.

use serde::{Deserialize, Serialize};

/// How close to its stance extreme an angle must be to count as still there, deg (the averaged
/// curve at a stop or at rest wavers by a few tenths).
const LEAVE_DEG: f64 = 0.5;

/// Figures of one averaged cycle (curves on 0-100 %, angles in degrees, power in W).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CycleFigures {
    /// Push-off: the largest ankle power in stance (touch-down to toe-off), W, and where, %.
    pub positive_ankle_power_peak_w: f64,
    pub positive_ankle_power_peak_percent: f64,
    /// Storage: the most negative ankle power in stance before the push-off peak, W, and where, %.
    pub negative_ankle_power_peak_w: f64,
    pub negative_ankle_power_peak_percent: f64,
    /// Push-off peak over |storage peak| (the paper's amplification, Fig. 3).
    pub ankle_power_amplification: f64,
    /// The largest |ankle power| in swing (after toe-off): the unloaded foot's motion on its springs
    /// and stops, never part of the amplification. W, and where, %.
    pub swing_ankle_power_peak_w: f64,
    pub swing_ankle_power_peak_percent: f64,
    /// Knee flexion when the ankle push-off starts (where the ankle leaves its peak dorsiflexion in
    /// stance), deg.
    pub knee_at_push_off_start_deg: f64,
    /// Ankle dorsiflexion when the knee starts flexing in late stance (the knee's last stance
    /// minimum before toe-off), deg.
    pub ankle_at_knee_flexion_start_deg: f64,
    /// Where the ankle starts plantarflexing in late stance (push-off start, as above), % of the
    /// cycle.
    #[serde(default)]
    pub ankle_plantarflexion_onset_percent: f64,
    /// Where the knee starts flexing in late stance (as above), % of the cycle.
    #[serde(default)]
    pub knee_flexion_onset_percent: f64,
    /// How much further the ankle dorsiflexes after the knee starts flexing, up to toe-off: its
    /// largest angle there less its angle at the knee's flexion onset, deg (0: it plantarflexes at
    /// once). Independent of the ankle's zero.
    #[serde(default)]
    pub ankle_dorsiflexion_after_knee_flexion_deg: f64,
}

/// Reads the figures off the averaged ankle power, ankle and knee curves (equal lengths, first point
/// at touch-down), with toe-off at `toe_off_percent`.
pub fn cycle_figures(power: &[f64], ankle_deg: &[f64], knee_deg: &[f64], toe_off_percent: f64) -> CycleFigures {
    let n = power.len();
    let per = |i: usize| 100.0 * i as f64 / (n - 1) as f64;
    // Toe-off as an index: stance is [0, to], swing (to, n).
    let to = ((toe_off_percent / 100.0 * (n - 1) as f64).round() as usize).clamp(1, n - 1);
    let (pos_i, pos) = argmax(&power[..=to]);
    let (neg_i, neg) = argmin(&power[..=pos_i]);
    let (swing_i, swing) = power[to + 1..]
        .iter()
        .enumerate()
        .map(|(i, &p)| (to + 1 + i, p))
        .fold((to, 0.0f64), |m, (i, p)| if p.abs() > m.1.abs() { (i, p) } else { m });
    // Push-off starts where the ankle leaves its peak dorsiflexion in stance for the last time (within
    // LEAVE_DEG: at a stop the peak is a plateau, and push-off is its end, where plantarflexion starts).
    let ankle_stance = &ankle_deg[..to];
    let high = ankle_stance.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let push_i = ankle_stance.iter().rposition(|&a| a >= high - LEAVE_DEG).unwrap_or(0);
    // The knee starts flexing in late stance where it leaves its stance minimum for the last time.
    let knee_stance = &knee_deg[..to];
    let low = knee_stance.iter().copied().fold(f64::INFINITY, f64::min);
    let flex_i = knee_stance.iter().rposition(|&k| k <= low + LEAVE_DEG).unwrap_or(0);
    CycleFigures {
        positive_ankle_power_peak_w: pos,
        positive_ankle_power_peak_percent: per(pos_i),
        negative_ankle_power_peak_w: neg,
        negative_ankle_power_peak_percent: per(neg_i),
        // A stance without storage (no negative power before push-off) amplifies without bound.
        ankle_power_amplification: if neg < 0.0 { pos / -neg } else { f64::INFINITY },
        swing_ankle_power_peak_w: swing,
        swing_ankle_power_peak_percent: per(swing_i),
        knee_at_push_off_start_deg: knee_deg[push_i],
        ankle_at_knee_flexion_start_deg: ankle_deg[flex_i],
        ankle_plantarflexion_onset_percent: per(push_i),
        knee_flexion_onset_percent: per(flex_i),
        ankle_dorsiflexion_after_knee_flexion_deg: ankle_deg[flex_i..=to].iter().copied().fold(f64::MIN, f64::max)
            - ankle_deg[flex_i],
    }
}

fn argmax(v: &[f64]) -> (usize, f64) {
    v.iter().copied().enumerate().fold((0, f64::MIN), |m, (i, x)| if x > m.1 { (i, x) } else { m })
}

fn argmin(v: &[f64]) -> (usize, f64) {
    v.iter().copied().enumerate().fold((0, f64::MAX), |m, (i, x)| if x < m.1 { (i, x) } else { m })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cycle with storage at 40 % (-1 W), push-off at 55 % (+3 W), toe-off at 60 % and a swing
    /// spike of -5 W at 70 %: the amplification is 3, the spike is reported as the swing's.
    #[test]
    fn the_swing_spike_is_not_the_storage_peak() {
        let mut power = vec![0.0; 101];
        power[40] = -1.0;
        power[55] = 3.0;
        power[70] = -5.0;
        let ankle: Vec<f64> = (0..101).map(|i| if i < 50 { i as f64 * 0.3 } else { 15.0 - i as f64 * 0.2 }).collect();
        let knee: Vec<f64> = (0..101).map(|i| if i < 52 { 5.0 } else { 5.0 + (i - 52) as f64 }).collect();
        let f = cycle_figures(&power, &ankle, &knee, 60.0);
        assert_eq!((f.positive_ankle_power_peak_w, f.positive_ankle_power_peak_percent), (3.0, 55.0));
        assert_eq!((f.negative_ankle_power_peak_w, f.negative_ankle_power_peak_percent), (-1.0, 40.0));
        assert_eq!(f.ankle_power_amplification, 3.0);
        assert_eq!((f.swing_ankle_power_peak_w, f.swing_ankle_power_peak_percent), (-5.0, 70.0));
        assert_eq!(f.knee_at_push_off_start_deg, 5.0);
        assert_eq!(f.ankle_at_knee_flexion_start_deg, ankle[52]);
        assert_eq!((f.ankle_plantarflexion_onset_percent, f.knee_flexion_onset_percent), (49.0, 52.0));
        // The ankle plantarflexes from before the knee flexes: no further dorsiflexion.
        assert_eq!(f.ankle_dorsiflexion_after_knee_flexion_deg, 0.0);
    }
}
