//! The nonlinear model behind the simulation layer (what the FMU runs).

use railfmu::dynamics::linear::Side;
use railfmu::dynamics::nonlinear::Validity;
use railfmu::simulation::{Simulation, StepOutcome, Termination};
use railfmu::vehicle::{self, Description};

fn nonlinear(law: &str) -> Description {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/vehicles/three-axle-nonlinear.toml");
    let mut d = vehicle::load(path).unwrap();
    d.contact.as_mut().unwrap().creep_law = law.into();
    d
}

fn run(desc: Description, v: f64, y_start: f64, steps: usize) -> (Simulation, Vec<f64>) {
    let mut sim = Simulation::new(desc).unwrap();
    let vr = |sim: &Simulation, n: &str| sim.vr(n).unwrap_or_else(|| panic!("no {n}"));
    let (vv, ys) = (vr(&sim, "V"), vr(&sim, "wheelset[1].y_start"));
    sim.set_real(vv, v).unwrap();
    sim.set_real(ys, y_start).unwrap();
    sim.setup_experiment(Some(1e-8), 0.0).unwrap();
    sim.initialize().unwrap();
    let y1 = vr(&sim, "wheelset[1].y");
    let h = 1e-3;
    let mut out = Vec::new();
    for k in 0..steps {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
        out.push(sim.get_real(y1).unwrap());
    }
    (sim, out)
}

/// With linear creep and coned geometry the nonlinear simulation follows the
/// linear one for small motions (the nonlinear model reduces to docs/EQUATIONS.md §3).
#[test]
fn small_motion_matches_the_linear_simulation() {
    let (_, nl) = run(nonlinear("linear"), 30.0, 0.5e-3, 2000);
    let mut lin_desc = nonlinear("linear");
    lin_desc.contact = None;
    let (_, lin) = run(lin_desc, 30.0, 0.5e-3, 2000);
    let peak = lin.iter().fold(0.0f64, |m, y| m.max(y.abs()));
    let worst = nl.iter().zip(&lin).map(|(a, b)| (a - b).abs()).fold(0.0f64, f64::max);
    assert!(worst < 1e-3 * peak, "largest difference {worst} m against a peak of {peak} m");
}

/// The nonlinear FMU's extra interface: friction and torque inputs, per-wheel
/// outputs; a traction torque accelerates the wheelset's spin and produces
/// longitudinal creep forces that balance it (ΣFx·r0 = T in steady state).
#[test]
fn traction_torque_through_the_simulation() {
    let mut sim = Simulation::new(nonlinear("shen-hedrick-elkins")).unwrap();
    let vr = |n: &str| sim.vr(n).unwrap_or_else(|| panic!("no {n}"));
    let (t1, om, fxl, fxr, util) = (
        vr("wheelset[1].torque"),
        vr("wheelset[1].omega"),
        vr("wheelset[1].left.Fx"),
        vr("wheelset[1].right.Fx"),
        vr("wheelset[1].left.utilisation"),
    );
    let v = vr("V");
    sim.set_real(v, 20.0).unwrap();
    sim.initialize().unwrap();
    let omega0 = sim.get_real(om).unwrap();
    assert!((omega0 - 20.0 / 0.45).abs() < 1e-9, "{omega0}");
    let torque = 4000.0;
    sim.set_real(t1, torque).unwrap();
    let h = 1e-3;
    for k in 0..2000 {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
    }
    let fx = sim.get_real(fxl).unwrap() + sim.get_real(fxr).unwrap();
    assert!((fx * 0.45 - torque).abs() < 0.01 * torque, "ΣFx·r0 = {} vs T = {torque}", fx * 0.45);
    assert!(sim.get_real(om).unwrap() > omega0);
    let u = sim.get_real(util).unwrap();
    assert!(u > 0.0 && u < 1.0, "utilisation {u}");
}

/// Wheel lift ends the run (the FMU answers fmi2Discard with this reason):
/// the two-axle vehicle with `load_height = 1.8 m` in a curve at 6 m/s² of
/// cant deficiency lifts its inner wheels (rigid estimate: above ≈ 4.1 m/s²,
/// see tests/nonlinear_model.rs); at 3 m/s² it runs on. The curvature
/// ramps in over 2 s (a transition of 60 m: a step would overshoot).
#[test]
fn wheel_lift_terminates_the_simulation() {
    for (a, lifts) in [(3.0, false), (6.0, true)] {
        let mut d = vehicle::load("wickens-two-axle").unwrap();
        d.contact =
            Some(railfmu::vehicle::ContactSpec { load_height: Some(1.8), ..railfmu::vehicle::ContactSpec::coned("shen-hedrick-elkins") });
        let mut sim = Simulation::new(d).unwrap();
        let v = 30.0;
        sim.set_real(sim.vr("V").unwrap(), v).unwrap();
        let curvature = sim.vr("track.curvature").unwrap();
        sim.setup_experiment(Some(1e-6), 0.0).unwrap();
        sim.initialize().unwrap();
        let h = 1e-2;
        let mut outcome = StepOutcome::Completed;
        for k in 0..400 {
            let t = k as f64 * h;
            sim.set_real(curvature, a / (v * v) * (t / 2.0).min(1.0)).unwrap();
            outcome = sim.do_step(t, h).unwrap();
            if outcome != StepOutcome::Completed {
                break;
            }
        }
        eprintln!("a = {a}: {outcome:?}");
        match outcome {
            StepOutcome::Terminated(reason) => {
                assert!(lifts, "a = {a}: {reason}");
                // The inner (left, curvature > 0 turns towards +y) wheel lifts.
                let lift = matches!(reason, Termination::Invalid { reason: Validity::WheelLift { side: Side::Left, load, .. }, .. } if load <= 0.0);
                assert!(lift, "{reason}");
            }
            other => assert!(!lifts, "a = {a}: no wheel lift in 4 s ({other:?})"),
        }
    }
}

/// The wear number Tγ of every wheel is the creep power per metre rolled
/// (power / V). With the spin moment's share it is the contact's whole
/// dissipation per metre, −(Fx ξx + Fy ξy + Mz φ) ≥ 0: for Kalker's linear
/// law the f23 cross terms cancel (f11 ξx² + f22 ξy² + f33 φ²), and the
/// saturation scales all three forces alike. Tγ alone may be slightly
/// negative on a wheel where spin drives the lateral force. The coned
/// geometry has no flange-side point, so its flange_Q is zero.
#[test]
fn wear_number_is_the_creep_power_per_metre() {
    let mut sim = Simulation::new(nonlinear("shen-hedrick-elkins")).unwrap();
    let v = 30.0;
    sim.set_real(sim.vr("V").unwrap(), v).unwrap();
    sim.set_real(sim.vr("track.curvature").unwrap(), 1.0 / 400.0).unwrap();
    sim.setup_experiment(Some(1e-6), 0.0).unwrap();
    sim.initialize().unwrap();
    for k in 0..1000 {
        assert_eq!(sim.do_step(k as f64 * 1e-3, 1e-3).unwrap(), StepOutcome::Completed);
    }
    let mut total = 0.0;
    for k in 1..=3 {
        for side in ["left", "right"] {
            let get = |sim: &mut Simulation, q: &str| {
                let vr = sim.vr(&format!("wheelset[{k}].{side}.{q}")).unwrap();
                sim.get_real(vr).unwrap()
            };
            let (tg, p, fq) = (get(&mut sim, "Tgamma"), get(&mut sim, "power"), get(&mut sim, "flange_Q"));
            assert!((tg - p / v).abs() <= 1e-12 * p.abs().max(1.0), "Tγ {tg} vs power/V {}", p / v);
            let (mz, phi) = (get(&mut sim, "Mz"), get(&mut sim, "spin"));
            assert!(tg - mz * phi >= -1e-9 * tg.abs().max(1.0), "dissipation {} < 0 (Tγ {tg})", tg - mz * phi);
            assert_eq!(fq, 0.0);
            total += tg - mz * phi;
        }
    }
    eprintln!("creep dissipation in the 400 m curve at 30 m/s: {total:.3} N (J per metre)");
    assert!(total > 0.0, "a curve costs creep energy: {total}");
}

/// After a step the simulation takes the outputs and accelerations from the
/// evaluation that checked the step's end; they must be what a fresh
/// computation at the same state and inputs gives (the state set back
/// through `set_state`, which makes every output be computed again). The
/// three-axle vehicle on S1002/UIC60 with Shen–Hedrick–Elkins creep and a
/// load height, a changing alignment input at every step and a curvature
/// input stepped on after 0.1 s, 300 steps of 1 ms from a 2 mm offset: every
/// output and acceleration bit for bit.
#[test]
fn outputs_after_a_step_are_those_computed_afresh() {
    use railfmu::simulation::Causality;
    let mut desc = nonlinear("shen-hedrick-elkins");
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/data/profiles");
    let c = desc.contact.as_mut().unwrap();
    c.wheel = Some(format!("{data}/MBench_S1002_v3.prw"));
    c.rail = Some(format!("{data}/MBench_UIC60_v3.prr"));
    c.inclination = Some(1.0 / 40.0);
    c.load_height = Some(1.6);
    let mut sim = Simulation::new(desc).unwrap();
    let vr = |sim: &Simulation, n: &str| sim.vr(n).unwrap_or_else(|| panic!("no {n}"));
    let (vv, ys, y0, kappa) = (vr(&sim, "V"), vr(&sim, "wheelset[1].y_start"), vr(&sim, "track.y0"), vr(&sim, "track.curvature"));
    sim.set_real(vv, 40.0).unwrap();
    sim.set_real(ys, 2e-3).unwrap();
    sim.setup_experiment(Some(1e-6), 0.0).unwrap();
    sim.initialize().unwrap();
    let outs: Vec<u32> = sim.variables().iter().filter(|v| v.causality == Causality::Output).map(|v| v.vr).collect();
    assert!(outs.len() > 50, "{} outputs", outs.len());
    let h = 1e-3;
    for k in 0..300 {
        let t = k as f64 * h;
        sim.set_real(y0, 1e-3 * (37.0 * t).sin()).unwrap();
        sim.set_real(kappa, if k > 100 { 1.0 / 1200.0 } else { 0.0 }).unwrap();
        assert_eq!(sim.do_step(t, h).unwrap(), StepOutcome::Completed, "step {k}");
        if k % 7 != 0 {
            continue;
        }
        let taken: Vec<u64> = outs.iter().map(|&v| sim.value(v).unwrap().to_bits()).collect();
        let state = sim.state().clone();
        sim.set_state(&state).unwrap();
        let fresh: Vec<u64> = outs.iter().map(|&v| sim.value(v).unwrap().to_bits()).collect();
        for ((a, b), &v) in taken.iter().zip(&fresh).zip(&outs) {
            assert_eq!(a, b, "{} at step {k}: {} vs {}", sim.variables()[v as usize].name, f64::from_bits(*a), f64::from_bits(*b));
        }
    }
}
