//! Linking the macOS dylibs with rust-lld (ld64 flavour) against a minimal SDK made from zig's
//! libSystem.tbd. zig's own Mach-O linker ignores rustc's exported-symbols list, so a dylib it
//! links exports all 2,046 Rust symbols and dead stripping keeps the unused std code (1.45 MB);
//! ld64.lld honours the list: only the fmi2 functions are exported.

use std::path::{Path, PathBuf};
use std::process::Command;

/// zig's lib directory, from `zig env` (through PyPI's ziglang in .venv when no zig is on PATH).
fn zig_lib_dir(path_env: &str) -> Result<PathBuf, String> {
    let mut python = Command::new("python3");
    python.args(["-m", "ziglang", "env"]).env("PATH", path_env);
    let out = python
        .output()
        .ok()
        .filter(|o| o.status.success())
        .or_else(|| Command::new("zig").arg("env").output().ok())
        .ok_or("zig not found (PyPI: ziglang, in .venv)")?;
    let env = String::from_utf8_lossy(&out.stdout);
    // `zig env` prints `.lib_dir = "..."` (ZON) or `"lib_dir": "..."` (JSON, older zig).
    let line = env
        .lines()
        .find(|l| l.contains("lib_dir"))
        .ok_or("zig env names no lib_dir")?;
    let value = line
        .split('"')
        .nth(if line.trim_start().starts_with('"') {
            3
        } else {
            1
        })
        .filter(|v| !v.is_empty())
        .ok_or_else(|| format!("cannot read zig's lib_dir from {line}"))?;
    // zig prints it relative to the working directory when it lies below it.
    let cwd = std::env::current_dir().map_err(|e| e.to_string())?;
    Ok(cwd.join(value))
}

/// One `[ arch-platform, ... ]` list of a .tbd file as ld64.lld 20 reads it: arm64e (the only
/// arm64 slice zig lists for some libraries) as arm64, without arm64e.x1 and Mac Catalyst.
fn fix_target_list(items: &str) -> Option<String> {
    let items: Vec<&str> = items
        .split(',')
        .map(str::trim)
        .filter(|i| !i.is_empty())
        .collect();
    let is_target = |i: &&str| i.ends_with("-macos") || i.ends_with("-maccatalyst");
    if items.is_empty() || !items.iter().all(is_target) {
        return None;
    }
    let mut out: Vec<String> = Vec::new();
    for i in items.iter().filter(|i| i.ends_with("-macos")) {
        let arch = match i.trim_end_matches("-macos") {
            "arm64e.x1" => continue,
            "arm64e" => "arm64",
            a => a,
        };
        let t = format!("{arch}-macos");
        if !out.contains(&t) {
            out.push(t);
        }
    }
    Some(format!("[ {} ]", out.join(", ")))
}

fn fix_tbd(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('[') {
        let Some(close) = rest[open..].find(']').map(|c| open + c) else {
            break;
        };
        out.push_str(&rest[..open]);
        match fix_target_list(&rest[open + 1..close]) {
            Some(list) => out.push_str(&list),
            None => out.push_str(&rest[open..=close]),
        }
        rest = &rest[close + 1..];
    }
    out.push_str(rest);
    out
}

const LIBICONV_TBD: &str = "--- !tapi-tbd
tbd-version:     4
targets:         [ x86_64-macos, arm64-macos ]
install-name:    '/usr/lib/libiconv.2.dylib'
current-version: 7
compatibility-version: 7
exports:
  - targets:         [ x86_64-macos, arm64-macos ]
    symbols:         [ _iconv, _iconv_close, _iconv_open ]
...
";

fn write(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

/// target/macos-sdk: usr/lib/lib{System,c,m,iconv}.tbd and bin/ld64.lld (a link to rust-lld,
/// which picks its ld64 flavour from that name). Returns (SDK root, linker).
pub fn prepare(target_dir: &Path, path_env: &str) -> Result<(PathBuf, PathBuf), String> {
    let rust_lld = rust_lld()?;
    let zig_darwin = zig_lib_dir(path_env)?.join("libc/darwin");
    let tbd = std::fs::read_to_string(zig_darwin.join("libSystem.tbd"))
        .map_err(|e| format!("{}: {e}", zig_darwin.display()))?;
    let sdk = target_dir.join("macos-sdk");
    let lib = sdk.join("usr/lib");
    let bin = sdk.join("bin");
    for d in [&lib, &bin] {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
    }
    let fixed = fix_tbd(&tbd);
    for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
        write(&lib.join(name), &fixed)?;
    }
    // The libc crate links libiconv (part of every macOS, not of libSystem); nothing calls it.
    write(&lib.join("libiconv.tbd"), LIBICONV_TBD)?;
    if let Ok(settings) = std::fs::read_to_string(zig_darwin.join("SDKSettings.json")) {
        write(&sdk.join("SDKSettings.json"), &settings)?;
    }
    let linker = bin.join("ld64.lld");
    let _ = std::fs::remove_file(&linker);
    #[cfg(unix)]
    let linked = std::os::unix::fs::symlink(&rust_lld, &linker);
    #[cfg(not(unix))]
    let linked = std::fs::copy(&rust_lld, &linker).map(|_| ());
    linked.map_err(|e| format!("{}: {e}", linker.display()))?;
    Ok((sdk, linker))
}

/// The toolchain's rust-lld (lib/rustlib/<host>/bin/rust-lld in rustc's sysroot).
fn rust_lld() -> Result<PathBuf, String> {
    let out = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let rustlib = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()).join("lib/rustlib");
    let entries = std::fs::read_dir(&rustlib).map_err(|e| format!("{}: {e}", rustlib.display()))?;
    let exe = format!("rust-lld{}", std::env::consts::EXE_SUFFIX);
    entries
        .flatten()
        .map(|e| e.path().join("bin").join(&exe))
        .find(|p| p.is_file())
        .ok_or_else(|| format!("no rust-lld under {}", rustlib.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_lists_keep_macos_slices_and_read_arm64e_as_arm64() {
        let tbd = "targets: [ x86_64-macos, x86_64-maccatalyst, arm64e-macos,\n  arm64e.x1-macos ]\nsymbols: [ _a, _b ]";
        assert_eq!(
            fix_tbd(tbd),
            "targets: [ x86_64-macos, arm64-macos ]\nsymbols: [ _a, _b ]"
        );
        assert_eq!(fix_tbd("[ arm64-macos, arm64e-macos ]"), "[ arm64-macos ]");
    }
}
