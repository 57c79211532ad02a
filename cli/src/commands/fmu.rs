//! `ecowalker fmu build|description`: package the plant and the controller as FMUs (FMI 2.0 and
//! 3.0) and an SSP system, or print a modelDescription.xml.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Subcommand, ValueEnum};
use ecowalker_fmu::description::{Standard, model_description};
use ecowalker_fmu::package::{self, Library};
use ecowalker_fmu::platform::Platform;
use ecowalker_fmu_host::cosim;
use ecowalker_model::simulate::Outcome;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub command: FmuCommand,
}

#[derive(Subcommand)]
pub enum FmuCommand {
    /// Write fmi2/ and fmi3/ EcoWalkerPlant.fmu and EcoWalkerController.fmu, and EcoWalker.ssp.
    ///
    /// Each FMU carries this machine's library and every --platform-lib given, under one
    /// modelDescription.xml; scripts/build-fmu-platforms.sh builds the Windows and ARM libraries
    /// and prints the --platform-lib arguments.
    #[command(after_help = "Examples:\n  \
        ecowalker fmu build\n  \
        ecowalker fmu build --dist dist $(scripts/build-fmu-platforms.sh | sed 's/^/--platform-lib /')")]
    Build {
        /// Output directory.
        #[arg(long, value_name = "DIR", default_value = "target/fmu")]
        out_dir: PathBuf,
        /// Write the downloadable set into DIR instead: the four FMUs, the SSP, a README for FMU
        /// users, the closed loop in fmpy, and the SHA-256 sums of every file.
        #[arg(long, value_name = "DIR", conflicts_with = "out_dir")]
        dist: Option<PathBuf>,
        /// Refuse to write FMUs without all three platforms (Linux x86-64, Windows x86-64, Linux aarch64).
        #[arg(long)]
        require_all_platforms: bool,
        /// This machine's FMU shared library (default: the one built into this program).
        #[arg(long, value_name = "FILE")]
        lib: Option<PathBuf>,
        /// Another platform's library, as PLATFORM=PATH (x86_64-windows, aarch64-linux; or
        /// x86_64-linux in place of --lib). Repeatable. FMI 2.0 has no ARM platform: its FMUs
        /// carry the x86-64 ones only.
        #[arg(long = "platform-lib", value_name = "PLATFORM=PATH", value_parser = parse_platform_lib)]
        platform_libs: Vec<(Platform, PathBuf)>,
    },
    /// Co-simulate a controller FMU and a plant FMU (FMI 2.0 or 3.0) with the Rust `fmi` importer:
    /// the closed loop of `simulate`, through the FMUs; writes the same recording, table and summary.
    #[command(after_help = "Examples:\n  \
        ecowalker fmu cosim --duration 20\n  \
        ecowalker fmu cosim --plant target/fmu/fmi3/EcoWalkerPlant.fmu \\\n      \
        --controller target/fmu/fmi3/EcoWalkerController.fmu --config sol --out sol-fmu.csv")]
    Cosim(CosimArgs),
    /// Print the parameter values that make an FMU run a configuration, as JSON (name: value).
    ///
    /// For a configuration file (a tuned one, say) in a tool of your own: `configuration`, every
    /// configuration key the FMU has, and for the plant its start pose (`start.*`, the CPG's
    /// references at the file's initial phases). Set them before initialisation and the loop is the
    /// one `simulate --config FILE` walks.
    #[command(
        after_help = "Example:\n  ecowalker fmu parameters --config sweeps/tuned/tuned-sol-speed.json --component controller"
    )]
    Parameters {
        #[command(flatten)]
        config: crate::config_arg::ConfigArgs,
        #[arg(long, value_enum, default_value_t = Which::Plant)]
        component: Which,
    },
    /// Print a component's modelDescription.xml (the root modelDescription.xml is the plant's FMI 2.0 one).
    #[command(after_help = "Example:\n  ecowalker fmu description --component controller --fmi 3")]
    Description {
        #[arg(long, value_enum, default_value_t = Which::Plant)]
        component: Which,
        /// FMI major version: 2 or 3.
        #[arg(long, default_value_t = 2)]
        fmi: u8,
    },
}

#[derive(clap::Args)]
pub struct CosimArgs {
    /// The plant FMU.
    #[arg(long, default_value = "target/fmu/fmi2/EcoWalkerPlant.fmu")]
    plant: PathBuf,
    /// The controller FMU.
    #[arg(long, default_value = "target/fmu/fmi2/EcoWalkerController.fmu")]
    controller: PathBuf,
    /// The configuration both FMUs are set to, key by key (each read back and checked).
    #[command(flatten)]
    config: crate::config_arg::ConfigArgs,
    /// Walk duration, s.
    #[arg(long, default_value_t = 120.0)]
    duration: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Recording to write (the columns of `simulate`).
    #[arg(long, default_value = "cosim.csv")]
    out: PathBuf,
    /// Do not write the recording.
    #[arg(long, conflicts_with = "out")]
    no_recording: bool,
    /// JSON summary to write.
    #[arg(long, value_name = "FILE.json")]
    json: Option<PathBuf>,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Which {
    Plant,
    Controller,
}

fn parse_platform_lib(arg: &str) -> Result<(Platform, PathBuf), String> {
    let names = || Platform::ALL.map(Platform::name).join(", ");
    let (name, path) = arg.split_once('=').ok_or_else(|| format!("expected PLATFORM=PATH (platforms: {})", names()))?;
    let platform = Platform::parse(name).ok_or_else(|| format!("unknown platform {name} (platforms: {})", names()))?;
    let path = PathBuf::from(path);
    if !path.is_file() {
        return Err(format!("{}: no such file", path.display()));
    }
    Ok((platform, path))
}

/// The FMU library of the build that made this program, built into it (see cli/build.rs): so an
/// installed `ecowalker` packages FMUs wherever it is. `None` where the build made no library
/// where cargo puts it (`cargo check`, or a build folder laid out otherwise): then one next to the
/// program is used.
const BUILT_IN_LIBRARY: Option<&[u8]> = ecowalker_embed::embedded_file!("ECOWALKER_FMU_CDYLIB");

/// This machine's library: the one built into the program, else one next to it.
fn default_library(host: Platform) -> Result<Library> {
    if let Some(bytes) = BUILT_IN_LIBRARY {
        return Ok(Library::from_bytes(host, bytes.to_vec(), Path::new("the library built into ecowalker"))?);
    }
    let exe = std::env::current_exe().context("cannot locate this program")?;
    let dir = exe.parent().context("program has no directory")?;
    for candidate in [dir.join("libecowalker_fmu.so"), dir.join("deps/libecowalker_fmu.so")] {
        if candidate.is_file() {
            return Ok(Library::read(host, &candidate)?);
        }
    }
    bail!("this program was built without the FMU library and none is next to {} (pass --lib)", exe.display())
}

pub fn run(args: Args) -> Result<()> {
    match args.command {
        FmuCommand::Build { out_dir, dist, require_all_platforms, lib, platform_libs } => {
            build(out_dir, dist, require_all_platforms, lib, platform_libs)
        }
        FmuCommand::Cosim(a) => cosim(a),
        FmuCommand::Parameters { config, component } => parameters(config, component),
        FmuCommand::Description { component, fmi } => {
            let standard = match fmi {
                2 => Standard::Fmi2,
                3 => Standard::Fmi3,
                other => return Err(crate::bad_input!("--fmi must be 2 or 3, got {other}")),
            };
            let [plant, controller] = ecowalker_fmu::components();
            let c = match component {
                Which::Plant => plant,
                Which::Controller => controller,
            };
            out!("{}", model_description(&c, standard))?;
            Ok(())
        }
    }
}

/// `fmu build`: the FMUs (or the downloadable set) from this machine's library and the others given.
fn build(
    out_dir: PathBuf,
    dist: Option<PathBuf>,
    require_all_platforms: bool,
    lib: Option<PathBuf>,
    mut platform_libs: Vec<(Platform, PathBuf)>,
) -> Result<()> {
    let host = Platform::host().context("this machine's platform has no FMU binary folder")?;
    let host_given = platform_libs.iter().any(|(p, _)| *p == host);
    let mut libraries = Vec::new();
    match lib {
        Some(_) if host_given => {
            return Err(crate::bad_input!(
                "--lib and --platform-lib {}=... both give this machine's library",
                host.name()
            ));
        }
        Some(l) if !l.is_file() => {
            return Err(crate::bad_input!("--lib {}: no such file (the FMU shared library)", l.display()));
        }
        Some(l) => platform_libs.push((host, l)),
        None if !host_given => libraries.push(default_library(host)?),
        None => {}
    }
    for (platform, path) in &platform_libs {
        libraries.push(Library::read(*platform, path)?);
    }
    let mut platforms: Vec<&str> = libraries.iter().map(|l| l.platform.name()).collect();
    platforms.sort();
    let missing: Vec<&str> = Platform::ALL.iter().map(|p| p.name()).filter(|p| !platforms.contains(p)).collect();
    if require_all_platforms && !missing.is_empty() {
        return Err(crate::bad_input!(
            "--require-all-platforms: no library for {} (scripts/build-fmu-platforms.sh builds them; pass each \
             as --platform-lib PLATFORM=PATH)",
            missing.join(", ")
        ));
    }
    let written = match &dist {
        Some(dir) => ecowalker_fmu::dist::write(libraries, dir)?,
        None => package::build_all(libraries, &out_dir)?,
    };
    outln!("platforms: {}", platforms.join(", "))?;
    for path in written {
        outln!("wrote {}", path.display())?;
    }
    Ok(())
}

/// `fmu parameters`: the parameter values that run `config` on a component, as JSON.
fn parameters(config: crate::config_arg::ConfigArgs, component: Which) -> Result<()> {
    let config = config.load()?;
    let [plant, controller] = ecowalker_fmu::components();
    let c = match component {
        Which::Plant => plant,
        Which::Controller => controller,
    };
    let index = ecowalker_fmu_host::configure::configuration_index(&config);
    let start = ecowalker_fmu_host::configure::start_pose(&config);
    let mut out = serde_json::Map::new();
    for v in c.variables.iter().filter(|v| v.causality == ecowalker_fmu::variables::Causality::Parameter) {
        let value = if v.name == "configuration" {
            Some(serde_json::Value::from(index))
        } else if let Some((_, deg)) = start.iter().find(|(n, _)| *n == v.name) {
            Some(serde_json::Value::from(*deg))
        } else {
            ecowalker_model::keys::find::<ecowalker_model::Config>(&v.name).ok().map(|k| k.json_value(&config))
        };
        // Fault injection and the like are no configuration's.
        if let Some(value) = value {
            out.insert(v.name.clone(), value);
        }
    }
    out!("{}", serde_json::to_string_pretty(&out)?)?;
    Ok(())
}

fn cosim(a: CosimArgs) -> Result<()> {
    if !(a.duration.is_finite() && a.duration > 0.0) {
        return Err(crate::bad_input!("--duration must be a positive number of seconds, got {}", a.duration));
    }
    if !(a.step.is_finite() && a.step > 0.0 && a.step <= a.duration) {
        return Err(crate::bad_input!("--step must be positive and at most the duration, got {}", a.step));
    }
    let config = a.config.load()?;
    let spec = cosim::CosimSpec {
        config: config.clone(),
        duration_s: a.duration,
        step_s: a.step,
        fall_height_m: config.protocol.fall_hip_height_m,
        // Without a CSV, the columns the analysis reads: the summary is still written.
        record: if a.no_recording {
            ecowalker_model::analysis::read_columns()
        } else {
            ecowalker_model::recording::channels::all()
        },
    };
    let bar = crate::report::seconds_bar(a.duration, format!("co-simulating {} through the FMUs", config.name));
    let run = cosim::run(&a.plant, &a.controller, &spec, &mut |t| bar.set_position(t as u64))?;
    bar.finish_and_clear();
    eprintln!(
        "co-simulated {:.1} s of {} in {:.2} s wall ({:.0}x real time, Rust `fmi` importer){}",
        run.simulated_s,
        config.name,
        run.wall_s,
        run.simulated_s / run.wall_s,
        run.fell_at.map_or(String::new(), |t| format!(": FELL at t = {t:.3} s"))
    );
    if !a.no_recording {
        crate::report::write_recording(&run.recording, &config, &a.out)?;
    }
    let outcome = match run.fell_at {
        Some(t) => Outcome::Fell { t, hip_height: f64::NAN },
        None => Outcome::Walked,
    };
    // No gait is a result, reported in the table and the JSON, not an error.
    let _gait = crate::report::analyse(
        &config,
        &run.recording,
        &outcome,
        run.simulated_s,
        None,
        a.json.as_deref(),
        &crate::human_arg::Human::Off,
    )?;
    Ok(())
}
