//! Errors of specs, stores and tuning; each names the key, file or point it is about.

use ecowalker_model::ConfigError;

#[derive(Debug, thiserror::Error)]
pub enum SpecError {
    #[error("cannot read {path}: {message}")]
    Io { path: String, message: String },
    #[error("in the spec at `{key}`: {message}")]
    Key { key: String, message: String },
    #[error("contradictory spec at `{key}`: {message}")]
    Contradiction { key: String, message: String },
    #[error("in the spec's configuration ({key}): {message}")]
    Config { key: String, message: String },
}

impl SpecError {
    pub fn contradiction(key: &str, message: &str) -> Self {
        SpecError::Contradiction { key: key.into(), message: message.into() }
    }
    pub fn config(key: &str, e: ConfigError) -> Self {
        SpecError::Config { key: key.into(), message: e.to_string() }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("{path}: {message}")]
    Io { path: String, message: String },
    #[error("{path}: {source}")]
    Parquet {
        path: String,
        #[source]
        source: parquet::errors::ParquetError,
    },
    #[error("{path}: {message}")]
    Format { path: String, message: String },
}

impl StoreError {
    pub fn io(path: &std::path::Path, e: std::io::Error) -> Self {
        StoreError::Io { path: path.display().to_string(), message: e.to_string() }
    }
    pub fn parquet(path: &std::path::Path, source: parquet::errors::ParquetError) -> Self {
        StoreError::Parquet { path: path.display().to_string(), source }
    }
    pub fn format(path: &std::path::Path, message: impl Into<String>) -> Self {
        StoreError::Format { path: path.display().to_string(), message: message.into() }
    }
}

/// Any error of a sweep or a tuning run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Spec(#[from] SpecError),
    #[error(transparent)]
    Store(#[from] StoreError),
    /// The caller's request cannot be met (an option out of range, a metric that does not exist).
    #[error("{0}")]
    Input(String),
    #[error("{0}")]
    Other(String),
}
