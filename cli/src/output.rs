//! What a command writes: standard output, and JSON files. Every line a command prints goes through `outln!` / `out!`, which return the
//! write's error instead of panicking as `println!` does when the reader has gone (`ecowalker sweep
//! status DIR | head`): the command returns it, and `exit::report` ends such a run quietly with 0.

use std::fmt;
use std::io::{self, Write};

/// `outln!("{x}")?`: a line on standard output, or the error of writing it.
macro_rules! outln {
    () => {
        $crate::output::write(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::output::write(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// `out!("{x}")?`: text on standard output without a line end, or the error of writing it.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::output::write(format_args!($($arg)*))
    };
}

pub fn write(args: fmt::Arguments) -> io::Result<()> {
    let mut stdout = io::stdout().lock();
    stdout.write_fmt(args)?;
    stdout.flush()
}

/// Bytes on standard output (a generated file's text), or the error of writing them.
pub fn bytes(b: &[u8]) -> io::Result<()> {
    let mut stdout = io::stdout().lock();
    stdout.write_all(b)?;
    stdout.flush()
}

/// Writes a JSON file whole or not at all (the summaries, reports and saved specs of every command).
pub fn write_json(path: &std::path::Path, value: &impl serde::Serialize) -> anyhow::Result<()> {
    Ok(ecowalker_io::atomic::write_with(path, |file| Ok(serde_json::to_writer_pretty(file, value)?))?)
}
