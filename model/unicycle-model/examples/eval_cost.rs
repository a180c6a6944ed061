//! Driver for instruction counts under callgrind of one right-hand side (`Plant::derivative`),
//! one response (`respond`, `respond-voltage`: `Plant::respond_with` on cached equations), one
//! response with its directional derivative (`tangent`, `tangent-voltage`:
//! `Plant::respond_tangent`) or one feedback-linearization law, at the tilted moving state of
//! the benches; or, for the paper's adaptive fuzzy controller (default 5 × 5 layout, printed
//! nominal gains, consequents 0.1 l), one `output` (`af-output`), `adaptation_rates`
//! (`af-rates`), `output_tangent` (`af-tangent`) or `adaptation_rates_tangent`
//! (`af-rates-tangent`) at β, ξ = 0.2, −0.15 with rates 0.3, −0.8 (the variant argument is
//! ignored):
//!
//! ```text
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/eval_cost derivative printed 10000
//! ```
//!
//! Run with 0 and with N evaluations: (difference) / N is the cost of one.

use nalgebra::Vector2;
use std::hint::black_box;
use unicycle_model::control::adaptive_fuzzy::{AdaptiveFuzzy, AfSeed};
use unicycle_model::control::feedback_linearization::{torque, FlGains};
use unicycle_model::params::MotorParams;
use unicycle_model::plant::{Actuation, ActuationTangent, Plant, State};
use unicycle_model::robot::{Robot, Variant};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (what, variant, n) = match &args[1..] {
        [w, v, n] => (w.as_str(), v.as_str(), n.parse::<u32>().expect("count")),
        _ => panic!(
            "usage: eval_cost derivative|voltage|respond|respond-voltage|tangent|tangent-voltage|fl|\
             af-output|af-rates|af-tangent|af-rates-tangent \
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
    let mut af = AdaptiveFuzzy::paper(&plant.robot, &MotorParams::default());
    for l in &mut af.loops {
        let f: Vec<f64> = (0..l.rules()).map(|k| 0.1 * k as f64).collect();
        l.set_f_hat(&f).unwrap();
    }
    let (s, s_dot, s_ref) = ([0.2, -0.15], [0.3, -0.8], [0.0, 0.0]);
    let df = vec![0.01; af.loops[0].rules()];
    let seed = AfSeed {
        s: [0.1, -0.2],
        s_dot: [0.5, 0.3],
        s_ref: [0.0, 0.0],
        f_hat: [&df, &df],
    };
    let (mut r0, mut r1) = (vec![0.0; df.len()], vec![0.0; df.len()]);
    let mut sum = 0.0;
    for _ in 0..n {
        sum += match what {
            "af-output" => af.output(black_box(s), s_dot, s_ref).unwrap().v_unsat[0],
            "af-rates" => {
                af.adaptation_rates(black_box(s), s_dot, s_ref, [&mut r0, &mut r1])
                    .unwrap();
                r0[12]
            }
            "af-tangent" => {
                af.output_tangent(black_box(s), s_dot, s_ref, &seed)
                    .unwrap()
                    .1
                    .v_unsat[0]
            }
            "af-rates-tangent" => {
                af.adaptation_rates_tangent(black_box(s), s_dot, s_ref, &seed, [&mut r0, &mut r1])
                    .unwrap();
                r0[12]
            }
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
