//! `railfmu export` with the binaries of several platforms (issue 17,
//! point 2): every binary it finds goes into the FMU, `--platforms` chooses
//! and refuses a platform without a binary naming the command that builds
//! it, a binary of the wrong format is refused before anything is written,
//! and `railfmu inspect` checks each platform's binary of the result.
//!
//! The search is tested on the release CLI laid out in a folder of its own
//! as cargo lays out target/ (`target/release/railfmu` with the library
//! beside it, `target/x86_64-unknown-linux-gnu/fmu/librailfmu.so`,
//! `target/x86_64-pc-windows-gnu/fmu/railfmu.dll`), hard links of the real
//! files, so that what this checkout has built does not change the answer.
//! The win64 DLL is written byte by byte (`hostile_common::pe_dll`): a
//! PE32+ x86-64 DLL exporting the 34 FMI functions, which export and
//! inspect read and never run. (The real DLL under wine is
//! scripts/test-win64.sh's part.)

mod cli_common;
mod hostile_common;

use cli_common::{entries, entry};
use hostile_common::pe_dll;
use railfmu::export::inspect::FMI2_CS_FUNCTIONS;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The release CLI and its library.
fn release() -> (PathBuf, PathBuf) {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_railfmu"));
    let lib = exe.with_file_name("librailfmu.so");
    assert!(lib.is_file(), "{} is missing: run `cargo build --release` first", lib.display());
    (exe, lib)
}

/// A fresh folder `railfmu-platforms-NAME-PID` holding `target/release/`
/// with a hard link (or copy) of the CLI: the program the tests run.
struct Layout {
    root: PathBuf,
}

impl Layout {
    fn new(name: &str) -> Layout {
        let root = std::env::temp_dir().join(format!("railfmu-platforms-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        std::fs::create_dir_all(root.join("target/release")).unwrap();
        let l = Layout { root };
        l.link(&release().0, "target/release/railfmu");
        l
    }

    fn path(&self, rel: &str) -> PathBuf {
        self.root.join(rel)
    }

    /// `from` at `rel` inside (a hard link: /proc/self/exe of the linked
    /// CLI is then its path here; a copy where linking fails).
    fn link(&self, from: &Path, rel: &str) {
        let to = self.path(rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        if std::fs::hard_link(from, &to).is_err() {
            std::fs::copy(from, &to).unwrap();
        }
    }

    fn write(&self, rel: &str, data: &[u8]) {
        let to = self.path(rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::write(to, data).unwrap();
    }

    /// Runs the CLI of this layout in its root, with the environment
    /// variables of the search removed and `env` set.
    fn run(&self, args: &[&str], env: &[(&str, &Path)]) -> Output {
        let mut c = Command::new(self.path("target/release/railfmu"));
        c.args(args).current_dir(&self.root).env_remove("RAILFMU_LIBRARY").env_remove("RAILFMU_LIBRARY_WIN64");
        for (k, v) in env {
            c.env(k, v);
        }
        c.output().unwrap()
    }
}

impl Drop for Layout {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.root);
    }
}

const SO: &str = "target/x86_64-unknown-linux-gnu/fmu/librailfmu.so";
const DLL: &str = "target/x86_64-pc-windows-gnu/fmu/railfmu.dll";

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The output of a run that must succeed.
fn ok(out: &Output, what: &str) -> (String, String) {
    assert!(out.status.success(), "{what} failed:\n{}\n{}", text(&out.stdout), text(&out.stderr));
    (text(&out.stdout), text(&out.stderr))
}

/// The standard error of a run that must fail with status 2, nothing written.
fn refused(l: &Layout, args: &[&str], env: &[(&str, &Path)]) -> String {
    let out = l.run(args, env);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {}\n{}", text(&out.stdout), text(&out.stderr));
    assert!(!l.path("v.fmu").exists(), "{args:?}: a refused export wrote the FMU");
    text(&out.stderr)
}

/// The binaries in an FMU: their entry names, sorted.
fn binaries(fmu: &Path) -> Vec<String> {
    let mut v: Vec<String> = entries(fmu).into_iter().map(|(n, _)| n).filter(|n| n.starts_with("binaries/")).collect();
    v.sort();
    v
}

#[test]
fn every_binary_found_goes_in_and_inspect_checks_each() {
    let (_, lib) = release();
    let l = Layout::new("found");
    l.link(&lib, "target/release/librailfmu.so");
    // Stands for the portable build; a copy with one byte more, so that it
    // is told apart from the release library.
    let mut portable = std::fs::read(&lib).unwrap();
    portable.push(1);
    l.write(SO, &portable);
    let dll = pe_dll(&FMI2_CS_FUNCTIONS, true);
    l.write(DLL, &dll);

    let (stdout, stderr) = ok(&l.run(&["export", "-o", "v.fmu"], &[]), "export");
    let fmu = l.path("v.fmu");
    assert!(stdout.trim_end().ends_with("binaries for linux64, win64)"), "{stdout}");
    assert!(!stderr.contains("warning"), "the portable build is newer than the release library: {stderr}");
    assert_eq!(binaries(&fmu), ["binaries/linux64/railfmu.so", "binaries/win64/railfmu.dll"]);
    assert!(entry(&fmu, "binaries/linux64/railfmu.so") == portable, "linux64 is the build of target/x86_64-unknown-linux-gnu/fmu");
    assert!(entry(&fmu, "binaries/win64/railfmu.dll") == dll);

    // inspect reads both binaries (format, machine, the 34 exports).
    let (report, _) = ok(&l.run(&["inspect", "v.fmu"], &[]), "inspect");
    for line in [
        "ok   binary: binaries/linux64/railfmu.so is an ELF 64-bit x86-64 shared library exporting all 34",
        "ok   binary: binaries/win64/railfmu.dll is a PE32+ x86-64 DLL exporting all 34",
    ] {
        assert!(report.lines().any(|r| r.trim_start().starts_with(line)), "no line {line:?} in\n{report}");
    }

    // --platforms linux64 leaves the DLL out; the environment variables
    // come before target/.
    std::fs::remove_file(&fmu).unwrap();
    ok(&l.run(&["export", "-o", "v.fmu", "--platforms", "linux64"], &[]), "export --platforms linux64");
    assert_eq!(binaries(&fmu), ["binaries/linux64/railfmu.so"]);
    let other = pe_dll(&[FMI2_CS_FUNCTIONS.as_slice(), &["railfmu_extra"]].concat(), true);
    l.write("other.dll", &other);
    let env: [(&str, &Path); 2] = [("RAILFMU_LIBRARY", &lib), ("RAILFMU_LIBRARY_WIN64", &l.path("other.dll"))];
    ok(&l.run(&["export", "-o", "v.fmu"], &env), "export with the variables");
    assert!(entry(&fmu, "binaries/linux64/railfmu.so") == std::fs::read(&lib).unwrap(), "RAILFMU_LIBRARY");
    assert!(entry(&fmu, "binaries/win64/railfmu.dll") == other, "RAILFMU_LIBRARY_WIN64");
    // The options come before the variables.
    ok(&l.run(&["export", "-o", "v.fmu", "--library-win64", DLL], &env), "export --library-win64");
    assert!(entry(&fmu, "binaries/win64/railfmu.dll") == dll, "--library-win64");
}

#[test]
fn a_platform_without_a_binary_is_refused_with_its_build_command() {
    let (_, lib) = release();
    let l = Layout::new("missing");
    // Nothing but the CLI: no linux64 binary at all.
    let e = refused(&l, &["export", "-o", "v.fmu"], &[]);
    assert!(e.contains("no linux64 binary") && e.contains("build it with `bash scripts/build-linux64.sh`"), "{e}");

    // The release library alone: packaged, with a warning that it is not the portable one.
    l.link(&lib, "target/release/librailfmu.so");
    let (stdout, stderr) = ok(&l.run(&["export", "-o", "v.fmu"], &[]), "export with the release library");
    assert!(stdout.trim_end().ends_with("binaries for linux64)"), "{stdout}");
    assert!(stderr.contains("warning: packaging the release build") && stderr.contains("bash scripts/build-linux64.sh"), "{stderr}");
    assert_eq!(binaries(&l.path("v.fmu")), ["binaries/linux64/railfmu.so"]);
    std::fs::remove_file(l.path("v.fmu")).unwrap();

    // win64 asked for without a DLL: refused with the command that builds it.
    let e = refused(&l, &["export", "-o", "v.fmu", "--platforms", "linux64,win64"], &[]);
    assert!(e.contains("no win64 binary") && e.contains("--library-win64, RAILFMU_LIBRARY_WIN64"), "{e}");
    assert!(e.contains("build it with `bash scripts/build-win64.sh`"), "{e}");
    // Unknown names, names of platforms railfmu does not build, and a list without linux64.
    for (list, says) in [
        ("linux64,windows", "--platforms: unknown platform \"windows\"; allowed: linux64, win64"),
        ("linux64,win32", "--platforms: railfmu builds no win32 binary; allowed: linux64, win64"),
        ("win64", "--platforms: \"win64\" leaves out linux64"),
    ] {
        let e = refused(&l, &["export", "-o", "v.fmu", "--platforms", list], &[]);
        assert!(e.contains(says), "{list}: {e}");
    }
}

#[test]
fn a_binary_of_the_wrong_kind_is_refused_before_anything_is_written() {
    let (_, lib) = release();
    let l = Layout::new("wrong");
    l.link(&lib, "target/release/librailfmu.so");
    let all = pe_dll(&FMI2_CS_FUNCTIONS, true);
    let fewer: Vec<&str> = FMI2_CS_FUNCTIONS.iter().copied().filter(|f| *f != "fmi2DoStep").collect();
    l.write("fewer.dll", &pe_dll(&fewer, true));
    l.write("exe.dll", &pe_dll(&FMI2_CS_FUNCTIONS, false));
    l.write("all.dll", &all);
    let lib_s = lib.to_string_lossy().into_owned();
    for (args, says) in [
        (
            vec!["--library-win64", "fewer.dll"],
            "--library-win64: the win64 binary fewer.dll exports 33 of the 34 FMI 2.0 co-simulation functions; missing: fmi2DoStep",
        ),
        (vec!["--library-win64", "exe.dll"], "the win64 binary exe.dll is a PE32+ x86-64 executable, not a PE32+ x86-64 DLL"),
        (vec!["--library-win64", lib_s.as_str()], "is an ELF 64-bit x86-64 shared library, not a PE32+ x86-64 DLL as win64 needs"),
        (
            vec!["--library", "all.dll"],
            "--library: the linux64 binary all.dll is a PE32+ x86-64 DLL, not an ELF 64-bit x86-64 shared library",
        ),
        (vec!["--library-win64", "missing.dll"], "--library-win64: cannot read the FMU library missing.dll for win64"),
    ] {
        let mut a = vec!["export", "-o", "v.fmu"];
        a.extend(&args);
        let e = refused(&l, &a, &[]);
        assert!(e.contains(says), "{args:?}: {e}");
    }
    // A DLL named by its option that --platforms leaves out would be ignored: refused.
    let e = refused(&l, &["export", "-o", "v.fmu", "--library-win64", "all.dll", "--platforms", "linux64"], &[]);
    assert!(e.contains("--platforms: the list leaves out win64, for which --library-win64 names all.dll"), "{e}");
    // A variable naming a missing file says so.
    let e = refused(&l, &["export", "-o", "v.fmu"], &[("RAILFMU_LIBRARY_WIN64", Path::new("gone.dll"))]);
    assert!(e.contains("RAILFMU_LIBRARY_WIN64: cannot read the FMU library gone.dll for win64"), "{e}");
}

#[test]
fn a_stale_portable_build_is_packaged_with_a_warning() {
    let (_, lib) = release();
    let l = Layout::new("stale");
    l.write(SO, &std::fs::read(&lib).unwrap());
    l.write(DLL, &pe_dll(&FMI2_CS_FUNCTIONS, true));
    // The release library written after them: newer.
    std::thread::sleep(std::time::Duration::from_millis(50));
    std::fs::copy(&lib, l.path("target/release/librailfmu.so")).unwrap();
    let (_, stderr) = ok(&l.run(&["export", "-o", "v.fmu"], &[]), "export");
    for cmd in ["bash scripts/build-linux64.sh", "bash scripts/build-win64.sh"] {
        assert!(
            stderr.lines().any(|w| w.starts_with("warning: ") && w.contains("is older than the release build") && w.contains(cmd)),
            "{cmd}: {stderr}"
        );
    }
    assert_eq!(binaries(&l.path("v.fmu")), ["binaries/linux64/railfmu.so", "binaries/win64/railfmu.dll"]);
}
