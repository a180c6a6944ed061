//! Helpers shared by the model's tests and benchmarks.
#![allow(dead_code)]

use nalgebra::{Vector2, Vector4};
use serde::{de::DeserializeOwned, Serialize};
use unicycle_model::plant::State;
use unicycle_model::robot::{Robot, BETA, PSI, THETA, XI};

/// Compiles only if `T` can be saved in an FMU state.
pub fn assert_serde<T: Serialize + DeserializeOwned + Clone>() {}

/// The torque map at (T_theta, T_psi) = (3, 5) and the motor-rate map at the rates (1, 2, 3, 4).
pub fn maps_at_test_point(rb: &Robot) -> (Vector4<f64>, Vector2<f64>) {
    let tau = rb.torque_matrix() * Vector2::new(3.0, 5.0);
    let w = rb.motor_rate_map() * Vector4::new(1.0, 2.0, 3.0, 4.0);
    (tau, w)
}

/// Small deterministic generator (64-bit LCG, Knuth's constants), uniform in [lo, hi).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// Two values uniform in [-a, a).
    pub fn vec2(&mut self, a: f64) -> Vector2<f64> {
        Vector2::new(self.next(-a, a), self.next(-a, a))
    }

    /// Four values uniform in [-a, a).
    pub fn vec4(&mut self, a: f64) -> Vector4<f64> {
        Vector4::new(
            self.next(-a, a),
            self.next(-a, a),
            self.next(-a, a),
            self.next(-a, a),
        )
    }

    /// A state with angles in [-angle, angle) and rates in [-rate, rate).
    pub fn state(&mut self, angle: f64, rate: f64) -> State {
        State::from_fn(|i, _| {
            if i < 4 {
                self.next(-angle, angle)
            } else {
                self.next(-rate, rate)
            }
        })
    }
}

/// A tilted, moving state away from every symmetry (all eight coordinates non-zero).
pub fn tilted_moving_state() -> State {
    let mut x = State::zeros();
    x[THETA] = 0.7;
    x[PSI] = -0.4;
    x[BETA] = 0.2;
    x[XI] = -0.15;
    x[4 + THETA] = 1.5;
    x[4 + PSI] = -2.0;
    x[4 + BETA] = 0.3;
    x[4 + XI] = -0.8;
    x
}
