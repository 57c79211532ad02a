//! The bridge's recording, off the real-time thread: the 1 kHz loop copies one fixed-size row per
//! cycle into a preallocated lock-free ring ([`crossbeam_queue::ArrayQueue`]) and never waits; a
//! writer thread at normal priority drains it into the CSV, keeps every row in memory and hands the
//! rows to the live view. A full ring drops the row and counts it; a failed write (a full disk) is
//! reported to the loop through a flag, which ends the walk in the safe mode.

use std::fs::File;
use std::io::Write;
use std::path::Path;
use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crossbeam_queue::ArrayQueue;
use ecowalker_io::recording_csv;
use ecowalker_model::Recording;

/// The most columns a row can have (time, encoder-only sensors, six per motor, totals).
pub const MAX_COLUMNS: usize = 64;

/// One recorded row, fixed size so that the loop copies it without allocating.
#[derive(Clone, Copy)]
pub struct Row {
    len: usize,
    values: [f64; MAX_COLUMNS],
}

impl Row {
    pub fn new() -> Row {
        Row { len: 0, values: [0.0; MAX_COLUMNS] }
    }
    pub fn clear(&mut self) {
        self.len = 0;
    }
    pub fn push(&mut self, v: f64) {
        // The column count is checked against MAX_COLUMNS when the recorder starts.
        self.values[self.len] = v;
        self.len += 1;
    }
    pub fn extend<const N: usize>(&mut self, vs: [f64; N]) {
        for v in vs {
            self.push(v);
        }
    }
    pub fn extend_from_slice(&mut self, vs: &[f64]) {
        for &v in vs {
            self.push(v);
        }
    }
    pub fn values(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

impl Default for Row {
    fn default() -> Self {
        Row::new()
    }
}

/// What the writer thread and the loop share.
struct Shared {
    ring: ArrayQueue<Row>,
    /// Set by the loop when it has pushed its last row.
    closed: AtomicBool,
    /// Set by the writer when the file can no longer be written; the reason beside it.
    failed: AtomicBool,
    failure: Mutex<Option<String>>,
}

impl Shared {
    fn failure(&self) -> Option<String> {
        self.failure.lock().unwrap_or_else(|p| p.into_inner()).clone()
    }
}

/// The loop's end of the recorder.
pub struct Recorder {
    shared: Arc<Shared>,
    /// Rows the ring had no room for.
    pub overflow_rows: u64,
}

/// What the writer did, when the recorder is closed.
pub struct Written {
    /// Every row the loop handed over (also those the file could not take).
    pub recording: Recording,
    /// Rows in the CSV file (complete lines).
    pub rows_in_file: u64,
    /// Why the file stopped taking rows, if it did.
    pub error: Option<String>,
}

/// The writer thread's state.
pub struct Writer {
    shared: Arc<Shared>,
    file: Option<(File, String)>,
    /// Bytes of complete rows known to be in the file.
    bytes_ok: u64,
    rows_in_file: u64,
    memory: Recording,
    line: Vec<u8>,
}

/// A recorder for rows of `columns`, with room for `ring_rows` rows in flight and `total_rows` in
/// memory, writing the CSV at `path` if given (its header is written now, so a path that cannot be
/// written fails before the robot moves).
pub fn create(
    path: Option<&Path>,
    columns: &[String],
    ring_rows: usize,
    total_rows: usize,
) -> std::io::Result<(Recorder, Writer)> {
    if columns.len() > MAX_COLUMNS {
        return Err(std::io::Error::other(format!(
            "a recorded row has {} columns, at most {MAX_COLUMNS} fit",
            columns.len()
        )));
    }
    let (file, bytes_ok) = match path {
        Some(p) => {
            let mut f = File::create(p).map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", p.display())))?;
            let header = recording_csv::header(columns);
            f.write_all(header.as_bytes())
                .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", p.display())))?;
            (Some((f, p.display().to_string())), header.len() as u64)
        }
        None => (None, 0),
    };
    let shared = Arc::new(Shared {
        ring: ArrayQueue::new(ring_rows.max(1)),
        closed: AtomicBool::new(false),
        failed: AtomicBool::new(false),
        failure: Mutex::new(None),
    });
    let mut memory = Recording::with_columns(columns.to_vec());
    memory.reserve(total_rows);
    let writer =
        Writer { shared: shared.clone(), file, bytes_ok, rows_in_file: 0, memory, line: Vec::with_capacity(1 << 16) };
    Ok((Recorder { shared, overflow_rows: 0 }, writer))
}

impl Recorder {
    /// Hands `row` to the writer; never waits (a full ring drops the row and counts it).
    pub fn push(&mut self, row: &Row) {
        if self.shared.ring.push(*row).is_err() {
            self.overflow_rows += 1;
        }
    }
    /// Why the recording failed, if it has (cheap: one atomic load until it has).
    pub fn failure(&self) -> Option<String> {
        if !self.shared.failed.load(Ordering::Acquire) {
            return None;
        }
        self.shared.failure()
    }
    /// No more rows: the writer drains the ring and stops.
    pub fn close(&self) {
        self.shared.closed.store(true, Ordering::Release);
    }
}

impl Writer {
    /// Drains the ring until the loop closes it, writing the file after every batch and calling
    /// `observe` with every row so far about every `observe_every`.
    pub fn run(mut self, observe_every: Duration, observe: &mut dyn FnMut(&Recording)) -> Written {
        let mut last_observed = Instant::now();
        loop {
            // Read `closed` before draining: a row pushed before the close is then always drained.
            let closed = self.shared.closed.load(Ordering::Acquire);
            let mut got = 0usize;
            while let Some(row) = self.shared.ring.pop() {
                self.take(&row);
                got += 1;
            }
            if got > 0 {
                self.write_batch();
            }
            if last_observed.elapsed() >= observe_every || (closed && got > 0) {
                observe(&self.memory);
                last_observed = Instant::now();
            }
            if closed {
                break;
            }
            if got == 0 {
                std::thread::sleep(Duration::from_millis(2));
            }
        }
        observe(&self.memory);
        let error = self.shared.failure();
        Written { recording: self.memory, rows_in_file: self.rows_in_file, error }
    }

    fn take(&mut self, row: &Row) {
        for (c, &v) in self.memory.columns.iter_mut().zip(row.values()) {
            c.push(v);
        }
        if self.file.is_some() {
            recording_csv::append_row(&mut self.line, row.values().iter().copied());
        }
    }

    /// Writes the batch of complete rows; on a failure the file is cut back to its last complete row
    /// (a full disk leaves a readable CSV) and the failure is flagged for the loop.
    fn write_batch(&mut self) {
        let Some((file, name)) = self.file.as_mut() else { return };
        let rows = self.line.iter().filter(|&&b| b == b'\n').count() as u64;
        match file.write_all(&self.line) {
            Ok(()) => {
                self.bytes_ok += self.line.len() as u64;
                self.rows_in_file += rows;
            }
            Err(e) => {
                let cut = file.set_len(self.bytes_ok);
                let mut why = format!("writing {name} failed after {} rows: {e}", self.rows_in_file);
                if let Err(c) = cut {
                    why.push_str(&format!(" (and cutting it back to its last complete row failed: {c})"));
                }
                *self.shared.failure.lock().unwrap_or_else(|p| p.into_inner()) = Some(why);
                self.shared.failed.store(true, Ordering::Release);
                self.file = None;
            }
        }
        self.line.clear();
    }
}
