//! Contact-function tables over the wheelset's lateral displacement y, for
//! interpolation at run time, with the jumps of the contact point located.
//!
//! A [`ContactTable`] holds, on a uniform grid of y, the rolling radii, contact
//! angles, roll, vertical displacement, curvatures, contact positions and the
//! Hertz shape of both wheels (§2.3 Figs 2.4–2.5). [`ContactTable::eval`] is
//! a constant-time, allocation-free cubic Hermite interpolation for the
//! nonlinear model's right-hand side, continuously differentiable in y so
//! that the integrator's error estimate sees no kink at every row; it also
//! returns the slopes dφ/dy and dz/dy (eqs 2.3.14–15). The slopes at the rows
//! are limited (Fritsch–Butland): no overshoot, so a contact jump is smeared
//! monotonically over one grid step; [`ContactTable::jumps`] gives each
//! jump's exact position (by bisection on y to 1 nm) and the contact
//! positions on either side.
//!
//! For two-point contact the table also keeps, per row and wheel, both
//! candidate contact points as a [`PointPair`]: the tread point and the
//! flange-side point (ordered by their position on the wheel profile, so
//! that each branch is continuous through a jump), each with its vertical
//! gap to the rail (zero for the rigid contact, positive for the other).
//! [`ContactTable::eval_points`] interpolates them; the nonlinear model
//! shares the wheel load between the two by their Hertzian compliance,
//! reading them in the lean form of [`ContactTable::lean_points`] (the
//! fields it needs, sin δ, cos δ and Kalker's coefficients per row).

use super::error::{GeometryError, HertzError};
use super::geometry::{SECONDARY_MAX_GAP, SECONDARY_SEPARATION, SecondaryContact, WheelContact, WheelsetContact, WheelsetGeometry};
use super::hertz::HertzShape;
use super::kalker::CreepCoefficients;
use rayon::prelude::*;

/// One row of the contact-function table (SI units: m, rad, 1/m).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TableRow {
    /// Lateral displacement of the wheelset, m.
    pub y: f64,
    /// Rolling radius, left wheel, m.
    pub r_left: f64,
    /// Rolling radius, right wheel, m.
    pub r_right: f64,
    /// Contact angle to the track plane, left, rad.
    pub delta_left: f64,
    /// Contact angle to the track plane, right, rad.
    pub delta_right: f64,
    /// Contact angle to the axle, left, rad.
    pub delta_wheel_left: f64,
    /// Contact angle to the axle, right, rad.
    pub delta_wheel_right: f64,
    /// Roll angle, rad (positive lifts the left wheel).
    pub roll: f64,
    /// Vertical displacement of the axle centre from the central position, m (down positive).
    pub z: f64,
    /// Wheel transverse curvature at the left contact, 1/m (convex positive).
    pub curvature_wheel_left: f64,
    /// Rail transverse curvature at the left contact, 1/m (convex positive).
    pub curvature_rail_left: f64,
    /// Wheel transverse curvature at the right contact, 1/m.
    pub curvature_wheel_right: f64,
    /// Rail transverse curvature at the right contact, 1/m.
    pub curvature_rail_right: f64,
    /// Contact position on the left wheel profile, m.
    pub wheel_y_left: f64,
    /// Contact position on the left rail profile, m.
    pub rail_y_left: f64,
    /// Contact position on the right wheel profile, m.
    pub wheel_y_right: f64,
    /// Contact position on the right rail profile, m.
    pub rail_y_right: f64,
    /// Lateral distance of the left contact from the wheelset centre along the axle, m.
    pub axle_y_left: f64,
    /// Lateral distance of the right contact from the wheelset centre along the axle, m.
    pub axle_y_right: f64,
    /// Hertz shape of the left contact.
    pub hertz_left: HertzShape,
    /// Hertz shape of the right contact.
    pub hertz_right: HertzShape,
}

/// One candidate contact point of a wheel (SI units).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ContactPoint {
    /// Vertical gap to the rail, m: 0 at the rigid contact, positive at the
    /// other point ([`SECONDARY_MAX_GAP`] when there is none within reach:
    /// the point then repeats the rigid contact's geometry).
    pub gap: f64,
    /// Rolling radius, m.
    pub r: f64,
    /// Contact angle to the track plane, rad.
    pub delta: f64,
    /// Lateral distance from the wheelset centre along the axle, m.
    pub axle_y: f64,
    /// Position on the wheel profile, m (the flange lies on negative y).
    pub wheel_y: f64,
    /// Contact angle to the axle, rad (for the Hertz shape).
    pub delta_wheel: f64,
    /// Wheel transverse curvature at the point, 1/m (convex positive).
    pub curvature_wheel: f64,
    /// Rail transverse curvature at the point, 1/m (convex positive).
    pub curvature_rail: f64,
    /// Hertz shape of the contact, from `r`, `delta_wheel` and the
    /// curvatures ([`ContactPoint::with_hertz`]).
    pub hertz: HertzShape,
}

impl ContactPoint {
    /// The point with its Hertz shape computed from its radius, wheel contact
    /// angle and curvatures ([`hertz_shape`]); `fallback` (the rigid
    /// contact's shape) where Hertz theory does not apply.
    pub fn with_hertz(self, fallback: HertzShape) -> Self {
        let hertz = hertz_shape(self.r, self.delta_wheel, self.curvature_wheel, self.curvature_rail).unwrap_or(fallback);
        Self { hertz, ..self }
    }
}

/// Both candidate points of one wheel: `tread` lies farther from the flange
/// on the wheel profile than `flange`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PointPair {
    /// The field-side point (the tread, or the flange root).
    pub tread: ContactPoint,
    /// The flange-side point.
    pub flange: ContactPoint,
}

/// Which wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The +y wheel.
    Left,
    /// The −y wheel.
    Right,
}

/// A jump of one wheel's contact point between two separated regions (a
/// two-point contact at exactly `y`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Jump {
    /// The wheel.
    pub side: Side,
    /// Lateral displacement of the two-point contact, m.
    pub y: f64,
    /// Contact position on the wheel just below `y`, m.
    pub wheel_y_below: f64,
    /// Contact position on the wheel just above `y`, m.
    pub wheel_y_above: f64,
    /// Contact position on the rail just below `y`, m.
    pub rail_y_below: f64,
    /// Contact position on the rail just above `y`, m.
    pub rail_y_above: f64,
    /// Contact angle just below `y`, rad.
    pub delta_below: f64,
    /// Contact angle just above `y`, rad.
    pub delta_above: f64,
}

/// Grid of a table.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TableOptions {
    /// Half range: the table covers `−ymax ≤ y ≤ ymax`, m.
    pub ymax: f64,
    /// Grid step, m (rounded so that y = 0 is a node).
    pub step: f64,
}

impl TableOptions {
    /// Checks the range and the number of steps.
    pub fn validate(&self) -> Result<(), GeometryError> {
        let TableOptions { ymax, step } = *self;
        if !(ymax > 0.0 && ymax < 0.1) {
            return Err(GeometryError::InvalidParameter { name: "ymax", value: ymax, allowed: "0 < ymax < 0.1 m" });
        }
        if !(step > 0.0 && step <= ymax && ymax / step <= MAX_HALF_STEPS as f64) {
            return Err(GeometryError::InvalidParameter { name: "step", value: step, allowed: "0 < step ≤ ymax, at most 20000 steps" });
        }
        Ok(())
    }
}

/// Largest number of grid steps on each side of y = 0 (a table has at most
/// `2·MAX_HALF_STEPS + 1` rows).
pub const MAX_HALF_STEPS: usize = 20_000;

impl Default for TableOptions {
    /// ±10 mm in steps of 0.05 mm.
    fn default() -> Self {
        Self { ymax: 0.010, step: 5e-5 }
    }
}

/// Contact functions of one wheelset on one track over lateral displacement.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ContactTable {
    /// First abscissa (−ymax), m.
    pub y0: f64,
    /// Grid step, m.
    pub step: f64,
    /// The rows, y increasing.
    pub rows: Vec<TableRow>,
    /// Contact jumps (two-point contacts), y increasing.
    pub jumps: Vec<Jump>,
    /// Height of the axle centre above the rail tops when central, m.
    pub axle_height: f64,
    /// Both candidate points of the left and right wheel, per row.
    #[serde(skip)]
    pub points: Vec<[PointPair; 2]>,
    /// Slopes of `rows` and `points` at each row for the cubic Hermite
    /// interpolation, derived from the rows ([`ContactTable::refresh_slopes`]).
    #[serde(skip)]
    slopes: Slopes,
}

/// The Hermite slopes of a table, per row, each field's change per grid
/// step (so that no division by the step is needed when evaluating).
#[derive(Debug, Clone, Default)]
struct Slopes {
    rows: Vec<TableRow>,
    points: Vec<[PointPair; 2]>,
}

/// A contact-function state interpolated at one y (no allocation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactState {
    /// The interpolated row.
    pub row: TableRow,
    /// dφ/dy on the interval, rad/m (eq 2.3.14).
    pub roll_slope: f64,
    /// dz/dy on the interval (eq 2.3.15).
    pub z_slope: f64,
    /// d(r_left − r_right)/dy on the interval.
    pub delta_r_slope: f64,
    /// False when y was outside the table and the end row was used.
    pub in_range: bool,
}

/// What the nonlinear model's right-hand side reads of the single-point
/// contact functions at one y ([`ContactTable::eval_levers`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Levers {
    /// dφ/dy on the interval, rad/m (as [`ContactState::roll_slope`]).
    pub roll_slope: f64,
    /// Lateral distance of the left and right contact from the wheelset
    /// centre along the axle, m (the row's `axle_y_left`, `axle_y_right`).
    pub axle_y: [f64; 2],
    /// False when y was outside the table and the end row was used.
    pub in_range: bool,
}

/// What the nonlinear model's right-hand side reads of one candidate point
/// ([`ContactTable::lean_points`]): the point's gap, radius, contact angle
/// with its sine and cosine, lever, Hertz shape and Kalker's coefficients. The sine and cosine
/// are interpolated as fields of their own (from the rows' sin δ and cos δ)
/// and scaled back to a unit vector, so that the right-hand side needs no
/// trigonometric function per point; between rows they differ from sin and
/// cos of the interpolated δ by the interpolation's error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeanPoint {
    /// As [`ContactPoint::gap`], m.
    pub gap: f64,
    /// As [`ContactPoint::r`], m.
    pub r: f64,
    /// As [`ContactPoint::delta`], rad.
    pub delta: f64,
    /// sin δ, interpolated from the rows' sin δ.
    pub sin_delta: f64,
    /// cos δ, interpolated from the rows' cos δ.
    pub cos_delta: f64,
    /// As [`ContactPoint::axle_y`], m.
    pub axle_y: f64,
    /// As [`ContactPoint::hertz`].
    pub hertz: HertzShape,
    /// Kalker's coefficients for the Hertz shape's a/b (which does not
    /// depend on the load), interpolated from the rows' values.
    pub creep: CreepCoefficients,
}

impl LeanPoint {
    fn of(p: &ContactPoint, creep: &dyn Fn(&HertzShape) -> CreepCoefficients) -> Self {
        let (sin_delta, cos_delta) = p.delta.sin_cos();
        Self { gap: p.gap, r: p.r, delta: p.delta, sin_delta, cos_delta, axle_y: p.axle_y, hertz: p.hertz, creep: creep(&p.hertz) }
    }
}

/// The lean form of a [`PointPair`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeanPair {
    /// The field-side point.
    pub tread: LeanPoint,
    /// The flange-side point.
    pub flange: LeanPoint,
}

impl LeanPair {
    fn of(p: &PointPair, creep: &dyn Fn(&HertzShape) -> CreepCoefficients) -> Self {
        Self { tread: LeanPoint::of(&p.tread, creep), flange: LeanPoint::of(&p.flange, creep) }
    }
}

/// A table's candidate points as the nonlinear model's right-hand side
/// reads them ([`ContactTable::lean_points`]), on the table's grid, with
/// their own limited slopes.
#[derive(Debug, Clone)]
pub struct LeanPoints {
    y0: f64,
    step: f64,
    rows: Vec<[LeanPair; 2]>,
    slopes: Vec<[LeanPair; 2]>,
}

impl LeanPoints {
    /// Both candidate points of the left and right wheel at `y` (m),
    /// interpolated as [`ContactTable::eval_points`] interpolates them
    /// (clamped outside the table): the fields they share are its numbers
    /// bit for bit; sin δ, cos δ and the creep coefficients are
    /// interpolated from the rows' values, sin δ and cos δ then scaled
    /// back to a unit vector.
    #[inline]
    pub fn eval(&self, y: f64) -> [LeanPair; 2] {
        let Cell { xc, i, .. } = Cell::on_grid(y, self.y0, self.step, self.rows.len());
        let (a, b) = (&self.rows[i], &self.rows[i + 1]);
        let (ma, mb) = (&self.slopes[i], &self.slopes[i + 1]);
        let mut out: [LeanPair; 2] = Hermite::at(xc - i as f64).value(a, b, ma, mb);
        for p in out.iter_mut().flat_map(|w| [&mut w.tread, &mut w.flange]) {
            // Back onto the unit circle: across a jump of δ between two rows
            // the interpolated pair is shorter than 1 (the normal's direction
            // is what the forces need).
            let norm = (p.sin_delta * p.sin_delta + p.cos_delta * p.cos_delta).sqrt();
            if norm > 0.0 {
                (p.sin_delta, p.cos_delta) = (p.sin_delta / norm, p.cos_delta / norm);
            }
        }
        out
    }
}

/// Minimum jump of the wheel contact position that counts as a jump, m.
const JUMP_MIN: f64 = 5e-4;

impl ContactTable {
    /// Solves the contact on the grid (in parallel) and locates the jumps.
    pub fn build(geometry: &WheelsetGeometry, options: &TableOptions) -> Result<Self, GeometryError> {
        options.validate()?;
        let TableOptions { ymax, step } = *options;
        let half = (ymax / step).round().max(1.0) as usize;
        let step = ymax / half as f64;
        let ys: Vec<f64> = (0..=2 * half).map(|i| (i as f64 - half as f64) * step).collect();
        let contacts: Vec<WheelsetContact> = ys.par_iter().map(|&y| geometry.solve(y)).collect::<Result<_, _>>()?;
        let z0 = contacts[half].z;
        let rows = contacts.iter().map(|c| row_of(c, z0)).collect();
        let points = point_pairs(&contacts, half);
        let mut jumps = Vec::new();
        for w in contacts.windows(2) {
            for side in [Side::Left, Side::Right] {
                let pick = |c: &WheelsetContact| *side_of(c, side);
                if (pick(&w[0]).wheel_y - pick(&w[1]).wheel_y).abs() > JUMP_MIN {
                    if let Some(j) = locate_jump(geometry, side, w[0], w[1])? {
                        jumps.push(j);
                    }
                }
            }
        }
        jumps.sort_by(|a, b| a.y.total_cmp(&b.y));
        Ok(Self::from_parts(-ymax, step, rows, jumps, -z0, points))
    }

    /// A table of the given rows (and point pairs: none, or one per row),
    /// with its interpolation slopes derived.
    pub fn from_parts(y0: f64, step: f64, rows: Vec<TableRow>, jumps: Vec<Jump>, axle_height: f64, points: Vec<[PointPair; 2]>) -> Self {
        let mut table = Self { y0, step, rows, jumps, axle_height, points, slopes: Slopes::default() };
        table.refresh_slopes();
        table
    }

    /// Derives the Hermite slopes from the rows and point pairs again; call
    /// it after changing either.
    ///
    /// Each slope is the Fritsch–Butland limited one (the harmonic mean of
    /// the secants on either side, zero where they differ in sign;
    /// one-sided at the ends): the interpolant is continuously
    /// differentiable, passes through every row and never overshoots the
    /// rows on either side, so a contact jump smeared over one grid step
    /// stays monotone and a gap never dips below its rows.
    pub fn refresh_slopes(&mut self) {
        self.slopes = Slopes { rows: limited_slopes(&self.rows), points: limited_slopes(&self.points) };
    }

    /// Half range ymax of the table, m.
    pub fn ymax(&self) -> f64 {
        -self.y0
    }

    /// Interpolates the contact functions at `y` (m) by cubic Hermite
    /// interpolation between the rows with the table's limited slopes
    /// ([`ContactTable::refresh_slopes`]) — constant time, no allocation.
    /// The slopes returned are the interpolant's derivatives. Outside the
    /// table the end row is returned with `in_range = false`.
    ///
    /// ```no_run
    /// # fn f(table: &railfmu::contact::table::ContactTable) {
    /// let s = table.eval(0.003);
    /// let delta_r = s.row.r_left - s.row.r_right;
    /// # }
    /// ```
    #[inline]
    pub fn eval(&self, y: f64) -> ContactState {
        let n = self.rows.len();
        let (i, w, in_range) = self.row_position(y);
        let (a, b) = (&self.rows[i], &self.rows[i + 1]);
        let (ma, mb) = slopes_at(&self.slopes.rows, n, a, b, i);
        let basis = Hermite::at(w);
        let mut row = basis.value(a, b, &ma, &mb);
        if !(w == 0.0 || w == 1.0) {
            row.y = y;
        }
        let h = self.step;
        let slope = |f: fn(&TableRow) -> f64| basis.slope(f(a), f(b), f(&ma), f(&mb)) / h;
        ContactState {
            row,
            roll_slope: slope(|r| r.roll),
            z_slope: slope(|r| r.z),
            delta_r_slope: slope(|r| r.r_left - r.r_right),
            in_range,
        }
    }

    /// The numbers of [`ContactTable::eval`] the nonlinear model's
    /// right-hand side needs besides the contact points (the roll slope,
    /// the contacts' lateral positions on the axle, whether y is in the
    /// table), bit for bit the same, without interpolating the other 25
    /// fields of the row at every call.
    #[inline]
    pub fn eval_levers(&self, y: f64) -> Levers {
        let n = self.rows.len();
        let (i, w, in_range) = self.row_position(y);
        let (a, b) = (&self.rows[i], &self.rows[i + 1]);
        let field = |f: fn(&TableRow) -> f64| match (self.slopes.rows.get(i), self.slopes.rows.get(i + 1)) {
            (Some(ma), Some(mb)) if self.slopes.rows.len() == n => (f(a), f(b), f(ma), f(mb)),
            _ => (f(a), f(b), f(b) - f(a), f(b) - f(a)),
        };
        let basis = Hermite::at(w);
        let value = |f: fn(&TableRow) -> f64| {
            let (fa, fb, ma, mb) = field(f);
            fa + basis.h01 * (fb - fa) + basis.h10 * ma + basis.h11 * mb
        };
        let (ra, rb, rma, rmb) = field(|r| r.roll);
        Levers {
            roll_slope: basis.slope(ra, rb, rma, rmb) / self.step,
            axle_y: [value(|r| r.axle_y_left), value(|r| r.axle_y_right)],
            in_range,
        }
    }

    /// Both candidate contact points of the left and right wheel at `y`,
    /// interpolated like [`ContactTable::eval`] (clamped outside the table).
    #[inline]
    pub fn eval_points(&self, y: f64) -> [PointPair; 2] {
        let n = self.points.len();
        if n < 2 {
            let r = self.eval(y).row;
            let one = |side| {
                let p = r.rigid_point(side);
                PointPair { tread: p, flange: ContactPoint { gap: SECONDARY_MAX_GAP, ..p } }
            };
            return [one(Side::Left), one(Side::Right)];
        }
        let Cell { xc, i, .. } = self.cell(y, n);
        let (a, b) = (&self.points[i], &self.points[i + 1]);
        let (ma, mb) = slopes_at(&self.slopes.points, n, a, b, i);
        Hermite::at(xc - i as f64).value(a, b, &ma, &mb)
    }

    /// The candidate points in the form the nonlinear model's right-hand
    /// side reads ([`LeanPoint`]): per row, the fields it needs, sin δ and
    /// cos δ, and `creep` of the Hertz shape (Kalker's coefficients at the
    /// model's Poisson ratio: a/b does not depend on the load, so they are
    /// looked up once per row instead of at every right-hand side). A table
    /// without candidate points gives its rows' rigid contacts, as
    /// [`ContactTable::eval_points`] does.
    pub fn lean_points(&self, creep: &dyn Fn(&HertzShape) -> CreepCoefficients) -> LeanPoints {
        let pairs: Vec<[PointPair; 2]> = if self.points.len() >= 2 {
            self.points.clone()
        } else {
            let one = |r: &TableRow, side| {
                let p = r.rigid_point(side);
                PointPair { tread: p, flange: ContactPoint { gap: SECONDARY_MAX_GAP, ..p } }
            };
            self.rows.iter().map(|r| [one(r, Side::Left), one(r, Side::Right)]).collect()
        };
        let mut rows: Vec<[LeanPair; 2]> = pairs.iter().map(|[l, r]| [LeanPair::of(l, creep), LeanPair::of(r, creep)]).collect();
        // A table holds two rows at least (as `eval` needs); one row stands for a constant.
        if rows.len() == 1 {
            rows.push(rows[0]);
        }
        let slopes = limited_slopes(&rows);
        LeanPoints { y0: self.y0, step: self.step, rows, slopes }
    }

    /// Where `y` lies among the contact-function rows: the interval's first
    /// row, the position in it (0 or 1 beyond either end: the end row), and
    /// whether y is inside the table.
    #[inline]
    fn row_position(&self, y: f64) -> (usize, f64, bool) {
        let n = self.rows.len();
        let Cell { x, xc, i } = self.cell(y, n);
        let in_range = x >= 0.0 && x <= (n - 1) as f64;
        let w = if in_range {
            xc - i as f64
        } else if x > 0.0 {
            1.0
        } else {
            0.0
        };
        (i, w, in_range)
    }

    /// Where `y` lies on the table's grid of `n` ≥ 2 rows (the contact
    /// functions' or the candidate points').
    #[inline]
    fn cell(&self, y: f64, n: usize) -> Cell {
        Cell::on_grid(y, self.y0, self.step, n)
    }

    /// The table's ordinates of `r_left − r_right` (m), for quick scans.
    pub fn delta_r(&self, y: f64) -> f64 {
        let s = self.eval(y);
        s.row.r_left - s.row.r_right
    }
}

/// A position on a table's grid (see `ContactTable::cell`).
struct Cell {
    /// The grid coordinate (y − y_first)/step, in rows.
    x: f64,
    /// It clamped to the grid; the grid's centre when not finite.
    xc: f64,
    /// The first row of the interval holding `xc` (at most n − 2).
    i: usize,
}

impl Cell {
    /// Where `y` lies on a grid of `n` ≥ 2 rows from `y0` by `step`.
    #[inline(always)]
    fn on_grid(y: f64, y0: f64, step: f64, n: usize) -> Self {
        let x = (y - y0) / step;
        let xc = if x.is_finite() { x.clamp(0.0, (n - 1) as f64) } else { 0.5 * (n - 1) as f64 };
        Cell { x, xc, i: (xc.floor() as usize).min(n - 2) }
    }
}

fn side_of(c: &WheelsetContact, side: Side) -> &WheelContact {
    match side {
        Side::Left => &c.left,
        Side::Right => &c.right,
    }
}

/// The Hertz shape of a wheel–rail contact of rolling radius `r` (m), contact
/// angle to the axle `delta_wheel` (rad) and transverse curvatures of wheel
/// and rail (1/m, convex positive). The rolling-direction curvature of the
/// wheel is `cos δ_wheel / r` (Meusnier); the straight rail has none. A
/// non-convex lateral sum (conformal contact) is floored at 1 % of the
/// longitudinal one so that a very wide ellipse results instead of an error.
pub fn hertz_shape(r: f64, delta_wheel: f64, curvature_wheel: f64, curvature_rail: f64) -> Result<HertzShape, HertzError> {
    let kx = delta_wheel.cos() / r;
    let ky = (curvature_wheel + curvature_rail).max(0.01 * kx);
    HertzShape::from_curvatures(kx, ky)
}

/// [`hertz_shape`] of a rigid contact; where Hertz theory does not apply, a
/// circle of the rolling-direction curvature.
fn rigid_hertz(r: f64, delta_wheel: f64, curvature_wheel: f64, curvature_rail: f64) -> HertzShape {
    hertz_shape(r, delta_wheel, curvature_wheel, curvature_rail).unwrap_or(HertzShape {
        m_x: 1.0,
        m_y: 1.0,
        curvature_sum: delta_wheel.cos() / r,
        approach_factor: 0.75,
    })
}

/// The Hertz shape of one wheel's rigid contact ([`hertz_shape`]; a circle
/// where Hertz theory does not apply).
pub fn hertz_shape_of(c: &WheelContact) -> HertzShape {
    rigid_hertz(c.rolling_radius, c.wheel_contact_angle, c.wheel_curvature, c.rail_curvature)
}

/// The rigid contact as a candidate point (gap 0).
fn point_of(c: &WheelContact) -> ContactPoint {
    ContactPoint {
        gap: 0.0,
        r: c.rolling_radius,
        delta: c.contact_angle,
        axle_y: c.axle_y,
        wheel_y: c.wheel_y,
        delta_wheel: c.wheel_contact_angle,
        curvature_wheel: c.wheel_curvature,
        curvature_rail: c.rail_curvature,
        hertz: hertz_shape_of(c),
    }
}

/// The other candidate point, with its gap.
fn secondary_point(c: &WheelContact, s: &SecondaryContact) -> ContactPoint {
    let rigid = hertz_shape_of(c);
    ContactPoint {
        gap: s.gap,
        r: s.rolling_radius,
        delta: s.contact_angle,
        axle_y: s.axle_y,
        wheel_y: s.wheel_y,
        delta_wheel: s.wheel_contact_angle,
        curvature_wheel: s.wheel_curvature,
        curvature_rail: s.rail_curvature,
        hertz: rigid,
    }
    .with_hertz(rigid)
}

/// The point pairs of every row. Where a wheel has a second point, the two
/// are ordered by their position on the wheel profile (the flange lies on
/// negative profile y). Where it has none, the rigid contact goes to the
/// branch whose point in the neighbouring row nearer the centre lies closer
/// on the wheel profile (the tread at the centre), and the other branch
/// repeats it with the largest gap, so that each branch follows its own
/// point and unloaded branches carry no weight.
#[allow(clippy::needless_range_loop)] // rows are walked outwards from the centre, side by side
fn point_pairs(contacts: &[WheelsetContact], centre: usize) -> Vec<[PointPair; 2]> {
    let first = point_of(&contacts[centre].left);
    let mut out = vec![[PointPair { tread: first, flange: first }; 2]; contacts.len()];
    for side in 0..2 {
        let wheel = |c: &WheelsetContact| if side == 0 { c.left } else { c.right };
        let pair_at = |c: &WheelContact, previous: Option<&PointPair>| -> PointPair {
            let p = point_of(c);
            match &c.secondary {
                Some(s) => {
                    let q = secondary_point(c, s);
                    if s.wheel_y < c.wheel_y { PointPair { tread: p, flange: q } } else { PointPair { tread: q, flange: p } }
                }
                None => {
                    let far = ContactPoint { gap: SECONDARY_MAX_GAP, ..p };
                    // Distance on the profile to a real point of the previous row
                    // (a repeated point with the largest gap does not count).
                    let dist = |q: &ContactPoint| if q.gap < SECONDARY_MAX_GAP { (q.wheel_y - p.wheel_y).abs() } else { f64::INFINITY };
                    let on_flange = previous.is_some_and(|pp| {
                        let (df, dt) = (dist(&pp.flange), dist(&pp.tread));
                        if df.min(dt) <= SECONDARY_SEPARATION {
                            df < dt
                        } else {
                            // The contact jumped between two rows: towards the
                            // flange (negative profile y) it is the flange side's.
                            let rigid = if pp.tread.gap <= pp.flange.gap { &pp.tread } else { &pp.flange };
                            p.wheel_y < rigid.wheel_y
                        }
                    });
                    if on_flange { PointPair { tread: far, flange: p } } else { PointPair { tread: p, flange: far } }
                }
            }
        };
        out[centre][side] = pair_at(&wheel(&contacts[centre]), None);
        // Outwards from the centre, in both directions.
        for i in centre + 1..contacts.len() {
            out[i][side] = pair_at(&wheel(&contacts[i]), Some(&out[i - 1][side]));
        }
        for i in (0..centre).rev() {
            out[i][side] = pair_at(&wheel(&contacts[i]), Some(&out[i + 1][side]));
        }
    }
    out
}

fn row_of(c: &WheelsetContact, z0: f64) -> TableRow {
    TableRow {
        y: c.y,
        r_left: c.left.rolling_radius,
        r_right: c.right.rolling_radius,
        delta_left: c.left.contact_angle,
        delta_right: c.right.contact_angle,
        delta_wheel_left: c.left.wheel_contact_angle,
        delta_wheel_right: c.right.wheel_contact_angle,
        roll: c.roll,
        z: c.z - z0,
        curvature_wheel_left: c.left.wheel_curvature,
        curvature_rail_left: c.left.rail_curvature,
        curvature_wheel_right: c.right.wheel_curvature,
        curvature_rail_right: c.right.rail_curvature,
        wheel_y_left: c.left.wheel_y,
        rail_y_left: c.left.rail_y,
        wheel_y_right: c.right.wheel_y,
        rail_y_right: c.right.rail_y,
        axle_y_left: c.left.axle_y,
        axle_y_right: c.right.axle_y,
        hertz_left: hertz_shape_of(&c.left),
        hertz_right: hertz_shape_of(&c.right),
    }
}

impl TableRow {
    /// The row with both Hertz shapes computed from its radii, wheel contact
    /// angles and curvatures, as [`ContactTable::build`] computes them.
    pub fn with_hertz(self) -> Self {
        Self {
            hertz_left: rigid_hertz(self.r_left, self.delta_wheel_left, self.curvature_wheel_left, self.curvature_rail_left),
            hertz_right: rigid_hertz(self.r_right, self.delta_wheel_right, self.curvature_wheel_right, self.curvature_rail_right),
            ..self
        }
    }

    /// One wheel's rigid contact of this row as a candidate point (gap 0).
    pub fn rigid_point(&self, side: Side) -> ContactPoint {
        match side {
            Side::Left => ContactPoint {
                gap: 0.0,
                r: self.r_left,
                delta: self.delta_left,
                axle_y: self.axle_y_left,
                wheel_y: self.wheel_y_left,
                delta_wheel: self.delta_wheel_left,
                curvature_wheel: self.curvature_wheel_left,
                curvature_rail: self.curvature_rail_left,
                hertz: self.hertz_left,
            },
            Side::Right => ContactPoint {
                gap: 0.0,
                r: self.r_right,
                delta: self.delta_right,
                axle_y: self.axle_y_right,
                wheel_y: self.wheel_y_right,
                delta_wheel: self.delta_wheel_right,
                curvature_wheel: self.curvature_wheel_right,
                curvature_rail: self.curvature_rail_right,
                hertz: self.hertz_right,
            },
        }
    }
}

/// Bisects on y between two solved displacements whose contact positions on
/// one wheel differ by more than [`JUMP_MIN`]; `None` if the change is
/// continuous (it shrinks with the interval).
fn locate_jump(
    geometry: &WheelsetGeometry,
    side: Side,
    mut lo: WheelsetContact,
    mut hi: WheelsetContact,
) -> Result<Option<Jump>, GeometryError> {
    for _ in 0..60 {
        if hi.y - lo.y < 1e-9 {
            break;
        }
        let mid = geometry.solve(0.5 * (lo.y + hi.y))?;
        let d_lo = (side_of(&mid, side).wheel_y - side_of(&lo, side).wheel_y).abs();
        let d_hi = (side_of(&hi, side).wheel_y - side_of(&mid, side).wheel_y).abs();
        if d_lo > d_hi {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let (a, b) = (side_of(&lo, side), side_of(&hi, side));
    if (a.wheel_y - b.wheel_y).abs() < 0.5 * JUMP_MIN {
        return Ok(None);
    }
    Ok(Some(Jump {
        side,
        y: 0.5 * (lo.y + hi.y),
        wheel_y_below: a.wheel_y,
        wheel_y_above: b.wheel_y,
        rail_y_below: a.rail_y,
        rail_y_above: b.rail_y,
        delta_below: a.contact_angle,
        delta_above: b.contact_angle,
    }))
}

/// Field-by-field arithmetic on the table's records (rows, points, Hertz
/// shapes), so that one interpolation formula serves every field.
trait Record: Copy {
    /// The record whose every field is `f` of the four records' fields.
    fn zip4(a: &Self, b: &Self, c: &Self, d: &Self, f: &impl Fn(f64, f64, f64, f64) -> f64) -> Self;
}

macro_rules! record {
    ($t:ty { $($f:ident),* } { $($g:ident),* }) => {
        impl Record for $t {
            #[inline(always)]
            fn zip4(a: &Self, b: &Self, c: &Self, d: &Self, f: &impl Fn(f64, f64, f64, f64) -> f64) -> Self {
                Self { $($f: f(a.$f, b.$f, c.$f, d.$f),)* $($g: Record::zip4(&a.$g, &b.$g, &c.$g, &d.$g, f),)* }
            }
        }
    };
}

record!(HertzShape { m_x, m_y, curvature_sum, approach_factor } {});
record!(ContactPoint { gap, r, delta, axle_y, wheel_y, delta_wheel, curvature_wheel, curvature_rail } { hertz });
record!(PointPair {} { tread, flange });
record!(CreepCoefficients { c11, c22, c23, c33 } {});
record!(LeanPoint { gap, r, delta, sin_delta, cos_delta, axle_y } { hertz, creep });
record!(LeanPair {} { tread, flange });
record!(TableRow {
    y, r_left, r_right, delta_left, delta_right, delta_wheel_left, delta_wheel_right, roll, z,
    curvature_wheel_left, curvature_rail_left, curvature_wheel_right, curvature_rail_right,
    wheel_y_left, rail_y_left, wheel_y_right, rail_y_right, axle_y_left, axle_y_right
} { hertz_left, hertz_right });

impl<T: Record> Record for [T; 2] {
    #[inline(always)]
    fn zip4(a: &Self, b: &Self, c: &Self, d: &Self, f: &impl Fn(f64, f64, f64, f64) -> f64) -> Self {
        [Record::zip4(&a[0], &b[0], &c[0], &d[0], f), Record::zip4(&a[1], &b[1], &c[1], &d[1], f)]
    }
}

/// The slopes of rows `i` and `i + 1` (`a` and `b`); the secant for both
/// where the slopes do not match the rows (a table whose rows were changed
/// without [`ContactTable::refresh_slopes`]): linear interpolation then.
#[inline(always)]
fn slopes_at<T: Record>(slopes: &[T], n: usize, a: &T, b: &T, i: usize) -> (T, T) {
    match (slopes.get(i), slopes.get(i + 1)) {
        (Some(ma), Some(mb)) if slopes.len() == n => (*ma, *mb),
        _ => {
            let secant = Record::zip4(a, b, a, a, &|a, b, _, _| b - a);
            (secant, secant)
        }
    }
}

/// Fritsch–Butland slopes of `v` on a uniform grid, per grid step: the
/// harmonic mean of the neighbouring secants where they agree in sign, zero
/// where they do not, the one-sided secant at either end.
fn limited_slopes<T: Record>(v: &[T]) -> Vec<T> {
    let n = v.len();
    if n < 2 {
        return v.iter().map(|r| Record::zip4(r, r, r, r, &|_, _, _, _| 0.0)).collect();
    }
    let harmonic = |prev: f64, cur: f64, next: f64, _: f64| {
        let (s1, s2) = (cur - prev, next - cur);
        let m = if s1 * s2 > 0.0 { 2.0 * s1 * s2 / (s1 + s2) } else { 0.0 };
        // Non-finite rows (none are written) would poison their neighbours.
        if m.is_finite() { m } else { 0.0 }
    };
    let secant = |a: f64, b: f64, _: f64, _: f64| if (b - a).is_finite() { b - a } else { 0.0 };
    (0..n)
        .map(|i| match i {
            0 => Record::zip4(&v[0], &v[1], &v[0], &v[0], &secant),
            _ if i == n - 1 => Record::zip4(&v[n - 2], &v[n - 1], &v[0], &v[0], &secant),
            _ => Record::zip4(&v[i - 1], &v[i], &v[i + 1], &v[i], &harmonic),
        })
        .collect()
}

/// The cubic Hermite basis at the fraction `t` of a grid step.
#[derive(Clone, Copy)]
struct Hermite {
    t: f64,
    h10: f64,
    h01: f64,
    h11: f64,
}

impl Hermite {
    #[inline(always)]
    fn at(t: f64) -> Self {
        let (t2, u) = (t * t, 1.0 - t);
        Self { t, h10: t * u * u, h01: t2 * (3.0 - 2.0 * t), h11: t2 * (t - 1.0) }
    }

    /// The interpolant between rows `a` and `b` with slopes (per step) `ma`, `mb`.
    #[inline(always)]
    fn value<T: Record>(&self, a: &T, b: &T, ma: &T, mb: &T) -> T {
        // h00 + h01 = 1: written from a so that equal rows with zero slopes
        // give the row exactly (a constant field stays bit for bit).
        let Self { h10, h01, h11, .. } = *self;
        Record::zip4(a, b, ma, mb, &|a, b, ma, mb| a + h01 * (b - a) + h10 * ma + h11 * mb)
    }

    /// The interpolant's derivative per grid step.
    #[inline(always)]
    fn slope(&self, a: f64, b: f64, ma: f64, mb: f64) -> f64 {
        let t = self.t;
        let d = 6.0 * t * (1.0 - t);
        d * (b - a) + (1.0 - t) * (1.0 - 3.0 * t) * ma + t * (3.0 * t - 2.0) * mb
    }
}
