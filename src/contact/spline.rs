//! Cubic smoothing spline z(y) (Reinsch 1967) with continuous curvature.
//!
//! Minimises `Σ (z_i − f(y_i))² + λ ∫ f''(y)² dy` over cubic splines with
//! natural end conditions; `λ = 0` interpolates the points. The result is a
//! C² piecewise cubic, so the profile curvature `f''/(1 + f'²)^{3/2}` is
//! continuous across knots. The pentadiagonal system (Green & Silverman 1994,
//! §2.3.3, the "Reinsch algorithm") is solved by a banded Cholesky factorisation.
//! Evaluation is allocation free (binary search over the knots).

/// A cubic spline in one variable, stored as per-interval polynomial
/// coefficients `z = a + b·t + c·t² + d·t³`, `t = y − y_i`.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    knots: Vec<f64>,
    coef: Vec<[f64; 4]>,
}

/// Value and first two derivatives of a spline at one abscissa.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplinePoint {
    /// f(y).
    pub z: f64,
    /// f'(y).
    pub dz: f64,
    /// f''(y).
    pub ddz: f64,
}

impl SplinePoint {
    /// Signed curvature `f''/(1 + f'²)^{3/2}` of the graph z = f(y), 1/m.
    pub fn curvature(&self) -> f64 {
        self.ddz / (1.0 + self.dz * self.dz).powf(1.5)
    }
}

impl CubicSpline {
    /// Fits a smoothing spline through `(y_i, z_i)`; `y` must be strictly
    /// increasing and hold at least 3 points (checked: returns `None` otherwise,
    /// or when `lambda` is negative or not finite). `lambda` has units of
    /// length³ when y and z are lengths.
    pub fn smoothing(y: &[f64], z: &[f64], lambda: f64) -> Option<Self> {
        let n = y.len();
        if n < 3 || z.len() != n || !(lambda >= 0.0) || !lambda.is_finite() {
            return None;
        }
        if y.windows(2).any(|w| !(w[1] > w[0])) || y.iter().chain(z).any(|v| !v.is_finite()) {
            return None;
        }
        let h: Vec<f64> = y.windows(2).map(|w| w[1] - w[0]).collect();
        let m = n - 2; // interior knots: unknown second derivatives γ_1..γ_{n−2}
        // Q is n×m with column j (interior knot j+1) holding
        // 1/h_j, −1/h_j − 1/h_{j+1}, 1/h_{j+1} in rows j, j+1, j+2.
        let q = |j: usize| -> [f64; 3] { [1.0 / h[j], -1.0 / h[j] - 1.0 / h[j + 1], 1.0 / h[j + 1]] };
        // Band of A = R + λ QᵀQ: diag, first and second off-diagonals.
        let mut d0 = vec![0.0; m];
        let mut d1 = vec![0.0; m];
        let mut d2 = vec![0.0; m];
        let mut rhs = vec![0.0; m];
        for j in 0..m {
            let qj = q(j);
            d0[j] = (h[j] + h[j + 1]) / 3.0 + lambda * (qj[0] * qj[0] + qj[1] * qj[1] + qj[2] * qj[2]);
            if j + 1 < m {
                let qk = q(j + 1);
                d1[j] = h[j + 1] / 6.0 + lambda * (qj[1] * qk[0] + qj[2] * qk[1]);
            }
            if j + 2 < m {
                let qk = q(j + 2);
                d2[j] = lambda * (qj[2] * qk[0]);
            }
            rhs[j] = qj[0] * z[j] + qj[1] * z[j + 1] + qj[2] * z[j + 2];
        }
        let gamma = solve_penta_spd(&mut d0, &mut d1, &mut d2, rhs)?;
        // Smoothed values f = z − λ Q γ.
        let mut f = z.to_vec();
        if lambda > 0.0 {
            for j in 0..m {
                let qj = q(j);
                f[j] -= lambda * qj[0] * gamma[j];
                f[j + 1] -= lambda * qj[1] * gamma[j];
                f[j + 2] -= lambda * qj[2] * gamma[j];
            }
        }
        let g = |i: usize| if i == 0 || i == n - 1 { 0.0 } else { gamma[i - 1] };
        let coef = (0..n - 1)
            .map(|i| {
                let (gi, gj, hi) = (g(i), g(i + 1), h[i]);
                [f[i], (f[i + 1] - f[i]) / hi - hi * (2.0 * gi + gj) / 6.0, 0.5 * gi, (gj - gi) / (6.0 * hi)]
            })
            .collect();
        Some(Self { knots: y.to_vec(), coef })
    }

    /// The abscissa range `[y_first, y_last]` covered by the spline.
    pub fn domain(&self) -> (f64, f64) {
        (self.knots[0], self.knots[self.knots.len() - 1])
    }

    /// The knots (abscissae of the data points).
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// Value and derivatives at `y`; outside the domain the end polynomials
    /// are extrapolated (callers check the domain).
    pub fn eval(&self, y: f64) -> SplinePoint {
        let i = self.interval(y);
        let [a, b, c, d] = self.coef[i];
        let t = y - self.knots[i];
        SplinePoint { z: a + t * (b + t * (c + t * d)), dz: b + t * (2.0 * c + 3.0 * t * d), ddz: 2.0 * c + 6.0 * t * d }
    }

    fn interval(&self, y: f64) -> usize {
        segment(&self.knots, |&k| k <= y)
    }
}

/// The segment of a table sorted by abscissa in which a point lies: the
/// index i of the rows i, i + 1 with `at_or_below(row i)` and not
/// `at_or_below(row i + 1)` (for abscissae: x_i ≤ x < x_{i+1}), clamped to
/// the first segment before the table and to the last beyond it. `rows`
/// must have at least two entries; `at_or_below` must be true for a prefix
/// of them (as for [`slice::partition_point`]).
pub(crate) fn segment<T>(rows: &[T], at_or_below: impl FnMut(&T) -> bool) -> usize {
    rows.partition_point(at_or_below).clamp(1, rows.len() - 1) - 1
}

/// Solves a symmetric positive definite pentadiagonal system by LDLᵀ
/// (band Cholesky without square roots). Returns `None` on a non-positive pivot.
fn solve_penta_spd(d0: &mut [f64], d1: &mut [f64], d2: &mut [f64], mut b: Vec<f64>) -> Option<Vec<f64>> {
    let m = d0.len();
    if m == 0 {
        return Some(b);
    }
    // Factor A = L D Lᵀ with unit lower L having two sub-diagonals l1, l2.
    let mut dd = vec![0.0; m];
    let mut l1 = vec![0.0; m];
    let mut l2 = vec![0.0; m];
    for i in 0..m {
        let mut di = d0[i];
        if i >= 1 {
            di -= l1[i - 1] * l1[i - 1] * dd[i - 1];
        }
        if i >= 2 {
            di -= l2[i - 2] * l2[i - 2] * dd[i - 2];
        }
        if !(di > 0.0) || !di.is_finite() {
            return None;
        }
        dd[i] = di;
        if i + 1 < m {
            let mut a = d1[i];
            if i >= 1 {
                a -= l1[i - 1] * l2[i - 1] * dd[i - 1];
            }
            l1[i] = a / di;
        }
        if i + 2 < m {
            l2[i] = d2[i] / di;
        }
    }
    // Forward: L y = b.
    for i in 0..m {
        if i >= 1 {
            b[i] -= l1[i - 1] * b[i - 1];
        }
        if i >= 2 {
            b[i] -= l2[i - 2] * b[i - 2];
        }
    }
    for i in 0..m {
        b[i] /= dd[i];
    }
    // Backward: Lᵀ x = y.
    for i in (0..m).rev() {
        if i + 1 < m {
            b[i] -= l1[i] * b[i + 1];
        }
        if i + 2 < m {
            b[i] -= l2[i] * b[i + 2];
        }
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_reproduces_a_line_and_a_cubic_interior() {
        // A natural cubic spline reproduces any straight line exactly.
        let y: Vec<f64> = (0..12).map(|i| (i as f64 * 0.37).powf(1.3)).collect();
        let z: Vec<f64> = y.iter().map(|v| 2.0 - 0.05 * v).collect();
        let s = CubicSpline::smoothing(&y, &z, 0.0).unwrap();
        for x in [0.01, 0.5, 1.7, 3.1] {
            let p = s.eval(x);
            assert!((p.z - (2.0 - 0.05 * x)).abs() < 1e-13);
            assert!((p.dz + 0.05).abs() < 1e-12);
            assert!(p.ddz.abs() < 1e-11);
        }
        // Interpolation of a smooth function passes through the data.
        let z2: Vec<f64> = y.iter().map(|v| v.sin()).collect();
        let s2 = CubicSpline::smoothing(&y, &z2, 0.0).unwrap();
        for (yi, zi) in y.iter().zip(&z2) {
            assert!((s2.eval(*yi).z - zi).abs() < 1e-12);
        }
    }

    #[test]
    fn second_derivative_is_continuous_at_knots() {
        let y: Vec<f64> = (0..20).map(|i| i as f64 * 0.1).collect();
        let z: Vec<f64> = y.iter().map(|v| (3.0 * v).cos()).collect();
        for lambda in [0.0, 1e-3, 1.0] {
            let s = CubicSpline::smoothing(&y, &z, lambda).unwrap();
            for k in &y[1..19] {
                let l = s.eval(k - 1e-12);
                let r = s.eval(k + 1e-12);
                assert!((l.ddz - r.ddz).abs() < 1e-8, "lambda {lambda} at {k}");
                assert!((l.dz - r.dz).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn heavy_smoothing_tends_to_the_least_squares_line() {
        // As λ → ∞ the smoothing spline tends to the linear regression (Reinsch 1967).
        let y: Vec<f64> = (0..30).map(|i| i as f64).collect();
        let z: Vec<f64> = y.iter().map(|v| 1.0 + 0.5 * v + if (*v as i64) % 2 == 0 { 0.3 } else { -0.3 }).collect();
        let s = CubicSpline::smoothing(&y, &z, 1e9).unwrap();
        let n = y.len() as f64;
        let (my, mz) = (y.iter().sum::<f64>() / n, z.iter().sum::<f64>() / n);
        let slope = y.iter().zip(&z).map(|(a, b)| (a - my) * (b - mz)).sum::<f64>() / y.iter().map(|a| (a - my).powi(2)).sum::<f64>();
        for x in [2.0, 14.5, 27.0] {
            let p = s.eval(x);
            assert!((p.dz - slope).abs() < 1e-4, "{} vs {slope}", p.dz);
            assert!((p.z - (mz + slope * (x - my))).abs() < 1e-3);
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(CubicSpline::smoothing(&[0.0, 1.0], &[0.0, 1.0], 0.0).is_none());
        assert!(CubicSpline::smoothing(&[0.0, 1.0, 1.0], &[0.0, 1.0, 2.0], 0.0).is_none());
        assert!(CubicSpline::smoothing(&[0.0, 1.0, 2.0], &[0.0, f64::NAN, 2.0], 0.0).is_none());
        assert!(CubicSpline::smoothing(&[0.0, 1.0, 2.0], &[0.0, 1.0, 2.0], -1.0).is_none());
    }
}
