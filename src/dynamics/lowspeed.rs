//! Low-speed analysis (Wickens §6.4, §9.2, docs/EQUATIONS.md §4): at low speed the
//! wheelset and body eigenvalues separate. The bodies follow the wheelsets
//! quasi-statically, so the wheelset coordinates r obey
//!
//! ```text
//! (B_rr/V)·ṙ + (C_rr + E*)·r = 0,   E* = E_rr − E_rv·E_vv⁻¹·E_vr
//! ```
//!
//! whose roots are proportional to V: s = V·μ. The Routh test decides the
//! sign of their real parts from the characteristic polynomial.

use super::linear::LinearModel;
use nalgebra::{Complex, DMatrix};

/// Split of the coordinates into wheelset (r) and body (v) indices.
fn split(model: &LinearModel) -> (Vec<usize>, Vec<usize>) {
    let r: Vec<usize> = model.wheelset_y.iter().flat_map(|&y| [y, y + 1]).collect();
    let v = (0..model.n).filter(|i| !r.contains(i)).collect();
    (r, v)
}

fn pick(m: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
}

/// The deflated suspension stiffness E* on the wheelset coordinates (in the
/// order y1, ψ1, y2, ψ2, …). None when E_vv is singular (a body not held by
/// the suspension).
pub fn deflated_stiffness(model: &LinearModel) -> Option<DMatrix<f64>> {
    let (r, v) = split(model);
    let e = &model.susp_stiffness;
    let err = pick(e, &r, &r);
    if v.is_empty() {
        return Some(err);
    }
    let evv_inv = pick(e, &v, &v).try_inverse()?;
    Some(err - pick(e, &r, &v) * evv_inv * pick(e, &v, &r))
}

/// Roots per unit speed μ (1/m) of the low-speed wheelset system: the
/// eigenvalues at a low speed V are close to V·μ.
pub fn low_speed_roots(model: &LinearModel) -> Option<Vec<Complex<f64>>> {
    let (r, _) = split(model);
    let estar = deflated_stiffness(model)?;
    let b = pick(&model.creep_damping, &r, &r);
    let c = pick(&model.creep_stiffness, &r, &r) + pick(&model.gravity_stiffness, &r, &r);
    let binv = b.try_inverse()?;
    let mut mu: Vec<Complex<f64>> = super::eigen::matrix_eigenvalues(&(-binv * (c + estar)));
    mu.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    Some(mu)
}

/// The Routh array of the polynomial a0·sⁿ + a1·sⁿ⁻¹ + … + an (coefficients
/// highest power first); its first column.
pub fn routh_first_column(coeffs: &[f64]) -> Vec<f64> {
    let n = coeffs.len();
    if n == 0 {
        return Vec::new();
    }
    let width = n.div_ceil(2);
    let mut rows: Vec<Vec<f64>> = vec![
        (0..width).map(|i| coeffs.get(2 * i).copied().unwrap_or(0.0)).collect(),
        (0..width).map(|i| coeffs.get(2 * i + 1).copied().unwrap_or(0.0)).collect(),
    ];
    for k in 2..n {
        let (p, q) = (&rows[k - 2], &rows[k - 1]);
        let pivot = if q[0] == 0.0 { 1e-12 } else { q[0] };
        let next: Vec<f64> = (0..width)
            .map(|i| {
                let a = p.get(i + 1).copied().unwrap_or(0.0);
                let b = q.get(i + 1).copied().unwrap_or(0.0);
                (pivot * a - p[0] * b) / pivot
            })
            .collect();
        rows.push(next);
    }
    rows.iter().take(n).map(|r| r[0]).collect()
}

/// Routh's criterion: all roots of the polynomial have negative real parts.
pub fn routh_stable(coeffs: &[f64]) -> bool {
    let col = routh_first_column(coeffs);
    !col.is_empty() && (col.iter().all(|&c| c > 0.0) || col.iter().all(|&c| c < 0.0))
}

/// Coefficients (highest power first) of the characteristic polynomial of a
/// square matrix, from its eigenvalues.
pub fn characteristic_polynomial(m: &DMatrix<f64>) -> Vec<f64> {
    let mut p: Vec<Complex<f64>> = vec![Complex::new(1.0, 0.0)];
    for ev in super::eigen::matrix_eigenvalues(m).iter() {
        let mut next = vec![Complex::new(0.0, 0.0); p.len() + 1];
        for (i, c) in p.iter().enumerate() {
            next[i] += c;
            next[i + 1] -= c * ev;
        }
        p = next;
    }
    p.iter().map(|c| c.re).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::eigen;
    use crate::vehicle::{self, Assembly};

    /// The roots proportional to speed (branches A, B, C of Wickens Fig 7.9)
    /// at V = 0.5 m/s agree with the full eigenvalues to the order of the
    /// neglected inertia (a few per cent).
    #[test]
    fn low_speed_roots_match_full_model_at_low_speed() {
        let mut d = vehicle::load("wickens-three-axle").unwrap();
        d.set("kt", 0.1e6).unwrap();
        d.set("kyd", 0.1e6).unwrap();
        let m = LinearModel::new(&Assembly::new(&d).unwrap());
        let v = 0.5;
        let mu = low_speed_roots(&m).unwrap();
        let full = eigen::eigenvalues(&m, v);
        for r in &mu {
            let s = r * v;
            let best = full.iter().map(|e| (e - s).norm() / s.norm()).fold(f64::INFINITY, f64::min);
            assert!(best < 0.03, "low-speed root {s} not in the full spectrum ({best:.3})");
        }
        // Stable at low speed (Table 7.2's branches have negative real parts).
        assert!(mu.iter().all(|r| r.re < 0.0));
    }

    /// Routh's criterion on polynomials with known roots.
    #[test]
    fn routh_agrees_with_roots() {
        // (s+1)(s+2)(s+3) = s³ + 6s² + 11s + 6: stable.
        assert!(routh_stable(&[1.0, 6.0, 11.0, 6.0]));
        // (s−1)(s+2)(s+3) = s³ + 4s² + s − 6: one unstable root.
        assert!(!routh_stable(&[1.0, 4.0, 1.0, -6.0]));
        // (s² + 0.1 s + 4)(s + 1): stable oscillation.
        assert!(routh_stable(&[1.0, 1.1, 4.1, 4.0]));
        // (s² − 0.1 s + 4)(s + 1): unstable oscillation with all coefficients positive.
        assert!(!routh_stable(&[1.0, 0.9, 3.9, 4.0]));
        // The polynomial from a matrix reproduces its roots' stability.
        let m = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.1]);
        let p = characteristic_polynomial(&m);
        assert!((p[1] - 0.1).abs() < 1e-12 && (p[2] - 4.0).abs() < 1e-12);
        assert!(routh_stable(&p));
    }
}
