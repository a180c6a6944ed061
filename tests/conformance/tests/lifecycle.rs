//! fmi2Instantiate's argument checks, fmi2FreeInstance(NULL), the logger contract (environment,
//! instance name, category), a defined stop time, getters in initialization mode. fmi2Reset is
//! in reset.rs.
#![forbid(unsafe_code)]

use std::sync::Arc;

use conformance::*;

const H: f64 = 1e-3;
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
            // A wrong GUID is refused by every FMU in either interface.
            (
                "Model Exchange, wrong GUID",
                |a, g| InstantiateArgs {
                    fmu_type: 0,
                    guid: Some(g),
                    ..a
                },
                "GUID",
            ),
            (
                "fmuType 7",
                |a, _| InstantiateArgs { fmu_type: 7, ..a },
                "fmuType = 7",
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
        // Without a way to log, still NULL and no crash; no functions at all, NULL even with the
        // right GUID.
        let silent = [
            (Callbacks::Null, &wrong_guid, "wrong GUID without a logger"),
            (
                Callbacks::NoLogger,
                &wrong_guid,
                "wrong GUID without a logger",
            ),
            (Callbacks::Null, &guid, "functions = NULL must give NULL"),
        ];
        for (callbacks, guid, what) in silent {
            let a = InstantiateArgs {
                callbacks,
                ..args(guid, &LogSink::new())
            };
            assert!(api.instantiate(a).is_none(), "{id}: {what}");
        }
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
        let inst = instantiate(&api(id), "stop");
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
        let inst = instantiate(&api(id), "hash");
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
