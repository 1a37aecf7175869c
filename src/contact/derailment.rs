//! Flange contact and derailment quotients (Wickens §1.6, docs/EQUATIONS.md §6).
//!
//! * Nadal's limit of the ratio of lateral to vertical wheel force for flange
//!   climbing, from the *actual* contact angle of the contact search and μ:
//!   `Y/Q = (tan δ − μ)/(1 + μ tan δ)` (Nadal 1908).
//! * Prud'homme's limit of the axle's lateral force for track shifting:
//!   `H = 10 kN + W/3`, W the axle load (Prud'homme 1967; in SI
//!   `10 000 + W/3` N).
//! * A flange spring for *coned* profiles, which have no flange of their
//!   own: a dead-band stiffness beyond the flangeway clearance. Real profiles
//!   get their flange contact from the contact search (the table's jump
//!   to δ ≈ 70°), not from this spring.

/// Nadal's limit Y/Q for contact angle `delta` (rad) and friction `mu`.
/// Negative when tan δ < μ (no climbing possible for any positive Y).
///
/// ```
/// let q = railfmu::contact::derailment::nadal_limit(70f64.to_radians(), 0.3);
/// assert!((q - 1.342).abs() < 1e-3); // (2.747 − 0.3)/(1 + 0.3·2.747)
/// ```
pub fn nadal_limit(delta: f64, mu: f64) -> f64 {
    let t = delta.tan();
    (t - mu) / (1.0 + mu * t)
}

/// Prud'homme's track-shift limit (N) of the lateral axle force for the
/// axle load `axle_load` (N): `10 000 + W/3`.
pub fn prudhomme_limit(axle_load: f64) -> f64 {
    10_000.0 + axle_load / 3.0
}

/// A wheel's derailment check against Nadal.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NadalCheck {
    /// The quotient Y/Q of lateral to vertical wheel force.
    pub y_over_q: f64,
    /// Nadal's limit for the wheel's contact angle and μ.
    pub limit: f64,
    /// `y_over_q / limit` (≥ 1 means flange climbing is possible); infinite
    /// when the limit is not positive and Y/Q is positive.
    pub ratio: f64,
}

/// Checks one wheel: lateral force `y` (N, positive towards the field side of
/// that wheel, i.e. pressing the flange against the rail), vertical force
/// `q` (N), contact angle `delta` (rad) and friction `mu`.
pub fn nadal_check(y: f64, q: f64, delta: f64, mu: f64) -> NadalCheck {
    let y_over_q = if q > 0.0 { y / q } else { 0.0 };
    let limit = nadal_limit(delta, mu);
    let ratio = if limit > 0.0 {
        y_over_q / limit
    } else if y_over_q > 0.0 {
        f64::INFINITY
    } else {
        0.0
    };
    NadalCheck { y_over_q, limit, ratio }
}

/// A dead-band flange spring for coned wheels: no force within the
/// clearance, `−k·(|y| − c)·sign(y)` beyond it (restoring, N).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FlangeSpring {
    /// Flangeway clearance c, m.
    pub clearance: f64,
    /// Lateral stiffness k beyond the clearance, N/m.
    pub stiffness: f64,
}

impl FlangeSpring {
    /// The lateral force on the wheelset at lateral displacement `y` (m).
    pub fn force(&self, y: f64) -> f64 {
        let over = y.abs() - self.clearance;
        if over > 0.0 { -self.stiffness * over * y.signum() } else { 0.0 }
    }
}
