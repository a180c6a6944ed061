//! fmi2GetReal and fmi2SetReal through the runtime's tables, short calls (whose setters it keeps
//! on the stack, up to 8 values) and longer ones alike: all values or none written, in order,
//! refusals named. (log_calls_differential.rs checks that logging the calls changes no answer.)
#![forbid(unsafe_code)]

use conformance::*;

/// The Real inputs of `id` repeated to `n` entries, and values for them (the last one written
/// for each vr wins).
fn long_call(vars: &Vars, n: usize) -> (Vec<u32>, Vec<f64>) {
    let inputs = real_inputs(vars);
    let vrs: Vec<u32> = (0..n).map(|i| inputs[i % inputs.len()]).collect();
    let values = (0..n).map(|i| 0.01 * (i + 1) as f64).collect();
    (vrs, values)
}

/// `check(id, vars, inst, n)` for every FMU, on one initialized instance named `name` each, and
/// every call length n: short, 8 (the most the runtime keeps on the stack), 9, and long.
fn for_every_length(name: &str, check: impl Fn(&str, &Vars, &Instance, usize)) {
    for (id, _) in FMUS {
        let (vars, inst) = initialized_instance(id, name);
        for n in [2, 8, 9, 40] {
            check(id, &vars, &inst, n);
        }
    }
}

#[test]
fn short_and_long_calls_write_all_values_in_order_and_read_them_back() {
    for_every_length("get_set", |id, vars, inst, n| {
        let (vrs, values) = long_call(vars, n);
        expect(
            inst,
            inst.set_real(&vrs, &values),
            Status::Ok,
            "fmi2SetReal",
        );
        // Read back in one call of the same length: each vr holds its last value.
        let got = inst.reals(&vrs).unwrap();
        for (k, &vr) in vrs.iter().enumerate() {
            let last = vrs.iter().rposition(|&v| v == vr).unwrap();
            assert_eq!(got[k], values[last], "{id}, {n} values: vr {vr}");
        }
        // And one value at a time gives the same.
        for (k, &vr) in vrs.iter().enumerate() {
            assert_eq!(inst.reals(&[vr]).unwrap()[0], got[k], "{id}: vr {vr}");
        }
        assert_log_clean(inst);
    });
}

#[test]
fn a_call_with_one_bad_value_writes_none_and_names_it() {
    for_every_length("get_set_bad", |id, vars, inst, n| {
        let (vrs, good) = long_call(vars, n);
        expect(inst, inst.set_real(&vrs, &good), Status::Ok, "fmi2SetReal");
        let before = inst.reals(&vrs).unwrap();
        let mut bad: Vec<f64> = good.iter().map(|x| x + 0.5).collect();
        bad[n - 1] = f64::NAN;
        inst.log().unwrap().take();
        expect(inst, inst.set_real(&vrs, &bad), Status::Error, "NaN last");
        let log = inst.log().unwrap().take();
        let name = &vars.by_vr(vrs[n - 1]).unwrap().name;
        assert!(
            log.iter()
                .any(|r| r.message.contains(name.as_str()) && r.message.contains("NaN")),
            "{id}, {n} values: the refusal does not name {name} = NaN: {log:?}"
        );
        assert_eq!(
            bits(&inst.reals(&vrs).unwrap()),
            bits(&before),
            "{id}, {n} values: a refused call wrote some of its values"
        );
    });
}

/// The first variable of `id` that `wanted` holds for (`what` names it in the panic if none).
fn first<'a>(vars: &'a Vars, id: &str, what: &str, wanted: impl Fn(&Var) -> bool) -> &'a Var {
    let found = vars.list.iter().find(|v| wanted(v));
    found.unwrap_or_else(|| panic!("{id} has no {what}"))
}

#[test]
fn a_read_with_one_vr_of_another_type_is_refused_by_name() {
    for (id, _) in FMUS {
        let (vars, inst) = initialized_instance(id, "get_set_type");
        let integer = first(&vars, id, "Integer variable", |v| v.ty == Type::Integer);
        for n in [2, 9] {
            let (mut vrs, _) = long_call(&vars, n);
            vrs[n - 1] = integer.vr;
            inst.log().unwrap().take();
            let mut out = vec![0.0; n];
            expect(
                &inst,
                inst.get_real(&vrs, &mut out),
                Status::Error,
                "mixed read",
            );
            let log = inst.log().unwrap().take();
            assert!(
                log.iter()
                    .any(|r| r.message.contains(integer.name.as_str())
                        && r.message.contains("not Real")),
                "{id}: {log:?}"
            );
            // The instance goes on.
            vrs[n - 1] = vrs[0];
            assert!(inst.reals(&vrs).is_ok(), "{id}: no read after a refusal");
        }
    }
}

#[test]
fn an_input_set_in_a_state_that_forbids_it_is_refused_in_short_and_long_calls() {
    // A parameter (fixed, or tunable only before initialization) is not settable while
    // stepping: the tables of the step phase do not hold it.
    for (id, _) in FMUS {
        let (vars, inst) = initialized_instance(id, "get_set_phase");
        let fixed = first(&vars, id, "fixed Real parameter", |v| {
            v.ty == Type::Real && v.causality == "parameter" && !v.settable_stepping()
        });
        for n in [2, 9] {
            let (mut vrs, mut values) = long_call(&vars, n);
            vrs[0] = fixed.vr;
            values[0] = fixed.start_real();
            let before = inst.reals(&vrs).unwrap();
            inst.log().unwrap().take();
            expect(&inst, inst.set_real(&vrs, &values), Status::Error, "fixed");
            let log = inst.log().unwrap().take();
            assert!(
                log.iter().any(|r| r.message.contains(fixed.name.as_str())),
                "{id}: the refusal does not name {}: {log:?}",
                fixed.name
            );
            assert_eq!(bits(&inst.reals(&vrs).unwrap()), bits(&before), "{id}");
        }
    }
}
