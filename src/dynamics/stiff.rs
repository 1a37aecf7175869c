//! A linearly implicit integrator for the stiff low-speed regime.
//!
//! At low speed the creep damping of a wheelset grows as f/V (Wickens §2.5:
//! the creep forces are proportional to velocities divided by V), so the
//! eigenvalues of the wheelset modes move to −f22/(m·V) and beyond: about
//! −8·10³ 1/s at 1 m/s for a 1.25 t wheelset with f22 = 10 MN. An explicit
//! method must then take steps below its stability limit (≈ 3.3/|λ| for
//! Dormand–Prince 5(4)) however smooth the motion is. [`Rosenbrock23`] is
//! L-stable: its step size is set by accuracy alone.
//!
//! # Method
//! The Rosenbrock 2(3) pair of Shampine & Reichelt (SIAM J. Sci. Comput.
//! 18, 1997, the method of MATLAB's `ode23s`) for ẋ = f(t, x), with
//! d = 1/(2 + √2), e32 = 6 + √2, W = I − h·d·J, J = ∂f/∂x, T = ∂f/∂t:
//!
//! ```text
//! k1 = W⁻¹ (f(t, x) + h d T)
//! k2 = W⁻¹ (f(t + h/2, x + h k1/2) − k1) + k1
//! x⁺ = x + h k2                                  (2nd order, L-stable)
//! k3 = W⁻¹ (f(t + h, x⁺) − e32 (k2 − f(t + h/2, x + h k1/2)) − 2 (k1 − f(t, x)) + h d T)
//! error ≈ h (k1 − 2 k2 + k3)/6                   (difference to 3rd order)
//! ```
//!
//! J and T are formed by forward differences (n + 1 extra evaluations)
//! and kept while steps are accepted with a small error; the
//! last derivative f(x⁺) starts the next step. The interface is that of
//! [`Dopri5`](crate::dynamics::integrate::Dopri5), so a caller can switch
//! between the two.
//!
//! ```
//! use railfmu::dynamics::integrate::Tolerance;
//! use railfmu::dynamics::stiff::Rosenbrock23;
//! // ẋ = −10⁶ (x − 1) over 1 s: an explicit method needs ≈ 3·10⁵ steps
//! // for stability alone; this one resolves the 1 µs transient and then
//! // strides (171 steps).
//! let mut x = vec![0.0];
//! let mut s = Rosenbrock23::new(1);
//! s.integrate(&mut |_t, x: &[f64], dx: &mut [f64]| dx[0] = -1e6 * (x[0] - 1.0),
//!             0.0, 1.0, &mut x, Tolerance::default()).unwrap();
//! assert!((x[0] - 1.0).abs() < 1e-9 && s.steps < 1_000);
//! ```

use nalgebra::{DMatrix, DVector};

use crate::dynamics::integrate::{IntegrationError, MAX_STEPS, Tolerance};

const D: f64 = 1.0 / (2.0 + std::f64::consts::SQRT_2);
const E32: f64 = 6.0 + std::f64::consts::SQRT_2;

/// The Rosenbrock 2(3) integrator with its work space. It remembers its
/// last step size between calls, like [`Dopri5`](crate::dynamics::integrate::Dopri5).
#[derive(Debug, Clone)]
pub struct Rosenbrock23 {
    n: usize,
    h: f64,
    /// Jacobian ∂f/∂x at the point it was last formed, if still usable.
    jac: Option<DMatrix<f64>>,
    /// ∂f/∂t formed with `jac`.
    ft: Vec<f64>,
    /// LU factors of W = I − h_w·d·J and the step size h_w they belong to.
    lu: Option<(nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>, f64)>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    f2: Vec<f64>,
    xs: Vec<f64>,
    xn: Vec<f64>,
    tmp: Vec<f64>,
    /// Absolute-tolerance scale per component (see [`Rosenbrock23::set_abs_scale`]).
    abs_scale: Vec<f64>,
    /// Steps taken (accepted and rejected) since construction.
    pub steps: u64,
    /// Right-hand-side evaluations since construction (Jacobians included).
    pub evaluations: u64,
    /// Jacobians formed since construction.
    pub jacobians: u64,
    /// Form a fresh Jacobian at the start of every call (see
    /// [`Rosenbrock23::per_call_jacobian`]).
    per_call: bool,
}

impl Rosenbrock23 {
    /// An integrator for `n` states.
    pub fn new(n: usize) -> Rosenbrock23 {
        Rosenbrock23 {
            n,
            h: 0.0,
            jac: None,
            ft: vec![0.0; n],
            lu: None,
            f0: vec![0.0; n],
            f1: vec![0.0; n],
            f2: vec![0.0; n],
            xs: vec![0.0; n],
            xn: vec![0.0; n],
            tmp: vec![0.0; n],
            abs_scale: vec![1.0; n],
            steps: 0,
            evaluations: 0,
            jacobians: 0,
            per_call: false,
        }
    }

    /// Forms the Jacobian afresh at the start of every [`integrate`](Self::integrate)
    /// call instead of keeping it from the last one: each call is then a
    /// function of its arguments and the step size alone, so that a run
    /// restored from a saved FMU state repeats bit for bit (costs n + 1
    /// evaluations per call).
    pub fn per_call_jacobian(mut self) -> Rosenbrock23 {
        self.per_call = true;
        self
    }

    /// The step size the next call starts with (0: choose one).
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// Sets the step size the next call starts with (0: choose one).
    pub fn set_step_size(&mut self, h: f64) {
        self.h = if h.is_finite() && h > 0.0 { h } else { 0.0 };
    }

    /// Sets each component's absolute-tolerance scale, as
    /// [`Dopri5::set_abs_scale`](crate::dynamics::integrate::Dopri5::set_abs_scale) does.
    pub fn set_abs_scale(&mut self, scale: &[f64]) {
        crate::dynamics::integrate::set_scale(&mut self.abs_scale, scale);
    }

    /// Forgets the step size and the Jacobian (call after the state or the
    /// equations changed discontinuously).
    pub fn restart(&mut self) {
        self.h = 0.0;
        self.jac = None;
        self.lu = None;
    }

    /// Forward-difference Jacobian of `f` at (t, x), where `fx = f(t, x)`;
    /// also ∂f/∂t into `self.ft`.
    fn jacobian<F>(&mut self, f: &mut F, t: f64, x: &[f64], fx: &[f64], span: f64) -> DMatrix<f64>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        let n = self.n;
        let mut j = DMatrix::zeros(n, n);
        self.xs.copy_from_slice(x);
        for c in 0..n {
            let xc = x[c];
            let dx = f64::EPSILON.sqrt() * xc.abs().max(1e-5);
            self.xs[c] = xc + dx;
            let dx = self.xs[c] - xc;
            f(t, &self.xs, &mut self.tmp);
            for r in 0..n {
                j[(r, c)] = (self.tmp[r] - fx[r]) / dx;
            }
            self.xs[c] = xc;
        }
        let dt = f64::EPSILON.sqrt() * t.abs().max(span);
        let dt = (t + dt) - t;
        f(t + dt, x, &mut self.tmp);
        for r in 0..n {
            self.ft[r] = (self.tmp[r] - fx[r]) / dt;
        }
        self.evaluations += n as u64 + 1;
        self.jacobians += 1;
        j
    }

    /// Solves W·k = rhs in place with the current factors.
    fn solve(lu: &nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>, rhs: &mut [f64]) -> bool {
        let mut b = DVector::from_column_slice(rhs);
        if !lu.solve_mut(&mut b) {
            return false;
        }
        rhs.copy_from_slice(b.as_slice());
        true
    }

    /// Integrates `f` (ẋ = f(t, x)) from `t0` to `t1`, updating `x`.
    pub fn integrate<F>(&mut self, f: &mut F, t0: f64, t1: f64, x: &mut [f64], tol: Tolerance) -> Result<(), IntegrationError>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        let n = self.n;
        assert_eq!(x.len(), n, "state length");
        let span = t1 - t0;
        if span <= 0.0 {
            return Ok(());
        }
        if self.per_call {
            self.jac = None;
            self.lu = None;
        }
        let mut t = t0;
        f(t, x, &mut self.f0);
        self.evaluations += 1;
        if self.f0.iter().any(|v| !v.is_finite()) {
            return Err(IntegrationError::NonFinite(t));
        }
        let mut h = if self.h > 0.0 { self.h.min(span) } else { initial_step(x, &self.f0, span, tol, &self.abs_scale) };
        let mut taken = 0usize;
        let mut k1 = vec![0.0; n];
        let mut k2 = vec![0.0; n];
        let mut k3 = vec![0.0; n];
        let mut fresh_jacobian = false;
        while t < t1 {
            if taken >= MAX_STEPS {
                return Err(IntegrationError::TooManySteps(MAX_STEPS));
            }
            taken += 1;
            self.steps += 1;
            // Land exactly on t1; avoid a sliver of a last step.
            let last = t + h >= t1 || t + 1.1 * h >= t1;
            if last {
                h = t1 - t;
            }
            if h < 16.0 * f64::EPSILON * t.abs().max(span) {
                return Err(IntegrationError::StepUnderflow { t, h });
            }
            if self.jac.is_none() {
                let fx = self.f0.clone();
                self.jac = Some(self.jacobian(f, t, x, &fx, span));
                self.lu = None;
                fresh_jacobian = true;
            }
            // Refactor W when h changed by more than a little.
            let refactor = match &self.lu {
                Some((_, hw)) => ((h - hw) / hw).abs() > 1e-12,
                None => true,
            };
            if refactor {
                let j = self.jac.as_ref().expect("jacobian formed above");
                let w = DMatrix::identity(n, n) - j * (h * D);
                self.lu = Some((w.lu(), h));
            }
            let lu = &self.lu.as_ref().expect("factors formed above").0;
            // k1
            for i in 0..n {
                k1[i] = self.f0[i] + h * D * self.ft[i];
            }
            if !Self::solve(lu, &mut k1) {
                return Err(IntegrationError::StepUnderflow { t, h });
            }
            // k2
            for i in 0..n {
                self.xs[i] = x[i] + 0.5 * h * k1[i];
            }
            f(t + 0.5 * h, &self.xs, &mut self.f1);
            for i in 0..n {
                k2[i] = self.f1[i] - k1[i];
            }
            Self::solve(lu, &mut k2);
            for i in 0..n {
                k2[i] += k1[i];
                self.xn[i] = x[i] + h * k2[i];
            }
            // k3 and the error estimate
            f(t + h, &self.xn, &mut self.f2);
            self.evaluations += 2;
            for i in 0..n {
                k3[i] = self.f2[i] - E32 * (k2[i] - self.f1[i]) - 2.0 * (k1[i] - self.f0[i]) + h * D * self.ft[i];
            }
            Self::solve(lu, &mut k3);
            let mut err: f64 = 0.0;
            let mut finite = true;
            for i in 0..n {
                let e = h / 6.0 * (k1[i] - 2.0 * k2[i] + k3[i]);
                let sc = tol.abs * self.abs_scale[i] + tol.rel * x[i].abs().max(self.xn[i].abs());
                let r = e / sc;
                finite &= r.is_finite() && self.f2[i].is_finite();
                err = err.max(r.abs());
            }
            if !finite {
                // A non-finite trial: retry smaller with a fresh Jacobian,
                // unless the Jacobian was just formed at this point.
                if fresh_jacobian && h < 1e-12 * span {
                    return Err(IntegrationError::NonFinite(t));
                }
                self.jac = None;
                h *= 0.25;
                continue;
            }
            let factor = (0.8 * err.max(1e-10).powf(-1.0 / 3.0)).clamp(0.2, 5.0);
            if err <= 1.0 {
                t = if last { t1 } else { t + h };
                x.copy_from_slice(&self.xn);
                std::mem::swap(&mut self.f0, &mut self.f2);
                // Keep the Jacobian while the method converges well; renew it
                // when the error grows (the linearisation went stale).
                fresh_jacobian = false;
                if err > 0.5 {
                    self.jac = None;
                }
                if !last {
                    h *= factor;
                }
            } else {
                // Rejected: a stale Jacobian is the first suspect.
                if !fresh_jacobian {
                    self.jac = None;
                }
                h *= factor.min(0.9);
            }
        }
        self.h = h;
        Ok(())
    }
}

/// A first step from the size of the derivative (Hairer–Nørsett–Wanner's
/// simple estimate), capped by the interval.
fn initial_step(x: &[f64], f: &[f64], span: f64, tol: Tolerance, abs_scale: &[f64]) -> f64 {
    let mut d0: f64 = 0.0;
    let mut d1: f64 = 0.0;
    for ((xi, fi), w) in x.iter().zip(f).zip(abs_scale) {
        let sc = tol.abs * w + tol.rel * xi.abs();
        d0 = d0.max((xi / sc).abs());
        d1 = d1.max((fi / sc).abs());
    }
    let h = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    h.min(span).max(1e-12 * span)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::integrate::Dopri5;

    /// ẋ = −k (x − cos t) − sin t has the solution x = cos t for x(0) = 1,
    /// whatever the stiffness k (Prothero–Robinson). With k = 10⁶ an explicit
    /// method needs ~k·T/3.3 steps; the L-stable method follows the smooth
    /// solution with a few hundred.
    #[test]
    fn prothero_robinson_stiff_problem() {
        let k = 1e6;
        let mut f = |t: f64, x: &[f64], dx: &mut [f64]| dx[0] = -k * (x[0] - t.cos()) - t.sin();
        let mut s = Rosenbrock23::new(1);
        let mut x = vec![1.0];
        let tol = Tolerance { rel: 1e-6, abs: 1e-9 };
        // in communication intervals of 1 ms, as the simulation calls it
        let mut t = 0.0;
        while t < 2.0 - 1e-12 {
            s.integrate(&mut f, t, t + 1e-3, &mut x, tol).unwrap();
            t += 1e-3;
        }
        assert!((x[0] - 2f64.cos()).abs() < 1e-6, "x(2) = {} vs cos 2 = {}", x[0], 2f64.cos());
        assert!(s.steps < 5_000, "{} steps", s.steps);
    }

    /// A damped oscillator (non-stiff): second-order convergence of the
    /// global error to the closed form at tight tolerance, and agreement with
    /// Dormand–Prince.
    #[test]
    fn damped_oscillator_agrees_with_closed_form_and_dopri5() {
        let (w, z) = (10.0f64, 0.05f64);
        let mut f = |_t: f64, x: &[f64], dx: &mut [f64]| {
            dx[0] = x[1];
            dx[1] = -w * w * x[0] - 2.0 * z * w * x[1];
        };
        let wd = w * (1.0 - z * z).sqrt();
        let exact = |t: f64| (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
        let tol = Tolerance { rel: 1e-8, abs: 1e-10 };
        let mut x = vec![1.0, 0.0];
        let mut s = Rosenbrock23::new(2);
        s.integrate(&mut f, 0.0, 1.0, &mut x, tol).unwrap();
        // Local errors below tol per step add up to at most steps × tol
        // (the oscillator is damped, so errors do not grow).
        let bound = s.steps as f64 * (tol.abs + tol.rel);
        assert!((x[0] - exact(1.0)).abs() < bound, "{} vs {} ({} steps)", x[0], exact(1.0), s.steps);
        let mut y = vec![1.0, 0.0];
        Dopri5::new(2).integrate(&mut f, 0.0, 1.0, &mut y, tol).unwrap();
        assert!((x[0] - y[0]).abs() < bound && (x[1] - y[1]).abs() < w * bound);
    }

    /// Looser tolerance gives a larger error: the error control works.
    #[test]
    fn tolerance_controls_the_error() {
        let mut f = |_t: f64, x: &[f64], dx: &mut [f64]| {
            dx[0] = x[1];
            dx[1] = -x[0];
        };
        let mut errs = Vec::new();
        for rel in [1e-3, 1e-5, 1e-7] {
            let mut x = vec![1.0, 0.0];
            let mut s = Rosenbrock23::new(2);
            s.integrate(&mut f, 0.0, 10.0, &mut x, Tolerance { rel, abs: rel * 1e-3 }).unwrap();
            let e = (x[0] - 10f64.cos()).abs();
            // undamped: local errors add up at most linearly
            assert!(e < s.steps as f64 * rel, "rel {rel}: error {e} after {} steps", s.steps);
            errs.push(e);
        }
        // an order-2 method: a 100× tighter tolerance cuts the error by ≈ 100^(2/3) ≈ 20
        assert!(errs[0] > 10.0 * errs[1] && errs[1] > 10.0 * errs[2], "{errs:?}");
    }

    /// NaN from the right-hand side is an error, never a NaN state.
    #[test]
    fn non_finite_rhs_is_an_error() {
        let mut f = |_t: f64, _x: &[f64], dx: &mut [f64]| dx[0] = f64::NAN;
        let mut x = vec![1.0];
        let r = Rosenbrock23::new(1).integrate(&mut f, 0.0, 1.0, &mut x, Tolerance::default());
        assert!(r.is_err());
        assert!(x[0].is_finite());
    }
}
