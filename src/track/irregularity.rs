//! Lateral alignment y0(s) of the track centreline: measured (from a file) or
//! generated from a published spectrum with a seed.
//!
//! # Generated alignment
//! [`GeneratedAlignment`] synthesises a sum of cosines with random phases
//! (Rice's method, as Shinozuka's spectral representation):
//!
//! ```text
//!   y0(s) = Σₖ aₖ · cos(Ωₖ·s + φₖ),   aₖ = sqrt(2 · ∫_binₖ S(Ω) dΩ)
//! ```
//!
//! on the harmonic grid Ωₖ = k·2π/P of a period P (default 2000 m), for the k
//! whose bins [Ωₖ ∓ π/P] meet the band 2π/λmax … 2π/λmin (default 3–70 m),
//! each bin clipped to the band and its density integrated exactly. Because
//! the grid is harmonic, the signal is exactly periodic with period P, its
//! mean over a period is zero and its variance over a period equals
//! Σ aₖ²/2 = ∫ S dΩ over the band, whatever the phases. The phases φₖ are
//! drawn, in order of k, from a [`SplitMix64`] generator seeded with the
//! seed, so a seed gives the same signal on every platform (up to the last
//! bit of the platform's `cos`/`sin`).
//!
//! The sum is evaluated once, at construction, on a fine grid of step h
//! (default λmin/30) together with its exact slope; [`GeneratedAlignment::eval`]
//! then interpolates with cubic Hermite polynomials, so y0 and its slope are
//! continuous and a query costs a handful of operations (relative error about
//! (Ωh)⁴/384, 5e-6 at the shortest wavelength for the default step). Beyond
//! the period the signal repeats.
//!
//! # Measured alignment
//! [`MeasuredAlignment`] interpolates samples (s, y0) linearly or by a natural
//! cubic spline; before the first and after the last sample y0 keeps the end
//! value. A query is a binary search plus a few operations.

use serde::{Deserialize, Serialize};

use super::error::TrackError;
use super::spectrum::Spectrum;

/// The SplitMix64 generator (G.L. Steele, D. Lea, C.H. Flood, "Fast
/// splittable pseudorandom number generators", OOPSLA 2014; the constants of
/// S. Vigna's reference implementation `splitmix64.c`). 64 bits of state,
/// period 2⁶⁴, the same sequence on every platform.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator started from `seed`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in [0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// One cosine of a generated alignment: a·cos(Ω·s + φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// Spatial angular frequency Ω, rad/m.
    pub wavenumber: f64,
    /// Amplitude a, m.
    pub amplitude: f64,
    /// Phase φ, rad.
    pub phase: f64,
}

/// Band, period and grid of a synthesis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SynthesisOptions {
    /// Shortest wavelength, m (default 3).
    pub wavelength_min: f64,
    /// Longest wavelength, m (default 70).
    pub wavelength_max: f64,
    /// Period P of the signal, m (default 2000): the frequency spacing is 2π/P.
    pub period: f64,
    /// Step of the evaluation grid, m; None for λmin/30.
    pub step: Option<f64>,
}

impl Default for SynthesisOptions {
    fn default() -> Self {
        Self { wavelength_min: 3.0, wavelength_max: 70.0, period: 2000.0, step: None }
    }
}

/// Most grid points a synthesis may use (memory 16 bytes each).
pub const MAX_GRID_POINTS: usize = 20_000_000;

fn bad(field: &'static str, value: f64, allowed: &str) -> TrackError {
    TrackError::Irregularity { field, value: format!("{value}"), allowed: allowed.to_string() }
}

/// Alignment synthesised from a spectrum (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedAlignment {
    spectrum: Spectrum,
    seed: u64,
    options: SynthesisOptions,
    components: Vec<Component>,
    step: f64,
    inv_step: f64,
    /// y0 and dy0/ds on the grid s = i·step, i = 0..n (periodic).
    y: Vec<f64>,
    dy: Vec<f64>,
}

impl GeneratedAlignment {
    /// Synthesises a realisation of `spectrum` with `seed`.
    ///
    /// Errors (naming the field as in track files): wavelengths not positive
    /// and increasing, a period shorter than twice the longest wavelength, a
    /// step larger than an eighth of the shortest wavelength, or a grid larger
    /// than [`MAX_GRID_POINTS`].
    pub fn new(spectrum: &Spectrum, seed: u64, options: &SynthesisOptions) -> Result<Self, TrackError> {
        use std::f64::consts::TAU;
        let o = *options;
        if !(o.wavelength_min.is_finite() && o.wavelength_min > 0.0) {
            return Err(bad("wavelength_min", o.wavelength_min, "a positive wavelength in m"));
        }
        if !(o.wavelength_max.is_finite() && o.wavelength_max > o.wavelength_min) {
            return Err(bad(
                "wavelength_max",
                o.wavelength_max,
                &format!("a wavelength in m longer than wavelength_min = {}", o.wavelength_min),
            ));
        }
        if !(o.period.is_finite() && o.period >= 2.0 * o.wavelength_max) {
            return Err(bad("length", o.period, &format!("a period in m of at least twice wavelength_max, {}", 2.0 * o.wavelength_max)));
        }
        let step_wanted = o.step.unwrap_or(o.wavelength_min / 30.0);
        if !(step_wanted.is_finite() && step_wanted > 0.0 && step_wanted <= o.wavelength_min / 8.0) {
            return Err(bad(
                "step",
                step_wanted,
                &format!("a grid step in m, positive and at most wavelength_min/8 = {}", o.wavelength_min / 8.0),
            ));
        }
        let n_f = (o.period / step_wanted).ceil();
        if n_f > MAX_GRID_POINTS as f64 {
            return Err(bad(
                "step",
                step_wanted,
                &format!("a step giving at most {MAX_GRID_POINTS} grid points over the period {} m", o.period),
            ));
        }
        let n = n_f as usize;
        let step = o.period / n as f64;

        // Harmonic bins clipped to the band.
        let d_omega = TAU / o.period;
        let (lo, hi) = (TAU / o.wavelength_max, TAU / o.wavelength_min);
        let k_first = ((lo / d_omega + 0.5).floor() as usize).max(1);
        let k_last = (hi / d_omega + 0.5).floor() as usize;
        let mut rng = SplitMix64::new(seed);
        let mut components = Vec::with_capacity(k_last.saturating_sub(k_first) + 1);
        for k in k_first..=k_last {
            let centre = k as f64 * d_omega;
            let a = (centre - d_omega / 2.0).max(lo);
            let b = (centre + d_omega / 2.0).min(hi);
            let phase = TAU * rng.next_f64();
            if b <= a {
                continue;
            }
            let power = spectrum.variance(a, b).max(0.0);
            components.push(Component { wavenumber: centre, amplitude: (2.0 * power).sqrt(), phase });
        }

        // Evaluate on the grid: Ωₖ·sᵢ = 2π·(k·i mod n)/n exactly, from a table.
        let (mut cos_t, mut sin_t) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for m in 0..n {
            let (s, c) = (TAU * m as f64 / n as f64).sin_cos();
            cos_t.push(c);
            sin_t.push(s);
        }
        // Per cosine: k, a·cosφ, a·sinφ, Ω and the rotation e^{iΩh} = e^{i2πk/n}.
        // (Ωₖ = k·dΩ exactly, so the rounding recovers k; k < n since step ≤ λmin/8.)
        let waves: Vec<[f64; 6]> = components
            .iter()
            .map(|c| {
                let k = (c.wavenumber / d_omega).round() as usize % n;
                let (sp, cp) = c.phase.sin_cos();
                [k as f64, c.amplitude * cp, c.amplitude * sp, c.wavenumber, cos_t[k], sin_t[k]]
            })
            .collect();
        // Blocks of samples small enough to stay in cache; in each, every
        // cosine z = a·e^{i(Ωs + φ)} starts exactly from the table and is
        // advanced by its rotation (rounding grows by about 1e-16 a step, so
        // stays below 1e-13 of a); four cosines at a time for the pipelines.
        const BLOCK: usize = 256;
        let (mut y, mut dy) = (vec![0.0; n], vec![0.0; n]);
        for (b, (yb, dyb)) in y.chunks_mut(BLOCK).zip(dy.chunks_mut(BLOCK)).enumerate() {
            let i0 = (b * BLOCK) as u64;
            for group in waves.chunks(4) {
                let (mut zr, mut zi, mut rc, mut rs, mut w) = ([0.0; 4], [0.0; 4], [1.0; 4], [0.0; 4], [0.0; 4]);
                for (j, &[k, ac, as_, wj, c, s]) in group.iter().enumerate() {
                    let m = ((k as u64 * i0) % n as u64) as usize;
                    let (ct, st) = (cos_t[m], sin_t[m]);
                    // a·cos(θ + φ) = a·cosφ·cosθ − a·sinφ·sinθ, and the sine alike.
                    (zr[j], zi[j], rc[j], rs[j], w[j]) = (ac * ct - as_ * st, ac * st + as_ * ct, c, s, wj);
                }
                for (yi, dyi) in yb.iter_mut().zip(dyb.iter_mut()) {
                    let (mut sy, mut sd) = (0.0, 0.0);
                    for j in 0..4 {
                        sy += zr[j];
                        sd += w[j] * zi[j];
                        (zr[j], zi[j]) = (zr[j] * rc[j] - zi[j] * rs[j], zr[j] * rs[j] + zi[j] * rc[j]);
                    }
                    *yi += sy;
                    *dyi -= sd;
                }
            }
        }
        Ok(Self { spectrum: *spectrum, seed, options: o, components, step, inv_step: 1.0 / step, y, dy })
    }

    /// y0 (m) and dy0/ds at `s` m, by cubic Hermite interpolation of the grid.
    #[inline]
    pub fn eval(&self, s: f64) -> (f64, f64) {
        let n = self.y.len();
        if n == 0 {
            return (0.0, 0.0);
        }
        let x = s.rem_euclid(self.options.period) * self.inv_step;
        let i_f = x.floor();
        let i = if i_f >= 0.0 { (i_f as usize).min(n - 1) } else { 0 };
        let t = (x - i as f64).clamp(0.0, 1.0);
        let j = if i + 1 == n { 0 } else { i + 1 };
        let h = self.step;
        let (y0, y1, m0, m1) = (self.y[i], self.y[j], self.dy[i] * h, self.dy[j] * h);
        let t2 = t * t;
        let t3 = t2 * t;
        let value = (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * m0 + (3.0 * t2 - 2.0 * t3) * y1 + (t3 - t2) * m1;
        let slope = ((6.0 * t2 - 6.0 * t) * (y0 - y1) + (3.0 * t2 - 4.0 * t + 1.0) * m0 + (3.0 * t2 - 2.0 * t) * m1) * self.inv_step;
        (value, slope)
    }

    /// y0 and dy0/ds at `s` by summing every cosine: exact but O(number of
    /// components); for checks, not for the right-hand side.
    pub fn exact(&self, s: f64) -> (f64, f64) {
        let s = s.rem_euclid(self.options.period);
        self.components.iter().fold((0.0, 0.0), |(y, dy), c| {
            let (sn, cs) = (c.wavenumber * s + c.phase).sin_cos();
            (y + c.amplitude * cs, dy - c.amplitude * c.wavenumber * sn)
        })
    }

    /// The cosines of the sum.
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// Variance of the signal over a period, Σ aₖ²/2, m².
    pub fn variance(&self) -> f64 {
        self.components.iter().map(|c| c.amplitude * c.amplitude / 2.0).sum()
    }

    /// The spectrum it realises.
    pub fn spectrum(&self) -> &Spectrum {
        &self.spectrum
    }

    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Band, period and step as asked.
    pub fn options(&self) -> &SynthesisOptions {
        &self.options
    }

    /// Period of the signal, m.
    pub fn period(&self) -> f64 {
        self.options.period
    }

    /// Step of the evaluation grid actually used (the period divided into a
    /// whole number of steps), m.
    pub fn step(&self) -> f64 {
        self.step
    }
}

/// Interpolation of measured samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    /// Straight lines between samples (slope piecewise constant).
    #[default]
    Linear,
    /// Natural cubic spline (slope continuous).
    Cubic,
}

/// Alignment interpolated from samples (s, y0).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredAlignment {
    s: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the samples (cubic only).
    m2: Vec<f64>,
    interpolation: Interpolation,
}

impl MeasuredAlignment {
    /// From samples with strictly increasing, finite s and finite y0 (at
    /// least two). The error says which sample (counted from 1) is wrong.
    pub fn new(points: &[(f64, f64)], interpolation: Interpolation) -> Result<Self, String> {
        if points.len() < 2 {
            return Err(format!("at least two samples (s, y0) are needed, found {}", points.len()));
        }
        for (i, &(s, y)) in points.iter().enumerate() {
            if !(s.is_finite() && y.is_finite()) {
                return Err(format!("sample {}: s = {s}, y0 = {y} must be finite", i + 1));
            }
            if i > 0 && s <= points[i - 1].0 {
                return Err(format!("sample {}: s = {s} does not increase (previous s = {})", i + 1, points[i - 1].0));
            }
        }
        let s: Vec<f64> = points.iter().map(|p| p.0).collect();
        let y: Vec<f64> = points.iter().map(|p| p.1).collect();
        let m2 = match interpolation {
            Interpolation::Linear => Vec::new(),
            Interpolation::Cubic => natural_spline(&s, &y),
        };
        Ok(Self { s, y, m2, interpolation })
    }

    /// y0 (m) and dy0/ds at `s` m; the end values (slope 0) outside the samples.
    #[inline]
    pub fn eval(&self, s: f64) -> (f64, f64) {
        let n = self.s.len();
        if s.is_nan() || s <= self.s[0] {
            return (self.y[0], 0.0);
        }
        if s >= self.s[n - 1] {
            return (self.y[n - 1], 0.0);
        }
        let i = (self.s.partition_point(|&x| x <= s) - 1).min(n - 2);
        let (x0, x1, y0, y1) = (self.s[i], self.s[i + 1], self.y[i], self.y[i + 1]);
        let h = x1 - x0;
        match self.interpolation {
            Interpolation::Linear => {
                let slope = (y1 - y0) / h;
                (y0 + slope * (s - x0), slope)
            }
            Interpolation::Cubic => {
                let (m0, m1) = (self.m2[i], self.m2[i + 1]);
                let (a, b) = ((x1 - s) / h, (s - x0) / h);
                let value = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
                let slope = (y1 - y0) / h + (-(3.0 * a * a - 1.0) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
                (value, slope)
            }
        }
    }

    /// The samples (s, y0).
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.s.iter().copied().zip(self.y.iter().copied())
    }

    /// The interpolation.
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }
}

/// Second derivatives of the natural cubic spline through (s, y).
fn natural_spline(s: &[f64], y: &[f64]) -> Vec<f64> {
    let n = s.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    // Thomas algorithm on the interior equations
    // h[i-1]·M[i-1] + 2(h[i-1]+h[i])·M[i] + h[i]·M[i+1] = 6·(Δ[i] − Δ[i-1]).
    let mut c_prime = vec![0.0; n];
    let mut d_prime = vec![0.0; n];
    for i in 1..n - 1 {
        let (h0, h1) = (s[i] - s[i - 1], s[i + 1] - s[i]);
        let rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        let diag = 2.0 * (h0 + h1) - h0 * c_prime[i - 1];
        c_prime[i] = h1 / diag;
        d_prime[i] = (rhs - h0 * d_prime[i - 1]) / diag;
    }
    for i in (1..n - 1).rev() {
        m[i] = d_prime[i] - c_prime[i] * m[i + 1];
    }
    m
}

/// Where an alignment comes from.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Alignment {
    /// Perfect alignment: y0 = 0.
    #[default]
    None,
    /// Interpolated from samples.
    Measured(MeasuredAlignment),
    /// Synthesised from a spectrum.
    Generated(GeneratedAlignment),
}

/// The lateral irregularity of a track: an alignment source with a scale, a
/// shift of the measured samples and an optional start with a smooth fade-in.
#[derive(Debug, Clone, PartialEq)]
pub struct Irregularity {
    source: Alignment,
    scale: f64,
    offset: f64,
    start: f64,
    fade_in: f64,
}

impl Default for Irregularity {
    fn default() -> Self {
        Self::none()
    }
}

impl Irregularity {
    /// No irregularity.
    pub fn none() -> Self {
        Self { source: Alignment::None, scale: 1.0, offset: 0.0, start: f64::NEG_INFINITY, fade_in: 0.0 }
    }

    /// From an alignment source, scale 1, everywhere.
    pub fn new(source: Alignment) -> Self {
        Self { source, ..Self::none() }
    }

    /// Multiplies y0 by `scale` (a density by scale²).
    pub fn with_scale(mut self, scale: f64) -> Self {
        self.scale = scale;
        self
    }

    /// Shifts the source along the track: y0(s) = source(s − offset).
    pub fn with_offset(mut self, offset: f64) -> Self {
        self.offset = offset;
        self
    }

    /// y0 = 0 before `start` m, then a raised-cosine fade-in over `fade_in` m
    /// (0 for a step), so that a vehicle starts on perfect track.
    pub fn with_start(mut self, start: f64, fade_in: f64) -> Self {
        self.start = start;
        self.fade_in = fade_in.max(0.0);
        self
    }

    /// The source.
    pub fn source(&self) -> &Alignment {
        &self.source
    }

    /// The scale.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// y0 (m) and dy0/ds at `s` m.
    #[inline]
    pub fn eval(&self, s: f64) -> (f64, f64) {
        if s < self.start {
            return (0.0, 0.0);
        }
        let x = s - self.offset;
        let (y, dy) = match &self.source {
            Alignment::None => return (0.0, 0.0),
            Alignment::Measured(m) => m.eval(x),
            Alignment::Generated(g) => g.eval(x),
        };
        let (y, dy) = (self.scale * y, self.scale * dy);
        let into = s - self.start;
        if self.fade_in > 0.0 && into < self.fade_in {
            use std::f64::consts::PI;
            let (sn, cs) = (PI * into / self.fade_in).sin_cos();
            let (w, dw) = (0.5 * (1.0 - cs), 0.5 * PI * sn / self.fade_in);
            (w * y, w * dy + dw * y)
        } else {
            (y, dy)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spline_reproduces_a_cubic_interior() {
        // A natural spline through a straight line is the line.
        let pts: Vec<(f64, f64)> = (0..6).map(|i| (i as f64 * 1.5, 2.0 - 0.3 * i as f64 * 1.5)).collect();
        let m = MeasuredAlignment::new(&pts, Interpolation::Cubic).unwrap();
        let (y, dy) = m.eval(3.7);
        assert!((y - (2.0 - 0.3 * 3.7)).abs() < 1e-12 && (dy + 0.3).abs() < 1e-12);
    }
}
