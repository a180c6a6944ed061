//! Who made the FMUs, under which licence, and when their description was generated.

pub const AUTHOR: &str = "The unicycle-fmu authors";

pub const COPYRIGHT: &str = "Copyright (c) 2026 the unicycle-fmu authors";

/// The workspace licence (Cargo.toml `license`).
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");

/// A fixed date, not the build time: the GUID is a hash of the whole description, so a clock in
/// it would give every build a new GUID and make the committed XML drift on every run. Today's
/// description format dates from this day; move it forward when the interface changes (the drift
/// test then shows the new date next to the other changes).
pub const GENERATION_DATE_AND_TIME: &str = "2026-12-16T00:00:00Z";
