//! The FMUs' own log messages, kept so that a failed call can say why. The `fmi` crate passes an
//! FMU's logger callback to the `log` facade (FMI 2.0: module `logger`, FMI 3.0: module `fmu`); this
//! logger keeps their warnings and errors, and a failed call takes them into its error message.

use std::sync::Mutex;

/// Messages of the FMUs since the last `take`, at most `KEEP` (the newest).
static MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());
const KEEP: usize = 20;

struct Keep;

static KEEP_LOGGER: Keep = Keep;

impl log::Log for Keep {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Warn
    }

    fn log(&self, record: &log::Record) {
        let from_fmu = matches!(record.module_path(), Some("logger" | "fmu"));
        if !from_fmu || !self.enabled(record.metadata()) {
            return;
        }
        let mut m = MESSAGES.lock().unwrap_or_else(|p| p.into_inner());
        if m.len() >= KEEP {
            m.remove(0);
        }
        m.push(format!("{}", record.args()));
    }

    fn flush(&self) {}
}

/// Installs the logger, unless the program has its own (then its logger gets the messages).
pub fn install() {
    if log::set_logger(&KEEP_LOGGER).is_ok() {
        log::set_max_level(log::LevelFilter::Warn);
    }
}

/// The messages kept since the last call.
pub fn take() -> Vec<String> {
    std::mem::take(&mut *MESSAGES.lock().unwrap_or_else(|p| p.into_inner()))
}
