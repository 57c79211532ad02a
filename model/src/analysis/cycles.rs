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

/// The 5th and 95th percentiles of a signal (the elements a sort would put at those ranks; selected,
/// not sorted: a walk's signals are 10^5 samples long).
fn percentiles_5_95(x: &[f64]) -> (f64, f64) {
    let mut v: Vec<f64> = x.to_vec();
    let rank = |p: f64| ((v.len() - 1) as f64 * p) as usize;
    let (lo, hi) = (rank(0.05), rank(0.95));
    let hi_value = *v.select_nth_unstable_by(hi, f64::total_cmp).1;
    if lo == hi {
        return (hi_value, hi_value);
    }
    // Everything below `hi` is now left of it: the low rank is selected among those.
    let lo_value = *v[..hi].select_nth_unstable_by(lo, f64::total_cmp).1;
    (lo_value, hi_value)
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
/// `threshold` before the next swing peak of the knee; without one (the robot's own recordings), the
/// ankle's deepest plantarflexion between the cycle's middle and that knee peak: the end of
/// push-off. (Not in the whole second half: a swing foot that hangs plantarflexed before it lands
/// is deeper at the cycle's end, which put toe-off at 99.8 % of a cycle of the rocker-sole gait.)
pub fn toe_off(td: usize, next_td: usize, knee: &[f64], ankle: &[f64], grf_z: Option<&[f64]>, threshold: f64) -> usize {
    let len = next_td - td;
    let knee_peak = (td + len / 4..next_td).max_by(|&a, &b| knee[a].total_cmp(&knee[b])).unwrap_or(next_td - 1);
    if let Some(f) = grf_z {
        let drop = (td + 1..=knee_peak).rev().find(|&i| f[i - 1] >= threshold && f[i] < threshold);
        if let Some(i) = drop {
            return i;
        }
    }
    let middle = td + len / 2;
    (middle..=knee_peak.max(middle)).min_by(|&a, &b| ankle[a].total_cmp(&ankle[b])).unwrap_or(middle)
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
        // A foot that plantarflexes further in late swing (from 90 %, to -0.5 rad at 100 %), before
        // it lands: toe-off is still the end of push-off, not the cycle's end.
        let hanging: Vec<f64> = (0..3000)
            .map(|i| {
                let p = (i % 1000) as f64 / 1000.0;
                if p >= 0.9 { -0.38 - 1.2 * (p - 0.9) } else { ankle[i] }
            })
            .collect();
        assert!(hanging[1999] < hanging[1800]);
        assert_eq!(toe_off(1050, 2050, &knee, &hanging, None, 1.0), 1800);
    }

    #[test]
    fn percentiles_are_the_sorted_signals_elements_at_those_ranks() {
        for n in [1, 2, 3, 19, 20, 21, 1000, 4321] {
            // Ties, both zeros and a spread of values, in a scrambled order.
            let x: Vec<f64> = (0..n).map(|i| ((i * 7919 % 101) as f64 - 50.0).max(-0.0) * 0.5 - 3.0).collect();
            let mut sorted = x.clone();
            sorted.sort_by(f64::total_cmp);
            let at = |p: f64| sorted[((n - 1) as f64 * p) as usize];
            let (lo, hi) = super::percentiles_5_95(&x);
            assert_eq!((lo.to_bits(), hi.to_bits()), (at(0.05).to_bits(), at(0.95).to_bits()), "n = {n}");
        }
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
