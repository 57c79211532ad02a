//! `ecowalker stability`: the table, the JSON, the basin's picture (PNG and Rerun), a walk that
//! falls reported as such, and bad input refused with the option named.

use std::process::Command;

use ecowalker_tests::{ecowalker, rerun_cli, run_err};

#[test]
fn stability_reports_multipliers_basin_and_picture() {
    let dir = tempfile::tempdir().unwrap();
    let (json, png, rrd) = (dir.path().join("s.json"), dir.path().join("b.png"), dir.path().join("b.rrd"));
    let out = ecowalker()
        .args(["stability", "--config", "sol", "--samples", "24", "--grid", "4", "--json"])
        .arg(&json)
        .arg("--png")
        .arg(&png)
        .arg("--rrd")
        .arg(&rrd)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = String::from_utf8_lossy(&out.stdout);
    for line in ["periodic               yes", "largest multiplier", "its direction", "Lyapunov multiplier", "basin"] {
        assert!(table.contains(line), "no `{line}` in\n{table}");
    }
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let s = &v["stability"];
    assert_eq!(s["periodic"], true);
    let f = &s["floquet"];
    let largest = f["largest_modulus"].as_f64().unwrap();
    // 24 coordinates: height, 8 angles, 2 speeds, 8 rates, the phase difference, 4 PD memories.
    assert_eq!(f["multipliers"].as_array().unwrap().len(), 24);
    assert_eq!(s["coordinates"].as_array().unwrap().len(), 24);
    assert!(largest > 0.0 && largest < 1.0, "SOL's gait: largest modulus {largest}");
    assert!(f["halving_change"].as_f64().unwrap() < 0.01, "{}", f["halving_change"]);
    // The Lyapunov multiplier is the largest modulus again, by another route.
    let lyapunov = s["lyapunov_multiplier"].as_f64().unwrap();
    assert!((lyapunov - largest).abs() / largest < 0.05, "Lyapunov {lyapunov}, largest {largest}");
    let b = &v["basin"];
    let samples = b["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 24);
    assert_eq!(b["grid"].as_array().unwrap().len(), 16);
    let returned = samples.iter().filter(|t| t["fate"]["fate"] == "returned").count();
    assert_eq!(b["fraction"].as_f64().unwrap(), returned as f64 / 24.0);
    // Most of the box comes back (the README's table: 86 % of 256); of 24, some at least must.
    assert!(returned > 0, "no perturbation of 24 came back");
    assert_eq!(&std::fs::read(&png).unwrap()[..8], b"\x89PNG\r\n\x1a\n");
    let o = Command::new(rerun_cli()).args(["rrd", "verify"]).arg(&rrd).output().unwrap();
    assert!(o.status.success(), "rerun rrd verify: {}", String::from_utf8_lossy(&o.stderr));
}

/// The flat-foot GAS+SOL of commit 37ed872 (its assumed values before the rocker sole), whose gait
/// is not periodic: its states on the section differ by 5e-4 from stride to stride.
const FLAT_FOOT: [&str; 15] = [
    "body.sole_radius_m=0",
    "body.trunk_pitch_deg=-2.4765",
    "body.thigh_com_fraction=0.26726",
    "body.shank_com_fraction=0.45644",
    "body.toe_mass_fraction=0.2853",
    "contact.stiffness_n_per_m=15000.0",
    "contact.damping_ns_per_m=175.53",
    "springs.toe_tendon_r_ankle_m=0.01018",
    "springs.gas_rest_knee_deg=5.716",
    "body.boom_mass_x_kg=2.5498",
    "stops.actuated_joint_damping_nms_per_rad=0.04163",
    "stops.ankle_damping_nms_per_rad=0.0061417",
    "stops.knee_min_deg=0.0",
    "stops.stiffness_nm_per_rad=446.55",
    "motor.rotor_inertia_kgm2=3.133e-06",
];

/// A gait that is not periodic: no multipliers, said so, and the Lyapunov multiplier given.
#[test]
fn a_gait_that_is_not_periodic_has_no_multipliers() {
    let sets = FLAT_FOOT.iter().flat_map(|s| ["--set", s]);
    let out = ecowalker()
        .args(["stability", "--config", "gas-sol", "--samples", "0", "--grid", "0"])
        .args(sets)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("periodic               NO"), "{table}");
    assert!(!table.contains("largest multiplier"), "{table}");
    assert!(table.contains("Lyapunov multiplier"), "{table}");
}

/// A walk that falls before the gait is reported as one, not analysed.
#[test]
fn a_walk_that_falls_is_reported_as_such() {
    // A fall height above the standing hip: the walk "falls" at once.
    let out =
        ecowalker().args(["stability", "--config", "sol", "--set", "protocol.fall_hip_height_m=1.0"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("no gait to analyse: the robot fell at"), "{table}");
}

#[test]
fn bad_stability_options_are_refused() {
    for (args, named) in [
        (vec!["--section-phase-cycles", "1.5"], "section"),
        (vec!["--step", "0"], "step"),
        (vec!["--phase-cycles", "0.7"], "phase jump"),
        (vec!["--tolerance", "0"], "tolerance"),
        (vec!["--cycles", "0"], "cycle"),
        (vec!["--grid", "1"], "grid"),
        (vec!["--rrd", "x.rrd"], "--png"),
        (vec!["--grid", "0", "--png", "x.png"], "--grid"),
    ] {
        let err = run_err(ecowalker().arg("stability").args(&args));
        assert!(err.contains(named), "{args:?}: {err}");
    }
    let err = run_err(ecowalker().args(["stability", "--set", "springs.nonsense=1"]));
    assert!(err.contains("springs.nonsense"), "{err}");
}
