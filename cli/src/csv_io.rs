//! Recordings as CSV files: a header of column names with units, one row per sample.
//! Files are written to a temporary name and renamed when complete, so nothing half-written remains.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use ecowalker_model::Recording;

/// Writes `rec` to `path` atomically.
pub fn write(rec: &Recording, path: &Path) -> Result<()> {
    crate::atomic::write_file(path, |file| {
        let mut w = std::io::BufWriter::with_capacity(1 << 20, file);
        writeln!(w, "{}", rec.names.join(","))?;
        let mut buf = ryu::Buffer::new();
        let mut line = Vec::with_capacity(64 * rec.names.len());
        for row in 0..rec.len() {
            line.clear();
            for (i, col) in rec.columns.iter().enumerate() {
                if i > 0 {
                    line.push(b',');
                }
                line.extend_from_slice(buf.format(col[row]).as_bytes());
            }
            line.push(b'\n');
            w.write_all(&line)?;
        }
        w.flush()?;
        Ok(())
    })
}

/// Reads a recording; every field must be a number.
pub fn read(path: &Path) -> Result<Recording> {
    // Whatever is wrong with a recording the user gave is bad input.
    read_any(path).map_err(|e| crate::bad_input!("{e:#}"))
}

fn read_any(path: &Path) -> Result<Recording> {
    let mut r = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| crate::bad_input!("cannot open recording {}: {e}", path.display()))?;
    let names: Vec<String> =
        r.headers().with_context(|| format!("{}: no header", path.display()))?.iter().map(String::from).collect();
    if names.is_empty() || names.iter().all(|n| n.is_empty()) {
        return Err(crate::bad_input!("{}: empty header", path.display()));
    }
    let mut rec = Recording::with_columns(names);
    for (row, record) in r.records().enumerate() {
        let record = record.with_context(|| format!("{}: row {}", path.display(), row + 1))?;
        for (i, field) in record.iter().enumerate() {
            let v: f64 = field.parse().with_context(|| {
                format!("{}: row {}, column `{}`: `{field}` is not a number", path.display(), row + 1, rec.names[i])
            })?;
            rec.columns[i].push(v);
        }
    }
    if rec.is_empty() {
        return Err(crate::bad_input!("{}: no samples", path.display()));
    }
    Ok(rec)
}
