//! `ecowalker fmu build|description`: package the plant and the controller as FMUs (FMI 2.0 and
//! 3.0) and an SSP system, or print a modelDescription.xml.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Subcommand, ValueEnum};
use ecowalker_fmu::description::{Standard, model_description};
use ecowalker_fmu::package;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub command: FmuCommand,
}

#[derive(Subcommand)]
pub enum FmuCommand {
    /// Write fmi2/ and fmi3/ EcoWalkerPlant.fmu and EcoWalkerController.fmu, and EcoWalker.ssp.
    Build {
        /// Output directory.
        #[arg(long, default_value = "target/fmu")]
        out_dir: PathBuf,
        /// The FMU shared library to package (default: libecowalker_fmu.so next to this program,
        /// which `cargo build --release` makes).
        #[arg(long)]
        lib: Option<PathBuf>,
    },
    /// Print a component's modelDescription.xml (the root modelDescription.xml is the plant's FMI 2.0 one).
    Description {
        #[arg(long, value_enum, default_value_t = Which::Plant)]
        component: Which,
        /// FMI major version: 2 or 3.
        #[arg(long, default_value_t = 2)]
        fmi: u8,
    },
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Which {
    Plant,
    Controller,
}

fn default_library() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("cannot locate this program")?;
    let dir = exe.parent().context("program has no directory")?;
    // `cargo test` puts test binaries in deps/, next to the library's own copy.
    for candidate in [dir.join("libecowalker_fmu.so"), dir.join("deps/libecowalker_fmu.so")] {
        if candidate.is_file() {
            return Ok(candidate);
        }
    }
    bail!(
        "no libecowalker_fmu.so next to {} (build it with `cargo build --release -p ecowalker-fmu`, or pass --lib)",
        exe.display()
    )
}

pub fn run(args: Args) -> Result<()> {
    match args.command {
        FmuCommand::Build { out_dir, lib } => {
            let lib = match lib {
                Some(l) => l,
                None => default_library()?,
            };
            let written = package::build_all(&lib, &out_dir)?;
            for path in written {
                println!("wrote {}", path.display());
            }
            Ok(())
        }
        FmuCommand::Description { component, fmi } => {
            let standard = match fmi {
                2 => Standard::Fmi2,
                3 => Standard::Fmi3,
                other => bail!("--fmi must be 2 or 3, got {other}"),
            };
            let [plant, controller] = ecowalker_fmu::components();
            let c = match component {
                Which::Plant => plant,
                Which::Controller => controller,
            };
            print!("{}", model_description(&c, standard));
            Ok(())
        }
    }
}
