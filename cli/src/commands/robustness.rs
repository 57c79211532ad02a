//! `ecowalker robustness`: walks each configuration's robustness set (friction 0.5-1.2, seeded
//! perturbed starts, each assumed parameter -10 %/+10 %, physics steps 0.25 / 1 ms), prints how many
//! of each family walk and every case that does not, and writes every case as JSON.

use std::path::PathBuf;

use anyhow::Result;
use ecowalker_model::Config;
use ecowalker_sweep::robustness::{self, Case, CaseResult, Family, SetOptions};
use serde::Serialize;

use crate::config_arg::ConfigArgs;

#[derive(clap::Args)]
pub struct Args {
    /// Configurations (paper names or JSON files), comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "gas-sol,sol,gas")]
    configs: Vec<String>,
    /// Override one parameter of every configuration, e.g. --set contact.stiffness_n_per_m=4e4 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    sets: Vec<String>,
    /// The quick subset (3 frictions, 3 starts, 3 parameters, both steps): what the test suite runs.
    #[arg(long)]
    quick: bool,
    /// Perturbed starts per configuration.
    #[arg(long, default_value_t = 20)]
    starts: usize,
    /// Seed of the perturbed starts.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    threads: crate::threads::Threads,
    /// Print every case, not only those that do not walk.
    #[arg(long)]
    all_cases: bool,
    /// Every case with its overrides and figures, as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
}

#[derive(Serialize)]
struct Report<'a> {
    seed: u64,
    quick: bool,
    configs: Vec<ConfigReport<'a>>,
}

#[derive(Serialize)]
struct ConfigReport<'a> {
    config: String,
    walks: usize,
    cases: usize,
    results: &'a [CaseResult],
}

pub fn run(a: Args) -> Result<()> {
    if a.configs.is_empty() {
        return Err(crate::bad_input!("--configs names no configuration"));
    }
    let options = SetOptions { starts: a.starts, seed: a.seed, quick: a.quick };
    let mut bases = Vec::new();
    for name in &a.configs {
        let base = ConfigArgs { config: Some(name.clone()), sets: a.sets.clone() }.load()?;
        let cases = robustness::cases(&base, &options).map_err(anyhow::Error::msg)?;
        bases.push((base, cases));
    }
    let total: usize = bases.iter().map(|(_, c)| c.len()).sum();
    eprintln!("robustness: {total} walks of the paper's protocol ({} configurations)", bases.len());
    let started = std::time::Instant::now();
    let progress = std::sync::Mutex::new(crate::report::BatchProgress::new("walks"));
    let mut all = Vec::new();
    let mut offset = 0;
    for (base, cases) in &bases {
        let update = |done: usize| {
            let mut p = progress.lock().expect("progress lock");
            p.update((offset + done) as u64, total as u64, || format!("walks ({})", base.name));
        };
        all.push(robustness::run(base, cases, a.threads.count()?, &update).map_err(anyhow::Error::msg)?);
        offset += cases.len();
    }
    progress.into_inner().expect("progress lock").finish();

    print_tables(&bases, &all, a.all_cases)?;
    let walks: usize = all.iter().flatten().filter(|r| r.walks).count();
    eprintln!("{walks} of {total} walk; {:.0} s", started.elapsed().as_secs_f64());
    if let Some(path) = &a.json {
        let report = Report {
            seed: a.seed,
            quick: a.quick,
            configs: bases
                .iter()
                .zip(&all)
                .map(|((base, _), results)| ConfigReport {
                    config: base.name.clone(),
                    walks: results.iter().filter(|r| r.walks).count(),
                    cases: results.len(),
                    results,
                })
                .collect(),
        };
        crate::output::write_json(path, &report)?;
    }
    Ok(())
}

/// The tally per configuration and family, then the cases that do not walk (or, with
/// `all_cases`, every case).
fn print_tables(bases: &[(Config, Vec<Case>)], all: &[Vec<CaseResult>], all_cases: bool) -> Result<()> {
    outln!("{:<10} {:<32} {:>8}", "config", "family", "walk")?;
    outln!("{:-<52}", "")?;
    for ((base, _), results) in bases.iter().zip(all) {
        for family in Family::ALL {
            let (ok, n) = robustness::tally(results, family);
            outln!("{:<10} {:<32} {:>8}", base.name, family.name(), format!("{ok}/{n}"))?;
        }
        let ok = results.iter().filter(|r| r.walks).count();
        outln!("{:<10} {:<32} {:>8}", base.name, "all", format!("{ok}/{}", results.len()))?;
    }
    outln!()?;
    let show = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |v| format!("{v:.d$}"));
    let header = format!(
        "{:<10} {:<60} {:>9} {:>7} {:>6} {:>6} {:>8} {:>9}",
        "config", "case", "outcome", "speed", "CoT", "amp", "scuffs", "MTC [mm]"
    );
    let mut printed_header = false;
    for ((base, _), results) in bases.iter().zip(all) {
        for r in results.iter().filter(|r| all_cases || !r.walks) {
            if !printed_header {
                outln!("{}", if all_cases { "every case:" } else { "cases that do not walk:" })?;
                outln!("{header}")?;
                printed_header = true;
            }
            let outcome = match r.fall_time_s {
                Some(t) => format!("{} {t:.0}s", r.outcome),
                None => r.outcome.to_string(),
            };
            outln!(
                "{:<10} {:<60} {:>9} {:>7} {:>6} {:>6} {:>8} {:>9}",
                base.name,
                r.case.label,
                outcome,
                show(r.speed_mps, 3),
                show(r.cot_total, 2),
                show(r.ankle_power_amplification, 2),
                r.swing_contacts.map_or("-".into(), |n| n.to_string()),
                show(r.min_mid_swing_toe_height_mm, 1),
            )?;
        }
    }
    if !printed_header {
        outln!("every case walks")?;
    }
    Ok(())
}
