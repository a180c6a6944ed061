//! The rules for names taken from an archive, applied before any file is touched: a crafted
//! modelIdentifier or entry name must never lead a path out of the extraction or cache
//! directory.

use std::path::PathBuf;

use anyhow::{bail, Result};

/// Longest modelIdentifier accepted: it becomes a file name `<id>.so` here and
/// `<32 hex>-<32 hex>-<id>.so` in the cache, well within the usual 255-byte limit.
pub const MAX_IDENTIFIER: usize = 128;

/// A modelIdentifier names the library file (`binaries/<platform>/<id>.so`, the `fmi` crate's
/// rule) and its cache entry, so it must be one path component: FMI asks for a C identifier;
/// '-' and '.' are tolerated inside, nothing else (no '/', '\', "..", spaces or non-ASCII).
pub fn check_model_identifier(id: &str) -> Result<()> {
    let safe = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.');
    let first_ok = id
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphanumeric() || c == '_');
    if !first_ok || id.len() > MAX_IDENTIFIER || !id.chars().all(safe) {
        bail!(
            "modelIdentifier '{}' is not a safe file name (1 to {MAX_IDENTIFIER} of A-Z a-z 0-9 \
             _ - ., starting with a letter, digit or _)",
            id.escape_debug()
        );
    }
    Ok(())
}

/// The relative path of archive entry `name` under the extraction directory, or None if the
/// name is absolute, has an empty, "." or ".." component, or a component holding '\', ':' or
/// NUL (a path separator, drive or stream on some platform).
pub fn entry_path(name: &str) -> Option<PathBuf> {
    let mut path = PathBuf::new();
    for part in name.split('/') {
        let bad =
            part.is_empty() || part == "." || part == ".." || part.contains(['\\', ':', '\0']);
        if bad {
            return None;
        }
        path.push(part);
    }
    Some(path)
}

/// Whether archive entry `name` would lead out of any directory it were extracted to: absolute
/// (`/`, `\`, a drive `C:`) or with a `..` component. Checked for every entry, also those the
/// master never extracts, so that a crafted archive is refused as a whole.
pub fn leads_out(name: &str) -> bool {
    name.starts_with(['/', '\\'])
        || name.as_bytes().get(1) == Some(&b':')
        || name.split(['/', '\\']).any(|part| part == "..")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_leading_out_are_found_whatever_the_separator() {
        for bad in [
            "/etc/x",
            "\\x",
            "C:x",
            "c:/x",
            "..",
            "a/../b",
            "a\\..\\b",
            "documentation/../../x",
        ] {
            assert!(leads_out(bad), "{bad}");
        }
        for good in [
            "a/b",
            "documentation/",
            "a..b/c",
            "resources/.hidden",
            "binaries/linux64/P.so",
        ] {
            assert!(!leads_out(good), "{good}");
        }
    }

    #[test]
    fn identifiers_are_one_safe_component() {
        for ok in ["Plant", "UnicyclePlant", "_x1", "a-b.c", "9lives"] {
            check_model_identifier(ok).unwrap();
        }
        let long = "x".repeat(MAX_IDENTIFIER + 1);
        for bad in [
            "",
            ".",
            "..",
            "../../../../tmp/x/authorized_keys",
            "/abs/x",
            "a/b",
            "a\\b",
            "-rf",
            ".hidden",
            "Mödel",
            "x y",
            "a\0b",
            "C:x",
            &long,
        ] {
            let e = check_model_identifier(bad).unwrap_err().to_string();
            assert!(e.starts_with("modelIdentifier '"), "{bad:?}: {e}");
            assert!(e.contains("is not a safe file name"), "{bad:?}: {e}");
        }
    }

    #[test]
    fn entry_paths_stay_inside() {
        assert_eq!(
            entry_path("resources/a/b.txt"),
            Some(PathBuf::from("resources/a/b.txt"))
        );
        for bad in [
            "",
            "/etc/passwd",
            "resources/../../x",
            "resources/./x",
            "resources//x",
            "resources/",
            "..",
            "resources/..\\..\\x",
            "C:/x",
            "resources/a\0b",
        ] {
            assert_eq!(entry_path(bad), None, "{bad:?}");
        }
    }
}
