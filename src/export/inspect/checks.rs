//! The checks of an FMU, one function each, in the order [`super::inspect`]
//! runs them. Each records its outcome in the [`Inspection`] and returns
//! what later checks need.

use super::archive::{Archive, ArchiveError};
use super::binary::{BinaryError, Platform, check_binary};
use super::limits::Limit;
use super::model_description::{ModelDescriptionInfo, parse_model_description};
use super::names::{check_resource_path, is_c_identifier};
use super::report::{Inspection, Status};
use crate::export::datasheet::{Datasheet, VariableRow};
use crate::export::write::ScratchDir;
use crate::export::{MODEL_IDENTIFIER, TRACK_FOLDER, absolute_paths};
use crate::simulation::{Simulation, Variable};
use crate::vehicle::{Description, RESOURCE_FILE};
use std::path::Path;

/// The entry name of the vehicle file.
pub(super) fn vehicle_entry() -> String {
    format!("resources/{RESOURCE_FILE}")
}

/// The generation tool of this railfmu, `railfmu 0.1.0`.
fn this_railfmu() -> String {
    format!("railfmu {}", env!("CARGO_PKG_VERSION"))
}

/// An archive error on reading `name`, for a check's message: a missing
/// entry as `NAME is missing`, anything else as the error says.
fn read_failure(name: &str, e: &ArchiveError) -> String {
    match e {
        ArchiveError::Missing(_) => format!("{name} is missing"),
        other => other.to_string(),
    }
}

/// `zip`: opens the archive (sizes, names, links, duplicates; see
/// [`Archive::open`]) and lists its files. None when it is refused.
pub fn check_archive(out: &mut Inspection, path: &Path) -> Option<Archive> {
    match Archive::open(path) {
        Ok(zip) => {
            out.files = zip.entries().iter().map(|e| e.name.clone()).collect();
            out.files.sort();
            out.record("zip", Status::Ok, format!("{} entries, every name a plain relative path", out.files.len()));
            Some(zip)
        }
        Err(e) => {
            out.record("zip", Status::Failed, format!("{} is refused: {e}", path.display()));
            None
        }
    }
}

/// What is wrong with a parsed modelDescription.xml for a co-simulation FMU.
fn model_description_problems(info: &ModelDescriptionInfo) -> Vec<String> {
    let mut problems = Vec::new();
    if info.fmi_version != "2.0" {
        problems.push(format!("fmiVersion is \"{}\", expected \"2.0\"", info.fmi_version));
    }
    match &info.model_identifier {
        None => problems.push("no <CoSimulation> element (not a co-simulation FMU)".to_string()),
        Some(id) if !is_c_identifier(id) => problems.push(format!(
            "modelIdentifier {id:?} is not a C identifier (FMI 2.0 requires letters, digits and '_', not starting with a digit: \
             it names the binary)"
        )),
        Some(_) => {}
    }
    problems
}

/// `modelDescription`: reads (within [`Limit::ModelDescriptionBytes`]) and
/// parses modelDescription.xml.
pub fn check_model_description(out: &mut Inspection, zip: &mut Archive) -> Option<ModelDescriptionInfo> {
    let name = "modelDescription.xml";
    let fail = |out: &mut Inspection, message: String| out.record("modelDescription", Status::Failed, message);
    let bytes = match zip.read(name, Limit::ModelDescriptionBytes) {
        Ok(b) => b,
        Err(e) => {
            fail(out, read_failure(name, &e));
            return None;
        }
    };
    let Ok(text) = String::from_utf8(bytes) else {
        fail(out, format!("{name} is not UTF-8"));
        return None;
    };
    let info = match parse_model_description(&text) {
        Ok(info) => info,
        Err(e) => {
            fail(out, format!("{name} does not parse: {e}"));
            return None;
        }
    };
    let problems = model_description_problems(&info);
    if problems.is_empty() {
        out.record("modelDescription", Status::Ok, format!("FMI {}, {} variables", info.fmi_version, info.variables.len()));
    } else {
        fail(out, format!("{name}: {}", problems.join("; ")));
    }
    Some(info)
}

/// `version`: a warning when another railfmu made the FMU. Returns whether
/// this one did (or, without a modelDescription, whether that is unknown).
pub fn check_version(out: &mut Inspection, md: Option<&ModelDescriptionInfo>) -> bool {
    let ours = this_railfmu();
    match md {
        Some(m) if m.generation_tool != ours => {
            out.record(
                "version",
                Status::Warning,
                format!(
                    "built by \"{}\", this is {ours}: the GUID hashes the railfmu version and the variable table may differ \
                     between versions, so those two checks are only warnings here; the FMU's own binary checks its GUID when \
                     instantiated",
                    m.generation_tool
                ),
            );
            false
        }
        _ => true,
    }
}

/// `vehicle`: reads (within [`Limit::VehicleFileBytes`]) and validates
/// `resources/vehicle.toml`.
pub fn check_vehicle(out: &mut Inspection, zip: &mut Archive) -> Option<Description> {
    let resource = vehicle_entry();
    let fail = |out: &mut Inspection, message: String| out.record("vehicle", Status::Failed, message);
    let bytes = match zip.read(&resource, Limit::VehicleFileBytes) {
        Ok(b) => b,
        Err(e) => {
            fail(out, read_failure(&resource, &e));
            return None;
        }
    };
    let Ok(text) = String::from_utf8(bytes) else {
        fail(out, format!("{resource} is not UTF-8 text"));
        return None;
    };
    match Description::from_toml(&text, &resource) {
        Ok(d) => {
            out.record("vehicle", Status::Ok, format!("{resource}: vehicle '{}'", d.name));
            Some(d)
        }
        Err(e) => {
            fail(out, format!("{resource} is not a valid vehicle: {e}"));
            None
        }
    }
}

/// The datasheet of the embedded vehicle, under the XML's GUID if there is one.
pub fn datasheet(desc: &Description, vars: &[Variable], md: Option<&ModelDescriptionInfo>) -> Option<Datasheet> {
    Datasheet::new(desc, vars, &md.map(|m| m.guid.clone()).unwrap_or_else(|| desc.guid())).ok()
}

/// `guid`: the XML's GUID is the hash of the embedded vehicle (a warning
/// only for an FMU of another railfmu).
pub fn check_guid(out: &mut Inspection, m: &ModelDescriptionInfo, d: &Description, same_version: bool) {
    let (resource, ours, recomputed) = (vehicle_entry(), this_railfmu(), d.guid());
    if m.guid == recomputed {
        out.record("guid", Status::Ok, format!("{} is the hash of {resource} and {ours}", m.guid));
    } else if same_version {
        out.record(
            "guid",
            Status::Failed,
            format!(
                "modelDescription.xml has GUID {} but {resource} hashes to {recomputed}: the two come from different exports or \
                 one was edited (fmi2Instantiate will refuse this FMU)",
                m.guid
            ),
        );
    } else {
        out.record(
            "guid",
            Status::Warning,
            format!("{} cannot be recomputed by {ours} (it gives {recomputed}); re-export with {ours} to compare", m.guid),
        );
    }
}

/// The model identifier the binaries are named by: the XML's, or railfmu's
/// own when there is no XML. None (and a failed `binary` check) when the
/// XML's is not a C identifier.
fn binary_identifier(out: &mut Inspection, md: Option<&ModelDescriptionInfo>) -> Option<String> {
    match md.and_then(|m| m.model_identifier.clone()) {
        Some(id) if !is_c_identifier(&id) => {
            out.record("binary", Status::Failed, format!("no binary checked: modelIdentifier {id:?} is not a C identifier"));
            None
        }
        Some(id) => Some(id),
        None => Some(MODEL_IDENTIFIER.to_string()),
    }
}

/// `binary`: every platform's binary of the FMU, read and never loaded
/// (see [`check_binary`]); linux64's must be there.
pub fn check_binaries(out: &mut Inspection, zip: &mut Archive, md: Option<&ModelDescriptionInfo>) {
    let Some(id) = binary_identifier(out, md) else { return };
    for platform in Platform::ALL {
        let name = platform.binary_name(&id);
        if !zip.has_file(&name) {
            if platform == Platform::Linux64 {
                out.record("binary", Status::Failed, format!("{name} is missing (a host opens only that file)"));
            }
            continue;
        }
        let (status, message) = match zip.read(&name, Limit::EntryBytes) {
            Err(e) => (Status::Failed, e.to_string()),
            Ok(data) => match check_binary(&data, platform) {
                Ok(m) => (Status::Ok, format!("{name} {m}")),
                Err(e @ BinaryError::NotChecked) => (Status::Warning, format!("{name} {e}")),
                Err(e) => (Status::Failed, format!("{name} {e}")),
            },
        };
        out.record("binary", status, message);
    }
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

/// `variables`: every variable of the XML is the one the embedded vehicle
/// gives (a warning only for an FMU of another railfmu).
pub fn check_variables(out: &mut Inspection, m: &ModelDescriptionInfo, vars: &[Variable], same_version: bool) {
    let status = if same_version { Status::Failed } else { Status::Warning };
    let expected: Vec<VariableRow> = vars.iter().enumerate().map(|(i, x)| VariableRow::of(i + 1, x)).collect();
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
        out.record("variables", Status::Ok, format!("all {} match the table of the embedded vehicle", expected.len()));
    }
    for l in lines {
        out.record("variables", status, l);
    }
}

/// The files `desc` names inside `resources/`: (check name, field, path).
pub(super) fn named_files(desc: &Description) -> Vec<(&'static str, &'static str, String)> {
    let mut v = Vec::new();
    if let Some(c) = &desc.contact {
        if let Some(w) = &c.wheel {
            v.push(("profiles", "contact.wheel", w.clone()));
        }
        if let Some(r) = &c.rail {
            v.push(("profiles", "contact.rail", r.clone()));
        }
        if let Some(t) = &c.table {
            let mut seen: Vec<&str> = Vec::new();
            for f in t.list() {
                if !seen.contains(&f) {
                    seen.push(f);
                    v.push(("tables", "contact.table", f.to_string()));
                }
            }
        }
    }
    if let Some(f) = desc.track.as_ref().and_then(|t| t.alignment_file()) {
        v.push(("track", "track.irregularity.file", f.to_string_lossy().into_owned()));
    }
    v
}

/// One file the vehicle's `field` names: a plain relative path inside
/// resources/, present and within [`Limit::DataFileBytes`]. Ok: its bytes.
fn read_named_file(zip: &mut Archive, field: &str, path: &str) -> Result<Vec<u8>, String> {
    let inside = format!("resources/{path}");
    if let Err(why) = check_resource_path(path) {
        return Err(format!("{field} = {path:?} is not a relative path inside resources/: {why}"));
    }
    if !zip.has_file(&inside) {
        return Err(format!("{field} names {inside}, which is not in the FMU"));
    }
    zip.read(&inside, Limit::DataFileBytes).map_err(|e| format!("{field}: {e}"))
}

/// `profiles`, `track`: the files the vehicle names are in the FMU and
/// readable. Returns them (path inside resources/, bytes) when all are.
pub fn check_named_files(out: &mut Inspection, zip: &mut Archive, desc: &Description) -> Option<Vec<(String, Vec<u8>)>> {
    let mut files = Vec::new();
    let mut all = true;
    for (check, field, path) in named_files(desc) {
        match read_named_file(zip, field, &path) {
            Ok(data) => {
                out.record(check, Status::Ok, format!("{field}: resources/{path} present"));
                files.push((path, data));
            }
            Err(message) => {
                out.record(check, Status::Failed, message);
                all = false;
            }
        }
    }
    all.then_some(files)
}

/// A folder that does not exist and cannot be created (`/dev/null` is not a
/// folder): the base of a vehicle that names no file, so that nothing is
/// read from anywhere.
const NO_FOLDER: &str = "/dev/null/railfmu-no-resources";

/// Builds the simulation of `desc` as `fmi2Instantiate` does, with `files`
/// (checked paths inside resources/) in a private scratch folder, removed
/// on return. Nothing is written when the vehicle names no file.
fn build_with(desc: &Description, files: &[(String, Vec<u8>)]) -> Result<(), String> {
    if files.is_empty() {
        return Simulation::new_in(desc.clone(), Path::new(NO_FOLDER)).map(|_| ()).map_err(|e| e.to_string());
    }
    let dir = ScratchDir::new("inspect").map_err(|e| format!("cannot create a private temporary folder: {e}"))?;
    for (path, data) in files {
        dir.write(path, data).map_err(|e| format!("cannot write {path} to a private temporary folder: {e}"))?;
    }
    Simulation::new_in(desc.clone(), dir.path()).map(|_| ()).map_err(|e| e.to_string())
}

/// `builds`: the vehicle (and its track) builds from the FMU's resources.
pub fn check_builds(out: &mut Inspection, desc: &Description, files: &[(String, Vec<u8>)]) {
    match build_with(desc, files) {
        Ok(()) => {
            let what = if desc.track.is_some() { "the vehicle and its track build" } else { "the vehicle builds" };
            out.record("builds", Status::Ok, format!("{what} from the FMU's resources"))
        }
        Err(e) => out.record("builds", Status::Failed, format!("the vehicle does not build from the FMU's resources: {e}")),
    }
}

/// `documentation`: documentation/index.html is there (a warning if not).
pub fn check_documentation(out: &mut Inspection, zip: &Archive) {
    if zip.has_file("documentation/index.html") {
        out.record("documentation", Status::Ok, "documentation/index.html present".into());
    } else {
        out.record("documentation", Status::Warning, "documentation/index.html is missing".into());
    }
}

/// The absolute paths in `data`, read as UTF-8 where it is (the bytes
/// between invalid sequences are scanned without a copy).
fn paths_in(data: &[u8]) -> Vec<String> {
    let mut found: Vec<String> = Vec::new();
    for chunk in data.utf8_chunks() {
        for p in absolute_paths(chunk.valid()) {
            if !found.contains(&p) {
                found.push(p);
            }
        }
    }
    found
}

/// `paths`: no file but the binaries holds an absolute path (in the user's
/// profiles and alignment files only a warning). Each file is read within
/// [`Limit::EntryBytes`].
pub fn check_paths(out: &mut Inspection, zip: &mut Archive) {
    let names: Vec<String> =
        zip.entries().iter().filter(|e| !e.folder && !e.name.starts_with("binaries/")).map(|e| e.name.clone()).collect();
    let mut clean = true;
    for name in names {
        let data = match zip.read(&name, Limit::EntryBytes) {
            Ok(d) => d,
            Err(e) => {
                out.record("paths", Status::Failed, format!("not scanned: {e}"));
                clean = false;
                continue;
            }
        };
        let found = paths_in(&data);
        if !found.is_empty() {
            clean = false;
            let users = name.starts_with("resources/profiles/") || name.starts_with(&format!("resources/{TRACK_FOLDER}/"));
            let status = if users { Status::Warning } else { Status::Failed };
            let shown: Vec<&str> = found.iter().take(3).map(String::as_str).collect();
            out.record("paths", status, format!("{name} holds absolute paths: {}", shown.join(", ")));
        }
    }
    if clean {
        out.record("paths", Status::Ok, "no absolute path in any text file".into());
    }
}
