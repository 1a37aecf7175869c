//! Hunting limit cycles and the nonlinear critical speed (THEORY §6–7,
//! Wickens §4.6–4.8, §7.5): the stable limit-cycle branch of the
//! [`NonlinearModel`] followed down in speed by natural-parameter
//! continuation in the time domain.
//!
//! # Method
//! 1. At the highest speed the motion starts from rest with the observed
//!    coordinate (normally the leading wheelset's lateral displacement)
//!    displaced by [`Options::amplitude0`]. Above a subcritical Hopf
//!    bifurcation this must exceed the unstable limit cycle; a flange-scale
//!    value (a few mm) does.
//! 2. At each speed the equations are integrated with [`Dopri5`] and the
//!    observed coordinate is sampled every [`Settle::sample_step`]. Each
//!    period runs from one upward zero crossing to the next (linear
//!    interpolation of the crossing instants); its amplitude is half the
//!    peak-to-peak excursion within it (extrema refined by a parabola
//!    through three samples). The cycle has *settled* when each of the
//!    last [`Settle::periods`] periods' amplitudes differs by less than
//!    [`Settle::rel_change`] from the one m periods before, for some
//!    m ≤ [`Settle::max_multiplicity`] (m = 1: a simple limit cycle; m > 1:
//!    a period-m orbit), after at least [`Settle::min_time`]; it has *decayed* when an amplitude falls below
//!    [`Settle::decay_fraction`] of the amplitude this speed started from
//!    (or below [`Settle::floor`]). After [`Settle::max_time`] without
//!    either, the last period's amplitude is kept and the point is marked
//!    as not converged (it counts as surviving).
//! 3. The speed is lowered by [`Options::step`], starting from the state
//!    reached at the previous speed, so that the run stays on the stable
//!    branch, until the oscillation decays or [`Options::v_low`] is reached.
//! 4. Between the lowest surviving and the first decaying speed, bisection
//!    (each trial started from the state of the lowest surviving speed)
//!    narrows the bracket to [`Options::resolution`]. The bracket's lower
//!    end is then re-run from the state at its upper end until its decay
//!    has been judged from that state (a survivor moves the bracket down
//!    one resolution step): near the fold the cycle's basin shrinks and a
//!    state from farther up the branch may fall out of it where an adjacent
//!    one does not. The nonlinear critical speed is the bracket's midpoint.
//!
//! 5. Cross-check (optional): [`ramp`] lowers the speed slowly and
//!    continuously from a point on the branch and reports where the cycle
//!    collapses; the collapse lags below the critical speed and approaches
//!    it as the ramp gets slower.
//!
//! On tangent track a symmetric vehicle's cycle is centred on zero, which
//! the zero-crossing count relies on; a cycle that never crosses zero is
//! reported with frequency 0 and never settles.
//!
//! The analysis touches no file and prints nothing; progress goes through a
//! callback.
//!
//! ```no_run
//! use railfmu::dynamics::hunting::{self, Options};
//! use railfmu::dynamics::nonlinear::NonlinearModel;
//! use railfmu::vehicle::{self, Assembly};
//! # fn f() -> Result<(), Box<dyn std::error::Error>> {
//! let mut d = vehicle::load("examples/vehicles/three-axle-nonlinear.toml")?;
//! d.set("h1", 3.0)?;
//! let asm = Assembly::new(&d)?;
//! let model = NonlinearModel::new(&asm, d.contact.as_ref().unwrap(), std::path::Path::new("examples/vehicles"))?;
//! let opts = Options::new(120.0, 180.0, asm.wheelsets[0].iy);
//! let r = hunting::continuation(&model, &opts, &mut |_| {})?;
//! println!("nonlinear critical speed {:?} m/s", r.nonlinear_critical_speed);
//! # Ok(()) }
//! ```

use super::integrate::{Dopri5, IntegrationError, Tolerance};
use super::nonlinear::{Inputs, NonlinearModel, WheelsetInput};

/// How a run at one speed is judged (see the module docs, step 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settle {
    /// Sampling interval of the observed coordinate, s.
    pub sample_step: f64,
    /// Shortest run before a cycle may count as settled, s.
    pub min_time: f64,
    /// Longest run at one speed, s.
    pub max_time: f64,
    /// Consecutive periods whose amplitudes must agree.
    pub periods: usize,
    /// Largest relative change of amplitude between those periods.
    pub rel_change: f64,
    /// Longest repetition, in periods, accepted as settled: a motion whose
    /// period amplitudes repeat every m ≤ this many periods (a period-m
    /// orbit, e.g. after period doubling) counts as a limit cycle.
    pub max_multiplicity: usize,
    /// Decayed below this fraction of the starting amplitude.
    pub decay_fraction: f64,
    /// Decayed below this amplitude in any case, in the observed coordinate's unit (m).
    pub floor: f64,
}

impl Default for Settle {
    /// 1 ms samples, 2–30 s runs, 4 periods within 0.2 % (repetitions of up
    /// to 8 periods), decay below 5 % of the starting amplitude or 1 µm.
    fn default() -> Self {
        Settle {
            sample_step: 1e-3,
            min_time: 2.0,
            max_time: 30.0,
            periods: 4,
            rel_change: 2e-3,
            max_multiplicity: 8,
            decay_fraction: 0.05,
            floor: 1e-6,
        }
    }
}

/// What the continuation does.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Lowest speed of the branch, m/s.
    pub v_low: f64,
    /// Highest speed, where the run starts, m/s.
    pub v_high: f64,
    /// Speed step of the continuation, m/s.
    pub step: f64,
    /// State index of the observed coordinate (e.g. `asm.wheelsets[0].iy`).
    pub observed: usize,
    /// Initial displacement of the observed coordinate at `v_high` (m).
    pub amplitude0: f64,
    /// Coefficient of friction.
    pub mu: f64,
    /// Width of the final bracket of the nonlinear critical speed, m/s.
    pub resolution: f64,
    /// Settling criteria.
    pub settle: Settle,
    /// Integrator tolerance.
    pub tolerance: Tolerance,
}

impl Options {
    /// Defaults between `v_low` and `v_high` observing state `observed`:
    /// 2 m/s steps, 6 mm initial displacement, μ = 0.3, 0.25 m/s
    /// resolution, [`Settle::default`], rel 1e-7 / abs 1e-10.
    pub fn new(v_low: f64, v_high: f64, observed: usize) -> Options {
        Options {
            v_low,
            v_high,
            step: 2.0,
            observed,
            amplitude0: 6e-3,
            mu: 0.3,
            resolution: 0.25,
            settle: Settle::default(),
            tolerance: Tolerance { rel: 1e-7, abs: 1e-10 },
        }
    }
}

/// Why the analysis could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HuntingError {
    /// An option is out of range.
    #[error("{name} = {value}: {allowed}")]
    BadOption {
        /// The option.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// The integrator failed.
    #[error("at {speed} m/s: integration failed: {source}")]
    Integration {
        /// Speed of the failing run, m/s.
        speed: f64,
        /// The integrator's reason.
        source: IntegrationError,
    },
    /// The model left its validity (e.g. beyond the contact table).
    #[error("at {speed} m/s, t = {time:.3} s: {reason}")]
    Invalid {
        /// Speed, m/s.
        speed: f64,
        /// Time into the run at that speed, s.
        time: f64,
        /// The model's reason.
        reason: String,
    },
}

/// How a run at one speed ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// The amplitude settled: a limit cycle.
    Settled,
    /// Still oscillating at the time limit (counted as surviving).
    Unsettled,
    /// The oscillation died out.
    Decayed,
}

/// The result of a run at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Cycle {
    /// Speed, m/s.
    pub speed: f64,
    /// Amplitude of the observed coordinate, m: the largest half
    /// peak-to-peak excursion of the last `max(periods, multiplicity)`
    /// periods (a simple cycle's agree; a period-m orbit or an unsettled,
    /// modulated motion gets its envelope); for a decayed run the last
    /// amplitude seen.
    pub amplitude: f64,
    /// Mean frequency of the observed coordinate's oscillation (zero
    /// crossings) over the last `max(periods, multiplicity)` periods (fewer
    /// if not available), Hz; 0 if none.
    pub frequency_hz: f64,
    /// How the run ended.
    pub outcome: Outcome,
    /// For a settled run, the periods per repetition m (1: simple limit
    /// cycle); 0 otherwise.
    pub multiplicity: usize,
    /// Time integrated at this speed, s.
    pub time: f64,
    /// Every completed period of the run: (amplitude m, duration s).
    pub periods: Vec<(f64, f64)>,
    /// The state at the end of the run (a point on the branch if it survived).
    pub state: Vec<f64>,
}

impl Cycle {
    /// True unless the oscillation decayed.
    pub fn survives(&self) -> bool {
        self.outcome != Outcome::Decayed
    }
}

/// The branch and the critical speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    /// The continuation's speeds, highest first (surviving ones, then the
    /// first decayed one if any).
    pub points: Vec<Cycle>,
    /// The bisection's runs, in the order made.
    pub refinement: Vec<Cycle>,
    /// Midpoint of the final bracket, m/s; None if the oscillation survived
    /// down to `v_low` or did not survive at `v_high`.
    pub nonlinear_critical_speed: Option<f64>,
    /// (lowest surviving, highest decayed) speed, m/s.
    pub bracket: Option<(f64, f64)>,
}

/// What the progress callback is told.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Progress<'a> {
    /// A continuation speed is done.
    Point(&'a Cycle),
    /// A bisection trial is done; the bracket after it.
    Refine(&'a Cycle, (f64, f64)),
}

/// The initial state of the continuation: at rest, observed coordinate
/// displaced by `amplitude0`.
pub fn initial_state(model: &NonlinearModel, observed: usize, amplitude0: f64) -> Vec<f64> {
    let mut x = vec![0.0; model.n_states()];
    if observed < x.len() {
        x[observed] = amplitude0;
    }
    x
}

/// Integrates `model` at `speed` from `x` (updated in place) and judges the
/// oscillation of `x[observed]` by `settle`; `a_start` is the amplitude the
/// run is compared with for decay (e.g. the previous speed's amplitude).
#[allow(clippy::too_many_arguments)]
pub fn settle(
    model: &NonlinearModel,
    speed: f64,
    mu: f64,
    observed: usize,
    x: &mut [f64],
    a_start: f64,
    settle: &Settle,
    tol: Tolerance,
) -> Result<Cycle, HuntingError> {
    let ws = vec![WheelsetInput::default(); model_wheelsets(model)];
    let inp = Inputs { speed, mu, wheelsets: &ws, actuators: &[] };
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| model.rhs(x, &inp, dx);
    let mut solver = Dopri5::new(model.n_states());
    let h = settle.sample_step;
    let steps = (settle.max_time / h).ceil() as usize;
    let decay_at = (settle.decay_fraction * a_start).max(settle.floor);
    let mut tracker = Periods::new(x[observed]);
    // Completed periods: (amplitude, period).
    let mut periods: Vec<(f64, f64)> = Vec::new();
    let mut outcome = Outcome::Unsettled;
    let mut multiplicity = 0;
    let mut t = 0.0;
    for k in 0..steps {
        let t0 = k as f64 * h;
        t = t0 + h;
        solver.integrate(&mut rhs, t0, t, x, tol).map_err(|source| HuntingError::Integration { speed, source })?;
        if k % 50 == 49 {
            model.validity(x, &inp).map_err(|reason| HuntingError::Invalid { speed, time: t, reason })?;
        }
        let y = x[observed];
        if let Some((a, duration)) = tracker.sample(t0, h, y) {
            periods.push((a, duration));
            if a < decay_at {
                outcome = Outcome::Decayed;
                break;
            }
            let n = settle.periods.max(1);
            if t >= settle.min_time
                && let Some(m) = (1..=settle.max_multiplicity.max(1)).find(|&m| {
                    periods.len() >= n + m
                        && (periods.len() - n..periods.len())
                            .all(|i| (periods[i].0 - periods[i - m].0).abs() <= settle.rel_change * periods[i].0)
                })
            {
                outcome = Outcome::Settled;
                multiplicity = m;
                break;
            }
        }
        // A motion that no longer crosses zero: decayed once small.
        if t - tracker.last_up.unwrap_or(0.0) > 2.0 && y.abs() < decay_at && tracker.y_prev2.abs() < decay_at {
            outcome = Outcome::Decayed;
            break;
        }
    }
    let n = settle.periods.max(2).max(multiplicity).min(periods.len());
    let frequency_hz = if n > 0 {
        let tail = &periods[periods.len() - n..];
        n as f64 / tail.iter().map(|p| p.1).sum::<f64>()
    } else {
        0.0
    };
    let amplitude = match periods.last() {
        Some(p) if outcome == Outcome::Decayed => p.0,
        Some(_) => periods[periods.len() - n..].iter().map(|p| p.0).fold(0.0, f64::max),
        None => x[observed].abs(),
    };
    if outcome == Outcome::Unsettled && amplitude < decay_at {
        outcome = Outcome::Decayed;
    }
    Ok(Cycle { speed, amplitude, frequency_hz, outcome, multiplicity, time: t, periods, state: x.to_vec() })
}

/// Splits a sampled signal into periods between upward zero crossings.
struct Periods {
    /// The two samples before the newest (the newest is `y_prev2` after a call).
    y_prev2: f64,
    y_prev: f64,
    hi: f64,
    lo: f64,
    /// Instant of the last upward zero crossing.
    last_up: Option<f64>,
}

impl Periods {
    fn new(y0: f64) -> Periods {
        Periods { y_prev2: f64::NAN, y_prev: y0, hi: f64::NEG_INFINITY, lo: f64::INFINITY, last_up: None }
    }

    /// Takes the sample `y` at `t0 + h`; returns (amplitude, duration) when
    /// it completes a period. Extrema are refined by a parabola through the
    /// last three samples, crossing instants by linear interpolation.
    fn sample(&mut self, t0: f64, h: f64, y: f64) -> Option<(f64, f64)> {
        let (a, b) = (self.y_prev2, self.y_prev);
        if a.is_finite() && ((b >= a && b >= y) || (b <= a && b <= y)) {
            let den = a - 2.0 * b + y;
            let ext = if den != 0.0 { b - 0.125 * (y - a) * (y - a) / den } else { b };
            self.hi = self.hi.max(ext);
            self.lo = self.lo.min(ext);
        }
        let mut done = None;
        if b < 0.0 && y >= 0.0 {
            let tc = t0 + h * (-b) / (y - b);
            if let Some(tp) = self.last_up
                && self.hi.is_finite()
                && self.lo.is_finite()
            {
                done = Some((0.5 * (self.hi - self.lo), tc - tp));
            }
            self.last_up = Some(tc);
            self.hi = f64::NEG_INFINITY;
            self.lo = f64::INFINITY;
        }
        self.y_prev2 = b;
        self.y_prev = y;
        done
    }
}

fn model_wheelsets(model: &NonlinearModel) -> usize {
    // The spin states, one per wheelset, close the state vector.
    model.n_states() - model.spin_index(0)
}

fn check(name: &'static str, value: f64, ok: bool, allowed: &'static str) -> Result<(), HuntingError> {
    if ok && value.is_finite() { Ok(()) } else { Err(HuntingError::BadOption { name, value, allowed }) }
}

/// Follows the limit cycle from `opts.v_high` down to `opts.v_low` and
/// bisects the nonlinear critical speed (module docs, steps 1–4).
pub fn continuation(model: &NonlinearModel, opts: &Options, progress: &mut dyn FnMut(Progress)) -> Result<Branch, HuntingError> {
    check("v_low", opts.v_low, opts.v_low > 0.0, "a speed > 0 m/s")?;
    check("v_high", opts.v_high, opts.v_high > opts.v_low, "a speed above v_low")?;
    check("step", opts.step, opts.step > 0.0, "a speed step > 0 m/s")?;
    check("amplitude0", opts.amplitude0, opts.amplitude0 != 0.0, "a displacement other than 0")?;
    check("resolution", opts.resolution, opts.resolution > 0.0, "a speed interval > 0 m/s")?;
    check("mu", opts.mu, opts.mu >= 0.0, "a friction coefficient >= 0")?;
    let s = &opts.settle;
    check("sample_step", s.sample_step, s.sample_step > 0.0, "a time step > 0 s")?;
    check("max_time", s.max_time, s.max_time >= s.sample_step * 10.0, "at least 10 sample steps (s)")?;
    check("observed", opts.observed as f64, opts.observed < model.n_states(), "a state index of the model")?;

    let mut x = initial_state(model, opts.observed, opts.amplitude0);
    let mut a_prev = opts.amplitude0.abs();
    let mut points: Vec<Cycle> = Vec::new();
    let mut k = 0usize;
    loop {
        let v = (opts.v_high - k as f64 * opts.step).max(opts.v_low);
        let c = settle(model, v, opts.mu, opts.observed, &mut x, a_prev, s, opts.tolerance)?;
        progress(Progress::Point(&c));
        let survived = c.survives();
        if survived {
            a_prev = c.amplitude;
        }
        points.push(c);
        if !survived || v <= opts.v_low {
            break;
        }
        k += 1;
    }
    let mut branch = Branch { points, refinement: Vec::new(), nonlinear_critical_speed: None, bracket: None };
    let n = branch.points.len();
    if n < 2 || branch.points[n - 1].survives() {
        return Ok(branch);
    }
    let alive = &branch.points[n - 2];
    let (mut v_hi, mut v_lo) = (alive.speed, branch.points[n - 1].speed);
    let (mut x_hi, mut a_hi) = (alive.state.clone(), alive.amplitude);
    // The speed whose end state the decay at v_lo was judged from.
    let mut lo_from = v_hi;
    // Bisection while the bracket is wide, then (once it is narrow) a
    // re-check of v_lo from the state at v_hi whenever that state is not
    // the one v_lo was judged from: near the fold the basin of the cycle
    // shrinks, and a state from farther up may fall out of it where an
    // adjacent one does not. A surviving re-check moves the bracket down by
    // one resolution step.
    for _ in 0..10_000 {
        let narrow = v_hi - v_lo <= opts.resolution;
        if narrow && lo_from == v_hi {
            break;
        }
        let v = if narrow { v_lo } else { 0.5 * (v_hi + v_lo) };
        let mut xt = x_hi.clone();
        let c = settle(model, v, opts.mu, opts.observed, &mut xt, a_hi, s, opts.tolerance)?;
        if c.survives() {
            v_hi = v;
            x_hi = c.state.clone();
            a_hi = c.amplitude;
            if narrow {
                v_lo = v - opts.resolution;
                lo_from = f64::NAN;
            }
        } else {
            v_lo = v;
            lo_from = v_hi;
        }
        progress(Progress::Refine(&c, (v_hi, v_lo)));
        branch.refinement.push(c);
    }
    branch.bracket = Some((v_hi, v_lo));
    branch.nonlinear_critical_speed = Some(0.5 * (v_hi + v_lo));
    Ok(branch)
}

/// One period of a speed ramp (see [`ramp`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RampPeriod {
    /// End of the period, s from the start of the ramp.
    pub time: f64,
    /// Speed at the end of the period, m/s.
    pub speed: f64,
    /// Half peak-to-peak excursion within the period, m.
    pub amplitude: f64,
}

/// A slow ramp down in speed as a cross-check of [`continuation`].
#[derive(Debug, Clone, PartialEq)]
pub struct Ramp {
    /// Every completed period.
    pub periods: Vec<RampPeriod>,
    /// Speed at the end of the first period whose amplitude is below half
    /// the first period's: where the cycle collapsed; None if it did not
    /// before `v_end`.
    pub collapse_speed: Option<f64>,
}

/// Integrates `model` from `x` while the speed falls linearly from
/// `v_start` to `v_end` at `rate` (m/s², > 0), recording the amplitude of
/// `x[observed]` per period (zero crossing to zero crossing, as in
/// [`settle`]). On a ramp the cycle outlives its critical speed a little —
/// the decay takes time — so the collapse speed lies below the nonlinear
/// critical speed by an amount that shrinks with the rate.
#[allow(clippy::too_many_arguments)]
pub fn ramp(
    model: &NonlinearModel,
    v_start: f64,
    v_end: f64,
    rate: f64,
    mu: f64,
    observed: usize,
    x: &mut [f64],
    sample_step: f64,
    tol: Tolerance,
) -> Result<Ramp, HuntingError> {
    check("rate", rate, rate > 0.0, "a deceleration > 0 m/s²")?;
    check("v_end", v_end, v_end > 0.0 && v_end < v_start, "a speed > 0 below the ramp's start (m/s)")?;
    check("sample_step", sample_step, sample_step > 0.0, "a time step > 0 s")?;
    let ws = vec![WheelsetInput::default(); model_wheelsets(model)];
    let speed = |t: f64| v_start - rate * t;
    let mut rhs = |t: f64, x: &[f64], dx: &mut [f64]| model.rhs(x, &Inputs { speed: speed(t), mu, wheelsets: &ws, actuators: &[] }, dx);
    let mut solver = Dopri5::new(model.n_states());
    let h = sample_step;
    let steps = ((v_start - v_end) / rate / h).ceil() as usize;
    let mut tracker = Periods::new(x[observed]);
    let mut out = Ramp { periods: Vec::new(), collapse_speed: None };
    for k in 0..steps {
        let t0 = k as f64 * h;
        let t = t0 + h;
        solver.integrate(&mut rhs, t0, t, x, tol).map_err(|source| HuntingError::Integration { speed: speed(t), source })?;
        if k % 50 == 49 {
            model.validity(x, &Inputs { speed: speed(t), mu, wheelsets: &ws, actuators: &[] }).map_err(|reason| HuntingError::Invalid {
                speed: speed(t),
                time: t,
                reason,
            })?;
        }
        if let Some((amplitude, _)) = tracker.sample(t0, h, x[observed]) {
            let p = RampPeriod { time: t, speed: speed(t), amplitude };
            out.periods.push(p);
            if out.collapse_speed.is_none() && p.amplitude < 0.5 * out.periods[0].amplitude {
                out.collapse_speed = Some(p.speed);
            }
        }
    }
    Ok(out)
}
