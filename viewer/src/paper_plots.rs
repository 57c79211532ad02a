//! The paper's figures from the cycle-averaged analysis: joint angles (Fig. 2) and ankle power
//! (Fig. 3) as mean ± SD over 0-100 % of the cycle with the toe-off line, and the knee-vs-ankle
//! phase plot (Fig. 4). Each is drawn in a 2D view (y up) and, for the curves, also sent on the
//! `gait_percent` timeline for time series views.

use ecowalker_model::analysis::{Analysis, Curves, CycleCurve};
use ecowalker_model::human::HumanReference;
use rerun::RecordingStream;
use rerun::components::LineStrip2D;

use crate::{ViewerError, paths, style};

/// A 2D figure: how values map to the drawing (x = gait %, y = value * y_scale, y up).
struct Frame {
    name: &'static str,
    quantity: &'static str,
    y_scale: f64,
    y_range: (f64, f64),
    y_ticks: &'static [f64],
    unit: &'static str,
}

const FIGURES: [Frame; 4] = [
    Frame {
        name: "hip",
        quantity: "hip_deg",
        y_scale: 0.8,
        y_range: (-30.0, 45.0),
        y_ticks: &[-20.0, 0.0, 20.0, 40.0],
        unit: "deg",
    },
    Frame {
        name: "knee",
        quantity: "knee_deg",
        y_scale: 0.6,
        y_range: (-5.0, 80.0),
        y_ticks: &[0.0, 20.0, 40.0, 60.0, 80.0],
        unit: "deg",
    },
    Frame {
        name: "ankle",
        quantity: "ankle_deg",
        y_scale: 1.2,
        y_range: (-25.0, 20.0),
        y_ticks: &[-20.0, -10.0, 0.0, 10.0],
        unit: "deg",
    },
    Frame {
        name: "ankle_power",
        quantity: "ankle_power_w",
        y_scale: 6.0,
        // Up to 12 W: the human reference's push-off peak, per kg times the robot's mass, is about 11 W.
        y_range: (-4.0, 12.0),
        y_ticks: &[-4.0, 0.0, 4.0, 8.0, 12.0],
        unit: "W",
    },
];

/// Drawing units per degree in the phase plot.
const PHASE_SCALE: f64 = 2.0;

fn pt(x: f64, y: f64) -> [f32; 2] {
    [x as f32, -y as f32]
}

fn curve_of<'a>(c: &'a Curves, quantity: &str) -> &'a CycleCurve {
    match quantity {
        "hip_deg" => &c.hip_deg,
        "knee_deg" => &c.knee_deg,
        "ankle_deg" => &c.ankle_deg,
        _ => &c.ankle_power_w,
    }
}

/// The name the human reference's curves are logged under, as a run (hide its entities to hide them).
pub const HUMAN: &str = "human";
/// The human reference's gray, as the paper draws its human data.
pub const HUMAN_COLOR: [u8; 3] = [150, 150, 150];

/// The human reference in gray, in every figure: its ankle power per kg times the robot's mass
/// `robot_mass_kg` (so that the peaks compare per kg, as the paper compares them); `slot` is its
/// row in the figures' legends.
pub fn log_human(
    rec: &RecordingStream,
    h: &HumanReference,
    robot_mass_kg: f64,
    slot: usize,
) -> Result<(), ViewerError> {
    let curves = h.curves_for(robot_mass_kg);
    log_curves(rec, &curves, h.toe_off_percent, HUMAN, HUMAN_COLOR, slot)
}

/// Axes of the figures (once, whatever the runs).
pub fn log_axes(rec: &RecordingStream) -> Result<(), ViewerError> {
    let grey = rerun::Color::from_rgb(150, 150, 150);
    for f in &FIGURES {
        let (lo, hi) = (f.y_range.0 * f.y_scale, f.y_range.1 * f.y_scale);
        let strips = vec![
            LineStrip2D::from_iter([pt(0.0, 0.0), pt(100.0, 0.0)]),
            LineStrip2D::from_iter([pt(0.0, lo), pt(0.0, hi)]),
        ];
        rec.log_static(
            paths::figure_axes(f.name),
            &rerun::LineStrips2D::new(strips).with_colors([grey]).with_radii([0.15]),
        )?;
        let mut labels = Vec::new();
        let mut at = Vec::new();
        for p in [0.0, 25.0, 50.0, 75.0, 100.0] {
            at.push(pt(p, lo - 4.0));
            labels.push(format!("{p:.0} %"));
        }
        for &y in f.y_ticks {
            at.push(pt(-6.0, y * f.y_scale));
            labels.push(format!("{y} {}", f.unit));
        }
        rec.log_static(
            format!("{}/labels", paths::figure_axes(f.name)),
            &rerun::Points2D::new(at).with_labels(labels).with_radii([0.3]).with_colors([grey]),
        )?;
    }
    // Phase plot axes: ankle (x) -25..20 deg, knee (y) 0..40 deg (stance), PHASE_SCALE units per degree.
    let k = PHASE_SCALE;
    let strips = vec![
        LineStrip2D::from_iter([pt(-25.0 * k, 0.0), pt(20.0 * k, 0.0)]),
        LineStrip2D::from_iter([pt(0.0, -2.0 * k), pt(0.0, 40.0 * k)]),
    ];
    rec.log_static(
        paths::figure_axes("phase"),
        &rerun::LineStrips2D::new(strips).with_colors([grey]).with_radii([0.3]),
    )?;
    rec.log_static(
        format!("{}/labels", paths::figure_axes("phase")),
        // The axis title a row below the tick labels, which it would otherwise cover.
        &rerun::Points2D::new([
            pt(20.0 * k, -8.0 * k),
            pt(0.0, 41.0 * k),
            pt(-20.0 * k, -3.0 * k),
            pt(10.0 * k, -3.0 * k),
        ])
        .with_labels(["ankle DF [deg]", "knee flexion 40 deg", "-20", "10"])
        .with_radii([0.3])
        .with_colors([grey]),
    )?;
    Ok(())
}

/// The cycle-averaged curves and figures of one run; `slot` is its row in the figures' legends.
pub fn log_run(rec: &RecordingStream, a: &Analysis, run: &str, color: [u8; 3], slot: usize) -> Result<(), ViewerError> {
    log_curves(rec, &a.curves, a.summary.toe_off_percent, run, color, slot)
}

/// A run's entry in a figure's legend: its name on a dot of its colour, the `slot`-th entry from
/// `at` on, `step` drawing units apart, away from the curves so that names never sit on them.
fn log_legend(
    rec: &RecordingStream,
    figure: &str,
    (run, color): (&str, [u8; 3]),
    at: (f64, f64),
    step: (f64, f64),
    slot: usize,
) -> Result<(), ViewerError> {
    let n = slot as f64;
    rec.log_static(
        paths::figure(figure, run, "legend"),
        &rerun::Points2D::new([pt(at.0 + step.0 * n, at.1 + step.1 * n)])
            .with_colors([style::rgb(color)])
            .with_radii([1.2])
            .with_labels([run]),
    )?;
    Ok(())
}

/// Averaged curves with their toe-off, as one run's figures.
fn log_curves(
    rec: &RecordingStream,
    curves: &Curves,
    toe_off: f64,
    run: &str,
    color: [u8; 3],
    slot: usize,
) -> Result<(), ViewerError> {
    let percent = rerun::TimeColumn::new_sequence(paths::GAIT_PERCENT, 0..curves.percent.len() as i64);
    for f in &FIGURES {
        let c = curve_of(curves, f.quantity);
        // On the gait_percent timeline: mean, mean + SD, mean - SD.
        let parts: [(&str, Vec<f64>, f32, u8); 3] = [
            ("mean", c.mean.clone(), 2.5, 255),
            ("upper", c.mean.iter().zip(&c.sd).map(|(m, s)| m + s).collect(), 1.0, 110),
            ("lower", c.mean.iter().zip(&c.sd).map(|(m, s)| m - s).collect(), 1.0, 110),
        ];
        for (part, values, width, alpha) in &parts {
            let path = paths::cycle(f.quantity, run, part);
            rec.log_static(
                path.as_str(),
                &rerun::SeriesLines::new()
                    .with_colors([style::rgba(color, *alpha)])
                    .with_names([format!("{run} {part}")])
                    .with_widths([*width]),
            )?;
            rec.send_columns(
                path.as_str(),
                [percent.clone()],
                rerun::Scalars::new(values.iter().copied()).columns_of_unit_batches()?,
            )?;
        }
        // In the 2D figure: the band's edges faint, the mean bold, the toe-off line dashed.
        let line = |values: &[f64]| {
            LineStrip2D::from_iter(curves.percent.iter().zip(values).map(|(&p, &v)| pt(p, v * f.y_scale)))
        };
        rec.log_static(
            paths::figure(f.name, run, "sd"),
            &rerun::LineStrips2D::new([line(&parts[1].1), line(&parts[2].1)])
                .with_colors([style::rgba(color, 90)])
                .with_radii([0.2]),
        )?;
        rec.log_static(
            paths::figure(f.name, run, "mean"),
            &rerun::LineStrips2D::new([line(&c.mean)]).with_colors([style::rgb(color)]).with_radii([0.5]),
        )?;
        let (lo, hi) = (f.y_range.0 * f.y_scale, f.y_range.1 * f.y_scale);
        // A row above the figure: its width holds the curves.
        log_legend(rec, f.name, (run, color), (8.0, hi + 6.0), (22.0, 0.0), slot)?;
        let dashes: Vec<LineStrip2D> = (0..12)
            .map(|k| {
                let y0 = lo + (hi - lo) * k as f64 / 12.0;
                LineStrip2D::from_iter([pt(toe_off, y0), pt(toe_off, y0 + (hi - lo) / 24.0)])
            })
            .collect();
        rec.log_static(
            paths::figure(f.name, run, "toe_off"),
            &rerun::LineStrips2D::new(dashes).with_colors([style::rgba(color, 200)]).with_radii([0.25]),
        )?;
    }
    log_phase_plot(rec, curves, toe_off, run, color, slot)
}

/// Knee (y) against ankle (x) from touch-down (circle) to toe-off (triangle): each cycle faint, the mean bold.
fn log_phase_plot(
    rec: &RecordingStream,
    c: &Curves,
    toe_off: f64,
    run: &str,
    color: [u8; 3],
    slot: usize,
) -> Result<(), ViewerError> {
    let k = PHASE_SCALE;
    // A column right of the stance loops.
    log_legend(rec, "phase", (run, color), (30.0 * k, 40.0 * k), (0.0, -10.0), slot)?;
    let last = ((toe_off.round() as usize) + 1).min(c.percent.len());
    let stance = |ankle: &[f64], knee: &[f64]| {
        LineStrip2D::from_iter(ankle[..last].iter().zip(&knee[..last]).map(|(&x, &y)| pt(k * x, k * y)))
    };
    let cycles: Vec<LineStrip2D> =
        c.ankle_cycles_deg.iter().zip(&c.knee_cycles_deg).map(|(x, y)| stance(x, y)).collect();
    rec.log_static(
        paths::figure("phase", run, "cycles"),
        &rerun::LineStrips2D::new(cycles).with_colors([style::rgba(color, 40)]).with_radii([0.15]),
    )?;
    let (ankle, knee) = (&c.ankle_deg.mean, &c.knee_deg.mean);
    rec.log_static(
        paths::figure("phase", run, "mean"),
        &rerun::LineStrips2D::new([stance(ankle, knee)]).with_colors([style::rgb(color)]).with_radii([0.6]),
    )?;
    rec.log_static(
        paths::figure("phase", run, "touch_down"),
        &rerun::Points2D::new([pt(k * ankle[0], k * knee[0])]).with_colors([style::rgb(color)]).with_radii([2.0]),
    )?;
    let (x, y) = (k * ankle[last - 1], k * knee[last - 1]);
    let r = 2.5;
    let triangle = LineStrip2D::from_iter([pt(x, y + r), pt(x - r, y - r * 0.8), pt(x + r, y - r * 0.8), pt(x, y + r)]);
    rec.log_static(
        paths::figure("phase", run, "toe_off"),
        &rerun::LineStrips2D::new([triangle]).with_colors([style::rgb(color)]).with_radii([0.5]),
    )?;
    Ok(())
}
