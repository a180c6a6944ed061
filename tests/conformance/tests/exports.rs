//! Every fmi2 function of both interfaces is exported by every FMU, the unsupported ones answer
//! fmi2Error with a message, fmi2GetDirectionalDerivative works where the XML says so, and the
//! capability flags of every modelDescription.xml say what the library does.
#![forbid(unsafe_code)]

use conformance::*;

/// Every function of the FMI 2.0 standard's fmi2Functions.h (common, Model Exchange,
/// co-simulation), written out here independently of the loader's list.
const STANDARD: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

#[test]
fn every_function_of_both_interfaces_is_exported() {
    let mut loader_list: Vec<&str> = FMI2_FUNCTIONS.to_vec();
    let mut standard = STANDARD.to_vec();
    loader_list.sort_unstable();
    standard.sort_unstable();
    assert_eq!(
        loader_list, standard,
        "the loader resolves exactly the standard's list"
    );
    for (id, _) in FMUS {
        let api = api(id);
        let missing: Vec<_> = STANDARD
            .iter()
            .filter(|n| !api.library().has_symbol(n))
            .collect();
        // One binary for both interfaces: even the co-simulation-only FMU exports the Model
        // Exchange functions (they refuse its instances, see me_lifecycle.rs).
        assert!(missing.is_empty(), "{id} does not export {missing:?}");
        assert_eq!(api.get_types_platform().as_deref(), Some("default"), "{id}");
        assert_eq!(api.get_version().as_deref(), Some("2.0"), "{id}");
    }
}

type Call<'a> = (&'static str, Box<dyn Fn() -> Status + 'a>);

#[test]
fn unsupported_functions_answer_error_with_a_message() {
    for (id, _) in FMUS {
        let (api, vars) = api_and_vars(id);
        let out = vars.real_outputs()[0];
        let input = vars
            .list
            .iter()
            .find(|v| v.causality == "input")
            .expect("an input")
            .vr;
        let inst = instantiate(&api, "unsupported");
        initialize(&inst);
        let sink = inst.log().unwrap().clone();
        let calls: [Call<'_>; 3] = [
            (
                "fmi2SetRealInputDerivatives",
                Box::new(|| inst.set_real_input_derivatives(&[input], &[1], &[0.5])),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                Box::new(|| inst.get_real_output_derivatives(&[out], &[1], &mut [0.0])),
            ),
            ("fmi2CancelStep", Box::new(|| inst.cancel_step())),
        ];
        for (name, call) in calls {
            sink.clear();
            assert_eq!(call(), Status::Error, "{id}: {name}");
            let log = sink.records();
            assert!(
                log.iter().any(|r| r.status == 3
                    && r.category == "logStatusError"
                    && r.message.contains(name)
                    && r.message.contains("not supported")),
                "{id}: {name} logged no error message: {log:?}"
            );
        }
        // The instance is still usable: an unsupported call is refused, not fatal.
        assert_eq!(inst.do_step(0.0, 1e-3, true), Status::Ok, "{id}");
        assert_log_clean(&inst);
    }
}

fn check_flags(id: &str, origin: &str, xml: &str) {
    let root = parse_xml(xml).unwrap_or_else(|e| panic!("{origin}: {e}"));
    assert_eq!(root.attr("fmiVersion"), Some("2.0"), "{origin}");
    // Every FMU has a Model Exchange face, and with it directional derivatives.
    let dd = "true";
    let common = [
        ("modelIdentifier", id),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", dd),
    ];
    let me = root
        .child("ModelExchange")
        .unwrap_or_else(|| panic!("{origin}: no ModelExchange"));
    for (flag, want) in common
        .into_iter()
        .chain([("completedIntegratorStepNotNeeded", "false")])
    {
        assert_eq!(me.attr(flag), Some(want), "{origin}: ModelExchange/@{flag}");
    }
    let cs = root
        .child("CoSimulation")
        .unwrap_or_else(|| panic!("{origin}: no CoSimulation"));
    for (flag, want) in common.into_iter().chain([
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
    ]) {
        assert_eq!(cs.attr(flag), Some(want), "{origin}: CoSimulation/@{flag}");
    }
}

/// fmi2GetDirectionalDerivative of the first Real output along its first input, in a
/// co-simulation instance at a communication point: answered by every FMU; the instance steps on.
#[test]
fn directional_derivative_answers_in_every_fmu() {
    for (id, _) in FMUS {
        let (api, vars) = api_and_vars(id);
        let out = vars.real_outputs()[0];
        let input = vars
            .list
            .iter()
            .find(|v| v.causality == "input")
            .expect("an input")
            .vr;
        let inst = instantiate(&api, "dd");
        initialize(&inst);
        let sink = inst.log().unwrap().clone();
        let mut dv = [f64::NAN];
        let s = inst.get_directional_derivative(&[out], &[input], &[1.0], &mut dv);
        assert_eq!(s, Status::Ok, "{id}: {:?}", sink.records());
        assert!(dv[0].is_finite(), "{id}: {dv:?}");
        assert_log_clean(&inst);
        assert_eq!(inst.do_step(0.0, 1e-3, true), Status::Ok, "{id}");
        assert_log_clean(&inst);
    }
}

#[test]
fn capability_flags_match_the_implementation() {
    for (id, _) in FMUS {
        let committed = workspace_root()
            .join("export/model-description")
            .join(format!("{id}.xml"));
        let xml = std::fs::read_to_string(&committed)
            .unwrap_or_else(|e| panic!("{}: {e}", committed.display()));
        check_flags(id, &committed.display().to_string(), &xml);
        let api = api(id);
        check_flags(
            id,
            &format!("{id} (the library's own XML)"),
            api.model_description(),
        );
        // The binary and the committed XML agree on the GUID (else every master refuses it).
        let root = parse_xml(&xml).unwrap();
        assert_eq!(
            root.attr("guid"),
            Some(api.guid().as_str()),
            "{id}: committed XML and built library differ"
        );
    }
}
