//! The log categories a partner chooses, checked through the real shared
//! library with a host that counts its logger calls: `loggingOn` gives the
//! errors, warnings and events and no line per call; the call trace comes
//! only in `logCalls` (or with `logAll`, or with fmi2SetDebugLogging and no
//! categories, as FMI 2.0 §2.1.5 prescribes); the XML's LogCategories name
//! exactly the categories fmi2SetDebugLogging accepts.
//!
//! `cargo test` does not build the cdylib: run
//! `cargo build --release && cargo test --release --test fmi_logging`.

mod fmi_common;

use fmi_common::*;
use railfmu::{export, vehicle};

const H: f64 = 1e-3;

/// An instance of `fmu` with `loggingOn` as given.
fn slave(fmu: &Fmu, logging_on: bool) -> Slave {
    let mut args = Args::new(fmu);
    args.logging_on = logging_on;
    instantiate(&args).unwrap_or_else(|log| panic!("fmi2Instantiate failed: {log:?}"))
}

/// A co-simulation loop as a host runs it: inputs set, one step, outputs
/// read, `n` times.
fn cosimulate(s: &Slave, fmu: &Fmu, n: usize) {
    let (y0, y) = (fmu.vr("track.y0"), fmu.vr("wheelset[1].y"));
    for k in 0..n {
        let t = k as f64 * H;
        assert_eq!(s.set_real(&[y0], &[1e-3 * (t * 3.0).sin()]), OK);
        assert_eq!(s.do_step(t, H), OK, "step {k}");
        s.reals(&[y]);
    }
}

#[test]
fn logging_on_writes_no_line_per_call_in_a_ten_second_run() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = slave(&fmu, true);
    s.init(&[], Some(10.0));
    cosimulate(&s, &fmu, 10_000);
    assert_eq!(s.terminate(), OK);
    // 30 000 calls in the loop; the logger heard only the four events.
    let log = s.log.take();
    let texts: Vec<&str> = log.iter().map(|m| m.text.as_str()).collect();
    assert_eq!(log.len(), 4, "{texts:?}");
    for (m, start) in log.iter().zip(["fmi2Instantiate", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate"]) {
        assert!(m.text.starts_with(start), "{texts:?}");
        assert_eq!((m.status, m.category.as_str()), (OK, "logEvents"), "{m:?}");
    }
    s.log.assert_formats();
}

#[test]
fn the_call_trace_is_in_log_calls_only() {
    let fmu = Fmu::new("wickens-three-axle");
    let s = slave(&fmu, true);
    s.init(&[], None);
    s.log.take();
    // logCalls alone: two lines per step (the call and its arguments), no events.
    assert_eq!(s.set_debug_logging(true, &["logCalls"]), OK);
    assert_eq!(s.set_debug_logging(false, &["logEvents"]), OK);
    s.log.take();
    for k in 0..100 {
        assert_eq!(s.do_step(k as f64 * H, H), OK);
    }
    let log = s.log.take();
    assert_eq!(log.len(), 200, "two lines per fmi2DoStep");
    assert!(log.iter().all(|m| m.category == "logCalls" && m.status == OK && m.text.starts_with("fmi2DoStep")), "{:?}", log.first());
    // Off by name: silent again.
    assert_eq!(s.set_debug_logging(false, &["logCalls"]), OK);
    s.log.take();
    assert_eq!(s.do_step(100.0 * H, H), OK);
    assert!(s.log.take().is_empty());
    // logAll switches the trace and the events on.
    assert_eq!(s.set_debug_logging(true, &["logAll"]), OK);
    assert_eq!(s.do_step(101.0 * H, H), OK);
    assert_eq!(s.reset(), OK);
    let cats: Vec<String> = s.log.take().into_iter().map(|m| m.category).collect();
    assert!(cats.iter().any(|c| c == "logCalls") && cats.iter().any(|c| c == "logEvents"), "{cats:?}");
    // No categories: every category, the trace included (FMI 2.0).
    assert_eq!(s.set_debug_logging(false, &[]), OK);
    s.log.take();
    s.init(&[], None);
    assert!(s.log.take().is_empty(), "all off");
    assert_eq!(s.set_debug_logging(true, &[]), OK);
    assert_eq!(s.do_step(0.0, H), OK);
    assert_eq!(s.log.take().iter().filter(|m| m.category == "logCalls").count(), 2);
    s.log.assert_formats();
}

#[test]
fn errors_are_logged_whatever_the_categories() {
    let fmu = Fmu::new("wickens-three-axle");
    for logging_on in [false, true] {
        let s = slave(&fmu, logging_on);
        s.init(&[], None);
        assert_eq!(s.set_debug_logging(false, &["logStatusError", "logStatusWarning", "logEvents", "logCalls"]), OK);
        s.log.take();
        assert_eq!(s.do_step(5.0, H), ERROR, "not the current time");
        let log = s.log.take();
        assert_eq!(log.len(), 1, "{log:?}");
        assert_eq!((log[0].status, log[0].category.as_str()), (ERROR, "logStatusError"));
        assert!(log[0].text.contains("fmi2DoStep") && log[0].text.contains("current time"), "{}", log[0].text);
    }
}

/// The names under LogCategories (read from the XML, not from the code's
/// table) are each accepted by fmi2SetDebugLogging, each with a
/// description; a name not in the XML is refused with the list.
#[test]
fn the_xml_names_exactly_the_categories_the_fmu_accepts() {
    let fmu = Fmu::new("wickens-three-axle");
    let xml = export::model_description_of(&vehicle::load("wickens-three-axle").unwrap()).unwrap();
    let section = xml.split("<LogCategories>").nth(1).unwrap().split("</LogCategories>").next().unwrap();
    let mut names = Vec::new();
    for line in section.lines().filter(|l| l.contains("<Category ")) {
        let name = line.split("name=\"").nth(1).unwrap().split('"').next().unwrap().to_string();
        let description = line.split("description=\"").nth(1).unwrap().split('"').next().unwrap();
        assert!(description.len() > 10, "{name} has a description");
        names.push(name);
    }
    for expected in ["logStatusError", "logStatusWarning", "logEvents", "logCalls", "logAll"] {
        assert!(names.iter().any(|n| n == expected), "{expected} in {names:?}");
    }
    let s = slave(&fmu, false);
    for n in &names {
        assert_eq!(s.set_debug_logging(true, &[n]), OK, "{n}");
    }
    assert_eq!(s.set_debug_logging(true, &["logTrace"]), ERROR);
    let m = s.log.expect_last(ERROR, &["unknown log category 'logTrace'"]);
    for n in &names {
        assert!(m.text.contains(n.as_str()), "the refusal lists {n}: {}", m.text);
    }
}
