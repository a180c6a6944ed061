//! An FMI 2.0 co-simulation FMU as a [`Slave`], over the `fmi` crate's FMI 2.0 binding.

use std::ffi::CString;
use std::path::Path;

use anyhow::{bail, Context, Result};
use fmi::fmi2::binding;
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

use super::logger::{self, LogEnv};
use super::{info, Described};
use crate::sim::{Slave, Status};

/// One instantiated FMI 2.0 FMU. Field order matters for dropping: the instance is freed in
/// `Drop`, then the library is unloaded, then the extracted files are deleted.
pub struct Fmi2Slave {
    /// A live instance of `binding`, from fmi2Instantiate; freed only in `Drop`.
    component: binding::fmi2Component,
    binding: binding::Fmi2Binding,
    step_calls: StepCalls,
    _callbacks: Box<binding::fmi2CallbackFunctions>,
    _env: Box<LogEnv>,
    /// fmi2Boolean buffer of get_boolean/set_boolean, kept so a step allocates nothing.
    booleans: Vec<binding::fmi2Boolean>,
    _import: Fmi2Import,
}

impl Fmi2Slave {
    /// Load the library of an opened archive and instantiate it for co-simulation under the
    /// instance name `instance` (None: the modelIdentifier); visible = false, loggingOn = false.
    pub(super) fn new(
        path: &Path,
        import: Fmi2Import,
        instance: Option<&str>,
    ) -> Result<(Fmi2Slave, Described)> {
        let md = import.model_description();
        let cs = md.co_simulation.as_ref().with_context(|| {
            format!(
                "{}: the FMU does not support co-simulation (no <CoSimulation> element)",
                path.display()
            )
        })?;
        let mid = cs.model_identifier.clone();
        let name = instance.unwrap_or(&mid);
        let described = Described {
            info: info::fmu_info(name, md),
            model_name: md.model_name.clone(),
            can_handle_variable_step: cs
                .can_handle_variable_communication_step_size
                .unwrap_or(false),
        };
        let binding = import.binding(&mid).with_context(|| {
            format!(
                "{}: cannot load the shared library of {mid}",
                path.display()
            )
        })?;
        let step_calls =
            StepCalls::of(&binding, &mid).with_context(|| path.display().to_string())?;
        let env = LogEnv::register(name);
        let callbacks = Box::new(binding::fmi2CallbackFunctions {
            logger: logger::callback(),
            allocateMemory: Some(libc::calloc),
            freeMemory: Some(libc::free),
            stepFinished: None,
            componentEnvironment: env.as_ptr(),
        });
        let resources = import.canonical_resource_path_string();
        let component = instantiate(&binding, name, &md.guid, &resources, &callbacks)
            .with_context(|| path.display().to_string())?;
        let slave = Fmi2Slave {
            component,
            binding,
            step_calls,
            _callbacks: callbacks,
            _env: env,
            booleans: Vec::new(),
            _import: import,
        };
        Ok((slave, described))
    }
}

/// The functions every communication step calls, taken out of the binding once at load (where
/// a missing one is refused by name) instead of unwrapped from it on every call.
struct StepCalls {
    set_real: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *const binding::fmi2Real,
    ) -> binding::fmi2Status,
    get_real: unsafe extern "C" fn(
        binding::fmi2Component,
        *const binding::fmi2ValueReference,
        usize,
        *mut binding::fmi2Real,
    ) -> binding::fmi2Status,
    do_step: unsafe extern "C" fn(
        binding::fmi2Component,
        binding::fmi2Real,
        binding::fmi2Real,
        binding::fmi2Boolean,
    ) -> binding::fmi2Status,
}

impl StepCalls {
    fn of(binding: &binding::Fmi2Binding, mid: &str) -> Result<StepCalls> {
        let missing = |name: &str| anyhow::anyhow!("the library of {mid} does not export {name}");
        Ok(StepCalls {
            set_real: *binding
                .fmi2SetReal
                .as_ref()
                .map_err(|_| missing("fmi2SetReal"))?,
            get_real: *binding
                .fmi2GetReal
                .as_ref()
                .map_err(|_| missing("fmi2GetReal"))?,
            do_step: *binding
                .fmi2DoStep
                .as_ref()
                .map_err(|_| missing("fmi2DoStep"))?,
        })
    }
}

/// fmi2Instantiate of instance `name` for co-simulation, invisible, logging off. `callbacks` (and the
/// componentEnvironment in it) must outlive the instance: the caller keeps both boxed in the
/// FmuSlave.
fn instantiate(
    binding: &binding::Fmi2Binding,
    name: &str,
    guid: &str,
    resources: &str,
    callbacks: &binding::fmi2CallbackFunctions,
) -> Result<binding::fmi2Component> {
    let c_name = CString::new(name).context("the instance name contains NUL")?;
    let c_guid = CString::new(guid).context("guid contains NUL")?;
    let c_res = CString::new(resources).context("resource path contains NUL")?;
    // SAFETY: the strings are NUL-terminated and outlive the call; the callback struct outlives
    // the instance (see above), as FMI requires of it and of the componentEnvironment.
    let component = unsafe {
        binding.fmi2Instantiate(
            c_name.as_ptr(),
            binding::fmi2Type_fmi2CoSimulation,
            c_guid.as_ptr(),
            c_res.as_ptr(),
            callbacks,
            0,
            0,
        )
    };
    if component.is_null() {
        bail!("fmi2Instantiate(\"{name}\", fmi2CoSimulation, guid {guid}) returned NULL");
    }
    Ok(component)
}

impl Fmi2Slave {
    /// fmi2Reset: the instance back to the state after fmi2Instantiate, for the next run of an
    /// in-process caller (the command line runs once and never resets).
    pub(super) fn reset(&mut self) -> Status {
        // SAFETY: `component` is a live instance of `binding` (see the field).
        st(unsafe { self.binding.fmi2Reset(self.component) })
    }
}

impl Drop for Fmi2Slave {
    fn drop(&mut self) {
        // SAFETY: `component` is live (never freed elsewhere) and is not used after this.
        unsafe { self.binding.fmi2FreeInstance(self.component) };
    }
}

fn st(s: binding::fmi2Status) -> Status {
    Status::from_raw(s)
}

/// A get or set whose values the FMU reads or writes in the caller's slice itself.
/// `step_calls.f`: through the pointer resolved at load; `binding.f`: through the binding.
macro_rules! direct {
    ($name:ident, step_calls.$call:ident, $values:ty, $ptr:ident) => {
        fn $name(&mut self, vrs: &[u32], values: $values) -> Status {
            assert_eq!(vrs.len(), values.len());
            let (c, n) = (self.component, vrs.len());
            // SAFETY: see the impl.
            st(unsafe { (self.step_calls.$call)(c, vrs.as_ptr(), n, values.$ptr()) })
        }
    };
    ($name:ident, binding.$call:ident, $values:ty, $ptr:ident) => {
        fn $name(&mut self, vrs: &[u32], values: $values) -> Status {
            assert_eq!(vrs.len(), values.len());
            let (c, n) = (self.component, vrs.len());
            // SAFETY: see the impl.
            st(unsafe { self.binding.$call(c, vrs.as_ptr(), n, values.$ptr()) })
        }
    };
}

// SAFETY (every call below): `component` is a live instance of `binding` (see the field), and
// each (pointer, length) pair comes from one slice of that length; the asserts keep the vr
// and value slices the same length, so the FMU reads and writes only inside them.
impl Slave for Fmi2Slave {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        let (defined, stop) = (stop.is_some() as binding::fmi2Boolean, stop.unwrap_or(0.0));
        // SAFETY: see the impl.
        st(unsafe {
            self.binding
                .fmi2SetupExperiment(self.component, 0, 0.0, start, defined, stop)
        })
    }

    fn enter_initialization_mode(&mut self) -> Status {
        // SAFETY: see the impl.
        st(unsafe { self.binding.fmi2EnterInitializationMode(self.component) })
    }

    fn exit_initialization_mode(&mut self) -> Status {
        // SAFETY: see the impl.
        st(unsafe { self.binding.fmi2ExitInitializationMode(self.component) })
    }

    direct!(set_real, step_calls.set_real, &[f64], as_ptr);

    direct!(set_integer, binding.fmi2SetInteger, &[i32], as_ptr);

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        self.booleans.clear();
        self.booleans
            .extend(values.iter().map(|&b| b as binding::fmi2Boolean));
        let (c, n) = (self.component, vrs.len());
        // SAFETY: see the impl; `booleans` now has n elements.
        st(unsafe {
            self.binding
                .fmi2SetBoolean(c, vrs.as_ptr(), n, self.booleans.as_ptr())
        })
    }

    direct!(get_real, step_calls.get_real, &mut [f64], as_mut_ptr);

    direct!(get_integer, binding.fmi2GetInteger, &mut [i32], as_mut_ptr);

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        self.booleans.clear();
        self.booleans.resize(vrs.len(), 0);
        let (c, n) = (self.component, vrs.len());
        // SAFETY: see the impl; `booleans` now has n elements.
        let s = st(unsafe {
            self.binding
                .fmi2GetBoolean(c, vrs.as_ptr(), n, self.booleans.as_mut_ptr())
        });
        for (o, &i) in values.iter_mut().zip(&self.booleans) {
            *o = i != 0;
        }
        s
    }

    fn do_step(&mut self, t: f64, h: f64) -> Status {
        // SAFETY: see the impl.
        st(unsafe { (self.step_calls.do_step)(self.component, t, h, 1) })
    }

    fn last_successful_time(&mut self) -> Option<f64> {
        let mut t = f64::NAN;
        let kind = binding::fmi2StatusKind_fmi2LastSuccessfulTime;
        // SAFETY: see the impl; `t` is a valid out-pointer for the call.
        let s = st(unsafe { self.binding.fmi2GetRealStatus(self.component, kind, &mut t) });
        s.is_success().then_some(t)
    }

    fn terminated(&mut self) -> Option<bool> {
        let mut b: binding::fmi2Boolean = 0;
        let kind = binding::fmi2StatusKind_fmi2Terminated;
        // SAFETY: see the impl; `b` is a valid out-pointer for the call.
        let s = st(unsafe {
            self.binding
                .fmi2GetBooleanStatus(self.component, kind, &mut b)
        });
        s.is_success().then_some(b != 0)
    }

    fn terminate(&mut self) -> Status {
        // SAFETY: see the impl.
        st(unsafe { self.binding.fmi2Terminate(self.component) })
    }
}
