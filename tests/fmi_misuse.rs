//! The misuse matrix: every FMI 2.0 co-simulation function called in every
//! reachable state of the slave, through the release cdylib, plus bad
//! arguments. The expected outcome of each (function × state) cell is DATA
//! (`TABLE`), written from the FMI 2.0 standard's "table of allowed calls"
//! for co-simulation (§4.2.4), not from the implementation. Where this FMU
//! deliberately reads the standard differently the cell is listed in
//! `DEVIATIONS` with the implementation's answer, so that the difference is
//! visible (and the test fails when either side changes).
//!
//! Run: `cargo build --release && cargo test --release --test fmi_misuse`.

#[path = "fmi_common/mod.rs"]
mod fmi_common;

use fmi_common::*;
use std::ffi::{CStr, c_char, c_int};
use std::ptr::{null, null_mut};

const H: f64 = 1e-3;

/// The states a slave of this FMU can be in (stepInProgress/stepCanceled
/// need asynchronous steps, fatal is never returned: unreachable).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Inst,
    Init,
    StepC,
    StepF,
    Term,
    Err,
}
use St::*;
const STATES: [St; 6] = [Inst, Init, StepC, StepF, Term, Err];

impl St {
    fn name(self) -> &'static str {
        match self {
            Inst => "instantiated",
            Init => "initializationMode",
            StepC => "stepComplete",
            StepF => "stepFailed",
            Term => "terminated",
            Err => "error",
        }
    }
}

/// What a call with valid arguments returns where the standard allows it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Allowed {
    /// fmi2OK.
    Ok,
    /// fmi2Discard (a status kind that this slave cannot report).
    Discard,
    /// fmi2Error: the capability is declared false in modelDescription.xml.
    Unsupported,
    /// No instance argument: callable in any state, returns a value (not a status).
    NoInstance,
}

/// One row of the standard's table: the function, `x` where the standard
/// allows the call (columns: instantiated, initializationMode, stepComplete,
/// stepFailed, terminated, error) and what an allowed call returns.
/// Outside the `x` columns the expected status is fmi2Error with a logged
/// reason naming the function and the state.
struct Row {
    func: &'static str,
    allowed: [bool; 6],
    ret: Allowed,
}

const X: bool = true;
const O: bool = false;

#[rustfmt::skip]
const TABLE: [Row; 34] = [
    //                                      Inst Init StpC StpF Term Err
    Row { func: "fmi2GetTypesPlatform",          allowed: [X, X, X, X, X, X], ret: Allowed::NoInstance },
    Row { func: "fmi2GetVersion",                allowed: [X, X, X, X, X, X], ret: Allowed::NoInstance },
    Row { func: "fmi2SetDebugLogging",           allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2Instantiate",               allowed: [X, X, X, X, X, X], ret: Allowed::NoInstance },
    Row { func: "fmi2FreeInstance",              allowed: [X, X, X, X, X, X], ret: Allowed::NoInstance },
    Row { func: "fmi2SetupExperiment",           allowed: [X, O, O, O, O, O], ret: Allowed::Ok },
    Row { func: "fmi2EnterInitializationMode",   allowed: [X, O, O, O, O, O], ret: Allowed::Ok },
    Row { func: "fmi2ExitInitializationMode",    allowed: [O, X, O, O, O, O], ret: Allowed::Ok },
    Row { func: "fmi2Terminate",                 allowed: [O, O, X, X, O, O], ret: Allowed::Ok },
    Row { func: "fmi2Reset",                     allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2GetReal",                   allowed: [O, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2GetInteger",                allowed: [O, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2GetBoolean",                allowed: [O, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2GetString",                 allowed: [O, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2SetReal",                   allowed: [X, X, X, O, O, O], ret: Allowed::Ok },
    Row { func: "fmi2SetInteger",                allowed: [X, X, X, O, O, O], ret: Allowed::Ok },
    Row { func: "fmi2SetBoolean",                allowed: [X, X, X, O, O, O], ret: Allowed::Ok },
    Row { func: "fmi2SetString",                 allowed: [X, X, X, O, O, O], ret: Allowed::Ok },
    Row { func: "fmi2GetFMUstate",               allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2SetFMUstate",               allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2FreeFMUstate",              allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2SerializedFMUstateSize",    allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2SerializeFMUstate",         allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2DeSerializeFMUstate",       allowed: [X, X, X, X, X, X], ret: Allowed::Ok },
    Row { func: "fmi2GetDirectionalDerivative",  allowed: [O, X, X, X, X, X], ret: Allowed::Unsupported },
    Row { func: "fmi2SetRealInputDerivatives",   allowed: [X, X, X, O, O, O], ret: Allowed::Unsupported },
    Row { func: "fmi2GetRealOutputDerivatives",  allowed: [O, O, X, X, X, X], ret: Allowed::Unsupported },
    Row { func: "fmi2DoStep",                    allowed: [O, O, X, O, O, O], ret: Allowed::Ok },
    // Standard: stepInProgress only, which this synchronous slave never enters.
    Row { func: "fmi2CancelStep",                allowed: [O, O, O, O, O, O], ret: Allowed::Unsupported },
    Row { func: "fmi2GetStatus",                 allowed: [O, O, X, X, X, O], ret: Allowed::Discard },
    Row { func: "fmi2GetRealStatus",             allowed: [O, O, X, X, X, O], ret: Allowed::Ok },
    Row { func: "fmi2GetIntegerStatus",          allowed: [O, O, X, X, X, O], ret: Allowed::Discard },
    Row { func: "fmi2GetBooleanStatus",          allowed: [O, O, X, X, X, O], ret: Allowed::Ok },
    Row { func: "fmi2GetStringStatus",           allowed: [O, O, X, X, X, O], ret: Allowed::Discard },
];

/// Cells where the implementation (src/fmi/machine.rs) departs from the
/// standard's table, with the status it returns and the log text it gives.
/// Each is reported; none is hidden in `TABLE`.
const DEVIATIONS: &[(&str, St, Status, &str)] = &[
    // The standard's row for fmi2GetFMUstate has an x under "error" (as do
    // the Reference FMUs/FMU SDK: MASK_fmi2GetFMUstate = MASK_fmi2FreeInstance);
    // machine.rs CAPTURE leaves the error state out ("its state is suspect").
    ("fmi2GetFMUstate", Err, ERROR, "not allowed in state error"),
];

/// Standard status expected for a call in a state (ignoring deviations).
fn standard_status(row: &Row, st: St) -> Option<Status> {
    let i = STATES.iter().position(|s| *s == st).unwrap();
    if !row.allowed[i] {
        return Some(ERROR);
    }
    match row.ret {
        Allowed::Ok => Some(OK),
        Allowed::Discard => Some(DISCARD),
        Allowed::Unsupported => Some(ERROR),
        Allowed::NoInstance => None,
    }
}

/// wickens-three-axle with the nonlinear model on the coned geometry
/// (`export --nonlinear`), so that it has Boolean outputs, the flange
/// contact flags, and with wheel loads from roll equilibrium (a carried
/// centre of mass 1 m above the rail). A curve of 10 m radius (the largest
/// curvature fmi2SetReal takes) at 30 m/s asks for 90 m/s² of lateral
/// acceleration, about twelve times the g·l/h ≈ 7.4 m/s² at which a wheel
/// lifts, so the next step ends in fmi2Discard: the stepFailed state.
fn nonlinear_fmu() -> Fmu {
    let mut desc = railfmu::vehicle::load("wickens-three-axle").unwrap();
    let mut c = railfmu::vehicle::ContactSpec::coned("shen-hedrick-elkins");
    c.load_height = Some(1.0);
    desc.contact = Some(c);
    let text = desc.to_toml();
    Fmu::with_resource("misuse-nonlinear", Some(&text), desc)
}

/// Saved FMU states, one per reachable state but error (which is reached
/// from stepComplete by a refused call).
struct Fixture {
    fmu: Fmu,
    saved: Vec<(St, FmuState)>,
    blob: Vec<u8>,
    owner: Slave,
    all_real: Vec<Vr>,
    all_boolean: Vec<Vr>,
    t_complete: f64,
}

impl Fixture {
    fn new() -> Fixture {
        let fmu = nonlinear_fmu();
        let s = Slave::new(&fmu, "owner");
        let sim = railfmu::simulation::Simulation::new(fmu.desc.clone()).unwrap();
        let of_type = |t| sim.variables().iter().filter(|v| v.var_type == t).map(|v| v.vr).collect::<Vec<Vr>>();
        let all_real = of_type(railfmu::simulation::VarType::Real);
        let all_boolean = of_type(railfmu::simulation::VarType::Boolean);
        assert_eq!(all_boolean.len(), 6, "a flange flag per wheel");
        let mut saved = Vec::new();
        let mut grab = |s: &Slave, st: St| {
            let mut h: FmuState = null_mut();
            assert_eq!(s.get_state(&mut h), OK, "saving {st:?}");
            saved.push((st, h));
        };
        grab(&s, Inst);
        assert_eq!(s.setup(None, 0.0, None), OK);
        assert_eq!(s.set_real(&[fmu.vr("V")], &[30.0]), OK);
        assert_eq!(s.set_real(&[fmu.vr("wheelset[1].y_start")], &[0.001]), OK);
        assert_eq!(s.enter(), OK);
        grab(&s, Init);
        assert_eq!(s.exit(), OK);
        assert_eq!(s.do_step(0.0, H), OK);
        grab(&s, StepC);
        let mut term: FmuState = null_mut();
        assert_eq!(s.get_state(&mut term), OK);
        let blob = s.serialize(term);
        assert_eq!(s.free_state(&mut term), OK);
        assert_eq!(s.set_real(&[fmu.vr("track.curvature")], &[railfmu::limits::MAX_CURVATURE]), OK);
        assert_eq!(s.do_step(H, H), DISCARD, "a curve of 10 m radius at 30 m/s: {:?}", s.log.all().last());
        s.log.expect_last(DISCARD, &["fmi2DoStep", "the simulation cannot go on"]);
        grab(&s, StepF);
        assert_eq!(s.terminate(), OK);
        grab(&s, Term);
        Fixture { fmu, saved, blob, owner: s, all_real, all_boolean, t_complete: H }
    }

    fn handle(&self, st: St) -> FmuState {
        self.saved.iter().find(|(s, _)| *s == st).unwrap().1
    }

    /// Brings `s` to state `st`.
    fn enter(&self, s: &Slave, st: St) {
        match st {
            Err => {
                assert_eq!(s.set_state(self.handle(StepC)), OK);
                assert_eq!(s.do_step(123.0, H), ERROR, "a step at the wrong time moves to error");
            }
            _ => assert_eq!(s.set_state(self.handle(st)), OK, "restoring {st:?}: {:?}", s.log.all().last()),
        }
        s.log.take();
    }

    /// All Real and Boolean values (a snapshot of the model as the host
    /// sees it), or None where values cannot be read (instantiated).
    fn snapshot(&self, s: &Slave, st: St) -> Option<Vec<u64>> {
        if st == Inst {
            return None;
        }
        let (status, v) = s.get_real(&self.all_real);
        assert_eq!(status, OK, "reading all values in {st:?}: {:?}", s.log.all().last());
        let (status, b) = s.get_boolean(&self.all_boolean);
        assert_eq!(status, OK, "reading all flags in {st:?}: {:?}", s.log.all().last());
        Some(v.iter().map(|x| x.to_bits()).chain(b.iter().map(|&x| x as u64)).collect())
    }
}

impl Drop for Fixture {
    fn drop(&mut self) {
        for (_, mut h) in std::mem::take(&mut self.saved) {
            assert_eq!(self.owner.free_state(&mut h), OK);
        }
    }
}

/// Calls `func` on `s` with valid arguments; the status (or, for the
/// functions without instance, OK when they did their job).
fn call(f: &Fixture, s: &Slave, func: &str) -> Status {
    let api = s.api;
    let c = s.c;
    let y = f.fmu.vr("wheelset[1].y");
    let y0 = f.fmu.vr("track.y0");
    let flag = f.fmu.vr("wheelset[1].right.flange");
    let (mut real, mut int, mut string, mut status) = ([0.0f64], [0 as c_int], [null::<c_char>()], 0 as c_int);
    let t = f.t_complete;
    // SAFETY: valid arguments of the lengths given; `c` is live.
    unsafe {
        match func {
            "fmi2GetTypesPlatform" => {
                assert_eq!(CStr::from_ptr((api.GetTypesPlatform)()).to_str().unwrap(), "default");
                OK
            }
            "fmi2GetVersion" => {
                assert_eq!(CStr::from_ptr((api.GetVersion)()).to_str().unwrap(), "2.0");
                OK
            }
            "fmi2Instantiate" => {
                let other = instantiate(&Args::new(&f.fmu));
                assert!(other.is_ok(), "a second instance while the first is in some state");
                OK
            }
            "fmi2FreeInstance" => unreachable!("handled apart"),
            "fmi2SetDebugLogging" => s.set_debug_logging(true, &["logEvents"]),
            "fmi2SetupExperiment" => s.setup(None, 0.0, None),
            "fmi2EnterInitializationMode" => s.enter(),
            "fmi2ExitInitializationMode" => s.exit(),
            "fmi2Terminate" => s.terminate(),
            "fmi2Reset" => s.reset(),
            "fmi2GetReal" => (api.GetReal)(c, [y].as_ptr(), 1, real.as_mut_ptr()),
            "fmi2GetInteger" => (api.GetInteger)(c, null(), 0, int.as_mut_ptr()),
            "fmi2GetBoolean" => {
                let st = (api.GetBoolean)(c, [flag].as_ptr(), 1, int.as_mut_ptr());
                if st == OK {
                    assert!(int[0] == 0 || int[0] == 1, "fmi2GetBoolean wrote {}", int[0]);
                }
                st
            }
            "fmi2GetString" => (api.GetString)(c, null(), 0, string.as_mut_ptr()),
            "fmi2SetReal" => (api.SetReal)(c, [y0].as_ptr(), 1, [0.0].as_ptr()),
            "fmi2SetInteger" => (api.SetInteger)(c, null(), 0, int.as_ptr()),
            // Every Boolean is an output: the only valid call sets nothing.
            "fmi2SetBoolean" => (api.SetBoolean)(c, null(), 0, int.as_ptr()),
            "fmi2SetString" => (api.SetString)(c, null(), 0, string.as_ptr()),
            "fmi2GetFMUstate" => {
                let mut h: FmuState = null_mut();
                let st = (api.GetFMUstate)(c, &mut h);
                if !h.is_null() {
                    assert_eq!(f.owner.free_state(&mut h), OK);
                }
                st
            }
            "fmi2SetFMUstate" => (api.SetFMUstate)(c, f.handle(StepC)),
            "fmi2FreeFMUstate" => {
                // A handle made beforehand by the owner (deserialised: allowed everywhere).
                let mut h: FmuState = null_mut();
                assert_eq!(f.owner.deserialize(&f.blob, &mut h), OK);
                let st = (api.FreeFMUstate)(c, &mut h);
                if !h.is_null() {
                    assert_eq!(f.owner.free_state(&mut h), OK);
                }
                st
            }
            "fmi2SerializedFMUstateSize" => {
                let mut size = 0usize;
                (api.SerializedFMUstateSize)(c, f.handle(StepC), &mut size)
            }
            "fmi2SerializeFMUstate" => {
                let mut buf = vec![0u8; f.blob.len() + 64];
                (api.SerializeFMUstate)(c, f.handle(StepC), buf.as_mut_ptr().cast(), buf.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let mut h: FmuState = null_mut();
                let st = (api.DeSerializeFMUstate)(c, f.blob.as_ptr().cast(), f.blob.len(), &mut h);
                if !h.is_null() {
                    assert_eq!(f.owner.free_state(&mut h), OK);
                }
                st
            }
            "fmi2GetDirectionalDerivative" => {
                (api.GetDirectionalDerivative)(c, [y].as_ptr(), 1, [y0].as_ptr(), 1, [1.0].as_ptr(), real.as_mut_ptr())
            }
            "fmi2SetRealInputDerivatives" => (api.SetRealInputDerivatives)(c, [y0].as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr()),
            "fmi2GetRealOutputDerivatives" => (api.GetRealOutputDerivatives)(c, [y].as_ptr(), 1, [1].as_ptr(), real.as_mut_ptr()),
            "fmi2DoStep" => s.do_step(t, H),
            "fmi2CancelStep" => (api.CancelStep)(c),
            "fmi2GetStatus" => (api.GetStatus)(c, DO_STEP_STATUS, &mut status),
            "fmi2GetRealStatus" => (api.GetRealStatus)(c, LAST_SUCCESSFUL_TIME, real.as_mut_ptr()),
            "fmi2GetIntegerStatus" => (api.GetIntegerStatus)(c, DO_STEP_STATUS, int.as_mut_ptr()),
            "fmi2GetBooleanStatus" => (api.GetBooleanStatus)(c, TERMINATED, int.as_mut_ptr()),
            "fmi2GetStringStatus" => (api.GetStringStatus)(c, PENDING_STATUS, string.as_mut_ptr()),
            other => panic!("no call for {other}"),
        }
    }
}

#[test]
fn the_table_names_every_function_once() {
    let mut names: Vec<&str> = TABLE.iter().map(|r| r.func).collect();
    names.sort_unstable();
    let mut expected = FUNCTIONS.to_vec();
    expected.sort_unstable();
    assert_eq!(names, expected);
}

/// Every function × every reachable state, against `TABLE` (and the listed
/// `DEVIATIONS`): the status, the logged reason, no crash, and for a
/// refused call, the values of every Real and Boolean variable unchanged.
/// fmi2GetBoolean is called with a flange flag (a valid Boolean reference),
/// fmi2SetBoolean with no reference (every Boolean is an output; setting
/// one is among the bad arguments).
#[test]
fn every_function_in_every_state() {
    let f = Fixture::new();
    let s = Slave::new(&f.fmu, "matrix");
    // The values in instantiated, as read after a harmless refusal (they
    // cannot be read in instantiated itself).
    f.enter(&s, Inst);
    assert_eq!(s.do_step(0.0, H), ERROR);
    let inst_values = f.snapshot(&s, Err);
    let mut cells = 0;
    let mut deviations_seen = Vec::new();
    for row in &TABLE {
        for st in STATES {
            cells += 1;
            if row.func == "fmi2FreeInstance" {
                // Frees the instance: a fresh one per state; no status, no crash.
                let t = Slave::new(&f.fmu, "to-free");
                f.enter(&t, st);
                // SAFETY: a live instance, not used afterwards (forgotten below).
                unsafe { (t.api.FreeInstance)(t.c) };
                std::mem::forget(t);
                continue;
            }
            f.enter(&s, st);
            let before = if st == Inst { inst_values.clone() } else { f.snapshot(&s, st) };
            let got = call(&f, &s, row.func);
            let Some(standard) = standard_status(row, st) else {
                assert_eq!(got, OK, "{} in {st:?}", row.func);
                continue;
            };
            let deviation = DEVIATIONS.iter().find(|d| d.0 == row.func && d.1 == st);
            let expected = deviation.map_or(standard, |d| d.2);
            assert_eq!(got, expected, "{} in state {}: {:?}", row.func, st.name(), s.log.all().last());
            if let Some(d) = deviation {
                deviations_seen.push(format!("{} in {}: standard {standard}, implementation {got}", d.0, st.name()));
                s.log.expect_last(got, &[row.func, d.3]);
            }
            let i = STATES.iter().position(|x| *x == st).unwrap();
            if got == ERROR {
                // Logged with the function and the reason.
                let reason = if row.allowed[i] && deviation.is_none() {
                    "not supported by this FMU".to_string()
                } else {
                    format!("not allowed in state {}", st.name())
                };
                let m = s.log.all();
                let last = m.last().unwrap_or_else(|| panic!("{} in {st:?}: nothing logged", row.func));
                assert_eq!(last.status, ERROR);
                assert!(last.text.starts_with(row.func), "{:?}", last.text);
                // fmi2CancelStep: machine.rs lets it through in stepComplete,
                // stepFailed and terminated and refuses it there as unsupported
                // (same status as the standard's refusal, another reason).
                let cancel_note = row.func == "fmi2CancelStep" && last.text.contains("not supported by this FMU");
                assert!(last.text.contains(&reason) || cancel_note, "{} in {st:?}: {:?} lacks {reason:?}", row.func, last.text);
                // Refused: the model is untouched (values read in the error state).
                let after = f.snapshot(&s, Err);
                assert_eq!(before, after, "{} in {st:?} changed the values although refused", row.func);
            } else if got == DISCARD {
                s.log.expect_last(DISCARD, &[row.func]);
            }
        }
    }
    assert_eq!(cells, 34 * 6);
    eprintln!("misuse matrix: {cells} cells; deviations from the standard: {deviations_seen:#?}");
    assert_eq!(deviations_seen.len(), DEVIATIONS.len(), "every listed deviation is still there");
    s.log.assert_formats();
}

// ---------------------------------------------------------------------------
// Bad arguments
// ---------------------------------------------------------------------------

/// One bad-argument case: a call on a slave in stepComplete that must give
/// `status` with a log message containing `parts`, leave every Real and
/// Boolean value unchanged, and leave the instance usable after fmi2Reset.
struct Bad {
    what: &'static str,
    status: Status,
    parts: &'static [&'static str],
    call: fn(&Fixture, &Slave) -> Status,
}

fn bad_cases() -> Vec<Bad> {
    vec![
        Bad {
            what: "GetReal vr NULL, nvr 1",
            status: ERROR,
            parts: &["fmi2GetReal", "vr[]", "NULL"],
            call: |_, s| unsafe {
                let mut v = [0.0];
                (s.api.GetReal)(s.c, null(), 1, v.as_mut_ptr())
            },
        },
        Bad {
            what: "GetReal value NULL",
            status: ERROR,
            parts: &["fmi2GetReal", "value[]", "NULL"],
            call: |f, s| unsafe { (s.api.GetReal)(s.c, [f.all_real[0]].as_ptr(), 1, null_mut()) },
        },
        Bad {
            what: "SetReal value NULL",
            status: ERROR,
            parts: &["fmi2SetReal", "value[]", "NULL"],
            call: |f, s| unsafe { (s.api.SetReal)(s.c, [f.fmu.vr("track.y0")].as_ptr(), 1, null()) },
        },
        Bad {
            what: "SetReal vr NULL",
            status: ERROR,
            parts: &["fmi2SetReal", "vr[]", "NULL"],
            call: |_, s| unsafe { (s.api.SetReal)(s.c, null(), 3, [0.0; 3].as_ptr()) },
        },
        Bad {
            what: "GetInteger vr NULL",
            status: ERROR,
            parts: &["fmi2GetInteger", "vr[]"],
            call: |_, s| unsafe { (s.api.GetInteger)(s.c, null(), 2, [0; 2].as_mut_ptr()) },
        },
        Bad {
            what: "SetString value NULL",
            status: ERROR,
            parts: &["fmi2SetString", "value[]"],
            call: |_, s| unsafe { (s.api.SetString)(s.c, [0].as_ptr(), 1, null()) },
        },
        Bad {
            what: "unknown Real vr",
            status: ERROR,
            parts: &["fmi2GetReal", "unknown value reference 999999"],
            call: |_, s| s.get_real(&[999_999]).0,
        },
        Bad {
            what: "unknown Real vr among good ones (set)",
            status: ERROR,
            parts: &["fmi2SetReal", "unknown value reference 4294967295"],
            call: |f, s| s.set_real(&[f.fmu.vr("track.y0"), u32::MAX], &[1e-3, 0.0]),
        },
        Bad {
            what: "GetInteger on a Real vr",
            status: ERROR,
            parts: &["fmi2GetInteger", "Integer"],
            call: |f, s| unsafe { (s.api.GetInteger)(s.c, [f.fmu.vr("wheelset[1].y")].as_ptr(), 1, [0].as_mut_ptr()) },
        },
        Bad {
            what: "GetBoolean on a Real vr",
            status: ERROR,
            parts: &["fmi2GetBoolean", "Boolean"],
            call: |f, s| unsafe { (s.api.GetBoolean)(s.c, [f.fmu.vr("wheelset[1].y")].as_ptr(), 1, [0].as_mut_ptr()) },
        },
        Bad {
            what: "GetString on a Real vr",
            status: ERROR,
            parts: &["fmi2GetString", "String"],
            call: |f, s| unsafe { (s.api.GetString)(s.c, [f.fmu.vr("wheelset[1].y")].as_ptr(), 1, [null()].as_mut_ptr()) },
        },
        Bad {
            what: "SetBoolean on a Real vr",
            status: ERROR,
            parts: &["fmi2SetBoolean", "Boolean"],
            call: |f, s| unsafe { (s.api.SetBoolean)(s.c, [f.fmu.vr("track.y0")].as_ptr(), 1, [1].as_ptr()) },
        },
        Bad {
            what: "SetBoolean on a Boolean output",
            status: ERROR,
            parts: &["fmi2SetBoolean", "'wheelset[1].left.flange'", "it is an output"],
            call: |f, s| s.set_boolean(&[f.fmu.vr("wheelset[1].left.flange")], &[1]),
        },
        Bad {
            what: "GetReal on a Boolean vr",
            status: ERROR,
            parts: &["fmi2GetReal", "'wheelset[2].left.flange', a Boolean variable, not a Real one"],
            call: |f, s| s.get_real(&[f.fmu.vr("wheelset[1].y"), f.fmu.vr("wheelset[2].left.flange")]).0,
        },
        Bad {
            what: "SetReal on a Boolean vr",
            status: ERROR,
            parts: &["fmi2SetReal", "'wheelset[3].right.flange', a Boolean variable"],
            call: |f, s| s.set_real(&[f.fmu.vr("wheelset[3].right.flange")], &[0.0]),
        },
        Bad {
            what: "GetBoolean value NULL",
            status: ERROR,
            parts: &["fmi2GetBoolean", "value[]", "NULL"],
            call: |f, s| unsafe { (s.api.GetBoolean)(s.c, [f.all_boolean[0]].as_ptr(), 1, null_mut()) },
        },
        Bad {
            what: "GetBoolean vr NULL",
            status: ERROR,
            parts: &["fmi2GetBoolean", "vr[]", "NULL"],
            call: |_, s| unsafe { (s.api.GetBoolean)(s.c, null(), 2, [0; 2].as_mut_ptr()) },
        },
        Bad {
            what: "unknown Boolean vr among good ones",
            status: ERROR,
            parts: &["fmi2GetBoolean", "unknown value reference 999999", "Boolean"],
            call: |f, s| {
                let (st, v) = s.get_boolean(&[f.all_boolean[0], 999_999]);
                assert_eq!(v, [-1, -1], "nothing written");
                st
            },
        },
        Bad {
            what: "SetReal NaN",
            status: ERROR,
            parts: &["fmi2SetReal", "'track.y0'", "not a finite number"],
            call: |f, s| s.set_real(&[f.fmu.vr("track.y0")], &[f64::NAN]),
        },
        Bad {
            what: "SetReal +inf after a good value",
            status: ERROR,
            parts: &["fmi2SetReal", "not a finite number"],
            call: |f, s| s.set_real(&[f.fmu.vr("track.y0"), f.fmu.vr("V")], &[1e-3, f64::INFINITY]),
        },
        Bad {
            what: "SetReal -inf",
            status: ERROR,
            parts: &["fmi2SetReal", "not a finite number"],
            call: |f, s| s.set_real(&[f.fmu.vr("V")], &[f64::NEG_INFINITY]),
        },
        Bad {
            what: "SetReal on an output",
            status: ERROR,
            parts: &["fmi2SetReal", "it is an output"],
            call: |f, s| s.set_real(&[f.fmu.vr("wheelset[1].y")], &[0.0]),
        },
        Bad {
            what: "DoStep h = 0",
            status: ERROR,
            parts: &["fmi2DoStep", "communicationStepSize = 0"],
            call: |f, s| s.do_step(f.t_complete, 0.0),
        },
        Bad {
            what: "DoStep h < 0",
            status: ERROR,
            parts: &["fmi2DoStep", "communicationStepSize = -0.001"],
            call: |f, s| s.do_step(f.t_complete, -H),
        },
        Bad {
            what: "DoStep h NaN",
            status: ERROR,
            parts: &["fmi2DoStep", "communicationStepSize = NaN"],
            call: |f, s| s.do_step(f.t_complete, f64::NAN),
        },
        Bad {
            what: "DoStep h inf",
            status: ERROR,
            parts: &["fmi2DoStep", "communicationStepSize = inf"],
            call: |f, s| s.do_step(f.t_complete, f64::INFINITY),
        },
        Bad {
            what: "DoStep not at the current time",
            status: ERROR,
            parts: &["fmi2DoStep", "is not the FMU's current time"],
            call: |f, s| s.do_step(f.t_complete + 0.5, H),
        },
        Bad {
            what: "DoStep back in time",
            status: ERROR,
            parts: &["fmi2DoStep", "is not the FMU's current time"],
            call: |_, s| s.do_step(0.0, H),
        },
        Bad {
            what: "DoStep t NaN",
            status: ERROR,
            parts: &["fmi2DoStep", "currentCommunicationPoint = NaN"],
            call: |_, s| s.do_step(f64::NAN, H),
        },
        Bad {
            what: "GetFMUstate slot NULL",
            status: ERROR,
            parts: &["fmi2GetFMUstate", "FMUstate", "NULL"],
            call: |_, s| unsafe { (s.api.GetFMUstate)(s.c, null_mut()) },
        },
        Bad { what: "SetFMUstate NULL state", status: ERROR, parts: &["fmi2SetFMUstate"], call: |_, s| s.set_state(null_mut()) },
        Bad {
            what: "SerializedFMUstateSize of NULL",
            status: ERROR,
            parts: &["fmi2SerializedFMUstateSize"],
            call: |_, s| unsafe {
                let mut n = 0usize;
                (s.api.SerializedFMUstateSize)(s.c, null_mut(), &mut n)
            },
        },
        Bad {
            what: "SerializeFMUstate of NULL",
            status: ERROR,
            parts: &["fmi2SerializeFMUstate"],
            call: |_, s| unsafe {
                let mut b = [0u8; 16];
                (s.api.SerializeFMUstate)(s.c, null_mut(), b.as_mut_ptr().cast(), b.len())
            },
        },
        Bad {
            what: "SerializeFMUstate into a small buffer",
            status: ERROR,
            parts: &["fmi2SerializeFMUstate", "the buffer has 10 bytes"],
            call: |f, s| unsafe {
                let mut b = [0u8; 10];
                (s.api.SerializeFMUstate)(s.c, f.handle(StepC), b.as_mut_ptr().cast(), b.len())
            },
        },
        Bad {
            what: "DeSerialize a blob of the wrong version",
            status: ERROR,
            parts: &["fmi2DeSerializeFMUstate", "format version 99"],
            call: |f, s| {
                let mut b = f.blob.clone();
                b[8] = 99;
                let mut h: FmuState = null_mut();
                let st = s.deserialize(&b, &mut h);
                assert!(h.is_null());
                st
            },
        },
        Bad {
            what: "DeSerialize a blob one byte short",
            status: ERROR,
            parts: &["fmi2DeSerializeFMUstate", "bytes"],
            call: |f, s| {
                let mut h: FmuState = null_mut();
                let st = s.deserialize(&f.blob[..f.blob.len() - 1], &mut h);
                assert!(h.is_null());
                st
            },
        },
        Bad {
            what: "DeSerialize a blob one byte long",
            status: ERROR,
            parts: &["fmi2DeSerializeFMUstate", "bytes"],
            call: |f, s| {
                let mut h: FmuState = null_mut();
                let st = s.deserialize(&[f.blob.as_slice(), &[7]].concat(), &mut h);
                assert!(h.is_null());
                st
            },
        },
        Bad {
            what: "DeSerialize NULL data with a size",
            status: ERROR,
            parts: &["fmi2DeSerializeFMUstate", "serializedState[]", "NULL"],
            call: |_, s| unsafe {
                let mut h: FmuState = null_mut();
                (s.api.DeSerializeFMUstate)(s.c, null(), 100, &mut h)
            },
        },
        Bad {
            what: "DeSerialize into a NULL slot",
            status: ERROR,
            parts: &["fmi2DeSerializeFMUstate", "FMUstate", "NULL"],
            call: |f, s| unsafe { (s.api.DeSerializeFMUstate)(s.c, f.blob.as_ptr().cast(), f.blob.len(), null_mut()) },
        },
        Bad {
            what: "FreeFMUstate slot NULL",
            status: ERROR,
            parts: &["fmi2FreeFMUstate", "FMUstate", "NULL"],
            call: |_, s| unsafe { (s.api.FreeFMUstate)(s.c, null_mut()) },
        },
        Bad {
            what: "SetDebugLogging NULL categories with a count",
            status: ERROR,
            parts: &["fmi2SetDebugLogging", "categories[]", "NULL"],
            call: |_, s| unsafe { (s.api.SetDebugLogging)(s.c, 1, 2, null()) },
        },
        Bad {
            what: "SetDebugLogging unknown category",
            status: ERROR,
            parts: &["fmi2SetDebugLogging", "unknown log category 'logNope'"],
            call: |_, s| s.set_debug_logging(true, &["logNope"]),
        },
        Bad {
            what: "GetBooleanStatus value NULL",
            status: ERROR,
            parts: &["fmi2GetBooleanStatus", "value", "NULL"],
            call: |_, s| unsafe { (s.api.GetBooleanStatus)(s.c, TERMINATED, null_mut()) },
        },
        Bad {
            what: "GetRealStatus value NULL",
            status: ERROR,
            parts: &["fmi2GetRealStatus", "value", "NULL"],
            call: |_, s| unsafe { (s.api.GetRealStatus)(s.c, LAST_SUCCESSFUL_TIME, null_mut()) },
        },
        Bad {
            what: "GetStatus of an unknown kind",
            status: ERROR,
            parts: &["fmi2GetStatus", "status kind 77"],
            call: |_, s| unsafe {
                let mut v = 0;
                (s.api.GetStatus)(s.c, 77, &mut v)
            },
        },
        Bad {
            what: "GetRealStatus of the wrong kind",
            status: DISCARD,
            parts: &["fmi2GetRealStatus", "fmi2Terminated is reported by fmi2GetBooleanStatus"],
            call: |_, s| unsafe {
                let mut v = 0.0;
                (s.api.GetRealStatus)(s.c, TERMINATED, &mut v)
            },
        },
    ]
}

#[test]
fn bad_arguments_are_refused_with_the_reason_and_change_nothing() {
    let f = Fixture::new();
    let s = Slave::new(&f.fmu, "bad-args");
    let cases = bad_cases();
    for case in &cases {
        f.enter(&s, StepC);
        let before = f.snapshot(&s, StepC);
        let got = (case.call)(&f, &s);
        assert_eq!(got, case.status, "{}: {:?}", case.what, s.log.all().last());
        s.log.expect_last(case.status, case.parts);
        let after = f.snapshot(&s, if got == ERROR { Err } else { StepC });
        assert_eq!(before, after, "{}: refused, yet the values changed", case.what);
        // Still usable: a reset and a fresh start work.
        assert_eq!(s.reset(), OK, "{}", case.what);
    }
    // A stop time passed: set up with a stop, step to it, one more is refused.
    assert_eq!(s.reset(), OK);
    s.init(&[], Some(2.0 * H));
    assert_eq!(s.do_step(0.0, H), OK);
    assert_eq!(s.do_step(H, H), OK);
    let before = f.snapshot(&s, StepC);
    assert_eq!(s.do_step(2.0 * H, H), ERROR);
    s.log.expect_last(ERROR, &["fmi2DoStep", "past the stop time"]);
    assert_eq!(f.snapshot(&s, Err), before);
    eprintln!("bad-argument cases: {} (+1 stop time)", cases.len());
    s.log.assert_formats();
}

/// A NULL component: every function returns fmi2Error (or nothing) and
/// does not crash; there is no logger to log with.
#[test]
fn a_null_component_is_refused_everywhere() {
    let api = api();
    let c = null_mut();
    let (mut real, mut int, mut string) = (0.0, 0 as c_int, null::<c_char>());
    let mut slot: FmuState = null_mut();
    let mut size = 0usize;
    // SAFETY: the FMU refuses a NULL component before touching anything.
    unsafe {
        let statuses = [
            (api.SetDebugLogging)(c, 1, 0, null()),
            (api.SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            (api.EnterInitializationMode)(c),
            (api.ExitInitializationMode)(c),
            (api.Terminate)(c),
            (api.Reset)(c),
            (api.GetReal)(c, [0].as_ptr(), 1, &mut real),
            (api.GetInteger)(c, [0].as_ptr(), 1, &mut int),
            (api.GetBoolean)(c, [0].as_ptr(), 1, &mut int),
            (api.GetString)(c, [0].as_ptr(), 1, &mut string),
            (api.SetReal)(c, [0].as_ptr(), 1, &real),
            (api.SetInteger)(c, [0].as_ptr(), 1, &int),
            (api.SetBoolean)(c, [0].as_ptr(), 1, &int),
            (api.SetString)(c, [0].as_ptr(), 1, &string),
            (api.GetFMUstate)(c, &mut slot),
            (api.SetFMUstate)(c, slot),
            (api.FreeFMUstate)(c, &mut slot),
            (api.SerializedFMUstateSize)(c, slot, &mut size),
            (api.SerializeFMUstate)(c, slot, null_mut(), 0),
            (api.DeSerializeFMUstate)(c, null(), 0, &mut slot),
            (api.GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
            (api.SetRealInputDerivatives)(c, null(), 0, null(), null()),
            (api.GetRealOutputDerivatives)(c, null(), 0, null(), null_mut()),
            (api.DoStep)(c, 0.0, H, 0),
            (api.CancelStep)(c),
            (api.GetStatus)(c, DO_STEP_STATUS, &mut int),
            (api.GetRealStatus)(c, LAST_SUCCESSFUL_TIME, &mut real),
            (api.GetIntegerStatus)(c, 0, &mut int),
            (api.GetBooleanStatus)(c, TERMINATED, &mut int),
            (api.GetStringStatus)(c, PENDING_STATUS, &mut string),
        ];
        assert!(statuses.iter().all(|&s| s == ERROR), "{statuses:?}");
        (api.FreeInstance)(c);
    }
    assert!(slot.is_null());
}
