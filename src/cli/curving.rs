//! `railfmu curving`: linear steady curving.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use railfmu::dynamics::curving;

/// Arguments of `railfmu curving`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Curve radius, m (positive: curve to the left, +y; negative: to the right).
    #[arg(long, allow_hyphen_values = true)]
    pub radius: f64,
    /// Cant angle, rad (positive raises the right rail).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub cant: f64,
    /// Forward speed, m/s (default: the vehicle's).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    let (desc, asm, model) = args.vehicle.model()?;
    let speed = check_speed("--speed", args.speed.unwrap_or(desc.speed))?;
    if !(args.radius.is_finite() && args.radius.abs() > 1.0) {
        return Err(format!("--radius {}: must be a radius in m with |R| > 1 (sign gives the direction)", args.radius).into());
    }
    if !(args.cant.is_finite() && args.cant.abs() < 0.3) {
        return Err(format!("--cant {}: must be an angle in rad, |cant| < 0.3", args.cant).into());
    }
    let c = curving::steady_curving(&asm, &model, 1.0 / args.radius, args.cant, speed)
        .ok_or("the stiffness matrix is singular: the vehicle has no steady state on a curve (a free body?)")?;
    let ws: Vec<serde_json::Value> = c
        .wheelsets
        .iter()
        .enumerate()
        .map(|(k, w)| {
            serde_json::json!({"wheelset": k + 1, "y": w.y, "psi": w.psi, "angle_of_attack": -w.psi,
                "rolling_line": w.rolling_line, "left": {"Fx": w.fx[0], "Fy": w.fy[0]}, "right": {"Fx": w.fx[1], "Fy": w.fy[1]}})
        })
        .collect();
    let elements: Vec<serde_json::Value> = c.element_forces.iter().map(|(n, f)| serde_json::json!({"name": n, "force": f})).collect();
    let coords: serde_json::Map<String, serde_json::Value> =
        model.names.iter().cloned().zip(c.q.iter().map(|v| serde_json::json!(v))).collect();
    if args.json {
        let out = serde_json::json!({"vehicle": desc.name, "radius": args.radius, "curvature": c.curvature, "cant": c.cant,
            "speed": speed, "cant_deficiency": c.cant_deficiency, "perfect_steering": c.perfect_steering,
            "wheelsets": ws, "coordinates": coords, "elements": elements});
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!(
        "{} on R = {} m, cant {} rad, V = {speed} m/s: cant deficiency {:.3} m/s²",
        desc.name, args.radius, args.cant, c.cant_deficiency
    );
    println!(
        "{:>9} {:>10} {:>10} {:>13} {:>10} {:>10} {:>10} {:>10}",
        "wheelset", "y (mm)", "psi (mrad)", "rolling (mm)", "FxL (kN)", "FxR (kN)", "FyL (kN)", "FyR (kN)"
    );
    for (k, w) in c.wheelsets.iter().enumerate() {
        println!(
            "{:>9} {:>10.3} {:>10.4} {:>13.3} {:>10.3} {:>10.3} {:>10.3} {:>10.3}",
            k + 1,
            w.y * 1e3,
            w.psi * 1e3,
            w.rolling_line * 1e3,
            w.fx[0] / 1e3,
            w.fx[1] / 1e3,
            w.fy[0] / 1e3,
            w.fy[1] / 1e3
        );
    }
    println!("suspension forces:");
    for (n, f) in &c.element_forces {
        if *f != 0.0 {
            println!("  {n:<24} {f:>12.2}");
        }
    }
    println!("perfect steering (no creep forces): {}", if c.perfect_steering { "yes" } else { "no" });
    Ok(())
}
