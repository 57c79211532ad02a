//! The configuration as FMU parameters: every key of a configuration section becomes one
//! parameter named by its key (`springs.k_sol_n_per_mm`), with the unit, range, meaning and source
//! of the model's key table (`ecowalker_model::keys`, from which docs/parameters.md is generated). An
//! integer parameter `configuration` selects the paper configuration the others start from; a
//! parameter set explicitly overrides it, whatever the order.

use std::collections::BTreeMap;

use ecowalker_model::keys::{self, Key};
use ecowalker_model::{Config, ConfigError, presets};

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
    /// Its place in the key table, so that a get or set goes straight to its field.
    index: usize,
}

impl Param {
    fn key(&self) -> &'static Key<Config> {
        &keys::all::<Config>()[self.index]
    }

    /// The key's range on its own (what the FMU accepts, declared as min and max).
    pub fn bounds(&self) -> (f64, f64) {
        self.key().range.bounds()
    }
}

/// The configuration keys of `sections`, except `excluded`: section by section in the order given,
/// each section's keys in alphabetical order (the FMUs' value references, which importers keep,
/// were numbered in that order).
pub fn table(sections: &[&str], excluded: &[&str]) -> Vec<Param> {
    let all = keys::all::<Config>();
    let mut out = Vec::new();
    for &section in sections {
        let mut of: Vec<(usize, &Key<Config>)> = all
            .iter()
            .enumerate()
            .filter(|(_, k)| k.path.split('.').next() == Some(section) && !excluded.contains(&k.path))
            .collect();
        of.sort_by_key(|(_, k)| k.path);
        out.extend(of.into_iter().map(|(index, k)| Param {
            key: k.path.to_string(),
            kind: if k.is_switch() { ParamKind::Boolean } else { ParamKind::Real },
            unit: k.unit(),
            description: format!("{} Source: {}.", k.meaning(), k.origin.text()),
            index,
        }));
    }
    out
}

/// The built-in configuration with FMU index `index` (1 = gas-sol, 2 = sol, 3 = gas).
fn preset(index: i32) -> Result<Config, String> {
    presets::by_number(index)
        .ok_or_else(|| format!("configuration must be 1, 2 or 3 ({}), got {index}", configuration_description()))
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
    overrides: BTreeMap<String, f64>,
    /// The selected configuration with the overrides set (each checked against its key's range;
    /// the whole is validated by [`ParamValues::config`]).
    config: Config,
}

impl PartialEq for ParamValues {
    fn eq(&self, other: &Self) -> bool {
        self.configuration == other.configuration
            && self.overrides.len() == other.overrides.len()
            && self.overrides.iter().zip(&other.overrides).all(|(a, b)| a.0 == b.0 && a.1.to_bits() == b.1.to_bits())
    }
}

impl Default for ParamValues {
    fn default() -> Self {
        ParamValues { configuration: 1, overrides: BTreeMap::new(), config: preset(1).expect("1 is gas-sol") }
    }
}

impl ParamValues {
    pub fn configuration(&self) -> i32 {
        self.configuration
    }

    /// Selects the paper configuration `index`; the keys set explicitly keep their values.
    pub fn set_configuration(&mut self, index: i32) -> Result<(), String> {
        let mut config = preset(index)?;
        for (key, v) in &self.overrides {
            keys::set(&mut config, key, *v).map_err(|e| e.to_string())?;
        }
        self.configuration = index;
        self.config = config;
        Ok(())
    }

    /// What these values are, for the log: the configuration and every parameter set away from it.
    pub fn describe(&self) -> String {
        let base = preset(self.configuration).expect("a selected configuration exists");
        let changed: Vec<String> = self
            .overrides
            .iter()
            .filter_map(|(k, v)| {
                let default = keys::get(&base, k).unwrap_or(f64::NAN);
                (default.to_bits() != v.to_bits()).then(|| format!("{k} = {v} (the configuration's {default})"))
            })
            .collect();
        let set = if changed.is_empty() {
            "no parameter changed from it".to_string()
        } else {
            format!("{} parameter(s) changed from it: {}", changed.len(), changed.join(", "))
        };
        format!("configuration {} ({}); {set}", self.configuration, base.name)
    }

    /// The effective configuration: the selected preset with the overrides, validated as a whole.
    pub fn config(&self) -> Result<Config, ConfigError> {
        self.config.validate()?;
        Ok(self.config.clone())
    }

    /// The value of `param` now (an override, or the selected configuration's).
    pub fn value(&self, param: &Param) -> f64 {
        (param.key().get)(&self.config)
    }

    /// The selected configuration with the overrides, as it is now (not validated as a whole).
    pub fn current(&self) -> &Config {
        &self.config
    }

    /// Sets `param`, checked against its key's range; a refused value is not kept.
    pub fn set(&mut self, param: &Param, value: f64) -> Result<(), String> {
        keys::set(&mut self.config, &param.key, value)
            .map_err(|e| format!("parameter {} = {value} refused: {e}", param.key))?;
        self.overrides.insert(param.key.clone(), value);
        Ok(())
    }

    /// The overrides, for serialisation: (key, value, is a switch).
    pub fn overrides(&self) -> impl Iterator<Item = (&str, f64, bool)> {
        self.overrides.iter().map(|(k, v)| (k.as_str(), *v, keys::find::<Config>(k).is_ok_and(|k| k.is_switch())))
    }

    /// Restores from serialised parts (validated).
    pub fn from_parts(configuration: i32, overrides: Vec<(String, f64, bool)>) -> Result<Self, String> {
        let mut p = ParamValues::default();
        p.set_configuration(configuration)?;
        for (key, value, _) in overrides {
            keys::set(&mut p.config, &key, value).map_err(|e| format!("saved state has an invalid parameter: {e}"))?;
            p.overrides.insert(key, value);
        }
        p.config().map_err(|e| format!("saved state has an invalid configuration: {e}"))?;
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
                assert!(ecowalker_model::units::lookup(u).is_some(), "{}: unit {u} not defined", p.key);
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
        assert_eq!(v.current().springs.k_gas_n_per_mm, 2.0);
        assert_eq!(v.current().springs.k_sol_n_per_mm, 6.1);
        assert_eq!(v.config().unwrap().springs.k_gas_n_per_mm, 2.0);
        let e = v.set(k_gas, -1.0).unwrap_err();
        assert!(e.contains("springs.k_gas_n_per_mm"), "{e}");
        assert_eq!(v.current().springs.k_gas_n_per_mm, 2.0, "a refused value is not kept");
    }
}
