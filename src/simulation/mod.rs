//! One running vehicle: the state, the inputs, the outputs and their value
//! references. This is what the FMI layer drives; it is usable on its own.
//!
//! This module holds the step loop ([`Simulation::do_step`]: the linear or
//! the nonlinear model integrated over one communication step, then the
//! checks that end a run with a [`Termination`]) and the outputs. Beside
//! it: `variables` (the variable table and value references), `state`
//! (what changes while running, and its serialised form), `history` (the
//! track alignment remembered for the trailing wheelsets), `linear_step`
//! (the linear model's first-order system cached at one speed) and `csv`.
//!
//! ```
//! use railfmu::{simulation::Simulation, vehicle};
//! let mut sim = Simulation::new(vehicle::load("wickens-three-axle").unwrap()).unwrap();
//! let y1 = sim.vr("wheelset[1].y_start").unwrap();
//! sim.set_real(y1, 0.002).unwrap();
//! sim.initialize().unwrap();
//! for k in 0..100 {
//!     sim.do_step(k as f64 * 1e-3, 1e-3).unwrap();
//! }
//! let y = sim.get_real(sim.vr("wheelset[1].y").unwrap()).unwrap();
//! assert!(y.abs() < 0.002);
//! ```

pub mod csv;
mod history;
mod linear_step;
mod state;
pub mod variables;

pub use state::{SimState, StateError};
pub use variables::{Causality, Role, VarType, Variability, Variable};

use crate::contact::derailment::prudhomme_limit;
use crate::dynamics::LinearModel;
use crate::dynamics::integrate::{Dopri5, IntegrationError, Tolerance};
use crate::dynamics::linear::{GRAVITY, Side, WheelsetMotion, linear_wheel_creep};
use crate::dynamics::nonlinear::{Inputs, NonlinearError, NonlinearModel, Validity, WheelsetInput, WheelsetOutput};
use crate::dynamics::stiff::Rosenbrock23;
use crate::track::Track;
use crate::vehicle::{Assembly, Description, VehicleError};
use history::{alignment_near, alignment_with_now};
use linear_step::LinearStep;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use variables::WheelQuantity;

/// A lateral displacement beyond which the linear model is certainly no
/// longer valid (the flangeway is about ±10 mm): the run is ended.
pub const DIVERGENCE_LIMIT: f64 = 0.1;

/// State components smaller than this are set to zero after a step (see
/// `Simulation::finish_step`): far below any physical motion, far above the
/// subnormal range (< 2.2e-308) where floating-point arithmetic slows down.
const TINY_STATE: f64 = 1e-250;

/// Sets the components of `x` below [`TINY_STATE`] to zero.
fn flush_tiny(x: &mut [f64]) {
    for v in x {
        if v.abs() < TINY_STATE {
            *v = 0.0;
        }
    }
}

/// Why a call was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// No variable of that type has this value reference.
    #[error("unknown value reference {0}")]
    UnknownReference(u32),
    /// The value is not allowed for this variable.
    #[error("variable '{name}': {message}")]
    BadValue {
        /// Variable name.
        name: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// The variable cannot be set (an output, or a fixed parameter after initialisation).
    #[error("variable '{0}' cannot be set: {1}")]
    NotSettable(String, String),
    /// The parameters do not give a valid vehicle.
    #[error("invalid vehicle: {0}")]
    Vehicle(#[from] VehicleError),
    /// The integrator failed.
    #[error("integration failed: {0}")]
    Integration(#[from] IntegrationError),
    /// A saved state does not fit this simulation.
    #[error("FMU state: {0}")]
    State(#[from] StateError),
    /// The nonlinear model could not be built (profiles, contact data).
    #[error("nonlinear model: {0}")]
    Nonlinear(String),
    /// The eigenvalues behind the stability outputs cannot be had.
    #[error("stability outputs: {0}")]
    Eigen(#[from] crate::dynamics::eigen::EigenError),
    /// The vehicle file's `[track]` does not give a track.
    #[error("{field}: {message}")]
    Track {
        /// Path of the field, e.g. `track.section[2].radius`.
        field: String,
        /// What is wrong and what is allowed.
        message: String,
    },
}

impl SimError {
    /// The error of the `[track]` table `spec` of a vehicle file.
    pub fn track(error: &crate::track::TrackError, spec: &crate::track::TrackSpec) -> SimError {
        let (field, message) = spec.locate(error, "track");
        SimError::Track { field, message }
    }
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step is complete.
    Completed,
    /// The model left its validity; the simulation cannot go on.
    Terminated(Termination),
}

/// Why a step ended the run. Its `Display` is the message the CLI prints
/// and the FMU logs; times are the end of the step (or, from the
/// integrator, the time it reached), s, and speeds m/s.
#[derive(Debug, Clone, PartialEq)]
pub enum Termination {
    /// The linear model's integration gave a non-finite state: the vehicle
    /// is unstable at this speed.
    Unstable {
        /// Time the integrator reached.
        time: f64,
        /// Speed.
        speed: f64,
    },
    /// A lateral displacement of the linear model passed
    /// ±[`DIVERGENCE_LIMIT`].
    Diverged {
        /// The coordinate's variable, e.g. `wheelset[1].y`.
        variable: String,
        /// Its value, m.
        value: f64,
        /// Time.
        time: f64,
        /// Speed.
        speed: f64,
    },
    /// The nonlinear model's integration gave a non-finite state.
    NonFinite {
        /// Time the integrator reached.
        time: f64,
        /// Speed.
        speed: f64,
    },
    /// The nonlinear model's integrator failed otherwise (step size
    /// underflow, too many steps).
    Integration(IntegrationError),
    /// The nonlinear model left its validity at the end of the step.
    Invalid {
        /// Time.
        time: f64,
        /// The model's reason.
        reason: Validity,
    },
    /// A state component is not finite after an integration that
    /// succeeded.
    NonFiniteState {
        /// Its name: a coordinate's variable, its `_rate`, or an internal state.
        variable: String,
        /// Its value.
        value: f64,
        /// Time.
        time: f64,
        /// Speed.
        speed: f64,
    },
    /// An output is not finite at the end of the step.
    NonFiniteOutput {
        /// The output variable.
        variable: String,
        /// Its value.
        value: f64,
        /// Time.
        time: f64,
        /// Speed.
        speed: f64,
    },
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Termination::Unstable { time, speed } => {
                write!(f, "the state became non-finite at t = {time} s: the vehicle is unstable at V = {speed} m/s")
            }
            Termination::Diverged { variable, value, time, speed } => write!(
                f,
                "{variable} = {value:.4} m exceeds ±{DIVERGENCE_LIMIT} m at t = {time:.6} s: the vehicle diverged at V = {speed} m/s (unstable), outside the linear model's validity"
            ),
            Termination::NonFinite { time, speed } => write!(f, "the state became non-finite at t = {time} s (V = {speed} m/s)"),
            Termination::Integration(e) => write!(f, "integration failed: {e}"),
            Termination::Invalid { time, reason } => write!(f, "at t = {time:.6} s the model left its validity: {reason}"),
            Termination::NonFiniteState { variable, value, time, speed } => {
                write!(f, "the state became non-finite ({variable} = {value}) at t = {time:.6} s (V = {speed} m/s)")
            }
            Termination::NonFiniteOutput { variable, value, time, speed } => {
                write!(f, "the output {variable} became {value} at t = {time:.6} s (V = {speed} m/s)")
            }
        }
    }
}

/// One vehicle, ready to step.
#[derive(Debug, Clone)]
pub struct Simulation {
    desc: Description,
    vars: Vec<Variable>,
    param_names: Vec<String>,
    initial: SimState,
    state: SimState,
    asm: Assembly,
    model: LinearModel,
    /// The linear first-order system at one speed (rebuilt when V or the
    /// parameters change).
    lin: LinearStep,
    /// Where the inputs sit in the value table.
    idx: InputIndex,
    /// Distance of each wheelset behind the leading one, m.
    offsets: Vec<f64>,
    /// Their mean: where the linear model reads the track's curvature and cant.
    mean_offset: f64,
    solver: Dopri5,
    /// The nonlinear model's integrator for the stiff low-speed regime
    /// (chosen by the vehicle file's `[solver]`, by default below 4 m/s).
    stiff: Rosenbrock23,
    /// Work space of a step (no allocation while stepping).
    work: Work,
    outputs_dirty: bool,
    /// The accelerations are computed only when one is read.
    accel_dirty: bool,
    /// The nonlinear model's outputs (`nl_out`) and state derivative
    /// (`work.dx`, `work.wi`) were computed at the end of the step just
    /// taken, for `compute_outputs` to take instead of computing them again.
    evaluated: bool,
    /// The derivative at the end of the last nonlinear step.
    end: EndDerivative,
    /// Least-damped eigenvalue at `stability_speed` (re 1/s, frequency Hz),
    /// computed only when a stability output is read.
    least_damped: (f64, f64),
    stability_speed: f64,
    /// The nonlinear model when the vehicle file selects it.
    nonlinear: Option<Arc<NonlinearModel>>,
    /// The description the nonlinear model was built for (rebuilt only when it changes).
    nonlinear_for: Option<Description>,
    /// Folder that relative paths of the vehicle file (profiles) start from.
    base_dir: PathBuf,
    /// Per-wheelset outputs of the nonlinear model.
    nl_out: Vec<WheelsetOutput>,
    /// A track described by the user (the vehicle file's `[track]` or
    /// [`Simulation::set_track`]); its curvature, cant and alignment add to
    /// the `track.*` inputs.
    track: Option<Arc<Track>>,
}

/// Value-table positions of the inputs, looked up once.
#[derive(Debug, Clone)]
struct InputIndex {
    speed: usize,
    y0: usize,
    kappa: usize,
    cant: usize,
    mu: Option<usize>,
    torque: Vec<Option<usize>>,
    steer: Vec<Option<usize>>,
    /// The actuator inputs, in actuator order.
    actuators: Vec<usize>,
    margin: Option<usize>,
    frequency: Option<usize>,
}

impl InputIndex {
    fn new(vars: &[Variable], wheelsets: usize) -> InputIndex {
        let find = |role: Role| vars.iter().position(|v| v.role == role);
        let must = |role: Role| find(role).expect("every simulation has its track inputs and V");
        InputIndex {
            speed: must(Role::Speed),
            y0: must(Role::TrackAlignment),
            kappa: must(Role::TrackCurvature),
            cant: must(Role::TrackCant),
            mu: find(Role::Mu),
            torque: (0..wheelsets).map(|k| find(Role::Torque(k))).collect(),
            steer: (0..wheelsets).map(|k| find(Role::SteerTorque(k))).collect(),
            actuators: (0..).map_while(|j| find(Role::Actuator(j))).collect(),
            margin: find(Role::StabilityMargin),
            frequency: find(Role::StabilityFrequency),
        }
    }
}

/// Buffers a step writes into, sized once per vehicle.
#[derive(Debug, Clone, Default)]
struct Work {
    /// The state being integrated.
    x: Vec<f64>,
    /// A state derivative.
    dx: Vec<f64>,
    /// The constant part of the forcing over a step (rows n.. of the state).
    f: Vec<f64>,
    /// Alignment under each wheelset.
    y0: Vec<f64>,
    /// Where each wheelset's last alignment look-up ended in the history.
    cursor: Vec<usize>,
    /// Inputs of the nonlinear model per wheelset …
    wi: Vec<WheelsetInput>,
    /// … and their part that is constant over a step.
    base: Vec<WheelsetInput>,
    /// Actuator forces (held over a step).
    act: Vec<f64>,
    /// Absolute-tolerance scale per state (the nonlinear model's).
    abs_scale: Vec<f64>,
}

/// The nonlinear model's derivative at the end of the last step, with the
/// model, state and inputs it belongs to: the next step starts from it
/// instead of evaluating its start again when that start is the same state
/// with the same inputs, bit for bit (an internal track and inputs the host
/// left alone; the derivative is a function of these alone).
#[derive(Debug, Clone, Default)]
struct EndDerivative {
    model: Option<Arc<NonlinearModel>>,
    x: Vec<f64>,
    wi: Vec<WheelsetInput>,
    act: Vec<f64>,
    speed: f64,
    mu: f64,
    dx: Vec<f64>,
    /// Steps that started from it (a count for tests and benchmarks).
    reused: u64,
}

impl EndDerivative {
    fn store(&mut self, model: &Arc<NonlinearModel>, x: &[f64], input: &Inputs, dx: &[f64]) {
        self.model = Some(model.clone());
        (self.speed, self.mu) = (input.speed, input.mu);
        for (to, from) in [(&mut self.x, x), (&mut self.act, input.actuators), (&mut self.dx, dx)] {
            to.clear();
            to.extend_from_slice(from);
        }
        self.wi.clear();
        self.wi.extend_from_slice(input.wheelsets);
    }

    /// Whether it belongs to `model` at `x` with these speed, friction and
    /// actuator forces (the wheelset inputs are [`EndDerivative::derivative_for`]'s).
    fn matches_state(&self, model: &Arc<NonlinearModel>, x: &[f64], act: &[f64], speed: f64, mu: f64) -> bool {
        self.model.as_ref().is_some_and(|m| Arc::ptr_eq(m, model))
            && speed.to_bits() == self.speed.to_bits()
            && mu.to_bits() == self.mu.to_bits()
            && same_bits(x, &self.x)
            && same_bits(act, &self.act)
    }

    /// The stored derivative if, besides [`EndDerivative::matches_state`],
    /// the wheelset inputs are these.
    fn derivative_for(&self, wi: &[WheelsetInput]) -> Option<&[f64]> {
        let input = |w: &WheelsetInput| [w.y0, w.kappa, w.cant, w.torque, w.steer_torque];
        let same = wi.len() == self.wi.len() && wi.iter().zip(&self.wi).all(|(a, b)| same_bits(&input(a), &input(b)));
        same.then_some(&self.dx[..])
    }
}

/// Whether `a` and `b` hold the same numbers bit for bit.
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits())
}

impl Simulation {
    /// Builds the simulation of `desc` with its start values; relative paths
    /// in the file are taken from the current folder.
    pub fn new(desc: Description) -> Result<Simulation, SimError> {
        Self::new_in(desc, Path::new("."))
    }

    /// Builds the simulation of `desc`, whose relative paths (profiles, a
    /// measured alignment file) start from `base_dir` (the vehicle file's
    /// folder, or an FMU's resources). A `[track]` in `desc` is the track,
    /// as if given to [`Simulation::set_track`].
    pub fn new_in(desc: Description, base_dir: &Path) -> Result<Simulation, SimError> {
        // The one validation (counts and physical ranges besides the format).
        let asm = desc.assemble()?;
        let track = match &desc.track {
            Some(spec) => Some(Arc::new(Track::from_spec(spec, base_dir).map_err(|e| SimError::track(&e, spec))?)),
            None => None,
        };
        let vars = variables::variables(&desc, &asm);
        let param_names = asm.params.iter().map(|(n, _)| n.to_string()).collect();
        let model = LinearModel::new(&asm);
        let ns = model.n_states();
        let state = SimState {
            time: 0.0,
            distance: 0.0,
            x: vec![0.0; ns],
            values: vars.iter().map(|v| v.start.unwrap_or(0.0)).collect(),
            history: Vec::new(),
            tolerance: None,
            initialized: false,
            step_size: 0.0,
        };
        let idx = InputIndex::new(&vars, asm.wheelsets.len());
        let mut sim = Simulation {
            desc,
            vars,
            param_names,
            initial: state.clone(),
            state,
            lin: LinearStep::unbuilt(),
            idx,
            offsets: Vec::new(),
            mean_offset: 0.0,
            asm,
            model,
            solver: Dopri5::new(ns),
            stiff: Rosenbrock23::new(ns).per_call_jacobian(),
            work: Work::default(),
            outputs_dirty: true,
            accel_dirty: true,
            evaluated: false,
            end: EndDerivative::default(),
            least_damped: (f64::NAN, f64::NAN),
            stability_speed: f64::NAN,
            nonlinear: None,
            nonlinear_for: None,
            base_dir: base_dir.to_path_buf(),
            nl_out: Vec::new(),
            track,
        };
        sim.prepare()?;
        sim.initial = sim.state.clone();
        Ok(sim)
    }

    /// Runs the vehicle on `track`: the leading wheelset starts at s = 0,
    /// each wheelset (and, in the linear model, the vehicle's centre) sees
    /// the track at its own distance, added to the `track.*` inputs. It
    /// replaces the vehicle file's `[track]`, if any.
    pub fn set_track(&mut self, track: Track) {
        self.track = Some(Arc::new(track));
        self.outputs_dirty = true;
    }

    /// Distance travelled by the leading wheelset, m.
    pub fn distance(&self) -> f64 {
        self.state.distance
    }

    /// The variable table.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The value reference of the variable called `name`.
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.vars.iter().find(|v| v.name == name).map(|v| v.vr)
    }

    /// The variable with value reference `vr` and type `t`.
    pub fn variable(&self, vr: u32, t: VarType) -> Result<&Variable, SimError> {
        self.vars.get(vr as usize).filter(|v| v.var_type == t).ok_or(SimError::UnknownReference(vr))
    }

    /// The description with the current parameter values.
    pub fn description(&self) -> &Description {
        &self.desc
    }

    /// The assembled vehicle.
    pub fn assembly(&self) -> &Assembly {
        &self.asm
    }

    /// The nonlinear model, when the vehicle runs one.
    pub fn nonlinear_model(&self) -> Option<&NonlinearModel> {
        self.nonlinear.as_deref()
    }

    /// The linear model in use.
    pub fn model(&self) -> &LinearModel {
        &self.model
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Steps of the integrator (accepted and rejected, Dormand–Prince
    /// 5(4): six or seven right-hand sides each) since construction: the
    /// cost of a communication step in right-hand sides.
    pub fn integrator_steps(&self) -> u64 {
        self.solver.steps + self.stiff.steps
    }

    /// Whether [`Simulation::initialize`] has run.
    pub fn is_initialized(&self) -> bool {
        self.state.initialized
    }

    /// The value of a real variable. Outputs are computed when first read
    /// after a step or an input change; the accelerations and the stability
    /// outputs only when one of them is read.
    pub fn get_real(&mut self, vr: u32) -> Result<f64, SimError> {
        let role = self.variable(vr, VarType::Real)?.role;
        if self.outputs_dirty {
            self.compute_outputs();
        }
        match role {
            Role::Acceleration(_) if self.accel_dirty => self.compute_accelerations(),
            Role::StabilityMargin | Role::StabilityFrequency => self.update_stability()?,
            _ => {}
        }
        let value = self.state.values[vr as usize];
        if !value.is_finite() {
            let name = &self.vars[vr as usize].name;
            return Err(SimError::BadValue { name: name.clone(), message: format!("the output is {value} at t = {} s", self.state.time) });
        }
        Ok(value)
    }

    /// The value of a Boolean variable (an output computed like the real
    /// ones and held as 0 or 1).
    pub fn get_boolean(&mut self, vr: u32) -> Result<bool, SimError> {
        self.variable(vr, VarType::Boolean)?;
        if self.outputs_dirty {
            self.compute_outputs();
        }
        Ok(self.state.values[vr as usize] != 0.0)
    }

    /// The value of any variable as a number (a Boolean as 0 or 1): what a
    /// CSV column holds.
    pub fn value(&mut self, vr: u32) -> Result<f64, SimError> {
        match self.vars.get(vr as usize).map(|v| v.var_type) {
            Some(VarType::Boolean) => self.get_boolean(vr).map(f64::from),
            _ => self.get_real(vr),
        }
    }

    /// Sets a real variable. Fixed parameters can be set only before
    /// [`Simulation::initialize`]; outputs and calculated parameters never. An input must lie in its
    /// range ([`Variable::min`] … [`Variable::max`]: the speed V from
    /// [`crate::limits::MIN_SPEED`] to [`crate::limits::MAX_SPEED`]); when V changes while the nonlinear model
    /// runs, the wheelsets' spin Ω is kept (their spin deviations from
    /// V/r_ref change instead), so a speed that varies from step to step
    /// is followed through the creep forces.
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), SimError> {
        let var = self.variable(vr, VarType::Real)?;
        if var.causality == Causality::Output {
            return Err(SimError::NotSettable(var.name.clone(), "it is an output".into()));
        }
        if var.causality == Causality::CalculatedParameter {
            return Err(SimError::NotSettable(
                var.name.clone(),
                format!(
                    "it is a calculated parameter, {} = {}, which follows the parameters it names; set those instead",
                    var.name,
                    var.formula.as_deref().unwrap_or("?")
                ),
            ));
        }
        if var.variability == Variability::Fixed && self.state.initialized {
            return Err(SimError::NotSettable(var.name.clone(), "it is a fixed parameter and initialisation has ended".into()));
        }
        Self::check_value(var, value)?;
        let role = var.role;
        let old = self.state.values[vr as usize];
        self.state.values[vr as usize] = value;
        // Before initialisation the outputs show the start values.
        match (role, self.state.initialized) {
            (Role::StartValue(i), false) => self.state.x[i] = value,
            (Role::RateStart(i), false) => self.state.x[self.asm.coords.len() + i] = value,
            _ => {}
        }
        if let (Role::Speed, true, Some(nl)) = (role, self.state.initialized, &self.nonlinear) {
            for (k, w) in self.asm.wheelsets.iter().enumerate() {
                if !w.independent_wheels {
                    self.state.x[nl.spin_index(k)] -= (value - old) / nl.reference_radius(k);
                }
            }
        }
        self.outputs_dirty = true;
        Ok(())
    }

    /// Whether `value` may be given to `var`: finite, and for an input
    /// within its range ([`Variable::min`] … [`Variable::max`]). The error
    /// names the variable, the value and what is allowed.
    pub fn check_value(var: &Variable, value: f64) -> Result<(), SimError> {
        let bad = |m: String| SimError::BadValue { name: var.name.clone(), message: m };
        if var.role == Role::Speed && !(value.is_finite() && value > 0.0) {
            return Err(bad(format!(
                "{value} m/s is not allowed: the speed must be a finite number > 0 m/s (set direction = \"reverse\" in the vehicle file to run backwards)"
            )));
        }
        var.check_range(value).map_err(bad)
    }

    /// Sets the tolerance (None: the default of [`Tolerance::default`]) and start time.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) -> Result<(), SimError> {
        if let Some(t) = tolerance
            && !(t.is_finite() && t > 0.0)
        {
            return Err(SimError::BadValue { name: "tolerance".into(), message: format!("{t}: must be > 0") });
        }
        if !start_time.is_finite() {
            return Err(SimError::BadValue { name: "startTime".into(), message: "must be finite".into() });
        }
        self.state.tolerance = tolerance;
        self.state.time = start_time;
        Ok(())
    }

    /// Ends initialisation: builds the vehicle from the parameter values and
    /// sets the coordinates to their start values.
    pub fn initialize(&mut self) -> Result<(), SimError> {
        self.prepare()?;
        for (v, val) in self.vars.iter().zip(&self.state.values) {
            match v.role {
                Role::StartValue(i) => self.state.x[i] = *val,
                // The state is [q, q̇, …] in both models.
                Role::RateStart(i) => self.state.x[self.asm.coords.len() + i] = *val,
                _ => {}
            }
        }
        self.state.initialized = true;
        self.state.step_size = 0.0;
        self.solver.restart();
        self.stiff.restart();
        self.compute_outputs();
        Ok(())
    }

    /// Back to the state right after [`Simulation::new`].
    pub fn reset(&mut self) -> Result<(), SimError> {
        self.state = self.initial.clone();
        self.prepare()?;
        self.solver.restart();
        self.stiff.restart();
        Ok(())
    }

    /// Advances from `t` (which must be the current time) by `h` > 0.
    ///
    /// At a constant speed the linear model's step allocates nothing: its
    /// matrices and forcing gains are rebuilt only when V or a parameter
    /// changed. The outputs are computed when they are next read.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, SimError> {
        let v = self.speed();
        let s0 = self.state.distance;
        history::record(&mut self.state.history, s0, self.state.values[self.idx.y0]);
        self.prune_history();
        // The absolute part: 1e-3 of the relative one in m, rad and m/s (the
        // scale of a coordinate); the nonlinear model's spins scale it by V/r0
        // (`NonlinearModel::abs_tolerance_scales`).
        let tol = match self.state.tolerance {
            Some(r) => Tolerance { rel: r, abs: r * 1e-3 },
            None => Tolerance::default(),
        };
        match self.nonlinear.clone() {
            Some(nl) => self.step_nonlinear(&nl, t, h, v, tol),
            None => self.step_linear(t, h, v, tol),
        }
    }

    /// The linear model's step: ẋ = S·x + f with the alignment under each
    /// wheelset, then the divergence check.
    fn step_linear(&mut self, t: f64, h: f64, v: f64, tol: Tolerance) -> Result<StepOutcome, SimError> {
        let s0 = self.state.distance;
        if v != self.lin.speed {
            self.lin = LinearStep::new(&self.model, v);
        }
        let (kappa, cant) = self.linear_track(s0);
        let Simulation { lin, work, state, offsets, track, idx, solver, .. } = self;
        let values = &state.values;
        lin.forcing(kappa, cant, |k| idx.steer[k].map_or(0.0, |i| values[i]), |j| values[idx.actuators[j]], &mut work.f);
        let Work { x, f, y0, cursor, .. } = work;
        x.copy_from_slice(&state.x);
        let (history, track, f) = (&state.history, track.as_deref(), &*f);
        let mut rhs = |tt: f64, x: &[f64], dx: &mut [f64]| {
            let s = s0 + v * (tt - t);
            for (k, off) in offsets.iter().enumerate() {
                y0[k] = alignment_near(history, s - off, &mut cursor[k]) + track.map_or(0.0, |tr| tr.at(s - off).y0);
            }
            lin.rhs(f, y0, x, dx);
        };
        solver.set_step_size(state.step_size);
        match solver.integrate(&mut rhs, t, t + h, x, tol) {
            Ok(()) => {}
            Err(IntegrationError::NonFinite(time)) => return Ok(StepOutcome::Terminated(Termination::Unstable { time, speed: v })),
            Err(e) => return Err(e.into()),
        }
        let n = self.model.n;
        if let Some((i, &value)) = self.work.x[..n]
            .iter()
            .enumerate()
            .find(|(i, y)| self.asm.coords[*i].freedom == crate::vehicle::Freedom::Y && y.abs() > DIVERGENCE_LIMIT)
        {
            let variable = variables::coordinate_variable_name(&self.asm, i);
            return Ok(StepOutcome::Terminated(Termination::Diverged { variable, value, time: t + h, speed: v }));
        }
        Ok(self.complete_step(t, h, v))
    }

    /// Ends a step whose integration succeeded: a state or an output that is
    /// not finite ends the run (with the name of the first such variable and
    /// the time) and leaves the state at the step's start; otherwise the
    /// state is taken and the outputs are computed at once, so that no step
    /// completes with a NaN to read.
    fn complete_step(&mut self, t: f64, h: f64, v: f64) -> StepOutcome {
        if let Some(i) = self.work.x.iter().position(|x| !x.is_finite()) {
            self.evaluated = false;
            return StepOutcome::Terminated(Termination::NonFiniteState {
                variable: self.state_name(i),
                value: self.work.x[i],
                time: t + h,
                speed: v,
            });
        }
        let (time, distance) = (self.state.time, self.state.distance);
        self.finish_step(t, h, v);
        self.compute_outputs();
        let bad = self.vars.iter().zip(&self.state.values).find(|(var, x)| var.causality == Causality::Output && !x.is_finite());
        let Some((var, x)) = bad else {
            return StepOutcome::Completed;
        };
        let reason = Termination::NonFiniteOutput { variable: var.name.clone(), value: *x, time: t + h, speed: v };
        // Back to the step's start: the state before the step is in work.x.
        std::mem::swap(&mut self.state.x, &mut self.work.x);
        self.state.time = time;
        self.state.distance = distance;
        self.outputs_dirty = true;
        self.accel_dirty = true;
        StepOutcome::Terminated(reason)
    }

    /// A name for state component `i`: a coordinate, its rate, or an
    /// internal state (series spring, spin) by its index.
    fn state_name(&self, i: usize) -> String {
        let n = self.model.n;
        match i {
            i if i < n => variables::coordinate_variable_name(&self.asm, i),
            i if i < 2 * n => format!("{}_rate", variables::coordinate_variable_name(&self.asm, i - n)),
            i => format!("internal state {i}"),
        }
    }

    /// Takes the integrated state and moves time and distance on.
    ///
    /// A state that has decayed below 1e-250 (of m, rad, m/s …: physically
    /// nothing) is set to zero: a stable vehicle left at rest decays
    /// exponentially and would otherwise reach subnormal numbers after a few
    /// hundred seconds, on which the arithmetic of every step is about 40
    /// times slower (measured on the three-axle vehicle at 300 s).
    fn finish_step(&mut self, t: f64, h: f64, v: f64) {
        std::mem::swap(&mut self.state.x, &mut self.work.x);
        flush_tiny(&mut self.state.x);
        self.state.step_size =
            if self.nonlinear.is_some() && self.desc.solver.implicit_at(v) { self.stiff.step_size() } else { self.solver.step_size() };
        self.state.time = t + h;
        self.state.distance += v * h;
        self.outputs_dirty = true;
        self.accel_dirty = true;
    }

    /// The nonlinear model's step (the stiff integrator where the solver
    /// settings ask for it), then the validity check at the step's end.
    fn step_nonlinear(&mut self, nl: &Arc<NonlinearModel>, t: f64, h: f64, v: f64, tol: Tolerance) -> Result<StepOutcome, SimError> {
        let mu = self.input_at(self.idx.mu);
        let s0 = self.state.distance;
        self.fill_wheelset_inputs();
        let implicit = self.desc.solver.implicit_at(v);
        let Simulation { work, state, offsets, track, solver, stiff, end, .. } = self;
        let Work { x, wi, base, cursor, act, abs_scale, .. } = work;
        x.copy_from_slice(&state.x);
        nl.abs_tolerance_scales(v, abs_scale);
        wi.copy_from_slice(base);
        let (history, track) = (&state.history, track.as_deref());
        // The inputs with the leader at distance s.
        let inputs_at = |wi: &mut [WheelsetInput], cursor: &mut [usize], s: f64| {
            for (k, ((w, b), off)) in wi.iter_mut().zip(base.iter()).zip(offsets.iter()).enumerate() {
                w.y0 = alignment_near(history, s - off, &mut cursor[k]);
                if let Some(tr) = track {
                    let p = tr.at(s - off);
                    w.y0 += p.y0;
                    w.kappa = b.kappa + p.curvature;
                    w.cant = b.cant + p.cant;
                }
            }
        };
        // The start's inputs (the closure's at tt = t, where s = s0 exactly)
        // are computed only when the rest already matches.
        if !implicit && end.matches_state(nl, x, act, v, mu) {
            inputs_at(wi, cursor, s0);
            if let Some(dx) = end.derivative_for(wi) {
                solver.set_start_derivative(dx);
                end.reused += 1;
            }
        }
        let mut rhs = |tt: f64, x: &[f64], dx: &mut [f64]| {
            inputs_at(wi, cursor, s0 + v * (tt - t));
            nl.rhs(x, &Inputs { speed: v, mu, wheelsets: wi, actuators: act }, dx);
        };
        let result = if implicit {
            stiff.set_step_size(state.step_size);
            stiff.set_abs_scale(abs_scale);
            stiff.integrate(&mut rhs, t, t + h, x, tol)
        } else {
            solver.set_step_size(state.step_size);
            solver.set_abs_scale(abs_scale);
            solver.integrate(&mut rhs, t, t + h, x, tol)
        };
        match result {
            Ok(()) => {}
            Err(IntegrationError::NonFinite(time)) => return Ok(StepOutcome::Terminated(Termination::NonFinite { time, speed: v })),
            Err(e) => return Ok(StepOutcome::Terminated(Termination::Integration(e))),
        }
        // The end of the step as the outputs will see it (the distance as
        // `finish_step` moves it, the inputs as `compute_outputs` takes
        // them): one evaluation checks the state, gives the outputs and the
        // derivative the accelerations are read from.
        flush_tiny(&mut self.work.x);
        self.wheelset_inputs_at(s0 + v * h);
        let (work, out) = (&mut self.work, &mut self.nl_out);
        if let Err(reason) = nl.evaluate(&work.x, &Inputs { speed: v, mu, wheelsets: &work.wi, actuators: &work.act }, &mut work.dx, out) {
            return Ok(StepOutcome::Terminated(Termination::Invalid { time: t + h, reason }));
        }
        self.evaluated = true;
        let input = Inputs { speed: v, mu, wheelsets: &self.work.wi, actuators: &self.work.act };
        self.end.store(nl, &self.work.x, &input, &self.work.dx);
        Ok(self.complete_step(t, h, v))
    }

    /// A copy of everything that changes while running.
    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// Restores a state taken from this simulation (or one of the same vehicle).
    pub fn set_state(&mut self, state: &SimState) -> Result<(), SimError> {
        if state.x.len() != self.state.x.len() || state.values.len() != self.state.values.len() {
            return Err(StateError::Shape.into());
        }
        // A state from a blob is untrusted: finite, with every input in range.
        let finite = |x: f64| x.is_finite();
        if !(finite(state.time) && finite(state.distance) && state.history.iter().all(|p| finite(p.0) && finite(p.1))) {
            return Err(SimError::BadValue {
                name: "FMU state".into(),
                message: "its time, distance or alignment history is not finite".into(),
            });
        }
        if let Some(i) = state.x.iter().position(|x| !x.is_finite()) {
            return Err(SimError::BadValue { name: self.state_name(i), message: format!("{} in the FMU state is not finite", state.x[i]) });
        }
        for (var, &value) in self.vars.iter().zip(&state.values) {
            if var.causality != Causality::Output {
                var.check_range(value)
                    .map_err(|m| SimError::BadValue { name: var.name.clone(), message: format!("in the FMU state: {m}") })?;
            }
        }
        let old = std::mem::replace(&mut self.state, state.clone());
        if let Err(e) = self.prepare() {
            self.state = old;
            return Err(e);
        }
        self.solver.restart();
        self.stiff.restart();
        Ok(())
    }

    /// Applies the parameter values to the description and rebuilds the model.
    fn prepare(&mut self) -> Result<(), SimError> {
        // A model built again leaves nothing of the old one's to reuse.
        self.end = EndDerivative::default();
        let mut desc = self.desc.clone();
        for (v, val) in self.vars.iter().zip(&self.state.values) {
            // A calculated parameter's formula stands: its value follows its
            // sources (after a reset its stored value may be an older one).
            if let Role::VehicleParameter(k) = v.role
                && v.causality == Causality::Parameter
            {
                let name = &self.param_names[k];
                // Keep expressions that still evaluate to the value (so that the
                // resources written back stay readable); else write the number.
                if self.asm.params.get(name) != Some(*val) {
                    desc.set(name, *val)?;
                }
            }
        }
        let asm = desc.assemble()?;
        self.model = LinearModel::new(&asm);
        // Extreme (finite) parameters can overflow the matrices: refuse them here.
        let lin = LinearStep::new(&self.model, self.speed());
        if lin.overflows() {
            let extreme: Vec<String> = asm
                .params
                .iter()
                .filter(|(_, v)| v.abs() > 1e100 || (*v != 0.0 && v.abs() < 1e-100))
                .map(|(n, v)| format!("{n} = {v:e}"))
                .collect();
            return Err(SimError::BadValue {
                name: if extreme.is_empty() { "parameters".into() } else { extreme.join(", ") },
                message: "the parameters give non-finite or overflowing matrices (a mass near 0 or a stiffness near the floating-point limit); use physical values".into(),
            });
        }
        self.lin = lin;
        // Distance of each wheelset behind the leading one; in reverse the
        // vehicle runs towards −x and its last wheelset leads.
        let d = asm.direction;
        let lead = asm.wheelsets.iter().map(|w| d * w.x).fold(f64::NEG_INFINITY, f64::max);
        self.offsets = asm.wheelsets.iter().map(|w| lead - d * w.x).collect();
        self.mean_offset = self.offsets.iter().sum::<f64>() / self.offsets.len() as f64;
        // Parameters defined by expressions follow their sources.
        for (v, val) in self.vars.iter().zip(self.state.values.iter_mut()) {
            if let Role::VehicleParameter(k) = v.role {
                *val = asm.params.get(&self.param_names[k]).expect("same parameters");
            }
        }
        if variables::is_nonlinear(&desc) {
            if self.nonlinear_for.as_ref() != Some(&desc) {
                let spec = desc.contact.as_ref().expect("nonlinear implies [contact]");
                let m = NonlinearModel::new(&asm, spec, &self.base_dir).map_err(|e: NonlinearError| SimError::Nonlinear(e.to_string()))?;
                self.nonlinear = Some(Arc::new(m));
                self.nonlinear_for = Some(desc.clone());
            }
        } else {
            self.nonlinear = None;
            self.nonlinear_for = None;
        }
        let nw = asm.wheelsets.len();
        self.nl_out = vec![WheelsetOutput::default(); nw];
        self.asm = asm;
        self.desc = desc;
        let ns = self.n_states();
        if self.state.x.len() != ns {
            self.state.x.resize(ns, 0.0);
            self.solver = Dopri5::new(ns);
            self.stiff = Rosenbrock23::new(ns).per_call_jacobian();
        }
        self.work = Work {
            x: vec![0.0; ns],
            dx: vec![0.0; ns],
            f: vec![0.0; self.model.n_states() - self.model.n],
            y0: vec![0.0; nw],
            cursor: vec![0; nw],
            wi: vec![WheelsetInput::default(); nw],
            base: vec![WheelsetInput::default(); nw],
            act: vec![0.0; self.idx.actuators.len()],
            abs_scale: vec![1.0; ns],
        };
        self.stability_speed = f64::NAN;
        self.outputs_dirty = true;
        self.accel_dirty = true;
        Ok(())
    }

    /// The least-damped eigenvalue at the current speed, into the stability
    /// outputs (an eigenvalue problem: solved again only when V changed). An
    /// eigenvalue problem that fails is an error, never a NaN output.
    fn update_stability(&mut self) -> Result<(), SimError> {
        let v = self.speed();
        if v != self.stability_speed {
            let e = crate::dynamics::eigen::try_least_damped(&self.model, v)?;
            self.least_damped = (e.re, e.im.abs() / std::f64::consts::TAU);
            self.stability_speed = v;
        }
        if let Some(i) = self.idx.margin {
            self.state.values[i] = self.least_damped.0;
        }
        if let Some(i) = self.idx.frequency {
            self.state.values[i] = self.least_damped.1;
        }
        Ok(())
    }

    fn speed(&self) -> f64 {
        self.state.values[self.idx.speed]
    }

    /// Length of the state vector of the model in use.
    fn n_states(&self) -> usize {
        self.nonlinear.as_ref().map(|m| m.n_states()).unwrap_or_else(|| self.model.n_states())
    }

    /// The value of an input that may not exist for this vehicle (0 then).
    fn input_at(&self, i: Option<usize>) -> f64 {
        i.map_or(0.0, |i| self.state.values[i])
    }

    /// Curvature and cant for the linear model at leader distance `s`: the
    /// inputs plus the track under the vehicle's centre (mean offset).
    fn linear_track(&self, s: f64) -> (f64, f64) {
        let (mut kappa, mut cant) = (self.state.values[self.idx.kappa], self.state.values[self.idx.cant]);
        if let Some(tr) = &self.track {
            let p = tr.at(s - self.mean_offset);
            kappa += p.curvature;
            cant += p.cant;
        }
        (kappa, cant)
    }

    /// Track and torque inputs per wheelset, with the alignment left at 0,
    /// into `work.base`.
    fn fill_wheelset_inputs(&mut self) {
        let (kappa, cant) = (self.state.values[self.idx.kappa], self.state.values[self.idx.cant]);
        for (k, b) in self.work.base.iter_mut().enumerate() {
            *b = WheelsetInput {
                y0: 0.0,
                kappa,
                cant,
                torque: self.idx.torque[k].map_or(0.0, |i| self.state.values[i]),
                steer_torque: self.idx.steer[k].map_or(0.0, |i| self.state.values[i]),
            };
        }
        for (a, &i) in self.work.act.iter_mut().zip(&self.idx.actuators) {
            *a = self.state.values[i];
        }
    }

    /// Forgets alignment samples no wheelset can reach again (behind the
    /// last wheelset by more than 1 m).
    fn prune_history(&mut self) {
        let keep_from = self.state.distance - self.offsets.iter().copied().fold(0.0, f64::max) - 1.0;
        history::prune(&mut self.state.history, keep_from, &mut self.work.cursor);
    }

    /// Alignment under each wheelset at the current position (the current
    /// input under the leader, the remembered one under the others), into
    /// `work.y0`.
    fn current_alignments(&mut self) {
        let s = self.state.distance;
        let y0_now = self.state.values[self.idx.y0];
        for (k, off) in self.offsets.iter().enumerate() {
            let q = s - off;
            self.work.y0[k] = alignment_with_now(&self.state.history, (s, y0_now), q, &mut self.work.cursor[k])
                + self.track.as_ref().map_or(0.0, |tr| tr.at(q).y0);
        }
    }

    /// The nonlinear model's per-wheelset inputs at the current position,
    /// into `work.wi`, and the alignments into `work.y0` (as
    /// `current_alignments`).
    fn current_wheelset_inputs(&mut self) {
        self.wheelset_inputs_at(self.state.distance);
    }

    /// [`Simulation::current_wheelset_inputs`] with the leader at distance
    /// `s`: the track is read once per wheelset.
    fn wheelset_inputs_at(&mut self, s: f64) {
        self.fill_wheelset_inputs();
        let y0_now = self.state.values[self.idx.y0];
        for (k, (w, off)) in self.work.wi.iter_mut().zip(&self.offsets).enumerate() {
            let q = s - off;
            let p = self.track.as_ref().map(|tr| tr.at(q));
            self.work.y0[k] = alignment_with_now(&self.state.history, (s, y0_now), q, &mut self.work.cursor[k]) + p.map_or(0.0, |p| p.y0);
            *w = self.work.base[k];
            w.y0 = self.work.y0[k];
            if let Some(p) = p {
                w.kappa += p.curvature;
                w.cant += p.cant;
            }
        }
    }

    /// The lateral accelerations ÿ + V²κ − g·φ0 of every lateral coordinate
    /// at the current state and inputs (the state derivative of the model in
    /// use, plus the curve terms at the track under the coordinate).
    fn compute_accelerations(&mut self) {
        let v = self.speed();
        let mut curve = (0.0, 0.0);
        if let Some(nl) = self.nonlinear.clone() {
            self.current_wheelset_inputs();
            let mu = self.input_at(self.idx.mu);
            nl.rhs(&self.state.x, &Inputs { speed: v, mu, wheelsets: &self.work.wi, actuators: &self.work.act }, &mut self.work.dx);
        } else {
            if v != self.lin.speed {
                self.lin = LinearStep::new(&self.model, v);
            }
            let (kappa, cant) = self.linear_track(self.state.distance);
            curve = (kappa, cant);
            let values = &self.state.values;
            let idx = &self.idx;
            self.lin.forcing(kappa, cant, |k| idx.steer[k].map_or(0.0, |i| values[i]), |j| values[idx.actuators[j]], &mut self.work.f);
            self.current_alignments();
            self.lin.rhs(&self.work.f, &self.work.y0, &self.state.x, &mut self.work.dx);
        }
        self.write_accelerations(curve);
    }

    /// The acceleration outputs from the state derivative in `work.dx` and
    /// the inputs in `work.wi` (nonlinear model) or the linear model's
    /// curve terms `curve` (κ, φ0).
    fn write_accelerations(&mut self, curve: (f64, f64)) {
        let v = self.speed();
        let n = self.model.n;
        let nw = self.work.wi.len().max(1) as f64;
        let mean = |f: fn(&WheelsetInput) -> f64, wi: &[WheelsetInput]| wi.iter().map(f).sum::<f64>() / nw;
        for (var, val) in self.vars.iter().zip(self.state.values.iter_mut()) {
            if let Role::Acceleration(i) = var.role {
                // The curve terms where the model applies them: the linear
                // model at the vehicle's centre, the nonlinear one per
                // wheelset and at the wheelsets' mean for the bodies.
                let (kappa, cant) = match (&self.nonlinear, self.asm.coords[i].wheelset) {
                    (None, _) => curve,
                    (Some(_), Some(k)) => (self.work.wi[k].kappa, self.work.wi[k].cant),
                    (Some(_), None) => (mean(|w| w.kappa, &self.work.wi), mean(|w| w.cant, &self.work.wi)),
                };
                *val = self.work.dx[n + i] + v * v * kappa - GRAVITY * cant;
            }
        }
        self.accel_dirty = false;
    }

    fn compute_outputs(&mut self) {
        let n = self.model.n;
        let v = self.speed();
        let dir = self.model.direction;
        // Right after a nonlinear step its end was evaluated with these very
        // inputs (`step_nonlinear`): the wheelsets' outputs and the state
        // derivative are there already.
        let evaluated = std::mem::take(&mut self.evaluated);
        match self.nonlinear.clone() {
            Some(_) if evaluated => {}
            Some(nl) => {
                self.current_wheelset_inputs();
                let mu = self.input_at(self.idx.mu);
                nl.outputs(&self.state.x, &Inputs { speed: v, mu, wheelsets: &self.work.wi, actuators: &self.work.act }, &mut self.nl_out);
            }
            None => self.current_alignments(),
        }
        let (kappa, _) = self.linear_track(self.state.distance);
        let nonlinear = self.nonlinear.is_some();
        // The linearised geometry's flange is a spring: Nadal uses its flange angle.
        let flange_angle = self.nonlinear.as_ref().and_then(|nl| nl.nadal_flange_angle());
        let x = &self.state.x;
        let y0 = &self.work.y0;
        let mu = self.input_at(self.idx.mu);
        let speed = self.speed();
        for (var, val) in self.vars.iter().zip(self.state.values.iter_mut()) {
            match var.role {
                Role::Coordinate(i) => *val = x[i],
                Role::Rate(i) => *val = x[n + i],
                Role::CreepFx(k, right) | Role::CreepFy(k, right) if nonlinear => {
                    let o = &self.nl_out[k];
                    let w = if right { &o.right } else { &o.left };
                    *val = if matches!(var.role, Role::CreepFx(..)) { w.fx } else { w.fy };
                }
                Role::Wheel(k, right, q) => {
                    let o = &self.nl_out[k];
                    let w = if right { &o.right } else { &o.left };
                    *val = match q {
                        WheelQuantity::Normal => w.normal,
                        WheelQuantity::Q => w.q,
                        WheelQuantity::Y => w.y,
                        WheelQuantity::YQ => w.y_over_q(),
                        WheelQuantity::NadalMargin => w.nadal_margin(mu, flange_angle),
                        WheelQuantity::XiX => w.xi_x,
                        WheelQuantity::XiY => w.xi_y,
                        WheelQuantity::Spin => w.spin,
                        WheelQuantity::Mz => w.mz,
                        WheelQuantity::Utilisation => w.utilisation,
                        WheelQuantity::Delta => w.delta,
                        WheelQuantity::Power => w.power,
                        WheelQuantity::TGamma => w.t_gamma(speed),
                        WheelQuantity::FlangeQ => w.flange_load,
                        WheelQuantity::Flange => f64::from(u8::from(w.flange)),
                    };
                }
                Role::SumY(k) => *val = self.nl_out[k].sum_y,
                Role::PrudhommeMargin(k) => {
                    *val = prudhomme_limit(self.asm.wheelsets[k].axle_load) - self.nl_out[k].sum_y.abs();
                }
                Role::Omega(k) => *val = self.nl_out[k].omega,
                Role::CreepFx(k, right) | Role::CreepFy(k, right) => {
                    let w = &self.asm.wheelsets[k];
                    let motion = WheelsetMotion {
                        y: x[w.iy] - y0[k],
                        psi: x[w.iy + 1],
                        y_rate: x[n + w.iy],
                        psi_rate: x[n + w.iy + 1],
                        curvature: kappa,
                    };
                    let c = linear_wheel_creep(w, dir, v, &motion, if right { Side::Right } else { Side::Left });
                    *val = if matches!(var.role, Role::CreepFx(..)) { c.fx } else { c.fy };
                }
                _ => {}
            }
        }
        self.outputs_dirty = false;
        self.accel_dirty = true;
        if evaluated && self.nonlinear.is_some() {
            self.write_accelerations((0.0, 0.0));
            self.accel_dirty = false;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The derivative at a step's end starts the next step when nothing
    /// changed in between. The three-axle vehicle over a curve entry of its
    /// own track (inputs that move with the distance only): every step but
    /// the first starts from it, and every state is bit for bit that of the
    /// same run made to evaluate each start; an alignment input the host
    /// changes at every step makes each step evaluate its start again.
    #[test]
    fn a_step_starts_from_the_last_ones_end_derivative_when_nothing_changed() {
        use crate::track::{Track, TransitionShape};
        let desc = crate::vehicle::load(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/vehicles/three-axle-nonlinear.toml")).unwrap();
        let start = || {
            let mut s = Simulation::new(desc.clone()).unwrap();
            s.set_track(Track::curve_entry(8.0, 20.0, 400.0, 0.05, TransitionShape::Cubic).unwrap());
            s.set_real(s.vr("wheelset[1].y_start").unwrap(), 2e-3).unwrap();
            s.set_real(s.vr("V").unwrap(), 40.0).unwrap();
            s.initialize().unwrap();
            s
        };
        let (mut a, mut b) = (start(), start());
        let h = 1e-3;
        let steps = 500;
        for k in 0..steps {
            b.end.model = None;
            for s in [&mut a, &mut b] {
                assert_eq!(s.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed, "step {k}");
            }
            let bits = |s: &Simulation| s.state.x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a), bits(&b), "step {k}");
        }
        // The leading wheelsets entered the transition: the inputs changed
        // along the run.
        assert!(a.work.wi[0].kappa > 0.0 && a.work.wi[1].kappa > 0.0, "{:?}", a.work.wi);
        assert_eq!((a.end.reused, b.end.reused), (steps as u64 - 1, 0));
        let mut c = start();
        let y0 = c.vr("track.y0").unwrap();
        for k in 0..50 {
            c.set_real(y0, 1e-5 * (k + 1) as f64).unwrap();
            assert_eq!(c.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
        }
        assert_eq!(c.end.reused, 0);
    }

    /// A step whose outputs are not finite never completes. No valid input
    /// gets there (the nonlinear model's validity check refuses a NaN μ
    /// before), so the end of a step is driven by hand: a successful
    /// integration that left the state where it was, with the friction input
    /// made NaN behind `set_real`'s back (as a corrupted state could). The
    /// state is finite but the adhesion utilisation |F|/(μN) is NaN: the step
    /// must end the run, name the output and leave time and state at the
    /// step's start.
    #[test]
    fn a_non_finite_output_ends_the_run() {
        let mut desc = crate::vehicle::load("wickens-three-axle").unwrap();
        desc.contact = Some(crate::vehicle::ContactSpec::coned("shen-hedrick-elkins"));
        let mut sim = Simulation::new(desc).unwrap();
        sim.set_real(sim.vr("wheelset[1].y_start").unwrap(), 0.002).unwrap();
        sim.initialize().unwrap();
        assert_eq!(sim.do_step(0.0, 1e-3).unwrap(), StepOutcome::Completed);
        let before = sim.state.x.clone();
        // The same end of a step with finite inputs completes.
        sim.work.x.copy_from_slice(&before);
        assert_eq!(sim.complete_step(1e-3, 1e-3, sim.speed()), StepOutcome::Completed);
        assert_eq!(sim.time(), 2e-3);
        let mu = sim.idx.mu.unwrap();
        sim.state.values[mu] = f64::NAN;
        sim.work.x.copy_from_slice(&before);
        match sim.complete_step(2e-3, 1e-3, sim.speed()) {
            StepOutcome::Terminated(Termination::NonFiniteOutput { variable, value, time, .. }) => {
                assert!(
                    variable.starts_with("wheelset[1].left.") && value.is_nan() && time == 2e-3 + 1e-3,
                    "{variable} = {value} at {time}"
                );
            }
            StepOutcome::Terminated(other) => panic!("a NaN output reported as: {other}"),
            StepOutcome::Completed => panic!("a step with NaN outputs completed"),
        }
        assert_eq!(sim.time(), 2e-3);
        assert_eq!(sim.state.x, before);
        // A non-finite state ends it too, naming the coordinate.
        sim.state.values[mu] = 0.3;
        sim.work.x.copy_from_slice(&before);
        sim.work.x[0] = f64::INFINITY;
        match sim.complete_step(2e-3, 1e-3, sim.speed()) {
            StepOutcome::Terminated(Termination::NonFiniteState { variable, value, .. }) => {
                assert!(variable == "wheelset[1].y" && value == f64::INFINITY, "{variable} = {value}")
            }
            StepOutcome::Terminated(other) => panic!("an infinite state reported as: {other}"),
            StepOutcome::Completed => panic!("a step with an infinite state completed"),
        }
        assert_eq!(sim.state.x, before);
    }
}
