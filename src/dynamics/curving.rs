//! Linear steady curving (Wickens §6.4–6.5, docs/EQUATIONS.md §5): the equilibrium of
//! the linear vehicle on a curve of constant curvature and cant.
//!
//! Coordinates are measured from the local track centreline and tangent, so
//! a wheelset that is radial has ψ = 0 and its angle of attack is −ψ; the
//! pure-rolling (Redtenbacher) position of a free wheelset is
//! `y = −r0·l·κ/λ` (outwards, docs/EQUATIONS.md §5).

use super::linear::{GRAVITY, LinearModel, Side, WheelsetMotion, linear_wheel_creep};
use crate::vehicle::Assembly;

/// Steady state of one wheelset.
#[derive(Debug, Clone)]
pub struct WheelsetCurving {
    /// Lateral displacement, m (negative: outwards on a left-hand curve).
    pub y: f64,
    /// Yaw from the local radial direction, rad.
    pub psi: f64,
    /// Pure-rolling displacement −r0·l·κ/λ, m (NaN for λ = 0).
    pub rolling_line: f64,
    /// Longitudinal creep force, left and right wheel, N
    /// ([`linear_wheel_creep`]).
    pub fx: [f64; 2],
    /// Lateral creep force, left and right wheel, N, with the spin part of
    /// the whole contact angle ([`linear_wheel_creep`]: each wheel carries
    /// ±f23·δ0/r0 even when the wheelset is central; it cancels in the sum).
    pub fy: [f64; 2],
}

/// Steady curving of the whole vehicle.
#[derive(Debug, Clone)]
pub struct Curving {
    /// Curvature, 1/m.
    pub curvature: f64,
    /// Cant, rad.
    pub cant: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Cant deficiency acceleration V²κ − g·φ0, m/s².
    pub cant_deficiency: f64,
    /// All coordinates.
    pub q: Vec<f64>,
    /// Per wheelset.
    pub wheelsets: Vec<WheelsetCurving>,
    /// Force of every suspension element (stiffness × extension), N or N·m.
    pub element_forces: Vec<(String, f64)>,
    /// True when every wheel rolls without longitudinal and lateral creepage
    /// (to 1e-9 of l·|κ|): perfect steering, the wheelsets radial on their
    /// rolling lines. The coned wheels' spin creepage remains (and with it
    /// each wheel's spin force ±f23·δ0/r0, see [`WheelsetCurving::fy`]).
    pub perfect_steering: bool,
}

/// Solves the linear equilibrium on a curve of `curvature` (1/m, positive
/// left) with `cant` (rad) at `speed` (m/s). None if the stiffness is singular.
pub fn steady_curving(asm: &Assembly, model: &LinearModel, curvature: f64, cant: f64, speed: f64) -> Option<Curving> {
    let k = model.stiffness();
    let nw = asm.wheelsets.len();
    let q_force = model.forcing(&vec![0.0; nw], curvature, cant, speed);
    let q = k.lu().solve(&q_force)?;
    let dir = model.direction;
    let mut wheelsets = Vec::new();
    let mut perfect_steering = true;
    // A steady state has no rates: the speed divides only zeros in the creepages.
    let v = speed.abs().max(f64::MIN_POSITIVE);
    for w in &asm.wheelsets {
        let (y, psi) = (q[w.iy], q[w.iy + 1]);
        let motion = WheelsetMotion { y, psi, curvature, ..WheelsetMotion::default() };
        let creep = [Side::Left, Side::Right].map(|side| linear_wheel_creep(w, dir, v, &motion, side));
        let (fx, fy) = (creep.map(|c| c.fx), creep.map(|c| c.fy));
        // Pure rolling: no longitudinal or lateral creepage on either wheel,
        // relative to the creepage l·κ that a wheelset off its rolling line meets.
        let tol = 1e-9 * (w.l * curvature.abs()).max(1e-12);
        perfect_steering &= creep.iter().all(|c| c.xi_x.abs() <= tol && c.xi_y.abs() <= tol);
        wheelsets.push(WheelsetCurving { y, psi, rolling_line: -w.r0 * w.l * curvature / w.lambda, fx, fy });
    }
    let element_forces = asm
        .elements
        .iter()
        .map(|e| {
            let ext: f64 = e.row.iter().zip(q.iter()).map(|(a, x)| a * x).sum::<f64>() + e.curvature * curvature;
            (e.name.clone(), e.stiffness * ext)
        })
        .collect();
    Some(Curving {
        curvature,
        cant,
        speed,
        cant_deficiency: speed * speed * curvature - GRAVITY * cant,
        q: q.iter().copied().collect(),
        wheelsets,
        element_forces,
        perfect_steering,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle;

    /// A single wheelset with no restraint, no gravitational/spin terms and no
    /// cant deficiency rolls on the curve at Redtenbacher's rolling line
    /// y = −r0·l·κ/λ, radially, without creep (docs/EQUATIONS.md §5, Wickens Fig 1.2).
    #[test]
    fn free_wheelset_takes_the_rolling_line() {
        let mut d = vehicle::load("wickens-wheelset").unwrap();
        for p in ["ky", "kpsi", "epsilon", "delta0", "f23"] {
            d.set(p, 0.0).unwrap();
        }
        let asm = Assembly::new(&d).unwrap();
        let m = LinearModel::new(&asm);
        let (r0, v) = (1.0 / 1000.0, 20.0);
        // Cant that balances the centripetal acceleration exactly.
        let cant = v * v * r0 / GRAVITY;
        let c = steady_curving(&asm, &m, r0, cant, v).unwrap();
        let w = &c.wheelsets[0];
        let expected = -0.45 * 0.7452 / (1000.0 * 0.1143);
        assert!((w.y - expected).abs() < 1e-12, "{} vs {}", w.y, expected);
        assert!(w.psi.abs() < 1e-12);
        assert!(c.perfect_steering);
        assert!(c.cant_deficiency.abs() < 1e-12);
    }

    /// The restrained wheelset under cant deficiency: the lateral creep force
    /// and the springs carry the centripetal force m·(V²κ − gφ0), and the
    /// wheelset is no longer on the rolling line.
    #[test]
    fn cant_deficiency_is_carried_by_creep_and_springs() {
        let d = vehicle::load("wickens-wheelset").unwrap();
        let asm = Assembly::new(&d).unwrap();
        let m = LinearModel::new(&asm);
        let (kappa, v) = (1.0 / 600.0, 25.0);
        let c = steady_curving(&asm, &m, kappa, 0.0, v).unwrap();
        let w = &c.wheelsets[0];
        let creep_y: f64 = w.fy.iter().sum();
        let spring: f64 = c.element_forces.iter().filter(|(n, _)| n.starts_with("lateral")).map(|(_, f)| f).sum();
        // Lateral balance: creep + gravitational stiffness + spring + centripetal = 0.
        let grav = -100.6e3 * 6.423 / 0.7452 * w.y;
        let centripetal = -1250.0 * v * v * kappa;
        let sum = creep_y + grav - spring + centripetal;
        assert!(sum.abs() < 1e-6 * centripetal.abs(), "residual {sum}");
        assert!(!c.perfect_steering);
    }
}
