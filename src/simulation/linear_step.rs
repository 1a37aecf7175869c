//! The linear model's step cache: the first-order system ẋ = S·x + f of
//! [`LinearModel`] at one speed, kept in the layout the step reads and
//! rebuilt only when the speed or a parameter changes, so that a step at a
//! constant speed allocates nothing.

use crate::dynamics::LinearModel;

/// The linear model's first-order system ẋ = S·x + f at one speed, in the
/// layout the step reads: the rows n.. of S (the first n rows only copy q̇)
/// and of the per-unit forcing gains, row-major.
#[derive(Debug, Clone, Default)]
pub(super) struct LinearStep {
    /// Speed it was built for (NaN: not built).
    pub(super) speed: f64,
    n: usize,
    ns: usize,
    nw: usize,
    /// Rows n..ns of S, (ns − n) × ns.
    s: Vec<f64>,
    /// Gain per metre of alignment under each wheelset, (ns − n) × nw.
    y0: Vec<f64>,
    /// Gain per unit curvature, per radian of cant.
    kappa: Vec<f64>,
    cant: Vec<f64>,
    /// Gain per N·m of yaw torque on each wheelset, (ns − n) × nw.
    steer: Vec<f64>,
    /// Gain per N (N·m) of each actuator, (ns − n) × na.
    actuator: Vec<f64>,
    na: usize,
}

impl LinearStep {
    /// The system of `model` at speed `v`.
    pub(super) fn new(model: &LinearModel, v: f64) -> LinearStep {
        let (n, ns, nw) = (model.n, model.n_states(), model.wheelset_y.len());
        let sm = model.state_matrix(v);
        let g = model.forcing_gains(v);
        let rows = |m: &nalgebra::DMatrix<f64>| (n..ns).flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)])).collect::<Vec<f64>>();
        LinearStep {
            speed: v,
            n,
            ns,
            nw,
            s: rows(&sm),
            y0: rows(&g.y0),
            kappa: g.kappa.as_slice()[n..].to_vec(),
            cant: g.cant.as_slice()[n..].to_vec(),
            steer: rows(&g.steer),
            actuator: rows(&g.actuator),
            na: g.actuator.ncols(),
        }
    }

    /// Not built for any speed (the next step builds it).
    pub(super) fn unbuilt() -> LinearStep {
        LinearStep { speed: f64::NAN, ..LinearStep::default() }
    }

    /// Whether the state matrix or the alignment and curvature gains hold a
    /// non-finite number or one beyond 1e150 (extreme parameters overflow).
    pub(super) fn overflows(&self) -> bool {
        self.s.iter().chain(&self.y0).chain(&self.kappa).any(|x| !x.is_finite() || x.abs() > 1e150)
    }

    /// The constant forcing for curvature κ, cant φ0, the yaw torque
    /// `steer(k)` on each wheelset and the force `actuator(j)` of each
    /// actuator, into `f` (length ns − n).
    pub(super) fn forcing(&self, kappa: f64, cant: f64, steer: impl Fn(usize) -> f64, actuator: impl Fn(usize) -> f64, f: &mut [f64]) {
        let nw = self.nw;
        for (r, out) in f.iter_mut().enumerate() {
            *out = self.kappa[r] * kappa + self.cant[r] * cant;
        }
        for k in 0..nw {
            let t = steer(k);
            if t != 0.0 {
                for (r, out) in f.iter_mut().enumerate() {
                    *out += self.steer[r * nw + k] * t;
                }
            }
        }
        let na = self.na;
        for j in 0..na {
            let force = actuator(j);
            if force != 0.0 {
                for (r, out) in f.iter_mut().enumerate() {
                    *out += self.actuator[r * na + j] * force;
                }
            }
        }
    }

    /// ẋ = S·x + f + gain·y0.
    pub(super) fn rhs(&self, f: &[f64], y0: &[f64], x: &[f64], dx: &mut [f64]) {
        let (n, ns, nw) = (self.n, self.ns, self.nw);
        dx[..n].copy_from_slice(&x[n..2 * n]);
        for (r, (row, g)) in self.s.chunks_exact(ns).zip(self.y0.chunks_exact(nw.max(1))).enumerate() {
            let mut acc = f[r] + dot(row, &x[..ns]);
            for (a, y) in g.iter().zip(y0) {
                acc += a * y;
            }
            dx[n + r] = acc;
        }
    }
}

/// Σ aᵢ·bᵢ over equal-length slices, in four independent partial sums (the
/// compiler keeps them in vector registers; the order of the additions is
/// fixed, so the result is reproducible).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ar, br) = (ac.remainder(), bc.remainder());
    let mut p = [0.0f64; 4];
    for (x, y) in ac.zip(bc) {
        for k in 0..4 {
            p[k] += x[k] * y[k];
        }
    }
    let mut tail = 0.0;
    for (x, y) in ar.iter().zip(br) {
        tail += x * y;
    }
    (p[0] + p[1]) + (p[2] + p[3]) + tail
}
