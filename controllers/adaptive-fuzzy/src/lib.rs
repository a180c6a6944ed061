//! AF FMU.
