//! Polach's method for creep forces with spin (O. Polach, "A fast wheel–rail
//! forces calculation computer code", VSD 33 Suppl. (1999) 728–739; and
//! "Creep forces in simulations of traction vehicles running on adhesion
//! limit", Wear 258 (2005) 992–1000, for the reduction factors kA, kS and
//! the falling friction μ = μ0[(1 − A)e^{−Bw} + A]).
//!
//! * Creepage part: `F = (2μN/π)(kA·ε/(1 + (kA·ε)²) + arctan(kS·ε))` with the
//!   gradient of the tangential stress `ε = (1/4)·G·π·a·b·c_jj·s_C/(μN)`,
//!   `c_jj = sqrt((C11·ξx/s_C)² + (C22·ξyC/s_C)²)`, acting against the
//!   creepage: `Fx = −F·ξx/s_C`, `Fy = −F·ξy/s_C`.
//! * Spin: the lateral creepage is replaced by `ξyC = ξy + ω·a` where that
//!   is larger in magnitude, `s_C = sqrt(ξx² + ξyC²)`, and the spin's own
//!   lateral force is `F_yS = −(9/16)·a·μN·K_M·[1 + 6.3(1 − e^{−a/b})]·ω/s_C`
//!   with `K_M = (1/3)(1 − δ²)^{3/2} − |ε_M|·(δ³/3 − δ²/2 + 1/6)` (≥ 0),
//!   `δ = (ε_M² − 1)/(ε_M² + 1)` and
//!   `ε_M = (8/3)·G·b·sqrt(ab)·C23·s_C / (μN·[1 + 6.3(1 − e^{−a/b})])`.
//!   For small spin `F_yS → −f23·ω`, the linear theory's spin force (this
//!   limit fixes the sign convention of `K_M`).
//! * Polach gives no spin moment; Mz is the linear one scaled by the
//!   ratio of the resultant force to the linear resultant.
//! * The sum of the creepage and spin parts can exceed μN for large spin; it
//!   is then scaled back onto the friction limit.

use super::{CreepForces, CreepInput, limit, linear};
use crate::contact::kalker::ContactPatch;

/// Parameters of Polach's 2005 extension; the default (kA = kS = 1, no
/// falling friction) is the 1999 method.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PolachParams {
    /// Reduction factor in the area of adhesion, kA (0 < kA ≤ 1).
    pub k_a: f64,
    /// Reduction factor in the area of slip, kS (0 < kS ≤ kA).
    pub k_s: f64,
    /// Ratio A = μ∞/μ0 of friction at infinite and zero slip velocity (1: none).
    pub friction_ratio: f64,
    /// Exponential decay B of friction with slip velocity, s/m.
    pub friction_decay: f64,
}

impl Default for PolachParams {
    fn default() -> Self {
        Self { k_a: 1.0, k_s: 1.0, friction_ratio: 1.0, friction_decay: 0.0 }
    }
}

/// Polach's K_M(ε_M) ≥ 0: `(2/3)ε` for small ε, `2/(3ε³)` for large ε.
fn spin_factor(eps_m: f64) -> f64 {
    let e = eps_m.abs();
    if e > 1e4 {
        return 2.0 / (3.0 * e * e * e);
    }
    let d = 1.0 - 2.0 / (e * e + 1.0); // (ε² − 1)/(ε² + 1)
    (1.0 / 3.0 * (1.0 - d * d).max(0.0).powf(1.5) - e * (d * d * d / 3.0 - d * d / 2.0 + 1.0 / 6.0)).max(0.0)
}

/// Polach's creep forces for `patch` under `input` with `params`.
pub fn polach(patch: &ContactPatch, input: &CreepInput, params: &PolachParams) -> CreepForces {
    let (a, b, g) = (patch.a, patch.b, patch.shear_modulus);
    let c = patch.coefficients;
    let (xi_x, xi_y, spin) = (input.xi_x, input.xi_y, input.spin);
    let n = input.normal_force;
    let k_a = params.k_a.clamp(1e-6, 1.0);
    let k_s = params.k_s.clamp(1e-6, k_a);
    // Lateral creepage including spin where that increases it.
    let xi_yc = if (xi_y + spin * a).abs() > xi_y.abs() { xi_y + spin * a } else { xi_y };
    let s_c = super::norm(xi_x, xi_yc);
    if !(s_c > 0.0) {
        return CreepForces::new(0.0, 0.0, 0.0, input.mu * n);
    }
    // Friction falling with slip velocity w = V·s_C (Polach 2005 eq. 9).
    let w = (input.speed * s_c).abs();
    let a_ratio = params.friction_ratio.clamp(0.0, 1.0);
    let mu = input.mu * ((1.0 - a_ratio) * (-params.friction_decay.max(0.0) * w).exp() + a_ratio);
    let mu_n = mu * n;
    if !(mu_n > 0.0) {
        return CreepForces::new(0.0, 0.0, 0.0, 0.0);
    }
    let pi = std::f64::consts::PI;
    let c_jj = ((c.c11 * xi_x / s_c).powi(2) + (c.c22 * xi_yc / s_c).powi(2)).sqrt();
    let eps = 0.25 * g * pi * a * b * c_jj * s_c / mu_n;
    // x/(1 + x²) written so that it stays finite for huge x (tiny μN).
    let adhesion = |x: f64| if x > 1e8 { 1.0 / x } else { x / (1.0 + x * x) };
    let f = 2.0 * mu_n / pi * (adhesion(k_a * eps) + (k_s * eps).atan());
    let fx = -f * xi_x / s_c;
    let mut fy = -f * xi_y / s_c;
    if spin != 0.0 {
        let shape = 1.0 + 6.3 * (1.0 - (-a / b).exp());
        let eps_m = 8.0 / 3.0 * g * b * (a * b).sqrt() * c.c23 * s_c / (mu_n * shape);
        let k_m = spin_factor(eps_m);
        fy += -9.0 / 16.0 * a * mu_n * k_m * shape * spin / s_c;
    }
    let lin = linear(patch, input);
    let f_lin = super::norm(lin.fx, lin.fy);
    let ratio = if f_lin > 0.0 { super::norm(fx, fy) / f_lin } else { 1.0 };
    limit(fx, fy, lin.mz * ratio, mu_n)
}
