//! MiniProf rail profiles (`.ban`).
//!
//! Layout: `Key=Value` header lines (`XYPoints`, `XOffset`, `YOffset`,
//! `ColumnDef=X,Y` …), then one point per line, `X<tab>Y` in mm; a line may
//! start with a `"` mark, which is ignored. Coordinates are converted to
//! profile coordinates as `y = −(X + XOffset)`, `z = Y + YOffset` (mm → m):
//! MiniProf's X grows towards the gauge side of the measured rail, whereas
//! profile y grows towards the field side; its Y already points down from
//! the rail top. This convention reproduces the Manchester benchmark's
//! `MBench_UIC60_v3.prr` from `MBench_UIC60_v3.ban` point for point.

use super::{check_point_count, check_points, number};
use crate::contact::error::ProfileError;
use crate::contact::profile::{Profile, ProfileKind};
use std::path::Path;

/// Parses the text of a MiniProf `.ban` rail file.
pub fn parse_miniprof(text: &str, path: &Path) -> Result<Profile, ProfileError> {
    let err = |line: usize, reason: String| ProfileError::Parse { path: path.to_path_buf(), line, reason };
    let (mut x_off, mut y_off) = (0.0, 0.0);
    let mut declared: Option<usize> = None;
    let mut points = Vec::new();
    let mut lines = Vec::new();
    for (i, full) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = full.trim();
        if line.is_empty() {
            continue;
        }
        if let Some((k, v)) = line.split_once('=') {
            let v = v.trim();
            match k.trim() {
                "XOffset" if !v.is_empty() => x_off = number(v, path, line_no, "XOffset")?,
                "YOffset" if !v.is_empty() => y_off = number(v, path, line_no, "YOffset")?,
                "XYPoints" if !v.is_empty() => declared = Some(number(v, path, line_no, "XYPoints")? as usize),
                "ColumnDef" if v.replace(' ', "") != "X,Y" => {
                    return Err(err(line_no, format!("ColumnDef = {v}: only `X,Y` is supported")));
                }
                _ => {}
            }
            continue;
        }
        let data = line.trim_start_matches('"').trim();
        let toks: Vec<&str> = data.split(|c: char| c.is_whitespace() || c == ',' || c == ';').filter(|t| !t.is_empty()).collect();
        if toks.len() != 2 {
            return Err(err(line_no, format!("expected `X Y`, found {} fields", toks.len())));
        }
        check_point_count(points.len(), path, line_no)?;
        let x = number(toks[0], path, line_no, "X")?;
        let y = number(toks[1], path, line_no, "Y")?;
        points.push([-(x + x_off) / 1000.0, (y + y_off) / 1000.0]);
        lines.push(line_no);
    }
    if let Some(n) = declared {
        if n != points.len() {
            return Err(err(text.lines().count(), format!("XYPoints = {n} but {} points were read", points.len())));
        }
    }
    if points.len() < 4 {
        return Err(ProfileError::TooFewPoints { source_name: path.display().to_string(), count: points.len() });
    }
    check_points(&points, &lines, path)?;
    Ok(Profile::from_points(ProfileKind::Rail, path.display().to_string(), points))
}
