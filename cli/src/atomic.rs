//! Files written whole or not at all: a temporary file beside the target, renamed when complete.

use std::fs::File;
use std::path::Path;

use anyhow::{Context, Result};

/// Writes the file at `path` through `write`; on any error nothing is left at `path`.
pub fn write_file(path: &Path, write: impl FnOnce(&File) -> Result<()>) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let tmp = tempfile::NamedTempFile::new_in(dir).with_context(|| format!("cannot write in {}", dir.display()))?;
    write(tmp.as_file())?;
    // NamedTempFile creates 0600; a result file is as readable as any other the user creates.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file().set_permissions(std::fs::Permissions::from_mode(0o644))?;
    }
    tmp.persist(path).with_context(|| format!("cannot create {}", path.display()))?;
    Ok(())
}

/// Refuses, as bad input, an output path whose directory does not exist: before a long run, not
/// after it.
pub fn check_output(path: &Path) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(crate::bad_input!("cannot write {}: no directory {}", path.display(), dir.display()));
    }
    Ok(())
}
