//! The free response of the three-axle vehicle decays at the rate and
//! frequency of its least-damped eigenvalue (an independent check of the
//! time integration against the eigen-analysis; both come from docs/EQUATIONS.md §3–4,
//! whose matrices reproduce Wickens Table 7.2).

use railfmu::dynamics::{LinearModel, eigen};
use railfmu::simulation::{Simulation, StepOutcome};
use railfmu::vehicle::{self, Assembly};

mod fit_common;
use fit_common::fit_decay;

/// The three-axle vehicle (kt = kyd = 0.1 MN/m) released at 45 m/s from a
/// 3 mm offset: from 2 to 10 s wheelset 1 decays at the least-damped
/// eigenvalue's real part and oscillates at its frequency. Tolerances 1e-4
/// of the rate and 1e-6 of the frequency: ten times the gap the fit leaves
/// (7.5e-6 and 7e-8, the trace of the next mode 2 s after the release).
#[test]
fn free_response_follows_least_damped_eigenvalue() {
    let v = 45.0;
    let mut desc = vehicle::load("wickens-three-axle").unwrap();
    desc.set("kt", 0.1e6).unwrap();
    desc.set("kyd", 0.1e6).unwrap();
    let model = LinearModel::new(&Assembly::new(&desc).unwrap());
    let lam = eigen::least_damped(&model, v);
    // The next mode must be much more damped, or the fit would mix them.
    let ev = eigen::eigenvalues(&model, v);
    let second = ev.iter().rev().find(|e| (e.re - lam.re).abs() > 1e-9).unwrap();
    assert!(second.re < 3.0 * lam.re, "modes not separated: {lam} vs {second}");

    let mut sim = Simulation::new(desc).unwrap();
    let set = |sim: &mut Simulation, name: &str, x: f64| {
        let vr = sim.vr(name).unwrap();
        sim.set_real(vr, x).unwrap();
    };
    set(&mut sim, "V", v);
    set(&mut sim, "wheelset[1].y_start", 0.003);
    sim.setup_experiment(Some(1e-9), 0.0).unwrap();
    sim.initialize().unwrap();
    let y1 = sim.vr("wheelset[1].y").unwrap();
    let (h, skip, stop) = (1e-3, 2.0, 10.0);
    let (mut t, mut y) = (Vec::new(), Vec::new());
    let steps = (stop / h) as usize;
    for k in 0..steps {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
        let tk = (k + 1) as f64 * h;
        if tk >= skip {
            t.push(tk);
            y.push(sim.get_real(y1).unwrap());
        }
    }
    let (sigma, omega) = fit_decay(&t, &y);
    eprintln!("fitted sigma = {sigma:.9} 1/s, omega = {omega:.9} rad/s; eigenvalue {lam:.9}");
    assert!((omega - lam.im.abs()).abs() / lam.im.abs() < 1e-6, "frequency {omega} rad/s vs eigenvalue {lam}");
    assert!((sigma - lam.re).abs() / lam.re.abs() < 1e-4, "decay rate {sigma} 1/s vs eigenvalue {lam}");
}

/// The unrestrained wheelset oscillates at the kinematic (Klingel) frequency
/// V·sqrt(λ/(l r0)) at low speed (docs/EQUATIONS.md §5; Wickens §1.4).
#[test]
fn free_wheelset_has_kinematic_frequency() {
    let mut desc = vehicle::load("wickens-wheelset").unwrap();
    for p in ["ky", "kpsi"] {
        desc.set(p, 0.0).unwrap();
    }
    // The simplified wheelset of §1.4: no gravitational, spin or gyroscopic terms.
    for p in ["delta0", "epsilon", "f23", "Iy"] {
        desc.set(p, 0.0).unwrap();
    }
    let model = LinearModel::new(&Assembly::new(&desc).unwrap());
    let (v, lambda, l, r0): (f64, f64, f64, f64) = (5.0, 0.1143, 0.7452, 0.45);
    let kinematic = v * (lambda / (l * r0)).sqrt();
    let osc = eigen::eigenvalues(&model, v).into_iter().filter(|e| e.im > 0.0).min_by(|a, b| a.re.abs().total_cmp(&b.re.abs())).unwrap();
    // At 5 m/s inertia shifts the frequency by well under 1 %.
    assert!((osc.im - kinematic).abs() / kinematic < 5e-3, "{osc} vs kinematic {kinematic}");
}
