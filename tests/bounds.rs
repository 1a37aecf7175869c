//! Hostile inputs: no crash, hang or silent NaN from a vehicle file, a
//! profile, a track or an FMI call. Each test holds one way in which an
//! input used to abort the process (stack overflow), take gigabytes, or give
//! NaN results with success; each compares with a number counted or worked
//! out by hand in the test.

mod cli_common;
mod data_common;

use proptest::prelude::*;
use railfmu::contact::error::ProfileError;
use railfmu::contact::profile::ProfileKind;
use railfmu::contact::read::{parse_csv, parse_simpack, read_profile};
use railfmu::dynamics::{LinearModel, eigen, stability};
use railfmu::limits;
use railfmu::simulation::Simulation;
use railfmu::vehicle::{self, Assembly, Description, VehicleError};
use std::path::{Path, PathBuf};

/// A vehicle of this test's own construction: one wheelset of 1 t on a
/// lateral and a yaw spring, with `extra` added to `[parameters]` and the
/// wheelset's mass written as `mass`.
fn own_vehicle(extra: &str, mass: &str) -> String {
    format!(
        r#"name = "own-wheelset"
speed = 20.0
[parameters]
r0 = {{ value = 0.5 }}
l = {{ value = 0.75 }}
lambda = {{ value = 0.2 }}
delta0 = {{ value = 0.0 }}
epsilon = {{ value = 0.0 }}
W = {{ value = 1.0e5 }}
f11 = {{ value = 1.0e7 }}
f22 = {{ value = 1.0e7 }}
f23 = {{ value = 0.0 }}
f33 = {{ value = 0.0 }}
I = {{ value = 600 }}
Iy = {{ value = 200 }}
{extra}
[[wheelset]]
name = "w1"
mass = {mass}
[[element]]
name = "lateral"
kind = "lateral"
a = "w1"
stiffness = 2.0e5
[[element]]
name = "yaw"
kind = "yaw"
a = "w1"
stiffness = 1.0e6
"#
    )
}

fn field_error(e: VehicleError) -> (String, String) {
    match e {
        VehicleError::Field { field, message } => (field, message),
        other => panic!("expected a field error, got {other:?}"),
    }
}

/// A temporary folder of this test process.
fn temp_dir(label: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railfmu-bounds-{label}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

// ---------------------------------------------------------------------------
// Expressions and parameter chains
// ---------------------------------------------------------------------------

/// 30 000 nested parentheses (a 60 kB file) used to overflow the stack of
/// every command (exit 134) and of the FMU's host: now the parameter is
/// refused by name with the limit.
#[test]
fn deeply_nested_expression_is_refused_by_name() {
    let deep = format!("{}1{}", "(".repeat(30_000), ")".repeat(30_000));
    let text = own_vehicle(&format!("x = {{ value = \"{deep}\" }}"), "1000");
    let (field, message) = field_error(Description::from_toml(&text, "deep.toml").unwrap_err());
    assert_eq!(field, "parameter 'x'.value");
    assert!(message.contains("nested deeper than 256 levels"), "{message}");
    // At the limit it reads, and the value is the one written.
    let ok = format!("{}7{}", "(".repeat(limits::MAX_EXPRESSION_DEPTH), ")".repeat(limits::MAX_EXPRESSION_DEPTH));
    let d = Description::from_toml(&own_vehicle(&format!("x = {{ value = \"{ok}\" }}"), "1000"), "ok.toml").unwrap();
    assert_eq!(Assembly::new(&d).unwrap().params.get("x"), Some(7.0));
}

/// A sum of 200 000 terms used to overflow the stack when evaluated.
#[test]
fn long_sum_is_refused_by_name() {
    let sum = vec!["1"; 200_000].join("+");
    let text = own_vehicle(&format!("x = {{ value = \"{sum}\" }}"), "1000");
    let (field, message) = field_error(Description::from_toml(&text, "sum.toml").unwrap_err());
    assert_eq!(field, "parameter 'x'.value");
    assert!(message.contains("nested deeper than 256 levels"), "{message}");
}

/// `n` parameters p1 = 1, p_k = p_(k-1) + 1 (so p_n = n) and the wheelset's
/// mass = p_n·(1000/n).
fn chain(n: usize) -> String {
    let mut extra = String::from("p1 = { value = 1 }\n");
    for k in 2..=n {
        extra.push_str(&format!("p{k} = {{ value = \"p{} + 1\" }}\n", k - 1));
    }
    own_vehicle(&extra, &format!("\"p{n} * {}\"", 1000.0 / n as f64))
}

/// A chain of 20 000 parameters used to overflow the stack in the
/// resolution; it is now refused by count, and a chain at the limit resolves
/// on a thread with a 256 KiB stack (the recursive resolution needed
/// several MiB for it).
#[test]
fn parameter_chains_are_bounded_and_resolved_without_recursion() {
    let (field, message) = field_error(Description::from_toml(&chain(20_000), "chain.toml").unwrap_err());
    assert_eq!(field, "parameters");
    assert!(message.contains("limits::MAX_PARAMETERS") && message.contains("20012"), "{message}");
    let n = limits::MAX_PARAMETERS - 12; // the own vehicle has 12 parameters besides the chain
    let text = chain(n);
    let value = std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(move || {
            let d = Description::from_toml(&text, "chain.toml").unwrap();
            Assembly::new(&d).unwrap().params.get(&format!("p{n}")).unwrap()
        })
        .unwrap()
        .join()
        .unwrap();
    assert_eq!(value, n as f64);
}

/// Arrays and inline tables nested 30 000 deep are refused by the TOML
/// reader's own depth limit, as a syntax error whose quoted line is cut.
#[test]
fn deeply_nested_toml_is_a_syntax_error() {
    for junk in [format!("{}{}", "[".repeat(30_000), "]".repeat(30_000)), format!("{}1{}", "{a = ".repeat(30_000), "}".repeat(30_000))] {
        let text = format!("{}\njunk = {junk}\n", own_vehicle("", "1000"));
        match Description::from_toml(&text, "deep.toml").unwrap_err() {
            VehicleError::Syntax { message, .. } => {
                assert!(message.contains("recursion"), "{message}");
                assert!(message.lines().all(|l| l.chars().count() <= 201), "a line of the message is not cut");
            }
            other => panic!("{other:?}"),
        }
    }
}

/// Self- and mutually recursive parameters stay refused, by name.
#[test]
fn cycles_are_still_refused() {
    let text = own_vehicle("a = { value = \"b + 1\" }\nb = { value = \"c\" }\nc = { value = \"a * 2\" }", "1000");
    let (field, message) = field_error(Description::from_toml(&text, "cycle.toml").unwrap_err());
    assert_eq!(field, "parameter 'a'");
    assert_eq!(message, "depends on itself: a -> b -> c -> a");
}

/// The value of the nested expression built by [`nested`], worked out
/// alongside it: wrappers applied from the inside out.
#[derive(Debug, Clone)]
enum Wrap {
    Parens,
    Neg,
    /// `2 ^ (e)`... written as `1 ^ e`: always 1 and finite.
    PowerOfOne,
    /// `(e) * 1`.
    TimesOne,
}

fn nested(wraps: &[Wrap]) -> (String, f64, usize) {
    // depth: the parser's levels and the tree's depth as the limit counts them.
    let (mut text, mut value) = ("3".to_string(), 3.0f64);
    let (mut tree, mut nest) = (1usize, 0usize);
    let mut worst = 1usize;
    for w in wraps {
        match w {
            Wrap::Parens => {
                text = format!("({text})");
                nest += 1;
            }
            Wrap::Neg => {
                text = format!("-({text})");
                value = -value;
                nest += 2;
                tree += 1;
            }
            Wrap::PowerOfOne => {
                text = format!("1^({text})");
                value = 1.0;
                nest += 2;
                tree += 1;
            }
            Wrap::TimesOne => {
                text = format!("({text})*1");
                nest += 1;
                tree += 1;
            }
        }
        worst = worst.max(tree).max(nest);
    }
    (text, value, worst)
}

fn wrap() -> impl Strategy<Value = Wrap> {
    prop_oneof![Just(Wrap::Parens), Just(Wrap::Neg), Just(Wrap::PowerOfOne), Just(Wrap::TimesOne)]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    /// Nested expressions read iff their depth (counted here) is within the
    /// limit, and then give the value worked out with them.
    #[test]
    fn nested_expressions_read_iff_within_the_limit(wraps in prop::collection::vec(wrap(), 0..400)) {
        let (text, value, depth) = nested(&wraps);
        match railfmu::expr::Expr::parse(&text) {
            Ok(e) => {
                prop_assert!(depth <= limits::MAX_EXPRESSION_DEPTH, "depth {depth} accepted: {text}");
                prop_assert_eq!(e.eval(&|_| None).unwrap(), value);
            }
            Err(railfmu::expr::ExprError::TooDeep { .. }) => prop_assert!(depth > limits::MAX_EXPRESSION_DEPTH, "depth {depth} refused"),
            Err(other) => prop_assert!(false, "{other}"),
        }
    }

    /// A sum of n terms reads iff n ≤ 256 and gives the left-to-right sum.
    #[test]
    fn long_sums_read_iff_within_the_limit(terms in prop::collection::vec(0.0..1e3f64, 1..600)) {
        let text = terms.iter().map(|t| format!("({t:?})")).collect::<Vec<_>>().join(" + ");
        let expected = terms.iter().skip(1).fold(terms[0], |acc, t| acc + t);
        match railfmu::expr::Expr::parse(&text) {
            Ok(e) => {
                prop_assert!(terms.len() <= limits::MAX_EXPRESSION_DEPTH);
                prop_assert_eq!(e.eval(&|_| None).unwrap(), expected);
            }
            Err(e) => {
                prop_assert!(terms.len() > limits::MAX_EXPRESSION_DEPTH, "{} terms refused: {e}", terms.len());
                prop_assert!(e.to_string().contains("nested deeper than 256 levels"));
            }
        }
    }

    /// Parameter chains of any length resolve to their length (p_k = k)
    /// while the count is within the limit, and are refused by count beyond.
    #[test]
    fn parameter_chains_resolve_to_their_length(n in 1usize..4200) {
        match Description::from_toml(&chain(n), "chain.toml") {
            Ok(d) => {
                prop_assert!(n + 12 <= limits::MAX_PARAMETERS);
                prop_assert_eq!(Assembly::new(&d).unwrap().params.get(&format!("p{n}")), Some(n as f64));
            }
            Err(e) => {
                prop_assert!(n + 12 > limits::MAX_PARAMETERS, "{n}: {e}");
                prop_assert!(e.to_string().contains("MAX_PARAMETERS"), "{e}");
            }
        }
    }
}

// ---------------------------------------------------------------------------
// File sizes and counts
// ---------------------------------------------------------------------------

/// A 28 MB file of 10⁶ parameters used to take 1.9 GB and 30 s; a 2 MB file
/// of 20 000 wheelsets passed 2.8 GB in `export`. Both are now refused by
/// size before they are read, naming the limit and the size.
#[test]
fn oversized_vehicle_files_are_refused_before_reading() {
    let dir = temp_dir("size");
    let mut text = own_vehicle("", "1000");
    let body = "[[wheelset]]\nname = \"wX\"\n";
    while text.len() as u64 <= limits::MAX_VEHICLE_FILE_BYTES {
        text.push_str(body);
    }
    let path = dir.join("huge.toml");
    std::fs::write(&path, &text).unwrap();
    let e = vehicle::load(path.to_str().unwrap()).unwrap_err().to_string();
    assert!(e.contains(&format!("{} bytes", text.len())) && e.contains("MAX_VEHICLE_FILE_BYTES"), "{e}");
    // The CLI says the same and fails.
    let out = cli_common::railfmu_in(&dir, &["eigen", "huge.toml"]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("MAX_VEHICLE_FILE_BYTES"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// 65 wheelsets in a small file: refused by count (limits::MAX_WHEELSETS =
/// 64); so are 20 000 wheelsets (the issue's file that took 2.8 GB in
/// `export`), written compactly enough to pass the size limit, before any
/// matrix is built.
#[test]
fn too_many_wheelsets_are_refused_by_count() {
    for n in [65usize, 20_000] {
        let mut text = own_vehicle("", "1000");
        for k in 2..=n {
            text.push_str(&format!("[[wheelset]]\nname=\"w{k}\"\n"));
        }
        assert!(text.len() as u64 <= limits::MAX_VEHICLE_FILE_BYTES, "{} bytes", text.len());
        let (field, message) = field_error(Description::from_toml(&text, "many.toml").unwrap_err());
        assert_eq!(field, "wheelset");
        assert_eq!(message, format!("{n} entries: more than the limit of 64 (limits::MAX_WHEELSETS)"));
    }
}

/// A measured alignment file of one sample more than
/// limits::MAX_ALIGNMENT_SAMPLES is refused at the line of that sample; a
/// track of one section more than limits::MAX_TRACK_SECTIONS by count; a
/// track text above limits::MAX_TRACK_FILE_BYTES by size.
#[test]
fn track_inputs_are_bounded() {
    use railfmu::track::{TrackError, TrackSpec, file::parse_alignment};
    let n = limits::MAX_ALIGNMENT_SAMPLES + 1;
    let text: String = (0..n).map(|k| format!("{k} 0\n")).collect();
    match parse_alignment(&text, Path::new("long.csv")) {
        Err(TrackError::AlignmentFile { line, reason, .. }) => {
            assert_eq!(line, n);
            assert!(reason.contains("MAX_ALIGNMENT_SAMPLES") && reason.contains(&format!("{n} entries")), "{reason}");
        }
        other => panic!("{:?}", other.map(|p| p.len())),
    }
    // One sample fewer reads, every sample.
    assert_eq!(parse_alignment(&text[..text.len() - format!("{} 0\n", n - 1).len()], Path::new("ok.csv")).unwrap().len(), n - 1);
    let section = "[[section]]\nkind = \"tangent\"\nlength = 1.0\n";
    let spec = TrackSpec::from_toml_str(&section.repeat(limits::MAX_TRACK_SECTIONS + 1), Path::new("t.toml")).unwrap();
    let e = spec.layout_sections().unwrap_err().to_string();
    assert!(e.contains("MAX_TRACK_SECTIONS") && e.contains("10001 entries"), "{e}");
    let spec = TrackSpec::from_toml_str(&section.repeat(limits::MAX_TRACK_SECTIONS), Path::new("t.toml")).unwrap();
    assert_eq!(spec.layout_sections().unwrap().len(), limits::MAX_TRACK_SECTIONS);
    let big = format!("{}{}", section, "#".repeat(limits::MAX_TRACK_FILE_BYTES as usize));
    let e = TrackSpec::from_toml_str(&big, Path::new("big.toml")).unwrap_err().to_string();
    assert!(e.contains("MAX_TRACK_FILE_BYTES"), "{e}");
}

// ---------------------------------------------------------------------------
// Physical ranges: one validation for every command
// ---------------------------------------------------------------------------

/// m = 1e-310, W = 1e300 and a speed of 1e300 used to give NaN eigenvalues
/// with exit 0 from `eigen` and "no bifurcation" from `critical-speed`, and
/// an FMU that cannot instantiate from `export`. The vehicle's validation
/// now refuses each, naming the field and the allowed range, for the own
/// vehicle and a built-in.
#[test]
fn extreme_vehicle_numbers_are_refused_by_every_command() {
    let cases: [(&str, &str); 3] = [("1e-310", "mass"), ("1000", "W"), ("1000", "speed")];
    let dir = temp_dir("extreme");
    for (k, (mass, field)) in cases.iter().enumerate() {
        let mut text = own_vehicle("", mass);
        if *field == "W" {
            text = text.replace("W = { value = 1.0e5 }", "W = { value = 1e300 }");
        }
        if *field == "speed" {
            text = text.replace("speed = 20.0", "speed = 1e300");
        }
        let e = Description::from_toml(&text, "x.toml").unwrap_err().to_string();
        assert!(e.contains(field) && e.contains("outside the allowed range"), "{field}: {e}");
        let file = format!("v{k}.toml");
        std::fs::write(dir.join(&file), &text).unwrap();
        for cmd in [&["eigen", file.as_str()][..], &["critical-speed", &file], &["root-locus", &file, "--steps", "3"], &["export", &file]] {
            let out = cli_common::railfmu_in(&dir, cmd);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{cmd:?}: {out:?}");
            assert!(err.contains(field) && !String::from_utf8_lossy(&out.stdout).contains("NaN"), "{cmd:?}: {err}");
        }
    }
    // A built-in with --set: the same refusal.
    let out = cli_common::railfmu_in(&dir, &["eigen", "wickens-three-axle", "--set", "m=1e-310"]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("mass"), "{out:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// One value just outside each range, in the own vehicle: refused with the
/// field and "outside the allowed range"; the same value moved just inside
/// the range reads (the limits are those of src/limits.rs, written out).
#[test]
fn each_range_is_refused_just_outside_and_accepted_just_inside() {
    // (text replaced, just outside, just inside, the field the refusal names)
    let cases: [(&str, &str, &str, &str); 9] = [
        ("I = { value = 600 }", "I = { value = 1e-7 }", "I = { value = 1e-6 }", ".yaw_inertia: "),
        ("r0 = { value = 0.5 }", "r0 = { value = 11 }", "r0 = { value = 10 }", ".r0: "),
        ("lambda = { value = 0.2 }", "lambda = { value = 1001 }", "lambda = { value = 1000 }", ".lambda: "),
        ("W = { value = 1.0e5 }", "W = { value = 1.1e8 }", "W = { value = 1e8 }", ".W: "),
        ("f22 = { value = 1.0e7 }", "f22 = { value = 1.1e11 }", "f22 = { value = 1e11 }", ".f22: "),
        ("stiffness = 2.0e5", "stiffness = 1.1e15", "stiffness = 1e15", ".stiffness: "),
        ("kind = \"lateral\"\na = \"w1\"", "kind = \"lateral\"\na = \"w1\"\nx = 1001", "kind = \"lateral\"\na = \"w1\"\nx = 1000", ".x: "),
        ("speed = 20.0", "speed = 0.09", "speed = 0.1", "speed: "),
        ("speed = 20.0", "speed = 501", "speed = 500", "speed: "),
    ];
    for (from, outside, inside, field) in cases {
        let base = own_vehicle("", "1000");
        assert!(base.contains(from), "{from}");
        let e = Description::from_toml(&base.replace(from, outside), "out.toml").unwrap_err().to_string();
        assert!(e.contains(field) && e.contains("outside the allowed range"), "{outside}: {e}");
        Description::from_toml(&base.replace(from, inside), "in.toml").unwrap_or_else(|e| panic!("{inside}: {e}"));
    }
    // The mass, both ends.
    for (mass, ok) in [("9e-4", false), ("1e-3", true), ("1e7", true), ("1.1e7", false)] {
        let r = Description::from_toml(&own_vehicle("", mass), "m.toml");
        assert_eq!(r.is_ok(), ok, "mass {mass}: {r:?}");
    }
}

/// A parameter given through the FMU (fmi2SetReal of a tunable vehicle
/// parameter before initialisation) is checked by the same validation:
/// Simulation::initialize refuses m = 1e-310 by field and range.
#[test]
fn parameters_set_through_the_fmu_are_validated_too() {
    let mut sim = Simulation::new(vehicle::load("wickens-three-axle").unwrap()).unwrap();
    if let Some(vr) = sim.vr("m") {
        let set = sim.set_real(vr, 1e-310);
        let init = sim.initialize();
        let e = set.err().map(|e| e.to_string()).or(init.err().map(|e| e.to_string())).expect("m = 1e-310 accepted");
        assert!(e.contains(".mass: ") && e.contains("outside the allowed range"), "{e}");
    } else {
        panic!("wickens-three-axle has no FMU parameter m");
    }
}

/// Where the eigenvalue problem itself fails (a matrix with NaN, built here
/// by hand since no valid vehicle gives one), the `try_` analyses return an
/// error naming the speed instead of NaN eigenvalues or "no bifurcation".
#[test]
fn failed_eigenvalue_problems_are_errors() {
    let asm = Assembly::new(&Description::from_toml(&own_vehicle("", "1000"), "own.toml").unwrap()).unwrap();
    let mut model = LinearModel::new(&asm);
    // The valid model: finite eigenvalues, no error.
    assert!(eigen::try_eigenvalues(&model, 20.0).unwrap().iter().all(|e| e.re.is_finite()));
    model.susp_stiffness[(0, 0)] = f64::NAN;
    let e = eigen::try_eigenvalues(&model, 20.0).unwrap_err().to_string();
    assert!(e.starts_with("at V = 20 m/s: the state matrix has the entry NaN"), "{e}");
    assert!(stability::try_critical_speeds(&model, 100.0).is_err());
    assert!(stability::try_modes(&model, 10.0, false).is_err());
    assert!(stability::try_root_locus(&model, &[1.0, 2.0]).is_err());
    assert!(stability::try_unstable_count(&model, 5.0).is_err());
    // The infallible forms still mark the failure with NaN, never a number.
    assert!(eigen::eigenvalues(&model, 20.0).iter().all(|e| e.re.is_nan()));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    /// The claim of src/limits.rs: a vehicle whose numbers lie inside the
    /// ranges gives a finite state matrix (entries within ±1e150, what the
    /// eigen-solver takes) at every accepted speed. Numbers are drawn
    /// log-uniformly over each whole range, ends included; the eigenvalues
    /// are then finite or a named error, never NaN.
    #[test]
    fn numbers_inside_the_ranges_give_finite_matrices(
        mass in -3.0..=7.0f64, inertia in -6.0..=10.0f64, creep in 0.0..=11.0f64,
        stiffness in 0.0..=15.0f64, speed in (-1.0f64..=500f64.log10()), r0 in -3.0..=1.0f64,
    ) {
        let p10 = |e: f64| 10f64.powf(e);
        // Rounding of 10^x may step just outside an end: clamp to the range.
        let (m, i, f, k, v, r) = (
            p10(mass).clamp(limits::MIN_MASS, limits::MAX_MASS),
            p10(inertia).clamp(limits::MIN_INERTIA, limits::MAX_INERTIA),
            p10(creep).min(limits::MAX_CREEP_COEFFICIENT),
            p10(stiffness).min(limits::MAX_STIFFNESS),
            p10(speed).clamp(limits::MIN_SPEED, limits::MAX_SPEED),
            p10(r0).clamp(limits::MIN_WHEEL_DIMENSION, limits::MAX_WHEEL_DIMENSION),
        );
        let text = own_vehicle("", &format!("{m:e}"))
            .replace("I = { value = 600 }", &format!("I = {{ value = {i:e} }}"))
            .replace("f11 = { value = 1.0e7 }", &format!("f11 = {{ value = {f:e} }}"))
            .replace("f22 = { value = 1.0e7 }", &format!("f22 = {{ value = {f:e} }}"))
            .replace("stiffness = 2.0e5", &format!("stiffness = {k:e}"))
            .replace("r0 = { value = 0.5 }", &format!("r0 = {{ value = {r:e} }}"));
        let d = Description::from_toml(&text, "in-range.toml").map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        let model = LinearModel::new(&d.assemble().unwrap());
        let s = model.state_matrix(v);
        prop_assert!(eigen::check_matrix(&s).is_ok(), "m {m:e}, I {i:e}, f {f:e}, k {k:e}, V {v}, r0 {r:e}: {:?}", eigen::check_matrix(&s));
        if let Ok(ev) = eigen::try_eigenvalues(&model, v) {
            prop_assert!(ev.iter().all(|e| e.re.is_finite() && e.im.is_finite()));
        }
    }
}

// ---------------------------------------------------------------------------
// FMI inputs and steps
// ---------------------------------------------------------------------------

/// V = 1e300, 5e-324 or 1e-300 used to be accepted, after which ten steps
/// returned OK with NaN outputs. Every input is now checked against its
/// range (the min and max of the variable table), for a built-in and the
/// own vehicle, linear and nonlinear.
#[test]
fn inputs_outside_their_range_are_refused() {
    let own = Description::from_toml(&own_vehicle("", "1000"), "own.toml").unwrap();
    let mut coned = own.clone();
    coned.contact = Some(vehicle::ContactSpec::coned("shen-hedrick-elkins"));
    for desc in [vehicle::load("wickens-three-axle").unwrap(), own, coned] {
        let mut sim = Simulation::new(desc.clone()).unwrap();
        let vr = |sim: &Simulation, n: &str| sim.vr(n).unwrap();
        for (name, bad, good) in [
            ("V", 1e300, 499.0),
            ("V", 5e-324, 0.1),
            ("V", 1e-300, 30.0),
            ("track.curvature", 1.0, 1.0 / 150.0),
            ("track.cant", 0.5, 0.1),
            ("track.y0", 2.0, 0.01),
            ("wheelset[1].steer_torque", 1e9, 1e3),
        ] {
            let e = sim.set_real(vr(&sim, name), bad).unwrap_err().to_string();
            assert!(e.contains(&format!("'{name}'")) && e.contains("outside the valid range"), "{}: {name} = {bad}: {e}", desc.name);
            sim.set_real(vr(&sim, name), good).unwrap();
        }
        if desc.contact.is_some() {
            assert!(sim.set_real(vr(&sim, "mu"), 5.0).is_err());
            assert!(sim.set_real(vr(&sim, "wheelset[1].torque"), -1e8).is_err());
        }
    }
}

/// A saved state with NaN or an input out of range (a corrupted blob) is
/// refused by `set_state` instead of stepping on to NaN outputs.
#[test]
fn untrusted_states_are_checked() {
    let mut sim = Simulation::new(vehicle::load("wickens-wheelset").unwrap()).unwrap();
    sim.initialize().unwrap();
    let good = sim.state().clone();
    let mut bad = good.clone();
    bad.x[0] = f64::NAN;
    assert!(sim.set_state(&bad).unwrap_err().to_string().contains("wheelset[1].y"));
    let mut bad = good.clone();
    bad.values[sim.vr("V").unwrap() as usize] = 1e300;
    assert!(sim.set_state(&bad).unwrap_err().to_string().contains("'V'"));
    sim.set_state(&good).unwrap();
}

// ---------------------------------------------------------------------------
// Profiles
// ---------------------------------------------------------------------------

/// Every file in data/profiles still reads.
#[test]
fn all_project_profiles_read() {
    let mut n = 0;
    for entry in std::fs::read_dir(data_common::profiles_dir()).unwrap() {
        let p = entry.unwrap().path();
        read_profile(&p, None).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        n += 1;
    }
    assert!(n >= 8, "{n} profiles");
}

/// The lines of the point block of a SIMPACK file: (index of the line, text).
fn point_lines(text: &str) -> Vec<usize> {
    let lines: Vec<&str> = text.lines().collect();
    let start = lines.iter().position(|l| l.trim() == "point.begin").unwrap() + 1;
    let end = lines.iter().position(|l| l.trim() == "point.end").unwrap();
    (start..end).filter(|&i| !lines[i].trim().is_empty() && !lines[i].trim().starts_with('!')).collect()
}

/// Ten points of the S1002 wheel in reverse order used to be accepted (the
/// right contact angle at y = −10 mm then became 64.6° instead of 45.9°):
/// the first line that goes back is named.
#[test]
fn points_out_of_order_are_refused_with_their_line() {
    let path = data_common::profile("MBench_S1002_v3.prw");
    let text = std::fs::read_to_string(&path).unwrap();
    let pts = point_lines(&text);
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let k0 = pts.len() / 2;
    let chosen: Vec<usize> = pts[k0..k0 + 10].to_vec();
    let reversed: Vec<String> = chosen.iter().rev().map(|&i| lines[i].clone()).collect();
    for (&i, t) in chosen.iter().zip(reversed) {
        lines[i] = t;
    }
    match parse_simpack(&lines.join("\n"), &path, ProfileKind::Wheel) {
        Err(ProfileError::Parse { line, reason, .. }) => {
            // The 1-based line of the first moved point, or of the one after it.
            assert!((chosen[0] + 1..=chosen[1] + 1).contains(&line), "line {line}, moved {chosen:?}");
            assert!(reason.contains("goes back along the profile"), "{reason}");
        }
        other => panic!("accepted or wrong error: {other:?}"),
    }
}

/// A spike of 1e300 outside the contact range, and a profile in m read as
/// mm or in mm read as m, are refused with the line or the hint.
#[test]
fn spikes_and_wrong_units_are_refused() {
    let path = data_common::profile("MBench_UIC60_v3.prr");
    let text = std::fs::read_to_string(&path).unwrap();
    let pts = point_lines(&text);
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let i = pts[2];
    lines[i] = format!("{} 1e300", lines[i].split_whitespace().next().unwrap());
    match parse_simpack(&lines.join("\n"), &path, ProfileKind::Rail) {
        Err(ProfileError::Parse { line, reason, .. }) => {
            assert_eq!(line, i + 1);
            assert!(reason.contains("spike"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    // A CSV rail head 60 mm wide written in m (read as mm: 0.06 mm wide).
    let head: Vec<String> = (0..=30).map(|k| format!("{:.4}, {:.6}", -0.03 + 0.002 * k as f64, 0.0)).collect();
    let e = parse_csv(&head.join("\n"), Path::new("m.csv"), ProfileKind::Rail).unwrap_err().to_string();
    assert!(e.contains("a profile in m read as mm?"), "{e}");
    // The same in mm read as m by a SIMPACK file with units.len.f = 1.
    let mm: Vec<String> = (0..=30).map(|k| format!("{} 0", -30 + 2 * k)).collect();
    let simpack = format!(
        "header.begin\ntype = 0\nheader.end\nspline.begin\nunits.len.f = 1\npoint.begin\n{}\npoint.end\nspline.end\n",
        mm.join("\n")
    );
    let e = parse_simpack(&simpack, Path::new("mm.prr"), ProfileKind::Rail).unwrap_err().to_string();
    assert!(e.contains("a profile in mm read as m?"), "{e}");
    // And the same head in mm as it should be: read.
    assert!(
        parse_csv(&mm.iter().map(|l| l.replace(' ', ",")).collect::<Vec<_>>().join("\n"), Path::new("ok.csv"), ProfileKind::Rail).is_ok()
    );
}

/// A profile of limits::MAX_PROFILE_POINTS points (a straight head 200 mm
/// wide in 0.01 mm steps) reads; one point more is refused at its line.
#[test]
fn profile_point_count_is_bounded() {
    let csv = |n: usize| (0..n).map(|k| format!("{:.2}, 0\n", -100.0 + 0.01 * k as f64)).collect::<String>();
    let n = limits::MAX_PROFILE_POINTS;
    assert_eq!(parse_csv(&csv(n), Path::new("n.csv"), ProfileKind::Rail).unwrap().points.len(), n);
    match parse_csv(&csv(n + 1), Path::new("n1.csv"), ProfileKind::Rail) {
        Err(ProfileError::Parse { line, reason, .. }) => {
            assert_eq!(line, n + 1);
            assert!(reason.contains("MAX_PROFILE_POINTS"), "{reason}");
        }
        other => panic!("{:?}", other.map(|p| p.points.len())),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    /// Two points of a real profile swapped (any two, at least two apart)
    /// make the polyline go back: refused, with a line between them.
    #[test]
    fn swapped_profile_points_are_refused(a in 0.0..1.0f64, gap in 2usize..50) {
        let path = data_common::profile("MBench_UIC60_v3.prr");
        let text = std::fs::read_to_string(&path).unwrap();
        let pts = point_lines(&text);
        let i = ((pts.len() - gap - 1) as f64 * a) as usize;
        let (p, q) = (pts[i], pts[i + gap]);
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        lines.swap(p, q);
        match parse_simpack(&lines.join("\n"), &path, ProfileKind::Rail) {
            Err(ProfileError::Parse { line, .. }) => prop_assert!((p + 1..=q + 2).contains(&line), "line {line}, swapped {} and {}", p + 1, q + 1),
            other => prop_assert!(false, "swap of lines {} and {}: {other:?}", p + 1, q + 1),
        }
    }
}
