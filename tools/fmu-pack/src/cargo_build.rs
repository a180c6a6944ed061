//! Building the FMU crates: natively for the host, and per target for the other platforms, after
//! checking that the tools a target needs are installed (a missing tool skips the platform with
//! its reason; a failing build with every tool present is an error).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::macos_sdk;
use crate::platforms::{Builder, Platform};
use crate::workspace::{FmuCrate, Workspace};

/// The cargo profiles (see the workspace Cargo.toml): the host build, which the conformance tests
/// and the describe programs use, and the cross builds, stripped of their symbol tables.
const HOST_PROFILE: &str = "release";
const CROSS_PROFILE: &str = "fmu-release";

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

/// PATH with the workspace's .venv/bin first: cargo-zigbuild and zig (PyPI's ziglang, found by
/// cargo-zigbuild through `python3 -m ziglang`) are installed there by scripts/setup.sh.
fn path_with_venv(ws: &Workspace) -> String {
    let venv = ws.root.join(".venv").join("bin");
    let old = std::env::var("PATH").unwrap_or_default();
    format!("{}:{old}", venv.display())
}

fn run(mut cmd: Command, what: &str) -> Result<(), String> {
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {what}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

fn succeeds(cmd: &mut Command) -> bool {
    cmd.stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

fn add_packages(cmd: &mut Command, crates: &[FmuCrate]) {
    for c in crates {
        cmd.args(["-p", &c.package]);
    }
}

/// Host build: the libraries (packed on a host-only run, loaded by the conformance tests) and
/// the describe programs the packer asks for each FMU's XML.
pub fn build_host(ws: &Workspace) -> Result<PathBuf, String> {
    let mut cmd = Command::new(cargo());
    cmd.args(["build", "--profile", HOST_PROFILE, "--lib", "--bins"]);
    add_packages(&mut cmd, &ws.crates);
    run(cmd, "cargo build of the FMU crates")?;
    Ok(ws.target.join(HOST_PROFILE))
}

/// Why platform `p` cannot be built here, or None when every tool it needs is present.
pub fn missing_tool(ws: &Workspace, p: &Platform) -> Option<String> {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()))?;
    if !sysroot.join("lib/rustlib").join(p.target).is_dir() {
        return Some(format!(
            "the Rust standard library for {0} is not installed (rustup target add {0})",
            p.target
        ));
    }
    match p.builder {
        Builder::Cargo if p.target.ends_with("windows-gnu") => {
            if !succeeds(Command::new("x86_64-w64-mingw32-gcc").arg("--version")) {
                return Some(
                    "x86_64-w64-mingw32-gcc not found (Debian: gcc-mingw-w64-x86-64)".into(),
                );
            }
        }
        Builder::Cargo => {}
        Builder::Lld => {
            if let Err(e) = macos_sdk::prepare(&ws.target, &path_with_venv(ws)) {
                return Some(e);
            }
        }
        Builder::Zig => {
            let path = path_with_venv(ws);
            if !succeeds(
                Command::new(cargo())
                    .args(["zigbuild", "--help"])
                    .env("PATH", &path),
            ) {
                return Some("cargo-zigbuild not found (PyPI: cargo-zigbuild, in .venv)".into());
            }
            let mut python_zig = Command::new("python3");
            python_zig
                .args(["-m", "ziglang", "version"])
                .env("PATH", &path);
            if !succeeds(&mut python_zig) && !succeeds(Command::new("zig").arg("version")) {
                return Some("zig not found (PyPI: ziglang, in .venv)".into());
            }
        }
    }
    None
}

/// Builds the FMU libraries for `p`; returns the folder holding them.
pub fn build_target(ws: &Workspace, p: &Platform) -> Result<PathBuf, String> {
    if p.builder == Builder::Cargo {
        return build_cdylib_only(ws, p);
    }
    let mut cmd = Command::new(cargo());
    match p.builder {
        Builder::Cargo => cmd.arg("build"),
        Builder::Zig => cmd.arg("zigbuild").env("PATH", path_with_venv(ws)),
        Builder::Lld => {
            let (sdk, linker) = macos_sdk::prepare(&ws.target, &path_with_venv(ws))?;
            let var = format!(
                "CARGO_TARGET_{}_",
                p.target.to_uppercase().replace('-', "_")
            );
            cmd.arg("build")
                .env("SDKROOT", sdk)
                .env(format!("{var}LINKER"), linker)
                .env(format!("{var}RUSTFLAGS"), "-C linker-flavor=ld64.lld")
        }
    };
    cmd.args([
        "--profile",
        CROSS_PROFILE,
        "--lib",
        "--target",
        &p.target_arg(),
    ]);
    add_packages(&mut cmd, &ws.crates);
    run(cmd, &format!("the {} build ({})", p.folder, p.target_arg()))?;
    Ok(ws.target.join(p.target).join(CROSS_PROFILE))
}

/// `cargo rustc --crate-type cdylib`, one FMU crate at a time: the crates also declare an rlib,
/// and with that second crate type the profile's fat LTO did not happen (the link map showed std's
/// and unicycle_model's object files linked whole); std's one big .text section is not split by
/// function, so GNU ld kept all of it: 1.03-1.06 MB DLLs instead of 0.40-0.43 MB.
fn build_cdylib_only(ws: &Workspace, p: &Platform) -> Result<PathBuf, String> {
    for c in &ws.crates {
        let mut cmd = Command::new(cargo());
        cmd.args([
            "rustc",
            "--profile",
            CROSS_PROFILE,
            "--lib",
            "--crate-type",
            "cdylib",
        ])
        .args(["--target", &p.target_arg(), "-p", &c.package]);
        run(
            cmd,
            &format!(
                "the {} build of {} ({})",
                p.folder,
                c.package,
                p.target_arg()
            ),
        )?;
    }
    Ok(ws.target.join(p.target).join(CROSS_PROFILE))
}

/// One FMU crate's built library for `p` in `dir`.
pub fn library(dir: &Path, p: &Platform, c: &FmuCrate) -> PathBuf {
    dir.join(p.built_name(&c.lib_name))
}
