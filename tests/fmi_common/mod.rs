//! A small FMI 2.0 host for the tests: loads the release (or debug) cdylib
//! with libloading, builds unpacked FMU folders, captures log messages, and
//! wraps the C calls in a safe `Slave`.
//!
//! The C declarations here are written from the FMI 2.0 headers, not taken
//! from the crate, so that the test also checks the ABI (struct layout,
//! argument order) independently.
//!
//! The logger is variadic in C (`..., fmi2String message, ...)`). A Rust
//! function cannot be variadic, so the capture logger is declared with one
//! extra `*const c_char` parameter: the FMU always calls it with the format
//! `"%s"` and exactly one string argument, and on x86-64 System V (and
//! AArch64 Linux) a variadic pointer argument is passed in the same register
//! as the sixth fixed pointer argument would be. The capture records the
//! format too, so that the tests can check that it is always `"%s"`; the
//! extra argument is read only when the format is `"%s"`.
#![allow(dead_code, non_snake_case)]

use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Vr = c_uint;
pub type Status = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

pub const MODEL_EXCHANGE: c_int = 0;
pub const CO_SIMULATION: c_int = 1;

pub const DO_STEP_STATUS: c_int = 0;
pub const PENDING_STATUS: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

/// The capture logger's signature (see the module documentation).
pub type LoggerFn = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);

#[repr(C)]
pub struct Callbacks {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

/// The 34 functions FMI 2.0 co-simulation requires.
pub const FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

type Simple = unsafe extern "C" fn(Component) -> Status;

/// The library's functions as plain function pointers.
pub struct Api {
    pub path: PathBuf,
    _lib: libloading::Library,
    pub GetTypesPlatform: unsafe extern "C" fn() -> *const c_char,
    pub GetVersion: unsafe extern "C" fn() -> *const c_char,
    pub SetDebugLogging: unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> Status,
    pub Instantiate: unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Component,
    pub FreeInstance: unsafe extern "C" fn(Component),
    pub SetupExperiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    pub EnterInitializationMode: Simple,
    pub ExitInitializationMode: Simple,
    pub Terminate: Simple,
    pub Reset: Simple,
    pub GetReal: unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status,
    pub GetInteger: unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status,
    pub GetBoolean: unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status,
    pub GetString: unsafe extern "C" fn(Component, *const Vr, usize, *mut *const c_char) -> Status,
    pub SetReal: unsafe extern "C" fn(Component, *const Vr, usize, *const f64) -> Status,
    pub SetInteger: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status,
    pub SetBoolean: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status,
    pub SetString: unsafe extern "C" fn(Component, *const Vr, usize, *const *const c_char) -> Status,
    pub GetFMUstate: unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    pub SetFMUstate: unsafe extern "C" fn(Component, FmuState) -> Status,
    pub FreeFMUstate: unsafe extern "C" fn(Component, *mut FmuState) -> Status,
    pub SerializedFMUstateSize: unsafe extern "C" fn(Component, FmuState, *mut usize) -> Status,
    pub SerializeFMUstate: unsafe extern "C" fn(Component, FmuState, *mut c_char, usize) -> Status,
    pub DeSerializeFMUstate: unsafe extern "C" fn(Component, *const c_char, usize, *mut FmuState) -> Status,
    pub GetDirectionalDerivative: unsafe extern "C" fn(Component, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> Status,
    pub SetRealInputDerivatives: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *const f64) -> Status,
    pub GetRealOutputDerivatives: unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *mut f64) -> Status,
    pub DoStep: unsafe extern "C" fn(Component, f64, f64, c_int) -> Status,
    pub CancelStep: Simple,
    pub GetStatus: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub GetRealStatus: unsafe extern "C" fn(Component, c_int, *mut f64) -> Status,
    pub GetIntegerStatus: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub GetBooleanStatus: unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status,
    pub GetStringStatus: unsafe extern "C" fn(Component, c_int, *mut *const c_char) -> Status,
}

/// `target/<profile>/librailfmu.so`, next to the test executable's profile
/// folder (`target/<profile>/deps/fmi_host-…`).
pub fn library_path() -> PathBuf {
    let exe = std::env::current_exe().expect("the test knows where it runs");
    let profile_dir = exe.parent().and_then(Path::parent).expect("target/<profile>/deps/<test>");
    profile_dir.join(format!("{}railfmu{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX))
}

/// The loaded library (once per test process).
pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| {
        let path = library_path();
        assert!(
            path.exists(),
            "{} is missing: `cargo test` does not build the cdylib; run `cargo build --release` (or `cargo build` for a debug test run) first",
            path.display()
        );
        check_fresh(&path);
        // SAFETY: loading our own library runs no foreign initialisers beyond Rust's.
        let lib = unsafe { libloading::Library::new(&path) }.expect("the cdylib loads");
        macro_rules! f {
            ($name:literal) => {
                // SAFETY: the declared types follow the FMI 2.0 headers.
                *unsafe { lib.get(concat!($name, "\0").as_bytes()) }.unwrap_or_else(|e| panic!("{}: {e}", $name))
            };
        }
        Api {
            GetTypesPlatform: f!("fmi2GetTypesPlatform"),
            GetVersion: f!("fmi2GetVersion"),
            SetDebugLogging: f!("fmi2SetDebugLogging"),
            Instantiate: f!("fmi2Instantiate"),
            FreeInstance: f!("fmi2FreeInstance"),
            SetupExperiment: f!("fmi2SetupExperiment"),
            EnterInitializationMode: f!("fmi2EnterInitializationMode"),
            ExitInitializationMode: f!("fmi2ExitInitializationMode"),
            Terminate: f!("fmi2Terminate"),
            Reset: f!("fmi2Reset"),
            GetReal: f!("fmi2GetReal"),
            GetInteger: f!("fmi2GetInteger"),
            GetBoolean: f!("fmi2GetBoolean"),
            GetString: f!("fmi2GetString"),
            SetReal: f!("fmi2SetReal"),
            SetInteger: f!("fmi2SetInteger"),
            SetBoolean: f!("fmi2SetBoolean"),
            SetString: f!("fmi2SetString"),
            GetFMUstate: f!("fmi2GetFMUstate"),
            SetFMUstate: f!("fmi2SetFMUstate"),
            FreeFMUstate: f!("fmi2FreeFMUstate"),
            SerializedFMUstateSize: f!("fmi2SerializedFMUstateSize"),
            SerializeFMUstate: f!("fmi2SerializeFMUstate"),
            DeSerializeFMUstate: f!("fmi2DeSerializeFMUstate"),
            GetDirectionalDerivative: f!("fmi2GetDirectionalDerivative"),
            SetRealInputDerivatives: f!("fmi2SetRealInputDerivatives"),
            GetRealOutputDerivatives: f!("fmi2GetRealOutputDerivatives"),
            DoStep: f!("fmi2DoStep"),
            CancelStep: f!("fmi2CancelStep"),
            GetStatus: f!("fmi2GetStatus"),
            GetRealStatus: f!("fmi2GetRealStatus"),
            GetIntegerStatus: f!("fmi2GetIntegerStatus"),
            GetBooleanStatus: f!("fmi2GetBooleanStatus"),
            GetStringStatus: f!("fmi2GetStringStatus"),
            path,
            _lib: lib,
        }
    })
}

/// Refuses a library older than the FMI sources it should contain.
fn check_fresh(lib: &Path) {
    let built = std::fs::metadata(lib).and_then(|m| m.modified()).expect("library metadata");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/fmi");
    for entry in std::fs::read_dir(&src).expect("src/fmi exists").flatten() {
        let changed = entry.metadata().and_then(|m| m.modified()).expect("source metadata");
        assert!(
            changed <= built,
            "{} is older than {}: run `cargo build --release` again before the tests",
            lib.display(),
            entry.path().display()
        );
    }
}

// ---------------------------------------------------------------------------
// Log capture
// ---------------------------------------------------------------------------

#[derive(Debug, Clone)]
pub struct Message {
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub format: String,
    pub text: String,
}

/// Where the capture logger puts messages (the componentEnvironment).
#[derive(Debug, Default)]
pub struct Sink {
    messages: Mutex<Vec<Message>>,
}

impl Sink {
    pub fn all(&self) -> Vec<Message> {
        self.messages.lock().unwrap().clone()
    }

    /// Removes and returns what was logged so far.
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut *self.messages.lock().unwrap())
    }

    /// The last message, which must exist and contain every one of `parts`.
    pub fn expect_last(&self, status: Status, parts: &[&str]) -> Message {
        let all = self.all();
        let m = all.last().unwrap_or_else(|| panic!("nothing was logged; expected a message containing {parts:?}"));
        assert_eq!(m.status, status, "status of {m:?}");
        for p in parts {
            assert!(m.text.contains(p), "message {:?} lacks {p:?}", m.text);
        }
        assert_eq!(m.format, "%s", "the FMU must log with the format \"%s\"");
        m.clone()
    }

    /// Every message was logged with the format "%s".
    pub fn assert_formats(&self) {
        for m in self.all() {
            assert_eq!(m.format, "%s", "{m:?}");
        }
    }
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The capture logger (see the module documentation for the sixth argument).
pub unsafe extern "C" fn capture(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    // SAFETY: env is the Sink given to fmi2Instantiate, alive for the instance.
    let sink = unsafe { &*(env as *const Sink) };
    // SAFETY: strings from the FMU.
    let format = unsafe { text(format) };
    let message = if format == "%s" {
        // SAFETY: with "%s" the single variadic argument is the message.
        unsafe { text(arg) }
    } else {
        format.clone()
    };
    // SAFETY: as above.
    let (instance, category) = unsafe { (text(instance), text(category)) };
    if std::env::var_os("RAILFMU_TEST_LOG").is_some() {
        eprintln!("[{instance}] {category} {status}: {message}");
    }
    if let Ok(mut m) = sink.messages.lock() {
        m.push(Message { instance, status, category, format, text: message });
    }
}

// ---------------------------------------------------------------------------
// Unpacked FMUs
// ---------------------------------------------------------------------------

/// A temporary unpacked FMU: `<dir>/resources/vehicle.toml`. The folder name
/// contains spaces and a `%`, to test the URI decoding and that messages
/// are never used as formats.
pub struct Fmu {
    pub dir: PathBuf,
    pub guid: String,
    pub desc: railfmu::vehicle::Description,
}

static COUNTER: AtomicUsize = AtomicUsize::new(0);

impl Fmu {
    pub fn new(vehicle: &str) -> Fmu {
        let desc = railfmu::vehicle::load(vehicle).unwrap();
        Fmu::with_resource(vehicle, Some(&desc.to_toml()), desc)
    }

    /// A folder with the given vehicle.toml text (None: no file).
    pub fn with_resource(label: &str, toml: Option<&str>, desc: railfmu::vehicle::Description) -> Fmu {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("railfmu fmi host 100% {} {label} {n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("resources")).unwrap();
        if let Some(text) = toml {
            std::fs::write(dir.join("resources").join(railfmu::vehicle::RESOURCE_FILE), text).unwrap();
        }
        let guid = desc.guid();
        Fmu { dir, guid, desc }
    }

    pub fn resources(&self) -> PathBuf {
        self.dir.join("resources")
    }

    /// `file://` + the percent-encoded path of `resources` (fmpy's form).
    pub fn uri(&self) -> String {
        format!("file://{}", percent_encode(self.resources().to_str().unwrap()))
    }

    pub fn vr(&self, name: &str) -> Vr {
        let sim = railfmu::simulation::Simulation::new(self.desc.clone()).unwrap();
        sim.vr(name).unwrap_or_else(|| panic!("no variable {name}"))
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Percent-encodes all but the unreserved characters and `/`.
pub fn percent_encode(path: &str) -> String {
    let mut out = String::new();
    for b in path.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

// ---------------------------------------------------------------------------
// A slave
// ---------------------------------------------------------------------------

/// Arguments of fmi2Instantiate, to vary them in the tests (None: NULL).
pub struct Args {
    pub name: Option<String>,
    pub fmu_type: c_int,
    pub guid: Option<String>,
    pub uri: Option<String>,
    pub logger: bool,
    pub callbacks: bool,
    pub logging_on: bool,
}

impl Args {
    /// Valid arguments for `fmu` with its usual URI.
    pub fn new(fmu: &Fmu) -> Args {
        Args {
            name: Some("test".into()),
            fmu_type: CO_SIMULATION,
            guid: Some(fmu.guid.clone()),
            uri: Some(fmu.uri()),
            logger: true,
            callbacks: true,
            logging_on: false,
        }
    }
}

/// One instance with its log.
pub struct Slave {
    pub api: &'static Api,
    pub c: Component,
    pub log: Box<Sink>,
}

// SAFETY: FMI allows different instances on different threads; one Slave is
// used by one thread at a time (it is moved, not shared).
unsafe impl Send for Slave {}

fn cstring(s: &Option<String>) -> Option<CString> {
    s.as_ref().map(|s| CString::new(s.as_str()).unwrap())
}

fn ptr(s: &Option<CString>) -> *const c_char {
    s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr())
}

/// Calls fmi2Instantiate; Err with the log when it returns NULL.
pub fn instantiate(args: &Args) -> Result<Slave, Vec<Message>> {
    let api = api();
    let log = Box::new(Sink::default());
    let callbacks = Callbacks {
        logger: if args.logger { Some(capture) } else { None },
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: (&*log as *const Sink).cast_mut().cast(),
    };
    let (name, guid, uri) = (cstring(&args.name), cstring(&args.guid), cstring(&args.uri));
    let cb: *const Callbacks = if args.callbacks { &callbacks } else { std::ptr::null() };
    // SAFETY: valid strings or NULL; the callbacks live during the call.
    let c = unsafe { (api.Instantiate)(ptr(&name), args.fmu_type, ptr(&guid), ptr(&uri), cb, 0, c_int::from(args.logging_on)) };
    // The struct ends here: the FMU must have copied what it keeps.
    #[allow(clippy::drop_non_drop)]
    drop(callbacks);
    if c.is_null() { Err(log.take()) } else { Ok(Slave { api, c, log }) }
}

impl Slave {
    /// An instance of `fmu` (panics if instantiation fails).
    pub fn new(fmu: &Fmu, name: &str) -> Slave {
        let mut args = Args::new(fmu);
        args.name = Some(name.into());
        instantiate(&args).unwrap_or_else(|log| panic!("fmi2Instantiate failed: {log:?}"))
    }

    pub fn setup(&self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        // SAFETY: a live instance.
        unsafe {
            (self.api.SetupExperiment)(
                self.c,
                c_int::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api.EnterInitializationMode)(self.c) }
    }

    pub fn exit(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api.ExitInitializationMode)(self.c) }
    }

    pub fn terminate(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api.Terminate)(self.c) }
    }

    pub fn reset(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api.Reset)(self.c) }
    }

    /// setupExperiment(start 0), start values, enter and exit initialisation.
    pub fn init(&self, start_values: &[(Vr, f64)], stop: Option<f64>) {
        assert_eq!(self.setup(None, 0.0, stop), OK);
        for &(vr, v) in start_values {
            assert_eq!(self.set_real(&[vr], &[v]), OK);
        }
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK);
    }

    pub fn set_real(&self, vr: &[Vr], v: &[f64]) -> Status {
        assert_eq!(vr.len(), v.len());
        // SAFETY: arrays of nvr elements.
        unsafe { (self.api.SetReal)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    pub fn get_real(&self, vr: &[Vr]) -> (Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vr.len()];
        // SAFETY: arrays of nvr elements.
        let s = unsafe { (self.api.GetReal)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }

    /// The values, asserting fmi2OK.
    pub fn reals(&self, vr: &[Vr]) -> Vec<f64> {
        let (s, v) = self.get_real(vr);
        assert_eq!(s, OK, "fmi2GetReal: {:?}", self.log.all().last());
        v
    }

    /// fmi2GetBoolean; the values start at -1, so that an element the FMU
    /// did not write is seen.
    pub fn get_boolean(&self, vr: &[Vr]) -> (Status, Vec<c_int>) {
        let mut v = vec![-1 as c_int; vr.len()];
        // SAFETY: arrays of nvr elements.
        let s = unsafe { (self.api.GetBoolean)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }

    /// The Boolean values, asserting fmi2OK and that each is fmi2True (1) or
    /// fmi2False (0).
    pub fn booleans(&self, vr: &[Vr]) -> Vec<bool> {
        let (s, v) = self.get_boolean(vr);
        assert_eq!(s, OK, "fmi2GetBoolean: {:?}", self.log.all().last());
        v.iter()
            .map(|&b| {
                assert!(b == 0 || b == 1, "fmi2GetBoolean wrote {b}, neither fmi2True nor fmi2False");
                b == 1
            })
            .collect()
    }

    pub fn set_boolean(&self, vr: &[Vr], v: &[c_int]) -> Status {
        assert_eq!(vr.len(), v.len());
        // SAFETY: arrays of nvr elements.
        unsafe { (self.api.SetBoolean)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api.DoStep)(self.c, t, h, 1) }
    }

    /// `n` steps of `h` from `t0`, recording `outputs` after each (as bits,
    /// to compare exactly).
    pub fn run(&self, t0: f64, h: f64, n: usize, outputs: &[Vr]) -> Vec<Vec<u64>> {
        (0..n)
            .map(|k| {
                let t = t0 + k as f64 * h;
                assert_eq!(self.do_step(t, h), OK, "step {k} at t = {t}: {:?}", self.log.all().last());
                self.reals(outputs).iter().map(|v| v.to_bits()).collect()
            })
            .collect()
    }

    pub fn get_state(&self, slot: &mut FmuState) -> Status {
        // SAFETY: a live instance and a valid slot.
        unsafe { (self.api.GetFMUstate)(self.c, slot) }
    }

    pub fn set_state(&self, state: FmuState) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api.SetFMUstate)(self.c, state) }
    }

    pub fn free_state(&self, slot: &mut FmuState) -> Status {
        // SAFETY: a live instance and a valid slot.
        unsafe { (self.api.FreeFMUstate)(self.c, slot) }
    }

    /// Serialises `state` (asserting fmi2OK).
    pub fn serialize(&self, state: FmuState) -> Vec<u8> {
        let mut size = 0usize;
        // SAFETY: a live instance, a valid out pointer.
        assert_eq!(unsafe { (self.api.SerializedFMUstateSize)(self.c, state, &mut size) }, OK);
        let mut buf = vec![0u8; size];
        // SAFETY: a buffer of `size` bytes.
        assert_eq!(unsafe { (self.api.SerializeFMUstate)(self.c, state, buf.as_mut_ptr().cast(), size) }, OK);
        buf
    }

    pub fn deserialize(&self, blob: &[u8], slot: &mut FmuState) -> Status {
        // SAFETY: a buffer of blob.len() bytes, a valid slot.
        unsafe { (self.api.DeSerializeFMUstate)(self.c, blob.as_ptr().cast(), blob.len(), slot) }
    }

    pub fn boolean_status(&self, kind: c_int) -> (Status, c_int) {
        let mut v = -1;
        // SAFETY: a live instance, a valid out pointer.
        let s = unsafe { (self.api.GetBooleanStatus)(self.c, kind, &mut v) };
        (s, v)
    }

    pub fn real_status(&self, kind: c_int) -> (Status, f64) {
        let mut v = f64::NAN;
        // SAFETY: a live instance, a valid out pointer.
        let s = unsafe { (self.api.GetRealStatus)(self.c, kind, &mut v) };
        (s, v)
    }

    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let owned: Vec<CString> = categories.iter().map(|c| CString::new(*c).unwrap()).collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: an array of nCategories strings.
        unsafe { (self.api.SetDebugLogging)(self.c, c_int::from(on), ptrs.len(), ptrs.as_ptr()) }
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: the instance is not used afterwards.
        unsafe { (self.api.FreeInstance)(self.c) };
    }
}
