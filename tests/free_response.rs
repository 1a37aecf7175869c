//! The free response of the three-axle vehicle decays at the rate and
//! frequency of its least-damped eigenvalue (an independent check of the
//! time integration against the eigen-analysis; both come from THEORY §3–4,
//! whose matrices reproduce Wickens Table 7.2).

use railfmu::dynamics::{LinearModel, eigen};
use railfmu::simulation::{Simulation, StepOutcome};
use railfmu::vehicle::{self, Assembly};

/// Decay rate σ (1/s) and angular frequency ω (rad/s) of a sampled damped
/// oscillation, from its zero crossings and its interpolated extrema.
fn fit_decay(t: &[f64], y: &[f64]) -> (f64, f64) {
    let mut zeros = Vec::new();
    let mut peaks = Vec::new();
    for i in 1..y.len() - 1 {
        if y[i - 1] < 0.0 && y[i] >= 0.0 {
            zeros.push(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
        }
        let (a, b, c) = (y[i - 1].abs(), y[i].abs(), y[i + 1].abs());
        if b > a && b >= c {
            // Parabola through the three samples.
            let d = (a - c) / (2.0 * (a - 2.0 * b + c));
            let h = t[i] - t[i - 1];
            peaks.push((t[i] + d * h, b - 0.25 * (a - c) * d));
        }
    }
    let period = (zeros[zeros.len() - 1] - zeros[0]) / (zeros.len() - 1) as f64;
    // Least-squares slope of ln|peak| against time.
    let n = peaks.len() as f64;
    let (st, sl) = peaks.iter().fold((0.0, 0.0), |(a, b), (tt, p)| (a + tt, b + p.ln()));
    let (mt, ml) = (st / n, sl / n);
    let (num, den) = peaks.iter().fold((0.0, 0.0), |(a, b), (tt, p)| (a + (tt - mt) * (p.ln() - ml), b + (tt - mt).powi(2)));
    (num / den, 2.0 * std::f64::consts::PI / period)
}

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
    eprintln!("fitted sigma = {sigma:.5} 1/s, omega = {omega:.5} rad/s; eigenvalue {lam:.5}");
    assert!((omega - lam.im.abs()).abs() / lam.im.abs() < 2e-3, "frequency {omega} rad/s vs eigenvalue {lam}");
    assert!((sigma - lam.re).abs() / lam.re.abs() < 1e-2, "decay rate {sigma} 1/s vs eigenvalue {lam}");
}

/// The unrestrained wheelset oscillates at the kinematic (Klingel) frequency
/// V·sqrt(λ/(l r0)) at low speed (THEORY §5; Wickens §1.4).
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
