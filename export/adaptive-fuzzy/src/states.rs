//! The consequents f̂ of both loops as declared variables: in Model Exchange they are the
//! FMU's continuous states (the adaptation law of the paper's section 4 is their derivative), in
//! co-simulation they show the consequents after each step. The FMU declares the 5 × 5 rules per
//! loop of the default layout ([`RULES`]); a layout with fewer rules leaves the last states at 0
//! (their rates 0), one with more is refused in Model Exchange and shows its first [`RULES`] in
//! co-simulation.

use model_description::{Access, Known, Var};
use serde::{Deserialize, Serialize};

use crate::AfFmu;

type S = AfFmu;

/// The rules per loop the declared states hold: the default layout's 5 × 5.
pub const RULES: usize = 25;

/// One value per rule of each loop (loop 1: roll, loop 2: pitch).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Consequents {
    pub f1: [f64; RULES],
    pub f2: [f64; RULES],
}

const F1: [&str; RULES] = [
    "f1_hat[1]",
    "f1_hat[2]",
    "f1_hat[3]",
    "f1_hat[4]",
    "f1_hat[5]",
    "f1_hat[6]",
    "f1_hat[7]",
    "f1_hat[8]",
    "f1_hat[9]",
    "f1_hat[10]",
    "f1_hat[11]",
    "f1_hat[12]",
    "f1_hat[13]",
    "f1_hat[14]",
    "f1_hat[15]",
    "f1_hat[16]",
    "f1_hat[17]",
    "f1_hat[18]",
    "f1_hat[19]",
    "f1_hat[20]",
    "f1_hat[21]",
    "f1_hat[22]",
    "f1_hat[23]",
    "f1_hat[24]",
    "f1_hat[25]",
];
const F2: [&str; RULES] = [
    "f2_hat[1]",
    "f2_hat[2]",
    "f2_hat[3]",
    "f2_hat[4]",
    "f2_hat[5]",
    "f2_hat[6]",
    "f2_hat[7]",
    "f2_hat[8]",
    "f2_hat[9]",
    "f2_hat[10]",
    "f2_hat[11]",
    "f2_hat[12]",
    "f2_hat[13]",
    "f2_hat[14]",
    "f2_hat[15]",
    "f2_hat[16]",
    "f2_hat[17]",
    "f2_hat[18]",
    "f2_hat[19]",
    "f2_hat[20]",
    "f2_hat[21]",
    "f2_hat[22]",
    "f2_hat[23]",
    "f2_hat[24]",
    "f2_hat[25]",
];
const DER_F1: [&str; RULES] = [
    "der(f1_hat[1])",
    "der(f1_hat[2])",
    "der(f1_hat[3])",
    "der(f1_hat[4])",
    "der(f1_hat[5])",
    "der(f1_hat[6])",
    "der(f1_hat[7])",
    "der(f1_hat[8])",
    "der(f1_hat[9])",
    "der(f1_hat[10])",
    "der(f1_hat[11])",
    "der(f1_hat[12])",
    "der(f1_hat[13])",
    "der(f1_hat[14])",
    "der(f1_hat[15])",
    "der(f1_hat[16])",
    "der(f1_hat[17])",
    "der(f1_hat[18])",
    "der(f1_hat[19])",
    "der(f1_hat[20])",
    "der(f1_hat[21])",
    "der(f1_hat[22])",
    "der(f1_hat[23])",
    "der(f1_hat[24])",
    "der(f1_hat[25])",
];
const DER_F2: [&str; RULES] = [
    "der(f2_hat[1])",
    "der(f2_hat[2])",
    "der(f2_hat[3])",
    "der(f2_hat[4])",
    "der(f2_hat[5])",
    "der(f2_hat[6])",
    "der(f2_hat[7])",
    "der(f2_hat[8])",
    "der(f2_hat[9])",
    "der(f2_hat[10])",
    "der(f2_hat[11])",
    "der(f2_hat[12])",
    "der(f2_hat[13])",
    "der(f2_hat[14])",
    "der(f2_hat[15])",
    "der(f2_hat[16])",
    "der(f2_hat[17])",
    "der(f2_hat[18])",
    "der(f2_hat[19])",
    "der(f2_hat[20])",
    "der(f2_hat[21])",
    "der(f2_hat[22])",
    "der(f2_hat[23])",
    "der(f2_hat[24])",
    "der(f2_hat[25])",
];

/// `$make(name, access)` for each rule of `$part.$loop`, rule by rule.
macro_rules! per_rule {
    ($names:ident, $part:ident . $loop:ident, $make:expr) => {
        per_rule!(@each $names, $part . $loop, $make; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24)
    };
    (@each $names:ident, $part:ident . $loop:ident, $make:expr; $($i:literal)*) => {
        vec![$($make(
            $names[$i],
            Access::of(|s: &S| s.$part.$loop[$i], |s: &mut S, v| s.$part.$loop[$i] = v),
        )),*]
    };
}

/// The signals a loop's law and adaptation read (its angle, rate and reference).
fn loop_signals(angle: &'static str, rate: &'static str, reference: &'static str) -> Vec<Known> {
    vec![
        Known::Named(angle),
        Known::Named(rate),
        Known::Named(reference),
    ]
}

/// The 2 × [`RULES`] consequents and their derivatives; `loop_deps(i)` is what loop i's values
/// depend on besides its own consequents.
pub fn variables() -> Vec<Var<S>> {
    let state = |name, access| {
        Var::state(
            name,
            "V",
            "Consequent of one fuzzy rule (its centre's output), adapted by the law",
            access,
        )
        .initially_depends_on(&[Known::Named("f_hat_init")])
    };
    let mut v = per_rule!(F1, f_hat.f1, state);
    v.extend(per_rule!(F2, f_hat.f2, state));
    let derivative = |states: &'static [&'static str; RULES], loop_deps: Vec<Known>| {
        move |name: &'static str, access| {
            let i = DER_F1
                .iter()
                .chain(&DER_F2)
                .position(|n| *n == name)
                .expect("a rate")
                % RULES;
            let mut deps = loop_deps.clone();
            // Through the projection and the saturation gate only.
            deps.extend(states.iter().map(|s| Known::Named(s)));
            Var::derivative(
                name,
                "V/s",
                "Adaptation law: the rate of the consequent",
                access,
                states[i],
            )
            .depends_on(&deps)
            .initially_depends_on(&[Known::Parameters])
        }
    };
    v.extend(per_rule!(
        DER_F1,
        f_hat_rate.f1,
        derivative(&F1, loop_signals("beta", "beta_dot", "beta_ref"))
    ));
    v.extend(per_rule!(
        DER_F2,
        f_hat_rate.f2,
        derivative(&F2, loop_signals("xi", "xi_dot", "xi_ref"))
    ));
    v
}

/// What loop `i`'s outputs depend on: its signals and its consequents.
pub fn loop_dependencies(i: usize) -> Vec<Known> {
    let (mut deps, states) = if i == 0 {
        (loop_signals("beta", "beta_dot", "beta_ref"), &F1)
    } else {
        (loop_signals("xi", "xi_dot", "xi_ref"), &F2)
    };
    deps.extend(states.iter().map(|s| Known::Named(s)));
    deps
}
