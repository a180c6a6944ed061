//! `hostile_handles [CASE]`: the handle abuses of a hostile master (tests/hardening.rs) on every
//! FMU, meant to run under valgrind (tests/handles_valgrind.rs): free an FMU state twice, set and
//! serialize a freed state, use a state of another FMU, call with a component of another FMU and
//! with a freed component, and deserialize 1000 times into an existing state. Each call must answer fmi2Error (or, for
//! fmi2FreeInstance, be ignored) without valgrind seeing an invalid read, write or free, or a
//! leak. CASE (one of the names below) runs one abuse only; exit code 2 names a wrong status.
#![forbid(unsafe_code)]

use conformance::*;

const H: f64 = 1e-3;

fn check(id: &str, what: &str, got: Status, want: Status) -> Result<(), String> {
    if got == want {
        Ok(())
    } else {
        Err(format!("{id}: {what}: got {got:?}, expected {want:?}"))
    }
}

fn ready(id: &str) -> Instance {
    let inst = instantiate(&api(id), "hostile");
    initialize(&inst);
    inst
}

fn other(id: &str) -> &'static str {
    FMUS.iter().map(|(i, _)| *i).find(|i| *i != id).unwrap()
}

/// set, size and free of the state at `address` are all refused by `inst`.
fn refused_everywhere(id: &str, inst: &Instance, address: usize, what: &str) -> Result<(), String> {
    let forged = FmuState::forge(address, inst);
    let size = inst.serialized_fmu_state_size(&forged).0;
    check(
        id,
        &format!("set {what}"),
        inst.set_fmu_state(&forged),
        Status::Error,
    )?;
    check(id, &format!("size of {what}"), size, Status::Error)?;
    let freed = inst.free_fmu_state(&mut Some(forged));
    check(id, &format!("free {what}"), freed, Status::Error)
}

fn state_freed_twice(id: &str) -> Result<(), String> {
    let inst = ready(id);
    let mut state = Some(new_state(&inst));
    let address = state.as_ref().unwrap().address();
    check(id, "free", inst.free_fmu_state(&mut state), Status::Ok)?;
    refused_everywhere(id, &inst, address, "a freed state")?;
    check(id, "step after", inst.do_step(0.0, H, true), Status::Ok)
}

fn state_of_another_fmu(id: &str) -> Result<(), String> {
    let inst = ready(id);
    let foreign = ready(other(id));
    let mut theirs = Some(new_state(&foreign));
    let address = theirs.as_ref().unwrap().address();
    refused_everywhere(id, &inst, address, "another FMU's state")?;
    check(id, "free", foreign.free_fmu_state(&mut theirs), Status::Ok)
}

fn component_of_another_fmu(id: &str) -> Result<(), String> {
    let foreign = ready(other(id));
    let forged = api(id).forged_instance(foreign.address());
    check(id, "step", forged.do_step(0.0, H, true), Status::Error)?;
    check(id, "get", forged.get_real(&[0], &mut [0.0]), Status::Error)?;
    let mut state = None;
    check(
        id,
        "get state",
        forged.get_fmu_state(&mut state),
        Status::Error,
    )?;
    forged.free_forged();
    check(
        id,
        "theirs still steps",
        foreign.do_step(0.0, H, true),
        Status::Ok,
    )
}

fn freed_component(id: &str) -> Result<(), String> {
    let inst = ready(id);
    let address = inst.address();
    drop(inst);
    let stale = api(id).forged_instance(address);
    check(id, "step", stale.do_step(0.0, H, true), Status::Error)?;
    check(id, "set", stale.set_real(&[0], &[0.0]), Status::Error)?;
    check(id, "reset", stale.reset(), Status::Error)?;
    stale.free_forged();
    Ok(())
}

fn deserialize_into_a_state(id: &str) -> Result<(), String> {
    let inst = ready(id);
    let mut state = new_state(&inst);
    let bytes = inst
        .serialize_fmu_state(&state)
        .map_err(|s| format!("{id}: {s:?}"))?;
    for _ in 0..1000 {
        let s = inst.deserialize_fmu_state_into(&bytes, &mut state);
        check(id, "deserialize into", s, Status::Ok)?;
    }
    check(
        id,
        "free",
        inst.free_fmu_state(&mut Some(state)),
        Status::Ok,
    )
}

/// A Model Exchange instance worked as an integrator and a linearizer work it: states set,
/// derivatives, event indicators and directional derivatives read 200 times (the derivative's
/// scratch copy of the model is made once and reused), some refused, an FMU state taken,
/// serialized, deserialized into and set in continuous-time mode, then freed with the instance.
fn model_exchange(id: &str) -> Result<(), String> {
    use conformance::me::{counts, me_instance_in, states_and_derivatives};
    use conformance::phase::Phase;
    let (_, inst) = me_instance_in(id, "hostile-me", Phase::ContinuousTimeMode);
    let (nx, ni) = counts(inst.api());
    let (states, derivatives) = states_and_derivatives(inst.api());
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    let mut z = vec![0.0; ni];
    check(
        id,
        "get states",
        inst.get_continuous_states(&mut x),
        Status::Ok,
    )?;
    let input = api_and_vars(id)
        .1
        .list
        .iter()
        .find(|v| v.causality == "input")
        .expect("an input")
        .vr;
    for k in 0..200 {
        if let Some(first) = x.first_mut() {
            *first += 1e-6;
        }
        check(id, "set time", inst.set_time(1e-4 * k as f64), Status::Ok)?;
        check(id, "set states", inst.set_continuous_states(&x), Status::Ok)?;
        check(id, "derivatives", inst.get_derivatives(&mut dx), Status::Ok)?;
        check(
            id,
            "indicators",
            inst.get_event_indicators(&mut z),
            Status::Ok,
        )?;
        let (known, unknown) = (
            states.first().copied().unwrap_or(input),
            derivatives.first(),
        );
        let unknown = unknown
            .copied()
            .unwrap_or_else(|| api_and_vars(id).1.real_outputs()[0]);
        let mut out = [0.0];
        check(
            id,
            "DD",
            inst.get_directional_derivative(&[unknown], &[known], &[1.0], &mut out),
            Status::Ok,
        )?;
        check(
            id,
            "DD of a parameter",
            inst.get_directional_derivative(&[unknown], &[0], &[1.0], &mut out),
            Status::Error,
        )?;
    }
    let mut state = new_state(&inst);
    let bytes = inst
        .serialize_fmu_state(&state)
        .map_err(|s| format!("{id}: serialize: {s:?}"))?;
    for _ in 0..100 {
        let s = inst.deserialize_fmu_state_into(&bytes, &mut state);
        check(id, "deserialize into", s, Status::Ok)?;
    }
    check(id, "set state", inst.set_fmu_state(&state), Status::Ok)?;
    check(
        id,
        "derivatives after",
        inst.get_derivatives(&mut dx),
        Status::Ok,
    )?;
    check(
        id,
        "free state",
        inst.free_fmu_state(&mut Some(state)),
        Status::Ok,
    )?;
    inst.free();
    Ok(())
}

type Case = fn(&str) -> Result<(), String>;

const CASES: [(&str, Case); 6] = [
    ("state_freed_twice", state_freed_twice),
    ("state_of_another_fmu", state_of_another_fmu),
    ("component_of_another_fmu", component_of_another_fmu),
    ("freed_component", freed_component),
    ("deserialize_into_a_state", deserialize_into_a_state),
    ("model_exchange", model_exchange),
];

fn main() {
    let only = std::env::args().nth(1);
    for (name, case) in CASES {
        if only.as_deref().is_some_and(|o| o != name) {
            continue;
        }
        for (id, _) in FMUS {
            if let Err(e) = case(id) {
                eprintln!("hostile_handles: {name}: {e}");
                std::process::exit(2);
            }
        }
        println!("hostile_handles: {name} OK");
    }
}
