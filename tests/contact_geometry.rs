//! Contact search, contact-function tables and derived parameters.

use railfmu::contact::conicity;
use railfmu::contact::geometry::WheelsetGeometry;
use railfmu::contact::profile::{CurveOptions, Profile};
use railfmu::contact::read::read_profile;
use railfmu::contact::setup::{ContactSetup, WheelSpacing};
use railfmu::contact::table::{ContactTable, Side, TableOptions};
use std::path::Path;

fn data(name: &str) -> Profile {
    read_profile(&Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles").join(name), None).unwrap()
}

/// Cone of slope λ with tape circles 2e apart on flat rails whose gauge
/// corners are also 2e apart (gauge measured at the corner): contact at the
/// corners, rolling radius r0 when central.
fn cone_setup(e: f64) -> ContactSetup {
    ContactSetup {
        gauge: 2.0 * e,
        gauge_depth: 0.005,
        rail_rotation: 0.0,
        wheel_spacing: WheelSpacing::TapeCircles { distance: 2.0 * e },
        nominal_radius: 0.45,
        curve: CurveOptions::default(),
    }
}

/// Exact solution for a coned wheelset on knife-edge rails at (±e, 0), derived
/// independently of the library (wheel generator lines in the rolled axle
/// frame; see the test's comment) and solved by bisection on φ.
/// Returns (φ, r_left, r_right).
fn cone_on_edges(lam: f64, r0: f64, e: f64, y: f64) -> (f64, f64, f64) {
    // Left wheel: radius D = k − λY at axle coordinate Y, right: D = k + λY,
    // k = r0 + λe. A point (Y, D) of the rolled wheelset is at
    // (y + Y cosφ + D sinφ, z_c − Y sinφ + D cosφ). Both edges lie on the wheels:
    // Y_L = (e − y − k sinφ)/(cosφ − λ sinφ), Y_R = (−e − y − k sinφ)/(cosφ + λ sinφ),
    // and the axle height z_c agrees: Y_L(sinφ + λcosφ) = Y_R(sinφ − λcosφ).
    let k = r0 + lam * e;
    let yl = |p: f64| (e - y - k * p.sin()) / (p.cos() - lam * p.sin());
    let yr = |p: f64| (-e - y - k * p.sin()) / (p.cos() + lam * p.sin());
    let f = |p: f64| yl(p) * (p.sin() + lam * p.cos()) - yr(p) * (p.sin() - lam * p.cos());
    let (mut a, mut b) = (-0.2, 0.2);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(a) * f(m) <= 0.0 { b = m } else { a = m }
    }
    let p = 0.5 * (a + b);
    (p, k - lam * yl(p), k + lam * yr(p))
}

#[test]
fn coned_wheel_on_flat_rail_matches_the_exact_and_textbook_solution() {
    // Source: Wickens §2.3 eqs 2.3.14 and 2.3.18–19 (coned wheels: tan δ = λ);
    // docs/EQUATIONS.md §1: φ ≈ φ_y·y, φ_y = δ0/(l − r0δ0). The classical Δr = 2λy holds
    // exactly for the displacement of the wheels relative to the contact points,
    // Δr = λ·(shift of both contact points along the axles); because the
    // wheelset rolls about the instantaneous centre of Fig 2.6, that shift is
    // 2u*_y = 2y/(1 − r0λ/l) (eq 2.3.19), not 2y.
    let (lam, e, r0) = (0.05, 0.75, 0.45);
    let wheel = Profile::coned_wheel(lam, 0.07).unwrap();
    let rail = Profile::flat_rail(0.06, 0.01).unwrap();
    let g = WheelsetGeometry::symmetric(&wheel, &rail, &cone_setup(e)).unwrap();
    for y in [-0.008, -0.003, -1e-4, 0.0, 2e-4, 0.002, 0.0065] {
        let c = g.solve(y).unwrap();
        let (phi, rl, rr) = cone_on_edges(lam, r0, e, y);
        assert!((c.roll - phi).abs() < 1e-11, "y {y}: φ {} vs exact {phi}", c.roll);
        assert!((c.left.rolling_radius - rl).abs() < 1e-10 && (c.right.rolling_radius - rr).abs() < 1e-10, "y {y}");
        assert!(c.left.at_edge && c.right.at_edge, "contact on the rail's gauge corner");
        // Contact angle to the track: cone angle plus/minus roll (eqs 2.3.4, 7).
        assert!((c.left.contact_angle - (lam.atan() + c.roll)).abs() < 1e-12);
        assert!((c.right.contact_angle - (lam.atan() - c.roll)).abs() < 1e-12);
        // Δr = λ·(total shift of the contact points along the axles), exactly.
        let shift = (e - c.left.axle_y) + (c.right.axle_y - e);
        assert!((c.left.rolling_radius - c.right.rolling_radius - lam * shift).abs() < 1e-12);
    }
    // First-order (textbook) slopes at the centre.
    let y = 1e-5;
    let c = g.solve(y).unwrap();
    let phi_y = lam / (e - r0 * lam);
    assert!((c.roll / y / phi_y - 1.0).abs() < 1e-4, "φ/y = {} vs {phi_y}", c.roll / y);
    let dr = c.left.rolling_radius - c.right.rolling_radius;
    assert!((dr / (2.0 * lam * y / (1.0 - r0 * lam / e)) - 1.0).abs() < 1e-4, "Δr/(2λy*) = {}", dr / (2.0 * lam * y));
}

#[test]
fn coned_wheel_conicity_is_the_cone_slope_at_the_contact_plane() {
    // For a coned wheelset the Δr function is (nearly) linear, so the EN 15302
    // harmonic linearisation and the Klingel wavelength both return the
    // slope of Δr/2: λ/(1 − r0λ/l) (Wickens eq 2.3.19), here for 1:40.
    let (lam, e, r0) = (0.025, 0.75, 0.45);
    let g =
        WheelsetGeometry::symmetric(&Profile::coned_wheel(lam, 0.07).unwrap(), &Profile::flat_rail(0.06, 0.01).unwrap(), &cone_setup(e))
            .unwrap();
    let t = ContactTable::build(&g, &TableOptions { ymax: 0.006, step: 1e-4 }).unwrap();
    let expect = lam / (1.0 - r0 * lam / e);
    for a in [0.002, 0.003, 0.004] {
        let h = conicity::equivalent_conicity(&t, a).unwrap();
        let k = conicity::klingel_conicity(&t, a, r0, e).unwrap();
        assert!((h / expect - 1.0).abs() < 2e-3, "harmonic {h} vs {expect}");
        assert!((k / expect - 1.0).abs() < 2e-3, "Klingel {k} vs {expect}");
    }
    let lp = conicity::linear_parameters(&t, 5e-4).unwrap();
    assert!((lp.r0 - r0).abs() < 1e-12 && (lp.l - e).abs() < 1e-12);
    assert!((lp.delta0 - lam.atan()).abs() < 1e-12);
    // σ = δ0 for coned wheels (eq 2.3.17); ε0 = δ0/(1 − r0δ0/l) (eq 2.3.26,
    // knife-edge rails: the rail contact angle changes only by the roll).
    assert!((lp.sigma / lam - 1.0).abs() < 1e-3, "σ {}", lp.sigma);
    assert!((lp.epsilon / (lam / (1.0 - r0 * lam / e)) - 1.0).abs() < 2e-3, "ε {}", lp.epsilon);
    assert!(t.jumps.is_empty());
    let fc = conicity::flangeway_clearance(&t, 45f64.to_radians());
    assert_eq!((fc.left, fc.right), (None, None), "a cone has no flange");
}

#[test]
fn rail_inclination_sign_matches_the_cone() {
    // A 1:40 cone on a circular crown inclined 1:40 touches where the crown's
    // slope equals the cone's, i.e. at the crown's own axis (the point that
    // was its top before inclining); an inclination of the wrong sign would
    // put the contact 2·R·α = 15 mm away.
    let r_crown: f64 = 0.3;
    let pts: Vec<[f64; 2]> = (-300..=300).map(|i| i as f64 * 1e-4).map(|u| [u, r_crown - (r_crown * r_crown - u * u).sqrt()]).collect();
    let mut pts = pts;
    pts.insert(0, [-0.03, 0.02]);
    pts.push([0.03, 0.02]);
    let rail = Profile::from_points(railfmu::contact::profile::ProfileKind::Rail, "crown", pts);
    let setup = ContactSetup { rail_rotation: (1.0f64 / 40.0).atan(), ..cone_setup(0.75) };
    let g = WheelsetGeometry::symmetric(&Profile::coned_wheel(0.025, 0.07).unwrap(), &rail, &setup).unwrap();
    let c = g.solve(0.0).unwrap();
    // Inclining rotates the rail about its profile origin (the crown's axis
    // point), so the contact must sit at u = 0, while the crown's new top moves
    // R·sin α = 7.5 mm towards the field side (+u).
    assert!(c.left.rail_y.abs() < 2e-4, "contact at {} m, expected on the axis (0)", c.left.rail_y);
    let top = g.left.rail_points.iter().min_by(|a, b| a[1].total_cmp(&b[1])).unwrap();
    let expect = r_crown * (1.0f64 / 40.0).atan().sin();
    assert!((top[0] - expect).abs() < 2e-4, "top at {} vs {expect}", top[0]);
}

fn s1002_uic60() -> WheelsetGeometry {
    // Manchester benchmark set-up (data/README.md): gauge 1435 mm at 14 mm,
    // back-to-back 1360 mm, r = 0.46 m; the UIC60 file is already inclined 1:40.
    let setup = ContactSetup { rail_rotation: 0.0, ..ContactSetup::default() };
    WheelsetGeometry::symmetric(&data("MBench_S1002_v3.prw"), &data("MBench_UIC60_v3.prr"), &setup).unwrap()
}

#[test]
fn symmetric_pairs_give_antisymmetric_contact_functions() {
    // Mirror symmetry of the track and wheelset: Δr(−y) = −Δr(y), φ(−y) = −φ(y),
    // z(−y) = z(y), δ_L(−y) = δ_R(y) (Wickens §2.3, Fig 2.4–2.5).
    let t = ContactTable::build(&s1002_uic60(), &TableOptions { ymax: 0.010, step: 2.5e-4 }).unwrap();
    let n = t.rows.len();
    for i in 0..n {
        let (a, b) = (&t.rows[i], &t.rows[n - 1 - i]);
        assert!((a.y + b.y).abs() < 1e-15);
        assert!(((a.r_left - a.r_right) + (b.r_left - b.r_right)).abs() < 1e-9, "y {}", a.y);
        assert!((a.roll + b.roll).abs() < 1e-10 && (a.z - b.z).abs() < 1e-9);
        assert!((a.delta_left - b.delta_right).abs() < 1e-7);
    }
    // Jumps come in mirrored pairs.
    for j in &t.jumps {
        let other = if j.side == Side::Left { Side::Right } else { Side::Left };
        assert!(t.jumps.iter().any(|k| k.side == other && (k.y + j.y).abs() < 1e-8), "{j:?}");
    }
}

#[test]
fn s1002_on_uic60_jumps_to_the_flange_near_6_to_7_mm() {
    // Expected for new S1002 on UIC60 1:40, gauge 1435, back-to-back 1360:
    // flangeway clearance of about 6–7 mm (docs/EQUATIONS.md §6, Wickens §1.2: ±7–10 mm
    // typical) with a flange contact angle near the S1002 flange's 70°
    // (EN 13715 flange flank), and tread conicity 0.15–0.25 at 3 mm.
    let t = ContactTable::build(&s1002_uic60(), &TableOptions::default()).unwrap();
    let flange = t.jumps.iter().find(|j| j.side == Side::Left && j.delta_above > 1.0).expect("a jump into the flange");
    assert!(flange.y > 0.006 && flange.y < 0.007, "flange jump at {} m", flange.y);
    let deg = flange.delta_above.to_degrees();
    assert!(deg > 67.0 && deg < 72.0, "flange contact angle {deg}°");
    assert!(flange.wheel_y_above < -0.035, "on the flange: wheel y {}", flange.wheel_y_above);
    let fc = conicity::flangeway_clearance(&t, 45f64.to_radians());
    assert!((fc.left.unwrap() - flange.y).abs() < 1e-8 && (fc.right.unwrap() - flange.y).abs() < 1e-8);
    let l3 = conicity::equivalent_conicity(&t, 0.003).unwrap();
    assert!(l3 > 0.15 && l3 < 0.25, "λe(3 mm) = {l3}");
    // Same flange clearance with the upright UIC60 inclined by the library.
    let g = WheelsetGeometry::symmetric(&data("MBench_S1002_v3.prw"), &data("uic60_true.prr"), &ContactSetup::default()).unwrap();
    let t2 = ContactTable::build(&g, &TableOptions::default()).unwrap();
    let f2 = conicity::flangeway_clearance(&t2, 45f64.to_radians()).left.unwrap();
    assert!(f2 > 0.006 && f2 < 0.007, "upright UIC60 inclined 1:40: {f2}");
}

#[test]
fn table_interpolation_reproduces_nodes_and_stays_bounded() {
    let t = ContactTable::build(&s1002_uic60(), &TableOptions { ymax: 0.008, step: 1e-4 }).unwrap();
    for r in t.rows.iter().step_by(7) {
        let s = t.eval(r.y);
        assert!(s.in_range);
        assert!((s.row.r_left - r.r_left).abs() < 1e-15 && (s.row.delta_right - r.delta_right).abs() < 1e-15);
    }
    // Between nodes the value lies between the neighbours (the Hermite
    // slopes are limited: no overshoot) and near their mean, and the slope
    // near the secant (tests/contact_table_hermite.rs checks the
    // interpolation on known functions).
    for i in 0..t.rows.len() - 1 {
        let (a, b) = (&t.rows[i], &t.rows[i + 1]);
        let s = t.eval(0.5 * (a.y + b.y));
        let (lo, hi) = (a.roll.min(b.roll), a.roll.max(b.roll));
        assert!(s.row.roll >= lo && s.row.roll <= hi, "row {i}");
        assert!((s.row.roll - 0.5 * (a.roll + b.roll)).abs() <= 0.25 * (hi - lo) + 1e-18, "row {i}");
        let secant = (b.roll - a.roll) / t.step;
        assert!((s.roll_slope - secant).abs() <= 0.5 * secant.abs() + 1e-12, "row {i}: {} against {secant}", s.roll_slope);
    }
    // Outside: clamped, flagged; NaN does not panic.
    let s = t.eval(0.02);
    assert!(!s.in_range && s.row.y == t.rows.last().unwrap().y);
    assert!(!t.eval(f64::NAN).in_range);
    // The located jumps are two-point contacts: solving just either side of one
    // gives the two contact positions it records.
    let g = s1002_uic60();
    for j in t.jumps.iter().filter(|j| j.side == Side::Left) {
        let below = g.solve(j.y - 1e-8).unwrap().left.wheel_y;
        let above = g.solve(j.y + 1e-8).unwrap().left.wheel_y;
        assert!((below - j.wheel_y_below).abs() < 1e-4 && (above - j.wheel_y_above).abs() < 1e-4, "{j:?}");
    }
}

#[test]
fn bad_set_up_is_an_error() {
    let w = data("MBench_S1002_v3.prw");
    let r = data("MBench_UIC60_v3.prr");
    let bad = ContactSetup { gauge: -1.0, ..ContactSetup::default() };
    assert!(WheelsetGeometry::symmetric(&w, &r, &bad).is_err());
    let deep = ContactSetup { gauge_depth: 0.049, ..ContactSetup::default() };
    assert!(WheelsetGeometry::symmetric(&w, &r, &deep).is_err(), "no gauge point 49 mm below the top");
    let g = s1002_uic60();
    assert!(g.solve(f64::NAN).is_err());
    assert!(g.solve(0.5).is_err(), "half a metre off the rails");
    assert!(ContactTable::build(&g, &TableOptions { ymax: 0.01, step: 0.0 }).is_err());
}
