//! What a 1 kHz loop asks of the operating system: real-time scheduling, locked memory, and CPUs
//! that do not sleep between its milliseconds.

use std::fs::File;
use std::io::Write;

/// The process's real-time settings; the CPUs stay awake while it lives.
pub struct RealTime {
    /// The open PM QoS request (closing the file withdraws it).
    _wake_latency: Option<File>,
    /// What was refused (not root / no CAP_SYS_NICE, no /dev/cpu_dma_latency), if anything.
    pub refused: Option<String>,
}

/// Asks for SCHED_FIFO at `priority`, locked memory, and a zero CPU wake-up latency.
///
/// The last is the PM QoS request of `/dev/cpu_dma_latency` (0 µs, as `cyclictest` makes by
/// default): while the file is open the idle governor only polls, it never halts a CPU. A CPU that
/// halts between the loop's milliseconds must be woken for each one, which on a virtual machine means
/// the hypervisor scheduling the vCPU again: measured on this project's 2-core VM, a 20 s session of
/// the bridge and the virtual robot had 4.8-6.7 s of hypervisor steal and ended in the safety for
/// missed deadlines, and 0.1 s with the request (loop p99 30 µs, no deadline missed). The price is
/// CPUs that spin while idle, for the session only.
pub fn enter(priority: i32) -> RealTime {
    let param = libc::sched_param { sched_priority: priority };
    // SAFETY: plain calls on this process with a valid parameter struct.
    let (sched, lock) = unsafe {
        (libc::sched_setscheduler(0, libc::SCHED_FIFO, &param), libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE))
    };
    let mut refused = Vec::new();
    if sched != 0 {
        refused.push(format!("SCHED_FIFO: {}", std::io::Error::last_os_error()));
    }
    if lock != 0 {
        refused.push(format!("mlockall: {}", std::io::Error::last_os_error()));
    }
    let wake_latency = File::options()
        .write(true)
        .open("/dev/cpu_dma_latency")
        .and_then(|mut f| f.write_all(&0i32.to_ne_bytes()).map(|()| f))
        .map_err(|e| refused.push(format!("/dev/cpu_dma_latency: {e}")))
        .ok();
    RealTime { _wake_latency: wake_latency, refused: (!refused.is_empty()).then(|| refused.join("; ")) }
}
