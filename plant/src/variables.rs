//! The plant's variables, declared once: value references, the XML and the get/set dispatch
//! all come from this list.

use model_description::{integer, real, Check, Var};
use robot_variables::{coordinates, model_switch, motor_parameters, robot_parameters};

use crate::PlantFmu;

type S = PlantFmu;

const INPUTS: &[&str] = &["T_theta", "T_psi", "v1", "v2", "d1", "d2"];

pub fn variables() -> Vec<Var<PlantFmu>> {
    use Check::*;
    let mut vars = robot_parameters::<S>();
    vars.extend(motor_parameters::<S>());
    vars.extend(vec![
        // Configuration.
        Var::parameter("actuation", "", "1 = torque strategy (inputs T_theta, T_psi); 2 = voltage strategy (inputs v1, v2 drive the DC motors)", integer!(S: actuation)).check(IntRange(1, 2)),
        model_switch(integer!(S: model), "1 = equations of motion as printed in the paper; 2 = physically consistent variant (motors act on relative angles)"),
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
    ]);
    // The state: initial = exact, so a master sets the initial state through the start values.
    vars.extend(coordinates::<S>(Var::state_output));
    vars.extend(vec![
        // Computed outputs.
        Var::output("T_theta_applied", "N.m", "Torque actually applied to the big wheel (the input, or the motor's torque through the gear)", real!(S: out.T_theta_applied)).depends_on(INPUTS),
        Var::output("T_psi_applied", "N.m", "Torque actually applied to the small wheels", real!(S: out.T_psi_applied)).depends_on(INPUTS),
        Var::output("i1", "A", "Armature current of motor 1 (0 in the torque strategy)", real!(S: out.i1)).depends_on(INPUTS),
        Var::output("i2", "A", "Armature current of motor 2 (0 in the torque strategy)", real!(S: out.i2)).depends_on(INPUTS),
        // The integrator's work, cumulative since initialization.
        Var::output("n_steps", "", "Accepted integrator steps since initialization", integer!(S: work.n_steps)),
        Var::output("n_rejected", "", "Rejected integrator steps since initialization (error estimate above the tolerance)", integer!(S: work.n_rejected)),
        Var::output("n_rhs", "", "Evaluations of the equations of motion by the integrator since initialization", integer!(S: work.n_rhs)),
    ]);
    vars
}
