//! FMUs loaded with the `fmi` crate, implementing [`Slave`]: FMI 2.0 ([`fmi2`]) and FMI 3.0
//! ([`fmi3`]) co-simulation, picked by the fmiVersion of the archive's modelDescription.xml.
//!
//! [`archive`] extracts what is needed (by the same rules for both versions) and the `fmi`
//! crate parses modelDescription.xml and loads the shared library (`Fmi2Import::binding`,
//! `Fmi3Import::binding`). The instance itself is created with fmi2Instantiate or
//! fmi3InstantiateCoSimulation on that binding rather than with the crate's `instantiate_cs`,
//! because the crate always passes its own logger callback, which drops the log category; ours
//! ([`logger`]) prints instance, status and category to stderr and checks the
//! componentEnvironment (instanceEnvironment) the FMU passes back.
//!
//! This is the master's FFI boundary: every `unsafe` block in the crate is in this module and
//! its [`logger`], each with the reason it is sound.

mod archive;
mod cache;
mod fmi2;
mod fmi3;
mod info;
mod logger;
mod md3;
mod names;

pub use crate::limits::{parse_size, DEFAULT_UNPACK_LIMIT, MAX_FILES};

// For the .ssp loader, which unpacks FMUs from another archive by the same rules.
pub(crate) use crate::limits::Budget;
pub(crate) use archive::{extract as extract_entry, read_text, Archive};

use std::path::Path;

use anyhow::{bail, Context, Result};

use crate::sim::{Slave, Status};
use crate::variables::FmuInfo;
pub use archive::fmi_major;
use archive::Import;
use fmi2::Fmi2Slave;
use fmi3::Fmi3Slave;
pub use logger::{capture_messages, take_messages, LogMessage};

/// How an archive is opened.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LoadOptions {
    /// Bytes that everything extracted from the archive may inflate to in all (`--unpack-limit`).
    pub unpack_limit: u64,
}

impl Default for LoadOptions {
    fn default() -> LoadOptions {
        LoadOptions {
            unpack_limit: DEFAULT_UNPACK_LIMIT,
        }
    }
}

/// What the master reads of a model description besides the instance.
pub(crate) struct Described {
    pub info: FmuInfo,
    pub model_name: String,
    pub can_handle_variable_step: bool,
}

/// One instantiated FMU of either FMI version.
pub struct FmuSlave {
    pub info: FmuInfo,
    pub model_name: String,
    pub can_handle_variable_step: bool,
    /// The major FMI version of the archive: 2 or 3.
    pub fmi_version: u8,
    inner: Inner,
}

/// Boxed: the bindings are large tables of function pointers (one indirection per call).
enum Inner {
    V2(Box<Fmi2Slave>),
    V3(Box<Fmi3Slave>),
}

impl FmuSlave {
    /// Open the FMU, load its library and instantiate it for co-simulation (visible = false,
    /// loggingOn = false). The instance name is the modelIdentifier.
    pub fn load(path: &Path) -> Result<FmuSlave> {
        Self::load_as(path, None)
    }

    /// [`FmuSlave::load`] under the instance name `instance` (None: the modelIdentifier), so
    /// one FMU may be instantiated twice under two names.
    pub fn load_as(path: &Path, instance: Option<&str>) -> Result<FmuSlave> {
        Self::load_with(path, instance, &LoadOptions::default())
    }

    /// [`FmuSlave::load_as`] with other options.
    pub fn load_with(
        path: &Path,
        instance: Option<&str>,
        options: &LoadOptions,
    ) -> Result<FmuSlave> {
        if !path.is_file() {
            bail!("{}: no such file", path.display());
        }
        let import = archive::open(path, options.unpack_limit)
            .with_context(|| format!("{}: cannot import FMU", path.display()))?;
        let (inner, d, fmi_version) = match import {
            Import::V2(i) => {
                let (s, d) = Fmi2Slave::new(path, *i, instance)?;
                (Inner::V2(Box::new(s)), d, 2)
            }
            Import::V3(i) => {
                let (s, d) = Fmi3Slave::new(path, i, instance)?;
                (Inner::V3(Box::new(s)), d, 3)
            }
        };
        Ok(FmuSlave {
            info: d.info,
            model_name: d.model_name,
            can_handle_variable_step: d.can_handle_variable_step,
            fmi_version,
            inner,
        })
    }

    /// fmi2Reset or fmi3Reset: the instance back to the state after instantiation, for the
    /// next run of an in-process caller (the command line runs once and never resets).
    pub fn reset(&mut self) -> Status {
        match &mut self.inner {
            Inner::V2(s) => s.reset(),
            Inner::V3(s) => s.reset(),
        }
    }
}

/// Forward one [`Slave`] call to the slave of the FMU's version.
macro_rules! forward {
    ($($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        impl Slave for FmuSlave {
            fn fmi_version(&self) -> u8 {
                self.fmi_version
            }
            $(
                fn $name(&mut self, $($arg: $ty),*) -> $ret {
                    match &mut self.inner {
                        Inner::V2(s) => s.$name($($arg),*),
                        Inner::V3(s) => s.$name($($arg),*),
                    }
                }
            )*
        }
    };
}

forward! {
    setup_experiment(start: f64, stop: Option<f64>) -> Status;
    enter_initialization_mode() -> Status;
    exit_initialization_mode() -> Status;
    set_real(vrs: &[u32], values: &[f64]) -> Status;
    set_integer(vrs: &[u32], values: &[i32]) -> Status;
    set_boolean(vrs: &[u32], values: &[bool]) -> Status;
    get_real(vrs: &[u32], values: &mut [f64]) -> Status;
    get_integer(vrs: &[u32], values: &mut [i32]) -> Status;
    get_boolean(vrs: &[u32], values: &mut [bool]) -> Status;
    do_step(t: f64, h: f64) -> Status;
    last_successful_time() -> Option<f64>;
    terminated() -> Option<bool>;
    terminate() -> Status;
}
