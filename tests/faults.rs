//! Faults from outside: broken resources, wrong GUIDs, unusable resource
//! URIs, a vehicle that diverges, and exports that cannot be written.
//!
//! `fmi2Instantiate` must return NULL with a logged reason; a diverging
//! vehicle, or a nonlinear one whose wheel lifts, must end with fmi2Discard,
//! Terminated = true and a message, never with NaN outputs (Real outputs are
//! read with fmi2GetReal, the Boolean flange flags with fmi2GetBoolean);
//! `railfmu::export::write_fmu` must leave no partial file.
//!
//! On writing failures: CI runs as root, where a chmod 0o555 folder does not
//! stop writes. The test detects that (it tries to write into such a folder)
//! and then relies on failures that hold for root too: an output path whose
//! parent is a regular file (ENOTDIR), a path under /proc (no regular files
//! can be created there), a destination that is a non-empty directory (the
//! temporary file is written in full, then the final rename fails: the
//! cleanup path), and a file-size limit (`ulimit -f`, with SIGXFSZ ignored so
//! that writes fail with EFBIG) standing in for a full disk, which a tmpfs
//! would simulate but cannot be mounted here.
//!
//! Run: `cargo build --release && cargo test --release --test faults`.

#[path = "fmi_common/mod.rs"]
mod fmi_common;

use fmi_common::*;
use std::path::{Path, PathBuf};

const H: f64 = 1e-3;

fn refused_with(args: &Args, parts: &[&str]) {
    match instantiate(args) {
        Ok(_) => panic!("fmi2Instantiate should have refused ({parts:?})"),
        Err(log) => {
            let m = log.last().unwrap_or_else(|| panic!("NULL without a logged reason ({parts:?})"));
            assert_eq!(m.status, ERROR, "{m:?}");
            assert_eq!(m.format, "%s");
            assert!(m.text.starts_with("fmi2Instantiate"), "{:?}", m.text);
            for p in parts {
                assert!(m.text.contains(p), "{:?} lacks {p:?}", m.text);
            }
        }
    }
}

fn three_axle() -> railfmu::vehicle::Description {
    railfmu::vehicle::load("wickens-three-axle").unwrap()
}

#[test]
fn a_missing_resource_file_gives_null_and_a_reason() {
    let fmu = Fmu::with_resource("missing", None, three_axle());
    refused_with(&Args::new(&fmu), &["cannot read the vehicle description", "vehicle.toml"]);
}

#[test]
fn a_corrupt_resource_file_gives_null_and_a_reason() {
    let good = three_axle().to_toml();
    let cases: Vec<(&str, String, &[&str])> = vec![
        ("garbage", "\u{1}\u{2} this is [[ not toml".into(), &["invalid vehicle description", "line"]),
        ("empty", String::new(), &["invalid vehicle description"]),
        ("truncated", good[..good.len() / 2].to_string(), &["invalid vehicle description"]),
        ("binary", String::from_utf8_lossy(&[0xff, 0xfe, 0, 0, 0x80, 0x81]).into_owned(), &["invalid vehicle description"]),
    ];
    for (label, text, parts) in cases {
        let fmu = Fmu::with_resource(label, Some(&text), three_axle());
        refused_with(&Args::new(&fmu), parts);
    }
    // Not UTF-8 at all: the read fails.
    let fmu = Fmu::with_resource("not-utf8", None, three_axle());
    std::fs::write(fmu.resources().join("vehicle.toml"), [0xffu8, 0xfe, 0xfd, b'\n']).unwrap();
    refused_with(&Args::new(&fmu), &["vehicle.toml"]);
}

/// A description edited after export (valid TOML, valid vehicle, another
/// parameter value): its GUID no longer matches modelDescription.xml's.
#[test]
fn a_tampered_resource_file_is_refused_by_its_guid() {
    let desc = three_axle();
    let mut tampered = desc.clone();
    tampered.set("kyd", 0.123e6).unwrap();
    let fmu = Fmu::with_resource("tampered", Some(&tampered.to_toml()), desc.clone());
    assert_eq!(fmu.guid, desc.guid());
    refused_with(&Args::new(&fmu), &["fmuGUID", &desc.guid(), "does not match", &tampered.guid()]);
    // An invalid value in an otherwise well-formed file: the field is named.
    let text = desc.to_toml().replacen("value = 0.7", "value = -0.7", 1);
    assert_ne!(text, desc.to_toml(), "the test edits a value");
    let fmu = Fmu::with_resource("invalid-value", Some(&text), desc);
    refused_with(&Args::new(&fmu), &["vehicle.toml"]);
}

#[test]
fn a_guid_mismatch_gives_null_and_both_guids() {
    let fmu = Fmu::new("wickens-three-axle");
    let mut args = Args::new(&fmu);
    args.guid = Some("{00000000-0000-0000-0000-000000000000}".into());
    refused_with(&args, &["fmuGUID {00000000-0000-0000-0000-000000000000}", &fmu.guid, "does not match"]);
    let other = Fmu::new("wickens-wheelset");
    args.guid = Some(other.guid.clone());
    refused_with(&args, &[&other.guid, &fmu.guid]);
    args.guid = Some(String::new());
    refused_with(&args, &["fmuGUID", "does not match"]);
}

#[test]
fn unusable_resource_locations_give_null_and_a_reason() {
    let fmu = Fmu::new("wickens-three-axle");
    let nowhere = format!("file://{}", percent_encode("/nonexistent/railfmu/resources"));
    let file_as_dir = format!("{}/vehicle.toml", fmu.uri()); // a file, used as the folder
    let cases: Vec<(String, &[&str])> = vec![
        ("http://example.com/resources".into(), &["fmuResourceLocation"]),
        ("file://otherhost/tmp/resources".into(), &["fmuResourceLocation"]),
        ("resources".into(), &["fmuResourceLocation"]),
        ("".into(), &["fmuResourceLocation"]),
        ("file:///tmp/%zz".into(), &["fmuResourceLocation"]),
        ("file:///tmp/%00x".into(), &["fmuResourceLocation"]),
        (nowhere, &["cannot read the vehicle description", "/nonexistent/railfmu/resources"]),
        (file_as_dir, &["cannot read the vehicle description"]),
    ];
    for (uri, parts) in cases {
        let mut args = Args::new(&fmu);
        args.uri = Some(uri.clone());
        refused_with(&args, parts);
    }
    // NULL arguments.
    let mut args = Args::new(&fmu);
    args.uri = None;
    refused_with(&args, &["fmuResourceLocation", "NULL"]);
    let mut args = Args::new(&fmu);
    args.guid = None;
    refused_with(&args, &["fmuGUID", "NULL"]);
    let mut args = Args::new(&fmu);
    args.fmu_type = MODEL_EXCHANGE;
    refused_with(&args, &["co-simulation only"]);
}

/// The outputs of the FMU's vehicle by type: (Reals, Booleans). Each type
/// is read with its own getter (fmi2GetReal refuses a Boolean).
fn outputs(fmu: &Fmu) -> (Vec<Vr>, Vec<Vr>) {
    use railfmu::simulation::{Causality, VarType};
    let sim = railfmu::simulation::Simulation::new(fmu.desc.clone()).unwrap();
    let of = |t: VarType| -> Vec<Vr> {
        sim.variables().iter().filter(|v| v.causality == Causality::Output && v.var_type == t).map(|v| v.vr).collect()
    };
    (of(VarType::Real), of(VarType::Boolean))
}

/// Every output readable with fmi2OK: the Reals finite, the Booleans
/// fmi2True or fmi2False (`Slave::booleans` asserts both the status and the
/// value). Returns the Booleans.
fn finite_outputs(s: &Slave, (reals, booleans): &(Vec<Vr>, Vec<Vr>), what: &str) -> Vec<bool> {
    let v = s.reals(reals);
    assert!(v.iter().all(|x| x.is_finite()), "{what}: non-finite output {v:?}");
    if booleans.is_empty() { Vec::new() } else { s.booleans(booleans) }
}

/// Far above V_B the linear model diverges: the step where a lateral
/// displacement leaves the model's validity returns fmi2Discard with the
/// reason; Terminated is true; no output is ever NaN or infinite.
#[test]
fn a_diverging_vehicle_ends_with_discard_terminated_and_finite_outputs() {
    let mut desc = three_axle();
    desc.apply_settings(&["kt=0.1e6".into(), "kyd=0.1e6".into()]).unwrap();
    let fmu = Fmu::with_resource("diverge", Some(&desc.to_toml()), desc);
    let outs = outputs(&fmu);
    assert!(outs.1.is_empty(), "the linear model has no Boolean output");
    for (speed, h) in [(150.0, H), (150.0, 0.05), (400.0, 0.2)] {
        let s = Slave::new(&fmu, "diverge");
        s.init(&[(fmu.vr("V"), speed), (fmu.vr("wheelset[1].y_start"), 0.005)], None);
        let mut t = 0.0;
        let status = loop {
            let st = s.do_step(t, h);
            finite_outputs(&s, &outs, &format!("V = {speed}, h = {h}, t = {t}"));
            if st != OK || t > 60.0 {
                break st;
            }
            t += h;
        };
        assert_eq!(status, DISCARD, "V = {speed} m/s, h = {h}: diverges");
        s.log.expect_last(DISCARD, &["fmi2DoStep", "the simulation cannot go on", "fmi2Terminated"]);
        assert_eq!(s.boolean_status(TERMINATED), (OK, 1));
        assert_eq!(s.terminate(), OK);
        finite_outputs(&s, &outs, "after fmi2Terminate");
    }
}

/// A nonlinear vehicle whose inner wheels lift: the two-axle vehicle with
/// `load_height = 1.8 m` at 30 m/s in a left curve whose cant deficiency
/// ramps to 6 m/s² over 2 s (tests/simulation_nonlinear.rs: it lifts; the
/// rigid estimate of the threshold is about 4.1 m/s², tests/nonlinear_model.rs).
/// The step on which a wheel lifts returns fmi2Discard with the reason
/// (wheel lift, the left = inner wheel); every output stays readable, the
/// Reals finite and the flange flags Booleans, before and after. The host
/// can then restore a state saved before the lift: from the state at 1 s
/// (3 m/s², where the simulation test runs on) with the curvature held, the
/// FMU steps on with fmi2OK.
#[test]
fn a_lifting_wheel_ends_with_discard_and_an_earlier_state_runs_on() {
    let mut desc = railfmu::vehicle::load("wickens-two-axle").unwrap();
    desc.contact =
        Some(railfmu::vehicle::ContactSpec { load_height: Some(1.8), ..railfmu::vehicle::ContactSpec::coned("shen-hedrick-elkins") });
    let fmu = Fmu::with_resource("lift", Some(&desc.to_toml()), desc);
    let outs = outputs(&fmu);
    assert_eq!(outs.1.len(), 4, "two flange flags per wheelset");
    let (v, h, a_end) = (30.0, 1e-2, 6.0);
    let s = Slave::new(&fmu, "lift");
    s.init(&[(fmu.vr("V"), v)], None);
    let curvature = fmu.vr("track.curvature");
    let kappa = |t: f64| a_end / (v * v) * (t / 2.0).min(1.0);
    let mut saved: FmuState = std::ptr::null_mut();
    let mut t = 0.0;
    let mut status = OK;
    for k in 0..400 {
        t = k as f64 * h;
        if k == 100 {
            assert_eq!(s.get_state(&mut saved), OK);
        }
        assert_eq!(s.set_real(&[curvature], &[kappa(t)]), OK);
        status = s.do_step(t, h);
        finite_outputs(&s, &outs, &format!("t = {t}"));
        if status != OK {
            break;
        }
    }
    assert_eq!(status, DISCARD, "the inner wheel lifts before t = 4 s");
    assert!(t > 1.0, "the lift comes after the saved state (t = {t} s)");
    let m = s.log.expect_last(DISCARD, &["fmi2DoStep", "the simulation cannot go on", "wheel lift", "left wheel", "fmi2Terminated"]);
    assert!(m.text.contains("vertical load"), "{:?}", m.text);
    assert_eq!(s.boolean_status(TERMINATED), (OK, 1));
    finite_outputs(&s, &outs, "after the lift");
    // Back to the state at t = 1 s, curvature held at its value there.
    assert_eq!(s.set_state(saved), OK);
    assert_eq!(s.boolean_status(TERMINATED), (OK, 0));
    assert_eq!(s.set_real(&[curvature], &[kappa(1.0)]), OK);
    for k in 100..300 {
        let t = k as f64 * h;
        assert_eq!(s.do_step(t, h), OK, "t = {t} s after the restore: {:?}", s.log.all().last());
    }
    let q = s.reals(&[fmu.vr("wheelset[1].left.Q"), fmu.vr("wheelset[1].right.Q"), fmu.vr("W")]);
    // Weight transfer onto the outer (right) wheel of the left curve, the axle load kept.
    assert!(q[1] > q[0] && q[0] > 0.0, "Q left {} N, right {} N", q[0], q[1]);
    assert!((q[0] + q[1] - q[2]).abs() <= 1e-6 * q[2], "Q_L + Q_R = {} N, W = {} N", q[0] + q[1], q[2]);
    finite_outputs(&s, &outs, "after the restore");
    assert_eq!(s.free_state(&mut saved), OK);
    assert_eq!(s.terminate(), OK);
}

// ---------------------------------------------------------------------------
// Exports that cannot be written
// ---------------------------------------------------------------------------

fn scratch(label: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railfmu-faults-{label}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).map(|r| r.flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect()).unwrap_or_default();
    v.sort();
    v
}

/// The library to package: any readable file will do for a failed write.
fn library() -> PathBuf {
    let p = library_path();
    if p.exists() { p } else { PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml") }
}

fn set_mode(p: &Path, mode: u32) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(p, std::fs::Permissions::from_mode(mode)).unwrap();
}

#[test]
fn a_failed_export_leaves_no_partial_file() {
    let desc = three_axle();
    let lib = library();

    // 1. A read-only folder (effective for non-root users only).
    let ro = scratch("readonly");
    set_mode(&ro, 0o555);
    let root_like = std::fs::write(ro.join("probe"), b"x").is_ok();
    let _ = std::fs::remove_file(ro.join("probe"));
    let r = railfmu::export::write_fmu(&desc, &lib, &ro.join("v.fmu"));
    if root_like {
        eprintln!("running with write access despite mode 0o555 (root): the read-only case is replaced by the ones below");
        if let Ok(e) = r {
            std::fs::remove_file(e.path).unwrap();
        }
    } else {
        let e = r.expect_err("a read-only folder");
        assert!(e.to_string().contains("cannot write"), "{e}");
    }
    assert_eq!(entries(&ro), Vec::<String>::new(), "nothing left in the read-only folder");
    set_mode(&ro, 0o755);

    // 2. The parent is a regular file.
    let d = scratch("notdir");
    std::fs::write(d.join("plain"), b"not a folder").unwrap();
    let e = railfmu::export::write_fmu(&desc, &lib, &d.join("plain").join("v.fmu")).expect_err("parent is a file");
    assert!(e.to_string().contains("cannot write") && e.to_string().contains("v.fmu"), "{e}");
    assert_eq!(entries(&d), ["plain"]);
    assert_eq!(std::fs::read(d.join("plain")).unwrap(), b"not a folder");

    // 3. Under /proc: no file can be created there, not even by root.
    let e = railfmu::export::write_fmu(&desc, &lib, Path::new("/proc/self/railfmu-fault.fmu")).expect_err("/proc");
    assert!(e.to_string().contains("cannot write"), "{e}");
    assert!(!Path::new("/proc/self/railfmu-fault.fmu").exists());

    // 4. The destination is a non-empty folder: the temporary file is
    //    complete when the rename fails, and must be removed.
    let d = scratch("rename");
    std::fs::create_dir_all(d.join("v.fmu").join("inside")).unwrap();
    let e = railfmu::export::write_fmu(&desc, &lib, &d.join("v.fmu")).expect_err("rename onto a folder");
    assert!(e.to_string().contains("cannot write"), "{e}");
    assert_eq!(entries(&d), ["v.fmu"], "no temporary file left beside it");
    assert_eq!(entries(&d.join("v.fmu")), ["inside"]);

    // 5. An unreadable library: nothing is created.
    let d = scratch("nolib");
    let e = railfmu::export::write_fmu(&desc, &d.join("missing.so"), &d.join("v.fmu")).expect_err("no library");
    assert!(e.to_string().contains("cannot read the FMU library"), "{e}");
    assert_eq!(entries(&d), Vec::<String>::new());

    // 6. An existing FMU is not damaged by a failed export over it (it is
    //    replaced only by a complete file): a successful one, then a failed one.
    let d = scratch("replace");
    let out = d.join("v.fmu");
    railfmu::export::write_fmu(&desc, &lib, &out).expect("a normal export");
    let first = std::fs::read(&out).unwrap();
    assert!(railfmu::export::write_fmu(&desc, &d.join("missing.so"), &out).is_err());
    assert_eq!(std::fs::read(&out).unwrap(), first);
    assert_eq!(entries(&d), ["v.fmu"]);
    for p in [ro, d] {
        let _ = std::fs::remove_dir_all(p);
    }
}

/// A "full disk" by a file-size limit on the CLI's export: the write fails
/// with EFBIG (SIGXFSZ ignored), the CLI reports it, and neither the FMU
/// nor its temporary file remains.
#[test]
fn an_export_that_hits_a_size_limit_leaves_nothing() {
    let cli = library_path().with_file_name("railfmu");
    assert!(cli.exists(), "{} not built: `cargo build --release` first (scripts/test.sh does)", cli.display());
    let d = scratch("fsize");
    let out = d.join("v.fmu");
    let script = format!(
        "trap '' XFSZ; ulimit -f 64; exec '{}' export wickens-three-axle --library '{}' -o '{}'",
        cli.display(),
        library().display(),
        out.display()
    );
    let r = std::process::Command::new("sh").arg("-c").arg(&script).output().expect("sh runs");
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success(), "an FMU of several MB cannot be written under a 64 KiB limit: {stderr}");
    assert!(stderr.contains("cannot write"), "{stderr}");
    assert_eq!(entries(&d), Vec::<String>::new(), "nothing left behind: {stderr}");
    let _ = std::fs::remove_dir_all(d);
}
