//! Static torques of every elastic element at the paper's check-points, worked out by hand from
//! the paper's numbers (docs/parameters.md) (one source of force at a time), and the ankle power's two definitions.

use approx::assert_relative_eq;
use ecowalker_model::physics::passive;
use ecowalker_model::{Model, presets};

const G: f64 = 9.81;

fn model(name: &str) -> Model {
    Model::from_config(&presets::preset(name).unwrap())
}

fn deg(x: f64) -> f64 {
    x.to_radians()
}

#[test]
fn sol_and_gas_at_full_dorsiflexion_support_a_third_of_body_weight() {
    // Both tendons are loaded from the maximum plantarflexion (paper), GAS with the knee at its rest
    // angle (assumed): there, at +15 deg DF, both are stretched by r (15 + 22) deg.
    for (name, k_sol, k_gas, mass) in
        [("gas-sol", 4.5e3, 1.4e3, 2.22), ("sol", 6.1e3, 0.0, 2.05), ("gas", 0.0, 6.1e3, 2.05)]
    {
        let m = model(name);
        let p = passive::leg(&m, [0.0, m.springs.gas_rest_knee, deg(15.0), 0.0]);
        let by_hand = -(k_sol + k_gas) * 0.013 * 0.013 * deg(37.0);
        assert_relative_eq!(p.ankle_spring_torque, by_hand, max_relative = 1e-12);
        // The design rule's lever: the torque over a third of the weight. A lever about the ankle is
        // measured from the ankle; in the assumed foot layout the toe tip is only
        // ankle_to_toe_joint + toe_length = 48 mm ahead of it (the heel 48 mm behind), and there the
        // springs would carry about two thirds of the weight. The lever the rule implies is instead the
        // whole foot's length, heel to toe tip (96 mm, the paper's): the rule does not say where the
        // ankle sits on the foot (docs/calibration.md), so this checks the paper's numbers against each
        // other, not the layout.
        let third = mass * G / 3.0;
        let lever = -p.ankle_spring_torque / third;
        let foot = m.config.body.heel_behind_ankle_m + m.config.body.ankle_to_toe_joint_m + m.config.body.toe_length_m;
        let toe_tip = m.config.body.ankle_to_toe_joint_m + m.config.body.toe_length_m;
        println!(
            "{name}: {:.3} N m at +15 deg DF = 1/3 BW ({third:.2} N) at {:.1} mm; foot {:.0} mm, toe tip {:.0} mm ahead of the ankle",
            -by_hand,
            lever * 1e3,
            foot * 1e3,
            toe_tip * 1e3
        );
        assert!((lever / foot - 1.0).abs() < 0.10, "{name}: the rule's lever {lever} m vs the foot's {foot} m");
        assert!(lever > 1.5 * toe_tip, "{name}: the rule's lever {lever} m is not the toe tip's {toe_tip} m");
    }
}

#[test]
fn gas_to_sol_ankle_torque_is_one_to_three() {
    let m = model("gas-sol");
    let mut sol_only = m.clone();
    sol_only.springs.k_gas = 0.0;
    let mut gas_only = m.clone();
    gas_only.springs.k_sol = 0.0;
    // With the knee at GAS's rest angle both tendons stretch alike with the ankle: the ratio is the
    // stiffnesses' (the paper's 1:3 of the physiological forces).
    let q = [0.0, m.springs.gas_rest_knee, deg(10.0), 0.0];
    let sol = passive::leg(&sol_only, q).ankle_spring_torque;
    let gas = passive::leg(&gas_only, q).ankle_spring_torque;
    assert!((gas / sol - 1.0 / 3.0).abs() < 0.03, "GAS:SOL = {}", gas / sol);
}

#[test]
fn gas_flexes_the_knee_and_slackens_with_knee_flexion() {
    let mut m = model("gas");
    m.springs.k_vas = 0.0;
    m.springs.k_toe_tendon = 0.0;
    let p = passive::leg(&m, [0.0, 0.0, deg(10.0), 0.0]);
    // Stretch r (32 deg + rest knee angle): knee torque +F r (flexion), ankle -F r (plantarflexion).
    let f = 6.1e3 * 0.013 * (deg(32.0) + m.springs.gas_rest_knee);
    assert_relative_eq!(p.forces.gas, f, max_relative = 1e-12);
    assert_relative_eq!(p.tau_springs[1], f * 0.013, max_relative = 1e-12);
    assert_relative_eq!(p.tau_springs[2], -f * 0.013, max_relative = 1e-12);
    // Knee flexed by more than ankle + 22 deg beyond its rest angle: slack.
    let slack = passive::leg(&m, [0.0, deg(40.0) + m.springs.gas_rest_knee, deg(10.0), 0.0]);
    assert_eq!(slack.forces.gas, 0.0);
}

#[test]
fn vas_at_20_deg_knee_flexion() {
    let mut m = model("gas-sol");
    m.springs.k_gas = 0.0;
    m.springs.k_toe_tendon = 0.0;
    let p = passive::leg(&m, [0.0, deg(20.0), deg(-22.0), 0.0]);
    let by_hand = -2.16e3 * 0.012 * 0.012 * deg(20.0);
    assert_relative_eq!(p.tau_springs[1], by_hand, max_relative = 1e-12);
    // The paper's rule (VAS supports 10 % of the weight at 20 deg): about the knee, a weight on the
    // line from hip to ankle has the knee's distance from that line as its lever, l sin(10 deg) with
    // equal thigh and shank (27.8 mm). There the spring carries 18 % of the weight, not 10 %: the
    // rule's lever is 50 mm, which no point of the leg has at 20 deg; the paper's k and r are kept as
    // they are, and this pins both numbers.
    let l = m.config.body.thigh_length_m;
    let lever_on_line = l * deg(10.0).sin();
    let share_on_line = -by_hand / (2.22 * G * lever_on_line);
    let rule_lever = -by_hand / (0.1 * 2.22 * G);
    println!(
        "VAS at 20 deg: {:.4} N m; on the hip-ankle line ({:.1} mm) {:.1} % BW; 10 % BW needs {:.1} mm",
        -by_hand,
        lever_on_line * 1e3,
        100.0 * share_on_line,
        rule_lever * 1e3
    );
    assert_relative_eq!(share_on_line, 0.18, max_relative = 0.02);
    assert_relative_eq!(rule_lever, 0.050, max_relative = 0.02);
    // Straight knee: slack.
    assert_eq!(passive::leg(&m, [0.0, 0.0, deg(-22.0), 0.0]).forces.vas, 0.0);
}

#[test]
fn toe_spring_from_15_to_45_deg() {
    let mut m = model("gas-sol");
    m.springs.k_toe_tendon = 0.0;
    let at = |toe: f64| passive::leg(&m, [0.0, 0.0, deg(-22.0), deg(toe)]).tau_springs[3];
    assert_eq!(at(10.0), 0.0);
    // 8.04 N mm/deg over 30 deg.
    assert_relative_eq!(at(45.0), -8.04e-3 * 30.0, max_relative = 1e-12);
}

#[test]
fn toe_tendon_is_slack_in_stance_and_lifts_toe_and_foot_in_swing() {
    let m = model("gas-sol");
    // Stance: knee below 20 deg, ankle dorsiflexed.
    for (knee, ankle) in [(0.0, 0.0), (15.0, 5.0), (19.0, 10.0)] {
        let p = passive::leg(&m, [0.0, deg(knee), deg(ankle), 0.0]);
        assert_eq!(p.forces.toe_tendon, 0.0, "knee {knee} ankle {ankle}");
    }
    // Swing: knee 60 deg, ankle at max plantarflexion.
    let p = passive::leg(&m, [0.0, deg(60.0), deg(-22.0), 0.0]);
    let s = &m.springs;
    let stretch = s.toe_tendon_r_knee * deg(40.0) + s.toe_tendon_r_ankle * deg(22.0);
    assert_relative_eq!(p.forces.toe_tendon, 60e3 * stretch, max_relative = 1e-12);
    let m_tt = {
        let mut n = m.clone();
        n.springs.k_sol = 0.0;
        n.springs.k_gas = 0.0;
        n.springs.k_vas = 0.0;
        n.springs.k_toe = 0.0;
        n
    };
    let p = passive::leg(&m_tt, [0.0, deg(60.0), deg(-22.0), 0.0]);
    assert!(p.tau_springs[3] > 0.0 && p.tau_springs[2] > 0.0 && p.tau_springs[1] < 0.0, "{:?}", p.tau_springs);
}

#[test]
fn a_toe_resting_on_a_raised_stop_carries_the_toe_tendon_mounted_there() {
    // `stops.toe_min_deg` is where the unloaded toe rests; the tendon is mounted with the toe there,
    // so it still tightens at 20 deg of knee flexion, and the start pose puts the toes on that stop.
    let c = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &["stops.toe_min_deg=15".into()]).unwrap();
    let m = Model::from_config(&c);
    let toe = deg(15.0);
    for knee in [0.0, 10.0, 19.9] {
        let p = passive::leg(&m, [0.0, deg(knee), 0.0, toe]);
        assert_eq!(p.forces.toe_tendon, 0.0, "knee {knee}");
    }
    let p = passive::leg(&m, [0.0, deg(50.0), 0.0, toe]);
    assert_relative_eq!(p.forces.toe_tendon, 60e3 * m.springs.toe_tendon_r_knee * deg(30.0), max_relative = 1e-12);
    // The same pose with the toe in line with the foot slackens the tendon by r_T * 15 deg less.
    let flat = passive::leg(&model("gas-sol"), [0.0, deg(50.0), 0.0, toe]);
    let by_hand = 60e3 * (m.springs.toe_tendon_r_knee * deg(30.0) - m.springs.toe_tendon_r_toe * toe);
    assert_relative_eq!(flat.forces.toe_tendon, by_hand, max_relative = 1e-12);
    for side in ecowalker_model::simulate::start_joints(&c) {
        assert_eq!(side[3], toe);
    }
    for side in ecowalker_model::simulate::start_joints(&presets::preset("gas-sol").unwrap()) {
        assert_eq!(side[3], 0.0, "the paper's configurations start with the toes in line with the foot");
    }
}

#[test]
fn paper_ankle_power_equals_spring_torque_times_velocity() {
    for name in ["gas-sol", "sol", "gas"] {
        let m = model(name);
        for k in 0..50 {
            let knee = deg(-2.0 + 1.7 * k as f64);
            let ankle = deg(-21.0 + 0.7 * k as f64);
            let rate = (k as f64 * 0.9).sin() * 3.0;
            let p = passive::leg(&m, [0.0, knee, ankle, 0.0]);
            let spring = p.ankle_spring_torque * rate;
            let paper = passive::ankle_power_paper(&m, knee, ankle, rate);
            assert!((spring - paper).abs() < 1e-12, "{name}: {spring} vs {paper}");
        }
        // Push-off (plantarflexing against a stretched SOL) is positive power.
        assert!(passive::ankle_power_paper(&m, 0.0, deg(10.0), -2.0) > 0.0);
    }
}
