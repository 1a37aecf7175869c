//! Reading an FMU back: what it is, whether it is sound, and its vehicle
//! file — without ever running what it holds.
//!
//! An FMU is untrusted input. [`inspect`] reads it from memory with bounded
//! reads ([`limits`]) and never loads or executes its binaries: their
//! exported symbols are read from the file ([`binary`]). Nothing is
//! extracted; only to build a vehicle that names profile or alignment files
//! are those files written to a private scratch folder, removed on return.
//!
//! The checks, each one [`Check`] and one function of [`checks`], in order:
//!
//! | check | what |
//! |---|---|
//! | `zip` | the file opens as a zip archive within the limits; every entry name is a plain relative path (no `..`, absolute path, drive letter, backslash), no symbolic link, no two names for one file ([`archive`], [`names`]) |
//! | `modelDescription` | modelDescription.xml parses (UTF-8, within its size, depth and variable limits), FMI 2.0, co-simulation, `modelIdentifier` a C identifier |
//! | `version` | a warning when another railfmu version made the FMU |
//! | `vehicle` | `resources/vehicle.toml` is a valid vehicle |
//! | `guid` | the XML's GUID is the hash of that vehicle and this railfmu |
//! | `binary` | `binaries/linux64/<modelIdentifier>.so` exists; each platform's binary is an ELF/PE of that platform's format and machine and exports every FMI 2.0 co-simulation function |
//! | `variables` | every variable of the XML is the one the embedded vehicle gives (name, type — the element inside the ScalarVariable, `Real` or `Boolean` —, value reference, causality, variability, unit, start, description; a Boolean has no unit, its start `true`/`false` read as 1/0) |
//! | `profiles`, `track` | the profile files and the measured alignment file the vehicle names are in `resources/` |
//! | `builds` | the vehicle (and its track) builds from those files, as `fmi2Instantiate` does |
//! | `documentation` | `documentation/index.html` is there (a warning if not) |
//! | `paths` | no text file holds an absolute path |
//!
//! [`write_vehicle`] writes the embedded vehicle file (and its profiles and
//! alignment file) back so that exporting it gives the same GUID.
//!
//! ```no_run
//! use railfmu::export::inspect;
//! let report = inspect::inspect(std::path::Path::new("coach.fmu"));
//! for c in report.checks.iter().filter(|c| c.status == inspect::Status::Failed) {
//!     eprintln!("{}: {}", c.name, c.message);
//! }
//! ```

pub mod archive;
pub mod binary;
pub mod checks;
pub mod limits;
pub mod model_description;
pub mod names;
mod report;
mod write_back;

pub use crate::fmi::functions::FMI2_CS_FUNCTIONS;
pub use model_description::{ModelDescriptionInfo, XmlError, parse_model_description};
pub use report::{Check, Inspection, Status};
pub use write_back::{InspectError, write_vehicle};

use crate::export::variable_table;
use std::path::Path;

/// Inspects the FMU at `path`; never fails, every problem is a [`Check`].
/// When the archive is refused (`zip` failed) no other check runs.
pub fn inspect(path: &Path) -> Inspection {
    let mut out = Inspection::new(path.display().to_string());
    let Some(mut zip) = checks::check_archive(&mut out, path) else { return out };
    let md = checks::check_model_description(&mut out, &mut zip);
    let same_version = checks::check_version(&mut out, md.as_ref());
    let desc = checks::check_vehicle(&mut out, &mut zip);
    let vars = desc.as_ref().and_then(|d| variable_table(d).ok());
    if let (Some(d), Some(v)) = (&desc, &vars) {
        out.datasheet = checks::datasheet(d, v, md.as_ref());
    }
    if let (Some(m), Some(d)) = (&md, &desc) {
        checks::check_guid(&mut out, m, d, same_version);
    }
    checks::check_binaries(&mut out, &mut zip, md.as_ref());
    if let (Some(m), Some(v)) = (&md, &vars) {
        checks::check_variables(&mut out, m, v, same_version);
    }
    if let Some(d) = &desc
        && let Some(files) = checks::check_named_files(&mut out, &mut zip, d)
    {
        checks::check_builds(&mut out, d, &files);
    }
    checks::check_documentation(&mut out, &zip);
    checks::check_paths(&mut out, &mut zip);
    out.model_description = md;
    out
}
