//! The hunting limit cycle of the three-axle vehicle above its linear
//! bifurcation speed. Source: Wickens (2003) §7.5, Fig 7.12 and docs/EQUATIONS.md §6–7:
//! with h1 = 3 m the steering mode crosses at V_B ≈ 166.7 m/s (book 168.4);
//! above it the oscillation grows until bounded by the nonlinearity — the
//! book shows about 5 mm at 178 m/s and 7.46 Hz.

use std::path::Path;

use railfmu::dynamics::integrate::{Dopri5, Tolerance};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput, WheelsetOutput};
use railfmu::dynamics::{LinearModel, eigen};
use railfmu::vehicle::{self, Assembly, ContactSpec};

fn spec(law: &str, profiles: Option<(&str, &str)>) -> ContactSpec {
    ContactSpec {
        wheel: profiles.map(|p| p.0.to_string()),
        rail: profiles.map(|p| p.1.to_string()),
        inclination: profiles.map(|_| 0.0),
        flange_stiffness: 20e6,
        ..ContactSpec::coned(law)
    }
}

/// Runs from a 1 mm offset of the leading wheelset; returns the amplitude
/// (half peak-to-peak) and frequency of y1 over the last `window` seconds.
fn run(m: &NonlinearModel, v: f64, t_end: f64, window: f64) -> (f64, f64, f64) {
    let ws = vec![WheelsetInput::default(); 3];
    let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut x = vec![0.0; m.n_states()];
    x[0] = 1e-3;
    let mut solver = Dopri5::new(m.n_states());
    let tol = Tolerance { rel: 1e-7, abs: 1e-10 };
    let h = 2e-4;
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    let mut zeros = Vec::new();
    let mut prev = x[0];
    let mut util: f64 = 0.0;
    let mut out = [WheelsetOutput::default(); 3];
    for k in 0..(t_end / h) as usize {
        let t0 = k as f64 * h;
        solver.integrate(&mut rhs, t0, t0 + h, &mut x, tol).unwrap();
        if t0 + h > t_end - window {
            lo = lo.min(x[0]);
            hi = hi.max(x[0]);
            if prev < 0.0 && x[0] >= 0.0 {
                zeros.push(t0 + h * (-prev) / (x[0] - prev));
            }
            m.outputs(&x, &inp, &mut out);
            util = util.max(out[0].left.utilisation);
        }
        prev = x[0];
    }
    let f = if zeros.len() > 1 { (zeros.len() - 1) as f64 / (zeros[zeros.len() - 1] - zeros[0]) } else { 0.0 };
    (0.5 * (hi - lo), f, util)
}

/// Linear creep (Kalker, f11 … f33 of Table 7.1) on the coned geometry with
/// a 7 mm flange clearance and a 20 MN/m flange spring: the steering mode,
/// unstable at 178 m/s (linear eigenvalue ≈ +0.71 ± 48.36i, 7.70 Hz), grows
/// into a flange-bounded limit cycle. Measured: about 6.9 mm at 7.72 Hz,
/// the same over the last two seconds of a 10 s run. (With
/// Shen–Hedrick–Elkins saturation at μ = 0.3 the cycle is 8.4 mm at 6.5 Hz:
/// saturation softens the creep forces and lowers the frequency.)
#[test]
fn three_axle_limit_cycle_above_bifurcation_speed() {
    let mut desc = vehicle::load("wickens-three-axle").unwrap();
    desc.set("h1", 3.0).unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let lin = LinearModel::new(&asm);
    let v = 178.0;
    let lam = eigen::least_damped(&lin, v);
    let f_lin = lam.im.abs() / (2.0 * std::f64::consts::PI);
    eprintln!("linear least-damped eigenvalue at {v} m/s: {lam:.4} ({f_lin:.3} Hz)");
    assert!(lam.re > 0.0, "unstable above V_B");
    let m = NonlinearModel::new(&asm, &spec("linear", None), Path::new(".")).unwrap();
    let (a1, f1, _) = run(&m, v, 9.0, 1.0);
    let (a2, f2, util) = run(&m, v, 10.0, 1.0);
    eprintln!(
        "coned + flange spring, linear creep: amplitude {:.3} mm at {f1:.3} Hz (8–9 s), {:.3} mm at {f2:.3} Hz (9–10 s), peak utilisation {util:.3}",
        a1 * 1e3,
        a2 * 1e3
    );
    assert!(a2 > 5e-3 && a2 < 10e-3, "a flange-bounded oscillation: {a2}");
    assert!((a2 - a1).abs() < 0.03 * a2, "sustained: {a1} then {a2}");
    assert!((f2 - f_lin).abs() < 0.05 * f_lin, "near the linear steering frequency: {f2} Hz vs {f_lin} Hz");
    if std::env::var("LC_EXPLORE").is_ok() {
        for law in ["shen-hedrick-elkins", "polach"] {
            for vv in [170.0, 178.0, 190.0] {
                let m = NonlinearModel::new(&asm, &spec(law, None), Path::new(".")).unwrap();
                let (amp, f, util) = run(&m, vv, 10.0, 1.0);
                eprintln!("{law} {vv} m/s: {:.3} mm at {f:.3} Hz, peak utilisation {util:.3}", amp * 1e3);
            }
        }
    }
}
