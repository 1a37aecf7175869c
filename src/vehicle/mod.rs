//! Vehicles: the description file, its validation, the built-in vehicles and
//! the assembly into coordinates and compatibility rows (docs/EQUATIONS.md §4).
//!
//! ```
//! use railfmu::vehicle;
//! let mut desc = vehicle::load("wickens-three-axle").unwrap();
//! desc.set("kyd", 0.1e6).unwrap();
//! let asm = vehicle::Assembly::new(&desc).unwrap();
//! assert_eq!(asm.coords.len(), 9); // y, ψ of three wheelsets; y, φ, ψ of the body
//! ```

mod assembly;
pub mod builtin;
mod description;
mod params;
pub mod units;
mod validate;

pub use assembly::{Assembly, Body, Characteristic, Coordinate, Element, NonlinearElement, Wheelset};
pub use description::{
    BodySpec, ContactSpec, Description, Direction, ElementKind, ElementSpec, Freedom, Metadata, ModelKind, OneOrMany, ParameterSpec,
    SolverMethod, SolverSpec, Value, WheelsetSpec,
};
pub use params::{Formula, Params};

use std::path::Path;

/// Why a vehicle could not be read or built. Every message names the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VehicleError {
    /// The file is not valid TOML or does not match the format.
    #[error("{source_name}: {message}")]
    Syntax {
        /// File name or built-in name.
        source_name: String,
        /// What the TOML reader said (with line and column).
        message: String,
    },
    /// A field has a value that is not allowed.
    #[error("{field}: {message}")]
    Field {
        /// Path of the field, e.g. `element[2] 'kyd front'.b`.
        field: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// Neither a built-in name nor a readable file.
    #[error("'{0}' is neither a built-in vehicle ({1}) nor a readable file: {2}")]
    NotFound(String, String, String),
}

impl VehicleError {
    /// An error about `field` (a vehicle-file field or a command-line option).
    pub fn field(field: impl Into<String>, message: impl Into<String>) -> Self {
        VehicleError::Field { field: field.into(), message: message.into() }
    }
}

impl Description {
    /// Reads a description from TOML text; `source_name` appears in errors.
    /// A text longer than [`crate::limits::MAX_VEHICLE_FILE_BYTES`] is
    /// refused before it is parsed.
    pub fn from_toml(text: &str, source_name: &str) -> Result<Description, VehicleError> {
        let limit = crate::limits::MAX_VEHICLE_FILE_BYTES;
        if text.len() as u64 > limit {
            return Err(too_large(source_name, text.len() as u64));
        }
        let d: Description = toml::from_str(text).map_err(|e| VehicleError::Syntax {
            source_name: source_name.to_string(),
            message: shortened_lines(e.to_string().trim_end()),
        })?;
        // Validate everything now, so that a bad file fails where it is read.
        d.assemble()?;
        Ok(d)
    }

    /// Validates the description and reduces it to numbers: the one
    /// validation every command, the exporter and the FMU run. Besides the
    /// format checks of [`Assembly::new`] it bounds the counts (before
    /// anything is built) and the physical range of every number by the
    /// constants of [`crate::limits`], each refusal naming the field, the
    /// value and the allowed range.
    pub fn assemble(&self) -> Result<Assembly, VehicleError> {
        validate::vehicle(self)
    }

    /// Writes the description as TOML (the form stored in an FMU's resources).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a vehicle description always serialises")
    }

    /// Sets the named parameter to a number (the `--set NAME=VALUE` of the CLI).
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), VehicleError> {
        if !value.is_finite() {
            return Err(VehicleError::field(format!("parameter '{name}'"), format!("{value} is not a finite number")));
        }
        match self.parameters.get_mut(name) {
            Some(p) => {
                p.value = Value::Num(value);
                Ok(())
            }
            None => Err(VehicleError::field(
                format!("parameter '{name}'"),
                format!(
                    "vehicle '{}' has no such parameter; its parameters are: {}",
                    self.name,
                    self.parameters.keys().cloned().collect::<Vec<_>>().join(", ")
                ),
            )),
        }
    }

    /// Applies `NAME=VALUE` settings as given on the command line.
    pub fn apply_settings(&mut self, settings: &[String]) -> Result<(), VehicleError> {
        for s in settings {
            let (name, value) =
                s.split_once('=').ok_or_else(|| VehicleError::field(format!("--set {s}"), "expected NAME=VALUE, e.g. kyd=0.1e6"))?;
            let v: f64 =
                value.trim().parse().map_err(|_| VehicleError::field(format!("--set {s}"), format!("'{value}' is not a number")))?;
            self.set(name.trim(), v)?;
        }
        self.assemble()?;
        Ok(())
    }
}

/// The longest line of a reader's message that is kept, characters: the
/// TOML reader quotes the offending line, which may be a whole file long.
const MESSAGE_LINE_CHARS: usize = 200;

/// `message` with every line cut to [`MESSAGE_LINE_CHARS`] (marked with …).
fn shortened_lines(message: &str) -> String {
    let cut = |line: &str| match line.char_indices().nth(MESSAGE_LINE_CHARS) {
        Some((i, _)) => format!("{}…", &line[..i]),
        None => line.to_string(),
    };
    message.lines().map(cut).collect::<Vec<_>>().join("\n")
}

/// The error for a vehicle file of `size` bytes, above the limit.
fn too_large(source_name: &str, size: u64) -> VehicleError {
    VehicleError::Syntax {
        source_name: source_name.to_string(),
        message: format!(
            "the file has {size} bytes, more than the limit of {} bytes for a vehicle file (limits::MAX_VEHICLE_FILE_BYTES)",
            crate::limits::MAX_VEHICLE_FILE_BYTES
        ),
    }
}

/// Loads a built-in vehicle by name, or a TOML file by path (of at most
/// [`crate::limits::MAX_VEHICLE_FILE_BYTES`], checked before it is read).
pub fn load(name_or_path: &str) -> Result<Description, VehicleError> {
    if let Some(text) = builtin::get(name_or_path) {
        return Description::from_toml(text, name_or_path);
    }
    read_file(Path::new(name_or_path), name_or_path)
}

/// Reads the vehicle file at `path`, bounded in size; `source_name` names
/// it in errors. A file that cannot be read is [`VehicleError::NotFound`].
pub fn read_file(path: &Path, source_name: &str) -> Result<Description, VehicleError> {
    use crate::limits::{MAX_VEHICLE_FILE_BYTES, ReadError, read_text};
    match read_text(path, MAX_VEHICLE_FILE_BYTES, "a vehicle file") {
        Ok(text) => Description::from_toml(&text, source_name),
        Err(ReadError::TooLarge { size, .. }) => Err(too_large(source_name, size)),
        Err(ReadError::Io(e)) => Err(VehicleError::NotFound(source_name.to_string(), builtin::names().join(", "), e.to_string())),
    }
}

/// Name of the vehicle file inside an FMU's `resources/` folder.
pub const RESOURCE_FILE: &str = "vehicle.toml";

impl Description {
    /// The FMU's GUID: a hash of what defines the FMU, the canonical vehicle
    /// description and the railfmu version (which fixes the variable table and
    /// the equations). Formatted as `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
    pub fn guid(&self) -> String {
        use sha2::{Digest, Sha256};
        let mut h = Sha256::new();
        h.update(b"railfmu ");
        h.update(env!("CARGO_PKG_VERSION").as_bytes());
        h.update(b"\n");
        h.update(self.to_toml().as_bytes());
        let d = h.finalize();
        let hex: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
        format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
    }
}
