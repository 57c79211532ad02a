//! The program's exit codes, one place: 0 success (a walk that falls is a result, not a failure),
//! 1 a runtime failure, 2 bad input (arguments, files, configurations), 3 the bridge's safety stop.
//! Commands mark bad input with [`bad_input!`] or by returning one of the libraries' input errors;
//! everything else that fails is a runtime failure.

use std::process::ExitCode;

/// The user's input is wrong: exit code 2.
#[derive(Debug)]
pub struct BadInput(pub String);

/// The bridge stopped the robot safely before the end: exit code 3.
#[derive(Debug)]
pub struct SafetyStop(pub String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::fmt::Display for SafetyStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "stopped safely: {}", self.0)
    }
}

impl std::error::Error for BadInput {}
impl std::error::Error for SafetyStop {}

/// `return Err(bad_input!("--duration must be positive, got {d}"))`.
#[macro_export]
macro_rules! bad_input {
    ($($arg:tt)*) => {
        anyhow::Error::new($crate::exit::BadInput(format!($($arg)*)))
    };
}

/// The exit code of an error: the first classified cause in its chain.
pub fn code(e: &anyhow::Error) -> u8 {
    for cause in e.chain() {
        if cause.is::<SafetyStop>() {
            return 3;
        }
        if is_input(cause) {
            return 2;
        }
    }
    1
}

/// The libraries' errors that are about the caller's input.
fn is_input(cause: &(dyn std::error::Error + 'static)) -> bool {
    use ecowalker_fmu::package::PackageError;
    use ecowalker_fmu_host::HostError;
    use ecowalker_hw_bridge::bridge::BridgeError;
    use ecowalker_model::AnalysisError;
    use ecowalker_sweep::Error as SweepError;
    use ecowalker_viewer::ViewerError;
    cause.is::<BadInput>()
        || cause.is::<ecowalker_model::ConfigError>()
        || cause.is::<ecowalker_sweep::SpecError>()
        || cause.is::<serde_json::Error>()
        // A recording given to analyse or view.
        || cause.is::<ecowalker_io::recording_csv::ReadError>()
        || cause.is::<ecowalker_io::human_data::HumanFileError>()
        || cause.is::<ecowalker_model::human::HumanDataError>()
        || cause.downcast_ref::<SweepError>().is_some_and(|e| matches!(e, SweepError::Spec(_) | SweepError::Input(_)))
        || cause.downcast_ref::<BridgeError>().is_some_and(|e| matches!(e, BridgeError::Robot(_)))
        || cause.downcast_ref::<ViewerError>().is_some_and(|e| matches!(e, ViewerError::Input(_)))
        || cause.downcast_ref::<AnalysisError>().is_some_and(|e| matches!(e, AnalysisError::MissingColumn(_)))
        // A library packaged as another platform's, or two for one platform.
        || cause.downcast_ref::<PackageError>().is_some_and(|e| {
            matches!(e, PackageError::WrongPlatform { .. } | PackageError::DuplicatePlatform(_))
        })
        // The FMU file given, or a variable or configuration key it lacks.
        || cause.downcast_ref::<HostError>().is_some_and(|e| {
            matches!(e, HostError::Load { .. } | HostError::UnknownVariable { .. } | HostError::Configuration { .. })
        })
}

/// Reports `e` (with its causes) and returns its exit code. A reader that closed the output early
/// (`ecowalker config | head`) is no failure: nothing is said.
pub fn report(e: &anyhow::Error) -> ExitCode {
    let closed = |c: &(dyn std::error::Error + 'static)| {
        c.downcast_ref::<std::io::Error>().is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    };
    if e.chain().any(closed) {
        return ExitCode::SUCCESS;
    }
    eprintln!("error: {e:#}");
    ExitCode::from(code(e))
}
