//! `ecowalker tune`: CMA-ES over the CPG parameters of a configuration (or its knee's low-gain
//! window), for speed, cost of transport or human-likeness; writes the tuned configuration, the log of every walk (Parquet) and a JSON summary.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ecowalker_sweep::tuning::{self, Generation, Objective, TuneOptions};

use crate::config_arg::ConfigArgs;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    config: ConfigArgs,
    /// What to optimise: speed (maximised), cot (total cost of transport, minimised) or
    /// human-likeness (the error against the human reference walk, minimised; docs/human.md).
    #[arg(long, value_enum)]
    objective: ObjectiveArg,
    /// What to search: cpg (the eight Table III parameters) or knee-schedule (the knee's low-gain
    /// window: start 0.40-0.62 and end 0.63-0.90 of its cycle, kp and kd factors 0-1; from the
    /// configuration's own window, e.g. --config passive-knee-flexion).
    #[arg(long, value_enum, default_value = "cpg")]
    parameters: SpaceArg,
    #[command(flatten)]
    human: crate::human_arg::HumanArgs,
    /// Budget of walks (candidates x start states).
    #[arg(long, default_value_t = 2000)]
    evals: usize,
    /// Seed of the search and of its perturbed starts (every command's seeds default to 1).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Start states each candidate walks from (the documented one, then seeded perturbations).
    #[arg(long, default_value_t = 3)]
    starts: usize,
    /// Walk of each candidate, s (the final check uses the configuration's full protocol).
    #[arg(long, default_value_t = 40.0)]
    duration: f64,
    /// Transient removed from each candidate's walk, in seconds.
    #[arg(long, default_value_t = 10.0)]
    transient: f64,
    #[command(flatten)]
    threads: crate::threads::Threads,
    /// The tuned configuration (JSON that `simulate --config` accepts).
    #[arg(long)]
    out: PathBuf,
    /// Log of every walk (default: beside --out, `.log.parquet`).
    #[arg(long)]
    log: Option<PathBuf>,
    /// JSON summary (default: beside --out, `.summary.json`).
    #[arg(long, value_name = "FILE.json")]
    json: Option<PathBuf>,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SpaceArg {
    Cpg,
    KneeSchedule,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum ObjectiveArg {
    Speed,
    Cot,
    HumanLikeness,
}

#[derive(serde::Serialize)]
struct SummaryJson<'a> {
    config: &'a str,
    objective: &'a str,
    parameters: &'a str,
    evals_used: usize,
    restarts: usize,
    wall_s: f64,
    improved: bool,
    paper: &'a tuning::Check,
    tuned: &'a tuning::Check,
    tuned_config: String,
    log: String,
}

pub fn run(a: Args) -> Result<()> {
    let base = a.config.load()?;
    if !(a.duration.is_finite() && a.duration > 0.0 && a.transient >= 0.0 && a.transient < a.duration) {
        return Err(crate::bad_input!("--duration must be positive and --transient within [0, duration)"));
    }
    let objective = match a.objective {
        ObjectiveArg::Speed => Objective::Speed,
        ObjectiveArg::Cot => Objective::Cot,
        ObjectiveArg::HumanLikeness => Objective::HumanLikeness,
    };
    // Only the human-likeness needs the reference, and then it must be there.
    let human = if objective == Objective::HumanLikeness { Some(a.human.require()?) } else { None };
    let options = TuneOptions {
        objective,
        space: match a.parameters {
            SpaceArg::Cpg => tuning::Space::Cpg,
            SpaceArg::KneeSchedule => tuning::Space::KneeSchedule,
        },
        evals: a.evals,
        seed: a.seed,
        starts: a.starts,
        duration_s: a.duration,
        transient_s: a.transient,
        sigma0: 0.15,
        threads: a.threads.count()?,
        program: crate::commands::sweep::program(),
        human,
    };
    let log_path = a.log.clone().unwrap_or_else(|| a.out.with_extension("log.parquet"));
    let summary_path = a.json.clone().unwrap_or_else(|| a.out.with_extension("summary.json"));
    eprintln!(
        "tuning {} for {} with CMA-ES: {} walks of {} s from {} start states",
        base.name,
        objective.name(),
        a.evals,
        a.duration,
        a.starts
    );
    let mut progress = crate::report::BatchProgress::new("walks");
    let result = tuning::tune(&base, &options, &mut |g: &Generation| {
        let best = g.best_objective.map_or("no walk yet".to_string(), |v| format!("best {v:.4}"));
        let status = || format!("walks, restart {}, generation {}: {best}", g.restart, g.generation);
        progress.update(g.evals_used as u64, a.evals as u64, status);
    })?;
    progress.finish();
    result.log.write(&log_path).with_context(|| format!("writing {}", log_path.display()))?;
    crate::output::write_json(&a.out, &result.config)?;
    let summary = SummaryJson {
        config: &base.name,
        objective: objective.name(),
        parameters: options.space.name(),
        evals_used: result.evals_used,
        restarts: result.restarts,
        wall_s: result.wall_s,
        improved: result.improved,
        paper: &result.paper,
        tuned: &result.tuned,
        tuned_config: a.out.display().to_string(),
        log: log_path.display().to_string(),
    };
    crate::output::write_json(&summary_path, &summary)?;

    print_table(&base.name, objective, options.space, &result)?;
    let given = if options.space == tuning::Space::Cpg { "the paper's" } else { "the configuration's" };
    eprintln!(
        "{} walks in {:.0} s ({} restarts); {}; wrote {}, {}, {}",
        result.evals_used,
        result.wall_s,
        result.restarts,
        if result.improved {
            format!("improved on {given} parameters")
        } else {
            format!("did NOT improve on {given} parameters")
        },
        a.out.display(),
        log_path.display(),
        summary_path.display()
    );
    Ok(())
}

/// The paper's and the tuned parameters side by side, and their walks from each start.
fn print_table(name: &str, objective: Objective, space: tuning::Space, result: &tuning::Tuning) -> Result<()> {
    // The CPG's starting values are the paper's; a schedule's are the configuration's own.
    let given = if space == tuning::Space::Cpg { "paper" } else { "given" };
    outln!("{:<34} {given:>10} {:>10}", format!("{} ({})", name, objective.name()), "tuned")?;
    outln!("{:-<56}", "")?;
    for ((key, p), (_, t)) in result.paper.parameters.iter().zip(&result.tuned.parameters) {
        outln!("{:<34} {p:>10.4} {t:>10.4}", key.trim_start_matches("controller."))?;
    }
    let show = |v: Option<f64>| v.map_or("fell".to_string(), |v| format!("{v:.4}"));
    for (k, (p, t)) in result.paper.per_start.iter().zip(&result.tuned.per_start).enumerate() {
        outln!("{:<34} {:>10} {:>10}", format!("{} start {k}", objective.name()), show(*p), show(*t))?;
    }
    outln!(
        "{:<34} {:>10} {:>10}",
        format!("mean {}", objective.name()),
        show(result.paper.mean),
        show(result.tuned.mean)
    )?;
    outln!("{:<34} {:>10} {:>10}", "falls", result.paper.falls, result.tuned.falls)?;
    Ok(())
}
