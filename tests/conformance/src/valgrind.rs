//! valgrind memcheck for the tests that check memory (tests/leak.rs, tests/handles_valgrind.rs).

use crate::{library_path, FMUS};

/// Where the valgrind tests expect memcheck.
pub const VALGRIND: &str = "/usr/bin/valgrind";

/// Runs `binary args` under valgrind memcheck (full leak check; exit code 9 on any memory error
/// or definite/indirect leak) and returns its exit code and the whole report.
pub fn memcheck(binary: &str, args: &[&str]) -> (Option<i32>, String) {
    assert!(
        std::path::Path::new(VALGRIND).is_file(),
        "{VALGRIND} not found: install it (apt-get install valgrind; scripts/setup.sh does it)"
    );
    // Make sure the FMU libraries exist before blaming valgrind.
    for (id, _) in FMUS {
        library_path(id);
    }
    let out = std::process::Command::new(VALGRIND)
        .args([
            "--leak-check=full",
            "--error-exitcode=9",
            "--errors-for-leak-kinds=definite,indirect",
        ])
        .arg(binary)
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

/// Whether a memcheck report shows no definite leak.
pub fn no_definite_leak(report: &str) -> bool {
    report.contains("definitely lost: 0 bytes in 0 blocks")
        || report.contains("no leaks are possible")
}
