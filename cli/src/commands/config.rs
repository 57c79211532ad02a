//! `ecowalker config`: print a configuration.

use anyhow::Result;

use crate::config_arg::ConfigArgs;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub config: ConfigArgs,
}

pub fn run(args: Args) -> Result<()> {
    let c = args.config.load()?;
    println!("{}", serde_json::to_string_pretty(&c)?);
    Ok(())
}
