//! Hertz contact and Kalker's creep coefficients.

use railfmu::contact::hertz::{self, HertzShape};
use railfmu::contact::kalker::{self, ContactPatch};

/// Hertz's coefficients m, n as tabulated by Timoshenko & Goodier, *Theory of
/// Elasticity* (2nd ed., 1951, §140, table following eq. 214), with
/// cos θ = (B − A)/(A + B), a = m·[3πN(k1 + k2)/(4(A + B))]^{1/3}, b = n·[…].
/// That table is printed to three decimals and is accurate to about ±2 in the
/// last one (Cooper, J. Appl. Mech. 36 (1969) 296, lists errors in the older
/// Hertz tables), hence the tolerance of 0.0025.
const TIMOSHENKO: [(f64, f64, f64); 13] = [
    (30.0, 2.731, 0.493),
    (35.0, 2.397, 0.530),
    (40.0, 2.136, 0.567),
    (45.0, 1.926, 0.604),
    (50.0, 1.754, 0.641),
    (55.0, 1.611, 0.678),
    (60.0, 1.486, 0.717),
    (65.0, 1.378, 0.759),
    (70.0, 1.284, 0.802),
    (75.0, 1.202, 0.846),
    (80.0, 1.128, 0.893),
    (85.0, 1.061, 0.944),
    (90.0, 1.000, 1.000),
];

#[test]
fn hertz_coefficients_agree_with_the_classical_table() {
    for (theta, m, n) in TIMOSHENKO {
        let c = theta.to_radians().cos();
        // A + B = 1, B − A = cos θ; the major axis lies along the smaller curvature A (x).
        let (a_rel, b_rel) = (0.5 * (1.0 - c), 0.5 * (1.0 + c));
        let s = HertzShape::from_curvatures(2.0 * a_rel, 2.0 * b_rel).unwrap();
        assert!((s.m_x - m).abs() < 2.5e-3, "θ = {theta}: m {} vs {m}", s.m_x);
        assert!((s.m_y - n).abs() < 2.5e-3, "θ = {theta}: n {} vs {n}", s.m_y);
        assert!((s.m_y / s.m_x - n / m).abs() < 2.5e-3, "θ = {theta}: b/a");
        // Swapping the curvatures swaps the axes.
        let t = HertzShape::from_curvatures(2.0 * b_rel, 2.0 * a_rel).unwrap();
        assert!((t.m_x - s.m_y).abs() < 1e-12 && (t.m_y - s.m_x).abs() < 1e-12);
    }
}

#[test]
fn hertz_circle_and_scaling() {
    // Sphere of radius R on a plane (Johnson 1985, eqs 4.22–4.23):
    // a = (3NR/(4E*))^{1/3}, δ = a²/R, p0 = 3N/(2πa²).
    let (r, n, e, nu) = (0.46, 10e3, 210e9, 0.28);
    let c = hertz::hertz(1.0 / r, 1.0 / r, n, e, nu).unwrap();
    let es = e / (2.0 * (1.0 - nu * nu));
    let a = (3.0 * n * r / (4.0 * es)).cbrt();
    assert!((c.a / a - 1.0).abs() < 1e-12 && (c.b / a - 1.0).abs() < 1e-12);
    assert!((c.approach / (a * a / r) - 1.0).abs() < 1e-9, "{} vs {}", c.approach, a * a / r);
    assert!((c.max_pressure / (1.5 * n / (std::f64::consts::PI * a * a)) - 1.0).abs() < 1e-12);
    // Semi-axes scale with (N/E*)^{1/3} for any E, ν (Johnson eq 4.36).
    let c2 = hertz::hertz(1.0 / 0.46, 1.0 / 0.3, 8.0 * n, e, nu).unwrap();
    let c1 = hertz::hertz(1.0 / 0.46, 1.0 / 0.3, n, e, nu).unwrap();
    assert!((c2.a / c1.a - 2.0).abs() < 1e-12 && (c2.b / c1.b - 2.0).abs() < 1e-12);
    let c3 = hertz::hertz(1.0 / 0.46, 1.0 / 0.3, n, 8.0 * e, nu).unwrap();
    assert!((c1.a / c3.a - 2.0).abs() < 1e-12);
    // Elliptical approach: δ = 3NK(e)/(2π a E*) with a the major semi-axis (Johnson eq 3.64);
    // check against an independent evaluation of K by numerical quadrature.
    let (amaj, bmin) = (c1.a.max(c1.b), c1.a.min(c1.b));
    let m = 1.0 - (bmin / amaj).powi(2);
    let k: f64 = (0..20000)
        .map(|i| (i as f64 + 0.5) * std::f64::consts::FRAC_PI_2 / 20000.0)
        .map(|t| 1.0 / (1.0 - m * t.sin().powi(2)).sqrt())
        .sum::<f64>()
        * std::f64::consts::FRAC_PI_2
        / 20000.0;
    let delta = 3.0 * n * k / (2.0 * std::f64::consts::PI * amaj * es);
    assert!((c1.approach / delta - 1.0).abs() < 1e-8);
}

#[test]
fn hertz_rejects_non_hertzian_input_without_panicking() {
    assert!(hertz::hertz(1.0, -0.5, 1e4, 210e9, 0.3).is_err());
    assert!(hertz::hertz(0.0, 1.0, 1e4, 210e9, 0.3).is_err());
    assert!(hertz::hertz(1.0, 1.0, -1.0, 210e9, 0.3).is_err());
    assert!(hertz::hertz(1.0, 1.0, 1e4, 210e9, 0.7).is_err());
    let s = HertzShape::from_curvatures(2.0, 3.0).unwrap();
    assert_eq!(s.load(0.0, 1e11).a, 0.0);
    // Extreme ratios stay finite.
    let s = HertzShape::from_curvatures(1e-3, 1e5).unwrap();
    assert!(s.m_x.is_finite() && s.m_y.is_finite() && s.m_x > s.m_y);
}

/// Reads data/kalker-creep-coefficients.csv: (a, b, ν, C11, C22, C23).
fn csv_points() -> Vec<(f64, f64, f64, [f64; 3])> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/kalker-creep-coefficients.csv")).unwrap();
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#') && !l.starts_with("case")) {
        let f: Vec<&str> = line.split(',').collect();
        let g: f64 = f[1].parse().unwrap();
        let (a, b) = if f[0] == "a<=b" { (g, 1.0) } else { (1.0, g) };
        let v: Vec<f64> = f[2..].iter().map(|s| s.parse().unwrap()).collect();
        for (k, nu) in [0.0, 0.25, 0.5].into_iter().enumerate() {
            out.push((a, b, nu, [v[k], v[3 + k], v[6 + k]]));
        }
    }
    assert_eq!(out.len(), 19 * 3);
    out
}

#[test]
fn kalker_table_reproduces_the_csv_exactly() {
    // Source: Kalker 1990, Table E.3, as given in data/kalker-creep-coefficients.csv.
    for (a, b, nu, c) in csv_points() {
        let k = kalker::coefficients(a, b, nu).unwrap();
        assert_eq!([k.c11, k.c22, k.c23], c, "a = {a}, b = {b}, ν = {nu}");
        // Scale invariance: only a/b matters.
        let k2 = kalker::coefficients(3e-3 * a, 3e-3 * b, nu).unwrap();
        assert!((k2.c11 - k.c11).abs() < 1e-12 && (k2.c33 - k.c33).abs() < 1e-12);
    }
}

#[test]
fn kalker_interpolation_is_continuous_at_g_equal_one_and_quadratic_in_nu() {
    for nu in [0.0, 0.1, 0.25, 0.28, 0.5] {
        let at = kalker::coefficients(1.0, 1.0, nu).unwrap();
        for eps in [1e-6, 1e-9] {
            let lo = kalker::coefficients(1.0 - eps, 1.0, nu).unwrap(); // a < b
            let hi = kalker::coefficients(1.0, 1.0 - eps, nu).unwrap(); // a > b
            for (x, y) in [(lo.c11, at.c11), (hi.c11, at.c11), (lo.c22, at.c22), (hi.c23, at.c23), (lo.c33, at.c33), (hi.c33, at.c33)] {
                assert!((x - y).abs() < 20.0 * eps, "ν {nu}: {x} vs {y}");
            }
        }
    }
    // In ν: 1/C is the Lagrange parabola through the three columns (CSV notes).
    let pts = csv_points();
    let row: Vec<_> = pts.iter().filter(|p| p.0 == 0.6 && p.1 == 1.0).collect();
    let inv = |k: usize, nu: f64| {
        let (c0, c1, c2) = (row[0].3[k], row[1].3[k], row[2].3[k]);
        let l0 = (nu - 0.25) * (nu - 0.5) / (0.25 * 0.5);
        let l1 = nu * (nu - 0.5) / (0.25 * -0.25);
        let l2 = nu * (nu - 0.25) / (0.5 * 0.25);
        1.0 / (l0 / c0 + l1 / c1 + l2 / c2)
    };
    for nu in [0.1, 0.28, 0.4] {
        let k = kalker::coefficients(0.6, 1.0, nu).unwrap();
        assert!((k.c11 - inv(0, nu)).abs() < 1e-12 && (k.c22 - inv(1, nu)).abs() < 1e-12 && (k.c23 - inv(2, nu)).abs() < 1e-12);
    }
    assert!(kalker::coefficients(1.0, 1.0, 0.6).is_err());
    assert!(kalker::coefficients(0.0, 1.0, 0.3).is_err());
}

#[test]
fn c33_column_agrees_with_kalkers_slender_ellipse_asymptotics() {
    // Kalker (1967 thesis; 1990 §E.2): for a/b = g → 0 the coefficients tend to
    // C11 = π²/(4(1−ν)), C22 = π²/4, C23 = π√g/(3(1−ν)), C33 = π²/(16(1−ν)g)
    // (first order; ν = 0, where the corrections in ν vanish). The embedded
    // table's end row g = 0.1 must agree within the asymptotics' few per cent.
    let pi2 = std::f64::consts::PI.powi(2);
    let g: f64 = 0.1;
    let k = kalker::coefficients(g, 1.0, 0.0).unwrap();
    assert!((k.c11 / (pi2 / 4.0) - 1.0).abs() < 0.03);
    assert!((k.c22 / (pi2 / 4.0) - 1.0).abs() < 0.03);
    assert!((k.c23 / (std::f64::consts::PI * g.sqrt() / 3.0) - 1.0).abs() < 0.03);
    assert!((k.c33 / (pi2 / (16.0 * g)) - 1.0).abs() < 0.05, "C33 {}", k.c33);
    // For the circle C33 decreases with ν (Kalker Table E.3: 1.21, 1.19, 1.16).
    let c0 = kalker::coefficients(1.0, 1.0, 0.0).unwrap().c33;
    let c5 = kalker::coefficients(1.0, 1.0, 0.5).unwrap().c33;
    assert!(c5 < c0);
}

/// An independent published check of the C33 column: a cubic fit of Kalker's
/// C33 in b/a for each Poisson ratio, C33 = k1 + k2·q + k3·q² + k4·q³ with
/// q = b/a, from a public Python script (`kalkercoefficients(a, b, nu)`,
/// 2025; the script states no source). A fit of other numbers could not
/// reproduce the table to a few tenths of a per cent at 54 of 57 entries.
fn c33_fit(b_over_a: f64, nu: f64) -> f64 {
    let k1 = 0.72795 - 1.00202 * nu - 0.32695 * nu * nu;
    let k2 = 0.461755 + 1.002340 * nu + 0.081441 * nu * nu;
    let k3 = 0.023739 - 0.110640 * nu + 0.249008 * nu * nu;
    let k4 = -0.0012999 + 0.0063653 * nu - 0.0129114 * nu * nu;
    let q = b_over_a;
    k1 + q * (k2 + q * (k3 + q * k4))
}

#[test]
fn c33_column_agrees_with_an_independent_published_fit() {
    // Every table node (a/b = 0.1 … 1, b/a = 0.9 … 0.1) at ν = 0, 0.25, 0.5.
    // The fit follows the table within 1.2 % for b/a ≥ 0.2 (largest: +1.2 %
    // at b/a = 0.7, ν = 0); at b/a = 0.1 a cubic in b/a cannot follow the
    // table's end (−2.6 %, +0.5 %, +6.9 %), so that row is checked against
    // the fit only loosely and against the strip limit below.
    let mut worst: f64 = 0.0;
    for i in 1..=19 {
        let x = 0.1 * i as f64;
        let (a, b) = if x <= 1.0 + 1e-12 { (x, 1.0) } else { (1.0, 2.0 - x) };
        for nu in [0.0, 0.25, 0.5] {
            let c33 = kalker::coefficients(a, b, nu).unwrap().c33;
            let dev = c33_fit(b / a, nu) / c33 - 1.0;
            let tol = if i == 19 { 0.075 } else { 0.013 };
            assert!(dev.abs() < tol, "a/b = {:.3}, ν = {nu}: table {c33}, fit {}", a / b, c33_fit(b / a, nu));
            if i < 19 {
                worst = worst.max(dev.abs());
            }
        }
    }
    // Not a loose fit by accident: its typical error is a few tenths of a per cent.
    assert!(worst > 0.005 && worst < 0.013, "largest deviation {worst}");
}

#[test]
fn c33_column_approaches_the_strip_limit_as_the_ellipse_narrows() {
    // Strip theory (each lateral slice of a patch short in the rolling
    // direction carries the two-dimensional traction πG·a(y)·ξ/(2(1−ν)),
    // which integrated over the ellipse gives Kalker's C11 → π²/(4(1−ν))):
    // spin makes ξ = φ·y in the slice at y, so Mz = ∫ y·πG a(y)φy/(2(1−ν)) dy
    // = π²G·a·b³φ/(16(1−ν)), i.e. C33 → π²/(16(1−ν)·g) for g = a/b → 0.
    // The table must tend to it monotonically as g decreases.
    let pi2 = std::f64::consts::PI.powi(2);
    for nu in [0.0, 0.25, 0.5] {
        let err = |g: f64| kalker::coefficients(g, 1.0, nu).unwrap().c33 / (pi2 / (16.0 * (1.0 - nu) * g)) - 1.0;
        let (e1, e2, e3) = (err(0.1), err(0.2), err(0.3));
        assert!(e1.abs() < 0.06, "ν = {nu}: {e1}");
        assert!(e1.abs() < e2.abs() && e2.abs() < e3.abs(), "ν = {nu}: {e1} {e2} {e3}");
    }
}

#[test]
fn creep_coefficients_follow_theory_section_1() {
    // docs/EQUATIONS.md §1: f11 = G·a·b·C11, f22 = G·a·b·C22, f23 = G·(ab)^1.5·C23, f33 = G·(ab)²·C33.
    let (a, b, g) = (6e-3, 4e-3, 82e9);
    let p = ContactPatch::new(a, b, g, 0.28).unwrap();
    let c = p.coefficients;
    assert_eq!(p.f11(), g * a * b * c.c11);
    assert_eq!(p.f22(), g * a * b * c.c22);
    assert!((p.f23() - g * (a * b).powf(1.5) * c.c23).abs() < 1e-9 * p.f23());
    assert!((p.f33() - g * (a * b).powi(2) * c.c33).abs() < 1e-9 * p.f33());
}

/// Kalker's C33 column (Table E.3) as two public tabulations print it,
/// independent of the table in `kalker.rs`: rows a/b = 0.1 … 1.0, then
/// b/a = 0.9 … 0.1.
/// - All three Poisson ratios (ν = 0, 0.25, 0.5), rounded to two decimals:
///   `c33tab` of the SimRail wheel–rail contact library
///   (github.com/RoccoLiberoGiossi/SimRail, `lib/contact_kalkers_table.py`,
///   commit 1f6760a1); its C11/C22/C23 rows agree with CONTACT's `linrol`.
/// - ν = 0.25 to three significant figures: the `[g, C11, C22, C23, C33]`
///   rows of a vehicle–track dynamics code's contact tables
///   (github.com/zzh158shallow-tech/JBG_SDITT,
///   `python/sditt/profiles/geometry.py`, commit 60c1c790), whose C11 … C23
///   are exactly those of the data file.
const C33_TWO_DECIMALS: [[f64; 3]; 19] = [
    [6.42, 8.28, 11.7],
    [3.46, 4.27, 5.66],
    [2.49, 2.96, 3.72],
    [2.02, 2.32, 2.77],
    [1.74, 1.93, 2.22],
    [1.56, 1.68, 1.86],
    [1.43, 1.50, 1.60],
    [1.34, 1.37, 1.42],
    [1.27, 1.27, 1.27],
    [1.21, 1.19, 1.16],
    [1.16, 1.11, 1.06],
    [1.10, 1.04, 0.95],
    [1.05, 0.97, 0.85],
    [1.01, 0.89, 0.75],
    [0.96, 0.82, 0.65],
    [0.91, 0.75, 0.55],
    [0.87, 0.67, 0.45],
    [0.83, 0.60, 0.34],
    [0.80, 0.53, 0.23],
];
const C33_NU025_THREE_FIGURES: [f64; 19] =
    [8.28, 4.27, 2.96, 2.32, 1.93, 1.68, 1.50, 1.37, 1.27, 1.19, 1.110, 1.040, 0.965, 0.892, 0.819, 0.747, 0.674, 0.601, 0.526];

#[test]
fn c33_column_is_kalkers_as_two_public_tabulations_print_it() {
    for i in 0..19 {
        let x = 0.1 * (i + 1) as f64;
        let (a, b) = if x <= 1.0 + 1e-12 { (x, 1.0) } else { (1.0, 2.0 - x) };
        for (j, nu) in [0.0, 0.25, 0.5].into_iter().enumerate() {
            let c33 = kalker::coefficients(a, b, nu).unwrap().c33;
            // Rounded to two decimals (three figures above 10) it is the printed value.
            let printed = C33_TWO_DECIMALS[i][j];
            let rounded = if c33 >= 10.0 { (c33 * 10.0).round() / 10.0 } else { (c33 * 100.0).round() / 100.0 };
            assert!((rounded - printed).abs() < 1e-9, "row {}, ν = {nu}: table {c33}, printed {printed}", i + 1);
        }
        let c33 = kalker::coefficients(a, b, 0.25).unwrap().c33;
        assert!(
            (c33 - C33_NU025_THREE_FIGURES[i]).abs() < 1e-9,
            "row {}, ν = 0.25: table {c33}, printed {}",
            i + 1,
            C33_NU025_THREE_FIGURES[i]
        );
    }
}

/// The table evaluated once at a model's ν gives the same coefficients, to
/// the last bit, as the full interpolation in g and ν on every call.
#[test]
fn kalker_at_one_poisson_ratio_equals_the_full_lookup() {
    for nu in [0.0, 0.1, 0.25, 0.28, 0.3, 0.5] {
        let t = kalker::KalkerAtPoisson::new(nu).unwrap();
        for i in 0..=400 {
            let ratio = 10f64.powf(-1.2 + 2.4 * i as f64 / 400.0);
            let (a, b) = (ratio, 1.0);
            assert_eq!(t.coefficients(a, b).unwrap(), kalker::coefficients(a, b, nu).unwrap(), "a/b = {ratio}, ν = {nu}");
        }
    }
    assert!(kalker::KalkerAtPoisson::new(0.6).is_err());
}
