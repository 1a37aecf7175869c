//! Creep force laws: small-creepage limit, saturation, signs, FASTSIM.
//!
//! FASTSIM: Kalker's 1982 paper (VSD 11) shows its comparison with the exact
//! theory as graphs, and no table of numbers was available to us, so FASTSIM
//! is checked against (i) Kalker's linear theory at small creepage, (ii) full
//! slip at large creepage and (iii) the closed-form solution of the
//! simplified theory itself for pure longitudinal creepage, derived in
//! `simplified_theory_longitudinal` below. The comparison with published
//! numbers (the CONTACT program's FASTSIM and exact solutions) and the grid
//! convergence are in `contact_fastsim_reference.rs`.

use railfmu::contact::creep::{CreepForces, CreepInput, CreepLaw, FastsimGrid, PolachParams, fastsim};
use railfmu::contact::kalker::ContactPatch;

const N: f64 = 50e3;
const MU: f64 = 0.3;

fn patch(a: f64, b: f64) -> ContactPatch {
    // Steel, G = 82 GPa, ν = 0.28 (benchmark set-up, data/README.md).
    ContactPatch::new(a, b, 82e9, 0.28).unwrap()
}

fn input(xi_x: f64, xi_y: f64, spin: f64) -> CreepInput {
    CreepInput { xi_x, xi_y, spin, normal_force: N, mu: MU, speed: 30.0 }
}

fn laws() -> [CreepLaw; 3] {
    [CreepLaw::ShenHedrickElkins, CreepLaw::Polach(PolachParams::default()), CreepLaw::Fastsim(FastsimGrid { nx: 100, ny: 100 })]
}

#[test]
fn names_parse_and_unknown_names_list_the_allowed_ones() {
    for (name, ok) in
        [("linear", true), ("shen-hedrick-elkins", true), ("polach", true), ("fastsim", true), ("FASTSIM", true), ("magic", false)]
    {
        let r = name.parse::<CreepLaw>();
        assert_eq!(r.is_ok(), ok, "{name}");
        if let Ok(l) = r {
            assert_eq!(l.to_string(), name.to_ascii_lowercase());
        }
    }
    let e = "magic".parse::<CreepLaw>().unwrap_err().to_string();
    for n in ["linear", "shen-hedrick-elkins", "polach", "fastsim"] {
        assert!(e.contains(n), "{e}");
    }
}

#[test]
fn linear_law_is_kalkers_with_theory_signs() {
    // docs/EQUATIONS.md §2: Fx = −f11ξx, Fy = −f22ξy − f23ω, Mz = f23ξy − f33ω.
    let p = patch(6e-3, 4e-3);
    let f = CreepLaw::Linear.forces(&p, &input(1e-3, -2e-3, 0.3));
    assert!((f.fx + p.f11() * 1e-3).abs() < 1e-9 * p.f11());
    assert!((f.fy - (p.f22() * 2e-3 - p.f23() * 0.3)).abs() < 1e-9 * p.f22());
    assert!((f.mz - (-p.f23() * 2e-3 - p.f33() * 0.3)).abs() < 1e-9 * p.f23().abs());
    assert!((f.utilisation - f.fx.hypot(f.fy) / (MU * N)).abs() < 1e-12);
}

#[test]
fn every_law_equals_kalker_at_small_creepage() {
    // Kalker's linear theory is the small-creepage limit of every law
    // (Wickens §2.4.4.3–6). Pure longitudinal, pure lateral and pure spin.
    for (a, b) in [(6e-3, 4e-3), (4e-3, 6e-3), (5e-3, 5e-3)] {
        let p = patch(a, b);
        for (inp, what) in [(input(1e-7, 0.0, 0.0), "ξx"), (input(0.0, 1e-7, 0.0), "ξy"), (input(0.0, 0.0, 1e-5), "ω")] {
            let lin = CreepLaw::Linear.forces(&p, &inp);
            for law in laws() {
                let f = law.forces(&p, &inp);
                let (num, den) = if what == "ξx" { (f.fx, lin.fx) } else { (f.fy, lin.fy) };
                // FASTSIM's grid error at 100×100 is below 0.1 %.
                assert!((num / den - 1.0).abs() < 1e-3, "{law} {what} a/b = {}: {num} vs {den}", a / b);
            }
        }
    }
}

#[test]
fn every_saturating_law_reaches_mu_n_at_large_creepage() {
    // Full slip: the resultant tends to μN, opposite to the creepage.
    let p = patch(6e-3, 4e-3);
    for law in laws() {
        for (xi_x, xi_y) in [(0.2, 0.0), (0.0, -0.2), (0.12, 0.16)] {
            let f = law.forces(&p, &input(xi_x, xi_y, 0.0));
            assert!(f.utilisation <= 1.0 + 1e-12, "{law}: {}", f.utilisation);
            assert!(f.utilisation > 0.99, "{law} at ({xi_x}, {xi_y}): {}", f.utilisation);
            // Direction opposite to the creepage.
            let cos = -(f.fx * xi_x + f.fy * xi_y) / (f.fx.hypot(f.fy) * xi_x.hypot(xi_y));
            assert!(cos > 0.98, "{law}: direction cosine {cos}");
        }
        // The SHE curve reaches μN exactly at three times the linear force.
        if law == CreepLaw::ShenHedrickElkins {
            let u3 = 3.0 * MU * N / p.f11();
            assert!((law.forces(&p, &input(u3, 0.0, 0.0)).utilisation - 1.0).abs() < 1e-12);
        }
    }
}

/// The simplified theory's exact force for pure longitudinal creepage ξ on
/// an ellipse with parabolic pressure (Kalker's FASTSIM model):
/// on the strip at y, of half-length a(y), the traction grows linearly from
/// the leading edge until it meets μp_n, giving the strip force
/// F(y) = μ·k·(4/3)·a(y)³·[1 − (1 − σ)³], σ = min(1, ξ/(2 a(y) L1 μ k)),
/// with k = p0/a², p0 = 2N/(πab), L1 = 8a/(3C11G). Integrated over y by the
/// midpoint rule (20 000 strips).
fn simplified_theory_longitudinal(p: &ContactPatch, xi: f64) -> f64 {
    let (a, b) = (p.a, p.b);
    let l1 = 8.0 * a / (3.0 * p.coefficients.c11 * p.shear_modulus);
    let k = 2.0 * N / (std::f64::consts::PI * a * b) / (a * a);
    let m = 20_000;
    let dy = 2.0 * b / m as f64;
    (0..m)
        .map(|j| {
            let y = -b + (j as f64 + 0.5) * dy;
            let ay = a * (1.0 - (y / b).powi(2)).sqrt();
            let s = (xi.abs() / (2.0 * ay * l1 * MU * k)).min(1.0);
            // 1 − (1 − s)³ written without cancellation for small s.
            MU * k * 4.0 / 3.0 * ay.powi(3) * s * (3.0 - 3.0 * s + s * s) * dy
        })
        .sum::<f64>()
        * -xi.signum()
}

#[test]
fn fastsim_converges_to_the_simplified_theory_solution() {
    let p = patch(6e-3, 4e-3);
    let fine = FastsimGrid { nx: 200, ny: 200 };
    let coarse = FastsimGrid { nx: 20, ny: 20 };
    // Sanity of the reference: its small-creepage slope is −f11 and full slip μN.
    let r = simplified_theory_longitudinal(&p, 1e-12) / (-p.f11() * 1e-12);
    assert!((r - 1.0).abs() < 1e-6, "{r}");
    assert!((simplified_theory_longitudinal(&p, 1.0) / (-MU * N) - 1.0).abs() < 1e-6);
    let xi_sat = MU * N / p.f11();
    for frac in [0.3, 1.0, 2.0, 4.0] {
        let xi = frac * xi_sat;
        let exact = simplified_theory_longitudinal(&p, xi);
        let f_fine: CreepForces = fastsim(&p, &input(xi, 0.0, 0.0), &fine);
        let f_coarse = fastsim(&p, &input(xi, 0.0, 0.0), &coarse);
        let e_fine = (f_fine.fx / exact - 1.0).abs();
        let e_coarse = (f_coarse.fx / exact - 1.0).abs();
        assert!(e_fine < 2e-3, "ξ = {xi}: FASTSIM {} vs exact {exact} ({e_fine})", f_fine.fx);
        assert!(e_fine <= e_coarse + 1e-6, "refining the grid must not move away ({e_fine} vs {e_coarse})");
        assert!(f_fine.fy.abs() < 1e-9 * N);
    }
}

#[test]
fn spin_gives_lateral_force_that_falls_back_at_large_spin() {
    // Wickens §1.3 and Fig 1.5(b): the lateral force is proportional to small
    // spin, with Kalker's −f23·ω, and falls back towards zero at large spin.
    let p = patch(6e-3, 6e-3);
    for law in [CreepLaw::Polach(PolachParams::default()), CreepLaw::Fastsim(FastsimGrid { nx: 100, ny: 100 })] {
        let small = law.forces(&p, &input(0.0, 0.0, 1e-4));
        assert!((small.fy / (-p.f23() * 1e-4) - 1.0).abs() < 2e-3, "{law}: {}", small.fy);
        let spins = [0.5, 2.0, 5.0, 20.0, 100.0, 1000.0];
        let fy: Vec<f64> = spins.iter().map(|&s| -law.forces(&p, &input(0.0, 0.0, s)).fy).collect();
        let peak = fy.iter().copied().fold(0.0, f64::max);
        assert!(peak < MU * N, "{law}: {fy:?}");
        assert!(fy[5] < 0.5 * peak, "{law}: falls back at large spin: {fy:?}");
        assert!(fy.iter().all(|&f| f > 0.0), "{law}: sign of −f23ω: {fy:?}");
    }
}

#[test]
fn polach_2005_reduction_factors_lower_the_curve_and_falling_friction_needs_speed() {
    // Polach 2005: kA < 1 lowers the initial slope; μ = μ0[(1 − A)e^{−Bw} + A]
    // falls with slip velocity w = V·s.
    let p = patch(6e-3, 4e-3);
    let base = CreepLaw::Polach(PolachParams::default());
    let reduced = CreepLaw::Polach(PolachParams { k_a: 0.5, k_s: 0.3, ..PolachParams::default() });
    let xi = 0.2 * MU * N / p.f11();
    assert!(reduced.forces(&p, &input(xi, 0.0, 0.0)).fx.abs() < base.forces(&p, &input(xi, 0.0, 0.0)).fx.abs());
    let falling = CreepLaw::Polach(PolachParams { friction_ratio: 0.4, friction_decay: 0.6, ..PolachParams::default() });
    let at = |v: f64| falling.forces(&p, &CreepInput { speed: v, ..input(0.1, 0.0, 0.0) }).fx.abs();
    assert!(at(40.0) < at(5.0), "more slip velocity, less friction");
    let still = at(0.0);
    assert!((still / base.forces(&p, &input(0.1, 0.0, 0.0)).fx.abs() - 1.0).abs() < 1e-12, "zero speed: μ0");
}
