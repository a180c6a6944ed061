//! The Model Exchange functions of an [`Instance`] (fmi2SetTime, the states, derivatives and
//! event indicators, the event and continuous-time modes) and fmi2GetDirectionalDerivative with
//! NULL arrays. The `*_raw` variants pass NULL arrays with any count on purpose (the runtime must
//! refuse them), but never an array shorter than the count they announce.

use std::ffi::c_int;

use fmi_export::abi::fmi2EventInfo;

use crate::args::{check_len, check_len_mut, opt_mut_ptr, opt_ptr};
use crate::instance::Instance;
use crate::status::Status;

/// What fmi2NewDiscreteStates reports, as Rust values (a flag is true for any non-zero value).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    /// nextEventTime, when nextEventTimeDefined.
    pub next_event_time: Option<f64>,
}

/// What fmi2CompletedIntegratorStep reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepEnd {
    pub enter_event_mode: bool,
    pub terminate_simulation: bool,
}

/// A getter of one array (`out` None = NULL, checked against `n`).
macro_rules! array_getter {
    ($($(#[$doc:meta])* $name:ident, $raw:ident: $fmi:ident;)*) => {
        $(
            $(#[$doc])*
            pub fn $name(&self, out: &mut [f64]) -> Status {
                let n = out.len();
                self.$raw(Some(out), n)
            }

            /// `out` None = NULL.
            pub fn $raw(&self, out: Option<&mut [f64]>, n: usize) -> Status {
                check_len_mut(&out, n, "values");
                call!(self.$fmi(opt_mut_ptr(out), n))
            }
        )*
    };
}

impl Instance {
    pub fn set_time(&self, t: f64) -> Status {
        call!(self.set_time(t))
    }

    pub fn enter_event_mode(&self) -> Status {
        call!(self.enter_event_mode())
    }

    pub fn enter_continuous_time_mode(&self) -> Status {
        call!(self.enter_continuous_time_mode())
    }

    /// fmi2NewDiscreteStates into a struct whose fields start at values no FMU sets (2), so that
    /// a field left unwritten shows; the flags come back as "not 0".
    pub fn new_discrete_states(&self) -> (Status, EventInfo) {
        let mut raw = fmi2EventInfo {
            newDiscreteStatesNeeded: 2,
            terminateSimulation: 2,
            nominalsOfContinuousStatesChanged: 2,
            valuesOfContinuousStatesChanged: 2,
            nextEventTimeDefined: 2,
            nextEventTime: f64::NAN,
        };
        let s = call!(self.new_discrete_states(&mut raw));
        let info = EventInfo {
            new_discrete_states_needed: raw.newDiscreteStatesNeeded != 0,
            terminate_simulation: raw.terminateSimulation != 0,
            nominals_of_continuous_states_changed: raw.nominalsOfContinuousStatesChanged != 0,
            values_of_continuous_states_changed: raw.valuesOfContinuousStatesChanged != 0,
            next_event_time: (raw.nextEventTimeDefined != 0).then_some(raw.nextEventTime),
        };
        (s, info)
    }

    /// fmi2NewDiscreteStates with a NULL fmi2EventInfo*.
    pub fn new_discrete_states_null(&self) -> Status {
        call!(self.new_discrete_states(std::ptr::null_mut()))
    }

    pub fn completed_integrator_step(&self, no_set_fmu_state_prior: bool) -> (Status, StepEnd) {
        let (mut enter, mut terminate): (c_int, c_int) = (2, 2);
        let s = call!(self.completed_integrator_step(
            c_int::from(no_set_fmu_state_prior),
            &mut enter,
            &mut terminate
        ));
        let end = StepEnd {
            enter_event_mode: enter != 0,
            terminate_simulation: terminate != 0,
        };
        (s, end)
    }

    /// fmi2CompletedIntegratorStep with NULL for each flag whose `*_null` is true.
    pub fn completed_integrator_step_null(&self, enter_null: bool, terminate_null: bool) -> Status {
        let (mut enter, mut terminate): (c_int, c_int) = (0, 0);
        let e: *mut c_int = if enter_null {
            std::ptr::null_mut()
        } else {
            &mut enter
        };
        let t: *mut c_int = if terminate_null {
            std::ptr::null_mut()
        } else {
            &mut terminate
        };
        call!(self.completed_integrator_step(c_int::from(true), e, t))
    }

    pub fn set_continuous_states(&self, x: &[f64]) -> Status {
        self.set_continuous_states_raw(Some(x), x.len())
    }

    /// `x` None = NULL.
    pub fn set_continuous_states_raw(&self, x: Option<&[f64]>, nx: usize) -> Status {
        check_len(&x, nx, "x");
        call!(self.set_continuous_states(opt_ptr(x), nx))
    }

    array_getter! {
        get_derivatives, get_derivatives_raw: get_derivatives;
        get_event_indicators, get_event_indicators_raw: get_event_indicators;
        get_continuous_states, get_continuous_states_raw: get_continuous_states;
        get_nominals_of_continuous_states, get_nominals_of_continuous_states_raw:
            get_nominals_of_continuous_states;
    }

    /// fmi2GetDirectionalDerivative with each array None = NULL, checked against its count.
    pub fn get_directional_derivative_raw(
        &self,
        unknowns: Option<&[u32]>,
        n_unknown: usize,
        knowns: Option<&[u32]>,
        n_known: usize,
        dv_known: Option<&[f64]>,
        dv_unknown: Option<&mut [f64]>,
    ) -> Status {
        check_len(&unknowns, n_unknown, "vUnknown_ref");
        check_len(&knowns, n_known, "vKnown_ref");
        check_len(&dv_known, n_known, "dvKnown");
        check_len_mut(&dv_unknown, n_unknown, "dvUnknown");
        call!(self.get_directional_derivative(
            opt_ptr(unknowns),
            n_unknown,
            opt_ptr(knowns),
            n_known,
            opt_ptr(dv_known),
            opt_mut_ptr(dv_unknown)
        ))
    }
}
