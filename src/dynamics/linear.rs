//! The linear equations of motion of docs/EQUATIONS.md §3–4:
//!
//! ```text
//! A·q̈ + (B/V + D + G·V)·q̇ + (C_creep + C_grav + E)·q = Q(t)
//! ```
//!
//! V is the speed magnitude. Running in reverse is the vehicle turned round:
//! each wheelset's creep and gyroscopic terms are those of the forward
//! wheelset seen with y → −y (ψ unchanged), so their y–ψ cross terms change
//! sign and their diagonal terms do not. For the simplified equations
//! (f23 = 0) this is §9.2's rule that the creep stiffness terms change sign;
//! with f23 ≠ 0 it keeps a fore-aft symmetric vehicle equally stable both
//! ways. The forcing Q comes from the track: lateral alignment
//! y0 under each wheelset, curvature κ and cant φ0 (docs/EQUATIONS.md §5).

use crate::vehicle::{Assembly, Wheelset};
use nalgebra::{DMatrix, DVector};

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.81;

/// The matrices of the linear vehicle, assembled once from an [`Assembly`].
#[derive(Debug, Clone)]
pub struct LinearModel {
    /// Number of coordinates q.
    pub n: usize,
    /// Coordinate names.
    pub names: Vec<String>,
    /// Inertia matrix A.
    pub mass: DMatrix<f64>,
    /// Creep damping B (multiplied by 1/V).
    pub creep_damping: DMatrix<f64>,
    /// Creep and spin stiffness (cross terms change sign in reverse).
    pub creep_stiffness: DMatrix<f64>,
    /// Gravitational stiffness.
    pub gravity_stiffness: DMatrix<f64>,
    /// Gyroscopic matrix G (multiplied by V; changes sign in reverse).
    pub gyroscopic: DMatrix<f64>,
    /// Suspension damping D = aᵀ·diag(c)·a.
    pub susp_damping: DMatrix<f64>,
    /// Suspension stiffness E = aᵀ·diag(k)·a.
    pub susp_stiffness: DMatrix<f64>,
    /// Generalised force per unit alignment y0 under each wheelset (n × wheelsets),
    /// creep part …
    pub y0_creep: DMatrix<f64>,
    /// … and gravitational part.
    pub y0_gravity: DMatrix<f64>,
    /// Generalised force per unit curvature from creep.
    pub kappa_creep: DVector<f64>,
    /// Generalised force per unit curvature from the strained suspension.
    pub kappa_susp: DVector<f64>,
    /// Mass on each lateral coordinate: the centripetal force is −mass·(V²κ − g·φ0).
    pub lateral_mass: DVector<f64>,
    /// +1 forward, −1 reverse.
    pub direction: f64,
    /// Index of each wheelset's y coordinate.
    pub wheelset_y: Vec<usize>,
    /// Dampers in series with a spring: each adds an internal coordinate u
    /// (the damper's own extension) after [q, q̇] in the state vector.
    pub series: Vec<SeriesBranch>,
    /// Rows of the actuator elements, in element order: an actuator force F
    /// is the generalised force rowᵀ·F.
    pub actuator_rows: Vec<DVector<f64>>,
}

/// A damper c in series with a spring ks on the row a: force
/// F = ks·(a·q + a_κ·κ − u) = c·u̇.
#[derive(Debug, Clone)]
pub struct SeriesBranch {
    /// The row a.
    pub row: DVector<f64>,
    /// Extension per unit curvature a_κ.
    pub curvature: f64,
    /// Series stiffness ks.
    pub stiffness: f64,
    /// Damping c.
    pub damping: f64,
}

/// Forcing of the first-order system per unit input (see
/// [`LinearModel::forcing_gains`]); every column has the state's length.
#[derive(Debug, Clone)]
pub struct ForcingGains {
    /// Per metre of alignment y0 under each wheelset (states × wheelsets).
    pub y0: DMatrix<f64>,
    /// Per unit curvature κ, 1/m.
    pub kappa: DVector<f64>,
    /// Per radian of cant φ0.
    pub cant: DVector<f64>,
    /// Per N·m of yaw torque on each wheelset (states × wheelsets).
    pub steer: DMatrix<f64>,
    /// Per N (N·m) of force of each actuator (states × actuators).
    pub actuator: DMatrix<f64>,
}

impl LinearModel {
    /// Assembles the matrices of `asm`.
    pub fn new(asm: &Assembly) -> LinearModel {
        let n = asm.coords.len();
        let nw = asm.wheelsets.len();
        let z = || DMatrix::<f64>::zeros(n, n);
        let (mut mass, mut b, mut cc, mut cg, mut g) = (z(), z(), z(), z(), z());
        let (mut y0c, mut y0g) = (DMatrix::zeros(n, nw), DMatrix::zeros(n, nw));
        let mut kappa_creep = DVector::zeros(n);
        let mut lateral_mass = DVector::zeros(n);
        // Sign of the wheelset y–ψ cross terms: −1 in reverse.
        let s = asm.direction;
        for (k, w) in asm.wheelsets.iter().enumerate() {
            let (y, p) = (w.iy, w.iy + 1);
            // Independently rotating wheels carry no longitudinal creep force.
            let f11 = if w.independent_wheels { 0.0 } else { w.f11 };
            mass[(y, y)] = w.mass;
            mass[(p, p)] = w.yaw_inertia;
            lateral_mass[y] = w.mass;
            // lateral: 2f22(ẏ/V − ψ) + 2f23ψ̇/V + (Wε/l − 2f23ε/(l r0))y
            b[(y, y)] += 2.0 * w.f22;
            b[(y, p)] += s * 2.0 * w.f23;
            cc[(y, p)] += s * -2.0 * w.f22;
            let spin = -2.0 * w.f23 * w.epsilon / (w.l * w.r0);
            let grav = w.axle_load * w.epsilon / w.l;
            cc[(y, y)] += spin;
            cg[(y, y)] += grav;
            // yaw: 2f11 l²ψ̇/V + 2f11 l λ y/r0 − 2f23(ẏ/V − ψ) − Wδ0 l ψ + Iy(V/r0)φ_y ẏ
            b[(p, p)] += 2.0 * f11 * w.l * w.l;
            b[(p, y)] += s * -2.0 * w.f23;
            let long = s * 2.0 * f11 * w.l * w.lambda / w.r0;
            cc[(p, y)] += long;
            cc[(p, p)] += 2.0 * w.f23;
            cg[(p, p)] += -w.axle_load * w.delta0 * w.l;
            g[(p, y)] += s * w.spin_inertia * w.roll_per_y() / w.r0;
            // The geometric y-terms act on y − y0.
            y0c[(y, k)] = spin;
            y0g[(y, k)] = grav;
            y0c[(p, k)] = long;
            // Curvature: longitudinal creepage ∓lκ, spin +κ.
            kappa_creep[p] += s * -2.0 * f11 * w.l * w.l;
            kappa_creep[y] += -2.0 * w.f23;
        }
        for body in &asm.bodies {
            if let Some(i) = body.iy {
                mass[(i, i)] = body.mass;
                lateral_mass[i] = body.mass;
            }
            if let Some(i) = body.iphi {
                mass[(i, i)] = body.roll_inertia;
            }
            if let Some(i) = body.ipsi {
                mass[(i, i)] = body.yaw_inertia;
            }
        }
        let (mut d, mut e) = (z(), z());
        let mut kappa_susp = DVector::zeros(n);
        let mut series = Vec::new();
        for el in &asm.elements {
            let a = DVector::from_column_slice(&el.row);
            e += el.stiffness * &a * a.transpose();
            kappa_susp -= el.stiffness * el.curvature * &a;
            match el.series_stiffness {
                None => d += el.damping * &a * a.transpose(),
                Some(ks) => series.push(SeriesBranch { row: a, curvature: el.curvature, stiffness: ks, damping: el.damping }),
            }
        }
        LinearModel {
            n,
            names: asm.coords.iter().map(|c| c.name.clone()).collect(),
            mass,
            creep_damping: b,
            creep_stiffness: cc,
            gravity_stiffness: cg,
            gyroscopic: g,
            susp_damping: d,
            susp_stiffness: e,
            y0_creep: y0c,
            y0_gravity: y0g,
            kappa_creep,
            kappa_susp,
            lateral_mass,
            direction: asm.direction,
            wheelset_y: asm.wheelsets.iter().map(|w| w.iy).collect(),
            series,
            actuator_rows: asm.elements.iter().filter(|e| e.actuator).map(|e| DVector::from_column_slice(&e.row)).collect(),
        }
    }

    /// Length of the first-order state [q, q̇, u].
    pub fn n_states(&self) -> usize {
        2 * self.n + self.series.len()
    }

    /// Total stiffness C_creep + C_grav + E (without the series branches,
    /// which carry no force in a steady state).
    pub fn stiffness(&self) -> DMatrix<f64> {
        &self.creep_stiffness + &self.gravity_stiffness + &self.susp_stiffness
    }

    /// Total damping B/V + D + G·V at speed `v` (> 0).
    pub fn damping(&self, v: f64) -> DMatrix<f64> {
        &self.creep_damping / v + &self.susp_damping + &self.gyroscopic * v
    }

    /// The first-order state matrix for x = [q, q̇, u] at speed `v`:
    /// ẋ = S·x + f(t) with f from [`LinearModel::state_forcing`].
    pub fn state_matrix(&self, v: f64) -> DMatrix<f64> {
        let n = self.n;
        let ns = self.n_states();
        let minv = self.mass_inverse();
        let mut k = self.stiffness();
        for sb in &self.series {
            k += sb.stiffness * &sb.row * sb.row.transpose();
        }
        let mut s = DMatrix::zeros(ns, ns);
        s.view_mut((0, n), (n, n)).fill_with_identity();
        s.view_mut((n, 0), (n, n)).copy_from(&(-&minv * k));
        s.view_mut((n, n), (n, n)).copy_from(&(-&minv * self.damping(v)));
        for (j, sb) in self.series.iter().enumerate() {
            let c = 2 * n + j;
            // q-equations: +aᵀ·ks·u; u-equation: u̇ = (ks/c)(a·q − u).
            let coupling = &minv * &sb.row * sb.stiffness;
            s.view_mut((n, c), (n, 1)).copy_from(&coupling);
            let rate = sb.stiffness / sb.damping;
            for i in 0..n {
                s[(c, i)] = rate * sb.row[i];
            }
            s[(c, c)] = -rate;
        }
        s
    }

    /// The forcing of the first-order system for the track input (see
    /// [`LinearModel::forcing`]): [0; A⁻¹Q; (ks/c)·a_κ·κ].
    pub fn state_forcing(&self, y0: &[f64], kappa: f64, cant: f64, v: f64) -> DVector<f64> {
        let n = self.n;
        let mut f = DVector::zeros(self.n_states());
        f.rows_mut(n, n).copy_from(&(self.mass_inverse() * self.forcing(y0, kappa, cant, v)));
        for (j, sb) in self.series.iter().enumerate() {
            f[2 * n + j] = sb.stiffness / sb.damping * sb.curvature * kappa;
        }
        f
    }

    /// The forcing of the first-order system per unit of each input at speed
    /// `v`, so that [`LinearModel::state_forcing`]`(y0, κ, φ0, v)` is
    /// `y0_gain·y0 + kappa·κ + cant·φ0`; `steer` adds a yaw torque (N·m) on
    /// each wheelset's ψ coordinate. A⁻¹ is formed once here: a caller that
    /// steps at a constant speed builds these once and reuses them.
    pub fn forcing_gains(&self, v: f64) -> ForcingGains {
        let n = self.n;
        let ns = self.n_states();
        let nw = self.wheelset_y.len();
        let minv = self.mass_inverse();
        let mut y0 = DMatrix::zeros(ns, nw);
        y0.rows_mut(n, n).copy_from(&(&minv * (&self.y0_creep + &self.y0_gravity)));
        // Q per unit κ: creep and suspension terms, the series springs'
        // preload, and the centripetal term −m·V².
        let mut q_kappa = &self.kappa_creep + &self.kappa_susp - &self.lateral_mass * (v * v);
        for sb in &self.series {
            q_kappa -= &sb.row * (sb.stiffness * sb.curvature);
        }
        let mut kappa = DVector::zeros(ns);
        kappa.rows_mut(n, n).copy_from(&(&minv * q_kappa));
        for (j, sb) in self.series.iter().enumerate() {
            kappa[2 * n + j] = sb.stiffness / sb.damping * sb.curvature;
        }
        let mut cant = DVector::zeros(ns);
        cant.rows_mut(n, n).copy_from(&(&minv * (&self.lateral_mass * GRAVITY)));
        let mut steer = DMatrix::zeros(ns, nw);
        for (k, &iy) in self.wheelset_y.iter().enumerate() {
            steer.view_mut((n, k), (n, 1)).copy_from(&minv.column(iy + 1));
        }
        let mut actuator = DMatrix::zeros(ns, self.actuator_rows.len());
        for (j, row) in self.actuator_rows.iter().enumerate() {
            actuator.view_mut((n, j), (n, 1)).copy_from(&(&minv * row));
        }
        ForcingGains { y0, kappa, cant, steer, actuator }
    }

    /// A⁻¹ (A is diagonal for the coordinates used here, but need not be).
    pub fn mass_inverse(&self) -> DMatrix<f64> {
        self.mass.clone().try_inverse().expect("the inertia matrix is positive definite")
    }

    /// Generalised force Q for the track input: alignment `y0[k]` under
    /// wheelset k (m), curvature `kappa` (1/m), cant `cant` (rad), speed `v`.
    pub fn forcing(&self, y0: &[f64], kappa: f64, cant: f64, v: f64) -> DVector<f64> {
        let y0 = DVector::from_column_slice(y0);
        let mut q = (&self.y0_creep + &self.y0_gravity) * y0;
        q += &self.kappa_creep * kappa + &self.kappa_susp * kappa;
        for sb in &self.series {
            q -= &sb.row * (sb.stiffness * sb.curvature * kappa);
        }
        q -= &self.lateral_mass * (v * v * kappa - GRAVITY * cant);
        q
    }
}

/// A wheel of a wheelset: left at y = +l, right at y = −l.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The wheel at +l (towards +y).
    Left,
    /// The wheel at −l.
    Right,
}

impl Side {
    /// σ = +1 for the left wheel, −1 for the right.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
}

/// What a wheelset's linear creepages depend on (docs/EQUATIONS.md §2), in the
/// vehicle's own axes, measured from the local track centreline and tangent.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelsetMotion {
    /// Lateral displacement from the rails' alignment, y − y0, m.
    pub y: f64,
    /// Yaw from the local track tangent, rad.
    pub psi: f64,
    /// Lateral velocity ẏ, m/s.
    pub y_rate: f64,
    /// Yaw rate ψ̇, rad/s.
    pub psi_rate: f64,
    /// Curvature of the track, 1/m (positive towards +y).
    pub curvature: f64,
}

/// One wheel's creepages and Kalker's linear creep forces on the wheel
/// (from the rail), in the vehicle's axes: x towards the vehicle's front
/// (against the running direction in reverse), y towards +y, in the contact
/// plane of the linear theory (the track plane; the normal force's lateral
/// component −σ·N·sin δ is not part of them).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelCreep {
    /// Longitudinal creepage ξx (0 on independently rotating wheels).
    pub xi_x: f64,
    /// Lateral creepage ξy.
    pub xi_y: f64,
    /// Spin creepage ω, 1/m.
    pub spin: f64,
    /// Longitudinal creep force Fx = −f11·ξx, N.
    pub fx: f64,
    /// Lateral creep force Fy = −f22·ξy − f23·ω, N.
    pub fy: f64,
    /// Spin creep moment about the contact normal, Mz = f23·ξy in the
    /// running direction's frame (the f33 term omitted, as in the equations
    /// of motion), N·m.
    pub mz: f64,
}

/// The creepages and linear creep forces of one wheel of wheelset `w`
/// running at `speed` (m/s, > 0) with `direction` +1 (forward) or −1
/// (reverse): Kalker's linear laws of docs/EQUATIONS.md §2 with the curve terms, the
/// forces whose sums over the two wheels are the creep terms of
/// [`LinearModel`] (every creep entry of its matrices is such a sum).
///
/// With σ = ±1 (left, right), d the direction and δσ = δ0 + σ·ε·y/l:
///
/// ```text
/// ξx = σ·(−l·ψ̇/V + d·(−λ·y/r0 − l·κ))      (0 with independently rotating wheels)
/// ξy = ẏ/V − d·ψ
/// ω  = d·ψ̇/V + κ − σ·δσ/r0
/// Fx = −f11·ξx,  Fy = −f22·ξy − f23·ω,  Mz = d·f23·ξy
/// ```
///
/// The spin term keeps the whole contact angle δσ, δ0 included, as
/// docs/EQUATIONS.md §2 writes it (ω = ψ̇/V ∓ δj/rj): a coned wheel rolling centrally
/// turns about its contact normal at ∓V·sin δ0/r0, so each wheel carries a
/// lateral spin force ±f23·δ0/r0 towards its field side (about 2 kN on the
/// book's wheelset), which offsets part of its normal force's lateral
/// component N·sin δ0. The two cancel only in the wheelset's sum, which is
/// why the equations of motion (docs/EQUATIONS.md §3) show just the spin stiffness
/// −2·f23·ε/(l·r0). A per-wheel force without δ0 would be that of a wheel
/// with no central contact angle, not of the wheel modelled. The spin term
/// divides by r0, not r0 ± λy: the equations of motion keep the first order
/// in y only (r would add ∓f23·δ0·λ·y/r0², which they omit).
///
/// Reverse running is the vehicle turned round: the creepages are those of
/// the forward wheel in the rolling frame (x, y turned by 180°), so the y–ψ
/// cross terms change sign, as in [`LinearModel`].
pub fn linear_wheel_creep(w: &Wheelset, direction: f64, speed: f64, motion: &WheelsetMotion, side: Side) -> WheelCreep {
    let (s, d, v) = (side.sign(), direction, speed);
    let m = motion;
    let xi_x = if w.independent_wheels { 0.0 } else { s * (-w.l * m.psi_rate / v + d * (-w.lambda * m.y / w.r0 - w.l * m.curvature)) };
    let xi_y = m.y_rate / v - d * m.psi;
    let delta = w.delta0 + s * w.epsilon * m.y / w.l;
    let spin = d * m.psi_rate / v + m.curvature - s * delta / w.r0;
    WheelCreep { xi_x, xi_y, spin, fx: -w.f11 * xi_x, fy: -w.f22 * xi_y - w.f23 * spin, mz: d * w.f23 * xi_y }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle;

    /// The per-unit gains add up to `state_forcing` (which goes through
    /// `forcing`, the generalised force, and A⁻¹ on its own), on a vehicle
    /// with series branches, and the steering gain is A⁻¹'s ψ column.
    #[test]
    fn forcing_gains_reproduce_state_forcing() {
        // A wheelset with a body hung on a damper in series with a spring.
        let maxwell = format!(
            "{}\n[[body]]\nname = \"b\"\nmass = 900\nfreedoms = [\"y\"]\n\n\
             [[element]]\nname = \"maxwell\"\nkind = \"lateral\"\na = \"b\"\nb = \"w1\"\ndamping = 2e4\nseries_stiffness = 4e5\n",
            include_str!("../vehicle/builtin/wickens-wheelset.toml")
        );
        let descs = [
            ("wickens-three-axle", vehicle::load("wickens-three-axle").unwrap()),
            ("manchester-coach", vehicle::load("manchester-coach").unwrap()),
            ("maxwell", vehicle::Description::from_toml(&maxwell, "maxwell").unwrap()),
        ];
        for (name, d) in descs {
            let asm = vehicle::Assembly::new(&d).unwrap();
            let m = LinearModel::new(&asm);
            let (v, kappa, cant) = (37.0, 1.0 / 900.0, 0.05);
            let y0: Vec<f64> = (0..asm.wheelsets.len()).map(|k| 1e-3 * (k as f64 + 1.0) * (-1f64).powi(k as i32)).collect();
            let g = m.forcing_gains(v);
            let sum = &g.y0 * DVector::from_column_slice(&y0) + &g.kappa * kappa + &g.cant * cant;
            let direct = m.state_forcing(&y0, kappa, cant, v);
            let scale = direct.amax();
            assert!(scale > 0.0);
            assert!((&sum - &direct).amax() <= 1e-12 * scale, "{name}: {sum} vs {direct}");
            assert_eq!(name == "maxwell", !m.series.is_empty());
            let iy = m.wheelset_y[0];
            assert_eq!(g.steer[(m.n + iy + 1, 0)], 1.0 / m.mass[(iy + 1, iy + 1)]);
        }
    }

    #[test]
    fn suspension_matrices_are_symmetric_and_wheelset_terms_follow_theory() {
        let asm = vehicle::Assembly::new(&vehicle::load("wickens-three-axle").unwrap()).unwrap();
        let m = LinearModel::new(&asm);
        assert_eq!(m.n, 9);
        assert!((&m.susp_stiffness - m.susp_stiffness.transpose()).amax() == 0.0);
        // docs/EQUATIONS.md §3: B[y,y] = 2 f22, B[ψ,ψ] = 2 f11 l², C[ψ,y] = 2 f11 l λ / r0.
        let (y, p) = (0, 1);
        assert_eq!(m.creep_damping[(y, y)], 2.0 * 8.06e6);
        assert!((m.creep_damping[(p, p)] - 2.0 * 8.83e6 * 0.7452f64.powi(2)).abs() < 1e-6);
        assert!((m.creep_stiffness[(p, y)] - 2.0 * 8.83e6 * 0.7452 * 0.1143 / 0.45).abs() < 1e-6);
        // The kt shear spring row y1 − 2h*ψ1 − y3 − 2h*ψ3 couples ψ1 and ψ3 with +kt (2h*)².
        let (p1, p3) = (asm.coord("w1.psi").unwrap(), asm.coord("w3.psi").unwrap());
        let kt = 0.2e6;
        assert!((m.susp_stiffness[(p1, p3)] - kt * (2.0 * 4.125f64).powi(2)).abs() < 1e-6);
    }
    /// A wheelset of round numbers for hand calculations.
    fn hand_wheelset(independent_wheels: bool) -> Wheelset {
        Wheelset {
            name: "hand".into(),
            x: 0.0,
            mass: 1000.0,
            yaw_inertia: 500.0,
            spin_inertia: 100.0,
            r0: 0.5,
            l: 0.75,
            lambda: 0.2,
            delta0: 0.1,
            epsilon: 2.0,
            axle_load: 1e5,
            f11: 1e7,
            f22: 8e6,
            f23: 2e4,
            f33: 10.0,
            independent_wheels,
            iy: 0,
        }
    }

    /// docs/EQUATIONS.md §2 by hand for r0 = 0.5 m, l = 0.75 m, λ = 0.2, δ0 = 0.1,
    /// ε = 2, f11 = 10 MN, f22 = 8 MN, f23 = 20 kN·m at V = 25 m/s, κ = 1/500
    /// and y = 2 mm, ψ = 1 mrad, ẏ = 0.05 m/s, ψ̇ = 0.02 rad/s:
    /// lψ̇/V = 0.0006, λy/r0 = 0.0008, lκ = 0.0015, ẏ/V = 0.002, ψ̇/V = 0.0008,
    /// δ_L/r0 = (0.1 + 2·0.002/0.75)/0.5 = 0.2 + 0.032/3, δ_R/r0 = 0.2 − 0.032/3.
    /// Forward: ξx = ∓0.0029, ξy = 0.001, ω_L = 0.0028 − δ_L/r0,
    /// ω_R = 0.0028 + δ_R/r0. Reverse (ψ̇/V and ψ, λy/r0 + lκ change sign):
    /// ξx = ±0.0017, ξy = 0.003, ω_L = 0.0012 − δ_L/r0, ω_R = 0.0012 + δ_R/r0,
    /// Mz = −f23·ξy. In both, Fy_L − Fy_R = 2·f23·δ0/r0 = 8000 N: the spin
    /// of the central contact angle.
    #[test]
    fn wheel_creep_by_hand() {
        let motion = WheelsetMotion { y: 2e-3, psi: 1e-3, y_rate: 0.05, psi_rate: 0.02, curvature: 2e-3 };
        let (dl, dr) = (0.2 + 0.032 / 3.0, 0.2 - 0.032 / 3.0);
        // (direction, side, ξx, ξy, ω, Mz)
        let cases = [
            (1.0, Side::Left, -0.0029, 0.001, 0.0028 - dl, 20.0),
            (1.0, Side::Right, 0.0029, 0.001, 0.0028 + dr, 20.0),
            (-1.0, Side::Left, 0.0017, 0.003, 0.0012 - dl, -60.0),
            (-1.0, Side::Right, -0.0017, 0.003, 0.0012 + dr, -60.0),
        ];
        for independent in [false, true] {
            let w = hand_wheelset(independent);
            for (d, side, xi_x, xi_y, spin, mz) in cases {
                let c = linear_wheel_creep(&w, d, 25.0, &motion, side);
                let xi_x = if independent { 0.0 } else { xi_x };
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
                let what = format!("direction {d}, {side:?}, independent {independent}: {c:?}");
                assert!(close(c.xi_x, xi_x) && close(c.xi_y, xi_y) && close(c.spin, spin), "{what}");
                assert!(close(c.fx, -1e7 * xi_x), "{what}");
                assert!(close(c.fy, -8e6 * xi_y - 2e4 * spin), "{what}");
                assert!(close(c.mz, mz), "{what}");
            }
            for d in [1.0, -1.0] {
                let (l, r) = (linear_wheel_creep(&w, d, 25.0, &motion, Side::Left), linear_wheel_creep(&w, d, 25.0, &motion, Side::Right));
                assert!((l.fy - r.fy - 8000.0).abs() < 1e-9, "Fy_L − Fy_R = {}", l.fy - r.fy);
            }
        }
    }

    /// The two wheels' creep forces add up to the creep terms of the
    /// assembled matrices (built entry by entry from docs/EQUATIONS.md §3, not from the
    /// per-wheel function): lateral Fy_L + Fy_R and yaw Σ(−σ·l·Fx + Mz) equal
    /// −(B/V)·q̇ − C_creep·q + κ·kappa_creep + y0_creep·y0 on every
    /// wheelset's rows, forward and in reverse, for the three-axle vehicle and
    /// a two-axle vehicle of unequal wheelsets, one with independently
    /// rotating wheels.
    #[test]
    fn wheel_creep_forces_add_up_to_the_creep_matrices() {
        let own = r#"
name = "unequal two-axle"
description = "test vehicle"
reference = "none"
speed = 30.0

[parameters]
mb = { value = 9000.0 }

[[wheelset]]
name = "w1"
x = 3.0
r0 = 0.46
l = 0.75
lambda = 0.25
delta0 = 0.08
epsilon = 9.0
W = 60e3
f11 = 7e6
f22 = 6e6
f23 = 12e3
f33 = 15.0
mass = 1100
yaw_inertia = 600
spin_inertia = 120

[[wheelset]]
name = "w2"
x = -3.0
r0 = 0.38
l = 0.72
lambda = 0.05
delta0 = 0.02
epsilon = 1.5
W = 50e3
f11 = 5e6
f22 = 4.5e6
f23 = 8e3
f33 = 9.0
mass = 900
yaw_inertia = 400
spin_inertia = 80
independent_wheels = true

[[body]]
name = "body"
mass = "mb"
roll_inertia = 9000
yaw_inertia = 60000

[[element]]
name = "lateral w1"
kind = "lateral"
a = "w1"
b = "body"
stiffness = 3e5

[[element]]
name = "lateral w2"
kind = "lateral"
a = "w2"
b = "body"
stiffness = 3e5
"#;
        let own = vehicle::Description::from_toml(own, "own").unwrap();
        let three = vehicle::load("wickens-three-axle").unwrap();
        for (name, base) in [("wickens-three-axle", three), ("unequal two-axle", own)] {
            for direction in [vehicle::Direction::Forward, vehicle::Direction::Reverse] {
                let mut desc = base.clone();
                desc.direction = direction;
                let asm = Assembly::new(&desc).unwrap();
                let m = LinearModel::new(&asm);
                let (v, kappa) = (33.0, 1.0 / 700.0);
                let q = DVector::from_fn(m.n, |i, _| 1e-3 * ((i as f64 + 1.0) * 0.7).sin());
                let qd = DVector::from_fn(m.n, |i, _| 2e-2 * ((i as f64 + 1.0) * 1.3).cos());
                let y0: Vec<f64> = (0..asm.wheelsets.len()).map(|k| 4e-4 * (k as f64 - 0.5)).collect();
                let from_matrices = -(&m.creep_damping * &qd) / v - &m.creep_stiffness * &q
                    + &m.kappa_creep * kappa
                    + &m.y0_creep * DVector::from_column_slice(&y0);
                for (k, w) in asm.wheelsets.iter().enumerate() {
                    let motion =
                        WheelsetMotion { y: q[w.iy] - y0[k], psi: q[w.iy + 1], y_rate: qd[w.iy], psi_rate: qd[w.iy + 1], curvature: kappa };
                    let c = [Side::Left, Side::Right].map(|s| linear_wheel_creep(w, m.direction, v, &motion, s));
                    let lateral = c[0].fy + c[1].fy;
                    let yaw: f64 = c.iter().zip([Side::Left, Side::Right]).map(|(c, s)| -s.sign() * w.l * c.fx + c.mz).sum();
                    let what = format!("{name} {direction:?} wheelset {k}");
                    let (ly, lp) = (from_matrices[w.iy], from_matrices[w.iy + 1]);
                    assert!((lateral - ly).abs() <= 1e-12 * ly.abs().max(1.0), "{what}: ΣFy {lateral} vs {ly}");
                    assert!((yaw - lp).abs() <= 1e-12 * lp.abs().max(1.0), "{what}: yaw {yaw} vs {lp}");
                    assert!(lateral.abs() > 100.0 && yaw.abs() > 1.0, "{what}: a test that cannot fail: {lateral} N, {yaw} N·m");
                }
            }
        }
    }
    /// The nonlinear model (docs/EQUATIONS.md §6: the creepages from the kinematics of
    /// the spinning wheelset, with sin δ of each wheel's contact angle in the
    /// spin), with the coned geometry and the linear creep law, gives each
    /// wheel the same creep forces for a small motion: an independent
    /// implementation of the same per-wheel physics, δ0's spin force
    /// included. Its Fx is along the running direction (d·Fx), its Fy in the
    /// vehicle's axes. Tolerance 1e-5 of the larger force: the nonlinear
    /// kinematics differ in the second order (y ≈ 1e-5 m, ψ ≈ 1e-5 rad: the
    /// gaps are ≈ 1e-6, and 1e-4 at ten times the motion).
    #[test]
    fn wheel_creep_agrees_with_the_nonlinear_model_for_small_motions() {
        use crate::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput, WheelsetOutput};
        for direction in [vehicle::Direction::Forward, vehicle::Direction::Reverse] {
            let mut desc = vehicle::load("wickens-three-axle").unwrap();
            desc.direction = direction;
            let asm = Assembly::new(&desc).unwrap();
            let lin = LinearModel::new(&asm);
            let nl = NonlinearModel::new(&asm, &vehicle::ContactSpec::coned("linear"), std::path::Path::new(".")).unwrap();
            let (v, kappa) = (30.0, 1e-4);
            let mut x = vec![0.0; nl.n_states()];
            for (k, w) in asm.wheelsets.iter().enumerate() {
                let f = k as f64 + 1.0;
                x[w.iy] = 1e-5 * f;
                x[w.iy + 1] = -4e-6 * f;
                x[lin.n + w.iy] = 2e-4 / f;
                x[lin.n + w.iy + 1] = 1e-4 * f;
            }
            let ws = vec![WheelsetInput { kappa, ..WheelsetInput::default() }; asm.wheelsets.len()];
            let mut out = vec![WheelsetOutput::default(); asm.wheelsets.len()];
            nl.outputs(&x, &Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] }, &mut out);
            for (w, o) in asm.wheelsets.iter().zip(&out) {
                let motion = WheelsetMotion {
                    y: x[w.iy],
                    psi: x[w.iy + 1],
                    y_rate: x[lin.n + w.iy],
                    psi_rate: x[lin.n + w.iy + 1],
                    curvature: kappa,
                };
                for (side, nw) in [(Side::Left, &o.left), (Side::Right, &o.right)] {
                    let c = linear_wheel_creep(w, lin.direction, v, &motion, side);
                    let scale = c.fx.abs().max(c.fy.abs());
                    let what = format!("{direction:?} {} {side:?}: linear {c:?}, nonlinear Fx {} Fy {}", w.name, nw.fx, nw.fy);
                    assert!((nw.fx - lin.direction * c.fx).abs() < 1e-5 * scale, "{what}");
                    assert!((nw.fy - c.fy).abs() < 1e-5 * scale, "{what}");
                }
            }
        }
    }
}
