//! The project's data folder (`data/`, see its README) for the tests: one
//! place that finds it and fails loudly when a file is missing, so that no
//! test passes by skipping its data.
#![allow(dead_code)] // each test crate uses part of it

use std::path::PathBuf;

/// `data/` in the crate root.
pub fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data")
}

/// `data/profiles`, checked to hold the benchmark profiles.
pub fn profiles_dir() -> PathBuf {
    let dir = data_dir().join("profiles");
    for f in ["MBench_S1002_v3.prw", "MBench_UIC60_v3.prr"] {
        assert!(
            dir.join(f).is_file(),
            "{}: missing; the tests need the project's data/profiles (see data/README.md)",
            dir.join(f).display()
        );
    }
    dir
}

/// One file of `data/profiles`, which must exist.
pub fn profile(name: &str) -> PathBuf {
    let p = profiles_dir().join(name);
    assert!(p.is_file(), "{}: missing (see data/README.md)", p.display());
    p
}
