//! The equations' parameter-only coefficients are cached between steps: a parameter or the
//! `equations` switch changed between two steps must be used by the next step exactly as by a fresh instance.

use fmi_export::{CoSimulation, Logger, StepOutcome};
use unicycle_plant::PlantFmu;

fn started(equations: i32) -> PlantFmu {
    let mut p = PlantFmu {
        equations,
        ..Default::default()
    };
    p.x.beta = 0.1;
    p.x.xi = 0.1;
    p.inputs.T_theta = -45.0;
    p.inputs.T_psi = 3.0;
    p.initialize(0.0, &Logger::silent()).unwrap();
    p
}

fn step(p: &mut PlantFmu, t: f64) {
    assert_eq!(
        p.do_step(t, 1e-3, &Logger::silent()).unwrap(),
        StepOutcome::Completed
    );
}

/// Steps once with the plant's parameters, changes them with `change`, steps again; compares the
/// state bit for bit with a plant that had the changed parameters in its cache from the start
/// of the second step (a copy with the cache of a fresh instance).
fn check(equations: i32, change: impl Fn(&mut PlantFmu)) {
    let mut p = started(equations);
    step(&mut p, 0.0);
    let mut fresh = p.clone();
    change(&mut p);
    change(&mut fresh);
    fresh.cache = Default::default();
    step(&mut p, 1e-3);
    step(&mut fresh, 1e-3);
    let bits = |p: &PlantFmu| {
        [
            p.x.beta,
            p.x.xi,
            p.x.beta_dot,
            p.x.xi_dot,
            p.x.theta_dot,
            p.x.psi_dot,
        ]
        .map(f64::to_bits)
    };
    assert_eq!(bits(&p), bits(&fresh));
    let mut unchanged = started(equations);
    step(&mut unchanged, 0.0);
    step(&mut unchanged, 1e-3);
    assert_ne!(
        bits(&p),
        bits(&unchanged),
        "the change must make a difference"
    );
}

#[test]
fn a_parameter_changed_between_steps_is_used_by_the_next_step() {
    for equations in [1, 2] {
        check(equations, |p| p.robot.m_s *= 1.5);
        check(equations, |p| p.robot.L = 0.3);
        check(equations, |p| p.robot.g = 9.0);
    }
}

#[test]
fn the_equations_changed_between_steps_are_used_by_the_next_step() {
    check(1, |p| p.equations = 2);
    check(2, |p| p.equations = 1);
}
