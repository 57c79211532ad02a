//! A gait's whole stability analysis, as `ecowalker stability` and the README's table make it:
//! the multipliers of the configuration with ideal encoders (the quantised map is a staircase that
//! a finite difference cannot linearise) and the basin of the configuration as it is.

use serde::Serialize;

use ecowalker_model::Config;
use ecowalker_model::stability::{self, Options, Stability, StabilityError, linearisable, walk_to_gait};

use crate::basin_sampling::{self, Basin, BasinOptions};

/// The analysis of one configuration.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub config: String,
    pub options: Options,
    /// Why there is no analysis (the walk fell before it reached a gait), if so.
    pub no_gait: Option<String>,
    /// The multipliers and the return map's other figures, of the configuration with ideal
    /// encoders unless `with_encoders`.
    pub stability: Option<Stability>,
    pub with_encoders: bool,
    /// The basin, of the configuration as it is (none when no perturbation was asked for).
    pub basin: Option<Basin>,
}

/// Analyses `config`: `Err` only for bad options. `with_encoders` takes the multipliers of the
/// configuration as it is, encoders' rounding and all (docs/stability.md's scan shows why the
/// default does not).
pub fn analyse(
    config: &Config,
    with_encoders: bool,
    options: &Options,
    basin_options: &BasinOptions,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Report, String> {
    basin_options.check()?;
    let mut report = Report {
        config: config.name.clone(),
        options: *options,
        no_gait: None,
        stability: None,
        with_encoders,
        basin: None,
    };
    let fatal = |e: StabilityError| e.to_string();
    let linearised = if with_encoders { config.clone() } else { linearisable(config) };
    match walk_to_gait(&linearised, options) {
        Ok(gait) => report.stability = Some(stability::analyse(&gait, options).map_err(fatal)?),
        Err(StabilityError::NoGait(why)) => {
            report.no_gait = Some(why.to_string());
            return Ok(report);
        }
        Err(e) => return Err(fatal(e)),
    }
    if basin_options.samples > 0 || basin_options.grid > 0 {
        match walk_to_gait(config, options) {
            Ok(gait) => {
                report.basin =
                    Some(basin_sampling::run(&gait, options.section_phase_rad(), basin_options, threads, progress)?);
            }
            Err(StabilityError::NoGait(why)) => report.no_gait = Some(format!("with its encoders: {why}")),
            Err(e) => return Err(fatal(e)),
        }
    }
    Ok(report)
}

/// The paper's three configurations analysed with the defaults: the README's table. The basin's
/// picture grid only for `with_grid` (the table does not read it).
pub fn paper_reports(with_grid: Option<&str>) -> Result<Vec<Report>, String> {
    ["gas-sol", "sol", "gas"]
        .iter()
        .map(|c| {
            let config = ecowalker_model::presets::preset(c).map_err(|e| e.to_string())?;
            let grid = if with_grid == Some(*c) { BasinOptions::default().grid } else { 0 };
            let basin_options = BasinOptions { grid, ..BasinOptions::default() };
            analyse(&config, false, &Options::default(), &basin_options, 0, &|_, _| {})
        })
        .collect()
}

/// The stability table of `reports` (made with the default options and basin set), in Markdown.
pub fn markdown_table(reports: &[Report]) -> String {
    let mut t = String::from(
        "| | periodic | largest multiplier | its direction (main components) | Lyapunov multiplier | basin |\n\
         |---|---|---|---|---|---|\n",
    );
    for r in reports {
        let name = r.config.to_uppercase().replace('-', "+");
        let Some(s) = &r.stability else {
            t.push_str(&format!("| {name} | no gait: {} | | | | |\n", r.no_gait.as_deref().unwrap_or_default()));
            continue;
        };
        let periodic = if s.periodic { "yes".to_string() } else { format!("no (strides differ by {:.1e})", s.spread) };
        let (largest, direction) = match &s.floquet {
            Some(f) => {
                let m = f.multipliers[0];
                let value =
                    if m.im == 0.0 { format!("{:.4}", m.re) } else { format!("{:.3} ± {:.3}i", m.re, m.im.abs()) };
                let words: Vec<String> = f.largest_direction.iter().map(|(n, c)| format!("{n} {c:.2}")).collect();
                (format!("{value}, modulus **{:.4}**", f.largest_modulus), words.join(", "))
            }
            None => ("none (no fixed point)".to_string(), "-".to_string()),
        };
        let basin = match &r.basin {
            Some(b) => {
                let (returned, fell, away) = basin_sampling::tally(b);
                format!("**{:.0} %** ({returned}/{}; {fell} fell, {away} away)", 100.0 * b.fraction, b.samples.len())
            }
            None => "-".into(),
        };
        t.push_str(&format!(
            "| {name} | {periodic} | {largest} | {direction} | {:.3} | {basin} |\n",
            s.lyapunov_multiplier
        ));
    }
    let o = BasinOptions::default();
    t.push_str(&format!(
        "\nBasin: of {} perturbations of the gait on the section (push ±{} m/s, both oscillators' phases ±{} cycles, \
         both ankles ±{} deg; Sobol, seed {}), those back within {} (largest coordinate, scaled units) of the gait's \
         states on the section within {} cycles.\n",
        o.samples, o.push_mps, o.phase_cycles, o.ankle_deg, o.seed, o.tolerance, o.cycles
    ));
    t
}
