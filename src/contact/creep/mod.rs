//! Creep force laws: tangential forces and spin moment of one contact from
//! its creepages, normal load and friction coefficient.
//!
//! Sign convention (docs/EQUATIONS.md §2): forces act on the wheel and oppose the
//! creepages; the linear law is `Fx = −f11·ξx`, `Fy = −f22·ξy − f23·ω`,
//! `Mz = f23·ξy − f33·ω`. Every law returns [`CreepForces`] with the
//! adhesion utilisation `|F|/(μN)`. All laws are plain functions of plain
//! data, allocation free (FASTSIM sweeps its grid strip by strip), and never
//! panic: a non-positive or non-finite load, patch or friction coefficient
//! gives zero forces, and creepages beyond |ξ| = 1e6 or |ω| = 1e9 rad/m are
//! clamped to those values (deep in full slip) so that nothing overflows.
//!
//! ```
//! use railfmu::contact::creep::{CreepInput, CreepLaw};
//! use railfmu::contact::kalker::ContactPatch;
//! let patch = ContactPatch::new(6e-3, 4e-3, 82e9, 0.28).unwrap();
//! let law: CreepLaw = "shen-hedrick-elkins".parse().unwrap();
//! let f = law.forces(&patch, &CreepInput { xi_x: 1e-3, normal_force: 50e3, mu: 0.3, ..Default::default() });
//! assert!(f.fx < 0.0 && f.utilisation <= 1.0);
//! ```

mod fastsim;
mod linear;
mod polach;
mod she;

pub use fastsim::{FastsimGrid, fastsim};
pub use linear::linear;
pub use polach::{PolachParams, polach};
pub use she::shen_hedrick_elkins;

use super::kalker::ContactPatch;

/// Creepages, load and friction of one contact.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct CreepInput {
    /// Longitudinal creepage ξx (dimensionless).
    pub xi_x: f64,
    /// Lateral creepage ξy (dimensionless).
    pub xi_y: f64,
    /// Spin creepage ω, rad/m.
    pub spin: f64,
    /// Normal force N, N.
    pub normal_force: f64,
    /// Coefficient of friction μ.
    pub mu: f64,
    /// Rolling speed V, m/s (only Polach's falling friction uses it).
    pub speed: f64,
}

/// Creep forces on the wheel and the adhesion utilisation.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct CreepForces {
    /// Longitudinal force, N.
    pub fx: f64,
    /// Lateral force, N.
    pub fy: f64,
    /// Spin moment about the contact normal, N·m.
    pub mz: f64,
    /// `sqrt(Fx² + Fy²)/(μN)` (0 when μN = 0).
    pub utilisation: f64,
}

/// `√(x² + y²)`: the plain formula where the sum of squares can neither
/// overflow nor underflow (every force and creepage of a running vehicle),
/// `hypot` (slower, exact for any input) otherwise and for non-finite
/// values. The two agree to within an ulp or so.
#[inline]
pub(crate) fn norm(x: f64, y: f64) -> f64 {
    let s = x * x + y * y;
    if s > 1e-290 && s < 1e290 { s.sqrt() } else { x.hypot(y) }
}

impl CreepForces {
    /// Builds the result and its utilisation.
    pub(crate) fn new(fx: f64, fy: f64, mz: f64, mu_n: f64) -> Self {
        let f = norm(fx, fy);
        Self { fx, fy, mz, utilisation: if mu_n > 0.0 { f / mu_n } else { 0.0 } }
    }
}

/// A creep force law, chosen by name (`linear`, `shen-hedrick-elkins`,
/// `polach`, `fastsim`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum CreepLaw {
    /// Kalker's linear theory (unbounded by definition).
    Linear,
    /// Johnson–Vermeulen saturation of the linear forces as used by Shen,
    /// Hedrick & Elkins (1983).
    ShenHedrickElkins,
    /// Polach's method (1999/2000), with the 2005 extension parameters.
    Polach(PolachParams),
    /// Kalker's FASTSIM (1982) on a grid.
    Fastsim(FastsimGrid),
}

/// The names `FromStr` accepts.
pub const LAW_NAMES: [&str; 4] = ["linear", "shen-hedrick-elkins", "polach", "fastsim"];

/// An unknown creep-law name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown creep law `{0}`: allowed are linear, shen-hedrick-elkins, polach, fastsim")]
pub struct UnknownLaw(pub String);

impl std::str::FromStr for CreepLaw {
    type Err = UnknownLaw;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "linear" | "kalker" => Ok(Self::Linear),
            "shen-hedrick-elkins" | "she" | "johnson-vermeulen" => Ok(Self::ShenHedrickElkins),
            "polach" => Ok(Self::Polach(PolachParams::default())),
            "fastsim" => Ok(Self::Fastsim(FastsimGrid::default())),
            _ => Err(UnknownLaw(s.to_string())),
        }
    }
}

impl std::fmt::Display for CreepLaw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Linear => "linear",
            Self::ShenHedrickElkins => "shen-hedrick-elkins",
            Self::Polach(_) => "polach",
            Self::Fastsim(_) => "fastsim",
        })
    }
}

impl CreepLaw {
    /// Creep forces of `patch` under `input`.
    #[inline]
    pub fn forces(&self, patch: &ContactPatch, input: &CreepInput) -> CreepForces {
        if !valid(patch, input) {
            return CreepForces::default();
        }
        let input = &clamped(input);
        match self {
            Self::Linear => linear(patch, input),
            Self::ShenHedrickElkins => shen_hedrick_elkins(patch, input),
            Self::Polach(p) => polach(patch, input, p),
            Self::Fastsim(g) => fastsim(patch, input, g),
        }
    }
}

/// Inputs every law can work with; anything else gives zero forces.
pub(crate) fn valid(p: &ContactPatch, i: &CreepInput) -> bool {
    let finite = [i.xi_x, i.xi_y, i.spin, i.normal_force, i.mu, i.speed, p.a, p.b, p.shear_modulus].iter().all(|v| v.is_finite());
    let c = p.coefficients;
    finite
        && i.normal_force > 0.0
        && i.mu >= 0.0
        && p.a > 0.0
        && p.b > 0.0
        && p.shear_modulus > 0.0
        && [c.c11, c.c22, c.c23, c.c33].iter().all(|v| v.is_finite() && *v > 0.0)
}

/// Largest creepage magnitude passed to a law; larger ones are clamped.
pub const MAX_CREEPAGE: f64 = 1e6;
/// Largest spin creepage magnitude passed to a law, rad/m.
pub const MAX_SPIN: f64 = 1e9;

/// Clamps absurd creepages (far in full slip for every saturating law, and
/// meaningless for the linear one) so that no law overflows.
fn clamped(i: &CreepInput) -> CreepInput {
    CreepInput {
        xi_x: i.xi_x.clamp(-MAX_CREEPAGE, MAX_CREEPAGE),
        xi_y: i.xi_y.clamp(-MAX_CREEPAGE, MAX_CREEPAGE),
        spin: i.spin.clamp(-MAX_SPIN, MAX_SPIN),
        ..*i
    }
}

/// Scales forces whose resultant exceeds μN back onto the friction limit.
#[inline]
pub(crate) fn limit(fx: f64, fy: f64, mz: f64, mu_n: f64) -> CreepForces {
    let f = norm(fx, fy);
    if f > mu_n && f > 0.0 {
        let s = mu_n / f;
        CreepForces::new(fx * s, fy * s, mz * s, mu_n)
    } else {
        CreepForces::new(fx, fy, mz, mu_n)
    }
}

#[cfg(test)]
mod norm_tests {
    use super::norm;

    /// Within two units in the last place of `hypot` over twenty decades,
    /// and equal to it where the squares would overflow or underflow.
    #[test]
    fn norm_agrees_with_hypot() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..100_000 {
            let x = (next() - 0.5) * 10f64.powf(next() * 20.0 - 10.0);
            let y = (next() - 0.5) * 10f64.powf(next() * 20.0 - 10.0);
            let (a, b) = (norm(x, y), x.hypot(y));
            assert!((a - b).abs() <= 2.0 * f64::EPSILON * b, "{x} {y}: {a} vs {b}");
        }
        for (x, y) in [(1e200, 1e200), (1e-200, 3e-200), (f64::MAX, 1.0), (0.0, 0.0), (f64::INFINITY, 1.0), (f64::NAN, 1.0)] {
            let (a, b) = (norm(x, y), x.hypot(y));
            assert!(a == b || (a.is_nan() && b.is_nan()), "{x} {y}: {a} vs {b}");
        }
    }
}
