//! Files written whole or not at all: written under a hidden temporary name beside the target and
//! renamed to it when complete (a rename within one directory is atomic), so a reader, or a user
//! after a crash or a full disk, sees the old file or the new one, never half of one. The leading
//! dot keeps the unfinished file out of folder globs (pyarrow, polars, `ls`).

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A file that could not be written, with its path.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {source}", path.display())]
pub struct WriteError {
    pub path: PathBuf,
    #[source]
    pub source: std::io::Error,
}

/// A file being written. Write to [`PartialFile::path`] (or through [`PartialFile::file`]);
/// [`PartialFile::commit`] gives it its name; dropped uncommitted, it is removed.
#[derive(Debug)]
pub struct PartialFile {
    tmp: PathBuf,
    target: PathBuf,
    file: Option<File>,
}

impl PartialFile {
    /// Creates the temporary file beside `target`; the directory must exist.
    pub fn create(target: &Path) -> Result<PartialFile, WriteError> {
        let tmp = temporary_name(target);
        let file = File::create(&tmp).map_err(|source| WriteError { path: target.to_path_buf(), source })?;
        Ok(PartialFile { tmp, target: target.to_path_buf(), file: Some(file) })
    }

    /// For writers that open the path themselves: the temporary path, with no file created yet.
    pub fn reserve(target: &Path) -> PartialFile {
        PartialFile { tmp: temporary_name(target), target: target.to_path_buf(), file: None }
    }

    /// Where the content goes until it is committed.
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// The open temporary file (none after [`PartialFile::reserve`]).
    pub fn file(&mut self) -> Option<&mut File> {
        self.file.as_mut()
    }

    /// The target's path.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Flushes the content to disk and renames it to the target.
    pub fn commit(mut self) -> Result<(), WriteError> {
        let err = |source| WriteError { path: self.target.clone(), source };
        if let Some(f) = self.file.take() {
            f.sync_all().map_err(err)?;
        }
        std::fs::rename(&self.tmp, &self.target).map_err(err)?;
        self.tmp = PathBuf::new();
        Ok(())
    }
}

impl Drop for PartialFile {
    fn drop(&mut self) {
        drop(self.file.take());
        if !self.tmp.as_os_str().is_empty() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// `dir/.name.partial-PID`: hidden, and one per process, so two writers never share one.
fn temporary_name(target: &Path) -> PathBuf {
    let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    target.with_file_name(format!(".{name}.partial-{}", std::process::id()))
}

/// Writes the file at `target` through `write`; on any error nothing is left at `target` (an old
/// file there stays as it was).
pub fn write_with(target: &Path, write: impl FnOnce(&mut File) -> std::io::Result<()>) -> Result<(), WriteError> {
    let mut partial = PartialFile::create(target)?;
    let file = partial.file().expect("created with a file");
    write(file).map_err(|source| WriteError { path: target.to_path_buf(), source })?;
    partial.commit()
}

/// Writes `bytes` to `target`, whole or not at all.
pub fn write_bytes(target: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    write_with(target, |f| f.write_all(bytes))
}

/// The directory a file at `target` goes in (`.` for a bare name).
pub fn directory_of(target: &Path) -> &Path {
    target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_write_leaves_the_old_file_and_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.json");
        write_bytes(&path, b"old").unwrap();
        let e = write_with(&path, |f| {
            f.write_all(b"half")?;
            Err(std::io::Error::other("disk full"))
        })
        .unwrap_err();
        assert!(e.to_string().contains("out.json") && e.to_string().contains("disk full"), "{e}");
        assert_eq!(std::fs::read(&path).unwrap(), b"old");
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, ["out.json"], "only the target remains");
    }

    #[test]
    fn a_committed_file_replaces_the_old_one_and_a_dropped_one_vanishes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.parquet");
        write_bytes(&path, b"old").unwrap();
        let p = PartialFile::reserve(&path);
        std::fs::write(p.path(), b"new").unwrap();
        assert!(p.path().file_name().unwrap().to_string_lossy().starts_with(".t.parquet.partial-"));
        assert_eq!(std::fs::read(&path).unwrap(), b"old", "not visible before commit");
        p.commit().unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        let dropped = PartialFile::create(&dir.path().join("never")).unwrap();
        let tmp = dropped.path().to_path_buf();
        assert!(tmp.exists());
        drop(dropped);
        assert!(!tmp.exists() && !dir.path().join("never").exists());
    }

    #[test]
    fn a_missing_directory_is_an_error_with_the_path() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_bytes(&dir.path().join("no/such/file.csv"), b"x").unwrap_err();
        assert!(e.to_string().contains("no/such/file.csv"), "{e}");
    }
}
