//! `ecowalker calibrate`: fits configuration parameters to targets (summary figures, recordings,
//! the human reference) under hard constraints, with CMA-ES on all cores, every candidate logged to
//! Parquet (resumable, shardable); writes the fitted configuration files and a report with every
//! target before and after, the held-out figures and the identifiability at the optimum.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ecowalker_sweep::Shard;
use ecowalker_sweep::calibration::{self, CalibrateOptions, Report, spec::Calibration};

#[derive(clap::Args)]
pub struct Args {
    /// The calibration spec (JSON; docs/calibration.md; sweeps/calibration/table-iv.json and planted.json are examples).
    #[arg(long, value_name = "FILE.json")]
    spec: PathBuf,
    /// Folder of the log (Parquet), the fitted configurations and the report; a rerun resumes from its log.
    #[arg(long, default_value = "calibration-out", value_name = "DIR")]
    out_dir: PathBuf,
    #[command(flatten)]
    threads: crate::threads::Threads,
    /// Run search I of N independent searches (each with its own seed, the spec's + I), e.g. one
    /// per Slurm array task; not a subset of one search (a sweep's --shard is that).
    #[arg(long, value_name = "I/N")]
    search: Option<String>,
    /// The report as JSON here too (it is always written into --out-dir).
    #[arg(long, value_name = "FILE.json")]
    json: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    let cal = Calibration::read(&a.spec).map_err(|e| crate::bad_input!("{e}"))?;
    let shard = match &a.search {
        Some(s) => Shard::parse(s).map_err(|e| crate::bad_input!("--search {s}: {e}"))?,
        None => Shard::ALL,
    };
    // The per-user copy of the human reference, fetched only for a human target that names no file.
    let default_human = match &cal.spec.targets.human {
        Some(h) if h.data.is_none() => Some(crate::human_arg::fetched_reference()?),
        _ => None,
    };
    let o = CalibrateOptions {
        threads: a.threads.count()?,
        shard,
        out_dir: a.out_dir.clone(),
        program: format!("ecowalker {}", env!("CARGO_PKG_VERSION")),
        default_human,
    };
    let walks_per = calibration::walks::walks_per_candidate(&cal);
    eprintln!(
        "calibrate {}: {} parameters, {} base configurations, up to {} candidates of up to {walks_per} walks of {} s",
        cal.spec.name,
        cal.spec.parameters.len(),
        cal.bases.len(),
        cal.spec.search.candidates,
        cal.spec.protocol.duration_s
    );
    let mut progress = crate::report::BatchProgress::new("candidates");
    let total = cal.spec.search.candidates as u64;
    let report = calibration::calibrate(&cal, &o, &mut |g| {
        progress.update(g.candidates_used as u64, total, || {
            let resumed = if g.resumed > 0 { format!(", {} from the log", g.resumed) } else { String::new() };
            format!(
                "candidates (restart {}, generation {}, best score {:.4}{resumed})",
                g.restart, g.generation, g.best_score
            )
        })
    })
    .map_err(|e| match e {
        ecowalker_sweep::Error::Input(m) => crate::bad_input!("{m}"),
        e => anyhow::Error::new(e),
    })?;
    progress.finish();
    out!("{}", render(&report))?;
    let report_path = a.out_dir.join(format!("{}-report.json", calibration::file_stem(shard)));
    crate::output::write_json(&report_path, &report)?;
    eprintln!("wrote {} ({:.0} s)", report_path.display(), report.wall_time_s);
    for f in &report.fitted_files {
        eprintln!("wrote {} (ecowalker simulate --config {})", f.display(), f.display());
    }
    if let Some(p) = &a.json {
        crate::output::write_json(p, &report).with_context(|| format!("writing {}", p.display()))?;
    }
    Ok(())
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.4}"))
}

/// The report as the command prints it.
pub fn render(r: &Report) -> String {
    use std::fmt::Write;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "calibration {} (search {}): {} candidates, {} restarts{}",
        r.name,
        r.shard,
        r.candidates,
        r.restarts,
        if r.resumed > 0 { format!(", {} resumed from the log", r.resumed) } else { String::new() },
    );
    let _ = writeln!(t, "\n{:<48} {:>12} {:>12} {:>12} {:>12}", "parameter", "low", "high", "before", "fitted");
    for p in &r.parameters {
        let _ = writeln!(t, "{:<48} {:>12.5} {:>12.5} {:>12} {:>12.5}", p.key, p.lo, p.hi, opt(p.before), p.fitted);
    }
    let _ = writeln!(
        t,
        "\n{:<56} {:>9} {:>9} {:>9} {:>7} {:>9} {:>7}",
        "target", "value", "tol", "before", "err/tol", "after", "err/tol"
    );
    let e = |v: Option<f64>, target: f64, tol: f64| v.map_or("-".into(), |v| format!("{:+.2}", (v - target) / tol));
    for x in &r.terms {
        let _ = writeln!(
            t,
            "{:<56} {:>9.4} {:>9.4} {:>9} {:>7} {:>9} {:>7}",
            x.name,
            x.target,
            x.tolerance,
            opt(x.before),
            e(x.before, x.target, x.tolerance),
            opt(x.after),
            e(x.after, x.target, x.tolerance)
        );
    }
    let score = |s: Option<f64>, why: &Option<String>| match (s, why) {
        (Some(s), _) => format!("{s:.4}"),
        (None, Some(w)) => format!("failed: {w}"),
        (None, None) => "-".into(),
    };
    let _ = writeln!(
        t,
        "\nscore (mean squared err/tol, 120 s protocol): before {}, after {} (search: {:.4})",
        score(r.score_before, &r.constraint_before),
        score(r.score_after, &r.constraint_after),
        r.search_score
    );
    if !r.held_out.is_empty() {
        let _ = writeln!(t, "\n{:<12} {:<40} {:>9} {:>9} {:>9}", "held out", "figure", "before", "after", "paper");
        for h in &r.held_out {
            let _ = writeln!(
                t,
                "{:<12} {:<40} {:>9} {:>9} {:>9}",
                h.config,
                h.figure,
                opt(h.before),
                opt(h.after),
                opt(h.paper)
            );
        }
    }
    let id = &r.identifiability;
    let sv: Vec<String> = id.singular_values.iter().map(|s| format!("{s:.3}")).collect();
    let _ = writeln!(t, "\nidentifiability (moves of {} of each box): singular values {}", id.step, sv.join(", "));
    if id.not_pinned.is_empty() {
        let _ = writeln!(
            t,
            "every parameter combination is pinned down (singular values of 1 tolerance per box width or more)"
        );
    } else {
        let _ = writeln!(t, "not pinned down by the targets:");
        for w in &id.not_pinned {
            let _ = writeln!(t, "  {w}");
        }
    }
    if !id.failed_moves.is_empty() {
        let _ = writeln!(t, "moves that broke a walk (left out of the SVD): {}", id.failed_moves.join(", "));
    }
    t
}
