//! The FMI 3.0 C types the runtime's fmi3 functions take (fmi3PlatformTypes.h,
//! fmi3FunctionTypes.h), written by hand like FMI 2.0's (`abi.rs`). fmi3Boolean is C's `bool`:
//! it is read as a byte, so a value other than 0 or 1 from the importer is not UB (any value
//! other than 0 is true). fmi3Status has FMI 2.0's numbering, so the shims' fmi2Status is
//! returned as it is.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float64 = f64;
pub type fmi3Int32 = i32;
/// C `bool`, read as its byte.
pub type fmi3Boolean = u8;
pub type fmi3String = *const c_char;
pub type fmi3Byte = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// fmi3Status: fmi3OK = 0, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal = 4, as FMI 2.0's.
pub use crate::abi::fmi2Status as fmi3Status;

/// fmi3LogMessageCallback(instanceEnvironment, status, category, message).
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, c_int, fmi3String, fmi3String)>;

/// fmi3IntermediateUpdateCallback: never called (no intermediate update is offered).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;

/// fmi3ClockActivationMode (only passed to functions that are refused).
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

/// fmi3DependencyKind (only passed to functions that are refused).
pub type fmi3DependencyKind = c_int;
/// fmi3IntervalQualifier (only passed to functions that are refused).
pub type fmi3IntervalQualifier = c_int;
