//! `railfmu root-locus`: eigenvalues against speed, tracked by continuity.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use super::plot::{self, Chart, Series};
use railfmu::dynamics::stability;
use std::path::PathBuf;

/// Arguments of `railfmu root-locus`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Lowest speed, m/s.
    #[arg(long, default_value_t = 1.0)]
    pub from: f64,
    /// Highest speed, m/s.
    #[arg(long, default_value_t = 100.0)]
    pub to: f64,
    /// Number of speeds.
    #[arg(long, default_value_t = 100)]
    pub steps: usize,
    /// Leave out roots with |Re| above this (1/s) in the plot (the fast wheelset subsidences).
    #[arg(long, default_value_t = 100.0)]
    pub max_real: f64,
    /// Write a plot (complex plane and imaginary part against speed), .png or .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    let (desc, _, model) = args.vehicle.model()?;
    let (v0, v1) = (check_speed("--from", args.from)?, check_speed("--to", args.to)?);
    if v1 <= v0 || args.steps < 2 {
        return Err("need --from < --to and --steps >= 2".into());
    }
    let speeds: Vec<f64> = (0..args.steps).map(|k| v0 + (v1 - v0) * k as f64 / (args.steps - 1) as f64).collect();
    let branches = stability::try_root_locus(&model, &speeds)?;
    if args.json {
        let b: Vec<serde_json::Value> =
            branches.iter().map(|b| serde_json::json!(b.iter().map(|e| [e.re, e.im]).collect::<Vec<_>>())).collect();
        println!("{}", serde_json::to_string(&serde_json::json!({"vehicle": desc.name, "speeds": speeds, "branches": b}))?);
    } else {
        println!("{}: {} branches over {} speeds from {v0} to {v1} m/s", desc.name, branches.len(), speeds.len());
    }
    if let Some(path) = &args.plot {
        let keep: Vec<&Vec<_>> =
            branches.iter().filter(|b| b.iter().all(|e| e.re.abs() <= args.max_real) && b.iter().any(|e| e.im >= 0.0)).collect();
        let plane = Chart {
            title: format!("{}: root locus {v0}–{v1} m/s", desc.name),
            x_label: "Re s (1/s)".into(),
            y_label: "Im s (rad/s)".into(),
            series: keep
                .iter()
                .map(|b| Series {
                    name: String::new(),
                    points: b.iter().filter(|e| e.im >= 0.0).map(|e| (e.re, e.im)).collect(),
                    markers: false,
                })
                .collect(),
        };
        let freq = Chart {
            title: "frequency against speed".into(),
            x_label: "V (m/s)".into(),
            y_label: "Im s (rad/s)".into(),
            series: keep
                .iter()
                .map(|b| Series {
                    name: String::new(),
                    points: speeds.iter().zip(b.iter()).filter(|(_, e)| e.im >= 0.0).map(|(v, e)| (*v, e.im)).collect(),
                    markers: false,
                })
                .collect(),
        };
        let real = Chart {
            title: "real part against speed".into(),
            x_label: "V (m/s)".into(),
            y_label: "Re s (1/s)".into(),
            series: keep
                .iter()
                .map(|b| Series {
                    name: String::new(),
                    points: speeds.iter().zip(b.iter()).filter(|(_, e)| e.im >= 0.0).map(|(v, e)| (*v, e.re)).collect(),
                    markers: false,
                })
                .collect(),
        };
        plot::write(path, &[plane, freq, real])?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
