//! The 34 `extern "C"` functions of FMI 2.0 co-simulation.
//!
//! Each one is: raw arguments → safe values (NULL checks), then one call
//! into [`Instance`] through `with_instance`, which checks the state table,
//! catches panics, logs refusals and moves the instance to the error state
//! on fmi2Error.
//!
//! # Safety (all functions)
//! The host keeps the FMI 2.0 contract: a component is NULL or a pointer
//! returned by `fmi2Instantiate` and not yet freed, used by one thread at a
//! time; arrays hold at least the number of elements given; strings are
//! NUL-terminated; an FMU state is NULL or one returned by this FMU and not
//! yet freed. What is checked regardless: NULL components (fmi2Error, not
//! logged: there is no logger), NULL arrays with a non-zero length,
//! misaligned pointers and pointers whose first word is not the marker of an
//! instance or a saved state. A dangling pointer cannot be detected.

#![allow(non_snake_case)]

use super::fmustate::SavedState;
use super::instance::{FmiError, Instance, InstantiateArgs};
use super::log::Logger;
use super::machine::Func;
use super::types::fmi2Status::{fmi2Error, fmi2OK};
use super::types::*;
use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Runs `body` on the instance behind `c`. Without an instance (NULL or not
/// ours) the call returns fmi2Error quietly. Panics outside the body (in
/// logging, say) are caught here too, so that none crosses the C boundary.
///
/// # Safety
/// `c` as in the module documentation.
unsafe fn with_instance(c: fmi2Component, func: Func, body: impl FnOnce(&mut Instance) -> Result<fmi2Status, FmiError>) -> fmi2Status {
    catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: forwarded from the caller.
        match unsafe { Instance::from_handle(c) } {
            Some(instance) => instance.run(func, body),
            None => fmi2Error,
        }
    }))
    .unwrap_or(fmi2Error)
}

/// `n` elements at `p`; an empty slice when `n` is 0 (whatever `p` is).
///
/// # Safety
/// `p` is NULL or points to `n` valid elements that live for `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], FmiError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmiError::Null(format!("{what}[] (with {n} elements)")));
    }
    if !p.is_aligned() {
        return Err(FmiError::Argument(format!("argument {what}[] is misaligned")));
    }
    // SAFETY: non-NULL, aligned; length by the caller's promise.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable version of [`slice`].
///
/// # Safety
/// As for [`slice`], and nothing else refers to the elements.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FmiError::Null(format!("{what}[] (with {n} elements)")));
    }
    if !p.is_aligned() {
        return Err(FmiError::Argument(format!("argument {what}[] is misaligned")));
    }
    // SAFETY: non-NULL, aligned; length and exclusivity by the caller's promise.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The single value at `p`, to be written.
///
/// # Safety
/// `p` is NULL or valid for writes for `'a`.
unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, FmiError> {
    if !p.is_aligned() {
        return Err(FmiError::Argument(format!("argument {what} is misaligned")));
    }
    // SAFETY: aligned; NULL gives None; valid otherwise by the caller's promise.
    unsafe { p.as_mut() }.ok_or_else(|| FmiError::Null(what.to_string()))
}

/// A C string (None for NULL).
///
/// # Safety
/// `p` is NULL or NUL-terminated and lives for `'a`.
unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a CStr> {
    // SAFETY: by the caller's promise.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) })
}

// ---------------------------------------------------------------------------
// Inquire platform and version; instantiate and free
// ---------------------------------------------------------------------------

/// `fmi2GetTypesPlatform`: `"default"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    fmi2Version.as_ptr()
}

/// `fmi2Instantiate`: co-simulation only; reads `<fmuResourceLocation>/vehicle.toml`
/// and checks `fmuGUID` against it. NULL, with a logged reason, on refusal.
///
/// # Safety
/// See the module documentation; `functions` is NULL or valid during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: strings and callbacks as the host passes them (module docs).
        let (name, guid, location) = unsafe { (c_str(instanceName), c_str(fmuGUID), c_str(fmuResourceLocation)) };
        let name_text = name.map(|n| n.to_string_lossy()).unwrap_or_default();
        // SAFETY: as above.
        let log = unsafe { Logger::from_callbacks(functions, &name_text) };
        let args = InstantiateArgs { name, fmu_type: fmuType, guid, resource_location: location, logging_on: loggingOn != 0 };
        Instance::instantiate(log, args).map_or(std::ptr::null_mut(), Instance::into_handle)
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: NULL is a no-op.
///
/// # Safety
/// See the module documentation; `c` is not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: forwarded; a panic while dropping must not cross the boundary.
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe { Instance::free_handle(c) }));
}

// ---------------------------------------------------------------------------
// Logging, experiment, initialisation, termination, reset
// ---------------------------------------------------------------------------

/// `fmi2SetDebugLogging`: no categories → all on or all off; else the named
/// ones. An unknown name is an error.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SetDebugLogging, |inst| {
            let cats = slice(categories, nCategories, "categories")?;
            let names: Vec<Option<String>> = cats.iter().map(|&p| c_str(p).map(|s| s.to_string_lossy().into_owned())).collect();
            inst.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let tolerance = (toleranceDefined != 0).then_some(tolerance);
    let stop = (stopTimeDefined != 0).then_some(stopTime);
    // SAFETY: see the module documentation.
    unsafe { with_instance(c, Func::SetupExperiment, |inst| inst.setup_experiment(tolerance, startTime, stop)) }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe { with_instance(c, Func::EnterInitializationMode, Instance::enter_initialization_mode) }
}

/// `fmi2ExitInitializationMode`: builds the vehicle from the parameters.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe { with_instance(c, Func::ExitInitializationMode, Instance::exit_initialization_mode) }
}

/// `fmi2Terminate`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe { with_instance(c, Func::Terminate, Instance::terminate) }
}

/// `fmi2Reset`: back to instantiated with the start values.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe { with_instance(c, Func::Reset, Instance::reset) }
}

// ---------------------------------------------------------------------------
// Getting and setting values
// ---------------------------------------------------------------------------

/// `fmi2GetReal`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetReal, |inst| {
            let (vr, value) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            inst.get_real(vr, value)
        })
    }
}

/// `fmi2GetInteger`: this FMU has no Integer variables.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetInteger, |inst| {
            let (vr, _) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            inst.no_variables_of_type("Integer", vr)
        })
    }
}

/// `fmi2GetBoolean`: the flange contact flags (fmi2True/fmi2False).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetBoolean, |inst| {
            let (vr, value) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            inst.get_boolean(vr, value)
        })
    }
}

/// `fmi2GetString`: this FMU has no String variables.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetString, |inst| {
            let (vr, _) = (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?);
            inst.no_variables_of_type("String", vr)
        })
    }
}

/// `fmi2SetReal`: outputs never; fixed parameters only before
/// fmi2ExitInitializationMode; finite values only.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SetReal, |inst| {
            let (vr, value) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            inst.set_real(vr, value)
        })
    }
}

/// `fmi2SetInteger`: this FMU has no Integer variables.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SetInteger, |inst| {
            let (vr, _) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            inst.no_variables_of_type("Integer", vr)
        })
    }
}

/// `fmi2SetBoolean`: every Boolean variable is an output, so any
/// reference is refused with the reason.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SetBoolean, |inst| {
            let (vr, value) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            inst.set_boolean(vr, value)
        })
    }
}

/// `fmi2SetString`: this FMU has no String variables.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SetString, |inst| {
            let (vr, _) = (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?);
            inst.no_variables_of_type("String", vr)
        })
    }
}

// ---------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------

/// The saved state behind a handle.
///
/// # Safety
/// `h` as in the module documentation.
unsafe fn saved<'a>(h: fmi2FMUstate) -> Result<&'a mut SavedState, FmiError> {
    // SAFETY: forwarded; from_handle refuses NULL, misaligned and unmarked pointers.
    Ok(unsafe { SavedState::from_handle(h)? })
}

/// Puts `state` into the host's slot: a new handle if the slot is NULL,
/// else the state it holds is overwritten in place.
///
/// # Safety
/// `*slot` as in the module documentation.
unsafe fn store(slot: &mut fmi2FMUstate, state: SavedState) -> Result<fmi2Status, FmiError> {
    if slot.is_null() {
        *slot = Box::new(state).into_handle();
    } else {
        // SAFETY: forwarded.
        *unsafe { saved(*slot)? } = state;
    }
    Ok(fmi2OK)
}

/// `fmi2GetFMUstate`: `*FMUstate` NULL → a new state; else overwritten.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetFMUstate, |inst| {
            let slot = out(FMUstate, "FMUstate")?;
            store(slot, inst.get_fmu_state()?)
        })
    }
}

/// `fmi2SetFMUstate`: restores the simulation and the FMI state.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe { with_instance(c, Func::SetFMUstate, |inst| inst.set_fmu_state(saved(FMUstate)?)) }
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` (NULL is fine) and sets it to NULL.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::FreeFMUstate, |_| {
            let slot = out(FMUstate, "FMUstate")?;
            if !slot.is_null() {
                SavedState::free_handle(*slot)?;
                *slot = std::ptr::null_mut();
            }
            Ok(fmi2OK)
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SerializedFMUstateSize, |inst| {
            let size = out(size, "size")?;
            *size = inst.serialized_size(saved(FMUstate)?)?;
            Ok(fmi2OK)
        })
    }
}

/// `fmi2SerializeFMUstate` into a buffer of `size` bytes.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SerializeFMUstate, |inst| {
            let buffer = slice_mut(serializedState.cast::<u8>(), size, "serializedState")?;
            inst.serialize(saved(FMUstate)?, buffer)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: `*FMUstate` NULL (as fmpy passes it) → a new
/// state; else overwritten.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::DeSerializeFMUstate, |inst| {
            let blob = slice(serializedState.cast::<u8>(), size, "serializedState")?;
            let slot = out(FMUstate, "FMUstate")?;
            store(slot, inst.deserialize(blob)?)
        })
    }
}

// ---------------------------------------------------------------------------
// Unsupported capabilities
// ---------------------------------------------------------------------------

/// `fmi2GetDirectionalDerivative`: unsupported (`providesDirectionalDerivative = false`).
///
/// # Safety
/// See the module documentation.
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
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetDirectionalDerivative, |_| {
            Err(FmiError::Unsupported("directional derivatives (providesDirectionalDerivative = false)"))
        })
    }
}

/// `fmi2SetRealInputDerivatives`: unsupported (`canInterpolateInputs = false`).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::SetRealInputDerivatives, |_| Err(FmiError::Unsupported("input derivatives (canInterpolateInputs = false)")))
    }
}

/// `fmi2GetRealOutputDerivatives`: unsupported (`maxOutputDerivativeOrder = 0`).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetRealOutputDerivatives, |_| {
            Err(FmiError::Unsupported("output derivatives (maxOutputDerivativeOrder = 0)"))
        })
    }
}

/// `fmi2CancelStep`: unsupported, there is never a step to cancel.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::CancelStep, |_| {
            Err(FmiError::Unsupported("cancelling a step (canRunAsynchronuously = false: fmi2DoStep returns only when the step is done)"))
        })
    }
}

// ---------------------------------------------------------------------------
// Stepping and status
// ---------------------------------------------------------------------------

/// `fmi2DoStep`: fmi2OK, fmi2Discard when the model terminated (then
/// `fmi2GetBooleanStatus(fmi2Terminated)` is true), or fmi2Error.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe { with_instance(c, Func::DoStep, |inst| inst.do_step(currentCommunicationPoint, communicationStepSize)) }
}

/// `fmi2GetStatus`: nothing to report (no asynchronous steps): fmi2Discard.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetStatus, |inst| {
            out(value, "value")?;
            inst.unreported_status(Func::GetStatus, s)
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetRealStatus, |inst| {
            let value = out(value, "value")?;
            if s != fmi2LastSuccessfulTime {
                return inst.unreported_status(Func::GetRealStatus, s);
            }
            *value = inst.last_successful_time();
            Ok(fmi2OK)
        })
    }
}

/// `fmi2GetIntegerStatus`: FMI 2.0 defines no Integer status: fmi2Discard.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetIntegerStatus, |inst| {
            out(value, "value")?;
            inst.unreported_status(Func::GetIntegerStatus, s)
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated`.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetBooleanStatus, |inst| {
            let value = out(value, "value")?;
            if s != fmi2Terminated {
                return inst.unreported_status(Func::GetBooleanStatus, s);
            }
            *value = if inst.has_terminated() { fmi2True } else { fmi2False };
            Ok(fmi2OK)
        })
    }
}

/// `fmi2GetStringStatus`: no pending step to describe: fmi2Discard.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    // SAFETY: see the module documentation.
    unsafe {
        with_instance(c, Func::GetStringStatus, |inst| {
            out(value, "value")?;
            inst.unreported_status(Func::GetStringStatus, s)
        })
    }
}
