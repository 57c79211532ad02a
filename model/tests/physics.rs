//! Physics checks that can fail: energy, spring torques at the paper's check-points, free fall.

mod common;

use ecowalker_model::conventions::{Joint, Side, X, Z, q_index};
use ecowalker_model::{Inputs, Model, Plant, State, presets};

fn frictionless_model() -> Model {
    frictionless_model_with(&[])
}

fn frictionless_model_with(extra: &[&str]) -> Model {
    let mut sets: Vec<String> = common::ONE_SIDED_ELEMENTS_OFF.iter().map(|s| s.to_string()).collect();
    sets.extend(
        [
            "stops.actuated_joint_damping_nms_per_rad=0",
            "stops.ankle_damping_nms_per_rad=0",
            "stops.toe_damping_nms_per_rad=0",
            "motor.back_emf_limit=false",
            "body.boom_friction_x_ns_per_m=0",
            "body.boom_friction_z_ns_per_m=0",
            "protocol.physics_dt_s=0.0001",
        ]
        .map(String::from),
    );
    sets.extend(extra.iter().map(|s| s.to_string()));
    let c = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &sets).unwrap();
    Model::from_config(&c)
}

/// A robot high in the air with its legs swinging: no contact, no springs, no friction.
fn swinging_plant(model: Model) -> Plant {
    let mut s = State::zeros();
    s.q[Z] = 5.0;
    s.q[q_index(Side::Left, Joint::Hip)] = 0.6;
    s.q[q_index(Side::Left, Joint::Knee)] = 0.8;
    s.q[q_index(Side::Left, Joint::Ankle)] = -0.2;
    s.q[q_index(Side::Right, Joint::Hip)] = -0.4;
    s.q[q_index(Side::Right, Joint::Toe)] = 0.3;
    s.v[q_index(Side::Right, Joint::Knee)] = 2.0;
    s.v[X] = 0.3;
    Plant::new(model, s)
}

/// Worst |E(t) - E(0)| over 10 s of legs swinging from a hip held still, with physics step `dt`,
/// and the swing's energy scale (the range of the legs' potential energy).
fn swing_energy_drift(dt: f64) -> (f64, f64) {
    // A boom of a million kilograms (weight counterbalanced) holds the hip still: the legs swing as
    // frictionless pendulum chains under gravity.
    let mut model = frictionless_model();
    model.mass_x += 1e6;
    model.mass_z += 1e6;
    model.trunk_mass = 0.0;
    model.dt = dt;
    let mut plant = swinging_plant(model);
    let e0 = plant.outputs().mechanical_energy;
    let mut worst = 0.0f64;
    for _ in 0..10_000 {
        plant.step(1e-3).unwrap();
        let out = plant.outputs();
        worst = worst.max((out.mechanical_energy - e0).abs());
    }
    // Potential energy range of the swing: the kinetic energy's peak is bounded by it.
    let scale = 0.76 * 9.81 * 0.1;
    (worst, scale)
}

#[test]
fn frictionless_undamped_swinging_legs_conserve_energy() {
    // BDF2 (no stiff terms act here): its numerical damping is the drift, and it shrinks with the
    // step, faster than first order (measured December 2026: 4.2e-5 J at 0.1 ms, 1.2e-6 J at
    // 0.025 ms, of a 0.75 J swing; the test prints them).
    let (coarse, scale) = swing_energy_drift(1e-4);
    let (fine, _) = swing_energy_drift(2.5e-5);
    println!("energy drift over 10 s: {coarse:.3e} J at dt 0.1 ms, {fine:.3e} J at 0.025 ms (scale {scale:.2} J)");
    // A tenth of a millijoule at 0.1 ms, ten microjoules at 0.025 ms: about 3 and 10 times the
    // measured drift (a change of the model's energy bookkeeping shows at once).
    const COARSE_J: f64 = 1e-4;
    const FINE_J: f64 = 1e-5;
    assert!(coarse < COARSE_J && fine < FINE_J, "drift {coarse} J at 0.1 ms, {fine} J at 0.025 ms");
    // The drift is the integrator's, not the model's: it shrinks with the step as a second-order
    // method's at least (16 times for a step 4 times shorter; measured 36).
    assert!(fine < coarse / 16.0, "drift does not converge at second order: {coarse} -> {fine}");
}

#[test]
fn legs_alone_conserve_energy_without_gravity() {
    let model = frictionless_model_with(&["body.gravity_mps2=0"]);
    let mut plant = swinging_plant(model);
    let e0 = plant.outputs().mechanical_energy;
    let mut worst: f64 = 0.0;
    for _ in 0..10_000 {
        plant.step(1e-3).unwrap();
        worst = worst.max((plant.outputs().mechanical_energy - e0).abs());
    }
    println!("kinetic energy {e0:.4} J, worst drift over 10 s {worst:.3e} J");
    assert!(e0 > 0.01);
    // Measured 7.9e-9 J of 0.21 J (December 2026, 1 ms steps of 0.5 ms physics): a bound of about
    // 25 times that.
    const RELATIVE: f64 = 1e-6;
    assert!(worst / e0 < RELATIVE, "drift {worst} of {e0}");
}

#[test]
fn dropped_robot_hits_the_ground_at_free_fall_time() {
    // Toe tendon off: with the ankle at -22 deg it would pull the foot round in flight.
    let c = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &["springs.k_toe_tendon_n_per_mm=0".into()])
        .unwrap();
    let model = Model::from_config(&c);
    let drop = 0.05;
    // Ankles at the springs' rest (-22 deg, max plantarflexion): no spring moves a foot in flight.
    let ankle = c.springs.sol_rest_ankle_deg.to_radians();
    // The knee on its extension stop: a knee outside its range would be pushed in by the stop in flight.
    let knee = c.stops.knee_min_deg.to_radians();
    let state = ecowalker_model::physics::plant::standing_state(&model, [[0.0, knee, ankle, 0.0]; 2], drop, 0.0);
    let mut plant = Plant::new(model, state);
    plant.set_inputs(Inputs::default());
    let dt = 1e-4;
    let mut t_hit = None;
    for k in 0..5000 {
        let out = plant.outputs();
        if out.grf[0][1] + out.grf[1][1] > 0.0 {
            t_hit = Some(k as f64 * dt);
            break;
        }
        plant.step(dt).unwrap();
    }
    let expected = (2.0 * drop / 9.81f64).sqrt();
    let t = t_hit.expect("robot never touched the ground");
    println!("impact at {t:.4} s, free fall {expected:.4} s");
    assert!((t - expected).abs() < 2e-3, "impact at {t}, free fall {expected}");
}
