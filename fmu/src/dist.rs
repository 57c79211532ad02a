//! The set a user of the FMUs downloads: the four FMUs and the SSP (as [`package::archives`]
//! makes them), a README for FMU users generated from the variable tables, the closed loop in
//! fmpy as a script of its own, and the SHA-256 sums of every file.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use crate::package::{self, Library, PackageError, write_atomic};
use crate::variables::{Causality, Component};

/// The closed loop in plain fmpy (the repository's `examples/fmpy_closed_loop.py`, one copy).
pub const CLOSED_LOOP_PY: &str = include_str!("../../examples/fmpy_closed_loop.py");
/// The sums' file name (`sha256sum -c SHA256SUMS` checks them).
pub const SUMS: &str = "SHA256SUMS";

/// Writes the whole set into `dir`; returns the paths written, the sums last.
pub fn write(libraries: Vec<Library>, dir: &Path) -> Result<Vec<PathBuf>, PackageError> {
    let platforms: Vec<&'static str> = libraries.iter().map(|l| l.platform.name()).collect();
    let mut files = package::archives(libraries)?;
    files.push((PathBuf::from("README.md"), readme(&platforms).into_bytes()));
    files.push((PathBuf::from("fmpy_closed_loop.py"), CLOSED_LOOP_PY.as_bytes().to_vec()));
    let mut sums = String::new();
    let mut written = Vec::new();
    for (relative, bytes) in &files {
        let _ = writeln!(sums, "{:x}  {}", Sha256::digest(bytes), relative.display());
        let path = dir.join(relative);
        write_atomic(&path, bytes)?;
        written.push(path);
    }
    let path = dir.join(SUMS);
    write_atomic(&path, sums.as_bytes())?;
    written.push(path);
    Ok(written)
}

/// The README for FMU users: what is in the set, the connections, the parameters that matter.
fn readme(platforms: &[&str]) -> String {
    let [plant, controller] = crate::components();
    let mut s = String::new();
    let _ = write!(
        s,
        "# EcoWalker FMUs {version}

The spring-tendon biped EcoWalker (Kiss et al., IROS 2022) as two FMI co-simulation FMUs: the
**plant** (the planar robot on its treadmill, the motors, the spring-tendons and the contacts) and
the **controller** (the paper's CPG and PD, at 1 kHz). Connected by name, they walk the paper's
protocol; each is a Co-Simulation FMU for FMI 2.0 and for FMI 3.0.

| file | what |
|---|---|
| `fmi2/EcoWalkerPlant.fmu`, `fmi2/EcoWalkerController.fmu` | FMI 2.0 Co-Simulation |
| `fmi3/EcoWalkerPlant.fmu`, `fmi3/EcoWalkerController.fmu` | FMI 3.0 Co-Simulation |
| `EcoWalker.ssp` | SSP 1.0: the FMI 2.0 pair wired into the closed loop |
| `fmpy_closed_loop.py` | the closed loop in fmpy, 20 lines: `python3 fmpy_closed_loop.py fmi2` |
| `SHA256SUMS` | `sha256sum -c SHA256SUMS` checks every file |

Platforms in every FMU: {platforms} (FMI 2.0 names no ARM platform: its FMUs carry the x86-64 ones).

## The closed loop
Every communication step (1 ms; a whole number of the plant's 0.5 ms physics steps): set the
controller's inputs from the plant's outputs of the same name, set the plant's inputs from the
controller's outputs of the same name, then step both. The connections:

| from | to | variable | unit |
|---|---|---|---|
",
        version = env!("CARGO_PKG_VERSION"),
        platforms = platforms.join(", "),
    );
    for (from, to, name) in package::connections(&plant, &controller) {
        let source = if from == "plant" { &plant } else { &controller };
        let unit = source.by_name(&name).and_then(|v| v.unit).unwrap_or("");
        let _ = writeln!(s, "| {from} | {to} | `{name}` | {unit} |");
    }
    let _ = write!(
        s,
        "
## Parameters
Both FMUs take the integer parameter `configuration`: 1 = GAS+SOL (the default), 2 = SOL, 3 = GAS,
the paper's three robots. Every other parameter is a key of the configuration (for example
`springs.k_sol_n_per_mm`) with its unit in its name, its range declared, and its meaning in the
description; set it before initialisation and it overrides the chosen configuration.
The plant has {np} parameters, the controller {nc}; `documentation/index.html` inside each FMU
lists every variable.

## Licence and citation
MIT or Apache-2.0, at your option. If you use these FMUs, cite the paper (Kiss, Gonen, Mo,
Buchmann, Renjewski, Badri-Spröwitz, *Gastrocnemius and Power Amplifier Soleus Spring-Tendons
Achieve Fast Human-like Walking in a Bipedal Robot*, IROS 2022) and the EcoWalker software.
",
        np = parameters(&plant),
        nc = parameters(&controller),
    );
    s
}

fn parameters(c: &Component) -> usize {
    c.variables.iter().filter(|v| v.causality == Causality::Parameter).count()
}
