//! The FMI 3.0 C ABI: every function of `fmi3Functions.h`, each checked at compile time against the
//! header's typedef (via `fmi-sys`). Co-simulation is implemented; model exchange, scheduled
//! execution, event mode, clocks and the other unsupported parts return an error with a message.
//!
//! Safety: the importer calls these as the FMI 3.0 standard says (live instances, valid arrays of
//! the given lengths, NUL-terminated strings); null pointers where the standard forbids them are
//! refused with an error status.

#![allow(clippy::missing_safety_doc, non_snake_case)] // the standard's names and contract

use std::ffi::c_char;

use fmi_sys::fmi3::*;

use crate::ffi::{self, array, array_mut, text, with_instance};
use crate::instance::{Instance, Status};
use crate::state_calls;

fn status(s: Status) -> fmi3Status {
    match s {
        Status::Ok => fmi3Status_fmi3OK,
        Status::Warning => fmi3Status_fmi3Warning,
        Status::Discard => fmi3Status_fmi3Discard,
        Status::Error => fmi3Status_fmi3Error,
    }
}

unsafe fn call(c: fmi3Instance, function: &str, f: impl FnOnce(&mut Instance) -> Status) -> fmi3Status {
    // SAFETY: `c` is null or one of our live instances (FMI contract).
    status(unsafe { with_instance(c, function, f) })
}

/// An unsupported function: error status with a message naming it.
unsafe fn unsupported(c: fmi3Instance, function: &str, why: &str) -> fmi3Status {
    // SAFETY: FMI contract for `c`.
    unsafe { call(c, function, |i| i.fail(function, why)) }
}

/// An export of the standard that this FMU does not support: it logs why and returns the error
/// status, and is checked at compile time against the header's typedef like every other export.
macro_rules! unsupported_export {
    ($name:ident: $typedef:ident, $why:expr $(; $($arg:ident: $ty:ty),* $(,)?)?) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance $($(, $arg: $ty)*)?) -> fmi3Status {
            // SAFETY: FMI contract for `instance`; the other arguments are not read.
            unsafe { unsupported(instance, stringify!($name), $why) }
        }
        const _: $typedef = Some($name);
    };
}

const NO_ME: &str = "this FMU supports co-simulation only (no model exchange)";
const NO_EVENTS: &str = "this FMU has no event mode, clocks or discrete states (hasEventMode = false)";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    _nCategories: usize,
    _categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: FMI contract for `instance`.
    unsafe {
        call(instance, "fmi3SetDebugLogging", |i| {
            i.set_debug_logging(loggingOn);
            Status::Ok
        })
    }
}

/// Logs through the importer's callback, if any, without an instance (refused instantiation).
fn refuse(callback: fmi3LogMessageCallback, env: fmi3InstanceEnvironment, message: &str) -> fmi3Instance {
    if let Some(log) = callback {
        let message = ffi::c_message(message);
        // SAFETY: the importer's callback with its own environment and NUL-terminated strings.
        unsafe { log(env, fmi3Status_fmi3Error, c"logStatusError".as_ptr(), message.as_ptr()) };
    }
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    ffi::fenced(std::ptr::null_mut(), || {
        refuse(logMessage, instanceEnvironment, &format!("fmi3InstantiateModelExchange: {NO_ME}"))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    ffi::fenced(std::ptr::null_mut(), || {
        let fail = |m: &str| refuse(logMessage, instanceEnvironment, &format!("fmi3InstantiateCoSimulation: {m}"));
        // SAFETY: null or NUL-terminated strings (FMI contract).
        let name = unsafe { text(instanceName) }.unwrap_or_default();
        if name.is_empty() {
            return fail("instanceName must be a non-empty string");
        }
        if eventModeUsed {
            return fail(NO_EVENTS);
        }
        // SAFETY: as above.
        let Some(token) = (unsafe { text(instantiationToken) }) else {
            return fail("instantiationToken is null");
        };
        let env = instanceEnvironment;
        let log = Box::new(move |s: Status, category: &str, message: &str| {
            if let Some(cb) = logMessage {
                let category = ffi::c_message(category);
                let message = ffi::c_message(message);
                // SAFETY: the importer's callback with its own environment and NUL-terminated strings.
                unsafe { cb(env, status(s), category.as_ptr(), message.as_ptr()) };
            }
        });
        match ffi::core_for_token(&token) {
            Ok(core) => ffi::into_handle(Instance::new(name, core, loggingOn, log)),
            Err(e) => fail(&e),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    ffi::fenced(std::ptr::null_mut(), || {
        refuse(
            logMessage,
            instanceEnvironment,
            "fmi3InstantiateScheduledExecution: this FMU supports co-simulation only (no scheduled execution)",
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: `instance` is null or ours, and not used after this call.
    unsafe { ffi::free_handle(instance) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _toleranceDefined: fmi3Boolean,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    let stop = stopTimeDefined.then_some(stopTime);
    // SAFETY: FMI contract for `instance`.
    unsafe {
        call(instance, "fmi3EnterInitializationMode", |i| {
            match i.setup_experiment("fmi3EnterInitializationMode", startTime, stop) {
                Status::Ok => i.enter_initialization("fmi3EnterInitializationMode"),
                s => s,
            }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract for `instance`.
    unsafe { call(instance, "fmi3ExitInitializationMode", |i| i.exit_initialization("fmi3ExitInitializationMode")) }
}

unsupported_export!(fmi3EnterEventMode: fmi3EnterEventModeTYPE, NO_EVENTS);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract for `instance`.
    unsafe { call(instance, "fmi3Terminate", |i| i.terminate("fmi3Terminate")) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: FMI contract for `instance`.
    unsafe { call(instance, "fmi3Reset", |i| i.reset()) }
}

/// Getter of a type this FMU has variables of.
macro_rules! getter {
    ($fn:ident, $ty:ty, $inner:ty, $method:ident, $conv:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $ty,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: FMI contract: the arrays hold the given numbers of elements.
            unsafe {
                call(instance, stringify!($fn), |i| {
                    let (Some(vrs), Some(out)) = (array(valueReferences, nValueReferences), array_mut(values, nValues))
                    else {
                        return i.fail(stringify!($fn), "null array with a non-zero length");
                    };
                    if nValues != nValueReferences {
                        return i.fail(
                            stringify!($fn),
                            "nValues must equal nValueReferences (this FMU has scalar variables only)",
                        );
                    }
                    let mut tmp: Vec<$inner> = vec![Default::default(); nValues];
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

/// Setter of a type this FMU has variables of.
macro_rules! setter {
    ($fn:ident, $ty:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $ty,
            nValues: usize,
        ) -> fmi3Status {
            // SAFETY: FMI contract: the arrays hold the given numbers of elements.
            unsafe {
                call(instance, stringify!($fn), |i| {
                    let (Some(vrs), Some(values)) = (array(valueReferences, nValueReferences), array(values, nValues))
                    else {
                        return i.fail(stringify!($fn), "null array with a non-zero length");
                    };
                    if nValues != nValueReferences {
                        return i.fail(
                            stringify!($fn),
                            "nValues must equal nValueReferences (this FMU has scalar variables only)",
                        );
                    }
                    i.$method(stringify!($fn), vrs, values)
                })
            }
        }
    };
}

/// Getter or setter of a type this FMU has no variables of: fine for zero references, else an error.
macro_rules! no_variables {
    ($fn:ident, $ptr:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fn(
            instance: fmi3Instance,
            _valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: $ptr,
            _nValues: usize,
        ) -> fmi3Status {
            // SAFETY: FMI contract for `instance`.
            unsafe {
                call(instance, stringify!($fn), |i| {
                    if nValueReferences == 0 {
                        Status::Ok
                    } else {
                        i.fail(
                            stringify!($fn),
                            "this FMU has no variables of this type (only Float64, Int32 and Boolean)",
                        )
                    }
                })
            }
        }
    };
}

getter!(fmi3GetFloat64, fmi3Float64, f64, get_real, |x| x);
getter!(fmi3GetInt32, fmi3Int32, i32, get_integer, |x| x);
getter!(fmi3GetBoolean, fmi3Boolean, bool, get_boolean, |x| x);
setter!(fmi3SetFloat64, fmi3Float64, set_real);
setter!(fmi3SetInt32, fmi3Int32, set_integer);
setter!(fmi3SetBoolean, fmi3Boolean, set_boolean);
no_variables!(fmi3GetFloat32, *mut fmi3Float32);
no_variables!(fmi3GetInt8, *mut fmi3Int8);
no_variables!(fmi3GetUInt8, *mut fmi3UInt8);
no_variables!(fmi3GetInt16, *mut fmi3Int16);
no_variables!(fmi3GetUInt16, *mut fmi3UInt16);
no_variables!(fmi3GetUInt32, *mut fmi3UInt32);
no_variables!(fmi3GetInt64, *mut fmi3Int64);
no_variables!(fmi3GetUInt64, *mut fmi3UInt64);
no_variables!(fmi3GetString, *mut fmi3String);
no_variables!(fmi3SetFloat32, *const fmi3Float32);
no_variables!(fmi3SetInt8, *const fmi3Int8);
no_variables!(fmi3SetUInt8, *const fmi3UInt8);
no_variables!(fmi3SetInt16, *const fmi3Int16);
no_variables!(fmi3SetUInt16, *const fmi3UInt16);
no_variables!(fmi3SetUInt32, *const fmi3UInt32);
no_variables!(fmi3SetInt64, *const fmi3Int64);
no_variables!(fmi3SetUInt64, *const fmi3UInt64);
no_variables!(fmi3SetString, *const fmi3String);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: FMI contract for `instance`.
    unsafe {
        call(instance, "fmi3GetBinary", |i| {
            if nValueReferences == 0 { Status::Ok } else { i.fail("fmi3GetBinary", "this FMU has no binary variables") }
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: FMI contract for `instance`.
    unsafe {
        call(instance, "fmi3SetBinary", |i| {
            if nValueReferences == 0 { Status::Ok } else { i.fail("fmi3SetBinary", "this FMU has no binary variables") }
        })
    }
}

unsupported_export!(fmi3GetClock: fmi3GetClockTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _values: *mut fmi3Clock,
);

unsupported_export!(fmi3SetClock: fmi3SetClockTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _values: *const fmi3Clock,
);

unsupported_export!(fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE, "dependencies are in modelDescription.xml (ModelStructure)";
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
);

unsupported_export!(fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE, "dependencies are in modelDescription.xml (ModelStructure)";
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: FMI contract for `instance` and the pointers (see state_calls).
    unsafe { call(instance, "fmi3GetFMUState", |i| state_calls::get(i, "fmi3GetFMUState", FMUState)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    // SAFETY: FMI contract for `instance` and the pointers (see state_calls).
    unsafe { call(instance, "fmi3SetFMUState", |i| state_calls::set(i, "fmi3SetFMUState", FMUState)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: FMI contract for `instance` and the pointers (see state_calls).
    unsafe { call(instance, "fmi3FreeFMUState", |_| state_calls::free(FMUState)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: FMI contract for `instance` and the pointers (see state_calls).
    unsafe {
        call(instance, "fmi3SerializedFMUStateSize", |i| {
            state_calls::size(i, "fmi3SerializedFMUStateSize", FMUState, size, 3)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: FMI contract for `instance` and the pointers (see state_calls).
    unsafe {
        call(instance, "fmi3SerializeFMUState", |i| {
            state_calls::serialize(i, "fmi3SerializeFMUState", FMUState, serializedState, size, 3)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: FMI contract for `instance` and the pointers (see state_calls).
    unsafe {
        call(instance, "fmi3DeserializeFMUState", |i| {
            state_calls::deserialize(i, "fmi3DeserializeFMUState", serializedState, size, FMUState, 3)
        })
    }
}

unsupported_export!(fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE, "directional derivatives are not provided";
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
);

unsupported_export!(fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE, "adjoint derivatives are not provided";
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
);

unsupported_export!(fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE, "this FMU has no structural parameters");

unsupported_export!(fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE, "this FMU has no structural parameters");

unsupported_export!(fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *mut fmi3Float64,
    _qualifiers: *mut fmi3IntervalQualifier,
);

unsupported_export!(fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
    _qualifiers: *mut fmi3IntervalQualifier,
);

unsupported_export!(fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *mut fmi3Float64,
);

unsupported_export!(fmi3GetShiftFraction: fmi3GetShiftFractionTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
);

unsupported_export!(fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *const fmi3Float64,
);

unsupported_export!(fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
);

unsupported_export!(fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *const fmi3Float64,
);

unsupported_export!(fmi3SetShiftFraction: fmi3SetShiftFractionTYPE, NO_EVENTS;
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
);

unsupported_export!(fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE, NO_EVENTS);

unsupported_export!(fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE, NO_EVENTS;
    _discreteStatesNeedUpdate: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
    _nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    _valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    _nextEventTimeDefined: *mut fmi3Boolean,
    _nextEventTime: *mut fmi3Float64,
);

unsupported_export!(fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE, NO_ME);

unsupported_export!(fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE, NO_ME;
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    _enterEventMode: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
);

unsupported_export!(fmi3SetTime: fmi3SetTimeTYPE, NO_ME;
    _time: fmi3Float64,
);

unsupported_export!(fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE, NO_ME;
    _continuousStates: *const fmi3Float64,
    _nContinuousStates: usize,
);

unsupported_export!(fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE, NO_ME;
    _derivatives: *mut fmi3Float64,
    _nContinuousStates: usize,
);

unsupported_export!(fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE, NO_ME;
    _eventIndicators: *mut fmi3Float64,
    _nEventIndicators: usize,
);

unsupported_export!(fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE, NO_ME;
    _continuousStates: *mut fmi3Float64,
    _nContinuousStates: usize,
);

unsupported_export!(fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE, NO_ME;
    _nominals: *mut fmi3Float64,
    _nContinuousStates: usize,
);

unsupported_export!(fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE, NO_ME;
    _nEventIndicators: *mut usize,
);

unsupported_export!(fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE, NO_ME;
    _nContinuousStates: *mut usize,
);

unsupported_export!(fmi3EnterStepMode: fmi3EnterStepModeTYPE, NO_EVENTS);

unsupported_export!(fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE, "output derivatives are not provided";
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: FMI contract: the four out-pointers are writable.
    unsafe {
        call(instance, "fmi3DoStep", |i| {
            let (Some(event), Some(terminate), Some(early), Some(last)) = (
                eventHandlingNeeded.as_mut(),
                terminateSimulation.as_mut(),
                earlyReturn.as_mut(),
                lastSuccessfulTime.as_mut(),
            ) else {
                return i.fail(
                    "fmi3DoStep",
                    "eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be null",
                );
            };
            let s = i.do_step("fmi3DoStep", currentCommunicationPoint, communicationStepSize);
            *event = false;
            *terminate = false;
            *early = false;
            let mut t = [currentCommunicationPoint];
            if s == Status::Ok {
                i.get_real("fmi3DoStep", &[0], &mut t);
            }
            *last = t[0];
            s
        })
    }
}

unsupported_export!(fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE, "this FMU supports co-simulation only (no scheduled execution)";
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
);

// Every export has exactly the signature of the standard's header (the unsupported ones are checked
// where `unsupported_export!` writes them).
const _: () = {
    let _: fmi3GetVersionTYPE = Some(fmi3GetVersion);
    let _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
    let _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
    let _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
    let _: fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);
    let _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
    let _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
    let _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
    let _: fmi3TerminateTYPE = Some(fmi3Terminate);
    let _: fmi3ResetTYPE = Some(fmi3Reset);
    let _: fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
    let _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
    let _: fmi3GetInt8TYPE = Some(fmi3GetInt8);
    let _: fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
    let _: fmi3GetInt16TYPE = Some(fmi3GetInt16);
    let _: fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
    let _: fmi3GetInt32TYPE = Some(fmi3GetInt32);
    let _: fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
    let _: fmi3GetInt64TYPE = Some(fmi3GetInt64);
    let _: fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
    let _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
    let _: fmi3GetStringTYPE = Some(fmi3GetString);
    let _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);
    let _: fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
    let _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
    let _: fmi3SetInt8TYPE = Some(fmi3SetInt8);
    let _: fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
    let _: fmi3SetInt16TYPE = Some(fmi3SetInt16);
    let _: fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
    let _: fmi3SetInt32TYPE = Some(fmi3SetInt32);
    let _: fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
    let _: fmi3SetInt64TYPE = Some(fmi3SetInt64);
    let _: fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
    let _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
    let _: fmi3SetStringTYPE = Some(fmi3SetString);
    let _: fmi3SetBinaryTYPE = Some(fmi3SetBinary);
    let _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
    let _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
    let _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
    let _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
    let _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
    let _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
    let _: fmi3DoStepTYPE = Some(fmi3DoStep);
};
