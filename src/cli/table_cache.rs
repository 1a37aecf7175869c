//! The command line's cache of contact tables.
//!
//! Building the contact table of a profile pair takes most of a second
//! (a contact solve per row and the jumps located by bisection), and
//! `simulate`, `hunting` and `curving` would build it again on every run of
//! the same vehicle. The cache keeps each table built from profiles as a
//! railfmu contact-table file, found again by a key: the SHA-256 over the
//! program's identity (its version and the size and time of its executable,
//! so that a rebuilt railfmu never reads a table an older build wrote) and
//! what the table is built from
//! ([`railfmu::dynamics::nonlinear::profile_table_keys`]: both profile files'
//! bytes, the placement for the wheelset's r0 and the table's grid).
//!
//! Where: `$RAILFMU_CACHE_DIR`, else `$XDG_CACHE_HOME/railfmu`, else
//! `$HOME/.cache/railfmu`, in `tables/` (created with mode 0700);
//! `RAILFMU_CACHE_DIR=off` turns the cache off. A table is written under a
//! temporary name and renamed, so a run never reads half a file; a cached
//! file is read with every check of any table file, and one that fails is
//! removed and the table built again (with a warning). The folder keeps the
//! [`MAX_ENTRIES`] most recent tables. The results are those of a run
//! without the cache, bit for bit (tests/table_cache.rs).

use railfmu::dynamics::nonlinear::{NonlinearModel, profile_table_keys};
use railfmu::vehicle::{Description, OneOrMany};
use std::path::{Path, PathBuf};

/// Most tables the cache folder keeps (the oldest are removed).
pub const MAX_ENTRIES: usize = 64;

/// What the cache has for a description.
pub enum Plan {
    /// Nothing to cache: not a nonlinear model on profiles, or the cache is off.
    None,
    /// Every table is cached: the description reads them instead of the profiles.
    Hit {
        /// The description with `[contact] table` naming the cached files.
        desc: Box<Description>,
        /// The cached files, per wheelset.
        files: Vec<PathBuf>,
    },
    /// Some table is not cached: build as usual, then [`store`] the tables in `files`.
    Miss {
        /// Where each wheelset's table goes.
        files: Vec<PathBuf>,
    },
}

/// The cache folder, or `None` when it is off or no folder is known.
fn folder() -> Option<PathBuf> {
    let var = |name| std::env::var_os(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    let root = match var("RAILFMU_CACHE_DIR") {
        Some(p) if p.as_os_str() == "off" => return None,
        Some(p) => p,
        None => var("XDG_CACHE_HOME").map(|p| p.join("railfmu")).or_else(|| var("HOME").map(|h| h.join(".cache").join("railfmu")))?,
    };
    Some(root.join("tables"))
}

/// This program's identity: its version and its executable's size and
/// modification time (a rebuild changes them).
fn identity() -> Option<String> {
    let exe = std::env::current_exe().ok()?;
    let meta = std::fs::metadata(&exe).ok()?;
    let modified = meta.modified().ok()?.duration_since(std::time::UNIX_EPOCH).ok()?;
    Some(format!("railfmu {} {} bytes modified {} ns", env!("CARGO_PKG_VERSION"), meta.len(), modified.as_nanos()))
}

/// Looks the description's tables up. Problems with the cache itself are
/// warnings: the run goes on without it.
pub fn lookup(desc: &Description, base_dir: &Path) -> Plan {
    let Some(contact) = desc.contact.as_ref() else { return Plan::None };
    let (Some(dir), Some(id)) = (folder(), identity()) else { return Plan::None };
    // An error here (a profile that cannot be read…) is for the model to
    // report, with its own field names: no cache then.
    let Ok(asm) = desc.assemble() else { return Plan::None };
    let Ok(Some(keys)) = profile_table_keys(&asm, contact, base_dir) else { return Plan::None };
    let files: Vec<PathBuf> = keys
        .iter()
        .map(|k| {
            dir.join(format!("{}.csv", railfmu::contact::table_file::sha256_hex(format!("railfmu table cache 1\n{id}\n{k}\n").as_bytes())))
        })
        .collect();
    if !files.iter().all(|f| f.is_file()) {
        return Plan::Miss { files };
    }
    let mut d = desc.clone();
    let c = d.contact.as_mut().expect("checked above");
    c.wheel = None;
    c.rail = None;
    c.table_fingerprint = None;
    let names: Vec<String> = files.iter().map(|f| f.to_string_lossy().into_owned()).collect();
    c.table = Some(if names.iter().all(|n| *n == names[0]) { OneOrMany::One(names[0].clone()) } else { OneOrMany::Many(names) });
    Plan::Hit { desc: Box::new(d), files }
}

/// Writes the model's tables to the cache files of a [`Plan::Miss`].
pub fn store(files: &[PathBuf], model: &NonlinearModel) {
    let Some(dir) = files.first().and_then(|f| f.parent()) else { return };
    if let Err(e) = create_private(dir) {
        eprintln!("warning: table cache {}: {e}; the table is not kept", dir.display());
        return;
    }
    for (k, file) in files.iter().enumerate() {
        let Some(table) = model.table_of(k) else { return };
        if files[..k].contains(file) || file.is_file() {
            continue;
        }
        if let Err(e) = railfmu::contact::table_file::write_path(file, table, None) {
            eprintln!("warning: table cache: {e}; the table is not kept");
            return;
        }
    }
    prune(dir);
}

/// Removes cached files that failed to load, with a warning naming why.
pub fn forget(files: &[PathBuf], why: &dyn std::fmt::Display) {
    eprintln!("warning: a cached contact table could not be used ({why}); building it again");
    for f in files {
        let _ = std::fs::remove_file(f);
    }
}

fn create_private(dir: &Path) -> std::io::Result<()> {
    let mut b = std::fs::DirBuilder::new();
    b.recursive(true);
    #[cfg(unix)]
    std::os::unix::fs::DirBuilderExt::mode(&mut b, 0o700);
    b.create(dir)
}

/// Keeps the [`MAX_ENTRIES`] most recently written tables.
fn prune(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut tables: Vec<(std::time::SystemTime, PathBuf)> = entries
        .flatten()
        .filter(|e| e.path().extension().is_some_and(|x| x == "csv"))
        .filter_map(|e| Some((e.metadata().ok()?.modified().ok()?, e.path())))
        .collect();
    if tables.len() <= MAX_ENTRIES {
        return;
    }
    tables.sort();
    for (_, p) in &tables[..tables.len() - MAX_ENTRIES] {
        let _ = std::fs::remove_file(p);
    }
}

/// Makes what a command needs from the description (`make`, e.g. the
/// simulation or the nonlinear model) with the cached tables where there are
/// any, keeping the tables of a fresh build. `model_of` gives the nonlinear
/// model inside what `make` returns. When the cached description fails, the
/// description is made from its profiles: if that fails too, its error is
/// the answer (the cache was not the problem and is left alone); if it
/// works, the cached tables were bad and are replaced, with a warning.
pub fn build<T, E: std::fmt::Display>(
    desc: &Description,
    base_dir: &Path,
    make: impl Fn(&Description) -> Result<T, E>,
    model_of: impl Fn(&T) -> Option<&NonlinearModel>,
) -> Result<T, E> {
    build_with(lookup(desc, base_dir), desc, make, model_of)
}

/// [`build`] with the cache's answer given.
fn build_with<T, E: std::fmt::Display>(
    plan: Plan,
    desc: &Description,
    make: impl Fn(&Description) -> Result<T, E>,
    model_of: impl Fn(&T) -> Option<&NonlinearModel>,
) -> Result<T, E> {
    let (files, cache_error) = match plan {
        Plan::None => return make(desc),
        Plan::Hit { desc: cached, files } => match make(&cached) {
            Ok(made) => return Ok(made),
            Err(e) => (files, Some(e.to_string())),
        },
        Plan::Miss { files } => (files, None),
    };
    let made = make(desc)?;
    if let Some(why) = cache_error {
        forget(&files, &why);
    }
    if let Some(model) = model_of(&made) {
        store(&files, model);
    }
    Ok(made)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cached description that fails, then the profiles' that fails too:
    /// the error is the profiles' and the cache is left alone. A cached one
    /// that fails where the profiles' works: the cached file is removed.
    #[test]
    fn a_failure_blames_the_cache_only_when_the_profiles_work() {
        let dir = std::env::temp_dir().join(format!("railfmu-cache-unit-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("entry.csv");
        let desc = railfmu::vehicle::load("manchester-coach").unwrap();
        let mut cached = desc.clone();
        cached.name = "cached".into();
        let hit = |cached: &Description| Plan::Hit { desc: Box::new(cached.clone()), files: vec![file.clone()] };

        std::fs::write(&file, "entry").unwrap();
        let both_fail = build_with(hit(&cached), &desc, |d| Err::<(), String>(format!("{} fails", d.name)), |_| None);
        assert_eq!(both_fail.unwrap_err(), "manchester-coach fails");
        assert!(file.is_file(), "an error of the description removed the cache entry");

        let only_cached_fails =
            build_with(hit(&cached), &desc, |d| if d.name == "cached" { Err("bad table".to_string()) } else { Ok(()) }, |_| None);
        assert!(only_cached_fails.is_ok());
        assert!(!file.exists(), "the bad cache entry was kept");

        let cached_works = build_with(hit(&cached), &desc, |d| if d.name == "cached" { Ok::<i32, String>(1) } else { Ok(2) }, |_| None);
        assert_eq!(cached_works.unwrap(), 1);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
