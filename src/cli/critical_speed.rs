//! `railfmu critical-speed`: every bifurcation speed up to vmax.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use railfmu::dynamics::stability;

/// Arguments of `railfmu critical-speed`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Highest speed searched, m/s.
    #[arg(long, default_value_t = 150.0)]
    pub vmax: f64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    args.vehicle.refuse_nonlinear(
        "critical-speed",
        "`railfmu hunting` finds the nonlinear critical speed and V_B of the nonlinear model linearised at its central equilibrium",
    )?;
    let (desc, _, model) = args.vehicle.model()?;
    let vmax = check_speed("--vmax", args.vmax)?;
    // A failed eigenvalue problem is an error, never "no bifurcation".
    let b = stability::try_critical_speeds(&model, vmax)?;
    let rows: Vec<serde_json::Value> = b
        .iter()
        .map(|b| {
            serde_json::json!({"speed": b.speed, "kind": b.kind.as_str(), "destabilising": b.destabilising,
                "frequency_hz": b.mode.frequency_hz(), "re": b.mode.value.re, "im": b.mode.value.im, "label": b.mode.label})
        })
        .collect();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&serde_json::json!({"vehicle": desc.name, "vmax": vmax, "bifurcations": rows}))?);
        return Ok(());
    }
    if rows.is_empty() {
        println!("{}: no bifurcation up to {vmax} m/s (stability does not change)", desc.name);
    }
    for (r, b) in rows.iter().zip(&b) {
        println!(
            "{}: V = {:.2} m/s  {} {}  f = {:.3} Hz  {}",
            desc.name,
            b.speed,
            b.kind.as_str(),
            if b.destabilising { "loss of stability" } else { "regain of stability" },
            b.mode.frequency_hz(),
            r["label"].as_str().unwrap_or("")
        );
    }
    Ok(())
}
