//! `railfmu stability-map`: stability over two parameters, in parallel: the
//! class and margin at one speed, or the bifurcation speed V_B; as a table,
//! JSON (with the contour lines) or a plot with a colour bar.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use super::plot;
use super::progress::Progress;
use railfmu::dynamics::{LinearModel, stability};
use railfmu::vehicle::{Description, Params};
use rayon::prelude::*;
use std::path::PathBuf;

/// Arguments of `railfmu stability-map`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// First parameter and its range: NAME=LO:HI:N.
    #[arg(long)]
    pub x: String,
    /// Second parameter and its range: NAME=LO:HI:N.
    #[arg(long)]
    pub y: String,
    /// Classify stability at this speed (S stable, O oscillatory, D divergent).
    #[arg(long, conflicts_with = "vb")]
    pub speed: Option<f64>,
    /// Map the lowest bifurcation speed V_B instead.
    #[arg(long)]
    pub vb: bool,
    /// Highest speed searched with --vb, m/s [default: 150]; only with --vb.
    #[arg(long)]
    pub vmax: Option<f64>,
    /// Write a plot (.png or .svg): the margin (with --speed) or V_B in
    /// colour with a colour bar and contour lines.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON (the grid, the margins with --speed, the contour lines);
    /// no progress bar.
    #[arg(long)]
    pub json: bool,
}

struct Axis {
    name: String,
    values: Vec<f64>,
}

fn parse_axis(opt: &str, s: &str) -> Result<Axis, String> {
    let err = || format!("{opt} {s}: expected NAME=LO:HI:N, e.g. kyd=0.05e6:1e6:20");
    let (name, range) = s.split_once('=').ok_or_else(err)?;
    let parts: Vec<&str> = range.split(':').collect();
    if parts.len() != 3 {
        return Err(err());
    }
    let lo: f64 = parts[0].trim().parse().map_err(|_| err())?;
    let hi: f64 = parts[1].trim().parse().map_err(|_| err())?;
    let n: usize = parts[2].trim().parse().map_err(|_| err())?;
    if n < 2 || !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return Err(format!("{opt} {s}: need LO < HI and N >= 2"));
    }
    Ok(Axis { name: name.trim().to_string(), values: (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).collect() })
}

/// Stability class at one speed (S, O or D) and the margin: the largest
/// real part of the eigenvalues, 1/s (> 0 unstable); an error where the
/// eigenvalues cannot be had.
fn classify(model: &LinearModel, v: f64) -> Result<(char, f64), railfmu::dynamics::eigen::EigenError> {
    let ev = railfmu::dynamics::eigen::try_eigenvalues(model, v)?;
    let margin = ev.iter().map(|e| e.re).fold(f64::NEG_INFINITY, f64::max);
    let unstable: Vec<_> = ev.iter().filter(|e| e.re > 0.0).collect();
    let class = if unstable.is_empty() {
        'S'
    } else if unstable.iter().any(|e| e.im.abs() < 1e-9 * e.norm().max(1e-12)) {
        'D'
    } else {
        'O'
    };
    Ok((class, margin))
}

/// One cell's result: the class and margin at `--speed`, or V_B.
#[derive(Debug, Clone, Copy)]
struct Cell {
    class: char,
    margin: f64,
    /// Lowest destabilising bifurcation speed, m/s; infinite: none up to --vmax.
    vb: f64,
}

/// Everything a map shows: the axes, the cells and the contour lines.
struct Grid {
    x: Axis,
    y: Axis,
    cells: Vec<Cell>,
    speed: Option<f64>,
    vmax: f64,
}

impl Grid {
    fn at(&self, i: usize, j: usize) -> Cell {
        self.cells[j * self.x.values.len() + i]
    }

    /// The mapped quantity in SI (NaN: no V_B up to --vmax).
    fn values(&self) -> Vec<f64> {
        self.cells
            .iter()
            .map(|c| {
                if self.speed.is_some() {
                    c.margin
                } else if c.vb.is_finite() {
                    c.vb
                } else {
                    f64::NAN
                }
            })
            .collect()
    }

    /// Contour levels with their labels: the margin's zero line at a
    /// speed, else round V_B levels across the mapped range.
    fn contours(&self) -> Vec<plot::Contour> {
        let values = self.values();
        if self.speed.is_some() {
            let (lo, hi) = finite_range(&values);
            return if lo < 0.0 && hi > 0.0 {
                vec![plot::Contour { level: 0.0, label: "margin 0: stability boundary".into() }]
            } else {
                Vec::new()
            };
        }
        let (lo, hi) = finite_range(&values);
        plot::nice_levels(lo, hi, 6)
            .into_iter()
            .map(|l| plot::Contour { level: l, label: format!("{} m/s", plot::tick_label(l, hi - lo)) })
            .collect()
    }
}

fn finite_range(v: &[f64]) -> (f64, f64) {
    v.iter().filter(|x| x.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(*x), hi.max(*x)))
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    args.vehicle.refuse_nonlinear("stability-map", "`railfmu hunting` and `railfmu simulate` run the nonlinear model")?;
    if args.vmax.is_some() && !args.vb {
        return Err("--vmax: only used with --vb (the highest speed searched for V_B)".into());
    }
    let base = args.vehicle.load()?;
    let (ax, ay) = (parse_axis("--x", &args.x)?, parse_axis("--y", &args.y)?);
    for a in [&ax, &ay] {
        if !base.parameters.contains_key(&a.name) {
            return Err(format!(
                "unknown parameter '{}'; {} has: {}",
                a.name,
                base.name,
                base.parameters.keys().cloned().collect::<Vec<_>>().join(", ")
            )
            .into());
        }
    }
    let speed = match (args.speed, args.vb) {
        (Some(v), false) => Some(check_speed("--speed", v)?),
        (None, true) => None,
        _ => return Err("give either --speed V or --vb".into()),
    };
    let vmax = check_speed("--vmax", args.vmax.unwrap_or(150.0))?;
    if let Some(p) = &args.plot {
        plot::format_of("--plot", p)?;
    }
    let cells: Vec<(usize, usize)> = (0..ay.values.len()).flat_map(|j| (0..ax.values.len()).map(move |i| (i, j))).collect();
    let progress = Progress::new("stability-map", cells.len(), "cells", args.json);
    let results: Vec<Result<Cell, String>> = cells
        .par_iter()
        .map(|&(i, j)| {
            let mut d = base.clone();
            d.set(&ax.name, ax.values[i]).map_err(|e| e.to_string())?;
            d.set(&ay.name, ay.values[j]).map_err(|e| e.to_string())?;
            let asm = d.assemble().map_err(|e| e.to_string())?;
            let model = LinearModel::new(&asm);
            let err = |e: railfmu::dynamics::eigen::EigenError| format!("{}={}, {}={}: {e}", ax.name, ax.values[i], ay.name, ay.values[j]);
            let cell = match speed {
                Some(v) => {
                    let (class, margin) = classify(&model, v).map_err(err)?;
                    Cell { class, margin, vb: f64::NAN }
                }
                None => {
                    let b = stability::try_critical_speeds(&model, vmax).map_err(err)?;
                    let vb = b.into_iter().find(|b| b.destabilising).map(|b| b.speed);
                    Cell { class: ' ', margin: f64::NAN, vb: vb.unwrap_or(f64::INFINITY) }
                }
            };
            progress.inc(1);
            Ok(cell)
        })
        .collect();
    progress.finish();
    let grid = Grid { cells: results.into_iter().collect::<Result<_, _>>()?, x: ax, y: ay, speed, vmax };
    if let Some(bad) = grid.cells.iter().find(|c| speed.is_some() && !c.margin.is_finite()) {
        return Err(format!("the eigenvalues of a cell are not finite (margin {}): check the parameter ranges", bad.margin).into());
    }
    let contours = grid.contours();
    if args.json {
        print_json(&base.name, &grid, &contours)?;
    } else {
        print_table(&base.name, &grid);
    }
    if let Some(path) = &args.plot {
        plot::write_map(path, &map_of(&base, &grid, contours, nominal_mark(&base, &grid)?))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

fn print_json(name: &str, g: &Grid, contours: &[plot::Contour]) -> CliResult {
    let (nx, ny) = (g.x.values.len(), g.y.values.len());
    let rows = |f: &dyn Fn(Cell) -> serde_json::Value| -> Vec<Vec<serde_json::Value>> {
        (0..ny).map(|j| (0..nx).map(|i| f(g.at(i, j))).collect()).collect()
    };
    let grid = if g.speed.is_some() {
        rows(&|c| serde_json::json!(c.class.to_string()))
    } else {
        rows(&|c| if c.vb.is_finite() { serde_json::json!(c.vb) } else { serde_json::Value::Null })
    };
    let values = g.values();
    let lines: Vec<serde_json::Value> = contours
        .iter()
        .map(|ct| {
            let segs = plot::contour_segments(&g.x.values, &g.y.values, &values, ct.level);
            serde_json::json!({"level": ct.level, "segments": segs.iter().map(|s| [[s[0].0, s[0].1], [s[1].0, s[1].1]]).collect::<Vec<_>>()})
        })
        .collect();
    let mut out = serde_json::json!({"vehicle": name, "x": {"name": g.x.name, "values": g.x.values},
        "y": {"name": g.y.name, "values": g.y.values}, "speed": g.speed, "vmax": g.speed.is_none().then_some(g.vmax),
        "quantity": if g.speed.is_some() { "class" } else { "vb" }, "grid": grid, "contours": lines});
    if g.speed.is_some() {
        out["margin"] = serde_json::json!(rows(&|c| serde_json::json!(c.margin)));
    }
    println!("{}", serde_json::to_string(&out)?);
    Ok(())
}

fn print_table(name: &str, g: &Grid) {
    println!(
        "{name} {}; rows {} (top = highest), columns {}",
        match g.speed {
            Some(v) => format!("at V = {v} m/s: S stable, O oscillatory, D divergence"),
            None => format!("V_B in m/s up to {} ('-' none)", g.vmax),
        },
        g.y.name,
        g.x.name
    );
    for j in (0..g.y.values.len()).rev() {
        let row: String = (0..g.x.values.len())
            .map(|i| {
                let c = g.at(i, j);
                if g.speed.is_some() {
                    format!("{}", c.class)
                } else if c.vb.is_finite() {
                    format!("{:6.1} ", c.vb)
                } else {
                    "     - ".into()
                }
            })
            .collect();
        println!("{:>12.4e} | {row}", g.y.values[j]);
    }
}

/// The plot of a map: the margin at a speed (diverging colours, its zero
/// line, crosses on divergence) or V_B (sequential colours, round levels).
fn map_of(base: &Description, g: &Grid, contours: Vec<plot::Contour>, nominal: Option<plot::Mark>) -> plot::Map {
    let quantity = |name: &str| {
        let p = base.parameters.get(name);
        let what = p.map(|p| p.description.as_str()).filter(|d| !d.is_empty() && d.chars().count() <= 50);
        let label = what.map_or_else(|| name.to_string(), |d| format!("{name}: {d}"));
        plot::Quantity::new(label, p.map(|p| p.unit.clone()).unwrap_or_default())
    };
    let (title, value, shading) = match g.speed {
        Some(v) => (
            format!("{}: stability margin at V = {v} m/s over {} and {}", base.name, g.x.name, g.y.name),
            plot::Quantity::new("margin: largest Re λ", "1/s"),
            plot::Shading::Diverging,
        ),
        None => (
            format!("{}: bifurcation speed V_B over {} and {}", base.name, g.x.name, g.y.name),
            plot::Quantity::new("V_B", "m/s"),
            plot::Shading::Sequential,
        ),
    };
    plot::Map {
        title,
        x: quantity(&g.x.name),
        x_values: g.x.values.clone(),
        y: quantity(&g.y.name),
        y_values: g.y.values.clone(),
        value,
        values: g.values(),
        shading,
        missing: format!("no V_B up to {} m/s", g.vmax),
        contours,
        marked: if g.speed.is_some() { g.cells.iter().map(|c| c.class == 'D').collect() } else { Vec::new() },
        marked_label: "divergence: a real root > 0".into(),
        marks: nominal.into_iter().collect(),
        note: if g.speed.is_some() { "red: unstable, blue: stable".into() } else { String::new() },
    }
}

/// The vehicle's own parameter values as a point on the map, with what the
/// map shows there, when they lie inside it.
fn nominal_mark(base: &Description, g: &Grid) -> Result<Option<plot::Mark>, Box<dyn std::error::Error>> {
    let params = Params::resolve(base)?;
    let (Some(x), Some(y)) = (params.get(&g.x.name), params.get(&g.y.name)) else { return Ok(None) };
    let inside = |v: f64, a: &[f64]| v >= a[0] && v <= a[a.len() - 1];
    if !(inside(x, &g.x.values) && inside(y, &g.y.values)) {
        return Ok(None);
    }
    let model = LinearModel::new(&base.assemble()?);
    let text = match g.speed {
        Some(v) => format!("nominal: margin {:.3} 1/s", classify(&model, v)?.1),
        None => match stability::try_critical_speeds(&model, g.vmax)?.into_iter().find(|b| b.destabilising) {
            Some(b) => format!("nominal: V_B = {:.1} m/s", b.speed),
            None => format!("nominal: no V_B up to {} m/s", g.vmax),
        },
    };
    Ok(Some(plot::Mark::point(x, y, text)))
}
