//! `ecowalker bench`: speed of the plant alone and of the closed loop (a benchmark, not a test).

use std::time::Instant;

use anyhow::Result;
use ecowalker_model::simulate::{self, Simulation};

use crate::config_arg::ConfigArgs;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub config: ConfigArgs,
    /// Simulated seconds per measurement.
    #[arg(long, default_value_t = 120.0)]
    pub duration: f64,
    /// Repetitions; the fastest is reported.
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
}

fn best(repeat: usize, mut f: impl FnMut() -> f64) -> f64 {
    (0..repeat.max(1))
        .map(|_| f())
        .fold(f64::INFINITY, f64::min)
}

pub fn run(args: Args) -> Result<()> {
    let config = args.config.load()?;
    let d = args.duration;
    println!(
        "benchmark: {} , {d} s simulated, best of {}, one core",
        config.name, args.repeat
    );
    println!(
        "physics step {} s, controller {} Hz",
        config.protocol.physics_dt_s, config.controller.rate_hz
    );

    // The plant alone: held currents, the controller's period per call.
    let plant_wall = best(args.repeat, || {
        let mut sim = Simulation::new(&config);
        let period = sim.controller.settings.period;
        let n = (d / period) as usize;
        let t = Instant::now();
        for _ in 0..n {
            if sim.plant.step(period).is_err() {
                break;
            }
        }
        t.elapsed().as_secs_f64()
    });
    let steps = d / config.protocol.physics_dt_s;
    println!(
        "plant alone:              {:>10.0} steps/s  {:>7.0}x real time  ({:.3} s wall)",
        steps / plant_wall,
        d / plant_wall,
        plant_wall
    );
    for (name, record) in [("closed loop:", false), ("closed loop + recording:", true)] {
        let wall = best(args.repeat, || {
            let t = Instant::now();
            let run = simulate::run(&config, d, record, &mut |_| {});
            std::hint::black_box(&run);
            t.elapsed().as_secs_f64()
        });
        println!(
            "{name:<25} {:>10.0} steps/s  {:>7.0}x real time  ({:.3} s wall)",
            steps / wall,
            d / wall,
            wall
        );
    }
    Ok(())
}
