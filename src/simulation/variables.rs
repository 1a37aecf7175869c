//! The variable table of a vehicle: every FMI variable with its value
//! reference, causality, unit and description. It is derived from the
//! description alone, so the exporter (modelDescription.xml) and the running
//! FMU (value references) always agree.

use crate::vehicle::{Assembly, Description, Freedom, Params, Value};

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before or (when tunable) between steps.
    Parameter,
    /// A parameter defined in the vehicle file by a formula of other
    /// parameters: it follows them and cannot be set (FMI 2.0
    /// `calculatedParameter`, with no start value).
    CalculatedParameter,
    /// Set by the host at every step.
    Input,
    /// Computed by the model.
    Output,
}

impl Causality {
    /// The `causality` attribute in modelDescription.xml.
    pub fn fmi_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set only before initialisation ends.
    Fixed,
    /// May change between steps.
    Tunable,
    /// Changes continuously in time.
    Continuous,
}

impl Variability {
    /// The FMI name of the variability of a Real (see
    /// [`Variable::fmi_variability`] for the spelling that depends on the type).
    pub fn fmi_name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
        }
    }
}

/// The value type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Boolean.
    Boolean,
}

impl VarType {
    /// FMI's name of the type: the element inside a ScalarVariable, and the
    /// suffix of `fmi2Get…`/`fmi2Set…`.
    pub fn fmi_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Boolean => "Boolean",
        }
    }
}

/// What a variable stands for inside the simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The forward speed V.
    Speed,
    /// Track input: lateral alignment y0.
    TrackAlignment,
    /// Track input: curvature κ.
    TrackCurvature,
    /// Track input: cant φ0.
    TrackCant,
    /// The named vehicle parameter with this index (in name order).
    VehicleParameter(usize),
    /// Start value of coordinate i.
    StartValue(usize),
    /// Start value of the rate of coordinate i.
    RateStart(usize),
    /// Coordinate i.
    Coordinate(usize),
    /// Rate of coordinate i.
    Rate(usize),
    /// Lateral acceleration ÿ + V²κ − g·φ0 of lateral coordinate i.
    Acceleration(usize),
    /// Longitudinal creep force of wheelset k, left (false) or right (true) wheel.
    CreepFx(usize, bool),
    /// Lateral creep force of wheelset k, left or right wheel.
    CreepFy(usize, bool),
    /// Coefficient of friction (nonlinear model).
    Mu,
    /// Spin (traction/brake) torque on wheelset k (nonlinear model).
    Torque(usize),
    /// Yaw (steering) torque on wheelset k.
    SteerTorque(usize),
    /// Force of actuator j (the j-th element with `actuator = true`).
    Actuator(usize),
    /// A quantity of one wheel of wheelset k (nonlinear model).
    Wheel(usize, bool, WheelQuantity),
    /// Lateral axle force ΣY of wheelset k.
    SumY(usize),
    /// Prud'homme limit minus |ΣY| of wheelset k.
    PrudhommeMargin(usize),
    /// Spin Ω of wheelset k.
    Omega(usize),
    /// Real part of the least-damped eigenvalue at the current speed.
    StabilityMargin,
    /// Frequency of the least-damped eigenvalue at the current speed.
    StabilityFrequency,
}

/// Per-wheel outputs of the nonlinear model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WheelQuantity {
    /// Normal force N.
    Normal,
    /// Vertical wheel load Q.
    Q,
    /// Lateral wheel–rail force Y (towards the rail's field side).
    Y,
    /// Y/Q.
    YQ,
    /// Nadal limit minus Y/Q.
    NadalMargin,
    /// Longitudinal creepage.
    XiX,
    /// Lateral creepage.
    XiY,
    /// Spin creepage.
    Spin,
    /// Spin moment.
    Mz,
    /// Adhesion utilisation.
    Utilisation,
    /// Contact angle.
    Delta,
    /// Creep power V·Tγ.
    Power,
    /// Wear number Tγ (creep power per metre rolled).
    TGamma,
    /// Vertical load on the flange-side contact point (two-point contact).
    FlangeQ,
    /// Flange contact: an fmi2Boolean output (held as 1 or 0 in the value
    /// table).
    Flange,
}

const WHEEL_QUANTITIES: [(WheelQuantity, &str, &str, &str); 15] = [
    (WheelQuantity::Normal, "N", "N", "normal force"),
    (WheelQuantity::Q, "Q", "N", "vertical wheel load"),
    (WheelQuantity::Y, "Y", "N", "lateral wheel-rail force, positive towards the rail's field side (outwards)"),
    (WheelQuantity::YQ, "YQ", "", "derailment quotient Y/Q"),
    (
        WheelQuantity::NadalMargin,
        "nadal_margin",
        "",
        "Nadal's limit (tan δ − μ)/(1 + μ tan δ) at the actual contact angle minus Y/Q (< 0: beyond the limit)",
    ),
    (WheelQuantity::XiX, "xi_x", "", "longitudinal creepage"),
    (WheelQuantity::XiY, "xi_y", "", "lateral creepage"),
    (WheelQuantity::Spin, "spin", "1/m", "spin creepage"),
    (WheelQuantity::Mz, "Mz", "N.m", "spin creep moment"),
    (WheelQuantity::Utilisation, "utilisation", "", "adhesion utilisation |F|/(μN)"),
    (WheelQuantity::Delta, "delta", "rad", "contact angle"),
    (WheelQuantity::Power, "power", "W", "creep power dissipated in the contact, V·Tγ"),
    (WheelQuantity::TGamma, "Tgamma", "N", "wear number Tγ = −(Fx·ξx + Fy·ξy): the creep energy dissipated per metre rolled"),
    (
        WheelQuantity::FlangeQ,
        "flange_Q",
        "N",
        "vertical load carried by the flange-side contact point (0 … Q in two-point contact; profiles only)",
    ),
    (WheelQuantity::Flange, "flange", "", "true while the wheel is in flange contact (Boolean)"),
];

impl WheelQuantity {
    /// The FMI type of the quantity's outputs: the flange flag is a
    /// Boolean, the others are Reals.
    pub fn var_type(self) -> VarType {
        match self {
            WheelQuantity::Flange => VarType::Boolean,
            _ => VarType::Real,
        }
    }
}

impl Variable {
    /// The `variability` attribute of the variable in modelDescription.xml.
    ///
    /// FMI 2.0 (§2.2.7, the `variability` attribute) allows "continuous"
    /// only for a variable of type Real; the default of the attribute is
    /// "continuous", so a Boolean must say otherwise. A Boolean that changes
    /// with the state (the flange flag) is "discrete": in co-simulation its
    /// value changes only at communication points, which is when this FMU
    /// computes its outputs. fmpy's `validate_fmu` refuses a continuous
    /// Boolean ("must have variability != continuous") and accepts
    /// causality output with variability discrete (initial calculated).
    /// [`Variability::Continuous`] in the table says that the value follows
    /// the state over time; the FMI spelling then depends on the type.
    pub fn fmi_variability(&self) -> &'static str {
        match (self.variability, self.var_type) {
            (Variability::Continuous, VarType::Boolean) => "discrete",
            (v, _) => v.fmi_name(),
        }
    }
}

/// True when the description selects the nonlinear model.
pub fn is_nonlinear(desc: &Description) -> bool {
    desc.contact.as_ref().is_some_and(|c| c.model == crate::vehicle::ModelKind::Nonlinear)
}

/// One FMI variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Value reference (unique within its type).
    pub vr: u32,
    /// Structured FMI name, e.g. `wheelset[1].y`.
    pub name: String,
    /// Value type.
    pub var_type: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// SI unit as in the vehicle file's unit list (empty: dimensionless).
    pub unit: String,
    /// One line on what it is.
    pub description: String,
    /// Start value (parameters and inputs; None for outputs). For a
    /// calculated parameter it is the formula's value at the start values
    /// of its sources: held in the value table, not declared in
    /// modelDescription.xml (see [`Variable::declared_start`]).
    pub start: Option<f64>,
    /// Smallest value allowed (the `min` attribute): the inputs' ranges of
    /// [`input_range`] and, for a parameter that is the whole value of a
    /// field of the vehicle file, the range the vehicle's validation
    /// enforces on that field ([`parameter_range`]); fmi2SetReal refuses a
    /// value outside.
    pub min: Option<f64>,
    /// Largest value allowed (the `max` attribute), as `min`.
    pub max: Option<f64>,
    /// The scale of the variable's values (the `nominal` attribute), where
    /// one is meaningful: the coordinates and their rates.
    pub nominal: Option<f64>,
    /// The formula of a calculated parameter, as written in the vehicle file.
    pub formula: Option<String>,
    /// For an independent parameter: the fields of the vehicle file whose
    /// whole value it is, each with the range its validation applies
    /// (`min` and `max` are their intersection), so that a refusal names
    /// the field.
    pub fields: Vec<(String, f64, f64)>,
    /// What it stands for.
    pub role: Role,
}

/// The valid range `(min, max)` of the input with role `role`, in its SI
/// unit (the constants of [`crate::limits`]); None for a variable without one.
pub fn input_range(role: Role) -> Option<(f64, f64)> {
    use crate::limits::*;
    let symmetric = |m: f64| Some((-m, m));
    match role {
        Role::Speed => Some((MIN_SPEED, MAX_SPEED)),
        Role::TrackAlignment => symmetric(MAX_ALIGNMENT),
        Role::TrackCurvature => symmetric(MAX_CURVATURE),
        Role::TrackCant => symmetric(MAX_CANT),
        Role::Mu => Some((MIN_MU, MAX_MU)),
        Role::Torque(_) | Role::SteerTorque(_) => symmetric(MAX_TORQUE),
        Role::Actuator(_) => symmetric(MAX_ACTUATOR_FORCE),
        _ => None,
    }
}

/// The fields of the vehicle file whose whole value is the independent
/// parameter `name`, each with the range the vehicle's validation enforces
/// on it (the parameter's `min` and `max` are their intersection) (`mass = "mb"`, a wheelset's
/// default `mass = "m"`, `stiffness = "ky"` …): masses and inertias from
/// [`crate::limits::MIN_MASS`] (or 0 for a body without that freedom),
/// wheel dimensions, loads and creep coefficients within their limits,
/// stiffnesses ≥ 0 unless the element has `allow_negative`, dampings ≥ 0.
/// Empty when the parameter is the whole value of no such field (it enters
/// only formulas, whose results are checked when initialisation ends).
pub fn parameter_fields(desc: &Description, name: &str) -> Vec<(String, f64, f64)> {
    use crate::limits::*;
    let is = |v: &Value| matches!(v, Value::Expr(s) if s.trim() == name);
    let opt = |v: &Option<Value>| v.as_ref().is_some_and(is);
    let mut ranges: Vec<(String, f64, f64)> = Vec::new();
    for (i, w) in desc.wheelset.iter().enumerate() {
        let f = |field: &str| format!("wheelset[{i}] '{}'.{field}", w.name);
        for (field, v, lo, hi) in [
            ("mass", &w.mass, MIN_MASS, MAX_MASS),
            ("yaw_inertia", &w.yaw_inertia, MIN_INERTIA, MAX_INERTIA),
            ("spin_inertia", &w.spin_inertia, 0.0, MAX_INERTIA),
            ("r0", &w.r0, MIN_WHEEL_DIMENSION, MAX_WHEEL_DIMENSION),
            ("l", &w.l, MIN_WHEEL_DIMENSION, MAX_WHEEL_DIMENSION),
            ("x", &w.x, -MAX_LENGTH, MAX_LENGTH),
            ("lambda", &w.lambda, -MAX_CONICITY, MAX_CONICITY),
            ("epsilon", &w.epsilon, -MAX_CONICITY, MAX_CONICITY),
            ("delta0", &w.delta0, -MAX_CONTACT_ANGLE, MAX_CONTACT_ANGLE),
            ("W", &w.axle_load, 0.0, MAX_AXLE_LOAD),
            ("f11", &w.f11, 0.0, MAX_CREEP_COEFFICIENT),
            ("f22", &w.f22, 0.0, MAX_CREEP_COEFFICIENT),
            ("f23", &w.f23, -MAX_CREEP_COEFFICIENT, MAX_CREEP_COEFFICIENT),
            ("f33", &w.f33, 0.0, MAX_CREEP_COEFFICIENT),
        ] {
            if is(v) {
                ranges.push((f(field), lo, hi));
            }
        }
    }
    for (i, b) in desc.body.iter().enumerate() {
        let f = |field: &str| format!("body[{i}] '{}'.{field}", b.name);
        let lo = |f: Freedom, min: f64| if b.freedoms.contains(&f) { min } else { 0.0 };
        for (field, v, lo, hi) in [
            ("mass", &b.mass, lo(Freedom::Y, MIN_MASS), MAX_MASS),
            ("roll_inertia", &b.roll_inertia, lo(Freedom::Phi, MIN_INERTIA), MAX_INERTIA),
            ("yaw_inertia", &b.yaw_inertia, lo(Freedom::Psi, MIN_INERTIA), MAX_INERTIA),
            ("x", &b.x, -MAX_LENGTH, MAX_LENGTH),
        ] {
            if is(v) {
                ranges.push((f(field), lo, hi));
            }
        }
    }
    for (i, e) in desc.element.iter().enumerate() {
        let f = |field: &str| format!("element[{i}] '{}'.{field}", e.name);
        let k_lo = if e.allow_negative { -MAX_STIFFNESS } else { 0.0 };
        if e.force_table.is_none() && opt(&e.stiffness) {
            ranges.push((f("stiffness"), k_lo, MAX_STIFFNESS));
        }
        if e.damping_table.is_none() && opt(&e.damping) {
            ranges.push((f("damping"), 0.0, MAX_DAMPING));
        }
        for (field, v) in [("series_stiffness", &e.series_stiffness), ("stop_stiffness", &e.stop_stiffness)] {
            if opt(v) {
                ranges.push((f(field), 0.0, MAX_STIFFNESS));
            }
        }
    }
    ranges
}

/// The `nominal` of a variable: the scale of a coordinate (1 mm of lateral
/// displacement, 1 mrad of roll or yaw: the size of hunting and curving
/// motions) and of its rate (that scale at about 10 rad/s, a hunting
/// frequency); None for the others, whose scale depends on the vehicle.
fn nominal_of(role: Role) -> Option<f64> {
    const COORDINATE: f64 = 1e-3;
    match role {
        Role::Coordinate(_) => Some(COORDINATE),
        Role::Rate(_) => Some(COORDINATE * 10.0),
        _ => None,
    }
}

impl Variable {
    /// The start value written in modelDescription.xml: none for an output
    /// or a calculated parameter (FMI 2.0 forbids a start with
    /// `initial="calculated"`).
    pub fn declared_start(&self) -> Option<f64> {
        match self.causality {
            Causality::CalculatedParameter | Causality::Output => None,
            _ => self.start,
        }
    }
}

impl Variable {
    /// Checks `value` against the variable's range: a message with the
    /// value, the range and the unit when it lies outside (or is not finite).
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("{value} is not a finite number"));
        }
        let u = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
        // A parameter: the field whose range it leaves, in the words of the
        // vehicle's validation.
        if let Some((field, lo, hi)) = self.fields.iter().find(|f| !(f.1..=f.2).contains(&value)) {
            return Err(format!(
                "{field}: {value:e}{u} is outside the allowed range {lo:e} … {hi:e}{u} (the field this parameter fills; min {} and max {} in modelDescription.xml)",
                self.min.unwrap_or(*lo),
                self.max.unwrap_or(*hi)
            ));
        }
        match (self.min, self.max) {
            (Some(lo), Some(hi)) if !(lo..=hi).contains(&value) => {
                Err(format!("{value}{u} is outside the valid range {lo} … {hi}{u} (the min and max of modelDescription.xml)"))
            }
            _ => Ok(()),
        }
    }
}

/// The coordinate name used in FMI variables: wheelsets are numbered from 1
/// (`wheelset[1].y`), bodies keep their names (`body.psi`).
pub fn coordinate_variable_name(asm: &Assembly, i: usize) -> String {
    let c = &asm.coords[i];
    let f = c.freedom.as_str();
    match (c.wheelset, c.body) {
        (Some(k), _) => format!("wheelset[{}].{f}", k + 1),
        (None, Some(b)) => format!("{}.{f}", asm.bodies[b].name),
        _ => unreachable!("a coordinate belongs to a wheelset or a body"),
    }
}

/// The name of the lateral acceleration output of lateral coordinate `i`:
/// the coordinate's name with `y` turned into `ay` (`wheelset[1].ay`,
/// `body.ay`).
pub fn acceleration_variable_name(asm: &Assembly, i: usize) -> String {
    let name = coordinate_variable_name(asm, i);
    let stem = name.strip_suffix(".y").expect("a lateral coordinate's name ends in .y");
    format!("{stem}.ay")
}

fn unit_of(f: Freedom) -> &'static str {
    match f {
        Freedom::Y => "m",
        Freedom::Phi | Freedom::Psi => "rad",
    }
}

/// Builds the variable table of `desc` (which must be valid).
pub fn variables(desc: &Description, asm: &Assembly) -> Vec<Variable> {
    let formulas = Params::formulas(desc);
    let mut out = Vec::new();
    let mut push = |name: String, causality, variability, unit: &str, description: String, start, role| {
        let vr = out.len() as u32;
        let fields = match role {
            Role::VehicleParameter(_) if causality == Causality::Parameter => parameter_fields(desc, &name),
            _ => Vec::new(),
        };
        let range = match role {
            Role::VehicleParameter(_) => fields.iter().map(|f| (f.1, f.2)).reduce(|a, b| (a.0.max(b.0), a.1.min(b.1))),
            _ => input_range(role),
        };
        let formula = match role {
            Role::VehicleParameter(_) => formulas.get(&name).map(|f| f.text.clone()),
            _ => None,
        };
        out.push(Variable {
            vr,
            name,
            // The value reference is the index in the table whatever the
            // type (so it is unique within each type, as FMI requires).
            var_type: match role {
                Role::Wheel(_, _, q) => q.var_type(),
                _ => VarType::Real,
            },
            causality,
            variability,
            unit: unit.to_string(),
            description,
            start,
            min: range.map(|r| r.0),
            max: range.map(|r| r.1),
            nominal: nominal_of(role),
            formula,
            fields,
            role,
        });
    };
    use Causality::*;
    use Variability::*;
    push("V".into(), Input, Continuous, "m/s",
        "forward speed (magnitude, within min and max), e.g. from a longitudinal train model; held over each step; the linear matrices are rebuilt when it changes, the nonlinear model keeps the wheelsets' spin".into(),
        Some(desc.speed), Role::Speed);
    push(
        "track.y0".into(),
        Input,
        Continuous,
        "m",
        "lateral alignment of the track centreline under the leading wheelset; trailing wheelsets see it delayed by their distance".into(),
        Some(0.0),
        Role::TrackAlignment,
    );
    push(
        "track.curvature".into(),
        Input,
        Continuous,
        "1/m",
        "track curvature, positive for a curve towards +y (left)".into(),
        Some(0.0),
        Role::TrackCurvature,
    );
    push(
        "track.cant".into(),
        Input,
        Continuous,
        "rad",
        "track cant angle, positive raising the right (outer, for a left curve) rail".into(),
        Some(0.0),
        Role::TrackCant,
    );
    let nonlinear = is_nonlinear(desc);
    if nonlinear {
        let mu = desc.contact.as_ref().map(|c| c.mu);
        push("mu".into(), Input, Continuous, "", "coefficient of friction between wheel and rail".into(), mu, Role::Mu);
        for k in 0..asm.wheelsets.len() {
            push(
                format!("wheelset[{}].torque", k + 1),
                Input,
                Continuous,
                "N.m",
                "traction (positive) or brake (negative) torque about the axle".into(),
                Some(0.0),
                Role::Torque(k),
            );
        }
    }
    for k in 0..asm.wheelsets.len() {
        push(
            format!("wheelset[{}].steer_torque", k + 1),
            Input,
            Continuous,
            "N.m",
            "yaw torque applied to the wheelset (active steering), positive turning the front towards +y".into(),
            Some(0.0),
            Role::SteerTorque(k),
        );
    }
    for (j, e) in desc.element.iter().filter(|e| e.actuator).enumerate() {
        let (unit, what) = match e.kind {
            crate::vehicle::ElementKind::Lateral => ("N", "lateral force"),
            crate::vehicle::ElementKind::Roll => ("N.m", "roll moment"),
            _ => ("N.m", "yaw moment"),
        };
        let between = match &e.b {
            Some(b) => format!("between {} and {b}", e.a.as_deref().unwrap_or("?")),
            None => format!("between {} and the track", e.a.as_deref().unwrap_or("?")),
        };
        push(
            format!("actuator.{}", e.name),
            Input,
            Continuous,
            unit,
            format!(
                "actuator {what} along element '{}' {between}, positive pushing the first body in +y (+psi, +phi) and the second the opposite way",
                e.name
            ),
            Some(0.0),
            Role::Actuator(j),
        );
    }
    for (k, (name, _)) in asm.params.iter().enumerate() {
        let spec = &desc.parameters[name];
        let (causality, description) = match formulas.get(name) {
            Some(f) => {
                let what = if spec.description.is_empty() { String::new() } else { format!("{}; ", spec.description) };
                (CalculatedParameter, format!("{what}calculated: {} (follows the parameters it names; cannot be set)", f.text))
            }
            None => (Parameter, spec.description.clone()),
        };
        push(name.to_string(), causality, Fixed, &spec.unit, description, asm.params.get(name), Role::VehicleParameter(k));
    }
    for i in 0..asm.coords.len() {
        let n = coordinate_variable_name(asm, i);
        let u = unit_of(asm.coords[i].freedom);
        push(format!("{n}_start"), Parameter, Fixed, u, format!("initial value of {n}"), Some(0.0), Role::StartValue(i));
    }
    for i in 0..asm.coords.len() {
        let n = coordinate_variable_name(asm, i);
        let u = match asm.coords[i].freedom {
            Freedom::Y => "m/s",
            _ => "rad/s",
        };
        push(format!("{n}_rate_start"), Parameter, Fixed, u, format!("initial rate of change of {n}"), Some(0.0), Role::RateStart(i));
    }
    for i in 0..asm.coords.len() {
        let n = coordinate_variable_name(asm, i);
        let (u, what) = match asm.coords[i].freedom {
            Freedom::Y => ("m", "lateral displacement from the track centreline"),
            Freedom::Phi => ("rad", "roll angle"),
            Freedom::Psi => ("rad", "yaw angle from the local track tangent"),
        };
        push(n, Output, Continuous, u, what.into(), None, Role::Coordinate(i));
    }
    for i in 0..asm.coords.len() {
        let n = coordinate_variable_name(asm, i);
        let u = match asm.coords[i].freedom {
            Freedom::Y => "m/s",
            _ => "rad/s",
        };
        push(format!("{n}_rate"), Output, Continuous, u, format!("rate of change of {n}"), None, Role::Rate(i));
    }
    for i in 0..asm.coords.len() {
        if asm.coords[i].freedom != Freedom::Y {
            continue;
        }
        let n = coordinate_variable_name(asm, i);
        let where_ = if nonlinear {
            if asm.coords[i].wheelset.is_some() { "under the wheelset" } else { "as the mean under the wheelsets" }
        } else {
            "under the vehicle's centre"
        };
        push(
            acceleration_variable_name(asm, i),
            Output,
            Continuous,
            "m/s2",
            format!(
                "lateral acceleration of {n} in the track plane, positive towards +y: d2y/dt2 + V^2*kappa - g*cant (the acceleration relative to the design track, plus the centripetal part, less the part balanced by cant: the uncompensated lateral acceleration; kappa and cant {where_}, g = 9.81 m/s2)"
            ),
            None,
            Role::Acceleration(i),
        );
    }
    let law = if nonlinear { "creep law of the vehicle file" } else { "linear Kalker" };
    for k in 0..asm.wheelsets.len() {
        for (side, right) in [("left", false), ("right", true)] {
            push(
                format!("wheelset[{}].{side}.Fx", k + 1),
                Output,
                Continuous,
                "N",
                if nonlinear {
                    format!("longitudinal creep force on the {side} wheel ({law}), positive forward")
                } else {
                    format!(
                        "longitudinal creep force on the {side} wheel (linear Kalker, −f11·ξx), positive towards the vehicle's front; 0 with independently rotating wheels"
                    )
                },
                None,
                Role::CreepFx(k, right),
            );
            push(
                format!("wheelset[{}].{side}.Fy", k + 1),
                Output,
                Continuous,
                "N",
                if nonlinear {
                    format!("lateral creep force on the {side} wheel in the contact plane ({law})")
                } else {
                    format!(
                        "lateral creep force on the {side} wheel (linear Kalker, −f22·ξy − f23·ω), positive towards +y; the spin ω is that of the whole contact angle δ0 ± ε·y/l, so the wheel carries ±f23·δ0/r0 towards its field side even when central (it cancels between the wheels); without the normal force's lateral component"
                    )
                },
                None,
                Role::CreepFy(k, right),
            );
            if nonlinear {
                for (q, short, unit, what) in WHEEL_QUANTITIES {
                    push(
                        format!("wheelset[{}].{side}.{short}", k + 1),
                        Output,
                        Continuous,
                        unit,
                        format!("{what}, {side} wheel"),
                        None,
                        Role::Wheel(k, right, q),
                    );
                }
            }
        }
        if nonlinear {
            push(
                format!("wheelset[{}].sumY", k + 1),
                Output,
                Continuous,
                "N",
                "lateral axle force on the track ΣY, positive towards +y".into(),
                None,
                Role::SumY(k),
            );
            push(
                format!("wheelset[{}].prudhomme_margin", k + 1),
                Output,
                Continuous,
                "N",
                "Prud'homme's track-shift limit 10 kN + W/3 minus |ΣY| (< 0: beyond the limit)".into(),
                None,
                Role::PrudhommeMargin(k),
            );
            push(format!("wheelset[{}].omega", k + 1), Output, Continuous, "rad/s", "wheelset spin speed Ω".into(), None, Role::Omega(k));
        }
    }
    push(
        "stability.margin".into(),
        Output,
        Continuous,
        "1/s",
        "real part of the least-damped eigenvalue of the linear vehicle at the current speed (> 0: unstable)".into(),
        None,
        Role::StabilityMargin,
    );
    push(
        "stability.frequency".into(),
        Output,
        Continuous,
        "Hz",
        "frequency of the least-damped eigenvalue at the current speed".into(),
        None,
        Role::StabilityFrequency,
    );
    out
}
