//! The flange contact flags `wheelset[k].<left|right>.flange` of the
//! nonlinear model as fmi2Boolean outputs, through the release cdylib as a
//! host calls them: fmi2GetBoolean returns them, the Real and Boolean
//! functions refuse each other's references, fmi2SetBoolean refuses them
//! (outputs), and the flags say what the geometry says.
//!
//! The independent check: with the linearised (coned) geometry of
//! `ContactSpec::coned` a wheel is in flange contact exactly when its
//! lateral displacement towards its own rail exceeds the flangeway
//! clearance, σ·(y − y0) > flange_clearance (σ = +1 left, −1 right;
//! docs/EQUATIONS.md §6, the flange spring). The contact angle output carries the same
//! displacement, δ = δ0 + σ·ε·(y − y0)/l, so σ·(y − y0) = (δ − δ0)·l/ε: the
//! flag of every wheel can be checked against its own δ output, and the
//! leading wheelset's (which sees the `track.y0` input without delay)
//! against y − y0.
//!
//! Run: `cargo build --release && cargo test --release --test fmi_flange`.

mod fmi_common;

use fmi_common::*;
use railfmu::simulation::{Simulation, VarType};
use railfmu::vehicle::ContactSpec;
use std::ptr::{null, null_mut};

const H: f64 = 1e-3;
const SIDES: [(&str, f64); 2] = [("left", 1.0), ("right", -1.0)];

/// wickens-three-axle with the nonlinear model on the coned geometry (what
/// `railfmu export wickens-three-axle --nonlinear` builds).
fn nonlinear_fmu(label: &str) -> Fmu {
    let mut desc = railfmu::vehicle::load("wickens-three-axle").unwrap();
    desc.contact = Some(ContactSpec::coned("shen-hedrick-elkins"));
    Fmu::with_resource(label, Some(&desc.to_toml()), desc)
}

/// The value references a test reads, and the geometry of the check.
struct Vars {
    /// `wheelset[k].<side>.flange`, k = 1..3, left then right.
    flags: Vec<Vr>,
    /// `wheelset[k].<side>.delta`, same order.
    deltas: Vec<Vr>,
    /// `wheelset[k].y`.
    ys: Vec<Vr>,
    y0: Vr,
    kappa: Vr,
    clearance: f64,
    delta0: f64,
    epsilon: f64,
    l: f64,
}

impl Vars {
    fn new(fmu: &Fmu, s: &Slave) -> Vars {
        let sim = Simulation::new(fmu.desc.clone()).unwrap();
        let booleans: Vec<&str> = sim.variables().iter().filter(|v| v.var_type == VarType::Boolean).map(|v| v.name.as_str()).collect();
        let mut names = Vec::new();
        for k in 1..=3 {
            for (side, _) in SIDES {
                names.push(format!("wheelset[{k}].{side}.flange"));
            }
        }
        assert_eq!(booleans, names, "the Boolean variables are exactly the six flange flags, in table order");
        let per_wheel =
            |q: &str| -> Vec<Vr> { (1..=3).flat_map(|k| SIDES.map(|(side, _)| fmu.vr(&format!("wheelset[{k}].{side}.{q}")))).collect() };
        let p = s.reals(&[fmu.vr("delta0"), fmu.vr("epsilon"), fmu.vr("l")]);
        Vars {
            flags: per_wheel("flange"),
            deltas: per_wheel("delta"),
            ys: (1..=3).map(|k| fmu.vr(&format!("wheelset[{k}].y"))).collect(),
            y0: fmu.vr("track.y0"),
            kappa: fmu.vr("track.curvature"),
            clearance: fmu.desc.contact.as_ref().unwrap().flange_clearance,
            delta0: p[0],
            epsilon: p[1],
            l: p[2],
        }
    }

    /// The flags, checked against the contact angles (every wheel) and, for
    /// the leading wheelset, against y − y0 with y0 the current input.
    fn checked_flags(&self, s: &Slave, y0: f64, at: &str) -> Vec<bool> {
        let flags = s.booleans(&self.flags);
        let deltas = s.reals(&self.deltas);
        for (i, (&flag, &delta)) in flags.iter().zip(&deltas).enumerate() {
            let towards_rail = (delta - self.delta0) * self.l / self.epsilon;
            // Exactly at the clearance the rounding of δ decides: no check there.
            if (towards_rail - self.clearance).abs() > 1e-12 {
                assert_eq!(
                    flag,
                    towards_rail > self.clearance,
                    "{at}: wheel {i} (wheelset {}, {}): flag {flag}, but (δ − δ0)·l/ε = {:.3} mm against the clearance {} mm",
                    i / 2 + 1,
                    SIDES[i % 2].0,
                    towards_rail * 1e3,
                    self.clearance * 1e3
                );
            }
        }
        let y1 = s.reals(&self.ys[..1])[0];
        for (j, (side, sigma)) in SIDES.into_iter().enumerate() {
            let towards_rail = sigma * (y1 - y0);
            if (towards_rail - self.clearance).abs() > 1e-12 {
                assert_eq!(flags[j], towards_rail > self.clearance, "{at}: leading wheelset, {side}: y − y0 = {:.3} mm", (y1 - y0) * 1e3);
            }
        }
        flags
    }
}

/// Steps from `t` by `n` steps of H, calling `each` after every step.
fn steps(s: &Slave, t: &mut f64, n: usize, mut each: impl FnMut(f64)) {
    for _ in 0..n {
        assert_eq!(s.do_step(*t, H), OK, "step at t = {t}: {:?}", s.log.all().last());
        *t += H;
        each(*t);
    }
}

/// On a straight track with a start offset inside the flangeway no wheel
/// touches its flange: all six flags are fmi2False at every step.
#[test]
fn on_a_straight_track_no_wheel_is_in_flange_contact() {
    let fmu = nonlinear_fmu("flange-straight");
    let s = Slave::new(&fmu, "straight");
    s.init(&[(fmu.vr("V"), 30.0), (fmu.vr("wheelset[1].y_start"), 0.003)], None);
    let v = Vars::new(&fmu, &s);
    assert_eq!(v.checked_flags(&s, 0.0, "after fmi2ExitInitializationMode"), vec![false; 6]);
    let mut t = 0.0;
    let mut peak = 0.0f64;
    steps(&s, &mut t, 2000, |t| {
        assert_eq!(v.checked_flags(&s, 0.0, &format!("t = {t:.3} s")), vec![false; 6], "t = {t}");
        peak = s.reals(&v.ys).iter().fold(peak, |m, y| m.max(y.abs()));
    });
    // The check above was not vacuous: the wheelsets moved, within the clearance.
    assert!(peak > 1e-3 && peak < v.clearance, "largest |y| = {peak} m");
    s.log.assert_formats();
}

/// A lateral alignment step of 10 mm (3 mm beyond the 7 mm clearance)
/// under the moving vehicle: the leading wheelset is suddenly 10 mm to the
/// right of the new centreline, so its right wheel is in flange contact and
/// no other wheel is (the trailing wheelsets, 8.25 m and 16.5 m behind,
/// still run on the old alignment). The stiff flange spring throws the
/// wheelset back across the flangeway onto its left flange; the trailing
/// wheelsets meet the step later, already pulled over by the shear
/// springs. At every step of 1.2 s the six flags agree with the contact
/// angles (and the leader's with y − y0).
#[test]
fn an_alignment_step_puts_the_wheel_on_the_far_side_into_flange_contact() {
    let fmu = nonlinear_fmu("flange-step");
    let s = Slave::new(&fmu, "step");
    let speed = 30.0;
    s.init(&[(fmu.vr("V"), speed)], None);
    let v = Vars::new(&fmu, &s);
    let mut t = 0.0;
    steps(&s, &mut t, 100, |t| assert_eq!(v.checked_flags(&s, 0.0, &format!("t = {t:.3} s")), vec![false; 6]));
    let step = 0.010;
    assert_eq!(s.set_real(&[v.y0], &[step]), OK);
    // Read before stepping: the leading wheelset sees the new input at once.
    let now = v.checked_flags(&s, step, "just after the step input");
    assert_eq!(now, [false, true, false, false, false, false], "only the leading wheelset's right wheel");
    steps(&s, &mut t, 1, |_| {});
    let after = v.checked_flags(&s, step, "one step after the input");
    assert_eq!(after, [false, true, false, false, false, false]);
    // On to 1.2 s past the step: every wheelset meets it.
    let mut count = [0usize; 6];
    steps(&s, &mut t, 1200, |t| {
        let f = v.checked_flags(&s, step, &format!("t = {t:.3} s"));
        for (c, on) in count.iter_mut().zip(f) {
            *c += usize::from(on);
        }
    });
    eprintln!("steps in flange contact per wheel after the step: {count:?}");
    // Not vacuous: the leader's flags were both true at times, and false.
    assert!(count[0] > 0 && count[1] > 0 && count[0] + count[1] < 1200, "{count:?}");
    s.log.assert_formats();
}

/// In a tight left-hand curve (R = 150 m, κ > 0, towards +y) the wheelsets
/// run outwards (−y): the outer (right) wheel of the leading wheelset is in
/// flange contact and no inner (left) wheel is.
#[test]
fn in_a_tight_curve_the_outer_wheel_is_in_flange_contact() {
    let fmu = nonlinear_fmu("flange-curve");
    let s = Slave::new(&fmu, "curve");
    s.init(&[(fmu.vr("V"), 10.0)], None);
    let v = Vars::new(&fmu, &s);
    assert_eq!(s.set_real(&[v.kappa], &[1.0 / 150.0]), OK);
    let mut t = 0.0;
    steps(&s, &mut t, 4000, |t| {
        let f = v.checked_flags(&s, 0.0, &format!("t = {t:.3} s"));
        if t > 2.0 {
            assert!(!f[0] && !f[2] && !f[4], "t = {t}: an inner wheel in flange contact: {f:?}");
        }
    });
    let end = v.checked_flags(&s, 0.0, "end of the curve run");
    let ys = s.reals(&v.ys);
    eprintln!("steady curving at R = 150 m, 10 m/s: y = {:?} mm, flags {end:?}", ys.iter().map(|y| y * 1e3).collect::<Vec<_>>());
    // Pure rolling would need y = −r0·l·κ/λ = −19.6 mm, beyond the
    // flangeway: every wheelset runs against its outer flange.
    assert!(ys.iter().all(|&y| y < -v.clearance), "y = {ys:?}");
    assert_eq!(end, [false, true, false, true, false, true], "outer (right) wheels only");
}

/// The flags are part of the FMU state: restored by fmi2SetFMUstate, also
/// from a serialised copy, also in another instance.
#[test]
fn the_fmu_state_round_trip_keeps_the_flags() {
    let fmu = nonlinear_fmu("flange-state");
    let s = Slave::new(&fmu, "state");
    s.init(&[(fmu.vr("V"), 30.0)], None);
    let v = Vars::new(&fmu, &s);
    let mut t = 0.0;
    steps(&s, &mut t, 50, |_| {});
    assert_eq!(s.set_real(&[v.y0], &[0.010]), OK);
    steps(&s, &mut t, 1, |_| {});
    let saved_flags = v.checked_flags(&s, 0.010, "saved");
    assert_eq!(saved_flags, [false, true, false, false, false, false]);
    let saved_y = s.reals(&v.ys);
    let mut state: FmuState = null_mut();
    assert_eq!(s.get_state(&mut state), OK);
    let blob = s.serialize(state);
    let t_saved = t;
    // On until the leading wheelset has left the flange.
    let mut n = 0;
    while s.booleans(&v.flags)[1] {
        steps(&s, &mut t, 1, |_| {});
        n += 1;
        assert!(n < 500, "the leading wheelset stays in flange contact for 0.5 s");
    }
    assert_ne!(s.booleans(&v.flags), saved_flags);
    assert_eq!(s.set_state(state), OK);
    assert_eq!(s.booleans(&v.flags), saved_flags, "after fmi2SetFMUstate");
    assert_eq!(s.reals(&v.ys), saved_y);
    // The same from the serialised blob, in a second instance.
    let other = Slave::new(&fmu, "other");
    let mut copy: FmuState = null_mut();
    assert_eq!(other.deserialize(&blob, &mut copy), OK);
    assert_eq!(other.set_state(copy), OK);
    assert_eq!(other.booleans(&v.flags), saved_flags, "after deserialising in another instance");
    // And both continue alike from there.
    let (mut ta, mut tb) = (t_saved, t_saved);
    for _ in 0..100 {
        steps(&s, &mut ta, 1, |_| {});
        steps(&other, &mut tb, 1, |_| {});
        assert_eq!(s.booleans(&v.flags), other.booleans(&v.flags));
        assert_eq!(s.reals(&v.deltas), other.reals(&v.deltas));
    }
    assert_eq!(other.free_state(&mut copy), OK);
    assert_eq!(s.free_state(&mut state), OK);
}

/// The Boolean and Real functions refuse each other's references with the
/// variable named; fmi2SetBoolean refuses the flags as outputs; nothing is
/// written when one reference of a request is refused; fmi2GetBoolean
/// follows the same calling sequence as fmi2GetReal.
#[test]
fn boolean_references_are_checked_like_real_ones() {
    let fmu = nonlinear_fmu("flange-misuse");
    let s = Slave::new(&fmu, "misuse");
    let flag = fmu.vr("wheelset[2].right.flange");
    let y = fmu.vr("wheelset[1].y");
    // Before initialisation nothing can be read (as for fmi2GetReal).
    assert_eq!(s.get_boolean(&[flag]).0, ERROR);
    s.log.expect_last(ERROR, &["fmi2GetBoolean", "not allowed in state instantiated"]);
    assert_eq!(s.reset(), OK);
    s.init(&[], None);
    assert_eq!(s.booleans(&[flag, flag]), [false, false]);
    let refused = |status: Status, written: Option<Vec<i32>>, parts: &[&str]| {
        assert_eq!(status, ERROR, "{parts:?}");
        if let Some(w) = written {
            assert!(w.iter().all(|&b| b == -1), "nothing written: {w:?}");
        }
        s.log.expect_last(ERROR, parts);
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
    };
    let (st, w) = s.get_boolean(&[flag, y]);
    refused(st, Some(w), &["fmi2GetBoolean", &format!("value reference {y} is 'wheelset[1].y', a Real variable, not a Boolean one")]);
    let (st, w) = s.get_boolean(&[flag, 77_777]);
    refused(st, Some(w), &["fmi2GetBoolean", "unknown value reference 77777", "Boolean"]);
    let (st, r) = s.get_real(&[y, flag]);
    assert!(r.iter().all(|x| x.is_nan()), "nothing written: {r:?}");
    refused(
        st,
        None,
        &["fmi2GetReal", &format!("value reference {flag} is 'wheelset[2].right.flange', a Boolean variable, not a Real one")],
    );
    refused(s.set_real(&[flag], &[1.0]), None, &["fmi2SetReal", "'wheelset[2].right.flange'", "a Boolean variable"]);
    refused(
        s.set_boolean(&[flag], &[1]),
        None,
        &["fmi2SetBoolean", "'wheelset[2].right.flange'", &format!("(vr {flag})"), "it is an output"],
    );
    refused(s.set_boolean(&[y], &[1]), None, &["fmi2SetBoolean", "'wheelset[1].y', a Real variable"]);
    // NULL arrays with a length.
    // SAFETY: NULL pointers where the FMU must refuse them.
    unsafe {
        refused((s.api.GetBoolean)(s.c, [flag].as_ptr(), 1, null_mut()), None, &["fmi2GetBoolean", "value[]", "NULL"]);
        refused((s.api.GetBoolean)(s.c, null(), 1, [0].as_mut_ptr()), None, &["fmi2GetBoolean", "vr[]", "NULL"]);
        refused((s.api.SetBoolean)(s.c, [flag].as_ptr(), 1, null()), None, &["fmi2SetBoolean", "value[]", "NULL"]);
    }
    // An empty request is fine; after fmi2Terminate the flags can still be read.
    assert_eq!(s.set_boolean(&[], &[]), OK);
    assert_eq!(s.do_step(0.0, H), OK);
    assert_eq!(s.terminate(), OK);
    assert_eq!(s.booleans(&[flag]), [false]);
    s.log.assert_formats();
}
