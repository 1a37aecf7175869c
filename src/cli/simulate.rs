//! `railfmu simulate`: a time run of the vehicle (linear or nonlinear, as
//! its file says) on a track, written as CSV and optionally plotted. The
//! track is `--track FILE`, else the curve entry of `--radius`, else the
//! vehicle file's `[track]`, else straight, perfect track. The CSV
//! has a column for every output, the lateral accelerations `….ay`
//! (ÿ + V²κ − g·φ0) among them.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use super::plot::{self, Chart, Series};
use railfmu::simulation::{Causality, Simulation, StepOutcome};
use railfmu::track::{Track, TransitionShape, balance_cant};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `railfmu simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Forward speed, m/s (default: the vehicle's).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Simulated time, s.
    #[arg(long, default_value_t = 5.0)]
    pub stop_time: f64,
    /// Communication (output) step, s.
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// Relative tolerance of the integrator.
    #[arg(long, default_value_t = 1e-6)]
    pub tolerance: f64,
    /// A track file (TOML with [[section]] and [irregularity]); without it
    /// and --radius, the vehicle file's [track] (if any).
    #[arg(long, conflicts_with = "radius")]
    pub track: Option<PathBuf>,
    /// Curve radius, m (positive left), entered from a tangent through a transition.
    #[arg(long, allow_hyphen_values = true)]
    pub radius: Option<f64>,
    /// Transition length, m (cubic parabola).
    #[arg(long, default_value_t = 20.0)]
    pub transition: f64,
    /// Tangent before the transition, m.
    #[arg(long, default_value_t = 10.0)]
    pub tangent: f64,
    /// Cant of the curve, rad (default: zero cant deficiency at the speed).
    #[arg(long, allow_hyphen_values = true)]
    pub cant: Option<f64>,
    /// Start value of a parameter or coordinate, e.g. --start wheelset[1].y_start=0.003 (repeatable).
    #[arg(long = "start", value_name = "NAME=VALUE")]
    pub start: Vec<String>,
    /// CSV output file (default: standard output).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Plot of the wheelset displacements, the bodies' lateral accelerations
    /// (and Y/Q for the nonlinear model), .png or .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    let desc = args.vehicle.load()?;
    let speed = check_speed("--speed", args.speed.unwrap_or(desc.speed))?;
    if !(args.stop_time.is_finite() && args.stop_time > 0.0 && args.step > 0.0 && args.step <= args.stop_time) {
        return Err("--stop-time must be > 0 and 0 < --step <= --stop-time (s)".into());
    }
    // Given here, the track replaces the vehicle file's [track], which
    // `Simulation::new_in` has already built.
    let track = match (&args.track, args.radius) {
        (Some(p), _) => Some(Track::from_file(p)?),
        (None, Some(r)) => {
            let cant = args.cant.unwrap_or_else(|| balance_cant(speed, r));
            Some(Track::curve_entry(args.tangent, args.transition, r, cant, TransitionShape::Cubic)?)
        }
        (None, None) => None,
    };
    let mut sim = Simulation::new_in(desc, &args.vehicle.base_dir())?;
    let set = |sim: &mut Simulation, name: &str, v: f64| -> CliResult {
        let vr = sim.vr(name).ok_or_else(|| format!("--start {name}: no such variable"))?;
        sim.set_real(vr, v)?;
        Ok(())
    };
    set(&mut sim, "V", speed)?;
    for s in &args.start {
        let (n, v) = s.split_once('=').ok_or_else(|| format!("--start {s}: expected NAME=VALUE"))?;
        let v: f64 = v.trim().parse().map_err(|_| format!("--start {s}: '{v}' is not a number"))?;
        set(&mut sim, n.trim(), v)?;
    }
    if let Some(t) = track {
        sim.set_track(t);
    }
    sim.setup_experiment(Some(args.tolerance), 0.0)?;
    sim.initialize()?;
    let outputs: Vec<(String, u32)> =
        sim.variables().iter().filter(|v| v.causality == Causality::Output).map(|v| (v.name.clone(), v.vr)).collect();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let record = |sim: &mut Simulation, rows: &mut Vec<Vec<f64>>| -> CliResult {
        let mut r = vec![sim.time(), sim.distance()];
        for (_, vr) in &outputs {
            r.push(sim.value(*vr)?);
        }
        rows.push(r);
        Ok(())
    };
    record(&mut sim, &mut rows)?;
    let n = (args.stop_time / args.step).round() as usize;
    let show = std::io::IsTerminal::is_terminal(&std::io::stderr());
    let mut ended = None;
    for k in 0..n {
        match sim.do_step(k as f64 * args.step, args.step)? {
            StepOutcome::Completed => record(&mut sim, &mut rows)?,
            StepOutcome::Terminated(reason) => {
                ended = Some(reason);
                break;
            }
        }
        if show && (k + 1) % (n / 50).max(1) == 0 {
            eprint!("\rsimulate: {:.0} % (t = {:.3} s)", 100.0 * (k + 1) as f64 / n as f64, sim.time());
        }
    }
    if show {
        eprintln!();
    }
    let mut out: Box<dyn Write> = match &args.output {
        Some(p) => Box::new(std::io::BufWriter::new(std::fs::File::create(p).map_err(|e| format!("cannot write {}: {e}", p.display()))?)),
        None => Box::new(std::io::stdout().lock()),
    };
    let header: Vec<&str> = ["time", "s"].into_iter().chain(outputs.iter().map(|(n, _)| n.as_str())).collect();
    writeln!(out, "{}", header.join(","))?;
    for r in &rows {
        writeln!(out, "{}", r.iter().map(|v| format!("{v:e}")).collect::<Vec<_>>().join(","))?;
    }
    out.flush()?;
    if let Some(p) = &args.plot {
        let col = |name: &str| header.iter().position(|h| *h == name);
        let series = |pred: &dyn Fn(&str) -> bool, scale: f64| -> Vec<Series> {
            header
                .iter()
                .enumerate()
                .filter(|(_, h)| pred(h))
                .map(|(j, h)| Series { name: h.to_string(), points: rows.iter().map(|r| (r[0], r[j] * scale)).collect(), markers: false })
                .collect()
        };
        let mut charts = vec![Chart {
            title: format!("{}: V = {speed} m/s", sim.description().name),
            x_label: "time (s)".into(),
            y_label: "lateral displacement (mm)".into(),
            series: series(&|h: &str| h.starts_with("wheelset[") && h.ends_with("].y"), 1e3),
        }];
        // Lateral accelerations of the bodies (car body, frames): ÿ + V²κ − g·φ0.
        let body_ay = |h: &str| h.ends_with(".ay") && !h.starts_with("wheelset[");
        if header.iter().any(|h| body_ay(h)) {
            charts.push(Chart {
                title: "lateral acceleration of the bodies (uncompensated, track plane)".into(),
                x_label: "time (s)".into(),
                y_label: "acceleration (m/s²)".into(),
                series: series(&body_ay, 1.0),
            });
        }
        if col("wheelset[1].left.YQ").is_some() {
            charts.push(Chart {
                title: "derailment quotient".into(),
                x_label: "time (s)".into(),
                y_label: "Y/Q".into(),
                series: series(&|h: &str| h.ends_with(".YQ"), 1.0),
            });
        }
        plot::write(p, &charts)?;
        eprintln!("wrote {}", p.display());
    }
    if let Some(reason) = ended {
        return Err(format!("the run ended early at t = {:.4} s: {reason}", sim.time()).into());
    }
    Ok(())
}
