//! One line per configuration of the figures that decide whether the model is a twin: outcome, speed,
//! CoT, amplification (stance storage), the swing's ankle power, swing contacts and the lowest toe and
//! heel in swing, both legs' hip power, push-off knee angle.
//!
//! cargo run --release -p ecowalker-model --example probe -- [CONFIGS=gas-sol,sol,gas] [DURATION_S=120] [NAME=VALUE ...]
use ecowalker_model::{Model, Recording, analysis, presets, simulate};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let configs = args.first().cloned().unwrap_or_else(|| "gas-sol,sol,gas".into());
    let duration: f64 = args.get(1).map_or(120.0, |d| d.parse().expect("DURATION_S"));
    let sets: Vec<String> = args.iter().skip(2).cloned().collect();
    let names: Vec<&str> = configs.split(',').collect();
    let lines: Vec<String> = std::thread::scope(|s| {
        let handles: Vec<_> = names
            .iter()
            .map(|&name| {
                let sets = &sets;
                s.spawn(move || {
                    let c = presets::apply_overrides(&presets::preset(name).unwrap(), sets).unwrap();
                    let run = simulate::run_into(
                        &c,
                        duration,
                        Recording::with_columns(analysis::read_columns()),
                        &mut |_, _| {},
                    );
                    let model = Model::from_config(&c);
                    let transient = c.protocol.transient_s.min(duration / 2.0);
                    match analysis::analyze(&run.recording, &model, transient) {
                        Ok(a) => {
                            let s = &a.summary;
                            let cl = s.swing_clearance.unwrap_or_default();
                            format!(
                                "{name:8} {:8} v {:.3} CoT {:.2} net {:.2} amp {:.2} (L {:.2} R {:.2}) pos {:.2}W@{:.0} neg {:.2}W@{:.0} swing {:.2}W@{:.0} TO {:.0} | contacts {} max {:.2}N toe {:.1}mm heel {:.1}mm | hips {:.1}/{:.1}W knees {:.1}/{:.1}W | knee@PO {:.1} ankle@KF {:.1} P {:.1}W",
                                run.outcome.name(),
                                s.speed_mps,
                                s.cot_total,
                                s.cot_net,
                                s.ankle_power_amplification,
                                s.legs[0].figures.ankle_power_amplification,
                                s.legs[1].figures.ankle_power_amplification,
                                s.positive_ankle_power_peak_w,
                                s.positive_ankle_power_peak_percent,
                                s.negative_ankle_power_peak_w,
                                s.negative_ankle_power_peak_percent,
                                s.swing_ankle_power_peak_w,
                                s.swing_ankle_power_peak_percent,
                                s.toe_off_percent,
                                cl.contacts,
                                cl.max_force_n,
                                cl.min_toe_height_mm().unwrap_or(f64::NAN),
                                cl.min_heel_height_mm.unwrap_or(f64::NAN),
                                s.legs[0].hip_motor_power_w,
                                s.legs[1].hip_motor_power_w,
                                s.legs[0].knee_motor_power_w,
                                s.legs[1].knee_motor_power_w,
                                s.knee_at_push_off_start_deg,
                                s.ankle_at_knee_flexion_start_deg,
                                s.mean_power_w,
                            )
                        }
                        Err(e) => format!("{name:8} {:8} at {:.1} s: {e}", run.outcome.name(), run.simulated_s),
                    }
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for l in lines {
        println!("{l}");
    }
}
