//! The plant's modelDescription.xml at the repository root is generated, never edited: it must be
//! what the variable table gives now. Refresh it with
//! `cargo run --release -p ecowalker -- fmu description > modelDescription.xml`.

use ecowalker_fmu::description::{Standard, model_description};
use ecowalker_fmu::plant;

#[test]
fn root_model_description_is_fresh() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription.xml");
    let checked_in = std::fs::read_to_string(path).expect("modelDescription.xml at the repository root");
    let generated = model_description(&plant::Table::new().component, Standard::Fmi2);
    assert!(
        checked_in == generated,
        "modelDescription.xml is stale: run `cargo run --release -p ecowalker -- fmu description > modelDescription.xml`"
    );
}

#[test]
fn every_variable_has_a_description_and_outputs_have_units() {
    for c in ecowalker_fmu::components() {
        for v in &c.variables {
            assert!(!v.description.is_empty(), "{}: {} has no description", c.model_identifier, v.name);
            if v.ty == ecowalker_fmu::variables::VarType::Real
                && !v.name.contains("fraction")
                && !v.name.contains("ratio")
            {
                // Dimensionless reals are the configuration's fractions, ratios, factors and counts.
                let dimensionless =
                    ["_factor", "_coefficient", "_steady", "_limit", "_cycles", "_rev", "_ratio", "_fraction"];
                assert!(
                    v.unit.is_some() || dimensionless.iter().any(|s| v.name.ends_with(s)),
                    "{}: {} has no unit",
                    c.model_identifier,
                    v.name
                );
            }
        }
    }
}

#[test]
fn controller_outputs_connect_to_plant_inputs_by_name() {
    let [plant, controller] = ecowalker_fmu::components();
    let links = ecowalker_fmu::package::connections(&plant, &controller);
    assert_eq!(links.len(), 8, "4 angles in, 4 currents out: {links:?}");
    for (from, to, name) in links {
        let (a, b) = if from == "plant" { (&plant, &controller) } else { (&controller, &plant) };
        assert_eq!(
            a.by_name(&name).unwrap().unit,
            b.by_name(&name).unwrap().unit,
            "{name} ({from} -> {to}): units differ"
        );
    }
}
