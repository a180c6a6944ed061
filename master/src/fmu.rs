//! Loading FMUs with the `fmi` crate and calling them.
//!
//! The archive is extracted and modelDescription.xml parsed by `fmi::import` (`Fmi2Import`), and
//! the shared library is loaded with `Fmi2Import::binding`. The instance itself is created here
//! with fmi2Instantiate on that binding rather than with `Fmi2Import::instantiate_cs`, because the
//! crate always passes its own logger callback, which drops the log category; ours prints instance,
//! status and category to stderr and checks the componentEnvironment the FMU passes back.

use std::collections::HashSet;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::Path;
use std::sync::Mutex;

use anyhow::{bail, Context, Result};
use fmi::fmi2::binding;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema as md;
use fmi::traits::FmiImport;

use crate::model::{Causality, FmuInfo, Value, VarInfo, VarType};
use crate::sim::{Slave, Status};

// ---------------------------------------------------------------------------------------------
// Logger

unsafe extern "C" {
    /// Defined in csrc/logger.c: expands the printf-style message and calls
    /// `cosim_master_log_sink`.
    fn cosim_master_logger(
        component_environment: *mut c_void,
        instance_name: *const c_char,
        status: binding::fmi2Status,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// componentEnvironment pointers handed out by this process (addresses of `LogEnv`s).
static ENVIRONMENTS: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

/// The componentEnvironment of one instance.
struct LogEnv {
    instance: String,
}

unsafe fn opt_str<'a>(p: *const c_char) -> Option<std::borrow::Cow<'a, str>> {
    if p.is_null() {
        None
    } else {
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy())
    }
}

/// Called by csrc/logger.c for every message of every FMU.
#[unsafe(no_mangle)]
extern "C" fn cosim_master_log_sink(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: u32,
    category: *const c_char,
    message: *const c_char,
) {
    // Never unwind into the FMU.
    let _ = std::panic::catch_unwind(|| {
        let known = ENVIRONMENTS
            .lock()
            .map(|g| {
                g.as_ref()
                    .is_some_and(|s| s.contains(&(component_environment as usize)))
            })
            .unwrap_or(false);
        let instance = unsafe { opt_str(instance_name) };
        let category = unsafe { opt_str(category) };
        let message = unsafe { opt_str(message) };
        let mut notes = Vec::new();
        let env_instance = if known {
            // Safety: the address is one of our live LogEnv boxes.
            Some(
                unsafe { &*(component_environment as *const LogEnv) }
                    .instance
                    .clone(),
            )
        } else {
            notes.push(format!(
                "componentEnvironment {component_environment:p} is not the one passed to fmi2Instantiate"
            ));
            None
        };
        if instance.is_none() {
            notes.push("instanceName is NULL".to_owned());
        }
        if category.is_none() {
            notes.push("category is NULL".to_owned());
        }
        let who = instance
            .map(|s| s.into_owned())
            .or(env_instance)
            .unwrap_or_else(|| "?".to_owned());
        let mut line = format!(
            "[{who}] {} [{}]: {}",
            Status::from_raw(status),
            category.as_deref().unwrap_or("<NULL>"),
            message.as_deref().unwrap_or("<NULL message>")
        );
        if !notes.is_empty() {
            line.push_str(&format!("  (master: {})", notes.join("; ")));
        }
        eprintln!("{line}");
    });
}

// ---------------------------------------------------------------------------------------------
// Model description

fn convert_variable(sv: &md::ScalarVariable) -> VarInfo {
    let (ty, start) = match &sv.elem {
        md::ScalarVariableElement::Real(r) => (VarType::Real, r.start.map(Value::Real)),
        md::ScalarVariableElement::Integer(i) => (VarType::Integer, i.start.map(Value::Integer)),
        md::ScalarVariableElement::Boolean(b) => (VarType::Boolean, b.start.map(Value::Boolean)),
        md::ScalarVariableElement::String | md::ScalarVariableElement::Enumeration => {
            (VarType::Other, None)
        }
    };
    let causality = match sv.causality {
        md::Causality::Parameter => Causality::Parameter,
        md::Causality::CalculatedParameter => Causality::CalculatedParameter,
        md::Causality::Input => Causality::Input,
        md::Causality::Output => Causality::Output,
        md::Causality::Local => Causality::Local,
        md::Causality::Independent => Causality::Independent,
    };
    VarInfo {
        name: sv.name.clone(),
        vr: sv.value_reference,
        ty,
        causality,
        start,
    }
}

// ---------------------------------------------------------------------------------------------
// Slave

/// One instantiated FMU. Field order matters for dropping: the instance is freed in `Drop`, then
/// the library is unloaded, then the extracted archive is deleted.
pub struct FmuSlave {
    component: binding::fmi2Component,
    binding: binding::Fmi2Binding,
    _callbacks: Box<binding::fmi2CallbackFunctions>,
    env: Box<LogEnv>,
    pub info: FmuInfo,
    pub model_name: String,
    pub can_handle_variable_step: bool,
    _import: Fmi2Import,
}

impl FmuSlave {
    /// Extract and parse the FMU with the `fmi` crate, load its library and instantiate it for
    /// co-simulation (visible = false, loggingOn = false). The instance name is the
    /// modelIdentifier.
    pub fn load(path: &Path) -> Result<FmuSlave> {
        if !path.is_file() {
            bail!("{}: no such file", path.display());
        }
        let import: Fmi2Import = fmi::import::from_path(path)
            .with_context(|| format!("{}: cannot import FMU", path.display()))?;
        let md = import.model_description();
        if !md.fmi_version.trim().starts_with("2.") {
            bail!(
                "{}: fmiVersion is '{}', this master handles FMI 2.0",
                path.display(),
                md.fmi_version
            );
        }
        let cs = md.co_simulation.as_ref().with_context(|| {
            format!(
                "{}: the FMU does not support co-simulation (no <CoSimulation> element)",
                path.display()
            )
        })?;
        let mid = cs.model_identifier.clone();
        let info = FmuInfo {
            instance: mid.clone(),
            vars: md.get_model_variables().map(convert_variable).collect(),
        };
        let binding = import.binding(&mid).with_context(|| {
            format!(
                "{}: cannot load the shared library of {mid}",
                path.display()
            )
        })?;

        let env = Box::new(LogEnv {
            instance: mid.clone(),
        });
        let env_ptr = &*env as *const LogEnv as *mut c_void;
        ENVIRONMENTS
            .lock()
            .map_err(|_| anyhow::anyhow!("logger registry poisoned"))?
            .get_or_insert_with(HashSet::new)
            .insert(env_ptr as usize);
        let logger: binding::fmi2CallbackLogger = Some(cosim_master_logger);
        let callbacks = Box::new(binding::fmi2CallbackFunctions {
            logger,
            allocateMemory: Some(libc::calloc),
            freeMemory: Some(libc::free),
            stepFinished: None,
            componentEnvironment: env_ptr,
        });
        let c_name = CString::new(mid.clone()).context("modelIdentifier contains NUL")?;
        let c_guid = CString::new(md.guid.clone()).context("guid contains NUL")?;
        let c_res = CString::new(import.canonical_resource_path_string())
            .context("resource path contains NUL")?;
        let component = unsafe {
            binding.fmi2Instantiate(
                c_name.as_ptr(),
                binding::fmi2Type_fmi2CoSimulation,
                c_guid.as_ptr(),
                c_res.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if component.is_null() {
            bail!(
                "{}: fmi2Instantiate(\"{mid}\", fmi2CoSimulation, guid {}) returned NULL",
                path.display(),
                md.guid
            );
        }
        let model_name = md.model_name.clone();
        let can_handle_variable_step = cs
            .can_handle_variable_communication_step_size
            .unwrap_or(false);
        Ok(FmuSlave {
            component,
            binding,
            _callbacks: callbacks,
            env,
            info,
            model_name,
            can_handle_variable_step,
            _import: import,
        })
    }
}

impl Drop for FmuSlave {
    fn drop(&mut self) {
        unsafe { self.binding.fmi2FreeInstance(self.component) };
        if let Ok(mut g) = ENVIRONMENTS.lock() {
            if let Some(s) = g.as_mut() {
                s.remove(&(&*self.env as *const LogEnv as usize));
            }
        }
    }
}

fn st(s: binding::fmi2Status) -> Status {
    Status::from_raw(s)
}

impl Slave for FmuSlave {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        st(unsafe {
            self.binding.fmi2SetupExperiment(
                self.component,
                0,
                0.0,
                start,
                stop.is_some() as binding::fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        })
    }

    fn enter_initialization_mode(&mut self) -> Status {
        st(unsafe { self.binding.fmi2EnterInitializationMode(self.component) })
    }

    fn exit_initialization_mode(&mut self) -> Status {
        st(unsafe { self.binding.fmi2ExitInitializationMode(self.component) })
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        st(unsafe {
            self.binding
                .fmi2SetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        assert_eq!(vrs.len(), values.len());
        st(unsafe {
            self.binding
                .fmi2SetInteger(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let v: Vec<binding::fmi2Boolean> = values.iter().map(|&b| b as _).collect();
        st(unsafe {
            self.binding
                .fmi2SetBoolean(self.component, vrs.as_ptr(), vrs.len(), v.as_ptr())
        })
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        st(unsafe {
            self.binding
                .fmi2GetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        assert_eq!(vrs.len(), values.len());
        st(unsafe {
            self.binding.fmi2GetInteger(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        })
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let mut v: Vec<binding::fmi2Boolean> = vec![0; vrs.len()];
        let s = st(unsafe {
            self.binding
                .fmi2GetBoolean(self.component, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
        });
        for (o, i) in values.iter_mut().zip(v) {
            *o = i != 0;
        }
        s
    }

    fn do_step(&mut self, t: f64, h: f64) -> Status {
        st(unsafe { self.binding.fmi2DoStep(self.component, t, h, 1) })
    }

    fn last_successful_time(&mut self) -> Option<f64> {
        let mut t = f64::NAN;
        let s = st(unsafe {
            self.binding.fmi2GetRealStatus(
                self.component,
                binding::fmi2StatusKind_fmi2LastSuccessfulTime,
                &mut t,
            )
        });
        s.is_success().then_some(t)
    }

    fn terminated(&mut self) -> Option<bool> {
        let mut b: binding::fmi2Boolean = 0;
        let s = st(unsafe {
            self.binding.fmi2GetBooleanStatus(
                self.component,
                binding::fmi2StatusKind_fmi2Terminated,
                &mut b,
            )
        });
        s.is_success().then_some(b != 0)
    }

    fn terminate(&mut self) -> Status {
        st(unsafe { self.binding.fmi2Terminate(self.component) })
    }
}
