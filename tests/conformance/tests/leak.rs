//! No leaks: 1000 instantiate..free cycles per FMU (see src/bin/leak_cycles.rs) under valgrind
//! memcheck, with a control run that leaks one instance on purpose to show the check bites.
#![forbid(unsafe_code)]

use conformance::{memcheck, no_definite_leak};

const CYCLES: &str = "1000";

fn leak_cycles(args: &[&str]) -> (Option<i32>, String) {
    memcheck(env!("CARGO_BIN_EXE_leak_cycles"), args)
}

#[test]
fn instantiate_step_state_free_cycles_leak_nothing() {
    let (code, report) = leak_cycles(&[CYCLES]);
    assert_eq!(code, Some(0), "valgrind found errors or leaks:\n{report}");
    assert!(no_definite_leak(&report), "definite leaks:\n{report}");
    assert!(
        !report.contains("indirectly lost:")
            || report.contains("indirectly lost: 0 bytes in 0 blocks"),
        "indirect leaks:\n{report}"
    );
    assert!(
        report.contains("ERROR SUMMARY: 0 errors"),
        "memcheck errors:\n{report}"
    );
    for (id, _) in conformance::FMUS {
        assert!(
            report.contains(&format!("leak_cycles: {id}: {CYCLES} cycles OK")),
            "{id} did not finish:\n{report}"
        );
    }
}

#[test]
fn the_leak_check_detects_a_leaked_instance() {
    let (code, report) = leak_cycles(&["1", "--leak-on-purpose"]);
    assert!(
        report.contains("leaked one instance and its FMU state on purpose"),
        "{report}"
    );
    assert_eq!(
        code,
        Some(9),
        "valgrind did not flag the deliberate leak:\n{report}"
    );
    assert!(
        !no_definite_leak(&report),
        "the deliberate leak was not reported as definitely lost:\n{report}"
    );
}
