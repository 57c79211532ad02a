//! The codec against the master board's protocol v4 (docs/hw-bridge.md): sizes, field offsets, little-endian, fixed-point scaling
//! with clamping, round trips; and no byte sequence makes a parser panic.

use ecowalker_hw_bridge::frame;
use ecowalker_hw_bridge::protocol::*;

#[test]
fn sizes_are_the_documented_ones() {
    assert_eq!(Init { version: 4, session: 1 }.encode().len(), 4);
    assert_eq!(Ack { version: 4, session: 1, spi_connected: 3 }.encode().len(), 5);
    assert_eq!(Command::default().encode().len(), 172);
    assert_eq!(Sensor::default().encode().len(), 208);
}

#[test]
fn init_and_ack_are_little_endian_at_their_offsets() {
    assert_eq!(Init { version: 4, session: 0x1234 }.encode(), [4, 0, 0x34, 0x12]);
    assert_eq!(Ack { version: 4, session: 0xBEEF, spi_connected: 0b101 }.encode(), [4, 0, 0xEF, 0xBE, 0b101]);
}

#[test]
fn command_fields_sit_at_their_offsets() {
    let mut c = Command { session: 0x0102, index: 0xA0B0, ..Default::default() };
    let d = &mut c.drivers[1];
    d.mode = 0x8000 | 0x4000 | 5;
    d.pos_ref = [0x11223344, -2];
    d.vel_ref = [0x0506, -3];
    d.iq_ref = [0x0708, -4];
    d.kp = [0x090A, 5];
    d.kd = [0x0B0C, 6];
    d.i_sat = [64, -1];
    let b = c.encode();
    assert_eq!(&b[0..2], &[0x02, 0x01]);
    let o = 2 + 28; // driver 1
    assert_eq!(&b[o..o + 2], &(0xC005u16).to_le_bytes());
    assert_eq!(&b[o + 2..o + 6], &0x11223344i32.to_le_bytes());
    assert_eq!(&b[o + 6..o + 10], &(-2i32).to_le_bytes());
    assert_eq!(&b[o + 10..o + 12], &0x0506i16.to_le_bytes());
    assert_eq!(&b[o + 12..o + 14], &(-3i16).to_le_bytes());
    assert_eq!(&b[o + 14..o + 16], &0x0708i16.to_le_bytes());
    assert_eq!(&b[o + 18..o + 20], &0x090Ai16.to_le_bytes());
    assert_eq!(&b[o + 22..o + 24], &0x0B0Ci16.to_le_bytes());
    assert_eq!(b[o + 26], 64);
    assert_eq!(b[o + 27], 0xFF);
    assert_eq!(&b[170..172], &[0xB0, 0xA0]);
    assert_eq!(Command::decode(&b).unwrap(), c);
}

#[test]
fn sensor_fields_sit_at_their_offsets() {
    let mut s = Sensor {
        session: 7,
        imu: std::array::from_fn(|k| k as i16 - 6),
        vbus: 0x1800,
        vshunt: -9,
        energy: 12.5,
        index: 0x3344,
        packet_loss: 0x0102,
        last_command_index: 0xFFFE,
        ..Default::default()
    };
    let d = &mut s.drivers[5];
    d.status = 0xE00F;
    d.timestamp = 0x1234;
    d.position = [-(1 << 24), 1 << 23];
    d.velocity = [-5, 6];
    d.iq = [1024, -1024];
    d.coil_resistance = [7, 8];
    d.adc = [9, 10];
    let b = s.encode();
    let o = 2 + 5 * 28;
    assert_eq!(&b[o..o + 2], &0xE00Fu16.to_le_bytes());
    assert_eq!(&b[o + 2..o + 4], &0x1234u16.to_le_bytes());
    assert_eq!(&b[o + 4..o + 8], &(-(1i32 << 24)).to_le_bytes());
    assert_eq!(&b[o + 12..o + 14], &(-5i16).to_le_bytes());
    assert_eq!(&b[o + 16..o + 18], &1024i16.to_le_bytes());
    assert_eq!(&b[o + 20..o + 22], &7u16.to_le_bytes());
    assert_eq!(&b[o + 24..o + 26], &9u16.to_le_bytes());
    assert_eq!(&b[170..172], &(-6i16).to_le_bytes());
    assert_eq!(&b[194..196], &0x1800u16.to_le_bytes());
    assert_eq!(&b[196..198], &(-9i16).to_le_bytes());
    assert_eq!(&b[198..202], &12.5f32.to_le_bytes());
    assert_eq!(&b[202..204], &0x3344u16.to_le_bytes());
    assert_eq!(&b[204..206], &0x0102u16.to_le_bytes());
    assert_eq!(&b[206..208], &0xFFFEu16.to_le_bytes());
    assert_eq!(Sensor::decode(&b).unwrap(), s);
    assert_eq!(s.drivers[5].error_code(), 0xF);
}

#[test]
fn fixed_point_scales_and_clamps() {
    assert_eq!(q::position(1.0), 1 << 24);
    assert_eq!(q::position(-0.5), -(1 << 23));
    assert_eq!(q::position(1e9), i32::MAX, "clamped, not wrapped");
    assert_eq!(q::position(-1e9), i32::MIN);
    assert_eq!(q::velocity(1.0), 2048);
    assert_eq!(q::velocity(100.0), i16::MAX);
    assert_eq!(q::current(1.0), 1024);
    assert_eq!(q::current(-40.0), i16::MIN);
    assert_eq!(q::current(f64::NAN), 0);
    assert_eq!(q::kp(1.0), 2048);
    assert_eq!(q::kp(-1.0), 0, "gains are never negative");
    assert_eq!(q::kd(0.25), 256);
    assert_eq!(q::i_sat(8.0), 64);
    assert_eq!(q::i_sat(100.0), i8::MAX);
    for x in [-7.3, -0.001, 0.0, 0.5, 7.99] {
        assert!((q::current_a(q::current(x)) - x).abs() <= 0.5 / 1024.0);
        assert!((q::position_turns(q::position(x)) - x).abs() <= 0.5 / (1 << 24) as f64);
        assert!((q::velocity_krpm(q::velocity(x)) - x).abs() <= 0.5 / 2048.0);
    }
}

/// The power board as the board's SDK reads it: `vbus` 3.125 mV per bit, `vshunt` 5 uV per bit
/// across 4 mOhm (1.25 mA per bit), `energy` times 3.125e-3 x 1.25e-3 in joules.
#[test]
fn power_board_readings_use_the_sdks_scalings() {
    assert_eq!(q::vbus(24.0), 7680, "24 V is 7680 bits of 3.125 mV");
    assert_eq!(q::vbus_v(7680), 24.0);
    assert!((q::vbus_v(24 * 64) - 4.8).abs() < 1e-12, "the old stand-in's 24 * 64 reads as 4.8 V");
    assert_eq!(q::vshunt(1.0), 800, "1 A is 800 bits of 1.25 mA");
    assert_eq!(q::vshunt(-0.5), -400, "regeneration is a negative current");
    assert_eq!(q::bus_current_a(800), 1.0);
    assert_eq!(q::vbus(-1.0), 0, "no negative voltage");
    assert_eq!(q::vshunt(100.0), i16::MAX, "clamped, not wrapped");
    // 24 V and 1 A for 10 s are 240 J; the board counts 7680 x 800 x 10 s.
    assert_eq!(q::energy(240.0), 7680.0 * 800.0 * 10.0);
    assert!((q::energy_j(7680.0 * 800.0 * 10.0) - 240.0).abs() < 1e-9);
    // Decoded from a sensor packet at the SDK's offsets.
    let s = Sensor { vbus: q::vbus(23.9), vshunt: q::vshunt(0.62), energy: q::energy(12.5), ..Default::default() };
    let d = Sensor::decode(&s.encode()).unwrap();
    assert!((q::vbus_v(d.vbus) - 23.9).abs() <= 0.5 * q::VBUS_V_PER_LSB);
    assert!((q::bus_current_a(d.vshunt) - 0.62).abs() <= 0.5 * q::VSHUNT_A_PER_LSB);
    assert!((q::energy_j(d.energy) - 12.5).abs() < 1e-5);
}

#[test]
fn payloads_round_trip_and_are_told_apart_by_length() {
    let init = Init { version: 4, session: 99 };
    assert_eq!(Payload::decode(&init.encode()).unwrap(), Payload::Init(init));
    let ack = Ack { version: 4, session: 99, spi_connected: 3 };
    assert_eq!(Payload::decode(&ack.encode()).unwrap(), Payload::Ack(ack));
    let c = Command { session: 99, index: 3, ..Default::default() };
    assert_eq!(Payload::decode(&c.encode()).unwrap(), Payload::Command(Box::new(c)));
    assert!(matches!(Payload::decode(&[0; 171]), Err(DecodeError::Length { got: 171, .. })));
    assert!(Command::decode(&[0; 208]).is_err());
}

#[test]
fn frames_carry_the_payload_and_pad_to_64_bytes() {
    let f = frame::build([1, 2, 3, 4, 5, 6], &Init { version: 4, session: 5 }.encode());
    assert_eq!(f.len(), 64);
    assert_eq!(&f[0..6], &[0xFF; 6]);
    assert_eq!(&f[12..14], &[0x88, 0xB5]);
    assert_eq!(&f[14..16], &[4, 0]);
    assert_eq!(frame::payload(&f).unwrap(), &[4, 0, 5, 0]);
    let mut other = f.to_vec();
    other[13] = 0x00;
    assert!(frame::payload(&other).is_none(), "another EtherType is filtered out");
    let s = frame::build([0; 6], &Sensor::default().encode());
    assert_eq!(s.len(), 16 + 208);
}

/// A reproducible generator (no dependency needed for a fuzz loop).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
}

#[test]
fn no_byte_sequence_makes_a_parser_panic() {
    let mut rng = Lcg(1);
    let lengths = [0usize, 1, 3, 4, 5, 6, 16, 100, 171, 172, 173, 207, 208, 209, 224, 1500];
    for n in 0..200_000 {
        let len = if n % 2 == 0 {
            lengths[(rng.next() % lengths.len() as u64) as usize]
        } else {
            (rng.next() % 300) as usize
        };
        let bytes: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
        let _ = Payload::decode(&bytes);
        let _ = frame::payload(&bytes);
        // A frame of our EtherType with any length field.
        let mut f = frame::build([0; 6], &bytes);
        if f.len() > 15 {
            f[14] = rng.next() as u8;
            f[15] = rng.next() as u8;
        }
        if let Some(p) = frame::payload(&f) {
            let _ = Payload::decode(p);
        }
    }
}

/// Each packet's field table tiles it: the fields follow each other without gap or overlap and end
/// at the packet's size (so encode and decode, both made from the table, cover every byte).
#[test]
fn each_layout_tiles_its_packet() {
    fn tiles<T: Layout + Wire>(what: &str) {
        let mut fields: Vec<_> = T::FIELDS.to_vec();
        fields.sort_by_key(|f| f.1);
        let mut at = 0;
        for (name, offset, size) in fields {
            assert_eq!(offset, at, "{what}.{name} starts at {offset}, the previous field ends at {at}");
            at += size;
        }
        assert_eq!(at, T::SIZE, "{what}: the fields end at {at}, the packet at {}", T::SIZE);
    }
    tiles::<Init>("init");
    tiles::<Ack>("ack");
    tiles::<DriverCommand>("driver command");
    tiles::<Command>("command");
    tiles::<DriverSensor>("driver sensor");
    tiles::<Sensor>("sensor");
}
