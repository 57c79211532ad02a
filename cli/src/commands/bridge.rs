//! `ecowalker bridge run`, `bridge virtual-robot` and `bridge robot-json`: the controller FMU on the
//! robot through the ODRI master board, the virtual robot that answers in the board's place, and the
//! robot description both read.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ecowalker_hw_bridge::bridge::{self, BridgeSpec, Ending};
use ecowalker_hw_bridge::link::Link;
use ecowalker_hw_bridge::robot::Robot;
use ecowalker_hw_bridge::virtual_robot::{self, Faults, Pacing};
use ecowalker_model::Config;

use crate::config_arg::ConfigArgs;
use ecowalker_viewer::{Destination, LiveRun};

use crate::output::write_json;

/// The hardware commands, under one name.
#[derive(clap::Subcommand)]
pub enum Command {
    /// Run the controller FMU on the robot through the ODRI master board (raw Ethernet).
    ///
    /// Tested against the virtual robot only (`ecowalker bridge virtual-robot`), never on hardware
    /// yet. For a first run on the robot: lift it so the feet swing free, set a low current_limit_a
    /// (about 1 A) in robot.json, hold it in the start pose that `ecowalker bridge robot-json`
    /// prints (the zero-pose calibration reads every offset there), run a few seconds with --rerun
    /// and check that every joint follows its reference with the right sign; docs/hw-bridge.md lists
    /// the steps. Every failure ends in the safe mode (zero current with damping, then disable) and
    /// exit code 3.
    #[command(after_help = "Examples:\n  \
        ecowalker bridge run --fmu target/fmu/fmi2/EcoWalkerController.fmu --iface eth0 --duration 5 --rerun\n  \
        ecowalker bridge run --fmu EcoWalkerController.fmu --iface eth0 --robot robot.json --config sol --out run.csv")]
    Run(BridgeArgs),
    /// Answer as the robot's master board, over the plant model (to try the bridge without hardware).
    #[command(after_help = "Example (two network namespaces joined by a veth pair, as the tests do):\n  \
        ecowalker bridge virtual-robot --iface veth1 --duration 20 --out truth.csv")]
    VirtualRobot(VirtualArgs),
    /// Print the default robot description (robot.json) for `bridge run --robot`.
    #[command(after_help = "Example:\n  ecowalker bridge robot-json > robot.json")]
    RobotJson(RobotArgs),
}

pub fn run(command: Command) -> Result<()> {
    match command {
        Command::Run(a) => run_bridge(a),
        Command::VirtualRobot(a) => run_virtual(a),
        Command::RobotJson(a) => robot_json(a),
    }
}

#[derive(clap::Args)]
pub struct BridgeArgs {
    /// The controller FMU (FMI 2.0 or 3.0).
    #[arg(long)]
    fmu: PathBuf,
    /// Network interface of the master board (raw Ethernet; needs root or CAP_NET_RAW).
    #[arg(long)]
    iface: String,
    /// Wiring, calibration and limits (default: EcoWalker's, see `ecowalker bridge robot-json`).
    #[arg(long)]
    robot: Option<PathBuf>,
    /// The configuration whose controller section the FMU runs (its CPG and PD values), set on the
    /// FMU key by key and read back; the power figures of the recording use its motor section.
    #[command(flatten)]
    config: ConfigArgs,
    /// Set a further parameter of the controller FMU, e.g. --fmu-set fault.step_error_at_s=2
    /// (repeatable; read back and checked).
    #[arg(long = "fmu-set", value_name = "NAME=VALUE")]
    fmu_sets: Vec<String>,
    /// Control duration, s.
    #[arg(long, default_value_t = 120.0)]
    duration: f64,
    /// Recording to write while running (CSV, simulate's column names for what the bridge
    /// measures; loop statistics beside it as FILE.stats.json).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Also write a Rerun recording of the run's time series (open it with `rerun FILE.rrd`).
    #[arg(long, value_name = "FILE.rrd", conflicts_with = "rerun")]
    rrd: Option<PathBuf>,
    /// Stream the run's time series live to a running Rerun viewer.
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = ecowalker_viewer::LOCAL_VIEWER_URL)]
    rerun: Option<String>,
}

#[derive(clap::Args)]
pub struct VirtualArgs {
    /// Network interface to answer on.
    #[arg(long)]
    iface: String,
    /// The configuration of the simulated robot (a paper configuration or a file, as `simulate`).
    #[command(flatten)]
    config: ConfigArgs,
    /// Wiring, calibration and limits (default: EcoWalker's, see `ecowalker bridge robot-json`).
    #[arg(long)]
    robot: Option<PathBuf>,
    /// Active-control duration, s.
    #[arg(long, default_value_t = 120.0)]
    duration: f64,
    /// The plant's own recording (ground truth, simulate's columns).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Faults for tests: stop-sending=S, wrong-session=S, wrong-version, driver-error=S,
    /// joint-past-limit=S, drop=FRACTION (times in s of active control; repeatable).
    #[arg(long = "fault", value_name = "FAULT")]
    faults: Vec<String>,
    /// Wait for the command that answers each sensor packet instead of keeping the 1 ms schedule, so
    /// that the closed loop does not depend on how the machine schedules the two programs (a loaded
    /// or virtual machine). The bridge's own deadline and sensor timeout still apply: raise
    /// `deadline_miss_burst` and `sensor_timeout_s` in a copy of robot.json for such a machine.
    #[arg(long)]
    lockstep: bool,
}

#[derive(clap::Args)]
pub struct RobotArgs {
    /// The configuration whose start pose the description holds.
    #[command(flatten)]
    config: ConfigArgs,
    /// For a lock-step session with the virtual robot (`bridge virtual-robot --lockstep`): the
    /// bridge's deadline-miss burst and sensor timeout raised, so that a machine that stalls both
    /// programs does not end the session. Never for the real robot.
    #[arg(long)]
    lockstep: bool,
}

/// `NAME=VALUE` pairs of `--fmu-set`.
fn parse_fmu_sets(list: &[String]) -> Result<Vec<(String, f64)>> {
    list.iter()
        .map(|item| {
            let (name, value) =
                item.split_once('=').ok_or_else(|| crate::bad_input!("--fmu-set {item}: expected NAME=VALUE"))?;
            let value: f64 =
                value.trim().parse().map_err(|_| crate::bad_input!("--fmu-set {item}: {value:?} is not a number"))?;
            Ok((name.trim().to_string(), value))
        })
        .collect()
}

/// EcoWalker's default robot description, started in the configuration's documented start pose
/// (the one `simulate` and the virtual robot start from).
fn default_robot(config: &Config) -> Robot {
    let [l, r] = ecowalker_model::simulate::start_joints(config);
    Robot::default_for([l[0], l[1], r[0], r[1]], l[2])
}

fn load_robot(path: &Option<PathBuf>, config: &Config) -> Result<Robot> {
    let robot = match path {
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| crate::bad_input!("cannot read {}: {e}", p.display()))?;
            serde_json::from_str(&text).with_context(|| format!("{} is not a robot description", p.display()))?
        }
        None => default_robot(config),
    };
    robot.validate().map_err(|e| crate::bad_input!("robot description: {e}"))?;
    Ok(robot)
}

/// The raw link on `iface`; an interface that does not exist is bad input.
fn open_link(iface: &str) -> Result<Link> {
    if !std::path::Path::new("/sys/class/net").join(iface).exists() {
        return Err(crate::bad_input!("no network interface {iface} (see `ip link`)"));
    }
    Ok(Link::open(iface)?)
}

fn robot_json(a: RobotArgs) -> Result<()> {
    let config = a.config.load()?;
    let mut robot = default_robot(&config);
    if a.lockstep {
        robot.deadline_miss_burst = LOCKSTEP_DEADLINE_MISS_BURST;
        robot.sensor_timeout_s = LOCKSTEP_SENSOR_TIMEOUT_S;
    }
    outln!("{}", serde_json::to_string_pretty(&robot)?)?;
    Ok(())
}

/// A lock-step tick waits for the bridge, so the bridge's deadline is no safety there; what is
/// left is the sensor timeout, raised from the board's 20 ms to ride out a stalled machine.
const LOCKSTEP_DEADLINE_MISS_BURST: u32 = 1_000_000;
const LOCKSTEP_SENSOR_TIMEOUT_S: f64 = 2.0;

fn run_bridge(a: BridgeArgs) -> Result<()> {
    if !(a.duration.is_finite() && a.duration > 0.0) {
        return Err(crate::bad_input!("--duration must be a positive number of seconds, got {}", a.duration));
    }
    let config = a.config.load()?;
    let fmu_parameters = parse_fmu_sets(&a.fmu_sets)?;
    let robot = load_robot(&a.robot, &config)?;
    let link = open_link(&a.iface)?;
    let destination = match (&a.rrd, &a.rerun) {
        (Some(path), _) => Some(Destination::Save(path.clone())),
        (None, Some(url)) => Some(Destination::Connect(url.clone())),
        (None, None) => None,
    };
    let name = ecowalker_viewer::path_safe(&format!("{}-robot", config.name));
    // A live viewer gets the rows on its own thread (normal priority): the 1 kHz loop only hands over
    // copies of the new rows every 100 ms. An .rrd file is written after the run, so that it cannot
    // disturb the loop at all (the Rerun SDK's allocations contend with the locked real-time loop).
    let (tx, rx) = std::sync::mpsc::channel::<(Vec<String>, Vec<Vec<f64>>)>();
    let viewer = match &destination {
        Some(d @ Destination::Connect(_)) => Some(live_viewer(d, &name, &config, rx)?),
        _ => None,
    };
    let spec = BridgeSpec { fmu: a.fmu, config, robot, duration_s: a.duration, record: a.out.clone(), fmu_parameters };
    let mut handed = 0;
    let run = bridge::run(&link, &spec, &mut |m| eprintln!("bridge: {m}"), &mut |rec| {
        if viewer.is_some() && rec.len() > handed {
            let chunk = rec.columns.iter().map(|c| c[handed..].to_vec()).collect();
            // A viewer that went away never stops the robot's loop (its error is reported below).
            let _ = tx.send((rec.names.clone(), chunk));
            handed = rec.len();
        }
    });
    drop(tx);
    if let Some(v) = viewer {
        match v.join() {
            Ok(Ok(())) => {}
            Ok(Err(e)) => eprintln!("bridge: the viewer stopped taking data: {e:#}"),
            Err(_) => eprintln!("bridge: the viewer thread failed"),
        }
    }
    let run = run?;
    if let Some(path) = &a.rrd {
        // After the run: a failure here is reported, and never hides how the run ended.
        match write_rrd(path, &name, &spec.config, &run.recording) {
            Ok(()) => eprintln!("bridge: rerun recording {}", path.display()),
            Err(e) => eprintln!("bridge: the rerun recording {} could not be written: {e:#}", path.display()),
        }
    }
    report(&run, a.out.as_deref());
    match run.ending {
        Ending::Completed => Ok(()),
        Ending::Safety(why) => Err(crate::exit::SafetyStop(why).into()),
    }
}

/// A live viewer on its own thread (normal priority), fed the recording's new rows.
fn live_viewer(
    d: &Destination,
    name: &str,
    config: &Config,
    rx: std::sync::mpsc::Receiver<(Vec<String>, Vec<Vec<f64>>)>,
) -> Result<std::thread::JoinHandle<Result<()>>> {
    let color = ecowalker_viewer::style::run_color(&config.name, 0);
    let stride = ecowalker_viewer::series::stride_for(1000.0, ecowalker_viewer::series::DEFAULT_RATE_HZ);
    let mut live = LiveRun::start(d, name, color, stride)?;
    Ok(std::thread::spawn(move || -> Result<()> {
        let mut all = ecowalker_model::Recording::default();
        for (names, columns) in rx {
            if all.names.is_empty() {
                all = ecowalker_model::Recording::with_columns(names);
            }
            for (c, new) in all.columns.iter_mut().zip(columns) {
                c.extend(new);
            }
            live.push(&all)?;
        }
        live.finish_series(None)?;
        Ok(())
    }))
}

/// The loop's statistics, and the recording's and statistics' files.
fn report(run: &bridge::BridgeRun, out: Option<&std::path::Path>) {
    let s = &run.stats;
    eprintln!(
        "bridge: {} cycles; period median {:.0} us (jitter p99 {:.0} us, max {:.0} us); own loop median {:.1} us, p99 {:.1} us, max {:.1} us; {} deadline misses; {} sensor packets lost, {} commands lost (board), {} packets with a wrong session",
        s.cycles,
        s.period.median_us,
        s.jitter.p99_us,
        s.jitter.max_us,
        s.compute.median_us,
        s.compute.p99_us,
        s.compute.max_us,
        s.deadline_misses,
        s.sensor_packets_lost,
        s.commands_lost_reported,
        s.wrong_session_packets
    );
    if s.ring_overflow_rows > 0 {
        eprintln!("bridge: the recorder fell behind and dropped {} rows", s.ring_overflow_rows);
    }
    if let Some(path) = out {
        if let Some(e) = &s.recording_error {
            eprintln!("bridge: the recording {} holds only the first {} rows: {e}", path.display(), s.rows_in_file);
        }
        let stats = path.with_extension("stats.json");
        // The statistics say how the run ended; failing to write them (the disk that ended the run
        // is full) never hides that ending.
        match write_json(&stats, &run.stats) {
            Ok(()) => eprintln!("bridge: recording {}, statistics {}", path.display(), stats.display()),
            Err(e) => eprintln!("bridge: recording {}; the statistics could not be written: {e:#}", path.display()),
        }
    }
}

/// The run's `.rrd`: its time series and, when the sensors give a gait, its figures.
fn write_rrd(
    path: &std::path::Path,
    name: &str,
    config: &Config,
    recording: &ecowalker_model::Recording,
) -> Result<()> {
    let color = ecowalker_viewer::style::run_color(&config.name, 0);
    let stride = ecowalker_viewer::series::stride_for(1000.0, ecowalker_viewer::series::DEFAULT_RATE_HZ);
    let mut live = LiveRun::start(&Destination::Save(path.to_path_buf()), name, color, stride)?;
    live.push(recording)?;
    // With the ankle and boom sensors the recording has a gait to draw; without, only series.
    let model = ecowalker_model::Model::from_config(config);
    let transient = ecowalker_model::analysis::default_transient_s(config.protocol.transient_s, recording);
    let analysis = ecowalker_model::analysis::analyze(recording, &model, transient);
    if let Err(e) = &analysis {
        eprintln!("bridge: no gait figures in {}: {e}", path.display());
    }
    live.finish_series(analysis.as_ref().ok())?;
    Ok(())
}

fn parse_faults(list: &[String]) -> Result<Faults> {
    let mut f = Faults::default();
    for item in list {
        let (key, value) = item.split_once('=').unwrap_or((item.as_str(), ""));
        let num =
            || -> Result<f64> { value.parse().map_err(|_| crate::bad_input!("--fault {item}: expected a number")) };
        match key {
            "stop-sending" => f.stop_sending_at_s = Some(num()?),
            "wrong-session" => f.wrong_session_at_s = Some(num()?),
            "wrong-version" => f.wrong_version = true,
            "driver-error" => f.driver_error_at_s = Some(num()?),
            "joint-past-limit" => f.joint_past_limit_at_s = Some(num()?),
            "drop" => f.drop_fraction = num()?,
            _ => {
                return Err(crate::bad_input!(
                    "unknown --fault {item} (stop-sending=S, wrong-session=S, wrong-version, driver-error=S, joint-past-limit=S, drop=F)"
                ));
            }
        }
    }
    Ok(f)
}

fn run_virtual(a: VirtualArgs) -> Result<()> {
    let config = a.config.load()?;
    let robot = load_robot(&a.robot, &config)?;
    let faults = parse_faults(&a.faults)?;
    if a.lockstep && faults.drop_fraction > 0.0 {
        return Err(crate::bad_input!(
            "--lockstep waits for every command: --fault drop=F would stall the board on each lost one"
        ));
    }
    let pacing = if a.lockstep { Pacing::LockStep } else { Pacing::RealTime };
    let link = open_link(&a.iface)?;
    eprintln!("virtual robot: {} on {}, waiting for the bridge", config.name, a.iface);
    let run = virtual_robot::run(&link, &config, &robot, a.duration, &faults, pacing)?;
    for line in &run.log {
        eprintln!("virtual robot: {line}");
    }
    if let Some(path) = &a.out {
        crate::report::write_recording(&run.recording, &config, path)?;
    }
    Ok(())
}
