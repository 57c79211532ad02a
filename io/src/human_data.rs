//! The human reference walk's raw data: GaitAnalysisToolKit's `rawdata.txt` (a header line starting
//! with `%`, then one whitespace-separated row per sample: time in s, x and y of six sagittal markers
//! in m, and the force plate's Fx, Fy in N and Mz in N m; `NaN` where a marker was not seen).
//! [`crate::human_fetch`] downloads it from PyPI; docs/human.md says what it is.

use std::path::{Path, PathBuf};

use ecowalker_model::human::{self, HumanDataError, HumanReference, InverseDynamics, MarkerWalk};

/// The raw data's file name in that folder.
pub const RAW_DATA: &str = "rawdata.txt";
/// The body mass of the toolkit's subject, kg (its test.m: subject 7 of the study the data come
/// from, 67.2 kg; the file itself does not say).
pub const TOOLKIT_SUBJECT_MASS_KG: f64 = 67.2;
/// Columns of a row: time, 6 markers x 2, force plate x 3.
const COLUMNS: usize = 16;

/// A data file that cannot be read, with where and why.
#[derive(Debug, thiserror::Error)]
pub enum HumanFileError {
    #[error(
        "cannot read the human reference {} (`ecowalker human --fetch` fetches it; or pass its rawdata.txt)",
        path.display()
    )]
    Open { path: PathBuf, source: std::io::Error },
    #[error("{}: line {line}: {COLUMNS} columns expected (time, 6 markers' x and y, Fx, Fy, Mz), found {found}", path.display())]
    Columns { path: PathBuf, line: usize, found: usize },
    #[error("{}: line {line}, column {column}: `{field}` is not a number", path.display())]
    NotANumber { path: PathBuf, line: usize, column: usize, field: String },
    #[error("{}: no samples", path.display())]
    NoSamples { path: PathBuf },
    #[error("{}: {source}", path.display())]
    Analysis { path: PathBuf, source: HumanDataError },
}

/// Reads a `rawdata.txt` and averages its cycles into the human reference (markers and force plate
/// low-pass filtered at `cutoff_hz`; `human::CUTOFF_HZ` is the default).
pub fn load_reference(path: &Path, body_mass_kg: f64, cutoff_hz: f64) -> Result<HumanReference, HumanFileError> {
    Ok(analyse(path, body_mass_kg, cutoff_hz)?.1)
}

/// As [`load_reference`], with the per-sample inverse dynamics it averaged.
pub fn analyse(
    path: &Path,
    body_mass_kg: f64,
    cutoff_hz: f64,
) -> Result<(InverseDynamics, HumanReference), HumanFileError> {
    let walk = read(path, body_mass_kg)?;
    let analysis = |source| HumanFileError::Analysis { path: path.into(), source };
    let id = human::inverse_dynamics(&walk, cutoff_hz, &human::Anthropometry::WINTER).map_err(analysis)?;
    let source = format!(
        "one person's treadmill walk, {} kg, filtered at {} Hz (GaitAnalysisToolKit 0.2.0 test data, {})",
        body_mass_kg,
        cutoff_hz,
        path.display()
    );
    let reference = human::reference(&id, body_mass_kg, &source).map_err(analysis)?;
    Ok((id, reference))
}

/// Reads a `rawdata.txt` of a subject of `body_mass_kg`.
pub fn read(path: &Path, body_mass_kg: f64) -> Result<MarkerWalk, HumanFileError> {
    let text = std::fs::read_to_string(path).map_err(|source| HumanFileError::Open { path: path.into(), source })?;
    parse(&text, path, body_mass_kg)
}

/// Parses the text of a `rawdata.txt` (`path` only names it in errors).
pub fn parse(text: &str, path: &Path, body_mass_kg: f64) -> Result<MarkerWalk, HumanFileError> {
    let mut walk = MarkerWalk { time_s: Vec::new(), markers: Default::default(), plate: Vec::new(), body_mass_kg };
    for (i, line) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = line.trim();
        if line.is_empty() || line.starts_with('%') {
            continue;
        }
        let fields: Vec<&str> = line.split_whitespace().collect();
        if fields.len() != COLUMNS {
            return Err(HumanFileError::Columns { path: path.into(), line: line_no, found: fields.len() });
        }
        let mut v = [0.0; COLUMNS];
        for (c, f) in fields.iter().enumerate() {
            v[c] = f.parse::<f64>().map_err(|_| HumanFileError::NotANumber {
                path: path.into(),
                line: line_no,
                column: c + 1,
                field: f.to_string(),
            })?;
        }
        walk.time_s.push(v[0]);
        for (m, marker) in walk.markers.iter_mut().enumerate() {
            marker.push([v[1 + 2 * m], v[2 + 2 * m]]);
        }
        walk.plate.push([v[13], v[14], v[15]]);
    }
    if walk.time_s.is_empty() {
        return Err(HumanFileError::NoSamples { path: path.into() });
    }
    Ok(walk)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_and_missing_markers() {
        let text = "% TimeStamp\tRSHO.PosX ...\n7.00\t1\t2\t3\t4\t5\t6\tNaN \tNaN \t9\t10\t11\t12\t-1.5\t 2.5\t3\n";
        let w = parse(text, Path::new("x"), 70.0).unwrap();
        assert_eq!(w.time_s, vec![7.0]);
        assert_eq!(w.markers[0], vec![[1.0, 2.0]]);
        assert!(w.markers[3][0][0].is_nan());
        assert_eq!(w.plate, vec![[-1.5, 2.5, 3.0]]);
    }

    #[test]
    fn bad_rows_say_where() {
        let e = parse("1 2 3\n", Path::new("d.txt"), 70.0).unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("found 3"), "{e}");
        let row = "7 1 2 3 4 5 6 7 8 9 10 11 12 13 x 15";
        let e = parse(row, Path::new("d.txt"), 70.0).unwrap_err().to_string();
        assert!(e.contains("column 15") && e.contains("`x`"), "{e}");
    }
}
