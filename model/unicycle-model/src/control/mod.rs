//! The paper's control laws.
pub mod adaptive_fuzzy;
pub mod feedback_linearization;
pub mod fuzzy;
pub mod lyapunov;
