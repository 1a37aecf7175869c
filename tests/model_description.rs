//! The committed modelDescription/ files are what the exporter generates
//! today, and every generated file is structurally sound.

use quick_xml::events::Event;
use railfmu::{export, vehicle};
use std::path::Path;

/// The built-in vehicles, plus wickens-three-axle with the nonlinear model
/// (`export --nonlinear`), whose flange flags are the FMU's Boolean variables.
fn descriptions() -> Vec<(String, vehicle::Description)> {
    let mut all: Vec<(String, vehicle::Description)> =
        vehicle::builtin::names().into_iter().map(|n| (n.to_string(), vehicle::load(n).unwrap())).collect();
    let mut nonlinear = vehicle::load("wickens-three-axle").unwrap();
    nonlinear.contact = Some(vehicle::ContactSpec::coned("shen-hedrick-elkins"));
    all.push(("wickens-three-axle --nonlinear".into(), nonlinear));
    all
}

#[test]
fn committed_model_descriptions_are_fresh() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    for name in vehicle::builtin::names() {
        let path = dir.join(format!("{name}.xml"));
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        let generated = export::model_description_of(&vehicle::load(name).unwrap()).unwrap();
        assert!(
            committed == generated,
            "{} is stale or missing: regenerate with `cargo run --release -- model-description --all` and commit it",
            path.display()
        );
    }
}

/// Reads back the XML and checks the rules of FMI 2.0 that fmpy's schema
/// validation does not: ModelStructure/Outputs lists exactly the outputs by
/// 1-based index, in order; every Real has a unit and every unit used is
/// defined; inputs and independent parameters have start values, outputs
/// and calculated parameters have none; only Reals are
/// "continuous" (FMI 2.0 §2.2.7) and a Boolean has no unit.
#[test]
fn model_structure_lists_exactly_the_outputs() {
    for (name, desc) in descriptions() {
        let xml = export::model_description_of(&desc).unwrap();
        let mut r = quick_xml::Reader::from_str(&xml);
        let (mut index, mut outputs, mut listed, mut units, mut used) = (0usize, vec![], vec![], vec![], vec![]);
        let (mut section, mut causality, mut variability) = (String::new(), String::new(), String::new());
        loop {
            match r.read_event().unwrap() {
                Event::Eof => break,
                Event::Start(e) | Event::Empty(e) => {
                    let attr = |k: &str| {
                        e.try_get_attribute(k).unwrap().map(|a| a.normalized_value(quick_xml::XmlVersion::Explicit1_0).unwrap().to_string())
                    };
                    let qn = e.name();
                    match qn.0 {
                        "ScalarVariable" => {
                            index += 1;
                            causality = attr("causality").unwrap();
                            variability = attr("variability").unwrap();
                            if causality == "output" {
                                outputs.push(index);
                            }
                        }
                        "Real" => {
                            let has_start = attr("start").is_some();
                            let calculated = causality == "output" || causality == "calculatedParameter";
                            assert_eq!(has_start, !calculated, "{name}: variable {index} start value");
                            // Every Real names its unit ("1": dimensionless).
                            used.push(attr("unit").unwrap_or_else(|| panic!("{name}: variable {index} has no unit")));
                        }
                        "Boolean" => {
                            assert_eq!(attr("start").is_some(), causality != "output", "{name}: variable {index} start value");
                            assert_eq!(attr("unit"), None, "{name}: variable {index}");
                            assert_ne!(variability, "continuous", "{name}: variable {index} is a Boolean");
                        }
                        "Unit" => units.push(attr("name").unwrap()),
                        "Outputs" | "InitialUnknowns" => section = qn.0.to_string(),
                        "Unknown" if section == "Outputs" => listed.push(attr("index").unwrap().parse::<usize>().unwrap()),
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        assert!(!outputs.is_empty());
        assert_eq!(listed, outputs, "{name}: ModelStructure/Outputs");
        for u in used {
            assert!(units.contains(&u), "{name}: unit {u} not defined");
        }
    }
}

/// The speed is an input (issue #6: from a longitudinal train model) with
/// the vehicle's speed as start value, and every lateral coordinate `….y`
/// has its acceleration output `….ay` in m/s2.
#[test]
fn speed_is_an_input_and_every_lateral_coordinate_has_an_acceleration() {
    for name in vehicle::builtin::names() {
        let desc = vehicle::load(name).unwrap();
        let xml = export::model_description_of(&desc).unwrap();
        let variable = |n: &str| -> Option<String> {
            let at = xml.find(&format!("<ScalarVariable name=\"{n}\" "))?;
            let end = at + xml[at..].find("</ScalarVariable>")?;
            Some(xml[at..end].to_string())
        };
        let v = variable("V").unwrap_or_else(|| panic!("{name}: no V"));
        assert!(v.contains("causality=\"input\"") && v.contains("variability=\"continuous\"") && v.contains("unit=\"m/s\""), "{name}: {v}");
        let start: f64 = v.split("start=\"").nth(1).and_then(|s| s.split('"').next()).unwrap().parse().unwrap();
        assert_eq!(start, desc.speed, "{name}: start of V");
        let lateral: Vec<&str> =
            xml.split("<ScalarVariable name=\"").skip(1).filter_map(|s| s.split('"').next()).filter(|n| n.ends_with(".y")).collect();
        assert!(!lateral.is_empty());
        for y in lateral {
            let ay = format!("{}.ay", y.strip_suffix(".y").unwrap());
            let a = variable(&ay).unwrap_or_else(|| panic!("{name}: {y} has no {ay}"));
            assert!(a.contains("causality=\"output\"") && a.contains("unit=\"m/s2\""), "{name}: {a}");
        }
    }
}

/// The nonlinear vehicle's flange flags are Boolean outputs, variability
/// "discrete", no start value (initial is then "calculated"), listed in
/// ModelStructure/Outputs and InitialUnknowns with the contact angle's
/// dependency (both are functions of y − y0: the alignment input only).
#[test]
fn flange_flags_are_discrete_boolean_outputs_like_the_contact_angle() {
    let (_, desc) = descriptions().pop().unwrap();
    let xml = export::model_description_of(&desc).unwrap();
    let blocks: Vec<&str> = xml.split("<ScalarVariable ").skip(1).map(|b| b.split("</ScalarVariable>").next().unwrap()).collect();
    let index_of = |n: &str| 1 + blocks.iter().position(|b| b.starts_with(&format!("name=\"{n}\""))).unwrap_or_else(|| panic!("no {n}"));
    let unknown = |section: &str, i: usize| -> Option<String> {
        let part = xml.split(&format!("<{section}>")).nth(1)?.split(&format!("</{section}>")).next()?;
        part.lines().find(|l| l.contains(&format!("index=\"{i}\""))).map(str::to_string)
    };
    let booleans: Vec<&&str> = blocks.iter().filter(|b| b.contains("<Boolean")).collect();
    assert_eq!(booleans.len(), 6, "three wheelsets, two wheels");
    for k in 1..=3 {
        for side in ["left", "right"] {
            let flag = format!("wheelset[{k}].{side}.flange");
            let i = index_of(&flag);
            let b = blocks[i - 1];
            assert!(b.contains("causality=\"output\"") && b.contains("variability=\"discrete\""), "{b}");
            assert!(b.contains("<Boolean/>"), "{b}");
            assert!(!b.contains("<Real"), "{b}");
            let delta = index_of(&format!("wheelset[{k}].{side}.delta"));
            let deps = |i: usize| {
                unknown("Outputs", i).and_then(|l| l.split("dependencies=\"").nth(1).map(|d| d.split('"').next().unwrap().to_string()))
            };
            assert_eq!(deps(i), deps(delta), "{flag}");
            assert_eq!(deps(i), Some(index_of("track.y0").to_string()), "{flag}");
            assert!(unknown("InitialUnknowns", i).is_some(), "{flag} is an initial unknown");
        }
    }
}

/// The declared direct dependencies cover the feedthrough that exists: for
/// nonlinear vehicles with weight transfer (`load_height`, coned and
/// S1002/UIC60 profiles), each input is perturbed without a step and every
/// Real output that changes must list that input in ModelStructure/Outputs
/// (a measurement, independent of how the exporter derives the list).
#[test]
fn declared_dependencies_cover_the_measured_feedthrough() {
    use railfmu::simulation::{Simulation, VarType};
    let profiles = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let mut cases = Vec::new();
    let mut coned = vehicle::load("wickens-two-axle").unwrap();
    coned.contact = Some(vehicle::ContactSpec { load_height: Some(1.8), ..vehicle::ContactSpec::coned("shen-hedrick-elkins") });
    cases.push(("wickens-two-axle, coned, load_height", coned));
    let mut plain = vehicle::load("wickens-three-axle").unwrap();
    plain.contact = Some(vehicle::ContactSpec::coned("shen-hedrick-elkins"));
    cases.push(("wickens-three-axle, coned", plain));
    if profiles.join("MBench_S1002_coars.prw").exists() {
        let mut d = vehicle::load("wickens-two-axle").unwrap();
        d.contact = Some(vehicle::ContactSpec {
            wheel: Some(profiles.join("MBench_S1002_coars.prw").display().to_string()),
            rail: Some(profiles.join("MBench_UIC60_coars.prr").display().to_string()),
            load_height: Some(1.8),
            ..vehicle::ContactSpec::coned("shen-hedrick-elkins")
        });
        cases.push(("wickens-two-axle, S1002/UIC60, load_height", d));
    }
    for (name, desc) in cases {
        let xml = export::model_description_of(&desc).unwrap();
        let outputs = xml.split("<Outputs>").nth(1).unwrap().split("</Outputs>").next().unwrap().to_string();
        let declared = |index: usize, input: usize| -> bool {
            outputs
                .lines()
                .find(|l| l.contains(&format!("index=\"{index}\"")))
                .and_then(|l| {
                    l.split("dependencies=\"")
                        .nth(1)
                        .map(|d| d.split('"').next().unwrap().split_whitespace().any(|x| x == input.to_string()))
                })
                .unwrap_or(false)
        };
        let mut sim = Simulation::new(desc).unwrap();
        let vr = |s: &Simulation, n: &str| s.vr(n).unwrap();
        sim.set_real(vr(&sim, "V"), 30.0).unwrap();
        sim.setup_experiment(Some(1e-6), 0.0).unwrap();
        sim.initialize().unwrap();
        // A state away from equilibrium: a few steps from an offset, in a curve.
        sim.set_real(vr(&sim, "track.curvature"), 1.0 / 600.0).unwrap();
        for k in 0..50 {
            sim.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let reals: Vec<(u32, usize, String)> = sim
            .variables()
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == railfmu::simulation::Causality::Output && v.var_type == VarType::Real)
            .map(|(i, v)| (v.vr, i + 1, v.name.clone()))
            .collect();
        let mut checked = 0;
        for (input, delta) in [("V", 1.0), ("track.curvature", 2e-4), ("track.cant", 0.02), ("track.y0", 1e-4), ("mu", -0.1)] {
            let ivr = vr(&sim, input);
            let index = ivr as usize + 1;
            let before: Vec<f64> = reals.iter().map(|(v, _, _)| sim.get_real(*v).unwrap()).collect();
            let base = sim.get_real(ivr).unwrap();
            sim.set_real(ivr, base + delta).unwrap();
            for ((v, i, n), b) in reals.iter().zip(&before) {
                let after = sim.get_real(*v).unwrap();
                if (after - b).abs() > 1e-9 * b.abs().max(1e-6) {
                    checked += 1;
                    assert!(declared(*i, index), "{name}: {n} changes with {input} ({b} → {after}) but does not declare it");
                }
            }
            sim.set_real(ivr, base).unwrap();
        }
        eprintln!("{name}: {checked} measured output–input dependencies, all declared");
        assert!(checked > 20, "{name}: the perturbations move outputs ({checked})");
    }
}

/// The `<ScalarVariable …>…</ScalarVariable>` blocks of `xml`, in order.
fn blocks(xml: &str) -> Vec<&str> {
    xml.split("<ScalarVariable ").skip(1).map(|b| b.split("</ScalarVariable>").next().unwrap()).collect()
}

/// The value of attribute `key` in `text` (the first occurrence).
fn attr<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    text.split(&format!(" {key}=\"")).nth(1).and_then(|s| s.split('"').next())
}

/// The manchester coach's parameters written as formulas of others in its
/// vehicle file (read here from the TOML, independently of the exporter)
/// are exactly its calculatedParameters: variability fixed, initial
/// calculated, no start, listed in InitialUnknowns with the independent
/// parameters their formula names as dependencies.
#[test]
fn formula_parameters_are_calculated_parameters() {
    let desc = vehicle::load("manchester-coach").unwrap();
    let xml = export::model_description_of(&desc).unwrap();
    let blocks = blocks(&xml);
    let index_of = |n: &str| 1 + blocks.iter().position(|b| b.starts_with(&format!("name=\"{n}\""))).unwrap();
    // From the file itself: a parameter whose value is a string naming a
    // letter-started token other than a number.
    let toml: toml::Value = toml::from_str(vehicle::builtin::get("manchester-coach").unwrap()).unwrap();
    let params = toml["parameters"].as_table().unwrap();
    let tokens = |s: &str| -> Vec<String> {
        s.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .filter(|t| t.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_'))
            .map(str::to_string)
            .collect()
    };
    let mut formulas = Vec::new();
    for (name, p) in params {
        if let Some(f) = p["value"].as_str()
            && !tokens(f).is_empty()
        {
            formulas.push((name.clone(), f.to_string()));
        }
    }
    assert!(formulas.len() >= 8, "the coach has about ten formula parameters: {formulas:?}");
    let initial = xml.split("<InitialUnknowns>").nth(1).unwrap().split("</InitialUnknowns>").next().unwrap();
    for b in &blocks {
        let name = attr(b, "name").unwrap_or_else(|| b.split('"').nth(1).unwrap());
        let formula = formulas.iter().find(|(n, _)| n == name);
        let causality = attr(b, "causality").unwrap();
        if let Some((_, f)) = formula {
            assert_eq!(causality, "calculatedParameter", "{name} = {f}");
            assert_eq!(attr(b, "variability"), Some("fixed"), "{name}");
            assert_eq!(attr(b, "initial"), Some("calculated"), "{name}");
            assert!(attr(b, "start").is_none(), "{name}: a calculated parameter has no start");
            assert!(b.contains(f.as_str()), "{name}: the description names the formula {f}");
            let line = initial
                .lines()
                .find(|l| l.contains(&format!("index=\"{}\"", index_of(name))))
                .unwrap_or_else(|| panic!("{name} in InitialUnknowns"));
            let deps: Vec<usize> = attr(line, "dependencies").unwrap().split_whitespace().map(|d| d.parse().unwrap()).collect();
            assert!(!deps.is_empty(), "{name}");
            for d in deps {
                let source = blocks[d - 1];
                assert_eq!(attr(source, "causality"), Some("parameter"), "{name} depends on an independent parameter");
            }
        } else if b.contains("variability=\"fixed\"") && causality != "parameter" {
            panic!("{name}: {causality} without a formula");
        }
    }
}

/// The root carries the metadata: the project's defaults without a
/// `[metadata]` table, the vehicle file's values with one.
#[test]
fn metadata_comes_from_the_vehicle_file_or_the_project() {
    let mut desc = vehicle::load("wickens-wheelset").unwrap();
    let root = |xml: &str| xml.split("<fmiModelDescription ").nth(1).unwrap().split('>').next().unwrap().to_string();
    let r = root(&export::model_description_of(&desc).unwrap());
    assert_eq!(attr(&r, "author"), Some("railfmu"));
    assert_eq!(attr(&r, "license"), Some("Apache-2.0"));
    assert_eq!(attr(&r, "version"), Some(env!("CARGO_PKG_VERSION")));
    assert_eq!(attr(&r, "copyright"), None);
    let text = format!(
        "{}\n[metadata]\nversion = \"2.1\"\nauthor = \"Bogie group\"\ncopyright = \"(c) 2026 Example Rail\"\nlicense = \"CC-BY-4.0\"\n",
        desc.to_toml()
    );
    desc = vehicle::Description::from_toml(&text, "metadata test").unwrap();
    let r = root(&export::model_description_of(&desc).unwrap());
    assert_eq!(
        [attr(&r, "version"), attr(&r, "author"), attr(&r, "copyright"), attr(&r, "license")],
        [Some("2.1"), Some("Bogie group"), Some("(c) 2026 Example Rail"), Some("CC-BY-4.0")]
    );
    // An unknown field is refused with its name.
    let bad = text.replace("author =", "writer =");
    let e = vehicle::Description::from_toml(&bad, "metadata test").unwrap_err().to_string();
    assert!(e.contains("writer"), "{e}");
}

/// Display units: each declared where its unit is used, with the factor of
/// its definition (1 m = 1000 mm, 1 m/s = 3.6 km/h, 1 N = 0.001 kN, 1 rad =
/// 1000 mrad); V is shown in km/h and the lateral displacements in mm.
#[test]
fn display_units_have_their_factors() {
    let xml = export::model_description_of(&vehicle::load("manchester-coach").unwrap()).unwrap();
    for (unit, display, factor) in [("m", "mm", 1000.0), ("m/s", "km/h", 3.6), ("N", "kN", 0.001), ("rad", "mrad", 1000.0)] {
        let block = xml.split(&format!("<Unit name=\"{unit}\">")).nth(1).unwrap().split("</Unit>").next().unwrap();
        let d = block.split("<DisplayUnit ").nth(1).unwrap_or_else(|| panic!("{unit} has no display unit"));
        assert_eq!(attr(&format!(" {d}"), "name"), Some(display));
        let f: f64 = attr(&format!(" {d}"), "factor").unwrap().parse().unwrap();
        assert_eq!(f, factor, "{unit} → {display}");
    }
    let b = blocks(&xml);
    let of = |n: &str| *b.iter().find(|x| x.starts_with(&format!("name=\"{n}\""))).unwrap();
    assert_eq!(attr(of("V"), "displayUnit"), Some("km/h"));
    assert_eq!(attr(of("wheelset[1].y"), "displayUnit"), Some("mm"));
}
