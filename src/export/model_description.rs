//! modelDescription.xml, generated with quick-xml from the variable table.
//!
//! Element order is the one the FMI 2.0 schema fixes: CoSimulation,
//! UnitDefinitions, LogCategories, DefaultExperiment, ModelVariables,
//! ModelStructure; each is written by its own step of [`model_description`].

use crate::simulation::{Causality, Role, VarType, Variable};
use crate::vehicle::{Description, Params, units};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

/// The model identifier: the name of the shared library in `binaries/`.
pub const MODEL_IDENTIFIER: &str = "railfmu";

/// Log categories the FMU understands (`fmi2SetDebugLogging`): the FMI
/// layer's own list, so the two cannot drift apart.
pub use crate::fmi::log::CATEGORIES as LOG_CATEGORIES;

/// Default experiment written into the FMU.
pub const DEFAULT_STOP_TIME: f64 = 10.0;
/// Default communication step, s.
pub const DEFAULT_STEP: f64 = 1e-3;
/// Default tolerance (relative).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The icon of every FMU (`model.png` at the archive's root, FMI 2.0
/// §2.2.1): drawn by `fmu-template/make_icon.py`, committed as a PNG.
pub const ICON: &[u8] = include_bytes!("../../fmu-template/model.png");

/// The display units offered for a unit (FMI 2.0 `DisplayUnit`: display
/// value = factor × value in the unit): (unit, display unit, factor).
pub const DISPLAY_UNITS: &[(&str, &str, f64)] =
    &[("m", "mm", 1e3), ("m/s", "km/h", 3.6), ("N", "kN", 1e-3), ("N.m", "kN.m", 1e-3), ("rad", "mrad", 1e3), ("rad/s", "mrad/s", 1e3)];

/// The unit name a Real is declared with: its SI unit, `1` when dimensionless.
pub fn declared_unit(v: &Variable) -> &str {
    if v.unit.is_empty() { "1" } else { v.unit.as_str() }
}

/// The display unit shown by default for an input or output (the
/// parameters keep their SI unit; their units still offer the display units).
fn display_unit(v: &Variable) -> Option<&'static str> {
    if matches!(v.causality, Causality::Input | Causality::Output) {
        DISPLAY_UNITS.iter().find(|(u, _, _)| *u == v.unit).map(|(_, d, _)| *d)
    } else {
        None
    }
}

fn fmt_f64(v: f64) -> String {
    // Shortest representation that reads back exactly.
    format!("{v:?}")
}

type Xml = Writer<Vec<u8>>;

fn ev(w: &mut Xml, e: Event) {
    w.write_event(e).expect("writing to memory cannot fail");
}

/// Writes modelDescription.xml for `desc` with the variables `vars` and
/// `guid`, in the element order of the schema.
pub fn model_description(desc: &Description, vars: &[Variable], guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    ev(&mut w, Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    write_header(&mut w, desc, guid);
    write_co_simulation(&mut w);
    write_unit_definitions(&mut w, vars);
    write_log_categories(&mut w);
    write_default_experiment(&mut w);
    write_model_variables(&mut w, vars);
    write_model_structure(&mut w, desc, vars);
    ev(&mut w, Event::End(BytesEnd::new("fmiModelDescription")));
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    s
}

/// The root element's start: names, GUID, the tool and the `[metadata]`
/// of the vehicle file (with the project's defaults).
fn write_header(w: &mut Xml, desc: &Description, guid: &str) {
    let description = if desc.description.is_empty() { desc.name.clone() } else { desc.description.clone() };
    let generation = format!("railfmu {}", env!("CARGO_PKG_VERSION"));
    let meta = &desc.metadata;
    let mut root = BytesStart::new("fmiModelDescription").with_attributes([
        ("fmiVersion", "2.0"),
        ("modelName", desc.name.as_str()),
        ("guid", guid),
        ("description", description.as_str()),
        ("author", meta.author()),
        ("version", meta.version()),
    ]);
    if let Some(c) = meta.copyright() {
        root.push_attribute(("copyright", c));
    }
    root.extend_attributes([
        ("license", meta.license()),
        ("generationTool", generation.as_str()),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", "0"),
    ]);
    ev(w, Event::Start(root));
}

/// The co-simulation capabilities.
fn write_co_simulation(w: &mut Xml) {
    ev(
        w,
        Event::Empty(BytesStart::new("CoSimulation").with_attributes([
            ("modelIdentifier", MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ])),
    );
}

/// The units the Reals use, in the order of the unit table, then `1`
/// (dimensionless) if used; each with its base units and display units.
fn write_unit_definitions(w: &mut Xml, vars: &[Variable]) {
    let reals: Vec<&Variable> = vars.iter().filter(|v| v.var_type == VarType::Real).collect();
    let mut used: Vec<&str> = units::UNITS.iter().map(|(n, _)| *n).filter(|n| reals.iter().any(|v| v.unit == *n)).collect();
    if reals.iter().any(|v| v.unit.is_empty()) {
        used.push("1");
    }
    ev(w, Event::Start(BytesStart::new("UnitDefinitions")));
    for name in used {
        ev(w, Event::Start(BytesStart::new("Unit").with_attributes([("name", name)])));
        let mut base = BytesStart::new("BaseUnit");
        if let Some(b) = units::base(name) {
            for (attr, e) in [("kg", b.kg), ("m", b.m), ("s", b.s), ("rad", b.rad)] {
                if e != 0 {
                    base.push_attribute((attr, e.to_string().as_str()));
                }
            }
        }
        ev(w, Event::Empty(base));
        for (_, display, factor) in DISPLAY_UNITS.iter().filter(|(u, _, _)| *u == name) {
            ev(
                w,
                Event::Empty(BytesStart::new("DisplayUnit").with_attributes([("name", *display), ("factor", fmt_f64(*factor).as_str())])),
            );
        }
        ev(w, Event::End(BytesEnd::new("Unit")));
    }
    ev(w, Event::End(BytesEnd::new("UnitDefinitions")));
}

/// The log categories `fmi2SetDebugLogging` accepts.
fn write_log_categories(w: &mut Xml) {
    ev(w, Event::Start(BytesStart::new("LogCategories")));
    for (name, d) in LOG_CATEGORIES {
        ev(w, Event::Empty(BytesStart::new("Category").with_attributes([("name", *name), ("description", *d)])));
    }
    ev(w, Event::End(BytesEnd::new("LogCategories")));
}

/// The default experiment.
fn write_default_experiment(w: &mut Xml) {
    ev(
        w,
        Event::Empty(BytesStart::new("DefaultExperiment").with_attributes([
            ("startTime", "0.0"),
            ("stopTime", fmt_f64(DEFAULT_STOP_TIME).as_str()),
            ("tolerance", fmt_f64(DEFAULT_TOLERANCE).as_str()),
            ("stepSize", fmt_f64(DEFAULT_STEP).as_str()),
        ])),
    );
}

/// Every variable, in the order of the table (index = position + 1).
fn write_model_variables(w: &mut Xml, vars: &[Variable]) {
    ev(w, Event::Start(BytesStart::new("ModelVariables")));
    for (i, v) in vars.iter().enumerate() {
        ev(w, Event::Comment(quick_xml::events::BytesText::new(&format!(" index {} ", i + 1))));
        let vr = v.vr.to_string();
        // "discrete" for a Boolean that follows the state (FMI 2.0 allows
        // "continuous" only for Reals; see Variable::fmi_variability).
        let mut sv = BytesStart::new("ScalarVariable").with_attributes([
            ("name", v.name.as_str()),
            ("valueReference", vr.as_str()),
            ("causality", v.causality.fmi_name()),
            ("variability", v.fmi_variability()),
        ]);
        if v.causality == Causality::CalculatedParameter {
            sv.push_attribute(("initial", "calculated"));
        }
        if !v.description.is_empty() {
            sv.push_attribute(("description", v.description.as_str()));
        }
        ev(w, Event::Start(sv));
        ev(w, Event::Empty(type_element(v)));
        ev(w, Event::End(BytesEnd::new("ScalarVariable")));
    }
    ev(w, Event::End(BytesEnd::new("ModelVariables")));
}

/// The type element inside a ScalarVariable (`Real`, `Boolean`) with its
/// unit, range, nominal and start.
fn type_element(v: &Variable) -> BytesStart<'static> {
    let mut e = BytesStart::new(v.var_type.fmi_name());
    match v.var_type {
        VarType::Real => {
            e.push_attribute(("unit", declared_unit(v)));
            if let Some(d) = display_unit(v) {
                e.push_attribute(("displayUnit", d));
            }
            // The valid range: fmi2SetReal refuses a value outside it.
            for (attr, bound) in [("min", v.min), ("max", v.max), ("nominal", v.nominal)] {
                if let Some(b) = bound {
                    e.push_attribute((attr, fmt_f64(b).as_str()));
                }
            }
            if let Some(s) = v.declared_start() {
                e.push_attribute(("start", fmt_f64(s).as_str()));
            }
        }
        // A Boolean has no unit; its start (inputs and parameters only,
        // none today) is written as FMI's xs:boolean.
        VarType::Boolean => {
            if let Some(s) = v.declared_start() {
                e.push_attribute(("start", if s != 0.0 { "true" } else { "false" }));
            }
        }
    }
    e
}

/// The 1-based indices of the independent parameters a calculated
/// parameter follows (its InitialUnknowns dependencies).
fn formula_dependencies(desc: &Description, vars: &[Variable], v: &Variable) -> Vec<usize> {
    let formulas = Params::formulas(desc);
    let Some(f) = formulas.get(&v.name) else { return Vec::new() };
    let mut d: Vec<usize> = f
        .sources
        .iter()
        .filter_map(|s| vars.iter().position(|x| x.name == *s && x.causality == Causality::Parameter).map(|i| i + 1))
        .collect();
    d.sort_unstable();
    d
}

/// The direct dependencies of each output on the inputs (1-based indices):
/// the `dependencies` of ModelStructure/Outputs.
fn output_dependencies<'a>(desc: &Description, vars: &'a [Variable]) -> impl Fn(&Variable) -> Vec<usize> + 'a {
    // Outputs and their direct dependencies on inputs (measured by perturbing
    // each input without a step): coordinates, rates and spin are states; the
    // eigenvalues follow V; creepages and contact forces follow V, the
    // alignment and the curvature (and μ where the law saturates); a body's
    // ay = ÿ + V²κ − gφ0 keeps only the suspension's curvature strain. The
    // flange flag (a Boolean) depends on the alignment as the contact angle
    // does: both are functions of y − y0 alone.
    let input = |role: Role| vars.iter().position(|v| v.role == role && v.causality == Causality::Input).map(|i| i + 1);
    let (speed, y0, kappa, mu) = (input(Role::Speed), input(Role::TrackAlignment), input(Role::TrackCurvature), input(Role::Mu));
    // The cant enters the accelerations where a roll freedom couples to the
    // lateral one through the inertia (declared for every ay: a superset).
    let cant = input(Role::TrackCant);
    let profiles = desc.contact.as_ref().is_some_and(|c| c.wheel.is_some() || c.table.is_some());
    let load_transfer = desc.contact.as_ref().is_some_and(|c| c.load_height.is_some());
    // With the linear creep law the forces do not depend on μ (only the
    // utilisation and Nadal's limit do).
    let mu_law = mu.filter(|_| desc.contact.as_ref().is_some_and(|c| c.creep_law != "linear"));
    move |v: &Variable| -> Vec<usize> {
        use crate::simulation::variables::WheelQuantity as W;
        let list: Vec<Option<usize>> = match v.role {
            Role::CreepFx(..) | Role::CreepFy(..) | Role::SumY(_) | Role::PrudhommeMargin(_) => {
                vec![speed, y0, kappa, mu_law, if load_transfer { cant } else { None }]
            }
            Role::Wheel(_, _, q) => {
                let mut l = match q {
                    W::Q => vec![],
                    W::Normal => {
                        if profiles {
                            vec![y0]
                        } else {
                            vec![]
                        }
                    }
                    W::Delta | W::Flange => vec![y0],
                    W::FlangeQ => {
                        if profiles {
                            vec![y0]
                        } else {
                            vec![]
                        }
                    }
                    W::XiX | W::Spin => vec![speed, y0, kappa],
                    // (the rolling radius at y − y0 and the yaw rate against the rails,
                    // ψ̇ + Vκ, enter the lateral slip of a yawed wheelset)
                    W::XiY => vec![speed, y0, kappa],
                    W::Y | W::YQ | W::Mz | W::Power | W::TGamma => vec![speed, y0, kappa, mu_law],
                    W::NadalMargin | W::Utilisation => vec![speed, y0, kappa, mu],
                };
                // With load_height the wheel loads follow V²κ − gφ0 (and the
                // actuators' forces on the wheelset, added below).
                // With profiles the loads' lever arms are the contact positions at y − y0.
                // (With profiles even δ, the flag and the creepages follow the
                // loads: which points carry, and which carries more.)
                if load_transfer && (profiles || !matches!(q, W::Delta | W::Flange | W::XiX | W::XiY | W::Spin)) {
                    l.extend([speed, kappa, cant, if profiles { y0 } else { None }]);
                }
                l
            }
            Role::Acceleration(_) if v.name.starts_with("wheelset[") => vec![speed, y0, kappa, cant, mu_law],
            Role::Acceleration(_) => vec![kappa, cant],
            Role::StabilityMargin | Role::StabilityFrequency => vec![speed],
            _ => vec![],
        };
        let mut d: Vec<usize> = list.into_iter().flatten().collect();
        // An actuator force accelerates the bodies it acts on at once (and,
        // with load_height, shifts the wheel loads through the suspension).
        if matches!(v.role, Role::Acceleration(_))
            || (load_transfer
                && matches!(v.role, Role::Wheel(..) | Role::CreepFx(..) | Role::CreepFy(..) | Role::SumY(_) | Role::PrudhommeMargin(_)))
        {
            d.extend(vars.iter().enumerate().filter(|(_, a)| matches!(a.role, Role::Actuator(_))).map(|(i, _)| i + 1));
        }
        d.sort_unstable();
        d
    }
}

/// Outputs (with their direct dependencies on the inputs) and the
/// initial unknowns: the outputs and the calculated parameters.
fn write_model_structure(w: &mut Xml, desc: &Description, vars: &[Variable]) {
    let deps_of = output_dependencies(desc, vars);
    let unknown = |index: usize, deps: &[usize]| {
        let index = index.to_string();
        let mut u = BytesStart::new("Unknown").with_attributes([("index", index.as_str())]);
        let list: Vec<String> = deps.iter().map(usize::to_string).collect();
        u.push_attribute(("dependencies", list.join(" ").as_str()));
        if !deps.is_empty() {
            u.push_attribute(("dependenciesKind", vec!["dependent"; deps.len()].join(" ").as_str()));
        }
        u
    };
    ev(w, Event::Start(BytesStart::new("ModelStructure")));
    ev(w, Event::Start(BytesStart::new("Outputs")));
    for (i, v) in vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output) {
        ev(w, Event::Empty(unknown(i + 1, &deps_of(v))));
    }
    ev(w, Event::End(BytesEnd::new("Outputs")));
    ev(w, Event::Start(BytesStart::new("InitialUnknowns")));
    for (i, v) in vars.iter().enumerate() {
        match v.causality {
            // (no dependencies attribute: an output may depend on every input and parameter)
            Causality::Output => {
                let index = (i + 1).to_string();
                ev(w, Event::Empty(BytesStart::new("Unknown").with_attributes([("index", index.as_str())])));
            }
            Causality::CalculatedParameter => ev(w, Event::Empty(unknown(i + 1, &formula_dependencies(desc, vars, v)))),
            _ => {}
        }
    }
    ev(w, Event::End(BytesEnd::new("InitialUnknowns")));
    ev(w, Event::End(BytesEnd::new("ModelStructure")));
}
