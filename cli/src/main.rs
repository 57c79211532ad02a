//! `ecowalker`: the EcoWalker command-line program. A thin layer over the libraries: parse the
//! arguments, run the command, map errors to a message and a non-zero exit code.

#[macro_use]
mod output; // first: its `outln!` and `out!` are for every module below
mod commands;
mod config_arg;
mod exit;
mod human_arg;
mod report;
mod table;
mod threads;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// EcoWalker: simulate the spring-tendon biped, analyse walks, benchmark the model, package it as FMUs.
#[derive(Parser)]
#[command(
    name = "ecowalker",
    version,
    about = "EcoWalker, the spring-tendon biped: simulate and analyse its walks as the paper does, view them in \
             Rerun, package the model and its controller as FMUs, run the controller on the robot, sweep, tune and \
             check the gait's robustness",
    long_about = None,
    after_help = "Exit codes: 0 success (a walk that falls is a result, not a failure), 1 a runtime failure, \
                  2 bad input (arguments, files, configurations), 3 the bridge stopped the robot safely."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Walk the robot (the paper's protocol by default), print the paper-style table, write the recording.
    Simulate(commands::simulate::Args),
    /// Analyse an existing recording (simulated or from the robot) as the paper's Methods say.
    Analyze(commands::analyze::Args),
    /// Print steps per second and the real-time factor of the plant and of the closed loop.
    Bench(commands::bench::Args),
    /// Print a configuration as JSON (a starting point for your own file).
    Config(commands::config::Args),
    /// Show recordings in Rerun (overlaid, in the paper's colours).
    View(commands::view::Args),
    /// Package the plant and the controller as FMI 2.0 / 3.0 co-simulation FMUs and an SSP system.
    Fmu(commands::fmu::Args),
    /// Run the controller FMU on the robot through the ODRI master board (raw Ethernet).
    ///
    /// Tested against the virtual robot only (`ecowalker virtual-robot`), never on hardware yet. For a
    /// first run on the robot: lift it so the feet swing free, set a low current_limit_a (about 1 A)
    /// in robot.json, hold it in the start pose that `ecowalker bridge-robot` prints (the zero-pose
    /// calibration reads every offset there), run a few seconds with --rerun and check that every
    /// joint follows its reference with the right sign; docs/hw-bridge.md lists the steps. Every
    /// failure ends in the safe mode (zero current with damping, then disable) and exit code 3.
    Bridge(commands::bridge::BridgeArgs),
    /// Answer as the robot's master board, over the plant model (to try the bridge without hardware).
    VirtualRobot(commands::bridge::VirtualArgs),
    /// Print the default robot description (robot.json) for `bridge --robot`.
    BridgeRobot(commands::bridge::RobotArgs),
    /// Run a parameter sweep (grid, Sobol, Latin hypercube) on all cores, a shard of it, or on Slurm.
    Sweep(commands::sweep::Args),
    /// Tune the CPG parameters for speed or cost of transport (CMA-ES with restarts).
    Tune(commands::tune::Args),
    /// Walk each configuration's robustness set: friction 0.5-1.2, perturbed starts, each assumed
    /// parameter -10 %/+10 %, physics steps 0.25 / 1 ms.
    Robustness(commands::robustness::Args),
    /// Print a generated table of the README or the docs (results, Table IV's errors, robustness,
    /// step, tuning, parameters) as Markdown; --check FILE fails when a table of FILE is stale,
    /// --update FILE rewrites them.
    Figures(commands::figures::Args),
    /// Analyse the human reference walk (2D inverse dynamics of one person's markers and force
    /// plate, docs/human.md): its cycle-averaged figures, per-sample CSV and JSON.
    Human(commands::human::Args),
    /// The gait's stability: Floquet multipliers of its return map on a section at a fixed CPG phase
    /// (with the step checked by halving) and a sampled basin of attraction (PNG, Rerun, JSON).
    Stability(commands::stability::Args),
    /// Fit configuration parameters to targets (Table IV, a recording, the human reference) under
    /// hard constraints, with CMA-ES; a Parquet log (resumable, shardable), the fitted files, a report.
    Calibrate(commands::calibrate::Args),
    /// Print the shell completions of this program (bash, zsh, fish, elvish, powershell).
    Completions {
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Write the manual pages of this program and of each command into a folder (man pages, roff).
    Man {
        #[arg(long, default_value = "target/man")]
        out_dir: std::path::PathBuf,
    },
}

/// The man pages of the program and every command, into `dir`.
fn man_pages(dir: &std::path::Path) -> anyhow::Result<()> {
    use anyhow::Context;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    clap_mangen::generate_to(<Cli as clap::CommandFactory>::command(), dir)
        .with_context(|| format!("writing the man pages into {}", dir.display()))?;
    eprintln!("man pages in {} (read one with: man {}/ecowalker.1)", dir.display(), dir.display());
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Analyze(a) => commands::analyze::run(a),
        Command::Bench(a) => commands::bench::run(a),
        Command::Config(a) => commands::config::run(a),
        Command::View(a) => commands::view::run(a),
        Command::Fmu(a) => commands::fmu::run(a),
        Command::Bridge(a) => commands::bridge::run_bridge(a),
        Command::VirtualRobot(a) => commands::bridge::run_virtual(a),
        Command::BridgeRobot(a) => commands::bridge::robot_json(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Tune(a) => commands::tune::run(a),
        Command::Robustness(a) => commands::robustness::run(a),
        Command::Figures(a) => commands::figures::run(a),
        Command::Human(a) => commands::human::run(a),
        Command::Stability(a) => commands::stability::run(a),
        Command::Calibrate(a) => commands::calibrate::run(a),
        Command::Completions { shell } => {
            let mut cmd = <Cli as clap::CommandFactory>::command();
            // Into memory first: the generators panic on a write error (a closed pipe).
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut cmd, "ecowalker", &mut script);
            output::bytes(&script).map_err(anyhow::Error::from)
        }
        Command::Man { out_dir } => man_pages(&out_dir),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => exit::report(&e),
    }
}
