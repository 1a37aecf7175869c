//! SIMPACK rail–wheel profile files (`.prw` wheel, `.prr` rail).
//!
//! Layout: `header.begin … header.end` (`type = 0` rail, `1` wheel),
//! `spline.begin … spline.end` with processing keys, and the points between
//! `point.begin` and `point.end` (`y z [weight]`, lengths unit); `!` starts a
//! comment. Processing applied in SIMPACK's numbered order: 2 shift
//! (`shift.y`, `shift.z`), 3 rotation (`rotate`, about x), 4 bounds
//! (`bound.y.min/max`, `bound.z.min/max`, active only when min < max),
//! 5 mirroring (`mirror.y`, `mirror.z`), 6 inversion of the point order
//! (`inversion`); lengths are divided by `units.len.f` (user unit per metre,
//! 1000 for mm) and angles by `units.ang.f`. `point.dist.min` and
//! `approx.smooth` are not applied here (smoothing is chosen by the caller).

use super::{check_point_count, check_points, number};
use crate::contact::error::ProfileError;
use crate::contact::profile::{Profile, ProfileKind};
use std::path::Path;

/// Parses the text of a SIMPACK profile file. `fallback` is the kind used
/// when the header has no `type` key.
pub fn parse_simpack(text: &str, path: &Path, fallback: ProfileKind) -> Result<Profile, ProfileError> {
    let err = |line: usize, reason: String| ProfileError::Parse { path: path.to_path_buf(), line, reason };
    let mut kind = fallback;
    let mut in_points = false;
    let mut saw_points = false;
    let mut raw: Vec<[f64; 2]> = Vec::new();
    let mut lines: Vec<usize> = Vec::new();
    let mut keys = Keys::default();
    for (i, full) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = strip_comment(full).trim();
        if line.is_empty() {
            continue;
        }
        if in_points {
            if line == "point.end" {
                in_points = false;
                continue;
            }
            let toks: Vec<&str> = line.split_whitespace().collect();
            if toks.len() < 2 || toks.len() > 3 {
                return Err(err(line_no, format!("expected `y z [weight]`, found {} fields", toks.len())));
            }
            check_point_count(raw.len(), path, line_no)?;
            let y = number(toks[0], path, line_no, "y")?;
            let z = number(toks[1], path, line_no, "z")?;
            raw.push([y, z]);
            lines.push(line_no);
            continue;
        }
        if line == "point.begin" {
            in_points = true;
            saw_points = true;
            continue;
        }
        if let Some((k, v)) = line.split_once('=') {
            let key = k.trim();
            let val = v.trim().trim_matches('\'');
            let num = || number(val, path, line_no, key);
            match key {
                "type" if !keys.in_spline => {
                    kind = match num()? as i64 {
                        0 => ProfileKind::Rail,
                        1 => ProfileKind::Wheel,
                        other => return Err(err(line_no, format!("header type = {other}: allowed 0 (rail) or 1 (wheel)"))),
                    }
                }
                "mirror.y" => keys.mirror_y = flag(num()?, line_no, key, path)?,
                "mirror.z" => keys.mirror_z = flag(num()?, line_no, key, path)?,
                "inversion" => keys.inversion = flag(num()?, line_no, key, path)?,
                "shift.y" => keys.shift_y = num()?,
                "shift.z" => keys.shift_z = num()?,
                "rotate" => keys.rotate = num()?,
                "bound.y.min" => keys.bound_y.0 = num()?,
                "bound.y.max" => keys.bound_y.1 = num()?,
                "bound.z.min" => keys.bound_z.0 = num()?,
                "bound.z.max" => keys.bound_z.1 = num()?,
                "units.len.f" => {
                    keys.len_f = num()?;
                    if !(keys.len_f > 0.0) {
                        return Err(err(line_no, format!("units.len.f = {}: must be positive", keys.len_f)));
                    }
                }
                "units.ang.f" => {
                    keys.ang_f = num()?;
                    if !(keys.ang_f > 0.0) {
                        return Err(err(line_no, format!("units.ang.f = {}: must be positive", keys.ang_f)));
                    }
                }
                _ => {}
            }
            continue;
        }
        match line {
            "spline.begin" => keys.in_spline = true,
            "spline.end" => keys.in_spline = false,
            "header.begin" | "header.end" | "point.end" => {}
            other => return Err(err(line_no, format!("unexpected line `{other}`"))),
        }
    }
    if in_points {
        return Err(err(text.lines().count(), "missing `point.end`".into()));
    }
    if !saw_points {
        return Err(err(text.lines().count(), "no `point.begin … point.end` block".into()));
    }
    // The points as written (in metres), before the processing keys.
    if raw.len() >= 4 {
        let metres: Vec<[f64; 2]> = raw.iter().map(|p| [p[0] / keys.len_f, p[1] / keys.len_f]).collect();
        check_points(&metres, &lines, path)?;
    }
    let points = keys.apply(raw);
    if points.len() < 4 {
        return Err(ProfileError::TooFewPoints { source_name: path.display().to_string(), count: points.len() });
    }
    Ok(Profile::from_points(kind, path.display().to_string(), points))
}

#[derive(Debug)]
struct Keys {
    in_spline: bool,
    mirror_y: bool,
    mirror_z: bool,
    inversion: bool,
    shift_y: f64,
    shift_z: f64,
    rotate: f64,
    bound_y: (f64, f64),
    bound_z: (f64, f64),
    len_f: f64,
    ang_f: f64,
}

impl Default for Keys {
    fn default() -> Self {
        Self {
            in_spline: false,
            mirror_y: false,
            mirror_z: false,
            inversion: false,
            shift_y: 0.0,
            shift_z: 0.0,
            rotate: 0.0,
            bound_y: (1.0, 0.0),
            bound_z: (1.0, 0.0),
            len_f: 1000.0,
            ang_f: 1.0,
        }
    }
}

impl Keys {
    /// Applies SIMPACK's processing steps 2–6 and converts to metres.
    fn apply(&self, raw: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
        let (s, c) = (self.rotate / self.ang_f).sin_cos();
        let mut pts: Vec<[f64; 2]> = raw
            .into_iter()
            .map(|[y, z]| [y + self.shift_y, z + self.shift_z])
            .map(|[y, z]| [y * c - z * s, y * s + z * c])
            .filter(|p| {
                let in_y = !(self.bound_y.0 < self.bound_y.1) || (p[0] >= self.bound_y.0 && p[0] <= self.bound_y.1);
                let in_z = !(self.bound_z.0 < self.bound_z.1) || (p[1] >= self.bound_z.0 && p[1] <= self.bound_z.1);
                in_y && in_z
            })
            .map(|[y, z]| [if self.mirror_y { -y } else { y }, if self.mirror_z { -z } else { z }])
            .map(|[y, z]| [y / self.len_f, z / self.len_f])
            .collect();
        if self.inversion {
            pts.reverse();
        }
        pts
    }
}

fn flag(v: f64, line: usize, key: &str, path: &Path) -> Result<bool, ProfileError> {
    match v as i64 {
        0 if v == 0.0 => Ok(false),
        1 if v == 1.0 => Ok(true),
        _ => Err(ProfileError::Parse { path: path.to_path_buf(), line, reason: format!("{key} = {v}: allowed 0 or 1") }),
    }
}

/// Removes a `!` comment, ignoring `!` inside single-quoted strings.
fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, ch) in line.char_indices() {
        match ch {
            '\'' => quoted = !quoted,
            '!' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_and_inversion_are_applied() {
        let text = "header.begin\n type = 1\nheader.end\nspline.begin\n mirror.y = 1\n inversion = 1\n units.len.f = 1000.\n point.begin\n 1 0\n 3 1\n 5 2\n 7 3\n point.end\nspline.end\n";
        let p = parse_simpack(text, Path::new("t.prw"), ProfileKind::Rail).unwrap();
        assert_eq!(p.kind, ProfileKind::Wheel);
        assert_eq!(p.points[0], [-0.007, 0.003]);
        assert_eq!(p.points[3], [-0.001, 0.0]);
    }

    #[test]
    fn bad_lines_name_the_line() {
        let text = "header.begin\nheader.end\nspline.begin\npoint.begin\n1 0\n2 x\npoint.end\nspline.end\n";
        match parse_simpack(text, Path::new("bad.prr"), ProfileKind::Rail) {
            Err(ProfileError::Parse { line, reason, .. }) => {
                assert_eq!(line, 6);
                assert!(reason.contains("`x`"), "{reason}");
            }
            other => panic!("{other:?}"),
        }
        let text = "header.begin\nheader.end\nspline.begin\n mirror.y = 2\npoint.begin\npoint.end\n";
        assert!(matches!(parse_simpack(text, Path::new("m.prr"), ProfileKind::Rail), Err(ProfileError::Parse { line: 4, .. })));
        let text = "point.begin\n1 2\n";
        assert!(matches!(parse_simpack(text, Path::new("e.prr"), ProfileKind::Rail), Err(ProfileError::Parse { .. })));
    }
}
