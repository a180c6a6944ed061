//! Every fmi2 function is exported, the unsupported ones answer fmi2Error with a message, and the
//! capability flags of every modelDescription.xml say so.
#![forbid(unsafe_code)]

use conformance::*;

/// The FMI 2.0 standard's common and co-simulation functions (fmi2Functions.h), written out here
/// independently of the loader's list.
const STANDARD: [&str; 34] = [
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
fn every_common_and_cosimulation_function_is_exported() {
    let mut loader_list: Vec<&str> = FMI2_CS_FUNCTIONS.to_vec();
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
        assert!(missing.is_empty(), "{id} does not export {missing:?}");
        // Model-exchange functions are not part of a CS-only FMU.
        assert!(
            !api.library().has_symbol("fmi2GetDerivatives"),
            "{id} exports a Model Exchange function"
        );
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
        let calls: [Call<'_>; 4] = [
            (
                "fmi2SetRealInputDerivatives",
                Box::new(|| inst.set_real_input_derivatives(&[input], &[1], &[0.5])),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                Box::new(|| inst.get_real_output_derivatives(&[out], &[1], &mut [0.0])),
            ),
            (
                "fmi2GetDirectionalDerivative",
                Box::new(|| inst.get_directional_derivative(&[out], &[input], &[1.0], &mut [0.0])),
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

fn check_flags(origin: &str, xml: &str) {
    let root = parse_xml(xml).unwrap_or_else(|e| panic!("{origin}: {e}"));
    assert_eq!(root.attr("fmiVersion"), Some("2.0"), "{origin}");
    assert!(
        root.child("ModelExchange").is_none(),
        "{origin}: co-simulation only"
    );
    let cs = root
        .child("CoSimulation")
        .unwrap_or_else(|| panic!("{origin}: no CoSimulation"));
    for (flag, want) in [
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("providesDirectionalDerivative", "false"),
        ("canRunAsynchronuously", "false"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("needsExecutionTool", "false"),
    ] {
        assert_eq!(cs.attr(flag), Some(want), "{origin}: CoSimulation/@{flag}");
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
        check_flags(&committed.display().to_string(), &xml);
        let api = api(id);
        check_flags(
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
