//! Nonlinear steady curving: the equilibrium of a [`NonlinearModel`] on a
//! curve of constant curvature κ and cant φ0 at speed V and friction μ —
//! real contact functions (profiles or the coned geometry with its flange
//! spring), two-point and flange contact, saturating creep and, with
//! `load_height`, the weight transfer.
//!
//! # Equations
//! The state of the nonlinear model is `x = [q, q̇, u, s]` (coordinates,
//! their rates, the series branches' internal coordinates, the wheelsets'
//! spin deviations; see [`crate::dynamics::nonlinear`]). Coordinates are
//! measured from the local track centreline and tangent, so on a curve of
//! constant curvature the steady state has `q̇ = 0`, and the equilibrium is
//! the root of the right-hand side with zero rates: the unknowns are
//! `z = [q, u, s]` and the equations
//!
//! * `A·q̈ = 0`: the generalised forces on every coordinate balance (N on a
//!   lateral displacement, N·m on a roll or yaw angle; A is the inertia
//!   matrix, so `A·q̈` is exactly the sum of the forces the model computes);
//! * `c·u̇ = 0`: every series spring–damper branch carries no force (N or N·m);
//! * `Iy·ṡ = 0`: the creep torque about each axle balances (N·m). A
//!   wheelset with independently rotating wheels has no spin equation and
//!   its spin deviation stays 0.
//!
//! Every residual is an unbalanced force or moment, so the convergence test
//! is in physical units: the largest `|residual|` must fall below
//! [`Options::force_tol`] (1 mN or 1 mN·m by default).
//!
//! # Method
//! 1. **Start** from the linear answer of the same vehicle
//!    ([`curving::steady_curving`]: q, and the series branches relaxed,
//!    `u = a·q + a_κ·κ`), spin deviations 0. A linear start outside the
//!    model's validity (beyond the contact table, e.g. in a tight curve
//!    where the linear wheelsets run past the flange) is halved towards the
//!    track centre until it is valid.
//! 2. **Newton's method** on the residual with a central finite-difference
//!    Jacobian, each Newton step limited so that no wheelset moves more than
//!    [`Options::max_step`] laterally, followed by a backtracking line
//!    search on ½‖r‖² (Armijo, halving the step up to 10 times) that also
//!    rejects trial states outside [`NonlinearModel::validity`].
//! 3. **Continuation** when Newton fails from the start. Profiles put the
//!    linear answer (from the conicity at 3 mm) near or past the contact
//!    jump to the flange, where the lateral force falls again as the
//!    contact climbs the flange, and Newton then slides down that slope
//!    towards the end of the contact table. Instead the curve is reached
//!    from straight track: curvature and cant scaled by θ from 0 to 1 in
//!    steps of 0.25 (doubled after a success up to 0.5, halved after a
//!    failure down to [`Options::min_continuation_step`]), each step solved
//!    by Newton from the previous answers extrapolated linearly, so the
//!    answer is the equilibrium the vehicle reaches by entering the curve
//!    quasi-statically.
//! 4. **Time-integration fallback** when both fail (flange contact and the
//!    contact table make the functions kinked, and where a wheelset sits on
//!    one of the profiles' contact jumps the load moves between two points
//!    within a few µm): from the start state the equations of motion are
//!    integrated with constant curve inputs (Dormand–Prince 5(4), or the
//!    L-stable Rosenbrock 2(3) method where the vehicle's `[solver]` asks for
//!    it, by default below 4 m/s, as the simulation chooses) in steps of
//!    [`Options::chunk`]. Newton is tried from the integrated state (its
//!    rates set to 0) every [`Options::newton_every`] of simulated time and
//!    whenever the rates |q̇|, |u̇| have fallen below
//!    [`Options::settle_rate`] (then ten times smaller for the next
//!    attempt); a settled state whose residual meets the tolerance is
//!    accepted as it is.
//! 5. The answer is refused ([`CurvingError`]) when nothing converges
//!    within [`Options::max_settle_time`], or when the model leaves its
//!    validity on the way or at the equilibrium (wheel lift with
//!    `load_height`, a wheelset beyond the contact table: flange climbing).
//!    [`SteadyCurving::method`] says which path converged and
//!    [`SteadyCurving::residual`] the final residual.
//!
//! Newton and the continuation find an equilibrium whether or not it is
//! stable; the time integration finds the one the vehicle settles to.
//! Where both converge they agree to the tolerance (tests/curving_nonlinear.rs).
//!
//! # Outputs
//! Per wheelset y and ψ, the axle's lateral force on the track ΣY and its
//! Prud'homme margin; per wheel Q, Y, Y/Q, Nadal's margin, Tγ and the
//! flange flag, computed by the same functions as the FMU's outputs
//! ([`WheelOutput::y_over_q`], [`WheelOutput::nadal_margin`] with
//! [`NonlinearModel::nadal_flange_angle`], [`WheelOutput::t_gamma`]).
//!
//! ```
//! use railfmu::dynamics::curving_nonlinear::{self, Curve, Options};
//! use railfmu::dynamics::nonlinear::NonlinearModel;
//! use railfmu::vehicle::{self, Assembly, ContactSpec};
//! let asm = Assembly::new(&vehicle::load("wickens-two-axle").unwrap()).unwrap();
//! let model = NonlinearModel::new(&asm, &ContactSpec::coned("shen-hedrick-elkins"), std::path::Path::new(".")).unwrap();
//! let curve = Curve { curvature: 1.0 / 1500.0, cant: 0.05, speed: 30.0, mu: 0.3 };
//! let c = curving_nonlinear::steady_curving(&model, &asm, &curve, &Options::default()).unwrap();
//! assert!(c.residual <= 1e-3);
//! // The axles' lateral forces on the track carry the unbalanced centripetal force.
//! let sum_y: f64 = c.wheelsets.iter().map(|w| w.sum_y).sum();
//! let mass = 18000.0 + 2.0 * 1250.0;
//! assert!((sum_y + mass * c.cant_deficiency).abs() < 1e-3 * mass * c.cant_deficiency.abs());
//! ```

use nalgebra::{Complex, DMatrix, DVector};

use super::curving;
use super::eigen;
use super::integrate::{Dopri5, IntegrationError, Tolerance};
use super::linear::{GRAVITY, LinearModel};
use super::nonlinear::{Inputs, NonlinearModel, Validity, WheelOutput, WheelsetInput, WheelsetOutput};
use super::stiff::Rosenbrock23;
use crate::contact::derailment::prudhomme_limit;
use crate::vehicle::{Assembly, SolverSpec};

/// The running condition of a steady curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curve {
    /// Curvature κ, 1/m (positive: curving left, towards +y).
    pub curvature: f64,
    /// Cant φ0, rad (positive raises the right rail).
    pub cant: f64,
    /// Forward speed V, m/s (> 0).
    pub speed: f64,
    /// Coefficient of friction μ.
    pub mu: f64,
}

impl Curve {
    /// The lateral acceleration the cant does not balance, V²κ − g·φ0, m/s².
    pub fn cant_deficiency(&self) -> f64 {
        self.speed * self.speed * self.curvature - GRAVITY * self.cant
    }
}

/// How the equilibrium is sought (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Largest unbalanced force or moment accepted at the equilibrium, N or N·m.
    pub force_tol: f64,
    /// Newton iterations per attempt.
    pub max_iterations: usize,
    /// Largest lateral move of a wheelset in one Newton step, m.
    pub max_step: f64,
    /// Try Newton from the start state (path 1).
    pub newton: bool,
    /// Try the continuation from straight track (path 2).
    pub continuation: bool,
    /// Smallest continuation step in θ before the continuation gives up.
    pub min_continuation_step: f64,
    /// Rates |q̇| (m/s, rad/s) and |u̇| below which the integrated motion
    /// counts as settled.
    pub settle_rate: f64,
    /// Simulated time between Newton attempts of the integration fallback
    /// while it has not settled, s.
    pub newton_every: f64,
    /// Longest time integration, s (0: no fallback).
    pub max_settle_time: f64,
    /// Interval between the settling checks of the integration, s.
    pub chunk: f64,
    /// Integrator choice (the vehicle's `[solver]`).
    pub solver: SolverSpec,
    /// Integrator tolerance.
    pub tolerance: Tolerance,
}

impl Default for Options {
    /// 1 mN (mN·m) residual, 50 iterations, 2 mm steps, every path;
    /// continuation steps down to 1/256; settling below 10 µm/s checked
    /// every 0.05 s, Newton every 0.5 s, for at most 120 s with the default
    /// solver choice at rel 1e-8, abs 1e-11.
    fn default() -> Self {
        Options {
            force_tol: 1e-3,
            max_iterations: 50,
            max_step: 2e-3,
            newton: true,
            continuation: true,
            min_continuation_step: 1.0 / 256.0,
            settle_rate: 1e-5,
            newton_every: 0.5,
            max_settle_time: 120.0,
            chunk: 0.05,
            solver: SolverSpec::default(),
            tolerance: Tolerance { rel: 1e-8, abs: 1e-11 },
        }
    }
}

/// Which path found the equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Newton's method from the linear answer (or the given start).
    Newton,
    /// Newton along the path from straight track to the curve.
    Continuation,
    /// The time-integration fallback, then Newton from the integrated
    /// state (or the settled state itself when it met the tolerance).
    Integration,
}

impl Method {
    /// `newton`, `continuation` or `integration`.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::Newton => "newton",
            Method::Continuation => "continuation",
            Method::Integration => "integration",
        }
    }
}

/// Steady quantities of one wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelSteady {
    /// Everything the model computes for the contact (Q is `contact.q`, Y
    /// is `contact.y`, positive towards the rail's field side; N, creepages,
    /// creep forces, contact angle …).
    pub contact: WheelOutput,
    /// Vertical wheel load Q, N.
    pub q: f64,
    /// Lateral force of the wheel on the rail Y, N (positive outwards from
    /// the track centre on this rail).
    pub y: f64,
    /// Y/Q.
    pub y_over_q: f64,
    /// Nadal's margin (limit − Y/Q; positive: safe).
    pub nadal_margin: f64,
    /// Wear number Tγ, N (creep energy per metre rolled).
    pub t_gamma: f64,
    /// True in flange contact.
    pub flange: bool,
}

/// Steady quantities of one wheelset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetSteady {
    /// Lateral displacement from the track centreline, m.
    pub y: f64,
    /// Yaw from the local radial direction, rad (angle of attack −ψ).
    pub psi: f64,
    /// Absolute spin Ω, rad/s.
    pub omega: f64,
    /// Left wheel (+y).
    pub left: WheelSteady,
    /// Right wheel.
    pub right: WheelSteady,
    /// Lateral force of the axle on the track in +y (Prud'homme's ΣY), N.
    pub sum_y: f64,
    /// Prud'homme's limit 10 kN + W/3 minus |ΣY|, N (negative: beyond it).
    pub prudhomme_margin: f64,
}

/// The nonlinear steady-curving equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyCurving {
    /// The curve it was solved for.
    pub curve: Curve,
    /// V²κ − g·φ0, m/s².
    pub cant_deficiency: f64,
    /// Which path converged.
    pub method: Method,
    /// Newton iterations of the attempt that converged (the last step of a
    /// continuation; 0 when the settled state met the tolerance by itself).
    pub newton_iterations: usize,
    /// Steps of the continuation (0 on the other paths).
    pub continuation_steps: usize,
    /// Simulated time of the integration fallback, s (0 for Newton alone).
    pub settle_time: f64,
    /// Largest unbalanced force or moment at the answer, N or N·m.
    pub residual: f64,
    /// The least-damped eigenvalue of the equations of motion linearised at
    /// the equilibrium (finite differences of the right-hand side over q,
    /// q̇, u and the spin deviations): real part, 1/s (NaN if the eigenvalue
    /// iteration failed) …
    pub stability_margin: f64,
    /// … and its frequency, Hz.
    pub stability_frequency: f64,
    /// The model's state `[q, q̇ = 0, u, s]` at the equilibrium.
    pub state: Vec<f64>,
    /// Per wheelset, in the assembly's order.
    pub wheelsets: Vec<WheelsetSteady>,
}

/// Where in the solution the model left its validity ([`CurvingError::Invalid`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stage {
    /// At the start (the linear estimate, reduced towards zero).
    Start,
    /// In the time integration, at this time, s.
    Integration(f64),
    /// At the equilibrium found.
    Equilibrium,
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stage::Start => write!(f, "at the start"),
            Stage::Integration(t) => write!(f, "at t = {t:.2} s of the time integration"),
            Stage::Equilibrium => write!(f, "at the equilibrium"),
        }
    }
}

/// Why no equilibrium was returned.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CurvingError {
    /// An input is outside what the model accepts.
    #[error("{name} = {value}: must be {allowed}")]
    BadInput {
        /// `curvature`, `cant`, `speed`, `mu` or `start`.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// The model is outside its validity at the start, on the way or at the equilibrium.
    #[error("the nonlinear model left its validity {during}: {reason}")]
    Invalid {
        /// Where: at the start, in the time integration, at the equilibrium.
        during: Stage,
        /// The model's reason (wheel lift, beyond the contact table …).
        reason: Validity,
    },
    /// Neither Newton nor the time integration converged.
    #[error(
        "no steady state: Newton failed ({newton}) and the time integration did not converge within {time} s (largest unbalanced force {residual:.3e} N or N·m, tolerance {tolerance:e})"
    )]
    NotConverged {
        /// Why Newton's last attempt failed.
        newton: String,
        /// Simulated time, s.
        time: f64,
        /// Largest unbalanced force at the last state, N or N·m.
        residual: f64,
        /// The tolerance, N or N·m.
        tolerance: f64,
    },
    /// The integrator failed.
    #[error("time integration failed: {0}")]
    Integration(#[from] IntegrationError),
}

/// The steady-curving equilibrium of `model` (built from `asm`) on
/// `curve`, started from the linear answer of the same vehicle.
pub fn steady_curving(model: &NonlinearModel, asm: &Assembly, curve: &Curve, opts: &Options) -> Result<SteadyCurving, CurvingError> {
    check_curve(curve)?;
    let start = linear_start(model, asm, curve);
    steady_curving_from(model, asm, curve, opts, &start)
}

/// The linear steady-curving answer as a state of `model`: q from
/// [`curving::steady_curving`] (zeros if its stiffness is singular), zero
/// rates, the series branches relaxed, zero spin deviations. A state beyond
/// the model's validity is halved towards zero (up to 10 times).
pub fn linear_start(model: &NonlinearModel, asm: &Assembly, curve: &Curve) -> Vec<f64> {
    let lin = LinearModel::new(asm);
    let q: Vec<f64> = match curving::steady_curving(asm, &lin, curve.curvature, curve.cant, curve.speed) {
        Some(c) if c.q.iter().all(|v| v.is_finite()) => c.q,
        _ => vec![0.0; lin.n],
    };
    let ws = wheelset_inputs(asm, curve);
    let inputs = Inputs { speed: curve.speed, mu: curve.mu, wheelsets: &ws, actuators: &[] };
    let mut factor = 1.0;
    let mut x = relaxed_state(model, &lin, &q, curve.curvature, factor);
    for _ in 0..10 {
        if model.validity(&x, &inputs).is_ok() {
            break;
        }
        factor *= 0.5;
        x = relaxed_state(model, &lin, &q, curve.curvature, factor);
    }
    x
}

/// The equilibrium of `model` on `curve` started from the state `start`
/// (`[q, q̇, u, s]`; its rates are ignored), e.g. the answer of a nearby
/// curve in a sweep.
pub fn steady_curving_from(
    model: &NonlinearModel,
    asm: &Assembly,
    curve: &Curve,
    opts: &Options,
    start: &[f64],
) -> Result<SteadyCurving, CurvingError> {
    check_curve(curve)?;
    if start.len() != model.n_states() {
        return Err(CurvingError::BadInput { name: "start", value: start.len() as f64, allowed: "a state of the model's length" });
    }
    let lin = LinearModel::new(asm);
    let problem = Problem::new(model, asm, &lin, curve);
    let z0 = problem.unknowns_of(start);
    if let Err(reason) = model.validity(&problem.state_of(&z0), &problem.inputs()) {
        return Err(CurvingError::Invalid { during: Stage::Start, reason });
    }
    let mut failures = Vec::new();
    if opts.newton {
        let mut z = z0.clone();
        match problem.newton(&mut z, opts) {
            Ok(iterations) => return problem.finish(z, Method::Newton, Effort { newton_iterations: iterations, ..Effort::default() }),
            Err(why) => failures.push(format!("from the start: {why}")),
        }
    }
    if opts.continuation {
        match problem.continuation(opts) {
            Ok((z, effort)) => return problem.finish(z, Method::Continuation, effort),
            Err(why) => failures.push(format!("continuation: {why}")),
        }
    }
    problem.integrate(z0, opts, failures)
}

/// The steady quantities of `model` at the state `x` on `curve`.
pub fn steady_outputs(model: &NonlinearModel, asm: &Assembly, curve: &Curve, x: &[f64]) -> Vec<WheelsetSteady> {
    let ws = wheelset_inputs(asm, curve);
    let inputs = Inputs { speed: curve.speed, mu: curve.mu, wheelsets: &ws, actuators: &[] };
    let mut out = vec![WheelsetOutput::default(); asm.wheelsets.len()];
    model.outputs(x, &inputs, &mut out);
    let wheel = |w: &WheelOutput| WheelSteady {
        contact: *w,
        q: w.q,
        y: w.y,
        y_over_q: w.y_over_q(),
        nadal_margin: w.nadal_margin(curve.mu, model.nadal_flange_angle()),
        t_gamma: w.t_gamma(curve.speed),
        flange: w.flange,
    };
    asm.wheelsets
        .iter()
        .zip(&out)
        .map(|(w, o)| WheelsetSteady {
            y: x[w.iy],
            psi: x[w.iy + 1],
            omega: o.omega,
            left: wheel(&o.left),
            right: wheel(&o.right),
            sum_y: o.sum_y,
            prudhomme_margin: prudhomme_limit(w.axle_load) - o.sum_y.abs(),
        })
        .collect()
}

fn check_curve(c: &Curve) -> Result<(), CurvingError> {
    let bad = |name, value, allowed| Err(CurvingError::BadInput { name, value, allowed });
    if !c.curvature.is_finite() {
        return bad("curvature", c.curvature, "a finite curvature in 1/m");
    }
    if !(c.cant.is_finite() && c.cant.abs() < 0.3) {
        return bad("cant", c.cant, "an angle in rad with |cant| < 0.3");
    }
    if !(c.speed.is_finite() && c.speed > 0.0) {
        return bad("speed", c.speed, "a speed > 0 m/s");
    }
    if !(c.mu.is_finite() && c.mu >= 0.0) {
        return bad("mu", c.mu, "a friction coefficient >= 0");
    }
    Ok(())
}

/// The same curve under every wheelset.
fn wheelset_inputs(asm: &Assembly, curve: &Curve) -> Vec<WheelsetInput> {
    vec![WheelsetInput { kappa: curve.curvature, cant: curve.cant, ..WheelsetInput::default() }; asm.wheelsets.len()]
}

/// `[factor·q, 0, u, 0]` with every series branch relaxed (u = a·q + a_κ·κ).
fn relaxed_state(model: &NonlinearModel, lin: &LinearModel, q: &[f64], kappa: f64, factor: f64) -> Vec<f64> {
    let n = lin.n;
    let mut x = vec![0.0; model.n_states()];
    for (xi, qi) in x.iter_mut().zip(q) {
        *xi = factor * qi;
    }
    for (j, b) in lin.series.iter().enumerate() {
        x[2 * n + j] = b.row.iter().zip(&x[..n]).map(|(a, qq)| a * qq).sum::<f64>() + b.curvature * kappa;
    }
    x
}

/// The residual equations of one steady curve.
#[derive(Clone)]
struct Problem<'a> {
    model: &'a NonlinearModel,
    asm: &'a Assembly,
    curve: Curve,
    wheelsets: Vec<WheelsetInput>,
    n: usize,
    /// Inertia matrix A: `A·q̈` are the unbalanced generalised forces.
    mass: DMatrix<f64>,
    /// Damping of each series branch (`c·u̇` is its force).
    branch_damping: Vec<f64>,
    /// State index of each unknown.
    unknowns: Vec<usize>,
    /// Which unknowns are wheelset lateral displacements (step limit).
    lateral: Vec<bool>,
}

impl<'a> Problem<'a> {
    fn new(model: &'a NonlinearModel, asm: &'a Assembly, lin: &LinearModel, curve: &Curve) -> Problem<'a> {
        let n = lin.n;
        let nb = lin.series.len();
        let mut unknowns: Vec<usize> = (0..n).chain(2 * n..2 * n + nb).collect();
        unknowns.extend((0..asm.wheelsets.len()).filter(|&k| !asm.wheelsets[k].independent_wheels).map(|k| model.spin_index(k)));
        let lateral = unknowns.iter().map(|&i| asm.wheelsets.iter().any(|w| w.iy == i)).collect();
        Problem {
            model,
            asm,
            curve: *curve,
            wheelsets: wheelset_inputs(asm, curve),
            n,
            mass: lin.mass.clone(),
            branch_damping: lin.series.iter().map(|b| b.damping).collect(),
            unknowns,
            lateral,
        }
    }

    /// The same vehicle on another curve.
    fn on(&self, curve: &Curve) -> Problem<'a> {
        Problem { curve: *curve, wheelsets: wheelset_inputs(self.asm, curve), ..self.clone() }
    }

    fn inputs(&self) -> Inputs<'_> {
        Inputs { speed: self.curve.speed, mu: self.curve.mu, wheelsets: &self.wheelsets, actuators: &[] }
    }

    fn unknowns_of(&self, x: &[f64]) -> Vec<f64> {
        self.unknowns.iter().map(|&i| x[i]).collect()
    }

    /// The state with the unknowns `z` and zero rates.
    fn state_of(&self, z: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; self.model.n_states()];
        for (&i, v) in self.unknowns.iter().zip(z) {
            x[i] = *v;
        }
        x
    }

    /// The unbalanced forces and moments (N, N·m) of the equations at the
    /// state `x`, one per unknown.
    fn residual_at(&self, x: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut dx = vec![0.0; x.len()];
        self.model.rhs(x, &self.inputs(), &mut dx);
        let forces = &self.mass * DVector::from_column_slice(&dx[n..2 * n]);
        let mut r: Vec<f64> = forces.iter().copied().collect();
        r.extend(self.branch_damping.iter().enumerate().map(|(j, c)| c * dx[2 * n + j]));
        let spin = self.asm.wheelsets.iter().enumerate().filter(|(_, w)| !w.independent_wheels);
        r.extend(spin.map(|(k, w)| w.spin_inertia * dx[self.model.spin_index(k)]));
        r
    }

    /// The residual at the unknowns `z`, None where the model is invalid.
    fn residual(&self, z: &[f64]) -> Option<Vec<f64>> {
        let x = self.state_of(z);
        self.model.validity(&x, &self.inputs()).ok()?;
        Some(self.residual_at(&x))
    }

    /// Central-difference Jacobian of the residual at `z` (steps of 10⁻⁶ of
    /// each unknown, at least 1 nm, 1 nrad or 1 nrad/s).
    fn jacobian(&self, z: &[f64]) -> DMatrix<f64> {
        let m = z.len();
        let mut j = DMatrix::zeros(m, m);
        let mut zp = z.to_vec();
        for c in 0..m {
            let h = 1e-6 * z[c].abs().max(1e-3);
            zp[c] = z[c] + h;
            let fp = self.residual_at(&self.state_of(&zp));
            zp[c] = z[c] - h;
            let fm = self.residual_at(&self.state_of(&zp));
            zp[c] = z[c];
            for r in 0..m {
                j[(r, c)] = (fp[r] - fm[r]) / (2.0 * h);
            }
        }
        j
    }

    /// Damped Newton from `z` (updated to the answer): Ok(iterations) when
    /// the largest residual meets the tolerance, else why not.
    fn newton(&self, z: &mut Vec<f64>, opts: &Options) -> Result<usize, String> {
        let mut r = self.residual(z).ok_or("the start is outside the model's validity")?;
        for it in 0..=opts.max_iterations {
            let worst = max_abs(&r);
            if !worst.is_finite() {
                return Err("non-finite residual".into());
            }
            if worst <= opts.force_tol {
                return Ok(it);
            }
            if it == opts.max_iterations {
                break;
            }
            let dz = self
                .jacobian(z)
                .lu()
                .solve(&-DVector::from_column_slice(&r))
                .ok_or_else(|| format!("singular Jacobian at iteration {}", it + 1))?;
            // Limit the wheelsets' lateral move, then backtrack.
            let largest = dz.iter().zip(&self.lateral).filter(|(_, l)| **l).map(|(d, _)| d.abs()).fold(0.0, f64::max);
            let mut t = if largest > opts.max_step { opts.max_step / largest } else { 1.0 };
            let m0 = merit(&r);
            let mut accepted = false;
            for _ in 0..=10 {
                let trial: Vec<f64> = z.iter().zip(dz.iter()).map(|(a, d)| a + t * d).collect();
                if let Some(rt) = self.residual(&trial)
                    && merit(&rt) <= (1.0 - 2e-4 * t) * m0
                {
                    *z = trial;
                    r = rt;
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            if !accepted {
                return Err(format!("no descent along the Newton step at iteration {} (largest residual {worst:.3e})", it + 1));
            }
        }
        Err(format!("{} iterations without convergence (largest residual {:.3e})", opts.max_iterations, max_abs(&r)))
    }

    /// Newton along the path from straight track (θ = 0) to this curve
    /// (θ = 1), the curvature and cant scaled by θ: each step starts from
    /// the previous answer extrapolated linearly, and a failed step is
    /// halved (module docs, step 3).
    fn continuation(&self, opts: &Options) -> Result<(Vec<f64>, Effort), String> {
        let scaled = |theta: f64| Curve { curvature: theta * self.curve.curvature, cant: theta * self.curve.cant, ..self.curve };
        let mut z = vec![0.0; self.unknowns.len()];
        let newton_iterations = self.on(&scaled(0.0)).newton(&mut z, opts).map_err(|e| format!("on straight track: {e}"))?;
        let mut effort = Effort { newton_iterations, ..Effort::default() };
        let (mut theta, mut step) = (0.0f64, 0.25f64);
        let mut previous: Option<(f64, Vec<f64>)> = None;
        while theta < 1.0 {
            let next = (theta + step).min(1.0);
            let mut trial = match &previous {
                Some((t_prev, z_prev)) => {
                    let k = (next - theta) / (theta - t_prev);
                    z.iter().zip(z_prev).map(|(a, b)| a + k * (a - b)).collect()
                }
                None => z.clone(),
            };
            match self.on(&scaled(next)).newton(&mut trial, opts) {
                Ok(iterations) => {
                    previous = Some((theta, std::mem::replace(&mut z, trial)));
                    theta = next;
                    effort.newton_iterations = iterations;
                    effort.continuation_steps += 1;
                    step = (2.0 * step).min(0.5);
                }
                Err(e) => {
                    step *= 0.5;
                    if step < opts.min_continuation_step {
                        return Err(format!("stopped at θ = {theta:.4} of the curve: {e}"));
                    }
                }
            }
        }
        Ok((z, effort))
    }

    /// The time-integration fallback from the unknowns `z`, with Newton
    /// every [`Options::newton_every`] and after each settling (module docs,
    /// step 4).
    fn integrate(&self, z: Vec<f64>, opts: &Options, mut failures: Vec<String>) -> Result<SteadyCurving, CurvingError> {
        let n = self.n;
        let ns = self.model.n_states();
        let mut x = self.state_of(&z);
        let inputs = self.inputs();
        let mut solver = Solver::new(ns, opts.solver.implicit_at(self.curve.speed));
        let mut scale = vec![1.0; ns];
        self.model.abs_tolerance_scales(self.curve.speed, &mut scale);
        solver.set_abs_scale(&scale);
        let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| self.model.rhs(x, &inputs, dx);
        let mut dx = vec![0.0; ns];
        let mut threshold = opts.settle_rate;
        let (mut t, mut last_newton) = (0.0, 0.0);
        let chunk = opts.chunk.max(1e-4);
        let mut newton_failure = String::from("not tried");
        while t < opts.max_settle_time {
            let t1 = (t + chunk).min(opts.max_settle_time);
            solver.integrate(&mut rhs, t, t1, &mut x, opts.tolerance)?;
            t = t1;
            if let Err(reason) = self.model.validity(&x, &inputs) {
                return Err(CurvingError::Invalid { during: Stage::Integration(t), reason });
            }
            self.model.rhs(&x, &inputs, &mut dx);
            let rates = max_abs(&x[n..2 * n]).max(max_abs(&dx[2 * n..2 * n + self.branch_damping.len()]));
            let settled = rates <= threshold;
            if !settled && t - last_newton < opts.newton_every {
                continue;
            }
            last_newton = t;
            let mut zs = self.unknowns_of(&x);
            let residual = max_abs(&self.residual_at(&self.state_of(&zs)));
            match self.newton(&mut zs, opts) {
                Ok(iterations) => {
                    return self.finish(
                        zs,
                        Method::Integration,
                        Effort { newton_iterations: iterations, settle_time: t, ..Effort::default() },
                    );
                }
                Err(why) => newton_failure = why,
            }
            if settled && residual <= opts.force_tol {
                return self.finish(self.unknowns_of(&x), Method::Integration, Effort { settle_time: t, ..Effort::default() });
            }
            if settled {
                threshold = (threshold * 0.1).max(1e-14);
            }
        }
        let residual = max_abs(&self.residual_at(&self.state_of(&self.unknowns_of(&x))));
        failures.push(format!("after the time integration: {newton_failure}"));
        Err(CurvingError::NotConverged { newton: failures.join("; "), time: t, residual, tolerance: opts.force_tol })
    }

    /// The least-damped eigenvalue of the right-hand side's Jacobian at the
    /// state `x` over every state but the frozen spin of independently
    /// rotating wheels (central differences, steps as in [`Problem::jacobian`]).
    fn least_damped(&self, x: &[f64]) -> Complex<f64> {
        let n = self.n;
        let states: Vec<usize> = (0..2 * n).chain(self.unknowns.iter().copied().filter(|&i| i >= 2 * n)).collect();
        let m = states.len();
        let inputs = self.inputs();
        let mut j = DMatrix::zeros(m, m);
        let (mut fp, mut fm) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        let mut xp = x.to_vec();
        for (c, &i) in states.iter().enumerate() {
            let h = 1e-6 * x[i].abs().max(1e-3);
            xp[i] = x[i] + h;
            self.model.rhs(&xp, &inputs, &mut fp);
            xp[i] = x[i] - h;
            self.model.rhs(&xp, &inputs, &mut fm);
            xp[i] = x[i];
            for (r, &k) in states.iter().enumerate() {
                j[(r, c)] = (fp[k] - fm[k]) / (2.0 * h);
            }
        }
        eigen::matrix_eigenvalues(&j).into_iter().fold(Complex::new(f64::NEG_INFINITY, 0.0), |a, b| {
            if b.re.is_nan() || a.re.is_nan() {
                Complex::new(f64::NAN, f64::NAN)
            } else if b.re > a.re {
                b
            } else {
                a
            }
        })
    }

    /// The answer at the unknowns `z`, checked against the model's validity.
    fn finish(&self, z: Vec<f64>, method: Method, effort: Effort) -> Result<SteadyCurving, CurvingError> {
        let x = self.state_of(&z);
        if let Err(reason) = self.model.validity(&x, &self.inputs()) {
            return Err(CurvingError::Invalid { during: Stage::Equilibrium, reason });
        }
        let residual = max_abs(&self.residual_at(&x));
        let least = self.least_damped(&x);
        Ok(SteadyCurving {
            curve: self.curve,
            cant_deficiency: self.curve.cant_deficiency(),
            method,
            newton_iterations: effort.newton_iterations,
            continuation_steps: effort.continuation_steps,
            settle_time: effort.settle_time,
            residual,
            stability_margin: least.re,
            stability_frequency: least.im.abs() / (2.0 * std::f64::consts::PI),
            wheelsets: steady_outputs(self.model, self.asm, &self.curve, &x),
            state: x,
        })
    }
}

/// What a path took.
#[derive(Debug, Clone, Copy, Default)]
struct Effort {
    newton_iterations: usize,
    continuation_steps: usize,
    settle_time: f64,
}

/// The integrator the vehicle's `[solver]` picks at the curve's speed.
enum Solver {
    Explicit(Box<Dopri5>),
    Implicit(Box<Rosenbrock23>),
}

impl Solver {
    fn new(n: usize, implicit: bool) -> Solver {
        if implicit { Solver::Implicit(Box::new(Rosenbrock23::new(n))) } else { Solver::Explicit(Box::new(Dopri5::new(n))) }
    }

    fn set_abs_scale(&mut self, scale: &[f64]) {
        match self {
            Solver::Explicit(s) => s.set_abs_scale(scale),
            Solver::Implicit(s) => s.set_abs_scale(scale),
        }
    }

    fn integrate<F>(&mut self, f: &mut F, t0: f64, t1: f64, x: &mut [f64], tol: Tolerance) -> Result<(), IntegrationError>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        match self {
            Solver::Explicit(s) => s.integrate(f, t0, t1, x, tol),
            Solver::Implicit(s) => s.integrate(f, t0, t1, x, tol),
        }
    }
}

fn merit(r: &[f64]) -> f64 {
    0.5 * r.iter().map(|v| v * v).sum::<f64>()
}

/// The largest magnitude, NaN if any entry is NaN.
fn max_abs(v: &[f64]) -> f64 {
    let mut m = 0.0f64;
    for x in v {
        if x.is_nan() {
            return f64::NAN;
        }
        m = m.max(x.abs());
    }
    m
}
