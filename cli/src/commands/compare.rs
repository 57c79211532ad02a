//! `ecowalker compare`: the paper's controller (active knee flexion) against a gain schedule
//! (passive knee flexion initiation by default) on each paper configuration, side by side: speed,
//! CoT, amplification, the gait events, the step-to-step transition's momentum changes,
//! human-likeness and the robustness cases that walk. The same table is in docs/results.md.

use std::path::PathBuf;

use anyhow::Result;
use ecowalker_model::analysis::Summary;
use ecowalker_model::presets;
use ecowalker_sweep::robustness::SetOptions;
use ecowalker_sweep::schedule_comparison::{self, Comparison, Options};
use serde::Serialize;

use crate::human_arg::{Human, HumanArgs};

#[derive(clap::Args)]
pub struct Args {
    /// Paper configurations, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "gas-sol,sol,gas")]
    configs: Vec<String>,
    /// The built-in gain schedule to compare with the paper's controller.
    #[arg(long, default_value = "passive-knee-flexion")]
    schedule: String,
    /// Each arm's robustness set in its quick subset (what the test suite runs).
    #[arg(long)]
    quick: bool,
    #[command(flatten)]
    threads: crate::threads::Threads,
    #[command(flatten)]
    human: HumanArgs,
    /// Every arm's summary and robustness, as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
}

#[derive(Serialize)]
struct Report<'a> {
    schedule: &'a str,
    quick: bool,
    comparisons: &'a [Comparison],
}

pub fn run(a: Args) -> Result<()> {
    if a.configs.is_empty() {
        return Err(crate::bad_input!("--configs names no configuration"));
    }
    for c in &a.configs {
        if !presets::PRESET_NAMES.contains(&c.as_str()) {
            return Err(crate::bad_input!("--configs: `{c}` is not a paper configuration (gas-sol, sol, gas)"));
        }
    }
    if presets::schedule_json(&a.schedule).is_none() {
        return Err(crate::bad_input!(
            "--schedule: `{}` is not a built-in gain schedule (known: {})",
            a.schedule,
            presets::SCHEDULE_NAMES.join(", ")
        ));
    }
    let human = a.human.load()?;
    if let Human::Missing(why) = &human {
        eprintln!("human reference {why}");
    }
    let options = Options {
        configs: a.configs.clone(),
        schedule: a.schedule.clone(),
        robustness: SetOptions { quick: a.quick, ..SetOptions::default() },
        threads: a.threads.count()?,
    };
    let total = schedule_comparison::walks(&options).map_err(anyhow::Error::msg)?;
    eprintln!("compare: the paper's controller and {} on {}: {total} walks", a.schedule, a.configs.join(", "));
    let progress = std::sync::Mutex::new(crate::report::BatchProgress::new("walks"));
    let update = |done: usize| {
        progress.lock().expect("progress lock").update(done as u64, total as u64, || "walks".to_string());
    };
    let comparisons = schedule_comparison::compare(&options, human.reference(), &update).map_err(anyhow::Error::msg)?;
    progress.into_inner().expect("progress lock").finish();
    print(&comparisons)?;
    if let Some(path) = &a.json {
        crate::output::write_json(path, &Report { schedule: &a.schedule, quick: a.quick, comparisons: &comparisons })?;
    }
    Ok(())
}

/// A figure of the comparison: its name, how to read it off a summary, its digits.
type Figure = (&'static str, fn(&Summary) -> Option<f64>, usize);

/// The figures of the comparison, in the table's order.
pub const FIGURES: [Figure; 14] = [
    ("walking speed [m/s]", |s| Some(s.speed_mps), 3),
    ("total positive-power CoT", |s| Some(s.cot_total), 2),
    ("ankle power amplification", |s| Some(s.ankle_power_amplification), 2),
    ("knee motor power [W]", |s| Some(s.legs.iter().map(|l| l.knee_motor_power_w).sum()), 2),
    ("knee flexion at push-off start [deg]", |s| Some(s.knee_at_push_off_start_deg), 1),
    ("ankle DF as the knee starts flexing [deg]", |s| Some(s.ankle_at_knee_flexion_start_deg), 1),
    ("ankle plantarflexion onset [% cycle]", |s| Some(s.ankle_plantarflexion_onset_percent), 0),
    ("knee flexion onset [% cycle]", |s| Some(s.knee_flexion_onset_percent), 0),
    ("toe-off [% cycle]", |s| Some(s.toe_off_percent), 1),
    ("other foot's touch-down [% cycle]", |s| Some(s.other_touch_down_percent), 1),
    ("double support [% cycle] (< 0: none)", |s| s.step_transition.map(|t| t.double_support_percent), 1),
    ("trailing leg momentum change [kg m/s]", |s| s.step_transition.map(|t| t.trailing_leg_momentum_change_kg_mps), 3),
    ("robot momentum change [kg m/s]", |s| s.step_transition.map(|t| t.com_momentum_change_kg_mps), 3),
    ("human-likeness error (0: human)", |s| s.human_likeness.map(|h| h.error), 3),
];

/// The table's cells: a header row (configuration and controller), then one row per figure and
/// the robustness row.
pub fn cells(comparisons: &[Comparison]) -> Vec<Vec<String>> {
    let arms = || comparisons.iter().flat_map(|c| [&c.active, &c.passive]);
    let mut header = vec![String::new()];
    for c in comparisons {
        let name = c.configuration.to_uppercase().replace('-', "+");
        header.push(format!("{name} active"));
        header.push(format!("{name} passive"));
    }
    let mut rows = vec![header];
    for (name, get, digits) in FIGURES {
        let mut row = vec![name.to_string()];
        for arm in arms() {
            row.push(match (&arm.summary, arm.fall_time_s) {
                (Some(s), _) => get(s).map_or("-".into(), |v| format!("{v:.digits$}")),
                (None, Some(t)) => format!("{} at {t:.0} s", arm.outcome),
                (None, None) => arm.outcome.replace('_', " "),
            });
        }
        rows.push(row);
    }
    let mut row = vec!["robustness cases that walk".to_string()];
    row.extend(arms().map(|a| format!("{}/{}", a.robustness_walks, a.robustness_cases)));
    rows.push(row);
    rows
}

fn print(comparisons: &[Comparison]) -> Result<()> {
    let rows = cells(comparisons);
    for (i, row) in rows.iter().enumerate() {
        let mut line = format!("{:<42}", row[0]);
        for cell in &row[1..] {
            line.push_str(&format!(" {cell:>17}"));
        }
        outln!("{}", line.trim_end())?;
        if i == 0 {
            outln!("{:-<1$}", "", 42 + 18 * (row.len() - 1))?;
        }
    }
    for c in comparisons {
        for arm in [&c.active, &c.passive] {
            if !arm.robustness_failures.is_empty() {
                outln!("{}: not walking: {}", arm.config, arm.robustness_failures.join("; "))?;
            }
        }
    }
    Ok(())
}
