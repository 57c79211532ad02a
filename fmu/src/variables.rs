//! The variable table of a component: one row per FMI variable, from which the modelDescription.xml
//! of both standards, the value-reference dispatch of the C ABI and the instantiation token are all
//! derived (never written by hand).

use sha2::{Digest, Sha256};

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI base type (`Real`/`Float64`, `Integer`/`Int32`, `Boolean`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// One variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub unit: Option<&'static str>,
    pub description: String,
    /// Start value (parameters and inputs; booleans as 0/1).
    pub start: Option<f64>,
    /// Bounds declared in the description (a real parameter's are its configuration key's range).
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The inputs (by value reference) that an output depends on directly: a change of one of them
    /// changes the output at once, without a step (declared in the description's `dependencies`).
    pub depends_on: Vec<u32>,
}

impl Variable {
    pub fn real(name: impl Into<String>, vr: u32, causality: Causality, unit: Option<&'static str>) -> Self {
        Variable {
            name: name.into(),
            vr,
            ty: VarType::Real,
            causality,
            unit,
            description: String::new(),
            start: None,
            min: None,
            max: None,
            depends_on: Vec::new(),
        }
    }

    pub fn describe(mut self, text: impl Into<String>) -> Self {
        self.description = text.into();
        self
    }

    pub fn start(mut self, value: f64) -> Self {
        self.start = Some(value);
        self
    }
}

/// What an FMU is: its identifier, its description text and its variables.
#[derive(Debug, Clone)]
pub struct Component {
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub variables: Vec<Variable>,
    /// Default communication step of the experiment, s.
    pub default_step: f64,
    /// Position in `variables` by value reference (importers look up every value of every step).
    index: Vec<Option<usize>>,
}

impl Component {
    pub fn new(
        model_identifier: &'static str,
        description: &'static str,
        variables: Vec<Variable>,
        default_step: f64,
    ) -> Self {
        let len = variables.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let mut index = vec![None; len];
        for (i, v) in variables.iter().enumerate() {
            index[v.vr as usize] = Some(i);
        }
        Component { model_identifier, description, variables, default_step, index }
    }

    /// The variable with value reference `vr`.
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        self.index.get(vr as usize).copied().flatten().map(|i| &self.variables[i])
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The GUID (FMI 2.0) and instantiation token (FMI 3.0): a hash of the variable table and the
    /// program's version, so a description from another build is refused at instantiation.
    pub fn token(&self) -> String {
        let mut h = Sha256::new();
        h.update(self.model_identifier.as_bytes());
        h.update(env!("CARGO_PKG_VERSION").as_bytes());
        for v in &self.variables {
            let row = format!("{}|{}|{:?}|{:?}|{:?}|{:?}\n", v.name, v.vr, v.ty, v.causality, v.unit, v.start);
            h.update(row.as_bytes());
        }
        let d = h.finalize();
        let hex: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
        format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
    }
}
