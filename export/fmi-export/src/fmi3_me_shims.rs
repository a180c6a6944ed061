//! The fmi3 shims of Model Exchange and of the derivatives (see `fmi3_shims.rs`): the counts
//! FMI 3.0 adds checked, then the engine's `continuous.rs`; fmi3GetAdjointDerivative from the
//! same exact directional derivatives.

use std::ffi::c_int;

use model_description::{Description, Num};

use crate::abi::fmi2Status::{self, *};
use crate::abi3::*;
use crate::engine::Result;
use crate::fmi3_shims::counts_refused;
use crate::legal::Function;
use crate::me_shims::directional;
use crate::shims::{guarded, slice, slice_mut};
use crate::ModelExchange;

/// The four arrays of a directional or adjoint derivative, each checked (NULL with n > 0 is
/// refused, naming it).
///
/// # Safety
/// FMI 3.0 pointer rules: each pointer NULL or valid for its count.
#[allow(clippy::type_complexity)]
unsafe fn arrays<'a>(
    f: &'static Function,
    unknowns: (*const fmi3ValueReference, usize),
    knowns: (*const fmi3ValueReference, usize),
    seed: (*const f64, usize),
    sensitivity: (*mut f64, usize),
) -> (
    Result<&'a [u32]>,
    Result<&'a [u32]>,
    Result<&'a [f64]>,
    Result<&'a mut [f64]>,
) {
    let prefix = |e: String| format!("{}: {e}", f.name);
    // SAFETY: the caller's guarantee.
    unsafe {
        (
            slice(unknowns.0, unknowns.1, "unknowns").map_err(prefix),
            slice(knowns.0, knowns.1, "knowns").map_err(prefix),
            slice(seed.0, seed.1, "seed").map_err(prefix),
            slice_mut(sensitivity.0, sensitivity.1, "sensitivity").map_err(prefix),
        )
    }
}

/// fmi3GetDirectionalDerivative: the FMI 2.0 route, the counts checked.
///
/// # Safety
/// FMI 3.0 pointer rules: arrays of the given lengths.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: ModelExchange>(
    f: &'static Function,
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
) -> fmi2Status {
    if n_seed != n_knowns || n_sensitivity != n_unknowns {
        return counts_refused::<M>(f, c, format!("nSeed = {n_seed} must be nKnowns = {n_knowns} and nSensitivity = {n_sensitivity} must be nUnknowns = {n_unknowns}"));
    }
    // SAFETY: forwarded.
    let (u, k, s, out) = unsafe {
        arrays(
            f,
            (unknowns, n_unknowns),
            (knowns, n_knowns),
            (seed, n_seed),
            (sensitivity, n_sensitivity),
        )
    };
    directional::<M>(f, c, u, k, s, out)
}

/// fmi3GetAdjointDerivative: sensitivity = seedᵀ·J, J = ∂unknowns/∂knowns from the same exact
/// directional derivatives (one column per known).
///
/// # Safety
/// FMI 3.0 pointer rules: arrays of the given lengths.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_adjoint_derivative<M: ModelExchange>(
    f: &'static Function,
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
) -> fmi2Status {
    if n_seed != n_unknowns || n_sensitivity != n_knowns {
        return counts_refused::<M>(f, c, format!("nSeed = {n_seed} must be nUnknowns = {n_unknowns} and nSensitivity = {n_sensitivity} must be nKnowns = {n_knowns}"));
    }
    // SAFETY: forwarded.
    let (u, k, s, out) = unsafe {
        arrays(
            f,
            (unknowns, n_unknowns),
            (knowns, n_knowns),
            (seed, n_seed),
            (sensitivity, n_sensitivity),
        )
    };
    guarded::<M>(
        c,
        f,
        |_| {
            format!(
                "unknowns = {:?}, knowns = {:?}, seed = {:?}",
                u.as_deref().unwrap_or(&[]),
                k.as_deref().unwrap_or(&[]),
                s.as_deref().unwrap_or(&[])
            )
        },
        |inst| {
            let (u, k, s, out) = (u.clone()?, k.clone()?, s.clone()?, out?);
            if let Some(i) = s.iter().position(|x| !x.is_finite()) {
                return Err(format!(
                    "{}: seed[{i}] = {} is not finite",
                    f.name,
                    Num(s[i])
                ));
            }
            let mut column = vec![0.0; u.len()];
            for (j, &known) in k.iter().enumerate() {
                if let Err(e) = inst.directional_derivative(u, &[known], &[1.0], &mut column) {
                    // The message of the whole call names the known by its index in `knowns`.
                    let zeros = vec![0.0; k.len()];
                    let whole = inst.directional_derivative(u, k, &zeros, &mut column);
                    return Err(whole
                        .err()
                        .unwrap_or(e)
                        .replacen(legal_dd_name(), f.name, 1));
                }
                out[j] = column.iter().zip(s).map(|(d, w)| d * w).sum();
            }
            Ok(fmi2OK)
        },
    )
}

/// The name the engine gives a directional derivative of an FMI 3.0 instance.
fn legal_dd_name() -> &'static str {
    crate::legal::fmi3GetDirectionalDerivative.name
}

/// fmi3UpdateDiscreteStates: no discrete states, no time events; the only news an event brings
/// is that the robot fell (terminateSimulation).
///
/// # Safety
/// FMI 3.0 pointer rules: the six out-parameters valid for writing.
#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states<M: ModelExchange>(
    f: &'static Function,
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut f64,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| {
            let flags = [
                discrete_states_need_update,
                terminate_simulation,
                nominals_changed,
                values_changed,
                next_event_time_defined,
            ];
            if flags.iter().any(|p| p.is_null()) || next_event_time.is_null() {
                return Err(format!("{}: an out-parameter is NULL", f.name));
            }
            let stop = inst.check_stop(f.name);
            // SAFETY: all non-NULL; FMI 3.0: they point to the importer's variables.
            unsafe {
                for p in flags {
                    p.write(fmi3False);
                }
                terminate_simulation.write(stop.terminate.into());
                next_event_time.write(0.0);
            }
            Ok(fmi2OK)
        },
    )
}

/// fmi3CompletedIntegratorStep: the FMI 2.0 shim, its flags as C `bool`.
///
/// # Safety
/// FMI 3.0 pointer rules: both flags valid for writing.
pub unsafe fn completed_integrator_step<M: ModelExchange>(
    f: &'static Function,
    c: fmi3Instance,
    no_set_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi2Status {
    let (mut enter, mut terminate) = (0 as c_int, 0 as c_int);
    let or_null = |p: *mut fmi3Boolean, v: &mut c_int| {
        if p.is_null() {
            std::ptr::null_mut()
        } else {
            v as *mut c_int
        }
    };
    let (e, t) = (
        or_null(enter_event_mode, &mut enter),
        or_null(terminate_simulation, &mut terminate),
    );
    // SAFETY: forwarded; `e` and `t` are NULL or point to the locals.
    let status =
        unsafe { crate::shims::completed_integrator_step::<M>(f, c, no_set_prior.into(), e, t) };
    if status == fmi2OK {
        // SAFETY: non-NULL (else the shim refused); FMI 3.0: the importer's flags.
        unsafe {
            enter_event_mode.write((enter != 0).into());
            terminate_simulation.write((terminate != 0).into());
        }
    }
    status
}

/// fmi3GetNumberOfContinuousStates and fmi3GetNumberOfEventIndicators.
///
/// # Safety
/// FMI 3.0 pointer rules: `n` valid for writing.
pub unsafe fn get_number<M: ModelExchange>(
    f: &'static Function,
    c: fmi3Instance,
    n: *mut usize,
    count: fn(&Description<M>) -> usize,
) -> fmi2Status {
    guarded::<M>(
        c,
        f,
        |_| String::new(),
        |inst| {
            if n.is_null() {
                return Err(format!("{}: the count's pointer is NULL", f.name));
            }
            // SAFETY: non-NULL; FMI 3.0: the importer's size_t.
            unsafe { n.write(count(inst.description)) };
            Ok(fmi2OK)
        },
    )
}

pub fn continuous_states<M>(d: &Description<M>) -> usize {
    d.structure.states.len()
}

pub fn event_indicators<M>(d: &Description<M>) -> usize {
    d.event_indicators
}
