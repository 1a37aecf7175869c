//! Physics tests of the nonlinear vehicle model (`railfmu::dynamics::nonlinear`).
//! Sources are given per test: docs/EQUATIONS.md §2–6 (Wickens 2003 §2.3, §3.5, §7.5–7.6),
//! Kalker's linear theory and the Shen–Hedrick–Elkins saturation (docs/EQUATIONS.md §6),
//! Redtenbacher's rolling line (docs/EQUATIONS.md §5).

#[path = "data_common/mod.rs"]
mod data_common;

#[path = "fit_common/mod.rs"]
mod fit_common;
use fit_common::fit_decay;
use std::path::Path;

use nalgebra::DMatrix;
use railfmu::dynamics::curving::steady_curving;
use railfmu::dynamics::integrate::{Dopri5, Tolerance};
use railfmu::dynamics::linear::Side;
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, Validity, WheelsetInput, WheelsetOutput};
use railfmu::dynamics::{LinearModel, eigen};
use railfmu::vehicle::{self, Assembly, ContactSpec, Description};

fn spec(law: &str, profiles: Option<(&str, &str)>) -> ContactSpec {
    ContactSpec {
        wheel: profiles.map(|p| p.0.to_string()),
        rail: profiles.map(|p| p.1.to_string()),
        inclination: profiles.map(|_| 0.0),
        flange_stiffness: 20e6,
        ..ContactSpec::coned(law)
    }
}

fn build(desc: &Description, law: &str) -> (Assembly, NonlinearModel) {
    build_with(desc, &spec(law, None))
}

fn build_with(desc: &Description, spec: &ContactSpec) -> (Assembly, NonlinearModel) {
    let asm = Assembly::new(desc).unwrap();
    let m = NonlinearModel::new(&asm, spec, Path::new(".")).unwrap();
    (asm, m)
}

/// Central-difference Jacobian of the right-hand side.
fn jacobian(m: &NonlinearModel, x0: &[f64], inp: &Inputs) -> DMatrix<f64> {
    let ns = m.n_states();
    let mut j = DMatrix::zeros(ns, ns);
    let (mut fp, mut fm) = (vec![0.0; ns], vec![0.0; ns]);
    for c in 0..ns {
        let h = 1e-7 * (1.0 + x0[c].abs());
        let mut x = x0.to_vec();
        x[c] = x0[c] + h;
        m.rhs(&x, inp, &mut fp);
        x[c] = x0[c] - h;
        m.rhs(&x, inp, &mut fm);
        for r in 0..ns {
            j[(r, c)] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    j
}

/// Newton's method on rhs(x) = 0 with the finite-difference Jacobian.
fn equilibrium(m: &NonlinearModel, x: &mut [f64], inp: &Inputs) {
    let ns = m.n_states();
    let mut f = vec![0.0; ns];
    for _ in 0..30 {
        m.rhs(x, inp, &mut f);
        let j = jacobian(m, x, inp);
        let dx = j.lu().solve(&nalgebra::DVector::from_column_slice(&f)).unwrap();
        for i in 0..ns {
            x[i] -= dx[i];
        }
        if dx.amax() < 1e-13 {
            break;
        }
    }
}

fn three_axle_soft() -> Description {
    let mut desc = vehicle::load("wickens-three-axle").unwrap();
    desc.set("kt", 0.1e6).unwrap();
    desc.set("kyd", 0.1e6).unwrap();
    desc
}

/// Test 1a. Source: docs/EQUATIONS.md §3–4 (the linear equations reproduce Wickens
/// Table 7.2). With linear creep and the linearised geometry the model's
/// Jacobian at rest equals `LinearModel::state_matrix` augmented by the
/// spin states: those decouple at rest (equal radii: spin creep gives equal
/// Fx on both wheels, no yaw moment; y and ψ̇ change Fx antisymmetrically,
/// no axle torque), with ṡ = −2 f11 r0²/(V Iy)·s. The only terms the linear
/// model lacks are the f33 ones (f33 = 20 N·m², "unused by the linear model").
#[test]
fn small_amplitude_jacobian_equals_linear_state_matrix() {
    let desc = three_axle_soft();
    let (asm, m) = build(&desc, "linear");
    let lin = LinearModel::new(&asm);
    let v = 45.0;
    let ws = vec![WheelsetInput::default(); asm.wheelsets.len()];
    let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let x0 = vec![0.0; m.n_states()];
    let j = jacobian(&m, &x0, &inp);
    let s = lin.state_matrix(v);
    let nl = lin.n_states();
    let mut aug = DMatrix::zeros(m.n_states(), m.n_states());
    aug.view_mut((0, 0), (nl, nl)).copy_from(&s);
    for (k, w) in asm.wheelsets.iter().enumerate() {
        let i = m.spin_index(k);
        aug[(i, i)] = -2.0 * w.f11 * w.r0 * w.r0 / (v * w.spin_inertia);
    }
    let mut worst: f64 = 0.0;
    for r in 0..aug.nrows() {
        let scale = aug.row(r).amax().max(1e-30);
        for c in 0..aug.ncols() {
            let err = (j[(r, c)] - aug[(r, c)]).abs();
            let rel = err / scale;
            worst = worst.max(rel);
            assert!(rel < 2e-4 || err < 1e-3 * aug[(r, c)].abs(), "J[{r},{c}] = {} vs linear {}", j[(r, c)], aug[(r, c)]);
        }
    }
    eprintln!("largest |J − S_aug| relative to its row's largest entry: {worst:.2e}");
}

/// Test 1b. Source: as 1a, and tests/free_response.rs: the free response
/// from a 0.5 mm offset of the leading wheelset decays at the rate and
/// frequency of the linear least-damped eigenvalue (Wickens Table 7.2
/// vehicle with kt = kyd = 0.1 MN/m at 45 m/s, below V_B = 48.65 m/s).
#[test]
fn small_amplitude_free_response_follows_linear_eigenvalue() {
    let desc = three_axle_soft();
    let (asm, m) = build(&desc, "linear");
    let lin = LinearModel::new(&asm);
    let v = 45.0;
    let lam = eigen::least_damped(&lin, v);
    let ws = vec![WheelsetInput::default(); asm.wheelsets.len()];
    let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut x = vec![0.0; m.n_states()];
    x[0] = 0.5e-3;
    let mut solver = Dopri5::new(m.n_states());
    let tol = Tolerance { rel: 1e-9, abs: 1e-13 };
    let (h, skip, stop) = (1e-3, 2.0, 10.0);
    let (mut t, mut y) = (Vec::new(), Vec::new());
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
    for k in 0..(stop / h) as usize {
        let t0 = k as f64 * h;
        solver.integrate(&mut rhs, t0, t0 + h, &mut x, tol).unwrap();
        if t0 + h >= skip {
            t.push(t0 + h);
            y.push(x[0]);
        }
    }
    let (sigma, omega) = fit_decay(&t, &y);
    eprintln!("nonlinear model: sigma = {sigma:.5} 1/s, omega = {omega:.5} rad/s; linear eigenvalue {lam:.5}");
    assert!((omega - lam.im.abs()).abs() / lam.im.abs() < 1e-2, "frequency {omega} vs {lam}");
    assert!((sigma - lam.re).abs() / lam.re.abs() < 1e-2, "decay rate {sigma} vs {lam}");
}

/// A single wheelset restrained in yaw and pushed laterally by a heavy body
/// through a soft spring (the push is nearly constant over the test).
fn pushed_wheelset(push: f64) -> (Description, f64) {
    let k = 1e5;
    let text = format!(
        "{}\n[[body]]\nname = \"pusher\"\nmass = 1e6\nroll_inertia = 1\nyaw_inertia = 1\nfreedoms = [\"y\"]\n\
         [[element]]\nname = \"push\"\nkind = \"lateral\"\na = \"w1\"\nb = \"pusher\"\nstiffness = {k}\n",
        vehicle::builtin::get("wickens-wheelset").unwrap()
    );
    let mut desc = Description::from_toml(&text, "pushed wheelset").unwrap();
    desc.set("ky", 0.0).unwrap();
    (desc, push / k)
}

/// Test 2. Source: docs/EQUATIONS.md §6 (creep forces saturate at μN;
/// Shen–Hedrick–Elkins: F = μN for u ≥ 3). At μ = 0.05 a lateral push of
/// 20 kN exceeds the adhesion 2μN ≈ 5 kN: the wheelset slides, both
/// contacts at utilisation 1, lateral creep force at μN, and it accelerates
/// outwards. At μ = 0.3 (2μN ≈ 30 kN) the same push is held by creep.
#[test]
fn saturation_wheelset_slides_when_push_exceeds_adhesion() {
    let push = 20e3;
    let (desc, yb) = pushed_wheelset(push);
    let (asm, m) = build(&desc, "shen-hedrick-elkins");
    let ib = asm.coord("pusher.y").unwrap();
    let ws = [WheelsetInput::default()];
    let n = m.n_coords();
    let run = |mu: f64| {
        let inp = Inputs { speed: 30.0, mu, wheelsets: &ws, actuators: &[] };
        let mut x = vec![0.0; m.n_states()];
        x[ib] = yb;
        let mut solver = Dopri5::new(m.n_states());
        let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
        solver.integrate(&mut rhs, 0.0, 0.025, &mut x, Tolerance { rel: 1e-8, abs: 1e-12 }).unwrap();
        let mut out = [WheelsetOutput::default()];
        m.outputs(&x, &inp, &mut out);
        let mut dx = vec![0.0; m.n_states()];
        m.rhs(&x, &inp, &mut dx);
        (x.clone(), out[0], dx[n])
    };
    let (x, o, acc) = run(0.05);
    let mu_n = 0.05 * o.left.normal;
    eprintln!(
        "mu = 0.05: y = {:.3} mm, ẏ = {:.3} m/s, ÿ = {acc:.2} m/s², utilisation {:.4}/{:.4}, Fy {:.0}/{:.0} N (μN = {mu_n:.0} N)",
        x[0] * 1e3,
        x[n],
        o.left.utilisation,
        o.right.utilisation,
        o.left.fy,
        o.right.fy
    );
    assert!((o.left.utilisation - 1.0).abs() < 1e-9 && (o.right.utilisation - 1.0).abs() < 1e-9);
    for f in [o.left.fy, o.right.fy] {
        assert!(f < 0.0 && f.abs() > 0.98 * mu_n && f.abs() <= mu_n * (1.0 + 1e-9), "Fy {f} vs μN {mu_n}");
    }
    assert!(x[n] > 0.2 && acc > 5.0, "sliding outwards: ẏ = {}, ÿ = {acc}", x[n]);
    let (x, o, _) = run(0.3);
    eprintln!("mu = 0.3: y = {:.3} mm, ẏ = {:.4} m/s, utilisation {:.3}", x[0] * 1e3, x[n], o.left.utilisation);
    assert!(x[n].abs() < 0.1 && o.left.utilisation < 0.8);
}

/// Test 3. Source: docs/EQUATIONS.md §6 spin equation Iy·Ω̇ = −Σ r_j Fx_j + T with
/// Kalker's linear law Fx = −f11 ξx (docs/EQUATIONS.md §2): the steady spin deviation
/// is s = T·V/(2 f11 r0²) (creepage ξx = −T/(2 f11 r0)), reached with the
/// time constant Iy·V/(2 f11 r0²), from the initial acceleration T/Iy. With
/// Shen–Hedrick–Elkins the steady creepage solves 2 r0 Fx(ξx) = T (Fx from
/// the saturation formula with the wheel's spin creepage ∓δ0/r0); above
/// adhesion (T > μ·W·r0) the wheelset slips: Ω grows without bound,
/// utilisation 1, Ω̇ = (T − μ W r0)/Iy.
#[test]
fn traction_torque_gives_creep_and_slip() {
    let desc = vehicle::load("wickens-wheelset").unwrap();
    let v = 30.0;
    let (asm, m) = build(&desc, "linear");
    let w = asm.wheelsets[0].clone();
    let is = m.spin_index(0);
    let simulate = |m: &NonlinearModel, t_end: f64, torque: f64, mu: f64| {
        let ws = [WheelsetInput { torque, ..Default::default() }];
        let inp = Inputs { speed: v, mu, wheelsets: &ws, actuators: &[] };
        let mut x = vec![0.0; m.n_states()];
        let mut dx = vec![0.0; m.n_states()];
        m.rhs(&x, &inp, &mut dx);
        let initial = dx[is];
        let mut solver = Dopri5::new(m.n_states());
        let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
        solver.integrate(&mut rhs, 0.0, t_end, &mut x, Tolerance { rel: 1e-9, abs: 1e-12 }).unwrap();
        m.rhs(&x, &inp, &mut dx);
        let mut out = [WheelsetOutput::default()];
        m.outputs(&x, &inp, &mut out);
        (initial, x[is], dx[is], out[0])
    };
    // Linear creep.
    let torque = 2000.0;
    let (initial, s, _, o) = simulate(&m, 0.1, torque, 0.3);
    let s_pred = torque * v / (2.0 * w.f11 * w.r0 * w.r0);
    eprintln!(
        "linear: ṡ(0) = {initial:.4} (T/Iy = {:.4}), s = {s:.6} (predicted {s_pred:.6}), ξx = {:.3e}",
        torque / w.spin_inertia,
        o.left.xi_x
    );
    assert!((initial - torque / w.spin_inertia).abs() < 1e-9 * initial);
    assert!((s - s_pred).abs() < 1e-6 * s_pred);
    assert!((o.left.xi_x + torque / (2.0 * w.f11 * w.r0)).abs() < 1e-6 * o.left.xi_x.abs());
    // Saturating creep below adhesion.
    let (_, m) = build(&desc, "shen-hedrick-elkins");
    let mu = 0.3;
    let q = 0.5 * w.axle_load;
    let mu_n = mu * q;
    let she_fx = |xi_x: f64| {
        let fx = -w.f11 * xi_x;
        let fy = w.f23 * w.delta0 / w.r0; // −f23·ω with ω = −δ0/r0 on the left wheel
        let f = fx.hypot(fy);
        let u = f / mu_n;
        let fs = if u < 3.0 { mu_n * (u - u * u / 3.0 + u * u * u / 27.0) } else { mu_n };
        fx * fs / f
    };
    let torque = 0.5 * mu * w.axle_load * w.r0;
    let (mut lo, mut hi) = (-0.1, 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if 2.0 * w.r0 * she_fx(mid) > torque { lo = mid } else { hi = mid }
    }
    let xi_pred = 0.5 * (lo + hi);
    let (_, s, ds, o) = simulate(&m, 0.5, torque, mu);
    eprintln!(
        "SHE at T = μWr0/2: ξx = {:.5e} (predicted {xi_pred:.5e}), s = {s:.5}, ṡ = {ds:.2e}, utilisation {:.3}",
        o.left.xi_x, o.left.utilisation
    );
    assert!((o.left.xi_x - xi_pred).abs() < 1e-4 * xi_pred.abs());
    assert!(ds.abs() < 1e-6);
    // Above adhesion: slip.
    let torque = 1.2 * mu * w.axle_load * w.r0;
    let (_, s, ds, o) = simulate(&m, 1.0, torque, mu);
    let ds_pred = (torque - 2.0 * w.r0 * mu_n) / w.spin_inertia;
    eprintln!("SHE at T = 1.2 μWr0: s = {s:.2} rad/s, ṡ = {ds:.3} (predicted {ds_pred:.3}), utilisation {:.6}", o.left.utilisation);
    assert!((o.left.utilisation - 1.0).abs() < 1e-9);
    assert!(s > 0.9 * ds_pred * 1.0 * 0.9 && (ds - ds_pred).abs() < 1e-2 * ds_pred);
}

/// The track inputs of a steady curve and the nonlinear state that starts
/// from the linear steady-curving coordinates (`dynamics::curving`).
fn linear_curving_start(asm: &Assembly, m: &NonlinearModel, kappa: f64, cant: f64, v: f64) -> (Vec<f64>, Vec<WheelsetInput>, Vec<f64>) {
    let lin = LinearModel::new(asm);
    let c = steady_curving(asm, &lin, kappa, cant, v).unwrap();
    let ws = vec![WheelsetInput { kappa, cant, ..Default::default() }; asm.wheelsets.len()];
    let mut x = vec![0.0; m.n_states()];
    x[..lin.n].copy_from_slice(&c.q);
    (x, ws, c.q)
}

/// Test 4. Source: docs/EQUATIONS.md §5 and `dynamics::curving` (Wickens §6.4–6.5):
/// steady curving in R = 225 m at 15 m/s with zero cant deficiency. With
/// linear creep and the linearised geometry the nonlinear equilibrium
/// equals the linear steady state (small creepages), and a free wheelset
/// takes Redtenbacher's rolling line y = −r0·l·κ/λ.
#[test]
fn steady_curving_matches_linear_and_redtenbacher() {
    let (v, kappa) = (15.0, 1.0 / 225.0);
    let cant = v * v * kappa / 9.81;
    for (name, free) in [("wickens-three-axle", false), ("wickens-wheelset", true)] {
        let mut desc = vehicle::load(name).unwrap();
        if free {
            desc.set("ky", 0.0).unwrap();
            desc.set("kpsi", 0.0).unwrap();
        }
        // The linear steady state puts the three-axle vehicle's wheelsets
        // 11 mm out, beyond the default 7 mm flange clearance: compare
        // without the flange spring (clearance 50 mm).
        let mut sp = spec("linear", None);
        sp.flange_clearance = 0.05;
        let (asm, m) = build_with(&desc, &sp);
        let lin = LinearModel::new(&asm);
        let (mut x, ws, q) = linear_curving_start(&asm, &m, kappa, cant, v);
        let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
        equilibrium(&m, &mut x, &inp);
        let scale = q.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let diff = (0..lin.n).map(|i| (x[i] - q[i]).abs()).fold(0.0, f64::max);
        eprintln!("{name}: nonlinear q = {:?}\n   linear q = {:?}\n   max diff {diff:.3e} of {scale:.3e}", &x[..lin.n], q.as_slice());
        assert!(diff < 1e-2 * scale, "{name}: steady states differ by {diff}");
        if free {
            let w = &asm.wheelsets[0];
            let rl = -w.r0 * w.l * kappa / w.lambda;
            eprintln!("free wheelset: y = {:.4} mm, rolling line {:.4} mm", x[0] * 1e3, rl * 1e3);
            assert!((x[0] - rl).abs() < 1e-2 * rl.abs());
        }
    }
}

/// Test 5. Source: docs/EQUATIONS.md §6 and contact::table (Wickens §2.3): the S1002
/// wheel on UIC60 rail (Manchester benchmark files, gauge 1.435 m,
/// back-to-back 1.360 m, r = 0.46 m, the rail file already inclined 1:40)
/// has its flange contact jump near 6.25 mm, where δ rises to ≈ 70°. A
/// wheelset displaced into the flange has flange = true and δ ≈ 65–70°, and
/// a wheelset pushed by a lateral force settles at the flange.
#[test]
fn s1002_uic60_table_flange_contact() {
    let dir = &data_common::profiles_dir();
    let mut desc = vehicle::load("wickens-wheelset").unwrap();
    desc.set("ky", 0.0).unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let m = NonlinearModel::new(&asm, &spec("shen-hedrick-elkins", Some(("MBench_S1002_v3.prw", "MBench_UIC60_v3.prr"))), dir).unwrap();
    eprintln!("reference radius {:.4} m", m.reference_radius(0));
    let ws = [WheelsetInput::default()];
    let inp = Inputs { speed: 30.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut x = vec![0.0; m.n_states()];
    let mut out = [WheelsetOutput::default()];
    // Scan for the onset of flange contact.
    let mut onset = None;
    for i in 0..=1000 {
        x[0] = i as f64 * 1e-5;
        m.outputs(&x, &inp, &mut out);
        if out[0].left.flange {
            onset = Some(x[0]);
            break;
        }
    }
    let onset = onset.expect("flange contact within 10 mm");
    eprintln!("flange contact from y = {:.3} mm", onset * 1e3);
    assert!(onset > 6e-3 && onset < 7e-3);
    x[0] = 6.5e-3;
    m.outputs(&x, &inp, &mut out);
    let l = out[0].left;
    eprintln!("at 6.5 mm: δ = {:.2}°, Y/Q = {:.3}, N = {:.0} N, ΣY = {:.0} N", l.delta.to_degrees(), l.y / l.q, l.normal, out[0].sum_y);
    assert!(l.flange && !out[0].right.flange);
    assert!(l.delta.to_degrees() > 65.0 && l.delta.to_degrees() < 70.5);
    assert!(m.validity(&x, &inp).is_ok());
    // Quasi-static push F: the lateral contact force balances it.
    let n = m.n_coords();
    let mut dx = vec![0.0; m.n_states()];
    let q = 0.5 * asm.wheelsets[0].axle_load;
    for ratio in [1.5, 2.4] {
        let push = ratio * q;
        let resid = |y: f64, dx: &mut Vec<f64>| {
            let mut x = vec![0.0; m.n_states()];
            x[0] = y;
            m.rhs(&x, &inp, dx);
            dx[n] * asm.wheelsets[0].mass + push
        };
        // The contact force peaks at the flange (δ ≈ 70°) and falls as the
        // contact climbs the flange: take the first equilibrium from the centre.
        let mut hi = 0.0;
        while resid(hi, &mut dx) > 0.0 && hi < 0.01 {
            hi += 1e-6;
        }
        let mut lo = hi - 1e-6;
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if resid(mid, &mut dx) > 0.0 { lo = mid } else { hi = mid }
        }
        x[0] = 0.5 * (lo + hi);
        m.outputs(&x, &inp, &mut out);
        let l = out[0].left;
        eprintln!(
            "push {ratio}·Q: y = {:.3} mm, δ = {:.2}°, Y/Q = {:.3}, flange {}",
            x[0] * 1e3,
            l.delta.to_degrees(),
            l.y / l.q,
            l.flange
        );
        assert!(l.flange && x[0] > 6e-3 && x[0] < 7e-3);
        assert!((out[0].sum_y - push).abs() < 1e-3 * push);
    }
    // Beyond the table: invalid.
    x[0] = 0.02;
    assert!(m.validity(&x, &inp).is_err());
}

/// Test 5b (smoke). Source: docs/EQUATIONS.md §6. The three-axle vehicle on the
/// S1002/UIC60 table with Polach creep runs a 1 s free response
/// from a 3 mm offset at 30 m/s without integration failure, staying valid,
/// and the oscillation is damped at this low speed.
#[test]
fn s1002_three_axle_free_response_runs() {
    let dir = &data_common::profiles_dir();
    let asm = Assembly::new(&vehicle::load("wickens-three-axle").unwrap()).unwrap();
    let m = NonlinearModel::new(&asm, &spec("polach", Some(("MBench_S1002_v3.prw", "MBench_UIC60_v3.prr"))), dir).unwrap();
    let ws = vec![WheelsetInput::default(); 3];
    let inp = Inputs { speed: 30.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut x = vec![0.0; m.n_states()];
    x[0] = 3e-3;
    let mut solver = Dopri5::new(m.n_states());
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
    let mut peak_late: f64 = 0.0;
    for k in 0..100 {
        let t0 = k as f64 * 0.01;
        solver.integrate(&mut rhs, t0, t0 + 0.01, &mut x, Tolerance { rel: 1e-6, abs: 1e-9 }).unwrap();
        assert!(m.validity(&x, &inp).is_ok(), "t = {t0}: {:?}", m.validity(&x, &inp));
        if t0 > 0.8 {
            peak_late = peak_late.max(x[0].abs());
        }
    }
    eprintln!("S1002 three-axle at 30 m/s: |y1| over 0.8–1 s ≤ {:.3} mm", peak_late * 1e3);
    assert!(peak_late < 3e-3);
}

/// Wheel loads from roll equilibrium (`contact.load_height`), checked by the
/// whole vehicle's roll balance in a steady curve, an independent
/// calculation: with the bodies in equilibrium the lateral suspension forces
/// on the wheelsets add up to −m_bodies·a (a = V²κ − gφ0, the lateral
/// acceleration the cant does not balance), so the wheelsets' roll moments
/// l·(Q_L − Q_R) add up to −(h·m_bodies + r0·Σm_w)·a (Wickens §1.6; the
/// classical load transfer ΔQ = m·a·h/(2l) of a rigid vehicle). Each axle
/// keeps Q_L + Q_R = W, the outer wheel is loaded more under cant deficiency
/// and less under cant excess, and without `load_height` the loads are W/2.
#[test]
fn weight_transfer_balances_the_vehicles_roll_moment_in_a_curve() {
    let h = 1.8;
    let desc = vehicle::load("wickens-two-axle").unwrap();
    let kappa = 1.0 / 1200.0;
    // (speed, cant): cant deficiency 0.75 m/s², then cant excess −0.90 m/s².
    for (v, cant) in [(30.0, 0.0), (10.0, 0.1)] {
        let a = v * v * kappa - 9.81 * cant;
        let mut sp = spec("linear", None);
        sp.flange_clearance = 0.05;
        let (asm, m_equal) = build_with(&desc, &sp);
        sp.load_height = Some(h);
        let (_, m) = build_with(&desc, &sp);
        let lin = LinearModel::new(&asm);
        let (mut x, ws, _) = linear_curving_start(&asm, &m, kappa, cant, v);
        let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
        equilibrium(&m, &mut x, &inp);
        let mut out = vec![WheelsetOutput::default(); asm.wheelsets.len()];
        m.outputs(&x, &inp, &mut out);
        let wheelset_y: Vec<usize> = asm.wheelsets.iter().map(|w| w.iy).collect();
        let m_wheelsets: f64 = wheelset_y.iter().map(|&i| lin.lateral_mass[i]).sum();
        let m_bodies: f64 = lin.lateral_mass.iter().sum::<f64>() - m_wheelsets;
        assert!((m_bodies - 18000.0).abs() < 1e-6 && (m_wheelsets - 2500.0).abs() < 1e-6, "masses {m_bodies}, {m_wheelsets}");
        let mut moment = 0.0;
        for (k, o) in out.iter().enumerate() {
            let w = &asm.wheelsets[k];
            assert!((o.left.q + o.right.q - w.axle_load).abs() < 1e-6 * w.axle_load, "axle {k}: ΣQ = {}", o.left.q + o.right.q);
            // The outer wheel (right for κ > 0) carries more under cant deficiency.
            assert_eq!(o.right.q > o.left.q, a > 0.0, "axle {k}: Q_L {} Q_R {} at a = {a}", o.left.q, o.right.q);
            moment += w.l * (o.left.q - o.right.q);
        }
        let expected = -(h * m_bodies + asm.wheelsets[0].r0 * m_wheelsets) * a;
        eprintln!(
            "V = {v}, cant = {cant}: Σ l(Q_L − Q_R) = {moment:.1} N·m, expected {expected:.1}; loads {:?}",
            out.iter().map(|o| (o.left.q, o.right.q)).collect::<Vec<_>>()
        );
        assert!((moment / expected - 1.0).abs() < 1e-3, "roll moment {moment} vs {expected}");
        // Equal loads without load_height.
        let mut out0 = vec![WheelsetOutput::default(); asm.wheelsets.len()];
        m_equal.outputs(&x, &inp, &mut out0);
        assert!(out0.iter().all(|o| o.left.q == o.right.q));
    }
}

/// A wheel that the roll moment unloads below zero makes `validity` report
/// wheel lift. Rigid-vehicle estimate (Wickens §1.6): the inner wheel lifts
/// when (h·m_c + r0·m_w)·a > W·l per axle, i.e. a > ≈ 4.1 m/s² for h = 1.8 m;
/// 3 m/s² keeps every wheel loaded, 6 m/s² lifts the inner ones. The state
/// is the linear steady-curving one (the suspension then carries −m_c·a;
/// the nonlinear equilibrium does not exist once a wheel has lifted).
#[test]
fn wheel_lift_is_reported_by_validity() {
    let desc = vehicle::load("wickens-two-axle").unwrap();
    let sp = ContactSpec { load_height: Some(1.8), flange_clearance: 0.05, ..spec("linear", None) };
    let (asm, m) = build_with(&desc, &sp);
    let v = 30.0;
    let w = &asm.wheelsets[0];
    for (a, lifts) in [(3.0, false), (6.0, true)] {
        let kappa = a / (v * v);
        let (x, ws, _) = linear_curving_start(&asm, &m, kappa, 0.0, v);
        let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
        let mut out = vec![WheelsetOutput::default(); asm.wheelsets.len()];
        m.outputs(&x, &inp, &mut out);
        // The bodies are in equilibrium in the linear steady state, so the
        // axles' roll moments add up to the vehicle's (see the test above).
        let moment: f64 = out.iter().map(|o| w.l * (o.left.q - o.right.q)).sum();
        let expected = -(1.8 * 18000.0 + w.r0 * 2500.0) * a;
        let verdict = m.validity(&x, &inp);
        eprintln!(
            "a = {a} m/s²: Q_L = {:.0}, {:.0} N, Σ moment {moment:.0} vs {expected:.0} N·m: {verdict:?}",
            out[0].left.q, out[1].left.q
        );
        assert!((moment / expected - 1.0).abs() < 1e-3, "roll moment {moment} vs {expected}");
        assert_eq!(verdict.is_err(), lifts, "a = {a}: {verdict:?}");
        if lifts {
            // An inner (left) wheel, with the load `outputs` gives.
            let lift = verdict.unwrap_err();
            let inner = matches!(lift, Validity::WheelLift { wheelset, side: Side::Left, load, .. } if load == out[wheelset - 1].left.q && load <= 0.0);
            assert!(inner, "{lift}");
        }
    }
    let bad = ContactSpec { load_height: Some(-1.0), ..spec("linear", None) };
    let err = NonlinearModel::new(&asm, &bad, Path::new(".")).unwrap_err().to_string();
    assert!(err.contains("contact.load_height"), "{err}");
}

/// The same roll balance with S1002/UIC60 contact tables, where the wheel
/// loads' levers are the contact positions at each wheelset's y (unequal on
/// the two wheels of a displaced wheelset): Σ_k (l_L Q_L − l_R Q_R) =
/// −(h·m_bodies + r0·Σm_w)·a in the steady curve (independent of how the
/// bodies share the load between the axles), and Q_L + Q_R = W per axle.
/// Shen–Hedrick–Elkins creep, R = 800 m at 20 m/s: the leading wheelset
/// settles at −5.0 mm, in the two-point band of its outer wheel (asserted:
/// the flange-side point carries part of that wheel's load, the inner wheel
/// one point). Tolerance 1e-5
/// (measured 2.1e-6; the residual rates of the settled state are < 1e-4).
#[test]
fn weight_transfer_balances_with_profile_levers() {
    let dir = &data_common::profiles_dir();
    let (h, v, kappa) = (1.8, 20.0, 1.0 / 800.0);
    let desc = vehicle::load("wickens-two-axle").unwrap();
    let sp = ContactSpec { load_height: Some(h), ..spec("shen-hedrick-elkins", Some(("MBench_S1002_v3.prw", "MBench_UIC60_v3.prr"))) };
    let asm = Assembly::new(&desc).unwrap();
    let m = NonlinearModel::new(&asm, &sp, dir).unwrap();
    let ws = vec![WheelsetInput { kappa, ..Default::default() }; asm.wheelsets.len()];
    let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
    // Settle by integrating (the table is piecewise linear: Newton may cycle).
    let mut x = vec![0.0; m.n_states()];
    let mut solver = Dopri5::new(m.n_states());
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
    for k in 0..400 {
        let t0 = k as f64 * 0.05;
        solver.integrate(&mut rhs, t0, t0 + 0.05, &mut x, Tolerance { rel: 1e-9, abs: 1e-12 }).unwrap();
    }
    let mut f = vec![0.0; m.n_states()];
    m.rhs(&x, &inp, &mut f);
    assert!(f.iter().all(|d| d.abs() < 1e-4), "not settled: {f:?}");
    let mut out = vec![WheelsetOutput::default(); asm.wheelsets.len()];
    m.outputs(&x, &inp, &mut out);
    let t = m.table().unwrap();
    // The band the test is about: the leading wheelset's outer (right) wheel
    // in two-point contact, its flange-side point carrying part of the load,
    // and its inner wheel on one point. (Near the centre S1002/UIC60 1:40
    // has two points on both wheels: the trailing wheelset at −0.12 mm.)
    let lead = &out[0].right;
    assert_eq!(out[0].left.flange_load, 0.0, "leading inner wheel on one point");
    assert!(
        0.0 < lead.flange_load && lead.flange_load < lead.q,
        "leading outer wheel: flange-side load {} of Q = {}",
        lead.flange_load,
        lead.q
    );
    let mut moment = 0.0;
    for (k, o) in out.iter().enumerate() {
        let row = t.eval(x[asm.wheelsets[k].iy]).row;
        assert!((o.left.q + o.right.q - asm.wheelsets[k].axle_load).abs() < 1e-6 * asm.wheelsets[k].axle_load);
        moment += row.axle_y_left.abs() * o.left.q - row.axle_y_right.abs() * o.right.q;
    }
    let a = v * v * kappa;
    let expected = -(h * 18000.0 + m.reference_radius(0) * 2500.0) * a;
    eprintln!(
        "S1002/UIC60: y = {:.3}, {:.3} mm; Σ roll moment {moment:.1} N·m, expected {expected:.1} ({:.1e} relative); flange-side load {:.0} of {:.0} N",
        x[0] * 1e3,
        x[asm.wheelsets[1].iy] * 1e3,
        moment / expected - 1.0,
        lead.flange_load,
        lead.q
    );
    assert!((moment / expected - 1.0).abs() < 1e-5, "{moment} vs {expected}");
}

/// `evaluate` (what the simulation calls at the end of a step: one contact
/// evaluation for the checks, the outputs and the derivative) against the
/// three separate calls it replaces, on a vehicle built here (the two-axle
/// car with a load height, its axles on S1002/UIC60 and on coned wheels):
/// at states across the two-point band and in flange contact it is valid
/// and gives `rhs`'s derivative and `outputs`' quantities bit for bit; a
/// state beyond the table, a yaw beyond MAX_YAW, a lifted wheel, a NaN
/// state, a speed of 0, a negative friction coefficient and a state of the
/// wrong length each give the verdict of its kind (the one `validity` gave
/// before the two shared their checks: the yaw before the contact, the
/// table's range before the loads), equal to `validity`'s.
#[test]
fn evaluate_is_validity_rhs_and_outputs_from_one_contact_evaluation() {
    let dir = &data_common::profiles_dir();
    let desc = vehicle::load("wickens-two-axle").unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let profiles =
        ContactSpec { load_height: Some(1.8), ..spec("shen-hedrick-elkins", Some(("MBench_S1002_v3.prw", "MBench_UIC60_v3.prr"))) };
    let coned = ContactSpec { load_height: Some(1.8), flange_clearance: 0.05, ..spec("linear", None) };
    for (with_table, sp) in [(true, profiles), (false, coned)] {
        let m = NonlinearModel::new(&asm, &sp, dir).unwrap();
        let (n, ns, nw) = (m.n_coords(), m.n_states(), asm.wheelsets.len());
        let (iy0, iy1) = (asm.wheelsets[0].iy, asm.wheelsets[1].iy);
        let bits = |v: &[f64]| v.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
        // The expected verdict's kind.
        #[derive(Debug, PartialEq)]
        enum Kind {
            Valid,
            Beyond,
            Yaw,
            Lift,
            NonFinite,
            Speed,
            Friction,
            Length,
        }
        let kind = |v: &Result<(), Validity>| match v {
            Ok(()) => Kind::Valid,
            Err(Validity::BeyondTable { wheelset: 1, .. }) => Kind::Beyond,
            Err(Validity::Yaw { wheelset: 1, .. }) => Kind::Yaw,
            Err(Validity::WheelLift { wheelset: 1, side: Side::Left, .. }) => Kind::Lift,
            Err(Validity::NonFiniteState { index }) if *index == iy0 => Kind::NonFinite,
            Err(Validity::Speed(_)) => Kind::Speed,
            Err(Validity::Friction(_)) => Kind::Friction,
            Err(Validity::StateLength { .. }) => Kind::Length,
            Err(other) => panic!("unexpected verdict {other:?}"),
        };
        // (lateral offset of the leading axle, its yaw, curvature, speed,
        // friction, the verdict). Beyond the table (20 mm) only with one:
        // the coned geometry's flange spring has no range. The yaw beyond
        // MAX_YAW and the lifted wheel at 6 m/s² come with a displacement
        // beyond the table: the yaw is checked first, the table's range
        // before the wheel loads.
        let beyond = if with_table { Kind::Beyond } else { Kind::Valid };
        let cases = [
            (0.0, 0.0, 0.0, 30.0, 0.3, Kind::Valid),
            (0.2e-3, 1e-3, 0.0, 30.0, 0.3, Kind::Valid),
            (-0.35e-3, -2e-3, 1.0 / 1500.0, 30.0, 0.3, Kind::Valid),
            (4e-3, 0.5e-3, 1.0 / 600.0, 30.0, 0.3, Kind::Valid),
            (6.5e-3, 0.0, 0.0, 30.0, 0.3, Kind::Valid),
            (0.02, 0.0, 0.0, 30.0, 0.3, beyond),
            (0.02, 0.5, 0.0, 30.0, 0.3, Kind::Yaw),
            (0.0, 0.0, 6.0 / 900.0, 30.0, 0.3, Kind::Lift),
            (if with_table { 0.02 } else { 0.0 }, 0.0, 6.0 / 900.0, 30.0, 0.3, if with_table { Kind::Beyond } else { Kind::Lift }),
            (f64::NAN, 0.0, 0.0, 30.0, 0.3, Kind::NonFinite),
            (0.0, 0.0, 0.0, 0.0, 0.3, Kind::Speed),
            (0.0, 0.0, 0.0, 30.0, -0.1, Kind::Friction),
        ];
        for (y, psi, kappa, speed, mu, expected) in cases {
            let mut x: Vec<f64> = (0..ns).map(|i| 1e-5 * ((i * 7 % 11) as f64 - 5.0)).collect();
            (x[iy0], x[iy0 + 1], x[iy1]) = (y, psi, 0.5 * y);
            x[n + iy0] = 0.01;
            let ws = vec![WheelsetInput { kappa, y0: 1e-4, ..WheelsetInput::default() }; nw];
            let inp = Inputs { speed, mu, wheelsets: &ws, actuators: &[] };
            let (mut dx, mut dx1) = (vec![0.0; ns], vec![7.0; ns]);
            let (mut out, mut out1) = (vec![WheelsetOutput::default(); nw], vec![WheelsetOutput::default(); nw]);
            let verdict = m.evaluate(&x, &inp, &mut dx1, &mut out1);
            let case = format!("y = {y}, ψ = {psi}, κ = {kappa}, V = {speed}, μ = {mu}, table {with_table}");
            assert_eq!(kind(&verdict), expected, "{case}: {verdict:?}");
            assert_eq!(verdict, m.validity(&x, &inp), "{case}");
            // A derivative slice too short for the state: the checks alone.
            assert_eq!(m.evaluate(&x, &inp, &mut [0.0; 3], &mut out1.clone()), verdict, "{case}, short dx");
            if verdict.is_ok() {
                m.rhs(&x, &inp, &mut dx);
                m.outputs(&x, &inp, &mut out);
                assert_eq!(bits(&dx1), bits(&dx), "derivative at {case}");
                // Debug text tells −0.0 from 0.0 (PartialEq does not).
                assert_eq!(format!("{out1:?}"), format!("{out:?}"), "outputs at {case}");
            }
        }
        // A state of the wrong length is refused as by `validity`.
        let ws = vec![WheelsetInput::default(); nw];
        let inp = Inputs { speed: 30.0, mu: 0.3, wheelsets: &ws, actuators: &[] };
        let short = vec![0.0; ns - 1];
        let mut dx = vec![0.0; ns];
        let mut out = vec![WheelsetOutput::default(); nw];
        let verdict = m.evaluate(&short, &inp, &mut dx, &mut out);
        assert_eq!(kind(&verdict), Kind::Length);
        assert_eq!(verdict, m.validity(&short, &inp));
    }
}
