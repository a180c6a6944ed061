//! The AdaptiveFuzzy FMU's variables, declared once.

use model_description::{field, named_fields, Causality, Check, Known, Var};
use robot_variables::{controller_inputs, equations_switch, motor_parameters, robot_parameters};

use crate::{states, AfFmu};

type S = AfFmu;

#[rustfmt::skip] // a declaration table: one variable a line
pub fn variables() -> Vec<Var<S>> {
    let mut v = vec![
        Var::parameter("kp1", "1/s2", "Proportional gain of the roll (beta) loop", field!(S: cfg.kp1)).check(Check::POSITIVE),
        Var::parameter("kd1", "1/s", "Derivative gain of the roll (beta) loop", field!(S: cfg.kd1)).check(Check::POSITIVE),
        Var::parameter("kp2", "1/s2", "Proportional gain of the pitch (xi) loop", field!(S: cfg.kp2)).check(Check::POSITIVE),
        Var::parameter("kd2", "1/s", "Derivative gain of the pitch (xi) loop", field!(S: cfg.kd2)).check(Check::POSITIVE),
        Var::parameter("gamma1", "1", "Adaptation gain of the roll loop (0 = no adaptation); a number in the law's SI units (rad, s, V)", field!(S: cfg.gamma1)).check(Check::NON_NEGATIVE),
        Var::parameter("gamma2", "1", "Adaptation gain of the pitch loop (0 = no adaptation); a number in the law's SI units (rad, s, V)", field!(S: cfg.gamma2)).check(Check::NON_NEGATIVE),
        Var::parameter("Q11", "1", "Q of the Lyapunov equation A'S + SA = -Q, entry (1,1) (both loops); Q is a weight in the law's SI units (rad, s)", field!(S: cfg.q11)).check(Check::POSITIVE),
        Var::parameter("Q12", "1", "Q entry (1,2) = (2,1)", field!(S: cfg.q12)),
        Var::parameter("Q22", "1", "Q entry (2,2)", field!(S: cfg.q22)).check(Check::POSITIVE),
        Var::parameter("v_max", "V", "Voltage limit of both motors", field!(S: cfg.v_max)).check(Check::POSITIVE),
        Var::parameter("g1", "V.s2/rad", "Gain g1 of v1 = F1 + g1 beta_ddot, used when g_from_nominal is false (start: the nominal value for the default parameters)", field!(S: cfg.g1)).check(Check::POSITIVE),
        Var::parameter("g2", "V.s2/rad", "Gain g2 of v2 = F2 + g2 xi_ddot, used when g_from_nominal is false (start: the nominal value for the default parameters)", field!(S: cfg.g2)).check(Check::POSITIVE),
        Var::parameter("mf_sets_angle", "", "Number of Gaussian fuzzy sets on the angle input (beta for loop 1, xi for loop 2)", field!(S: cfg.mf_sets_angle)).check(Check::int_range(1, 64)),
        Var::parameter("mf_sets_rate", "", "Number of Gaussian fuzzy sets on the rate input (beta_dot, xi_dot)", field!(S: cfg.mf_sets_rate)).check(Check::int_range(1, 64)),
        Var::parameter("mf_span_angle", "rad", "Angle set centres are spread evenly on [-span, span]", field!(S: cfg.mf_span_angle)).check(Check::NON_NEGATIVE).display_unit("deg"),
        Var::parameter("mf_span_rate", "rad/s", "Rate set centres are spread evenly on [-span, span]", field!(S: cfg.mf_span_rate)).check(Check::NON_NEGATIVE),
        Var::parameter("mf_sigma_angle", "rad", "Width of the angle sets, used when mf_sigma_from_spacing is false (start: the spacing of the default centres)", field!(S: cfg.mf_sigma_angle)).check(Check::POSITIVE),
        Var::parameter("mf_sigma_rate", "rad/s", "Width of the rate sets, used when mf_sigma_from_spacing is false (start: the spacing of the default centres)", field!(S: cfg.mf_sigma_rate)).check(Check::POSITIVE),
        Var::parameter(
            "mf_centre_angle",
            "rad",
            "Centre of the angle partition: set centres lie on [centre - span, centre + span]",
            field!(S: cfg.mf_centre_angle),
        )
        .display_unit("deg"),
        Var::parameter(
            "mf_centre_rate",
            "rad/s",
            "Centre of the rate partition",
            field!(S: cfg.mf_centre_rate),
        ),
        Var::parameter(
            "fuzzy_inputs",
            "",
            "Integer switch, what the fuzzy systems read: 1 = each loop's angle and rate (beta, beta_dot) and (xi, xi_dot); 2 = its tracking error and error rate (e, e_dot), e = ref - angle (the mf_* angle/rate sets then partition e and e_dot)",
            field!(S: cfg.fuzzy_inputs),
        )
        .check(Check::int_range(1, 2)),
        Var::parameter("f_hat_init", "V", "Initial value of every fuzzy consequent (both loops)", field!(S: cfg.f_hat_init)),
        Var::parameter("projection_bound", "V", "Robust modification: keep every consequent within +-projection_bound when use_projection is true", field!(S: cfg.projection_bound)).check(Check::POSITIVE),
        Var::parameter("freeze_when_saturated", "", "Robust modification: no adaptation while the loop's voltage saturates", field!(S: cfg.freeze_when_saturated)),
        equations_switch(field!(S: equations), "Integer switch, nominal model for g1, g2: 1 = equations as printed in the paper; 2 = physically consistent variant"),
    ];
    v.extend(robot_parameters::<S>());
    v.extend(motor_parameters::<S>());
    v.extend(controller_inputs::<S>());
    v.extend(named_fields!(Var::output, S: out {
        v1: "V", "Voltage of motor 1 (roll actuator), after the limiter";
        v2: "V", "Voltage of motor 2 (pitch actuator), after the limiter";
        F1_hat: "V", "Fuzzy estimate F1_hat of the roll loop";
        F2_hat: "V", "Fuzzy estimate F2_hat of the pitch loop";
        v1_unsat: "V", "Voltage of motor 1 before the limiter";
        v2_unsat: "V", "Voltage of motor 2 before the limiter";
        saturated1: "", "Whether v1 is limited to +-v_max";
        saturated2: "", "Whether v2 is limited to +-v_max";
    }));
    // Last, so that the value references of the variables above stay as they were.
    v.extend([
        Var::parameter("g_from_nominal", "", "Whether g1, g2 are computed from the nominal parameters (R_a/k_m n A22 and A33 at upright, of the equations chosen); false = the parameters g1, g2", field!(S: cfg.g_from_nominal)),
        Var::parameter("mf_sigma_from_spacing", "", "Whether the widths of the sets are the spacing of their centres; false = the parameters mf_sigma_angle, mf_sigma_rate", field!(S: cfg.mf_sigma_from_spacing)),
        Var::parameter("use_projection", "", "Robust modification on or off: whether every consequent is kept within +-projection_bound", field!(S: cfg.use_projection)),
    ]);
    // Last, so that the value references of the variables above stay as they were: the
    // consequents (Model Exchange's continuous states) and their rates.
    v.extend(states::variables());
    // Each loop's outputs are its law at its signals and consequents, at once in both interfaces
    // (co-simulation: a read after a set evaluates the law at the inputs set).
    for var in v.iter_mut().filter(|var| var.causality == Causality::Output) {
        let loop_index = usize::from(var.name.contains('2'));
        var.depends = Some(states::loop_dependencies(loop_index));
        var.initial_depends = Some(vec![Known::Parameters]);
    }
    v
}
