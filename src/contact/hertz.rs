//! Hertz theory of elastic contact between two bodies of the same material
//! (Hertz 1882; Johnson, *Contact Mechanics*, 1985, §4.2, eqs 3.60–3.64).
//!
//! With relative principal curvatures `A = ½k_x`, `B = ½k_y` (k the sums of
//! both bodies' principal curvatures in the rolling direction x and the
//! lateral direction y), the ellipse's eccentricity e follows from
//! `B/A = ((a/b)²E(e) − K(e)) / (K(e) − E(e))` (a the semi-axis along the
//! smaller curvature), solved by bisection with complete elliptic integrals
//! from the arithmetic–geometric mean — no tabulated m–n values. Then
//! `a³ = 3N(K − E)/(2π e² E* A)`, `b = a√(1 − e²)` and the approach
//! `δ = 3NK/(2π a E*)`, with the contact modulus `E* = E/(2(1 − ν²))`.

use super::elliptic;
use super::error::HertzError;

/// The contact modulus `E* = E / (2(1 − ν²))` of two bodies of Young's
/// modulus `e` (Pa) and Poisson's ratio `nu` (Johnson's `1/E* = Σ(1−ν²)/E`).
pub fn contact_modulus(e: f64, nu: f64) -> f64 {
    e / (2.0 * (1.0 - nu * nu))
}

/// The contact modulus from the shear modulus `g` (Pa): `E = 2G(1 + ν)`.
pub fn contact_modulus_from_shear(g: f64, nu: f64) -> f64 {
    contact_modulus(2.0 * g * (1.0 + nu), nu)
}

/// The shape of a Hertz contact, independent of load and material: the
/// classical coefficients so that, with `c = (3N / (4E*(A + B)))^{1/3}`,
/// `a = m_x·c` (rolling direction) and `b = m_y·c` (lateral).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HertzShape {
    /// Coefficient of the semi-axis in the rolling direction (x).
    pub m_x: f64,
    /// Coefficient of the semi-axis in the lateral direction (y).
    pub m_y: f64,
    /// `A + B`, half the sum of all principal curvatures, 1/m.
    pub curvature_sum: f64,
    /// `3K(e) / (2π m_major)`: approach `δ = factor · N / (E*·c)`.
    pub approach_factor: f64,
}

/// Semi-axes and approach of a loaded Hertz contact.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HertzContact {
    /// Semi-axis in the rolling direction, m.
    pub a: f64,
    /// Lateral semi-axis, m.
    pub b: f64,
    /// Approach of distant points of the two bodies, m.
    pub approach: f64,
    /// Maximum pressure `3N/(2πab)`, Pa.
    pub max_pressure: f64,
}

impl HertzShape {
    /// The shape for curvature sums `k_x` (rolling direction) and `k_y`
    /// (lateral), 1/m. Both must be positive (convex contact); a circle when
    /// they are equal.
    pub fn from_curvatures(k_x: f64, k_y: f64) -> Result<Self, HertzError> {
        if !(k_x > 0.0 && k_y > 0.0 && k_x.is_finite() && k_y.is_finite()) {
            return Err(HertzError::NonConvex { longitudinal: k_x, lateral: k_y });
        }
        let (a_c, b_c) = (0.5 * k_x, 0.5 * k_y);
        // The major axis lies along the smaller curvature.
        let (small, large) = if a_c <= b_c { (a_c, b_c) } else { (b_c, a_c) };
        let ratio = large / small;
        if !(ratio <= 1e12) {
            return Err(HertzError::InvalidParameter {
                name: "curvature ratio",
                value: ratio,
                allowed: "at most 1e12 between the principal curvature sums (semi-axis ratio ≥ 1e-8)",
            });
        }
        let beta = minor_over_major(ratio);
        let m = 1.0 - beta * beta;
        let (k, _) = elliptic::complete(m);
        // m_major³ = a³ / c³ = [3N(K−E)/(2π e² E* A_small)] / [3N/(4E*(A+B))]
        let kme = elliptic::k_minus_e(m);
        let sum = a_c + b_c;
        let m_major = if m < 1e-14 { 1.0 } else { (2.0 * kme * sum / (std::f64::consts::PI * m * small)).cbrt() };
        let m_minor = m_major * beta;
        let (m_x, m_y) = if a_c <= b_c { (m_major, m_minor) } else { (m_minor, m_major) };
        Ok(Self { m_x, m_y, curvature_sum: sum, approach_factor: 3.0 * k / (2.0 * std::f64::consts::PI * m_major) })
    }

    /// Semi-axes, approach and peak pressure under normal force `n` (N) for
    /// contact modulus `e_star` (Pa). Zero or negative load gives a zero patch.
    pub fn load(&self, n: f64, e_star: f64) -> HertzContact {
        if !(n > 0.0 && e_star > 0.0 && n.is_finite() && e_star.is_finite()) {
            return HertzContact { a: 0.0, b: 0.0, approach: 0.0, max_pressure: 0.0 };
        }
        let c = (3.0 * n / (4.0 * e_star * self.curvature_sum)).cbrt();
        let (a, b) = (self.m_x * c, self.m_y * c);
        HertzContact { a, b, approach: self.approach_factor * n / (e_star * c), max_pressure: 1.5 * n / (std::f64::consts::PI * a * b) }
    }
}

/// Solves `((1/β²)E − K)/(K − E) = ratio` (ratio ≥ 1) for β = minor/major.
fn minor_over_major(ratio: f64) -> f64 {
    if !(ratio > 1.0 + 1e-13) {
        return 1.0;
    }
    let f = |beta: f64| {
        let m = 1.0 - beta * beta;
        let (k, e) = elliptic::complete(m);
        (e / (beta * beta) - k) / elliptic::k_minus_e(m)
    };
    // f decreases from ∞ (β → 0) to 1 (β → 1); bisect in log β.
    let (mut lo, mut hi) = (1e-8_f64.ln(), 0.0_f64);
    if f(lo.exp()) < ratio {
        return lo.exp();
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid.exp()) > ratio {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    (0.5 * (lo + hi)).exp()
}

/// Hertz contact of principal curvature sums `k_x`, `k_y` (1/m) under normal
/// force `n` (N) for Young's modulus `e` (Pa) and Poisson's ratio `nu`.
///
/// ```
/// use railfmu::contact::hertz;
/// // Wheel r = 0.46 m on a rail crown R = 0.3 m, 10 kN, steel.
/// let c = hertz::hertz(1.0 / 0.46, 1.0 / 0.3, 10e3, 210e9, 0.28).unwrap();
/// assert!(c.a > 3e-3 && c.a < 5e-3 && c.b < c.a);
/// ```
pub fn hertz(k_x: f64, k_y: f64, n: f64, e: f64, nu: f64) -> Result<HertzContact, HertzError> {
    let bad = |name, value, allowed| Err(HertzError::InvalidParameter { name, value, allowed });
    if !(n >= 0.0 && n.is_finite()) {
        return bad("normal force", n, "N ≥ 0");
    }
    if !(e > 0.0 && e.is_finite()) {
        return bad("Young's modulus", e, "E > 0");
    }
    if !(nu > -1.0 && nu < 0.5 + 1e-12) {
        return bad("Poisson's ratio", nu, "−1 < ν ≤ 0.5");
    }
    let contact = HertzShape::from_curvatures(k_x, k_y)?.load(n, contact_modulus(e, nu));
    let finite = [contact.a, contact.b, contact.approach, contact.max_pressure].iter().all(|v| v.is_finite());
    if !finite {
        // Extreme ratios of load to curvature (for example 1e240 N on
        // curvatures of 1e-86 1/m) put the semi-axes beyond f64.
        return bad("normal force", n, "N small enough against the curvatures for a finite patch (semi-axes and pressure overflow f64)");
    }
    Ok(contact)
}
