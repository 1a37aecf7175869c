//! Plain two-column profiles: `y z` in mm per line, separated by commas,
//! semicolons or white space, already in profile coordinates. Lines starting
//! with `#` or `!` are comments; one leading non-numeric header line is
//! allowed.

use super::{check_point_count, check_points, number};
use crate::contact::error::ProfileError;
use crate::contact::profile::{Profile, ProfileKind};
use std::path::Path;

/// Parses the text of a two-column CSV profile (mm).
pub fn parse_csv(text: &str, path: &Path, kind: ProfileKind) -> Result<Profile, ProfileError> {
    let mut points = Vec::new();
    let mut lines = Vec::new();
    let mut header_seen = false;
    for (i, full) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = full.trim();
        if line.is_empty() || line.starts_with('#') || line.starts_with('!') {
            continue;
        }
        let toks: Vec<&str> = line.split(|c: char| c == ',' || c == ';' || c.is_whitespace()).filter(|t| !t.is_empty()).collect();
        let numeric = toks.first().is_some_and(|t| t.parse::<f64>().is_ok());
        if !numeric && !header_seen && points.is_empty() {
            header_seen = true;
            continue;
        }
        if toks.len() != 2 {
            return Err(ProfileError::Parse {
                path: path.to_path_buf(),
                line: line_no,
                reason: format!("expected two columns `y, z` (mm), found {}", toks.len()),
            });
        }
        check_point_count(points.len(), path, line_no)?;
        let y = number(toks[0], path, line_no, "y")?;
        let z = number(toks[1], path, line_no, "z")?;
        points.push([y / 1000.0, z / 1000.0]);
        lines.push(line_no);
    }
    if points.len() < 4 {
        return Err(ProfileError::TooFewPoints { source_name: path.display().to_string(), count: points.len() });
    }
    check_points(&points, &lines, path)?;
    Ok(Profile::from_points(kind, path.display().to_string(), points))
}
