//! Eigenvalues of the linear vehicle (THEORY §4, stability).

use super::linear::LinearModel;
use nalgebra::{Complex, DMatrix};

/// Eigenvalues of a square matrix; a matrix with a non-finite entry (from
/// extreme parameters) gives NaN eigenvalues instead of an endless iteration.
pub fn matrix_eigenvalues(m: &DMatrix<f64>) -> Vec<Complex<f64>> {
    // The QR iteration may not converge on entries near the overflow limit.
    if m.iter().any(|x| !x.is_finite() || x.abs() > 1e150) {
        return vec![Complex::new(f64::NAN, f64::NAN); m.nrows()];
    }
    // nalgebra's plain `complex_eigenvalues` iterates without a bound and can
    // stall on some matrices (seen at very low speed, where the creep damping
    // B/V dominates); the Schur decomposition with a cap never does.
    match nalgebra::linalg::Schur::try_new(m.clone(), SCHUR_EPS, SCHUR_MAX_ITERATIONS) {
        Some(schur) => schur.complex_eigenvalues().iter().copied().collect(),
        None => vec![Complex::new(f64::NAN, f64::NAN); m.nrows()],
    }
}

/// Convergence threshold of the Schur iteration.
const SCHUR_EPS: f64 = 1e-14;
/// Iteration cap of the Schur decomposition (it normally needs a few hundred).
const SCHUR_MAX_ITERATIONS: usize = 20_000;

/// Eigenvalues (1/s) of the vehicle at speed `v`, sorted by real part,
/// least damped last.
pub fn eigenvalues(model: &LinearModel, v: f64) -> Vec<Complex<f64>> {
    sorted(matrix_eigenvalues(&model.state_matrix(v)))
}

/// Eigenvalues with the wheelsets held fixed: the body modes on the
/// suspension alone (Wickens' "wheels-fixed" columns). The wheelset rows and
/// columns are removed from the first-order matrix; the bodies' rows hold no
/// creep terms, so the speed does not matter.
pub fn wheels_fixed_eigenvalues(model: &LinearModel) -> Vec<Complex<f64>> {
    let n = model.n;
    let wheelset = |i: usize| model.wheelset_y.iter().any(|&y| i % n == y || i % n == y + 1) && i < 2 * n;
    let keep: Vec<usize> = (0..model.n_states()).filter(|&i| !wheelset(i)).collect();
    if keep.is_empty() {
        return Vec::new();
    }
    let s = model.state_matrix(1.0);
    let k = keep.len();
    let r = DMatrix::from_fn(k, k, |i, j| s[(keep[i], keep[j])]);
    sorted(matrix_eigenvalues(&r))
}

/// The eigenvalue with the largest real part (the least damped).
pub fn least_damped(model: &LinearModel, v: f64) -> Complex<f64> {
    *eigenvalues(model, v).last().expect("a vehicle has at least one wheelset")
}

fn sorted(mut ev: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
    ev.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    ev
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle;

    fn three_axle(settings: &[(&str, f64)]) -> LinearModel {
        let mut d = vehicle::load("wickens-three-axle").unwrap();
        for (k, v) in settings {
            d.set(k, *v).unwrap();
        }
        LinearModel::new(&vehicle::Assembly::new(&d).unwrap())
    }

    /// Wickens (2003) Table 7.2: three-axle vehicle of Table 7.1 with
    /// kt = kyd = 0.1 MN/m at V = 10 m/s (λ = 0.1143, THEORY §7).
    #[test]
    fn three_axle_reproduces_table_7_2() {
        let m = three_axle(&[("kt", 0.1e6), ("kyd", 0.1e6)]);
        let book: [(f64, f64); 13] = [
            (-1290.0, 0.0),
            (-1395.0, 0.0),
            (-1377.0, 6.066),
            (-1377.0, 0.0),
            (-1397.0, 0.0),
            (-2.406, 9.254),
            (-45.30, 0.0),
            (-2.415, 0.0),
            (-3.468, 2.019),
            (-14.18, 0.0),
            (-2.500, 0.0),
            (-1.796, 5.722),
            (-0.7354, 5.770),
        ];
        let ev = eigenvalues(&m, 10.0);
        assert_eq!(ev.len(), 18);
        for (re, im) in book {
            let target = Complex::new(re, im);
            let best = ev.iter().map(|e| (e - target).norm() / target.norm()).fold(f64::INFINITY, f64::min);
            assert!(best < 1e-3, "book eigenvalue {target} not found (closest rel. error {best:.2e}); got {ev:?}");
        }
        let wf = wheels_fixed_eigenvalues(&m);
        for (re, im) in [(-2.407, 9.244), (-48.19, 0.0), (-2.415, 0.0), (-3.735, 1.828)] {
            let target = Complex::new(re, im);
            let best = wf.iter().map(|e| (e - target).norm() / target.norm()).fold(f64::INFINITY, f64::min);
            assert!(best < 1e-3, "wheels-fixed {target} not found ({best:.2e}); got {wf:?}");
        }
    }
}
