//! FASTSIM against published results of Kalker's simplified theory, and its
//! grid convergence.
//!
//! Reference: the CONTACT program of Vollebregt & Kalker (Vtech CMCC,
//! Apache-2.0), example `examples/fastsim.inp` with its published reference
//! output `examples/fastsim.ref_out` (CONTACT version of 10 May 2023, user
//! guide §5.12). Hertzian patch a = 8 mm, b = 4 mm, N = 82 kN, G = 82 GPa,
//! ν = 0.28, μ = 0.3, steady rolling with ξ = 0, η = −6.25·10⁻⁴ and spin
//! φ = 6.25·10⁻⁴ rad/mm = 0.625 rad/m. CONTACT prints the flexibilities its
//! FASTSIM used (after its blending of L1, L2, L3 towards one flexibility):
//! L1 = 0.4914·10⁻⁴, L2 = 0.5122·10⁻⁴, L3 = 0.4095·10⁻⁴ mm³/N. Results:
//!
//! | case | method | elements across the patch | Fy/(μN) | Mz, N·mm |
//! |---|---|---|---|---|
//! | 1 | exact theory (half-space, CONTACT) | 40 | −0.6074 | −4.821·10⁴ |
//! | 2 | FASTSIM, parabolic traction bound | 40 | −0.6098 | −3.904·10⁴ |
//! | 5 | FASTSIM, parabolic traction bound | 200 | −0.6338 | −3.801·10⁴ |
//!
//! The project's FASTSIM uses the same traction bound; it is given the same
//! flexibilities (through the coefficients C_ij that reproduce them with
//! Kalker's formulas L1 = 8a/(3C11·G), L2 = 8a/(3C22·G),
//! L3 = πa·sqrt(a/b)/(4C23·G)), so both programs solve the same discrete
//! problem family on different grids (CONTACT: a rectangular grid, elements
//! whose centres lie in the ellipse; here: strips fitted to the ellipse).

use railfmu::contact::creep::{CreepForces, CreepInput, FastsimGrid, fastsim};
use railfmu::contact::kalker::{ContactPatch, CreepCoefficients};

const N: f64 = 82e3;
const MU: f64 = 0.3;

/// The CONTACT example's patch, with C_ij chosen so that Kalker's
/// flexibility formulas give exactly CONTACT's printed L1, L2, L3.
fn contact_example_patch() -> ContactPatch {
    let (a, b, g) = (8e-3, 4e-3, 82e9);
    // mm³/N → m³/N.
    let (l1, l2, l3) = (0.4914e-4 * 1e-9, 0.5122e-4 * 1e-9, 0.4095e-4 * 1e-9);
    let c11 = 8.0 * a / (3.0 * g * l1);
    let c22 = 8.0 * a / (3.0 * g * l2);
    let c23 = std::f64::consts::PI * a * (a / b).sqrt() / (4.0 * g * l3);
    // C33 is not used by FASTSIM.
    ContactPatch { a, b, shear_modulus: g, poisson: 0.28, coefficients: CreepCoefficients { c11, c22, c23, c33: 1.0 } }
}

fn contact_example_input() -> CreepInput {
    CreepInput { xi_x: 0.0, xi_y: -6.25e-4, spin: 0.625, normal_force: N, mu: MU, speed: 30.0 }
}

fn run(n: usize) -> CreepForces {
    fastsim(&contact_example_patch(), &contact_example_input(), &FastsimGrid { nx: n, ny: n })
}

#[test]
fn fastsim_matches_contacts_fastsim_on_the_same_grid_size() {
    // 200 elements across the patch, as CONTACT's case 5. The two
    // discretisations differ, so equal element counts agree to about 1 %.
    let f = run(200);
    assert!(f.fx.abs() < 1e-9 * N, "no longitudinal force: {}", f.fx);
    let fy = f.fy / (MU * N);
    assert!((fy / -0.6338 - 1.0).abs() < 0.015, "Fy/(μN) = {fy}, CONTACT −0.6338");
    // Mz in N·m; CONTACT prints N·mm. Same sign convention as CONTACT here.
    assert!((f.mz / -38.01 - 1.0).abs() < 0.015, "Mz = {} N·m, CONTACT −38.01", f.mz);
}

#[test]
fn fastsim_and_contacts_fastsim_converge_to_the_same_limit() {
    // Both programs' FASTSIM converge to first order in the element length
    // (the march integrates the slip with one-sided steps and the patch edge
    // is resolved to one element). Richardson extrapolation of CONTACT's
    // cases 2 and 5 (40 and 200 elements, ratio 5):
    // F∞ = (5·F200 − F40)/4 gives Fy/(μN) = −0.6398, Mz = −37.75 N·m.
    let contact_fy = (5.0 * -0.6338 - -0.6098) / 4.0;
    let contact_mz = (5.0 * -38.01 - -39.04) / 4.0;
    // Ours, 400 and 800 elements (ratio 2): F∞ = 2·F800 − F400. First order
    // is checked on our own sequence: the change halves from 200→400 to
    // 400→800.
    let (f2, f4, f8) = (run(200), run(400), run(800));
    let d1 = f4.fy - f2.fy;
    let d2 = f8.fy - f4.fy;
    assert!((d2 / d1 - 0.5).abs() < 0.15, "first-order convergence: {d1} then {d2}");
    let fy = (2.0 * f8.fy - f4.fy) / (MU * N);
    let mz = 2.0 * f8.mz - f4.mz;
    println!("extrapolated: ours Fy/(μN) {fy:.5}, Mz {mz:.3} N·m; CONTACT {contact_fy:.5}, {contact_mz:.3} N·m");
    assert!((fy / contact_fy - 1.0).abs() < 3e-3, "extrapolated Fy/(μN): ours {fy}, CONTACT {contact_fy}");
    assert!((mz / contact_mz - 1.0).abs() < 3e-3, "extrapolated Mz: ours {mz}, CONTACT {contact_mz}");
}

#[test]
fn fastsim_deviates_from_the_exact_theory_as_published() {
    // CONTACT's exact (half-space) solution of the same problem, case 1:
    // Fy/(μN) = −0.6074, Mz = −48.21 N·m. The simplified theory is known to
    // overestimate this lateral force slightly and to underestimate the spin
    // moment strongly (its flexibilities are fitted to Fx, Fy only; see
    // src/contact/creep/fastsim.rs). Converged FASTSIM (both programs):
    // Fy +5 %, Mz −22 %.
    let f = run(400);
    let fy = f.fy / (MU * N);
    let e_fy = fy / -0.6074 - 1.0;
    let e_mz = f.mz / -48.21 - 1.0;
    println!("FASTSIM (400) vs exact: Fy {e_fy:+.4}, Mz {e_mz:+.4}");
    assert!(e_fy > 0.03 && e_fy < 0.07, "FASTSIM Fy vs exact: {e_fy}");
    assert!(e_mz < -0.18 && e_mz > -0.26, "FASTSIM Mz vs exact: {e_mz}");
}

#[test]
fn doubling_the_default_grid_changes_the_forces_by_less_than_half_a_per_cent() {
    // From the default grid (30 × 30) to 60 × 60 and on to 120 × 120, for
    // pure longitudinal creepage near saturation, lateral creepage with spin
    // (the CONTACT example) and combined creepage on a patch long in the
    // rolling direction and one wide across it. Each doubling at least
    // roughly halves the change (first-order convergence).
    let cases = [
        (
            ContactPatch::new(6e-3, 4e-3, 82e9, 0.28).unwrap(),
            CreepInput { xi_x: 1.5e-3, normal_force: 50e3, mu: 0.3, ..Default::default() },
        ),
        (contact_example_patch(), contact_example_input()),
        (
            ContactPatch::new(4e-3, 7e-3, 82e9, 0.28).unwrap(),
            CreepInput { xi_x: 8e-4, xi_y: 6e-4, spin: 0.3, normal_force: 60e3, mu: 0.3, ..Default::default() },
        ),
    ];
    let d = FastsimGrid::default();
    assert_eq!((d.nx, d.ny), (30, 30));
    for (k, (p, inp)) in cases.iter().enumerate() {
        let f = |n: usize| fastsim(p, inp, &FastsimGrid { nx: d.nx * n, ny: d.ny * n });
        let (f1, f2, f4) = (f(1), f(2), f(4));
        let change = |a: &CreepForces, b: &CreepForces| (a.fx - b.fx).hypot(a.fy - b.fy) / b.fx.hypot(b.fy);
        let c1 = change(&f1, &f2);
        let c2 = change(&f2, &f4);
        println!("case {k}: |ΔF|/|F| 30→60 {c1:.2e}, 60→120 {c2:.2e}");
        assert!(c1 < 5e-3, "case {k}: 30 → 60 changes |F| by {c1}");
        assert!(c2 < 0.7 * c1 + 1e-6, "case {k}: 60 → 120 changes by {c2} after {c1}");
    }
}
