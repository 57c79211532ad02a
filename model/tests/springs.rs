//! Static torques of every elastic element at the paper's check-points, worked out by hand from
//! the paper's numbers (docs/parameters.md) (one source of force at a time), and the ankle power's two definitions.

use approx::assert_relative_eq;
use ecowalker_model::{Model, passive, presets};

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
        // Supported weight at the foot's length (heel to toe tip, 96 mm): one third within 10 %.
        let supported = -p.ankle_spring_torque / 0.096;
        let third = mass * G / 3.0;
        println!(
            "{name}: {:.3} N m at +15 deg DF supports {supported:.2} N at 96 mm (1/3 BW = {third:.2} N)",
            -by_hand
        );
        assert!((supported / third - 1.0).abs() < 0.10, "{name}: {supported} N vs {third} N");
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
    // 10 % of body weight on a lever of torque / force: report it (the paper gives no lever).
    println!("VAS at 20 deg: {:.4} N m = 10 % BW x {:.1} mm", -by_hand, -by_hand / (0.1 * 2.22 * G) * 1e3);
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
