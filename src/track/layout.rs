//! The layout: a sequence of tangents, transitions and circular curves, and
//! its curvature κ(s) and cant φ(s) along the distance s.
//!
//! A [`Layout`] is built once from a list of [`Section`]s: each transition is
//! resolved against its neighbours (it ramps from the end of the section
//! before it, or from straight and level at the start of the track, to the
//! start of the section after it), and the heading and lateral offset of the
//! centreline are accumulated at every section start. Evaluation is then a
//! binary search over the sections and a few arithmetic operations.
//!
//! # Shapes of a transition
//! With `u = (s − s_start)/L` running from 0 to 1 along a transition of
//! length L, κ = κ0 + (κ1 − κ0)·f(u) with
//!
//! | shape | f(u) | note |
//! |---|---|---|
//! | `linear` | u | the clothoid: κ linear in distance |
//! | `cubic` | c·u / (1 + ε̃²u⁴)^{3/2}, c = (1 + ε̃²)^{3/2} | the cubic parabola y = x³/(6·R̃·L), ε̃ = L/(2R̃) (below) |
//! | `cosine` | (1 − cos πu)/2 | curvature rate zero at both ends |
//! | `bloss` | 3u² − 2u³ | Bloss's transition: curvature rate zero at both ends |
//!
//! **The cubic parabola** (Wickens §7.6: "a cubic parabolic transition") is the
//! curve y = x³/(6·R̃·L) with x the distance along the transition (x and the
//! arc length differ by less than L³/(40·R²), 4 mm for the book's 20 m into
//! 225 m). Its exact curvature is y''/(1 + y'²)^{3/2} =
//! (x/(R̃L))/(1 + (x²/(2R̃L))²)^{3/2}, which is exactly (1/R)·f since
//! 1/R̃ = c/R. Taken with R̃ = R the parabola would end with a curvature
//! (1 + ε²)^{-3/2} of the curve's, ε = L/(2R) (0.3 % short for the book's case), and κ would
//! jump at the curve; so R̃ is chosen slightly smaller, solving
//! (1/R̃)(1 + (L/2R̃)²)^{-3/2} = 1/R, and the curvature meets the curve's
//! exactly. For a transition between two curvatures (compound or reverse
//! curves) the same shape is used with 1/R = |κ1 − κ0|. To first order in the
//! tangent angle (ε ≈ 0.044 for the book's case) the cubic parabola and the
//! clothoid are the same curve: y = s³/(6RL), κ = s/(RL).
//! A cubic parabola exists only while its curvature still rises at its end,
//! which needs ε = L·|κ1 − κ0|/2 ≤ 0.340 (a turn of less than 0.68 rad along
//! the transition); a steeper one is refused.
//!
//! Cant ramps along a transition with its own shape, `cant_shape`, linear by
//! default; `cant_shape = "curvature"` makes it follow the curvature's shape,
//! so that a cant chosen for zero deficiency on the curve gives zero deficiency
//! all along the transition.
//!
//! # Before the start and beyond the end
//! Before s = 0 the track keeps the curvature and cant it has at s = 0 (zero
//! unless the layout starts with a curve); beyond the end of the last section
//! the last section continues: a curve goes on as the same curve, a tangent as
//! a tangent. The rates are zero there. A transition therefore may not be the
//! last section.

use serde::{Deserialize, Serialize};

use super::G;
use super::error::TrackError;

/// Largest ε = L·|Δκ|/2 for which a cubic-parabola transition exists (see the
/// module documentation): ε̃/(1 + ε̃²)^{3/2} at ε̃ = 1/√5.
pub const CUBIC_EPSILON_MAX: f64 = 0.340_206_908_719_885_9; // 5/(6·√6)

/// Largest |cant| accepted, rad. Real track has at most about 0.12 rad
/// (180 mm on 1.5 m); the limit is there to catch millimetres or degrees
/// given where radians are expected.
pub const CANT_MAX: f64 = 0.5;

/// How curvature (or cant) varies along a transition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TransitionShape {
    /// Linear in distance: the clothoid.
    #[default]
    Linear,
    /// The cubic parabola's curvature (Wickens §7.6), meeting the curve's exactly.
    Cubic,
    /// Half a cosine wave: (1 − cos πu)/2.
    Cosine,
    /// Bloss's cubic curvature 3u² − 2u³.
    Bloss,
}

impl TransitionShape {
    /// The name used in track files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::Cubic => "cubic",
            Self::Cosine => "cosine",
            Self::Bloss => "bloss",
        }
    }
}

/// How cant varies along a transition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CantShape {
    /// Linear in distance (the usual cant ramp).
    #[default]
    Linear,
    /// The cubic parabola's shape (with the curvature's ε).
    Cubic,
    /// Half a cosine wave.
    Cosine,
    /// Bloss's 3u² − 2u³.
    Bloss,
    /// The same shape as the curvature of the transition, so that a balanced
    /// cant stays balanced along the transition.
    Curvature,
}

/// One section of a layout, as a user describes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Section {
    /// Straight and level track.
    Tangent {
        /// Length, m.
        length: f64,
    },
    /// Curvature and cant ramp from the values at the end of the section
    /// before (straight and level at the start of the track) to those at the
    /// start of the section after, which must be a tangent or a curve.
    Transition {
        /// Length, m.
        length: f64,
        /// Shape of the curvature ramp.
        shape: TransitionShape,
        /// Shape of the cant ramp.
        cant_shape: CantShape,
    },
    /// Circular curve with constant cant.
    Curve {
        /// Length, m.
        length: f64,
        /// Radius, m: positive for a curve to the left (+y), negative to the right.
        radius: f64,
        /// Cant, rad: positive raises the right rail (so a left-hand curve has
        /// positive cant).
        cant: f64,
    },
}

impl Section {
    /// A tangent of `length` m.
    pub fn tangent(length: f64) -> Self {
        Self::Tangent { length }
    }

    /// A transition of `length` m with the curvature `shape` and a linear cant ramp.
    pub fn transition(length: f64, shape: TransitionShape) -> Self {
        Self::Transition { length, shape, cant_shape: CantShape::Linear }
    }

    /// A curve of `length` m, `radius` m (positive left) and `cant` rad.
    pub fn curve(length: f64, radius: f64, cant: f64) -> Self {
        Self::Curve { length, radius, cant }
    }

    /// The kind's name as in track files.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Tangent { .. } => "tangent",
            Self::Transition { .. } => "transition",
            Self::Curve { .. } => "curve",
        }
    }

    /// Length, m.
    pub fn length(&self) -> f64 {
        match *self {
            Self::Tangent { length } | Self::Transition { length, .. } | Self::Curve { length, .. } => length,
        }
    }
}

/// A ramp shape after resolution (the cubic parabola with its ε̃).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Ramp {
    Linear,
    Cubic { eps: f64, c: f64 },
    Cosine,
    Bloss,
}

impl Ramp {
    fn new(shape: TransitionShape, eps_tilde: f64) -> Self {
        match shape {
            TransitionShape::Linear => Self::Linear,
            TransitionShape::Cubic => Self::Cubic { eps: eps_tilde, c: (1.0 + eps_tilde * eps_tilde).powf(1.5) },
            TransitionShape::Cosine => Self::Cosine,
            TransitionShape::Bloss => Self::Bloss,
        }
    }

    /// f(u) and f'(u) = df/du for u in [0, 1].
    #[inline]
    fn eval(self, u: f64) -> (f64, f64) {
        match self {
            Self::Linear => (u, 1.0),
            Self::Cubic { eps, c } => {
                let e2u4 = eps * eps * u * u * u * u;
                let q = 1.0 + e2u4;
                let q15 = q * q.sqrt();
                (c * u / q15, c * (1.0 - 5.0 * e2u4) / (q15 * q))
            }
            Self::Cosine => {
                let (sn, cs) = (std::f64::consts::PI * u).sin_cos();
                (0.5 * (1.0 - cs), 0.5 * std::f64::consts::PI * sn)
            }
            Self::Bloss => (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u)),
        }
    }

    /// F1(u) = ∫₀ᵘ f and F2(u) = ∫₀ᵘ F1, for the heading and lateral offset.
    fn integrals(self, u: f64) -> (f64, f64) {
        use std::f64::consts::PI;
        match self {
            Self::Linear => (u * u / 2.0, u * u * u / 6.0),
            Self::Cubic { eps, c } => {
                let f1 = |v: f64| c * v * v / (2.0 * (1.0 + eps * eps * v * v * v * v).sqrt());
                (f1(u), gauss_legendre(f1, 0.0, u))
            }
            Self::Cosine => (u / 2.0 - (PI * u).sin() / (2.0 * PI), u * u / 4.0 + ((PI * u).cos() - 1.0) / (2.0 * PI * PI)),
            Self::Bloss => (u * u * u - u * u * u * u / 2.0, u * u * u * u / 4.0 - u * u * u * u * u / 10.0),
        }
    }
}

/// ∫ₐᵇ g by 10-point Gauss–Legendre on two halves (exact for polynomials of
/// degree 19; relative error below 1e-14 for the smooth integrands used here).
fn gauss_legendre(g: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    const X: [f64; 5] =
        [0.148_874_338_981_631_2, 0.433_395_394_129_247_2, 0.679_409_568_299_024_4, 0.865_063_366_688_984_5, 0.973_906_528_517_171_7];
    const W: [f64; 5] =
        [0.295_524_224_714_752_9, 0.269_266_719_309_996_4, 0.219_086_362_515_982, 0.149_451_349_150_580_6, 0.066_671_344_308_688_1];
    let mut sum = 0.0;
    let m = (a + b) / 2.0;
    for (lo, hi) in [(a, m), (m, b)] {
        let (c, h) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
        for (x, w) in X.iter().zip(W.iter()) {
            sum += w * h * (g(c - h * x) + g(c + h * x));
        }
    }
    sum
}

/// Solves ε̃/(1 + ε̃²)^{3/2} = ε for ε̃ in [0, 1/√5] by bisection; None if
/// ε exceeds [`CUBIC_EPSILON_MAX`].
fn cubic_epsilon(eps: f64) -> Option<f64> {
    let h = |x: f64| x / (1.0 + x * x).powf(1.5);
    let top = 1.0 / 5f64.sqrt();
    if eps > h(top) * (1.0 + 1e-12) {
        return None;
    }
    let (mut lo, mut hi) = (0.0, top);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if h(mid) < eps {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// A resolved section: start and end values known.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    start: f64,
    length: f64,
    k0: f64,
    k1: f64,
    c0: f64,
    c1: f64,
    ramp: Ramp,
    cant_ramp: Ramp,
    /// Heading (rad) and lateral offset (m) of the centreline at the start.
    theta0: f64,
    y0: f64,
}

impl Segment {
    fn varies(&self) -> bool {
        self.k0 != self.k1 || self.c0 != self.c1
    }
}

/// Curvature and cant at a point of the layout, with their rates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LayoutPoint {
    /// Curvature κ, 1/m (positive towards +y, left).
    pub curvature: f64,
    /// dκ/ds, 1/m².
    pub curvature_rate: f64,
    /// Cant φ, rad (positive raising the right rail).
    pub cant: f64,
    /// dφ/ds, rad/m.
    pub cant_rate: f64,
}

/// A circular curve of the layout with its design figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveInfo {
    /// Position of the curve in the layout, counted from 1.
    pub index: usize,
    /// Distance at which the circular part starts, m.
    pub start: f64,
    /// Distance at which it ends, m (for the last section the curve continues
    /// beyond; this is the end given in the layout).
    pub end: f64,
    /// Radius, m (positive left).
    pub radius: f64,
    /// Cant, rad.
    pub cant: f64,
    /// Balance (design) speed sqrt(g·φ0/κ), m/s, at which the cant exactly
    /// balances the centripetal acceleration: 0 for a curve without cant,
    /// None for a cant that leans the wrong way.
    pub balance_speed: Option<f64>,
}

impl CurveInfo {
    /// Curvature 1/radius, 1/m.
    pub fn curvature(&self) -> f64 {
        1.0 / self.radius
    }

    /// Cant deficiency acceleration at `speed` m/s, m/s² (docs/EQUATIONS.md §5:
    /// V²/R0 − g·φ0), taken in the sense of the curve: positive when the cant
    /// is too small for the speed (deficiency), negative when it is too large
    /// (excess), for left and right curves alike. The signed lateral
    /// acceleration in track axes is [`Self::lateral_acceleration`].
    pub fn cant_deficiency(&self, speed: f64) -> f64 {
        self.lateral_acceleration(speed) * self.radius.signum()
    }

    /// Uncompensated lateral acceleration V²κ − g·φ0, m/s², signed in track
    /// axes as in `dynamics::curving`: positive for a left-hand curve run
    /// above its balance speed, negative for a right-hand one.
    pub fn lateral_acceleration(&self, speed: f64) -> f64 {
        speed * speed / self.radius - G * self.cant
    }
}

/// Balance speed sqrt(g·φ0/κ) of a curve of `radius` m and `cant` rad; 0 for
/// zero cant, None for cant of the wrong sign or a zero/non-finite radius.
pub fn balance_speed(radius: f64, cant: f64) -> Option<f64> {
    if !(radius.is_finite() && radius != 0.0 && cant.is_finite()) {
        return None;
    }
    let ratio = G * cant * radius;
    if ratio < 0.0 { None } else { Some(ratio.sqrt()) }
}

/// Cant (rad) that balances `speed` m/s on a curve of `radius` m, that is
/// zero cant deficiency: φ0 = V²/(g·R), signed as the radius (docs/EQUATIONS.md §5 uses
/// the small-angle form V²/R0 − g·φ0, and so does this). For the book's curve
/// entry (Wickens §7.6: 15 m/s on 225 m) it is 0.10194 rad.
pub fn balance_cant(speed: f64, radius: f64) -> f64 {
    speed * speed / (G * radius)
}

/// A resolved layout. Cheap to evaluate: [`Layout::at`] is a binary search
/// over the sections plus a few arithmetic operations, without allocation.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Layout {
    sections: Vec<Section>,
    segments: Vec<Segment>,
}

fn invalid(index: usize, kind: &'static str, field: &'static str, value: f64, allowed: &str) -> TrackError {
    TrackError::Section { index, kind, field, value: format!("{value}"), allowed: allowed.to_string() }
}

impl Layout {
    /// A straight, level track without end.
    pub fn straight() -> Self {
        Self::default()
    }

    /// Resolves `sections` into a layout starting at s = 0.
    ///
    /// Errors name the section (counted from 1), the field, its value and
    /// what is allowed: a length that is not positive and finite, a radius of
    /// zero, a cant beyond ±[`CANT_MAX`], a transition that is last or is
    /// followed by another transition, a cubic transition too steep to exist.
    pub fn new(sections: &[Section]) -> Result<Self, TrackError> {
        for (i, sec) in sections.iter().enumerate() {
            let (index, kind) = (i + 1, sec.kind());
            let length = sec.length();
            if !(length.is_finite() && length > 0.0) {
                return Err(invalid(index, kind, "length", length, "a positive, finite length in m"));
            }
            if let Section::Curve { radius, cant, .. } = *sec {
                if !(radius.is_finite() && radius != 0.0) {
                    return Err(invalid(
                        index,
                        kind,
                        "radius",
                        radius,
                        "a finite, non-zero radius in m (positive left, negative right; use a tangent for straight track)",
                    ));
                }
                if !(cant.is_finite() && cant.abs() <= CANT_MAX) {
                    return Err(invalid(
                        index,
                        kind,
                        "cant",
                        cant,
                        &format!("a cant in rad within ±{CANT_MAX} (give millimetres as `cant_mm`)"),
                    ));
                }
            }
        }
        // End values of each non-transition section; transitions look at their neighbours.
        let fixed = |sec: &Section| match *sec {
            Section::Tangent { .. } => Some((0.0, 0.0)),
            Section::Curve { radius, cant, .. } => Some((1.0 / radius, cant)),
            Section::Transition { .. } => None,
        };
        let mut segments: Vec<Segment> = Vec::with_capacity(sections.len());
        let (mut start, mut theta, mut y) = (0.0_f64, 0.0_f64, 0.0_f64);
        for (i, sec) in sections.iter().enumerate() {
            let length = sec.length();
            let (k0, c0, k1, c1, ramp, cant_ramp) = match *sec {
                Section::Transition { shape, cant_shape, .. } => {
                    let (k0, c0) = segments.last().map_or((0.0, 0.0), |p| (p.k1, p.c1));
                    let next = sections.get(i + 1).ok_or_else(|| TrackError::Transition {
                        index: i + 1,
                        reason: "it is the last section; a transition needs a tangent or a curve after it to ramp towards".into(),
                    })?;
                    let (k1, c1) = fixed(next).ok_or_else(|| TrackError::Transition {
                        index: i + 1,
                        reason: format!(
                            "it is followed by another transition (section {}); a transition ramps towards the tangent or curve after it",
                            i + 2
                        ),
                    })?;
                    let eps = length * (k1 - k0).abs() / 2.0;
                    let needs_cubic = shape == TransitionShape::Cubic || cant_shape == CantShape::Cubic;
                    let eps_tilde = if needs_cubic {
                        cubic_epsilon(eps).ok_or_else(|| TrackError::Section {
                            index: i + 1,
                            kind: "transition",
                            field: if shape == TransitionShape::Cubic { "shape" } else { "cant_shape" },
                            value: "\"cubic\"".into(),
                            allowed: format!(
                                "a cubic parabola needs L·|Δκ|/2 ≤ {CUBIC_EPSILON_MAX:.3}, here {eps:.3} \
                                 (length {length} m, curvature {k0:.6} → {k1:.6} 1/m); lengthen it or use \"linear\""
                            ),
                        })?
                    } else {
                        0.0
                    };
                    let ramp = Ramp::new(shape, eps_tilde);
                    let cant_ramp = match cant_shape {
                        CantShape::Linear => Ramp::Linear,
                        CantShape::Cubic => Ramp::new(TransitionShape::Cubic, eps_tilde),
                        CantShape::Cosine => Ramp::Cosine,
                        CantShape::Bloss => Ramp::Bloss,
                        CantShape::Curvature => ramp,
                    };
                    (k0, c0, k1, c1, ramp, cant_ramp)
                }
                _ => {
                    let (k, c) = fixed(sec).expect("not a transition");
                    (k, c, k, c, Ramp::Linear, Ramp::Linear)
                }
            };
            let seg = Segment { start, length, k0, k1, c0, c1, ramp, cant_ramp, theta0: theta, y0: y };
            let (dtheta, dy) = seg.heading_offset_increment(length);
            y += theta * length + dy;
            theta += dtheta;
            start += length;
            segments.push(seg);
        }
        Ok(Self { sections: sections.to_vec(), segments })
    }

    /// The sections as given.
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }

    /// Distance at which the last section ends, m (0 for a straight track).
    pub fn length(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.start + s.length)
    }

    /// Distance at which each section starts, m.
    pub fn section_starts(&self) -> impl Iterator<Item = f64> + '_ {
        self.segments.iter().map(|s| s.start)
    }

    /// The segment governing `s`, and the local distance into it; None before
    /// the start or for a straight track. Beyond the end: the last segment with
    /// the local distance clamped to its length.
    #[inline]
    fn locate(&self, s: f64) -> Option<(&Segment, f64)> {
        let first = self.segments.first()?;
        if s.is_nan() || s < first.start {
            return None;
        }
        let i = self.segments.partition_point(|seg| seg.start <= s).saturating_sub(1);
        let seg = &self.segments[i];
        Some((seg, (s - seg.start).min(seg.length)))
    }

    /// Curvature and cant at distance `s` m, with their rates.
    #[inline]
    pub fn at(&self, s: f64) -> LayoutPoint {
        let Some(first) = self.segments.first() else {
            return LayoutPoint::default();
        };
        let Some((seg, x)) = self.locate(s) else {
            // Before the start (or NaN): the state at s = 0 continues backwards.
            return LayoutPoint { curvature: first.k0, curvature_rate: 0.0, cant: first.c0, cant_rate: 0.0 };
        };
        let beyond = s > seg.start + seg.length;
        if !seg.varies() || beyond {
            return LayoutPoint { curvature: seg.k1, curvature_rate: 0.0, cant: seg.c1, cant_rate: 0.0 };
        }
        let u = (x / seg.length).clamp(0.0, 1.0);
        let (f, df) = seg.ramp.eval(u);
        let (g, dg) = seg.cant_ramp.eval(u);
        let dk = seg.k1 - seg.k0;
        let dc = seg.c1 - seg.c0;
        LayoutPoint {
            curvature: seg.k0 + dk * f,
            curvature_rate: dk * df / seg.length,
            cant: seg.c0 + dc * g,
            cant_rate: dc * dg / seg.length,
        }
    }

    /// Heading of the centreline, rad: ∫₀ˢ κ ds (small angles).
    pub fn heading(&self, s: f64) -> f64 {
        self.heading_offset(s).0
    }

    /// Lateral offset of the centreline from the tangent at s = 0, m: the
    /// double integral of curvature (small angles, so the x of the plan and
    /// the distance s are taken as the same). Before the start and beyond the
    /// end the first and last curvatures continue.
    pub fn lateral_offset(&self, s: f64) -> f64 {
        self.heading_offset(s).1
    }

    fn heading_offset(&self, s: f64) -> (f64, f64) {
        let Some(first) = self.segments.first() else {
            return (0.0, 0.0);
        };
        match self.locate(s) {
            None => (first.k0 * s, first.k0 * s * s / 2.0),
            Some((seg, x)) => {
                let (dt, dy) = seg.heading_offset_increment(x);
                let (theta, y) = (seg.theta0 + dt, seg.y0 + seg.theta0 * x + dy);
                let extra = s - seg.start - x; // beyond the end
                if extra > 0.0 { (theta + seg.k1 * extra, y + theta * extra + seg.k1 * extra * extra / 2.0) } else { (theta, y) }
            }
        }
    }

    /// The circular curves with their design figures.
    pub fn curves(&self) -> Vec<CurveInfo> {
        self.sections
            .iter()
            .zip(&self.segments)
            .enumerate()
            .filter_map(|(i, (sec, seg))| match *sec {
                Section::Curve { radius, cant, .. } => Some(CurveInfo {
                    index: i + 1,
                    start: seg.start,
                    end: seg.start + seg.length,
                    radius,
                    cant,
                    balance_speed: balance_speed(radius, cant),
                }),
                _ => None,
            })
            .collect()
    }
}

impl Segment {
    /// Heading change and lateral offset gained (excluding θ0·x) over the
    /// first `x` m of the segment.
    fn heading_offset_increment(&self, x: f64) -> (f64, f64) {
        let dk = self.k1 - self.k0;
        if dk == 0.0 {
            return (self.k0 * x, self.k0 * x * x / 2.0);
        }
        let l = self.length;
        let (f1, f2) = self.ramp.integrals((x / l).clamp(0.0, 1.0));
        (self.k0 * x + dk * l * f1, self.k0 * x * x / 2.0 + dk * l * l * f2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cubic_epsilon_limit_matches_constant() {
        let top = 1.0 / 5f64.sqrt();
        assert!((top / (1.0 + top * top).powf(1.5) - CUBIC_EPSILON_MAX).abs() < 1e-15);
        assert!(cubic_epsilon(CUBIC_EPSILON_MAX * 1.01).is_none());
        let e = cubic_epsilon(0.05).unwrap();
        assert!((e / (1.0 + e * e).powf(1.5) - 0.05).abs() < 1e-15);
    }

    #[test]
    fn gauss_legendre_is_exact_for_polynomials() {
        let v = gauss_legendre(|x| x.powi(7) - 3.0 * x * x, 0.0, 2.0);
        assert!((v - (256.0 / 8.0 - 8.0)).abs() < 1e-12);
    }
}
