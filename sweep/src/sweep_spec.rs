//! The sweep specification (`sweep.json`): the base configuration, fixed overrides, and the design
//! (a Cartesian grid, or a seeded Sobol / Latin-hypercube sample) over any configuration parameters.
//!
//! A spec is resolved once into a [`Sweep`]: the base configuration in full, the axes, and a hash
//! of both, so that a sweep's files say exactly what produced them.

use std::path::Path;

use ecowalker_model::{Config, keys, presets};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use sha2::{Digest, Sha256};

use crate::derived;
pub use crate::design::{Design, SampleMethod};
use crate::error::SpecError;

/// The JSON file, as the user writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// A name for the sweep (file metadata and messages).
    pub name: String,
    /// The configuration every point starts from: a preset name, a JSON file (relative to the spec's
    /// folder), or an inline (whole or `"base"`-partial) configuration. Default: gas-sol.
    #[serde(default = "default_config")]
    pub config: Value,
    /// Overrides applied to every point, `"section.key": value` (e.g. a shorter protocol).
    #[serde(default)]
    pub set: serde_json::Map<String, Value>,
    /// A Cartesian grid: every combination of the axes' values (the last axis varies fastest).
    #[serde(default)]
    pub grid: Option<Vec<GridAxis>>,
    /// A space-filling sample.
    #[serde(default)]
    pub sample: Option<Sample>,
}

fn default_config() -> Value {
    Value::String("gas-sol".into())
}

/// One grid axis: explicit `values`, or `steps` evenly spaced values from `from` to `to`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridAxis {
    pub parameter: String,
    #[serde(default)]
    pub values: Option<Vec<f64>>,
    #[serde(default)]
    pub from: Option<f64>,
    #[serde(default)]
    pub to: Option<f64>,
    #[serde(default)]
    pub steps: Option<usize>,
}

/// A seeded space-filling sample of `points` points in the box of `parameters`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sample {
    pub method: SampleMethod,
    pub points: usize,
    /// The sample's seed (default 1, as every seed of the program).
    #[serde(default = "default_seed")]
    pub seed: u32,
    pub parameters: Vec<Range>,
}

fn default_seed() -> u32 {
    1
}

/// A parameter's range in a sample, `from` <= value < `to`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Range {
    pub parameter: String,
    pub from: f64,
    pub to: f64,
}

/// A resolved sweep: what every point runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub name: String,
    /// The base configuration with the spec's fixed overrides applied.
    pub base: Config,
    /// The swept parameters, in column order.
    pub parameters: Vec<String>,
    pub design: Design,
    /// SHA-256 of the resolved base configuration, parameters and design (hex).
    pub hash: String,
    /// Every point's swept values, in id order.
    points: Vec<Vec<f64>>,
}

impl Spec {
    /// Reads and parses a spec file; errors name the file and the key.
    pub fn read(path: &Path) -> Result<(Spec, std::path::PathBuf), SpecError> {
        let (text, dir) = Spec::read_text(path)?;
        Ok((Spec::parse(&text)?, dir))
    }

    /// A spec file's text and the folder its relative paths are read from.
    pub fn read_text(path: &Path) -> Result<(String, std::path::PathBuf), SpecError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SpecError::Io { path: path.display().to_string(), message: e.to_string() })?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok((text, dir))
    }

    pub fn parse(text: &str) -> Result<Spec, SpecError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            SpecError::Key { key: path, message: e.into_inner().to_string() }
        })
    }

    /// Resolves the configuration (relative files from `dir`), checks the design, and validates the
    /// configuration of every point, so that a bad spec fails before any point runs.
    pub fn resolve(&self, dir: &Path) -> Result<Sweep, SpecError> {
        let config = resolve_config(&self.config, dir)?;
        let fixed = self
            .set
            .iter()
            .map(|(k, v)| match v.as_f64().or_else(|| v.as_bool().map(|b| f64::from(u8::from(b)))) {
                Some(x) => Ok((k.clone(), x)),
                None => {
                    Err(SpecError::Key { key: format!("set.{k}"), message: format!("{v} is not a number or a switch") })
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        let base = keys::with_values(&config, &fixed).map_err(|e| SpecError::config("set", e))?;

        let (parameters, design) = match (&self.grid, &self.sample) {
            (Some(_), Some(_)) => {
                return Err(SpecError::contradiction("grid", "give either `grid` or `sample`, not both"));
            }
            (None, None) => return Err(SpecError::contradiction("grid", "the spec needs a `grid` or a `sample`")),
            (Some(axes), None) => grid(axes)?,
            (None, Some(sample)) => sampled(sample)?,
        };
        check_parameters(&parameters, &self.set)?;
        let hash = hash(&base, &parameters, &design);
        let points = crate::design::points(&design);
        let sweep = Sweep { name: self.name.clone(), base, parameters, design, hash, points };
        for id in 0..sweep.len() {
            sweep.config(id).map_err(|e| match e {
                SpecError::Config { key, message } => {
                    SpecError::Config { key, message: format!("{message} (at point {id}: {})", sweep.describe(id)) }
                }
                other => other,
            })?;
        }
        Ok(sweep)
    }
}

impl Sweep {
    /// Number of points.
    pub fn len(&self) -> u64 {
        self.points.len() as u64
    }

    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The seed of the design (0 for a grid).
    pub fn seed(&self) -> u32 {
        match self.design {
            Design::Grid(_) => 0,
            Design::Sample { seed, .. } => seed,
        }
    }

    /// The swept values of point `id`, in [`Sweep::parameters`] order: a function of the id alone.
    pub fn values(&self, id: u64) -> &[f64] {
        &self.points[id as usize]
    }

    /// The configuration of point `id`.
    pub fn config(&self, id: u64) -> Result<Config, SpecError> {
        let sets = derived::to_config_values(&self.base, &self.parameters, self.values(id))?;
        let mut config = keys::with_values(&self.base, &sets).map_err(|e| SpecError::config("point", e))?;
        config.name = format!("{}#{id}", self.base.name);
        Ok(config)
    }

    /// `name=value, ...` of point `id`.
    pub fn describe(&self, id: u64) -> String {
        self.parameters.iter().zip(self.values(id)).map(|(p, v)| format!("{p}={v}")).collect::<Vec<_>>().join(", ")
    }
}

/// A spec's configuration: a preset name, a file (relative to the spec's folder) or an object.
pub(crate) fn resolve_config(config: &Value, dir: &Path) -> Result<Config, SpecError> {
    match config {
        Value::String(name) if presets::is_builtin(name) => {
            presets::preset(name).map_err(|e| SpecError::config("config", e))
        }
        Value::String(file) => {
            let path = dir.join(file);
            let text = std::fs::read_to_string(&path)
                .map_err(|e| SpecError::Io { path: path.display().to_string(), message: e.to_string() })?;
            presets::from_json_str(&text).map_err(|e| SpecError::config("config", e))
        }
        Value::Object(_) => presets::from_json_str(&config.to_string()).map_err(|e| SpecError::config("config", e)),
        _ => Err(SpecError::Key {
            key: "config".into(),
            message: "must be a preset name, a file name or a configuration object".into(),
        }),
    }
}

fn grid(axes: &[GridAxis]) -> Result<(Vec<String>, Design), SpecError> {
    if axes.is_empty() {
        return Err(SpecError::contradiction("grid", "needs at least one axis"));
    }
    let mut values = Vec::new();
    for (i, a) in axes.iter().enumerate() {
        let key = |field: &str| format!("grid[{i}].{field}");
        let v = match (&a.values, a.from, a.to, a.steps) {
            (Some(v), None, None, None) => {
                if v.is_empty() {
                    return Err(SpecError::contradiction(&key("values"), "is empty"));
                }
                v.clone()
            }
            (None, Some(from), Some(to), Some(steps)) => {
                if steps == 0 {
                    return Err(SpecError::contradiction(&key("steps"), "must be at least 1"));
                }
                if steps == 1 && from != to {
                    return Err(SpecError::contradiction(&key("steps"), "is 1 but `from` and `to` differ"));
                }
                crate::design::linspace(from, to, steps)
            }
            _ => {
                return Err(SpecError::contradiction(
                    &key("values"),
                    "give either `values`, or all of `from`, `to` and `steps`",
                ));
            }
        };
        if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
            return Err(SpecError::contradiction(&key("values"), &format!("{bad} is not a finite number")));
        }
        values.push(v);
    }
    Ok((axes.iter().map(|a| a.parameter.clone()).collect(), Design::Grid(values)))
}

fn sampled(s: &Sample) -> Result<(Vec<String>, Design), SpecError> {
    if s.points == 0 {
        return Err(SpecError::contradiction("sample.points", "must be at least 1"));
    }
    if s.parameters.is_empty() {
        return Err(SpecError::contradiction("sample.parameters", "needs at least one parameter"));
    }
    if s.method == SampleMethod::Sobol && s.parameters.len() > crate::design::SOBOL_MAX_DIMENSIONS {
        return Err(SpecError::contradiction(
            "sample.parameters",
            &format!("Sobol supports at most {} parameters", crate::design::SOBOL_MAX_DIMENSIONS),
        ));
    }
    let mut ranges = Vec::new();
    for (i, r) in s.parameters.iter().enumerate() {
        if !(r.from.is_finite() && r.to.is_finite() && r.from < r.to) {
            return Err(SpecError::contradiction(
                &format!("sample.parameters[{i}]"),
                &format!("`from` ({}) must be below `to` ({})", r.from, r.to),
            ));
        }
        ranges.push([r.from, r.to]);
    }
    let design = Design::Sample { method: s.method, points: s.points, seed: s.seed, ranges };
    Ok((s.parameters.iter().map(|r| r.parameter.clone()).collect(), design))
}

/// Each parameter once; none also fixed in `set`; none both set directly and through a derived one.
fn check_parameters(parameters: &[String], set: &serde_json::Map<String, Value>) -> Result<(), SpecError> {
    for (i, p) in parameters.iter().enumerate() {
        if parameters[..i].contains(p) {
            return Err(SpecError::contradiction(p, "is swept twice"));
        }
        if set.contains_key(p) {
            return Err(SpecError::contradiction(p, "is both swept and fixed in `set`"));
        }
    }
    derived::check(parameters, set.keys().map(String::as_str))
}

fn hash(base: &Config, parameters: &[String], design: &Design) -> String {
    let canonical = serde_json::json!({ "base": base, "parameters": parameters, "design": design });
    let digest = Sha256::digest(canonical.to_string().as_bytes());
    digest.iter().map(|b| format!("{b:02x}")).collect()
}
