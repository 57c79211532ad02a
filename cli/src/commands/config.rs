//! `ecowalker config`: print a configuration, as JSON or as a table of every key with its value,
//! unit, meaning and source.

use std::io::Write;

use anyhow::Result;
use ecowalker_model::{Config, keys};

use crate::config_arg::ConfigArgs;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub config: ConfigArgs,
    /// Print a table instead of JSON: every key with its value, unit, meaning and source (paper,
    /// derived or assumed; docs/parameters.md), and the range it must lie in.
    #[arg(long)]
    pub explain: bool,
}

pub fn run(args: Args) -> Result<()> {
    let c = args.config.load()?;
    // Written, not printed: a reader that stops early (`| head`) ends the output, never a panic.
    let mut out = std::io::stdout().lock();
    if !args.explain {
        writeln!(out, "{}", serde_json::to_string_pretty(&c)?)?;
        return Ok(());
    }
    writeln!(out, "configuration {}", c.name)?;
    for k in keys::all::<Config>() {
        writeln!(
            out,
            "{:<44} {:>12} {:<8} {:<14} {} Source: {}.",
            k.path,
            k.value_text(&c),
            k.unit().unwrap_or(""),
            k.range_text(),
            k.meaning(),
            k.origin.text()
        )?;
    }
    Ok(())
}
