//! Nonlinear steady curving (`railfmu::dynamics::curving_nonlinear` and
//! `railfmu curving` with the nonlinear model). Each test names its
//! independent check: a long time simulation of the same curve through
//! `railfmu::simulation::Simulation` (the FMU's code path: track inputs,
//! its own integrator choice), Newton's second law for the whole vehicle
//! (the axles' lateral forces on the track carry the unbalanced centripetal
//! force of all masses, written out in the tests), the roll balance of the
//! weight transfer, the linear model's eigenvalues, and the two solution
//! paths against each other.

#[path = "cli_common/mod.rs"]
mod cli_common;
#[path = "data_common/mod.rs"]
mod data_common;

use cli_common::{ok, railfmu_in};
use railfmu::dynamics::curving_nonlinear::{self, Curve, CurvingError, Method, Options, SteadyCurving};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, Validity, WheelsetInput};
use railfmu::dynamics::{LinearModel, eigen};
use railfmu::simulation::{Simulation, StepOutcome};
use railfmu::vehicle::{self, Assembly, ContactSpec, Description};
use std::path::Path;
use std::time::Instant;

const G: f64 = 9.81;

/// A vehicle of our own: a two-axle wagon without bogies, each wheelset on
/// lateral, yaw and roll springs to the body plus a yaw damper in series
/// with a spring (an internal coordinate u per wheelset), conicity 0.2.
/// Masses: body 16 t, wheelsets 1.5 t, so M = 19 000 kg.
const WAGON: &str = r#"
name = "test-wagon"
description = "two-axle wagon for the steady-curving tests"
speed = 25.0

[parameters]
r0 = { value = 0.46, unit = "m" }
l = { value = 0.75, unit = "m" }
lambda = { value = 0.2 }
delta0 = { value = 0.03, unit = "rad" }
epsilon = { value = 9.0 }
W = { value = "(mb + 2*m)*9.81/2", unit = "N" }
f11 = { value = 10.0e6, unit = "N" }
f22 = { value = 9.0e6, unit = "N" }
f23 = { value = 15.0e3, unit = "N.m" }
f33 = { value = 200.0, unit = "N.m2" }
m = { value = 1500, unit = "kg" }
I = { value = 900, unit = "kg.m2" }
Iy = { value = 150, unit = "kg.m2" }
mb = { value = 16000, unit = "kg" }
a = { value = 3.5, unit = "m" }

[[wheelset]]
name = "front"
x = "a"

[[wheelset]]
name = "rear"
x = "-a"

[[body]]
name = "body"
mass = "mb"
roll_inertia = 20000
yaw_inertia = 250000

[[element]]
name = "lateral front"
kind = "lateral"
a = "front"
b = "body"
zb = 0.9
stiffness = 1.0e6
damping = 20e3

[[element]]
name = "yaw front"
kind = "yaw"
a = "front"
b = "body"
stiffness = 3.0e6

[[element]]
name = "yaw damper front"
kind = "yaw"
a = "front"
b = "body"
damping = 40e3
series_stiffness = 5.0e6

[[element]]
name = "roll front"
kind = "roll"
a = "front"
b = "body"
stiffness = 1.2e6
damping = 10e3

[[element]]
name = "lateral rear"
kind = "lateral"
a = "rear"
b = "body"
zb = 0.9
stiffness = 1.0e6
damping = 20e3

[[element]]
name = "yaw rear"
kind = "yaw"
a = "rear"
b = "body"
stiffness = 3.0e6

[[element]]
name = "yaw damper rear"
kind = "yaw"
a = "rear"
b = "body"
damping = 40e3
series_stiffness = 5.0e6

[[element]]
name = "roll rear"
kind = "roll"
a = "rear"
b = "body"
stiffness = 1.2e6
damping = 10e3
"#;

/// Total masses, kg, from the vehicle data: the wagon above; the coach
/// mb + 2 mf + 4 m (Manchester benchmark vehicle 1); the two-axle vehicle
/// mb + 2 m (Wickens §1.4 as built in).
const WAGON_MASS: f64 = 16000.0 + 2.0 * 1500.0;
const COACH_MASS: f64 = 32000.0 + 2.0 * 2615.0 + 4.0 * 1813.0;
const TWO_AXLE_MASS: f64 = 18000.0 + 2.0 * 1250.0;

fn wagon() -> Description {
    Description::from_toml(WAGON, "test-wagon.toml").unwrap()
}

fn s1002_uic60(law: &str, load_height: Option<f64>) -> ContactSpec {
    ContactSpec {
        wheel: Some(data_common::profile("MBench_S1002_v3.prw").to_string_lossy().into_owned()),
        rail: Some(data_common::profile("MBench_UIC60_v3.prr").to_string_lossy().into_owned()),
        load_height,
        ..ContactSpec::coned(law)
    }
}

fn coned(law: &str, load_height: Option<f64>) -> ContactSpec {
    ContactSpec { load_height, ..ContactSpec::coned(law) }
}

fn with(mut d: Description, c: ContactSpec) -> Description {
    d.contact = Some(c);
    d
}

fn model(desc: &Description) -> (Assembly, NonlinearModel) {
    let asm = Assembly::new(desc).unwrap();
    let m = NonlinearModel::new(&asm, desc.contact.as_ref().unwrap(), Path::new(".")).unwrap();
    (asm, m)
}

/// The equilibrium and the wall-clock time it took, s.
fn solve(desc: &Description, curve: &Curve, opts: &Options) -> (Result<SteadyCurving, CurvingError>, f64) {
    let (asm, m) = model(desc);
    let t = Instant::now();
    let r = curving_nonlinear::steady_curving(&m, &asm, curve, opts);
    (r, t.elapsed().as_secs_f64())
}

/// Only the time integration (the first two paths switched off).
fn integration_only() -> Options {
    Options { newton: false, continuation: false, ..Options::default() }
}

/// Per wheelset y, ψ, Q_L, Y_L, Q_R, Y_R from the simulation's outputs.
type Sampled = Vec<[f64; 6]>;

/// A long run of `Simulation` on the constant curve from the centred
/// vehicle (the curve inputs applied at t = 0): the outputs at the end and
/// 2 s before, and the wall-clock time, s.
fn simulate(desc: &Description, curve: &Curve, seconds: f64) -> (Sampled, Sampled, f64) {
    let started = Instant::now();
    let mut sim = Simulation::new(desc.clone()).unwrap();
    for (name, v) in [("track.curvature", curve.curvature), ("track.cant", curve.cant), ("V", curve.speed), ("mu", curve.mu)] {
        let vr = sim.vr(name).unwrap();
        sim.set_real(vr, v).unwrap();
    }
    sim.initialize().unwrap();
    let read = |sim: &mut Simulation| -> Sampled {
        (1..=desc.wheelset.len())
            .map(|k| {
                let mut get = |q: &str| {
                    let vr = sim.vr(&format!("wheelset[{k}].{q}")).unwrap();
                    sim.get_real(vr).unwrap()
                };
                [get("y"), get("psi"), get("left.Q"), get("left.Y"), get("right.Q"), get("right.Y")]
            })
            .collect()
    };
    let h = 0.01;
    let steps = (seconds / h).round() as usize;
    let mut before = Vec::new();
    for i in 0..steps {
        let out = sim.do_step(i as f64 * h, h).unwrap();
        assert_eq!(out, StepOutcome::Completed, "simulation of {} stopped", desc.name);
        if i + 1 == steps - (2.0 / h) as usize {
            before = read(&mut sim);
        }
    }
    let end = read(&mut sim);
    (end, before, started.elapsed().as_secs_f64())
}

/// Names and floors (m, rad, N, N) of the sampled quantities.
const QUANTITIES: [(&str, f64); 6] = [("y", 1e-6), ("psi", 1e-6), ("Q_L", 10.0), ("Y_L", 10.0), ("Q_R", 10.0), ("Y_R", 10.0)];

fn close(a: f64, b: f64, rel: f64, floor: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(floor)
}

/// The direct answer agrees with the settled simulation within 1 % (of the
/// value, or of 1 µm, 1 µrad, 10 N for values near zero).
fn assert_matches_simulation(what: &str, c: &SteadyCurving, end: &Sampled, before: &Sampled) {
    for (k, (w, (e, b))) in c.wheelsets.iter().zip(end.iter().zip(before)).enumerate() {
        let direct = [w.y, w.psi, w.left.q, w.left.y, w.right.q, w.right.y];
        for (i, (name, floor)) in QUANTITIES.iter().enumerate() {
            // The run must have settled: 2 s earlier it was already there.
            assert!(close(e[i], b[i], 1e-3, *floor), "{what}: wheelset {} {name} still moving: {} then {}", k + 1, b[i], e[i]);
            assert!(close(direct[i], e[i], 1e-2, *floor), "{what}: wheelset {} {name}: direct {} vs simulation {}", k + 1, direct[i], e[i]);
        }
    }
}

fn describe(c: &SteadyCurving) -> String {
    let ws: Vec<String> = c
        .wheelsets
        .iter()
        .map(|w| format!("y {:.4} mm ψ {:.4} mrad Y/Q {:.4}/{:.4}", w.y * 1e3, w.psi * 1e3, w.left.y_over_q, w.right.y_over_q))
        .collect();
    format!(
        "{} ({} steps, {} it, {:.2} s integrated), residual {:.1e}, margin {:.3} 1/s; {}",
        c.method.as_str(),
        c.continuation_steps,
        c.newton_iterations,
        c.settle_time,
        c.residual,
        c.stability_margin,
        ws.join("; ")
    )
}

/// Source: a 30 s run of `Simulation` (the FMU's code) on the same curve.
/// Coned geometry with Shen–Hedrick–Elkins creep and weight transfer
/// (load_height 1.5 m): the built-in two-axle vehicle and the test wagon
/// (series yaw dampers), R = 1000 m, cant 0.05 rad, 30 m/s.
#[test]
fn matches_a_long_simulation_on_coned_geometry() {
    let curve = Curve { curvature: 1.0 / 1000.0, cant: 0.05, speed: 30.0, mu: 0.3 };
    for desc in [vehicle::load("wickens-two-axle").unwrap(), wagon()] {
        let d = with(desc, coned("shen-hedrick-elkins", Some(1.5)));
        let (c, t) = solve(&d, &curve, &Options::default());
        let c = c.unwrap();
        let (end, before, ts) = simulate(&d, &curve, 30.0);
        eprintln!("{} coned: {} in {t:.3} s; simulation {ts:.2} s", d.name, describe(&c));
        assert_matches_simulation(&d.name, &c, &end, &before);
        assert!(c.stability_margin < 0.0, "the simulation settled, so the equilibrium is stable: {}", c.stability_margin);
    }
}

/// Source: as above, on the S1002 wheel and UIC60 rail (Manchester
/// benchmark files) with load_height 1.5 m: the Manchester coach at
/// R = 1200 m, cant 0.1 rad, 30 m/s with Shen–Hedrick–Elkins and Polach
/// creep (the case where the linear answer, −6.73 mm, lies past the contact
/// jump to the flange), and the test wagon at R = 600 m, 25 m/s, cant 0
/// (its leading wheelset in the flange root, between the jumps at −4.85 and
/// −6.25 mm). At R = 800 m the wagon's leading wheelset sits on the jump at
/// −4.85 mm and the simulation still creeps after 30 s, so it is no
/// reference there.
#[test]
fn matches_a_long_simulation_on_s1002_uic60() {
    let coach = Curve { curvature: 1.0 / 1200.0, cant: 0.1, speed: 30.0, mu: 0.3 };
    let cases = [
        (vehicle::load("manchester-coach").unwrap(), "shen-hedrick-elkins", coach),
        (vehicle::load("manchester-coach").unwrap(), "polach", coach),
        (wagon(), "shen-hedrick-elkins", Curve { curvature: 1.0 / 600.0, cant: 0.0, speed: 25.0, mu: 0.3 }),
    ];
    for (desc, law, curve) in cases {
        let d = with(desc, s1002_uic60(law, Some(1.5)));
        let (c, t) = solve(&d, &curve, &Options::default());
        let c = c.unwrap();
        let (end, before, ts) = simulate(&d, &curve, 30.0);
        eprintln!("{} {law}: {} in {t:.3} s; simulation {ts:.2} s: {:?}", d.name, describe(&c), end);
        assert_matches_simulation(&format!("{} {law}", d.name), &c, &end, &before);
        assert!(c.stability_margin < 0.0);
    }
}

/// Newton's second law for the whole vehicle at steady state: the suspension
/// forces are internal, so the axles' lateral forces on the track add up to
/// Σ ΣY = −M·(V²κ − g·φ0) with M the total mass (written above from the
/// vehicle data), to 0.5 % or better, under cant deficiency and excess, on
/// both geometries.
#[test]
fn the_axles_carry_the_unbalanced_centripetal_force() {
    let cases = [
        (vehicle::load("manchester-coach").unwrap(), COACH_MASS, Curve { curvature: 1.0 / 1200.0, cant: 0.1, speed: 30.0, mu: 0.3 }),
        (vehicle::load("manchester-coach").unwrap(), COACH_MASS, Curve { curvature: -1.0 / 500.0, cant: -0.05, speed: 30.0, mu: 0.3 }),
        (vehicle::load("wickens-two-axle").unwrap(), TWO_AXLE_MASS, Curve { curvature: 1.0 / 600.0, cant: 0.02, speed: 25.0, mu: 0.3 }),
        (wagon(), WAGON_MASS, Curve { curvature: 1.0 / 800.0, cant: 0.0, speed: 25.0, mu: 0.3 }),
        (wagon(), WAGON_MASS, Curve { curvature: 1.0 / 2000.0, cant: 0.08, speed: 15.0, mu: 0.3 }),
    ];
    for (desc, mass, curve) in cases {
        for contact in [coned("shen-hedrick-elkins", None), s1002_uic60("polach", Some(1.6))] {
            let profiles = contact.wheel.is_some();
            let d = with(desc.clone(), contact);
            let c = solve(&d, &curve, &Options::default()).0.unwrap();
            let sum_y: f64 = c.wheelsets.iter().map(|w| w.sum_y).sum();
            let expected = -mass * (curve.speed * curve.speed * curve.curvature - G * curve.cant);
            eprintln!(
                "{} (profiles {profiles}) κ = {:.5}: Σ ΣY = {sum_y:.2} N, −M·a = {expected:.2} N; {}",
                d.name,
                curve.curvature,
                describe(&c)
            );
            assert!((sum_y - expected).abs() <= 5e-3 * expected.abs(), "{}: Σ ΣY {sum_y} vs {expected}", d.name);
            // Each axle's Prud'homme margin is its limit 10 kN + W/3 minus |ΣY|.
            for (w, ws) in c.wheelsets.iter().zip(&Assembly::new(&d).unwrap().wheelsets) {
                assert!((w.prudhomme_margin - (10e3 + ws.axle_load / 3.0 - w.sum_y.abs())).abs() < 1e-6);
            }
        }
    }
}

/// Roll balance with load_height h: each axle keeps Q_L + Q_R = W (W from
/// the vehicle data: (mb + 2 mf + 4 m)·g/4 for the coach, (mb + 2m)·g/2 for
/// the wagon), and, since at equilibrium the suspension forces on the
/// wheelsets carry the bodies' −m_bodies·a, the axles' roll moments about
/// the rail add up to Σ (l_L Q_L − l_R Q_R) = −(h·m_bodies + r·Σ m_w)·a with
/// the levers of the contact table at each wheelset's y (Wickens §1.6, as
/// in tests/nonlinear_model.rs). Holds only at a true equilibrium.
#[test]
fn weight_transfer_balances_the_roll_moment() {
    let h = 1.5;
    let cases = [
        (
            vehicle::load("manchester-coach").unwrap(),
            COACH_MASS,
            4.0 * 1813.0,
            Curve { curvature: 1.0 / 1200.0, cant: 0.1, speed: 30.0, mu: 0.3 },
        ),
        (
            vehicle::load("manchester-coach").unwrap(),
            COACH_MASS,
            4.0 * 1813.0,
            Curve { curvature: 1.0 / 400.0, cant: 0.0, speed: 25.0, mu: 0.3 },
        ),
        (wagon(), WAGON_MASS, 2.0 * 1500.0, Curve { curvature: 1.0 / 800.0, cant: 0.0, speed: 25.0, mu: 0.3 }),
    ];
    for (desc, mass, m_wheelsets, curve) in cases {
        let d = with(desc, s1002_uic60("shen-hedrick-elkins", Some(h)));
        let (asm, m) = model(&d);
        let c = curving_nonlinear::steady_curving(&m, &asm, &curve, &Options::default()).unwrap();
        let axle_load = mass * G / asm.wheelsets.len() as f64;
        let table = m.table().unwrap();
        let mut moment = 0.0;
        for w in &c.wheelsets {
            assert!((w.left.q + w.right.q - axle_load).abs() < 1e-6 * axle_load, "ΣQ = {} vs W = {axle_load}", w.left.q + w.right.q);
            let row = table.eval(w.y).row;
            moment += row.axle_y_left.abs() * w.left.q - row.axle_y_right.abs() * w.right.q;
        }
        let a = curve.cant_deficiency();
        let expected = -(h * (mass - m_wheelsets) + m.reference_radius(0) * m_wheelsets) * a;
        eprintln!("{}: Σ roll moment {moment:.1} N·m, expected {expected:.1}; {}", d.name, describe(&c));
        assert!((moment / expected - 1.0).abs() < 1e-3, "{}: {moment} vs {expected}", d.name);
        // The outer (right, κ > 0) wheels carry more under cant deficiency.
        let outer_more = c.wheelsets.iter().all(|w| w.right.q > w.left.q);
        assert_eq!(outer_more, a > 0.0, "a = {a}");
    }
}

/// Newton from the linear start converges on gentle curves: the coach on
/// S1002/UIC60 at R = 3000 m, the coned two-axle vehicle and the wagon at
/// R = 1200 m. The time integration alone (the other paths switched off)
/// reaches the same equilibrium.
#[test]
fn newton_converges_from_the_linear_start_on_gentle_curves() {
    let cases = [
        (with(vehicle::load("manchester-coach").unwrap(), s1002_uic60("shen-hedrick-elkins", Some(1.5))), 3000.0, 0.05),
        (with(vehicle::load("wickens-two-axle").unwrap(), coned("polach", Some(1.5))), 1200.0, 0.0),
        (with(wagon(), coned("shen-hedrick-elkins", None)), 1200.0, 0.0),
    ];
    for (d, radius, cant) in cases {
        let curve = Curve { curvature: 1.0 / radius, cant, speed: 30.0, mu: 0.3 };
        let (c, t) = solve(&d, &curve, &Options::default());
        let c = c.unwrap();
        let (i, ti) = solve(&d, &curve, &integration_only());
        let i = i.unwrap();
        eprintln!("{} R {radius}: {} ({t:.3} s)\n   integration: {} ({ti:.3} s)", d.name, describe(&c), describe(&i));
        assert_eq!(c.method, Method::Newton);
        assert_eq!(i.method, Method::Integration);
        assert!(c.residual <= 1e-3 && i.residual <= 1e-3);
        assert_same_equilibrium(&c, &i);
    }
}

/// Both answers describe one equilibrium: y within 10 nm, ψ within 10 nrad,
/// Y within 1 N.
fn assert_same_equilibrium(a: &SteadyCurving, b: &SteadyCurving) {
    for (k, (x, y)) in a.wheelsets.iter().zip(&b.wheelsets).enumerate() {
        assert!((x.y - y.y).abs() < 1e-8 && (x.psi - y.psi).abs() < 1e-8, "wheelset {}: {x:?} vs {y:?}", k + 1);
        assert!((x.left.y - y.left.y).abs() < 1.0 && (x.right.y - y.right.y).abs() < 1.0, "wheelset {}", k + 1);
    }
}

/// On S1002/UIC60 the coach's linear answer at R = 1200 m puts the leading
/// wheelset past the contact jump to the flange (−7.2 mm after the first
/// step), where the lateral force falls again: Newton from there slides
/// towards the end of the table and fails, the continuation from straight
/// track converges, and the time integration alone agrees with it.
#[test]
fn continuation_takes_over_where_newton_climbs_the_flange() {
    let d = with(vehicle::load("manchester-coach").unwrap(), s1002_uic60("shen-hedrick-elkins", Some(1.5)));
    let curve = Curve { curvature: 1.0 / 1200.0, cant: 0.1, speed: 30.0, mu: 0.3 };
    let newton_only = Options { continuation: false, max_settle_time: 0.0, ..Options::default() };
    let err = solve(&d, &curve, &newton_only).0.unwrap_err();
    eprintln!("Newton alone: {err}");
    assert!(matches!(err, CurvingError::NotConverged { .. }), "{err}");
    let c = solve(&d, &curve, &Options::default()).0.unwrap();
    let i = solve(&d, &curve, &integration_only()).0.unwrap();
    eprintln!("default: {}\nintegration: {}", describe(&c), describe(&i));
    assert_eq!(c.method, Method::Continuation);
    assert!(c.continuation_steps >= 1);
    assert_same_equilibrium(&c, &i);
}

/// A tight flanging curve, R = 300 m at 20 m/s without cant: the coach on
/// the coned geometry runs its leading wheelset beyond the 7 mm flange
/// clearance (flange spring) and on S1002/UIC60 into the flange root. The
/// time-integration fallback (forced: the other paths switched off)
/// converges there and agrees with the default path; on the coned geometry
/// the leading outer wheel is in flange contact.
#[test]
fn fallback_converges_on_a_tight_flanging_curve() {
    let curve = Curve { curvature: 1.0 / 300.0, cant: 0.0, speed: 20.0, mu: 0.3 };
    for contact in [coned("shen-hedrick-elkins", Some(1.5)), s1002_uic60("shen-hedrick-elkins", Some(1.5))] {
        let profiles = contact.wheel.is_some();
        let d = with(vehicle::load("manchester-coach").unwrap(), contact);
        let (i, ti) = solve(&d, &curve, &integration_only());
        let i = i.unwrap();
        let (c, t) = solve(&d, &curve, &Options::default());
        let c = c.unwrap();
        eprintln!("profiles {profiles}: integration {} ({ti:.3} s)\n   default {} ({t:.3} s)", describe(&i), describe(&c));
        assert_eq!(i.method, Method::Integration);
        assert!(i.settle_time > 0.0 && i.residual <= 1e-3);
        assert_same_equilibrium(&c, &i);
        let lead = &i.wheelsets[0];
        assert!(lead.y < -6e-3, "the leading wheelset runs out to the flange: {}", lead.y);
        if !profiles {
            assert!(lead.right.flange && !lead.left.flange);
            // Nadal's margin with the flange spring's 70° (contact.flange_angle).
            let limit = (70f64.to_radians().tan() - 0.3) / (1.0 + 0.3 * 70f64.to_radians().tan());
            assert!((lead.right.nadal_margin - (limit - lead.right.y / lead.right.q)).abs() < 1e-12);
        }
    }
}

/// Per wheelset the spread (max − min) of y over the last `window` s of a
/// `seconds` long run of `Simulation` on the constant curve, m.
fn simulated_spread(desc: &Description, curve: &Curve, seconds: f64, window: f64) -> Vec<f64> {
    let mut sim = Simulation::new(desc.clone()).unwrap();
    for (name, v) in [("track.curvature", curve.curvature), ("track.cant", curve.cant), ("V", curve.speed), ("mu", curve.mu)] {
        let vr = sim.vr(name).unwrap();
        sim.set_real(vr, v).unwrap();
    }
    sim.initialize().unwrap();
    let vrs: Vec<_> = (1..=desc.wheelset.len()).map(|k| sim.vr(&format!("wheelset[{k}].y")).unwrap()).collect();
    let h = 0.01;
    let steps = (seconds / h).round() as usize;
    let mut range = vec![(f64::INFINITY, f64::NEG_INFINITY); vrs.len()];
    for i in 0..steps {
        assert_eq!(sim.do_step(i as f64 * h, h).unwrap(), StepOutcome::Completed);
        if (i + 1) as f64 * h >= seconds - window {
            for (r, vr) in range.iter_mut().zip(&vrs) {
                let y = sim.get_real(*vr).unwrap();
                *r = (r.0.min(y), r.1.max(y));
            }
        }
    }
    range.iter().map(|(lo, hi)| hi - lo).collect()
}

/// Source: a 30 s run of `Simulation`. The stability margin says whether
/// the vehicle settles at the equilibrium: the test wagon on S1002/UIC60 at
/// 25 m/s settles at R = 600 m (margin < 0; its leading wheelset moves less
/// than 1 µm over the last 5 s) but not at R = 3000 m, where the margin is
/// positive and the wheelsets keep oscillating about the equilibrium
/// (more than 10 µm over the last 5 s).
#[test]
fn a_positive_margin_means_the_simulation_does_not_settle() {
    let d = with(wagon(), s1002_uic60("shen-hedrick-elkins", Some(1.5)));
    for (radius, stable) in [(600.0, true), (3000.0, false)] {
        let curve = Curve { curvature: 1.0 / radius, cant: 0.0, speed: 25.0, mu: 0.3 };
        let c = solve(&d, &curve, &Options::default()).0.unwrap();
        let spread = simulated_spread(&d, &curve, 30.0, 5.0);
        eprintln!("R = {radius}: {}; simulated spread of y over the last 5 s {spread:?} m", describe(&c));
        assert_eq!(c.stability_margin < 0.0, stable, "R = {radius}: margin {}", c.stability_margin);
        let largest = spread.iter().copied().fold(0.0, f64::max);
        if stable {
            assert!(largest < 1e-6, "R = {radius}: {spread:?}");
        } else {
            assert!(largest > 1e-5, "R = {radius}: {spread:?}");
        }
    }
}

/// The Newton residual checked without the solver's own residual function:
/// started at the reported state `[q, 0, u, s]`, a hand-written classical
/// Runge–Kutta integration of `NonlinearModel::rhs` (fixed step 0.1 ms,
/// well inside its stability limit for the creep modes of ≈ −1600 1/s)
/// must stay there for 0.1 s: every coordinate, internal coordinate and
/// spin deviation within 10 nm (nrad, nrad/s) and every rate below 1 µm/s.
/// An unbalanced force of 1 N on a 1.8 t wheelset would move it ≈ 3 µm in
/// that time; the solver's tolerance of 1 mN moves it ≈ 3 nm at most.
#[test]
fn the_equilibrium_stays_put_under_an_independent_integration() {
    let cases = [
        (
            with(vehicle::load("manchester-coach").unwrap(), s1002_uic60("polach", Some(1.5))),
            Curve { curvature: 1.0 / 1200.0, cant: 0.1, speed: 30.0, mu: 0.3 },
        ),
        (
            with(vehicle::load("manchester-coach").unwrap(), coned("shen-hedrick-elkins", Some(1.5))),
            Curve { curvature: 1.0 / 300.0, cant: 0.0, speed: 20.0, mu: 0.3 },
        ),
        (with(wagon(), coned("shen-hedrick-elkins", Some(1.5))), Curve { curvature: 1.0 / 1000.0, cant: 0.05, speed: 30.0, mu: 0.3 }),
        (with(wagon(), s1002_uic60("shen-hedrick-elkins", Some(1.5))), Curve { curvature: 1.0 / 600.0, cant: 0.0, speed: 25.0, mu: 0.3 }),
    ];
    for (d, curve) in cases {
        let (asm, m) = model(&d);
        let c = curving_nonlinear::steady_curving(&m, &asm, &curve, &Options::default()).unwrap();
        let n = LinearModel::new(&asm).n;
        let ws = vec![WheelsetInput { kappa: curve.curvature, cant: curve.cant, ..WheelsetInput::default() }; asm.wheelsets.len()];
        let inputs = Inputs { speed: curve.speed, mu: curve.mu, wheelsets: &ws, actuators: &[] };
        let f = |x: &[f64]| {
            let mut dx = vec![0.0; x.len()];
            m.rhs(x, &inputs, &mut dx);
            dx
        };
        let x0 = c.state.clone();
        assert!(x0[n..2 * n].iter().all(|v| *v == 0.0), "the reported state has zero rates");
        let mut x = x0.clone();
        let h = 1e-4;
        for _ in 0..1000 {
            let k1 = f(&x);
            let xa: Vec<f64> = x.iter().zip(&k1).map(|(a, k)| a + 0.5 * h * k).collect();
            let k2 = f(&xa);
            let xb: Vec<f64> = x.iter().zip(&k2).map(|(a, k)| a + 0.5 * h * k).collect();
            let k3 = f(&xb);
            let xc: Vec<f64> = x.iter().zip(&k3).map(|(a, k)| a + h * k).collect();
            let k4 = f(&xc);
            for i in 0..x.len() {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        let moved = (0..x.len()).filter(|i| !(n..2 * n).contains(i)).map(|i| (x[i] - x0[i]).abs()).fold(0.0, f64::max);
        let rate = x[n..2 * n].iter().map(|v| v.abs()).fold(0.0, f64::max);
        eprintln!("{} R {:.0}: {}; after 0.1 s moved {moved:.2e}, rates {rate:.2e}", d.name, 1.0 / curve.curvature, describe(&c));
        assert!(moved < 1e-8 && rate < 1e-6, "{}: moved {moved:e}, rate {rate:e}", d.name);
    }
}

/// Source: the linear model's eigenvalues (`dynamics::eigen`). On straight
/// track with linear creep and the coned geometry the nonlinear model is the
/// linear one for small motions (plus f33 and the spin freedom), so the
/// least-damped eigenvalue at the equilibrium matches: below and above the
/// two-axle vehicle's critical speed (84.9 m/s) and for the wagon.
#[test]
fn stability_margin_matches_the_linear_eigenvalues() {
    let wide = |law: &str| ContactSpec { flange_clearance: 0.05, ..ContactSpec::coned(law) };
    for (desc, speeds) in [(vehicle::load("wickens-two-axle").unwrap(), [60.0, 90.0]), (wagon(), [20.0, 40.0])] {
        let lin = LinearModel::new(&Assembly::new(&desc).unwrap());
        let d = with(desc, wide("linear"));
        for v in speeds {
            let c = solve(&d, &Curve { curvature: 0.0, cant: 0.0, speed: v, mu: 0.3 }, &Options::default()).0.unwrap();
            let l = eigen::least_damped(&lin, v);
            let f = l.im.abs() / (2.0 * std::f64::consts::PI);
            eprintln!(
                "{} at {v} m/s: margin {:.4} 1/s at {:.3} Hz; linear {:.4} at {f:.3} Hz",
                d.name, c.stability_margin, c.stability_frequency, l.re
            );
            assert!((c.stability_margin - l.re).abs() < 1e-2 * l.re.abs().max(0.1), "{} at {v}", d.name);
            assert!((c.stability_frequency - f).abs() < 1e-2 * f.max(0.1));
        }
    }
}

/// Refusals: a wheel that lifts (load_height 1.5 m, 6 m/s² of cant
/// deficiency: beyond ≈ 4.5 m/s², where (h·m_c + r·m_w)·a exceeds W·l),
/// no convergence within the allowed effort, and bad inputs, each naming
/// what is wrong.
#[test]
fn refuses_what_it_cannot_answer() {
    let d = with(vehicle::load("manchester-coach").unwrap(), coned("shen-hedrick-elkins", Some(1.5)));
    let lift = Curve { curvature: 1.0 / 150.0, cant: 0.0, speed: 30.0, mu: 0.3 };
    let e = solve(&d, &lift, &Options::default()).0.unwrap_err();
    assert!(matches!(e, CurvingError::Invalid { reason: Validity::WheelLift { .. }, .. }), "{e}");
    let gentle = Curve { curvature: 1.0 / 1200.0, cant: 0.0, speed: 30.0, mu: 0.3 };
    let no_effort = Options { newton: false, continuation: false, max_settle_time: 0.1, ..Options::default() };
    let e = solve(&d, &gentle, &no_effort).0.unwrap_err();
    assert!(matches!(e, CurvingError::NotConverged { .. }) && e.to_string().contains("tolerance 1e-3"), "{e}");
    for (curve, name) in
        [(Curve { speed: 0.0, ..gentle }, "speed"), (Curve { cant: 0.5, ..gentle }, "cant"), (Curve { mu: f64::NAN, ..gentle }, "mu")]
    {
        let e = solve(&d, &curve, &Options::default()).0.unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
}

// ---------------------------------------------------------------- CLI

fn profile_args() -> Vec<String> {
    vec![
        "--wheel".into(),
        data_common::profile("MBench_S1002_v3.prw").to_string_lossy().into_owned(),
        "--rail".into(),
        data_common::profile("MBench_UIC60_v3.prr").to_string_lossy().into_owned(),
    ]
}

fn curving_cli(dir: &Path, args: &[&str]) -> std::process::Output {
    let mut all = vec!["curving"];
    all.extend_from_slice(args);
    railfmu_in(dir, &all)
}

fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("{e}: {text}"))
}

/// The old bug: every nonlinear option was accepted and the linear table
/// printed. Now the profiles, the creep law and load_height reach the
/// model: the answer is the library's (same curve, same vehicle), differs
/// from the linear one, and each option changes it.
#[test]
fn cli_profile_options_change_the_output() {
    let dir = std::env::temp_dir();
    let curve = ["manchester-coach", "--radius", "1200", "--cant", "0.1", "--speed", "30"];
    let linear = ok(&curving_cli(&dir, &curve), "linear curving");
    let p = profile_args();
    let mut nl: Vec<&str> = curve.to_vec();
    nl.extend(p.iter().map(String::as_str));
    nl.extend(["--creep-law", "polach", "--load-height", "1.5"]);
    let text = ok(&curving_cli(&dir, &nl), "nonlinear curving");
    assert_ne!(text, linear);
    assert!(text.contains("(nonlinear)") && text.contains("Y/Q") && text.contains("Nadal"), "{text}");
    let mut nl_json = nl.clone();
    nl_json.push("--json");
    let polach = json(&ok(&curving_cli(&dir, &nl_json), "nonlinear --json"));
    let d = with(vehicle::load("manchester-coach").unwrap(), s1002_uic60("polach", Some(1.5)));
    let lib = solve(&d, &Curve { curvature: 1.0 / 1200.0, cant: 0.1, speed: 30.0, mu: 0.3 }, &Options::default()).0.unwrap();
    let y1 = polach["wheelsets"][0]["y"].as_f64().unwrap();
    assert!((y1 - lib.wheelsets[0].y).abs() < 1e-9, "{y1} vs {}", lib.wheelsets[0].y);
    let mut lin_json = curve.to_vec();
    lin_json.push("--json");
    let lin = json(&ok(&curving_cli(&dir, &lin_json), "linear --json"));
    let y1_lin = lin["wheelsets"][0]["y"].as_f64().unwrap();
    eprintln!("y1: linear {y1_lin}, nonlinear (Polach) {y1}");
    assert!((y1 - y1_lin).abs() > 0.1 * y1_lin.abs());
    // The creep law and load_height are honoured.
    let she: Vec<&str> = nl_json.iter().map(|a| if *a == "polach" { "shen-hedrick-elkins" } else { a }).collect();
    let she = json(&ok(&curving_cli(&dir, &she), "SHE --json"));
    assert_ne!(she["wheelsets"][0]["y"], polach["wheelsets"][0]["y"]);
    let no_height: Vec<&str> = nl_json.iter().copied().filter(|a| *a != "--load-height" && *a != "1.5").collect();
    let equal = json(&ok(&curving_cli(&dir, &no_height), "no --load-height"));
    let w = &equal["wheelsets"][0];
    assert_eq!(w["left"]["Q"], w["right"]["Q"], "without load_height each wheel carries W/2");
    let w = &polach["wheelsets"][0];
    assert!(w["left"]["Q"].as_f64().unwrap() > w["right"]["Q"].as_f64().unwrap(), "cant excess loads the inner (left) wheel");
}

/// `--json` of the nonlinear model: the documented keys, SI values, one
/// entry per wheelset with both wheels, a Boolean flange flag, and the
/// solution's method and residual.
#[test]
fn cli_json_shape() {
    let dir = std::env::temp_dir();
    let out = ok(
        &curving_cli(
            &dir,
            &["wickens-two-axle", "--nonlinear", "--radius", "-800", "--cant", "-0.03", "--speed", "25", "--mu", "0.35", "--json"],
        ),
        "--nonlinear --json",
    );
    let v = json(&out);
    assert_eq!(v["vehicle"], "wickens-two-axle");
    assert_eq!(v["model"], "nonlinear");
    for (key, expected) in [("radius", -800.0), ("cant", -0.03), ("speed", 25.0), ("mu", 0.35), ("curvature", -1.0 / 800.0)] {
        assert_eq!(v[key].as_f64(), Some(expected), "{key}");
    }
    assert!((v["cant_deficiency"].as_f64().unwrap() - (-625.0 / 800.0 + G * 0.03)).abs() < 1e-12);
    assert!(["newton", "continuation", "integration"].contains(&v["method"].as_str().unwrap()));
    assert!(v["residual"].as_f64().unwrap() <= 1e-3);
    assert!(v["stability_margin"].as_f64().unwrap().is_finite());
    let ws = v["wheelsets"].as_array().unwrap();
    assert_eq!(ws.len(), 2);
    for w in ws {
        for key in ["y", "psi", "sumY", "prudhomme_margin"] {
            assert!(w[key].as_f64().unwrap().is_finite(), "{key}");
        }
        for side in ["left", "right"] {
            for key in ["Q", "Y", "YQ", "nadal_margin", "Tgamma"] {
                assert!(w[side][key].as_f64().unwrap().is_finite(), "{side}.{key}");
            }
            assert!(w[side]["flange"].is_boolean());
            let (y, q) = (w[side]["Y"].as_f64().unwrap(), w[side]["Q"].as_f64().unwrap());
            assert!((w[side]["YQ"].as_f64().unwrap() - y / q).abs() < 1e-12);
        }
    }
    // A right-hand curve: the leading wheelset runs out to the left (+y),
    // further than the trailing one, and flanges on its outer (left) wheel.
    let (y1, y2) = (ws[0]["y"].as_f64().unwrap(), ws[1]["y"].as_f64().unwrap());
    assert!(y1 > 5e-3 && y1 > y2, "y1 {y1}, y2 {y2}");
    assert_eq!(ws[0]["left"]["flange"], true);
    assert_eq!(ws[0]["right"]["flange"], false);
}

/// A sweep: N radii with a constant ratio (600, 1200, 2400 m: the middle
/// one the geometric mean), each the equilibrium a single run gives, in
/// JSON an array; the plot is written (PNG and SVG, with the axis labels).
#[test]
fn cli_sweep_and_plot() {
    let dir = std::env::temp_dir().join(format!("railfmu-curving-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = profile_args();
    let mut args: Vec<&str> = vec!["manchester-coach", "--cant", "0.05", "--speed", "30", "--load-height", "1.5"];
    args.extend(p.iter().map(String::as_str));
    let mut sweep = args.clone();
    sweep.extend(["--radius", "600:2400:3", "--json", "--plot", "sweep.png"]);
    let arr = json(&ok(&curving_cli(&dir, &sweep), "sweep"));
    let arr = arr.as_array().unwrap();
    let radii: Vec<f64> = arr.iter().map(|r| r["radius"].as_f64().unwrap()).collect();
    assert_eq!(radii.len(), 3);
    assert!((radii[0] - 600.0).abs() < 1e-9 && (radii[1] - 1200.0).abs() < 1e-9 && (radii[2] - 2400.0).abs() < 1e-9, "{radii:?}");
    let mut single = args.clone();
    single.extend(["--radius", "1200", "--json"]);
    let one = json(&ok(&curving_cli(&dir, &single), "single radius"));
    for (a, b) in arr[1]["wheelsets"].as_array().unwrap().iter().zip(one["wheelsets"].as_array().unwrap()) {
        assert!((a["y"].as_f64().unwrap() - b["y"].as_f64().unwrap()).abs() < 1e-8, "{a} vs {b}");
    }
    // Tighter curves: the leading wheelset further out and its Y/Q higher.
    let yq = |r: &serde_json::Value| r["wheelsets"][0]["right"]["YQ"].as_f64().unwrap();
    assert!(yq(&arr[0]) > yq(&arr[1]) && yq(&arr[1]) > yq(&arr[2]), "{:?}", arr.iter().map(yq).collect::<Vec<_>>());
    let png = std::fs::read(dir.join("sweep.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG") && png.len() > 10_000, "{} bytes", png.len());
    let mut svg = args.clone();
    svg.extend(["--radius", "600:2400:3", "--plot", "sweep.svg"]);
    let text = ok(&curving_cli(&dir, &svg), "sweep text");
    assert!(text.contains("geometric spacing") && text.lines().count() >= 5, "{text}");
    let svg = std::fs::read_to_string(dir.join("sweep.svg")).unwrap();
    for label in ["curve radius R (m)", "Y/Q (1)", "Tγ (N)", "wheelset 1"] {
        assert!(svg.contains(label), "{label} missing from the plot");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Every option is honoured or refused with a message that names it.
#[test]
fn cli_refusals() {
    let dir = std::env::temp_dir();
    let p = profile_args();
    let wheel = p.iter().map(String::as_str);
    let refused: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--nonlinear", "--radius", "1200", "--plot", "x.png"], "--plot"),
        (vec!["--nonlinear", "--radius", "3000:300:4"], "LO must be below HI"),
        (vec!["--nonlinear", "--radius", "300:3000:1"], "N = 1"),
        (vec!["--nonlinear", "--radius", "-300:3000:4"], "same sign"),
        (vec!["--nonlinear", "--radius", "300:abc:4"], "not a number"),
        (vec!["--nonlinear", "--radius", "0.5"], "|R| > 1"),
        (vec!["--radius", "300:3000:4"], "needs the nonlinear model"),
        (vec!["--radius", "1200", "--mu", "0.2"], "--mu"),
        (vec!["--nonlinear", "--radius", "1200", "--mu", "-1"], "--mu -1"),
        (vec!["--linear", "--nonlinear", "--radius", "1200"], "--linear"),
        (vec!["--linear", "--radius", "1200"].into_iter().chain(wheel).collect(), "--linear"),
        (vec!["--nonlinear", "--load-height", "1.5", "--radius", "150", "--speed", "30"], "wheel lift"),
    ];
    for (args, needle) in refused {
        let mut all = vec!["manchester-coach"];
        all.extend(args.iter());
        let out = curving_cli(&dir, &all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && out.stdout.is_empty(), "{all:?} was accepted");
        assert!(err.contains(needle), "{all:?}: '{needle}' not in {err}");
    }
}

/// Issue 12 point 5: every option of `railfmu curving` with the nonlinear
/// model changes the answer (the others are checked above: the profiles,
/// the creep law and load_height in `cli_profile_options_change_the_output`,
/// the sweep and --plot in `cli_sweep_and_plot`, --linear in
/// `cli_linear_output_is_kept`, refusals in `cli_refusals`). Each variant
/// of the base case (the coach, coned geometry, R = 600 m) moves some
/// wheelset's y by more than 1 µm or some wheel's Q or Y by more than 1 N,
/// and is the library's answer for the changed vehicle or curve.
#[test]
fn cli_every_option_changes_the_nonlinear_output() {
    let dir = std::env::temp_dir();
    let base = ["manchester-coach", "--nonlinear", "--radius", "600", "--cant", "0.05", "--speed", "30", "--json"];
    let run = |extra: &[&str], replace: Option<(&str, &str)>| {
        let mut args: Vec<&str> = base.to_vec();
        if let Some((flag, value)) = replace {
            let i = args.iter().position(|a| *a == flag).unwrap();
            args[i + 1] = value;
        }
        args.extend_from_slice(extra);
        json(&ok(&curving_cli(&dir, &args), &args.join(" ")))
    };
    let quantities = |v: &serde_json::Value| -> Vec<f64> {
        let mut out = Vec::new();
        for w in v["wheelsets"].as_array().unwrap() {
            out.push(w["y"].as_f64().unwrap());
            for side in ["left", "right"] {
                out.push(w[side]["Q"].as_f64().unwrap());
                out.push(w[side]["Y"].as_f64().unwrap());
            }
        }
        out
    };
    let differs = |a: &[f64], b: &[f64]| a.iter().zip(b).enumerate().any(|(i, (x, y))| (x - y).abs() > if i % 5 == 0 { 1e-6 } else { 1.0 });
    let reference = run(&[], None);
    let q0 = quantities(&reference);
    let coach = with(vehicle::load("manchester-coach").unwrap(), ContactSpec::coned("shen-hedrick-elkins"));
    let base_curve = Curve { curvature: 1.0 / 600.0, cant: 0.05, speed: 30.0, mu: 0.3 };
    let mut reversed = coach.clone();
    reversed.direction = vehicle::Direction::Reverse;
    let stiffer = Description::from_toml(
        &vehicle::builtin::get("manchester-coach").unwrap().replace("kx_p    = { value = 31391e3", "kx_p    = { value = 15e6"),
        "stiffer.toml",
    )
    .map(|d| with(d, ContactSpec::coned("shen-hedrick-elkins")))
    .unwrap();
    let variants: Vec<(&str, serde_json::Value, Description, Curve)> = vec![
        ("--cant", run(&[], Some(("--cant", "0.1"))), coach.clone(), Curve { cant: 0.1, ..base_curve }),
        ("--speed", run(&[], Some(("--speed", "20"))), coach.clone(), Curve { speed: 20.0, ..base_curve }),
        ("--radius", run(&[], Some(("--radius", "-600"))), coach.clone(), Curve { curvature: -1.0 / 600.0, ..base_curve }),
        ("--mu", run(&["--mu", "0.15"], None), coach.clone(), Curve { mu: 0.15, ..base_curve }),
        ("--reverse", run(&["--reverse"], None), reversed, base_curve),
        ("--set", run(&["--set", "kx_p=15e6"], None), stiffer, base_curve),
    ];
    for (option, out, desc, curve) in variants {
        let q = quantities(&out);
        assert!(differs(&q, &q0), "{option} did not change the output: {q:?}");
        let lib = solve(&desc, &curve, &Options::default()).0.unwrap();
        let y1 = out["wheelsets"][0]["y"].as_f64().unwrap();
        eprintln!("{option}: y1 {:.4} mm (base {:.4} mm), library {:.4} mm", y1 * 1e3, q0[0] * 1e3, lib.wheelsets[0].y * 1e3);
        assert!((y1 - lib.wheelsets[0].y).abs() < 1e-9, "{option}: {y1} vs {}", lib.wheelsets[0].y);
    }
    // --nonlinear itself: without it the linear model answers.
    let linear = json(&ok(&curving_cli(&dir, &base.iter().copied().filter(|a| *a != "--nonlinear").collect::<Vec<_>>()), "linear"));
    assert!(linear.get("model").is_none() && reference["model"] == "nonlinear");
    assert!((linear["wheelsets"][0]["y"].as_f64().unwrap() - q0[0]).abs() > 1e-6);
}

/// The linear model keeps its output (other tools read it), and `--linear`
/// gives it for a vehicle file that selects the nonlinear model.
#[test]
fn cli_linear_output_is_kept() {
    let dir = std::env::temp_dir();
    let v = json(&ok(&curving_cli(&dir, &["wickens-two-axle", "--radius", "1200", "--cant", "0.06", "--speed", "40", "--json"]), "linear"));
    for key in ["perfect_steering", "coordinates", "elements", "cant_deficiency"] {
        assert!(!v[key].is_null(), "{key}");
    }
    assert!(v["wheelsets"][0]["left"]["Fx"].is_number() && v.get("method").is_none());
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/vehicles/two-axle-nonlinear.toml");
    let file = file.to_str().unwrap();
    let args = [file, "--radius", "1200", "--cant", "0.06", "--speed", "40", "--json"];
    let nl = json(&ok(&curving_cli(&dir, &args), "nonlinear file"));
    assert_eq!(nl["model"], "nonlinear");
    let mut linear = args.to_vec();
    linear.push("--linear");
    let lin = json(&ok(&curving_cli(&dir, &linear), "--linear"));
    let desc = vehicle::load(file).unwrap();
    let asm = Assembly::new(&desc).unwrap();
    let expected = railfmu::dynamics::curving::steady_curving(&asm, &LinearModel::new(&asm), 1.0 / 1200.0, 0.06, 40.0).unwrap();
    for (w, e) in lin["wheelsets"].as_array().unwrap().iter().zip(&expected.wheelsets) {
        assert_eq!(w["y"].as_f64(), Some(e.y));
        assert_eq!(w["psi"].as_f64(), Some(e.psi));
    }
}
