//! The bridge: the controller FMU drives the robot through the master board. Handshake (init, ack,
//! session, version), enable the drivers, wait until the motors report ready, calibrate, then at the
//! board's 1 kHz: sensor packet → joint angles → controller FMU → currents (clamped) → command packet
//! (current mode: on-board gains zero, saturation set). A safety that latches on a joint outside its
//! limits, a joint too fast, a driver error, no sensor packet for `sensor_timeout_s`, a non-finite FMU
//! output, a burst of missed deadlines or a stop signal: it switches to the safe mode (zero current,
//! on-board damping) for `safe_hold_s`, then disables the drivers, and says why.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use ecowalker_fmu_host::Slave;
use ecowalker_model::conventions::MOTORS;
use ecowalker_model::recording::channels;
use ecowalker_model::{Config, Model, Recording, actuation};

use crate::link::Link;
use crate::protocol::{self, Command, Init, Payload, Sensor, mode, q, status};
use crate::robot::{Calibration, Robot, SensorMap};
use crate::signals;
use crate::stats::{Collector, LoopStats};

/// Why the bridge could not run at all.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    #[error("{0}")]
    Io(#[from] std::io::Error),
    #[error("controller FMU: {0}")]
    Fmu(#[from] ecowalker_fmu_host::HostError),
    #[error("handshake: {0}")]
    Handshake(String),
    #[error("{0}")]
    Robot(String),
}

/// How the run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Ending {
    /// The whole duration ran.
    Completed,
    /// The safety latched; the reason.
    Safety(String),
}

/// What the bridge is asked to do.
pub struct BridgeSpec {
    pub fmu: PathBuf,
    /// Paper configuration index for the controller FMU (1 = gas-sol, 2 = sol, 3 = gas).
    pub configuration: i32,
    pub config: Config,
    pub robot: Robot,
    pub duration_s: f64,
    pub record: Option<PathBuf>,
}

/// The result of a run.
pub struct BridgeRun {
    pub ending: Ending,
    pub stats: LoopStats,
    /// Every recorded row (the columns of the CSV).
    pub recording: Recording,
}

/// Streams the recording: a CSV with `simulate`'s column names for what the bridge measures,
/// flushed every 10 rows (a crash or Ctrl-C loses at most 10 ms).
struct Recorder {
    file: Option<std::io::BufWriter<std::fs::File>>,
    rows: u64,
    /// The same rows in memory, for the live view.
    memory: Recording,
}

fn recording_columns(robot: &Robot) -> Vec<String> {
    let mut v = vec![channels::TIME.to_string()];
    v.extend(robot.sensors.iter().map(|s| s.name.column()));
    for &(side, joint) in &MOTORS {
        v.push(channels::angle(side, joint));
        v.push(channels::velocity(side, joint));
        v.push(channels::reference(side, joint));
        v.push(channels::current(side, joint));
        v.push(format!("{}_{}_current_command_a", side.name(), joint.name()));
        v.push(channels::power(side, joint));
    }
    v.push(channels::TOTAL_POWER.into());
    for side in ecowalker_model::conventions::Side::BOTH {
        v.push(channels::cpg_phase(side));
    }
    v.push("safe_mode".into());
    v
}

impl Recorder {
    fn create(path: Option<&Path>, robot: &Robot) -> std::io::Result<Recorder> {
        let file = match path {
            Some(p) => {
                let mut f = std::io::BufWriter::new(std::fs::File::create(p)?);
                writeln!(f, "{}", recording_columns(robot).join(","))?;
                f.flush()?;
                Some(f)
            }
            None => None,
        };
        Ok(Recorder { file, rows: 0, memory: Recording::with_columns(recording_columns(robot)) })
    }
    fn row(&mut self, values: &[f64]) -> std::io::Result<()> {
        for (c, &v) in self.memory.columns.iter_mut().zip(values) {
            c.push(v);
        }
        self.rows += 1;
        if let Some(f) = self.file.as_mut() {
            // Straight into the buffered file: no strings built per value in the 1 kHz loop.
            for (k, v) in values.iter().enumerate() {
                if k > 0 {
                    f.write_all(b",")?;
                }
                write!(f, "{v}")?;
            }
            f.write_all(b"\n")?;
            if self.rows.is_multiple_of(10) {
                f.flush()?;
            }
        }
        Ok(())
    }
    fn finish(&mut self) -> std::io::Result<()> {
        match self.file.as_mut() {
            Some(f) => f.flush(),
            None => Ok(()),
        }
    }
}

fn session_now() -> u16 {
    let ms = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_millis()).unwrap_or(1);
    ((ms & 0xFFFF) as u16).max(1)
}

fn error_meaning(code: u16) -> &'static str {
    match code {
        1 => "encoder 1",
        2 => "SPI receive timeout",
        3 => "temperature",
        4 => "position conversion",
        5 => "position rollover",
        6 => "encoder 2",
        0xF => "no valid SPI",
        _ => "other",
    }
}

/// The command that asks for `currents` (joint side, motor order), on-board gains zero.
fn current_command(robot: &Robot, session: u16, index: u16, currents: [f64; 4], enable: bool) -> Command {
    let mut c = Command { session, index, ..Default::default() };
    for (k, j) in robot.joints.iter().enumerate() {
        let d = &mut c.drivers[j.driver];
        if enable {
            d.mode |= mode::ENABLE_SYSTEM
                | [mode::ENABLE_MOTOR1, mode::ENABLE_MOTOR2][j.motor]
                | robot.driver_timeout_ms as u16;
        }
        let i = currents[k].clamp(-robot.current_limit_a, robot.current_limit_a);
        d.iq_ref[j.motor] = q::current(j.motor_current(i));
        d.i_sat[j.motor] = q::i_sat(robot.current_limit_a);
    }
    c
}

/// The safe command: zero current, on-board damping only.
fn safe_command(robot: &Robot, session: u16, index: u16) -> Command {
    let mut c = current_command(robot, session, index, [0.0; 4], true);
    for j in &robot.joints {
        c.drivers[j.driver].kd[j.motor] = q::kd(robot.safe_damping_a_per_krpm);
    }
    c
}

/// What the sensor packet says of the four joints' motors.
struct MotorReadings {
    turns: [f64; 4],
    krpm: [f64; 4],
    iq: [f64; 4],
    /// The first driver reporting an error, and its code.
    error: Option<(usize, u16)>,
}

/// Motor positions (turns), rates (krpm) and currents of the four joints, and the driver errors.
fn read_motors(robot: &Robot, s: &Sensor) -> MotorReadings {
    let mut turns = [0.0; 4];
    let mut krpm = [0.0; 4];
    let mut iq = [0.0; 4];
    let mut error = None;
    for (k, j) in robot.joints.iter().enumerate() {
        let d = &s.drivers[j.driver];
        turns[k] = q::position_turns(d.position[j.motor]);
        krpm[k] = q::velocity_krpm(d.velocity[j.motor]);
        iq[k] = q::current_a(d.iq[j.motor]);
        if d.error_code() != 0 && error.is_none() {
            error = Some((j.driver, d.error_code()));
        }
    }
    MotorReadings { turns, krpm, iq, error }
}

/// The position of an encoder-only channel, turns.
fn sensor_turns(sensor: &SensorMap, s: &Sensor) -> f64 {
    q::position_turns(s.drivers[sensor.driver].position[sensor.motor])
}

fn ready(robot: &Robot, s: &Sensor) -> bool {
    robot.joints.iter().all(|j| {
        let st = s.drivers[j.driver].status;
        let bits =
            [status::MOTOR1_ENABLED | status::MOTOR1_READY, status::MOTOR2_ENABLED | status::MOTOR2_READY][j.motor];
        st & bits == bits && st & status::SYSTEM_ENABLED != 0
    })
}

/// Runs the bridge on `link`. `say` gets progress lines for the operator; `observe` gets the rows
/// recorded so far about every 100 ms and at the end (a live view, outside the command's deadline).
pub fn run(
    link: &Link,
    spec: &BridgeSpec,
    say: &mut dyn FnMut(&str),
    observe: &mut dyn FnMut(&Recording),
) -> Result<BridgeRun, BridgeError> {
    spec.robot.validate().map_err(BridgeError::Robot)?;
    signals::install();
    match signals::realtime(80) {
        None => say("real-time scheduling (SCHED_FIFO 80, memory locked)"),
        Some(why) => say(&format!("warning: no real-time scheduling ({why}); the 1 ms deadline may be missed")),
    }
    let robot = &spec.robot;
    let model = Model::from_config(&spec.config);
    let mut ctrl = Slave::load(&spec.fmu, "controller")?;
    ctrl.set_integer("configuration", spec.configuration)?;
    let angle_vrs: Vec<u32> = MOTORS.iter().map(|&(s, j)| ctrl.vr(&channels::angle(s, j))).collect::<Result<_, _>>()?;
    let out_names: Vec<String> = MOTORS
        .iter()
        .map(|&(s, j)| format!("{}_{}_current_command_a", s.name(), j.name()))
        .chain(MOTORS.iter().map(|&(s, j)| channels::reference(s, j)))
        .chain(ecowalker_model::conventions::Side::BOTH.iter().map(|&s| channels::cpg_phase(s)))
        .collect();
    let out_vrs: Vec<u32> = out_names.iter().map(|n| ctrl.vr(n)).collect::<Result<_, _>>()?;
    ctrl.initialize(0.0, None)?;
    let mut recorder = Recorder::create(spec.record.as_deref(), robot)?;
    // Everything the loop keeps is allocated now: growing a vector mid-walk (page faults in locked
    // memory) stalls the loop for tens of milliseconds.
    let capacity = (spec.duration_s * 1000.0).ceil() as usize + (robot.safe_hold_s * 1000.0).ceil() as usize + 16;
    recorder.memory.reserve(capacity);

    // Handshake.
    let session = session_now();
    let mut buf = vec![0u8; 2048];
    let started = Instant::now();
    let timeout = Duration::from_secs_f64(robot.startup_timeout_s);
    say(&format!("handshake on {} (session {session})", link.iface));
    'handshake: loop {
        if started.elapsed() > timeout {
            return Err(BridgeError::Handshake(format!(
                "no ack from the master board within {:.1} s",
                robot.startup_timeout_s
            )));
        }
        link.send(&Init { version: protocol::PROTOCOL_VERSION, session }.encode())?;
        let until = Instant::now() + Duration::from_millis(20);
        while let Some(p) = link.recv(until.saturating_duration_since(Instant::now()), &mut buf)? {
            if let Ok(Payload::Ack(ack)) = Payload::decode(p) {
                if ack.session != session {
                    continue;
                }
                if ack.version != protocol::PROTOCOL_VERSION {
                    return Err(BridgeError::Handshake(format!(
                        "the master board speaks protocol v{}, this bridge v{}",
                        ack.version,
                        protocol::PROTOCOL_VERSION
                    )));
                }
                let needed = robot.drivers_mask();
                if ack.spi_connected & needed != needed {
                    return Err(BridgeError::Handshake(format!(
                        "drivers not connected: board reports SPI mask {:#08b}, robot.json needs {needed:#08b}",
                        ack.spi_connected
                    )));
                }
                break 'handshake;
            }
        }
    }
    say("ack: protocol v4, drivers connected; enabling the drivers");

    // Enable and wait until the motors report ready.
    let mut index: u16 = 0;
    let mut first: Option<Sensor> = None;
    let enable_started = Instant::now();
    link.send(&current_command(robot, session, index, [0.0; 4], true).encode())?;
    while first.is_none() {
        if enable_started.elapsed() > timeout {
            return Err(BridgeError::Handshake("the motors did not report ready in time".into()));
        }
        if let Some(p) = link.recv(Duration::from_millis(5), &mut buf)?
            && let Ok(Payload::Sensor(s)) = Payload::decode(p)
            && s.session == session
        {
            index = index.wrapping_add(1);
            link.send(&current_command(robot, session, index, [0.0; 4], true).encode())?;
            if ready(robot, &s) {
                first = Some(*s);
            }
        }
    }
    let first = first.expect("loop ends when ready");
    let mut robot = robot.clone();
    if robot.calibration == Calibration::ZeroPose {
        let turns = read_motors(&robot, &first).turns;
        for (j, &t) in robot.joints.iter_mut().zip(&turns) {
            j.calibrate(t);
        }
        for sensor in robot.sensors.iter_mut() {
            sensor.calibrate(sensor_turns(sensor, &first));
        }
        say("motors ready; calibrated in the start pose (zero-pose mode)");
    }
    let robot = &robot;

    // The control loop.
    let period = 1e-3;
    let steps = (spec.duration_s / period).round() as u64;
    let mut collector = Collector::with_capacity(steps as usize);
    let mut last_arrival: Option<Instant> = None;
    let mut last_sensor_index: Option<u16> = None;
    // The board's milliseconds since its session became active: its sensor index, unwrapped.
    let mut board_ms: u64 = 0;
    let mut last_packet_time = Instant::now();
    let mut misses_in_row = 0u32;
    let mut wrong_session_seen = None;
    let mut ending = Ending::Completed;
    let mut t = 0.0;
    let (mut angles, mut outs) = ([0.0; 4], vec![0.0; out_vrs.len()]);
    let mut sensed = vec![0.0; robot.sensors.len()];
    // One recorded row, reused every cycle.
    let mut row: Vec<f64> = Vec::with_capacity(recording_columns(robot).len());
    let mut cycles = 0u64;
    while cycles < steps {
        if signals::stop_requested() {
            ending = Ending::Safety("stopped by a signal (Ctrl-C / SIGINT or SIGTERM)".into());
            break;
        }
        let wait = Duration::from_secs_f64(robot.sensor_timeout_s).saturating_sub(last_packet_time.elapsed());
        let Some(p) = link.recv(wait, &mut buf)? else {
            if last_packet_time.elapsed() >= Duration::from_secs_f64(robot.sensor_timeout_s) {
                let why = match wrong_session_seen {
                    Some(s) => format!("sensor packets carry session {s}, expected {session}"),
                    None => "no sensor packet".into(),
                };
                ending = Ending::Safety(format!("{why} for {:.0} ms", robot.sensor_timeout_s * 1e3));
                break;
            }
            continue;
        };
        let arrival = Instant::now();
        let Ok(Payload::Sensor(s)) = Payload::decode(p) else { continue };
        if s.session != session {
            collector.stats.wrong_session_packets += 1;
            wrong_session_seen = Some(s.session);
            continue;
        }
        last_packet_time = arrival;
        match last_sensor_index {
            Some(prev) => {
                collector.stats.sensor_packets_lost += u64::from(s.index.wrapping_sub(prev).saturating_sub(1));
                // The board counts its milliseconds: the recording's time base, whatever was lost or late.
                board_ms += u64::from(s.index.wrapping_sub(prev));
            }
            // The board's count since its session became active (unwrapped from here on).
            None => board_ms = u64::from(s.index),
        }
        last_sensor_index = Some(s.index);
        collector.stats.commands_lost_reported = u64::from(s.packet_loss);
        let MotorReadings { turns, krpm, iq, error } = read_motors(robot, &s);
        if let Some((driver, code)) = error {
            ending = Ending::Safety(format!("driver {driver} reports error code {code} ({})", error_meaning(code)));
            break;
        }
        let mut rates = [0.0; 4];
        let mut bad = None;
        for (k, j) in robot.joints.iter().enumerate() {
            angles[k] = j.joint_angle(turns[k]);
            rates[k] = j.joint_rate(krpm[k]);
            if !(j.min_rad..=j.max_rad).contains(&angles[k]) {
                bad = Some(format!(
                    "{} at {:.1} deg, outside its limits [{:.1}, {:.1}] deg",
                    j.name,
                    angles[k].to_degrees(),
                    j.min_rad.to_degrees(),
                    j.max_rad.to_degrees()
                ));
            } else if rates[k].abs() > robot.velocity_limit_radps {
                bad = Some(format!(
                    "{} at {:.1} rad/s, over its limit {} rad/s",
                    j.name, rates[k], robot.velocity_limit_radps
                ));
            }
        }
        if let Some(why) = bad {
            ending = Ending::Safety(why);
            break;
        }
        for (k, sensor) in robot.sensors.iter().enumerate() {
            sensed[k] = sensor.value(sensor_turns(sensor, &s));
        }
        ctrl.set_reals(&angle_vrs, &angles)?;
        ctrl.get_reals(&out_vrs, &mut outs)?;
        let currents = [outs[0], outs[1], outs[2], outs[3]];
        if !currents.iter().all(|c| c.is_finite()) {
            ending = Ending::Safety(format!("the controller FMU gave non-finite currents {currents:?}"));
            break;
        }
        index = index.wrapping_add(1);
        link.send(&current_command(robot, session, index, currents, true).encode())?;
        let compute = arrival.elapsed().as_secs_f64() * 1e6;
        collector.cycle(last_arrival.map(|a| (arrival - a).as_secs_f64() * 1e6), compute);
        last_arrival = Some(arrival);
        misses_in_row = if compute > 1000.0 { misses_in_row + 1 } else { 0 };
        ctrl.do_step(t, period)?;
        {
            row.clear();
            row.push(board_ms as f64 * 1e-3);
            row.extend_from_slice(&sensed);
            let mut total = model.motor.standby_power;
            for k in 0..4 {
                let i = robot.joints[k].joint_current(iq[k]);
                let p = actuation::electrical_power(&model.motor, i, rates[k]);
                total += p;
                row.extend([angles[k], rates[k], outs[4 + k], i, currents[k], p]);
            }
            row.extend([total, outs[8], outs[9], 0.0]);
            recorder.row(&row)?;
        }
        if cycles % 100 == 99 {
            observe(&recorder.memory);
        }
        t += period;
        cycles += 1;
        if misses_in_row >= robot.deadline_miss_burst {
            ending = Ending::Safety(format!("{misses_in_row} deadlines missed in a row (loop over 1 ms)"));
            break;
        }
    }

    if let Ending::Safety(why) = &ending {
        say(&format!(
            "SAFETY: {why}; safe mode (zero current, damping {} A/krpm), then disable",
            robot.safe_damping_a_per_krpm
        ));
        let until = Instant::now() + Duration::from_secs_f64(robot.safe_hold_s);
        while Instant::now() < until {
            index = index.wrapping_add(1);
            link.send(&safe_command(robot, session, index).encode())?;
            board_ms += 1;
            row.clear();
            row.push(board_ms as f64 * 1e-3);
            row.extend_from_slice(&sensed);
            for k in 0..4 {
                row.extend([angles[k], 0.0, outs[4 + k], 0.0, 0.0, 0.0]);
            }
            row.extend([model.motor.standby_power, outs[8], outs[9], 1.0]);
            recorder.row(&row)?;
            let _ = link.recv(Duration::from_millis(1), &mut buf)?;
        }
    }
    // Disable: mode 0, no current.
    for _ in 0..3 {
        index = index.wrapping_add(1);
        link.send(&current_command(robot, session, index, [0.0; 4], false).encode())?;
    }
    recorder.finish()?;
    observe(&recorder.memory);
    let _ = ctrl.terminate();
    Ok(BridgeRun { ending, stats: collector.finish(), recording: recorder.memory })
}
