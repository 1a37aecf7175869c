//! Issue #6: a slow speed ramp through the FMU engine. A longitudinal train
//! model would hand the vehicle a new speed `V` every communication step;
//! here `Simulation` is driven the same way through `set_real` between
//! `do_step`s. The vehicle is the three-axle vehicle of Wickens (2003) §7.5
//! (h1 = 3 m) run by the nonlinear model with the linear creep law and the
//! flange moved 50 mm out, so that its small motions follow the linear
//! equations: the oscillation of the leading wheelset must start to grow
//! where the linear eigen-analysis (`stability::critical_speeds`, what
//! `railfmu critical-speed` prints) puts the bifurcation speed V_B.
//!
//! The ramp's lag: on a slow ramp the envelope follows
//! `A(t) = A0·exp(∫ Re λ(V(τ)) dτ)`, so the amplitude keeps shrinking until
//! V passes V_B and only becomes visible again well above it. What marks
//! V_B without lag is the sign change of the envelope's growth rate
//! `d ln A/dt = Re λ(V(t))`, i.e. the envelope's minimum; it is found here
//! from a quadratic least-squares fit of ln A against time (valid while
//! Re λ is close to linear in V, which holds over a few m/s).

use railfmu::dynamics::stability::{self, BifurcationKind};
use railfmu::dynamics::{LinearModel, eigen};
use railfmu::simulation::variables::is_nonlinear;
use railfmu::simulation::{Simulation, StepOutcome};
use railfmu::vehicle::{self, Assembly};
use std::path::Path;

/// Least-squares fit y ≈ c0 + c1·t + c2·t² (normal equations, t centred).
fn quadratic_fit(t: &[f64], y: &[f64]) -> [f64; 3] {
    let tm = t.iter().sum::<f64>() / t.len() as f64;
    let mut m = [[0.0f64; 4]; 3];
    for (&ti, &yi) in t.iter().zip(y) {
        let u = ti - tm;
        let p = [1.0, u, u * u];
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] += p[r] * p[c];
            }
            m[r][3] += p[r] * yi;
        }
    }
    // Gauss–Jordan on the 3 × 3 system.
    for k in 0..3 {
        let piv = m[k][k];
        let pivot_row = m[k].map(|v| v / piv);
        m[k] = pivot_row;
        for (r, row) in m.iter_mut().enumerate() {
            if r != k {
                let f = row[k];
                for (v, p) in row.iter_mut().zip(&pivot_row) {
                    *v -= f * p;
                }
            }
        }
    }
    // Back to uncentred coefficients.
    let (a, b, c) = (m[0][3], m[1][3], m[2][3]);
    [a - b * tm + c * tm * tm, b - 2.0 * c * tm, c]
}

#[test]
fn slow_ramp_grows_from_the_linear_bifurcation_speed() {
    let mut desc = vehicle::load("examples/vehicles/three-axle-nonlinear.toml").unwrap();
    desc.set("h1", 3.0).unwrap();
    {
        let c = desc.contact.as_mut().unwrap();
        c.creep_law = "linear".into();
        c.flange_clearance = 0.05;
    }
    let asm = Assembly::new(&desc).unwrap();
    let lin = LinearModel::new(&asm);
    let vb = stability::critical_speeds(&lin, 300.0)
        .into_iter()
        .find(|b| b.destabilising && matches!(b.kind, BifurcationKind::Oscillatory))
        .expect("the steering mode loses stability")
        .speed;

    // Ramp 155 → 180 m/s at 1 m/s², V handed over every 5 ms.
    let (v0, v1, rate, h) = (155.0, 180.0, 1.0, 5e-3);
    let mut sim = Simulation::new_in(desc, Path::new("examples/vehicles")).unwrap();
    assert!(is_nonlinear(sim.description()), "the engine runs the nonlinear model");
    let vr_v = sim.vr("V").unwrap();
    let vr_y = sim.vr("wheelset[1].y").unwrap();
    sim.set_real(vr_v, v0).unwrap();
    sim.set_real(sim.vr("wheelset[1].y_start").unwrap(), 5e-3).unwrap();
    sim.setup_experiment(Some(1e-8), 0.0).unwrap();
    sim.initialize().unwrap();
    let n = ((v1 - v0) / rate / h).round() as usize;
    let (mut t_s, mut y_s) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for k in 0..n {
        let t = k as f64 * h;
        sim.set_real(vr_v, v0 + rate * t).unwrap();
        assert_eq!(sim.do_step(t, h).unwrap(), StepOutcome::Completed);
        t_s.push(t + h);
        y_s.push(sim.get_real(vr_y).unwrap());
    }
    // Envelope: the positive peaks, each refined by a parabola through
    // three samples; the speed at a peak is the ramp's at that instant.
    let mut peaks: Vec<(f64, f64)> = Vec::new();
    for k in 1..y_s.len() - 1 {
        let (a, b, c) = (y_s[k - 1], y_s[k], y_s[k + 1]);
        if b > 0.0 && b >= a && b > c {
            let den = a - 2.0 * b + c;
            let (dt, amp) = if den != 0.0 { (0.5 * (a - c) / den, b - 0.125 * (c - a) * (c - a) / den) } else { (0.0, b) };
            peaks.push((t_s[k] + dt * h, amp));
        }
    }
    let speed_at = |t: f64| v0 + rate * t;
    let (imin, &(t_min, a_min)) = peaks.iter().enumerate().min_by(|a, b| a.1.1.total_cmp(&b.1.1)).unwrap();
    let a_end = peaks.last().unwrap().1;
    eprintln!(
        "V_B = {vb:.2} m/s; smallest peak {:.3e} m at {:.2} m/s, last peak {:.3e} m at {:.2} m/s",
        a_min,
        speed_at(t_min),
        a_end,
        speed_at(peaks.last().unwrap().0)
    );
    assert!(imin > 5 && imin < peaks.len() - 5, "the envelope shrinks, then grows");
    assert!(a_end < 0.04, "small motions only (flange at 50 mm): {a_end} m");
    // Where the envelope becomes visible again (back at its starting size)
    // lags far behind V_B: this is what the fit corrects for.
    let back = peaks[imin..].iter().find(|p| p.1 > peaks[0].1).map(|p| speed_at(p.0));
    eprintln!("envelope back at its starting size at {back:?} m/s");

    // Growth-rate sign change: quadratic fit of ln A over ±3 s around the
    // smallest peak; ln A has zero slope at t* = −c1/(2 c2).
    let win: Vec<&(f64, f64)> = peaks.iter().filter(|p| (p.0 - t_min).abs() <= 3.0).collect();
    let t_w: Vec<f64> = win.iter().map(|p| p.0).collect();
    let l_w: Vec<f64> = win.iter().map(|p| p.1.ln()).collect();
    let [_, c1, c2] = quadratic_fit(&t_w, &l_w);
    assert!(c2 > 0.0, "the growth rate increases with speed");
    let v_star = speed_at(-c1 / (2.0 * c2));
    // The curvature 2·c2 is d(Re λ)/dt = rate·d(Re λ)/dV: compare it with the
    // eigenvalues' slope across V_B.
    let dre_dv = (eigen::least_damped(&lin, vb + 1.0).re - eigen::least_damped(&lin, vb - 1.0).re) / 2.0;
    eprintln!(
        "growth rate changes sign at {v_star:.2} m/s ({:+.2} % from V_B); d(Re λ)/dV from the envelope {:.4}, from the eigenvalues {dre_dv:.4} 1/(s·m/s)",
        100.0 * (v_star - vb) / vb,
        2.0 * c2 / rate
    );
    assert!((v_star - vb).abs() < 0.02 * vb, "envelope minimum at {v_star} m/s vs V_B {vb} m/s");
    assert!((2.0 * c2 / rate - dre_dv).abs() < 0.05 * dre_dv, "envelope curvature vs eigenvalue slope");
}
