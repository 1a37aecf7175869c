//! Property tests: no panic and bounded, finite results for any input.

use proptest::prelude::*;
use railfmu::contact::creep::{CreepInput, CreepLaw, FastsimGrid, PolachParams};
use railfmu::contact::hertz::{self, HertzShape};
use railfmu::contact::kalker::{self, ContactPatch, CreepCoefficients};
use railfmu::contact::profile::{CurveOptions, Profile, ProfileKind};
use railfmu::contact::spline::CubicSpline;

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1e3..1e3f64,
        2 => -1.0..1.0f64,
        1 => Just(0.0),
        1 => prop::num::f64::NORMAL,
        1 => Just(-0.0),
    ]
}

fn saturating() -> [CreepLaw; 4] {
    [
        CreepLaw::ShenHedrickElkins,
        CreepLaw::Polach(PolachParams::default()),
        CreepLaw::Polach(PolachParams { k_a: 0.7, k_s: 0.2, friction_ratio: 0.4, friction_decay: 0.6 }),
        CreepLaw::Fastsim(FastsimGrid { nx: 12, ny: 9 }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn creep_forces_are_finite_and_bounded_by_mu_n(
        xi_x in any_f64(), xi_y in any_f64(), spin in any_f64(),
        n in prop_oneof![Just(0.0), -1e5..2e5f64], mu in prop_oneof![Just(0.0), 0.0..1.0f64],
        speed in prop_oneof![Just(0.0), -100.0..100.0f64],
        a in prop_oneof![Just(0.0), 1e-5..0.05f64], b in prop_oneof![Just(0.0), 1e-5..0.05f64],
    ) {
        let coefficients = if a > 0.0 && b > 0.0 {
            kalker::coefficients(a, b, 0.28).unwrap()
        } else {
            CreepCoefficients { c11: 4.0, c22: 3.6, c23: 1.5, c33: 1.2 }
        };
        let patch = ContactPatch { a, b, shear_modulus: 82e9, poisson: 0.28, coefficients };
        let input = CreepInput { xi_x, xi_y, spin, normal_force: n, mu, speed };
        let bound = (mu * n).max(0.0);
        for law in saturating() {
            let f = law.forces(&patch, &input);
            prop_assert!(f.fx.is_finite() && f.fy.is_finite() && f.mz.is_finite() && f.utilisation.is_finite(), "{law}: {f:?}");
            prop_assert!(f.fx.hypot(f.fy) <= bound * (1.0 + 1e-9) + 1e-9, "{law}: |F| = {} > μN = {bound}", f.fx.hypot(f.fy));
            prop_assert!(f.utilisation <= 1.0 + 1e-9);
        }
        // The linear law is unbounded by definition but finite.
        let f = CreepLaw::Linear.forces(&patch, &input);
        prop_assert!(f.fx.is_finite() && f.fy.is_finite() && f.mz.is_finite());
    }

    #[test]
    fn non_finite_or_degenerate_inputs_give_zero_forces(v in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)], which in 0usize..5) {
        let patch = ContactPatch::new(5e-3, 4e-3, 82e9, 0.28).unwrap();
        let mut input = CreepInput { xi_x: 1e-3, xi_y: 1e-3, spin: 0.1, normal_force: 1e4, mu: 0.3, speed: 10.0 };
        match which { 0 => input.xi_x = v, 1 => input.xi_y = v, 2 => input.spin = v, 3 => input.normal_force = v, _ => input.mu = v }
        for law in saturating().into_iter().chain([CreepLaw::Linear]) {
            let f = law.forces(&patch, &input);
            prop_assert_eq!(f.fx.hypot(f.fy), 0.0);
            prop_assert!(f.mz == 0.0 && f.utilisation == 0.0);
        }
    }

    #[test]
    fn hertz_and_kalker_never_panic(kx in any_f64(), ky in any_f64(), n in any_f64(), a in any_f64(), b in any_f64(), nu in any_f64()) {
        if let Ok(c) = hertz::hertz(kx, ky, n, 210e9, 0.28) {
            prop_assert!(c.a.is_finite() && c.b.is_finite() && c.approach.is_finite());
            prop_assert!(c.a >= 0.0 && c.b >= 0.0);
        }
        if let Ok(s) = HertzShape::from_curvatures(kx, ky) {
            prop_assert!(s.m_x > 0.0 && s.m_y > 0.0 && s.m_x.is_finite() && s.m_y.is_finite());
        }
        if let Ok(c) = kalker::coefficients(a, b, nu) {
            prop_assert!([c.c11, c.c22, c.c23, c.c33].iter().all(|v| v.is_finite() && *v > 0.0));
        }
    }

    #[test]
    fn splines_and_profiles_survive_coincident_and_degenerate_points(
        pts in prop::collection::vec((-0.05..0.05f64, -0.03..0.03f64), 0..40),
        dup in 0usize..5, lambda in prop_oneof![Just(0.0), 0.0..1e-6f64],
    ) {
        let mut pts: Vec<[f64; 2]> = pts.into_iter().map(|(y, z)| [y, z]).collect();
        // Coincident points and a vertical pair.
        if let Some(&p) = pts.first() {
            for _ in 0..dup { pts.push(p); }
            pts.push([p[0], p[1] + 0.001]);
        }
        let prof = Profile::from_points(ProfileKind::Rail, "random", pts.clone());
        if let Ok(c) = prof.curve(&CurveOptions { smoothing: lambda, ..CurveOptions::default() }) {
            let (lo, hi) = c.domain();
            prop_assert!(hi > lo);
            let p = c.eval(0.5 * (lo + hi));
            prop_assert!(p.z.is_finite() && p.dz.is_finite());
        }
        let _ = prof.estimate_cant();
        let ys: Vec<f64> = pts.iter().map(|p| p[0]).collect();
        let zs: Vec<f64> = pts.iter().map(|p| p[1]).collect();
        let _ = CubicSpline::smoothing(&ys, &zs, lambda);
    }
}

fn cone_table() -> &'static railfmu::contact::table::ContactTable {
    use railfmu::contact::{geometry::WheelsetGeometry, setup::*, table::*};
    static T: std::sync::OnceLock<ContactTable> = std::sync::OnceLock::new();
    T.get_or_init(|| {
        let setup = ContactSetup {
            gauge: 1.5,
            gauge_depth: 0.005,
            rail_rotation: 0.0,
            wheel_spacing: WheelSpacing::TapeCircles { distance: 1.5 },
            ..ContactSetup::default()
        };
        let g = WheelsetGeometry::symmetric(&Profile::coned_wheel(0.05, 0.07).unwrap(), &Profile::flat_rail(0.06, 0.01).unwrap(), &setup)
            .unwrap();
        ContactTable::build(&g, &TableOptions { ymax: 0.01, step: 2e-4 }).unwrap()
    })
}

proptest! {
    #[test]
    fn table_eval_never_panics_and_stays_within_the_rows(y in prop_oneof![any_f64(), Just(f64::NAN), Just(f64::INFINITY), -0.02..0.02f64]) {
        let t = cone_table();
        let s = t.eval(y);
        let (lo, hi) = t.rows.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| (a.min(r.r_left), b.max(r.r_left)));
        prop_assert!(s.row.r_left >= lo - 1e-15 && s.row.r_left <= hi + 1e-15);
        prop_assert!(s.roll_slope.is_finite() && s.z_slope.is_finite());
        prop_assert_eq!(s.in_range, y.abs() <= 0.01 + 1e-15);
    }
}

/// Found by `hertz_and_kalker_never_panic` in CI: a huge load on nearly flat
/// bodies overflowed the semi-axes to infinity and was returned as `Ok`.
#[test]
fn hertz_refuses_a_patch_beyond_f64() {
    let err = hertz::hertz(1.277954740248927e-86, 4.586917469113347e-88, 5.944841412895396e240, 210e9, 0.28).unwrap_err();
    assert!(err.to_string().contains("normal force"), "{err}");
    // An ordinary case on either side still works.
    assert!(hertz::hertz(1.0 / 0.46, 1.0 / 0.3, 1e5, 210e9, 0.28).is_ok());
}
