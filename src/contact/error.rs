//! Error types of the contact module: one enum per job, each carrying the
//! context a user needs to fix the input (file, line, option, allowed range).

use std::path::PathBuf;

/// A profile could not be read or built.
#[derive(Debug, thiserror::Error)]
pub enum ProfileError {
    /// The file could not be opened or read.
    #[error("{path}: cannot read the file: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// A line of the file is malformed.
    #[error("{path}:{line}: {reason}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong with the line.
        reason: String,
    },
    /// The file's name does not tell its format.
    #[error("{path}: unknown profile format (allowed extensions: .prw, .prr, .ban, .csv, .txt)")]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// Too few usable points for a spline.
    #[error("{source_name}: only {count} usable profile points (at least 4 are needed)")]
    TooFewPoints {
        /// The file or analytic profile.
        source_name: String,
        /// How many points were left.
        count: usize,
    },
    /// A parameter of an analytic profile or of the smoothing is out of range.
    #[error("invalid profile parameter `{name}` = {value}: {allowed}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
}

/// The wheelset could not be placed on the track, or the contact search failed.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum GeometryError {
    /// An input of the set-up is out of range.
    #[error("invalid set-up parameter `{name}` = {value}: {allowed}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A profile cannot be smoothed into a curve.
    #[error("profile: {0}")]
    Profile(String),
    /// The rail profile does not reach the gauge measuring depth.
    #[error("the rail profile has no gauge-side point {depth_m} m below its top; cannot place it by the gauge")]
    GaugePointNotFound {
        /// The measuring depth below the rail top, m.
        depth_m: f64,
    },
    /// Wheel and rail profiles do not overlap laterally at this displacement.
    #[error("no lateral overlap of wheel and rail profiles on the {side} side at y = {y_m} m")]
    NoOverlap {
        /// `left` or `right`.
        side: &'static str,
        /// Wheelset lateral displacement, m.
        y_m: f64,
    },
    /// The roll/vertical equilibrium did not converge.
    #[error("contact search did not converge at y = {y_m} m")]
    NoConvergence {
        /// Wheelset lateral displacement, m.
        y_m: f64,
    },
}

/// Kalker coefficients cannot be given for these inputs.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum KalkerError {
    /// Poisson's ratio outside Kalker's table.
    #[error("Poisson's ratio {0} outside Kalker's table (allowed 0 ≤ ν ≤ 0.5)")]
    PoissonOutOfRange(f64),
    /// Semi-axes not positive and finite.
    #[error("semi-axes must be positive and finite, got a = {a} m, b = {b} m")]
    InvalidSemiAxes {
        /// Longitudinal semi-axis, m.
        a: f64,
        /// Lateral semi-axis, m.
        b: f64,
    },
}

/// Hertz theory cannot be applied to these inputs.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum HertzError {
    /// A relative principal curvature is not positive: the contact is not Hertzian.
    #[error(
        "relative principal curvatures must be positive (got {longitudinal} and {lateral} 1/m): conformal or concave contact is not Hertzian"
    )]
    NonConvex {
        /// Sum of the curvatures in the rolling direction, 1/m.
        longitudinal: f64,
        /// Sum of the curvatures in the lateral direction, 1/m.
        lateral: f64,
    },
    /// Load or material parameters out of range.
    #[error("invalid Hertz input `{name}` = {value}: {allowed}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
}

/// An equivalent-conicity or contact-table evaluation failed.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ConicityError {
    /// The amplitude is not covered by the contact table.
    #[error("amplitude {amplitude_m} m outside the contact table (|y| ≤ {ymax_m} m)")]
    AmplitudeOutOfRange {
        /// Requested amplitude, m.
        amplitude_m: f64,
        /// Half range of the table, m.
        ymax_m: f64,
    },
    /// The kinematic oscillation does not return (no restoring Δr).
    #[error("no kinematic oscillation at amplitude {amplitude_m} m (Δr does not restore the wheelset)")]
    NoOscillation {
        /// Requested amplitude, m.
        amplitude_m: f64,
    },
}
