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
        v.push(channels::kp_factor(side, joint));
        v.push(channels::kd_factor(side, joint));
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

/// How many of the controller FMU's outputs the bridge reads: the four current commands, the four
/// references, the two phases, and each motor's kp and kd factors.
const OUTPUTS: usize = 18;

/// Motor `k`'s gain-schedule factors (kp, kd) among the controller FMU's outputs.
fn gain_factors(outs: &[f64; OUTPUTS], k: usize) -> [f64; 2] {
    [outs[10 + 2 * k], outs[11 + 2 * k]]
}

/// One recorded row, in the order of [`recording_columns`].
struct RowValues<'a> {
    t: f64,
    sensed: &'a [f64],
    /// Per motor: angle, rate, reference, measured current, commanded current, electrical power,
    /// the gain schedule's kp and kd factors.
    motors: [[f64; 8]; 4],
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
        .chain(MOTORS.iter().flat_map(|&(s, j)| [channels::kp_factor(s, j), channels::kd_factor(s, j)]))
        .collect();
    debug_assert_eq!(out_names.len(), OUTPUTS);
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
    let session = session_now();
    let mut buf = vec![0u8; 2048];
    let timeout = Duration::from_secs_f64(robot.startup_timeout_s);
    say(&format!("handshake on {} (session {session})", link.iface));
    handshake(link, robot, session, &mut buf, timeout)?;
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
        outs: [0.0; OUTPUTS],
        bus: [f64::NAN; 4],
    };
    let ending = match enable(&mut board, robot, &mut buf, timeout) {
        Err(why) => Ending::Safety(why),
        Ok(first) => {
            let robot = calibrated(robot, &first, say);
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
    safe_stop(&mut board, robot, &model, &ending, &mut last, &mut buf, recorder, &mut row, say);
    Ok((ending, collector.finish()))
}

/// Sends the init until the board acknowledges this session with the protocol's version and the
/// drivers robot.json needs.
fn handshake(link: &Link, robot: &Robot, session: u16, buf: &mut [u8], timeout: Duration) -> Result<(), BridgeError> {
    let started = Instant::now();
    loop {
        if started.elapsed() > timeout {
            return Err(BridgeError::Handshake(format!(
                "no ack from the master board within {:.1} s",
                robot.startup_timeout_s
            )));
        }
        link.send(&Init { version: protocol::PROTOCOL_VERSION, session }.encode())?;
        let until = Instant::now() + Duration::from_millis(20);
        while let Some(p) = link.recv(until.saturating_duration_since(Instant::now()), buf)? {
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
                return Ok(());
            }
        }
    }
}

/// The robot as the walk reads it: in zero-pose mode, its encoders calibrated in the start pose of
/// the first ready packet.
fn calibrated(robot: &Robot, first: &Sensor, say: &mut dyn FnMut(&str)) -> Robot {
    let mut robot = robot.clone();
    if robot.calibration == Calibration::ZeroPose {
        let turns = read_motors(&robot, first).turns;
        for (j, &t) in robot.joints.iter_mut().zip(&turns) {
            j.calibrate(t);
        }
        for sensor in robot.sensors.iter_mut() {
            sensor.calibrate(sensor_turns(sensor, first));
        }
        say("motors ready; calibrated in the start pose (zero-pose mode)");
    }
    robot
}

/// The way out of every walk: after a safety ending, the safe mode (zero current, on-board
/// damping) for `safe_hold_s`, recorded; then the disable, whatever the ending.
// The walk's parts it stops, each borrowed where the walk owns it.
#[allow(clippy::too_many_arguments)]
fn safe_stop(
    board: &mut Board,
    robot: &Robot,
    model: &Model,
    ending: &Ending,
    last: &mut Last,
    buf: &mut [u8],
    recorder: &mut Recorder,
    row: &mut Row,
    say: &mut dyn FnMut(&str),
) {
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
                motors: std::array::from_fn(|k| {
                    let [kp, kd] = gain_factors(&last.outs, k);
                    [last.angles[k], 0.0, last.outs[4 + k], 0.0, 0.0, 0.0, kp, kd]
                }),
                total_power: model.motor.standby_power,
                phases: [last.outs[8], last.outs[9]],
                bus: last.bus,
                safe_mode: true,
            }
            .write(row);
            recorder.push(row);
            // A dead link answers at once: wait out the millisecond either way.
            let tick = Instant::now() + Duration::from_millis(1);
            let _ = board.link.recv(Duration::from_millis(1), buf);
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
    outs: [f64; OUTPUTS],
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

/// What the loop carries from one cycle to the next.
struct LoopState {
    last_arrival: Option<Instant>,
    last_sensor_index: Option<u16>,
    last_packet_time: Instant,
    misses_in_row: u32,
    wrong_session_seen: Option<u16>,
    /// The controller FMU's time, s.
    t: f64,
    cycles: u64,
    /// The board's millisecond of this packet.
    board_ms: u64,
    /// A power board that reads no voltage is not there: its columns stay NaN.
    power_board: bool,
    power_board_checked: bool,
}

/// One sensor packet read as the joints' state.
struct Readings {
    angles: [f64; 4],
    rates: [f64; 4],
    /// The drivers' measured currents, motor side, A.
    iq: [f64; 4],
}

impl Loop<'_> {
    /// The 1 kHz loop until `steps` cycles ran or something ended it; how it ended. Each cycle:
    /// receive a sensor packet, read it (with the safety checks), let the controller FMU decide,
    /// send the command, record the row, step the FMU. Every failure becomes the ending, so that
    /// the caller's safe mode follows.
    fn run(
        &mut self,
        board: &mut Board,
        buf: &mut [u8],
        steps: u64,
        collector: &mut Collector,
        last: &mut Last,
        say: &mut dyn FnMut(&str),
    ) -> Ending {
        let mut st = LoopState {
            last_arrival: None,
            last_sensor_index: None,
            last_packet_time: Instant::now(),
            misses_in_row: 0,
            wrong_session_seen: None,
            t: 0.0,
            cycles: 0,
            // `last.board_ms` is the last recorded row's, so that the safe mode's rows follow the
            // walk's without a gap.
            board_ms: last.board_ms,
            power_board: self.robot.power_board,
            power_board_checked: false,
        };
        while st.cycles < steps {
            if let Err(ending) = self.cycle(board, buf, &mut st, collector, last, say) {
                return ending;
            }
        }
        Ending::Completed
    }

    /// One cycle; a packet that is not this session's sensor packet is skipped.
    fn cycle(
        &mut self,
        board: &mut Board,
        buf: &mut [u8],
        st: &mut LoopState,
        collector: &mut Collector,
        last: &mut Last,
        say: &mut dyn FnMut(&str),
    ) -> Result<(), Ending> {
        let Some((s, arrival)) = self.receive(board, buf, st, collector)? else { return Ok(()) };
        self.check_power_board(&s, st, say);
        collector.stats.commands_lost_reported = u64::from(s.packet_loss);
        let r = self.read(&s, st, last)?;
        let (currents, outs) = self.decide(&r.angles)?;
        last.outs = outs;
        board
            .send(|se, i| current_command(self.robot, se, i, currents, true))
            .map_err(|e| Ending::Safety(format!("the link failed: {e}")))?;
        let compute = arrival.elapsed().as_secs_f64() * 1e6;
        collector.cycle(st.last_arrival.map(|a| (arrival - a).as_secs_f64() * 1e6), compute);
        st.last_arrival = Some(arrival);
        st.misses_in_row = if compute > 1000.0 { st.misses_in_row + 1 } else { 0 };
        // The row of this cycle, before the step that may fail: the recording has every cycle
        // whose command was sent.
        self.record(&r, &currents, &outs, st.board_ms, last);
        let period = 1e-3;
        self.ctrl.do_step(st.t, period).map_err(|e| Ending::Safety(e.to_string()))?;
        st.t += period;
        st.cycles += 1;
        if st.misses_in_row >= self.robot.deadline_miss_burst {
            return Err(Ending::Safety(format!("{} deadlines missed in a row (loop over 1 ms)", st.misses_in_row)));
        }
        Ok(())
    }

    /// The next sensor packet of this session and when it arrived (None: nothing to act on yet),
    /// with the stop requests, the recorder's failure and the sensor timeout checked.
    fn receive(
        &mut self,
        board: &mut Board,
        buf: &mut [u8],
        st: &mut LoopState,
        collector: &mut Collector,
    ) -> Result<Option<(Sensor, Instant)>, Ending> {
        let robot = self.robot;
        if signals::stop_requested() {
            return Err(Ending::Safety("stopped by a signal (Ctrl-C / SIGINT or SIGTERM)".into()));
        }
        if let Some(why) = self.recorder.failure() {
            return Err(Ending::Safety(format!("the recording failed: {why}")));
        }
        let timeout = Duration::from_secs_f64(robot.sensor_timeout_s);
        let wait = timeout.saturating_sub(st.last_packet_time.elapsed());
        let p = board.link.recv(wait, buf).map_err(|e| Ending::Safety(format!("the link failed: {e}")))?;
        let Some(p) = p else {
            if st.last_packet_time.elapsed() >= timeout {
                let why = match st.wrong_session_seen {
                    Some(s) => format!("sensor packets carry session {s}, expected {}", board.session),
                    None => "no sensor packet".into(),
                };
                return Err(Ending::Safety(format!("{why} for {:.0} ms", robot.sensor_timeout_s * 1e3)));
            }
            return Ok(None);
        };
        let arrival = Instant::now();
        // Anything else than a sensor packet is skipped.
        let Ok(s) = Sensor::decode(p) else { return Ok(None) };
        if s.session != board.session {
            collector.stats.wrong_session_packets += 1;
            st.wrong_session_seen = Some(s.session);
            return Ok(None);
        }
        st.last_packet_time = arrival;
        match st.last_sensor_index {
            Some(prev) => {
                collector.stats.sensor_packets_lost += u64::from(s.index.wrapping_sub(prev).saturating_sub(1));
                // The board counts its milliseconds: the recording's time base, whatever was lost or late.
                st.board_ms += u64::from(s.index.wrapping_sub(prev));
            }
            // The board's count since its session became active (unwrapped from here on).
            None => st.board_ms = u64::from(s.index),
        }
        st.last_sensor_index = Some(s.index);
        Ok(Some((s, arrival)))
    }

    /// On the first packet: a power board that robot.json declares but that reads no voltage is
    /// taken as absent, with a warning.
    fn check_power_board(&self, s: &Sensor, st: &mut LoopState, say: &mut dyn FnMut(&str)) {
        if st.power_board_checked {
            return;
        }
        st.power_board_checked = true;
        if st.power_board && q::vbus_v(s.vbus) < 1.0 {
            st.power_board = false;
            say(&format!(
                "warning: robot.json says power_board, but the board reads {:.2} V: no bus power recorded",
                q::vbus_v(s.vbus)
            ));
        }
    }

    /// The joints' angles and rates, the drivers' errors and the joints' limits checked; the
    /// encoder-only channels and the bus kept in `last`.
    fn read(&self, s: &Sensor, st: &LoopState, last: &mut Last) -> Result<Readings, Ending> {
        let robot = self.robot;
        let MotorReadings { turns, krpm, iq, error } = read_motors(robot, s);
        if let Some((driver, code)) = error {
            return Err(Ending::Safety(format!("driver {driver} reports error code {code} ({})", error_meaning(code))));
        }
        let (mut angles, mut rates) = ([0.0; 4], [0.0; 4]);
        for (k, j) in robot.joints.iter().enumerate() {
            angles[k] = j.joint_angle(turns[k]);
            rates[k] = j.joint_rate(krpm[k]);
            if !(j.min_rad..=j.max_rad).contains(&angles[k]) {
                return Err(Ending::Safety(format!(
                    "{} at {:.1} deg, outside its limits [{:.1}, {:.1}] deg",
                    j.name,
                    angles[k].to_degrees(),
                    j.min_rad.to_degrees(),
                    j.max_rad.to_degrees()
                )));
            } else if rates[k].abs() > robot.velocity_limit_radps {
                return Err(Ending::Safety(format!(
                    "{} at {:.1} rad/s, over its limit {} rad/s",
                    j.name, rates[k], robot.velocity_limit_radps
                )));
            }
        }
        last.angles = angles;
        if st.power_board {
            let (v, i) = (q::vbus_v(s.vbus), q::bus_current_a(s.vshunt));
            last.bus = [v, i, v * i, q::energy_j(s.energy)];
        }
        for (k, sensor) in robot.sensors.iter().enumerate() {
            last.sensed[k] = sensor.value(sensor_turns(sensor, s));
        }
        Ok(Readings { angles, rates, iq })
    }

    /// The controller FMU's currents for `angles`, and all its outputs (currents, references,
    /// phases); non-finite outputs end the walk.
    fn decide(&mut self, angles: &[f64; 4]) -> Result<([f64; 4], [f64; OUTPUTS]), Ending> {
        let mut outs = [0.0; OUTPUTS];
        self.ctrl.set_reals(self.angle_vrs, angles).map_err(|e| Ending::Safety(e.to_string()))?;
        self.ctrl.get_reals(self.out_vrs, &mut outs).map_err(|e| Ending::Safety(e.to_string()))?;
        let currents = [outs[0], outs[1], outs[2], outs[3]];
        if !outs.iter().all(|c| c.is_finite()) {
            return Err(Ending::Safety(format!("the controller FMU gave non-finite outputs (currents {currents:?})")));
        }
        Ok((currents, outs))
    }

    /// The recording's row of this cycle.
    fn record(&mut self, r: &Readings, currents: &[f64; 4], outs: &[f64; OUTPUTS], board_ms: u64, last: &mut Last) {
        let motors: [[f64; 8]; 4] = std::array::from_fn(|k| {
            let i = self.robot.joints[k].joint_current(r.iq[k]);
            let p = actuation::electrical_power(&self.model.motor, i, r.rates[k]);
            let [kp, kd] = gain_factors(outs, k);
            [r.angles[k], r.rates[k], outs[4 + k], i, currents[k], p, kp, kd]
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
    }
}
