//! Declarations shared by several FMUs: the robot and motor parameters (the plant's names and
//! defaults, which the controllers reuse for their nominal model) and the robot's state, which is
//! the plant's output and the controllers' input.
#![forbid(unsafe_code)]
#![allow(non_snake_case)]

pub mod blame;

use model_description::{Access, Check, Known, Var};
use serde::{Deserialize, Serialize};
pub use unicycle_model::params::{MotorParams, RobotParams};
use unicycle_model::plant::State;

/// `pub trait $trait { fn $get(&self) -> &$target; fn $get_mut(&mut self) -> &mut $target; }`:
/// a model state that holds one part the shared declarations read and write.
macro_rules! part_trait {
    ($(#[$doc:meta])* $trait:ident, $get:ident, $get_mut:ident, $target:ty) => {
        $(#[$doc])*
        pub trait $trait {
            fn $get(&self) -> &$target;
            fn $get_mut(&mut self) -> &mut $target;
        }
    };
}

part_trait!(
    /// A model state that holds robot parameters.
    HasRobot, robot, robot_mut, RobotParams
);
part_trait!(
    /// A model state that holds motor parameters.
    HasMotors, motors, motors_mut, MotorParams
);
part_trait!(
    /// A model state that holds the robot's coordinates (as outputs or as inputs).
    HasCoordinates, coordinates, coordinates_mut, Coordinates
);
part_trait!(
    /// A controller state that holds the references of the two controlled angles.
    HasReferences, references, references_mut, References
);
part_trait!(
    /// A plant state that holds [`InitialState`].
    HasInitialState, initial_state, initial_state_mut, InitialState
);

/// The two ways a master gives the plant its initial state: the `*_0` parameters (for tools
/// that set only parameters, such as libcosim's SSP loader) and the start values of the state
/// outputs (initial="approx"). Per coordinate the route set last wins, so any value, 0 included,
/// can be asked for by either route; both default to 0. A `*_0` parameter always reads back the
/// value it was given. Every set of either writes the resolved value into the state, so the
/// state outputs read it at once (also in initialization mode).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct InitialState {
    pub parameters: Coordinates,
    pub starts: Coordinates,
    /// Per coordinate: whether its `*_0` parameter was set after the output's start value.
    pub parameter_last: Routes,
}

/// One flag per coordinate, under the coordinates' names.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Routes {
    pub theta: bool,
    pub psi: bool,
    pub beta: bool,
    pub xi: bool,
    pub theta_dot: bool,
    pub psi_dot: bool,
    pub beta_dot: bool,
    pub xi_dot: bool,
}

impl InitialState {
    /// The state the run starts from.
    pub fn resolve(&self) -> Coordinates {
        let (p, s, last) = (self.parameters, self.starts, self.parameter_last);
        macro_rules! pick {
            ($($f:ident),*) => {
                Coordinates { $($f: if last.$f { p.$f } else { s.$f }),* }
            };
        }
        pick!(theta, psi, beta, xi, theta_dot, psi_dot, beta_dot, xi_dot)
    }
}

/// Implements the `Has*` traits of a model state by naming the field that holds each part:
/// `impl_parts!(PlantFmu { robot: robot, motors: motors, coordinates: x })`.
#[macro_export]
macro_rules! impl_parts {
    ($ty:ty { $($part:ident : $field:ident),* $(,)? }) => {
        $( $crate::impl_parts!(@part $ty, $part, $field); )*
    };
    (@part $ty:ty, robot, $field:ident) => {
        $crate::impl_parts!(@impl $ty, HasRobot, robot, robot_mut, $crate::RobotParams, $field);
    };
    (@part $ty:ty, motors, $field:ident) => {
        $crate::impl_parts!(@impl $ty, HasMotors, motors, motors_mut, $crate::MotorParams, $field);
    };
    (@part $ty:ty, coordinates, $field:ident) => {
        $crate::impl_parts!(@impl $ty, HasCoordinates, coordinates, coordinates_mut, $crate::Coordinates, $field);
    };
    (@part $ty:ty, initial_state, $field:ident) => {
        $crate::impl_parts!(@impl $ty, HasInitialState, initial_state, initial_state_mut, $crate::InitialState, $field);
    };
    (@part $ty:ty, references, $field:ident) => {
        $crate::impl_parts!(@impl $ty, HasReferences, references, references_mut, $crate::References, $field);
    };
    (@impl $ty:ty, $trait:ident, $get:ident, $get_mut:ident, $target:ty, $field:ident) => {
        impl $crate::$trait for $ty {
            fn $get(&self) -> &$target {
                &self.$field
            }
            fn $get_mut(&mut self) -> &mut $target {
                &mut self.$field
            }
        }
    };
}

/// The references of roll and pitch, held constant between steps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct References {
    pub beta_ref: f64,
    pub xi_ref: f64,
}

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

/// Accessors of a field of one part of the state: `field_access!(robot, robot_mut, M)`.
macro_rules! field_access {
    ($get:ident, $get_mut:ident, $field:ident) => {
        Access::of(
            |s: &S| s.$get().$field,
            |s: &mut S, v: f64| s.$get_mut().$field = v,
        )
    };
}

/// A parameter stored in one part of the state: `param!(robot, robot_mut; "M", M, "kg", Check::POSITIVE,
/// "Big wheel mass")`.
macro_rules! param {
    ($get:ident, $get_mut:ident; $name:literal, $f:ident, $unit:literal, $check:expr, $desc:literal) => {
        Var::parameter($name, $unit, $desc, field_access!($get, $get_mut, $f)).check($check)
    };
}

/// The robot parameters of paper Table 1 (names of docs/spec/README.md#parameters).
#[rustfmt::skip]
pub fn robot_parameters<S: HasRobot>() -> Vec<Var<S>> {
    vec![
        param!(robot, robot_mut; "M", M, "kg", Check::POSITIVE, "Big wheel mass"),
        param!(robot, robot_mut; "m", m, "kg", Check::POSITIVE, "Mass of one of the 32 small wheels"),
        param!(robot, robot_mut; "m_s", m_s, "kg", Check::POSITIVE, "Seat plus rider mass"),
        param!(robot, robot_mut; "R", R, "m", Check::POSITIVE, "Big wheel radius"),
        param!(robot, robot_mut; "r", r, "m", Check::POSITIVE, "Small wheel radius"),
        param!(robot, robot_mut; "L", L, "m", Check::POSITIVE, "Distance from the wheel centre to the seat's centre of mass"),
        param!(robot, robot_mut; "I_Bz", I_Bz, "kg.m2", Check::NON_NEGATIVE, "Big wheel inertia about z (paper I_WBigz)"),
        param!(robot, robot_mut; "I_Bx", I_Bx, "kg.m2", Check::NON_NEGATIVE, "Big wheel inertia about x (paper I_WBigx)"),
        param!(robot, robot_mut; "I_wx", I_wx, "kg.m2", Check::NON_NEGATIVE, "Small wheel inertia about x (paper I_Wsmallx, as printed)"),
        param!(robot, robot_mut; "I_wz", I_wz, "kg.m2", Check::NON_NEGATIVE, "Small wheel inertia about z (paper I_Wsmallz, as printed; unused by equations = 2)"),
        param!(robot, robot_mut; "I_Sx", I_Sx, "kg.m2", Check::NON_NEGATIVE, "Seat inertia about x"),
        param!(robot, robot_mut; "I_Sz", I_Sz, "kg.m2", Check::NON_NEGATIVE, "Seat inertia about z"),
        param!(robot, robot_mut; "g", g, "m/s2", Check::NON_NEGATIVE, "Gravitational acceleration"),
    ]
}

/// The motor parameters of paper Table 2 (both motors are identical).
#[rustfmt::skip]
pub fn motor_parameters<S: HasMotors>() -> Vec<Var<S>> {
    vec![
        param!(motors, motors_mut; "k_m", k_m, "N.m/A", Check::POSITIVE, "Motor torque constant (both motors)"),
        param!(motors, motors_mut; "k_b", k_b, "V.s/rad", Check::NON_NEGATIVE, "Motor back-EMF constant"),
        param!(motors, motors_mut; "B_m", B_m, "N.m.s/rad", Check::NON_NEGATIVE, "Motor viscous friction"),
        param!(motors, motors_mut; "J_m", J_m, "kg.m2", Check::NON_NEGATIVE, "Motor rotor inertia"),
        param!(motors, motors_mut; "R_a", R_a, "Ohm", Check::POSITIVE, "Motor armature resistance"),
        param!(motors, motors_mut; "n_gear", n_gear, "1", Check::POSITIVE, "Gear ratio n (the paper's r): wheel rate = -n x motor shaft speed"),
    ]
}

/// The integer switch between the printed equations and the consistent variant. Not named
/// `model`: OMSimulator's SSP import takes that name for its own root and drops the binding.
pub fn equations_switch<S>(access: Access<S>, what: &'static str) -> Var<S> {
    Var::parameter("equations", "", what, access).check(Check::int_range(1, 2))
}

/// Calls `$m!(name, field, unit, display unit, description)` for every coordinate, in the paper's
/// order, and collects the results.
macro_rules! each_coordinate {
    ($m:ident) => {
        vec![
            $m!(
                "theta",
                theta,
                "rad",
                "deg",
                "Rotation angle of the big wheel"
            ),
            $m!(
                "psi",
                psi,
                "rad",
                "deg",
                "Rotation angle of the small wheels"
            ),
            $m!("beta", beta, "rad", "deg", "Roll: left-right lean"),
            $m!("xi", xi, "rad", "deg", "Pitch: forward-back lean"),
            $m!("theta_dot", theta_dot, "rad/s", "deg/s", "Rate of theta"),
            $m!("psi_dot", psi_dot, "rad/s", "deg/s", "Rate of psi"),
            $m!("beta_dot", beta_dot, "rad/s", "deg/s", "Roll rate"),
            $m!("xi_dot", xi_dot, "rad/s", "deg/s", "Pitch rate"),
        ]
    };
}

/// The robot's coordinates as Vars built by `make` (inputs for the controllers), with the plant's
/// names, units and display units.
pub fn coordinates<S: HasCoordinates>(
    make: fn(&'static str, &'static str, &'static str, Access<S>) -> Var<S>,
) -> Vec<Var<S>> {
    macro_rules! c {
        ($name:literal, $f:ident, $unit:literal, $display:literal, $desc:literal) => {
            make(
                $name,
                $unit,
                $desc,
                field_access!(coordinates, coordinates_mut, $f),
            )
            .display_unit($display)
        };
    }
    each_coordinate!(c)
}

/// Accessors that read with `$get`, write the value into `InitialState::$part`, record whether
/// the parameter route (`$from_parameter`) was the last one set, then write the resolved initial
/// value into the coordinates, so the state outputs show it at once:
/// `initial_access!(|s: &S| s.coordinates().beta, starts.beta, false)`.
macro_rules! initial_access {
    ($get:expr, $part:ident . $f:ident, $from_parameter:expr) => {
        Access::of($get, |s: &mut S, v: f64| {
            let initial = s.initial_state_mut();
            initial.$part.$f = v;
            initial.parameter_last.$f = $from_parameter;
            s.coordinates_mut().$f = v;
        })
    };
}

/// The plant's state outputs. initial="approx": the run starts from the start value unless the
/// parameter `*_0` of the coordinate was set after it (see [`InitialState`]); the model computes
/// the actual initial value in initialization.
pub fn state_outputs<S: HasCoordinates + HasInitialState>() -> Vec<Var<S>> {
    macro_rules! c {
        ($name:literal, $f:ident, $unit:literal, $display:literal, $desc:literal) => {
            Var::approx_output(
                $name,
                $unit,
                concat!(
                    $desc,
                    "; the run starts from the value set last of this start value and parameter ",
                    $name,
                    "_0"
                ),
                initial_access!(|s: &S| s.coordinates().$f, starts.$f, false),
            )
            .display_unit($display)
            .initially_depends_on(&[Known::Named(concat!($name, "_0"))])
        };
    }
    each_coordinate!(c)
}

/// The plant's initial-state parameters `theta_0` .. `xi_dot_0` (see [`InitialState`]).
pub fn initial_state_parameters<S: HasCoordinates + HasInitialState>() -> Vec<Var<S>> {
    macro_rules! c {
        ($name:literal, $f:ident, $unit:literal, $display:literal, $desc:literal) => {
            Var::parameter(
                concat!($name, "_0"),
                $unit,
                concat!(
                    "Initial value of ",
                    $name,
                    " (",
                    $desc,
                    "); of this parameter and the start value of output ",
                    $name,
                    " the one set last wins (any value, 0 included)"
                ),
                initial_access!(|s: &S| s.initial_state().parameters.$f, parameters.$f, true),
            )
            .display_unit($display)
        };
    }
    each_coordinate!(c)
}

/// The controllers' inputs: the robot's state (the plant's outputs by name) and the two references.
pub fn controller_inputs<S: HasCoordinates + HasReferences>() -> Vec<Var<S>> {
    let mut v = coordinates::<S>(Var::input);
    v.extend([
        Var::input(
            "beta_ref",
            "rad",
            "Roll reference (held constant between steps)",
            field_access!(references, references_mut, beta_ref),
        )
        .display_unit("deg"),
        Var::input(
            "xi_ref",
            "rad",
            "Pitch reference (held constant between steps)",
            field_access!(references, references_mut, xi_ref),
        )
        .display_unit("deg"),
    ]);
    v
}
