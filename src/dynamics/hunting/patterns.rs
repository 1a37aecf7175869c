//! Where hunting is looked for: the watched coordinates (every wheelset's
//! and body's lateral displacement) and the starting patterns of the branch
//! search, built from the vehicle's assembly.
#![allow(clippy::neg_cmp_op_on_partial_ord)] // negated comparisons reject NaN

use crate::dynamics::nonlinear::{NonlinearModel, linearise};
use crate::dynamics::stability::eigenvector;
use crate::vehicle::Assembly;
use nalgebra::Complex;

/// The coordinates whose motion is measured: each wheelset's and body's
/// lateral displacement.
#[derive(Debug, Clone, PartialEq)]
pub struct Watch {
    /// Coordinate names as the assembly gives them (`w1.y`, `bogie1.y` …).
    pub names: Vec<String>,
    /// Their indices in the state vector.
    pub index: Vec<usize>,
    /// True for a wheelset's coordinate.
    pub wheelset: Vec<bool>,
}

impl Watch {
    /// Every wheelset's lateral displacement, then every body's that has one.
    pub fn of(asm: &Assembly) -> Watch {
        let mut w = Watch { names: Vec::new(), index: Vec::new(), wheelset: Vec::new() };
        for ws in &asm.wheelsets {
            w.names.push(asm.coords[ws.iy].name.clone());
            w.index.push(ws.iy);
            w.wheelset.push(true);
        }
        for b in &asm.bodies {
            if let Some(iy) = b.iy {
                w.names.push(asm.coords[iy].name.clone());
                w.index.push(iy);
                w.wheelset.push(false);
            }
        }
        w
    }

    /// The watched coordinates whose amplitude is at least `share` of the
    /// largest one's: the bodies that hunt.
    pub fn hunting(&self, amplitudes: &[f64], share: f64) -> Vec<String> {
        let top = amplitudes.iter().copied().fold(0.0, f64::max);
        if !(top > 0.0) {
            return Vec::new();
        }
        self.names.iter().zip(amplitudes).filter(|(_, a)| **a >= share * top).map(|(n, _)| n.clone()).collect()
    }
}

/// The shapes of the starting disturbances.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PatternKind {
    /// The leading wheelset alone displaced laterally.
    Leading,
    /// Every wheelset and every body that carries wheelsets (the bogie
    /// frames; the body of a two-axle vehicle) displaced equally.
    InPhase,
    /// The same with the rear half of the vehicle (behind the wheelsets'
    /// mean position) displaced the other way: bogies in opposite phase.
    AntiPhase,
    /// The central equilibrium's least damped oscillatory mode at the
    /// starting speed, positions and rates, scaled to the amplitude.
    Mode,
}

impl PatternKind {
    /// Every pattern, in the order the search uses.
    pub const ALL: [PatternKind; 4] = [PatternKind::Leading, PatternKind::InPhase, PatternKind::AntiPhase, PatternKind::Mode];

    /// The name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            PatternKind::Leading => "leading",
            PatternKind::InPhase => "in-phase",
            PatternKind::AntiPhase => "anti-phase",
            PatternKind::Mode => "mode",
        }
    }

    /// A description for reports.
    pub fn describe(self) -> &'static str {
        match self {
            PatternKind::Leading => "leading wheelset",
            PatternKind::InPhase => "wheelsets and frames in phase",
            PatternKind::AntiPhase => "bogies in opposite phase",
            PatternKind::Mode => "least damped linear mode",
        }
    }
}

impl std::str::FromStr for PatternKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        PatternKind::ALL.iter().copied().find(|p| p.name() == s).ok_or_else(|| {
            format!("unknown pattern '{s}': one of {}", PatternKind::ALL.iter().map(|p| p.name()).collect::<Vec<_>>().join(", "))
        })
    }
}

/// A starting state of the branch search.
#[derive(Debug, Clone, PartialEq)]
pub struct Pattern {
    /// Its shape.
    pub kind: PatternKind,
    /// The largest lateral displacement of a wheelset in it, m.
    pub amplitude: f64,
    /// The state vector.
    pub state: Vec<f64>,
}

/// The starting state of `kind` with wheelset amplitude `amplitude` (m) for
/// the model of `asm`; `speed` and `mu` give the linear mode of
/// [`PatternKind::Mode`]. None when the vehicle has nothing to displace in
/// that shape (e.g. no oscillatory mode).
pub fn pattern(asm: &Assembly, model: &NonlinearModel, kind: PatternKind, amplitude: f64, speed: f64, mu: f64) -> Option<Pattern> {
    let mut x = vec![0.0; model.n_states()];
    let forward = asm.direction >= 0.0;
    match kind {
        PatternKind::Leading => {
            let lead = asm.wheelsets.iter().max_by(|a, b| {
                let (xa, xb) = if forward { (a.x, b.x) } else { (-a.x, -b.x) };
                xa.total_cmp(&xb)
            })?;
            x[lead.iy] = amplitude;
        }
        PatternKind::InPhase | PatternKind::AntiPhase => {
            let centre = asm.wheelsets.iter().map(|w| w.x).sum::<f64>() / asm.wheelsets.len().max(1) as f64;
            let sign = |xp: f64| {
                if kind == PatternKind::InPhase {
                    1.0
                } else if (xp - centre).abs() < 1e-9 {
                    0.0
                } else {
                    (xp - centre).signum()
                }
            };
            for w in &asm.wheelsets {
                x[w.iy] = amplitude * sign(w.x);
            }
            for (i, b) in asm.bodies.iter().enumerate() {
                if let Some(iy) = b.iy
                    && carries_wheelsets(asm, i)
                {
                    x[iy] = amplitude * sign(b.x);
                }
            }
            if x.iter().all(|v| *v == 0.0) {
                return None;
            }
        }
        PatternKind::Mode => {
            let j = linearise::central_jacobian(model, speed, mu);
            let lambda = crate::dynamics::eigen::matrix_eigenvalues(&j)
                .into_iter()
                .filter(|e| e.re.is_finite() && e.im > 1e-6 * e.norm().max(1e-9))
                .max_by(|a, b| a.re.total_cmp(&b.re))?;
            let v = eigenvector(&j.map(|e| Complex::new(e, 0.0)), lambda);
            // Scale (complex factor) so that the largest wheelset lateral
            // component is `amplitude` and real at t = 0.
            let big = asm.wheelsets.iter().map(|w| v[w.iy]).max_by(|a, b| a.norm().total_cmp(&b.norm()))?;
            if !(big.norm() > 0.0) {
                return None;
            }
            let scale = Complex::new(amplitude, 0.0) / big;
            for (xi, vi) in x.iter_mut().zip(v.iter()) {
                *xi = (vi * scale).re;
            }
        }
    }
    Some(Pattern { kind, amplitude, state: x })
}

/// True when some suspension element joins body `b` to a wheelset (a bogie
/// frame, or the body of a vehicle without bogies).
fn carries_wheelsets(asm: &Assembly, b: usize) -> bool {
    let body_coords: Vec<usize> = asm.coords.iter().enumerate().filter(|(_, c)| c.body == Some(b)).map(|(i, _)| i).collect();
    asm.elements.iter().any(|e| {
        let on_body = body_coords.iter().any(|&i| e.row[i] != 0.0);
        let on_wheelset = asm.wheelsets.iter().any(|w| e.row[w.iy] != 0.0 || e.row[w.iy + 1] != 0.0);
        on_body && on_wheelset
    })
}
