//! Kalker's linear creep coefficients C11, C22, C23, C33 and the creep
//! coefficients f11, f22, f23, f33 (docs/EQUATIONS.md §1).
//!
//! Source of the numbers: J.J. Kalker, *Three-dimensional elastic bodies in
//! rolling contact*, Kluwer 1990, Table E.3 (the same values as Kalker's
//! 1967 thesis, *On the rolling contact of two elastic bodies in the
//! presence of dry friction*, Table 6.4; reproduced e.g. in Garg & Dukkipati,
//! *Dynamics of Railway Vehicle Systems*, 1984, Table 5.1). C11, C22, C23 are
//! those of data/kalker-creep-coefficients.csv, which are also
//! the values of the table in the CONTACT program (Vollebregt & Kalker,
//! routine `linrol`, "Table E.3 of Kalker 1990").
//!
//! **C33 — provenance.** Neither the CSV nor CONTACT carries C33. The C33
//! column below is Kalker's Table E.3 column; it is checked
//! (tests/contact_hertz_kalker.rs) against two public tabulations of it,
//! independent of each other and of this table:
//!
//! 1. the `c33tab` array of the SimRail wheel–rail contact library
//!    (RoccoLiberoGiossi/SimRail, `lib/contact_kalkers_table.py`), all three
//!    ν rounded to two decimals: every entry here rounds to it;
//! 2. the `[g, C11, C22, C23, C33]` contact tables of a vehicle–track
//!    dynamics code (zzh158shallow-tech/JBG_SDITT,
//!    `python/sditt/profiles/geometry.py`), ν = 0.25 to three significant
//!    figures: equal to every entry here; its C11 … C23 are exactly the CSV's.
//!
//! Two further checks: a published cubic fit of C33 in b/a (public Python
//! script `kalkercoefficients(a, b, nu)`) within 1.2 % for 0.2 ≤ b/a ≤ 10,
//! and the slender-strip limit C33 → π²/(16(1−ν)·a/b) approached as a/b
//! decreases. What remains unconfirmed is only the third figure of the
//! ν = 0 and ν = 0.5 entries below 1 on the a > b side (e.g. 0.954, 0.795),
//! which the first source prints to two decimals.
//!
//! Interpolation as the CSV's notes say:
//! linear in g within each branch (`g = a/b` for a ≤ b, `g = b/a` for
//! a > b, the two meeting at g = 1), and in Poisson's ratio by quadratic
//! Lagrange interpolation of 1/C through ν = 0, 0.25, 0.5. Outside the
//! table (g < 0.1) the end row is used (the coefficients are clamped).

use super::error::KalkerError;
use super::spline::segment;

/// Kalker's dimensionless creep coefficients (all zero by default: no creep force).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct CreepCoefficients {
    /// Longitudinal C11.
    pub c11: f64,
    /// Lateral C22.
    pub c22: f64,
    /// Lateral–spin C23.
    pub c23: f64,
    /// Spin C33.
    pub c33: f64,
}

/// One table row: `x` (a/b for a ≤ b, 2 − b/a for a > b) and the four
/// coefficients at ν = 0, 0.25, 0.5.
struct Row {
    x: f64,
    c: [[f64; 3]; 4],
}

macro_rules! row {
    ($x:expr; $a0:expr, $a1:expr, $a2:expr, $b0:expr, $b1:expr, $b2:expr, $c0:expr, $c1:expr, $c2:expr, $d0:expr, $d1:expr, $d2:expr) => {
        Row { x: $x, c: [[$a0, $a1, $a2], [$b0, $b1, $b2], [$c0, $c1, $c2], [$d0, $d1, $d2]] }
    };
}

/// Kalker 1990 Table E.3: C11 (ν = 0, .25, .5), C22, C23, C33.
#[allow(clippy::approx_constant)] // 3.14 is a tabulated C22, not π
const TABLE: [Row; 19] = [
    row!(0.1; 2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731, 6.42, 8.28, 11.7),
    row!(0.2; 2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809, 3.46, 4.27, 5.66),
    row!(0.3; 2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889, 2.49, 2.96, 3.72),
    row!(0.4; 2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977, 2.02, 2.32, 2.77),
    row!(0.5; 2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07, 1.74, 1.93, 2.22),
    row!(0.6; 2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18, 1.56, 1.68, 1.86),
    row!(0.7; 3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.50, 1.60),
    row!(0.8; 3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40, 1.34, 1.37, 1.42),
    row!(0.9; 3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.27, 1.27),
    row!(1.0; 3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16),
    row!(1.1; 3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.11, 1.06),
    row!(1.2; 3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.10, 1.04, 0.954),
    row!(1.3; 3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, 0.965, 0.852),
    row!(1.4; 4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50, 1.01, 0.892, 0.751),
    row!(1.5; 4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96, 0.958, 0.819, 0.650),
    row!(1.6; 4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70, 0.912, 0.747, 0.549),
    row!(1.7; 5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01, 0.868, 0.674, 0.446),
    row!(1.8; 6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, 0.828, 0.601, 0.341),
    row!(1.9; 10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, 0.795, 0.526, 0.228),
];

/// The table abscissa for semi-axes a (rolling direction) and b (lateral):
/// `a/b` when a ≤ b, `2 − b/a` when a > b; clamped to the table [0.1, 1.9].
fn abscissa(a: f64, b: f64) -> f64 {
    let x = if a <= b { a / b } else { 2.0 - b / a };
    x.clamp(0.1, 1.9)
}

/// Kalker's coefficients for semi-axes `a` (rolling direction) and `b`
/// (lateral), m, and Poisson's ratio `nu` (0 ≤ ν ≤ 0.5).
///
/// ```
/// let c = railfmu::contact::kalker::coefficients(1.0, 1.0, 0.25).unwrap();
/// assert_eq!(c.c11, 4.12); // the circle, Kalker 1990 Table E.3
/// ```
pub fn coefficients(a: f64, b: f64, nu: f64) -> Result<CreepCoefficients, KalkerError> {
    if !(a > 0.0 && b > 0.0 && a.is_finite() && b.is_finite()) {
        return Err(KalkerError::InvalidSemiAxes { a, b });
    }
    if !(0.0..=0.5).contains(&nu) {
        return Err(KalkerError::PoissonOutOfRange(nu));
    }
    let x = abscissa(a, b);
    let t = &TABLE;
    let i = segment(t, |r| r.x <= x);
    let (r0, r1) = (&t[i], &t[i + 1]);
    let w = ((x - r0.x) / (r1.x - r0.x)).clamp(0.0, 1.0);
    let at = |k: usize| {
        let c0 = in_nu(r0.c[k], nu);
        let c1 = in_nu(r1.c[k], nu);
        c0 + (c1 - c0) * w
    };
    Ok(CreepCoefficients { c11: at(0), c22: at(1), c23: at(2), c33: at(3) })
}

/// Kalker's table evaluated at one Poisson's ratio: [`coefficients`] without
/// the interpolation in ν on every call (a model's ν is fixed), with the
/// same results to the last bit.
#[derive(Debug, Clone, PartialEq)]
pub struct KalkerAtPoisson {
    poisson: f64,
    rows: [(f64, [f64; 4]); 19],
}

impl KalkerAtPoisson {
    /// The table at `nu` (0 ≤ ν ≤ 0.5).
    pub fn new(nu: f64) -> Result<Self, KalkerError> {
        if !(0.0..=0.5).contains(&nu) {
            return Err(KalkerError::PoissonOutOfRange(nu));
        }
        let mut rows = [(0.0, [0.0; 4]); 19];
        for (row, r) in rows.iter_mut().zip(TABLE.iter()) {
            *row = (r.x, [in_nu(r.c[0], nu), in_nu(r.c[1], nu), in_nu(r.c[2], nu), in_nu(r.c[3], nu)]);
        }
        Ok(Self { poisson: nu, rows })
    }

    /// Poisson's ratio of the table.
    pub fn poisson(&self) -> f64 {
        self.poisson
    }

    /// The coefficients for semi-axes a (rolling direction) and b, equal to
    /// `coefficients(a, b, self.poisson())`.
    pub fn coefficients(&self, a: f64, b: f64) -> Result<CreepCoefficients, KalkerError> {
        if !(a > 0.0 && b > 0.0 && a.is_finite() && b.is_finite()) {
            return Err(KalkerError::InvalidSemiAxes { a, b });
        }
        let x = abscissa(a, b);
        let t = &self.rows;
        let i = uniform_segment(t, x);
        let (r0, r1) = (&t[i], &t[i + 1]);
        let w = ((x - r0.0) / (r1.0 - r0.0)).clamp(0.0, 1.0);
        let at = |k: usize| r0.1[k] + (r1.1[k] - r0.1[k]) * w;
        Ok(CreepCoefficients { c11: at(0), c22: at(1), c23: at(2), c33: at(3) })
    }
}

/// The segment of the table rows `t` holding `x` (clamped to the table),
/// as [`segment`] finds it, but from the rows' uniform spacing of 0.1: a
/// guess by division, moved to the right row by at most a step either way
/// (rounding), instead of a binary search on every call.
#[inline]
fn uniform_segment(t: &[(f64, [f64; 4]); 19], x: f64) -> usize {
    let last = t.len() - 2;
    let guess = ((x - t[0].0) * 10.0).floor();
    let mut i = if guess >= 0.0 { (guess as usize).min(last) } else { 0 };
    while i < last && t[i + 1].0 <= x {
        i += 1;
    }
    while i > 0 && t[i].0 > x {
        i -= 1;
    }
    i
}

/// Quadratic Lagrange interpolation of 1/C through ν = 0, 0.25, 0.5.
fn in_nu(c: [f64; 3], nu: f64) -> f64 {
    let (n0, n1, n2) = (0.0, 0.25, 0.5);
    let l0 = (nu - n1) * (nu - n2) / ((n0 - n1) * (n0 - n2));
    let l1 = (nu - n0) * (nu - n2) / ((n1 - n0) * (n1 - n2));
    let l2 = (nu - n0) * (nu - n1) / ((n2 - n0) * (n2 - n1));
    // At a node the other two weights vanish exactly: return C itself.
    if l1 == 0.0 && l2 == 0.0 {
        return c[0];
    }
    if l0 == 0.0 && l2 == 0.0 {
        return c[1];
    }
    if l0 == 0.0 && l1 == 0.0 {
        return c[2];
    }
    1.0 / (l0 / c[0] + l1 / c[1] + l2 / c[2])
}

/// A contact patch with its material: everything a creep law needs besides
/// the creepages.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ContactPatch {
    /// Semi-axis in the rolling direction, m.
    pub a: f64,
    /// Lateral semi-axis, m.
    pub b: f64,
    /// Shear modulus G, Pa.
    pub shear_modulus: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
    /// Kalker's coefficients for a/b and ν.
    pub coefficients: CreepCoefficients,
}

impl ContactPatch {
    /// A patch with Kalker's coefficients looked up for a, b and ν.
    pub fn new(a: f64, b: f64, shear_modulus: f64, poisson: f64) -> Result<Self, KalkerError> {
        Ok(Self { a, b, shear_modulus, poisson, coefficients: coefficients(a, b, poisson)? })
    }

    /// f11 = G·a·b·C11, N.
    pub fn f11(&self) -> f64 {
        self.shear_modulus * self.a * self.b * self.coefficients.c11
    }

    /// f22 = G·a·b·C22, N.
    pub fn f22(&self) -> f64 {
        self.shear_modulus * self.a * self.b * self.coefficients.c22
    }

    /// f23 = G·(ab)^1.5·C23, N·m.
    pub fn f23(&self) -> f64 {
        self.shear_modulus * (self.a * self.b) * (self.a * self.b).sqrt() * self.coefficients.c23
    }

    /// f33 = G·(ab)²·C33, N·m².
    pub fn f33(&self) -> f64 {
        self.shear_modulus * (self.a * self.b).powi(2) * self.coefficients.c33
    }
}

#[cfg(test)]
mod segment_tests {
    use super::*;

    /// The direct index finds the rows the binary search finds, at the
    /// nodes, just beside them and between, and beyond both ends.
    #[test]
    fn uniform_segment_equals_the_binary_search() {
        let k = KalkerAtPoisson::new(0.28).unwrap();
        let t = &k.rows;
        let mut xs: Vec<f64> = (0..=2000).map(|i| 0.05 + i as f64 * 1.9 / 2000.0).collect();
        for r in t.iter() {
            xs.extend([r.0, r.0.next_up(), r.0.next_down()]);
        }
        xs.extend([-1.0, 0.0, 1.9, 2.5, f64::MIN_POSITIVE]);
        for x in xs {
            assert_eq!(uniform_segment(t, x), segment(t, |r| r.0 <= x), "x = {x}");
        }
    }
}
