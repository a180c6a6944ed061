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

type Case = fn(&str) -> Result<(), String>;

const CASES: [(&str, Case); 5] = [
    ("state_freed_twice", state_freed_twice),
    ("state_of_another_fmu", state_of_another_fmu),
    ("component_of_another_fmu", component_of_another_fmu),
    ("freed_component", freed_component),
    ("deserialize_into_a_state", deserialize_into_a_state),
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
