//! The master algorithm (Gauss-Seidel or Jacobi over a fixed communication grid), written
//! against the [`Slave`] trait.

mod exchange;
mod slave;
#[cfg(test)]
mod tests;

use std::fmt;

pub use self::slave::{Slave, Status};
use crate::cli::{Algorithm, ConnectionsStart, Grid};
use crate::connect::Connection;
use crate::sets::StartValue;
use crate::status::{call_name, Spelled};
use crate::variables::{Causality, FmuInfo, Value, VarType};
use exchange::{CallError, Exchange};

/// A failed FMI call.
#[derive(Debug, Clone, PartialEq)]
pub struct CallFailure {
    pub instance: String,
    pub call: String,
    pub status: Status,
    /// Communication time at which it happened (None before the stepping loop).
    pub time: Option<f64>,
}

impl fmt::Display for CallFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // The status as the call's FMI version spells it.
        let version = if self.call.starts_with("fmi3") { 3 } else { 2 };
        write!(
            f,
            "{}: {} returned {}",
            self.instance,
            self.call,
            Spelled(self.status, version)
        )?;
        if let Some(t) = self.time {
            write!(f, " at t = {t}")?;
        }
        Ok(())
    }
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// All steps done.
    Completed { steps: u64, time: f64 },
    /// An FMU returned fmi2Discard from fmi2DoStep(t, h); rows were written up to `t` (with a
    /// decimated output, up to the last output point before `t`).
    Discarded {
        instance: String,
        t: f64,
        h: f64,
        steps: u64,
        /// The FMU's major FMI version (2 or 3).
        fmi_version: u8,
        last_successful_time: Option<f64>,
        terminated: Option<bool>,
    },
    /// An FMI call failed in initialization (`during_step` false) or in the stepping loop.
    Failed {
        failure: CallFailure,
        during_step: bool,
    },
}

/// Where result rows go: the time and every column value (see [`Plan::columns`]).
pub trait RowSink {
    fn row(&mut self, time: f64, values: &[Value]) -> std::io::Result<()>;
}

impl<F: FnMut(f64, &[Value]) -> std::io::Result<()>> RowSink for F {
    fn row(&mut self, time: f64, values: &[Value]) -> std::io::Result<()> {
        self(time, values)
    }
}

/// Everything the master loop needs, prepared from the model descriptions.
pub struct Plan<'a> {
    pub fmus: &'a [FmuInfo],
    pub connections: &'a [Connection],
    pub starts: &'a [StartValue],
    pub algorithm: Algorithm,
    pub grid: Grid,
    /// A row every this many communication steps (1 = every step); the last point is always
    /// written.
    pub output_every: u64,
}

impl Plan<'_> {
    /// CSV columns: for each FMU in order, its outputs then its inputs (modelDescription order;
    /// String/Enumeration variables are left out). Returns (fmu index, var index).
    pub fn columns(&self) -> Vec<(usize, usize)> {
        let mut cols = Vec::new();
        for (f, info) in self.fmus.iter().enumerate() {
            for c in [Causality::Output, Causality::Input] {
                cols.extend(
                    info.with_causality(c)
                        .filter(|&v| info.vars[v].ty != VarType::Other)
                        .map(|v| (f, v)),
                );
            }
        }
        cols
    }

    /// Column names `Instance.var` in [`Plan::columns`] order.
    pub fn column_names(&self) -> Vec<String> {
        self.columns()
            .into_iter()
            .map(|(f, v)| format!("{}.{}", self.fmus[f].instance, self.fmus[f].vars[v].name))
            .collect()
    }

    /// Whether communication point k gets a row.
    fn row_due(&self, k: u64) -> bool {
        k.is_multiple_of(self.output_every.max(1)) || k >= self.grid.n
    }
}

type Step<T> = Result<T, CallFailure>;

enum StepEnd {
    Done,
    Discard { fmu: usize },
}

struct Runner<'p, 'a, S: Slave> {
    plan: &'p Plan<'a>,
    slaves: &'p mut [S],
    exchange: Exchange,
    row: Vec<Value>,
    start: ConnectionsStart,
}

impl<S: Slave> Runner<'_, '_, S> {
    fn fail(&self, f: usize, call: &str, status: Status, time: Option<f64>) -> CallFailure {
        CallFailure {
            instance: self.plan.fmus[f].instance.clone(),
            call: call_name(self.slaves[f].fmi_version(), call),
            status,
            time,
        }
    }

    fn check(&self, f: usize, call: &str, status: Status, time: Option<f64>) -> Step<()> {
        if status.is_success() {
            Ok(())
        } else {
            Err(self.fail(f, call, status, time))
        }
    }

    fn io(&self, f: usize, result: Result<(), CallError>, time: Option<f64>) -> Step<()> {
        result.map_err(|(call, status)| self.fail(f, call, status, time))
    }

    /// Read FMU f's connection sources, and with `all` every result column.
    #[inline(always)]
    fn read(&mut self, f: usize, all: bool, time: Option<f64>) -> Step<()> {
        let result = self.exchange.read(f, &mut self.slaves[f], all);
        self.io(f, result, time)
    }

    /// Set FMU f's connected inputs from the latest outputs of their sources; before the first
    /// step under [`ConnectionsStart::Zero`], to zero.
    #[inline(always)]
    fn feed(&mut self, f: usize, time: Option<f64>) -> Step<()> {
        let g = self.plan.grid;
        let zero = self.start == ConnectionsStart::Zero && time == Some(g.t0);
        let result = self.exchange.feed(f, &mut self.slaves[f], zero);
        self.io(f, result, time)
    }

    fn emit(&mut self, time: f64, sink: &mut dyn RowSink) -> std::io::Result<()> {
        self.exchange.row(&mut self.row);
        sink.row(time, &self.row)
    }

    fn apply_starts(&mut self) -> Step<()> {
        for s in self.plan.starts {
            let vr = [self.plan.fmus[s.fmu].vars[s.var].vr];
            let name = &self.plan.fmus[s.fmu].vars[s.var].name;
            let slave = &mut self.slaves[s.fmu];
            let (call, st) = match s.value {
                Value::Real(x) => ("fmi2SetReal", slave.set_real(&vr, &[x])),
                Value::Integer(x) => ("fmi2SetInteger", slave.set_integer(&vr, &[x])),
                Value::Boolean(x) => ("fmi2SetBoolean", slave.set_boolean(&vr, &[x])),
            };
            self.check(s.fmu, &format!("{call}({name})"), st, None)?;
        }
        Ok(())
    }

    fn each(&mut self, call: &str, f: impl Fn(&mut S) -> Status) -> Step<()> {
        for i in 0..self.slaves.len() {
            let st = f(&mut self.slaves[i]);
            self.check(i, call, st, None)?;
        }
        Ok(())
    }

    fn initialize(&mut self) -> Step<()> {
        let g = self.plan.grid;
        self.each("fmi2SetupExperiment", |s| {
            s.setup_experiment(g.t0, Some(g.stop))
        })?;
        self.apply_starts()?;
        self.each("fmi2EnterInitializationMode", |s| {
            s.enter_initialization_mode()
        })?;
        // Read every FMU's initial outputs first, then one pass in the given order in which each
        // FMU gets the outputs of all the others: a controller listed before the plant then sees
        // the plant's initial state, and the plant the controller's answer to it.
        for f in 0..self.slaves.len() {
            self.read(f, true, None)?;
        }
        // Under ConnectionsStart::Zero nothing is passed on here (as fmpy.ssp, which sets no
        // input before its first step).
        if self.start == ConnectionsStart::Initial {
            for f in 0..self.slaves.len() {
                self.feed(f, None)?;
                self.read(f, true, None)?;
            }
        }
        self.each("fmi2ExitInitializationMode", |s| {
            s.exit_initialization_mode()
        })?;
        for f in 0..self.slaves.len() {
            self.read(f, true, Some(g.t0))?;
        }
        Ok(())
    }

    fn do_step(&mut self, f: usize, t: f64, h: f64) -> Step<StepEnd> {
        match self.slaves[f].do_step(t, h) {
            Status::Discard => Ok(StepEnd::Discard { fmu: f }),
            st => self
                .check(f, "fmi2DoStep", st, Some(t))
                .map(|_| StepEnd::Done),
        }
    }

    /// One communication step from t to t_next; `all` reads every result column at its end.
    fn step(&mut self, t: f64, t_next: f64, all: bool) -> Step<StepEnd> {
        let (n, h) = (self.slaves.len(), t_next - t);
        let t_next = Some(t_next);
        match self.plan.algorithm {
            Algorithm::GaussSeidel => {
                for f in 0..n {
                    self.feed(f, Some(t))?;
                    if let end @ StepEnd::Discard { .. } = self.do_step(f, t, h)? {
                        return Ok(end);
                    }
                    self.read(f, all, t_next)?;
                }
            }
            Algorithm::Jacobi => {
                for f in 0..n {
                    self.feed(f, Some(t))?;
                }
                for f in 0..n {
                    if let end @ StepEnd::Discard { .. } = self.do_step(f, t, h)? {
                        return Ok(end);
                    }
                }
                for f in 0..n {
                    self.read(f, all, t_next)?;
                }
            }
        }
        Ok(StepEnd::Done)
    }

    fn discarded(&mut self, fmu: usize, t: f64, h: f64, steps: u64) -> Outcome {
        Outcome::Discarded {
            instance: self.plan.fmus[fmu].instance.clone(),
            t,
            h,
            steps,
            fmi_version: self.slaves[fmu].fmi_version(),
            last_successful_time: self.slaves[fmu].last_successful_time(),
            terminated: self.slaves[fmu].terminated(),
        }
    }
}

/// Run the co-simulation. Rows go to `sink` (t0 after initialization, then at every output
/// point). I/O errors of the sink abort the run and are returned as `Err`.
pub fn run<S: Slave>(
    plan: &Plan<'_>,
    slaves: &mut [S],
    sink: &mut dyn RowSink,
) -> std::io::Result<Outcome> {
    run_with(plan, slaves, sink, &mut |_| Ok(()))
}

/// [`run`], calling `initialized` once after fmi2ExitInitializationMode (before the t0 row).
pub fn run_with<S: Slave>(
    plan: &Plan<'_>,
    slaves: &mut [S],
    sink: &mut dyn RowSink,
    initialized: &mut dyn FnMut(&mut [S]) -> std::io::Result<()>,
) -> std::io::Result<Outcome> {
    run_from(plan, ConnectionsStart::Initial, slaves, sink, initialized)
}

/// [`run_with`] under the given connection start convention.
pub fn run_from<S: Slave>(
    plan: &Plan<'_>,
    start: ConnectionsStart,
    slaves: &mut [S],
    sink: &mut dyn RowSink,
    initialized: &mut dyn FnMut(&mut [S]) -> std::io::Result<()>,
) -> std::io::Result<Outcome> {
    assert_eq!(plan.fmus.len(), slaves.len());
    let mut r = Runner {
        plan,
        exchange: Exchange::new(plan),
        slaves,
        row: Vec::new(),
        start,
    };
    if let Err(failure) = r.initialize() {
        let during_step = false;
        return Ok(Outcome::Failed {
            failure,
            during_step,
        });
    }
    initialized(r.slaves)?;
    let g = plan.grid;
    r.emit(g.t0, sink)?;
    // Each grid time computed once, and the next row counted down rather than divided out.
    let mut t_next = g.time(0);
    let every = plan.output_every.max(1);
    let mut to_row = every;
    for k in 0..g.n {
        let t = t_next;
        t_next = g.time(k + 1);
        to_row -= 1;
        let due = to_row == 0 || k + 1 >= g.n;
        if to_row == 0 {
            to_row = every;
        }
        debug_assert_eq!(due, plan.row_due(k + 1));
        match r.step(t, t_next, due) {
            Ok(StepEnd::Done) if due => r.emit(t_next, sink)?,
            Ok(StepEnd::Done) => {}
            Ok(StepEnd::Discard { fmu }) => return Ok(r.discarded(fmu, t, t_next - t, k)),
            Err(failure) => {
                let during_step = true;
                return Ok(Outcome::Failed {
                    failure,
                    during_step,
                });
            }
        }
    }
    Ok(Outcome::Completed {
        steps: g.n,
        time: g.stop,
    })
}

/// Call fmi2Terminate on every slave; returns the failures (the run result is not affected).
pub fn terminate_all<S: Slave>(fmus: &[FmuInfo], slaves: &mut [S]) -> Vec<CallFailure> {
    let mut failures = Vec::new();
    for (f, s) in slaves.iter_mut().enumerate() {
        let st = s.terminate();
        if !st.is_success() {
            failures.push(CallFailure {
                instance: fmus[f].instance.clone(),
                call: call_name(s.fmi_version(), "fmi2Terminate"),
                status: st,
                time: None,
            });
        }
    }
    failures
}
