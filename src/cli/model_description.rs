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
    /// Folder for --all [default: modelDescription].
    #[arg(long, value_name = "DIR")]
    pub dir: Option<PathBuf>,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    if args.all {
        // --all writes the built-ins as they are: a vehicle or a setting
        // given with it would be ignored.
        let given = args.vehicle.any_given();
        if !given.is_empty() {
            return Err(format!(
                "{}: not allowed with --all, which writes every built-in vehicle as it is; leave out --all to print the description of one vehicle with its settings",
                given.join(", ")
            )
            .into());
        }
        let dir = args.dir.clone().unwrap_or_else(|| PathBuf::from("modelDescription"));
        std::fs::create_dir_all(&dir).map_err(|e| format!("--dir: cannot create {}: {e}", dir.display()))?;
        for name in vehicle::builtin::names() {
            let path = dir.join(format!("{name}.xml"));
            std::fs::write(&path, export::model_description_of(&vehicle::load(name)?)?)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
        return Ok(());
    }
    if let Some(dir) = &args.dir {
        return Err(format!("--dir {}: only used with --all (without it the description is printed)", dir.display()).into());
    }
    let desc = args.vehicle.load()?;
    print!("{}", export::model_description_of(&desc)?);
    Ok(())
}
