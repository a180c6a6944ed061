//! Many instances in one process stay independent, and instances created on one thread and
//! stepped on others (also concurrently) give the same results as on one thread.
#![forbid(unsafe_code)]

use std::sync::{Arc, Barrier};

use conformance::*;

const H: f64 = 1e-3;
const STEPS: usize = 50;

/// The parameter or start value varied per instance: (name, value for instance k).
fn variation(id: &str, k: usize) -> (&'static str, f64) {
    match id {
        "UnicyclePlant" => ("beta", 0.01 * (k as f64 + 1.0)),
        "FeedbackLinearization" => ("kp1", 40.0 + 10.0 * k as f64),
        "AdaptiveFuzzy" => ("gamma1", 100.0 * (k as f64 + 1.0)),
        _ => unreachable!(),
    }
}

/// An instance with variation k, set up and initialized.
fn make(api: &Arc<Fmi2Api>, vars: &Vars, id: &str, k: usize) -> Instance {
    let inst = instantiate(api, &format!("{id}_{k}"));
    let (name, value) = variation(id, k);
    expect(
        &inst,
        inst.set_real(&[vars.vr(name)], &[value]),
        Status::Ok,
        name,
    );
    initialize(&inst);
    inst
}

/// One FMU under test: its library, variables, Real inputs and Real outputs.
fn subject(id: &str) -> (Arc<Fmi2Api>, Vars, Vec<u32>, Vec<u32>) {
    let (api, vars) = api_and_vars(id);
    let (inputs, outputs) = (real_inputs(&vars), vars.real_outputs());
    (api, vars, inputs, outputs)
}

/// The outputs of variation k run alone.
fn alone(id: &str, k: usize) -> Vec<Vec<u64>> {
    let (api, vars, inputs, outputs) = subject(id);
    let inst = make(&api, &vars, id, k);
    run_steps(&inst, &inputs, &outputs, 0.0, H, STEPS)
}

#[test]
fn eight_instances_with_different_parameters_stay_independent() {
    for (id, _) in FMUS {
        let (api, vars, inputs, outputs) = subject(id);
        let solo: Vec<_> = (0..8).map(|k| alone(id, k)).collect();
        for k in 1..8 {
            assert_ne!(
                solo[k], solo[0],
                "{id}: variation {k} has no effect; the test would be empty"
            );
        }
        // All eight alive at once, stepped in lockstep, interleaved call by call.
        let all: Vec<Instance> = (0..8).map(|k| make(&api, &vars, id, k)).collect();
        let mut rows = vec![Vec::new(); 8];
        let mut t = 0.0;
        for _ in 0..STEPS {
            let u: Vec<f64> = (0..inputs.len()).map(|j| input_signal(j, t)).collect();
            for inst in &all {
                expect(inst, inst.set_real(&inputs, &u), Status::Ok, "set inputs");
            }
            for inst in &all {
                expect(inst, inst.do_step(t, H, false), Status::Ok, "fmi2DoStep");
            }
            for (k, inst) in all.iter().enumerate() {
                rows[k].push(bits(&inst.reals(&outputs).unwrap()));
            }
            t += H;
        }
        for k in 0..8 {
            assert_eq!(
                rows[k], solo[k],
                "{id}: instance {k} among eight differs from its solo run"
            );
            assert_log_clean(&all[k]);
        }
        // Freeing some instances does not disturb the others.
        let mut all = all;
        let survivor = all.pop().unwrap();
        drop(all);
        expect(
            &survivor,
            survivor.do_step(t, H, false),
            Status::Ok,
            "fmi2DoStep after the others were freed",
        );
    }
}

#[test]
fn instances_created_on_one_thread_step_on_others() {
    for (id, _) in FMUS {
        let (api, vars, inputs, outputs) = subject(id);
        let reference = alone(id, 3);
        // Created (and initialized) on this thread, stepped on a worker, checked on a third.
        let inst = make(&api, &vars, id, 3);
        let (i2, o2) = (inputs.clone(), outputs.clone());
        let (inst, first) = std::thread::spawn(move || {
            let rows = run_steps(&inst, &i2, &o2, 0.0, H, STEPS / 2);
            (inst, rows)
        })
        .join()
        .expect("worker");
        let (i3, o3) = (inputs.clone(), outputs.clone());
        let t_half = {
            let (s, t) = inst.get_real_status(2);
            assert_eq!(s, Status::Ok);
            t
        };
        let (inst, second) = std::thread::spawn(move || {
            let rows = run_steps(&inst, &i3, &o3, t_half, H, STEPS - STEPS / 2);
            (inst, rows)
        })
        .join()
        .expect("worker");
        let rows: Vec<_> = first.into_iter().chain(second).collect();
        assert_eq!(
            rows, reference,
            "{id}: results depend on the calling thread"
        );
        assert_log_clean(&inst);
        // Freed on yet another thread.
        std::thread::spawn(move || drop(inst)).join().unwrap();
    }
}

#[test]
fn four_instances_run_concurrently_on_four_threads() {
    for (id, _) in FMUS {
        let (api, vars, inputs, outputs) = subject(id);
        let solo: Vec<_> = (0..4).map(|k| alone(id, k)).collect();
        let barrier = Arc::new(Barrier::new(4));
        let workers: Vec<_> = (0..4)
            .map(|k| {
                let inst = make(&api, &vars, id, k);
                let (i, o, b) = (inputs.clone(), outputs.clone(), Arc::clone(&barrier));
                std::thread::spawn(move || {
                    b.wait();
                    // Several rounds so that the threads really overlap.
                    let mut last = Vec::new();
                    for round in 0..5 {
                        expect(&inst, inst.reset(), Status::Ok, "fmi2Reset");
                        let (name, value) = variation(id, k);
                        let vr = Vars::of(inst.api()).vr(name);
                        expect(&inst, inst.set_real(&[vr], &[value]), Status::Ok, name);
                        initialize(&inst);
                        let rows = run_steps(&inst, &i, &o, 0.0, H, STEPS);
                        if round > 0 {
                            assert_eq!(rows, last, "round {round} differs");
                        }
                        last = rows;
                    }
                    assert_log_clean(&inst);
                    last
                })
            })
            .collect();
        for (k, w) in workers.into_iter().enumerate() {
            let rows = w
                .join()
                .unwrap_or_else(|_| panic!("{id}: worker {k} panicked"));
            assert_eq!(
                rows, solo[k],
                "{id}: instance {k} on its own thread differs from the solo run"
            );
        }
    }
}
