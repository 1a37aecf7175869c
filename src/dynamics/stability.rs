//! Linear stability: modes with eigenvectors and labels, bifurcation
//! (critical) speeds, root loci tracked by continuity.
//!
//! ```
//! use railfmu::dynamics::{stability, LinearModel};
//! use railfmu::vehicle::{self, Assembly};
//! let mut d = vehicle::load("wickens-three-axle").unwrap();
//! d.set("kt", 0.1e6).unwrap();
//! d.set("kyd", 0.1e6).unwrap();
//! let m = LinearModel::new(&Assembly::new(&d).unwrap());
//! let b = stability::critical_speeds(&m, 100.0);
//! assert!((b[0].speed - 48.65).abs() < 0.1); // Wickens §7.4: 48.7 m/s
//! ```

use super::eigen::{EigenError, matrix_eigenvalues, try_matrix_eigenvalues};
use super::linear::LinearModel;
use nalgebra::{Complex, DMatrix, DVector};

/// One eigen-solution of the first-order system at a speed.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Eigenvalue, 1/s.
    pub value: Complex<f64>,
    /// Displacement part of the eigenvector (one entry per coordinate),
    /// scaled so that its largest entry is 1 (real and positive).
    pub shape: Vec<Complex<f64>>,
    /// A label: kind (oscillation/subsidence) and the dominant freedoms.
    pub label: String,
}

impl Mode {
    /// Frequency, Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.value.im.abs() / (2.0 * std::f64::consts::PI)
    }
    /// Damping ratio −Re λ / |λ| (1 for a pure subsidence, negative when unstable).
    pub fn damping_ratio(&self) -> f64 {
        let w = self.value.norm();
        if w > 0.0 { -self.value.re / w } else { 0.0 }
    }
}

/// Eigenvalues with eigenvectors and labels at speed `v`, least damped last;
/// of each complex pair only the one with positive imaginary part is kept
/// when `pairs_once`.
/// (NaN modes where the eigenvalue problem fails: see [`try_modes`]).
pub fn modes(model: &LinearModel, v: f64, pairs_once: bool) -> Vec<Mode> {
    let s = model.state_matrix(v);
    let ev = matrix_eigenvalues(&s);
    modes_of(model, &s, ev, pairs_once)
}

/// [`modes`], or why there are none (the error names the speed).
pub fn try_modes(model: &LinearModel, v: f64, pairs_once: bool) -> Result<Vec<Mode>, EigenError> {
    let s = model.state_matrix(v);
    let ev = try_matrix_eigenvalues(&s).map_err(|e| e.at_speed(v))?;
    Ok(modes_of(model, &s, ev, pairs_once))
}

/// The modes of the first-order matrix `s` with eigenvalues `ev`.
fn modes_of(model: &LinearModel, s: &DMatrix<f64>, mut ev: Vec<Complex<f64>>, pairs_once: bool) -> Vec<Mode> {
    ev.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    let sc = s.map(|x| Complex::new(x, 0.0));
    ev.into_iter()
        .filter(|e| !pairs_once || e.im >= 0.0)
        .map(|value| {
            let vec = eigenvector(&sc, value);
            let shape = normalise(&vec.as_slice()[..model.n]);
            let label = label(model, value, &shape);
            Mode { value, shape, label }
        })
        .collect()
}

/// Eigenvector of `s` for its eigenvalue `lambda` by inverse iteration on (S − λI), with λ shifted by a tiny
/// amount so that the matrix is invertible.
pub fn eigenvector(s: &DMatrix<Complex<f64>>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = s.nrows();
    let shift = lambda + Complex::new(1e-9, 1e-9) * (1.0 + lambda.norm());
    let m = s - DMatrix::<Complex<f64>>::identity(n, n) * shift;
    let lu = m.lu();
    let mut x = DVector::from_fn(n, |i, _| Complex::new(1.0 + 0.1 * i as f64, 0.05 * i as f64));
    for _ in 0..3 {
        match lu.solve(&x) {
            Some(y) => {
                let nrm = y.norm();
                if nrm == 0.0 || !nrm.is_finite() {
                    break;
                }
                x = y / Complex::new(nrm, 0.0);
            }
            None => break,
        }
    }
    x
}

fn normalise(q: &[Complex<f64>]) -> Vec<Complex<f64>> {
    let big = q.iter().copied().max_by(|a, b| a.norm().total_cmp(&b.norm())).unwrap_or(Complex::new(1.0, 0.0));
    if big.norm() == 0.0 {
        return q.to_vec();
    }
    q.iter().map(|c| c / big).collect()
}

/// Labels a mode by where its motion sits: the freedoms with the largest
/// amplitudes (angles counted as the displacement they give at 1 m), grouped
/// as wheelset or body motion; "oscillation" or "subsidence" by the eigenvalue.
fn label(model: &LinearModel, value: Complex<f64>, shape: &[Complex<f64>]) -> String {
    let amp: Vec<f64> = shape.iter().map(|c| c.norm_sqr()).collect();
    let total: f64 = amp.iter().sum();
    if total == 0.0 {
        return "unknown".into();
    }
    let mut order: Vec<usize> = (0..model.n).collect();
    order.sort_by(|a, b| amp[*b].total_cmp(&amp[*a]));
    let mut names = Vec::new();
    let mut acc = 0.0;
    for &i in &order {
        names.push(model.names[i].as_str());
        acc += amp[i];
        if acc >= 0.8 * total || names.len() == 3 {
            break;
        }
    }
    let wheelset_share: f64 = model.wheelset_y.iter().map(|&y| amp[y] + amp[y + 1]).sum::<f64>() / total;
    let group = if wheelset_share > 0.5 { "wheelset" } else { "body" };
    let kind = if value.im.abs() > 1e-6 * value.norm().max(1e-12) { "oscillation" } else { "subsidence" };
    format!("{group} {kind} ({})", names.join(", "))
}

/// Whether a crossing is a flutter (complex pair) or a divergence (real root).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BifurcationKind {
    /// A complex pair crosses the imaginary axis: hunting-type instability.
    Oscillatory,
    /// A real root passes through zero: static instability.
    Divergence,
}

impl BifurcationKind {
    /// `oscillatory` or `divergence`.
    pub fn as_str(self) -> &'static str {
        match self {
            BifurcationKind::Oscillatory => "oscillatory",
            BifurcationKind::Divergence => "divergence",
        }
    }
}

/// A speed where an eigenvalue crosses the imaginary axis.
#[derive(Debug, Clone)]
pub struct Bifurcation {
    /// Speed, m/s (bisected to [`SPEED_RESOLUTION`]).
    pub speed: f64,
    /// Flutter or divergence.
    pub kind: BifurcationKind,
    /// True when the vehicle loses stability here (more unstable roots above).
    pub destabilising: bool,
    /// The crossing mode at the speed.
    pub mode: Mode,
}

/// Resolution of the bisection, m/s.
pub const SPEED_RESOLUTION: f64 = 0.01;

/// Number of eigenvalues with positive real part (a complex pair counts 2;
/// NaN eigenvalues, see [`try_unstable_count`], count as stable).
pub fn unstable_count(model: &LinearModel, v: f64) -> usize {
    matrix_eigenvalues(&model.state_matrix(v)).iter().filter(|e| e.re > 0.0).count()
}

/// [`unstable_count`], or why the eigenvalues cannot be had at `v`.
pub fn try_unstable_count(model: &LinearModel, v: f64) -> Result<usize, EigenError> {
    let ev = try_matrix_eigenvalues(&model.state_matrix(v)).map_err(|e| e.at_speed(v))?;
    Ok(ev.iter().filter(|e| e.re > 0.0).count())
}

/// Every speed in (0, `vmax`] where the count of unstable eigenvalues
/// changes, found on a grid and bisected to 0.01 m/s. Empty where an
/// eigenvalue problem fails: [`try_critical_speeds`] says why.
pub fn critical_speeds(model: &LinearModel, vmax: f64) -> Vec<Bifurcation> {
    try_critical_speeds(model, vmax).unwrap_or_default()
}

/// [`critical_speeds`], or the first speed whose eigenvalue problem fails
/// (a NaN never passes as "no bifurcation").
pub fn try_critical_speeds(model: &LinearModel, vmax: f64) -> Result<Vec<Bifurcation>, EigenError> {
    let unstable_count = try_unstable_count;
    let vmin = (vmax * 1e-3).min(0.1);
    let steps = 400usize;
    let grid: Vec<f64> = (0..=steps).map(|k| vmin + (vmax - vmin) * k as f64 / steps as f64).collect();
    let counts: Vec<usize> = grid.iter().map(|&v| unstable_count(model, v)).collect::<Result<_, _>>()?;
    let mut out = Vec::new();
    for k in 0..steps {
        if counts[k] == counts[k + 1] {
            continue;
        }
        let (mut lo, mut hi) = (grid[k], grid[k + 1]);
        let c_lo = counts[k];
        while hi - lo > SPEED_RESOLUTION / 2.0 {
            let mid = 0.5 * (lo + hi);
            if unstable_count(model, mid)? == c_lo { lo = mid } else { hi = mid }
        }
        let speed = 0.5 * (lo + hi);
        let all = try_modes(model, speed, true)?;
        let mode = all.into_iter().min_by(|a, b| a.value.re.abs().total_cmp(&b.value.re.abs())).expect("a vehicle has modes");
        let kind = if mode.value.im.abs() > 1e-6 * mode.value.norm().max(1e-9) {
            BifurcationKind::Oscillatory
        } else {
            BifurcationKind::Divergence
        };
        out.push(Bifurcation { speed, kind, destabilising: counts[k + 1] > counts[k], mode });
    }
    Ok(out)
}

/// Eigenvalues over a speed range, each branch followed by continuity
/// (matched to its nearest predecessor, then the unmatched), not re-sorted.
/// Returns `(speeds, branches)` where `branches[j][k]` is branch j at speed k.
/// NaN where an eigenvalue problem fails (see [`try_root_locus`]).
pub fn root_locus(model: &LinearModel, speeds: &[f64]) -> Vec<Vec<Complex<f64>>> {
    root_locus_with(model, speeds, &mut |_| {})
}

/// [`root_locus`], calling `done(k)` when speed `k` is solved (for progress).
pub fn root_locus_with(model: &LinearModel, speeds: &[f64], done: &mut dyn FnMut(usize)) -> Vec<Vec<Complex<f64>>> {
    let eig = |v: f64| -> Result<_, EigenError> { Ok(matrix_eigenvalues(&model.state_matrix(v))) };
    track_branches(speeds, eig, done).expect("the NaN-filling solver never fails")
}

/// [`root_locus`], or the first speed whose eigenvalue problem fails.
pub fn try_root_locus(model: &LinearModel, speeds: &[f64]) -> Result<Vec<Vec<Complex<f64>>>, EigenError> {
    try_root_locus_with(model, speeds, &mut |_| {})
}

/// [`try_root_locus`], calling `done(k)` when speed `k` is solved (for progress).
pub fn try_root_locus_with(model: &LinearModel, speeds: &[f64], done: &mut dyn FnMut(usize)) -> Result<Vec<Vec<Complex<f64>>>, EigenError> {
    track_branches(speeds, |v| try_matrix_eigenvalues(&model.state_matrix(v)).map_err(|e| e.at_speed(v)), done)
}

/// Follows the eigenvalues `eig(v)` over `speeds` by continuity.
fn track_branches(
    speeds: &[f64],
    eig: impl Fn(f64) -> Result<Vec<Complex<f64>>, EigenError>,
    done: &mut dyn FnMut(usize),
) -> Result<Vec<Vec<Complex<f64>>>, EigenError> {
    let mut branches: Vec<Vec<Complex<f64>>> = Vec::new();
    for (k, &v) in speeds.iter().enumerate() {
        let ev: Vec<Complex<f64>> = eig(v)?;
        done(k);
        if k == 0 {
            branches = ev.into_iter().map(|e| vec![e]).collect();
            continue;
        }
        // Predict each branch linearly and assign greedily by distance.
        let predicted: Vec<Complex<f64>> =
            branches.iter().map(|b| if b.len() >= 2 { b[b.len() - 1] * 2.0 - b[b.len() - 2] } else { b[b.len() - 1] }).collect();
        let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(ev.len() * ev.len());
        for (j, p) in predicted.iter().enumerate() {
            for (i, e) in ev.iter().enumerate() {
                pairs.push(((e - p).norm(), j, i));
            }
        }
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut taken_b = vec![false; branches.len()];
        let mut taken_e = vec![false; ev.len()];
        let mut assign = vec![usize::MAX; branches.len()];
        for (_, j, i) in pairs {
            if !taken_b[j] && !taken_e[i] {
                taken_b[j] = true;
                taken_e[i] = true;
                assign[j] = i;
            }
        }
        for (j, b) in branches.iter_mut().enumerate() {
            b.push(ev[assign[j]]);
        }
    }
    Ok(branches)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::{self, Assembly};

    fn three_axle(settings: &[(&str, f64)]) -> LinearModel {
        let mut d = vehicle::load("wickens-three-axle").unwrap();
        for (k, v) in settings {
            d.set(k, *v).unwrap();
        }
        LinearModel::new(&Assembly::new(&d).unwrap())
    }

    /// Wickens §7.4: the steering oscillation A of the Table 7.1 vehicle with
    /// kt = kyd = 0.1 MN/m loses stability at V_B = 48.7 m/s (docs/EQUATIONS.md §7: 48.65).
    #[test]
    fn three_axle_bifurcation_speed() {
        let b = critical_speeds(&three_axle(&[("kt", 0.1e6), ("kyd", 0.1e6)]), 100.0);
        let first = &b[0];
        assert!((first.speed - 48.7).abs() / 48.7 < 5e-3, "{}", first.speed);
        assert_eq!(first.kind, BifurcationKind::Oscillatory);
        assert!(first.destabilising);
        assert!(first.mode.label.starts_with("wheelset oscillation"), "{}", first.mode.label);
    }

    /// A test case built to cross: two uncoupled oscillators, one with fixed
    /// eigenvalue −1 ± 10i, one with creep-like damping b/V whose frequency
    /// rises through 10 rad/s as V grows. Sorting by frequency would swap them
    /// at the crossing; tracking must keep the fixed one on one branch.
    #[test]
    fn root_locus_follows_branches_through_a_crossing() {
        let d = |a: f64, b: f64| DMatrix::from_row_slice(2, 2, &[a, 0.0, 0.0, b]);
        let z = DMatrix::zeros(2, 2);
        let model = LinearModel {
            n: 2,
            names: vec!["a.y".into(), "b.y".into()],
            mass: d(1.0, 1.0),
            creep_damping: d(0.0, 40.0),
            creep_stiffness: z.clone(),
            gravity_stiffness: z.clone(),
            gyroscopic: z.clone(),
            susp_damping: d(2.0, 0.0),
            susp_stiffness: d(101.0, 400.0),
            y0_creep: DMatrix::zeros(2, 0),
            y0_gravity: DMatrix::zeros(2, 0),
            kappa_creep: DVector::zeros(2),
            kappa_susp: DVector::zeros(2),
            lateral_mass: DVector::zeros(2),
            direction: 1.0,
            wheelset_y: vec![],
            series: vec![],
            actuator_rows: vec![],
        };
        let speeds: Vec<f64> = (0..200).map(|k| 1.05 + k as f64 * 0.01).collect();
        // Check the construction: the moving pair's frequency crosses 10 rad/s.
        let im_b = |v: f64| (400.0 - (20.0 / v).powi(2)).sqrt();
        assert!(im_b(speeds[0]) < 10.0 && im_b(*speeds.last().unwrap()) > 10.0);
        let br = root_locus(&model, &speeds);
        let fixed = br.iter().filter(|b| b.iter().all(|e| (e.re + 1.0).abs() < 1e-9 && (e.im.abs() - 10.0).abs() < 1e-9)).count();
        assert_eq!(fixed, 2, "the fixed pair must stay on two branches");
    }
}
