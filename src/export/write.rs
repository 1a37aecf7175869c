//! Writing files safely: an FMU, a modelDescription.xml, a vehicle file
//! written back by inspect.
//!
//! - Only regular files are written or replaced: a target that is a folder,
//!   symbolic link, FIFO, socket or device is refused ([`check_target`]), so
//!   `-o /dev/full` or a named pipe stays what it is.
//! - A file appears complete or not at all: it is written to
//!   `.NAME.part-PID` in the target's folder (created new, never through a
//!   link), synced, then renamed over the target. On any error the part
//!   file is removed ([`PartFile`]'s drop).
//! - A program that is interrupted calls [`remove_unfinished`] from its
//!   signal handler (the CLI installs one; the FMU library never does): it
//!   removes every part file and scratch folder still open.
//! - Part files of the same target left by a process that no longer runs
//!   (killed with SIGKILL, say) are removed before writing
//!   ([`remove_stale_parts`]).
//!
//! [`ScratchDir`] is a private temporary folder (mode 0700, a new name,
//! removed on drop and by [`remove_unfinished`]).

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// Why a file could not be written. Nothing was left behind.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The path names no file (`/`, `..`, empty).
    #[error("the path names no file")]
    NoFileName,
    /// The target exists and is not a regular file.
    #[error("it is {0}: railfmu writes only regular files and does not replace anything else (name a regular file or a new one)")]
    NotRegular(&'static str),
    /// Creating, writing, syncing or renaming failed.
    #[error("{0}")]
    Io(#[from] std::io::Error),
}

/// Part files and scratch folders being written, removed by [`remove_unfinished`].
static UNFINISHED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The list of unfinished paths (a panic elsewhere does not lose it).
fn unfinished() -> MutexGuard<'static, Vec<PathBuf>> {
    UNFINISHED.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes `path` from the unfinished list.
fn forget(list: &mut Vec<PathBuf>, path: &Path) {
    list.retain(|p| p != path);
}

/// Removes every part file and scratch folder still being written, and
/// returns them: for a signal handler, before the process exits. Holds the
/// list until it returns, so that no part file is renamed into place
/// meanwhile.
pub fn remove_unfinished() -> Vec<PathBuf> {
    let mut list = unfinished();
    for p in list.iter() {
        let _ = if p.is_dir() { std::fs::remove_dir_all(p) } else { std::fs::remove_file(p) };
    }
    std::mem::take(&mut *list)
}

/// What the target `path` is if it exists and is not a regular file:
/// `a folder`, `a FIFO (named pipe)`, … (a symbolic link is not followed).
fn special_kind(path: &Path) -> Result<Option<&'static str>, std::io::Error> {
    #[cfg(unix)]
    use std::os::unix::fs::FileTypeExt;
    // Elsewhere (Windows) there are no such file types.
    #[cfg(not(unix))]
    trait FileTypeExt {
        fn is_fifo(&self) -> bool {
            false
        }
        fn is_socket(&self) -> bool {
            false
        }
        fn is_char_device(&self) -> bool {
            false
        }
        fn is_block_device(&self) -> bool {
            false
        }
    }
    #[cfg(not(unix))]
    impl FileTypeExt for std::fs::FileType {}
    let t = match std::fs::symlink_metadata(path) {
        Ok(m) => m.file_type(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e),
    };
    Ok(if t.is_file() {
        None
    } else if t.is_dir() {
        Some("a folder")
    } else if t.is_symlink() {
        Some("a symbolic link")
    } else if t.is_fifo() {
        Some("a FIFO (named pipe)")
    } else if t.is_socket() {
        Some("a socket")
    } else if t.is_char_device() {
        Some("a character device")
    } else if t.is_block_device() {
        Some("a block device")
    } else {
        Some("not a regular file")
    })
}

/// Refuses a target that exists and is not a regular file.
pub fn check_target(path: &Path) -> Result<(), WriteError> {
    match special_kind(path)? {
        Some(kind) => Err(WriteError::NotRegular(kind)),
        None => Ok(()),
    }
}

/// The folder and file name of `target` (the folder `.` for a bare name).
fn split_target(target: &Path) -> Result<(PathBuf, String), WriteError> {
    let name = target.file_name().ok_or(WriteError::NoFileName)?.to_string_lossy().into_owned();
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    Ok((dir, name))
}

/// The prefix of the part files of a target called `name`: `.NAME.part-`.
fn part_prefix(name: &str) -> String {
    format!(".{name}.part-")
}

/// Whether process `pid` exists (`kill(pid, 0)` does not fail with ESRCH).
#[cfg(unix)]
fn process_alive(pid: i32) -> bool {
    unsafe extern "C" {
        fn kill(pid: i32, sig: i32) -> i32;
    }
    const ESRCH: i32 = 3;
    if pid <= 0 {
        return false;
    }
    // SAFETY: signal 0 sends nothing; it only checks that the process exists.
    let r = unsafe { kill(pid, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(ESRCH)
}

/// Elsewhere (Windows) every process counts as alive: part files are left alone.
#[cfg(not(unix))]
fn process_alive(_pid: i32) -> bool {
    true
}

/// Removes the part files of `target` (`.NAME.part-PID` beside it, regular
/// files) whose process no longer runs; returns them. Files of running
/// processes, other names and anything but regular files are left alone.
pub fn remove_stale_parts(target: &Path) -> Vec<PathBuf> {
    let Ok((dir, name)) = split_target(target) else { return Vec::new() };
    let prefix = part_prefix(&name);
    let Ok(list) = std::fs::read_dir(&dir) else { return Vec::new() };
    let mut removed = Vec::new();
    for entry in list.flatten() {
        let file_name = entry.file_name().to_string_lossy().into_owned();
        let Some(pid) = file_name.strip_prefix(&prefix).and_then(|p| p.parse::<i32>().ok()) else { continue };
        let regular = entry.file_type().is_ok_and(|t| t.is_file());
        if regular && pid != std::process::id() as i32 && !process_alive(pid) && std::fs::remove_file(entry.path()).is_ok() {
            removed.push(entry.path());
        }
    }
    removed
}

/// A part file being written for a target; removed when dropped unless
/// [`PartFile::commit`] renamed it into place.
#[derive(Debug)]
pub struct PartFile {
    path: PathBuf,
    target: PathBuf,
    file: File,
    done: bool,
}

impl PartFile {
    /// Checks `target` ([`check_target`]), removes its stale part files and
    /// creates `.NAME.part-PID` beside it (a new file, never through a link).
    pub fn create(target: &Path) -> Result<PartFile, WriteError> {
        let (dir, name) = split_target(target)?;
        check_target(target)?;
        remove_stale_parts(target);
        let path = dir.join(format!("{}{}", part_prefix(&name), std::process::id()));
        let mut list = unfinished();
        let file = OpenOptions::new().write(true).create_new(true).open(&path)?;
        list.push(path.clone());
        Ok(PartFile { path, target: target.to_path_buf(), file, done: false })
    }

    /// The open part file, to write to.
    pub fn file(&mut self) -> &mut File {
        &mut self.file
    }

    /// Syncs the part file and renames it over the target (checked again
    /// just before).
    pub fn commit(mut self) -> Result<(), WriteError> {
        self.file.sync_all()?;
        check_target(&self.target)?;
        let mut list = unfinished();
        std::fs::rename(&self.path, &self.target)?;
        forget(&mut list, &self.path);
        self.done = true;
        Ok(())
    }
}

impl Drop for PartFile {
    fn drop(&mut self) {
        if !self.done {
            let mut list = unfinished();
            let _ = std::fs::remove_file(&self.path);
            forget(&mut list, &self.path);
        }
    }
}

/// Writes `bytes` to `target` as the module documentation says.
pub fn write_file(target: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut part = PartFile::create(target)?;
    part.file().write_all(bytes)?;
    part.commit()
}

/// Writes a zip archive of `files` (name inside, contents; deflated, mode
/// 0644) to `target` as the module documentation says: the FMU file.
pub fn write_zip(target: &Path, files: &[(String, Vec<u8>)]) -> Result<(), WriteError> {
    let mut part = PartFile::create(target)?;
    let mut zip = zip::ZipWriter::new(part.file());
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).unix_permissions(0o644);
    for (name, data) in files {
        zip.start_file(name.as_str(), opts).map_err(std::io::Error::other)?;
        zip.write_all(data)?;
    }
    zip.finish().map_err(std::io::Error::other)?;
    part.commit()
}

/// A private temporary folder: a new name under the system's temporary
/// folder, mode 0700, removed with everything in it when dropped (and by
/// [`remove_unfinished`]).
#[derive(Debug)]
pub struct ScratchDir {
    path: PathBuf,
}

impl ScratchDir {
    /// Creates the folder `railfmu-<purpose>-PID-N-NANOS`; fails rather than
    /// use a folder that exists.
    pub fn new(purpose: &str) -> std::io::Result<ScratchDir> {
        #[cfg(unix)]
        use std::os::unix::fs::DirBuilderExt;
        use std::sync::atomic::{AtomicUsize, Ordering};
        static N: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.subsec_nanos()).unwrap_or(0);
        let n = N.fetch_add(1, Ordering::Relaxed);
        let path = std::env::temp_dir().join(format!("railfmu-{purpose}-{}-{n}-{nanos}", std::process::id()));
        let mut list = unfinished();
        #[cfg(unix)]
        std::fs::DirBuilder::new().mode(0o700).create(&path)?;
        // Windows: the user's temporary folder is private already.
        #[cfg(not(unix))]
        std::fs::DirBuilder::new().create(&path)?;
        list.push(path.clone());
        Ok(ScratchDir { path })
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes `bytes` to the new file `relative` inside (its folders are
    /// created); `relative` must be a checked relative path of plain parts.
    pub fn write(&self, relative: &str, bytes: &[u8]) -> std::io::Result<()> {
        let rel = Path::new(relative);
        if relative.is_empty() || !rel.components().all(|c| matches!(c, std::path::Component::Normal(_))) {
            return Err(std::io::Error::other(format!("{relative:?} is not a relative path of plain parts")));
        }
        let target = self.path.join(rel);
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent)?;
        }
        OpenOptions::new().write(true).create_new(true).open(&target)?.write_all(bytes)
    }
}

impl Drop for ScratchDir {
    fn drop(&mut self) {
        let mut list = unfinished();
        let _ = std::fs::remove_dir_all(&self.path);
        forget(&mut list, &self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder for one test (removed at the end of it).
    fn folder(name: &str) -> PathBuf {
        let p = std::env::temp_dir().join(format!("railfmu-write-test-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        p
    }

    /// The names in `dir`, sorted.
    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    fn a_file_is_written_new_and_replaces_a_regular_file() {
        let d = folder("regular");
        let target = d.join("a.txt");
        write_file(&target, b"first").unwrap();
        write_file(&target, b"second").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"second");
        assert_eq!(names(&d), ["a.txt"]);
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn special_files_are_classified_and_never_replaced() {
        // /dev/null is only looked at (symlink_metadata): nothing is written to /dev.
        assert_eq!(special_kind(Path::new("/dev/null")).unwrap(), Some("a character device"));
        assert!(matches!(check_target(Path::new("/dev/full")), Err(WriteError::NotRegular("a character device"))));
        let d = folder("special");
        std::fs::create_dir(d.join("dir")).unwrap();
        std::os::unix::fs::symlink(d.join("nowhere"), d.join("link")).unwrap();
        let _socket = std::os::unix::net::UnixListener::bind(d.join("sock")).unwrap();
        for (name, kind) in [("dir", "a folder"), ("link", "a symbolic link"), ("sock", "a socket")] {
            let e = write_file(&d.join(name), b"x").unwrap_err();
            assert!(matches!(e, WriteError::NotRegular(k) if k == kind), "{name}: {e}");
            assert!(e.to_string().contains(&format!("it is {kind}")), "{e}");
        }
        assert!(!d.join("nowhere").exists(), "the link was not followed");
        assert!(matches!(write_file(Path::new("/"), b"x"), Err(WriteError::NoFileName)));
        assert_eq!(names(&d), ["dir", "link", "sock"]);
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn a_failed_zip_leaves_the_old_file_and_no_part_file() {
        let d = folder("zipfail");
        let target = d.join("v.fmu");
        write_file(&target, b"old").unwrap();
        // The zip writer refuses a second entry of one name, after writing the first.
        let files = vec![("a".to_string(), vec![1u8; 1000]), ("a".to_string(), vec![2u8; 10])];
        assert!(write_zip(&target, &files).is_err());
        assert_eq!(std::fs::read(&target).unwrap(), b"old");
        assert_eq!(names(&d), ["v.fmu"]);
        assert!(!unfinished().iter().any(|p| p.starts_with(&d)), "forgotten by the list");
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn a_part_file_dropped_before_commit_is_removed() {
        let d = folder("drop");
        let target = d.join("x.bin");
        let mut part = PartFile::create(&target).unwrap();
        part.file().write_all(b"half").unwrap();
        let path = part.path.clone();
        assert_eq!(path, d.join(format!(".x.bin.part-{}", std::process::id())));
        assert!(path.is_file() && unfinished().contains(&path));
        drop(part);
        assert!(!path.exists() && !unfinished().contains(&path));
        assert!(!target.exists());
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn stale_part_files_of_dead_processes_are_removed() {
        let d = folder("stale");
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        assert!(!process_alive(dead as i32) && process_alive(std::process::id() as i32));
        let stale = d.join(format!(".v.fmu.part-{dead}"));
        let live = d.join(format!(".v.fmu.part-{}", std::process::id()));
        let other = d.join(format!(".w.fmu.part-{dead}"));
        for p in [&stale, &live, &other] {
            std::fs::write(p, b"x").unwrap();
        }
        assert_eq!(remove_stale_parts(&d.join("v.fmu")), std::slice::from_ref(&stale));
        assert!(!stale.exists() && live.exists() && other.exists());
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn a_scratch_folder_is_private_holds_plain_paths_and_goes_away() {
        use std::os::unix::fs::PermissionsExt;
        let s = ScratchDir::new("test").unwrap();
        let p = s.path().to_path_buf();
        assert_eq!(std::fs::metadata(&p).unwrap().permissions().mode() & 0o777, 0o700);
        s.write("profiles/w.prw", b"1 2\n").unwrap();
        assert_eq!(std::fs::read(p.join("profiles/w.prw")).unwrap(), b"1 2\n");
        for bad in ["", "../x", "/etc/x", "a/../../x", "./x"] {
            assert!(s.write(bad, b"x").is_err(), "{bad:?}");
        }
        assert!(s.write("profiles/w.prw", b"again").is_err(), "an existing file is not overwritten");
        drop(s);
        assert!(!p.exists());
    }
}
