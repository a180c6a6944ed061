//! The bodies of the exported fmi2 functions, generic over the model. Each one checks its
//! pointers, catches panics (a panic never crosses the C boundary), lets the safe engine check the
//! state and do the work, and logs any error through the importer's callback.

use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use model_description::{Description, Value, ValueType};

use crate::abi::*;
use crate::engine::{Instance, Phase, Result, ANY, INSTANCE_MAGIC};
use crate::logger::{Category, Logger};
use crate::snapshot::{StateBox, STATE_MAGIC};
use crate::Model;

use fmi2Status::*;

/// Where the fmi2Get*Status functions may be called.
const STATUS_PHASES: &[Phase] = &[Phase::StepComplete, Phase::StepFailed, Phase::Terminated];

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The instance behind `c`, if `c` is a live instance of this model.
unsafe fn instance<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    let inst = &mut *(c as *mut Instance<M>);
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Runs `body` on the instance, turning errors and panics into a logged fmi2Error.
unsafe fn guarded<M: Model>(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status>,
) -> fmi2Status {
    let Some(inst) = instance::<M>(c) else {
        return fmi2Error;
    };
    inst.log.log(Category::Calls, function);
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            inst.log.error(&message);
            fmi2Error
        }
        Err(payload) => {
            inst.core.phase = Phase::Error;
            inst.log.error(&format!(
                "{function}: internal error: {}",
                panic_text(&*payload)
            ));
            fmi2Error
        }
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T]> {
    match (n, p.is_null()) {
        (0, _) => Ok(&[]),
        (_, true) => Err(format!("{what} is NULL but {n} elements were announced")),
        _ => Ok(std::slice::from_raw_parts(p, n)),
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T]> {
    match (n, p.is_null()) {
        (0, _) => Ok(&mut []),
        (_, true) => Err(format!("{what} is NULL but {n} elements were announced")),
        _ => Ok(std::slice::from_raw_parts_mut(p, n)),
    }
}

unsafe fn text(p: fmi2String) -> Option<String> {
    (!p.is_null()).then(|| CStr::from_ptr(p).to_string_lossy().into_owned())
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
pub unsafe fn instantiate<M: Model>(
    description: fn() -> &'static Description<M>,
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        let f = *functions;
        let name = text(instance_name);
        let log = Logger::new(
            f.logger,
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
        if fmu_type != fmi2CoSimulation {
            return fail(format!(
                "fmi2Instantiate: {} supports co-simulation only (fmuType = {fmu_type}, expected fmi2CoSimulation = 1)",
                d.info.model_identifier
            ));
        }
        match text(guid) {
            Some(g) if g == d.guid => {}
            g => {
                return fail(format!(
                    "fmi2Instantiate: GUID {} does not match this binary's {} (modelDescription.xml and binary are from different builds)",
                    g.as_deref().unwrap_or("NULL"),
                    d.guid
                ))
            }
        }
        let resource_dir =
            text(resource_location).and_then(|uri| match crate::resource::resource_path(&uri) {
                Ok(p) => Some(p),
                Err(e) => {
                    log.event(&format!("{e}; resources are not used by this FMU"));
                    None
                }
            });
        log.event(&format!(
            "instantiated {} (GUID {})",
            d.info.model_identifier, d.guid
        ));
        Box::into_raw(Box::new(Instance::new(d, log, resource_dir))) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or a component returned by fmi2Instantiate of this library.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if let Some(inst) = instance::<M>(c) {
        inst.log.log(Category::Calls, "fmi2FreeInstance");
        inst.magic = 0;
        let boxed = Box::from_raw(inst as *mut Instance<M>);
        let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetDebugLogging", |inst| {
        let cats = slice(categories, n, "categories")?;
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            names.push(text(p).ok_or("fmi2SetDebugLogging: a category is NULL")?);
        }
        inst.log
            .set_debug_logging(on != 0, &names)
            .map_err(|e| format!("fmi2SetDebugLogging: {e}"))?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start,
            (stop_defined != 0).then_some(stop),
        )?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2EnterInitializationMode", |inst| {
        inst.enter_initialization_mode().map(|_| fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2ExitInitializationMode", |inst| {
        inst.exit_initialization_mode().map(|_| fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Terminate", |inst| inst.terminate().map(|_| fmi2OK))
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Reset", |inst| {
        inst.reset();
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` hold `nvr` elements.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetReal", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get("fmi2GetReal", ValueType::Real, vrs, |i, v| {
            if let Value::Real(x) = v {
                out[i] = x;
            }
        })?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` hold `nvr` elements.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetInteger", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get("fmi2GetInteger", ValueType::Integer, vrs, |i, v| {
            if let Value::Integer(x) = v {
                out[i] = x;
            }
        })?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` hold `nvr` elements.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBoolean", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get("fmi2GetBoolean", ValueType::Boolean, vrs, |i, v| {
            if let Value::Boolean(x) = v {
                out[i] = if x { fmi2True } else { fmi2False };
            }
        })?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetString", |inst| {
        inst.require("fmi2GetString", crate::engine::READABLE)?;
        match slice(vr, nvr, "vr")?.first() {
            None => Ok(fmi2OK),
            Some(vr) => Err(format!(
                "fmi2GetString: value reference {vr} is not a String variable (this FMU has none)"
            )),
        }
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` hold `nvr` elements.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetReal", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        inst.set("fmi2SetReal", vrs, |i| Value::Real(values[i]))?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` hold `nvr` elements.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetInteger", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        inst.set("fmi2SetInteger", vrs, |i| Value::Integer(values[i]))?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` hold `nvr` elements.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetBoolean", |inst| {
        let vrs = slice(vr, nvr, "vr")?;
        let values = slice(value, nvr, "value")?;
        inst.set("fmi2SetBoolean", vrs, |i| Value::Boolean(values[i] != 0))?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetString", |inst| {
        inst.require(
            "fmi2SetString",
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::StepComplete,
            ],
        )?;
        match slice(vr, nvr, "vr")?.first() {
            None => Ok(fmi2OK),
            Some(vr) => Err(format!(
                "fmi2SetString: value reference {vr} is not a String variable (this FMU has none)"
            )),
        }
    })
}

unsafe fn state_box<'a, M: Model>(state: fmi2FMUstate) -> Result<&'a mut StateBox<M>> {
    if state.is_null() {
        return Err("the FMU state is NULL".into());
    }
    let b = &mut *(state as *mut StateBox<M>);
    if b.magic != STATE_MAGIC {
        return Err("the pointer is not an FMU state of this FMU (or was already freed)".into());
    }
    Ok(b)
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, "fmi2GetFMUstate", |inst| {
        inst.require("fmi2GetFMUstate", ANY)?;
        if state.is_null() {
            return Err("fmi2GetFMUstate: FMUstate is NULL".into());
        }
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(inst.snapshot())) as fmi2FMUstate;
        } else {
            let existing = state_box::<M>(*state).map_err(|e| format!("fmi2GetFMUstate: {e}"))?;
            *existing = inst.snapshot();
        }
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, "fmi2SetFMUstate", |inst| {
        let b = state_box::<M>(state).map_err(|e| format!("fmi2SetFMUstate: {e}"))?;
        inst.restore(b)?;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, "fmi2FreeFMUstate", |_| {
        if state.is_null() {
            return Err("fmi2FreeFMUstate: FMUstate is NULL".into());
        }
        if (*state).is_null() {
            return Ok(fmi2OK);
        }
        let b = state_box::<M>(*state).map_err(|e| format!("fmi2FreeFMUstate: {e}"))?;
        b.magic = 0;
        drop(Box::from_raw(b as *mut StateBox<M>));
        *state = std::ptr::null_mut();
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        let b = state_box::<M>(state).map_err(|e| format!("fmi2SerializedFMUstateSize: {e}"))?;
        if size.is_null() {
            return Err("fmi2SerializedFMUstateSize: size is NULL".into());
        }
        *size = inst.serialize(b)?.len();
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `serialized` holds `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SerializeFMUstate", |inst| {
        let b = state_box::<M>(state).map_err(|e| format!("fmi2SerializeFMUstate: {e}"))?;
        let bytes = inst.serialize(b)?;
        if size < bytes.len() {
            return Err(format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes, the state needs {}",
                bytes.len()
            ));
        }
        let out = slice_mut(serialized as *mut u8, bytes.len(), "serializedState")?;
        out.copy_from_slice(&bytes);
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules: `serialized` holds `size` bytes.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        if state.is_null() {
            return Err("fmi2DeSerializeFMUstate: FMUstate is NULL".into());
        }
        let bytes = slice(serialized as *const u8, size, "serializedState")?;
        let b = inst.deserialize(bytes)?;
        *state = Box::into_raw(Box::new(b)) as fmi2FMUstate;
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    guarded::<M>(c, function, |_| {
        Err(format!("{function} is not supported: {why}"))
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2DoStep", |inst| {
        Ok(if inst.do_step(t, h)? {
            fmi2OK
        } else {
            fmi2Discard
        })
    })
}

/// Status kinds this FMU has no value for are answered fmi2Discard, as the standard says for
/// fmi2Get*Status; an illegal state is an error.
/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetRealStatus", |inst| {
        if value.is_null() {
            return Err("fmi2GetRealStatus: value is NULL".into());
        }
        // An illegal state is an error whatever the kind asked for.
        inst.require("fmi2GetRealStatus", STATUS_PHASES)?;
        if kind != fmi2LastSuccessfulTime {
            inst.log
                .discard(&format!("fmi2GetRealStatus: no Real status of kind {kind}"));
            return Ok(fmi2Discard);
        }
        *value = inst.last_successful_time();
        Ok(fmi2OK)
    })
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBooleanStatus", |inst| {
        if value.is_null() {
            return Err("fmi2GetBooleanStatus: value is NULL".into());
        }
        inst.require("fmi2GetBooleanStatus", STATUS_PHASES)?;
        if kind != fmi2Terminated {
            inst.log.discard(&format!(
                "fmi2GetBooleanStatus: no Boolean status of kind {kind}"
            ));
            return Ok(fmi2Discard);
        }
        *value = if inst.terminated() {
            fmi2True
        } else {
            fmi2False
        };
        Ok(fmi2OK)
    })
}

/// fmi2GetStatus, fmi2GetIntegerStatus, fmi2GetStringStatus: only meaningful after fmi2Pending,
/// which this FMU never returns.
/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn no_status<M: Model>(c: fmi2Component, function: &str, kind: c_int) -> fmi2Status {
    guarded::<M>(c, function, |inst| {
        inst.require(function, STATUS_PHASES)?;
        inst.log.discard(&format!(
            "{function}: no status of kind {kind}: this FMU never returns fmi2Pending (steps are synchronous)"
        ));
        Ok(fmi2Discard)
    })
}
