//! The FMI 2.0 co-simulation ABI driven through the real shared library,
//! as a host would: `target/<profile>/librailfmu.so` loaded with libloading.
//!
//! `cargo test` does not build the cdylib: run
//! `cargo build --release && cargo test --release --test fmi_host`.
//! Set RAILFMU_TEST_LOG=1 to see every message the FMU logs.

mod fmi_common;

use fmi_common::*;
use std::ffi::{CStr, c_char, c_int, c_void};
use std::ptr::{null, null_mut};

const H: f64 = 1e-3;

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Asserts two recorded runs are identical bit for bit, naming the first
/// difference (rather than printing thousands of numbers).
fn assert_same_run(a: &[Vec<u64>], b: &[Vec<u64>], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    if let Some((k, (x, y))) = a.iter().zip(b).enumerate().find(|(_, (x, y))| x != y) {
        let f = |v: &[u64]| v.iter().map(|b| f64::from_bits(*b)).collect::<Vec<_>>();
        let worst = a
            .iter()
            .zip(b)
            .flat_map(|(x, y)| x.iter().zip(y))
            .map(|(p, q)| {
                let (p, q) = (f64::from_bits(*p), f64::from_bits(*q));
                (p - q).abs() / p.abs().max(q.abs()).max(1e-300)
            })
            .fold(0.0, f64::max);
        panic!("{what}: first difference at step {k}: {:?} vs {:?}; largest relative difference {worst:e}", f(x), f(y));
    }
}

// ---------------------------------------------------------------------------
// The library
// ---------------------------------------------------------------------------

#[test]
fn exports_exactly_the_34_functions() {
    let api = api();
    // SAFETY: the library is loaded for the whole process.
    let lib = unsafe { libloading::Library::new(&api.path) }.unwrap();
    for name in FUNCTIONS {
        // SAFETY: only the address is looked at.
        let f = unsafe { lib.get::<*const c_void>(name.as_bytes()) };
        assert!(f.is_ok(), "{name} is not exported");
    }
    // Nothing else in the dynamic symbol table (when binutils is there).
    match std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(&api.path).output() {
        Ok(out) if out.status.success() => {
            let text = String::from_utf8_lossy(&out.stdout);
            let mut exported: Vec<&str> = text
                .lines()
                .filter_map(|l| {
                    let mut w = l.split_whitespace();
                    let (_addr, kind, name) = (w.next()?, w.next()?, w.next()?);
                    (kind == "T").then_some(name)
                })
                .collect();
            exported.sort_unstable();
            let mut expected = FUNCTIONS.to_vec();
            expected.sort_unstable();
            assert_eq!(exported, expected);
        }
        _ => eprintln!("nm not available: only the presence of the 34 functions was checked"),
    }
}

#[test]
fn version_and_platform() {
    let api = api();
    // SAFETY: static strings from the library.
    unsafe {
        assert_eq!(CStr::from_ptr((api.GetVersion)()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr((api.GetTypesPlatform)()).to_str().unwrap(), "default");
    }
}

// ---------------------------------------------------------------------------
// Full calling sequences
// ---------------------------------------------------------------------------

#[test]
fn full_calling_sequence_with_fmu_states_and_reset() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "full");
    let y_start = fmu.vr("wheelset[1].y_start");
    let outs = [fmu.vr("wheelset[1].y"), fmu.vr("wheelset[2].psi"), fmu.vr("body.y"), fmu.vr("wheelset[1].left.Fy")];

    // 1000 steps of 1 ms, exactly to the stop time.
    s.init(&[(y_start, 0.003)], Some(1.0));
    assert_eq!(s.reals(&[outs[0]]), [0.003]);
    let mut initial: FmuState = null_mut();
    assert_eq!(s.get_state(&mut initial), OK);
    assert!(!initial.is_null());
    let first = s.run(0.0, H, 1000, &outs);
    // The library wraps railfmu::simulation: the same calls in-process give
    // the same numbers (that layer is checked against the eigenvalues in
    // tests/simulation.rs and tests/free_response.rs). Not bit for bit: the
    // test binary compiles the inlined numerics itself (measured: equal to
    // 2.0e-13 relative from step 10 on); 1e-10 relative, 1e-15 absolute.
    let mut sim = railfmu::simulation::Simulation::new(railfmu::vehicle::load("wickens-three-axle").unwrap()).unwrap();
    sim.setup_experiment(None, 0.0).unwrap();
    sim.set_real(y_start, 0.003).unwrap();
    sim.initialize().unwrap();
    let in_process: Vec<Vec<u64>> = (0..1000)
        .map(|k| {
            assert_eq!(sim.do_step(k as f64 * H, H).unwrap(), railfmu::simulation::StepOutcome::Completed);
            outs.iter().map(|&vr| sim.get_real(vr).unwrap().to_bits()).collect()
        })
        .collect();
    for (k, (a, b)) in first.iter().zip(&in_process).enumerate() {
        for (&a, &b) in a.iter().zip(b) {
            let (a, b) = (f64::from_bits(a), f64::from_bits(b));
            assert!((a - b).abs() <= 1e-10 * a.abs().max(b.abs()) + 1e-15, "step {k}: FMU {a} vs in-process {b}");
        }
    }
    // Damped: the vehicle is stable at its 30 m/s (least-damped eigenvalue
    // σ = −2.40 1/s), and the motion decays at least as fast as that mode:
    // the peak of |y1| over the last 0.25 s is below the first 0.25 s's
    // times e^(0.75·σ) = 0.165 (measured 0.104: the faster modes have gone).
    let margin = {
        let d = railfmu::vehicle::load("wickens-three-axle").unwrap();
        railfmu::dynamics::eigen::least_damped(&railfmu::dynamics::LinearModel::new(&railfmu::vehicle::Assembly::new(&d).unwrap()), 30.0).re
    };
    let peak = |r: std::ops::Range<usize>| first[r].iter().map(|v| f64::from_bits(v[0]).abs()).fold(0.0, f64::max);
    let (early, late) = (peak(0..250), peak(750..1000));
    eprintln!("three-axle at 30 m/s: least-damped σ = {margin} 1/s; peak |y1| {early:e} m over 0-0.25 s, {late:e} m over 0.75-1 s");
    assert!(margin < 0.0 && late < early * (0.75 * margin).exp(), "σ = {margin}: peaks {early} then {late}");
    let (st, t_last) = s.real_status(LAST_SUCCESSFUL_TIME);
    assert_eq!(st, OK);
    assert!((t_last - 1.0).abs() < 1e-12, "{t_last}");
    assert_eq!(s.boolean_status(TERMINATED), (OK, 0));

    // A step past the stop time is an error; a saved state recovers from it.
    assert_eq!(s.do_step(t_last, H), ERROR);
    s.log.expect_last(ERROR, &["fmi2DoStep", "stop time 1 s", "error state"]);
    assert_eq!(s.set_state(initial), OK);
    assert_eq!(s.reals(&[outs[0]]), [0.003]);
    assert_same_run(&s.run(0.0, H, 1000, &outs), &first, "restoring the initial state");

    // Through a blob: serialise, deserialise into a new state (NULL slot, as fmpy does).
    let blob = s.serialize(initial);
    let mut copy: FmuState = null_mut();
    assert_eq!(s.deserialize(&blob, &mut copy), OK);
    assert!(!copy.is_null() && copy != initial);
    assert_eq!(s.serialize(copy), blob, "a deserialised state serialises to the same blob");
    assert_eq!(s.set_state(copy), OK);
    assert_same_run(&s.run(0.0, H, 1000, &outs), &first, "restoring a deserialised state");

    // fmi2GetFMUstate and fmi2DeSerializeFMUstate on an existing state overwrite it in place.
    let before = copy;
    assert_eq!(s.get_state(&mut copy), OK);
    assert_eq!(copy, before);
    assert_ne!(s.serialize(copy), blob);
    assert_eq!(s.deserialize(&blob, &mut copy), OK);
    assert_eq!(copy, before);
    assert_eq!(s.serialize(copy), blob);

    for mut st in [initial, copy] {
        assert_eq!(s.free_state(&mut st), OK);
        assert!(st.is_null(), "fmi2FreeFMUstate sets the state to NULL");
        assert_eq!(s.free_state(&mut st), OK, "freeing NULL is fine");
    }

    // Terminate, reset: back to instantiated with the start values; the
    // same calling sequence gives the same run.
    assert_eq!(s.terminate(), OK);
    assert_eq!(s.reset(), OK);
    s.init(&[(y_start, 0.003)], Some(1.0));
    assert_same_run(&s.run(0.0, H, 1000, &outs), &first, "after fmi2Reset");
    assert_eq!(s.terminate(), OK);
    s.log.assert_formats();
}

/// The FMU state taken in the middle of a run, with a time-varying input
/// afterwards: restoring it (directly or through a blob) and stepping on
/// repeats the original continuation bit for bit, as often as it is
/// restored. (This needs the
/// integrator's remembered step size in the saved state: without it the
/// restored run differs by ~5e-13.)
#[test]
fn restoring_a_mid_run_state_repeats_the_continuation_bit_for_bit() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "mid");
    s.init(&[(fmu.vr("wheelset[1].y_start"), 0.004), (fmu.vr("V"), 40.0)], None);
    let outs = [fmu.vr("wheelset[1].y"), fmu.vr("wheelset[2].psi"), fmu.vr("body.y"), fmu.vr("wheelset[1].left.Fy")];
    s.run(0.0, H, 300, &outs);
    let t0 = 300.0 * H;
    let mut state: FmuState = null_mut();
    assert_eq!(s.get_state(&mut state), OK);
    let blob = s.serialize(state);
    let y0 = fmu.vr("track.y0");
    let continuation = |s: &Slave| -> Vec<Vec<u64>> {
        (0..500)
            .map(|k| {
                assert_eq!(s.set_real(&[y0], &[1e-3 * (0.01 * k as f64).sin()]), OK);
                assert_eq!(s.do_step(t0 + k as f64 * H, H), OK);
                bits(&s.reals(&outs))
            })
            .collect()
    };
    let reference = continuation(&s);
    assert_eq!(s.set_state(state), OK);
    assert_same_run(&continuation(&s), &reference, "after fmi2SetFMUstate");
    assert_eq!(s.set_state(state), OK);
    assert_same_run(&continuation(&s), &reference, "after a second fmi2SetFMUstate of the same state");
    let mut restored: FmuState = null_mut();
    assert_eq!(s.deserialize(&blob, &mut restored), OK);
    assert_eq!(s.set_state(restored), OK);
    assert_same_run(&continuation(&s), &reference, "after fmi2DeSerializeFMUstate");
    assert_eq!(s.free_state(&mut state), OK);
    assert_eq!(s.free_state(&mut restored), OK);
}

/// The FMI state is part of the FMU state: a state saved in
/// initializationMode brings the instance back there; one saved in
/// stepComplete makes stepping possible again after fmi2Terminate.
#[test]
fn an_fmu_state_restores_the_fmi_state_too() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "fmi-state");
    let (y_start, y) = (fmu.vr("wheelset[1].y_start"), fmu.vr("wheelset[1].y"));
    assert_eq!(s.setup(None, 0.0, None), OK);
    assert_eq!(s.enter(), OK);
    let mut in_init: FmuState = null_mut();
    assert_eq!(s.get_state(&mut in_init), OK);
    assert_eq!(s.exit(), OK);
    s.run(0.0, H, 10, &[y]);
    let mut running: FmuState = null_mut();
    assert_eq!(s.get_state(&mut running), OK);
    assert_eq!(s.terminate(), OK);
    assert_eq!(s.do_step(10.0 * H, H), ERROR);
    s.log.expect_last(ERROR, &["fmi2DoStep", "not allowed in state terminated"]);

    // Back to initializationMode: a fixed parameter can be set again.
    assert_eq!(s.set_state(in_init), OK);
    assert_eq!(s.set_real(&[y_start], &[0.002]), OK);
    assert_eq!(s.exit(), OK);
    assert_eq!(s.reals(&[y]), [0.002]);
    // Back to stepComplete at t = 10 ms: stepping goes on from there.
    assert_eq!(s.terminate(), OK);
    assert_eq!(s.set_state(running), OK);
    assert_eq!(s.do_step(10.0 * H, H), OK);
    assert_eq!(s.set_real(&[y_start], &[0.001]), ERROR);
    s.log.expect_last(ERROR, &["wheelset[1].y_start", "fixed parameter", "stepComplete"]);
    for mut st in [in_init, running] {
        assert_eq!(s.free_state(&mut st), OK);
    }
    s.log.assert_formats();
}

// ---------------------------------------------------------------------------
// Misuse: wrong state, unknown references, bad values
// ---------------------------------------------------------------------------

#[test]
fn calls_in_the_wrong_state_are_refused_with_the_state_named() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "wrong-state");
    let y = fmu.vr("wheelset[1].y");
    // doStep before initialisation.
    assert_eq!(s.do_step(0.0, H), ERROR);
    let m = s.log.expect_last(ERROR, &["fmi2DoStep", "not allowed in state instantiated", "allowed in: stepComplete", "error state"]);
    assert_eq!((m.instance.as_str(), m.category.as_str()), ("wrong-state", "logStatusError"));
    // In the error state: getters yes, setters and stepping no, reset yes.
    assert_eq!(s.get_real(&[y]).0, OK);
    assert_eq!(s.set_real(&[fmu.vr("V")], &[20.0]), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetReal", "not allowed in state error"]);
    assert_eq!(s.enter(), ERROR);
    assert_eq!(s.reset(), OK);

    // Getters before initialisation; terminate before initialisation.
    assert_eq!(s.get_real(&[y]).0, ERROR);
    s.log.expect_last(ERROR, &["fmi2GetReal", "not allowed in state instantiated"]);
    assert_eq!(s.reset(), OK);
    assert_eq!(s.terminate(), ERROR);
    s.log.expect_last(ERROR, &["fmi2Terminate", "instantiated"]);
    assert_eq!(s.reset(), OK);

    // Twice into initialisation; setupExperiment after it.
    assert_eq!(s.enter(), OK);
    assert_eq!(s.enter(), ERROR);
    s.log.expect_last(ERROR, &["fmi2EnterInitializationMode", "initializationMode"]);
    assert_eq!(s.reset(), OK);
    s.init(&[], None);
    assert_eq!(s.setup(None, 0.0, None), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetupExperiment", "stepComplete"]);
    s.log.assert_formats();
}

#[test]
fn what_may_be_set_depends_on_causality_variability_and_state() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "settable");
    let (kyd, speed, y0, y) = (fmu.vr("kyd"), fmu.vr("V"), fmu.vr("track.y0"), fmu.vr("wheelset[1].y"));
    // Before initialisation ends: fixed and tunable parameters and inputs.
    assert_eq!(s.set_real(&[kyd, speed, y0], &[0.5e6, 35.0, 0.0]), OK);
    assert_eq!(s.enter(), OK);
    assert_eq!(s.set_real(&[kyd], &[0.6e6]), OK);
    assert_eq!(s.exit(), OK);
    assert_eq!(s.reals(&[kyd, speed]), [0.6e6, 35.0]);
    // Between steps: tunable parameters and inputs, not fixed parameters.
    assert_eq!(s.set_real(&[speed, y0], &[30.0, 1e-3]), OK);
    assert_eq!(s.do_step(0.0, H), OK);
    assert_eq!(s.set_real(&[kyd], &[0.7e6]), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetReal", "'kyd'", &format!("vr {kyd}"), "fixed parameter", "before fmi2ExitInitializationMode"]);
    assert_eq!(s.reset(), OK);
    // Outputs never.
    assert_eq!(s.set_real(&[y], &[0.0]), ERROR);
    s.log.expect_last(ERROR, &["'wheelset[1].y'", "it is an output"]);
    assert_eq!(s.reset(), OK);
    // NaN and infinities never; nothing of a refused array is applied before the check.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(s.set_real(&[kyd, speed], &[0.1e6, bad]), ERROR);
        s.log.expect_last(ERROR, &["'V'", "not a finite number"]);
        assert_eq!(s.reset(), OK);
    }
    // The simulation's own checks come through, prefixed with the function.
    assert_eq!(s.set_real(&[speed], &[-1.0]), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetReal", "'V'", "must be a finite number > 0 m/s"]);
    assert_eq!(s.reset(), OK);
    // A parameter that is a field's whole value carries that field's range:
    // refused at fmi2SetReal, naming the field.
    assert_eq!(s.set_real(&[fmu.vr("m")], &[-5.0]), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetReal", "'m'", ".mass: ", "outside the allowed range"]);
    assert_eq!(s.reset(), OK);
    // A parameter that only enters formulas has no range of its own (the
    // coach's ky_p, with ky1 = 2*ky_p): a value that gives no valid vehicle is
    // refused when initialisation ends, with the simulation's reason.
    {
        let coach = Fmu::new("manchester-coach");
        let c = Slave::new(&coach, "formula source");
        assert_eq!(c.set_real(&[coach.vr("ky_p")], &[-5.0]), OK);
        assert_eq!(c.enter(), OK);
        assert_eq!(c.exit(), ERROR);
        c.log.expect_last(ERROR, &["fmi2ExitInitializationMode", "invalid vehicle", ".stiffness"]);
    }
    // Reset restores the start values.
    s.init(&[], None);
    assert_eq!(s.reals(&[kyd, speed]), [0.70e6, 30.0]);
    s.log.assert_formats();
}

#[test]
fn unknown_value_references_are_named() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "vr");
    s.init(&[], None);
    let api = s.api;
    let y = fmu.vr("wheelset[1].y");
    let (st, v) = s.get_real(&[y, 99_999]);
    assert_eq!(st, ERROR);
    assert!(v[0].is_nan(), "nothing is written when a reference is unknown");
    s.log.expect_last(ERROR, &["fmi2GetReal", "unknown value reference 99999", "Real"]);
    assert_eq!(s.reset(), OK);
    assert_eq!(s.set_real(&[4_000_000_000], &[1.0]), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetReal", "unknown value reference 4000000000"]);
    assert_eq!(s.reset(), OK);
    s.init(&[], None);
    // Integer and String variables do not exist: any reference is unknown.
    // This linear vehicle has no Boolean variable either (only the
    // nonlinear model's flange flags are Booleans, tests/fmi_flange.rs):
    // a Real reference passed to the Boolean functions is named with its
    // type. An empty request is fine.
    let vr = [0u32];
    let mut int = [0 as c_int];
    let mut string = [null::<c_char>()];
    // SAFETY: arrays of the lengths given.
    unsafe {
        assert_eq!((api.GetInteger)(s.c, vr.as_ptr(), 1, int.as_mut_ptr()), ERROR);
        s.log.expect_last(ERROR, &["fmi2GetInteger", "unknown value reference 0", "Integer"]);
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
        assert_eq!((api.GetBoolean)(s.c, vr.as_ptr(), 1, int.as_mut_ptr()), ERROR);
        s.log.expect_last(ERROR, &["fmi2GetBoolean", "value reference 0 is 'V', a Real variable, not a Boolean one"]);
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
        assert_eq!((api.GetBoolean)(s.c, [99_999].as_ptr(), 1, int.as_mut_ptr()), ERROR);
        s.log.expect_last(ERROR, &["fmi2GetBoolean", "unknown value reference 99999", "Boolean"]);
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
        assert_eq!((api.GetString)(s.c, vr.as_ptr(), 1, string.as_mut_ptr()), ERROR);
        s.log.expect_last(ERROR, &["fmi2GetString", "unknown value reference 0", "String"]);
        assert_eq!(s.reset(), OK);
        assert_eq!((api.SetInteger)(s.c, vr.as_ptr(), 1, int.as_ptr()), ERROR);
        s.log.expect_last(ERROR, &["fmi2SetInteger", "unknown value reference 0"]);
        assert_eq!(s.reset(), OK);
        assert_eq!((api.SetBoolean)(s.c, vr.as_ptr(), 1, int.as_ptr()), ERROR);
        s.log.expect_last(ERROR, &["fmi2SetBoolean", "value reference 0 is 'V', a Real variable, not a Boolean one"]);
        assert_eq!(s.reset(), OK);
        let text = c"x".as_ptr();
        assert_eq!((api.SetString)(s.c, vr.as_ptr(), 1, &text), ERROR);
        s.log.expect_last(ERROR, &["fmi2SetString", "unknown value reference 0"]);
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
        assert_eq!((api.GetInteger)(s.c, null(), 0, null_mut()), OK);
        assert_eq!((api.GetBoolean)(s.c, null(), 0, null_mut()), OK);
        assert_eq!((api.GetString)(s.c, null(), 0, null_mut()), OK);
        assert_eq!((api.SetInteger)(s.c, null(), 0, null()), OK);
        assert_eq!((api.SetBoolean)(s.c, null(), 0, null()), OK);
        assert_eq!((api.SetString)(s.c, null(), 0, null()), OK);
        assert_eq!((api.GetReal)(s.c, null(), 0, null_mut()), OK);
        assert_eq!((api.SetReal)(s.c, null(), 0, null()), OK);
    }
    s.log.assert_formats();
}

#[test]
fn null_and_foreign_pointers_do_not_crash() {
    let api = api();
    let mut slot: FmuState = null_mut();
    let mut size = 0usize;
    let (mut real, mut int, mut string, mut status) = (0.0, 0 as c_int, null::<c_char>(), 0 as c_int);
    let vr = [0u32];
    // A NULL component and one that is not an instance (readable memory
    // without the instance marker): fmi2Error, nothing logged (no logger).
    let mut not_an_instance = [0u64; 16];
    for c in [null_mut(), not_an_instance.as_mut_ptr().cast::<c_void>()] {
        // SAFETY: the FMU must refuse these components without touching anything else.
        unsafe {
            assert_eq!((api.SetDebugLogging)(c, 1, 0, null()), ERROR);
            assert_eq!((api.SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
            for f in [api.EnterInitializationMode, api.ExitInitializationMode, api.Terminate, api.Reset, api.CancelStep] {
                assert_eq!(f(c), ERROR);
            }
            assert_eq!((api.GetReal)(c, vr.as_ptr(), 1, &mut real), ERROR);
            assert_eq!((api.SetReal)(c, vr.as_ptr(), 1, &real), ERROR);
            assert_eq!((api.GetInteger)(c, vr.as_ptr(), 1, &mut int), ERROR);
            assert_eq!((api.GetBoolean)(c, vr.as_ptr(), 1, &mut int), ERROR);
            assert_eq!((api.GetString)(c, vr.as_ptr(), 1, &mut string), ERROR);
            assert_eq!((api.SetInteger)(c, vr.as_ptr(), 1, &int), ERROR);
            assert_eq!((api.SetBoolean)(c, vr.as_ptr(), 1, &int), ERROR);
            assert_eq!((api.SetString)(c, vr.as_ptr(), 1, &string), ERROR);
            assert_eq!((api.GetFMUstate)(c, &mut slot), ERROR);
            assert_eq!((api.SetFMUstate)(c, slot), ERROR);
            assert_eq!((api.FreeFMUstate)(c, &mut slot), ERROR);
            assert_eq!((api.SerializedFMUstateSize)(c, slot, &mut size), ERROR);
            assert_eq!((api.SerializeFMUstate)(c, slot, null_mut(), 0), ERROR);
            assert_eq!((api.DeSerializeFMUstate)(c, null(), 0, &mut slot), ERROR);
            assert_eq!((api.GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()), ERROR);
            assert_eq!((api.SetRealInputDerivatives)(c, null(), 0, null(), null()), ERROR);
            assert_eq!((api.GetRealOutputDerivatives)(c, null(), 0, null(), null_mut()), ERROR);
            assert_eq!((api.DoStep)(c, 0.0, H, 0), ERROR);
            assert_eq!((api.GetStatus)(c, DO_STEP_STATUS, &mut status), ERROR);
            assert_eq!((api.GetRealStatus)(c, LAST_SUCCESSFUL_TIME, &mut real), ERROR);
            assert_eq!((api.GetIntegerStatus)(c, 0, &mut int), ERROR);
            assert_eq!((api.GetBooleanStatus)(c, TERMINATED, &mut int), ERROR);
            assert_eq!((api.GetStringStatus)(c, PENDING_STATUS, &mut string), ERROR);
            (api.FreeInstance)(c);
        }
    }
    assert!(not_an_instance.iter().all(|w| *w == 0), "a foreign pointer is not written to");

    // NULL arrays with a non-zero length, NULL out-pointers: fmi2Error with the argument named.
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "nulls");
    s.init(&[], None);
    let c = s.c;
    let check = |status: Status, parts: &[&str]| {
        assert_eq!(status, ERROR, "{parts:?}");
        s.log.expect_last(ERROR, parts);
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
    };
    // SAFETY: NULL pointers where the FMU must refuse them.
    unsafe {
        check((api.GetReal)(c, null(), 1, &mut real), &["fmi2GetReal", "vr[]", "NULL"]);
        check((api.GetReal)(c, vr.as_ptr(), 1, null_mut()), &["fmi2GetReal", "value[]", "NULL"]);
        check((api.SetReal)(c, vr.as_ptr(), 1, null()), &["fmi2SetReal", "value[]"]);
        check((api.GetInteger)(c, null(), 2, &mut int), &["fmi2GetInteger", "vr[]"]);
        check((api.GetBoolean)(c, vr.as_ptr(), 1, null_mut()), &["fmi2GetBoolean", "value[]"]);
        check((api.GetString)(c, null(), 1, &mut string), &["fmi2GetString", "vr[]"]);
        check((api.SetString)(c, vr.as_ptr(), 1, null()), &["fmi2SetString", "value[]"]);
        check((api.GetFMUstate)(c, null_mut()), &["fmi2GetFMUstate", "FMUstate", "NULL"]);
        check((api.SetFMUstate)(c, null_mut()), &["fmi2SetFMUstate", "NULL"]);
        check((api.FreeFMUstate)(c, null_mut()), &["fmi2FreeFMUstate", "FMUstate", "NULL"]);
        check((api.SerializedFMUstateSize)(c, null_mut(), &mut size), &["fmi2SerializedFMUstateSize", "NULL"]);
        check((api.DeSerializeFMUstate)(c, null(), 10, &mut slot), &["fmi2DeSerializeFMUstate", "serializedState[]"]);
        check((api.GetRealStatus)(c, LAST_SUCCESSFUL_TIME, null_mut()), &["fmi2GetRealStatus", "value", "NULL"]);
        check((api.GetBooleanStatus)(c, TERMINATED, null_mut()), &["fmi2GetBooleanStatus", "value"]);
        check((api.SetDebugLogging)(c, 1, 2, null()), &["fmi2SetDebugLogging", "categories[]"]);
        let cats = [c"logEvents".as_ptr(), null()];
        check((api.SetDebugLogging)(c, 1, 2, cats.as_ptr()), &["fmi2SetDebugLogging", "categories[1]"]);
        // A state pointer that is not a state.
        let mut fake = [0u64; 16];
        let fake_state = fake.as_mut_ptr().cast::<c_void>();
        check((api.SetFMUstate)(c, fake_state), &["fmi2SetFMUstate", "does not point to a state made by this FMU"]);
        let mut slot_with_fake = fake_state;
        check((api.FreeFMUstate)(c, &mut slot_with_fake), &["fmi2FreeFMUstate", "does not point to a state"]);
        assert_eq!(slot_with_fake, fake_state, "a refused state is left alone");
        check((api.GetFMUstate)(c, &mut slot_with_fake), &["fmi2GetFMUstate", "does not point to a state"]);
        assert!(fake.iter().all(|w| *w == 0));
    }
    assert!(slot.is_null());
    // fmi2FreeInstance(NULL) is a no-op.
    // SAFETY: NULL is allowed.
    unsafe { (api.FreeInstance)(null_mut()) };
    s.log.assert_formats();
}

// ---------------------------------------------------------------------------
// Instantiation
// ---------------------------------------------------------------------------

/// Instantiates with `change` applied to the default arguments and expects
/// NULL with a logged reason containing `parts`.
fn refused(fmu: &Fmu, change: impl FnOnce(&mut Args), parts: &[&str]) {
    let mut args = Args::new(fmu);
    change(&mut args);
    let log = match instantiate(&args) {
        Ok(_) => panic!("instantiation should fail with {parts:?}"),
        Err(log) => log,
    };
    let m = log.last().unwrap_or_else(|| panic!("no reason logged; expected {parts:?}"));
    assert_eq!((m.status, m.format.as_str(), m.category.as_str()), (ERROR, "%s", "logStatusError"));
    assert!(m.text.starts_with("fmi2Instantiate: "), "{}", m.text);
    for p in parts {
        assert!(m.text.contains(p), "{:?} lacks {p:?}", m.text);
    }
}

#[test]
fn instantiation_refusals_give_null_and_a_reason() {
    let fmu = Fmu::new("wickens-three-axle");
    let resources = fmu.resources().display().to_string();
    refused(
        &fmu,
        |a| a.guid = Some("{00000000-0000-0000-0000-000000000000}".into()),
        &["fmuGUID {00000000-0000-0000-0000-000000000000} does not match", &fmu.guid, &resources],
    );
    refused(&fmu, |a| a.fmu_type = MODEL_EXCHANGE, &["co-simulation only", "fmi2ModelExchange"]);
    refused(&fmu, |a| a.fmu_type = 7, &["fmuType = 7"]);
    refused(&fmu, |a| a.guid = None, &["fmuGUID is NULL"]);
    refused(&fmu, |a| a.uri = None, &["fmuResourceLocation is NULL"]);
    refused(&fmu, |a| a.name = None, &["instanceName is NULL"]);
    // Bad URIs.
    refused(&fmu, |a| a.uri = Some("http://example.com/fmu/resources".into()), &["scheme 'http'", "only file:"]);
    refused(&fmu, |a| a.uri = Some("file://server/share/resources".into()), &["host 'server'"]);
    refused(&fmu, |a| a.uri = Some("/tmp/not/a/uri".into()), &["is not a URI"]);
    refused(&fmu, |a| a.uri = Some("file:///tmp/bad%zzescape".into()), &["percent-escape"]);
    refused(&fmu, |a| a.uri = Some("file:relative/resources".into()), &["no absolute path"]);

    // A folder without vehicle.toml (fmpy passes the folder even when it does not exist).
    let empty = Fmu::with_resource("empty", None, fmu.desc.clone());
    let file = empty.resources().join("vehicle.toml").display().to_string();
    refused(&fmu, |a| a.uri = Some(empty.uri()), &["cannot read the vehicle description", &file, "No such file"]);
    // A corrupt vehicle.toml: the file and the parse error are named.
    let corrupt = Fmu::with_resource("corrupt", Some("name = \"x\"\nspeed = [unclosed\n"), fmu.desc.clone());
    let file = corrupt.resources().join("vehicle.toml").display().to_string();
    refused(&fmu, |a| a.uri = Some(corrupt.uri()), &["invalid vehicle description", &file, "line 2"]);
    // A valid TOML file that is not a valid vehicle.
    let mut bad_desc = fmu.desc.clone();
    bad_desc.set("m", -5.0).unwrap();
    let bad = Fmu::with_resource("bad-vehicle", Some(&bad_desc.to_toml()), bad_desc.clone());
    refused(
        &fmu,
        |a| {
            a.uri = Some(bad.uri());
            a.guid = Some(bad.guid.clone());
        },
        &["invalid vehicle description", "vehicle.toml"],
    );
    // Without a logger, or without any callbacks, a refusal is still NULL and does not crash.
    for (logger, callbacks) in [(false, true), (false, false)] {
        let mut args = Args::new(&fmu);
        args.guid = Some("{wrong}".into());
        (args.logger, args.callbacks) = (logger, callbacks);
        assert!(instantiate(&args).is_err());
    }
}

#[test]
fn resource_locations_in_every_usual_form() {
    let fmu = Fmu::new("wickens-three-axle");
    let path = fmu.resources().display().to_string();
    assert!(path.contains(' ') && path.contains('%'), "the test folder has a space and a %: {path}");
    let forms = [
        fmu.uri(),                                 // file:///…%20… (fmpy)
        format!("file:{}", percent_encode(&path)), // file:/…
        format!("file://localhost{}", percent_encode(&path)),
        format!("FILE://LOCALHOST{}/", percent_encode(&path)),
        format!("file://{}", path.replace('%', "%25")), // literal spaces
    ];
    for uri in &forms {
        let mut args = Args::new(&fmu);
        (args.uri, args.logging_on) = (Some(uri.clone()), true);
        let s = instantiate(&args).unwrap_or_else(|log| panic!("{uri}: {log:?}"));
        let m = s.log.expect_last(OK, &["fmi2Instantiate", "wickens-three-axle", &fmu.guid]);
        assert_eq!(m.category, "logEvents");
    }
    // Instantiating without a logger or without callbacks works, silently.
    for (logger, callbacks) in [(false, true), (false, false)] {
        let mut args = Args::new(&fmu);
        (args.logger, args.callbacks, args.logging_on) = (logger, callbacks, true);
        let s = instantiate(&args).expect("instantiates");
        assert_eq!(s.do_step(0.0, H), ERROR, "errors without a logger must not crash");
        assert!(s.log.all().is_empty());
    }
}

// ---------------------------------------------------------------------------
// Stepping
// ---------------------------------------------------------------------------

#[test]
fn bad_steps_are_refused() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "steps");
    let again = |stop: Option<f64>| {
        assert_eq!(s.reset(), OK);
        s.init(&[], stop);
    };
    again(None);
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(s.do_step(0.0, h), ERROR, "h = {h}");
        s.log.expect_last(ERROR, &["fmi2DoStep", "communicationStepSize", "must be a finite number > 0"]);
        again(None);
    }
    // Not starting at the current time (a gap, a step back, NaN).
    assert_eq!(s.do_step(0.0, H), OK);
    for t in [0.0, 2e-3, f64::NAN] {
        assert_eq!(s.do_step(t, H), ERROR, "t = {t}");
        s.log.expect_last(ERROR, &["currentCommunicationPoint", "is not the FMU's current time 0.001 s"]);
        again(None);
        assert_eq!(s.do_step(0.0, H), OK);
    }
    // Within the slack (1e-9 relative), the model's own time is used.
    assert_eq!(s.do_step(1e-3 + 1e-13, H), OK);
    assert_eq!(s.real_status(LAST_SUCCESSFUL_TIME), (OK, 2e-3));
    // Past the stop time.
    again(Some(0.01));
    for k in 0..10 {
        assert_eq!(s.do_step(k as f64 * H, H), OK, "step {k}");
    }
    let t = s.real_status(LAST_SUCCESSFUL_TIME).1;
    assert_eq!(s.do_step(t, H), ERROR);
    s.log.expect_last(ERROR, &["fmi2DoStep", "past the stop time 0.01 s"]);
    again(Some(0.01));
    assert_eq!(s.do_step(0.0, 0.02), ERROR);
    s.log.expect_last(ERROR, &["past the stop time"]);
    // A stop time before the start time.
    assert_eq!(s.reset(), OK);
    assert_eq!(s.setup(None, 1.0, Some(0.5)), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetupExperiment", "stopTime = 0.5 s", "startTime = 1 s"]);
    assert_eq!(s.reset(), OK);
    assert_eq!(s.setup(Some(-1.0), 0.0, None), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetupExperiment", "tolerance"]);
    // A start time other than 0: steps start there.
    assert_eq!(s.reset(), OK);
    assert_eq!(s.setup(Some(1e-8), 5.0, Some(6.0)), OK);
    assert_eq!((s.enter(), s.exit()), (OK, OK));
    assert_eq!(s.do_step(0.0, H), ERROR);
    s.log.expect_last(ERROR, &["is not the FMU's current time 5 s"]);
    s.log.assert_formats();
}

/// A diverging vehicle: the step on which it leaves the model's validity
/// returns fmi2Discard with the reason, the slave is in stepFailed and says
/// it has terminated (fmpy would otherwise repeat the step forever).
#[test]
fn a_diverging_vehicle_ends_with_discard_and_terminated() {
    let fmu = Fmu::new("wickens-wheelset");
    let s = Slave::new(&fmu, "diverge");
    let y = fmu.vr("wheelset[1].y");
    s.init(&[(fmu.vr("V"), 120.0), (fmu.vr("wheelset[1].y_start"), 0.005)], None);
    let mut t = 0.0;
    let status = loop {
        let st = s.do_step(t, H);
        if st != OK || t > 5.0 {
            break st;
        }
        t += H;
    };
    assert_eq!(status, DISCARD, "the vehicle diverges at 120 m/s");
    let m = s.log.expect_last(DISCARD, &["fmi2DoStep", "the simulation cannot go on", "wheelset[1].y", "exceeds", "fmi2Terminated"]);
    assert_eq!(m.category, "logStatusError");
    assert_eq!(s.boolean_status(TERMINATED), (OK, 1));
    assert_eq!(s.real_status(LAST_SUCCESSFUL_TIME), (OK, t), "the last successful time is where the failed step began");
    // stepFailed: outputs readable (those of the last good step), no more steps.
    let last = s.reals(&[y])[0];
    assert!(last.abs() < 0.1 && last.abs() > 0.01, "{last}");
    assert_eq!(s.do_step(t, H), ERROR);
    s.log.expect_last(ERROR, &["fmi2DoStep", "not allowed in state stepFailed"]);
    // Terminate is allowed from stepFailed.
    assert_eq!(s.reset(), OK);
    s.init(&[(fmu.vr("V"), 120.0), (fmu.vr("wheelset[1].y_start"), 0.005)], None);
    let mut t = 0.0;
    while s.do_step(t, H) == OK {
        t += H;
    }
    let mut failed: FmuState = null_mut();
    assert_eq!(s.get_state(&mut failed), OK, "a state can be saved in stepFailed");
    assert_eq!(s.terminate(), OK);
    // Restoring a state saved in stepFailed restores "terminated" too.
    assert_eq!(s.set_state(failed), OK);
    assert_eq!(s.boolean_status(TERMINATED), (OK, 1));
    assert_eq!(s.do_step(t, H), ERROR);
    assert_eq!(s.free_state(&mut failed), OK);
    // A reset clears it.
    assert_eq!(s.reset(), OK);
    s.init(&[], None);
    assert_eq!(s.boolean_status(TERMINATED), (OK, 0));
    s.log.assert_formats();
}

#[test]
fn status_kinds_that_cannot_be_reported_give_discard() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "status");
    let api = s.api;
    let (mut status, mut int, mut real, mut string) = (0 as c_int, 0 as c_int, 0.0, null::<c_char>());
    // Not before the first step can be made.
    assert_eq!(s.boolean_status(TERMINATED).0, ERROR);
    s.log.expect_last(ERROR, &["fmi2GetBooleanStatus", "not allowed in state instantiated"]);
    assert_eq!(s.reset(), OK);
    s.init(&[], None);
    // SAFETY: valid out pointers.
    unsafe {
        assert_eq!((api.GetStatus)(s.c, DO_STEP_STATUS, &mut status), DISCARD);
        s.log.expect_last(DISCARD, &["fmi2GetStatus", "fmi2DoStepStatus", "never returns fmi2Pending"]);
        assert_eq!((api.GetStringStatus)(s.c, PENDING_STATUS, &mut string), DISCARD);
        s.log.expect_last(DISCARD, &["fmi2GetStringStatus", "fmi2PendingStatus"]);
        assert_eq!((api.GetIntegerStatus)(s.c, TERMINATED, &mut int), DISCARD);
        s.log.expect_last(DISCARD, &["fmi2Terminated is reported by fmi2GetBooleanStatus"]);
        assert_eq!((api.GetRealStatus)(s.c, TERMINATED, &mut real), DISCARD);
        assert_eq!((api.GetBooleanStatus)(s.c, LAST_SUCCESSFUL_TIME, &mut int), DISCARD);
        s.log.expect_last(DISCARD, &["fmi2LastSuccessfulTime is reported by fmi2GetRealStatus"]);
        assert_eq!((api.GetStatus)(s.c, LAST_SUCCESSFUL_TIME, &mut status), DISCARD);
        // Discard from a status query changes nothing: stepping goes on.
        assert_eq!(s.do_step(0.0, H), OK);
        // A number that is no status kind is an error.
        assert_eq!((api.GetStatus)(s.c, 42, &mut status), ERROR);
        s.log.expect_last(ERROR, &["fmi2GetStatus", "status kind 42"]);
    }
    s.log.assert_formats();
}

#[test]
fn unsupported_capabilities_say_so() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = Slave::new(&fmu, "unsupported");
    let api = s.api;
    let vr = [fmu.vr("wheelset[1].y")];
    let (mut out, order, input) = ([0.0], [1 as c_int], [0.0]);
    let out = out.as_mut_ptr();
    // SAFETY: valid arrays of one element.
    unsafe {
        let calls: [(&str, &str, &dyn Fn() -> Status); 4] = [
            ("fmi2GetDirectionalDerivative", "providesDirectionalDerivative = false", &|| {
                (api.GetDirectionalDerivative)(s.c, vr.as_ptr(), 1, vr.as_ptr(), 1, input.as_ptr(), out)
            }),
            ("fmi2SetRealInputDerivatives", "canInterpolateInputs = false", &|| {
                (api.SetRealInputDerivatives)(s.c, vr.as_ptr(), 1, order.as_ptr(), input.as_ptr())
            }),
            ("fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder = 0", &|| {
                (api.GetRealOutputDerivatives)(s.c, vr.as_ptr(), 1, order.as_ptr(), out)
            }),
            ("fmi2CancelStep", "canRunAsynchronuously = false", &|| (api.CancelStep)(s.c)),
        ];
        for (name, flag, call) in calls {
            s.init(&[], None);
            assert_eq!(call(), ERROR, "{name}");
            s.log.expect_last(ERROR, &[name, "not supported by this FMU", flag]);
            assert_eq!(s.reset(), OK);
        }
    }
    s.log.assert_formats();
}

// ---------------------------------------------------------------------------
// Serialised states
// ---------------------------------------------------------------------------

#[test]
fn damaged_or_foreign_blobs_are_refused_with_the_reason() {
    let fmu = Fmu::new("wickens-three-axle");
    let other = Fmu::new("wickens-wheelset");
    let s = Slave::new(&fmu, "blobs");
    s.init(&[], None);
    let mut state: FmuState = null_mut();
    assert_eq!(s.get_state(&mut state), OK);
    let blob = s.serialize(state);
    let again = || {
        assert_eq!(s.reset(), OK);
        s.init(&[], None);
    };
    let check = |bytes: &[u8], parts: &[&str]| {
        let mut slot: FmuState = null_mut();
        assert_eq!(s.deserialize(bytes, &mut slot), ERROR, "{parts:?}");
        assert!(slot.is_null(), "nothing is allocated for a refused blob");
        s.log.expect_last(ERROR, &[&["fmi2DeSerializeFMUstate"], parts].concat());
        again();
    };
    check(b"", &["not a railfmu FMU state"]);
    check(b"definitely not a state", &["not a railfmu FMU state", "bad marker"]);
    check(&blob[..blob.len() - 1], &["bytes"]);
    check(&blob[..30], &["bytes"]);
    check(&[blob.as_slice(), &[0]].concat(), &["bytes"]);
    let mut v = blob.clone();
    v[8] = 99;
    check(&v, &["format version 99", "reads version 1"]);
    let mut f = blob.clone();
    f[12] = 6; // the error state cannot be saved
    check(&f, &["invalid FMI state code 6"]);
    // The simulation's own part is checked by the simulation (its marker here).
    let mut m = blob.clone();
    let n = m.len();
    let sim_start = n - railfmu::simulation::Simulation::new(fmu.desc.clone()).unwrap().state().to_bytes().len();
    m[sim_start] = b'X';
    check(&m, &["not a railfmu state"]);
    // A blob of another FMU (another vehicle): the GUIDs are named.
    let o = Slave::new(&other, "other");
    o.init(&[], None);
    let mut other_state: FmuState = null_mut();
    assert_eq!(o.get_state(&mut other_state), OK);
    let other_blob = o.serialize(other_state);
    check(&other_blob, &["belongs to the FMU with GUID", &other.guid, &fmu.guid]);
    // ... and its in-memory state handle.
    assert_eq!(s.set_state(other_state), ERROR);
    s.log.expect_last(ERROR, &["fmi2SetFMUstate", "belongs to the FMU with GUID", &other.guid]);
    again();
    // A buffer too small.
    let mut small = vec![0u8; blob.len() - 1];
    // SAFETY: a buffer of the size given.
    let st = unsafe { (s.api.SerializeFMUstate)(s.c, state, small.as_mut_ptr().cast(), small.len()) };
    assert_eq!(st, ERROR);
    s.log.expect_last(
        ERROR,
        &["fmi2SerializeFMUstate", &format!("the buffer has {} bytes, the state needs {}", blob.len() - 1, blob.len())],
    );
    again();
    // The intact blob still works after all this.
    let mut good: FmuState = null_mut();
    assert_eq!(s.deserialize(&blob, &mut good), OK);
    assert_eq!(s.set_state(good), OK);
    for mut st in [state, good] {
        assert_eq!(s.free_state(&mut st), OK);
    }
    assert_eq!(o.free_state(&mut other_state), OK);
    s.log.assert_formats();
}

/// A state saved by one instance restores in another instance of the same
/// FMU (it is the same vehicle); it does not crash either way.
#[test]
fn a_state_of_another_instance_of_the_same_fmu_restores() {
    let fmu = Fmu::new("wickens-three-axle");
    let (a, b) = (Slave::new(&fmu, "a"), Slave::new(&fmu, "b"));
    let y = fmu.vr("wheelset[1].y");
    a.init(&[(fmu.vr("wheelset[1].y_start"), 0.003)], None);
    b.init(&[], None);
    a.run(0.0, H, 100, &[y]);
    let mut st: FmuState = null_mut();
    assert_eq!(a.get_state(&mut st), OK);
    assert_eq!(b.set_state(st), OK);
    assert_eq!(bits(&b.reals(&[y])), bits(&a.reals(&[y])));
    assert_same_run(&b.run(0.1, H, 100, &[y]), &a.run(0.1, H, 100, &[y]), "two instances from one state");
    // Freed through the other instance: fine too (one allocator).
    assert_eq!(b.free_state(&mut st), OK);
    assert!(st.is_null());
}

// ---------------------------------------------------------------------------
// Logging
// ---------------------------------------------------------------------------

#[test]
fn log_categories_are_honoured() {
    let fmu = Fmu::new("wickens-three-axle");
    // Logging off at instantiation: successful calls are silent, errors are not.
    let s = Slave::new(&fmu, "quiet");
    s.init(&[], None);
    s.run(0.0, H, 5, &[fmu.vr("wheelset[1].y")]);
    assert!(s.log.all().is_empty(), "{:?}", s.log.all());
    assert_eq!(s.do_step(0.0, H), ERROR);
    assert_eq!(s.log.take().len(), 1);
    assert_eq!(s.reset(), OK);

    // logEvents only: state changes, no call trace.
    assert_eq!(s.set_debug_logging(true, &["logEvents"]), OK);
    s.init(&[], None);
    let events = s.log.take();
    assert!(events.iter().all(|m| m.category == "logEvents" && m.status == OK), "{events:?}");
    let texts: Vec<&str> = events.iter().map(|m| m.text.as_str()).collect();
    assert!(texts.iter().any(|t| t.starts_with("fmi2EnterInitializationMode")), "{texts:?}");
    assert!(texts.iter().any(|t| t.starts_with("fmi2ExitInitializationMode")), "{texts:?}");
    assert_eq!(s.do_step(0.0, H), OK);
    assert!(s.log.take().is_empty(), "no events in a plain step");

    // logAll: every call.
    assert_eq!(s.set_debug_logging(true, &["logAll"]), OK);
    assert_eq!(s.do_step(H, H), OK);
    let all = s.log.take();
    assert!(all.iter().any(|m| m.category == "logCalls" && m.text.contains("fmi2DoStep")), "{all:?}");
    // Off again, by name and all at once (no categories).
    assert_eq!(s.set_debug_logging(false, &["logAll", "logEvents"]), OK);
    s.log.take();
    assert_eq!(s.do_step(2.0 * H, H), OK);
    assert!(s.log.take().is_empty());
    assert_eq!(s.set_debug_logging(true, &[]), OK);
    assert_eq!(s.do_step(3.0 * H, H), OK);
    assert!(!s.log.take().is_empty());
    assert_eq!(s.set_debug_logging(false, &[]), OK);
    s.log.take(); // the trace of that very call
    assert_eq!(s.do_step(4.0 * H, H), OK);
    assert!(s.log.take().is_empty());
    // logStatusError cannot silence errors.
    assert_eq!(s.set_debug_logging(false, &["logStatusError"]), OK);
    assert_eq!(s.do_step(0.0, H), ERROR);
    assert_eq!(s.log.take().len(), 1);
    assert_eq!(s.reset(), OK);

    // An unknown category is an error that names it and the known ones.
    assert_eq!(s.set_debug_logging(true, &["logEvents", "logEverything"]), ERROR);
    s.log.expect_last(
        ERROR,
        &["fmi2SetDebugLogging", "unknown log category 'logEverything'", "logStatusError, logStatusWarning, logEvents, logCalls, logAll"],
    );
    s.log.assert_formats();
}

/// Messages carrying a `%` (the test folder's name has one) arrive intact:
/// they are passed as the argument of "%s", never as the format.
#[test]
fn percent_signs_in_messages_arrive_intact() {
    let fmu = Fmu::new("wickens-three-axle");
    let mut args = Args::new(&fmu);
    args.logging_on = true;
    args.name = Some("100% %s %n".into());
    let s = instantiate(&args).unwrap();
    let m = s.log.expect_last(OK, &["100% "]);
    assert_eq!(m.instance, "100% %s %n");
    s.log.assert_formats();
}

// ---------------------------------------------------------------------------
// Several instances
// ---------------------------------------------------------------------------

fn run_alone(fmu: &Fmu, kyd: f64, steps: usize) -> Vec<Vec<u64>> {
    let s = Slave::new(fmu, "alone");
    s.init(&[(fmu.vr("kyd"), kyd), (fmu.vr("wheelset[1].y_start"), 0.003)], None);
    s.run(0.0, H, steps, &[fmu.vr("wheelset[1].y"), fmu.vr("body.psi")])
}

#[test]
fn two_instances_side_by_side_do_not_interfere() {
    let fmu = Fmu::new("wickens-three-axle");
    let outs = [fmu.vr("wheelset[1].y"), fmu.vr("body.psi")];
    let (a, b) = (Slave::new(&fmu, "a"), Slave::new(&fmu, "b"));
    a.init(&[(fmu.vr("kyd"), 0.7e6), (fmu.vr("wheelset[1].y_start"), 0.003)], None);
    b.init(&[(fmu.vr("kyd"), 0.1e6), (fmu.vr("wheelset[1].y_start"), 0.003)], None);
    let (mut ra, mut rb) = (Vec::new(), Vec::new());
    for k in 0..1000 {
        let t = k as f64 * H;
        assert_eq!((a.do_step(t, H), b.do_step(t, H)), (OK, OK));
        ra.push(bits(&a.reals(&outs)));
        rb.push(bits(&b.reals(&outs)));
    }
    assert_ne!(ra.last(), rb.last(), "different parameters, different results");
    assert_same_run(&ra, &run_alone(&fmu, 0.7e6, 1000), "instance a against a run alone");
    assert_same_run(&rb, &run_alone(&fmu, 0.1e6, 1000), "instance b against a run alone");
    // An error in one leaves the other untouched.
    assert_eq!(a.do_step(0.0, H), ERROR);
    assert_eq!(b.do_step(1.0, H), OK);
    assert!(b.log.all().iter().all(|m| m.status == OK));
    assert_eq!(a.log.all().last().unwrap().instance, "a");
}

/// Several instances stepped at once on their own threads (as ecospy does)
/// give the same results as runs alone.
#[test]
fn instances_on_parallel_threads_do_not_interfere() {
    let fmu = Fmu::new("wickens-three-axle");
    let kyds = [0.7e6, 0.1e6, 0.3e6, 1.0e6];
    let expected: Vec<_> = kyds.iter().map(|&k| run_alone(&fmu, k, 500)).collect();
    let got: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = kyds
            .iter()
            .map(|&k| {
                let s = Slave::new(&fmu, &format!("thread {k}"));
                let fmu = &fmu;
                scope.spawn(move || {
                    s.init(&[(fmu.vr("kyd"), k), (fmu.vr("wheelset[1].y_start"), 0.003)], None);
                    s.run(0.0, H, 500, &[fmu.vr("wheelset[1].y"), fmu.vr("body.psi")])
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, (g, e)) in got.iter().zip(&expected).enumerate() {
        assert_same_run(g, e, &format!("thread {k}"));
    }
}
