//! The README's calibration example: the planted problem of sweeps/calibration/ (SOL with three
//! parameters moved, its own 40 s walk the target recording), as the README's two commands run it:
//! the walk recorded into a temporary folder beside a copy of the spec, then calibrated.

use std::path::Path;

use anyhow::{Context, Result};
use ecowalker_model::{presets, simulate};
use ecowalker_sweep::Shard;
use ecowalker_sweep::calibration::{self, CalibrateOptions, spec::Calibration};

pub fn example(root: &Path) -> Result<String> {
    let dir = tempfile::tempdir()?;
    let folder = root.join("sweeps/calibration");
    let planted =
        std::fs::read_to_string(folder.join("planted-sol.json")).context("sweeps/calibration/planted-sol.json")?;
    let mut config = presets::from_json_str(&planted)?;
    config.protocol.duration_s = 40.0;
    config.protocol.transient_s = 20.0;
    let walk = simulate::run(&config, 40.0, true, &mut |_, _| {});
    ecowalker_io::recording_csv::write(&walk.recording, &dir.path().join("planted-walk.csv"))?;
    std::fs::copy(folder.join("planted.json"), dir.path().join("planted.json"))?;
    let cal = Calibration::read(&dir.path().join("planted.json"))?;
    let o = CalibrateOptions {
        threads: 0,
        shard: Shard::ALL,
        out_dir: dir.path().join("out"),
        program: "ecowalker figures".into(),
        default_human: None,
    };
    let report = calibration::calibrate(&cal, &o, &mut |_| {})?;
    let text = crate::commands::calibrate::render(&report);
    Ok(format!(
        "    $ ecowalker simulate --config sweeps/calibration/planted-sol.json --duration 40 --transient 20 \\\n          --out sweeps/calibration/planted-walk.csv\n    $ ecowalker calibrate --spec sweeps/calibration/planted.json\n{}",
        text.lines().map(|l| if l.is_empty() { "\n".to_string() } else { format!("    {l}\n") }).collect::<String>()
    ))
}
