//! The variable table of a vehicle: every FMI variable with its value
//! reference, causality, unit and description. It is derived from the
//! description alone, so the exporter (modelDescription.xml) and the running
//! FMU (value references) always agree.

use crate::vehicle::{Assembly, Description, Freedom};

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before or (when tunable) between steps.
    Parameter,
    /// Set by the host at every step.
    Input,
    /// Computed by the model.
    Output,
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

/// The value type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Boolean.
    Boolean,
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
            (Variability::Fixed, _) => "fixed",
            (Variability::Tunable, _) => "tunable",
            (Variability::Continuous, VarType::Real) => "continuous",
            (Variability::Continuous, VarType::Boolean) => "discrete",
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
    /// Start value (parameters and inputs; None for outputs).
    pub start: Option<f64>,
    /// Smallest value allowed (the `min` attribute; inputs only).
    pub min: Option<f64>,
    /// Largest value allowed (the `max` attribute; inputs only).
    pub max: Option<f64>,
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

impl Variable {
    /// Checks `value` against the variable's range: a message with the
    /// value, the range and the unit when it lies outside (or is not finite).
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("{value} is not a finite number"));
        }
        match (self.min, self.max) {
            (Some(lo), Some(hi)) if !(lo..=hi).contains(&value) => {
                let u = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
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
    let mut out = Vec::new();
    let mut push = |name: String, causality, variability, unit: &str, description: String, start, role| {
        let vr = out.len() as u32;
        let range = input_range(role);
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
        push(name.to_string(), Parameter, Fixed, &spec.unit, spec.description.clone(), asm.params.get(name), Role::VehicleParameter(k));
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
