//! The nonlinear model linearised about its equilibrium on straight track:
//! the Jacobian of the right-hand side by central differences, its
//! eigenvalues, and the speed at which the equilibrium loses stability
//! (the Hopf bifurcation speed V_B of the model in use — with profiles that
//! of the contact table at the centre, not of the vehicle file's linear
//! parameters λ, δ0, ε, f11…).
//!
//! On the linearised (coned) geometry with the linear creep law the
//! Jacobian is that of [`LinearModel`](crate::dynamics::LinearModel) up to
//! the spin-creep terms f33 that the linear model omits; with a saturating
//! law it is the same (every law is linear for small creepages). With
//! profiles the contact table is piecewise linear: a central difference of
//! half-width [`STEP`] below the grid step gives the mean of the two slopes
//! at the centre, which for the symmetric functions of a symmetric
//! wheelset is the tangent.

use super::{Inputs, NonlinearModel, WheelsetInput};
use crate::dynamics::eigen::matrix_eigenvalues;
use nalgebra::{Complex, DMatrix};

/// Half-width of the central differences, in the state's units (m, rad,
/// m/s, rad/s): small against every table step and creepage scale.
pub const STEP: f64 = 1e-7;

/// The Jacobian ∂ẋ/∂x of `model` at the state `x` (central differences).
pub fn jacobian(model: &NonlinearModel, x: &[f64], input: &Inputs) -> DMatrix<f64> {
    let n = model.n_states();
    let mut j = DMatrix::zeros(n, n);
    let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    for c in 0..n {
        let h = STEP * (1.0 + x[c].abs());
        xp[c] = x[c] + h;
        xm[c] = x[c] - h;
        model.rhs(&xp, input, &mut fp);
        model.rhs(&xm, input, &mut fm);
        for r in 0..n {
            j[(r, c)] = (fp[r] - fm[r]) / (2.0 * h);
        }
        xp[c] = x[c];
        xm[c] = x[c];
    }
    j
}

/// The Jacobian at the central equilibrium (all states zero) on straight,
/// level track at `speed` with friction `mu`.
pub fn central_jacobian(model: &NonlinearModel, speed: f64, mu: f64) -> DMatrix<f64> {
    let ws = vec![WheelsetInput::default(); model.wheelset_count()];
    let x = vec![0.0; model.n_states()];
    jacobian(model, &x, &Inputs { speed, mu, wheelsets: &ws, actuators: &[] })
}

/// Eigenvalues (1/s) of the central equilibrium at `speed`.
pub fn central_eigenvalues(model: &NonlinearModel, speed: f64, mu: f64) -> Vec<Complex<f64>> {
    matrix_eigenvalues(&central_jacobian(model, speed, mu))
}

/// The least damped oscillatory eigenvalue (largest real part among those
/// with a non-zero imaginary part) at `speed`; None if there is none or
/// the eigenvalues are not finite.
pub fn least_damped_oscillation(model: &NonlinearModel, speed: f64, mu: f64) -> Option<Complex<f64>> {
    central_eigenvalues(model, speed, mu)
        .into_iter()
        .filter(|e| e.re.is_finite() && e.im.is_finite() && e.im > 1e-6 * e.norm().max(1e-9))
        .max_by(|a, b| a.re.total_cmp(&b.re))
}

/// True when every eigenvalue of the central equilibrium at `speed` has a
/// negative real part (the equilibrium is asymptotically stable; a motion
/// started near it decays). None when the eigenvalues are not finite.
pub fn centre_is_stable(model: &NonlinearModel, speed: f64, mu: f64) -> Option<bool> {
    let ev = central_eigenvalues(model, speed, mu);
    if ev.iter().any(|e| !e.re.is_finite()) {
        return None;
    }
    // Rigid-body-like roots at exactly zero (none in this model: every
    // coordinate is tied to the track) would count as not stable.
    Some(ev.iter().all(|e| e.re < 0.0))
}

/// The loss of stability of the central equilibrium between two speeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hopf {
    /// The speed, m/s (to `tolerance` of [`hopf_speed`]).
    pub speed: f64,
    /// The crossing eigenvalue's frequency there, Hz.
    pub frequency_hz: f64,
}

/// The lowest speed in `[v_lo, v_hi]` at which an oscillatory eigenvalue of
/// the central equilibrium crosses into the right half-plane (scanned in
/// steps of `scan` m/s, then bisected to `tolerance` m/s). None if the
/// equilibrium is stable over the whole range (or already unstable at
/// `v_lo`, which is reported as `v_lo`).
pub fn hopf_speed(model: &NonlinearModel, mu: f64, v_lo: f64, v_hi: f64, scan: f64, tolerance: f64) -> Option<Hopf> {
    let growth = |v: f64| least_damped_oscillation(model, v, mu).map(|e| e.re);
    if !(v_lo > 0.0 && v_hi > v_lo && scan > 0.0 && tolerance > 0.0) {
        return None;
    }
    let mut a = v_lo;
    if growth(a)? >= 0.0 {
        let f = least_damped_oscillation(model, a, mu)?;
        return Some(Hopf { speed: a, frequency_hz: f.im / (2.0 * std::f64::consts::PI) });
    }
    while a < v_hi {
        let b = (a + scan).min(v_hi);
        let gb = growth(b)?;
        if gb >= 0.0 {
            let (mut lo, mut hi) = (a, b);
            while hi - lo > tolerance {
                let m = 0.5 * (lo + hi);
                if growth(m)? >= 0.0 {
                    hi = m;
                } else {
                    lo = m;
                }
            }
            let v = 0.5 * (lo + hi);
            let f = least_damped_oscillation(model, v, mu)?;
            return Some(Hopf { speed: v, frequency_hz: f.im.abs() / (2.0 * std::f64::consts::PI) });
        }
        a = b;
    }
    None
}
