//! The speed V as an input (issue #6) and the per-body lateral accelerations
//! (issue #5 item 4), checked against calculations made independently of the
//! simulation's own step: the matrix exponential of the state matrix, the
//! finite difference of the `_rate` outputs, the steady-curve balance and
//! the wheelset's spin equation.

use railfmu::dynamics::{LinearModel, eigen};
use railfmu::simulation::{Causality, Simulation, StepOutcome, Variability};
use railfmu::vehicle::{self, Assembly, Description};

fn set(sim: &mut Simulation, name: &str, v: f64) {
    let vr = sim.vr(name).unwrap_or_else(|| panic!("no variable {name}"));
    sim.set_real(vr, v).unwrap_or_else(|e| panic!("{name} = {v}: {e}"));
}

fn get(sim: &mut Simulation, name: &str) -> f64 {
    let vr = sim.vr(name).unwrap_or_else(|| panic!("no variable {name}"));
    sim.get_real(vr).unwrap()
}

fn nonlinear_three_axle(law: &str) -> Description {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/vehicles/three-axle-nonlinear.toml");
    let mut d = vehicle::load(path).unwrap();
    d.contact.as_mut().unwrap().creep_law = law.into();
    d
}

/// V: causality input, variability continuous, unit m/s, start the
/// vehicle's speed; ≤ 0 and non-finite values are refused naming V and the
/// allowed range, before and after initialisation.
#[test]
fn speed_is_a_continuous_input_that_must_stay_positive() {
    for d in [vehicle::load("wickens-three-axle").unwrap(), nonlinear_three_axle("linear")] {
        let speed = d.speed;
        let mut sim = Simulation::new(d).unwrap();
        let v = sim.variables().iter().find(|v| v.name == "V").unwrap().clone();
        assert_eq!((v.causality, v.variability, v.unit.as_str(), v.start), (Causality::Input, Variability::Continuous, "m/s", Some(speed)));
        for initialised in [false, true] {
            for bad in [0.0, -0.0, -3.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let e = sim.set_real(v.vr, bad).unwrap_err().to_string();
                assert!(e.contains("'V'") && e.contains("> 0 m/s") && e.contains("finite"), "{bad}: {e}");
            }
            assert_eq!(get(&mut sim, "V"), speed, "a refused value is not applied");
            if !initialised {
                sim.initialize().unwrap();
            }
        }
        set(&mut sim, "V", 0.5 * speed);
        assert_eq!(get(&mut sim, "V"), 0.5 * speed);
    }
}

/// The linear model follows a change of V with the matrices of the new
/// speed: the free response after the change is e^{S(V₂)·t}·x(switch), the
/// matrix exponential of the state matrix (nalgebra's Padé exponential, not
/// the integrator), and the stability outputs are the eigenvalue of V₂.
#[test]
fn a_speed_change_rebuilds_the_linear_matrices() {
    let d = vehicle::load("wickens-three-axle").unwrap();
    let model = LinearModel::new(&Assembly::new(&d).unwrap());
    let mut sim = Simulation::new(d).unwrap();
    set(&mut sim, "V", 20.0);
    set(&mut sim, "wheelset[1].y_start", 0.003);
    sim.setup_experiment(Some(1e-10), 0.0).unwrap();
    sim.initialize().unwrap();
    let h = 1e-3;
    for k in 0..200 {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
    }
    let v2 = 35.0;
    set(&mut sim, "V", v2);
    let x0 = nalgebra::DVector::from_column_slice(&sim.state().x);
    for k in 200..500 {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
    }
    let exact = (model.state_matrix(v2) * 0.3).exp() * &x0;
    let x = nalgebra::DVector::from_column_slice(&sim.state().x);
    let err = (&x - &exact).amax();
    assert!(err < 1e-7 * x0.amax(), "after 0.3 s at V = {v2}: error {err:e} against |x0| {:e}", x0.amax());
    // The speed at the switch matters: the response at 20 m/s differs.
    let at_v1 = (model.state_matrix(20.0) * 0.3).exp() * &x0;
    assert!((&x - &at_v1).amax() > 1e3 * err.max(1e-15));
    let e = eigen::least_damped(&model, v2);
    assert_eq!(get(&mut sim, "stability.margin"), e.re);
    assert_eq!(get(&mut sim, "stability.frequency"), e.im.abs() / std::f64::consts::TAU);
}

/// Every lateral coordinate has an `…ay` output next to its `…y`.
fn acceleration_names(sim: &Simulation) -> Vec<(String, String)> {
    let names: Vec<String> = sim.variables().iter().map(|v| v.name.clone()).collect();
    let lateral: Vec<&String> = names.iter().filter(|n| n.ends_with(".y")).collect();
    let acc: Vec<(String, String)> =
        names.iter().filter_map(|n| n.strip_suffix(".ay").map(|stem| (n.clone(), format!("{stem}.y_rate")))).collect();
    assert_eq!(acc.len(), lateral.len(), "one acceleration per lateral coordinate: {acc:?}");
    for (a, rate) in &acc {
        assert!(names.contains(rate), "{a} without {rate}");
        let v = sim.variables().iter().find(|v| &v.name == a).unwrap();
        assert_eq!((v.causality, v.unit.as_str()), (Causality::Output, "m/s2"));
        assert!(v.description.contains("V^2*kappa - g*cant"), "{}", v.description);
    }
    acc
}

/// On tangent track the acceleration outputs are the time derivative of the
/// `_rate` outputs: a central difference over the communication steps
/// (error (ωh)²/6 ≈ 1e-4 for the fastest wheelset mode at h = 0.1 ms).
fn accelerations_match_the_rate_derivative(desc: Description, v: f64) {
    let mut sim = Simulation::new(desc).unwrap();
    let acc = acceleration_names(&sim);
    set(&mut sim, "V", v);
    set(&mut sim, "wheelset[1].y_start", 0.003);
    sim.setup_experiment(Some(1e-11), 0.0).unwrap();
    sim.initialize().unwrap();
    let h = 1e-4;
    let mut rows: Vec<Vec<(f64, f64)>> = Vec::new();
    for k in 0..600 {
        rows.push(acc.iter().map(|(a, r)| (get(&mut sim, a), get(&mut sim, r))).collect());
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
    }
    for (j, (name, _)) in acc.iter().enumerate() {
        let peak = rows.iter().map(|r| r[j].0.abs()).fold(0.0, f64::max);
        assert!(peak > 1e-3, "{name} stays at {peak} m/s2: nothing is tested");
        for k in 1..rows.len() - 1 {
            let fd = (rows[k + 1][j].1 - rows[k - 1][j].1) / (2.0 * h);
            let ay = rows[k][j].0;
            assert!((ay - fd).abs() < 2e-3 * peak, "{name} at t = {:.4} s: {ay} vs finite difference {fd} (peak {peak})", k as f64 * h);
        }
    }
}

#[test]
fn linear_accelerations_are_the_derivative_of_the_rates() {
    accelerations_match_the_rate_derivative(vehicle::load("wickens-three-axle").unwrap(), 30.0);
    // Car body and two bogie frames.
    accelerations_match_the_rate_derivative(vehicle::load("manchester-coach").unwrap(), 30.0);
}

#[test]
fn nonlinear_accelerations_are_the_derivative_of_the_rates() {
    accelerations_match_the_rate_derivative(nonlinear_three_axle("shen-hedrick-elkins"), 30.0);
}

/// On a constant curve, once the vehicle has settled (ÿ = 0), every body and
/// wheelset shows the uncompensated lateral acceleration V²κ − g·φ0.
fn steady_curve(desc: Description, v: f64, radius: f64, cant: f64, seconds: f64) {
    let mut sim = Simulation::new(desc).unwrap();
    let acc = acceleration_names(&sim);
    set(&mut sim, "V", v);
    sim.setup_experiment(Some(1e-9), 0.0).unwrap();
    sim.initialize().unwrap();
    set(&mut sim, "track.curvature", 1.0 / radius);
    set(&mut sim, "track.cant", cant);
    let h = 0.01;
    for k in 0..(seconds / h) as usize {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
    }
    let expected = v * v / radius - 9.81 * cant;
    assert!(expected.abs() > 0.1);
    for (name, _) in &acc {
        let ay = get(&mut sim, name);
        assert!((ay - expected).abs() < 1e-5 * expected.abs(), "{name}: {ay} m/s2 vs V²κ − gφ0 = {expected}");
    }
}

#[test]
fn steady_curve_gives_the_uncompensated_acceleration() {
    steady_curve(vehicle::load("wickens-three-axle").unwrap(), 20.0, 800.0, 0.02, 30.0);
    steady_curve(vehicle::load("manchester-coach").unwrap(), 30.0, 1500.0, 0.05, 30.0);
    // Coned wheels, creep forces from Shen–Hedrick–Elkins: a large radius
    // keeps the wheelsets far from the flange.
    steady_curve(nonlinear_three_axle("shen-hedrick-elkins"), 30.0, 3000.0, 0.0, 20.0);
}

/// A speed that changes from step to step (a longitudinal train model
/// accelerating at a): the nonlinear model keeps each wheelset's spin Ω
/// across the changes, so the wheelsets are spun up by their longitudinal
/// creep forces. The spin equation Iy·Ω̇ = −Σ r·Fx (no torque input) with
/// Ω̇ = a/r0 gives ΣFx = −Iy·a/r0² on each wheelset, and Ω stays on V/r0.
/// (The steps are short against the spin relaxation time, about 1.4 ms
/// here, so the force sampled at the end of a step is within h/(2τ) ≈ 1 %
/// of its mean.)
#[test]
fn nonlinear_model_follows_an_accelerating_speed() {
    let d = nonlinear_three_axle("shen-hedrick-elkins");
    let asm = Assembly::new(&d).unwrap();
    let mut sim = Simulation::new(d).unwrap();
    let (v0, a, h) = (20.0, 1.0, 2e-5);
    set(&mut sim, "V", v0);
    sim.setup_experiment(Some(1e-8), 0.0).unwrap();
    sim.initialize().unwrap();
    let steps = 25_000;
    for k in 0..steps {
        let t = k as f64 * h;
        set(&mut sim, "V", v0 + a * t);
        assert_eq!(sim.do_step(t, h).unwrap(), StepOutcome::Completed);
    }
    let v_end = v0 + a * (steps - 1) as f64 * h;
    for (k, w) in asm.wheelsets.iter().enumerate() {
        let fx = get(&mut sim, &format!("wheelset[{}].left.Fx", k + 1)) + get(&mut sim, &format!("wheelset[{}].right.Fx", k + 1));
        let expected = -w.spin_inertia * a / (w.r0 * w.r0);
        assert!((fx - expected).abs() < 0.03 * expected.abs(), "wheelset {}: ΣFx = {fx} N vs −Iy·a/r0² = {expected} N", k + 1);
        let omega = get(&mut sim, &format!("wheelset[{}].omega", k + 1));
        assert!((omega - v_end / w.r0).abs() < 1e-4 * omega, "wheelset {}: Ω = {omega} vs V/r0 = {}", k + 1, v_end / w.r0);
    }
    assert!((sim.distance() - (v0 * 0.5 + 0.5 * a * 0.25)).abs() < 1e-3, "distance {}", sim.distance());
}

/// `railfmu simulate` writes the accelerations as CSV columns.
#[test]
fn simulate_writes_the_acceleration_columns() {
    let out = std::env::temp_dir().join(format!("railfmu-ay-{}.csv", std::process::id()));
    let r = std::process::Command::new(env!("CARGO_BIN_EXE_railfmu"))
        .args(["simulate", "manchester-coach", "--stop-time", "0.02", "--radius", "1200", "--tangent", "0", "--transition", "1", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let _ = std::fs::remove_file(&out);
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    for col in ["wheelset[1].ay", "wheelset[4].ay", "body.ay", "f1.ay", "f2.ay"] {
        assert!(header.contains(&col), "{col} missing from {header:?}");
    }
}

/// A stable vehicle left to decay for 400 s: its state would reach
/// subnormal numbers (below 2.2e-308, on which every step is ~40 times
/// slower); it is set to zero below 1e-250 instead.
#[test]
fn a_decayed_state_never_becomes_subnormal() {
    let mut sim = Simulation::new(vehicle::load("wickens-three-axle").unwrap()).unwrap();
    set(&mut sim, "wheelset[1].y_start", 0.003);
    sim.initialize().unwrap();
    let mut smallest = f64::INFINITY;
    for k in 0..400_000 {
        assert_eq!(sim.do_step(k as f64 * 1e-3, 1e-3).unwrap(), StepOutcome::Completed);
        for x in &sim.state().x {
            assert!(!x.is_subnormal(), "t = {} s: subnormal state {x:e}", k as f64 * 1e-3);
            if *x != 0.0 {
                smallest = smallest.min(x.abs());
            }
        }
    }
    assert!(smallest < 1e-200, "the state decayed only to {smallest:e}: nothing tested");
    assert!(sim.state().x.iter().all(|x| *x == 0.0), "at 400 s the decayed state is zero");
}
