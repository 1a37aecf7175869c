//! Suspension elements beyond the plain spring and damper: a damper in
//! series with a spring (relaxation, internal coordinate) and independently
//! rotating wheels (Wickens §3.8).

use railfmu::dynamics::{LinearModel, eigen};
use railfmu::vehicle::{self, Assembly, Description};

const WHEELSET: &str = include_str!("../src/vehicle/builtin/wickens-wheelset.toml");

/// The built-in wheelset plus a separate mass hung on the ground by a damper
/// in series with a spring.
fn with_maxwell_body(mass: f64, ks: f64, c: f64) -> Description {
    let text = format!(
        "{WHEELSET}\n[[body]]\nname = \"b\"\nmass = {mass}\nfreedoms = [\"y\"]\n\n\
         [[element]]\nname = \"maxwell\"\nkind = \"lateral\"\na = \"b\"\ndamping = {c}\nseries_stiffness = {ks}\n"
    );
    Description::from_toml(&text, "test").unwrap()
}

/// A mass m on a damper c in series with a spring ks: m·ẍ = −ks(x − u),
/// c·u̇ = ks(x − u), so s·(m c s² + m ks s + ks c) = 0 (closed form).
#[test]
fn series_spring_damper_gives_the_maxwell_roots() {
    let (m, ks, c) = (2000.0, 4.0e5, 2.0e4);
    let d = with_maxwell_body(m, ks, c);
    let model = LinearModel::new(&Assembly::new(&d).unwrap());
    assert_eq!(model.n_states(), 2 * model.n + 1, "one internal coordinate");
    let ev = eigen::eigenvalues(&model, 20.0);
    let (a, b, cc) = (m * c, m * ks, ks * c);
    let disc = b * b - 4.0 * a * cc;
    let roots: Vec<nalgebra::Complex<f64>> = if disc < 0.0 {
        let (re, im) = (-b / (2.0 * a), (-disc).sqrt() / (2.0 * a));
        vec![nalgebra::Complex::new(re, im), nalgebra::Complex::new(re, -im)]
    } else {
        vec![((-b + disc.sqrt()) / (2.0 * a)).into(), ((-b - disc.sqrt()) / (2.0 * a)).into()]
    };
    for r in roots {
        let best = ev.iter().map(|e| (e - r).norm()).fold(f64::INFINITY, f64::min);
        assert!(best < 1e-6 * r.norm(), "root {r} missing from {ev:?}");
    }
    assert!(ev.iter().any(|e| e.norm() < 1e-6), "the free translation gives a zero root");
    // The wheels-fixed system keeps the internal coordinate.
    let wf = eigen::wheels_fixed_eigenvalues(&model);
    assert_eq!(wf.len(), 3);
}

#[test]
fn series_stiffness_needs_a_damper() {
    let text = format!("{WHEELSET}\n[[element]]\nname = \"bad\"\nkind = \"yaw\"\na = \"w1\"\nseries_stiffness = 1e5\n");
    let e = Description::from_toml(&text, "test").unwrap_err().to_string();
    assert!(e.contains("element[2] 'bad'.series_stiffness") && e.contains("damping > 0"), "{e}");
}

/// A free wheelset with independently rotating wheels has no longitudinal
/// creep coupling, hence no kinematic oscillation: every root is real
/// (Wickens §3.8), while the same wheelset with a solid axle oscillates.
#[test]
fn independently_rotating_wheels_do_not_hunt() {
    let roots = |irw: bool| {
        let mut d = vehicle::load("wickens-wheelset").unwrap();
        for p in ["ky", "kpsi", "delta0", "epsilon", "f23", "Iy"] {
            d.set(p, 0.0).unwrap();
        }
        d.wheelset[0].independent_wheels = irw;
        eigen::eigenvalues(&LinearModel::new(&Assembly::new(&d).unwrap()), 20.0)
    };
    assert!(roots(false).iter().any(|e| e.im.abs() > 1.0));
    assert!(roots(true).iter().all(|e| e.im.abs() < 1e-9), "{:?}", roots(true));
}
