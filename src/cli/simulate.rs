//! `railfmu simulate`: a time run of the vehicle (linear or nonlinear, as
//! its file says) on a track, written as CSV and optionally plotted. The
//! track is `--track FILE`, else the curve entry of `--radius`, else the
//! vehicle file's `[track]`, else straight, perfect track. The CSV
//! has a column for every output, the lateral accelerations `….ay`
//! (ÿ + V²κ − g·φ0) among them, and the speed V.
//!
//! The speed may change during the run (`--ramp`, `--speed-profile`): it is
//! the FMU's input V, set at every communication point and held over the
//! step that follows, exactly as a co-simulation master drives the FMU
//! (set V(tₖ), read the outputs, step from tₖ).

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
    /// Forward speed, m/s (default: the vehicle's); with --ramp the speed at t = 0.
    #[arg(long)]
    pub speed: Option<f64>,
    /// Speed ramp, m/s² (negative: slowing down): V(t) = V0 + A·t from the
    /// start speed V0 (--speed or the vehicle's). The speed at --stop-time
    /// must lie in the allowed range.
    #[arg(long, value_name = "A", allow_hyphen_values = true, conflicts_with = "speed_profile")]
    pub ramp: Option<f64>,
    /// Speed history: a CSV file of `time,speed` rows (s, m/s), an optional
    /// `time,speed` header first, times increasing from at most 0 to at
    /// least --stop-time, linearly interpolated.
    #[arg(long, value_name = "FILE", conflicts_with = "speed")]
    pub speed_profile: Option<PathBuf>,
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
    /// Output columns to write, comma-separated names or patterns with `*`
    /// (e.g. --outputs 'wheelset[*].y,body.ay'); `time`, `s` and `V` are
    /// always written. Default: every output. A pattern that matches no
    /// output is refused (`railfmu model-description VEHICLE` lists them).
    #[arg(long, value_name = "PATTERNS")]
    pub outputs: Option<String>,
    /// CSV output file (default: standard output).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Plot of the wheelset displacements, the bodies' lateral accelerations
    /// (and Y/Q for the nonlinear model), .png or .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Which outputs `--outputs` selects: each comma-separated pattern (`*`
/// matches any run of characters, everything else itself) must match at
/// least one output name.
fn select_outputs(all: &[(String, u32)], patterns: &str) -> Result<Vec<bool>, String> {
    let mut chosen = vec![false; all.len()];
    for p in patterns.split(',').map(str::trim) {
        if p.is_empty() {
            return Err(format!(
                "--outputs '{patterns}': an empty pattern (expected names or patterns such as 'wheelset[*].y', comma-separated)"
            ));
        }
        let mut any = false;
        for (c, (name, _)) in chosen.iter_mut().zip(all) {
            if glob_match(p, name) {
                *c = true;
                any = true;
            }
        }
        if !any {
            return Err(format!(
                "--outputs: '{p}' matches no output of this vehicle (`railfmu model-description VEHICLE` lists them; `*` matches any text)"
            ));
        }
    }
    Ok(chosen)
}

/// `*`-only wildcard match of the whole name.
fn glob_match(pattern: &str, name: &str) -> bool {
    let parts: Vec<&str> = pattern.split('*').collect();
    if parts.len() == 1 {
        return pattern == name;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !name.starts_with(first) || name.len() < first.len() + last.len() || !name.ends_with(last) {
        return false;
    }
    let mut rest = &name[first.len()..name.len() - last.len()];
    for mid in &parts[1..parts.len() - 1] {
        match rest.find(mid) {
            Some(i) => rest = &rest[i + mid.len()..],
            None => return false,
        }
    }
    true
}

/// The outputs `--plot` draws: wheelset displacements, the bodies' lateral
/// accelerations and the wheels' Y/Q.
fn plotted(name: &str) -> bool {
    (name.starts_with("wheelset[") && (name.ends_with("].y") || name.ends_with(".YQ")))
        || (name.ends_with(".ay") && !name.starts_with("wheelset["))
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    let desc = args.vehicle.load()?;
    if !(args.stop_time.is_finite() && args.stop_time > 0.0 && args.step > 0.0 && args.step <= args.stop_time) {
        return Err("--stop-time must be > 0 and 0 < --step <= --stop-time (s)".into());
    }
    // The last communication point (--stop-time rounded to whole steps):
    // the speed history must reach it.
    let n = (args.stop_time / args.step).round() as usize;
    let t_end = (n as f64 * args.step).max(args.stop_time);
    let history = match (&args.speed_profile, args.ramp) {
        (Some(p), _) => SpeedHistory::Profile(read_profile(p, t_end)?),
        (None, Some(a)) => {
            let v0 = check_speed("--speed", args.speed.unwrap_or(desc.speed))?;
            if !a.is_finite() {
                return Err(format!("--ramp {a}: must be a finite acceleration in m/s²").into());
            }
            check_speed(&format!("--ramp {a}: the speed at the end of the run (--stop-time, {t_end} s),"), v0 + a * t_end)?;
            SpeedHistory::Ramp { v0, a }
        }
        (None, None) => SpeedHistory::Constant(check_speed("--speed", args.speed.unwrap_or(desc.speed))?),
    };
    let speed = history.at(0.0);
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
    let base = args.vehicle.base_dir();
    let mut sim = super::table_cache::build(&desc, &base, |d| Simulation::new_in(d.clone(), &base), |s| s.nonlinear_model())?;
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
    let all: Vec<(String, u32)> =
        sim.variables().iter().filter(|v| v.causality == Causality::Output).map(|v| (v.name.clone(), v.vr)).collect();
    let written = match &args.outputs {
        Some(patterns) => select_outputs(&all, patterns)?,
        None => vec![true; all.len()],
    };
    // What is read at every step: the written columns and, with --plot,
    // the plotted ones (the plot shows its series whatever the CSV holds).
    let outputs: Vec<(String, u32, bool)> = all
        .into_iter()
        .zip(written)
        .filter(|((name, _), w)| *w || (args.plot.is_some() && plotted(name)))
        .map(|((name, vr), w)| (name, vr, w))
        .collect();
    let v_ref = sim.vr("V").ok_or("the simulation has no input V")?;
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let record = |sim: &mut Simulation, rows: &mut Vec<Vec<f64>>| -> CliResult {
        let mut r = vec![sim.time(), sim.distance(), sim.value(v_ref)?];
        for (_, vr, _) in &outputs {
            r.push(sim.value(*vr)?);
        }
        rows.push(r);
        Ok(())
    };
    record(&mut sim, &mut rows)?;
    // A bar on a terminal only (with the estimate of the time left).
    let bar = super::progress::Progress::new("simulate", n, "steps", false);
    let mut ended = None;
    for k in 0..n {
        // From the model's own time, as the FMU steps (its sum of steps).
        match sim.do_step(sim.time(), args.step)? {
            StepOutcome::Completed => {
                // The input of the next step, set before the outputs are read.
                if !matches!(history, SpeedHistory::Constant(_)) {
                    sim.set_real(v_ref, history.at((k + 1) as f64 * args.step))?;
                }
                record(&mut sim, &mut rows)?
            }
            StepOutcome::Terminated(reason) => {
                ended = Some(reason);
                break;
            }
        }
        if (k + 1) % (n / 200).max(1) == 0 {
            bar.set(k + 1);
            bar.message(format!("t = {:.3} s", sim.time()));
        }
    }
    bar.finish();
    let mut out: Box<dyn Write> = match &args.output {
        Some(p) => Box::new(std::io::BufWriter::new(std::fs::File::create(p).map_err(|e| format!("cannot write {}: {e}", p.display()))?)),
        None => Box::new(std::io::stdout().lock()),
    };
    let header: Vec<&str> = ["time", "s", "V"].into_iter().chain(outputs.iter().map(|(n, _, _)| n.as_str())).collect();
    // The columns of the CSV: time, s, V and the written outputs.
    let columns: Vec<usize> = (0..3).chain(outputs.iter().enumerate().filter(|(_, o)| o.2).map(|(j, _)| j + 3)).collect();
    let names: Vec<&str> = columns.iter().map(|&j| header[j]).collect();
    writeln!(out, "{}", names.join(","))?;
    // The same `{:e}` text as formatting each number, through one reused buffer.
    let mut row = railfmu::simulation::csv::RowWriter::default();
    let mut picked = Vec::with_capacity(columns.len());
    for r in &rows {
        if columns.len() == r.len() {
            row.write(&mut out, r)?;
        } else {
            picked.clear();
            picked.extend(columns.iter().map(|&j| r[j]));
            row.write(&mut out, &picked)?;
        }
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
            title: format!("{}: {}", sim.description().name, history.label()),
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

/// The speed V over the run.
enum SpeedHistory {
    /// Constant, m/s.
    Constant(f64),
    /// V0 + A·t (m/s, m/s²).
    Ramp { v0: f64, a: f64 },
    /// Points (time s, speed m/s), times increasing, linearly interpolated.
    Profile(Vec<(f64, f64)>),
}

impl SpeedHistory {
    /// The speed at time `t` (s).
    fn at(&self, t: f64) -> f64 {
        match self {
            SpeedHistory::Constant(v) => *v,
            SpeedHistory::Ramp { v0, a } => v0 + a * t,
            SpeedHistory::Profile(p) => {
                let k = p.partition_point(|q| q.0 <= t).clamp(1, p.len() - 1);
                let ((t0, v0), (t1, v1)) = (p[k - 1], p[k]);
                v0 + (v1 - v0) * ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
            }
        }
    }

    /// For the plot's title.
    fn label(&self) -> String {
        match self {
            SpeedHistory::Constant(v) => format!("V = {v} m/s"),
            SpeedHistory::Ramp { v0, a } => format!("V = {v0} m/s + {a} m/s² · t"),
            SpeedHistory::Profile(_) => "V from the speed profile".into(),
        }
    }
}

/// Largest speed-profile file read, bytes.
pub const MAX_PROFILE_BYTES: u64 = 8 << 20;
/// Most rows of a speed profile.
pub const MAX_PROFILE_ROWS: usize = 200_000;

/// Reads a `--speed-profile` CSV: `time,speed` rows (s, m/s), an optional
/// header `time,speed`, blank lines and `#` comments ignored. Times increase
/// strictly, the first at most 0 and the last at least `stop_time` (the
/// run's last communication point); every
/// speed lies in the allowed range. An error names the file and the line.
fn read_profile(path: &std::path::Path, stop_time: f64) -> Result<Vec<(f64, f64)>, String> {
    use std::io::Read;
    let name = format!("--speed-profile {}", path.display());
    // Only a regular file: a FIFO or device could block or never end.
    let meta = std::fs::metadata(path).map_err(|e| format!("{name}: {e}"))?;
    if !meta.is_file() {
        return Err(format!("{name}: not a regular file"));
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .map_err(|e| format!("{name}: {e}"))?
        .take(MAX_PROFILE_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(|e| format!("{name}: {e} (a UTF-8 text file of time,speed rows is expected)"))?;
    if text.len() as u64 > MAX_PROFILE_BYTES {
        return Err(format!("{name}: larger than {MAX_PROFILE_BYTES} bytes (MAX_PROFILE_BYTES)"));
    }
    let mut points: Vec<(f64, f64)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let at = |m: String| format!("{name} line {}: {m}", i + 1);
        let line = line.trim().trim_start_matches('\u{feff}');
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if points.is_empty() && fields.first().is_some_and(|f| f.parse::<f64>().is_err()) {
            if fields.len() == 2 && fields[0].eq_ignore_ascii_case("time") && fields[1].eq_ignore_ascii_case("speed") {
                continue;
            }
            return Err(at(format!("'{line}': expected the header time,speed or a row of two numbers time,speed (s, m/s)")));
        }
        if fields.len() != 2 {
            return Err(at(format!("'{line}': expected two fields time,speed (s, m/s), found {}", fields.len())));
        }
        let num = |f: &str, what: &str| -> Result<f64, String> {
            match f.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(at(format!("{what} '{f}' is not a finite number"))),
            }
        };
        let (t, v) = (num(fields[0], "time")?, num(fields[1], "speed")?);
        check_speed("speed", v).map_err(at)?;
        if let Some(&(tp, _)) = points.last()
            && t <= tp
        {
            return Err(at(format!("time {t} s does not increase (the row before has {tp} s)")));
        }
        if points.len() == MAX_PROFILE_ROWS {
            return Err(at(format!("more than {MAX_PROFILE_ROWS} rows (MAX_PROFILE_ROWS)")));
        }
        points.push((t, v));
    }
    match (points.first(), points.last()) {
        (Some(&(t0, _)), Some(&(t1, _))) if t0 <= 0.0 && t1 >= stop_time && points.len() >= 2 => Ok(points),
        (None, _) => Err(format!("{name}: no rows; expected time,speed rows (s, m/s) from t <= 0 to t >= --stop-time")),
        (Some(&(t0, _)), Some(&(t1, _))) => Err(format!(
            "{name}: the rows span {t0} … {t1} s; they must cover the run, from t <= 0 to t >= {stop_time} s (--stop-time, in whole --step), with at least two rows"
        )),
        _ => unreachable!("first and last exist together"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stars_match_any_text_and_nothing_else_is_special() {
        assert!(glob_match("wheelset[*].y", "wheelset[12].y"));
        assert!(!glob_match("wheelset[*].y", "wheelset[1].y_rate"));
        assert!(glob_match("*", "body.ay"));
        assert!(glob_match("*.ay", "f1.ay"));
        assert!(glob_match("w*l*Fy", "wheelset[1].left.Fy"));
        assert!(!glob_match("a*a", "a"));
        assert!(glob_match("body.ay", "body.ay") && !glob_match("body.ay", "body.ayy"));
    }

    #[test]
    fn every_pattern_must_match_an_output() {
        let all: Vec<(String, u32)> = ["wheelset[1].y", "wheelset[2].y", "body.ay"].iter().map(|n| (n.to_string(), 0)).collect();
        assert_eq!(select_outputs(&all, "wheelset[*].y").unwrap(), [true, true, false]);
        assert_eq!(select_outputs(&all, " body.ay , wheelset[2].y").unwrap(), [false, true, true]);
        let e = select_outputs(&all, "wheelset[*].y,bogie.ay").unwrap_err();
        assert!(e.contains("'bogie.ay' matches no output"), "{e}");
        assert!(select_outputs(&all, "body.ay,").unwrap_err().contains("empty pattern"));
    }
}
