//! `cargo install --path cli` gives a complete program: scripts/test-all.sh installs it into
//! target/install-test (a root of its own), and here it runs from a folder outside the repository,
//! with nothing of the repository on hand: `fmu build` (the FMU library is built into it) and
//! `simulate`, the human reference found in the per-user data folder.

use std::path::Path;
use std::process::Command;

use ecowalker_tests::{repo, run_stdout};

#[test]
fn the_installed_program_builds_fmus_and_simulates_from_anywhere() {
    let exe = repo().join("target/install-test/bin/ecowalker");
    assert!(
        exe.is_file(),
        "{} is missing: scripts/test-all.sh installs it (cargo install --path cli --root target/install-test)",
        exe.display()
    );
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path();
    let printed = run_stdout(Command::new(&exe).args(["fmu", "build", "--out-dir", "fmus"]).current_dir(work));
    assert!(printed.contains("platforms: x86_64-linux"), "{printed}");
    for f in ["fmi2/EcoWalkerPlant.fmu", "fmi2/EcoWalkerController.fmu", "fmi3/EcoWalkerPlant.fmu", "EcoWalker.ssp"] {
        assert!(work.join("fmus").join(f).is_file(), "{f}");
    }
    // The library inside is the one this build made (the same bytes as the workspace's).
    let built = std::fs::read(repo().join("target/release/libecowalker_fmu.so")).unwrap();
    let unpacked = work.join("unpacked");
    let fmu = work.join("fmus/fmi2/EcoWalkerPlant.fmu");
    run_stdout(Command::new("python3").args(["-m", "zipfile", "-e"]).arg(&fmu).arg(&unpacked));
    let shipped = std::fs::read(unpacked.join("binaries/linux64/EcoWalkerPlant.so")).unwrap();
    assert_eq!(shipped.len(), built.len(), "the shipped library is the build's");
    assert!(shipped == built, "the shipped library is the build's, byte for byte");
    let table = run_stdout(Command::new(&exe).args(["simulate", "--duration", "20"]).current_dir(work));
    assert!(table.contains("walking speed") && table.contains("human-likeness"), "{table}");
    assert!(!Path::new(work).join("run.csv").exists(), "simulate writes no file unless asked");
}
