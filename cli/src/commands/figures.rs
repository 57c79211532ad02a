//! `ecowalker figures`: the figure tables the README and the docs show, regenerated from the model.
//! A Markdown file carries each generated table between two marker lines naming it
//! (`<!-- figures:results begin ... -->` ... `<!-- figures:results end -->`); `--check FILE` fails
//! (exit 1) when any of FILE's tables is not what the model gives now, `--update FILE` rewrites them.

mod calibration_example;
mod commands_table;
mod first_run;
mod human_table;
mod knee_flexion_table;
mod paper_walks;
mod predictions;
mod results;
mod robot_drawing;
mod robustness_table;
mod stability_tables;
mod step;
mod stiffness_map;
mod tuning_table;

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};

/// The generated tables, by the name their markers carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Table {
    /// The three paper configurations' walks beside the paper's Table IV (three 120 s walks).
    Results,
    /// Table IV's 15 numbers with the model's errors (the same three walks).
    #[value(name = "table-iv")]
    PaperErrors,
    /// Every figure the paper states for the three walks beside the model's, fitted or predicted
    /// (the same three walks).
    Predictions,
    /// The search that chose the defaults (sweeps/calibration/twin-rocker-sym.json of the Markdown
    /// file's repository) at the defaults: identifiability and the values on a bound (about 140
    /// walks of 40 s).
    #[value(name = "defaults-fit")]
    DefaultsFit,
    /// The robustness set of the three paper configurations (`ecowalker robustness`, 291 walks).
    Robustness,
    /// Active against passive knee flexion initiation on the three paper configurations (`ecowalker
    /// compare` with the full robustness sets, 588 walks; the human reference is fetched on first use).
    #[value(name = "knee-flexion")]
    KneeFlexion,
    /// GAS+SOL's knee schedule tuned for CoT (sweeps/tuned/tuned-gas-sol-knee-schedule-cot.json of
    /// the Markdown file's repository) beside the built-in schedule and the paper's controller, with
    /// their robustness sets (about 300 walks).
    #[value(name = "knee-schedule-tuning")]
    KneeScheduleTuning,
    /// The three paper configurations at 1, 0.5, 0.25 and 0.125 ms physics steps (12 walks).
    Step,
    /// The SOL-GAS stiffness map of sweeps/stiffness-map.json (of the Markdown file's repository) summarised
    /// (441 walks).
    StiffnessMap,
    /// Every configuration key with its values, source and meaning (docs/parameters.md).
    Parameters,
    /// The tuned configurations of sweeps/tuned/ (of the Markdown file's repository) walked now beside the
    /// paper's CPG, with how many perturbed starts they walk from (about 130 walks).
    Tuning,
    /// The paper's three configurations and the human-likeness tuned file against the human
    /// reference walk (4 walks; the reference is fetched on first use).
    Human,
    /// The paper's three configurations' stability (`ecowalker stability`: multipliers, Lyapunov
    /// multiplier, basin of 256 perturbations; about 800 short walks).
    Stability,
    /// What `ecowalker stability --config sol` prints (about 700 short walks).
    #[value(name = "stability-example")]
    StabilityExample,
    /// What `ecowalker calibrate` prints for the planted problem of sweeps/calibration/ (of the
    /// Markdown file's repository; about 260 walks of 40 s).
    #[value(name = "calibration-example")]
    CalibrationExample,
    /// The beginning of what the README's main job prints (one 120 s walk).
    #[value(name = "first-run")]
    FirstRun,
    /// Every command and its options, from the command-line definition (docs/cli.md).
    Commands,
    /// The labelled drawing of the robot (SVG, docs/img/robot.svg) from the model's geometry; not a
    /// table: print it with --table and compare (a test does).
    #[value(name = "robot-drawing")]
    RobotDrawing,
}

impl Table {
    /// The name its markers carry: its command-line name (`--table`).
    fn name(self) -> String {
        use clap::ValueEnum;
        self.to_possible_value().map_or(String::new(), |v| v.get_name().to_string())
    }

    /// The table, for a Markdown file of the repository `root` (the tables of sweeps read
    /// `root/sweeps/`, the human table the data fetched into `root/target/`).
    fn generate(self, root: &Path, cli: &clap::Command) -> Result<String> {
        match self {
            Table::Results => results::table(),
            Table::PaperErrors => results::table_iv(),
            Table::Predictions => predictions::table(),
            Table::DefaultsFit => predictions::defaults_fit(root),
            Table::Robustness => robustness_table::table(),
            Table::KneeFlexion => knee_flexion_table::table(),
            Table::KneeScheduleTuning => knee_flexion_table::tuned(root),
            Table::Step => step::table(),
            Table::StiffnessMap => stiffness_map::table(root),
            Table::Parameters => parameters_table(),
            Table::Tuning => tuning_table::table(&root.join("sweeps/tuned")),
            Table::Human => human_table::table(root),
            Table::Stability => stability_tables::table(),
            Table::StabilityExample => stability_tables::example(),
            Table::CalibrationExample => calibration_example::example(root),
            Table::FirstRun => first_run::sample(),
            Table::Commands => Ok(commands_table::list(cli)),
            Table::RobotDrawing => robot_drawing::svg(),
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The table to print (without --check or --update).
    #[arg(long, value_enum, default_value = "results")]
    table: Table,
    /// Fail (exit 1, with the difference) when a table of FILE is not the one the model gives now.
    #[arg(long, value_name = "FILE", conflicts_with = "update", num_args = 1..)]
    check: Vec<PathBuf>,
    /// Rewrite FILE's tables (between their markers) with the ones the model gives now.
    #[arg(long, value_name = "FILE", num_args = 1..)]
    update: Vec<PathBuf>,
}

/// Prints or updates the tables; `cli` is the program's command tree (for the commands' table).
pub fn run(args: Args, cli: &clap::Command) -> Result<()> {
    if args.check.is_empty() && args.update.is_empty() {
        out!("{}", args.table.generate(Path::new("."), cli)?)?;
        return Ok(());
    }
    let mut stale = Vec::new();
    for path in args.check.iter().chain(&args.update) {
        let mut text = read(path)?;
        for (table, range) in sections(&text, path)?.into_iter().rev() {
            let now = table.generate(repository(ecowalker_io::atomic::directory_of(path)), cli)?;
            let committed = &text[range.clone()];
            if committed.trim_end() == now.trim_end() {
                eprintln!("{}: the {} table is up to date", path.display(), table.name());
            } else if args.update.is_empty() {
                stale.push(format!(
                    "the {} table in {} is stale; regenerate it with `ecowalker figures --update {}`\n\
                     committed:\n{committed}\nnow:\n{now}",
                    table.name(),
                    path.display(),
                    path.display()
                ));
            } else {
                text.replace_range(range, &now);
                eprintln!("{}: wrote the {} table", path.display(), table.name());
            }
        }
        if !args.update.is_empty() {
            ecowalker_io::atomic::write_bytes(path, text.as_bytes())?;
        }
    }
    if !stale.is_empty() {
        bail!("{}", stale.join("\n"));
    }
    Ok(())
}

/// The repository of a Markdown file in `dir` (the README's folder, or docs/ in it): the first of
/// `dir` and its parents that holds `sweeps/`.
fn repository(dir: &Path) -> &Path {
    dir.ancestors().find(|d| d.join("sweeps").is_dir()).unwrap_or(dir)
}

fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| crate::bad_input!("cannot read {}: {e}", path.display()))
}

/// The generated tables of `text`, in order, with the byte range of each one's rows (between its
/// marker lines, without them).
fn sections(text: &str, path: &Path) -> Result<Vec<(Table, std::ops::Range<usize>)>> {
    let mut out = Vec::new();
    let mut at = 0;
    while let Some(found) = text[at..].find("<!-- figures:") {
        let start = at + found;
        let name: String = text[start + 13..].chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '-').collect();
        let Some(table) = <Table as clap::ValueEnum>::value_variants().iter().copied().find(|t| t.name() == name)
        else {
            return Err(crate::bad_input!("{}: unknown generated table `{name}`", path.display()));
        };
        let rest = &text[start..];
        if !rest[13 + name.len()..].starts_with(" begin") {
            return Err(crate::bad_input!("{}: `figures:{name}` end marker without its begin", path.display()));
        }
        let rows = start + rest.find('\n').map(|n| n + 1).unwrap_or(rest.len());
        let end_marker = format!("<!-- figures:{name} end -->");
        let end = rows
            + text[rows..].find(&end_marker).ok_or_else(|| {
                crate::bad_input!("{}: the `figures:{name}` table has no `{end_marker}` line", path.display())
            })?;
        out.push((table, rows..end));
        at = end + end_marker.len();
    }
    if out.is_empty() {
        return Err(crate::bad_input!(
            "{} has no generated table (`<!-- figures:NAME begin -->` lines)",
            path.display()
        ));
    }
    Ok(out)
}

/// docs/parameters.md's table: every key with its value in the three paper configurations.
fn parameters_table() -> Result<String> {
    let configs = ecowalker_model::presets::PRESET_NAMES
        .iter()
        .map(|n| Ok((*n, ecowalker_model::presets::preset(n)?)))
        .collect::<Result<Vec<_>>>()?;
    let columns: Vec<(&str, &ecowalker_model::Config)> = configs.iter().map(|(n, c)| (*n, c)).collect();
    Ok(ecowalker_model::keys::markdown_table(&columns))
}
