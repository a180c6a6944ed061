//! A loaded FMU library ([`Fmi2Api`]) and the arguments of fmi2Instantiate.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use fmu::abi::{fmi2CallbackFunctions, fmi2Component};

use crate::functions::{Fns, FMI2_CS_FUNCTIONS};
use crate::instance::Instance;
use crate::library::Library;
use crate::log_sink::LogSink;

/// A loaded FMU library with every fmi2 function resolved.
pub struct Fmi2Api {
    lib: Library,
    pub(crate) f: Fns,
    pub(crate) id: usize,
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

pub(crate) fn c_str(s: &str) -> CString {
    CString::new(s).expect("no NUL inside strings passed to the FMU")
}

pub(crate) fn opt_ptr<T>(s: Option<&[T]>) -> *const T {
    s.map_or(std::ptr::null(), <[T]>::as_ptr)
}

pub(crate) fn opt_mut_ptr<T>(s: Option<&mut [T]>) -> *mut T {
    s.map_or(std::ptr::null_mut(), <[T]>::as_mut_ptr)
}

pub(crate) fn check_len<T>(s: &Option<&[T]>, n: usize, what: &str) {
    if let Some(s) = s {
        assert!(s.len() >= n, "{what}: {} elements for nvr = {n}", s.len());
    }
}

pub(crate) fn check_len_mut<T>(s: &Option<&mut [T]>, n: usize, what: &str) {
    if let Some(s) = s {
        assert!(s.len() >= n, "{what}: {} elements for nvr = {n}", s.len());
    }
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
        let f = Fns::resolve(&lib)?;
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

    pub(crate) fn text(p: *const c_char) -> Option<String> {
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
        (!c.is_null()).then(|| Instance::new(Arc::clone(self), c, sink, callbacks, true))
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
        self.forged_instance(0)
    }

    /// A handle whose component pointer is `address` (a freed component, one of another FMU, any
    /// number), never freed by this handle: to check that every function refuses it. Sound only
    /// because the runtime recognises its live components by address, without dereferencing.
    pub fn forged_instance(self: &Arc<Self>, address: usize) -> Instance {
        Instance::new(
            Arc::clone(self),
            address as fmi2Component,
            None,
            None,
            false,
        )
    }
}
