//! docs/parameters.md lists every configuration key with the built-in configurations' values.

use ecowalker_model::presets;
use serde_json::Value;

fn leaves(v: &Value, prefix: &str, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                leaves(x, &p, out);
            }
        }
        _ => out.push((prefix.to_string(), v.clone())),
    }
}

#[test]
fn every_parameter_is_documented_with_its_values() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/parameters.md")).unwrap();
    let rows: Vec<Vec<String>> = doc
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|l| l.split('|').map(|c| c.trim().trim_matches('`').to_string()).collect())
        .collect();
    let presets: Vec<Value> =
        presets::PRESET_NAMES.iter().map(|n| serde_json::from_str(presets::preset_json(n).unwrap()).unwrap()).collect();
    let mut keys = Vec::new();
    leaves(&presets[0], "", &mut keys);
    let mut missing = Vec::new();
    for (key, _) in keys.iter().filter(|(k, _)| k != "name") {
        let Some(row) = rows.iter().find(|r| r[1] == *key) else {
            missing.push(key.clone());
            continue;
        };
        for (i, p) in presets.iter().enumerate() {
            let value = key.split('.').fold(p, |v, part| &v[part]);
            let documented: Value = serde_json::from_str(&row[2 + i]).unwrap();
            assert!(
                value.as_f64() == documented.as_f64() && value.as_bool() == documented.as_bool(),
                "{key} in {}: docs say {documented}, configuration has {value}",
                presets::PRESET_NAMES[i]
            );
        }
        assert!(!row[5].is_empty() && !row[6].is_empty(), "{key}: no source or meaning");
    }
    assert!(missing.is_empty(), "undocumented parameters: {missing:?}");
    assert_eq!(rows.len(), keys.len() - 1, "the table lists keys the configuration does not have");
}
