//! The viewer end to end: `simulate --rrd` and `view --out` produce files that Rerun's own
//! `rerun rrd verify` accepts; bad input fails cleanly and leaves nothing behind.

use std::process::Command;

use ecowalker_tests::{ecowalker, rerun_cli, run_err, run_ok};

#[test]
fn simulate_rrd_and_view_overlay_pass_rerun_verify() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for config in ["gas-sol", "gas"] {
        run_ok(
            ecowalker()
                .args(["simulate", "--config", config, "--duration", "12", "--set", "protocol.transient_s=5"])
                .arg("--out")
                .arg(d.join(format!("{config}.csv")))
                .arg("--rrd")
                .arg(d.join(format!("{config}.rrd"))),
        );
    }
    run_ok(
        ecowalker().arg("view").arg(d.join("gas-sol.csv")).arg(d.join("gas.csv")).arg("--out").arg(d.join("both.rrd")),
    );
    for f in ["gas-sol.rrd", "both.rrd"] {
        let out = Command::new(rerun_cli()).args(["rrd", "verify"]).arg(d.join(f)).output().unwrap();
        assert!(
            out.status.success(),
            "rrd verify {f}: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // Nothing but the results in the folder (no partial files).
    let mut names: Vec<String> =
        std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into()).collect();
    names.sort();
    assert!(names.iter().all(|n| !n.contains("partial")), "{names:?}");
}

#[test]
fn bad_input_to_view_fails_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let rrd = d.join("out.rrd");
    // A missing file.
    let e = run_err(ecowalker().arg("view").arg(d.join("missing.csv")).arg("--out").arg(&rrd));
    assert!(e.contains("missing.csv"), "{e}");
    // Missing and non-numeric columns.
    std::fs::write(d.join("cols.csv"), "time_s,trunk_x_m\n0,0\n0.001,0\n").unwrap();
    let e = run_err(ecowalker().arg("view").arg(d.join("cols.csv")).arg("--out").arg(&rrd));
    assert!(e.contains("left_hip_angle_rad"), "{e}");
    std::fs::write(d.join("text.csv"), "time_s,trunk_x_m\n0,x\n").unwrap();
    let e = run_err(ecowalker().arg("view").arg(d.join("text.csv")).arg("--out").arg(&rrd));
    assert!(e.contains("not a number"), "{e}");
    // An unreachable viewer (a port nothing listens on).
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let csv = d.join("walk.csv");
    run_ok(ecowalker().args(["simulate", "--duration", "4"]).arg("--out").arg(&csv));
    let e = ecowalker_tests::run_code(
        ecowalker().arg("view").arg(&csv).args(["--rerun", &format!("rerun+http://127.0.0.1:{port}/proxy")]),
        1,
    );
    // (A runtime failure, exit code 1: the viewer is not there.)
    assert!(e.contains("cannot reach a Rerun viewer"), "{e}");
    let e = ecowalker_tests::run_code(
        ecowalker().args([
            "simulate",
            "--duration",
            "2",
            "--no-recording",
            "--rerun",
            &format!("rerun+http://127.0.0.1:{port}/proxy"),
        ]),
        1,
    );
    assert!(e.contains("cannot reach a Rerun viewer"), "{e}");
    // An unknown tab, and a save into a folder that does not exist.
    let e = run_err(ecowalker().arg("view").arg(&csv).args(["--tab", "Nope", "--out"]).arg(&rrd));
    assert!(e.contains("no tab `Nope`"), "{e}");
    let e = run_err(ecowalker().arg("view").arg(&csv).arg("--out").arg(d.join("no/such/dir/x.rrd")));
    assert!(e.contains("no directory"), "{e}");
    assert!(!rrd.exists(), "a failed view left {}", rrd.display());
    let leftovers: Vec<_> = std::fs::read_dir(d)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().contains("partial"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn simulate_streams_live_to_a_running_viewer() {
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("live.rrd");
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    // A Rerun server that saves what it receives (the stand-in for a viewer on a desk). Started
    // through Python so that SIGINT is reset to its default first: a test run from a background job
    // inherits SIGINT ignored, and the server would never finish its file.
    let reset_sigint =
        "import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execv(sys.argv[1], sys.argv[1:])";
    let mut server = Command::new(ecowalker_tests::python())
        .args(["-c", reset_sigint])
        .arg(rerun_cli())
        .args(["--port", &port.to_string(), "--save"])
        .arg(&saved)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(20);
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(std::time::Instant::now() < deadline, "the rerun server did not start");
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let streamed =
        ecowalker().args(["simulate", "--duration", "6", "--no-recording", "--rerun", &url]).output().unwrap();
    std::thread::sleep(std::time::Duration::from_millis(500));
    // Ctrl-C makes the server finish its file.
    Command::new("kill").args(["-INT", &server.id().to_string()]).status().unwrap();
    let stop = std::time::Instant::now() + std::time::Duration::from_secs(30);
    while server.try_wait().unwrap().is_none() {
        if std::time::Instant::now() > stop {
            let _ = server.kill();
            panic!("the rerun server did not stop within 30 s of SIGINT");
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    assert!(streamed.status.success(), "{}", String::from_utf8_lossy(&streamed.stderr));
    let print = Command::new(rerun_cli()).args(["rrd", "print"]).arg(&saved).output().unwrap();
    let text = String::from_utf8_lossy(&print.stdout).into_owned() + &String::from_utf8_lossy(&print.stderr);
    for entity in ["/left/knee/angle_deg/gas-sol", "/robot/gas-sol/body", "/summary"] {
        assert!(text.contains(entity), "the viewer did not receive {entity}:\n{}", &text[..text.len().min(2000)]);
    }
}
