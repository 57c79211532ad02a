//! `ecowalker bench`: speed of the plant alone and of the closed loop (a benchmark, not a test).

use std::time::Instant;

use anyhow::Result;
use ecowalker_model::conventions::MOTORS;
use ecowalker_model::recording::channels;
use ecowalker_model::simulate::{self, Simulation};
use ecowalker_model::{Config, Inputs, Recording};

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
    /// Also time the closed loop through the FMI 2.0 and 3.0 FMUs of this directory (made by
    /// `ecowalker fmu build`), with the Rust `fmi` importer, against the native loop.
    #[arg(long, value_name = "DIR")]
    pub fmu_dir: Option<std::path::PathBuf>,
}

fn best(repeat: usize, mut f: impl FnMut() -> f64) -> f64 {
    (0..repeat.max(1)).map(|_| f()).fold(f64::INFINITY, f64::min)
}

pub fn run(args: Args) -> Result<()> {
    let config = args.config.load()?;
    let d = args.duration;
    outln!("benchmark: {} , {d} s simulated, best of {}, one core", config.name, args.repeat)?;
    outln!("physics step {} s, controller {} Hz", config.protocol.physics_dt_s, config.controller.rate_hz)?;

    // The closed loop, with and without the recording; also records the currents for the plant alone.
    let reference = simulate::run(&config, d, true, &mut |_, _| {});
    let walked = reference.simulated_s;
    outln!("walk: {} after {walked:.1} s", reference.outcome.name())?;
    let dt = config.protocol.physics_dt_s;
    let report = |name: &str, wall: f64| {
        outln!(
            "{name:<25} {:>10.0} steps/s  {:>7.0}x real time  ({:.3} s wall)",
            walked / dt / wall,
            walked / wall,
            wall
        )
    };
    let mut native = [0.0; 2];
    for (i, (name, record)) in [("closed loop:", false), ("closed loop + recording:", true)].into_iter().enumerate() {
        let wall = best(args.repeat, || {
            let t = Instant::now();
            std::hint::black_box(simulate::run(&config, walked, record, &mut |_, _| {}));
            t.elapsed().as_secs_f64()
        });
        native[i] = wall;
        report(name, wall)?;
    }
    if let Some(dir) = &args.fmu_dir {
        for standard in ["fmi2", "fmi3"] {
            for (i, record) in [false, true].into_iter().enumerate() {
                let spec = ecowalker_fmu_host::cosim::CosimSpec {
                    config: config.clone(),
                    duration_s: walked,
                    step_s: 1.0 / config.controller.rate_hz,
                    fall_height_m: config.protocol.fall_hip_height_m,
                    record: if record { ecowalker_model::recording::channels::all() } else { Vec::new() },
                };
                let plant = dir.join(standard).join("EcoWalkerPlant.fmu");
                let controller = dir.join(standard).join("EcoWalkerController.fmu");
                let mut err = None;
                let wall = best(args.repeat, || {
                    match ecowalker_fmu_host::cosim::run(&plant, &controller, &spec, &mut |_| {}) {
                        Ok(r) => r.wall_s,
                        Err(e) => {
                            err = Some(e);
                            f64::NAN
                        }
                    }
                });
                if let Some(e) = err {
                    return Err(e.into());
                }
                let name = format!("FMUs {standard}{}:", if record { " + rec." } else { "" });
                report(&name, wall)?;
                outln!("{:<25} {:>10.2}x the native loop's wall time", "", wall / native[i])?;
            }
        }
    }
    report("plant alone:", plant_alone(&config, &reference.recording, args.repeat)?)?;
    Ok(())
}

/// The plant alone, replaying a walk's currents (no controller, no outputs): the best wall time.
fn plant_alone(config: &Config, r: &Recording, repeat: usize) -> Result<f64> {
    let currents: Vec<[f64; 4]> = {
        let cols: Vec<&[f64]> =
            MOTORS.iter().map(|&(s, j)| r.get(&channels::current(s, j))).collect::<Result<_, _>>()?;
        (0..r.len()).map(|i| [cols[0][i], cols[1][i], cols[2][i], cols[3][i]]).collect()
    };
    let wall = best(repeat, || {
        let mut sim = Simulation::new(config);
        let period = sim.controller.settings.period;
        let belt = config.protocol.belt_speed_mps;
        let t = Instant::now();
        for c in &currents {
            sim.plant.set_inputs(Inputs { currents: *c, belt_speed: belt });
            if sim.plant.step(period).is_err() {
                break;
            }
        }
        t.elapsed().as_secs_f64()
    });
    Ok(wall)
}
