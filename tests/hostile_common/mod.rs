//! Helpers of the tests that feed railfmu hostile files: scratch folders,
//! zip archives built by hand (honest or with lying headers), the release
//! CLI run as a child whose peak memory is read from the kernel (`wait4`),
//! small C libraries compiled for the test, and PE DLLs written byte by
//! byte (no Windows tool chain needed).
#![allow(dead_code)] // each test file uses a part

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A fresh folder for one test, removed when dropped.
pub struct Scratch(pub PathBuf);

impl Scratch {
    /// `railfmu-hostile-<name>-PID` under the temporary folder, emptied.
    pub fn new(name: &str) -> Scratch {
        let p = std::env::temp_dir().join(format!("railfmu-hostile-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Scratch(p)
    }

    /// A path inside.
    pub fn join(&self, p: &str) -> PathBuf {
        self.0.join(p)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The release CLI.
pub fn cli() -> PathBuf {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_railfmu"));
    assert!(exe.with_file_name("librailfmu.so").is_file(), "run `cargo build --release` first");
    exe
}

/// The entries of a zip archive: (name, bytes).
pub type Files = Vec<(String, Vec<u8>)>;

/// Writes `files` as a deflated zip archive to `path`.
pub fn write_zip(path: &Path, files: &[(String, Vec<u8>)]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (n, d) in files {
        z.start_file(n.as_str(), opts).unwrap();
        z.write_all(d).unwrap();
    }
    z.finish().unwrap();
}

/// Every entry of the zip archive at `path`.
pub fn read_zip(path: &Path) -> Files {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut d = Vec::new();
            f.read_to_end(&mut d).unwrap();
            (f.name().unwrap().into_owned(), d)
        })
        .collect()
}

/// `files` with the entry `name` replaced by (or, if absent, added as) `data`.
pub fn with_entry(files: &[(String, Vec<u8>)], name: &str, data: Vec<u8>) -> Files {
    let mut v: Files = files.iter().filter(|(n, _)| n != name).cloned().collect();
    v.push((name.to_string(), data));
    v
}

/// A good FMU of `vehicle` exported by the CLI into `dir`, and its entries.
pub fn good_fmu(dir: &Path, vehicle: &str) -> (PathBuf, Files) {
    let fmu = dir.join(format!("{vehicle}.fmu"));
    let out = Command::new(cli()).args(["export", vehicle, "-o", fmu.to_str().unwrap()]).output().unwrap();
    assert!(out.status.success(), "export: {}", String::from_utf8_lossy(&out.stderr));
    let files = read_zip(&fmu);
    (fmu, files)
}

/// Sets the uncompressed size that the local and the central header of the
/// entry `name` declare (32-bit fields, PKWARE APPNOTE 4.3.7 and 4.3.12: at
/// offset 22 of a local header, 24 of a central one).
pub fn set_declared_size(zip: &mut [u8], name: &str, size: u32) {
    let mut patched = 0;
    let mut i = 0;
    while i + 46 <= zip.len() {
        if zip[i..i + 4] == [0x50, 0x4b, 0x01, 0x02] {
            let le16 = |at: usize| u16::from_le_bytes([zip[at], zip[at + 1]]) as usize;
            let n = le16(i + 28);
            if zip.get(i + 46..i + 46 + n) == Some(name.as_bytes()) {
                let local = u32::from_le_bytes(zip[i + 42..i + 46].try_into().unwrap()) as usize;
                zip[i + 24..i + 28].copy_from_slice(&size.to_le_bytes());
                assert_eq!(zip[local..local + 4], [0x50, 0x4b, 0x03, 0x04], "local header of {name}");
                zip[local + 22..local + 26].copy_from_slice(&size.to_le_bytes());
                patched += 1;
            }
        }
        i += 1;
    }
    assert_eq!(patched, 1, "{name}: one central header");
}

/// What a run of the CLI gave.
#[derive(Debug)]
pub struct Run {
    /// Exit status (None: killed by a signal).
    pub code: Option<i32>,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
    /// Peak resident memory of the process, bytes (ru_maxrss, as GNU time reports it).
    pub peak_rss: u64,
}

/// GNU time, which reports the peak memory of the command it runs.
const TIME: &str = "/usr/bin/time";

/// Runs the CLI with `args` in `dir` (environment plus `env`) under GNU
/// time and returns its outputs and its peak memory. A child forked from
/// this (large) test process would count the parent's pages before its
/// exec; under time, the CLI is forked from a small process.
pub fn run_measured(dir: &Path, args: &[&str], env: &[(&str, &Path)]) -> Run {
    assert!(Path::new(TIME).exists(), "{TIME} is missing: install GNU time (Debian package time) to measure memory");
    let tag: String = args.join("_").replace('/', "_").chars().rev().take(40).collect();
    let rss_path = dir.join(format!(".rss-{tag}"));
    let mut cmd = Command::new(TIME);
    cmd.args(["-f", "%M", "-o"]).arg(&rss_path).arg(cli()).args(args).current_dir(dir).stdin(Stdio::null());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().unwrap();
    let rss = std::fs::read_to_string(&rss_path).unwrap();
    let _ = std::fs::remove_file(&rss_path);
    // The last line is the number (a line before says when the command was killed).
    let kb: u64 = rss.lines().last().and_then(|l| l.trim().parse().ok()).unwrap_or_else(|| panic!("time wrote {rss:?}"));
    Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        peak_rss: kb * 1024,
    }
}

/// Compiles the C source `code` with `compiler` (e.g. `cc`) into the shared
/// library `out`; panics with the compiler's message if that fails.
pub fn compile_library(compiler: &str, code: &str, out: &Path, extra: &[&str]) {
    let src = out.with_extension("c");
    std::fs::write(&src, code).unwrap();
    let r = Command::new(compiler)
        .args(["-shared", "-fPIC", "-O0", "-o", out.to_str().unwrap(), src.to_str().unwrap()])
        .args(extra)
        .output()
        .unwrap_or_else(|e| panic!("{compiler} cannot run ({e}): the test builds a library with it"));
    assert!(r.status.success(), "{compiler}: {}", String::from_utf8_lossy(&r.stderr));
}

/// C definitions of the FMI 2.0 functions `names` as stubs that return 0
/// (only their symbols matter), each prefixed by `decl` (e.g.
/// `__declspec(dllexport)`).
pub fn fmi_stubs(names: &[&str], decl: &str) -> String {
    names.iter().map(|n| format!("{decl} int {n}(void) {{ return 0; }}\n")).collect()
}

/// A minimal PE32+ x86-64 DLL (Microsoft PE/COFF specification, sections
/// 3 and 6.3): a DOS header, the COFF header (machine 0x8664,
/// IMAGE_FILE_DLL), the PE32+ optional header with its 16 data directories,
/// one section `.edata` holding the export directory, and the exports
/// `names` (sorted, as the loader needs), each at its own address after the
/// directory (so that none is a forwarder). `dll` sets IMAGE_FILE_DLL
/// (without it the file is an executable).
pub fn pe_dll(names: &[&str], dll: bool) -> Vec<u8> {
    const SECTION_RVA: u32 = 0x1000;
    const FILE_ALIGN: u32 = 0x200;
    let mut names: Vec<&str> = names.to_vec();
    names.sort();
    let n = names.len() as u32;
    // The section: export directory (40 bytes), address table, name
    // pointers, ordinals, the DLL's name and the names, then the "code".
    let dir_len = 40u32;
    let functions_at = SECTION_RVA + dir_len;
    let name_pointers_at = functions_at + 4 * n;
    let ordinals_at = name_pointers_at + 4 * n;
    let strings_at = ordinals_at + 2 * n;
    let mut strings: Vec<u8> = b"railfmu.dll\0".to_vec();
    let mut name_rvas = Vec::new();
    for name in &names {
        name_rvas.push(strings_at + strings.len() as u32);
        strings.extend_from_slice(name.as_bytes());
        strings.push(0);
    }
    let export_len = strings_at + strings.len() as u32 - SECTION_RVA;
    let code_at = SECTION_RVA + export_len.next_multiple_of(16);
    let mut sec = Vec::new();
    let u16le = |v: &mut Vec<u8>, x: u16| v.extend_from_slice(&x.to_le_bytes());
    let u32le = |v: &mut Vec<u8>, x: u32| v.extend_from_slice(&x.to_le_bytes());
    let u64le = |v: &mut Vec<u8>, x: u64| v.extend_from_slice(&x.to_le_bytes());
    u32le(&mut sec, 0); // Characteristics
    u32le(&mut sec, 0); // TimeDateStamp
    u16le(&mut sec, 0); // MajorVersion
    u16le(&mut sec, 0); // MinorVersion
    u32le(&mut sec, strings_at); // Name
    u32le(&mut sec, 1); // Base (first ordinal)
    u32le(&mut sec, n); // NumberOfFunctions
    u32le(&mut sec, n); // NumberOfNames
    u32le(&mut sec, functions_at);
    u32le(&mut sec, name_pointers_at);
    u32le(&mut sec, ordinals_at);
    for i in 0..n {
        u32le(&mut sec, code_at + 16 * i);
    }
    for r in &name_rvas {
        u32le(&mut sec, *r);
    }
    for i in 0..n {
        u16le(&mut sec, i as u16);
    }
    sec.extend_from_slice(&strings);
    sec.resize((code_at - SECTION_RVA) as usize, 0);
    for _ in 0..n {
        // xor eax, eax; ret; padding
        sec.extend_from_slice(&[0x31, 0xc0, 0xc3]);
        sec.resize(sec.len() + 13, 0xcc);
    }
    let virtual_size = sec.len() as u32;
    let raw_size = virtual_size.next_multiple_of(FILE_ALIGN);
    sec.resize(raw_size as usize, 0);

    let mut f = Vec::new();
    // DOS header: "MZ", e_lfanew at 0x3c.
    f.extend_from_slice(b"MZ");
    f.resize(0x3c, 0);
    u32le(&mut f, 0x40);
    f.extend_from_slice(b"PE\0\0");
    // COFF header.
    u16le(&mut f, 0x8664); // Machine: x86-64
    u16le(&mut f, 1); // NumberOfSections
    u32le(&mut f, 0); // TimeDateStamp
    u32le(&mut f, 0); // PointerToSymbolTable
    u32le(&mut f, 0); // NumberOfSymbols
    u16le(&mut f, 240); // SizeOfOptionalHeader (PE32+, 16 directories)
    u16le(&mut f, if dll { 0x2022 } else { 0x0022 }); // EXECUTABLE_IMAGE | LARGE_ADDRESS_AWARE (| DLL)
    // Optional header, PE32+.
    u16le(&mut f, 0x20b); // Magic
    f.extend_from_slice(&[14, 0]); // linker version
    u32le(&mut f, 0); // SizeOfCode
    u32le(&mut f, raw_size); // SizeOfInitializedData
    u32le(&mut f, 0); // SizeOfUninitializedData
    u32le(&mut f, 0); // AddressOfEntryPoint (none)
    u32le(&mut f, SECTION_RVA); // BaseOfCode
    u64le(&mut f, 0x1_8000_0000); // ImageBase
    u32le(&mut f, 0x1000); // SectionAlignment
    u32le(&mut f, FILE_ALIGN); // FileAlignment
    for v in [6u16, 0, 0, 0, 6, 0] {
        u16le(&mut f, v); // OS, image and subsystem versions
    }
    u32le(&mut f, 0); // Win32VersionValue
    u32le(&mut f, SECTION_RVA + virtual_size.next_multiple_of(0x1000)); // SizeOfImage
    u32le(&mut f, FILE_ALIGN); // SizeOfHeaders
    u32le(&mut f, 0); // CheckSum
    u16le(&mut f, 2); // Subsystem: Windows GUI
    u16le(&mut f, 0x0160); // DllCharacteristics: high entropy VA, dynamic base, NX
    for v in [0x100000u64, 0x1000, 0x100000, 0x1000] {
        u64le(&mut f, v); // stack and heap reserve, commit
    }
    u32le(&mut f, 0); // LoaderFlags
    u32le(&mut f, 16); // NumberOfRvaAndSizes
    u32le(&mut f, SECTION_RVA); // export table
    u32le(&mut f, export_len);
    for _ in 1..16 {
        u64le(&mut f, 0);
    }
    // Section header.
    f.extend_from_slice(b".edata\0\0");
    u32le(&mut f, virtual_size);
    u32le(&mut f, SECTION_RVA);
    u32le(&mut f, raw_size);
    u32le(&mut f, FILE_ALIGN); // PointerToRawData
    u32le(&mut f, 0);
    u32le(&mut f, 0);
    u16le(&mut f, 0);
    u16le(&mut f, 0);
    u32le(&mut f, 0x6000_0020 | 0x4000_0040); // CODE | EXECUTE | READ | INITIALIZED_DATA
    assert!(f.len() <= FILE_ALIGN as usize);
    f.resize(FILE_ALIGN as usize, 0);
    f.extend_from_slice(&sec);
    f
}
