//! Ethernet framing of the protocol: dst MAC, src MAC, EtherType 0x88B5, u16 LE payload length,
//! payload, padded to the 64-byte minimum the SDK sends. Both sides send to broadcast.

pub const ETHERTYPE: u16 = 0x88B5;
pub const BROADCAST: [u8; 6] = [0xFF; 6];
const HEADER: usize = 14 + 2;
const MIN_FRAME: usize = 64;

/// A frame carrying `payload` from `src` to broadcast.
pub fn build(src: [u8; 6], payload: &[u8]) -> Vec<u8> {
    let mut f = Vec::with_capacity((HEADER + payload.len()).max(MIN_FRAME));
    f.extend_from_slice(&BROADCAST);
    f.extend_from_slice(&src);
    f.extend_from_slice(&ETHERTYPE.to_be_bytes());
    f.extend_from_slice(&(payload.len() as u16).to_le_bytes());
    f.extend_from_slice(payload);
    f.resize(f.len().max(MIN_FRAME), 0);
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
