//! `railfmu export`: write the FMU of a vehicle.

use super::CliResult;
use super::common::VehicleArgs;
use railfmu::export::{self, Platform};
use railfmu::track::TrackSpec;
use std::path::{Path, PathBuf};

/// Arguments of `railfmu export`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Output file (default: <vehicle name>.fmu in the current folder).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// The linux64 binary to package (default: $RAILFMU_LIBRARY, else the
    /// portable build of `bash scripts/build-linux64.sh` in target/, else the
    /// release librailfmu.so next to this program, with a warning).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
    /// The win64 binary (a DLL) to package (default: $RAILFMU_LIBRARY_WIN64,
    /// else the build of `bash scripts/build-win64.sh` in target/, if any).
    #[arg(long, value_name = "FILE")]
    pub library_win64: Option<PathBuf>,
    /// The platforms to package, separated by commas: linux64 (always) and
    /// win64. Each must have a binary, else the export is refused naming the
    /// command that builds it (default: every platform whose binary is found).
    #[arg(long, value_name = "LIST")]
    pub platforms: Option<String>,
    /// Also write modelDescription.xml to this file.
    #[arg(long, value_name = "FILE")]
    pub model_description: Option<PathBuf>,
    /// A track file (TOML with [[section]] and [irregularity]) to embed as
    /// the vehicle's [track]: the FMU runs it by itself, its track.* inputs
    /// add to it (replaces a [track] of the vehicle file).
    #[arg(long, value_name = "FILE")]
    pub track: Option<PathBuf>,
}

/// Reads the track file `path` for embedding: a relative alignment file
/// it names is made absolute (it is relative to the track file's folder,
/// not the vehicle's); the exporter copies it into the FMU.
pub fn track_for_embedding(path: &Path) -> Result<TrackSpec, String> {
    let mut spec = TrackSpec::read(path).map_err(|e| format!("--track {}: {e}", path.display()))?;
    if let Some(file) = spec.irregularity.as_mut().and_then(|i| i.file.as_mut())
        && file.is_relative()
    {
        let joined = path.parent().unwrap_or(Path::new(".")).join(&*file);
        *file = std::fs::canonicalize(&joined).unwrap_or(joined);
    }
    Ok(spec)
}

/// Installs the handler of SIGINT, SIGTERM and SIGHUP for this process:
/// it removes the part files and scratch folders still being written
/// ([`export::write::remove_unfinished`]), says so, and exits with status
/// 130. For the commands that write files; the FMU library never installs one.
pub fn remove_unfinished_on_interrupt() {
    // A second call finds a handler in place, which does the same.
    let _ = ctrlc::set_handler(|| {
        for p in export::write::remove_unfinished() {
            eprintln!("interrupted: removed {}", p.display());
        }
        eprintln!("interrupted");
        std::process::exit(130);
    });
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    remove_unfinished_on_interrupt();
    let mut desc = args.vehicle.load()?;
    if let Some(p) = &args.track {
        desc.track = Some(track_for_embedding(p)?);
    }
    let out = args.output.clone().unwrap_or_else(|| PathBuf::from(format!("{}.fmu", desc.name)));
    // Refused before the FMU is written, so that a bad second target leaves nothing.
    if let Some(p) = &args.model_description {
        export::write::check_target(p).map_err(|err| format!("--model-description: cannot write {}: {err}", p.display()))?;
    }
    let asked = args.platforms.as_deref().map(export::parse_platforms).transpose()?;
    let found = export::find_binaries(|p| match p {
        Platform::Win64 => args.library_win64.clone(),
        _ => args.library.clone(),
    });
    let binaries = export::choose_binaries(asked.as_deref(), found)?;
    for w in binaries.iter().filter_map(|b| b.warning.as_ref()) {
        eprintln!("warning: {w}");
    }
    let paths: Vec<(Platform, PathBuf)> = binaries.iter().map(|b| (b.platform, b.path.clone())).collect();
    let e = export::write_fmu_with(&desc, &args.vehicle.base_dir(), &paths, &out).map_err(|e| {
        // A binary the user named: the error names the option or variable.
        let named = |folder: &str| binaries.iter().find(|b| b.platform.folder() == folder).and_then(|b| b.named_by());
        match &e {
            export::ExportError::Library { platform, .. } | export::ExportError::Binary { platform, .. } => match named(platform) {
                Some(by) => format!("{by}: {e}"),
                None => e.to_string(),
            },
            _ => e.to_string(),
        }
    })?;
    if let Some(p) = &args.model_description {
        // The description as the FMU holds it (paths rewritten), so that the
        // file's GUID is the FMU's.
        let (stored, _) = export::bundle(&desc, &args.vehicle.base_dir())?;
        export::write::write_file(p, export::model_description_of(&stored)?.as_bytes())
            .map_err(|err| format!("--model-description: cannot write {}: {err}", p.display()))?;
    }
    let track = match &desc.track {
        Some(t) => format!(", with a track of {} sections", t.sections.len()),
        None => String::new(),
    };
    let platforms: Vec<&str> = e.platforms.iter().map(|p| p.folder()).collect();
    println!(
        "wrote {} (vehicle {}, {} variables{track}, GUID {}; binaries for {})",
        e.path.display(),
        desc.name,
        e.variables,
        e.guid,
        platforms.join(", ")
    );
    Ok(())
}
