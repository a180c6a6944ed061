//! The single-wheel robot of Fateh and Keighobadi: its equations of motion (as printed in the
//! paper, and a physically consistent variant), its two DC motors, an embedded Runge-Kutta
//! integrator and the paper's two control laws, with exact directional derivatives of the
//! response and of the feedback-linearization law (dual numbers, [`dual`]). Plain safe Rust: no
//! FMI types here.
#![forbid(unsafe_code)]

pub mod consistent;
pub mod control;
pub mod coordinates;
pub mod dual;
pub mod integrator;
pub mod linear;
pub mod params;
pub mod plant;
pub mod printed;
pub mod robot;
pub mod trig; // public for the tests that transcribe the equations with the same sines
