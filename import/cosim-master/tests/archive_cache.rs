//! The binary cache: where it is (a relative or empty setting still works), how its files are
//! protected, and that an entry written over, truncated or replaced by a link is never
//! loaded but reported and rewritten.

mod common;
mod crafted;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::fixture_fmu;
use crafted::{is_empty, master_in, one_step, scratch_and_tmp};

/// The cache's entries for library `file` in `dir` (every file whose name ends in `-<file>`).
fn entries(dir: &Path, file: &str) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().ends_with(&format!("-{file}")))
        .collect();
    out.sort();
    out
}

fn run(cmd: &mut Command, fmu: &Path, root: &Path) -> (i32, String) {
    let (code, stdout, stderr) = one_step(cmd, fmu, &root.join("out.csv"), &[]);
    assert!(!stderr.contains("panicked"), "{stderr}");
    (code, format!("{stdout}{stderr}"))
}

/// A run of the fixture plant in `root` with COSIM_MASTER_CACHE=`cache` succeeds without the
/// cache, with the warning "binary cache not used: `why`"; `what` names the case.
fn runs_without_the_cache(root: &Path, tmp: &Path, cache: &Path, why: &str, what: &str) {
    let plant = fixture_fmu("Plant");
    let (code, text) = run(&mut master_in(root, tmp, Some(cache)), &plant, root);
    assert_eq!(code, 0, "{what}:\n{text}");
    let warning = format!("warning: binary cache not used: {why}");
    assert!(
        text.contains(&warning),
        "{what}: no '{warning}' in:\n{text}"
    );
}

#[test]
fn a_relative_or_empty_cache_setting_still_runs() {
    let plant = fixture_fmu("Plant");
    let (root, tmp) = scratch_and_tmp("cache-relative");

    // COSIM_MASTER_CACHE=rel: the cache is ./rel, taken from the current directory.
    let mut cmd = master_in(&root, &tmp, Some(Path::new("rel")));
    let (code, text) = run(&mut cmd, &plant, &root);
    assert_eq!(code, 0, "COSIM_MASTER_CACHE=rel:\n{text}");
    assert_eq!(entries(&root.join("rel"), "Plant.so").len(), 1);
    assert!(is_empty(&tmp));

    // XDG_CACHE_HOME empty or relative is ignored (the XDG rule): $HOME/.cache is used.
    for (k, xdg) in ["", "relxdg"].into_iter().enumerate() {
        let home = root.join(format!("home{k}"));
        let mut cmd = master_in(&root, &tmp, None);
        cmd.env_remove("COSIM_MASTER_CACHE")
            .env("XDG_CACHE_HOME", xdg)
            .env("HOME", &home);
        let (code, text) = run(&mut cmd, &plant, &root);
        assert_eq!(code, 0, "XDG_CACHE_HOME='{xdg}':\n{text}");
        let dir = home.join(".cache/cosim-master");
        assert_eq!(entries(&dir, "Plant.so").len(), 1, "{}", dir.display());
        assert!(!root.join("cosim-master").exists() && !root.join("relxdg").exists());
    }

    // A cache that cannot be made (a file is in the way): a warning, then as without one.
    let blocker = root.join("a-file");
    std::fs::write(&blocker, b"user data").unwrap();
    let why = format!("cannot create cache directory {}", blocker.display());
    runs_without_the_cache(&root, &tmp, &blocker, &why, "COSIM_MASTER_CACHE=a file");
    assert_eq!(std::fs::read(&blocker).unwrap(), b"user data");
    assert!(is_empty(&tmp));

    // A relative HOME and no XDG_CACHE_HOME: no cache, the binary is extracted.
    let mut cmd = master_in(&root, &tmp, None);
    cmd.env_remove("COSIM_MASTER_CACHE")
        .env_remove("XDG_CACHE_HOME")
        .env("HOME", "relhome");
    let (code, text) = run(&mut cmd, &plant, &root);
    assert_eq!(code, 0, "HOME=relhome:\n{text}");
    assert!(!root.join("relhome").exists());
}

#[cfg(unix)]
fn mode(p: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    std::fs::symlink_metadata(p).unwrap().permissions().mode() & 0o7777
}

#[cfg(unix)]
fn set_mode(p: &Path, m: u32) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(p, std::fs::Permissions::from_mode(m)).unwrap();
}

#[cfg(unix)]
#[test]
fn a_tampered_cache_entry_is_never_loaded() {
    let (plant, gain) = (fixture_fmu("Plant"), fixture_fmu("Gain"));
    let (root, tmp) = scratch_and_tmp("cache-tamper");
    let cache = root.join("cache");
    let cmd = || master_in(&root, &tmp, Some(&cache));

    let (code, text) = run(&mut cmd(), &plant, &root);
    assert_eq!(code, 0, "{text}");
    let listed = entries(&cache, "Plant.so");
    assert_eq!(listed.len(), 1, "{listed:?}");
    let entry = listed[0].clone();
    let good = std::fs::read(&entry).unwrap();

    // The Gain fixture's library: a valid library that a careless cache would load as Plant.
    let gain_lib = {
        use std::io::Read;
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&gain).unwrap()).unwrap();
        let mut f = zip.by_name("binaries/linux64/Gain.so").unwrap();
        let mut v = Vec::new();
        f.read_to_end(&mut v).unwrap();
        v
    };
    let decoy = root.join("decoy.so");
    std::fs::write(&decoy, &gain_lib).unwrap();
    let mut flipped = good.clone();
    let middle = flipped.len() / 2;
    flipped[middle] ^= 0x40;

    type Tamper<'a> = Box<dyn Fn(&Path) + 'a>;
    let cases: Vec<(&str, Tamper, &str)> = vec![
        (
            "one byte flipped in place",
            Box::new(|e: &Path| {
                set_mode(e, 0o600);
                std::fs::write(e, &flipped).unwrap();
            }),
            "does not match the SHA-256 in its name",
        ),
        (
            "another library written over it",
            Box::new(|e: &Path| {
                set_mode(e, 0o600);
                std::fs::write(e, &gain_lib).unwrap();
            }),
            // Built from the same source, it has the same size.
            "does not match the SHA-256 in its name",
        ),
        (
            "truncated",
            Box::new(|e: &Path| {
                set_mode(e, 0o600);
                std::fs::write(e, b"").unwrap();
            }),
            "has 0 bytes, the archive's entry",
        ),
        (
            "replaced by a link to another library",
            Box::new(|e: &Path| {
                std::fs::remove_file(e).unwrap();
                std::os::unix::fs::symlink(&decoy, e).unwrap();
            }),
            "is a symbolic link",
        ),
        (
            "replaced by a named pipe",
            Box::new(|e: &Path| {
                std::fs::remove_file(e).unwrap();
                let made = Command::new("mkfifo").arg(e).status().unwrap();
                assert!(made.success());
            }),
            "is not a regular file",
        ),
        (
            "made writable by others",
            Box::new(|e: &Path| set_mode(e, 0o666)),
            "is writable by others",
        ),
    ];
    for (what, tamper, why) in cases {
        tamper(&entry);
        let (code, text) = run(&mut cmd(), &plant, &root);
        assert!(
            text.contains(&format!("warning: cache entry {}", entry.display()))
                && text.contains(why)
                && text.contains("replaced"),
            "{what}: wanted '{why}' in (exit code {code}):\n{text}"
        );
        assert_eq!(code, 0, "{what}:\n{text}");
        // Rewritten from the archive: a regular file again, the right bytes, private.
        assert_eq!(entries(&cache, "Plant.so"), vec![entry.clone()], "{what}");
        assert!(!std::fs::symlink_metadata(&entry)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&entry).unwrap(), good, "{what}");
        assert_eq!(mode(&entry), 0o500, "{what}");
        // The plant ran, not the decoy: one step of x' = -x from 1 (10 Euler substeps).
        let csv = common::Csv::read(&root.join("out.csv"));
        let x = csv.col("Plant.x");
        let want = (1.0f64 - 0.01).powi(10);
        assert!((x[1] - want).abs() < 1e-12, "{what}: Plant.x = {x:?}");
        assert_eq!(
            std::fs::read(&decoy).unwrap(),
            gain_lib,
            "the decoy was written to"
        );
        assert!(is_empty(&tmp));
    }
    // Private: the directory 0700, the entry readable (and executable) by its owner only;
    // nothing half-written left behind.
    assert_eq!(mode(&cache), 0o700);
    assert_eq!(mode(&entry), 0o500);
    assert_eq!(std::fs::read_dir(&cache).unwrap().count(), 1);
    // A second, clean run says nothing about the cache.
    let (code, text) = run(&mut cmd(), &plant, &root);
    assert_eq!(code, 0, "{text}");
    assert!(!text.contains("warning"), "{text}");
}

#[cfg(unix)]
#[test]
fn a_cache_directory_others_can_write_to_is_not_used() {
    let (root, tmp) = scratch_and_tmp("cache-shared");
    let cache = root.join("shared");
    std::fs::create_dir_all(&cache).unwrap();
    set_mode(&cache, 0o777);
    let why = format!(
        "cache directory {} is writable by others (mode 777)",
        cache.display()
    );
    runs_without_the_cache(&root, &tmp, &cache, &why, "a shared cache directory");
    assert!(
        is_empty(&cache),
        "an entry was written into a shared directory"
    );
    assert_eq!(mode(&cache), 0o777, "the user's directory was changed");
    assert!(is_empty(&tmp));
}
