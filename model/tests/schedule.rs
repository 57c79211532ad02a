//! Phase-scheduled gains in the closed loop: inside the knee's low-gain window (zero kp and kd) the
//! knee's motor current is zero at every sample, outside it the PD law drives the knee as before;
//! a second window has its own factors; the recording holds the factors beside the currents; a
//! window shorter than its transitions, or overlapping the joint's other, is refused with its key.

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
        let kp = rec.get(&channels::kp_factor(side, Joint::Knee)).unwrap();
        let hip_kp = rec.get(&channels::kp_factor(side, Joint::Hip)).unwrap();
        let (mut inside, mut outside_driven) = (0, 0);
        for i in 0..rec.len() {
            let cycle = phase[i] / TAU;
            if (0.55..0.72).contains(&cycle) {
                assert_eq!(knee[i], 0.0, "{} knee at cycle {cycle}: {} A", side.name(), knee[i]);
                assert_eq!(kp[i], 0.0, "the recorded factor at cycle {cycle}");
                inside += 1;
            } else {
                assert_eq!(kp[i], 1.0, "the recorded factor at cycle {cycle}");
                outside_driven += usize::from(knee[i] != 0.0);
            }
            assert_eq!(hip_kp[i], 1.0);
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

#[test]
fn a_second_window_has_its_own_factors_and_may_not_overlap_the_first() {
    let base = presets::preset("gas-sol").unwrap();
    let sets = |extra: &[&str]| {
        let mut v: Vec<String> = [
            "controller.knee_low_gain_start_cycles=0.55",
            "controller.knee_low_gain_end_cycles=0.72",
            "controller.knee_low_gain_kp_factor=0",
        ]
        .map(String::from)
        .into();
        v.extend(extra.iter().map(|s| s.to_string()));
        presets::apply_overrides(&base, &v)
    };
    let config = sets(&[
        "controller.knee_low_gain_2_start_cycles=0.9",
        "controller.knee_low_gain_2_end_cycles=0.1",
        "controller.knee_low_gain_2_kp_factor=0.5",
    ])
    .unwrap();
    let walk = simulate::run(&config, 4.0, true, &mut |_, _| {});
    let rec = &walk.recording;
    let phase = rec.get(&channels::cpg_phase(Side::Right)).unwrap();
    let kp = rec.get(&channels::kp_factor(Side::Right, Joint::Knee)).unwrap();
    let kd = rec.get(&channels::kd_factor(Side::Right, Joint::Knee)).unwrap();
    let mut seen = [0; 3];
    for i in 0..rec.len() {
        let cycle = phase[i] / TAU;
        let expected = if (0.55..0.72).contains(&cycle) {
            0.0
        } else if !(0.1..0.9).contains(&cycle) {
            0.5
        } else {
            1.0
        };
        assert_eq!(kp[i], expected, "at cycle {cycle}");
        assert_eq!(kd[i], 1.0, "kd is not scaled");
        seen[(expected * 2.0) as usize] += 1;
    }
    assert!(seen.iter().all(|&n| n > 200), "samples in each part: {seen:?}");
    for (start, end) in [("0.6", "0.8"), ("0.5", "0.6"), ("0.7", "0.56")] {
        let e = sets(&[
            &format!("controller.knee_low_gain_2_start_cycles={start}"),
            &format!("controller.knee_low_gain_2_end_cycles={end}"),
        ])
        .unwrap_err()
        .to_string();
        assert!(e.contains("controller.knee_low_gain_2_start_cycles") && e.contains("overlaps"), "{start}-{end}: {e}");
    }
    // End to start is no overlap.
    sets(&["controller.knee_low_gain_2_start_cycles=0.72", "controller.knee_low_gain_2_end_cycles=0.8"]).unwrap();
    let e = presets::apply_overrides(&base, &["controller.knee_low_gain_2_end_cycles=1.2".into()]).unwrap_err();
    assert!(e.to_string().contains("controller.knee_low_gain_2_end_cycles"), "{e}");
}

/// `sol+passive-knee-flexion` is `sol` with the schedule's keys, nothing else; the name alone is
/// gas-sol's.
#[test]
fn a_named_schedule_goes_over_each_paper_configuration() {
    use ecowalker_model::keys;
    for base in presets::PRESET_NAMES {
        for schedule in presets::SCHEDULE_NAMES {
            let name = format!("{base}+{schedule}");
            let c = presets::preset(&name).unwrap();
            assert_eq!(c.name, name);
            let b = presets::preset(base).unwrap();
            let over: serde_json::Value = serde_json::from_str(presets::schedule_json(schedule).unwrap()).unwrap();
            let mut changed = 0;
            for key in keys::all::<ecowalker_model::Config>() {
                let (got, was) = (keys::get(&c, key.path).unwrap(), keys::get(&b, key.path).unwrap());
                let (section, field) = key.path.split_once('.').unwrap();
                match over.get(section).and_then(|s| s.get(field)) {
                    Some(v) => {
                        assert_eq!(got, v.as_f64().unwrap(), "{name}: {}", key.path);
                        changed += 1;
                    }
                    None => assert_eq!(got.to_bits(), was.to_bits(), "{name}: {}", key.path),
                }
            }
            assert!(changed >= 3, "{name}: {changed} keys of the schedule");
        }
    }
    let alone = presets::preset("passive-knee-flexion").unwrap();
    assert_eq!(alone, presets::preset("gas-sol+passive-knee-flexion").unwrap());
}
