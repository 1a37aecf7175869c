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
//! - `binaries/linux64/railfmu.so`, the cdylib itself, and
//!   `binaries/win64/railfmu.dll` when a Windows build is there: the
//!   binaries of [`PLATFORMS`] that [`find_binaries`] finds (the portable,
//!   stripped builds of `scripts/build-linux64.sh` and
//!   `scripts/build-win64.sh` first), each checked by reading it before it
//!   is packaged ([`write_fmu_with`]);
//! - `model.png`, the icon FMI 2.0 lets a tool show (fmu-template/).
//!
//! No file of the FMU holds a path of the machine that built it (the
//! build scripts remap them in the binaries too). The file appears atomically and only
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
pub use inspect::binary::Platform;
use inspect::binary::{BinaryError, check_binary};
use std::path::{Path, PathBuf};

/// Why an export failed.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The vehicle is invalid.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// A binary to package could not be read.
    #[error(
        "cannot read the FMU library {path} for {platform}: {source} (build it with `{}`, or name it with {})",
        build_command(platform_named(platform)),
        library_option(platform_named(platform))
    )]
    Library {
        /// Its platform folder, e.g. `linux64`.
        platform: &'static str,
        /// Where it was looked for.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A binary to package is not one of its platform (format, machine, the
    /// FMI functions exported).
    #[error("the {platform} binary {path} {why}; it was not packaged")]
    Binary {
        /// Its platform folder.
        platform: &'static str,
        /// The file.
        path: PathBuf,
        /// What is wrong.
        why: BinaryError,
    },
    /// A platform to package has no binary.
    #[error("no {platform} binary: none was named or found (looked at {looked}); build it with `{build}`")]
    NoBinary {
        /// The platform folder.
        platform: &'static str,
        /// Where it was looked for.
        looked: String,
        /// The command that builds it.
        build: &'static str,
    },
    /// The list of `--platforms` is refused.
    #[error("--platforms: {0}")]
    Platforms(String),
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
    /// The platforms of its binaries, in the FMU's order.
    pub platforms: Vec<Platform>,
}

/// The platform of folder name `folder` (one of [`PLATFORMS`]).
fn platform_named(folder: &str) -> Platform {
    Platform::ALL.into_iter().find(|p| p.folder() == folder).unwrap_or(Platform::Linux64)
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

/// The platforms railfmu builds binaries for, in the order an FMU lists them.
pub const PLATFORMS: [Platform; 2] = [Platform::Linux64, Platform::Win64];

/// The command that builds the binary of `platform` that railfmu ships
/// (portable and stripped).
pub fn build_command(platform: Platform) -> &'static str {
    match platform {
        Platform::Win64 => "bash scripts/build-win64.sh",
        _ => "bash scripts/build-linux64.sh",
    }
}

/// The option of `railfmu export` that names the binary of `platform`.
pub fn library_option(platform: Platform) -> &'static str {
    match platform {
        Platform::Win64 => "--library-win64",
        _ => "--library",
    }
}

/// The environment variable that names the binary of `platform` when its
/// option is not given.
pub fn library_variable(platform: Platform) -> &'static str {
    match platform {
        Platform::Win64 => "RAILFMU_LIBRARY_WIN64",
        _ => "RAILFMU_LIBRARY",
    }
}

/// Where the build script of `platform` ([`build_command`]) leaves its
/// binary, relative to cargo's target folder.
pub fn built_binary(platform: Platform) -> &'static str {
    match platform {
        Platform::Win64 => "x86_64-pc-windows-gnu/fmu/railfmu.dll",
        _ => "x86_64-unknown-linux-gnu/fmu/librailfmu.so",
    }
}

/// How a binary to package was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// Named by its option ([`library_option`]).
    Option,
    /// Named by its environment variable ([`library_variable`]).
    Environment,
    /// The build of [`build_command`] in the target folder ([`built_binary`]).
    Build,
    /// The release build next to the program (linux64 only): it needs the
    /// glibc of the machine that built it and carries debug information.
    Release,
}

/// A binary to put into an FMU.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FoundBinary {
    /// Its platform.
    pub platform: Platform,
    /// The file.
    pub path: PathBuf,
    /// How it was found.
    pub origin: Origin,
    /// What the user should know about it (a stale or non-portable build).
    pub warning: Option<String>,
}

impl FoundBinary {
    /// Who named the binary when the user did: `--library`,
    /// `RAILFMU_LIBRARY_WIN64`…, to put before an error about it.
    pub fn named_by(&self) -> Option<&'static str> {
        match self.origin {
            Origin::Option => Some(library_option(self.platform)),
            Origin::Environment => Some(library_variable(self.platform)),
            Origin::Build | Origin::Release => None,
        }
    }
}

/// The folder of the running program (where cargo puts `railfmu`, e.g.
/// `target/release`).
pub fn program_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_default();
    exe.parent().map(Path::to_path_buf).unwrap_or_default()
}

/// The release build of the library next to the program in `dir`:
/// `librailfmu.so` beside it (where cargo puts it), in `../lib` or in `..`.
fn release_library(dir: &Path) -> Option<PathBuf> {
    [dir.join("librailfmu.so"), dir.join("../lib/librailfmu.so"), dir.join("../librailfmu.so")].into_iter().find(|p| p.is_file())
}

/// The modification time of `p`, if it can be read.
fn modified(p: &Path) -> Option<std::time::SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

/// Finds the binary of `platform` (one of [`PLATFORMS`]) for a program in
/// `program`, in this order: `explicit` (its option), `from_env` (its
/// environment variable), the build of [`build_command`] in the target
/// folder (`program/..`, see [`built_binary`]), and for linux64 the release
/// build next to the program (with a warning: not the portable, stripped
/// one). A named file is returned whether it exists or not (reading it
/// reports it); None when the search finds nothing. A build in the target
/// folder older than the release library next to the program gets a
/// warning: it may lack changes of the source.
pub fn find_binary(platform: Platform, explicit: Option<&Path>, from_env: Option<PathBuf>, program: &Path) -> Option<FoundBinary> {
    let found = |path: PathBuf, origin: Origin, warning: Option<String>| Some(FoundBinary { platform, path, origin, warning });
    if let Some(p) = explicit {
        return found(p.to_path_buf(), Origin::Option, None);
    }
    if let Some(p) = from_env {
        return found(p, Origin::Environment, None);
    }
    let release = release_library(program);
    let built = program.parent().unwrap_or(program).join(built_binary(platform));
    if built.is_file() {
        let stale = match (&release, modified(&built)) {
            (Some(r), Some(b)) => modified(r).is_some_and(|r| r > b),
            _ => false,
        };
        let warning = stale.then(|| {
            format!(
                "the {} binary {} is older than the release build {}: it may lack changes of the source; rebuild it with `{}`",
                platform.folder(),
                built.display(),
                release.as_ref().map(|r| r.display().to_string()).unwrap_or_default(),
                build_command(platform)
            )
        });
        return found(built, Origin::Build, warning);
    }
    if platform == Platform::Linux64
        && let Some(r) = release
    {
        let warning = format!(
            "packaging the release build {} as linux64: it is not the portable, stripped binary (it needs the glibc of this machine \
             and carries debug information); build that one with `{}`",
            r.display(),
            build_command(platform)
        );
        return found(r, Origin::Release, Some(warning));
    }
    None
}

/// The binaries of each of [`PLATFORMS`] for the running program:
/// [`find_binary`] with `explicit(platform)` and the environment.
pub fn find_binaries(explicit: impl Fn(Platform) -> Option<PathBuf>) -> Vec<(Platform, Option<FoundBinary>)> {
    let program = program_dir();
    PLATFORMS
        .iter()
        .map(|&p| {
            let env = std::env::var_os(library_variable(p)).filter(|v| !v.is_empty()).map(PathBuf::from);
            (p, find_binary(p, explicit(p).as_deref(), env, &program))
        })
        .collect()
}

/// The platforms of `--platforms`: names of [`PLATFORMS`] separated by
/// commas (spaces allowed, a name given twice counts once), linux64 among
/// them (every railfmu FMU has it). Returned in the order of [`PLATFORMS`].
pub fn parse_platforms(text: &str) -> Result<Vec<Platform>, ExportError> {
    let allowed = PLATFORMS.iter().map(|p| p.folder()).collect::<Vec<_>>().join(", ");
    let refuse = |why: String| Err(ExportError::Platforms(why));
    let mut asked = Vec::new();
    for name in text.split(',').map(str::trim) {
        if name.is_empty() {
            return refuse(format!("{text:?} has an empty platform name; allowed: {allowed}, separated by commas"));
        }
        match PLATFORMS.iter().find(|p| p.folder() == name) {
            Some(p) => asked.push(*p),
            None if Platform::ALL.iter().any(|p| p.folder() == name) => {
                return refuse(format!("railfmu builds no {name} binary; allowed: {allowed}"));
            }
            None => return refuse(format!("unknown platform {name:?}; allowed: {allowed}")),
        }
    }
    if !asked.contains(&Platform::Linux64) {
        return refuse(format!(
            "{text:?} leaves out linux64, which every railfmu FMU holds (hosts on Linux and `railfmu inspect` need it); allowed: {allowed}"
        ));
    }
    Ok(PLATFORMS.iter().copied().filter(|p| asked.contains(p)).collect())
}

/// Where the search of [`find_binary`] looks for the binary of `platform`,
/// in words, for a refusal.
fn looked_at(platform: Platform) -> String {
    let mut places =
        vec![library_option(platform).to_string(), library_variable(platform).to_string(), format!("target/{}", built_binary(platform))];
    if platform == Platform::Linux64 {
        places.push("librailfmu.so next to this program".into());
    }
    places.join(", ")
}

/// The binaries to package: with `asked` (from [`parse_platforms`]) exactly
/// those platforms, each of which must have been found; without it every
/// platform found, linux64 required. A binary named by its option for a
/// platform that `asked` leaves out is refused (it would be ignored).
pub fn choose_binaries(asked: Option<&[Platform]>, found: Vec<(Platform, Option<FoundBinary>)>) -> Result<Vec<FoundBinary>, ExportError> {
    let mut chosen = Vec::new();
    for (platform, binary) in found {
        let wanted = asked.is_none_or(|a| a.contains(&platform));
        match binary {
            Some(b) if wanted => chosen.push(b),
            Some(b) if b.origin == Origin::Option => {
                return Err(ExportError::Platforms(format!(
                    "the list leaves out {}, for which {} names {}: add {} to it or drop {}",
                    platform.folder(),
                    library_option(platform),
                    b.path.display(),
                    platform.folder(),
                    library_option(platform)
                )));
            }
            Some(_) => {}
            None if asked.is_some_and(|a| a.contains(&platform)) || platform == Platform::Linux64 => {
                return Err(ExportError::NoBinary {
                    platform: platform.folder(),
                    looked: looked_at(platform),
                    build: build_command(platform),
                });
            }
            None => {}
        }
    }
    Ok(chosen)
}

/// Writes the FMU of `desc` to `out`, with `library` as its linux64 binary;
/// profile paths of the description are read relative to the current folder.
pub fn write_fmu(desc: &Description, library: &Path, out: &Path) -> Result<Exported, ExportError> {
    write_fmu_in(desc, Path::new("."), library, out)
}

/// As [`write_fmu`], with profile paths (and the measured alignment file of
/// a `[track]`) read relative to `base_dir` (the vehicle file's folder).
pub fn write_fmu_in(desc: &Description, base_dir: &Path, library: &Path, out: &Path) -> Result<Exported, ExportError> {
    write_fmu_with(desc, base_dir, &[(Platform::Linux64, library.to_path_buf())], out)
}

/// Writes the FMU of `desc` to `out` with one binary per platform of
/// `binaries` (`binaries/<platform>/railfmu.<so|dll>`), each checked first
/// by reading it ([`check_binary`]: the platform's format and machine, all
/// FMI functions exported; it is never loaded). Profile paths (and the
/// measured alignment file of a `[track]`) are read relative to `base_dir`.
/// Nothing is written when a binary is refused.
pub fn write_fmu_with(desc: &Description, base_dir: &Path, binaries: &[(Platform, PathBuf)], out: &Path) -> Result<Exported, ExportError> {
    let (desc, profiles) = bundle(desc, base_dir)?;
    let desc = &desc;
    let vars = variable_table(desc)?;
    let guid = desc.guid();
    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), model_description(desc, &vars, &guid).into_bytes()),
        ("documentation/index.html".into(), documentation_html(desc, &vars, &guid).into_bytes()),
        ("documentation/LICENSE.txt".into(), include_bytes!("../../fmu-template/LICENSE.txt").to_vec()),
        // FMI 2.0's optional icon at the archive root.
        ("model.png".into(), model_description::ICON.to_vec()),
    ];
    let mut platforms = Vec::new();
    for (platform, path) in binaries {
        let data =
            std::fs::read(path).map_err(|source| ExportError::Library { platform: platform.folder(), path: path.clone(), source })?;
        check_binary(&data, *platform).map_err(|why| ExportError::Binary { platform: platform.folder(), path: path.clone(), why })?;
        files.push((platform.binary_name(MODEL_IDENTIFIER), data));
        platforms.push(*platform);
    }
    files.extend(resource_files(desc, profiles));
    write::write_zip(out, &files).map_err(|source| ExportError::Write { path: out.to_path_buf(), source })?;
    Ok(Exported { path: out.to_path_buf(), guid, variables: vars.len(), platforms })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder laid out as cargo's target folder: `release/` (the
    /// program's folder) and the build folders, with the files `files`
    /// (relative paths) written in this order, 20 ms apart so that their
    /// modification times differ.
    fn target(name: &str, files: &[&str]) -> PathBuf {
        let t = std::env::temp_dir().join(format!("railfmu-find-binary-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&t);
        std::fs::create_dir_all(t.join("release")).unwrap();
        for f in files {
            let p = t.join(f);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(&p, b"x").unwrap();
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        t
    }

    const SO: &str = "x86_64-unknown-linux-gnu/fmu/librailfmu.so";
    const DLL: &str = "x86_64-pc-windows-gnu/fmu/railfmu.dll";

    #[test]
    fn the_search_order_is_option_environment_build_release() {
        let t = target("order", &["release/librailfmu.so", SO, DLL]);
        let program = t.join("release");
        let (opt, env) = (Path::new("/x/opt.so"), PathBuf::from("/x/env.so"));
        let f = |e: Option<&Path>, v: Option<PathBuf>| find_binary(Platform::Linux64, e, v, &program).unwrap();
        assert_eq!((f(Some(opt), Some(env.clone())).path, f(Some(opt), None).origin), (opt.to_path_buf(), Origin::Option));
        assert_eq!((f(None, Some(env.clone())).path, f(None, Some(env)).origin), (PathBuf::from("/x/env.so"), Origin::Environment));
        let built = f(None, None);
        assert_eq!((built.path, built.origin, built.warning), (t.join(SO), Origin::Build, None));
        let win = find_binary(Platform::Win64, None, None, &program).unwrap();
        assert_eq!((win.path, win.origin), (t.join(DLL), Origin::Build));
        // Without the portable build: the release library, with a warning.
        std::fs::remove_file(t.join(SO)).unwrap();
        let release = f(None, None);
        assert_eq!((release.path, release.origin), (program.join("librailfmu.so"), Origin::Release));
        let w = release.warning.unwrap();
        assert!(w.contains("not the portable, stripped") && w.contains("bash scripts/build-linux64.sh"), "{w}");
        // win64 has no fallback; nothing at all gives None.
        std::fs::remove_file(t.join(DLL)).unwrap();
        assert_eq!(find_binary(Platform::Win64, None, None, &program), None);
        std::fs::remove_file(program.join("librailfmu.so")).unwrap();
        assert_eq!(find_binary(Platform::Linux64, None, None, &program), None);
        std::fs::remove_dir_all(t).unwrap();
    }

    #[test]
    fn a_build_older_than_the_release_library_is_warned_about() {
        // Written in this order: the portable build first, then a newer release build.
        let t = target("stale", &[SO, DLL, "release/librailfmu.so"]);
        let program = t.join("release");
        for (p, cmd) in [(Platform::Linux64, "build-linux64.sh"), (Platform::Win64, "build-win64.sh")] {
            let b = find_binary(p, None, None, &program).unwrap();
            assert_eq!(b.origin, Origin::Build);
            let w = b.warning.unwrap_or_else(|| panic!("{p:?}: no warning"));
            assert!(w.contains("is older than the release build") && w.contains(cmd), "{w}");
        }
        std::fs::remove_dir_all(t).unwrap();
    }

    #[test]
    fn platform_lists_are_parsed_or_refused_with_the_allowed_names() {
        use Platform::{Linux64, Win64};
        assert_eq!(parse_platforms("linux64").unwrap(), [Linux64]);
        assert_eq!(parse_platforms("win64, linux64").unwrap(), [Linux64, Win64]);
        assert_eq!(parse_platforms("linux64,win64,linux64").unwrap(), [Linux64, Win64]);
        for (text, says) in [
            ("linux64,macos", "unknown platform \"macos\"; allowed: linux64, win64"),
            ("linux64,darwin64", "railfmu builds no darwin64 binary; allowed: linux64, win64"),
            ("linux64,,win64", "has an empty platform name; allowed: linux64, win64"),
            ("", "has an empty platform name"),
            ("win64", "leaves out linux64"),
            ("Linux64", "unknown platform \"Linux64\""),
        ] {
            let e = parse_platforms(text).unwrap_err().to_string();
            assert!(e.starts_with("--platforms: ") && e.contains(says), "{text:?}: {e}");
        }
    }

    fn found(p: Platform, origin: Origin) -> Option<FoundBinary> {
        Some(FoundBinary { platform: p, path: PathBuf::from(format!("/x/{}", p.folder())), origin, warning: None })
    }

    #[test]
    fn binaries_are_chosen_by_the_list_or_all_found() {
        use Platform::{Linux64, Win64};
        let folders = |v: Vec<FoundBinary>| v.iter().map(|b| b.platform.folder()).collect::<Vec<_>>();
        let both = || vec![(Linux64, found(Linux64, Origin::Build)), (Win64, found(Win64, Origin::Build))];
        let no_win = || vec![(Linux64, found(Linux64, Origin::Build)), (Win64, None)];
        assert_eq!(folders(choose_binaries(None, both()).unwrap()), ["linux64", "win64"]);
        assert_eq!(folders(choose_binaries(None, no_win()).unwrap()), ["linux64"]);
        assert_eq!(folders(choose_binaries(Some(&[Linux64]), both()).unwrap()), ["linux64"]);
        assert_eq!(folders(choose_binaries(Some(&[Linux64, Win64]), both()).unwrap()), ["linux64", "win64"]);
        // Asked for and not found: refused with the command that builds it.
        let e = choose_binaries(Some(&[Linux64, Win64]), no_win()).unwrap_err().to_string();
        assert!(e.contains("no win64 binary") && e.contains("bash scripts/build-win64.sh") && e.contains("--library-win64"), "{e}");
        let e = choose_binaries(None, vec![(Linux64, None), (Win64, found(Win64, Origin::Build))]).unwrap_err().to_string();
        assert!(e.contains("no linux64 binary") && e.contains("bash scripts/build-linux64.sh"), "{e}");
        // A binary named by its option and left out by the list is refused, one from the search is not.
        let named = vec![(Linux64, found(Linux64, Origin::Build)), (Win64, found(Win64, Origin::Option))];
        let e = choose_binaries(Some(&[Linux64]), named).unwrap_err().to_string();
        assert!(e.starts_with("--platforms: the list leaves out win64, for which --library-win64 names /x/win64"), "{e}");
        let from_env = vec![(Linux64, found(Linux64, Origin::Build)), (Win64, found(Win64, Origin::Environment))];
        assert_eq!(folders(choose_binaries(Some(&[Linux64]), from_env).unwrap()), ["linux64"]);
    }
}
