//! Fuzzing with proptest (bounded so that it runs in seconds in CI; see
//! docs/FUZZING.md for longer runs with `PROPTEST_CASES`):
//!
//! * the vehicle reader, `Description::from_toml`, on mutated, truncated and
//!   garbage versions of the built-in TOML texts: never panics, and every
//!   error names a field or a line;
//! * the profile readers on mutated lines of the real profiles in
//!   `data/profiles`: never panic;
//! * random FMI call sequences with random arguments through the release
//!   cdylib: never crash, every status is OK/Warning/Discard/Error, and
//!   fmi2FreeInstance works after any sequence.
//!
//! Run: `cargo build --release && cargo test --release --test fuzz_inputs`.

#[path = "fmi_common/mod.rs"]
mod fmi_common;

use fmi_common::*;
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use railfmu::vehicle::{Description, VehicleError, builtin};
use std::ffi::{c_char, c_int};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};

/// Cases per property: PROPTEST_CASES if set, else `default`.
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

fn config(default: u32) -> ProptestConfig {
    ProptestConfig { cases: cases(default), failure_persistence: None, ..ProptestConfig::default() }
}

// ---------------------------------------------------------------------------
// Mutations of text
// ---------------------------------------------------------------------------

#[derive(Debug, Clone)]
enum Mutation {
    /// Cut the text at this fraction of its length.
    Truncate(f64),
    /// Delete line k (mod the number of lines).
    DeleteLine(usize),
    /// Replace line k by this text.
    ReplaceLine(usize, String),
    /// Insert this text at a fraction of the length.
    Insert(f64, String),
    /// Duplicate line k.
    DuplicateLine(usize),
    /// Replace the k-th number-like token by this text.
    ReplaceNumber(usize, String),
    /// Swap two characters at these fractions.
    Swap(f64, f64),
}

fn nasty() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("NaN".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("0".to_string()),
        Just("-0".to_string()),
        Just("1e-320".to_string()),
        Just("".to_string()),
        Just("=".to_string()),
        Just("[".to_string()),
        Just("[[".to_string()),
        Just("\"".to_string()),
        Just("{ value = }".to_string()),
        Just("x = [1, 2, ]]".to_string()),
        Just("99999999999999999999999999".to_string()),
        Just("\u{0}\u{7f}\u{feff}é".to_string()),
        "[ -~]{0,40}",
        "[0-9eE+.-]{1,12}",
        any::<f64>().prop_map(|v| format!("{v:e}")),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0.0..1.0f64).prop_map(Mutation::Truncate),
        any::<usize>().prop_map(Mutation::DeleteLine),
        (any::<usize>(), nasty()).prop_map(|(k, s)| Mutation::ReplaceLine(k, s)),
        (0.0..1.0f64, nasty()).prop_map(|(f, s)| Mutation::Insert(f, s)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), nasty()).prop_map(|(k, s)| Mutation::ReplaceNumber(k, s)),
        (0.0..1.0f64, 0.0..1.0f64).prop_map(|(a, b)| Mutation::Swap(a, b)),
    ]
}

fn at_char(text: &str, f: f64) -> usize {
    let n = text.chars().count();
    let k = ((n as f64) * f) as usize;
    text.char_indices().nth(k).map_or(text.len(), |(i, _)| i)
}

fn apply(text: &str, m: &Mutation) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let n = lines.len().max(1);
    let join = |v: Vec<String>| v.join("\n");
    match m {
        Mutation::Truncate(f) => text[..at_char(text, *f)].to_string(),
        Mutation::DeleteLine(k) => join(lines.iter().enumerate().filter(|(i, _)| *i != k % n).map(|(_, l)| l.to_string()).collect()),
        Mutation::ReplaceLine(k, s) => {
            join(lines.iter().enumerate().map(|(i, l)| if i == k % n { s.clone() } else { l.to_string() }).collect())
        }
        Mutation::Insert(f, s) => {
            let i = at_char(text, *f);
            format!("{}{s}{}", &text[..i], &text[i..])
        }
        Mutation::DuplicateLine(k) => {
            let mut v: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            if !v.is_empty() {
                let l = v[k % v.len()].clone();
                v.insert(k % v.len(), l);
            }
            join(v)
        }
        Mutation::ReplaceNumber(k, s) => {
            // Number-like tokens: maximal runs of [0-9.eE+-] starting with a digit.
            let b = text.as_bytes();
            let mut spans = Vec::new();
            let mut i = 0;
            while i < b.len() {
                if b[i].is_ascii_digit() {
                    let j0 = i;
                    while i < b.len() && (b[i].is_ascii_digit() || b"+-.eE".contains(&b[i])) {
                        i += 1;
                    }
                    spans.push((j0, i));
                } else {
                    i += 1;
                }
            }
            if spans.is_empty() {
                return text.to_string();
            }
            let (a, z) = spans[k % spans.len()];
            format!("{}{s}{}", &text[..a], &text[z..])
        }
        Mutation::Swap(fa, fb) => {
            let mut c: Vec<char> = text.chars().collect();
            if c.len() >= 2 {
                let (a, b) = (((c.len() - 1) as f64 * fa) as usize, ((c.len() - 1) as f64 * fb) as usize);
                c.swap(a, b);
            }
            c.into_iter().collect()
        }
    }
}

// ---------------------------------------------------------------------------
// Vehicle descriptions
// ---------------------------------------------------------------------------

/// An error must say where: a line (TOML syntax/format) or a field.
fn check_vehicle_error(e: &VehicleError, text: &str) {
    match e {
        VehicleError::Syntax { source_name, message } => {
            assert_eq!(source_name, "fuzz.toml");
            let says_where = message.contains("line") || message.contains("field") || message.contains('`');
            assert!(says_where, "a syntax error that names neither a line nor a field: {message:?}\n--- text ---\n{text}");
        }
        VehicleError::Field { field, message } => {
            assert!(!field.trim().is_empty(), "a field error without the field: {message:?}");
            assert!(!message.trim().is_empty(), "a field error without a message: {field:?}");
        }
        VehicleError::NotFound(..) => panic!("from_toml never looks for files: {e}"),
    }
}

fn builtin_text() -> impl Strategy<Value = &'static str> {
    let names = builtin::names();
    (0..names.len()).prop_map(move |i| builtin::get(builtin::names()[i]).unwrap())
}

/// Builds the simulation of `d` (linear model: a nonlinear one needs its
/// profiles) and reads `stability.margin`: a finite value, or an error that
/// says what failed; never NaN, never a panic.
fn margin_is_finite_or_refused(mut d: Description) -> Result<(), TestCaseError> {
    if let Some(c) = d.contact.as_mut() {
        c.model = railfmu::vehicle::ModelKind::Linear;
    }
    d.track = None;
    match std::panic::catch_unwind(|| railfmu::simulation::Simulation::new(d)) {
        Err(_) => prop_assert!(false, "Simulation::new panicked"),
        Ok(Err(e)) => prop_assert!(!e.to_string().is_empty()),
        Ok(Ok(mut sim)) => {
            let vr = sim.vr("stability.margin").unwrap();
            match sim.get_real(vr) {
                Ok(m) => prop_assert!(m.is_finite(), "stability.margin = {m}"),
                Err(e) => prop_assert!(e.to_string().contains("stability outputs"), "{e}"),
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn mutated_vehicle_files_never_panic_and_errors_say_where(
        text in builtin_text(),
        muts in prop::collection::vec(mutation(), 1..4),
    ) {
        let mut t = text.to_string();
        for m in &muts {
            t = apply(&t, m);
        }
        match std::panic::catch_unwind(|| Description::from_toml(&t, "fuzz.toml")) {
            Ok(Ok(d)) => {
                // Accepted: it must read back from its own TOML, and build a
                // simulation whose stability margin (an eigenvalue problem) is
                // finite or a named refusal, never NaN.
                let again = Description::from_toml(&d.to_toml(), "fuzz.toml");
                prop_assert!(again.is_ok(), "an accepted description does not read back: {again:?}");
                margin_is_finite_or_refused(d)?;
            }
            Ok(Err(e)) => check_vehicle_error(&e, &t),
            Err(_) => prop_assert!(false, "Description::from_toml panicked on:\n{t}"),
        }
    }

    #[test]
    fn garbage_vehicle_files_never_panic(text in "(?s).{0,400}") {
        if let Err(e) = Description::from_toml(&text, "fuzz.toml") {
            check_vehicle_error(&e, &text);
        }
    }
}

// ---------------------------------------------------------------------------
// Profiles
// ---------------------------------------------------------------------------

fn profiles() -> Vec<(PathBuf, String)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let mut v: Vec<(PathBuf, String)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .flatten()
        .map(|e| e.path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("prw" | "prr" | "ban")))
        .map(|p| {
            let t = String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into_owned();
            (p, t)
        })
        .collect();
    v.sort();
    assert!(v.len() >= 3, "the shared profiles are there: {v:?}");
    v
}

fn parse_profile(path: &Path, text: &str) {
    use railfmu::contact::profile::ProfileKind;
    use railfmu::contact::read::{parse_csv, parse_miniprof, parse_simpack};
    match path.extension().and_then(|e| e.to_str()) {
        Some("prw") => drop(parse_simpack(text, path, ProfileKind::Wheel)),
        Some("prr") => drop(parse_simpack(text, path, ProfileKind::Rail)),
        Some("ban") => drop(parse_miniprof(text, path)),
        _ => {}
    }
    // The same text as a two-column CSV must not panic either.
    drop(parse_csv(text, path, ProfileKind::Rail));
}

proptest! {
    #![proptest_config(config(128))]

    #[test]
    fn mutated_profiles_never_panic(
        k in any::<usize>(),
        muts in prop::collection::vec(mutation(), 1..5),
    ) {
        let all = profiles();
        let (path, text) = &all[k % all.len()];
        let mut t = text.clone();
        for m in &muts {
            t = apply(&t, m);
        }
        let r = std::panic::catch_unwind(|| parse_profile(path, &t));
        prop_assert!(r.is_ok(), "a profile reader panicked on {} mutated by {muts:?}", path.display());
    }
}

// ---------------------------------------------------------------------------
// Random FMI call sequences
// ---------------------------------------------------------------------------

#[derive(Debug, Clone)]
enum Op {
    Setup(Option<f64>, f64, Option<f64>),
    Enter,
    Exit,
    Terminate,
    Reset,
    /// Step from the current time (true) or from `t`, by `h`.
    Step(bool, f64, f64),
    SetReal(u32, f64),
    GetReal(Vec<u32>),
    GetInteger(u32),
    SetBoolean(u32),
    GetString(u32),
    GetState(usize),
    SetState(usize),
    FreeState(usize),
    /// Serialise state `i`, flip byte `j` (if Some) and deserialise into slot `k`.
    Blob(usize, Option<(usize, u8)>, usize, bool),
    Status(c_int, u8),
    Logging(bool, u8),
    Unsupported(u8),
}

const POOL: usize = 3;

fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -0.01..0.01f64,
        4 => 0.0..200.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(-1.0),
        1 => Just(0.0),
        // Any double, and the extremes that once gave NaN outputs with fmi2OK.
        1 => any::<f64>(),
        1 => prop_oneof![Just(1e300), Just(-1e308), Just(5e-324), Just(1e-300), Just(f64::MAX)],
    ]
}

/// Communication step sizes: mostly usual, some invalid, a few long ones.
/// Long steps are capped at 2 s: one fmi2DoStep of 100 s runs the explicit
/// integrator up to its MAX_STEPS (10^6 steps, about a second) before it
/// gives up, which would make the CI run slow and variable (see FUZZING.md).
fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        12 => 1e-4..0.05f64,
        1 => 0.05..2.0f64,
        1 => Just(0.0),
        1 => Just(-1e-3),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::MIN_POSITIVE),
    ]
}

fn vr() -> impl Strategy<Value = u32> {
    prop_oneof![8 => 0u32..120, 1 => any::<u32>()]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        1 => (prop::option::of(real()), real(), prop::option::of(real())).prop_map(|(a, b, c)| Op::Setup(a, b, c)),
        1 => Just(Op::Enter),
        1 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        8 => (prop::bool::weighted(0.9), real(), step_size()).prop_map(|(a, t, h)| Op::Step(a, t, h)),
        4 => (vr(), real()).prop_map(|(v, x)| Op::SetReal(v, x)),
        2 => prop::collection::vec(vr(), 0..6).prop_map(Op::GetReal),
        1 => vr().prop_map(Op::GetInteger),
        1 => vr().prop_map(Op::SetBoolean),
        1 => vr().prop_map(Op::GetString),
        2 => (0..POOL).prop_map(Op::GetState),
        2 => (0..POOL).prop_map(Op::SetState),
        1 => (0..POOL).prop_map(Op::FreeState),
        1 => (0..POOL, prop::option::of((any::<usize>(), any::<u8>())), 0..POOL, any::<bool>()).prop_map(|(i, f, k, t)| Op::Blob(i, f, k, t)),
        1 => (-1..6 as c_int, 0..5u8).prop_map(|(k, w)| Op::Status(k, w)),
        1 => (any::<bool>(), 0..8u8).prop_map(|(on, m)| Op::Logging(on, m)),
        1 => (0..4u8).prop_map(Op::Unsupported),
    ]
}

fn check_status(s: Status, op: &Op) -> Result<(), TestCaseError> {
    prop_assert!(matches!(s, OK | WARNING | DISCARD | ERROR), "{op:?} returned status {s}");
    Ok(())
}

/// What a step's status promises: after fmi2OK every Real output reads
/// finite (no NaN with success); after fmi2Discard the model has terminated
/// (else fmpy re-issues the step forever). Returns the FMI calls made.
fn step_checks(s: &Slave, st: Status, outputs: &[Vr]) -> Result<usize, TestCaseError> {
    match st {
        OK => {
            let (r, values) = s.get_real(outputs);
            prop_assert_eq!(r, OK, "reading the outputs after an OK step");
            prop_assert!(values.iter().all(|v| v.is_finite()), "an OK step left non-finite outputs: {values:?}");
            Ok(1)
        }
        DISCARD => {
            let (r, terminated) = s.boolean_status(TERMINATED);
            prop_assert_eq!((r, terminated), (OK, 1), "fmi2Discard without Terminated");
            Ok(1)
        }
        _ => Ok(0),
    }
}

fn run_sequence(vehicle: &str, ops: &[Op]) -> Result<usize, TestCaseError> {
    let fmu = Fmu::new(vehicle);
    let sim = railfmu::simulation::Simulation::new(fmu.desc.clone()).unwrap();
    let outputs: Vec<Vr> = sim
        .variables()
        .iter()
        .filter(|v| v.causality == railfmu::simulation::Causality::Output && v.var_type == railfmu::simulation::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let s = Slave::new(&fmu, "fuzz");
    let api = s.api;
    let c = s.c;
    let mut pool: [FmuState; POOL] = [null_mut(); POOL];
    let mut calls = 0;
    for op in ops {
        calls += 1;
        // SAFETY: valid arrays and handles (the pool holds NULL or live states of this FMU).
        let st = unsafe {
            match op {
                Op::Setup(tol, t0, stop) => s.setup(*tol, *t0, *stop),
                Op::Enter => s.enter(),
                Op::Exit => s.exit(),
                Op::Terminate => s.terminate(),
                Op::Reset => s.reset(),
                Op::Step(from_now, t, h) => {
                    let now = {
                        let mut v = f64::NAN;
                        let r = (api.GetRealStatus)(c, LAST_SUCCESSFUL_TIME, &mut v);
                        check_status(r, op)?;
                        calls += 1;
                        v
                    };
                    let st = s.do_step(if *from_now && now.is_finite() { now } else { *t }, *h);
                    calls += step_checks(&s, st, &outputs)?;
                    st
                }
                Op::SetReal(v, x) => s.set_real(&[*v], &[*x]),
                Op::GetReal(vrs) => s.get_real(vrs).0,
                Op::GetInteger(v) => (api.GetInteger)(c, [*v].as_ptr(), 1, [0 as c_int].as_mut_ptr()),
                Op::SetBoolean(v) => (api.SetBoolean)(c, [*v].as_ptr(), 1, [1 as c_int].as_ptr()),
                Op::GetString(v) => (api.GetString)(c, [*v].as_ptr(), 1, [null::<c_char>()].as_mut_ptr()),
                Op::GetState(i) => s.get_state(&mut pool[*i]),
                Op::SetState(i) => s.set_state(pool[*i]),
                Op::FreeState(i) => s.free_state(&mut pool[*i]),
                Op::Blob(i, flip, k, truncate) => {
                    let h = pool[*i];
                    let mut size = 0usize;
                    let r = (api.SerializedFMUstateSize)(c, h, &mut size);
                    check_status(r, op)?;
                    if r != OK {
                        r
                    } else {
                        let mut buf = vec![0u8; size];
                        let r = (api.SerializeFMUstate)(c, h, buf.as_mut_ptr().cast(), size);
                        check_status(r, op)?;
                        if let Some((j, x)) = flip
                            && !buf.is_empty()
                        {
                            let j = j % buf.len();
                            buf[j] ^= x | 1;
                        }
                        if *truncate {
                            buf.truncate(buf.len() / 2);
                        }
                        s.deserialize(&buf, &mut pool[*k])
                    }
                }
                Op::Status(kind, which) => {
                    let (mut st, mut r, mut int, mut string) = (0 as c_int, 0.0, 0 as c_int, null::<c_char>());
                    match which {
                        0 => (api.GetStatus)(c, *kind, &mut st),
                        1 => (api.GetRealStatus)(c, *kind, &mut r),
                        2 => (api.GetIntegerStatus)(c, *kind, &mut int),
                        3 => (api.GetBooleanStatus)(c, *kind, &mut int),
                        _ => (api.GetStringStatus)(c, *kind, &mut string),
                    }
                }
                Op::Logging(on, m) => {
                    let all = ["logStatusError", "logEvents", "logAll"];
                    let cats: Vec<&str> = (0..3).filter(|b| m & (1 << b) != 0).map(|b| all[b]).collect();
                    s.set_debug_logging(*on, &cats)
                }
                Op::Unsupported(w) => {
                    let (mut out, input, order) = ([0.0f64], [0.0f64], [1 as c_int]);
                    match w {
                        0 => (api.CancelStep)(c),
                        1 => (api.GetDirectionalDerivative)(c, [0].as_ptr(), 1, [0].as_ptr(), 1, input.as_ptr(), out.as_mut_ptr()),
                        2 => (api.SetRealInputDerivatives)(c, [0].as_ptr(), 1, order.as_ptr(), input.as_ptr()),
                        _ => (api.GetRealOutputDerivatives)(c, [0].as_ptr(), 1, order.as_ptr(), out.as_mut_ptr()),
                    }
                }
            }
        };
        check_status(st, op)?;
    }
    for h in pool.iter_mut() {
        let st = s.free_state(h);
        check_status(st, &Op::FreeState(0))?;
        // Freeing needs no particular state: it must always work.
        prop_assert_eq!(st, OK);
        prop_assert!(h.is_null());
    }
    s.log.assert_formats();
    drop(s); // fmi2FreeInstance after whatever happened
    Ok(calls + POOL + 1)
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn random_fmi_call_sequences_never_crash(
        wheelset in any::<bool>(),
        ops in prop::collection::vec(op(), 0..40),
    ) {
        let vehicle = if wheelset { "wickens-wheelset" } else { "wickens-three-axle" };
        run_sequence(vehicle, &ops)?;
    }
}

/// How many FMI calls the default sequences make (printed for FUZZING.md).
#[test]
fn random_fmi_call_sequences_count_calls() {
    let mut runner = proptest::test_runner::TestRunner::new(config(16));
    let strategy = prop::collection::vec(op(), 0..40);
    let mut total = 0;
    for _ in 0..cases(16) {
        let ops = strategy.new_tree(&mut runner).unwrap().current();
        total += run_sequence("wickens-three-axle", &ops).unwrap();
    }
    eprintln!("random FMI sequences: {total} calls in {} sequences", cases(16));
}

// ---------------------------------------------------------------------------
// Regressions found by fuzzing
// ---------------------------------------------------------------------------

/// Runs `f` on a thread; Err if it does not finish within `secs` (the
/// thread is left behind: the test process ends anyway).
fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> Result<T, String> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(secs)).map_err(|_| format!("did not finish in {secs} s"))
}

/// Found by `mutated_vehicle_files_never_panic_and_errors_say_where` (a
/// number replaced by 1e308): extreme but finite parameters once passed the
/// validation, filled the state matrix with inf/NaN and hung or NaN-ed the
/// eigen-analysis behind `stability.margin`. Each case must now end in a
/// refusal that names the field and its allowed range, or, where the
/// numbers are physical, in a finite margin: never NaN, never a hang.
#[test]
fn extreme_parameters_do_not_hang_the_simulation() {
    // (parameter, value, the field the refusal must name; "" for a vehicle
    // that is valid and must give a finite margin).
    let cases: [(&str, f64, &str); 9] = [
        ("kyd", 1e308, "stiffness"),
        ("m", 1e-320, "mass"),
        ("m", 1e-310, "mass"),
        ("f11", 1e308, "f11"),
        ("W", 1e300, "W"),
        ("f22", 1e-300, ""),
        ("kyd", 1e11, ""),
        ("m", 1e-3, ""),
        ("I", 1e10, ""),
    ];
    for (name, v, field) in cases {
        let mut d = railfmu::vehicle::load("wickens-three-axle").unwrap();
        d.set(name, v).unwrap();
        let r = within(20, move || -> Result<f64, String> {
            let mut sim = railfmu::simulation::Simulation::new(d).map_err(|e| e.to_string())?;
            let vr = sim.vr("stability.margin").unwrap();
            sim.get_real(vr).map_err(|e| e.to_string())
        });
        match r {
            Err(hang) => panic!("{name} = {v:e}: {hang}"),
            Ok(Ok(margin)) => {
                assert!(field.is_empty(), "{name} = {v:e} accepted (margin {margin}); expected a refusal naming {field}");
                assert!(margin.is_finite(), "{name} = {v:e}: stability.margin = {margin}");
            }
            Ok(Err(reason)) => {
                assert!(!field.is_empty(), "{name} = {v:e} refused, but the vehicle is physical: {reason}");
                assert!(
                    reason.contains(&format!(".{field}: ")) && reason.contains("outside the allowed range"),
                    "{name} = {v:e}: {reason}"
                );
            }
        }
    }
}
