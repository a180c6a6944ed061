//! The plant's variables, declared once: value references, the XML and the get/set dispatch
//! all come from this list.

use model_description::Known::{self, Inputs, Named as N, Parameters};
use model_description::{field, named_fields, Access, Check, Var};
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
    vars.extend(derivatives());
    declare_dependencies(&mut vars);
    vars
}

/// The coordinates the accelerations depend on (not psi: no term of either model contains it).
const MECHANICS: [Known; 7] = [
    N("theta"),
    N("beta"),
    N("xi"),
    N("theta_dot"),
    N("psi_dot"),
    N("beta_dot"),
    N("xi_dot"),
];

/// The derivatives of the eight continuous states (Model Exchange), named as the standard's
/// convention has it: der(theta) = theta_dot, ..., der(xi_dot) = the pitch acceleration.
fn derivatives() -> Vec<Var<S>> {
    macro_rules! der {
        ($($state:ident: $unit:literal, $desc:literal;)*) => {
            vec![$(Var::derivative(
                concat!("der(", stringify!($state), ")"),
                $unit,
                $desc,
                Access::of(|s: &S| s.der.$state, |s: &mut S, v| s.der.$state = v),
                stringify!($state),
            )),*]
        };
    }
    der! {
        theta: "rad/s", "Derivative of theta (= theta_dot)";
        psi: "rad/s", "Derivative of psi (= psi_dot)";
        beta: "rad/s", "Derivative of beta (= beta_dot)";
        xi: "rad/s", "Derivative of xi (= xi_dot)";
        theta_dot: "rad/s2", "Angular acceleration of the big wheel";
        psi_dot: "rad/s2", "Angular acceleration of the small wheels";
        beta_dot: "rad/s2", "Roll acceleration";
        xi_dot: "rad/s2", "Pitch acceleration";
    }
}

/// What each computed value depends on (the ModelStructure; tests/test_model_structure.py checks
/// it against what the FMU does in both interfaces). Over both strategies: in the torque strategy
/// the voltages do nothing, in the voltage strategy the torques. The initial values depend on
/// the parameters besides (the states' on their `*_0` parameters, declared with the states).
fn declare_dependencies(vars: &mut [Var<S>]) {
    let all_inputs = [Inputs];
    let accelerations: Vec<Known> = MECHANICS.iter().chain(&all_inputs).copied().collect();
    let torque = |own: &'static str| -> Vec<Known> {
        let mut k = MECHANICS.to_vec();
        k.extend([N(own), N("v1"), N("v2"), N("d1"), N("d2")]);
        k
    };
    let rules: Vec<(&str, Vec<Known>, Vec<Known>)> = vec![
        ("der(theta)", vec![N("theta_dot")], vec![]),
        ("der(psi)", vec![N("psi_dot")], vec![]),
        ("der(beta)", vec![N("beta_dot")], vec![]),
        ("der(xi)", vec![N("xi_dot")], vec![]),
        ("der(theta_dot)", accelerations.clone(), vec![Parameters]),
        ("der(psi_dot)", accelerations.clone(), vec![Parameters]),
        ("der(beta_dot)", accelerations.clone(), vec![Parameters]),
        ("der(xi_dot)", accelerations, vec![Parameters]),
        ("T_theta_applied", torque("T_theta"), vec![Parameters]),
        ("T_psi_applied", torque("T_psi"), vec![Parameters]),
        // Motor 1 turns with psi_dot (consistent: psi_dot - beta_dot), motor 2 with theta_dot
        // (theta_dot - xi_dot).
        (
            "i1",
            vec![N("v1"), N("d1"), N("psi_dot"), N("beta_dot")],
            vec![Parameters],
        ),
        (
            "i2",
            vec![N("v2"), N("d2"), N("theta_dot"), N("xi_dot")],
            vec![Parameters],
        ),
        // The integrator's counters: 0 at initialization, changed by steps only.
        ("n_steps", vec![], vec![]),
        ("n_rejected", vec![], vec![]),
        ("n_rhs", vec![], vec![]),
    ];
    for (name, run_time, initial) in rules {
        let var = vars
            .iter_mut()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("declare_dependencies: no variable {name}"));
        var.depends = Some(run_time);
        var.initial_depends = Some(initial);
    }
}
