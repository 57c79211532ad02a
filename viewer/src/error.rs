//! Why logging to Rerun failed.

use ecowalker_model::AnalysisError;

/// Why logging failed.
#[derive(Debug, thiserror::Error)]
pub enum ViewerError {
    #[error("rerun: {0}")]
    Rerun(#[from] rerun::RecordingStreamError),
    #[error("rerun serialisation: {0}")]
    Serialization(#[from] rerun::SerializationError),
    #[error("{0}")]
    Recording(#[from] AnalysisError),
    #[error(
        "cannot reach a Rerun viewer at {url}: {why} (start one with `rerun`, or write a file instead: --out FILE.rrd, or --rrd for simulate)"
    )]
    Unreachable { url: String, why: String },
    #[error("{0}")]
    Io(String),
    /// The caller asked for something that does not exist (a tab, an output directory).
    #[error("{0}")]
    Input(String),
}
