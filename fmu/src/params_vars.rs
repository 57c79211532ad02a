//! The parameter rows every component shares: `configuration` and one row per configuration key,
//! and their get/set against [`ParamValues`].

use crate::parameters::{self, Param, ParamKind, ParamValues};
use crate::variables::{Causality, VarType, Variable};

/// Value reference of the `configuration` selector.
pub const CONFIGURATION_VR: u32 = 1;
/// First value reference of the configuration keys.
pub const FIRST_PARAM_VR: u32 = 1000;

/// The `configuration` row and one row per key of `params`.
pub fn rows(params: &[Param]) -> Vec<Variable> {
    let mut out = vec![Variable {
        name: "configuration".into(),
        vr: CONFIGURATION_VR,
        ty: VarType::Integer,
        causality: Causality::Parameter,
        unit: None,
        description: parameters::configuration_description(),
        start: Some(1.0),
        min: Some(1.0),
        max: Some(3.0),
        depends_on: Vec::new(),
    }];
    let defaults = ParamValues::default();
    for (i, p) in params.iter().enumerate() {
        let mut v = Variable::real(p.key.clone(), FIRST_PARAM_VR + i as u32, Causality::Parameter, p.unit)
            .describe(p.description.clone())
            .start(defaults.value(p));
        if p.kind == ParamKind::Boolean {
            v.ty = VarType::Boolean;
        } else {
            // Each key's range on its own, declared so that an importer knows what the FMU accepts.
            let (lo, hi) = p.bounds();
            v.min = Some(lo);
            v.max = (hi < f64::MAX).then_some(hi);
        }
        out.push(v);
    }
    out
}

/// The parameter behind `vr`, if it is one of the configuration keys.
pub fn param(params: &[Param], vr: u32) -> Option<&Param> {
    vr.checked_sub(FIRST_PARAM_VR).and_then(|i| params.get(i as usize))
}

/// `getInteger`: the only integer is `configuration`.
pub fn get_integer(values: &ParamValues, vr: u32) -> Result<i32, String> {
    if vr == CONFIGURATION_VR { Ok(values.configuration()) } else { Err(format!("unknown integer {vr}")) }
}

/// `setInteger`: the only integer is `configuration`.
pub fn set_integer(values: &mut ParamValues, vr: u32, value: i32) -> Result<(), String> {
    if vr == CONFIGURATION_VR { values.set_configuration(value) } else { Err(format!("unknown integer {vr}")) }
}

/// `getBoolean` of a switch among the configuration keys.
pub fn get_boolean(params: &[Param], values: &ParamValues, vr: u32) -> Result<bool, String> {
    param(params, vr).map(|p| values.value(p) != 0.0).ok_or_else(|| format!("unknown boolean {vr}"))
}

/// `setBoolean` of a switch among the configuration keys.
pub fn set_boolean(params: &[Param], values: &mut ParamValues, vr: u32, value: bool) -> Result<(), String> {
    let p = param(params, vr).ok_or_else(|| format!("unknown boolean {vr}"))?;
    values.set(p, f64::from(u8::from(value)))
}
