//! FL FMU.
