//! Johnson–Vermeulen saturation applied to Kalker's linear forces, as used by
//! Shen, Hedrick & Elkins (1983, "A comparison of alternative creep force
//! models for rail vehicle dynamic analysis", VSD 12 Suppl.) — docs/EQUATIONS.md §6.

use super::linear::linear_forces;
use super::{CreepForces, CreepInput};
use crate::contact::kalker::ContactPatch;

/// With the linear resultant `F_lin` and `u = F_lin/(μN)`, the saturated
/// resultant is `μN(u − u²/3 + u³/27)` for `u < 3` and `μN` beyond; Fx, Fy
/// and Mz are the linear ones scaled by the same factor.
pub fn shen_hedrick_elkins(patch: &ContactPatch, input: &CreepInput) -> CreepForces {
    let (fx, fy, mz) = linear_forces(patch, input);
    let mu_n = input.mu * input.normal_force;
    let f_lin = super::norm(fx, fy);
    if !(f_lin > 0.0) || !(mu_n > 0.0) {
        return CreepForces::new(0.0, 0.0, if mu_n > 0.0 { mz } else { 0.0 }, mu_n);
    }
    let u = f_lin / mu_n;
    let f = if u < 3.0 { mu_n * (u - u * u / 3.0 + u * u * u / 27.0) } else { mu_n };
    let s = f / f_lin;
    // The scaled forces' resultant is f: no second square root for the utilisation.
    CreepForces { fx: fx * s, fy: fy * s, mz: mz * s, utilisation: f / mu_n }
}
