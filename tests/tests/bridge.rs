//! The hardware bridge end to end over a real link: two network namespaces joined by a veth pair
//! (needs root, as CI runs), the bridge with the controller FMU in one, the virtual robot in the
//! other. The robot must walk as in `simulate`; every fault must end in the safe mode with a clear
//! message. One test at a time (a shared lock): they are timing tests of a 1 kHz loop.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::{Mutex, OnceLock};
use std::time::Duration;

// The bridge's timing tests run in a binary of their own.
use ecowalker_tests::{analyze_summary, ecowalker, fixture_dir, read_json, read_recording, run_ok, venv_bin};

static SERIAL: Mutex<()> = Mutex::new(());

fn exe() -> PathBuf {
    ecowalker().get_program().into()
}

/// The controller FMU of `standard` (`fmi2`, `fmi3`), built once.
fn controller_fmu(standard: &str) -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let dir = fixture_dir("bridge-fmus");
        run_ok(ecowalker().args(["fmu", "build", "--out-dir"]).arg(&dir));
        dir
    });
    dir.join(standard).join("EcoWalkerController.fmu")
}

/// Two namespaces and a veth pair, removed on drop.
struct Link {
    a: String,
    b: String,
}

fn ip(args: &[&str]) {
    let out = Command::new("ip").args(args).output().expect("iproute2's ip");
    assert!(out.status.success(), "ip {args:?}: {}", String::from_utf8_lossy(&out.stderr));
}

impl Link {
    fn new(tag: &str) -> Link {
        let id = format!("{}{tag}", std::process::id() % 100_000);
        let (a, b) = (format!("ewa{id}"), format!("ewb{id}"));
        ip(&["netns", "add", &a]);
        ip(&["netns", "add", &b]);
        ip(&["link", "add", "va", "netns", &a, "type", "veth", "peer", "name", "vb", "netns", &b]);
        ip(&["-n", &a, "link", "set", "va", "up"]);
        ip(&["-n", &b, "link", "set", "vb", "up"]);
        Link { a, b }
    }
    fn robot(&self, args: &[&str]) -> Child {
        Command::new("ip")
            .args(["netns", "exec", &self.b])
            .arg(exe())
            .args(["bridge", "virtual-robot", "--iface", "vb"])
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    }
    fn bridge(&self, args: &[&str]) -> Child {
        self.bridge_with(&controller_fmu("fmi2"), args)
    }
    fn bridge_with(&self, fmu: &Path, args: &[&str]) -> Child {
        Command::new("ip")
            .args(["netns", "exec", &self.a])
            .arg(exe())
            .args(["bridge", "run", "--fmu"])
            .arg(fmu)
            .args(["--iface", "va"])
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    }
}

impl Drop for Link {
    fn drop(&mut self) {
        let _ = Command::new("ip").args(["netns", "del", &self.a]).status();
        let _ = Command::new("ip").args(["netns", "del", &self.b]).status();
    }
}

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A recording's column names and its rows.
fn names_and_rows(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let rec = read_recording(path);
    let rows = (0..rec.len()).map(|i| rec.columns.iter().map(|c| c[i]).collect()).collect();
    (rec.names, rows)
}

/// Walking speed after the first 13 s: the start-up (the defaults' 12 s ramp, or a tuned file's
/// 9.33 s, then the gait settling) differs between a robot held until its motors are ready and
/// `simulate`'s free start, the walk does not.
fn speed(recording: &Path) -> f64 {
    analyze_summary(recording, &["--transient", "13"])["speed_mps"].as_f64().unwrap()
}

/// The touch-downs (ms, both legs) in the curves JSON `ecowalker analyze --curves-json` wrote.
fn touch_downs_ms(curves_json: &Path) -> Vec<i64> {
    let curves = read_json(curves_json);
    curves["touch_down_s"].as_array().unwrap().iter().map(|t| (t.as_f64().unwrap() * 1000.0).round() as i64).collect()
}

/// How many times a session runs when the machine, not the code, ended it (see `retry_stalls`).
const ATTEMPTS: u32 = 5;

/// One session on a new link `tag`: the virtual robot with `robot_args`, then, once it listens, the
/// bridge that `bridge` runs on the link; the outputs of both.
fn session(tag: &str, robot_args: &[&str], bridge: impl FnOnce(&Link) -> Output) -> (Output, Output) {
    let link = Link::new(tag);
    let robot = link.robot(robot_args);
    std::thread::sleep(Duration::from_millis(300));
    let bridge = bridge(&link);
    (bridge, robot.wait_with_output().unwrap())
}

/// This machine is a virtual machine: its vCPUs are sometimes descheduled for tens of milliseconds,
/// now and then several times in a minute. A stall longer than the 20 ms timeouts ends a session
/// safely (as it must: `a_silent_robot_latches_the_safety` checks that), and a run with more than 10
/// missed deadlines (the statistics beside the bridge's recording `rec`) was starved. Such a session
/// is reported with what the machine did (the virtual robot's worst late tick, the hypervisor's
/// steal time) and run again after a pause, on link `{tag}{attempt}`, up to `ATTEMPTS` times; it is
/// never counted as a pass.
fn retry_stalls(
    what: &str,
    tag: &str,
    robot_args: &[&str],
    rec: &Path,
    bridge: impl Fn(&Link) -> Output,
) -> (Output, Output) {
    let stats = rec.with_extension("stats.json");
    let mut attempt = 1;
    loop {
        // A session that writes no statistics must not be judged by the last attempt's.
        let _ = std::fs::remove_file(&stats);
        wait_for_a_quiet_machine(what);
        let steal_before = steal_ms();
        let (out, robot) = session(&format!("{tag}{attempt}"), robot_args, &bridge);
        let (bridge_text, robot_text) = (text(&out), text(&robot));
        let written = std::fs::read_to_string(&stats)
            .ok()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            .unwrap_or_default();
        let misses = written["deadline_misses"].as_u64();
        let ending = written["ending"].as_str().unwrap_or_default();
        // Commands that missed their millisecond reach the plant a sample late: a quiet machine has
        // 13-33 in a 20 s walk, a starved one over a thousand, and that latency changes the gait.
        let late = robot_text.lines().find_map(|l| {
            l.split("virtual robot: ").nth(1)?.split(" commands arrived after").next()?.parse::<u64>().ok()
        });
        let why = if bridge_text.contains("no sensor packet for") || robot_text.contains("no command for 20 ms") {
            Some("a stall over 20 ms ended the session safely".to_string())
        } else if ending.starts_with("safe stop") && ending.contains("deadlines missed in a row") {
            // The loop itself takes about 20 us: several periods missed in a row are the machine
            // descheduling the bridge (seen: 690 ms of steal in a session), which the safety must
            // and does end.
            Some("the machine descheduled the loop for several periods; the safety ended the session".to_string())
        } else if let Some(n) = misses.filter(|&n| n > 10) {
            Some(format!("the machine starved the loop ({n} missed deadlines)"))
        } else {
            late.filter(|&n| n > 200).map(|n| format!("the machine delayed {n} commands past their millisecond"))
        };
        let Some(why) = why.filter(|_| attempt < ATTEMPTS) else { return (out, robot) };
        let late = robot_text.lines().find(|l| l.contains("worst tick start")).unwrap_or("no tick report");
        let steal = steal_ms().zip(steal_before).map(|(a, b)| format!("{} ms", a - b));
        let bridge_lines: Vec<_> =
            bridge_text.lines().filter(|l| l.contains("SAFETY") || l.contains("cycles;")).collect();
        eprintln!(
            "{what}, attempt {attempt}: {why}; again.\n  virtual robot: {late}; hypervisor steal over the session: \
             {}\n  bridge: {}",
            steal.as_deref().unwrap_or("unknown"),
            bridge_lines.join("\n  ")
        );
        std::thread::sleep(Duration::from_secs(2));
        attempt += 1;
    }
}

/// Waits (up to a minute) until the hypervisor gives this VM its CPUs back: less than 100 ms of
/// steal time in a second, summed over the CPUs. A session started in a burst of steal (seen: 11.7 s
/// of steal in a 25 s session) is starved whatever the code does; waiting spares the attempts.
fn wait_for_a_quiet_machine(what: &str) {
    let started = std::time::Instant::now();
    let mut said = false;
    while started.elapsed() < Duration::from_secs(60) {
        let Some(before) = steal_ms() else { return };
        std::thread::sleep(Duration::from_secs(1));
        let Some(after) = steal_ms() else { return };
        if after - before < 100 {
            return;
        }
        if !said {
            eprintln!("{what}: the hypervisor steals {} ms/s of CPU; waiting for a quieter machine", after - before);
            said = true;
        }
    }
}

/// The machine's steal time so far, summed over its CPUs (from /proc/stat, in 10 ms ticks).
fn steal_ms() -> Option<u64> {
    let stat = std::fs::read_to_string("/proc/stat").ok()?;
    let cpu = stat.lines().next()?.split_whitespace().collect::<Vec<_>>();
    (cpu.first() == Some(&"cpu")).then_some(())?;
    Some(cpu.get(8)?.parse::<u64>().ok()? * 10)
}

#[test]
fn the_bridge_drives_the_virtual_robot_and_it_walks_as_in_simulate() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().unwrap();
    let (truth, rec, rrd) =
        (dir.path().join("truth.csv"), dir.path().join("bridge.csv"), dir.path().join("bridge.rrd"));
    let (bridge, robot) =
        retry_stalls("walk", "w", &["--duration", "25", "--out", truth.to_str().unwrap()], &rec, |link| {
            link.bridge(&["--duration", "20", "--out", rec.to_str().unwrap(), "--rrd", rrd.to_str().unwrap()])
                .wait_with_output()
                .unwrap()
        });
    assert!(bridge.status.success(), "bridge: {}\nrobot: {}", text(&bridge), text(&robot));
    assert!(robot.status.success(), "robot: {}", text(&robot));
    eprintln!("{}", text(&bridge));
    let native = dir.path().join("native.csv");
    run_ok(ecowalker().args(["simulate", "--duration", "20", "--out"]).arg(&native));
    let (v, v0) = (speed(&truth), speed(&native));
    eprintln!("walking speed through the bridge {v:.4} m/s, simulate {v0:.4} m/s ({:+.2} %)", 100.0 * (v - v0) / v0);
    assert!((v - v0).abs() / v0 < 0.05, "speed through the bridge {v} vs simulate {v0}");
    // What the bridge itself recorded (the joints' motors, the ankle and boom encoders) is analysed
    // as a simulated walk is, and says what the robot's ground truth says.
    let (own_curves, truth_curves) = (rec.with_extension("curves.json"), truth.with_extension("curves.json"));
    let own = analyze_summary(
        &rec,
        &["--config", "gas-sol", "--transient", "5", "--curves-json", own_curves.to_str().unwrap()],
    );
    let truth_summary = analyze_summary(&truth, &["--transient", "5", "--curves-json", truth_curves.to_str().unwrap()]);
    // (The motor-equation CoT: the bridge's comes from the measured current and rate, quantised by
    // the packets.)
    let motor_cot = own["analysis"]["motor_equation"]["cot_total"].as_f64().unwrap();
    // The same cycles in both, each touch-down found at the same sample or the next: the encoders'
    // quantisation (4e-8 rad in the knees, 3e-7 in the ankles) can move a crossing of the
    // detection's threshold by one sample. Such a shift moves two cycles' time normalisation by a
    // tenth of a percent of the cycle, and with it the pooled curve's sharp storage peak of the
    // ankle power: 0.73 % for one shift among 29 touch-downs (seen in 2 of 12 sessions, where the
    // speed and CoT still agreed to 0.2 %). The amplification is held to 0.5 % when every
    // touch-down agrees, with 0.8 % more per shifted one.
    let (own_td, truth_td) = (touch_downs_ms(&own_curves), touch_downs_ms(&truth_curves));
    assert_eq!(own_td.len(), truth_td.len(), "touch-downs: bridge {own_td:?}, truth {truth_td:?}");
    assert!(own_td.iter().zip(&truth_td).all(|(a, b)| (a - b).abs() <= 1), "bridge {own_td:?}, truth {truth_td:?}");
    let shifted = own_td.iter().zip(&truth_td).filter(|(a, b)| a != b).count();
    eprintln!("touch-downs: {} in each, {shifted} a sample apart", own_td.len());
    for (key, a, tolerance) in [
        ("speed_mps", own["speed_mps"].as_f64().unwrap(), 0.002),
        ("cot_total", motor_cot, 0.005),
        (
            "ankle_power_amplification",
            own["ankle_power_amplification"].as_f64().unwrap(),
            0.005 + 0.008 * shifted as f64,
        ),
    ] {
        let b = truth_summary[key].as_f64().unwrap();
        eprintln!("{key}: bridge recording {a:.4}, robot's truth {b:.4} ({:+.2} %)", 100.0 * (a - b) / b);
        assert!((a - b).abs() / b.abs() < tolerance, "{key}: bridge {a} vs truth {b}");
    }
    // The power board: the bridge's CoT is the measured bus power's. Removing the negative values of
    // the bus (the whole robot regenerating) removes less than removing each motor's: the bus figure
    // is the lower, by a few percent.
    assert_eq!(own["analysis"]["power_source"], "bus", "{own}");
    let bus_cot = own["cot_total"].as_f64().unwrap();
    eprintln!("CoT from the bus power {bus_cot:.4}, from the motor equation {motor_cot:.4}");
    assert!(bus_cot < motor_cot && bus_cot > 0.9 * motor_cot, "bus CoT {bus_cot} vs motor equation {motor_cot}");
    // The bridge's recording has every cycle and its statistics beside it.
    let (names, rows) = names_and_rows(&rec);
    assert!(rows.len() >= 20_000, "{} rows", rows.len());
    assert!(names.contains(&"left_knee_angle_rad".to_string()));
    // Row by row, the bus carries the four motors' electrical power and the standby, as the
    // bridge's own motor-equation total says, to the packets' resolution (1.25 mA x 24 V = 30 mW
    // per bit of the shunt, plus the motors' current and rate bits).
    let at = |n: &str| names.iter().position(|c| c == n).unwrap();
    let (bus, total, volts) = (at("bus_power_w"), at("total_electrical_power_w"), at("bus_voltage_v"));
    let worst = rows.iter().map(|r| (r[bus] - r[total]).abs()).fold(0.0, f64::max);
    eprintln!("bus power against the motor-equation total: worst {worst:.3} W");
    assert!(worst < 0.1, "bus power differs from the motors' by {worst} W");
    assert!(rows.iter().all(|r| r[volts] == 24.0), "the bus reads 24 V");
    let stats = read_json(&rec.with_extension("stats.json"));
    // Nothing was dropped: no command is missing from the board's index count, however late some
    // arrived (the robot's own count of late ones is in its log).
    assert_eq!(stats["commands_lost_reported"], 0, "{stats}");
    assert_eq!(stats["ending"], "completed", "{stats}");
    assert_eq!(stats["ring_overflow_rows"], 0, "{stats}");
    eprintln!("{}", text(&robot).lines().filter(|l| l.contains("arrived after")).collect::<String>());
    // The loop's own time per cycle: median well below 1 ms and 99 % of cycles inside it (the
    // maximum is printed: hypervisor stalls can exceed 1 ms on this virtual machine).
    let compute = &stats["compute"];
    assert!(compute["median_us"].as_f64().unwrap() < 200.0, "{stats}");
    assert!(compute["p99_us"].as_f64().unwrap() < 1000.0, "{stats}");
    eprintln!("bridge loop: {compute}, deadline misses {}", stats["deadline_misses"]);
    // The Rerun recording of the run is a valid .rrd.
    let out = Command::new(venv_bin("rerun")).args(["rrd", "verify"]).arg(&rrd).output().unwrap();
    assert!(out.status.success(), "rerun rrd verify: {}", text(&out));
}

/// Runs a short session with `fault` (run again after a machine stall when `retry` names it, see
/// `retry_stalls`); returns the bridge's output, its recording and the robot's log.
fn faulty(retry: Option<&str>, tag: &str, fault: &[&str]) -> (Output, PathBuf, String, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("bridge.csv");
    let (out, robot) = faulty_bridge(retry, tag, fault, &rec, &[], |_| {});
    (out, rec, robot, dir)
}

/// As `faulty`, with the recording at `rec`, `bridge_args` added to the bridge's and `during` run
/// on the link 1.5 s into the bridge's walk (a fault from outside both programs).
fn faulty_bridge(
    retry: Option<&str>,
    tag: &str,
    fault: &[&str],
    rec: &Path,
    bridge_args: &[&str],
    during: impl Fn(&Link),
) -> (Output, String) {
    let mut args = vec!["--duration", "6"];
    for f in fault {
        args.extend(["--fault", f]);
    }
    let bridge = |link: &Link| {
        let mut all = vec!["--duration", "4", "--out", rec.to_str().unwrap()];
        all.extend(bridge_args);
        let child = link.bridge(&all);
        std::thread::sleep(Duration::from_millis(1500));
        during(link);
        child.wait_with_output().unwrap()
    };
    let (bridge, robot) = match retry {
        Some(what) => retry_stalls(what, tag, &args, rec, bridge),
        None => session(tag, &args, bridge),
    };
    (bridge, text(&robot))
}

/// The robot was sent the safe command (zero current, damping), then the disable, in that order.
fn assert_robot_saw_safe_then_disable(what: &str, robot: &str) {
    let safe = robot.find("safe mode commanded");
    let disabled = robot.find("drivers disabled by the PC");
    assert!(
        matches!((safe, disabled), (Some(s), Some(d)) if s < d),
        "{what}: the robot must get the safe command, then the disable: {robot}"
    );
}

/// The rows of the bridge's recording are consecutive milliseconds, the walk's (`safe_mode` 0) then
/// the safe mode's (1), and how many of the walk's there are.
fn walk_rows(what: &str, rec: &Path) -> usize {
    let (names, rows) = names_and_rows(rec);
    let safe = names.iter().position(|n| n == "safe_mode").unwrap();
    let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert!(t.windows(2).all(|w| (w[1] - w[0] - 1e-3).abs() < 1e-9), "{what}: rows must be consecutive milliseconds");
    let walking = rows.iter().take_while(|r| r[safe] == 0.0).count();
    assert!(rows[walking..].iter().all(|r| r[safe] == 1.0), "{what}: after the walk only safe-mode rows");
    walking
}

fn assert_safe_stop(what: &str, out: &Output, rec: &Path, needle: &str) {
    assert_eq!(out.status.code(), Some(3), "{what}: expected the safety exit code 3: {}", text(out));
    assert!(text(out).contains(needle), "{what}: message should say {needle:?}: {}", text(out));
    let (names, rows) = names_and_rows(rec);
    let safe = names.iter().position(|n| n == "safe_mode").unwrap();
    assert_eq!(rows.last().unwrap()[safe], 1.0, "{what}: the recording ends in the safe mode");
}

#[test]
fn a_silent_robot_latches_the_safety() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (out, rec, _, _d) = faulty(None, "s", &["stop-sending=1.5"]);
    assert_safe_stop("robot stops sending", &out, &rec, "no sensor packet for 20 ms");
}

#[test]
fn a_wrong_session_latches_the_safety() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (out, rec, robot, _d) = faulty(Some("wrong session"), "i", &["wrong-session=1.5"]);
    assert_safe_stop("wrong session", &out, &rec, "sensor packets carry session");
    assert_robot_saw_safe_then_disable("wrong session", &robot);
}

#[test]
fn a_wrong_version_is_refused_at_the_handshake() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (out, _, _, _d) = faulty(None, "v", &["wrong-version"]);
    // A runtime failure (exit code 1): the board answered, with the wrong protocol; nothing moved.
    assert_eq!(out.status.code(), Some(1), "{}", text(&out));
    assert!(text(&out).contains("speaks protocol v3"), "{}", text(&out));
}

#[test]
fn a_driver_error_latches_the_safety() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (out, rec, robot, _d) = faulty(Some("driver error"), "d", &["driver-error=1.5"]);
    assert_safe_stop("driver error", &out, &rec, "driver 0 reports error code 3 (temperature)");
    assert_robot_saw_safe_then_disable("driver error", &robot);
}

/// The FMI 3.0 controller FMU drives the robot as the FMI 2.0 one does. What is checked is the FMU
/// through the bridge, not the machine's timing (the FMI 2.0 walk checks that): the virtual robot in
/// lock-step, the bridge with `lockstep_robot`'s limits.
#[test]
fn the_fmi3_controller_fmu_drives_the_robot_too() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("bridge3.csv");
    let robot_file = lockstep_robot(dir.path(), "gas-sol");
    let robot_file = robot_file.to_str().unwrap();
    let (bridge, robot) = session("f", &["--duration", "24", "--lockstep"], |link| {
        link.bridge_with(
            &controller_fmu("fmi3"),
            &["--robot", robot_file, "--duration", "20", "--out", rec.to_str().unwrap()],
        )
        .wait_with_output()
        .unwrap()
    });
    assert!(bridge.status.success(), "bridge with the FMI 3.0 FMU: {}\nrobot: {}", text(&bridge), text(&robot));
    assert!(text(&robot).contains("lock-step: every tick waited for its command"), "robot: {}", text(&robot));
    assert_eq!(read_json(&rec.with_extension("stats.json"))["ending"], "completed");
    // Walking speed from the bridge's own recording against `simulate` over the same 20 s, after the
    // start-up (see `speed`).
    let v = speed(&rec);
    let native = dir.path().join("native20.csv");
    run_ok(ecowalker().args(["simulate", "--duration", "20", "--out"]).arg(&native));
    let v0 = speed(&native);
    eprintln!(
        "FMI 3.0 controller through the bridge: {v:.4} m/s, simulate {v0:.4} m/s ({:+.2} %)",
        100.0 * (v - v0) / v0
    );
    assert!((v - v0).abs() / v0 < 0.05, "speed through the bridge {v} vs simulate {v0}");
}

/// Lock-step makes the closed loop the machine's business no more: the same session with both
/// programs stopped again and again for 30 ms (SIGSTOP, SIGCONT) mid-walk records the same walk,
/// the robot's ground truth and the bridge's own recording byte for byte.
#[test]
fn a_lockstep_session_is_the_same_when_the_machine_stalls_both_programs() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().unwrap();
    let robot_file = lockstep_robot(dir.path(), "gas-sol");
    let run = |name: &str, stall: bool| {
        let (truth, rec) = (dir.path().join(format!("{name}-truth.csv")), dir.path().join(format!("{name}.csv")));
        let robot_args = ["--duration", "12", "--lockstep", "--out", truth.to_str().unwrap()];
        let link = Link::new(&format!("s{name}"));
        let robot = link.robot(&robot_args);
        std::thread::sleep(Duration::from_millis(300));
        let bridge_args = ["--robot", robot_file.to_str().unwrap(), "--duration", "10", "--out", rec.to_str().unwrap()];
        let mut bridge = link.bridge(&bridge_args);
        let mut stalls = 0;
        // `ip netns exec` execs the program: these pids are the robot's and the bridge's.
        while stall && bridge.try_wait().unwrap().is_none() {
            for pid in [robot.id(), bridge.id()] {
                let pause = |sig: &str| Command::new("kill").args([sig, &pid.to_string()]).status().unwrap();
                pause("-STOP");
                std::thread::sleep(Duration::from_millis(30));
                pause("-CONT");
                std::thread::sleep(Duration::from_millis(20));
                stalls += 1;
            }
        }
        let bridge = bridge.wait_with_output().unwrap();
        let robot = robot.wait_with_output().unwrap();
        assert!(bridge.status.success(), "{name}: bridge: {}\nrobot: {}", text(&bridge), text(&robot));
        assert!(robot.status.success(), "{name}: robot: {}", text(&robot));
        let stats = read_json(&rec.with_extension("stats.json"));
        (std::fs::read(&truth).unwrap(), std::fs::read(&rec).unwrap(), stats, stalls)
    };
    let (truth, rec, _, _) = run("plain", false);
    let (stalled_truth, stalled_rec, stats, stalls) = run("stalled", true);
    // The stalls reached the walk: a sensor packet came over 25 ms after the one before.
    let worst_gap_us = stats["period"]["max_us"].as_f64().unwrap();
    eprintln!("lock-step: {stalls} stalls of 30 ms, worst gap between sensor packets {:.1} ms", worst_gap_us / 1e3);
    assert!(worst_gap_us > 25_000.0, "no stall reached the walk: {stats}");
    assert!(truth.len() > 1_000_000, "{} bytes of ground truth", truth.len());
    assert!(truth == stalled_truth, "the robot's ground truth differs after the stalls");
    assert!(rec == stalled_rec, "the bridge's recording differs after the stalls");
}

/// The robot description of `config` (`ecowalker bridge robot-json`) for a lock-step session: the
/// bridge's deadline burst and sensor timeout raised so that the machine descheduling either program
/// (seen: 8 s of hypervisor steal in a 25 s session, sessions after sessions) cannot end it. Never
/// for the robot: there they are its safety.
fn lockstep_robot(dir: &Path, config: &str) -> PathBuf {
    let out = ecowalker().args(["bridge", "robot-json", "--lockstep", "--config", config]).output().unwrap();
    assert!(out.status.success(), "bridge robot-json: {}", text(&out));
    let path = dir.join("lockstep-robot.json");
    std::fs::write(&path, &out.stdout).unwrap();
    path
}

#[test]
fn a_joint_past_its_limit_latches_the_safety() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (out, rec, robot, _d) = faulty(Some("joint limit"), "l", &["joint-past-limit=1.5"]);
    assert_safe_stop("joint limit", &out, &rec, "outside its limits");
    assert_robot_saw_safe_then_disable("joint limit", &robot);
    walk_rows("joint limit", &rec);
    assert!(text(&out).contains("left_knee at 20"), "{}", text(&out));
}

#[test]
fn random_packet_loss_is_survived_and_counted() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (out, rec, _, _d) = faulty(Some("5 % loss"), "p", &["drop=0.05"]);
    assert!(out.status.success(), "5 % loss must not stop the bridge: {}", text(&out));
    let stats = read_json(&rec.with_extension("stats.json"));
    let lost = stats["sensor_packets_lost"].as_u64().unwrap();
    let reported = stats["commands_lost_reported"].as_u64().unwrap();
    eprintln!("5 % loss: {lost} sensor packets lost, board reports {reported} commands lost");
    assert!((100..400).contains(&lost), "about 5 % of 4000 sensor packets should be lost, got {lost}");
    // The board counts gaps in the command index (the firmware's rule): the 5 % the link drops.
    assert!((100..400).contains(&reported), "about 5 % of 4000 commands should be lost, got {reported}");
}

#[test]
fn sigint_mid_walk_stops_safely_with_a_complete_recording() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("bridge.csv");
    let (out, robot) = retry_stalls("SIGINT", "c", &["--duration", "10"], &rec, |link| {
        let bridge = link.bridge(&["--duration", "8", "--out", rec.to_str().unwrap()]);
        std::thread::sleep(Duration::from_secs(3));
        // `ip netns exec` execs the program: this pid is the bridge.
        let status = Command::new("sh").args(["-c", &format!("kill -INT {}", bridge.id())]).status().unwrap();
        assert!(status.success());
        bridge.wait_with_output().unwrap()
    });
    assert_safe_stop("SIGINT", &out, &rec, "stopped by a signal");
    let (_, rows) = names_and_rows(&rec);
    // Complete: one row per millisecond up to the stop, then the safe mode (0.2 s).
    let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert!(t.windows(2).all(|w| (w[1] - w[0] - 1e-3).abs() < 1e-9), "rows must be consecutive milliseconds");
    assert!(t.len() > 2500, "{} rows after 3 s", t.len());
    assert!(text(&robot).contains("drivers disabled by the PC"), "the last command must disable: {}", text(&robot));
}

#[test]
fn bad_bridge_input_is_refused_with_a_message() {
    let run = |args: &[&str]| {
        let out = ecowalker().args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?} should fail: {}", text(&out));
        text(&out)
    };
    let fmu = controller_fmu("fmi2").to_str().unwrap().to_string();
    let e = run(&["bridge", "run", "--fmu", &fmu, "--iface", "nosuchif0", "--duration", "1"]);
    assert!(e.contains("nosuchif0"), "{e}");
    let e = run(&["bridge", "run", "--fmu", &fmu, "--iface", "lo", "--duration=-1"]);
    assert!(e.contains("--duration"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let robot = dir.path().join("robot.json");
    let out = ecowalker().args(["bridge", "robot-json"]).output().unwrap();
    let mut json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    json["safe_damping_a_per_krpm"] = 5.0.into();
    std::fs::write(&robot, json.to_string()).unwrap();
    let e = run(&["bridge", "run", "--fmu", &fmu, "--iface", "lo", "--robot", robot.to_str().unwrap()]);
    assert!(e.contains("safe_damping_a_per_krpm"), "{e}");
    json["safe_damping_a_per_krpm"] = 0.2.into();
    json["polarty"] = 1.into();
    std::fs::write(&robot, json.to_string()).unwrap();
    let e = run(&["bridge", "run", "--fmu", &fmu, "--iface", "lo", "--robot", robot.to_str().unwrap()]);
    assert!(e.contains("polarty"), "{e}");
    let e = run(&["bridge", "virtual-robot", "--iface", "lo", "--fault", "meteor"]);
    assert!(e.contains("meteor"), "{e}");
    // A parameter the controller FMU does not have, before anything is sent.
    let e = run(&["bridge", "run", "--fmu", &fmu, "--iface", "lo", "--fmu-set", "controller.hip_gain_typo=1"]);
    assert!(e.contains("controller.hip_gain_typo"), "{e}");
    let e = run(&["bridge", "run", "--fmu", &fmu, "--iface", "lo", "--fmu-set", "fault.step_error_at_s"]);
    assert!(e.contains("NAME=VALUE"), "{e}");
    let e = run(&["bridge", "run", "--fmu", &fmu, "--iface", "lo", "--config", "/nonexistent/tuned.json"]);
    assert!(e.contains("/nonexistent/tuned.json"), "{e}");
}

/// The controller FMU's fault `parameter` set to 1.5 s: the bridge must end in the safe mode saying
/// `needle`, the robot get the safe command then the disable, and the recording hold every cycle up
/// to the fault (the 1500th; the 1501st if the summed time rounds below 1.5 s). The bridge's output.
fn an_fmu_fault_ends_safe(what: &str, tag: &str, parameter: &str, needle: &str) -> Output {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("bridge.csv");
    let set = format!("{parameter}=1.5");
    let (out, robot) = faulty_bridge(Some(what), tag, &[], &rec, &["--fmu-set", &set], |_| {});
    assert_safe_stop(what, &out, &rec, needle);
    assert_robot_saw_safe_then_disable(what, &robot);
    let walking = walk_rows(what, &rec);
    assert!((1500..=1501).contains(&walking), "{what}: {walking} rows of walking");
    out
}

#[test]
fn an_fmu_error_mid_walk_ends_in_the_safe_mode() {
    let out = an_fmu_fault_ends_safe("FMU error", "e", "fault.step_error_at_s", "fault injected");
    assert!(text(&out).contains("doStep failed"), "{}", text(&out));
}

/// The NaN sample at 1.5 s is never sent, nor recorded as a walking row.
#[test]
fn a_non_finite_fmu_output_ends_in_the_safe_mode() {
    an_fmu_fault_ends_safe("non-finite output", "n", "fault.non_finite_at_s", "non-finite outputs");
}

/// A tmpfs of `kb` kilobytes mounted on a new directory, unmounted on drop.
struct SmallDisk(tempfile::TempDir);

impl SmallDisk {
    fn new(kb: u32) -> SmallDisk {
        let dir = tempfile::tempdir().unwrap();
        let out = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={kb}k"), "tmpfs"])
            .arg(dir.path())
            .output()
            .expect("mount");
        assert!(out.status.success(), "mount a tmpfs: {}", String::from_utf8_lossy(&out.stderr));
        SmallDisk(dir)
    }
}

impl Drop for SmallDisk {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(self.0.path()).status();
    }
}

#[test]
fn a_full_disk_mid_walk_ends_in_the_safe_mode_with_every_row_that_fit() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let disk = SmallDisk::new(400);
    let rec = disk.0.path().join("bridge.csv");
    let (out, robot) = faulty_bridge(Some("disk full"), "full", &[], &rec, &[], |_| {});
    assert_eq!(out.status.code(), Some(3), "disk full: expected the safety exit code 3: {}", text(&out));
    assert!(text(&out).contains("the recording failed"), "{}", text(&out));
    assert!(text(&out).contains("No space left on device"), "{}", text(&out));
    assert_robot_saw_safe_then_disable("disk full", &robot);
    // The file is cut back to its last complete row: it parses, its rows are consecutive, and it
    // holds what 400 kB hold (the walk is 4 s: far more than fits).
    let content = std::fs::read_to_string(&rec).unwrap();
    assert!(content.ends_with('\n'), "the CSV ends with a complete row");
    let walking = walk_rows("disk full", &rec);
    eprintln!("disk full: {walking} rows in 400 kB, {} bytes", content.len());
    assert!(walking > 300 && content.len() > 300_000, "{walking} rows, {} bytes", content.len());
}

#[test]
fn the_link_going_down_mid_walk_ends_in_the_safe_mode() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("bridge.csv");
    // The veth pair deleted 1.5 s into the walk: neither side can send any more.
    let (out, robot) = faulty_bridge(None, "down", &[], &rec, &[], |link| ip(&["-n", &link.a, "link", "del", "va"]));
    assert_eq!(out.status.code(), Some(3), "link down: expected the safety exit code 3: {}", text(&out));
    let t = text(&out);
    assert!(t.contains("the link failed") || t.contains("no sensor packet for 20 ms"), "{t}");
    // The safe command cannot reach a board behind a dead link: the bridge says so (the board's
    // own 20 ms timeout limps its motors).
    assert!(t.contains("could not be sent"), "{t}");
    eprintln!("link down: bridge: {}\nrobot: {robot}", t.lines().filter(|l| l.contains("SAFETY")).collect::<String>());
    let walking = walk_rows("link down", &rec);
    assert!((1000..=1700).contains(&walking), "{walking} rows of walking before the link went down at about 1.5 s");
}

/// A configuration file (a tuned controller) runs on the robot as in `simulate`: the bridge sets its
/// controller section on the FMU key by key, the virtual robot simulates its body.
#[test]
fn a_configuration_file_runs_through_the_bridge_as_in_simulate() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    // The committed result of `ecowalker tune --config sol --objective speed`.
    let tuned = Path::new(env!("CARGO_MANIFEST_DIR")).join("../sweeps/tuned/tuned-sol-speed.json");
    let tuned = tuned.to_str().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let (truth, rec) = (dir.path().join("truth.csv"), dir.path().join("bridge.csv"));
    // Lock-step (see `the_fmi3_controller_fmu_drives_the_robot_too`): this checks the configuration's
    // way through the bridge, not the machine's timing.
    let robot_file = lockstep_robot(dir.path(), tuned);
    let robot_file = robot_file.to_str().unwrap();
    let robot_args = ["--duration", "25", "--config", tuned, "--out", truth.to_str().unwrap(), "--lockstep"];
    let (bridge, robot) = session("t", &robot_args, |link| {
        link.bridge(&["--robot", robot_file, "--duration", "20", "--config", tuned, "--out", rec.to_str().unwrap()])
            .wait_with_output()
            .unwrap()
    });
    assert!(bridge.status.success(), "bridge: {}\nrobot: {}", text(&bridge), text(&robot));
    assert_eq!(read_json(&rec.with_extension("stats.json"))["ending"], "completed");
    let native = dir.path().join("native.csv");
    run_ok(ecowalker().args(["simulate", "--duration", "20", "--config", tuned, "--out"]).arg(&native));
    let (v, v0) = (speed(&truth), speed(&native));
    let preset = speed(&native_preset(dir.path()));
    eprintln!("tuned through the bridge {v:.4} m/s, simulate {v0:.4} m/s, the preset sol {preset:.4} m/s");
    assert!((v - v0).abs() / v0 < 0.05, "speed through the bridge {v} vs simulate {v0}");
    // And it is the tuned walk, not the preset's.
    assert!(v > 1.2 * preset, "the tuned walk {v} m/s should be much faster than sol's {preset} m/s");
}

fn native_preset(dir: &Path) -> PathBuf {
    let out = dir.join("sol.csv");
    run_ok(ecowalker().args(["simulate", "--duration", "20", "--config", "sol", "--out"]).arg(&out));
    out
}

/// A gain schedule from a configuration file runs on the robot: the bridge sets its keys on the
/// controller FMU, and the recorded current commands of both knees are zero at every sample whose
/// oscillator phase is inside the window (the recorded kp factor 0 there and 1 elsewhere), driven
/// outside it; the safety latches are those of every run (the session completes).
#[test]
fn a_gain_schedule_runs_through_the_bridge_with_its_window_in_the_currents() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("passive-knee.json");
    let (start, end) = (0.55, 0.72);
    let config = serde_json::json!({
        "base": "gas-sol",
        "controller": {
            "knee_low_gain_start_cycles": start,
            "knee_low_gain_end_cycles": end,
            "knee_low_gain_kp_factor": 0.0,
            "knee_low_gain_kd_factor": 0.0,
        }
    });
    std::fs::write(&file, config.to_string()).unwrap();
    let file = file.to_str().unwrap();
    let rec = dir.path().join("bridge.csv");
    let robot_file = lockstep_robot(dir.path(), file);
    let robot_file = robot_file.to_str().unwrap();
    let (bridge, robot) = session("g", &["--duration", "8", "--config", file, "--lockstep"], |link| {
        link.bridge(&["--robot", robot_file, "--duration", "6", "--config", file, "--out", rec.to_str().unwrap()])
            .wait_with_output()
            .unwrap()
    });
    assert!(bridge.status.success(), "bridge: {}\nrobot: {}", text(&bridge), text(&robot));
    assert_eq!(read_json(&rec.with_extension("stats.json"))["ending"], "completed");
    let (names, rows) = names_and_rows(&rec);
    let col = |name: &str| names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no column {name}"));
    let safe = col("safe_mode");
    for side in ["left", "right"] {
        let (phase, command) = (col(&format!("{side}_cpg_phase_rad")), col(&format!("{side}_knee_current_command_a")));
        let kp = col(&format!("{side}_knee_kp_factor"));
        let (mut inside, mut driven) = (0, 0);
        for r in rows.iter().filter(|r| r[safe] == 0.0) {
            let cycle = r[phase] / std::f64::consts::TAU;
            if (start..end).contains(&cycle) {
                assert_eq!(r[command], 0.0, "{side} knee command at cycle {cycle:.3}");
                assert_eq!(r[kp], 0.0, "{side} knee kp factor at cycle {cycle:.3}");
                inside += 1;
            } else {
                assert_eq!(r[kp], 1.0, "{side} knee kp factor at cycle {cycle:.3}");
                driven += usize::from(r[command] != 0.0);
            }
        }
        eprintln!("{side} knee: {inside} samples without current in the window, {driven} driven outside it");
        // 6 s of a 1 s cycle: about 6 x 170 samples inside, the rest driven.
        assert!(inside > 800, "{side}: {inside} samples in the window");
        assert!(driven > 3500, "{side}: {driven} driven samples outside it");
    }
}
