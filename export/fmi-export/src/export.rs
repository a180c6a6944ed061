//! `export_fmu!(ModelType)`: every fmi2 function of both interfaces under its plain name, each a
//! one-line forward to [`crate::shims`], and every fmi3 function (`export3.rs`) in the same
//! library; plus two symbols that return the library's own
//! modelDescription.xml and documentation page, `unicycle_fmu_model_description` and
//! `unicycle_fmu_documentation`. `fmu-loader` loads only libraries that export the first (the mark
//! of this project's runtime) and gives the conformance tests the XML the library reports about
//! itself. The packer does not read them: it runs the crate's `*-describe` program.

/// Exports the FMI 2.0 and FMI 3.0 APIs, Model Exchange and co-simulation, of `$model` (a type
/// implementing [`crate::ModelExchange`] and so [`crate::CoSimulation`]).
/// Use it once, at the root of a cdylib crate.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__export_fmi3!($model);

        static __FMU_DESCRIPTION: ::std::sync::OnceLock<$crate::Description<$model>> =
            ::std::sync::OnceLock::new();
        static __FMU_XML: ::std::sync::OnceLock<::std::ffi::CString> = ::std::sync::OnceLock::new();
        static __FMU_HTML: ::std::sync::OnceLock<::std::ffi::CString> =
            ::std::sync::OnceLock::new();

        /// The description of this library's model, built once.
        pub fn fmu_description() -> &'static $crate::Description<$model> {
            __FMU_DESCRIPTION.get_or_init(<$model as $crate::CoSimulation>::description)
        }

        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_exports {
            use super::*;
            use ::std::ffi::{c_char, c_int};
            use $crate::abi::*;
            use $crate::shims as s;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn unicycle_fmu_model_description() -> *const c_char {
                __FMU_XML
                    .get_or_init(|| {
                        ::std::ffi::CString::new(fmu_description().xml()).unwrap_or_default()
                    })
                    .as_ptr()
            }
            #[no_mangle]
            pub extern "C" fn unicycle_fmu_documentation() -> *const c_char {
                __FMU_HTML
                    .get_or_init(|| {
                        ::std::ffi::CString::new($crate::documentation_html(fmu_description()))
                            .unwrap_or_default()
                    })
                    .as_ptr()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                s::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                s::get_version()
            }
            $crate::__fmi2_forward! {
                fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: usize, cats: *const fmi2String)
                    => set_debug_logging;
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: c_int,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                s::instantiate::<M>(fmu_description, name, ty, guid, res, f, visible, logging)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                s::free_instance::<M>(&$crate::legal::fmi2FreeInstance, c)
            }
            $crate::__fmi2_forward! {
                fmi2SetupExperiment(
                    c: fmi2Component,
                    tol_defined: fmi2Boolean,
                    tol: fmi2Real,
                    start: fmi2Real,
                    stop_defined: fmi2Boolean,
                    stop: fmi2Real
                ) => setup_experiment;
                fmi2EnterInitializationMode(c: fmi2Component) => enter_initialization_mode;
                fmi2ExitInitializationMode(c: fmi2Component) => exit_initialization_mode;
                fmi2Terminate(c: fmi2Component) => terminate;
                fmi2Reset(c: fmi2Component) => reset;
            }
            $crate::__fmi2_values! {
                fmi2GetReal, fmi2SetReal: fmi2Real => get_real, set_real;
                fmi2GetInteger, fmi2SetInteger: fmi2Integer => get_integer, set_integer;
                fmi2GetBoolean, fmi2SetBoolean: fmi2Boolean => get_boolean, set_boolean;
                fmi2GetString, fmi2SetString: fmi2String => get_string, set_string;
            }
            $crate::__fmi2_forward! {
                fmi2GetFMUstate(c: fmi2Component, st: *mut fmi2FMUstate) => get_fmu_state;
                fmi2SetFMUstate(c: fmi2Component, st: fmi2FMUstate) => set_fmu_state;
                fmi2FreeFMUstate(c: fmi2Component, st: *mut fmi2FMUstate) => free_fmu_state;
                fmi2SerializedFMUstateSize(c: fmi2Component, st: fmi2FMUstate, size: *mut usize)
                    => serialized_fmu_state_size;
                fmi2SerializeFMUstate(
                    c: fmi2Component,
                    st: fmi2FMUstate,
                    buf: *mut fmi2Byte,
                    size: usize
                ) => serialize_fmu_state;
                fmi2DeSerializeFMUstate(
                    c: fmi2Component,
                    buf: *const fmi2Byte,
                    size: usize,
                    st: *mut fmi2FMUstate
                ) => deserialize_fmu_state;
                fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_set_prior: fmi2Boolean)
                    => do_step;
                fmi2GetRealStatus(c: fmi2Component, kind: c_int, v: *mut fmi2Real)
                    => get_real_status;
                fmi2GetBooleanStatus(c: fmi2Component, kind: c_int, v: *mut fmi2Boolean)
                    => get_boolean_status;
                fmi2GetDirectionalDerivative(
                    c: fmi2Component,
                    unknowns: *const fmi2ValueReference,
                    n_unknowns: usize,
                    knowns: *const fmi2ValueReference,
                    n_knowns: usize,
                    dv_known: *const fmi2Real,
                    dv_unknown: *mut fmi2Real
                ) => get_directional_derivative;
                // Model Exchange.
                fmi2EnterEventMode(c: fmi2Component) => enter_event_mode;
                fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo)
                    => new_discrete_states;
                fmi2EnterContinuousTimeMode(c: fmi2Component) => enter_continuous_time_mode;
                fmi2CompletedIntegratorStep(
                    c: fmi2Component,
                    no_set_prior: fmi2Boolean,
                    enter_event_mode: *mut fmi2Boolean,
                    terminate_simulation: *mut fmi2Boolean
                ) => completed_integrator_step;
                fmi2SetTime(c: fmi2Component, t: fmi2Real) => set_time;
                fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize)
                    => set_continuous_states;
                fmi2GetDerivatives(c: fmi2Component, dx: *mut fmi2Real, nx: usize)
                    => get_derivatives;
                fmi2GetEventIndicators(c: fmi2Component, z: *mut fmi2Real, ni: usize)
                    => get_event_indicators;
                fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize)
                    => get_continuous_states;
                fmi2GetNominalsOfContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize)
                    => get_nominals_of_continuous_states;
            }
            // The functions of capabilities the model description declares absent: refused,
            // with the capability flag that says so.
            $crate::__fmi2_unsupported! {
                fmi2SetRealInputDerivatives(
                    _vr: *const fmi2ValueReference,
                    _n: usize,
                    _order: *const fmi2Integer,
                    _v: *const fmi2Real
                ): "canInterpolateInputs is false";
                fmi2GetRealOutputDerivatives(
                    _vr: *const fmi2ValueReference,
                    _n: usize,
                    _order: *const fmi2Integer,
                    _v: *mut fmi2Real
                ): "maxOutputDerivativeOrder is 0";
                fmi2CancelStep(): "no asynchronous step is pending (canRunAsynchronuously is false)";
            }
            // The status kinds no model of this runtime answers (fmi2Discard, with the reason).
            $crate::__fmi2_no_status! {
                fmi2GetStatus: c_int;
                fmi2GetIntegerStatus: fmi2Integer;
                fmi2GetStringStatus: fmi2String;
            }
        }
    };
}

/// Exported functions of [`export_fmi2!`] and [`export_fmi3!`] that return the status and pass
/// their row of the state table (`legal::$name`) and all their arguments on to the shim
/// `s::$shim::<M>`, in one place.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_forward {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?) => $shim:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> fmi2Status {
                s::$shim::<M>(&$crate::legal::$name, $($arg),*)
            }
        )*
    };
}

/// fmi2Get<Type> and fmi2Set<Type> of each type of [`export_fmi2!`]: the same four parameters,
/// the value array `*mut` for the getter and `*const` for the setter.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_values {
    ($($get:ident, $set:ident: $c:ty => $get_shim:ident, $set_shim:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $get(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut $c,
            ) -> fmi2Status {
                s::$get_shim::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn $set(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const $c,
            ) -> fmi2Status {
                s::$set_shim::<M>(c, vr, n, v)
            }
        )*
    };
}

/// Exported functions of [`export_fmi2!`] for a capability the model lacks: fmi2Error with
/// `$why`, the model description's flag that says so (the other arguments are not read).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_unsupported {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?): $why:literal;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(c: fmi2Component, $($arg: $ty),*) -> fmi2Status {
                s::unsupported::<M>(c, &$crate::legal::$name, $why)
            }
        )*
    };
}

/// fmi2Get<Type>Status of [`export_fmi2!`] for the types whose status kinds no model answers.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_no_status {
    ($($name:ident: $c:ty;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(c: fmi2Component, kind: c_int, v: *mut $c) -> fmi2Status {
                s::no_status::<M, _>(c, &$crate::legal::$name, kind, v)
            }
        )*
    };
}
