//! Loading a built FMU library at run time (dlopen), for the packer and the tests: two cdylibs
//! that both export fmi2* symbols cannot be linked into one binary.
//!
//! [`Library`] is the plain dlopen handle. [`Fmi2Api`] resolves every fmi2 function of the
//! standard's common and co-simulation lists and wraps them in typed methods, so that test code
//! (the `conformance` crate) drives an FMU through its real C ABI without writing `unsafe` itself:
//! all pointer juggling, the logger callback and the FMU-state handles live here.
//!
//! # Soundness
//! Calling into a foreign library is only as safe as the library. [`Fmi2Api::load`] therefore
//! accepts only libraries built with this project's runtime (they export the marker symbol
//! `unicycle_fmu_model_description`), whose shims check every pointer, count and handle they
//! receive (see [`crate::shims`]). Under that premise the methods below are safe for callers, the
//! `*_raw` variants included: they pass NULL pointers together with non-zero counts on purpose
//! (the conformance tests check that such calls are refused), but never a dangling pointer or an
//! array shorter than the count they announce (they assert that before calling). Instances and
//! FMU states are owned Rust values, so a freed instance or state cannot be passed again.
//!
//! # The logger callback
//! `fmi2CallbackLogger` is variadic, and stable Rust cannot define a variadic `extern "C"`
//! function. This project's FMUs always call the logger with the format `"%s"` and exactly one
//! string argument, so [`LogSink`]'s callback is defined with a fixed sixth parameter
//! `arg: *const c_char` and cast to the variadic type. On x86_64 System V (the only platform the
//! FMUs are built for: binaries/linux64) the first six integer/pointer arguments of a call travel
//! in rdi, rsi, rdx, rcx, r8, r9 whether or not the callee is variadic (the caller additionally
//! sets al, which a non-variadic callee ignores), so `arg` receives the first variadic argument.
//! The callback checks that the format really is `"%s"` and records a violation otherwise.

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock, Weak};

use crate::abi::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2FMUstate};

pub struct Library {
    handle: *mut c_void,
    path: PathBuf,
}

// SAFETY: a dlopen handle is a process-wide token; dlsym and dlclose are thread-safe.
unsafe impl Send for Library {}
// SAFETY: as above: every method only reads the handle.
unsafe impl Sync for Library {}

impl Library {
    /// Opens a shared library with its own symbol namespace (RTLD_LOCAL).
    pub fn open(path: &Path) -> Result<Self, String> {
        let c = CString::new(path.as_os_str().as_encoded_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: `c` is a valid path string; dlopen has no other preconditions.
        let handle = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(format!("cannot load {}: {}", path.display(), last_error()));
        }
        Ok(Self {
            handle,
            path: path.to_path_buf(),
        })
    }

    /// The path the library was opened from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Whether the library exports `name`.
    pub fn has_symbol(&self, name: &str) -> bool {
        self.symbol(name).is_some()
    }

    fn symbol(&self, name: &str) -> Option<*mut c_void> {
        let c = CString::new(name).ok()?;
        // SAFETY: the handle is open and `c` is a valid string.
        let p = unsafe { libc::dlsym(self.handle, c.as_ptr()) };
        (!p.is_null()).then_some(p)
    }

    /// Calls an exported `extern "C" fn() -> *const c_char` of this project's FMUs
    /// (`unicycle_fmu_model_description`, `unicycle_fmu_documentation`) and copies the text.
    pub fn call_text_function(&self, name: &str) -> Result<String, String> {
        let p = self
            .symbol(name)
            .ok_or_else(|| format!("the library exports no {name}"))?;
        // SAFETY: the project's FMUs export these symbols with exactly this signature; the
        // returned string lives as long as the library stays loaded, and we copy it at once.
        let text = unsafe {
            let f: extern "C" fn() -> *const c_char = std::mem::transmute(p);
            let s = f();
            if s.is_null() {
                return Err(format!("{name} returned NULL"));
            }
            CStr::from_ptr(s).to_string_lossy().into_owned()
        };
        Ok(text)
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen and is closed once.
        unsafe {
            libc::dlclose(self.handle);
        }
    }
}

fn last_error() -> String {
    // SAFETY: dlerror returns NULL or a valid C string.
    unsafe {
        let e = libc::dlerror();
        if e.is_null() {
            "unknown error".into()
        } else {
            CStr::from_ptr(e).to_string_lossy().into_owned()
        }
    }
}

// ------------------------------------------------------------------------------------------------
// Status

/// An fmi2Status as returned by the library (an out-of-range value is kept, not trusted).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the fmi2Status enumeration.
    Invalid(i32),
}

impl Status {
    fn from_raw(s: c_int) -> Self {
        match s {
            0 => Self::Ok,
            1 => Self::Warning,
            2 => Self::Discard,
            3 => Self::Error,
            4 => Self::Fatal,
            5 => Self::Pending,
            other => Self::Invalid(other),
        }
    }

    /// The fmi2Status number.
    pub fn code(self) -> i32 {
        match self {
            Self::Ok => 0,
            Self::Warning => 1,
            Self::Discard => 2,
            Self::Error => 3,
            Self::Fatal => 4,
            Self::Pending => 5,
            Self::Invalid(s) => s,
        }
    }
}

// ------------------------------------------------------------------------------------------------
// Logging

/// One call of the logger callback.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogRecord {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

/// Collects the messages of the instances created with it. Its componentEnvironment is a token
/// (not a pointer): the callback looks it up in a registry, so a wrong environment pointer passed
/// back by an FMU is detected (and recorded in [`stray_log_messages`]) instead of dereferenced.
pub struct LogSink {
    token: usize,
    records: Mutex<Vec<LogRecord>>,
    violations: Mutex<Vec<String>>,
}

fn registry() -> &'static Mutex<HashMap<usize, Weak<LogSink>>> {
    static SINKS: OnceLock<Mutex<HashMap<usize, Weak<LogSink>>>> = OnceLock::new();
    SINKS.get_or_init(|| Mutex::new(HashMap::new()))
}

fn strays() -> &'static Mutex<Vec<String>> {
    static STRAYS: Mutex<Vec<String>> = Mutex::new(Vec::new());
    &STRAYS
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Messages that reached the logger callback with a componentEnvironment that belongs to no live
/// [`LogSink`] (a NULL or foreign environment pointer), in the whole process so far.
pub fn stray_log_messages() -> Vec<String> {
    lock(strays()).clone()
}

impl LogSink {
    pub fn new() -> Arc<Self> {
        static NEXT: AtomicUsize = AtomicUsize::new(0x5100);
        let token = NEXT.fetch_add(0x10, Ordering::Relaxed);
        let sink = Arc::new(Self {
            token,
            records: Mutex::new(Vec::new()),
            violations: Mutex::new(Vec::new()),
        });
        lock(registry()).insert(token, Arc::downgrade(&sink));
        sink
    }

    /// The componentEnvironment value given to the FMU.
    pub fn environment(&self) -> usize {
        self.token
    }

    /// Every message received so far.
    pub fn records(&self) -> Vec<LogRecord> {
        lock(&self.records).clone()
    }

    /// Removes and returns the messages received so far.
    pub fn take(&self) -> Vec<LogRecord> {
        std::mem::take(&mut *lock(&self.records))
    }

    pub fn clear(&self) {
        lock(&self.records).clear();
    }

    /// Calls that broke the logging rules: NULL category, instance name or message, a format
    /// other than "%s".
    pub fn violations(&self) -> Vec<String> {
        lock(&self.violations).clone()
    }

    /// The callback to put into fmi2CallbackFunctions (see the module documentation).
    pub fn callback() -> fmi2CallbackLogger {
        type Fixed = extern "C" fn(
            *mut c_void,
            *const c_char,
            c_int,
            *const c_char,
            *const c_char,
            *const c_char,
        );
        let f: Fixed = record_message;
        // SAFETY: same ABI for the first six pointer/integer arguments on x86_64 SysV (see the
        // module documentation); only the fn pointer's type changes.
        Some(unsafe {
            std::mem::transmute::<
                Fixed,
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(f)
        })
    }
}

impl Drop for LogSink {
    fn drop(&mut self) {
        lock(registry()).remove(&self.token);
    }
}

/// # Safety (internal)
/// Called by the FMU with NUL-terminated strings or NULL; never unwinds.
extern "C" fn record_message(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    arg: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: the FMU passes NUL-terminated strings (or NULL, checked).
        let text = |p: *const c_char| {
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        };
        let (instance, category, format) = (text(instance), text(category), text(message));
        let mut problems = Vec::new();
        if category.is_none() {
            problems.push("category is NULL");
        }
        if instance.is_none() {
            problems.push("instanceName is NULL");
        }
        let message = match format.as_deref() {
            Some("%s") => match text(arg) {
                Some(m) => m,
                None => {
                    problems.push("the %s argument is NULL");
                    String::new()
                }
            },
            Some(_) => {
                problems.push("the format is not \"%s\" (the argument was not read)");
                format.clone().unwrap_or_default()
            }
            None => {
                problems.push("message (format) is NULL");
                String::new()
            }
        };
        let record = LogRecord {
            instance: instance.unwrap_or_default(),
            status,
            category: category.unwrap_or_default(),
            message,
        };
        let sink = lock(registry())
            .get(&(env as usize))
            .and_then(Weak::upgrade);
        match sink {
            Some(sink) => {
                for p in problems {
                    lock(&sink.violations).push(format!("{p}: {record:?}"));
                }
                lock(&sink.records).push(record);
            }
            None => lock(strays()).push(format!(
                "componentEnvironment {env:p} is not ours: {record:?}"
            )),
        }
    });
}

// ------------------------------------------------------------------------------------------------
// The fmi2 API

/// The names of the FMI 2.0 common and co-simulation functions, in the order of the standard's
/// header fmi2Functions.h.
pub const FMI2_CS_FUNCTIONS: &[&str] = &[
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

type C = fmi2Component;
type Vr = *const u32;

#[allow(clippy::type_complexity)]
struct Fns {
    get_types_platform: unsafe extern "C" fn() -> *const c_char,
    get_version: unsafe extern "C" fn() -> *const c_char,
    set_debug_logging: unsafe extern "C" fn(C, c_int, usize, *const *const c_char) -> c_int,
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const fmi2CallbackFunctions,
        c_int,
        c_int,
    ) -> C,
    free_instance: unsafe extern "C" fn(C),
    setup_experiment: unsafe extern "C" fn(C, c_int, f64, f64, c_int, f64) -> c_int,
    enter_initialization_mode: unsafe extern "C" fn(C) -> c_int,
    exit_initialization_mode: unsafe extern "C" fn(C) -> c_int,
    terminate: unsafe extern "C" fn(C) -> c_int,
    reset: unsafe extern "C" fn(C) -> c_int,
    get_real: unsafe extern "C" fn(C, Vr, usize, *mut f64) -> c_int,
    get_integer: unsafe extern "C" fn(C, Vr, usize, *mut c_int) -> c_int,
    get_boolean: unsafe extern "C" fn(C, Vr, usize, *mut c_int) -> c_int,
    get_string: unsafe extern "C" fn(C, Vr, usize, *mut *const c_char) -> c_int,
    set_real: unsafe extern "C" fn(C, Vr, usize, *const f64) -> c_int,
    set_integer: unsafe extern "C" fn(C, Vr, usize, *const c_int) -> c_int,
    set_boolean: unsafe extern "C" fn(C, Vr, usize, *const c_int) -> c_int,
    set_string: unsafe extern "C" fn(C, Vr, usize, *const *const c_char) -> c_int,
    get_fmu_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> c_int,
    set_fmu_state: unsafe extern "C" fn(C, fmi2FMUstate) -> c_int,
    free_fmu_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> c_int,
    serialized_fmu_state_size: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> c_int,
    serialize_fmu_state: unsafe extern "C" fn(C, fmi2FMUstate, *mut c_char, usize) -> c_int,
    deserialize_fmu_state:
        unsafe extern "C" fn(C, *const c_char, usize, *mut fmi2FMUstate) -> c_int,
    get_directional_derivative:
        unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const f64, *mut f64) -> c_int,
    set_real_input_derivatives:
        unsafe extern "C" fn(C, Vr, usize, *const c_int, *const f64) -> c_int,
    get_real_output_derivatives:
        unsafe extern "C" fn(C, Vr, usize, *const c_int, *mut f64) -> c_int,
    do_step: unsafe extern "C" fn(C, f64, f64, c_int) -> c_int,
    cancel_step: unsafe extern "C" fn(C) -> c_int,
    get_status: unsafe extern "C" fn(C, c_int, *mut c_int) -> c_int,
    get_real_status: unsafe extern "C" fn(C, c_int, *mut f64) -> c_int,
    get_integer_status: unsafe extern "C" fn(C, c_int, *mut c_int) -> c_int,
    get_boolean_status: unsafe extern "C" fn(C, c_int, *mut c_int) -> c_int,
    get_string_status: unsafe extern "C" fn(C, c_int, *mut *const c_char) -> c_int,
}

/// A loaded FMU library with every fmi2 function resolved.
pub struct Fmi2Api {
    lib: Library,
    f: Fns,
    id: usize,
    xml: String,
}

/// What fmi2Instantiate receives as `functions`.
pub enum Callbacks {
    /// A logger that records into the sink (componentEnvironment = the sink's token), plus
    /// calloc/free.
    Recording(Arc<LogSink>),
    /// A struct with every callback NULL and componentEnvironment NULL.
    NoLogger,
    /// `functions` itself is NULL.
    Null,
}

/// The arguments of fmi2Instantiate.
pub struct InstantiateArgs<'a> {
    pub instance_name: Option<&'a str>,
    /// 0 = fmi2ModelExchange, 1 = fmi2CoSimulation.
    pub fmu_type: i32,
    /// None = NULL.
    pub guid: Option<&'a str>,
    pub resource_location: Option<&'a str>,
    pub callbacks: Callbacks,
    pub visible: bool,
    pub logging_on: bool,
}

fn c_str(s: &str) -> CString {
    CString::new(s).expect("no NUL inside strings passed to the FMU")
}

fn opt_ptr<T>(s: Option<&[T]>) -> *const T {
    s.map_or(std::ptr::null(), <[T]>::as_ptr)
}

fn opt_mut_ptr<T>(s: Option<&mut [T]>) -> *mut T {
    s.map_or(std::ptr::null_mut(), <[T]>::as_mut_ptr)
}

fn check_len<T>(s: &Option<&[T]>, n: usize, what: &str) {
    if let Some(s) = s {
        assert!(s.len() >= n, "{what}: {} elements for nvr = {n}", s.len());
    }
}

fn check_len_mut<T>(s: &Option<&mut [T]>, n: usize, what: &str) {
    if let Some(s) = s {
        assert!(s.len() >= n, "{what}: {} elements for nvr = {n}", s.len());
    }
}

/// Reinterprets a symbol address as a function pointer of type `F`.
///
/// # Safety
/// `F` must be an `extern "C"` fn pointer type matching the symbol's real signature.
unsafe fn fn_pointer<F: Copy>(p: *mut c_void) -> F {
    assert_eq!(std::mem::size_of::<F>(), std::mem::size_of::<*mut c_void>());
    std::mem::transmute_copy(&p)
}

impl Fmi2Api {
    /// Opens the library at `path` and resolves every function of [`FMI2_CS_FUNCTIONS`]. Refuses
    /// a library that is not built with this project's runtime (see the module documentation).
    pub fn load(path: &Path) -> Result<Arc<Self>, String> {
        let lib = Library::open(path)?;
        let xml = lib
            .call_text_function("unicycle_fmu_model_description")
            .map_err(|e| format!("{}: not an FMU of this project ({e})", path.display()))?;
        let missing: Vec<&str> = FMI2_CS_FUNCTIONS
            .iter()
            .copied()
            .filter(|n| !lib.has_symbol(n))
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "{} does not export {}",
                path.display(),
                missing.join(", ")
            ));
        }
        macro_rules! resolve {
            ($($field:ident = $name:literal),* $(,)?) => {
                Fns {
                    $($field: {
                        let p = lib.symbol($name).ok_or(concat!("missing ", $name))?;
                        // SAFETY: the symbol is the fmi2 function of that name, whose C signature
                        // (fmi2FunctionTypes.h) the field's type spells.
                        unsafe { fn_pointer(p) }
                    },)*
                }
            };
        }
        let f = resolve!(
            get_types_platform = "fmi2GetTypesPlatform",
            get_version = "fmi2GetVersion",
            set_debug_logging = "fmi2SetDebugLogging",
            instantiate = "fmi2Instantiate",
            free_instance = "fmi2FreeInstance",
            setup_experiment = "fmi2SetupExperiment",
            enter_initialization_mode = "fmi2EnterInitializationMode",
            exit_initialization_mode = "fmi2ExitInitializationMode",
            terminate = "fmi2Terminate",
            reset = "fmi2Reset",
            get_real = "fmi2GetReal",
            get_integer = "fmi2GetInteger",
            get_boolean = "fmi2GetBoolean",
            get_string = "fmi2GetString",
            set_real = "fmi2SetReal",
            set_integer = "fmi2SetInteger",
            set_boolean = "fmi2SetBoolean",
            set_string = "fmi2SetString",
            get_fmu_state = "fmi2GetFMUstate",
            set_fmu_state = "fmi2SetFMUstate",
            free_fmu_state = "fmi2FreeFMUstate",
            serialized_fmu_state_size = "fmi2SerializedFMUstateSize",
            serialize_fmu_state = "fmi2SerializeFMUstate",
            deserialize_fmu_state = "fmi2DeSerializeFMUstate",
            get_directional_derivative = "fmi2GetDirectionalDerivative",
            set_real_input_derivatives = "fmi2SetRealInputDerivatives",
            get_real_output_derivatives = "fmi2GetRealOutputDerivatives",
            do_step = "fmi2DoStep",
            cancel_step = "fmi2CancelStep",
            get_status = "fmi2GetStatus",
            get_real_status = "fmi2GetRealStatus",
            get_integer_status = "fmi2GetIntegerStatus",
            get_boolean_status = "fmi2GetBooleanStatus",
            get_string_status = "fmi2GetStringStatus",
        );
        static NEXT_ID: AtomicUsize = AtomicUsize::new(1);
        Ok(Arc::new(Self {
            lib,
            f,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            xml,
        }))
    }

    pub fn library(&self) -> &Library {
        &self.lib
    }

    /// The modelDescription.xml the library itself reports.
    pub fn model_description(&self) -> &str {
        &self.xml
    }

    /// The guid attribute of [`Self::model_description`].
    pub fn guid(&self) -> String {
        let key = "guid=\"";
        let start = self.xml.find(key).map(|i| i + key.len()).unwrap_or(0);
        let end = self.xml[start..].find('"').map_or(start, |i| start + i);
        self.xml[start..end].to_string()
    }

    /// The modelIdentifier attribute of [`Self::model_description`].
    pub fn model_identifier(&self) -> String {
        let key = "modelIdentifier=\"";
        let start = self.xml.find(key).map(|i| i + key.len()).unwrap_or(0);
        let end = self.xml[start..].find('"').map_or(start, |i| start + i);
        self.xml[start..end].to_string()
    }

    fn text(p: *const c_char) -> Option<String> {
        // SAFETY: the FMU returns NULL or a NUL-terminated string that stays valid while loaded.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }

    pub fn get_types_platform(&self) -> Option<String> {
        // SAFETY: no arguments; see the module documentation.
        Self::text(unsafe { (self.f.get_types_platform)() })
    }

    pub fn get_version(&self) -> Option<String> {
        // SAFETY: no arguments.
        Self::text(unsafe { (self.f.get_version)() })
    }

    /// fmi2Instantiate with the given arguments; None when it returns NULL.
    pub fn instantiate(self: &Arc<Self>, args: InstantiateArgs<'_>) -> Option<Instance> {
        let name = args.instance_name.map(c_str);
        let guid = args.guid.map(c_str);
        let resources = args.resource_location.map(c_str);
        let (callbacks, sink) = match args.callbacks {
            Callbacks::Recording(sink) => (
                Some(Box::new(fmi2CallbackFunctions {
                    logger: LogSink::callback(),
                    allocateMemory: Some(libc::calloc),
                    freeMemory: Some(libc::free),
                    stepFinished: None,
                    componentEnvironment: sink.environment() as *mut c_void,
                })),
                Some(sink),
            ),
            Callbacks::NoLogger => (
                Some(Box::new(fmi2CallbackFunctions {
                    logger: None,
                    allocateMemory: None,
                    freeMemory: None,
                    stepFinished: None,
                    componentEnvironment: std::ptr::null_mut(),
                })),
                None,
            ),
            Callbacks::Null => (None, None),
        };
        let ptr = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        let functions = callbacks
            .as_deref()
            .map_or(std::ptr::null(), |f| f as *const _);
        // SAFETY: every pointer is NULL or valid for the call; the callbacks struct is kept alive
        // (boxed, owned by the Instance) until fmi2FreeInstance.
        let c = unsafe {
            (self.f.instantiate)(
                ptr(&name),
                args.fmu_type,
                ptr(&guid),
                ptr(&resources),
                functions,
                c_int::from(args.visible),
                c_int::from(args.logging_on),
            )
        };
        (!c.is_null()).then(|| Instance {
            api: Arc::clone(self),
            c,
            sink,
            _callbacks: callbacks,
        })
    }

    /// The usual call: a co-simulation instance with the right GUID and a recording logger.
    pub fn instantiate_default(
        self: &Arc<Self>,
        name: &str,
        sink: &Arc<LogSink>,
    ) -> Option<Instance> {
        let guid = self.guid();
        self.instantiate(InstantiateArgs {
            instance_name: Some(name),
            fmu_type: 1,
            guid: Some(&guid),
            resource_location: Some("file:///tmp/unused/resources"),
            callbacks: Callbacks::Recording(Arc::clone(sink)),
            visible: false,
            logging_on: false,
        })
    }

    /// fmi2FreeInstance(NULL).
    pub fn free_instance_null(&self) {
        // SAFETY: NULL is an allowed argument the runtime ignores.
        unsafe { (self.f.free_instance)(std::ptr::null_mut()) }
    }

    /// A handle whose component pointer is NULL, to check that every function refuses it.
    pub fn null_instance(self: &Arc<Self>) -> Instance {
        Instance {
            api: Arc::clone(self),
            c: std::ptr::null_mut(),
            sink: None,
            _callbacks: None,
        }
    }
}

/// An FMU state handle of one library. Free it with [`Instance::free_fmu_state`] (a dropped
/// handle leaks the state; it is never freed twice).
pub struct FmuState {
    ptr: fmi2FMUstate,
    api: usize,
}

// SAFETY: the state is an owned heap object of the FMU, not tied to a thread.
unsafe impl Send for FmuState {}

/// One FMU instance (or the NULL instance), freed with fmi2FreeInstance when dropped.
pub struct Instance {
    api: Arc<Fmi2Api>,
    c: fmi2Component,
    sink: Option<Arc<LogSink>>,
    _callbacks: Option<Box<fmi2CallbackFunctions>>,
}

// SAFETY: FMI 2.0 allows calling an instance from any thread as long as calls do not overlap;
// `Instance` is Send but not Sync, and every method takes `&self` of a value only one thread has.
unsafe impl Send for Instance {}

macro_rules! call {
    ($self:ident . $f:ident ( $($arg:expr),* )) => {
        // SAFETY: see the module documentation: every pointer argument is NULL (deliberately,
        // checked by the runtime) or valid for the announced count.
        Status::from_raw(unsafe { ($self.api.f.$f)($self.c $(, $arg)*) })
    };
}

impl Instance {
    pub fn api(&self) -> &Arc<Fmi2Api> {
        &self.api
    }

    pub fn is_null(&self) -> bool {
        self.c.is_null()
    }

    /// The log sink given at instantiation, if any.
    pub fn log(&self) -> Option<&Arc<LogSink>> {
        self.sink.as_ref()
    }

    /// fmi2FreeInstance (also done on drop).
    pub fn free(self) {
        drop(self)
    }

    fn own(&self, state: &FmuState) {
        assert_eq!(state.api, self.api.id, "an FMU state of another library");
    }

    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let cats: Vec<Option<&str>> = categories.iter().copied().map(Some).collect();
        self.set_debug_logging_raw(on, Some(&cats), cats.len())
    }

    /// `categories` None = a NULL array; an entry None = a NULL string.
    pub fn set_debug_logging_raw(
        &self,
        on: bool,
        categories: Option<&[Option<&str>]>,
        n: usize,
    ) -> Status {
        check_len(&categories, n, "categories");
        let owned: Option<Vec<Option<CString>>> =
            categories.map(|c| c.iter().map(|s| s.map(c_str)).collect());
        let ptrs: Option<Vec<*const c_char>> = owned.as_ref().map(|v| {
            v.iter()
                .map(|s| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()))
                .collect()
        });
        call!(self.set_debug_logging(c_int::from(on), n, opt_ptr(ptrs.as_deref())))
    }

    pub fn setup_experiment(
        &self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        call!(self.setup_experiment(
            c_int::from(tolerance.is_some()),
            tolerance.unwrap_or(0.0),
            start,
            c_int::from(stop.is_some()),
            stop.unwrap_or(0.0)
        ))
    }

    pub fn enter_initialization_mode(&self) -> Status {
        call!(self.enter_initialization_mode())
    }

    pub fn exit_initialization_mode(&self) -> Status {
        call!(self.exit_initialization_mode())
    }

    pub fn terminate(&self) -> Status {
        call!(self.terminate())
    }

    pub fn reset(&self) -> Status {
        call!(self.reset())
    }

    pub fn do_step(&self, t: f64, h: f64, no_set_fmu_state_prior: bool) -> Status {
        call!(self.do_step(t, h, c_int::from(no_set_fmu_state_prior)))
    }

    pub fn cancel_step(&self) -> Status {
        call!(self.cancel_step())
    }

    // -- getters and setters ---------------------------------------------------------------

    pub fn get_real(&self, vrs: &[u32], out: &mut [f64]) -> Status {
        assert_eq!(vrs.len(), out.len());
        self.get_real_raw(Some(vrs), vrs.len(), Some(out))
    }

    /// Convenience: the values, or the status if not fmi2OK.
    pub fn reals(&self, vrs: &[u32]) -> Result<Vec<f64>, Status> {
        let mut out = vec![0.0; vrs.len()];
        match self.get_real(vrs, &mut out) {
            Status::Ok => Ok(out),
            s => Err(s),
        }
    }

    /// `vr` / `out` None = NULL.
    pub fn get_real_raw(&self, vr: Option<&[u32]>, nvr: usize, out: Option<&mut [f64]>) -> Status {
        check_len(&vr, nvr, "vr");
        check_len_mut(&out, nvr, "value");
        call!(self.get_real(opt_ptr(vr), nvr, opt_mut_ptr(out)))
    }

    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> Status {
        assert_eq!(vrs.len(), out.len());
        self.get_integer_raw(Some(vrs), vrs.len(), Some(out))
    }

    pub fn get_integer_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        out: Option<&mut [i32]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len_mut(&out, nvr, "value");
        call!(self.get_integer(opt_ptr(vr), nvr, opt_mut_ptr(out)))
    }

    pub fn get_boolean(&self, vrs: &[u32], out: &mut [bool]) -> Status {
        assert_eq!(vrs.len(), out.len());
        let mut raw = vec![0; vrs.len()];
        let s = self.get_boolean_raw(Some(vrs), vrs.len(), Some(&mut raw));
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        s
    }

    /// Booleans as the raw fmi2Boolean integers.
    pub fn get_boolean_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        out: Option<&mut [i32]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len_mut(&out, nvr, "value");
        call!(self.get_boolean(opt_ptr(vr), nvr, opt_mut_ptr(out)))
    }

    /// fmi2GetString; `out` None = a NULL value array. Strings are copied when the call succeeds.
    pub fn get_string_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        out: Option<&mut [Option<String>]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len_mut(&out, nvr, "value");
        let mut raw: Option<Vec<*const c_char>> =
            out.as_ref().map(|o| vec![std::ptr::null(); o.len()]);
        let s = call!(self.get_string(opt_ptr(vr), nvr, opt_mut_ptr(raw.as_deref_mut())));
        if let (Some(out), Some(raw), Status::Ok | Status::Warning) = (out, raw, s) {
            for (o, p) in out.iter_mut().zip(raw).take(nvr) {
                *o = Fmi2Api::text(p);
            }
        }
        s
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        self.set_real_raw(Some(vrs), vrs.len(), Some(values))
    }

    pub fn set_real_raw(&self, vr: Option<&[u32]>, nvr: usize, values: Option<&[f64]>) -> Status {
        check_len(&vr, nvr, "vr");
        check_len(&values, nvr, "value");
        call!(self.set_real(opt_ptr(vr), nvr, opt_ptr(values)))
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> Status {
        assert_eq!(vrs.len(), values.len());
        self.set_integer_raw(Some(vrs), vrs.len(), Some(values))
    }

    pub fn set_integer_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        values: Option<&[i32]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len(&values, nvr, "value");
        call!(self.set_integer(opt_ptr(vr), nvr, opt_ptr(values)))
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let raw: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
        self.set_boolean_raw(Some(vrs), vrs.len(), Some(&raw))
    }

    /// Booleans as raw fmi2Boolean integers (any value, to test non-0/1 inputs).
    pub fn set_boolean_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        values: Option<&[i32]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len(&values, nvr, "value");
        call!(self.set_boolean(opt_ptr(vr), nvr, opt_ptr(values)))
    }

    pub fn set_string_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        values: Option<&[&str]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len(&values, nvr, "value");
        let owned: Option<Vec<CString>> = values.map(|v| v.iter().map(|s| c_str(s)).collect());
        let ptrs: Option<Vec<*const c_char>> = owned
            .as_ref()
            .map(|v| v.iter().map(|s| s.as_ptr()).collect());
        call!(self.set_string(opt_ptr(vr), nvr, opt_ptr(ptrs.as_deref())))
    }

    // -- FMU state -------------------------------------------------------------------------

    /// fmi2GetFMUstate: a new state when `state` is None, else overwrites the given one.
    pub fn get_fmu_state(&self, state: &mut Option<FmuState>) -> Status {
        if let Some(s) = state {
            self.own(s);
        }
        let mut ptr = state.as_ref().map_or(std::ptr::null_mut(), |s| s.ptr);
        let s = call!(self.get_fmu_state(&mut ptr));
        if !ptr.is_null() {
            *state = Some(FmuState {
                ptr,
                api: self.api.id,
            });
        }
        s
    }

    /// fmi2GetFMUstate with a NULL `FMUstate*`.
    pub fn get_fmu_state_null(&self) -> Status {
        call!(self.get_fmu_state(std::ptr::null_mut()))
    }

    pub fn set_fmu_state(&self, state: &FmuState) -> Status {
        self.own(state);
        call!(self.set_fmu_state(state.ptr))
    }

    /// fmi2SetFMUstate(NULL).
    pub fn set_fmu_state_null(&self) -> Status {
        call!(self.set_fmu_state(std::ptr::null_mut()))
    }

    /// fmi2FreeFMUstate; `state` is None afterwards when the FMU cleared the pointer. With
    /// `state` None it passes a pointer to NULL (which the standard says is ignored).
    pub fn free_fmu_state(&self, state: &mut Option<FmuState>) -> Status {
        if let Some(s) = state {
            self.own(s);
        }
        let mut ptr = state.as_ref().map_or(std::ptr::null_mut(), |s| s.ptr);
        let s = call!(self.free_fmu_state(&mut ptr));
        if ptr.is_null() {
            *state = None;
        }
        s
    }

    /// fmi2FreeFMUstate with a NULL `FMUstate*`.
    pub fn free_fmu_state_null(&self) -> Status {
        call!(self.free_fmu_state(std::ptr::null_mut()))
    }

    pub fn serialized_fmu_state_size(&self, state: &FmuState) -> (Status, usize) {
        self.own(state);
        let mut size = 0usize;
        let s = call!(self.serialized_fmu_state_size(state.ptr, &mut size));
        (s, size)
    }

    pub fn serialize_fmu_state_into(&self, state: &FmuState, buffer: &mut [u8]) -> Status {
        self.own(state);
        call!(self.serialize_fmu_state(state.ptr, buffer.as_mut_ptr().cast(), buffer.len()))
    }

    /// Size query plus serialization.
    pub fn serialize_fmu_state(&self, state: &FmuState) -> Result<Vec<u8>, Status> {
        let (s, size) = self.serialized_fmu_state_size(state);
        if s != Status::Ok {
            return Err(s);
        }
        let mut buffer = vec![0u8; size];
        match self.serialize_fmu_state_into(state, &mut buffer) {
            Status::Ok => Ok(buffer),
            s => Err(s),
        }
    }

    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> (Status, Option<FmuState>) {
        let mut ptr: fmi2FMUstate = std::ptr::null_mut();
        let s = call!(self.deserialize_fmu_state(bytes.as_ptr().cast(), bytes.len(), &mut ptr));
        (
            s,
            (!ptr.is_null()).then_some(FmuState {
                ptr,
                api: self.api.id,
            }),
        )
    }

    // -- unsupported features --------------------------------------------------------------

    pub fn get_directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        assert_eq!(knowns.len(), dv_known.len());
        assert_eq!(unknowns.len(), dv_unknown.len());
        call!(self.get_directional_derivative(
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            dv_known.as_ptr(),
            dv_unknown.as_mut_ptr()
        ))
    }

    pub fn set_real_input_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        assert!(vrs.len() == orders.len() && vrs.len() == values.len());
        call!(self.set_real_input_derivatives(
            vrs.as_ptr(),
            vrs.len(),
            orders.as_ptr(),
            values.as_ptr()
        ))
    }

    pub fn get_real_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Status {
        assert!(vrs.len() == orders.len() && vrs.len() == values.len());
        call!(self.get_real_output_derivatives(
            vrs.as_ptr(),
            vrs.len(),
            orders.as_ptr(),
            values.as_mut_ptr()
        ))
    }

    // -- status ----------------------------------------------------------------------------

    pub fn get_status(&self, kind: i32) -> (Status, i32) {
        let mut v: c_int = -1;
        let s = call!(self.get_status(kind, &mut v));
        (s, v)
    }

    pub fn get_real_status(&self, kind: i32) -> (Status, f64) {
        let mut v = f64::NAN;
        let s = call!(self.get_real_status(kind, &mut v));
        (s, v)
    }

    /// fmi2GetRealStatus with a NULL value pointer.
    pub fn get_real_status_null(&self, kind: i32) -> Status {
        call!(self.get_real_status(kind, std::ptr::null_mut()))
    }

    pub fn get_integer_status(&self, kind: i32) -> (Status, i32) {
        let mut v: c_int = -1;
        let s = call!(self.get_integer_status(kind, &mut v));
        (s, v)
    }

    pub fn get_boolean_status(&self, kind: i32) -> (Status, i32) {
        let mut v: c_int = -1;
        let s = call!(self.get_boolean_status(kind, &mut v));
        (s, v)
    }

    /// fmi2GetBooleanStatus with a NULL value pointer.
    pub fn get_boolean_status_null(&self, kind: i32) -> Status {
        call!(self.get_boolean_status(kind, std::ptr::null_mut()))
    }

    pub fn get_string_status(&self, kind: i32) -> (Status, Option<String>) {
        let mut v: *const c_char = std::ptr::null();
        let s = call!(self.get_string_status(kind, &mut v));
        let text = if matches!(s, Status::Ok | Status::Warning) {
            Fmi2Api::text(v)
        } else {
            None
        };
        (s, text)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: `c` came from fmi2Instantiate of this library and is freed once.
            unsafe { (self.api.f.free_instance)(self.c) }
        }
    }
}
