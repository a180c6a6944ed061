//! Physical parameters of the robot (paper Table 1) and of its DC motors (paper Table 2).
#![allow(non_snake_case)] // the paper's symbols (M, m, m_s, I_Bz, ...) read better than long names

use serde::{Deserialize, Serialize};

/// Robot parameters, SI units, named as in docs/spec/README.md#parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotParams {
    pub M: f64,
    pub m: f64,
    pub m_s: f64,
    pub R: f64,
    pub r: f64,
    pub L: f64,
    pub I_Bz: f64,
    pub I_Bx: f64,
    pub I_wx: f64,
    pub I_wz: f64,
    pub I_Sx: f64,
    pub I_Sz: f64,
    pub g: f64,
}

/// The parameters' names in declaration order, written once: [`RobotParams::to_array`] and
/// [`RobotParams::from_array`] are generated from this list. Exhaustive by construction: the
/// struct literal of `from_array` must name every field, and `to_array` destructures the same
/// list (no `..`), so a new field does not compile until it is listed here.
macro_rules! field_list {
    ($($f:ident),* $(,)?) => {
        impl RobotParams {
            /// The number of parameters; the struct is exactly that many f64 (checked at compile
            /// time below).
            pub const COUNT: usize = [$(stringify!($f)),*].len();

            /// All parameters in declaration order: the key of the equations' cache
            /// ([`EquationsCache`](crate::robot::EquationsCache)).
            pub fn to_array(&self) -> [f64; Self::COUNT] {
                let Self { $($f),* } = *self;
                [$($f),*]
            }

            /// The parameters from values in declaration order, the order of `to_array`.
            pub fn from_array([$($f),*]: [f64; Self::COUNT]) -> Self {
                Self { $($f),* }
            }
        }
    };
}

field_list!(M, m, m_s, R, r, L, I_Bz, I_Bx, I_wx, I_wz, I_Sx, I_Sz, g);

const _: () = assert!(
    std::mem::size_of::<RobotParams>() == std::mem::size_of::<[f64; RobotParams::COUNT]>(),
    "RobotParams gained a field: add it to the field_list! call"
);

impl Default for RobotParams {
    fn default() -> Self {
        Self {
            M: 15.02,
            m: 0.1,
            m_s: 17.87,
            R: 0.25,
            r: 0.015,
            L: 0.28,
            I_Bz: 0.15,
            I_Bx: 0.13,
            I_wx: 1.76,
            I_wz: 1.74,
            I_Sx: 0.000125,
            I_Sz: 0.000625,
            g: 9.81,
        }
    }
}

/// Parameters of each of the two identical permanent-magnet DC motors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorParams {
    /// Torque constant [N.m/A].
    pub k_m: f64,
    /// Back-EMF constant [V.s/rad].
    pub k_b: f64,
    /// Viscous friction [N.m.s/rad].
    pub B_m: f64,
    /// Rotor inertia [kg.m2].
    pub J_m: f64,
    /// Armature resistance [Ohm].
    pub R_a: f64,
    /// Gear ratio (the paper's r).
    pub n_gear: f64,
}

impl Default for MotorParams {
    fn default() -> Self {
        Self {
            k_m: 0.26,
            k_b: 0.01,
            B_m: 0.001,
            J_m: 2e-5,
            R_a: 1.6,
            n_gear: 0.26,
        }
    }
}
