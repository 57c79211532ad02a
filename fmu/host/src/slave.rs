//! One co-simulation FMU loaded with the `fmi` crate, FMI 2.0 or 3.0, addressed by variable name.

use std::collections::HashMap;
use std::path::Path;

use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::Fmi3Model as _;
use fmi::fmi3::{CoSimulation as _, Common as _, GetSet as _};
use fmi::schema::MajorVersion;
use fmi::schema::traits::FmiModelDescription;
use fmi::traits::FmiImport;

use crate::fmu_log;

/// What went wrong talking to an FMU.
#[derive(Debug, thiserror::Error)]
pub enum HostError {
    #[error("loading {path}: {message}")]
    Load { path: String, message: String },
    #[error("{fmu}: no variable called `{name}`")]
    UnknownVariable { fmu: String, name: String },
    #[error("{fmu} FMU: {message}")]
    Configuration { fmu: String, message: String },
    #[error("{fmu}: {call} failed: {message}")]
    Call { fmu: String, call: &'static str, message: String },
}

/// A variable as the host sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub causality: String,
}

enum Inner {
    V2 { _import: Box<fmi::fmi2::import::Fmi2Import>, instance: Box<fmi::fmi2::instance::InstanceCS> },
    V3 { _import: Box<fmi::fmi3::import::Fmi3Import>, instance: Box<fmi::fmi3::instance::InstanceCS> },
}

/// A loaded and instantiated FMU.
pub struct Slave {
    pub label: String,
    inner: Inner,
    vars: HashMap<String, Var>,
    order: Vec<String>,
}

fn load_err(path: &Path, e: impl std::fmt::Display) -> HostError {
    HostError::Load { path: path.display().to_string(), message: e.to_string() }
}

impl Slave {
    /// Loads `path` and instantiates it for co-simulation as `label`.
    pub fn load(path: &Path, label: &str) -> Result<Self, HostError> {
        fmu_log::install();
        let md = fmi::import::peek_descr_path(path).map_err(|e| load_err(path, e))?;
        let version = md.major_version().map_err(|e| load_err(path, e))?;
        let (inner, vars): (Inner, Vec<Var>) = match version {
            MajorVersion::FMI2 => {
                let import: fmi::fmi2::import::Fmi2Import =
                    fmi::import::from_path(path).map_err(|e| load_err(path, e))?;
                let vars = import
                    .model_description()
                    .model_variables
                    .variables
                    .iter()
                    .map(|v| Var {
                        name: v.name.clone(),
                        vr: v.value_reference,
                        causality: format!("{:?}", v.causality).to_lowercase(),
                    })
                    .collect();
                let instance = import.instantiate_cs(label, false, true).map_err(|e| load_err(path, e))?;
                (Inner::V2 { _import: Box::new(import), instance: Box::new(instance) }, vars)
            }
            MajorVersion::FMI3 => {
                let import: fmi::fmi3::import::Fmi3Import =
                    fmi::import::from_path(path).map_err(|e| load_err(path, e))?;
                let vars = import
                    .model_description()
                    .model_variables
                    .iter_abstract()
                    .map(|v| Var {
                        name: v.name().to_string(),
                        vr: v.value_reference(),
                        causality: format!("{:?}", v.causality()).to_lowercase(),
                    })
                    .collect();
                let instance =
                    import.instantiate_cs(label, false, true, false, false, &[]).map_err(|e| load_err(path, e))?;
                (Inner::V3 { _import: Box::new(import), instance: Box::new(instance) }, vars)
            }
            other => return Err(load_err(path, format!("unsupported FMI version {other:?}"))),
        };
        let order = vars.iter().map(|v| v.name.clone()).collect();
        let vars = vars.into_iter().map(|v| (v.name.clone(), v)).collect();
        Ok(Slave { label: label.to_string(), inner, vars, order })
    }

    /// The variable called `name`.
    pub fn var(&self, name: &str) -> Result<&Var, HostError> {
        self.vars.get(name).ok_or_else(|| HostError::UnknownVariable { fmu: self.label.clone(), name: name.into() })
    }

    /// The value reference of `name`.
    pub fn vr(&self, name: &str) -> Result<u32, HostError> {
        self.var(name).map(|v| v.vr)
    }

    /// Variables of a causality (`input`, `output`, `parameter`), in description order.
    pub fn names(&self, causality: &str) -> Vec<String> {
        self.order.iter().filter(|n| self.vars[*n].causality == causality).cloned().collect()
    }

    fn call<T, E: std::fmt::Debug>(&self, call: &'static str, r: Result<T, E>) -> Result<T, HostError> {
        r.map_err(|e| {
            // The FMU's own words, where it logged any.
            let said = fmu_log::take();
            let message = if said.is_empty() {
                format!("{e:?} (the FMU logged nothing)")
            } else {
                format!("{e:?}: {}", said.join("; "))
            };
            HostError::Call { fmu: self.label.clone(), call, message }
        })
    }

    pub fn set_integer(&mut self, name: &str, value: i32) -> Result<(), HostError> {
        let vr = self.vr(name)?;
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => {
                instance.set_integer(&[vr], &[value]).map(|_| ()).map_err(|e| format!("{e:?}"))
            }
            Inner::V3 { instance, .. } => instance.set_int32(&[vr], &[value]).map(|_| ()).map_err(|e| format!("{e:?}")),
        };
        self.call("set integer", r)
    }

    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), HostError> {
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => instance.set_real(vrs, values).map(|_| ()).map_err(|e| format!("{e:?}")),
            Inner::V3 { instance, .. } => instance.set_float64(vrs, values).map(|_| ()).map_err(|e| format!("{e:?}")),
        };
        self.call("set real", r)
    }

    pub fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), HostError> {
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => instance.get_real(vrs, values).map(|_| ()).map_err(|e| format!("{e:?}")),
            Inner::V3 { instance, .. } => instance.get_float64(vrs, values).map(|_| ()).map_err(|e| format!("{e:?}")),
        };
        self.call("get real", r)
    }

    pub fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), HostError> {
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => {
                let v: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
                instance.set_boolean(vrs, &v).map(|_| ()).map_err(|e| format!("{e:?}"))
            }
            Inner::V3 { instance, .. } => instance.set_boolean(vrs, values).map(|_| ()).map_err(|e| format!("{e:?}")),
        };
        self.call("set boolean", r)
    }

    pub fn get_booleans(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), HostError> {
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => {
                let mut v = vec![0i32; values.len()];
                let r = instance.get_boolean(vrs, &mut v).map(|_| ()).map_err(|e| format!("{e:?}"));
                for (o, i) in values.iter_mut().zip(&v) {
                    *o = *i != 0;
                }
                r
            }
            Inner::V3 { instance, .. } => instance.get_boolean(vrs, values).map(|_| ()).map_err(|e| format!("{e:?}")),
        };
        self.call("get boolean", r)
    }

    /// Setup, enter and exit initialisation (parameters must be set before).
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<(), HostError> {
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => instance
                .setup_experiment(None, start, stop)
                .and_then(|_| instance.enter_initialization_mode())
                .and_then(|_| instance.exit_initialization_mode())
                .map(|_| ())
                .map_err(|e| format!("{e:?}")),
            Inner::V3 { instance, .. } => instance
                .enter_initialization_mode(None, start, stop)
                .and_then(|_| instance.exit_initialization_mode())
                .map(|_| ())
                .map_err(|e| format!("{e:?}")),
        };
        self.call("initialisation", r)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), HostError> {
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => instance.do_step(t, h, true).map(|_| ()).map_err(|e| format!("{e:?}")),
            Inner::V3 { instance, .. } => {
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
                instance
                    .do_step(t, h, true, &mut event, &mut terminate, &mut early, &mut last)
                    .map(|_| ())
                    .map_err(|e| format!("{e:?}"))
            }
        };
        self.call("doStep", r)
    }

    pub fn terminate(&mut self) -> Result<(), HostError> {
        let r = match &mut self.inner {
            Inner::V2 { instance, .. } => instance.terminate().map(|_| ()).map_err(|e| format!("{e:?}")),
            Inner::V3 { instance, .. } => instance.terminate().map(|_| ()).map_err(|e| format!("{e:?}")),
        };
        self.call("terminate", r)
    }
}
