//! The one error type of the track layer.

use std::path::PathBuf;

/// Everything that can go wrong when a track is described, read or built.
///
/// Each variant names what a user has to change: the section (counted from
/// 1, as in the file), the field, the value found and what is allowed; or the
/// file, line and reason.
#[derive(Debug, thiserror::Error)]
pub enum TrackError {
    /// A field of a section has a value outside what is allowed.
    #[error("section {index} ({kind}): `{field}` = {value} is not allowed: {allowed}")]
    Section {
        /// Position of the section in the layout, counted from 1.
        index: usize,
        /// Its kind (`tangent`, `transition`, `curve`).
        kind: &'static str,
        /// The offending field.
        field: &'static str,
        /// The value found.
        value: String,
        /// What the field accepts.
        allowed: String,
    },
    /// A top-level field of a track description has a value outside what is allowed.
    #[error("track: `{field}` = {value} is not allowed: {allowed}")]
    Field {
        /// The offending field.
        field: &'static str,
        /// The value found.
        value: String,
        /// What the field accepts.
        allowed: String,
    },
    /// A transition has no tangent or curve after it to ramp towards.
    #[error("section {index} (transition): {reason}")]
    Transition {
        /// Position of the transition in the layout, counted from 1.
        index: usize,
        /// Why it cannot be resolved.
        reason: String,
    },
    /// A field of the irregularity table has a value outside what is allowed.
    #[error("irregularity: `{field}` = {value} is not allowed: {allowed}")]
    Irregularity {
        /// The offending field.
        field: &'static str,
        /// The value found.
        value: String,
        /// What the field accepts.
        allowed: String,
    },
    /// A line of a measured alignment file cannot be used.
    #[error("{}:{line}: {reason}", path.display())]
    AlignmentFile {
        /// The file.
        path: PathBuf,
        /// Line number, counted from 1 (0 for the file as a whole).
        line: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// A file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// A track description is not valid TOML or does not fit the format.
    #[error("{}: {message}", path.display())]
    Syntax {
        /// The file (or `<string>`).
        path: PathBuf,
        /// The parser's message, with line and column.
        message: String,
    },
}

impl TrackError {
    /// Where in a track description this error is, as the path of the field
    /// inside the description (`section[2].radius`, `irregularity.seed`,
    /// `irregularity.file 'y0.csv'` with the file as `file` names it; empty
    /// for the description as a whole), and what is wrong with it. A vehicle
    /// file prefixes the path with `track.`.
    pub fn locate(&self, file: Option<&std::path::Path>) -> (String, String) {
        let file_field = || match file {
            Some(f) => format!("irregularity.file '{}'", f.display()),
            None => "irregularity.file".to_string(),
        };
        match self {
            Self::Section { index, kind, field, value, allowed } => {
                (format!("section[{index}].{field}"), format!("{value} is not allowed in a {kind}: {allowed}"))
            }
            Self::Field { field, value, allowed } => ((*field).to_string(), format!("{value} is not allowed: {allowed}")),
            Self::Transition { index, reason } => (format!("section[{index}]"), format!("transition: {reason}")),
            Self::Irregularity { field, value, allowed } => (format!("irregularity.{field}"), format!("{value} is not allowed: {allowed}")),
            Self::AlignmentFile { path, line: 0, reason } => (file_field(), format!("{}: {reason}", path.display())),
            Self::AlignmentFile { path, line, reason } => (file_field(), format!("{} line {line}: {reason}", path.display())),
            Self::Io { path, source } => (file_field(), format!("cannot read {}: {source}", path.display())),
            Self::Syntax { message, .. } => (String::new(), message.clone()),
        }
    }
}
