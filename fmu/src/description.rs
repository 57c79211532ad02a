//! modelDescription.xml for FMI 2.0 and 3.0, generated from a component's variable table.

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};

use crate::variables::{Causality, Component, VarType, Variable};
use ecowalker_model::units;

/// The FMI standard an FMU follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    pub const BOTH: [Standard; 2] = [Standard::Fmi2, Standard::Fmi3];

    /// Folder name in `target/fmu` (`fmi2`, `fmi3`).
    pub fn dir(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2",
            Standard::Fmi3 => "fmi3",
        }
    }
}

/// Log categories the FMUs report under.
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    ("logStatusError", "Calls that failed, and why"),
    ("logStatusWarning", "Warnings"),
    (
        "logInitialization",
        "What initialisation set up: the configuration, the parameters changed from it, the physics step or sample period (with debug logging on)",
    ),
    ("logAll", "Everything else (with debug logging on)"),
];

fn fmt(x: f64) -> String {
    // Rust's shortest round-trip form: the start value reads back to the same bits.
    // (in exponent form when tiny or huge, so that a bound like the smallest positive number stays short).
    if !x.is_finite() {
        "0".into()
    } else if x != 0.0 && !(1e-4..1e16).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// The XML text of `component`'s modelDescription.xml for `standard`.
pub fn model_description(component: &Component, standard: Standard) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let token = component.token();
    let generator = format!("ecowalker {}", env!("CARGO_PKG_VERSION"));
    write(&mut w, component, standard, &token, &generator).expect("writing XML to memory cannot fail");
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8");
    text.push('\n');
    text
}

// Long because: the description's elements are written in the order the standard gives them.
fn write(
    w: &mut Writer<Vec<u8>>,
    c: &Component,
    standard: Standard,
    token: &str,
    generator: &str,
) -> std::io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let root = w.create_element("fmiModelDescription");
    let root = match standard {
        Standard::Fmi2 => root.with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", c.model_identifier),
            ("guid", token),
            ("description", c.description),
            ("generationTool", generator),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ]),
        Standard::Fmi3 => root.with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", c.model_identifier),
            ("instantiationToken", token),
            ("description", c.description),
            ("generationTool", generator),
            ("variableNamingConvention", "structured"),
        ]),
    };
    root.write_inner_content(|w| {
        let cs = w.create_element("CoSimulation").with_attribute(("modelIdentifier", c.model_identifier));
        match standard {
            Standard::Fmi2 => cs
                .with_attributes([
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canInterpolateInputs", "false"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("canRunAsynchronuously", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("providesDirectionalDerivative", "false"),
                ])
                .write_empty()?,
            Standard::Fmi3 => cs
                .with_attributes([
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("hasEventMode", "false"),
                    ("providesIntermediateUpdate", "false"),
                    ("canReturnEarlyAfterIntermediateUpdate", "false"),
                    ("providesEvaluateDiscreteStates", "false"),
                ])
                .write_empty()?,
        };
        write_units(w, c, standard)?;
        if standard == Standard::Fmi3 {
            write_types3(w, c)?;
        }
        w.create_element("LogCategories").write_inner_content(|w| {
            for (name, description) in LOG_CATEGORIES {
                w.create_element("Category")
                    .with_attributes([("name", name), ("description", description)])
                    .write_empty()?;
            }
            Ok(())
        })?;
        w.create_element("DefaultExperiment")
            .with_attributes([("startTime", "0"), ("stopTime", "10"), ("stepSize", &fmt(c.default_step))])
            .write_empty()?;
        w.create_element("ModelVariables").write_inner_content(|w| match standard {
            Standard::Fmi2 => write_variables2(w, c),
            Standard::Fmi3 => write_variables3(w, c),
        })?;
        w.create_element("ModelStructure").write_inner_content(|w| write_structure(w, c, standard))?;
        Ok(())
    })?;
    Ok(())
}

fn write_units(w: &mut Writer<Vec<u8>>, c: &Component, standard: Standard) -> std::io::Result<()> {
    let used: Vec<&units::Unit> = units::UNITS
        .iter()
        .filter(|u| (standard == Standard::Fmi3 && u.name == "s") || c.variables.iter().any(|v| v.unit == Some(u.name)))
        .collect();
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for u in used {
            // FMI 3.0: units with an ampere exponent are declared without their BaseUnit, because
            // the `fmi` crate 0.8 (fmi-schema) reads that attribute as `a`, not the standard's `A`,
            // and refuses the whole description. BaseUnit is optional; the unit names stay.
            if standard == Standard::Fmi3 && u.a != 0 {
                w.create_element("Unit").with_attribute(("name", u.name)).write_empty()?;
                continue;
            }
            w.create_element("Unit").with_attribute(("name", u.name)).write_inner_content(|w| {
                let mut attrs: Vec<(&str, String)> = Vec::new();
                for (name, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("A", u.a), ("rad", u.rad)] {
                    if e != 0 {
                        attrs.push((name, e.to_string()));
                    }
                }
                if u.factor != 1.0 {
                    attrs.push(("factor", fmt(u.factor)));
                }
                w.create_element("BaseUnit")
                    .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
                    .write_empty()?;
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// FMI 3.0: one Float64Type per unit, named by the unit; variables refer to it by `declaredType`
/// (the `fmi` crate 0.8 reads `declaredType` but refuses a `unit` attribute on a variable).
fn write_types3(w: &mut Writer<Vec<u8>>, c: &Component) -> std::io::Result<()> {
    let used: Vec<&units::Unit> =
        units::UNITS.iter().filter(|u| u.name == "s" || c.variables.iter().any(|v| v.unit == Some(u.name))).collect();
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for u in used {
            w.create_element("Float64Type").with_attributes([("name", u.name), ("unit", u.name)]).write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

fn variability(v: &Variable) -> &'static str {
    match (v.causality, v.ty) {
        (Causality::Parameter, _) => "fixed",
        (_, VarType::Real) => "continuous",
        _ => "discrete",
    }
}

fn write_variables2(w: &mut Writer<Vec<u8>>, c: &Component) -> std::io::Result<()> {
    for v in &c.variables {
        let vr = v.vr.to_string();
        let sv = w.create_element("ScalarVariable").with_attributes([
            ("name", v.name.as_str()),
            ("valueReference", &vr),
            ("description", &v.description),
            ("causality", v.causality.name()),
            ("variability", variability(v)),
        ]);
        sv.write_inner_content(|w| {
            let mut attrs: Vec<(&str, String)> = Vec::new();
            value_attributes(v, "unit", &mut attrs);
            let tag = match v.ty {
                VarType::Real => "Real",
                VarType::Integer => "Integer",
                VarType::Boolean => "Boolean",
            };
            w.create_element(tag).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str()))).write_empty()?;
            Ok(())
        })?;
    }
    Ok(())
}

/// The unit (under `unit_key`: FMI 2.0 `unit`, FMI 3.0 `declaredType`), start, min and max.
fn value_attributes(v: &Variable, unit_key: &'static str, attrs: &mut Vec<(&'static str, String)>) {
    if let Some(u) = v.unit {
        attrs.push((unit_key, u.to_string()));
    }
    if let Some(s) = v.start {
        attrs.push(("start", start_text(v.ty, s)));
    }
    if let Some(m) = v.min {
        attrs.push(("min", fmt(m)));
    }
    if let Some(m) = v.max {
        attrs.push(("max", fmt(m)));
    }
}

fn start_text(ty: VarType, s: f64) -> String {
    match ty {
        VarType::Boolean => (if s != 0.0 { "true" } else { "false" }).into(),
        VarType::Integer => format!("{}", s as i64),
        VarType::Real => fmt(s),
    }
}

fn write_variables3(w: &mut Writer<Vec<u8>>, c: &Component) -> std::io::Result<()> {
    w.create_element("Float64")
        .with_attributes([
            ("name", "time"),
            ("valueReference", "0"),
            ("causality", "independent"),
            ("variability", "continuous"),
            ("declaredType", "s"),
            ("description", "Simulation time"),
        ])
        .write_empty()?;
    for v in &c.variables {
        let tag = match v.ty {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
        };
        let mut attrs: Vec<(&str, String)> = vec![
            ("name", v.name.clone()),
            ("valueReference", v.vr.to_string()),
            ("description", v.description.clone()),
            ("causality", v.causality.name().into()),
            ("variability", variability(v).into()),
        ];
        value_attributes(v, "declaredType", &mut attrs);
        w.create_element(tag).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str()))).write_empty()?;
    }
    Ok(())
}

fn write_structure(w: &mut Writer<Vec<u8>>, c: &Component, standard: Standard) -> std::io::Result<()> {
    // FMI 2.0 refers to variables by 1-based index in ModelVariables, FMI 3.0 by value reference.
    let reference = |i: usize, v: &Variable| match standard {
        Standard::Fmi2 => (i + 1).to_string(),
        Standard::Fmi3 => v.vr.to_string(),
    };
    // Each input's reference in this standard, by value reference.
    let inputs: Vec<(u32, String)> = c
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(i, v)| (v.vr, reference(i, v)))
        .collect();
    let outputs: Vec<(usize, &Variable)> =
        c.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    let deps = |v: &Variable| {
        let refs: Vec<&str> =
            inputs.iter().filter(|(vr, _)| v.depends_on.contains(vr)).map(|(_, r)| r.as_str()).collect();
        refs.join(" ")
    };
    match standard {
        Standard::Fmi2 => {
            w.create_element("Outputs").write_inner_content(|w| {
                for &(i, v) in &outputs {
                    let index = reference(i, v);
                    w.create_element("Unknown")
                        .with_attributes([("index", index.as_str()), ("dependencies", &deps(v))])
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("InitialUnknowns").write_inner_content(|w| {
                for &(i, v) in &outputs {
                    let index = reference(i, v);
                    w.create_element("Unknown").with_attribute(("index", index.as_str())).write_empty()?;
                }
                Ok(())
            })?;
        }
        Standard::Fmi3 => {
            for &(i, v) in &outputs {
                let vr = reference(i, v);
                w.create_element("Output")
                    .with_attributes([("valueReference", vr.as_str()), ("dependencies", &deps(v))])
                    .write_empty()?;
            }
            for &(i, v) in &outputs {
                let vr = reference(i, v);
                w.create_element("InitialUnknown").with_attribute(("valueReference", vr.as_str())).write_empty()?;
            }
        }
    }
    Ok(())
}
