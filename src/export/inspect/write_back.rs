//! `railfmu inspect --vehicle`: the FMU's vehicle file (and the profiles
//! and alignment file it names) written back beside a file of the user's
//! choice, so that exporting it gives the same GUID.

use super::archive::{Archive, ArchiveError};
use super::checks::vehicle_entry;
use super::limits::Limit;
use super::names::check_resource_path;
use crate::export::write::{WriteError, check_target, write_file};
use crate::vehicle::{Description, VehicleError};
use std::path::{Path, PathBuf};

/// Why [`write_vehicle`] could not write the vehicle file back.
#[derive(Debug, thiserror::Error)]
pub enum InspectError {
    /// The FMU could not be opened as an archive, or was refused.
    #[error("cannot open {path} as an FMU (zip archive): {source}")]
    Open {
        /// The FMU path.
        path: PathBuf,
        /// What failed.
        source: ArchiveError,
    },
    /// A file the vehicle needs is not in the FMU, or not readable.
    #[error("{fmu}: {message}")]
    Content {
        /// The FMU path.
        fmu: PathBuf,
        /// What is missing or wrong.
        message: String,
    },
    /// The embedded vehicle file is invalid.
    #[error("resources/{file}: {0}", file = crate::vehicle::RESOURCE_FILE)]
    Vehicle(#[from] VehicleError),
    /// Writing an output file failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// What failed.
        source: WriteError,
    },
}

/// The folder of `out` (`.` for a bare name).
fn folder_of(out: &Path) -> PathBuf {
    match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The bytes of the file that the vehicle's `field` names inside
/// resources/ (a checked relative path), within [`Limit::DataFileBytes`].
fn named_file(zip: &mut Archive, fmu: &Path, field: &str, path: &str) -> Result<Vec<u8>, InspectError> {
    let content = |message: String| InspectError::Content { fmu: fmu.to_path_buf(), message };
    check_resource_path(path).map_err(|why| content(format!("{field} = {path:?} is not a relative path inside resources/: {why}")))?;
    let inside = format!("resources/{path}");
    zip.read(&inside, Limit::DataFileBytes).map_err(|e| match e {
        ArchiveError::Missing(_) => content(format!("{field} names {inside}, which is not in the FMU")),
        other => content(format!("{field}: {other}")),
    })
}

/// The last part of `path`, or `fallback` when it has none.
fn base_name(path: &Path, fallback: &str) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| fallback.into())
}

/// Writes the vehicle file embedded in the FMU at `fmu` to `out`, and each
/// profile file it names next to `out` under the name the exporter gives it
/// (`wheel-….prw`, `rail-….prr`), and the measured alignment file of its
/// `[track]` under its own file name, with the vehicle's paths pointing there.
/// Exporting `out` then gives the FMU's GUID again (with the same railfmu).
/// The FMU is read with the limits of [`super::limits`]; every file is
/// written whole or not at all, and only over a regular file
/// ([`crate::export::write`]). Returns the files written.
pub fn write_vehicle(fmu: &Path, out: &Path) -> Result<Vec<PathBuf>, InspectError> {
    let mut zip = Archive::open(fmu).map_err(|source| InspectError::Open { path: fmu.to_path_buf(), source })?;
    let content = |message: String| InspectError::Content { fmu: fmu.to_path_buf(), message };
    let resource = vehicle_entry();
    let text = zip
        .read(&resource, Limit::VehicleFileBytes)
        .map_err(|e| content(format!("{resource}: {e}")))
        .and_then(|b| String::from_utf8(b).map_err(|_| content(format!("{resource} is not UTF-8 text"))))?;
    let mut desc = Description::from_toml(&text, &resource)?;
    let dir = folder_of(out);
    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    if let Some(c) = desc.contact.as_mut() {
        for (kind, slot) in [("wheel", &mut c.wheel), ("rail", &mut c.rail)] {
            let Some(p) = slot.clone() else { continue };
            let data = named_file(&mut zip, fmu, &format!("contact.{kind}"), &p)?;
            let name = crate::export::profile_name(kind, &base_name(Path::new(&p), "profile"));
            *slot = Some(name.clone());
            files.push((dir.join(&name), data));
        }
        // Contact tables: each file once, under its base name.
        if let Some(t) = c.table.as_mut() {
            let mut renamed: Vec<(String, String)> = Vec::new();
            let mut list: Vec<String> = Vec::new();
            for p in t.list().into_iter().map(str::to_string).collect::<Vec<_>>() {
                let name = match renamed.iter().find(|(from, _)| *from == p) {
                    Some((_, n)) => n.clone(),
                    None => {
                        let data = named_file(&mut zip, fmu, "contact.table", &p)?;
                        let name = base_name(Path::new(&p), "table.csv");
                        if name.starts_with('.') {
                            return Err(content(format!("contact.table {p:?}: a hidden file name is not written back")));
                        }
                        files.push((dir.join(&name), data));
                        renamed.push((p.clone(), name.clone()));
                        name
                    }
                };
                list.push(name);
            }
            *t = match t {
                crate::vehicle::OneOrMany::One(_) => crate::vehicle::OneOrMany::One(list.remove(0)),
                crate::vehicle::OneOrMany::Many(_) => crate::vehicle::OneOrMany::Many(list),
            };
        }
    }
    if let Some(file) = desc.track.as_mut().and_then(|t| t.irregularity.as_mut()).and_then(|i| i.file.as_mut()) {
        let p = file.to_string_lossy().into_owned();
        let data = named_file(&mut zip, fmu, "track.irregularity.file", &p)?;
        let name = base_name(file, "alignment.csv");
        if name.starts_with('.') {
            return Err(content(format!("track.irregularity.file {p:?}: a hidden file name is not written back")));
        }
        *file = PathBuf::from(&name);
        files.push((dir.join(&name), data));
    }
    let toml = format!(
        "# Vehicle file of an FMU ({}), written by railfmu {} inspect --vehicle.\n\
         # `railfmu export {}` gives an FMU with the same GUID.\n{}",
        base_name(fmu, ""),
        env!("CARGO_PKG_VERSION"),
        base_name(out, ""),
        desc.to_toml()
    );
    if let Some((path, _)) =
        files.iter().find(|(f, _)| f.file_name() == out.file_name() || files.iter().filter(|(g, _)| g == f).count() > 1)
    {
        return Err(content(format!(
            "the file {} named by the FMU would overwrite {} or another file written back; write the vehicle file under another name",
            base_name(path, ""),
            path.display()
        )));
    }
    files.push((out.to_path_buf(), toml.into_bytes()));
    // Every target is checked before the first is written, so that a
    // refused one leaves nothing written.
    for (path, _) in &files {
        check_target(path).map_err(|source| InspectError::Write { path: path.clone(), source })?;
    }
    let mut written = Vec::new();
    for (path, data) in files {
        write_file(&path, &data).map_err(|source| InspectError::Write { path: path.clone(), source })?;
        written.push(path);
    }
    Ok(written)
}
