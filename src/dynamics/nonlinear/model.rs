//! The nonlinear model itself: construction, right-hand side, outputs.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)] // index loops over flat matrices; negated comparisons reject NaN

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::contact::creep::{CreepInput, CreepLaw};
use crate::contact::derailment::FlangeSpring;
use crate::contact::error::GeometryError;
use crate::contact::geometry::WheelsetGeometry;
use crate::contact::hertz;
use crate::contact::kalker::{self, ContactPatch, CreepCoefficients};
use crate::contact::profile::ProfileKind;
use crate::contact::read::read_profile;
use crate::contact::table::{ContactTable, LeanPair, LeanPoint, LeanPoints};
use crate::dynamics::linear::{GRAVITY, LinearModel, Side};
use crate::vehicle::{Assembly, ContactSpec, NonlinearElement};

/// Largest number of coordinates q (the right-hand side uses a stack buffer).
pub const MAX_COORDS: usize = 128;
/// Contact angle above which a loaded contact point is a flange contact (table), rad.
pub const FLANGE_ANGLE: f64 = std::f64::consts::FRAC_PI_4;
/// Largest wheelset yaw angle the model accepts, rad (the contact points
/// stay on the wheels' lower halves well beyond it).
pub const MAX_YAW: f64 = 0.3;
/// The gap with which the table marks a missing second point (the rigid
/// point repeated), m: such a point carries nothing.
const NO_POINT: f64 = crate::contact::geometry::SECONDARY_MAX_GAP;
/// Smallest speed used in the creepages, m/s.
pub const MIN_SPEED: f64 = 0.1;

/// Why the nonlinear model could not be built.
#[derive(Debug, thiserror::Error)]
pub enum NonlinearError {
    /// A field of the description or `[contact]` table is unusable.
    #[error("{field}: {reason}")]
    Field {
        /// The field, e.g. `contact.creep_law` or `wheelset[0] 'w1'.spin_inertia`.
        field: String,
        /// Why.
        reason: String,
    },
    /// A profile file could not be read.
    #[error("contact.{field} '{}': {source}", path.display())]
    Profile {
        /// `wheel` or `rail`.
        field: &'static str,
        /// The resolved path.
        path: PathBuf,
        /// The reader's error.
        source: crate::contact::error::ProfileError,
    },
    /// The contact geometry or its table failed.
    #[error("contact geometry of '{wheel}' on '{rail}': {source}")]
    Geometry {
        /// Wheel profile path.
        wheel: String,
        /// Rail profile path.
        rail: String,
        /// The geometry error.
        source: crate::contact::error::GeometryError,
    },
}

/// Why a state lies outside the nonlinear model's validity (what
/// [`NonlinearModel::validity`] reports). Its `Display` is the message
/// users see (CLI, FMU log); wheelsets are counted from 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Validity {
    /// The state vector does not have the model's length.
    StateLength {
        /// Entries given.
        found: usize,
        /// Entries of the model's state.
        expected: usize,
    },
    /// A state component is NaN or infinite.
    NonFiniteState {
        /// Its index in the state vector.
        index: usize,
    },
    /// The speed is not a finite number > 0, m/s.
    Speed(f64),
    /// The friction coefficient is negative or not finite.
    Friction(f64),
    /// A wheelset's yaw angle is beyond ±[`MAX_YAW`] (derailed).
    Yaw {
        /// Wheelset, from 1.
        wheelset: usize,
        /// Its yaw angle, rad.
        psi: f64,
    },
    /// A wheelset's displacement from the track is beyond the contact
    /// table (derailed or flange climbing).
    BeyondTable {
        /// Wheelset, from 1.
        wheelset: usize,
        /// |y − y0|, m.
        offset: f64,
        /// The table's half-width, m.
        ymax: f64,
    },
    /// A wheel's vertical load is not positive (wheel lift).
    WheelLift {
        /// Wheelset, from 1.
        wheelset: usize,
        /// The lifting wheel.
        side: Side,
        /// Its vertical load Q, N.
        load: f64,
        /// The roll moment on the axle, N·m.
        roll_moment: f64,
    },
}

impl std::fmt::Display for Validity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Validity::StateLength { found, expected } => write!(f, "state has {found} entries, the model {expected}"),
            Validity::NonFiniteState { index } => write!(f, "state {index} is not finite"),
            Validity::Speed(v) => {
                write!(f, "speed {v} m/s: the speed must be > 0 (direction = \"reverse\" in the vehicle file runs it backwards)")
            }
            Validity::Friction(mu) => write!(f, "friction coefficient {mu} is not usable"),
            Validity::Yaw { wheelset, psi } => write!(f, "wheelset {wheelset}: yaw angle {psi:.3} rad beyond ±{MAX_YAW} rad (derailed)"),
            Validity::BeyondTable { wheelset, offset, ymax } => write!(
                f,
                "wheelset {wheelset}: |y − y0| = {:.2} mm beyond the contact table (±{:.1} mm): derailed or flange climbing",
                offset * 1e3,
                ymax * 1e3
            ),
            Validity::WheelLift { wheelset, side, load, roll_moment } => {
                let side = match side {
                    Side::Left => "left",
                    Side::Right => "right",
                };
                write!(
                    f,
                    "wheelset {wheelset} {side} wheel: vertical load {load:.0} N ≤ 0 (wheel lift: the roll moment {roll_moment:.0} N·m exceeds what the axle load can balance)"
                )
            }
        }
    }
}

impl std::error::Error for Validity {}

fn field(field: impl Into<String>, reason: impl Into<String>) -> NonlinearError {
    NonlinearError::Field { field: field.into(), reason: reason.into() }
}

/// The track under one wheelset and the torques applied to it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelsetInput {
    /// Lateral alignment of the track under the wheelset, m.
    pub y0: f64,
    /// Track curvature, 1/m (positive: curving left).
    pub kappa: f64,
    /// Cant, rad.
    pub cant: f64,
    /// Spin torque about the axle (traction positive), N·m.
    pub torque: f64,
    /// Yaw torque on the wheelset, N·m.
    pub steer_torque: f64,
}

/// Inputs of one right-hand-side evaluation.
#[derive(Debug, Clone, Copy)]
pub struct Inputs<'a> {
    /// Forward speed V, m/s (> 0: forward running only).
    pub speed: f64,
    /// Coefficient of friction.
    pub mu: f64,
    /// One per wheelset, in the order of the assembly.
    pub wheelsets: &'a [WheelsetInput],
    /// Force of each actuator element (N or N·m), in element order; missing
    /// entries are zero.
    pub actuators: &'a [f64],
}

/// Quantities of one wheel–rail contact.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelOutput {
    /// Normal force N, N (the sum over both points in two-point contact).
    pub normal: f64,
    /// Vertical wheel load Q, N (W/2 without `contact.load_height`; may be
    /// negative when the wheel lifts, the wheel then carries no force).
    pub q: f64,
    /// Lateral force of the wheel on the rail, N, positive towards that
    /// rail's field side (outwards: +y for the left, −y for the right rail),
    /// the sign of Y in Y/Q and Nadal's check. Includes the flange spring of
    /// the linearised geometry.
    pub y: f64,
    /// Longitudinal creepage (of the point carrying more load).
    pub xi_x: f64,
    /// Lateral creepage (of that point).
    pub xi_y: f64,
    /// Spin creepage (of that point), rad/m.
    pub spin: f64,
    /// Longitudinal creep force on the wheel, N (summed over the points).
    pub fx: f64,
    /// Lateral creep force on the wheel (each point's contact plane), N.
    pub fy: f64,
    /// Spin creep moment on the wheel, N·m.
    pub mz: f64,
    /// Adhesion utilisation |F|/(μN) (the larger of the points').
    pub utilisation: f64,
    /// Contact angle, rad: the steepest loaded point's (Nadal's angle).
    pub delta: f64,
    /// True in flange contact (a loaded point with δ > 45° with a table;
    /// beyond the clearance on this wheel's side for the linearised geometry).
    pub flange: bool,
    /// Creep power `−V·(Fx ξx + Fy ξy)`, W (dissipated, ≥ 0 for these laws).
    pub power: f64,
    /// Vertical load carried by the flange-side contact point, N (profiles;
    /// between 0 and Q in two-point contact, 0 for the linearised geometry).
    pub flange_load: f64,
}

impl WheelOutput {
    /// Y/Q, 0 for a wheel that carries no load.
    pub fn y_over_q(&self) -> f64 {
        if self.q > 0.0 { self.y / self.q } else { 0.0 }
    }

    /// Nadal's margin `(tan δ − μ)/(1 + μ tan δ) − Y/Q` (positive: safe):
    /// δ is the steepest loaded point's contact angle, or `flange_angle`
    /// when given and the wheel is in flange contact (the linearised
    /// geometry's flange spring, see [`NonlinearModel::nadal_flange_angle`]).
    pub fn nadal_margin(&self, mu: f64, flange_angle: Option<f64>) -> f64 {
        let delta = if self.flange { flange_angle.unwrap_or(self.delta) } else { self.delta };
        crate::contact::derailment::nadal_limit(delta, mu) - self.y_over_q()
    }

    /// Wear number Tγ = −(Fx·ξx + Fy·ξy), N: the creep power per metre
    /// rolled (`power / V`, with V ≥ [`MIN_SPEED`] as in the creepages).
    pub fn t_gamma(&self, speed: f64) -> f64 {
        self.power / speed.max(MIN_SPEED)
    }
}

/// Quantities of one wheelset.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelsetOutput {
    /// Left wheel (+y).
    pub left: WheelOutput,
    /// Right wheel.
    pub right: WheelOutput,
    /// Lateral force of the wheelset on the track in +y (Prud'homme's ΣY), N:
    /// `left.y − right.y`.
    pub sum_y: f64,
    /// Absolute spin Ω, rad/s.
    pub omega: f64,
}

/// Contact geometry source.
#[derive(Debug, Clone)]
enum Geometry {
    /// Profiles: the contact table of each wheelset (in assembly order;
    /// wheelsets of equal radius share one) and its candidate points in the
    /// right-hand side's form, with Kalker's coefficients at the model's ν.
    Table(Vec<Arc<ContactTable>>, Vec<Arc<LeanPoints>>),
    /// Linearised (coned) geometry from each wheelset's r0, λ, δ0, ε, and a flange spring.
    Linearised(FlangeSpring),
}

/// Per-wheelset constants.
#[derive(Debug, Clone)]
struct Ws {
    iy: usize,
    spin_inertia: f64,
    r0: f64,
    l: f64,
    lambda: f64,
    delta0: f64,
    epsilon: f64,
    roll_per_y: f64,
    axle_load: f64,
    independent: bool,
    /// Reference radius of the spin deviation.
    r_ref: f64,
    /// Patch of the linearised geometry.
    patch: Option<ContactPatch>,
}

/// The non-zero entries of a matrix, row by row: row i's are
/// `entries[start[i]..start[i + 1]]`, each (column, value), in column order.
/// Skipping the zero entries of a dot product leaves its result unchanged
/// bit for bit for finite operands (adding ±0 changes no non-zero sum).
#[derive(Debug, Clone)]
struct SparseRows<T> {
    start: Vec<usize>,
    entries: Vec<(usize, T)>,
}

impl<T: Copy> SparseRows<T> {
    /// The entries `value(i, j)` of an n × m matrix for which `keep` holds.
    fn new(n: usize, m: usize, value: impl Fn(usize, usize) -> T, keep: impl Fn(&T) -> bool) -> Self {
        let mut start = Vec::with_capacity(n + 1);
        let mut entries = Vec::new();
        start.push(0);
        for i in 0..n {
            for j in 0..m {
                let v = value(i, j);
                if keep(&v) {
                    entries.push((j, v));
                }
            }
            start.push(entries.len());
        }
        SparseRows { start, entries }
    }

    fn row(&self, i: usize) -> &[(usize, T)] {
        &self.entries[self.start[i]..self.start[i + 1]]
    }
}

/// A series branch as flat data.
#[derive(Debug, Clone)]
struct Branch {
    /// The non-zero entries of the branch's row (its extension per unit
    /// coordinate): (coordinate, value).
    nz: Vec<(usize, f64)>,
    curvature: f64,
    stiffness: f64,
    damping: f64,
}

/// A suspension element with a bump stop or a force table: the nonlinear
/// model adds `extra_force` (beyond the linear k·e + c·ė already in E, D).
#[derive(Debug, Clone)]
struct NonlinearSuspension {
    row: Vec<f64>,
    curvature: f64,
    stiffness: f64,
    damping: f64,
    law: NonlinearElement,
}

/// The nonlinear vehicle: built once, then evaluated allocation-free.
#[derive(Debug, Clone)]
pub struct NonlinearModel {
    n: usize,
    /// +1 forward, −1 reverse (the vehicle turned by 180° about z).
    direction: f64,
    ws: Vec<Ws>,
    geometry: Geometry,
    law: CreepLaw,
    shear_modulus: f64,
    e_star: f64,
    /// A⁻¹ by rows, its non-zero entries only (the mass matrix is block
    /// diagonal: most of A⁻¹ is zero).
    minv: SparseRows<f64>,
    /// E and D by rows, the entries where either is non-zero: (E_ij, D_ij).
    ed: SparseRows<(f64, f64)>,
    kappa_susp: Vec<f64>,
    lateral_mass: Vec<f64>,
    /// For the lateral coordinate of a wheelset, that wheelset's index.
    wheelset_of: Vec<Option<usize>>,
    branches: Vec<Branch>,
    nonlinear_suspension: Vec<NonlinearSuspension>,
    /// Rows of the actuator elements (generalised force rowᵀ·F).
    actuator_rows: Vec<Vec<f64>>,
    /// `contact.load_height`, m: wheel loads from roll equilibrium when given.
    load_height: Option<f64>,
    /// Poisson's ratio (Kalker's coefficients at it come with the table's points).
    poisson: f64,
    /// Flange angle of the linearised geometry's flange spring in Nadal's check.
    flange_angle: f64,
}

/// Contact functions of one wheel.
#[derive(Clone, Copy, Default)]
struct Wheel {
    r: f64,
    delta: f64,
    sin: f64,
    cos: f64,
    r_spin: f64,
    l: f64,
    hertz: Option<hertz::HertzShape>,
    /// Kalker's coefficients of the Hertz shape (profiles only).
    creep: CreepCoefficients,
    flange: bool,
    /// Vertical gap to the rail, m (0 at the rigid contact).
    gap: f64,
}

/// The candidate contact points of one wheel: `p[0]` always, `p[1]` when
/// `two` (profiles: the tread and flange-side points of the table).
#[derive(Clone, Copy, Default)]
struct WheelPoints {
    p: [Wheel; 2],
    two: bool,
}

impl WheelPoints {
    /// Index of the rigid contact (the point with the smaller gap).
    fn rigid_index(&self) -> usize {
        usize::from(self.two && self.p[1].gap < self.p[0].gap)
    }
}

/// A wheel's normal loads on its candidate points (N, along each point's
/// normal) and, for each loaded point with a Hertz shape, its contact.
#[derive(Clone, Copy, Default)]
struct PointLoads {
    normal: [f64; 2],
    contact: [Option<hertz::HertzContact>; 2],
}

/// A wheelset's contact geometry at one lateral displacement relative to
/// the track (what `NonlinearModel::wheels` gives).
#[derive(Clone, Copy)]
struct WheelsetContact {
    /// Candidate contact points of the left and right wheels.
    wheels: [WheelPoints; 2],
    /// Roll slope dφ/dy of the wheelset, rad/m.
    roll_slope: f64,
    /// Whether the displacement lies inside the contact table (always for
    /// the linearised geometry).
    in_range: bool,
    /// Lever arms of the left and right wheel loads about the wheelset's
    /// centre, m: the rigid contacts' lateral positions (continuous in the
    /// displacement).
    levers: [f64; 2],
}

/// What one wheelset's contact gives.
#[derive(Clone, Copy, Default)]
struct Contact {
    lateral: f64,
    yaw: f64,
    spin_accel: f64,
    out: WheelsetOutput,
    in_range: bool,
}

impl NonlinearModel {
    /// Builds the model of `asm` with the contact of `contact`; profile paths
    /// are relative to `base_dir`.
    pub fn new(asm: &Assembly, contact: &ContactSpec, base_dir: &Path) -> Result<NonlinearModel, NonlinearError> {
        let lin = LinearModel::new(asm);
        let n = lin.n;
        if n > MAX_COORDS {
            return Err(field("coordinates", format!("{n} coordinates: the nonlinear model allows at most {MAX_COORDS}")));
        }
        let law: CreepLaw =
            contact.creep_law.parse().map_err(|e: crate::contact::creep::UnknownLaw| field("contact.creep_law", e.to_string()))?;
        let (g, nu) = (contact.shear_modulus, contact.poisson);
        if !(g > 0.0 && g.is_finite()) {
            return Err(field("contact.shear_modulus", format!("{g}: must be > 0")));
        }
        if let Some(h) = contact.load_height
            && !(h > 0.0 && h <= 10.0)
        {
            return Err(field(
                "contact.load_height",
                format!(
                    "{h} m: must be > 0 and ≤ 10 m (the height above the rail top of the carried centre of mass), or absent for equal wheel loads"
                ),
            ));
        }
        let kalker = kalker::KalkerAtPoisson::new(nu).map_err(|e| field("contact.poisson", e.to_string()))?;
        let geometry = match (&contact.wheel, &contact.rail) {
            _ if contact.table.is_some() && (contact.wheel.is_some() || contact.rail.is_some()) => {
                return Err(field("contact.table", "give either a contact table or wheel and rail profiles, not both"));
            }
            (None, None) if contact.table.is_some() => with_lean_points(file_tables(asm, contact, base_dir)?, &kalker),
            (Some(w), Some(r)) => with_lean_points(profile_tables(asm, contact, &base_dir.join(w), &base_dir.join(r))?, &kalker),
            (None, None) => {
                if !(contact.flange_clearance > 0.0 && contact.flange_stiffness >= 0.0) {
                    return Err(field("contact.flange_clearance", "needs flange_clearance > 0 and flange_stiffness >= 0"));
                }
                Geometry::Linearised(FlangeSpring { clearance: contact.flange_clearance, stiffness: contact.flange_stiffness })
            }
            _ => return Err(field("contact.wheel", "give both wheel and rail profiles, or neither (linearised geometry)")),
        };
        let r_table = |k: usize| match &geometry {
            Geometry::Table(t, _) => {
                let s = t[k].eval(0.0);
                Some(0.5 * (s.row.r_left + s.row.r_right))
            }
            Geometry::Linearised(_) => None,
        };
        let mut ws = Vec::new();
        for (i, w) in asm.wheelsets.iter().enumerate() {
            let f = |name: &str| format!("wheelset[{i}] '{}'.{name}", w.name);
            if !w.independent_wheels && !(w.spin_inertia > 0.0) {
                return Err(field(f("spin_inertia"), "must be > 0 for the spin state of the nonlinear model"));
            }
            if !(w.axle_load > 0.0) {
                return Err(field(f("W"), "the nonlinear model needs an axle load > 0"));
            }
            let patch = match geometry {
                Geometry::Linearised(_) => Some(linearised_patch(w.f11, w.f22, w.f23, w.f33, g, nu).map_err(|r| field(f("f11"), r))?),
                Geometry::Table(..) => None,
            };
            ws.push(Ws {
                iy: w.iy,
                spin_inertia: w.spin_inertia,
                r0: w.r0,
                l: w.l,
                lambda: w.lambda,
                delta0: w.delta0,
                epsilon: w.epsilon,
                roll_per_y: w.roll_per_y(),
                axle_load: w.axle_load,
                independent: w.independent_wheels,
                r_ref: r_table(i).unwrap_or(w.r0),
                patch,
            });
        }
        let minv_m = lin.mass.clone().try_inverse().ok_or_else(|| field("mass", "the inertia matrix is singular"))?;
        let mut wheelset_of = vec![None; n];
        for (k, w) in ws.iter().enumerate() {
            wheelset_of[w.iy].get_or_insert(k);
        }
        let (stiff, damp) = (&lin.susp_stiffness, &lin.susp_damping);
        Ok(NonlinearModel {
            n,
            direction: if asm.direction < 0.0 { -1.0 } else { 1.0 },
            minv: SparseRows::new(n, n, |i, j| minv_m[(i, j)], |v| *v != 0.0),
            ed: SparseRows::new(n, n, |i, j| (stiff[(i, j)], damp[(i, j)]), |(e, d)| *e != 0.0 || *d != 0.0),
            kappa_susp: lin.kappa_susp.iter().copied().collect(),
            lateral_mass: lin.lateral_mass.iter().copied().collect(),
            wheelset_of,
            branches: lin
                .series
                .iter()
                .map(|b| Branch {
                    nz: b.row.iter().copied().enumerate().filter(|(_, a)| *a != 0.0).collect(),
                    curvature: b.curvature,
                    stiffness: b.stiffness,
                    damping: b.damping,
                })
                .collect(),
            actuator_rows: asm.elements.iter().filter(|e| e.actuator).map(|e| e.row.clone()).collect(),
            nonlinear_suspension: asm
                .elements
                .iter()
                .filter_map(|e| {
                    e.nonlinear.clone().map(|law| NonlinearSuspension {
                        row: e.row.clone(),
                        curvature: e.curvature,
                        stiffness: e.stiffness,
                        damping: e.damping,
                        law,
                    })
                })
                .collect(),
            ws,
            geometry,
            law,
            shear_modulus: g,
            e_star: hertz::contact_modulus_from_shear(g, nu),
            load_height: contact.load_height,
            poisson: nu,
            flange_angle: contact.flange_angle,
        })
    }

    /// Length of the state vector `[q, q̇, u, s]`.
    pub fn n_states(&self) -> usize {
        2 * self.n + self.branches.len() + self.ws.len()
    }

    /// Number of coordinates q.
    pub fn n_coords(&self) -> usize {
        self.n
    }

    /// Number of wheelsets.
    pub fn wheelset_count(&self) -> usize {
        self.ws.len()
    }

    /// Index of wheelset k's spin-deviation state.
    pub fn spin_index(&self, k: usize) -> usize {
        2 * self.n + self.branches.len() + k
    }

    /// The absolute-tolerance scale of each state at `speed` (m/s), relative
    /// to the coordinates' (see
    /// [`Dopri5::set_abs_scale`](crate::dynamics::integrate::Dopri5::set_abs_scale)):
    /// 1 for the coordinates, their rates and the series coordinates, and
    /// `V/r_ref` (1/s) for each wheelset's spin deviation s, so that an error
    /// in s is weighed by the creepage it makes: ξx changes by `r_ref·Δs/V`,
    /// and a spin error of `V/r_ref · ε` gives the longitudinal creepage that a
    /// yaw error ε gives laterally. Without it the spins' absolute tolerance,
    /// in rad/s, is 100 times tighter in creepage than the coordinates' at
    /// 50 m/s and sets most of the steps of a profile run.
    pub fn abs_tolerance_scales(&self, speed: f64, out: &mut [f64]) {
        out.fill(1.0);
        let v = if speed.is_finite() { speed.max(MIN_SPEED) } else { MIN_SPEED };
        for (k, w) in self.ws.iter().enumerate() {
            if let Some(o) = out.get_mut(self.spin_index(k)) {
                *o = v / w.r_ref;
            }
        }
    }

    /// Reference radius of wheelset k's spin deviation (Ω = V/r_ref + s), m.
    pub fn reference_radius(&self, k: usize) -> f64 {
        self.ws[k].r_ref
    }

    /// The contact angle Nadal's check uses while a wheel is in flange
    /// contact: `contact.flange_angle` for the linearised geometry (its
    /// flange spring has no angle of its own), None with profiles (the
    /// table's angle counts).
    pub fn nadal_flange_angle(&self) -> Option<f64> {
        match self.geometry {
            Geometry::Linearised(_) => Some(self.flange_angle),
            Geometry::Table(..) => None,
        }
    }

    /// The lateral displacement from the centre at which wheelset k's wheel
    /// reaches its flange, m: the flange spring's clearance of the
    /// linearised geometry, or with profiles the smallest y > 0 at which the
    /// left wheel's rigid contact is steeper than [`FLANGE_ANGLE`] (the
    /// table's half range if it never is).
    pub fn flangeway_clearance(&self, k: usize) -> f64 {
        match &self.geometry {
            Geometry::Linearised(spring) => spring.clearance,
            Geometry::Table(t, _) => {
                let t = &t[k.min(t.len() - 1)];
                t.rows.iter().find(|r| r.y > 0.0 && r.delta_left > FLANGE_ANGLE).map_or(t.ymax(), |r| r.y)
            }
        }
    }

    /// The leading wheelset's contact table, when built from profiles.
    pub fn table(&self) -> Option<&Arc<ContactTable>> {
        self.table_of(0)
    }

    /// Wheelset k's contact table, when built from profiles.
    pub fn table_of(&self, k: usize) -> Option<&Arc<ContactTable>> {
        match &self.geometry {
            Geometry::Table(t, _) => t.get(k),
            Geometry::Linearised(_) => None,
        }
    }

    /// Right-hand side ẋ = f(x, input). Allocation-free; a wrong-length `x`,
    /// `dx` or wheelset input slice leaves the missing parts at zero instead
    /// of panicking.
    pub fn rhs(&self, x: &[f64], input: &Inputs, dx: &mut [f64]) {
        let _ = self.rhs_with(x, input, dx, |_, _, _| Ok(()));
    }

    /// What a simulation needs at the end of a step, from one contact
    /// evaluation per wheelset: Err as [`NonlinearModel::validity`] gives it
    /// (the same checks in the same order), else the right-hand side in `dx`
    /// (as [`NonlinearModel::rhs`]) and each wheelset's quantities in `out`
    /// (as [`NonlinearModel::outputs`]). After an Err, `dx` and `out` hold
    /// nothing to use.
    pub fn evaluate(&self, x: &[f64], input: &Inputs, dx: &mut [f64], out: &mut [WheelsetOutput]) -> Result<(), Validity> {
        self.check_state_and_inputs(x, input)?;
        if dx.len() < self.n_states() {
            // Nothing to write the derivative into: the checks alone.
            return self.validity(x, input);
        }
        self.rhs_with(x, input, dx, |k, c, f| {
            self.check_wheelset(k, x, input, c, f)?;
            if let Some(o) = out.get_mut(k) {
                *o = c.out;
            }
            Ok(())
        })
    }

    /// The right-hand side with `each(k, contact, suspension forces)` called
    /// on every wheelset's contact as it is computed; its first Err stops the
    /// evaluation and is returned.
    fn rhs_with<E>(&self, x: &[f64], input: &Inputs, dx: &mut [f64], mut each: E) -> Result<(), Validity>
    where
        E: FnMut(usize, &Contact, &[f64; MAX_COORDS]) -> Result<(), Validity>,
    {
        dx.iter_mut().for_each(|v| *v = 0.0);
        let ns = self.n_states();
        if x.len() < ns || dx.len() < ns {
            return Ok(());
        }
        let n = self.n;
        let nb = self.branches.len();
        let mut f = [0.0f64; MAX_COORDS];
        self.suspension_forces(x, input, &mut f, Some(&mut dx[2 * n..2 * n + nb]));
        // Wheel–rail contact. Wheelset k's roll moment reads f at its own
        // lateral coordinate only, where no contact force has been added yet.
        for k in 0..self.ws.len() {
            let w = &self.ws[k];
            let c = self.contact(k, x, input, self.roll_moment(k, &f, input));
            each(k, &c, &f)?;
            f[w.iy] += c.lateral;
            f[w.iy + 1] += c.yaw;
            dx[2 * n + nb + k] = c.spin_accel;
        }
        let qd = &x[n..2 * n];
        for i in 0..n {
            dx[i] = qd[i];
            let mut s = 0.0;
            for &(j, m) in self.minv.row(i) {
                s += m * f[j];
            }
            dx[n + i] = s;
        }
        // Never hand back NaN for finite input: a non-finite value (only
        // possible from non-finite input) becomes zero.
        for v in dx.iter_mut() {
            if !v.is_finite() {
                *v = 0.0;
            }
        }
        Ok(())
    }

    /// Generalised forces of everything but the wheel–rail contact: the
    /// suspension (−E q − D q̇, series branches, bump stops and tables),
    /// actuators and the curve's centripetal and cant terms. With `du`, the
    /// series branches' internal rates u̇ are written there.
    fn suspension_forces(&self, x: &[f64], input: &Inputs, f: &mut [f64; MAX_COORDS], du: Option<&mut [f64]>) {
        let n = self.n;
        let nb = self.branches.len();
        let (q, qd) = (&x[..n], &x[n..2 * n]);
        let u = &x[2 * n..2 * n + nb];
        let nw = self.ws.len();
        let (mut kbar, mut cbar) = (0.0, 0.0);
        for k in 0..nw {
            let wi = input.wheelsets.get(k).copied().unwrap_or_default();
            kbar += wi.kappa / nw as f64;
            cbar += wi.cant / nw as f64;
        }
        let v = input.speed;
        // Suspension: −E q − D q̇ + κ̄·kappa_susp, series branches.
        for i in 0..n {
            let mut s = self.kappa_susp[i] * kbar;
            for &(j, (e, d)) in self.ed.row(i) {
                s -= e * q[j] + d * qd[j];
            }
            let (kap, cant) = if let Some(k) = self.wheelset_of[i] {
                let wi = input.wheelsets.get(k).copied().unwrap_or_default();
                (wi.kappa, wi.cant)
            } else {
                (kbar, cbar)
            };
            s -= self.lateral_mass[i] * (v * v * kap - GRAVITY * cant);
            f[i] = s;
        }
        let mut du = du;
        for (j, b) in self.branches.iter().enumerate() {
            let ext: f64 = b.nz.iter().map(|&(i, a)| a * q[i]).sum::<f64>() + b.curvature * kbar;
            let force = b.stiffness * (ext - u[j]);
            for &(i, a) in &b.nz {
                f[i] -= a * force;
            }
            if let Some(du) = du.as_deref_mut() {
                du[j] = force / b.damping;
            }
        }
        // Actuators.
        for (row, &force) in self.actuator_rows.iter().zip(input.actuators) {
            if force.is_finite() && force != 0.0 {
                for i in 0..n {
                    f[i] += row[i] * force;
                }
            }
        }
        // Bump stops and force tables: what they add to the linear element.
        for e in &self.nonlinear_suspension {
            let (mut ext, mut rate) = (e.curvature * kbar, 0.0);
            for i in 0..n {
                ext += e.row[i] * q[i];
                rate += e.row[i] * qd[i];
            }
            let extra = e.law.extra_force(ext, rate, e.stiffness, e.damping);
            if extra != 0.0 {
                for i in 0..n {
                    f[i] -= e.row[i] * extra;
                }
            }
        }
    }

    /// Roll moment about the wheelset centre's vertical at rail level that
    /// wheelset k's wheel loads must balance, `l_L Q_L − l_R Q_R`, N·m (zero
    /// without `load_height`). From the quasi-static roll equilibrium of the
    /// wheelset and what it carries (mass m_c = W/g − m_w): the steady lateral
    /// force −m_c·a (a = V²κ − gφ0) acts at the carried centre of mass h above
    /// the rail, the wheelset's own −m_w·a at its axle height r, and what the
    /// suspension force F_s adds to −m_c·a at the axle:
    /// `M = −(h·m_c + r·m_w)·a + r·(F_s + m_c·a)`. The roll moment of the
    /// wheelset's own lateral acceleration ÿ is neglected (it is not known
    /// before the contact forces are).
    fn roll_moment(&self, k: usize, f: &[f64; MAX_COORDS], input: &Inputs) -> f64 {
        let Some(h) = self.load_height else { return 0.0 };
        let w = &self.ws[k];
        let wi = input.wheelsets.get(k).copied().unwrap_or_default();
        let m_w = self.lateral_mass[w.iy];
        let m_c = (w.axle_load / GRAVITY - m_w).max(0.0);
        let a_track = input.speed * input.speed * wi.kappa - GRAVITY * wi.cant;
        // f holds −m_w·a_track for the wheelset's lateral coordinate.
        let f_s = f[w.iy] + m_w * a_track;
        // Steady part (F_s = −m_c·a) at the carried centre of mass, the
        // dynamic rest of the suspension force at the axle (the primary
        // suspension's height): a flange impact does not tip the body.
        -(h * m_c + w.r_ref * m_w) * a_track + w.r_ref * (f_s + m_c * a_track)
    }

    /// The suspension forces when the wheel loads need them, else zeros.
    fn forces_for_loads(&self, x: &[f64], input: &Inputs) -> [f64; MAX_COORDS] {
        let mut f = [0.0f64; MAX_COORDS];
        if self.load_height.is_some() {
            self.suspension_forces(x, input, &mut f, None);
        }
        f
    }

    /// The per-wheel quantities at `x` (one entry per wheelset; extra entries
    /// are left as they are).
    pub fn outputs(&self, x: &[f64], input: &Inputs, out: &mut [WheelsetOutput]) {
        if x.len() < self.n_states() {
            return;
        }
        let f = self.forces_for_loads(x, input);
        for (k, o) in out.iter_mut().enumerate().take(self.ws.len()) {
            *o = self.contact(k, x, input, self.roll_moment(k, &f, input)).out;
        }
    }

    /// Whether the model is valid at `x`: Err with the reason on a state of
    /// the wrong length, a non-finite state, a speed that is not > 0, an
    /// unusable friction coefficient, a yaw angle beyond [`MAX_YAW`], a
    /// lateral displacement beyond the contact table, or a wheel whose
    /// vertical load is not positive (wheel lift, possible with `load_height`).
    pub fn validity(&self, x: &[f64], input: &Inputs) -> Result<(), Validity> {
        self.check_state_and_inputs(x, input)?;
        let f = self.forces_for_loads(x, input);
        for k in 0..self.ws.len() {
            let c = self.contact(k, x, input, self.roll_moment(k, &f, input));
            self.check_wheelset(k, x, input, &c, &f)?;
        }
        Ok(())
    }

    /// The checks of [`NonlinearModel::validity`] that need no contact.
    fn check_state_and_inputs(&self, x: &[f64], input: &Inputs) -> Result<(), Validity> {
        if x.len() != self.n_states() {
            return Err(Validity::StateLength { found: x.len(), expected: self.n_states() });
        }
        if let Some(index) = x.iter().position(|v| !v.is_finite()) {
            return Err(Validity::NonFiniteState { index });
        }
        if !(input.speed > 0.0 && input.speed.is_finite()) {
            return Err(Validity::Speed(input.speed));
        }
        if !(input.mu >= 0.0 && input.mu.is_finite()) {
            return Err(Validity::Friction(input.mu));
        }
        Ok(())
    }

    /// The checks of [`NonlinearModel::validity`] on wheelset k, its contact
    /// `c` computed with the suspension forces `f`.
    fn check_wheelset(&self, k: usize, x: &[f64], input: &Inputs, c: &Contact, f: &[f64; MAX_COORDS]) -> Result<(), Validity> {
        let psi = x[self.ws[k].iy + 1];
        if psi.abs() > MAX_YAW {
            return Err(Validity::Yaw { wheelset: k + 1, psi });
        }
        if !c.in_range {
            let wi = input.wheelsets.get(k).copied().unwrap_or_default();
            return Err(Validity::BeyondTable {
                wheelset: k + 1,
                offset: (x[self.ws[k].iy] - wi.y0).abs(),
                ymax: self.table_of(k).map_or(0.0, |t| t.ymax()),
            });
        }
        for (side, w) in [(Side::Left, &c.out.left), (Side::Right, &c.out.right)] {
            if !(w.q > 0.0) {
                return Err(Validity::WheelLift { wheelset: k + 1, side, load: w.q, roll_moment: self.roll_moment(k, f, input) });
            }
        }
        Ok(())
    }

    /// The contact geometry of wheelset k at y_rel (see [`WheelsetContact`]).
    fn wheels(&self, k: usize, w: &Ws, y_rel: f64) -> WheelsetContact {
        match &self.geometry {
            Geometry::Linearised(spring) => {
                let mut out = [WheelPoints::default(); 2];
                for (j, sigma) in [1.0, -1.0].into_iter().enumerate() {
                    let delta = w.delta0 + sigma * w.epsilon * y_rel / w.l;
                    out[j].p[0] = Wheel {
                        r: w.r0 + sigma * w.lambda * y_rel,
                        delta,
                        sin: delta,
                        cos: 1.0,
                        r_spin: w.r0,
                        l: w.l,
                        hertz: None,
                        creep: CreepCoefficients::default(),
                        flange: sigma * y_rel > spring.clearance,
                        gap: 0.0,
                    };
                }
                WheelsetContact { wheels: out, roll_slope: w.roll_per_y, in_range: true, levers: [w.l, w.l] }
            }
            Geometry::Table(tables, lean) => {
                let s = tables[k].eval_levers(y_rel);
                let pts = lean[k].eval(y_rel);
                let mk = |p: &LeanPoint| Wheel {
                    r: p.r,
                    delta: p.delta,
                    sin: p.sin_delta,
                    cos: p.cos_delta,
                    r_spin: p.r,
                    l: p.axle_y.abs(),
                    hertz: Some(p.hertz),
                    creep: p.creep,
                    flange: p.delta > FLANGE_ANGLE,
                    gap: p.gap,
                };
                // A point with the largest gap is the rigid one repeated (no
                // second point within reach): reuse it, it carries nothing.
                let pair = |pp: &LeanPair| {
                    if pp.flange.gap >= NO_POINT {
                        let w = mk(&pp.tread);
                        WheelPoints { p: [w, Wheel { gap: pp.flange.gap, ..w }], two: true }
                    } else if pp.tread.gap >= NO_POINT {
                        let w = mk(&pp.flange);
                        WheelPoints { p: [Wheel { gap: pp.tread.gap, ..w }, w], two: true }
                    } else {
                        WheelPoints { p: [mk(&pp.tread), mk(&pp.flange)], two: true }
                    }
                };
                WheelsetContact {
                    wheels: [pair(&pts[0]), pair(&pts[1])],
                    roll_slope: s.roll_slope,
                    in_range: s.in_range,
                    levers: [s.axle_y[0].abs(), s.axle_y[1].abs()],
                }
            }
        }
    }

    /// Shares a wheel's vertical load `q` between its candidate points by
    /// their Hertzian compliance: a common vertical approach d of the wheel,
    /// point i pressed by (d − gap_i)·cos δ_i along its normal, N_i =
    /// K_i·((d − gap_i) cos δ_i)^{3/2} with K_i the Hertz stiffness, and
    /// Σ N_i cos δ_i = q. A single loaded point gets N = q/cos δ exactly.
    /// Each loaded point with a Hertz shape comes with its contact (the
    /// patch the creep law needs): one cube root per wheel, for the rigid
    /// point's approach under the whole load, and square roots otherwise.
    fn normal_loads(&self, pts: &WheelPoints, q: f64) -> PointLoads {
        let e = self.e_star;
        let mut out = PointLoads::default();
        let single = |w: &Wheel| q.max(0.0) / w.cos;
        let by_load = |w: &Wheel, n: f64| if n > 0.0 { w.hertz.map(|h| h.load(n, e)) } else { None };
        if !pts.two || !(q > 0.0) {
            out.normal[0] = single(&pts.p[0]);
            out.contact[0] = by_load(&pts.p[0], out.normal[0]);
            return out;
        }
        let (i0, i1) = (pts.rigid_index(), 1 - pts.rigid_index());
        let (rigid, other) = (&pts.p[i0], &pts.p[i1]);
        out.normal[i0] = single(rigid);
        out.contact[i0] = by_load(rigid, out.normal[i0]);
        if other.gap >= NO_POINT {
            return out;
        }
        // Approach with the rigid point alone: d = gap0 + δ0(N)/cos δ0.
        let Some(alone) = out.contact[i0] else { return out };
        let d_single = rigid.gap + alone.approach / rigid.cos;
        if !(alone.approach > 0.0) || d_single <= other.gap {
            return out;
        }
        let stiffness = |w: &Wheel| w.hertz.map_or(0.0, |h| h.stiffness(e));
        let (k0, k1) = (stiffness(rigid), stiffness(other));
        if !(k0 > 0.0 && k1 > 0.0) {
            return out;
        }
        // Each point's approach along its normal, its load and the load's
        // derivative in d.
        let load = |w: &Wheel, kk: f64, d: f64| {
            let pen = ((d - w.gap) * w.cos).max(0.0);
            let root = pen.sqrt();
            (kk * pen * root, 1.5 * kk * root * w.cos)
        };
        // Newton on the convex, increasing F(d) = Σ N_i cos δ_i − q from
        // above. With a_i = K_i cos^{5/2} δ_i, F + q = Σ a_i (d − gap_i)^{3/2},
        // so both points pressed from gap_1 on give d ≤ gap_1 + (q/(a_0 +
        // a_1))^{2/3} = gap_1 + (d_single − gap_0)·ρ^{2/3} ≤ gap_1 + (d_single −
        // gap_0)·√ρ with ρ = a_0/(a_0 + a_1) < 1: the nearer of the two
        // upper bounds starts the iteration.
        let weight = |w: &Wheel, kk: f64| kk * w.cos * w.cos * w.cos.sqrt();
        let (a0, a1) = (weight(rigid, k0), weight(other, k1));
        let d_both = other.gap + (d_single - rigid.gap) * (a0 / (a0 + a1)).sqrt();
        let mut d = d_single.min(d_both);
        for _ in 0..30 {
            let (n0, dn0) = load(rigid, k0, d);
            let (n1, dn1) = load(other, k1, d);
            let f = n0 * rigid.cos + n1 * other.cos - q;
            let df = dn0 * rigid.cos + dn1 * other.cos;
            if !(df > 0.0) {
                break;
            }
            let step = f / df;
            d -= step;
            // With the start above, 4.9 iterations a call on the B1 run
            // instead of 5.3. A stop at a step of 1e-8 of d (4.0 iterations,
            // ≈ 1.5 % of a right-hand side) moved the 1e-6 runs' deviations
            // from their 1e-9 runs by factors of 2–3 either way (BENCHMARKS,
            // sixth round): no gain worth a looser solve.
            if step.abs() <= 1e-12 * d.abs().max(1e-9) {
                break;
            }
        }
        for (i, w) in [(i0, rigid), (i1, other)] {
            let pen = ((d - w.gap) * w.cos).max(0.0);
            match w.hertz.map(|h| h.at_approach(pen, e)) {
                Some((c, n)) if n > 0.0 => (out.normal[i], out.contact[i]) = (n, Some(c)),
                _ => (out.normal[i], out.contact[i]) = (0.0, None),
            }
        }
        out
    }

    /// Forces of wheelset k's contact at x, its wheel loads balancing the
    /// roll moment `roll` (N·m, see [`NonlinearModel::roll_moment`]).
    fn contact(&self, k: usize, x: &[f64], input: &Inputs, roll: f64) -> Contact {
        let n = self.n;
        let w = &self.ws[k];
        let wi = input.wheelsets.get(k).copied().unwrap_or_default();
        let (y, psi) = (x[w.iy], x[w.iy + 1]);
        let (yd, psid) = (x[n + w.iy], x[n + w.iy + 1]);
        let s = x[self.spin_index(k)];
        let v_in = input.speed;
        let v = if v_in.is_finite() { v_in.max(MIN_SPEED) } else { MIN_SPEED };
        let mu = if input.mu.is_finite() { input.mu.max(0.0) } else { 0.0 };
        let omega = v / w.r_ref + s;
        let y_rel = y - wi.y0;
        let WheelsetContact { wheels, roll_slope, in_range, levers: [l_left, l_right] } = self.wheels(k, w, y_rel);
        // Vertical and roll equilibrium: Q_L + Q_R = W, l_L·Q_L − l_R·Q_R = roll.
        let span = l_left + l_right;
        let loads = if self.load_height.is_some() && span > 0.0 {
            [(w.axle_load * l_right + roll) / span, (w.axle_load * l_left - roll) / span]
        } else {
            [0.5 * w.axle_load; 2]
        };
        let mut c = Contact { in_range, ..Contact::default() };
        let mut spin_torque = 0.0;
        // Reverse running (d = −1): the vehicle's coordinates stay its own,
        // it rolls towards −x. The creep law is evaluated in the rolling
        // frame (x, y turned by 180°, z kept): ξx' = d·ξx, ξy' = d·ξy, spin
        // unchanged, and its forces turned back, Fx = d·Fx', Fy = d·Fy'. Ω is
        // kept as the rolling speed's magnitude (the spin state, the torque
        // input and the omega/xi_x/Fx outputs are along the running direction).
        let d = self.direction;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let tan_psi = sin_psi / cos_psi;
        // Yaw rate against the rails (the track frame turns at V·κ).
        let psit = psid + d * v * wi.kappa;
        for (j, sigma) in [1.0, -1.0].into_iter().enumerate() {
            // A lifted wheel (Q < 0, reported by `validity`) carries nothing.
            let q_load = loads[j];
            let pts = &wheels[j];
            let PointLoads { normal: normals, contact: hertz_contacts } = self.normal_loads(pts, q_load);
            let mut out = WheelOutput { q: q_load, ..WheelOutput::default() };
            // Kinematic outputs (creepages, contact angle) follow the point
            // that carries more; Nadal's angle is the steepest loaded one.
            let rigid = pts.rigid_index();
            let main = if pts.two && normals[1 - rigid] > normals[rigid] { 1 - rigid } else { rigid };
            let mut lat_sum = 0.0;
            out.delta = f64::NEG_INFINITY;
            for (i, &normal) in normals.iter().enumerate().take(if pts.two { 2 } else { 1 }) {
                // Unloaded points add nothing; the rigid one is evaluated
                // anyway for the kinematic outputs of a lifted wheel.
                if !(normal > 0.0) && i != main {
                    continue;
                }
                let wh = &pts.p[i];
                // Kinematics in the rolling frame (primes; see the module docs):
                // the contact point P lies σ'·l along the axle and `lead` ahead
                // of the axle's vertical plane, on the wheel circle of radius r.
                let sp = d * sigma;
                // sin θ = lead/r, bounded so that P stays on the wheel's lower half.
                // tan δ from the point's sin and cos (computed with the
                // table's points; equal to tan to the last digits).
                let s_lead = if wh.hertz.is_some() { (sp * (wh.sin / wh.cos) * tan_psi).clamp(-0.9, 0.9) } else { 0.0 };
                let (lead, h) = (wh.r * s_lead, wh.r * (1.0 - s_lead * s_lead).sqrt());
                let xi_x = if w.independent { 0.0 } else { (v - omega * h * cos_psi - psit * (sp * wh.l * cos_psi + lead * sin_psi)) / v };
                let xi_y = (d * yd - omega * h * sin_psi + psit * (lead * cos_psi - sp * wh.l * sin_psi)) / (v * wh.cos);
                let spin = psit * wh.cos / v - sp * wh.sin * cos_psi / wh.r_spin;
                let patch = match (&w.patch, &hertz_contacts[i]) {
                    (Some(p), _) => Some(*p),
                    // Kalker's coefficients come with the point (per table row).
                    (None, Some(hc)) if normal > 0.0 && hc.a > 0.0 && hc.b > 0.0 && hc.a.is_finite() && hc.b.is_finite() => {
                        Some(ContactPatch {
                            a: hc.a,
                            b: hc.b,
                            shear_modulus: self.shear_modulus,
                            poisson: self.poisson,
                            coefficients: wh.creep,
                        })
                    }
                    _ => None,
                };
                let cf = match patch {
                    Some(p) => self.law.forces(&p, &CreepInput { xi_x, xi_y, spin, normal_force: normal, mu, speed: v }),
                    None => Default::default(),
                };
                let fx = if w.independent { 0.0 } else { cf.fx };
                // forces on the wheel in the vehicle's axes
                let fy_v = d * cf.fy;
                let lat = fy_v * wh.cos - sigma * normal * wh.sin;
                lat_sum += lat;
                // Moment about the wheelset centre of the forces at P (track-
                // aligned contact plane), in the rolling frame: X'·F'y − Y'·F'x.
                // The linearised geometry keeps Wickens' linear equations: of the
                // lateral force only the normal force's part has the yaw lever.
                let (px, py) = (lead * cos_psi - sp * wh.l * sin_psi, lead * sin_psi + sp * wh.l * cos_psi);
                let levered = if wh.hertz.is_some() { lat } else { -sigma * normal * wh.sin };
                c.yaw += px * d * levered - py * fx + cf.mz * wh.cos;
                // The torque about the axle conjugate to the creepages'
                // dependence on Ω: ∂(V ξx)/∂Ω = −h cos ψ, ∂(V ξy')/∂Ω = −h sin ψ/cos δ.
                spin_torque -= h * (cos_psi * fx + sin_psi / wh.cos * cf.fy);
                out.normal += normal;
                out.fx += fx;
                out.fy += fy_v;
                out.mz += cf.mz;
                out.power += -v * (fx * xi_x + cf.fy * xi_y);
                out.utilisation = out.utilisation.max(cf.utilisation);
                if i == main {
                    (out.xi_x, out.xi_y, out.spin) = (xi_x, d * xi_y, spin);
                }
                // Nadal's angle and the flange flag: a point counts once it
                // carries 1 % of the wheel load (no flicker at its first touch).
                if i == main || normal * wh.cos >= 0.01 * q_load {
                    out.delta = out.delta.max(wh.delta);
                    out.flange |= wh.flange;
                }
                if pts.two && i == 1 {
                    out.flange_load = normal * wh.cos;
                }
            }
            c.lateral += lat_sum;
            out.y = -sigma * lat_sum;
            if j == 0 {
                c.out.left = out;
            } else {
                c.out.right = out;
            }
        }
        if let Geometry::Linearised(spring) = &self.geometry {
            let fl = spring.force(y_rel);
            c.lateral += fl;
            // The flanging wheel presses its rail outwards.
            if y_rel > 0.0 {
                c.out.left.y -= fl;
            } else {
                c.out.right.y += fl;
            }
        }
        // Gyroscopic yaw couple −Iy·Ω·φ̇ with φ̇ = (dφ/dy)·ẏ.
        c.yaw += -w.spin_inertia * d * omega * roll_slope * yd + wi.steer_torque;
        c.spin_accel = if w.independent { 0.0 } else { (spin_torque + wi.torque) / w.spin_inertia };
        c.out.sum_y = c.out.left.y - c.out.right.y;
        c.out.omega = omega;
        c
    }
}

/// The geometry of `tables` with each table's candidate points in the
/// right-hand side's form (one per distinct table), Kalker's coefficients
/// looked up per row from the Hertz shape's semi-axis ratio (zero for a
/// shape without one: such a point gets no patch, as before).
fn with_lean_points(tables: Vec<Arc<ContactTable>>, kalker: &kalker::KalkerAtPoisson) -> Geometry {
    let creep = |h: &hertz::HertzShape| kalker.coefficients(h.m_x, h.m_y).unwrap_or_default();
    let mut built: Vec<(&Arc<ContactTable>, Arc<LeanPoints>)> = Vec::new();
    let mut lean = Vec::with_capacity(tables.len());
    for t in &tables {
        let points = match built.iter().find(|(u, _)| Arc::ptr_eq(u, t)) {
            Some((_, p)) => p.clone(),
            None => {
                let p = Arc::new(t.lean_points(&creep));
                built.push((t, p.clone()));
                p
            }
        };
        lean.push(points);
    }
    Geometry::Table(tables, lean)
}

/// The contact tables of the wheelsets of `asm` on the profiles `wheel_path`
/// and `rail_path`, placed as `contact` says. A wheelset's `r0` is its
/// rolling radius in the central position (Wickens' r0), so the wheels'
/// tape-circle radius is chosen to give exactly that: the central contact
/// lies a fixed height above or below the tape circle whatever the radius
/// (the cross-section geometry does not depend on it), which one solve at
/// y = 0 measures. Wheelsets of equal r0 share one table.
fn profile_tables(
    asm: &Assembly,
    contact: &ContactSpec,
    wheel_path: &Path,
    rail_path: &Path,
) -> Result<Vec<Arc<ContactTable>>, NonlinearError> {
    let wheel = read_profile(wheel_path, Some(ProfileKind::Wheel)).map_err(|source| NonlinearError::Profile {
        field: "wheel",
        path: wheel_path.to_path_buf(),
        source,
    })?;
    let rail = read_profile(rail_path, Some(ProfileKind::Rail)).map_err(|source| NonlinearError::Profile {
        field: "rail",
        path: rail_path.to_path_buf(),
        source,
    })?;
    let rotation = contact.rail_rotation(&rail);
    let geo_err =
        |source| NonlinearError::Geometry { wheel: wheel_path.display().to_string(), rail: rail_path.display().to_string(), source };
    // A set-up or grid number out of range names the [contact] field (or the wheelset's r0).
    let named = |source: GeometryError, radius_field: &str| match source {
        GeometryError::InvalidParameter { name, value, allowed } => {
            let f = match name {
                "gauge" => "contact.gauge".to_string(),
                "gauge_depth" => "contact.gauge_depth".to_string(),
                "rail_rotation" => "contact.inclination".to_string(),
                "nominal_radius" => radius_field.to_string(),
                "wheel spacing" => "contact.back_to_back, contact.flange_back".to_string(),
                "ymax" => "contact.table_ymax".to_string(),
                "step" => "contact.table_step".to_string(),
                other => format!("contact ({other})"),
            };
            field(f, format!("{value}: allowed {allowed}"))
        }
        other => geo_err(other),
    };
    let mut built: Vec<(f64, Arc<ContactTable>)> = Vec::new();
    let mut out = Vec::with_capacity(asm.wheelsets.len());
    for (i, w) in asm.wheelsets.iter().enumerate() {
        if let Some((_, t)) = built.iter().find(|(r, _)| *r == w.r0) {
            out.push(t.clone());
            continue;
        }
        let radius_field = format!("wheelset[{i}] '{}'.r0", w.name);
        let setup = contact.contact_setup(w.r0, rotation);
        let geo = WheelsetGeometry::symmetric_for_rolling_radius(&wheel, &rail, &setup, w.r0).map_err(|e| named(e, &radius_field))?;
        let table = Arc::new(ContactTable::build(&geo, &contact.table_options()).map_err(|e| named(e, &radius_field))?);
        built.push((w.r0, table.clone()));
        out.push(table);
    }
    Ok(out)
}

/// For a model whose `[contact]` names wheel and rail profiles: per
/// wheelset, a key of what its contact table is built from
/// ([`crate::contact::table_file::source_fingerprint`] of both profile
/// files' bytes, the placement for the wheelset's r0 and the table's grid),
/// so that a table built once can be found again (the command line's table
/// cache). `None` for a model that builds no table from profiles. The key
/// does not hold the program's own identity: a cache adds it.
pub fn profile_table_keys(asm: &Assembly, contact: &ContactSpec, base_dir: &Path) -> Result<Option<Vec<String>>, NonlinearError> {
    let (Some(w), Some(r)) = (&contact.wheel, &contact.rail) else {
        return Ok(None);
    };
    if contact.model != crate::vehicle::ModelKind::Nonlinear {
        return Ok(None);
    }
    let (wheel_path, rail_path) = (base_dir.join(w), base_dir.join(r));
    // The profiles' bytes, as bounded as the profile reader reads them.
    let bytes = |path: &Path, field: &'static str| -> Result<Vec<u8>, NonlinearError> {
        use std::io::Read;
        let limit = crate::limits::MAX_PROFILE_FILE_BYTES;
        let fail =
            |reason: String| NonlinearError::Field { field: format!("contact.{field}"), reason: format!("{}: {reason}", path.display()) };
        let mut out = Vec::new();
        std::fs::File::open(path).and_then(|f| f.take(limit + 1).read_to_end(&mut out)).map_err(|e| fail(e.to_string()))?;
        if out.len() as u64 > limit {
            return Err(fail(format!("larger than {limit} bytes (limits::MAX_PROFILE_FILE_BYTES)")));
        }
        Ok(out)
    };
    let (wheel_bytes, rail_bytes) = (bytes(&wheel_path, "wheel")?, bytes(&rail_path, "rail")?);
    let rail = read_profile(&rail_path, Some(ProfileKind::Rail)).map_err(|source| NonlinearError::Profile {
        field: "rail",
        path: rail_path.to_path_buf(),
        source,
    })?;
    let rotation = contact.rail_rotation(&rail);
    let options = contact.table_options();
    Ok(Some(
        asm.wheelsets
            .iter()
            .map(|w| {
                crate::contact::table_file::source_fingerprint(&wheel_bytes, &rail_bytes, &contact.contact_setup(w.r0, rotation), &options)
            })
            .collect(),
    ))
}

/// Largest difference between a table's central rolling radius and its
/// wheelset's r0 that is accepted, m.
pub const TABLE_RADIUS_TOLERANCE: f64 = 1e-4;

/// The contact tables named by `[contact] table` (one file for every
/// wheelset, or one per wheelset), read once per file, checked against
/// `table_fingerprint` when given and against each wheelset's r0.
fn file_tables(asm: &Assembly, contact: &ContactSpec, base_dir: &Path) -> Result<Vec<Arc<ContactTable>>, NonlinearError> {
    let files = contact.table.as_ref().map(|t| t.list()).unwrap_or_default();
    let n = asm.wheelsets.len();
    if files.is_empty() || (files.len() != 1 && files.len() != n) {
        return Err(field("contact.table", format!("{} files for {n} wheelsets: give one file for all or one per wheelset", files.len())));
    }
    let prints = contact.table_fingerprint.as_ref().map(|t| t.list());
    if let Some(p) = &prints
        && p.len() != files.len()
    {
        return Err(field("contact.table_fingerprint", format!("{} entries for {} tables: give one per table", p.len(), files.len())));
    }
    let mut read: Vec<(&str, Arc<ContactTable>)> = Vec::new();
    let mut out = Vec::with_capacity(n);
    for (i, w) in asm.wheelsets.iter().enumerate() {
        let j = if files.len() == 1 { 0 } else { i };
        let name = if files.len() == 1 { "contact.table".to_string() } else { format!("contact.table[{j}]") };
        let table = match read.iter().find(|(f, _)| *f == files[j]) {
            Some((_, t)) => t.clone(),
            None => {
                let path = base_dir.join(files[j]);
                let (t, _) = crate::contact::table_file::read_path(&path).map_err(|e| field(&name, e.to_string()))?;
                if let Some(p) = &prints {
                    let got = crate::contact::table_file::fingerprint(&t);
                    if got != p[j] {
                        return Err(field(
                            format!("contact.table_fingerprint[{j}]"),
                            format!("the table '{}' has fingerprint {got}, the vehicle expects {}", files[j], p[j]),
                        ));
                    }
                }
                let t = Arc::new(t);
                read.push((files[j], t.clone()));
                t
            }
        };
        let c = table.eval(0.0);
        let r = 0.5 * (c.row.r_left + c.row.r_right);
        if !((r - w.r0).abs() <= TABLE_RADIUS_TOLERANCE) {
            return Err(field(
                format!("wheelset[{i}] '{}'.r0", w.name),
                format!(
                    "{} m, but {name} '{}' has a central rolling radius of {r} m: they must agree within {} mm",
                    w.r0,
                    files[j],
                    TABLE_RADIUS_TOLERANCE * 1e3
                ),
            ));
        }
        out.push(table);
    }
    Ok(out)
}

/// A fixed patch whose linear law gives exactly f11, f22, f23, f33: a
/// circular patch with ab = f11/(G·C11(a/b = 1)), and C22, C23, C33 scaled
/// to the wheelset's coefficients (C23, C33 floored at a tiny positive value
/// so that the creep laws accept the patch).
fn linearised_patch(f11: f64, f22: f64, f23: f64, f33: f64, g: f64, nu: f64) -> Result<ContactPatch, String> {
    let c = kalker::coefficients(1.0, 1.0, nu).map_err(|e| e.to_string())?;
    if !(f11 > 0.0 && f22 > 0.0) {
        return Err(format!("f11 = {f11}, f22 = {f22}: the nonlinear model needs positive creep coefficients"));
    }
    let ab = f11 / (g * c.c11);
    let a = ab.sqrt();
    let tiny = 1e-12;
    let coefficients = CreepCoefficients {
        c11: c.c11,
        c22: f22 / (g * ab),
        c23: (f23 / (g * ab.powf(1.5))).max(tiny),
        c33: (f33 / (g * ab * ab)).max(tiny),
    };
    Ok(ContactPatch { a, b: a, shear_modulus: g, poisson: nu, coefficients })
}
