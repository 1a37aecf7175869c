//! Profile readers and analytic profiles.
//! Data: data/profiles (see its README): the Manchester contact
//! benchmark's S1002 and UIC60 (credited to P. Shackleton, Institute of
//! Railway Research, Huddersfield), an upright UIC60, and a measured worn
//! wheel and rail of a North-American heavy-haul railway (file comments:
//! courtesy of Kevin Oldknow), all from the public repository of the CONTACT
//! program (Vollebregt & Kalker, Vtech CMCC, Apache-2.0).

use railfmu::contact::error::ProfileError;
use railfmu::contact::profile::{CurveOptions, Profile, ProfileKind};
use railfmu::contact::read::{parse_csv, read_profile};
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles").join(name)
}

#[test]
fn benchmark_s1002_parses_with_mirror_and_inversion() {
    // Source: data/README.md — after mirror.y and inversion the S1002 wheel has
    // its flange on negative y, the flange back at y = −70 mm and the origin on
    // the tape circle; S1002 flange height is 28 mm (EN 13715).
    let w = read_profile(&data("MBench_S1002_v3.prw"), None).unwrap();
    assert_eq!(w.kind, ProfileKind::Wheel);
    assert_eq!(w.points.len(), 399, "399 points per the README (the −70 mm point is commented out)");
    let (ymin, ymax) = w.y_range();
    // The file's flange back starts at 69.6126 mm (the 70.0 mm line is a comment).
    assert!((ymin + 0.070).abs() < 0.4e-3, "flange back at {ymin} m, expected about −0.070 m");
    assert!((ymax - 0.060).abs() < 1e-9, "field-side end {ymax}");
    let (_, _, zmax, y_at_zmax) = w.z_extremes();
    assert!((zmax - 0.028).abs() < 1e-6, "flange height {zmax} m, expected 0.028 m");
    assert!(y_at_zmax < -0.040 && y_at_zmax > -0.060, "flange tip at {y_at_zmax}");
    assert!(w.z_at(0.0).unwrap().abs() < 1e-6, "the tape circle is the origin");
    // Inversion reverses the order: the file's last point (y = −60 raw → +60) comes first.
    assert!((w.points[0][0] - 0.060).abs() < 1e-9);
}

#[test]
fn benchmark_uic60_parses_and_is_preinclined() {
    // data/README.md: UIC60 rail, already inclined 1:40, 495 points, origin at the top.
    let r = read_profile(&data("MBench_UIC60_v3.prr"), None).unwrap();
    assert_eq!(r.kind, ProfileKind::Rail);
    assert_eq!(r.points.len(), 495);
    let (ztop, ytop, _, _) = r.z_extremes();
    assert!(ztop.abs() < 1e-7 && ytop.abs() < 1e-3, "top at ({ytop}, {ztop})");
    // The head's symmetry axis is tilted by about 1:40 towards the gauge side.
    let cant = r.estimate_cant().unwrap();
    assert!((cant.tan() - 0.025).abs() < 2.5e-4, "cant 1:{}", 1.0 / cant.tan());
    // The coarse benchmark rail, only 15 mm deep, is the same inclined rail.
    let coarse = read_profile(&data("MBench_UIC60_coars.prr"), None).unwrap().estimate_cant().unwrap();
    assert!((coarse.tan() - 0.025).abs() < 5e-4, "coarse: 1:{}", 1.0 / coarse.tan());
    // The upright UIC60 of the same collection shows no cant.
    let u = read_profile(&data("uic60_true.prr"), None).unwrap();
    assert!(u.estimate_cant().unwrap().abs() < 5e-4);
    // Rotating the upright head by 1:40 is detected as 1:40 (sign convention of `rotated`).
    let alpha = (1.0f64 / 40.0).atan();
    let back = u.rotated(alpha).estimate_cant().unwrap() - u.estimate_cant().unwrap();
    assert!((back - alpha).abs() < 1e-6, "{back} vs {alpha}");
}

#[test]
fn miniprof_file_gives_the_same_rail_as_the_simpack_file() {
    // data/README.md: MBench_UIC60_v3.ban is "the same rail in MiniProf format".
    let prr = read_profile(&data("MBench_UIC60_v3.prr"), None).unwrap();
    let ban = read_profile(&data("MBench_UIC60_v3.ban"), None).unwrap();
    assert_eq!(ban.kind, ProfileKind::Rail);
    assert_eq!(ban.points.len(), prr.points.len());
    for (a, b) in prr.points.iter().zip(&ban.points) {
        assert!((a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9, "{a:?} vs {b:?}");
    }
}

#[test]
fn every_profile_of_the_collection_parses_and_smooths() {
    for name in ["MBench_S1002_coars.prw", "MBench_UIC60_coars.prr", "site_b_hr.prr", "uic60_true.prr", "worn_high_mileage.prw"] {
        let p = read_profile(&data(name), None).unwrap_or_else(|e| panic!("{name}: {e}"));
        let c = p.curve(&CurveOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (lo, hi) = c.domain();
        assert!(hi - lo > 0.05, "{name}: usable width {}", hi - lo);
    }
}

#[test]
fn coarse_and_fine_s1002_agree() {
    // The coarse benchmark file samples the same S1002 (130 points): the smoothed
    // curves agree to a few µm on the tread.
    let fine = read_profile(&data("MBench_S1002_v3.prw"), None).unwrap().curve(&CurveOptions::default()).unwrap();
    let coarse = read_profile(&data("MBench_S1002_coars.prw"), None).unwrap();
    // The coarse file is not mirrored: its flange is on negative y already.
    let coarse = coarse.curve(&CurveOptions::default()).unwrap();
    for y in [-0.030, -0.020, -0.010, 0.0, 0.010, 0.030] {
        let d = fine.eval(y).z - coarse.eval(y).z;
        assert!(d.abs() < 2e-5, "at {y}: {d}");
    }
}

#[test]
fn bad_files_name_file_line_and_reason() {
    let dir = std::env::temp_dir().join(format!("railfmu-contact-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.prw");
    std::fs::write(&bad, "header.begin\n type = 1\nheader.end\nspline.begin\npoint.begin\n1 2\n3 four\npoint.end\nspline.end\n").unwrap();
    match read_profile(&bad, None) {
        Err(e @ ProfileError::Parse { line: 7, .. }) => {
            let msg = e.to_string();
            assert!(msg.contains("bad.prw:7") && msg.contains("`four`"), "{msg}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(read_profile(&dir.join("missing.prr"), None), Err(ProfileError::Io { .. })));
    assert!(matches!(read_profile(&dir.join("x.dat"), None), Err(ProfileError::UnknownFormat { .. }) | Err(ProfileError::Io { .. })));
    let csv = dir.join("p.csv");
    std::fs::write(&csv, "y,z\n0,0\n1,0.5\n").unwrap();
    assert!(matches!(read_profile(&csv, Some(ProfileKind::Rail)), Err(ProfileError::TooFewPoints { count: 2, .. })));
    assert!(matches!(read_profile(&csv, None), Err(ProfileError::Parse { .. })), "CSV needs the kind");
}

#[test]
fn csv_reader_reads_millimetres() {
    let text = "# a coned wheel\ny_mm;z_mm\n-10; 0.5\n0;0\n10;-0.5\n20;-1.0\n";
    let p = parse_csv(text, Path::new("c.csv"), ProfileKind::Wheel).unwrap();
    assert_eq!(p.points, vec![[-0.010, 0.0005], [0.0, 0.0], [0.010, -0.0005], [0.020, -0.001]]);
    let e = parse_csv("1,2\n3,x\n", Path::new("c.csv"), ProfileKind::Wheel).unwrap_err();
    assert!(e.to_string().contains("c.csv:2"), "{e}");
}

#[test]
fn analytic_profiles() {
    // A 1:20 cone: z = −y/20 exactly, so the spline is that line.
    let cone = Profile::coned_wheel(0.05, 0.06).unwrap().curve(&CurveOptions::default()).unwrap();
    for y in [-0.05, -0.01, 0.0, 0.033] {
        let p = cone.eval(y);
        assert!((p.z + 0.05 * y).abs() < 1e-15 && (p.dz + 0.05).abs() < 1e-12 && p.ddz.abs() < 1e-9);
    }
    let rail = Profile::flat_rail(0.07, 0.02).unwrap();
    let c = rail.curve(&CurveOptions::default()).unwrap();
    assert_eq!(c.domain(), (-0.035, 0.035), "vertical sides are trimmed, the top remains");
    assert!(Profile::coned_wheel(2.0, 0.06).is_err());
    assert!(Profile::flat_rail(-1.0, 0.02).is_err());
}
