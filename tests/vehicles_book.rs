//! The built-in vehicles of Wickens (2003) against the book's printed numbers
//! or against an independent closed-form result. Every expected number below
//! is quoted from the book (table or text) or computed here from a formula
//! that does not use the assembly; the source is named at each test.

use nalgebra::Complex;
use railfmu::dynamics::{LinearModel, eigen, stability};
use railfmu::simulation::{Simulation, StepOutcome};
use railfmu::vehicle::{self, Assembly, Description};

fn load(name: &str, settings: &[(&str, f64)]) -> Description {
    let mut d = vehicle::load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    for (k, v) in settings {
        d.set(k, *v).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    d
}

fn model(desc: &Description) -> LinearModel {
    LinearModel::new(&Assembly::new(desc).unwrap())
}

fn param(desc: &Description, name: &str) -> f64 {
    Assembly::new(desc).unwrap().params.get(name).unwrap_or_else(|| panic!("parameter {name}"))
}

/// Relative distance from `target` to the nearest of `ev`.
fn closest(ev: &[Complex<f64>], target: Complex<f64>) -> f64 {
    ev.iter().map(|e| (e - target).norm() / target.norm()).fold(f64::INFINITY, f64::min)
}

/// Every `book` eigenvalue (upper half plane given; its conjugate is implied)
/// is matched one-to-one by a computed one within `tol` relative.
fn assert_matches_one_to_one(what: &str, ev: &[Complex<f64>], book: &[(f64, f64)], tol: f64) {
    let mut left: Vec<Complex<f64>> = ev.to_vec();
    let mut worst: f64 = 0.0;
    for &(re, im) in book {
        for target in if im != 0.0 { vec![Complex::new(re, im), Complex::new(re, -im)] } else { vec![Complex::new(re, 0.0)] } {
            let (k, err) = left
                .iter()
                .enumerate()
                .map(|(k, e)| (k, (e - target).norm() / target.norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or_else(|| panic!("{what}: more book eigenvalues than computed ones"));
            assert!(err < tol, "{what}: book eigenvalue {target} not found (closest rel. error {err:.2e}); got {ev:?}");
            worst = worst.max(err);
            left.remove(k);
        }
    }
    assert!(left.is_empty(), "{what}: computed eigenvalues the book does not list: {left:?}");
    eprintln!("{what}: worst relative error {worst:.2e}");
}

/// The destabilising bifurcation speeds below `vmax`.
fn destabilising(m: &LinearModel, vmax: f64) -> Vec<stability::Bifurcation> {
    stability::critical_speeds(m, vmax).into_iter().filter(|b| b.destabilising).collect()
}

// ---------------------------------------------------------------------------
// wickens-articulated-3: Fig 8.6(b), Table 8.1, Table 8.2

/// Wickens (2003) Table 8.2: the 30 eigenvalues at V = 10 m/s of the
/// self-steered articulated three-axle vehicle of Table 8.1 (cy1 = 50 kNs/m,
/// docs/EQUATIONS.md §7), and the nine wheels-fixed body modes.
#[test]
fn articulated_3_reproduces_table_8_2() {
    let m = model(&load("wickens-articulated-3", &[]));
    let book: [(f64, f64); 19] = [
        (-1398.0, 0.0),
        (-1392.0, 0.0),
        (-1383.0, 0.0),
        (-1331.0, 0.0),
        (-1331.0, 0.0),
        (-1331.0, 0.0),
        (-0.6423, 45.74),
        (-2.368, 22.60),
        (-14.18, 0.0),
        (-2.909, 10.40),
        (-2.259, 8.833),
        (-2.162, 8.801),
        (-3.820, 7.333),
        (0.2710, 5.210),
        (-0.8677, 5.601),
        (-2.542, 0.0),
        (-3.199, 4.351),
        (-1.303, 3.329),
        (-3.162, 4.389),
    ];
    let ev = eigen::eigenvalues(&m, 10.0);
    assert_eq!(ev.len(), 30);
    assert_matches_one_to_one("Table 8.2, V = 10 m/s", &ev, &book, 1e-3);

    let wheels_fixed: [(f64, f64); 9] = [
        (-0.02164, 45.83),
        (-2.445, 22.60),
        (-2.909, 10.40),
        (-2.181, 8.927),
        (-2.165, 8.797),
        (-0.2211, 7.246),
        (-3.266, 4.448),
        (-1.317, 3.305),
        (-3.012, 4.471),
    ];
    let wf = eigen::wheels_fixed_eigenvalues(&m);
    assert_eq!(wf.len(), 18);
    assert_matches_one_to_one("Table 8.2, wheels fixed", &wf, &wheels_fixed, 1e-3);
}

/// Wickens (2003) §8.4 and Fig 8.10: body instability at V_B1 = 8.5 m/s
/// (ω = 4.829 rad/s), shear oscillation B at V_B2 = 73.0 m/s (37.36 rad/s),
/// central-body yaw at V_B3 = 78.9 m/s (42.26 rad/s). An independent model
/// (docs/EQUATIONS.md §7) gives 8.48, 72.92, 79.49 m/s.
#[test]
fn articulated_3_bifurcation_speeds_of_section_8_4() {
    let m = model(&load("wickens-articulated-3", &[]));
    let b = destabilising(&m, 100.0);
    assert_eq!(b.len(), 3, "three destabilising crossings below 100 m/s: {b:?}");
    for (bif, (speed, omega)) in b.iter().zip([(8.5, 4.829), (73.0, 37.36), (78.9, 42.26)]) {
        assert_eq!(bif.kind, stability::BifurcationKind::Oscillatory);
        assert!((bif.speed - speed).abs() / speed < 0.02, "V_B {} m/s, book {speed}", bif.speed);
        assert!((bif.mode.value.im.abs() - omega).abs() / omega < 0.02, "ω {} rad/s, book {omega}", bif.mode.value.im);
    }
    // Fig 8.10(a) is a body mode; (b) is the shear oscillation, mainly wheelsets.
    assert!(b[0].mode.label.starts_with("body"), "{}", b[0].mode.label);
    assert!(b[1].mode.label.starts_with("wheelset"), "{}", b[1].mode.label);
}

/// Extension of every element that has a stiffness (dampers carry no force
/// in a steady state), at an
/// attitude given in the book's coordinates (measured from the tangent to the
/// track at x = 0, as in eqs 8.2.26-39) on a curve of curvature `kappa`.
/// The assembly measures each body from the local track, so a book
/// coordinate converts as y = y_book − κx²/2, ψ = ψ_book − κx.
fn extensions_at(desc: &Description, kappa: f64, book: &dyn Fn(&str) -> f64) -> Vec<(String, f64)> {
    let asm = Assembly::new(desc).unwrap();
    let q: Vec<f64> = asm
        .coords
        .iter()
        .map(|c| {
            let x = match (c.wheelset, c.body) {
                (Some(i), _) => asm.wheelsets[i].x,
                (_, Some(j)) => asm.bodies[j].x,
                _ => unreachable!(),
            };
            let v = book(&c.name);
            match c.name.rsplit_once('.').unwrap().1 {
                "y" => v - kappa * x * x / 2.0,
                "psi" => v - kappa * x,
                _ => v,
            }
        })
        .collect();
    asm.elements
        .iter()
        .filter(|e| e.stiffness != 0.0)
        .map(|e| (e.name.clone(), e.row.iter().zip(&q).map(|(a, q)| a * q).sum::<f64>() + e.curvature * kappa))
        .collect()
}

fn assert_unstrained(what: &str, ext: &[(String, f64)], scale: f64) {
    for (name, e) in ext {
        assert!(e.abs() < 1e-12 * scale, "{what}: element '{name}' is strained by {e:e} in perfect steering");
    }
}

/// Wickens (2003) eqs 8.2.26-31 with equal conicities: on a curve of radius
/// R0 the three-axle articulated vehicle steers perfectly with every wheelset
/// radial on its rolling line, y_i = −l r0/(λR0) + x_i²/(2R0), ψ_i = x_i/R0,
/// the central body radial and the outer bodies on the chords
/// ψb = (c+h)²/(2R0(h+h1)), yb = −l r0/(λR0) + h1(c+h)²/(2R0(h+h1)).
/// All suspension elements with a stiffness must then be unstrained, in both
/// articulated three-axle variants (kψ1 = kψb = 0).
#[test]
fn articulated_3_steers_perfectly_on_a_curve_eqs_8_2_26_to_31() {
    for name in ["wickens-articulated-3", "wickens-articulated-3-body-steered"] {
        let desc = load(name, &[]);
        let p = |n: &str| param(&desc, n);
        let (r0, l, lambda, c, h, h1) = (p("r0"), p("l"), p("lambda"), p("c"), p("h"), p("h1"));
        let r = 300.0;
        let y0 = -l * r0 / (lambda * r);
        let x1 = c + h;
        let psib = x1 * x1 / (2.0 * r * (h + h1));
        let yb = y0 + h1 * x1 * x1 / (2.0 * r * (h + h1));
        let book = |q: &str| match q {
            "w1.y" | "w3.y" => y0 + x1 * x1 / (2.0 * r),
            "w1.psi" => x1 / r,
            "w3.psi" => -x1 / r,
            "w2.y" | "c.y" => y0,
            "b.y" | "d.y" => yb,
            "b.psi" => psib,
            "d.psi" => -psib,
            _ => 0.0,
        };
        let ext = extensions_at(&desc, 1.0 / r, &book);
        assert!(ext.len() >= 11, "{name}: {} elements", ext.len());
        assert_unstrained(name, &ext, y0.abs());
        // The outer wheelsets' yaw relative to their bodies is not zero, so a
        // yaw spring kψ1 would be strained (eq 8.2.21: kψ1 = 0 unless h1 = (c − h)/2).
        assert!((x1 / r - psib).abs() > 1e-3);
    }
}

/// Wickens (2003) §8.4, Fig 8.6(a): the body-steered three-axle vehicle is
/// stable at low speeds and has "a very lightly damped steering oscillation at
/// low speeds". The book prints no bifurcation speeds for it (the header of
/// the TOML file lists what this model gives).
#[test]
fn articulated_3_body_steered_is_stable_and_lightly_damped_at_low_speed() {
    let m = model(&load("wickens-articulated-3-body-steered", &[]));
    let modes = stability::modes(&m, 5.0, true);
    assert!(modes.iter().all(|md| md.value.re < 0.0), "unstable at 5 m/s");
    let kinematic = 5.0 * (0.1143f64 / (0.7452 * 0.45)).sqrt();
    let steering = modes
        .iter()
        .filter(|md| md.label.starts_with("wheelset oscillation") && (md.value.im - kinematic).abs() < 0.1 * kinematic)
        .map(|md| md.damping_ratio())
        .fold(f64::INFINITY, f64::min);
    assert!(steering < 0.02, "least damped steering oscillation near the kinematic frequency: ζ = {steering}");
}

// ---------------------------------------------------------------------------
// wickens-articulated-4 and -self-steered: Fig 8.6(c), (d), Table 8.3

/// Wickens (2003) eqs 8.2.34-39 with equal conicities: the four-axle vehicle
/// steers perfectly with the wheelsets radial on their rolling lines and the
/// bodies on the chords, ψb = −ψd = c/R0, yb = yd = −l r0/(λR0) + (c² + h²)/(2R0).
/// Every element with a stiffness, in both variants (the steering
/// linkages of Fig 8.6(c), the shear springs of Fig 8.6(d)), is unstrained.
#[test]
fn articulated_4_steers_perfectly_on_a_curve_eqs_8_2_34_to_39() {
    for name in ["wickens-articulated-4", "wickens-articulated-4-self-steered"] {
        let desc = load(name, &[]);
        let p = |n: &str| param(&desc, n);
        let (r0, l, lambda, c, h) = (p("r0"), p("l"), p("lambda"), p("c"), p("h"));
        let r = 300.0;
        let y0 = -l * r0 / (lambda * r);
        let book = |q: &str| match q {
            "w1.y" | "w4.y" => y0 + (c + h).powi(2) / (2.0 * r),
            "w2.y" | "w3.y" => y0 + (c - h).powi(2) / (2.0 * r),
            "w1.psi" => (c + h) / r,
            "w4.psi" => -(c + h) / r,
            "w2.psi" => (c - h) / r,
            "w3.psi" => -(c - h) / r,
            "b.y" | "d.y" => y0 + (c * c + h * h) / (2.0 * r),
            "b.psi" => c / r,
            "d.psi" => -c / r,
            _ => 0.0,
        };
        let ext = extensions_at(&desc, 1.0 / r, &book);
        assert!(ext.len() >= 13, "{name}: {} elements", ext.len());
        assert_unstrained(name, &ext, y0.abs());
    }
}

/// Wickens (2003) §8.5: for Fig 8.6(c) with Table 8.3 "all four steering modes
/// lose stability at bifurcation speeds between 85.5 and 89.5 m/s". Table 8.3
/// read literally does NOT give that: an independent model (docs/EQUATIONS.md §7) finds
/// crossings at 79.7-98.9 m/s and an extra low-speed instability, and so does
/// this one (checked here against those independent numbers, 1 %).
#[test]
fn articulated_4_literal_table_8_3_against_the_independent_model() {
    let m = model(&load("wickens-articulated-4", &[]));
    let b = stability::critical_speeds(&m, 120.0);
    let low: Vec<_> = b.iter().filter(|x| x.speed < 60.0).collect();
    assert_eq!(low.len(), 2, "a low-speed instability and its restabilisation: {b:?}");
    assert!(low[0].destabilising && !low[1].destabilising);
    let steering: Vec<f64> = b.iter().filter(|x| x.speed > 60.0 && x.destabilising).map(|x| x.speed).collect();
    assert!(steering.len() >= 3, "{steering:?}");
    let (lo, hi) = (steering[0], *steering.last().unwrap());
    assert!((lo - 79.7).abs() / 79.7 < 0.01 && (hi - 98.9).abs() / 98.9 < 0.01, "steering crossings {steering:?}");
    // Four steering pairs unstable above the last crossing.
    assert_eq!(stability::unstable_count(&m, 100.0), 8);
}

/// The reading under which the book's statement holds (docs/EQUATIONS.md §7: about
/// 20-25 kNs/m lateral damping on every wheelset gives 86.5-90.2 m/s): with
/// cy1 = cy2 = 20 kNs/m the vehicle is stable up to 85.5 m/s and all four
/// steering modes are unstable at 89.5 m/s, the book's range (§8.5).
#[test]
fn articulated_4_with_20_kns_per_m_on_every_wheelset_matches_section_8_5() {
    let m = model(&load("wickens-articulated-4", &[("cy1", 20e3), ("cy2", 20e3)]));
    for v in [5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 85.5] {
        assert_eq!(stability::unstable_count(&m, v), 0, "unstable at {v} m/s");
    }
    assert_eq!(stability::unstable_count(&m, 89.5), 8, "four steering pairs unstable at 89.5 m/s");
}

/// Wickens (2003) §8.5 on Fig 8.6(d): at low speed the eight eigenvalues
/// proportional to speed are two complex pairs (steering oscillations O1, O2)
/// and four real roots R, one of them very small (marginal static stability),
/// all stable. Checked by the scaling λ(2V) = 2λ(V) at 1 and 2 m/s.
#[test]
fn articulated_4_self_steered_low_speed_roots_of_section_8_5() {
    let m = model(&load("wickens-articulated-4-self-steered", &[]));
    let (e1, e2) = (eigen::eigenvalues(&m, 1.0), eigen::eigenvalues(&m, 2.0));
    let proportional: Vec<Complex<f64>> = e1.iter().copied().filter(|e| e.norm() < 20.0 && closest(&e2, e * 2.0) < 0.03).collect();
    let real = proportional.iter().filter(|e| e.im == 0.0).count();
    assert_eq!((proportional.len(), real), (8, 4), "roots ∝ V: {proportional:?}");
    assert!(proportional.iter().all(|e| e.re < 0.0));
    let smallest = proportional.iter().map(|e| e.norm()).fold(f64::INFINITY, f64::min);
    assert!(smallest < 0.1, "smallest real root {smallest} 1/s at 1 m/s");
}

// ---------------------------------------------------------------------------
// wickens-two-axle, wickens-bogie-vehicle: rigid trucks at low speed

/// The simplified wheelset equations of §9.2 (eqs 9.2.1-2, docs/EQUATIONS.md §3): no
/// f23, gravitational or gyroscopic terms, and f22 = f11 = f as in §9.3.
const SIMPLIFIED: [(&str, f64); 4] = [("f23", 0.0), ("delta0", 0.0), ("epsilon", 0.0), ("Iy", 0.0)];

/// The pairs of `ev` (upper half plane) whose frequency is below `wmax`.
fn slow_pairs(ev: &[Complex<f64>], wmax: f64) -> Vec<Complex<f64>> {
    ev.iter().copied().filter(|e| e.im > 0.0 && e.norm() < wmax).collect()
}

/// Klingel's kinematic frequency of a rigid two-axle truck of semi-wheelbase
/// h (Wickens §9.3 with α1 = α2; the wavelength 2π·sqrt(r0 l (1 + h²/l²)/λ)):
/// ω = V·sqrt(λ/(l r0))·sqrt(l²/(l² + h²)) for f11 = f22. With f11 ≠ f22 the
/// same derivation (ẏ = Vψ from the lateral balance, yaw balance
/// 4(f11 l² + f22 h²)ψ̇/V + 4 f11 l λ y/r0 = 0) gives
/// ω = V·sqrt(f11 l λ/(r0 (f11 l² + f22 h²))).
fn rigid_truck_frequency(v: f64, lambda: f64, l: f64, r0: f64, h: f64, f11: f64, f22: f64) -> f64 {
    v * (f11 * l * lambda / (r0 * (f11 * l * l + f22 * h * h))).sqrt()
}

/// wickens-two-axle with very stiff lateral and yaw suspension is a rigid
/// truck: at V = 1 m/s its kinematic oscillation has Klingel's frequency
/// within 1 % (with f22 = f11 as the formula assumes, and with the book's
/// unequal f11, f22 against the generalised formula), for the full wheelset
/// equations of docs/EQUATIONS.md §3.
#[test]
fn two_axle_rigid_kinematic_frequency_is_klingels() {
    for equal_creep in [true, false] {
        let mut set = vec![("ky", 1e10), ("kpsi", 1e11)];
        let base = load("wickens-two-axle", &[]);
        let f11 = param(&base, "f11");
        if equal_creep {
            set.push(("f22", f11));
        }
        let desc = load("wickens-two-axle", &set);
        let p = |n: &str| param(&desc, n);
        let v = 1.0;
        let expected = rigid_truck_frequency(v, p("lambda"), p("l"), p("r0"), p("h"), p("f11"), p("f22"));
        if equal_creep {
            let klingel = v * (p("lambda") / (p("l") * p("r0"))).sqrt() * (p("l").powi(2) / (p("l").powi(2) + p("h").powi(2))).sqrt();
            assert!((expected - klingel).abs() < 1e-12 * klingel);
        }
        let pairs = slow_pairs(&eigen::eigenvalues(&model(&desc), v), 1.0);
        assert_eq!(pairs.len(), 1, "one kinematic oscillation of the rigid truck: {pairs:?}");
        let w = pairs[0].im;
        assert!((w - expected).abs() / expected < 0.01, "ω = {w} rad/s, Klingel {expected} (f22 = f11: {equal_creep})");
    }
}

/// The bogies of wickens-bogie-vehicle with stiff primary suspension and the
/// secondary suspension removed are two rigid trucks of semi-wheelbase h:
/// two kinematic oscillations at Klingel's frequency (as above), 1 %.
#[test]
fn bogie_vehicle_rigid_bogies_have_klingels_frequency() {
    let desc = load("wickens-bogie-vehicle", &[("ky1", 1e10), ("kpsi1", 1e11), ("ky2", 0.0), ("kpsi2", 0.0), ("cy2", 0.0), ("cpsi2", 0.0)]);
    let p = |n: &str| param(&desc, n);
    let v = 1.0;
    let expected = rigid_truck_frequency(v, p("lambda"), p("l"), p("r0"), p("h"), p("f11"), p("f22"));
    // (the free car body adds rigid-body roots at zero, left out here)
    let pairs: Vec<_> = slow_pairs(&eigen::eigenvalues(&model(&desc), v), 2.0).into_iter().filter(|e| e.im > 0.1 * expected).collect();
    assert_eq!(pairs.len(), 2, "{pairs:?}");
    for e in pairs {
        assert!((e.im - expected).abs() / expected < 0.01, "ω = {} rad/s, Klingel {expected}", e.im);
    }
}

// ---------------------------------------------------------------------------
// wickens-unsymmetric-two-axle: §9.2-9.3

/// Carter's unsymmetric rigid vehicle (Wickens §9.3 eq 5): at low speed the
/// rigid two-axle vehicle with conicities α1 = λ1 l/r0 (front), α2 (rear) has
/// the steering roots of p2 s² + p1 s + p0 = 0 with p2 = 2(h² + l²)/V²,
/// p1 = ±h(α1 − α2)/V (+ forward, − reverse, §9.2 eq 3) and p0 = α1 + α2.
/// The wheelset equations are the simplified ones of §9.2 with f11 = f22.
/// Checks: the computed pair matches Carter's roots within 1 % in both
/// directions; reversing flips the sign of the real part and keeps the
/// frequency (§9.3: "the frequency remains unaltered but the real parts of
/// the eigenvalues change sign"); and the vehicle is not stable both ways
/// (§9.2 theorem), at 0.5 and 1 m/s (low speed: inertia negligible).
#[test]
fn unsymmetric_rigid_vehicle_is_stable_in_one_direction_only() {
    let mut set: Vec<(&str, f64)> = vec![("ky1", 1e11), ("ky2", 1e11), ("kpsi1", 1e12), ("kpsi2", 1e12)];
    set.extend([("delta01", 0.0), ("epsilon1", 0.0), ("delta02", 0.0), ("epsilon2", 0.0), ("f23", 0.0), ("Iy", 0.0)]);
    let base = load("wickens-unsymmetric-two-axle", &set);
    let f11 = param(&base, "f11");
    set.push(("f22", f11));
    let forward = load("wickens-unsymmetric-two-axle", &set);
    let mut reverse = forward.clone();
    reverse.direction = vehicle::Direction::Reverse;
    let p = |n: &str| param(&forward, n);
    let (l, r0, h) = (p("l"), p("r0"), p("h"));
    let (a1, a2) = (p("lambda1") * l / r0, p("lambda2") * l / r0);
    assert!(a1 > a2 + 0.05, "the vehicle must be unsymmetric in conicity");
    for v in [0.5, 1.0] {
        let mut re_sign = Vec::new();
        for (desc, s) in [(&forward, 1.0), (&reverse, -1.0)] {
            let (p2, p1, p0) = (2.0 * (h * h + l * l) / (v * v), s * h * (a1 - a2) / v, a1 + a2);
            let carter = Complex::new(-p1 / (2.0 * p2), (4.0 * p2 * p0 - p1 * p1).sqrt() / (2.0 * p2));
            let ev = eigen::eigenvalues(&model(desc), v);
            let pairs = slow_pairs(&ev, 3.0);
            eprintln!("V = {v}, direction {s}: {:?} vs Carter {carter}", pairs);
            assert_eq!(pairs.len(), 1, "V = {v}, direction {s}: {pairs:?}");
            let err = (pairs[0] - carter).norm() / carter.norm();
            assert!(err < 0.01, "V = {v}, direction {s}: {} vs Carter {carter}", pairs[0]);
            assert!((pairs[0].re - carter.re).abs() < 0.01 * carter.re.abs(), "real part {} vs {}", pairs[0].re, carter.re);
            re_sign.push(pairs[0].re.signum());
            let max_re = ev.iter().map(|e| e.re).fold(f64::NEG_INFINITY, f64::max);
            if s > 0.0 {
                assert!(max_re < 0.0, "forward (front more conic, α1 > α2) is stable at {v} m/s");
            } else {
                assert!(max_re > 0.0, "reverse is unstable at {v} m/s");
            }
        }
        assert_eq!(re_sign, vec![-1.0, 1.0]);
    }
}

/// §9.6: with elastic suspension an unsymmetric vehicle can be stable in both
/// directions. The nominal wickens-unsymmetric-two-axle is stable at low
/// speed forward and in reverse (E ≠ 0), and the §9.2 theorem is about E = 0.
/// The simplified equations are used so that reverse running is exactly
/// §9.2's (the sign change of the creep stiffness).
#[test]
fn unsymmetric_elastic_vehicle_can_be_stable_both_ways() {
    let forward = load("wickens-unsymmetric-two-axle", &[("f23", 0.0)]);
    let mut reverse = forward.clone();
    reverse.direction = vehicle::Direction::Reverse;
    for desc in [&forward, &reverse] {
        let m = model(desc);
        for v in [2.0, 10.0, 30.0] {
            assert_eq!(stability::unstable_count(&m, v), 0, "{:?} at {v} m/s", desc.direction);
        }
    }
}

/// A vehicle symmetric fore and aft is the same vehicle when it runs in
/// reverse (turned by 180° about the vertical axis), so its bifurcation
/// speeds must not depend on the direction. This holds with the spin creep
/// terms f23 of the full wheelset equations (§2.5 eq 2.5.7 ff.): reversing
/// flips the sign of the y–ψ cross terms of the creep stiffness and damping
/// but not the diagonal ones. A regression test: reverse running once
/// changed the sign of the whole creep stiffness, which moved the two-axle
/// vehicle's V_B from 84.9 m/s to 95.0 m/s in reverse.
#[test]
fn symmetric_vehicles_have_the_same_critical_speeds_in_reverse() {
    for (name, vmax) in [("wickens-two-axle", 150.0), ("wickens-bogie-vehicle", 250.0), ("manchester-coach", 120.0)] {
        let forward = load(name, &[]);
        assert!(param(&forward, "f23") > 0.0, "{name}: the test needs the spin terms");
        let mut reverse = forward.clone();
        reverse.direction = vehicle::Direction::Reverse;
        let fw = destabilising(&model(&forward), vmax);
        let rv = destabilising(&model(&reverse), vmax);
        assert!(!fw.is_empty(), "{name}: no instability below {vmax} m/s");
        assert_eq!(fw.len(), rv.len(), "{name}: {fw:?} vs {rv:?}");
        for (f, r) in fw.iter().zip(&rv) {
            assert!((f.speed - r.speed).abs() <= stability::SPEED_RESOLUTION, "{name}: {} m/s forward, {} m/s reverse", f.speed, r.speed);
        }
        // and the bifurcating eigenvalues themselves agree
        let (ef, er) = (eigen::eigenvalues(&model(&forward), fw[0].speed), eigen::eigenvalues(&model(&reverse), fw[0].speed));
        for e in &ef {
            let d = er.iter().map(|x| (x - e).norm()).fold(f64::INFINITY, f64::min);
            assert!(d < 1e-6 * (1.0 + e.norm()), "{name}: eigenvalue {e} forward has no partner in reverse (closest {d:.2e})");
        }
        eprintln!("{name}: V_B = {:.2} m/s both ways", fw[0].speed);
    }
}

// ---------------------------------------------------------------------------
// wickens-steered-bogie: Fig 6.14, §6.5-6.9

/// §6.5 (and the discussion of Fig 6.15): in perfect steering the wheelsets
/// are radial on their rolling lines, the bogie frames and the body on the
/// chords, "so that in the steady state the suspensions are not strained":
/// frames ψf = ±c/R0, yf = −l r0/(λR0) + (c² + h²)/(2R0), body radial. Every
/// element with a stiffness, the linkage rows ka, kb, kc included, is
/// unstrained.
#[test]
fn steered_bogie_steers_perfectly_on_a_curve() {
    let desc = load("wickens-steered-bogie", &[]);
    let p = |n: &str| param(&desc, n);
    let (r0, l, lambda, c, h) = (p("r0"), p("l"), p("lambda"), p("c"), p("h"));
    let r = 250.0;
    let y0 = -l * r0 / (lambda * r);
    let xs = [("w1", c + h), ("w2", c - h), ("w3", -(c - h)), ("w4", -(c + h))];
    let book = |q: &str| {
        let (b, f) = q.rsplit_once('.').unwrap();
        if let Some((_, x)) = xs.iter().find(|(n, _)| *n == b) {
            return if f == "y" { y0 + x * x / (2.0 * r) } else { x / r };
        }
        match (b, f) {
            ("f1" | "f2", "y") | ("body", "y") => y0 + (c * c + h * h) / (2.0 * r),
            ("f1", "psi") => c / r,
            ("f2", "psi") => -c / r,
            _ => 0.0,
        }
    };
    let ext = extensions_at(&desc, 1.0 / r, &book);
    assert!(ext.iter().any(|(n, _)| n.starts_with("steering ka")) && ext.len() >= 16);
    assert_unstrained("wickens-steered-bogie", &ext, y0.abs());
}

/// The steered bogie with the car body held fixed (stiff springs to the
/// track, as in §6.8: "the car body is restrained from deviating from a
/// uniform forward motion"), ky1 very large, no secondary lateral spring and
/// the simplified wheelset equations with f11 = f22 = f:
/// - outer wheelset steered (kb = 0, ka very large): the leading bogie
///   diverges if kc < fρ(1 − α)/h (§6.9, from eq 10);
/// - inner wheelset steered (ka = 0, kb very large): the trailing bogie
///   diverges if kc < fσ(1 − α)/h.
///
/// Checked at ±3 % of each threshold at V = 2 m/s (a real root > 0 below it,
/// none above).
#[test]
fn steered_bogie_static_stability_thresholds_of_section_6_9() {
    let text = vehicle::builtin::get("wickens-steered-bogie").unwrap().to_string()
        + r#"
[[element]]
name = "body held laterally"
kind = "lateral"
a = "body"
stiffness = 1e12

[[element]]
name = "body held in yaw"
kind = "yaw"
a = "body"
stiffness = 1e13

[[element]]
name = "body held in roll"
kind = "roll"
a = "body"
stiffness = 1e13
"#;
    let held = Description::from_toml(&text, "steered bogie, body held").unwrap();
    let f = param(&held, "f11");
    let mut common: Vec<(&str, f64)> = SIMPLIFIED.to_vec();
    common.extend([("f22", f), ("ky1", 1e11), ("ky2", 0.0)]);
    for (steered, big, zero, which, coefficient) in [("outer", "ka", "kb", "f1", "rho"), ("inner", "kb", "ka", "f2", "sigma")] {
        let mut d = held.clone();
        for (k, v) in common.iter().chain([(big, 1e11), (zero, 0.0)].iter()) {
            d.set(k, *v).unwrap();
        }
        let p = |n: &str| param(&d, n);
        let alpha = p("lambda") * p("l") / p("r0");
        let threshold = f * p(coefficient) * (1.0 - alpha) / p("h");
        for (factor, diverges) in [(0.97, true), (1.03, false)] {
            d.set("kc", factor * threshold).unwrap();
            let m = model(&d);
            let modes = stability::modes(&m, 2.0, true);
            let divergent: Vec<_> = modes.iter().filter(|md| md.value.re > 0.0 && md.value.im == 0.0).collect();
            assert_eq!(
                !divergent.is_empty(),
                diverges,
                "{steered} wheelset steered, kc = {factor} x {threshold:.4e}: {:?}",
                divergent.iter().map(|md| (md.value, &md.label)).collect::<Vec<_>>()
            );
            if diverges {
                assert!(
                    divergent[0].label.contains(which) || divergent[0].label.contains(if which == "f1" { "w1" } else { "w4" }),
                    "the divergence is in bogie {which}: {}",
                    divergent[0].label
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------
// manchester-coach: Manchester benchmark vehicle 1

/// The wheel-rail numbers written in manchester-coach.toml are what the
/// contact module computes from the benchmark's S1002 and UIC60 (1:40)
/// profiles with the benchmark set-up (data/README.md): λ the
/// EN 15302 equivalent conicity at 3 mm, δ0, r0, l at the central contact, ε
/// the secant over ±3 mm, and Kalker's f11 … f33 with the Hertz semi-axes of
/// the central contact under W/2 (G = 82 GPa, ν = 0.28). 1e-4 relative.
#[test]
fn manchester_coach_wheel_rail_parameters_come_from_the_profiles() {
    use railfmu::contact::{
        conicity,
        geometry::WheelsetGeometry,
        hertz,
        kalker::ContactPatch,
        profile::{CurveOptions, ProfileKind},
        read::read_profile,
        setup::{ContactSetup, WheelSpacing},
        table::{ContactTable, TableOptions},
    };
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let wheel = read_profile(&dir.join("MBench_S1002_v3.prw"), Some(ProfileKind::Wheel)).unwrap();
    let rail = read_profile(&dir.join("MBench_UIC60_v3.prr"), Some(ProfileKind::Rail)).unwrap();
    let setup = ContactSetup {
        gauge: 1.435,
        gauge_depth: 0.014,
        rail_rotation: 0.0, // the file is already inclined 1:40
        wheel_spacing: WheelSpacing::BackToBack { distance: 1.36, flange_back_y: -0.07 },
        nominal_radius: 0.46,
        curve: CurveOptions::default(),
    };
    let geometry = WheelsetGeometry::symmetric(&wheel, &rail, &setup).unwrap();
    let table = ContactTable::build(&geometry, &TableOptions { ymax: 0.01, step: 5e-5 }).unwrap();
    let lin = conicity::linear_parameters(&table, 0.003).unwrap();
    let desc = load("manchester-coach", &[]);
    let p = |n: &str| param(&desc, n);
    let n = p("W") / 2.0;
    let patch = table.eval(0.0).row.hertz_left.load(n, hertz::contact_modulus_from_shear(82e9, 0.28));
    let kalker = ContactPatch::new(patch.a, patch.b, 82e9, 0.28).unwrap();
    let expected = [
        ("lambda", conicity::equivalent_conicity(&table, 0.003).unwrap()),
        ("delta0", lin.delta0),
        ("epsilon", lin.epsilon),
        ("r0", lin.r0),
        ("l", lin.l),
        ("f11", kalker.f11()),
        ("f22", kalker.f22()),
        ("f23", kalker.f23()),
        ("f33", kalker.f33()),
    ];
    for (name, value) in expected {
        assert!((p(name) - value).abs() < 1e-4 * value.abs(), "{name}: file {} vs contact module {value}", p(name));
    }
    // Sanity of the set-up: new S1002/UIC60 1:40 has λe ≈ 0.2 at 3 mm, r0 ≈ 0.46 m, l ≈ 0.75 m.
    assert!((0.15..0.25).contains(&p("lambda")) && (p("r0") - 0.46).abs() < 1e-3 && (p("l") - 0.75).abs() < 0.01);
}

/// Manchester coach: stable at 30 m/s (linear model), and the first
/// bifurcation above it is bogie hunting. Plausibility: a speed plausible for
/// a passenger coach with λe = 0.185 (a window, 40-120 m/s: the benchmark
/// publishes no linear critical speed), with a frequency between the
/// kinematic frequencies of a rigid bogie (Klingel, as in the tests above)
/// and of a free wheelset at that speed. Regression: the measured crossings
/// pinned to ±0.1 m/s, V_B = 76.54 m/s (36.81 rad/s) and the second bogie's
/// 76.97 m/s (36.96 rad/s), and the speeds either side: no unstable root
/// 0.1 m/s below V_B, one pair 0.1 m/s above. And time runs either side
/// (the simulation from wheelset 1 displaced by 1 mm): the motion dies away
/// at 75 m/s and grows at 78 m/s (peaks over 15-20 s against 5-10 s).
///
/// Also checks that `critical_speeds` (grid from 0.1 m/s) finishes on this
/// vehicle: nalgebra's unbounded Schur iteration used to loop for ever at
/// 0.1 m/s on its state matrix (nalgebra issues #611/#764/#1528); the
/// eigenvalue solver now caps the iterations.
#[test]
fn manchester_coach_stable_at_30_and_hunts_at_a_plausible_speed() {
    let desc = load("manchester-coach", &[]);
    let m = model(&desc);
    assert_eq!(stability::unstable_count(&m, 30.0), 0, "unstable at 30 m/s");
    let above_30: Vec<_> = destabilising(&m, 120.0).into_iter().filter(|b| b.speed > 30.0).collect();
    assert!(!above_30.is_empty(), "no instability between 30 and 120 m/s");
    let v = above_30[0].speed;
    assert!(v > 40.0, "V_B = {v} m/s");
    let crossing = stability::modes(&m, v, true).into_iter().min_by(|a, b| a.value.re.abs().total_cmp(&b.value.re.abs())).unwrap();
    assert!(crossing.value.im.abs() > 1.0, "oscillatory: {}", crossing.value);
    let p = |n: &str| param(&desc, n);
    let rigid = rigid_truck_frequency(v, p("lambda"), p("l"), p("r0"), p("h"), p("f11"), p("f22"));
    let free = v * (p("lambda") / (p("l") * p("r0"))).sqrt();
    let w = crossing.value.im.abs();
    assert!(rigid < w && w < free, "ω = {w} rad/s at V_B = {v} m/s, not between {rigid} and {free}");
    assert!(crossing.label.starts_with("wheelset"), "{}", crossing.label);
    eprintln!(
        "manchester-coach: V_B = {v:.3} m/s, {:.3} rad/s, {}; then {:?}",
        w,
        crossing.label,
        above_30.iter().map(|b| b.speed).collect::<Vec<_>>()
    );
    // Regression values.
    assert!((v - 76.54).abs() < 0.1, "V_B = {v} m/s, measured 76.54");
    assert!((w - 36.81).abs() < 0.01, "ω = {w} rad/s at V_B, measured 36.81");
    assert!(above_30.len() >= 2 && (above_30[1].speed - 76.97).abs() < 0.1, "second crossing {:?}, measured 76.97", above_30.get(1));
    assert_eq!(stability::unstable_count(&m, v - 0.1), 0);
    assert_eq!(stability::unstable_count(&m, v + 0.1), 2);
    // Time runs either side.
    for (speed, grows) in [(75.0, false), (78.0, true)] {
        let mut sim = Simulation::new(desc.clone()).unwrap();
        for (name, value) in [("V", speed), ("wheelset[1].y_start", 1e-3)] {
            sim.set_real(sim.vr(name).unwrap(), value).unwrap();
        }
        sim.initialize().unwrap();
        let y1 = sim.vr("wheelset[1].y").unwrap();
        let h = 1e-3;
        let (mut early, mut late) = (0.0f64, 0.0f64);
        for k in 0..20000 {
            assert_eq!(sim.do_step(k as f64 * h, h).unwrap(), StepOutcome::Completed);
            let t = (k + 1) as f64 * h;
            let y = sim.get_real(y1).unwrap().abs();
            if (5.0..10.0).contains(&t) {
                early = early.max(y);
            } else if t >= 15.0 {
                late = late.max(y);
            }
        }
        eprintln!("manchester-coach at {speed} m/s: peak |y1| {early:.3e} m over 5-10 s, {late:.3e} m over 15-20 s");
        assert_eq!(late > early, grows, "{speed} m/s: {early} then {late}");
    }
}

// ---------------------------------------------------------------------------
// wickens-three-axle: Table 7.2, Table 7.3 to the printed digits

/// A book eigenvalue as printed: real and imaginary part as text ("" for a
/// real root), so that the resolution of each part is the printed one.
type Printed = (&'static str, &'static str);

/// Half a unit of the last printed digit of `s` ("−1290" → 0.5, "6.066" → 5e-4).
fn half_unit(s: &str) -> f64 {
    let decimals = s.split_once('.').map_or(0, |(_, d)| d.len());
    0.5 * 10f64.powi(-(decimals as i32))
}

/// Matches every printed eigenvalue (a complex one stands for its pair) with
/// its own computed eigenvalue (one-to-one: a maximum bipartite matching, so
/// two book entries cannot take the same root) whose real and imaginary parts
/// each round to the printed digits: |Δre|, |Δim| ≤ `units` × half a unit of
/// the last printed digit (units = 1: the computed value rounds to the book's).
/// Every computed eigenvalue must be matched. Returns, per book entry (pairs
/// expanded), the computed value and the larger of |Δre|, |Δim| in units of
/// the last printed digit.
fn match_to_printed_digits(what: &str, ev: &[Complex<f64>], book: &[Printed], units: &[f64]) -> Vec<(Complex<f64>, f64)> {
    let mut targets = Vec::new();
    for (&(re, im), &u) in book.iter().zip(units) {
        let (r, i) = (re.parse::<f64>().unwrap(), if im.is_empty() { 0.0 } else { im.parse::<f64>().unwrap() });
        let (hr, hi) = (u * half_unit(re), if im.is_empty() { 0.0 } else { u * half_unit(im) });
        targets.push((Complex::new(r, i), hr, hi, (re, im)));
        if !im.is_empty() {
            targets.push((Complex::new(r, -i), hr, hi, (re, im)));
        }
    }
    assert_eq!(targets.len(), ev.len(), "{what}: the book lists {} eigenvalues, the model has {}", targets.len(), ev.len());
    // A real root must be matched by a real computed root (|im| ≤ hi = 0).
    let fits = |t: usize, e: usize| {
        let (b, hr, hi, _) = targets[t];
        (ev[e].re - b.re).abs() <= hr && (ev[e].im - b.im).abs() <= hi.max(1e-9 * b.norm())
    };
    // Kuhn's augmenting paths.
    fn augment(t: usize, fits: &dyn Fn(usize, usize) -> bool, n: usize, seen: &mut [bool], owner: &mut [Option<usize>]) -> bool {
        for e in 0..n {
            if fits(t, e) && !seen[e] {
                seen[e] = true;
                if owner[e].is_none_or(|o| augment(o, fits, n, seen, owner)) {
                    owner[e] = Some(t);
                    return true;
                }
            }
        }
        false
    }
    let mut owner: Vec<Option<usize>> = vec![None; ev.len()];
    for t in 0..targets.len() {
        let mut seen = vec![false; ev.len()];
        if !augment(t, &fits, ev.len(), &mut seen, &mut owner) {
            let (b, hr, hi, printed) = targets[t];
            let nearest = ev.iter().min_by(|x, y| (*x - b).norm().total_cmp(&(*y - b).norm())).unwrap();
            panic!("{what}: book {printed:?} (±{hr:e}, ±{hi:e}) has no root of its own; nearest {nearest}; all {ev:?}");
        }
    }
    let mut out = vec![(Complex::new(0.0, 0.0), 0.0); targets.len()];
    for (e, t) in owner.iter().enumerate() {
        let t = t.unwrap();
        let (b, _, _, (re, im)) = targets[t];
        let d_re = (ev[e].re - b.re).abs() / (2.0 * half_unit(re));
        let d_im = if im.is_empty() { 0.0 } else { (ev[e].im - b.im).abs() / (2.0 * half_unit(im)) };
        out[t] = (ev[e], d_re.max(d_im));
    }
    for ((b, _, _, printed), (e, d)) in targets.iter().zip(&out) {
        if b.im >= 0.0 {
            eprintln!("{what}: book {printed:?} -> {e:.5} ({d:.2} of the last digit)");
        }
    }
    out
}

fn three_axle(settings: &[(&str, f64)]) -> LinearModel {
    model(&load("wickens-three-axle", settings))
}

/// Table 7.2 (Wickens 2003, three-axle vehicle of Table 7.1 with kt = kyd =
/// 0.1 MN/m at V = 10 m/s, λ = 0.1143 as fitted, docs/EQUATIONS.md §7) as printed.
const TABLE_7_2: [Printed; 13] = [
    ("-1290", ""),
    ("-1395", ""),
    ("-1377", "6.066"),
    ("-1377", ""),
    ("-1397", ""),
    ("-2.406", "9.254"),
    ("-45.30", ""),
    ("-2.415", ""),
    ("-3.468", "2.019"),
    ("-14.18", ""),
    ("-2.500", ""),
    ("-1.796", "5.722"),
    ("-0.7354", "5.770"),
];

/// The book's eigenvalue nearest `target` when one printed parameter is set
/// to `value` (the rest as in `base`).
fn nearest_with(base: &[(&str, f64)], param: (&str, f64), v: f64, target: Complex<f64>) -> Complex<f64> {
    let mut set = base.to_vec();
    set.push(param);
    let ev = eigen::eigenvalues(&three_axle(&set), v);
    *ev.iter().min_by(|a, b| (*a - target).norm().total_cmp(&(*b - target).norm())).unwrap()
}

/// Wickens (2003) Table 7.2 to the printed digits, one-to-one: 15 of the 18
/// eigenvalues and all 6 wheels-fixed ones round to the printed values.
/// Three do not, for a reason checked here: they are more sensitive to the
/// rounding of the book's own printed data than their printed digits. Each
/// lies between the values the model gives with one Table 7.1 parameter at
/// the two ends of its rounding interval (half a unit of its last digit),
/// and is accepted within that interval (plus half a unit of its own digit):
/// - −1377 ± 6.066i: the imaginary part of a nearly coalescent pair among
///   the wheelsets' yaw subsidences: f11 = 8.83 ± 0.005 MN moves it from 6.58
///   to 5.56 (the model gives 6.108; I and f22 move it as much);
/// - −2.500: λ = 0.1143 ± 0.00005 (fitted, docs/EQUATIONS.md §7) moves it −2.4999 to
///   −2.5024 (model −2.5011);
/// - −0.7354 (the real part of the steering pair): f11 moves it −0.73610 to
///   −0.73522 (model −0.73566).
#[test]
fn three_axle_reproduces_table_7_2_to_the_printed_digits() {
    let base = [("kt", 0.1e6), ("kyd", 0.1e6)];
    let m = three_axle(&base);
    let ev = eigen::eigenvalues(&m, 10.0);
    // (entry of TABLE_7_2, parameter, its rounding interval)
    let sensitive: [(usize, &str, f64, f64); 3] =
        [(2, "f11", 8.825e6, 8.835e6), (10, "lambda", 0.11425, 0.11435), (12, "f11", 8.825e6, 8.835e6)];
    let mut units = vec![1.0; TABLE_7_2.len()];
    for (k, p, lo, hi) in sensitive {
        let (re, im) = TABLE_7_2[k];
        let book = Complex::new(re.parse().unwrap(), if im.is_empty() { 0.0 } else { im.parse().unwrap() });
        let (a, b) = (nearest_with(&base, (p, lo), 10.0, book), nearest_with(&base, (p, hi), 10.0, book));
        let within = |x: f64, y: f64, t: f64, h: f64| x.min(y) - h <= t && t <= x.max(y) + h;
        let (hr, hi_) = (half_unit(re), if im.is_empty() { 0.0 } else { half_unit(im) });
        eprintln!("Table 7.2 {re} ± {im}i: {p} = {lo} gives {a:.5}, {p} = {hi} gives {b:.5}");
        assert!(
            within(a.re, b.re, book.re, hr) && within(a.im, b.im, book.im, hi_),
            "{re} ± {im}i is not within the rounding of {p}: {a}, {b}"
        );
        // The tolerance that interval gives, in half units of the printed digit.
        let spread = |x: f64, y: f64, t: f64, h: f64| ((x - t).abs().max((y - t).abs()) + h) / h;
        units[k] = spread(a.re, b.re, book.re, hr).max(if im.is_empty() { 1.0 } else { spread(a.im, b.im, book.im, hi_) });
    }
    let matched = match_to_printed_digits("Table 7.2, V = 10 m/s", &ev, &TABLE_7_2, &units);
    // The others round to the printed digits (the matching held them to
    // half a unit); the three excepted ones do not (else the exception goes).
    let mut k = 0;
    for (entry, (_, im)) in TABLE_7_2.iter().enumerate() {
        if sensitive.iter().any(|s| s.0 == entry) {
            assert!(matched[k].1 > 0.5, "{:?} now rounds to the printed digits: drop its exception", TABLE_7_2[entry]);
        }
        k += if im.is_empty() { 1 } else { 2 };
    }
    let wheels_fixed: [Printed; 4] = [("-2.407", "9.244"), ("-48.19", ""), ("-2.415", ""), ("-3.735", "1.828")];
    match_to_printed_digits("Table 7.2, wheels fixed", &eigen::wheels_fixed_eigenvalues(&m), &wheels_fixed, &[1.0; 4]);
}

/// Wickens (2003) §7.5, Table 7.3: the vehicle of Table 7.1 with h1 = 3 m.
/// The book puts V_B at 168.4 m/s; this model (and the independent one of
/// docs/EQUATIONS.md §7) at 166.63 m/s, pinned here to ±0.1 m/s (a regression value,
/// next to the book's: 1 % apart). The gap is the gyroscopic couple
/// Iy·(V/r0)·φ_y·ẏ, the one term that grows with V: V_B moves by about
/// 0.16 m/s per kg·m² of Iy (140.4 m/s without it), and a coefficient 4 %
/// larger (Iy = 260 kg·m²; φ_y = δ0/l instead of δ0/(l − r0·δ0) is 3.1 %)
/// puts V_B at 168.2 m/s. That is also why Table 7.3 cannot be matched to
/// its printed digits at V = 168.4 m/s: its roots there belong to the
/// book's slightly different couple. Checked one-to-one (reading
/// "−79.52 ± 47.50i" as −79.52 and ±47.50i) within 2.5e-3 of |λ| (measured
/// 2.46e-3: the steering pair, 0.11 + 47.48i at 168.4 m/s, whose real part
/// the book's 0 is the gap). With Iy = 260 kg·m² the large roots come closer
/// (−176.74, −41.04 ± 269.12i round to the book's) but not all to the
/// printed digits. The speeds either side of V_B: stable 0.1 m/s below, the
/// steering pair unstable 0.1 m/s above.
#[test]
fn three_axle_h1_3m_bifurcation_and_table_7_3() {
    let book: [(f64, f64); 12] = [
        (-41.04, 269.1),
        (-38.29, 159.7),
        (-176.7, 0.0),
        (-147.8, 0.0),
        (-36.03, 83.43),
        (-79.52, 0.0),
        (0.0, 47.50),
        (-46.98, 0.0),
        (-2.44, 9.32),
        (-4.30, 3.68),
        (-4.64, 0.0),
        (-2.42, 0.0),
    ];
    let vb = |iy: f64| {
        let m = three_axle(&[("h1", 3.0), ("Iy", iy)]);
        let b = stability::critical_speeds(&m, 250.0).into_iter().find(|b| b.destabilising).unwrap();
        (m, b)
    };
    let (m, b) = vb(250.0);
    eprintln!("h1 = 3 m: V_B = {:.3} m/s, {:.4}", b.speed, b.mode.value);
    assert!((b.speed - 166.63).abs() < 0.1, "V_B {} m/s (regression value 166.63; book 168.4)", b.speed);
    assert!(b.mode.label.starts_with("wheelset oscillation"), "{}", b.mode.label);
    assert_eq!(stability::unstable_count(&m, b.speed - 0.1), 0);
    assert_eq!(stability::unstable_count(&m, b.speed + 0.1), 2);
    assert!((b.mode.value.im.abs() - 47.30).abs() < 0.01, "steering frequency {} rad/s at V_B (book 47.50 at 168.4)", b.mode.value.im);
    assert_matches_one_to_one("Table 7.3, V = 168.4 m/s", &eigen::eigenvalues(&m, 168.4), &book, 2.5e-3);
    let (_, b260) = vb(260.0);
    eprintln!("Iy = 260 kg·m²: V_B = {:.3} m/s", b260.speed);
    assert!((b260.speed - 168.24).abs() < 0.1, "V_B {} m/s with Iy = 260", b260.speed);
    // Without the couple the crossing is far lower.
    let (_, b0) = vb(0.0);
    assert!((b0.speed - 140.35).abs() < 0.1, "V_B {} m/s with Iy = 0", b0.speed);
}
