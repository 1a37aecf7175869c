//! `railfmu hunting`: the hunting limit-cycle branches followed down in
//! speed from several starting patterns, the nonlinear critical speed and
//! the bifurcation diagram (method in [`railfmu::dynamics::hunting`]).

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use super::plot::{self, Chart, Series};
use super::progress::Progress as Bar;
use railfmu::dynamics::hunting::{self, Branch, Cycle, Diagram, Options, Outcome, PatternKind, Progress};
use railfmu::dynamics::integrate::Tolerance;
use railfmu::dynamics::nonlinear::{NonlinearModel, linearise};
use railfmu::dynamics::stability::{self, BifurcationKind};
use railfmu::vehicle::{Assembly, ContactSpec, Description, ModelKind};
use std::path::PathBuf;

/// Arguments of `railfmu hunting`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = "\
How the branches are found: every starting pattern (--pattern) at every starting amplitude \
(--amplitude) is run at --to; starts that reach the same limit cycle are one branch (a start \
joins another once its periods repeat that one's cycle, and stops there). Each branch is \
followed down in steps of --step, each speed started from the state at which the run above \
first repeated its periods, so that it runs while the one above confirms its envelope (the \
speeds overlap on every core; the answer does not depend on the number of threads); a \
speed that derails is reported and the next one starts afresh. Where a branch dies, \
bisection narrows its fold to --resolution, each trial starting from the lowest living state; \
a speed that died after a jump from far above is run again from the final living state \
before it bounds the fold. The nonlinear critical speed is the lowest fold of all branches. \
A run counts as a limit cycle when four periods repeat within 0.2 % and its envelope drifts \
by less than 0.05 %/s over 4 s; as decayed only while its envelope falls and the central \
equilibrium is stable there; a run that does neither within --max-time is reported as \
undecided (and counted as alive). V_B is that of the model in use: the nonlinear \
model linearised about its central equilibrium (with profiles: the contact table at the \
centre, not the vehicle file's linear parameters).")]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Lowest speed of the search, m/s.
    #[arg(long)]
    pub from: f64,
    /// Highest speed, where every start is run, m/s.
    #[arg(long)]
    pub to: f64,
    /// Speed step of the continuation, m/s.
    #[arg(long, default_value_t = 2.0)]
    pub step: f64,
    /// Starting amplitude, m: the largest wheelset lateral displacement of
    /// each pattern (repeatable; default half and all of the flangeway
    /// clearance).
    #[arg(long, allow_hyphen_values = true)]
    pub amplitude: Vec<f64>,
    /// Starting pattern (repeatable; default all): leading (the leading
    /// wheelset alone), in-phase (every wheelset and frame), anti-phase (the
    /// bogies in opposite phase), mode (the least damped linear mode).
    #[arg(long, value_parser = ["leading", "in-phase", "anti-phase", "mode"])]
    pub pattern: Vec<String>,
    /// Width of the final bracket of each branch's fold, m/s.
    #[arg(long, default_value_t = 0.25)]
    pub resolution: f64,
    /// Longest run at one speed, s.
    #[arg(long, default_value_t = 30.0)]
    pub max_time: f64,
    /// Relative tolerance of the integrator (the absolute one is 1e-3 of it
    /// in the coordinates' and rates' units, times V/r0 for the wheelset spins).
    #[arg(long, default_value_t = 1e-6)]
    pub tolerance: f64,
    /// Cross-check by a slow ramp down in speed at this rate, m/s²: it starts
    /// on the critical branch about 10 m/s above the nonlinear critical speed
    /// and reports where the cycle collapses (a little lower: the decay takes time).
    #[arg(long)]
    pub ramp: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Bifurcation diagram (amplitude against speed, every branch), .png or .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// The checked options of the search.
fn options(args: &Args, mu: f64, clearance: f64) -> Result<Options, String> {
    let v_low = check_speed("--from", args.from)?;
    let v_high = check_speed("--to", args.to)?;
    if v_high <= v_low {
        return Err(format!("--to {v_high} must be above --from {v_low} (m/s)"));
    }
    if !(args.step.is_finite() && args.step > 0.0) {
        return Err(format!("--step {}: must be a speed step > 0 m/s", args.step));
    }
    for &a in &args.amplitude {
        if !(a.is_finite() && a != 0.0 && a.abs() < 0.1) {
            return Err(format!("--amplitude {a}: must be a displacement other than 0, below 0.1 m"));
        }
    }
    if !(args.resolution.is_finite() && args.resolution > 0.0) {
        return Err(format!("--resolution {}: must be > 0 m/s", args.resolution));
    }
    if !(args.max_time.is_finite() && args.max_time >= 0.1) {
        return Err(format!("--max-time {}: must be at least 0.1 s", args.max_time));
    }
    if !(args.tolerance.is_finite() && (1e-12..=1e-3).contains(&args.tolerance)) {
        return Err(format!("--tolerance {}: must be a relative tolerance from 1e-12 to 1e-3", args.tolerance));
    }
    if let Some(r) = args.ramp
        && !(r.is_finite() && r > 0.0)
    {
        return Err(format!("--ramp {r}: must be a deceleration > 0 m/s²"));
    }
    let amplitudes = if args.amplitude.is_empty() { vec![0.5 * clearance, clearance] } else { args.amplitude.clone() };
    let mut opts = Options::new(v_low, v_high, amplitudes);
    if !args.pattern.is_empty() {
        opts.patterns = args.pattern.iter().map(|p| p.parse::<PatternKind>()).collect::<Result<_, _>>()?;
    }
    opts.step = args.step;
    opts.mu = mu;
    opts.resolution = args.resolution;
    opts.settle.max_time = args.max_time;
    opts.tolerance = Tolerance { rel: args.tolerance, abs: args.tolerance * 1e-3 };
    Ok(opts)
}

/// Runs the command: the model, the linear references, the search with its
/// progress lines, the optional ramp cross-check, then the report.
pub fn run(args: &Args) -> CliResult {
    let desc = args.vehicle.load()?;
    let contact = nonlinear_contact(&desc)?;
    let asm = desc.assemble()?;
    let base = args.vehicle.base_dir();
    let model =
        super::table_cache::build(&desc, &base, |d| NonlinearModel::new(&asm, d.contact.as_ref().unwrap_or(&contact), &base), |m| Some(m))?;
    let clearance = model.flangeway_clearance(0);
    let opts = options(args, contact.mu, clearance)?;
    let refs = linear_references(&asm, &model, &opts);
    let started = std::time::Instant::now();
    let diagram = search(&asm, &model, &opts, args.json, started)?;
    let ramp = match (args.ramp, diagram.critical_branch, diagram.nonlinear_critical_speed) {
        (Some(rate), Some(b), Some(vnc)) => Some(ramp_check(&model, &diagram, b, vnc, rate, &opts)?),
        _ => None,
    };
    let elapsed = started.elapsed().as_secs_f64();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&json(&desc.name, &diagram, &opts, &refs, &ramp, elapsed))?);
    } else {
        print_text(&desc.name, &diagram, &opts, &refs, &ramp);
    }
    if let Some(p) = &args.plot {
        plot_diagram(p, &desc.name, &diagram, &opts, refs.hopf, clearance, &ramp)?;
        eprintln!("wrote {}", p.display());
    }
    Ok(())
}

/// The vehicle's `[contact]` table when it selects the nonlinear model;
/// otherwise an error saying how to select it.
fn nonlinear_contact(desc: &Description) -> Result<ContactSpec, String> {
    match &desc.contact {
        Some(c) if c.model == ModelKind::Nonlinear => Ok(c.clone()),
        _ => Err(format!(
            "{}: `railfmu hunting` needs the nonlinear model; set `[contact] model = \"nonlinear\"` in the vehicle file or give --nonlinear (now: {})",
            desc.name,
            if desc.contact.is_some() { "model = \"linear\"" } else { "no [contact] table" }
        )),
    }
}

/// The linear critical speeds the search is reported against.
struct LinearReferences {
    /// V_B of the model in use (the nonlinear model linearised at the centre).
    hopf: Option<linearise::Hopf>,
    /// V_B of the vehicle file's linear parameters.
    file: Option<stability::Bifurcation>,
}

/// Both V_B up to twice `--to`; the first is printed to the standard error.
fn linear_references(asm: &Assembly, model: &NonlinearModel, opts: &Options) -> LinearReferences {
    let hopf = linearise::hopf_speed(model, opts.mu, 0.5 * opts.v_low.min(10.0), 2.0 * opts.v_high, 1.0, 0.01);
    let linear = railfmu::dynamics::LinearModel::new(asm);
    let file = stability::critical_speeds(&linear, 2.0 * opts.v_high)
        .into_iter()
        .find(|b| b.destabilising && matches!(b.kind, BifurcationKind::Oscillatory));
    match &hopf {
        Some(h) => eprintln!("V_B = {:.2} m/s ({:.3} Hz): the nonlinear model linearised at the centre", h.speed, h.frequency_hz),
        None => eprintln!("the central equilibrium stays stable up to {:.0} m/s", 2.0 * opts.v_high),
    }
    LinearReferences { hopf, file }
}

/// The branch search, with a line per run and a progress bar (hidden with
/// `quiet`) on the standard error.
fn search(
    asm: &Assembly,
    model: &NonlinearModel,
    opts: &Options,
    quiet: bool,
    started: std::time::Instant,
) -> Result<Diagram, hunting::HuntingError> {
    let starts = opts.patterns.len() * opts.amplitudes.len();
    eprintln!(
        "{starts} starts ({} × amplitudes {} mm) at {:.2} m/s, down to {:.2} m/s",
        opts.patterns.iter().map(|p| p.name()).collect::<Vec<_>>().join(", "),
        opts.amplitudes.iter().map(|a| format!("{:.2}", a * 1e3)).collect::<Vec<_>>().join(", "),
        opts.v_high,
        opts.v_low
    );
    // The bar's total: every start at every grid speed (an upper bound for the
    // continuation; the bisections are added as they come).
    let levels = ((opts.v_high - opts.v_low) / opts.step + 1e-9).floor() as usize + 1;
    let bar = Bar::new("hunting", starts * levels, "runs", quiet);
    let runs = std::sync::atomic::AtomicUsize::new(0);
    let report = |p: Progress| {
        let Progress::Run { branch, start, cycle: c, refine, joins } = p;
        let el = started.elapsed().as_secs_f64();
        let what = if refine { "bisection" } else { "" };
        let line = match joins {
            // Stopped once its periods repeated the other start's cycle.
            Some(j) => format!(
                "reaches the cycle of start {} (largest amplitude {:.3} mm, {:.3} Hz) after {:.1} s and joins it",
                j + 1,
                c.amplitudes.iter().copied().fold(0.0, f64::max) * 1e3,
                c.frequency_hz,
                c.time
            ),
            None => describe(c),
        };
        bar.println(format!("[{el:6.1} s] start {:>2} ({:<10}) {what:>9} {:7.2} m/s: {line}", branch + 1, start.name(), c.speed));
        let done = runs.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        if done > starts * levels {
            bar.set_total(done + 1);
        }
        bar.set(done);
        bar.message(format!("V = {:.2} m/s", c.speed));
    };
    let diagram = hunting::search(asm, model, opts, &report)?;
    bar.finish();
    Ok(diagram)
}

/// How a run that left the model ended: `derails: t = … s: reason`.
fn stopped(c: &Cycle) -> String {
    let reason = c.reason.as_ref().map(|r| r.to_string()).unwrap_or_default();
    format!("{}: {reason}", c.outcome.describe())
}

/// One line about a run.
fn describe(c: &Cycle) -> String {
    match c.outcome {
        Outcome::Settled | Outcome::Undecided => {
            let repeat = if c.multiplicity > 1 { format!(", repeats every {} periods", c.multiplicity) } else { String::new() };
            format!(
                "{} {:.3} mm at {:.3} Hz{repeat}, envelope {:+.3} 1/s, after {:.1} s",
                c.outcome.describe(),
                c.amplitude * 1e3,
                c.frequency_hz,
                c.growth_rate,
                c.time
            )
        }
        Outcome::Decayed => format!("decayed ({:.3} mm, envelope {:+.3} 1/s) after {:.1} s", c.amplitude * 1e3, c.growth_rate, c.time),
        Outcome::Derailed | Outcome::Failed => stopped(c),
    }
}

/// A ramp cross-check of the critical branch: (rate, start speed, collapse speed, (speed, amplitude mm) trace).
type RampCheck = (f64, f64, Option<f64>, Vec<(f64, f64)>);

fn ramp_check(
    model: &NonlinearModel,
    d: &Diagram,
    branch: usize,
    vnc: f64,
    rate: f64,
    opts: &Options,
) -> Result<RampCheck, hunting::HuntingError> {
    let start = d.branches[branch]
        .runs()
        .into_iter()
        .filter(|c| c.outcome.alive())
        .min_by(|a, b| (a.speed - vnc - 10.0).abs().total_cmp(&(b.speed - vnc - 10.0).abs()))
        .expect("the critical branch lives above its fold")
        .clone();
    let v_end = (vnc - 10.0).max(0.5 * vnc);
    eprintln!("ramp from {:.2} to {v_end:.2} m/s at {rate} m/s² ...", start.speed);
    let observed = d.watch.index[start.observed];
    let mut x = start.state.clone();
    let r = hunting::ramp(model, start.speed, v_end, rate, opts.mu, observed, &mut x, opts.settle.sample_step, opts.tolerance)?;
    Ok((rate, start.speed, r.collapse_speed, r.periods.iter().map(|p| (p.speed, p.amplitude * 1e3)).collect()))
}

fn bodies(d: &Diagram, b: &Branch, share: f64) -> Vec<String> {
    b.lowest_alive().map(|c| d.watch.hunting(&c.amplitudes, share)).unwrap_or_default()
}

/// The `--json` report.
fn json(name: &str, d: &Diagram, opts: &Options, refs: &LinearReferences, ramp: &Option<RampCheck>, elapsed: f64) -> serde_json::Value {
    let (hopf, vb_file) = (refs.hopf, refs.file.as_ref());
    let run = |c: &Cycle| {
        let amps: serde_json::Map<String, serde_json::Value> =
            d.watch.names.iter().cloned().zip(c.amplitudes.iter().map(|a| serde_json::json!(a))).collect();
        serde_json::json!({"speed": c.speed, "outcome": c.outcome, "amplitude": c.amplitude,
            "observed": d.watch.names.get(c.observed), "frequency_hz": c.frequency_hz, "growth_rate": finite(c.growth_rate),
            "multiplicity": c.multiplicity, "time": c.time, "reason": c.reason.as_ref().map(|r| r.to_string()), "amplitudes": amps})
    };
    let branches: Vec<serde_json::Value> = d
        .branches
        .iter()
        .map(|b| {
            serde_json::json!({"start": b.start.name(), "amplitude0": b.amplitude0, "joins": b.duplicate_of.map(|i| i + 1), "joins_at": b.merged_at,
                "hunting": bodies(d, b, opts.hunting_share), "critical_speed": b.critical_speed(),
                "fold": b.fold.map(|(alive, dead)| serde_json::json!({"alive": alive, "decayed": dead})),
                "lowest_alive": b.lowest_alive().map(|c| c.speed), "alive_at_low": b.alive_at_low,
                "points": b.points.iter().map(run).collect::<Vec<_>>(),
                "refinement": b.refinement.iter().map(run).collect::<Vec<_>>()})
        })
        .collect();
    serde_json::json!({
        "vehicle": name,
        "linear_critical_speed": hopf.map(|h| h.speed),
        "linear_frequency_hz": hopf.map(|h| h.frequency_hz),
        "linear_critical_speed_of_file_parameters": vb_file.map(|b| b.speed),
        "nonlinear_critical_speed": d.nonlinear_critical_speed,
        "critical_branch": d.critical_branch.map(|i| i + 1),
        "alive_below_from": d.alive_below,
        "from": opts.v_low, "to": opts.v_high, "step": opts.step, "resolution": opts.resolution, "tolerance": opts.tolerance.rel,
        "amplitudes": opts.amplitudes, "patterns": opts.patterns.iter().map(|p| p.name()).collect::<Vec<_>>(),
        "branches": branches,
        "ramp": ramp.as_ref().map(|(rate, from, collapse, _)| serde_json::json!({"rate": rate, "from": from, "collapse_speed": collapse})),
        "run_time": elapsed,
    })
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// The text report on the standard output.
fn print_text(name: &str, d: &Diagram, opts: &Options, refs: &LinearReferences, ramp: &Option<RampCheck>) {
    let (hopf, vb_file) = (refs.hopf, refs.file.as_ref());
    match hopf {
        Some(h) => println!("{name}: V_B = {:.2} m/s, {:.3} Hz (the nonlinear model linearised at the centre)", h.speed, h.frequency_hz),
        None => println!("{name}: the central equilibrium stays stable up to {:.0} m/s", 2.0 * opts.v_high),
    }
    if let Some(b) = vb_file {
        println!("  (the vehicle file's linear parameters give V_B = {:.2} m/s)", b.speed);
    }
    for (i, b) in d.branches.iter().enumerate() {
        print!("start {} ({}, {:.2} mm): ", i + 1, b.start.describe(), b.amplitude0 * 1e3);
        if let (Some(j), Some(v)) = (b.duplicate_of, b.merged_at) {
            println!("reaches the limit cycle of start {} at {v:.2} m/s and follows it from there", j + 1);
            continue;
        }
        if !b.lives() {
            println!("no limit cycle");
        } else {
            println!("branch of {}", bodies(d, b, opts.hunting_share).join(", "));
        }
        println!("  {:>9}  {:>12}  {:>9}  {:>12}  state", "speed m/s", "amplitude mm", "freq Hz", "envelope 1/s");
        for c in b.runs() {
            let rate = if c.growth_rate.is_finite() { format!("{:+.3}", c.growth_rate) } else { "–".into() };
            let state = match c.outcome {
                Outcome::Derailed | Outcome::Failed => stopped(c),
                o => o.describe().to_string(),
            };
            println!("  {:>9.2}  {:>12.3}  {:>9.3}  {:>12}  {state}", c.speed, c.amplitude * 1e3, c.frequency_hz, rate);
        }
        match (b.fold, b.alive_at_low) {
            (Some((alive, dead)), _) => println!("  dies between {dead:.2} and {alive:.2} m/s"),
            (None, true) => println!("  alive down to {:.2} m/s", opts.v_low),
            _ => {}
        }
    }
    match (d.nonlinear_critical_speed, d.critical_branch) {
        (Some(v), Some(i)) => {
            let b = &d.branches[i];
            let below = hopf.map(|h| format!("; {:.2} m/s below V_B", h.speed - v)).unwrap_or_default();
            println!(
                "nonlinear critical speed: {v:.2} m/s (start {}, {}: {}{below})",
                i + 1,
                b.start.describe(),
                bodies(d, b, opts.hunting_share).join(", ")
            );
        }
        _ if d.alive_below => println!("nonlinear critical speed: below {} m/s (a branch lives down to --from)", opts.v_low),
        _ => println!("nonlinear critical speed: not found (no start reached a limit cycle)"),
    }
    if let Some((rate, from, collapse, _)) = ramp {
        match collapse {
            Some(v) => println!("ramp cross-check: from {from:.2} m/s down at {rate} m/s² the cycle collapses at {v:.2} m/s"),
            None => println!("ramp cross-check: from {from:.2} m/s down at {rate} m/s² the cycle did not collapse"),
        }
    }
}

fn plot_diagram(
    path: &std::path::Path,
    name: &str,
    d: &Diagram,
    opts: &Options,
    hopf: Option<linearise::Hopf>,
    clearance: f64,
    ramp: &Option<RampCheck>,
) -> Result<(), String> {
    let largest = |c: &Cycle| c.amplitudes.iter().copied().fold(0.0, f64::max) * 1e3;
    let top = d.branches.iter().flat_map(|b| b.runs()).filter(|c| c.outcome.alive()).map(largest).fold(clearance * 1e3, f64::max) * 1.3;
    let mut series = vec![Series {
        name: format!("flangeway clearance {:.1} mm", clearance * 1e3),
        points: vec![(opts.v_low, clearance * 1e3), (opts.v_high, clearance * 1e3)],
        markers: false,
    }];
    if let Some((rate, _, _, trace)) = ramp {
        series.push(Series { name: format!("ramp down at {rate} m/s²"), points: trace.clone(), markers: false });
    }
    for (i, b) in d.living() {
        let mut alive: Vec<(f64, f64)> = b.runs().into_iter().filter(|c| c.outcome.alive()).map(|c| (c.speed, largest(c))).collect();
        alive.sort_by(|a, b| a.0.total_cmp(&b.0));
        // The starts that joined this branch on the way down (directly or through another).
        let root = |mut j: usize| {
            while let Some(k) = d.branches[j].duplicate_of {
                j = k;
            }
            j
        };
        let joined = (0..d.branches.len()).filter(|&j| j != i && root(j) == i).count();
        let with = if joined == 0 { String::new() } else { format!(" +{joined}") };
        // The watched coordinates are the lateral ones: name the bodies.
        let who: Vec<String> = bodies(d, b, opts.hunting_share).iter().map(|n| n.trim_end_matches(".y").to_string()).collect();
        let label = format!("start {} ({}){with}: {}", i + 1, b.start.name(), who.join(" "));
        series.push(Series { name: label, points: alive.clone(), markers: false });
        series.push(Series { name: String::new(), points: alive, markers: true });
    }
    let dead: Vec<(f64, f64)> =
        d.branches.iter().flat_map(|b| b.runs()).filter(|c| c.outcome == Outcome::Decayed).map(|c| (c.speed, 0.0)).collect();
    if !dead.is_empty() {
        series.push(Series { name: "decayed".into(), points: dead, markers: true });
    }
    let derailed: Vec<(f64, f64)> = d
        .branches
        .iter()
        .flat_map(|b| b.runs())
        .filter(|c| matches!(c.outcome, Outcome::Derailed | Outcome::Failed))
        .map(|c| (c.speed, clearance * 1e3))
        .collect();
    if !derailed.is_empty() {
        series.push(Series { name: "derails (drawn at the clearance)".into(), points: derailed, markers: true });
    }
    if let Some(h) = hopf {
        series.push(Series { name: format!("V_B = {:.1} m/s", h.speed), points: vec![(h.speed, 0.0), (h.speed, top)], markers: false });
    }
    if let Some(v) = d.nonlinear_critical_speed {
        series.push(Series { name: format!("nonlinear critical speed {v:.1} m/s"), points: vec![(v, 0.0), (v, top)], markers: false });
    }
    let chart = Chart {
        title: format!("{name}: hunting branches"),
        x_label: "speed V (m/s)".into(),
        y_label: "largest lateral amplitude (mm)".into(),
        series,
    };
    // The legend beside the chart: the branch labels (the bodies that hunt) are long.
    plot::write_figure(
        path,
        &plot::Figure {
            charts: vec![plot::LineChart::from(&chart)],
            legend: plot::Legend::Side,
            legend_title: "branches (+N: starts that join it): bodies that hunt".into(),
        },
    )
}
