//! docs/model.md's drawing of the robot (SVG), from the model's own geometry: the segments at the
//! default configuration's lengths, the joints, the five spring-tendons of a leg, the rocker sole
//! and the foot's contact points, so that the picture cannot drift from the model.

use std::fmt::Write as _;

use anyhow::Result;
use ecowalker_model::physics::kinematics::{self, V2};
use ecowalker_model::{Model, presets};

/// Pixels per metre, and the picture's size.
const SCALE: f64 = 1400.0;
const WIDTH: f64 = 900.0;
const HEIGHT: f64 = 860.0;
/// The near leg in stance and the far one in swing, as (hip, knee, ankle, toe) in the paper's
/// signs, deg: a pose that shows every part apart.
const STANCE_DEG: [f64; 4] = [-8.0, 12.0, 6.0, 0.0];
const SWING_DEG: [f64; 4] = [22.0, 55.0, -12.0, 10.0];

struct Svg {
    text: String,
    /// The image coordinates of the model's origin: the belt below the trunk.
    origin: (f64, f64),
}

impl Svg {
    fn px(&self, p: V2) -> (f64, f64) {
        (self.origin.0 + p.x * SCALE, self.origin.1 - p.y * SCALE)
    }
    fn line(&mut self, a: V2, b: V2, style: &str) {
        let ((x1, y1), (x2, y2)) = (self.px(a), self.px(b));
        let _ = writeln!(self.text, r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" {style}/>"#);
    }
    fn polyline(&mut self, points: &[V2], style: &str) {
        let pts: Vec<String> = points.iter().map(|&p| self.px(p)).map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
        let _ = writeln!(self.text, r#"<polyline points="{}" fill="none" {style}/>"#, pts.join(" "));
    }
    fn circle(&mut self, c: V2, r: f64, style: &str) {
        let (x, y) = self.px(c);
        let _ = writeln!(self.text, r#"<circle cx="{x:.1}" cy="{y:.1}" r="{r:.1}" {style}/>"#);
    }
    fn triangle(&mut self, tip: V2) {
        let (x, y) = self.px(tip);
        let _ = writeln!(
            self.text,
            r#"<polygon points="{x:.1},{y:.1} {:.1},{:.1} {:.1},{:.1}" fill="{CONTACT}"/>"#,
            x - 6.0,
            y + 10.0,
            x + 6.0,
            y + 10.0
        );
    }
    /// A label at `at` offset by (dx, dy) pixels, with a thin leader line back to `at`.
    fn label(&mut self, at: V2, dx: f64, dy: f64, text: &str, color: &str) {
        let (x, y) = self.px(at);
        let (lx, ly) = (x + dx, y + dy);
        let anchor = if dx < 0.0 { "end" } else { "start" };
        let _ = writeln!(
            self.text,
            r##"<line x1="{x:.1}" y1="{y:.1}" x2="{lx:.1}" y2="{ly:.1}" stroke="#999" stroke-width="0.8"/>"##
        );
        let _ = writeln!(
            self.text,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="{anchor}" fill="{color}">{text}</text>"#,
            lx + if dx < 0.0 { -3.0 } else { 3.0 },
            ly + 4.0
        );
    }
}

const BODY: &str = "#1b5e20";
const FAR: &str = "#81a784";
const TENDON: &str = "#c62828";
const JOINT: &str = "#0d47a1";
const CONTACT: &str = "#ef6c00";

/// The drawing as SVG text.
// Long because: the drawing is a list of shapes in the order they are drawn, each a line.
pub fn svg() -> Result<String> {
    let config = presets::preset("gas-sol")?;
    let model = Model::from_config(&config);
    let rad = |d: [f64; 4]| d.map(f64::to_radians);
    // The hip's height that puts the stance foot's lowest point on the belt.
    let probe = kinematics::leg_points(&model, V2::zeros(), rad(STANCE_DEG));
    let sole = sole_points(&model, &probe);
    let lowest = sole.iter().chain(&probe[3..]).map(|p| p.y).fold(f64::INFINITY, f64::min);
    let hip = V2::new(0.0, -lowest);
    let mut svg = Svg { text: String::new(), origin: (WIDTH * 0.52, HEIGHT - 150.0) };
    let _ = writeln!(
        svg.text,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="15">"#
    );
    let _ = writeln!(svg.text, r#"<rect width="100%" height="100%" fill="white"/>"#);
    // The belt.
    svg.line(V2::new(-0.3, 0.0), V2::new(0.3, 0.0), r##"stroke="#555" stroke-width="3""##);
    let (belt_x, belt_y) = svg.px(V2::new(-0.3, 0.0));
    let _ = writeln!(
        svg.text,
        r##"<text x="{belt_x:.1}" y="{:.1}" fill="#555">treadmill belt, moving backwards</text>"##,
        belt_y + 75.0
    );
    // The trunk, on the boom.
    let c = config.body.trunk_length_m;
    let top = hip + V2::new(model.pitch.sin(), model.pitch.cos()) * c;
    svg.line(hip, top, &format!(r#"stroke="{BODY}" stroke-width="14" stroke-linecap="round""#));
    svg.label(
        (hip + top) / 2.0,
        60.0,
        -20.0,
        &format!("trunk {:.0} mm, pitch locked (boom: x, z free)", c * 1000.0),
        BODY,
    );
    // The far leg, in swing, lighter and without labels.
    let far = kinematics::leg_points(&model, hip, rad(SWING_DEG));
    draw_leg(&mut svg, &model, &far, FAR, 0.45);
    // The near leg, in stance, labelled.
    let near = kinematics::leg_points(&model, hip, rad(STANCE_DEG));
    draw_leg(&mut svg, &model, &near, BODY, 1.0);
    let [h, k, a, heel, ball, tip] = near;
    let seg = &model.seg;
    svg.label(h, 40.0, -30.0, "hip (motor)", JOINT);
    svg.label(k, 60.0, 0.0, "knee (motor)", JOINT);
    svg.label(a, 110.0, -35.0, "ankle (passive)", JOINT);
    svg.label(ball, 130.0, -40.0, "toe joint (passive)", JOINT);
    svg.label((h + k) / 2.0, -150.0, 10.0, &format!("thigh {:.0} mm", seg.thigh_length * 1000.0), BODY);
    svg.label((k + a) / 2.0, -150.0, 30.0, &format!("shank {:.0} mm", seg.shank_length * 1000.0), BODY);
    svg.label((ball + tip) / 2.0, 150.0, 28.0, &format!("toe {:.0} mm", seg.toe_length * 1000.0), BODY);
    let [sol, gas, vas, tendon] = ecowalker_viewer::animation::tendon_ends(&model, near);
    let mid = |(p, q): (V2, V2), f: f64| p + (q - p) * f;
    svg.label(mid(sol, 0.5), -130.0, 10.0, "SOL (ankle)", TENDON);
    svg.label(mid(gas, 0.35), -150.0, -30.0, "GAS (knee and ankle)", TENDON);
    svg.label(mid(vas, 0.5), 110.0, -40.0, "VAS (knee)", TENDON);
    svg.label(mid(tendon, 0.25), 120.0, -60.0, "toe tendon (thigh to toe)", TENDON);
    svg.label(ball, 130.0, -14.0, "toe spring (at the toe joint)", TENDON);
    // Contact points: the heel, the rocker's lowest point, the toe tip.
    let sole = sole_points(&model, &near);
    let bottom = sole.iter().copied().min_by(|p, q| p.y.total_cmp(&q.y)).unwrap_or(heel);
    for p in [heel, bottom, tip] {
        svg.triangle(p);
    }
    svg.label(heel, -90.0, 35.0, "heel", CONTACT);
    svg.label(
        bottom,
        40.0,
        82.0,
        &format!("rocker sole (radius {:.0} mm): contact at its lowest point", seg.sole_radius * 1000.0),
        CONTACT,
    );
    svg.label(tip, 60.0, 42.0, "toe tip", CONTACT);
    // The legend.
    let legend = [
        (BODY, "segment (near leg; the far leg lighter)"),
        (JOINT, "joint"),
        (TENDON, "spring-tendon"),
        (CONTACT, "ground contact point"),
    ];
    for (i, (color, text)) in legend.iter().enumerate() {
        let y = 30.0 + 24.0 * i as f64;
        let _ = writeln!(svg.text, r#"<rect x="20" y="{:.1}" width="14" height="14" fill="{color}"/>"#, y - 11.0);
        let _ = writeln!(svg.text, r#"<text x="42" y="{y:.1}">{text}</text>"#);
    }
    let _ = writeln!(
        svg.text,
        r##"<text x="20" y="{:.1}" fill="#555">EcoWalker, GAS+SOL, the model's geometry (ecowalker figures --table robot-drawing)</text>"##,
        HEIGHT - 14.0
    );
    svg.text.push_str("</svg>\n");
    Ok(svg.text)
}

/// One leg: thigh, shank, the foot (ankle, heel, toe joint) with its sole, the toe, the joints and
/// the spring-tendons; `weight` scales the strokes' opacity.
fn draw_leg(svg: &mut Svg, model: &Model, p: &[V2; 6], color: &str, weight: f64) {
    let [h, k, a, heel, ball, tip] = *p;
    let stroke = |w: f64| {
        format!(
            r#"stroke="{color}" stroke-width="{w}" stroke-linecap="round" stroke-linejoin="round" opacity="{weight}""#
        )
    };
    svg.polyline(&[h, k, a], &stroke(9.0));
    svg.polyline(&[a, heel], &stroke(6.0));
    svg.polyline(&[a, ball], &stroke(6.0));
    let mut sole = vec![heel];
    sole.extend(sole_points(model, p));
    sole.push(ball);
    svg.polyline(&sole, &stroke(4.0));
    svg.polyline(&[ball, tip], &stroke(6.0));
    if weight < 1.0 {
        // The far leg: its segments only, so that the near leg's tendons read clearly.
        for j in [h, k, a, ball] {
            svg.circle(j, 5.0, &format!(r#"fill="white" stroke="{color}" stroke-width="2""#));
        }
        return;
    }
    let tendon = format!(r#"stroke="{TENDON}" stroke-width="2.5""#);
    for (from, to) in ecowalker_viewer::animation::tendon_ends(model, *p) {
        svg.line(from, to, &tendon);
    }
    // The toe spring: a coil drawn around the toe joint.
    let coil: Vec<V2> = (0..=24)
        .map(|i| {
            let t = i as f64 / 24.0 * std::f64::consts::PI * 1.5 + 0.8;
            ball + V2::new(t.cos(), t.sin()) * (0.007 + 0.002 * (i % 2) as f64)
        })
        .collect();
    svg.polyline(&coil, &format!(r#"stroke="{TENDON}" stroke-width="2""#));
    for j in [h, k, a, ball] {
        svg.circle(j, 6.0, &format!(r#"fill="white" stroke="{JOINT}" stroke-width="3""#));
    }
}

/// Points along the rocker sole between the heel and the toe joint (none for a flat foot): the
/// arc of the sole's radius about its centre, placed by the foot's own frame.
fn sole_points(model: &Model, p: &[V2; 6]) -> Vec<V2> {
    let seg = &model.seg;
    if seg.sole_radius <= 0.0 {
        return Vec::new();
    }
    let [_, _, ankle, heel, ball, _] = *p;
    // The foot's rotation: its frame's heel-to-toe-joint chord against the world's.
    let chord_foot = V2::new(seg.toe_joint[0] - seg.heel[0], seg.toe_joint[1] - seg.heel[1]);
    let chord_world = ball - heel;
    let turn = chord_world.y.atan2(chord_world.x) - chord_foot.y.atan2(chord_foot.x);
    let (s, c) = turn.sin_cos();
    let to_world = |f: [f64; 2]| ankle + V2::new(c * f[0] - s * f[1], s * f[0] + c * f[1]);
    let centre = to_world(seg.sole_centre);
    let (from, to) = (heel - centre, ball - centre);
    // The sole is the minor arc between them (its chord is short against its radius).
    let a0 = from.y.atan2(from.x);
    let mut d = to.y.atan2(to.x) - a0;
    if d > std::f64::consts::PI {
        d -= std::f64::consts::TAU;
    } else if d < -std::f64::consts::PI {
        d += std::f64::consts::TAU;
    }
    let a1 = a0 + d;
    (1..20)
        .map(|i| a0 + (a1 - a0) * i as f64 / 20.0)
        .map(|t| centre + V2::new(t.cos(), t.sin()) * seg.sole_radius)
        .collect()
}
