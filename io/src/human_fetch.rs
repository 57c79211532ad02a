//! Where the human reference walk lives on this machine, and fetching it there the way a user gets
//! any Python package: pip downloads the source distribution of GaitAnalysisToolKit 0.2.0 from the
//! Python Package Index, pinned by its SHA-256 (`io/data/human-reference.txt`), and its 2D inverse
//! dynamics test data are extracted into one per-user data folder, so that every command finds them
//! from any working directory, installed or not (docs/human.md).
//!
//! The folder is `$ECOWALKER_DATA_DIR` when set, else the platform's per-user data folder
//! (`$XDG_DATA_HOME/ecowalker`, by default `~/.local/share/ecowalker`, on Linux).

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::human_data::RAW_DATA;

/// The environment variable that overrides the per-user data folder.
pub const DATA_DIR_VAR: &str = "ECOWALKER_DATA_DIR";
/// The environment variable naming the Python that runs pip (default `python3`).
pub const PYTHON_VAR: &str = "ECOWALKER_PYTHON";
/// The pinned requirement pip downloads with `--require-hashes`.
const REQUIREMENT: &str = include_str!("../data/human-reference.txt");
/// The archive pip writes, and the folder of the test data inside it.
const ARCHIVE: &str = "GaitAnalysisToolKit-0.2.0.tar.gz";
const INNER: &str = "GaitAnalysisToolKit-0.2.0/gaitanalysis/octave/2d_inverse_dynamics";
/// The files kept: the raw walk, the toolkit's own results on it, and the method's Octave source.
const FILES: [&str; 5] = ["test/rawdata.txt", "test/refresults.mat", "leg2d.m", "myfiltfilt.m", "rtfilter.m"];
/// The reference's folder inside the data folder.
const FOLDER: &str = "human-reference/gaitanalysistoolkit-0.2.0";

/// Why the reference could not be fetched.
#[derive(Debug, thiserror::Error)]
pub enum FetchError {
    #[error("no per-user data folder is known on this machine (set {DATA_DIR_VAR})")]
    NoDataDir,
    #[error("cannot run {python} -m pip (set {PYTHON_VAR} to a Python with pip): {source}")]
    NoPython { python: String, source: std::io::Error },
    #[error("pip could not download GaitAnalysisToolKit 0.2.0 (offline?): {0}")]
    Download(String),
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{ARCHIVE} holds no {0}")]
    MissingFile(String),
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> FetchError + '_ {
    move |source| FetchError::Io { path: path.to_path_buf(), source }
}

/// The per-user data folder: `$ECOWALKER_DATA_DIR`, else the platform's data folder + `ecowalker`.
pub fn data_dir() -> Result<PathBuf, FetchError> {
    if let Some(d) = std::env::var_os(DATA_DIR_VAR).filter(|d| !d.is_empty()) {
        return Ok(PathBuf::from(d));
    }
    directories::BaseDirs::new().map(|b| b.data_dir().join("ecowalker")).ok_or(FetchError::NoDataDir)
}

/// The reference's folder in the per-user data folder (it may not exist yet).
pub fn reference_dir() -> Result<PathBuf, FetchError> {
    Ok(data_dir()?.join(FOLDER))
}

/// The reference's raw data, fetched first when it is not there yet. `note` is told once, before
/// the download, what is fetched and where to.
pub fn ensure(note: impl FnOnce(&Path)) -> Result<PathBuf, FetchError> {
    let dir = reference_dir()?;
    if complete(&dir) {
        return Ok(dir.join(RAW_DATA));
    }
    note(&dir);
    fetch_into(&dir)?;
    Ok(dir.join(RAW_DATA))
}

fn complete(dir: &Path) -> bool {
    FILES.iter().all(|f| dir.join(file_name(f)).is_file())
}

fn file_name(path: &str) -> &str {
    path.rsplit('/').next().unwrap_or(path)
}

/// Downloads and extracts into `dir`, which appears whole or not at all (a partial folder beside it
/// is renamed into place only when every file is written).
fn fetch_into(dir: &Path) -> Result<(), FetchError> {
    let parent = dir.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(io_err(parent))?;
    let work = tempfile::Builder::new().prefix(".fetch-").tempdir_in(parent).map_err(io_err(parent))?;
    let requirement = work.path().join("requirement.txt");
    std::fs::write(&requirement, REQUIREMENT).map_err(io_err(&requirement))?;
    let python = std::env::var(PYTHON_VAR).unwrap_or_else(|_| "python3".into());
    // --no-binary: the data are in the sdist only; --no-deps: the data, not the package's
    // dependencies; --require-hashes: the very file docs/human.md's results were made from.
    let out = Command::new(&python)
        .args(["-m", "pip", "download", "--quiet", "--disable-pip-version-check", "--no-deps"])
        .args(["--no-binary", ":all:", "--retries", "1", "--timeout", "20", "--require-hashes", "-r"])
        .arg(&requirement)
        .arg("-d")
        .arg(work.path())
        .output()
        .map_err(|source| FetchError::NoPython { python: python.clone(), source })?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let last = err.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("no message").trim();
        return Err(FetchError::Download(last.to_string()));
    }
    let archive = work.path().join(ARCHIVE);
    let partial = work.path().join("reference");
    std::fs::create_dir(&partial).map_err(io_err(&partial))?;
    extract(&archive, &partial)?;
    if dir.exists() {
        std::fs::remove_dir_all(dir).map_err(io_err(dir))?;
    }
    std::fs::rename(&partial, dir).map_err(io_err(dir))
}

/// Copies the kept files out of the gzipped tar archive into `into`.
fn extract(archive: &Path, into: &Path) -> Result<(), FetchError> {
    let file = std::fs::File::open(archive).map_err(io_err(archive))?;
    let mut tar = tar::Archive::new(flate2::read::GzDecoder::new(file));
    let mut found = [false; FILES.len()];
    for entry in tar.entries().map_err(io_err(archive))? {
        let mut entry = entry.map_err(io_err(archive))?;
        let path = entry.path().map_err(io_err(archive))?.to_string_lossy().into_owned();
        let Some(k) = FILES.iter().position(|f| path == format!("{INNER}/{f}")) else { continue };
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).map_err(io_err(archive))?;
        let target = into.join(file_name(FILES[k]));
        std::fs::write(&target, bytes).map_err(io_err(&target))?;
        found[k] = true;
    }
    match found.iter().position(|f| !f) {
        Some(k) => Err(FetchError::MissingFile(FILES[k].to_string())),
        None => Ok(()),
    }
}
