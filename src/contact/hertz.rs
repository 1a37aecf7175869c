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
        let c = super::numeric::cbrt(3.0 * n / (4.0 * e_star * self.curvature_sum));
        let (a, b) = (self.m_x * c, self.m_y * c);
        HertzContact { a, b, approach: self.approach_factor * n / (e_star * c), max_pressure: 1.5 * n / (std::f64::consts::PI * a * b) }
    }

    /// The contact's stiffness K in Hertz's law N = K·δ^{3/2} (N/m^{3/2})
    /// for contact modulus `e_star` (Pa): from δ = factor·N/(E*·c) and
    /// c³ = 3N/(4E*(A+B)), K = (E*/factor)·√(3/(4·factor·(A+B))) — a
    /// square root where [`HertzShape::load`] needs a cube root. Zero for a
    /// degenerate shape or modulus.
    pub fn stiffness(&self, e_star: f64) -> f64 {
        let k = (e_star / self.approach_factor) * (3.0 / (4.0 * self.approach_factor * self.curvature_sum)).sqrt();
        if k.is_finite() && k > 0.0 { k } else { 0.0 }
    }

    /// The loaded contact at approach `delta` (m) instead of at a load: c =
    /// √(3δ/(4·factor·(A+B))), N = 4E*(A+B)c³/3 (the inverse of
    /// [`HertzShape::load`], without a cube root). Returns the contact and
    /// its normal force N; a zero patch and N = 0 for δ ≤ 0.
    pub fn at_approach(&self, delta: f64, e_star: f64) -> (HertzContact, f64) {
        let zero = HertzContact { a: 0.0, b: 0.0, approach: 0.0, max_pressure: 0.0 };
        if !(delta > 0.0 && e_star > 0.0 && delta.is_finite() && e_star.is_finite()) {
            return (zero, 0.0);
        }
        let c = (3.0 * delta / (4.0 * self.approach_factor * self.curvature_sum)).sqrt();
        let n = 4.0 * e_star * self.curvature_sum * c * c * c / 3.0;
        let (a, b) = (self.m_x * c, self.m_y * c);
        (HertzContact { a, b, approach: delta, max_pressure: 1.5 * n / (std::f64::consts::PI * a * b) }, n)
    }
}

/// Solves `((1/β²)E − K)/(K − E) = ratio` (ratio ≥ 1) for β = minor/major.
///
/// The left side f(β) decreases from ∞ (β → 0) to 1 (β = 1), and ln f is
/// nearly linear in ln β, so the root of g(u) = ln f(eᵘ) − ln ratio is found
/// by the Illinois variant of regula falsi on u = ln β in [ln 1e-8, 0],
/// started from the classical estimate β ≈ ratio^(−2/3): about six
/// evaluations of the elliptic integrals to full precision, where bisection
/// took fifty (the table reader computes a shape per row and point, so this
/// is most of an FMU's instantiation).
fn minor_over_major(ratio: f64) -> f64 {
    if !(ratio > 1.0 + 1e-13) {
        return 1.0;
    }
    let target = ratio.ln();
    let g = |u: f64| {
        let beta = u.exp();
        let m = 1.0 - beta * beta;
        let (k, e) = elliptic::complete(m);
        ((e / (beta * beta) - k) / elliptic::k_minus_e(m)).ln() - target
    };
    // g > 0 at the small end unless the ratio is beyond it; g(0) = −ln ratio
    // (f(1) = 1 in the limit; not evaluated: K − E vanishes there).
    let (mut a, mut b) = (1e-8_f64.ln(), 0.0_f64);
    let mut ga = g(a);
    if !(ga > 0.0) {
        return a.exp();
    }
    let mut gb = -target;
    let guess = (-2.0 / 3.0 * target).clamp(a, b);
    if guess > a && guess < b {
        let g0 = g(guess);
        if g0 > 0.0 {
            (a, ga) = (guess, g0);
        } else {
            (b, gb) = (guess, g0);
        }
    }
    let mut side = 0;
    let mut u = 0.5 * (a + b);
    for _ in 0..100 {
        if b - a <= 1e-15 {
            break;
        }
        u = (a * gb - b * ga) / (gb - ga);
        if !(u > a && u < b) {
            u = 0.5 * (a + b);
        }
        let gu = g(u);
        if !gu.is_finite() || gu.abs() <= 1e-16 {
            break;
        }
        if gu > 0.0 {
            (a, ga) = (u, gu);
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        } else {
            (b, gb) = (u, gu);
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        }
    }
    u.exp()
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

#[cfg(test)]
mod tests {
    use super::*;

    /// `stiffness` and `at_approach` against `load` (the cube-root form,
    /// Hertz's δ ∝ N^{2/3}): N = K·δ^{3/2} at the approach `load` gives,
    /// and `at_approach` of that approach returns the load and semi-axes.
    #[test]
    fn the_approach_form_inverts_the_load_form() {
        let e_star = 1.15e11;
        for (kx, ky) in [(2.2, 2.2), (2.17, 0.4), (2.4, 30.0), (0.05, 2.1)] {
            let shape = HertzShape::from_curvatures(kx, ky).unwrap();
            let k = shape.stiffness(e_star);
            for n in [1.0, 5e3, 6.5e4, 2.4e5] {
                let by_load = shape.load(n, e_star);
                let rel = |a: f64, b: f64| ((a - b) / b).abs();
                assert!(rel(k * by_load.approach.powf(1.5), n) < 1e-12, "K·δ^1.5 at {kx}, {ky}, {n} N");
                let (c, m) = shape.at_approach(by_load.approach, e_star);
                assert!(rel(m, n) < 1e-12 && rel(c.a, by_load.a) < 1e-12 && rel(c.b, by_load.b) < 1e-12, "{c:?} {by_load:?}");
                assert!(rel(c.max_pressure, by_load.max_pressure) < 1e-12);
            }
        }
        let shape = HertzShape::from_curvatures(2.0, 3.0).unwrap();
        assert_eq!(shape.at_approach(0.0, e_star).1, 0.0);
        assert_eq!(shape.at_approach(-1e-6, e_star).0.a, 0.0);
        assert_eq!(shape.at_approach(f64::NAN, e_star).1, 0.0);
    }

    /// The previous solver, bisection in ln β to 1e-15, kept as the
    /// reference.
    fn by_bisection(ratio: f64) -> f64 {
        let f = |beta: f64| {
            let m = 1.0 - beta * beta;
            let (k, e) = elliptic::complete(m);
            (e / (beta * beta) - k) / elliptic::k_minus_e(m)
        };
        let (mut lo, mut hi) = (1e-8_f64.ln(), 0.0_f64);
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

    #[test]
    fn regula_falsi_agrees_with_bisection() {
        let mut ratios: Vec<f64> = (0..=600).map(|i| 10f64.powf(i as f64 * 12.0 / 600.0)).collect();
        ratios.extend([1.0 + 2e-13, 1.0 + 1e-9, 1.0001, 1.5, 2.0, 3.3, 1e11, 9.99e11]);
        for r in ratios {
            if !(r > 1.0 + 1e-13) {
                continue;
            }
            let (new, old) = (minor_over_major(r), by_bisection(r));
            let resid = |beta: f64| {
                let m = 1.0 - beta * beta;
                let (k, e) = elliptic::complete(m);
                ((e / (beta * beta) - k) / elliptic::k_minus_e(m)) / r - 1.0
            };
            // Where f is flat in β (large ratios: d ln f / d ln β falls to
            // 1e-2 and below) the rounding of f moves the root by 1e-13 …
            // 1e-11 relative: the test is that the equation holds as well
            // as it does at the old root; the roots themselves must agree
            // to 1e-12 where the problem is well conditioned (ratios up to
            // 1e4, beyond any wheel–rail contact's).
            // (f itself is evaluated to a few 1e-15 at large ratios: K, E
            // from the AGM and their difference.)
            if r < 1.0 + 1e-6 {
                // Next to the circle K − E vanishes and f is 0/0 at β = 1,
                // which either solver may return: β within 1e-6 of 1.
                assert!((new - 1.0).abs() < 1e-6 && (old - 1.0).abs() < 1e-6, "ratio {r}: {new} against {old}");
                continue;
            }
            assert!(
                resid(new).abs() <= resid(old).abs().max(16.0 * f64::EPSILON),
                "ratio {r}: residual {:e} against {:e}",
                resid(new),
                resid(old)
            );
            if r <= 1e4 {
                assert!((new / old - 1.0).abs() < 1e-12, "ratio {r}: {new} against {old}");
            }
        }
        assert_eq!(minor_over_major(1.0), 1.0);
    }
}
