//! The robot walks the paper's protocol and reproduces the paper's Table IV ranking; the step
//! converges; runs are deterministic. (The speed figure is a benchmark: `ecowalker bench`.)

use ecowalker_model::analysis::{self, Summary};
use ecowalker_model::simulate::{self, Outcome};
use ecowalker_model::{Config, Model, Recording, paper, presets};

fn walk(config: &Config) -> (Outcome, Summary) {
    let run = simulate::run(config, config.protocol.duration_s, true, &mut |_, _| {});
    let model = Model::from_config(config);
    let a = analysis::analyze(&run.recording, &model, config.protocol.transient_s)
        .unwrap_or_else(|e| panic!("{}: {e} ({:?})", config.name, run.outcome));
    (run.outcome, a.summary)
}

fn walk_preset(name: &str, sets: &[String]) -> (Outcome, Summary) {
    walk(&presets::apply_overrides(&presets::preset(name).unwrap(), sets).unwrap())
}

/// The three configurations' 120 s walks, in the order gas-sol, sol, gas.
fn paper_walks() -> Vec<(&'static str, Summary)> {
    presets::PRESET_NAMES
        .iter()
        .map(|&name| {
            let (outcome, s) = walk_preset(name, &[]);
            println!(
                "{name}: {} v {:.3} m/s, CoT {:.2} (net {:.2}), amplification {:.2}, {} cycles",
                outcome.name(),
                s.speed_mps,
                s.cot_total,
                s.cot_net,
                s.ankle_power_amplification,
                s.cycles
            );
            assert_eq!(outcome, Outcome::Walked, "{name} fell");
            assert!(s.cycles >= 95, "{name}: only {} cycles", s.cycles);
            (name, s)
        })
        .collect()
}

/// Table IV's 15 numbers (speed, total CoT, net CoT, amplification, total power of each
/// configuration) with the model's and their relative errors.
fn table_iv(results: &[(&str, Summary)]) -> Vec<(String, f64, f64, f64)> {
    let mut rows = Vec::new();
    for (name, s) in results {
        let p = paper::results(name).unwrap();
        for (what, model, paper) in [
            ("speed", s.speed_mps, p.speed_mps),
            ("total CoT", s.cot_total, p.cot_total),
            ("net CoT", s.cot_net, p.cot_net),
            ("amplification", s.ankle_power_amplification, p.ankle_power_amplification),
            ("total power", s.mean_power_w, p.total_power_w),
        ] {
            rows.push((format!("{name} {what}"), model, paper, model / paper - 1.0));
        }
    }
    rows
}

#[test]
fn all_three_configurations_walk_120_s_as_in_the_paper() {
    let results = paper_walks();
    let get = |n: &str| &results.iter().find(|r| r.0 == n).unwrap().1;
    let (gs, sol, gas) = (get("gas-sol"), get("sol"), get("gas"));
    for (what, model, paper, e) in table_iv(&results) {
        println!("{what:<26} model {model:>7.3}  paper {paper:>6.2}  {:+6.1} %", 100.0 * e);
    }
    // The swing feet clear the ground, both legs, every swing.
    for (name, s) in &results {
        let c = s.swing_clearance.expect("the recording has ground forces");
        println!(
            "{name}: {} swings, {} swing contacts, lowest toe {:.2} mm, heel {:.2} mm",
            c.swings,
            c.contacts,
            c.min_toe_height_mm().unwrap(),
            c.min_heel_height_mm.unwrap()
        );
        assert_eq!(c.contacts, 0, "{name}: the swing foot touches the ground");
        assert!(c.swings >= 190, "{name}: both legs' swings");
        // Both legs walk alike: every symmetry index within 1 % (SOL limped until December 2026,
        // hips 2.0 and 5.7 W: an index of -96 %).
        let si = &s.symmetry_index_percent;
        let indices = [
            si.hip_motor_power,
            si.knee_motor_power,
            si.positive_ankle_power_peak,
            si.ankle_power_amplification,
            si.stride_time,
            si.toe_off,
        ];
        println!("{name}: symmetry indices {indices:.2?} %");
        assert!(indices.iter().all(|i| i.abs() < 1.0), "{name}: the legs differ: {indices:?} %");
    }
    // Table IV's orderings (the paper's central findings).
    assert!(sol.speed_mps >= gs.speed_mps && gs.speed_mps > gas.speed_mps, "speed SOL >= GAS+SOL > GAS");
    assert!(
        sol.ankle_power_amplification > gs.ankle_power_amplification
            && gs.ankle_power_amplification > 1.0
            && 1.0 > gas.ankle_power_amplification,
        "amplification SOL > GAS+SOL > 1 > GAS"
    );
    assert!(gas.cot_total > gs.cot_total && gas.cot_total > sol.cot_total, "GAS has the highest CoT");
    let cot_apart = (gs.cot_total / sol.cot_total - 1.0).abs();
    assert!(cot_apart < 0.05, "GAS+SOL's and SOL's CoT within 5 % of each other: {:.1} %", 100.0 * cot_apart);
    // At least 12 of Table IV's 15 numbers within 15 % (the issue on the twin).
    let within = table_iv(&results).iter().filter(|r| r.3.abs() <= 0.15).count();
    assert!(within >= 12, "{within} of Table IV's 15 within 15 %");
    // The knee flexion at push-off start within 5 deg of the paper's 15 / 5 / 20 deg.
    for (name, s, paper) in [("gas-sol", gs, 15.0), ("sol", sol, 5.0), ("gas", gas, 20.0)] {
        let knee = s.knee_at_push_off_start_deg;
        assert!((knee - paper).abs() <= 5.0, "{name}: knee at push-off start {knee:.1} deg, the paper's {paper}");
    }
    // Ankle-knee coordination (Results): push-off starts at more knee flexion SOL < GAS+SOL < GAS;
    // in GAS the knee starts flexing at less ankle dorsiflexion than in the other two.
    assert!(
        sol.knee_at_push_off_start_deg < gs.knee_at_push_off_start_deg
            && gs.knee_at_push_off_start_deg < gas.knee_at_push_off_start_deg,
        "knee at push-off start SOL < GAS+SOL < GAS"
    );
    assert!(
        gas.ankle_at_knee_flexion_start_deg < gs.ankle_at_knee_flexion_start_deg
            && gas.ankle_at_knee_flexion_start_deg < sol.ankle_at_knee_flexion_start_deg,
        "ankle at knee flexion start: GAS lowest"
    );
    // Speeds within 25 % of the paper's.
    for (name, s) in &results {
        let p = paper::results(name).unwrap();
        let e = s.speed_mps / p.speed_mps - 1.0;
        assert!(e.abs() < 0.25, "{name}: speed {:.3} vs paper {:.2} ({:+.0} %)", s.speed_mps, p.speed_mps, 100.0 * e);
        // The push-off peak within 5 % of the cycle of the paper's 54-55 %.
        let peak = s.positive_ankle_power_peak_percent;
        assert!((49.0..=60.0).contains(&peak), "{name}: push-off peak at {peak} %");
    }
}

#[test]
fn halving_the_physics_step_changes_speed_and_cot_by_less_than_1_percent() {
    for name in presets::PRESET_NAMES {
        let c = presets::preset(name).unwrap();
        let half = format!("protocol.physics_dt_s={}", c.protocol.physics_dt_s / 2.0);
        let (_, a) = walk(&c);
        let (_, b) = walk_preset(name, &[half]);
        let dv = (a.speed_mps / b.speed_mps - 1.0).abs();
        let dc = (a.cot_total / b.cot_total - 1.0).abs();
        println!(
            "{name}: halving {} s changes speed {:.2} %, CoT {:.2} %",
            c.protocol.physics_dt_s,
            100.0 * dv,
            100.0 * dc
        );
        assert!(dv < 0.01 && dc < 0.01, "{name}: speed {dv}, CoT {dc}");
    }
}

#[test]
fn same_configuration_gives_bit_identical_recordings() {
    let mut c = presets::preset("gas").unwrap();
    c.protocol.duration_s = 20.0;
    let a = simulate::run(&c, 20.0, true, &mut |_, _| {});
    let b = simulate::run(&c, 20.0, true, &mut |_, _| {});
    assert_eq!(a.recording.len(), 20_000);
    for (x, y) in a.recording.columns.iter().zip(&b.recording.columns) {
        assert!(x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits()));
    }
}

#[test]
fn the_analysis_columns_alone_give_the_same_analysis() {
    let mut c = presets::preset("sol").unwrap();
    c.protocol.duration_s = 20.0;
    let model = Model::from_config(&c);
    let full = simulate::run(&c, 20.0, true, &mut |_, _| {});
    let lean = simulate::run_into(&c, 20.0, Recording::with_columns(analysis::read_columns()), &mut |_, _| {});
    assert_eq!(
        lean.recording.names.len(),
        analysis::required_columns().len() + 9,
        "+ belt speed, both feet's vertical force and their contact points' heights"
    );
    for (name, column) in lean.recording.names.iter().zip(&lean.recording.columns) {
        let reference = full.recording.get(name).unwrap();
        assert!(column.iter().zip(reference).all(|(p, q)| p.to_bits() == q.to_bits()), "{name}");
    }
    let a = analysis::analyze(&full.recording, &model, 5.0).unwrap();
    let mut b = analysis::analyze(&lean.recording, &model, 5.0).unwrap();
    // The step-to-step transition's momenta need the velocities too: with them, the same analysis.
    assert!(a.summary.step_transition.is_some() && b.summary.step_transition.is_none());
    let with_momenta = [analysis::read_columns(), analysis::momentum_columns()].concat();
    let c = simulate::run_into(&c, 20.0, Recording::with_columns(with_momenta), &mut |_, _| {});
    assert_eq!(a, analysis::analyze(&c.recording, &model, 5.0).unwrap());
    b.summary.step_transition = a.summary.step_transition;
    for (leg, full) in b.summary.legs.iter_mut().zip(&a.summary.legs) {
        assert!(leg.step_transition.is_none());
        leg.step_transition = full.step_transition;
    }
    assert_eq!(a, b);
}

#[test]
fn a_fall_is_reported() {
    // With the motors' gains at zero and no VAS the legs fold: the run must say so.
    let sets: Vec<String> = [
        "springs.k_vas_n_per_mm=0",
        "controller.knee_kp_a_per_rad=0",
        "controller.knee_kd_as_per_rad=0",
        "controller.hip_kp_a_per_rad=0",
        "controller.hip_kd_as_per_rad=0",
    ]
    .map(String::from)
    .into();
    let c = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &sets).unwrap();
    let run = simulate::run(&c, 20.0, false, &mut |_, _| {});
    assert!(
        matches!(run.outcome, Outcome::Fell { hip_height, .. } if hip_height < c.protocol.fall_hip_height_m),
        "{:?}",
        run.outcome
    );
    assert!(run.simulated_s < 20.0);
}

#[test]
fn on_a_treadmill_the_robot_walks_at_its_overground_speed_and_stays_put() {
    let ground = walk_preset("sol", &["protocol.duration_s=60".into()]).1;
    let c = presets::apply_overrides(
        &presets::preset("sol").unwrap(),
        &["protocol.duration_s=60".into(), "protocol.belt_speed_mps=0.5".into()],
    )
    .unwrap();
    let run = simulate::run(&c, 60.0, true, &mut |_, _| {});
    let belt = analysis::analyze(&run.recording, &Model::from_config(&c), 20.0).unwrap().summary;
    let x = run.recording.get("trunk_x_m").unwrap();
    let drift = (x[x.len() - 1] - x[20_000]) / 40.0;
    println!(
        "overground {:.3} m/s, on a 0.5 m/s belt {:.3} m/s (trunk drifts {drift:.3} m/s)",
        ground.speed_mps, belt.speed_mps
    );
    // The boom's friction acts against the trunk's motion over the ground, so the two differ a little.
    assert!((belt.speed_mps / ground.speed_mps - 1.0).abs() < 0.05);
    assert!((drift - (belt.speed_mps - 0.5)).abs() < 1e-3, "speed = trunk drift + belt");
}

/// The start-up ramp grows the amplitudes from 60 % of them: from zero, every configuration walked
/// backwards at about half amplitudes (GAS at -0.37 m/s in its 9th second) before it turned, and
/// that turn is where the start-ups that fell went wrong.
#[test]
fn the_start_up_walks_forwards_from_its_fifth_second() {
    for name in presets::PRESET_NAMES {
        let c = presets::preset(name).unwrap();
        let run = simulate::run(&c, 20.0, true, &mut |_, _| {});
        let (t, vx) = (run.recording.get("time_s").unwrap(), run.recording.get("trunk_vx_mps").unwrap());
        let means: Vec<f64> = (0..20)
            .map(|s| {
                let v: Vec<f64> = t.iter().zip(vx).filter(|(t, _)| (**t as usize) == s).map(|(_, v)| *v).collect();
                v.iter().sum::<f64>() / v.len() as f64
            })
            .collect();
        println!("{name}: trunk speed per second {:.2?}", means);
        assert!(means[4..].iter().all(|&v| v > 0.0), "{name} walks backwards after 4 s: {means:.2?}");
    }
}
