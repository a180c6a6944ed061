//! A panic inside fmi2SetReal or fmi2GetReal is caught once: the call answers fmi2Error with a
//! message naming the function and the panic, the instance goes to the error state, and the
//! accessor that panicked ran exactly once (never a second time on another route), with logCalls
//! off and on.

use std::ffi::{c_void, CString};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

use fmi_export::abi::fmi2Status::{self, *};
use fmi_export::abi::*;
use fmi_export::legal;
use fmi_export::{shims, CoSimulation, Description, Logger, ModelExchange, ModelInfo, StepOutcome};
use fmu_loader::{LogRecord, LogSink};
use model_description::{Access, Var};
use serde::{Deserialize, Serialize};

static SETS: AtomicUsize = AtomicUsize::new(0);
static GETS: AtomicUsize = AtomicUsize::new(0);

/// A model whose setter of `x` panics on 13 and whose getter of `y` panics once `x` is 7.
#[derive(Clone, Default, Serialize, Deserialize)]
struct Probe {
    x: f64,
    y: f64,
}

fn set_x(p: &mut Probe, x: f64) {
    SETS.fetch_add(1, Ordering::SeqCst);
    if x == 13.0 {
        panic!("the setter of x met 13");
    }
    p.x = x;
}

fn get_y(p: &Probe) -> f64 {
    GETS.fetch_add(1, Ordering::SeqCst);
    if p.x == 7.0 {
        panic!("the getter of y after x = 7");
    }
    p.y
}

/// Co-simulation only (its description declares no Model Exchange).
impl ModelExchange for Probe {}

impl CoSimulation for Probe {
    fn description() -> Description<Self> {
        let info = ModelInfo {
            log_categories: fmi_export::LOG_CATEGORIES,
            ..ModelInfo::minimal("Probe", "accessors that panic")
        };
        let x = Access::Real {
            get: |p: &Probe| p.x,
            set: set_x,
        };
        let y = Access::Real {
            get: get_y,
            set: |p: &mut Probe, y| p.y = y,
        };
        let variables = vec![
            Var::input("x", "", "an input whose setter panics on 13", x),
            Var::output("y", "", "an output whose getter panics once x is 7", y),
        ];
        Description::new(info, variables, Probe::default()).expect("a valid declaration")
    }

    fn initialize(&mut self, _start_time: f64, _log: &Logger) -> Result<(), String> {
        Ok(())
    }

    fn do_step(&mut self, _time: f64, _step: f64, _log: &Logger) -> Result<StepOutcome, String> {
        Ok(StepOutcome::Completed)
    }
}

fn description() -> &'static Description<Probe> {
    static D: OnceLock<Description<Probe>> = OnceLock::new();
    D.get_or_init(Probe::description)
}

/// An instance in StepComplete with a recording logger, logging its calls if `log_calls`.
fn initialized(sink: &LogSink, log_calls: bool) -> fmi2Component {
    let functions = fmi2CallbackFunctions {
        logger: LogSink::callback(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink.environment() as *mut c_void,
    };
    let name = CString::new("probe").unwrap();
    let guid = CString::new(description().guid.clone()).unwrap();
    let calls = CString::new("logCalls").unwrap();
    // SAFETY: every pointer is valid for the call (the runtime copies the callbacks).
    unsafe {
        let c = shims::instantiate::<Probe>(
            description,
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        );
        assert!(!c.is_null());
        if log_calls {
            let on = [calls.as_ptr()];
            assert_eq!(
                shims::set_debug_logging::<Probe>(
                    &legal::fmi2SetDebugLogging,
                    c,
                    1,
                    1,
                    on.as_ptr()
                ),
                fmi2OK
            );
        }
        assert_eq!(
            shims::setup_experiment::<Probe>(&legal::fmi2SetupExperiment, c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(
            shims::enter_initialization_mode::<Probe>(&legal::fmi2EnterInitializationMode, c),
            fmi2OK
        );
        assert_eq!(
            shims::exit_initialization_mode::<Probe>(&legal::fmi2ExitInitializationMode, c),
            fmi2OK
        );
        c
    }
}

fn set_x_to(c: fmi2Component, x: f64) -> fmi2Status {
    // SAFETY: a live instance and arrays of one element.
    unsafe { shims::set_real::<Probe>(c, [0].as_ptr(), 1, [x].as_ptr()) }
}

fn get_y_of(c: fmi2Component) -> fmi2Status {
    let mut y = [0.0];
    // SAFETY: a live instance and arrays of one element.
    unsafe { shims::get_real::<Probe>(c, [1].as_ptr(), 1, y.as_mut_ptr()) }
}

fn errors(sink: &LogSink) -> Vec<LogRecord> {
    sink.take()
        .into_iter()
        .filter(|r| r.category != "logCalls")
        .collect()
}

/// `call` answers fmi2Error, the accessor counted by `runs` ran exactly once (its panic is not
/// answered by a second try), and one error is logged, with `message`: that record.
fn refused_after_one_run(
    call: impl FnOnce() -> fmi2Status,
    runs: &AtomicUsize,
    sink: &LogSink,
    log_calls: bool,
    accessor: &str,
    message: &str,
) -> LogRecord {
    let before = runs.load(Ordering::SeqCst);
    assert_eq!(call(), fmi2Error, "logCalls {log_calls}");
    assert_eq!(
        runs.load(Ordering::SeqCst) - before,
        1,
        "logCalls {log_calls}: the {accessor} that panicked ran again"
    );
    let log = errors(sink);
    assert_eq!(log.len(), 1, "logCalls {log_calls}: {log:?}");
    assert_eq!(log[0].message, message);
    log[0].clone()
}

#[test]
fn a_panicking_accessor_runs_once_and_the_call_answers_fmi2error_with_a_message() {
    for log_calls in [false, true] {
        let sink = LogSink::new();
        let c = initialized(&sink, log_calls);
        sink.clear();

        let record = refused_after_one_run(
            || set_x_to(c, 13.0),
            &SETS,
            &sink,
            log_calls,
            "setter",
            "fmi2SetReal: internal error: the setter of x met 13",
        );
        assert_eq!(
            (record.status, record.category.as_str()),
            (3, "logStatusError")
        );
        // The instance is in the error state: no more sets.
        assert_eq!(set_x_to(c, 1.0), fmi2Error);
        assert_eq!(
            errors(&sink)[0].message,
            "fmi2SetReal is not allowed in state Error (allowed in: [Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode])"
        );

        // SAFETY: a live instance.
        assert_eq!(
            unsafe { shims::reset::<Probe>(&legal::fmi2Reset, c) },
            fmi2OK
        );
        // SAFETY: as above.
        unsafe {
            assert_eq!(
                shims::enter_initialization_mode::<Probe>(&legal::fmi2EnterInitializationMode, c),
                fmi2OK
            );
            assert_eq!(
                shims::exit_initialization_mode::<Probe>(&legal::fmi2ExitInitializationMode, c),
                fmi2OK
            );
        }
        assert_eq!(set_x_to(c, 7.0), fmi2OK);
        sink.clear();
        refused_after_one_run(
            || get_y_of(c),
            &GETS,
            &sink,
            log_calls,
            "getter",
            "fmi2GetReal: internal error: the getter of y after x = 7",
        );
        // SAFETY: a live instance, freed once.
        unsafe { shims::free_instance::<Probe>(&legal::fmi2FreeInstance, c) };
    }
}
