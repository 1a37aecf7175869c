//! Track geometry as functions of the distance s along the track: curvature,
//! cant and the lateral irregularity of the centreline (docs/EQUATIONS.md §5).
//!
//! This layer knows nothing of vehicles, dynamics or FMI; the dynamics layer
//! asks it, in its right-hand side, for the track under each wheelset with
//! [`Track::at`], which is cheap and does not allocate.
//!
//! Conventions (those of the project): SI units (m, rad, 1/m); curvature
//! positive for a curve towards +y (left); cant positive raising the right
//! rail, so a left-hand curve has positive cant; s in m from the start of the
//! track; small angles throughout (the plan's x and the distance s are the
//! same to the order the dynamics uses).
//!
//! | room | owns |
//! |---|---|
//! | [`layout`] | sections (tangent, transition, curve), κ(s), cant φ(s), heading, lateral offset, curve figures |
//! | [`irregularity`] | lateral alignment y0(s): measured (interpolated) or generated (sum of cosines, seeded) |
//! | [`spectrum`] | the FRA class 1–6 and ERRI B176 alignment densities, with sources |
//! | [`file`](mod@file) | the TOML description ([`TrackSpec`]) and measured alignment files |
//!
//! # Example
//! The book's curve entry (Wickens §7.6): a 225 m curve reached through a
//! 20 m cubic-parabola transition, canted for zero cant deficiency at 15 m/s,
//! with FRA class 5 alignment:
//!
//! ```
//! use railfmu::track::{Track, TrackSpec, TransitionShape, balance_cant};
//! use std::path::Path;
//!
//! let cant = balance_cant(15.0, 225.0); // 0.1019 rad
//! let track = Track::curve_entry(50.0, 20.0, 225.0, cant, TransitionShape::Cubic).unwrap();
//! let p = track.at(60.0); // half-way along the transition
//! assert!((p.curvature - 0.5 / 225.0).abs() < 1e-5);
//! assert!(p.curvature_rate > 0.0);
//! let curve = track.curves()[0];
//! assert!((curve.balance_speed.unwrap() - 15.0).abs() < 1e-9);
//! assert!(track.cant_deficiency(15.0)[0].abs() < 1e-12);
//!
//! // The same from a track file, with an irregularity:
//! let spec = TrackSpec::from_toml_str(r#"
//!     [[section]]
//!     kind = "tangent"
//!     length = 50
//!     [[section]]
//!     kind = "transition"
//!     length = 20
//!     shape = "cubic"
//!     cant_shape = "curvature"
//!     [[section]]
//!     kind = "curve"
//!     length = 200
//!     radius = 225
//!     cant = 0.10194
//!     [irregularity]
//!     spectrum = "fra-class-5"
//!     seed = 1
//! "#, Path::new("<example>")).unwrap();
//! let track = Track::from_spec(&spec, Path::new(".")).unwrap();
//! let p = track.at(123.4);
//! assert!(p.y0.abs() < 0.05 && p.y0_slope.is_finite());
//! ```

pub mod error;
pub mod file;
pub mod irregularity;
pub mod layout;
pub mod spectrum;

use std::path::Path;

pub use error::TrackError;
pub use file::{IrregularitySpec, SectionSpec, TrackSpec};
pub use irregularity::{Alignment, GeneratedAlignment, Interpolation, Irregularity, MeasuredAlignment, SynthesisOptions};
pub use layout::{CantShape, CurveInfo, Layout, Section, TransitionShape, balance_cant, balance_speed};
pub use spectrum::{Spectrum, SpectrumName};

/// Gravitational acceleration used for cant deficiency and balance speed, m/s²
/// (docs/EQUATIONS.md §5).
pub const G: f64 = 9.81;

/// The track at one distance: what the right-hand side needs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrackPoint {
    /// Curvature κ, 1/m (positive left).
    pub curvature: f64,
    /// dκ/ds, 1/m².
    pub curvature_rate: f64,
    /// Cant φ, rad (positive raising the right rail).
    pub cant: f64,
    /// dφ/ds, rad/m.
    pub cant_rate: f64,
    /// Lateral alignment y0 of the centreline, m (positive towards +y).
    pub y0: f64,
    /// dy0/ds.
    pub y0_slope: f64,
}

/// A track: layout and lateral irregularity.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Track {
    layout: Layout,
    irregularity: Irregularity,
}

impl Track {
    /// From a layout and an irregularity.
    pub fn new(layout: Layout, irregularity: Irregularity) -> Self {
        Self { layout, irregularity }
    }

    /// Straight, level, perfectly aligned track.
    pub fn straight() -> Self {
        Self::default()
    }

    /// From sections, without irregularity (errors as [`Layout::new`]).
    pub fn from_sections(sections: &[Section]) -> Result<Self, TrackError> {
        Ok(Self::new(Layout::new(sections)?, Irregularity::none()))
    }

    /// The same layout with another irregularity.
    pub fn with_irregularity(mut self, irregularity: Irregularity) -> Self {
        self.irregularity = irregularity;
        self
    }

    /// From a description; relative file names are taken from `base_dir`
    /// (the directory of the file the description came from).
    pub fn from_spec(spec: &TrackSpec, base_dir: &Path) -> Result<Self, TrackError> {
        let layout = Layout::new(&spec.layout_sections()?)?;
        let irregularity = match &spec.irregularity {
            Some(i) => i.build(base_dir)?,
            None => Irregularity::none(),
        };
        Ok(Self::new(layout, irregularity))
    }

    /// Reads a track file, or the `[track]` table of a vehicle file.
    pub fn from_file(path: &Path) -> Result<Self, TrackError> {
        let spec = TrackSpec::read(path)?;
        Self::from_spec(&spec, path.parent().unwrap_or(Path::new(".")))
    }

    /// The book's standard case (Wickens §6.6, §7.6, §8.5): a `tangent` m
    /// tangent, a `transition` m transition of `shape` and a curve of `radius`
    /// m (positive left) with `cant` rad, given a nominal length of 1000 m
    /// (it continues beyond); a `tangent` of 0 leaves the tangent out, and
    /// lengths and radius are checked as by [`Layout::new`]. The cant follows the curvature's shape along the
    /// transition, so a balanced cant ([`balance_cant`]) gives zero cant
    /// deficiency throughout, as in the book. For the book's numbers:
    /// `Track::curve_entry(t, 20.0, 225.0, balance_cant(15.0, 225.0), TransitionShape::Cubic)`.
    pub fn curve_entry(tangent: f64, transition: f64, radius: f64, cant: f64, shape: TransitionShape) -> Result<Self, TrackError> {
        let mut sections = Vec::with_capacity(3);
        if tangent != 0.0 {
            sections.push(Section::tangent(tangent));
        }
        sections.push(Section::Transition { length: transition, shape, cant_shape: CantShape::Curvature });
        sections.push(Section::curve(1000.0, radius, cant));
        Self::from_sections(&sections)
    }

    /// The track at distance `s` m: curvature, cant, alignment and their
    /// rates. A binary search over the sections (and over the samples of a
    /// measured alignment) plus a few dozen floating-point operations; no
    /// allocation. Finite for every finite s. Before s = 0 the state at s = 0
    /// continues; beyond the end the last section continues.
    #[inline]
    pub fn at(&self, s: f64) -> TrackPoint {
        let p = self.layout.at(s);
        let (y0, y0_slope) = self.irregularity.eval(s);
        TrackPoint { curvature: p.curvature, curvature_rate: p.curvature_rate, cant: p.cant, cant_rate: p.cant_rate, y0, y0_slope }
    }

    /// The circular curves, with their balance speeds.
    pub fn curves(&self) -> Vec<CurveInfo> {
        self.layout.curves()
    }

    /// Cant deficiency (m/s², positive for deficiency, negative for excess) of
    /// each curve, in the order of [`Self::curves`], at `speed` m/s.
    pub fn cant_deficiency(&self, speed: f64) -> Vec<f64> {
        self.curves().iter().map(|c| c.cant_deficiency(speed)).collect()
    }

    /// Uncompensated lateral acceleration V²κ(s) − g·φ(s) at distance `s`
    /// and `speed`, m/s², signed in track axes (as `dynamics::curving`).
    pub fn lateral_acceleration_at(&self, s: f64, speed: f64) -> f64 {
        let p = self.layout.at(s);
        speed * speed * p.curvature - G * p.cant
    }

    /// Heading of the design centreline, rad (small angles).
    pub fn heading(&self, s: f64) -> f64 {
        self.layout.heading(s)
    }

    /// Lateral offset of the design centreline from the initial tangent, m:
    /// the double integral of curvature (small angles; the irregularity y0 is
    /// not included).
    pub fn lateral_offset(&self, s: f64) -> f64 {
        self.layout.lateral_offset(s)
    }

    /// Distance at which the layout's last section ends, m.
    pub fn length(&self) -> f64 {
        self.layout.length()
    }

    /// The layout.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The irregularity.
    pub fn irregularity(&self) -> &Irregularity {
        &self.irregularity
    }

    /// The description of this track's layout, as a track file would hold it
    /// (the irregularity, which may come from a file, is not reconstructed).
    pub fn layout_spec(&self) -> TrackSpec {
        TrackSpec { sections: self.layout.sections().iter().map(SectionSpec::from_section).collect(), ..TrackSpec::default() }
    }
}
