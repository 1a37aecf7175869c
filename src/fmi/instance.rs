//! One FMU instance: the state machine, the copied logger and the
//! [`Simulation`] it drives. Everything here is safe Rust; the raw pointers
//! stay in [`super::abi`], which turns them into slices and references.
//!
//! Every call goes through [`Instance::run`]: it checks the state table of
//! [`super::machine`], runs the body under `catch_unwind`, and on any error
//! logs `"<function>: <reason>"` and moves the instance to the error state.

// The FMI constants keep the standard's spelling, also in patterns.
#![allow(non_upper_case_globals)]

use super::fmustate::{FmuStateError, SavedState};
use super::log::{Categories, Category, Logger};
use super::machine::{FmiState, Func};
use super::types::fmi2Status::{self, fmi2Discard, fmi2Error, fmi2OK};
use super::types::{
    fmi2Boolean, fmi2CoSimulation, fmi2DoStepStatus, fmi2False, fmi2LastSuccessfulTime, fmi2ModelExchange, fmi2PendingStatus,
    fmi2StatusKind, fmi2Terminated, fmi2True, fmi2Type,
};
use super::uri::{UriError, file_uri_to_path};
use crate::simulation::{Causality, Role, SimError, Simulation, StepOutcome, VarType, Variability, Variable};
use crate::vehicle::{Description, Params, RESOURCE_FILE, Value, VehicleError};
use std::ffi::CStr;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

/// Marks live instances (first field), to catch a wrong component pointer.
const MAGIC: u64 = u64::from_le_bytes(*b"RFMUINST");

/// Why a call was refused. The wrapper prefixes the function name.
#[derive(Debug, thiserror::Error)]
pub enum FmiError {
    /// The function is not allowed in the current state.
    #[error("not allowed in state {state} (allowed in: {allowed})")]
    State {
        /// Current state.
        state: &'static str,
        /// States in which the function is allowed.
        allowed: String,
    },
    /// A required pointer argument is NULL.
    #[error("argument {0} is NULL")]
    Null(String),
    /// No variable of this type has the value reference.
    #[error("unknown value reference {vr}: this FMU has no {ty} variable with it")]
    UnknownReference {
        /// The value reference.
        vr: u32,
        /// The FMI type asked for.
        ty: &'static str,
    },
    /// The value reference belongs to a variable of another type.
    #[error("value reference {vr} is '{name}', a {actual} variable, not a {asked} one (use fmi2Get{actual})")]
    WrongType {
        /// The value reference.
        vr: u32,
        /// Name of the variable it belongs to.
        name: String,
        /// Its FMI type.
        actual: &'static str,
        /// The FMI type of the function called.
        asked: &'static str,
    },
    /// The variable cannot be set now (or ever).
    #[error("variable '{name}' (vr {vr}) cannot be set: {why}")]
    NotSettable {
        /// Variable name.
        name: String,
        /// Value reference.
        vr: u32,
        /// The rule that forbids it.
        why: String,
    },
    /// NaN or an infinity.
    #[error("variable '{name}' (vr {vr}): {value} is not a finite number")]
    NonFinite {
        /// Variable name.
        name: String,
        /// Value reference.
        vr: u32,
        /// The value given.
        value: f64,
    },
    /// Another bad argument.
    #[error("{0}")]
    Argument(String),
    /// A capability this FMU declares false.
    #[error("not supported by this FMU: {0}")]
    Unsupported(&'static str),
    /// The simulation refused.
    #[error("{0}")]
    Sim(#[from] SimError),
    /// A saved state or blob cannot be used.
    #[error("{0}")]
    FmuState(#[from] FmuStateError),
    /// A bug: the body panicked.
    #[error("internal error (panic: {0})")]
    Panic(String),
}

/// Why `fmi2Instantiate` returned NULL.
#[derive(Debug, thiserror::Error)]
pub enum InstantiateError {
    /// A required string is NULL.
    #[error("argument {0} is NULL")]
    Null(&'static str),
    /// Model exchange was asked for.
    #[error("this FMU supports co-simulation only (fmuType = fmi2CoSimulation), not fmi2ModelExchange")]
    ModelExchange,
    /// An fmuType that FMI 2.0 does not define.
    #[error("fmuType = {0} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)")]
    UnknownType(fmi2Type),
    /// The resource location is not a usable file URI.
    #[error("fmuResourceLocation: {0}")]
    Uri(#[from] UriError),
    /// The vehicle file cannot be read.
    #[error("cannot read the vehicle description {}: {error}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// What the system said.
        error: std::io::Error,
    },
    /// The vehicle file is not a valid description.
    #[error("{}", describe_vehicle_error(path, error))]
    Description {
        /// The file.
        path: PathBuf,
        /// The description's error.
        error: VehicleError,
    },
    /// The GUID passed does not belong to the vehicle in the resources.
    #[error("fmuGUID {given} does not match the vehicle description {} (its GUID is {actual}): modelDescription.xml and resources/{RESOURCE_FILE} come from different exports", path.display())]
    Guid {
        /// GUID from the host (modelDescription.xml).
        given: String,
        /// GUID of the description read.
        actual: String,
        /// The file.
        path: PathBuf,
    },
    /// The description cannot be simulated.
    #[error("the vehicle description {} cannot be simulated: {error}", path.display())]
    Simulation {
        /// The file.
        path: PathBuf,
        /// The simulation's error.
        error: SimError,
    },
    /// A bug.
    #[error("internal error (panic: {0})")]
    Panic(String),
}

fn describe_vehicle_error(path: &std::path::Path, e: &VehicleError) -> String {
    match e {
        // Its message starts with the source name, which is the path.
        VehicleError::Syntax { .. } => format!("invalid vehicle description: {e}"),
        _ => format!("invalid vehicle description {}: {e}", path.display()),
    }
}

/// One FMU instance. `#[repr(C)]` with the marker first, so that a
/// component pointer can be checked before the rest is touched.
#[repr(C)]
#[derive(Debug)]
pub struct Instance {
    magic: u64,
    log: Logger,
    state: FmiState,
    guid: String,
    sim: Simulation,
    /// Stop time from `fmi2SetupExperiment`, if defined.
    stop_time: Option<f64>,
    /// The model terminated (a step returned fmi2Discard).
    terminated: bool,
}

/// What `fmi2Instantiate` was given, as safe values.
#[derive(Debug)]
pub struct InstantiateArgs<'a> {
    /// instanceName (None: NULL).
    pub name: Option<&'a CStr>,
    /// fmuType.
    pub fmu_type: fmi2Type,
    /// fmuGUID (None: NULL).
    pub guid: Option<&'a CStr>,
    /// fmuResourceLocation (None: NULL).
    pub resource_location: Option<&'a CStr>,
    /// loggingOn.
    pub logging_on: bool,
}

impl Instance {
    /// Creates an instance, or logs why not and returns None.
    pub fn instantiate(mut log: Logger, args: InstantiateArgs<'_>) -> Option<Box<Instance>> {
        log.categories = if args.logging_on { Categories::default_on() } else { Categories::none() };
        let built =
            catch_unwind(AssertUnwindSafe(|| Instance::build(&args))).unwrap_or_else(|p| Err(InstantiateError::Panic(panic_message(p))));
        match built {
            Ok((guid, sim, file)) => {
                log.log(
                    fmi2OK,
                    Category::Events,
                    &format!(
                        "fmi2Instantiate: vehicle '{}' from {}, GUID {guid}, {} variables",
                        sim.description().name,
                        file.display(),
                        sim.variables().len()
                    ),
                );
                let state = FmiState::Instantiated;
                Some(Box::new(Instance { magic: MAGIC, log, state, guid, sim, stop_time: None, terminated: false }))
            }
            Err(e) => {
                log.log(fmi2Error, Category::StatusError, &format!("fmi2Instantiate: {e}"));
                None
            }
        }
    }

    fn build(args: &InstantiateArgs<'_>) -> Result<(String, Simulation, PathBuf), InstantiateError> {
        args.name.ok_or(InstantiateError::Null("instanceName"))?;
        match args.fmu_type {
            fmi2CoSimulation => {}
            fmi2ModelExchange => return Err(InstantiateError::ModelExchange),
            other => return Err(InstantiateError::UnknownType(other)),
        }
        let given = args.guid.ok_or(InstantiateError::Null("fmuGUID"))?.to_string_lossy();
        let location = args.resource_location.ok_or(InstantiateError::Null("fmuResourceLocation"))?;
        let path = file_uri_to_path(location.to_bytes())?.join(RESOURCE_FILE);
        // Bounded: the resources may come from anyone.
        let limit = crate::limits::MAX_VEHICLE_FILE_BYTES;
        let text = crate::limits::read_text(&path, limit, "a vehicle file (limits::MAX_VEHICLE_FILE_BYTES)").map_err(|e| {
            let error = match e {
                crate::limits::ReadError::Io(error) => error,
                too_large => std::io::Error::new(std::io::ErrorKind::InvalidData, too_large.to_string()),
            };
            InstantiateError::Read { path: path.clone(), error }
        })?;
        let desc = Description::from_toml(&text, &path.display().to_string())
            .map_err(|error| InstantiateError::Description { path: path.clone(), error })?;
        let actual = desc.guid();
        if actual != given {
            return Err(InstantiateError::Guid { given: given.into_owned(), actual, path });
        }
        let resources = path.parent().map(std::path::Path::to_path_buf).unwrap_or_default();
        let sim = Simulation::new_in(desc, &resources).map_err(|error| InstantiateError::Simulation { path: path.clone(), error })?;
        Ok((actual, sim, path))
    }

    /// Hands the instance to the host.
    pub fn into_handle(self: Box<Self>) -> *mut std::ffi::c_void {
        Box::into_raw(self).cast()
    }

    /// The instance behind a component pointer, or None for NULL, a
    /// misaligned pointer or one without the marker (such a call returns
    /// fmi2Error without logging: there is no logger to log with). A pointer
    /// to freed memory cannot be detected.
    ///
    /// # Safety
    /// `c` is NULL or points to at least 8 readable bytes; if those hold the
    /// marker it is a live instance from [`Instance::into_handle`], not used
    /// elsewhere for the lifetime `'a` (FMI forbids concurrent calls on one
    /// instance).
    pub unsafe fn from_handle<'a>(c: *mut std::ffi::c_void) -> Option<&'a mut Instance> {
        let p = c.cast::<Instance>();
        if p.is_null() || !p.is_aligned() {
            return None;
        }
        // SAFETY: aligned, non-NULL, readable by the caller's promise.
        let magic = unsafe { std::ptr::read(p.cast::<u64>()) };
        // SAFETY: the marker says it is a live instance.
        (magic == MAGIC).then(|| unsafe { &mut *p })
    }

    /// Frees an instance made by [`Instance::into_handle`] (NULL or a
    /// pointer that is not an instance: nothing happens).
    ///
    /// # Safety
    /// As for [`Instance::from_handle`]; the handle is not used afterwards.
    pub unsafe fn free_handle(c: *mut std::ffi::c_void) {
        // SAFETY: forwarded.
        if let Some(inst) = unsafe { Instance::from_handle(c) } {
            inst.run(Func::FreeInstance, |i| {
                i.event("fmi2FreeInstance");
                Ok(fmi2OK)
            });
            inst.magic = 0; // a second free is then ignored (while the memory is not reused)
            // SAFETY: the handle came from Box::into_raw and is given up by the caller.
            drop(unsafe { Box::from_raw(inst as *mut Instance) });
        }
    }

    /// Runs one function: state check, body under `catch_unwind`, error
    /// handling. Any error is logged as `"<function>: <reason>"` and moves
    /// the instance to the error state; the body's own status is returned
    /// otherwise.
    pub fn run(&mut self, func: Func, body: impl FnOnce(&mut Instance) -> Result<fmi2Status, FmiError>) -> fmi2Status {
        let (name, mask) = func.spec();
        self.trace(|| format!("{name} in state {}", self.state.name()));
        let outcome = if func.allowed_in(self.state) {
            catch_unwind(AssertUnwindSafe(|| body(self))).unwrap_or_else(|p| Err(FmiError::Panic(panic_message(p))))
        } else {
            Err(FmiError::State { state: self.state.name(), allowed: FmiState::names(mask) })
        };
        match outcome {
            Ok(status) => status,
            Err(e) => {
                let entering = !matches!(self.state, FmiState::Error | FmiState::Fatal);
                let hint =
                    if entering { "; the instance is now in the error state (fmi2Reset, fmi2SetFMUstate or fmi2FreeInstance)" } else { "" };
                self.log.log(fmi2Error, Category::StatusError, &format!("{name}: {e}{hint}"));
                if entering {
                    self.state = FmiState::Error;
                }
                fmi2Error
            }
        }
    }

    /// The current FMI state.
    pub fn state(&self) -> FmiState {
        self.state
    }

    fn trace(&self, message: impl FnOnce() -> String) {
        if self.log.enabled(Category::Calls, fmi2OK) {
            self.log.log(fmi2OK, Category::Calls, &message());
        }
    }

    fn event(&self, message: &str) {
        self.log.log(fmi2OK, Category::Events, message);
    }

    /// fmi2SetDebugLogging: `names` are the categories (None: a NULL entry).
    pub fn set_debug_logging(&mut self, on: bool, names: &[Option<String>]) -> Result<fmi2Status, FmiError> {
        let mut cats = Vec::with_capacity(names.len());
        for (i, name) in names.iter().enumerate() {
            let name = name.as_deref().ok_or_else(|| FmiError::Null(format!("categories[{i}]")))?;
            let known = || super::log::CATEGORIES.iter().map(|c| c.0).collect::<Vec<_>>().join(", ");
            let c = Category::from_name(name)
                .ok_or_else(|| FmiError::Argument(format!("unknown log category '{name}'; this FMU knows {}", known())))?;
            cats.push(c);
        }
        if cats.is_empty() {
            self.log.categories = if on { Categories::all() } else { Categories::none() };
        } else {
            for c in cats {
                self.log.categories.set(c, on);
            }
        }
        Ok(fmi2OK)
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<fmi2Status, FmiError> {
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return Err(FmiError::Argument(format!("stopTime = {stop} s: must be a finite number ≥ startTime = {start} s")));
        }
        self.sim.setup_experiment(tolerance, start)?;
        self.stop_time = stop;
        self.trace(|| format!("fmi2SetupExperiment: tolerance {tolerance:?}, start {start} s, stop {stop:?} s"));
        Ok(fmi2OK)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<fmi2Status, FmiError> {
        self.state = FmiState::InitializationMode;
        self.event("fmi2EnterInitializationMode");
        Ok(fmi2OK)
    }

    /// fmi2ExitInitializationMode: builds the vehicle from the parameters.
    pub fn exit_initialization_mode(&mut self) -> Result<fmi2Status, FmiError> {
        self.sim.initialize()?;
        self.state = FmiState::StepComplete;
        self.event(&format!("fmi2ExitInitializationMode: initialised at t = {} s", self.sim.time()));
        Ok(fmi2OK)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<fmi2Status, FmiError> {
        self.state = FmiState::Terminated;
        self.event(&format!("fmi2Terminate at t = {} s", self.sim.time()));
        Ok(fmi2OK)
    }

    /// fmi2Reset: back to the state after instantiation.
    pub fn reset(&mut self) -> Result<fmi2Status, FmiError> {
        self.sim.reset()?;
        self.state = FmiState::Instantiated;
        self.stop_time = None;
        self.terminated = false;
        self.event("fmi2Reset: back to instantiated, all values at their start values");
        Ok(fmi2OK)
    }

    /// The variable of type `ty` with value reference `vr`; an error naming
    /// the variable and its type when `vr` belongs to another type.
    fn typed_variable(&self, vr: u32, ty: VarType) -> Result<&Variable, FmiError> {
        let asked = ty.fmi_name();
        match self.sim.variables().get(vr as usize) {
            Some(v) if v.var_type == ty => Ok(v),
            Some(v) => Err(FmiError::WrongType { vr, name: v.name.clone(), actual: v.var_type.fmi_name(), asked }),
            None => Err(FmiError::UnknownReference { vr, ty: asked }),
        }
    }

    fn real_variable(&self, vr: u32) -> Result<&Variable, FmiError> {
        self.typed_variable(vr, VarType::Real)
    }

    /// fmi2GetReal (all references are checked before anything is written).
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<fmi2Status, FmiError> {
        for &vr in vrs {
            self.real_variable(vr)?;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            *value = match self.sim.variables()[vr as usize].causality {
                Causality::CalculatedParameter if !self.sim.is_initialized() => self.calculated_value(vr)?,
                _ => self.sim.get_real(vr)?,
            };
        }
        Ok(fmi2OK)
    }

    /// The value of calculated parameter `vr`: its formula evaluated with
    /// the values the independent parameters have now. (Before
    /// fmi2ExitInitializationMode the simulation still holds the values of
    /// its last build; from then on, when no parameter can change, the two
    /// agree.)
    fn calculated_value(&mut self, vr: u32) -> Result<f64, FmiError> {
        let params: Vec<(String, Option<String>, u32)> = self
            .sim
            .variables()
            .iter()
            .filter(|v| matches!(v.role, Role::VehicleParameter(_)))
            .map(|v| (v.name.clone(), v.formula.clone(), v.vr))
            .collect();
        let mut table = Vec::with_capacity(params.len());
        for (name, formula, vr) in &params {
            let value = match formula {
                Some(f) => Value::Expr(f.clone()),
                None => Value::Num(self.sim.get_real(*vr)?),
            };
            table.push((name.as_str(), value));
        }
        let name = &self.sim.variables()[vr as usize].name;
        let bad = |why: String| FmiError::Argument(format!("calculated parameter '{name}': {why}"));
        let value =
            Params::evaluate(table).map_err(|e| bad(e.to_string()))?.get(name).ok_or_else(|| bad("not in the vehicle file".into()))?;
        if !value.is_finite() {
            return Err(bad(format!("{value} with the parameters as set")));
        }
        Ok(value)
    }

    /// Whether `var` may be set in the current state. The FMI 2.0 rules:
    /// outputs never; fixed parameters before fmi2ExitInitializationMode;
    /// tunable parameters and inputs also between steps.
    fn check_settable(&self, var: &Variable) -> Result<(), FmiError> {
        let refuse = |why: String| Err(FmiError::NotSettable { name: var.name.clone(), vr: var.vr, why });
        let before_init_end = matches!(self.state, FmiState::Instantiated | FmiState::InitializationMode);
        match (var.causality, var.variability) {
            (Causality::Output, _) => refuse("it is an output".into()),
            (Causality::CalculatedParameter, _) => refuse(format!(
                "it is a calculated parameter, {} = {}, which follows the parameters it names; set those instead",
                var.name,
                var.formula.as_deref().unwrap_or("?")
            )),
            (Causality::Parameter, Variability::Fixed) if !before_init_end => {
                refuse(format!("it is a fixed parameter, settable only before fmi2ExitInitializationMode (state is {})", self.state.name()))
            }
            _ if matches!(self.state, FmiState::Instantiated | FmiState::InitializationMode | FmiState::StepComplete) => Ok(()),
            _ => refuse(format!("nothing can be set in state {}", self.state.name())),
        }
    }

    /// fmi2SetReal (all references and values are checked first, each input
    /// against its range, the `min` and `max` of modelDescription.xml; if the
    /// simulation then refuses one value, the earlier ones stay set and the
    /// instance is in the error state anyway).
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<fmi2Status, FmiError> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = self.real_variable(vr)?;
            self.check_settable(var)?;
            if !value.is_finite() {
                return Err(FmiError::NonFinite { name: var.name.clone(), vr, value });
            }
            Simulation::check_value(var, value)?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.sim.set_real(vr, value)?;
            self.trace(|| format!("fmi2SetReal: {} := {value}", self.sim.variables()[vr as usize].name));
        }
        Ok(fmi2OK)
    }

    /// fmi2GetBoolean: fmi2True or fmi2False per reference (all references
    /// are checked before anything is written). The Boolean variables are
    /// outputs computed with the Real ones (the flange contact flags of the
    /// nonlinear model).
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [fmi2Boolean]) -> Result<fmi2Status, FmiError> {
        for &vr in vrs {
            self.typed_variable(vr, VarType::Boolean)?;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            *value = if self.sim.get_boolean(vr)? { fmi2True } else { fmi2False };
        }
        Ok(fmi2OK)
    }

    /// fmi2SetBoolean: every Boolean variable of this FMU is an output, so
    /// any reference is refused (with the reason); an empty call is fine.
    pub fn set_boolean(&mut self, vrs: &[u32], _values: &[fmi2Boolean]) -> Result<fmi2Status, FmiError> {
        for &vr in vrs {
            let var = self.typed_variable(vr, VarType::Boolean)?;
            self.check_settable(var)?;
        }
        match vrs.first() {
            None => Ok(fmi2OK),
            // Only a settable Boolean (an input or parameter, which this FMU
            // does not have) gets here: refuse rather than ignore the value.
            Some(_) => Err(FmiError::Unsupported("setting Boolean inputs or parameters (this FMU has none)")),
        }
    }

    /// fmi2Get/SetInteger, fmi2Get/SetString: this FMU has no such variables.
    pub fn no_variables_of_type(&mut self, ty: &'static str, vrs: &[u32]) -> Result<fmi2Status, FmiError> {
        match vrs.first() {
            Some(&vr) => Err(FmiError::UnknownReference { vr, ty }),
            None => Ok(fmi2OK),
        }
    }

    fn save(&self) -> SavedState {
        SavedState::new(&self.guid, self.state, self.terminated, self.stop_time, self.sim.state().clone())
    }

    /// fmi2GetFMUstate: the state to hand out (the ABI stores it in the
    /// host's slot).
    pub fn get_fmu_state(&mut self) -> Result<SavedState, FmiError> {
        self.trace(|| format!("fmi2GetFMUstate: saved t = {} s, state {}", self.sim.time(), self.state.name()));
        Ok(self.save())
    }

    /// fmi2SetFMUstate: restores the simulation and the FMI state.
    pub fn set_fmu_state(&mut self, saved: &SavedState) -> Result<fmi2Status, FmiError> {
        saved.check_guid(&self.guid)?;
        self.sim.set_state(&saved.sim)?;
        self.state = saved.fmi_state;
        self.terminated = saved.terminated;
        self.stop_time = saved.stop_time;
        self.event(&format!("fmi2SetFMUstate: restored t = {} s, state {}", self.sim.time(), self.state.name()));
        Ok(fmi2OK)
    }

    /// fmi2SerializedFMUstateSize.
    pub fn serialized_size(&mut self, saved: &SavedState) -> Result<usize, FmiError> {
        Ok(saved.to_bytes().len())
    }

    /// fmi2SerializeFMUstate into the host's buffer.
    pub fn serialize(&mut self, saved: &SavedState, buffer: &mut [u8]) -> Result<fmi2Status, FmiError> {
        let blob = saved.to_bytes();
        if buffer.len() < blob.len() {
            return Err(FmiError::Argument(format!(
                "the buffer has {} bytes, the state needs {} (the size given by fmi2SerializedFMUstateSize)",
                buffer.len(),
                blob.len()
            )));
        }
        buffer[..blob.len()].copy_from_slice(&blob);
        Ok(fmi2OK)
    }

    /// fmi2DeSerializeFMUstate: the state read from `blob`, if it belongs
    /// to this FMU (the ABI stores it in the host's slot).
    pub fn deserialize(&mut self, blob: &[u8]) -> Result<SavedState, FmiError> {
        let saved = SavedState::from_bytes(blob)?;
        saved.check_guid(&self.guid)?;
        Ok(saved)
    }

    /// fmi2DoStep. `t` must be the current time (within 1e-9·max(1, |t|));
    /// the model's own time is used from there.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<fmi2Status, FmiError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::Argument(format!("communicationStepSize = {h}: must be a finite number > 0")));
        }
        let now = self.sim.time();
        if !(t.is_finite() && (t - now).abs() <= 1e-9 * now.abs().max(1.0)) {
            return Err(FmiError::Argument(format!(
                "currentCommunicationPoint = {t} s is not the FMU's current time {now} s (steps must follow each other; use fmi2SetFMUstate to go back)"
            )));
        }
        if let Some(stop) = self.stop_time
            && now + h > stop + 1e-9 * stop.abs().max(1.0)
        {
            return Err(FmiError::Argument(format!(
                "a step of {h} s from {now} s ends at {} s, past the stop time {stop} s given to fmi2SetupExperiment",
                now + h
            )));
        }
        self.trace(|| format!("fmi2DoStep: t = {now} s, h = {h} s"));
        match self.sim.do_step(now, h)? {
            StepOutcome::Completed => Ok(fmi2OK),
            StepOutcome::Terminated(reason) => {
                self.terminated = true;
                self.state = FmiState::StepFailed;
                self.log.log(fmi2Discard, Category::StatusError, &format!(
                    "fmi2DoStep: the simulation cannot go on: {reason}; fmi2GetBooleanStatus(fmi2Terminated) is now fmi2True, the last successful time is {now} s"
                ));
                Ok(fmi2Discard)
            }
        }
    }

    /// fmi2LastSuccessfulTime: the time reached by the last completed step.
    pub fn last_successful_time(&self) -> f64 {
        self.sim.time()
    }

    /// fmi2Terminated: whether the model ended the simulation.
    pub fn has_terminated(&self) -> bool {
        self.terminated
    }

    /// The answer of `func` to a status kind it does not report (see
    /// [`Func::GetStatus`] and the others): fmi2Discard with the reason, or
    /// fmi2Error for a number that is no fmi2StatusKind.
    pub fn unreported_status(&self, func: Func, kind: fmi2StatusKind) -> Result<fmi2Status, FmiError> {
        let (name, reporter) = match kind {
            fmi2DoStepStatus => ("fmi2DoStepStatus", Func::GetStatus),
            fmi2PendingStatus => ("fmi2PendingStatus", Func::GetStringStatus),
            fmi2LastSuccessfulTime => ("fmi2LastSuccessfulTime", Func::GetRealStatus),
            fmi2Terminated => ("fmi2Terminated", Func::GetBooleanStatus),
            other => return Err(FmiError::Argument(format!("status kind {other} is not an fmi2StatusKind (0 to 3)"))),
        };
        if reporter == func {
            self.cannot_report(
                func,
                &format!("{name}: fmi2DoStep is synchronous and never returns fmi2Pending, so there is no pending step to report on"),
            )
        } else {
            self.cannot_report(func, &format!("{name} is reported by {}, not by {}", reporter.name(), func.name()))
        }
    }

    /// A `fmi2Get*Status` kind that cannot be reported: fmi2Discard with the
    /// reason, as the standard prescribes; the state does not change.
    pub fn cannot_report(&self, func: Func, why: &str) -> Result<fmi2Status, FmiError> {
        self.log.log(fmi2Discard, Category::StatusError, &format!("{}: {why}", func.name()));
        Ok(fmi2Discard)
    }
}

/// The text of a panic payload.
pub fn panic_message(payload: Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown payload".to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instance() -> Box<Instance> {
        let desc = crate::vehicle::load("wickens-wheelset").unwrap();
        let guid = desc.guid();
        let sim = Simulation::new(desc).unwrap();
        // SAFETY: NULL callbacks are allowed.
        let log = unsafe { Logger::from_callbacks(std::ptr::null(), "t") };
        Box::new(Instance { magic: MAGIC, log, state: FmiState::Instantiated, guid, sim, stop_time: None, terminated: false })
    }

    #[test]
    fn a_panicking_body_gives_fmi2error_and_the_error_state() {
        let mut i = instance();
        let s = i.run(Func::SetupExperiment, |_| panic!("boom"));
        assert_eq!(s, fmi2Error);
        assert_eq!(i.state(), FmiState::Error);
        // Reset recovers.
        assert_eq!(i.run(Func::Reset, |i| i.reset()), fmi2OK);
        assert_eq!(i.state(), FmiState::Instantiated);
    }

    #[test]
    fn wrong_state_is_refused_before_the_body_runs() {
        let mut i = instance();
        let mut ran = false;
        assert_eq!(
            i.run(Func::DoStep, |_| {
                ran = true;
                Ok(fmi2OK)
            }),
            fmi2Error
        );
        assert!(!ran);
        assert_eq!(i.state(), FmiState::Error);
    }

    #[test]
    fn panic_payloads_are_read() {
        assert_eq!(panic_message(Box::new("a")), "a");
        assert_eq!(panic_message(Box::new(String::from("b"))), "b");
        assert_eq!(panic_message(Box::new(3)), "unknown payload");
    }
}
