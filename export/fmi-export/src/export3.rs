//! `__export_fmi3!(ModelType)`: every function of fmi3Functions.h under its plain name, next to
//! the fmi2 ones in the same library (expanded by [`crate::export_fmu!`]), each a one-line forward
//! to the shims (`fmi3_shims.rs`, or the fmi2 shim with the fmi3 function's row of the state
//! table). The functions of capabilities the model description declares absent answer fmi3Error
//! with the flag that says so; fmpy refuses a library that lacks any of them.

/// The FMI 3.0 functions of `$model`; expects `fmu_description()` of [`crate::export_fmu!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod fmi3_exports {
            use super::*;
            use ::std::ffi::c_char;
            use $crate::abi::fmi2Status;
            use $crate::abi3::*;
            use $crate::fmi3_shims as s3;
            use $crate::shims as s;
            type M = $model;

            fn common(
                instance_name: fmi3String,
                token: fmi3String,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> s3::Common {
                s3::Common {
                    instance_name,
                    token,
                    logging_on,
                    environment,
                    log_message,
                }
            }

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                s3::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> fmi2Status {
                s::set_debug_logging::<M>(&$crate::legal::fmi3SetDebugLogging, c, on.into(), n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                s3::instantiate_model_exchange::<M>(
                    fmu_description,
                    common(name, token, logging_on, env, log_message),
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                _required: *const fmi3ValueReference,
                _n_required: usize,
                env: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                s3::instantiate_co_simulation::<M>(
                    fmu_description,
                    common(name, token, logging_on, env, log_message),
                    event_mode_used,
                    early_return_allowed,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                s3::instantiate_scheduled_execution(common(name, token, logging_on, env, log_message))
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                s::free_instance::<M>(&$crate::legal::fmi3FreeInstance, c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tol_defined: fmi3Boolean,
                tol: f64,
                start: f64,
                stop_defined: fmi3Boolean,
                stop: f64,
            ) -> fmi2Status {
                s3::enter_initialization_mode::<M>(
                    &$crate::legal::fmi3EnterInitializationMode,
                    c,
                    tol_defined,
                    tol,
                    start,
                    stop_defined,
                    stop,
                )
            }
            // The functions FMI 2.0 has with the same arguments: the fmi2 shim, this row.
            $crate::__fmi2_forward! {
                fmi3ExitInitializationMode(c: fmi3Instance) => exit_initialization_mode;
                fmi3EnterEventMode(c: fmi3Instance) => enter_event_mode;
                fmi3Terminate(c: fmi3Instance) => terminate;
                fmi3Reset(c: fmi3Instance) => reset;
                fmi3GetFMUState(c: fmi3Instance, st: *mut fmi3FMUState) => get_fmu_state;
                fmi3SetFMUState(c: fmi3Instance, st: fmi3FMUState) => set_fmu_state;
                fmi3FreeFMUState(c: fmi3Instance, st: *mut fmi3FMUState) => free_fmu_state;
                fmi3SerializedFMUStateSize(c: fmi3Instance, st: fmi3FMUState, size: *mut usize)
                    => serialized_fmu_state_size;
                fmi3EnterContinuousTimeMode(c: fmi3Instance) => enter_continuous_time_mode;
                fmi3SetTime(c: fmi3Instance, t: f64) => set_time;
                fmi3SetContinuousStates(c: fmi3Instance, x: *const f64, nx: usize)
                    => set_continuous_states;
                fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut f64, nx: usize)
                    => get_derivatives;
                fmi3GetEventIndicators(c: fmi3Instance, z: *mut f64, ni: usize)
                    => get_event_indicators;
                fmi3GetContinuousStates(c: fmi3Instance, x: *mut f64, nx: usize)
                    => get_continuous_states;
                fmi3GetNominalsOfContinuousStates(c: fmi3Instance, x: *mut f64, nx: usize)
                    => get_nominals_of_continuous_states;
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                st: fmi3FMUState,
                buf: *mut fmi3Byte,
                size: usize,
            ) -> fmi2Status {
                s::serialize_fmu_state::<M>(&$crate::legal::fmi3SerializeFMUState, c, st, buf.cast(), size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                buf: *const fmi3Byte,
                size: usize,
                st: *mut fmi3FMUState,
            ) -> fmi2Status {
                s::deserialize_fmu_state::<M>(&$crate::legal::fmi3DeserializeFMUState, c, buf.cast(), size, st)
            }
            // FMI 3.0's own: the fmi3 shim, this row.
            $crate::__fmi3_forward! {
                fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut f64, nv: usize)
                    => get_float64;
                fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const f64, nv: usize)
                    => set_float64;
                fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut i32, nv: usize)
                    => get_int32;
                fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const i32, nv: usize)
                    => set_int32;
                fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *mut fmi3Boolean, nv: usize)
                    => get_boolean;
                fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, v: *const fmi3Boolean, nv: usize)
                    => set_boolean;
                fmi3DoStep(
                    c: fmi3Instance,
                    t: f64,
                    h: f64,
                    no_set_prior: fmi3Boolean,
                    event_handling_needed: *mut fmi3Boolean,
                    terminate_simulation: *mut fmi3Boolean,
                    early_return: *mut fmi3Boolean,
                    last_successful_time: *mut f64
                ) => do_step;
                fmi3GetDirectionalDerivative(
                    c: fmi3Instance,
                    unknowns: *const fmi3ValueReference,
                    n_unknowns: usize,
                    knowns: *const fmi3ValueReference,
                    n_knowns: usize,
                    seed: *const f64,
                    n_seed: usize,
                    sensitivity: *mut f64,
                    n_sensitivity: usize
                ) => get_directional_derivative;
                fmi3GetAdjointDerivative(
                    c: fmi3Instance,
                    unknowns: *const fmi3ValueReference,
                    n_unknowns: usize,
                    knowns: *const fmi3ValueReference,
                    n_knowns: usize,
                    seed: *const f64,
                    n_seed: usize,
                    sensitivity: *mut f64,
                    n_sensitivity: usize
                ) => get_adjoint_derivative;
                fmi3UpdateDiscreteStates(
                    c: fmi3Instance,
                    discrete_states_need_update: *mut fmi3Boolean,
                    terminate_simulation: *mut fmi3Boolean,
                    nominals_changed: *mut fmi3Boolean,
                    values_changed: *mut fmi3Boolean,
                    next_event_time_defined: *mut fmi3Boolean,
                    next_event_time: *mut f64
                ) => update_discrete_states;
                fmi3CompletedIntegratorStep(
                    c: fmi3Instance,
                    no_set_prior: fmi3Boolean,
                    enter_event_mode: *mut fmi3Boolean,
                    terminate_simulation: *mut fmi3Boolean
                ) => completed_integrator_step;
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                n: *mut usize,
            ) -> fmi2Status {
                s3::get_number::<M>(
                    &$crate::legal::fmi3GetNumberOfEventIndicators,
                    c,
                    n,
                    s3::event_indicators,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                n: *mut usize,
            ) -> fmi2Status {
                s3::get_number::<M>(
                    &$crate::legal::fmi3GetNumberOfContinuousStates,
                    c,
                    n,
                    s3::continuous_states,
                )
            }
            // Types these FMUs declare no variable of: refused by name for any value reference.
            $crate::__fmi3_other_types! {
                fmi3GetFloat32(v: *mut f32, nv: usize);
                fmi3GetInt8(v: *mut i8, nv: usize);
                fmi3GetUInt8(v: *mut u8, nv: usize);
                fmi3GetInt16(v: *mut i16, nv: usize);
                fmi3GetUInt16(v: *mut u16, nv: usize);
                fmi3GetUInt32(v: *mut u32, nv: usize);
                fmi3GetInt64(v: *mut i64, nv: usize);
                fmi3GetUInt64(v: *mut u64, nv: usize);
                fmi3GetString(v: *mut fmi3String, nv: usize);
                fmi3GetBinary(sizes: *mut usize, v: *mut *const u8, nv: usize);
                fmi3GetClock(v: *mut fmi3Boolean);
                fmi3SetFloat32(v: *const f32, nv: usize);
                fmi3SetInt8(v: *const i8, nv: usize);
                fmi3SetUInt8(v: *const u8, nv: usize);
                fmi3SetInt16(v: *const i16, nv: usize);
                fmi3SetUInt16(v: *const u16, nv: usize);
                fmi3SetUInt32(v: *const u32, nv: usize);
                fmi3SetInt64(v: *const i64, nv: usize);
                fmi3SetUInt64(v: *const u64, nv: usize);
                fmi3SetString(v: *const fmi3String, nv: usize);
                fmi3SetBinary(sizes: *const usize, v: *const *const u8, nv: usize);
                fmi3SetClock(v: *const fmi3Boolean);
            }
            // Capabilities the model description declares absent.
            $crate::__fmi3_unsupported! {
                fmi3GetNumberOfVariableDependencies(_vr: fmi3ValueReference, _n: *mut usize):
                    "per-element dependencies are not offered (providesPerElementDependencies is false; modelDescription.xml's ModelStructure lists them)";
                fmi3GetVariableDependencies(
                    _dependent: fmi3ValueReference,
                    _element_of_dependent: *mut usize,
                    _independents: *mut fmi3ValueReference,
                    _element_of_independents: *mut usize,
                    _kinds: *mut fmi3DependencyKind,
                    _n: usize
                ): "per-element dependencies are not offered (providesPerElementDependencies is false; modelDescription.xml's ModelStructure lists them)";
                fmi3EnterConfigurationMode(): "there is no structural parameter (no configuration mode)";
                fmi3ExitConfigurationMode(): "there is no structural parameter (no configuration mode)";
                fmi3GetIntervalDecimal(_vr: *const fmi3ValueReference, _n: usize, _i: *mut f64, _q: *mut fmi3IntervalQualifier): "there are no clocks";
                fmi3GetIntervalFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *mut u64, _r: *mut u64, _q: *mut fmi3IntervalQualifier): "there are no clocks";
                fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _s: *mut f64): "there are no clocks";
                fmi3GetShiftFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *mut u64, _r: *mut u64): "there are no clocks";
                fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference, _n: usize, _i: *const f64): "there are no clocks";
                fmi3SetIntervalFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *const u64, _r: *const u64): "there are no clocks";
                fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _s: *const f64): "there are no clocks";
                fmi3SetShiftFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *const u64, _r: *const u64): "there are no clocks";
                fmi3EvaluateDiscreteStates(): "there are no discrete states (and no event mode in co-simulation)";
                fmi3EnterStepMode(): "hasEventMode is false: co-simulation is in Step Mode after fmi3ExitInitializationMode";
                fmi3GetOutputDerivatives(_vr: *const fmi3ValueReference, _n: usize, _orders: *const i32, _v: *mut f64, _nv: usize): "maxOutputDerivativeOrder is 0";
                fmi3ActivateModelPartition(_clock: fmi3ValueReference, _t: f64): "scheduled execution is not offered";
            }
        }
    };
}

/// Exported fmi3 functions that pass their row and all their arguments to `s3::$shim::<M>`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_forward {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?) => $shim:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> fmi2Status {
                s3::$shim::<M>(&$crate::legal::$name, $($arg),*)
            }
        )*
    };
}

/// fmi3Get/Set of the types without variables: the value references are checked, the values
/// never read.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_other_types {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?);)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                $(_: $ty),*
            ) -> fmi2Status {
                s3::other_type::<M>(&$crate::legal::$name, c, vr, nvr)
            }
        )*
    };
}

/// Exported fmi3 functions of capabilities these FMUs lack: fmi3Error with `$why`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unsupported {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?): $why:literal;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(c: fmi3Instance, $($arg: $ty),*) -> fmi2Status {
                s::unsupported::<M>(c, &$crate::legal::$name, $why)
            }
        )*
    };
}
