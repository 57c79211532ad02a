//! Interpolation of a recording onto a uniform grid (the paper: ~600 Hz uneven samples to 1000 Hz).

use std::borrow::Cow;

use crate::error::AnalysisError;
use crate::recording::{Recording, channels};

/// True when the samples are already uniform at `rate_hz` (within a nanosecond).
fn is_uniform(time: &[f64], rate_hz: f64) -> bool {
    let h = 1.0 / rate_hz;
    time.windows(2).all(|w| ((w[1] - w[0]) - h).abs() < 1e-9)
}

/// The recording on a uniform grid `t0 + k / rate_hz` by linear interpolation; an already uniform
/// recording is borrowed as it is (no copy of a 100 MB recording).
pub fn to_uniform(rec: &Recording, rate_hz: f64) -> Result<Cow<'_, Recording>, AnalysisError> {
    let time = rec.get(channels::TIME)?;
    if time.len() < 2 {
        return Err(AnalysisError::TooShort(format!("{} samples", time.len())));
    }
    for (i, w) in time.windows(2).enumerate() {
        if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
            return Err(AnalysisError::TimeNotIncreasing(i + 1));
        }
    }
    if is_uniform(time, rate_hz) {
        return Ok(Cow::Borrowed(rec));
    }
    let t0 = time[0];
    let n = ((time[time.len() - 1] - t0) * rate_hz).floor() as usize + 1;
    let grid: Vec<f64> = (0..n).map(|k| t0 + k as f64 / rate_hz).collect();
    let columns = rec
        .names
        .iter()
        .zip(&rec.columns)
        .map(|(name, col)| {
            if name == channels::TIME {
                return grid.clone();
            }
            interpolate(time, col, &grid)
        })
        .collect();
    Ok(Cow::Owned(Recording { names: rec.names.clone(), columns }))
}

/// `values` (sampled at the increasing `time`, at least two samples) at the increasing times `at`,
/// by linear interpolation; held at the end values outside `time`.
pub fn interpolate(time: &[f64], values: &[f64], at: &[f64]) -> Vec<f64> {
    let mut j = 0;
    at.iter()
        .map(|&t| {
            while j + 2 < time.len() && time[j + 1] <= t {
                j += 1;
            }
            let (ta, tb) = (time[j], time[j + 1]);
            let s = ((t - ta) / (tb - ta)).clamp(0.0, 1.0);
            values[j] + s * (values[j + 1] - values[j])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uneven_samples_are_interpolated_onto_the_grid() {
        // ~600 Hz uneven samples of a line: interpolation must be exact.
        let t: Vec<f64> = (0..600).map(|k| k as f64 / 600.0 + if k % 3 == 1 { 3e-4 } else { 0.0 }).collect();
        let y: Vec<f64> = t.iter().map(|t| 2.0 * t + 1.0).collect();
        let rec = Recording { names: vec!["time_s".into(), "y".into()], columns: vec![t, y] };
        let out = to_uniform(&rec, 1000.0).unwrap();
        let tt = out.get("time_s").unwrap();
        let yy = out.get("y").unwrap();
        assert_eq!(tt.len(), 999);
        for (t, y) in tt.iter().zip(yy) {
            assert!((y - (2.0 * t + 1.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn time_must_increase() {
        let rec = Recording { names: vec!["time_s".into()], columns: vec![vec![0.0, 0.1, 0.1]] };
        assert_eq!(to_uniform(&rec, 1000.0).unwrap_err(), AnalysisError::TimeNotIncreasing(2));
    }
}
