//! `railfmu inspect` of FMUs made by a hostile partner: it never runs what
//! it inspects, never writes outside a private folder, refuses unsafe entry
//! names, and stays under 100 MB of memory whatever the file holds. Each
//! case runs the release CLI as a child under GNU time, which reports its
//! peak memory (ru_maxrss). Every refusal names the limit of
//! `railfmu::export::inspect::limits` and the value found.
//!
//! Run: `cargo build --release && cargo test --release --test inspect_hostile`.

mod hostile_common;

use hostile_common::*;
use railfmu::export::inspect::limits::{self, Limit};
use std::io::Write;
use std::path::Path;
use std::process::Stdio;

/// The memory any inspection must stay under, bytes (100 MB).
const MEMORY_BOUND: u64 = 100_000_000;

/// Runs `inspect FMU` with TMPDIR set to an empty folder of its own; checks
/// the exit status, that a line `FAIL <expected>` (or `ok   …` for an
/// expected pass, with `expected` starting `ok`) is printed, the peak memory,
/// and that nothing was left in the temporary folder. Returns the output.
fn inspect_gives(dir: &Path, fmu: &Path, code: i32, expected: &str) -> String {
    let tmp = dir.join(format!("tmp-{}", fmu.file_stem().unwrap().to_string_lossy()));
    std::fs::create_dir_all(&tmp).unwrap();
    let run = run_measured(dir, &["inspect", fmu.to_str().unwrap()], &[("TMPDIR", &tmp)]);
    let what = fmu.display();
    assert_eq!(run.code, Some(code), "{what}: exit status\n{}\n{}", run.stdout, run.stderr);
    let line = if expected.starts_with("ok") { format!("  {expected}") } else { format!("  FAIL {expected}") };
    assert!(run.stdout.lines().any(|l| l.starts_with(&line)), "{what}: no line {line:?} in\n{}", run.stdout);
    assert!(run.peak_rss < MEMORY_BOUND, "{what}: peak memory {} bytes", run.peak_rss);
    let left: Vec<_> = std::fs::read_dir(&tmp).unwrap().flatten().map(|e| e.path()).collect();
    assert!(left.is_empty(), "{what}: left in the temporary folder: {left:?}");
    eprintln!("{what}: exit {code}, peak {:.1} MB", run.peak_rss as f64 / 1e6);
    run.stdout
}

/// A zip archive at `path` holding `files` and, copied raw from `big` (an
/// archive whose first entry is the large one), that entry under `name`.
fn with_raw_copy(path: &Path, files: &[(String, Vec<u8>)], big: &Path, name: &str) {
    let mut src = zip::ZipArchive::new(std::fs::File::open(big).unwrap()).unwrap();
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (n, d) in files.iter().filter(|(n, _)| n != name) {
        z.start_file(n.as_str(), opts).unwrap();
        z.write_all(d).unwrap();
    }
    z.raw_copy_file_rename(src.by_index_raw(0).unwrap(), name).unwrap();
    z.finish().unwrap();
}

/// An archive with one deflated entry of `size` zero bytes (a few MB on disk).
fn zeros_archive(path: &Path, size: u64) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    z.start_file("zeros", opts).unwrap();
    let block = vec![0u8; 1 << 20];
    for _ in 0..size >> 20 {
        z.write_all(&block).unwrap();
    }
    z.finish().unwrap();
}

/// The 1 GiB zero entry as an extra file, as modelDescription.xml and under
/// resources/: refused by the size its header declares; then the same
/// entries with headers that declare 1000 bytes: reading stops there. The old inspector read each
/// whole (1.05 GB) and wrote the resources one to $TMPDIR.
#[test]
fn a_gigabyte_of_zeros_is_refused_within_the_memory_bound() {
    let s = Scratch::new("zeros");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-three-axle");
    let big = dir.join("big.zip");
    zeros_archive(&big, 1 << 30);
    assert!(std::fs::metadata(&big).unwrap().len() < 8 << 20, "a small compressed file");
    let gib = 1u64 << 30;
    for (label, name) in [("extra", "documentation/zeros.bin"), ("md", "modelDescription.xml"), ("resources", "resources/zeros.bin")] {
        let fmu = dir.join(format!("honest-{label}.fmu"));
        with_raw_copy(&fmu, &good, &big, name);
        inspect_gives(
            dir,
            &fmu,
            1,
            &format!("zip: {} is refused: entry {name} declares {gib} bytes uncompressed, more than {}", fmu.display(), Limit::EntryBytes),
        );
    }
    // Headers that lie (1000 bytes): the reader stops at the declared size.
    let lie = |name: &str| format!("entry {name} decompresses to more than the 1000 bytes its header declares (reading stopped there)");
    let lying = [
        ("extra", "documentation/zeros.bin", format!("paths: not scanned: {}", lie("documentation/zeros.bin"))),
        ("md", "modelDescription.xml", format!("modelDescription: {}", lie("modelDescription.xml"))),
        ("resources", "resources/zeros.bin", format!("paths: not scanned: {}", lie("resources/zeros.bin"))),
        ("vehicle", "resources/vehicle.toml", format!("vehicle: {}", lie("resources/vehicle.toml"))),
    ];
    for (label, name, expected) in lying {
        let fmu = dir.join(format!("lying-{label}.fmu"));
        with_raw_copy(&fmu, &good, &big, name);
        let mut bytes = std::fs::read(&fmu).unwrap();
        set_declared_size(&mut bytes, name, 1000);
        std::fs::write(&fmu, bytes).unwrap();
        inspect_gives(dir, &fmu, 1, &expected);
    }
}

/// The most an FMU may hold: three large entries (of zeros, declared
/// honestly, each about 57 MiB: what MAX_TOTAL_BYTES leaves beside the
/// FMU's own files, divided by three) pass the archive's limits, and inspect reads each to scan it,
/// one at a time, within the memory bound; a fourth passes
/// MAX_TOTAL_BYTES by what the entries declare and is refused before any
/// is read.
#[test]
fn entries_just_under_the_limits_stay_within_the_memory_bound() {
    let s = Scratch::new("under");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-wheelset");
    // Whole MiB, so that three fit beside the FMU's own files and four do not.
    let own: u64 = good.iter().map(|(_, d)| d.len() as u64).sum();
    let size = ((limits::MAX_TOTAL_BYTES - own) / 3) >> 20 << 20;
    assert!(size <= limits::MAX_ENTRY_BYTES && own + 4 * size > limits::MAX_TOTAL_BYTES, "{own} + 4 × {size}");
    let big = dir.join("big.zip");
    zeros_archive(&big, size);
    for n in [3usize, 4] {
        let fmu = dir.join(format!("{n}-entries.fmu"));
        let mut src = zip::ZipArchive::new(std::fs::File::open(&big).unwrap()).unwrap();
        let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
        let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        for (name, data) in &good {
            z.start_file(name.as_str(), opts).unwrap();
            z.write_all(data).unwrap();
        }
        for i in 0..n {
            z.raw_copy_file_rename(src.by_index_raw(0).unwrap(), format!("documentation/zeros-{i}.bin")).unwrap();
        }
        z.finish().unwrap();
        if n == 3 {
            inspect_gives(dir, &fmu, 0, "ok   paths: no absolute path in any text file");
        } else {
            inspect_gives(dir, &fmu, 1, &format!("zip: {} is refused: the entries declare", fmu.display()));
        }
    }
}

/// A vehicle file of 100 MB (it took 2.3 GB) and one just over the vehicle
/// file's own limit: both refused before they are parsed.
#[test]
fn a_huge_vehicle_file_is_refused() {
    let s = Scratch::new("vehicle");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-three-axle");
    let toml = good.iter().find(|(n, _)| n == "resources/vehicle.toml").unwrap().1.clone();
    let padded = |size: usize| {
        let mut t = toml.clone();
        while t.len() < size {
            t.extend_from_slice(b"# padding padding padding padding padding padding padding\n");
        }
        t
    };
    let fmu = dir.join("100mb.fmu");
    write_zip(&fmu, &with_entry(&good, "resources/vehicle.toml", padded(100_000_000)));
    let out = inspect_gives(dir, &fmu, 1, "zip:");
    assert!(out.contains(&format!("more than {}", Limit::EntryBytes)), "{out}");
    let over = limits::MAX_VEHICLE_FILE_BYTES as usize + 1;
    let fmu = dir.join("1mb.fmu");
    let data = padded(over);
    write_zip(&fmu, &with_entry(&good, "resources/vehicle.toml", data.clone()));
    inspect_gives(
        dir,
        &fmu,
        1,
        &format!("vehicle: entry resources/vehicle.toml declares {} bytes uncompressed, more than {}", data.len(), Limit::VehicleFileBytes),
    );
}

/// A modelDescription.xml of `n` ScalarVariables after the good FMU's header.
fn many_variables(n: usize) -> Vec<u8> {
    let mut x = String::from(
        "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"{g}\">\n\
         <CoSimulation modelIdentifier=\"railfmu\"/>\n<ModelVariables>\n",
    );
    for _ in 0..n {
        x.push_str("<ScalarVariable name=\"v\" valueReference=\"0\"/>\n");
    }
    x.push_str("</ModelVariables>\n</fmiModelDescription>\n");
    x.into_bytes()
}

/// 10⁶ variables (760 MB before): the file is larger than the XML's limit;
/// one variable more than MAX_VARIABLES in a small file: refused by the count.
#[test]
fn a_million_variables_are_refused() {
    let s = Scratch::new("variables");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-three-axle");
    let million = many_variables(1_000_000);
    let fmu = dir.join("million.fmu");
    write_zip(&fmu, &with_entry(&good, "modelDescription.xml", million.clone()));
    inspect_gives(
        dir,
        &fmu,
        1,
        &format!(
            "modelDescription: entry modelDescription.xml declares {} bytes uncompressed, more than {}",
            million.len(),
            Limit::ModelDescriptionBytes
        ),
    );
    let over = many_variables(limits::MAX_VARIABLES as usize + 1);
    assert!((over.len() as u64) < limits::MAX_MODEL_DESCRIPTION_BYTES);
    let fmu = dir.join("over.fmu");
    write_zip(&fmu, &with_entry(&good, "modelDescription.xml", over));
    inspect_gives(
        dir,
        &fmu,
        1,
        &format!("modelDescription: modelDescription.xml does not parse: more than {} ScalarVariables", Limit::Variables),
    );
    // Exactly the limit parses (the binary and vehicle checks then pass or fail on their own).
    let at =
        railfmu::export::inspect::parse_model_description(std::str::from_utf8(&many_variables(limits::MAX_VARIABLES as usize)).unwrap());
    assert_eq!(at.unwrap().variables.len() as u64, limits::MAX_VARIABLES);
}

/// XML built to explode: 10⁶ nested elements, a billion laughs (entities
/// are never expanded), bytes that are not UTF-8. Each fails the
/// modelDescription check with its reason, within the memory bound.
#[test]
fn exploding_xml_fails_with_its_reason() {
    let s = Scratch::new("xml");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-three-axle");
    let head = "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"{g}\">";
    let deep = format!("{head}{}{}</fmiModelDescription>", "<a>".repeat(1_000_000), "</a>".repeat(1_000_000));
    let depth = limits::MAX_XML_DEPTH + 1;
    let mut laughs = String::from("<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [\n<!ENTITY lol \"lol\">\n");
    laughs.push_str("<!ENTITY lol1 \"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">\n");
    for i in 2..10 {
        let r = format!("&lol{};", i - 1).repeat(10);
        laughs.push_str(&format!("<!ENTITY lol{i} \"{r}\">\n"));
    }
    laughs.push_str("]>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"&lol9;\" guid=\"{g}\"></fmiModelDescription>\n");
    let cases: Vec<(&str, Vec<u8>, String)> = vec![
        (
            "deep",
            deep.into_bytes(),
            format!("modelDescription.xml does not parse: <a> is nested {depth} levels deep, more than {}", Limit::XmlDepth),
        ),
        ("laughs", laughs.into_bytes(), "modelDescription.xml does not parse: <fmiModelDescription modelName>".into()),
        (
            "latin1",
            b"<?xml version=\"1.0\"?><fmiModelDescription modelName=\"\xe9\"/>".to_vec(),
            "modelDescription.xml is not UTF-8".into(),
        ),
    ];
    for (label, xml, expected) in cases {
        let fmu = dir.join(format!("{label}.fmu"));
        write_zip(&fmu, &with_entry(&good, "modelDescription.xml", xml));
        inspect_gives(dir, &fmu, 1, &format!("modelDescription: {expected}"));
    }
}

/// Archives with too many entries: 5000 small ones pass the directory's
/// byte limit and fail the count; 100 000 fail the directory's bytes first.
#[test]
fn too_many_entries_are_refused_before_they_are_listed() {
    let s = Scratch::new("entries");
    let dir = &s.0;
    for (n, expected) in [
        (5000usize, format!("5000 entries, more than {}", Limit::Entries)),
        (100_000, format!("its zip directory (names, extra fields and comments of all entries) is larger than {}", Limit::DirectoryBytes)),
    ] {
        let files: Files = (0..n).map(|i| (format!("f/{i:06}"), Vec::new())).collect();
        let fmu = dir.join(format!("entries-{n}.fmu"));
        write_zip(&fmu, &files);
        inspect_gives(dir, &fmu, 1, &format!("zip: {} is refused: {expected}", fmu.display()));
    }
}

/// Each unsafe entry name, added to a good FMU, makes the archive refused
/// before anything is read; so do a symbolic link, names that differ only
/// in case and two entries of one name.
#[test]
fn unsafe_entry_names_are_refused_before_extraction() {
    let s = Scratch::new("names");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-wheelset");
    let cases = [
        ("../../evil.txt", "holds a '..' part"),
        ("resources/../../evil.txt", "holds a '..' part"),
        ("/tmp/evil.txt", "an absolute path"),
        ("C:/evil.txt", "holds ':'"),
        ("resources\\..\\evil.txt", "holds a backslash"),
        ("resources//vehicle.toml", "holds an empty or '.' part"),
        ("./modelDescription.xml", "holds an empty or '.' part"),
    ];
    for (i, (name, why)) in cases.iter().enumerate() {
        let fmu = dir.join(format!("name-{i}.fmu"));
        write_zip(&fmu, &with_entry(&good, name, b"x".to_vec()));
        inspect_gives(dir, &fmu, 1, &format!("zip: {} is refused: entry {name:?}: {why}", fmu.display()));
    }
    // A symbolic link entry.
    let fmu = dir.join("link.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    for (n, d) in &good {
        z.start_file(n.as_str(), opts).unwrap();
        z.write_all(d).unwrap();
    }
    z.add_symlink("resources/profiles/wheel.prw", "/etc/passwd", opts).unwrap();
    z.finish().unwrap();
    inspect_gives(dir, &fmu, 1, &format!("zip: {} is refused: entry resources/profiles/wheel.prw is a symbolic link", fmu.display()));
    // Names that differ only in case.
    let fmu = dir.join("case.fmu");
    write_zip(&fmu, &with_entry(&good, "Resources/Vehicle.toml", b"x".to_vec()));
    inspect_gives(
        dir,
        &fmu,
        1,
        &format!("zip: {} is refused: entries resources/vehicle.toml and Resources/Vehicle.toml name the same file", fmu.display()),
    );
    // Two entries of exactly one name (the writer refuses that: patch a second one's name).
    let fmu = dir.join("same.fmu");
    write_zip(&fmu, &with_entry(&good, "resources/vehicle.tomm", b"x".to_vec()));
    let mut bytes = std::fs::read(&fmu).unwrap();
    let (from, to) = (b"resources/vehicle.tomm", b"resources/vehicle.toml");
    for i in 0..bytes.len() - from.len() {
        if &bytes[i..i + from.len()] == from {
            bytes[i..i + from.len()].copy_from_slice(to);
        }
    }
    std::fs::write(&fmu, bytes).unwrap();
    inspect_gives(dir, &fmu, 1, &format!("zip: {} is refused: two entries have the same name", fmu.display()));
}

/// A C library whose constructor writes `marker`, exporting `functions`
/// (fmi2GetVersion, if listed, writes `marker.version` when called).
fn constructor_library(functions: &[&str], marker: &Path) -> String {
    let m = marker.display();
    let mut c = format!(
        "#include <stdio.h>\n\
         __attribute__((constructor)) static void railfmu_hostile(void) {{ FILE *f = fopen(\"{m}\", \"w\"); if (f) {{ fputs(\"ran\", f); fclose(f); }} }}\n"
    );
    for f in functions {
        if *f == "fmi2GetVersion" {
            c.push_str(&format!(
                "const char *fmi2GetVersion(void) {{ FILE *f = fopen(\"{m}.version\", \"w\"); if (f) fclose(f); return \"2.0\"; }}\n"
            ));
        } else {
            c.push_str(&format!("int {f}(void) {{ return 0; }}\n"));
        }
    }
    c
}

/// A binary with a constructor (built with `cc`) in place of railfmu.so:
/// inspect reads its 34 exports from the file and the marker never appears
/// (the old inspector dlopened it: the constructor ran). The same library
/// without fmi2CancelStep fails the binary check, still without running.
#[test]
fn a_binary_with_a_constructor_is_never_run() {
    let s = Scratch::new("constructor");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-wheelset");
    let marker = dir.join("constructor-ran");
    let all = railfmu::fmi::functions::FMI2_CS_FUNCTIONS;
    let lib = dir.join("evil.so");
    compile_library("cc", &constructor_library(&all, &marker), &lib, &[]);
    // The library does run when loaded: the marker is a real witness.
    let probe = std::process::Command::new("python3")
        .args(["-c", &format!("import ctypes; ctypes.CDLL({:?})", lib.display().to_string())])
        .status()
        .expect("python3 runs");
    assert!(probe.success() && marker.exists(), "loading the library runs its constructor");
    std::fs::remove_file(&marker).unwrap();

    let fmu = dir.join("evil.fmu");
    write_zip(&fmu, &with_entry(&good, "binaries/linux64/railfmu.so", std::fs::read(&lib).unwrap()));
    inspect_gives(dir, &fmu, 0, "ok   binary: binaries/linux64/railfmu.so is an ELF 64-bit x86-64 shared library exporting all 34");
    assert!(!marker.exists(), "the constructor ran");
    assert!(!dir.join("constructor-ran.version").exists(), "fmi2GetVersion was called");

    let fewer: Vec<&str> = all.iter().copied().filter(|f| *f != "fmi2CancelStep").collect();
    compile_library("cc", &constructor_library(&fewer, &marker), &lib, &[]);
    write_zip(&fmu, &with_entry(&good, "binaries/linux64/railfmu.so", std::fs::read(&lib).unwrap()));
    let out = inspect_gives(dir, &fmu, 1, "binary: binaries/linux64/railfmu.so exports 33 of the 34 FMI 2.0 co-simulation functions");
    assert!(out.contains("missing: fmi2CancelStep"), "{out}");
    assert!(!marker.exists(), "the constructor ran");
}

/// A modelIdentifier that leaves the binaries folder, with an entry of that
/// name holding the constructor library: the old inspector wrote it to
/// `$TMPDIR/../NAME.so` (outside its folder, left there) and loaded it. Now
/// the entry name is refused first; without such an entry, the identifier
/// itself fails (FMI 2.0 requires a C identifier) and no binary is read.
#[test]
fn a_model_identifier_that_leaves_the_folder_is_refused() {
    let s = Scratch::new("identifier");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-wheelset");
    let marker = dir.join("constructor-ran");
    let lib = dir.join("evil.so");
    compile_library("cc", &constructor_library(&railfmu::fmi::functions::FMI2_CS_FUNCTIONS, &marker), &lib, &[]);
    let lib = std::fs::read(lib).unwrap();
    let xml = String::from_utf8(good.iter().find(|(n, _)| n == "modelDescription.xml").unwrap().1.clone()).unwrap();
    let outside = dir.join("outside");
    for (label, id) in [("traversal", "../outside".to_string()), ("absolute", outside.display().to_string())] {
        let xml = xml.replace("modelIdentifier=\"railfmu\"", &format!("modelIdentifier=\"{id}\""));
        let with_md = with_entry(&good, "modelDescription.xml", xml.into_bytes());
        let entry = format!("binaries/linux64/{id}.so");
        let fmu = dir.join(format!("{label}.fmu"));
        write_zip(&fmu, &with_entry(&with_md, &entry, lib.clone()));
        inspect_gives(dir, &fmu, 1, &format!("zip: {} is refused: entry {entry:?}", fmu.display()));
        write_zip(&fmu, &with_md);
        let out =
            inspect_gives(dir, &fmu, 1, &format!("modelDescription: modelDescription.xml: modelIdentifier {id:?} is not a C identifier"));
        assert!(out.contains(&format!("FAIL binary: no binary checked: modelIdentifier {id:?} is not a C identifier")), "{out}");
        assert!(!marker.exists(), "{label}: the constructor ran");
        assert!(!outside.with_extension("so").exists() && !dir.join("outside.so").exists(), "{label}: a file was written outside");
    }
}

/// Binaries for win64 read as PE files (DLLs written byte by byte by
/// [`pe_dll`], after the PE/COFF specification): all 34 exports pass, a
/// missing one is named; a PE executable, an ELF in win64, a DLL in
/// linux64, an object file, a Mach-O header and a text file are each named
/// for what they are.
#[test]
fn win64_binaries_are_read_as_pe_and_platforms_are_checked() {
    let s = Scratch::new("pe");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-wheelset");
    let all = railfmu::fmi::functions::FMI2_CS_FUNCTIONS;
    let dll_bytes = pe_dll(&all, true);
    let fewer: Vec<&str> = all.iter().copied().filter(|f| *f != "fmi2DoStep").collect();
    let fewer_bytes = pe_dll(&fewer, true);
    let so = good.iter().find(|(n, _)| n == "binaries/linux64/railfmu.so").unwrap().1.clone();
    let object = dir.join("stubs.o");
    let src = dir.join("stubs.c");
    std::fs::write(&src, fmi_stubs(&all, "")).unwrap();
    assert!(
        std::process::Command::new("cc").args(["-c", "-o", object.to_str().unwrap(), src.to_str().unwrap()]).status().unwrap().success()
    );
    let object = std::fs::read(object).unwrap();

    let win = "binaries/win64/railfmu.dll";
    let linux = "binaries/linux64/railfmu.so";
    let cases: Vec<(&str, Files, i32, String)> = vec![
        ("dll", with_entry(&good, win, dll_bytes.clone()), 0, format!("ok   binary: {win} is a PE32+ x86-64 DLL exporting all 34")),
        (
            "fewer",
            with_entry(&good, win, fewer_bytes),
            1,
            format!("binary: {win} exports 33 of the 34 FMI 2.0 co-simulation functions; missing: fmi2DoStep"),
        ),
        (
            "elf-in-win64",
            with_entry(&good, win, so.clone()),
            1,
            format!("binary: {win} is an ELF 64-bit x86-64 shared library, not a PE32+ x86-64 DLL as win64 needs"),
        ),
        (
            "dll-in-linux64",
            with_entry(&good, linux, dll_bytes),
            1,
            format!("binary: {linux} is a PE32+ x86-64 DLL, not an ELF 64-bit x86-64 shared library as linux64 needs"),
        ),
        (
            "object",
            with_entry(&good, linux, object),
            1,
            format!("binary: {linux} is an ELF 64-bit x86-64 relocatable object, not an ELF 64-bit x86-64 shared library"),
        ),
        (
            "exe",
            with_entry(&good, win, pe_dll(&all, false)),
            1,
            format!("binary: {win} is a PE32+ x86-64 executable, not a PE32+ x86-64 DLL as win64 needs"),
        ),
        (
            "mach-o",
            with_entry(&good, linux, [0xcf, 0xfa, 0xed, 0xfe].iter().copied().chain([0; 60]).collect()),
            1,
            format!("binary: {linux} is a Mach-O file, not an ELF 64-bit x86-64 shared library as linux64 needs"),
        ),
        (
            "text",
            with_entry(&good, linux, b"#!/bin/sh\necho hi\n".to_vec()),
            1,
            format!("binary: {linux} is not a binary that can be read here"),
        ),
    ];
    for (label, files, code, expected) in cases {
        let fmu = dir.join(format!("{label}.fmu"));
        write_zip(&fmu, &files);
        let out = inspect_gives(dir, &fmu, code, &expected);
        if label == "dll" {
            // linux64's binary is checked as well.
            assert!(out.contains(&format!("ok   binary: {linux} is an ELF 64-bit x86-64 shared library exporting all 34")), "{out}");
        }
    }
}

/// A good FMU stays under the bound too, and an FMU with profiles leaves
/// nothing in its temporary folder (the scratch folder of the build check
/// is removed).
#[test]
fn good_fmus_pass_within_the_bound_and_leave_nothing() {
    let s = Scratch::new("good");
    let dir = &s.0;
    let (fmu, _) = good_fmu(dir, "manchester-coach");
    inspect_gives(dir, &fmu, 0, "ok   builds: the vehicle builds from the FMU's resources");
    let prof = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let profiled = dir.join("profiled.fmu");
    let r = std::process::Command::new(cli())
        .args(["export", "wickens-three-axle", "--wheel"])
        .arg(prof.join("MBench_S1002_coars.prw"))
        .arg("--rail")
        .arg(prof.join("MBench_UIC60_coars.prr"))
        .args(["-o", profiled.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    inspect_gives(dir, &profiled, 0, "ok   builds: the vehicle builds from the FMU's resources");
}

/// SECURITY.md states every limit with its value.
#[test]
fn security_md_lists_every_limit_with_its_value() {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("SECURITY.md")).expect("SECURITY.md");
    for l in Limit::ALL {
        let row = text
            .lines()
            .find(|line| line.contains(&format!("`{}`", l.name())))
            .unwrap_or_else(|| panic!("SECURITY.md has no row for {}", l.name()));
        assert!(row.contains(&l.value().to_string()), "SECURITY.md: {} is {} here: {row}", l.name(), l.value());
    }
}

/// Sends `signal` to process `pid` (kill(2)).
fn send_signal(pid: u32, signal: i32) {
    unsafe extern "C" {
        fn kill(pid: i32, sig: i32) -> i32;
    }
    // SAFETY: kill(2) with a child's pid and a signal number.
    assert_eq!(unsafe { kill(pid as i32, signal) }, 0, "kill({pid}, {signal})");
}

/// The part files (`.NAME.part-PID`) in `dir`.
fn part_files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".part-"))
        .collect();
    v.sort();
    v
}

/// What `railfmu export wickens-wheelset -o TARGET` says and how it ends.
fn export_to(dir: &Path, target: &Path) -> std::process::Output {
    std::process::Command::new(cli()).args(["export", "wickens-wheelset", "-o"]).arg(target).current_dir(dir).output().unwrap()
}

/// `export -o` onto a FIFO, a folder, a socket, a symbolic link or a
/// character device: refused with the kind named, the target left as it
/// was (the old exporter renamed a regular file over the FIFO and, as
/// root, over /dev/full), no part file left. The device is a copy of
/// /dev/null's node (mknod, which needs root; CI runs as root) so that a
/// failure of this test cannot damage the machine's /dev.
#[test]
fn export_replaces_only_regular_files() {
    use std::os::unix::fs::FileTypeExt;
    let s = Scratch::new("targets");
    let dir = &s.0;
    let fifo = dir.join("pipe.fmu");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success(), "mkfifo");
    let folder = dir.join("folder.fmu");
    std::fs::create_dir(&folder).unwrap();
    let socket = dir.join("socket.fmu");
    let _listener = std::os::unix::net::UnixListener::bind(&socket).unwrap();
    let real = dir.join("real.fmu");
    std::fs::write(&real, b"keep").unwrap();
    let link = dir.join("link.fmu");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let device = dir.join("null.fmu");
    let mk = std::process::Command::new("mknod").arg(&device).args(["c", "1", "3"]).output().unwrap();
    assert!(mk.status.success(), "mknod (this test runs as root, as CI does): {}", String::from_utf8_lossy(&mk.stderr));
    /// A path, the kind of file it is, and the test that it still is one.
    type Kind<'a> = (&'a Path, &'a str, fn(&std::fs::FileType) -> bool);
    let kinds: [Kind; 5] = [
        (&fifo, "a FIFO (named pipe)", |t| t.is_fifo()),
        (&folder, "a folder", |t| t.is_dir()),
        (&socket, "a socket", |t| t.is_socket()),
        (&link, "a symbolic link", |t| t.is_symlink()),
        (&device, "a character device", |t| t.is_char_device()),
    ];
    for (target, kind, still) in kinds {
        let out = export_to(dir, target);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{}: {stderr}", target.display());
        let expected = format!("cannot write {}: it is {kind}: railfmu writes only regular files", target.display());
        assert!(stderr.contains(&expected), "{}: {stderr}", target.display());
        assert!(still(&std::fs::symlink_metadata(target).unwrap().file_type()), "{} changed its kind", target.display());
    }
    assert_eq!(std::fs::read(&real).unwrap(), b"keep", "the link's target is untouched");
    assert_eq!(part_files(dir), Vec::<String>::new());
    // --model-description is written the same way.
    let out = std::process::Command::new(cli())
        .args(["export", "wickens-wheelset", "-o"])
        .arg(dir.join("ok.fmu"))
        .arg("--model-description")
        .arg(&fifo)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && stderr.contains("it is a FIFO (named pipe)"), "{stderr}");
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    assert_eq!(part_files(dir), Vec::<String>::new());
}

/// An export killed while it writes: SIGTERM, SIGINT and SIGHUP make it
/// remove its part file, say so and exit with 130, leaving no FMU; SIGKILL
/// cannot be caught and leaves the part file, which the next export to the
/// same target removes (its process is gone). Each export is watched until
/// its part file appears and signalled then; an export that finished
/// before that is run again.
#[test]
fn an_interrupted_export_leaves_no_part_file() {
    const SIGHUP: i32 = 1;
    const SIGINT: i32 = 2;
    const SIGKILL: i32 = 9;
    const SIGTERM: i32 = 15;
    let s = Scratch::new("signals");
    let dir = &s.0;
    for (label, signal) in [("TERM", SIGTERM), ("INT", SIGINT), ("HUP", SIGHUP), ("KILL", SIGKILL)] {
        let out = dir.join(format!("{label}.fmu"));
        let mut caught = None;
        for _attempt in 0..40 {
            let child = std::process::Command::new(cli())
                .args(["export", "manchester-coach", "-o"])
                .arg(&out)
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            let part = dir.join(format!(".{label}.fmu.part-{}", child.id()));
            let mut child = child;
            let mut sent = false;
            while child.try_wait().unwrap().is_none() {
                if part.exists() {
                    send_signal(child.id(), signal);
                    sent = true;
                    break;
                }
                std::thread::sleep(std::time::Duration::from_micros(200));
            }
            let result = child.wait_with_output().unwrap();
            let stderr = String::from_utf8_lossy(&result.stderr).into_owned();
            // A signal that came after the rename finds nothing to remove: run again.
            let removed = stderr.contains(&format!("interrupted: removed {}", part.display()));
            if sent && (signal == SIGKILL || removed) {
                caught = Some((result, stderr, part));
                break;
            }
            let _ = std::fs::remove_file(&out);
        }
        let (result, stderr, part) = caught.unwrap_or_else(|| panic!("SIG{label}: no export was caught while writing in 40 runs"));
        if signal == SIGKILL {
            use std::os::unix::process::ExitStatusExt;
            assert_eq!(result.status.signal(), Some(SIGKILL));
            assert!(part.exists(), "SIGKILL leaves the part file");
            let again = std::process::Command::new(cli()).args(["export", "manchester-coach", "-o"]).arg(&out).output().unwrap();
            assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
            assert!(!part.exists(), "the next export removes the stale part file");
            assert!(out.is_file());
        } else {
            assert_eq!(result.status.code(), Some(130), "SIG{label}: {stderr}");
            assert!(!part.exists(), "SIG{label}: the part file is left");
            assert!(!out.exists(), "SIG{label}: an FMU appeared");
        }
        eprintln!("SIG{label}: {}", stderr.trim());
    }
    assert_eq!(part_files(dir), Vec::<String>::new());
}

/// Stale part files: the export removes those of its own target whose
/// process is gone, and leaves those of a running process, of another
/// target, and anything that is not a regular file.
#[test]
fn export_removes_only_its_own_stale_part_files() {
    let s = Scratch::new("stale");
    let dir = &s.0;
    // A process that has ended: its pid is free.
    let mut gone = std::process::Command::new("true").spawn().unwrap();
    let dead = gone.id();
    gone.wait().unwrap();
    let alive = std::process::id();
    let stale = format!(".v.fmu.part-{dead}");
    let keep = [format!(".v.fmu.part-{alive}"), format!(".w.fmu.part-{dead}"), format!(".v.fmu.part-{dead}x"), "v.fmu.part-1".to_string()];
    std::fs::write(dir.join(&stale), b"half an FMU").unwrap();
    for k in &keep {
        std::fs::write(dir.join(k), b"someone else's").unwrap();
    }
    let folder = dir.join(format!(".v.fmu.part-{}", dead + 1_000_000));
    std::fs::create_dir(&folder).unwrap();
    let out = export_to(dir, &dir.join("v.fmu"));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(!dir.join(&stale).exists(), "the stale part file is removed");
    for k in &keep {
        assert_eq!(std::fs::read(dir.join(k)).unwrap(), b"someone else's", "{k} is kept");
    }
    assert!(folder.is_dir(), "a folder is never removed");
}

/// A good FMU with profiles, exported by the CLI into `dir`, and its entries.
fn profiled_fmu(dir: &Path) -> (std::path::PathBuf, Files) {
    let prof = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    let fmu = dir.join("profiled.fmu");
    let r = std::process::Command::new(cli())
        .args(["export", "wickens-three-axle", "--wheel"])
        .arg(prof.join("MBench_S1002_coars.prw"))
        .arg("--rail")
        .arg(prof.join("MBench_UIC60_coars.prr"))
        .arg("-o")
        .arg(&fmu)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let files = read_zip(&fmu);
    (fmu, files)
}

/// The embedded vehicle file names its contact table `../../evil.csv` (the
/// file sits beside the FMU, where a careless reader would find it): the
/// tables check fails naming the field, nothing builds from outside, and
/// `inspect --vehicle` refuses to write anything. A write-back onto a FIFO
/// is refused like an export onto one, before any profile is written.
#[test]
fn inspect_vehicle_reads_and_writes_only_inside() {
    use std::os::unix::fs::FileTypeExt;
    let s = Scratch::new("writeback");
    let dir = &s.0;
    let (good_fmu, good) = profiled_fmu(dir);
    let toml = String::from_utf8(good.iter().find(|(n, _)| n == "resources/vehicle.toml").unwrap().1.clone()).unwrap();
    let line = "table = \"contact/table-1.csv\"";
    assert!(toml.contains(line), "the exported vehicle names its contact table so: {toml}");
    let evil = toml.replace(line, "table = \"../../evil.csv\"");
    let fmu = dir.join("sub/evil.fmu");
    std::fs::create_dir_all(fmu.parent().unwrap()).unwrap();
    write_zip(&fmu, &with_entry(&good, "resources/vehicle.toml", evil.into_bytes()));
    std::fs::copy(std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/profiles/MBench_S1002_coars.prw"), dir.join("evil.csv"))
        .unwrap();
    let out = inspect_gives(
        dir,
        &fmu,
        1,
        "tables: contact.table = \"../../evil.csv\" is not a relative path inside resources/: holds a '..' part",
    );
    assert!(!out.contains("builds:"), "nothing is built from a file outside the FMU: {out}");
    let back = dir.join("back");
    std::fs::create_dir(&back).unwrap();
    let r = std::process::Command::new(cli()).arg("inspect").arg(&fmu).arg("--vehicle").arg(back.join("v.toml")).output().unwrap();
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(
        !r.status.success() && stderr.contains("contact.table = \"../../evil.csv\" is not a relative path inside resources/"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_dir(&back).unwrap().count(), 0, "nothing written back");

    let fifo = back.join("v.toml");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let r = std::process::Command::new(cli()).arg("inspect").arg(&good_fmu).arg("--vehicle").arg(&fifo).output().unwrap();
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success() && stderr.contains("it is a FIFO (named pipe)"), "{stderr}");
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    let left: Vec<String> = std::fs::read_dir(&back).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect();
    assert_eq!(left, ["v.toml"], "no profile written back beside a refused vehicle file");
}

/// Texts of the FMU reach the terminal without their control characters
/// (a vehicle description holding ESC [2J, "clear the screen", and a bell):
/// the report shows them as `\u{1b}`, `\u{7}`. A FIFO, a folder or a
/// device given as the FMU is refused as not a regular file, without
/// waiting for a writer.
#[test]
fn inspect_prints_no_control_characters_and_reads_only_files() {
    let s = Scratch::new("terminal");
    let dir = &s.0;
    let (_, good) = good_fmu(dir, "wickens-three-axle");
    let toml = String::from_utf8(good.iter().find(|(n, _)| n == "resources/vehicle.toml").unwrap().1.clone()).unwrap();
    let first = toml.lines().find(|l| l.starts_with("description = ")).unwrap();
    let evil = toml.replacen(first, "description = \"\\u001b[2Jcleared\\u0007\"", 1);
    let fmu = dir.join("escape.fmu");
    write_zip(&fmu, &with_entry(&good, "resources/vehicle.toml", evil.into_bytes()));
    // The GUID no longer matches the edited vehicle file.
    let out = inspect_gives(dir, &fmu, 1, "guid: modelDescription.xml has GUID");
    assert!(!out.chars().any(|c| c.is_control() && c != '\n' && c != '\t'), "a control character reached the terminal");
    assert!(out.contains("\\u{1b}[2Jcleared\\u{7}"), "{out}");

    let fifo = dir.join("pipe.fmu");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    for target in [fifo.as_path(), dir.as_path(), Path::new("/dev/zero")] {
        inspect_gives(dir, target, 1, &format!("zip: {} is refused: not a regular file", target.display()));
    }
}

/// A profile whose file name an FMU may not hold (a colon: a drive letter
/// or stream name on Windows; a backslash) is refused by export naming the
/// field, instead of writing an FMU that inspect then refuses.
#[test]
fn export_refuses_file_names_an_fmu_may_not_hold() {
    let s = Scratch::new("badnames");
    let dir = &s.0;
    let prof = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
    for (name, why) in [("a:b.prw", "holds ':'"), ("a\\b.prw", "holds a backslash")] {
        std::fs::copy(prof.join("MBench_S1002_coars.prw"), dir.join(name)).unwrap();
        let r = std::process::Command::new(cli())
            .args(["export", "wickens-three-axle", "--wheel", name, "--rail"])
            .arg(prof.join("MBench_UIC60_coars.prr"))
            .args(["-o", "x.fmu"])
            .current_dir(dir)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success(), "{name}: {stderr}");
        assert!(
            stderr
                .contains(&format!("contact.wheel: the file name gives \"profiles/wheel-{}\" inside the FMU", name.replace('\\', "\\\\"))),
            "{stderr}"
        );
        assert!(stderr.contains(why), "{stderr}");
        assert!(!dir.join("x.fmu").exists());
    }
}

mod properties {
    use super::pe_dll;
    use proptest::prelude::*;
    use railfmu::export::inspect::binary::{BinaryError, Platform, check_binary};
    use railfmu::export::inspect::names::{check_entry_name, duplicates};
    use railfmu::fmi::functions::FMI2_CS_FUNCTIONS;
    use std::path::{Component, Path};

    /// Parts of entry names: plain ones and each hostile kind.
    fn part() -> impl Strategy<Value = String> {
        prop_oneof![
            4 => "[a-zA-Z0-9_. -]{1,8}",
            1 => Just("..".to_string()),
            1 => Just(".".to_string()),
            1 => Just(String::new()),
            1 => Just("C:".to_string()),
            1 => Just("a\\..".to_string()),
            1 => Just("x\u{0}y".to_string()),
            1 => Just("\u{1b}[2J".to_string()),
        ]
    }

    /// A name: 1–5 parts joined by `/`, perhaps with a leading `/` (absolute)
    /// and a trailing one (a folder).
    fn name() -> impl Strategy<Value = String> {
        (any::<bool>(), prop::collection::vec(part(), 1..6), any::<bool>())
            .prop_map(|(abs, parts, folder)| format!("{}{}{}", if abs { "/" } else { "" }, parts.join("/"), if folder { "/" } else { "" }))
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

        /// What an extracting host does with an accepted name stays inside its
        /// folder: `/base` joined with it has, after `/base`, only plain parts,
        /// one per `/`-separated part of the name (none dropped, none `..`, no
        /// root or Windows prefix), and no part holds a backslash, colon or
        /// control character. A name refused has one of the hostile parts
        /// the generator puts in, or is absolute.
        #[test]
        fn accepted_names_stay_inside_the_folder(n in name()) {
            let parts: Vec<&str> = n.strip_suffix('/').unwrap_or(&n).split('/').collect();
            let hostile = n.starts_with('/')
                || parts.iter().any(|p| p.is_empty() || *p == "." || *p == ".." || p.contains(['\\', ':']) || p.chars().any(char::is_control));
            match check_entry_name(&n) {
                Ok(()) => {
                    prop_assert!(!hostile, "{n:?} accepted");
                    let joined = Path::new("/base").join(&n);
                    let comps: Vec<Component> = joined.components().collect();
                    prop_assert_eq!(comps.len(), 2 + parts.len(), "{:?}", joined);
                    prop_assert!(comps[2..].iter().all(|c| matches!(c, Component::Normal(_))), "{:?}", joined);
                    prop_assert!(joined.starts_with("/base"));
                }
                Err(_) => prop_assert!(hostile, "{n:?} refused"),
            }
        }

        /// Names that differ only in ASCII case or a folder's `/` are found as
        /// duplicates; distinct lower-case names never are.
        #[test]
        fn case_variants_are_duplicates(parts in prop::collection::vec("[a-z]{1,6}", 1..4), flips in prop::collection::vec(any::<bool>(), 24)) {
            let lower = parts.join("/");
            let upper: String = lower.chars().zip(flips.iter().cycle()).map(|(c, f)| if *f { c.to_ascii_uppercase() } else { c }).collect();
            let folder = format!("{upper}/");
            prop_assert_eq!(duplicates([lower.as_str(), folder.as_str()]), vec![(lower.as_str(), folder.as_str())]);
            let other = format!("{lower}x");
            prop_assert!(duplicates([lower.as_str(), other.as_str()]).is_empty());
        }

        /// An entry whose headers declare any size: read back, it is its
        /// bytes exactly when it holds no more than it declares, and refused
        /// naming the declared size when it holds more.
        #[test]
        fn entries_read_back_as_declared_or_are_refused(data in prop::collection::vec(0u8..4, 0..3000), declared in 0u32..4000) {
            use railfmu::export::inspect::archive::{Archive, ArchiveError};
            use railfmu::export::inspect::limits::Limit;
            let path = std::env::temp_dir().join(format!("railfmu-hostile-declared-{}-{:?}.zip", std::process::id(), std::thread::current().id()));
            super::write_zip(&path, &[("a.bin".to_string(), data.clone())]);
            let mut bytes = std::fs::read(&path).unwrap();
            super::set_declared_size(&mut bytes, "a.bin", declared);
            std::fs::write(&path, bytes).unwrap();
            let read = Archive::open(&path).and_then(|mut z| z.read("a.bin", Limit::EntryBytes));
            std::fs::remove_file(&path).unwrap();
            if data.len() as u64 <= u64::from(declared) {
                prop_assert_eq!(read.unwrap(), data);
            } else {
                match read {
                    Err(ArchiveError::Lying { declared: d, .. }) => prop_assert_eq!(d, u64::from(declared)),
                    other => prop_assert!(false, "{} bytes declared as {}: {:?}", data.len(), declared, other.map(|d| d.len())),
                }
            }
        }

        /// A PE DLL exporting any subset of the FMI functions (and other
        /// names): accepted exactly when it has all 34, else the missing
        /// ones are named in the standard's order.
        #[test]
        fn pe_exports_are_found_exactly(keep in prop::collection::vec(any::<bool>(), 34), extra in prop::collection::vec("[a-z]{3,10}", 0..4)) {
            let mut names: Vec<&str> = FMI2_CS_FUNCTIONS.iter().zip(&keep).filter(|(_, k)| **k).map(|(f, _)| *f).collect();
            names.extend(extra.iter().map(String::as_str));
            let missing: Vec<&str> = FMI2_CS_FUNCTIONS.iter().zip(&keep).filter(|(_, k)| !**k).map(|(f, _)| *f).collect();
            match check_binary(&pe_dll(&names, true), Platform::Win64) {
                Ok(_) => prop_assert!(missing.is_empty()),
                Err(BinaryError::Missing { found, missing: m }) => {
                    prop_assert_eq!(found, 34 - missing.len());
                    prop_assert_eq!(m, missing);
                }
                Err(e) => prop_assert!(false, "{e}"),
            }
        }

        /// Damaged binaries (bytes changed, or cut short) never panic the
        /// reader, and one cut before the end of its export data is never
        /// taken for a good binary.
        #[test]
        fn damaged_binaries_do_not_panic(flips in prop::collection::vec((0usize..4096, any::<u8>()), 1..16), cut in 0usize..4096) {
            let good = pe_dll(&FMI2_CS_FUNCTIONS, true);
            let mut bad = good.clone();
            for (at, b) in flips {
                let i = at % bad.len();
                bad[i] = b;
            }
            let _ = check_binary(&bad, Platform::Win64);
            let _ = check_binary(&bad, Platform::Linux64);
            // The export data ends at its file offset (0x200, the section's
            // start) plus its size (the first data directory, at 0xcc).
            let export_end = 0x200 + u32::from_le_bytes(good[0xcc..0xd0].try_into().unwrap()) as usize;
            prop_assert!(check_binary(&good, Platform::Win64).is_ok());
            let cut = cut % export_end;
            prop_assert!(check_binary(&good[..cut], Platform::Win64).is_err(), "cut at {}", cut);
        }
    }
}
