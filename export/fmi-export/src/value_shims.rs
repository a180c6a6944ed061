//! fmi2Get/Set Real, Integer and Boolean: one route for every call of every type, logging or
//! not. In order: the component is looked up ([`instance`]: a freed or foreign pointer is never
//! dereferenced), the call is logged if logCalls is on, the state table is checked, the arrays
//! are checked (NULL with n > 0 is refused), and one safe function of the engine answers,
//! `Instance::get` or `Instance::set`, through the instance's tables; a panic anywhere in it is
//! caught once and answered fmi2Error with a message (the call is never repeated). Everything
//! that only makes text is out of line (`#[cold]`): the logCalls lines and the message of a
//! refusal, which the engine makes from the declarations after the table said no.

use std::panic::{catch_unwind, AssertUnwindSafe};

use model_description::{Num, Scalar, Value};

use crate::abi::*;
use crate::engine::{GetRefused, Instance};
use crate::legal::{self, Function};
use crate::logger::Category;
use crate::shims::{instance, internal_error, listing, slice};
use crate::tables::Tabled;
use crate::CoSimulation;

use fmi2Status::*;

/// One FMI type's pair of functions: the importer's C type, the model's Rust type and the
/// conversions between them.
pub(crate) trait Fmi {
    type C: Copy;
    type T: Tabled;
    const GET: &'static Function;
    const SET: &'static Function;
    fn to_c(x: Self::T) -> Self::C;
    fn to_model(x: Self::C) -> Self::T;
}

pub(crate) struct Real;
pub(crate) struct Integer;
pub(crate) struct Boolean;

impl Fmi for Real {
    type C = fmi2Real;
    type T = f64;
    const GET: &'static Function = &legal::fmi2GetReal;
    const SET: &'static Function = &legal::fmi2SetReal;
    fn to_c(x: f64) -> fmi2Real {
        x
    }
    fn to_model(x: fmi2Real) -> f64 {
        x
    }
}

impl Fmi for Integer {
    type C = fmi2Integer;
    type T = i32;
    const GET: &'static Function = &legal::fmi2GetInteger;
    const SET: &'static Function = &legal::fmi2SetInteger;
    fn to_c(x: i32) -> fmi2Integer {
        x
    }
    fn to_model(x: fmi2Integer) -> i32 {
        x
    }
}

impl Fmi for Boolean {
    type C = fmi2Boolean;
    type T = bool;
    const GET: &'static Function = &legal::fmi2GetBoolean;
    const SET: &'static Function = &legal::fmi2SetBoolean;
    fn to_c(x: bool) -> fmi2Boolean {
        if x {
            fmi2True
        } else {
            fmi2False
        }
    }
    /// FMI 2.0: any value other than fmi2False is true.
    fn to_model(x: fmi2Boolean) -> bool {
        x != fmi2False
    }
}

// FMI 3.0's types of the same variables.
pub(crate) struct Float64;
pub(crate) struct Int32;
pub(crate) struct Boolean3;

impl Fmi for Float64 {
    type C = f64;
    type T = f64;
    const GET: &'static Function = &legal::fmi3GetFloat64;
    const SET: &'static Function = &legal::fmi3SetFloat64;
    fn to_c(x: f64) -> f64 {
        x
    }
    fn to_model(x: f64) -> f64 {
        x
    }
}

impl Fmi for Int32 {
    type C = i32;
    type T = i32;
    const GET: &'static Function = &legal::fmi3GetInt32;
    const SET: &'static Function = &legal::fmi3SetInt32;
    fn to_c(x: i32) -> i32 {
        x
    }
    fn to_model(x: i32) -> i32 {
        x
    }
}

impl Fmi for Boolean3 {
    type C = crate::abi3::fmi3Boolean;
    type T = bool;
    const GET: &'static Function = &legal::fmi3GetBoolean;
    const SET: &'static Function = &legal::fmi3SetBoolean;
    fn to_c(x: bool) -> crate::abi3::fmi3Boolean {
        x.into()
    }
    /// C's bool read as its byte: any value other than 0 is true.
    fn to_model(x: crate::abi3::fmi3Boolean) -> bool {
        x != 0
    }
}

fn show(value: Value) -> String {
    match value {
        Value::Real(x) => Num(x).to_string(),
        Value::Integer(x) => x.to_string(),
        Value::Boolean(x) => x.to_string(),
    }
}

/// Why a get or set call was refused; the text is made on the cold side.
enum Refused {
    /// The state table does not allow the function now.
    Phase,
    /// An array is NULL although n > 0.
    Null,
    /// The engine refused the value or vr at this index.
    At(usize),
    /// The engine's message (outputs that cannot be computed yet).
    Said(String),
}

/// The arrays of a set call, or None if one is NULL although n > 0.
///
/// # Safety
/// FMI 2.0: each pointer is NULL or valid for `n` elements.
#[inline(always)]
unsafe fn inputs<'a, T>(
    vr: *const fmi2ValueReference,
    value: *const T,
    n: usize,
) -> Option<(&'a [u32], &'a [T])> {
    match (n, vr.is_null() || value.is_null()) {
        (0, _) => Some((&[], &[])),
        (_, true) => None,
        // SAFETY: non-NULL and, by the caller's guarantee, valid for `n` elements.
        _ => Some(unsafe {
            (
                std::slice::from_raw_parts(vr, n),
                std::slice::from_raw_parts(value, n),
            )
        }),
    }
}

/// The arrays of a get call, or None if one is NULL although n > 0.
///
/// # Safety
/// FMI 2.0: each pointer is NULL or valid for `n` elements, and the two do not overlap.
#[inline(always)]
unsafe fn outputs<'a, T>(
    vr: *const fmi2ValueReference,
    value: *mut T,
    n: usize,
) -> Option<(&'a [u32], &'a mut [T])> {
    match (n, vr.is_null() || value.is_null()) {
        (0, _) => Some((&[], &mut [])),
        (_, true) => None,
        // SAFETY: non-NULL and, by the caller's guarantee, valid for `n` elements.
        _ => Some(unsafe {
            (
                std::slice::from_raw_parts(vr, n),
                std::slice::from_raw_parts_mut(value, n),
            )
        }),
    }
}

/// fmi2Get<Type>: [`instance`], logCalls, the state table, the arrays, then `Instance::get`; a
/// panic anywhere is caught here, once.
///
/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` are NULL or hold `nvr` elements.
#[inline(always)]
pub(crate) unsafe fn get<M: CoSimulation, F: Fmi>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut F::C,
) -> fmi2Status {
    let function = F::GET;
    // SAFETY: FMI 2.0: calls on one instance do not overlap.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return fmi2Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if inst.log.enabled(Category::Calls) {
            // SAFETY: forwarded.
            unsafe { log_get_call(inst, function, vr, nvr) };
        }
        if !function.admits(inst.version, inst.core.phase) {
            return Err(Refused::Phase);
        }
        // SAFETY: forwarded.
        let (vrs, out) = unsafe { outputs(vr, value, nvr) }.ok_or(Refused::Null)?;
        inst.get(function.name, vrs, out, F::to_c)
            .map_err(|why| match why {
                GetRefused::At(i) => Refused::At(i),
                GetRefused::Said(message) => Refused::Said(message),
            })?;
        if inst.log.enabled(Category::Calls) {
            log_values(inst, function, vrs);
        }
        Ok(())
    }));
    match result {
        Ok(Ok(())) => fmi2OK,
        // SAFETY: forwarded.
        Ok(Err(why)) => unsafe { refuse_get::<M, F>(inst, why, vr, nvr, value) },
        Err(payload) => internal_error(inst, function, payload),
    }
}

/// fmi2Set<Type>: as [`get`], with `Instance::set`.
///
/// # Safety
/// FMI 2.0 pointer rules: `vr` and `value` are NULL or hold `nvr` elements.
#[inline(always)]
pub(crate) unsafe fn set<M: CoSimulation, F: Fmi>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const F::C,
) -> fmi2Status {
    let function = F::SET;
    // SAFETY: FMI 2.0: calls on one instance do not overlap.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return fmi2Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if inst.log.enabled(Category::Calls) {
            // SAFETY: forwarded.
            unsafe { log_set_call::<M, F>(inst, vr, nvr, value) };
        }
        if !function.admits(inst.version, inst.core.phase) {
            return Err(Refused::Phase);
        }
        // SAFETY: forwarded.
        let (vrs, values) = unsafe { inputs(vr, value, nvr) }.ok_or(Refused::Null)?;
        inst.set(vrs, values, F::to_model).map_err(Refused::At)
    }));
    match result {
        Ok(Ok(())) => fmi2OK,
        // SAFETY: forwarded.
        Ok(Err(why)) => unsafe { refuse_set::<M, F>(inst, why, vr, nvr, value) },
        Err(payload) => internal_error(inst, function, payload),
    }
}

/// The message of a refused get, logged; fmi2Error.
///
/// # Safety
/// As [`get`]; `vr` holds `nvr` elements when `why` is [`Refused::At`].
#[cold]
#[inline(never)]
unsafe fn refuse_get<M: CoSimulation, F: Fmi>(
    inst: &mut Instance<M>,
    why: Refused,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut F::C,
) -> fmi2Status {
    let function = F::GET;
    let message = match why {
        Refused::Phase => function.refusal_for(inst.version, inst.core.phase),
        // SAFETY: forwarded.
        Refused::Null => unsafe { null_array(vr, nvr, value.is_null()) },
        // SAFETY: forwarded.
        Refused::At(i) => inst.refuse_read(function.name, F::T::TYPE, unsafe { *vr.add(i) }),
        Refused::Said(message) => message,
    };
    inst.log.error(&message);
    fmi2Error
}

/// The message of a refused set, logged; fmi2Error.
///
/// # Safety
/// As [`set`]; both arrays hold `nvr` elements when `why` is [`Refused::At`].
#[cold]
#[inline(never)]
unsafe fn refuse_set<M: CoSimulation, F: Fmi>(
    inst: &mut Instance<M>,
    why: Refused,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const F::C,
) -> fmi2Status {
    let function = F::SET;
    let message = match why {
        Refused::Phase => function.refusal_for(inst.version, inst.core.phase),
        // SAFETY: forwarded.
        Refused::Null => unsafe { null_array(vr, nvr, value.is_null()) },
        Refused::At(i) => {
            // SAFETY: the engine refused index i < nvr of arrays it was given.
            let (vr, x) = unsafe { (*vr.add(i), *value.add(i)) };
            inst.refuse_set(function.name, vr, F::to_model(x).value())
        }
        Refused::Said(message) => message,
    };
    inst.log.error(&message);
    fmi2Error
}

/// "vr is NULL but 3 elements were announced" (the vr array is named first).
///
/// # Safety
/// `vr` is NULL or valid for `n` elements.
unsafe fn null_array(vr: *const fmi2ValueReference, n: usize, value_null: bool) -> String {
    // SAFETY: forwarded.
    let vrs = unsafe { slice(vr, n, "vr") };
    match vrs {
        Err(e) => e,
        Ok(_) if value_null => format!("value is NULL but {n} elements were announced"),
        Ok(_) => String::new(),
    }
}

/// logCalls: a get call with the names of its variables.
///
/// # Safety
/// `vr` is NULL or valid for `nvr` elements.
#[cold]
#[inline(never)]
unsafe fn log_get_call<M: CoSimulation>(
    inst: &Instance<M>,
    function: &Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
) {
    // SAFETY: forwarded.
    let vrs = unsafe { slice(vr, nvr, "vr") };
    let args = listing(inst, &vrs, |_| String::new());
    inst.log
        .log(Category::Calls, &format!("{}({args})", function.name));
}

/// logCalls: a set call with the names of its variables and the values.
///
/// # Safety
/// `vr` and `value` are NULL or valid for `nvr` elements.
#[cold]
#[inline(never)]
unsafe fn log_set_call<M: CoSimulation, F: Fmi>(
    inst: &Instance<M>,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const F::C,
) {
    // SAFETY: forwarded.
    let (vrs, values) = unsafe { (slice(vr, nvr, "vr"), slice(value, nvr, "value")) };
    let args = listing(inst, &vrs, |i| {
        values
            .as_ref()
            .map_or("NULL".into(), |v| show(F::to_model(v[i]).value()))
    });
    inst.log
        .log(Category::Calls, &format!("{}({args})", F::SET.name));
}

/// logCalls: the values a get call returns, by name.
#[cold]
#[inline(never)]
fn log_values<M: CoSimulation>(inst: &Instance<M>, function: &Function, vrs: &[u32]) {
    let values = listing(inst, &Ok(vrs), |i| {
        inst.description
            .variable(vrs[i])
            .map_or(String::new(), |var| show(var.get(&inst.core.model)))
    });
    inst.log.log(
        Category::Calls,
        &format!("{} returns {values}", function.name),
    );
}

/// The exported fmi2Get<Type> and fmi2Set<Type> of one type.
macro_rules! get_and_set {
    ($get:ident, $set:ident, $fmi:ty, $c:ty) => {
        /// # Safety
        /// FMI 2.0 pointer rules: `vr` and `value` are NULL or hold `nvr` elements.
        pub unsafe fn $get<M: CoSimulation>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $c,
        ) -> fmi2Status {
            // SAFETY: forwarded.
            unsafe { get::<M, $fmi>(c, vr, nvr, value) }
        }

        /// # Safety
        /// FMI 2.0 pointer rules: `vr` and `value` are NULL or hold `nvr` elements.
        pub unsafe fn $set<M: CoSimulation>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $c,
        ) -> fmi2Status {
            // SAFETY: forwarded.
            unsafe { set::<M, $fmi>(c, vr, nvr, value) }
        }
    };
}

get_and_set!(get_real, set_real, Real, fmi2Real);
get_and_set!(get_integer, set_integer, Integer, fmi2Integer);
get_and_set!(get_boolean, set_boolean, Boolean, fmi2Boolean);
