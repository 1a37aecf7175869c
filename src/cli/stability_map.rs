//! `railfmu stability-map`: stability over two parameters, in parallel.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use plotters::prelude::*;
use railfmu::dynamics::{LinearModel, stability};
use rayon::prelude::*;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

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
    /// Highest speed searched with --vb, m/s.
    #[arg(long, default_value_t = 150.0)]
    pub vmax: f64,
    /// Write a plot (.png or .svg).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON.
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

/// Stability class at one speed (an error where the eigenvalues cannot be had).
fn classify(model: &LinearModel, v: f64) -> Result<char, railfmu::dynamics::eigen::EigenError> {
    let ev = railfmu::dynamics::eigen::try_eigenvalues(model, v)?;
    let unstable: Vec<_> = ev.iter().filter(|e| e.re > 0.0).collect();
    Ok(if unstable.is_empty() {
        'S'
    } else if unstable.iter().any(|e| e.im.abs() < 1e-9 * e.norm().max(1e-12)) {
        'D'
    } else {
        'O'
    })
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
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
    let vmax = check_speed("--vmax", args.vmax)?;
    let cells: Vec<(usize, usize)> = (0..ay.values.len()).flat_map(|j| (0..ax.values.len()).map(move |i| (i, j))).collect();
    let done = AtomicUsize::new(0);
    // Progress on stderr when a person watches it.
    let show = std::io::IsTerminal::is_terminal(&std::io::stderr());
    let total = cells.len();
    let results: Vec<Result<(char, f64), String>> = cells
        .par_iter()
        .map(|&(i, j)| {
            let mut d = base.clone();
            d.set(&ax.name, ax.values[i]).map_err(|e| e.to_string())?;
            d.set(&ay.name, ay.values[j]).map_err(|e| e.to_string())?;
            let asm = d.assemble().map_err(|e| e.to_string())?;
            let model = LinearModel::new(&asm);
            let cell = |e: railfmu::dynamics::eigen::EigenError| format!("{}={}, {}={}: {e}", ax.name, ax.values[i], ay.name, ay.values[j]);
            let r = match speed {
                Some(v) => (classify(&model, v).map_err(cell)?, f64::NAN),
                None => {
                    let b = stability::try_critical_speeds(&model, vmax).map_err(cell)?;
                    let vb = b.into_iter().find(|b| b.destabilising).map(|b| b.speed);
                    (' ', vb.unwrap_or(f64::INFINITY))
                }
            };
            let k = done.fetch_add(1, Ordering::Relaxed) + 1;
            if show && (k % (total / 50).max(1) == 0 || k == total) {
                eprint!("\rstability-map: {k}/{total} ({:.0} %)", 100.0 * k as f64 / total as f64);
            }
            Ok(r)
        })
        .collect();
    if show {
        eprintln!();
    }
    let results: Vec<(char, f64)> = results.into_iter().collect::<Result<_, _>>()?;
    let at = |i: usize, j: usize| results[j * ax.values.len() + i];

    if args.json {
        let grid: Vec<Vec<serde_json::Value>> = (0..ay.values.len())
            .map(|j| {
                (0..ax.values.len())
                    .map(|i| {
                        let (c, vb) = at(i, j);
                        if speed.is_some() {
                            serde_json::json!(c.to_string())
                        } else if vb.is_finite() {
                            serde_json::json!(vb)
                        } else {
                            serde_json::Value::Null
                        }
                    })
                    .collect()
            })
            .collect();
        let out = serde_json::json!({"vehicle": base.name, "x": {"name": ax.name, "values": ax.values},
            "y": {"name": ay.name, "values": ay.values}, "speed": speed, "vmax": vmax,
            "quantity": if speed.is_some() { "class" } else { "vb" }, "grid": grid});
        println!("{}", serde_json::to_string(&out)?);
    } else {
        println!(
            "{} {}; rows {} (top = highest), columns {}",
            base.name,
            match speed {
                Some(v) => format!("at V = {v} m/s: S stable, O oscillatory, D divergence"),
                None => format!("V_B in m/s up to {vmax} ('-' none)"),
            },
            ay.name,
            ax.name
        );
        for j in (0..ay.values.len()).rev() {
            let row: String = (0..ax.values.len())
                .map(|i| {
                    let (c, vb) = at(i, j);
                    if speed.is_some() {
                        format!("{c}")
                    } else if vb.is_finite() {
                        format!("{vb:6.1} ")
                    } else {
                        "     - ".into()
                    }
                })
                .collect();
            println!("{:>12.4e} | {row}", ay.values[j]);
        }
    }
    if let Some(path) = &args.plot {
        draw_map(path, &base.name, &ax, &ay, speed, vmax, &at).map_err(|e| format!("cannot write plot {}: {e}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

fn draw_map(
    path: &std::path::Path,
    name: &str,
    ax: &Axis,
    ay: &Axis,
    speed: Option<f64>,
    vmax: f64,
    at: &dyn Fn(usize, usize) -> (char, f64),
) -> Result<(), Box<dyn std::error::Error>> {
    let svg = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    let size = (900, 700);
    if svg {
        render(SVGBackend::new(path, size).into_drawing_area(), name, ax, ay, speed, vmax, at)
    } else {
        render(BitMapBackend::new(path, size).into_drawing_area(), name, ax, ay, speed, vmax, at)
    }
}

fn render<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    name: &str,
    ax: &Axis,
    ay: &Axis,
    speed: Option<f64>,
    vmax: f64,
    at: &dyn Fn(usize, usize) -> (char, f64),
) -> Result<(), Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let half = |v: &[f64]| (v[1] - v[0]) / 2.0;
    let (dx, dy) = (half(&ax.values), half(&ay.values));
    let title = match speed {
        Some(v) => format!("{name} at V = {v} m/s: green S, red O (oscillatory), blue D (divergence)"),
        None => format!("{name}: bifurcation speed V_B (dark: low, light: high, white: none up to {vmax} m/s)"),
    };
    let mut c = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(
            (ax.values[0] - dx)..(ax.values[ax.values.len() - 1] + dx),
            (ay.values[0] - dy)..(ay.values[ay.values.len() - 1] + dy),
        )?;
    c.configure_mesh().x_desc(&ax.name).y_desc(&ay.name).disable_mesh().draw()?;
    let mut rects = Vec::new();
    for (j, y) in ay.values.iter().enumerate() {
        for (i, x) in ax.values.iter().enumerate() {
            let (cls, vb) = at(i, j);
            let color = match speed {
                Some(_) => match cls {
                    'S' => RGBColor(120, 200, 120),
                    'O' => RGBColor(220, 90, 80),
                    _ => RGBColor(90, 120, 220),
                },
                None if vb.is_finite() => {
                    let t = (vb / vmax).clamp(0.0, 1.0);
                    RGBColor((40.0 + 200.0 * t) as u8, (40.0 + 200.0 * t) as u8, (120.0 + 120.0 * t) as u8)
                }
                None => WHITE,
            };
            rects.push(Rectangle::new([(x - dx, y - dy), (x + dx, y + dy)], color.filled()));
        }
    }
    c.draw_series(rects)?;
    root.present()?;
    Ok(())
}
