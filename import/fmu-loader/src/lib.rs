//! A loader for this project's FMU libraries, for the conformance tests (two cdylibs that both
//! export fmi2* symbols cannot be linked into one binary, so they are loaded at run time). It is
//! never linked into an FMU, and the packer does not use it (it asks each FMU crate's
//! `*-describe` program instead).
//!
//! [`Library`] is the plain dlopen handle. [`Fmi2Api`] resolves every fmi2 function of the
//! standard, common, Model Exchange and co-simulation (written once, in [`functions`]) and wraps them in
//! typed methods, so that test code drives an FMU through its real C ABI without writing `unsafe`
//! itself: all pointer juggling, the logger callback and the FMU-state handles live here.
//!
//! # Soundness
//! Calling into a foreign library is only as safe as the library. [`Fmi2Api::load`] therefore
//! accepts only libraries built with this project's runtime (they export the marker symbol
//! `unicycle_fmu_model_description`), whose shims check every pointer, count and handle they
//! receive (see `fmi_export::shims`). Under that premise the methods are safe for callers, the `*_raw`
//! variants included: they pass NULL pointers together with non-zero counts on purpose (the
//! conformance tests check that such calls are refused), but never an array shorter than the
//! count they announce (they assert that before calling). Instances and FMU states are owned Rust
//! values; the few methods that hand an FMU a stale or foreign handle on purpose
//! ([`FmuState::forge`], [`Fmi2Api::forged_instance`]) rely on the runtime's promise that it
//! recognises such handles by address, without dereferencing them.
//!
//! # The logger callback
//! `fmi2CallbackLogger` is variadic and stable Rust cannot define a variadic function, so the
//! callback is the C function in csrc/logger.c (built by build.rs with `cc`); it passes the format
//! and the expanded text to [`log_sink`]'s Rust function.
#![deny(unsafe_op_in_unsafe_fn)]

mod api;
mod args;
mod functions;
#[macro_use]
mod instance;
mod instantiate;
mod library;
mod log_sink;
mod me;
mod status;

pub use api::Fmi2Api;
pub use functions::FMI2_FUNCTIONS;
pub use instance::{FmuState, Instance};
pub use instantiate::{Callbacks, InstantiateArgs};
pub use library::Library;
pub use log_sink::{stray_log_messages, LogRecord, LogSink};
pub use me::{EventInfo, StepEnd};
pub use status::Status;
