//! A raw Ethernet link on one interface: an `AF_PACKET` socket bound to EtherType 0x88B5, so the
//! kernel delivers no other frame (needs root or CAP_NET_RAW). The only `unsafe` of the bridge is
//! here, at the socket boundary.

use std::ffi::CString;
use std::io;
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd};
use std::time::Duration;

use crate::frame::{self, ETHERTYPE};

/// An open link.
pub struct Link {
    fd: OwnedFd,
    ifindex: i32,
    pub mac: [u8; 6],
    pub iface: String,
}

fn last_error(what: &str, iface: &str) -> io::Error {
    let e = io::Error::last_os_error();
    io::Error::new(e.kind(), format!("{what} on {iface}: {e}"))
}

impl Link {
    /// Opens `iface`.
    pub fn open(iface: &str) -> io::Result<Link> {
        let name =
            CString::new(iface).map_err(|_| io::Error::new(io::ErrorKind::InvalidInput, "bad interface name"))?;
        // SAFETY: `name` is a valid NUL-terminated string for the call.
        let ifindex = unsafe { libc::if_nametoindex(name.as_ptr()) } as i32;
        if ifindex == 0 {
            return Err(last_error("no such interface", iface));
        }
        let protocol = (ETHERTYPE).to_be() as i32;
        // SAFETY: plain socket(2) call; the result is checked before use.
        let raw = unsafe { libc::socket(libc::AF_PACKET, libc::SOCK_RAW | libc::SOCK_CLOEXEC, protocol) };
        if raw < 0 {
            return Err(last_error("cannot open a raw socket (needs root or CAP_NET_RAW)", iface));
        }
        // SAFETY: `raw` is a fresh descriptor we own; OwnedFd closes it exactly once.
        let fd = unsafe { OwnedFd::from_raw_fd(raw) };
        // SAFETY: sockaddr_ll is plain data; all-zero is a valid value that we then fill in.
        let mut addr: libc::sockaddr_ll = unsafe { std::mem::zeroed() };
        addr.sll_family = libc::AF_PACKET as u16;
        addr.sll_protocol = ETHERTYPE.to_be();
        addr.sll_ifindex = ifindex;
        // SAFETY: `addr` is a valid sockaddr_ll and its exact size is passed.
        let r = unsafe {
            libc::bind(
                fd.as_raw_fd(),
                (&addr as *const libc::sockaddr_ll).cast(),
                std::mem::size_of::<libc::sockaddr_ll>() as u32,
            )
        };
        if r < 0 {
            return Err(last_error("cannot bind", iface));
        }
        let mac = Self::hardware_address(&fd, iface)?;
        Ok(Link { fd, ifindex, mac, iface: iface.to_string() })
    }

    fn hardware_address(fd: &OwnedFd, iface: &str) -> io::Result<[u8; 6]> {
        // SAFETY: ifreq is plain data; zeroed is valid, then the name is copied in (NUL-terminated).
        let mut req: libc::ifreq = unsafe { std::mem::zeroed() };
        for (dst, src) in req.ifr_name.iter_mut().zip(iface.as_bytes().iter().take(libc::IFNAMSIZ - 1)) {
            *dst = *src as libc::c_char;
        }
        // SAFETY: SIOCGIFHWADDR reads the name from and writes the address into `req`, which outlives the call.
        let r = unsafe { libc::ioctl(fd.as_raw_fd(), libc::SIOCGIFHWADDR, &mut req) };
        if r < 0 {
            return Err(last_error("cannot read the hardware address", iface));
        }
        // SAFETY: after a successful SIOCGIFHWADDR the union holds `ifru_hwaddr`.
        let data = unsafe { req.ifr_ifru.ifru_hwaddr.sa_data };
        Ok(std::array::from_fn(|i| data[i] as u8))
    }

    /// Sends `payload` to broadcast.
    pub fn send(&self, payload: &[u8]) -> io::Result<()> {
        let f = frame::build(self.mac, payload);
        // SAFETY: sockaddr_ll is plain data; zeroed then filled in.
        let mut addr: libc::sockaddr_ll = unsafe { std::mem::zeroed() };
        addr.sll_family = libc::AF_PACKET as u16;
        addr.sll_protocol = ETHERTYPE.to_be();
        addr.sll_ifindex = self.ifindex;
        addr.sll_halen = 6;
        addr.sll_addr[..6].copy_from_slice(&frame::BROADCAST);
        // SAFETY: `f` and `addr` are valid for the call and their exact sizes are passed.
        let n = unsafe {
            libc::sendto(
                self.fd.as_raw_fd(),
                f.as_ptr().cast(),
                f.len(),
                0,
                (&addr as *const libc::sockaddr_ll).cast(),
                std::mem::size_of::<libc::sockaddr_ll>() as u32,
            )
        };
        if n < 0 { Err(last_error("send failed", &self.iface)) } else { Ok(()) }
    }

    /// Waits up to `timeout` for a frame of our EtherType from another host; returns its payload.
    pub fn recv<'a>(&self, timeout: Duration, buf: &'a mut [u8]) -> io::Result<Option<&'a [u8]>> {
        let deadline = std::time::Instant::now() + timeout;
        loop {
            let left = deadline.saturating_duration_since(std::time::Instant::now());
            let ts =
                libc::timespec { tv_sec: left.as_secs() as libc::time_t, tv_nsec: left.subsec_nanos() as libc::c_long };
            let mut pfd = libc::pollfd { fd: self.fd.as_raw_fd(), events: libc::POLLIN, revents: 0 };
            // SAFETY: one valid pollfd and a valid timespec for the call; no signal mask change.
            let r = unsafe { libc::ppoll(&mut pfd, 1, &ts, std::ptr::null()) };
            if r < 0 {
                let e = io::Error::last_os_error();
                if e.kind() == io::ErrorKind::Interrupted {
                    return Ok(None);
                }
                return Err(e);
            }
            if r == 0 {
                return Ok(None);
            }
            // SAFETY: sockaddr_ll is plain data; recvfrom fills it.
            let mut from: libc::sockaddr_ll = unsafe { std::mem::zeroed() };
            let mut len = std::mem::size_of::<libc::sockaddr_ll>() as u32;
            // SAFETY: `buf` is writable for its length; `from`/`len` are valid out-parameters.
            let n = unsafe {
                libc::recvfrom(
                    self.fd.as_raw_fd(),
                    buf.as_mut_ptr().cast(),
                    buf.len(),
                    0,
                    (&mut from as *mut libc::sockaddr_ll).cast(),
                    &mut len,
                )
            };
            if n < 0 {
                return Err(last_error("receive failed", &self.iface));
            }
            // Our own frames come back to us as outgoing: skip them.
            if from.sll_pkttype == libc::PACKET_OUTGOING {
                continue;
            }
            let frame = &buf[..n as usize];
            if frame::payload(frame).is_some() {
                let len = frame::payload(frame).map(<[u8]>::len).unwrap_or(0);
                return Ok(Some(&buf[16..16 + len]));
            }
            if std::time::Instant::now() >= deadline {
                return Ok(None);
            }
        }
    }
}
