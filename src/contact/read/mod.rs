//! Profile readers: SIMPACK `.prw`/`.prr`, MiniProf `.ban`, two-column CSV.
//!
//! Every reader returns points in profile coordinates and metres (see
//! [`crate::contact::profile`]); bad files give a [`ProfileError`] naming the
//! file, the line and the reason.
//!
//! ```no_run
//! use railfmu::contact::read;
//! let wheel = read::read_profile("MBench_S1002_v3.prw".as_ref(), None).unwrap();
//! ```

mod csv;
mod miniprof;
mod simpack;

pub use csv::parse_csv;
pub use miniprof::parse_miniprof;
pub use simpack::parse_simpack;

use super::error::ProfileError;
use super::profile::{Profile, ProfileKind};
use crate::limits;
use std::path::Path;

/// Reads a profile, choosing the format by the file extension
/// (`.prw` wheel, `.prr` rail, `.ban` MiniProf rail, `.csv`/`.txt` two
/// columns in mm). `kind` is required for CSV files and overrides the kind
/// a SIMPACK header states; `None` takes it from the file (CSV: error).
///
/// The file is at most [`limits::MAX_PROFILE_FILE_BYTES`] (checked before
/// it is read) with at most [`limits::MAX_PROFILE_POINTS`] points, and its
/// points must pass [`check_points`]: in order along the profile, without
/// spikes, in plausible units.
pub fn read_profile(path: &Path, kind: Option<ProfileKind>) -> Result<Profile, ProfileError> {
    let text = limits::read_text(path, limits::MAX_PROFILE_FILE_BYTES, "a profile (limits::MAX_PROFILE_FILE_BYTES)").map_err(|e| {
        let source = match e {
            limits::ReadError::Io(source) => source,
            too_large => std::io::Error::new(std::io::ErrorKind::InvalidData, too_large.to_string()),
        };
        ProfileError::Io { path: path.to_path_buf(), source }
    })?;
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    let mut prof = match ext.as_deref() {
        Some("prw") | Some("prr") => {
            let fallback = if ext.as_deref() == Some("prw") { ProfileKind::Wheel } else { ProfileKind::Rail };
            parse_simpack(&text, path, fallback)?
        }
        Some("ban") => parse_miniprof(&text, path)?,
        Some("csv") | Some("txt") => {
            let k = kind.ok_or_else(|| ProfileError::Parse {
                path: path.to_path_buf(),
                line: 0,
                reason: "a CSV profile does not say whether it is a wheel or a rail; state the kind".into(),
            })?;
            parse_csv(&text, path, k)?
        }
        _ => return Err(ProfileError::UnknownFormat { path: path.to_path_buf() }),
    };
    if let Some(k) = kind {
        prof.kind = k;
    }
    Ok(prof)
}

/// Parses one float of a data line, naming the column on failure.
pub(crate) fn number(tok: &str, path: &Path, line: usize, what: &str) -> Result<f64, ProfileError> {
    let v: f64 = tok.trim().parse().map_err(|_| ProfileError::Parse {
        path: path.to_path_buf(),
        line,
        reason: format!("{what}: `{tok}` is not a number"),
    })?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ProfileError::Parse { path: path.to_path_buf(), line, reason: format!("{what}: `{tok}` is not finite") })
    }
}

/// Refuses the point that would pass [`limits::MAX_PROFILE_POINTS`]
/// (`count` points read so far, the next one on line `line`).
pub(crate) fn check_point_count(count: usize, path: &Path, line: usize) -> Result<(), ProfileError> {
    limits::check_count(count + 1, limits::MAX_PROFILE_POINTS, "MAX_PROFILE_POINTS").map_err(|m| ProfileError::Parse {
        path: path.to_path_buf(),
        line,
        reason: format!("too many profile points: {m}"),
    })
}

/// The hint for a profile whose units look wrong.
const UNITS_HINT: &str = "SIMPACK files give their unit with units.len.f (1000 for mm); CSV and MiniProf files are in mm";

/// Checks a profile's points as read, in file order, in metres, with the
/// line of each (`lines[k]` for `points[k]`):
///
/// * units: a profile spans 5 mm to 0.5 m ([`limits::MIN_PROFILE_SPAN`],
///   [`limits::MAX_PROFILE_SPAN`]); one 1000 times too large or too small
///   is refused with a hint on its unit;
/// * spikes: no coordinate beyond ±[`limits::MAX_PROFILE_COORDINATE`];
/// * order: the polyline never turns by more than
///   [`limits::MAX_PROFILE_TURN_DEG`] at a point (a reversal: points out of
///   order, or a spike, however small); the first line that goes back is named.
pub fn check_points(points: &[[f64; 2]], lines: &[usize], path: &Path) -> Result<(), ProfileError> {
    let err = |line: usize, reason: String| ProfileError::Parse { path: path.to_path_buf(), line, reason };
    let (lo, hi) = points.iter().fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(lo, hi), p| {
        ([lo[0].min(p[0]), lo[1].min(p[1])], [hi[0].max(p[0]), hi[1].max(p[1])])
    });
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let last_line = lines.last().copied().unwrap_or(0);
    if span > limits::MAX_PROFILE_SPAN && span / 1000.0 <= limits::MAX_PROFILE_SPAN && span / 1000.0 >= limits::MIN_PROFILE_SPAN {
        return Err(err(
            last_line,
            format!(
                "the profile spans {span} m, more than {} m (limits::MAX_PROFILE_SPAN): a profile in mm read as m? ({UNITS_HINT})",
                limits::MAX_PROFILE_SPAN
            ),
        ));
    }
    let max = limits::MAX_PROFILE_COORDINATE;
    if let Some(k) = points.iter().position(|p| p[0].abs() > max || p[1].abs() > max) {
        return Err(err(
            lines[k],
            format!(
                "the point ({}, {}) m lies beyond ±{max} m (limits::MAX_PROFILE_COORDINATE): a spike or a wrong unit ({UNITS_HINT})",
                points[k][0], points[k][1]
            ),
        ));
    }
    if span > limits::MAX_PROFILE_SPAN {
        return Err(err(
            last_line,
            format!("the profile spans {span} m, more than {} m (limits::MAX_PROFILE_SPAN)", limits::MAX_PROFILE_SPAN),
        ));
    }
    if span < limits::MIN_PROFILE_SPAN {
        return Err(err(
            last_line,
            format!(
                "the profile spans only {span} m, less than {} m (limits::MIN_PROFILE_SPAN): a profile in m read as mm? ({UNITS_HINT})",
                limits::MIN_PROFILE_SPAN
            ),
        ));
    }
    check_turns(points, lines, path)
}

/// The order along the profile: consecutive segments (repeated points
/// skipped) never turn by more than [`limits::MAX_PROFILE_TURN_DEG`].
fn check_turns(points: &[[f64; 2]], lines: &[usize], path: &Path) -> Result<(), ProfileError> {
    let cos_max = limits::MAX_PROFILE_TURN_DEG.to_radians().cos();
    // The previous segment (its direction) and the line of its end point.
    let mut prev: Option<([f64; 2], usize)> = None;
    for k in 1..points.len() {
        let d = [points[k][0] - points[k - 1][0], points[k][1] - points[k - 1][1]];
        let len = d[0].hypot(d[1]);
        if len == 0.0 {
            continue;
        }
        let d = [d[0] / len, d[1] / len];
        if let Some((p, corner)) = prev {
            let cos = p[0] * d[0] + p[1] * d[1];
            if cos < cos_max {
                let turn = cos.clamp(-1.0, 1.0).acos().to_degrees();
                return Err(ProfileError::Parse {
                    path: path.to_path_buf(),
                    line: lines[k],
                    reason: format!(
                        "this point goes back along the profile: the polyline turns by {turn:.1}° at line {corner}, more than {}° (limits::MAX_PROFILE_TURN_DEG); points out of order, or a spike",
                        limits::MAX_PROFILE_TURN_DEG
                    ),
                });
            }
        }
        prev = Some((d, lines[k]));
    }
    Ok(())
}
