//! The FMI 2.0 Co-Simulation C functions (FMI 2.0 standard §2.1, §4.2). Each checks its
//! pointers, runs inside `catch_unwind` (a panic is logged and returns `fmi2Fatal`, never
//! unwinding into the importer) and calls [`Instance`].

#![allow(non_snake_case)]

use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{Instance, Phase, Snapshot};
use crate::logger::Logger;
use crate::resource::local_path;
use crate::types::{
    Boolean, Byte, CallbackFunctions, Component, FmiString, FmuState, FmuType, Integer, Real,
    Status, StatusKind, ValueReference, CO_SIMULATION, FALSE, LAST_SUCCESSFUL_TIME, TERMINATED,
    TRUE,
};

/// The text of a C string, empty for NULL.
///
/// # Safety
/// `s` is NULL or a NUL-terminated string.
unsafe fn text(s: FmiString) -> String {
    if s.is_null() {
        String::new()
    } else {
        // SAFETY: non-NULL and NUL-terminated by the caller's contract.
        unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
    }
}

/// A slice of `n` elements at `p` (empty for n = 0, whatever `p`); none for NULL with n > 0.
///
/// # Safety
/// `p` points to `n` elements (FMI: `vr[nvr]`, `value[nvr]`).
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: `n` elements at a non-NULL `p` by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// The mutable counterpart of [`slice`].
///
/// # Safety
/// As [`slice`].
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as `slice`.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The panic's message.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".to_string())
}

/// Runs `f` on the instance behind `c`: `fmi2Error` for NULL, `fmi2Fatal` (logged) if it
/// panics.
///
/// # Safety
/// `c` is NULL or a component `fmi2Instantiate` returned and not yet freed.
unsafe fn with(c: Component, f: impl FnOnce(&mut Instance) -> Status) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let instance = c.cast::<Instance>();
    // SAFETY: a live instance by the caller's contract; the FMI allows no concurrent calls
    // on one instance.
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *instance }))) {
        Ok(status) => status,
        Err(payload) => {
            let message = format!("internal error: {}", panic_message(payload.as_ref()));
            // SAFETY: as above; the logger is plain data, valid after the panic.
            let logger = unsafe { &(*instance).logger };
            let _ = catch_unwind(AssertUnwindSafe(|| {
                logger.log(Status::Fatal, "logStatusError", &message)
            }));
            Status::Fatal
        }
    }
}

/// `fmi2GetTypesPlatform`: `"default"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: a Co-Simulation instance of the model in `fmuResourceLocation`, or
/// NULL (the reason logged).
///
/// # Safety
/// The arguments as the FMI 2.0 standard defines them.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: FmiString,
    fmu_type: FmuType,
    guid: FmiString,
    resource_location: FmiString,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL, an `fmi2CallbackFunctions` by the caller's contract; copied.
    let callbacks = unsafe { *functions };
    // SAFETY: C strings by the caller's contract.
    let (name, guid, location) =
        unsafe { (text(instance_name), text(guid), text(resource_location)) };
    let made = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::new(callbacks, &name, logging_on == TRUE);
        if fmu_type != CO_SIMULATION {
            logger.error("this FMU supports Co-Simulation only (fmuType = fmi2CoSimulation)");
            return None;
        }
        let Some(resources) = local_path(&location) else {
            logger.error(&format!(
                "fmuResourceLocation `{location}` is not a local file: URI"
            ));
            return None;
        };
        match Instance::new(logger.clone(), &resources, &guid) {
            Ok(instance) => Some(Box::new(instance)),
            Err(message) => {
                logger.error(&message);
                None
            }
        }
    }));
    match made {
        Ok(Some(instance)) => Box::into_raw(instance).cast::<c_void>(),
        _ => std::ptr::null_mut(),
    }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is NULL or a live component, not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if !c.is_null() {
        // SAFETY: made by `Box::into_raw` in `fmi2Instantiate`, freed once.
        let _ = catch_unwind(AssertUnwindSafe(|| {
            drop(unsafe { Box::from_raw(c.cast::<Instance>()) })
        }));
    }
}

/// `fmi2SetDebugLogging`: debug logging (events) on or off; the categories are not
/// filtered.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    _n: usize,
    _categories: *const FmiString,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| {
            i.logger.debug = logging_on == TRUE;
            Status::Ok
        })
    }
}

/// `fmi2SetupExperiment`: the tolerance (if defined) replaces the model's rtol; the start
/// time must be 0; the stop time (if defined) ends the experiment (see [`Instance::setup`]).
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Component,
    tolerance_defined: Boolean,
    tolerance: Real,
    start_time: Real,
    stop_time_defined: Boolean,
    stop_time: Real,
) -> Status {
    let tolerance = (tolerance_defined == TRUE).then_some(tolerance);
    let stop_time = (stop_time_defined == TRUE).then_some(stop_time);
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| i.setup(tolerance, start_time, stop_time)) }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| {
            transition(i, Phase::Instantiated, Phase::Initialization)
        })
    }
}

/// `fmi2ExitInitializationMode`: the parameters are fixed from here on.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| transition(i, Phase::Initialization, Phase::StepMode)) }
}

/// Moves `i` from phase `from` to `to`, or logs the call out of order.
fn transition(i: &mut Instance, from: Phase, to: Phase) -> Status {
    if i.phase() != from {
        return i.logger.error(&format!(
            "called in phase {:?}, expected {from:?}",
            i.phase()
        ));
    }
    i.set_phase(to);
    Status::Ok
}

/// `fmi2Terminate`.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| {
            i.set_phase(Phase::Terminated);
            Status::Ok
        })
    }
}

/// `fmi2Reset`: back to the instantiated state with the start values.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, Instance::reset) }
}

/// `fmi2GetReal`.
///
/// # Safety
/// As [`fmi2FreeInstance`]; `vr` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *mut Real,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| match (slice(vr, nvr), slice_mut(value, nvr)) {
            (Some(vr), Some(out)) => i.get(vr, out),
            _ => i.logger.error("fmi2GetReal: NULL vr or value"),
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// As [`fmi2GetReal`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *const Real,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| match (slice(vr, nvr), slice(value, nvr)) {
            (Some(vr), Some(values)) => i.set(vr, values),
            _ => i.logger.error("fmi2SetReal: NULL vr or value"),
        })
    }
}

/// The FMU has only Real variables: a call of the Integer, Boolean or String accessors with
/// any value reference is an error (with none, it does nothing).
fn no_variables(i: &mut Instance, nvr: usize, kind: &str) -> Status {
    if nvr == 0 {
        Status::Ok
    } else {
        i.logger
            .error(&format!("the FMU has no {kind} variables (all are Real)"))
    }
}

/// `fmi2GetInteger`: no Integer variables.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *mut Integer,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| no_variables(i, nvr, "Integer")) }
}

/// `fmi2GetBoolean`: no Boolean variables.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *mut Boolean,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| no_variables(i, nvr, "Boolean")) }
}

/// `fmi2GetString`: no String variables.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *mut FmiString,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| no_variables(i, nvr, "String")) }
}

/// `fmi2SetInteger`: no Integer variables.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *const Integer,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| no_variables(i, nvr, "Integer")) }
}

/// `fmi2SetBoolean`: no Boolean variables.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *const Boolean,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| no_variables(i, nvr, "Boolean")) }
}

/// `fmi2SetString`: no String variables.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *const FmiString,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| no_variables(i, nvr, "String")) }
}

/// `fmi2GetFMUstate`: a copy of the system (state, element modes, inputs) and every value;
/// a non-NULL `*state` from an earlier call is overwritten.
///
/// # Safety
/// As [`fmi2FreeInstance`]; `state` points to NULL or to a state of this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| {
            if state.is_null() {
                return i.logger.error("fmi2GetFMUstate: NULL state pointer");
            }
            let snapshot = match i.snapshot() {
                Ok(snapshot) => snapshot,
                Err(e) => return i.logger.error(&format!("fmi2GetFMUstate: {e}")),
            };
            let slot = &mut *state;
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(snapshot)).cast::<c_void>();
            } else {
                *slot.cast::<Snapshot>() = snapshot;
            }
            Status::Ok
        })
    }
}

/// `fmi2SetFMUstate`: back to a state of [`fmi2GetFMUstate`].
///
/// # Safety
/// As [`fmi2FreeInstance`]; `state` is a live state of this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| {
            if state.is_null() {
                return i.logger.error("fmi2SetFMUstate: NULL state");
            }
            match i.restore(&*state.cast::<Snapshot>()) {
                Ok(()) => Status::Ok,
                Err(e) => i.logger.error(&format!("fmi2SetFMUstate: {e}")),
            }
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// As [`fmi2FreeInstance`]; `state` points to NULL or a live state, freed once.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |_| {
            if !state.is_null() && !(*state).is_null() {
                drop(Box::from_raw((*state).cast::<Snapshot>()));
                *state = std::ptr::null_mut();
            }
            Status::Ok
        })
    }
}

/// An FMI function this FMU does not offer (its capability flag is false in the model
/// description).
fn unsupported(i: &mut Instance, function: &str) -> Status {
    i.logger
        .error(&format!("{function} is not supported by this FMU"))
}

/// `fmi2SerializedFMUstateSize`: not supported (`canSerializeFMUstate` false).
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    _state: FmuState,
    _size: *mut usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| unsupported(i, "fmi2SerializedFMUstateSize")) }
}

/// `fmi2SerializeFMUstate`: not supported.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    _state: FmuState,
    _bytes: *mut Byte,
    _size: usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| unsupported(i, "fmi2SerializeFMUstate")) }
}

/// `fmi2DeSerializeFMUstate`: not supported.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    _bytes: *const Byte,
    _size: usize,
    _state: *mut FmuState,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| unsupported(i, "fmi2DeSerializeFMUstate")) }
}

/// `fmi2GetDirectionalDerivative`: not supported (`providesDirectionalDerivative` false).
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknown: *const ValueReference,
    _n_unknown: usize,
    _known: *const ValueReference,
    _n_known: usize,
    _dv_known: *const Real,
    _dv_unknown: *mut Real,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| unsupported(i, "fmi2GetDirectionalDerivative")) }
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs` false).
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const Integer,
    _value: *const Real,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| unsupported(i, "fmi2SetRealInputDerivatives")) }
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder` 0).
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const Integer,
    _value: *mut Real,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| unsupported(i, "fmi2GetRealOutputDerivatives")) }
}

/// `fmi2DoStep`: integrates from `current` to `current + step` with the hybrid engine,
/// events inside the step included; synchronous.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Component,
    current: Real,
    step: Real,
    _no_set_prior_state: Boolean,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| {
            if i.phase() != Phase::StepMode {
                return i.logger.error(&format!(
                    "fmi2DoStep in phase {:?}: initialise first",
                    i.phase()
                ));
            }
            i.step(current, step)
        })
    }
}

/// `fmi2CancelStep`: nothing to cancel (`fmi2DoStep` is synchronous).
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |i| unsupported(i, "fmi2CancelStep")) }
}

/// `fmi2GetStatus`: no asynchronous step to report on.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Component,
    _kind: StatusKind,
    _value: *mut Status,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |_| Status::Discard) }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current communication point.
///
/// # Safety
/// As [`fmi2FreeInstance`]; `value` points to a Real.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Component,
    kind: StatusKind,
    value: *mut Real,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |i| {
            if kind != LAST_SUCCESSFUL_TIME || value.is_null() {
                return Status::Discard;
            }
            *value = i.time();
            Status::Ok
        })
    }
}

/// `fmi2GetIntegerStatus`: none.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    _kind: StatusKind,
    _value: *mut Integer,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |_| Status::Discard) }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is false (the model never ends a simulation).
///
/// # Safety
/// As [`fmi2FreeInstance`]; `value` points to a Boolean.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: StatusKind,
    value: *mut Boolean,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        with(c, |_| {
            if kind != TERMINATED || value.is_null() {
                return Status::Discard;
            }
            *value = FALSE;
            Status::Ok
        })
    }
}

/// `fmi2GetStringStatus`: none.
///
/// # Safety
/// As [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Component,
    _kind: StatusKind,
    _value: *mut FmiString,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with(c, |_| Status::Discard) }
}
