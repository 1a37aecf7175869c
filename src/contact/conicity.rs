//! Parameters derived from the contact functions: equivalent conicity
//! (EN 15302 harmonic linearisation and Klingel-period integration), the
//! linear-model parameters r0, δ0, ε, σ of Wickens §2.3 eqs 16–17, and the
//! flangeway clearance.

use super::error::ConicityError;
use super::table::{ContactTable, Side};

/// Equivalent conicity at one amplitude.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ConicityPoint {
    /// Amplitude of the lateral oscillation, m.
    pub amplitude: f64,
    /// Equivalent conicity (dimensionless).
    pub value: f64,
}

/// Number of phase samples of the harmonic linearisation.
const PHASES: usize = 4096;

/// Equivalent conicity by harmonic linearisation of Δr = r_left − r_right
/// (EN 15302's linearisation of the Δr function; the describing function of
/// Δr for a sinusoid `y = ŷ sin θ`): the first Fourier coefficient
/// `2λ_e ŷ = (1/π) ∫₀^{2π} Δr(ŷ sin θ) sin θ dθ`. A constant offset of Δr
/// drops out. Midpoint rule over 4096 phases.
pub fn equivalent_conicity(table: &ContactTable, amplitude: f64) -> Result<f64, ConicityError> {
    check_amplitude(table, amplitude)?;
    let mut sum = 0.0;
    for k in 0..PHASES {
        let th = (k as f64 + 0.5) * std::f64::consts::TAU / PHASES as f64;
        let s = th.sin();
        sum += table.delta_r(amplitude * s) * s;
    }
    let first_harmonic = sum * 2.0 / PHASES as f64; // (1/π)∫… with dθ = 2π/N
    Ok(first_harmonic / (2.0 * amplitude))
}

/// Equivalent conicity over a set of amplitudes (harmonic linearisation).
pub fn conicity_curve(table: &ContactTable, amplitudes: &[f64]) -> Result<Vec<ConicityPoint>, ConicityError> {
    amplitudes.iter().map(|&a| Ok(ConicityPoint { amplitude: a, value: equivalent_conicity(table, a)? })).collect()
}

/// Equivalent conicity from the wavelength of the nonlinear kinematic
/// (Klingel) oscillation: `y'' = −Δr(y)/(2 r0 l)` in distance s, started at
/// `y = ŷ`, `y' = 0`, integrated by RK4 for one full period L; then
/// `λ_e = r0·l·(2π/L)²`, the conicity of the coned wheelset with the same
/// wavelength (Klingel, Wickens §1.2). `r0` is the central rolling radius
/// and `l` half the central contact-point distance (m).
pub fn klingel_conicity(table: &ContactTable, amplitude: f64, r0: f64, l: f64) -> Result<f64, ConicityError> {
    check_amplitude(table, amplitude)?;
    let lam_h = equivalent_conicity(table, amplitude)?;
    if !(lam_h > 0.0) || !(r0 > 0.0) || !(l > 0.0) {
        return Err(ConicityError::NoOscillation { amplitude_m: amplitude });
    }
    let k = 1.0 / (2.0 * r0 * l);
    let wavelength_guess = std::f64::consts::TAU * (r0 * l / lam_h).sqrt();
    let ds = wavelength_guess / 4000.0;
    let acc = |y: f64| -k * table.delta_r(y);
    let (mut y, mut v, mut s) = (amplitude, 0.0_f64, 0.0_f64);
    let mut crossings = 0;
    for _ in 0..40_000 {
        let (k1y, k1v) = (v, acc(y));
        let (k2y, k2v) = (v + 0.5 * ds * k1v, acc(y + 0.5 * ds * k1y));
        let (k3y, k3v) = (v + 0.5 * ds * k2v, acc(y + 0.5 * ds * k2y));
        let (k4y, k4v) = (v + ds * k3v, acc(y + ds * k3y));
        let yn = y + ds / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
        let vn = v + ds / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        // y' changes sign at each turning point; the second one closes a period.
        if s > 0.0 && v * vn <= 0.0 && vn != v {
            crossings += 1;
            if crossings == 2 {
                let frac = v / (v - vn);
                let period = s + frac * ds;
                return Ok(r0 * l * (std::f64::consts::TAU / period).powi(2));
            }
        }
        y = yn;
        v = vn;
        s += ds;
        if y.abs() > 1.5 * table.ymax() {
            break;
        }
    }
    Err(ConicityError::NoOscillation { amplitude_m: amplitude })
}

fn check_amplitude(table: &ContactTable, amplitude: f64) -> Result<(), ConicityError> {
    if amplitude > 0.0 && amplitude <= table.ymax() * (1.0 + 1e-12) {
        Ok(())
    } else {
        Err(ConicityError::AmplitudeOutOfRange { amplitude_m: amplitude, ymax_m: table.ymax() })
    }
}

/// Parameters of the linear wheelset model (Wickens §2.3, docs/EQUATIONS.md §1).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LinearParameters {
    /// Central rolling radius r0 (mean of both wheels at y = 0), m.
    pub r0: f64,
    /// Half the lateral distance between the central contact points, l, m.
    pub l: f64,
    /// Central contact angle δ0 (mean of both wheels), rad.
    pub delta0: f64,
    /// Conicity λ: slope of (r_left − r_right)/2 at the centre.
    pub lambda: f64,
    /// Contact-angle parameter ε: δ_left − δ_right = 2εy/l (eq 2.3.17).
    pub epsilon: f64,
    /// Roll parameter σ from the roll slope: φ_y = σ/(l − r0δ0) (eq 2.3.16;
    /// σ = δ0 to first order).
    pub sigma: f64,
    /// Roll slope φ_y = dφ/dy at the centre, rad/m.
    pub roll_slope: f64,
    /// Half-width of the central difference used for the slopes, m.
    pub difference_half_width: f64,
}

/// The linear-model parameters from central differences over `±h` (m).
/// A contact jump inside `±h` enters the slopes (as it would a linearisation
/// by describing function); choose h to suit the use.
pub fn linear_parameters(table: &ContactTable, h: f64) -> Result<LinearParameters, ConicityError> {
    check_amplitude(table, h)?;
    let c = table.eval(0.0).row;
    let (p, m) = (table.eval(h).row, table.eval(-h).row);
    let r0 = 0.5 * (c.r_left + c.r_right);
    let l = 0.5 * (c.axle_y_left + c.axle_y_right);
    let delta0 = 0.5 * (c.delta_left + c.delta_right);
    let dr = |r: &super::table::TableRow| r.r_left - r.r_right;
    let dd = |r: &super::table::TableRow| r.delta_left - r.delta_right;
    let lambda = (dr(&p) - dr(&m)) / (4.0 * h);
    let epsilon = l * (dd(&p) - dd(&m)) / (4.0 * h);
    let roll_slope = (p.roll - m.roll) / (2.0 * h);
    Ok(LinearParameters { r0, l, delta0, lambda, epsilon, sigma: roll_slope * (l - r0 * delta0), roll_slope, difference_half_width: h })
}

/// Lateral displacements at which flange contact begins on each side.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FlangewayClearance {
    /// Smallest y > 0 at which the left wheel's contact angle reaches the threshold, m.
    pub left: Option<f64>,
    /// Smallest |y| (y < 0) at which the right wheel's contact angle reaches it, m.
    pub right: Option<f64>,
    /// The contact-angle threshold used, rad.
    pub threshold: f64,
}

/// Flangeway clearance: the lateral displacement from the centre at which a
/// wheel's contact angle first reaches `threshold` (rad; 45° is a common
/// choice: beyond it the contact is on the flange, and for profiles that
/// jump to the flange it is the jump's position). Uses the located jumps
/// where they cross the threshold, otherwise interpolates the table.
/// `None` when the table never reaches it (coned wheels without flange).
pub fn flangeway_clearance(table: &ContactTable, threshold: f64) -> FlangewayClearance {
    let find = |side: Side| -> Option<f64> {
        let sign = if side == Side::Left { 1.0 } else { -1.0 };
        let delta = |r: &super::table::TableRow| if side == Side::Left { r.delta_left } else { r.delta_right };
        let mut rows: Vec<&super::table::TableRow> = table.rows.iter().filter(|r| r.y * sign >= 0.0).collect();
        rows.sort_by(|a, b| (a.y * sign).total_cmp(&(b.y * sign)));
        for w in rows.windows(2) {
            let (d0, d1) = (delta(w[0]), delta(w[1]));
            if d0 < threshold && d1 >= threshold {
                let jump = table
                    .jumps
                    .iter()
                    .find(|j| j.side == side && (j.y - w[0].y) * (j.y - w[1].y) <= 0.0 && j.delta_below.max(j.delta_above) >= threshold);
                if let Some(j) = jump {
                    return Some(j.y.abs());
                }
                let f = (threshold - d0) / (d1 - d0);
                return Some((w[0].y + f * (w[1].y - w[0].y)).abs());
            }
        }
        None
    };
    FlangewayClearance { left: find(Side::Left), right: find(Side::Right), threshold }
}
