//! A per-user cache of FMU binaries, so that a run does not inflate the same library again: an
//! FMU's binary is most of its archive, and inflating it was most of a short run's start-up.
//!
//! An entry is named `<K>-<D>-<library>`: K is (the first 128 bits of) the SHA-256 of the
//! archive entry's compression method, CRC-32, sizes and compressed bytes (read, not
//! inflated, on every run), so a rebuilt FMU gets a new entry; D is the SHA-256 of the
//! inflated bytes, computed as they were written. Before an entry is used it is opened without
//! following a link and must be a regular file of this user, writable by nobody else, of the
//! archive's uncompressed size, whose SHA-256 is D: one written over, truncated or replaced by
//! a link is reported and rewritten from the archive. The two hashes (2.2 MB for the project's
//! two FMUs, with SHA-NI where the CPU has it) add about 3 ms of CPU to a one-step run (5 to
//! 7 ms before; 14 ms without the cache): the price of not trusting the directory's contents.
//! Entries are written to a temporary file in the directory (mode 0600, then 0500) and
//! renamed, so concurrent runs never see half a file; the import's directory gets a symlink
//! to the entry.
//!
//! The directory is created with mode 0700 and is not used (a warning, then the binary is
//! extracted as without a cache) unless it belongs to the user and is writable by nobody
//! else: whoever can write there could also rename a forged file to match its own D. Someone
//! with the user's own rights is not guarded against (they could as well replace the master).
//!
//! `COSIM_MASTER_CACHE=DIR` moves the cache (relative: to the current directory), `=off` (or
//! empty) disables it; the default is `$XDG_CACHE_HOME/cosim-master`, or
//! `$HOME/.cache/cosim-master` when XDG_CACHE_HOME is unset, empty or relative (the XDG base
//! directory rule: relative paths are ignored); no cache without an absolute HOME. It may be
//! deleted at any time.

use std::ffi::OsString;
use std::fs::{self, File};
use std::io::{self, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use sha2::{Digest, Sha256};

use crate::limits::{Budget, InflateError};

type Archive = zip::ZipArchive<BufReader<File>>;

/// Entries of the same library name unused for this long are removed when a new one is added.
const KEEP: Duration = Duration::from_secs(24 * 3600);

/// Prefix of the temporary files entries are written to.
const PARTIAL: &str = ".partial-";

/// Hex digits of K and of D in an entry's name.
const HEX: usize = 32;

/// Why the cache was not used for an entry.
#[derive(Debug)]
pub enum Trouble {
    /// The archive is refused (over the unpack limit, corrupt): the load fails.
    Refused(anyhow::Error),
    /// The cache cannot be used (not private, unwritable, full): extract instead.
    Unusable(String),
}

/// The cache directory from the environment, None if disabled or there is no home.
pub fn default_dir() -> Option<PathBuf> {
    dir_from(
        std::env::var_os("COSIM_MASTER_CACHE"),
        std::env::var_os("XDG_CACHE_HOME"),
        std::env::var_os("HOME"),
    )
}

/// The rule of [`default_dir`] on given variable values; always an absolute path.
fn dir_from(
    cache: Option<OsString>,
    xdg: Option<OsString>,
    home: Option<OsString>,
) -> Option<PathBuf> {
    match cache {
        Some(v) if v == "off" || v.is_empty() => None,
        Some(v) => std::path::absolute(v).ok(),
        None => {
            let absolute = |v: Option<OsString>| v.map(PathBuf::from).filter(|p| p.is_absolute());
            absolute(xdg)
                .or_else(|| absolute(home).map(|h| h.join(".cache")))
                .map(|d| d.join("cosim-master"))
        }
    }
}

/// Put entry `index` of the archive (the library, whose file name is `target`'s) at `target`
/// as a link to its verified cached copy, made first if needed.
pub fn place(
    zip: &mut Archive,
    index: usize,
    target: &Path,
    dir: &Path,
    budget: &mut Budget,
) -> Result<(), Trouble> {
    let unusable =
        |what: &str, e: &dyn std::fmt::Display| Trouble::Unusable(format!("{what}: {e}"));
    private_dir(dir)?;
    let file_name = target
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    let (name, size, key) = key(zip, index).map_err(Trouble::Refused)?;
    let cached = match find(dir, &key, &file_name, size) {
        Some(path) => {
            budget.charge(&name, size).map_err(Trouble::Refused)?;
            path
        }
        None => write(zip, index, &name, dir, &key, &file_name, budget)?,
    };
    if let Some(parent) = target.parent() {
        fs::create_dir_all(parent)
            .map_err(|e| unusable("cannot create the import directory", &e))?;
    }
    link(&cached, target).map_err(|e| unusable(&format!("cannot link {}", target.display()), &e))
}

/// Create the directory (0700) if needed and check it is private to the user.
fn private_dir(dir: &Path) -> Result<(), Trouble> {
    let shown = dir.display();
    let mut builder = fs::DirBuilder::new();
    builder.recursive(true);
    #[cfg(unix)]
    std::os::unix::fs::DirBuilderExt::mode(&mut builder, 0o700);
    builder
        .create(dir)
        .map_err(|e| Trouble::Unusable(format!("cannot create cache directory {shown}: {e}")))?;
    let meta = fs::metadata(dir)
        .map_err(|e| Trouble::Unusable(format!("cannot read cache directory {shown}: {e}")))?;
    if !meta.is_dir() {
        return Err(Trouble::Unusable(format!(
            "cache {shown} is not a directory"
        )));
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if meta.uid() != euid() {
            return Err(Trouble::Unusable(format!(
                "cache directory {shown} belongs to uid {}, not to this user (uid {})",
                meta.uid(),
                euid()
            )));
        }
        if meta.mode() & 0o022 != 0 {
            return Err(Trouble::Unusable(format!(
                "cache directory {shown} is writable by others (mode {:o})",
                meta.mode() & 0o7777
            )));
        }
    }
    Ok(())
}

#[cfg(unix)]
fn euid() -> u32 {
    // SAFETY: geteuid has no preconditions, touches no memory and cannot fail.
    unsafe { libc::geteuid() }
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The entry's name and declared size, and its key K.
fn key(zip: &mut Archive, index: usize) -> anyhow::Result<(String, u64, String)> {
    let mut raw = zip.by_index_raw(index)?;
    let (name, size, crc) = (raw.name().to_owned(), raw.size(), raw.crc32());
    let mut h = Sha256::new();
    h.update(format!("{:?}", raw.compression()).as_bytes());
    h.update(crc.to_le_bytes());
    h.update(size.to_le_bytes());
    h.update(raw.compressed_size().to_le_bytes());
    let mut buf = vec![0; 1 << 16];
    loop {
        let n = raw.read(&mut buf)?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok((name, size, hex(&h.finalize()[..HEX / 2])))
}

/// The name's D if `name` is an entry `<key>-<D>-<file_name>`.
fn digest_of<'a>(name: &'a str, key: &str, file_name: &str) -> Option<&'a str> {
    let d = name
        .strip_prefix(key)?
        .strip_prefix('-')?
        .strip_suffix(file_name)?
        .strip_suffix('-')?;
    (d.len() == HEX && d.bytes().all(|b| b.is_ascii_hexdigit())).then_some(d)
}

/// A verified entry for `key`; entries that fail verification are reported and removed.
fn find(dir: &Path, key: &str, file_name: &str, size: u64) -> Option<PathBuf> {
    for e in fs::read_dir(dir).ok()?.flatten() {
        let name = e.file_name();
        let Some(digest) = digest_of(&name.to_string_lossy(), key, file_name).map(str::to_owned)
        else {
            continue;
        };
        let path = e.path();
        match verify(&path, &digest, size) {
            Ok(()) => return Some(path),
            Err(why) => {
                eprintln!("warning: cache entry {} {why}: replaced", path.display());
                let _ = fs::remove_file(&path);
            }
        }
    }
    None
}

/// Check a cache entry before it is used (see the module's header).
fn verify(path: &Path, digest: &str, size: u64) -> Result<(), String> {
    let lstat = fs::symlink_metadata(path).map_err(|e| format!("cannot be read ({e})"))?;
    if lstat.file_type().is_symlink() {
        return Err("is a symbolic link".into());
    }
    if !lstat.file_type().is_file() {
        return Err("is not a regular file".into());
    }
    let mut options = fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::custom_flags(
        &mut options,
        libc::O_NOFOLLOW | libc::O_NONBLOCK,
    );
    let mut file = options
        .open(path)
        .map_err(|e| format!("cannot be opened ({e})"))?;
    let meta = file
        .metadata()
        .map_err(|e| format!("cannot be read ({e})"))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if (meta.dev(), meta.ino()) != (lstat.dev(), lstat.ino()) || !meta.is_file() {
            return Err("was replaced while it was opened".into());
        }
        if meta.uid() != euid() {
            return Err(format!("belongs to uid {}", meta.uid()));
        }
        if meta.mode() & 0o022 != 0 {
            return Err(format!(
                "is writable by others (mode {:o})",
                meta.mode() & 0o7777
            ));
        }
    }
    if meta.len() != size {
        return Err(format!(
            "has {} bytes, the archive's entry {size}",
            meta.len()
        ));
    }
    let mut sha = Sha256::new();
    let mut buf = vec![0; 1 << 16];
    loop {
        let n = file
            .read(&mut buf)
            .map_err(|e| format!("cannot be read ({e})"))?;
        if n == 0 {
            break;
        }
        sha.update(&buf[..n]);
    }
    if hex(&sha.finalize()[..HEX / 2]) != digest {
        return Err("does not match the SHA-256 in its name".into());
    }
    // Entries in use stay fresh for remove_stale.
    let _ = file.set_modified(SystemTime::now());
    Ok(())
}

/// Inflate the entry into a new cache entry; its path.
fn write(
    zip: &mut Archive,
    index: usize,
    name: &str,
    dir: &Path,
    key: &str,
    file_name: &str,
    budget: &mut Budget,
) -> Result<PathBuf, Trouble> {
    let unusable =
        |e: io::Error| Trouble::Unusable(format!("cannot write in {}: {e}", dir.display()));
    let mut tmp = tempfile::Builder::new()
        .prefix(PARTIAL)
        .tempfile_in(dir)
        .map_err(unusable)?;
    let mut sha = Sha256::new();
    let mut entry = zip
        .by_index(index)
        .map_err(|e| Trouble::Refused(anyhow::anyhow!("cannot read {name}: {e}")))?;
    let declared = entry.size();
    let mark = budget.checkpoint();
    let inflated = budget.inflate(name, declared, &mut entry, |chunk| {
        sha.update(chunk);
        tmp.write_all(chunk)
    });
    match inflated {
        Ok(_) => {}
        Err(InflateError::Archive(e)) => return Err(Trouble::Refused(e)),
        Err(InflateError::Write(e)) => {
            // The fallback inflates the entry again.
            budget.rewind(mark);
            return Err(unusable(e));
        }
    }
    drop(entry);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let read_only = fs::Permissions::from_mode(0o500);
        tmp.as_file().set_permissions(read_only).map_err(unusable)?;
    }
    let digest = hex(&sha.finalize()[..HEX / 2]);
    let path = dir.join(format!("{key}-{digest}-{file_name}"));
    // A rename replaces whatever has that name (a link included) and never follows it.
    tmp.persist(&path).map_err(|e| unusable(e.error))?;
    remove_stale(dir, file_name, &path);
    Ok(path)
}

#[cfg(unix)]
fn link(cached: &Path, target: &Path) -> io::Result<()> {
    std::os::unix::fs::symlink(cached, target)
}

#[cfg(not(unix))]
fn link(cached: &Path, target: &Path) -> io::Result<()> {
    fs::copy(cached, target).map(|_| ())
}

/// Whether `name` is one of this cache's files for library `file_name`: an entry, an entry of
/// the earlier format (`<16 hex>-<library>`) or a partial write. Nothing else in the directory
/// is ever removed.
fn ours(name: &str, file_name: &str) -> bool {
    let hexes = |s: &str, n: usize| s.len() == n && s.bytes().all(|b| b.is_ascii_hexdigit());
    if name.starts_with(PARTIAL) {
        return true;
    }
    let Some(rest) = name
        .strip_suffix(file_name)
        .and_then(|r| r.strip_suffix('-'))
    else {
        return false;
    };
    match rest.split_once('-') {
        Some((k, d)) => hexes(k, HEX) && hexes(d, HEX),
        None => hexes(rest, 16),
    }
}

fn remove_stale(dir: &Path, file_name: &str, keep: &Path) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        // DirEntry::metadata does not follow a link: a link's own age is judged.
        let old = e
            .metadata()
            .and_then(|m| m.modified())
            .is_ok_and(|t| SystemTime::now().duration_since(t).unwrap_or_default() > KEEP);
        if p != keep && old && ours(&e.file_name().to_string_lossy(), file_name) {
            let _ = fs::remove_file(p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_directory_is_absolute_and_relative_xdg_is_ignored() {
        let v = |s: &str| Some(OsString::from(s));
        let cwd = std::env::current_dir().unwrap();
        assert_eq!(dir_from(v("off"), v("/x"), v("/h")), None);
        assert_eq!(dir_from(v(""), v("/x"), v("/h")), None);
        assert_eq!(dir_from(v("rel"), None, None), Some(cwd.join("rel")));
        assert_eq!(dir_from(v("/c"), None, None), Some(PathBuf::from("/c")));
        let home = Some(PathBuf::from("/h/.cache/cosim-master"));
        assert_eq!(
            dir_from(None, v("/x"), v("/h")),
            Some(PathBuf::from("/x/cosim-master"))
        );
        assert_eq!(dir_from(None, v(""), v("/h")), home);
        assert_eq!(dir_from(None, v("relxdg"), v("/h")), home);
        assert_eq!(dir_from(None, None, v("/h")), home);
        assert_eq!(dir_from(None, None, v("relhome")), None);
        assert_eq!(dir_from(None, v(""), v("")), None);
    }

    #[test]
    fn only_the_caches_own_files_are_ever_removed() {
        let (k, d) = ("0".repeat(HEX), "a".repeat(HEX));
        assert!(ours(&format!("{k}-{d}-M.so"), "M.so"));
        assert!(ours("0123456789abcdef-M.so", "M.so"));
        assert!(ours(".partial-x1Yz", "M.so"));
        for theirs in ["M.so", "notes-M.so", "0123456789abcdef-N.so", "x-M.so.bak"] {
            assert!(!ours(theirs, "M.so"), "{theirs}");
        }
        assert_eq!(
            digest_of(&format!("{k}-{d}-M.so"), &k, "M.so"),
            Some(&d[..])
        );
        assert_eq!(digest_of(&format!("{k}-{d}-M.so"), &k, "N.so"), None);
        assert_eq!(digest_of(&format!("{k}-xyz-M.so"), &k, "M.so"), None);
    }
}
