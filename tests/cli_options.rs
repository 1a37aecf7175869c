//! No option is ever ignored (issue 12, point 5): every command either
//! honours each option it accepts or refuses it with a message naming it.
//!
//! For each command a baseline invocation is run, then for each option the
//! built binary lists in its `--help` a variant with that option. The
//! variant must either change the output (the exit status, standard output
//! and every file written in the working folder) against its reference run,
//! or fail with a message that names the option (and is not a usage error,
//! which would mean the case itself is malformed). The options are read
//! from `--help`, so that an option added without a case here fails the
//! test, and a case for an option that no longer exists fails it too.
//! Every reference run is repeated once and must give the same output,
//! else "the output changed" would prove nothing.
//!
//! An option whose value is only echoed fails too: a variant whose new
//! output lines all print the value as given, with nothing else changed,
//! counts as ignored. (A value printed in another form, e.g. 1e-3 as
//! 0.001, escapes that check; the cases avoid reference outputs that echo.)

mod hostile_common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The vehicle of the vehicle commands: unsymmetric fore and aft, so that
/// --reverse changes its stability (Wickens §9.2; the vehicle file's
/// RESULT: forward 109.7 m/s, reverse 111.3 m/s).
const VEHICLE: &str = "wickens-unsymmetric-two-axle";

fn exe() -> PathBuf {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_railfmu"));
    assert!(
        exe.with_file_name("librailfmu.so").is_file(),
        "librailfmu.so is missing next to {}: run `cargo build --release` first",
        exe.display()
    );
    exe
}

fn data(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles").join(name).to_string_lossy().into_owned()
}

fn wheel() -> String {
    data("MBench_S1002_v3.prw")
}

fn rail() -> String {
    data("MBench_UIC60_v3.prr")
}

/// A fresh empty folder for one run (its files are part of the output).
fn scratch(what: &str) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!("railfmu-cli-options-{}-{what}-{}", std::process::id(), N.fetch_add(1, Ordering::SeqCst)));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// What a run produced: exit status, standard output and the files it
/// wrote in its working folder (relative path and bytes).
#[derive(PartialEq)]
struct Outcome {
    success: bool,
    stdout: Vec<u8>,
    files: BTreeMap<String, Vec<u8>>,
}

struct Run {
    outcome: Outcome,
    stderr: String,
}

fn collect(root: &Path, dir: &Path, files: &mut BTreeMap<String, Vec<u8>>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            collect(root, &p, files);
        } else {
            files.insert(p.strip_prefix(root).unwrap().to_string_lossy().into_owned(), std::fs::read(&p).unwrap());
        }
    }
}

fn run(command: &str, args: &[String]) -> Run {
    let dir = scratch(command);
    let out = Command::new(exe()).args(args).current_dir(&dir).output().unwrap();
    let mut files = BTreeMap::new();
    collect(&dir, &dir, &mut files);
    let _ = std::fs::remove_dir_all(&dir);
    Run {
        outcome: Outcome { success: out.status.success(), stdout: out.stdout, files },
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn show(args: &[String], r: &Run) -> String {
    let stdout = String::from_utf8_lossy(&r.outcome.stdout);
    let head: String = stdout.chars().take(1500).collect();
    format!(
        "railfmu {}\n  success {}, files {:?}\n  stdout: {head}\n  stderr: {}",
        args.join(" "),
        r.outcome.success,
        r.outcome.files.keys().collect::<Vec<_>>(),
        r.stderr.chars().take(1500).collect::<String>()
    )
}

/// The long names of the options `railfmu COMMAND --help` lists (without
/// --help and --version).
fn options_of(command: &str) -> Vec<String> {
    let out = Command::new(exe()).args([command, "--help"]).output().unwrap();
    assert!(out.status.success(), "railfmu {command} --help failed");
    let text = String::from_utf8(out.stdout).unwrap();
    let mut names = Vec::new();
    let mut in_options = false;
    for line in text.lines() {
        if line.starts_with("Options:") {
            in_options = true;
            continue;
        }
        if !in_options {
            continue;
        }
        let indent = line.len() - line.trim_start().len();
        let t = line.trim_start();
        if indent > 8 || !t.starts_with('-') {
            continue;
        }
        if let Some(long) = t.split_whitespace().find(|w| w.starts_with("--")) {
            let long = long.trim_end_matches(',').to_string();
            if long != "--help" && long != "--version" {
                names.push(long);
            }
        }
    }
    assert!(!names.is_empty() || command == "vehicles", "no options found in the help of {command}:\n{text}");
    names
}

/// One option's case: the reference invocation and the variant with the
/// option (an option may have several cases: alone, and with another
/// option that could make it meaningless).
struct Case {
    option: &'static str,
    reference: Vec<String>,
    variant: Vec<String>,
}

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|a| a.to_string()).collect()
}

/// `base` with `option` set to `value`: the value replaced if `option` is
/// there, else both appended.
fn with(base: &[String], option: &str, value: &str) -> Vec<String> {
    let mut v = base.to_vec();
    match v.iter().position(|a| a == option) {
        Some(i) => v[i + 1] = value.to_string(),
        None => v.extend([option.to_string(), value.to_string()]),
    }
    v
}

fn plus(base: &[String], extra: &[&str]) -> Vec<String> {
    let mut v = base.to_vec();
    v.extend(extra.iter().map(|a| a.to_string()));
    v
}

fn without(base: &[String], option: &str) -> Vec<String> {
    base.iter().filter(|a| *a != option).cloned().collect()
}

/// The option `option` added to `base`.
fn add(option: &'static str, base: &[String], extra: &[&str]) -> Case {
    Case { option, reference: base.to_vec(), variant: plus(base, extra) }
}

/// The option `option` set to another value than in `base`.
fn set(option: &'static str, base: &[String], value: &str) -> Case {
    Case { option, reference: base.to_vec(), variant: with(base, option, value) }
}

/// The shared vehicle options (src/cli/common.rs). The options of the
/// nonlinear model other than --nonlinear are compared with the run with
/// --nonlinear (else their implied --nonlinear alone would change it); the
/// defaults they differ from: the linear creep law, no load height, the
/// coned geometry (ContactSpec::coned).
fn vehicle_cases(base: &[String]) -> Vec<Case> {
    let nl = if base.iter().any(|a| a == "--nonlinear") { base.to_vec() } else { plus(base, &["--nonlinear"]) };
    let (w, r) = (wheel(), rail());
    let profiles = plus(&nl, &["--wheel", &w, "--rail", &r]);
    let mut cases = vec![
        add("--set", base, &["--set", "kpsi1=1.0e6"]),
        add("--reverse", base, &["--reverse"]),
        Case { option: "--wheel", reference: nl.clone(), variant: profiles.clone() },
        Case { option: "--rail", reference: nl.clone(), variant: profiles },
        Case { option: "--creep-law", reference: nl.clone(), variant: plus(&nl, &["--creep-law", "polach"]) },
        Case { option: "--load-height", reference: nl.clone(), variant: plus(&nl, &["--load-height", "1.5"]) },
    ];
    if base.iter().any(|a| a == "--nonlinear") {
        cases.push(Case { option: "--nonlinear", reference: without(base, "--nonlinear"), variant: base.to_vec() });
    } else {
        cases.push(add("--nonlinear", base, &["--nonlinear"]));
    }
    cases
}

/// The option's value when the variant's output differs from the
/// reference's only by printing that value (an option read and echoed but
/// not used): same status, files and number of lines, and in every line
/// that differs, every word (split at spaces and `,;:=[]{}()"`) that
/// differs holds the value as given on the command line, as a whole
/// (`5` in `5` or `5.00`, not in `15`, `5m` or `5e-1`).
fn echoed_only(case: &Case, reference: &Outcome, variant: &Outcome) -> Option<String> {
    let i = case.variant.iter().rposition(|a| a == case.option)?;
    let value = case.variant.get(i + 1).filter(|v| !v.starts_with("--"))?;
    if reference.success != variant.success || reference.files != variant.files {
        return None;
    }
    let (r, v) = (String::from_utf8_lossy(&reference.stdout), String::from_utf8_lossy(&variant.stdout));
    let (r, v): (Vec<&str>, Vec<&str>) = (r.lines().collect(), v.lines().collect());
    if r.len() != v.len() {
        return None;
    }
    let words = |l: &str| -> Vec<String> {
        l.split(|c: char| c.is_whitespace() || ",;:=[]{}()\"".contains(c)).filter(|w| !w.is_empty()).map(String::from).collect()
    };
    let echo = r.iter().zip(&v).filter(|(a, b)| a != b).all(|(a, b)| {
        let (a, b) = (words(a), words(b));
        a.len() == b.len() && a.iter().zip(&b).filter(|(x, y)| x != y).all(|(_, y)| holds_word(y, value))
    });
    echo.then(|| value.clone())
}

/// True when `line` holds `word` not joined to other digits, a decimal
/// point or an exponent (trailing zeros after a point allowed).
fn holds_word(line: &str, word: &str) -> bool {
    let number_char = |c: char| c.is_ascii_alphanumeric() || c == '.' || c == '_';
    line.match_indices(word).any(|(at, _)| {
        let before = line[..at].chars().next_back();
        let rest = &line[at + word.len()..];
        let rest = match rest.strip_prefix('.') {
            Some(r) if r.starts_with('0') => r.trim_start_matches('0'),
            _ => rest,
        };
        !before.is_some_and(number_char) && !rest.chars().next().is_some_and(number_char)
    })
}

/// Runs every case of `command` and checks it; every option of the help
/// must have exactly one case.
fn check(command: &str, cases: Vec<Case>) {
    let options = options_of(command);
    // Each option at least one case (more for options that matter only
    // with another), and no case for an option the command does not have.
    let mut named: Vec<&str> = cases.iter().map(|c| c.option).collect();
    named.sort();
    named.dedup();
    let mut listed: Vec<&str> = options.iter().map(String::as_str).collect();
    listed.sort();
    assert_eq!(named, listed, "{command}: the options of the cases (left) must be those in `railfmu {command} --help` (right)");
    let mut references: Vec<(Vec<String>, Outcome)> = Vec::new();
    let mut failures = Vec::new();
    for case in &cases {
        let reference = match references.iter().position(|(a, _)| *a == case.reference) {
            Some(i) => i,
            None => {
                let first = run(command, &case.reference);
                let again = run(command, &case.reference);
                assert!(
                    first.outcome == again.outcome,
                    "{command}: the reference run gives different outputs when repeated:\n{}\n{}",
                    show(&case.reference, &first),
                    show(&case.reference, &again)
                );
                references.push((case.reference.clone(), first.outcome));
                references.len() - 1
            }
        };
        let v = run(command, &case.variant);
        if v.outcome.success {
            if v.outcome == references[reference].1 {
                failures.push(format!(
                    "{}: accepted and ignored (the output is that of `railfmu {}`):\n{}",
                    case.option,
                    case.reference.join(" "),
                    show(&case.variant, &v)
                ));
            } else if let Some(value) = echoed_only(case, &references[reference].1, &v.outcome) {
                failures.push(format!(
                    "{}: only echoed (every new line of the output holds `{value}`, nothing else changed against `railfmu {}`):\n{}",
                    case.option,
                    case.reference.join(" "),
                    show(&case.variant, &v)
                ));
            }
        } else if !v.stderr.contains(case.option) || v.stderr.contains("For more information, try '--help'") {
            failures.push(format!(
                "{}: refused without a message naming it (or a usage error: a malformed case):\n{}",
                case.option,
                show(&case.variant, &v)
            ));
        }
    }
    assert!(failures.is_empty(), "{command}: {} of {} options:\n\n{}", failures.len(), cases.len(), failures.join("\n\n"));
}

/// Every command of `railfmu --help` has a test here.
#[test]
fn every_command_is_covered() {
    let out = Command::new(exe()).arg("--help").output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    let mut commands: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .collect();
    commands.sort();
    let mut covered = COVERED.to_vec();
    covered.sort();
    assert_eq!(commands, covered, "each command of `railfmu --help` needs a test in tests/cli_options.rs");
}

const COVERED: [&str; 13] = [
    "vehicles",
    "export",
    "model-description",
    "eigen",
    "simulate",
    "critical-speed",
    "root-locus",
    "stability-map",
    "curving",
    "geometry",
    "creep",
    "hunting",
    "inspect",
];

#[test]
fn vehicles() {
    let b = s(&["vehicles"]);
    let show = plus(&b, &["--show", VEHICLE]);
    check("vehicles", vec![add("--show", &b, &["--show", VEHICLE]), add("--json", &b, &["--json"]), add("--json", &show, &["--json"])]);
}

#[test]
fn eigen() {
    let b = s(&["eigen", VEHICLE]);
    let mut cases = vehicle_cases(&b);
    let fixed = plus(&b, &["--wheels-fixed"]);
    cases.extend([
        add("--speed", &b, &["--speed", "50"]),
        add("--wheels-fixed", &b, &["--wheels-fixed"]),
        add("--json", &b, &["--json"]),
        // With the wheelsets held fixed the body modes depend on neither.
        add("--speed", &fixed, &["--speed", "50"]),
        add("--reverse", &fixed, &["--reverse"]),
        add("--speed", &plus(&fixed, &["--json"]), &["--speed", "50"]),
    ]);
    check("eigen", cases);
}

#[test]
fn critical_speed() {
    let b = s(&["critical-speed", VEHICLE]);
    let mut cases = vehicle_cases(&b);
    // The vehicle's bifurcations are at 109.7 and 119.0 m/s: 115 leaves out the second.
    cases.extend([add("--vmax", &b, &["--vmax", "115"]), add("--json", &b, &["--json"])]);
    check("critical-speed", cases);
}

#[test]
fn root_locus() {
    // JSON: the text output is a one-line summary that hides the roots.
    let b = s(&["root-locus", VEHICLE, "--from", "10", "--to", "120", "--steps", "12", "--json"]);
    let mut cases = vehicle_cases(&b);
    cases.extend([
        set("--from", &b, "20"),
        set("--to", &b, "100"),
        set("--steps", &b, "8"),
        add("--max-real", &b, &["--max-real", "5"]),
        add("--plot", &b, &["--plot", "locus.svg"]),
        Case { option: "--json", reference: without(&b, "--json"), variant: b.clone() },
    ]);
    check("root-locus", cases);
}

#[test]
fn stability_map() {
    // V_B over the grid (its values change with every vehicle setting);
    // classified at a speed near V_B (109.7 m/s) the map holds stable and
    // oscillatory cells.
    let grid = ["stability-map", VEHICLE, "--x", "ky1=0.3e6:0.9e6:3", "--y", "ky2=0.2e6:0.4e6:2"];
    let vb = plus(&s(&grid), &["--vb"]);
    let at_speed = plus(&s(&grid), &["--speed", "110"]);
    let mut cases = vehicle_cases(&vb);
    cases.extend([
        set("--x", &vb, "kpsi1=1e6:4e6:3"),
        set("--y", &vb, "kpsi2=1e6:3e6:2"),
        Case { option: "--speed", reference: vb.clone(), variant: at_speed.clone() },
        Case { option: "--vb", reference: at_speed.clone(), variant: vb.clone() },
        // Without --vb the map is classified at --speed: --vmax must be refused there.
        add("--vmax", &at_speed, &["--vmax", "100"]),
        add("--plot", &vb, &["--plot", "map.svg"]),
        add("--json", &vb, &["--json"]),
    ]);
    check("stability-map", cases);
}

#[test]
fn curving() {
    let b = s(&["curving", VEHICLE, "--radius", "1000"]);
    let nl = plus(&b, &["--nonlinear"]);
    let mut cases = vehicle_cases(&b);
    cases.extend([
        set("--radius", &b, "800"),
        add("--cant", &b, &["--cant", "0.05"]),
        add("--speed", &b, &["--speed", "20"]),
        add("--mu", &b, &["--mu", "0.2"]),
        Case { option: "--linear", reference: nl.clone(), variant: plus(&nl, &["--linear"]) },
        add("--plot", &b, &["--plot", "curving.svg"]),
        add("--json", &b, &["--json"]),
    ]);
    check("curving", cases);
}

/// A short run into a curve from a disturbed start.
fn simulate_base() -> Vec<String> {
    s(&["simulate", VEHICLE, "--stop-time", "0.5", "--step", "0.01", "--radius", "800", "--start", "wheelset[1].y_start=0.003"])
}

#[test]
fn simulate() {
    let b = simulate_base();
    let track = fixtures().join("track.toml").to_string_lossy().into_owned();
    let mut cases = vehicle_cases(&b);
    cases.extend([
        add("--speed", &b, &["--speed", "40"]),
        set("--stop-time", &b, "0.4"),
        set("--step", &b, "0.02"),
        add("--tolerance", &b, &["--tolerance", "1e-3"]),
        add("--track", &without(&without(&b, "--radius"), "800"), &["--track", &track]),
        set("--radius", &b, "600"),
        add("--transition", &b, &["--transition", "5"]),
        add("--tangent", &b, &["--tangent", "2"]),
        add("--cant", &b, &["--cant", "0.05"]),
        add("--start", &b, &["--start", "wheelset[2].y_start=0.002"]),
        add("--output", &b, &["--output", "run.csv"]),
        add("--outputs", &b, &["--outputs", "wheelset[*].y"]),
        add("--plot", &b, &["--plot", "run.svg"]),
        add("--ramp", &b, &["--ramp", "5"]),
        add("--speed-profile", &b, &["--speed-profile", &fixtures().join("speed.csv").to_string_lossy()]),
    ]);
    check("simulate", cases);
}

#[test]
fn model_description() {
    let b = s(&["model-description"]);
    let mut cases = vehicle_cases(&s(&["model-description", VEHICLE]));
    let all = plus(&b, &["--all"]);
    cases.extend([
        add("--all", &b, &["--all"]),
        add("--dir", &b, &["--dir", "descriptions"]),
        add("--dir", &all, &["--dir", "descriptions"]),
    ]);
    // --all writes the built-ins as they are: a vehicle setting given with it is refused.
    cases.extend(vehicle_cases(&all).into_iter().filter(|c| c.option != "--wheel" && c.option != "--rail"));
    check("model-description", cases);
}

/// Input files shared by the cases: a track file, a copy of the FMU
/// library with one byte more, a win64 DLL written byte by byte (a PE32+
/// x86-64 DLL exporting the 34 FMI functions, which export checks by
/// reading it and never runs), an exported FMU.
fn fixtures() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let dir = scratch("fixtures");
        std::fs::write(
            dir.join("track.toml"),
            "[[section]]\nkind = \"tangent\"\nlength = 5.0\n\n[[section]]\nkind = \"curve\"\nlength = 200.0\nradius = 500.0\n",
        )
        .unwrap();
        std::fs::write(dir.join("speed.csv"), "time,speed\n0,30\n1,36\n").unwrap();
        let mut lib = std::fs::read(exe().with_file_name("librailfmu.so")).unwrap();
        lib.push(0);
        std::fs::write(dir.join("librailfmu.so"), lib).unwrap();
        std::fs::write(dir.join("railfmu.dll"), hostile_common::pe_dll(&railfmu::export::inspect::FMI2_CS_FUNCTIONS, true)).unwrap();
        let fmu = dir.join("vehicle.fmu");
        let out = Command::new(exe()).args(["export", VEHICLE, "-o"]).arg(&fmu).output().unwrap();
        assert!(out.status.success(), "export for the fixtures failed: {}", String::from_utf8_lossy(&out.stderr));
        dir
    })
    .clone()
}

#[test]
fn export() {
    let f = fixtures();
    let b = s(&["export", VEHICLE]);
    let dll = f.join("railfmu.dll").to_string_lossy().into_owned();
    let with_dll = plus(&b, &["--library-win64", &dll]);
    let mut cases = vehicle_cases(&b);
    cases.extend([
        add("--output", &b, &["--output", "other.fmu"]),
        add("--library", &b, &["--library", &f.join("librailfmu.so").to_string_lossy()]),
        // Against the default, which packages a win64 build if target/ has one, else none.
        add("--library-win64", &b, &["--library-win64", &dll]),
        // With a DLL named, linux64 alone leaves it out (and is refused,
        // naming --platforms, since the named DLL would be ignored) …
        add("--platforms", &with_dll, &["--platforms", "linux64"]),
        // … and with both the DLL goes in: against the export without it.
        Case {
            option: "--platforms",
            reference: s(&["export", VEHICLE, "--platforms", "linux64"]),
            variant: plus(&with_dll, &["--platforms", "linux64,win64"]),
        },
        add("--model-description", &b, &["--model-description", "md.xml"]),
        add("--track", &b, &["--track", &f.join("track.toml").to_string_lossy()]),
    ]);
    check("export", cases);
}

#[test]
fn inspect() {
    let fmu = fixtures().join("vehicle.fmu").to_string_lossy().into_owned();
    let b = s(&["inspect", &fmu]);
    check("inspect", vec![add("--json", &b, &["--json"]), add("--vehicle", &b, &["--vehicle", "back.toml"])]);
}

#[test]
fn geometry() {
    let (w, r) = (wheel(), rail());
    let b = s(&["geometry", "--wheel", &w, "--rail", &r]);
    check(
        "geometry",
        vec![
            set("--wheel", &b, &data("worn_high_mileage.prw")),
            set("--rail", &b, &data("uic60_true.prr")),
            add("--gauge", &b, &["--gauge", "1.440"]),
            add("--gauge-depth", &b, &["--gauge-depth", "0.010"]),
            add("--back-to-back", &b, &["--back-to-back", "1.355"]),
            add("--flange-back", &b, &["--flange-back", "0.068"]),
            add("--radius", &b, &["--radius", "0.45"]),
            add("--r0", &b, &["--r0", "0.45"]),
            add("--inclination", &b, &["--inclination", "0.025"]),
            add("--ymax", &b, &["--ymax", "0.008"]),
            add("--step", &b, &["--step", "1e-4"]),
            add("--print-step", &b, &["--print-step", "1e-3"]),
            // JSON has every row: the printed step is refused there.
            add("--print-step", &plus(&b, &["--json"]), &["--print-step", "1e-3"]),
            add("--smooth", &b, &["--smooth", "1e-8"]),
            add("--flange-angle", &b, &["--flange-angle", "1.0"]),
            add("--json", &b, &["--json"]),
            add("--plot", &b, &["--plot", "geometry.svg"]),
            add("--table-out", &b, &["--table-out", "table.csv"]),
        ],
    );
}

#[test]
fn creep() {
    let b = s(&["creep", "--law", "fastsim", "--normal", "80000", "--a", "0.006", "--b", "0.004", "--xi", "0.001", "--eta", "0.002"]);
    check(
        "creep",
        vec![
            set("--law", &b, "polach"),
            set("--normal", &b, "60000"),
            set("--a", &b, "0.005"),
            set("--b", &b, "0.005"),
            set("--xi", &b, "0.002"),
            set("--eta", &b, "0.001"),
            add("--spin", &b, &["--spin", "0.5"]),
            add("--mu", &b, &["--mu", "0.2"]),
            add("--shear-modulus", &b, &["--shear-modulus", "70e9"]),
            add("--poisson", &b, &["--poisson", "0.3"]),
            add("--grid", &b, &["--grid", "20x20"]),
            // Only FASTSIM has a grid.
            add("--grid", &with(&b, "--law", "polach"), &["--grid", "20x20"]),
            add("--json", &b, &["--json"]),
        ],
    );
}

#[test]
fn hunting() {
    // One start whose branch lives at 115 m/s and dies near 107 m/s (a
    // fold for --resolution to narrow, a continuation for --step, a
    // critical branch for --ramp).
    let b = s(&[
        "hunting",
        VEHICLE,
        "--nonlinear",
        "--from",
        "80",
        "--to",
        "120",
        "--step",
        "5",
        "--pattern",
        "leading",
        "--amplitude",
        "0.005",
        "--max-time",
        "8",
    ]);
    let mut cases = vehicle_cases(&b);
    cases.extend([
        set("--from", &b, "108"),
        set("--to", &b, "118"),
        set("--step", &b, "4"),
        add("--amplitude", &b, &["--amplitude", "0.007"]),
        add("--pattern", &b, &["--pattern", "in-phase"]),
        add("--resolution", &b, &["--resolution", "1.0"]),
        set("--max-time", &b, "6"),
        add("--tolerance", &b, &["--tolerance", "1e-3"]),
        add("--ramp", &b, &["--ramp", "0.5"]),
        add("--json", &b, &["--json"]),
        add("--plot", &b, &["--plot", "hunting.svg"]),
    ]);
    check("hunting", cases);
}

/// The echo check on made-up outputs: a header that only prints the new
/// speed is an echo; a changed result beside it, or a one-line JSON whose
/// numbers change, is not.
#[test]
fn the_echo_check_tells_an_echo_from_a_change() {
    let case = add("--speed", &s(&["eigen"]), &["--speed", "50"]);
    let out = |text: &str| Outcome { success: true, stdout: text.as_bytes().to_vec(), files: BTreeMap::new() };
    let reference = out("coach at V = 30 m/s\n  -1.2500   6.2800\n");
    assert_eq!(echoed_only(&case, &reference, &out("coach at V = 50 m/s\n  -1.2500   6.2800\n")).as_deref(), Some("50"));
    assert_eq!(echoed_only(&case, &reference, &out("coach at V = 50.00 m/s\n  -1.2500   6.2800\n")).as_deref(), Some("50"));
    assert_eq!(echoed_only(&case, &reference, &out("coach at V = 50 m/s\n  -0.7500   7.1000\n")), None);
    let json = out("{\"speeds\":[30.0,40.0],\"re\":[-1.25,-0.5]}\n");
    assert_eq!(echoed_only(&case, &json, &out("{\"speeds\":[50.0,60.0],\"re\":[-0.75,0.25]}\n")), None);
    assert!(holds_word("V = 50 m/s", "50") && !holds_word("V = 150 m/s", "50") && !holds_word("5e-1", "5") && !holds_word("50.5", "50"));
}
