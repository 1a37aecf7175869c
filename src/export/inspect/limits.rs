//! The limits of reading an FMU: an FMU is untrusted input, and every size
//! or count that its bytes choose is bounded here before it costs memory or
//! time. Together they keep `railfmu inspect` of any file under 100 MB of
//! memory (tests/inspect_hostile.rs measures it). Each refusal names the
//! limit (its [`Limit::name`]), the value found and the entry.
//!
//! An FMU that railfmu writes stays far below every limit: a few dozen
//! entries, a binary of some MB, a modelDescription.xml of some hundred kB
//! with a few hundred variables, a vehicle file of some kB.

/// Largest FMU file, bytes (256 MiB). Checked on the file's size before the
/// archive is opened.
pub const MAX_FMU_BYTES: u64 = 256 << 20;

/// Most entries (files and folders) in an FMU's archive.
pub const MAX_ENTRIES: u64 = 4096;

/// Most bytes read from the FMU file while opening its archive (the end
/// record and the central directory, 4 MiB): the names, extra fields and
/// comments of all entries together. The zip reader's memory is bounded by it.
pub const MAX_DIRECTORY_BYTES: u64 = 4 << 20;

/// Largest uncompressed entry, bytes (64 MiB): the binary, or any other file.
/// Checked against the size the archive declares and, while reading, against
/// the bytes actually decompressed (a `take()` limit: a header may lie).
pub const MAX_ENTRY_BYTES: u64 = 64 << 20;

/// Most bytes decompressed from one FMU in all (192 MiB), and the most the
/// entries may declare together.
pub const MAX_TOTAL_BYTES: u64 = 192 << 20;

/// Largest modelDescription.xml, bytes (8 MiB).
pub const MAX_MODEL_DESCRIPTION_BYTES: u64 = 8 << 20;

/// Deepest nesting of elements in modelDescription.xml (railfmu's is 4 deep:
/// fmiModelDescription, ModelVariables, ScalarVariable, Real).
pub const MAX_XML_DEPTH: u64 = 32;

/// Most ScalarVariables in modelDescription.xml.
pub const MAX_VARIABLES: u64 = 20_000;

/// Largest `resources/vehicle.toml`, bytes (1 MiB).
pub const MAX_VEHICLE_FILE_BYTES: u64 = 1 << 20;

/// Largest profile or measured alignment file in `resources/`, bytes (16 MiB).
pub const MAX_DATA_FILE_BYTES: u64 = 16 << 20;

/// One of the limits above, to name it in a message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Limit {
    /// [`MAX_FMU_BYTES`].
    FmuBytes,
    /// [`MAX_ENTRIES`].
    Entries,
    /// [`MAX_DIRECTORY_BYTES`].
    DirectoryBytes,
    /// [`MAX_ENTRY_BYTES`].
    EntryBytes,
    /// [`MAX_TOTAL_BYTES`].
    TotalBytes,
    /// [`MAX_MODEL_DESCRIPTION_BYTES`].
    ModelDescriptionBytes,
    /// [`MAX_XML_DEPTH`].
    XmlDepth,
    /// [`MAX_VARIABLES`].
    Variables,
    /// [`MAX_VEHICLE_FILE_BYTES`].
    VehicleFileBytes,
    /// [`MAX_DATA_FILE_BYTES`].
    DataFileBytes,
}

impl Limit {
    /// Every limit, in the order of this module.
    pub const ALL: [Limit; 10] = [
        Limit::FmuBytes,
        Limit::Entries,
        Limit::DirectoryBytes,
        Limit::EntryBytes,
        Limit::TotalBytes,
        Limit::ModelDescriptionBytes,
        Limit::XmlDepth,
        Limit::Variables,
        Limit::VehicleFileBytes,
        Limit::DataFileBytes,
    ];

    /// The limit's value.
    pub fn value(self) -> u64 {
        match self {
            Limit::FmuBytes => MAX_FMU_BYTES,
            Limit::Entries => MAX_ENTRIES,
            Limit::DirectoryBytes => MAX_DIRECTORY_BYTES,
            Limit::EntryBytes => MAX_ENTRY_BYTES,
            Limit::TotalBytes => MAX_TOTAL_BYTES,
            Limit::ModelDescriptionBytes => MAX_MODEL_DESCRIPTION_BYTES,
            Limit::XmlDepth => MAX_XML_DEPTH,
            Limit::Variables => MAX_VARIABLES,
            Limit::VehicleFileBytes => MAX_VEHICLE_FILE_BYTES,
            Limit::DataFileBytes => MAX_DATA_FILE_BYTES,
        }
    }

    /// The name of the constant, e.g. `MAX_ENTRY_BYTES`.
    pub fn name(self) -> &'static str {
        match self {
            Limit::FmuBytes => "MAX_FMU_BYTES",
            Limit::Entries => "MAX_ENTRIES",
            Limit::DirectoryBytes => "MAX_DIRECTORY_BYTES",
            Limit::EntryBytes => "MAX_ENTRY_BYTES",
            Limit::TotalBytes => "MAX_TOTAL_BYTES",
            Limit::ModelDescriptionBytes => "MAX_MODEL_DESCRIPTION_BYTES",
            Limit::XmlDepth => "MAX_XML_DEPTH",
            Limit::Variables => "MAX_VARIABLES",
            Limit::VehicleFileBytes => "MAX_VEHICLE_FILE_BYTES",
            Limit::DataFileBytes => "MAX_DATA_FILE_BYTES",
        }
    }

    /// What is counted: `bytes`, `entries`, `levels` or `variables`.
    pub fn unit(self) -> &'static str {
        match self {
            Limit::Entries => "entries",
            Limit::XmlDepth => "levels",
            Limit::Variables => "variables",
            _ => "bytes",
        }
    }
}

impl std::fmt::Display for Limit {
    /// `the limit MAX_ENTRY_BYTES = 67108864 bytes`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the limit {} = {} {}", self.name(), self.value(), self.unit())
    }
}
