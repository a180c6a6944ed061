//! One FMU instance ([`Instance`]) and its FMU-state handles ([`FmuState`]), every fmi2 function
//! as a typed method.

use std::ffi::{c_char, c_int, CString};
use std::sync::Arc;

use fmi_export::abi::{fmi2CallbackFunctions, fmi2Component, fmi2FMUstate};

use crate::api::Fmi2Api;
use crate::args::{c_str, check_len, check_len_mut, opt_mut_ptr, opt_ptr};
use crate::log_sink::LogSink;
use crate::status::Status;

/// An FMU state handle of one library. Free it with [`Instance::free_fmu_state`] (a dropped
/// handle leaks the state; it is never freed twice).
pub struct FmuState {
    ptr: fmi2FMUstate,
    api: usize,
}

// SAFETY: the state is an owned heap object of the FMU, not tied to a thread.
unsafe impl Send for FmuState {}

impl FmuState {
    /// The state pointer as a number.
    pub fn address(&self) -> usize {
        self.ptr as usize
    }

    /// A handle with the state pointer `address` for the library of `owner`: a second handle to
    /// a state (to free it twice), a freed state, a state of another FMU. Sound only because the
    /// runtime recognises the states it handed out by address, without dereferencing.
    pub fn forge(address: usize, owner: &Instance) -> Self {
        Self {
            ptr: address as fmi2FMUstate,
            api: owner.api.id,
        }
    }
}

/// One FMU instance (or the NULL instance), freed with fmi2FreeInstance when dropped.
pub struct Instance {
    pub(crate) api: Arc<Fmi2Api>,
    pub(crate) c: fmi2Component,
    sink: Option<Arc<LogSink>>,
    _callbacks: Option<Box<fmi2CallbackFunctions>>,
    /// Whether dropping this handle calls fmi2FreeInstance (false for forged handles).
    owned: bool,
}

// SAFETY: FMI 2.0 allows calling an instance from any thread as long as calls do not overlap;
// `Instance` is Send but not Sync, and every method takes `&self` of a value only one thread has.
unsafe impl Send for Instance {}

macro_rules! call {
    ($self:ident . $f:ident ( $($arg:expr),* )) => {
        // SAFETY: see the module documentation: every pointer argument is NULL (deliberately,
        // checked by the runtime) or valid for the announced count.
        Status::from_raw(unsafe { ($self.api.f.$f)($self.c $(, $arg)*) })
    };
}

/// A `*_raw` getter or setter: `vr` / the value array None = NULL, each checked against `nvr`.
macro_rules! raw_accessor {
    ($(#[$doc:meta])* $name:ident: $fmi:ident, $slice:ty, $check:ident, $ptr:ident) => {
        $(#[$doc])*
        pub fn $name(&self, vr: Option<&[u32]>, nvr: usize, values: Option<$slice>) -> Status {
            check_len(&vr, nvr, "vr");
            $check(&values, nvr, "value");
            call!(self.$fmi(opt_ptr(vr), nvr, $ptr(values)))
        }
    };
}

impl Instance {
    pub(crate) fn new(
        api: Arc<Fmi2Api>,
        c: fmi2Component,
        sink: Option<Arc<LogSink>>,
        callbacks: Option<Box<fmi2CallbackFunctions>>,
        owned: bool,
    ) -> Self {
        Self {
            api,
            c,
            sink,
            _callbacks: callbacks,
            owned,
        }
    }

    /// The component pointer as a number (to forge a stale handle with
    /// [`Fmi2Api::forged_instance`]).
    pub fn address(&self) -> usize {
        self.c as usize
    }

    pub fn api(&self) -> &Arc<Fmi2Api> {
        &self.api
    }

    pub fn is_null(&self) -> bool {
        self.c.is_null()
    }

    /// The log sink given at instantiation, if any.
    pub fn log(&self) -> Option<&Arc<LogSink>> {
        self.sink.as_ref()
    }

    /// fmi2FreeInstance (also done on drop).
    pub fn free(self) {
        drop(self)
    }

    /// fmi2FreeInstance on a forged handle (see [`Fmi2Api::forged_instance`]): a component freed
    /// already, or one of another FMU. Owned handles are freed by dropping them.
    pub fn free_forged(&self) {
        assert!(!self.owned, "free_forged on an owned instance");
        // SAFETY: the runtime looks the pointer up among its live instances before using it.
        unsafe { (self.api.f.free_instance)(self.c) }
    }

    fn own(&self, state: &FmuState) {
        assert_eq!(state.api, self.api.id, "an FMU state of another library");
    }

    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let cats: Vec<Option<&str>> = categories.iter().copied().map(Some).collect();
        self.set_debug_logging_raw(on, Some(&cats), cats.len())
    }

    /// `categories` None = a NULL array; an entry None = a NULL string.
    pub fn set_debug_logging_raw(
        &self,
        on: bool,
        categories: Option<&[Option<&str>]>,
        n: usize,
    ) -> Status {
        check_len(&categories, n, "categories");
        let owned: Option<Vec<Option<CString>>> =
            categories.map(|c| c.iter().map(|s| s.map(c_str)).collect());
        let ptrs: Option<Vec<*const c_char>> = owned.as_ref().map(|v| {
            v.iter()
                .map(|s| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()))
                .collect()
        });
        call!(self.set_debug_logging(c_int::from(on), n, opt_ptr(ptrs.as_deref())))
    }

    pub fn setup_experiment(
        &self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        call!(self.setup_experiment(
            c_int::from(tolerance.is_some()),
            tolerance.unwrap_or(0.0),
            start,
            c_int::from(stop.is_some()),
            stop.unwrap_or(0.0)
        ))
    }

    pub fn enter_initialization_mode(&self) -> Status {
        call!(self.enter_initialization_mode())
    }

    pub fn exit_initialization_mode(&self) -> Status {
        call!(self.exit_initialization_mode())
    }

    pub fn terminate(&self) -> Status {
        call!(self.terminate())
    }

    pub fn reset(&self) -> Status {
        call!(self.reset())
    }

    pub fn do_step(&self, t: f64, h: f64, no_set_fmu_state_prior: bool) -> Status {
        call!(self.do_step(t, h, c_int::from(no_set_fmu_state_prior)))
    }

    pub fn cancel_step(&self) -> Status {
        call!(self.cancel_step())
    }

    // -- getters and setters ---------------------------------------------------------------

    pub fn get_real(&self, vrs: &[u32], out: &mut [f64]) -> Status {
        assert_eq!(vrs.len(), out.len());
        self.get_real_raw(Some(vrs), vrs.len(), Some(out))
    }

    /// Convenience: the values, or the status if not fmi2OK.
    pub fn reals(&self, vrs: &[u32]) -> Result<Vec<f64>, Status> {
        let mut out = vec![0.0; vrs.len()];
        match self.get_real(vrs, &mut out) {
            Status::Ok => Ok(out),
            s => Err(s),
        }
    }

    raw_accessor!(
        /// `vr` / `out` None = NULL.
        get_real_raw: get_real, &mut [f64], check_len_mut, opt_mut_ptr
    );

    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> Status {
        assert_eq!(vrs.len(), out.len());
        self.get_integer_raw(Some(vrs), vrs.len(), Some(out))
    }

    raw_accessor!(get_integer_raw: get_integer, &mut [i32], check_len_mut, opt_mut_ptr);

    pub fn get_boolean(&self, vrs: &[u32], out: &mut [bool]) -> Status {
        assert_eq!(vrs.len(), out.len());
        let mut raw = vec![0; vrs.len()];
        let s = self.get_boolean_raw(Some(vrs), vrs.len(), Some(&mut raw));
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        s
    }

    raw_accessor!(
        /// Booleans as the raw fmi2Boolean integers.
        get_boolean_raw: get_boolean, &mut [i32], check_len_mut, opt_mut_ptr
    );

    /// fmi2GetString; `out` None = a NULL value array. Strings are copied when the call succeeds.
    pub fn get_string_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        out: Option<&mut [Option<String>]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len_mut(&out, nvr, "value");
        let mut raw: Option<Vec<*const c_char>> =
            out.as_ref().map(|o| vec![std::ptr::null(); o.len()]);
        let s = call!(self.get_string(opt_ptr(vr), nvr, opt_mut_ptr(raw.as_deref_mut())));
        if let (Some(out), Some(raw), Status::Ok | Status::Warning) = (out, raw, s) {
            for (o, p) in out.iter_mut().zip(raw).take(nvr) {
                *o = Fmi2Api::text(p);
            }
        }
        s
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        self.set_real_raw(Some(vrs), vrs.len(), Some(values))
    }

    raw_accessor!(set_real_raw: set_real, &[f64], check_len, opt_ptr);

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> Status {
        assert_eq!(vrs.len(), values.len());
        self.set_integer_raw(Some(vrs), vrs.len(), Some(values))
    }

    raw_accessor!(set_integer_raw: set_integer, &[i32], check_len, opt_ptr);

    pub fn set_boolean(&self, vrs: &[u32], values: &[bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        let raw: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
        self.set_boolean_raw(Some(vrs), vrs.len(), Some(&raw))
    }

    raw_accessor!(
        /// Booleans as raw fmi2Boolean integers (any value, to test non-0/1 inputs).
        set_boolean_raw: set_boolean, &[i32], check_len, opt_ptr
    );

    pub fn set_string_raw(
        &self,
        vr: Option<&[u32]>,
        nvr: usize,
        values: Option<&[&str]>,
    ) -> Status {
        check_len(&vr, nvr, "vr");
        check_len(&values, nvr, "value");
        let owned: Option<Vec<CString>> = values.map(|v| v.iter().map(|s| c_str(s)).collect());
        let ptrs: Option<Vec<*const c_char>> = owned
            .as_ref()
            .map(|v| v.iter().map(|s| s.as_ptr()).collect());
        call!(self.set_string(opt_ptr(vr), nvr, opt_ptr(ptrs.as_deref())))
    }

    // -- FMU state -------------------------------------------------------------------------

    /// fmi2GetFMUstate: a new state when `state` is None, else overwrites the given one.
    pub fn get_fmu_state(&self, state: &mut Option<FmuState>) -> Status {
        if let Some(s) = state {
            self.own(s);
        }
        let mut ptr = state.as_ref().map_or(std::ptr::null_mut(), |s| s.ptr);
        let s = call!(self.get_fmu_state(&mut ptr));
        if !ptr.is_null() {
            *state = Some(FmuState {
                ptr,
                api: self.api.id,
            });
        }
        s
    }

    /// fmi2GetFMUstate with a NULL `FMUstate*`.
    pub fn get_fmu_state_null(&self) -> Status {
        call!(self.get_fmu_state(std::ptr::null_mut()))
    }

    pub fn set_fmu_state(&self, state: &FmuState) -> Status {
        self.own(state);
        call!(self.set_fmu_state(state.ptr))
    }

    /// fmi2SetFMUstate(NULL).
    pub fn set_fmu_state_null(&self) -> Status {
        call!(self.set_fmu_state(std::ptr::null_mut()))
    }

    /// fmi2FreeFMUstate; `state` is None afterwards when the FMU cleared the pointer. With
    /// `state` None it passes a pointer to NULL (which the standard says is ignored).
    pub fn free_fmu_state(&self, state: &mut Option<FmuState>) -> Status {
        if let Some(s) = state {
            self.own(s);
        }
        let mut ptr = state.as_ref().map_or(std::ptr::null_mut(), |s| s.ptr);
        let s = call!(self.free_fmu_state(&mut ptr));
        if ptr.is_null() {
            *state = None;
        }
        s
    }

    /// fmi2FreeFMUstate with a NULL `FMUstate*`.
    pub fn free_fmu_state_null(&self) -> Status {
        call!(self.free_fmu_state(std::ptr::null_mut()))
    }

    pub fn serialized_fmu_state_size(&self, state: &FmuState) -> (Status, usize) {
        self.own(state);
        let mut size = 0usize;
        let s = call!(self.serialized_fmu_state_size(state.ptr, &mut size));
        (s, size)
    }

    pub fn serialize_fmu_state_into(&self, state: &FmuState, buffer: &mut [u8]) -> Status {
        self.own(state);
        call!(self.serialize_fmu_state(state.ptr, buffer.as_mut_ptr().cast(), buffer.len()))
    }

    /// Size query plus serialization.
    pub fn serialize_fmu_state(&self, state: &FmuState) -> Result<Vec<u8>, Status> {
        let (s, size) = self.serialized_fmu_state_size(state);
        if s != Status::Ok {
            return Err(s);
        }
        let mut buffer = vec![0u8; size];
        match self.serialize_fmu_state_into(state, &mut buffer) {
            Status::Ok => Ok(buffer),
            s => Err(s),
        }
    }

    /// fmi2DeSerializeFMUstate into an existing state (`*FMUstate` non-NULL): the FMU must
    /// reuse or free it. `state` holds the pointer the FMU leaves there.
    pub fn deserialize_fmu_state_into(&self, bytes: &[u8], state: &mut FmuState) -> Status {
        self.own(state);
        call!(self.deserialize_fmu_state(bytes.as_ptr().cast(), bytes.len(), &mut state.ptr))
    }

    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> (Status, Option<FmuState>) {
        let mut ptr: fmi2FMUstate = std::ptr::null_mut();
        let s = call!(self.deserialize_fmu_state(bytes.as_ptr().cast(), bytes.len(), &mut ptr));
        (
            s,
            (!ptr.is_null()).then_some(FmuState {
                ptr,
                api: self.api.id,
            }),
        )
    }

    // -- directional derivatives and the unsupported features ------------------------------

    pub fn get_directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        assert_eq!(knowns.len(), dv_known.len());
        assert_eq!(unknowns.len(), dv_unknown.len());
        call!(self.get_directional_derivative(
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            dv_known.as_ptr(),
            dv_unknown.as_mut_ptr()
        ))
    }

    pub fn set_real_input_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        assert!(vrs.len() == orders.len() && vrs.len() == values.len());
        call!(self.set_real_input_derivatives(
            vrs.as_ptr(),
            vrs.len(),
            orders.as_ptr(),
            values.as_ptr()
        ))
    }

    pub fn get_real_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Status {
        assert!(vrs.len() == orders.len() && vrs.len() == values.len());
        call!(self.get_real_output_derivatives(
            vrs.as_ptr(),
            vrs.len(),
            orders.as_ptr(),
            values.as_mut_ptr()
        ))
    }

    // -- status ----------------------------------------------------------------------------

    pub fn get_status(&self, kind: i32) -> (Status, i32) {
        let mut v: c_int = -1;
        let s = call!(self.get_status(kind, &mut v));
        (s, v)
    }

    pub fn get_real_status(&self, kind: i32) -> (Status, f64) {
        let mut v = f64::NAN;
        let s = call!(self.get_real_status(kind, &mut v));
        (s, v)
    }

    /// fmi2GetRealStatus with a NULL value pointer.
    pub fn get_real_status_null(&self, kind: i32) -> Status {
        call!(self.get_real_status(kind, std::ptr::null_mut()))
    }

    pub fn get_integer_status(&self, kind: i32) -> (Status, i32) {
        let mut v: c_int = -1;
        let s = call!(self.get_integer_status(kind, &mut v));
        (s, v)
    }

    pub fn get_boolean_status(&self, kind: i32) -> (Status, i32) {
        let mut v: c_int = -1;
        let s = call!(self.get_boolean_status(kind, &mut v));
        (s, v)
    }

    /// fmi2GetBooleanStatus with a NULL value pointer.
    pub fn get_boolean_status_null(&self, kind: i32) -> Status {
        call!(self.get_boolean_status(kind, std::ptr::null_mut()))
    }

    pub fn get_string_status(&self, kind: i32) -> (Status, Option<String>) {
        let mut v: *const c_char = std::ptr::null();
        let s = call!(self.get_string_status(kind, &mut v));
        let text = if matches!(s, Status::Ok | Status::Warning) {
            Fmi2Api::text(v)
        } else {
            None
        };
        (s, text)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.owned && !self.c.is_null() {
            // SAFETY: `c` came from fmi2Instantiate of this library and is freed once.
            unsafe { (self.api.f.free_instance)(self.c) }
        }
    }
}
