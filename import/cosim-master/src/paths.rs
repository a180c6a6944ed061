//! The files a run writes (`--out`, `--initial-values`) must be neither an input `--fmu` nor
//! each other, however they are spelled: checked before anything is loaded or written.
//!
//! Two paths name the same file if they resolve to the same absolute path (symlinks followed,
//! also a dangling one, whose target `File::create` would create) or, on Unix, if both exist
//! with the same device and inode (hard links, bind mounts).

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};

/// What identifies the file a path names.
struct Identity {
    resolved: PathBuf,
    /// (device, inode) where the file exists (Unix only).
    inode: Option<(u64, u64)>,
}

impl Identity {
    fn of(path: &Path) -> Identity {
        Identity {
            resolved: resolve(path, 0),
            inode: inode(path),
        }
    }

    fn same(&self, other: &Identity) -> bool {
        self.resolved == other.resolved || (self.inode.is_some() && self.inode == other.inode)
    }
}

#[cfg(unix)]
fn inode(path: &Path) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

#[cfg(not(unix))]
fn inode(_: &Path) -> Option<(u64, u64)> {
    None
}

/// The absolute path of `path` with every symlink resolved, as far as the file system allows: a
/// path that does not exist (a file to be created) is its resolved directory joined with its
/// name; a dangling symlink is its target resolved.
fn resolve(path: &Path, depth: u32) -> PathBuf {
    if let Ok(canonical) = fs::canonicalize(path) {
        return canonical;
    }
    // Linux gives up after 40 links too; a loop is then compared as spelled.
    if depth < 40 {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if let Ok(target) = fs::read_link(path) {
            return resolve(&dir.join(target), depth + 1);
        }
        if let (Some(_), Some(name)) = (path.parent(), path.file_name()) {
            return resolve(dir, depth + 1).join(name);
        }
    }
    std::path::absolute(path).unwrap_or_else(|_| path.to_owned())
}

/// Refuse an output that is an input FMU or the other output.
pub fn check_outputs(
    inputs: &[(&str, &Path)],
    out: &Path,
    initial_values: Option<&Path>,
) -> Result<()> {
    let outputs: Vec<(&str, &Path, Identity)> = std::iter::once(("--out", out))
        .chain(initial_values.map(|p| ("--initial-values", p)))
        .map(|(opt, p)| (opt, p, Identity::of(p)))
        .collect();
    for (input_opt, fmu) in inputs {
        let input = Identity::of(fmu);
        for (opt, p, output) in &outputs {
            if output.same(&input) {
                bail!(
                    "{opt} {} is the same file as {input_opt} {}: an output may not overwrite an \
                     input",
                    p.display(),
                    fmu.display()
                );
            }
        }
    }
    if let [(_, out, a), (_, iv, b)] = &outputs[..] {
        if a.same(b) {
            bail!(
                "--initial-values {} is the same file as --out {}: the two outputs must be \
                 different files",
                iv.display(),
                out.display()
            );
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(fmu: &Path, out: &Path, iv: Option<&Path>) -> Result<()> {
        check_outputs(&[("--fmu", fmu)], out, iv)
    }

    #[test]
    fn aliases_of_an_input_or_of_the_other_output_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let fmu = d.join("A.fmu");
        fs::write(&fmu, b"PK").unwrap();
        fs::create_dir(d.join("sub")).unwrap();
        let dotted = d.join("sub/../A.fmu");
        let refused = |out: &Path, iv: Option<&Path>, what: &str| {
            let e = check(&fmu, out, iv).unwrap_err().to_string();
            assert!(e.contains(what), "{}: {e}", out.display());
        };
        refused(&fmu, None, "--out");
        refused(&dotted, None, "is the same file as --fmu");
        #[cfg(unix)]
        {
            let link = d.join("link.csv");
            std::os::unix::fs::symlink("A.fmu", &link).unwrap();
            refused(&link, None, "--out");
            let hard = d.join("hard.csv");
            fs::hard_link(&fmu, &hard).unwrap();
            refused(&hard, None, "--out");
            refused(Path::new("r.csv"), Some(&hard), "--initial-values");
            // Two dangling links to one file still to be created.
            std::os::unix::fs::symlink("new.csv", d.join("l1")).unwrap();
            std::os::unix::fs::symlink(d.join("sub/../new.csv"), d.join("l2")).unwrap();
            refused(&d.join("l1"), Some(&d.join("l2")), "same file as --out");
        }
        refused(
            &d.join("r.csv"),
            Some(&d.join("sub/../r.csv")),
            "same file as --out",
        );
        // Distinct files pass, existing or not.
        check(&fmu, &d.join("r.csv"), Some(&d.join("iv.csv"))).unwrap();
        check(&fmu, &d.join("sub"), None).unwrap();
    }
}
