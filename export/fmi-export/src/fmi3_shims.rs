//! The bodies of the exported fmi3 functions: FMI 3.0's face of the same runtime. Where FMI 3.0
//! has the FMI 2.0 function under another name or with C `bool` flags, the fmi2 shim runs with
//! the fmi3 function's row of the state table (`legal.rs`); what FMI 3.0 adds (instantiation
//! per interface, the experiment in fmi3EnterInitializationMode, nValues, fmi3DoStep's early
//! return, fmi3UpdateDiscreteStates, the adjoint derivative, the time variable) is here, over the
//! same engine. An instance answers the functions of the version it was instantiated through.

use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use model_description::{Description, Num, ValueType};

use crate::abi::fmi2Status::{self, *};
use crate::abi3::*;
use crate::engine::{GetRefused, Instance, Result};
use crate::legal::Function;
use crate::logger::{Callback, Logger};
use crate::machine::{Interface, Version};
use crate::shims::{admit, guarded, listing, slice, slice_mut, text};
use crate::value_shims::{self, Boolean3, Float64, Int32};
use crate::{CoSimulation, ModelExchange};

pub use crate::fmi3_me_shims::*;

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// What both fmi3Instantiate functions take alike.
pub struct Common {
    pub instance_name: fmi3String,
    pub token: fmi3String,
    pub logging_on: fmi3Boolean,
    pub environment: fmi3InstanceEnvironment,
    pub log_message: fmi3LogMessageCallback,
}

/// A new instance of `interface` through FMI 3.0, or NULL with the reason logged.
///
/// # Safety
/// Pointers as FMI 3.0 specifies for the fmi3Instantiate functions.
unsafe fn instantiate<M: CoSimulation>(
    description: fn() -> &'static Description<M>,
    function: &str,
    common: Common,
    interface: Interface,
    extra: impl FnOnce(&Description<M>) -> Result<()>,
    early_return: bool,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or a NUL-terminated string (FMI 3.0).
        let name = unsafe { text(common.instance_name) };
        let log = Logger::new(
            Callback::Fmi3(common.log_message),
            common.environment,
            name.as_deref().unwrap_or(""),
            common.logging_on != 0,
        );
        let d = description();
        let refusal = if name.is_none() {
            Some(format!("{function}: instanceName is NULL"))
        } else if interface == Interface::ModelExchange && !d.model_exchange {
            Some(format!(
                "{function}: {} supports co-simulation only (its modelDescription.xml has no ModelExchange element)",
                d.info.model_identifier
            ))
        } else {
            // SAFETY: NULL or a NUL-terminated string (FMI 3.0).
            match unsafe { text(common.token) } {
                Some(t) if t == d.guid => extra(d).err().map(|e| format!("{function}: {e}")),
                t => Some(format!(
                    "{function}: instantiationToken {} does not match this binary's {} (modelDescription.xml and binary are from different builds)",
                    t.as_deref().unwrap_or("NULL"),
                    d.guid
                )),
            }
        };
        if let Some(message) = refusal {
            log.error(&message);
            return std::ptr::null_mut();
        }
        let mut inst = Instance::new(d, log, interface, Version::Fmi3);
        inst.early_return = early_return;
        admit(inst)
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// FMI 3.0 pointer rules.
pub unsafe fn instantiate_co_simulation<M: CoSimulation>(
    description: fn() -> &'static Description<M>,
    common: Common,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
) -> fmi3Instance {
    // requiredIntermediateVariables and intermediateUpdate are not read: the FMU never calls
    // intermediateUpdate (canReturnEarlyAfterIntermediateUpdate is false).
    let extra = |_: &Description<M>| {
        match event_mode_used {
        0 => Ok(()),
        _ => Err("eventModeUsed = true, but hasEventMode is false in modelDescription.xml (these FMUs step without event mode)".to_string()),
    }
    };
    // SAFETY: forwarded.
    unsafe {
        instantiate(
            description,
            "fmi3InstantiateCoSimulation",
            common,
            Interface::CoSimulation,
            extra,
            early_return_allowed != 0,
        )
    }
}

/// # Safety
/// FMI 3.0 pointer rules.
pub unsafe fn instantiate_model_exchange<M: CoSimulation>(
    description: fn() -> &'static Description<M>,
    common: Common,
) -> fmi3Instance {
    // SAFETY: forwarded.
    unsafe {
        instantiate(
            description,
            "fmi3InstantiateModelExchange",
            common,
            Interface::ModelExchange,
            |_| Ok(()),
            false,
        )
    }
}

/// Not offered: NULL, with the reason logged.
///
/// # Safety
/// FMI 3.0 pointer rules.
pub unsafe fn instantiate_scheduled_execution(common: Common) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or a NUL-terminated string (FMI 3.0).
        let name = unsafe { text(common.instance_name) };
        let log = Logger::new(
            Callback::Fmi3(common.log_message),
            common.environment,
            name.as_deref().unwrap_or(""),
            true,
        );
        log.error("fmi3InstantiateScheduledExecution: scheduled execution is not offered (modelDescription.xml has no ScheduledExecution element)");
    }));
    std::ptr::null_mut()
}

/// # Safety
/// FMI 3.0 pointer rules.
pub unsafe fn enter_initialization_mode<M: CoSimulation>(
    f: &'static Function,
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: fmi3Boolean,
    stop: f64,
) -> fmi2Status {
    let tolerance = (tolerance_defined != 0).then_some(tolerance);
    let stop = (stop_defined != 0).then_some(stop);
    crate::shims::experiment::<M>(f, c, tolerance, start, stop, true)
}

/// # Safety
/// FMI 3.0 pointer rules: the four out-parameters valid for writing.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: CoSimulation>(
    f: &'static Function,
    c: fmi3Instance,
    t: f64,
    h: f64,
    no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut f64,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| {
            format!(
                "currentCommunicationPoint = {}, communicationStepSize = {}, noSetFMUStatePriorToCurrentPoint = {}",
                Num(t),
                Num(h),
                no_set_prior != 0
            )
        },
        |inst| {
            if event_handling_needed.is_null()
                || terminate_simulation.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return Err(format!(
                    "{}: eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime is NULL",
                    f.name
                ));
            }
            let completed = inst.do_step(t, h)?;
            let early = !completed && inst.early_return;
            // SAFETY: all four non-NULL; FMI 3.0: they point to the importer's variables.
            unsafe {
                event_handling_needed.write(fmi3False);
                terminate_simulation.write((!completed).into());
                early_return.write(early.into());
                last_successful_time.write(inst.last_successful_time());
            }
            Ok(if completed || early {
                fmi2OK
            } else {
                fmi2Discard
            })
        },
    )
}

/// A call whose count arguments disagree: refused, naming them.
pub(crate) fn counts_refused<M: CoSimulation>(
    f: &'static Function,
    c: fmi3Instance,
    why: String,
) -> fmi2Status {
    guarded::<M>(c, f, |_| why.clone(), |_| Err(format!("{}: {why}", f.name)))
}

/// The refusal of a call whose nValues is not its nValueReferences (every variable is a scalar).
fn values_refused<M: CoSimulation>(
    f: &'static Function,
    c: fmi3Instance,
    nvr: usize,
    n_values: usize,
) -> Option<fmi2Status> {
    (n_values != nvr).then(|| {
        let why = format!(
            "nValues = {n_values} but nValueReferences = {nvr} (every variable is a scalar)"
        );
        counts_refused::<M>(f, c, why)
    })
}

/// The value reference of the independent variable `time` (after the declared ones).
fn time_vr<M>(d: &Description<M>) -> u32 {
    d.variables.len() as u32
}

/// fmi3GetFloat64: the declared Float64 variables, `time` and the event indicators (FMI 3.0
/// declares them as variables after `time`).
///
/// # Safety
/// FMI 3.0 pointer rules: `vr` holds `nvr` references, `value` `n_values` values.
pub unsafe fn get_float64<M: ModelExchange>(
    f: &'static Function,
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut f64,
    n_values: usize,
) -> fmi2Status {
    if let Some(refused) = values_refused::<M>(f, c, nvr, n_values) {
        return refused;
    }
    // SAFETY: FMI 3.0: NULL or `nvr` references.
    let vrs = unsafe { slice(vr, nvr, "valueReferences") };
    // SAFETY: the instance is only looked up, its description read.
    let extra = match (&vrs, unsafe { description_of::<M>(c) }) {
        (Ok(vrs), Some(d)) => vrs.iter().any(|&vr| vr >= time_vr(d)),
        _ => false,
    };
    if !extra {
        // SAFETY: forwarded.
        return unsafe { value_shims::get::<M, Float64>(c, vr, nvr, value) };
    }
    // SAFETY: FMI 3.0: NULL or `nvr` values.
    let out = unsafe { slice_mut(value, nvr, "values") };
    guarded::<M>(
        c,
        f,
        |inst| listing(inst, &vrs, |_| String::new()),
        |inst| {
            let (vrs, out) = (vrs.clone()?, out?);
            let time = time_vr(inst.description);
            let mut indicators = vec![0.0; inst.description.event_indicators];
            if vrs.iter().any(|&vr| vr > time) {
                inst.event_indicators(&mut indicators).map_err(|e| {
                    e.replacen(crate::legal::fmi3GetEventIndicators.name, f.name, 1)
                })?;
            }
            for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
                if vr == time {
                    *o = inst.core.time;
                } else if vr > time {
                    *o = *indicators
                        .get((vr - time - 1) as usize)
                        .ok_or_else(|| inst.refuse_read(f.name, ValueType::Real, vr))?;
                } else {
                    inst.get(f.name, &[vr], std::slice::from_mut(o), |x: f64| x)
                        .map_err(|why| match why {
                            GetRefused::At(_) => inst.refuse_read(f.name, ValueType::Real, vr),
                            GetRefused::Said(message) => message,
                        })?;
                }
            }
            Ok(fmi2OK)
        },
    )
}

/// The description of the live instance `c`, if it is one.
///
/// # Safety
/// FMI 3.0: calls on one instance do not overlap.
unsafe fn description_of<M: CoSimulation>(c: fmi3Instance) -> Option<&'static Description<M>> {
    // SAFETY: forwarded; only the description is read.
    unsafe { crate::shims::instance::<M>(c) }.map(|inst| inst.description)
}

/// fmi3SetFloat64: the declared Float64 variables; `time` (the independent variable:
/// fmi3SetTime or the step set it) and the event indicators are refused.
///
/// # Safety
/// FMI 3.0 pointer rules: `vr` holds `nvr` references, `value` `n_values` values.
pub unsafe fn set_float64<M: ModelExchange>(
    f: &'static Function,
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const f64,
    n_values: usize,
) -> fmi2Status {
    if let Some(refused) = values_refused::<M>(f, c, nvr, n_values) {
        return refused;
    }
    // SAFETY: FMI 3.0: NULL or `nvr` references.
    let vrs = unsafe { slice(vr, nvr, "valueReferences") };
    // SAFETY: as in get_float64.
    if let (Ok(vrs), Some(d)) = (&vrs, unsafe { description_of::<M>(c) }) {
        let time = time_vr(d);
        if let Some(&vr) = vrs.iter().find(|&&vr| vr >= time) {
            let indicator = (vr > time)
                .then(|| d.event_indicator_names.get((vr - time - 1) as usize))
                .flatten();
            let why = match indicator {
                _ if vr == time => format!(
                    "time [vr {vr}] is the independent variable: it cannot be set (fmi3SetTime and fmi3DoStep advance it)"
                ),
                Some((name, _)) => format!("{name} [vr {vr}] is an event indicator: computed, it cannot be set"),
                None => format!("unknown value reference {vr}"),
            };
            return counts_refused::<M>(f, c, why);
        }
    }
    // SAFETY: forwarded.
    unsafe { value_shims::set::<M, Float64>(c, vr, nvr, value) }
}

/// fmi3Get/SetInt32 and fmi3Get/SetBoolean: the FMI 2.0 route with FMI 3.0's C types.
macro_rules! scalar_values {
    ($($get:ident, $set:ident: $fmi:ty, $c:ty;)*) => {
        $(
            /// # Safety
            /// FMI 3.0 pointer rules.
            pub unsafe fn $get<M: CoSimulation>(
                f: &'static Function,
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                value: *mut $c,
                n_values: usize,
            ) -> fmi2Status {
                if let Some(refused) = values_refused::<M>(f, c, nvr, n_values) {
                    return refused;
                }
                // SAFETY: forwarded.
                unsafe { value_shims::get::<M, $fmi>(c, vr, nvr, value) }
            }

            /// # Safety
            /// FMI 3.0 pointer rules.
            pub unsafe fn $set<M: CoSimulation>(
                f: &'static Function,
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                value: *const $c,
                n_values: usize,
            ) -> fmi2Status {
                if let Some(refused) = values_refused::<M>(f, c, nvr, n_values) {
                    return refused;
                }
                // SAFETY: forwarded.
                unsafe { value_shims::set::<M, $fmi>(c, vr, nvr, value) }
            }
        )*
    };
}

scalar_values! {
    get_int32, set_int32: Int32, i32;
    get_boolean, set_boolean: Boolean3, fmi3Boolean;
}

/// fmi3Get/Set of a type these FMUs declare no variable of: fmi3OK for no value references,
/// else refused, naming the first and what it is.
///
/// # Safety
/// FMI 3.0 pointer rules: `vr` holds `nvr` references.
pub unsafe fn other_type<M: CoSimulation>(
    f: &'static Function,
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi2Status {
    // SAFETY: FMI 3.0: NULL or `nvr` references.
    let vrs = unsafe { slice(vr, nvr, "valueReferences") };
    let ty = &f.name[7..];
    guarded::<M>(
        c,
        f,
        |inst| listing(inst, &vrs, |_| String::new()),
        |inst| match vrs.clone()?.first() {
            None => Ok(fmi2OK),
            Some(&vr) => {
                let what = match inst.description.variable(vr) {
                    Some(v) => format!(
                        "{} [vr {vr}] is a {} variable",
                        v.name,
                        fmi3_type(v.value_type())
                    ),
                    None if vr == time_vr(inst.description) => {
                        format!("time [vr {vr}] is a Float64 variable")
                    }
                    None => format!("value reference {vr} is unknown"),
                };
                Err(format!(
                    "{}: {what}, not {ty} (this FMU has no {ty} variables)",
                    f.name
                ))
            }
        },
    )
}

fn fmi3_type(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Float64",
        ValueType::Integer => "Int32",
        ValueType::Boolean => "Boolean",
    }
}
