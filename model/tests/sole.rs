//! The rocker sole (`body.sole_radius_m`): the foot touches at the lowest point of its arc, or at
//! the end it has rolled past, and that one point carries the rear foot (the toe joint is not
//! counted twice).

use ecowalker_model::physics::dynamics::evaluate;
use ecowalker_model::physics::kinematics::{LegKinematics, V2, leg_into, leg_points, perp};
use ecowalker_model::{Model, presets};

fn model_with(radius_m: f64) -> Model {
    let c = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &[format!("body.sole_radius_m={radius_m}")])
        .unwrap();
    Model::from_config(&c)
}

/// The lowest of `n` points spaced evenly along the arc of radius `r` through `h` and `b` that
/// bulges away from `ankle` (computed from the flat foot's points, not from the model's sole).
fn lowest_on_arc(ankle: V2, h: V2, b: V2, r: f64, n: usize) -> V2 {
    let (mid, chord) = ((h + b) / 2.0, b - h);
    let mut away = perp(chord / chord.norm());
    if away.dot(&(ankle - mid)) > 0.0 {
        away = -away;
    }
    let centre = mid - away * (r * r - chord.norm_squared() / 4.0).sqrt();
    let (a0, a1) = ((h - centre).y.atan2((h - centre).x), (b - centre).y.atan2((b - centre).x));
    // The short way round from h to b (the arc below the chord is less than half the circle).
    let mut span = a1 - a0;
    if span > std::f64::consts::PI {
        span -= 2.0 * std::f64::consts::PI;
    } else if span < -std::f64::consts::PI {
        span += 2.0 * std::f64::consts::PI;
    }
    (0..=n)
        .map(|k| {
            let a = a0 + span * k as f64 / n as f64;
            centre + V2::new(a.cos(), a.sin()) * r
        })
        .min_by(|p, q| p.y.total_cmp(&q.y))
        .unwrap()
}

#[test]
fn the_rocker_touches_at_the_lowest_point_of_its_arc_or_at_the_end_it_rolled_past() {
    let radius = 0.12;
    let (flat, rocker) = (model_with(0.0), model_with(radius));
    let hip = V2::new(0.0, 0.4);
    let (mut interior, mut at_heel, mut at_toe_joint) = (0, 0, 0);
    for ankle_deg in (-40..=40).step_by(2) {
        let q = [0.2, 0.3, f64::from(ankle_deg).to_radians(), 0.0];
        let [_, _, ankle, h, b, _] = leg_points(&flat, hip, q);
        let expected = lowest_on_arc(ankle, h, b, radius, 200_000);
        let kin = kinematics_at_rest(&rocker, hip, q);
        let got = kin.heel.pos;
        assert!(
            (got - expected).norm() < 1e-5,
            "ankle {ankle_deg} deg: sole point {got:?}, the arc's lowest {expected:?}"
        );
        // Which part of the sole touches.
        if (got - h).norm() < 1e-12 {
            at_heel += 1;
        } else if (got - b).norm() < 1e-12 {
            at_toe_joint += 1;
        } else {
            interior += 1;
            assert!(got.y < h.y.min(b.y), "ankle {ankle_deg} deg: inside the arc the sole bulges below both ends");
        }
        // The points that do not roll stay where the flat foot has them.
        assert_eq!(kin.toe_joint.pos, kinematics_at_rest(&flat, hip, q).toe_joint.pos);
    }
    println!("sole point inside the arc {interior}, at the heel {at_heel}, at the toe joint {at_toe_joint}");
    assert!(interior > 0 && at_heel > 0 && at_toe_joint > 0, "every part of the sole was tried");
}

/// One leg's contact points and chain at rest in pose `q` with the hip at `hip`.
fn kinematics_at_rest(model: &Model, hip: V2, q: [f64; 4]) -> LegKinematics {
    let mut kin = LegKinematics::default();
    leg_into(model, hip, V2::zeros(), q, [0.0; 4], &mut kin);
    kin
}

/// A foot pitched toes-down past the arc's half angle stands on its toe joint: the flat foot's toe
/// joint contact and the rocker's rolling point are then the same point with the same force, and
/// the rocker's toe joint adds none of its own.
#[test]
fn a_rocker_rolled_onto_its_toe_joint_carries_the_same_force_once() {
    let (flat, rocker) = (model_with(0.0), model_with(0.12));
    let joints = [[0.0, 0.0, -0.5, 0.8], [0.6, 0.0, 0.0, 0.0]];
    let mut state = ecowalker_model::physics::plant::standing_state(&flat, joints, -0.002, 0.0);
    state.v.fill(0.0);
    let (f, r) = (evaluate(&flat, &state, 0.0), evaluate(&rocker, &state, 0.0));
    let (flat_heel, flat_ball) = (f.contacts[0][0].force, f.contacts[0][1].force);
    assert_eq!(flat_heel, V2::zeros(), "the pose's premise: the flat heel is off the ground");
    assert!(flat_ball.y > 10.0, "the pose's premise: the toe joint is pressed in ({flat_ball:?})");
    assert_eq!(r.contacts[0][0].force, flat_ball, "the rolling point is the toe joint, with its force");
    assert_eq!(r.contacts[0][1].force, V2::zeros(), "the toe joint is not counted again");
    assert_eq!(r.contacts[0][2].force, f.contacts[0][2].force, "the toe tip keeps its own contact");
}

/// A standing start rests the rocker's lowest point, not its ends, at the clearance asked.
#[test]
fn a_standing_start_puts_the_rocker_on_the_ground() {
    let rocker = model_with(0.12);
    // Feet level enough that the arc's middle is lowest.
    let joints = [[0.0, 0.05, 0.0, 0.0], [0.0, 0.05, 0.0, 0.0]];
    let state = ecowalker_model::physics::plant::standing_state(&rocker, joints, 0.0, 0.0);
    let e = evaluate(&rocker, &state, 0.0);
    let sole = e.legs[0].heel.pos;
    let [_, _, _, h, b, _] = leg_points(
        &rocker,
        V2::new(state.q[0], state.q[1]),
        state.leg_angles(ecowalker_model::conventions::Side::Left),
    );
    assert!(sole.y.abs() < 1e-12, "the sole's lowest point at {} m", sole.y);
    assert!(h.y > 1e-3 && b.y > 1e-3, "the arc's ends above it ({} and {} m)", h.y, b.y);
}
