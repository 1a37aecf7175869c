//! `railfmu geometry`: contact functions of a wheel/rail profile pair, the
//! equivalent conicity at 2, 3 and 4 mm, the flangeway clearance, and an
//! optional plot (PNG, or SVG when the file name ends in `.svg`).
//!
//! Rail inclination: `--inclination` is the slope (tangent) by which the
//! rail profile is rotated towards the track centre, e.g. 0.025 for 1:40,
//! or `auto` (the default). `auto` estimates the cant already contained in
//! the rail file from the symmetry of its head: a file that is already
//! inclined by more than 1:100 (such as the Manchester benchmark's
//! `MBench_UIC60_v3.prr`, about 1:41) is used as it is; an upright file is
//! inclined 1:40. Pass `--inclination 0` to use any file exactly as given.
//!
//! `--table-out FILE.csv` also writes the contact-function table on the
//! command's grid as a table file ([`railfmu::contact::table_file`]) with
//! the profiles' hashes and every setting as its provenance. With
//! `--ymax 0.012 --step 0.00005` (the nonlinear model's grid) and the
//! vehicle file's `[contact]` gauge, back-to-back distance and inclination
//! it is bit for bit the table the nonlinear model builds from the profiles.

use super::CliResult;
use railfmu::contact::geometry::WheelsetGeometry;
use railfmu::contact::profile::{CurveOptions, Profile, ProfileKind};
use railfmu::contact::read::read_profile;
use railfmu::contact::report::GeometryReport;
use railfmu::contact::setup::{ContactSetup, WheelSpacing};
use railfmu::contact::table::{ContactTable, Side, TableOptions};
use railfmu::contact::table_file::{self, Provenance};
use std::path::{Path, PathBuf};

/// Arguments of `railfmu geometry`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Wheel profile (.prw SIMPACK, .csv/.txt two columns y z in mm).
    #[arg(long)]
    pub wheel: PathBuf,
    /// Rail profile (.prr SIMPACK, .ban MiniProf, .csv/.txt in mm).
    #[arg(long)]
    pub rail: PathBuf,
    /// Track gauge, m, measured --gauge-depth below the rail top.
    #[arg(long, default_value_t = 1.435)]
    pub gauge: f64,
    /// Depth below the rail top at which the gauge is measured, m.
    #[arg(long, default_value_t = 0.014)]
    pub gauge_depth: f64,
    /// Back-to-back distance of the wheels (between flange backs), m.
    #[arg(long, default_value_t = 1.360)]
    pub back_to_back: f64,
    /// Distance from the flange back to the tape circle in the wheel profile, m.
    #[arg(long, default_value_t = 0.070)]
    pub flange_back: f64,
    /// Nominal rolling radius at the tape circle, m.
    #[arg(long, default_value_t = 0.46)]
    pub radius: f64,
    /// Central rolling radius, m, in place of --radius: the tape-circle radius is chosen so
    /// that the wheels roll on R0 at the centre, as the nonlinear model does for a wheelset of
    /// this r0 (with --ymax 0.012 --step 0.00005, --table-out then writes that model's table).
    #[arg(long, conflicts_with = "radius")]
    pub r0: Option<f64>,
    /// Rail inclination as a slope applied to the rail file (0.025 = 1:40, 0 = use as given), or `auto`:
    /// a file already inclined by more than 1:100 (detected from its head's symmetry) is used as
    /// given, an upright one is inclined 1:40.
    #[arg(long, default_value = "auto")]
    pub inclination: String,
    /// Half range of the lateral displacement, m.
    #[arg(long, default_value_t = 0.010)]
    pub ymax: f64,
    /// Grid step of the contact-function table, m.
    #[arg(long, default_value_t = 5e-5)]
    pub step: f64,
    /// Step of the rows printed in the text table, m [default: 0.0005] (not with --json, which has every row).
    #[arg(long, value_name = "PRINT_STEP")]
    pub print_step: Option<f64>,
    /// Smoothing parameter λ of the profile splines, m³ (0 interpolates).
    #[arg(long, default_value_t = 0.0)]
    pub smooth: f64,
    /// Contact angle that marks flange contact for the flangeway clearance, rad.
    #[arg(long, default_value_t = std::f64::consts::FRAC_PI_4)]
    pub flange_angle: f64,
    /// Print JSON (SI units) instead of the text report.
    #[arg(long)]
    pub json: bool,
    /// Write a plot: Δr(y), contact angles and contact points on both profiles (.png or .svg).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Write the contact-function table (every row of the --ymax/--step grid, both candidate points
    /// per wheel, SI units) as a railfmu contact-table CSV file with the profiles' SHA-256 and every setting.
    /// The nonlinear model builds its table with --ymax 0.012 --step 0.00005.
    #[arg(long, value_name = "FILE.csv")]
    pub table_out: Option<PathBuf>,
}

/// How the rail inclination was chosen.
#[derive(Debug, Clone, Copy, serde::Serialize)]
struct Inclination {
    /// Cant found in the rail file, as a slope (None: head not measurable).
    detected: Option<f64>,
    /// Slope by which the rail was rotated.
    applied: f64,
    /// True when chosen by `auto`.
    auto: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    check_positive("--gauge", args.gauge)?;
    check_positive("--back-to-back", args.back_to_back)?;
    check_positive("--radius", args.radius)?;
    check_positive("--ymax", args.ymax)?;
    check_positive("--step", args.step)?;
    let print_step = args.print_step.unwrap_or(5e-4);
    check_positive("--print-step", print_step)?;
    if args.json && args.print_step.is_some() {
        return Err("--print-step: only used for the text table; --json has every row of the --step grid".into());
    }
    if !(args.gauge_depth.is_finite() && args.gauge_depth >= 0.0) {
        return Err(format!("--gauge-depth {}: must be a depth ≥ 0 m below the rail top", args.gauge_depth).into());
    }
    if !(args.flange_angle > 0.0 && args.flange_angle < std::f64::consts::FRAC_PI_2) {
        return Err(format!("--flange-angle {}: allowed 0 < angle < π/2 rad", args.flange_angle).into());
    }
    let wheel = load(&args.wheel, ProfileKind::Wheel, "--wheel")?;
    let rail = load(&args.rail, ProfileKind::Rail, "--rail")?;
    warn_wheel_origin(&wheel, args.flange_back);
    let incl = inclination(&args.inclination, &rail)?;
    let setup = ContactSetup {
        gauge: args.gauge,
        gauge_depth: args.gauge_depth,
        rail_rotation: incl.applied.atan(),
        wheel_spacing: WheelSpacing::BackToBack { distance: args.back_to_back, flange_back_y: -args.flange_back },
        nominal_radius: args.radius,
        curve: CurveOptions { smoothing: args.smooth, ..CurveOptions::default() },
    };
    let (geometry, setup) = match args.r0 {
        Some(r0) => {
            check_positive("--r0", r0)?;
            let g = WheelsetGeometry::symmetric_for_rolling_radius(&wheel, &rail, &setup, r0)?;
            let s = g.setup;
            (g, s)
        }
        None => (WheelsetGeometry::symmetric(&wheel, &rail, &setup)?, setup),
    };
    let options = TableOptions { ymax: args.ymax, step: args.step };
    let (report, table) = GeometryReport::compute(&geometry, &options, args.flange_angle)?;
    if let Some(path) = &args.plot {
        super::geometry::plot::write(path, &geometry, &table, &report)?;
    }
    if let Some(path) = &args.table_out {
        write_table(args, path, &setup, &options, &table)?;
    }
    if args.json {
        let out = serde_json::json!({
            "wheel": args.wheel.display().to_string(),
            "rail": args.rail.display().to_string(),
            "setup": setup,
            "rail_inclination": incl,
            "table": report.table,
            "jumps": report.jumps,
            "equivalent_conicity": report.equivalent_conicity,
            "conicity_curve": report.conicity_curve,
            "klingel_conicity": report.klingel_conicity,
            "flangeway_clearance": report.flangeway_clearance,
            "linear": report.linear,
            "axle_height": report.axle_height,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        print_text(args, print_step, &setup, &incl, &report, &table);
    }
    Ok(())
}

/// Writes the table with its provenance: the profile files' names and
/// hashes (of the bytes read now) and the set-up and grid used.
fn write_table(args: &Args, path: &Path, setup: &ContactSetup, options: &TableOptions, table: &ContactTable) -> CliResult {
    let bytes = |p: &Path, option: &str| std::fs::read(p).map_err(|e| format!("{option} {}: {e}", p.display()));
    let (wheel, rail) = (bytes(&args.wheel, "--wheel")?, bytes(&args.rail, "--rail")?);
    let provenance = Provenance::new(&args.wheel, &wheel, &args.rail, &rail, setup, options);
    table_file::write_path(path, table, Some(&provenance)).map_err(|e| format!("--table-out: {e}"))?;
    eprintln!("wrote {} ({} rows, fingerprint {})", path.display(), table.rows.len(), table_file::fingerprint(table));
    if *options != MODEL_GRID {
        eprintln!(
            "note: the nonlinear model builds its table from profiles with --ymax {} --step {}; this one is ±{} m in steps of {} m",
            MODEL_GRID.ymax, MODEL_GRID.step, options.ymax, options.step
        );
    }
    Ok(())
}

/// The grid of the table the nonlinear model builds from profiles
/// (`TABLE_YMAX`, `TABLE_STEP` of `dynamics::nonlinear`; the test
/// `contact_table_file` checks that the two agree).
const MODEL_GRID: TableOptions = TableOptions { ymax: 0.012, step: 5e-5 };

fn check_positive(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 { Ok(()) } else { Err(format!("{name} {v}: must be a positive number (m)")) }
}

fn load(path: &Path, kind: ProfileKind, option: &str) -> Result<Profile, String> {
    let p = read_profile(path, Some(kind)).map_err(|e| format!("{option}: {e}"))?;
    // A SIMPACK header that says the other kind is a likely mix-up.
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let wrong = match kind {
        ProfileKind::Wheel => ext.eq_ignore_ascii_case("prr") || ext.eq_ignore_ascii_case("ban"),
        ProfileKind::Rail => ext.eq_ignore_ascii_case("prw"),
    };
    if wrong {
        return Err(format!(
            "{option} {}: this is a {} profile file",
            path.display(),
            if kind == ProfileKind::Wheel { "rail" } else { "wheel" }
        ));
    }
    Ok(p)
}

/// Warns (stderr) when a wheel profile does not look like one in SIMPACK's
/// convention (origin on the tape circle, flange on negative y, flange back
/// `flange_back` from the origin): the wheel would then be misplaced.
fn warn_wheel_origin(wheel: &Profile, flange_back: f64) {
    let (ymin, _) = wheel.y_range();
    let (_, _, _, y_flange) = wheel.z_extremes();
    if y_flange > 0.0 || (ymin + flange_back).abs() > 0.010 {
        eprintln!(
            "warning: {}: flange tip at y = {:.1} mm and flange back at {:.1} mm; railfmu expects the origin on the tape circle with the flange back at −{:.1} mm (--flange-back). The wheel may be misplaced.",
            wheel.name,
            y_flange * 1e3,
            ymin * 1e3,
            flange_back * 1e3
        );
    }
}

fn inclination(arg: &str, rail: &Profile) -> Result<Inclination, String> {
    let detected = rail.estimate_cant().map(f64::tan);
    if arg.trim().eq_ignore_ascii_case("auto") {
        let applied = match detected {
            Some(d) if d.abs() > 0.01 => 0.0,
            _ => 0.025,
        };
        return Ok(Inclination { detected, applied, auto: true });
    }
    let v: f64 = arg
        .trim()
        .parse()
        .map_err(|_| format!("--inclination {arg}: allowed `auto` or a slope such as 0.025 (1:40) or 0 (rail file already inclined)"))?;
    if !(v.is_finite() && v.abs() < 0.2) {
        return Err(format!("--inclination {arg}: allowed slopes |s| < 0.2 (e.g. 0.025 = 1:40, 0.05 = 1:20)"));
    }
    Ok(Inclination { detected, applied: v, auto: false })
}

fn ratio(s: f64) -> String {
    if s.abs() < 1e-6 { "none".into() } else { format!("1:{:.1}", 1.0 / s) }
}

fn print_text(args: &Args, print_step: f64, setup: &ContactSetup, incl: &Inclination, r: &GeometryReport, table: &ContactTable) {
    println!("wheel: {}", args.wheel.display());
    println!("rail:  {}", args.rail.display());
    println!(
        "gauge {:.4} m at {:.0} mm below the rail top, back-to-back {:.4} m (tape circles {:.4} m apart), nominal radius {:.4} m",
        setup.gauge,
        setup.gauge_depth * 1e3,
        args.back_to_back,
        2.0 * setup.wheel_spacing.tape_circle_offset(),
        setup.nominal_radius
    );
    let det = incl.detected.map(ratio).unwrap_or_else(|| "not measurable".into());
    println!(
        "rail inclination: file {det}; applied {}{}",
        ratio(incl.applied),
        if incl.auto { " (auto: a file inclined by more than 1:100 is used as it is, an upright one is inclined 1:40)" } else { "" }
    );
    println!();
    println!("contact functions (left wheel at +y; roll positive lifts the left wheel; z down from the central position)");
    println!(
        "{:>7} {:>9} {:>9} {:>8} {:>7} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}",
        "y", "r_L", "r_R", "Δr", "δ_L", "δ_R", "φ", "z", "wheel_L", "rail_L", "wheel_R", "rail_R"
    );
    println!(
        "{:>7} {:>9} {:>9} {:>8} {:>7} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}",
        "mm", "mm", "mm", "mm", "deg", "deg", "mrad", "mm", "mm", "mm", "mm", "mm"
    );
    let every = ((print_step / table.step).round() as usize).max(1);
    let half = (table.rows.len() - 1) / 2;
    for (i, row) in table.rows.iter().enumerate() {
        if (i as i64 - half as i64).rem_euclid(every as i64) != 0 {
            continue;
        }
        println!(
            "{:>7.2} {:>9.3} {:>9.3} {:>8.3} {:>7.2} {:>7.2} {:>8.3} {:>8.3} {:>8.2} {:>8.2} {:>8.2} {:>8.2}",
            row.y * 1e3,
            row.r_left * 1e3,
            row.r_right * 1e3,
            (row.r_left - row.r_right) * 1e3,
            row.delta_left.to_degrees(),
            row.delta_right.to_degrees(),
            row.roll * 1e3,
            row.z * 1e3,
            row.wheel_y_left * 1e3,
            row.rail_y_left * 1e3,
            row.wheel_y_right * 1e3,
            row.rail_y_right * 1e3
        );
    }
    println!();
    if r.jumps.is_empty() {
        println!("contact jumps: none");
    } else {
        println!("contact jumps (two-point contact):");
        for j in &r.jumps {
            println!(
                "  {:<5} y = {:+8.3} mm: wheel {:+7.2} → {:+7.2} mm, rail {:+7.2} → {:+7.2} mm, δ {:5.1}° → {:5.1}°",
                if j.side == Side::Left { "left" } else { "right" },
                j.y * 1e3,
                j.wheel_y_below * 1e3,
                j.wheel_y_above * 1e3,
                j.rail_y_below * 1e3,
                j.rail_y_above * 1e3,
                j.delta_below.to_degrees(),
                j.delta_above.to_degrees()
            );
        }
    }
    println!();
    println!("equivalent conicity (EN 15302 harmonic linearisation of Δr; Klingel wavelength):");
    for p in &r.equivalent_conicity {
        let k =
            r.klingel_conicity.iter().find(|k| k.amplitude == p.amplitude).map(|k| format!("{:.3}", k.value)).unwrap_or_else(|| "—".into());
        println!("  amplitude {:.0} mm: λe = {:.3}   (Klingel {k})", p.amplitude * 1e3, p.value);
    }
    let fc = |v: Option<f64>| v.map(|v| format!("{:.2} mm", v * 1e3)).unwrap_or_else(|| "no flange contact within the table".into());
    println!();
    println!(
        "flangeway clearance (contact angle ≥ {:.0}°): left {}, right {}",
        r.flangeway_clearance.threshold.to_degrees(),
        fc(r.flangeway_clearance.left),
        fc(r.flangeway_clearance.right)
    );
    let max_flange = table.rows.iter().map(|row| row.delta_left.max(row.delta_right)).fold(0.0_f64, f64::max);
    println!("largest contact angle in the table: {:.1}°", max_flange.to_degrees());
    let l = &r.linear;
    println!();
    println!(
        "linear model (±{:.1} mm): r0 = {:.4} m, l = {:.4} m, δ0 = {:.4} rad, λ = {:.4}, ε = {:.3}, σ = {:.4}, φ_y = {:.4} rad/m",
        l.difference_half_width * 1e3,
        l.r0,
        l.l,
        l.delta0,
        l.lambda,
        l.epsilon,
        l.sigma,
        l.roll_slope
    );
}

mod plot {
    //! The geometry plot: Δr(y), contact angles, and the contact points on
    //! the wheel and rail profiles, coloured by y.

    use plotters::coord::Shift;
    use plotters::prelude::*;
    use railfmu::contact::geometry::WheelsetGeometry;
    use railfmu::contact::report::GeometryReport;
    use railfmu::contact::table::ContactTable;
    use std::path::Path;

    type PlotResult = Result<(), Box<dyn std::error::Error>>;

    /// Writes the plot; SVG when the name ends in `.svg`, PNG otherwise.
    pub fn write(path: &Path, g: &WheelsetGeometry, t: &ContactTable, r: &GeometryReport) -> PlotResult {
        let svg = path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("svg"));
        let size = (1400, 1000);
        if svg {
            draw(SVGBackend::new(path, size).into_drawing_area(), g, t, r)
        } else {
            draw(BitMapBackend::new(path, size).into_drawing_area(), g, t, r)
        }
        .map_err(|e| format!("--plot {}: {e}", path.display()).into())
    }

    fn colour(y: f64, ymax: f64) -> RGBColor {
        // Blue (−ymax) through green to red (+ymax).
        let f = (0.5 + 0.5 * y / ymax).clamp(0.0, 1.0);
        let hsl = HSLColor(0.66 * (1.0 - f), 0.9, 0.45);
        let (r, g, b) = hsl.rgb();
        RGBColor(r, g, b)
    }

    fn err<E: std::fmt::Display>(e: E) -> String {
        e.to_string()
    }

    fn draw<DB: DrawingBackend>(
        root: DrawingArea<DB, Shift>,
        g: &WheelsetGeometry,
        t: &ContactTable,
        r: &GeometryReport,
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(err)?;
        let (top, bottom) = root.split_vertically(480);
        let top = top.split_evenly((1, 2));
        let bottom = bottom.split_evenly((1, 2));
        let ymax_mm = t.ymax() * 1e3;
        let font = ("sans-serif", 22);

        // Δr(y).
        let dr: Vec<(f64, f64)> = t.rows.iter().map(|w| (w.y * 1e3, (w.r_left - w.r_right) * 1e3)).collect();
        let dmax = dr.iter().map(|p| p.1.abs()).fold(0.1, f64::max) * 1.05;
        let mut c = ChartBuilder::on(&top[0])
            .caption("rolling radius difference Δr = r_L − r_R", font)
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(-ymax_mm..ymax_mm, -dmax..dmax)
            .map_err(err)?;
        c.configure_mesh().x_desc("wheelset lateral displacement y (mm)").y_desc("Δr (mm)").draw().map_err(err)?;
        c.draw_series(LineSeries::new(dr, BLUE.stroke_width(2)))
            .map_err(err)?
            .label("Δr(y)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        for p in &r.equivalent_conicity {
            let lam = p.value;
            c.draw_series(LineSeries::new(
                vec![(-p.amplitude * 1e3, -2.0 * lam * p.amplitude * 1e3), (p.amplitude * 1e3, 2.0 * lam * p.amplitude * 1e3)],
                BLACK.mix(0.5).stroke_width(1),
            ))
            .map_err(err)?;
        }
        c.draw_series(std::iter::once(PathElement::new(vec![(0.0, 0.0), (0.0, 0.0)], BLACK.mix(0.5))))
            .map_err(err)?
            .label("2λe·y at 2, 3, 4 mm")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.5)));
        c.configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;

        // Contact angles.
        let dl: Vec<(f64, f64)> = t.rows.iter().map(|w| (w.y * 1e3, w.delta_left.to_degrees())).collect();
        let drr: Vec<(f64, f64)> = t.rows.iter().map(|w| (w.y * 1e3, w.delta_right.to_degrees())).collect();
        let amax = dl.iter().chain(&drr).map(|p| p.1).fold(5.0, f64::max) * 1.08;
        let mut c = ChartBuilder::on(&top[1])
            .caption("contact angles", font)
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(-ymax_mm..ymax_mm, 0.0..amax)
            .map_err(err)?;
        c.configure_mesh().x_desc("wheelset lateral displacement y (mm)").y_desc("δ (deg)").draw().map_err(err)?;
        c.draw_series(LineSeries::new(dl, RED.stroke_width(2)))
            .map_err(err)?
            .label("δ left")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        c.draw_series(LineSeries::new(drr, BLUE.stroke_width(2)))
            .map_err(err)?
            .label("δ right")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        c.configure_series_labels()
            .position(SeriesLabelPosition::UpperMiddle)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;

        // Contact points on the wheel profile (left wheel: circles, right: crosses).
        let side = &g.left;
        let (wlo, whi) = side.wheel.domain();
        let wheel: Vec<(f64, f64)> =
            (0..=600).map(|i| wlo + (whi - wlo) * i as f64 / 600.0).map(|s| (s * 1e3, -side.wheel.eval(s).z * 1e3)).collect();
        let (zlo, zhi) = wheel.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.1), b.max(p.1)));
        let mut c = ChartBuilder::on(&bottom[0])
            .caption("contact points on the wheel (● left, × right wheel)", font)
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(wlo * 1e3 - 2.0..whi * 1e3 + 2.0, zlo - 3.0..zhi + 3.0)
            .map_err(err)?;
        c.configure_mesh().x_desc("wheel profile y (mm, field side +)").y_desc("−z = r_nom − r (mm)").draw().map_err(err)?;
        c.draw_series(LineSeries::new(wheel, BLACK.stroke_width(2))).map_err(err)?;
        let ymax = t.ymax();
        c.draw_series(
            t.rows
                .iter()
                .map(|w| Circle::new((w.wheel_y_left * 1e3, -g.left.wheel.eval(w.wheel_y_left).z * 1e3), 4, colour(w.y, ymax).filled())),
        )
        .map_err(err)?;
        c.draw_series(t.rows.iter().map(|w| {
            Cross::new((w.wheel_y_right * 1e3, -g.right.wheel.eval(w.wheel_y_right).z * 1e3), 5, colour(-w.y, ymax).stroke_width(2))
        }))
        .map_err(err)?;

        // Contact points on the rail profile.
        let rail = &g.left;
        let (rlo, rhi) = rail.rail.domain();
        let prof: Vec<(f64, f64)> =
            (0..=600).map(|i| rlo + (rhi - rlo) * i as f64 / 600.0).map(|u| (u * 1e3, -rail.rail.eval(u).z * 1e3)).collect();
        let (zlo, zhi) = prof.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.1), b.max(p.1)));
        let mut c = ChartBuilder::on(&bottom[1])
            .caption("on the rail, inclined as used (colour: shift towards the flange, blue −ymax … red +ymax)", ("sans-serif", 19))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(rlo * 1e3 - 2.0..rhi * 1e3 + 2.0, zlo - 3.0..zhi + 3.0)
            .map_err(err)?;
        c.configure_mesh().x_desc("rail profile y (mm, field side +)").y_desc("−z (mm, up from the rail top)").draw().map_err(err)?;
        c.draw_series(LineSeries::new(prof, BLACK.stroke_width(2))).map_err(err)?;
        c.draw_series(
            t.rows
                .iter()
                .map(|w| Circle::new((w.rail_y_left * 1e3, -g.left.rail.eval(w.rail_y_left).z * 1e3), 4, colour(w.y, ymax).filled())),
        )
        .map_err(err)?;
        c.draw_series(t.rows.iter().map(|w| {
            Cross::new((w.rail_y_right * 1e3, -g.right.rail.eval(w.rail_y_right).z * 1e3), 5, colour(-w.y, ymax).stroke_width(2))
        }))
        .map_err(err)?;
        root.present().map_err(err)?;
        Ok(())
    }
}
