//! fmuResourceLocation arrives in several spellings: file:///abs/path (fmpy, percent-encoded),
//! file:////abs/path (OMSimulator), file:/abs/path, file://localhost/abs/path, with or without a
//! trailing slash.

use std::path::PathBuf;

/// The local directory named by a resource URI, or why it names none.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" is not a file: URI"))?;
    let rest = rest.strip_prefix("//localhost").unwrap_or(rest);
    let path = rest.trim_start_matches('/');
    let mut decoded = Vec::with_capacity(path.len() + 1);
    decoded.push(b'/');
    let bytes = path.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok());
            match hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                Some(b) => {
                    decoded.push(b);
                    i += 3;
                    continue;
                }
                None => return Err(format!("fmuResourceLocation \"{uri}\": bad percent escape")),
            }
        }
        decoded.push(bytes[i]);
        i += 1;
    }
    let mut s = String::from_utf8(decoded)
        .map_err(|_| format!("fmuResourceLocation \"{uri}\" is not UTF-8"))?;
    while s.len() > 1 && s.ends_with('/') {
        s.pop();
    }
    Ok(PathBuf::from(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_spellings_masters_send() {
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:////tmp/my%20fmu/resources/",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
            "file:///tmp/my fmu/resources/",
        ] {
            assert_eq!(
                resource_path(uri).unwrap(),
                PathBuf::from("/tmp/my fmu/resources"),
                "{uri}"
            );
        }
        assert!(resource_path("http://example.com/r").is_err());
        assert!(resource_path("file:///tmp/%zz").is_err());
    }
}
