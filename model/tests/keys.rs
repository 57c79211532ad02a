//! The configuration's keys (`keys`): one per field, found by serde's own view of the
//! configuration so that a field cannot be left out; each read and set in its field alone; and
//! the table of docs/parameters.md generated from them. (A test of the `ecowalker` crate fails
//! when the committed docs/parameters.md is stale.)

use ecowalker_model::keys::{self, Range};
use ecowalker_model::{Config, presets};
use serde_json::Value;

/// Every number or switch in the configuration's JSON, by dotted path, with its value.
fn leaves(v: &Value, prefix: &str, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                leaves(x, &p, out);
            }
        }
        Value::String(_) => {}
        _ => out.push((prefix.to_string(), v.clone())),
    }
}

fn json_leaves(config: &Config) -> Vec<(String, Value)> {
    let mut out = Vec::new();
    leaves(&serde_json::to_value(config).unwrap(), "", &mut out);
    out
}

#[test]
fn every_field_is_a_key_once_with_its_text() {
    let all = keys::all::<Config>();
    for name in presets::PRESET_NAMES {
        let config = presets::preset(name).unwrap();
        let fields = json_leaves(&config);
        let mut paths: Vec<&str> = all.iter().map(|k| k.path).collect();
        paths.sort();
        let n = paths.len();
        paths.dedup();
        assert_eq!(paths.len(), n, "a key declared twice");
        // serde's view lists the fields in alphabetical order.
        let fields_paths: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
        assert_eq!(fields_paths, paths, "{name}: every field a key, every key a field");
        for (path, value) in &fields {
            let got = keys::get(&config, path).unwrap();
            let want = value.as_f64().or_else(|| value.as_bool().map(|b| f64::from(u8::from(b)))).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "{name}: {path}");
        }
    }
    for k in all {
        let meaning = k.meaning();
        assert!(meaning.ends_with('.') && meaning.len() > 10, "{}: meaning `{meaning}`", k.path);
        assert!(!meaning.contains("  "), "{}: `{meaning}`", k.path);
    }
}

/// Setting one key changes that value alone, checked against that key's range; a refused value
/// is not kept.
#[test]
fn a_key_is_set_alone_and_checked_against_its_range() {
    let base = presets::preset("gas-sol").unwrap();
    let before = json_leaves(&base);
    for k in keys::all::<Config>() {
        let mut c = base.clone();
        let (lo, hi) = k.range.bounds();
        let v = match k.range {
            Range::Switch => 1.0 - (k.get)(&base),
            _ if hi < f64::MAX && 0.5 * (lo + hi) != (k.get)(&base) => 0.5 * (lo + hi),
            _ if hi < f64::MAX => 0.75 * hi + 0.25 * lo,
            _ => (k.get)(&base) * 1.5 + 1.0,
        };
        keys::set(&mut c, k.path, v).unwrap();
        assert_eq!(keys::get(&c, k.path).unwrap(), v, "{}", k.path);
        let changed: Vec<String> =
            json_leaves(&c).iter().zip(&before).filter(|(a, b)| a != b).map(|(a, _)| a.0.clone()).collect();
        assert_eq!(changed, [k.path], "setting {} changed", k.path);
        let outside = match k.range {
            Range::Switch => 2.0,
            Range::Between(lo, _) => lo - 1.0,
            Range::Positive | Range::NonNegative => -1.0,
        };
        let mut d = base.clone();
        match keys::set(&mut d, k.path, outside) {
            Ok(()) => panic!("{} = {outside} accepted", k.path),
            Err(e) => assert!(e.to_string().contains(k.path), "{e}"),
        }
        assert_eq!(d, base, "{}: a refused value is kept", k.path);
        assert!(keys::set(&mut d, k.path, f64::NAN).is_err(), "{}: NaN accepted", k.path);
    }
    let e = keys::set(&mut base.clone(), "springs.k_sol_n_per_m", 4.0).unwrap_err().to_string();
    assert!(e.contains("did you mean `springs.k_sol_n_per_mm`?"), "{e}");
}

#[test]
fn the_markdown_table_has_one_row_per_key_with_the_presets_values() {
    let configs: Vec<(&str, Config)> =
        presets::PRESET_NAMES.iter().map(|n| (*n, presets::preset(n).unwrap())).collect();
    let columns: Vec<(&str, &Config)> = configs.iter().map(|(n, c)| (*n, c)).collect();
    let table = keys::markdown_table(&columns);
    let row = table.lines().find(|l| l.starts_with("| `springs.k_sol_n_per_mm`")).unwrap();
    // Table II: SOL stiffness 4.5 / 6.1 / 0 N/mm in GAS+SOL / SOL / GAS.
    assert_eq!(
        row,
        "| `springs.k_sol_n_per_mm` | 4.5 | 6.1 | 0.0 | paper | Soleus spring stiffness (paper, Table II). |"
    );
    assert_eq!(table.lines().count(), keys::all::<Config>().len() + 2);
}
