//! The simulation layer (what the FMU runs) against the analyses computed
//! independently from the same matrices.

use railfmu::dynamics::{LinearModel, curving};
use railfmu::simulation::{DIVERGENCE_LIMIT, SimError, Simulation, StepOutcome, Termination};
use railfmu::vehicle::{self, Assembly};

mod fit_common;
use fit_common::fit_decay;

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

/// Releases `desc` at speed `v` from wheelset 1 displaced by `y_start` (m)
/// and samples wheelset[1].y every millisecond from `skip` to `stop` s
/// (tolerance 1e-9). Returns the times, the samples and the running
/// simulation.
fn free_response(desc: vehicle::Description, v: f64, y_start: f64, skip: f64, stop: f64) -> (Vec<f64>, Vec<f64>, Simulation) {
    let mut sim = Simulation::new(desc).unwrap();
    set(&mut sim, "V", v).unwrap();
    set(&mut sim, "wheelset[1].y_start", y_start).unwrap();
    sim.setup_experiment(Some(1e-9), 0.0).unwrap();
    sim.initialize().unwrap();
    let y1 = sim.vr("wheelset[1].y").unwrap();
    let h = 1e-3;
    let (mut t, mut y) = (Vec::new(), Vec::new());
    for k in 0..(stop / h).round() as usize {
        assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
        let tk = (k + 1) as f64 * h;
        if tk >= skip {
            t.push(tk);
            y.push(sim.get_real(y1).unwrap());
        }
    }
    (t, y, sim)
}

/// `stability.margin` and `stability.frequency` are the real part and the
/// frequency of the least-damped eigenvalue at the current speed. Checked
/// against an independent quantity: the growth rate and frequency of the
/// simulated free response at that speed (peaks and zero crossings of
/// wheelset 1 from 2 to 10 s, after the faster modes have died out; see
/// tests/fit_common), below V_B = 48.65 m/s (decaying, docs/EQUATIONS.md §7) and above
/// it (growing). Tolerances 1e-4 of the rate and 1e-6 of the frequency, ten
/// times what the fit resolves (measured: 7.5e-6 and 7e-8 at 45 m/s, where
/// the next mode, 2 s after the release, still adds a trace; 1.4e-7 and
/// 1.1e-8 at 52 m/s). The margin follows a change of the tunable speed.
#[test]
fn stability_margin_is_the_growth_rate_of_the_free_response() {
    let mut margins = Vec::new();
    for (v, y_start) in [(45.0, 3e-3), (52.0, 1e-5)] {
        let (t, y, mut sim) = free_response(three_axle_soft(), v, y_start, 2.0, 10.0);
        let (margin, frequency) = (get(&mut sim, "stability.margin"), get(&mut sim, "stability.frequency"));
        let (sigma, omega) = fit_decay(&t, &y);
        let f = omega / std::f64::consts::TAU;
        eprintln!("V = {v}: margin {margin:.9} 1/s, fitted {sigma:.9}; frequency {frequency:.9} Hz, fitted {f:.9}");
        assert_eq!(margin > 0.0, v > 48.65, "V = {v}: margin {margin}");
        assert!((sigma - margin).abs() < 1e-4 * margin.abs(), "V = {v}: fitted rate {sigma} 1/s vs margin {margin}");
        assert!((f - frequency).abs() < 1e-6 * frequency, "V = {v}: fitted {f} Hz vs {frequency}");
        margins.push(margin);
    }
    // The tunable speed: an instance started at 45 m/s and set to 52 m/s has the margin of 52 m/s.
    let mut sim = Simulation::new(three_axle_soft()).unwrap();
    set(&mut sim, "V", 45.0).unwrap();
    sim.initialize().unwrap();
    assert_eq!(get(&mut sim, "stability.margin"), margins[0]);
    sim.do_step(0.0, 0.01).unwrap();
    set(&mut sim, "V", 52.0).unwrap();
    assert_eq!(get(&mut sim, "stability.margin"), margins[1]);
    // A fixed parameter cannot change after initialisation.
    assert!(matches!(set(&mut sim, "kyd", 0.2e6), Err(SimError::NotSettable(..))));
    // A non-positive speed is refused with the reason.
    let e = set(&mut sim, "V", 0.0).unwrap_err().to_string();
    assert!(e.contains("'V'") && e.contains("> 0"), "{e}");
}

/// A two-axle vehicle of unequal wheelsets (the front one, w1, with
/// independently rotating wheels), written here, running in reverse (stable
/// up to 25.5 m/s).
const UNEQUAL_TWO_AXLE: &str = r#"
name = "unequal two-axle"
description = "test vehicle: unequal wheelsets, the front with independently rotating wheels"
reference = "none"
speed = 15.0
direction = "reverse"

[[wheelset]]
name = "w1"
x = 2.5
r0 = 0.46
l = 0.75
lambda = 0.25
delta0 = 0.08
epsilon = 9.0
W = 70e3
f11 = 7e6
f22 = 6e6
f23 = 12e3
f33 = 15.0
mass = 1100
yaw_inertia = 600
spin_inertia = 120
independent_wheels = true

[[wheelset]]
name = "w2"
x = -2.5
r0 = 0.38
l = 0.72
lambda = 0.05
delta0 = 0.02
epsilon = 1.5
W = 60e3
f11 = 5e6
f22 = 4.5e6
f23 = 8e3
f33 = 9.0
mass = 900
yaw_inertia = 400
spin_inertia = 80

[[body]]
name = "body"
mass = 11000
roll_inertia = 9000
yaw_inertia = 60000

[[element]]
name = "lateral w1"
kind = "lateral"
a = "w1"
b = "body"
stiffness = 4e5
damping = 2e4

[[element]]
name = "yaw w1"
kind = "yaw"
a = "w1"
b = "body"
stiffness = 2e6
damping = 2e4

[[element]]
name = "roll w1"
kind = "roll"
a = "w1"
b = "body"
stiffness = 1e6
damping = 1e4

[[element]]
name = "lateral w2"
kind = "lateral"
a = "w2"
b = "body"
stiffness = 4e5
damping = 2e4

[[element]]
name = "yaw w2"
kind = "yaw"
a = "w2"
b = "body"
stiffness = 2e6
damping = 5e3
"#;

/// On a constant curve with cant the time response settles on the linear
/// steady-curving solution (solved directly from the stiffness matrix), and
/// the per-wheel creep-force outputs are right wheel by wheel:
/// - each equals `curving`'s for that wheel (one function serves both);
/// - Fy_L − Fy_R = 2·f23·δ0/r0, by hand from docs/EQUATIONS.md §2 (the spin of the two
///   contact angles δ0 ± εy/l differs by 2δ0/r0 whatever y is), and
///   Fx_L = −Fx_R (0 on independently rotating wheels);
/// - the whole vehicle's lateral balance, independent of the suspension
///   (internal forces): Σ (Fy_L + Fy_R) − Σ W·ε·y/l = M·(V²κ − g·φ0), the
///   creep forces and the normal forces' lateral components carrying the
///   uncompensated centrifugal force of the total mass M.
///
/// For the three-axle vehicle and a reversed two-axle vehicle of unequal
/// wheelsets. Tolerances: 1e-6 on the coordinates and the forces against
/// `curving` (integration tolerance 1e-8; the slowest mode has decayed by
/// e^-16 after 30 s), 1e-8 on the balance (measured 7e-11: it holds at
/// every instant of the steady state, not only at the end of the transient).
#[test]
fn constant_curve_settles_on_the_steady_curving_solution() {
    let own = vehicle::Description::from_toml(UNEQUAL_TWO_AXLE, "own").unwrap();
    for (d, v, kappa, cant) in [(vehicle::load("wickens-three-axle").unwrap(), 20.0, 1.0 / 800.0, 0.02), (own, 15.0, 1.0 / 400.0, 0.02)] {
        let asm = Assembly::new(&d).unwrap();
        let model = LinearModel::new(&asm);
        let name = d.name.clone();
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
        let mut balance = 0.0;
        for (k, (w, ws)) in steady.wheelsets.iter().zip(&asm.wheelsets).enumerate() {
            let what = format!("{name}, wheelset {}", k + 1);
            let y = get(&mut sim, &format!("wheelset[{}].y", k + 1));
            let psi = get(&mut sim, &format!("wheelset[{}].psi", k + 1));
            assert!((y - w.y).abs() < 1e-6 * w.y.abs().max(1e-3), "{what}: y {y} vs {}", w.y);
            assert!((psi - w.psi).abs() < 1e-6 * w.psi.abs().max(1e-4), "{what}: psi {psi} vs {}", w.psi);
            let force = |sim: &mut Simulation, side: &str, f: &str| get(sim, &format!("wheelset[{}].{side}.{f}", k + 1));
            let (fx, fy) = (
                [force(&mut sim, "left", "Fx"), force(&mut sim, "right", "Fx")],
                [force(&mut sim, "left", "Fy"), force(&mut sim, "right", "Fy")],
            );
            let scale = fy.iter().chain(&fx).fold(0.0f64, |a, f| a.max(f.abs()));
            for j in 0..2 {
                assert!(
                    (fx[j] - w.fx[j]).abs() < 1e-6 * scale && (fy[j] - w.fy[j]).abs() < 1e-6 * scale,
                    "{what}: {fx:?} {fy:?} vs {:?} {:?}",
                    w.fx,
                    w.fy
                );
            }
            let spin_split = 2.0 * ws.f23 * ws.delta0 / ws.r0;
            assert!(
                (fy[0] - fy[1] - spin_split).abs() < 1e-9 * spin_split,
                "{what}: Fy_L − Fy_R = {} vs 2 f23 δ0/r0 = {spin_split}",
                fy[0] - fy[1]
            );
            assert_eq!(fx[0], -fx[1], "{what}");
            assert_eq!(fx[0] == 0.0, ws.independent_wheels, "{what}: Fx {fx:?}");
            balance += fy[0] + fy[1] - ws.axle_load * ws.epsilon * y / ws.l;
        }
        let total_mass: f64 = model.lateral_mass.iter().sum();
        let expected = total_mass * (v * v * kappa - 9.81 * cant);
        eprintln!("{name}: Σ lateral contact force {balance:.6} N, M·a = {expected:.6} N ({:.1e} relative)", balance / expected - 1.0);
        assert!((balance - expected).abs() < 1e-8 * expected.abs(), "{name}: lateral balance {balance} N vs M·a {expected} N");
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
            StepOutcome::Terminated(Termination::Diverged { variable, value, speed, .. }) => {
                assert!(variable.ends_with(".y") && value.abs() > DIVERGENCE_LIMIT && speed == 120.0, "{variable} = {value} at {speed}");
                return;
            }
            StepOutcome::Terminated(Termination::Unstable { speed, .. }) => {
                assert_eq!(speed, 120.0);
                return;
            }
            StepOutcome::Terminated(other) => panic!("divergence reported as: {other}"),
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
