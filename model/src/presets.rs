//! The paper's three configurations, built into the library, and user overrides on top of them.
//!
//! A user's JSON file is either a whole configuration, or a partial one with `"base": "gas-sol"`
//! (or `sol`, `gas`) whose keys replace the base's. `--set section.key=value` overrides one key
//! ([`crate::keys`] checks it).
//!
//! A named gain schedule (`model/configs/schedules/`) holds controller keys only; `sol+NAME` is the
//! configuration `sol` with that schedule, and `NAME` alone is `gas-sol+NAME`.

use serde_json::Value;

use crate::config::Config;
use crate::error::ConfigError;
use crate::keys;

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

/// The names of the built-in gain schedules.
pub const SCHEDULE_NAMES: [&str; 1] = ["passive-knee-flexion"];

/// The JSON text of a built-in gain schedule (controller keys over any configuration).
pub fn schedule_json(name: &str) -> Option<&'static str> {
    match name {
        "passive-knee-flexion" => Some(include_str!("../configs/schedules/passive-knee-flexion.json")),
        _ => None,
    }
}

/// Whether `name` names a built-in configuration: a paper configuration, a schedule, or
/// `configuration+schedule`.
pub fn is_builtin(name: &str) -> bool {
    split_schedule(name).is_some()
}

/// The paper configuration and the schedule (if any) a built-in name stands for.
fn split_schedule(name: &str) -> Option<(&str, Option<&str>)> {
    if preset_json(name).is_some() {
        return Some((name, None));
    }
    let (base, schedule) = name.split_once('+').unwrap_or(("gas-sol", name));
    (preset_json(base).is_some() && schedule_json(schedule).is_some()).then_some((base, Some(schedule)))
}

/// A built-in configuration by name (`gas-sol`, `sol+passive-knee-flexion`, ...; the schedule's
/// configurations are named `base+schedule`).
pub fn preset(name: &str) -> Result<Config, ConfigError> {
    let (base, schedule) = split_schedule(name).ok_or_else(|| ConfigError::UnknownPreset(name.to_string()))?;
    let Some(schedule) = schedule else { return from_json_str(preset_json(base).expect("split_schedule checked it")) };
    // The schedule is a partial file over its configuration, named for both.
    let mut partial = parse(schedule_json(schedule).expect("split_schedule checked it"))?;
    partial["base"] = base.into();
    partial["name"] = format!("{base}+{schedule}").into();
    from_json_value(partial)
}

fn parse(text: &str) -> Result<Value, ConfigError> {
    serde_json::from_str(text).map_err(|e| ConfigError::Json(e.to_string()))
}

/// Parses a configuration from JSON text: a whole one, or a partial one with a `"base"` preset.
pub fn from_json_str(text: &str) -> Result<Config, ConfigError> {
    from_json_value(parse(text)?)
}

/// A configuration from a JSON value: a whole one, or a partial one with a `"base"` preset.
fn from_json_value(mut value: Value) -> Result<Config, ConfigError> {
    if let Some(obj) = value.as_object_mut()
        && let Some(base) = obj.remove("base")
    {
        let base_name = base
            .as_str()
            .ok_or_else(|| ConfigError::Field { path: "base".into(), message: "must be a preset name".into() })?;
        // Over the base as the model reads it (keys its file leaves to their defaults included).
        let mut merged = serde_json::to_value(preset(base_name)?).map_err(|e| ConfigError::Json(e.to_string()))?;
        merge(&mut merged, value, "")?;
        value = merged;
    }
    from_value(value)
}

/// The built-in configuration numbered `number` in the paper's order (1 = gas-sol, 2 = sol,
/// 3 = gas), as the FMUs' `configuration` parameter numbers them.
pub fn by_number(number: i32) -> Option<Config> {
    let name = PRESET_NAMES.get(usize::try_from(number).ok()?.checked_sub(1)?)?;
    Some(preset(name).expect("the built-in configurations are valid"))
}

/// The number of the built-in configuration `name` (1 = gas-sol, 2 = sol, 3 = gas).
pub fn number_of(name: &str) -> Option<i32> {
    PRESET_NAMES.iter().position(|n| *n == name).map(|i| i as i32 + 1)
}

/// Applies `section.key=value` overrides (a number, or `true`/`false` for a switch), then validates.
pub fn apply_overrides(config: &Config, sets: &[String]) -> Result<Config, ConfigError> {
    let values = sets
        .iter()
        .map(|set| {
            let (path, raw) = set
                .split_once('=')
                .ok_or_else(|| ConfigError::Field { path: set.clone(), message: "expected NAME=VALUE".into() })?;
            let (path, raw) = (path.trim(), raw.trim());
            let key = keys::find::<Config>(path)?;
            let value = match raw {
                "true" if key.is_switch() => 1.0,
                "false" if key.is_switch() => 0.0,
                _ => raw.parse::<f64>().map_err(|_| ConfigError::Field {
                    path: path.to_string(),
                    message: format!("`{raw}` is not {}", if key.is_switch() { "true or false" } else { "a number" }),
                })?,
            };
            Ok((path.to_string(), value))
        })
        .collect::<Result<Vec<_>, ConfigError>>()?;
    keys::with_values(config, &values)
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
                let slot = b.get_mut(&k).ok_or_else(|| keys::unknown::<Config>(&path))?;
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
        let nearest = keys::nearest::<Config>;
        assert_eq!(nearest("k_gas_n_per_mm"), Some("springs.k_gas_n_per_mm"));
        assert_eq!(nearest("controller.hip_kp"), Some("controller.hip_kp_a_per_rad"));
        // Nothing near: no guess.
        assert_eq!(nearest("motor.foo"), None);
        assert_eq!(nearest("weather.rain_mm"), None);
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
