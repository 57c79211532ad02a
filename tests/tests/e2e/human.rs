//! The human reference (docs/human.md): its 2D inverse dynamics against GaitAnalysisToolKit's own
//! reference results, and its figures through `ecowalker human`.

use std::path::PathBuf;

use ecowalker_model::human::{self, Anthropometry};

use ecowalker_tests::*;

/// The fetched data's folder, the per-user one every command uses (scripts/test-all.sh runs
/// `ecowalker human --fetch` first).
pub fn data_dir() -> PathBuf {
    let d = ecowalker_io::human_fetch::reference_dir().unwrap();
    assert!(
        d.join("rawdata.txt").exists() && d.join("refresults.mat").exists(),
        "{} is missing: run `ecowalker human --fetch` (scripts/test-all.sh does)",
        d.display()
    );
    d
}

/// The toolkit's refresults.mat (301 x 15: angles, velocities, moments, forces), read by scipy.
fn toolkit_results() -> Vec<Vec<f64>> {
    let mat = data_dir().join("refresults.mat");
    let out = python_stdout(&format!(
        "import scipy.io\nfor r in scipy.io.loadmat({:?})['refresults']: print(' '.join(repr(float(v)) for v in r))",
        mat.to_str().unwrap()
    ));
    out.lines().map(|l| l.split(' ').map(|v| v.parse().unwrap()).collect()).collect()
}

/// Our inverse dynamics in the toolkit's columns: its ankle angle is -(ours + pi/2), its ankle
/// rate and moment minus ours (plantarflexion positive); hip and knee are the same.
fn toolkit_columns(id: &human::InverseDynamics, k: usize) -> [f64; 15] {
    let mut row = [0.0; 15];
    for j in 0..3 {
        let flip = if j == 2 { -1.0 } else { 1.0 };
        row[j] = if j == 2 { -(id.angle_rad[j][k] + std::f64::consts::FRAC_PI_2) } else { id.angle_rad[j][k] };
        row[3 + j] = flip * id.rate_rad_per_s[j][k];
        row[6 + j] = flip * id.moment_nm_per_kg[j][k];
        row[9 + 2 * j] = id.force_n_per_kg[j][k][0];
        row[10 + 2 * j] = id.force_n_per_kg[j][k][1];
    }
    row
}

/// The largest |ours - toolkit's| of each of the 15 columns.
fn column_errors(id: &human::InverseDynamics, reference: &[Vec<f64>]) -> [f64; 15] {
    assert_eq!(reference.len(), id.time_s.len());
    let mut worst = [0.0f64; 15];
    for (k, r) in reference.iter().enumerate() {
        for (c, v) in toolkit_columns(id, k).iter().enumerate() {
            worst[c] = worst[c].max((v - r[c]).abs());
        }
    }
    worst
}

/// refresults.mat was made by an earlier leg2d.m than the one shipped: at a 4 Hz cut-off (test.m
/// now says 6) and with the foot's mass fraction and radius of gyration for every segment. With
/// those, all 15 columns agree to rounding; with Winter's table, the kinematics and the ankle's
/// loads (which depend on the foot alone) agree to rounding and the hip's and knee's loads differ by
/// what the shank's and thigh's masses add.
#[test]
fn the_inverse_dynamics_gives_the_toolkits_reference_results() {
    let walk = ecowalker_io::human_data::read(&data_dir().join("rawdata.txt"), 67.2).unwrap();
    let reference = toolkit_results();
    let as_made = Anthropometry {
        mass_fraction: [0.0145; 3],
        com_fraction: Anthropometry::WINTER.com_fraction,
        gyration_fraction: [0.475; 3],
    };
    let id = human::inverse_dynamics(&walk, 4.0, &as_made).unwrap();
    let worst = column_errors(&id, &reference);
    assert!(worst.iter().all(|&e| e < 1e-12), "largest error per column: {worst:?}");

    let id = human::inverse_dynamics(&walk, 4.0, &Anthropometry::WINTER).unwrap();
    let worst = column_errors(&id, &reference);
    // angles, velocities, the ankle's moment and force
    for c in [0, 1, 2, 3, 4, 5, 8, 13, 14] {
        assert!(worst[c] < 1e-12, "column {c}: {}", worst[c]);
    }
    // the hip's and knee's moments and forces carry the thigh's and shank's own masses
    for c in [6, 7, 9, 10, 11, 12] {
        assert!(worst[c] > 0.01, "column {c}: {} (the masses should matter)", worst[c]);
    }

    // At the toolkit's stated 6 Hz, the filter is another: the angles move (a test that can fail).
    let id6 = human::inverse_dynamics(&walk, 6.0, &as_made).unwrap();
    assert!(column_errors(&id6, &reference)[0] > 1e-3);
}

/// `ecowalker human`: two whole cycles on the force plate, and a human gait's shape (Perry's
/// textbook figures of normal walking, loosely: toe-off near 60 %, the knee's swing peak near 60 deg,
/// the ankle's push-off peak in late stance, far larger than its storage peak).
#[test]
fn the_human_reference_is_a_human_gait() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("human.json");
    let csv = dir.path().join("human.csv");
    let out = run_stdout(
        ecowalker()
            .args(["human", "--data"])
            .arg(data_dir().join("rawdata.txt"))
            .arg("--json")
            .arg(&json)
            .arg("--out")
            .arg(&csv),
    );
    assert!(out.contains("ankle push-off peak [W/kg]"), "{out}");
    let r = read_json(&json);
    assert_eq!(r["cycles"], 2);
    let num = |v: &serde_json::Value| v.as_f64().unwrap();
    let to = num(&r["toe_off_percent"]);
    assert!((55.0..70.0).contains(&to), "toe-off {to} %");
    let knee = r["per_kg"]["knee_deg"]["mean"].as_array().unwrap().iter().map(num).fold(f64::MIN, f64::max);
    assert!((50.0..75.0).contains(&knee), "knee swing peak {knee} deg");
    let f = &r["figures"];
    let at = num(&f["positive_ankle_power_peak_percent"]);
    assert!((45.0..65.0).contains(&at), "push-off peak at {at} %");
    assert!(num(&f["ankle_power_amplification"]) > 2.0, "{f}");
    let rec = ecowalker_io::recording_csv::read(&csv).unwrap();
    assert_eq!(rec.len(), 301);
    assert!(rec.get("ankle_power_w_per_kg").is_ok());

    // Bad input is refused with the file and line, not a panic.
    let bad = dir.path().join("bad.txt");
    std::fs::write(&bad, "7.0 1 2 3\n").unwrap();
    let err = run_code(ecowalker().args(["human", "--data"]).arg(&bad), 2);
    assert!(err.contains("line 1") && err.contains("16 columns"), "{err}");
}

/// `simulate` ends its table with the robot beside the human and the human-likeness, and writes it
/// in the summary; `--no-human` leaves it out; a named file that is not there is refused before the
/// walk; without the default file the table says how to fetch it.
#[test]
fn simulate_reports_the_human_likeness() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("s.json");
    let data = data_dir().join("rawdata.txt");
    let out = run_stdout(
        ecowalker().args(["simulate", "--duration", "30", "--human-data"]).arg(&data).arg("--json").arg(&json),
    );
    assert!(out.contains("beside a human") && out.contains("human-likeness error"), "{out}");
    let h = &read_json(&json)["analysis"]["human_likeness"];
    let error = h["error"].as_f64().unwrap();
    assert!(error > 0.0 && error < 1.0, "{h}");
    let overlap = h["phase_overlap"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&overlap), "{h}");

    let out = run_stdout(ecowalker().args(["simulate", "--duration", "30", "--no-human"]).arg("--json").arg(&json));
    assert!(!out.contains("human"), "{out}");
    assert!(read_json(&json)["analysis"].get("human_likeness").is_none());

    // From any other working directory the per-user copy is found.
    let out = run_stdout(ecowalker().current_dir(dir.path()).args(["simulate", "--duration", "30"]));
    assert!(out.contains("human-likeness error"), "{out}");
    // Where the reference is not there and cannot be fetched (here: no Python), one line says so and
    // the rest of the table is the same.
    let empty = dir.path().join("empty-data");
    let offline = run_stdout(
        ecowalker()
            .current_dir(dir.path())
            .env("ECOWALKER_DATA_DIR", &empty)
            .env("ECOWALKER_PYTHON", dir.path().join("no-python"))
            .args(["simulate", "--duration", "30"]),
    );
    let notes: Vec<&str> = offline.lines().filter(|l| l.contains("human")).collect();
    assert_eq!(notes.len(), 1, "{offline}");
    assert!(notes[0].contains("left out") && notes[0].contains("pip"), "{offline}");
    let robot = |t: &str| t.lines().take_while(|l| !l.contains("human")).collect::<Vec<_>>().join("\n");
    assert_eq!(robot(&offline), robot(&out), "the robot's table does not depend on the reference");
    // Nothing half-fetched is left: no reference folder, no partial download beside it.
    let folder = empty.join("human-reference");
    let left: Vec<_> = std::fs::read_dir(&folder).map(|d| d.flatten().map(|e| e.path()).collect()).unwrap_or_default();
    assert!(left.is_empty(), "left behind: {left:?}");

    let err = run_code(ecowalker().args(["simulate", "--human-data"]).arg(dir.path().join("none.txt")), 2);
    assert!(err.contains("none.txt"), "{err}");
    let err = run_code(
        ecowalker()
            .args(["tune", "--config", "sol", "--objective", "human-likeness", "--no-human", "--out"])
            .arg(&json),
        2,
    );
    assert!(err.contains("human reference"), "{err}");
}

/// The viewer draws the human reference as the run `human` in the cycle figures, and not with
/// `--no-human`.
#[test]
fn the_viewer_draws_the_human_in_gray_unless_told_not_to() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    run_ok(ecowalker().args(["simulate", "--duration", "12", "--no-human", "--out"]).arg(d.join("run.csv")));
    let entities = |extra: &[&str], name: &str| {
        let rrd = d.join(name);
        run_ok(ecowalker().arg("view").arg(d.join("run.csv")).args(extra).arg("--out").arg(&rrd));
        let print = std::process::Command::new(rerun_cli()).args(["rrd", "print"]).arg(&rrd).output().unwrap();
        String::from_utf8_lossy(&print.stdout).into_owned() + &String::from_utf8_lossy(&print.stderr)
    };
    let data = data_dir().join("rawdata.txt");
    let with = entities(&["--human-data", data.to_str().unwrap()], "with.rrd");
    for entity in ["/figures/ankle_power/human/mean", "/figures/phase/human/mean", "/cycle/knee_deg/human/mean"] {
        assert!(with.contains(entity), "no {entity}:\n{}", &with[..with.len().min(2000)]);
    }
    let without = entities(&["--no-human"], "without.rrd");
    assert!(without.contains("/figures/ankle_power/run/mean"), "{}", &without[..without.len().min(2000)]);
    assert!(!without.contains("/human/"), "human curves with --no-human");
}
