//! `ecowalker stability`: the gait's return map on a section at a fixed phase of the left leg's
//! oscillator, its Floquet multipliers (finite-difference Jacobian over the whole state, the step
//! checked by halving) and a sampled basin of attraction with its picture (PNG, Rerun).
//! docs/stability.md has the method and the equations.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ecowalker_model::stability::{self, Options};
use ecowalker_sweep::basin_sampling::{self, Basin, BasinOptions};
use ecowalker_sweep::stability_study::Report;
use serde::Serialize;

use crate::config_arg::ConfigArgs;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    config: ConfigArgs,
    /// The section: the left oscillator's phase, cycles in [0, 1) (0: the left hip's reference at
    /// its most flexed).
    #[arg(long, default_value_t = 0.0, value_name = "CYCLES")]
    section_phase_cycles: f64,
    /// Walked before the analysis, in seconds (the start-up ramp and the approach to the gait).
    #[arg(long, default_value_t = 60.0, value_name = "SECONDS")]
    transient: f64,
    /// The finite differences' step, a fraction of each coordinate's unit (1 rad, 0.1 m, 10 rad/s, 1 m/s).
    #[arg(long, default_value_t = 1e-6)]
    step: f64,
    /// Perturbations of the basin's Sobol set (0: no basin).
    #[arg(long, default_value_t = 256)]
    samples: usize,
    /// Points per axis of the basin picture's push x phase grid (0: no picture).
    #[arg(long, default_value_t = 21)]
    grid: usize,
    /// The basin's box: pushes up to +-this, m/s.
    #[arg(long, default_value_t = 0.4, value_name = "M_PER_S")]
    push_mps: f64,
    /// The basin's box: phase jumps up to +-this, cycles.
    #[arg(long, default_value_t = 0.25, value_name = "CYCLES")]
    phase_cycles: f64,
    /// The basin's box: both ankles bent by up to +-this, deg.
    #[arg(long, default_value_t = 10.0, value_name = "DEG")]
    ankle_deg: f64,
    /// Cycles within which a perturbed gait must return.
    #[arg(long, default_value_t = 20)]
    cycles: usize,
    /// Returned: within this of the gait on the section (largest coordinate, in the units of --step).
    #[arg(long, default_value_t = 0.02)]
    tolerance: f64,
    /// Seed of the basin's Sobol set.
    #[arg(long, default_value_t = 1)]
    seed: u32,
    /// Take the multipliers of the configuration with its encoders' rounding (a staircase map that a
    /// finite difference cannot linearise: for docs/stability.md's scan), not with ideal encoders.
    #[arg(long)]
    with_encoders: bool,
    #[command(flatten)]
    threads: crate::threads::Threads,
    /// The whole analysis as JSON: every multiplier, every perturbation and its fate.
    #[arg(long, value_name = "FILE.json")]
    json: Option<PathBuf>,
    /// The basin's picture (push x phase grid).
    #[arg(long, value_name = "FILE.png")]
    png: Option<PathBuf>,
    /// The basin's picture in Rerun (the PNG and the grid's cells to hover over); needs --png.
    #[arg(long, value_name = "FILE.rrd", requires = "png")]
    rrd: Option<PathBuf>,
}

#[derive(Serialize)]
struct Output<'a> {
    #[serde(flatten)]
    report: &'a Report,
    wall_time_s: f64,
}

pub fn run(a: Args) -> Result<()> {
    let config = a.config.load()?;
    let options = Options {
        section_phase_cycles: a.section_phase_cycles,
        transient_s: a.transient,
        step: a.step,
        ..Options::default()
    };
    let basin_options = BasinOptions {
        push_mps: a.push_mps,
        phase_cycles: a.phase_cycles,
        ankle_deg: a.ankle_deg,
        samples: a.samples,
        grid: a.grid,
        cycles: a.cycles,
        tolerance: a.tolerance,
        seed: a.seed,
    };
    basin_options.check().map_err(|e| crate::bad_input!("{e}"))?;
    stability::check(&options).map_err(|e| crate::bad_input!("{e}"))?;
    if a.png.is_some() && a.grid == 0 {
        return Err(crate::bad_input!("--png draws the basin's grid: --grid must be 2 or more"));
    }
    let started = std::time::Instant::now();
    eprintln!("stability: {} walked for {} s, then settled on the section", config.name, a.transient);
    let progress = std::sync::Mutex::new(crate::report::BatchProgress::new("perturbed walks"));
    let update = |done: usize, total: usize| {
        progress.lock().expect("progress lock").update(done as u64, total as u64, || "perturbed walks".into())
    };
    let report = ecowalker_sweep::stability_study::analyse(
        &config,
        a.with_encoders,
        &options,
        &basin_options,
        a.threads.count()?,
        &update,
    )
    .map_err(anyhow::Error::msg)?;
    progress.into_inner().expect("progress lock").finish();
    let wall_time_s = started.elapsed().as_secs_f64();
    print(&report)?;
    if let (Some(png), Some(b)) = (&a.png, &report.basin) {
        let map = basin_sampling::grid_map(b).expect("a grid was asked for");
        let title = format!("{}: basin of the gait (ankles unmoved; x: fell or no return)", report.config);
        ecowalker_sweep::heatmap::draw_png(std::slice::from_ref(&map), &title, png)
            .with_context(|| format!("drawing {}", png.display()))?;
        eprintln!("wrote {}", png.display());
        if let Some(rrd) = &a.rrd {
            let bytes = std::fs::read(png).with_context(|| format!("reading {}", png.display()))?;
            ecowalker_viewer::sweep_map::save(&[map], &bytes, &title, rrd)?;
            eprintln!("wrote {} (open it with: rerun {})", rrd.display(), rrd.display());
        }
    }
    if let Some(path) = &a.json {
        crate::output::write_json(path, &Output { report: &report, wall_time_s })?;
    }
    eprintln!("{wall_time_s:.1} s");
    Ok(())
}

fn print(r: &Report) -> Result<()> {
    out!("{}", render(r))?;
    Ok(())
}

/// The command's table of `r`, as it prints it (the README shows it, generated).
pub fn render(r: &Report) -> String {
    use std::fmt::Write;
    let mut t = String::new();
    let mut outln = |line: String| {
        let _ = writeln!(t, "{line}");
    };
    outln(format!(
        "stability of {} (section: the left oscillator at phase {:.3} cycles)",
        r.config, r.options.section_phase_cycles
    ));
    if let Some(why) = &r.no_gait {
        outln(format!("no gait to analyse: {why}"));
        return t;
    }
    let mut row = |name: &str, value: String| outln(format!("{name:<22} {value}"));
    if let Some(s) = &r.stability {
        row("return time", format!("{:.4} s", s.return_time_s));
        if s.periodic {
            row("periodic", format!("yes (states on the section agree to {:.0e})", s.spread));
        } else {
            row(
                "periodic",
                format!(
                    "NO: the states on the section of {} returns differ by up to {:.2e} (scaled units): no fixed point, no multipliers",
                    r.options.sample_cycles + 1,
                    s.spread
                ),
            );
        }
        if let Some(f) = &s.floquet {
            let verdict = if f.largest_modulus < 1.0 { "stable" } else { "UNSTABLE" };
            row(
                "largest multiplier",
                format!(
                    "|{}| = {:.4} ({verdict}; {} encoders; step {:.0e}: half of it changes it by {:.2} %)",
                    complex(f.multipliers[0].re, f.multipliers[0].im),
                    f.largest_modulus,
                    if r.with_encoders { "rounding" } else { "ideal" },
                    f.step,
                    100.0 * f.halving_change
                ),
            );
            let words: Vec<String> = f.largest_direction.iter().map(|(n, c)| format!("{n} ({c:.2})")).collect();
            row("its direction", words.join(", "));
            let top: Vec<String> = f.multipliers.iter().take(6).map(|m| format!("{:.3}", m.modulus)).collect();
            row("largest moduli", top.join(", "));
        }
        row(
            "Lyapunov multiplier",
            format!(
                "{:.4} per return (neighbouring strides {})",
                s.lyapunov_multiplier,
                if s.lyapunov_multiplier < 1.0 { "draw together" } else { "draw APART" }
            ),
        );
    }
    if let Some(b) = &r.basin {
        for (name, value) in basin_rows(b) {
            row(name, value);
        }
    }
    t
}

/// The basin's rows of the table: the fraction that returned, the box, the grid.
fn basin_rows(b: &Basin) -> Vec<(&'static str, String)> {
    let mut rows = Vec::new();
    let (returned, fell, away) = basin_sampling::tally(b);
    let o = &b.options;
    rows.push((
        "basin",
        format!(
            "{:.0} % ({returned} of {} returned within {} cycles, {fell} fell, {away} did not return)",
            100.0 * b.fraction,
            b.samples.len(),
            o.cycles
        ),
    ));
    rows.push((
        "  of the box",
        format!(
            "push +-{} m/s, phase +-{} cycles, ankles +-{} deg (Sobol, seed {}); tolerance {}",
            o.push_mps, o.phase_cycles, o.ankle_deg, o.seed, o.tolerance
        ),
    ));
    if !b.grid.is_empty() {
        let back = b.grid.iter().filter(|t| t.fate.returned()).count();
        rows.push(("  grid push x phase", format!("{back} of {} returned", b.grid.len())));
    }
    rows
}

fn complex(re: f64, im: f64) -> String {
    if im == 0.0 { format!("{re:.4}") } else { format!("{re:.4}{:+.4}i", im) }
}
