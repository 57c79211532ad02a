//! The closed loop between a controller FMU and a plant FMU, connected by variable name: at each
//! communication point the plant's angles go to the controller, the controller's current commands
//! (read after its inputs are set, i.e. its sample) go to the plant, then both step. This is the
//! order of the native loop, so the two FMUs reproduce `ecowalker simulate` sample for sample.

use std::path::Path;
use std::time::Instant;

use ecowalker_model::Recording;
use ecowalker_model::recording::channels;

use crate::configure;
use crate::slave::{HostError, Slave};

/// The configuration sections the plant FMU must expose key by key (its start pose is set from the
/// controller section by [`configure::start_pose`]).
const PLANT_SECTIONS: [&str; 5] = ["body", "springs", "stops", "contact", "motor"];

/// How a co-simulated walk ended and what it recorded.
pub struct CosimRun {
    pub recording: Recording,
    /// Time at which the hip dropped below the fall height, if it did.
    pub fell_at: Option<f64>,
    pub simulated_s: f64,
    pub wall_s: f64,
}

/// What the loop is asked to do.
pub struct CosimSpec {
    /// The configuration both FMUs are set to, key by key (a paper preset or a user's file).
    pub config: ecowalker_model::Config,
    pub duration_s: f64,
    pub step_s: f64,
    pub fall_height_m: f64,
    /// The columns to record (of `channels::all()`; empty = none).
    pub record: Vec<String>,
}

/// Where a recording column comes from.
enum Source {
    Time,
    Plant(usize),
    Controller(usize),
}

/// The plant's and the controller's value references of the recorded columns, and each column's source.
type Wiring = (Vec<u32>, Vec<u32>, Vec<Source>);

/// Where each recorded column comes from: the plant's value references, the controller's, and
/// each column's source (a name the plant lacks is the controller's).
fn recorded(p: &Slave, c: &Slave, names: &[String]) -> Result<Wiring, HostError> {
    let (mut p_rec, mut c_rec, mut sources) = (Vec::new(), Vec::new(), Vec::new());
    for n in names {
        if n == channels::TIME {
            sources.push(Source::Time);
        } else if let Ok(v) = p.var(n) {
            sources.push(Source::Plant(p_rec.len()));
            p_rec.push(v.vr);
        } else {
            sources.push(Source::Controller(c_rec.len()));
            c_rec.push(c.vr(n)?);
        }
    }
    Ok((p_rec, c_rec, sources))
}

/// Loads both FMUs and walks. `progress` gets the simulated time about every second.
pub fn run(
    plant: &Path,
    controller: &Path,
    spec: &CosimSpec,
    progress: &mut dyn FnMut(f64),
) -> Result<CosimRun, HostError> {
    let mut p = Slave::load(plant, "plant")?;
    let mut c = Slave::load(controller, "controller")?;
    let mut p_set = configure::set_configuration(&mut p, &spec.config, &PLANT_SECTIONS)?;
    p_set.set_named_reals(&mut p, &configure::start_pose(&spec.config))?;
    let c_set = configure::set_configuration(&mut c, &spec.config, &["controller"])?;
    // Connect by name: every controller input from the plant output of that name, every plant
    // input the controller outputs from it.
    let angle_names = c.names("input");
    let p_angles: Vec<u32> = angle_names.iter().map(|n| p.vr(n)).collect::<Result<_, _>>()?;
    let c_angles: Vec<u32> = angle_names.iter().map(|n| c.vr(n)).collect::<Result<_, _>>()?;
    let command_names: Vec<String> = p.names("input").into_iter().filter(|n| c.var(n).is_ok()).collect();
    let c_commands: Vec<u32> = command_names.iter().map(|n| c.vr(n)).collect::<Result<_, _>>()?;
    let p_commands: Vec<u32> = command_names.iter().map(|n| p.vr(n)).collect::<Result<_, _>>()?;

    let names = spec.record.clone();
    let (p_rec, c_rec, sources) = recorded(&p, &c, &names)?;
    let z_vr = p.vr(channels::TRUNK_Z)?;
    // The treadmill's belt is an input of the plant that no controller drives: the configuration's.
    if let Ok(belt) = p.vr(channels::BELT) {
        p.set_reals(&[belt], &[spec.config.protocol.belt_speed_mps])?;
    }

    let steps = (spec.duration_s / spec.step_s).round() as u64;
    let stop = steps as f64 * spec.step_s;
    p.initialize(0.0, Some(stop))?;
    c.initialize(0.0, Some(stop))?;
    p_set.verify(&mut p)?;
    c_set.verify(&mut c)?;
    let record = !names.is_empty();
    let mut recording = Recording::with_columns(names.clone());
    if record {
        recording.reserve(steps as usize);
    }
    let (mut angles, mut commands) = (vec![0.0; p_angles.len()], vec![0.0; c_commands.len()]);
    let (mut pv, mut cv, mut z) = (vec![0.0; p_rec.len()], vec![0.0; c_rec.len()], [0.0]);
    let every = (1.0 / spec.step_s).round().max(1.0) as u64;
    let started = Instant::now();
    let mut fell_at = None;
    let mut done = 0;
    for k in 0..steps {
        let t = k as f64 * spec.step_s;
        p.get_reals(&p_angles, &mut angles)?;
        c.set_reals(&c_angles, &angles)?;
        c.get_reals(&c_commands, &mut commands)?;
        p.set_reals(&p_commands, &commands)?;
        if record {
            p.get_reals(&p_rec, &mut pv)?;
            c.get_reals(&c_rec, &mut cv)?;
            for (column, s) in recording.columns.iter_mut().zip(&sources) {
                column.push(match *s {
                    Source::Time => t,
                    Source::Plant(i) => pv[i],
                    Source::Controller(i) => cv[i],
                });
            }
        }
        c.do_step(t, spec.step_s)?;
        p.do_step(t, spec.step_s)?;
        done = k + 1;
        p.get_reals(&[z_vr], &mut z)?;
        if z[0] < spec.fall_height_m {
            fell_at = Some(t + spec.step_s);
            break;
        }
        if k % every == 0 {
            progress(t);
        }
    }
    let wall_s = started.elapsed().as_secs_f64();
    p.terminate()?;
    c.terminate()?;
    Ok(CosimRun { recording, fell_at, simulated_s: done as f64 * spec.step_s, wall_s })
}
