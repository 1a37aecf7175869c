//! The hunting branch search (`dynamics::hunting::search`, `railfmu
//! hunting`): the three-axle vehicle of Wickens (2003) §7.5 with h1 = 3 m
//! (docs/EQUATIONS.md §6–7, `examples/vehicles/three-axle-nonlinear.toml`: coned
//! wheels, a flange spring beyond 7 mm, Shen–Hedrick–Elkins creep at
//! μ = 0.3), and a two-bogie car built for these tests
//! (`tests/vehicles/two-bogie-car.toml`) on which a kick of the leading
//! wheelset decays while the bogies hunt. Every critical speed is checked
//! against brute-force holds: an established cycle lives just above the
//! reported speed and dies just below it.

use railfmu::dynamics::LinearModel;
use railfmu::dynamics::hunting::{self, Diagram, Options, Outcome, PatternKind, RunSpec, Stop, Watch};
use railfmu::dynamics::integrate::{Dopri5, Tolerance};
use railfmu::dynamics::nonlinear::{Inputs, NonlinearModel, Validity, WheelsetInput, linearise};
use railfmu::dynamics::stability::{self, BifurcationKind};
use railfmu::vehicle::{self, Assembly, ContactSpec, Description};
use std::path::Path;

#[path = "data_common/mod.rs"]
mod data_common;

const THREE_AXLE: &str = "examples/vehicles/three-axle-nonlinear.toml";
const CAR: &str = "tests/vehicles/two-bogie-car.toml";

fn three_axle(law: Option<&str>) -> (Description, Assembly) {
    let mut d = vehicle::load(THREE_AXLE).unwrap();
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

fn model(d: &Description, asm: &Assembly) -> NonlinearModel {
    NonlinearModel::new(asm, contact(d), Path::new(".")).unwrap()
}

/// The linear model's first oscillatory loss of stability: (V_B m/s, Hz).
fn linear_bifurcation(asm: &Assembly) -> (f64, f64) {
    let b = stability::critical_speeds(&LinearModel::new(asm), 300.0)
        .into_iter()
        .find(|b| b.destabilising && matches!(b.kind, BifurcationKind::Oscillatory))
        .expect("the steering mode loses stability below 300 m/s");
    (b.speed, b.mode.frequency_hz())
}

fn search(asm: &Assembly, m: &NonlinearModel, opts: &Options) -> Diagram {
    hunting::search(asm, m, opts, &|_| {}).unwrap()
}

/// Half peak-to-peak of state `i` over the last `window` s of a `t_end` s
/// run at `v` from `x`: a plain fixed-step loop, independent of the
/// search's judging of runs.
fn amplitude_after(m: &NonlinearModel, v: f64, x: &[f64], i: usize, t_end: f64, window: f64) -> f64 {
    let ws = vec![WheelsetInput::default(); m.wheelset_count()];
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

/// The brute-force check of a critical speed: from the state on the
/// critical branch at its lowest living speed, `hold` seconds at
/// `vnc + margin` still hunt at more than half the branch's amplitude, and
/// at `vnc − margin` the motion dies to below 1 % of it.
fn holds_either_side(m: &NonlinearModel, d: &Diagram, margin: f64, hold: f64) -> (f64, f64) {
    let b = &d.branches[d.critical_branch.expect("a critical branch")];
    let vnc = d.nonlinear_critical_speed.unwrap();
    let on = b.lowest_alive().unwrap();
    let i = d.watch.index[on.observed];
    let above = amplitude_after(m, vnc + margin, &on.state, i, hold, 2.0);
    let below = amplitude_after(m, vnc - margin, &on.state, i, hold, 2.0);
    eprintln!(
        "from the branch at {:.2} m/s: {:.3} mm after {hold} s at {:.2} m/s, {:.2e} mm at {:.2} m/s",
        on.speed,
        above * 1e3,
        vnc + margin,
        below * 1e3,
        vnc - margin
    );
    assert!(above > 0.5 * on.amplitude, "still hunting above: {above} m (branch {} m)", on.amplitude);
    assert!(below < 0.01 * on.amplitude, "dies below: {below} m");
    (above, below)
}

/// Above V_B the steering oscillation grows into a limit cycle bounded by
/// the flange; followed down in speed the cycle survives well below V_B (a
/// subcritical Hopf bifurcation, Wickens §4.7, Fig 7.12) until it collapses
/// at the nonlinear critical speed. Measured: linear V_B 166.6 m/s (7.53 Hz),
/// cycle 7.49 mm at 6.32 Hz at 180 m/s, period doubling below about 156
/// m/s, nonlinear critical speed 133.4 m/s; every start reaches the one
/// branch (the vehicle has one hunting mode).
///
/// Bound on the amplitude: the flange spring (k_f = 100 MN/m beyond the
/// clearance c = 7 mm) pushed in by more than W/k_f would press the wheel
/// with a lateral force above the whole axle load W, Y/Q > 2, beyond
/// Nadal's limit: a cycle that does not derail stays within c + W/k_f.
#[test]
fn three_axle_limit_cycle_is_subcritical_and_flange_bounded() {
    let (d, asm) = three_axle(None);
    let (vb, fb) = linear_bifurcation(&asm);
    // docs/EQUATIONS.md §7: V_B = 166.7 m/s for h1 = 3 m with this model (book 168.4).
    assert!((vb - 166.7).abs() < 0.5, "V_B {vb}");
    let m = model(&d, &asm);
    let mut o = Options::new(120.0, 180.0, vec![0.0035, 0.007]);
    o.step = 4.0;
    let diagram = search(&asm, &m, &o);
    let followed: Vec<_> = diagram.living().collect();
    assert_eq!(followed.len(), 1, "one branch: {:?}", diagram.branches.iter().map(|b| (b.start, b.duplicate_of)).collect::<Vec<_>>());
    let b = followed[0].1;
    for p in b.runs() {
        eprintln!(
            "{:.3} {:?} {:.3} mm {:.2} Hz m{} t{:.1} rate {:.2e}",
            p.speed,
            p.outcome,
            p.amplitude * 1e3,
            p.frequency_hz,
            p.multiplicity,
            p.time,
            p.growth_rate
        );
    }
    let top = &b.points[0];
    assert!(top.speed > vb && top.outcome == Outcome::Settled, "a settled limit cycle above V_B: {top:?}");
    let c = contact(&d);
    let bound = c.flange_clearance + asm.wheelsets[0].axle_load / c.flange_stiffness;
    assert!(top.amplitude > c.flange_clearance, "above V_B the cycle reaches the flange: {} m", top.amplitude);
    for p in b.runs().into_iter().filter(|p| p.outcome.alive()) {
        assert!(p.amplitude < bound, "{} m/s: amplitude {} m beyond clearance + W/k_f = {bound} m", p.speed, p.amplitude);
    }
    // Saturation softens the creep forces: the cycle is slower than the
    // linear steering mode.
    assert!(top.frequency_hz < fb, "saturated cycle {} Hz vs linear {fb} Hz", top.frequency_hz);
    let vnc = diagram.nonlinear_critical_speed.expect("the cycle collapses above 120 m/s");
    let (alive, dead) = b.fold.unwrap();
    assert!(alive - dead <= o.resolution + 1e-9 && dead < vnc && vnc < alive);
    // Regression value (measured with 4 m/s steps from 180 m/s, the same
    // as the earlier single-start continuation gave): 133.4 m/s.
    assert!((vnc - 133.4).abs() < 1.0, "V_nc {vnc}");
    assert!(vnc < vb - 5.0, "subcritical: the cycle survives below V_B ({vnc} vs {vb})");
    holds_either_side(&m, &diagram, 0.5, 30.0);
}

/// Slow ramps down from the three-axle branch 10 m/s above its critical
/// speed: the cycle outlives the critical speed by the time its decay takes,
/// so it collapses below the fold, and the closer to it the slower the ramp
/// (measured 131.4, 132.6, 133.1 m/s at 1, 0.3, 0.1 m/s²).
#[test]
fn ramps_collapse_below_the_fold() {
    let (d, asm) = three_axle(None);
    let m = model(&d, &asm);
    let mut o = Options::new(120.0, 180.0, vec![0.007]);
    o.patterns = vec![PatternKind::Leading];
    o.step = 4.0;
    let diagram = search(&asm, &m, &o);
    let vnc = diagram.nonlinear_critical_speed.unwrap();
    let b = &diagram.branches[diagram.critical_branch.unwrap()];
    let (alive, _) = b.fold.unwrap();
    let start = b
        .points
        .iter()
        .filter(|c| c.outcome.alive())
        .min_by(|a, b| (a.speed - vnc - 10.0).abs().total_cmp(&(b.speed - vnc - 10.0).abs()))
        .unwrap();
    let i = diagram.watch.index[start.observed];
    let mut collapse = Vec::new();
    for rate in [1.0, 0.3, 0.1] {
        let mut x = start.state.clone();
        let r = hunting::ramp(&m, start.speed, vnc - 10.0, rate, 0.3, i, &mut x, 1e-3, Tolerance { rel: 1e-7, abs: 1e-10 }).unwrap();
        collapse.push(r.collapse_speed.expect("the cycle collapses on the ramp"));
    }
    eprintln!("collapse at {collapse:?} m/s; fold {:?}", b.fold);
    assert!(collapse[0] < collapse[1] && collapse[1] < collapse[2] && collapse[2] < alive, "{collapse:?} vs the fold's living end {alive}");
}

/// With the linear creep law the linearised model is the linear model (up
/// to the f33 terms it omits): its Hopf speed equals the linear model's
/// V_B, an independent eigenvalue calculation of separately assembled
/// matrices. With saturating creep the central state's spin creepages
/// (δ0/r0 on each wheel) already use part of the adhesion, so the slopes and
/// V_B are lower.
#[test]
fn linearised_model_has_the_linear_models_critical_speed() {
    let (d, asm) = three_axle(Some("linear"));
    let (vb, fb) = linear_bifurcation(&asm);
    let h = linearise::hopf_speed(&model(&d, &asm), 0.3, 10.0, 300.0, 1.0, 0.005).unwrap();
    assert!((h.speed - vb).abs() < 0.05 && (h.frequency_hz - fb).abs() < 0.01, "{h:?} vs {vb} m/s, {fb} Hz");
    let (d, asm) = three_axle(None);
    let she = linearise::hopf_speed(&model(&d, &asm), 0.3, 10.0, 300.0, 1.0, 0.005).unwrap();
    assert!(she.speed < vb - 1.0, "{she:?}");
}

/// With the linear creep law (no saturation) the flange-bounded cycle keeps
/// the linear steering mode's frequency (the flange spring acts only
/// briefly each period): 7.53 Hz at V_B from the eigenvalues.
#[test]
fn linear_creep_cycle_has_the_steering_frequency() {
    let (d, asm) = three_axle(Some("linear"));
    let (vb, fb) = linear_bifurcation(&asm);
    let m = model(&d, &asm);
    let p = hunting::pattern(&asm, &m, PatternKind::Leading, 0.006, vb + 4.0, 0.3).unwrap();
    let watch = Watch::of(&asm);
    let settle = hunting::Settle::default();
    let spec = RunSpec {
        speed: vb + 4.0,
        mu: 0.3,
        watch: &watch.index,
        observed: 0,
        reference: 0.006,
        centre_stable: linearise::centre_is_stable(&m, vb + 4.0, 0.3),
        settle: &settle,
        tolerance: Tolerance { rel: 1e-7, abs: 1e-10 },
    };
    let mut x = p.state.clone();
    let c = hunting::run_at(&m, &spec, &mut x);
    assert_eq!(c.outcome, Outcome::Settled);
    assert!((c.frequency_hz - fb).abs() < 0.03 * fb, "{} Hz vs {fb} Hz", c.frequency_hz);
}

/// A motion that grows is never called decayed: above the centre's loss
/// of stability (the linearised model's eigenvalues) a start far below the
/// decay threshold grows into the cycle, and with the stability unknown a
/// small but growing motion is still not decayed (its envelope rises). The
/// earlier judge called both decayed (amplitude below 5 % of the start).
#[test]
fn a_growing_motion_is_never_decayed() {
    let (d, asm) = three_axle(None);
    let m = model(&d, &asm);
    let v = 170.0;
    let stable = linearise::centre_is_stable(&m, v, 0.3);
    assert_eq!(stable, Some(false), "above V_B");
    let watch = Watch::of(&asm);
    let settle = hunting::Settle { max_time: 8.0, ..Default::default() };
    for centre_stable in [stable, None] {
        let spec = RunSpec {
            speed: v,
            mu: 0.3,
            watch: &watch.index,
            observed: 0,
            reference: 0.007,
            centre_stable,
            settle: &settle,
            tolerance: Tolerance { rel: 1e-7, abs: 1e-10 },
        };
        let mut x = hunting::pattern(&asm, &m, PatternKind::Leading, 1e-4, v, 0.3).unwrap().state;
        let c = hunting::run_at(&m, &spec, &mut x);
        eprintln!(
            "{centre_stable:?}: {:?} {:.3} mm, envelope {:.3} 1/s after {:.1} s",
            c.outcome,
            c.amplitude * 1e3,
            c.growth_rate,
            c.time
        );
        assert_ne!(c.outcome, Outcome::Decayed);
        assert!(c.periods.iter().any(|p| p.0 > 1e-3), "it grew: {:?}", c.periods.last());
    }
}

/// The car built for this test: a kick of the leading wheelset alone (up
/// to the 7 mm flangeway clearance) decays at 84 m/s, below its V_B, while
/// every wheelset and frame started in phase at 7 mm hunts — the bogies and
/// all four wheelsets. The search must find that branch; its critical
/// speed (measured 77.1 m/s, V_B of the model in use 90.6 m/s) agrees with
/// brute-force holds either side.
#[test]
fn the_bogie_branch_is_found_when_a_leading_kick_decays() {
    let d = vehicle::load(CAR).unwrap();
    let asm = Assembly::new(&d).unwrap();
    let m = model(&d, &asm);
    let mut o = Options::new(60.0, 84.0, vec![0.0035, 0.007]);
    o.step = 4.0;
    let diagram = search(&asm, &m, &o);
    for b in &diagram.branches {
        eprintln!("{:?} {} mm: {:?}", b.start, b.amplitude0 * 1e3, b.points.iter().map(|c| (c.speed, c.outcome)).collect::<Vec<_>>());
    }
    // The leading kicks decay at the top speed: a search from them alone finds nothing.
    for b in diagram.branches.iter().filter(|b| b.start == PatternKind::Leading) {
        assert_eq!(b.points[0].outcome, Outcome::Decayed, "{:?}", b.points[0]);
        assert!(!b.lives());
    }
    let vnc = diagram.nonlinear_critical_speed.expect("the bogie branch dies above 60 m/s");
    let crit = &diagram.branches[diagram.critical_branch.unwrap()];
    let hunting = diagram.watch.hunting(&crit.lowest_alive().unwrap().amplitudes, o.hunting_share);
    for name in ["w1.y", "w4.y", "f1.y", "f2.y"] {
        assert!(hunting.iter().any(|h| h == name), "{name} hunts: {hunting:?}");
    }
    let vb = linearise::hopf_speed(&m, 0.3, 10.0, 300.0, 1.0, 0.01).unwrap().speed;
    assert!(vnc < vb - 5.0, "{vnc} vs V_B {vb}");
    assert!((vnc - 77.1).abs() < 1.0, "V_nc {vnc}");
    holds_either_side(&m, &diagram, 0.75, 20.0);
}

/// The continuation overlaps the runs of consecutive speeds (each starts
/// from the handoff of the one above while that one is confirmed): what a
/// run starts from is fixed by the runs above it, not by the scheduling, so
/// one thread and three give the same diagram to the last bit, every run's
/// end state included; and every run below the top speed of a branch that
/// lived starts from the state its predecessor handed off (which lies
/// within that run, after the settling time).
#[test]
fn the_diagram_does_not_depend_on_the_thread_count() {
    let d = vehicle::load(CAR).unwrap();
    let asm = Assembly::new(&d).unwrap();
    let m = model(&d, &asm);
    let mut o = Options::new(68.0, 84.0, vec![0.0035, 0.007]);
    o.step = 4.0;
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| search(&asm, &m, &o))
    };
    let (one, three) = (on(1), on(3));
    assert!(one.branches.iter().any(|b| b.points.len() >= 3), "a branch followed over three speeds");
    assert_eq!(one, three);
    let watch = Watch::of(&asm);
    let (mut rerun, mut joined) = (0, 0);
    for b in &one.branches {
        // (A branch's run where it joins another is that run's handoff itself.)
        for c in b.points.iter().filter(|c| c.outcome == Outcome::Settled && b.merged_at != Some(c.speed)) {
            let h = c.handoff.as_ref().expect("a settled run's periods repeated");
            assert!(h.time >= o.settle.min_time && h.time <= c.time, "handoff at {} s of {} s", h.time, c.time);
        }
        // The run below a living one, repeated on its own from that one's
        // handoff with `run_at`, is the search's run bit for bit.
        for pair in b.points.windows(2).filter(|p| p[0].outcome.alive()) {
            let h = pair[0].continuation();
            let observed = (0..h.amplitudes.len()).max_by(|&i, &j| h.amplitudes[i].total_cmp(&h.amplitudes[j])).unwrap();
            let spec = RunSpec {
                speed: pair[1].speed,
                mu: o.mu,
                watch: &watch.index,
                observed,
                reference: h.amplitude,
                centre_stable: linearise::centre_is_stable(&m, pair[1].speed, o.mu),
                settle: &o.settle,
                tolerance: o.tolerance,
            };
            let mut x = h.state.clone();
            let full = hunting::run_at(&m, &spec, &mut x);
            // A branch that joins another there is stopped at its handoff.
            let expected = if b.merged_at == Some(pair[1].speed) {
                joined += 1;
                *full.handoff.clone().expect("a joining run handed off")
            } else {
                full
            };
            assert_eq!(expected, pair[1], "the run at {} m/s", pair[1].speed);
            rerun += 1;
        }
    }
    assert!(rerun >= 2, "{rerun} runs repeated");
    assert!(joined >= 1, "a branch joined another (its run stopped at its handoff)");
}

/// A panic in a worker (here the progress callback's, called from the
/// workers) reaches the caller of `search` instead of leaving the other
/// workers waiting for the run that died.
#[test]
fn a_panic_in_the_search_reaches_its_caller() {
    let d = vehicle::load(CAR).unwrap();
    let asm = Assembly::new(&d).unwrap();
    let m = model(&d, &asm);
    let mut o = Options::new(76.0, 84.0, vec![0.007]);
    o.step = 4.0;
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| hunting::search(&asm, &m, &o, &|_| panic!("progress refused"))));
    let payload = caught.expect_err("the search panicked");
    assert_eq!(payload.downcast_ref::<&str>(), Some(&"progress refused"));
}

/// A speed that derails is a result, and the search goes on below it: the
/// S1002/UIC60 coach with a contact table of only ±8 mm runs beyond it in
/// the 9 mm flange-climbing cycle at 120 m/s ("derails"), while below
/// about 106 m/s its cycle (≈ 6.8 mm) fits.
#[test]
fn a_derailing_speed_is_reported_and_the_search_goes_on() {
    let d = vehicle::load("manchester-coach").unwrap();
    let asm = Assembly::new(&d).unwrap();
    let spec = ContactSpec {
        wheel: Some("MBench_S1002_v3.prw".into()),
        rail: Some("MBench_UIC60_v3.prr".into()),
        inclination: Some(0.0),
        table_ymax: 0.008,
        ..ContactSpec::coned("shen-hedrick-elkins")
    };
    let m = NonlinearModel::new(&asm, &spec, &data_common::profiles_dir()).unwrap();
    let mut o = Options::new(96.0, 120.0, vec![0.006]);
    o.patterns = vec![PatternKind::Leading];
    o.step = 8.0;
    o.settle.max_time = 10.0;
    let diagram = search(&asm, &m, &o);
    let b = &diagram.branches[0];
    for c in &b.points {
        eprintln!("{} m/s: {:?} {:?}", c.speed, c.outcome, c.reason);
    }
    assert_eq!(b.points[0].outcome, Outcome::Derailed);
    let beyond =
        matches!(b.points[0].reason, Some(Stop::Invalid { reason: Validity::BeyondTable { offset, ymax, .. }, .. }) if offset > ymax);
    assert!(beyond, "{:?}", b.points[0].reason);
    assert_eq!(b.points.last().unwrap().speed, 96.0, "the search went on down to --from");
    assert!(b.points.iter().any(|c| c.outcome.alive()), "a cycle below the derailing speed");
    assert!(b.alive_at_low && diagram.alive_below);
}

fn railfmu(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_railfmu")).args(args).output().unwrap()
}

/// The command's JSON, its plot, and the errors that name the bad input.
#[test]
fn hunting_command_json_plot_and_errors() {
    let png = std::env::temp_dir().join(format!("railfmu-hunting-{}.png", std::process::id()));
    let out = railfmu(&["hunting", CAR, "--from", "70", "--to", "84", "--step", "4", "--json", "--plot", png.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // V_B of the model in use, and of the file's linear parameters.
    let d = vehicle::load(CAR).unwrap();
    let asm = Assembly::new(&d).unwrap();
    let vb = linearise::hopf_speed(&model(&d, &asm), 0.3, 5.0, 168.0, 1.0, 0.01).unwrap().speed;
    assert!((v["linear_critical_speed"].as_f64().unwrap() - vb).abs() < 0.02, "{} vs {vb}", v["linear_critical_speed"]);
    assert!((v["linear_critical_speed_of_file_parameters"].as_f64().unwrap() - linear_bifurcation(&asm).0).abs() < 0.02);
    let branches = v["branches"].as_array().unwrap();
    assert_eq!(branches.len(), 8, "4 patterns × 2 amplitudes");
    let crit = &branches[v["critical_branch"].as_u64().unwrap() as usize - 1];
    assert!(crit["hunting"].as_array().unwrap().iter().any(|h| h == "f1.y"));
    let vnc = v["nonlinear_critical_speed"].as_f64().unwrap();
    let fold = &crit["fold"];
    assert!(fold["decayed"].as_f64().unwrap() < vnc && vnc < fold["alive"].as_f64().unwrap());
    for b in branches.iter().filter(|b| b["start"] == "leading") {
        assert_eq!(b["points"][0]["outcome"], "decayed");
    }
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    let _ = std::fs::remove_file(&png);

    let out = railfmu(&["hunting", "wickens-three-axle", "--from", "100", "--to", "180"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("[contact] model"), "{err}");
    for (args, name) in [
        (&["--from", "150", "--to", "120"][..], "--to"),
        (&["--from", "100", "--to", "120", "--step", "0"][..], "--step"),
        (&["--from", "100", "--to", "120", "--amplitude", "0"][..], "--amplitude"),
        (&["--from", "100", "--to", "120", "--resolution=-1"][..], "--resolution"),
        (&["--from", "100", "--to", "120", "--max-time", "0"][..], "--max-time"),
        (&["--from", "100", "--to", "120", "--ramp", "0"][..], "--ramp"),
        (&["--from", "100", "--to", "120", "--tolerance", "0"][..], "--tolerance"),
        (&["--from", "100", "--to", "120", "--tolerance", "0.5"][..], "--tolerance"),
        (&["--from", "100", "--to", "120", "--tolerance", "NaN"][..], "--tolerance"),
        (&["--from", "100", "--to", "120", "--pattern", "sideways"][..], "--pattern"),
    ] {
        let out = railfmu(&[&["hunting", THREE_AXLE][..], args].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(name), "{args:?}: {err}");
    }
}

/// Options out of range are refused with the option's name.
#[test]
fn search_refuses_bad_options() {
    let (d, asm) = three_axle(None);
    let m = model(&d, &asm);
    let e = hunting::search(&asm, &m, &Options::new(150.0, 120.0, vec![0.006]), &|_| {}).unwrap_err();
    assert!(e.to_string().contains("v_high"), "{e}");
    let e = hunting::search(&asm, &m, &Options::new(120.0, 150.0, vec![0.0]), &|_| {}).unwrap_err();
    assert!(e.to_string().contains("amplitude"), "{e}");
    let e = hunting::search(&asm, &m, &Options { patterns: vec![], ..Options::new(120.0, 150.0, vec![0.006]) }, &|_| {}).unwrap_err();
    assert!(e.to_string().contains("pattern"), "{e}");
}
