//! Kalker's linear creep law (Kalker 1967; Wickens §2.4.4.3, docs/EQUATIONS.md §2).

use super::{CreepForces, CreepInput};
use crate::contact::kalker::ContactPatch;

/// `Fx = −f11·ξx`, `Fy = −f22·ξy − f23·ω`, `Mz = f23·ξy − f33·ω`.
/// Not bounded by friction: valid for small creepages only.
pub fn linear(patch: &ContactPatch, input: &CreepInput) -> CreepForces {
    let (f11, f22, f23, f33) = (patch.f11(), patch.f22(), patch.f23(), patch.f33());
    let fx = -f11 * input.xi_x;
    let fy = -f22 * input.xi_y - f23 * input.spin;
    let mz = f23 * input.xi_y - f33 * input.spin;
    CreepForces::new(fx, fy, mz, input.mu * input.normal_force)
}
