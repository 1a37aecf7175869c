//! Flange contact and derailment quotients (docs/EQUATIONS.md §6, Wickens §1.6).

use railfmu::contact::derailment::{FlangeSpring, nadal_check, nadal_limit, prudhomme_limit};
use railfmu::contact::geometry::WheelsetGeometry;
use railfmu::contact::read::read_profile;
use railfmu::contact::setup::ContactSetup;
use railfmu::contact::table::{ContactTable, TableOptions};
use std::path::Path;

#[test]
fn nadal_limit_follows_its_formula_and_limits() {
    // Nadal (1908): Y/Q = (tan δ − μ)/(1 + μ tan δ). Frictionless: Y/Q = tan δ;
    // the limit vanishes when tan δ = μ and decreases with μ.
    for deg in [30.0f64, 60.0, 70.0, 75.0] {
        let d = deg.to_radians();
        assert!((nadal_limit(d, 0.0) - d.tan()).abs() < 1e-12);
        assert!(nadal_limit(d, 0.4) < nadal_limit(d, 0.2));
        // Equivalent form tan(δ − atan μ): the friction angle subtracts from δ.
        assert!((nadal_limit(d, 0.3) - (d - 0.3f64.atan()).tan()).abs() < 1e-12);
    }
    assert!(nadal_limit(0.3f64.atan(), 0.3).abs() < 1e-15);
    // δ = 60°, μ = 0.36 gives about 0.85, the basis of the Y/Q ≤ 0.8 criterion
    // of UIC 518 / EN 14363 (with a margin).
    let q = nadal_limit(60f64.to_radians(), 0.36);
    assert!(q > 0.8 && q < 0.9, "{q}");
    let c = nadal_check(42e3, 50e3, 60f64.to_radians(), 0.36);
    assert!((c.y_over_q - 0.84).abs() < 1e-12 && (c.ratio - 0.84 / q).abs() < 1e-12);
    assert_eq!(nadal_check(1.0, 0.0, 1.0, 0.3).y_over_q, 0.0, "no load, no quotient");
}

#[test]
fn nadal_limit_of_s1002_flange_contact_from_the_contact_search() {
    // The contact angle comes from the contact search, not a nominal value:
    // new S1002 on the benchmark UIC60 flanges at about 70°.
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let setup = ContactSetup { rail_rotation: 0.0, ..ContactSetup::default() };
    let g = WheelsetGeometry::symmetric(
        &read_profile(&p.join("MBench_S1002_v3.prw"), None).unwrap(),
        &read_profile(&p.join("MBench_UIC60_v3.prr"), None).unwrap(),
        &setup,
    )
    .unwrap();
    let t = ContactTable::build(&g, &TableOptions { ymax: 0.008, step: 1e-4 }).unwrap();
    let delta = t.rows.iter().map(|r| r.delta_left).fold(0.0, f64::max);
    let q = nadal_limit(delta, 0.3);
    assert!(q > 1.2 && q < 1.45, "Y/Q limit {q} at δ = {}°", delta.to_degrees());
}

#[test]
fn prudhomme_and_flange_spring() {
    // Prud'homme: H = 10 kN + W/3 (docs/EQUATIONS.md §6); a 100 kN axle: 43.3 kN.
    assert!((prudhomme_limit(100e3) - (10e3 + 100e3 / 3.0)).abs() < 1e-9);
    assert_eq!(prudhomme_limit(0.0), 10e3);
    let s = FlangeSpring { clearance: 0.007, stiffness: 20e6 };
    assert_eq!(s.force(0.005), 0.0);
    assert!((s.force(0.009) + 20e6 * 0.002).abs() < 1e-6);
    assert!((s.force(-0.009) - 20e6 * 0.002).abs() < 1e-6, "restoring on both sides");
}
