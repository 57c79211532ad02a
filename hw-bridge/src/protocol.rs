//! The ODRI master board's protocol v4 payloads (docs/hw-bridge.md, from the ODRI master-board SDK): init, ack, command and sensor
//! packets with their exact layouts (little-endian, packed; each packet's fields and offsets
//! declared once, in a `layout!` table that both encoding and decoding read), and the fixed-point
//! scalings of its raw fields (`q`), which clamp at their limits instead of wrapping. Decoding never
//! panics: a payload of the wrong length is an error.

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

/// A field of a packet: its little-endian bytes. Arrays are packed, element after element.
pub trait Wire: Sized {
    const SIZE: usize;
    fn put(&self, b: &mut [u8]);
    fn get(b: &[u8]) -> Self;
}

macro_rules! wire_number {
    ($($t:ty),*) => {$(
        impl Wire for $t {
            const SIZE: usize = std::mem::size_of::<$t>();
            fn put(&self, b: &mut [u8]) {
                b[..Self::SIZE].copy_from_slice(&self.to_le_bytes());
            }
            fn get(b: &[u8]) -> Self {
                <$t>::from_le_bytes(b[..Self::SIZE].try_into().expect("the field's bytes"))
            }
        }
    )*};
}
wire_number!(u8, i8, u16, i16, i32, f32);

impl<T: Wire + Copy + Default, const N: usize> Wire for [T; N] {
    const SIZE: usize = N * T::SIZE;
    fn put(&self, b: &mut [u8]) {
        for (k, x) in self.iter().enumerate() {
            x.put(&mut b[k * T::SIZE..]);
        }
    }
    fn get(b: &[u8]) -> Self {
        std::array::from_fn(|k| T::get(&b[k * T::SIZE..]))
    }
}

/// A packet's layout, declared once: each field at its byte offset. `put` and `get` (encode and
/// decode) and the table [`Layout::FIELDS`] (name, offset, size; a test checks that they tile
/// the packet) all come from the one list.
macro_rules! layout {
    ($name:ident, $size:expr, { $($field:ident @ $off:expr),* $(,)? }) => {
        impl Wire for $name {
            const SIZE: usize = $size;
            fn put(&self, b: &mut [u8]) {
                $( self.$field.put(&mut b[$off..]); )*
            }
            fn get(b: &[u8]) -> Self {
                $name { $( $field: Wire::get(&b[$off..]), )* }
            }
        }
        impl Layout for $name {
            const FIELDS: &'static [(&'static str, usize, usize)] = &[
                $( (stringify!($field), $off, field_size(&|x: &$name| x.$field)), )*
            ];
        }
    };
}

/// The size of the field a getter returns (a `const` helper of [`layout!`]).
const fn field_size<S, T: Wire>(_: &dyn Fn(&S) -> T) -> usize {
    T::SIZE
}

/// A packet's fields: name, byte offset, size.
pub trait Layout {
    const FIELDS: &'static [(&'static str, usize, usize)];
}

fn check(what: &'static str, b: &[u8], expected: usize) -> Result<(), DecodeError> {
    if b.len() == expected { Ok(()) } else { Err(DecodeError::Length { what, expected, got: b.len() }) }
}

/// A packet's `encode` (its payload) and `decode` (its length checked), both from its layout.
macro_rules! packet {
    ($name:ident, $size:expr, $what:literal) => {
        impl $name {
            pub fn encode(&self) -> [u8; $size] {
                let mut b = [0; $size];
                self.put(&mut b);
                b
            }
            pub fn decode(b: &[u8]) -> Result<Self, DecodeError> {
                check($what, b, $size).map(|()| $name::get(b))
            }
        }
    };
}

/// PC → master board: start a session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Init {
    pub version: u16,
    pub session: u16,
}

layout!(Init, INIT_SIZE, { version @ 0, session @ 2 });

packet!(Init, INIT_SIZE, "init");

/// Master board → PC: session accepted (or the board's own version on a mismatch).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ack {
    pub version: u16,
    pub session: u16,
    /// Bit i set: driver i answers on SPI.
    pub spi_connected: u8,
}

layout!(Ack, ACK_SIZE, { version @ 0, session @ 2, spi_connected @ 4 });

packet!(Ack, ACK_SIZE, "ack");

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

layout!(DriverCommand, DRIVER_CMD_SIZE, {
    mode @ 0,
    pos_ref @ 2,
    vel_ref @ 10,
    iq_ref @ 14,
    kp @ 18,
    kd @ 22,
    i_sat @ 26,
});

layout!(Command, COMMAND_SIZE, { session @ 0, drivers @ 2, index @ 170 });

packet!(Command, COMMAND_SIZE, "command");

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

layout!(DriverSensor, DRIVER_SENSOR_SIZE, {
    status @ 0,
    timestamp @ 2,
    position @ 4,
    velocity @ 12,
    iq @ 16,
    coil_resistance @ 20,
    adc @ 24,
});

layout!(Sensor, SENSOR_SIZE, {
    session @ 0,
    drivers @ 2,
    imu @ 170,
    vbus @ 194,
    vshunt @ 196,
    energy @ 198,
    index @ 202,
    packet_loss @ 204,
    last_command_index @ 206,
});

packet!(Sensor, SENSOR_SIZE, "sensor");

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
