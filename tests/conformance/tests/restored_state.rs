//! A restored FMU state is the same state, counters included: every output variable (Reals,
//! Integers, Booleans) equals, bit for bit, after fmi2GetFMUstate / fmi2SetFMUstate and after
//! fmi2SerializeFMUstate / fmi2DeSerializeFMUstate, at once and after each of N further steps,
//! and both equal the run that went straight on; with the inputs set anew before every step and
//! with the inputs held (then the plant's integrator reuses the last stage of the step before,
//! which the state must carry to count the same evaluations).
#![forbid(unsafe_code)]

use conformance::*;

const H: f64 = 1e-3;
const N1: usize = 40;
const N2: usize = 30;

/// Every output of an FMU, by type.
struct OutputVrs {
    names: Vec<String>,
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
}

impl OutputVrs {
    fn of(vars: &Vars) -> Self {
        let pick = |ty: Type| -> Vec<&Var> {
            vars.list
                .iter()
                .filter(|v| v.is_output() && v.ty == ty)
                .collect()
        };
        let (r, i, b) = (pick(Type::Real), pick(Type::Integer), pick(Type::Boolean));
        Self {
            names: r
                .iter()
                .chain(&i)
                .chain(&b)
                .map(|v| v.name.clone())
                .collect(),
            reals: r.iter().map(|v| v.vr).collect(),
            integers: i.iter().map(|v| v.vr).collect(),
            booleans: b.iter().map(|v| v.vr).collect(),
        }
    }

    /// Every output's value as text that differs whenever the bits differ.
    fn read(&self, inst: &Instance) -> Vec<String> {
        let reals = inst.reals(&self.reals).expect("fmi2GetReal(outputs)");
        let mut integers = vec![0; self.integers.len()];
        expect(
            inst,
            inst.get_integer(&self.integers, &mut integers),
            Status::Ok,
            "fmi2GetInteger(outputs)",
        );
        let mut booleans = vec![false; self.booleans.len()];
        expect(
            inst,
            inst.get_boolean(&self.booleans, &mut booleans),
            Status::Ok,
            "fmi2GetBoolean(outputs)",
        );
        let reals = reals
            .iter()
            .map(|x| format!("{x:?} ({:#018x})", x.to_bits()));
        let integers = integers.iter().map(i32::to_string);
        let booleans = booleans.iter().map(bool::to_string);
        reals.chain(integers).chain(booleans).collect()
    }
}

/// The outputs now and after each of `n` steps from `t0`, the `inputs` set to [`input_signal`]
/// before each step (none: the inputs are held).
fn outputs_on(
    inst: &Instance,
    outs: &OutputVrs,
    inputs: &[u32],
    t0: f64,
    n: usize,
) -> Vec<Vec<String>> {
    let mut rows = vec![outs.read(inst)];
    // Times summed as the FMU sums them: the plant reuses its last stage only at the very time.
    let mut t = t0;
    for _ in 0..n {
        let u: Vec<f64> = (0..inputs.len()).map(|j| input_signal(j, t)).collect();
        if !inputs.is_empty() {
            expect(
                inst,
                inst.set_real(inputs, &u),
                Status::Ok,
                "fmi2SetReal(inputs)",
            );
        }
        expect(inst, inst.do_step(t, H, false), Status::Ok, "fmi2DoStep");
        t += H;
        rows.push(outs.read(inst));
    }
    rows
}

/// Asserts equal rows, naming the first variable and step where they differ.
#[track_caller]
fn same(id: &str, outs: &OutputVrs, a: (&str, &[Vec<String>]), b: (&str, &[Vec<String>])) {
    for (k, (ra, rb)) in a.1.iter().zip(b.1).enumerate() {
        for (name, (va, vb)) in outs.names.iter().zip(ra.iter().zip(rb)) {
            assert_eq!(
                va, vb,
                "{id}: after {k} steps {name} = {va} ({}) but {vb} ({})",
                a.0, b.0
            );
        }
    }
    assert_eq!(a.1.len(), b.1.len());
}

#[test]
fn a_restored_state_equals_in_every_output_counters_included_however_it_was_kept() {
    for (id, _) in FMUS {
        for held in [true, false] {
            restored_alike(id, held);
        }
    }
}

fn restored_alike(id: &str, held: bool) {
    {
        let (api, vars) = api_and_vars(id);
        let outs = OutputVrs::of(&vars);
        let all_inputs = real_inputs(&vars);
        let inputs = if held { vec![] } else { all_inputs.clone() };
        let inst = instantiate(&api, "original");
        lean_if_plant(id, &inst, &vars);
        if id == "UnicyclePlant" {
            // Its integrator's counters are Integer outputs: they are compared too.
            assert!(
                outs.names.iter().any(|n| n == "n_rhs"),
                "{id}: {:?}",
                outs.names
            );
        }
        let id = &format!(
            "{id} (inputs {})",
            if held { "held" } else { "set every step" }
        );
        initialize(&inst);
        run_steps(&inst, &all_inputs, &vars.real_outputs(), 0.0, H, N1);
        let (s, t0) = inst.get_real_status(2);
        expect(&inst, s, Status::Ok, "fmi2LastSuccessfulTime");
        let mut state = Some(new_state(&inst));
        let bytes = inst.serialize_fmu_state(state.as_ref().unwrap()).unwrap();

        let straight = outputs_on(&inst, &outs, &inputs, t0, N2);
        restore(&inst, &state, "fmi2SetFMUstate");
        let via_set = outputs_on(&inst, &outs, &inputs, t0, N2);
        let mut copy = restore_serialized(&inst, &bytes, "the copy");
        let via_bytes = outputs_on(&inst, &outs, &inputs, t0, N2);
        // In another instance, never initialized: the buffer brings everything.
        let other = instantiate(&api, "other");
        let mut elsewhere = restore_serialized(&other, &bytes, "elsewhere");
        let via_other = outputs_on(&other, &outs, &inputs, t0, N2);

        if !held || id.starts_with("UnicyclePlant") {
            assert_ne!(straight[0], straight[N2], "{id}: the outputs do not move");
        }
        same(
            id,
            &outs,
            ("went straight on", &straight),
            ("fmi2SetFMUstate", &via_set),
        );
        same(
            id,
            &outs,
            ("fmi2SetFMUstate", &via_set),
            ("fmi2DeSerializeFMUstate", &via_bytes),
        );
        same(
            id,
            &outs,
            ("same instance", &via_bytes),
            ("another instance", &via_other),
        );
        println!(
            "{id}: {} outputs equal over {N2} steps after each restore",
            outs.names.len()
        );
        for (i, s) in [
            (&inst, &mut state),
            (&inst, &mut copy),
            (&other, &mut elsewhere),
        ] {
            free_state(i, s);
        }
        assert_log_clean(&inst);
        assert_log_clean(&other);
    }
}
