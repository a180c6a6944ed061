//! Names taken from an archive never lead a file operation out of the master's own
//! temporary and cache directories: a crafted modelIdentifier or resources/ entry is refused,
//! by name, before anything is written, and a sentinel file where a `../` path points stays
//! byte for byte as it was.

mod common;
mod crafted;

use std::path::Path;

use common::{fixture_fmu, scratch};
use crafted::{
    is_empty, master_in, one_step, read_entries, snapshot, with_model_identifier, write_zip, Entry,
};

const SENTINEL: &[u8] = b"ssh-ed25519 AAAAC3NzaC1lZDI1NTE5AAAAIsentinel user@host\n";

/// A scratch tree: tmp/ (TMPDIR), cache/ (COSIM_MASTER_CACHE), fmus/, out/, and victim/ with the
/// sentinel `authorized_keys.so` that `../../../../victim/authorized_keys` points at from the
/// master's library folder (TMPDIR/cosim-masterXXXX/binaries/linux64).
fn tree(name: &str) -> (std::path::PathBuf, std::path::PathBuf, std::path::PathBuf) {
    let root = scratch(name);
    for d in ["tmp", "cache", "fmus", "victim", "out"] {
        std::fs::create_dir_all(root.join(d)).unwrap();
    }
    std::fs::write(root.join("victim/authorized_keys.so"), SENTINEL).unwrap();
    std::fs::write(root.join("victim/authorized_keys"), SENTINEL).unwrap();
    (root.clone(), root.join("tmp"), root.join("cache"))
}

/// Run the master on `fmu` and check it refused the archive with `message` and touched
/// nothing outside its temporary and cache directories (and left its temporary one empty).
fn refused_untouched(root: &Path, tmp: &Path, cache: &Path, fmu: &Path, message: &str) {
    // The result file of a run that should not happen is judged by the exit code, not here.
    let results = root.join("out");
    let skip = [tmp, cache, &results];
    let before = snapshot(root, &skip);
    let out = results.join("out.csv");
    let (code, stdout, stderr) = one_step(&mut master_in(root, tmp, Some(cache)), fmu, &out, &[]);
    assert_eq!(
        std::fs::read(root.join("victim/authorized_keys.so"))
            .ok()
            .as_deref(),
        Some(SENTINEL),
        "{}: the sentinel changed; stderr:\n{stderr}",
        fmu.display()
    );
    let after = snapshot(root, &skip);
    assert_eq!(
        before,
        after,
        "{}: files outside tmp/ and cache/ changed",
        fmu.display()
    );
    assert_eq!(
        code,
        1,
        "{}: stdout:\n{stdout}\nstderr:\n{stderr}",
        fmu.display()
    );
    assert!(
        stderr.contains(&fmu.display().to_string()) && stderr.contains(message),
        "{}: wanted '{message}' in:\n{stderr}",
        fmu.display()
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "one line:\n{stderr}");
    assert!(
        is_empty(tmp),
        "{}: the temporary directory was left behind",
        fmu.display()
    );
}

#[test]
fn a_model_identifier_with_a_path_is_refused_and_nothing_outside_is_touched() {
    crafted_identifiers("Plant", "names-identifier");
}

/// The same refusals of an FMI 3.0 archive (its library under binaries/x86_64-linux/).
#[test]
fn fmi3_a_model_identifier_with_a_path_is_refused_and_nothing_outside_is_touched() {
    crafted_identifiers("Plant3", "names-identifier-fmi3");
}

fn crafted_identifiers(fixture: &str, scratch: &str) {
    let plant = fixture_fmu(fixture);
    let (root, tmp, cache) = tree(scratch);
    let entries = read_entries(&plant);
    let absolute = root.join("victim/authorized_keys");
    let absolute = absolute.to_str().unwrap();
    let ids = [
        "../../../../victim/authorized_keys",
        absolute,
        "a/b",
        "..",
        "",
        "Mödel",
        "x y",
        "Plant\\..\\..",
        ".hidden",
    ];
    for (k, id) in ids.iter().enumerate() {
        let mut crafted = with_model_identifier(&entries, "Plant", id);
        if id.starts_with('/') {
            // Also the name a careless master would compute for an absolute identifier.
            let library = crafted
                .iter()
                .find(|e| e.name.ends_with(".so"))
                .unwrap()
                .clone();
            crafted.push(Entry {
                name: format!("/{id}.so"),
                ..library
            });
        }
        let fmu = root.join(format!("fmus/crafted-{k}.fmu"));
        write_zip(&fmu, &crafted);
        // An archive holding an entry that leads out is refused for that entry before its
        // modelIdentifier is read; the others for the identifier.
        let leading_out = crafted
            .iter()
            .find(|e| e.name.starts_with('/') || e.name.split(['/', '\\']).any(|p| p == ".."));
        let message = match leading_out {
            Some(e) => format!("archive entry '{}' leaves the FMU's directory", e.name),
            None => format!(
                "modelIdentifier '{}' is not a safe file name",
                id.escape_debug()
            ),
        };
        refused_untouched(&root, &tmp, &cache, &fmu, &message);
    }
}

#[test]
fn resources_leading_out_or_linking_are_refused_and_nothing_outside_is_touched() {
    crafted_resources("Plant", "linux64", "names-resources");
}

/// The same refusals of an FMI 3.0 archive.
#[test]
fn fmi3_resources_leading_out_or_linking_are_refused_and_nothing_outside_is_touched() {
    crafted_resources("Plant3", "x86_64-linux", "names-resources-fmi3");
}

/// `fixture`'s archive (its library in binaries/`platform`/) with crafted entries.
fn crafted_resources(fixture: &str, platform: &str, scratch: &str) {
    let plant = fixture_fmu(fixture);
    let (root, tmp, cache) = tree(scratch);
    let entries = read_entries(&plant);
    let cases: [(Entry, &str); 5] = [
        (
            Entry::symlink("resources/keys", "../../../../victim/authorized_keys"),
            "archive entry 'resources/keys' is a symbolic link",
        ),
        (
            Entry::symlink("resources/abs", root.join("victim").to_str().unwrap()),
            "archive entry 'resources/abs' is a symbolic link",
        ),
        (
            Entry::stored("resources/../../../victim/authorized_keys", b"x"),
            "archive entry 'resources/../../../victim/authorized_keys' leaves the FMU's directory",
        ),
        (
            Entry::stored("resources//x", b"x"),
            "archive entry 'resources//x' leaves the FMU's directory",
        ),
        (
            Entry::stored("resources/a\\..\\..\\x", b"x"),
            "leaves the FMU's directory",
        ),
    ];
    for (k, (bad, message)) in cases.into_iter().enumerate() {
        let mut crafted = entries.clone();
        crafted.push(Entry::stored("resources/fine.txt", b"1 2 3"));
        crafted.push(bad);
        let fmu = root.join(format!("fmus/resources-{k}.fmu"));
        write_zip(&fmu, &crafted);
        refused_untouched(&root, &tmp, &cache, &fmu, message);
    }
    // The binary itself as a link to a library elsewhere.
    let mut crafted: Vec<Entry> = entries
        .iter()
        .filter(|e| !e.name.ends_with(".so"))
        .cloned()
        .collect();
    let library = format!("binaries/{platform}/Plant.so");
    crafted.push(Entry::symlink(
        &library,
        root.join("victim/authorized_keys.so").to_str().unwrap(),
    ));
    let fmu = root.join("fmus/binary-link.fmu");
    write_zip(&fmu, &crafted);
    let message = format!("archive entry '{library}' is a symbolic link");
    refused_untouched(&root, &tmp, &cache, &fmu, &message);

    // The same archive without the bad entry runs.
    let mut fine = entries;
    fine.push(Entry::stored("resources/fine.txt", b"1 2 3"));
    let fmu = root.join("fmus/fine.fmu");
    write_zip(&fmu, &fine);
    let out = root.join("out.csv");
    let (code, _, stderr) = one_step(&mut master_in(&root, &tmp, Some(&cache)), &fmu, &out, &[]);
    assert_eq!(code, 0, "{stderr}");
    assert!(is_empty(&tmp));
}
