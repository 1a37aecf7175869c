//! Bounded reading of an FMU's zip archive, from memory only: nothing is
//! extracted to disk.
//!
//! [`Archive::open`] checks, before any entry is read: the file's size; the
//! bytes the zip reader reads to open it (the central directory of names);
//! the number of entries; every name ([`super::names::check_entry_name`]);
//! no symbolic link, no two names for one file; the sizes the entries
//! declare, each and in all. [`Archive::read`] then decompresses one entry
//! with a `take()` limit (the declared size may lie: the zip reader stops
//! at the declared size, the `take()` at the limit, whichever comes first)
//! and counts the bytes against the total of [`MAX_TOTAL_BYTES`].

use super::limits::{Limit, MAX_DIRECTORY_BYTES, MAX_ENTRIES, MAX_ENTRY_BYTES, MAX_FMU_BYTES, MAX_TOTAL_BYTES};
use super::names::{NameError, check_entry_name, duplicates};
use std::io::{Read, Seek, SeekFrom};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

/// Why the archive cannot be opened or an entry not be read.
#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    /// The file cannot be opened or read.
    #[error("cannot read the file: {0}")]
    Io(#[from] std::io::Error),
    /// The path is a folder, a device, a FIFO…
    #[error("not a regular file")]
    NotAFile,
    /// The file is larger than [`MAX_FMU_BYTES`].
    #[error("the file has {size} bytes, more than {}", Limit::FmuBytes)]
    FileTooLarge {
        /// Its size, bytes.
        size: u64,
    },
    /// Opening the archive read more than [`MAX_DIRECTORY_BYTES`].
    #[error("its zip directory (names, extra fields and comments of all entries) is larger than {}", Limit::DirectoryBytes)]
    DirectoryTooLarge,
    /// The zip reader refused the file.
    #[error("does not open as a zip archive: {0}")]
    Zip(String),
    /// More entries than [`MAX_ENTRIES`].
    #[error("{count} entries, more than {}", Limit::Entries)]
    TooManyEntries {
        /// Entries in the archive.
        count: u64,
    },
    /// An entry's name is unsafe.
    #[error("entry {name:?}: {why}")]
    BadName {
        /// The name as stored.
        name: String,
        /// What is wrong.
        why: NameError,
    },
    /// An entry is a symbolic link.
    #[error("entry {0} is a symbolic link (an FMU holds files and folders only)")]
    Symlink(String),
    /// Two entries have exactly one name (the zip reader keeps one of them).
    #[error("two entries have the same name (a host may read either)")]
    SameName,
    /// Two entries land on one file.
    #[error("entries {first} and {second} name the same file (a host extracts one over the other)")]
    Duplicate {
        /// The first name.
        first: String,
        /// The later one.
        second: String,
    },
    /// An entry declares more than [`MAX_ENTRY_BYTES`] (or the caller's smaller limit).
    #[error("entry {name} declares {size} bytes uncompressed, more than {limit}")]
    Declared {
        /// The entry.
        name: String,
        /// Its declared size, bytes.
        size: u64,
        /// The limit it passes.
        limit: Limit,
    },
    /// The entries declare more than [`MAX_TOTAL_BYTES`] together.
    #[error("the entries declare {total} bytes uncompressed in all, more than {}", Limit::TotalBytes)]
    DeclaredTotal {
        /// The sum of the declared sizes, bytes.
        total: u64,
    },
    /// An entry decompresses to more than its limit, whatever it declares.
    #[error("entry {name} decompresses to more than {limit} (reading stopped there; its header declares {declared} bytes)")]
    Oversize {
        /// The entry.
        name: String,
        /// The limit.
        limit: Limit,
        /// What its header declares, bytes.
        declared: u64,
    },
    /// An entry decompresses to more than its header declares (the zip
    /// reader stops there).
    #[error("entry {name} decompresses to more than the {declared} bytes its header declares (reading stopped there)")]
    Lying {
        /// The entry.
        name: String,
        /// What its header declares, bytes.
        declared: u64,
    },
    /// Reading the entry would pass [`MAX_TOTAL_BYTES`] for the whole FMU.
    #[error("reading entry {name} passes {} for all entries of this FMU together", Limit::TotalBytes)]
    TotalExceeded {
        /// The entry.
        name: String,
    },
    /// No entry of that name.
    #[error("entry {0} is not in the archive")]
    Missing(String),
    /// The entry is a folder, or encrypted.
    #[error("entry {name} cannot be read: {why}")]
    Unreadable {
        /// The entry.
        name: String,
        /// Why.
        why: String,
    },
}

/// One entry as the archive's central directory describes it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// The name, checked by [`check_entry_name`].
    pub name: String,
    /// The uncompressed size the directory declares, bytes (not trusted).
    pub declared_size: u64,
    /// Whether the entry is a folder.
    pub folder: bool,
    /// Whether it is encrypted (such an entry is never read).
    pub encrypted: bool,
    index: usize,
}

/// A file whose reads are counted against an allowance shared with its
/// owner: while the archive opens, the allowance is
/// [`MAX_DIRECTORY_BYTES`], so the zip reader cannot read (and keep) more.
#[derive(Debug)]
struct Allowance {
    file: std::fs::File,
    left: Arc<AtomicU64>,
}

impl Read for Allowance {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let left = self.left.load(Ordering::Relaxed);
        if left == 0 {
            return Err(std::io::Error::other("read allowance used up"));
        }
        let want = buf.len().min(usize::try_from(left).unwrap_or(usize::MAX));
        let n = self.file.read(&mut buf[..want])?;
        self.left.fetch_sub(n as u64, Ordering::Relaxed);
        Ok(n)
    }
}

impl Seek for Allowance {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        self.file.seek(pos)
    }
}

/// An opened, checked archive.
#[derive(Debug)]
pub struct Archive {
    zip: zip::ZipArchive<Allowance>,
    entries: Vec<Entry>,
    decompressed: u64,
}

impl Archive {
    /// Opens the FMU at `path` and checks it as the module documentation says.
    pub fn open(path: &Path) -> Result<Archive, ArchiveError> {
        // Looked at before it is opened: opening a FIFO would wait for a writer.
        if !std::fs::metadata(path)?.is_file() {
            return Err(ArchiveError::NotAFile);
        }
        let file = std::fs::File::open(path)?;
        let meta = file.metadata()?;
        if !meta.is_file() {
            return Err(ArchiveError::NotAFile);
        }
        if meta.len() > MAX_FMU_BYTES {
            return Err(ArchiveError::FileTooLarge { size: meta.len() });
        }
        let left = Arc::new(AtomicU64::new(MAX_DIRECTORY_BYTES));
        let zip = match zip::ZipArchive::new(Allowance { file, left: left.clone() }) {
            Ok(z) => z,
            Err(_) if left.load(Ordering::Relaxed) == 0 => return Err(ArchiveError::DirectoryTooLarge),
            Err(e) => return Err(ArchiveError::Zip(e.to_string())),
        };
        // Entries are read through take() limits from here on; the file's
        // size bounds the compressed bytes.
        left.store(u64::MAX, Ordering::Relaxed);
        if zip.has_duplicate_names() {
            return Err(ArchiveError::SameName);
        }
        let count = zip.len() as u64;
        if count > MAX_ENTRIES {
            return Err(ArchiveError::TooManyEntries { count });
        }
        let entries = list_entries(&zip)?;
        check_entries(&entries)?;
        Ok(Archive { zip, entries, decompressed: 0 })
    }

    /// The entries in the archive's order.
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// The entry called `name`, if any.
    pub fn entry(&self, name: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.name == name)
    }

    /// Whether a file (not a folder) called `name` is in the archive.
    pub fn has_file(&self, name: &str) -> bool {
        self.entry(name).is_some_and(|e| !e.folder)
    }

    /// The bytes of the file `name`, at most `limit`'s value (and never more
    /// than [`MAX_ENTRY_BYTES`]); counted against [`MAX_TOTAL_BYTES`].
    pub fn read(&mut self, name: &str, limit: Limit) -> Result<Vec<u8>, ArchiveError> {
        let entry = self.entry(name).cloned().ok_or_else(|| ArchiveError::Missing(name.to_string()))?;
        let unreadable = |why: &str| ArchiveError::Unreadable { name: name.to_string(), why: why.to_string() };
        if entry.folder {
            return Err(unreadable("it is a folder"));
        }
        if entry.encrypted {
            return Err(unreadable("it is encrypted"));
        }
        let max = limit.value().min(MAX_ENTRY_BYTES);
        if entry.declared_size > max {
            return Err(ArchiveError::Declared { name: name.to_string(), size: entry.declared_size, limit });
        }
        let budget = MAX_TOTAL_BYTES.saturating_sub(self.decompressed);
        let mut f = self.zip.by_index(entry.index).map_err(|e| unreadable(&e.to_string()))?;
        // Room for what it declares (never more than the limit); one byte
        // more than the limit shows that it goes on.
        let mut data = Vec::with_capacity(entry.declared_size.min(max) as usize + 1);
        let read = (&mut f).take(max.min(budget) + 1).read_to_end(&mut data);
        self.decompressed += data.len() as u64;
        if data.len() as u64 > max {
            return Err(ArchiveError::Oversize { name: name.to_string(), limit, declared: entry.declared_size });
        }
        if data.len() as u64 > budget {
            return Err(ArchiveError::TotalExceeded { name: name.to_string() });
        }
        // The zip reader stops, with an InvalidData error saying so, at
        // the first byte beyond the declared size.
        if let Err(e) = &read
            && e.kind() == std::io::ErrorKind::InvalidData
            && e.to_string().contains("declared uncompressed size")
        {
            return Err(ArchiveError::Lying { name: name.to_string(), declared: entry.declared_size });
        }
        read.map_err(|e| unreadable(&e.to_string()))?;
        Ok(data)
    }
}

/// The entries of `zip` as its central directory has them; a symbolic link
/// is refused here.
fn list_entries<R: Read + Seek>(zip: &zip::ZipArchive<R>) -> Result<Vec<Entry>, ArchiveError> {
    (0..zip.len())
        .map(|index| {
            let e = zip.by_index_data(index).map_err(|e| ArchiveError::Zip(e.to_string()))?;
            let name = e.name().map_err(|e| ArchiveError::Zip(e.to_string()))?.into_owned();
            if e.is_symlink() {
                return Err(ArchiveError::Symlink(name));
            }
            Ok(Entry { declared_size: e.size(), folder: e.is_dir(), encrypted: e.encrypted(), name, index })
        })
        .collect()
}

/// Names, duplicates and declared sizes of all entries.
fn check_entries(entries: &[Entry]) -> Result<(), ArchiveError> {
    for e in entries {
        check_entry_name(&e.name).map_err(|why| ArchiveError::BadName { name: e.name.clone(), why })?;
    }
    if let Some((first, second)) = duplicates(entries.iter().map(|e| e.name.as_str())).first() {
        return Err(ArchiveError::Duplicate { first: first.to_string(), second: second.to_string() });
    }
    let mut total = 0u64;
    for e in entries {
        if e.declared_size > MAX_ENTRY_BYTES {
            return Err(ArchiveError::Declared { name: e.name.clone(), size: e.declared_size, limit: Limit::EntryBytes });
        }
        total = total.saturating_add(e.declared_size);
    }
    if total > MAX_TOTAL_BYTES {
        return Err(ArchiveError::DeclaredTotal { total });
    }
    Ok(())
}
