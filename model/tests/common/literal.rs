//! Helpers of the literal transcriptions (printed_literal.rs, consistent_literal.rs): random
//! cases, and `V`, a number with the magnitude of its computation for comparing two evaluation
//! orders of one formula. The magnitude is the same formula with every operand replaced by its
//! absolute value and every subtraction by an addition. Any evaluation order rounds within a few
//! tens of ε of it, and cancellation between terms cannot hide a wrong term behind a small result
//! (a relative error against the result itself would).
#![allow(dead_code, non_snake_case)]

use std::ops::{Add, Mul, Neg, Sub};

use nalgebra::{Vector2, Vector4};
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::{Actuation, Plant, Response, State};
use unicycle_model::robot::{Robot, Variant, BETA, PSI, THETA, XI};

use crate::common::Lcg;

/// Allowed |fast − literal| / magnitude: 45 ε.
pub const TOL: f64 = 1e-14;

/// Cases per test.
pub const CASES: usize = 20_000;

/// Each default value times a factor in [0.5, 1.5).
pub fn random_params(rng: &mut Lcg) -> RobotParams {
    RobotParams::from_array(
        RobotParams::default()
            .to_array()
            .map(|d| d * rng.next(0.5, 1.5)),
    )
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

/// One voltage-mode case of the variant: a plant of random parameters and motors, a random state
/// `x`, voltages `v` and disturbances `dist`, and the plant's response `r` to them.
pub struct VoltageCase {
    pub plant: Plant,
    pub x: State,
    pub v: Vector2<f64>,
    pub dist: Vector2<f64>,
    pub r: Response,
}

pub fn voltage_case(rng: &mut Lcg, case: usize, variant: Variant) -> VoltageCase {
    let p = case_params(rng, case);
    let mp = random_motors(rng);
    let (q, qd) = random_q_qd(rng);
    let (v, dist) = (rng.vec2(50.0), rng.vec2(10.0));
    let plant = Plant {
        robot: Robot::new(variant, p),
        motors: mp,
    };
    let x = state(&q, &qd);
    let r = plant
        .respond(&x, &Actuation::Voltage { v, d: dist })
        .unwrap();
    VoltageCase {
        plant,
        x,
        v,
        dist,
        r,
    }
}

/// The motor constants as `V`s: (n, k_m, k_b, B_m, J_m, R_a).
pub fn motor_v(mp: &MotorParams) -> (V, V, V, V, V, V) {
    let MotorParams {
        k_m,
        k_b,
        B_m,
        J_m,
        R_a,
        n_gear,
    } = *mp;
    (
        V::new(n_gear),
        V::new(k_m),
        V::new(k_b),
        V::new(B_m),
        V::new(J_m),
        V::new(R_a),
    )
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
