//! The cost of transport from a measured bus power (a bridge recording of a board with a power
//! board): the headline when the recording has it, the motor equation's figures kept beside it.

use ecowalker_model::analysis::{PowerSource, analyze};
use ecowalker_model::recording::channels;
use ecowalker_model::{Model, presets, simulate};

#[test]
fn a_bus_power_column_is_the_headline_and_the_motor_equation_stays_beside_it() {
    let config = presets::preset("gas-sol").unwrap();
    let model = Model::from_config(&config);
    let run = simulate::run(&config, 30.0, true, &mut |_, _| {});
    let plain = analyze(&run.recording, &model, 15.0).unwrap().summary;
    assert_eq!(plain.power_source, PowerSource::MotorEquation);
    assert_eq!(plain.cot_total, plain.motor_equation.cot_total);

    // The bus carries the signed sum of the motors' electrical power and the standby: what a
    // power board measures.
    let mut rec = run.recording.clone();
    let total = rec.get(channels::TOTAL_POWER).unwrap().to_vec();
    rec.names.push(channels::BUS_POWER.into());
    rec.columns.push(total.clone());
    let bus = analyze(&rec, &model, 15.0).unwrap().summary;
    assert_eq!(bus.power_source, PowerSource::Bus);
    // Everything but the power figures is the same walk.
    assert_eq!(bus.speed_mps, plain.speed_mps);
    assert_eq!(bus.motor_equation, plain.motor_equation);
    // One motor's regeneration pays for another's draw on the bus: less positive power than the
    // motors' own positive powers summed.
    println!(
        "mean power: bus {:.3} W, motor equation {:.3} W; CoT {:.4} / {:.4}",
        bus.mean_power_w, plain.mean_power_w, bus.cot_total, plain.cot_total
    );
    assert!(bus.mean_power_w < plain.mean_power_w && bus.mean_power_w > 0.9 * plain.mean_power_w);
    let standby = config.motor.standby_power_w;
    assert!((bus.cot_net * (bus.mean_power_w) - bus.cot_total * (bus.mean_power_w - standby)).abs() < 1e-9);

    // A bus column that is not a measurement (NaN: no power board) leaves the motor equation.
    let last = rec.columns.len() - 1;
    rec.columns[last].iter_mut().for_each(|v| *v = f64::NAN);
    let none = analyze(&rec, &model, 15.0).unwrap().summary;
    assert_eq!(none.power_source, PowerSource::MotorEquation);
    assert_eq!(none.cot_total, plain.cot_total);
}
