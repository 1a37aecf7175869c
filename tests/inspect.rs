//! `railfmu inspect` through the release binary: the round trip export →
//! `inspect --vehicle` → export keeps the GUID; tampered FMUs fail the
//! right check with a non-zero exit status; the documentation page lists
//! every variable of modelDescription.xml with its unit; no exported FMU
//! holds an absolute path.
//!
//! Run: `cargo build --release && cargo test --release --test inspect`
//! (the exporter packages `target/release/librailfmu.so`, which `cargo test`
//! does not build).

mod cli_common;

use cli_common::{entries, entry, guid_of, ok, railfmu_in};
use quick_xml::events::Event;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A fresh folder for one test, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let p = std::env::temp_dir().join(format!("railfmu-test-inspect-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Scratch(p)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn profile_dir() -> PathBuf {
    crate_dir().join("data/profiles").canonicalize().expect("data/profiles (see data/README.md)")
}

fn write_zip(path: &Path, files: &[(String, Vec<u8>)]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (n, d) in files {
        z.start_file(n.as_str(), opts).unwrap();
        z.write_all(d).unwrap();
    }
    z.finish().unwrap();
}

/// The attributes of every ScalarVariable of an XML text and of the type
/// element inside it (whose name is stored as `type`: `Real`, `Boolean`),
/// read with quick-xml independently of the exporter and of `railfmu inspect`.
fn xml_variables(xml: &str) -> Vec<std::collections::BTreeMap<String, String>> {
    let mut r = quick_xml::Reader::from_str(xml);
    let mut vars: Vec<std::collections::BTreeMap<String, String>> = Vec::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = e.name().as_ref().to_string();
                let is_type = matches!(name.as_str(), "Real" | "Integer" | "Boolean" | "String" | "Enumeration");
                if name == "ScalarVariable" || is_type {
                    if name == "ScalarVariable" {
                        vars.push(Default::default());
                    }
                    let v = vars.last_mut().unwrap();
                    if is_type {
                        v.insert("type".into(), name.clone());
                    }
                    for a in e.attributes() {
                        let a = a.unwrap();
                        v.insert(a.key.as_ref().to_string(), a.normalized_value(quick_xml::XmlVersion::Explicit1_0).unwrap().to_string());
                    }
                }
            }
            _ => {}
        }
    }
    vars
}

/// Export with `args`, write the vehicle back, export that again: the GUID,
/// modelDescription.xml and the vehicle file stay the same. Returns the GUID.
fn round_trip(dir: &Path, label: &str, args: &[&str]) -> String {
    let first = dir.join(format!("{label}.fmu"));
    let mut a = vec!["export"];
    a.extend_from_slice(args);
    let first_s = first.to_str().unwrap();
    a.extend_from_slice(&["-o", first_s]);
    ok(&railfmu_in(dir, &a), &format!("{label}: export"));
    let back_dir = dir.join(format!("{label}-back"));
    std::fs::create_dir_all(&back_dir).unwrap();
    let toml = back_dir.join("vehicle.toml");
    let out = ok(&railfmu_in(dir, &["inspect", first_s, "--vehicle", toml.to_str().unwrap()]), &format!("{label}: inspect --vehicle"));
    assert!(out.contains("none failed"), "{label}: {out}");
    // Re-export from another folder, naming the written file relatively:
    // the profiles must be found next to it.
    let second = dir.join(format!("{label}-again.fmu"));
    let rel = format!("{label}-back/vehicle.toml");
    ok(&railfmu_in(dir, &["export", &rel, "-o", second.to_str().unwrap()]), &format!("{label}: re-export"));
    let (g1, g2) = (guid_of(&first), guid_of(&second));
    assert_eq!(g1, g2, "{label}: GUID changed in the round trip");
    assert_eq!(entry(&first, "modelDescription.xml"), entry(&second, "modelDescription.xml"), "{label}");
    assert_eq!(entry(&first, "resources/vehicle.toml"), entry(&second, "resources/vehicle.toml"), "{label}");
    g1
}

#[test]
fn round_trip_keeps_the_guid() {
    let s = Scratch::new("round-trip");
    let dir = &s.0;
    let coach = round_trip(dir, "coach", &["manchester-coach"]);
    let three = round_trip(dir, "three", &["wickens-three-axle"]);
    let set = round_trip(dir, "set", &["wickens-three-axle", "--set", "kyd=0.1e6", "--set", "kt=0.1e6"]);
    let rev = round_trip(dir, "reverse", &["wickens-two-axle", "--reverse"]);
    let nl_file = crate_dir().join("examples/vehicles/three-axle-nonlinear.toml");
    let nl = round_trip(dir, "nonlinear", &[nl_file.to_str().unwrap()]);
    // The --set values and the direction survive: the GUIDs differ from the
    // plain vehicles' (a lost setting would give the same GUID back).
    assert_ne!(set, three);
    let plain_two = round_trip(dir, "two", &["wickens-two-axle"]);
    assert_ne!(rev, plain_two);
    // An embedded track (a spectrum: no file to carry) is written back as [track].
    std::fs::write(
        dir.join("fra.toml"),
        "[[section]]\nkind = \"tangent\"\nlength = 50\n[[section]]\nkind = \"transition\"\nlength = 50\n\
         [[section]]\nkind = \"curve\"\nlength = 500\nradius = -800\ncant_mm = 80\n\
         [irregularity]\nspectrum = \"fra-class-4\"\nseed = 7\n",
    )
    .unwrap();
    let tracked = round_trip(dir, "tracked", &["manchester-coach", "--track", "fra.toml"]);
    assert_ne!(tracked, coach, "the embedded track is part of the GUID");
    let written = std::fs::read_to_string(dir.join("tracked-back/vehicle.toml")).unwrap();
    assert!(written.contains("[[track.section]]") && written.contains("spectrum = \"fra-class-4\""), "{written}");
    let written = std::fs::read_to_string(dir.join("set-back/vehicle.toml")).unwrap();
    let d = railfmu::vehicle::Description::from_toml(&written, "set").unwrap();
    assert_eq!(d.parameters["kyd"].value, railfmu::vehicle::Value::Num(0.1e6));
    let written = std::fs::read_to_string(dir.join("reverse-back/vehicle.toml")).unwrap();
    assert!(written.contains("direction = \"reverse\""), "{written}");
    assert!(!coach.is_empty() && !nl.is_empty());
}

#[test]
fn round_trip_with_profile_files() {
    let s = Scratch::new("profiles");
    let dir = &s.0;
    let prof = profile_dir();
    let (wheel, rail) = (prof.join("MBench_S1002_v3.prw"), prof.join("MBench_UIC60_v3.prr"));
    // The nonlinear example with profiles named by absolute paths, from a
    // vehicle file in another folder than the export's working folder.
    let text = std::fs::read_to_string(crate_dir().join("examples/vehicles/three-axle-nonlinear.toml")).unwrap();
    let text = text.replace(
        "[contact]\nmodel = \"nonlinear\"",
        &format!("[contact]\nmodel = \"nonlinear\"\nwheel = \"{}\"\nrail = \"{}\"", wheel.display(), rail.display()),
    );
    assert!(text.contains("MBench_S1002_v3.prw"));
    let src = dir.join("src");
    std::fs::create_dir_all(&src).unwrap();
    std::fs::write(src.join("profiled.toml"), &text).unwrap();
    round_trip(dir, "profiled", &["src/profiled.toml"]);
    // The FMU holds the contact table computed at export and, as its record,
    // the profiles byte for byte; the vehicle written back names the table,
    // written next to it byte for byte.
    let back = dir.join("profiled-back");
    let fmu = dir.join("profiled.fmu");
    assert_eq!(entry(&fmu, "resources/profiles/wheel-MBench_S1002_v3.prw"), std::fs::read(&wheel).unwrap());
    assert_eq!(entry(&fmu, "resources/profiles/rail-MBench_UIC60_v3.prr"), std::fs::read(&rail).unwrap());
    assert_eq!(std::fs::read(back.join("table-1.csv")).unwrap(), entry(&fmu, "resources/contact/table-1.csv"));
    let written = std::fs::read_to_string(back.join("vehicle.toml")).unwrap();
    assert!(written.contains("table = \"table-1.csv\"") && !written.contains("wheel = "), "{written}");

    // The table taken out of the FMU fails the tables check.
    let files: Vec<_> = entries(&fmu).into_iter().filter(|(n, _)| !n.ends_with("table-1.csv")).collect();
    let broken = dir.join("no-table.fmu");
    write_zip(&broken, &files);
    let out = railfmu_in(dir, &["inspect", broken.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(text.contains("FAIL tables: contact.table names resources/contact/table-1.csv, which is not in the FMU"), "{text}");
    // … and --vehicle refuses to write a vehicle without its table.
    let out = railfmu_in(dir, &["inspect", broken.to_str().unwrap(), "--vehicle", "x.toml"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("contact.table"), "{}", String::from_utf8_lossy(&out.stderr));
}

/// Runs inspect on `fmu`, expects exit status 1 and a FAIL line starting
/// with `expected`.
fn fails_with(dir: &Path, fmu: &Path, expected: &str) -> String {
    let out = railfmu_in(dir, &["inspect", fmu.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(1), "{}: exit status\n{text}", fmu.display());
    assert!(
        text.lines().any(|l| l.trim_start().starts_with(&format!("FAIL {expected}"))),
        "{}: no line 'FAIL {expected}…' in\n{text}",
        fmu.display()
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("checks failed"));
    text
}

/// An edit of one archive entry: its new bytes, or None to drop it.
type Edit = dyn Fn(&str, Vec<u8>) -> Option<Vec<u8>>;

#[test]
fn tampered_fmus_fail_the_right_check() {
    let s = Scratch::new("tampered");
    let dir = &s.0;
    let good = dir.join("good.fmu");
    ok(&railfmu_in(dir, &["export", "wickens-three-axle", "-o", good.to_str().unwrap()]), "export");
    let text = ok(&railfmu_in(dir, &["inspect", good.to_str().unwrap()]), "inspect of a good FMU");
    assert!(!text.contains("FAIL") && !text.contains("WARN"), "{text}");
    let files = entries(&good);
    let variant = |name: &str, f: &Edit| {
        let v: Vec<(String, Vec<u8>)> = files.iter().filter_map(|(n, d)| f(n, d.clone()).map(|d| (n.clone(), d))).collect();
        let p = dir.join(name);
        write_zip(&p, &v);
        p
    };

    // The vehicle file edited (kyd changed): its hash is no longer the GUID,
    // and the variable table's start value of kyd no longer matches.
    let edited = variant("edited.fmu", &|n, d| {
        if n == "resources/vehicle.toml" {
            let t = String::from_utf8(d).unwrap();
            let i = t.find("[parameters.kyd]\nvalue = 700000.0").expect("kyd in the vehicle file");
            let mut t2 = t.clone();
            t2.replace_range(i..i + "[parameters.kyd]\nvalue = 700000.0".len(), "[parameters.kyd]\nvalue = 710000.0");
            Some(t2.into_bytes())
        } else {
            Some(d)
        }
    });
    let out = fails_with(dir, &edited, "guid: modelDescription.xml has GUID");
    assert!(out.contains("FAIL variables: variable #") && out.contains("kyd"), "{out}");

    // The binary removed.
    let no_bin = variant("no-binary.fmu", &|n, d| (!n.starts_with("binaries/")).then_some(d));
    fails_with(dir, &no_bin, "binary: binaries/linux64/railfmu.so is missing");

    // modelDescription.xml truncated half way.
    let truncated = variant("truncated.fmu", &|n, d| {
        if n == "modelDescription.xml" { Some(d[..d.len() / 2].to_vec()) } else { Some(d) }
    });
    fails_with(dir, &truncated, "modelDescription: modelDescription.xml does not parse");

    // A binary that lacks one function (fmpy then refuses to load the FMU):
    // the name fmi2CancelStep renamed inside the library.
    let renamed = variant("renamed-symbol.fmu", &|n, d| {
        if n.starts_with("binaries/") {
            let (from, to) = (b"fmi2CancelStep", b"fmi2CancelStop");
            let mut d = d;
            let mut i = 0;
            while i + from.len() <= d.len() {
                if &d[i..i + from.len()] == from {
                    d[i..i + from.len()].copy_from_slice(to);
                }
                i += 1;
            }
            Some(d)
        } else {
            Some(d)
        }
    });
    let out = fails_with(dir, &renamed, "binary: binaries/linux64/railfmu.so exports 33 of the 34");
    assert!(out.contains("missing: fmi2CancelStep"), "{out}");

    // The vehicle file removed.
    let no_vehicle = variant("no-vehicle.fmu", &|n, d| (n != "resources/vehicle.toml").then_some(d));
    fails_with(dir, &no_vehicle, "vehicle: resources/vehicle.toml is missing");

    // An absolute path slipped into the documentation.
    let with_path = variant("with-path.fmu", &|n, d| {
        if n == "documentation/index.html" {
            let mut d = d;
            d.extend_from_slice(b"<p>built in /home/someone/railfmu</p>");
            Some(d)
        } else {
            Some(d)
        }
    });
    fails_with(dir, &with_path, "paths: documentation/index.html holds absolute paths: /home/someone/railfmu");

    // Not a zip at all.
    let not_zip = dir.join("not-a-zip.fmu");
    std::fs::write(&not_zip, b"plain text").unwrap();
    fails_with(dir, &not_zip, "zip:");

    // Another railfmu version: said clearly, as a warning, not a failure.
    let other = variant("other-version.fmu", &|n, d| {
        if n == "modelDescription.xml" {
            let t = String::from_utf8(d).unwrap();
            Some(
                t.replace(&format!("generationTool=\"railfmu {}\"", env!("CARGO_PKG_VERSION")), "generationTool=\"railfmu 0.0.1\"")
                    .into_bytes(),
            )
        } else {
            Some(d)
        }
    });
    let out = railfmu_in(dir, &["inspect", other.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(text.contains("WARN version: built by \"railfmu 0.0.1\""), "{text}");
}

/// Text of an HTML cell without tags and with the five entities undone.
fn cell_text(html: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in html.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&amp;", "&").trim().to_string()
}

/// Rows (cells as text) of the first table after `heading` in `html`.
fn table_after(html: &str, heading: &str) -> Vec<Vec<String>> {
    let start = html.find(heading).unwrap_or_else(|| panic!("no {heading}"));
    let rest = &html[start..];
    let table = &rest[rest.find("<table>").unwrap()..rest.find("</table>").unwrap()];
    table
        .split("<tr>")
        .skip(1)
        .map(|row| row.split("<td").skip(1).map(|c| cell_text(&format!("<td{c}"))).collect::<Vec<_>>())
        .filter(|r| !r.is_empty())
        .collect()
}

#[test]
fn documentation_lists_every_variable_with_its_unit() {
    let s = Scratch::new("documentation");
    let dir = &s.0;
    let nl = crate_dir().join("examples/vehicles/three-axle-nonlinear.toml");
    for (label, args) in [
        ("coach", vec!["manchester-coach"]),
        ("articulated", vec!["wickens-articulated-3", "--reverse"]),
        ("nonlinear", vec![nl.to_str().unwrap()]),
        ("nonlinear-builtin", vec!["wickens-three-axle", "--nonlinear"]),
    ] {
        let fmu = dir.join(format!("{label}.fmu"));
        let mut a = vec!["export"];
        a.extend(args);
        a.extend(["-o", fmu.to_str().unwrap()]);
        ok(&railfmu_in(dir, &a), label);
        let xml = String::from_utf8(entry(&fmu, "modelDescription.xml")).unwrap();
        let html = String::from_utf8(entry(&fmu, "documentation/index.html")).unwrap();
        let vars = xml_variables(&xml);
        let rows = table_after(&html, "<h2>All variables</h2>");
        assert_eq!(rows.len(), vars.len(), "{label}: one row per ScalarVariable");
        for (i, (v, r)) in vars.iter().zip(&rows).enumerate() {
            // Columns: #, name, type, vr, causality, variability, unit, start, description.
            assert_eq!(r[0], (i + 1).to_string(), "{label}");
            assert_eq!(r[1], v["name"], "{label}: variable {}", i + 1);
            assert_eq!(r[2], v["type"], "{label}: type of {}", v["name"]);
            assert_eq!(r[3], v["valueReference"], "{label}: {}", v["name"]);
            assert_eq!(r[4], v["causality"], "{label}: {}", v["name"]);
            assert_eq!(r[5], v["variability"], "{label}: {}", v["name"]);
            // A Real without a unit is dimensionless ("1"); a Boolean has none.
            let unit = v.get("unit").map(String::as_str).unwrap_or(if v["type"] == "Real" { "1" } else { "" });
            assert_eq!(r[6], unit, "{label}: unit of {}", v["name"]);
            match v.get("start") {
                Some(st) if v["type"] == "Boolean" => {
                    assert_eq!(&r[7], st, "{label}: start of {}", v["name"])
                }
                Some(st) => {
                    let (a, b): (f64, f64) = (r[7].parse().unwrap(), st.parse().unwrap());
                    assert!((a - b).abs() <= 1e-11 * b.abs(), "{label}: start of {}: {a} vs {b}", v["name"]);
                }
                None => assert_eq!(r[7], "", "{label}: {} has no start", v["name"]),
            }
            assert_eq!(r[8], v.get("description").cloned().unwrap_or_default(), "{label}: {}", v["name"]);
        }
        // The nonlinear model's flange flags are the only Booleans: two per
        // wheelset, discrete outputs without a unit on the page.
        let booleans: Vec<&Vec<String>> = rows.iter().filter(|r| r[2] == "Boolean").collect();
        let nonlinear = label.starts_with("nonlinear");
        assert_eq!(booleans.len(), if nonlinear { 6 } else { 0 }, "{label}: Boolean rows");
        for r in &booleans {
            assert!(r[1].ends_with(".left.flange") || r[1].ends_with(".right.flange"), "{label}: {r:?}");
            assert_eq!((r[4].as_str(), r[5].as_str(), r[6].as_str()), ("output", "discrete", ""), "{label}: {r:?}");
        }
        assert_eq!(html.contains("fmi2GetBoolean"), nonlinear, "{label}: the page says how to read a Boolean");
        // The outputs table of the coupling interface has the type column too.
        let outputs = table_after(&html, "<h3>Outputs</h3>");
        let flange = outputs.iter().find(|r| r[1] == "wheelset[1].left.flange");
        match flange {
            Some(r) => assert_eq!((r[2].as_str(), r[3].as_str(), r[4].as_str()), ("Boolean", "", ""), "{label}: {r:?}"),
            None => assert!(!nonlinear, "{label}: no flange flag among the outputs"),
        }
        assert!(outputs.iter().all(|r| r[2] == "Real" || r[2] == "Boolean"), "{label}");
        // Summary, topology and model sections are there too.
        assert!(html.contains(&guid_of(&fmu)), "{label}: GUID");
        assert!(html.contains(&format!("railfmu {}", env!("CARGO_PKG_VERSION"))) || html.contains(env!("CARGO_PKG_VERSION")));
        let desc =
            railfmu::vehicle::Description::from_toml(&String::from_utf8(entry(&fmu, "resources/vehicle.toml")).unwrap(), label).unwrap();
        let elements = table_after(&html, "Suspension elements");
        assert_eq!(elements.len(), desc.element.len(), "{label}: one row per element");
        for (e, r) in desc.element.iter().zip(&elements) {
            assert_eq!(r[0], e.name);
            if let (Some(a), Some(b)) = (&e.a, &e.b) {
                assert_eq!(r[2], format!("{a} – {b}"), "{label}: {}", e.name);
            }
        }
        for w in &desc.wheelset {
            assert!(html.contains(&format!("<td>{}</td>", w.name)), "{label}: wheelset {}", w.name);
        }
        for heading in ["Coupling interface", "assumptions and validity", "Not modelled", "Topology"] {
            assert!(html.contains(heading), "{label}: {heading}");
        }
        let model = if nonlinear { "nonlinear model" } else { "linear model" };
        assert!(html.contains(model), "{label}: {model}");
        if nonlinear {
            // No load_height in either file: equal wheel loads, said as such.
            assert!(html.contains("equal vertical wheel loads Q = W/2 (no load_height is given"), "{label}");
            assert!(html.contains("weight transfer and wheel lift (no load_height given"), "{label}");
        }
    }
}

/// The columns of a text table of `railfmu inspect` (header `#  name  type
/// unit  start  description`): the cells of the row of `name`, cut at the
/// header's column starts, trimmed.
fn text_row(text: &str, header_start: &str, name: &str) -> Vec<String> {
    let mut lines = text.lines();
    let header = lines.find(|l| l.starts_with(header_start)).unwrap_or_else(|| panic!("no header {header_start:?} in\n{text}"));
    let starts: Vec<usize> =
        header.match_indices(|c: char| c != ' ').filter(|(i, _)| *i == 0 || &header[i - 1..*i] == " ").map(|(i, _)| i).collect();
    let row = lines
        .take_while(|l| !l.is_empty())
        .find(|l| l.split_whitespace().nth(1) == Some(name))
        .unwrap_or_else(|| panic!("no row {name} after {header_start:?}"));
    starts
        .iter()
        .enumerate()
        .map(|(k, &a)| {
            let b = starts.get(k + 1).copied().unwrap_or(row.len()).min(row.len());
            row.get(a.min(row.len())..b).unwrap_or("").trim().to_string()
        })
        .collect()
}

/// `railfmu inspect` of a nonlinear FMU: the type column in the tables, the
/// flange flags Boolean without a unit, the variables check passes (it
/// compares the XML's element with the vehicle's type); `--json` has the
/// type per variable.
#[test]
fn inspect_shows_the_type_and_a_boolean_has_no_unit() {
    let s = Scratch::new("types");
    let dir = &s.0;
    let fmu = dir.join("nl.fmu");
    ok(&railfmu_in(dir, &["export", "wickens-three-axle", "--nonlinear", "-o", fmu.to_str().unwrap()]), "export");
    let text = ok(&railfmu_in(dir, &["inspect", fmu.to_str().unwrap()]), "inspect");
    assert!(text.contains("ok   variables: all 200 match the table of the embedded vehicle"), "{text}");
    // Outputs table: # name type unit start description.
    let out_header = "  #    name";
    let flag = text_row(&text, out_header, "wheelset[2].right.flange");
    assert_eq!(&flag[..5], ["158", "wheelset[2].right.flange", "Boolean", "", ""], "{flag:?}");
    assert!(flag[5].starts_with("true while the wheel is in flange contact"), "{flag:?}");
    let yq = text_row(&text, out_header, "wheelset[2].right.YQ");
    assert_eq!(&yq[2..5], ["Real", "1", ""], "{yq:?}");
    let fy = text_row(&text, out_header, "wheelset[1].left.Fy");
    assert_eq!(&fy[2..4], ["Real", "N"], "{fy:?}");
    // Inputs and parameters: Reals with their start values.
    let v = text_row(&text, "  #   name", "V");
    assert_eq!(&v[..5], ["1", "V", "Real", "m/s", "30"], "{v:?}");
    assert!(text.contains("read them with fmi2GetBoolean; fmi2GetReal refuses them"), "{text}");

    let j: serde_json::Value =
        serde_json::from_str(&ok(&railfmu_in(dir, &["inspect", fmu.to_str().unwrap(), "--json"]), "--json")).unwrap();
    let xml = String::from_utf8(entry(&fmu, "modelDescription.xml")).unwrap();
    let vars = xml_variables(&xml);
    for key in ["model_description", "datasheet"] {
        let rows = j[key]["variables"].as_array().unwrap();
        assert_eq!(rows.len(), vars.len(), "{key}");
        for (r, v) in rows.iter().zip(&vars) {
            assert_eq!(r["var_type"], v["type"].as_str(), "{key}: {}", v["name"]);
            if v["type"] == "Boolean" {
                assert_eq!((r["unit"].as_str(), r["variability"].as_str()), (Some(""), Some("discrete")), "{key}: {}", v["name"]);
            }
        }
        assert_eq!(rows.iter().filter(|r| r["var_type"] == "Boolean").count(), 6, "{key}");
    }
}

/// modelDescription.xml as inspect reads it: a Boolean's start is FMI's
/// xs:boolean (true, false, 1, 0) and becomes 1 or 0, a Boolean and an
/// Integer without a unit have none, a Real without one is "1"; a start that
/// is neither names the variable and what is allowed.
#[test]
fn inspect_reads_boolean_starts_and_units_by_type() {
    use railfmu::export::inspect::parse_model_description;
    let xml = |body: &str| {
        format!(
            "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"{{g}}\">\n\
             <CoSimulation modelIdentifier=\"railfmu\"/>\n<ModelVariables>\n{body}</ModelVariables>\n</fmiModelDescription>\n"
        )
    };
    let var = |name: &str, inner: &str| {
        format!(
            "<ScalarVariable name=\"{name}\" valueReference=\"0\" causality=\"input\" variability=\"discrete\">{inner}</ScalarVariable>\n"
        )
    };
    let body = [
        var("on", "<Boolean start=\"true\"/>"),
        var("off", "<Boolean start=\"false\"/>"),
        var("one", "<Boolean start=\" 1 \"/>"),
        var("zero", "<Boolean start=\"0\"/>"),
        var("flag", "<Boolean/>"),
        var("x", "<Real start=\"2.5\"/>"),
        var("f", "<Real unit=\"N\"/>"),
        var("n", "<Integer start=\"3\"/>"),
        var("s", "<String start=\"text\"/>"),
    ]
    .concat();
    let info = parse_model_description(&xml(&body)).unwrap();
    let got: Vec<(&str, &str, &str, Option<f64>)> =
        info.variables.iter().map(|v| (v.name.as_str(), v.var_type.as_str(), v.unit.as_str(), v.start)).collect();
    assert_eq!(
        got,
        [
            ("on", "Boolean", "", Some(1.0)),
            ("off", "Boolean", "", Some(0.0)),
            ("one", "Boolean", "", Some(1.0)),
            ("zero", "Boolean", "", Some(0.0)),
            ("flag", "Boolean", "", None),
            ("x", "Real", "1", Some(2.5)),
            ("f", "Real", "N", None),
            ("n", "Integer", "", Some(3.0)),
            ("s", "String", "", None),
        ]
    );
    // The rows show a Boolean start as FMI writes it.
    assert_eq!(info.variables[0].start_text(), "true");
    assert_eq!(info.variables[1].start_text(), "false");
    assert_eq!(info.variables[5].start_text(), "2.5");
    for (bad, why) in
        [("<Boolean start=\"yes\"/>", "is not a Boolean (true, false, 1 or 0)"), ("<Real start=\"true\"/>", "is not a number")]
    {
        let e = parse_model_description(&xml(&var("bad", bad))).unwrap_err().to_string();
        assert!(e.contains("variable bad") && e.contains(why), "{bad}: {e}");
    }
}

/// A vehicle with `load_height`: the documentation page and inspect say
/// that the wheel loads follow the roll equilibrium with that height, that
/// they shift between the wheels and that a lifting wheel ends the step with
/// fmi2Discard; Not modelled names body roll in the transfer, not the
/// transfer itself.
#[test]
fn a_vehicle_with_load_height_has_the_weight_transfer_sentence() {
    let s = Scratch::new("load-height");
    let dir = &s.0;
    let fmu = dir.join("h.fmu");
    ok(&railfmu_in(dir, &["export", "wickens-three-axle", "--load-height", "1.6", "-o", fmu.to_str().unwrap()]), "export");
    let html = String::from_utf8(entry(&fmu, "documentation/index.html")).unwrap();
    let text = ok(&railfmu_in(dir, &["inspect", fmu.to_str().unwrap()]), "inspect");
    for (what, doc) in [("page", html.as_str()), ("inspect", text.as_str())] {
        for part in [
            "vertical wheel loads from the wheelset's quasi-static roll equilibrium with the carried centre of mass at \
             load_height = 1.6 m above the rail top",
            "(weight transfer) under cant deficiency or excess",
            "a wheel whose load falls to zero lifts, and the step ends with fmi2Discard",
            "body roll in the weight transfer (the carried mass is taken as rigid in roll, its centre of mass at load_height = 1.6 m)",
        ] {
            assert!(doc.contains(part), "{what}: no {part:?}");
        }
        for absent in ["Q = W/2 (no load_height", "weight transfer and wheel lift (no load_height"] {
            assert!(!doc.contains(absent), "{what}: {absent:?}");
        }
    }
    // The vehicle file of the FMU carries the height, as the sheet states it.
    let toml = String::from_utf8(entry(&fmu, "resources/vehicle.toml")).unwrap();
    let d = railfmu::vehicle::Description::from_toml(&toml, "h").unwrap();
    assert_eq!(d.contact.unwrap().load_height, Some(1.6));
}

/// With wheel and rail profiles the sheet says that each wheel's load is
/// shared between two contact points (the module docs of
/// `dynamics::nonlinear`), and Not modelled lists what those docs list for
/// profiles (more than two points, the contact's elasticity) instead of
/// two-point contact; the coned geometry still has no two-point contact.
#[test]
fn profile_tables_are_documented_with_two_point_contact() {
    let s = Scratch::new("two-point");
    let dir = &s.0;
    let prof = profile_dir();
    let (wheel, rail) = (prof.join("MBench_S1002_coars.prw"), prof.join("MBench_UIC60_coars.prr"));
    let fmu = dir.join("p.fmu");
    let coned = dir.join("c.fmu");
    ok(
        &railfmu_in(
            dir,
            &[
                "export",
                "wickens-three-axle",
                "--wheel",
                wheel.to_str().unwrap(),
                "--rail",
                rail.to_str().unwrap(),
                "-o",
                fmu.to_str().unwrap(),
            ],
        ),
        "export with profiles",
    );
    ok(&railfmu_in(dir, &["export", "wickens-three-axle", "--nonlinear", "-o", coned.to_str().unwrap()]), "export coned");
    let page = String::from_utf8(entry(&fmu, "documentation/index.html")).unwrap();
    for part in [
        "Two-point contact: each wheel has a tread and a flange-side contact point, and its load is shared between them by \
         their Hertzian compliance",
        "A wheel is in flange contact when a loaded point&#39;s contact angle exceeds 45°",
        "more than two contact points per wheel",
        "the elasticity of the contact beyond sharing the load",
        "large yaw angles",
    ] {
        assert!(page.contains(part) || page.contains(&part.replace("&#39;", "'")), "profiles: no {part:?}");
    }
    assert!(!page.contains("two-point contact (the linearised geometry"), "profiles");
    let page = String::from_utf8(entry(&coned, "documentation/index.html")).unwrap();
    assert!(page.contains("two-point contact (the linearised geometry has one contact point per wheel; the flange is a spring)"));
    assert!(!page.contains("Two-point contact: each wheel"), "coned");
}

#[test]
fn no_absolute_paths_in_exported_fmus() {
    let s = Scratch::new("paths");
    let dir = &s.0;
    let prof = profile_dir();
    let text = std::fs::read_to_string(crate_dir().join("examples/vehicles/three-axle-nonlinear.toml")).unwrap();
    // Profiles by absolute path and, in a second file, by a relative one.
    let abs = text.replace(
        "[contact]\nmodel = \"nonlinear\"",
        &format!(
            "[contact]\nmodel = \"nonlinear\"\nwheel = \"{}\"\nrail = \"{}\"",
            prof.join("MBench_S1002_coars.prw").display(),
            prof.join("MBench_UIC60_coars.prr").display()
        ),
    );
    std::fs::write(dir.join("abs.toml"), abs).unwrap();
    std::fs::create_dir_all(dir.join("sub/profiles")).unwrap();
    std::fs::copy(prof.join("MBench_S1002_coars.prw"), dir.join("sub/profiles/S1002.prw")).unwrap();
    std::fs::copy(prof.join("MBench_UIC60_coars.prr"), dir.join("sub/profiles/UIC60.prr")).unwrap();
    let rel = text.replace(
        "[contact]\nmodel = \"nonlinear\"",
        "[contact]\nmodel = \"nonlinear\"\nwheel = \"profiles/S1002.prw\"\nrail = \"profiles/UIC60.prr\"",
    );
    std::fs::write(dir.join("sub/rel.toml"), rel).unwrap();
    let nl = crate_dir().join("examples/vehicles/three-axle-nonlinear.toml");
    let abs_toml = dir.join("abs.toml");
    // A track naming its measured alignment file by an absolute path.
    std::fs::write(dir.join("y0.csv"), "0 0\n10 0.001\n20 0\n").unwrap();
    let track = dir.join("track.toml");
    std::fs::write(&track, format!("[irregularity]\nfile = \"{}\"\n", dir.join("y0.csv").display())).unwrap();
    let cases: Vec<(&str, Vec<&str>)> = vec![
        ("coach", vec!["manchester-coach"]),
        ("set", vec!["wickens-bogie-vehicle", "--set", "lambda=0.2"]),
        ("reverse", vec!["wickens-steered-bogie", "--reverse"]),
        ("nonlinear", vec![nl.to_str().unwrap()]),
        ("abs", vec![abs_toml.to_str().unwrap()]),
        ("rel", vec!["sub/rel.toml"]),
        ("track", vec!["manchester-coach", "--track", track.to_str().unwrap()]),
    ];
    let home = std::env::var("HOME").ok().filter(|h| h.len() > 1);
    let forbidden: Vec<String> = [
        Some(crate_dir().canonicalize().unwrap().display().to_string()),
        Some(dir.display().to_string()),
        Some(std::env::temp_dir().display().to_string()),
        Some(prof.display().to_string()),
        home,
    ]
    .into_iter()
    .flatten()
    .collect();
    for (label, args) in cases {
        let fmu = dir.join(format!("{label}.fmu"));
        let mut a = vec!["export"];
        a.extend(args);
        a.extend(["-o", fmu.to_str().unwrap()]);
        ok(&railfmu_in(dir, &a), label);
        for (name, data) in entries(&fmu) {
            if name.starts_with("binaries/") {
                continue;
            }
            let text = String::from_utf8_lossy(&data);
            for f in &forbidden {
                assert!(!text.contains(f.as_str()), "{label}: {name} holds {f}");
            }
            // Profiles and alignment files are the user's data; the files railfmu writes must
            // hold no `/`-rooted path at all.
            if !name.starts_with("resources/profiles/") && !name.starts_with("resources/track/") {
                let found = railfmu::export::absolute_paths(&text);
                assert!(found.is_empty(), "{label}: {name} holds {found:?}");
            }
        }
        let out = ok(&railfmu_in(dir, &["inspect", fmu.to_str().unwrap()]), label);
        assert!(out.contains("ok   paths: no absolute path in any text file"), "{label}: {out}");
    }
}

#[test]
fn the_path_finder_finds_paths_and_not_units() {
    use railfmu::export::absolute_paths;
    assert_eq!(absolute_paths("wheel = \"/home/me/S1002.prw\""), vec!["/home/me/S1002.prw"]);
    assert_eq!(absolute_paths("at file:///tmp/x%20y/resources"), vec!["///tmp/x%20y/resources"]);
    assert_eq!(absolute_paths("(/tmp)"), vec!["/tmp"]);
    assert_eq!(absolute_paths("/opt/a/b c"), vec!["/opt/a/b"]);
    for clean in ["N.m/rad", "1/m", "m/s2", "(tan δ − μ)/(1 + μ tan δ)", "±f23·δ0/r0", "and/or", "</td>", "a / b", "kg.m2/s"] {
        assert!(absolute_paths(clean).is_empty(), "{clean}: {:?}", absolute_paths(clean));
    }
}

#[test]
fn inspect_json_has_the_summary_and_the_checks() {
    let s = Scratch::new("json");
    let dir = &s.0;
    let fmu = dir.join("a.fmu");
    ok(&railfmu_in(dir, &["export", "wickens-wheelset", "-o", fmu.to_str().unwrap()]), "export");
    let out = ok(&railfmu_in(dir, &["inspect", fmu.to_str().unwrap(), "--json"]), "inspect --json");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    let xml = String::from_utf8(entry(&fmu, "modelDescription.xml")).unwrap();
    let vars = xml_variables(&xml);
    assert_eq!(j["model_description"]["guid"], guid_of(&fmu));
    assert_eq!(j["model_description"]["fmi_version"], "2.0");
    assert_eq!(j["model_description"]["model_name"], "wickens-wheelset");
    let count = |c: &str| vars.iter().filter(|v| v["causality"] == c).count();
    assert_eq!(j["model_description"]["counts"]["inputs"], count("input"));
    assert_eq!(j["model_description"]["counts"]["outputs"], count("output"));
    assert_eq!(j["model_description"]["counts"]["parameters"], count("parameter"));
    assert_eq!(j["model_description"]["counts"]["total"], vars.len());
    let checks = j["checks"].as_array().unwrap();
    for name in ["zip", "modelDescription", "vehicle", "guid", "binary", "variables", "builds", "paths"] {
        assert!(checks.iter().any(|c| c["name"] == name && c["status"] == "ok"), "check {name}: {checks:?}");
    }
    assert_eq!(j["datasheet"]["wheelsets"].as_array().unwrap().len(), 1);
}
