//! fmi2Instantiate and the forged handles of the conformance tests: the calls that make an
//! [`Instance`] from an [`Fmi2Api`].

use std::ffi::{c_int, c_void, CString};
use std::sync::Arc;

use fmi_export::abi::{fmi2CallbackFunctions, fmi2Component};

use crate::api::Fmi2Api;
use crate::args::c_str;
use crate::instance::Instance;
use crate::log_sink::LogSink;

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

impl Fmi2Api {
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
        self.instantiate_usual(name, sink, 1)
    }

    /// The usual call for Model Exchange (fmuType 0): the right GUID and a recording logger.
    pub fn instantiate_model_exchange(
        self: &Arc<Self>,
        name: &str,
        sink: &Arc<LogSink>,
    ) -> Option<Instance> {
        self.instantiate_usual(name, sink, 0)
    }

    fn instantiate_usual(
        self: &Arc<Self>,
        name: &str,
        sink: &Arc<LogSink>,
        fmu_type: c_int,
    ) -> Option<Instance> {
        let guid = self.guid();
        self.instantiate(InstantiateArgs {
            instance_name: Some(name),
            fmu_type,
            guid: Some(&guid),
            resource_location: Some("file:///tmp/unused/resources"),
            callbacks: Callbacks::Recording(Arc::clone(sink)),
            visible: false,
            logging_on: false,
        })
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
