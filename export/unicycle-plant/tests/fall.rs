//! A fall inside one long communication step is found by the integrator (checked at every
//! accepted step, located on the dense output): the same crossing time whatever the step.
//! tests/test_fall.py checks the same crossing through fmpy and the built .fmu (see its note).

use fmi_export::{CoSimulation, Logger, StepOutcome};
use unicycle_plant::PlantFmu;

fn tilted(equations: i32) -> PlantFmu {
    let mut p = PlantFmu {
        equations,
        ..Default::default()
    };
    p.x.beta = 0.3;
    p.initialize(0.0, &Logger::silent()).unwrap();
    p
}

/// Steps of size h from 0 until a step is discarded: (reached, reason, plant after).
fn fall_with_steps(equations: i32, h: f64) -> (f64, String, PlantFmu) {
    let log = Logger::silent();
    let mut p = tilted(equations);
    for k in 0..100_000u32 {
        let t = f64::from(k) * h;
        match p.do_step(t, h, &log).unwrap() {
            StepOutcome::Completed => {}
            StepOutcome::Discarded { reached, reason } => return (reached, reason, p),
        }
    }
    panic!("no fall with h = {h}");
}

#[test]
fn one_long_step_and_many_short_ones_find_the_same_fall() {
    for equations in [1, 2] {
        let (t_short, reason, p) = fall_with_steps(equations, 1e-3);
        println!("equations {equations}, h = 1 ms: {reason}");
        for h in [1.0, 2.0, 5.0, 1e6] {
            let (t_long, reason_long, q) = fall_with_steps(equations, h);
            println!(
                "equations {equations}, h = {h}: reached {t_long} (1 ms: {t_short}, difference {:.3e} s); {reason_long}",
                t_long - t_short
            );
            assert!(
                (t_long - t_short).abs() < 1e-9,
                "equations {equations}, h = {h}"
            );
            // The outputs are the state at the crossing: one angle at fall_angle (to the
            // accuracy of the located time), the other inside.
            let edge = q.x.beta.abs().max(q.x.xi.abs());
            assert!(
                edge >= q.fall_angle && edge < q.fall_angle + 1e-6,
                "{:?}",
                q.x
            );
            assert!((q.x.beta - p.x.beta).abs() < 1e-6 && (q.x.xi - p.x.xi).abs() < 1e-6);
            assert!(reason_long.contains("fell at t = ") && reason_long.contains("fall_angle"));
        }
        assert!(
            0.1 < t_short && t_short < 1.0,
            "equations {equations}: {t_short}"
        );
    }
}

#[test]
fn a_fallen_initial_state_is_discarded_at_once_with_the_angle_named() {
    let mut p = PlantFmu::default();
    p.x.beta = 1e308;
    p.initialize(0.0, &Logger::silent()).unwrap();
    match p.do_step(0.0, 1e-3, &Logger::silent()).unwrap() {
        StepOutcome::Discarded { reached, reason } => {
            println!("{reason}");
            assert_eq!(reached, 0.0);
            assert!(reason.contains("|beta| = 1e308 rad"), "{reason}");
            assert!(!reason.contains("inf"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
}
