//! Ctrl-C (SIGINT) and SIGTERM as a flag the control loop polls: the loop, not the signal, decides
//! what is safe (the safe mode, then disable), so the handler only stores.

use std::sync::atomic::{AtomicBool, Ordering};

// Process-wide by nature: a signal is delivered to the process.
static STOP: AtomicBool = AtomicBool::new(false);

extern "C" fn on_signal(_: libc::c_int) {
    STOP.store(true, Ordering::SeqCst);
}

/// Installs the handler for SIGINT and SIGTERM.
pub fn install() {
    for sig in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: sigaction is plain data; zeroed then filled; the handler only does an atomic store,
        // which is async-signal-safe.
        unsafe {
            let mut action: libc::sigaction = std::mem::zeroed();
            action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as usize;
            libc::sigemptyset(&mut action.sa_mask);
            libc::sigaction(sig, &action, std::ptr::null_mut());
        }
    }
}

/// True once a stop signal arrived.
pub fn stop_requested() -> bool {
    STOP.load(Ordering::SeqCst)
}

/// Asks for real-time scheduling (SCHED_FIFO) and locked memory, as a 1 kHz loop on a stock kernel
/// needs to keep its deadline; returns what was refused (not root / no CAP_SYS_NICE), if anything.
pub fn realtime(priority: i32) -> Option<String> {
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
    (!refused.is_empty()).then(|| refused.join("; "))
}
