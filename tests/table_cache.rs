//! The command line's contact-table cache (src/cli/table_cache.rs): a run
//! that reads the cached table gives the output of a run that builds it, bit
//! for bit; a changed profile gets a table of its own; a damaged cache file
//! is removed and built again; `RAILFMU_CACHE_DIR=off` writes nothing.

mod cli_common;
mod data_common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(cache: &str, dir: &Path, args: &[&str]) -> Output {
    let exe = Path::new(env!("CARGO_BIN_EXE_railfmu"));
    Command::new(exe).args(args).current_dir(dir).env("RAILFMU_CACHE_DIR", cache).output().unwrap()
}

fn tables(cache: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = match std::fs::read_dir(cache.join("tables")) {
        Ok(d) => d.flatten().map(|e| e.path()).collect(),
        Err(_) => Vec::new(),
    };
    v.sort();
    v
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railfmu-table-cache-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn simulate_args(wheel: &str, rail: &str) -> Vec<String> {
    ["simulate", "manchester-coach", "--nonlinear", "--wheel", wheel, "--rail", rail, "--creep-law", "shen-hedrick-elkins"]
        .into_iter()
        .chain(["--speed", "50", "--stop-time", "0.2", "--step", "0.001", "--start", "wheelset[1].y_start=0.002"])
        .map(String::from)
        .collect()
}

#[test]
fn cached_tables_give_the_built_tables_results_bit_for_bit() {
    let dir = scratch("simulate");
    let cache = dir.join("cache");
    let profiles = data_common::profiles_dir();
    let (wheel, rail) = (profiles.join("MBench_S1002_v3.prw"), profiles.join("MBench_UIC60_v3.prr"));
    let args = simulate_args(wheel.to_str().unwrap(), rail.to_str().unwrap());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let cache_s = cache.to_str().unwrap();

    let off = cli_common::ok(&run("off", &dir, &args), "cache off");
    assert!(!cache.exists(), "the cache switched off wrote {}", cache.display());
    let miss = cli_common::ok(&run(cache_s, &dir, &args), "first run (builds and keeps the table)");
    let kept = tables(&cache);
    // The coach's four wheelsets have one r0: one table.
    assert_eq!(kept.len(), 1, "{kept:?}");
    let written = std::fs::read(&kept[0]).unwrap();
    let hit = run(cache_s, &dir, &args);
    let hit_out = cli_common::ok(&hit, "second run (reads the table)");
    assert!(!String::from_utf8_lossy(&hit.stderr).contains("warning"), "{}", String::from_utf8_lossy(&hit.stderr));
    assert_eq!(off, miss, "building with the cache on changes the results");
    assert_eq!(off, hit_out, "the cached table gives other results");
    assert!(off.lines().count() > 200);

    // A changed wheel profile (one more comment line: other bytes) is another key.
    let copy = dir.join("S1002-copy.prw");
    let mut bytes = std::fs::read(&wheel).unwrap();
    bytes.splice(0..0, b"! a partner's copy\n".iter().copied());
    std::fs::write(&copy, &bytes).unwrap();
    let args2 = simulate_args(copy.to_str().unwrap(), rail.to_str().unwrap());
    let args2: Vec<&str> = args2.iter().map(String::as_str).collect();
    let other = run(cache_s, &dir, &args2);
    if other.status.success() {
        assert_eq!(tables(&cache).len(), 2, "a changed profile must not reuse the table");
    } else {
        // (A reader that refuses the comment would be a test problem, not a cache one.)
        panic!("the copied profile was refused: {}", String::from_utf8_lossy(&other.stderr));
    }

    // A damaged cached table: changed digits (its fingerprint no longer
    // matches). The run warns, builds the table again and replaces the file.
    let text = String::from_utf8(written.clone()).unwrap();
    let damaged = text.replacen("0.46", "0.47", 1);
    assert_ne!(damaged, text);
    std::fs::write(&kept[0], damaged).unwrap();
    let again = run(cache_s, &dir, &args);
    let again_out = cli_common::ok(&again, "run with a damaged cache file");
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(err.contains("warning: a cached contact table could not be used"), "{err}");
    assert_eq!(again_out, off);
    assert_eq!(std::fs::read(&kept[0]).unwrap(), written, "the damaged file was not rebuilt");
    // A truncated file, too.
    std::fs::write(&kept[0], &written[..written.len() / 2]).unwrap();
    assert_eq!(cli_common::ok(&run(cache_s, &dir, &args), "run with a truncated cache file"), off);
    assert_eq!(std::fs::read(&kept[0]).unwrap(), written);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn curving_reads_the_same_cache_with_the_same_answer() {
    let dir = scratch("curving");
    let cache = dir.join("cache");
    let profiles = data_common::profiles_dir();
    let (w, r) = (profiles.join("MBench_S1002_v3.prw"), profiles.join("MBench_UIC60_v3.prr"));
    let args = [
        "curving",
        "manchester-coach",
        "--nonlinear",
        "--wheel",
        w.to_str().unwrap(),
        "--rail",
        r.to_str().unwrap(),
        "--radius",
        "1200",
        "--speed",
        "30",
        "--json",
    ];
    let off = cli_common::ok(&run("off", &dir, &args), "curving, cache off");
    let first = cli_common::ok(&run(cache.to_str().unwrap(), &dir, &args), "curving, first");
    assert_eq!(tables(&cache).len(), 1);
    let second = cli_common::ok(&run(cache.to_str().unwrap(), &dir, &args), "curving, cached");
    // Timings aside, the JSON is the same.
    let strip = |s: &str| s.lines().filter(|l| !l.contains("seconds") && !l.contains("time_s")).collect::<Vec<_>>().join("\n");
    assert_eq!(strip(&off), strip(&first));
    assert_eq!(strip(&off), strip(&second));
    let _ = std::fs::remove_dir_all(&dir);
}
