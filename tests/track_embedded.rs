//! A track inside the vehicle file (`[track]`): the simulation runs it as it
//! runs the same track given to `Simulation::set_track` (bit for bit, step
//! for step, linear and nonlinear), a bad field is named in the error, the
//! FMU exported with `--track` and a measured alignment file survives the
//! round trip through `inspect --vehicle` with its GUID, and the FMU driven
//! through the shared library by a host that only sets V runs the curve.
//!
//! Run: `cargo build --release && cargo test --release --test track_embedded`
//! (the exporter and the host load `target/release/librailfmu.so`, which
//! `cargo test` does not build).

mod cli_common;
mod fmi_common;

use cli_common::{entries, entry, guid_of, ok, railfmu_in};
use railfmu::simulation::{Causality, SimError, Simulation, StepOutcome};
use railfmu::track::{Track, TrackSpec};
use railfmu::vehicle::{self, Description};
use std::path::{Path, PathBuf};

/// A fresh folder for one test.
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("track_embedded").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A measured alignment file: two wavelengths (23 m, 61 m), 1.5 mm in all,
/// sampled every 0.5 m over 600 m, with a header.
fn write_alignment(path: &Path) {
    let mut text = String::from("s_m,y0_m\n");
    for i in 0..=1200 {
        let s = 0.5 * i as f64;
        let y0 = 1.0e-3 * (std::f64::consts::TAU * s / 23.0).sin() + 0.5e-3 * (std::f64::consts::TAU * s / 61.0 + 1.0).sin();
        text.push_str(&format!("{s},{y0:.9e}\n"));
    }
    std::fs::write(path, text).unwrap();
}

/// A tangent, a cubic transition and a left-hand curve of 1000 m with 60 mm
/// cant, and the measured alignment `alignment` faded in from 5 m.
fn track_text(alignment: &str) -> String {
    format!(
        r#"
[[section]]
kind = "tangent"
length = 30.0

[[section]]
kind = "transition"
length = 40.0
shape = "cubic"
cant_shape = "curvature"

[[section]]
kind = "curve"
length = 2000.0
radius = 1000.0
cant_mm = 60.0

[irregularity]
file = "{alignment}"
start = 5.0
fade_in = 10.0
"#
    )
}

/// Every output's bits after each of `n` steps of `h` at `speed` (all
/// `track.*` inputs left at 0). Each step starts at the simulation's own
/// time, as the FMU's fmi2DoStep does (a k·h computed apart differs from the
/// sum of the steps in the last bits, and with it the distance s).
fn run(sim: &mut Simulation, speed: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
    let outputs: Vec<u32> = sim.variables().iter().filter(|v| v.causality == Causality::Output).map(|v| v.vr).collect();
    sim.set_real(sim.vr("V").unwrap(), speed).unwrap();
    sim.setup_experiment(None, 0.0).unwrap();
    sim.initialize().unwrap();
    (0..n)
        .map(|k| {
            assert_eq!(sim.do_step(sim.time(), h).unwrap(), StepOutcome::Completed, "step {k}");
            outputs.iter().map(|&vr| sim.value(vr).unwrap().to_bits()).collect()
        })
        .collect()
}

/// Asserts two runs are the same bit for bit, naming the first difference.
fn assert_same(a: &[Vec<u64>], b: &[Vec<u64>], sim: &Simulation, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    let names: Vec<&str> = sim.variables().iter().filter(|v| v.causality == Causality::Output).map(|v| v.name.as_str()).collect();
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        if let Some(j) = (0..x.len()).find(|&j| x[j] != y[j]) {
            panic!("{what}: step {k}, {}: {} vs {}", names[j], f64::from_bits(x[j]), f64::from_bits(y[j]));
        }
    }
}

/// The description `desc` with `[track]` = the track file `track`, written as
/// a vehicle file into `dir` and read back (so the `[track]` table is parsed).
fn with_track_table(desc: &Description, track: &Path, dir: &Path, name: &str) -> Description {
    let mut d = desc.clone();
    d.track = Some(TrackSpec::read(track).unwrap());
    let text = d.to_toml();
    assert!(text.contains("[[track.section]]") && text.contains("[track.irregularity]"), "{text}");
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    vehicle::load(path.to_str().unwrap()).unwrap()
}

#[test]
fn a_track_table_runs_as_set_track_bit_for_bit() {
    let dir = scratch("same");
    write_alignment(&dir.join("y0.csv"));
    let track_file = dir.join("curve.toml");
    std::fs::write(&track_file, track_text("y0.csv")).unwrap();
    let coned = {
        let mut d = vehicle::load("manchester-coach").unwrap();
        d.contact = Some(vehicle::ContactSpec::coned("shen-hedrick-elkins"));
        d
    };
    // Linear and nonlinear; 3 s at 30 m/s reach 20 m into the curve.
    for (label, plain, h, n) in [("linear", vehicle::load("manchester-coach").unwrap(), 2e-3, 1500), ("nonlinear", coned, 5e-3, 600)] {
        let embedded = with_track_table(&plain, &track_file, &dir, &format!("{label}.toml"));
        let mut a = Simulation::new_in(embedded.clone(), &dir).unwrap();
        let mut b = Simulation::new_in(plain.clone(), &dir).unwrap();
        b.set_track(Track::from_file(&track_file).unwrap());
        let ra = run(&mut a, 30.0, h, n);
        let rb = run(&mut b, 30.0, h, n);
        assert_same(&ra, &rb, &a, label);
        // The track is really there: on straight track the run differs.
        let mut straight = Simulation::new_in(plain.clone(), &dir).unwrap();
        let rs = run(&mut straight, 30.0, h, n);
        assert_ne!(ra.last(), rs.last(), "{label}: the [track] had no effect");
        // A later set_track replaces the [track]: straight track again.
        let mut replaced = Simulation::new_in(embedded, &dir).unwrap();
        replaced.set_track(Track::straight());
        assert_same(&run(&mut replaced, 30.0, h, n), &rs, &a, &format!("{label}, replaced"));
    }
}

/// The error of building the vehicle file `desc` + `[track]` from `text`,
/// with relative paths from `dir`.
fn track_error(text: &str, dir: &Path) -> String {
    let mut d = vehicle::load("wickens-two-axle").unwrap();
    d.track = Some(TrackSpec::from_toml_str(text, Path::new("test")).unwrap());
    match Simulation::new_in(d.clone(), dir) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => {
            assert!(matches!(e, SimError::Track { .. }), "{e:?}");
            // Export checks the same, before writing anything.
            let out = dir.join("refused.fmu");
            let err = railfmu::export::write_fmu_in(&d, dir, Path::new("no-library.so"), &out).expect_err("export accepted it");
            assert_eq!(err.to_string(), e.to_string(), "export and simulation say the same");
            assert!(!out.exists());
            e.to_string()
        }
    }
}

#[test]
fn a_bad_track_field_is_named() {
    let dir = scratch("bad");
    let two = "[[section]]\nkind = \"tangent\"\nlength = 10\n";
    let e = track_error(&format!("{two}[[section]]\nkind = \"curve\"\nlength = 100\nradius = 0\n"), &dir);
    assert!(e.starts_with("track.section[2].radius: 0 is not allowed in a curve: a finite, non-zero radius in m"), "{e}");
    let e = track_error(&format!("{two}[[section]]\nkind = \"curve\"\nlength = 100\nradius = 500\ncant = 5.0\n"), &dir);
    assert!(e.starts_with("track.section[2].cant: 5 is not allowed in a curve: a cant in rad within ±0.5"), "{e}");
    let e = track_error(&format!("{two}[[section]]\nkind = \"transition\"\nlength = 10\n"), &dir);
    assert!(e.starts_with("track.section[2]: transition: it is the last section"), "{e}");
    let e = track_error("[irregularity]\nspectrum = \"fra-class-4\"\ninterpolation = \"cubic\"\n", &dir);
    assert!(e.starts_with("track.irregularity.interpolation: (given) is not allowed: only with `file`"), "{e}");
    let e = track_error("rail_centres = -1.5\n", &dir);
    assert!(e.starts_with("track.rail_centres: -1.5 is not allowed: a positive distance in m"), "{e}");
    // The alignment file: missing, and with s going back on line 4.
    let e = track_error("[irregularity]\nfile = \"missing.csv\"\n", &dir);
    assert!(e.starts_with("track.irregularity.file 'missing.csv': cannot read "), "{e}");
    assert!(e.contains(&dir.join("missing.csv").display().to_string()), "the path looked at: {e}");
    std::fs::write(dir.join("back.csv"), "s y0\n0 0\n1 0.001\n0.5 0.002\n").unwrap();
    let e = track_error("[irregularity]\nfile = \"back.csv\"\n", &dir);
    assert!(
        e.starts_with("track.irregularity.file 'back.csv': ") && e.ends_with("back.csv line 4: s = 0.5 does not increase (previous s = 1)"),
        "{e}"
    );
    // A misspelt field is refused when the vehicle file is read, naming it.
    let text = vehicle::load("wickens-two-axle").unwrap().to_toml() + "\n[[track.section]]\nkind = \"curve\"\nlength = 10\nradiuss = 100\n";
    let e = Description::from_toml(&text, "v.toml").expect_err("unknown field").to_string();
    assert!(e.contains("radiuss"), "{e}");
}

// ---------------------------------------------------------------------------
// Through the CLI and the shared library
// ---------------------------------------------------------------------------

/// The track file `tracks/curve.toml` naming `data/y0.csv` relatively (from
/// the track file's folder, not the working folder).
fn track_files(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir.join("tracks/data")).unwrap();
    write_alignment(&dir.join("tracks/data/y0.csv"));
    let t = dir.join("tracks/curve.toml");
    std::fs::write(&t, track_text("data/y0.csv")).unwrap();
    t
}

#[test]
fn export_with_a_track_round_trips_through_inspect() {
    let dir = scratch("round-trip");
    let track = track_files(&dir);
    let plain = dir.join("plain.fmu");
    ok(&railfmu_in(&dir, &["export", "manchester-coach", "-o", "plain.fmu"]), "export without a track");
    let out = ok(&railfmu_in(&dir, &["export", "manchester-coach", "--track", "tracks/curve.toml", "-o", "first.fmu"]), "export --track");
    assert!(out.contains("with a track of 3 sections"), "{out}");
    let first = dir.join("first.fmu");
    assert_ne!(guid_of(&first), guid_of(&plain), "the embedded track changes the GUID");
    // The alignment file is in the FMU byte for byte, and the table names it there.
    assert_eq!(entry(&first, "resources/track/y0.csv"), std::fs::read(dir.join("tracks/data/y0.csv")).unwrap());
    let stored = String::from_utf8(entry(&first, "resources/vehicle.toml")).unwrap();
    let d = Description::from_toml(&stored, "stored").unwrap();
    assert_eq!(d.track.as_ref().unwrap().alignment_file(), Some(Path::new("track/y0.csv")));
    let mut original = TrackSpec::read(&track).unwrap();
    original.irregularity.as_mut().unwrap().file = Some("track/y0.csv".into());
    assert_eq!(d.track.as_ref(), Some(&original), "the [track] is the track file");

    // inspect: the track in the summary, the alignment file checked.
    let text = ok(&railfmu_in(&dir, &["inspect", "first.fmu"]), "inspect");
    assert!(
        text.contains("track        3 sections over 2070 m, curve radius 1000 m, measured alignment from resources/track/y0.csv"),
        "{text}"
    );
    assert!(text.contains("ok   track: track.irregularity.file: resources/track/y0.csv present"), "{text}");
    assert!(text.contains("ok   builds: the vehicle and its track build from the FMU's resources"), "{text}");
    assert!(text.contains("none failed"), "{text}");
    let json: serde_json::Value = serde_json::from_str(&ok(&railfmu_in(&dir, &["inspect", "first.fmu", "--json"]), "--json")).unwrap();
    let t = &json["datasheet"]["track"];
    assert_eq!(t["curve_radii"], serde_json::json!([1000.0]));
    assert_eq!(t["irregularity"], "measured");
    assert_eq!(t["sections"].as_array().unwrap().len(), 3);
    // 60 mm on rail centres of 1.5 m
    assert!((t["sections"][2]["cant"].as_f64().unwrap() - (0.060f64 / 1.5).asin()).abs() < 1e-12);

    // The documentation page shows the sections.
    let page = String::from_utf8(entry(&first, "documentation/index.html")).unwrap();
    assert!(page.contains("<h3>Embedded track</h3>") && page.contains("<td>section[3]</td><td>curve</td>"), "page");

    // inspect --vehicle writes the [track] and the file back; exporting that gives the GUID again.
    std::fs::create_dir_all(dir.join("back")).unwrap();
    ok(&railfmu_in(&dir, &["inspect", "first.fmu", "--vehicle", "back/vehicle.toml"]), "inspect --vehicle");
    assert_eq!(std::fs::read(dir.join("back/y0.csv")).unwrap(), std::fs::read(dir.join("tracks/data/y0.csv")).unwrap());
    ok(&railfmu_in(&dir, &["export", "back/vehicle.toml", "-o", "again.fmu"]), "re-export");
    let again = dir.join("again.fmu");
    assert_eq!(guid_of(&again), guid_of(&first), "GUID changed in the round trip");
    assert_eq!(entry(&again, "resources/vehicle.toml"), entry(&first, "resources/vehicle.toml"));
    assert_eq!(entry(&again, "resources/track/y0.csv"), entry(&first, "resources/track/y0.csv"));

    // `simulate` runs the vehicle file's [track] unless told otherwise.
    let sim = |extra: &[&str]| {
        let mut a = vec!["simulate", "back/vehicle.toml", "--stop-time", "3", "--step", "0.01"];
        a.extend_from_slice(extra);
        ok(&railfmu_in(&dir, &a), "simulate")
    };
    let with_table = sim(&[]);
    assert_eq!(with_table, sim(&["--track", "tracks/curve.toml"]), "the [track] and the same --track run the same");
    assert_ne!(with_table, sim(&["--radius", "-3000"]), "--radius replaces the [track]");
    let straight = dir.join("straight.toml");
    std::fs::write(&straight, "").unwrap();
    let plain_run = ok(&railfmu_in(&dir, &["simulate", "manchester-coach", "--stop-time", "3", "--step", "0.01"]), "plain");
    assert_eq!(sim(&["--track", "straight.toml"]), plain_run, "an empty --track replaces the [track] by straight track");

    // The alignment file taken out: inspect fails the track check, and
    // --vehicle refuses to write a vehicle without it.
    let files: Vec<_> = entries(&first).into_iter().filter(|(n, _)| n != "resources/track/y0.csv").collect();
    {
        use std::io::Write;
        let mut z = zip::ZipWriter::new(std::fs::File::create(dir.join("no-file.fmu")).unwrap());
        for (n, d) in &files {
            z.start_file(n.as_str(), zip::write::SimpleFileOptions::default()).unwrap();
            z.write_all(d).unwrap();
        }
        z.finish().unwrap();
    }
    let out = railfmu_in(&dir, &["inspect", "no-file.fmu"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(text.contains("FAIL track: track.irregularity.file names resources/track/y0.csv, which is not in the FMU"), "{text}");
    let out = railfmu_in(&dir, &["inspect", "no-file.fmu", "--vehicle", "x.toml"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("track.irregularity.file"), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(!dir.join("x.toml").exists());
}

#[test]
fn the_fmu_runs_its_track_through_the_shared_library() {
    use fmi_common::{Fmu, Slave};
    let dir = scratch("host");
    let track = track_files(&dir);
    ok(&railfmu_in(&dir, &["export", "manchester-coach", "--track", "tracks/curve.toml", "-o", "coach.fmu"]), "export");
    // Unpacked into a folder with spaces, as a host does.
    let unpacked = dir.join("unpacked coach");
    for (name, data) in entries(&dir.join("coach.fmu")) {
        let p = unpacked.join(&name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, data).unwrap();
    }
    let text = std::fs::read_to_string(unpacked.join("resources/vehicle.toml")).unwrap();
    let desc = Description::from_toml(&text, "vehicle.toml").unwrap();
    let fmu = Fmu { dir: unpacked, guid: guid_of(&dir.join("coach.fmu")), desc };
    let slave = Slave::new(&fmu, "coach on its track");
    let (speed, h, n) = (30.0, 5e-3, 800); // 4 s: 120 m, 50 m into the curve
    let mut lib = Simulation::new(vehicle::load("manchester-coach").unwrap()).unwrap();
    let vr_v = lib.vr("V").unwrap();
    slave.init(&[(vr_v, speed)], None);
    let outputs: Vec<u32> = lib.variables().iter().filter(|v| v.causality == Causality::Output).map(|v| v.vr).collect();
    let host = slave.run(0.0, h, n, &outputs);
    // The library with the track file given by set_track: the same, bit for bit.
    lib.set_track(Track::from_file(&track).unwrap());
    let reference = run(&mut lib, speed, h, n);
    assert_same(&host, &reference, &lib, "FMU vs set_track");
    // It is in the curve: the body's lateral acceleration there is near the
    // uncompensated V²/R − g·φ0 = 0.507 m/s² (the alignment disturbs it; the
    // check with perfect alignment is tests/python/test_track_fmu.py), and
    // far from the straight track's 0.
    let ay = outputs.iter().position(|&vr| lib.variables()[vr as usize].name == "body.ay").unwrap();
    let last = f64::from_bits(host[n - 1][ay]);
    assert!(last > 0.25, "body.ay {last} m/s² 50 m into the curve");
    // fmi2Reset starts the track again from s = 0.
    assert_eq!(slave.reset(), fmi_common::OK);
    slave.init(&[(vr_v, speed)], None);
    assert_same(&slave.run(0.0, h, n, &outputs), &host, &lib, "after fmi2Reset");
}
