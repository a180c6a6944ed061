//! Driver for instruction counts under callgrind of one right-hand side (`Plant::derivative`)
//! or one feedback-linearization law, at the tilted moving state of the benches:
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
use unicycle_model::plant::{Actuation, Plant, State};
use unicycle_model::robot::{Robot, Variant};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (what, variant, n) = match &args[1..] {
        [w, v, n] => (w.as_str(), v.as_str(), n.parse::<u32>().expect("count")),
        _ => panic!("usage: eval_cost derivative|voltage|fl printed|consistent N"),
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
    let mut sum = 0.0;
    for _ in 0..n {
        sum += match what {
            "derivative" => plant.derivative(black_box(&x), &torque_in).unwrap()[6],
            "voltage" => plant.derivative(black_box(&x), &voltage).unwrap()[6],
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
