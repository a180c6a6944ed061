//! `leak_cycles [CYCLES] [--leak-on-purpose]` (default 1000): on every FMU, CYCLES times
//! instantiate, set up, initialize, 10 steps with inputs set, get every Real output, an FMU state
//! got, serialized, deserialized, restored and freed (both copies), an illegal call (error path
//! with a logged message), terminate, free. Run it under valgrind to find leaks (tests/leak.rs
//! does). `--leak-on-purpose` finally loses one instance without fmi2FreeInstance (its FMU state
//! with it), so that the harness can check that valgrind really sees a leak.
#![forbid(unsafe_code)]

use conformance::*;

fn cycle(
    api: &std::sync::Arc<Fmi2Api>,
    vars: &Vars,
    outputs: &[u32],
    inputs: &[u32],
    k: usize,
) -> Result<(), String> {
    let check = |what: &str, s: Status| {
        if s == Status::Ok {
            Ok(())
        } else {
            Err(format!("{what}: {s:?}"))
        }
    };
    let sink = LogSink::new();
    let inst = api
        .instantiate_default(&format!("leak{k}"), &sink)
        .ok_or("fmi2Instantiate returned NULL")?;
    check(
        "fmi2SetDebugLogging",
        inst.set_debug_logging(true, &["logEvents"]),
    )?;
    check(
        "fmi2SetupExperiment",
        inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)),
    )?;
    check(
        "fmi2EnterInitializationMode",
        inst.enter_initialization_mode(),
    )?;
    check(
        "fmi2ExitInitializationMode",
        inst.exit_initialization_mode(),
    )?;
    let mut t = 0.0;
    let h = 1e-3;
    for i in 0..10 {
        let u: Vec<f64> = inputs
            .iter()
            .map(|_| 0.01 * (i as f64 * 0.3).sin())
            .collect();
        check("fmi2SetReal", inst.set_real(inputs, &u))?;
        check("fmi2DoStep", inst.do_step(t, h, false))?;
        t += h;
    }
    let y = inst
        .reals(outputs)
        .map_err(|s| format!("fmi2GetReal: {s:?}"))?;
    if y.iter().any(|v| !v.is_finite()) {
        return Err(format!("non-finite output {y:?}"));
    }
    let mut state = None;
    check("fmi2GetFMUstate", inst.get_fmu_state(&mut state))?;
    let st = state.as_ref().ok_or("no FMU state")?;
    let bytes = inst
        .serialize_fmu_state(st)
        .map_err(|s| format!("fmi2SerializeFMUstate: {s:?}"))?;
    let (s, copy) = inst.deserialize_fmu_state(&bytes);
    check("fmi2DeSerializeFMUstate", s)?;
    let mut copy = copy;
    check(
        "fmi2SetFMUstate",
        inst.set_fmu_state(copy.as_ref().ok_or("no state")?),
    )?;
    check("fmi2FreeFMUstate", inst.free_fmu_state(&mut copy))?;
    check("fmi2FreeFMUstate", inst.free_fmu_state(&mut state))?;
    // An error path: a refused value, logged.
    let param = vars
        .list
        .iter()
        .find(|v| v.causality == "parameter" && v.ty == Type::Real)
        .ok_or("no parameter")?;
    if inst.set_real(&[param.vr], &[f64::NAN]) != Status::Error {
        return Err("a NaN parameter in StepComplete was not refused".into());
    }
    check("fmi2Terminate", inst.terminate())?;
    inst.free();
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let leak_on_purpose = args.iter().any(|a| a == "--leak-on-purpose");
    let cycles: usize = args
        .iter()
        .find(|a| !a.starts_with("--"))
        .map_or(1000, |a| a.parse().expect("CYCLES must be a number"));
    for (id, _) in FMUS {
        let api = api(id);
        let vars = Vars::of(&api);
        let outputs = vars.real_outputs();
        let inputs: Vec<u32> = vars
            .list
            .iter()
            .filter(|v| v.causality == "input" && v.ty == Type::Real && !v.name.ends_with("_ref"))
            .map(|v| v.vr)
            .collect();
        for k in 0..cycles {
            if let Err(e) = cycle(&api, &vars, &outputs, &inputs, k) {
                eprintln!("leak_cycles: {id}, cycle {k}: {e}");
                std::process::exit(2);
            }
        }
        println!("leak_cycles: {id}: {cycles} cycles OK");
    }
    if leak_on_purpose {
        leak_one_instance();
        println!("leak_cycles: leaked one instance and its FMU state on purpose");
    }
}

/// fmi2FreeInstance frees the instance's FMU states too, so the deliberate leak is an instance
/// that is never freed (its handle is leaked and the pointer to it dropped).
#[inline(never)]
fn leak_one_instance() {
    let api = api(FMUS[0].0);
    let inst = instantiate(&api, "leaky");
    let mut state = None;
    assert_eq!(inst.get_fmu_state(&mut state), Status::Ok);
    let _ = state;
    let _ = Box::leak(Box::new(inst));
}
