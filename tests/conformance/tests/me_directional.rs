//! fmi2GetDirectionalDerivative on the dlopen'ed libraries against central differences: in Model
//! Exchange ∂der/∂x and ∂der/∂u of the plant (both `equations`, both `actuation`) against
//! fmi2GetDerivatives, ∂theta/∂theta = 1; in co-simulation at a communication point ∂outputs/∂inputs
//! of the plant and the feedback linearization against set-input/get-output.
#![forbid(unsafe_code)]

use conformance::me::*;
use conformance::phase::Phase;
use conformance::*;

const PLANT: &str = "UnicyclePlant";

/// |a - b| within 1e-6 relative (absolute below 1).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn model_exchange_jacobian_columns_match_central_differences_of_the_derivatives() {
    let api = api(PLANT);
    let (nx, _) = counts(&api);
    let (state_vrs, der_vrs) = states_and_derivatives(&api);
    let mut rng = Rng::new(2024);
    let mut compared = 0;
    for equations in [1, 2] {
        for actuation in [1, 2] {
            let (vars, inst) = {
                let (api, vars) = api_and_vars(PLANT);
                let inst = instantiate_me(&api, "dd");
                let vr = [vars.vr("equations"), vars.vr("actuation")];
                expect(
                    &inst,
                    inst.set_integer(&vr, &[equations, actuation]),
                    Status::Ok,
                    "switches",
                );
                initialize(&inst);
                expect(&inst, inst.enter_continuous_time_mode(), Status::Ok, "CT");
                (vars, inst)
            };
            let inputs = real_inputs(&vars);
            for _ in 0..3 {
                let x: Vec<f64> = (0..nx)
                    .map(|i| {
                        if i < 4 {
                            rng.range(-0.3, 0.3)
                        } else {
                            rng.range(-1.0, 1.0)
                        }
                    })
                    .collect();
                let u: Vec<f64> = inputs.iter().map(|_| rng.range(-2.0, 2.0)).collect();
                expect(&inst, inst.set_real(&inputs, &u), Status::Ok, "inputs");
                let knowns: Vec<(u32, bool)> = state_vrs
                    .iter()
                    .map(|&v| (v, true))
                    .chain(inputs.iter().map(|&v| (v, false)))
                    .collect();
                for (j, &(known, is_state)) in knowns.iter().enumerate() {
                    expect(&inst, inst.set_continuous_states(&x), Status::Ok, "x");
                    expect(&inst, inst.set_real(&inputs, &u), Status::Ok, "u");
                    let mut dd = vec![f64::NAN; nx];
                    let s = inst.get_directional_derivative(&der_vrs, &[known], &[1.0], &mut dd);
                    expect(&inst, s, Status::Ok, "fmi2GetDirectionalDerivative");
                    // Central difference along the same coordinate.
                    let base = if is_state { x[j] } else { u[j - nx] };
                    let h = 1e-5 * base.abs().max(1.0);
                    let at = |v: f64| {
                        if is_state {
                            let mut xs = x.clone();
                            xs[j] = v;
                            expect(&inst, inst.set_continuous_states(&xs), Status::Ok, "x±h");
                        } else {
                            expect(&inst, inst.set_real(&[known], &[v]), Status::Ok, "u±h");
                        }
                        let mut d = vec![f64::NAN; nx];
                        expect(
                            &inst,
                            inst.get_derivatives(&mut d),
                            Status::Ok,
                            "der at x±h",
                        );
                        d
                    };
                    let (plus, minus) = (at(base + h), at(base - h));
                    for i in 0..nx {
                        let fd = (plus[i] - minus[i]) / (2.0 * h);
                        assert!(
                            close(dd[i], fd),
                            "equations {equations}, actuation {actuation}: d der[{i}] / d {} = {} (DD) vs {fd} (central), at x {x:?}, u {u:?}",
                            vars.by_vr(known).unwrap().name,
                            dd[i]
                        );
                        compared += 1;
                    }
                    if !is_state {
                        expect(
                            &inst,
                            inst.set_real(&[known], &[base]),
                            Status::Ok,
                            "u back",
                        );
                    }
                }
            }
            // The outputs that are states: ∂theta/∂theta = 1, ∂theta/∂psi = 0.
            let theta = vars.vr("theta");
            let mut out = [f64::NAN; 2];
            let s =
                inst.get_directional_derivative(&[theta, theta], &[state_vrs[0]], &[1.0], &mut out);
            expect(&inst, s, Status::Ok, "∂theta/∂theta");
            assert_eq!(out, [1.0, 1.0]);
            let s =
                inst.get_directional_derivative(&[theta], &[state_vrs[1]], &[1.0], &mut out[..1]);
            expect(&inst, s, Status::Ok, "∂theta/∂psi");
            assert_eq!(out[0], 0.0);
            assert_log_clean(&inst);
        }
    }
    println!("{compared} Jacobian entries compared");
    assert!(compared >= 4 * 3 * nx * (nx + 6));
}

#[test]
fn cosimulation_output_input_derivatives_match_central_differences() {
    let mut rng = Rng::new(99);
    for id in ME_FMUS {
        let (vars, inst) = vars_and_instance(id, "dd-cs");
        lean_if_plant(id, &inst, &vars);
        initialize(&inst);
        expect(&inst, inst.do_step(0.0, 1e-3, true), Status::Ok, "a step");
        let inputs = real_inputs(&vars);
        let outputs = vars.real_outputs();
        let u: Vec<f64> = inputs.iter().map(|_| rng.range(-0.2, 0.2)).collect();
        expect(&inst, inst.set_real(&inputs, &u), Status::Ok, "inputs");
        for (j, &known) in inputs.iter().enumerate() {
            let mut dd = vec![f64::NAN; outputs.len()];
            let s = inst.get_directional_derivative(&outputs, &[known], &[1.0], &mut dd);
            expect(&inst, s, Status::Ok, "fmi2GetDirectionalDerivative");
            let h = 1e-5 * u[j].abs().max(1.0);
            let at = |v: f64| {
                expect(&inst, inst.set_real(&[known], &[v]), Status::Ok, "u±h");
                inst.reals(&outputs).expect("outputs")
            };
            let (plus, minus) = (at(u[j] + h), at(u[j] - h));
            expect(
                &inst,
                inst.set_real(&[known], &[u[j]]),
                Status::Ok,
                "u back",
            );
            for (i, &o) in outputs.iter().enumerate() {
                let fd = (plus[i] - minus[i]) / (2.0 * h);
                assert!(
                    close(dd[i], fd),
                    "{id}: d {} / d {} = {} (DD) vs {fd} (central)",
                    vars.by_vr(o).unwrap().name,
                    vars.by_vr(known).unwrap().name,
                    dd[i]
                );
            }
        }
        assert_log_clean(&inst);
    }
    // The controller in Model Exchange (no states): the same derivatives of its torques.
    let (vars, inst) = me_instance_in("FeedbackLinearization", "fl-me", Phase::ContinuousTimeMode);
    let outputs = vars.real_outputs();
    let beta = vars.vr("beta");
    let mut dd = vec![f64::NAN; outputs.len()];
    let s = inst.get_directional_derivative(&outputs, &[beta], &[1.0], &mut dd);
    expect(&inst, s, Status::Ok, "FL ME DD");
    assert!(
        dd.iter().all(|v| v.is_finite()) && dd.iter().any(|v| *v != 0.0),
        "{dd:?}"
    );
}
