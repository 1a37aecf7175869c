//! From a description to numbers: coordinates, resolved bodies and the rows
//! of the compatibility matrix.
//!
//! Every coordinate is measured from the track centreline at the body's own
//! longitudinal position x (yaw from the local track tangent), so that on a
//! curve of curvature κ a suspension element is strained even when all
//! coordinates are zero. Each row therefore carries a curvature term:
//! the element's extension is `e = row·q + curvature·κ`.
//!
//! - A lateral element at x between a point of body a (at x_a, height z_a
//!   below its centre) and of body b: `e = y_a + (x − x_a)ψ_a − z_a φ_a
//!   − κ(x − x_a)²/2 − [same for b]`.
//! - A yaw element: `e = ψ_a − ψ_b + κ(x_a − x_b)`.
//! - A roll element: `e = φ_a − φ_b`.
//!
//! A wheelset has no roll freedom here (its roll follows its lateral
//! displacement through the contact); the ground is the track itself.

use super::{Description, ElementKind, ElementSpec, Freedom, Params, VehicleError};

/// One generalised coordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct Coordinate {
    /// `w1.y`, `b.phi` …
    pub name: String,
    /// Which freedom.
    pub freedom: Freedom,
    /// The wheelset (`Some(i)`) or, when `None`, the body `body`.
    pub wheelset: Option<usize>,
    /// Index into [`Assembly::bodies`] when not a wheelset.
    pub body: Option<usize>,
}

/// A wheelset with its numbers resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Wheelset {
    /// Name from the description.
    pub name: String,
    /// Longitudinal position, m.
    pub x: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Yaw inertia, kg·m².
    pub yaw_inertia: f64,
    /// Spin inertia, kg·m².
    pub spin_inertia: f64,
    /// Rolling radius, m.
    pub r0: f64,
    /// Half contact-point distance, m.
    pub l: f64,
    /// Conicity.
    pub lambda: f64,
    /// Central contact angle, rad.
    pub delta0: f64,
    /// Contact-angle parameter.
    pub epsilon: f64,
    /// Axle load, N.
    pub axle_load: f64,
    /// Creep coefficients f11 (N), f22 (N), f23 (N·m), f33 (N·m²).
    pub f11: f64,
    /// See `f11`.
    pub f22: f64,
    /// See `f11`.
    pub f23: f64,
    /// See `f11`.
    pub f33: f64,
    /// Independently rotating wheels: no longitudinal creep coupling.
    pub independent_wheels: bool,
    /// Index of its y coordinate (ψ is the next one).
    pub iy: usize,
}

impl Wheelset {
    /// Roll per unit lateral displacement, φ_y = δ0/(l − r0·δ0) (docs/EQUATIONS.md §1).
    pub fn roll_per_y(&self) -> f64 {
        self.delta0 / (self.l - self.r0 * self.delta0)
    }
}

/// A body with its numbers resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Name.
    pub name: String,
    /// Longitudinal position of the centre of mass, m.
    pub x: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Roll inertia, kg·m².
    pub roll_inertia: f64,
    /// Yaw inertia, kg·m².
    pub yaw_inertia: f64,
    /// Coordinate indices of y, φ, ψ where the body has that freedom.
    pub iy: Option<usize>,
    /// See `iy`.
    pub iphi: Option<usize>,
    /// See `iy`.
    pub ipsi: Option<usize>,
}

/// A suspension element as a row of the compatibility matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Name.
    pub name: String,
    /// Coefficient of each coordinate.
    pub row: Vec<f64>,
    /// Extension per unit curvature with all coordinates zero.
    pub curvature: f64,
    /// Stiffness.
    pub stiffness: f64,
    /// Damping.
    pub damping: f64,
    /// Stiffness in series with the damper, if any (adds an internal coordinate).
    pub series_stiffness: Option<f64>,
    /// What the nonlinear model adds to the linear spring and damper, if anything.
    pub nonlinear: Option<NonlinearElement>,
    /// An actuator force acts along the row (an FMU input).
    pub actuator: bool,
}

/// A piecewise-linear characteristic: force against extension (or velocity),
/// through the origin, extrapolated with the slopes of its end segments.
#[derive(Debug, Clone, PartialEq)]
pub struct Characteristic {
    /// Abscissae, strictly increasing.
    pub x: Vec<f64>,
    /// Forces.
    pub f: Vec<f64>,
}

impl Characteristic {
    /// Checks and builds one from `[x, force]` points; `what` names the field.
    fn new(points: &[[f64; 2]], what: &str) -> Result<Characteristic, VehicleError> {
        if points.len() < 2 {
            return Err(VehicleError::field(what, "needs at least two points [x, force]"));
        }
        if points.iter().flatten().any(|v| !v.is_finite()) {
            return Err(VehicleError::field(what, "every point must be finite"));
        }
        if points.windows(2).any(|w| w[1][0] <= w[0][0]) {
            return Err(VehicleError::field(what, "the abscissae (first column) must increase strictly"));
        }
        let c = Characteristic { x: points.iter().map(|p| p[0]).collect(), f: points.iter().map(|p| p[1]).collect() };
        if c.x[0] >= 0.0 || c.x[c.x.len() - 1] <= 0.0 || c.value(0.0).abs() > 1e-9 * c.f.iter().fold(0.0f64, |m, v| m.max(v.abs())) {
            return Err(VehicleError::field(what, "must pass through the origin (force 0 at 0), with points on both sides"));
        }
        Ok(c)
    }

    fn segment(&self, x: f64) -> usize {
        let n = self.x.len();
        match self.x.partition_point(|&xi| xi <= x) {
            0 => 0,
            k if k >= n => n - 2,
            k => k - 1,
        }
    }

    /// The force at `x`.
    pub fn value(&self, x: f64) -> f64 {
        let k = self.segment(x);
        let t = (x - self.x[k]) / (self.x[k + 1] - self.x[k]);
        self.f[k] + t * (self.f[k + 1] - self.f[k])
    }

    /// The slope at `x` (of the segment that holds it; at a breakpoint, the
    /// segment to its right).
    pub fn slope(&self, x: f64) -> f64 {
        let k = self.segment(x);
        (self.f[k + 1] - self.f[k]) / (self.x[k + 1] - self.x[k])
    }
}

/// The nonlinear parts of a suspension element (bump stop, tables).
#[derive(Debug, Clone, PartialEq)]
pub struct NonlinearElement {
    /// Bump stop: (clearance, stiffness beyond it).
    pub stop: Option<(f64, f64)>,
    /// Spring characteristic replacing the linear stiffness.
    pub spring: Option<Characteristic>,
    /// Damper characteristic replacing the linear damping.
    pub damper: Option<Characteristic>,
}

impl NonlinearElement {
    /// The force of the nonlinear model minus that of the linear one
    /// (`k·e + c·ė` with the element's `stiffness` and `damping`), for
    /// extension `e` and its rate `ed`.
    pub fn extra_force(&self, e: f64, ed: f64, stiffness: f64, damping: f64) -> f64 {
        let mut f = 0.0;
        if let Some((c, ks)) = self.stop {
            let over = e.abs() - c;
            if over > 0.0 {
                f += ks * over * e.signum();
            }
        }
        if let Some(t) = &self.spring {
            f += t.value(e) - stiffness * e;
        }
        if let Some(t) = &self.damper {
            f += t.value(ed) - damping * ed;
        }
        f
    }
}

/// A vehicle reduced to numbers: what the dynamics layer works on.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    /// Vehicle name.
    pub name: String,
    /// +1 forward, −1 reverse.
    pub direction: f64,
    /// Resolved named parameters.
    pub params: Params,
    /// Coordinates q, wheelsets first (y, ψ each), then bodies.
    pub coords: Vec<Coordinate>,
    /// Wheelsets.
    pub wheelsets: Vec<Wheelset>,
    /// Other bodies.
    pub bodies: Vec<Body>,
    /// Suspension elements.
    pub elements: Vec<Element>,
}

/// Where a named body attaches: its position and coordinate indices.
#[derive(Clone, Copy)]
struct Node {
    x: f64,
    iy: Option<usize>,
    iphi: Option<usize>,
    ipsi: Option<usize>,
}

impl Assembly {
    /// Validates `desc` and reduces it to numbers, in the order of the
    /// file: the vehicle's speed and wheelset count, the wheelsets, the
    /// bodies (each adding its coordinates), the elements (their rows of
    /// the compatibility matrix), then the `[contact]` and `[solver]` tables.
    /// The first problem found is the error.
    pub fn new(desc: &Description) -> Result<Assembly, VehicleError> {
        let params = Params::resolve(desc)?;
        check_vehicle(desc)?;
        let mut names = Names::default();
        let mut coords = Vec::new();
        let wheelsets = wheelsets(desc, &params, &mut names, &mut coords)?;
        let bodies = bodies(desc, &params, &mut names, &mut coords)?;
        let parts = Parts { params: &params, names: &names, coords: &coords, wheelsets: &wheelsets, bodies: &bodies };
        let elements = elements(desc, &parts)?;
        if let Some(c) = &desc.contact {
            validate_contact(c)?;
        }
        check_solver(&desc.solver)?;
        Ok(Assembly {
            name: desc.name.clone(),
            direction: match desc.direction {
                super::Direction::Forward => 1.0,
                super::Direction::Reverse => -1.0,
            },
            params,
            coords,
            wheelsets,
            bodies,
            elements,
        })
    }

    /// Index of the coordinate called `name` (`w1.y`).
    pub fn coord(&self, name: &str) -> Option<usize> {
        self.coords.iter().position(|c| c.name == name)
    }
}

/// The vehicle's own fields: a speed > 0 and at least one wheelset.
fn check_vehicle(desc: &Description) -> Result<(), VehicleError> {
    if !(desc.speed.is_finite() && desc.speed > 0.0) {
        return Err(VehicleError::field("speed", format!("{} m/s: must be > 0", desc.speed)));
    }
    if desc.wheelset.is_empty() {
        return Err(VehicleError::field("wheelset", "a vehicle needs at least one [[wheelset]]"));
    }
    Ok(())
}

/// `[solver]`: the speed below which the stiff integrator runs.
fn check_solver(solver: &super::SolverSpec) -> Result<(), VehicleError> {
    let sb = solver.stiff_below;
    if !(sb.is_finite() && sb >= 0.0) {
        return Err(VehicleError::field("solver.stiff_below", format!("{sb}: allowed a speed ≥ 0 m/s")));
    }
    Ok(())
}

/// The names of wheelsets and bodies seen so far (one namespace: elements
/// refer to both by name).
#[derive(Default)]
struct Names(Vec<String>);

impl Names {
    /// Accepts `name` for `field` if it is an identifier, not reserved and
    /// not used before.
    fn add(&mut self, field: String, name: &str) -> Result<(), VehicleError> {
        const RESERVED: [&str; 6] = ["ground", "wheelset", "track", "V", "mu", "stability"];
        let ident = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !ident || RESERVED.contains(&name) {
            return Err(VehicleError::field(
                field,
                format!(
                    "'{name}': a name starts with a letter, has only letters, digits, '_' and '-', and is none of {}",
                    RESERVED.join(", ")
                ),
            ));
        }
        if self.0.iter().any(|n| n == name) {
            return Err(VehicleError::field(field, format!("'{name}' is used twice")));
        }
        self.0.push(name.to_string());
        Ok(())
    }
}

/// The wheelsets, each adding its coordinates y and ψ to `coords`.
fn wheelsets(desc: &Description, params: &Params, names: &mut Names, coords: &mut Vec<Coordinate>) -> Result<Vec<Wheelset>, VehicleError> {
    let mut wheelsets = Vec::new();
    for (i, w) in desc.wheelset.iter().enumerate() {
        let f = |name: &str| format!("wheelset[{i}] '{}'.{name}", w.name);
        names.add(f("name"), &w.name)?;
        let ev = |v, name: &str| params.eval(v, &f(name));
        let positive = |v: f64, name: &str| -> Result<f64, VehicleError> {
            if v > 0.0 { Ok(v) } else { Err(VehicleError::field(f(name), format!("{v}: must be > 0"))) }
        };
        let non_negative = |v: f64, name: &str| -> Result<f64, VehicleError> {
            if v >= 0.0 { Ok(v) } else { Err(VehicleError::field(f(name), format!("{v}: must be >= 0"))) }
        };
        let iy = coords.len();
        for fr in [Freedom::Y, Freedom::Psi] {
            coords.push(Coordinate { name: format!("{}.{}", w.name, fr.as_str()), freedom: fr, wheelset: Some(i), body: None });
        }
        let ws = Wheelset {
            name: w.name.clone(),
            x: ev(&w.x, "x")?,
            mass: positive(ev(&w.mass, "mass")?, "mass")?,
            yaw_inertia: positive(ev(&w.yaw_inertia, "yaw_inertia")?, "yaw_inertia")?,
            spin_inertia: non_negative(ev(&w.spin_inertia, "spin_inertia")?, "spin_inertia")?,
            r0: positive(ev(&w.r0, "r0")?, "r0")?,
            l: positive(ev(&w.l, "l")?, "l")?,
            lambda: ev(&w.lambda, "lambda")?,
            delta0: ev(&w.delta0, "delta0")?,
            epsilon: ev(&w.epsilon, "epsilon")?,
            axle_load: non_negative(ev(&w.axle_load, "W")?, "W")?,
            f11: non_negative(ev(&w.f11, "f11")?, "f11")?,
            f22: non_negative(ev(&w.f22, "f22")?, "f22")?,
            f23: ev(&w.f23, "f23")?,
            f33: non_negative(ev(&w.f33, "f33")?, "f33")?,
            independent_wheels: w.independent_wheels,
            iy,
        };
        if ws.l - ws.r0 * ws.delta0 <= 0.0 {
            return Err(VehicleError::field(f("delta0"), "l − r0·δ0 must be > 0"));
        }
        wheelsets.push(ws);
    }
    Ok(wheelsets)
}

/// The bodies, each adding a coordinate per freedom (in the order y, φ, ψ)
/// to `coords`.
fn bodies(desc: &Description, params: &Params, names: &mut Names, coords: &mut Vec<Coordinate>) -> Result<Vec<Body>, VehicleError> {
    let mut bodies = Vec::new();
    for (i, b) in desc.body.iter().enumerate() {
        let f = |name: &str| format!("body[{i}] '{}'.{name}", b.name);
        names.add(f("name"), &b.name)?;
        let mut fr = b.freedoms.clone();
        fr.sort();
        if fr.windows(2).any(|p| p[0] == p[1]) {
            return Err(VehicleError::field(f("freedoms"), "a freedom is listed twice (allowed: y, phi, psi)"));
        }
        let mass = params.eval(&b.mass, &f("mass"))?;
        let roll_inertia = params.eval(&b.roll_inertia, &f("roll_inertia"))?;
        let yaw_inertia = params.eval(&b.yaw_inertia, &f("yaw_inertia"))?;
        let mut idx = [None; 3];
        for fd in &fr {
            let (inertia, field) = match fd {
                Freedom::Y => (mass, "mass"),
                Freedom::Phi => (roll_inertia, "roll_inertia"),
                Freedom::Psi => (yaw_inertia, "yaw_inertia"),
            };
            if inertia <= 0.0 {
                return Err(VehicleError::field(f(field), format!("{inertia}: must be > 0 for a body with freedom '{}'", fd.as_str())));
            }
            idx[*fd as usize] = Some(coords.len());
            coords.push(Coordinate { name: format!("{}.{}", b.name, fd.as_str()), freedom: *fd, wheelset: None, body: Some(i) });
        }
        bodies.push(Body {
            name: b.name.clone(),
            x: params.eval(&b.x, &f("x"))?,
            mass,
            roll_inertia,
            yaw_inertia,
            iy: idx[0],
            iphi: idx[1],
            ipsi: idx[2],
        });
    }
    Ok(bodies)
}

/// What the elements are built from: the resolved parameters and the
/// wheelsets, bodies and coordinates built before them.
struct Parts<'a> {
    params: &'a Params,
    names: &'a Names,
    coords: &'a [Coordinate],
    wheelsets: &'a [Wheelset],
    bodies: &'a [Body],
}

impl Parts<'_> {
    /// The wheelset or body called `name`.
    fn node(&self, name: &str) -> Option<Node> {
        if let Some(w) = self.wheelsets.iter().find(|w| w.name == name) {
            return Some(Node { x: w.x, iy: Some(w.iy), iphi: None, ipsi: Some(w.iy + 1) });
        }
        self.bodies.iter().find(|b| b.name == name).map(|b| Node { x: b.x, iy: b.iy, iphi: b.iphi, ipsi: b.ipsi })
    }
}

/// The suspension elements (names non-empty and unique among them).
fn elements(desc: &Description, parts: &Parts) -> Result<Vec<Element>, VehicleError> {
    let mut elements = Vec::new();
    let mut element_names: Vec<&str> = Vec::new();
    for (i, e) in desc.element.iter().enumerate() {
        let f = |name: &str| format!("element[{i}] '{}'.{name}", e.name);
        if e.name.is_empty() || element_names.contains(&e.name.as_str()) {
            return Err(VehicleError::field(f("name"), format!("'{}': must be non-empty and unique", e.name)));
        }
        element_names.push(&e.name);
        elements.push(element(e, parts, &f)?);
    }
    Ok(elements)
}

/// The value of an optional field of element `e`, `default` when absent.
fn optional(params: &Params, v: &Option<super::Value>, field: String, default: f64) -> Result<f64, VehicleError> {
    match v {
        Some(v) => params.eval(v, &field),
        None => Ok(default),
    }
}

/// One element; `f` names its fields in errors.
fn element(e: &ElementSpec, parts: &Parts, f: &dyn Fn(&str) -> String) -> Result<Element, VehicleError> {
    let params = parts.params;
    let spring = e.force_table.as_ref().map(|t| Characteristic::new(t, &f("force_table"))).transpose()?;
    let damper = e.damping_table.as_ref().map(|t| Characteristic::new(t, &f("damping_table"))).transpose()?;
    if spring.is_some() && e.stiffness.is_some() {
        return Err(VehicleError::field(f("force_table"), "give either stiffness or force_table, not both"));
    }
    if damper.is_some() && (e.damping.is_some() || e.series_stiffness.is_some()) {
        return Err(VehicleError::field(f("damping_table"), "give either damping (with series_stiffness) or damping_table, not both"));
    }
    // A table enters the linear model with its slope at zero.
    let stiffness = match &spring {
        Some(t) => t.slope(0.0),
        None => optional(params, &e.stiffness, f("stiffness"), 0.0)?,
    };
    let damping = match &damper {
        Some(t) => t.slope(0.0),
        None => optional(params, &e.damping, f("damping"), 0.0)?,
    };
    let stop = bump_stop(e, params, f)?;
    if e.actuator {
        check_actuator(e, f)?;
    }
    let nonlinear = (stop.is_some() || spring.is_some() || damper.is_some()).then(|| NonlinearElement {
        stop,
        spring: spring.clone(),
        damper: damper.clone(),
    });
    // A negative stiffness only where the element declares it (a
    // preload or gravitational roll stiffness); damping never.
    if stiffness < 0.0 && !e.allow_negative {
        return Err(VehicleError::field(
            f("stiffness"),
            format!(
                "{stiffness}: must be >= 0; set allow_negative = true on element '{}' for a destabilising stiffness (preload or gravitational roll stiffness)",
                e.name
            ),
        ));
    }
    if damping < 0.0 {
        return Err(VehicleError::field(f("damping"), format!("{damping}: must be >= 0")));
    }
    let series_stiffness = match &e.series_stiffness {
        None => None,
        Some(v) => {
            let ks = params.eval(v, &f("series_stiffness"))?;
            if ks <= 0.0 || damping <= 0.0 {
                return Err(VehicleError::field(
                    f("series_stiffness"),
                    format!("{ks}: a series spring needs series_stiffness > 0 and damping > 0 (damping is {damping})"),
                ));
            }
            Some(ks)
        }
    };
    let (row, curvature) = match e.kind {
        ElementKind::Row => given_row(e, parts, f)?,
        kind => connecting_row(e, kind, parts, f)?,
    };
    Ok(Element { name: e.name.clone(), row, curvature, stiffness, damping, series_stiffness, nonlinear, actuator: e.actuator })
}

/// The bump stop (clearance, stiffness) of an element: both fields or neither.
fn bump_stop(e: &ElementSpec, params: &Params, f: &dyn Fn(&str) -> String) -> Result<Option<(f64, f64)>, VehicleError> {
    match (&e.clearance, &e.stop_stiffness) {
        (None, None) => Ok(None),
        (Some(c), Some(k)) => {
            let (c, k) = (params.eval(c, &f("clearance"))?, params.eval(k, &f("stop_stiffness"))?);
            if !(c >= 0.0 && k >= 0.0) {
                return Err(VehicleError::field(f("clearance"), format!("clearance {c} and stop_stiffness {k}: both must be >= 0")));
            }
            Ok(Some((c, k)))
        }
        (Some(_), None) => Err(VehicleError::field(f("stop_stiffness"), "a bump stop needs stop_stiffness with its clearance")),
        (None, Some(_)) => Err(VehicleError::field(f("clearance"), "a bump stop needs clearance with its stop_stiffness")),
    }
}

/// An actuator: on an element with a unit (not `row`), its name usable as
/// the FMU input `actuator.<name>`.
fn check_actuator(e: &ElementSpec, f: &dyn Fn(&str) -> String) -> Result<(), VehicleError> {
    if e.kind == ElementKind::Row {
        return Err(VehicleError::field(f("actuator"), "allowed on elements of kind lateral, yaw or roll (the force needs a unit)"));
    }
    let ok =
        e.name.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) && e.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !ok {
        return Err(VehicleError::field(
            f("name"),
            "an actuator's name becomes the FMU input actuator.<name>: allowed letters, digits and _, starting with a letter",
        ));
    }
    Ok(())
}

/// Refuses a field that element kind `e.kind` does not use.
fn forbid(e: &ElementSpec, present: bool, field: &str, f: &dyn Fn(&str) -> String) -> Result<(), VehicleError> {
    if present { Err(VehicleError::field(f(field), format!("not used by kind '{:?}'", e.kind).to_lowercase())) } else { Ok(()) }
}

/// The row and curvature term of a `row` element, as given by its
/// `coefficients` (per coordinate name) and `curvature`.
fn given_row(e: &ElementSpec, parts: &Parts, f: &dyn Fn(&str) -> String) -> Result<(Vec<f64>, f64), VehicleError> {
    let coords = parts.coords;
    forbid(e, e.a.is_some(), "a", f)?;
    forbid(e, e.b.is_some(), "b", f)?;
    forbid(e, e.x.is_some(), "x", f)?;
    forbid(e, e.za.is_some() || e.zb.is_some(), "za", f)?;
    let coeffs = e
        .coefficients
        .as_ref()
        .ok_or_else(|| VehicleError::field(f("coefficients"), "kind 'row' needs coefficients = { \"w1.y\" = 1, … }"))?;
    let mut row = vec![0.0; coords.len()];
    for (cname, v) in coeffs {
        let j = coords.iter().position(|c| &c.name == cname).ok_or_else(|| {
            VehicleError::field(
                f(&format!("coefficients.\"{cname}\"")),
                format!(
                    "unknown coordinate; the coordinates are: {}",
                    coords.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
                ),
            )
        })?;
        row[j] = parts.params.eval(v, &f(&format!("coefficients.\"{cname}\"")))?;
    }
    let curvature = optional(parts.params, &e.curvature, f("curvature"), 0.0)?;
    Ok((row, curvature))
}

/// The row and curvature term of a lateral, yaw or roll element between
/// body `a` and body `b` or the ground (see the module docs).
fn connecting_row(e: &ElementSpec, kind: ElementKind, parts: &Parts, f: &dyn Fn(&str) -> String) -> Result<(Vec<f64>, f64), VehicleError> {
    let params = parts.params;
    let lookup = |field: &str, name: &Option<String>| -> Result<Option<Node>, VehicleError> {
        match name.as_deref() {
            None | Some("ground") => Ok(None),
            Some(nm) => parts
                .node(nm)
                .map(Some)
                .ok_or_else(|| VehicleError::field(f(field), format!("unknown body '{nm}' (known: ground, {})", parts.names.0.join(", ")))),
        }
    };
    forbid(e, e.coefficients.is_some(), "coefficients", f)?;
    forbid(e, e.curvature.is_some(), "curvature", f)?;
    if e.a.is_none() {
        return Err(VehicleError::field(f("a"), format!("kind '{kind:?}' needs a body 'a'").to_lowercase()));
    }
    let na = lookup("a", &e.a)?.expect("a is given");
    let nb = lookup("b", &e.b)?;
    if e.a == e.b {
        return Err(VehicleError::field(f("b"), "an element cannot connect a body to itself"));
    }
    let x = optional(params, &e.x, f("x"), na.x)?;
    let za = optional(params, &e.za, f("za"), 0.0)?;
    let zb = optional(params, &e.zb, f("zb"), 0.0)?;
    if kind != ElementKind::Lateral {
        forbid(e, e.x.is_some(), "x", f)?;
        forbid(e, e.za.is_some() || e.zb.is_some(), "za", f)?;
    }
    let mut row = vec![0.0; parts.coords.len()];
    let mut curvature = 0.0;
    // Side a enters with +1, side b with −1; the ground (None) sits
    // on the track at the element's own position.
    let sides = [(Some(na), 1.0, za), (nb, -1.0, zb)];
    for (side, s, z) in sides {
        let Some(nd) = side else {
            continue;
        };
        let d = x - nd.x;
        match kind {
            ElementKind::Lateral => {
                if let Some(j) = nd.iy {
                    row[j] += s;
                }
                if let Some(j) = nd.ipsi {
                    row[j] += s * d;
                }
                if let Some(j) = nd.iphi {
                    row[j] -= s * z;
                }
                curvature -= s * d * d / 2.0;
            }
            ElementKind::Yaw => {
                if let Some(j) = nd.ipsi {
                    row[j] += s;
                }
                curvature += s * nd.x;
            }
            ElementKind::Roll => {
                if let Some(j) = nd.iphi {
                    row[j] += s;
                }
            }
            ElementKind::Row => unreachable!("a row element's row is given"),
        }
    }
    // The ground's yaw reference is the tangent at the element
    // (taken at body a's position), which adds −κ·x_a for side b.
    if kind == ElementKind::Yaw && nb.is_none() {
        curvature -= na.x;
    }
    Ok((row, curvature))
}

/// Checks the `[contact]` table: ranges and names, not the profile files
/// (those are read where the nonlinear model is built).
fn validate_contact(c: &super::ContactSpec) -> Result<(), VehicleError> {
    let range = |field: &str, v: f64, lo: f64, hi: f64, unit: &str| {
        if v.is_finite() && v > lo && v < hi {
            Ok(())
        } else {
            Err(VehicleError::field(format!("contact.{field}"), format!("{v}: allowed {lo} < {field} < {hi} {unit}")))
        }
    };
    range("gauge", c.gauge, 0.3, 3.0, "m")?;
    range("back_to_back", c.back_to_back, 0.2, c.gauge, "m (less than the gauge)")?;
    range("mu", c.mu, 0.0, 2.0, "")?;
    range("shear_modulus", c.shear_modulus, 1e6, 1e13, "Pa")?;
    range("poisson", c.poisson, -1.0, 0.5, "")?;
    range("flange_clearance", c.flange_clearance, 0.0, 0.1, "m")?;
    range("flange_stiffness", c.flange_stiffness, 0.0, 1e12, "N/m")?;
    range("flange_angle", c.flange_angle, 0.0, std::f64::consts::FRAC_PI_2, "rad")?;
    if let Some(i) = c.inclination {
        range("inclination", i.abs() + f64::MIN_POSITIVE, 0.0, 0.2, "rad (absolute value)")?;
    }
    if c.creep_law.parse::<crate::contact::creep::CreepLaw>().is_err() {
        return Err(VehicleError::field(
            "contact.creep_law",
            format!("unknown creep law '{}'; allowed: {}", c.creep_law, crate::contact::creep::LAW_NAMES.join(", ")),
        ));
    }
    if c.wheel.is_some() != c.rail.is_some() {
        return Err(VehicleError::field("contact.wheel", "give both wheel and rail profiles, or neither (linearised geometry)"));
    }
    if c.table.is_some() && c.wheel.is_some() {
        return Err(VehicleError::field("contact.table", "give either a contact table or wheel and rail profiles, not both"));
    }
    if c.table_fingerprint.is_some() && c.table.is_none() {
        return Err(VehicleError::field("contact.table_fingerprint", "only with contact.table"));
    }
    Ok(())
}
