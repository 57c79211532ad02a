//! The plant's step chooses at run time between a version compiled for wider vector instructions
//! (x86-64 with AVX and AVX2) and one for the build target's baseline; both must give the same walk
//! bit for bit, or results would depend on the machine.

use ecowalker_model::physics::plant::Plant;
use ecowalker_model::presets;
use ecowalker_model::simulate::{Simulation, start_plant};

/// Whether `Plant::step` can take the wide version here (else the test compares the baseline
/// with itself, and says so).
fn wide_version_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx") && std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

fn same_bits(a: &Plant, b: &Plant) -> bool {
    let (a, b) = (a.state(), b.state());
    a.q.iter().chain(a.v.iter()).zip(b.q.iter().chain(b.v.iter())).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn the_wide_and_the_portable_step_walk_the_same_bit_for_bit() {
    if !wide_version_available() {
        eprintln!("this CPU has no AVX2: both walks take the portable step");
    }
    for name in ["gas-sol", "sol", "gas"] {
        let config = presets::preset(name).unwrap();
        let mut closed_loop = Simulation::new(&config);
        let mut portable = start_plant(&config);
        let period = closed_loop.controller.settings.period;
        let ticks = (20.0 / period).round() as u64;
        let mut stance_contacts = 0;
        for n in 1..=ticks {
            // With outputs, as `simulate` ticks: they evaluate the next step's start (see `Plant::outputs`).
            let (outputs, _) = closed_loop.tick(true).unwrap().unwrap();
            stance_contacts += outputs.grf.iter().filter(|g| g[1] > 0.0).count();
            // The currents the closed loop's plant was given for this period, into the other plant.
            portable.set_inputs(*closed_loop.plant.inputs());
            portable.step_portable(period).unwrap();
            portable.set_time(n as f64 * period);
            assert!(
                same_bits(&closed_loop.plant, &portable),
                "{name}: the two steps part at t = {} s",
                n as f64 * period
            );
        }
        // The walk went through contact and flight phases of both feet, not a robot lying still.
        assert!(stance_contacts > ticks as usize / 2, "{name}: {stance_contacts} feet in contact over {ticks} samples");
        let hip = closed_loop.hip_height();
        assert!(hip > config.protocol.fall_hip_height_m, "{name}: the robot fell (hip at {hip} m)");
    }
}
