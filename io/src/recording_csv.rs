//! Recordings as CSV: a header of column names (units in the names, SI), then one row per sample,
//! every field a number written to the shortest text that reads back to the same `f64`. One
//! format for every writer (simulate's whole files, the bridge's and the virtual robot's rows as
//! they come) and one reader.

use std::io::Write;
use std::path::{Path, PathBuf};

use ecowalker_model::Recording;

use crate::atomic::{self, WriteError};

/// A recording that cannot be read, with where and why.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    #[error("cannot open recording {}: {source}", path.display())]
    Open { path: PathBuf, source: csv::Error },
    #[error("{}: no header: {source}", path.display())]
    Header { path: PathBuf, source: csv::Error },
    #[error("{}: empty header", path.display())]
    EmptyHeader { path: PathBuf },
    #[error("{}: row {row}: {source}", path.display())]
    Row { path: PathBuf, row: usize, source: csv::Error },
    #[error("{}: row {row}, column `{column}`: `{field}` is not a number", path.display())]
    NotANumber { path: PathBuf, row: usize, column: String, field: String },
    #[error("{}: no samples", path.display())]
    NoSamples { path: PathBuf },
}

/// The header line (with its newline).
pub fn header(names: &[String]) -> String {
    format!("{}\n", names.join(","))
}

/// Appends one row (with its newline) to `line`.
pub fn append_row(line: &mut Vec<u8>, values: impl IntoIterator<Item = f64>) {
    let mut buf = ryu::Buffer::new();
    for (i, v) in values.into_iter().enumerate() {
        if i > 0 {
            line.push(b',');
        }
        line.extend_from_slice(buf.format(v).as_bytes());
    }
    line.push(b'\n');
}

/// Writes `rec` to `path`, whole or not at all.
pub fn write(rec: &Recording, path: &Path) -> Result<(), WriteError> {
    atomic::write_with(path, |file| {
        let mut w = std::io::BufWriter::with_capacity(1 << 20, file);
        w.write_all(header(&rec.names).as_bytes())?;
        let mut line = Vec::with_capacity(64 * rec.names.len());
        for row in 0..rec.len() {
            line.clear();
            append_row(&mut line, rec.columns.iter().map(|c| c[row]));
            w.write_all(&line)?;
        }
        w.flush()
    })
}

/// Reads a recording; every field must be a number.
pub fn read(path: &Path) -> Result<Recording, ReadError> {
    let file = std::fs::File::open(path).map_err(|e| ReadError::Open { path: path.to_path_buf(), source: e.into() })?;
    read_from(file, path)
}

/// Reads a recording from `reader`; `path` names it in errors.
pub fn read_from(reader: impl std::io::Read, path: &Path) -> Result<Recording, ReadError> {
    let p = || path.to_path_buf();
    let mut r = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(reader);
    let names: Vec<String> =
        r.headers().map_err(|source| ReadError::Header { path: p(), source })?.iter().map(String::from).collect();
    if names.is_empty() || names.iter().all(|n| n.is_empty()) {
        return Err(ReadError::EmptyHeader { path: p() });
    }
    let mut rec = Recording::with_columns(names);
    for (row, record) in r.records().enumerate() {
        let record = record.map_err(|source| ReadError::Row { path: p(), row: row + 1, source })?;
        for (i, field) in record.iter().enumerate() {
            let v: f64 = field.parse().map_err(|_| ReadError::NotANumber {
                path: p(),
                row: row + 1,
                column: rec.names[i].clone(),
                field: field.to_string(),
            })?;
            rec.columns[i].push(v);
        }
    }
    if rec.is_empty() {
        return Err(ReadError::NoSamples { path: p() });
    }
    Ok(rec)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_recording_reads_back_bit_for_bit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.csv");
        let mut rec = Recording::with_columns(vec!["time_s".into(), "x_m".into()]);
        for (t, x) in [(0.0, 0.1 + 0.2), (1e-3, -1.0 / 3.0), (2e-3, f64::NAN), (3e-3, 1e-300)] {
            rec.columns[0].push(t);
            rec.columns[1].push(x);
        }
        write(&rec, &path).unwrap();
        let back = read(&path).unwrap();
        assert_eq!(back.names, rec.names);
        for (a, b) in back.columns.iter().flatten().zip(rec.columns.iter().flatten()) {
            assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "{a} vs {b}");
        }
    }

    #[test]
    fn a_bad_field_names_its_row_and_column() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.csv");
        std::fs::write(&path, "time_s,x_m\n0,1\n0.001,abc\n").unwrap();
        let e = read(&path).unwrap_err().to_string();
        assert!(e.contains("row 2") && e.contains("`x_m`") && e.contains("`abc`"), "{e}");
        std::fs::write(&path, "time_s,x_m\n").unwrap();
        assert!(read(&path).unwrap_err().to_string().contains("no samples"));
    }
}
