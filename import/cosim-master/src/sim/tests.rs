//! The master loop on two mock slaves: a gain K (u = -x) and an integrator P (x' = u).

use super::*;
use crate::connect::connect;
use crate::variables::VarInfo;

/// vr 0 = input, vr 1 = output. `gain`: y = -u computed in doStep from the input set before
/// the step; `integrator`: x += h*u (explicit Euler), x settable (vr 1).
struct Mock {
    integrator: bool,
    u: f64,
    y: f64,
    steps: Vec<(f64, f64)>,
    discard_from: Option<f64>,
    state: &'static str,
    /// Every value set on the input (vr 0), with the state it was set in.
    inputs: Vec<(&'static str, f64)>,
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
            inputs: Vec::new(),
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
                0 => {
                    self.u = x;
                    self.inputs.push((self.state, x));
                }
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
    use crate::variables::{Causality::*, VarType::Real};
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
    simulate_every(alg, discard_from, 1)
}

fn simulate_every(
    alg: Algorithm,
    discard_from: Option<f64>,
    output_every: u64,
) -> (Outcome, Rows, Vec<Mock>) {
    simulate_from(alg, ConnectionsStart::Initial, discard_from, output_every)
}

fn simulate_from(
    alg: Algorithm,
    start: ConnectionsStart,
    discard_from: Option<f64>,
    output_every: u64,
) -> (Outcome, Rows, Vec<Mock>) {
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
        output_every,
    };
    assert_eq!(plan.column_names(), ["K.u", "K.x", "P.x", "P.u"]);
    let mut slaves = vec![Mock::new(false), Mock::new(true)];
    slaves[1].discard_from = discard_from;
    let mut rows = Vec::new();
    let mut sink = |t: f64, v: &[Value]| {
        rows.push((t, v.to_vec()));
        Ok(())
    };
    let outcome = run_from(&plan, start, &mut slaves, &mut sink, &mut |_| Ok(())).unwrap();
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
fn connections_start_initial_passes_initial_outputs_on_in_initialization() {
    let (_, rows, slaves) = simulate_from(Algorithm::Jacobi, ConnectionsStart::Initial, None, 1);
    // K (listed first) gets P's initial x = 1 in initialization and again before its first step.
    assert_eq!(slaves[0].inputs[..2], [("init", 1.0), ("step", 1.0)]);
    assert_eq!(slaves[1].inputs[0], ("init", 0.0));
    assert_eq!(rows[1].1[0], Value::Real(-1.0));
    assert_eq!(px(&rows[2]), 1.0 - 0.1);
}

#[test]
fn connections_start_zero_sets_nothing_in_initialization_and_zeros_first() {
    let (_, rows, slaves) = simulate_from(Algorithm::Jacobi, ConnectionsStart::Zero, None, 1);
    // fmpy.ssp's convention: no input set before the first step, which sees 0 on every
    // connected input; from the second step on the outputs of the previous point.
    assert_eq!(
        slaves[0].inputs[..3],
        [("step", 0.0), ("step", 1.0), ("step", 1.0)]
    );
    assert_eq!(
        slaves[1].inputs[..3],
        [("step", 0.0), ("step", 0.0), ("step", -1.0)]
    );
    assert_eq!(
        rows[0].1[2],
        Value::Real(1.0),
        "the t0 row still holds the initial state"
    );
    assert_eq!(rows[1].1[0], Value::Real(0.0));
    assert_eq!((px(&rows[1]), px(&rows[2])), (1.0, 1.0));
    assert!((px(&rows[3]) - 0.9).abs() < 1e-15, "{}", px(&rows[3]));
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

#[test]
fn decimated_output_keeps_every_nth_row_and_the_last() {
    let (_, all, _) = simulate(Algorithm::GaussSeidel, None);
    let (outcome, rows, slaves) = simulate_every(Algorithm::GaussSeidel, None, 4);
    assert_eq!(
        outcome,
        Outcome::Completed {
            steps: 10,
            time: 1.0
        }
    );
    // Rows at k = 0, 4, 8 and the stop time (k = 10), bit-identical to the full output's.
    let times: Vec<f64> = rows.iter().map(|r| r.0).collect();
    assert_eq!(times, [all[0].0, all[4].0, all[8].0, all[10].0]);
    for (row, k) in rows.iter().zip([0, 4, 8, 10]) {
        assert_eq!(row.1, all[k].1, "row at k = {k}");
    }
    // Every step is still taken and the loop still closed.
    assert_eq!(slaves[1].steps.len(), 10);
}

#[test]
fn decimated_output_stops_at_the_last_output_point_before_a_discard() {
    let (outcome, rows, _) = simulate_every(Algorithm::GaussSeidel, Some(0.65), 3);
    assert!(
        matches!(outcome, Outcome::Discarded { steps: 7, .. }),
        "{outcome:?}"
    );
    let times: Vec<f64> = rows.iter().map(|r| r.0).collect();
    assert_eq!(times.len(), 3);
    assert!((times[2] - 0.6).abs() < 1e-15, "{times:?}");
}
