//! modelDescription.xml, generated with quick-xml from the variable table.
//!
//! Element order is the one the FMI 2.0 schema fixes: CoSimulation,
//! UnitDefinitions, LogCategories, DefaultExperiment, ModelVariables,
//! ModelStructure.

use crate::simulation::{Causality, Role, VarType, Variable};
use crate::vehicle::{Description, units};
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

fn fmt_f64(v: f64) -> String {
    // Shortest representation that reads back exactly.
    format!("{v:?}")
}

/// Writes modelDescription.xml for `desc` with the variables `vars` and `guid`.
pub fn model_description(desc: &Description, vars: &[Variable], guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let ev = |w: &mut Writer<Vec<u8>>, e: Event| w.write_event(e).expect("writing to memory cannot fail");
    ev(&mut w, Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    let description = if desc.description.is_empty() { desc.name.clone() } else { desc.description.clone() };
    let generation = format!("railfmu {}", env!("CARGO_PKG_VERSION"));
    let root = BytesStart::new("fmiModelDescription").with_attributes([
        ("fmiVersion", "2.0"),
        ("modelName", desc.name.as_str()),
        ("guid", guid),
        ("description", description.as_str()),
        ("generationTool", generation.as_str()),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", "0"),
    ]);
    ev(&mut w, Event::Start(root));

    ev(
        &mut w,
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

    // Units actually used, in the order of the unit table.
    let used: Vec<&str> = units::UNITS.iter().map(|(n, _)| *n).filter(|n| vars.iter().any(|v| v.unit == *n)).collect();
    ev(&mut w, Event::Start(BytesStart::new("UnitDefinitions")));
    for name in used {
        let b = units::base(name).expect("unit from the table");
        ev(&mut w, Event::Start(BytesStart::new("Unit").with_attributes([("name", name)])));
        let mut base = BytesStart::new("BaseUnit");
        for (attr, e) in [("kg", b.kg), ("m", b.m), ("s", b.s), ("rad", b.rad)] {
            if e != 0 {
                base.push_attribute((attr, e.to_string().as_str()));
            }
        }
        ev(&mut w, Event::Empty(base));
        ev(&mut w, Event::End(BytesEnd::new("Unit")));
    }
    ev(&mut w, Event::End(BytesEnd::new("UnitDefinitions")));

    ev(&mut w, Event::Start(BytesStart::new("LogCategories")));
    for (name, d) in LOG_CATEGORIES {
        ev(&mut w, Event::Empty(BytesStart::new("Category").with_attributes([("name", *name), ("description", *d)])));
    }
    ev(&mut w, Event::End(BytesEnd::new("LogCategories")));

    ev(
        &mut w,
        Event::Empty(BytesStart::new("DefaultExperiment").with_attributes([
            ("startTime", "0.0"),
            ("stopTime", fmt_f64(DEFAULT_STOP_TIME).as_str()),
            ("tolerance", fmt_f64(DEFAULT_TOLERANCE).as_str()),
            ("stepSize", fmt_f64(DEFAULT_STEP).as_str()),
        ])),
    );

    ev(&mut w, Event::Start(BytesStart::new("ModelVariables")));
    for (i, v) in vars.iter().enumerate() {
        ev(&mut w, Event::Comment(quick_xml::events::BytesText::new(&format!(" index {} ", i + 1))));
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        // "discrete" for a Boolean that follows the state (FMI 2.0 allows
        // "continuous" only for Reals; see Variable::fmi_variability).
        let variability = v.fmi_variability();
        let vr = v.vr.to_string();
        let mut sv = BytesStart::new("ScalarVariable").with_attributes([
            ("name", v.name.as_str()),
            ("valueReference", vr.as_str()),
            ("causality", causality),
            ("variability", variability),
        ]);
        if !v.description.is_empty() {
            sv.push_attribute(("description", v.description.as_str()));
        }
        ev(&mut w, Event::Start(sv));
        let element = match v.var_type {
            VarType::Real => {
                let mut real = BytesStart::new("Real");
                if let Some(s) = v.start {
                    real.push_attribute(("start", fmt_f64(s).as_str()));
                }
                if !v.unit.is_empty() {
                    real.push_attribute(("unit", v.unit.as_str()));
                }
                // The valid range: fmi2SetReal refuses a value outside it.
                for (attr, bound) in [("min", v.min), ("max", v.max)] {
                    if let Some(b) = bound {
                        real.push_attribute((attr, fmt_f64(b).as_str()));
                    }
                }
                real
            }
            // A Boolean has no unit; its start (inputs and parameters
            // only, none today) is written as FMI's xs:boolean.
            VarType::Boolean => {
                let mut boolean = BytesStart::new("Boolean");
                if let Some(s) = v.start {
                    boolean.push_attribute(("start", if s != 0.0 { "true" } else { "false" }));
                }
                boolean
            }
        };
        ev(&mut w, Event::Empty(element));
        ev(&mut w, Event::End(BytesEnd::new("ScalarVariable")));
    }
    ev(&mut w, Event::End(BytesEnd::new("ModelVariables")));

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
    let deps_of = |v: &Variable| -> Vec<String> {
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
        d.iter().map(usize::to_string).collect()
    };
    ev(&mut w, Event::Start(BytesStart::new("ModelStructure")));
    for section in ["Outputs", "InitialUnknowns"] {
        ev(&mut w, Event::Start(BytesStart::new(section)));
        for (i, v) in vars.iter().enumerate() {
            if v.causality != Causality::Output {
                continue;
            }
            let index = (i + 1).to_string();
            let mut u = BytesStart::new("Unknown").with_attributes([("index", index.as_str())]);
            if section == "Outputs" {
                let deps = deps_of(v);
                u.push_attribute(("dependencies", deps.join(" ").as_str()));
                if !deps.is_empty() {
                    u.push_attribute(("dependenciesKind", vec!["dependent"; deps.len()].join(" ").as_str()));
                }
            }
            ev(&mut w, Event::Empty(u));
        }
        ev(&mut w, Event::End(BytesEnd::new(section)));
    }
    ev(&mut w, Event::End(BytesEnd::new("ModelStructure")));
    ev(&mut w, Event::End(BytesEnd::new("fmiModelDescription")));
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    s
}
