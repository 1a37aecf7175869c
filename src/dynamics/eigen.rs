//! Eigenvalues of the linear vehicle (docs/EQUATIONS.md §4, stability).

use super::linear::LinearModel;
use nalgebra::{Complex, DMatrix};

/// Why an eigenvalue problem has no usable answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EigenError {
    /// An entry of the matrix is non-finite or beyond ±[`MAX_ENTRY`].
    #[error(
        "{}the state matrix has the entry {value:e} at row {row}, column {col} (non-finite or beyond ±1e150): the vehicle's numbers or the speed are outside a physical range",
        at(*speed)
    )]
    Matrix {
        /// Speed of the matrix, m/s, if it has one.
        speed: Option<f64>,
        /// Row of the entry (0-based).
        row: usize,
        /// Column of the entry (0-based).
        col: usize,
        /// The entry.
        value: f64,
    },
    /// The Schur iteration did not converge, or gave a non-finite eigenvalue.
    #[error("{}the eigenvalue iteration did not converge within {iterations} iterations", at(*speed))]
    NoConvergence {
        /// Speed of the matrix, m/s, if it has one.
        speed: Option<f64>,
        /// The iteration cap.
        iterations: usize,
    },
}

fn at(speed: Option<f64>) -> String {
    speed.map(|v| format!("at V = {v} m/s: ")).unwrap_or_default()
}

impl EigenError {
    /// The same error, saying at which speed `v` (m/s) it happened.
    pub fn at_speed(self, v: f64) -> EigenError {
        match self {
            EigenError::Matrix { row, col, value, .. } => EigenError::Matrix { speed: Some(v), row, col, value },
            EigenError::NoConvergence { iterations, .. } => EigenError::NoConvergence { speed: Some(v), iterations },
        }
    }
}

/// Largest magnitude of a matrix entry the eigen-solver accepts: the QR
/// iteration may not converge on entries near the overflow limit.
pub const MAX_ENTRY: f64 = 1e150;

/// Checks that every entry of `m` is finite and within ±[`MAX_ENTRY`].
pub fn check_matrix(m: &DMatrix<f64>) -> Result<(), EigenError> {
    match m.iter().position(|x| !x.is_finite() || x.abs() > MAX_ENTRY) {
        None => Ok(()),
        // nalgebra stores column-major.
        Some(k) => Err(EigenError::Matrix { speed: None, row: k % m.nrows(), col: k / m.nrows(), value: m.as_slice()[k] }),
    }
}

/// Eigenvalues of a square matrix, or why there are none: a matrix with a
/// non-finite or overflowing entry, or a Schur iteration that does not
/// converge, is an error and never a NaN.
pub fn try_matrix_eigenvalues(m: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, EigenError> {
    check_matrix(m)?;
    if m.nrows() == 0 {
        return Ok(Vec::new());
    }
    // nalgebra's plain `complex_eigenvalues` iterates without a bound and can
    // stall on some matrices (seen at very low speed, where the creep damping
    // B/V dominates); the Schur decomposition with a cap never does. Where it
    // does not converge, the same matrix balanced (a similarity transform:
    // the same eigenvalues, rows and columns of comparable norms) is tried,
    // then with a looser threshold.
    let attempts = [(m.clone(), SCHUR_EPS), (balanced(m), SCHUR_EPS), (balanced(m), SCHUR_EPS_RETRY)];
    for (a, eps) in attempts {
        if let Some(schur) = nalgebra::linalg::Schur::try_new(a, eps, SCHUR_MAX_ITERATIONS) {
            let ev: Vec<Complex<f64>> = schur.complex_eigenvalues().iter().copied().collect();
            if ev.iter().all(|e| e.re.is_finite() && e.im.is_finite()) {
                return Ok(ev);
            }
        }
    }
    Err(EigenError::NoConvergence { speed: None, iterations: SCHUR_MAX_ITERATIONS })
}

/// `m` balanced by Parlett and Reinsch's method (as LAPACK's `gebal`
/// without permutations): D⁻¹·m·D with D diagonal of powers of 2 chosen so
/// that each row and its column have about the same norm. Exact in floating
/// point (powers of 2), so the eigenvalues are those of `m`.
fn balanced(m: &DMatrix<f64>) -> DMatrix<f64> {
    let mut a = m.clone();
    let n = a.nrows();
    for _ in 0..BALANCE_SWEEPS {
        let mut converged = true;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| a[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| a[(i, j)].abs()).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut f, mut cc) = (1.0f64, c);
            while cc < r / 2.0 {
                f *= 2.0;
                cc *= 4.0;
            }
            while cc > r * 2.0 {
                f /= 2.0;
                cc /= 4.0;
            }
            if (cc + r) / f < 0.95 * (c + r) {
                converged = false;
                // Column i times f, row i divided by f.
                for j in 0..n {
                    a[(j, i)] *= f;
                    a[(i, j)] /= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    a
}

/// Most sweeps of the balancing (it normally settles in a few).
const BALANCE_SWEEPS: usize = 100;

/// Eigenvalues of a square matrix; where [`try_matrix_eigenvalues`] fails
/// (extreme parameters) every eigenvalue is NaN. Use the `try_` functions
/// wherever a NaN must not pass as a result.
pub fn matrix_eigenvalues(m: &DMatrix<f64>) -> Vec<Complex<f64>> {
    try_matrix_eigenvalues(m).unwrap_or_else(|_| vec![Complex::new(f64::NAN, f64::NAN); m.nrows()])
}

/// Convergence threshold of the Schur iteration.
const SCHUR_EPS: f64 = 1e-14;
/// The looser threshold of the last attempt.
const SCHUR_EPS_RETRY: f64 = 1e-11;
/// Iteration cap of the Schur decomposition (it normally needs a few hundred).
const SCHUR_MAX_ITERATIONS: usize = 20_000;

/// Eigenvalues (1/s) of the vehicle at speed `v`, sorted by real part,
/// least damped last (NaN where the problem fails, see [`try_eigenvalues`]).
pub fn eigenvalues(model: &LinearModel, v: f64) -> Vec<Complex<f64>> {
    sorted(matrix_eigenvalues(&model.state_matrix(v)))
}

/// Eigenvalues (1/s) of the vehicle at speed `v`, sorted by real part, least
/// damped last; an error names the speed and the reason.
pub fn try_eigenvalues(model: &LinearModel, v: f64) -> Result<Vec<Complex<f64>>, EigenError> {
    try_matrix_eigenvalues(&model.state_matrix(v)).map(sorted).map_err(|e| e.at_speed(v))
}

/// Eigenvalues with the wheelsets held fixed: the body modes on the
/// suspension alone (Wickens' "wheels-fixed" columns). The wheelset rows and
/// columns are removed from the first-order matrix; the bodies' rows hold no
/// creep terms, so the speed does not matter.
pub fn wheels_fixed_eigenvalues(model: &LinearModel) -> Vec<Complex<f64>> {
    try_wheels_fixed_eigenvalues(model).unwrap_or_else(|_| vec![Complex::new(f64::NAN, f64::NAN); wheels_fixed_matrix(model).nrows()])
}

/// [`wheels_fixed_eigenvalues`], or why there are none.
pub fn try_wheels_fixed_eigenvalues(model: &LinearModel) -> Result<Vec<Complex<f64>>, EigenError> {
    try_matrix_eigenvalues(&wheels_fixed_matrix(model)).map(sorted)
}

/// The first-order matrix with the wheelset rows and columns removed.
fn wheels_fixed_matrix(model: &LinearModel) -> DMatrix<f64> {
    let n = model.n;
    let wheelset = |i: usize| model.wheelset_y.iter().any(|&y| i % n == y || i % n == y + 1) && i < 2 * n;
    let keep: Vec<usize> = (0..model.n_states()).filter(|&i| !wheelset(i)).collect();
    let s = model.state_matrix(1.0);
    let k = keep.len();
    DMatrix::from_fn(k, k, |i, j| s[(keep[i], keep[j])])
}

/// The eigenvalue with the largest real part (the least damped).
pub fn least_damped(model: &LinearModel, v: f64) -> Complex<f64> {
    *eigenvalues(model, v).last().expect("a vehicle has at least one wheelset")
}

/// [`least_damped`], or why there is none.
pub fn try_least_damped(model: &LinearModel, v: f64) -> Result<Complex<f64>, EigenError> {
    Ok(*try_eigenvalues(model, v)?.last().expect("a vehicle has at least one wheelset"))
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

    /// Balancing is a similarity transform: the balanced state matrix of the
    /// three-axle vehicle has the eigenvalues of the matrix itself; and the
    /// Manchester coach at 0.39975 m/s, where the plain Schur iteration does
    /// not converge within its cap, gets finite eigenvalues that match those
    /// at a neighbouring speed (continuity, an independent check).
    #[test]
    fn balancing_keeps_the_eigenvalues_and_rescues_the_coach() {
        let m = three_axle(&[]);
        let s = m.state_matrix(10.0);
        let plain = sorted(
            nalgebra::linalg::Schur::try_new(s.clone(), SCHUR_EPS, SCHUR_MAX_ITERATIONS)
                .unwrap()
                .complex_eigenvalues()
                .iter()
                .copied()
                .collect(),
        );
        let bal = sorted(
            nalgebra::linalg::Schur::try_new(balanced(&s), SCHUR_EPS, SCHUR_MAX_ITERATIONS)
                .unwrap()
                .complex_eigenvalues()
                .iter()
                .copied()
                .collect(),
        );
        for (a, b) in plain.iter().zip(&bal) {
            assert!((a - b).norm() <= 1e-9 * a.norm().max(1.0), "{a} vs {b}");
        }
        let coach = LinearModel::new(&vehicle::Assembly::new(&vehicle::load("manchester-coach").unwrap()).unwrap());
        let at = try_eigenvalues(&coach, 0.39975).unwrap();
        let near = try_eigenvalues(&coach, 0.3998).unwrap();
        let slowest = |ev: &[Complex<f64>]| *ev.last().unwrap();
        assert!((slowest(&at) - slowest(&near)).norm() < 1e-2 * slowest(&near).norm().max(1.0), "{} vs {}", slowest(&at), slowest(&near));
    }
}
