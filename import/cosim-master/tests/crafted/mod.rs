//! Hostile archives for the archive and cache tests, written byte by byte (local headers,
//! central directory, end record) so that names, declared sizes, CRCs and link modes are
//! whatever a test says; and a snapshot of a directory tree to prove nothing was touched.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One archive entry.
#[derive(Clone)]
pub struct Entry {
    pub name: String,
    /// Stored: the bytes themselves; deflated: the raw deflate stream.
    pub data: Vec<u8>,
    pub deflated: bool,
    /// Declared uncompressed size and CRC-32 (None: the true ones of stored data).
    pub size: Option<u32>,
    pub crc: Option<u32>,
    /// A symbolic link (Unix mode 0o120777), `data` being its target.
    pub symlink: bool,
}

impl Entry {
    pub fn stored(name: &str, data: &[u8]) -> Entry {
        Entry {
            name: name.to_owned(),
            data: data.to_vec(),
            deflated: false,
            size: None,
            crc: None,
            symlink: false,
        }
    }

    pub fn symlink(name: &str, target: &str) -> Entry {
        Entry {
            symlink: true,
            ..Entry::stored(name, target.as_bytes())
        }
    }

    /// A deflated entry that inflates to `prefix` then `n` times `byte`, declaring `declared`
    /// bytes (a lie when it differs) and the true CRC-32, so that a reader that does not count
    /// inflates it all and accepts it.
    pub fn bomb(name: &str, prefix: &[u8], byte: u8, n: u64, declared: u32) -> Entry {
        let mut crc = crc32fast::Hasher::new();
        crc.update(prefix);
        let block = vec![byte; 1 << 20];
        let mut left = n;
        while left > 0 {
            let k = left.min(block.len() as u64);
            crc.update(&block[..k as usize]);
            left -= k;
        }
        Entry {
            data: deflate_run(prefix, byte, n),
            deflated: true,
            size: Some(declared),
            crc: Some(crc.finalize()),
            ..Entry::stored(name, b"")
        }
    }
}

/// The entries of an archive written by the zip crate (the fixture FMUs), all stored.
pub fn read_entries(fmu: &Path) -> Vec<Entry> {
    use std::io::Read;
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    (0..zip.len())
        .map(|i| {
            let mut f = zip.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            Entry::stored(f.name(), &data)
        })
        .collect()
}

/// `entries` with the modelIdentifier in modelDescription.xml replaced by `id` and the binary
/// `binaries/linux64/<old>.so` (or FMI 3.0's `binaries/x86_64-linux/<old>.so`) renamed
/// `<id>.so` in the same folder.
pub fn with_model_identifier(entries: &[Entry], old: &str, id: &str) -> Vec<Entry> {
    let xml_id = id
        .replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;");
    entries
        .iter()
        .map(|e| {
            let mut e = e.clone();
            if e.name == "modelDescription.xml" {
                let xml = String::from_utf8(e.data).unwrap().replace(
                    &format!("modelIdentifier=\"{old}\""),
                    &format!("modelIdentifier=\"{xml_id}\""),
                );
                e.data = xml.into_bytes();
            } else {
                // FMI 2.0's platform folder or FMI 3.0's platform tuple.
                for platform in ["linux64", "x86_64-linux"] {
                    if e.name == format!("binaries/{platform}/{old}.so") {
                        e.name = format!("binaries/{platform}/{id}.so");
                    }
                }
            }
            e
        })
        .collect()
}

/// Write `entries` as a zip archive at `path`.
pub fn write_zip(path: &Path, entries: &[Entry]) {
    let mut out = Vec::new();
    let mut central = Vec::new();
    let le16 = |v: &mut Vec<u8>, x: u16| v.extend_from_slice(&x.to_le_bytes());
    let le32 = |v: &mut Vec<u8>, x: u32| v.extend_from_slice(&x.to_le_bytes());
    for e in entries {
        let offset = out.len() as u32;
        let crc = e.crc.unwrap_or_else(|| crc32fast::hash(&e.data));
        let size = e.size.unwrap_or(e.data.len() as u32);
        let method = if e.deflated { 8 } else { 0 };
        let flags = if e.name.is_ascii() { 0 } else { 0x0800 };
        let name = e.name.as_bytes();
        // The fields the local and the central header share, from "version needed" to
        // "extra field length".
        let mut shared = Vec::new();
        for half in [20, flags, method, 0, 0x21] {
            le16(&mut shared, half);
        }
        for word in [crc, e.data.len() as u32, size] {
            le32(&mut shared, word);
        }
        le16(&mut shared, name.len() as u16);
        le16(&mut shared, 0);
        // Local header.
        le32(&mut out, 0x0403_4b50);
        out.extend_from_slice(&shared);
        out.extend_from_slice(name);
        out.extend_from_slice(&e.data);
        // Central directory header, made on Unix (for the mode): comment length, disk number,
        // internal attributes, external attributes (the mode), local header offset.
        let mode: u32 = if e.symlink { 0o120777 } else { 0o100644 };
        le32(&mut central, 0x0201_4b50);
        le16(&mut central, 0x031e);
        central.extend_from_slice(&shared);
        le16(&mut central, 0);
        le16(&mut central, 0);
        le16(&mut central, 0);
        le32(&mut central, mode << 16);
        le32(&mut central, offset);
        central.extend_from_slice(name);
    }
    let (cd_offset, cd_size) = (out.len() as u32, central.len() as u32);
    out.extend_from_slice(&central);
    le32(&mut out, 0x0605_4b50);
    le16(&mut out, 0);
    le16(&mut out, 0);
    le16(&mut out, entries.len() as u16);
    le16(&mut out, entries.len() as u16);
    le32(&mut out, cd_size);
    le32(&mut out, cd_offset);
    le16(&mut out, 0);
    std::fs::write(path, out).unwrap();
}

/// LSB-first bit packing, as deflate wants.
#[derive(Default)]
struct Bits {
    out: Vec<u8>,
    acc: u64,
    n: u32,
}

impl Bits {
    fn put(&mut self, value: u64, bits: u32) {
        self.acc |= value << self.n;
        self.n += bits;
        while self.n >= 8 {
            self.out.push(self.acc as u8);
            self.acc >>= 8;
            self.n -= 8;
        }
    }

    /// A Huffman code: most significant bit first.
    fn code(&mut self, code: u32, bits: u32) {
        let reversed = code.reverse_bits() >> (32 - bits);
        self.put(reversed as u64, bits);
    }

    fn literal(&mut self, byte: u8) {
        match byte {
            0..=143 => self.code(0x30 + byte as u32, 8),
            _ => self.code(0x190 + (byte as u32 - 144), 9),
        }
    }

    fn finish(mut self) -> Vec<u8> {
        if self.n > 0 {
            self.out.push(self.acc as u8);
        }
        self.out
    }
}

/// A raw deflate stream (one fixed-Huffman block) inflating to `prefix` then `n` (>= 1) times
/// `byte`: matches of length 258 at distance 1, 13 bits each, so 300 MiB fit in 2 MB.
pub fn deflate_run(prefix: &[u8], byte: u8, n: u64) -> Vec<u8> {
    let mut w = Bits::default();
    w.put(1, 1); // BFINAL
    w.put(1, 2); // BTYPE = fixed Huffman
    for &b in prefix {
        w.literal(b);
    }
    w.literal(byte);
    let mut left = n - 1;
    while left >= 258 {
        w.code(0xc5, 8); // length 258 (symbol 285)
        w.code(0, 5); // distance 1
        left -= 258;
    }
    for _ in 0..left {
        w.literal(byte);
    }
    w.code(0, 7); // end of block
    w.finish()
}

/// What a tree holds: every path under `root` (but `skip`) with its kind and content.
pub fn snapshot(root: &Path, skip: &[&Path]) -> BTreeMap<PathBuf, String> {
    let mut out = BTreeMap::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if skip.iter().any(|s| p == *s) {
                continue;
            }
            let meta = std::fs::symlink_metadata(&p).unwrap();
            let what = if meta.file_type().is_symlink() {
                format!("link -> {}", std::fs::read_link(&p).unwrap().display())
            } else if meta.is_dir() {
                stack.push(p.clone());
                "dir".to_owned()
            } else {
                format!("file {:?}", std::fs::read(&p).unwrap())
            };
            out.insert(p, what);
        }
    }
    out
}

/// A test's fresh scratch directory and in it `tmp/`, empty, for the master's TMPDIR.
pub fn scratch_and_tmp(name: &str) -> (PathBuf, PathBuf) {
    let root = crate::common::scratch(name);
    let tmp = root.join("tmp");
    std::fs::create_dir_all(&tmp).unwrap();
    (root, tmp)
}

/// The fixture FMU `fixture` with `extra` entries added, written as `root/name`.
pub fn fixture_with(fixture: &str, extra: Vec<Entry>, root: &Path, name: &str) -> PathBuf {
    let mut entries = read_entries(&crate::common::fixture_fmu(fixture));
    entries.extend(extra);
    let fmu = root.join(name);
    write_zip(&fmu, &entries);
    fmu
}

/// The master with TMPDIR and COSIM_MASTER_CACHE of a test's own, run in `cwd`.
pub fn master_in(cwd: &Path, tmp: &Path, cache: Option<&Path>) -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_cosim-master"));
    cmd.current_dir(cwd).env("TMPDIR", tmp);
    match cache {
        Some(c) => cmd.env("COSIM_MASTER_CACHE", c),
        None => cmd.env("COSIM_MASTER_CACHE", "off"),
    };
    cmd
}

/// Run `cmd` with a one-step run of `fmu` appended: (exit code, stdout, stderr).
pub fn one_step(
    cmd: &mut Command,
    fmu: &Path,
    out: &Path,
    extra: &[&str],
) -> (i32, String, String) {
    let o = cmd
        .arg("--fmu")
        .arg(fmu)
        .args(["--step", "0.1", "--stop", "0.1", "--quiet", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .expect("cannot run cosim-master");
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// Whether `dir` is empty (the master removed its temporary directory).
pub fn is_empty(dir: &Path) -> bool {
    std::fs::read_dir(dir).unwrap().next().is_none()
}
