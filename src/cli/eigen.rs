//! `railfmu eigen`: modes of the linear vehicle at one speed.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use railfmu::dynamics::{eigen, stability};

/// Arguments of `railfmu eigen`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Forward speed, m/s (default: the vehicle's).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Eigenvalues of the body modes with the wheelsets held fixed.
    #[arg(long)]
    pub wheels_fixed: bool,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command. An eigenvalue problem that fails (extreme numbers) is
/// an error: no NaN is printed as a result.
pub fn run(args: &Args) -> CliResult {
    args.vehicle.refuse_nonlinear(
        "eigen",
        "`railfmu hunting` reports V_B of the nonlinear model linearised at its central equilibrium, `railfmu simulate` runs it",
    )?;
    // With the wheelsets held fixed there are no creep forces: the body
    // modes depend neither on the speed nor on the direction of running.
    if args.wheels_fixed && args.speed.is_some() {
        return Err("--speed with --wheels-fixed: the body modes with the wheelsets held fixed do not depend on the speed; leave out one of the two".into());
    }
    if args.wheels_fixed && args.vehicle.reverse {
        return Err("--reverse with --wheels-fixed: the body modes with the wheelsets held fixed do not depend on the direction of running; leave out one of the two".into());
    }
    let (desc, _asm, model) = args.vehicle.model()?;
    let speed = check_speed("--speed", args.speed.unwrap_or(desc.speed))?;
    let modes: Vec<serde_json::Value> = if args.wheels_fixed {
        eigen::try_wheels_fixed_eigenvalues(&model)?
            .iter()
            .map(|e| {
                let w = e.norm();
                serde_json::json!({"re": e.re, "im": e.im, "frequency_hz": e.im.abs() / std::f64::consts::TAU,
                    "damping_ratio": if w > 0.0 { -e.re / w } else { 0.0 }, "label": "body mode (wheels fixed)"})
            })
            .collect()
    } else {
        stability::try_modes(&model, speed, false)?
            .iter()
            .map(|m| {
                let vector: Vec<serde_json::Value> = model
                    .names
                    .iter()
                    .zip(&m.shape)
                    .map(|(n, c)| serde_json::json!({"coordinate": n, "re": c.re, "im": c.im, "abs": c.norm()}))
                    .collect();
                serde_json::json!({"re": m.value.re, "im": m.value.im, "frequency_hz": m.frequency_hz(),
                    "damping_ratio": m.damping_ratio(), "label": m.label, "vector": vector})
            })
            .collect()
    };
    if args.json {
        // No speed with the wheelsets fixed: the modes do not depend on it.
        let speed = if args.wheels_fixed { serde_json::Value::Null } else { speed.into() };
        let out = serde_json::json!({"vehicle": desc.name, "speed": speed, "wheels_fixed": args.wheels_fixed, "modes": modes});
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    if args.wheels_fixed {
        println!("{} with the wheelsets held fixed (independent of the speed)", desc.name);
    } else {
        println!("{} at V = {speed} m/s", desc.name);
    }
    println!("{:>13} {:>12} {:>9} {:>8}  label", "re (1/s)", "im (rad/s)", "f (Hz)", "zeta");
    for m in &modes {
        let g = |k: &str| m[k].as_f64().unwrap_or(f64::NAN);
        println!(
            "{:>13.4} {:>12.4} {:>9.4} {:>8.4}  {}",
            g("re"),
            g("im"),
            g("frequency_hz"),
            g("damping_ratio"),
            m["label"].as_str().unwrap_or("")
        );
    }
    Ok(())
}
