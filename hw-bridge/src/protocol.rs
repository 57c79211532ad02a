//! The ODRI master board's protocol v4 payloads (docs/hw-bridge.md, from the ODRI master-board SDK): init, ack, command and sensor
//! packets with their exact layouts (little-endian, packed), and the fixed-point scalings, which
//! clamp at their limits instead of wrapping. Decoding never panics: a payload of the wrong length is
//! an error.

/// Protocol version this side speaks.
pub const PROTOCOL_VERSION: u16 = 4;
/// Drivers (each with two motors) in a packet.
pub const DRIVERS: usize = 6;
pub const INIT_SIZE: usize = 4;
pub const ACK_SIZE: usize = 5;
pub const DRIVER_CMD_SIZE: usize = 28;
pub const DRIVER_SENSOR_SIZE: usize = 28;
pub const COMMAND_SIZE: usize = 172;
pub const SENSOR_SIZE: usize = 208;

/// Why a payload could not be decoded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DecodeError {
    #[error("{what} payload must be {expected} bytes, got {got}")]
    Length { what: &'static str, expected: usize, got: usize },
}

/// Fixed-point scalings of the motor-side quantities (value = physical × 2^q), clamped.
pub mod q {
    fn to_fixed(x: f64, q: i32, min: f64, max: f64) -> f64 {
        let v = (x * 2f64.powi(q)).round();
        if v.is_nan() { 0.0 } else { v.clamp(min, max) }
    }
    /// Position, motor turns, Q24 in an i32.
    pub fn position(turns: f64) -> i32 {
        to_fixed(turns, 24, i32::MIN as f64, i32::MAX as f64) as i32
    }
    pub fn position_turns(raw: i32) -> f64 {
        raw as f64 / 2f64.powi(24)
    }
    /// Velocity, motor krpm, Q11 in an i16.
    pub fn velocity(krpm: f64) -> i16 {
        to_fixed(krpm, 11, i16::MIN as f64, i16::MAX as f64) as i16
    }
    pub fn velocity_krpm(raw: i16) -> f64 {
        raw as f64 / 2f64.powi(11)
    }
    /// Current, A, Q10 in an i16.
    pub fn current(a: f64) -> i16 {
        to_fixed(a, 10, i16::MIN as f64, i16::MAX as f64) as i16
    }
    pub fn current_a(raw: i16) -> f64 {
        raw as f64 / 2f64.powi(10)
    }
    /// Position gain, A/turn, Q11 in an i16 (the SDK packs it signed).
    pub fn kp(a_per_turn: f64) -> i16 {
        to_fixed(a_per_turn, 11, 0.0, i16::MAX as f64) as i16
    }
    pub fn kp_a_per_turn(raw: i16) -> f64 {
        raw as f64 / 2f64.powi(11)
    }
    /// Velocity gain, A/krpm, Q10 in an i16.
    pub fn kd(a_per_krpm: f64) -> i16 {
        to_fixed(a_per_krpm, 10, 0.0, i16::MAX as f64) as i16
    }
    pub fn kd_a_per_krpm(raw: i16) -> f64 {
        raw as f64 / 2f64.powi(10)
    }
    /// Current saturation, A, Q3 in an i8 (0 = none).
    pub fn i_sat(a: f64) -> i8 {
        to_fixed(a, 3, 0.0, i8::MAX as f64) as i8
    }
    pub fn i_sat_a(raw: i8) -> f64 {
        raw as f64 / 8.0
    }

    /// The power board's bus voltage: 3.125 mV per bit, unsigned.
    pub const VBUS_V_PER_LSB: f64 = 3.125e-3;
    /// Its bus current: the shunt voltage at 5 uV per bit across 4 mOhm, so 1.25 mA per bit, signed.
    pub const VSHUNT_A_PER_LSB: f64 = 5e-6 / 4e-3;
    pub fn vbus(v: f64) -> u16 {
        to_fixed(v / VBUS_V_PER_LSB, 0, 0.0, u16::MAX as f64) as u16
    }
    pub fn vbus_v(raw: u16) -> f64 {
        raw as f64 * VBUS_V_PER_LSB
    }
    pub fn vshunt(a: f64) -> i16 {
        to_fixed(a / VSHUNT_A_PER_LSB, 0, i16::MIN as f64, i16::MAX as f64) as i16
    }
    pub fn bus_current_a(raw: i16) -> f64 {
        raw as f64 * VSHUNT_A_PER_LSB
    }
    /// The energy count: the power board's running sum of `vbus x vshunt` (raw) times the elapsed
    /// seconds, a float; the SDK multiplies it by both bit sizes to get joules.
    pub fn energy(j: f64) -> f32 {
        (j / (VBUS_V_PER_LSB * VSHUNT_A_PER_LSB)) as f32
    }
    pub fn energy_j(raw: f32) -> f64 {
        raw as f64 * VBUS_V_PER_LSB * VSHUNT_A_PER_LSB
    }
}

/// Driver command mode bits.
pub mod mode {
    pub const ENABLE_SYSTEM: u16 = 1 << 15;
    pub const ENABLE_MOTOR1: u16 = 1 << 14;
    pub const ENABLE_MOTOR2: u16 = 1 << 13;
    pub const ENABLE_ROLLOVER_ERROR: u16 = 1 << 12;
    pub const ENABLE_INDEX1_OFFSET: u16 = 1 << 11;
    pub const ENABLE_INDEX2_OFFSET: u16 = 1 << 10;
    pub const TIMEOUT_MASK: u16 = 0xFF;
}

/// Driver status bits.
pub mod status {
    pub const SYSTEM_ENABLED: u16 = 1 << 15;
    pub const MOTOR1_ENABLED: u16 = 1 << 14;
    pub const MOTOR1_READY: u16 = 1 << 13;
    pub const MOTOR2_ENABLED: u16 = 1 << 12;
    pub const MOTOR2_READY: u16 = 1 << 11;
    pub const INDEX1_DETECTED: u16 = 1 << 10;
    pub const INDEX2_DETECTED: u16 = 1 << 9;
    pub const ERROR_MASK: u16 = 0x0F;
}

fn u16_at(b: &[u8], o: usize) -> u16 {
    u16::from_le_bytes([b[o], b[o + 1]])
}
fn i16_at(b: &[u8], o: usize) -> i16 {
    i16::from_le_bytes([b[o], b[o + 1]])
}
fn i32_at(b: &[u8], o: usize) -> i32 {
    i32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]])
}
fn check(what: &'static str, b: &[u8], expected: usize) -> Result<(), DecodeError> {
    if b.len() == expected { Ok(()) } else { Err(DecodeError::Length { what, expected, got: b.len() }) }
}

/// PC → master board: start a session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Init {
    pub version: u16,
    pub session: u16,
}

impl Init {
    pub fn encode(&self) -> [u8; INIT_SIZE] {
        let mut b = [0; INIT_SIZE];
        b[0..2].copy_from_slice(&self.version.to_le_bytes());
        b[2..4].copy_from_slice(&self.session.to_le_bytes());
        b
    }
    pub fn decode(b: &[u8]) -> Result<Self, DecodeError> {
        check("init", b, INIT_SIZE)?;
        Ok(Init { version: u16_at(b, 0), session: u16_at(b, 2) })
    }
}

/// Master board → PC: session accepted (or the board's own version on a mismatch).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ack {
    pub version: u16,
    pub session: u16,
    /// Bit i set: driver i answers on SPI.
    pub spi_connected: u8,
}

impl Ack {
    pub fn encode(&self) -> [u8; ACK_SIZE] {
        let mut b = [0; ACK_SIZE];
        b[0..2].copy_from_slice(&self.version.to_le_bytes());
        b[2..4].copy_from_slice(&self.session.to_le_bytes());
        b[4] = self.spi_connected;
        b
    }
    pub fn decode(b: &[u8]) -> Result<Self, DecodeError> {
        check("ack", b, ACK_SIZE)?;
        Ok(Ack { version: u16_at(b, 0), session: u16_at(b, 2), spi_connected: b[4] })
    }
}

/// One driver's command (raw fixed-point fields).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct DriverCommand {
    pub mode: u16,
    pub pos_ref: [i32; 2],
    pub vel_ref: [i16; 2],
    pub iq_ref: [i16; 2],
    pub kp: [i16; 2],
    pub kd: [i16; 2],
    pub i_sat: [i8; 2],
}

/// PC → master board, every millisecond.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Command {
    pub session: u16,
    pub drivers: [DriverCommand; DRIVERS],
    pub index: u16,
}

impl Command {
    pub fn encode(&self) -> [u8; COMMAND_SIZE] {
        let mut b = [0; COMMAND_SIZE];
        b[0..2].copy_from_slice(&self.session.to_le_bytes());
        for (i, d) in self.drivers.iter().enumerate() {
            let o = 2 + i * DRIVER_CMD_SIZE;
            b[o..o + 2].copy_from_slice(&d.mode.to_le_bytes());
            for m in 0..2 {
                b[o + 2 + 4 * m..o + 6 + 4 * m].copy_from_slice(&d.pos_ref[m].to_le_bytes());
                b[o + 10 + 2 * m..o + 12 + 2 * m].copy_from_slice(&d.vel_ref[m].to_le_bytes());
                b[o + 14 + 2 * m..o + 16 + 2 * m].copy_from_slice(&d.iq_ref[m].to_le_bytes());
                b[o + 18 + 2 * m..o + 20 + 2 * m].copy_from_slice(&d.kp[m].to_le_bytes());
                b[o + 22 + 2 * m..o + 24 + 2 * m].copy_from_slice(&d.kd[m].to_le_bytes());
                b[o + 26 + m] = d.i_sat[m] as u8;
            }
        }
        b[170..172].copy_from_slice(&self.index.to_le_bytes());
        b
    }

    pub fn decode(b: &[u8]) -> Result<Self, DecodeError> {
        check("command", b, COMMAND_SIZE)?;
        let mut c = Command { session: u16_at(b, 0), index: u16_at(b, 170), ..Default::default() };
        for (i, d) in c.drivers.iter_mut().enumerate() {
            let o = 2 + i * DRIVER_CMD_SIZE;
            d.mode = u16_at(b, o);
            for m in 0..2 {
                d.pos_ref[m] = i32_at(b, o + 2 + 4 * m);
                d.vel_ref[m] = i16_at(b, o + 10 + 2 * m);
                d.iq_ref[m] = i16_at(b, o + 14 + 2 * m);
                d.kp[m] = i16_at(b, o + 18 + 2 * m);
                d.kd[m] = i16_at(b, o + 22 + 2 * m);
                d.i_sat[m] = b[o + 26 + m] as i8;
            }
        }
        Ok(c)
    }
}

/// One driver's sensor data (raw fixed-point fields).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct DriverSensor {
    pub status: u16,
    pub timestamp: u16,
    pub position: [i32; 2],
    pub velocity: [i16; 2],
    pub iq: [i16; 2],
    pub coil_resistance: [u16; 2],
    pub adc: [u16; 2],
}

impl DriverSensor {
    pub fn error_code(&self) -> u16 {
        self.status & status::ERROR_MASK
    }
}

/// Master board → PC, every millisecond.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Sensor {
    pub session: u16,
    pub drivers: [DriverSensor; DRIVERS],
    pub imu: [i16; 12],
    pub vbus: u16,
    pub vshunt: i16,
    pub energy: f32,
    pub index: u16,
    /// Commands the board missed (it counts them).
    pub packet_loss: u16,
    pub last_command_index: u16,
}

impl Sensor {
    pub fn encode(&self) -> [u8; SENSOR_SIZE] {
        let mut b = [0; SENSOR_SIZE];
        b[0..2].copy_from_slice(&self.session.to_le_bytes());
        for (i, d) in self.drivers.iter().enumerate() {
            let o = 2 + i * DRIVER_SENSOR_SIZE;
            b[o..o + 2].copy_from_slice(&d.status.to_le_bytes());
            b[o + 2..o + 4].copy_from_slice(&d.timestamp.to_le_bytes());
            for m in 0..2 {
                b[o + 4 + 4 * m..o + 8 + 4 * m].copy_from_slice(&d.position[m].to_le_bytes());
                b[o + 12 + 2 * m..o + 14 + 2 * m].copy_from_slice(&d.velocity[m].to_le_bytes());
                b[o + 16 + 2 * m..o + 18 + 2 * m].copy_from_slice(&d.iq[m].to_le_bytes());
                b[o + 20 + 2 * m..o + 22 + 2 * m].copy_from_slice(&d.coil_resistance[m].to_le_bytes());
                b[o + 24 + 2 * m..o + 26 + 2 * m].copy_from_slice(&d.adc[m].to_le_bytes());
            }
        }
        for (k, v) in self.imu.iter().enumerate() {
            b[170 + 2 * k..172 + 2 * k].copy_from_slice(&v.to_le_bytes());
        }
        b[194..196].copy_from_slice(&self.vbus.to_le_bytes());
        b[196..198].copy_from_slice(&self.vshunt.to_le_bytes());
        b[198..202].copy_from_slice(&self.energy.to_le_bytes());
        b[202..204].copy_from_slice(&self.index.to_le_bytes());
        b[204..206].copy_from_slice(&self.packet_loss.to_le_bytes());
        b[206..208].copy_from_slice(&self.last_command_index.to_le_bytes());
        b
    }

    pub fn decode(b: &[u8]) -> Result<Self, DecodeError> {
        check("sensor", b, SENSOR_SIZE)?;
        let mut s = Sensor {
            session: u16_at(b, 0),
            vbus: u16_at(b, 194),
            vshunt: i16_at(b, 196),
            energy: f32::from_le_bytes([b[198], b[199], b[200], b[201]]),
            index: u16_at(b, 202),
            packet_loss: u16_at(b, 204),
            last_command_index: u16_at(b, 206),
            ..Default::default()
        };
        for (i, d) in s.drivers.iter_mut().enumerate() {
            let o = 2 + i * DRIVER_SENSOR_SIZE;
            d.status = u16_at(b, o);
            d.timestamp = u16_at(b, o + 2);
            for m in 0..2 {
                d.position[m] = i32_at(b, o + 4 + 4 * m);
                d.velocity[m] = i16_at(b, o + 12 + 2 * m);
                d.iq[m] = i16_at(b, o + 16 + 2 * m);
                d.coil_resistance[m] = u16_at(b, o + 20 + 2 * m);
                d.adc[m] = u16_at(b, o + 24 + 2 * m);
            }
        }
        for (k, v) in s.imu.iter_mut().enumerate() {
            *v = i16_at(b, 170 + 2 * k);
        }
        Ok(s)
    }
}

/// What a received payload is (the SDK tells them apart by length).
#[derive(Debug, Clone, PartialEq)]
pub enum Payload {
    Init(Init),
    Ack(Ack),
    Command(Box<Command>),
    Sensor(Box<Sensor>),
}

impl Payload {
    pub fn decode(b: &[u8]) -> Result<Self, DecodeError> {
        match b.len() {
            INIT_SIZE => Init::decode(b).map(Payload::Init),
            ACK_SIZE => Ack::decode(b).map(Payload::Ack),
            COMMAND_SIZE => Command::decode(b).map(|c| Payload::Command(Box::new(c))),
            SENSOR_SIZE => Sensor::decode(b).map(|s| Payload::Sensor(Box::new(s))),
            got => Err(DecodeError::Length { what: "protocol v4", expected: SENSOR_SIZE, got }),
        }
    }
}
