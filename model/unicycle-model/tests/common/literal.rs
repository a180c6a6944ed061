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
use unicycle_model::robot::{MassBias, Robot, Variant, BETA, PSI, THETA, XI};
use unicycle_model::{consistent, printed};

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

/// The parameters ([`case_params`]) and coordinates ([`random_q_qd`]) of one case.
pub fn random_p_q_qd(rng: &mut Lcg, case: usize) -> (RobotParams, Vector4<f64>, Vector4<f64>) {
    let p = case_params(rng, case);
    let (q, qd) = random_q_qd(rng);
    (p, q, qd)
}

/// M and h of the variant's fast path, asserted to be the bits of the cached equations (what the
/// plant integrates) too.
pub fn fast_m_h(
    variant: Variant,
    p: &RobotParams,
    q: &Vector4<f64>,
    qd: &Vector4<f64>,
) -> MassBias {
    let m_h = match variant {
        Variant::Printed => printed::mass_matrix_and_bias(p, q, qd),
        Variant::Consistent => consistent::mass_matrix_and_bias(p, q, qd),
    };
    assert_eq!(
        Robot::new(variant, *p)
            .equations()
            .mass_matrix_and_bias(q, qd),
        m_h
    );
    m_h
}

/// What drives a case: wheel torques, or motor voltages with disturbances.
#[derive(Clone, Copy, PartialEq)]
pub enum Mode {
    Torque,
    Voltage,
}

/// One random case: a plant of the variant with random parameters (and in voltage mode random
/// motors), a random state `x`, a random actuation `act` and the plant's response `r` to it.
pub struct Case {
    pub plant: Plant,
    pub x: State,
    pub act: Actuation,
    pub r: Response,
}

pub fn random_case(rng: &mut Lcg, case: usize, variant: Variant, mode: Mode) -> Case {
    let p = case_params(rng, case);
    let motors = match mode {
        Mode::Torque => MotorParams::default(),
        Mode::Voltage => random_motors(rng),
    };
    let (q, qd) = random_q_qd(rng);
    let act = match mode {
        Mode::Torque => Actuation::Torque(rng.vec2(60.0)),
        Mode::Voltage => {
            let v = rng.vec2(50.0);
            Actuation::Voltage {
                v,
                d: rng.vec2(10.0),
            }
        }
    };
    let plant = Plant {
        robot: Robot::new(variant, p),
        motors,
    };
    let x = state(&q, &qd);
    let r = plant.respond(&x, &act).unwrap();
    Case { plant, x, act, r }
}

impl Case {
    /// q and q̇, the state's coordinates and rates.
    pub fn q_qd(&self) -> (Vector4<f64>, Vector4<f64>) {
        (
            self.x.fixed_rows::<4>(0).into_owned(),
            self.x.fixed_rows::<4>(4).into_owned(),
        )
    }

    /// The wheel torques of a torque-mode case.
    pub fn torque(&self) -> Vector2<f64> {
        match self.act {
            Actuation::Torque(t) => t,
            Actuation::Voltage { .. } => panic!("a voltage-mode case"),
        }
    }

    /// The residuals of motor k (0: motor 1, 1: motor 2) of a voltage-mode case turning at ω with
    /// ω̇ (L_a = 0, U = (−T_ψ, −T_θ)): i_k R_a − (v_k − k_b ω_k − d_k) and
    /// k_m i_k − (J_m ω̇_k + B_m ω_k + n U_k).
    pub fn motor_residuals(&self, k: usize, omega: V, omega_dot: V) -> [(String, V); 2] {
        let Actuation::Voltage { v, d } = self.act else {
            panic!("a torque-mode case")
        };
        let MotorParams {
            k_m,
            k_b,
            B_m,
            J_m,
            R_a,
            n_gear,
        } = self.plant.motors;
        let [n, k_m, k_b, B_m, J_m, R_a] = [n_gear, k_m, k_b, B_m, J_m, R_a].map(V::new);
        let (i, u) = (
            V::new(self.r.current[k]),
            V::new(-self.r.wheel_torque[1 - k]),
        );
        let (v, d) = (V::new(v[k]), V::new(d[k]));
        [
            (
                format!("current {}", k + 1),
                i * R_a - (v - k_b * omega - d),
            ),
            (
                format!("motor {}", k + 1),
                k_m * i - (J_m * omega_dot + B_m * omega + n * u),
            ),
        ]
    }
}

/// `cases` random cases of `variant` in `mode` from `seed` ([`random_case`]), each residual
/// `residuals` names within TOL of its magnitude; prints the worst.
pub fn check_residuals(
    seed: u64,
    cases: usize,
    (variant, mode): (Variant, Mode),
    residuals: impl Fn(&Case) -> Vec<(String, V)>,
) {
    let mut rng = Lcg(seed);
    let mut worst = 0.0f64;
    for case in 0..cases {
        let c = random_case(&mut rng, case, variant, mode);
        for (what, res) in residuals(&c) {
            let e = residual_rel(res);
            worst = worst.max(e);
            assert!(
                e <= TOL,
                "{what}: residual {:e} of magnitude {:e} at p = {:?}, motors = {:?}, x = {}, {:?}",
                res.v,
                res.mag,
                c.plant.robot.params,
                c.plant.motors,
                c.x,
                c.act
            );
        }
    }
    eprintln!(
        "worst residual / magnitude over {cases} cases: {:.2} eps",
        worst / f64::EPSILON
    );
}

/// "equation 1", "equation 2", ... for the residuals of the equations of motion.
pub fn equations(res: [V; 4]) -> Vec<(String, V)> {
    (1..)
        .zip(res)
        .map(|(i, r)| (format!("equation {i}"), r))
        .collect()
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
