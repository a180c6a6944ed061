//! The master algorithm, written against the [`Slave`] trait so that it is tested with mock
//! slaves and run with real FMUs ([`crate::fmu::FmuSlave`]).

use std::fmt;

use crate::cli::{Algorithm, Grid};
use crate::model::{Causality, Connection, FmuInfo, StartValue, Value, VarType};

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the enumeration.
    Invalid(u32),
}

impl Status {
    pub fn from_raw(s: u32) -> Status {
        match s {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            x => Status::Invalid(x),
        }
    }

    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Status::Ok => f.write_str("fmi2OK"),
            Status::Warning => f.write_str("fmi2Warning"),
            Status::Discard => f.write_str("fmi2Discard"),
            Status::Error => f.write_str("fmi2Error"),
            Status::Fatal => f.write_str("fmi2Fatal"),
            Status::Pending => f.write_str("fmi2Pending"),
            Status::Invalid(x) => write!(f, "invalid fmi2Status {x}"),
        }
    }
}

/// The FMI 2.0 co-simulation calls the master makes.
pub trait Slave {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status;
    fn enter_initialization_mode(&mut self) -> Status;
    fn exit_initialization_mode(&mut self) -> Status;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status;
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status;
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status;
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status;
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status;
    fn do_step(&mut self, t: f64, h: f64) -> Status;
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime); None if the call does not succeed.
    fn last_successful_time(&mut self) -> Option<f64>;
    /// fmi2GetBooleanStatus(fmi2Terminated); None if the call does not succeed.
    fn terminated(&mut self) -> Option<bool>;
    fn terminate(&mut self) -> Status;
}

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
        write!(
            f,
            "{}: {} returned {}",
            self.instance, self.call, self.status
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
    /// An FMU returned fmi2Discard from fmi2DoStep(t, h); rows were written up to `t`.
    Discarded {
        instance: String,
        t: f64,
        h: f64,
        steps: u64,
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

/// Batched get/set of the variables of one type.
#[derive(Debug, Default, Clone)]
struct Group {
    vrs: Vec<u32>,
    /// Variable index (into FmuInfo::vars) of each vr.
    vars: Vec<usize>,
}

/// Per-FMU I/O tables.
#[derive(Debug, Default, Clone)]
struct IoTables {
    /// Outputs and inputs by type (read after each step / for the CSV).
    read: [Group; 3],
    /// Connected inputs by type: (vr, source fmu, source var).
    feeds: [Vec<(u32, usize, usize)>; 3],
}

fn type_slot(ty: VarType) -> Option<usize> {
    match ty {
        VarType::Real => Some(0),
        VarType::Integer => Some(1),
        VarType::Boolean => Some(2),
        VarType::Other => None,
    }
}

/// Everything the master loop needs, prepared from the model descriptions.
pub struct Plan<'a> {
    pub fmus: &'a [FmuInfo],
    pub connections: &'a [Connection],
    pub starts: &'a [StartValue],
    pub algorithm: Algorithm,
    pub grid: Grid,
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

    fn tables(&self) -> Vec<IoTables> {
        let mut t = vec![IoTables::default(); self.fmus.len()];
        for (f, v) in self.columns() {
            let var = &self.fmus[f].vars[v];
            if let Some(s) = type_slot(var.ty) {
                t[f].read[s].vrs.push(var.vr);
                t[f].read[s].vars.push(v);
            }
        }
        for c in self.connections {
            if let Some(s) = type_slot(c.ty) {
                let vr = self.fmus[c.to_fmu].vars[c.to_var].vr;
                t[c.to_fmu].feeds[s].push((vr, c.from_fmu, c.from_var));
            }
        }
        t
    }
}

/// Values known to the master: `store[fmu][var]`.
type Store = Vec<Vec<Value>>;

struct Runner<'p, 'a, S: Slave> {
    plan: &'p Plan<'a>,
    slaves: &'p mut [S],
    tables: Vec<IoTables>,
    store: Store,
    columns: Vec<(usize, usize)>,
    row: Vec<Value>,
}

type Step<T> = Result<T, CallFailure>;

impl<S: Slave> Runner<'_, '_, S> {
    fn fail(
        &self,
        f: usize,
        call: impl Into<String>,
        status: Status,
        time: Option<f64>,
    ) -> CallFailure {
        CallFailure {
            instance: self.plan.fmus[f].instance.clone(),
            call: call.into(),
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

    /// Read outputs (and inputs) of FMU f into the store.
    fn read(&mut self, f: usize, time: Option<f64>) -> Step<()> {
        let [real, int, boolean] = &self.tables[f].read;
        let slave = &mut self.slaves[f];
        if !real.vrs.is_empty() {
            let mut v = vec![0.0; real.vrs.len()];
            let st = slave.get_real(&real.vrs, &mut v);
            for (&var, x) in real.vars.iter().zip(v) {
                self.store[f][var] = Value::Real(x);
            }
            if !st.is_success() {
                return Err(self.fail(f, "fmi2GetReal", st, time));
            }
        }
        let slave = &mut self.slaves[f];
        if !int.vrs.is_empty() {
            let mut v = vec![0; int.vrs.len()];
            let st = slave.get_integer(&int.vrs, &mut v);
            for (&var, x) in int.vars.iter().zip(v) {
                self.store[f][var] = Value::Integer(x);
            }
            if !st.is_success() {
                return Err(self.fail(f, "fmi2GetInteger", st, time));
            }
        }
        let slave = &mut self.slaves[f];
        if !boolean.vrs.is_empty() {
            let mut v = vec![false; boolean.vrs.len()];
            let st = slave.get_boolean(&boolean.vrs, &mut v);
            for (&var, x) in boolean.vars.iter().zip(v) {
                self.store[f][var] = Value::Boolean(x);
            }
            if !st.is_success() {
                return Err(self.fail(f, "fmi2GetBoolean", st, time));
            }
        }
        Ok(())
    }

    /// Set the connected inputs of FMU f from the store; during initialization only from FMUs
    /// before f (`only_from_earlier`).
    fn feed(&mut self, f: usize, only_from_earlier: bool, time: Option<f64>) -> Step<()> {
        let tables = &self.tables[f];
        let pick = |slot: usize| -> (Vec<u32>, Vec<Value>) {
            tables.feeds[slot]
                .iter()
                .filter(|(_, src, _)| !only_from_earlier || *src < f)
                .map(|&(vr, src, var)| (vr, self.store[src][var]))
                .unzip()
        };
        let (rv, rx) = pick(0);
        let (iv, ix) = pick(1);
        let (bv, bx) = pick(2);
        let slave = &mut self.slaves[f];
        if !rv.is_empty() {
            let x: Vec<f64> = rx
                .iter()
                .map(|v| if let Value::Real(x) = v { *x } else { f64::NAN })
                .collect();
            let st = slave.set_real(&rv, &x);
            self.check(f, "fmi2SetReal", st, time)?;
        }
        let slave = &mut self.slaves[f];
        if !iv.is_empty() {
            let x: Vec<i32> = ix
                .iter()
                .map(|v| if let Value::Integer(x) = v { *x } else { 0 })
                .collect();
            let st = slave.set_integer(&iv, &x);
            self.check(f, "fmi2SetInteger", st, time)?;
        }
        let slave = &mut self.slaves[f];
        if !bv.is_empty() {
            let x: Vec<bool> = bx
                .iter()
                .map(|v| matches!(v, Value::Boolean(true)))
                .collect();
            let st = slave.set_boolean(&bv, &x);
            self.check(f, "fmi2SetBoolean", st, time)?;
        }
        Ok(())
    }

    fn emit(&mut self, time: f64, sink: &mut dyn RowSink) -> std::io::Result<()> {
        self.row.clear();
        for &(f, v) in &self.columns {
            self.row.push(self.store[f][v]);
        }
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

    fn initialize(&mut self) -> Step<()> {
        let g = self.plan.grid;
        for f in 0..self.slaves.len() {
            let st = self.slaves[f].setup_experiment(g.t0, Some(g.stop));
            self.check(f, "fmi2SetupExperiment", st, None)?;
        }
        self.apply_starts()?;
        for f in 0..self.slaves.len() {
            let st = self.slaves[f].enter_initialization_mode();
            self.check(f, "fmi2EnterInitializationMode", st, None)?;
        }
        // Read every FMU's initial outputs first, then one pass in the given order in which each
        // FMU gets the outputs of all the others: a controller listed before the plant then sees
        // the plant's initial state, and the plant the controller's answer to it.
        for f in 0..self.slaves.len() {
            self.read(f, None)?;
        }
        for f in 0..self.slaves.len() {
            self.feed(f, false, None)?;
            self.read(f, None)?;
        }
        for f in 0..self.slaves.len() {
            let st = self.slaves[f].exit_initialization_mode();
            self.check(f, "fmi2ExitInitializationMode", st, None)?;
        }
        for f in 0..self.slaves.len() {
            self.read(f, Some(g.t0))?;
        }
        Ok(())
    }
}

enum StepEnd {
    Done,
    Discard { fmu: usize },
}

/// Run the co-simulation. Rows go to `sink` (t0 after initialization, then one per step).
/// I/O errors of the sink abort the run and are returned as `Err`.
pub fn run<S: Slave>(
    plan: &Plan<'_>,
    slaves: &mut [S],
    sink: &mut dyn RowSink,
) -> std::io::Result<Outcome> {
    assert_eq!(plan.fmus.len(), slaves.len());
    let store: Store = plan
        .fmus
        .iter()
        .map(|f| {
            f.vars
                .iter()
                .map(|v| v.start.unwrap_or(Value::zero(v.ty)))
                .collect()
        })
        .collect();
    let mut r = Runner {
        plan,
        tables: plan.tables(),
        columns: plan.columns(),
        slaves,
        store,
        row: Vec::new(),
    };
    if let Err(failure) = r.initialize() {
        return Ok(Outcome::Failed {
            failure,
            during_step: false,
        });
    }
    let g = plan.grid;
    r.emit(g.t0, sink)?;
    let n_fmus = r.slaves.len();
    for k in 0..g.n {
        let t = g.time(k);
        let t_next = g.time(k + 1);
        let h = t_next - t;
        let result: Step<StepEnd> = (|| {
            match plan.algorithm {
                Algorithm::GaussSeidel => {
                    for f in 0..n_fmus {
                        r.feed(f, false, Some(t))?;
                        let st = r.slaves[f].do_step(t, h);
                        if st == Status::Discard {
                            return Ok(StepEnd::Discard { fmu: f });
                        }
                        r.check(f, "fmi2DoStep", st, Some(t))?;
                        r.read(f, Some(t_next))?;
                    }
                }
                Algorithm::Jacobi => {
                    for f in 0..n_fmus {
                        r.feed(f, false, Some(t))?;
                    }
                    for f in 0..n_fmus {
                        let st = r.slaves[f].do_step(t, h);
                        if st == Status::Discard {
                            return Ok(StepEnd::Discard { fmu: f });
                        }
                        r.check(f, "fmi2DoStep", st, Some(t))?;
                    }
                    for f in 0..n_fmus {
                        r.read(f, Some(t_next))?;
                    }
                }
            }
            Ok(StepEnd::Done)
        })();
        match result {
            Ok(StepEnd::Done) => r.emit(t_next, sink)?,
            Ok(StepEnd::Discard { fmu }) => {
                let last_successful_time = r.slaves[fmu].last_successful_time();
                let terminated = r.slaves[fmu].terminated();
                return Ok(Outcome::Discarded {
                    instance: plan.fmus[fmu].instance.clone(),
                    t,
                    h,
                    steps: k,
                    last_successful_time,
                    terminated,
                });
            }
            Err(failure) => {
                return Ok(Outcome::Failed {
                    failure,
                    during_step: true,
                })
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
                call: "fmi2Terminate".into(),
                status: st,
                time: None,
            });
        }
    }
    failures
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{connect, VarInfo};

    /// vr 0 = input, vr 1 = output. `gain`: y = -u computed in doStep from the input set before
    /// the step; `integrator`: x += h*u (explicit Euler), x settable (vr 1).
    struct Mock {
        integrator: bool,
        u: f64,
        y: f64,
        steps: Vec<(f64, f64)>,
        discard_from: Option<f64>,
        state: &'static str,
    }

    impl Mock {
        fn new(integrator: bool) -> Self {
            Mock {
                integrator,
                u: 0.0,
                y: 0.0,
                steps: Vec::new(),
                discard_from: None,
                state: "instantiated",
            }
        }
    }

    impl Slave for Mock {
        fn setup_experiment(&mut self, _: f64, _: Option<f64>) -> Status {
            assert_eq!(self.state, "instantiated");
            Status::Ok
        }
        fn enter_initialization_mode(&mut self) -> Status {
            self.state = "init";
            Status::Ok
        }
        fn exit_initialization_mode(&mut self) -> Status {
            assert_eq!(self.state, "init");
            self.state = "step";
            Status::Ok
        }
        fn set_real(&mut self, vrs: &[u32], v: &[f64]) -> Status {
            for (&r, &x) in vrs.iter().zip(v) {
                match r {
                    0 => self.u = x,
                    1 => self.y = x,
                    _ => return Status::Error,
                }
            }
            Status::Ok
        }
        fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Status {
            Status::Error
        }
        fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Status {
            Status::Error
        }
        fn get_real(&mut self, vrs: &[u32], v: &mut [f64]) -> Status {
            for (&r, x) in vrs.iter().zip(v) {
                *x = if r == 0 { self.u } else { self.y };
            }
            Status::Ok
        }
        fn get_integer(&mut self, _: &[u32], _: &mut [i32]) -> Status {
            Status::Error
        }
        fn get_boolean(&mut self, _: &[u32], _: &mut [bool]) -> Status {
            Status::Error
        }
        fn do_step(&mut self, t: f64, h: f64) -> Status {
            assert_eq!(self.state, "step");
            if self.discard_from.is_some_and(|d| t >= d) {
                return Status::Discard;
            }
            self.steps.push((t, h));
            if self.integrator {
                self.y += h * self.u;
            } else {
                self.y = -self.u;
            }
            Status::Ok
        }
        fn last_successful_time(&mut self) -> Option<f64> {
            self.steps.last().map(|(t, h)| t + h)
        }
        fn terminated(&mut self) -> Option<bool> {
            Some(false)
        }
        fn terminate(&mut self) -> Status {
            Status::Ok
        }
    }

    fn infos() -> Vec<FmuInfo> {
        use crate::model::{Causality::*, VarType::Real};
        vec![
            FmuInfo {
                instance: "K".into(),
                vars: vec![
                    VarInfo::new("x", 0, Real, Input),
                    VarInfo::new("u", 1, Real, Output),
                ],
            },
            FmuInfo {
                instance: "P".into(),
                vars: vec![
                    VarInfo::new("u", 0, Real, Input),
                    VarInfo::new("x", 1, Real, Output),
                ],
            },
        ]
    }

    type Rows = Vec<(f64, Vec<Value>)>;

    fn simulate(alg: Algorithm, discard_from: Option<f64>) -> (Outcome, Rows, Vec<Mock>) {
        let fmus = infos();
        let wiring = connect(&fmus).unwrap();
        assert_eq!(wiring.connections.len(), 2);
        let starts = [StartValue {
            fmu: 1,
            var: 1,
            value: Value::Real(1.0),
        }];
        let plan = Plan {
            fmus: &fmus,
            connections: &wiring.connections,
            starts: &starts,
            algorithm: alg,
            grid: Grid::new(0.0, 0.1, 1.0).unwrap(),
        };
        assert_eq!(plan.column_names(), ["K.u", "K.x", "P.x", "P.u"]);
        let mut slaves = vec![Mock::new(false), Mock::new(true)];
        slaves[1].discard_from = discard_from;
        let mut rows = Vec::new();
        let mut sink = |t: f64, v: &[Value]| {
            rows.push((t, v.to_vec()));
            Ok(())
        };
        let outcome = run(&plan, &mut slaves, &mut sink).unwrap();
        (outcome, rows, slaves)
    }

    fn px(row: &(f64, Vec<Value>)) -> f64 {
        match row.1[2] {
            Value::Real(x) => x,
            _ => unreachable!(),
        }
    }

    #[test]
    fn gauss_seidel_has_no_delay() {
        let (outcome, rows, slaves) = simulate(Algorithm::GaussSeidel, None);
        assert_eq!(
            outcome,
            Outcome::Completed {
                steps: 10,
                time: 1.0
            }
        );
        assert_eq!(rows.len(), 11);
        let mut x = 1.0;
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(row.0, if k == 10 { 1.0 } else { k as f64 * 0.1 });
            assert!((px(row) - x).abs() < 1e-15, "k={k}: {} vs {x}", px(row));
            x *= 1.0 - 0.1;
        }
        // Exact grid: t_k = k*h, h = t_(k+1) - t_k.
        for s in &slaves {
            for (k, &(t, h)) in s.steps.iter().enumerate() {
                let k = k as u64;
                let g = Grid::new(0.0, 0.1, 1.0).unwrap();
                assert_eq!(t, g.time(k));
                assert_eq!(h, g.time(k + 1) - g.time(k));
            }
        }
    }

    #[test]
    fn jacobi_has_one_step_delay() {
        let (_, rows, _) = simulate(Algorithm::Jacobi, None);
        // u_k = output of K after its previous step = -x_(k-1); initially u_0 = K's initial
        // output (0, K's input was not set in initialization: it comes from a later FMU).
        let (mut x, mut u) = (1.0, 0.0);
        for (k, row) in rows.iter().enumerate() {
            assert!((px(row) - x).abs() < 1e-15, "k={k}");
            let u_next = -x;
            x += 0.1 * u;
            u = u_next;
        }
    }

    #[test]
    fn discard_stops_the_run() {
        let (outcome, rows, _) = simulate(Algorithm::GaussSeidel, Some(0.45));
        match outcome {
            Outcome::Discarded {
                instance,
                t,
                steps,
                last_successful_time,
                ..
            } => {
                assert_eq!(instance, "P");
                assert_eq!(steps, 5);
                assert_eq!(t, 0.5);
                assert!((last_successful_time.unwrap() - 0.5).abs() < 1e-12);
            }
            o => panic!("unexpected {o:?}"),
        }
        assert_eq!(rows.len(), 6);
        assert_eq!(rows.last().unwrap().0, 0.5);
    }
}
