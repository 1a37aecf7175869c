//! The FMI 2.0 co-simulation C ABI over a [`crate::simulation::Simulation`].
//!
//! This layer knows no physics: it turns the host's calls into calls of the
//! simulation, enforces the FMI state machine, checks every pointer and
//! value reference it can, and says why it refuses, through the host's
//! logger. One cdylib serves every vehicle: `fmi2Instantiate` reads
//! `resources/vehicle.toml` and checks the GUID against it.
//!
//! | module | job |
//! |---|---|
//! | [`abi`] | the 34 `extern "C"` functions: raw arguments → safe values → one call into an instance |
//! | [`functions`] | their names, for the checks of an FMU's binary |
//! | [`machine`] | the states and, per function, the states it is allowed in |
//! | [`instance`] | one instance: state, logger copy, simulation; every function's logic |
//! | [`fmustate`] | saved FMU states and their serialised form |
//! | [`log`] | log categories and the call of the host's logger (always with `"%s"`) |
//! | [`uri`] | `fmuResourceLocation` (RFC 3986 file URI) → path |
//! | [`types`] | the C types of the FMI 2.0 headers |
//!
//! # States and errors
//!
//! States: instantiated → (fmi2EnterInitializationMode) initializationMode →
//! (fmi2ExitInitializationMode) stepComplete ⇄ fmi2DoStep; a step on which
//! the model terminates returns fmi2Discard and leads to stepFailed, with
//! `fmi2GetBooleanStatus(fmi2Terminated)` true (fmpy would otherwise repeat
//! the step forever); fmi2Terminate leads to terminated; fmi2Reset from any
//! state back to instantiated. The table of allowed states per function is
//! [`machine::Func::spec`].
//!
//! Errors: every refusal or failure is logged as `"<function>: <reason>"`
//! (the reasons of fmi2Warning, fmi2Discard and fmi2Error are logged whatever
//! the categories, if the host gave a logger), the function returns
//! fmi2Error and the instance enters the error state, where only the
//! getters, fmi2Reset, fmi2SetFMUstate (with a state saved before),
//! fmi2FreeInstance and the handling of saved states are allowed. This
//! includes refusals for a wrong state or argument: FMI 2.0 §2.1.3 makes no
//! exception, and a host that calls out of order has lost track of the
//! slave anyway. Exceptions, where no instance exists: a NULL or foreign
//! component gives fmi2Error without a log message; fmi2Instantiate gives
//! NULL with a logged reason. A panic anywhere is caught and becomes
//! fmi2Error (or NULL) with the panic's message.
//!
//! Instances share nothing: there is no global or static state, so several
//! instances may run side by side, each on its own thread.
//!
//! # Variables and their types
//! Every variable is an fmi2Real except the nonlinear model's flange contact
//! flags `wheelset[i].left.flange` and `.right.flange`, which are fmi2Boolean
//! outputs (`variability="discrete"`: FMI 2.0 allows "continuous" only for
//! Reals). fmi2GetBoolean returns them as fmi2True/fmi2False with the checks
//! of fmi2GetReal; fmi2SetBoolean refuses them (outputs). A value reference
//! is the variable's index in the table whatever its type, so a reference
//! passed to the functions of the other type is refused with the variable's
//! name and type. There are no Integer or String variables.
//!
//! # Capabilities
//! canHandleVariableCommunicationStepSize, canGetAndSetFMUstate,
//! canSerializeFMUstate and canNotUseMemoryManagementFunctions are true
//! (Rust allocates its own memory; the host's allocator is never called);
//! directional derivatives, input/output derivatives, asynchronous steps
//! and cancelling a step are not supported and give fmi2Error.

pub mod abi;
pub mod fmustate;
pub mod functions;
pub mod instance;
pub mod log;
pub mod machine;
pub mod types;
pub mod uri;
