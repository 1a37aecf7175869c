//! `railfmu curving`: steady curving. With the linear model the linear
//! equilibrium (`dynamics::curving`); with the nonlinear model (the vehicle
//! file's `[contact] model = "nonlinear"`, or `--nonlinear`, `--wheel/--rail`,
//! `--creep-law`, `--load-height`) the nonlinear one
//! (`dynamics::curving_nonlinear`), for one radius or a sweep over radii.

use super::CliResult;
use super::common::{VehicleArgs, check_speed};
use super::plot::{self, Chart, Series};
use railfmu::dynamics::curving;
use railfmu::dynamics::curving_nonlinear::{self, Curve, Method, Options, SteadyCurving, WheelSteady};
use railfmu::dynamics::nonlinear::NonlinearModel;
use railfmu::vehicle::{Assembly, Description, ModelKind};
use std::path::PathBuf;

/// Largest number of radii in a sweep.
const MAX_RADII: usize = 500;

/// Arguments of `railfmu curving`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Curve radius, m (positive: curve to the left, +y; negative: to the
    /// right), or with the nonlinear model a sweep LO:HI:N of N radii from LO
    /// to HI (same sign, geometric spacing: equal ratios between neighbours).
    #[arg(long, allow_hyphen_values = true, value_name = "R|LO:HI:N")]
    pub radius: String,
    /// Cant angle, rad (positive raises the right rail).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub cant: f64,
    /// Forward speed, m/s (default: the vehicle's).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Coefficient of friction of the nonlinear model (default: the
    /// vehicle's `contact.mu`).
    #[arg(long, allow_hyphen_values = true)]
    pub mu: Option<f64>,
    /// Solve the linear equilibrium even when the vehicle file selects the
    /// nonlinear model.
    #[arg(long)]
    pub linear: bool,
    /// Plot of Y/Q and Tγ against the radius for a sweep, .png or .svg.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// What `--radius` asks for.
#[derive(Debug, Clone, PartialEq)]
enum Radii {
    One(f64),
    /// LO:HI:N, geometric spacing.
    Sweep(Vec<f64>),
}

/// Parses `R` or `LO:HI:N`.
fn parse_radii(text: &str) -> Result<Radii, String> {
    let bad = |why: &str| {
        format!("--radius {text}: {why}; give R (m, |R| > 1, sign = direction) or a sweep LO:HI:N (N radii, LO < HI, same sign)")
    };
    let radius = |s: &str| -> Result<f64, String> {
        let r: f64 = s.trim().parse().map_err(|_| bad(&format!("'{s}' is not a number")))?;
        if r.is_finite() && r.abs() > 1.0 { Ok(r) } else { Err(bad(&format!("radius {r} m needs |R| > 1 m"))) }
    };
    let parts: Vec<&str> = text.split(':').collect();
    match parts.as_slice() {
        [r] => Ok(Radii::One(radius(r)?)),
        [lo, hi, n] => {
            let (lo, hi) = (radius(lo)?, radius(hi)?);
            let n: usize = n.trim().parse().map_err(|_| bad(&format!("N = '{n}' is not a whole number")))?;
            if !(2..=MAX_RADII).contains(&n) {
                return Err(bad(&format!("N = {n} must be 2 to {MAX_RADII}")));
            }
            if lo.signum() != hi.signum() {
                return Err(bad("LO and HI must have the same sign (one curve direction)"));
            }
            if lo >= hi {
                return Err(bad("LO must be below HI"));
            }
            Ok(Radii::Sweep(geometric(lo, hi, n)))
        }
        _ => Err(bad("expected one number or three fields")),
    }
}

/// n radii from lo to hi (same sign) with a constant ratio between neighbours.
fn geometric(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let ratio = hi / lo;
    (0..n)
        .map(|i| match i {
            0 => lo,
            _ if i == n - 1 => hi,
            _ => lo * ratio.powf(i as f64 / (n - 1) as f64),
        })
        .collect()
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    let desc = args.vehicle.load()?;
    let speed = check_speed("--speed", args.speed.unwrap_or(desc.speed))?;
    let radii = parse_radii(&args.radius)?;
    if !(args.cant.is_finite() && args.cant.abs() < 0.3) {
        return Err(format!("--cant {}: must be an angle in rad, |cant| < 0.3", args.cant).into());
    }
    let nonlinear = desc.contact.as_ref().is_some_and(|c| c.model == ModelKind::Nonlinear);
    let v = &args.vehicle;
    if args.linear && (v.nonlinear || v.wheel.is_some() || v.creep_law.is_some() || v.load_height.is_some()) {
        return Err(
            "--linear: cannot be combined with the nonlinear model's options --nonlinear, --wheel/--rail, --creep-law, --load-height"
                .into(),
        );
    }
    if args.plot.is_some() && !matches!(radii, Radii::Sweep(_)) {
        return Err("--plot: draws Y/Q and Tγ against the radius, so it needs a sweep --radius LO:HI:N".into());
    }
    if nonlinear && !args.linear {
        return run_nonlinear(args, &desc, speed, &radii);
    }
    let why = "needs the nonlinear model (the vehicle file's [contact] model = \"nonlinear\", or --nonlinear, --wheel/--rail, --creep-law, --load-height)";
    if args.mu.is_some() {
        return Err(format!("--mu: the linear model has no friction limit; --mu {why}").into());
    }
    match radii {
        Radii::One(r) => run_linear(args, speed, r),
        Radii::Sweep(_) => Err(format!("--radius {}: a sweep {why}", args.radius).into()),
    }
}

/// The linear equilibrium at one radius (unchanged output of the linear model).
fn run_linear(args: &Args, speed: f64, radius: f64) -> CliResult {
    let (desc, asm, model) = args.vehicle.model()?;
    let c = curving::steady_curving(&asm, &model, 1.0 / radius, args.cant, speed)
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
        let out = serde_json::json!({"vehicle": desc.name, "radius": radius, "curvature": c.curvature, "cant": c.cant,
            "speed": speed, "cant_deficiency": c.cant_deficiency, "perfect_steering": c.perfect_steering,
            "wheelsets": ws, "coordinates": coords, "elements": elements});
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!("{} on R = {} m, cant {} rad, V = {speed} m/s: cant deficiency {:.3} m/s²", desc.name, radius, args.cant, c.cant_deficiency);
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
    println!("perfect steering (no longitudinal or lateral creepage): {}", if c.perfect_steering { "yes" } else { "no" });
    Ok(())
}

/// One solved radius of the nonlinear model.
struct Solved {
    radius: f64,
    result: SteadyCurving,
}

/// The nonlinear equilibrium at one radius or over a sweep.
fn run_nonlinear(args: &Args, desc: &Description, speed: f64, radii: &Radii) -> CliResult {
    let contact = desc.contact.as_ref().ok_or("the nonlinear model needs a [contact] table")?;
    let mu = args.mu.unwrap_or(contact.mu);
    if !(mu.is_finite() && mu >= 0.0) {
        return Err(format!("--mu {mu}: must be a friction coefficient >= 0").into());
    }
    let asm = desc.assemble()?;
    let base = args.vehicle.base_dir();
    let model =
        super::table_cache::build(desc, &base, |d| NonlinearModel::new(&asm, d.contact.as_ref().unwrap_or(contact), &base), |m| Some(m))?;
    let opts = Options { solver: desc.solver, ..Options::default() };
    let curve = |r: f64| Curve { curvature: 1.0 / r, cant: args.cant, speed, mu };
    let solved = match radii {
        Radii::One(r) => {
            let result = curving_nonlinear::steady_curving(&model, &asm, &curve(*r), &opts).map_err(|e| format!("R = {r} m: {e}"))?;
            vec![Solved { radius: *r, result }]
        }
        Radii::Sweep(list) => sweep(&model, &asm, list, &curve, &opts)?,
    };
    if let Some(path) = &args.plot {
        plot::write(path, &charts(&solved))?;
        eprintln!("wrote {}", path.display());
    }
    if args.json {
        let docs: Vec<serde_json::Value> = solved.iter().map(|s| result_json(&desc.name, s)).collect();
        let out = match radii {
            Radii::One(_) => docs.into_iter().next().unwrap_or_default(),
            Radii::Sweep(_) => serde_json::Value::Array(docs),
        };
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    match radii {
        Radii::One(_) => print_one(&desc.name, &solved[0]),
        Radii::Sweep(_) => print_sweep(&desc.name, &solved),
    }
    Ok(())
}

/// Solves the radii from the gentlest curve (largest |R|) to the tightest,
/// each started from the previous answer; returned in the order given.
fn sweep(
    model: &NonlinearModel,
    asm: &Assembly,
    radii: &[f64],
    curve: &dyn Fn(f64) -> Curve,
    opts: &Options,
) -> Result<Vec<Solved>, String> {
    let mut order: Vec<usize> = (0..radii.len()).collect();
    order.sort_by(|&a, &b| radii[b].abs().total_cmp(&radii[a].abs()));
    let mut out: Vec<Option<SteadyCurving>> = vec![None; radii.len()];
    let mut previous: Option<Vec<f64>> = None;
    for (done, &i) in order.iter().enumerate() {
        let r = radii[i];
        let started = std::time::Instant::now();
        let result = match &previous {
            None => curving_nonlinear::steady_curving(model, asm, &curve(r), opts),
            Some(x) => curving_nonlinear::steady_curving_from(model, asm, &curve(r), opts, x),
        }
        .map_err(|e| format!("the sweep stopped at R = {r:.1} m: {e}"))?;
        eprintln!("[{}/{}] R = {r:.1} m: {} ({:.2} s)", done + 1, radii.len(), result.method.as_str(), started.elapsed().as_secs_f64());
        previous = Some(result.state.clone());
        out[i] = Some(result);
    }
    Ok(radii.iter().zip(out).filter_map(|(&radius, r)| r.map(|result| Solved { radius, result })).collect())
}

fn wheel_json(w: &WheelSteady) -> serde_json::Value {
    serde_json::json!({"Q": w.q, "Y": w.y, "YQ": w.y_over_q, "nadal_margin": w.nadal_margin, "Tgamma": w.t_gamma,
        "flange": w.flange, "N": w.contact.normal, "delta": w.contact.delta})
}

fn result_json(vehicle: &str, s: &Solved) -> serde_json::Value {
    let c = &s.result;
    let ws: Vec<serde_json::Value> = c
        .wheelsets
        .iter()
        .enumerate()
        .map(|(k, w)| {
            serde_json::json!({"wheelset": k + 1, "y": w.y, "psi": w.psi, "angle_of_attack": -w.psi, "omega": w.omega,
                "sumY": w.sum_y, "prudhomme_margin": w.prudhomme_margin, "left": wheel_json(&w.left), "right": wheel_json(&w.right)})
        })
        .collect();
    serde_json::json!({"vehicle": vehicle, "model": "nonlinear", "radius": s.radius, "curvature": c.curve.curvature,
        "cant": c.curve.cant, "speed": c.curve.speed, "mu": c.curve.mu, "cant_deficiency": c.cant_deficiency,
        "method": c.method.as_str(), "newton_iterations": c.newton_iterations, "continuation_steps": c.continuation_steps,
        "settle_time": c.settle_time, "residual": c.residual, "stability_margin": c.stability_margin,
        "stability_frequency": c.stability_frequency, "wheelsets": ws})
}

fn print_one(vehicle: &str, s: &Solved) {
    let c = &s.result;
    println!(
        "{vehicle} (nonlinear) on R = {} m, cant {} rad, V = {} m/s, mu = {}: cant deficiency {:.3} m/s²",
        s.radius, c.curve.cant, c.curve.speed, c.curve.mu, c.cant_deficiency
    );
    let effort = match c.method {
        Method::Newton => format!("{} iterations", c.newton_iterations),
        Method::Continuation => format!("{} steps from straight track", c.continuation_steps),
        Method::Integration => format!("{:.2} s of time integration, then {} Newton iterations", c.settle_time, c.newton_iterations),
    };
    println!("solved by {} ({effort}), largest unbalanced force {:.2e} N or N·m", c.method.as_str(), c.residual);
    println!("{}", stability_text(c));
    println!("{:>9} {:>10} {:>11} {:>10} {:>22}", "wheelset", "y (mm)", "psi (mrad)", "sumY (kN)", "Prud'homme margin (kN)");
    for (k, w) in c.wheelsets.iter().enumerate() {
        println!("{:>9} {:>10.3} {:>11.4} {:>10.3} {:>22.3}", k + 1, w.y * 1e3, w.psi * 1e3, w.sum_y / 1e3, w.prudhomme_margin / 1e3);
    }
    println!(
        "{:>9} {:>6} {:>9} {:>9} {:>8} {:>13} {:>10} {:>7}",
        "wheelset", "wheel", "Q (kN)", "Y (kN)", "Y/Q", "Nadal margin", "Tgamma (N)", "flange"
    );
    for (k, w) in c.wheelsets.iter().enumerate() {
        for (side, x) in [("left", &w.left), ("right", &w.right)] {
            println!(
                "{:>9} {:>6} {:>9.3} {:>9.3} {:>8.4} {:>13.4} {:>10.2} {:>7}",
                k + 1,
                side,
                x.q / 1e3,
                x.y / 1e3,
                x.y_over_q,
                x.nadal_margin,
                x.t_gamma,
                if x.flange { "yes" } else { "no" }
            );
        }
    }
}

/// Whether the vehicle stays at the equilibrium, from the least-damped eigenvalue.
fn stability_text(c: &SteadyCurving) -> String {
    let (re, f) = (c.stability_margin, c.stability_frequency);
    if re < 0.0 {
        format!("stable: least-damped eigenvalue {re:.4} 1/s at {f:.3} Hz")
    } else if re >= 0.0 {
        format!(
            "UNSTABLE: eigenvalue {re:.4} 1/s at {f:.3} Hz; the vehicle oscillates about this equilibrium instead of settling (hunting, or a wheelset on a contact jump)"
        )
    } else {
        "stability unknown: the eigenvalue iteration did not converge".into()
    }
}

/// Every wheel of a result with its wheelset number and side.
fn wheels(c: &SteadyCurving) -> impl Iterator<Item = (usize, &'static str, &WheelSteady)> {
    c.wheelsets.iter().enumerate().flat_map(|(k, w)| [(k + 1, "left", &w.left), (k + 1, "right", &w.right)])
}

fn print_sweep(vehicle: &str, solved: &[Solved]) {
    let Some(first) = solved.first() else { return };
    let c0 = &first.result.curve;
    println!(
        "{vehicle} (nonlinear), cant {} rad, V = {} m/s, mu = {}: {} radii, geometric spacing",
        c0.cant,
        c0.speed,
        c0.mu,
        solved.len()
    );
    println!(
        "{:>10} {:>9} {:>8} {:>11} {:>8} {:>9} {:>13} {:>10} {:>7} {:>13} {:>10} {:>13}",
        "R (m)",
        "a (m/s²)",
        "y1 (mm)",
        "psi1 (mrad)",
        "max Y/Q",
        "at wheel",
        "min Nadal m.",
        "max Tg (N)",
        "flange",
        "method",
        "residual",
        "margin (1/s)"
    );
    for s in solved {
        let c = &s.result;
        let (k, side, top) = wheels(c).max_by(|a, b| a.2.y_over_q.total_cmp(&b.2.y_over_q)).unwrap_or((0, "-", &c.wheelsets[0].left));
        let nadal = wheels(c).map(|w| w.2.nadal_margin).fold(f64::INFINITY, f64::min);
        let tg = wheels(c).map(|w| w.2.t_gamma).fold(f64::NEG_INFINITY, f64::max);
        let flanging = wheels(c).filter(|w| w.2.flange).count();
        let w1 = &c.wheelsets[0];
        println!(
            "{:>10.1} {:>9.3} {:>8.3} {:>11.4} {:>8.4} {:>9} {:>13.4} {:>10.2} {:>7} {:>13} {:>10.2e} {:>13.4}",
            s.radius,
            c.cant_deficiency,
            w1.y * 1e3,
            w1.psi * 1e3,
            top.y_over_q,
            format!("{k} {side}"),
            nadal,
            tg,
            flanging,
            c.method.as_str(),
            c.residual,
            c.stability_margin
        );
    }
    if solved.iter().any(|s| !(s.result.stability_margin < 0.0)) {
        println!("margin >= 0: the vehicle does not settle at that equilibrium (see the single-radius output)");
    }
}

/// Y/Q and Tγ against the radius: per wheelset the larger of its wheels'.
fn charts(solved: &[Solved]) -> Vec<Chart> {
    let nw = solved.first().map_or(0, |s| s.result.wheelsets.len());
    let per_wheelset = |f: &dyn Fn(&WheelSteady) -> f64| -> Vec<Series> {
        (0..nw)
            .map(|k| Series {
                name: format!("wheelset {}", k + 1),
                points: solved
                    .iter()
                    .map(|s| {
                        let w = &s.result.wheelsets[k];
                        (s.radius, f(&w.left).max(f(&w.right)))
                    })
                    .collect(),
                markers: false,
            })
            .collect()
    };
    vec![
        Chart {
            title: "Y/Q in steady curving (larger of the wheelset's two wheels)".into(),
            x_label: "curve radius R (m)".into(),
            y_label: "Y/Q (1)".into(),
            series: per_wheelset(&|w| w.y_over_q),
        },
        Chart {
            title: "wear number Tγ in steady curving (larger of the wheelset's two wheels)".into(),
            x_label: "curve radius R (m)".into(),
            y_label: "Tγ (N)".into(),
            series: per_wheelset(&|w| w.t_gamma),
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radii_parse_and_space_geometrically() {
        assert_eq!(parse_radii("1200").unwrap(), Radii::One(1200.0));
        assert_eq!(parse_radii("-800").unwrap(), Radii::One(-800.0));
        let Radii::Sweep(r) = parse_radii("300:3000:3").unwrap() else { panic!("not a sweep") };
        // Geometric: the middle radius is the geometric mean sqrt(300·3000).
        assert_eq!(r.len(), 3);
        assert!((r[1] - (300.0f64 * 3000.0).sqrt()).abs() < 1e-9, "{r:?}");
        assert_eq!((r[0], r[2]), (300.0, 3000.0));
        let Radii::Sweep(n) = parse_radii("-3000:-300:2").unwrap() else { panic!("not a sweep") };
        assert_eq!(n, vec![-3000.0, -300.0]);
        for bad in ["", "abc", "0.5", "300:3000", "3000:300:5", "300:3000:1", "-300:3000:4", "300:3000:x", "300:3000:100000", "1:2:3:4"] {
            let e = parse_radii(bad).unwrap_err();
            assert!(e.starts_with("--radius") && e.contains("LO:HI:N"), "{bad}: {e}");
        }
    }
}
