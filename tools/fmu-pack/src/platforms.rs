//! The platforms an .fmu carries: the folder under binaries/, the Rust target, the tool that
//! builds it and the name of the library it produces.

/// How a platform's libraries are built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Builder {
    /// `cargo build --target T`, the linker from .cargo/config.toml (mingw-w64 for Windows).
    Cargo,
    /// `cargo zigbuild --target T.glibc`: zig links against an old glibc.
    Zig,
    /// `cargo build --target T` linked by rust-lld's ld64 against libSystem.tbd from zig
    /// (see macos_sdk.rs): Mach-O dylibs without an Apple SDK.
    Lld,
}

#[derive(Clone, Copy, Debug)]
pub struct Platform {
    /// Folder under binaries/ (FMI 2.0.4 section 2.3; aarch64-linux is the FMI 3.0 tuple the
    /// standard points to for platforms it does not name).
    pub folder: &'static str,
    pub target: &'static str,
    /// Folder under binaries/ in an FMI 3.0 archive (FMI 3.0 section 2.5.1.4: <arch>-<sys>).
    pub fmi3_folder: &'static str,
    /// Appended to the target for zigbuild: the glibc version to link against.
    pub glibc: Option<&'static str>,
    pub builder: Builder,
    pub prefix: &'static str,
    pub extension: &'static str,
}

/// glibc 2.17 (2012): RHEL 7, Debian 8, Ubuntu 14.04 and everything newer load the binaries.
const GLIBC: Option<&str> = Some("2.17");

pub const ALL: [Platform; 5] = [
    Platform {
        folder: "linux64",
        fmi3_folder: "x86_64-linux",
        target: "x86_64-unknown-linux-gnu",
        glibc: GLIBC,
        builder: Builder::Zig,
        prefix: "lib",
        extension: "so",
    },
    Platform {
        folder: "win64",
        fmi3_folder: "x86_64-windows",
        target: "x86_64-pc-windows-gnu",
        glibc: None,
        builder: Builder::Cargo,
        prefix: "",
        extension: "dll",
    },
    Platform {
        folder: "darwin64",
        fmi3_folder: "x86_64-darwin",
        target: "x86_64-apple-darwin",
        glibc: None,
        builder: Builder::Lld,
        prefix: "lib",
        extension: "dylib",
    },
    Platform {
        folder: "aarch64-darwin",
        fmi3_folder: "aarch64-darwin",
        target: "aarch64-apple-darwin",
        glibc: None,
        builder: Builder::Lld,
        prefix: "lib",
        extension: "dylib",
    },
    Platform {
        folder: "aarch64-linux",
        fmi3_folder: "aarch64-linux",
        target: "aarch64-unknown-linux-gnu",
        glibc: GLIBC,
        builder: Builder::Zig,
        prefix: "lib",
        extension: "so",
    },
];

impl Platform {
    /// The `--target` argument (zigbuild takes the glibc version as a suffix).
    pub fn target_arg(&self) -> String {
        match (self.builder, self.glibc) {
            (Builder::Zig, Some(v)) => format!("{}.{v}", self.target),
            _ => self.target.to_string(),
        }
    }

    /// File name of the built library of crate `lib_name` (underscored).
    pub fn built_name(&self, lib_name: &str) -> String {
        format!("{}{lib_name}.{}", self.prefix, self.extension)
    }

    /// binaries/<folder>/<modelIdentifier>.<ext> inside the .fmu.
    pub fn entry(&self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.folder, self.extension
        )
    }

    /// binaries/<arch>-<sys>/<modelIdentifier>.<ext> inside an FMI 3.0 .fmu.
    pub fn entry_fmi3(&self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.fmi3_folder, self.extension
        )
    }
}

/// The platform this packer runs on, built natively (no cross tools needed).
pub fn host() -> Result<Platform, String> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok(native(ALL[0])),
        ("linux", "aarch64") => Ok(native(ALL[4])),
        ("windows", "x86_64") => Ok(native(ALL[1])),
        ("macos", "x86_64") => Ok(native(ALL[2])),
        ("macos", "aarch64") => Ok(native(ALL[3])),
        (os, arch) => Err(format!("no FMI platform folder for {arch} {os}")),
    }
}

/// A host build: plain cargo against the host's own C library.
fn native(p: Platform) -> Platform {
    Platform {
        glibc: None,
        builder: Builder::Cargo,
        ..p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folders_targets_and_entries_follow_the_standard() {
        let folders: Vec<_> = ALL.iter().map(|p| p.folder).collect();
        assert_eq!(
            folders,
            [
                "linux64",
                "win64",
                "darwin64",
                "aarch64-darwin",
                "aarch64-linux"
            ]
        );
        assert_eq!(ALL[0].target_arg(), "x86_64-unknown-linux-gnu.2.17");
        assert_eq!(ALL[4].target_arg(), "aarch64-unknown-linux-gnu.2.17");
        assert_eq!(ALL[1].target_arg(), "x86_64-pc-windows-gnu");
        assert_eq!(
            ALL[1].entry("UnicyclePlant"),
            "binaries/win64/UnicyclePlant.dll"
        );
        assert_eq!(
            ALL[3].built_name("unicycle_plant"),
            "libunicycle_plant.dylib"
        );
        assert_eq!(
            ALL[4].entry("AdaptiveFuzzy"),
            "binaries/aarch64-linux/AdaptiveFuzzy.so"
        );
    }

    #[test]
    fn the_host_build_is_plain_cargo_against_the_host_c_library() {
        let host = host().unwrap();
        assert_eq!(host.builder, Builder::Cargo);
        assert_eq!(host.target_arg(), host.target);
    }
}
