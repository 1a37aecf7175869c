//! One run at one speed: integrate, cut the motion into periods, and judge
//! the envelope (see the module docs of [`super`], "Judging a run").
#![allow(clippy::neg_cmp_op_on_partial_ord)] // negated comparisons reject NaN

use crate::dynamics::integrate::{Dopri5, IntegrationError, Tolerance};
use crate::dynamics::nonlinear::{Inputs, NonlinearModel, Validity, WheelsetInput};

/// How a run at one speed is judged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settle {
    /// Sampling interval of the watched coordinates, s.
    pub sample_step: f64,
    /// Shortest run before a cycle may count as settled, s.
    pub min_time: f64,
    /// Longest run at one speed, s: a motion not judged by then is undecided.
    pub max_time: f64,
    /// Consecutive periods whose amplitudes must agree for a limit cycle.
    pub periods: usize,
    /// Largest relative change of amplitude between those periods.
    pub rel_change: f64,
    /// Longest repetition, in periods, accepted as settled (a period-m orbit).
    pub max_multiplicity: usize,
    /// A motion may count as decayed once its amplitude is below this
    /// fraction of the amplitude the run is compared with …
    pub decay_fraction: f64,
    /// … or below this amplitude in any case, m.
    pub floor: f64,
    /// Length of the window over which the envelope's trend is fitted, s
    /// (at least three periods are used).
    pub trend_window: f64,
    /// A settled cycle's envelope may drift by at most this rate, 1/s,
    /// measured between the last repetitions and those `drift_span` earlier:
    /// near a fold of the branch the amplitude creeps for many periods
    /// before the motion dies, and that creep must not pass for a cycle.
    pub max_drift: f64,
    /// Time between the two groups of repetitions compared for the drift, s.
    pub drift_span: f64,
}

impl Default for Settle {
    /// 1 ms samples, 2–30 s runs, 4 periods within 0.2 % (repetitions of up
    /// to 8 periods) and an envelope drifting by less than 0.05 %/s over 4 s
    /// (1 % in 20 s), decay below 5 % of the reference amplitude or 1 µm
    /// with a falling envelope over the last 1.5 s.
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
            trend_window: 1.5,
            max_drift: 5e-4,
            drift_span: 4.0,
        }
    }
}

/// How a run at one speed ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The amplitude settled: a limit cycle.
    Settled,
    /// Neither settled nor decayed within the longest run (still growing,
    /// slowly decaying or irregular): counted as a surviving motion.
    Undecided,
    /// The oscillation died out (the envelope fell, below the decay
    /// threshold, at a speed where the central equilibrium is stable).
    Decayed,
    /// The motion left the model's validity: beyond the contact table
    /// (flange climbing), yaw beyond the model's range, or wheel lift.
    Derailed,
    /// The integrator failed (the reason says why).
    Failed,
}

impl Outcome {
    /// True for a motion that may lie on a limit cycle (settled or undecided).
    pub fn alive(self) -> bool {
        matches!(self, Outcome::Settled | Outcome::Undecided)
    }

    /// A short description.
    pub fn describe(self) -> &'static str {
        match self {
            Outcome::Settled => "limit cycle",
            Outcome::Undecided => "undecided",
            Outcome::Decayed => "decayed",
            Outcome::Derailed => "derails",
            Outcome::Failed => "integration failed",
        }
    }
}

/// Why a run left the model (a derailed or failed [`Cycle`]). Its
/// `Display` (`t = … s: reason`) is what the CLI prints and writes.
#[derive(Debug, Clone, PartialEq)]
pub enum Stop {
    /// The model left its validity (checked every 50 samples).
    Invalid {
        /// Time into the run, s.
        time: f64,
        /// The model's reason.
        reason: Validity,
    },
    /// The integrator failed.
    Integration {
        /// Start of the sample interval that failed, s.
        time: f64,
        /// The integrator's reason.
        error: IntegrationError,
    },
}

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stop::Invalid { time, reason } => write!(f, "t = {time:.3} s: {reason}"),
            Stop::Integration { time, error } => write!(f, "t = {time:.3} s: {error}"),
        }
    }
}

/// The result of a run at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Cycle {
    /// Speed, m/s.
    pub speed: f64,
    /// How the run ended.
    pub outcome: Outcome,
    /// Why the run left the model (derailed or failed), with the time.
    pub reason: Option<Stop>,
    /// Index (into the watch list) of the coordinate whose zero crossings
    /// cut the motion into periods.
    pub observed: usize,
    /// Amplitude of the observed coordinate, m: the largest half
    /// peak-to-peak excursion of the last `max(periods, multiplicity)`
    /// periods; for a decayed run the last amplitude seen.
    pub amplitude: f64,
    /// The same for every watched coordinate, m.
    pub amplitudes: Vec<f64>,
    /// Mean frequency over the last periods, Hz; 0 if none completed.
    pub frequency_hz: f64,
    /// For a settled run the periods per repetition m (1: a simple cycle).
    pub multiplicity: usize,
    /// Growth rate of the envelope over the last trend window, 1/s (the
    /// slope of ln amplitude against time; NaN with fewer than three periods).
    pub growth_rate: f64,
    /// Time integrated at this speed, s.
    pub time: f64,
    /// Every completed period: (amplitude of the observed coordinate m, duration s).
    pub periods: Vec<(f64, f64)>,
    /// The state at the end of the run.
    pub state: Vec<f64>,
    /// The run as it stood at its handoff: the first period, after
    /// [`Settle::min_time`], at which the last [`Settle::periods`]
    /// amplitudes repeated (the settling test without the envelope's drift),
    /// recorded as if it had settled there (its own `handoff` None). The
    /// motion is then on its cycle to [`Settle::rel_change`]; the run goes on
    /// only to confirm that the envelope does not creep. None if the periods
    /// never repeated.
    pub handoff: Option<Box<Cycle>>,
}

impl Cycle {
    /// Where the next speed of a continuation starts: the handoff, or the
    /// end of the run if its periods never repeated. A continuation starts
    /// from here so that the next speed's run goes on while this one is
    /// confirmed.
    pub fn continuation(&self) -> &Cycle {
        self.handoff.as_deref().unwrap_or(self)
    }
}

/// What a run needs besides the model.
#[derive(Debug, Clone, Copy)]
pub struct RunSpec<'a> {
    /// Speed, m/s.
    pub speed: f64,
    /// Coefficient of friction.
    pub mu: f64,
    /// State indices of the watched coordinates.
    pub watch: &'a [usize],
    /// Which of them cuts the periods.
    pub observed: usize,
    /// The amplitude decay is measured against (e.g. the previous speed's), m.
    pub reference: f64,
    /// Whether the central equilibrium is stable at this speed: a motion
    /// cannot decay onto an unstable equilibrium, so `Some(false)` rules
    /// out "decayed" (None: unknown).
    pub centre_stable: Option<bool>,
    /// Judging criteria.
    pub settle: &'a Settle,
    /// Integrator tolerance.
    pub tolerance: Tolerance,
}

/// Integrates from `x` (updated in place) and judges the motion.
pub fn run_at(model: &NonlinearModel, spec: &RunSpec, x: &mut [f64]) -> Cycle {
    run_watched(model, spec, x, &mut |_| {}, &|| false).expect("a run that cannot be cancelled")
}

/// [`run_at`] that tells `on_handoff` the run's handoff (see
/// [`Cycle::handoff`]) when it is reached, and gives up (None) when
/// `cancelled` says so (asked every 50 samples).
pub(super) fn run_watched(
    model: &NonlinearModel,
    spec: &RunSpec,
    x: &mut [f64],
    on_handoff: &mut dyn FnMut(&Cycle),
    cancelled: &dyn Fn() -> bool,
) -> Option<Cycle> {
    let s = spec.settle;
    let ws = vec![WheelsetInput::default(); model.wheelset_count()];
    let inp = Inputs { speed: spec.speed, mu: spec.mu, wheelsets: &ws, actuators: &[] };
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| model.rhs(x, &inp, dx);
    let mut solver = Dopri5::new(model.n_states());
    let mut scale = vec![1.0; model.n_states()];
    model.abs_tolerance_scales(spec.speed, &mut scale);
    solver.set_abs_scale(&scale);
    let h = s.sample_step;
    let samples = (s.max_time / h).ceil() as usize;
    let decay_at = (s.decay_fraction * spec.reference.abs()).max(s.floor);
    let may_decay = spec.centre_stable != Some(false);
    let watched = |x: &[f64]| spec.watch.iter().map(|&i| x[i]).collect::<Vec<f64>>();
    let mut tracker = Periods::new(&watched(x), spec.observed);
    let mut periods: Vec<Period> = Vec::new();
    let mut outcome = Outcome::Undecided;
    let mut reason = None;
    let mut multiplicity = 0;
    let mut t = 0.0;
    let mut handoff: Option<Box<Cycle>> = None;
    let mut was_cancelled = false;
    // Sample k (1, 2, …) at k·h, from the integrator's continuous extension:
    // the steps are the error control's, not cut at every sample. Returns
    // false to end the run.
    let mut k = 0usize;
    let mut sample = |ts: f64, x: &[f64]| -> bool {
        if k % 50 == 0 && cancelled() {
            was_cancelled = true;
            return false;
        }
        let t0 = t;
        t = ts;
        k += 1;
        if k % 50 == 0
            && let Err(why) = model.validity(x, &inp)
        {
            outcome = Outcome::Derailed;
            reason = Some(Stop::Invalid { time: t, reason: why });
            return false;
        }
        let y = watched(x);
        if let Some(p) = tracker.sample(t0, t - t0, &y) {
            periods.push(p);
            let trend = growth_rate(&periods, s.trend_window);
            let a = periods.last().map_or(0.0, |p| p.amplitude);
            if may_decay && a < decay_at && trend < 0.0 {
                outcome = Outcome::Decayed;
                return false;
            }
            if t >= s.min_time
                && let Some(m) = repetition(&periods, s)
            {
                if handoff.is_none() {
                    let c = record(spec, Outcome::Settled, None, m, t, x, &periods, None);
                    on_handoff(&c);
                    handoff = Some(Box::new(c));
                }
                if drift(&periods, m.max(s.periods), s.drift_span).is_some_and(|d| d.abs() <= s.max_drift) {
                    outcome = Outcome::Settled;
                    multiplicity = m;
                    return false;
                }
            }
        }
        // A motion that no longer crosses zero: decayed once small on both
        // of the last samples (a creeping, non-oscillatory return).
        let yo = y[spec.observed];
        if may_decay && t - tracker.last_up.unwrap_or(0.0) > 2.0 && yo.abs() < decay_at && tracker.before.abs() < decay_at {
            outcome = Outcome::Decayed;
            return false;
        }
        true
    };
    // In chunks of CHUNK samples (each call's step count stays far below
    // the integrator's limit on a 30 s run); the step size carries over.
    const CHUNK: usize = 500;
    let mut first = 0usize;
    while first < samples {
        let last = (first + CHUNK).min(samples);
        let (ta, tb) = (first as f64 * h, last as f64 * h);
        match solver.integrate_sampled(&mut rhs, ta..tb, h, x, spec.tolerance, &mut sample) {
            Ok(None) => first = last,
            Ok(Some(_)) => break,
            Err(e) => {
                // The start of the sample interval that failed.
                let time = (first as f64 * h).max(t_of(&e, h));
                outcome = Outcome::Failed;
                reason = Some(Stop::Integration { time, error: e });
                break;
            }
        }
    }
    if was_cancelled {
        return None;
    }
    let mut c = record(spec, outcome, reason, multiplicity, t, x, &periods, handoff);
    if c.outcome == Outcome::Undecided && may_decay && c.amplitude < decay_at && c.growth_rate < 0.0 {
        c.outcome = Outcome::Decayed;
    }
    Some(c)
}

/// What a run that ended with `outcome` at `t` (state `x`, periods `periods`)
/// reports.
#[allow(clippy::too_many_arguments)]
fn record(
    spec: &RunSpec,
    outcome: Outcome,
    reason: Option<Stop>,
    multiplicity: usize,
    t: f64,
    x: &[f64],
    periods: &[Period],
    handoff: Option<Box<Cycle>>,
) -> Cycle {
    let s = spec.settle;
    let trend = growth_rate(periods, s.trend_window);
    let n = s.periods.max(2).max(multiplicity).min(periods.len());
    let tail = &periods[periods.len() - n..];
    let frequency_hz = if n > 0 { n as f64 / tail.iter().map(|p| p.duration).sum::<f64>() } else { 0.0 };
    let amplitudes: Vec<f64> = match (outcome, periods.last()) {
        (Outcome::Decayed, Some(p)) => p.amplitudes.clone(),
        (_, Some(_)) => tail_amplitudes(periods, n, spec.watch.len()),
        (_, None) => spec.watch.iter().map(|&i| x[i].abs()).collect(),
    };
    let amplitude = amplitudes.get(spec.observed).copied().unwrap_or(0.0);
    Cycle {
        speed: spec.speed,
        outcome,
        reason,
        observed: spec.observed,
        amplitude,
        amplitudes,
        frequency_hz,
        multiplicity,
        growth_rate: trend,
        time: t,
        periods: periods.iter().map(|p| (p.amplitude, p.duration)).collect(),
        state: x.to_vec(),
        handoff,
    }
}

/// The start of the sample interval (of length `h`) in which `e` happened.
fn t_of(e: &IntegrationError, h: f64) -> f64 {
    match e {
        IntegrationError::StepUnderflow { t, .. } | IntegrationError::NonFinite(t) => (t / h).floor() * h,
        IntegrationError::TooManySteps(_) => 0.0,
    }
}

/// Every watched coordinate's largest amplitude over the last `n` periods
/// (all of them if fewer), m.
fn tail_amplitudes(periods: &[Period], n: usize, watched: usize) -> Vec<f64> {
    let tail = &periods[periods.len() - n.min(periods.len())..];
    (0..watched).map(|i| tail.iter().map(|p| p.amplitudes[i]).fold(0.0, f64::max)).collect()
}

/// The repetition m ≤ max_multiplicity with which the last `periods`
/// amplitudes repeat within `rel_change`, if any.
fn repetition(periods: &[Period], s: &Settle) -> Option<usize> {
    let n = s.periods.max(1);
    (1..=s.max_multiplicity.max(1)).find(|&m| {
        periods.len() >= n + m
            && (periods.len() - n..periods.len())
                .all(|i| (periods[i].amplitude - periods[i - m].amplitude).abs() <= s.rel_change * periods[i].amplitude)
    })
}

/// Envelope drift, 1/s: ln of the ratio of the largest amplitude in the
/// last `n` periods to the largest in the `n` periods that ended `span`
/// seconds earlier, over the time between them; `None` until the run is
/// `span` plus `n` periods long.
fn drift(periods: &[Period], n: usize, span: f64) -> Option<f64> {
    let len = periods.len();
    if n == 0 || len < n {
        return None;
    }
    let t_now = periods[len - 1].end;
    let then = periods[..len - n].iter().rposition(|p| p.end <= t_now - span)?;
    if then + 1 < n {
        return None;
    }
    let peak = |ps: &[Period]| ps.iter().map(|p| p.amplitude).fold(0.0, f64::max);
    let (a_now, a_then) = (peak(&periods[len - n..]), peak(&periods[then + 1 - n..=then]));
    let dt = t_now - periods[then].end;
    (a_now > 0.0 && a_then > 0.0 && dt > 0.0).then(|| (a_now / a_then).ln() / dt)
}

/// Slope of ln(amplitude) against time over the periods that end within the
/// last `window` seconds (at least the last three periods), 1/s; NaN with
/// fewer than three periods or a non-positive amplitude.
pub fn growth_rate_of(periods: &[(f64, f64)], window: f64) -> f64 {
    let mut end = 0.0;
    let pts: Vec<Period> = periods
        .iter()
        .map(|&(a, d)| {
            end += d;
            Period { amplitude: a, duration: d, end, amplitudes: Vec::new() }
        })
        .collect();
    growth_rate(&pts, window)
}

fn growth_rate(periods: &[Period], window: f64) -> f64 {
    let n = periods.len();
    if n < 3 {
        return f64::NAN;
    }
    let t_end = periods[n - 1].end;
    let first = periods.iter().position(|p| p.end >= t_end - window).unwrap_or(0).min(n - 3);
    let pts = &periods[first..];
    if pts.iter().any(|p| !(p.amplitude > 0.0)) {
        return f64::NAN;
    }
    let m = pts.len() as f64;
    let (st, sl) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.end, b + p.amplitude.ln()));
    let (tm, lm) = (st / m, sl / m);
    let (mut num, mut den) = (0.0, 0.0);
    for p in pts {
        num += (p.end - tm) * (p.amplitude.ln() - lm);
        den += (p.end - tm) * (p.end - tm);
    }
    if den > 0.0 { num / den } else { f64::NAN }
}

/// One completed period.
#[derive(Debug, Clone)]
pub(super) struct Period {
    /// Half peak-to-peak excursion of the observed coordinate, m.
    pub(super) amplitude: f64,
    /// Duration, s.
    pub(super) duration: f64,
    /// Instant it ended (an upward zero crossing), s from the run's start.
    pub(super) end: f64,
    /// Half peak-to-peak excursion of every watched coordinate, m.
    pub(super) amplitudes: Vec<f64>,
}

/// Cuts the sampled motion into periods between upward zero crossings of
/// the observed coordinate, with every watched coordinate's extremes.
pub(super) struct Periods {
    observed: usize,
    /// The observed coordinate's last two samples (`previous` the newest).
    before: f64,
    previous: f64,
    /// Extremes of the observed coordinate (refined by a parabola).
    hi: f64,
    lo: f64,
    /// Extremes of every watched coordinate (as sampled).
    his: Vec<f64>,
    los: Vec<f64>,
    /// Instant of the last upward zero crossing.
    last_up: Option<f64>,
}

impl Periods {
    pub(super) fn new(y0: &[f64], observed: usize) -> Periods {
        Periods {
            observed,
            before: f64::NAN,
            previous: y0[observed],
            hi: f64::NEG_INFINITY,
            lo: f64::INFINITY,
            his: vec![f64::NEG_INFINITY; y0.len()],
            los: vec![f64::INFINITY; y0.len()],
            last_up: None,
        }
    }

    /// Takes the samples `y` at `t0 + h`; returns the period they complete,
    /// if any. Crossing instants are interpolated linearly.
    pub(super) fn sample(&mut self, t0: f64, h: f64, y: &[f64]) -> Option<Period> {
        let (a, b, c) = (self.before, self.previous, y[self.observed]);
        if a.is_finite() && ((b >= a && b >= c) || (b <= a && b <= c)) {
            let den = a - 2.0 * b + c;
            let ext = if den != 0.0 { b - 0.125 * (c - a) * (c - a) / den } else { b };
            self.hi = self.hi.max(ext);
            self.lo = self.lo.min(ext);
        }
        for (i, &v) in y.iter().enumerate() {
            self.his[i] = self.his[i].max(v);
            self.los[i] = self.los[i].min(v);
        }
        let mut done = None;
        if b < 0.0 && c >= 0.0 {
            let tc = t0 + h * (-b) / (c - b);
            if let Some(tp) = self.last_up
                && self.hi.is_finite()
                && self.lo.is_finite()
            {
                let amplitudes = self.his.iter().zip(&self.los).map(|(h, l)| 0.5 * (h - l)).collect();
                done = Some(Period { amplitude: 0.5 * (self.hi - self.lo), duration: tc - tp, end: tc, amplitudes });
            }
            self.last_up = Some(tc);
            self.hi = f64::NEG_INFINITY;
            self.lo = f64::INFINITY;
            self.his.iter_mut().for_each(|v| *v = f64::NEG_INFINITY);
            self.los.iter_mut().for_each(|v| *v = f64::INFINITY);
        }
        self.before = b;
        self.previous = c;
        done
    }
}
