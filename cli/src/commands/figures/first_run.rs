//! The README's sample of the main job's output: the beginning of what `ecowalker simulate --rrd
//! run.rrd --out run.csv` prints (the README's first command runs it), made by running this very
//! program in a temporary folder.

use anyhow::{Context, Result, bail};

/// Lines of the output the README shows.
const LINES: usize = 18;

pub fn sample() -> Result<String> {
    let exe = std::env::current_exe().context("cannot locate this program")?;
    let dir = tempfile::tempdir().context("a temporary folder for the first run")?;
    let out = std::process::Command::new(exe)
        .args(["simulate", "--rrd", "run.rrd", "--out", "run.csv"])
        .current_dir(dir.path())
        .stderr(std::process::Stdio::inherit())
        .output()
        .context("running simulate")?;
    if !out.status.success() {
        bail!("simulate failed ({})", out.status);
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let mut s = String::from("    $ scripts/simulate.sh --rrd run.rrd --out run.csv\n");
    for line in text.lines().take(LINES) {
        s.push_str(&format!("    {line}\n").replace("    \n", "\n"));
    }
    s.push_str("    ...\n");
    Ok(s)
}
