//! An FMU never embeds a path of the machine that built it (issue #6): the
//! text files are checked by `railfmu inspect` (tests/inspect.rs); this test
//! checks the FMU's binary, the release cdylib, for the checkout's path and
//! cargo's home (panic locations of our code and of the crates we use, debug
//! info). `scripts/setup.sh` remaps both with `--remap-path-prefix` in a
//! machine-local `.cargo/config.toml`.

use std::path::Path;

fn contains(hay: &[u8], needle: &[u8]) -> usize {
    hay.windows(needle.len()).filter(|w| *w == needle).count()
}

#[test]
fn the_fmu_binary_holds_no_build_paths() {
    let root = env!("CARGO_MANIFEST_DIR");
    let lib = Path::new(root).join("target/release/librailfmu.so");
    let bytes = std::fs::read(&lib).unwrap_or_else(|e| panic!("{}: {e} (build with scripts/setup.sh first)", lib.display()));
    let home =
        std::env::var("CARGO_HOME").ok().or_else(|| std::env::var("HOME").ok().map(|h| format!("{h}/.cargo"))).expect("CARGO_HOME or HOME");
    for needle in [root.to_string(), home] {
        let n = contains(&bytes, needle.as_bytes());
        assert_eq!(
            n,
            0,
            "{} holds {n} copies of the build path {needle}: build through scripts/setup.sh, which writes .cargo/config.toml with --remap-path-prefix",
            lib.display()
        );
    }
}
