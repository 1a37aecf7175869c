//! From a vehicle description to an FMU file.
//!
//! An FMU made by railfmu holds:
//!
//! - `modelDescription.xml`, generated from the variable table;
//! - `resources/vehicle.toml`, the description the library reads in
//!   `fmi2Instantiate` (one library serves every vehicle);
//! - `resources/profiles/wheel-….prw`, `rail-….prr`: the profile files a
//!   nonlinear vehicle names, its paths rewritten to point there;
//! - `resources/track/NAME`: the measured alignment file of an embedded
//!   `[track]` (the track the FMU runs without any `track.*` input), its
//!   path rewritten likewise;
//! - `documentation/index.html`, the [`Datasheet`] as a page: summary,
//!   coupling interface, assumptions and limits, topology, every variable;
//! - `binaries/linux64/railfmu.so`, the cdylib itself.
//!
//! No file of the FMU holds a path of the machine that built it (only the
//! binary's debug information does). The file appears atomically and only
//! as a regular file ([`write`]): it is written under a temporary name in
//! the target folder and renamed when complete, so a failed export leaves
//! nothing. [`inspect`] reads an FMU back.

pub mod datasheet;
mod documentation;
pub mod inspect;
pub mod model_description;
pub mod write;

pub use datasheet::Datasheet;
pub use documentation::{datasheet_html, documentation_html};
pub use model_description::{MODEL_IDENTIFIER, model_description};

use crate::simulation::{Variable, variables};
use crate::vehicle::{Description, RESOURCE_FILE, VehicleError};
use std::path::{Path, PathBuf};

/// Why an export failed.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The vehicle is invalid.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// The shared library could not be read.
    #[error("cannot read the FMU library {path}: {source} (build it with `cargo build --release`, or name it with --library)")]
    Library {
        /// Where it was looked for.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Writing the FMU failed, or its path names no regular file; nothing
    /// was left behind.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The FMU path.
        path: PathBuf,
        /// What failed.
        source: write::WriteError,
    },
}

/// What an export produced.
#[derive(Debug, Clone)]
pub struct Exported {
    /// The FMU file.
    pub path: PathBuf,
    /// Its GUID.
    pub guid: String,
    /// Number of variables.
    pub variables: usize,
}

/// The variable table of `desc` (validated).
pub fn variable_table(desc: &Description) -> Result<Vec<Variable>, VehicleError> {
    let asm = desc.assemble()?;
    Ok(variables::variables(desc, &asm))
}

/// The generated modelDescription.xml of `desc`.
pub fn model_description_of(desc: &Description) -> Result<String, VehicleError> {
    Ok(model_description(desc, &variable_table(desc)?, &desc.guid()))
}

/// A description as an FMU stores it, with the files it names there: (path
/// inside the FMU, contents).
pub type Bundled = (Description, Vec<(String, Vec<u8>)>);

/// The file name a profile gets inside an FMU: `wheel-NAME` or `rail-NAME`
/// (`kind` is `wheel` or `rail`), unless `base` already carries that prefix,
/// so that a vehicle file written back by `railfmu inspect --vehicle`
/// exports to the same names (and the same GUID).
pub fn profile_name(kind: &str, base: &str) -> String {
    let prefix = format!("{kind}-");
    if base.starts_with(&prefix) { base.to_string() } else { format!("{prefix}{base}") }
}

/// The `/`-rooted paths in `text`, e.g. `/home/me/x.prw` or `file:///tmp/a`:
/// a `/` at the start or after a space, quote, `=`, `(`, `[`, `,`, `;`, `:`,
/// `<` or `>`, followed by a name and a further `/`, or by one of the usual
/// top-level folders. Units such as `N.m/rad` or `1/m` do not count.
pub fn absolute_paths(text: &str) -> Vec<String> {
    const ROOTS: [&str; 14] = ["home", "root", "tmp", "work", "usr", "var", "opt", "etc", "mnt", "media", "srv", "proc", "dev", "Users"];
    let b = text.as_bytes();
    let name_char = |c: u8| c.is_ascii_alphanumeric() || matches!(c, b'_' | b'.' | b'-' | b'~' | b'+' | b'@' | b'%');
    let mut found: Vec<String> = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = b[i] == b'/'
            && (i == 0
                || matches!(
                    b[i - 1],
                    b' ' | b'\t' | b'\n' | b'\r' | b'"' | b'\'' | b'=' | b'(' | b'[' | b',' | b';' | b':' | b'<' | b'>' | b'/'
                ));
        if !starts {
            i += 1;
            continue;
        }
        // Skip the slashes of `file:///`.
        let mut j = i;
        while j < b.len() && b[j] == b'/' {
            j += 1;
        }
        let first_start = j;
        while j < b.len() && name_char(b[j]) {
            j += 1;
        }
        let first = &text[first_start..j];
        let deeper = j < b.len() && b[j] == b'/' && j + 1 < b.len() && name_char(b[j + 1]);
        if !first.is_empty() && (deeper || ROOTS.contains(&first)) {
            let mut end = j;
            while end < b.len() && (name_char(b[end]) || b[end] == b'/') {
                end += 1;
            }
            let p = text[i..end].to_string();
            if !found.contains(&p) {
                found.push(p);
            }
            i = end;
        } else {
            i = j.max(i + 1);
        }
    }
    found
}

/// The description as stored in an FMU: profile files named by their file
/// name under `resources/profiles/` (see [`profile_name`]), with their
/// contents (read relative to `base_dir`). An FMU thus never holds a path of
/// the machine that built it.
pub fn bundle_profiles(desc: &Description, base_dir: &Path) -> Result<Bundled, ExportError> {
    let mut d = desc.clone();
    let mut files = Vec::new();
    if let Some(c) = d.contact.as_mut() {
        for (field, slot) in [("contact.wheel", &mut c.wheel), ("contact.rail", &mut c.rail)] {
            if let Some(p) = slot.as_ref() {
                let path = base_dir.join(p);
                let data = std::fs::read(&path).map_err(|e| {
                    ExportError::Vehicle(VehicleError::Field {
                        field: field.into(),
                        message: format!("cannot read {}: {e}", path.display()),
                    })
                })?;
                let name = Path::new(p).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "profile".into());
                let inside = format!("profiles/{}", profile_name(if field.ends_with("wheel") { "wheel" } else { "rail" }, &name));
                check_inside(field, &inside)?;
                files.push((format!("resources/{inside}"), data));
                *slot = Some(inside);
            }
        }
    }
    Ok((d, files))
}

/// Folder of `resources/` that holds the contact tables.
pub const TABLE_FOLDER: &str = "contact";

/// The description as stored in an FMU, for the contact tables of a
/// nonlinear model: the tables are computed here from the profiles (or read
/// from the `table` files) and stored as `resources/contact/table-K.csv`
/// (one per distinct table), the description naming them under
/// `[contact] table` with their fingerprints, so the FMU reads them at
/// instantiation instead of building them. The profiles go in as well
/// ([`bundle_profiles`]), as the record of what the tables came from, but
/// the FMU's description no longer names them. A linear model's
/// description is bundled by [`bundle_profiles`] alone.
pub fn bundle_tables(desc: &Description, base_dir: &Path) -> Result<Bundled, ExportError> {
    let nonlinear = desc.contact.as_ref().is_some_and(|c| c.model == crate::vehicle::ModelKind::Nonlinear);
    let has_tables = desc.contact.as_ref().is_some_and(|c| c.table.is_some() || c.wheel.is_some());
    if !nonlinear || !has_tables {
        return bundle_profiles(desc, base_dir);
    }
    let asm = desc.assemble()?;
    let contact = desc.contact.as_ref().expect("checked above");
    let to_vehicle = |e: crate::dynamics::nonlinear::NonlinearError| {
        let (field, message) = match e {
            crate::dynamics::nonlinear::NonlinearError::Field { field, reason } => (field, reason),
            other => ("contact".to_string(), other.to_string()),
        };
        ExportError::Vehicle(VehicleError::Field { field, message })
    };
    let model = crate::dynamics::nonlinear::NonlinearModel::new(&asm, contact, base_dir).map_err(to_vehicle)?;
    let (mut d, mut files) = bundle_profiles(desc, base_dir)?;
    let mut names: Vec<String> = Vec::new();
    let mut prints: Vec<String> = Vec::new();
    // Wheelsets with equal r0 share one table (one Arc): write each once.
    let mut written: Vec<*const crate::contact::table::ContactTable> = Vec::new();
    let mut per_wheelset: Vec<usize> = Vec::new();
    for k in 0..asm.wheelsets.len() {
        let t = model.table_of(k).expect("a nonlinear model with tables");
        let j = match written.iter().position(|&p| p == std::sync::Arc::as_ptr(t)) {
            Some(j) => j,
            None => {
                let mut text = Vec::new();
                crate::contact::table_file::write(&mut text, t, None).map_err(|e| {
                    ExportError::Vehicle(VehicleError::Field {
                        field: "contact.table".into(),
                        message: format!("cannot write the contact table: {e}"),
                    })
                })?;
                let inside = format!("{TABLE_FOLDER}/table-{}.csv", written.len() + 1);
                files.push((format!("resources/{inside}"), text));
                names.push(inside);
                prints.push(crate::contact::table_file::fingerprint(t));
                written.push(std::sync::Arc::as_ptr(t));
                written.len() - 1
            }
        };
        per_wheelset.push(j);
    }
    let c = d.contact.as_mut().expect("checked above");
    c.wheel = None;
    c.rail = None;
    use crate::vehicle::OneOrMany;
    if names.len() == 1 {
        c.table = Some(OneOrMany::One(names[0].clone()));
        c.table_fingerprint = Some(OneOrMany::One(prints[0].clone()));
    } else {
        c.table = Some(OneOrMany::Many(per_wheelset.iter().map(|&j| names[j].clone()).collect()));
        c.table_fingerprint = Some(OneOrMany::Many(per_wheelset.iter().map(|&j| prints[j].clone()).collect()));
    }
    Ok((d, files))
}

/// Refuses a file name that the vehicle's `field` gives a file inside the
/// FMU (`resources/<inside>`) when an FMU may not hold it (a backslash, a
/// colon, a control character…: [`inspect::names::check_entry_name`]), so
/// that every FMU railfmu writes passes `railfmu inspect`.
fn check_inside(field: &str, inside: &str) -> Result<(), ExportError> {
    inspect::names::check_resource_path(inside).map_err(|why| {
        ExportError::Vehicle(VehicleError::Field {
            field: field.into(),
            message: format!("the file name gives {inside:?} inside the FMU, which an FMU may not hold: it {why}; rename the file"),
        })
    })
}

/// Folder of `resources/` that holds the measured alignment file of an
/// embedded `[track]`.
pub const TRACK_FOLDER: &str = "track";

/// The description as stored in an FMU, for its `[track]`: checked (it must
/// give a track, with its files read relative to `base_dir`), and a measured
/// alignment file it names copied to `resources/track/NAME` (its file name),
/// the path in the table rewritten to `track/NAME`. Returns the description
/// and the files to add.
pub fn bundle_track(desc: &Description, base_dir: &Path) -> Result<Bundled, ExportError> {
    let mut d = desc.clone();
    let mut files = Vec::new();
    let Some(spec) = d.track.as_mut() else { return Ok((d, files)) };
    crate::track::Track::from_spec(spec, base_dir).map_err(|e| {
        let (field, message) = spec.locate(&e, "track");
        ExportError::Vehicle(VehicleError::Field { field, message })
    })?;
    if let Some(file) = spec.irregularity.as_mut().and_then(|i| i.file.as_mut()) {
        let path = base_dir.join(&*file);
        let data = std::fs::read(&path).map_err(|e| {
            ExportError::Vehicle(VehicleError::Field {
                field: format!("track.irregularity.file '{}'", file.display()),
                message: format!("cannot read {}: {e}", path.display()),
            })
        })?;
        let name = file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "alignment.csv".into());
        let inside = format!("{TRACK_FOLDER}/{name}");
        check_inside("track.irregularity.file", &inside)?;
        files.push((format!("resources/{inside}"), data));
        *file = PathBuf::from(inside);
    }
    Ok((d, files))
}

/// The description exactly as an FMU of `desc` stores it (the one its GUID
/// hashes), and the files it names: [`bundle_profiles`] then [`bundle_track`].
pub fn bundle(desc: &Description, base_dir: &Path) -> Result<Bundled, ExportError> {
    let (d, mut files) = bundle_tables(desc, base_dir)?;
    let (d, track_files) = bundle_track(&d, base_dir)?;
    files.extend(track_files);
    Ok((d, files))
}

/// The files of the FMU's `resources/` folder (name inside the FMU,
/// contents): the vehicle file as stored and the files it names
/// (`named`, from [`bundle`]). Every resource of the FMU is added here.
fn resource_files(stored: &Description, named: Vec<(String, Vec<u8>)>) -> Vec<(String, Vec<u8>)> {
    let mut files = vec![(format!("resources/{RESOURCE_FILE}"), stored.to_toml().into_bytes())];
    files.extend(named);
    files
}

/// Writes the FMU of `desc` to `out`, with `library` as its binary; profile
/// paths of the description are read relative to the current folder.
pub fn write_fmu(desc: &Description, library: &Path, out: &Path) -> Result<Exported, ExportError> {
    write_fmu_in(desc, Path::new("."), library, out)
}

/// As [`write_fmu`], with profile paths (and the measured alignment file of
/// a `[track]`) read relative to `base_dir` (the vehicle file's folder).
pub fn write_fmu_in(desc: &Description, base_dir: &Path, library: &Path, out: &Path) -> Result<Exported, ExportError> {
    let (desc, profiles) = bundle(desc, base_dir)?;
    let desc = &desc;
    let vars = variable_table(desc)?;
    let guid = desc.guid();
    let lib = std::fs::read(library).map_err(|source| ExportError::Library { path: library.to_path_buf(), source })?;
    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), model_description(desc, &vars, &guid).into_bytes()),
        ("documentation/index.html".into(), documentation_html(desc, &vars, &guid).into_bytes()),
        ("documentation/LICENSE.txt".into(), include_bytes!("../../fmu-template/LICENSE.txt").to_vec()),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), lib),
    ];
    files.extend(resource_files(desc, profiles));
    write::write_zip(out, &files).map_err(|source| ExportError::Write { path: out.to_path_buf(), source })?;
    Ok(Exported { path: out.to_path_buf(), guid, variables: vars.len() })
}

/// Finds the railfmu shared library: `explicit` if given, else the
/// `RAILFMU_LIBRARY` environment variable, else `librailfmu.so` next to the
/// running executable (where cargo puts it) or in `../lib`.
pub fn find_library(explicit: Option<&Path>) -> PathBuf {
    if let Some(p) = explicit {
        return p.to_path_buf();
    }
    if let Some(p) = std::env::var_os("RAILFMU_LIBRARY") {
        return PathBuf::from(p);
    }
    let exe = std::env::current_exe().unwrap_or_default();
    let dir = exe.parent().map(Path::to_path_buf).unwrap_or_default();
    let candidates = [dir.join("librailfmu.so"), dir.join("../lib/librailfmu.so"), dir.join("../librailfmu.so")];
    candidates.iter().find(|p| p.is_file()).cloned().unwrap_or_else(|| candidates[0].clone())
}
