//! The bridge: the controller FMU drives the robot through the master board. Handshake (init, ack,
//! session, version), enable the drivers, wait until the motors report ready, calibrate, then at the
//! board's 1 kHz: sensor packet → joint angles → controller FMU → currents (clamped) → command packet
//! (current mode: on-board gains zero, saturation set) → one row into the recorder's ring. A safety
//! that latches on a joint outside its limits, a joint too fast, a driver error, no sensor packet for
//! `sensor_timeout_s`, a non-finite FMU output, a failed FMU call, link or recording, a burst of missed
//! deadlines or a stop signal. The loop returns its ending instead of an error, so that every way out
//! after the first enable passes through the safe mode (zero current, on-board damping) for
//! `safe_hold_s`, then the disable, and says why.
use std::path::PathBuf;
use std::time::{Duration, Instant};

use ecowalker_fmu_host::{Slave, configure};
use ecowalker_model::conventions::MOTORS;
use ecowalker_model::physics::actuation;
use ecowalker_model::recording::channels;
use ecowalker_model::{Config, Model, Recording};

use crate::link::Link;
use crate::protocol::{self, Command, Init, Payload, Sensor, mode, q, status};
use crate::recorder::{self, Recorder, Row};
use crate::robot::{Calibration, Robot, SensorMap};
use crate::stats::{Collector, LoopStats};
use crate::{realtime, signals};

/// Why the bridge could not run at all.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    #[error("{0}")]
    Io(#[from] std::io::Error),
    #[error("controller FMU: {0}")]
    Fmu(#[from] ecowalker_fmu_host::HostError),
    #[error("handshake: {0}")]
    Handshake(String),
    /// robot.json does not hold (the caller's input).
    #[error("robot description: {0}")]
    Robot(String),
    #[error("{0}")]
    Internal(String),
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
    /// The configuration: its controller section is set on the FMU key by key and read back.
    pub config: Config,
    pub robot: Robot,
    pub duration_s: f64,
    pub record: Option<PathBuf>,
    /// Further parameters set on the controller FMU after the configuration's (e.g. its fault
    /// injection for tests), each read back and checked.
    pub fmu_parameters: Vec<(String, f64)>,
}

/// The result of a run.
pub struct BridgeRun {
    pub ending: Ending,
    pub stats: LoopStats,
    /// Every recorded row (the columns of the CSV).
    pub recording: Recording,
}

/// The recording's columns: `simulate`'s names for what the bridge measures.
fn recording_columns(robot: &Robot) -> Vec<String> {
    let mut v = vec![channels::TIME.to_string()];
    v.extend(robot.sensors.iter().map(|s| s.name.column()));
    for &(side, joint) in &MOTORS {
        v.push(channels::angle(side, joint));
        v.push(channels::velocity(side, joint));
        v.push(channels::reference(side, joint));
        v.push(channels::current(side, joint));
        v.push(channels::current_command(side, joint));
        v.push(channels::power(side, joint));
    }
    v.push(channels::TOTAL_POWER.into());
    for side in ecowalker_model::conventions::Side::BOTH {
        v.push(channels::cpg_phase(side));
    }
    v.extend(
        [channels::BUS_VOLTAGE, channels::BUS_CURRENT, channels::BUS_POWER, channels::BUS_ENERGY].map(String::from),
    );
    v.push("safe_mode".into());
    v
}

/// One recorded row, in the order of [`recording_columns`].
struct RowValues<'a> {
    t: f64,
    sensed: &'a [f64],
    /// Per motor: angle, rate, reference, measured current, commanded current, electrical power.
    motors: [[f64; 6]; 4],
    total_power: f64,
    phases: [f64; 2],
    bus: [f64; 4],
    safe_mode: bool,
}

impl RowValues<'_> {
    fn write(&self, row: &mut Row) {
        row.clear();
        row.push(self.t);
        row.extend_from_slice(self.sensed);
        for m in self.motors {
            row.extend(m);
        }
        row.push(self.total_power);
        row.extend(self.phases);
        row.extend(self.bus);
        row.push(f64::from(u8::from(self.safe_mode)));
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

/// The link, the session and the command index: everything that sends a command.
struct Board<'a> {
    link: &'a Link,
    session: u16,
    index: u16,
}

impl Board<'_> {
    fn send(&mut self, make: impl FnOnce(u16, u16) -> Command) -> std::io::Result<()> {
        self.index = self.index.wrapping_add(1);
        self.link.send(&make(self.session, self.index).encode())
    }
}

/// Runs the bridge on `link`. `say` gets progress lines for the operator; `observe` gets the rows
/// recorded so far about every 100 ms and at the end, on the recorder's thread (normal priority,
/// never the loop's).
///
/// Once the drivers have been enabled, every way out (the duration done, a latched safety, a signal,
/// an FMU call, the link or the recording failing) passes through the safe mode and the disable
/// command; only errors before that (loading the FMU, the handshake) return `Err`.
pub fn run(
    link: &Link,
    spec: &BridgeSpec,
    say: &mut dyn FnMut(&str),
    observe: &mut (dyn FnMut(&Recording) + Send),
) -> Result<BridgeRun, BridgeError> {
    spec.robot.validate().map_err(BridgeError::Robot)?;
    signals::install();
    let robot = &spec.robot;
    let mut ctrl = Slave::load(&spec.fmu, "controller")?;
    let mut settings = configure::set_configuration(&mut ctrl, &spec.config, &["controller"])?;
    settings.set_named_reals(&mut ctrl, &spec.fmu_parameters)?;
    let angle_vrs: Vec<u32> = MOTORS.iter().map(|&(s, j)| ctrl.vr(&channels::angle(s, j))).collect::<Result<_, _>>()?;
    let out_names: Vec<String> = MOTORS
        .iter()
        .map(|&(s, j)| channels::current_command(s, j))
        .chain(MOTORS.iter().map(|&(s, j)| channels::reference(s, j)))
        .chain(ecowalker_model::conventions::Side::BOTH.iter().map(|&s| channels::cpg_phase(s)))
        .collect();
    let out_vrs: Vec<u32> = out_names.iter().map(|n| ctrl.vr(n)).collect::<Result<_, _>>()?;
    ctrl.initialize(0.0, None)?;
    settings.verify(&mut ctrl)?;
    // Every row the run can record, allocated now (growing memory mid-walk stalls a locked loop).
    let total_rows = (spec.duration_s * 1000.0).ceil() as usize + (robot.safe_hold_s * 1000.0).ceil() as usize + 1000;
    let columns = recording_columns(robot);
    // Two seconds of rows in flight: the writer drains it every few milliseconds.
    let (mut recorder, writer) = recorder::create(spec.record.as_deref(), &columns, 2000, total_rows)?;
    std::thread::scope(|scope| {
        // Spawned before the loop's thread turns real-time, so that it keeps the normal policy.
        let writer = scope.spawn(move || writer.run(Duration::from_millis(100), observe));
        // Held until the session ends: the CPUs stay awake as long as it lives.
        let rt = realtime::enter(80);
        match &rt.refused {
            None => say("real-time scheduling (SCHED_FIFO 80, memory locked, CPUs kept awake)"),
            Some(why) => say(&format!("warning: no real-time scheduling ({why}); the 1 ms deadline may be missed")),
        }
        let walked = walk(link, spec, &mut ctrl, &angle_vrs, &out_vrs, &mut recorder, say);
        recorder.close();
        let written = writer.join().map_err(|_| BridgeError::Internal("the recorder thread panicked".into()))?;
        let _ = ctrl.terminate();
        let (ending, mut stats) = walked?;
        stats.ring_overflow_rows = recorder.overflow_rows;
        stats.rows_in_file = written.rows_in_file;
        stats.recording_error = written.error.clone();
        stats.ending = match &ending {
            Ending::Completed => "completed".into(),
            Ending::Safety(why) => format!("safe stop: {why}"),
        };
        if recorder.overflow_rows > 0 {
            say(&format!("warning: the recorder fell behind: {} rows dropped", recorder.overflow_rows));
        }
        Ok(BridgeRun { ending, stats, recording: written.recording })
    })
}

/// The handshake, the enable, the control loop and the safe stop.
fn walk(
    link: &Link,
    spec: &BridgeSpec,
    ctrl: &mut Slave,
    angle_vrs: &[u32],
    out_vrs: &[u32],
    recorder: &mut Recorder,
    say: &mut dyn FnMut(&str),
) -> Result<(Ending, LoopStats), BridgeError> {
    let robot = &spec.robot;
    let model = Model::from_config(&spec.config);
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

    // From the first enable on, every way out goes through the safe mode and the disable.
    let mut board = Board { link, session, index: 0 };
    let period = 1e-3;
    let steps = (spec.duration_s / period).round() as u64;
    let mut collector = Collector::with_capacity(steps as usize);
    let mut row = Row::new();
    let mut last = Last {
        board_ms: 0,
        sensed: vec![0.0; robot.sensors.len()],
        angles: [0.0; 4],
        outs: [0.0; 10],
        bus: [f64::NAN; 4],
    };
    let ending = match enable(&mut board, robot, &mut buf, timeout) {
        Err(why) => Ending::Safety(why),
        Ok(first) => {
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
            let mut lp = Loop { robot: &robot, model: &model, ctrl, angle_vrs, out_vrs, recorder, row: &mut row };
            lp.run(&mut board, &mut buf, steps, &mut collector, &mut last, say)
        }
    };
    if let Ending::Safety(why) = &ending {
        say(&format!(
            "SAFETY: {why}; safe mode (zero current, damping {} A/krpm), then disable",
            robot.safe_damping_a_per_krpm
        ));
    }
    // The safe mode ends every run that did not complete: a completed run has nothing to hold.
    let mut send_failures = 0u64;
    let mut first_failure = None;
    let mut note = |r: std::io::Result<()>| {
        if let Err(e) = r {
            send_failures += 1;
            first_failure.get_or_insert_with(|| e.to_string());
        }
    };
    if matches!(ending, Ending::Safety(_)) {
        let until = Instant::now() + Duration::from_secs_f64(robot.safe_hold_s);
        while Instant::now() < until {
            note(board.send(|s, i| safe_command(robot, s, i)));
            last.board_ms += 1;
            RowValues {
                t: last.board_ms as f64 * 1e-3,
                sensed: &last.sensed,
                // Zero current: no motor power, the references as they were.
                motors: std::array::from_fn(|k| [last.angles[k], 0.0, last.outs[4 + k], 0.0, 0.0, 0.0]),
                total_power: model.motor.standby_power,
                phases: [last.outs[8], last.outs[9]],
                bus: last.bus,
                safe_mode: true,
            }
            .write(&mut row);
            recorder.push(&row);
            // A dead link answers at once: wait out the millisecond either way.
            let tick = Instant::now() + Duration::from_millis(1);
            let _ = link.recv(Duration::from_millis(1), &mut buf);
            std::thread::sleep(tick.saturating_duration_since(Instant::now()));
        }
    }
    // Disable: mode 0, no current.
    for _ in 0..3 {
        note(board.send(|s, i| current_command(robot, s, i, [0.0; 4], false)));
    }
    if let Some(e) = first_failure {
        say(&format!(
            "warning: {send_failures} safe-mode or disable commands could not be sent ({e}); the board's own \
             20 ms command timeout leaves the motors limp"
        ));
    }
    Ok((ending, collector.finish()))
}

/// Sends the enable command until every motor reports ready; the first sensor packet that says so.
fn enable(board: &mut Board, robot: &Robot, buf: &mut [u8], timeout: Duration) -> Result<Sensor, String> {
    let enable_started = Instant::now();
    board.send(|s, i| current_command(robot, s, i, [0.0; 4], true)).map_err(|e| e.to_string())?;
    loop {
        if enable_started.elapsed() > timeout {
            return Err(format!("the motors did not report ready within {:.1} s", timeout.as_secs_f64()));
        }
        if let Some(p) = board.link.recv(Duration::from_millis(5), buf).map_err(|e| e.to_string())?
            && let Ok(Payload::Sensor(s)) = Payload::decode(p)
            && s.session == board.session
        {
            board.send(|se, i| current_command(robot, se, i, [0.0; 4], true)).map_err(|e| e.to_string())?;
            if ready(robot, &s) {
                return Ok(*s);
            }
        }
    }
}

/// What the safe mode's rows repeat: the last measured state.
struct Last {
    board_ms: u64,
    sensed: Vec<f64>,
    angles: [f64; 4],
    outs: [f64; 10],
    /// The power board's bus voltage, current, power and energy (NaN without one).
    bus: [f64; 4],
}

/// The control loop's parts.
struct Loop<'a> {
    robot: &'a Robot,
    model: &'a Model,
    ctrl: &'a mut Slave,
    angle_vrs: &'a [u32],
    out_vrs: &'a [u32],
    recorder: &'a mut Recorder,
    row: &'a mut Row,
}

impl Loop<'_> {
    /// The 1 kHz loop until `steps` cycles ran or something ended it; how it ended. Nothing in it
    /// returns early: every failure becomes the ending, so that the caller's safe mode follows.
    fn run(
        &mut self,
        board: &mut Board,
        buf: &mut [u8],
        steps: u64,
        collector: &mut Collector,
        last: &mut Last,
        say: &mut dyn FnMut(&str),
    ) -> Ending {
        let robot = self.robot;
        let session = board.session;
        let period = 1e-3;
        let mut last_arrival: Option<Instant> = None;
        let mut last_sensor_index: Option<u16> = None;
        let mut last_packet_time = Instant::now();
        let mut misses_in_row = 0u32;
        let mut wrong_session_seen = None;
        let mut t = 0.0;
        let mut angles = [0.0; 4];
        let mut outs = [0.0; 10];
        let mut cycles = 0u64;
        // The board's millisecond of this packet; `last.board_ms` is the last recorded row's, so that
        // the safe mode's rows follow the walk's without a gap.
        let mut board_ms = last.board_ms;
        // A power board that reads no voltage is not there: its columns stay NaN.
        let mut power_board = robot.power_board;
        let mut power_board_checked = false;
        while cycles < steps {
            if signals::stop_requested() {
                return Ending::Safety("stopped by a signal (Ctrl-C / SIGINT or SIGTERM)".into());
            }
            if let Some(why) = self.recorder.failure() {
                return Ending::Safety(format!("the recording failed: {why}"));
            }
            let wait = Duration::from_secs_f64(robot.sensor_timeout_s).saturating_sub(last_packet_time.elapsed());
            let p = match board.link.recv(wait, buf) {
                Ok(p) => p,
                Err(e) => return Ending::Safety(format!("the link failed: {e}")),
            };
            let Some(p) = p else {
                if last_packet_time.elapsed() >= Duration::from_secs_f64(robot.sensor_timeout_s) {
                    let why = match wrong_session_seen {
                        Some(s) => format!("sensor packets carry session {s}, expected {session}"),
                        None => "no sensor packet".into(),
                    };
                    return Ending::Safety(format!("{why} for {:.0} ms", robot.sensor_timeout_s * 1e3));
                }
                continue;
            };
            let arrival = Instant::now();
            // Decoded in place (no allocation in the loop); anything else than a sensor packet is skipped.
            let Ok(s) = Sensor::decode(p) else { continue };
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
            if !power_board_checked {
                power_board_checked = true;
                if power_board && q::vbus_v(s.vbus) < 1.0 {
                    power_board = false;
                    say(&format!(
                        "warning: robot.json says power_board, but the board reads {:.2} V: no bus power recorded",
                        q::vbus_v(s.vbus)
                    ));
                }
            }
            collector.stats.commands_lost_reported = u64::from(s.packet_loss);
            let MotorReadings { turns, krpm, iq, error } = read_motors(robot, &s);
            if let Some((driver, code)) = error {
                return Ending::Safety(format!("driver {driver} reports error code {code} ({})", error_meaning(code)));
            }
            let mut rates = [0.0; 4];
            for (k, j) in robot.joints.iter().enumerate() {
                angles[k] = j.joint_angle(turns[k]);
                rates[k] = j.joint_rate(krpm[k]);
                if !(j.min_rad..=j.max_rad).contains(&angles[k]) {
                    return Ending::Safety(format!(
                        "{} at {:.1} deg, outside its limits [{:.1}, {:.1}] deg",
                        j.name,
                        angles[k].to_degrees(),
                        j.min_rad.to_degrees(),
                        j.max_rad.to_degrees()
                    ));
                } else if rates[k].abs() > robot.velocity_limit_radps {
                    return Ending::Safety(format!(
                        "{} at {:.1} rad/s, over its limit {} rad/s",
                        j.name, rates[k], robot.velocity_limit_radps
                    ));
                }
            }
            last.angles = angles;
            if power_board {
                let (v, i) = (q::vbus_v(s.vbus), q::bus_current_a(s.vshunt));
                last.bus = [v, i, v * i, q::energy_j(s.energy)];
            }
            for (k, sensor) in robot.sensors.iter().enumerate() {
                last.sensed[k] = sensor.value(sensor_turns(sensor, &s));
            }
            if let Err(e) = self.ctrl.set_reals(self.angle_vrs, &angles) {
                return Ending::Safety(e.to_string());
            }
            if let Err(e) = self.ctrl.get_reals(self.out_vrs, &mut outs) {
                return Ending::Safety(e.to_string());
            }
            let currents = [outs[0], outs[1], outs[2], outs[3]];
            if !outs.iter().all(|c| c.is_finite()) {
                return Ending::Safety(format!("the controller FMU gave non-finite outputs (currents {currents:?})"));
            }
            last.outs = outs;
            if let Err(e) = board.send(|se, i| current_command(robot, se, i, currents, true)) {
                return Ending::Safety(format!("the link failed: {e}"));
            }
            let compute = arrival.elapsed().as_secs_f64() * 1e6;
            collector.cycle(last_arrival.map(|a| (arrival - a).as_secs_f64() * 1e6), compute);
            last_arrival = Some(arrival);
            misses_in_row = if compute > 1000.0 { misses_in_row + 1 } else { 0 };
            // The row of this cycle, before the step that may fail: the recording has every cycle
            // whose command was sent.
            let motors: [[f64; 6]; 4] = std::array::from_fn(|k| {
                let i = robot.joints[k].joint_current(iq[k]);
                let p = actuation::electrical_power(&self.model.motor, i, rates[k]);
                [angles[k], rates[k], outs[4 + k], i, currents[k], p]
            });
            RowValues {
                t: board_ms as f64 * 1e-3,
                sensed: &last.sensed,
                motors,
                total_power: motors.iter().fold(self.model.motor.standby_power, |sum, m| sum + m[5]),
                phases: [outs[8], outs[9]],
                bus: last.bus,
                safe_mode: false,
            }
            .write(self.row);
            self.recorder.push(self.row);
            last.board_ms = board_ms;
            if let Err(e) = self.ctrl.do_step(t, period) {
                return Ending::Safety(e.to_string());
            }
            t += period;
            cycles += 1;
            if misses_in_row >= robot.deadline_miss_burst {
                return Ending::Safety(format!("{misses_in_row} deadlines missed in a row (loop over 1 ms)"));
            }
        }
        Ending::Completed
    }
}
