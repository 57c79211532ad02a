//! The robot itself: an animated side view (y up) with trunk, thigh, shank, foot and toe, the
//! ground moving past, and the spring-tendons between their attachment points coloured by force.
//! Drawn relative to the trunk's fore-aft position, so that a long walk stays in view.

use ecowalker_model::conventions::{Joint, Side};
use ecowalker_model::physics::kinematics::{self, V2};
use ecowalker_model::recording::channels;
use ecowalker_model::{Model, Recording};
use rerun::RecordingStream;
use rerun::components::LineStrip2D;

use crate::{ViewerError, paths, style};

/// Frames per second of the animation (the recording is thinned to this rate).
pub const FPS: f64 = 50.0;
/// Horizontal distance between the robots of overlaid runs, m.
const RUN_SPACING_M: f64 = 0.7;
/// Force drawn fully red, N: SOL, GAS, VAS, toe tendon.
const FULL_FORCE_N: [f64; 4] = [60.0, 60.0, 40.0, 100.0];

fn pt(p: V2, dx: f64) -> [f32; 2] {
    [(p.x + dx) as f32, -p.y as f32]
}

/// Point at fraction `f` from `a` to `b`, shifted `off` metres to the left of the direction a -> b.
fn along(a: V2, b: V2, f: f64, off: f64) -> V2 {
    let d = b - a;
    let n = V2::new(-d.y, d.x) / d.norm().max(1e-9);
    a + d * f + n * off
}

/// Where the four spring-tendons of a leg are drawn, from the leg's points (hip, knee, ankle, heel,
/// toe joint, toe tip): SOL, GAS, VAS and the toe tendon, each between its two ends. A schematic
/// (the model knows them by their pulley radii, not by attachment points), shared by the animation
/// and the docs' drawing of the robot.
pub fn tendon_ends(model: &Model, points: [V2; 6]) -> [(V2, V2); 4] {
    let [h, k, a, heel, _, tip] = points;
    let r = model.springs.r_sol;
    [
        (along(k, a, 0.55, -r), heel),               // SOL: back of the shank to the heel
        (along(h, k, 0.85, -r), heel),               // GAS: back of the thigh, over the knee, to the heel
        (along(h, k, 0.6, r), along(k, a, 0.15, r)), // VAS: front of the thigh to the shin
        (along(h, k, 0.3, r), tip),                  // toe tendon: front of the thigh to the toe
    ]
}

/// Sends `frames` frames of equally many strips each, with their colours and one radius; colours and
/// radii travel with every frame, so that a viewer draws a frame fully as soon as it has it.
fn send_frames(
    rec: &RecordingStream,
    path: String,
    times: &rerun::TimeColumn,
    frames: usize,
    strips: Vec<LineStrip2D>,
    colors: Vec<rerun::Color>,
    radius: f32,
) -> Result<(), ViewerError> {
    let per_frame = strips.len() / frames.max(1);
    let radii = vec![radius; strips.len()];
    rec.send_columns(
        path,
        [times.clone()],
        rerun::LineStrips2D::update_fields()
            .with_strips(strips)
            .with_colors(colors)
            .with_radii(radii)
            .columns(std::iter::repeat_n(per_frame, frames))?,
    )?;
    Ok(())
}

/// Sends the animation of one run; `index` places it beside the others.
pub fn log(
    rec: &RecordingStream,
    recording: &Recording,
    model: &Model,
    run: &str,
    color: [u8; 3],
    index: usize,
) -> Result<(), ViewerError> {
    let time = recording.get(channels::TIME)?;
    let z = recording.get(channels::TRUNK_Z)?;
    let x = recording.get(channels::TRUNK_X)?;
    let joint = |side: Side, j: Joint| recording.get(&channels::angle(side, j));
    let cols: Vec<[&[f64]; 4]> = Side::BOTH
        .iter()
        .map(|&s| Ok([joint(s, Joint::Hip)?, joint(s, Joint::Knee)?, joint(s, Joint::Ankle)?, joint(s, Joint::Toe)?]))
        .collect::<Result<_, ViewerError>>()?;
    let forces: Vec<Option<[&[f64]; 4]>> = Side::BOTH
        .iter()
        .map(|&s| {
            let [sol, gas, vas, _, tendon] = channels::springs(s);
            Some([
                recording.get(&sol).ok()?,
                recording.get(&gas).ok()?,
                recording.get(&vas).ok()?,
                recording.get(&tendon).ok()?,
            ])
        })
        .collect();

    let step = ((time.len() as f64 / (time[time.len() - 1] - time[0]).max(1e-9)) / FPS).round().max(1.0) as usize;
    let frames: Vec<usize> = (0..time.len()).step_by(step).collect();
    let dx = index as f64 * RUN_SPACING_M;
    let (mut body, mut body_colors, mut springs, mut spring_colors, mut ground) =
        (vec![], vec![], vec![], vec![], vec![]);
    let c = model.config.body.trunk_length_m;
    let pitch = model.pitch;
    for &i in &frames {
        let hip = V2::new(0.0, z[i]);
        let top = hip + V2::new(pitch.sin(), pitch.cos()) * c;
        body.push(LineStrip2D::from_iter([pt(hip, dx), pt(top, dx)]));
        body_colors.push(style::rgb(color));
        for (s, side) in Side::BOTH.iter().enumerate() {
            let q = [cols[s][0][i], cols[s][1][i], cols[s][2][i], cols[s][3][i]];
            let [h, k, a, heel, ball, tip] = kinematics::leg_points(model, hip, q);
            // The far (right) leg drawn lighter.
            let shade = if *side == Side::Left { style::rgb(color) } else { style::rgba(color, 120) };
            body.push(LineStrip2D::from_iter([pt(h, dx), pt(k, dx), pt(a, dx), pt(heel, dx), pt(ball, dx), pt(a, dx)]));
            body.push(LineStrip2D::from_iter([pt(ball, dx), pt(tip, dx)]));
            body_colors.extend([shade, shade]);
            let tendons = tendon_ends(model, [h, k, a, heel, ball, tip]);
            for (t, (p0, p1)) in tendons.iter().enumerate() {
                springs.push(LineStrip2D::from_iter([pt(*p0, dx), pt(*p1, dx)]));
                let f = forces[s].map_or(0.0, |f| f[t][i]);
                spring_colors.push(style::force_color(f, FULL_FORCE_N[t]));
            }
        }
        // The ground (or belt), with marks every 10 cm moving past as the robot walks.
        let phase = x[i].rem_euclid(0.1);
        ground.push(LineStrip2D::from_iter([pt(V2::new(-0.45, 0.0), dx), pt(V2::new(0.45, 0.0), dx)]));
        for m in 0..9 {
            let mx = -0.4 + 0.1 * m as f64 - phase;
            ground.push(LineStrip2D::from_iter([pt(V2::new(mx, 0.0), dx), pt(V2::new(mx - 0.02, -0.02), dx)]));
        }
    }
    let times = rerun::TimeColumn::new_duration_secs(paths::TIME, frames.iter().map(|&i| time[i]));
    let n = frames.len();
    let ground_colors = vec![rerun::Color::from_rgb(120, 120, 120); ground.len()];
    send_frames(rec, paths::robot(run, "body"), &times, n, body, body_colors, 0.004)?;
    send_frames(rec, paths::robot(run, "springs"), &times, n, springs, spring_colors, 0.0025)?;
    send_frames(rec, paths::robot(run, "ground"), &times, n, ground, ground_colors, 0.002)?;
    Ok(())
}

/// The run's name above its robot (static; placed as [`log`] places run number `index`).
pub fn log_label(rec: &RecordingStream, run: &str, color: [u8; 3], index: usize) -> Result<(), ViewerError> {
    let dx = index as f64 * RUN_SPACING_M;
    rec.log_static(
        paths::robot(run, "label"),
        &rerun::Points2D::new([[dx as f32, -0.55]])
            .with_labels([run])
            .with_colors([style::rgb(color)])
            .with_radii([0.003]),
    )?;
    Ok(())
}
