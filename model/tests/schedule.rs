//! Phase-scheduled gains in the closed loop: inside the knee's low-gain window (zero kp and kd) the
//! knee's motor current is zero at every sample, outside it the PD law drives the knee as before;
//! a window shorter than its transitions is refused with its key.

use std::f64::consts::TAU;

use ecowalker_model::conventions::{Joint, Side};
use ecowalker_model::presets;
use ecowalker_model::recording::channels;
use ecowalker_model::simulate;

#[test]
fn the_knee_gets_no_current_inside_its_window_only() {
    let base = presets::preset("gas-sol").unwrap();
    let config = presets::apply_overrides(
        &base,
        &[
            "controller.knee_low_gain_start_cycles=0.55".into(),
            "controller.knee_low_gain_end_cycles=0.72".into(),
            "controller.knee_low_gain_kp_factor=0".into(),
            "controller.knee_low_gain_kd_factor=0".into(),
        ],
    )
    .unwrap();
    let walk = simulate::run(&config, 8.0, true, &mut |_, _| {});
    let rec = &walk.recording;
    for side in Side::BOTH {
        let phase = rec.get(&channels::cpg_phase(side)).unwrap();
        let knee = rec.get(&channels::current(side, Joint::Knee)).unwrap();
        let hip = rec.get(&channels::current(side, Joint::Hip)).unwrap();
        let (mut inside, mut outside_driven) = (0, 0);
        for i in 0..rec.len() {
            let cycle = phase[i] / TAU;
            if (0.55..0.72).contains(&cycle) {
                assert_eq!(knee[i], 0.0, "{} knee at cycle {cycle}: {} A", side.name(), knee[i]);
                inside += 1;
            } else if knee[i] != 0.0 {
                outside_driven += 1;
            }
        }
        assert!(inside > 1000, "{inside} samples in the window");
        assert!(outside_driven > 3000, "{outside_driven} driven samples outside it");
        assert!(hip.iter().filter(|c| **c != 0.0).count() > rec.len() / 2, "the hip is not scheduled");
    }
}

#[test]
fn the_empty_schedule_is_the_papers_controller_and_a_short_window_is_refused() {
    let base = presets::preset("gas-sol").unwrap();
    // A scale without a window changes nothing, bit for bit.
    let scaled_only = presets::apply_overrides(&base, &["controller.knee_low_gain_kp_factor=0".into()]).unwrap();
    let a = simulate::run(&base, 3.0, true, &mut |_, _| {});
    let b = simulate::run(&scaled_only, 3.0, true, &mut |_, _| {});
    assert_eq!(a.recording.columns, b.recording.columns);
    let e = presets::apply_overrides(
        &base,
        &[
            "controller.knee_low_gain_start_cycles=0.6".into(),
            "controller.knee_low_gain_end_cycles=0.65".into(),
            "controller.gain_transition_cycles=0.04".into(),
        ],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("controller.knee_low_gain_end_cycles") && e.contains("transitions"), "{e}");
}
