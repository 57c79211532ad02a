//! The configuration as FMU parameters: every numeric or boolean key of a configuration section
//! becomes one parameter named by its key (`springs.k_sol_n_per_mm`), with the unit its suffix
//! names and the meaning and source of the model's parameter table (`parameter_docs`, from which
//! docs/parameters.md is generated). An integer parameter `configuration` selects the paper
//! configuration the others start from; a parameter set explicitly overrides it, whatever the order.

use std::collections::BTreeMap;

use ecowalker_model::{Config, ConfigError, parameter_docs, presets};
use serde_json::Value;

use ecowalker_model::units;

/// Whether a parameter is a number or a switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamKind {
    Real,
    Boolean,
}

/// One configuration key exposed as a parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    pub key: String,
    pub kind: ParamKind,
    pub unit: Option<&'static str>,
    pub description: String,
}

/// The configuration keys of `sections`, except `excluded`, in the configuration's order.
pub fn table(sections: &[&str], excluded: &[&str]) -> Vec<Param> {
    let base = serde_json::to_value(preset(1)).expect("a configuration serialises");
    let mut out = Vec::new();
    for &section in sections {
        let Some(Value::Object(fields)) = base.get(section) else { continue };
        for (field, value) in fields {
            let key = format!("{section}.{field}");
            if excluded.contains(&key.as_str()) {
                continue;
            }
            let kind = if value.is_boolean() { ParamKind::Boolean } else { ParamKind::Real };
            let unit = if kind == ParamKind::Real { units::of_config_key(field) } else { None };
            out.push(Param { description: documented(&key), key, kind, unit });
        }
    }
    out
}

/// "meaning Source: ..." from the model's parameter table.
fn documented(key: &str) -> String {
    parameter_docs::doc(key).map(|d| format!("{} Source: {}.", d.meaning, d.source_text())).unwrap_or_default()
}

/// The built-in configuration with FMU index `index` (1 = gas-sol, 2 = sol, 3 = gas).
fn preset(index: i32) -> Config {
    let name = presets::PRESET_NAMES[(index.clamp(1, 3) - 1) as usize];
    presets::preset(name).expect("built-in configurations are valid")
}

/// The `configuration` index of a paper configuration (1 = gas-sol, 2 = sol, 3 = gas).
pub fn configuration_index(name: &str) -> Option<i32> {
    presets::PRESET_NAMES.iter().position(|n| *n == name).map(|i| i as i32 + 1)
}

/// The text of the `configuration` parameter's description.
pub fn configuration_description() -> String {
    let names: Vec<String> =
        presets::PRESET_NAMES.iter().enumerate().map(|(i, n)| format!("{} = {n}", i + 1)).collect();
    format!(
        "Paper configuration the other parameters start from ({}); a parameter set explicitly keeps its value.",
        names.join(", ")
    )
}

/// The parameter values of one instance: a configuration and the keys set on top of it.
#[derive(Debug, Clone)]
pub struct ParamValues {
    configuration: i32,
    overrides: BTreeMap<String, Value>,
    /// Every key's value now (a cache: importers read all parameters at every step).
    effective: BTreeMap<String, f64>,
}

impl PartialEq for ParamValues {
    fn eq(&self, other: &Self) -> bool {
        self.configuration == other.configuration && self.overrides == other.overrides
    }
}

impl Default for ParamValues {
    fn default() -> Self {
        let mut p = ParamValues { configuration: 1, overrides: BTreeMap::new(), effective: BTreeMap::new() };
        p.validate_and_refresh().expect("the built-in configuration is valid");
        p
    }
}

fn number(v: &Value) -> f64 {
    v.as_f64().or_else(|| v.as_bool().map(|b| f64::from(u8::from(b)))).unwrap_or(f64::NAN)
}

/// Every numeric (and boolean) leaf of a configuration's JSON by its dotted key.
fn flatten(v: &Value) -> BTreeMap<String, f64> {
    ecowalker_model::parameter_docs::leaves(v).iter().map(|(k, x)| (k.clone(), number(x))).collect()
}

impl ParamValues {
    pub fn configuration(&self) -> i32 {
        self.configuration
    }

    pub fn set_configuration(&mut self, index: i32) -> Result<(), String> {
        if !(1..=3).contains(&index) {
            return Err(format!("configuration must be 1, 2 or 3 ({}), got {index}", configuration_description()));
        }
        self.configuration = index;
        // Not validated here: the overrides were valid keys, and the whole is checked at initialisation.
        let value = self.value().map_err(|e| e.to_string())?;
        self.effective = flatten(&value);
        Ok(())
    }

    /// The selected preset with the overrides written in, as JSON; an override naming no key is an error.
    fn value(&self) -> Result<Value, ConfigError> {
        let mut value = serde_json::to_value(preset(self.configuration)).expect("a configuration serialises");
        for (key, v) in &self.overrides {
            let slot = key.split('.').try_fold(&mut value, |node, part| node.get_mut(part));
            *slot.ok_or_else(|| ConfigError::UnknownKey(key.clone()))? = v.clone();
        }
        Ok(value)
    }

    /// Validates the configuration now and, when it is valid, refreshes the cached values from the
    /// same JSON (one round trip for both).
    fn validate_and_refresh(&mut self) -> Result<(), ConfigError> {
        let value = self.value()?;
        presets::from_value(value.clone())?;
        self.effective = flatten(&value);
        Ok(())
    }

    /// What these values are, for the log: the configuration and every parameter set away from it.
    pub fn describe(&self) -> String {
        let base = preset(self.configuration);
        let defaults = flatten(&serde_json::to_value(&base).expect("a configuration serialises"));
        let changed: Vec<String> = self
            .overrides()
            .filter(|(k, v, _)| defaults.get(*k).is_none_or(|d| d.to_bits() != v.to_bits()))
            .map(|(k, v, _)| {
                format!("{k} = {v} (the configuration's {})", defaults.get(k).copied().unwrap_or(f64::NAN))
            })
            .collect();
        let set = if changed.is_empty() {
            "no parameter changed from it".to_string()
        } else {
            format!("{} parameter(s) changed from it: {}", changed.len(), changed.join(", "))
        };
        format!("configuration {} ({}); {set}", self.configuration, base.name)
    }

    /// The effective configuration: the selected preset with the overrides, validated.
    pub fn config(&self) -> Result<Config, ConfigError> {
        presets::from_value(self.value()?)
    }

    /// The value of `key` now (an override, or the selected configuration's).
    pub fn get(&self, key: &str) -> f64 {
        self.effective.get(key).copied().unwrap_or(f64::NAN)
    }

    /// Sets `key`; refused (and not kept) when the value makes the configuration invalid.
    pub fn set(&mut self, param: &Param, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("parameter {}: value must be finite, got {value}", param.key));
        }
        let new = match param.kind {
            ParamKind::Real => serde_json::Number::from_f64(value).map(Value::Number).expect("finite"),
            ParamKind::Boolean => Value::Bool(value != 0.0),
        };
        let old = self.overrides.insert(param.key.clone(), new);
        if let Err(e) = self.validate_and_refresh() {
            match old {
                Some(v) => self.overrides.insert(param.key.clone(), v),
                None => self.overrides.remove(&param.key),
            };
            return Err(format!("parameter {} = {value} refused: {e}", param.key));
        }
        Ok(())
    }

    /// The overrides, for serialisation: (key, value as f64, is boolean).
    pub fn overrides(&self) -> impl Iterator<Item = (&str, f64, bool)> {
        self.overrides.iter().map(|(k, v)| {
            (
                k.as_str(),
                v.as_f64().or_else(|| v.as_bool().map(|b| f64::from(u8::from(b)))).unwrap_or(0.0),
                v.is_boolean(),
            )
        })
    }

    /// Restores from serialised parts (validated).
    pub fn from_parts(configuration: i32, overrides: Vec<(String, f64, bool)>) -> Result<Self, String> {
        let mut p = ParamValues::default();
        p.set_configuration(configuration)?;
        for (key, value, boolean) in overrides {
            let v = if boolean {
                Value::Bool(value != 0.0)
            } else {
                Value::Number(serde_json::Number::from_f64(value).ok_or("non-finite parameter in saved state")?)
            };
            p.overrides.insert(key, v);
        }
        p.validate_and_refresh().map_err(|e| format!("saved state has an invalid configuration: {e}"))?;
        Ok(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_has_a_description_and_known_unit() {
        for p in table(&["body", "springs", "stops", "contact", "motor", "controller", "protocol"], &[]) {
            assert!(!p.description.is_empty(), "{} has no description", p.key);
            if let Some(u) = p.unit {
                assert!(units::lookup(u).is_some(), "{}: unit {u} not defined", p.key);
            }
        }
    }

    /// Every real parameter declares its key's range, the start value lies in it, and the FMU
    /// refuses a value just outside it (what an importer reading min/max expects).
    #[test]
    fn declared_ranges_are_what_the_fmu_accepts() {
        let all = ["body", "springs", "stops", "contact", "motor", "controller", "protocol"];
        let params = table(&all, &[]);
        let rows = crate::params_vars::rows(&params);
        let mut checked = 0;
        for v in rows.iter().filter(|v| v.ty == crate::variables::VarType::Real) {
            let p = params.iter().find(|p| p.key == v.name).unwrap();
            let lo = v.min.unwrap_or_else(|| panic!("{} declares no min", v.name));
            let start = v.start.unwrap();
            assert!(start >= lo && v.max.is_none_or(|hi| start <= hi), "{}: start {start} outside", v.name);
            let mut values = ParamValues::default();
            // (A positive key declares the smallest normal number: zero is refused.)
            let below = match lo {
                0.0 => -1e-9,
                f64::MIN_POSITIVE => 0.0,
                _ => lo - lo.abs() * 1e-6,
            };
            assert!(values.set(p, below).is_err(), "{} = {below} (below min {lo}) accepted", v.name);
            if let Some(hi) = v.max {
                let above = hi + hi.abs().max(1.0) * 1e-6;
                assert!(values.set(p, above).is_err(), "{} = {above} (above max {hi}) accepted", v.name);
            }
            checked += 1;
        }
        assert!(checked > 80, "{checked} real parameters");
    }

    #[test]
    fn overrides_win_over_the_configuration_in_any_order() {
        let params = table(&["springs"], &[]);
        let k_gas = params.iter().find(|p| p.key == "springs.k_gas_n_per_mm").unwrap();
        let mut v = ParamValues::default();
        v.set(k_gas, 2.0).unwrap();
        v.set_configuration(2).unwrap();
        assert_eq!(v.get("springs.k_gas_n_per_mm"), 2.0);
        assert_eq!(v.get("springs.k_sol_n_per_mm"), 6.1);
        assert_eq!(v.config().unwrap().springs.k_gas_n_per_mm, 2.0);
        let e = v.set(k_gas, -1.0).unwrap_err();
        assert!(e.contains("springs.k_gas_n_per_mm"), "{e}");
        assert_eq!(v.get("springs.k_gas_n_per_mm"), 2.0, "a refused value is not kept");
    }
}
