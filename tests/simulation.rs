//! The simulation layer (what the FMU runs) against the analyses computed
//! independently from the same matrices.

use railfmu::dynamics::{LinearModel, curving, eigen};
use railfmu::simulation::{SimError, Simulation, StepOutcome};
use railfmu::vehicle::{self, Assembly};

fn three_axle_soft() -> vehicle::Description {
    let mut d = vehicle::load("wickens-three-axle").unwrap();
    d.set("kt", 0.1e6).unwrap();
    d.set("kyd", 0.1e6).unwrap();
    d
}

fn set(sim: &mut Simulation, name: &str, v: f64) -> Result<(), SimError> {
    let vr = sim.vr(name).unwrap_or_else(|| panic!("no variable {name}"));
    sim.set_real(vr, v)
}

fn get(sim: &mut Simulation, name: &str) -> f64 {
    let vr = sim.vr(name).unwrap();
    sim.get_real(vr).unwrap()
}

/// `stability.margin` is the real part of the least-damped eigenvalue at the
/// current speed and follows the tunable speed: negative below V_B = 48.65
/// m/s (Wickens §7.4), positive above.
#[test]
fn stability_margin_follows_the_speed() {
    let d = three_axle_soft();
    let model = LinearModel::new(&Assembly::new(&d).unwrap());
    let mut sim = Simulation::new(d).unwrap();
    set(&mut sim, "V", 45.0).unwrap();
    sim.initialize().unwrap();
    let m45 = get(&mut sim, "stability.margin");
    assert_eq!(m45, eigen::least_damped(&model, 45.0).re);
    assert!(m45 < 0.0);
    let f = get(&mut sim, "stability.frequency");
    assert!((f - eigen::least_damped(&model, 45.0).im.abs() / std::f64::consts::TAU).abs() < 1e-12);
    sim.do_step(0.0, 0.01).unwrap();
    set(&mut sim, "V", 52.0).unwrap();
    assert!(get(&mut sim, "stability.margin") > 0.0);
    // A fixed parameter cannot change after initialisation.
    assert!(matches!(set(&mut sim, "kyd", 0.2e6), Err(SimError::NotSettable(..))));
    // A non-positive speed is refused with the reason.
    let e = set(&mut sim, "V", 0.0).unwrap_err().to_string();
    assert!(e.contains("'V'") && e.contains("> 0"), "{e}");
}

/// On a constant curve with cant the time response settles on the linear
/// steady-curving solution (solved directly from the stiffness matrix).
#[test]
fn constant_curve_settles_on_the_steady_curving_solution() {
    let d = vehicle::load("wickens-three-axle").unwrap();
    let asm = Assembly::new(&d).unwrap();
    let model = LinearModel::new(&asm);
    let (v, kappa, cant) = (20.0, 1.0 / 800.0, 0.05);
    let steady = curving::steady_curving(&asm, &model, kappa, cant, v).unwrap();
    let mut sim = Simulation::new(d).unwrap();
    set(&mut sim, "V", v).unwrap();
    sim.setup_experiment(Some(1e-8), 0.0).unwrap();
    sim.initialize().unwrap();
    set(&mut sim, "track.curvature", kappa).unwrap();
    set(&mut sim, "track.cant", cant).unwrap();
    let h = 0.01;
    for k in 0..3000 {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
    }
    for (k, w) in steady.wheelsets.iter().enumerate() {
        let y = get(&mut sim, &format!("wheelset[{}].y", k + 1));
        let psi = get(&mut sim, &format!("wheelset[{}].psi", k + 1));
        assert!((y - w.y).abs() < 1e-6 * w.y.abs().max(1e-3), "wheelset {}: y {y} vs {}", k + 1, w.y);
        assert!((psi - w.psi).abs() < 1e-6 * w.psi.abs().max(1e-4), "wheelset {}: psi {psi} vs {}", k + 1, w.psi);
        let fy = get(&mut sim, &format!("wheelset[{}].left.Fy", k + 1)) + get(&mut sim, &format!("wheelset[{}].right.Fy", k + 1));
        let fy_steady = w.fy[0] + w.fy[1];
        assert!((fy - fy_steady).abs() < 1e-4 * fy_steady.abs().max(1.0), "wheelset {} ΣFy {fy} vs {fy_steady}", k + 1);
    }
}

/// A vehicle far above its bifurcation speed diverges: the step ends with
/// Terminated and a reason, never with NaN outputs.
#[test]
fn divergence_ends_the_run_with_a_reason() {
    let mut sim = Simulation::new(three_axle_soft()).unwrap();
    set(&mut sim, "V", 120.0).unwrap();
    set(&mut sim, "wheelset[1].y_start", 0.001).unwrap();
    sim.initialize().unwrap();
    let h = 1e-3;
    for k in 0..200_000 {
        match sim.do_step(k as f64 * h, h).unwrap() {
            StepOutcome::Completed => {
                assert!(get(&mut sim, "wheelset[1].y").is_finite());
            }
            StepOutcome::Terminated(reason) => {
                assert!(reason.contains("diverged") || reason.contains("non-finite"), "{reason}");
                return;
            }
        }
    }
    panic!("an unstable vehicle did not diverge");
}

/// Before initialisation the outputs (InitialUnknowns) show the start values.
#[test]
fn outputs_show_start_values_before_initialisation() {
    let mut sim = Simulation::new(vehicle::load("wickens-three-axle").unwrap()).unwrap();
    set(&mut sim, "wheelset[1].y_start", 0.003).unwrap();
    assert_eq!(get(&mut sim, "wheelset[1].y"), 0.003);
    sim.initialize().unwrap();
    assert_eq!(get(&mut sim, "wheelset[1].y"), 0.003);
}
