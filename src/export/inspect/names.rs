//! Entry names of an FMU's archive and the model identifier, checked before
//! anything is read: a name must be a plain relative path with `/` between
//! its parts, so that no host that extracts the FMU writes outside its
//! folder, and no two entries land on the same file.

use std::collections::HashMap;

/// Why an entry name is refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum NameError {
    /// The name is empty.
    #[error("the name is empty")]
    Empty,
    /// The name starts with `/`.
    #[error("an absolute path (starts with '/')")]
    Absolute,
    /// The name holds `\`: a folder separator on Windows.
    #[error("holds a backslash (a folder separator on Windows; zip names use '/')")]
    Backslash,
    /// The name holds `:`: a drive letter (`C:`) or a Windows stream name.
    #[error("holds ':' (a drive letter such as C: or a Windows stream name)")]
    Colon,
    /// A part of the name is `..`.
    #[error("holds a '..' part (leaves the FMU's folder)")]
    ParentDir,
    /// A part of the name is `.` or empty (`a//b`): another spelling of a name.
    #[error("holds an empty or '.' part (another spelling of a name)")]
    NotCanonical,
    /// The name holds NUL or another control character.
    #[error("holds a control character (U+{0:04X})")]
    Control(u32),
}

/// Checks one entry name (a folder's ends with `/`): relative, `/`-separated,
/// without `..`, `.` or empty parts, backslashes, colons (drive letters) or
/// control characters.
///
/// ```
/// use railfmu::export::inspect::names::{check_entry_name, NameError};
/// assert_eq!(check_entry_name("resources/vehicle.toml"), Ok(()));
/// assert_eq!(check_entry_name("resources/"), Ok(()));
/// assert_eq!(check_entry_name("../x.so"), Err(NameError::ParentDir));
/// assert_eq!(check_entry_name("C:/x.so"), Err(NameError::Colon));
/// ```
pub fn check_entry_name(name: &str) -> Result<(), NameError> {
    if name.is_empty() {
        return Err(NameError::Empty);
    }
    if let Some(c) = name.chars().find(|c| c.is_control()) {
        return Err(NameError::Control(c as u32));
    }
    if name.starts_with('/') {
        return Err(NameError::Absolute);
    }
    if name.contains('\\') {
        return Err(NameError::Backslash);
    }
    if name.contains(':') {
        return Err(NameError::Colon);
    }
    let body = name.strip_suffix('/').unwrap_or(name);
    for part in body.split('/') {
        match part {
            ".." => return Err(NameError::ParentDir),
            "" | "." => return Err(NameError::NotCanonical),
            _ => {}
        }
    }
    Ok(())
}

/// The key under which two names land on the same file: without a folder's
/// trailing `/`, in ASCII lower case (hosts on Windows and macOS extract
/// names that differ only in case to one file).
fn collision_key(name: &str) -> String {
    name.strip_suffix('/').unwrap_or(name).to_ascii_lowercase()
}

/// The pairs of names (first seen, later) that land on the same file: equal,
/// equal but for a folder's trailing `/`, or equal but for ASCII case.
pub fn duplicates<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<(&'a str, &'a str)> {
    let mut seen: HashMap<String, &str> = HashMap::new();
    let mut found = Vec::new();
    for n in names {
        match seen.get(&collision_key(n)) {
            Some(first) => found.push((*first, n)),
            None => {
                seen.insert(collision_key(n), n);
            }
        }
    }
    found
}

/// Whether `id` is a C identifier (`[A-Za-z_][A-Za-z0-9_]*`), as FMI 2.0
/// requires of `modelIdentifier` (it names the binary and prefixes its
/// functions).
pub fn is_c_identifier(id: &str) -> bool {
    let mut chars = id.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_') && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Checks a path that a vehicle file names inside `resources/` (a profile,
/// an alignment file): the entry name `resources/<path>` must pass
/// [`check_entry_name`] and name a file, not a folder.
pub fn check_resource_path(path: &str) -> Result<(), NameError> {
    if path.ends_with('/') {
        return Err(NameError::NotCanonical);
    }
    check_entry_name(&format!("resources/{path}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_names_pass_and_each_fault_has_its_reason() {
        for ok in ["modelDescription.xml", "binaries/linux64/railfmu.so", "resources/", "documentation/index.html", "a b/ü.txt"] {
            assert_eq!(check_entry_name(ok), Ok(()), "{ok}");
        }
        let cases = [
            ("", NameError::Empty),
            ("/etc/passwd", NameError::Absolute),
            ("binaries\\win64\\x.dll", NameError::Backslash),
            ("C:/Windows/x.dll", NameError::Colon),
            ("c:x", NameError::Colon),
            ("resources/../../x", NameError::ParentDir),
            ("..", NameError::ParentDir),
            ("resources/..", NameError::ParentDir),
            ("./modelDescription.xml", NameError::NotCanonical),
            ("resources//vehicle.toml", NameError::NotCanonical),
            ("resources/\0x", NameError::Control(0)),
            ("a\nb", NameError::Control(10)),
        ];
        for (name, why) in cases {
            assert_eq!(check_entry_name(name), Err(why.clone()), "{name:?}");
        }
    }

    #[test]
    fn duplicates_by_spelling_folder_slash_and_case() {
        let names = ["a.txt", "b/", "B", "A.TXT", "c", "a.txt"];
        assert_eq!(duplicates(names), [("b/", "B"), ("a.txt", "A.TXT"), ("a.txt", "a.txt")]);
        assert!(duplicates(["x", "y", "x/y"]).is_empty());
    }

    #[test]
    fn c_identifiers() {
        for id in ["railfmu", "_x", "A1_b"] {
            assert!(is_c_identifier(id), "{id}");
        }
        for id in ["", "1a", "a-b", "../x", "/abs/x", "a.b", "é", "a b"] {
            assert!(!is_c_identifier(id), "{id}");
        }
    }
}
