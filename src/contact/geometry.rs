//! Rigid contact-point search for a wheelset on a track (Wickens §2.3,
//! eqs 2.3.1–11).
//!
//! For a lateral displacement `y` the wheelset's roll `φ` and vertical
//! position `z` are those at which both wheels touch their rails without
//! penetrating. On each side the *vertical gap* between the rail surface and
//! the (rolled, shifted) wheel surface is minimised over the lateral
//! position: at a zero minimum the surfaces touch with a common tangent,
//! which is the book's conditions (equal positions, equal slopes, no
//! penetration). Because lifting the axle by `dz` changes every gap by
//! `−dz`, `z` follows from either side's minimum gap and only one scalar
//! equation in `φ` remains, `m_left(φ) = m_right(φ)`, solved by Brent's
//! method. Every local minimum of the gap is refined, so a second contact
//! (flange root and flange) is reported with its gap.
//!
//! Conventions: track axes (see [`crate::contact::setup`]); the roll angle
//! `φ` is positive when the left (+y) wheel rises, so that for a coned
//! wheelset `φ ≈ +φ_y·y`, `φ_y = δ0/(l − r0δ0)` (docs/EQUATIONS.md §1); `z` is the
//! axle centre's vertical position, down positive. The contact angle δ of a
//! wheel is the angle of the contact tangent to the track plane, positive
//! when the normal force pushes the wheelset towards the track centre
//! (flange contact δ ≈ 70°); δ_wheel is the same angle measured from the
//! axle: δ_left = δ_wheel,left + φ, δ_right = δ_wheel,right − φ (eqs 2.3.4, 7).
//!
//! **Yaw** is handled approximately, as in the book's 2-D treatment: the
//! cross-section search ignores ψ (the lateral geometry changes only to
//! second order in ψ); to first order a yawed wheelset's contact point moves
//! along the track by `x = ±r·tanδ·ψ` (ahead of the axle on the left wheel
//! for ψ > 0), see [`WheelContact::longitudinal_offset`].

use super::error::GeometryError;
use super::numeric;
use super::profile::Profile;
use super::setup::{ContactSetup, SideGeometry};

/// The contact of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WheelContact {
    /// Lateral position of the contact point in track axes, m (+ left).
    pub track_y: f64,
    /// Lateral coordinate of the contact on the wheel profile, m.
    pub wheel_y: f64,
    /// Lateral coordinate of the contact on the (inclined) rail profile, m.
    pub rail_y: f64,
    /// Rolling radius (distance from the axle), m.
    pub rolling_radius: f64,
    /// Contact angle to the track plane, rad (positive towards flange contact).
    pub contact_angle: f64,
    /// Contact angle to the axle, rad.
    pub wheel_contact_angle: f64,
    /// Transverse curvature of the wheel profile at the contact, 1/m, convex positive.
    pub wheel_curvature: f64,
    /// Transverse curvature of the rail profile at the contact, 1/m, convex positive.
    pub rail_curvature: f64,
    /// Lateral distance from the wheelset centre to the contact along the axle, m.
    pub axle_y: f64,
    /// True when the contact sits on the end of a profile (a sharp edge).
    pub at_edge: bool,
    /// Another local minimum of the gap, if one exists within 5 mm.
    pub secondary: Option<SecondaryContact>,
}

impl WheelContact {
    /// First-order longitudinal position of the contact point relative to the
    /// axle for a wheelset yawed by `psi` (rad): `x = s·r·tanδ_wheel·ψ` with
    /// `s = +1` on the left wheel and `−1` on the right (`side_sign`). A
    /// flange contact on the wheel whose flange approaches its rail leads.
    pub fn longitudinal_offset(&self, psi: f64, side_sign: f64) -> f64 {
        side_sign * self.rolling_radius * self.wheel_contact_angle.tan() * psi
    }
}

/// A second, separated point of near-contact on the same wheel.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SecondaryContact {
    /// Lateral position in track axes, m.
    pub track_y: f64,
    /// On the wheel profile, m.
    pub wheel_y: f64,
    /// On the rail profile, m.
    pub rail_y: f64,
    /// Vertical gap to the rail there, m (0 in two-point contact).
    pub gap: f64,
    /// Rolling radius there, m.
    pub rolling_radius: f64,
    /// Contact angle to the track plane there, rad.
    pub contact_angle: f64,
    /// Contact angle to the axle there, rad.
    pub wheel_contact_angle: f64,
    /// Transverse curvature of the wheel profile there, 1/m, convex positive.
    pub wheel_curvature: f64,
    /// Transverse curvature of the rail profile there, 1/m, convex positive.
    pub rail_curvature: f64,
    /// Lateral distance from the wheelset centre along the axle, m.
    pub axle_y: f64,
}

/// The wheelset's position and both contacts at one lateral displacement.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WheelsetContact {
    /// Lateral displacement of the wheelset, m.
    pub y: f64,
    /// Roll angle, rad (positive lifts the left wheel).
    pub roll: f64,
    /// Vertical position of the axle centre in track axes, m (down positive).
    pub z: f64,
    /// Left wheel (+y).
    pub left: WheelContact,
    /// Right wheel (−y).
    pub right: WheelContact,
}

/// Wheels and rails of one wheelset and track, placed and ready for the
/// contact search.
#[derive(Debug, Clone)]
pub struct WheelsetGeometry {
    /// Left side, own frame.
    pub left: SideGeometry,
    /// Right side, own (mirrored) frame.
    pub right: SideGeometry,
    /// The set-up used.
    pub setup: ContactSetup,
}

/// Lateral grid spacing of the coarse gap scan, m.
const SCAN_STEP: f64 = 2.5e-4;
/// Minimum separation of a secondary contact from the primary one, m.
pub const SECONDARY_SEPARATION: f64 = 1.0e-3;
/// Largest gap still reported as a secondary contact, m.
pub const SECONDARY_MAX_GAP: f64 = 5.0e-3;

#[derive(Debug, Clone, Copy)]
struct Pose {
    y: f64,
    c: f64,
    s: f64,
}

#[derive(Debug, Clone, Copy)]
struct Minimum {
    t: f64,
    g: f64,
    s: f64,
    edge: bool,
}

impl WheelsetGeometry {
    /// Places possibly different profiles on the two sides. Profiles are
    /// given in profile coordinates (each as if it were on its own side).
    pub fn new(
        left_wheel: &Profile,
        right_wheel: &Profile,
        left_rail: &Profile,
        right_rail: &Profile,
        setup: &ContactSetup,
    ) -> Result<Self, GeometryError> {
        Ok(Self {
            left: SideGeometry::new(left_wheel, left_rail, setup)?,
            right: SideGeometry::new(right_wheel, right_rail, setup)?,
            setup: *setup,
        })
    }

    /// The same wheel and rail profile on both sides.
    pub fn symmetric(wheel: &Profile, rail: &Profile, setup: &ContactSetup) -> Result<Self, GeometryError> {
        let side = SideGeometry::new(wheel, rail, setup)?;
        Ok(Self { left: side.clone(), right: side, setup: *setup })
    }

    /// Like [`WheelsetGeometry::symmetric`], with the tape-circle radius
    /// (`setup.nominal_radius`, replaced) chosen so that the central rolling
    /// radius — the mean of both wheels' at y = 0 — is `r0`: a wheel profile's
    /// tape circle need not be where it touches the rail. One correction from
    /// a first solve at `nominal_radius = r0` (the offset of the central
    /// contact from the tape circle does not depend on the radius).
    pub fn symmetric_for_rolling_radius(wheel: &Profile, rail: &Profile, setup: &ContactSetup, r0: f64) -> Result<Self, GeometryError> {
        let trial = ContactSetup { nominal_radius: r0, ..*setup };
        let central = Self::symmetric(wheel, rail, &trial)?.solve(0.0)?;
        let above_tape = 0.5 * (central.left.rolling_radius + central.right.rolling_radius) - r0;
        Self::symmetric(wheel, rail, &ContactSetup { nominal_radius: r0 - above_tape, ..*setup })
    }

    /// Solves the contact at lateral displacement `y` (m), yaw ignored.
    pub fn solve(&self, y: f64) -> Result<WheelsetContact, GeometryError> {
        if !y.is_finite() {
            return Err(GeometryError::InvalidParameter { name: "y", value: y, allowed: "a finite displacement" });
        }
        let gaps = |phi: f64| -> Result<(f64, f64), GeometryError> {
            let l = primary(&self.left, pose(y, phi), "left", y)?;
            let r = primary(&self.right, pose(-y, -phi), "right", y)?;
            Ok((l.g, r.g))
        };
        // h(φ) = m_left − m_right increases with φ (slope ≈ 2l).
        let err = std::cell::RefCell::new(None);
        let mut h = |phi: f64| match gaps(phi) {
            Ok((l, r)) => l - r,
            Err(e) => {
                *err.borrow_mut() = Some(e);
                f64::NAN
            }
        };
        let h0 = h(0.0);
        let half_track = 0.5 * (self.left.wheel_offset + self.right.wheel_offset);
        let phi = if h0 == 0.0 {
            Some(0.0)
        } else if !h0.is_finite() {
            None
        } else {
            let mut b = -1.25 * h0 / (2.0 * half_track);
            let mut hb = h(b);
            let mut tries = 0;
            while hb.is_finite() && hb * h0 > 0.0 && tries < 40 {
                b *= 2.0;
                hb = h(b);
                tries += 1;
            }
            numeric::root(&mut h, 0.0, b, h0, hb, 1e-15)
        };
        if let Some(e) = err.borrow_mut().take() {
            return Err(e);
        }
        let phi = phi.ok_or(GeometryError::NoConvergence { y_m: y })?;
        let (left, z) = contact(&self.left, pose(y, phi), "left", y, 1.0)?;
        let (right, _) = contact(&self.right, pose(-y, -phi), "right", y, -1.0)?;
        Ok(WheelsetContact { y, roll: phi, z, left, right })
    }
}

fn pose(y: f64, phi: f64) -> Pose {
    let (s, c) = phi.sin_cos();
    Pose { y, c, s }
}

impl SideGeometry {
    /// Own-frame lateral position of wheel profile point `s` (axle at z = 0).
    #[inline]
    fn wheel_t(&self, s: f64, p: Pose) -> f64 {
        p.y + (self.wheel_offset + s) * p.c + (self.radius + self.wheel.eval(s).z) * p.s
    }

    /// Gap at own-frame lateral position `t` and the wheel parameter there.
    fn gap(&self, t: f64, p: Pose) -> (f64, f64) {
        // Newton on the wheel parameter: wheel_t(s) = t.
        let mut s = (t - p.y - self.radius * p.s) / p.c - self.wheel_offset;
        let mut w = self.wheel.eval(s);
        for _ in 0..8 {
            let f = p.y + (self.wheel_offset + s) * p.c + (self.radius + w.z) * p.s - t;
            let df = p.c + w.dz * p.s;
            let ds = f / df;
            s -= ds;
            w = self.wheel.eval(s);
            if ds.abs() < 1e-14 {
                break;
            }
        }
        let zw = -(self.wheel_offset + s) * p.s + (self.radius + w.z) * p.c;
        let zr = self.rail.eval(t - self.rail_offset).z;
        (zr - zw, s)
    }

    fn domain(&self, p: Pose) -> Option<(f64, f64)> {
        let (slo, shi) = self.wheel.domain();
        let (ulo, uhi) = self.rail.domain();
        let lo = self.wheel_t(slo, p).max(ulo + self.rail_offset);
        let hi = self.wheel_t(shi, p).min(uhi + self.rail_offset);
        (hi > lo).then_some((lo, hi))
    }

    /// All refined local minima of the gap, smallest first.
    fn minima(&self, p: Pose, out: &mut Vec<Minimum>) -> bool {
        out.clear();
        let Some((lo, hi)) = self.domain(p) else { return false };
        let n = (((hi - lo) / SCAN_STEP).ceil() as usize).clamp(16, 20_000) + 1;
        let dt = (hi - lo) / (n - 1) as f64;
        let g: Vec<f64> = (0..n).map(|i| self.gap(lo + dt * i as f64, p).0).collect();
        for i in 0..n {
            let left_ok = i == 0 || g[i] <= g[i - 1];
            let right_ok = i == n - 1 || g[i] < g[i + 1];
            if !(left_ok && right_ok) {
                continue;
            }
            let a = lo + dt * i.saturating_sub(1) as f64;
            let b = (lo + dt * (i + 1).min(n - 1) as f64).min(hi);
            let (t, gmin) = numeric::minimize(|t| self.gap(t, p).0, a, b, 1e-11);
            let s = self.gap(t, p).1;
            let edge = (t - lo).abs() < 1e-9 || (hi - t).abs() < 1e-9;
            out.push(Minimum { t, g: gmin, s, edge });
        }
        out.sort_by(|a, b| a.g.total_cmp(&b.g));
        !out.is_empty()
    }
}

fn primary(side: &SideGeometry, p: Pose, name: &'static str, y: f64) -> Result<Minimum, GeometryError> {
    let mut v = Vec::new();
    if side.minima(p, &mut v) { Ok(v[0]) } else { Err(GeometryError::NoOverlap { side: name, y_m: y }) }
}

/// The full contact description on one side; returns it with the axle height.
fn contact(side: &SideGeometry, p: Pose, name: &'static str, y: f64, sign: f64) -> Result<(WheelContact, f64), GeometryError> {
    let mut v = Vec::new();
    if !side.minima(p, &mut v) {
        return Err(GeometryError::NoOverlap { side: name, y_m: y });
    }
    let m = v[0];
    let phi_side = p.s.atan2(p.c);
    let describe = |m: &Minimum| {
        let w = side.wheel.eval(m.s);
        let u = m.t - side.rail_offset;
        let delta_w = (-w.dz).atan();
        (w, u, delta_w, delta_w + phi_side)
    };
    let (w, u, delta_w, delta) = describe(&m);
    let secondary = v[1..].iter().find(|o| (o.t - m.t).abs() > SECONDARY_SEPARATION && o.g - m.g < SECONDARY_MAX_GAP).map(|o| {
        let (w2, u2, dw2, d2) = describe(o);
        SecondaryContact {
            track_y: sign * o.t,
            wheel_y: o.s,
            rail_y: u2,
            gap: o.g - m.g,
            rolling_radius: side.radius + w2.z,
            contact_angle: d2,
            wheel_contact_angle: dw2,
            wheel_curvature: side.wheel.convex_curvature(o.s),
            rail_curvature: side.rail.convex_curvature(u2),
            axle_y: side.wheel_offset + o.s,
        }
    });
    let c = WheelContact {
        track_y: sign * m.t,
        wheel_y: m.s,
        rail_y: u,
        rolling_radius: side.radius + w.z,
        contact_angle: delta,
        wheel_contact_angle: delta_w,
        wheel_curvature: side.wheel.convex_curvature(m.s),
        rail_curvature: side.rail.convex_curvature(u),
        axle_y: side.wheel_offset + m.s,
        at_edge: m.edge,
        secondary,
    };
    Ok((c, m.g))
}
