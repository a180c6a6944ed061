//! fmi2Reset: start values back and a fresh instance's behaviour, also after a refused call and
//! after fmi2Error from a failed computation.
//! tests/test_reset.py repeats it through fmpy, the independent importer (the oracle for what a
//! third-party master sees); this file is the in-depth check.
#![forbid(unsafe_code)]

use conformance::*;

const STEPS: usize = 10;
const H: f64 = 1e-3;
/// Outputs of a fresh instance after setup, initialization and STEPS steps with the test inputs.
fn fresh_run(id: &str) -> Vec<Vec<u64>> {
    let (api, vars) = api_and_vars(id);
    let inst = instantiate(&api, "reference");
    initialize(&inst);
    run_steps(
        &inst,
        &real_inputs(&vars),
        &vars.real_outputs(),
        0.0,
        H,
        STEPS,
    )
}

/// The value of `vr` that `get` reads, which must answer fmi2OK (`function` names it).
#[track_caller]
fn read_one<T: Copy + Default>(
    inst: &Instance,
    vr: u32,
    get: fn(&Instance, &[u32], &mut [T]) -> Status,
    function: &str,
) -> T {
    let mut got = [T::default()];
    expect(inst, get(inst, &[vr], &mut got), Status::Ok, function);
    got[0]
}

/// The variables of `id`, an instance named `name`, and the outputs of a fresh run
/// ([`fresh_run`]) to compare it with after a reset.
fn instance_and_reference(id: &str, name: &str) -> (Vars, Instance, Vec<Vec<u64>>) {
    let (api, vars) = api_and_vars(id);
    let reference = fresh_run(id);
    (vars, instantiate(&api, name), reference)
}

/// Every variable that has a start value reads back as that start value.
#[track_caller]
fn assert_start_values(id: &str, inst: &Instance, vars: &Vars) {
    for v in vars.list.iter().filter(|v| v.start.is_some()) {
        match v.ty {
            Type::Real => {
                let got = inst
                    .reals(&[v.vr])
                    .unwrap_or_else(|s| panic!("{id}: fmi2GetReal({}): {s:?}", v.name))[0];
                assert_eq!(
                    got.to_bits(),
                    v.start_real().to_bits(),
                    "{id}: {} = {got}, start is {:?}",
                    v.name,
                    v.start
                );
            }
            Type::Integer => {
                let got = read_one(inst, v.vr, Instance::get_integer, "fmi2GetInteger");
                assert_eq!(got, v.start_integer(), "{id}: {}", v.name);
            }
            Type::Boolean => {
                let got = read_one(inst, v.vr, Instance::get_boolean, "fmi2GetBoolean");
                assert_eq!(got, v.start_boolean(), "{id}: {}", v.name);
            }
            Type::String => unreachable!("no String variables"),
        }
    }
}

/// After a reset: setup, enter initialization, compare every start value, finish initializing,
/// run, and compare with a fresh instance.
#[track_caller]
fn assert_fresh_after_reset(id: &str, inst: &Instance, vars: &Vars, reference: &[Vec<u64>]) {
    enter_initialization(inst);
    assert_start_values(id, inst, vars);
    expect(
        inst,
        inst.exit_initialization_mode(),
        Status::Ok,
        "fmi2ExitInitializationMode after reset",
    );
    let rows = run_steps(
        inst,
        &real_inputs(vars),
        &vars.real_outputs(),
        0.0,
        H,
        STEPS,
    );
    assert_eq!(
        rows, reference,
        "{id}: a reset instance does not behave like a fresh one"
    );
}

/// A Real parameter to change, and the value to give it.
fn some_parameter(vars: &Vars) -> (&Var, f64) {
    let v = vars
        .list
        .iter()
        .find(|v| v.causality == "parameter" && v.ty == Type::Real && v.start_real() > 0.0)
        .expect("a positive Real parameter");
    (v, v.start_real() * 1.25)
}

#[test]
fn reset_restores_start_values_and_fresh_behaviour() {
    for (id, _) in FMUS {
        let (vars, inst, reference) = instance_and_reference(id, "reset");
        let (param, value) = some_parameter(&vars);
        // A start value: the plant's initial roll (output, initial = exact) or a controller input.
        let beta = vars.vr("beta");
        expect(
            &inst,
            inst.set_real(&[param.vr, beta], &[value, 0.2]),
            Status::Ok,
            "set parameter and start value",
        );
        expect(
            &inst,
            inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)),
            Status::Ok,
            "fmi2SetupExperiment",
        );
        expect(&inst, inst.enter_initialization_mode(), Status::Ok, "enter");
        assert_eq!(
            inst.reals(&[param.vr, beta]).unwrap(),
            vec![value, 0.2],
            "{id}: set values read back"
        );
        expect(&inst, inst.exit_initialization_mode(), Status::Ok, "exit");
        let changed = run_steps(
            &inst,
            &real_inputs(&vars),
            &vars.real_outputs(),
            0.0,
            H,
            STEPS,
        );
        assert_ne!(
            changed, reference,
            "{id}: the changed parameter/start value has no effect; the test would be empty"
        );
        expect(&inst, inst.reset(), Status::Ok, "fmi2Reset");
        assert_fresh_after_reset(id, &inst, &vars, &reference);
        // Also from Terminated, and twice in a row.
        expect(&inst, inst.terminate(), Status::Ok, "fmi2Terminate");
        expect(&inst, inst.reset(), Status::Ok, "fmi2Reset");
        expect(&inst, inst.reset(), Status::Ok, "fmi2Reset again");
        assert_fresh_after_reset(id, &inst, &vars, &reference);
        assert_log_clean(&inst);
    }
}

#[test]
fn reset_works_after_an_illegal_call() {
    for (id, _) in FMUS {
        let (vars, inst, reference) = instance_and_reference(id, "illegal");
        let sink = inst.log().unwrap().clone();
        // DoStep before initialization, ExitInitializationMode without Enter, GetReal too early.
        expect(
            &inst,
            inst.do_step(0.0, H, true),
            Status::Error,
            "fmi2DoStep in Instantiated",
        );
        expect(
            &inst,
            inst.exit_initialization_mode(),
            Status::Error,
            "fmi2ExitInitializationMode in Instantiated",
        );
        assert_eq!(
            inst.reals(&vars.real_outputs()),
            Err(Status::Error),
            "{id}: fmi2GetReal in Instantiated"
        );
        let errors = sink
            .records()
            .iter()
            .filter(|r| r.status == 3 && r.category == "logStatusError")
            .count();
        assert!(
            errors >= 3,
            "{id}: illegal calls were not logged: {:?}",
            sink.records()
        );
        initialize(&inst);
        run_steps(&inst, &real_inputs(&vars), &vars.real_outputs(), 0.0, H, 3);
        // A step at the wrong time, then a non-positive step: refused, nothing advanced.
        expect(
            &inst,
            inst.do_step(1.0, H, true),
            Status::Error,
            "fmi2DoStep at the wrong time",
        );
        expect(
            &inst,
            inst.do_step(3.0 * H, 0.0, true),
            Status::Error,
            "fmi2DoStep with h = 0",
        );
        expect(&inst, inst.reset(), Status::Ok, "fmi2Reset after fmi2Error");
        assert_fresh_after_reset(id, &inst, &vars, &reference);
        assert_log_clean(&inst);
    }
}

/// Drives an instance into the Error state through a failed computation (not a refused call).
fn provoke_computation_error(id: &str, inst: &Instance, vars: &Vars) -> &'static str {
    match id {
        // equations = 2 needs r < R: initialization fails.
        "UnicyclePlant" => {
            let (equations, r) = (vars.vr("equations"), vars.vr("r"));
            expect(
                inst,
                inst.set_integer(&[equations], &[2]),
                Status::Ok,
                "equations = 2",
            );
            expect(inst, inst.set_real(&[r], &[0.3]), Status::Ok, "r = 0.3 > R");
            enter_initialization(inst);
            expect(
                inst,
                inst.exit_initialization_mode(),
                Status::Error,
                "exit with r > R (equations 2)",
            );
            "r < R"
        }
        // A finite but huge rate overflows the dynamics inside the control law during a step.
        "FeedbackLinearization" => {
            initialize(inst);
            expect(
                inst,
                inst.set_real(&[vars.vr("beta_dot")], &[1e200]),
                Status::Ok,
                "beta_dot = 1e200",
            );
            expect(
                inst,
                inst.do_step(0.0, H, true),
                Status::Error,
                "fmi2DoStep with an overflowing state",
            );
            "feedback linearization failed"
        }
        // Q not positive definite: the Lyapunov equation has no admissible solution.
        "AdaptiveFuzzy" => {
            expect(
                inst,
                inst.set_real(&[vars.vr("Q12")], &[1e3]),
                Status::Ok,
                "Q12 = 1e3",
            );
            initialize_expecting_error(inst);
            "positive definite"
        }
        _ => unreachable!(),
    }
}

fn initialize_expecting_error(inst: &Instance) {
    enter_initialization(inst);
    expect(
        inst,
        inst.exit_initialization_mode(),
        Status::Error,
        "exit with an invalid configuration",
    );
}

#[test]
fn reset_and_free_work_after_a_computation_error() {
    for (id, _) in FMUS {
        let (vars, inst, reference) = instance_and_reference(id, "failing");
        let sink = inst.log().unwrap().clone();
        let why = provoke_computation_error(id, &inst, &vars);
        let log = sink.records();
        assert!(
            log.iter().any(|r| r.status == 3 && r.message.contains(why)),
            "{id}: the failure was not explained (expected \"{why}\"): {log:?}"
        );
        // In the Error state: no stepping, no termination, but reading and a state are allowed.
        expect(
            &inst,
            inst.do_step(0.0, H, true),
            Status::Error,
            "fmi2DoStep in Error",
        );
        expect(
            &inst,
            inst.terminate(),
            Status::Error,
            "fmi2Terminate in Error",
        );
        expect(
            &inst,
            inst.enter_initialization_mode(),
            Status::Error,
            "fmi2EnterInitializationMode in Error",
        );
        let mut state = Some(new_state(&inst));
        expect(
            &inst,
            inst.reset(),
            Status::Ok,
            "fmi2Reset after a computation error",
        );
        assert_fresh_after_reset(id, &inst, &vars, &reference);
        // Restoring the erroneous state brings the Error state back.
        expect(
            &inst,
            inst.set_fmu_state(state.as_ref().unwrap()),
            Status::Ok,
            "fmi2SetFMUstate(error state)",
        );
        expect(
            &inst,
            inst.do_step(0.0, H, true),
            Status::Error,
            "fmi2DoStep after restoring an Error state",
        );
        free_state(&inst, &mut state);
        assert_log_clean(&inst);
        // A second instance is freed straight from the Error state.
        let api = inst.api().clone();
        let other = instantiate(&api, "failing2");
        provoke_computation_error(id, &other, &vars);
        other.free();
        api.free_instance_null();
    }
}
