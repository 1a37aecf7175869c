//! `railfmu inspect`: describe and check an FMU, and write its vehicle file
//! back for editing and re-export. The variable tables show each variable's
//! FMI type (`Real`, or `Boolean` for the nonlinear model's flange flags,
//! which have no unit and are read with fmi2GetBoolean).

use super::CliResult;
use railfmu::export::inspect;
use std::path::PathBuf;

/// Arguments of `railfmu inspect`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The FMU file to read.
    pub fmu: PathBuf,
    /// Print the summary, the variables and the checks as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write the embedded vehicle file here (profile files next to it), so
    /// that `railfmu export OUT.toml` gives an FMU with the same GUID.
    #[arg(long, value_name = "OUT.toml")]
    pub vehicle: Option<PathBuf>,
}

/// Runs the command: the exit status is 1 when a check fails.
pub fn run(a: &Args) -> CliResult {
    super::export::remove_unfinished_on_interrupt();
    let report = inspect::inspect(&a.fmu);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", report.text());
    }
    if let Some(out) = &a.vehicle {
        match inspect::write_vehicle(&a.fmu, out) {
            Ok(files) => {
                for f in files {
                    eprintln!("wrote {}", f.display());
                }
            }
            Err(e) => return Err(format!("--vehicle {}: {e}", out.display()).into()),
        }
    }
    let failed = report.failures();
    if failed > 0 {
        eprintln!("error: {failed} of {} checks failed on {}", report.checks.len(), a.fmu.display());
        std::process::exit(1);
    }
    Ok(())
}
