//! The configuration's keys, `section.field` (`springs.k_sol_n_per_mm`), and everything done with
//! one: list them, read and set a value by its key (checked against the key's range), find the key
//! nearest to a misspelt one, say its unit, source and meaning, and tabulate them for the docs.
//!
//! Each key is declared once, on its field, with [`declare_config!`]: the field's doc comment is the
//! key's text, beside its source and range; the macro writes the structs and the table of
//! [`Key`]s, whose `get` and `set` name the field, so a key's string cannot drift from its field.
//! Everything else (the FMUs' parameters, `config --explain`, docs/parameters.md, sweeps, tuning,
//! calibration, robustness) goes through this module.

use crate::error::ConfigError;
use crate::units;

/// Where a key's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// Reported by the paper (Kiss et al. 2022, Tables II-III and text, or its ODRI actuators' figures).
    Paper,
    /// Computed from the paper's segment length and weight ratios.
    Derived,
    /// Not reported; chosen by us.
    Assumed,
    /// Not reported; chosen by the calibration search of docs/calibration.md.
    Calibrated,
    /// How a run is made, not a property of the robot.
    Protocol,
}

impl Origin {
    /// An assumed value, calibrated or not: what the robustness set varies.
    pub fn is_assumed(self) -> bool {
        matches!(self, Origin::Assumed | Origin::Calibrated)
    }

    /// "paper", "derived", "assumed", "assumed, calibrated" or "protocol".
    pub fn text(self) -> &'static str {
        match self {
            Origin::Paper => "paper",
            Origin::Derived => "derived",
            Origin::Assumed => "assumed",
            Origin::Calibrated => "assumed, calibrated",
            Origin::Protocol => "protocol",
        }
    }
}

/// The values a key accepts on its own (keys checked against each other are the configuration's
/// `validate`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// Finite, from `.0` to `.1` inclusive.
    Between(f64, f64),
    /// Finite and above zero.
    Positive,
    /// Finite and zero or above.
    NonNegative,
    /// A switch: 0 (false) or 1 (true).
    Switch,
}

impl Range {
    /// The inclusive bounds (a positive key's lower bound is the smallest positive number).
    pub fn bounds(self) -> (f64, f64) {
        match self {
            Range::Between(lo, hi) => (lo, hi),
            Range::Positive => (f64::MIN_POSITIVE, f64::MAX),
            Range::NonNegative => (0.0, f64::MAX),
            Range::Switch => (0.0, 1.0),
        }
    }

    /// Why `v` is not accepted, if it is not.
    pub fn refuse(self, v: f64) -> Option<String> {
        match self {
            Range::Between(..) if !v.is_finite() => {
                Some(format!("{v} must be finite, within the range [{}, {}]", self.bounds().0, self.bounds().1))
            }
            Range::Between(lo, hi) if v < lo || v > hi => Some(format!("{v} is outside [{lo}, {hi}]")),
            Range::Positive if !v.is_finite() || v <= 0.0 => Some(format!("{v} must be positive and finite")),
            Range::NonNegative if !v.is_finite() || v < 0.0 => Some(format!("{v} must be zero or positive and finite")),
            Range::Switch if v != 0.0 && v != 1.0 => Some(format!("{v} must be a switch, true (1) or false (0)")),
            _ => None,
        }
    }
}

/// One key: its path, what it is, and how to read and write it in a `T` (the configuration).
pub struct Key<T: 'static> {
    /// `section.field`, as in the configuration files, `--set` and the FMUs.
    pub path: &'static str,
    pub origin: Origin,
    pub range: Range,
    /// The field's doc comment, line by line.
    pub doc: &'static str,
    /// The value as a number (a switch as 0 or 1).
    pub get: fn(&T) -> f64,
    /// Writes a value that [`Range::refuse`] accepted.
    pub put: fn(&mut T, f64),
}

impl<T> Key<T> {
    /// The field's name (the path after its section), which names its unit.
    pub fn field(&self) -> &'static str {
        self.path.rsplit('.').next().unwrap_or(self.path)
    }

    /// The key's unit from its name's suffix (None for a switch or a plain number).
    pub fn unit(&self) -> Option<&'static str> {
        if self.range == Range::Switch { None } else { units::of_config_key(self.field()) }
    }

    /// A switch (a boolean in the files and the FMUs) rather than a number.
    pub fn is_switch(&self) -> bool {
        self.range == Range::Switch
    }

    /// The value in `config` as the configuration's JSON holds it (a number, or a boolean).
    pub fn json_value(&self, config: &T) -> serde_json::Value {
        let v = (self.get)(config);
        if self.is_switch() { serde_json::Value::from(v != 0.0) } else { serde_json::Value::from(v) }
    }

    /// The value in `config` as the configuration's JSON writes it (`4.5`, `0.0`, `true`).
    pub fn value_text(&self, config: &T) -> String {
        self.json_value(config).to_string()
    }

    /// The range as a reader writes it: `[lo, hi]`, `> 0`, `>= 0`, or `true/false`.
    pub fn range_text(&self) -> String {
        match self.range {
            Range::Between(lo, hi) => format!("[{lo}, {hi}]"),
            Range::Positive => "> 0".to_string(),
            Range::NonNegative => ">= 0".to_string(),
            Range::Switch => "true/false".to_string(),
        }
    }

    /// The doc comment as one line of text.
    pub fn meaning(&self) -> String {
        self.doc.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join(" ")
    }
}

/// A type whose values are set by key: the configuration.
pub trait Keyed: Sized + 'static {
    /// Every key, in declaration order.
    fn keys() -> &'static [Key<Self>];
    /// Checks every key's range and the keys that depend on each other.
    fn validate(&self) -> Result<(), ConfigError>;
}

/// Every key of `T`.
pub fn all<T: Keyed>() -> &'static [Key<T>] {
    T::keys()
}

/// The key `path`, or an error that names it and the nearest key.
pub fn find<T: Keyed>(path: &str) -> Result<&'static Key<T>, ConfigError> {
    T::keys().iter().find(|k| k.path == path).ok_or_else(|| unknown::<T>(path))
}

/// The error for a path that names no key, with the nearest key as a hint.
pub fn unknown<T: Keyed>(path: &str) -> ConfigError {
    ConfigError::UnknownKey { key: path.to_string(), nearest: nearest::<T>(path).map(String::from) }
}

/// The value at `path`.
pub fn get<T: Keyed>(value: &T, path: &str) -> Result<f64, ConfigError> {
    find::<T>(path).map(|k| (k.get)(value))
}

/// Sets the value at `path`, checked against that key's range only: nothing else is touched.
pub fn set<T: Keyed>(value: &mut T, path: &str, v: f64) -> Result<(), ConfigError> {
    let key = find::<T>(path)?;
    if let Some(why) = key.range.refuse(v) {
        return Err(ConfigError::OutOfRange(vec![(path.to_string(), why)]));
    }
    (key.put)(value, v);
    Ok(())
}

/// A copy of `base` with `values` set, validated as a whole.
pub fn with_values<T: Keyed + Clone>(base: &T, values: &[(impl AsRef<str>, f64)]) -> Result<T, ConfigError> {
    let mut out = base.clone();
    for (path, v) in values {
        set(&mut out, path.as_ref(), *v)?;
    }
    out.validate()?;
    Ok(out)
}

/// The key most like `path` (a misspelling, a missing section), if one is close.
pub fn nearest<T: Keyed>(path: &str) -> Option<&'static str> {
    let field = |k: &str| k.rsplit('.').next().unwrap_or(k).to_string();
    T::keys()
        .iter()
        .map(|k| {
            // The whole path, or the field alone (for a key given without its section).
            let score =
                strsim::jaro_winkler(path, k.path).max(strsim::jaro_winkler(&field(path), &field(k.path)) - 0.02);
            (score, k.path)
        })
        .filter(|(score, _)| *score > 0.85)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, k)| k)
}

/// The Markdown table of docs/parameters.md: every key with its value in each of `columns`
/// (name, configuration), its source and its meaning.
pub fn markdown_table<T: Keyed>(columns: &[(&str, &T)]) -> String {
    let names: Vec<&str> = columns.iter().map(|(n, _)| *n).collect();
    let mut out =
        format!("| key | {} | source | meaning |\n|---|{}---|---|\n", names.join(" | "), "---|".repeat(names.len()));
    for key in T::keys() {
        let cells: Vec<String> = columns.iter().map(|(_, c)| key.value_text(c)).collect();
        let source = match key.origin {
            Origin::Calibrated => "assumed, *calibrated*",
            o => o.text(),
        };
        out.push_str(&format!("| `{}` | {} | {source} | {} |\n", key.path, cells.join(" | "), key.meaning()));
    }
    out
}

/// Declares the configuration: its sections' structs, each field with its doc comment (the key's
/// text), its origin and its range, and the table of [`Key`]s that reads and writes them.
///
/// ```text
/// declare_config! {
///     /// The whole configuration.
///     pub struct Config {
///         /// A section.
///         body: BodyParams {
///             /// The field's meaning.
///             trunk_mass_kg: f64 = (Derived, Positive),
///         }
///     }
/// }
/// ```
#[macro_export]
macro_rules! declare_config {
    (
        $(#[doc = $cdoc:literal])*
        pub struct $Config:ident {
            $(
                $(#[doc = $sdoc:literal])*
                $section:ident : $Section:ident {
                    $(
                        $(#[doc = $doc:literal])*
                        $(#[serde($($serde:tt)*)])*
                        $field:ident : $ty:ty = ($origin:ident, $range:expr),
                    )*
                }
            )*
        }
    ) => {
        $(#[doc = $cdoc])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $Config {
            /// Short name, e.g. `gas-sol`.
            pub name: String,
            $( $(#[doc = $sdoc])* pub $section: $Section, )*
        }

        $(
            $(#[doc = $sdoc])*
            #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
            #[serde(deny_unknown_fields)]
            pub struct $Section {
                $( $(#[doc = $doc])* $(#[serde($($serde)*)])* pub $field: $ty, )*
            }
        )*

        /// Every key of the configuration, in declaration order.
        static KEYS: &[$crate::keys::Key<$Config>] = &[
            $($(
                $crate::keys::Key {
                    path: concat!(stringify!($section), ".", stringify!($field)),
                    origin: $crate::keys::Origin::$origin,
                    range: $range,
                    doc: concat!($($doc, "\n",)*),
                    get: |c: &$Config| $crate::keys::Number::to_number(&c.$section.$field),
                    put: |c: &mut $Config, v: f64| c.$section.$field = $crate::keys::Number::from_number(v),
                },
            )*)*
        ];
    };
}

/// A field type a key can hold: a number or a switch.
pub trait Number {
    fn to_number(&self) -> f64;
    fn from_number(v: f64) -> Self;
}

impl Number for f64 {
    fn to_number(&self) -> f64 {
        *self
    }
    fn from_number(v: f64) -> Self {
        v
    }
}

impl Number for bool {
    fn to_number(&self) -> f64 {
        f64::from(u8::from(*self))
    }
    fn from_number(v: f64) -> Self {
        v != 0.0
    }
}
