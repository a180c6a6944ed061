//! A per-user cache of FMU binaries, so that a run does not inflate the same library again: an
//! FMU's binary is most of its archive, and inflating it was most of a short run's start-up.
//!
//! An entry is named after a hash of the entry's compressed bytes, CRC-32 and size (reading
//! those costs no inflating), so a rebuilt FMU gets a new entry and a cached file is only ever
//! used for the bytes it came from. Entries are written under a temporary name and renamed, so
//! concurrent runs never see half a file; the import's directory gets a symlink to the entry.
//! `COSIM_MASTER_CACHE=DIR` moves the cache (default `$XDG_CACHE_HOME/cosim-master` or
//! `~/.cache/cosim-master`), `COSIM_MASTER_CACHE=off` disables it; it may be deleted at any time.

use std::collections::hash_map::DefaultHasher;
use std::fs::File;
use std::hash::{Hash, Hasher};
use std::io::{BufReader, Read};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

type Archive = zip::ZipArchive<BufReader<File>>;

/// Entries of the same library name unused for this long are removed when a new one is added.
const KEEP: Duration = Duration::from_secs(24 * 3600);

/// The cache directory from the environment, None if disabled or there is no home.
pub fn default_dir() -> Option<PathBuf> {
    match std::env::var_os("COSIM_MASTER_CACHE") {
        Some(v) if v == "off" || v.is_empty() => None,
        Some(v) => Some(PathBuf::from(v)),
        None => std::env::var_os("XDG_CACHE_HOME")
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| Path::new(&h).join(".cache")))
            .map(|d| d.join("cosim-master")),
    }
}

/// Put entry `name` of the archive at `target` as a link to its cached copy (made first if
/// needed). Ok(false): the entry is not in the archive.
pub fn place(zip: &mut Archive, name: &str, target: &Path, dir: &Path) -> std::io::Result<bool> {
    let Some(index) = zip.index_for_name(name) else {
        return Ok(false);
    };
    let key = {
        let mut raw = zip.by_index_raw(index)?;
        let mut h = DefaultHasher::new();
        (raw.crc32(), raw.size(), raw.compressed_size()).hash(&mut h);
        let mut buf = vec![0; 1 << 16];
        loop {
            let n = raw.read(&mut buf)?;
            if n == 0 {
                break;
            }
            h.write(&buf[..n]);
        }
        h.finish()
    };
    let file_name = Path::new(name)
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    let cached = dir.join(format!("{key:016x}-{file_name}"));
    if !cached.is_file() {
        std::fs::create_dir_all(dir)?;
        let partial = dir.join(format!(".{key:016x}-{}-{file_name}", std::process::id()));
        std::io::copy(&mut zip.by_index(index)?, &mut File::create(&partial)?)?;
        std::fs::rename(&partial, &cached)?;
        remove_stale(dir, &file_name, &cached);
    }
    if let Some(parent) = target.parent() {
        std::fs::create_dir_all(parent)?;
    }
    link(&cached, target)?;
    Ok(true)
}

#[cfg(unix)]
fn link(cached: &Path, target: &Path) -> std::io::Result<()> {
    std::os::unix::fs::symlink(cached, target)
}

#[cfg(not(unix))]
fn link(cached: &Path, target: &Path) -> std::io::Result<()> {
    std::fs::copy(cached, target).map(|_| ())
}

fn remove_stale(dir: &Path, file_name: &str, keep: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let suffix = format!("-{file_name}");
    for e in entries.flatten() {
        let p = e.path();
        let old = e
            .metadata()
            .and_then(|m| m.modified())
            .is_ok_and(|t| SystemTime::now().duration_since(t).unwrap_or_default() > KEEP);
        if p != keep && old && e.file_name().to_string_lossy().ends_with(&suffix) {
            let _ = std::fs::remove_file(p);
        }
    }
}
