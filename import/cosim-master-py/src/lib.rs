//! `cosim_master`: the Rust master's closed loop as a Python extension module, the Dask study's
//! production path (study/rust_loop.py; study/closed_loop.py, fmpy through ctypes, stays as its
//! test oracle and benchmark row).
//!
//! A [`ClosedLoop`] loads the plant and controller FMUs once (cosim-master's `FmuSlave`) and runs
//! any number of closed loops on them, each with cosim-master's own loop (`sim::run_from`,
//! Gauss-Seidel, controller first, `--connections-start initial`), the FMUs reset with fmi2Reset
//! between runs. Names are data: the connections, the recorded outputs and every parameter come
//! from the caller by name and are resolved against the model descriptions, so no variable name
//! is written here. A bad name or value is a Python `ValueError` naming the variable, the value
//! and the rule; a failing FMU call is an outcome of the run (in `calls`), never an exception.
//!
//! Why PyO3 and not ctypes into a cdylib: the module is called once per loop, so the call itself
//! costs about the same either way (measured in docs/study.md: a few microseconds against
//! loops of 10 to 100 ms); what decides is what crosses the boundary: dicts of parameters,
//! Python exceptions with messages, the result arrays as bytes, and the GIL released for the
//! loop. With ctypes each of these would be a hand-written C ABI (strings, lengths, error
//! buffers) on both sides. abi3 (Python >= 3.9) so one build serves every interpreter.
//!
//! The one `unsafe` line is the `Send` of [`Inner`]; FMU messages are captured process-wide
//! (`fmu::capture_messages`), so one process runs one loop at a time (the study's workers are
//! single-threaded; the mutex serialises callers anyway).

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use ::cosim_master::cli::{Algorithm, ConnectionsStart, Grid};
use ::cosim_master::connect::Connection;
use ::cosim_master::fmu::{self, FmuSlave};
use ::cosim_master::sets::{check_settable, StartValue};
use ::cosim_master::sim::{self, Outcome, Plan, Slave, Status};
use ::cosim_master::variables::{Causality, FmuInfo, Value, VarType};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyDict};

/// The controller is stepped first (index 0), then the plant (index 1), as the study's loop.
const CONTROLLER: usize = 0;
const PLANT: usize = 1;

/// An FMI call that did not return fmi2OK: which FMU, the call, its status, the communication
/// time of a step, and for a parameter set before initialization the variable's index.
#[derive(Debug, Clone)]
struct Call {
    fmu: usize,
    call: &'static str,
    status: Status,
    time: Option<f64>,
    var: Option<usize>,
}

type Calls = Arc<Mutex<Vec<Call>>>;

/// An FmuSlave that records every call not answered fmi2OK, in the order made across both FMUs.
struct Recorder {
    slave: FmuSlave,
    fmu: usize,
    calls: Calls,
    /// Before fmi2EnterInitializationMode the sets are the parameters (the master's starts).
    parameters: bool,
}

impl Recorder {
    fn note(&self, call: &'static str, status: Status, time: Option<f64>, vr: Option<u32>) {
        if status == Status::Ok {
            return;
        }
        let var = vr.and_then(|vr| self.slave.info.vars.iter().position(|v| v.vr == vr));
        if let Ok(mut calls) = self.calls.lock() {
            calls.push(Call {
                fmu: self.fmu,
                call,
                status,
                time,
                var,
            });
        }
    }

    fn set_call(&self, input: &'static str, vrs: &[u32], status: Status) {
        if self.parameters {
            self.note("fmi2Set", status, None, vrs.first().copied());
        } else {
            self.note(input, status, None, None);
        }
    }
}

impl Slave for Recorder {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        let st = self.slave.setup_experiment(start, stop);
        self.note("fmi2SetupExperiment", st, None, None);
        st
    }
    fn enter_initialization_mode(&mut self) -> Status {
        self.parameters = false;
        let st = self.slave.enter_initialization_mode();
        self.note("fmi2EnterInitializationMode", st, None, None);
        st
    }
    fn exit_initialization_mode(&mut self) -> Status {
        let st = self.slave.exit_initialization_mode();
        self.note("fmi2ExitInitializationMode", st, None, None);
        st
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let st = self.slave.set_real(vrs, values);
        self.set_call("fmi2SetReal", vrs, st);
        st
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let st = self.slave.set_integer(vrs, values);
        self.set_call("fmi2SetInteger", vrs, st);
        st
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        let st = self.slave.set_boolean(vrs, values);
        self.set_call("fmi2SetBoolean", vrs, st);
        st
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        let st = self.slave.get_real(vrs, values);
        self.note("fmi2GetReal", st, None, None);
        st
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        let st = self.slave.get_integer(vrs, values);
        self.note("fmi2GetInteger", st, None, None);
        st
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        let st = self.slave.get_boolean(vrs, values);
        self.note("fmi2GetBoolean", st, None, None);
        st
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        let st = self.slave.do_step(t, h);
        self.note("fmi2DoStep", st, Some(t), None);
        st
    }
    fn last_successful_time(&mut self) -> Option<f64> {
        self.slave.last_successful_time()
    }
    fn terminated(&mut self) -> Option<bool> {
        self.slave.terminated()
    }
    fn terminate(&mut self) -> Status {
        self.slave.terminate()
    }
}

/// The loaded FMUs and what every run records.
struct Inner {
    paths: [PathBuf; 2],
    slaves: Vec<Recorder>,
    fmus: Vec<FmuInfo>,
    connections: Vec<Connection>,
    /// Recorded every communication point: plant outputs, then controller outputs.
    plant_outputs: Vec<String>,
    controller_outputs: Vec<String>,
    calls: Calls,
    fresh: bool,
}

// SAFETY: an FmuSlave holds raw pointers (the instance, its library), which makes it !Send. FMI
// 2.0 asks only that the calls on one instance never overlap, not that they come from one thread;
// every call here goes through the `Mutex<Inner>` of the ClosedLoop, so they never overlap.
unsafe impl Send for Inner {}

fn value_error(message: String) -> PyErr {
    PyValueError::new_err(message)
}

fn load(path: &Path, fmu: usize, calls: &Calls) -> PyResult<Recorder> {
    let slave = FmuSlave::load(path).map_err(|e| PyRuntimeError::new_err(format!("{e:#}")))?;
    Ok(Recorder {
        slave,
        fmu,
        calls: calls.clone(),
        parameters: true,
    })
}

/// Output `name` of `from` feeding input `name` of `to`, refused by name unless both exist with
/// those causalities and the same type.
fn connection(fmus: &[FmuInfo], from: usize, to: usize, name: &str) -> PyResult<Connection> {
    let find = |f: usize, causality: Causality| -> PyResult<usize> {
        let info = &fmus[f];
        let v = info.find(name).ok_or_else(|| {
            value_error(format!("{}: has no variable named '{name}'", info.instance))
        })?;
        if info.vars[v].causality != causality {
            return Err(value_error(format!(
                "{}.{name}: has causality {}, a connection needs an {causality}",
                info.instance, info.vars[v].causality
            )));
        }
        Ok(v)
    };
    let (from_var, to_var) = (find(from, Causality::Output)?, find(to, Causality::Input)?);
    let ty = fmus[from].vars[from_var].ty;
    if ty != VarType::Real || fmus[to].vars[to_var].ty != VarType::Real {
        return Err(value_error(format!(
            "{name}: the loop connects Reals, {}.{name} is {} and {}.{name} is {}",
            fmus[from].instance, ty, fmus[to].instance, fmus[to].vars[to_var].ty
        )));
    }
    Ok(Connection {
        from_fmu: from,
        from_var,
        to_fmu: to,
        to_var,
        ty,
    })
}

/// A Python value for a variable of type `ty`, or the reason it is refused.
fn typed(ty: VarType, value: &Bound<'_, PyAny>) -> Result<Value, String> {
    let is_bool = value.is_instance_of::<PyBool>();
    match ty {
        VarType::Real if is_bool => Err("a Real takes a number, not a bool".into()),
        VarType::Real => {
            let x: f64 = value
                .extract()
                .map_err(|_| "a Real takes a number".to_owned())?;
            if x.is_finite() {
                Ok(Value::Real(x))
            } else {
                Err("a Real parameter must be finite".into())
            }
        }
        VarType::Integer if is_bool => Err("an Integer takes an integer, not a bool".into()),
        VarType::Integer => {
            let x: f64 = value
                .extract()
                .map_err(|_| "an Integer takes an integer".to_owned())?;
            if x.fract() == 0.0 && x >= i32::MIN as f64 && x <= i32::MAX as f64 {
                Ok(Value::Integer(x as i32))
            } else {
                Err("an Integer takes a whole number within 32 bits".into())
            }
        }
        VarType::Boolean => match value.extract::<f64>() {
            Ok(x) if x == 0.0 || x == 1.0 => Ok(Value::Boolean(x == 1.0)),
            _ => Err("a Boolean takes True or False (or 0, 1)".into()),
        },
        VarType::Other => Err("String and Enumeration variables cannot be set".into()),
    }
}

impl Inner {
    /// The start values of `values` (a dict name -> number, in its order) for FMU `fmu`.
    fn starts(&self, fmu: usize, values: &Bound<'_, PyDict>) -> PyResult<Vec<StartValue>> {
        let info = &self.fmus[fmu];
        let mut out = Vec::with_capacity(values.len());
        for (key, value) in values.iter() {
            let name: String = key.extract().map_err(|_| {
                value_error(format!(
                    "{}: parameter names are strings, got {key:?}",
                    info.instance
                ))
            })?;
            let var = info.find(&name).ok_or_else(|| {
                value_error(format!("{}: has no variable named '{name}'", info.instance))
            })?;
            let v = &info.vars[var];
            check_settable(
                v.causality,
                format_args!("{}.{name}: variable", info.instance),
            )
            .map_err(|e| value_error(e.to_string()))?;
            let value = typed(v.ty, &value).map_err(|rule| {
                value_error(format!(
                    "{}.{name} = {value}: {rule} ({name} is {})",
                    info.instance, v.ty
                ))
            })?;
            out.push(StartValue { fmu, var, value });
        }
        Ok(out)
    }

    /// fmi2Reset of both FMUs (plant first, as the fmpy loop); an FMU whose reset fails is loaded
    /// afresh, so the next run starts clean, and this run ends as failed.
    fn reset(&mut self) -> PyResult<bool> {
        let mut ok = true;
        for f in [PLANT, CONTROLLER] {
            let st = self.slaves[f].slave.reset();
            self.slaves[f].note("fmi2Reset", st, None, None);
            self.slaves[f].parameters = true;
            if !st.is_success() {
                ok = false;
                self.slaves[f] = load(&self.paths[f], f, &self.calls)?;
            }
        }
        Ok(ok)
    }

    fn run(&mut self, starts: &[StartValue], grid: Grid) -> PyResult<RunResult> {
        let started = Instant::now();
        if let Ok(mut calls) = self.calls.lock() {
            calls.clear();
        }
        fmu::take_messages();
        let reset_ok = if self.fresh { true } else { self.reset()? };
        self.fresh = false;
        let plan = Plan {
            fmus: &self.fmus,
            connections: &self.connections,
            starts,
            algorithm: Algorithm::GaussSeidel,
            grid,
            output_every: 1,
        };
        let names = plan.column_names();
        let column = |f: usize, name: &String| {
            let full = format!("{}.{name}", self.fmus[f].instance);
            names.iter().position(|c| *c == full).ok_or_else(|| {
                value_error(format!("{full}: not an output or input the master records"))
            })
        };
        let x_cols: Vec<usize> = (self.plant_outputs.iter())
            .map(|n| column(PLANT, n))
            .collect::<PyResult<_>>()?;
        let u_cols: Vec<usize> = (self.controller_outputs.iter())
            .map(|n| column(CONTROLLER, n))
            .collect::<PyResult<_>>()?;
        let rows = grid.n as usize + 1;
        let mut x = Vec::with_capacity(rows * x_cols.len());
        let mut u = Vec::with_capacity(rows * u_cols.len());
        let mut first = true;
        let mut sink = |_t: f64, values: &[Value]| -> std::io::Result<()> {
            let real = |i: usize| match values[i] {
                Value::Real(v) => v,
                _ => f64::NAN,
            };
            x.extend(x_cols.iter().map(|&i| real(i)));
            if !first {
                u.extend(u_cols.iter().map(|&i| real(i)));
            }
            first = false;
            Ok(())
        };
        let outcome = if reset_ok {
            let start = ConnectionsStart::Initial;
            sim::run_from(&plan, start, &mut self.slaves, &mut sink, &mut |_| Ok(()))
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))?
        } else {
            let failure = sim::CallFailure {
                instance: String::new(),
                call: "fmi2Reset".into(),
                status: Status::Error,
                time: None,
            };
            Outcome::Failed {
                failure,
                during_step: false,
            }
        };
        let calls = self.calls.lock().map(|c| c.clone()).unwrap_or_default();
        Ok(RunResult {
            outcome,
            x,
            u,
            calls,
            messages: fmu::take_messages(),
            loop_s: started.elapsed().as_secs_f64(),
        })
    }
}

struct RunResult {
    outcome: Outcome,
    x: Vec<f64>,
    u: Vec<f64>,
    calls: Vec<Call>,
    messages: Vec<fmu::LogMessage>,
    loop_s: f64,
}

/// A call as Python sees it: (instance, call, status, time, variable).
type CallRow = (String, &'static str, String, Option<f64>, Option<String>);

fn bytes<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyBytes> {
    let raw: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
    PyBytes::new(py, &raw)
}

/// A plant and a controller FMU loaded once, run as a closed loop any number of times.
///
/// `ClosedLoop(plant, controller, state, commands, plant_outputs, controller_outputs)`: paths of
/// the two .fmu files; `state` the plant outputs that feed the controller's inputs of the same
/// names, `commands` the controller outputs that feed the plant's; the outputs recorded at every
/// communication point.
#[pyclass(module = "cosim_master")]
struct ClosedLoop {
    inner: Mutex<Inner>,
}

#[pymethods]
impl ClosedLoop {
    #[new]
    fn new(
        plant: PathBuf,
        controller: PathBuf,
        state: Vec<String>,
        commands: Vec<String>,
        plant_outputs: Vec<String>,
        controller_outputs: Vec<String>,
    ) -> PyResult<ClosedLoop> {
        fmu::capture_messages(true);
        let calls = Calls::default();
        let slaves = vec![
            load(&controller, CONTROLLER, &calls)?,
            load(&plant, PLANT, &calls)?,
        ];
        if slaves[0].slave.info.instance == slaves[1].slave.info.instance {
            return Err(value_error(format!(
                "{} and {}: both are {}; the loop needs a plant and a controller",
                plant.display(),
                controller.display(),
                slaves[0].slave.info.instance
            )));
        }
        let fmus: Vec<FmuInfo> = slaves.iter().map(|s| s.slave.info.clone()).collect();
        let mut connections = Vec::new();
        for name in &state {
            connections.push(connection(&fmus, PLANT, CONTROLLER, name)?);
        }
        for name in &commands {
            connections.push(connection(&fmus, CONTROLLER, PLANT, name)?);
        }
        let inner = Inner {
            paths: [controller, plant],
            slaves,
            fmus,
            connections,
            plant_outputs,
            controller_outputs,
            calls,
            fresh: true,
        };
        // Resolve the recorded columns now, so a bad name is refused here and not on each run.
        let plan = Plan {
            fmus: &inner.fmus,
            connections: &inner.connections,
            starts: &[],
            algorithm: Algorithm::GaussSeidel,
            grid: Grid::new(0.0, 1.0, 1.0).map_err(|e| value_error(e.to_string()))?,
            output_every: 1,
        };
        let names = plan.column_names();
        for (f, list) in [
            (PLANT, &inner.plant_outputs),
            (CONTROLLER, &inner.controller_outputs),
        ] {
            for n in list {
                let full = format!("{}.{n}", inner.fmus[f].instance);
                if !names.contains(&full) {
                    return Err(value_error(format!(
                        "{full}: not an output or input of {} (what a loop can record)",
                        inner.fmus[f].instance
                    )));
                }
            }
        }
        Ok(ClosedLoop {
            inner: Mutex::new(inner),
        })
    }

    /// The instance names (modelIdentifiers): (plant, controller).
    #[getter]
    fn instances(&self) -> PyResult<(String, String)> {
        let inner = self.lock()?;
        Ok((
            inner.fmus[PLANT].instance.clone(),
            inner.fmus[CONTROLLER].instance.clone(),
        ))
    }

    /// One closed loop from t = 0 to `stop` in steps of `step`, the parameters set by name
    /// (dicts, set in their order, the plant's first). Returns a dict: `outcome` ("completed",
    /// "discarded" or "failed"), `instance` (the FMU that discarded or failed), `steps`
    /// (communication steps completed), `last_successful_time`, `x` and `u` (float64 bytes: the
    /// plant outputs at each of the steps + 1 points, the controller outputs after each step),
    /// `calls` (instance, call, status, time, variable) of every call not answered fmi2OK,
    /// `messages` (instance, status, category, message) the FMUs logged, `loop_s` the time in
    /// Rust.
    fn run<'py>(
        &self,
        py: Python<'py>,
        plant_values: &Bound<'py, PyDict>,
        controller_values: &Bound<'py, PyDict>,
        step: f64,
        stop: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        if !(step.is_finite() && step > 0.0 && stop.is_finite() && stop >= step) {
            return Err(value_error(format!(
                "step = {step}, stop = {stop}: need finite numbers with 0 < step <= stop"
            )));
        }
        let grid = Grid::new(0.0, step, stop).map_err(|e| value_error(format!("{e:#}")))?;
        let (starts, fmus) = {
            let inner = self.lock()?;
            let mut starts = inner.starts(PLANT, plant_values)?;
            starts.extend(inner.starts(CONTROLLER, controller_values)?);
            (starts, inner.fmus.clone())
        };
        let result = py.detach(|| -> PyResult<RunResult> { self.lock()?.run(&starts, grid) })?;
        let out = PyDict::new(py);
        let name = |f: usize| fmus[f].instance.clone();
        let (kind, instance, steps, last) = match &result.outcome {
            Outcome::Completed { steps, .. } => ("completed", None, *steps, None),
            Outcome::Discarded {
                instance,
                steps,
                last_successful_time,
                ..
            } => (
                "discarded",
                Some(instance.clone()),
                *steps,
                *last_successful_time,
            ),
            Outcome::Failed { failure, .. } => {
                let nx = self.lock()?.plant_outputs.len().max(1);
                let steps = (result.x.len() / nx).saturating_sub(1) as u64;
                ("failed", Some(failure.instance.clone()), steps, None)
            }
        };
        out.set_item("outcome", kind)?;
        out.set_item("instance", instance)?;
        out.set_item("steps", steps)?;
        out.set_item("last_successful_time", last)?;
        out.set_item("x", bytes(py, &result.x))?;
        out.set_item("u", bytes(py, &result.u))?;
        let calls: Vec<CallRow> = (result.calls)
            .iter()
            .map(|c| {
                let var = c.var.map(|v| fmus[c.fmu].vars[v].name.clone());
                (name(c.fmu), c.call, c.status.to_string(), c.time, var)
            })
            .collect();
        out.set_item("calls", calls)?;
        let messages: Vec<(String, u32, String, String)> = (result.messages)
            .into_iter()
            .map(|m| (m.instance, status_code(m.status), m.category, m.message))
            .collect();
        out.set_item("messages", messages)?;
        out.set_item("loop_s", result.loop_s)?;
        Ok(out)
    }
}

impl ClosedLoop {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, Inner>> {
        self.inner
            .lock()
            .map_err(|_| PyRuntimeError::new_err("an earlier run panicked; load the FMUs again"))
    }
}

fn status_code(s: Status) -> u32 {
    match s {
        Status::Ok => 0,
        Status::Warning => 1,
        Status::Discard => 2,
        Status::Error => 3,
        Status::Fatal => 4,
        Status::Pending => 5,
        Status::Invalid(x) => x,
    }
}

#[pymodule(name = "cosim_master")]
fn init_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<ClosedLoop>()?;
    Ok(())
}
