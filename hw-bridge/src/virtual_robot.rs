//! A virtual robot: the master board's side of protocol v4 over the plant model, so that the bridge
//! and the controller FMU can be run before they touch hardware. State machine as the board's
//! firmware (docs/hw-bridge.md, from the ODRI master-board firmware): waiting for init → SPI autodetect (50 ms) → sending acks every
//! millisecond → first valid command → active control at 1 kHz; a command with another session is
//! dropped; 20 ms without a command in active control (or 1000 ms without the first one) puts the
//! board in its error state: the drivers get "enable system" only and zero references, so the motors
//! go limp while the sensors keep streaming.
//!
//! Each millisecond: send the sensor packet of the state now, wait (up to 0.9 ms) for the command,
//! apply it as the drivers do (iq_ref + kp·Δpos + kd·Δvel, saturated at i_sat), step the plant 1 ms.
//! A bridge that answers within the millisecond therefore closes the same loop as `simulate`.
//!
//! Faults for the bridge's tests can be injected: stop sending, a wrong session or version, a driver
//! error, a joint past its limit, random packet loss (seeded).
//!
//! In lock-step (`Pacing::LockStep`) the board keeps no schedule: after each sensor packet it waits
//! for the command that answers it (up to `LOCKSTEP_COMMAND_TIMEOUT`), so the closed loop is the same
//! whatever the machine does to either process. A microcontroller does not do this; it is for
//! checking the bridge and the FMU on a machine that cannot keep 1 ms (a loaded or virtual one).

use std::time::{Duration, Instant};

use ecowalker_model::controller::ControllerOutput;
use ecowalker_model::physics::actuation;
use ecowalker_model::simulate::start_plant;
use ecowalker_model::{Config, Inputs, Recording};

use crate::link::Link;
use crate::protocol::{self, Ack, Command, DriverSensor, Payload, Sensor, mode, q, status};
use crate::robot::{Robot, SensorKind};

/// Faults to inject.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Faults {
    /// Stop sending anything after this time in active control, s.
    pub stop_sending_at_s: Option<f64>,
    /// From this time on, sensor packets carry a wrong session id, s.
    pub wrong_session_at_s: Option<f64>,
    /// Acknowledge with protocol version 3.
    pub wrong_version: bool,
    /// From this time on, driver 0 reports error code 3 (temperature), s.
    pub driver_error_at_s: Option<f64>,
    /// From this time on, the left knee reads 200 degrees (past any limit), s.
    pub joint_past_limit_at_s: Option<f64>,
    /// Share of packets lost in each direction (seeded, reproducible).
    pub drop_fraction: f64,
    pub seed: u64,
}

/// How the board's milliseconds follow each other.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Pacing {
    /// One tick per millisecond of the wall clock, as the firmware's timer; a command later than the
    /// tick's 0.9 ms window is used at the next tick, 20 ms without one is the error state.
    #[default]
    RealTime,
    /// Each tick waits for the command answering its sensor packet; no command within
    /// `LOCKSTEP_COMMAND_TIMEOUT` is the error state.
    LockStep,
}

/// In lock-step, how long a tick waits for its command before the board gives the PC up.
pub const LOCKSTEP_COMMAND_TIMEOUT: Duration = Duration::from_secs(1);

/// What the virtual robot did.
pub struct VirtualRun {
    /// The plant's own recording (ground truth, the columns of `simulate`; references and phases are
    /// the controller's business and stay 0).
    pub recording: Recording,
    pub log: Vec<String>,
}

/// The board's states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Board {
    WaitingForInit,
    SendingAck,
    Active,
    /// WIFI_ETH_ERROR: limp drivers, sensors streaming.
    Error,
}

/// A small reproducible generator for packet loss.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The firmware's count of lost commands: gaps in `command_index` only (a command that arrives
/// late is not lost; the one-slot mailbox simply holds it for the next tick).
#[derive(Default)]
struct LossCount {
    last_index: Option<u16>,
    /// The sensor packet's `packet_loss` (wraps as the firmware's u16 does).
    lost: u16,
}

impl LossCount {
    fn saw(&mut self, index: u16) {
        if let Some(prev) = self.last_index {
            let step = index.wrapping_sub(prev);
            // A step within half the index range forward; anything else (a repeat, a reordering)
            // loses nothing.
            if (1..0x8000).contains(&step) {
                self.lost = self.lost.wrapping_add(step - 1);
            }
        }
        self.last_index = Some(index);
    }
}

/// The commands of `session` that arrive until `deadline` (lost ones dropped by `drop`): the newest,
/// or with `first_only` the first (the answer to this millisecond's packet); whether the PC
/// disabled every driver (the session is over); and how many arrived.
fn receive(
    link: &Link,
    buf: &mut [u8],
    session: u16,
    deadline: Instant,
    first_only: bool,
    drop: &mut dyn FnMut() -> bool,
    loss: &mut LossCount,
) -> std::io::Result<(Option<Command>, bool, u64)> {
    let (mut newest, mut disabled, mut n) = (None, false, 0);
    while let Some(p) = link.recv(deadline.saturating_duration_since(Instant::now()), buf)? {
        if let Ok(Payload::Command(c)) = Payload::decode(p)
            && c.session == session
            && !drop()
        {
            disabled |= c.drivers.iter().all(|d| d.mode == 0);
            loss.saw(c.index);
            newest = Some(*c);
            n += 1;
            if first_only {
                break;
            }
        }
    }
    Ok((newest, disabled, n))
}

/// A command that asks every joint's motor for zero current with on-board damping only: the
/// bridge's safe mode.
fn is_safe(robot: &Robot, c: &Command) -> bool {
    robot.joints.iter().all(|j| {
        let d = &c.drivers[j.driver];
        let m = j.motor;
        d.mode & mode::ENABLE_SYSTEM != 0 && d.iq_ref[m] == 0 && d.kp[m] == 0 && d.kd[m] != 0
    })
}

fn sleep_until(t: Instant) {
    let now = Instant::now();
    if t > now {
        std::thread::sleep(t - now);
    }
}

/// Encoders without a reference: a fixed, arbitrary offset per motor that calibration must remove.
const ENCODER_OFFSET_TURNS: [f64; 4] = [0.37, -1.21, 2.05, 0.66];
/// The same for the encoder-only channels (ankles, boom).
const SENSOR_OFFSET_TURNS: [f64; 3] = [0.21, -0.43, 1.7];

/// Whether the board's loop goes on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Flow {
    Continue,
    Stop,
}

/// Runs the virtual robot on `link` for `duration_s` of active control (or until the board has been in
/// its error state for one second), with `config`'s plant and `robot`'s wiring, paced by `pacing`.
pub fn run(
    link: &Link,
    config: &Config,
    robot: &Robot,
    duration_s: f64,
    faults: &Faults,
    pacing: Pacing,
) -> std::io::Result<VirtualRun> {
    // The board is a microcontroller: give the stand-in its own real-time priority where allowed.
    let rt = crate::realtime::enter(70);
    let mut board = VirtualBoard::new(link, config, robot, duration_s, faults, pacing);
    if let Some(why) = &rt.refused {
        board.log.push(format!("no real-time scheduling ({why})"));
    }
    loop {
        let flow = match board.state {
            Board::WaitingForInit => board.wait_for_init()?,
            Board::SendingAck => board.send_ack()?,
            Board::Active | Board::Error => board.tick()?,
        };
        if flow == Flow::Stop {
            break;
        }
    }
    Ok(board.finish())
}

/// The board's firmware and the robot's body: the session state, the plant, and what is counted.
struct VirtualBoard<'a> {
    link: &'a Link,
    config: &'a Config,
    robot: &'a Robot,
    faults: &'a Faults,
    duration_s: f64,
    lockstep: bool,
    plant: ecowalker_model::Plant,
    /// The plant's own motor model (the bus feeds what it simulates).
    motor: ecowalker_model::physics::static_model::Motor,
    rng: Lcg,
    buf: Vec<u8>,
    state: Board,
    session: u16,
    command: Command,
    recording: Recording,
    sensor_index: u16,
    /// Ticks each joint's motor has been enabled in a row.
    enabled_ticks: [u32; 4],
    loss: LossCount,
    /// Commands that missed their millisecond's 0.9 ms window and were used at the next tick: the
    /// virtual robot's own statistic (the firmware does not count them).
    late_commands: u64,
    last_command: Instant,
    active_since: Option<Instant>,
    error_since: Option<Instant>,
    next_tick: Instant,
    t_active: f64,
    released: bool,
    safe_seen: bool,
    /// The power board's energy count (raw vbus x vshunt x s).
    energy_count: f64,
    /// How late a tick started against the 1 ms schedule at worst, and when: a stall of this process
    /// (the machine's, not the bridge's) shows here.
    worst_late: (Duration, f64),
    started: Instant,
    log: Vec<String>,
}

impl<'a> VirtualBoard<'a> {
    fn new(
        link: &'a Link,
        config: &'a Config,
        robot: &'a Robot,
        duration_s: f64,
        faults: &'a Faults,
        pacing: Pacing,
    ) -> Self {
        let plant = start_plant(config);
        let motor = plant.model.motor.clone();
        let mut recording = Recording::simulated();
        // Allocated now: growing it mid-walk (page faults in locked memory) would stall the 1 kHz loop.
        recording.reserve((duration_s * 1000.0).ceil() as usize + 16);
        VirtualBoard {
            link,
            config,
            robot,
            faults,
            duration_s,
            lockstep: pacing == Pacing::LockStep,
            plant,
            motor,
            rng: Lcg(faults.seed ^ 0x5eed),
            buf: vec![0u8; 2048],
            state: Board::WaitingForInit,
            session: 0,
            command: Command::default(),
            recording,
            sensor_index: 0,
            enabled_ticks: [0; 4],
            loss: LossCount::default(),
            late_commands: 0,
            last_command: Instant::now(),
            active_since: None,
            error_since: None,
            next_tick: Instant::now(),
            t_active: 0.0,
            released: false,
            safe_seen: false,
            energy_count: 0.0,
            worst_late: (Duration::ZERO, 0.0),
            started: Instant::now(),
            log: Vec::new(),
        }
    }

    /// Whether the next packet is lost (seeded).
    fn drop_next(&mut self) -> bool {
        self.rng.next() < self.faults.drop_fraction
    }

    /// The commands of the session until `deadline` ([`receive`]), with the seeded losses.
    fn receive(&mut self, deadline: Instant, first_only: bool) -> std::io::Result<(Option<Command>, bool, u64)> {
        let (rng, fraction) = (&mut self.rng, self.faults.drop_fraction);
        receive(
            self.link,
            &mut self.buf,
            self.session,
            deadline,
            first_only,
            &mut || rng.next() < fraction,
            &mut self.loss,
        )
    }

    /// Before a session: answers an init (with the protocol's version, or a wrong one when asked).
    fn wait_for_init(&mut self) -> std::io::Result<Flow> {
        if self.started.elapsed() > Duration::from_secs_f64(self.duration_s) {
            self.log.push(format!("no session within {} s: giving up", self.duration_s));
            return Ok(Flow::Stop);
        }
        let spi_connected = self.robot.drivers_mask();
        let Some(p) = self.link.recv(Duration::from_millis(100), &mut self.buf)? else { return Ok(Flow::Continue) };
        if let Ok(Payload::Init(init)) = Payload::decode(p) {
            let version = if self.faults.wrong_version { 3 } else { protocol::PROTOCOL_VERSION };
            if init.version != protocol::PROTOCOL_VERSION || self.faults.wrong_version {
                let init_version = init.version;
                self.link.send(&Ack { version, session: init.session, spi_connected }.encode())?;
                self.log.push(format!("init with version {init_version}: answered with version {version}"));
                return Ok(Flow::Continue);
            }
            self.session = init.session;
            self.log.push(format!("init, session {}", self.session));
            std::thread::sleep(Duration::from_millis(50)); // SPI autodetect
            self.state = Board::SendingAck;
            self.last_command = Instant::now();
        }
        Ok(Flow::Continue)
    }

    /// Acknowledges the session every millisecond until its first command (or 1 s: error state).
    fn send_ack(&mut self) -> std::io::Result<Flow> {
        let ack = Ack {
            version: protocol::PROTOCOL_VERSION,
            session: self.session,
            spi_connected: self.robot.drivers_mask(),
        };
        self.link.send(&ack.encode())?;
        if let Some(p) = self.link.recv(Duration::from_millis(1), &mut self.buf)?
            && let Ok(Payload::Command(c)) = Payload::decode(p)
            && c.session == self.session
        {
            self.command = *c;
            self.state = Board::Active;
            self.active_since = Some(Instant::now());
            self.last_command = Instant::now();
            self.next_tick = Instant::now();
            self.log.push("first command: active control".into());
        } else if self.last_command.elapsed() > Duration::from_millis(1000) {
            self.state = Board::Error;
            self.error_since = Some(Instant::now());
            self.log.push("no first command within 1000 ms: error state".into());
        }
        Ok(Flow::Continue)
    }

    /// One millisecond of the board: receive what came late, sense and drive, send the sensor
    /// packet, record, wait for this millisecond's command, watch the session, step the body.
    fn tick(&mut self) -> std::io::Result<Flow> {
        let tick = self.next_tick;
        self.next_tick += Duration::from_millis(1);
        let late = Instant::now().saturating_duration_since(tick);
        if late > self.worst_late.0 {
            self.worst_late = (late, self.t_active);
        }
        let stopped = self.faults.stop_sending_at_s.is_some_and(|s| self.t_active >= s);
        // Late answers to the previous packet are applied now, never queued behind. In lock-step
        // there are none: each command is taken as the answer to its packet, in order (draining here
        // would make the last tick depend on when the disable arrives).
        if !stopped && !self.lockstep && self.take_commands(Instant::now(), false)? == Flow::Stop {
            return Ok(Flow::Stop);
        }
        let out = self.plant.outputs();
        let (sensor, mut currents) = self.sense_and_drive(&out);
        if !stopped && !self.drop_next() {
            self.link.send(&sensor.encode())?;
        }
        self.sensor_index = self.sensor_index.wrapping_add(1);
        if self.state == Board::Active {
            self.recording.push_sample(&out, &ControllerOutput::default());
        }
        // The command for this millisecond (in lock-step: for as long as the PC takes).
        let deadline = if self.lockstep && self.state == Board::Active {
            Instant::now() + LOCKSTEP_COMMAND_TIMEOUT
        } else {
            tick + Duration::from_micros(900)
        };
        if !stopped && self.take_commands(deadline, true)? == Flow::Stop {
            return Ok(Flow::Stop);
        }
        self.watch();
        // Limp in the error state: the drivers get zero references.
        if self.state == Board::Error {
            currents = [0.0; 4];
        }
        if self.step_body(currents) == Flow::Stop {
            return Ok(Flow::Stop);
        }
        if self.active_since.is_some() && self.t_active >= self.duration_s - 1e-9 {
            return Ok(Flow::Stop);
        }
        if self.error_since.is_some_and(|e| e.elapsed() > Duration::from_secs(1)) {
            return Ok(Flow::Stop);
        }
        if self.lockstep && self.state == Board::Active && !stopped {
            // No schedule: the next tick starts now (its lateness means nothing).
            self.next_tick = Instant::now();
        } else {
            sleep_until(self.next_tick);
        }
        Ok(Flow::Continue)
    }

    /// Receives the session's commands until `deadline` and keeps the newest (or the first); a
    /// command that disables every driver ends the session.
    fn take_commands(&mut self, deadline: Instant, first_only: bool) -> std::io::Result<Flow> {
        let (newest, disabled, n) = self.receive(deadline, first_only)?;
        if !first_only {
            self.late_commands += n;
        }
        if disabled && self.state == Board::Active {
            self.log.push(format!("drivers disabled by the PC at t = {:.3} s: session over", self.t_active));
            return Ok(Flow::Stop);
        }
        if let Some(c) = newest {
            self.command = c;
            self.last_command = Instant::now();
        }
        Ok(Flow::Continue)
    }

    /// The drivers' current loops on the command and the body's state, and the sensor packet of
    /// that state: encoders, currents, status, the power board and the encoder-only channels.
    fn sense_and_drive(&mut self, out: &ecowalker_model::Outputs) -> (Sensor, [f64; 4]) {
        let mut sensor = Sensor {
            session: self.session,
            index: self.sensor_index,
            packet_loss: self.loss.lost,
            last_command_index: self.command.index,
            ..Default::default()
        };
        if self.faults.wrong_session_at_s.is_some_and(|s| self.t_active >= s) {
            sensor.session = self.session.wrapping_add(1).max(1);
        }
        let joint_rates = [out.rates[0][0], out.rates[0][1], out.rates[1][0], out.rates[1][1]];
        let currents = self.drive_joints(out, &joint_rates, &mut sensor);
        // The power board: the bus feeds the four motors' electrical power and the standby; its
        // energy count sums the raw readings over the board's milliseconds.
        let power = self.motor.standby_power
            + currents
                .iter()
                .zip(&joint_rates)
                .map(|(&i, &w)| actuation::electrical_power(&self.motor, i, w))
                .sum::<f64>();
        let bus_v = self.config.motor.bus_voltage_v;
        sensor.vbus = q::vbus(bus_v);
        sensor.vshunt = q::vshunt(power / bus_v);
        self.energy_count += f64::from(sensor.vbus) * f64::from(sensor.vshunt) * 1e-3;
        sensor.energy = self.energy_count as f32;
        // The encoder-only channels (ankles, boom): read whether or not a motor is enabled.
        for (k, sm) in self.robot.sensors.iter().enumerate() {
            let (value, rate) = match sm.name {
                SensorKind::LeftAnkle => (out.angles[0][2], out.rates[0][2]),
                SensorKind::RightAnkle => (out.angles[1][2], out.rates[1][2]),
                SensorKind::BoomX => (out.trunk_pos[0], out.trunk_vel[0]),
            };
            let ds = &mut sensor.drivers[sm.driver];
            ds.position[sm.motor] = q::position(sm.turns(value) + SENSOR_OFFSET_TURNS[k % SENSOR_OFFSET_TURNS.len()]);
            ds.velocity[sm.motor] = q::velocity(sm.krpm(rate));
        }
        (sensor, currents)
    }

    /// Each joint's driver: its current loop (reference plus on-board PD, saturated) on the
    /// encoder's reading, and its part of the sensor packet. Returns the joints' currents.
    fn drive_joints(
        &mut self,
        out: &ecowalker_model::Outputs,
        joint_rates: &[f64; 4],
        sensor: &mut Sensor,
    ) -> [f64; 4] {
        let joint_angles = [out.angles[0][0], out.angles[0][1], out.angles[1][0], out.angles[1][1]];
        let mut currents = [0.0; 4];
        for (k, j) in self.robot.joints.iter().enumerate() {
            let d = &self.command.drivers[j.driver];
            let m = j.motor;
            let system = self.state == Board::Active && d.mode & mode::ENABLE_SYSTEM != 0;
            let motor = system && d.mode & [mode::ENABLE_MOTOR1, mode::ENABLE_MOTOR2][m] != 0;
            self.enabled_ticks[k] = if motor { self.enabled_ticks[k] + 1 } else { 0 };
            let mut angle = joint_angles[k];
            if k == 1 && self.faults.joint_past_limit_at_s.is_some_and(|s| self.t_active >= s) {
                angle = 200f64.to_radians();
            }
            let turns = j.motor_turns(angle) + ENCODER_OFFSET_TURNS[k];
            let krpm = j.motor_krpm(joint_rates[k]);
            let mut i = 0.0;
            if motor {
                i = q::current_a(d.iq_ref[m])
                    + q::kp_a_per_turn(d.kp[m]) * (q::position_turns(d.pos_ref[m]) - turns)
                    + q::kd_a_per_krpm(d.kd[m]) * (q::velocity_krpm(d.vel_ref[m]) - krpm);
                let sat = q::i_sat_a(d.i_sat[m]);
                if sat > 0.0 {
                    i = i.clamp(-sat, sat);
                }
            }
            currents[k] = j.joint_current(i);
            let ds: &mut DriverSensor = &mut sensor.drivers[j.driver];
            if system {
                ds.status |= status::SYSTEM_ENABLED;
            }
            if motor {
                ds.status |= [status::MOTOR1_ENABLED, status::MOTOR2_ENABLED][m];
                if self.enabled_ticks[k] > 5 {
                    ds.status |= [status::MOTOR1_READY, status::MOTOR2_READY][m];
                }
            }
            if j.driver == 0 && self.faults.driver_error_at_s.is_some_and(|s| self.t_active >= s) {
                ds.status |= 3;
            }
            ds.position[m] = q::position(turns);
            ds.velocity[m] = q::velocity(krpm);
            ds.iq[m] = q::current(i);
            ds.timestamp = self.sensor_index;
        }
        currents
    }

    /// The session's watch: the safe mode noted once, and the command watchdog's error state.
    fn watch(&mut self) {
        if !self.safe_seen && self.state == Board::Active && is_safe(self.robot, &self.command) {
            self.safe_seen = true;
            self.log
                .push(format!("safe mode commanded (zero current, on-board damping) at t = {:.3} s", self.t_active));
        }
        let watchdog = if self.lockstep { LOCKSTEP_COMMAND_TIMEOUT } else { Duration::from_millis(20) };
        if self.state == Board::Active && self.last_command.elapsed() >= watchdog {
            self.state = Board::Error;
            self.error_since = Some(Instant::now());
            self.log.push(format!(
                "no command for {} ms at t = {:.3} s: error state, motors limp",
                watchdog.as_millis(),
                self.t_active
            ));
        }
    }

    /// One millisecond of the body under `currents`. Held in the start pose (as an operator holds the
    /// robot for the zero-pose calibration) until every motor reports ready; released, the plant runs
    /// from its start state.
    fn step_body(&mut self, currents: [f64; 4]) -> Flow {
        if !self.released && self.enabled_ticks.iter().all(|&n| n > 5) {
            self.released = true;
            self.log.push(format!("motors ready at t = {:.3} s: robot released from its start pose", self.t_active));
        }
        if self.released {
            self.plant.set_inputs(Inputs { currents, belt_speed: self.config.protocol.belt_speed_mps });
            if let Err(e) = self.plant.step(1e-3) {
                self.log.push(format!("plant diverged: {e}"));
                return Flow::Stop;
            }
        }
        // The plant's clock is the board's, held time included.
        self.plant.set_time(self.t_active + 1e-3);
        self.t_active += 1e-3;
        Flow::Continue
    }

    /// The run's recording and log, with the pacing's statistics.
    fn finish(mut self) -> VirtualRun {
        if self.active_since.is_some() && self.lockstep {
            self.log.push("lock-step: every tick waited for its command".into());
        } else if self.active_since.is_some() {
            let (late, at) = self.worst_late;
            self.log.push(format!("worst tick start {:.1} ms late, at t = {at:.3} s", late.as_secs_f64() * 1e3));
            self.log.push(format!(
                "{} commands arrived after their millisecond (used at the next tick); {} lost by their index",
                self.late_commands, self.loss.lost
            ));
        }
        VirtualRun { recording: self.recording, log: self.log }
    }
}

#[cfg(test)]
mod tests {
    use super::LossCount;

    /// Only gaps in the command index are losses: every index seen, however late, loses nothing.
    #[test]
    fn lost_commands_are_gaps_in_the_index() {
        let mut l = LossCount::default();
        for i in 0..1000u16 {
            l.saw(i);
        }
        assert_eq!(l.lost, 0);
        l.saw(1003); // 1000, 1001, 1002 never came
        assert_eq!(l.lost, 3);
        l.saw(1003); // a repeat
        l.saw(1001); // a reordered straggler
        assert_eq!(l.lost, 3);
        let mut w = LossCount { last_index: Some(u16::MAX), lost: 0 };
        w.saw(1); // wraps: 0 is missing
        assert_eq!(w.lost, 1);
    }
}
