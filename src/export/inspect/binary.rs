//! The binaries of an FMU, read as files and never loaded: the format and
//! machine must be those of the platform folder, and the exported symbols
//! (the ELF dynamic symbol table, the PE export table) must hold the 34 FMI
//! 2.0 co-simulation functions. Nothing of the binary runs: no constructor,
//! no `fmi2GetVersion`.

use crate::fmi::functions::FMI2_CS_FUNCTIONS;
use object::{Architecture, BinaryFormat, Object, ObjectKind};
use std::collections::BTreeSet;

/// An FMI 2.0 platform folder under `binaries/` (FMI 2.0.x §2.4.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Platform {
    /// `linux64`: an ELF 64-bit x86-64 shared library, `.so`.
    Linux64,
    /// `linux32`: an ELF 32-bit x86 shared library, `.so`.
    Linux32,
    /// `win64`: a PE32+ x86-64 DLL, `.dll`.
    Win64,
    /// `win32`: a PE32 x86 DLL, `.dll`.
    Win32,
    /// `darwin64`: a Mach-O dynamic library, `.dylib` (not read here).
    Darwin64,
    /// `darwin32`: a Mach-O dynamic library, `.dylib` (not read here).
    Darwin32,
}

impl Platform {
    /// Every platform, linux64 first.
    pub const ALL: [Platform; 6] =
        [Platform::Linux64, Platform::Linux32, Platform::Win64, Platform::Win32, Platform::Darwin64, Platform::Darwin32];

    /// The folder name under `binaries/`.
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Linux32 => "linux32",
            Platform::Win64 => "win64",
            Platform::Win32 => "win32",
            Platform::Darwin64 => "darwin64",
            Platform::Darwin32 => "darwin32",
        }
    }

    /// The file extension of the binary, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Linux32 => "so",
            Platform::Win64 | Platform::Win32 => "dll",
            Platform::Darwin64 | Platform::Darwin32 => "dylib",
        }
    }

    /// The entry name of the binary of model identifier `id`, e.g.
    /// `binaries/linux64/railfmu.so`. `id` must be a C identifier
    /// ([`super::names::is_c_identifier`]).
    pub fn binary_name(self, id: &str) -> String {
        format!("binaries/{}/{id}.{}", self.folder(), self.extension())
    }

    /// The format, word size and machine a binary of this platform has.
    fn expected(self) -> (BinaryFormat, bool, Architecture) {
        match self {
            Platform::Linux64 => (BinaryFormat::Elf, true, Architecture::X86_64),
            Platform::Linux32 => (BinaryFormat::Elf, false, Architecture::I386),
            Platform::Win64 => (BinaryFormat::Pe, true, Architecture::X86_64),
            Platform::Win32 => (BinaryFormat::Pe, false, Architecture::I386),
            Platform::Darwin64 => (BinaryFormat::MachO, true, Architecture::X86_64),
            Platform::Darwin32 => (BinaryFormat::MachO, false, Architecture::I386),
        }
    }

    /// What this platform needs, e.g. `an ELF 64-bit x86-64 shared library`.
    pub fn needs(self) -> String {
        let (format, is_64, arch) = self.expected();
        format!("{} {}", article(format), describe(format, is_64, arch, ObjectKind::Dynamic))
    }
}

/// Why a binary fails its check.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BinaryError {
    /// Neither ELF nor PE (nor a Mach-O file).
    #[error("is not a binary that can be read here ({0}); {1} needs {2}")]
    Unreadable(String, &'static str, String),
    /// Another format, word size, machine or kind than the folder's.
    #[error("is {found}, not {needs} as {folder} needs")]
    WrongPlatform {
        /// What the file is.
        found: String,
        /// What the folder needs.
        needs: String,
        /// The platform folder.
        folder: &'static str,
    },
    /// The export table cannot be read.
    #[error("its exported symbols cannot be read: {0}")]
    Exports(String),
    /// Some FMI functions are not exported.
    #[error("exports {found} of the {} FMI 2.0 co-simulation functions; missing: {}", FMI2_CS_FUNCTIONS.len(), missing.join(", "))]
    Missing {
        /// How many are exported.
        found: usize,
        /// The missing ones, in the order of the standard.
        missing: Vec<&'static str>,
    },
    /// A Mach-O binary: this railfmu does not read that format (a warning).
    #[error("is a Mach-O file, which this railfmu does not read: its exports are not checked")]
    NotChecked,
}

/// `a` or `an` before the description of a file of `format`.
fn article(format: BinaryFormat) -> &'static str {
    if format == BinaryFormat::Elf { "an" } else { "a" }
}

/// A binary in words, e.g. `ELF 64-bit x86-64 shared library`, `PE32 x86 DLL`.
fn describe(format: BinaryFormat, is_64: bool, arch: Architecture, kind: ObjectKind) -> String {
    let machine = match arch {
        Architecture::X86_64 => "x86-64".to_string(),
        Architecture::I386 => "x86".to_string(),
        Architecture::Aarch64 => "AArch64".to_string(),
        other => format!("{other:?}"),
    };
    let (name, library) = match format {
        BinaryFormat::Elf => (if is_64 { "ELF 64-bit" } else { "ELF 32-bit" }, "shared library"),
        BinaryFormat::Pe => (if is_64 { "PE32+" } else { "PE32" }, "DLL"),
        BinaryFormat::MachO => (if is_64 { "Mach-O 64-bit" } else { "Mach-O 32-bit" }, "dynamic library"),
        _ => ("object file", "library"),
    };
    let what = match kind {
        ObjectKind::Dynamic => library.to_string(),
        ObjectKind::Executable => "executable".to_string(),
        ObjectKind::Relocatable => "relocatable object".to_string(),
        ObjectKind::Core => "core dump".to_string(),
        _ => "file of unknown kind".to_string(),
    };
    format!("{name} {machine} {what}")
}

/// Whether `data` starts like a Mach-O file (thin or fat, either byte order).
fn is_mach_o(data: &[u8]) -> bool {
    const MAGICS: [[u8; 4]; 6] = [
        [0xfe, 0xed, 0xfa, 0xce],
        [0xfe, 0xed, 0xfa, 0xcf],
        [0xce, 0xfa, 0xed, 0xfe],
        [0xcf, 0xfa, 0xed, 0xfe],
        [0xca, 0xfe, 0xba, 0xbe],
        [0xbe, 0xba, 0xfe, 0xca],
    ];
    data.get(..4).is_some_and(|m| MAGICS.iter().any(|x| x == m))
}

/// The FMI functions among the exported names of `file`, never holding more
/// than those 34 names.
fn exported_fmi_functions(file: &object::File<'_>) -> Result<BTreeSet<&'static str>, BinaryError> {
    let mut found = BTreeSet::new();
    for export in file.exports().map_err(|e| BinaryError::Exports(e.to_string()))? {
        let export = export.map_err(|e| BinaryError::Exports(e.to_string()))?;
        if let Some(f) = FMI2_CS_FUNCTIONS.iter().find(|f| export.name().name() == Some(f.as_bytes())) {
            found.insert(*f);
        }
    }
    Ok(found)
}

/// Checks the bytes of the binary in `platform`'s folder without loading
/// it. Ok: what was found; Err: what is wrong ([`BinaryError::NotChecked`]
/// only a warning).
pub fn check_binary(data: &[u8], platform: Platform) -> Result<String, BinaryError> {
    let (format, is_64, arch) = platform.expected();
    if format == BinaryFormat::MachO || is_mach_o(data) {
        if format != BinaryFormat::MachO {
            return Err(BinaryError::WrongPlatform { found: "a Mach-O file".into(), needs: platform.needs(), folder: platform.folder() });
        }
        return Err(BinaryError::NotChecked);
    }
    let file = object::File::parse(data).map_err(|e| BinaryError::Unreadable(e.to_string(), platform.folder(), platform.needs()))?;
    let found = (file.format(), file.is_64(), file.architecture(), file.kind());
    if found != (format, is_64, arch, ObjectKind::Dynamic) {
        return Err(BinaryError::WrongPlatform {
            found: format!("{} {}", article(found.0), describe(found.0, found.1, found.2, found.3)),
            needs: platform.needs(),
            folder: platform.folder(),
        });
    }
    let exported = exported_fmi_functions(&file)?;
    let missing: Vec<&'static str> = FMI2_CS_FUNCTIONS.iter().copied().filter(|f| !exported.contains(f)).collect();
    if !missing.is_empty() {
        return Err(BinaryError::Missing { found: exported.len(), missing });
    }
    Ok(format!(
        "is {} exporting all {} FMI 2.0 co-simulation functions (read from its export table; the binary was not loaded)",
        platform.needs(),
        FMI2_CS_FUNCTIONS.len()
    ))
}
