//! Stale, freed and foreign handles under valgrind memcheck (the memory side of the handle and
//! FMU-state cases of tests/hardening.rs): the release-built FMUs recognise them without reading
//! or freeing memory that is not theirs, and deserializing into an existing state leaks nothing;
//! a Model Exchange instance's states, derivatives, directional derivatives and FMU states neither.
//! See src/bin/hostile_handles.rs.
#![forbid(unsafe_code)]

use conformance::{memcheck, no_definite_leak};

#[test]
fn hostile_handles_cause_no_invalid_access_and_no_leak() {
    let (code, report) = memcheck(env!("CARGO_BIN_EXE_hostile_handles"), &[]);
    for case in [
        "state_freed_twice",
        "state_of_another_fmu",
        "component_of_another_fmu",
        "freed_component",
        "deserialize_into_a_state",
        "model_exchange",
    ] {
        assert!(
            report.contains(&format!("hostile_handles: {case} OK")),
            "{case} did not pass:\n{report}"
        );
    }
    assert!(
        report.contains("ERROR SUMMARY: 0 errors"),
        "memcheck errors:\n{report}"
    );
    assert!(no_definite_leak(&report), "definite leaks:\n{report}");
    assert_eq!(code, Some(0), "valgrind:\n{report}");
    let summary = report
        .lines()
        .filter(|l| l.contains("ERROR SUMMARY") || l.contains("definitely lost"));
    for l in summary {
        println!("{l}");
    }
}
