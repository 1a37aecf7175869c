//! The nonlinear critical speed of the three-axle vehicle of Wickens
//! (2003) §7.5 with h1 = 3 m (THEORY §6–7), run by the nonlinear model of
//! `examples/vehicles/three-axle-nonlinear.toml`: coned wheels, a flange
//! spring beyond 7 mm and Shen–Hedrick–Elkins creep saturation at μ = 0.3.
//! The linear bifurcation speed V_B comes from the eigenvalues of the same
//! vehicle's linear model; the limit cycle is followed down in speed by
//! `dynamics::hunting::continuation`.

use railfmu::dynamics::LinearModel;
use railfmu::dynamics::hunting::{self, Branch, Options, Outcome};
use railfmu::dynamics::integrate::{Dopri5, Tolerance};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, WheelsetInput};
use railfmu::dynamics::stability::{self, BifurcationKind};
use railfmu::vehicle::{self, Assembly, ContactSpec, Description};
use std::path::Path;

const FILE: &str = "examples/vehicles/three-axle-nonlinear.toml";

fn vehicle(law: Option<&str>) -> (Description, Assembly) {
    let mut d = vehicle::load(FILE).unwrap();
    d.set("h1", 3.0).unwrap();
    if let Some(law) = law {
        d.contact.as_mut().unwrap().creep_law = law.to_string();
    }
    let asm = Assembly::new(&d).unwrap();
    (d, asm)
}

fn contact(d: &Description) -> &ContactSpec {
    d.contact.as_ref().unwrap()
}

/// The first loss of stability by an oscillation: (V_B m/s, frequency Hz).
fn linear_bifurcation(asm: &Assembly) -> (f64, f64) {
    let b = stability::critical_speeds(&LinearModel::new(asm), 300.0)
        .into_iter()
        .find(|b| b.destabilising && matches!(b.kind, BifurcationKind::Oscillatory))
        .expect("the steering mode loses stability below 300 m/s");
    (b.speed, b.mode.frequency_hz())
}

fn branch(d: &Description, asm: &Assembly, v_low: f64, v_high: f64) -> (NonlinearModel, Branch) {
    let m = NonlinearModel::new(asm, contact(d), Path::new("examples/vehicles")).unwrap();
    let mut o = Options::new(v_low, v_high, asm.wheelsets[0].iy);
    o.mu = contact(d).mu;
    let b = hunting::continuation(&m, &o, &mut |_| {}).unwrap();
    (m, b)
}

/// Above V_B the steering oscillation grows into a limit cycle that is
/// bounded by the flange; followed down in speed the cycle survives well
/// below V_B (a subcritical Hopf bifurcation, Wickens §4.7, Fig 7.12) until
/// it collapses at the nonlinear critical speed. Measured: V_B = 166.6 m/s
/// (7.53 Hz), cycle 7.49 mm at 6.32 Hz at 180 m/s, period doubling below
/// about 156 m/s, nonlinear critical speed 133.4 m/s, 33.3 m/s (20 %) below
/// V_B.
///
/// Bound on the amplitude: the flange spring (k_f = 100 MN/m beyond the
/// clearance c = 7 mm) pushed in by more than W/k_f would press the wheel
/// with a lateral force above the whole axle load W, i.e. Y/Q > 2 on the
/// flanging wheel, beyond Nadal's limit (1.34 at 70° and μ = 0.3, §1.6): a
/// cycle that does not derail stays within c + W/k_f.
#[test]
fn three_axle_limit_cycle_is_subcritical_and_flange_bounded() {
    let (d, asm) = vehicle(None);
    let (vb, fb) = linear_bifurcation(&asm);
    eprintln!("linear V_B = {vb:.2} m/s, {fb:.3} Hz");
    // THEORY §7: V_B = 166.7 m/s for h1 = 3 m with this model (book 168.4).
    assert!((vb - 166.7).abs() < 0.5, "V_B {vb}");
    let (_, b) = branch(&d, &asm, 100.0, 180.0);
    for c in b.points.iter().chain(&b.refinement) {
        eprintln!("{:7.2} m/s: {:.3} mm, {:.3} Hz, {:?} after {:.1} s", c.speed, c.amplitude * 1e3, c.frequency_hz, c.outcome, c.time);
    }
    let top = &b.points[0];
    assert!(top.speed > vb && top.outcome == Outcome::Settled, "a settled limit cycle above V_B: {top:?}");
    let c = contact(&d);
    let axle_load = asm.wheelsets[0].axle_load;
    let bound = c.flange_clearance + axle_load / c.flange_stiffness;
    assert!(top.amplitude > c.flange_clearance, "above V_B the cycle reaches the flange: {} m", top.amplitude);
    for p in b.points.iter().filter(|p| p.survives()) {
        assert!(p.amplitude < bound, "{} m/s: amplitude {} m beyond clearance + W/k_f = {bound} m", p.speed, p.amplitude);
    }
    // Saturation softens the creep forces, so the cycle is slower than the
    // linear steering mode (the linear-creep cycle is checked below).
    assert!(top.frequency_hz < fb, "saturated cycle {} Hz vs linear {fb} Hz", top.frequency_hz);
    let vnc = b.nonlinear_critical_speed.expect("the cycle collapses above 100 m/s");
    let (hi, lo) = b.bracket.unwrap();
    eprintln!("nonlinear critical speed {vnc:.2} m/s (bracket {lo:.2}–{hi:.2}), {:.2} m/s below V_B", vb - vnc);
    assert!(hi - lo <= 0.25 + 1e-9 && lo < vnc && vnc < hi);
    assert!(vnc < vb - 5.0, "subcritical: the cycle survives below V_B ({vnc} vs {vb})");
    // The bracket's ends: a run on the branch survives at hi, and the last
    // run, started from the state at hi, decays at lo.
    let runs: Vec<_> = b.points.iter().chain(&b.refinement).collect();
    assert!(runs.iter().any(|c| c.speed == hi && c.survives()));
    let last = runs.last().unwrap();
    assert!(last.speed == lo && last.outcome == Outcome::Decayed, "{last:?}");
}

/// With the linear creep law (no saturation) the same flange-bounded cycle
/// keeps the linear steering mode's frequency: the flange spring acts only
/// briefly each period. Linear frequency at V_B 7.53 Hz (eigenvalues).
#[test]
fn linear_creep_cycle_has_the_steering_frequency() {
    let (d, asm) = vehicle(Some("linear"));
    let (vb, fb) = linear_bifurcation(&asm);
    let m = NonlinearModel::new(&asm, contact(&d), Path::new("examples/vehicles")).unwrap();
    let o = Options::new(vb, vb + 4.0, asm.wheelsets[0].iy);
    let mut x = hunting::initial_state(&m, o.observed, o.amplitude0);
    let c = hunting::settle(&m, vb + 4.0, 0.3, o.observed, &mut x, o.amplitude0, &o.settle, o.tolerance).unwrap();
    eprintln!(
        "linear creep at {:.2} m/s: {:.3} mm at {:.3} Hz ({:?}); linear {fb:.3} Hz at V_B",
        c.speed,
        c.amplitude * 1e3,
        c.frequency_hz,
        c.outcome
    );
    assert_eq!(c.outcome, Outcome::Settled);
    assert!((c.frequency_hz - fb).abs() < 0.03 * fb, "{} Hz vs {fb} Hz", c.frequency_hz);
}

/// Half peak-to-peak of state `i` over the last `window` s of a `t_end` s
/// run at `v` from `x` — a plain fixed-step loop, independent of the
/// continuation's settling logic.
fn amplitude_after(m: &NonlinearModel, v: f64, x: &[f64], i: usize, t_end: f64, window: f64) -> f64 {
    let ws = vec![WheelsetInput::default(); 3];
    let inp = Inputs { speed: v, mu: 0.3, wheelsets: &ws, actuators: &[] };
    let mut rhs = |_t: f64, x: &[f64], dx: &mut [f64]| m.rhs(x, &inp, dx);
    let mut x = x.to_vec();
    let mut s = Dopri5::new(x.len());
    let h = 5e-4;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..(t_end / h).round() as usize {
        let t = k as f64 * h;
        s.integrate(&mut rhs, t, t + h, &mut x, Tolerance { rel: 1e-8, abs: 1e-11 }).unwrap();
        if t + h > t_end - window {
            lo = lo.min(x[i]);
            hi = hi.max(x[i]);
        }
    }
    0.5 * (hi - lo)
}

/// Independent check of the reported nonlinear critical speed: from the
/// last state on the branch, a 30 s run 0.5 m/s above the reported speed
/// still hunts at flange-scale amplitude, one 0.5 m/s below dies out.
/// Measured: 6.88 mm at V_nc + 0.5, 1e-15 m at V_nc − 0.5. Then slow ramps
/// down: collapse at 131.4, 132.6, 133.1 m/s for 1, 0.3, 0.1 m/s².
#[test]
fn runs_either_side_of_the_nonlinear_critical_speed() {
    let (d, asm) = vehicle(None);
    let (m, b) = branch(&d, &asm, 100.0, 180.0);
    let vnc = b.nonlinear_critical_speed.unwrap();
    let (hi, _) = b.bracket.unwrap();
    let on_branch = b.points.iter().chain(&b.refinement).filter(|c| c.survives()).min_by(|a, b| a.speed.total_cmp(&b.speed)).unwrap();
    assert_eq!(on_branch.speed, hi);
    let i = asm.wheelsets[0].iy;
    let above = amplitude_after(&m, vnc + 0.5, &on_branch.state, i, 30.0, 2.0);
    let below = amplitude_after(&m, vnc - 0.5, &on_branch.state, i, 30.0, 2.0);
    eprintln!(
        "from the branch at {hi:.2} m/s: {:.3} mm after 30 s at {:.2} m/s, {:.2e} mm at {:.2} m/s",
        above * 1e3,
        vnc + 0.5,
        below * 1e3,
        vnc - 0.5
    );
    assert!(above > 0.5 * on_branch.amplitude, "still hunting above: {above} m (branch {} m)", on_branch.amplitude);
    assert!(below < 0.01 * on_branch.amplitude, "decayed below: {below} m");

    // Slow ramps down from the branch 10 m/s above: the cycle outlives the
    // critical speed by the time its decay takes, so it collapses below
    // the bracket, and the closer to it the slower the ramp.
    let start = b
        .points
        .iter()
        .filter(|c| c.survives())
        .min_by(|a, b| (a.speed - vnc - 10.0).abs().total_cmp(&(b.speed - vnc - 10.0).abs()))
        .unwrap();
    let mut collapse = Vec::new();
    for rate in [1.0, 0.3, 0.1] {
        let mut x = start.state.clone();
        let r = hunting::ramp(&m, start.speed, vnc - 10.0, rate, 0.3, i, &mut x, 1e-3, Tolerance { rel: 1e-7, abs: 1e-10 }).unwrap();
        let v = r.collapse_speed.expect("the cycle collapses on the ramp");
        eprintln!("ramp from {:.2} m/s at {rate} m/s²: collapse at {v:.2} m/s", start.speed);
        collapse.push(v);
    }
    assert!(collapse[0] < collapse[1] && collapse[1] < collapse[2] && collapse[2] < hi, "{collapse:?} vs bracket top {hi}");
}

fn railfmu(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_railfmu")).args(args).output().unwrap()
}

/// The command's JSON keys, its plot, and the errors that name the bad
/// input: a vehicle without the nonlinear model, options out of range.
#[test]
fn hunting_command_json_plot_and_errors() {
    let png = std::env::temp_dir().join(format!("railfmu-hunting-{}.png", std::process::id()));
    let out = railfmu(&[
        "hunting",
        FILE,
        "--set",
        "h1=3",
        "--from",
        "172",
        "--to",
        "180",
        "--step",
        "4",
        "--json",
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((v["linear_critical_speed"].as_f64().unwrap() - 166.7).abs() < 0.5);
    // The cycle survives down to --from: no critical speed in the range.
    assert!(v["nonlinear_critical_speed"].is_null());
    let branch = v["branch"].as_array().unwrap();
    assert_eq!(branch.iter().map(|p| p["speed"].as_f64().unwrap()).collect::<Vec<_>>(), vec![180.0, 176.0, 172.0]);
    for p in branch {
        assert!(p["amplitude"].as_f64().unwrap() > 5e-3 && p["frequency_hz"].as_f64().unwrap() > 1.0);
        assert_eq!(p["converged"].as_bool(), Some(true));
    }
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    let _ = std::fs::remove_file(&png);

    let out = railfmu(&["hunting", "wickens-three-axle", "--from", "100", "--to", "180"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("[contact] model"), "{err}");
    let out = railfmu(&["hunting", FILE, "--from", "150", "--to", "120"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--to") && err.contains("--from"), "{err}");
    let out = railfmu(&["hunting", FILE, "--from", "100", "--to", "120", "--step", "0"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--step"), "{err}");
}

/// Options out of range are refused with the option's name.
#[test]
fn continuation_refuses_bad_options() {
    let (d, asm) = vehicle(None);
    let m = NonlinearModel::new(&asm, contact(&d), Path::new("examples/vehicles")).unwrap();
    let mut o = Options::new(150.0, 120.0, asm.wheelsets[0].iy);
    let e = hunting::continuation(&m, &o, &mut |_| {}).unwrap_err();
    assert!(e.to_string().contains("v_high"), "{e}");
    o = Options::new(120.0, 150.0, m.n_states());
    let e = hunting::continuation(&m, &o, &mut |_| {}).unwrap_err();
    assert!(e.to_string().contains("observed"), "{e}");
}
