//! Helpers of the literal transcriptions (printed_literal.rs, consistent_literal.rs): random
//! cases, and `V`, a number with the magnitude of its computation for comparing two evaluation
//! orders of one formula. The magnitude is the same formula with every operand replaced by its
//! absolute value and every subtraction by an addition. Any evaluation order rounds within a few
//! tens of ε of it, and cancellation between terms cannot hide a wrong term behind a small result
//! (a relative error against the result itself would).
#![allow(dead_code, non_snake_case)]

use std::ops::{Add, Mul, Neg, Sub};

use nalgebra::Vector4;
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::State;
use unicycle_model::robot::{BETA, PSI, THETA, XI};

use crate::common::Lcg;

/// Allowed |fast − literal| / magnitude: 45 ε.
pub const TOL: f64 = 1e-14;

/// Cases per test.
pub const CASES: usize = 20_000;

/// Each default value times a factor in [0.5, 1.5).
pub fn random_params(rng: &mut Lcg) -> RobotParams {
    let d = RobotParams::default();
    let mut f = || rng.next(0.5, 1.5);
    RobotParams {
        M: d.M * f(),
        m: d.m * f(),
        m_s: d.m_s * f(),
        R: d.R * f(),
        r: d.r * f(),
        L: d.L * f(),
        I_Bz: d.I_Bz * f(),
        I_Bx: d.I_Bx * f(),
        I_wx: d.I_wx * f(),
        I_wz: d.I_wz * f(),
        I_Sx: d.I_Sx * f(),
        I_Sz: d.I_Sz * f(),
        g: d.g * f(),
    }
}

/// The paper's parameters for the first 500 cases, random ones after.
pub fn case_params(rng: &mut Lcg, case: usize) -> RobotParams {
    if case < 500 {
        RobotParams::default()
    } else {
        random_params(rng)
    }
}

/// Each default motor value times a factor in [0.5, 1.5).
pub fn random_motors(rng: &mut Lcg) -> MotorParams {
    let d = MotorParams::default();
    let mut f = || rng.next(0.5, 1.5);
    MotorParams {
        k_m: d.k_m * f(),
        k_b: d.k_b * f(),
        B_m: d.B_m * f(),
        J_m: d.J_m * f(),
        R_a: d.R_a * f(),
        n_gear: d.n_gear * f(),
    }
}

/// Wheel angles over several turns, lean angles within ±1.5 rad, rates within ±6 rad/s.
pub fn random_q_qd(rng: &mut Lcg) -> (Vector4<f64>, Vector4<f64>) {
    let mut q = Vector4::zeros();
    q[THETA] = rng.next(-20.0, 20.0);
    q[PSI] = rng.next(-20.0, 20.0);
    q[BETA] = rng.next(-1.5, 1.5);
    q[XI] = rng.next(-1.5, 1.5);
    (q, rng.vec4(6.0))
}

pub fn state(q: &Vector4<f64>, qd: &Vector4<f64>) -> State {
    State::from_fn(|i, _| if i < 4 { q[i] } else { qd[i - 4] })
}

/// |residual| / magnitude (0 for an exact zero).
pub fn residual_rel(res: V) -> f64 {
    if res.v == 0.0 {
        0.0
    } else {
        res.v.abs() / res.mag
    }
}

#[derive(Clone, Copy, Debug)]
pub struct V {
    pub v: f64,
    pub mag: f64,
}

impl V {
    pub fn new(v: f64) -> Self {
        Self { v, mag: v.abs() }
    }

    /// |got − self| / magnitude, 0 for equal numbers (also when both are zero).
    pub fn rel(self, got: f64) -> f64 {
        if got == self.v {
            0.0
        } else {
            (got - self.v).abs() / self.mag
        }
    }
}

impl Add for V {
    type Output = V;
    fn add(self, o: V) -> V {
        V {
            v: self.v + o.v,
            mag: self.mag + o.mag,
        }
    }
}

impl Sub for V {
    type Output = V;
    fn sub(self, o: V) -> V {
        V {
            v: self.v - o.v,
            mag: self.mag + o.mag,
        }
    }
}

impl Mul for V {
    type Output = V;
    fn mul(self, o: V) -> V {
        V {
            v: self.v * o.v,
            mag: self.mag * o.mag,
        }
    }
}

impl Neg for V {
    type Output = V;
    fn neg(self) -> V {
        V {
            v: -self.v,
            mag: self.mag,
        }
    }
}

/// Numbers written as they are printed (2, 66.26, −11.71, ...), in either position.
macro_rules! with_f64 {
    ($($tr:ident $f:ident),*) => {$(
        impl $tr<f64> for V {
            type Output = V;
            fn $f(self, o: f64) -> V {
                self.$f(V::new(o))
            }
        }
        impl $tr<V> for f64 {
            type Output = V;
            fn $f(self, o: V) -> V {
                V::new(self).$f(o)
            }
        }
    )*};
}
with_f64!(Add add, Sub sub, Mul mul);
