//! Issue 12, point 6 (modelling reach): a negative stiffness where the
//! element declares it, start rates of every coordinate, a speed that
//! changes during `railfmu simulate` (`--ramp`, `--speed-profile`) and the
//! unit Pa. Each is checked against an independent calculation: a hand
//! 1-dof eigenvalue, a finite difference of the output, the FMU driven
//! through the FMI functions with the same speeds, the distance summed by
//! hand, the base units derived by the parser from the unit's spelling.

mod cli_common;
mod fmi_common;

use cli_common::{ok, railfmu_in};
use fmi_common::{Fmu, OK, Slave};
use railfmu::dynamics::{LinearModel, eigen};
use railfmu::simulation::{Causality, Simulation, StepOutcome, Variability};
use railfmu::vehicle::{self, Assembly, BodySpec, Description, ElementSpec, Freedom, Value, units};
use std::path::{Path, PathBuf};

/// A temporary folder, removed at the end.
struct Dir(PathBuf);

impl Dir {
    fn new(label: &str) -> Dir {
        let d = std::env::temp_dir().join(format!("railfmu-reach-{label}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        Dir(d)
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn element(toml_text: &str) -> ElementSpec {
    toml::from_str(toml_text).unwrap()
}

/// Roll inertia of the test body, kg·m², and the stiffness of its roll
/// spring to the ground, N·m/rad.
const I_ROLL: f64 = 2.0e4;
const K_SPRING: f64 = 5.0e5;

/// The two-axle vehicle of Wickens Table 7.3 with one more body, `tilt`,
/// that only rolls: a roll spring `K_SPRING` to the ground and a roll
/// element `preload` of stiffness `k_preload`. Nothing else touches `tilt`,
/// so its roll is a 1-dof oscillator of stiffness K_SPRING + k_preload.
fn with_tilt(k_preload: f64, allow_negative: bool) -> Description {
    let mut desc = vehicle::load("wickens-two-axle").unwrap();
    desc.body.push(BodySpec {
        name: "tilt".into(),
        x: Value::Num(0.0),
        mass: Value::Num(1000.0),
        roll_inertia: Value::Num(I_ROLL),
        yaw_inertia: Value::Num(0.0),
        freedoms: vec![Freedom::Phi],
    });
    desc.element.push(element(&format!("name = \"tilt spring\"\nkind = \"roll\"\na = \"tilt\"\nstiffness = {K_SPRING:e}\n")));
    desc.element.push(element(&format!(
        "name = \"preload\"\nkind = \"roll\"\na = \"tilt\"\nstiffness = {k_preload:e}\nallow_negative = {allow_negative}\n"
    )));
    desc
}

/// The eigenvalue of `model` at 30 m/s nearest to `target`.
fn nearest(model: &LinearModel, target: nalgebra::Complex<f64>) -> nalgebra::Complex<f64> {
    eigen::eigenvalues(model, 30.0).into_iter().min_by(|a, b| (a - target).norm().total_cmp(&(b - target).norm())).unwrap()
}

/// The body preload, −1.35e5 N·m/rad, on a body of roll inertia
/// 2e4 kg·m² held by a 5e5 N·m/rad spring: the stiffness matrix entry is
/// the sum of both (hand value 3.65e5 N·m/rad) and the roll eigenvalues are
/// those of the 1-dof oscillator, ±i·sqrt(3.65e5/2e4) = ±4.2720 i 1/s
/// (without the preload it would be ±5 i). A preload larger than the spring
/// (−6e5) leaves the negative net stiffness −1e5: a real eigenvalue
/// +sqrt(1e5/2e4) = +2.2361 1/s, the divergence the analyses must report.
#[test]
fn negative_roll_stiffness_gives_the_hand_computed_eigenvalues() {
    let k = -1.35e5;
    let asm = Assembly::new(&with_tilt(k, true)).unwrap();
    let model = LinearModel::new(&asm);
    let i = asm.coord("tilt.phi").unwrap();
    let net = K_SPRING + k;
    assert_eq!(model.stiffness()[(i, i)], net, "stiffness matrix entry of tilt.phi");
    let w = (net / I_ROLL).sqrt();
    let lam = nearest(&model, nalgebra::Complex::new(0.0, w));
    assert!((lam.re.abs() + (lam.im - w).abs()) < 1e-9 * w, "eigenvalue {lam} vs the hand value ±{w} i 1/s");

    let k = -6.0e5;
    let model = LinearModel::new(&Assembly::new(&with_tilt(k, true)).unwrap());
    let s = (-(K_SPRING + k) / I_ROLL).sqrt();
    let lam = nearest(&model, nalgebra::Complex::new(s, 0.0));
    assert!(((lam.re - s).abs() + lam.im.abs()) < 1e-9 * s, "eigenvalue {lam} vs the hand value +{s} 1/s");
    assert!(eigen::least_damped(&model, 30.0).re >= s * (1.0 - 1e-9), "the divergence is the least-damped eigenvalue");
}

/// Without `allow_negative` the same element is refused, naming the element,
/// its field and the flag; damping stays ≥ 0 even with the flag.
#[test]
fn negative_stiffness_without_the_flag_is_refused() {
    let e = Assembly::new(&with_tilt(-1.35e5, false)).unwrap_err().to_string();
    assert!(e.contains("'preload'.stiffness") && e.contains("allow_negative = true"), "{e}");
    let e = with_tilt(-1.35e5, false).assemble().unwrap_err().to_string();
    assert!(e.contains("'preload'.stiffness") && e.contains("allow_negative"), "{e}");
    let mut desc = with_tilt(-1.35e5, true);
    desc.element.last_mut().unwrap().damping = Some(Value::Num(-1.0));
    let e = Assembly::new(&desc).unwrap_err().to_string();
    assert!(e.contains("'preload'.damping") && e.contains(">= 0"), "{e}");
    // The flag round-trips through the TOML an FMU stores.
    let desc = with_tilt(-1.35e5, true);
    let back: Description = toml::from_str(&desc.to_toml()).unwrap();
    assert!(back.element.iter().any(|e| e.name == "preload" && e.allow_negative));
    assert_eq!(back, desc);
}

/// End to end through the validation every command and the FMU use
/// (`Description::assemble`, `Simulation::new`): with the flag the vehicle of
/// net roll stiffness −1e5 N·m/rad is accepted, and released at φ = 1e-4 rad
/// the undamped tilt body diverges as φ(t) = 1e-4·cosh(s·t), s = sqrt(1e5/2e4)
/// (hand value at 1 s: 4.7329e-4 rad).
#[test]
fn a_declared_negative_stiffness_runs_and_diverges_as_computed_by_hand() {
    let desc = with_tilt(-6.0e5, true);
    desc.assemble().unwrap();
    let mut sim = Simulation::new(desc).unwrap();
    let start = sim.vr("tilt.phi_start").unwrap();
    sim.set_real(start, 1e-4).unwrap();
    sim.setup_experiment(Some(1e-10), 0.0).unwrap();
    sim.initialize().unwrap();
    let h = 1e-3;
    for k in 0..1000 {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
    }
    let phi = sim.get_real(sim.vr("tilt.phi").unwrap()).unwrap();
    let s = (1e5f64 / I_ROLL).sqrt();
    let hand = 1e-4 * s.cosh();
    assert!((phi - hand).abs() < 1e-6 * hand, "φ(1 s) = {phi} vs hand {hand}");
}

/// Coordinates whose start rates the tests set, with the rates (m/s, rad/s).
const RATES: [(&str, f64); 3] = [("wheelset[1].y", 0.01), ("wheelset[2].psi", -0.004), ("body.phi", 0.002)];

/// The slope at t = 0 of samples y(0), y(h), y(2h): the three-point
/// one-sided difference (−3y0 + 4y1 − y2)/(2h), error h²·y'''/3.
fn slope(y: [f64; 3], h: f64) -> f64 {
    (-3.0 * y[0] + 4.0 * y[1] - y[2]) / (2.0 * h)
}

/// Step of the finite difference, s. For wheelset 1 released at 0.01 m/s
/// the creep damping 2·f22/(m·V) ≈ 430 1/s gives y''' of order
/// 430²·0.01 ≈ 2e3 m/s³: the difference is then exact to 2e3·1e-10/3
/// ≈ 7e-8 m/s, 7e-6 of the rate; the tolerance is 1e-4 of the rate.
const H: f64 = 1e-5;

/// `<coord>_rate_start` releases the vehicle with that rate: the outputs'
/// initial slopes equal the start rates (finite difference of the output in
/// the library simulation), and the rate outputs start at them.
#[test]
fn rate_start_is_the_initial_slope_of_the_free_response() {
    initial_slopes(vehicle::load("wickens-two-axle").unwrap());
}

/// The same in the nonlinear model (linearised coned geometry, linear creep
/// law): its state also starts with [q, q̇].
#[test]
fn rate_start_is_the_initial_slope_in_the_nonlinear_model() {
    let mut desc = vehicle::load("wickens-two-axle").unwrap();
    desc.contact = Some(railfmu::vehicle::ContactSpec::coned("linear"));
    initial_slopes(desc);
}

fn initial_slopes(desc: Description) {
    let mut sim = Simulation::new(desc).unwrap();
    for (c, r) in RATES {
        let vr = sim.vr(&format!("{c}_rate_start")).unwrap_or_else(|| panic!("no {c}_rate_start"));
        sim.set_real(vr, r).unwrap();
    }
    sim.setup_experiment(Some(1e-10), 0.0).unwrap();
    sim.initialize().unwrap();
    let vrs: Vec<u32> = RATES.iter().map(|(c, _)| sim.vr(c).unwrap()).collect();
    let mut y = vec![[0.0; 3]; RATES.len()];
    for k in 0..3 {
        if k > 0 {
            assert_eq!(sim.do_step((k - 1) as f64 * H, H).unwrap(), StepOutcome::Completed);
        }
        for (j, vr) in vrs.iter().enumerate() {
            y[j][k] = sim.get_real(*vr).unwrap();
        }
    }
    for (j, (c, r)) in RATES.iter().enumerate() {
        assert_eq!(y[j][0], 0.0, "{c} starts at 0");
        let d = slope(y[j], H);
        assert!((d - r).abs() < 1e-4 * r.abs(), "{c}: finite-difference slope {d} vs rate start {r}");
    }
}

/// The same through the FMU's functions (fmi2SetReal before initialisation,
/// as fmpy's start values do), and the modelDescription declares each
/// `_rate_start` as a fixed parameter in m/s or rad/s.
#[test]
fn rate_start_in_the_fmu_and_its_model_description() {
    let fmu = Fmu::new("wickens-two-axle");
    let s = Slave::new(&fmu, "rate start");
    assert_eq!(s.setup(Some(1e-10), 0.0, None), OK);
    for (c, r) in RATES {
        assert_eq!(s.set_real(&[fmu.vr(&format!("{c}_rate_start"))], &[r]), OK);
    }
    assert_eq!(s.enter(), OK);
    assert_eq!(s.exit(), OK);
    let vrs: Vec<_> = RATES.iter().map(|(c, _)| fmu.vr(c)).collect();
    let mut y = vec![[0.0; 3]; RATES.len()];
    for k in 0..3 {
        if k > 0 {
            assert_eq!(s.do_step((k - 1) as f64 * H, H), OK);
        }
        for (j, v) in s.reals(&vrs).into_iter().enumerate() {
            y[j][k] = v;
        }
    }
    for (j, (c, r)) in RATES.iter().enumerate() {
        let d = slope(y[j], H);
        assert!((d - r).abs() < 1e-4 * r.abs(), "FMU {c}: finite-difference slope {d} vs rate start {r}");
    }
    assert_eq!(s.terminate(), OK);

    let desc = vehicle::load("wickens-two-axle").unwrap();
    let vars = railfmu::export::variable_table(&desc).unwrap();
    let xml = railfmu::export::model_description_of(&desc).unwrap();
    let asm = desc.assemble().unwrap();
    for c in 0..asm.coords.len() {
        let name = format!("{}_rate_start", railfmu::simulation::variables::coordinate_variable_name(&asm, c));
        let v = vars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"));
        let unit = if asm.coords[c].freedom == Freedom::Y { "m/s" } else { "rad/s" };
        assert_eq!((v.causality, v.variability, v.unit.as_str(), v.start), (Causality::Parameter, Variability::Fixed, unit, Some(0.0)));
        let at = xml.find(&format!("name=\"{name}\"")).unwrap_or_else(|| panic!("{name} not in modelDescription.xml"));
        let entry = &xml[at..at + xml[at..].find("</ScalarVariable>").unwrap()];
        assert!(entry.contains("causality=\"parameter\"") && entry.contains("variability=\"fixed\""), "{entry}");
        assert!(entry.contains(&format!("unit=\"{unit}\"")), "{entry}");
    }
}

/// The columns of a `simulate` CSV, by header name.
fn columns(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let j = header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    rows.iter().map(|r| r[j]).collect()
}

/// Drives the FMU as a co-simulation master does with the speed `v(t)`:
/// V = v(0) before initialisation, then after each step to t_{k+1} V is set
/// to v(t_{k+1}) before the outputs are read. Returns, per communication
/// point, wheelset 1's y and the body's ψ.
fn fmu_history(v: &dyn Fn(f64) -> f64, h: f64, n: usize) -> Vec<[f64; 2]> {
    let fmu = Fmu::new("wickens-two-axle");
    let s = Slave::new(&fmu, "speed history");
    let (vv, y1, psi) = (fmu.vr("V"), fmu.vr("wheelset[1].y"), fmu.vr("body.psi"));
    assert_eq!(s.setup(Some(1e-6), 0.0, None), OK);
    assert_eq!(s.set_real(&[vv], &[v(0.0)]), OK);
    assert_eq!(s.set_real(&[fmu.vr("wheelset[1].y_start")], &[0.002]), OK);
    assert_eq!(s.enter(), OK);
    assert_eq!(s.exit(), OK);
    let mut out = vec![];
    let r = s.reals(&[y1, psi]);
    out.push([r[0], r[1]]);
    for k in 0..n {
        assert_eq!(s.do_step(k as f64 * h, h), OK, "{:?}", s.log.all().last());
        assert_eq!(s.set_real(&[vv], &[v((k + 1) as f64 * h)]), OK);
        let r = s.reals(&[y1, psi]);
        out.push([r[0], r[1]]);
    }
    assert_eq!(s.terminate(), OK);
    out
}

/// Runs `railfmu simulate wickens-two-axle` with `extra` options over
/// 0.4 s in steps of 2 ms from a 2 mm offset; the CSV's columns.
fn simulate(dir: &Path, extra: &[&str]) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut args = vec!["simulate", "wickens-two-axle", "--stop-time", "0.4", "--step", "2e-3", "--start", "wheelset[1].y_start=0.002"];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["-o", "out.csv"]);
    ok(&railfmu_in(dir, &args), "simulate");
    columns(&std::fs::read_to_string(dir.join("out.csv")).unwrap())
}

/// Compares a CLI run with the FMU driven by `v`: the same speeds in the V
/// column, the same history (printed shortest round-trip, so equal bit for
/// bit), and a distance that is the hand sum of the held speeds Σ V(t_k)·h.
fn same_as_fmu(header: &[String], rows: &[Vec<f64>], v: &dyn Fn(f64) -> f64) {
    let (h, n) = (2e-3, 200);
    assert_eq!(rows.len(), n + 1);
    let vcol = column(header, rows, "V");
    let scol = column(header, rows, "s");
    let mut s = 0.0;
    for k in 0..=n {
        assert!((vcol[k] - v(k as f64 * h)).abs() < 1e-12 * vcol[k], "V at row {k}: {} vs {}", vcol[k], v(k as f64 * h));
        assert!((scol[k] - s).abs() < 1e-9 * s.max(1.0), "distance at row {k}: {} vs {s} m", scol[k]);
        s += v(k as f64 * h) * h;
    }
    let fmu = fmu_history(v, h, n);
    let (y, psi) = (column(header, rows, "wheelset[1].y"), column(header, rows, "body.psi"));
    for k in 0..=n {
        assert_eq!([y[k], psi[k]], fmu[k], "row {k} (t = {} s): simulate vs the FMU", k as f64 * h);
    }
    // The speed change shows: the run at the constant start speed differs.
    let constant = fmu_history(&|_| v(0.0), h, n);
    assert!(constant[n] != fmu[n], "the speed history has no effect");
}

/// `simulate --speed 20 --ramp 25` (m/s²: 20 → 30 m/s in 0.4 s) gives the
/// history of the FMU whose V input follows 20 + 25·t.
#[test]
fn simulate_ramp_matches_the_fmu_driven_with_the_same_speeds() {
    let dir = Dir::new("ramp");
    let (header, rows) = simulate(&dir.0, &["--speed", "20", "--ramp", "25"]);
    same_as_fmu(&header, &rows, &|t| 20.0 + 25.0 * t);
    // A ramp that leaves the allowed speeds by --stop-time is refused.
    let out = railfmu_in(&dir.0, &["simulate", "wickens-two-axle", "--speed", "20", "--ramp", "-100", "--stop-time", "0.4"]);
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && e.contains("--ramp -100") && e.contains("--stop-time"), "{e}");
}

/// `--speed-profile` with a header and three rows, linearly interpolated
/// (here by the test itself), gives the FMU's history.
#[test]
fn simulate_speed_profile_matches_the_fmu_driven_with_the_same_speeds() {
    let dir = Dir::new("profile");
    std::fs::write(dir.0.join("v.csv"), "time,speed\n0,20\n0.25,32.5\n# slowing\n0.5,27.5\n").unwrap();
    let (header, rows) = simulate(&dir.0, &["--speed-profile", "v.csv"]);
    let v = |t: f64| if t <= 0.25 { 20.0 + 50.0 * t } else { 32.5 - 20.0 * (t - 0.25) };
    same_as_fmu(&header, &rows, &v);
}

/// Bad profiles are refused with the file's line and what is allowed.
#[test]
fn bad_speed_profiles_are_refused_with_the_line() {
    let dir = Dir::new("bad-profile");
    let cases: [(&str, &[&str]); 7] = [
        ("time,speed\n0,20\n0.1,abc\n0.5,20\n", &["line 3", "speed 'abc'"]),
        ("0,20\n0.2,21,3\n0.5,20\n", &["line 2", "two fields"]),
        ("0,20\n0.2,21\n0.2,22\n0.5,20\n", &["line 3", "does not increase"]),
        ("0,20\n0.2,-5\n0.5,20\n", &["line 2", "must be a speed > 0"]),
        ("velocity,time\n0,20\n", &["line 1", "header time,speed"]),
        ("0,20\n0.3,20\n", &["span 0 … 0.3 s", "t >= 0.4 s (--stop-time"]),
        ("# nothing\n", &["no rows"]),
    ];
    for (text, parts) in cases {
        std::fs::write(dir.0.join("p.csv"), text).unwrap();
        let out = railfmu_in(&dir.0, &["simulate", "wickens-two-axle", "--stop-time", "0.4", "--speed-profile", "p.csv"]);
        let e = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "accepted:\n{text}");
        for p in parts {
            assert!(e.contains(p) && e.contains("--speed-profile p.csv"), "{text:?}: {p:?} not in {e}");
        }
    }
    // Bounded size: a file above 8 MiB is refused before it is parsed.
    let big = "#".repeat(8 << 20) + "\n0,20\n1,20\n";
    std::fs::write(dir.0.join("p.csv"), big).unwrap();
    let out = railfmu_in(&dir.0, &["simulate", "wickens-two-axle", "--stop-time", "0.4", "--speed-profile", "p.csv"]);
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && e.contains("larger than 8388608 bytes"), "{e}");
    // --speed and --speed-profile together are refused by the parser.
    let out = railfmu_in(&dir.0, &["simulate", "wickens-two-axle", "--speed", "20", "--speed-profile", "p.csv"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--speed"));
}

/// The base units of every unit name in the table equal those the parser
/// derives from its spelling (N = kg·m/s², Pa = N/m² …), so the table the
/// modelDescription declares is checked by an independent derivation; Pa
/// and N/m2 are the same dimension, kg·m⁻¹·s⁻².
#[test]
fn unit_table_agrees_with_the_parser() {
    for (name, base) in units::UNITS {
        assert_eq!(units::parse(name), Ok(*base), "unit {name}");
    }
    let pa = units::parse("Pa").unwrap();
    assert_eq!((pa.kg, pa.m, pa.s, pa.rad), (1, -1, -2, 0));
    assert!(pa.same_dimension(units::parse("N/m2").unwrap()));
    assert!(pa.same_dimension(units::parse("kg/m.s2").unwrap()));
    assert!(!pa.same_dimension(units::parse("N/m").unwrap()));
    assert_eq!(units::base("Pa"), Some(pa));
    for (bad, part) in [("N/m/s", "at most one '/'"), ("psi", "unknown unit 'psi'"), ("m0", "power '0'"), ("N..m", "unknown unit ''")] {
        let e = units::parse(bad).unwrap_err();
        assert!(e.contains(part), "{bad}: {e}");
    }
}

/// A parameter in Pa is accepted and the FMU declares the unit with its
/// base units; an unknown unit is refused naming the parameter.
#[test]
fn a_parameter_in_pascal_is_accepted_and_declared() {
    let mut desc = vehicle::load("wickens-two-axle").unwrap();
    desc.parameters
        .insert("G".into(), toml::from_str("value = 8.2e10\nunit = \"Pa\"\ndescription = \"shear modulus of wheel and rail\"").unwrap());
    desc.assemble().unwrap();
    let xml = railfmu::export::model_description_of(&desc).unwrap();
    let at = xml.find("<Unit name=\"Pa\">").unwrap_or_else(|| panic!("no unit Pa in\n{xml}"));
    let unit = &xml[at..at + xml[at..].find("</Unit>").unwrap()];
    assert!(unit.contains("kg=\"1\"") && unit.contains("m=\"-1\"") && unit.contains("s=\"-2\""), "{unit}");
    assert!(xml.contains("name=\"G\"") && xml.contains("unit=\"Pa\""));
    desc.parameters.get_mut("G").unwrap().unit = "N/m3".into();
    let e = desc.assemble().unwrap_err().to_string();
    assert!(e.contains("parameter 'G'.unit") && e.contains("unknown unit 'N/m3'") && e.contains("Pa"), "{e}");
}
