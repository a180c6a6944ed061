//! Driver for instruction counts of the plant's communication step under callgrind:
//!
//! ```text
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/step_cost torque printed 1000
//! ```
//!
//! run once with 0 steps and once with N: (difference) / N is the cost of one 1 ms step of the
//! model (PlantFmu::do_step, without the FMI shim). Cases: torque T = (−45, 3) N m or voltage
//! v = (3, −2) V, printed or consistent model, from β = ξ = 0.1 rad.

use fmi_export::{CoSimulation, Logger, StepOutcome};
use unicycle_plant::PlantFmu;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (strategy, model, steps) = match &args[1..] {
        [s, m, n] => (s.as_str(), m.as_str(), n.parse::<u32>().expect("steps")),
        _ => panic!("usage: step_cost torque|voltage printed|consistent STEPS"),
    };
    let mut p = PlantFmu {
        actuation: if strategy == "voltage" { 2 } else { 1 },
        equations: if model == "consistent" { 2 } else { 1 },
        ..Default::default()
    };
    p.x.beta = 0.1;
    p.x.xi = 0.1;
    p.inputs.T_theta = -45.0;
    p.inputs.T_psi = 3.0;
    p.inputs.v1 = 3.0;
    p.inputs.v2 = -2.0;
    let log = Logger::silent();
    p.initialize(0.0, &log).unwrap();
    let h = 1e-3;
    let mut done = 0;
    while done < steps {
        if p.do_step(f64::from(done) * h, h, &log).unwrap() != StepOutcome::Completed {
            panic!("fell after {done} steps; choose fewer");
        }
        done += 1;
    }
    println!(
        "{strategy} {model}: {done} steps, beta = {}, xi = {}",
        p.x.beta, p.x.xi
    );
}
