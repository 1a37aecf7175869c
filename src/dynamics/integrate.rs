//! Time integration: an adaptive Dormand–Prince 5(4) method with error
//! control on a mixed absolute/relative tolerance, which lands exactly on the
//! requested end time.
//!
//! ```
//! use railfmu::dynamics::integrate::{Dopri5, Tolerance};
//! // ẋ = −x from x(0) = 1 to t = 1.
//! let mut x = vec![1.0];
//! let mut solver = Dopri5::new(1);
//! solver.integrate(&mut |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0],
//!                  0.0, 1.0, &mut x, Tolerance::default()).unwrap();
//! assert!((x[0] - (-1.0f64).exp()).abs() < 1e-7);
//! ```

/// Error tolerance: a step is accepted when the local error of every
/// component i is below `abs·w_i + rel·|x_i|`, where `w_i` is the
/// component's absolute-tolerance scale (1 unless the integrator was given
/// scales, see [`Dopri5::set_abs_scale`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance.
    pub rel: f64,
    /// Absolute tolerance (in the units of the state).
    pub abs: f64,
}

impl Default for Tolerance {
    /// rel = 1e-6, abs = 1e-9: the default when the host gives none.
    fn default() -> Self {
        Tolerance { rel: 1e-6, abs: 1e-9 }
    }
}

/// Why an integration stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IntegrationError {
    /// The step size fell below what floating point can resolve.
    #[error("step size underflow at t = {t} s (h = {h:e} s): the problem is too stiff or singular")]
    StepUnderflow {
        /// Time reached.
        t: f64,
        /// Last step size tried.
        h: f64,
    },
    /// The right-hand side gave NaN or infinity.
    #[error("the state became non-finite at t = {0} s")]
    NonFinite(f64),
    /// Too many steps for one call.
    #[error("more than {0} steps in one interval")]
    TooManySteps(usize),
}

// Dormand–Prince 5(4) coefficients (Dormand & Prince 1980).
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// Weights of the continuous extension's last coefficient (Hairer, Nørsett
/// & Wanner, *Solving ODEs I*, the dense output of DOPRI5).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];
/// Difference between the 5th- and 4th-order weights.
const E: [f64; 7] = [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

/// Maximum number of steps in one call of [`Dopri5::integrate`].
pub const MAX_STEPS: usize = 1_000_000;

/// A Dormand–Prince 5(4) integrator with its work space (no allocation
/// after construction). It remembers its last step size between calls.
#[derive(Debug, Clone)]
pub struct Dopri5 {
    k: [Vec<f64>; 7],
    tmp: Vec<f64>,
    /// The continuous extension's coefficients of the last accepted step
    /// and the state sampled from it ([`Dopri5::integrate_sampled`]; empty
    /// until it is used).
    dense: Vec<[f64; 5]>,
    sample: Vec<f64>,
    h: f64,
    fsal_valid: bool,
    /// `k[0]` holds the derivative at the next call's start, given by the
    /// caller ([`Dopri5::set_start_derivative`]).
    start_given: bool,
    abs_scale: Vec<f64>,
    /// Steps taken (accepted and rejected) since construction.
    pub steps: u64,
}

impl Dopri5 {
    /// An integrator for `n` states.
    pub fn new(n: usize) -> Dopri5 {
        Dopri5 {
            k: std::array::from_fn(|_| vec![0.0; n]),
            tmp: vec![0.0; n],
            dense: Vec::new(),
            sample: Vec::new(),
            h: 0.0,
            fsal_valid: false,
            start_given: false,
            abs_scale: vec![1.0; n],
            steps: 0,
        }
    }

    /// The step size the next call starts with (0: choose one).
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// Sets the step size the next call starts with (0: choose one). Part of
    /// the integrator's state: a run restored from a saved state continues
    /// bit for bit only if this is restored too.
    pub fn set_step_size(&mut self, h: f64) {
        self.h = if h.is_finite() && h > 0.0 { h } else { 0.0 };
    }

    /// Sets each component's absolute-tolerance scale: component i is held
    /// to `tol.abs·scale[i] + tol.rel·|x_i|`. States of different units or
    /// sizes (a spin speed beside a displacement) each get the absolute
    /// tolerance that means the same accuracy. Entries that are not finite
    /// and > 0, and components beyond `scale`, keep the scale 1.
    pub fn set_abs_scale(&mut self, scale: &[f64]) {
        set_scale(&mut self.abs_scale, scale);
    }

    /// Forgets the step size and the stored derivative (call after the
    /// state or the equations changed discontinuously).
    pub fn restart(&mut self) {
        self.h = 0.0;
        self.fsal_valid = false;
        self.start_given = false;
    }

    /// Gives the derivative f(t0, x) at the start of the next call, which
    /// then does not evaluate it: for a caller that already has it (the
    /// derivative at the end of its last step, when nothing changed since).
    /// It must be exactly what `f` returns there; a slice of another length
    /// is ignored. Used by the next call only.
    pub fn set_start_derivative(&mut self, dx: &[f64]) {
        if dx.len() == self.k[0].len() {
            self.k[0].copy_from_slice(dx);
            self.start_given = true;
        }
    }

    /// Integrates `f` (ẋ = f(t, x)) from `t0` to `t1`, updating `x`.
    pub fn integrate<F>(&mut self, f: &mut F, t0: f64, t1: f64, x: &mut [f64], tol: Tolerance) -> Result<(), IntegrationError>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        self.drive(f, t0, t1, x, tol, &mut |_: &mut Self, _: f64, _: f64, _: &[f64]| false).map(|_| ())
    }

    /// Integrates from `span.start` (t0) towards `span.end` (t1) with the
    /// steps the error control chooses (landing only on t1), and hands
    /// `on_sample` the state at
    /// every `t0 + k·dt` (k = 1, 2, …, up to t1) from the method's
    /// continuous extension (4th order, Hairer, Nørsett & Wanner's for
    /// DOPRI5): a caller that only watches the motion at a fixed rate does
    /// not cut the steps at every sample (a `dt` that is not > 0 gives no
    /// samples: a plain [`Dopri5::integrate`]). When `on_sample(t, x)` returns
    /// false the integration stops there with `x` the state at that sample
    /// (Ok(Some(t))); Ok(None) when `t1` was reached. The step size is kept
    /// as with [`Dopri5::integrate`], so a later call continues (after a stop
    /// at a sample the stored step belongs to the step that contained it).
    pub fn integrate_sampled<F, S>(
        &mut self,
        f: &mut F,
        span: std::ops::Range<f64>,
        dt: f64,
        x: &mut [f64],
        tol: Tolerance,
        on_sample: &mut S,
    ) -> Result<Option<f64>, IntegrationError>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
        S: FnMut(f64, &[f64]) -> bool,
    {
        let (t0, t1) = (span.start, span.end);
        // No sample interval (0, negative or NaN): integrate without samples
        // rather than leave x where it was as if t1 had been reached.
        if !(dt > 0.0) {
            return self.integrate(f, t0, t1, x, tol).map(|_| None);
        }
        let n = x.len();
        self.dense.resize(n, [0.0; 5]);
        self.sample.resize(n, 0.0);
        let mut next = 1usize;
        let mut stopped = None;
        let mut hook = |me: &mut Self, t: f64, h: f64, x_old: &[f64]| {
            me.set_dense(h, x_old);
            loop {
                // A sample within a billionth of a sample step of the
                // step's end is this step's: `t0 + k·dt` and the end of a
                // landing step (t1) may differ by rounding in t, which can
                // exceed any share of a small step.
                let ts = t0 + next as f64 * dt;
                if ts > (t + h).min(t1) + 1e-9 * dt {
                    return false;
                }
                let theta = ((ts - t) / h).clamp(0.0, 1.0);
                let t1m = 1.0 - theta;
                for (y, d) in me.sample.iter_mut().zip(&me.dense) {
                    *y = d[0] + theta * (d[1] + t1m * (d[2] + theta * (d[3] + t1m * d[4])));
                }
                next += 1;
                if !on_sample(ts, &me.sample) {
                    stopped = Some(ts);
                    return true;
                }
            }
        };
        let stop = self.drive(f, t0, t1, x, tol, &mut hook)?;
        if stop {
            x.copy_from_slice(&self.sample);
        }
        Ok(stopped)
    }

    /// The continuous extension of the step just accepted, of size `h` from
    /// `x_old` (the new state in `tmp`, its derivative in `k[6]`).
    fn set_dense(&mut self, h: f64, x_old: &[f64]) {
        for (i, d) in self.dense.iter_mut().enumerate() {
            let dy = self.tmp[i] - x_old[i];
            let b = h * self.k[0][i] - dy;
            let mut acc = 0.0;
            for (s, ds) in D.iter().enumerate() {
                acc += ds * self.k[s][i];
            }
            *d = [x_old[i], dy, b, dy - h * self.k[6][i] - b, h * acc];
        }
    }

    /// The step loop of [`Dopri5::integrate`]: after each accepted step
    /// `accepted(self, t, h, x_old)` is called (the new state in `tmp`)
    /// before `x` is updated; when it returns true the loop stops there
    /// (Ok(true)).
    fn drive<F, H>(
        &mut self,
        f: &mut F,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        tol: Tolerance,
        accepted: &mut H,
    ) -> Result<bool, IntegrationError>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
        H: FnMut(&mut Self, f64, f64, &[f64]) -> bool,
    {
        let given = std::mem::take(&mut self.start_given);
        let n = x.len();
        let span = t1 - t0;
        if span <= 0.0 {
            return Ok(false);
        }
        // The stored derivative belongs to the state at the end of the last
        // call, which is only valid if the caller did not touch x; re-evaluate
        // unless the caller gave it.
        if !given || x.len() != self.k[0].len() {
            f(t0, x, &mut self.k[0]);
        }
        self.fsal_valid = true;
        if self.h <= 0.0 || !self.h.is_finite() {
            self.h = initial_step(x, &self.k[0], span, tol, &self.abs_scale);
        }
        let mut t = t0;
        let mut count = 0usize;
        // After a rejected step the next accepted one may not grow the step
        // (Hairer, Nørsett & Wanner's rule for DOPRI5): growing straight
        // back into the error that was just refused is what makes a run
        // over a non-smooth contact reject a third of its steps.
        let mut after_rejection = false;
        while t < t1 {
            count += 1;
            if count > MAX_STEPS {
                return Err(IntegrationError::TooManySteps(MAX_STEPS));
            }
            let last = t + self.h >= t1 - 1e-12 * span.max(t1.abs());
            let h = if last { t1 - t } else { self.h };
            if h <= f64::EPSILON * t.abs().max(1.0) * 4.0 && !last {
                return Err(IntegrationError::StepUnderflow { t, h });
            }
            for s in 1..7 {
                for i in 0..n {
                    let mut acc = x[i];
                    for (j, a) in A[s].iter().enumerate().take(s) {
                        acc += h * a * self.k[j][i];
                    }
                    self.tmp[i] = acc;
                }
                let (head, tail) = self.k.split_at_mut(s);
                let _ = head;
                f(t + C[s] * h, &self.tmp, &mut tail[0]);
            }
            // tmp now holds the 5th-order solution (stage 7 is evaluated there).
            let mut err = 0.0f64;
            for i in 0..n {
                let mut e = 0.0;
                for (s, es) in E.iter().enumerate() {
                    e += es * self.k[s][i];
                }
                let scale = tol.abs * self.abs_scale[i] + tol.rel * x[i].abs().max(self.tmp[i].abs());
                err = err.max((h * e / scale).abs());
            }
            self.steps += 1;
            if !err.is_finite() {
                if self.tmp.iter().any(|v| !v.is_finite()) && h < 1e-12 {
                    return Err(IntegrationError::NonFinite(t));
                }
                after_rejection = true;
                self.h = h * 0.1;
                if self.h < 1e-14 * t1.abs().max(1.0) {
                    return Err(IntegrationError::NonFinite(t));
                }
                continue;
            }
            let mut factor = if err == 0.0 { 5.0 } else { (0.9 * err.powf(-0.2)).clamp(0.2, 5.0) };
            if err <= 1.0 {
                if after_rejection {
                    factor = factor.min(1.0);
                }
                after_rejection = false;
                if !last || factor < 1.0 {
                    self.h = h * factor;
                }
                if accepted(self, t, h, x) {
                    self.fsal_valid = false;
                    return Ok(true);
                }
                t = if last { t1 } else { t + h };
                x.copy_from_slice(&self.tmp);
                self.k.swap(0, 6);
            } else {
                after_rejection = true;
                self.h = h * factor.min(1.0);
                if self.h < f64::EPSILON * t.abs().max(1.0) * 4.0 {
                    return Err(IntegrationError::StepUnderflow { t, h: self.h });
                }
            }
        }
        Ok(false)
    }
}

/// Copies `scale` into `into` (the integrator's per-component scales),
/// entry by entry; an entry that is not finite and > 0, and every component
/// beyond `scale`, gets 1.
pub(crate) fn set_scale(into: &mut [f64], scale: &[f64]) {
    for (i, w) in into.iter_mut().enumerate() {
        *w = match scale.get(i) {
            Some(&s) if s.is_finite() && s > 0.0 => s,
            _ => 1.0,
        };
    }
}

/// Hairer's starting step heuristic (simplified).
fn initial_step(x: &[f64], dx: &[f64], span: f64, tol: Tolerance, abs_scale: &[f64]) -> f64 {
    let mut d0 = 0.0f64;
    let mut d1 = 0.0f64;
    for ((xi, di), w) in x.iter().zip(dx).zip(abs_scale) {
        let sc = tol.abs * w + tol.rel * xi.abs();
        d0 = d0.max((xi / sc).abs());
        d1 = d1.max((di / sc).abs());
    }
    let h = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    h.min(span).max(1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator x'' + 2ζω x' + ω² x = 0 against its closed form.
    #[test]
    fn damped_oscillator_matches_closed_form() {
        let (w, z) = (2.0 * std::f64::consts::PI * 5.0, 0.05);
        let mut f = |_t: f64, x: &[f64], d: &mut [f64]| {
            d[0] = x[1];
            d[1] = -w * w * x[0] - 2.0 * z * w * x[1];
        };
        let mut x = vec![1.0, 0.0];
        let mut s = Dopri5::new(2);
        // Many short calls, as in co-simulation: each must land exactly.
        let h = 1e-3;
        for k in 0..1000 {
            s.integrate(&mut f, k as f64 * h, (k + 1) as f64 * h, &mut x, Tolerance { rel: 1e-9, abs: 1e-12 }).unwrap();
        }
        let t = 1.0;
        let wd = w * (1.0 - z * z).sqrt();
        let exact = (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
        assert!((x[0] - exact).abs() < 1e-7, "{} vs {}", x[0], exact);
    }

    /// A start derivative given by the caller replaces the call's first
    /// evaluation and nothing else: over 100 calls of 1 ms on the damped
    /// oscillator, giving f(t0, x) before each call leaves every state bit
    /// for bit and saves exactly one evaluation a call; a call over an empty
    /// interval uses it up (the next one evaluates again).
    #[test]
    fn a_given_start_derivative_saves_the_first_evaluation_only() {
        let (w, z) = (2.0 * std::f64::consts::PI * 5.0, 0.05);
        let rhs = move |x: &[f64], d: &mut [f64]| {
            d[0] = x[1];
            d[1] = -w * w * x[0] - 2.0 * z * w * x[1];
        };
        let tol = Tolerance { rel: 1e-8, abs: 1e-11 };
        let (mut plain, mut given) = (Dopri5::new(2), Dopri5::new(2));
        let (mut xp, mut xg) = (vec![1.0, 0.0], vec![1.0, 0.0]);
        let (mut np, mut ng) = (0usize, 0usize);
        // One call from t0 to t1, counting the evaluations in `count`.
        let counted = |solver: &mut Dopri5, x: &mut [f64], count: &mut usize, t0: f64, t1: f64| {
            let mut f = |_t: f64, x: &[f64], d: &mut [f64]| {
                *count += 1;
                rhs(x, d)
            };
            solver.integrate(&mut f, t0, t1, x, tol).unwrap();
        };
        for k in 0..100 {
            let (t0, t1) = (k as f64 * 1e-3, (k + 1) as f64 * 1e-3);
            counted(&mut plain, &mut xp, &mut np, t0, t1);
            let mut d0 = [0.0; 2];
            rhs(&xg, &mut d0);
            given.set_start_derivative(&d0);
            counted(&mut given, &mut xg, &mut ng, t0, t1);
            assert_eq!((xp[0].to_bits(), xp[1].to_bits()), (xg[0].to_bits(), xg[1].to_bits()), "call {k}");
        }
        assert_eq!(np, ng + 100);
        // Given, then an empty interval: the next call evaluates its start.
        given.set_start_derivative(&[f64::NAN, f64::NAN]);
        given.integrate(&mut |_t: f64, x: &[f64], d: &mut [f64]| rhs(x, d), 0.1, 0.1, &mut xg, tol).unwrap();
        given.integrate(&mut |_t: f64, x: &[f64], d: &mut [f64]| rhs(x, d), 0.1, 0.101, &mut xg, tol).unwrap();
        assert!(xg.iter().all(|v| v.is_finite()), "{xg:?}");
        // A slice of another length is ignored.
        given.set_start_derivative(&[f64::NAN]);
        given.integrate(&mut |_t: f64, x: &[f64], d: &mut [f64]| rhs(x, d), 0.101, 0.102, &mut xg, tol).unwrap();
        assert!(xg.iter().all(|v| v.is_finite()), "{xg:?}");
    }

    /// Samples from the continuous extension: every 1 ms of the damped
    /// oscillator agrees with the closed form to the tolerance's order while
    /// the steps (≈ 3 ms) are far fewer than the samples; a sample that
    /// returns false stops the run with the state at that instant.
    #[test]
    fn samples_follow_the_closed_form_between_the_steps() {
        let (w, z): (f64, f64) = (2.0 * std::f64::consts::PI * 5.0, 0.05);
        let wd = w * (1.0 - z * z).sqrt();
        let exact = |t: f64| (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
        let mut f = |_t: f64, x: &[f64], d: &mut [f64]| {
            d[0] = x[1];
            d[1] = -w * w * x[0] - 2.0 * z * w * x[1];
        };
        let tol = Tolerance { rel: 1e-7, abs: 1e-10 };
        let mut x = vec![1.0, 0.0];
        let mut s = Dopri5::new(2);
        let (mut count, mut worst) = (0usize, 0.0f64);
        let end = s
            .integrate_sampled(&mut f, 0.0..1.0, 1e-3, &mut x, tol, &mut |t, y| {
                count += 1;
                worst = worst.max((y[0] - exact(t)).abs());
                true
            })
            .unwrap();
        assert_eq!((end, count), (None, 1000));
        assert!(worst < 2e-6, "worst sample error {worst}");
        assert!(s.steps < 400, "{} steps for 1000 samples", s.steps);
        assert!((x[0] - exact(1.0)).abs() < 1e-6, "end state {} vs {}", x[0], exact(1.0));
        // Stopping at the 437th sample leaves the state at t = 0.437 s.
        let mut x = vec![1.0, 0.0];
        let mut k = 0;
        let end = Dopri5::new(2)
            .integrate_sampled(&mut f, 0.0..1.0, 1e-3, &mut x, tol, &mut |_, _| {
                k += 1;
                k < 437
            })
            .unwrap();
        let t = end.expect("stopped at a sample");
        assert!((t - 0.437).abs() < 1e-12, "{t}");
        assert!((x[0] - exact(0.437)).abs() < 2e-6, "{} vs {}", x[0], exact(0.437));
    }

    /// A long run sampled in chunks, as a hunting run is (500 samples per
    /// call, up to 28 s): every sample arrives once, also where a chunk's
    /// end lands on a sample and rounding puts the two a few ulps apart.
    #[test]
    fn chunked_sampling_loses_no_sample() {
        let mut f = |_t: f64, x: &[f64], d: &mut [f64]| {
            d[0] = x[1];
            d[1] = -4e6 * x[0];
        };
        // Steps of ≈ 0.1 ms, samples every 0.7 ms (not a binary fraction).
        let (h, chunk) = (7e-4, 500usize);
        let mut x = vec![1.0, 0.0];
        let mut s = Dopri5::new(2);
        let mut times = Vec::new();
        for c in 0..80 {
            let (ta, tb) = ((c * chunk) as f64 * h, ((c + 1) * chunk) as f64 * h);
            let end = s
                .integrate_sampled(&mut f, ta..tb, h, &mut x, Tolerance::default(), &mut |t, _| {
                    times.push(t);
                    true
                })
                .unwrap();
            assert_eq!(end, None);
        }
        assert_eq!(times.len(), 80 * chunk);
        for (k, t) in times.iter().enumerate() {
            assert!((t - (k + 1) as f64 * h).abs() < 1e-9, "sample {k} at {t}");
        }
    }

    /// A sample interval that is not > 0 gives no samples but still
    /// integrates to the end, like `integrate`.
    #[test]
    fn no_sample_interval_still_integrates() {
        let mut f = |_t: f64, x: &[f64], d: &mut [f64]| d[0] = -x[0];
        for dt in [0.0, -1e-3, f64::NAN] {
            let mut x = vec![1.0];
            let mut called = false;
            let end = Dopri5::new(1)
                .integrate_sampled(&mut f, 0.0..1.0, dt, &mut x, Tolerance::default(), &mut |_, _| {
                    called = true;
                    true
                })
                .unwrap();
            assert_eq!(end, None);
            assert!(!called, "dt {dt}: no samples");
            assert!((x[0] - (-1.0f64).exp()).abs() < 1e-7, "dt {dt}: x(1) = {}", x[0]);
        }
    }

    /// A component with a larger absolute-tolerance scale is held to that
    /// looser tolerance: the steps depend on the scaled error only, and each
    /// component's global error stays within its own tolerance times the
    /// number of steps (local errors add up at most).
    #[test]
    fn abs_scale_sets_each_components_tolerance() {
        // Two uncoupled components, the second 1000 times larger.
        let mut f = |t: f64, _x: &[f64], d: &mut [f64]| {
            d[0] = (10.0 * t).cos();
            d[1] = 1e3 * (10.0 * t).cos();
        };
        let exact = (10.0f64).sin() / 10.0;
        let tol = Tolerance { rel: 0.0, abs: 1e-10 };
        fn run(scale: &[f64], tol: Tolerance, mut f: impl FnMut(f64, &[f64], &mut [f64])) -> (u64, Vec<f64>) {
            let mut s = Dopri5::new(2);
            s.set_abs_scale(scale);
            let mut x = vec![0.0, 0.0];
            s.integrate(&mut f, 0.0, 1.0, &mut x, tol).unwrap();
            (s.steps, x)
        }
        let (steps_1, x1) = run(&[1.0, 1.0], tol, &mut f);
        let (steps_s, xs) = run(&[1.0, 1e3], tol, &mut f);
        // Unscaled, the large component sets the steps; scaled to its size,
        // both components ask for the same accuracy and the step count is
        // that of the small component alone (its error controls).
        let (steps_0, _) = {
            let mut g = |t: f64, _x: &[f64], d: &mut [f64]| {
                d[0] = (10.0 * t).cos();
                d[1] = 0.0;
            };
            run(&[1.0, 1.0], tol, &mut g)
        };
        assert!(steps_s < steps_1, "scaled {steps_s} vs unscaled {steps_1} steps");
        assert_eq!(steps_s, steps_0, "the scaled large component must cost no steps of its own");
        for (x, steps, label) in [(&x1, steps_1, "unscaled"), (&xs, steps_s, "scaled")] {
            assert!((x[0] - exact).abs() <= steps as f64 * 1e-10, "{label}: {} vs {exact}", x[0]);
        }
        assert!((xs[1] - 1e3 * exact).abs() <= steps_s as f64 * 1e-7, "scaled: {} vs {}", xs[1], 1e3 * exact);
        // Entries that are not > 0 and finite count as 1.
        let (steps_bad, _) = run(&[f64::NAN, -1.0], tol, &mut f);
        assert_eq!(steps_bad, steps_1);
    }

    /// The step sizes of a run, read from the times the stages are
    /// evaluated at (six per step after the call's first evaluation: t + h/5
    /// … t + h), each with whether it was rejected (the next step starts at
    /// the same t).
    fn steps_taken(times: &[f64]) -> Vec<(f64, f64, bool)> {
        let groups: Vec<&[f64]> = times[1..].chunks(6).collect();
        let starts: Vec<(f64, f64)> = groups
            .iter()
            .map(|g| {
                let h = (g[5] - g[0]) / 0.8;
                (g[0] - 0.2 * h, h)
            })
            .collect();
        starts.iter().enumerate().map(|(i, &(t, h))| (t, h, starts.get(i + 1).is_some_and(|n| (n.0 - t).abs() <= 1e-9 * h))).collect()
    }

    /// After a rejected step, the accepted step that follows does not let
    /// the next one grow; other accepted steps may grow. The forcing has a
    /// kink in its derivative at every 0.1 s, where steps are refused.
    #[test]
    fn no_growth_right_after_a_rejection() {
        let mut times = Vec::new();
        let mut f = |t: f64, x: &[f64], d: &mut [f64]| {
            times.push(t);
            let phase = (t * 10.0).fract();
            d[0] = -x[0] + phase * phase.sqrt();
        };
        let mut x = vec![0.0];
        let mut s = Dopri5::new(1);
        s.integrate(&mut f, 0.0, 1.0, &mut x, Tolerance { rel: 1e-8, abs: 1e-10 }).unwrap();
        let steps = steps_taken(&times);
        assert_eq!(steps.len() as u64, s.steps);
        let mut rejections = 0;
        let mut grew = 0;
        for w in steps.windows(3) {
            let [(_, _, r0), (_, h1, r1), (_, h2, _)] = [w[0], w[1], w[2]];
            if r0 && !r1 {
                rejections += 1;
                assert!(h2 <= h1 * (1.0 + 1e-9), "grew from {h1} to {h2} right after a rejection");
            }
            if !r0 && !r1 && h2 > h1 * 1.01 {
                grew += 1;
            }
        }
        assert!(rejections >= 5 && grew >= 5, "{rejections} rejections followed, {grew} growing steps in {} steps", steps.len());
    }

    #[test]
    fn tolerance_controls_error() {
        let mut f = |t: f64, _x: &[f64], d: &mut [f64]| d[0] = (10.0 * t).cos();
        let exact = (10.0f64).sin() / 10.0;
        let mut errs = Vec::new();
        for rel in [1e-4, 1e-8] {
            let mut x = vec![0.0];
            Dopri5::new(1).integrate(&mut f, 0.0, 1.0, &mut x, Tolerance { rel, abs: rel }).unwrap();
            errs.push((x[0] - exact).abs());
        }
        assert!(errs[1] < errs[0] && errs[1] < 1e-8, "{errs:?}");
    }
}
