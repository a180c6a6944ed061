//! The plant's variables, declared once: value references, the XML and the get/set dispatch
//! all come from this list.

use model_description::{integer, real, Check, Var};

use crate::PlantFmu;

type S = PlantFmu;

const INPUTS: &[&str] = &["T_theta", "T_psi", "v1", "v2", "d1", "d2"];

pub fn variables() -> Vec<Var<PlantFmu>> {
    use Check::*;
    vec![
        // Robot (paper Table 1).
        Var::parameter("M", "kg", "Big wheel mass", real!(S: robot.M)).check(Positive),
        Var::parameter("m", "kg", "Mass of one of the 32 small wheels", real!(S: robot.m)).check(Positive),
        Var::parameter("m_s", "kg", "Seat plus rider mass", real!(S: robot.m_s)).check(Positive),
        Var::parameter("R", "m", "Big wheel radius", real!(S: robot.R)).check(Positive),
        Var::parameter("r", "m", "Small wheel radius", real!(S: robot.r)).check(Positive),
        Var::parameter("L", "m", "Distance from the wheel centre to the seat's centre of mass", real!(S: robot.L)).check(Positive),
        Var::parameter("I_Bz", "kg.m2", "Big wheel inertia about z (paper I_WBigz)", real!(S: robot.I_Bz)).check(NonNegative),
        Var::parameter("I_Bx", "kg.m2", "Big wheel inertia about x (paper I_WBigx)", real!(S: robot.I_Bx)).check(NonNegative),
        Var::parameter("I_wx", "kg.m2", "Small wheel inertia about x (paper I_Wsmallx, as printed)", real!(S: robot.I_wx)).check(NonNegative),
        Var::parameter("I_wz", "kg.m2", "Small wheel inertia about z (paper I_Wsmallz, as printed; unused by model 2)", real!(S: robot.I_wz)).check(NonNegative),
        Var::parameter("I_Sx", "kg.m2", "Seat inertia about x", real!(S: robot.I_Sx)).check(NonNegative),
        Var::parameter("I_Sz", "kg.m2", "Seat inertia about z", real!(S: robot.I_Sz)).check(NonNegative),
        Var::parameter("g", "m/s2", "Gravitational acceleration", real!(S: robot.g)).check(NonNegative),
        // Motors (paper Table 2).
        Var::parameter("k_m", "N.m/A", "Motor torque constant (both motors)", real!(S: motors.k_m)).check(Positive),
        Var::parameter("k_b", "V.s/rad", "Motor back-EMF constant", real!(S: motors.k_b)).check(NonNegative),
        Var::parameter("B_m", "N.m.s/rad", "Motor viscous friction", real!(S: motors.B_m)).check(NonNegative),
        Var::parameter("J_m", "kg.m2", "Motor rotor inertia", real!(S: motors.J_m)).check(NonNegative),
        Var::parameter("R_a", "Ohm", "Motor armature resistance", real!(S: motors.R_a)).check(Positive),
        Var::parameter("n_gear", "", "Gear ratio n (the paper's r): wheel rate = -n x motor shaft speed", real!(S: motors.n_gear)).check(Positive),
        // Configuration.
        Var::parameter("actuation", "", "1 = torque strategy (inputs T_theta, T_psi); 2 = voltage strategy (inputs v1, v2 drive the DC motors)", integer!(S: actuation)).check(IntRange(1, 2)),
        Var::parameter("model", "", "1 = equations of motion as printed in the paper; 2 = physically consistent variant (motors act on relative angles)", integer!(S: model)).check(IntRange(1, 2)),
        Var::parameter("d_amplitude", "V", "Amplitude of the built-in disturbance voltage d_amplitude*sin(d_omega*t) on both motors (voltage strategy)", real!(S: d_amplitude)),
        Var::parameter("d_omega", "rad/s", "Angular frequency of the built-in disturbance voltage", real!(S: d_omega)).check(NonNegative),
        Var::parameter("fall_angle", "rad", "The robot has fallen when |beta| or |xi| exceeds this: fmi2DoStep returns fmi2Discard", real!(S: fall_angle)).check(Range(1e-6, std::f64::consts::PI)).display_unit("deg"),
        Var::parameter("rtol", "", "Relative tolerance of the Dormand-Prince 5(4) integrator", real!(S: integrator.config.rtol)).check(Range(1e-14, 1.0)),
        Var::parameter("atol", "", "Absolute tolerance of the integrator (rad, rad/s)", real!(S: integrator.config.atol)).check(Range(1e-16, 1.0)),
        Var::parameter("h_max", "s", "Largest internal integrator step; 0 = limited only by the communication step", real!(S: h_max)).check(NonNegative),
        // Inputs.
        Var::input("T_theta", "N.m", "Torque on the big wheel (torque strategy)", real!(S: inputs.T_theta)),
        Var::input("T_psi", "N.m", "Torque on the small wheels (torque strategy)", real!(S: inputs.T_psi)),
        Var::input("v1", "V", "Voltage of motor 1, which drives the small wheels (roll actuator; voltage strategy)", real!(S: inputs.v1)),
        Var::input("v2", "V", "Voltage of motor 2, which drives the big wheel (pitch actuator; voltage strategy)", real!(S: inputs.v2)),
        Var::input("d1", "V", "Disturbance voltage on motor 1, added to the built-in one", real!(S: inputs.d1)),
        Var::input("d2", "V", "Disturbance voltage on motor 2, added to the built-in one", real!(S: inputs.d2)),
        // State (initial = exact: set the start values to set the initial state).
        Var::state_output("theta", "rad", "Rotation angle of the big wheel", real!(S: x.theta)).display_unit("deg"),
        Var::state_output("psi", "rad", "Rotation angle of the small wheels", real!(S: x.psi)).display_unit("deg"),
        Var::state_output("beta", "rad", "Roll: left-right lean", real!(S: x.beta)).display_unit("deg"),
        Var::state_output("xi", "rad", "Pitch: forward-back lean", real!(S: x.xi)).display_unit("deg"),
        Var::state_output("theta_dot", "rad/s", "Rate of theta", real!(S: x.theta_dot)).display_unit("deg/s"),
        Var::state_output("psi_dot", "rad/s", "Rate of psi", real!(S: x.psi_dot)).display_unit("deg/s"),
        Var::state_output("beta_dot", "rad/s", "Roll rate", real!(S: x.beta_dot)).display_unit("deg/s"),
        Var::state_output("xi_dot", "rad/s", "Pitch rate", real!(S: x.xi_dot)).display_unit("deg/s"),
        // Computed outputs.
        Var::output("T_theta_applied", "N.m", "Torque actually applied to the big wheel (the input, or the motor's torque through the gear)", real!(S: out.T_theta_applied)).depends_on(INPUTS),
        Var::output("T_psi_applied", "N.m", "Torque actually applied to the small wheels", real!(S: out.T_psi_applied)).depends_on(INPUTS),
        Var::output("i1", "A", "Armature current of motor 1 (0 in the torque strategy)", real!(S: out.i1)).depends_on(INPUTS),
        Var::output("i2", "A", "Armature current of motor 2 (0 in the torque strategy)", real!(S: out.i2)).depends_on(INPUTS),
    ]
}
