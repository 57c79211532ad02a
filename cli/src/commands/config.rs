//! `ecowalker config`: print a configuration, as JSON or as a table of every key with its value,
//! unit, meaning and source.

use std::io::Write;

use anyhow::Result;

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
    let json = serde_json::to_value(&c)?;
    let ranges: std::collections::HashMap<String, (f64, f64)> =
        ecowalker_model::Config::ranges().into_iter().map(|(k, lo, hi)| (k, (lo, hi))).collect();
    writeln!(out, "configuration {}", c.name)?;
    for p in ecowalker_model::parameter_docs::PARAMETERS {
        let value = p.key.split('.').try_fold(&json, |v, part| v.get(part)).map_or("-".into(), |v| v.to_string());
        let unit = ecowalker_model::units::of_config_key(p.key).unwrap_or("");
        let range = match ranges.get(p.key) {
            Some(&(lo, hi)) if hi < f64::MAX && lo > f64::MIN_POSITIVE => format!("[{lo}, {hi}]"),
            Some(&(lo, _)) if lo == f64::MIN_POSITIVE => "> 0".to_string(),
            Some(&(lo, _)) => format!(">= {lo}"),
            None => String::new(),
        };
        writeln!(
            out,
            "{:<44} {:>12} {:<8} {:<14} {} Source: {}.",
            p.key,
            value,
            unit,
            range,
            p.meaning,
            p.source_text()
        )?;
    }
    Ok(())
}
