//! No leaks: 1000 instantiate..free cycles per FMU (see src/bin/leak_cycles.rs) under valgrind
//! memcheck, with a control run that leaks one instance on purpose to show the check bites.
#![forbid(unsafe_code)]

use std::path::Path;
use std::process::Command;

const VALGRIND: &str = "/usr/bin/valgrind";
const CYCLES: &str = "1000";

fn memcheck(args: &[&str]) -> (Option<i32>, String) {
    assert!(
        Path::new(VALGRIND).is_file(),
        "{VALGRIND} not found: install it (apt-get install valgrind; scripts/setup.sh does it)"
    );
    // Make sure the FMU libraries exist before blaming valgrind.
    for (id, _) in conformance::FMUS {
        conformance::library_path(id);
    }
    let out = Command::new(VALGRIND)
        .args([
            "--leak-check=full",
            "--error-exitcode=9",
            "--errors-for-leak-kinds=definite,indirect",
        ])
        .arg(env!("CARGO_BIN_EXE_leak_cycles"))
        .args(args)
        .output()
        .expect("valgrind runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.code(), text)
}

fn no_definite_leak(report: &str) -> bool {
    report.contains("definitely lost: 0 bytes in 0 blocks")
        || report.contains("no leaks are possible")
}

#[test]
fn instantiate_step_state_free_cycles_leak_nothing() {
    let (code, report) = memcheck(&[CYCLES]);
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
    let (code, report) = memcheck(&["1", "--leak-on-purpose"]);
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
