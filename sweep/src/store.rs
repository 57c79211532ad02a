//! A sweep's folder: one Parquet file per finished shard (`shard-0002-of-0008.parquet`), and, while a
//! shard runs, its finished points in small files under `.progress/` (hidden from pandas, polars
//! and pyarrow, which skip dot-names). A point is in exactly one file; a rerun computes only the
//! points that no file of the same spec holds.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::error::StoreError;
use crate::evaluate::{Evaluation, METRICS};
use crate::parquet_table::{Cell, Kind, Table};
use crate::sweep_spec::Sweep;

pub const PROGRESS_DIR: &str = ".progress";
pub const POINT_ID: &str = "point_id";
pub const OUTCOME: &str = "outcome";
pub const WALL_TIME: &str = "wall_time_s";

/// Which part of the points a run computes: ids with `id % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// `I/N`, 0 <= I < N (Slurm's `$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT` for `--array=0-(N-1)`).
    pub fn parse(text: &str) -> Result<Shard, String> {
        let (i, n) = text.split_once('/').ok_or_else(|| format!("`{text}`: expected I/N, e.g. 0/4"))?;
        let index: u64 = i.trim().parse().map_err(|_| format!("`{text}`: `{i}` is not a whole number"))?;
        let count: u64 = n.trim().parse().map_err(|_| format!("`{text}`: `{n}` is not a whole number"))?;
        if count == 0 || index >= count {
            return Err(format!("`{text}`: needs 0 <= I < N"));
        }
        Ok(Shard { index, count })
    }

    pub fn contains(&self, id: u64) -> bool {
        id % self.count == self.index
    }

    pub fn ids(&self, total: u64) -> impl Iterator<Item = u64> + '_ {
        (self.index..total).step_by(self.count as usize)
    }

    pub fn file_name(&self) -> String {
        format!("shard-{:04}-of-{:04}.parquet", self.index, self.count)
    }

    fn chunk_prefix(&self) -> String {
        format!("shard-{:04}-of-{:04}-", self.index, self.count)
    }
}

/// The columns of a sweep's files.
pub fn columns(sweep: &Sweep) -> Vec<(String, Kind)> {
    let mut c = vec![(POINT_ID.to_string(), Kind::Int)];
    c.extend(sweep.parameters.iter().map(|p| (p.clone(), Kind::Float)));
    c.push((OUTCOME.into(), Kind::Text));
    c.push(("fall_time_s".into(), Kind::OptFloat));
    c.push(("simulated_s".into(), Kind::Float));
    c.push(("cycles".into(), Kind::Int));
    c.extend(METRICS.iter().map(|(name, _)| (name.to_string(), Kind::OptFloat)));
    c.push(("analysis_error".into(), Kind::OptText));
    c.push((WALL_TIME.into(), Kind::Float));
    c
}

/// One point's row.
pub fn row(sweep: &Sweep, id: u64, e: &Evaluation) -> Vec<Cell> {
    let mut r = vec![Cell::Int(id as i64)];
    r.extend(sweep.values(id).iter().map(|&v| Cell::Float(v)));
    r.push(Cell::Text(e.outcome.name().into()));
    r.push(Cell::OptFloat(e.fall_time_s));
    r.push(Cell::Float(e.simulated_s));
    r.push(Cell::Int(e.summary.as_ref().map_or(0, |s| s.cycles as i64)));
    r.extend(METRICS.iter().map(|(_, f)| Cell::OptFloat(e.summary.as_ref().map(f))));
    r.push(Cell::OptText(e.analysis_error.clone()));
    r.push(Cell::Float(e.wall_time_s));
    r
}

/// File metadata: what produced the file.
pub fn metadata(sweep: &Sweep, shard: Shard, program: &str) -> Vec<(String, String)> {
    vec![
        ("ecowalker.spec_hash".into(), sweep.hash.clone()),
        ("ecowalker.program".into(), program.into()),
        ("ecowalker.seed".into(), sweep.seed().to_string()),
        ("ecowalker.sweep".into(), sweep.name.clone()),
        ("ecowalker.shard".into(), format!("{}/{}", shard.index, shard.count)),
        ("ecowalker.points".into(), sweep.len().to_string()),
        ("ecowalker.parameters".into(), serde_json::to_string(&sweep.parameters).unwrap_or_default()),
        ("ecowalker.base_config".into(), serde_json::to_string(&sweep.base).unwrap_or_default()),
    ]
}

/// One result file of a sweep's folder.
#[derive(Debug)]
pub struct ResultFile {
    pub path: PathBuf,
    pub table: Table,
}

impl ResultFile {
    /// The point ids it holds.
    pub fn ids(&self) -> impl Iterator<Item = u64> + '_ {
        self.table.rows.iter().filter_map(|r| point_id(r))
    }
}

/// What a sweep folder holds for one spec: every file, read once.
#[derive(Debug, Default)]
pub struct Contents {
    /// Finished shard files and progress files.
    pub files: Vec<ResultFile>,
    pub done: BTreeSet<u64>,
}

fn point_id(row: &[Cell]) -> Option<u64> {
    if let Cell::Int(i) = row[0] { Some(i as u64) } else { None }
}

/// Sorts rows by point id and drops repeats (a crash between folding progress into a shard file and
/// removing it leaves a point twice).
fn sort_by_id(rows: &mut Vec<Vec<Cell>>) {
    rows.sort_by_key(|r| point_id(r).unwrap_or(u64::MAX));
    rows.dedup_by_key(|r| point_id(r).unwrap_or(u64::MAX));
}

/// Reads every result file under `dir` (missing folder = nothing done). A file of another spec, or
/// with other columns, is an error: results of two specs never mix in one folder.
pub fn scan(dir: &Path, sweep: &Sweep) -> Result<Contents, StoreError> {
    let mut contents = Contents::default();
    let expected = columns(sweep);
    for folder in [dir.to_path_buf(), dir.join(PROGRESS_DIR)] {
        let entries = match std::fs::read_dir(&folder) {
            Ok(e) => e,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
            Err(e) => return Err(StoreError::io(&folder, e)),
        };
        let mut paths: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
                name.ends_with(".parquet") && !name.starts_with('.')
            })
            .collect();
        paths.sort();
        for path in paths {
            let table = match Table::read(&path) {
                Ok(t) => t,
                // Another shard running in the same folder folded its progress file away meanwhile.
                Err(_) if !path.exists() => continue,
                Err(e) => return Err(e),
            };
            let hash = table.meta("ecowalker.spec_hash").unwrap_or("none");
            if hash != sweep.hash {
                return Err(StoreError::format(
                    &path,
                    format!(
                        "holds results of another spec (hash {hash}, this spec {}); use another --out folder",
                        sweep.hash
                    ),
                ));
            }
            if table.columns != expected {
                return Err(StoreError::format(&path, "its columns differ from this spec's"));
            }
            let file = ResultFile { path, table };
            contents.done.extend(file.ids());
            contents.files.push(file);
        }
    }
    Ok(contents)
}

/// Path of the next progress file of `shard`.
pub fn chunk_path(dir: &Path, shard: Shard, first_id: u64) -> PathBuf {
    dir.join(PROGRESS_DIR).join(format!("{}{first_id:09}.parquet", shard.chunk_prefix()))
}

/// Folds the progress files of `shard` into its shard file (rows sorted by id), then removes them.
/// Progress rows that a shard file already holds (a crash between the rename and the removal) are dropped.
pub fn finish_shard(dir: &Path, sweep: &Sweep, shard: Shard, program: &str) -> Result<Option<PathBuf>, StoreError> {
    let contents = scan(dir, sweep)?;
    let progress = dir.join(PROGRESS_DIR);
    let final_path = dir.join(shard.file_name());
    let prefix = shard.chunk_prefix();
    let (finals, chunks): (Vec<&ResultFile>, Vec<&ResultFile>) =
        contents.files.iter().partition(|f| f.path.parent() == Some(dir));
    let chunks: Vec<&ResultFile> = chunks
        .into_iter()
        .filter(|f| f.path.parent() == Some(progress.as_path()))
        .filter(|f| f.path.file_name().is_some_and(|n| n.to_string_lossy().starts_with(&prefix)))
        .collect();
    if chunks.is_empty() {
        return Ok(None);
    }
    let finished: BTreeSet<u64> = finals.iter().flat_map(|f| f.ids()).collect();
    let mut table = Table::new(columns(sweep), metadata(sweep, shard, program));
    if let Some(own) = finals.iter().find(|f| f.path == final_path) {
        table.rows = own.table.rows.clone();
    }
    for chunk in &chunks {
        let new = chunk.table.rows.iter().filter(|r| point_id(r).is_some_and(|id| !finished.contains(&id)));
        table.rows.extend(new.cloned());
    }
    sort_by_id(&mut table.rows);
    table.write(&final_path)?;
    for chunk in chunks {
        std::fs::remove_file(&chunk.path).map_err(|e| StoreError::io(&chunk.path, e))?;
    }
    // `.progress/` stays: other shards may be writing into it.
    Ok(Some(final_path))
}

/// Every row of a sweep's folder, sorted by point id (finished and in-progress files).
pub fn read_all(dir: &Path, sweep: &Sweep) -> Result<Table, StoreError> {
    let contents = scan(dir, sweep)?;
    let mut table = Table::new(columns(sweep), Vec::new());
    for file in contents.files {
        if table.metadata.is_empty() {
            table.metadata = file.table.metadata;
        }
        table.rows.extend(file.table.rows);
    }
    sort_by_id(&mut table.rows);
    Ok(table)
}
