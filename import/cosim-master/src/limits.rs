//! How much one archive may unpack. A zip entry's declared size is whatever the archive says,
//! so the bytes are counted while they are inflated: an entry is cut off (and the archive
//! refused) at the first chunk that would pass the limit, before that chunk is written.

use std::io::{self, Read};

use anyhow::{anyhow, bail, Context, Result};

/// Default of `--unpack-limit`: bytes that everything extracted from one archive
/// (modelDescription.xml, this platform's binary, resources/) may inflate to in all.
pub const DEFAULT_UNPACK_LIMIT: u64 = 256 << 20;

/// Files one archive may extract (resources/ and the binary): a name costs an inode even
/// when its content is empty.
pub const MAX_FILES: usize = 10_000;

/// `--unpack-limit`: bytes, or a whole number of KiB, MiB or GiB (K, M, G), more than 0.
pub fn parse_size(opt: &str, text: &str) -> Result<u64> {
    let t = text.trim();
    let (digits, unit) = match t.char_indices().last() {
        Some((i, c)) if c.is_ascii_alphabetic() => (&t[..i], c.to_ascii_uppercase()),
        _ => (t, 'B'),
    };
    let shift = match unit {
        'B' => 0,
        'K' => 10,
        'M' => 20,
        'G' => 30,
        _ => bail!("{opt}: '{text}' has an unknown unit (use bytes or K, M, G)"),
    };
    let n: u64 = digits.parse().ok().filter(|&n| n > 0).with_context(|| {
        format!("{opt}: '{text}' is not a whole number of bytes > 0 (K, M, G allowed)")
    })?;
    n.checked_mul(1 << shift)
        .with_context(|| format!("{opt}: '{text}' is too large"))
}

const CHUNK: usize = 64 << 10;

/// Why inflating an entry stopped.
#[derive(Debug)]
pub enum InflateError {
    /// The archive is at fault (over the limit, corrupt data, bad checksum): refuse it.
    Archive(anyhow::Error),
    /// Writing the bytes failed (full disk, read-only directory).
    Write(io::Error),
}

/// What is left of one archive's allowance.
pub struct Budget {
    limit: u64,
    used: u64,
    files: usize,
    buf: Vec<u8>,
}

impl Budget {
    pub fn new(limit: u64) -> Budget {
        Budget {
            limit,
            used: 0,
            files: 0,
            buf: Vec::new(),
        }
    }

    fn over(&self, name: &str, what: String) -> anyhow::Error {
        anyhow!(
            "archive entry '{name}' {what}: over the unpack limit of {} bytes for all that is \
             extracted from one archive (raise it with --unpack-limit)",
            self.limit
        )
    }

    /// Count `declared` bytes without inflating them (an entry already in the cache), or
    /// refuse them up front.
    pub fn charge(&mut self, name: &str, declared: u64) -> Result<()> {
        if declared > self.limit - self.used {
            return Err(self.over(name, format!("has {declared} bytes")));
        }
        self.used += declared;
        Ok(())
    }

    /// Refuse up front entries whose declared sizes (`total` so far, the last entry's `size`)
    /// already pass the limit; nothing is counted.
    pub fn fits(&self, name: &str, size: u64, total: u64) -> Result<()> {
        if total > self.limit - self.used {
            let what = format!("declares {size} bytes, {total} with the entries before it");
            return Err(self.over(name, what));
        }
        Ok(())
    }

    /// Bytes counted so far, for [`Budget::rewind`].
    pub fn checkpoint(&self) -> u64 {
        self.used
    }

    /// Forget what was counted since `mark`: the bytes are about to be inflated again (the
    /// cache could not store them, so they are extracted instead).
    pub fn rewind(&mut self, mark: u64) {
        self.used = mark.min(self.used);
    }

    /// Count one more extracted file.
    pub fn file(&mut self, name: &str) -> Result<()> {
        self.files += 1;
        if self.files > MAX_FILES {
            bail!("archive entry '{name}' is one file too many: at most {MAX_FILES} are extracted from one archive");
        }
        Ok(())
    }

    /// Inflate entry `name` (declaring `declared` bytes) from `reader` into `sink`, counting
    /// the bytes as they come. Returns the number of bytes inflated.
    pub fn inflate(
        &mut self,
        name: &str,
        declared: u64,
        reader: &mut dyn Read,
        mut sink: impl FnMut(&[u8]) -> io::Result<()>,
    ) -> Result<u64, InflateError> {
        if declared > self.limit - self.used {
            let what = format!("declares {declared} bytes");
            return Err(InflateError::Archive(self.over(name, what)));
        }
        self.buf.resize(CHUNK, 0);
        let mut buf = std::mem::take(&mut self.buf);
        let start = self.used;
        let result = loop {
            let n = match reader.read(&mut buf) {
                Ok(0) => break Ok(self.used - start),
                Ok(n) => n,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => break Err(InflateError::Archive(anyhow!("cannot inflate {name}: {e}"))),
            };
            if n as u64 > self.limit - self.used {
                let room = self.limit - start;
                let what = format!("inflates to more than {room} bytes (it declares {declared})");
                break Err(InflateError::Archive(self.over(name, what)));
            }
            self.used += n as u64;
            if let Err(e) = sink(&buf[..n]) {
                break Err(InflateError::Write(e));
            }
        };
        self.buf = buf;
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A reader of `n` zero bytes.
    fn zeros(n: u64) -> impl Read {
        io::repeat(0).take(n)
    }

    #[test]
    fn bytes_are_counted_while_inflating_not_from_the_declaration() {
        let mut b = Budget::new(200_000);
        let mut written = 0u64;
        let n = b
            .inflate("a", 10, &mut zeros(150_000), |c| {
                written += c.len() as u64;
                Ok(())
            })
            .unwrap();
        assert_eq!((n, written), (150_000, 150_000));
        // The second entry lies (declares 1 byte) and would pass the archive's total.
        let err = b
            .inflate("resources/bomb", 1, &mut zeros(100_000), |c| {
                written += c.len() as u64;
                Ok(())
            })
            .unwrap_err();
        let InflateError::Archive(e) = err else {
            panic!("{err:?}")
        };
        let e = e.to_string();
        assert!(
            e.contains("archive entry 'resources/bomb' inflates to more than 50000 bytes (it declares 1): over the unpack limit of 200000 bytes"),
            "{e}"
        );
        assert!(written <= 200_000, "wrote {written} bytes past the limit");
    }

    #[test]
    fn an_entry_declaring_too_much_is_refused_before_inflating() {
        let mut b = Budget::new(1000);
        let mut called = false;
        let err = b.inflate("x", 1001, &mut zeros(10), |_| {
            called = true;
            Ok(())
        });
        assert!(matches!(err, Err(InflateError::Archive(_))));
        assert!(!called);
        assert!(b.charge("y", 1000).is_ok());
        assert!(b.charge("z", 1).is_err());
    }

    #[test]
    fn unpack_limit_takes_bytes_or_k_m_g() {
        assert_eq!(parse_size("--unpack-limit", "1000").unwrap(), 1000);
        assert_eq!(parse_size("--unpack-limit", "64K").unwrap(), 64 << 10);
        assert_eq!(parse_size("--unpack-limit", "512m").unwrap(), 512 << 20);
        assert_eq!(parse_size("--unpack-limit", "2G").unwrap(), 2 << 30);
        for (bad, why) in [
            ("0", "not a whole number of bytes > 0"),
            ("-1", "not a whole number of bytes > 0"),
            ("1.5G", "not a whole number of bytes > 0"),
            ("G", "not a whole number of bytes > 0"),
            ("", "not a whole number of bytes > 0"),
            ("3T", "unknown unit"),
            ("99999999999999G", "too large"),
        ] {
            let e = parse_size("--unpack-limit", bad).unwrap_err().to_string();
            assert!(
                e.starts_with(&format!("--unpack-limit: '{bad}'")) && e.contains(why),
                "{bad}: {e}"
            );
        }
    }

    #[test]
    fn files_are_counted() {
        let mut b = Budget::new(1);
        for _ in 0..MAX_FILES {
            b.file("f").unwrap();
        }
        let e = b.file("resources/last").unwrap_err().to_string();
        assert!(e.contains("'resources/last' is one file too many"), "{e}");
    }
}
