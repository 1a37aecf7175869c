//! `railfmu hunting`: the hunting limit cycle followed down in speed, the
//! nonlinear critical speed and the bifurcation diagram (method in
//! [`railfmu::dynamics::hunting`]).

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use super::plot::{self, Chart, Series};
use railfmu::dynamics::hunting::{self, Cycle, Options, Outcome, Progress};
use railfmu::dynamics::nonlinear::NonlinearModel;
use railfmu::dynamics::stability::{self, BifurcationKind};
use railfmu::vehicle::{Assembly, ModelKind};
use std::path::PathBuf;

/// Arguments of `railfmu hunting`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Lowest speed of the continuation, m/s.
    #[arg(long)]
    pub from: f64,
    /// Highest speed, where the run starts from a disturbance, m/s.
    #[arg(long)]
    pub to: f64,
    /// Speed step of the continuation, m/s.
    #[arg(long, default_value_t = 2.0)]
    pub step: f64,
    /// Initial lateral displacement of the leading wheelset at --to, m
    /// (above a subcritical bifurcation it must exceed the unstable cycle).
    #[arg(long, default_value_t = 6e-3, allow_hyphen_values = true)]
    pub amplitude: f64,
    /// Width of the final bracket of the nonlinear critical speed, m/s.
    #[arg(long, default_value_t = 0.25)]
    pub resolution: f64,
    /// Longest run at one speed, s.
    #[arg(long, default_value_t = 30.0)]
    pub max_time: f64,
    /// Cross-check by a slow ramp down in speed at this rate, m/s²: it starts
    /// on the branch about 10 m/s above the nonlinear critical speed and
    /// reports where the cycle collapses (a little lower: the decay takes time).
    #[arg(long)]
    pub ramp: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Bifurcation diagram (amplitude against speed), .png or .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

fn outcome_word(c: &Cycle) -> String {
    match c.outcome {
        Outcome::Settled if c.multiplicity > 1 => format!("limit cycle, repeats every {} periods", c.multiplicity),
        Outcome::Settled => "limit cycle".into(),
        Outcome::Unsettled => "oscillating, not settled".into(),
        Outcome::Decayed => "decayed".into(),
    }
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    let desc = args.vehicle.load()?;
    let contact = match &desc.contact {
        Some(c) if c.model == ModelKind::Nonlinear => c.clone(),
        _ => {
            return Err(format!(
                "{}: `railfmu hunting` needs the nonlinear model; set `[contact] model = \"nonlinear\"` in the vehicle file (now: {})",
                desc.name,
                if desc.contact.is_some() { "model = \"linear\"" } else { "no [contact] table" }
            )
            .into());
        }
    };
    let v_low = check_speed("--from", args.from)?;
    let v_high = check_speed("--to", args.to)?;
    if v_high <= v_low {
        return Err(format!("--to {v_high} must be above --from {v_low} (m/s)").into());
    }
    if !(args.step.is_finite() && args.step > 0.0) {
        return Err(format!("--step {}: must be a speed step > 0 m/s", args.step).into());
    }
    if !(args.amplitude.is_finite() && args.amplitude != 0.0) {
        return Err(format!("--amplitude {}: must be a displacement other than 0 m", args.amplitude).into());
    }
    if !(args.resolution.is_finite() && args.resolution > 0.0) {
        return Err(format!("--resolution {}: must be > 0 m/s", args.resolution).into());
    }
    if !(args.max_time.is_finite() && args.max_time >= 0.1) {
        return Err(format!("--max-time {}: must be at least 0.1 s", args.max_time).into());
    }
    let asm = Assembly::new(&desc)?;
    let model = NonlinearModel::new(&asm, &contact, &args.vehicle.base_dir())?;

    // The linear bifurcation speed of the same vehicle, for comparison.
    let linear = railfmu::dynamics::LinearModel::new(&asm);
    let vb = stability::critical_speeds(&linear, 2.0 * v_high)
        .into_iter()
        .find(|b| b.destabilising && matches!(b.kind, BifurcationKind::Oscillatory));
    match &vb {
        Some(b) => eprintln!("linear critical speed V_B = {:.2} m/s ({:.3} Hz)", b.speed, b.mode.frequency_hz()),
        None => eprintln!("no linear oscillatory instability up to {:.0} m/s", 2.0 * v_high),
    }
    let profiles = contact.wheel.is_some();
    if profiles {
        eprintln!(
            "note: V_B comes from the wheelsets' linearised parameters (r0, lambda, delta0, epsilon), not from the wheel and rail profiles"
        );
    }

    let mut opts = Options::new(v_low, v_high, asm.wheelsets[0].iy);
    opts.step = args.step;
    opts.amplitude0 = args.amplitude;
    opts.mu = contact.mu;
    opts.resolution = args.resolution;
    opts.settle.max_time = args.max_time;
    let started = std::time::Instant::now();
    let mut report = |p: Progress| {
        let el = started.elapsed().as_secs_f64();
        match p {
            Progress::Point(c) => eprintln!(
                "[{el:6.1} s] {:7.2} m/s: {:.3} mm, {:.3} Hz, {} after {:.1} s",
                c.speed,
                c.amplitude * 1e3,
                c.frequency_hz,
                outcome_word(c),
                c.time
            ),
            Progress::Refine(c, (hi, lo)) => {
                eprintln!("[{el:6.1} s] bisection {:7.2} m/s: {}; bracket {lo:.2}–{hi:.2} m/s", c.speed, outcome_word(c))
            }
        }
    };
    let branch = hunting::continuation(&model, &opts, &mut report)?;

    if let Some(r) = args.ramp
        && !(r.is_finite() && r > 0.0)
    {
        return Err(format!("--ramp {r}: must be a deceleration > 0 m/s²").into());
    }
    let ramp = match (args.ramp, branch.nonlinear_critical_speed) {
        (Some(rate), Some(vnc)) => {
            let start = branch
                .points
                .iter()
                .filter(|c| c.survives())
                .min_by(|a, b| (a.speed - vnc - 10.0).abs().total_cmp(&(b.speed - vnc - 10.0).abs()))
                .expect("a surviving point above the critical speed");
            let v_end = (vnc - 10.0).max(0.5 * vnc);
            eprintln!("ramp from {:.2} to {v_end:.2} m/s at {rate} m/s² ...", start.speed);
            let mut x = start.state.clone();
            let r =
                hunting::ramp(&model, start.speed, v_end, rate, opts.mu, opts.observed, &mut x, opts.settle.sample_step, opts.tolerance)?;
            let trace: Vec<(f64, f64)> = r.periods.iter().map(|p| (p.speed, p.amplitude * 1e3)).collect();
            Some((rate, start.speed, r.collapse_speed, trace))
        }
        _ => None,
    };
    let row = |c: &Cycle| {
        serde_json::json!({"speed": c.speed, "amplitude": c.amplitude, "frequency_hz": c.frequency_hz,
            "converged": c.outcome == Outcome::Settled, "decayed": c.outcome == Outcome::Decayed,
            "multiplicity": c.multiplicity})
    };
    let vnc = branch.nonlinear_critical_speed;
    if args.json {
        let j = serde_json::json!({
            "vehicle": desc.name,
            "linear_critical_speed": vb.as_ref().map(|b| b.speed),
            "linear_frequency_hz": vb.as_ref().map(|b| b.mode.frequency_hz()),
            "nonlinear_critical_speed": vnc,
            "bracket": branch.bracket.map(|(hi, lo)| [lo, hi]),
            "branch": branch.points.iter().map(row).collect::<Vec<_>>(),
            "refinement": branch.refinement.iter().map(row).collect::<Vec<_>>(),
            "ramp": ramp.as_ref().map(|(rate, from, collapse, _)| serde_json::json!({"rate": rate, "from": from, "collapse_speed": collapse})),
        });
        println!("{}", serde_json::to_string_pretty(&j)?);
    } else {
        match &vb {
            Some(b) => println!("{}: linear critical speed V_B = {:.2} m/s, {:.3} Hz", desc.name, b.speed, b.mode.frequency_hz()),
            None => println!("{}: no linear oscillatory instability up to {:.0} m/s", desc.name, 2.0 * v_high),
        }
        println!("{:>10}  {:>14}  {:>12}  state", "speed m/s", "amplitude mm", "frequency Hz");
        for c in &branch.points {
            println!("{:>10.2}  {:>14.3}  {:>12.3}  {}", c.speed, c.amplitude * 1e3, c.frequency_hz, outcome_word(c));
        }
        match (vnc, branch.bracket) {
            (Some(v), Some((hi, lo))) => {
                let below = vb.as_ref().map(|b| format!("; {:.2} m/s below V_B", b.speed - v)).unwrap_or_default();
                println!("nonlinear critical speed: {v:.2} m/s (limit cycle at {hi:.2}, decay at {lo:.2} m/s{below})");
            }
            _ if branch.points.last().is_some_and(|c| c.survives()) => {
                println!("nonlinear critical speed: below {v_low} m/s (the limit cycle survives down to --from)")
            }
            _ => println!("nonlinear critical speed: not found (no oscillation survived at --to {v_high} m/s)"),
        }
        if let Some((rate, from, collapse, _)) = &ramp {
            match collapse {
                Some(v) => println!("ramp cross-check: from {from:.2} m/s down at {rate} m/s² the cycle collapses at {v:.2} m/s"),
                None => println!("ramp cross-check: from {from:.2} m/s down at {rate} m/s² the cycle did not collapse"),
            }
        }
    }
    if let Some(p) = &args.plot {
        let alive: Vec<(f64, f64)> =
            branch.points.iter().chain(&branch.refinement).filter(|c| c.survives()).map(|c| (c.speed, c.amplitude * 1e3)).collect();
        let mut alive_sorted = alive.clone();
        alive_sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        let dead: Vec<(f64, f64)> =
            branch.points.iter().chain(&branch.refinement).filter(|c| !c.survives()).map(|c| (c.speed, 0.0)).collect();
        // The marker lines run above the branch to leave room for the legend.
        let top = 1.4 * alive.iter().map(|p| p.1).fold(0.0f64, f64::max).max(1e-3);
        let unsettled: Vec<(f64, f64)> = branch
            .points
            .iter()
            .chain(&branch.refinement)
            .filter(|c| c.outcome == Outcome::Unsettled)
            .map(|c| (c.speed, c.amplitude * 1e3))
            .collect();
        let mut series = Vec::new();
        // The flange line first, so that the branch is drawn over it.
        if !profiles {
            let x0 = branch.points.iter().chain(&branch.refinement).map(|c| c.speed).fold(v_high, f64::min);
            let x0 = ramp.as_ref().and_then(|r| r.3.last()).map_or(x0, |p| x0.min(p.0));
            let c = contact.flange_clearance * 1e3;
            series.push(Series { name: format!("flange clearance {c:.1} mm"), points: vec![(x0, c), (v_high, c)], markers: false });
        }
        if let Some((rate, _, _, trace)) = &ramp {
            series.push(Series { name: format!("ramp down at {rate} m/s²"), points: trace.clone(), markers: false });
        }
        series.push(Series { name: "stable limit cycle".into(), points: alive_sorted.clone(), markers: false });
        series.push(Series { name: String::new(), points: alive_sorted, markers: true });
        series.push(Series { name: "decayed (stable equilibrium)".into(), points: dead, markers: true });
        if !unsettled.is_empty() {
            series.push(Series { name: format!("not settled in {} s (envelope)", args.max_time), points: unsettled, markers: true });
        }
        if let Some(b) = &vb {
            let of = if profiles { " (linearised parameters)" } else { "" };
            series.push(Series {
                name: format!("linear V_B = {:.1} m/s{of}", b.speed),
                points: vec![(b.speed, 0.0), (b.speed, top)],
                markers: false,
            });
        }
        if let Some(v) = vnc {
            series.push(Series { name: format!("nonlinear critical speed {v:.1} m/s"), points: vec![(v, 0.0), (v, top)], markers: false });
        }
        let chart = Chart {
            title: format!("{}: hunting bifurcation diagram", desc.name),
            x_label: "speed V (m/s)".into(),
            y_label: "leading wheelset lateral amplitude (mm)".into(),
            series,
        };
        plot::write(p, &[chart])?;
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}
