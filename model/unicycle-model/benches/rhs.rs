//! One right-hand-side evaluation of the plant (`Plant::derivative`), for each model variant, at
//! a tilted moving state, in torque and in voltage mode; and one response on cached equations
//! (`respond_with`) against one response with its directional derivative (`respond_tangent`).

#[path = "../tests/common/mod.rs"]
mod common;

use common::tilted_moving_state;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector2;
use unicycle_model::plant::{Actuation, ActuationTangent, Plant, State};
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
        let equations = plant.robot.equations();
        let dx = State::from([0.1, 0.2, -0.3, 0.4, 1.0, -0.5, 0.25, 0.6]);
        let du = ActuationTangent {
            torque: Vector2::new(1.0, 0.5),
            v: Vector2::new(0.3, -0.7),
            d: Vector2::new(0.1, 0.2),
        };
        for (name, act) in [("torque", &torque), ("voltage", &voltage)] {
            c.bench_function(&format!("respond_with/{variant:?}/{name}"), |b| {
                b.iter(|| {
                    plant
                        .respond_with(&equations, black_box(&x), black_box(act))
                        .unwrap()
                })
            });
            c.bench_function(&format!("respond_tangent/{variant:?}/{name}"), |b| {
                b.iter(|| {
                    plant
                        .respond_tangent(
                            &equations,
                            black_box(&x),
                            black_box(act),
                            black_box(&dx),
                            black_box(&du),
                        )
                        .unwrap()
                })
            });
        }
    }
}

criterion_group!(benches, rhs);
criterion_main!(benches);
