//! The bodies of the exported fmi2 functions, generic over the model. Each one is a thin shim:
//! [`guarded`] finds the live instance by address (never dereferencing a pointer it did not hand
//! out), logs the call with its arguments under logCalls, checks the state against the table in
//! `legal.rs`, catches panics (a panic never crosses the C boundary) and logs any error through
//! the importer's callback; the safe engine does the work. The get and set functions take the
//! same steps on their own route, `value_shims.rs`, whose refusals carry no text until the cold
//! side makes it.

use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use model_description::{Description, Num};

use crate::abi::*;
use crate::engine::{Instance, Phase, Result};
use crate::legal::Function;
use crate::logger::{Callback, Category, Logger};
use crate::machine::{Interface, Version};
use crate::registry;
use crate::CoSimulation;

pub use crate::me_shims::*;
pub use crate::step_shims::*;
pub use crate::value_shims::*;

use fmi2Status::*;

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The instance behind `c`, if `c` is a live instance of this library.
///
/// # Safety
/// FMI 2.0: calls on one instance do not overlap.
pub(crate) unsafe fn instance<'a, M: CoSimulation>(
    c: fmi2Component,
) -> Option<&'a mut Instance<M>> {
    if c.is_null() || !registry::contains(c as usize) {
        return None;
    }
    // SAFETY: the registry holds exactly the boxes fmi2Instantiate of this library leaked and
    // fmi2FreeInstance has not reclaimed, and the caller guarantees exclusive use.
    Some(unsafe { &mut *(c as *mut Instance<M>) })
}

/// Runs `body` on the instance if `function` is legal in its state, turning errors and panics
/// into a logged fmi2Error. `args` describes the call's arguments for logCalls (only evaluated
/// when that category is on).
///
/// A NULL, freed or foreign component is answered fmi2Error without a message: the logger
/// callback and its componentEnvironment belong to the instance, so there is no valid logger to
/// report through, and calling any other instance's logger would misattribute the message.
///
/// Safe to call because only the exported shims call it, and their contract (FMI 2.0: calls on
/// one instance do not overlap) is what [`instance`] needs.
pub(crate) fn guarded<M: CoSimulation>(
    c: fmi2Component,
    function: &Function,
    args: impl FnOnce(&Instance<M>) -> String,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status>,
) -> fmi2Status {
    // SAFETY: see above: no other call on this instance runs now.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return fmi2Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if inst.log.enabled(Category::Calls) {
            inst.log.log(
                Category::Calls,
                &format!("{}({})", function.name, args(inst)),
            );
        }
        if function.version != inst.version {
            return Err(function.refusal_for(inst.version, inst.core.phase));
        }
        if !function.belongs_to(inst.interface) {
            return Err(function.wrong_interface(inst.interface));
        }
        if !function.allows(inst.core.phase) {
            return Err(function.refusal(inst.core.phase));
        }
        body(&mut *inst)
    }));
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            inst.log.error(&message);
            fmi2Error
        }
        Err(payload) => internal_error(inst, function, payload),
    }
}

/// A panic caught in `function`: the instance goes to the error state and the importer is told
/// why; the call is not repeated.
#[cold]
#[inline(never)]
pub(crate) fn internal_error<M: CoSimulation>(
    inst: &mut Instance<M>,
    function: &Function,
    payload: Box<dyn std::any::Any + Send>,
) -> fmi2Status {
    inst.core.phase = Phase::Error;
    inst.log.error(&format!(
        "{}: internal error: {}",
        function.name,
        panic_text(&*payload)
    ));
    fmi2Error
}

/// # Safety
/// `p` is NULL or valid for `n` elements.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T]> {
    match (n, p.is_null()) {
        (0, _) => Ok(&[]),
        (_, true) => Err(format!("{what} is NULL but {n} elements were announced")),
        // SAFETY: non-NULL and, by the caller's guarantee, valid for `n` elements.
        _ => Ok(unsafe { std::slice::from_raw_parts(p, n) }),
    }
}

/// # Safety
/// `p` is NULL or valid for writing `n` elements.
pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T]> {
    match (n, p.is_null()) {
        (0, _) => Ok(&mut []),
        (_, true) => Err(format!("{what} is NULL but {n} elements were announced")),
        // SAFETY: non-NULL and, by the caller's guarantee, valid for `n` elements.
        _ => Ok(unsafe { std::slice::from_raw_parts_mut(p, n) }),
    }
}

/// # Safety
/// `p` is NULL or a NUL-terminated string.
pub(crate) unsafe fn text(p: fmi2String) -> Option<String> {
    // SAFETY: non-NULL, NUL-terminated by the caller's guarantee.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// "beta [vr 2] = 0.3, xi [vr 3] = 0.1" for logCalls (no " = " where `value` gives "").
pub(crate) fn listing<M: CoSimulation>(
    inst: &Instance<M>,
    vrs: &Result<&[u32]>,
    value: impl Fn(usize) -> String,
) -> String {
    match vrs {
        Err(e) => e.clone(),
        Ok(vrs) => vrs
            .iter()
            .enumerate()
            .map(|(i, &vr)| {
                let name = inst.description.variable(vr).map_or("?", |v| v.name);
                match value(i) {
                    v if v.is_empty() => format!("{name} [vr {vr}]"),
                    v => format!("{name} [vr {vr}] = {v}"),
                }
            })
            .collect::<Vec<_>>()
            .join(", "),
    }
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

#[allow(clippy::too_many_arguments)]
/// # Safety
/// Pointers as the FMI 2.0 standard specifies for fmi2Instantiate.
pub unsafe fn instantiate<M: CoSimulation>(
    description: fn() -> &'static Description<M>,
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: non-NULL, points to the importer's callback struct (FMI 2.0).
        let f = unsafe { *functions };
        // SAFETY: NULL or a NUL-terminated string (FMI 2.0).
        let name = unsafe { text(instance_name) };
        let log = Logger::new(
            Callback::Fmi2(f.logger),
            f.componentEnvironment,
            name.as_deref().unwrap_or(""),
            logging_on != 0,
        );
        let fail = |message: String| {
            log.error(&message);
            std::ptr::null_mut()
        };
        let d = description();
        if name.is_none() {
            return fail("fmi2Instantiate: instanceName is NULL".into());
        }
        let interface = match fmu_type {
            t if t == fmi2ModelExchange && d.model_exchange => Interface::ModelExchange,
            t if t == fmi2ModelExchange => {
                return fail(format!(
                    "fmi2Instantiate: {} supports co-simulation only (fmuType = fmi2ModelExchange = 0; its modelDescription.xml has no ModelExchange element)",
                    d.info.model_identifier
                ))
            }
            t if t == fmi2CoSimulation => Interface::CoSimulation,
            _ => {
                return fail(format!(
                    "fmi2Instantiate: fmuType = {fmu_type} is neither fmi2ModelExchange = 0 nor fmi2CoSimulation = 1"
                ))
            }
        };
        // SAFETY: NULL or a NUL-terminated string (FMI 2.0).
        match unsafe { text(guid) } {
            Some(g) if g == d.guid => {}
            g => {
                return fail(format!(
                    "fmi2Instantiate: GUID {} does not match this binary's {} (modelDescription.xml and binary are from different builds)",
                    g.as_deref().unwrap_or("NULL"),
                    d.guid
                ))
            }
        }
        // fmuResourceLocation is not read: these FMUs ship no resources.
        admit(Instance::new(d, log, interface, Version::Fmi2))
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// A new instance, checked, into the registry: the pointer the importer gets.
pub(crate) fn admit<M: CoSimulation>(inst: Instance<M>) -> fmi2Component {
    let d = inst.description;
    inst.log.event(&format!(
        "instantiated {} for {:?} (GUID {})",
        d.info.model_identifier, inst.interface, d.guid
    ));
    let c = Box::into_raw(Box::new(inst));
    registry::insert(c as usize);
    c as fmi2Component
}

/// A NULL, freed or foreign component is ignored (there is no valid logger to report it to).
///
/// # Safety
/// FMI 2.0 pointer rules; no other call on `c` runs at the same time.
pub unsafe fn free_instance<M: CoSimulation>(f: &'static Function, c: fmi2Component) {
    if c.is_null() || !registry::remove(c as usize) {
        return;
    }
    // SAFETY: `c` was in the registry, so it is a box leaked by fmi2Instantiate of this library,
    // and removing it there makes this the only reclaim.
    let boxed = unsafe { Box::from_raw(c as *mut Instance<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || {
        boxed.log.log(Category::Calls, &format!("{}()", f.name));
        drop(boxed)
    }));
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn set_debug_logging<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: FMI 2.0: NULL or `n` category strings.
    let cats = unsafe { slice(categories, n, "categories") };
    let mut names = Vec::with_capacity(n);
    for &p in cats.as_deref().unwrap_or(&[]) {
        // SAFETY: FMI 2.0: each entry NULL or a NUL-terminated string.
        names.push(unsafe { text(p) });
    }
    guarded::<M>(
        c,
        f,
        |_| format!("loggingOn = {}, categories = {names:?}", on != 0),
        |inst| {
            cats?;
            let names = names
                .iter()
                .map(|n| n.clone().ok_or(format!("{}: a category is NULL", f.name)))
                .collect::<std::result::Result<Vec<_>, _>>()?;
            inst.log
                .set_debug_logging(on != 0, &names)
                .map_err(|e| format!("{}: {e}", f.name))?;
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn setup_experiment<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> fmi2Status {
    let tolerance = (tolerance_defined != 0).then_some(tolerance);
    let stop = (stop_defined != 0).then_some(stop);
    experiment::<M>(f, c, tolerance, start, stop, false)
}

/// The experiment of fmi2SetupExperiment, or of fmi3EnterInitializationMode (`enter`: then
/// initialization mode), checked by the engine.
pub(crate) fn experiment<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
    enter: bool,
) -> fmi2Status {
    let maybe = |x: Option<f64>| x.map_or("undefined".to_string(), |x| Num(x).to_string());
    guarded::<M>(
        c,
        f,
        |_| {
            format!(
                "tolerance = {}, startTime = {}, stopTime = {}",
                maybe(tolerance),
                Num(start),
                maybe(stop)
            )
        },
        |inst| {
            inst.setup_experiment(tolerance, start, stop)?;
            if enter {
                inst.enter_initialization_mode();
            }
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn enter_initialization_mode<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| {
            inst.enter_initialization_mode();
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn exit_initialization_mode<M: crate::ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| inst.exit_initialization().map(|_| fmi2OK),
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn terminate<M: CoSimulation>(f: &'static Function, c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| {
            inst.terminate();
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn reset<M: CoSimulation>(f: &'static Function, c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| {
            inst.reset();
            Ok(fmi2OK)
        },
    )
}
