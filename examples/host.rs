//! A minimal FMI 2.0 co-simulation host in Rust for railfmu FMUs (or any
//! FMI 2.0 co-simulation FMU with a `linux64` binary).
//!
//! ```sh
//! cargo run --release --example host -- out/x.fmu [--stop-time 2] [--step 0.001]
//!     [--set NAME=VALUE]... [--output NAME]... [--every 0.1]
//! ```
//!
//! It unzips the FMU into a temporary folder, reads `modelDescription.xml`
//! (GUID, model identifier, value references, causalities), loads
//! `binaries/linux64/<modelIdentifier>.so` with `libloading`, instantiates a
//! co-simulation slave with a logger, sets the `--set` start values (plus
//! `wheelset[1].y_start=0.003` when the FMU has it and `--set` does not name
//! it), initialises, steps with a
//! fixed communication step and prints the `--output` variables (default:
//! every wheelset's `y` and `psi`; Reals in the shortest form that reads
//! back to the same number, or Booleans such as the nonlinear model's
//! `wheelset[1].right.flange`, read with `fmi2GetBoolean` and printed as 0
//! or 1) every `--every` seconds as a table, then a one-line summary.
//!
//! The communication points are t_k = k·h and each `fmi2DoStep` is called
//! with `(t_k, t_{k+1} − t_k)`, as fmpy's `simulate_fmu` does (its
//! `simulateCS` computes `start_time + (n_steps + 1)·output_interval` and
//! the difference to the current time), so that a run of this host and
//! one of fmpy with the same start values make the same calls and give the
//! same numbers to the last bit. A run that the FMU ends with `fmi2Discard` (a diverging
//! vehicle) stops there, after asking `fmi2GetBooleanStatus(fmi2Terminated)`.
//!
//! The FMI logger is a C variadic function (`..., fmi2String message, ...)`),
//! which stable Rust cannot define. railfmu always calls it with the format
//! `"%s"` and the text as the one variadic argument; on x86-64 System V and
//! AArch64 Linux that argument arrives in the register of a sixth fixed
//! pointer parameter, so the logger below declares six parameters and prints
//! the sixth when the format is `"%s"` (otherwise the format itself).

use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

type Component = *mut c_void;
type Status = c_int;
type Logger = unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, *const c_char);

const OK: Status = 0;
const WARNING: Status = 1;
const DISCARD: Status = 2;
const CO_SIMULATION: c_int = 1;
const TERMINATED: c_int = 3;

/// `fmi2CallbackFunctions`, field for field.
#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    component_environment: *mut c_void,
}

unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    // SAFETY: plain C allocation, released by `release`.
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn release(p: *mut c_void) {
    // SAFETY: p came from `allocate` (or is NULL).
    unsafe { free(p) }
}

/// Prints one FMU log message on stderr (see the module documentation).
unsafe extern "C" fn logger(
    _env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings valid for the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let fmt = text(format);
    let message = if fmt == "%s" { text(arg) } else { fmt };
    let status = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"].get(status as usize).copied().unwrap_or("?");
    eprintln!("[{} {} {}] {}", text(instance), status, text(category), message);
}

/// One scalar variable of modelDescription.xml.
#[derive(Debug, Clone)]
struct Variable {
    vr: c_uint,
    causality: String,
    /// Its type element: "Real", "Boolean", … (empty: none seen).
    ty: String,
}

/// What the host needs from modelDescription.xml.
struct Description {
    model_name: String,
    guid: String,
    identifier: String,
    variables: HashMap<String, Variable>,
    order: Vec<String>,
}

fn parse_description(xml: &str) -> Result<Description, String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut d = Description {
        model_name: String::new(),
        guid: String::new(),
        identifier: String::new(),
        variables: HashMap::new(),
        order: Vec::new(),
    };
    let mut current: Option<(String, Variable)> = None;
    loop {
        let event = reader.read_event().map_err(|e| format!("modelDescription.xml: {e}"))?;
        let (e, empty) = match event {
            Event::Eof => break,
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(e) => {
                if e.name().as_ref() == "ScalarVariable"
                    && let Some((name, v)) = current.take()
                {
                    d.order.push(name.clone());
                    d.variables.insert(name, v);
                }
                continue;
            }
            _ => continue,
        };
        let attr = |k: &str| -> Result<Option<String>, String> {
            match e.try_get_attribute(k) {
                Ok(Some(a)) => a
                    .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                    .map(|v| Some(v.into_owned()))
                    .map_err(|err| format!("attribute {k}: {err}")),
                Ok(None) => Ok(None),
                Err(err) => Err(format!("attribute {k}: {err}")),
            }
        };
        match e.name().as_ref() {
            "fmiModelDescription" => {
                d.model_name = attr("modelName")?.unwrap_or_default();
                d.guid = attr("guid")?.ok_or("<fmiModelDescription> has no guid")?;
            }
            "CoSimulation" => d.identifier = attr("modelIdentifier")?.ok_or("<CoSimulation> has no modelIdentifier")?,
            "ScalarVariable" => {
                let name = attr("name")?.ok_or("<ScalarVariable> without name")?;
                let vr = attr("valueReference")?
                    .ok_or_else(|| format!("variable {name}: no valueReference"))?
                    .parse()
                    .map_err(|err| format!("variable {name}: valueReference: {err}"))?;
                let causality = attr("causality")?.unwrap_or_else(|| "local".into());
                let v = Variable { vr, causality, ty: String::new() };
                if empty {
                    d.order.push(name.clone());
                    d.variables.insert(name, v);
                } else {
                    current = Some((name, v));
                }
            }
            ty @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                if let Some((_, v)) = current.as_mut() {
                    v.ty = ty.to_string();
                }
            }
            _ => {}
        }
    }
    if d.identifier.is_empty() {
        return Err("modelDescription.xml has no <CoSimulation>: not a co-simulation FMU".into());
    }
    Ok(d)
}

/// `file://` URI of a folder, with everything but unreserved characters and
/// `/` percent-encoded (a space becomes `%20`).
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// Command-line options.
struct Options {
    fmu: PathBuf,
    stop_time: f64,
    step: f64,
    every: f64,
    set: Vec<(String, f64)>,
    outputs: Vec<String>,
}

const USAGE: &str = "usage: host FMU [--stop-time S] [--step S] [--every S] [--set NAME=VALUE]... [--output NAME]...";

fn parse_args() -> Result<Options, String> {
    let mut args = std::env::args().skip(1);
    let mut o = Options { fmu: PathBuf::new(), stop_time: 2.0, step: 1e-3, every: 0.1, set: Vec::new(), outputs: Vec::new() };
    let number = |flag: &str, v: Option<String>| -> Result<f64, String> {
        let v = v.ok_or_else(|| format!("{flag} needs a value in seconds"))?;
        match v.parse::<f64>() {
            Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
            _ => Err(format!("{flag} {v}: expected a positive number of seconds")),
        }
    };
    while let Some(a) = args.next() {
        match a.as_str() {
            "--stop-time" => o.stop_time = number("--stop-time", args.next())?,
            "--step" => o.step = number("--step", args.next())?,
            "--every" => o.every = number("--every", args.next())?,
            "--set" => {
                let kv = args.next().ok_or("--set needs NAME=VALUE")?;
                let (k, v) = kv.split_once('=').ok_or_else(|| format!("--set {kv}: expected NAME=VALUE"))?;
                let x = v.parse::<f64>().map_err(|_| format!("--set {kv}: VALUE must be a number"))?;
                o.set.push((k.to_string(), x));
            }
            "--output" => o.outputs.push(args.next().ok_or("--output needs a variable name")?),
            "-h" | "--help" => return Err(USAGE.into()),
            s if s.starts_with('-') => return Err(format!("unknown option {s}\n{USAGE}")),
            s if o.fmu.as_os_str().is_empty() => o.fmu = PathBuf::from(s),
            s => return Err(format!("unexpected argument {s}: one FMU only\n{USAGE}")),
        }
    }
    if o.fmu.as_os_str().is_empty() {
        return Err(format!("no FMU given\n{USAGE}"));
    }
    Ok(o)
}

/// The FMI functions the host calls, resolved from the FMU's library.
struct Fmi<'lib> {
    instantiate: libloading::Symbol<
        'lib,
        unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component,
    >,
    setup: libloading::Symbol<'lib, unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status>,
    enter_init: libloading::Symbol<'lib, unsafe extern "C" fn(Component) -> Status>,
    exit_init: libloading::Symbol<'lib, unsafe extern "C" fn(Component) -> Status>,
    set_real: libloading::Symbol<'lib, unsafe extern "C" fn(Component, *const c_uint, usize, *const f64) -> Status>,
    get_real: libloading::Symbol<'lib, unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> Status>,
    get_boolean: libloading::Symbol<'lib, unsafe extern "C" fn(Component, *const c_uint, usize, *mut c_int) -> Status>,
    do_step: libloading::Symbol<'lib, unsafe extern "C" fn(Component, f64, f64, c_int) -> Status>,
    get_boolean_status: libloading::Symbol<'lib, unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status>,
    terminate: libloading::Symbol<'lib, unsafe extern "C" fn(Component) -> Status>,
    free_instance: libloading::Symbol<'lib, unsafe extern "C" fn(Component)>,
}

impl<'lib> Fmi<'lib> {
    fn load(lib: &'lib libloading::Library) -> Result<Self, String> {
        // SAFETY: the signatures are those of the FMI 2.0 headers.
        unsafe {
            Ok(Fmi {
                instantiate: lib.get(b"fmi2Instantiate").map_err(|e| format!("fmi2Instantiate: {e}"))?,
                setup: lib.get(b"fmi2SetupExperiment").map_err(|e| format!("fmi2SetupExperiment: {e}"))?,
                enter_init: lib.get(b"fmi2EnterInitializationMode").map_err(|e| format!("fmi2EnterInitializationMode: {e}"))?,
                exit_init: lib.get(b"fmi2ExitInitializationMode").map_err(|e| format!("fmi2ExitInitializationMode: {e}"))?,
                set_real: lib.get(b"fmi2SetReal").map_err(|e| format!("fmi2SetReal: {e}"))?,
                get_real: lib.get(b"fmi2GetReal").map_err(|e| format!("fmi2GetReal: {e}"))?,
                get_boolean: lib.get(b"fmi2GetBoolean").map_err(|e| format!("fmi2GetBoolean: {e}"))?,
                do_step: lib.get(b"fmi2DoStep").map_err(|e| format!("fmi2DoStep: {e}"))?,
                get_boolean_status: lib.get(b"fmi2GetBooleanStatus").map_err(|e| format!("fmi2GetBooleanStatus: {e}"))?,
                terminate: lib.get(b"fmi2Terminate").map_err(|e| format!("fmi2Terminate: {e}"))?,
                free_instance: lib.get(b"fmi2FreeInstance").map_err(|e| format!("fmi2FreeInstance: {e}"))?,
            })
        }
    }
}

fn check(what: &str, status: Status) -> Result<(), String> {
    if status == OK || status == WARNING { Ok(()) } else { Err(format!("{what} returned status {status}")) }
}

fn run(o: &Options, dir: &Path) -> Result<(), String> {
    let file = std::fs::File::open(&o.fmu).map_err(|e| format!("{}: {e}", o.fmu.display()))?;
    zip::ZipArchive::new(file)
        .and_then(|mut z| z.extract(dir))
        .map_err(|e| format!("{}: not a readable FMU (zip): {e}", o.fmu.display()))?;
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let md = parse_description(&xml)?;
    let so = dir.join("binaries").join("linux64").join(format!("{}.so", md.identifier));
    // SAFETY: loading the FMU's library runs its initialisers; an FMU is trusted code.
    let lib = unsafe { libloading::Library::new(&so) }.map_err(|e| format!("{}: {e}", so.display()))?;
    let fmi = Fmi::load(&lib)?;

    let typed = |name: &str, types: &[&str]| -> Result<&Variable, String> {
        match md.variables.get(name) {
            Some(v) if types.contains(&v.ty.as_str()) => Ok(v),
            Some(v) => Err(format!("variable {name} is a {}, not a {}", v.ty, types.join(" or "))),
            None => Err(format!("the FMU has no variable {name} (see its documentation/index.html)")),
        }
    };
    let real = |name: &str| typed(name, &["Real"]).map(|v| v.vr);
    let mut set = o.set.clone();
    if !set.iter().any(|(n, _)| n == "wheelset[1].y_start") && md.variables.contains_key("wheelset[1].y_start") {
        set.push(("wheelset[1].y_start".into(), 0.003));
    }
    let outputs: Vec<String> = if o.outputs.is_empty() {
        md.order
            .iter()
            .filter(|n| {
                md.variables[*n].causality == "output" && n.starts_with("wheelset[") && (n.ends_with("].y") || n.ends_with("].psi"))
            })
            .cloned()
            .collect()
    } else {
        o.outputs.clone()
    };
    // Real and Boolean outputs are read apart, each in one call per step.
    let out_vars = outputs.iter().map(|n| typed(n, &["Real", "Boolean"])).collect::<Result<Vec<_>, _>>()?;
    let (real_vr, bool_vr): (Vec<c_uint>, Vec<c_uint>) = {
        let of = |t: &str| out_vars.iter().filter(|v| v.ty == t).map(|v| v.vr).collect::<Vec<_>>();
        (of("Real"), of("Boolean"))
    };
    let set_vr = set.iter().map(|(n, _)| real(n)).collect::<Result<Vec<_>, _>>()?;
    let set_val: Vec<f64> = set.iter().map(|(_, v)| *v).collect();

    let name = CString::new("host").unwrap();
    let guid = CString::new(md.guid.clone()).map_err(|_| "GUID contains NUL")?;
    let uri = CString::new(file_uri(&dir.join("resources"))).map_err(|_| "path contains NUL")?;
    let callbacks = Callbacks {
        logger: Some(logger),
        allocate_memory: Some(allocate),
        free_memory: Some(release),
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    // SAFETY: FMI 2.0 calling sequence; every pointer outlives its call.
    unsafe {
        let c = (fmi.instantiate)(name.as_ptr(), CO_SIMULATION, guid.as_ptr(), uri.as_ptr(), &callbacks, 0, 0);
        if c.is_null() {
            return Err("fmi2Instantiate returned NULL (the FMU logged why)".into());
        }
        let result = (|| -> Result<(), String> {
            check("fmi2SetupExperiment", (fmi.setup)(c, 0, 0.0, 0.0, 1, o.stop_time))?;
            check("fmi2SetReal (start values)", (fmi.set_real)(c, set_vr.as_ptr(), set_vr.len(), set_val.as_ptr()))?;
            check("fmi2EnterInitializationMode", (fmi.enter_init)(c))?;
            check("fmi2ExitInitializationMode", (fmi.exit_init)(c))?;
            let (mut reals, mut booleans) = (vec![0.0; real_vr.len()], vec![0 as c_int; bool_vr.len()]);
            let mut values = vec![0.0; out_vars.len()];
            let mut peak = vec![0.0f64; out_vars.len()];
            let n = (o.stop_time / o.step).round() as usize;
            let print_every = ((o.every / o.step).round() as usize).max(1);
            // A column is 25 wide (a round-trip f64 in exponent form has at
            // most 24 characters), or wider than its name by one.
            let widths: Vec<usize> = outputs.iter().map(|s| (s.chars().count() + 1).max(25)).collect();
            println!("{:>8} {}", "time", outputs.iter().zip(&widths).map(|(s, &w)| format!("{s:>w$}")).collect::<String>());
            let mut t = 0.0;
            let mut steps = 0;
            let mut discarded = false;
            for k in 0..=n {
                check("fmi2GetReal", (fmi.get_real)(c, real_vr.as_ptr(), real_vr.len(), reals.as_mut_ptr()))?;
                check("fmi2GetBoolean", (fmi.get_boolean)(c, bool_vr.as_ptr(), bool_vr.len(), booleans.as_mut_ptr()))?;
                let (mut r, mut b) = (reals.iter(), booleans.iter());
                for (value, var) in values.iter_mut().zip(&out_vars) {
                    *value = if var.ty == "Boolean" { f64::from(u8::from(*b.next().unwrap() != 0)) } else { *r.next().unwrap() };
                }
                for (p, v) in peak.iter_mut().zip(&values) {
                    *p = p.max(v.abs());
                }
                if k % print_every == 0 || k == n {
                    let cell = |((v, var), &w): ((&f64, &&Variable), &usize)| {
                        if var.ty == "Boolean" { format!("{v:>w$}") } else { format!("{v:>w$e}") }
                    };
                    println!("{t:>8.3} {}", values.iter().zip(&out_vars).zip(&widths).map(cell).collect::<String>());
                }
                if k == n {
                    break;
                }
                let next = (k + 1) as f64 * o.step;
                let status = (fmi.do_step)(c, t, next - t, 1);
                if status == DISCARD {
                    let mut terminated = 0;
                    (fmi.get_boolean_status)(c, TERMINATED, &mut terminated);
                    println!("stopped at t = {t:.3} s: fmi2DoStep discarded (terminated = {})", terminated != 0);
                    discarded = true;
                    break;
                }
                check("fmi2DoStep", status)?;
                steps += 1;
                t = next;
            }
            let status = (fmi.terminate)(c);
            if !discarded {
                check("fmi2Terminate", status)?;
            }
            let peaks: Vec<String> = outputs.iter().zip(&peak).map(|(n, p)| format!("{n} {p:.4e}")).collect();
            println!("{}: {steps} steps of {} s to t = {t:.3} s; max |value|: {}", md.model_name, o.step, peaks.join(", "));
            Ok(())
        })();
        (fmi.free_instance)(c);
        result
    }
}

fn main() -> ExitCode {
    let o = match parse_args() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    let dir = std::env::temp_dir().join(format!("railfmu-host-{}", std::process::id()));
    let result = run(&o, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("host: {e}");
            ExitCode::FAILURE
        }
    }
}
