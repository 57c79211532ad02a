//! Results that a master cannot change: a communication step passed as the difference of two grid
//! times (`(k+1) h - k h`, which differs from `h` in its last bits) takes the same physics steps as a
//! constant `h`, bit for bit; a restart from a saved state continues the run bit for bit; and a step
//! that is not a whole number of physics steps keeps BDF2's second order.

mod common;

use ecowalker_model::conventions::{Joint, Side, Z, q_index};
use ecowalker_model::simulate::{Simulation, start_plant};
use ecowalker_model::{Inputs, Model, Plant, State, presets};

/// The closed loop's plant driven by the controller, stepped with `steps(k)` as the k-th
/// communication step of nominally 1 ms; returns the plant after `n` steps.
fn closed_loop(n: usize, steps: impl Fn(usize) -> f64) -> Simulation {
    let config = presets::preset("gas-sol").unwrap();
    let mut sim = Simulation::new(&config);
    for k in 0..n {
        let ctrl = sim.controller.step(sim.measured());
        let belt = sim.plant.inputs().belt_speed;
        sim.plant.set_inputs(Inputs { currents: ctrl.currents, belt_speed: belt });
        sim.plant.step(steps(k)).unwrap();
    }
    sim
}

/// The grid differences of a 1 ms clock differ from 1e-3 in their last bits on most steps; the
/// walk they give is the constant step's, bit for bit (20 s: stance, swing, contacts, stops).
#[test]
fn grid_difference_steps_walk_exactly_as_constant_steps() {
    let h = 1e-3;
    let differing = (0..20_000).filter(|&k| (k + 1) as f64 * h - k as f64 * h != h).count();
    assert!(differing > 5_000, "the test needs steps that differ from h: {differing}");
    let constant = closed_loop(20_000, |_| h);
    let grid = closed_loop(20_000, |k| (k + 1) as f64 * h - k as f64 * h);
    let (a, b) = (constant.plant.state(), grid.plant.state());
    assert!(a.q[Z] > 0.3, "the robot must still walk: hip at {} m", a.q[Z]);
    assert_eq!((a.q, a.v, a.previous), (b.q, b.v, b.previous));
}

/// A run restarted at 1 s from its saved state (what an FMU's get/setFMUstate carries) goes on
/// exactly as the uninterrupted one, with either way of stepping.
#[test]
fn a_restart_from_a_saved_state_continues_exactly() {
    let h = 1e-3;
    let grid = |k: usize| (k + 1) as f64 * h - k as f64 * h;
    let whole = closed_loop(3_000, grid);
    let mut restarted = closed_loop(1_000, grid);
    let saved: State = restarted.plant.state().clone();
    let controller = restarted.controller.clone();
    // A new plant from the same configuration, given the saved state (the evaluations are rebuilt).
    let mut plant = start_plant(&presets::preset("gas-sol").unwrap());
    plant.set_state(saved);
    restarted.plant = plant;
    restarted.controller = controller;
    for k in 1_000..3_000 {
        let ctrl = restarted.controller.step(restarted.measured());
        restarted.plant.set_inputs(Inputs { currents: ctrl.currents, belt_speed: 0.0 });
        restarted.plant.step(grid(k)).unwrap();
    }
    let (a, b) = (whole.plant.state(), restarted.plant.state());
    assert_eq!((a.q, a.v), (b.q, b.v));
}

/// Legs swinging in the air under constant currents (no contact), over 0.3 s.
fn swing(model: &Model, steps: &[f64]) -> State {
    let mut s = State::zeros();
    s.q[Z] = 5.0;
    s.q[q_index(Side::Left, Joint::Hip)] = 0.6;
    s.q[q_index(Side::Left, Joint::Knee)] = 0.8;
    s.q[q_index(Side::Right, Joint::Hip)] = -0.4;
    let mut plant = Plant::new(model.clone(), s);
    plant.set_inputs(Inputs { currents: [1.0, -0.5, 0.5, 1.5], belt_speed: 0.0 });
    let mut t = 0.0;
    while t < 0.3 - 1e-12 {
        for &h in steps {
            plant.step(h).unwrap();
            t += h;
        }
    }
    plant.state().clone()
}

fn error(a: &State, b: &State) -> f64 {
    (a.q - b.q).abs().max()
}

/// Steps of 0.3 and 0.45 ms in turn (neither a whole number of the 0.5 ms physics step, so each is
/// one step of its own length and the ratio alternates between 1.5 and 2/3): with the variable-step
/// coefficients the error falls as h^2 and is that of constant steps of the mean length (measured:
/// 7.58e-6 and 1.89e-6 rad, constant 7.61e-6); implicit Euler, what such steps got before, gave
/// 5.6e-4 and 2.8e-4 rad (order 1).
#[test]
fn uneven_steps_keep_second_order() {
    // Smooth dynamics: no one-sided element (tendons, stops) whose switching would cut the order.
    let sets: Vec<String> = common::ONE_SIDED_ELEMENTS_OFF.iter().map(|s| s.to_string()).collect();
    let config = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &sets).unwrap();
    let model = Model::from_config(&config);
    let mut fine_model = model.clone();
    fine_model.dt = 0.01e-3;
    let reference = swing(&fine_model, &[0.01e-3]);
    let coarse = error(&swing(&model, &[0.3e-3, 0.45e-3]), &reference);
    let halved = error(&swing(&model, &[0.15e-3, 0.225e-3]), &reference);
    let order = (coarse / halved).log2();
    assert!(order > 1.8, "observed order {order:.2} (errors {coarse:.3e}, {halved:.3e})");
    let constant = error(&swing(&model, &[0.375e-3]), &reference);
    assert!(coarse < 3.0 * constant, "uneven {coarse:.3e} against constant {constant:.3e}");
}
