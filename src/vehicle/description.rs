//! The vehicle file: serde types exactly as written in TOML.
//!
//! Every number may be written as a literal or as an expression of the named
//! parameters (see [`crate::expr`]). A minimal file:
//!
//! ```toml
//! name = "my-wheelset"
//! [parameters]
//! m = { value = 1250, unit = "kg", description = "wheelset mass" }
//! # … r0, l, lambda, delta0, epsilon, W, f11, f22, f23, f33, I, Iy, ky, kpsi
//! [[wheelset]]
//! name = "w1"
//! [[element]]
//! name = "lateral restraint"
//! kind = "lateral"
//! a = "w1"
//! stiffness = "ky"
//! ```
//!
//! Wheelset fields that are left out default to the book's symbols as
//! parameter names (`mass = "m"`, `r0 = "r0"`, `lambda = "lambda"` …).

use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::collections::BTreeMap;
use std::fmt;

/// A number or an expression of named parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A literal number.
    Num(f64),
    /// An expression such as `"2*hstar"`.
    Expr(String),
}

impl Value {
    /// A value that refers to the parameter `name`.
    pub fn name(name: &str) -> Value {
        Value::Expr(name.to_string())
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Num(v) => write!(f, "{v}"),
            Value::Expr(s) => write!(f, "{s}"),
        }
    }
}

impl Serialize for Value {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Value::Num(v) => s.serialize_f64(*v),
            Value::Expr(e) => s.serialize_str(e),
        }
    }
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Value, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Value;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or an expression string such as \"2*hstar\"")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
                Ok(Value::Num(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Value, E> {
                Ok(Value::Num(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Value, E> {
                Ok(Value::Num(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Value, E> {
                Ok(Value::Expr(v.to_string()))
            }
        }
        d.deserialize_any(V)
    }
}

/// Running direction (Wickens §9.2): in reverse the creep stiffness and
/// gyroscopic terms change sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Leading end first, as described.
    #[default]
    Forward,
    /// Running backwards.
    Reverse,
}

/// A named parameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterSpec {
    /// Its value: a number, or an expression of other parameters.
    pub value: Value,
    /// SI unit, e.g. `N/m`; empty or absent for dimensionless.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub unit: String,
    /// What it is (with the book's symbol and source where it has one).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
}

/// A wheelset: lateral displacement y and yaw ψ as freedoms (roll and
/// vertical displacement follow from the contact, docs/EQUATIONS.md §1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelsetSpec {
    /// Unique name, used in element references (`w1`).
    pub name: String,
    /// Longitudinal position of its centre, m, positive forward.
    #[serde(default = "zero")]
    pub x: Value,
    /// Mass, kg (default parameter `m`).
    #[serde(default = "d_m")]
    pub mass: Value,
    /// Yaw moment of inertia, kg·m² (default `I`).
    #[serde(default = "d_i")]
    pub yaw_inertia: Value,
    /// Spin (polar) moment of inertia, kg·m² (default `Iy`).
    #[serde(default = "d_iy")]
    pub spin_inertia: Value,
    /// Nominal rolling radius r0, m.
    #[serde(default = "d_r0")]
    pub r0: Value,
    /// Half the distance between the contact points l, m.
    #[serde(default = "d_l")]
    pub l: Value,
    /// Conicity λ (r_left − r_right = 2λy).
    #[serde(default = "d_lambda")]
    pub lambda: Value,
    /// Contact angle at the central position δ0, rad.
    #[serde(default = "d_delta0")]
    pub delta0: Value,
    /// Contact-angle parameter ε (δ_left − δ_right = 2εy/l).
    #[serde(default = "d_epsilon")]
    pub epsilon: Value,
    /// Axle load W, N.
    #[serde(default = "d_w", rename = "W")]
    pub axle_load: Value,
    /// Longitudinal creep coefficient f11, N.
    #[serde(default = "d_f11")]
    pub f11: Value,
    /// Lateral creep coefficient f22, N.
    #[serde(default = "d_f22")]
    pub f22: Value,
    /// Lateral/spin creep coefficient f23, N·m.
    #[serde(default = "d_f23")]
    pub f23: Value,
    /// Spin creep coefficient f33, N·m².
    #[serde(default = "d_f33")]
    pub f33: Value,
    /// Independently rotating wheels (Wickens §3.8): the wheels turn freely
    /// on the axle, so there is no longitudinal creep coupling (f11 drops
    /// out of the wheelset's equations).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub independent_wheels: bool,
}

fn zero() -> Value {
    Value::Num(0.0)
}
macro_rules! default_names {
    ($($f:ident => $n:literal),* $(,)?) => { $(fn $f() -> Value { Value::name($n) })* };
}
default_names!(d_m => "m", d_i => "I", d_iy => "Iy", d_r0 => "r0", d_l => "l",
    d_lambda => "lambda", d_delta0 => "delta0", d_epsilon => "epsilon", d_w => "W",
    d_f11 => "f11", d_f22 => "f22", d_f23 => "f23", d_f33 => "f33");

/// A freedom of a body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Freedom {
    /// Lateral displacement, m.
    Y,
    /// Roll angle, rad.
    Phi,
    /// Yaw angle, rad.
    Psi,
}

impl Freedom {
    /// The name used in coordinates (`b.phi`).
    pub fn as_str(self) -> &'static str {
        match self {
            Freedom::Y => "y",
            Freedom::Phi => "phi",
            Freedom::Psi => "psi",
        }
    }
}

fn all_freedoms() -> Vec<Freedom> {
    vec![Freedom::Y, Freedom::Phi, Freedom::Psi]
}

/// A rigid body other than a wheelset: car body, bogie frame, steering beam.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Unique name (`b`, `frame1` …).
    pub name: String,
    /// Longitudinal position of its centre of mass, m.
    #[serde(default = "zero")]
    pub x: Value,
    /// Mass, kg.
    pub mass: Value,
    /// Roll moment of inertia about its centre of mass, kg·m².
    #[serde(default = "zero")]
    pub roll_inertia: Value,
    /// Yaw moment of inertia about its centre of mass, kg·m².
    #[serde(default = "zero")]
    pub yaw_inertia: Value,
    /// Which of y, phi, psi it has (default all three).
    #[serde(default = "all_freedoms")]
    pub freedoms: Vec<Freedom>,
}

/// The kinds of suspension element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ElementKind {
    /// Lateral spring/damper between a point of `a` and a point of `b` at
    /// longitudinal position `x`, heights `za`, `zb` below the centres of mass.
    Lateral,
    /// Yaw spring/damper between `a` and `b`.
    Yaw,
    /// Roll spring/damper between `a` and `b`.
    Roll,
    /// A row of the compatibility matrix written out: `coefficients` maps
    /// coordinates (`w1.y`, `b.psi`) to their factors.
    Row,
}

/// A suspension element: one row of the compatibility matrix with a
/// stiffness and a damping (docs/EQUATIONS.md §4: E = aᵀ·diag(k)·a, D = aᵀ·diag(c)·a).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementSpec {
    /// Unique name.
    pub name: String,
    /// What kind of element.
    pub kind: ElementKind,
    /// First body (lateral, yaw, roll).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub a: Option<String>,
    /// Second body; absent means the track-fixed ground.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub b: Option<String>,
    /// Longitudinal position of a lateral element, m (default: the position of `a`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<Value>,
    /// Height of the attachment on `a` below its centre of mass, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub za: Option<Value>,
    /// Height of the attachment on `b` below its centre of mass, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zb: Option<Value>,
    /// Row coefficients for `kind = "row"`: coordinate name → factor.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coefficients: Option<BTreeMap<String, Value>>,
    /// For `kind = "row"`: the extension per unit track curvature (m² for a
    /// lateral row, m for a yaw row) when all coordinates are zero.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curvature: Option<Value>,
    /// Stiffness (N/m, N·m/rad): default 0. Must be ≥ 0 unless
    /// `allow_negative` is set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stiffness: Option<Value>,
    /// Allows a negative `stiffness`: an element that stands for a
    /// destabilising effect rather than a spring, such as the roll moment of
    /// vertical preloads acting above or below a centre of mass (a roll
    /// element of stiffness −W·h). Whether the vehicle stays stable is then
    /// for the analyses to say (eigenvalues, critical speed). Damping,
    /// series and stop stiffnesses stay ≥ 0.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub allow_negative: bool,
    /// Damping (N·s/m, N·m·s/rad): default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<Value>,
    /// When given, the damper acts in series with a spring of this stiffness
    /// (a yaw damper with its end stiffness, showing relaxation); this adds an
    /// internal coordinate. `stiffness` stays a spring in parallel with both.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series_stiffness: Option<Value>,
    /// Bump stop (nonlinear model): free play of the element, m (rad for
    /// yaw and roll). Beyond ±`clearance` a stop of `stop_stiffness` acts in
    /// parallel. The linear model ignores the stop (small motions).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clearance: Option<Value>,
    /// Stiffness of the bump stop beyond the clearance (N/m, N·m/rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_stiffness: Option<Value>,
    /// Piecewise-linear spring (nonlinear model): points `[extension,
    /// force]` (m or rad, N or N·m) with increasing extensions, through the
    /// origin, extrapolated with the end slopes; replaces `stiffness`. The
    /// linear model uses its slope at zero extension.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub force_table: Option<Vec<[f64; 2]>>,
    /// Piecewise-linear damper (nonlinear model): points `[velocity, force]`
    /// (m/s or rad/s, N or N·m), like `force_table`; replaces `damping`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_table: Option<Vec<[f64; 2]>>,
    /// An actuator acts along this element (active suspension or steering):
    /// the FMU gets the input `actuator.<name>` (N for a lateral element,
    /// N·m for yaw and roll), a force pushing body `a` in +y (+ψ, +φ) and
    /// `b` the opposite way. Its spring and damper, if any, act as well.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub actuator: bool,
}

/// Which equations the FMU and `railfmu simulate` integrate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// The linear model of docs/EQUATIONS.md §3–4.
    #[default]
    Linear,
    /// The nonlinear model of docs/EQUATIONS.md §6 (contact functions, saturating creep).
    Nonlinear,
}

/// The wheel–rail contact of the nonlinear model (`[contact]` in a vehicle
/// file). Paths are relative to the vehicle file; the exporter copies the
/// profiles into the FMU's resources.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Which model runs (default linear; `[contact]` is then used only by analyses).
    #[serde(default)]
    pub model: ModelKind,
    /// Wheel profile file (.prw, .ban, .csv), or absent for the wheelsets'
    /// linearised geometry (r0, λ, δ0, ε: coned wheels) with a flange spring.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel: Option<String>,
    /// Rail profile file (.prr, .ban, .csv); required with `wheel`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail: Option<String>,
    /// Contact table file(s) in railfmu's table format (docs/CONTACT.md,
    /// `railfmu geometry --table-out`), used in place of `wheel` and `rail`:
    /// one file for every wheelset, or a list of one per wheelset. Each
    /// table's central rolling radius must be its wheelset's r0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table: Option<OneOrMany>,
    /// Fingerprints of the tables' contents (`contact::table_file::fingerprint`),
    /// one per entry of `table`: a table that differs is refused. `railfmu
    /// export` writes them for the tables it puts into the FMU.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table_fingerprint: Option<OneOrMany>,
    /// Track gauge, m, measured `gauge_depth` below the rail tops.
    #[serde(default = "d_gauge")]
    pub gauge: f64,
    /// Depth below the rail top at which the gauge is measured, m.
    #[serde(default = "d_gauge_depth")]
    pub gauge_depth: f64,
    /// Back-to-back distance of the wheels (between the flange backs), m.
    #[serde(default = "d_b2b")]
    pub back_to_back: f64,
    /// Lateral coordinate of the flange back in the wheel profile file, m
    /// (profile coordinates: origin on the tape circle, flange towards
    /// negative y; −0.070 for S1002 in the SIMPACK convention). With
    /// `back_to_back` it places the wheels on the axle.
    #[serde(default = "d_flange_back")]
    pub flange_back: f64,
    /// Rail inclination applied to the rail profile, rad; absent: automatic
    /// (an upright profile is inclined 1:40, an inclined one used as it is).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inclination: Option<f64>,
    /// Creep law: linear, shen-hedrick-elkins, polach, fastsim.
    #[serde(default = "d_law")]
    pub creep_law: String,
    /// Coefficient of friction (the FMU input `mu` starts here).
    #[serde(default = "d_mu")]
    pub mu: f64,
    /// Shear modulus of wheel and rail, Pa.
    #[serde(default = "d_g")]
    pub shear_modulus: f64,
    /// Poisson's ratio.
    #[serde(default = "d_nu")]
    pub poisson: f64,
    /// Flangeway clearance of the linearised geometry, m.
    #[serde(default = "d_clearance")]
    pub flange_clearance: f64,
    /// Lateral stiffness of the flange contact of the linearised geometry, N/m.
    #[serde(default = "d_flange_k")]
    pub flange_stiffness: f64,
    /// Flange angle of the linearised geometry, rad: the contact angle used in
    /// Nadal's limit while the flange spring is in contact (70° by default).
    #[serde(default = "d_flange_angle")]
    pub flange_angle: f64,
    /// Half range of the contact table built from the profiles, m: the
    /// lateral displacement of a wheelset from the rails' centre that the
    /// nonlinear model can follow (beyond it the model reports derailment).
    #[serde(default = "d_table_ymax")]
    pub table_ymax: f64,
    /// Grid step of the contact table, m.
    #[serde(default = "d_table_step")]
    pub table_step: f64,
    /// Height above the rail top of the centre of mass of what each wheelset
    /// carries (its share of bogie and car body), m. Given, the wheel loads
    /// follow from the wheelset's quasi-static roll equilibrium (weight
    /// transfer, wheel lift); absent, each wheel carries half the axle load.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_height: Option<f64>,
}

/// One string or a list of them (`table = "a.csv"` or `table = ["a.csv", "b.csv"]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum OneOrMany {
    /// One entry.
    One(String),
    /// A list.
    Many(Vec<String>),
}

impl OneOrMany {
    /// The entries.
    pub fn list(&self) -> Vec<&str> {
        match self {
            OneOrMany::One(s) => vec![s.as_str()],
            OneOrMany::Many(v) => v.iter().map(String::as_str).collect(),
        }
    }
}

impl ContactSpec {
    /// The rail rotation the profiles are placed with: `inclination` when
    /// given, else automatic — a rail file that is already inclined (cant
    /// above 1:100) is used as it is, an upright one is laid at 1:40.
    pub fn rail_rotation(&self, rail: &crate::contact::profile::Profile) -> f64 {
        match self.inclination {
            Some(i) => i,
            None => match rail.estimate_cant() {
                Some(c) if c.abs() > 0.01 => 0.0,
                _ => (1.0f64 / 40.0).atan(),
            },
        }
    }

    /// The placement of wheel and rail profiles this table describes, for
    /// wheels of tape-circle radius `nominal_radius` (m) and the rail rotated
    /// by `rail_rotation` (rad, see [`ContactSpec::rail_rotation`]).
    pub fn contact_setup(&self, nominal_radius: f64, rail_rotation: f64) -> crate::contact::setup::ContactSetup {
        crate::contact::setup::ContactSetup {
            gauge: self.gauge,
            gauge_depth: self.gauge_depth,
            rail_rotation,
            wheel_spacing: crate::contact::setup::WheelSpacing::BackToBack { distance: self.back_to_back, flange_back_y: self.flange_back },
            nominal_radius,
            ..crate::contact::setup::ContactSetup::default()
        }
    }

    /// The grid of the contact table (`table_ymax`, `table_step`).
    pub fn table_options(&self) -> crate::contact::table::TableOptions {
        crate::contact::table::TableOptions { ymax: self.table_ymax, step: self.table_step }
    }

    /// The `[contact]` table with every default and `model = "nonlinear"`:
    /// the wheelsets' linearised (coned) geometry with a flange spring, the
    /// given creep law. Change fields for a variant:
    ///
    /// ```
    /// let c = railfmu::vehicle::ContactSpec { flange_clearance: 0.05, ..railfmu::vehicle::ContactSpec::coned("linear") };
    /// assert_eq!((c.gauge, c.mu, c.creep_law.as_str()), (1.435, 0.3, "linear"));
    /// ```
    pub fn coned(creep_law: &str) -> ContactSpec {
        ContactSpec {
            table: None,
            table_fingerprint: None,
            model: ModelKind::Nonlinear,
            wheel: None,
            rail: None,
            gauge: d_gauge(),
            gauge_depth: d_gauge_depth(),
            back_to_back: d_b2b(),
            flange_back: d_flange_back(),
            inclination: None,
            creep_law: creep_law.to_string(),
            mu: d_mu(),
            shear_modulus: d_g(),
            poisson: d_nu(),
            flange_clearance: d_clearance(),
            flange_stiffness: d_flange_k(),
            flange_angle: d_flange_angle(),
            table_ymax: d_table_ymax(),
            table_step: d_table_step(),
            load_height: None,
        }
    }
}

fn d_gauge() -> f64 {
    1.435
}
fn d_gauge_depth() -> f64 {
    0.014
}
fn d_b2b() -> f64 {
    1.360
}
fn d_flange_back() -> f64 {
    -0.070
}
fn d_table_ymax() -> f64 {
    0.012
}
fn d_table_step() -> f64 {
    5e-5
}
fn d_law() -> String {
    "shen-hedrick-elkins".into()
}
fn d_mu() -> f64 {
    0.3
}
fn d_g() -> f64 {
    82e9
}
fn d_nu() -> f64 {
    0.28
}
fn d_clearance() -> f64 {
    0.007
}
fn d_flange_k() -> f64 {
    1.0e8
}
fn d_flange_angle() -> f64 {
    70f64.to_radians()
}

/// Which integrator the nonlinear model uses (`[solver] method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SolverMethod {
    /// Dormand–Prince 5(4) normally, the Rosenbrock method when the
    /// vehicle's equations are stiff at the current speed (see
    /// [`SolverSpec::stiff_below`]).
    #[default]
    Auto,
    /// Always the explicit Dormand–Prince 5(4) method.
    DormandPrince,
    /// Always the linearly implicit Rosenbrock 2(3) method
    /// ([`crate::dynamics::stiff::Rosenbrock23`]).
    Rosenbrock,
}

/// Integrator choice (`[solver]` in a vehicle file; all optional).
///
/// ```toml
/// [solver]
/// method = "auto"        # or "dormand-prince", "rosenbrock"
/// stiff_below = 4.0      # m/s: auto switches to Rosenbrock below this speed
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSpec {
    /// The method.
    #[serde(default)]
    pub method: SolverMethod,
    /// Speed below which `auto` uses the Rosenbrock method, m/s. The
    /// wheelset creep damping f22/V makes the equations stiff at low speed:
    /// for Table 7.1's wheelset the fastest eigenvalue is about
    /// −1.4·10⁴/V 1/s (V in m/s), so below ≈ 4 m/s Dormand–Prince needs more
    /// than one step per millisecond for stability alone
    /// (tests/stiff_low_speed.rs measures both).
    #[serde(default = "d_stiff_below")]
    pub stiff_below: f64,
}

fn d_stiff_below() -> f64 {
    4.0
}

impl Default for SolverSpec {
    fn default() -> Self {
        SolverSpec { method: SolverMethod::Auto, stiff_below: d_stiff_below() }
    }
}

impl SolverSpec {
    /// True when the default settings are in use (then the vehicle file
    /// written back has no `[solver]` table).
    pub fn is_default(&self) -> bool {
        *self == SolverSpec::default()
    }

    /// True when the Rosenbrock method should run at speed `v` (m/s).
    pub fn implicit_at(&self, v: f64) -> bool {
        match self.method {
            SolverMethod::Auto => v < self.stiff_below,
            SolverMethod::DormandPrince => false,
            SolverMethod::Rosenbrock => true,
        }
    }
}

/// A whole vehicle file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Description {
    /// Vehicle name; becomes the FMU's model name.
    pub name: String,
    /// One paragraph on what the vehicle is.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Where its numbers come from (book figure and table).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub reference: String,
    /// Running direction.
    #[serde(default)]
    pub direction: Direction,
    /// Default forward speed, m/s.
    #[serde(default = "d_speed")]
    pub speed: f64,
    /// Who made the FMU's numbers and under which terms (`[metadata]`):
    /// the `version`, `author`, `copyright` and `license` of its
    /// modelDescription.xml.
    #[serde(default, skip_serializing_if = "Metadata::is_empty")]
    pub metadata: Metadata,
    /// Named parameters, by the book's symbols.
    #[serde(default)]
    pub parameters: BTreeMap<String, ParameterSpec>,
    /// Wheelsets, leading first.
    #[serde(default)]
    pub wheelset: Vec<WheelsetSpec>,
    /// Other bodies.
    #[serde(default)]
    pub body: Vec<BodySpec>,
    /// Suspension elements.
    #[serde(default)]
    pub element: Vec<ElementSpec>,
    /// Wheel–rail contact for the nonlinear model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact: Option<ContactSpec>,
    /// Integrator of the nonlinear model.
    #[serde(default, skip_serializing_if = "SolverSpec::is_default")]
    pub solver: SolverSpec,
    /// The track the vehicle runs on when nothing else gives one (`[track]`,
    /// the format of a track file): `simulate` without `--track` and the FMU
    /// add it to their `track.*` inputs. Absent: straight, perfect track.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub track: Option<crate::track::TrackSpec>,
}

/// The `[metadata]` table of a vehicle file: attributes of the FMU's
/// `fmiModelDescription`. Each is optional; [`Metadata::version`] and the
/// others give the value written, with the project's defaults.
///
/// ```toml
/// [metadata]
/// version = "2.1"
/// author = "Vehicle dynamics group"
/// copyright = "© 2026 Example Rail Ltd"
/// license = "CC-BY-4.0"
/// ```
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Metadata {
    /// Version of the model (default: the version of railfmu that wrote it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    /// Author of the model (default `railfmu`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    /// Copyright notice (default: none written).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub copyright: Option<String>,
    /// Licence of the FMU, preferably an SPDX identifier (default
    /// `Apache-2.0`, the licence of railfmu).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
}

impl Metadata {
    /// True when no field is given (the table is then not written).
    pub fn is_empty(&self) -> bool {
        *self == Metadata::default()
    }

    /// The `version` attribute.
    pub fn version(&self) -> &str {
        self.version.as_deref().unwrap_or(env!("CARGO_PKG_VERSION"))
    }

    /// The `author` attribute.
    pub fn author(&self) -> &str {
        self.author.as_deref().unwrap_or("railfmu")
    }

    /// The `copyright` attribute, if any.
    pub fn copyright(&self) -> Option<&str> {
        self.copyright.as_deref()
    }

    /// The `license` attribute.
    pub fn license(&self) -> &str {
        self.license.as_deref().unwrap_or(env!("CARGO_PKG_LICENSE"))
    }
}

fn d_speed() -> f64 {
    30.0
}
