//! The FMI 2.0 co-simulation C ABI: every function of the co-simulation set, each checked at
//! compile time against the standard header's typedef (via `fmi-sys`). Pointers are converted here;
//! the rules are in [`crate::instance`].
//!
//! Safety: the importer calls these as the FMI 2.0 standard says (live instances, valid arrays of
//! the given lengths, NUL-terminated strings); null pointers where the standard forbids them are
//! refused with an error status.

#![allow(clippy::missing_safety_doc, non_snake_case)] // the standard's names and contract

use std::ffi::c_char;

use fmi_sys::fmi2::*;

use crate::ffi::{self, array, array_mut, text, with_instance};
use crate::instance::{Instance, Status};
use crate::state_calls;

fn status(s: Status) -> fmi2Status {
    match s {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
    }
}

/// Runs `f` on the instance; converts the status.
unsafe fn call(c: fmi2Component, function: &str, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    // SAFETY: `c` is null or one of our live instances (FMI contract).
    status(unsafe { with_instance(c, function, f) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    _nCategories: usize,
    _categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2SetDebugLogging", |i| {
            i.set_debug_logging(loggingOn != 0);
            Status::Ok
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    ffi::fenced(std::ptr::null_mut(), || {
        // SAFETY: `functions` is null or points to the importer's callback struct (FMI contract); copied.
        let Some(callbacks) = (unsafe { functions.as_ref() }).copied() else {
            return std::ptr::null_mut();
        };
        // SAFETY: null or NUL-terminated strings (FMI contract).
        let name = unsafe { text(instanceName) }.unwrap_or_default();
        let c_name = ffi::c_message(&name);
        let env = callbacks.componentEnvironment;
        let Some(logger) = callbacks.logger else {
            return std::ptr::null_mut();
        };
        let log = Box::new(move |s: Status, category: &str, message: &str| {
            let category = ffi::c_message(category);
            let message = ffi::c_message(message);
            // SAFETY: the importer's logger, called with its own environment and "%s" plus one
            // string argument, so the message can never be read as a format.
            unsafe { logger(env, c_name.as_ptr(), status(s), category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) };
        });
        let refuse = |message: String| {
            log(Status::Error, "logStatusError", &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if instanceName.is_null() || name.is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if fmuType != fmi2Type_fmi2CoSimulation {
            return refuse("this FMU supports co-simulation only, not model exchange".into());
        }
        // SAFETY: as above.
        let Some(guid) = (unsafe { text(fmuGUID) }) else {
            return refuse("fmuGUID is null".into());
        };
        match ffi::core_for_token(&guid) {
            Ok(core) => ffi::into_handle(Instance::new(name, core, loggingOn != 0, log)),
            Err(e) => refuse(e),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: `c` is null or ours, and the importer does not use it after this call.
    unsafe { ffi::free_handle(c) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let stop = (stopTimeDefined != 0).then_some(stopTime);
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2SetupExperiment", |i| i.setup_experiment("fmi2SetupExperiment", startTime, stop)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2EnterInitializationMode", |i| i.enter_initialization("fmi2EnterInitializationMode")) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2ExitInitializationMode", |i| i.exit_initialization("fmi2ExitInitializationMode")) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2Terminate", |i| i.terminate("fmi2Terminate")) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2Reset", |i| i.reset()) }
}

macro_rules! getter {
    ($fn:ident, $ty:ty, $inner:ty, $method:ident, $conv:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            // SAFETY: FMI contract: `vr` and `value` hold `nvr` elements.
            unsafe {
                call(c, stringify!($fn), |i| {
                    let (Some(vrs), Some(out)) = (array(vr, nvr), array_mut(value, nvr)) else {
                        return i.fail(stringify!($fn), "null array with a non-zero length");
                    };
                    let mut tmp: Vec<$inner> = vec![Default::default(); nvr];
                    let s = i.$method(stringify!($fn), vrs, &mut tmp);
                    for (o, t) in out.iter_mut().zip(tmp) {
                        *o = $conv(t);
                    }
                    s
                })
            }
        }
    };
}

macro_rules! setter {
    ($fn:ident, $ty:ty, $method:ident, $conv:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $ty,
        ) -> fmi2Status {
            // SAFETY: FMI contract: `vr` and `value` hold `nvr` elements.
            unsafe {
                call(c, stringify!($fn), |i| {
                    let (Some(vrs), Some(values)) = (array(vr, nvr), array(value, nvr)) else {
                        return i.fail(stringify!($fn), "null array with a non-zero length");
                    };
                    let values: Vec<_> = values.iter().map($conv).collect();
                    i.$method(stringify!($fn), vrs, &values)
                })
            }
        }
    };
}

getter!(fmi2GetReal, fmi2Real, f64, get_real, |x| x);
getter!(fmi2GetInteger, fmi2Integer, i32, get_integer, |x| x);
getter!(fmi2GetBoolean, fmi2Boolean, bool, get_boolean, |b: bool| fmi2Boolean::from(b));
setter!(fmi2SetReal, fmi2Real, set_real, |x: &f64| *x);
setter!(fmi2SetInteger, fmi2Integer, set_integer, |x: &i32| *x);
setter!(fmi2SetBoolean, fmi2Boolean, set_boolean, |x: &fmi2Boolean| *x != 0);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2GetString", |i| {
            if nvr == 0 { Status::Ok } else { i.fail("fmi2GetString", "this FMU has no string variables") }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2SetString", |i| {
            if nvr == 0 { Status::Ok } else { i.fail("fmi2SetString", "this FMU has no string variables") }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: FMI contract for `c` and the pointers (see state_calls).
    unsafe { call(c, "fmi2GetFMUstate", |i| state_calls::get(i, "fmi2GetFMUstate", state)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: FMI contract for `c` and the pointers (see state_calls).
    unsafe { call(c, "fmi2SetFMUstate", |i| state_calls::set(i, "fmi2SetFMUstate", state)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: FMI contract for `c` and the pointers (see state_calls).
    unsafe { call(c, "fmi2FreeFMUstate", |_| state_calls::free(state)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: FMI contract for `c` and the pointers (see state_calls).
    unsafe {
        call(c, "fmi2SerializedFMUstateSize", |i| state_calls::size(i, "fmi2SerializedFMUstateSize", state, size, 2))
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: FMI contract for `c` and the pointers (see state_calls).
    unsafe {
        call(c, "fmi2SerializeFMUstate", |i| {
            state_calls::serialize(i, "fmi2SerializeFMUstate", state, bytes.cast(), size, 2)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: FMI contract for `c` and the pointers (see state_calls).
    unsafe {
        call(c, "fmi2DeSerializeFMUstate", |i| {
            state_calls::deserialize(i, "fmi2DeSerializeFMUstate", bytes.cast(), size, state, 2)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2GetDirectionalDerivative", |i| {
            i.fail("fmi2GetDirectionalDerivative", "directional derivatives are not provided")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2SetRealInputDerivatives", |i| {
            i.fail("fmi2SetRealInputDerivatives", "inputs are not interpolated (canInterpolateInputs = false)")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2GetRealOutputDerivatives", |i| {
            i.fail("fmi2GetRealOutputDerivatives", "output derivatives are not provided (maxOutputDerivativeOrder = 0)")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2DoStep", |i| i.do_step("fmi2DoStep", currentCommunicationPoint, communicationStepSize)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2CancelStep", |i| {
            i.fail("fmi2CancelStep", "steps are never asynchronous, there is nothing to cancel")
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, _s: fmi2StatusKind, _value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe {
        call(c, "fmi2GetStatus", |i| {
            i.log(Status::Discard, "fmi2GetStatus: steps are never asynchronous");
            Status::Discard
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: FMI contract for `c`; `value` writable.
    unsafe {
        call(c, "fmi2GetRealStatus", |i| match value.as_mut() {
            Some(v) if s == fmi2StatusKind_fmi2LastSuccessfulTime => {
                let mut t = [0.0];
                let status = i.get_real("fmi2GetRealStatus", &[0], &mut t);
                *v = t[0];
                status
            }
            Some(_) => Status::Discard,
            None => i.fail("fmi2GetRealStatus", "value pointer is null"),
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2GetIntegerStatus", |_| Status::Discard) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`; `value` writable.
    unsafe {
        call(c, "fmi2GetBooleanStatus", |i| match value.as_mut() {
            Some(v) if s == fmi2StatusKind_fmi2Terminated => {
                *v = 0;
                Status::Ok
            }
            Some(_) => Status::Discard,
            None => i.fail("fmi2GetBooleanStatus", "value pointer is null"),
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, "fmi2GetStringStatus", |_| Status::Discard) }
}

// Every export has exactly the signature of the standard's header.
const _: () = {
    let _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    let _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
    let _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: fmi2ResetTYPE = Some(fmi2Reset);
    let _: fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: fmi2GetStringTYPE = Some(fmi2GetString);
    let _: fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: fmi2SetStringTYPE = Some(fmi2SetString);
    let _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
};
