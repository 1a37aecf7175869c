//! Wheel and rail profiles: points in profile coordinates, analytic profiles
//! and the smoothed, explicit curve `z(y)` used by the contact search.
//!
//! Profile coordinates (as in data/README.md and SIMPACK):
//! `y` towards the field side, `z` downwards, metres.
//! * Wheel: origin on the tape circle, so the rolling radius is
//!   `r = r_nominal + z`; the flange is on negative `y`.
//! * Rail: origin at the top of the head, gauge side at negative `y`.

use super::error::ProfileError;
use super::spline::{CubicSpline, SplinePoint};

/// Which body a profile belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ProfileKind {
    /// A wheel profile (origin on the tape circle).
    Wheel,
    /// A rail profile (origin at the top of the head).
    Rail,
}

/// A profile as a polyline of points `(y, z)` in profile coordinates, m.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Wheel or rail.
    pub kind: ProfileKind,
    /// Where it came from (file name or analytic description), for messages.
    pub name: String,
    /// The points `[y, z]`, m, in file order after mirroring and inversion.
    pub points: Vec<[f64; 2]>,
}

impl Profile {
    /// A profile from points already in profile coordinates (m).
    pub fn from_points(kind: ProfileKind, name: impl Into<String>, points: Vec<[f64; 2]>) -> Self {
        Self { kind, name: name.into(), points }
    }

    /// An analytic coned (conical) wheel without flange: `z = −slope·y` over
    /// `−half_width ≤ y ≤ half_width` (radius grows towards the flange side,
    /// negative y). `slope` is the cone's tangent, e.g. 0.05 for 1:20,
    /// 0.025 for 1:40.
    pub fn coned_wheel(slope: f64, half_width: f64) -> Result<Self, ProfileError> {
        check_param("slope", slope, slope.is_finite() && slope.abs() < 1.0, "|slope| < 1 (a tangent)")?;
        check_param("half_width", half_width, half_width > 0.0 && half_width < 1.0, "0 < half_width < 1 m")?;
        let n = 121;
        let points = (0..n)
            .map(|i| {
                let y = -half_width + 2.0 * half_width * i as f64 / (n - 1) as f64;
                [y, -slope * y]
            })
            .collect();
        Ok(Self::from_points(ProfileKind::Wheel, format!("cone 1:{:.0}", 1.0 / slope.abs().max(1e-12)), points))
    }

    /// An analytic flat-topped rail head of the given width with vertical sides
    /// `depth` deep (sharp corners): the top is `z = 0` for `|y| ≤ width/2`.
    pub fn flat_rail(width: f64, depth: f64) -> Result<Self, ProfileError> {
        check_param("width", width, width > 0.0 && width < 1.0, "0 < width < 1 m")?;
        check_param("depth", depth, depth > 0.0 && depth < 1.0, "0 < depth < 1 m")?;
        let w = 0.5 * width;
        let mut points = vec![[-w, depth]];
        let n = 101;
        points.extend((0..n).map(|i| [-w + width * i as f64 / (n - 1) as f64, 0.0]));
        points.push([w, depth]);
        Ok(Self::from_points(ProfileKind::Rail, format!("flat rail {:.0} mm", width * 1e3), points))
    }

    /// The same profile mirrored about `y = 0`.
    pub fn mirrored_y(&self) -> Self {
        let points = self.points.iter().map(|p| [-p[0], p[1]]).collect();
        Self { points, ..self.clone() }
    }

    /// The profile rotated by `angle` (rad) about the origin in the sense that
    /// tilts a rail head towards the gauge side (negative y) for positive
    /// angles: `y' = y cos α + z sin α`, `z' = −y sin α + z cos α`. A rail
    /// inclination of 1:40 is `angle = atan(1/40)`; the crown's slope becomes
    /// `dz/dy = −tan α` (lower on the gauge side, matching the wheel cone).
    pub fn rotated(&self, angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        let points = self.points.iter().map(|p| [p[0] * c + p[1] * s, -p[0] * s + p[1] * c]).collect();
        Self { points, ..self.clone() }
    }

    /// The profile shifted by `(dy, dz)`, m.
    pub fn shifted(&self, dy: f64, dz: f64) -> Self {
        let points = self.points.iter().map(|p| [p[0] + dy, p[1] + dz]).collect();
        Self { points, ..self.clone() }
    }

    /// Lateral range `(y_min, y_max)` of the points, m.
    pub fn y_range(&self) -> (f64, f64) {
        self.points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p[0]), hi.max(p[0])))
    }

    /// Extreme `z` and where: `(z_min, y at z_min, z_max, y at z_max)`, m.
    /// For a rail, `z_min` is the top of the head; for a wheel, `z_max` the
    /// flange tip.
    pub fn z_extremes(&self) -> (f64, f64, f64, f64) {
        let mut out = (f64::INFINITY, 0.0, f64::NEG_INFINITY, 0.0);
        for p in &self.points {
            if p[1] < out.0 {
                out.0 = p[1];
                out.1 = p[0];
            }
            if p[1] > out.2 {
                out.2 = p[1];
                out.3 = p[0];
            }
        }
        out
    }

    /// The polyline's `z` at lateral position `y` by linear interpolation on
    /// the longest y-monotonic run (used for reference points such as the
    /// tape circle); `None` outside.
    pub fn z_at(&self, y: f64) -> Option<f64> {
        let pts = monotonic_run(&self.points);
        let i = pts.partition_point(|p| p[0] <= y);
        if i == 0 || i == pts.len() {
            return if pts.last().is_some_and(|p| p[0] == y) { Some(pts[pts.len() - 1][1]) } else { None };
        }
        let (a, b) = (pts[i - 1], pts[i]);
        Some(a[1] + (b[1] - a[1]) * (y - a[0]) / (b[0] - a[0]))
    }

    /// Smooths the profile into the explicit curve used by the contact search.
    pub fn curve(&self, options: &CurveOptions) -> Result<ProfileCurve, ProfileError> {
        ProfileCurve::new(self, options)
    }

    /// Estimates the profile's own cant (inclination, rad, positive towards the
    /// gauge side as in [`Profile::rotated`]) from the symmetry of a rail head:
    /// the mid-points of horizontal chords of an upright symmetric head lie on
    /// its vertical axis. `t(α)`, the least-squares tilt of six chords'
    /// mid-points after rotating the profile by −α, vanishes at the cant: the
    /// zeros on a scan of |α| ≤ 0.1 rad (steps of 0.0025) are refined by
    /// Brent's method and the one whose mid-points lie closest to a single
    /// vertical line is returned. The chords lie 12–27 mm below the top, or
    /// at 35–85 % of the depth both sides reach when that is less than 30 mm,
    /// so short files such as the benchmark's coarse rail (15 mm) work too.
    /// Meaningful for symmetric rail sections (UIC60/60E1, 54E1, 136RE …);
    /// a worn head gives the tilt of its chords' mid-points. `None` if the
    /// profile reaches less than 8 mm below its top on either side.
    pub fn estimate_cant(&self) -> Option<f64> {
        let (ztop, ytop, _, _) = self.z_extremes();
        let side_depth = |dir: f64| self.points.iter().filter(|p| (p[0] - ytop) * dir > 0.0).map(|p| p[1] - ztop).fold(0.0_f64, f64::max);
        let depth = side_depth(-1.0).min(side_depth(1.0));
        if !(depth >= 0.008) {
            return None;
        }
        // Chords 12–27 mm below the top (the head's corners and sides); a
        // shallower file uses 35–85 % of its depth.
        let (d0, d1) = if depth >= 0.03 { (0.012, 0.027) } else { (0.35 * depth, 0.85 * depth) };
        // Tilt and scatter of the chords' mid-points after rotating by −α.
        let measure = |alpha: f64| -> (f64, f64) {
            let prof = self.rotated(-alpha);
            let (ztop, ytop, _, _) = prof.z_extremes();
            let mut pts = [[0.0; 2]; 6];
            for (k, p) in pts.iter_mut().enumerate() {
                let zc = ztop + d0 + (d1 - d0) * k as f64 / 5.0;
                match (crossing(&prof.points, zc, ytop, -1.0), crossing(&prof.points, zc, ytop, 1.0)) {
                    (Some(l), Some(r)) => *p = [0.5 * (l + r), zc],
                    _ => return (f64::NAN, f64::NAN),
                }
            }
            let mz = pts.iter().map(|p| p[1]).sum::<f64>() / 6.0;
            let my = pts.iter().map(|p| p[0]).sum::<f64>() / 6.0;
            let szz: f64 = pts.iter().map(|p| (p[1] - mz).powi(2)).sum();
            let szy: f64 = pts.iter().map(|p| (p[1] - mz) * (p[0] - my)).sum();
            let syy: f64 = pts.iter().map(|p| (p[0] - my).powi(2)).sum();
            // A head rotated by +α leans with its lower points towards the
            // field side: dy/dz = tan α.
            ((szy / szz).atan(), syy)
        };
        let tilt = |alpha: f64| measure(alpha).0;
        // t(α) is smooth and crosses zero at the cant (its slope depends on
        // the chords' depth; other zeros can exist): scan, refine every sign
        // change by Brent's method and keep the zero whose mid-points are
        // closest to one vertical line (a symmetric head: all on its axis).
        let n = 80;
        let grid: Vec<(f64, f64)> = (0..=n).map(|i| -0.1 + 0.2 * i as f64 / n as f64).map(|a| (a, tilt(a))).collect();
        grid.windows(2)
            .filter(|w| w[0].1 * w[1].1 <= 0.0)
            .filter_map(|w| super::numeric::root(tilt, w[0].0, w[1].0, w[0].1, w[1].1, 1e-10))
            .map(|a| (a, measure(a).1))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .map(|(a, _)| a)
    }
}

/// The lateral position where the polyline crosses depth `z` on one side of
/// `y_start` (`dir` −1: gauge side, +1: field side), nearest to `y_start`.
pub(crate) fn crossing(points: &[[f64; 2]], z: f64, y_start: f64, dir: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        if (a[1] - z) * (b[1] - z) > 0.0 || a[1] == b[1] {
            continue;
        }
        let y = a[0] + (b[0] - a[0]) * (z - a[1]) / (b[1] - a[1]);
        if (y - y_start) * dir < 0.0 {
            continue;
        }
        if best.is_none_or(|bb| (y - y_start).abs() < (bb - y_start).abs()) {
            best = Some(y);
        }
    }
    best
}

fn check_param(name: &'static str, value: f64, ok: bool, allowed: &'static str) -> Result<(), ProfileError> {
    if ok { Ok(()) } else { Err(ProfileError::InvalidParameter { name, value, allowed }) }
}

/// The longest run of points with strictly increasing (or, reversed,
/// strictly decreasing) `y`, returned in increasing `y`. Repeated points are
/// dropped; a step of less than 0.1 µm in y (a vertical face) ends a run.
pub(crate) fn monotonic_run(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = Vec::with_capacity(points.len());
    for p in points {
        if !(p[0].is_finite() && p[1].is_finite()) {
            continue;
        }
        if pts.last().is_some_and(|q| (q[0] - p[0]).abs() < 1e-9 && (q[1] - p[1]).abs() < 1e-9) {
            continue;
        }
        pts.push(*p);
    }
    let dir = |i: usize| {
        let d = pts[i][0] - pts[i - 1][0];
        if d.abs() < 1e-7 {
            0
        } else if d > 0.0 {
            1
        } else {
            -1
        }
    };
    let mut best = (0usize, pts.len().min(1)); // [start, end)
    let mut start = 0;
    for i in 1..pts.len() {
        let d = dir(i);
        let same = d != 0 && (i == start + 1 || dir(i - 1) == d);
        if !same {
            start = if d == 0 { i } else { i - 1 };
        }
        if d != 0 && i + 1 - start > best.1 - best.0 {
            best = (start, i + 1);
        }
    }
    let mut run: Vec<[f64; 2]> = pts[best.0..best.1].to_vec();
    if run.len() >= 2 && run[0][0] > run[run.len() - 1][0] {
        run.reverse();
    }
    run
}

/// How a profile is turned into an explicit smooth curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveOptions {
    /// Smoothing parameter λ of the Reinsch spline, m³ (0 interpolates).
    pub smoothing: f64,
    /// Ends of the profile steeper than this angle from the horizontal (rad)
    /// are trimmed: contact never occurs there and an explicit `z(y)` would
    /// be ill-conditioned on near-vertical faces. Default 85°.
    pub max_slope_angle: f64,
}

impl Default for CurveOptions {
    fn default() -> Self {
        Self { smoothing: 0.0, max_slope_angle: 85f64.to_radians() }
    }
}

/// A profile as an explicit C² curve `z(y)` over a lateral range, with
/// allocation-free evaluation of value, slope and curvature.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileCurve {
    /// Wheel or rail.
    pub kind: ProfileKind,
    spline: CubicSpline,
}

impl ProfileCurve {
    /// Builds the curve: longest y-monotonic run, steep ends trimmed, cubic
    /// smoothing spline.
    pub fn new(profile: &Profile, options: &CurveOptions) -> Result<Self, ProfileError> {
        if !(options.smoothing >= 0.0 && options.smoothing.is_finite()) {
            return Err(ProfileError::InvalidParameter { name: "smoothing", value: options.smoothing, allowed: "λ ≥ 0 (m³)" });
        }
        let run = monotonic_run(&profile.points);
        let max_slope = options.max_slope_angle.clamp(0.1, 1.56).tan();
        let steep = |w: &[[f64; 2]]| ((w[1][1] - w[0][1]) / (w[1][0] - w[0][0])).abs() > max_slope;
        let mut lo = 0;
        while lo + 1 < run.len() && steep(&run[lo..lo + 2]) {
            lo += 1;
        }
        let mut hi = run.len();
        while hi >= lo + 2 && steep(&run[hi - 2..hi]) {
            hi -= 1;
        }
        let pts = &run[lo..hi];
        if pts.len() < 4 {
            return Err(ProfileError::TooFewPoints { source_name: profile.name.clone(), count: pts.len() });
        }
        let y: Vec<f64> = pts.iter().map(|p| p[0]).collect();
        let z: Vec<f64> = pts.iter().map(|p| p[1]).collect();
        let spline = CubicSpline::smoothing(&y, &z, options.smoothing)
            .ok_or_else(|| ProfileError::TooFewPoints { source_name: profile.name.clone(), count: pts.len() })?;
        Ok(Self { kind: profile.kind, spline })
    }

    /// Lateral range `[y_lo, y_hi]` of the curve, m.
    pub fn domain(&self) -> (f64, f64) {
        self.spline.domain()
    }

    /// `z`, `dz/dy` and `d²z/dy²` at lateral position `y` (m).
    #[inline]
    pub fn eval(&self, y: f64) -> SplinePoint {
        self.spline.eval(y)
    }

    /// Curvature of the body's surface at `y`, 1/m, positive where the
    /// surface is convex (bulging towards the other body): for a rail `z''`
    /// positive is convex, for a wheel `z''` negative is convex.
    pub fn convex_curvature(&self, y: f64) -> f64 {
        let k = self.eval(y).curvature();
        match self.kind {
            ProfileKind::Rail => k,
            ProfileKind::Wheel => -k,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monotonic_run_skips_vertical_faces_and_reversals() {
        let pts = vec![[-1.0, 2.0], [-1.0, 1.0], [-1.0, 0.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.5, 2.0]];
        assert_eq!(monotonic_run(&pts), vec![[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]);
        let rev: Vec<[f64; 2]> = pts.iter().rev().copied().collect();
        assert_eq!(monotonic_run(&rev), vec![[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]);
        assert!(monotonic_run(&[]).is_empty());
    }
}
