//! A calibration's spec (JSON): the parameters to fit with their bounds, the base configurations
//! that share them, the targets, the constraints, the walks' protocol and the search's budget.
//! Paths in it are relative to the spec's folder.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use ecowalker_model::{Config, keys, presets};

use crate::error::SpecError;
use crate::evaluate::METRICS;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationSpec {
    pub name: String,
    /// Base configurations (paper names or JSON files): every parameter takes one value for all.
    pub configs: Vec<String>,
    /// Fixed overrides of every base configuration (`NAME=VALUE`).
    #[serde(default)]
    pub sets: Vec<String>,
    pub parameters: Vec<Parameter>,
    /// Default (none given): Table IV of the paper for the base configurations that are the
    /// paper's ([`table_iv_targets`], the same as sweeps/calibration/table-iv-targets.json).
    #[serde(default)]
    pub targets: Targets,
    #[serde(default)]
    pub constraints: Constraints,
    /// Figures reported before and after but not fitted (the generalisation check); default
    /// [`DEFAULT_HELD_OUT`] less the targets' own.
    #[serde(default)]
    pub held_out: Option<Vec<String>>,
    #[serde(default)]
    pub protocol: SearchProtocol,
    #[serde(default)]
    pub search: Search,
}

/// A fitted parameter: any configuration key, its bounds, searched on a log scale if `log`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameter {
    pub key: String,
    pub lo: f64,
    pub hi: f64,
    #[serde(default)]
    pub log: bool,
}

impl Parameter {
    /// The value at `u` in [0, 1] of the box (clamped).
    pub fn value(&self, u: f64) -> f64 {
        self.extrapolated(u.clamp(0.0, 1.0))
    }
    /// The value at `u` on the box's scale, also outside [0, 1] (past a bound).
    pub fn extrapolated(&self, u: f64) -> f64 {
        if self.log {
            (self.lo.ln() + u * (self.hi.ln() - self.lo.ln())).exp()
        } else {
            self.lo + u * (self.hi - self.lo)
        }
    }
    /// The point in [0, 1] of `value` (clamped into the box).
    pub fn unit(&self, value: f64) -> f64 {
        let u = if self.log {
            (value.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())
        } else {
            (value - self.lo) / (self.hi - self.lo)
        };
        u.clamp(0.0, 1.0)
    }
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Targets {
    /// Summary figures: a list, or the path of a JSON file holding one.
    #[serde(default)]
    pub summary: Option<SummaryTargets>,
    /// Measured walks whose cycle-averaged joint angles and ankle power the fit matches.
    #[serde(default)]
    pub recordings: Vec<RecordingTarget>,
    /// The human reference walk's human-likeness error (docs/human.md).
    #[serde(default)]
    pub human: Option<HumanTarget>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum SummaryTargets {
    File(String),
    List(Vec<SummaryTarget>),
}

/// One summary figure of one base configuration's walk (a name of the sweep metrics, e.g.
/// `speed_mps`), its target value and tolerance (same unit).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SummaryTarget {
    pub config: String,
    pub figure: String,
    pub value: f64,
    pub tolerance: f64,
}

/// A recording (`analyze`'s columns): the base configuration `config`'s walk must match its
/// cycle-averaged hip, knee and ankle angles (RMS within `angle_tolerance_deg`) and ankle power
/// (RMS within `power_tolerance_w`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordingTarget {
    pub config: String,
    pub file: String,
    /// Skipped at the recording's start, s.
    pub transient_s: f64,
    #[serde(default = "default_angle_tolerance")]
    pub angle_tolerance_deg: f64,
    #[serde(default = "default_power_tolerance")]
    pub power_tolerance_w: f64,
}

fn default_angle_tolerance() -> f64 {
    1.0
}
fn default_power_tolerance() -> f64 {
    0.1
}

/// The human reference as a target: `config`'s human-likeness error, within `tolerance` of 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HumanTarget {
    pub config: String,
    pub tolerance: f64,
    /// The reference's data file (default: the per-user copy, `ecowalker human --fetch`).
    #[serde(default)]
    pub data: Option<String>,
}

/// Hard constraints: a candidate that breaks one is failed, whatever its figures. Every walk must
/// walk forwards without falling; these add to that.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constraints {
    /// No ground contact of a swing foot.
    #[serde(default = "yes")]
    pub no_swing_contact: bool,
    /// Other physics steps at which every base configuration must also walk, s.
    #[serde(default = "default_steps")]
    pub other_physics_dt_s: Vec<f64>,
    /// Perturbed starts (the robustness set's: phases +-0.1 cycle, push +-0.2 m/s, ankles +-5 deg)
    /// from which every base configuration must also walk.
    #[serde(default = "default_starts")]
    pub perturbed_starts: usize,
    #[serde(default = "default_seed")]
    pub seed: u64,
}

fn yes() -> bool {
    true
}
fn default_steps() -> Vec<f64> {
    vec![0.001]
}
fn default_starts() -> usize {
    2
}
fn default_seed() -> u64 {
    1
}

impl Default for Constraints {
    fn default() -> Self {
        Constraints {
            no_swing_contact: true,
            other_physics_dt_s: default_steps(),
            perturbed_starts: default_starts(),
            seed: default_seed(),
        }
    }
}

/// The walks of the search (shorter than the paper's 120 s protocol, which the report's before and
/// after walk).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchProtocol {
    pub duration_s: f64,
    pub transient_s: f64,
}

impl Default for SearchProtocol {
    fn default() -> Self {
        SearchProtocol { duration_s: 40.0, transient_s: 20.0 }
    }
}

/// CMA-ES with restarts: the budget of candidates, the first step (in the unit box) and the seed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Search {
    pub candidates: usize,
    pub sigma0: f64,
    pub seed: u64,
}

impl Default for Search {
    fn default() -> Self {
        Search { candidates: 400, sigma0: 0.25, seed: 1 }
    }
}

/// Table IV's figures (speed, total and net CoT, amplification, total power) for those of
/// `configs` that are the paper's configurations, each within 15 % (the twin issue's bound).
pub fn table_iv_targets(configs: &[String]) -> Vec<SummaryTarget> {
    let mut out = Vec::new();
    for c in configs {
        let Some(p) = ecowalker_model::paper::results(c) else { continue };
        for (figure, value) in [
            ("ankle_power_amplification", p.ankle_power_amplification),
            ("speed_mps", p.speed_mps),
            ("cot_total", p.cot_total),
            ("cot_net", p.cot_net),
            ("mean_power_w", p.total_power_w),
        ] {
            let tolerance = (0.15 * value * 1e6).round() / 1e6;
            out.push(SummaryTarget { config: c.clone(), figure: figure.into(), value, tolerance });
        }
    }
    out
}

/// Figures reported as held out unless they are targets: the knee/ankle coordination numbers and
/// the power peaks' timing (the paper's text).
pub const DEFAULT_HELD_OUT: [&str; 5] = [
    "knee_at_push_off_start_deg",
    "ankle_at_knee_flexion_start_deg",
    "positive_ankle_power_peak_percent",
    "negative_ankle_power_peak_percent",
    "toe_off_percent",
];

/// A spec read and checked, its files loaded.
#[derive(Debug, Clone)]
pub struct Calibration {
    pub spec: CalibrationSpec,
    /// The spec's text, hashed into the log so that a resume is of the same calibration.
    pub text: String,
    pub dir: PathBuf,
    /// The base configurations with the spec's `sets`, in the order of `spec.configs`.
    pub bases: Vec<Config>,
    pub summary: Vec<SummaryTarget>,
    pub held_out: Vec<String>,
}

fn key_err(key: &str, message: impl Into<String>) -> SpecError {
    SpecError::Key { key: key.into(), message: message.into() }
}

/// Each fitted parameter a key, fitted once, in a box its scale can take.
fn check_parameters(parameters: &[Parameter]) -> Result<(), SpecError> {
    for (i, p) in parameters.iter().enumerate() {
        let at = format!("parameters[{i}]");
        keys::find::<Config>(&p.key).map_err(|e| SpecError::config(&format!("{at}.key"), e))?;
        if !(p.lo.is_finite() && p.hi.is_finite() && p.lo < p.hi) {
            return Err(key_err(&at, format!("bounds [{}, {}]: need lo < hi, both finite", p.lo, p.hi)));
        }
        if p.log && p.lo <= 0.0 {
            return Err(key_err(&at, "a log scale needs lo > 0"));
        }
        if parameters[..i].iter().any(|q| q.key == p.key) {
            return Err(key_err(&at, format!("`{}` is fitted twice", p.key)));
        }
    }
    Ok(())
}

/// Each target of a configuration the calibration walks, with a figure that exists and a tolerance.
fn check_targets(spec: &CalibrationSpec, summary: &[SummaryTarget]) -> Result<(), SpecError> {
    let known = |c: &str| spec.configs.iter().any(|n| n == c);
    for (i, t) in summary.iter().enumerate() {
        let at = format!("targets.summary[{i}]");
        if !known(&t.config) {
            return Err(key_err(&at, format!("config `{}` is not one of `configs`", t.config)));
        }
        if !METRICS.iter().any(|(m, _)| *m == t.figure) {
            let names: Vec<&str> = METRICS.iter().map(|(m, _)| *m).collect();
            return Err(key_err(&at, format!("unknown figure `{}`; known: {}", t.figure, names.join(", "))));
        }
        if !(t.tolerance > 0.0 && t.value.is_finite()) {
            return Err(key_err(&at, "needs a finite value and a tolerance above 0"));
        }
    }
    for (i, r) in spec.targets.recordings.iter().enumerate() {
        let at = format!("targets.recordings[{i}]");
        if !known(&r.config) {
            return Err(key_err(&at, format!("config `{}` is not one of `configs`", r.config)));
        }
        if !(r.angle_tolerance_deg > 0.0 && r.power_tolerance_w > 0.0 && r.transient_s >= 0.0) {
            return Err(key_err(&at, "tolerances must be above 0 and the transient not negative"));
        }
    }
    if let Some(h) = &spec.targets.human {
        if !known(&h.config) {
            return Err(key_err("targets.human", format!("config `{}` is not one of `configs`", h.config)));
        }
        if h.tolerance <= 0.0 {
            return Err(key_err("targets.human.tolerance", "must be above 0"));
        }
    }
    Ok(())
}

impl Calibration {
    pub fn read(path: &Path) -> Result<Calibration, SpecError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SpecError::Io { path: path.display().to_string(), message: e.to_string() })?;
        let dir = path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        Calibration::parse(&text, &dir)
    }

    pub fn parse(text: &str, dir: &Path) -> Result<Calibration, SpecError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let spec: CalibrationSpec =
            serde_path_to_error::deserialize(de).map_err(|e| key_err(&e.path().to_string(), e.inner().to_string()))?;
        if spec.configs.is_empty() {
            return Err(key_err("configs", "names no configuration"));
        }
        let mut bases = Vec::new();
        for name in &spec.configs {
            let base = crate::sweep_spec::resolve_config(&serde_json::Value::String(name.clone()), dir)?;
            bases.push(presets::apply_overrides(&base, &spec.sets).map_err(|e| SpecError::config("sets", e))?);
        }
        if spec.parameters.is_empty() {
            return Err(key_err("parameters", "names no parameter to fit"));
        }
        check_parameters(&spec.parameters)?;
        let no_targets =
            spec.targets.summary.is_none() && spec.targets.recordings.is_empty() && spec.targets.human.is_none();
        let summary = match &spec.targets.summary {
            None if no_targets => table_iv_targets(&spec.configs),
            None => Vec::new(),
            Some(SummaryTargets::List(l)) => l.clone(),
            Some(SummaryTargets::File(f)) => {
                let p = dir.join(f);
                let t = std::fs::read_to_string(&p)
                    .map_err(|e| SpecError::Io { path: p.display().to_string(), message: e.to_string() })?;
                let de = &mut serde_json::Deserializer::from_str(&t);
                serde_path_to_error::deserialize(de)
                    .map_err(|e| key_err(&format!("targets.summary ({f}) {}", e.path()), e.inner().to_string()))?
            }
        };
        check_targets(&spec, &summary)?;
        if summary.is_empty() && spec.targets.recordings.is_empty() && spec.targets.human.is_none() {
            return Err(key_err(
                "targets",
                "names no target (the default, Table IV, is the paper's configurations': gas-sol, sol, gas)",
            ));
        }
        let p = spec.protocol;
        if !(p.duration_s > p.transient_s && p.transient_s >= 0.0 && p.duration_s <= 600.0) {
            return Err(key_err("protocol", "needs 0 <= transient_s < duration_s <= 600"));
        }
        if spec.search.candidates == 0 || !(spec.search.sigma0 > 0.0 && spec.search.sigma0 <= 1.0) {
            return Err(key_err("search", "needs candidates > 0 and 0 < sigma0 <= 1"));
        }
        for (i, dt) in spec.constraints.other_physics_dt_s.iter().enumerate() {
            if !(*dt > 0.0 && *dt <= 0.001) {
                return Err(key_err(&format!("constraints.other_physics_dt_s[{i}]"), "a step in (0, 1 ms]"));
            }
        }
        let target_figures: Vec<&str> = summary.iter().map(|t| t.figure.as_str()).collect();
        let held_out: Vec<String> = match &spec.held_out {
            Some(l) => {
                for f in l {
                    if !METRICS.iter().any(|(m, _)| m == f) {
                        return Err(key_err("held_out", format!("unknown figure `{f}`")));
                    }
                }
                l.clone()
            }
            None => DEFAULT_HELD_OUT.iter().filter(|f| !target_figures.contains(f)).map(|f| f.to_string()).collect(),
        };
        Ok(Calibration { spec, text: text.to_string(), dir: dir.to_path_buf(), bases, summary, held_out })
    }

    /// Index of base configuration `name` in `bases`.
    pub fn base_index(&self, name: &str) -> usize {
        self.spec.configs.iter().position(|n| n == name).expect("checked in parse")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn repo() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
    }

    /// The shipped Table IV targets are the paper's 15 numbers, each with a tolerance of 15 %.
    #[test]
    fn the_shipped_table_iv_targets_are_the_papers() {
        let cal = Calibration::read(&repo().join("sweeps/calibration/table-iv.json")).unwrap();
        assert_eq!(cal.summary.len(), 15);
        for t in &cal.summary {
            let p = ecowalker_model::paper::results(&t.config).unwrap();
            let want = match t.figure.as_str() {
                "speed_mps" => p.speed_mps,
                "cot_total" => p.cot_total,
                "cot_net" => p.cot_net,
                "ankle_power_amplification" => p.ankle_power_amplification,
                "mean_power_w" => p.total_power_w,
                f => panic!("{f} is not in Table IV"),
            };
            assert_eq!(t.value, want, "{} {}", t.config, t.figure);
            assert!((t.tolerance - 0.15 * want).abs() < 1e-9, "{} {}: {}", t.config, t.figure, t.tolerance);
        }
        assert_eq!(cal.bases.len(), 3);
        assert!((8..=12).contains(&cal.spec.parameters.len()));
    }

    /// Without targets a spec of the paper's configurations fits Table IV: the shipped file's.
    #[test]
    fn table_iv_is_the_default_target() {
        let shipped = Calibration::read(&repo().join("sweeps/calibration/table-iv.json")).unwrap();
        let spec = r#"{"name": "d", "configs": ["gas-sol", "sol", "gas"],
            "parameters": [{"key": "body.trunk_pitch_deg", "lo": -8, "hi": 8}]}"#;
        let cal = Calibration::parse(spec, &repo()).unwrap();
        assert_eq!(cal.summary, shipped.summary);
        let mine = r#"{"name": "d", "configs": ["mine.json"], "parameters": []}"#;
        let e = Calibration::parse(mine, &repo()).unwrap_err().to_string();
        assert!(e.contains("mine.json") || e.contains("parameter"), "{e}");
    }

    /// A paper figure is marked fitted (`paper::FIGURES`, what `simulate` and docs/results.md say)
    /// exactly when the search that chose the defaults scored it.
    #[test]
    fn the_paper_figures_marked_fitted_are_the_default_searchs_targets() {
        use ecowalker_model::paper::{FIGURES, Standing};
        let cal = Calibration::read(&repo().join("sweeps/calibration/twin-rocker-sym.json")).unwrap();
        for f in FIGURES {
            let scored = cal.summary.iter().any(|t| t.figure == f.key);
            assert_eq!(f.standing == Standing::Fitted, scored, "{}", f.key);
        }
    }

    /// A calibration may fit a gain schedule's keys on a schedule's configuration: the spec reads,
    /// and the candidate's window is set on each base.
    #[test]
    fn a_schedules_keys_can_be_fitted() {
        let spec = r#"{"name": "s", "configs": ["gas-sol+passive-knee-flexion", "sol+passive-knee-flexion"],
            "parameters": [{"key": "controller.knee_low_gain_start_cycles", "lo": 0.4, "hi": 0.62},
                           {"key": "controller.knee_low_gain_kp_factor", "lo": 0, "hi": 1}],
            "targets": {"summary": [{"config": "sol+passive-knee-flexion", "figure": "cot_total",
                                     "value": 1.3, "tolerance": 0.05}]}}"#;
        let cal = Calibration::parse(spec, &repo()).unwrap();
        assert_eq!(cal.bases[1].name, "sol+passive-knee-flexion");
        assert_eq!(cal.bases[1].controller.knee_low_gain_end_cycles, 0.72);
        let c = super::super::walks::configure(&cal, &cal.bases[1], Some(&[0.5, 0.25]), None).unwrap();
        assert_eq!((c.controller.knee_low_gain_start_cycles, c.controller.knee_low_gain_kp_factor), (0.5, 0.25));
    }

    /// The twin searches (docs/calibration.md) fit assumed values only, to Table IV and the knee
    /// angle and peak timing at push-off of each configuration, for three flat foot layouts and the
    /// rocker sole on the heel's-lever layout.
    #[test]
    fn the_twin_searches_fit_assumed_values_to_table_iv_and_the_push_off() {
        let table_iv = Calibration::read(&repo().join("sweeps/calibration/table-iv.json")).unwrap().summary;
        for name in [
            "heel",
            "mid",
            "fore",
            "knee",
            "cot",
            "balance",
            "fore-toe",
            "rocker",
            "rocker-cot",
            "rocker-knee",
            "rocker-knee2",
            "rocker-sym",
        ] {
            let cal = Calibration::read(&repo().join(format!("sweeps/calibration/twin-{name}.json"))).unwrap();
            for p in &cal.spec.parameters {
                let key = ecowalker_model::keys::find::<Config>(&p.key).unwrap();
                assert!(key.origin.is_assumed(), "{name}: {}", p.key);
            }
            // rocker-sym also holds each configuration's two legs' hip power equal.
            let terms = if name == "rocker-sym" { 24 } else { 21 };
            assert_eq!(cal.summary.len(), terms, "{name}");
            for t in &table_iv {
                let mine = cal.summary.iter().find(|m| m.config == t.config && m.figure == t.figure).unwrap();
                assert_eq!(mine.value, t.value, "{name}: {} {}", t.config, t.figure);
            }
            for config in ["gas-sol", "sol", "gas"] {
                for figure in ["knee_at_push_off_start_deg", "positive_ankle_power_peak_percent"] {
                    assert!(
                        cal.summary.iter().any(|m| m.config == config && m.figure == figure),
                        "{name}: {config} {figure}"
                    );
                }
            }
            let foot = cal.bases[0].body.heel_behind_ankle_m + cal.bases[0].body.ankle_to_toe_joint_m;
            assert!((foot - 0.072).abs() < 1e-12, "{name}: the rear foot is 72 mm ({foot})");
            let toe_rest = if name == "fore-toe" { 15.0 } else { 0.0 };
            assert_eq!(cal.bases[0].stops.toe_min_deg, toe_rest, "{name}: where the toe rests");
        }
    }

    #[test]
    fn a_parameters_unit_scale_round_trips() {
        let lin = Parameter { key: "k".into(), lo: -2.0, hi: 6.0, log: false };
        let log = Parameter { key: "k".into(), lo: 1e3, hi: 1e5, log: true };
        for u in [0.0, 0.25, 0.5, 1.0] {
            assert!((lin.unit(lin.value(u)) - u).abs() < 1e-12);
            assert!((log.unit(log.value(u)) - u).abs() < 1e-12);
        }
        assert!((log.value(0.5) - 1e4).abs() < 1e-6, "the log scale's middle is the geometric mean");
        assert_eq!(lin.value(2.0), 6.0, "clamped into the box");
    }
}
