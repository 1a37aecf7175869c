//! Bump stops and piecewise-linear springs and dampers (issue #5 item 2):
//! the nonlinear model adds exactly the force of the characteristic beyond
//! the linear element, and the linear model sees the slope at zero.
//!
//! Independent calculation: a force F on the wheelset's lateral coordinate
//! changes its lateral acceleration by F/m (the wheelset of Table 7.1,
//! m = 1250 kg, on springs to a track-fixed frame has a diagonal inertia
//! matrix), whatever the contact forces at the same state are.

use std::path::Path;

use railfmu::dynamics::LinearModel;
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput};
use railfmu::vehicle::{self, Assembly, ContactSpec, Description};

const M: f64 = 1250.0;
const KY: f64 = 0.23e6;

fn spec() -> ContactSpec {
    ContactSpec { flange_clearance: 0.05, flange_stiffness: 20e6, ..ContactSpec::coned("linear") }
}

/// The built-in wheelset with `extra` TOML keys added to its lateral element.
fn wheelset(extra: &str, drop_stiffness: bool) -> Result<Description, String> {
    let mut text = vehicle::builtin::get("wickens-wheelset").unwrap().to_string();
    let anchor = "stiffness = \"ky\"\ndamping = \"cy\"\n";
    assert!(text.contains(anchor));
    let repl = if drop_stiffness { format!("damping = \"cy\"\n{extra}\n") } else { format!("{anchor}{extra}\n") };
    text = text.replace(anchor, &repl);
    let d = Description::from_toml(&text, "wheelset.toml").map_err(|e| e.to_string())?;
    Assembly::new(&d).map_err(|e| e.to_string())?;
    Ok(d)
}

/// Lateral acceleration ÿ of the wheelset at lateral displacement `y` and
/// rate `yd` (everything else zero), 30 m/s.
fn y_accel(desc: &Description, y: f64, yd: f64) -> f64 {
    let asm = Assembly::new(desc).unwrap();
    let m = NonlinearModel::new(&asm, &spec(), Path::new(".")).unwrap();
    let ws = vec![WheelsetInput::default(); 1];
    let inp = Inputs { speed: 30.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut x = vec![0.0; m.n_states()];
    let iy = asm.coord("w1.y").unwrap();
    x[iy] = y;
    x[m.n_coords() + iy] = yd;
    let mut dx = vec![0.0; m.n_states()];
    m.rhs(&x, &inp, &mut dx);
    dx[m.n_coords() + iy]
}

#[test]
fn bump_stop_adds_its_force_beyond_the_clearance_only() {
    let base = wheelset("", false).unwrap();
    let stop = wheelset("clearance = 0.002\nstop_stiffness = 5e6", false).unwrap();
    for (y, over) in [(0.001, 0.0), (-0.0015, 0.0), (0.003, 0.001), (-0.004, -0.002)] {
        let d = y_accel(&stop, y, 0.0) - y_accel(&base, y, 0.0);
        let expected = -5e6 * over / M;
        assert!((d - expected).abs() < 1e-9 * (1.0 + expected.abs()), "y = {y}: Δÿ = {d}, expected {expected}");
    }
    // the linear model does not see the stop
    let (a, b) = (LinearModel::new(&Assembly::new(&base).unwrap()), LinearModel::new(&Assembly::new(&stop).unwrap()));
    assert_eq!(a.stiffness(), b.stiffness());
}

#[test]
fn force_table_replaces_the_linear_spring() {
    let base = wheelset("", false).unwrap();
    // the same spring as a table: identical equations
    let same = wheelset(&format!("force_table = [[-0.01, {}], [0.0, 0.0], [0.01, {}]]", -KY * 0.01, KY * 0.01), true).unwrap();
    for y in [-0.004, 0.0007, 0.006] {
        let (a, b) = (y_accel(&base, y, 0.0), y_accel(&same, y, 0.0));
        assert!((a - b).abs() < 1e-9 * a.abs().max(1.0), "y = {y}: {a} vs {b}");
    }
    // a progressive spring: ky up to 2 mm, then 2 MN/m
    let f2 = KY * 0.002;
    let prog = wheelset(&format!("force_table = [[-0.01, {}], [0.0, 0.0], [0.002, {f2}], [0.01, {}]]", -KY * 0.01, f2 + 2e6 * 0.008), true)
        .unwrap();
    let y = 0.005;
    let force = f2 + 2e6 * (y - 0.002);
    let d = y_accel(&prog, y, 0.0) - y_accel(&base, y, 0.0);
    let expected = -(force - KY * y) / M;
    assert!((d - expected).abs() < 1e-9 * expected.abs(), "{d} vs {expected}");
    // beyond the last point: extrapolated with the end slope
    let y = 0.012;
    let force = f2 + 2e6 * (y - 0.002);
    let d = y_accel(&prog, y, 0.0) - y_accel(&base, y, 0.0);
    assert!((d + (force - KY * y) / M).abs() < 1e-9 * d.abs());
    // the linear model uses the slope at zero
    let lin = LinearModel::new(&Assembly::new(&prog).unwrap());
    assert_eq!(lin.stiffness(), LinearModel::new(&Assembly::new(&base).unwrap()).stiffness());
}

#[test]
fn damping_table_replaces_the_linear_damper() {
    // 20 kN·s/m up to 0.1 m/s, then 5 kN·s/m (a blow-off valve)
    let table = wheelset("damping_table = [[-1.0, -6500.0], [-0.1, -2000.0], [0.0, 0.0], [0.1, 2000.0], [1.0, 6500.0]]", false);
    // damping = "cy" is kept in the file: both given is an error naming the field
    let e = table.unwrap_err();
    assert!(e.contains("damping_table") && e.contains("not both"), "{e}");
    let text = vehicle::builtin::get("wickens-wheelset").unwrap().replace(
        "stiffness = \"ky\"\ndamping = \"cy\"\n",
        "stiffness = \"ky\"\ndamping_table = [[-1.0, -6500.0], [-0.1, -2000.0], [0.0, 0.0], [0.1, 2000.0], [1.0, 6500.0]]\n",
    );
    let valve = Description::from_toml(&text, "valve.toml").unwrap();
    let base = wheelset("", false).unwrap(); // cy = 0
    for (yd, force) in [(0.05, 1000.0), (0.3, 2000.0 + 5e3 * 0.2), (-0.5, -(2000.0 + 5e3 * 0.4))] {
        let d = y_accel(&valve, 0.0, yd) - y_accel(&base, 0.0, yd);
        assert!((d + force / M).abs() < 1e-9 * (force / M).abs(), "ẏ = {yd}: {d} vs {}", -force / M);
    }
    // linear damping = the slope at zero, 20 kN·s/m
    let lin = LinearModel::new(&Assembly::new(&valve).unwrap());
    let iy = Assembly::new(&valve).unwrap().coord("w1.y").unwrap();
    let d_lin = LinearModel::new(&Assembly::new(&base).unwrap());
    let diff = lin.damping(30.0)[(iy, iy)] - d_lin.damping(30.0)[(iy, iy)];
    assert!((diff - 2e4).abs() < 1e-6, "{diff}");
}

#[test]
fn bad_characteristics_name_the_field_and_the_rule() {
    let cases = [
        ("force_table = [[0.0, 0.0], [0.01, 100.0]]", true, "both sides"),
        ("force_table = [[0.01, 1.0], [-0.01, -1.0]]", true, "increase"),
        ("force_table = [[-0.01, 5.0], [0.01, 7.0]]", true, "origin"),
        ("force_table = [[-0.01, -1.0], [0.01, 1.0]]", false, "not both"),
        ("clearance = 0.002", false, "stop_stiffness"),
        ("stop_stiffness = 1e6", false, "clearance"),
        ("clearance = -0.002\nstop_stiffness = 1e6", false, ">= 0"),
    ];
    for (extra, drop, needle) in cases {
        let r = wheelset(extra, drop);
        let e = r.err().unwrap_or_else(|| panic!("accepted: {extra}"));
        assert!(e.contains(needle) && e.contains("lateral w1-frame"), "{extra}: {e}");
    }
}
