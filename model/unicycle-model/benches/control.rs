//! The control laws and one integrator call: feedback-linearization torque, adaptive fuzzy
//! output and adaptation, and a 1 ms closed-loop step of the torque-controlled plant.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use unicycle_model::control::adaptive_fuzzy::AdaptiveFuzzy;
use unicycle_model::control::feedback_linearization::{torque, FlGains};
use unicycle_model::integrator::Dopri5;
use unicycle_model::plant::{Actuation, Plant, State};
use unicycle_model::robot::{BETA, THETA, XI};

fn state() -> State {
    let mut x = State::zeros();
    x[THETA] = 0.7;
    x[BETA] = 0.2;
    x[XI] = -0.15;
    x[4 + THETA] = 1.5;
    x[4 + BETA] = 0.3;
    x[4 + XI] = -0.8;
    x
}

fn control(c: &mut Criterion) {
    let plant = Plant::default();
    let x = state();
    let gains = FlGains::default();
    c.bench_function("feedback_linearization/torque", |b| {
        b.iter(|| {
            torque(
                &plant.robot.equations(),
                black_box(&x),
                [0.0, 0.0],
                &gains,
                Some(100.0),
            )
            .unwrap()
        })
    });

    let mut af = AdaptiveFuzzy::paper(&plant.robot, &plant.motors);
    let (s, sd) = ([x[BETA], x[XI]], [x[4 + BETA], x[4 + XI]]);
    c.bench_function("adaptive_fuzzy/output", |b| {
        b.iter(|| af.output(black_box(s), black_box(sd), [0.0, 0.0]).unwrap())
    });
    c.bench_function("adaptive_fuzzy/adapt", |b| {
        b.iter(|| {
            af.adapt(black_box(s), black_box(sd), [0.0, 0.0], 1e-6)
                .unwrap()
        })
    });

    c.bench_function("integrator/closed_loop_fl_1ms", |b| {
        let mut integ = Dopri5::default();
        let mut t = 0.0;
        let mut y = x;
        b.iter(|| {
            integ
                .integrate(t, t + 1e-3, &mut y, |_t, x: &State| {
                    let tq = torque(&plant.robot.equations(), x, [0.0, 0.0], &gains, None)
                        .map_err(|_| ())?;
                    plant.derivative(x, &Actuation::Torque(tq)).map_err(|_| ())
                })
                .unwrap();
            t += 1e-3;
            if t > 3.0 {
                (t, y) = (0.0, x);
            }
        })
    });
}

criterion_group!(benches, control);
criterion_main!(benches);
