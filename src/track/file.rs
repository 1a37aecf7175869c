//! Track files (TOML) and measured alignment files (CSV or whitespace).
//!
//! A track description is a [`TrackSpec`]. It is read on its own from a file
//! of its own, or as the `[track]` table of a vehicle file (the vehicle layer
//! embeds a `TrackSpec`; [`TrackSpec::read`] accepts either kind of file):
//!
//! ```toml
//! [[section]]
//! kind = "tangent"
//! length = 50.0
//!
//! [[section]]
//! kind = "transition"     # ramps from the section before to the one after
//! length = 20.0
//! shape = "cubic"         # linear (default), cubic, cosine, bloss
//! cant_shape = "linear"   # linear (default), cubic, cosine, bloss, curvature
//!
//! [[section]]
//! kind = "curve"
//! length = 200.0
//! radius = 225.0          # m, positive left, negative right
//! cant = 0.1019           # rad; or cant_mm = 152.6 (on rail_centres, 1.5 m)
//!
//! [irregularity]
//! spectrum = "fra-class-5"  # fra-class-1 … fra-class-6, erri-low, erri-high
//! seed = 1
//! scale = 1.0
//! # wavelength_min = 3.0, wavelength_max = 70.0, length = 2000.0 (period), step
//! # or: file = "y0.csv", interpolation = "linear" | "cubic", offset = 0.0
//! # both: start = 10.0, fade_in = 20.0 (perfect track before `start`)
//! ```
//!
//! Unknown fields are refused, naming the field and the ones allowed.
//! Relative file names are taken from the directory of the file that names
//! them (the `base_dir` of [`super::Track::from_spec`]).
//!
//! # In a vehicle file
//! The same tables under `track`: `[[track.section]]` and
//! `[track.irregularity]`. Such a vehicle runs its track wherever nothing
//! else gives one: `Simulation::new_in` builds it (as if given to
//! `Simulation::set_track`, which replaces it), `railfmu simulate` uses it
//! without `--track` or `--radius`, and its FMU runs it with all `track.*`
//! inputs at 0 — the inputs add to it. `railfmu export --track FILE` puts a
//! track file there (a measured alignment file goes into the FMU's
//! `resources/track/`). Errors name the field below `track`, e.g.
//! `track.section[2].radius` or `track.irregularity.file 'y0.csv'` (see
//! [`TrackSpec::locate`]).
//!
//! ```toml
//! name = "my-coach"
//! # … [parameters], [[wheelset]], [[body]], [[element]] …
//! [[track.section]]
//! kind = "tangent"
//! length = 100.0
//! [[track.section]]
//! kind = "transition"
//! length = 100.0
//! [[track.section]]
//! kind = "curve"
//! length = 2000.0
//! radius = 1000.0
//! cant_mm = 60
//! [track.irregularity]
//! file = "y0.csv"      # relative to the vehicle file's folder
//! ```
//!
//! # Measured alignment files
//! Two columns, s (m) and y0 (m), separated by commas, semicolons, tabs or
//! spaces; `#` starts a comment; blank lines are skipped; a first line that is
//! not numeric is a header. s must increase strictly. Every error names the
//! file, the line and the reason.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::error::TrackError;
use super::irregularity::{Alignment, GeneratedAlignment, Interpolation, Irregularity, MeasuredAlignment, SynthesisOptions};
use super::layout::{CANT_MAX, CantShape, Section, TransitionShape};
use super::spectrum::SpectrumName;

/// Distance between rail centres used to convert `cant_mm`, m (standard gauge).
pub const RAIL_CENTRES: f64 = 1.5;

fn default_rail_centres() -> f64 {
    RAIL_CENTRES
}

fn is_default_rail_centres(v: &f64) -> bool {
    *v == RAIL_CENTRES
}

/// A whole track description: the layout and the irregularity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackSpec {
    /// Distance between rail centres, m, for `cant_mm` (default 1.5).
    #[serde(default = "default_rail_centres", skip_serializing_if = "is_default_rail_centres")]
    pub rail_centres: f64,
    /// The sections in order (`[[section]]`); none for a straight track.
    #[serde(default, rename = "section", skip_serializing_if = "Vec::is_empty")]
    pub sections: Vec<SectionSpec>,
    /// The lateral irregularity; absent for perfect alignment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub irregularity: Option<IrregularitySpec>,
}

impl Default for TrackSpec {
    fn default() -> Self {
        Self { rail_centres: RAIL_CENTRES, sections: Vec::new(), irregularity: None }
    }
}

/// One `[[section]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum SectionSpec {
    /// Straight, level track.
    Tangent {
        /// Length, m.
        length: f64,
    },
    /// A ramp of curvature and cant between its neighbours.
    Transition {
        /// Length, m.
        length: f64,
        /// Curvature shape (default linear).
        #[serde(default)]
        shape: TransitionShape,
        /// Cant shape (default linear).
        #[serde(default)]
        cant_shape: CantShape,
    },
    /// A circular curve.
    Curve {
        /// Length, m.
        length: f64,
        /// Radius, m: positive left, negative right.
        radius: f64,
        /// Cant, rad (positive raises the right rail); default 0.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        cant: Option<f64>,
        /// Cant as the height of the right rail over the left, mm, on
        /// `rail_centres`: φ = asin(h/rail_centres). Instead of `cant`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        cant_mm: Option<f64>,
    },
}

impl SectionSpec {
    /// The section of the layout, checking what only the file can get wrong
    /// (`cant` and `cant_mm` together, a cant in mm higher than the rails are
    /// apart). `index` counts from 1.
    pub fn to_section(&self, index: usize, rail_centres: f64) -> Result<Section, TrackError> {
        Ok(match *self {
            Self::Tangent { length } => Section::Tangent { length },
            Self::Transition { length, shape, cant_shape } => Section::Transition { length, shape, cant_shape },
            Self::Curve { length, radius, cant, cant_mm } => {
                let cant = match (cant, cant_mm) {
                    (Some(_), Some(mm)) => {
                        return Err(TrackError::Section {
                            index,
                            kind: "curve",
                            field: "cant_mm",
                            value: format!("{mm}"),
                            allowed: "either `cant` (rad) or `cant_mm` (mm), not both".into(),
                        });
                    }
                    (Some(c), None) => c,
                    (None, Some(mm)) => {
                        let ratio = mm / 1000.0 / rail_centres;
                        if !(ratio.is_finite() && ratio.abs() <= CANT_MAX.sin()) {
                            return Err(TrackError::Section {
                                index,
                                kind: "curve",
                                field: "cant_mm",
                                value: format!("{mm}"),
                                allowed: format!(
                                    "a cant height in mm within ±{:.0} (a cant of ±{CANT_MAX} rad on rail centres {rail_centres} m)",
                                    CANT_MAX.sin() * rail_centres * 1000.0
                                ),
                            });
                        }
                        ratio.asin()
                    }
                    (None, None) => 0.0,
                };
                Section::Curve { length, radius, cant }
            }
        })
    }

    /// The file form of a layout section (cant in rad).
    pub fn from_section(section: &Section) -> Self {
        match *section {
            Section::Tangent { length } => Self::Tangent { length },
            Section::Transition { length, shape, cant_shape } => Self::Transition { length, shape, cant_shape },
            Section::Curve { length, radius, cant } => Self::Curve { length, radius, cant: Some(cant), cant_mm: None },
        }
    }
}

/// The `[irregularity]` table: exactly one of `spectrum` and `file`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IrregularitySpec {
    /// A published spectrum to synthesise from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spectrum: Option<SpectrumName>,
    /// A measured alignment file (two columns s, y0 in m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<PathBuf>,
    /// Seed of the phases (spectrum; default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Factor on y0 (default 1; e.g. 0.001 for a file in mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
    /// Shortest wavelength synthesised, m (spectrum; default 3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_min: Option<f64>,
    /// Longest wavelength synthesised, m (spectrum; default 70).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_max: Option<f64>,
    /// Period of the synthesised signal, m (spectrum; default 2000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// Grid step of the synthesis, m (spectrum; default wavelength_min/30).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<f64>,
    /// Interpolation of the file's samples (file; default linear).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interpolation: Option<Interpolation>,
    /// Distance of the file's s = 0 along the track, m (file; default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<f64>,
    /// Perfect track before this distance, m (default: irregular everywhere).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
    /// Length of the raised-cosine fade-in after `start`, m (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fade_in: Option<f64>,
}

fn irr(field: &'static str, value: impl std::fmt::Display, allowed: impl Into<String>) -> TrackError {
    TrackError::Irregularity { field, value: value.to_string(), allowed: allowed.into() }
}

fn finite(field: &'static str, v: Option<f64>, default: f64) -> Result<f64, TrackError> {
    let x = v.unwrap_or(default);
    if x.is_finite() { Ok(x) } else { Err(irr(field, x, "a finite number")) }
}

impl IrregularitySpec {
    /// Builds the irregularity, reading a file relative to `base_dir`.
    pub fn build(&self, base_dir: &Path) -> Result<Irregularity, TrackError> {
        let names = || SpectrumName::ALL.iter().map(|n| format!("\"{}\"", n.as_str())).collect::<Vec<_>>().join(", ");
        let source = match (&self.spectrum, &self.file) {
            (Some(_), Some(f)) => {
                return Err(irr("file", format!("{:?}", f.display().to_string()), "either `spectrum` or `file`, not both"));
            }
            (None, None) => return Err(irr("spectrum", "(absent)", format!("one of `spectrum` ({}) or `file`", names()))),
            (Some(name), None) => {
                for (field, given) in [("interpolation", self.interpolation.is_some()), ("offset", self.offset.is_some())] {
                    if given {
                        return Err(irr(field, "(given)", "only with `file`, not with `spectrum`"));
                    }
                }
                let d = SynthesisOptions::default();
                let options = SynthesisOptions {
                    wavelength_min: finite("wavelength_min", self.wavelength_min, d.wavelength_min)?,
                    wavelength_max: finite("wavelength_max", self.wavelength_max, d.wavelength_max)?,
                    period: finite("length", self.length, d.period)?,
                    step: self.step,
                };
                Alignment::Generated(GeneratedAlignment::new(&name.spectrum(), self.seed.unwrap_or(1), &options)?)
            }
            (None, Some(file)) => {
                for (field, given) in [
                    ("seed", self.seed.is_some()),
                    ("wavelength_min", self.wavelength_min.is_some()),
                    ("wavelength_max", self.wavelength_max.is_some()),
                    ("length", self.length.is_some()),
                    ("step", self.step.is_some()),
                ] {
                    if given {
                        return Err(irr(field, "(given)", "only with `spectrum`, not with `file`"));
                    }
                }
                let path = if file.is_absolute() { file.clone() } else { base_dir.join(file) };
                let points = read_alignment(&path)?;
                let m = MeasuredAlignment::new(&points, self.interpolation.unwrap_or_default())
                    .map_err(|reason| TrackError::AlignmentFile { path: path.clone(), line: 0, reason })?;
                Alignment::Measured(m)
            }
        };
        let scale = finite("scale", self.scale, 1.0)?;
        let offset = finite("offset", self.offset, 0.0)?;
        let fade_in = finite("fade_in", self.fade_in, 0.0)?;
        if fade_in < 0.0 {
            return Err(irr("fade_in", fade_in, "a length in m, zero or positive"));
        }
        if self.fade_in.is_some() && self.start.is_none() {
            return Err(irr("fade_in", fade_in, "only together with `start`"));
        }
        let mut out = Irregularity::new(source).with_scale(scale).with_offset(offset);
        if let Some(start) = self.start {
            if !start.is_finite() {
                return Err(irr("start", start, "a finite distance in m"));
            }
            out = out.with_start(start, fade_in);
        }
        Ok(out)
    }
}

impl TrackSpec {
    /// Parses a description from TOML text: either a track file (top-level
    /// `[[section]]` and `[irregularity]`) or a file with a `[track]` table
    /// (a vehicle file), of which only `[track]` is read. `path` only names
    /// the source in errors.
    pub fn from_toml_str(text: &str, path: &Path) -> Result<Self, TrackError> {
        let syntax = |message: String| TrackError::Syntax { path: path.to_path_buf(), message };
        let limit = crate::limits::MAX_TRACK_FILE_BYTES;
        if text.len() as u64 > limit {
            return Err(syntax(format!(
                "the text has {} bytes, more than the limit of {limit} bytes for a track file (limits::MAX_TRACK_FILE_BYTES)",
                text.len()
            )));
        }
        let table: toml::Table = toml::from_str(text).map_err(|e| syntax(e.to_string()))?;
        match table.get("track") {
            Some(toml::Value::Table(t)) => t.clone().try_into().map_err(|e: toml::de::Error| syntax(format!("in [track]: {e}"))),
            Some(_) => Err(syntax("`track` must be a table".into())),
            None => toml::from_str(text).map_err(|e: toml::de::Error| syntax(e.to_string())),
        }
    }

    /// Reads a description from a file (see [`Self::from_toml_str`]).
    /// The file is at most [`crate::limits::MAX_TRACK_FILE_BYTES`], checked
    /// before it is read.
    pub fn read(path: &Path) -> Result<Self, TrackError> {
        let text = read_bounded(path, crate::limits::MAX_TRACK_FILE_BYTES, "a track file (limits::MAX_TRACK_FILE_BYTES)")?;
        Self::from_toml_str(&text, path)
    }

    /// The measured alignment file the description names, as written.
    pub fn alignment_file(&self) -> Option<&Path> {
        self.irregularity.as_ref()?.file.as_deref()
    }

    /// The field of this description `error` is about, as a path below the
    /// table `table` the description is held in (`track` for the `[track]`
    /// of a vehicle file: `track.section[2].radius`, `track.irregularity.file
    /// 'y0.csv'`), and what is wrong (see [`TrackError::locate`]).
    pub fn locate(&self, error: &TrackError, table: &str) -> (String, String) {
        let (field, message) = error.locate(self.alignment_file());
        match (table.is_empty(), field.is_empty()) {
            (true, _) => (field, message),
            (false, true) => (table.to_string(), message),
            (false, false) => (format!("{table}.{field}"), message),
        }
    }

    /// The description as a standalone track file.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a track description always serialises")
    }

    /// The layout sections, checked for what only the file can get wrong.
    pub fn layout_sections(&self) -> Result<Vec<Section>, TrackError> {
        if let Err(m) = crate::limits::check_count(self.sections.len(), crate::limits::MAX_TRACK_SECTIONS, "MAX_TRACK_SECTIONS") {
            return Err(TrackError::Field { field: "section", value: format!("{}", self.sections.len()), allowed: m });
        }
        if !(self.rail_centres.is_finite() && self.rail_centres > 0.0) {
            return Err(TrackError::Field {
                field: "rail_centres",
                value: format!("{}", self.rail_centres),
                allowed: "a positive distance in m".into(),
            });
        }
        self.sections.iter().enumerate().map(|(i, s)| s.to_section(i + 1, self.rail_centres)).collect()
    }
}

/// Reads a text file of at most `limit` bytes (checked before it is read);
/// a larger file is an I/O error that names the limit.
fn read_bounded(path: &Path, limit: u64, what: &'static str) -> Result<String, TrackError> {
    crate::limits::read_text(path, limit, what).map_err(|e| {
        let source = match e {
            crate::limits::ReadError::Io(source) => source,
            too_large => std::io::Error::new(std::io::ErrorKind::InvalidData, too_large.to_string()),
        };
        TrackError::Io { path: path.to_path_buf(), source }
    })
}

/// Reads a measured alignment file: two columns s and y0 (m); at most
/// [`crate::limits::MAX_ALIGNMENT_FILE_BYTES`] (checked before it is read)
/// and [`crate::limits::MAX_ALIGNMENT_SAMPLES`] samples.
pub fn read_alignment(path: &Path) -> Result<Vec<(f64, f64)>, TrackError> {
    let text = read_bounded(path, crate::limits::MAX_ALIGNMENT_FILE_BYTES, "an alignment file (limits::MAX_ALIGNMENT_FILE_BYTES)")?;
    parse_alignment(&text, path)
}

/// Parses the text of a measured alignment file; `path` names it in errors.
pub fn parse_alignment(text: &str, path: &Path) -> Result<Vec<(f64, f64)>, TrackError> {
    let err = |line: usize, reason: String| TrackError::AlignmentFile { path: path.to_path_buf(), line, reason };
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut seen_data_line = false;
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let content = raw.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let fields: Vec<&str> = content.split(|c: char| c == ',' || c == ';' || c.is_whitespace()).filter(|f| !f.is_empty()).collect();
        let first_line = !seen_data_line;
        seen_data_line = true;
        let numbers: Vec<Option<f64>> = fields.iter().map(|f| f.parse::<f64>().ok()).collect();
        if first_line && points.is_empty() && numbers.iter().all(Option::is_none) {
            continue; // header
        }
        if fields.len() != 2 {
            return Err(err(line_no, format!("expected 2 columns (s, y0 in m), found {}: {content:?}", fields.len())));
        }
        let mut vals = [0.0; 2];
        for (k, (f, v)) in fields.iter().zip(&numbers).enumerate() {
            let name = if k == 0 { "s" } else { "y0" };
            match v {
                Some(x) if x.is_finite() => vals[k] = *x,
                Some(x) => return Err(err(line_no, format!("{name} = {x} is not finite"))),
                None => return Err(err(line_no, format!("{name} = {f:?} is not a number"))),
            }
        }
        if let Err(m) = crate::limits::check_count(points.len() + 1, crate::limits::MAX_ALIGNMENT_SAMPLES, "MAX_ALIGNMENT_SAMPLES") {
            return Err(err(line_no, format!("too many samples: {m}")));
        }
        if let Some(&(prev, _)) = points.last() {
            if vals[0] <= prev {
                return Err(err(line_no, format!("s = {} does not increase (previous s = {prev})", vals[0])));
            }
        }
        points.push((vals[0], vals[1]));
    }
    if points.len() < 2 {
        return Err(err(0, format!("at least two samples (s, y0) are needed, found {}", points.len())));
    }
    Ok(points)
}
