//! Every FMI 2.0 function (common, Model Exchange and co-simulation), written once: their names (in the order of the
//! standard's header fmi2Functions.h), their C signatures (fmi2FunctionTypes.h) and the field of
//! [`Fns`] each resolves into all come from the one list below.

use std::ffi::{c_char, c_int, c_void};

use fmi_export::abi::{fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2FMUstate};

use crate::library::Library;

type C = fmi2Component;
type Vr = *const u32;

macro_rules! fmi2_functions {
    ($($field:ident = $name:ident ( $($arg:ty),* ) $(-> $ret:ty)?;)*) => {
        /// The names of every FMI 2.0 function (common, Model Exchange, co-simulation), in the
        /// order of the standard's header fmi2Functions.h.
        pub const FMI2_FUNCTIONS: &[&str] = &[$(stringify!($name)),*];

        /// Every function of [`FMI2_FUNCTIONS`], resolved.
        pub(crate) struct Fns {
            $(pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl Fns {
            pub(crate) fn resolve(lib: &Library) -> Result<Self, String> {
                Ok(Self {
                    $($field: {
                        let p = lib
                            .symbol(stringify!($name))
                            .ok_or(concat!("missing ", stringify!($name)))?;
                        // SAFETY: the symbol is the fmi2 function of that name, whose C signature
                        // (fmi2FunctionTypes.h) the field's type spells.
                        unsafe { fn_pointer(p) }
                    },)*
                })
            }
        }
    };
}

fmi2_functions! {
    get_types_platform = fmi2GetTypesPlatform() -> *const c_char;
    get_version = fmi2GetVersion() -> *const c_char;
    set_debug_logging = fmi2SetDebugLogging(C, c_int, usize, *const *const c_char) -> c_int;
    instantiate = fmi2Instantiate(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const fmi2CallbackFunctions,
        c_int,
        c_int
    ) -> C;
    free_instance = fmi2FreeInstance(C);
    setup_experiment = fmi2SetupExperiment(C, c_int, f64, f64, c_int, f64) -> c_int;
    enter_initialization_mode = fmi2EnterInitializationMode(C) -> c_int;
    exit_initialization_mode = fmi2ExitInitializationMode(C) -> c_int;
    terminate = fmi2Terminate(C) -> c_int;
    reset = fmi2Reset(C) -> c_int;
    get_real = fmi2GetReal(C, Vr, usize, *mut f64) -> c_int;
    get_integer = fmi2GetInteger(C, Vr, usize, *mut c_int) -> c_int;
    get_boolean = fmi2GetBoolean(C, Vr, usize, *mut c_int) -> c_int;
    get_string = fmi2GetString(C, Vr, usize, *mut *const c_char) -> c_int;
    set_real = fmi2SetReal(C, Vr, usize, *const f64) -> c_int;
    set_integer = fmi2SetInteger(C, Vr, usize, *const c_int) -> c_int;
    set_boolean = fmi2SetBoolean(C, Vr, usize, *const c_int) -> c_int;
    set_string = fmi2SetString(C, Vr, usize, *const *const c_char) -> c_int;
    get_fmu_state = fmi2GetFMUstate(C, *mut fmi2FMUstate) -> c_int;
    set_fmu_state = fmi2SetFMUstate(C, fmi2FMUstate) -> c_int;
    free_fmu_state = fmi2FreeFMUstate(C, *mut fmi2FMUstate) -> c_int;
    serialized_fmu_state_size = fmi2SerializedFMUstateSize(C, fmi2FMUstate, *mut usize) -> c_int;
    serialize_fmu_state = fmi2SerializeFMUstate(C, fmi2FMUstate, *mut c_char, usize) -> c_int;
    deserialize_fmu_state =
        fmi2DeSerializeFMUstate(C, *const c_char, usize, *mut fmi2FMUstate) -> c_int;
    get_directional_derivative =
        fmi2GetDirectionalDerivative(C, Vr, usize, Vr, usize, *const f64, *mut f64) -> c_int;
    enter_event_mode = fmi2EnterEventMode(C) -> c_int;
    new_discrete_states = fmi2NewDiscreteStates(C, *mut fmi2EventInfo) -> c_int;
    enter_continuous_time_mode = fmi2EnterContinuousTimeMode(C) -> c_int;
    completed_integrator_step =
        fmi2CompletedIntegratorStep(C, c_int, *mut c_int, *mut c_int) -> c_int;
    set_time = fmi2SetTime(C, f64) -> c_int;
    set_continuous_states = fmi2SetContinuousStates(C, *const f64, usize) -> c_int;
    get_derivatives = fmi2GetDerivatives(C, *mut f64, usize) -> c_int;
    get_event_indicators = fmi2GetEventIndicators(C, *mut f64, usize) -> c_int;
    get_continuous_states = fmi2GetContinuousStates(C, *mut f64, usize) -> c_int;
    get_nominals_of_continuous_states =
        fmi2GetNominalsOfContinuousStates(C, *mut f64, usize) -> c_int;
    set_real_input_derivatives =
        fmi2SetRealInputDerivatives(C, Vr, usize, *const c_int, *const f64) -> c_int;
    get_real_output_derivatives =
        fmi2GetRealOutputDerivatives(C, Vr, usize, *const c_int, *mut f64) -> c_int;
    do_step = fmi2DoStep(C, f64, f64, c_int) -> c_int;
    cancel_step = fmi2CancelStep(C) -> c_int;
    get_status = fmi2GetStatus(C, c_int, *mut c_int) -> c_int;
    get_real_status = fmi2GetRealStatus(C, c_int, *mut f64) -> c_int;
    get_integer_status = fmi2GetIntegerStatus(C, c_int, *mut c_int) -> c_int;
    get_boolean_status = fmi2GetBooleanStatus(C, c_int, *mut c_int) -> c_int;
    get_string_status = fmi2GetStringStatus(C, c_int, *mut *const c_char) -> c_int;
}

/// Reinterprets a symbol address as a function pointer of type `F`.
///
/// # Safety
/// `F` must be an `extern "C"` fn pointer type matching the symbol's real signature.
unsafe fn fn_pointer<F: Copy>(p: *mut c_void) -> F {
    assert_eq!(std::mem::size_of::<F>(), std::mem::size_of::<*mut c_void>());
    // SAFETY: same size (asserted); the caller vouches for the signature.
    unsafe { std::mem::transmute_copy(&p) }
}
