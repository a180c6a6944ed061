//! Driver for instruction counts under callgrind of one right-hand side (`Plant::derivative`),
//! one response (`respond`, `respond-voltage`: `Plant::respond_with` on cached equations), one
//! response with its directional derivative (`tangent`, `tangent-voltage`:
//! `Plant::respond_tangent`) or one feedback-linearization law, at the tilted moving state of
//! the benches:
//!
//! ```text
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/eval_cost derivative printed 10000
//! ```
//!
//! Run with 0 and with N evaluations: (difference) / N is the cost of one.

use nalgebra::Vector2;
use std::hint::black_box;
use unicycle_model::control::feedback_linearization::{torque, FlGains};
use unicycle_model::plant::{Actuation, ActuationTangent, Plant, State};
use unicycle_model::robot::{Robot, Variant};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (what, variant, n) = match &args[1..] {
        [w, v, n] => (w.as_str(), v.as_str(), n.parse::<u32>().expect("count")),
        _ => panic!(
            "usage: eval_cost derivative|voltage|respond|respond-voltage|tangent|tangent-voltage|fl \
             printed|consistent N"
        ),
    };
    let variant = if variant == "consistent" {
        Variant::Consistent
    } else {
        Variant::Printed
    };
    let plant = Plant {
        robot: Robot {
            variant,
            ..Robot::default()
        },
        ..Plant::default()
    };
    let x = State::from([0.7, -0.4, 0.2, -0.15, 1.5, -2.0, 0.3, -0.8]);
    let torque_in = Actuation::Torque(Vector2::new(3.0, -1.5));
    let voltage = Actuation::Voltage {
        v: Vector2::new(2.0, -4.0),
        d: Vector2::new(0.5, 0.0),
    };
    let equations = plant.robot.equations();
    let dx = State::from([0.1, 0.2, -0.3, 0.4, 1.0, -0.5, 0.25, 0.6]);
    let du = ActuationTangent {
        torque: Vector2::new(1.0, 0.5),
        v: Vector2::new(0.3, -0.7),
        d: Vector2::new(0.1, 0.2),
    };
    let mut sum = 0.0;
    for _ in 0..n {
        sum += match what {
            "derivative" => plant.derivative(black_box(&x), &torque_in).unwrap()[6],
            "voltage" => plant.derivative(black_box(&x), &voltage).unwrap()[6],
            "respond" => {
                plant
                    .respond_with(&equations, black_box(&x), &torque_in)
                    .unwrap()
                    .qdd[2]
            }
            "respond-voltage" => {
                plant
                    .respond_with(&equations, black_box(&x), &voltage)
                    .unwrap()
                    .qdd[2]
            }
            "tangent" => {
                plant
                    .respond_tangent(&equations, black_box(&x), &torque_in, black_box(&dx), &du)
                    .unwrap()
                    .1
                    .qdd[2]
            }
            "tangent-voltage" => {
                plant
                    .respond_tangent(&equations, black_box(&x), &voltage, black_box(&dx), &du)
                    .unwrap()
                    .1
                    .qdd[2]
            }
            _ => torque(
                &plant.robot.equations(),
                black_box(&x),
                [0.0, 0.0],
                &FlGains::default(),
                None,
            )
            .unwrap()[0],
        };
    }
    println!("{what}: {n} evaluations, sum {sum}");
}
