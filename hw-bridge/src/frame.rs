//! Ethernet framing of the protocol: dst MAC, src MAC, EtherType 0x88B5, u16 LE payload length,
//! payload, padded to the 64-byte minimum the SDK sends. Both sides send to broadcast.

pub const ETHERTYPE: u16 = 0x88B5;
pub const BROADCAST: [u8; 6] = [0xFF; 6];
const HEADER: usize = 14 + 2;
const MIN_FRAME: usize = 64;

/// The largest payload an Ethernet frame carries, bytes.
pub const MAX_PAYLOAD: usize = 1500;

/// A frame in a fixed buffer: building one allocates nothing (the bridge sends one every
/// millisecond from its real-time loop).
pub struct Frame {
    bytes: [u8; HEADER + MAX_PAYLOAD],
    len: usize,
}

impl std::ops::Deref for Frame {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        &self.bytes[..self.len]
    }
}

impl std::ops::DerefMut for Frame {
    fn deref_mut(&mut self) -> &mut [u8] {
        &mut self.bytes[..self.len]
    }
}

/// A frame carrying `payload` from `src` to broadcast (a payload longer than an Ethernet frame
/// holds is cut at `MAX_PAYLOAD`).
pub fn build(src: [u8; 6], payload: &[u8]) -> Frame {
    let payload = &payload[..payload.len().min(MAX_PAYLOAD)];
    let mut f = Frame { bytes: [0; HEADER + MAX_PAYLOAD], len: (HEADER + payload.len()).max(MIN_FRAME) };
    f.bytes[0..6].copy_from_slice(&BROADCAST);
    f.bytes[6..12].copy_from_slice(&src);
    f.bytes[12..14].copy_from_slice(&ETHERTYPE.to_be_bytes());
    f.bytes[14..16].copy_from_slice(&(payload.len() as u16).to_le_bytes());
    f.bytes[HEADER..HEADER + payload.len()].copy_from_slice(payload);
    f
}

/// The payload of a frame of our EtherType, or `None` for any other frame or a truncated one.
pub fn payload(frame: &[u8]) -> Option<&[u8]> {
    if frame.len() < HEADER || u16::from_be_bytes([frame[12], frame[13]]) != ETHERTYPE {
        return None;
    }
    let len = u16::from_le_bytes([frame[14], frame[15]]) as usize;
    frame.get(HEADER..HEADER + len)
}
