//! `railfmu root-locus`: eigenvalues against speed, tracked by continuity,
//! each branch labelled as `railfmu eigen` labels its mode, V_B marked.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use super::plot::{self, Curve, Figure, Legend, LineChart, Mark, Quantity, Style};
use super::progress::Progress;
use railfmu::dynamics::{LinearModel, stability};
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
    /// Leave out roots with |Re| above this (1/s) in the plot (the fast wheelset
    /// subsidences); only with --plot [default: 100].
    #[arg(long)]
    pub max_real: Option<f64>,
    /// Write a plot (complex plane, frequency and real part against speed,
    /// a legend of the modes, V_B marked), .png or .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON (branches, each one's mode label, V_B); no progress bar.
    #[arg(long)]
    pub json: bool,
}

type Branch = Vec<nalgebra::Complex<f64>>;

/// The lowest destabilising bifurcation up to `vmax`: (speed, frequency in rad/s).
fn lowest_vb(model: &LinearModel, vmax: f64) -> Option<(f64, f64)> {
    stability::critical_speeds(model, vmax).into_iter().find(|b| b.destabilising).map(|b| (b.speed, b.mode.value.im.abs()))
}

/// Each branch's mode label as `railfmu eigen --speed speeds[k]` gives it:
/// the label of the mode whose eigenvalue is the branch's value at `k`.
fn labels_at(model: &LinearModel, speeds: &[f64], k: usize, branches: &[Branch]) -> Vec<String> {
    let modes = stability::modes(model, speeds[k], false);
    branches
        .iter()
        .map(|b| {
            modes
                .iter()
                .min_by(|m, n| (m.value - b[k]).norm().total_cmp(&(n.value - b[k]).norm()))
                .map_or_else(String::new, |m| m.label.clone())
        })
        .collect()
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    args.vehicle
        .refuse_nonlinear("root-locus", "`railfmu hunting` reports V_B of the nonlinear model linearised at its central equilibrium")?;
    if args.max_real.is_some() && args.plot.is_none() {
        return Err("--max-real: only used in the plot (give --plot FILE)".into());
    }
    let max_real = args.max_real.unwrap_or(100.0);
    let (desc, _, model) = args.vehicle.model()?;
    let (v0, v1) = (check_speed("--from", args.from)?, check_speed("--to", args.to)?);
    if v1 <= v0 || args.steps < 2 {
        return Err(format!("--from {v0} --to {v1} --steps {}: need --from < --to (m/s) and --steps >= 2", args.steps).into());
    }
    if !(max_real.is_finite() && max_real > 0.0) {
        return Err(format!("--max-real {max_real}: must be a rate > 0 (1/s)").into());
    }
    if let Some(p) = &args.plot {
        plot::format_of("--plot", p)?;
    }
    let speeds: Vec<f64> = (0..args.steps).map(|k| v0 + (v1 - v0) * k as f64 / (args.steps - 1) as f64).collect();
    let progress = Progress::new("root-locus", speeds.len(), "speeds", args.json);
    let branches = stability::try_root_locus_with(&model, &speeds, &mut |k| {
        progress.set(k + 1);
        progress.message(format!("V = {:.2} m/s", speeds[k]));
    })?;
    progress.finish();
    if branches.iter().flatten().any(|e| !(e.re.is_finite() && e.im.is_finite())) {
        return Err(format!("{}: an eigenvalue is not finite between {v0} and {v1} m/s", desc.name).into());
    }
    let vb = lowest_vb(&model, v1);
    // Labels at V_B when it is in the range (the mode that loses stability
    // is named as critical-speed names it), else at the top speed.
    let label_k = match vb {
        Some((v, _)) if v >= v0 => speeds.iter().enumerate().min_by(|a, b| (a.1 - v).abs().total_cmp(&(b.1 - v).abs())).map_or(0, |p| p.0),
        _ => speeds.len() - 1,
    };
    let labels = labels_at(&model, &speeds, label_k, &branches);
    if args.json {
        let b: Vec<serde_json::Value> =
            branches.iter().map(|b| serde_json::json!(b.iter().map(|e| [e.re, e.im]).collect::<Vec<_>>())).collect();
        let out = serde_json::json!({"vehicle": desc.name, "speeds": speeds, "branches": b, "labels": labels,
            "label_speed": speeds[label_k], "vb": vb.map(|v| v.0), "vb_frequency_hz": vb.map(|v| v.1 / std::f64::consts::TAU)});
        println!("{}", serde_json::to_string(&out)?);
    } else {
        println!("{}: {} branches over {} speeds from {v0} to {v1} m/s", desc.name, branches.len(), speeds.len());
        match vb {
            Some((v, w)) => println!("V_B = {v:.2} m/s ({:.3} Hz)", w / std::f64::consts::TAU),
            None => println!("no bifurcation up to {v1} m/s"),
        }
    }
    if let Some(path) = &args.plot {
        let figure = figure(&desc.name, &speeds, &branches, &labels, label_k, vb, max_real);
        plot::write_figure(path, &figure)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// The three charts of the root locus with the modes' legend beside them.
fn figure(
    name: &str,
    speeds: &[f64],
    branches: &[Branch],
    labels: &[String],
    label_k: usize,
    vb: Option<(f64, f64)>,
    max_real: f64,
) -> Figure {
    let tau = std::f64::consts::TAU;
    let (v0, v1) = (speeds[0], speeds[speeds.len() - 1]);
    // The upper half plane of the branches slow enough to see, the most
    // oscillatory first (as the legend lists them).
    let mut keep: Vec<usize> = (0..branches.len())
        .filter(|&j| branches[j].iter().all(|e| e.re.abs() <= max_real) && branches[j].iter().any(|e| e.im >= 0.0))
        .collect();
    let at = |j: usize| branches[j][label_k];
    keep.sort_by(|&a, &b| {
        at(b).im.abs().total_cmp(&at(a).im.abs()).then(at(a).re.total_cmp(&at(b).re)).then(at(b).im.total_cmp(&at(a).im))
    });
    let groups = mode_groups(&keep, &at, labels);
    let curve = |n: usize, _: usize, points: Vec<(f64, f64)>| {
        let (g, count) = groups[n];
        // Named by the group's first (most oscillatory) branch.
        let j = keep[groups.iter().position(|h| h.0 == g).unwrap_or(n)];
        let times = if count > 1 { format!(" (×{count})") } else { String::new() };
        let name = format!("{:5.2} Hz  {}{times}", at(j).im.abs() / tau, labels[j]);
        let style = if g >= 12 { Style::Dashed } else { Style::Line };
        Curve::line(name, points).style(style).colour(g)
    };
    let upper = |j: usize, f: &dyn Fn(f64, nalgebra::Complex<f64>) -> (f64, f64)| -> Vec<(f64, f64)> {
        speeds.iter().zip(&branches[j]).filter(|(_, e)| e.im >= 0.0).map(|(v, e)| f(*v, *e)).collect()
    };
    let in_range = vb.filter(|(v, _)| *v >= v0 && *v <= v1);
    let vb_text = match vb {
        Some((v, w)) => format!("V_B = {v:.2} m/s, {:.2} Hz", w / tau),
        None => format!("no V_B up to {v1} m/s"),
    };
    let mut plane_marks = vec![Mark::vertical(0.0, "")];
    let mut speed_marks = Vec::new();
    if let Some((v, w)) = in_range {
        plane_marks.push(Mark::point(0.0, w, vb_text.clone()));
        speed_marks.push(Mark::vertical(v, vb_text.clone()));
    }
    let title_vb = if in_range.is_some() || vb.is_none() { vb_text } else { format!("{vb_text} (outside the range)") };
    let plane = LineChart {
        title: format!("{name}: root locus {v0}–{v1} m/s ({title_vb})"),
        x: Quantity::new("Re s", "1/s"),
        y: Quantity::new("Im s", "rad/s"),
        curves: keep.iter().enumerate().map(|(n, &j)| curve(n, j, upper(j, &|_, e| (e.re, e.im)))).collect(),
        marks: plane_marks,
    };
    let freq = LineChart {
        title: "frequency against speed".into(),
        x: Quantity::new("speed V", "m/s"),
        y: Quantity::new("frequency Im s / 2π", "Hz"),
        curves: keep.iter().enumerate().map(|(n, &j)| curve(n, j, upper(j, &|v, e| (v, e.im / tau)))).collect(),
        marks: speed_marks.clone(),
    };
    let mut real_marks = speed_marks;
    real_marks.push(Mark::horizontal(0.0, ""));
    let real = LineChart {
        title: "real part against speed (> 0: unstable)".into(),
        x: Quantity::new("speed V", "m/s"),
        y: Quantity::new("Re s", "1/s"),
        curves: keep.iter().enumerate().map(|(n, &j)| curve(n, j, upper(j, &|v, e| (v, e.re)))).collect(),
        marks: real_marks,
    };
    let legend_title = format!("modes at V = {:.2} m/s (as railfmu eigen labels them)", speeds[label_k]);
    Figure { charts: vec![plane, freq, real], legend: Legend::Side, legend_title }
}

/// Groups the branches `keep` (sorted by frequency at the label speed) that
/// the legend shows as one mode: the two halves of a complex pair, and modes
/// with the same label within 1 % (the front and rear bogie of a symmetric
/// vehicle). Returns, per branch, its group (the colour) and how many modes
/// of the upper half plane the group holds.
fn mode_groups(keep: &[usize], at: &dyn Fn(usize) -> nalgebra::Complex<f64>, labels: &[String]) -> Vec<(usize, usize)> {
    let mut group: Vec<usize> = Vec::with_capacity(keep.len());
    let mut first: Vec<usize> = Vec::new(); // the first branch of each group
    for &j in keep {
        let e = at(j);
        let same = |r: usize| {
            let f = at(r);
            labels[r] == labels[j] && (e.re - f.re).hypot(e.im.abs() - f.im.abs()) <= 0.01 * (1.0 + f.norm())
        };
        match first.iter().position(|&r| same(r)) {
            Some(g) => group.push(g),
            None => {
                group.push(first.len());
                first.push(j);
            }
        }
    }
    let upper = |g: usize| keep.iter().zip(&group).filter(|(j, h)| **h == g && at(**j).im >= 0.0).count();
    group.iter().map(|&g| (g, upper(g).max(1))).collect()
}
