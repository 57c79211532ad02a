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
    #[command(after_help = "Examples:\n  \
        ecowalker simulate                                  # GAS+SOL, 120 s, the table only\n  \
        ecowalker simulate --config sol --out sol.csv --rrd sol.rrd --json sol.json\n  \
        ecowalker simulate --set springs.k_sol_n_per_mm=5 --duration 40 --rerun")]
    Simulate(commands::simulate::Args),
    /// Analyse an existing recording (simulated or from the robot) as the paper's Methods say.
    #[command(after_help = "Examples:\n  \
        ecowalker analyze run.csv                           # the configuration saved beside it\n  \
        ecowalker analyze robot.csv --config sol --transient 10 --json summary.json")]
    Analyze(commands::analyze::Args),
    /// Print steps per second and the real-time factor of the plant and of the closed loop.
    #[command(after_help = "Examples:\n  \
        ecowalker bench\n  \
        ecowalker bench --config sol --repeat 3 --fmu-dir target/fmu")]
    Bench(commands::bench::Args),
    /// Print a configuration as JSON (a starting point for your own file).
    #[command(after_help = "Examples:\n  \
        ecowalker config --config sol > my-robot.json       # edit, then --config my-robot.json\n  \
        ecowalker config --explain                          # every key: value, unit, range, source")]
    Config(commands::config::Args),
    /// Show recordings in Rerun (overlaid, in the paper's colours).
    #[command(after_help = "Examples:\n  \
        ecowalker view run.csv sol.csv                      # spawns a viewer\n  \
        ecowalker view run.csv --out run.rrd                # then: rerun run.rrd\n  \
        ecowalker view run.csv --rerun                      # to a running viewer")]
    View(commands::view::Args),
    /// Package the plant and the controller as FMI 2.0 / 3.0 co-simulation FMUs and an SSP system.
    #[command(after_help = "Examples:\n  \
        ecowalker fmu build                                 # target/fmu/fmi2, fmi3, EcoWalker.ssp\n  \
        ecowalker fmu build --dist dist                     # every artifact, with sums and a README\n  \
        ecowalker fmu cosim --duration 20\n  \
        ecowalker fmu parameters --config tuned.json --component controller")]
    Fmu(commands::fmu::Args),
    /// The robot: run the controller FMU on it through the ODRI master board, a virtual robot that
    /// answers in the board's place, and the robot description (robot.json).
    #[command(subcommand)]
    Bridge(commands::bridge::Command),
    /// Run a parameter sweep (grid, Sobol, Latin hypercube) on all cores, a shard of it, or on Slurm.
    #[command(after_help = "Examples:\n  \
        ecowalker sweep --spec sweeps/stiffness-map.json --out-dir map-out\n  \
        ecowalker sweep status --out-dir map-out\n  \
        ecowalker sweep map --out-dir map-out --png map.png")]
    Sweep(commands::sweep::Args),
    /// Tune the CPG parameters for speed, cost of transport or human-likeness (CMA-ES with restarts).
    #[command(after_help = "Examples:\n  \
        ecowalker tune --config sol --objective speed --out tuned.json\n  \
        ecowalker tune --config gas-sol --objective human-likeness --evals 500 --out human.json")]
    Tune(commands::tune::Args),
    /// Walk each configuration's robustness set: friction 0.5-1.2, perturbed starts, each assumed
    /// parameter -10 %/+10 %, physics steps 0.25 / 1 ms.
    #[command(after_help = "Examples:\n  \
        ecowalker robustness                                # the whole set, 291 walks\n  \
        ecowalker robustness --configs sol --quick --json robustness.json")]
    Robustness(commands::robustness::Args),
    /// Compare the paper's controller (the CPG holds the knee through stance) with a gain schedule
    /// (passive knee flexion initiation) on each configuration: speed, CoT, gait events, momentum
    /// changes, human-likeness and robustness.
    #[command(after_help = "Examples:\n  \
        ecowalker compare                                   # three configurations, 588 walks\n  \
        ecowalker compare --configs sol --quick --json compare.json")]
    Compare(commands::compare::Args),
    /// Print a generated table of the README or the docs (results, Table IV's errors, robustness,
    /// step, tuning, parameters) as Markdown; --check FILE fails when a table of FILE is stale,
    /// --update FILE rewrites them. A maintainer's command: hidden from the help.
    #[command(hide = true)]
    Figures(commands::figures::Args),
    /// Analyse the human reference walk (2D inverse dynamics of one person's markers and force
    /// plate, docs/human.md): its cycle-averaged figures, per-sample CSV and JSON.
    #[command(after_help = "Examples:\n  \
        ecowalker human                                     # fetches the data once, prints its figures\n  \
        ecowalker human --out human.csv --json human.json\n  \
        ecowalker human --fetch                             # only fetch; prints the folder")]
    Human(commands::human::Args),
    /// The gait's stability: Floquet multipliers of its return map on a section at a fixed CPG phase
    /// (with the step checked by halving) and a sampled basin of attraction (PNG, Rerun, JSON).
    #[command(after_help = "Examples:\n  \
        ecowalker stability --config sol --png basin.png\n  \
        ecowalker stability --samples 0 --json multipliers.json    # no basin")]
    Stability(commands::stability::Args),
    /// Fit configuration parameters to targets (Table IV, a recording, the human reference) under
    /// hard constraints, with CMA-ES; a Parquet log (resumable, shardable), the fitted files, a report.
    #[command(after_help = "Examples:\n  \
        ecowalker calibrate --spec sweeps/calibration/planted.json --out-dir planted-out\n  \
        ecowalker calibrate --spec my-robot.json --search 0/4   # one of four independent searches")]
    Calibrate(commands::calibrate::Args),
    /// Print the shell completions of this program (bash, zsh, fish, elvish, powershell).
    #[command(after_help = "Examples:\n  \
        ecowalker completions bash > ~/.local/share/bash-completion/completions/ecowalker")]
    Completions {
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Write the manual pages of this program and of each command into a folder (man pages, roff).
    #[command(after_help = "Examples:\n  \
        ecowalker man --out-dir ~/.local/share/man/man1")]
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
        Command::Bridge(c) => commands::bridge::run(c),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Tune(a) => commands::tune::run(a),
        Command::Robustness(a) => commands::robustness::run(a),
        Command::Compare(a) => commands::compare::run(a),
        Command::Figures(a) => commands::figures::run(a, &<Cli as clap::CommandFactory>::command()),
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
