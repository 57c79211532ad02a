//! The recording's time series, sent column by column (one chunk per quantity and run).

use ecowalker_model::Recording;
use ecowalker_model::conventions::{Joint, MOTORS, Side};
use ecowalker_model::recording::channels;
use rerun::RecordingStream;

use crate::{ViewerError, paths, style};

/// One plotted quantity: its entity path, the CSV column, and the factor to the plotted unit.
struct Series {
    path: String,
    column: String,
    scale: f64,
    width: f32,
    alpha: u8,
}

fn catalogue(run: &str) -> Vec<Series> {
    let deg = 180.0 / std::f64::consts::PI;
    let s = |path: String, column: String, scale: f64| Series { path, column, scale, width: 1.5, alpha: 255 };
    let mut v = Vec::new();
    for side in Side::BOTH {
        for joint in Joint::ALL {
            v.push(s(paths::angle(side, joint, run), channels::angle(side, joint), deg));
        }
    }
    for &(side, joint) in &MOTORS {
        v.push(Series {
            alpha: 140,
            width: 1.0,
            ..s(paths::reference(side, joint, run), channels::reference(side, joint), deg)
        });
        v.push(s(paths::current(side, joint, run), channels::current(side, joint), 1.0));
        v.push(s(paths::motor_power(side, joint, run), channels::power(side, joint), 1.0));
    }
    v.push(s(paths::total_power(run), channels::TOTAL_POWER.into(), 1.0));
    for side in Side::BOTH {
        v.push(s(paths::grf(side, "x", run), channels::grf_x(side), 1.0));
        v.push(s(paths::grf(side, "z", run), channels::grf_z(side), 1.0));
        let [sol, gas, vas, _, tendon] = channels::springs(side);
        for (name, col) in [("sol_n", sol), ("gas_n", gas), ("vas_n", vas), ("toe_tendon_n", tendon)] {
            v.push(s(paths::spring(side, name, run), col, 1.0));
        }
        v.push(s(paths::ankle_power(side, "paper_w", run), channels::ankle_power_paper(side), 1.0));
        v.push(Series {
            alpha: 140,
            ..s(paths::ankle_power(side, "spring_w", run), channels::ankle_power_spring(side), 1.0)
        });
    }
    v
}

/// Default rate of the time series sent to Rerun, Hz. The recording keeps every sample; at 1 kHz a
/// 120 s walk would make an `.rrd` of about 95 MB (each row of each series carries a 16-byte row id).
pub const DEFAULT_RATE_HZ: f64 = 250.0;

/// Every `stride`-th sample: the stride that brings a recording's rate down to `rate_hz`.
pub fn stride(recording: &Recording, rate_hz: f64) -> usize {
    let Ok(t) = recording.get(channels::TIME) else { return 1 };
    if t.len() < 2 || rate_hz <= 0.0 {
        return 1;
    }
    stride_for((t.len() - 1) as f64 / (t[t.len() - 1] - t[0]), rate_hz)
}

/// The stride that brings samples at `native_hz` down to `rate_hz` (at least 1).
pub fn stride_for(native_hz: f64, rate_hz: f64) -> usize {
    (native_hz / rate_hz).round().max(1.0) as usize
}

/// The series' styles of run `run` (colour, name, width): static, sent before the data.
pub fn log_styles(rec: &RecordingStream, recording: &Recording, run: &str, color: [u8; 3]) -> Result<(), ViewerError> {
    for s in catalogue(run).into_iter().filter(|s| recording.get(&s.column).is_ok()) {
        let style = rerun::SeriesLines::new()
            .with_colors([style::rgba(color, s.alpha)])
            .with_names([run.to_string()])
            .with_widths([s.width]);
        rec.log_static(s.path.as_str(), &style)?;
    }
    for &(side, joint) in &MOTORS {
        if low_gain_rows(recording, side, joint).next().is_some() {
            let style = rerun::SeriesPoints::new()
                .with_colors([style::rgba(style::LOW_GAIN, 255)])
                .with_names([format!("{run}: low gain")])
                .with_marker_sizes([1.5]);
            rec.log_static(paths::low_gain(side, joint, run), &style)?;
        }
    }
    Ok(())
}

/// The rows where the gain schedule scales a motor's kp or kd (none without the factor columns).
fn low_gain_rows(recording: &Recording, side: Side, joint: Joint) -> impl Iterator<Item = usize> {
    let kp = recording.get(&channels::kp_factor(side, joint)).unwrap_or_default();
    let kd = recording.get(&channels::kd_factor(side, joint)).unwrap_or_default();
    (0..kp.len().min(kd.len())).filter(move |&i| kp[i] != 1.0 || kd[i] != 1.0)
}

/// Sends the rows of `rows` whose index is a multiple of `stride`, for run `run` (styles: see
/// [`log_styles`]). Columns the recording lacks (a robot recording has no ground forces) are left out.
pub fn log(
    rec: &RecordingStream,
    recording: &Recording,
    run: &str,
    rows: std::ops::Range<usize>,
    stride: usize,
) -> Result<(), ViewerError> {
    let time = recording.get(channels::TIME)?;
    let picked: Vec<usize> = (rows.start.div_ceil(stride) * stride..rows.end).step_by(stride).collect();
    if picked.is_empty() {
        return Ok(());
    }
    let times = rerun::TimeColumn::new_duration_secs(paths::TIME, picked.iter().map(|&i| time[i]));
    for s in catalogue(run) {
        let Ok(col) = recording.get(&s.column) else { continue };
        let values = picked.iter().map(|&i| col[i] * s.scale);
        rec.send_columns(s.path.as_str(), [times.clone()], rerun::Scalars::new(values).columns_of_unit_batches()?)?;
    }
    // The low-gain windows: the angle again, as points, at the picked rows inside a window.
    let deg = 180.0 / std::f64::consts::PI;
    for &(side, joint) in &MOTORS {
        let inside: Vec<usize> =
            low_gain_rows(recording, side, joint).filter(|&i| rows.contains(&i) && i % stride == 0).collect();
        if inside.is_empty() {
            continue;
        }
        let angle = recording.get(&channels::angle(side, joint))?;
        let times = rerun::TimeColumn::new_duration_secs(paths::TIME, inside.iter().map(|&i| time[i]));
        let values = rerun::Scalars::new(inside.iter().map(|&i| angle[i] * deg));
        rec.send_columns(paths::low_gain(side, joint, run), [times], values.columns_of_unit_batches()?)?;
    }
    Ok(())
}
