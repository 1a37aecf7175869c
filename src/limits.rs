//! Limits on what railfmu reads and accepts: the size of every input file,
//! the counts inside it, the depth of its expressions, the physical range of
//! a vehicle's numbers and of the FMU's inputs.
//!
//! Vehicle files, profiles, tracks and alignment files may come from a
//! partner and are treated as untrusted: each is refused, with the limit and
//! the value named, before it can take unbounded memory, time or stack. The
//! ranges keep every matrix and state finite: a vehicle whose numbers lie
//! inside them gives finite linear matrices at every speed of
//! [`MIN_SPEED`]`..=`[`MAX_SPEED`].
//!
//! ```
//! use railfmu::limits;
//! let e = limits::check_count(70, limits::MAX_WHEELSETS, "MAX_WHEELSETS").unwrap_err();
//! assert_eq!(e, "70 entries: more than the limit of 64 (limits::MAX_WHEELSETS)");
//! ```

use std::io::Read;
use std::path::Path;

// ---------------------------------------------------------------------------
// File sizes
// ---------------------------------------------------------------------------

/// Largest vehicle file (TOML), bytes: 1 MiB. The built-in vehicles are
/// below 20 kB; an FMU's `resources/vehicle.toml` is read with this limit.
pub const MAX_VEHICLE_FILE_BYTES: u64 = 1 << 20;
/// Largest track file (TOML), bytes: 1 MiB.
pub const MAX_TRACK_FILE_BYTES: u64 = 1 << 20;
/// Largest wheel or rail profile file, bytes: 4 MiB (the measured profiles
/// in `data/profiles` are below 25 kB).
pub const MAX_PROFILE_FILE_BYTES: u64 = 4 << 20;
/// Largest measured alignment file, bytes: 16 MiB (500 000 samples of
/// about 30 characters; the size `railfmu inspect` reads of any file in an FMU).
pub const MAX_ALIGNMENT_FILE_BYTES: u64 = 16 << 20;

// ---------------------------------------------------------------------------
// Counts and depths
// ---------------------------------------------------------------------------

/// Most named parameters in one vehicle file.
pub const MAX_PARAMETERS: usize = 4096;
/// Most wheelsets in one vehicle (a train of 16 four-axle cars).
pub const MAX_WHEELSETS: usize = 64;
/// Most bodies (car bodies, bogie frames, beams) in one vehicle.
pub const MAX_BODIES: usize = 128;
/// Most suspension elements in one vehicle.
pub const MAX_ELEMENTS: usize = 2048;
/// Most points of one element's `force_table` or `damping_table`.
pub const MAX_TABLE_POINTS: usize = 1024;
/// Deepest nesting of an expression: parentheses, unary signs, powers and
/// the operands of a chain of `+ - * /` each count one level.
pub const MAX_EXPRESSION_DEPTH: usize = 256;
/// Most points in one wheel or rail profile.
pub const MAX_PROFILE_POINTS: usize = 20_000;
/// Largest |y| or |z| of a profile point, m, and largest span of a profile
/// (its lateral or vertical extent), m: a wheel or rail profile is some
/// 0.05–0.15 m wide, so a larger one is a profile in mm read as m, or a spike.
pub const MAX_PROFILE_COORDINATE: f64 = 1.0;
/// Largest span (lateral or vertical extent) of a profile, m.
pub const MAX_PROFILE_SPAN: f64 = 0.5;
/// Smallest span of a profile, m: a narrower one is a profile in m read as mm.
pub const MIN_PROFILE_SPAN: f64 = 5e-3;
/// Largest turn of a profile's polyline at one point, degrees: a point
/// where the polyline turns further goes back along the profile (points out
/// of order) or is a spike. Measured profiles turn by less than 10° (sharp
/// corners of drawn profiles by 90°).
pub const MAX_PROFILE_TURN_DEG: f64 = 120.0;
/// Most samples in one measured alignment file.
pub const MAX_ALIGNMENT_SAMPLES: usize = 500_000;
/// Most sections in one track layout.
pub const MAX_TRACK_SECTIONS: usize = 10_000;

// ---------------------------------------------------------------------------
// Physical ranges of a vehicle's numbers (SI units)
// ---------------------------------------------------------------------------

/// Smallest mass of a wheelset or of a body with a lateral freedom, kg.
pub const MIN_MASS: f64 = 1e-3;
/// Largest mass, kg (10 000 t).
pub const MAX_MASS: f64 = 1e7;
/// Smallest moment of inertia of a freedom that has one, kg·m².
pub const MIN_INERTIA: f64 = 1e-6;
/// Largest moment of inertia, kg·m².
pub const MAX_INERTIA: f64 = 1e10;
/// Largest longitudinal position, height or lever arm, m (absolute value).
pub const MAX_LENGTH: f64 = 1e3;
/// Smallest rolling radius r0, half contact distance l and roll lever
/// l − r0·δ0, m.
pub const MIN_WHEEL_DIMENSION: f64 = 1e-3;
/// Largest rolling radius r0 and half contact distance l, m.
pub const MAX_WHEEL_DIMENSION: f64 = 10.0;
/// Largest central contact angle |δ0|, rad (just below π/2).
pub const MAX_CONTACT_ANGLE: f64 = 1.5;
/// Largest conicity λ and contact-angle parameter ε (absolute values).
pub const MAX_CONICITY: f64 = 1e3;
/// Largest axle load W, N.
pub const MAX_AXLE_LOAD: f64 = 1e8;
/// Largest creep coefficient f11, f22 (N), f23 (N·m), f33 (N·m²), absolute value.
pub const MAX_CREEP_COEFFICIENT: f64 = 1e11;
/// Largest stiffness of an element or a bump stop, N/m or N·m/rad (also the
/// largest slope of a `force_table`): room for the "rigid" springs of 1e13
/// that hold a body in a test.
pub const MAX_STIFFNESS: f64 = 1e15;
/// Largest damping of an element, N·s/m or N·m·s/rad (also the largest slope
/// of a `damping_table`).
pub const MAX_DAMPING: f64 = 1e11;
/// Largest force of a `force_table` or `damping_table`, N or N·m.
pub const MAX_TABLE_FORCE: f64 = 1e9;
/// Largest height of the carried centre of mass (`contact.load_height`), m.
pub const MAX_LOAD_HEIGHT: f64 = 10.0;

// ---------------------------------------------------------------------------
// Ranges of the FMU's inputs (declared as min/max in modelDescription.xml)
// ---------------------------------------------------------------------------

/// Smallest forward speed V, m/s: the floor the nonlinear model applies to
/// its creepages, and a speed at which the linear model's creep damping
/// (B/V) stays far from overflow.
pub const MIN_SPEED: f64 = crate::dynamics::nonlinear::MIN_SPEED;
/// Largest forward speed V, m/s (1800 km/h: three times the wheel–rail
/// speed record, room for analyses well above any critical speed).
pub const MAX_SPEED: f64 = 500.0;
/// Largest track curvature |κ|, 1/m (a radius of 10 m, tighter than any
/// tramway curve).
pub const MAX_CURVATURE: f64 = 0.1;
/// Largest cant angle |φ0|, rad (≈ 360 mm on standard gauge, twice the
/// usual maximum).
pub const MAX_CANT: f64 = 0.25;
/// Largest lateral track alignment |y0|, m.
pub const MAX_ALIGNMENT: f64 = 1.0;
/// Smallest coefficient of friction μ.
pub const MIN_MU: f64 = 1e-3;
/// Largest coefficient of friction μ.
pub const MAX_MU: f64 = 2.0;
/// Largest traction, brake or steering torque on a wheelset |T|, N·m.
pub const MAX_TORQUE: f64 = 1e6;
/// Largest actuator force |F|, N (or moment, N·m).
pub const MAX_ACTUATOR_FORCE: f64 = 1e7;

// ---------------------------------------------------------------------------
// Checks
// ---------------------------------------------------------------------------

/// Checks a count against its limit; the message names the count, the
/// limit and the constant `constant` (e.g. `"MAX_WHEELSETS"`). The caller
/// names the field.
pub fn check_count(count: usize, limit: usize, constant: &str) -> Result<(), String> {
    if count <= limit { Ok(()) } else { Err(format!("{count} entries: more than the limit of {limit} (limits::{constant})")) }
}

/// Why a bounded read failed.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file could not be opened or read.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// The file is larger than its limit.
    #[error("the file has {size} bytes, more than the limit of {limit} bytes for {what}")]
    TooLarge {
        /// Its size (or the bytes read before giving up), bytes.
        size: u64,
        /// The limit, bytes.
        limit: u64,
        /// What kind of file (`a vehicle file`, `a profile` …).
        what: &'static str,
    },
}

/// Reads a text file of at most `limit` bytes; `what` names the kind of file
/// in the error. The size is checked before the file is read, and the read
/// stops at the limit even if the file grows meanwhile.
pub fn read_text(path: &Path, limit: u64, what: &'static str) -> Result<String, ReadError> {
    let file = std::fs::File::open(path)?;
    let size = file.metadata()?.len();
    if size > limit {
        return Err(ReadError::TooLarge { size, limit, what });
    }
    let mut text = String::with_capacity(size as usize);
    let read = file.take(limit + 1).read_to_string(&mut text)? as u64;
    if read > limit {
        return Err(ReadError::TooLarge { size: read, limit, what });
    }
    Ok(text)
}

/// Checks that `value` lies in `[lo, hi]` (and is finite); the message gives
/// the value and the range with `unit`.
pub fn check_range(value: f64, lo: f64, hi: f64, unit: &str) -> Result<f64, String> {
    if value.is_finite() && value >= lo && value <= hi {
        return Ok(value);
    }
    let u = if unit.is_empty() { String::new() } else { format!(" {unit}") };
    Err(format!("{value:e}{u} is outside the allowed range {lo:e} … {hi:e}{u}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn read_text_refuses_a_file_above_the_limit_before_reading_it() {
        let dir = std::env::temp_dir().join(format!("railfmu-limits-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("big.txt");
        std::fs::write(&p, "x".repeat(101)).unwrap();
        match read_text(&p, 100, "a test file") {
            Err(ReadError::TooLarge { size: 101, limit: 100, .. }) => {}
            other => panic!("{other:?}"),
        }
        assert_eq!(read_text(&p, 101, "a test file").unwrap().len(), 101);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn ranges_are_inclusive_and_refuse_non_finite_values() {
        assert_eq!(check_range(0.1, 0.1, 500.0, "m/s"), Ok(0.1));
        assert_eq!(check_range(500.0, 0.1, 500.0, "m/s"), Ok(500.0));
        assert!(check_range(f64::NAN, 0.1, 500.0, "m/s").is_err());
        let e = check_range(1e300, 0.1, 500.0, "m/s").unwrap_err();
        assert_eq!(e, "1e300 m/s is outside the allowed range 1e-1 … 5e2 m/s");
    }
}
