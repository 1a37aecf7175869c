//! Hunting limit cycles and the nonlinear critical speed (docs/EQUATIONS.md §6–7,
//! Wickens §4.6–4.8, §7.5): every stable limit-cycle branch of a
//! [`NonlinearModel`] that the search can reach, each followed down in speed
//! by natural-parameter continuation in the time domain to where it dies.
//! The nonlinear critical speed is the lowest speed at which one of them
//! still lives.
//!
//! # Why several branches
//! A vehicle may hunt in more than one way: a leading wheelset flanging on
//! its own at 12–14 Hz, the bogies hunting at 5 Hz with every wheelset and
//! frame taking part, the bogies in opposite phase. Which one a run finds
//! depends on how it is started, and the branch that matters (the one that
//! survives to the lowest speed) need not be the one a kick of the leading
//! wheelset excites. So the search starts from several [`PatternKind`]s —
//! the leading wheelset alone, every wheelset and frame in phase, the
//! bogies in opposite phase, the least damped linear mode — at several
//! amplitudes up to the flangeway clearance, and follows each branch they
//! reach.
//!
//! # Method
//! 1. Every start is run at the highest speed, then each is followed down
//!    the speed grid (`v_high`, `v_high − step`, …, `v_low`), each speed
//!    started from the state of the run above at its *handoff* — the first
//!    instant its periods repeated ([`Cycle::handoff`]) — so that the run
//!    stays on its branch. The run above then only confirms its envelope
//!    while the next speed already runs: the speeds of a branch overlap,
//!    and with the starts they keep every thread busy (`continuation.rs`).
//! 2. Branches that reach the same limit cycle at a speed (frequency within
//!    1 %, every watched amplitude within 2 % of the largest, compared at
//!    their handoffs) merge: the one of the lower index goes on, the other
//!    records where it joined and stops. A start that derails is a result
//!    ("derails at 200 m/s"): the next speed down starts afresh from its
//!    pattern. A fresh start that decays ends its pattern (no branch).
//! 3. Where a branch decays, bisection between its lowest living speed and
//!    the decayed one (each trial from the state at the current living end,
//!    no speed run twice) narrows its fold to `resolution`.
//! 4. The nonlinear critical speed is the lowest fold of all branches; a
//!    branch still alive at `v_low` means the critical speed lies below it.
//!    What every run starts from and every decision are fixed by the runs'
//!    results, not by the order the threads finish them in, so the result
//!    does not depend on the number of threads.
//!
//! # Judging a run
//! At each speed the equations are integrated and every watched coordinate
//! (each wheelset's and body's lateral displacement) is sampled every
//! [`Settle::sample_step`] (from the integrator's continuous extension:
//! the steps are the error control's, not cut at the samples). Periods run between upward zero crossings of the
//! observed coordinate (the one hunting most); a period's amplitude is half
//! its peak-to-peak excursion. A run has
//! * *settled* (a limit cycle) when the last [`Settle::periods`] amplitudes
//!   repeat within [`Settle::rel_change`] with some period m ≤
//!   [`Settle::max_multiplicity`], after [`Settle::min_time`];
//! * *decayed* when its amplitude is below [`Settle::decay_fraction`] of the
//!   reference amplitude (or [`Settle::floor`]) **and** the envelope's trend —
//!   the slope of ln amplitude against time fitted over the last
//!   [`Settle::trend_window`] — is falling **and** the central equilibrium is
//!   stable at that speed (its eigenvalues, [`linearise`]): a motion never
//!   counts as decayed while it grows, nor onto an unstable equilibrium;
//! * *undecided* after [`Settle::max_time`] without either (still growing,
//!   slowly decaying near a fold, irregular): it counts as alive, and the
//!   report says so instead of guessing;
//! * *derailed* when it leaves the model's validity (beyond the contact
//!   table, yaw beyond range, wheel lift), *failed* when the integrator does.
//!
//! The analysis touches no file and prints nothing; progress goes through a
//! callback.
//!
//! ```no_run
//! use railfmu::dynamics::hunting::{self, Options, PatternKind};
//! use railfmu::dynamics::nonlinear::NonlinearModel;
//! use railfmu::vehicle::{self, Assembly};
//! # fn f() -> Result<(), Box<dyn std::error::Error>> {
//! let mut d = vehicle::load("examples/vehicles/three-axle-nonlinear.toml")?;
//! d.set("h1", 3.0)?;
//! let asm = Assembly::new(&d)?;
//! let model = NonlinearModel::new(&asm, d.contact.as_ref().unwrap(), std::path::Path::new("examples/vehicles"))?;
//! let opts = Options::new(120.0, 180.0, vec![0.007]);
//! let diagram = hunting::search(&asm, &model, &opts, &|_| {})?;
//! println!("nonlinear critical speed {:?} m/s", diagram.nonlinear_critical_speed);
//! # Ok(()) }
//! ```

mod continuation;
mod patterns;
mod run;

pub use patterns::{Pattern, PatternKind, Watch, pattern};
pub use run::{Cycle, Outcome, RunSpec, Settle, Stop, growth_rate_of, run_at};

use super::integrate::{Dopri5, IntegrationError, Tolerance};
use super::nonlinear::{Inputs, NonlinearModel, Validity, WheelsetInput, linearise};
use crate::vehicle::Assembly;
use rayon::prelude::*;

/// What the search does.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Lowest speed of the grid, m/s.
    pub v_low: f64,
    /// Highest speed, where every start is run, m/s.
    pub v_high: f64,
    /// Speed step of the continuation, m/s.
    pub step: f64,
    /// Starting amplitudes (largest wheelset lateral displacement), m.
    pub amplitudes: Vec<f64>,
    /// Starting patterns.
    pub patterns: Vec<PatternKind>,
    /// Coefficient of friction.
    pub mu: f64,
    /// Width of the final bracket of each fold, m/s.
    pub resolution: f64,
    /// A watched coordinate hunts when its amplitude is at least this share
    /// of the largest.
    pub hunting_share: f64,
    /// Judging criteria.
    pub settle: Settle,
    /// Integrator tolerance.
    pub tolerance: Tolerance,
}

impl Options {
    /// Defaults between `v_low` and `v_high` with the given starting
    /// amplitudes: every pattern, 2 m/s steps, μ = 0.3, 0.25 m/s resolution,
    /// hunting share 0.2, [`Settle::default`], rel 1e-6 / abs 1e-9 (the
    /// simulation's default; the spins' absolute part scaled by
    /// [`NonlinearModel::abs_tolerance_scales`]). On the Manchester coach's
    /// diagram from 120 to 40 m/s this gives the branches and merges of rel
    /// 1e-8, the grid's amplitudes within 0.3 % and the fold within one
    /// bisection step (BENCHMARKS.md), at a third of the CPU time.
    pub fn new(v_low: f64, v_high: f64, amplitudes: Vec<f64>) -> Options {
        Options {
            v_low,
            v_high,
            step: 2.0,
            amplitudes,
            patterns: PatternKind::ALL.to_vec(),
            mu: 0.3,
            resolution: 0.25,
            hunting_share: 0.2,
            settle: Settle::default(),
            tolerance: Tolerance { rel: 1e-6, abs: 1e-9 },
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
    /// No pattern could be built (e.g. none displaces anything).
    #[error("no starting pattern applies to this vehicle")]
    NoStart,
    /// The integrator failed (in a ramp).
    #[error("at {speed} m/s: integration failed: {source}")]
    Integration {
        /// Speed of the failing run, m/s.
        speed: f64,
        /// The integrator's reason.
        source: IntegrationError,
    },
    /// The model left its validity (in a ramp).
    #[error("at {speed} m/s, t = {time:.3} s: {reason}")]
    Invalid {
        /// Speed, m/s.
        speed: f64,
        /// Time into the run, s.
        time: f64,
        /// The model's reason.
        reason: Validity,
    },
}

/// One branch: what one start reached at each speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    /// The start that found it.
    pub start: PatternKind,
    /// Its amplitude, m.
    pub amplitude0: f64,
    /// The continuation's runs, highest speed first.
    pub points: Vec<Cycle>,
    /// The bisection's runs, in the order made.
    pub refinement: Vec<Cycle>,
    /// (lowest living, highest decayed) speed of its fold, m/s.
    pub fold: Option<(f64, f64)>,
    /// Still alive at the lowest speed of the grid.
    pub alive_at_low: bool,
    /// Another branch (an index) whose cycle this one reached, from
    /// [`Branch::merged_at`] on; it is not followed further.
    pub duplicate_of: Option<usize>,
    /// The speed at which it reached the other branch's cycle, m/s.
    pub merged_at: Option<f64>,
}

impl Branch {
    /// Midpoint of the fold bracket, m/s.
    pub fn critical_speed(&self) -> Option<f64> {
        self.fold.map(|(alive, dead)| 0.5 * (alive + dead))
    }

    /// The run at the lowest speed at which the branch lives.
    pub fn lowest_alive(&self) -> Option<&Cycle> {
        self.points.iter().chain(&self.refinement).filter(|c| c.outcome.alive()).min_by(|a, b| a.speed.total_cmp(&b.speed))
    }

    /// True when some run of the branch lived.
    pub fn lives(&self) -> bool {
        self.lowest_alive().is_some()
    }

    /// Every run, sorted by speed (highest first).
    pub fn runs(&self) -> Vec<&Cycle> {
        let mut v: Vec<&Cycle> = self.points.iter().chain(&self.refinement).collect();
        v.sort_by(|a, b| b.speed.total_cmp(&a.speed));
        v
    }
}

/// The result of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagram {
    /// The watched coordinates (the order of every [`Cycle::amplitudes`]).
    pub watch: Watch,
    /// Every start's branch (duplicates included, marked).
    pub branches: Vec<Branch>,
    /// The lowest fold of all branches, m/s; None if a branch lives down to
    /// `v_low` (see [`Diagram::alive_below`]) or none lives at all.
    pub nonlinear_critical_speed: Option<f64>,
    /// The branch that gives it.
    pub critical_branch: Option<usize>,
    /// Some branch is alive at `v_low`: the critical speed lies below it.
    pub alive_below: bool,
}

impl Diagram {
    /// The branches followed to their end (not merged into another) that
    /// lived somewhere.
    pub fn living(&self) -> impl Iterator<Item = (usize, &Branch)> {
        self.branches.iter().enumerate().filter(|(_, b)| b.duplicate_of.is_none() && b.lives())
    }
}

/// What the progress callback is told.
#[derive(Debug, Clone, Copy)]
pub enum Progress<'a> {
    /// A run of a branch's continuation (`refine`: of its bisection) is done.
    Run {
        /// The branch index.
        branch: usize,
        /// Its start.
        start: PatternKind,
        /// The run.
        cycle: &'a Cycle,
        /// True during bisection.
        refine: bool,
        /// The branch (an index) whose cycle this run reached, where the
        /// branch joins another there (the run then stopped at its handoff).
        joins: Option<usize>,
    },
}

fn check(name: &'static str, value: f64, ok: bool, allowed: &'static str) -> Result<(), HuntingError> {
    if ok && value.is_finite() { Ok(()) } else { Err(HuntingError::BadOption { name, value, allowed }) }
}

/// The speed grid from `v_high` down to `v_low` (both included).
fn grid(opts: &Options) -> Vec<f64> {
    let mut v = Vec::new();
    let mut k = 0usize;
    loop {
        let s = (opts.v_high - k as f64 * opts.step).max(opts.v_low);
        v.push(s);
        if s <= opts.v_low {
            return v;
        }
        k += 1;
    }
}

/// Searches the branches of `model` (assembled from `asm`) as the module
/// docs describe.
pub fn search(
    asm: &Assembly,
    model: &NonlinearModel,
    opts: &Options,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Diagram, HuntingError> {
    check("v_low", opts.v_low, opts.v_low > 0.0, "a speed > 0 m/s")?;
    check("v_high", opts.v_high, opts.v_high > opts.v_low, "a speed above v_low")?;
    check(
        "step",
        opts.step,
        opts.step > 0.0 && (opts.v_high - opts.v_low) / opts.step <= 10_000.0,
        "a speed step > 0 m/s (at most 10 000 speeds)",
    )?;
    check("resolution", opts.resolution, opts.resolution > 0.0, "a speed interval > 0 m/s")?;
    check("mu", opts.mu, opts.mu >= 0.0, "a friction coefficient >= 0")?;
    check("hunting_share", opts.hunting_share, opts.hunting_share > 0.0 && opts.hunting_share <= 1.0, "a share in (0, 1]")?;
    let s = &opts.settle;
    check("sample_step", s.sample_step, s.sample_step > 0.0, "a time step > 0 s")?;
    check("max_time", s.max_time, s.max_time >= s.sample_step * 10.0, "at least 10 sample steps (s)")?;
    for &a in &opts.amplitudes {
        check("amplitude", a, a != 0.0 && a.abs() < 0.1, "a displacement other than 0, below 0.1 m")?;
    }
    let watch = Watch::of(asm);
    let mut starts = Vec::new();
    for &kind in &opts.patterns {
        for &a in &opts.amplitudes {
            if let Some(p) = pattern(asm, model, kind, a, opts.v_high, opts.mu) {
                starts.push(p);
            }
        }
    }
    if starts.is_empty() || watch.index.is_empty() {
        return Err(HuntingError::NoStart);
    }
    let speeds = grid(opts);
    let search = Search { model, opts, watch: &watch, progress };
    let mut branches: Vec<Branch> = starts
        .iter()
        .map(|p| Branch {
            start: p.kind,
            amplitude0: p.amplitude,
            points: Vec::new(),
            refinement: Vec::new(),
            fold: None,
            alive_at_low: false,
            duplicate_of: None,
            merged_at: None,
        })
        .collect();
    // 1–2. Down the grid, every start's runs overlapping (see `continue_down`),
    // merging decided level by level in the order of the grid.
    let (followed, ended) = search.continue_down(&starts, &speeds);
    for (b, f) in branches.iter_mut().zip(followed) {
        b.points = f.runs;
        b.duplicate_of = f.duplicate_of;
        b.merged_at = f.merged_at;
        b.alive_at_low = f.alive_at_low;
    }
    // 3. The folds, in parallel.
    let folds: Vec<(usize, (f64, f64), Vec<Cycle>)> = ended
        .into_par_iter()
        .map(|(i, alive, dead)| {
            let mut runs = Vec::new();
            let fold = search.bisect(i, &starts[i], alive, dead, &mut runs);
            (i, fold, runs)
        })
        .collect();
    for (i, fold, runs) in folds {
        // A fold below the lowest speed: the branch lives down to it after all.
        if fold.1 == f64::NEG_INFINITY {
            branches[i].alive_at_low = true;
        } else {
            branches[i].fold = Some(fold);
        }
        branches[i].refinement = runs;
    }
    // 4. The lowest fold.
    let mut d = Diagram { watch: watch.clone(), branches, nonlinear_critical_speed: None, critical_branch: None, alive_below: false };
    let alive_below = d.living().any(|(_, b)| b.alive_at_low);
    d.alive_below = alive_below;
    if !d.alive_below {
        let lowest =
            d.living().filter_map(|(i, b)| b.critical_speed().map(|v| (i, v))).min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        if let Some((i, v)) = lowest {
            d.critical_branch = Some(i);
            d.nonlinear_critical_speed = Some(v);
        }
    }
    Ok(d)
}

/// True when two runs at one speed reached the same cycle: frequencies
/// within 1 % and every watched amplitude within 2 % of the larger cycle's
/// largest amplitude.
fn same_cycle(a: &Cycle, b: &Cycle) -> bool {
    let top = a.amplitudes.iter().chain(&b.amplitudes).copied().fold(0.0, f64::max);
    (a.frequency_hz - b.frequency_hz).abs() <= 0.01 * a.frequency_hz.max(b.frequency_hz)
        && a.amplitudes.iter().zip(&b.amplitudes).all(|(x, y)| (x - y).abs() <= 0.02 * top)
}

/// The shared parts of one search.
struct Search<'a> {
    model: &'a NonlinearModel,
    opts: &'a Options,
    watch: &'a Watch,
    progress: &'a (dyn Fn(Progress) + Sync),
}

impl Search<'_> {
    /// What a run at `speed` observing watched coordinate `observed`, with
    /// decay judged against `reference` (m), needs.
    fn spec(&self, speed: f64, observed: usize, reference: f64) -> RunSpec<'_> {
        RunSpec {
            speed,
            mu: self.opts.mu,
            watch: &self.watch.index,
            observed,
            reference,
            centre_stable: linearise::centre_is_stable(self.model, speed, self.opts.mu),
            settle: &self.opts.settle,
            tolerance: self.opts.tolerance,
        }
    }

    /// Runs at `speed` from `x` with decay judged against `reference`.
    fn run(&self, speed: f64, x: &[f64], observed: usize, reference: f64) -> Cycle {
        let spec = self.spec(speed, observed, reference);
        let mut x = x.to_vec();
        run_at(self.model, &spec, &mut x)
    }

    /// The watched coordinate displaced most in `x`.
    fn observed_of(&self, x: &[f64]) -> usize {
        largest(&self.watch.index.iter().map(|&i| x[i].abs()).collect::<Vec<_>>())
    }

    /// Narrows (alive at `alive.speed`, decayed at `dead`) to the resolution;
    /// each trial starts from the state at the current living end. A trial
    /// that decayed from a state far above it (the jump itself can throw
    /// the motion out of the cycle's basin) is run once more from the final
    /// living state before it bounds the fold; if it lives there the
    /// narrowing goes on below it, towards the next lower speed that decayed
    /// (or down the grid). Returns (alive, decayed); decayed is −∞ when the
    /// branch turned out to live down to the lowest speed.
    fn bisect(&self, index: usize, p: &Pattern, mut alive: Cycle, dead: f64, runs: &mut Vec<Cycle>) -> (f64, f64) {
        // Speeds that decayed, each with the speed of the state it started from.
        let mut deads: Vec<(f64, f64)> = vec![(dead, alive.speed)];
        loop {
            let (mut dead, mut from) = *deads.last().expect("a decayed speed");
            while alive.speed - dead > self.opts.resolution {
                let v = 0.5 * (alive.speed + dead);
                let c = self.trial(index, p, v, &alive, runs);
                if c.outcome.alive() {
                    alive = c;
                } else {
                    deads.push((v, alive.speed));
                    (dead, from) = (v, alive.speed);
                }
            }
            if from == alive.speed {
                return (alive.speed, dead);
            }
            let c = self.trial(index, p, dead, &alive, runs);
            if !c.outcome.alive() {
                return (alive.speed, dead);
            }
            alive = c;
            deads.retain(|&(v, _)| v < alive.speed);
            // Alive where the grid had it die: continue down the grid from here.
            while deads.is_empty() {
                let v = alive.speed - self.opts.step;
                if v < self.opts.v_low - 1e-9 {
                    return (alive.speed, f64::NEG_INFINITY);
                }
                let c = self.trial(index, p, v, &alive, runs);
                if c.outcome.alive() {
                    alive = c;
                } else {
                    deads.push((v, alive.speed));
                }
            }
        }
    }

    /// One refinement run at `speed` from the living state `alive`.
    fn trial(&self, index: usize, p: &Pattern, speed: f64, alive: &Cycle, runs: &mut Vec<Cycle>) -> Cycle {
        let c = self.run(speed, &alive.state, largest(&alive.amplitudes), alive.amplitude);
        (self.progress)(Progress::Run { branch: index, start: p.kind, cycle: &c, refine: true, joins: None });
        runs.push(c.clone());
        c
    }
}

fn largest(v: &[f64]) -> usize {
    v.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).map_or(0, |(i, _)| i)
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

/// A slow ramp down in speed as a cross-check of [`search`].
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
/// [`run_at`]). On a ramp the cycle outlives its critical speed a little —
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
    let ws = vec![WheelsetInput::default(); model.wheelset_count()];
    let speed = |t: f64| v_start - rate * t;
    let mut rhs = |t: f64, x: &[f64], dx: &mut [f64]| model.rhs(x, &Inputs { speed: speed(t), mu, wheelsets: &ws, actuators: &[] }, dx);
    let mut solver = Dopri5::new(model.n_states());
    let mut scale = vec![1.0; model.n_states()];
    let h = sample_step;
    let steps = ((v_start - v_end) / rate / h).ceil() as usize;
    let mut tracker = run::Periods::new(&[x[observed]], 0);
    let mut out = Ramp { periods: Vec::new(), collapse_speed: None };
    for k in 0..steps {
        let t0 = k as f64 * h;
        let t = t0 + h;
        model.abs_tolerance_scales(speed(t0), &mut scale);
        solver.set_abs_scale(&scale);
        solver.integrate(&mut rhs, t0, t, x, tol).map_err(|source| HuntingError::Integration { speed: speed(t), source })?;
        if k % 50 == 49 {
            model.validity(x, &Inputs { speed: speed(t), mu, wheelsets: &ws, actuators: &[] }).map_err(|reason| HuntingError::Invalid {
                speed: speed(t),
                time: t,
                reason,
            })?;
        }
        if let Some(period) = tracker.sample(t0, h, &[x[observed]]) {
            let p = RampPeriod { time: t, speed: speed(t), amplitude: period.amplitude };
            out.periods.push(p);
            if out.collapse_speed.is_none() && p.amplitude < 0.5 * out.periods[0].amplitude {
                out.collapse_speed = Some(p.speed);
            }
        }
    }
    Ok(out)
}
