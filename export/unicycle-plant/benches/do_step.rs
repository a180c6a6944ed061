//! One 1 ms fmi2DoStep of the plant (the model side of it: integration from a tilted, moving
//! state with the default tolerances), in both strategies.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi_export::{CoSimulation, Logger};
use unicycle_plant::PlantFmu;

fn tilted(actuation: i32) -> PlantFmu {
    let mut p = PlantFmu {
        actuation,
        ..Default::default()
    };
    p.x.beta = 0.1;
    p.x.xi = -0.08;
    p.x.theta_dot = 0.5;
    p.x.beta_dot = 0.2;
    p.inputs.T_theta = 2.0;
    p.inputs.v2 = 3.0;
    p.initialize(0.0, &Logger::silent()).unwrap();
    // Warm the step-size proposal as a running simulation has it.
    p.do_step(0.0, 1e-3, &Logger::silent()).unwrap();
    p
}

fn bench(c: &mut Criterion) {
    let log = Logger::silent();
    for (name, actuation) in [("do_step_1ms_torque", 1), ("do_step_1ms_voltage", 2)] {
        let start = tilted(actuation);
        c.bench_function(name, |b| {
            b.iter_batched_ref(
                || start.clone(),
                |p| black_box(p.do_step(1e-3, 1e-3, &log).unwrap()),
                criterion::BatchSize::SmallInput,
            )
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
