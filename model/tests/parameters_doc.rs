//! The parameter table in code (`parameter_docs`) documents every configuration key, once, and no
//! key the configuration does not have. (docs/parameters.md is generated from it; a test of the
//! `ecowalker` crate fails when the committed file is stale.)

use ecowalker_model::parameter_docs::{self, PARAMETERS};
use ecowalker_model::presets;

#[test]
fn every_configuration_key_is_documented_once() {
    for name in presets::PRESET_NAMES {
        let config = serde_json::to_value(presets::preset(name).unwrap()).unwrap();
        let keys: Vec<String> = parameter_docs::leaves(&config).into_iter().map(|(k, _)| k).collect();
        let mut documented: Vec<&str> = PARAMETERS.iter().map(|d| d.key).collect();
        let missing: Vec<&String> = keys.iter().filter(|k| !documented.contains(&k.as_str())).collect();
        assert!(missing.is_empty(), "{name}: undocumented keys {missing:?}");
        let extra: Vec<&&str> = documented.iter().filter(|d| !keys.iter().any(|k| k == *d)).collect();
        assert!(extra.is_empty(), "documented keys the configuration does not have: {extra:?}");
        documented.sort();
        let n = documented.len();
        documented.dedup();
        assert_eq!(documented.len(), n, "a key documented twice");
    }
    for d in PARAMETERS {
        assert!(d.meaning.ends_with('.') && d.meaning.len() > 10, "{}: meaning `{}`", d.key, d.meaning);
    }
}

#[test]
fn the_markdown_table_has_one_row_per_key_with_the_presets_values() {
    let table = parameter_docs::markdown_table();
    let row = table.lines().find(|l| l.starts_with("| `springs.k_sol_n_per_mm`")).unwrap();
    // Table II: SOL stiffness 4.5 / 6.1 / 0 N/mm in GAS+SOL / SOL / GAS.
    assert_eq!(
        row,
        "| `springs.k_sol_n_per_mm` | 4.5 | 6.1 | 0.0 | paper | Soleus spring stiffness (paper, Table II). |"
    );
    assert_eq!(table.lines().count(), PARAMETERS.len() + 2);
    assert!(!table.contains("(undocumented)") && !table.contains("| - |"));
}
