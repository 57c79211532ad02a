//! The downloadable FMU set (`ecowalker fmu build --dist`): what a user of the FMUs gets, checked
//! as they would check it, with tools of their own, in a fresh virtual environment that holds only
//! fmpy (the version tests/requirements.txt pins): the sums, every FMU's validity and platforms,
//! the SSP, both standards' closed loops, and the shipped 20-line fmpy script.

use std::process::Command;

use ecowalker_tests::{ecowalker, foreign_platform_libs, pinned, repo, run_code, run_ok, run_stdout};

#[test]
fn the_dist_set_runs_in_a_fresh_environment_with_only_fmpy() {
    let dir = tempfile::tempdir().unwrap();
    let dist = dir.path().join("dist");
    let printed = run_stdout(
        ecowalker()
            .args(["fmu", "build", "--require-all-platforms", "--dist"])
            .arg(&dist)
            .args(foreign_platform_libs()),
    );
    assert!(printed.contains("platforms: aarch64-linux, x86_64-linux, x86_64-windows"), "{printed}");
    for file in ["README.md", "SHA256SUMS", "EcoWalker.ssp", "fmpy_closed_loop.py", "fmi2/EcoWalkerPlant.fmu"] {
        assert!(dist.join(file).is_file(), "{file} is missing from the set");
    }
    // The sums: sha256sum's own check passes, and fails on a changed byte.
    run_ok(Command::new("sha256sum").args(["-c", "SHA256SUMS"]).current_dir(&dist));
    let changed = dir.path().join("changed");
    run_ok(Command::new("cp").arg("-r").arg(&dist).arg(&changed));
    std::fs::write(changed.join("README.md"), "# not the README that was summed\n").unwrap();
    let o = Command::new("sha256sum").args(["-c", "--quiet", "SHA256SUMS"]).current_dir(&changed).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stdout).contains("README.md: FAILED"), "{o:?}");
    let readme = std::fs::read_to_string(dist.join("README.md")).unwrap();
    assert!(readme.contains("| plant | controller |") && readme.contains("configuration"), "{readme}");

    // A fresh environment with fmpy alone.
    let env = dir.path().join("env");
    run_ok(Command::new("python3").args(["-m", "venv"]).arg(&env));
    run_ok(Command::new(env.join("bin/pip")).args([
        "install",
        "--quiet",
        "--disable-pip-version-check",
        &pinned("fmpy"),
    ]));
    let checked = run_stdout(
        Command::new(env.join("bin/python")).arg(repo().join("tests/fmu/dist_check.py")).arg(&dist).arg("5"),
    );
    eprintln!("{checked}");
    for standard in ["fmi2", "fmi3"] {
        let line = checked.lines().find(|l| l.starts_with(&format!("{standard} closed loop"))).expect("a closed loop");
        let x: f64 = line.split("trunk x ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
        let lowest: f64 =
            line.split("lowest trunk height ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
        // Standing and stepping after 5 s: the hip above the fall height, the trunk moved forwards.
        assert!(lowest > 0.25 && x > 0.3, "{line}");
    }
    // The shipped script, from the set's own folder, as its README says.
    let walked =
        run_stdout(Command::new(env.join("bin/python")).args(["fmpy_closed_loop.py", "fmi2"]).current_dir(&dist));
    let speed: f64 = walked.split('(').nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!((0.3..0.8).contains(&speed), "{walked}");

    // A set without all three platforms is refused when they are required.
    let err =
        run_code(ecowalker().args(["fmu", "build", "--require-all-platforms", "--dist"]).arg(dir.path().join("d2")), 2);
    assert!(err.contains("x86_64-windows") && err.contains("aarch64-linux"), "{err}");
    assert!(!dir.path().join("d2").exists(), "nothing written for a refused set");
}
