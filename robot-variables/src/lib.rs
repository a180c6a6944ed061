//! Declarations shared by several FMUs: the robot and motor parameters (the plant's names and
//! defaults, which the controllers reuse for their nominal model) and the robot's state, which is
//! the plant's output and the controllers' input.
#![forbid(unsafe_code)]
#![allow(non_snake_case)]

pub mod blame;

use model_description::{Access, Check, Var};
use serde::{Deserialize, Serialize};
use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::State;

/// A model state that holds robot parameters.
pub trait HasRobot {
    fn robot(&self) -> &RobotParams;
    fn robot_mut(&mut self) -> &mut RobotParams;
}

/// A model state that holds motor parameters.
pub trait HasMotors {
    fn motors(&self) -> &MotorParams;
    fn motors_mut(&mut self) -> &mut MotorParams;
}

/// A model state that holds the robot's coordinates (as outputs or as inputs).
pub trait HasCoordinates {
    fn coordinates(&self) -> &Coordinates;
    fn coordinates_mut(&mut self) -> &mut Coordinates;
}

/// A controller state that holds the references of the two controlled angles.
pub trait HasReferences {
    fn references(&self) -> &References;
    fn references_mut(&mut self) -> &mut References;
}

/// The references of roll and pitch, held constant between steps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct References {
    pub beta_ref: f64,
    pub xi_ref: f64,
}

/// The inputs of every controller: the plant's state outputs by name, then the references.
pub const CONTROLLER_INPUTS: &[&str] = &[
    "theta",
    "psi",
    "beta",
    "xi",
    "theta_dot",
    "psi_dot",
    "beta_dot",
    "xi_dot",
    "beta_ref",
    "xi_ref",
];

/// The state in the paper's order, under the FMU variable names.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Coordinates {
    pub theta: f64,
    pub psi: f64,
    pub beta: f64,
    pub xi: f64,
    pub theta_dot: f64,
    pub psi_dot: f64,
    pub beta_dot: f64,
    pub xi_dot: f64,
}

impl Coordinates {
    pub fn to_state(self) -> State {
        State::from([
            self.theta,
            self.psi,
            self.beta,
            self.xi,
            self.theta_dot,
            self.psi_dot,
            self.beta_dot,
            self.xi_dot,
        ])
    }

    pub fn from_state(x: &State) -> Self {
        Self {
            theta: x[0],
            psi: x[1],
            beta: x[2],
            xi: x[3],
            theta_dot: x[4],
            psi_dot: x[5],
            beta_dot: x[6],
            xi_dot: x[7],
        }
    }
}

macro_rules! field_access {
    ($trait:ident, $get:ident, $get_mut:ident, $field:ident) => {
        Access::Real {
            get: |s: &S| s.$get().$field,
            set: |s: &mut S, v: f64| s.$get_mut().$field = v,
        }
    };
}

/// The robot parameters of paper Table 1 (names of shared/spec/model.md).
pub fn robot_parameters<S: HasRobot>() -> Vec<Var<S>> {
    use Check::*;
    macro_rules! p {
        ($name:literal, $f:ident, $unit:literal, $check:expr, $desc:literal) => {
            Var::parameter(
                $name,
                $unit,
                $desc,
                field_access!(HasRobot, robot, robot_mut, $f),
            )
            .check($check)
        };
    }
    vec![
        p!("M", M, "kg", Positive, "Big wheel mass"),
        p!("m", m, "kg", Positive, "Mass of one of the 32 small wheels"),
        p!("m_s", m_s, "kg", Positive, "Seat plus rider mass"),
        p!("R", R, "m", Positive, "Big wheel radius"),
        p!("r", r, "m", Positive, "Small wheel radius"),
        p!(
            "L",
            L,
            "m",
            Positive,
            "Distance from the wheel centre to the seat's centre of mass"
        ),
        p!(
            "I_Bz",
            I_Bz,
            "kg.m2",
            NonNegative,
            "Big wheel inertia about z (paper I_WBigz)"
        ),
        p!(
            "I_Bx",
            I_Bx,
            "kg.m2",
            NonNegative,
            "Big wheel inertia about x (paper I_WBigx)"
        ),
        p!(
            "I_wx",
            I_wx,
            "kg.m2",
            NonNegative,
            "Small wheel inertia about x (paper I_Wsmallx, as printed)"
        ),
        p!(
            "I_wz",
            I_wz,
            "kg.m2",
            NonNegative,
            "Small wheel inertia about z (paper I_Wsmallz, as printed; unused by model 2)"
        ),
        p!("I_Sx", I_Sx, "kg.m2", NonNegative, "Seat inertia about x"),
        p!("I_Sz", I_Sz, "kg.m2", NonNegative, "Seat inertia about z"),
        p!("g", g, "m/s2", NonNegative, "Gravitational acceleration"),
    ]
}

/// The motor parameters of paper Table 2 (both motors are identical).
pub fn motor_parameters<S: HasMotors>() -> Vec<Var<S>> {
    use Check::*;
    macro_rules! p {
        ($name:literal, $f:ident, $unit:literal, $check:expr, $desc:literal) => {
            Var::parameter(
                $name,
                $unit,
                $desc,
                field_access!(HasMotors, motors, motors_mut, $f),
            )
            .check($check)
        };
    }
    vec![
        p!(
            "k_m",
            k_m,
            "N.m/A",
            Positive,
            "Motor torque constant (both motors)"
        ),
        p!(
            "k_b",
            k_b,
            "V.s/rad",
            NonNegative,
            "Motor back-EMF constant"
        ),
        p!(
            "B_m",
            B_m,
            "N.m.s/rad",
            NonNegative,
            "Motor viscous friction"
        ),
        p!("J_m", J_m, "kg.m2", NonNegative, "Motor rotor inertia"),
        p!("R_a", R_a, "Ohm", Positive, "Motor armature resistance"),
        p!(
            "n_gear",
            n_gear,
            "",
            Positive,
            "Gear ratio n (the paper's r): wheel rate = -n x motor shaft speed"
        ),
    ]
}

/// The integer switch between the printed equations and the consistent variant.
pub fn model_switch<S>(access: Access<S>, what: &'static str) -> Var<S> {
    Var::parameter("model", "", what, access).check(Check::IntRange(1, 2))
}

/// The robot's coordinates as Vars built by `make` (state outputs for the plant, inputs for the
/// controllers), with the plant's names, units and display units.
pub fn coordinates<S: HasCoordinates>(
    make: fn(&'static str, &'static str, &'static str, Access<S>) -> Var<S>,
) -> Vec<Var<S>> {
    macro_rules! c {
        ($name:literal, $f:ident, $unit:literal, $display:literal, $desc:literal) => {
            make(
                $name,
                $unit,
                $desc,
                field_access!(HasCoordinates, coordinates, coordinates_mut, $f),
            )
            .display_unit($display)
        };
    }
    vec![
        c!(
            "theta",
            theta,
            "rad",
            "deg",
            "Rotation angle of the big wheel"
        ),
        c!(
            "psi",
            psi,
            "rad",
            "deg",
            "Rotation angle of the small wheels"
        ),
        c!("beta", beta, "rad", "deg", "Roll: left-right lean"),
        c!("xi", xi, "rad", "deg", "Pitch: forward-back lean"),
        c!("theta_dot", theta_dot, "rad/s", "deg/s", "Rate of theta"),
        c!("psi_dot", psi_dot, "rad/s", "deg/s", "Rate of psi"),
        c!("beta_dot", beta_dot, "rad/s", "deg/s", "Roll rate"),
        c!("xi_dot", xi_dot, "rad/s", "deg/s", "Pitch rate"),
    ]
}

/// The controllers' inputs ([`CONTROLLER_INPUTS`]): the robot's state and the two references.
pub fn controller_inputs<S: HasCoordinates + HasReferences>() -> Vec<Var<S>> {
    let mut v = coordinates::<S>(Var::input);
    v.extend([
        Var::input(
            "beta_ref",
            "rad",
            "Roll reference (held constant between steps)",
            field_access!(HasReferences, references, references_mut, beta_ref),
        )
        .display_unit("deg"),
        Var::input(
            "xi_ref",
            "rad",
            "Pitch reference (held constant between steps)",
            field_access!(HasReferences, references, references_mut, xi_ref),
        )
        .display_unit("deg"),
    ]);
    v
}
