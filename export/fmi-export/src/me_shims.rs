//! The shims of the Model Exchange functions and of fmi2GetDirectionalDerivative (see
//! `shims.rs` for the pattern: instance by address, the state table, panics caught, errors
//! logged); the engine's `continuous.rs` does the work.

use model_description::Num;

use crate::abi::*;
use crate::engine::Result;
use crate::legal::Function;
use crate::shims::{guarded, slice, slice_mut};
use crate::ModelExchange;

use fmi2Status::*;

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn set_time<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
    t: fmi2Real,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("time = {}", Num(t)),
        |inst| inst.set_time(t).map(|_| fmi2OK),
    )
}

/// # Safety
/// FMI 2.0 pointer rules: `x` valid for `nx` values.
pub unsafe fn set_continuous_states<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: FMI 2.0: NULL or `nx` values.
    let x = unsafe { slice(x, nx, "x") }.map_err(|e| format!("{}: {e}", f.name));
    guarded::<M>(
        c,
        f,
        |_| format!("x = {:?}", x.as_deref().unwrap_or(&[])),
        |inst| inst.set_continuous_states(x.clone()?).map(|_| fmi2OK),
    )
}

/// The getters of one array of the model (states, nominals, derivatives, event indicators).
macro_rules! array_getter {
    ($($(#[$doc:meta])* $name:ident => $method:ident, $what:literal;)*) => {
        $(
            $(#[$doc])*
            /// # Safety
            /// FMI 2.0 pointer rules: `out` valid for writing `n` values.
            pub unsafe fn $name<M: ModelExchange>(
                f: &'static Function,
                c: fmi2Component,
                out: *mut fmi2Real,
                n: usize,
            ) -> fmi2Status {
                // SAFETY: FMI 2.0: NULL or `n` values.
                let out = unsafe { slice_mut(out, n, $what) }
                    .map_err(|e| format!("{}: {e}", f.name));
                guarded::<M>(
                    c,
                    f,
                    |_| format!("{} = {n}", $what),
                    |inst| inst.$method(out?).map(|_| fmi2OK),
                )
            }
        )*
    };
}

array_getter! {
    get_continuous_states => continuous_states, "nx";
    get_nominals_of_continuous_states => nominals, "nx";
    get_derivatives => derivatives, "nx";
    get_event_indicators => event_indicators, "ni";
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn enter_event_mode<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| {
            inst.enter_event_mode();
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules.
pub unsafe fn enter_continuous_time_mode<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| {
            inst.enter_continuous_time_mode();
            Ok(fmi2OK)
        },
    )
}

/// No discrete states, no time events: the only news an event brings is that the robot fell.
///
/// # Safety
/// FMI 2.0 pointer rules: `info` valid for writing one fmi2EventInfo.
pub unsafe fn new_discrete_states<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("eventInfo* = {info:p}"),
        |inst| {
            if info.is_null() {
                return Err(format!("{}: fmi2EventInfo is NULL", f.name));
            }
            let stop = inst.check_stop(f.name);
            let answer = fmi2EventInfo {
                terminateSimulation: stop.terminate.into(),
                ..Default::default()
            };
            // SAFETY: non-NULL; FMI 2.0: points to the importer's fmi2EventInfo.
            unsafe { info.write(answer) };
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules: both flags valid for writing.
pub unsafe fn completed_integrator_step<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
    no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| format!("noSetFMUStatePriorToCurrentPoint = {}", no_set_prior != 0),
        |inst| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return Err(format!(
                    "{}: enterEventMode or terminateSimulation is NULL",
                    f.name
                ));
            }
            let stop = inst.check_stop(f.name);
            // SAFETY: both non-NULL; FMI 2.0: they point to the importer's flags.
            unsafe {
                enter_event_mode.write(fmi2False);
                terminate_simulation.write(stop.terminate.into());
            }
            Ok(fmi2OK)
        },
    )
}

/// # Safety
/// FMI 2.0 pointer rules: the reference arrays and `dv_known` valid for their counts,
/// `dv_unknown` for writing `n_unknown` values.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
    v_unknown: *const fmi2ValueReference,
    n_unknown: usize,
    v_known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI 2.0: NULL or arrays of the given lengths.
    let (unknowns, knowns, seed, out) = unsafe {
        (
            slice(
                v_unknown,
                n_unknown,
                "fmi2GetDirectionalDerivative: vUnknown_ref",
            ),
            slice(v_known, n_known, "fmi2GetDirectionalDerivative: vKnown_ref"),
            slice(dv_known, n_known, "fmi2GetDirectionalDerivative: dvKnown"),
            slice_mut(
                dv_unknown,
                n_unknown,
                "fmi2GetDirectionalDerivative: dvUnknown",
            ),
        )
    };
    directional::<M>(f, c, unknowns, knowns, seed, out)
}

/// The checked arrays of a directional derivative, to the engine (fmi2 and fmi3 alike).
pub(crate) fn directional<M: ModelExchange>(
    f: &'static Function,
    c: fmi2Component,
    unknowns: Result<&[u32]>,
    knowns: Result<&[u32]>,
    seed: Result<&[f64]>,
    out: Result<&mut [f64]>,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| {
            format!(
                "unknowns = {:?}, knowns = {:?}, seed = {:?}",
                unknowns.as_deref().unwrap_or(&[]),
                knowns.as_deref().unwrap_or(&[]),
                seed.as_deref().unwrap_or(&[])
            )
        },
        |inst| {
            inst.directional_derivative(unknowns.clone()?, knowns.clone()?, seed.clone()?, out?)
                .map(|_| fmi2OK)
        },
    )
}
