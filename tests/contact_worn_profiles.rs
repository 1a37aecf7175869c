//! The measured heavy-haul worn pair against the new S1002/UIC60 pair.
//!
//! Data (data/README.md): `worn_high_mileage.prw` and
//! `site_b_hr.prr` are a measured worn wheel and rail of a North-American
//! heavy-haul railway (file comments: "Courtesy of Kevin Oldknow; measured on
//! North American heavy haul railway; smoothed lambda=2"), taken from the
//! public repository of the CONTACT program (Vollebregt & Kalker, Vtech CMCC,
//! Apache-2.0), where its test bank uses them for conformal contact cases.
//! The set-up is that of CONTACT's `testbank/examples_trans/force_site_b.inp`:
//! gauge 1435.10 mm measured 15.875 mm (5/8") below the rail top, rail used
//! as given (CANT 0), flange backs 1347.40 mm apart, flange back at y = 0 of
//! the wheel file (FBPOS 0), nominal radius 444 mm (a 35" wheel). The wheel
//! file's tape circle (z = 0) is at y = 70 mm, so shifting the file by
//! −70 mm puts its origin on the tape circle with the flange back at −70 mm,
//! the convention of this crate.
//!
//! What the comparison shows, and why (each asserted below):
//! * the worn pair has no contact jump on the tread: its contact point runs
//!   continuously across 22 mm of the wheel until the flange root is reached
//!   at 15.5 mm, where the new pair jumps four times before 6.3 mm;
//! * near the flange root the worn wheel and rail have worn to nearly the
//!   same shape: conformal contact (small relative transverse curvature,
//!   a wide patch), unlike the new pair's contact at its gauge corner;
//! * its tread conicity is *not* higher: the high-mileage tread is hollow
//!   (smallest radius 13 mm field-side of the tape circle, 1.3 mm rise to a
//!   false flange at +60 mm) and the worn rail crown sits 16–19 mm to the
//!   field side, so the central contact lies on the hollow's outward-rising
//!   side and the conicity is small and negative (λ ≈ −0.03), equal to that
//!   side's own slope. The common expectation "worn profiles, higher
//!   conicity" holds for worn treads that have kept a positive slope; it
//!   does not hold for this measured pair.

use railfmu::contact::conicity;
use railfmu::contact::geometry::WheelsetGeometry;
use railfmu::contact::hertz;
use railfmu::contact::profile::Profile;
use railfmu::contact::read::read_profile;
use railfmu::contact::setup::{ContactSetup, WheelSpacing};
use railfmu::contact::table::{ContactTable, Side, TableOptions};
use std::path::{Path, PathBuf};

fn path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles").join(name)
}

fn data(name: &str) -> Profile {
    read_profile(&path(name), None).unwrap()
}

/// The worn wheel with its origin moved to the tape circle (see the header).
fn worn_wheel() -> Profile {
    data("worn_high_mileage.prw").shifted(-0.070, 0.0)
}

/// CONTACT's set-up for the heavy-haul pair (force_site_b.inp).
fn heavy_haul_setup() -> ContactSetup {
    ContactSetup {
        gauge: 1.4351,
        gauge_depth: 0.015875,
        rail_rotation: 0.0,
        wheel_spacing: WheelSpacing::BackToBack { distance: 1.3474, flange_back_y: -0.070 },
        nominal_radius: 0.444,
        ..ContactSetup::default()
    }
}

fn worn_table(ymax: f64) -> ContactTable {
    let g = WheelsetGeometry::symmetric(&worn_wheel(), &data("site_b_hr.prr"), &heavy_haul_setup()).unwrap();
    ContactTable::build(&g, &TableOptions { ymax, step: 5e-5 }).unwrap()
}

fn new_table() -> ContactTable {
    // Manchester benchmark: UIC60 file already inclined 1:40, standard set-up.
    let setup = ContactSetup { rail_rotation: 0.0, ..ContactSetup::default() };
    let g = WheelsetGeometry::symmetric(&data("MBench_S1002_v3.prw"), &data("MBench_UIC60_v3.prr"), &setup).unwrap();
    ContactTable::build(&g, &TableOptions { ymax: 0.010, step: 5e-5 }).unwrap()
}

fn left_jumps(t: &ContactTable, lo: f64, hi: f64) -> Vec<f64> {
    t.jumps.iter().filter(|j| j.side == Side::Left && j.y > lo && j.y < hi).map(|j| j.y).collect()
}

#[test]
fn the_wheel_file_has_its_tape_circle_70_mm_from_the_flange_back() {
    // The placement above rests on two facts of the file: its points start at
    // the flange back near y = 0 (the first point is 3.9 mm into the back
    // face's rounding) and z crosses 0 on the tread at y ≈ 70 mm.
    let raw = data("worn_high_mileage.prw");
    let (ymin, ymax) = raw.y_range();
    assert!(ymin > 0.0 && ymin < 0.005, "flange back side starts at {ymin}");
    assert!(ymax > 0.13 && ymax < 0.15, "wheel width {ymax}");
    let z70 = raw.z_at(0.070).unwrap();
    assert!(z70.abs() < 5e-5, "z at the tape circle {z70}");
}

#[test]
fn worn_pair_moves_its_contact_continuously_where_the_new_pair_jumps() {
    let new = new_table();
    let worn = worn_table(0.016);
    // New S1002/UIC60: jumps at 0.2, 4.8 and 6.25 mm (the last into the flange).
    assert!(left_jumps(&new, 0.0, 0.0065).len() >= 3, "new pair: {:?}", left_jumps(&new, 0.0, 0.0065));
    // Worn pair: none on the tread, and none hidden between table rows: the
    // contact point moves by less than 0.5 mm per 0.05 mm step.
    assert!(left_jumps(&worn, 0.0, 0.015).is_empty(), "worn pair: {:?}", left_jumps(&worn, 0.0, 0.015));
    let rows: Vec<_> = worn.rows.iter().filter(|r| r.y >= 0.0 && r.y <= 0.015).collect();
    for w in rows.windows(2) {
        assert!((w[1].wheel_y_left - w[0].wheel_y_left).abs() < 5e-4, "step at y = {}", w[0].y);
    }
    let travel = rows[0].wheel_y_left - rows.last().unwrap().wheel_y_left;
    assert!(travel > 0.020, "the contact runs {travel} m across the tread");
    // Flange contact comes much later: the back-to-back distance alone gives
    // (1.360 − 1.3474)/2 = 6.3 mm more clearance per side; the worn flange
    // adds the rest.
    let fc_new = conicity::flangeway_clearance(&new, 45f64.to_radians()).left.unwrap();
    let fc_worn = conicity::flangeway_clearance(&worn, 45f64.to_radians()).left.unwrap();
    println!("flangeway clearance: worn {fc_worn:.5} m, new {fc_new:.5} m; tread travel {travel:.4} m");
    assert!(fc_worn > fc_new + 0.5 * (1.360 - 1.3474), "clearance {fc_worn} vs {fc_new}");
    assert!(fc_worn < 0.020, "clearance {fc_worn}");
}

#[test]
fn worn_pair_is_conformal_at_the_flange_root_and_the_new_pair_is_not() {
    // Relative transverse curvature k_wheel + k_rail (convex positive) of the
    // last contact before each pair's flange jump, and the patch it gives
    // (Hertz, 100 kN). A worn flange root on a worn gauge corner (worn
    // together to nearly one shape) has a small one and a patch wider than
    // long; the new pair meets there the UIC60's 13 mm gauge-corner radius.
    let es = hertz::contact_modulus_from_shear(82e9, 0.28);
    let before_flange = |t: &ContactTable| {
        let fc = conicity::flangeway_clearance(t, 45f64.to_radians()).left.unwrap();
        t.eval(fc - 1e-4).row
    };
    let new = new_table();
    let (n, w) = (before_flange(&new), before_flange(&worn_table(0.016)));
    let k_new = n.curvature_wheel_left + n.curvature_rail_left;
    let k_worn = w.curvature_wheel_left + w.curvature_rail_left;
    println!("before the flange jump: k_worn {k_worn:.2} 1/m, k_new {k_new:.2} 1/m");
    assert!(k_worn > 0.0 && k_worn < 2.5, "worn: {k_worn} 1/m (radius {} m)", 1.0 / k_worn);
    assert!(k_worn < 0.5 * k_new, "worn {k_worn} vs new {k_new} 1/m");
    let (pw, pn) = (w.hertz_left.load(100e3, es), n.hertz_left.load(100e3, es));
    println!("patch at 100 kN: worn b/a {:.2}, new b/a {:.2}", pw.b / pw.a, pn.b / pn.a);
    assert!(pw.b > pw.a, "worn patch a = {}, b = {}", pw.a, pw.b);
    assert!(pw.b / pw.a > 2.0 * pn.b / pn.a, "worn b/a {} vs new {}", pw.b / pw.a, pn.b / pn.a);
    // The new pair's gauge-corner contact on the way there is far from
    // conformal (UIC60 corner R13: 77 1/m).
    let corner = new.eval(0.0055).row;
    assert!(corner.curvature_rail_left > 70.0, "{}", corner.curvature_rail_left);
}

#[test]
fn worn_tread_conicity_is_the_slope_of_its_hollow() {
    let worn = worn_table(0.010);
    let new = new_table();
    let lin = conicity::linear_parameters(&worn, 5e-4).unwrap();
    // The wheel profile's own slope at the central contact point, from the
    // raw file points within ±3 mm of it (least squares): r = r0 + z, so
    // the local conicity is −dz/dy.
    let wy = worn.eval(0.0).row.wheel_y_left;
    let pts: Vec<[f64; 2]> = worn_wheel().points.into_iter().filter(|p| (p[0] - wy).abs() < 0.003).collect();
    let n = pts.len() as f64;
    let (my, mz) = (pts.iter().map(|p| p[0]).sum::<f64>() / n, pts.iter().map(|p| p[1]).sum::<f64>() / n);
    let slope = pts.iter().map(|p| (p[0] - my) * (p[1] - mz)).sum::<f64>() / pts.iter().map(|p| (p[0] - my).powi(2)).sum::<f64>();
    assert!(pts.len() > 10 && slope > 0.0, "radius rises outward at the contact: slope {slope}");
    println!("worn: λ {:.4}, profile slope −dz/dy {:.4}", lin.lambda, -slope);
    assert!(lin.lambda < 0.0 && (lin.lambda / -slope - 1.0).abs() < 0.1, "λ {} vs profile slope {}", lin.lambda, -slope);
    for a in [0.002, 0.003, 0.004] {
        let l_worn = conicity::equivalent_conicity(&worn, a).unwrap();
        let l_new = conicity::equivalent_conicity(&new, a).unwrap();
        println!("λe({a}): worn {l_worn:.4}, new {l_new:.4}");
        assert!(l_worn < 0.0 && l_worn > -0.05, "worn λe({a}) = {l_worn}");
        assert!(l_new > 0.15 && l_new < 0.25, "new λe({a}) = {l_new}");
    }
}
