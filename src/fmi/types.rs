//! The C types of FMI 2.0 (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`),
//! spelled as in the standard so that the ABI reads like the header.
//!
//! Enumerations that the host *passes in* (`fmi2Type`, `fmi2StatusKind`) are
//! plain `c_int` with constants: a host may pass any integer, and a Rust enum
//! with an out-of-range value would be undefined behaviour. `fmi2Status`,
//! which only this library produces, is a `#[repr(C)]` enum.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// An instance, as seen by the host (a `Box<Instance>` turned into a raw pointer).
pub type fmi2Component = *mut c_void;
/// The host's pointer handed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// A saved FMU state (a `Box<SavedState>` turned into a raw pointer).
pub type fmi2FMUstate = *mut c_void;
/// Value reference.
pub type fmi2ValueReference = c_uint;
/// fmi2Real.
pub type fmi2Real = f64;
/// fmi2Integer.
pub type fmi2Integer = c_int;
/// fmi2Boolean (`fmi2True` = 1, `fmi2False` = 0; any non-zero value is read as true).
pub type fmi2Boolean = c_int;
/// fmi2Char.
pub type fmi2Char = c_char;
/// A NUL-terminated string owned by whoever passes it.
pub type fmi2String = *const fmi2Char;
/// One byte of a serialised FMU state.
pub type fmi2Byte = c_char;

/// fmi2True.
pub const fmi2True: fmi2Boolean = 1;
/// fmi2False.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Type` as passed to `fmi2Instantiate`.
pub type fmi2Type = c_int;
/// Model exchange (not supported by this FMU).
pub const fmi2ModelExchange: fmi2Type = 0;
/// Co-simulation.
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind` as passed to `fmi2Get*Status`.
pub type fmi2StatusKind = c_int;
/// Status of an asynchronous `fmi2DoStep`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// Progress text of an asynchronous `fmi2DoStep`.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// Time reached by the last successful step.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// Whether the slave wants the simulation to end.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// What every function returns (ordered: worse statuses compare greater).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// All well.
    fmi2OK = 0,
    /// Not quite right, but the computation can continue.
    fmi2Warning = 1,
    /// The call did not succeed; here only from `fmi2DoStep` when the model
    /// terminated, and from `fmi2Get*Status` for a kind it cannot report.
    fmi2Discard = 2,
    /// The call failed; the instance is in the error state.
    fmi2Error = 3,
    /// Irreparable (never returned by this FMU).
    fmi2Fatal = 4,
    /// Asynchronous step running (never returned: `fmi2DoStep` is synchronous).
    fmi2Pending = 5,
}

impl fmi2Status {
    /// The standard's name, for log messages.
    pub fn name(self) -> &'static str {
        match self {
            fmi2Status::fmi2OK => "fmi2OK",
            fmi2Status::fmi2Warning => "fmi2Warning",
            fmi2Status::fmi2Discard => "fmi2Discard",
            fmi2Status::fmi2Error => "fmi2Error",
            fmi2Status::fmi2Fatal => "fmi2Fatal",
            fmi2Status::fmi2Pending => "fmi2Pending",
        }
    }
}

/// The host's printf-style logger: `(env, instanceName, status, category, format, ...)`.
/// This library always calls it with the format `"%s"` and its message as the
/// single variadic argument.
pub type fmi2CallbackLogger = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>;
/// `calloc`-like allocator (unused: `canNotUseMemoryManagementFunctions = true`).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `free`-like deallocator (unused).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// Completion callback of an asynchronous step (unused: steps are synchronous).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// The callbacks passed to `fmi2Instantiate`. Only valid during that call:
/// the instance copies what it keeps.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger (may be NULL: then nothing is logged).
    pub logger: fmi2CallbackLogger,
    /// Allocator (ignored).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Deallocator (ignored).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Step-finished callback (ignored).
    pub stepFinished: fmi2StepFinished,
    /// Handed back to the logger as its first argument.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2GetTypesPlatform()`.
pub const fmi2TypesPlatform: &std::ffi::CStr = c"default";
/// `fmi2GetVersion()`.
pub const fmi2Version: &std::ffi::CStr = c"2.0";
