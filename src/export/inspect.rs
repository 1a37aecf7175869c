//! Reading an FMU back: what it is, whether it is sound, and its vehicle file.
//!
//! [`inspect`] opens an FMU file and checks, each as one [`Check`]: the zip
//! opens; `modelDescription.xml` parses; `resources/vehicle.toml` is a valid
//! vehicle whose GUID, recomputed with this railfmu, is the one of the XML;
//! the binary `binaries/linux64/<modelIdentifier>.so` exists and exports
//! every FMI 2.0 co-simulation function; every variable of the XML is the one
//! the embedded vehicle gives (name, type — the element inside the
//! ScalarVariable, `Real` or `Boolean` —, value reference, causality,
//! variability, unit, start and description; a Boolean has no unit and its
//! start, FMI's `true`/`false`, is read as 1/0); the profile files the vehicle names are
//! present, and so is the measured alignment file of an embedded `[track]`;
//! the vehicle (and its track) builds from the FMU's resources; and no text
//! file holds an absolute path. [`write_vehicle`] writes the embedded vehicle
//! file (and its profiles and alignment file) back so that exporting it gives
//! the same GUID.
//!
//! ```no_run
//! use railfmu::export::inspect;
//! let report = inspect::inspect(std::path::Path::new("coach.fmu"));
//! for c in report.checks.iter().filter(|c| c.status == inspect::Status::Failed) {
//!     eprintln!("{}: {}", c.name, c.message);
//! }
//! ```

use super::datasheet::{Counts, Datasheet, VariableRow, interface_text};
use super::{MODEL_IDENTIFIER, TRACK_FOLDER, absolute_paths, variable_table};
use crate::simulation::Simulation;
use crate::vehicle::{Description, RESOURCE_FILE, VehicleError};
use quick_xml::events::Event;
use serde::Serialize;
use std::io::Read;
use std::path::{Component, Path, PathBuf};

/// The functions an FMI 2.0 co-simulation binary must export (the common
/// ones, then those of co-simulation; FMI 2.0.x §2.1 and §4.2).
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Outcome of one check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Passed.
    Ok,
    /// Could not be decided here, or not an error for a host (e.g. an FMU
    /// of another railfmu version); does not fail the inspection.
    Warning,
    /// Failed: the FMU is broken or inconsistent.
    Failed,
}

/// One check and what it found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// Short name: `zip`, `modelDescription`, `vehicle`, `guid`, `binary`, …
    pub name: String,
    /// Outcome.
    pub status: Status,
    /// What was found; for a failure, what is wrong.
    pub message: String,
}

/// What modelDescription.xml says.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelDescriptionInfo {
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`.
    pub guid: String,
    /// `generationTool`, e.g. `railfmu 0.1.0`.
    pub generation_tool: String,
    /// `CoSimulation/@modelIdentifier`, if there is a CoSimulation element.
    pub model_identifier: Option<String>,
    /// Variables by causality.
    pub counts: Counts,
    /// The ScalarVariables in order.
    pub variables: Vec<VariableRow>,
}

/// The result of [`inspect`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Inspection {
    /// The FMU file.
    pub file: String,
    /// The files in the archive.
    pub files: Vec<String>,
    /// What modelDescription.xml says, if it parsed.
    pub model_description: Option<ModelDescriptionInfo>,
    /// The embedded vehicle's sheet, computed by this railfmu, if the
    /// vehicle file is valid.
    pub datasheet: Option<Datasheet>,
    /// Every check in the order run.
    pub checks: Vec<Check>,
}

impl Inspection {
    /// Checks that the file `path`, which the vehicle's `field` names, is a
    /// relative path inside resources/ and present there; records the check
    /// `name` and returns whether it passed.
    fn resource_present(&mut self, name: &str, field: &str, path: &str) -> bool {
        let inside = format!("resources/{path}");
        let (status, message) = if !safe_relative(path) {
            (Status::Failed, format!("{field} = \"{path}\" is not a relative path inside resources/"))
        } else if self.files.iter().any(|f| f == &inside) {
            (Status::Ok, format!("{field}: {inside} present"))
        } else {
            (Status::Failed, format!("{field} names {inside}, which is not in the FMU"))
        };
        self.checks.push(Check { name: name.into(), status, message });
        status == Status::Ok
    }

    /// Number of failed checks.
    pub fn failures(&self) -> usize {
        self.checks.iter().filter(|c| c.status == Status::Failed).count()
    }

    /// The report for a terminal: summary, interface, details of the
    /// vehicle, then one line per check.
    pub fn text(&self) -> String {
        let mut s = format!("FMU          {}\n", self.file);
        match (&self.model_description, &self.datasheet) {
            (Some(md), sheet) => {
                s.push_str(&format!("model        {}\n", md.model_name));
                if let Some(d) = sheet.as_ref().filter(|d| !d.description.is_empty()) {
                    s.push_str(&format!("             {}\n", d.description));
                }
                s.push_str(&format!("GUID         {}\n", md.guid));
                s.push_str(&format!("generated by {} (this is railfmu {})\n", md.generation_tool, env!("CARGO_PKG_VERSION")));
                s.push_str(&format!(
                    "FMI          {} co-simulation, model identifier {}\n",
                    md.fmi_version,
                    md.model_identifier.as_deref().unwrap_or("(none)")
                ));
                if let Some(d) = sheet {
                    s.push_str(&format!("equations    {} model, running {}\n", d.model, d.direction));
                    if let Some(t) = &d.track {
                        s.push_str(&format!("track        {}\n", t.summary()));
                    }
                }
                let c = md.counts;
                s.push_str(&format!(
                    "variables    {} ({} parameters, {} inputs, {} outputs)\n\n",
                    c.total, c.parameters, c.inputs, c.outputs
                ));
                s.push_str(&interface_text(&md.variables));
            }
            (None, Some(d)) => {
                s.push_str("(modelDescription.xml unreadable: summary from resources/vehicle.toml)\n");
                s.push_str(&d.summary_text());
                s.push('\n');
                s.push_str(&interface_text(&d.variables));
            }
            (None, None) => s.push('\n'),
        }
        if let Some(d) = &self.datasheet {
            s.push_str(&d.details_text());
        }
        s.push_str("\nChecks\n");
        for c in &self.checks {
            let tag = match c.status {
                Status::Ok => "ok  ",
                Status::Warning => "WARN",
                Status::Failed => "FAIL",
            };
            s.push_str(&format!("  {tag} {}: {}\n", c.name, c.message));
        }
        let failed = self.failures();
        s.push_str(&if failed == 0 {
            format!("{} checks, none failed\n", self.checks.len())
        } else {
            format!("{} checks, {failed} failed\n", self.checks.len())
        });
        s
    }
}

/// Why [`write_vehicle`] could not write the vehicle file back.
#[derive(Debug, thiserror::Error)]
pub enum InspectError {
    /// The FMU could not be opened as a zip archive.
    #[error("cannot open {path} as an FMU (zip archive): {message}")]
    Open {
        /// The FMU path.
        path: PathBuf,
        /// What failed.
        message: String,
    },
    /// A file the vehicle needs is not in the FMU.
    #[error("{fmu}: {message}")]
    Content {
        /// The FMU path.
        fmu: PathBuf,
        /// What is missing or wrong.
        message: String,
    },
    /// The embedded vehicle file is invalid.
    #[error("resources/{RESOURCE_FILE}: {0}")]
    Vehicle(#[from] VehicleError),
    /// Writing an output file failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

type Archive = zip::ZipArchive<std::fs::File>;

fn open(path: &Path) -> Result<Archive, String> {
    let f = std::fs::File::open(path).map_err(|e| e.to_string())?;
    zip::ZipArchive::new(f).map_err(|e| e.to_string())
}

/// The bytes of `name` in the archive, or None when it is not there or unreadable.
fn entry(zip: &mut Archive, name: &str) -> Option<Vec<u8>> {
    let mut f = zip.by_name(name).ok()?;
    let mut data = Vec::new();
    f.read_to_end(&mut data).ok()?;
    Some(data)
}

/// A profile path of the vehicle file as it may appear inside `resources/`:
/// relative, without `..`.
fn safe_relative(p: &str) -> bool {
    let path = Path::new(p);
    !p.is_empty() && path.components().all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
}

/// The profile files `desc` names: (field, path).
fn profiles(desc: &Description) -> Vec<(&'static str, String)> {
    let mut v = Vec::new();
    if let Some(c) = &desc.contact {
        if let Some(w) = &c.wheel {
            v.push(("contact.wheel", w.clone()));
        }
        if let Some(r) = &c.rail {
            v.push(("contact.rail", r.clone()));
        }
    }
    v
}

/// Reads modelDescription.xml.
pub fn parse_model_description(xml: &str) -> Result<ModelDescriptionInfo, String> {
    let mut r = quick_xml::Reader::from_str(xml);
    let mut info = ModelDescriptionInfo {
        fmi_version: String::new(),
        model_name: String::new(),
        guid: String::new(),
        generation_tool: String::new(),
        model_identifier: None,
        counts: Counts::default(),
        variables: Vec::new(),
    };
    let mut depth = 0usize;
    let mut seen_root = false;
    let mut in_variable = false;
    loop {
        let pos = r.buffer_position();
        let ev = r.read_event().map_err(|e| format!("XML error near byte {pos}: {e}"))?;
        let (e, empty) = match ev {
            Event::Eof => break,
            Event::End(_) => {
                depth = depth.saturating_sub(1);
                continue;
            }
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            _ => continue,
        };
        let name = e.name().as_ref().to_string();
        let attr = |k: &str| -> Result<Option<String>, String> {
            match e.try_get_attribute(k) {
                Ok(Some(a)) => a
                    .normalized_value(quick_xml::XmlVersion::Explicit1_0)
                    .map(|v| Some(v.to_string()))
                    .map_err(|err| format!("<{name} {k}>: {err}")),
                Ok(None) => Ok(None),
                Err(err) => Err(format!("<{name}>: {err}")),
            }
        };
        let need = |k: &str| -> Result<String, String> { attr(k)?.ok_or_else(|| format!("<{name}> has no attribute {k}")) };
        if depth == 0 {
            if name != "fmiModelDescription" || seen_root {
                return Err(format!("the root element is <{name}>, expected one <fmiModelDescription>"));
            }
            seen_root = true;
            info.fmi_version = need("fmiVersion")?;
            info.model_name = need("modelName")?;
            info.guid = need("guid")?;
            info.generation_tool = attr("generationTool")?.unwrap_or_default();
        }
        match name.as_str() {
            "CoSimulation" => info.model_identifier = Some(need("modelIdentifier")?),
            "ScalarVariable" => {
                let vr = need("valueReference")?;
                info.variables.push(VariableRow {
                    index: info.variables.len() + 1,
                    name: need("name")?,
                    // The type and unit come from the element inside (none: both stay empty).
                    var_type: String::new(),
                    value_reference: vr
                        .parse()
                        .map_err(|_| format!("<ScalarVariable valueReference=\"{vr}\">: not an unsigned integer"))?,
                    causality: attr("causality")?.unwrap_or_else(|| "local".into()),
                    variability: attr("variability")?.unwrap_or_else(|| "continuous".into()),
                    unit: String::new(),
                    start: None,
                    description: attr("description")?.unwrap_or_default(),
                });
                in_variable = !empty;
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" if in_variable => {
                let v = info.variables.last_mut().expect("inside a ScalarVariable");
                v.var_type = name.clone();
                // A Real without a unit is dimensionless ("1"); the other
                // types carry no unit in FMI 2.0.
                v.unit = match attr("unit")? {
                    Some(u) => u,
                    None if name == "Real" => "1".into(),
                    None => String::new(),
                };
                if let Some(st) = attr("start")? {
                    v.start = parse_start(&name, &st).map_err(|why| format!("variable {}: start=\"{st}\" {why}", v.name))?;
                }
            }
            _ => {}
        }
        if !empty {
            depth += 1;
        }
    }
    if !seen_root {
        return Err("no <fmiModelDescription> element (empty file?)".into());
    }
    if depth != 0 {
        return Err("the file ends before </fmiModelDescription> (truncated?)".into());
    }
    info.counts = Counts::of(&info.variables);
    Ok(info)
}

/// The start value of a variable of type `element` as a number: a Real,
/// Integer or Enumeration start as written; a Boolean's (xs:boolean:
/// `true`, `false`, `1` or `0`) as 1 or 0, as the variable table holds it.
/// A String start has no number: None.
fn parse_start(element: &str, start: &str) -> Result<Option<f64>, String> {
    let st = start.trim();
    match element {
        "Boolean" => match st {
            "true" | "1" => Ok(Some(1.0)),
            "false" | "0" => Ok(Some(0.0)),
            _ => Err("is not a Boolean (true, false, 1 or 0)".into()),
        },
        "String" => Ok(None),
        _ => st.parse().map(Some).map_err(|_| format!("is not a number (the start of {element})")),
    }
}

/// A folder under the system temporary directory, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> std::io::Result<TempDir> {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static N: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.subsec_nanos()).unwrap_or(0);
        let p = std::env::temp_dir().join(format!("railfmu-inspect-{}-{}-{nanos}", std::process::id(), N.fetch_add(1, Ordering::Relaxed)));
        std::fs::create_dir_all(&p)?;
        Ok(TempDir(p))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Loads the binary and looks up the FMI functions. Ok: a message on what
/// was found; Err: what is wrong.
fn check_binary(data: &[u8], file_name: &str) -> Result<String, String> {
    let dir = TempDir::new().map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    let path = dir.0.join(file_name);
    std::fs::write(&path, data).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    // SAFETY: loading runs the library's initialisers; an FMU binary is
    // meant to be loaded into its host, which is what this check does.
    let lib = unsafe { libloading::Library::new(&path) }.map_err(|e| format!("cannot be loaded: {e}"))?;
    let missing: Vec<&str> = FMI2_CS_FUNCTIONS
        .iter()
        .copied()
        // SAFETY: only the address is looked up; nothing is called here.
        .filter(|f| unsafe { lib.get::<unsafe extern "C" fn()>(f.as_bytes()) }.is_err())
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "exports {} of the {} FMI 2.0 co-simulation functions; missing: {}",
            FMI2_CS_FUNCTIONS.len() - missing.len(),
            FMI2_CS_FUNCTIONS.len(),
            missing.join(", ")
        ));
    }
    type Text = unsafe extern "C" fn() -> *const std::ffi::c_char;
    let call = |f: &str| -> String {
        // SAFETY: both functions take no argument and return a static C
        // string (FMI 2.0 §2.1.4).
        unsafe {
            match lib.get::<Text>(f.as_bytes()) {
                Ok(sym) => {
                    let p = sym();
                    if p.is_null() { String::new() } else { std::ffi::CStr::from_ptr(p).to_string_lossy().into_owned() }
                }
                Err(_) => String::new(),
            }
        }
    };
    let (version, platform) = (call("fmi2GetVersion"), call("fmi2GetTypesPlatform"));
    if version != "2.0" || platform != "default" {
        return Err(format!(
            "fmi2GetVersion gives \"{version}\" (expected \"2.0\"), fmi2GetTypesPlatform \"{platform}\" (expected \"default\")"
        ));
    }
    Ok(format!(
        "exports all {} FMI 2.0 co-simulation functions; fmi2GetVersion \"2.0\", fmi2GetTypesPlatform \"default\"",
        FMI2_CS_FUNCTIONS.len()
    ))
}

/// The fields in which two rows of the same index differ, as text.
fn differences(xml: &VariableRow, ours: &VariableRow) -> Vec<String> {
    let mut d = Vec::new();
    let mut cmp = |field: &str, a: String, b: String| {
        if a != b {
            d.push(format!("{field} \"{a}\" (vehicle gives \"{b}\")"));
        }
    };
    cmp("name", xml.name.clone(), ours.name.clone());
    cmp("type", xml.var_type.clone(), ours.var_type.clone());
    cmp("valueReference", xml.value_reference.to_string(), ours.value_reference.to_string());
    cmp("causality", xml.causality.clone(), ours.causality.clone());
    cmp("variability", xml.variability.clone(), ours.variability.clone());
    cmp("unit", xml.unit.clone(), ours.unit.clone());
    let start = |s: Option<f64>| s.map(|v| format!("{v:?}")).unwrap_or_else(|| "none".into());
    cmp("start", start(xml.start), start(ours.start));
    cmp("description", xml.description.clone(), ours.description.clone());
    d
}

/// Most variable mismatches reported one per line; the rest are counted.
const MAX_VARIABLE_LINES: usize = 12;

/// Inspects the FMU at `path`; never fails, every problem is a [`Check`].
pub fn inspect(path: &Path) -> Inspection {
    let mut out =
        Inspection { file: path.display().to_string(), files: Vec::new(), model_description: None, datasheet: None, checks: Vec::new() };
    let check = |out: &mut Inspection, name: &str, status: Status, message: String| {
        out.checks.push(Check { name: name.into(), status, message });
    };
    let mut zip = match open(path) {
        Ok(z) => z,
        Err(e) => {
            check(&mut out, "zip", Status::Failed, format!("{} does not open as a zip archive: {e}", path.display()));
            return out;
        }
    };
    out.files = zip.file_names().filter_map(|n| n.ok().map(|n| n.into_owned())).collect();
    out.files.sort();
    let n = out.files.len();
    check(&mut out, "zip", Status::Ok, format!("{n} files"));

    // modelDescription.xml
    let md = match entry(&mut zip, "modelDescription.xml") {
        None => {
            check(&mut out, "modelDescription", Status::Failed, "modelDescription.xml is missing".into());
            None
        }
        Some(bytes) => match String::from_utf8(bytes) {
            Err(_) => {
                check(&mut out, "modelDescription", Status::Failed, "modelDescription.xml is not UTF-8".into());
                None
            }
            Ok(text) => match parse_model_description(&text) {
                Err(e) => {
                    check(&mut out, "modelDescription", Status::Failed, format!("modelDescription.xml does not parse: {e}"));
                    None
                }
                Ok(info) => {
                    let mut problems = Vec::new();
                    if info.fmi_version != "2.0" {
                        problems.push(format!("fmiVersion is \"{}\", expected \"2.0\"", info.fmi_version));
                    }
                    if info.model_identifier.is_none() {
                        problems.push("no <CoSimulation> element (not a co-simulation FMU)".to_string());
                    }
                    if problems.is_empty() {
                        check(
                            &mut out,
                            "modelDescription",
                            Status::Ok,
                            format!("FMI {}, {} variables", info.fmi_version, info.variables.len()),
                        );
                    } else {
                        check(&mut out, "modelDescription", Status::Failed, format!("modelDescription.xml: {}", problems.join("; ")));
                    }
                    Some(info)
                }
            },
        },
    };
    let ours = format!("railfmu {}", env!("CARGO_PKG_VERSION"));
    let same_version = md.as_ref().is_none_or(|m| m.generation_tool == ours);
    if let Some(m) = md.as_ref().filter(|_| !same_version) {
        check(
            &mut out,
            "version",
            Status::Warning,
            format!(
                "built by \"{}\", this is {ours}: the GUID hashes the railfmu version and the variable table may differ between \
                 versions, so those two checks are only warnings here; the FMU's own binary checks its GUID when instantiated",
                m.generation_tool
            ),
        );
    }

    // The vehicle file.
    let resource = format!("resources/{RESOURCE_FILE}");
    let desc = match entry(&mut zip, &resource).map(String::from_utf8) {
        None => {
            check(&mut out, "vehicle", Status::Failed, format!("{resource} is missing"));
            None
        }
        Some(Err(_)) => {
            check(&mut out, "vehicle", Status::Failed, format!("{resource} is not UTF-8 text"));
            None
        }
        Some(Ok(text)) => match Description::from_toml(&text, &resource) {
            Err(e) => {
                check(&mut out, "vehicle", Status::Failed, format!("{resource} is not a valid vehicle: {e}"));
                None
            }
            Ok(d) => {
                check(&mut out, "vehicle", Status::Ok, format!("{resource}: vehicle '{}'", d.name));
                Some(d)
            }
        },
    };
    let vars = desc.as_ref().and_then(|d| variable_table(d).ok());
    if let (Some(d), Some(v)) = (&desc, &vars) {
        out.datasheet = Datasheet::new(d, v, &md.as_ref().map(|m| m.guid.clone()).unwrap_or_else(|| d.guid())).ok();
    }

    // GUID.
    if let (Some(m), Some(d)) = (&md, &desc) {
        let recomputed = d.guid();
        if m.guid == recomputed {
            check(&mut out, "guid", Status::Ok, format!("{} is the hash of {resource} and {ours}", m.guid));
        } else if same_version {
            check(
                &mut out,
                "guid",
                Status::Failed,
                format!(
                    "modelDescription.xml has GUID {} but {resource} hashes to {recomputed}: the two come from different exports or \
                     one was edited (fmi2Instantiate will refuse this FMU)",
                    m.guid
                ),
            );
        } else {
            check(
                &mut out,
                "guid",
                Status::Warning,
                format!("{} cannot be recomputed by {ours} (it gives {recomputed}); re-export with {ours} to compare", m.guid),
            );
        }
    }

    out.model_description = md.clone();

    // Binary.
    let id = md.as_ref().and_then(|m| m.model_identifier.clone()).unwrap_or_else(|| MODEL_IDENTIFIER.to_string());
    let bin = format!("binaries/linux64/{id}.so");
    match entry(&mut zip, &bin) {
        None => check(&mut out, "binary", Status::Failed, format!("{bin} is missing (a host opens only that file)")),
        Some(data) => match check_binary(&data, &format!("{id}.so")) {
            Ok(m) => check(&mut out, "binary", Status::Ok, format!("{bin} {m}")),
            Err(e) => check(&mut out, "binary", Status::Failed, format!("{bin} {e}")),
        },
    }

    // Variables.
    if let (Some(m), Some(v)) = (&md, &vars) {
        let status = if same_version { Status::Failed } else { Status::Warning };
        let expected: Vec<VariableRow> = v.iter().enumerate().map(|(i, x)| VariableRow::of(i + 1, x)).collect();
        let mut lines = Vec::new();
        if m.variables.len() != expected.len() {
            lines.push(format!("modelDescription.xml has {} variables, the embedded vehicle gives {}", m.variables.len(), expected.len()));
        }
        let mut differing = 0;
        for (a, b) in m.variables.iter().zip(&expected) {
            let d = differences(a, b);
            if !d.is_empty() {
                differing += 1;
                if differing <= MAX_VARIABLE_LINES {
                    lines.push(format!("variable #{} ({}): {}", a.index, a.name, d.join(", ")));
                }
            }
        }
        if differing > MAX_VARIABLE_LINES {
            lines.push(format!("… and {} more variables differ", differing - MAX_VARIABLE_LINES));
        }
        if lines.is_empty() {
            check(&mut out, "variables", Status::Ok, format!("all {} match the table of the embedded vehicle", expected.len()));
        }
        for l in lines {
            check(&mut out, "variables", status, l);
        }
    }

    // Profiles, and the vehicle built from the FMU's own resources.
    if let Some(d) = &desc {
        let mut all_present = true;
        for (field, p) in profiles(d) {
            all_present &= out.resource_present("profiles", field, &p);
        }
        if let Some(f) = d.track.as_ref().and_then(|t| t.alignment_file()) {
            all_present &= out.resource_present("track", "track.irregularity.file", &f.to_string_lossy());
        }
        if all_present {
            match build_from_resources(&mut zip, &out.files, d) {
                Ok(()) => {
                    let what = if d.track.is_some() { "the vehicle and its track build" } else { "the vehicle builds" };
                    check(&mut out, "builds", Status::Ok, format!("{what} from the FMU's resources"))
                }
                Err(e) => check(&mut out, "builds", Status::Failed, format!("the vehicle does not build from the FMU's resources: {e}")),
            }
        }
    }

    // Documentation.
    if out.files.iter().any(|f| f == "documentation/index.html") {
        check(&mut out, "documentation", Status::Ok, "documentation/index.html present".into());
    } else {
        check(&mut out, "documentation", Status::Warning, "documentation/index.html is missing".into());
    }

    // No absolute paths in the text files.
    let names = out.files.clone();
    let mut clean = true;
    for name in names.iter().filter(|n| !n.starts_with("binaries/") && !n.ends_with('/')) {
        let Some(data) = entry(&mut zip, name) else {
            continue;
        };
        let text = String::from_utf8_lossy(&data);
        let found = absolute_paths(&text);
        if !found.is_empty() {
            clean = false;
            // Profiles and alignment files are the user's files, copied as they are.
            let users = name.starts_with("resources/profiles/") || name.starts_with(&format!("resources/{TRACK_FOLDER}/"));
            let status = if users { Status::Warning } else { Status::Failed };
            let shown: Vec<&str> = found.iter().take(3).map(String::as_str).collect();
            check(&mut out, "paths", status, format!("{name} holds absolute paths: {}", shown.join(", ")));
        }
    }
    if clean {
        check(&mut out, "paths", Status::Ok, "no absolute path in any text file".into());
    }
    out
}

/// Extracts `resources/` into a temporary folder and builds the simulation
/// from it, as `fmi2Instantiate` does.
fn build_from_resources(zip: &mut Archive, files: &[String], desc: &Description) -> Result<(), String> {
    let dir = TempDir::new().map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    for f in files.iter().filter(|f| f.starts_with("resources/") && !f.ends_with('/')) {
        let rel = &f["resources/".len()..];
        if !safe_relative(rel) {
            continue;
        }
        let data = entry(zip, f).ok_or_else(|| format!("{f} is unreadable"))?;
        let target = dir.0.join(rel);
        if let Some(p) = target.parent() {
            std::fs::create_dir_all(p).map_err(|e| e.to_string())?;
        }
        std::fs::write(&target, data).map_err(|e| e.to_string())?;
    }
    Simulation::new_in(desc.clone(), &dir.0).map(|_| ()).map_err(|e| e.to_string())
}

/// Writes the vehicle file embedded in the FMU at `fmu` to `out`, and each
/// profile file it names next to `out` under the name the exporter gives it
/// (`wheel-….prw`, `rail-….prr`), and the measured alignment file of its
/// `[track]` under its own file name, with the vehicle's paths pointing there.
/// Exporting `out` then gives the FMU's GUID again (with the same railfmu).
/// Returns the files written.
pub fn write_vehicle(fmu: &Path, out: &Path) -> Result<Vec<PathBuf>, InspectError> {
    let mut zip = open(fmu).map_err(|message| InspectError::Open { path: fmu.to_path_buf(), message })?;
    let content = |message: String| InspectError::Content { fmu: fmu.to_path_buf(), message };
    let resource = format!("resources/{RESOURCE_FILE}");
    let text = entry(&mut zip, &resource)
        .and_then(|b| String::from_utf8(b).ok())
        .ok_or_else(|| content(format!("{resource} is missing or not UTF-8 text")))?;
    let mut desc = Description::from_toml(&text, &resource)?;
    let dir = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let mut written = Vec::new();
    let mut profile_files = Vec::new();
    if let Some(c) = desc.contact.as_mut() {
        for (kind, slot) in [("wheel", &mut c.wheel), ("rail", &mut c.rail)] {
            let Some(p) = slot.clone() else { continue };
            if !safe_relative(&p) {
                return Err(content(format!("contact.{kind} = \"{p}\" is not a relative path inside resources/")));
            }
            let data = entry(&mut zip, &format!("resources/{p}"))
                .ok_or_else(|| content(format!("contact.{kind} names resources/{p}, which is not in the FMU")))?;
            let base = Path::new(&p).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "profile".into());
            let name = super::profile_name(kind, &base);
            *slot = Some(name.clone());
            profile_files.push((dir.join(&name), data));
        }
    }
    if let Some(file) = desc.track.as_mut().and_then(|t| t.irregularity.as_mut()).and_then(|i| i.file.as_mut()) {
        let p = file.to_string_lossy().into_owned();
        if !safe_relative(&p) {
            return Err(content(format!("track.irregularity.file = \"{p}\" is not a relative path inside resources/")));
        }
        let data = entry(&mut zip, &format!("resources/{p}"))
            .ok_or_else(|| content(format!("track.irregularity.file names resources/{p}, which is not in the FMU")))?;
        let name = file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "alignment.csv".into());
        if Some(name.as_str()) == out.file_name().and_then(|n| n.to_str()) || profile_files.iter().any(|(f, _)| f == &dir.join(&name)) {
            return Err(content(format!(
                "the alignment file {name} would overwrite {}; write the vehicle file under another name",
                dir.join(&name).display()
            )));
        }
        *file = PathBuf::from(&name);
        profile_files.push((dir.join(&name), data));
    }
    for (path, data) in profile_files {
        std::fs::write(&path, data).map_err(|source| InspectError::Write { path: path.clone(), source })?;
        written.push(path);
    }
    let toml = format!(
        "# Vehicle file of an FMU ({}), written by railfmu {} inspect --vehicle.\n\
         # `railfmu export {}` gives an FMU with the same GUID.\n{}",
        fmu.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(),
        env!("CARGO_PKG_VERSION"),
        out.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(),
        desc.to_toml()
    );
    std::fs::write(out, toml).map_err(|source| InspectError::Write { path: out.to_path_buf(), source })?;
    written.push(out.to_path_buf());
    Ok(written)
}
