//! One right-hand-side evaluation of the plant (`Plant::derivative`), for each model variant, at
//! a tilted moving state, in torque and in voltage mode.

#[path = "../tests/common/mod.rs"]
mod common;

use common::tilted_moving_state;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector2;
use unicycle_model::plant::{Actuation, Plant};
use unicycle_model::robot::{Robot, Variant};

fn rhs(c: &mut Criterion) {
    let x = tilted_moving_state();
    for variant in [Variant::Printed, Variant::Consistent] {
        let plant = Plant {
            robot: Robot {
                variant,
                ..Robot::default()
            },
            ..Plant::default()
        };
        let torque = Actuation::Torque(Vector2::new(3.0, -1.5));
        let voltage = Actuation::Voltage {
            v: Vector2::new(2.0, -4.0),
            d: Vector2::new(0.5, 0.0),
        };
        c.bench_function(&format!("derivative/{variant:?}/torque"), |b| {
            b.iter(|| plant.derivative(black_box(&x), black_box(&torque)).unwrap())
        });
        c.bench_function(&format!("derivative/{variant:?}/voltage"), |b| {
            b.iter(|| {
                plant
                    .derivative(black_box(&x), black_box(&voltage))
                    .unwrap()
            })
        });
    }
}

criterion_group!(benches, rhs);
criterion_main!(benches);
