//! An FMI 3.0 co-simulation FMU as a [`Slave`], over the `fmi` crate's FMI 3.0 binding.
//!
//! The instance is created with fmi3InstantiateCoSimulation on the binding (invisible, logging
//! off, no event mode, no early return, no intermediate update, the master's logger), not with
//! the crate's `instantiate_cs`, for the same reason as in FMI 2.0: the master's own logger.
//! FMI 3.0 has no fmi3SetupExperiment: its arguments are kept and passed to
//! fmi3EnterInitializationMode; nor status queries: fmi3DoStep's out-parameters
//! terminateSimulation and lastSuccessfulTime are kept and answer [`Slave::terminated`] and
//! [`Slave::last_successful_time`].

use std::ffi::CString;
use std::path::Path;

use anyhow::{bail, Context, Result};
use fmi::fmi3::binding;

use super::archive::Fmi3Archive;
use super::logger::{self, LogEnv};
use super::Described;
use crate::sim::{Slave, Status};
use crate::variables::FmuInfo;

/// One instantiated FMI 3.0 FMU. Field order matters for dropping: the instance is freed in
/// `Drop`, then the library is unloaded, then the extracted files are deleted.
pub struct Fmi3Slave {
    /// A live instance of `binding`, from fmi3InstantiateCoSimulation; freed only in `Drop`.
    instance: binding::fmi3Instance,
    binding: binding::Fmi3Binding,
    step_calls: StepCalls,
    /// The instanceEnvironment: must outlive the instance.
    env: Box<LogEnv>,
    /// What setup_experiment stored: start and stop time for fmi3EnterInitializationMode.
    start: f64,
    stop: Option<f64>,
    /// The out-parameters of the last fmi3DoStep (None before the first step).
    last_step: Option<StepOut>,
    _import: Fmi3Archive,
}

#[derive(Debug, Clone, Copy)]
struct StepOut {
    terminate: bool,
    last_successful_time: f64,
}

impl Fmi3Slave {
    /// Load the library of an opened archive and instantiate it for co-simulation under the
    /// instance name `instance` (None: the modelIdentifier).
    pub(super) fn new(
        path: &Path,
        import: Fmi3Archive,
        instance: Option<&str>,
    ) -> Result<(Fmi3Slave, Described)> {
        let md = &import.md;
        let cs = md.co_simulation.as_ref().with_context(|| {
            format!(
                "{}: the FMU does not support co-simulation (no <CoSimulation> element)",
                path.display()
            )
        })?;
        let mid = cs.model_identifier.clone();
        let name = instance.unwrap_or(&mid);
        let described = Described {
            info: FmuInfo {
                instance: name.to_owned(),
                vars: md.vars.clone(),
            },
            model_name: md.model_name.clone(),
            can_handle_variable_step: cs.can_handle_variable_communication_step_size,
        };
        let library = import.archive_path().join(import.shared_lib_path(&mid)?);
        // SAFETY: loading a library runs its initializers; the FMU's library is trusted code
        // by the nature of co-simulation (as with FMI 2.0, where the crate does the same). The
        // binding resolves each fmi3 symbol with the type of the FMI 3.0 headers.
        let binding = unsafe { binding::Fmi3Binding::new(&library) }.with_context(|| {
            format!(
                "{}: cannot load the shared library of {mid}",
                path.display()
            )
        })?;
        let step_calls =
            StepCalls::of(&binding, &mid).with_context(|| path.display().to_string())?;
        let env = LogEnv::register(name);
        // FMI 3.0: the absolute path of resources/ with a trailing separator.
        let resources = std::path::absolute(import.archive_path().join("resources"))
            .context("cannot make the resource path absolute")?;
        let mut resources = resources
            .to_str()
            .context("the resource path is not UTF-8")?
            .to_owned();
        if !resources.ends_with(std::path::MAIN_SEPARATOR) {
            resources.push(std::path::MAIN_SEPARATOR);
        }
        let token = &md.instantiation_token;
        let instance = instantiate(&binding, name, token, &resources, &env)
            .with_context(|| path.display().to_string())?;
        let slave = Fmi3Slave {
            instance,
            binding,
            step_calls,
            env,
            start: 0.0,
            stop: None,
            last_step: None,
            _import: import,
        };
        Ok((slave, described))
    }

    /// fmi3Reset: the instance back to the state after instantiation.
    pub(super) fn reset(&mut self) -> Status {
        self.last_step = None;
        // SAFETY: `instance` is a live instance of `binding` (see the field).
        st(unsafe { self.binding.fmi3Reset(self.instance) })
    }
}

type SetFloat64 = unsafe extern "C" fn(
    binding::fmi3Instance,
    *const binding::fmi3ValueReference,
    usize,
    *const binding::fmi3Float64,
    usize,
) -> binding::fmi3Status;
type GetFloat64 = unsafe extern "C" fn(
    binding::fmi3Instance,
    *const binding::fmi3ValueReference,
    usize,
    *mut binding::fmi3Float64,
    usize,
) -> binding::fmi3Status;
type DoStep = unsafe extern "C" fn(
    binding::fmi3Instance,
    binding::fmi3Float64,
    binding::fmi3Float64,
    binding::fmi3Boolean,
    *mut binding::fmi3Boolean,
    *mut binding::fmi3Boolean,
    *mut binding::fmi3Boolean,
    *mut binding::fmi3Float64,
) -> binding::fmi3Status;

/// The functions every communication step calls, taken out of the binding once at load (where
/// a missing one is refused by name).
struct StepCalls {
    set_float64: SetFloat64,
    get_float64: GetFloat64,
    do_step: DoStep,
}

impl StepCalls {
    fn of(binding: &binding::Fmi3Binding, mid: &str) -> Result<StepCalls> {
        let missing = |name: &str| anyhow::anyhow!("the library of {mid} does not export {name}");
        Ok(StepCalls {
            set_float64: *binding
                .fmi3SetFloat64
                .as_ref()
                .map_err(|_| missing("fmi3SetFloat64"))?,
            get_float64: *binding
                .fmi3GetFloat64
                .as_ref()
                .map_err(|_| missing("fmi3GetFloat64"))?,
            do_step: *binding
                .fmi3DoStep
                .as_ref()
                .map_err(|_| missing("fmi3DoStep"))?,
        })
    }
}

/// fmi3InstantiateCoSimulation of instance `name`: invisible, logging off, eventModeUsed false,
/// earlyReturnAllowed false, no intermediate variables nor update callback. `env` must outlive
/// the instance: the caller keeps it boxed in the Fmi3Slave.
fn instantiate(
    binding: &binding::Fmi3Binding,
    name: &str,
    token: &str,
    resources: &str,
    env: &LogEnv,
) -> Result<binding::fmi3Instance> {
    let c_name = CString::new(name).context("the instance name contains NUL")?;
    let c_token = CString::new(token).context("instantiationToken contains NUL")?;
    let c_res = CString::new(resources).context("resource path contains NUL")?;
    // SAFETY: the strings are NUL-terminated and outlive the call; no intermediate variables
    // (NULL, 0); the instanceEnvironment outlives the instance (see above), as FMI requires.
    let instance = unsafe {
        binding.fmi3InstantiateCoSimulation(
            c_name.as_ptr(),
            c_token.as_ptr(),
            c_res.as_ptr(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            env.as_ptr(),
            logger::callback3(),
            None,
        )
    };
    if instance.is_null() {
        bail!("fmi3InstantiateCoSimulation(\"{name}\", instantiationToken {token}) returned NULL");
    }
    Ok(instance)
}

impl Drop for Fmi3Slave {
    fn drop(&mut self) {
        // SAFETY: `instance` is live (never freed elsewhere) and is not used after this.
        unsafe { self.binding.fmi3FreeInstance(self.instance) };
    }
}

fn st(s: binding::fmi3Status) -> Status {
    Status::from_raw3(s)
}

// SAFETY (every call below): `instance` is a live instance of `binding` (see the field), and
// each (pointer, length) pair comes from one slice of that length; the asserts keep the vr and
// value slices the same length (nValues = nValueReferences: scalars only), so the FMU reads and
// writes only inside them. fmi3Boolean is Rust's bool (the binding's type), so Boolean values
// need no conversion buffer.
impl Slave for Fmi3Slave {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        (self.start, self.stop) = (start, stop);
        Status::Ok
    }

    fn enter_initialization_mode(&mut self) -> Status {
        let (defined, stop) = (self.stop.is_some(), self.stop.unwrap_or(0.0));
        // SAFETY: see the impl.
        st(unsafe {
            self.binding.fmi3EnterInitializationMode(
                self.instance,
                false,
                0.0,
                self.start,
                defined,
                stop,
            )
        })
    }

    fn exit_initialization_mode(&mut self) -> Status {
        // SAFETY: see the impl.
        st(unsafe { self.binding.fmi3ExitInitializationMode(self.instance) })
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let (c, n) = (self.instance, vrs.len());
        // SAFETY: see the impl.
        st(unsafe { (self.step_calls.set_float64)(c, vrs.as_ptr(), n, values.as_ptr(), n) })
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let (c, n) = (self.instance, vrs.len());
        // SAFETY: see the impl.
        st(unsafe {
            self.binding
                .fmi3SetInt32(c, vrs.as_ptr(), n, values.as_ptr(), n)
        })
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let (c, n) = (self.instance, vrs.len());
        // SAFETY: see the impl.
        st(unsafe {
            self.binding
                .fmi3SetBoolean(c, vrs.as_ptr(), n, values.as_ptr(), n)
        })
    }

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let (c, n) = (self.instance, vrs.len());
        // SAFETY: see the impl.
        st(unsafe { (self.step_calls.get_float64)(c, vrs.as_ptr(), n, values.as_mut_ptr(), n) })
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let (c, n) = (self.instance, vrs.len());
        // SAFETY: see the impl.
        st(unsafe {
            self.binding
                .fmi3GetInt32(c, vrs.as_ptr(), n, values.as_mut_ptr(), n)
        })
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let (c, n) = (self.instance, vrs.len());
        // SAFETY: see the impl.
        st(unsafe {
            self.binding
                .fmi3GetBoolean(c, vrs.as_ptr(), n, values.as_mut_ptr(), n)
        })
    }

    fn do_step(&mut self, t: f64, h: f64) -> Status {
        let (mut event, mut terminate, mut early) = (false, false, false);
        let mut last = f64::NAN;
        // SAFETY: see the impl; the four out-pointers are locals valid for the call.
        let s = st(unsafe {
            (self.step_calls.do_step)(
                self.instance,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        });
        self.last_step = Some(StepOut {
            terminate,
            last_successful_time: last,
        });
        if early && s.is_success() {
            // earlyReturnAllowed was false: a step that ended before t + h is not the step the
            // master asked for.
            eprintln!(
                "[{}] master: fmi3DoStep({t}, {h}) returned early at {last} although \
                 earlyReturnAllowed was false",
                self.env.instance()
            );
            return Status::Error;
        }
        s
    }

    fn last_successful_time(&mut self) -> Option<f64> {
        self.last_step.map(|o| o.last_successful_time)
    }

    fn terminated(&mut self) -> Option<bool> {
        self.last_step.map(|o| o.terminate)
    }

    fn terminate(&mut self) -> Status {
        // SAFETY: see the impl.
        st(unsafe { self.binding.fmi3Terminate(self.instance) })
    }

    fn fmi_version(&self) -> u8 {
        3
    }
}
