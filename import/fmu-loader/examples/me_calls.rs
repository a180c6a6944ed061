//! Model Exchange calls in a plain loop, for the instruction counts of scripts/bench.py: the
//! plant library (dlopen), a Model Exchange instance in continuous-time mode at a tilted, moving
//! state, then N times one of
//!
//! - `derivatives`: fmi2SetContinuousStates (the state moved a little) and fmi2GetDerivatives,
//!   what an integrator asks per right-hand side;
//! - `column`: fmi2SetContinuousStates and one directional-derivative column, the eight
//!   derivatives along one state (what a Jacobian costs per column).
//!
//! ```text
//! me_calls LIBRARY derivatives|column EQUATIONS ACTUATION N
//! ```
//!
//! Run with N and 2N under callgrind: (difference) / N is the cost of one.

use std::path::Path;

use fmu_loader::{Fmi2Api, LogSink, Status};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, lib, mode, equations, actuation, n] = &args[..] else {
        eprintln!("usage: me_calls LIBRARY derivatives|column EQUATIONS ACTUATION N");
        std::process::exit(2);
    };
    let parse = |what: &str, s: &str| -> u64 {
        s.parse().unwrap_or_else(|_| {
            eprintln!("me_calls: {what} = {s:?} is not a whole number");
            std::process::exit(2)
        })
    };
    let (equations, actuation, n) = (
        parse("EQUATIONS", equations),
        parse("ACTUATION", actuation),
        parse("N", n),
    );
    let api = Fmi2Api::load(Path::new(lib)).unwrap_or_else(|e| {
        eprintln!("me_calls: {e}");
        std::process::exit(2)
    });
    let sink = LogSink::new();
    let inst = api
        .instantiate_model_exchange("bench", &sink)
        .expect("fmi2Instantiate for Model Exchange");
    let ok = |what: &str, st: Status| assert_eq!(st, Status::Ok, "{what}: {:?}", sink.records());
    let vr = |name: &str| -> u32 {
        let xml = api.model_description();
        let pattern = format!("name=\"{name}\" valueReference=\"");
        let at = xml
            .find(&pattern)
            .unwrap_or_else(|| panic!("no variable {name}"));
        let rest = &xml[at + pattern.len()..];
        rest[..rest.find('"').expect("quote")].parse().expect("vr")
    };
    ok(
        "fmi2SetupExperiment",
        inst.setup_experiment(None, 0.0, None),
    );
    ok(
        "fmi2SetInteger",
        inst.set_integer(
            &[vr("equations"), vr("actuation")],
            &[equations as i32, actuation as i32],
        ),
    );
    let inputs = [vr("T_theta"), vr("T_psi"), vr("v1"), vr("v2")];
    ok(
        "fmi2SetReal",
        inst.set_real(&inputs, &[-45.0, 3.0, 5.0, -4.0]),
    );
    ok(
        "fmi2EnterInitializationMode",
        inst.enter_initialization_mode(),
    );
    ok(
        "fmi2ExitInitializationMode",
        inst.exit_initialization_mode(),
    );
    ok("fmi2NewDiscreteStates", inst.new_discrete_states().0);
    ok(
        "fmi2EnterContinuousTimeMode",
        inst.enter_continuous_time_mode(),
    );
    let mut x = [0.0, 0.0, 0.1, 0.1, 1.0, -0.5, 0.2, -0.3];
    let mut dx = [0.0; 8];
    let derivatives: Vec<u32> = (0..8)
        .map(|i| {
            let names = [
                "theta",
                "psi",
                "beta",
                "xi",
                "theta_dot",
                "psi_dot",
                "beta_dot",
                "xi_dot",
            ];
            vr(&format!("der({})", names[i]))
        })
        .collect();
    let beta = [vr("beta")];
    for k in 0..n {
        x[2] = 0.1 + 1e-9 * k as f64;
        ok("fmi2SetContinuousStates", inst.set_continuous_states(&x));
        let st = match mode.as_str() {
            "derivatives" => inst.get_derivatives(&mut dx),
            "column" => inst.get_directional_derivative_raw(
                Some(&derivatives),
                8,
                Some(&beta),
                1,
                Some(&[1.0]),
                Some(&mut dx),
            ),
            other => {
                eprintln!("me_calls: mode {other:?} is neither derivatives nor column");
                std::process::exit(2)
            }
        };
        ok(mode, st);
        std::hint::black_box(&dx);
    }
    inst.free();
}
