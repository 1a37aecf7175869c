//! Contact-function tables as files: a CSV format for a [`ContactTable`],
//! its writer and reader, a [`fingerprint`] of a table's contents, and a
//! [`source_fingerprint`] of the profiles and settings a table was computed
//! from.
//!
//! A table written by [`write`] and read back by [`read`] gives bit-identical
//! [`ContactTable::eval`] and [`ContactTable::eval_points`] at every `y`:
//! every number is printed with Rust's shortest round-trip formatting, the
//! grid (`y_first`, `y_step`) is stored as metadata, and the Hertz shapes
//! are not stored but recomputed from the stored radii, wheel contact angles
//! and curvatures by the same functions [`ContactTable::build`] uses
//! ([`TableRow::with_hertz`], [`ContactPoint::with_hertz`]). The located
//! contact jumps are stored as `jump` metadata lines (they need the profiles
//! to be recomputed).
//!
//! # The format (version 1)
//!
//! ```text
//! # railfmu contact table, format 1
//! # y_first = -0.012
//! # y_step = 0.00005
//! # rows = 481
//! # axle_height = 0.4600164
//! # fingerprint = 3f1c…(64 hex digits)
//! # ... provenance, jumps ...
//! y,r_left,r_right,delta_left,delta_right,roll,...
//! -0.012,0.4702,0.4547,1.214,0.0291,-0.0112,...
//! ```
//!
//! * Line 1 is the format marker `# railfmu contact table, format 1`.
//! * Then comment lines: `# key = value` (a key of lower-case letters,
//!   digits and `_`) is metadata and must be one of the keys below; any other
//!   comment is free text and ignored. Blank lines are ignored.
//! * Then one header row of column names, separated by commas (no quoting),
//!   in any order, then one row of numbers per `y`, `y` strictly increasing
//!   on a uniform grid. No comment may follow the header.
//!
//! All quantities are SI: m, rad, 1/m. Conventions as in
//! [`crate::contact`]: `y` positive to the left, the left wheel at `+y`,
//! roll positive when the left wheel rises, `z` down, contact angles positive
//! towards flange contact on each wheel.
//!
//! ## Metadata keys
//!
//! | key | unit | meaning |
//! |---|---|---|
//! | `y_first` | m | first abscissa of the grid (default: the first row's `y`) |
//! | `y_step` | m | grid step (default: from the first and last rows) |
//! | `rows` | – | number of data rows (checked when given) |
//! | `axle_height` | m | axle centre above the rail tops when central (default: mean rolling radius at `y = 0`) |
//! | `tape_circle_offset` | m | axle coordinate of the wheel profiles' origins (half the tape-circle distance) |
//! | `fingerprint` | – | [`fingerprint`] of the table's contents; when given, the table read must have it |
//! | `wheel_file`, `rail_file` | – | names of the profile files (no folder) |
//! | `wheel_sha256`, `rail_sha256` | – | SHA-256 of the profile files' bytes, lower-case hex |
//! | `gauge`, `gauge_depth` | m | track gauge and its measuring depth below the rail top |
//! | `rail_rotation` | rad | rotation applied to the rail profiles |
//! | `nominal_radius` | m | rolling radius at the tape circle |
//! | `smoothing` | m³ | smoothing parameter λ of the profile splines |
//! | `max_slope_angle` | rad | profile ends steeper than this are trimmed |
//! | `table_ymax`, `table_step` | m | the [`TableOptions`] asked for |
//! | `railfmu_version` | – | the version that computed the table |
//! | `source_fingerprint` | – | [`source_fingerprint`] of the profiles and settings |
//! | `jump` (repeatable) | m, rad | `SIDE Y WHEEL_Y_BELOW WHEEL_Y_ABOVE RAIL_Y_BELOW RAIL_Y_ABOVE DELTA_BELOW DELTA_ABOVE`, see [`Jump`] |
//!
//! The provenance keys (`wheel_file` … `source_fingerprint`, with
//! `tape_circle_offset`) come all together or not at all.
//!
//! ## Columns
//!
//! | column | unit | meaning | if absent |
//! |---|---|---|---|
//! | `y` | m | lateral displacement of the wheelset | required |
//! | `r_left`, `r_right` | m | rolling radius | required |
//! | `delta_left`, `delta_right` | rad | contact angle to the track plane | required |
//! | `roll` | rad | roll angle of the wheelset | required |
//! | `wheel_y_left`, `wheel_y_right` | m | contact position on the wheel profile | 0 |
//! | `rail_y_left`, `rail_y_right` | m | contact position on the rail profile | 0 |
//! | `axle_y_left`, `axle_y_right` | m | distance of the contact from the wheelset centre along the axle | `tape_circle_offset + wheel_y` |
//! | `z` | m | vertical displacement of the axle centre from the central position, down positive | `−(r̄(y) − r̄(0))`, r̄ the mean rolling radius |
//! | `curvature_wheel_left`, `curvature_rail_left`, `curvature_wheel_right`, `curvature_rail_right` | 1/m | transverse curvature at the contact, convex positive | required |
//! | `delta_wheel_left`, `delta_wheel_right` | rad | contact angle to the axle | `delta_left − roll`, `delta_right + roll` |
//!
//! For two-point contact, each wheel (`left`, `right`) has two candidate
//! points (`tread`: farther from the flange on the wheel profile; `flange`),
//! with the columns `Q_POINT_WHEEL`, e.g. `gap_flange_left`:
//!
//! | quantity `Q` | unit | meaning | if absent |
//! |---|---|---|---|
//! | `gap` | m | vertical gap to the rail: 0 at the rigid contact, [`SECONDARY_MAX_GAP`] where there is no second point | required |
//! | `r` | m | rolling radius | required |
//! | `delta` | rad | contact angle to the track plane | required |
//! | `axle_y` | m | distance from the wheelset centre along the axle | `tape_circle_offset + wheel_y` |
//! | `wheel_y` | m | position on the wheel profile | 0 |
//! | `delta_wheel` | rad | contact angle to the axle | `delta ∓ roll` (− left, + right) |
//! | `curvature_wheel`, `curvature_rail` | 1/m | transverse curvatures, convex positive | required |
//!
//! A file with none of these 32 columns is a one-point table: its
//! [`ContactTable::eval_points`] gives the rigid contact as the tread point
//! and repeats it with the gap [`SECONDARY_MAX_GAP`] as the flange point.
//! With any of them, all the required ones are needed, and in each row one
//! point of each wheel must have a zero gap (within [`RIGID_GAP_TOLERANCE`]).
//!
//! The Hertz shapes are always computed (never read), from
//! `k_x = cos δ_wheel / r` and `k_y = max(κ_wheel + κ_rail, 0.01·k_x)`
//! ([`hertz_shape`](super::table::hertz_shape)).
//!
//! ## What the reader refuses
//!
//! Every refusal names the line and, where there is one, the column or key:
//! a missing marker or another format version, an unknown metadata key or
//! column, a duplicate, a missing required column (with the required set),
//! a value that does not parse or is not finite, a value out of its
//! physical range, `y` not strictly increasing, a non-uniform grid (off the
//! grid by more than [`GRID_TOLERANCE`] of a step: resample it onto a uniform
//! grid first), fewer than [`MIN_ROWS`] rows, and files beyond the limits
//! [`MAX_FILE_BYTES`], [`MAX_LINE_BYTES`], [`MAX_COLUMNS`], [`MAX_ROWS`],
//! [`MAX_COMMENT_LINES`] (naming the limit and the value), and a stated
//! `fingerprint` that the table read does not have. The reader holds
//! one line at a time besides the rows.
//!
//! ```no_run
//! use railfmu::contact::table_file;
//! # fn f(table: &railfmu::contact::table::ContactTable) -> Result<(), table_file::TableFileError> {
//! table_file::write_path("coach.csv".as_ref(), table, None)?;
//! let (back, _meta) = table_file::read_path("coach.csv".as_ref())?;
//! assert_eq!(format!("{:?}", back.eval(0.003)), format!("{:?}", table.eval(0.003)));
//! # Ok(()) }
//! ```

use super::geometry::SECONDARY_MAX_GAP;
use super::hertz::HertzShape;
use super::profile::CurveOptions;
use super::setup::{ContactSetup, WheelSpacing};
use super::table::{ContactPoint, ContactTable, Jump, MAX_HALF_STEPS, PointPair, Side, TableOptions, TableRow};
use rayon::prelude::*;
use sha2::{Digest, Sha256};
use std::collections::HashMap;
use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The text of the format marker (line 1 is `# MARKER, format VERSION`).
pub const FORMAT_MARKER: &str = "railfmu contact table";
/// The format version this module writes and reads.
pub const FORMAT_VERSION: u32 = 1;
/// Largest file the reader accepts, bytes.
pub const MAX_FILE_BYTES: u64 = 16 << 20;
/// Longest line the reader accepts, bytes.
pub const MAX_LINE_BYTES: usize = 64 << 10;
/// Most columns in the header.
pub const MAX_COLUMNS: usize = 64;
/// Most data rows (as many as [`ContactTable::build`] can make).
pub const MAX_ROWS: usize = 2 * MAX_HALF_STEPS + 1;
/// Fewest data rows (an interpolation interval).
pub const MIN_ROWS: usize = 2;
/// Most comment lines before the header.
pub const MAX_COMMENT_LINES: usize = 10_000;
/// Largest distance of a row's `y` from its uniform grid node, as a fraction of the step.
pub const GRID_TOLERANCE: f64 = 1e-3;
/// Largest gap of the point that counts as the rigid contact, m.
pub const RIGID_GAP_TOLERANCE: f64 = 1e-9;
/// Longest profile file name or version text in the metadata, bytes.
pub const MAX_NAME_BYTES: usize = 255;

/// Where a table comes from: the two profile files and every setting of
/// the calculation. Written as metadata and checked against profiles with
/// [`Provenance::check`].
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    /// Name of the wheel profile file (no folder).
    pub wheel_file: String,
    /// SHA-256 of the wheel profile file's bytes, lower-case hex.
    pub wheel_sha256: String,
    /// Name of the rail profile file (no folder).
    pub rail_file: String,
    /// SHA-256 of the rail profile file's bytes, lower-case hex.
    pub rail_sha256: String,
    /// The set-up. Read back, its wheel spacing is
    /// [`WheelSpacing::TapeCircles`] at twice the stored tape-circle offset.
    pub setup: ContactSetup,
    /// The grid asked for.
    pub options: TableOptions,
    /// The railfmu version that computed the table.
    pub railfmu_version: String,
    /// [`source_fingerprint`] of the profiles and settings.
    pub source_fingerprint: String,
}

/// What the metadata lines of a table file say (`None`: not stated).
#[derive(Debug, Clone, PartialEq)]
pub struct TableMetadata {
    /// Format version from the marker line.
    pub format_version: u32,
    /// First abscissa of the grid, m.
    pub y_first: Option<f64>,
    /// Grid step, m.
    pub y_step: Option<f64>,
    /// Number of data rows.
    pub rows: Option<usize>,
    /// Axle centre above the rail tops when central, m.
    pub axle_height: Option<f64>,
    /// Axle coordinate of the wheel profiles' origins, m.
    pub tape_circle_offset: Option<f64>,
    /// The stated [`fingerprint`] of the table's contents ([`read`] checks it).
    pub fingerprint: Option<String>,
    /// Profiles and settings the table was computed from.
    pub provenance: Option<Provenance>,
}

impl TableMetadata {
    /// The stated [`source_fingerprint`], if the file has a provenance.
    pub fn source_fingerprint(&self) -> Option<&str> {
        self.provenance.as_ref().map(|p| p.source_fingerprint.as_str())
    }
}

/// A contact table file could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum TableFileError {
    /// In this file.
    #[error("{path}: {source}")]
    File {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        source: Box<TableFileError>,
    },
    /// The file could not be opened.
    #[error("cannot open: {0}")]
    Open(#[source] std::io::Error),
    /// Reading failed.
    #[error("line {line}: cannot read: {source}")]
    Read {
        /// 1-based line being read.
        line: usize,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// Writing failed.
    #[error("cannot write the contact table: {0}")]
    Write(#[source] std::io::Error),
    /// The file exceeds [`MAX_FILE_BYTES`].
    #[error("the file has {value} bytes or more, above the limit MAX_FILE_BYTES = {limit} bytes")]
    FileTooLarge {
        /// The limit, bytes.
        limit: u64,
        /// The size found, bytes (at least).
        value: u64,
    },
    /// A line exceeds [`MAX_LINE_BYTES`].
    #[error("line {line}: longer than the limit MAX_LINE_BYTES = {limit} bytes ({value} bytes or more)")]
    LineTooLong {
        /// 1-based line.
        line: usize,
        /// The limit, bytes.
        limit: usize,
        /// The length found, bytes (at least).
        value: usize,
    },
    /// A line is not UTF-8.
    #[error("line {line}: not UTF-8 text")]
    NotText {
        /// 1-based line.
        line: usize,
    },
    /// Line 1 is not the format marker.
    #[error("line 1: expected the format marker `# {FORMAT_MARKER}, format {FORMAT_VERSION}`, found `{found}`")]
    NoMarker {
        /// What line 1 holds (shortened).
        found: String,
    },
    /// Another format version.
    #[error("line 1: format version `{found}` is not supported (this railfmu reads format {supported})")]
    UnsupportedVersion {
        /// The version found.
        found: String,
        /// The version supported.
        supported: u32,
    },
    /// Too many comment lines.
    #[error("line {line}: {value} comment lines, above the limit MAX_COMMENT_LINES = {limit}")]
    TooManyComments {
        /// 1-based line.
        line: usize,
        /// The limit.
        limit: usize,
        /// The count reached.
        value: usize,
    },
    /// An unknown metadata key.
    #[error("line {line}: unknown metadata key `{key}` (known: {known})")]
    UnknownKey {
        /// 1-based line.
        line: usize,
        /// The key.
        key: String,
        /// The known keys.
        known: String,
    },
    /// A metadata value is wrong.
    #[error("line {line}, metadata `{key}`: {reason}")]
    Metadata {
        /// 1-based line.
        line: usize,
        /// The key.
        key: String,
        /// What is wrong.
        reason: String,
    },
    /// The file ends before the header row.
    #[error("line {line}: the file ends without a header row of column names")]
    NoHeader {
        /// Last line read.
        line: usize,
    },
    /// A comment after the header.
    #[error("line {line}: a comment after the header row; metadata and comments must come before it")]
    CommentAfterHeader {
        /// 1-based line.
        line: usize,
    },
    /// Too many columns.
    #[error("line {line}: {value} columns, above the limit MAX_COLUMNS = {limit}")]
    TooManyColumns {
        /// 1-based line.
        line: usize,
        /// The limit.
        limit: usize,
        /// The count found.
        value: usize,
    },
    /// An unknown column name.
    #[error("line {line}, column {position}: unknown column `{name}` (known: {known})")]
    UnknownColumn {
        /// 1-based line of the header.
        line: usize,
        /// 1-based position in the header.
        position: usize,
        /// The name.
        name: String,
        /// The known names.
        known: String,
    },
    /// A column named twice.
    #[error("line {line}, column {position}: column `{name}` appears twice")]
    DuplicateColumn {
        /// 1-based line of the header.
        line: usize,
        /// 1-based position of the second occurrence.
        position: usize,
        /// The name.
        name: String,
    },
    /// A required column is missing.
    #[error("line {line}: required column `{name}` missing (required: {required})")]
    MissingColumn {
        /// 1-based line of the header.
        line: usize,
        /// The missing column.
        name: String,
        /// The required set.
        required: String,
    },
    /// An optional column is missing and cannot be derived.
    #[error("line {line}: column `{name}` missing and not derivable: {reason}")]
    CannotDerive {
        /// 1-based line of the header.
        line: usize,
        /// The missing column.
        name: String,
        /// What would allow the derivation.
        reason: String,
    },
    /// A row has the wrong number of values.
    #[error("line {line}: {found} values, but the header has {expected} columns")]
    FieldCount {
        /// 1-based line.
        line: usize,
        /// Number of columns.
        expected: usize,
        /// Number of values found.
        found: usize,
    },
    /// A value is not a number or not finite.
    #[error("line {line}, column `{column}`: `{text}` is not a finite number")]
    NotANumber {
        /// 1-based line.
        line: usize,
        /// The column.
        column: String,
        /// The text found (shortened).
        text: String,
    },
    /// A value is outside its physical range.
    #[error("line {line}, column `{column}`: {value} is out of range (allowed {allowed})")]
    OutOfRange {
        /// 1-based line.
        line: usize,
        /// The column.
        column: String,
        /// The value.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// `y` does not increase.
    #[error("line {line}, column `y`: {value} m does not exceed the previous row's {previous} m (y must be strictly increasing)")]
    NotIncreasing {
        /// 1-based line.
        line: usize,
        /// The value.
        value: f64,
        /// The previous row's value.
        previous: f64,
    },
    /// The grid is not uniform.
    #[error(
        "line {line}, column `y`: {value} m lies off the uniform grid node {expected} m (y_first + i·y_step) by more than GRID_TOLERANCE = {tolerance} of a step; the reader takes uniform grids only: resample the table onto one"
    )]
    NonUniform {
        /// 1-based line.
        line: usize,
        /// The value.
        value: f64,
        /// The grid node.
        expected: f64,
        /// The tolerance, fraction of a step.
        tolerance: f64,
    },
    /// Too many rows.
    #[error("line {line}: more than the limit MAX_ROWS = {limit} rows ({value} rows)")]
    TooManyRows {
        /// 1-based line.
        line: usize,
        /// The limit.
        limit: usize,
        /// The count reached.
        value: usize,
    },
    /// Too few rows.
    #[error("line {line}: the file ends after {value} data rows; at least MIN_ROWS = {limit} are needed")]
    TooFewRows {
        /// Last line read.
        line: usize,
        /// The limit.
        limit: usize,
        /// The count found.
        value: usize,
    },
    /// No point of a wheel has a zero gap.
    #[error(
        "line {line}, columns `{tread}` and `{flange}`: neither point is the rigid contact (one gap must be 0, within RIGID_GAP_TOLERANCE = {tolerance} m)"
    )]
    NoRigidPoint {
        /// 1-based line.
        line: usize,
        /// The tread point's gap column.
        tread: String,
        /// The flange point's gap column.
        flange: String,
        /// The tolerance, m.
        tolerance: f64,
    },
    /// The table cannot be written: a value the reader would refuse.
    #[error("row {row}, column `{column}`: {value} cannot be written (allowed {allowed})")]
    NotWritable {
        /// 0-based row of the table (or count, for the number of rows).
        row: usize,
        /// The column (or what is wrong).
        column: String,
        /// The value.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// A stated hash does not match the data.
    #[error("`{what}` does not match: the table states {stated}, the data give {actual}")]
    Mismatch {
        /// Which metadata.
        what: &'static str,
        /// The stated value.
        stated: String,
        /// The value of the data.
        actual: String,
    },
}

// ---------------------------------------------------------------------------
// Columns

/// The kind of number a column holds, with its physical range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Quantity {
    Lateral,
    Radius,
    Angle,
    Roll,
    Vertical,
    Curvature,
    ProfileY,
    AxleY,
    Gap,
}

impl Quantity {
    fn allows(self, v: f64) -> bool {
        use std::f64::consts::FRAC_PI_2;
        match self {
            Quantity::Lateral => v.abs() < 0.1,
            Quantity::Radius => v > 0.05 && v < 2.0,
            Quantity::Angle => v.abs() < FRAC_PI_2,
            Quantity::Roll => v.abs() < 0.2,
            Quantity::Vertical => v.abs() < 0.1,
            Quantity::Curvature => v.abs() <= 1e5,
            Quantity::ProfileY => v.abs() < 0.5,
            Quantity::AxleY => v > 0.05 && v < 2.5,
            Quantity::Gap => (0.0..=SECONDARY_MAX_GAP).contains(&v),
        }
    }

    fn allowed(self) -> &'static str {
        match self {
            Quantity::Lateral => "|y| < 0.1 m",
            Quantity::Radius => "0.05 m < r < 2 m",
            Quantity::Angle => "|δ| < π/2 rad",
            Quantity::Roll => "|φ| < 0.2 rad",
            Quantity::Vertical => "|z| < 0.1 m",
            Quantity::Curvature => "|κ| ≤ 1e5 1/m",
            Quantity::ProfileY => "|y| < 0.5 m on the profile",
            Quantity::AxleY => "0.05 m < distance < 2.5 m",
            Quantity::Gap => "0 ≤ gap ≤ 0.005 m",
        }
    }
}

/// Whether a column must be present.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Need {
    /// Always.
    Required,
    /// Derived or defaulted when absent.
    Optional,
    /// Required when the file has point columns.
    PointRequired,
    /// Derived or defaulted when absent.
    PointOptional,
}

/// One known column.
#[derive(Debug, Clone)]
struct Column {
    name: String,
    quantity: Quantity,
    need: Need,
}

// Indices of the row columns, in the order they are written.
const Y: usize = 0;
const R_LEFT: usize = 1;
const R_RIGHT: usize = 2;
const DELTA_LEFT: usize = 3;
const DELTA_RIGHT: usize = 4;
const ROLL: usize = 5;
const WHEEL_Y_LEFT: usize = 6;
const RAIL_Y_LEFT: usize = 7;
const WHEEL_Y_RIGHT: usize = 8;
const RAIL_Y_RIGHT: usize = 9;
const AXLE_Y_LEFT: usize = 10;
const AXLE_Y_RIGHT: usize = 11;
const Z: usize = 12;
const CURVATURE_WHEEL_LEFT: usize = 13;
const CURVATURE_RAIL_LEFT: usize = 14;
const CURVATURE_WHEEL_RIGHT: usize = 15;
const CURVATURE_RAIL_RIGHT: usize = 16;
const DELTA_WHEEL_LEFT: usize = 17;
const DELTA_WHEEL_RIGHT: usize = 18;
/// Number of row columns.
const ROW_COLUMNS: usize = 19;

const ROW_SPEC: [(&str, Quantity, Need); ROW_COLUMNS] = [
    ("y", Quantity::Lateral, Need::Required),
    ("r_left", Quantity::Radius, Need::Required),
    ("r_right", Quantity::Radius, Need::Required),
    ("delta_left", Quantity::Angle, Need::Required),
    ("delta_right", Quantity::Angle, Need::Required),
    ("roll", Quantity::Roll, Need::Required),
    ("wheel_y_left", Quantity::ProfileY, Need::Optional),
    ("rail_y_left", Quantity::ProfileY, Need::Optional),
    ("wheel_y_right", Quantity::ProfileY, Need::Optional),
    ("rail_y_right", Quantity::ProfileY, Need::Optional),
    ("axle_y_left", Quantity::AxleY, Need::Optional),
    ("axle_y_right", Quantity::AxleY, Need::Optional),
    ("z", Quantity::Vertical, Need::Optional),
    ("curvature_wheel_left", Quantity::Curvature, Need::Required),
    ("curvature_rail_left", Quantity::Curvature, Need::Required),
    ("curvature_wheel_right", Quantity::Curvature, Need::Required),
    ("curvature_rail_right", Quantity::Curvature, Need::Required),
    ("delta_wheel_left", Quantity::Angle, Need::Optional),
    ("delta_wheel_right", Quantity::Angle, Need::Optional),
];

// Quantities of a candidate point, in the order they are written.
const P_GAP: usize = 0;
const P_R: usize = 1;
const P_DELTA: usize = 2;
const P_AXLE_Y: usize = 3;
const P_WHEEL_Y: usize = 4;
const P_DELTA_WHEEL: usize = 5;
const P_CURVATURE_WHEEL: usize = 6;
const P_CURVATURE_RAIL: usize = 7;
/// Number of quantities per point.
const POINT_QUANTITIES: usize = 8;

const POINT_SPEC: [(&str, Quantity, Need); POINT_QUANTITIES] = [
    ("gap", Quantity::Gap, Need::PointRequired),
    ("r", Quantity::Radius, Need::PointRequired),
    ("delta", Quantity::Angle, Need::PointRequired),
    ("axle_y", Quantity::AxleY, Need::PointOptional),
    ("wheel_y", Quantity::ProfileY, Need::PointOptional),
    ("delta_wheel", Quantity::Angle, Need::PointOptional),
    ("curvature_wheel", Quantity::Curvature, Need::PointRequired),
    ("curvature_rail", Quantity::Curvature, Need::PointRequired),
];

/// Number of known columns: the row and four points (two per wheel).
const N_COLUMNS: usize = ROW_COLUMNS + 4 * POINT_QUANTITIES;

const WHEELS: [&str; 2] = ["left", "right"];
const POINTS: [&str; 2] = ["tread", "flange"];

/// Index of quantity `q` of point `which` (0 tread, 1 flange) of wheel `wheel` (0 left, 1 right).
fn point_column(wheel: usize, which: usize, q: usize) -> usize {
    ROW_COLUMNS + (2 * wheel + which) * POINT_QUANTITIES + q
}

/// The known columns in the order they are written.
fn columns() -> &'static [Column] {
    static COLUMNS: OnceLock<Vec<Column>> = OnceLock::new();
    COLUMNS.get_or_init(|| {
        let mut out: Vec<Column> = ROW_SPEC.iter().map(|&(n, quantity, need)| Column { name: n.to_string(), quantity, need }).collect();
        for wheel in WHEELS {
            for point in POINTS {
                for &(q, quantity, need) in &POINT_SPEC {
                    out.push(Column { name: format!("{q}_{point}_{wheel}"), quantity, need });
                }
            }
        }
        out
    })
}

/// Names of the known columns, in the order they are written.
pub fn column_names() -> Vec<&'static str> {
    columns().iter().map(|c| c.name.as_str()).collect()
}

/// Names of the columns a file must have (the point columns only when it has any).
pub fn required_column_names() -> Vec<&'static str> {
    names_with(Need::Required)
}

fn names_with(need: Need) -> Vec<&'static str> {
    columns().iter().filter(|c| c.need == need).map(|c| c.name.as_str()).collect()
}

// ---------------------------------------------------------------------------
// Rows as numbers

/// The numbers of one row in column order.
type Values = [f64; N_COLUMNS];

fn row_values(row: &TableRow, points: Option<&[PointPair; 2]>) -> Values {
    let mut v = [f64::NAN; N_COLUMNS];
    v[Y] = row.y;
    v[R_LEFT] = row.r_left;
    v[R_RIGHT] = row.r_right;
    v[DELTA_LEFT] = row.delta_left;
    v[DELTA_RIGHT] = row.delta_right;
    v[ROLL] = row.roll;
    v[WHEEL_Y_LEFT] = row.wheel_y_left;
    v[RAIL_Y_LEFT] = row.rail_y_left;
    v[WHEEL_Y_RIGHT] = row.wheel_y_right;
    v[RAIL_Y_RIGHT] = row.rail_y_right;
    v[AXLE_Y_LEFT] = row.axle_y_left;
    v[AXLE_Y_RIGHT] = row.axle_y_right;
    v[Z] = row.z;
    v[CURVATURE_WHEEL_LEFT] = row.curvature_wheel_left;
    v[CURVATURE_RAIL_LEFT] = row.curvature_rail_left;
    v[CURVATURE_WHEEL_RIGHT] = row.curvature_wheel_right;
    v[CURVATURE_RAIL_RIGHT] = row.curvature_rail_right;
    v[DELTA_WHEEL_LEFT] = row.delta_wheel_left;
    v[DELTA_WHEEL_RIGHT] = row.delta_wheel_right;
    if let Some(pairs) = points {
        for (wheel, pair) in pairs.iter().enumerate() {
            for (which, p) in [&pair.tread, &pair.flange].into_iter().enumerate() {
                let at = |q| point_column(wheel, which, q);
                v[at(P_GAP)] = p.gap;
                v[at(P_R)] = p.r;
                v[at(P_DELTA)] = p.delta;
                v[at(P_AXLE_Y)] = p.axle_y;
                v[at(P_WHEEL_Y)] = p.wheel_y;
                v[at(P_DELTA_WHEEL)] = p.delta_wheel;
                v[at(P_CURVATURE_WHEEL)] = p.curvature_wheel;
                v[at(P_CURVATURE_RAIL)] = p.curvature_rail;
            }
        }
    }
    v
}

/// A Hertz shape to be replaced by `with_hertz`.
const NO_SHAPE: HertzShape = HertzShape { m_x: 0.0, m_y: 0.0, curvature_sum: 0.0, approach_factor: 0.0 };

/// The row of complete values (derived columns filled in), Hertz shapes computed.
fn row_of(v: &Values) -> TableRow {
    TableRow {
        y: v[Y],
        r_left: v[R_LEFT],
        r_right: v[R_RIGHT],
        delta_left: v[DELTA_LEFT],
        delta_right: v[DELTA_RIGHT],
        delta_wheel_left: v[DELTA_WHEEL_LEFT],
        delta_wheel_right: v[DELTA_WHEEL_RIGHT],
        roll: v[ROLL],
        z: v[Z],
        curvature_wheel_left: v[CURVATURE_WHEEL_LEFT],
        curvature_rail_left: v[CURVATURE_RAIL_LEFT],
        curvature_wheel_right: v[CURVATURE_WHEEL_RIGHT],
        curvature_rail_right: v[CURVATURE_RAIL_RIGHT],
        wheel_y_left: v[WHEEL_Y_LEFT],
        rail_y_left: v[RAIL_Y_LEFT],
        wheel_y_right: v[WHEEL_Y_RIGHT],
        rail_y_right: v[RAIL_Y_RIGHT],
        axle_y_left: v[AXLE_Y_LEFT],
        axle_y_right: v[AXLE_Y_RIGHT],
        hertz_left: NO_SHAPE,
        hertz_right: NO_SHAPE,
    }
    .with_hertz()
}

/// Both points of both wheels of complete values; a point where Hertz theory
/// does not apply takes its wheel's rigid-contact shape from `row`.
fn pairs_of(v: &Values, row: &TableRow) -> [PointPair; 2] {
    let point = |wheel: usize, which: usize| {
        let at = |q| v[point_column(wheel, which, q)];
        let fallback = if wheel == 0 { row.hertz_left } else { row.hertz_right };
        ContactPoint {
            gap: at(P_GAP),
            r: at(P_R),
            delta: at(P_DELTA),
            axle_y: at(P_AXLE_Y),
            wheel_y: at(P_WHEEL_Y),
            delta_wheel: at(P_DELTA_WHEEL),
            curvature_wheel: at(P_CURVATURE_WHEEL),
            curvature_rail: at(P_CURVATURE_RAIL),
            hertz: fallback,
        }
        .with_hertz(fallback)
    };
    [PointPair { tread: point(0, 0), flange: point(0, 1) }, PointPair { tread: point(1, 0), flange: point(1, 1) }]
}

// ---------------------------------------------------------------------------
// Fingerprint and provenance

/// The settings of a calculation as metadata keys and values, in a fixed
/// order: the canonical text of the fingerprint and the metadata lines.
fn settings(setup: &ContactSetup, options: &TableOptions) -> [(&'static str, f64); 9] {
    [
        ("gauge", setup.gauge),
        ("gauge_depth", setup.gauge_depth),
        ("rail_rotation", setup.rail_rotation),
        ("tape_circle_offset", setup.wheel_spacing.tape_circle_offset()),
        ("nominal_radius", setup.nominal_radius),
        ("smoothing", setup.curve.smoothing),
        ("max_slope_angle", setup.curve.max_slope_angle),
        ("table_ymax", options.ymax),
        ("table_step", options.step),
    ]
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Lower-case hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// A key for a table: the lower-case hex SHA-256 over the wheel and rail
/// profile files' bytes (each with its length) and a canonical text of the
/// settings (`key = value` lines of every [`ContactSetup`] number, the wheel
/// spacing as the tape-circle offset, and the [`TableOptions`], numbers in
/// shortest round-trip form). Equal inputs give equal keys; the railfmu
/// version is not part of it (it is metadata of its own).
pub fn source_fingerprint(wheel_bytes: &[u8], rail_bytes: &[u8], setup: &ContactSetup, options: &TableOptions) -> String {
    let mut h = Sha256::new();
    h.update(format!("{FORMAT_MARKER} source fingerprint 1\nwheel {} bytes\n", wheel_bytes.len()).as_bytes());
    h.update(wheel_bytes);
    h.update(format!("\nrail {} bytes\n", rail_bytes.len()).as_bytes());
    h.update(rail_bytes);
    h.update(b"\n");
    for (key, value) in settings(setup, options) {
        h.update(format!("{key} = {value}\n").as_bytes());
    }
    hex(&h.finalize())
}

/// A stable key of a table's contents, for checking that a table is the one
/// expected (e.g. an FMU's against its model description): the lower-case hex
/// SHA-256 of the text `railfmu contact table contents 1` and a line feed,
/// then little-endian 8-byte words: the number of rows, of columns per row
/// (19 for a one-point table, 51 with point pairs) and of jumps; `y0`,
/// `step` and `axle_height`; each row's numbers in the column order of
/// [`column_names`]; and each jump's side (0 left, 1 right) and its seven
/// numbers in the order of the `jump` metadata. Numbers enter by their
/// IEEE 754 bits (−0 and +0 differ). The Hertz shapes are left out: they
/// follow from the other numbers. A table written by [`write`] and read back
/// has the fingerprint of the original.
pub fn fingerprint(table: &ContactTable) -> String {
    let mut h = Sha256::new();
    h.update(format!("{FORMAT_MARKER} contents 1\n").as_bytes());
    let mut word = |w: u64| h.update(w.to_le_bytes());
    let with_points = !table.points.is_empty();
    let n_columns = if with_points { N_COLUMNS } else { ROW_COLUMNS };
    for count in [table.rows.len(), n_columns, table.jumps.len()] {
        word(count as u64);
    }
    for v in [table.y0, table.step, table.axle_height] {
        word(v.to_bits());
    }
    for (i, row) in table.rows.iter().enumerate() {
        let points = if with_points { Some(table.points.get(i).unwrap_or(&NO_POINTS)) } else { None };
        row_values(row, points)[..n_columns].iter().for_each(|v| word(v.to_bits()));
    }
    for j in &table.jumps {
        word(match j.side {
            Side::Left => 0,
            Side::Right => 1,
        });
        for v in [j.y, j.wheel_y_below, j.wheel_y_above, j.rail_y_below, j.rail_y_above, j.delta_below, j.delta_above] {
            word(v.to_bits());
        }
    }
    hex(&h.finalize())
}

/// The point pairs hashed for a row that has none in a table with some (NaN everywhere).
const NO_POINTS: [PointPair; 2] = {
    let p = ContactPoint {
        gap: f64::NAN,
        r: f64::NAN,
        delta: f64::NAN,
        axle_y: f64::NAN,
        wheel_y: f64::NAN,
        delta_wheel: f64::NAN,
        curvature_wheel: f64::NAN,
        curvature_rail: f64::NAN,
        hertz: NO_SHAPE,
    };
    [PointPair { tread: p, flange: p }; 2]
};

/// The file name of `path` as metadata: its last component, control
/// characters replaced by `_`, at most [`MAX_NAME_BYTES`].
fn file_name(path: &Path) -> String {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let mut out = String::new();
    for c in name.chars().map(|c| if c.is_control() { '_' } else { c }) {
        if out.len() + c.len_utf8() > MAX_NAME_BYTES {
            break;
        }
        out.push(c);
    }
    out
}

impl Provenance {
    /// The provenance of a table computed from the wheel and rail profile
    /// files at `wheel_path` and `rail_path` (only their names are kept),
    /// whose contents are `wheel_bytes` and `rail_bytes`, with `setup` and
    /// `options`, by this railfmu version.
    pub fn new(
        wheel_path: &Path,
        wheel_bytes: &[u8],
        rail_path: &Path,
        rail_bytes: &[u8],
        setup: &ContactSetup,
        options: &TableOptions,
    ) -> Self {
        Self {
            wheel_file: file_name(wheel_path),
            wheel_sha256: sha256_hex(wheel_bytes),
            rail_file: file_name(rail_path),
            rail_sha256: sha256_hex(rail_bytes),
            setup: *setup,
            options: *options,
            railfmu_version: env!("CARGO_PKG_VERSION").to_string(),
            source_fingerprint: source_fingerprint(wheel_bytes, rail_bytes, setup, options),
        }
    }

    /// Checks that the table comes from these profile files' bytes and its
    /// stated settings: both hashes, then the source fingerprint.
    pub fn check(&self, wheel_bytes: &[u8], rail_bytes: &[u8]) -> Result<(), TableFileError> {
        let same = |what, stated: &str, actual: String| {
            if stated == actual { Ok(()) } else { Err(TableFileError::Mismatch { what, stated: stated.to_string(), actual }) }
        };
        same("wheel_sha256", &self.wheel_sha256, sha256_hex(wheel_bytes))?;
        same("rail_sha256", &self.rail_sha256, sha256_hex(rail_bytes))?;
        same("source_fingerprint", &self.source_fingerprint, source_fingerprint(wheel_bytes, rail_bytes, &self.setup, &self.options))
    }
}

// ---------------------------------------------------------------------------
// Writing

/// Writes `table` in the format of this module, with `provenance` as
/// metadata when given. Refuses (before writing anything) a table the reader
/// would refuse: too few or too many rows, a value that is not finite or out
/// of its column's range, point pairs for some rows only, or a provenance
/// text that is not a plain name.
pub fn write<W: Write>(out: W, table: &ContactTable, provenance: Option<&Provenance>) -> Result<(), TableFileError> {
    check_writable(table, provenance)?;
    let mut out = std::io::BufWriter::new(out);
    let mut text = String::new();
    header_text(&mut text, table, provenance);
    out.write_all(text.as_bytes()).map_err(TableFileError::Write)?;
    let with_points = !table.points.is_empty();
    let n_columns = if with_points { N_COLUMNS } else { ROW_COLUMNS };
    for (i, row) in table.rows.iter().enumerate() {
        text.clear();
        let values = row_values(row, table.points.get(i));
        for (j, v) in values[..n_columns].iter().enumerate() {
            if j > 0 {
                text.push(',');
            }
            text.push_str(&v.to_string());
        }
        text.push('\n');
        out.write_all(text.as_bytes()).map_err(TableFileError::Write)?;
    }
    out.flush().map_err(TableFileError::Write)
}

/// Writes `table` to `path` (through a temporary file in the same folder,
/// renamed when complete, so that a reader never sees half a table).
pub fn write_path(path: &Path, table: &ContactTable, provenance: Option<&Provenance>) -> Result<(), TableFileError> {
    let in_file = |e: TableFileError| TableFileError::File { path: path.to_path_buf(), source: Box::new(e) };
    check_writable(table, provenance).map_err(in_file)?;
    let mut tmp_name = path.file_name().map(|n| n.to_os_string()).unwrap_or_default();
    tmp_name.push(format!(".tmp{}", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    let result = std::fs::File::create(&tmp)
        .map_err(TableFileError::Write)
        .and_then(|f| write(f, table, provenance))
        .and_then(|()| std::fs::rename(&tmp, path).map_err(TableFileError::Write));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(in_file)
}

fn not_writable(row: usize, column: &str, value: f64, allowed: String) -> TableFileError {
    TableFileError::NotWritable { row, column: column.to_string(), value, allowed }
}

fn check_writable(table: &ContactTable, provenance: Option<&Provenance>) -> Result<(), TableFileError> {
    let n = table.rows.len();
    if !(MIN_ROWS..=MAX_ROWS).contains(&n) {
        return Err(not_writable(n, "number of rows", n as f64, format!("{MIN_ROWS} to {MAX_ROWS} rows")));
    }
    if !table.points.is_empty() && table.points.len() != n {
        return Err(not_writable(table.points.len(), "point pairs", table.points.len() as f64, format!("none or one per row ({n})")));
    }
    let grid = [("y_first", table.y0, Quantity::Lateral), ("axle_height", table.axle_height, Quantity::Radius)];
    for (name, v, q) in grid {
        if !(v.is_finite() && q.allows(v)) {
            return Err(not_writable(0, name, v, q.allowed().to_string()));
        }
    }
    if !(table.step.is_finite() && table.step > 0.0) {
        return Err(not_writable(0, "y_step", table.step, "a positive step".into()));
    }
    let n_columns = if table.points.is_empty() { ROW_COLUMNS } else { N_COLUMNS };
    let mut previous = f64::NEG_INFINITY;
    for (i, row) in table.rows.iter().enumerate() {
        let values = row_values(row, table.points.get(i));
        for (c, &v) in columns()[..n_columns].iter().zip(&values[..n_columns]) {
            if !(v.is_finite() && c.quantity.allows(v)) {
                return Err(not_writable(i, &c.name, v, c.quantity.allowed().to_string()));
            }
        }
        if !(row.y > previous) {
            return Err(not_writable(i, "y", row.y, "strictly increasing".into()));
        }
        previous = row.y;
    }
    for (i, j) in table.jumps.iter().enumerate() {
        let v = [j.y, j.wheel_y_below, j.wheel_y_above, j.rail_y_below, j.rail_y_above, j.delta_below, j.delta_above];
        if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
            return Err(not_writable(i, "jump", *bad, "finite numbers".into()));
        }
    }
    if let Some(p) = provenance {
        check_provenance_text(p).map_err(|(key, reason)| not_writable(0, key, f64::NAN, reason))?;
    }
    Ok(())
}

/// Checks the texts of a provenance: plain names, hex hashes.
fn check_provenance_text(p: &Provenance) -> Result<(), (&'static str, String)> {
    for (key, text) in [("wheel_file", &p.wheel_file), ("rail_file", &p.rail_file), ("railfmu_version", &p.railfmu_version)] {
        check_name(text).map_err(|r| (key, r))?;
    }
    for (key, text) in [("wheel_sha256", &p.wheel_sha256), ("rail_sha256", &p.rail_sha256), ("source_fingerprint", &p.source_fingerprint)] {
        check_hash(text).map_err(|r| (key, r))?;
    }
    Ok(())
}

fn check_name(text: &str) -> Result<(), String> {
    if text.is_empty() || text.len() > MAX_NAME_BYTES {
        return Err(format!("{} bytes; allowed 1 to MAX_NAME_BYTES = {MAX_NAME_BYTES}", text.len()));
    }
    if text.chars().any(|c| c.is_control() || c == '/' || c == '\\') || text.trim() != text {
        return Err("allowed a plain file name: no folder, no control characters, no surrounding spaces".into());
    }
    Ok(())
}

fn check_hash(text: &str) -> Result<(), String> {
    if text.len() == 64 && text.bytes().all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b)) {
        Ok(())
    } else {
        Err("allowed 64 lower-case hexadecimal digits (SHA-256)".into())
    }
}

fn side_name(side: Side) -> &'static str {
    match side {
        Side::Left => "left",
        Side::Right => "right",
    }
}

/// The comment lines and the header row.
fn header_text(text: &mut String, table: &ContactTable, provenance: Option<&Provenance>) {
    use std::fmt::Write as _;
    let _ = writeln!(text, "# {FORMAT_MARKER}, format {FORMAT_VERSION}");
    text.push_str("# Contact functions of one wheelset over its lateral displacement y; SI units (m, rad, 1/m).\n");
    let _ = writeln!(text, "# y_first = {}", table.y0);
    let _ = writeln!(text, "# y_step = {}", table.step);
    let _ = writeln!(text, "# rows = {}", table.rows.len());
    let _ = writeln!(text, "# axle_height = {}", table.axle_height);
    let _ = writeln!(text, "# fingerprint = {}", fingerprint(table));
    if let Some(p) = provenance {
        let _ = writeln!(text, "# wheel_file = {}", p.wheel_file);
        let _ = writeln!(text, "# wheel_sha256 = {}", p.wheel_sha256);
        let _ = writeln!(text, "# rail_file = {}", p.rail_file);
        let _ = writeln!(text, "# rail_sha256 = {}", p.rail_sha256);
        for (key, value) in settings(&p.setup, &p.options) {
            let _ = writeln!(text, "# {key} = {value}");
        }
        let _ = writeln!(text, "# railfmu_version = {}", p.railfmu_version);
        let _ = writeln!(text, "# source_fingerprint = {}", p.source_fingerprint);
    }
    for j in &table.jumps {
        let _ = writeln!(
            text,
            "# jump = {} {} {} {} {} {} {} {}",
            side_name(j.side),
            j.y,
            j.wheel_y_below,
            j.wheel_y_above,
            j.rail_y_below,
            j.rail_y_above,
            j.delta_below,
            j.delta_above
        );
    }
    let n_columns = if table.points.is_empty() { ROW_COLUMNS } else { N_COLUMNS };
    text.push_str(&column_names()[..n_columns].join(","));
    text.push('\n');
}

// ---------------------------------------------------------------------------
// Reading: lines

/// Bounded line reader: at most [`MAX_LINE_BYTES`] per line and
/// [`MAX_FILE_BYTES`] in all.
struct Lines<R> {
    inner: BufReader<R>,
    buf: Vec<u8>,
    line: usize,
    total: u64,
}

impl<R: Read> Lines<R> {
    fn new(input: R) -> Self {
        Self { inner: BufReader::new(input), buf: Vec::new(), line: 0, total: 0 }
    }

    /// The next line without its end, or `None` at the end of the input.
    fn next_line(&mut self) -> Result<Option<&str>, TableFileError> {
        self.buf.clear();
        let limit = MAX_LINE_BYTES as u64 + 2; // the line, "\r\n", one more to see an overlong line
        let n = (&mut self.inner)
            .take(limit)
            .read_until(b'\n', &mut self.buf)
            .map_err(|source| TableFileError::Read { line: self.line + 1, source })?;
        if n == 0 {
            return Ok(None);
        }
        self.line += 1;
        self.total += n as u64;
        if self.total > MAX_FILE_BYTES {
            return Err(TableFileError::FileTooLarge { limit: MAX_FILE_BYTES, value: self.total });
        }
        if self.buf.last() == Some(&b'\n') {
            self.buf.pop();
        }
        if self.buf.last() == Some(&b'\r') {
            self.buf.pop();
        }
        if self.buf.len() > MAX_LINE_BYTES {
            return Err(TableFileError::LineTooLong { line: self.line, limit: MAX_LINE_BYTES, value: self.buf.len() });
        }
        let text = std::str::from_utf8(&self.buf).map_err(|_| TableFileError::NotText { line: self.line })?;
        Ok(Some(if self.line == 1 { text.trim_start_matches('\u{feff}') } else { text }))
    }
}

/// At most 80 characters of `text`, for messages.
fn shortened(text: &str) -> String {
    let mut out: String = text.chars().take(80).collect();
    if out.len() < text.len() {
        out.push('…');
    }
    out
}

// ---------------------------------------------------------------------------
// Reading: metadata

const GRID_KEYS: [&str; 6] = ["y_first", "y_step", "rows", "axle_height", "tape_circle_offset", "fingerprint"];
const PROVENANCE_KEYS: [&str; 14] = [
    "wheel_file",
    "wheel_sha256",
    "rail_file",
    "rail_sha256",
    "gauge",
    "gauge_depth",
    "rail_rotation",
    "nominal_radius",
    "smoothing",
    "max_slope_angle",
    "table_ymax",
    "table_step",
    "railfmu_version",
    "source_fingerprint",
];
const JUMP_KEY: &str = "jump";

fn known_keys() -> String {
    GRID_KEYS.iter().chain(&PROVENANCE_KEYS).chain(std::iter::once(&JUMP_KEY)).copied().collect::<Vec<_>>().join(", ")
}

/// The comment block: metadata with the line of each key, the jumps, and
/// the header row.
struct Header {
    metadata: TableMetadata,
    jumps: Vec<(usize, Jump)>,
    /// The line of the stated content fingerprint.
    fingerprint_line: Option<usize>,
    /// The header row and its line (None when the file ends before it).
    columns: Option<(usize, String)>,
    /// Line of the last line read.
    last_line: usize,
}

/// `# key = value` → (key, value) when the key has the form of one.
fn key_value(comment: &str) -> Option<(&str, &str)> {
    let (key, value) = comment.split_once('=')?;
    let key = key.trim();
    let is_key = !key.is_empty() && key.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_');
    is_key.then(|| (key, value.trim()))
}

fn marker_version(line: &str) -> Result<u32, TableFileError> {
    let no_marker = || TableFileError::NoMarker { found: shortened(line) };
    let rest = line.strip_prefix('#').ok_or_else(no_marker)?.trim();
    let rest = rest.strip_prefix(FORMAT_MARKER).ok_or_else(no_marker)?;
    let version = rest.trim_start().strip_prefix(',').ok_or_else(no_marker)?.trim().strip_prefix("format").ok_or_else(no_marker)?.trim();
    match version.parse::<u32>() {
        Ok(FORMAT_VERSION) => Ok(FORMAT_VERSION),
        _ => Err(TableFileError::UnsupportedVersion { found: shortened(version), supported: FORMAT_VERSION }),
    }
}

fn read_header<R: Read>(lines: &mut Lines<R>) -> Result<Header, TableFileError> {
    let first = lines.next_line()?.ok_or(TableFileError::NoMarker { found: String::new() })?;
    let format_version = marker_version(first)?;
    let mut values: HashMap<&'static str, (usize, String)> = HashMap::new();
    let mut jump_lines = Vec::new();
    let mut comments = 1;
    let columns = loop {
        let line = lines.line + 1;
        let Some(text) = lines.next_line()? else { break None };
        let text = text.trim();
        if text.is_empty() {
            continue;
        }
        let Some(comment) = text.strip_prefix('#') else { break Some((line, text.to_string())) };
        comments += 1;
        if comments > MAX_COMMENT_LINES {
            return Err(TableFileError::TooManyComments { line, limit: MAX_COMMENT_LINES, value: comments });
        }
        let Some((key, value)) = key_value(comment) else { continue };
        if key == JUMP_KEY {
            jump_lines.push((line, parse_jump(line, value)?));
            continue;
        }
        let Some(&known) = GRID_KEYS.iter().chain(&PROVENANCE_KEYS).find(|k| **k == key) else {
            return Err(TableFileError::UnknownKey { line, key: key.to_string(), known: known_keys() });
        };
        if let Some((first, _)) = values.insert(known, (line, value.to_string())) {
            return Err(TableFileError::Metadata { line, key: key.to_string(), reason: format!("given twice (also on line {first})") });
        }
    };
    let metadata = metadata_of(format_version, &values)?;
    let fingerprint_line = values.get("fingerprint").map(|(line, _)| *line);
    Ok(Header { metadata, jumps: jump_lines, fingerprint_line, columns, last_line: lines.line })
}

fn metadata_error(line: usize, key: &str, reason: impl Into<String>) -> TableFileError {
    TableFileError::Metadata { line, key: key.to_string(), reason: reason.into() }
}

/// A metadata number: finite and allowed by `ok`.
fn metadata_number(
    values: &HashMap<&'static str, (usize, String)>,
    key: &'static str,
    ok: impl Fn(f64) -> bool,
    allowed: &str,
) -> Result<Option<f64>, TableFileError> {
    let Some((line, text)) = values.get(key) else { return Ok(None) };
    let v: f64 = text.parse().map_err(|_| metadata_error(*line, key, format!("`{}` is not a number", shortened(text))))?;
    if !(v.is_finite() && ok(v)) {
        return Err(metadata_error(*line, key, format!("{v} is out of range (allowed {allowed})")));
    }
    Ok(Some(v))
}

fn metadata_of(format_version: u32, values: &HashMap<&'static str, (usize, String)>) -> Result<TableMetadata, TableFileError> {
    let y_first = metadata_number(values, "y_first", |v| Quantity::Lateral.allows(v), Quantity::Lateral.allowed())?;
    let y_step = metadata_number(values, "y_step", |v| v > 0.0 && v < 0.2, "0 < step < 0.2 m")?;
    let rows = match values.get("rows") {
        None => None,
        Some((line, text)) => Some(text.parse::<usize>().ok().filter(|n| (MIN_ROWS..=MAX_ROWS).contains(n)).ok_or_else(|| {
            metadata_error(*line, "rows", format!("`{}`: allowed a count from {MIN_ROWS} to {MAX_ROWS}", shortened(text)))
        })?),
    };
    let axle_height = metadata_number(values, "axle_height", |v| Quantity::Radius.allows(v), "0.05 m < height < 2 m")?;
    let tape_circle_offset = metadata_number(values, "tape_circle_offset", |v| v > 0.1 && v < 2.0, "0.1 m < offset < 2 m")?;
    let fingerprint = match values.get("fingerprint") {
        None => None,
        Some((line, text)) => {
            check_hash(text).map_err(|reason| metadata_error(*line, "fingerprint", format!("`{}`: {reason}", shortened(text))))?;
            Some(text.clone())
        }
    };
    let provenance = provenance_of(values, tape_circle_offset)?;
    Ok(TableMetadata { format_version, y_first, y_step, rows, axle_height, tape_circle_offset, fingerprint, provenance })
}

fn provenance_of(
    values: &HashMap<&'static str, (usize, String)>,
    tape_circle_offset: Option<f64>,
) -> Result<Option<Provenance>, TableFileError> {
    let Some(&(line, _)) = PROVENANCE_KEYS.iter().filter_map(|k| values.get(k)).min_by_key(|(l, _)| *l) else { return Ok(None) };
    let missing: Vec<&str> =
        PROVENANCE_KEYS.iter().chain(std::iter::once(&"tape_circle_offset")).copied().filter(|k| !values.contains_key(k)).collect();
    if let Some(first) = missing.first() {
        return Err(metadata_error(
            line,
            first,
            format!(
                "missing; a provenance needs all of {} and tape_circle_offset (missing: {})",
                PROVENANCE_KEYS.join(", "),
                missing.join(", ")
            ),
        ));
    }
    let text = |key: &'static str, check: fn(&str) -> Result<(), String>| -> Result<String, TableFileError> {
        let (line, value) = &values[key];
        check(value).map_err(|reason| metadata_error(*line, key, format!("`{}`: {reason}", shortened(value))))?;
        Ok(value.clone())
    };
    let any = |_: f64| true;
    let number = |key| metadata_number(values, key, any, "").map(|v| v.unwrap_or(f64::NAN));
    let offset = tape_circle_offset.unwrap_or(f64::NAN);
    let setup = ContactSetup {
        gauge: number("gauge")?,
        gauge_depth: number("gauge_depth")?,
        rail_rotation: number("rail_rotation")?,
        wheel_spacing: WheelSpacing::TapeCircles { distance: 2.0 * offset },
        nominal_radius: number("nominal_radius")?,
        curve: CurveOptions {
            smoothing: metadata_number(values, "smoothing", |v| v >= 0.0, "λ ≥ 0 m³")?.unwrap_or(f64::NAN),
            max_slope_angle: metadata_number(
                values,
                "max_slope_angle",
                |v| v > 0.0 && v <= std::f64::consts::FRAC_PI_2,
                "0 < angle ≤ π/2 rad",
            )?
            .unwrap_or(f64::NAN),
        },
    };
    if let Err(super::error::GeometryError::InvalidParameter { name, value, allowed }) = setup.validate() {
        let key = if name == "wheel spacing" { "tape_circle_offset" } else { name };
        let line = values.get(key).map_or(line, |(l, _)| *l);
        return Err(metadata_error(line, key, format!("{value} is out of range (allowed {allowed})")));
    }
    let options = TableOptions { ymax: number("table_ymax")?, step: number("table_step")? };
    if let Err(super::error::GeometryError::InvalidParameter { name, value, allowed }) = options.validate() {
        let key = if name == "ymax" { "table_ymax" } else { "table_step" };
        return Err(metadata_error(values[key].0, key, format!("{value} is out of range (allowed {allowed})")));
    }
    Ok(Some(Provenance {
        wheel_file: text("wheel_file", check_name)?,
        wheel_sha256: text("wheel_sha256", check_hash)?,
        rail_file: text("rail_file", check_name)?,
        rail_sha256: text("rail_sha256", check_hash)?,
        setup,
        options,
        railfmu_version: text("railfmu_version", check_name)?,
        source_fingerprint: text("source_fingerprint", check_hash)?,
    }))
}

fn parse_jump(line: usize, value: &str) -> Result<Jump, TableFileError> {
    let bad = |reason: String| metadata_error(line, JUMP_KEY, reason);
    let fields: Vec<&str> = value.split_whitespace().collect();
    if fields.len() != 8 {
        return Err(bad(format!(
            "{} fields; allowed `SIDE Y WHEEL_Y_BELOW WHEEL_Y_ABOVE RAIL_Y_BELOW RAIL_Y_ABOVE DELTA_BELOW DELTA_ABOVE` (8 fields)",
            fields.len()
        )));
    }
    let side = match fields[0] {
        "left" => Side::Left,
        "right" => Side::Right,
        other => return Err(bad(format!("side `{}`: allowed `left` or `right`", shortened(other)))),
    };
    let mut v = [0.0; 7];
    for (i, (x, f)) in v.iter_mut().zip(&fields[1..]).enumerate() {
        *x = f
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| bad(format!("field {}: `{}` is not a finite number", i + 2, shortened(f))))?;
    }
    let [y, wheel_y_below, wheel_y_above, rail_y_below, rail_y_above, delta_below, delta_above] = v;
    let checks = [
        (y, Quantity::Lateral),
        (wheel_y_below, Quantity::ProfileY),
        (wheel_y_above, Quantity::ProfileY),
        (rail_y_below, Quantity::ProfileY),
        (rail_y_above, Quantity::ProfileY),
        (delta_below, Quantity::Angle),
        (delta_above, Quantity::Angle),
    ];
    if let Some((i, (x, q))) = checks.iter().enumerate().find(|(_, (x, q))| !q.allows(*x)) {
        return Err(bad(format!("field {}: {x} is out of range (allowed {})", i + 2, q.allowed())));
    }
    Ok(Jump { side, y, wheel_y_below, wheel_y_above, rail_y_below, rail_y_above, delta_below, delta_above })
}

// ---------------------------------------------------------------------------
// Reading: columns and rows

/// The header row: for each field, the index of its known column.
struct Layout {
    line: usize,
    order: Vec<usize>,
    present: [bool; N_COLUMNS],
}

impl Layout {
    fn has_points(&self) -> bool {
        self.present[ROW_COLUMNS..].iter().any(|p| *p)
    }
}

fn layout_of(line: usize, text: &str) -> Result<Layout, TableFileError> {
    let count = text.split(',').count();
    if count > MAX_COLUMNS {
        return Err(TableFileError::TooManyColumns { line, limit: MAX_COLUMNS, value: count });
    }
    let mut order = Vec::with_capacity(count);
    let mut present = [false; N_COLUMNS];
    for (i, name) in text.split(',').map(str::trim).enumerate() {
        let Some(index) = columns().iter().position(|c| c.name == name) else {
            return Err(TableFileError::UnknownColumn { line, position: i + 1, name: shortened(name), known: column_names().join(", ") });
        };
        if present[index] {
            return Err(TableFileError::DuplicateColumn { line, position: i + 1, name: name.to_string() });
        }
        present[index] = true;
        order.push(index);
    }
    let layout = Layout { line, order, present };
    let mut needed = vec![(Need::Required, names_with(Need::Required))];
    if layout.has_points() {
        needed.push((Need::PointRequired, names_with(Need::PointRequired)));
    }
    for (need, names) in needed {
        if let Some(c) = columns().iter().enumerate().find(|(i, c)| c.need == need && !layout.present[*i]) {
            return Err(TableFileError::MissingColumn { line, name: c.1.name.clone(), required: names.join(", ") });
        }
    }
    Ok(layout)
}

/// Reads the data rows: every value finite and in its column's range, `y`
/// strictly increasing; absent columns NaN.
fn read_rows<R: Read>(lines: &mut Lines<R>, layout: &Layout) -> Result<Vec<(usize, Values)>, TableFileError> {
    let mut rows: Vec<(usize, Values)> = Vec::new();
    loop {
        let line = lines.line + 1;
        let Some(text) = lines.next_line()? else { break };
        let text = text.trim();
        if text.is_empty() {
            continue;
        }
        if text.starts_with('#') {
            return Err(TableFileError::CommentAfterHeader { line });
        }
        if rows.len() == MAX_ROWS {
            return Err(TableFileError::TooManyRows { line, limit: MAX_ROWS, value: rows.len() + 1 });
        }
        let found = text.split(',').count();
        if found != layout.order.len() {
            return Err(TableFileError::FieldCount { line, expected: layout.order.len(), found });
        }
        let mut values = [f64::NAN; N_COLUMNS];
        for (&index, text) in layout.order.iter().zip(text.split(',')) {
            let column = &columns()[index];
            let v = text.trim().parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| TableFileError::NotANumber {
                line,
                column: column.name.clone(),
                text: shortened(text.trim()),
            })?;
            if !column.quantity.allows(v) {
                return Err(TableFileError::OutOfRange { line, column: column.name.clone(), value: v, allowed: column.quantity.allowed() });
            }
            values[index] = v;
        }
        if let Some((_, previous)) = rows.last() {
            if !(values[Y] > previous[Y]) {
                return Err(TableFileError::NotIncreasing { line, value: values[Y], previous: previous[Y] });
            }
        }
        rows.push((line, values));
    }
    Ok(rows)
}

/// The grid (first abscissa, step) stated or from the rows, checked uniform.
fn grid_of(meta: &TableMetadata, rows: &[(usize, Values)]) -> Result<(f64, f64), TableFileError> {
    let n = rows.len();
    let (first, last) = (rows[0].1[Y], rows[n - 1].1[Y]);
    let y0 = meta.y_first.unwrap_or(first);
    let step = meta.y_step.unwrap_or((last - y0) / (n - 1) as f64);
    for (i, (line, v)) in rows.iter().enumerate() {
        let expected = y0 + i as f64 * step;
        if !((v[Y] - expected).abs() <= GRID_TOLERANCE * step) {
            return Err(TableFileError::NonUniform { line: *line, value: v[Y], expected, tolerance: GRID_TOLERANCE });
        }
    }
    Ok((y0, step))
}

/// Fills the absent optional columns of every row (see the module docs).
fn derive_columns(layout: &Layout, meta: &TableMetadata, rows: &mut [(usize, Values)]) -> Result<(), TableFileError> {
    let has = |i: usize| layout.present[i];
    let offset = |name: &str| {
        meta.tape_circle_offset.ok_or_else(|| TableFileError::CannotDerive {
            line: layout.line,
            name: name.to_string(),
            reason: "give the column, or the metadata `tape_circle_offset` (axle_y = tape_circle_offset + wheel_y)".into(),
        })
    };
    let axle = [(AXLE_Y_LEFT, WHEEL_Y_LEFT), (AXLE_Y_RIGHT, WHEEL_Y_RIGHT)];
    let offsets: Vec<Option<f64>> =
        axle.iter().map(|&(a, _)| if has(a) { Ok(None) } else { offset(&columns()[a].name).map(Some) }).collect::<Result<_, _>>()?;
    let points = layout.has_points();
    let mut point_offsets = [[None; 2]; 2];
    if points {
        for (wheel, offsets) in point_offsets.iter_mut().enumerate() {
            for (which, o) in offsets.iter_mut().enumerate() {
                let a = point_column(wheel, which, P_AXLE_Y);
                if !has(a) {
                    *o = Some(offset(&columns()[a].name)?);
                }
            }
        }
    }
    for (_, v) in rows.iter_mut() {
        for i in [WHEEL_Y_LEFT, RAIL_Y_LEFT, WHEEL_Y_RIGHT, RAIL_Y_RIGHT] {
            if !has(i) {
                v[i] = 0.0;
            }
        }
        for (&(a, w), o) in axle.iter().zip(&offsets) {
            if let Some(o) = o {
                v[a] = o + v[w];
            }
        }
        // δ_left = δ_wheel,left + φ, δ_right = δ_wheel,right − φ.
        if !has(DELTA_WHEEL_LEFT) {
            v[DELTA_WHEEL_LEFT] = v[DELTA_LEFT] - v[ROLL];
        }
        if !has(DELTA_WHEEL_RIGHT) {
            v[DELTA_WHEEL_RIGHT] = v[DELTA_RIGHT] + v[ROLL];
        }
        if !points {
            continue;
        }
        for wheel in 0..2 {
            let roll_sign = if wheel == 0 { -1.0 } else { 1.0 };
            for which in 0..2 {
                let at = |q| point_column(wheel, which, q);
                if !has(at(P_WHEEL_Y)) {
                    v[at(P_WHEEL_Y)] = 0.0;
                }
                if let Some(o) = point_offsets[wheel][which] {
                    v[at(P_AXLE_Y)] = o + v[at(P_WHEEL_Y)];
                }
                if !has(at(P_DELTA_WHEEL)) {
                    v[at(P_DELTA_WHEEL)] = v[at(P_DELTA)] + roll_sign * v[ROLL];
                }
            }
        }
    }
    Ok(())
}

/// Checks that one point of each wheel is the rigid contact in every row.
fn check_rigid_points(rows: &[(usize, Values)]) -> Result<(), TableFileError> {
    for (line, v) in rows {
        for wheel in 0..2 {
            let (tread, flange) = (point_column(wheel, 0, P_GAP), point_column(wheel, 1, P_GAP));
            if !(v[tread].min(v[flange]) <= RIGID_GAP_TOLERANCE) {
                return Err(TableFileError::NoRigidPoint {
                    line: *line,
                    tread: columns()[tread].name.clone(),
                    flange: columns()[flange].name.clone(),
                    tolerance: RIGID_GAP_TOLERANCE,
                });
            }
        }
    }
    Ok(())
}

/// Mean rolling radius at `y = 0`, interpolated (clamped to the table).
fn central_radius(table: &ContactTable) -> f64 {
    let c = table.eval(0.0).row;
    0.5 * (c.r_left + c.r_right)
}

fn table_of(header: Header, layout: &Layout, mut rows: Vec<(usize, Values)>) -> Result<ContactTable, TableFileError> {
    let meta = &header.metadata;
    if rows.len() < MIN_ROWS {
        return Err(TableFileError::TooFewRows { line: header.last_line.max(layout.line), limit: MIN_ROWS, value: rows.len() });
    }
    if let Some(n) = meta.rows.filter(|n| *n != rows.len()) {
        return Err(metadata_error(layout.line, "rows", format!("states {n} rows, the file has {}", rows.len())));
    }
    let (y0, step) = grid_of(meta, &rows)?;
    derive_columns(layout, meta, &mut rows)?;
    if layout.has_points() {
        check_rigid_points(&rows)?;
    }
    let (ylo, yhi) = (rows[0].1[Y], rows[rows.len() - 1].1[Y]);
    let mut jumps = Vec::with_capacity(header.jumps.len());
    for (line, j) in header.jumps {
        if !(j.y >= ylo && j.y <= yhi) {
            return Err(metadata_error(line, JUMP_KEY, format!("y = {} m lies outside the table ({ylo} … {yhi} m)", j.y)));
        }
        jumps.push(j);
    }
    jumps.sort_by(|a, b| a.y.total_cmp(&b.y));
    // The Hertz shapes are most of the work: in parallel (each row on its own, the result the same).
    let table_rows: Vec<TableRow> = rows.par_iter().map(|(_, v)| row_of(v)).collect();
    let points =
        if layout.has_points() { rows.par_iter().zip(&table_rows).map(|((_, v), r)| pairs_of(v, r)).collect() } else { Vec::new() };
    let mut table = ContactTable::from_parts(y0, step, table_rows, jumps, f64::NAN, points);
    let r0 = central_radius(&table);
    if !layout.present[Z] {
        for row in &mut table.rows {
            row.z = -(0.5 * (row.r_left + row.r_right) - r0);
        }
        table.refresh_slopes();
    }
    table.axle_height = meta.axle_height.unwrap_or(r0);
    if let (Some(stated), Some(line)) = (&meta.fingerprint, header.fingerprint_line) {
        let actual = fingerprint(&table);
        if *stated != actual {
            return Err(metadata_error(
                line,
                "fingerprint",
                format!(
                    "states {stated}, the table read gives {actual}: the numbers were changed after writing (remove the line to accept an edited table)"
                ),
            ));
        }
    }
    Ok(table)
}

/// Reads a table file from `input` (see the module docs for the format and
/// what is refused), returning the table and what its metadata say.
pub fn read<R: Read>(input: R) -> Result<(ContactTable, TableMetadata), TableFileError> {
    let mut lines = Lines::new(input);
    let mut header = read_header(&mut lines)?;
    let (line, text) = header.columns.take().ok_or(TableFileError::NoHeader { line: header.last_line })?;
    let layout = layout_of(line, &text)?;
    let rows = read_rows(&mut lines, &layout)?;
    header.last_line = lines.line;
    let metadata = header.metadata.clone();
    let table = table_of(header, &layout, rows)?;
    Ok((table, metadata))
}

/// Reads only the metadata lines of a table file (stops at the header row),
/// e.g. to compare its [`TableMetadata::fingerprint`] or
/// [`TableMetadata::source_fingerprint`] with an expected key.
pub fn read_metadata<R: Read>(input: R) -> Result<TableMetadata, TableFileError> {
    Ok(read_header(&mut Lines::new(input))?.metadata)
}

fn open_bounded(path: &Path) -> Result<std::fs::File, TableFileError> {
    let file = std::fs::File::open(path).map_err(TableFileError::Open)?;
    let len = file.metadata().map_err(TableFileError::Open)?.len();
    if len > MAX_FILE_BYTES {
        return Err(TableFileError::FileTooLarge { limit: MAX_FILE_BYTES, value: len });
    }
    Ok(file)
}

/// [`read`] from a file; errors name the file.
pub fn read_path(path: &Path) -> Result<(ContactTable, TableMetadata), TableFileError> {
    open_bounded(path).and_then(read).map_err(|e| TableFileError::File { path: path.to_path_buf(), source: Box::new(e) })
}

/// [`read_metadata`] from a file; errors name the file.
pub fn read_metadata_path(path: &Path) -> Result<TableMetadata, TableFileError> {
    open_bounded(path).and_then(read_metadata).map_err(|e| TableFileError::File { path: path.to_path_buf(), source: Box::new(e) })
}
