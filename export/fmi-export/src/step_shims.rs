//! The shims of the FMU-state, step, status and String functions (see `shims.rs` for the
//! pattern). An
//! FMU state is a box owned by its instance and found by the address the importer holds, so a
//! freed, foreign or made-up state pointer is refused without being read.

use std::ffi::c_int;

use model_description::Num;

use crate::abi::*;
use crate::engine::{Instance, Result};
use crate::legal::{self, Function};
use crate::machine::StateBox;
use crate::shims::{guarded, listing, slice, slice_mut};
use crate::CoSimulation;

use fmi2Status::*;

/// The state `state` of this instance, looked up by address.
fn own_state<'a, M: CoSimulation>(
    inst: &'a Instance<M>,
    function: &Function,
    state: fmi2FMUstate,
) -> Result<&'a StateBox<M>> {
    if state.is_null() {
        return Err(format!("{}: the FMU state is NULL", function.name));
    }
    inst.states
        .get(&(state as usize))
        .map(|b| &**b)
        .ok_or_else(|| not_ours(function, state))
}

fn not_ours(function: &Function, state: fmi2FMUstate) -> String {
    format!(
        "{}: FMUstate {state:p} is not a state this instance handed out (already freed, or of another instance or FMU)",
        function.name
    )
}

/// Keeps `b` in the instance's table and returns the pointer the importer gets.
fn hand_out<M: CoSimulation>(inst: &mut Instance<M>, b: Box<StateBox<M>>) -> fmi2FMUstate {
    let ptr = &*b as *const StateBox<M> as fmi2FMUstate;
    inst.states.insert(ptr as usize, b);
    ptr
}

/// Stores `fresh` where `*state` says: a new state for NULL, else the given one of this instance
/// is overwritten (no leak, the importer's pointer stays valid).
///
/// # Safety
/// `state` is non-NULL and valid for reading and writing one pointer.
unsafe fn store<M: CoSimulation>(
    inst: &mut Instance<M>,
    function: &Function,
    state: *mut fmi2FMUstate,
    fresh: StateBox<M>,
) -> Result<()> {
    // SAFETY: the caller's guarantee.
    let current = unsafe { *state };
    if current.is_null() {
        let ptr = hand_out(inst, Box::new(fresh));
        // SAFETY: the caller's guarantee.
        unsafe { *state = ptr };
        return Ok(());
    }
    match inst.states.get_mut(&(current as usize)) {
        Some(existing) => {
            **existing = fresh;
            Ok(())
        }
        None => Err(not_ours(function, current)),
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_fmu_state<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("FMUstate* = {state:p}"),
        |inst| {
            if state.is_null() {
                return Err(format!("{}: FMUstate is NULL", f.name));
            }
            let fresh = inst.snapshot();
            // SAFETY: non-NULL; FMI 2.0: points to the importer's FMUstate variable.
            unsafe { store(inst, f, state, fresh) }?;
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn set_fmu_state<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    state: fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("FMUstate = {state:p}"),
        |inst| {
            let core = own_state(inst, f, state)?.core.clone();
            inst.core = core;
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn free_fmu_state<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("FMUstate* = {state:p}"),
        |inst| {
            if state.is_null() {
                return Err(format!("{}: FMUstate is NULL", f.name));
            }
            // SAFETY: non-NULL; FMI 2.0: points to the importer's FMUstate variable.
            let current = unsafe { *state };
            if current.is_null() {
                return Ok(fmi2OK);
            }
            inst.states
                .remove(&(current as usize))
                .ok_or_else(|| not_ours(f, current))?;
            // SAFETY: as above.
            unsafe { *state = std::ptr::null_mut() };
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn serialized_fmu_state_size<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("FMUstate = {state:p}"),
        |inst| {
            let bytes = inst.serialize(own_state(inst, f, state)?)?;
            if size.is_null() {
                return Err(format!("{}: size is NULL", f.name));
            }
            // SAFETY: non-NULL; FMI 2.0: points to the importer's size_t.
            unsafe { *size = bytes.len() };
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules: `serialized` holds `size` bytes.
pub unsafe fn serialize_fmu_state<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("FMUstate = {state:p}, size = {size}"),
        |inst| {
            let bytes = inst.serialize(own_state(inst, f, state)?)?;
            if size < bytes.len() {
                return Err(format!(
                    "{}: buffer of {size} bytes, the state needs {}",
                    f.name,
                    bytes.len()
                ));
            }
            // SAFETY: FMI 2.0: `serialized` is NULL or holds `size` >= bytes.len() bytes.
            let out = unsafe { slice_mut(serialized as *mut u8, bytes.len(), "serializedState") }?;
            out.copy_from_slice(&bytes);
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules: `serialized` holds `size` bytes.
pub unsafe fn deserialize_fmu_state<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    serialized: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("size = {size}, FMUstate* = {state:p}"),
        |inst| {
            if state.is_null() {
                return Err(format!("{}: FMUstate is NULL", f.name));
            }
            // SAFETY: FMI 2.0: NULL or `size` bytes.
            let bytes = unsafe { slice(serialized as *const u8, size, "serializedState") }?;
            let fresh = inst.deserialize(bytes)?;
            // SAFETY: non-NULL; FMI 2.0: points to the importer's FMUstate variable.
            unsafe { store(inst, f, state, fresh) }?;
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn unsupported<M: CoSimulation>(
    c: fmi2Component,
    function: &Function,
    why: &str,
) -> fmi2Status {
    guarded::<M>(
        c,
        function,
        |_| String::new(),
        |_| Err(format!("{} is not supported: {why}", function.name)),
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn do_step<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    t: f64,
    h: f64,
    no_set_prior: fmi2Boolean,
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
            Ok(if inst.do_step(t, h)? {
                fmi2OK
            } else {
                fmi2Discard
            })
        },
    )
}

/// fmi2Get*Status: `answer` gives the value for a known kind, None for a kind this FMU has no
/// value for (answered fmi2Discard, as the standard says).
///
/// # Safety
/// FMI 2.0 pointer rules.
unsafe fn status<M: CoSimulation, T>(
    c: fmi2Component,
    function: &Function,
    kind: c_int,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>) -> Option<T>,
) -> fmi2Status {
    guarded::<M>(
        c,
        function,
        |_| format!("kind = {kind}"),
        |inst| {
            if value.is_null() {
                return Err(format!("{}: value is NULL", function.name));
            }
            match answer(inst) {
                Some(v) => {
                    // SAFETY: non-NULL; FMI 2.0: points to the importer's variable.
                    unsafe { *value = v };
                    Ok(fmi2OK)
                }
                None => {
                    inst.log.discard(&format!(
                            "{}: no status of kind {kind} (this FMU never returns fmi2Pending; it answers fmi2LastSuccessfulTime and fmi2Terminated)",
                            function.name
                        ));
                    Ok(fmi2Discard)
                }
            }
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_real_status<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        status::<M, _>(c, f, kind, value, |inst| {
            (kind == fmi2LastSuccessfulTime).then(|| inst.last_successful_time())
        })
    }
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_boolean_status<M: CoSimulation>(
    f: &'static Function,
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        status::<M, _>(c, f, kind, value, |inst| {
            (kind == fmi2Terminated).then(|| {
                if inst.terminated() {
                    fmi2True
                } else {
                    fmi2False
                }
            })
        })
    }
}

/// fmi2GetStatus, fmi2GetIntegerStatus, fmi2GetStringStatus: only meaningful after fmi2Pending,
/// which this FMU never returns.
///
/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn no_status<M: CoSimulation, T>(
    c: fmi2Component,
    function: &Function,
    kind: c_int,
    value: *mut T,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe { status::<M, T>(c, function, kind, value, |_| None) }
}

/// fmi2GetString / fmi2SetString: this FMU has no String variable.
///
/// # Safety
/// FMI 2.0 pointer rules.
unsafe fn no_strings<M: CoSimulation>(
    c: fmi2Component,
    function: &Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
) -> fmi2Status {
    // SAFETY: FMI 2.0: NULL or `nvr` value references.
    let vrs = unsafe { slice(vr, nvr, "vr") };
    guarded::<M>(
        c,
        function,
        |inst| listing(inst, &vrs, |_| String::new()),
        |_| match vrs.clone()?.first() {
            None => Ok(fmi2OK),
            Some(vr) => Err(format!(
                "{}: value reference {vr} is not a String variable (this FMU has none)",
                function.name
            )),
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn get_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe { no_strings::<M>(c, &legal::fmi2GetString, vr, nvr) }
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn set_string<M: CoSimulation>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe { no_strings::<M>(c, &legal::fmi2SetString, vr, nvr) }
}
