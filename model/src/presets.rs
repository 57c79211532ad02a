//! The paper's three configurations, built into the library, and user overrides on top of them.
//!
//! A user's JSON file is either a whole configuration, or a partial one with `"base": "gas-sol"`
//! (or `sol`, `gas`) whose keys replace the base's. `--set section.key=value` overrides one key.

use serde_json::Value;

use crate::config::Config;
use crate::error::ConfigError;

/// The names of the built-in configurations, in the paper's order.
pub const PRESET_NAMES: [&str; 3] = ["gas-sol", "sol", "gas"];

/// The JSON text of a built-in configuration.
pub fn preset_json(name: &str) -> Option<&'static str> {
    match name {
        "gas-sol" => Some(include_str!("../configs/gas-sol.json")),
        "sol" => Some(include_str!("../configs/sol.json")),
        "gas" => Some(include_str!("../configs/gas.json")),
        _ => None,
    }
}

/// A built-in configuration by name.
pub fn preset(name: &str) -> Result<Config, ConfigError> {
    let text = preset_json(name).ok_or_else(|| ConfigError::UnknownPreset(name.to_string()))?;
    from_json_str(text)
}

/// Parses a configuration from JSON text: a whole one, or a partial one with a `"base"` preset.
pub fn from_json_str(text: &str) -> Result<Config, ConfigError> {
    let mut value: Value = serde_json::from_str(text).map_err(|e| ConfigError::Json(e.to_string()))?;
    if let Some(obj) = value.as_object_mut()
        && let Some(base) = obj.remove("base")
    {
        let base_name = base
            .as_str()
            .ok_or_else(|| ConfigError::Field { path: "base".into(), message: "must be a preset name".into() })?;
        let base_text = preset_json(base_name).ok_or_else(|| ConfigError::UnknownPreset(base_name.to_string()))?;
        let mut merged: Value = serde_json::from_str(base_text).map_err(|e| ConfigError::Json(e.to_string()))?;
        merge(&mut merged, value, "")?;
        value = merged;
    }
    from_value(value)
}

/// Applies `section.key=value` overrides; the value is JSON (a number, `true`, a quoted string) or a bare string.
pub fn apply_overrides(config: &Config, sets: &[String]) -> Result<Config, ConfigError> {
    let values = sets
        .iter()
        .map(|set| {
            let (path, raw) = set
                .split_once('=')
                .ok_or_else(|| ConfigError::Field { path: set.clone(), message: "expected NAME=VALUE".into() })?;
            let new: Value = serde_json::from_str(raw.trim()).unwrap_or_else(|_| Value::String(raw.trim().to_string()));
            Ok((path.trim().to_string(), new))
        })
        .collect::<Result<Vec<_>, ConfigError>>()?;
    apply_values(config, &values)
}

/// Every key of a configuration, as `section.field` paths.
pub fn key_paths() -> Vec<String> {
    let mut out = Vec::new();
    if let Ok(Value::Object(sections)) = preset("gas-sol").map(|c| serde_json::to_value(c).unwrap_or(Value::Null)) {
        for (section, fields) in sections {
            match fields {
                Value::Object(fields) => out.extend(fields.keys().map(|f| format!("{section}.{f}"))),
                _ => out.push(section),
            }
        }
    }
    out
}

/// The configuration key most like `key` (a misspelling, a missing section), if one is close.
pub fn nearest_key(key: &str) -> Option<String> {
    let field = |k: &str| k.rsplit('.').next().unwrap_or(k).to_string();
    key_paths()
        .into_iter()
        .map(|k| {
            // The whole path, or the field alone (for a key given without its section).
            let score = strsim::jaro_winkler(key, &k).max(strsim::jaro_winkler(&field(key), &field(&k)) - 0.02);
            (score, k)
        })
        .filter(|(score, _)| *score > 0.85)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, k)| k)
}

/// A number as the JSON value [`apply_values`] takes (null for a non-finite one, which the
/// configuration's validation then refuses with the key named).
pub fn json_number(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

/// The number at a `section.key` path of `config`, if the path names one.
pub fn number_at(config: &Config, path: &str) -> Option<f64> {
    let value = serde_json::to_value(config).ok()?;
    path.split('.').try_fold(&value, |v, part| v.get(part)).and_then(Value::as_f64)
}

/// Sets `section.key` paths to JSON values, then validates; an unknown path is an error that names it.
pub fn apply_values(config: &Config, values: &[(String, Value)]) -> Result<Config, ConfigError> {
    let mut value = serde_json::to_value(config).map_err(|e| ConfigError::Json(e.to_string()))?;
    for (path, new) in values {
        let slot = path
            .split('.')
            .try_fold(&mut value, |v, part| v.get_mut(part))
            .ok_or_else(|| ConfigError::UnknownKey(path.to_string()))?;
        if slot.is_object() {
            return Err(ConfigError::Field { path: path.clone(), message: "names a section, not a value".into() });
        }
        *slot = new.clone();
    }
    from_value(value)
}

/// Builds and validates a configuration from a JSON value (a whole configuration).
pub fn from_value(value: Value) -> Result<Config, ConfigError> {
    let config: Config = serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        ConfigError::Field { path, message: e.into_inner().to_string() }
    })?;
    config.validate()?;
    Ok(config)
}

/// Replaces keys of `base` with those of `over`; a key that `base` lacks is an error that names it.
fn merge(base: &mut Value, over: Value, prefix: &str) -> Result<(), ConfigError> {
    match (base, over) {
        (Value::Object(b), Value::Object(o)) => {
            for (k, v) in o {
                let path = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                let slot = b.get_mut(&k).ok_or_else(|| ConfigError::UnknownKey(path.clone()))?;
                merge(slot, v, &path)?;
            }
            Ok(())
        }
        (b, o) => {
            *b = o;
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_misspelled_key_is_answered_with_the_nearest_one() {
        let base = preset("gas-sol").unwrap();
        let e = apply_overrides(&base, &["springs.k_sol_n_per_m=4".into()]).unwrap_err().to_string();
        assert!(e.contains("did you mean `springs.k_sol_n_per_mm`?"), "{e}");
        assert_eq!(nearest_key("k_gas_n_per_mm").as_deref(), Some("springs.k_gas_n_per_mm"));
        assert_eq!(nearest_key("controller.hip_kp").as_deref(), Some("controller.hip_kp_a_per_rad"));
        // Nothing near: no guess.
        assert_eq!(nearest_key("motor.foo"), None);
        assert_eq!(nearest_key("weather.rain_mm"), None);
    }

    use super::*;

    #[test]
    fn presets_parse_and_validate() {
        for name in PRESET_NAMES {
            let c = preset(name).unwrap();
            assert_eq!(c.name, name);
        }
    }

    #[test]
    fn presets_carry_the_papers_tables() {
        let gs = preset("gas-sol").unwrap();
        let sol = preset("sol").unwrap();
        let gas = preset("gas").unwrap();
        assert_eq!((gs.springs.k_sol_n_per_mm, gs.springs.k_gas_n_per_mm), (4.5, 1.4));
        assert_eq!((sol.springs.k_sol_n_per_mm, sol.springs.k_gas_n_per_mm), (6.1, 0.0));
        assert_eq!((gas.springs.k_sol_n_per_mm, gas.springs.k_gas_n_per_mm), (0.0, 6.1));
        assert_eq!(gas.controller.knee_duty_factor, 0.60);
        assert_eq!(gas.controller.hip_amplitude_deg, 27.5);
        assert_eq!(sol.controller.hip_offset_deg, 2.5);
        for (c, mass) in [(&gs, 2.22), (&sol, 2.05), (&gas, 2.05)] {
            let m = crate::Model::from_config(c).total_mass_kg();
            assert!((m - mass).abs() < 0.005, "{}: {m} kg", c.name);
        }
    }

    #[test]
    fn unknown_preset_is_an_error() {
        assert!(matches!(preset("sol+gas"), Err(ConfigError::UnknownPreset(_))));
    }

    #[test]
    fn overrides_set_values_and_name_bad_keys() {
        let c = preset("gas-sol").unwrap();
        let d = apply_overrides(&c, &["springs.k_sol_n_per_mm=5.5".into()]).unwrap();
        assert_eq!(d.springs.k_sol_n_per_mm, 5.5);
        let e = apply_overrides(&c, &["springs.k_soleus=5".into()]).unwrap_err();
        assert!(e.to_string().contains("springs.k_soleus"), "{e}");
        let e = apply_overrides(&c, &["springs.k_sol_n_per_mm=-1".into()]).unwrap_err();
        assert!(e.to_string().contains("springs.k_sol_n_per_mm"), "{e}");
        let e = apply_overrides(&c, &["springs.k_sol_n_per_mm=soft".into()]).unwrap_err();
        assert!(e.to_string().contains("springs.k_sol_n_per_mm"), "{e}");
    }

    #[test]
    fn partial_file_with_base_and_unknown_keys() {
        let c = from_json_str(r#"{"base": "sol", "springs": {"k_sol_n_per_mm": 3.0}}"#).unwrap();
        assert_eq!(c.springs.k_sol_n_per_mm, 3.0);
        assert_eq!(c.controller.hip_offset_deg, 2.5);
        let e = from_json_str(r#"{"base": "sol", "springs": {"k_sole": 3.0}}"#).unwrap_err();
        assert!(e.to_string().contains("springs.k_sole"), "{e}");
        let mut full: Value = serde_json::from_str(preset_json("gas").unwrap()).unwrap();
        full["motor"]["colour"] = Value::from("red");
        let e = from_json_str(&full.to_string()).unwrap_err();
        assert!(e.to_string().contains("motor") && e.to_string().contains("colour"), "{e}");
        assert!(matches!(from_json_str("{ not json"), Err(ConfigError::Json(_))));
    }

    #[test]
    fn contradictory_ranges_are_refused() {
        let c = preset("gas-sol").unwrap();
        let e = apply_overrides(&c, &["stops.ankle_min_deg=20".into()]).unwrap_err();
        assert!(e.to_string().contains("stops.ankle_min_deg"), "{e}");
        let e = apply_overrides(&c, &["protocol.physics_dt_s=0.0003".into()]).unwrap_err();
        assert!(e.to_string().contains("protocol.physics_dt_s"), "{e}");
    }
}
