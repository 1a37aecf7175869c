//! `railfmu model-description`: print or write the generated modelDescription.xml.

use super::CliResult;
use super::common::VehicleArgs;
use railfmu::{export, vehicle};
use std::path::PathBuf;

/// Arguments of `railfmu model-description`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Write the files of all built-in vehicles into --dir (as kept in modelDescription/).
    #[arg(long)]
    pub all: bool,
    /// Folder for --all.
    #[arg(long, default_value = "modelDescription")]
    pub dir: PathBuf,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    if args.all {
        std::fs::create_dir_all(&args.dir).map_err(|e| format!("cannot create {}: {e}", args.dir.display()))?;
        for name in vehicle::builtin::names() {
            let path = args.dir.join(format!("{name}.xml"));
            std::fs::write(&path, export::model_description_of(&vehicle::load(name)?)?)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
        return Ok(());
    }
    let desc = args.vehicle.load()?;
    print!("{}", export::model_description_of(&desc)?);
    Ok(())
}
