//! Kalker's linear creep law (Kalker 1967; Wickens §2.4.4.3, docs/EQUATIONS.md §2).

use super::{CreepForces, CreepInput};
use crate::contact::kalker::ContactPatch;

/// `Fx = −f11·ξx`, `Fy = −f22·ξy − f23·ω`, `Mz = f23·ξy − f33·ω`.
/// Not bounded by friction: valid for small creepages only.
pub fn linear(patch: &ContactPatch, input: &CreepInput) -> CreepForces {
    let (fx, fy, mz) = linear_forces(patch, input);
    CreepForces::new(fx, fy, mz, input.mu * input.normal_force)
}

/// The linear law's (Fx, Fy, Mz) without the utilisation (whose resultant
/// a saturating law computes anyway).
#[inline]
pub(crate) fn linear_forces(patch: &ContactPatch, input: &CreepInput) -> (f64, f64, f64) {
    let gab = patch.shear_modulus * patch.a * patch.b;
    let root = (patch.a * patch.b).sqrt();
    let c = &patch.coefficients;
    // f11 = G·ab·C11, f22 = G·ab·C22, f23 = G·(ab)^1.5·C23, f33 = G·(ab)²·C33.
    let (f11, f22, f23, f33) = (gab * c.c11, gab * c.c22, gab * root * c.c23, gab * (patch.a * patch.b) * c.c33);
    let fx = -f11 * input.xi_x;
    let fy = -f22 * input.xi_y - f23 * input.spin;
    let mz = f23 * input.xi_y - f33 * input.spin;
    (fx, fy, mz)
}
