//! fmi2Instantiate's argument checks, fmi2Reset (start values back, also after fmi2Error),
//! fmi2FreeInstance(NULL), and the logger contract (environment, instance name, category).
#![forbid(unsafe_code)]

use std::sync::Arc;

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
                let mut got = [0];
                expect(
                    inst,
                    inst.get_integer(&[v.vr], &mut got),
                    Status::Ok,
                    "fmi2GetInteger",
                );
                assert_eq!(got[0], v.start_integer(), "{id}: {}", v.name);
            }
            Type::Boolean => {
                let mut got = [false];
                expect(
                    inst,
                    inst.get_boolean(&[v.vr], &mut got),
                    Status::Ok,
                    "fmi2GetBoolean",
                );
                assert_eq!(got[0], v.start_boolean(), "{id}: {}", v.name);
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
        let (api, vars) = api_and_vars(id);
        let reference = fresh_run(id);
        let inst = instantiate(&api, "reset");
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
        let (api, vars) = api_and_vars(id);
        let reference = fresh_run(id);
        let inst = instantiate(&api, "illegal");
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
        // Model 2 needs r < R: initialization fails.
        "UnicyclePlant" => {
            let (model, r) = (vars.vr("model"), vars.vr("r"));
            expect(
                inst,
                inst.set_integer(&[model], &[2]),
                Status::Ok,
                "model = 2",
            );
            expect(inst, inst.set_real(&[r], &[0.3]), Status::Ok, "r = 0.3 > R");
            enter_initialization(inst);
            expect(
                inst,
                inst.exit_initialization_mode(),
                Status::Error,
                "exit with r > R (model 2)",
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
        let (api, vars) = api_and_vars(id);
        let reference = fresh_run(id);
        let inst = instantiate(&api, "failing");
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
        let other = instantiate(&api, "failing2");
        provoke_computation_error(id, &other, &vars);
        other.free();
        api.free_instance_null();
    }
}

#[test]
fn free_instance_null_is_harmless() {
    for (id, _) in FMUS {
        let api = api(id);
        for _ in 0..3 {
            api.free_instance_null();
        }
        // Every other function refuses a NULL instance with fmi2Error.
        let null = api.null_instance();
        let vr = [0u32];
        assert_eq!(
            null.setup_experiment(None, 0.0, None),
            Status::Error,
            "{id}"
        );
        assert_eq!(null.enter_initialization_mode(), Status::Error, "{id}");
        assert_eq!(null.exit_initialization_mode(), Status::Error, "{id}");
        assert_eq!(null.do_step(0.0, H, true), Status::Error, "{id}");
        assert_eq!(null.terminate(), Status::Error, "{id}");
        assert_eq!(null.reset(), Status::Error, "{id}");
        assert_eq!(null.get_real(&vr, &mut [0.0]), Status::Error, "{id}");
        assert_eq!(null.set_real(&vr, &[0.0]), Status::Error, "{id}");
        assert_eq!(null.set_debug_logging(true, &[]), Status::Error, "{id}");
        assert_eq!(null.get_fmu_state(&mut None), Status::Error, "{id}");
        assert_eq!(null.get_real_status(2).0, Status::Error, "{id}");
        assert_eq!(null.cancel_step(), Status::Error, "{id}");
        // The library still works.
        let inst = instantiate(&api, "after_null");
        initialize(&inst);
        expect(&inst, inst.do_step(0.0, H, true), Status::Ok, "fmi2DoStep");
        assert_log_clean(&inst);
    }
}

fn args<'a>(guid: &'a str, sink: &Arc<LogSink>) -> InstantiateArgs<'a> {
    InstantiateArgs {
        instance_name: Some("args"),
        fmu_type: 1,
        guid: Some(guid),
        resource_location: None,
        callbacks: Callbacks::Recording(Arc::clone(sink)),
        visible: false,
        logging_on: false,
    }
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_message() {
    for (id, _) in FMUS {
        let api = api(id);
        let guid = api.guid();
        let check = |what: &str, a: InstantiateArgs<'_>, sink: &Arc<LogSink>, needle: &str| {
            let inst = api.instantiate(a);
            assert!(
                inst.is_none(),
                "{id}: {what}: fmi2Instantiate did not return NULL"
            );
            let log = sink.records();
            assert!(
                log.iter().any(|r| r.status == 3
                    && r.category == "logStatusError"
                    && r.message.contains(needle)),
                "{id}: {what}: no error message containing \"{needle}\": {log:?}"
            );
            assert!(
                sink.violations().is_empty(),
                "{id}: {:?}",
                sink.violations()
            );
        };
        let wrong_guid = guid.replace(|c: char| c.is_ascii_hexdigit(), "0");
        assert_ne!(wrong_guid, guid);
        type Change = for<'a> fn(InstantiateArgs<'a>, &'a str) -> InstantiateArgs<'a>;
        let cases: [(&str, Change, &str); 5] = [
            (
                "wrong GUID",
                |a, g| InstantiateArgs { guid: Some(g), ..a },
                "GUID",
            ),
            (
                "NULL GUID",
                |a, _| InstantiateArgs { guid: None, ..a },
                "GUID",
            ),
            (
                "Model Exchange",
                |a, _| InstantiateArgs { fmu_type: 0, ..a },
                "co-simulation only",
            ),
            (
                "fmuType 7",
                |a, _| InstantiateArgs { fmu_type: 7, ..a },
                "co-simulation only",
            ),
            (
                "NULL instanceName",
                |a, _| InstantiateArgs {
                    instance_name: None,
                    ..a
                },
                "instanceName",
            ),
        ];
        for (what, change, needle) in cases {
            let sink = LogSink::new();
            check(what, change(args(&guid, &sink), &wrong_guid), &sink, needle);
        }
        // Without a way to log, still NULL and no crash.
        for callbacks in [Callbacks::Null, Callbacks::NoLogger] {
            let a = InstantiateArgs {
                callbacks,
                guid: Some(&wrong_guid),
                ..args(&guid, &LogSink::new())
            };
            assert!(
                api.instantiate(a).is_none(),
                "{id}: wrong GUID without a logger"
            );
        }
        let a = InstantiateArgs {
            callbacks: Callbacks::Null,
            ..args(&guid, &LogSink::new())
        };
        assert!(
            api.instantiate(a).is_none(),
            "{id}: functions = NULL must give NULL"
        );
        // A NULL logger with otherwise good arguments is fine (logging is optional).
        let a = InstantiateArgs {
            callbacks: Callbacks::NoLogger,
            ..args(&guid, &LogSink::new())
        };
        let quiet = api.instantiate(a).expect("instantiation without a logger");
        initialize(&quiet);
        expect(
            &quiet,
            quiet.do_step(1.0, H, true),
            Status::Error,
            "an error with no logger to report it",
        );
        expect(
            &quiet,
            quiet.do_step(0.0, H, true),
            Status::Ok,
            "fmi2DoStep",
        );
        assert!(
            stray_log_messages().is_empty(),
            "{:?}",
            stray_log_messages()
        );
    }
}

#[test]
fn instantiate_accepts_every_resource_location_spelling() {
    let locations = [
        Some("file:///tmp/a%20b/resources"),
        Some("file:///tmp/a%20b/resources/"),
        Some("file:////tmp/x"),
        Some("file:////tmp/x/"),
        Some("file:/tmp/x"),
        Some("file:/tmp/x/"),
        Some("file://localhost/tmp/x"),
        Some("file:///tmp/%zz"),
        Some("http://example.com/resources"),
        Some(""),
        None,
    ];
    for (id, _) in FMUS {
        let api = api(id);
        let guid = api.guid();
        for loc in locations {
            let sink = LogSink::new();
            let inst = api
                .instantiate(InstantiateArgs {
                    resource_location: loc,
                    ..args(&guid, &sink)
                })
                .unwrap_or_else(|| {
                    panic!(
                        "{id}: fmuResourceLocation {loc:?} refused: {:?}",
                        sink.records()
                    )
                });
            initialize(&inst);
            expect(&inst, inst.do_step(0.0, H, true), Status::Ok, "fmi2DoStep");
            assert!(
                !sink.records().iter().any(|r| r.status >= 3),
                "{id}: {loc:?} caused an error: {:?}",
                sink.records()
            );
            assert_log_clean(&inst);
        }
    }
}

#[test]
fn the_logger_gets_our_environment_the_instance_name_and_a_declared_category() {
    for (id, _) in FMUS {
        let api = api(id);
        let root = parse_xml(api.model_description()).unwrap();
        let declared: Vec<String> = root
            .child("LogCategories")
            .expect("LogCategories")
            .children_named("Category")
            .map(|c| c.attr("name").unwrap().to_string())
            .collect();
        let sink = LogSink::new();
        let guid = api.guid();
        let inst = api
            .instantiate(InstantiateArgs {
                instance_name: Some("robot #1"),
                logging_on: true,
                ..args(&guid, &sink)
            })
            .expect("instance");
        expect(
            &inst,
            inst.set_debug_logging(true, &["logCalls"]),
            Status::Ok,
            "enable logCalls",
        );
        initialize(&inst);
        expect(&inst, inst.do_step(0.0, H, true), Status::Ok, "fmi2DoStep");
        expect(
            &inst,
            inst.do_step(5.0, H, true),
            Status::Error,
            "fmi2DoStep at the wrong time",
        );
        expect(
            &inst,
            inst.set_debug_logging(true, &["noSuchCategory"]),
            Status::Error,
            "unknown category",
        );
        let log = sink.records();
        assert!(log.len() >= 5, "{id}: {log:?}");
        for r in &log {
            assert_eq!(r.instance, "robot #1", "{id}: {r:?}");
            assert!(
                declared.contains(&r.category),
                "{id}: undeclared category in {r:?}"
            );
            let want = match r.category.as_str() {
                "logStatusError" => 3,
                "logStatusDiscard" => 2,
                _ => 0,
            };
            assert_eq!(r.status, want, "{id}: {r:?}");
        }
        assert!(
            log.iter()
                .any(|r| r.category == "logCalls" && r.message.contains("fmi2DoStep")),
            "{id}: {log:?}"
        );
        assert!(
            log.iter().any(|r| r.category == "logEvents"),
            "{id}: loggingOn = true but no event: {log:?}"
        );
        assert!(
            log.iter().any(|r| r.message.contains("noSuchCategory")),
            "{id}: {log:?}"
        );
        // Switching everything off leaves the errors.
        expect(
            &inst,
            inst.set_debug_logging(false, &[]),
            Status::Ok,
            "all off",
        );
        sink.clear();
        expect(&inst, inst.do_step(H, H, true), Status::Ok, "fmi2DoStep");
        expect(
            &inst,
            inst.do_step(9.0, H, true),
            Status::Error,
            "fmi2DoStep at the wrong time",
        );
        let log = sink.records();
        assert!(
            log.iter().all(|r| r.category == "logStatusError"),
            "{id}: {log:?}"
        );
        assert_eq!(log.len(), 1, "{id}: {log:?}");
        assert_log_clean(&inst);
    }
}

/// FMI 2.0, fmi2SetupExperiment: "If stopTimeDefined = fmi2True, then stopTime is the defined
/// final value of the independent variable and if the environment tries to compute past stopTime
/// the FMU has to return fmi2Error."
#[test]
fn stepping_past_a_defined_stop_time_is_an_error() {
    for (id, _) in FMUS {
        let api = api(id);
        let inst = instantiate(&api, "stop");
        let stop = 0.01;
        initialize_over(&inst, 0.0, Some(stop));
        // Ten steps of 1 ms end at the stop time (up to rounding): all allowed.
        let mut t = 0.0;
        for _ in 0..10 {
            expect(
                &inst,
                inst.do_step(t, H, true),
                Status::Ok,
                &format!("fmi2DoStep({t}, {H}) up to stopTime"),
            );
            t += H;
        }
        let sink = inst.log().unwrap();
        sink.clear();
        expect(
            &inst,
            inst.do_step(t, H, true),
            Status::Error,
            &format!("{id}: fmi2DoStep({t}, {H}) past stopTime = {stop}"),
        );
        assert!(
            sink.records()
                .iter()
                .any(|r| r.status == 3 && r.message.contains("stop")),
            "{id}: no error message about the stop time: {:?}",
            sink.records()
        );
    }
}

#[test]
fn getters_in_initialization_mode_follow_the_values_set() {
    // Outputs read during initialization reflect the latest inputs and start values.
    for (id, input, output) in [
        ("UnicyclePlant", "T_theta", "T_theta_applied"),
        ("FeedbackLinearization", "beta", "T_theta"),
        ("AdaptiveFuzzy", "beta", "v1_unsat"),
    ] {
        let (api, vars) = api_and_vars(id);
        let (u, y) = (vars.vr(input), vars.vr(output));
        let inst = instantiate(&api, "init_getters");
        enter_initialization(&inst);
        let mut seen = Vec::new();
        for value in [0.05, 0.1, 0.05] {
            expect(&inst, inst.set_real(&[u], &[value]), Status::Ok, input);
            seen.push(inst.reals(&[y]).unwrap()[0]);
        }
        assert_ne!(
            seen[0], seen[1],
            "{id}: {output} ignores {input} set during initialization"
        );
        assert_eq!(
            seen[0].to_bits(),
            seen[2].to_bits(),
            "{id}: {output} depends on the history"
        );
        // And equals what a fresh instance computes from the same value at exitInitializationMode.
        let fresh = instantiate(&api, "init_getters_fresh");
        expect(&fresh, fresh.set_real(&[u], &[0.05]), Status::Ok, input);
        initialize(&fresh);
        assert_eq!(
            fresh.reals(&[y]).unwrap()[0].to_bits(),
            seen[2].to_bits(),
            "{id}: {output}"
        );
        assert_log_clean(&inst);
    }
}

#[test]
fn hash_signs_in_messages_are_escaped_for_fmil() {
    // FMIL expands "#r<vr>#" in log messages: a literal '#' must arrive as "##".
    for (id, _) in FMUS {
        let api = api(id);
        let inst = instantiate(&api, "hash");
        expect(
            &inst,
            inst.set_debug_logging(true, &["cat#r1#"]),
            Status::Error,
            "unknown category",
        );
        let log = inst.log().unwrap().records();
        assert!(
            log.iter().any(|r| r.message.contains("cat##r1##")),
            "{id}: {log:?}"
        );
        assert!(
            !log.iter().any(|r| r.message.contains("cat#r1#")),
            "{id}: an unescaped '#': {log:?}"
        );
    }
}
