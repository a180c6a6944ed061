//! The plant's variables, declared once: value references, the XML and the get/set dispatch
//! all come from this list.

use model_description::{field, named_fields, Check, Var};
use robot_variables::{
    equations_switch, initial_state_parameters, motor_parameters, robot_parameters, state_outputs,
};

use crate::PlantFmu;

type S = PlantFmu;

pub fn variables() -> Vec<Var<PlantFmu>> {
    let mut vars = robot_parameters::<S>();
    vars.extend(motor_parameters::<S>());
    vars.extend(vec![
        // Configuration.
        Var::parameter("actuation", "", "Integer switch: 1 = torque strategy (inputs T_theta, T_psi); 2 = voltage strategy (inputs v1, v2 drive the DC motors)", field!(S: actuation)).check(Check::int_range(1, 2)),
        equations_switch(field!(S: equations), "Integer switch: 1 = equations of motion as printed in the paper; 2 = physically consistent variant (motors act on relative angles)"),
        Var::parameter("d_amplitude", "V", "Amplitude of the built-in disturbance voltage d_amplitude*sin(d_omega*t) on both motors (voltage strategy)", field!(S: d_amplitude)),
        Var::parameter("d_omega", "rad/s", "Angular frequency of the built-in disturbance voltage", field!(S: d_omega)).check(Check::NON_NEGATIVE),
        Var::parameter("fall_angle", "rad", "The robot has fallen when |beta| or |xi| exceeds this: fmi2DoStep returns fmi2Discard", field!(S: fall_angle)).check(Check::range(1e-6, std::f64::consts::PI)).display_unit("deg"),
        Var::parameter("rtol", "1", "Relative tolerance of the Dormand-Prince 5(4) integrator", field!(S: integrator.config.rtol)).check(Check::range(1e-14, 1.0)),
        Var::parameter("atol", "1", "Absolute tolerance of the integrator (on angles in rad and rates in rad/s alike)", field!(S: integrator.config.atol)).check(Check::range(1e-16, 1.0)),
        Var::parameter("h_max", "s", "Largest internal integrator step when use_h_max is true", field!(S: h_max)).check(Check::POSITIVE),
    ]);
    vars.extend(named_fields!(Var::input, S: inputs {
        T_theta: "N.m", "Torque on the big wheel (torque strategy)";
        T_psi: "N.m", "Torque on the small wheels (torque strategy)";
        v1: "V", "Voltage of motor 1, which drives the small wheels (roll actuator; voltage strategy)";
        v2: "V", "Voltage of motor 2, which drives the big wheel (pitch actuator; voltage strategy)";
        d1: "V", "Disturbance voltage on motor 1, added to the built-in one";
        d2: "V", "Disturbance voltage on motor 2, added to the built-in one";
    }));
    vars.extend(state_outputs::<S>());
    // Computed outputs.
    vars.extend(named_fields!(Var::output, S: out {
        T_theta_applied: "N.m", "Torque actually applied to the big wheel (the input, or the motor's torque through the gear)";
        T_psi_applied: "N.m", "Torque actually applied to the small wheels";
        i1: "A", "Armature current of motor 1 (0 in the torque strategy)";
        i2: "A", "Armature current of motor 2 (0 in the torque strategy)";
    }));
    // The integrator's work, cumulative since initialization.
    vars.extend(named_fields!(Var::output, S: work {
        n_steps: "", "Accepted integrator steps since initialization";
        n_rejected: "", "Rejected integrator steps since initialization (error estimate above the tolerance)";
        n_rhs: "", "Evaluations of the equations of motion by the integrator since initialization";
    }));
    // Last, so that the value references of the variables above stay as they were.
    vars.extend(initial_state_parameters::<S>());
    vars.push(Var::parameter("use_h_max", "", "Whether h_max bounds the integrator's internal steps; false = only the communication step does", field!(S: use_h_max)));
    vars
}
