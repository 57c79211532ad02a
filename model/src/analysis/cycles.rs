//! Gait events and cycles: touch-down as the paper defines it ("the moment the ankle starts
//! dorsiflexing after swing"), toe-off, and time-normalised cycle curves.

/// Indices of touch-downs of one leg.
///
/// Each swing is found by the knee's swing peak (the knee flexes once per cycle, far more than in
/// stance). After each peak the ankle rests plantarflexed; touch-down is the start of the first
/// dorsiflexion that rises `rise_rad` above the ankle's lowest value since the peak: from the moment
/// it has risen that far, walk back along the rising run to where it began.
pub fn touch_downs(knee: &[f64], ankle: &[f64], rise_rad: f64) -> Vec<usize> {
    let peaks = knee_swing_peaks(knee);
    let mut out = Vec::new();
    for (i, &p) in peaks.iter().enumerate() {
        let end = peaks.get(i + 1).copied().unwrap_or(ankle.len());
        let mut low = f64::INFINITY;
        let mut risen = None;
        for (j, &a) in ankle.iter().enumerate().take(end).skip(p) {
            low = low.min(a);
            if a - low > rise_rad {
                risen = Some(j);
                break;
            }
        }
        if let Some(mut j) = risen {
            while j > p && ankle[j - 1] < ankle[j] {
                j -= 1;
            }
            out.push(j);
        }
    }
    out
}

/// The 5th and 95th percentiles of a signal.
fn percentiles_5_95(x: &[f64]) -> (f64, f64) {
    let mut sorted: Vec<f64> = x.to_vec();
    sorted.sort_by(f64::total_cmp);
    let pct = |p: f64| sorted[((sorted.len() - 1) as f64 * p) as usize];
    (pct(0.05), pct(0.95))
}

/// The distance between a signal's 5th and 95th percentiles (0 for an empty one).
pub fn range_5_95(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    let (lo, hi) = percentiles_5_95(x);
    hi - lo
}

/// Indices of the knee's swing peaks: the maximum between each upward and downward crossing of the
/// level halfway between its 5th and 95th percentiles.
pub fn knee_swing_peaks(knee: &[f64]) -> Vec<usize> {
    if knee.len() < 3 {
        return Vec::new();
    }
    let (lo, hi) = percentiles_5_95(knee);
    if hi - lo < 0.1 {
        return Vec::new(); // the knee does not swing: no gait
    }
    let mid = 0.5 * (lo + hi);
    let mut peaks = Vec::new();
    let mut start = None;
    for i in 1..knee.len() {
        if knee[i - 1] < mid && knee[i] >= mid {
            start = Some(i);
        } else if knee[i - 1] >= mid
            && knee[i] < mid
            && let Some(s) = start.take()
        {
            let peak = (s..i).max_by(|&a, &b| knee[a].total_cmp(&knee[b])).expect("non-empty");
            peaks.push(peak);
        }
    }
    peaks
}

/// Toe-off in the cycle `[td, next_td)`: with a vertical ground force, the last drop below
/// `threshold` before the next swing peak of the knee; without one, the ankle's deepest
/// plantarflexion in the cycle's second half.
pub fn toe_off(td: usize, next_td: usize, knee: &[f64], ankle: &[f64], grf_z: Option<&[f64]>, threshold: f64) -> usize {
    let len = next_td - td;
    let knee_peak = (td + len / 4..next_td).max_by(|&a, &b| knee[a].total_cmp(&knee[b])).unwrap_or(next_td - 1);
    if let Some(f) = grf_z {
        let drop = (td + 1..=knee_peak).rev().find(|&i| f[i - 1] >= threshold && f[i] < threshold);
        if let Some(i) = drop {
            return i;
        }
    }
    (td + len / 2..next_td).min_by(|&a, &b| ankle[a].total_cmp(&ankle[b])).unwrap_or(td + len / 2)
}

/// One cycle `[a, b]` of `signal` resampled to `n` points from 0 to 100 % (linear interpolation).
pub fn normalise(signal: &[f64], a: usize, b: usize, n: usize) -> Vec<f64> {
    let len = (b - a) as f64;
    (0..n)
        .map(|k| {
            let x = a as f64 + len * k as f64 / (n - 1) as f64;
            let i = (x.floor() as usize).min(b - 1);
            let s = x - i as f64;
            signal[i] + s * (signal[i + 1] - signal[i])
        })
        .collect()
}

/// Mean and (sample) standard deviation across cycles, point by point.
pub fn mean_sd(cycles: &[Vec<f64>]) -> (Vec<f64>, Vec<f64>) {
    let n = cycles.first().map_or(0, Vec::len);
    let c = cycles.len() as f64;
    let mean: Vec<f64> = (0..n).map(|k| cycles.iter().map(|v| v[k]).sum::<f64>() / c).collect();
    let sd = (0..n)
        .map(|k| {
            if cycles.len() < 2 {
                return 0.0;
            }
            (cycles.iter().map(|v| (v[k] - mean[k]).powi(2)).sum::<f64>() / (c - 1.0)).sqrt()
        })
        .collect();
    (mean, sd)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// A synthetic gait at 1 Hz, 1 kHz: knee swings at 65-100 %; the ankle rests at -0.38 rad in
    /// swing and dorsiflexes from 5 % (touch-down) to 50 %, then plantarflexes.
    fn synthetic(cycles: usize) -> (Vec<f64>, Vec<f64>) {
        let n = cycles * 1000;
        let knee = (0..n)
            .map(|i| {
                let p = (i % 1000) as f64 / 1000.0;
                if p > 0.65 { 1.2 * ((p - 0.65) / 0.35 * TAU / 2.0).sin() } else { 0.03 }
            })
            .collect();
        let ankle = (0..n)
            .map(|i| {
                let p = (i % 1000) as f64 / 1000.0;
                if !(0.05..=0.8).contains(&p) {
                    -0.38
                } else if p < 0.5 {
                    -0.38 + 0.6 * (p - 0.05) / 0.45
                } else {
                    0.22 - 0.6 * (p - 0.5) / 0.3
                }
            })
            .collect();
        (knee, ankle)
    }

    #[test]
    fn touch_down_is_where_the_ankle_starts_dorsiflexing() {
        let (knee, ankle) = synthetic(5);
        let td = touch_downs(&knee, &ankle, 3f64.to_radians());
        assert_eq!(td, vec![1050, 2050, 3050, 4050], "{td:?}");
    }

    #[test]
    fn a_small_bump_of_the_swinging_ankle_is_not_a_touch_down() {
        let (knee, mut ankle) = synthetic(5);
        // A 4 deg bump in late swing, at 95-98 % of each cycle.
        for (i, a) in ankle.iter_mut().enumerate() {
            let p = (i % 1000) as f64 / 1000.0;
            if (0.95..0.98).contains(&p) {
                *a += 0.07 * ((p - 0.95) / 0.03 * std::f64::consts::PI).sin();
            }
        }
        let rise = 0.25 * range_5_95(&ankle);
        assert_eq!(touch_downs(&knee, &ankle, rise), vec![1050, 2050, 3050, 4050]);
        // With a threshold below the bump, the bump would be taken (what the relative threshold avoids).
        assert_ne!(touch_downs(&knee, &ankle, 0.03), vec![1050, 2050, 3050, 4050]);
    }

    #[test]
    fn toe_off_from_ground_force_and_from_kinematics() {
        let (knee, ankle) = synthetic(3);
        let grf: Vec<f64> = (0..3000).map(|i| if (i % 1000) >= 50 && (i % 1000) < 620 { 20.0 } else { 0.0 }).collect();
        assert_eq!(toe_off(1050, 2050, &knee, &ankle, Some(&grf), 1.0), 1620);
        // Kinematic fallback: the ankle's deepest plantarflexion in the second half (first at 80 %).
        assert_eq!(toe_off(1050, 2050, &knee, &ankle, None, 1.0), 1800);
    }

    #[test]
    fn normalisation_and_statistics() {
        let s: Vec<f64> = (0..=100).map(|i| i as f64).collect();
        assert_eq!(normalise(&s, 0, 100, 11), (0..=10).map(|k| 10.0 * k as f64).collect::<Vec<_>>());
        let (m, sd) = mean_sd(&[vec![1.0, 2.0], vec![3.0, 2.0]]);
        assert_eq!(m, vec![2.0, 2.0]);
        assert!((sd[0] - 2f64.sqrt()).abs() < 1e-12 && sd[1] == 0.0);
    }
}
