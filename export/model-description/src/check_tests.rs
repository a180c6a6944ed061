//! One rule, every reader: for every kind of rule and the edge values of every type, the verdict
//! ([`Check::judge`]) against an oracle written from the rule's meaning, and what each reader
//! makes of it: the refusal message, the setter tables' interval, the min and max of the
//! rendered modelDescription.xml, and the SSP parameter-set check after the interface's JSON
//! round trip.

use super::*;
use crate::ssp::{Component, Interface, ParameterSet, Port, System};
use crate::{Causality, Description, ModelInfo, Var};

#[derive(Default)]
struct S {
    x: f64,
    n: i32,
    b: bool,
}

fn rules() -> Vec<Check> {
    let real = |min, max| Check::Real { min, max };
    let int = |min, max| Check::Integer { min, max };
    vec![
        Check::FINITE,
        Check::POSITIVE,
        Check::NON_NEGATIVE,
        Check::range(0.5, 2.0),
        Check::range(-0.0, 0.0),
        Check::range(1e-16, 1.0),
        Check::range(-f64::MAX, f64::MAX),
        real(Some(Min::Open(-1.0)), Some(1.0)),
        real(Some(Min::Open(-5e-324)), Some(0.0)),
        real(Some(Min::Closed(-3.0)), None),
        real(None, Some(-5e-324)),
        real(None, Some(2.0)),
        Check::ANY_INTEGER,
        Check::int_range(1, 2),
        Check::int_range(i32::MIN, -1),
        Check::int_range(i32::MAX, i32::MAX),
        int(Some(0), None),
        int(None, Some(0)),
        Check::Boolean,
    ]
}

fn values() -> Vec<Value> {
    let reals = [
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        0.5,
        0.5f64.next_down(),
        2.0,
        2.0f64.next_up(),
        1.0,
        -1.0,
        -1.0f64.next_up(),
        -3.0,
        -3.0f64.next_down(),
        1e-16,
        1e308,
        f64::MAX,
        -f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];
    let integers = [
        0,
        1,
        2,
        3,
        -1,
        i32::MIN,
        i32::MIN + 1,
        i32::MAX - 1,
        i32::MAX,
    ];
    reals
        .map(Value::Real)
        .into_iter()
        .chain(integers.map(Value::Integer))
        .chain([true, false].map(Value::Boolean))
        .collect()
}

/// The rule's meaning, spelled out with the comparisons of its definition (not through the
/// intervals the implementation computes).
fn oracle(rule: Check, v: Value) -> bool {
    match (rule, v) {
        (Check::Real { min, max }, Value::Real(x)) => {
            x.is_finite()
                && match min {
                    None => true,
                    Some(Min::Closed(a)) => x >= a,
                    Some(Min::Open(a)) => x > a,
                }
                && max.is_none_or(|b| x <= b)
        }
        (Check::Integer { min, max }, Value::Integer(n)) => {
            min.is_none_or(|a| n >= a) && max.is_none_or(|b| n <= b)
        }
        (Check::Boolean, Value::Boolean(_)) => true,
        _ => false,
    }
}

fn same_type(rule: Check, v: Value) -> bool {
    matches!(
        (rule, v),
        (Check::Real { .. }, Value::Real(_))
            | (Check::Integer { .. }, Value::Integer(_))
            | (Check::Boolean, Value::Boolean(_))
    )
}

#[test]
fn the_verdict_the_message_and_the_setter_interval_agree_for_every_rule_and_edge_value() {
    let mut refused = 0;
    for rule in rules() {
        assert_eq!(rule.problem(), None, "{rule:?}");
        for v in values() {
            let verdict = rule.judge(v);
            let place = format!("{rule:?} on {v:?}");
            assert_eq!(verdict.is_ok(), oracle(rule, v), "{place}");
            assert_eq!(rule.admits(v), verdict.is_ok(), "{place}");
            let message = rule.validate("x", v);
            let shown = show(v);
            match verdict {
                Ok(()) => assert_eq!(message, Ok(()), "{place}"),
                Err(Why::OtherType) => {
                    assert!(!same_type(rule, v), "{place}");
                    assert_eq!(
                        message.unwrap_err(),
                        format!("x is a {:?} variable", rule.value_type())
                    );
                }
                Err(Why::NotFinite) => {
                    assert!(matches!(v, Value::Real(x) if !x.is_finite()), "{place}");
                    assert_eq!(
                        message.unwrap_err(),
                        format!("x = {shown} refused: not a finite number")
                    );
                }
                Err(Why::Outside) => {
                    assert!(same_type(rule, v), "{place}");
                    assert_eq!(
                        message.unwrap_err(),
                        format!("x = {shown} refused: {}", rule.requirement())
                    );
                }
            }
            refused += usize::from(verdict.is_err());
            // The setter tables compare against these intervals, for the rule's type only.
            let intervals = (
                rule.real_interval(),
                rule.integer_interval(),
                rule.boolean_interval(),
            );
            let in_table = match (intervals, v) {
                ((Some((lo, hi)), None, None), Value::Real(x)) => lo <= x && x <= hi,
                ((None, Some((lo, hi)), None), Value::Integer(n)) => lo <= n && n <= hi,
                ((None, None, Some((lo, hi))), Value::Boolean(b)) => lo <= b && b <= hi,
                ((None, None, None), _) => panic!("{rule:?}: no interval"),
                ((Some(_), Some(_), _) | (Some(_), _, Some(_)) | (_, Some(_), Some(_)), _) => {
                    panic!("{rule:?}: intervals of two types")
                }
                _ => false,
            };
            assert_eq!(
                in_table,
                verdict.is_ok(),
                "{place}: the setter table's interval"
            );
        }
    }
    assert!(refused > rules().len() * 20, "{refused}");
}

#[test]
fn refusals_say_the_rule_in_the_words_fmi2set_has_always_used() {
    let cases = [
        (
            Check::POSITIVE,
            Value::Real(0.0),
            "x = 0 refused: must be > 0",
        ),
        (
            Check::POSITIVE,
            Value::Real(-0.0),
            "x = -0 refused: must be > 0",
        ),
        (
            Check::NON_NEGATIVE,
            Value::Real(-5e-324),
            "x = -5e-324 refused: must be >= 0",
        ),
        (
            Check::range(1e-6, std::f64::consts::PI),
            Value::Real(4.0),
            "x = 4 refused: must lie in [1e-6, 3.141592653589793]",
        ),
        (
            Check::range(0.5, 2.0),
            Value::Real(f64::NAN),
            "x = NaN refused: not a finite number",
        ),
        (
            Check::FINITE,
            Value::Real(f64::NEG_INFINITY),
            "x = -inf refused: not a finite number",
        ),
        (
            Check::Real {
                min: Some(Min::Open(-1.0)),
                max: Some(1.0),
            },
            Value::Real(-1.0),
            "x = -1 refused: must lie in (-1, 1]",
        ),
        (
            Check::Real {
                min: None,
                max: Some(2.0),
            },
            Value::Real(1e308),
            "x = 1e308 refused: must be <= 2",
        ),
        (
            Check::int_range(1, 2),
            Value::Integer(i32::MIN),
            "x = -2147483648 refused: must lie in [1, 2]",
        ),
        (
            Check::int_range(1, 2),
            Value::Real(1.0),
            "x is a Integer variable",
        ),
        (
            Check::POSITIVE,
            Value::Boolean(true),
            "x is a Real variable",
        ),
        (Check::Boolean, Value::Integer(1), "x is a Boolean variable"),
    ];
    for (rule, v, want) in cases {
        assert_eq!(rule.validate("x", v).unwrap_err(), want, "{rule:?}");
    }
}

/// `(min, max)` of the variable called `name` in a rendered modelDescription.xml.
fn xml_bounds(xml: &str, name: &str) -> (Option<String>, Option<String>) {
    let start = xml
        .find(&format!(r#"name="{name}""#))
        .unwrap_or_else(|| panic!("{name} not in the XML"));
    let element = &xml[start..start + xml[start..].find("</ScalarVariable>").unwrap()];
    let attr = |a: &str| {
        let at = element.find(&format!(" {a}=\""))? + a.len() + 3;
        Some(element[at..at + element[at..].find('"')?].to_string())
    };
    (attr("min"), attr("max"))
}

fn variable(k: usize, rule: Check) -> Var<S> {
    let name: &'static str = format!("v{k}").leak();
    let access = match rule.value_type() {
        ValueType::Real => crate::field!(S: x),
        ValueType::Integer => crate::field!(S: n),
        ValueType::Boolean => crate::field!(S: b),
    };
    Var::parameter(name, "", "a variable under test", access).check(rule)
}

fn description(variables: Vec<Var<S>>) -> Result<Description<S>, String> {
    let info = ModelInfo::minimal("Rules", "rules under test");
    Description::new(info, variables, S::default())
}

#[test]
fn the_xml_bounds_contain_exactly_the_admitted_values_as_far_as_inclusive_bounds_can_say() {
    let rules = rules();
    let d = description(
        rules
            .iter()
            .enumerate()
            .map(|(k, &r)| variable(k, r))
            .collect(),
    )
    .unwrap();
    let xml = d.xml();
    for (k, &rule) in rules.iter().enumerate() {
        let (min, max) = xml_bounds(&xml, &format!("v{k}"));
        if rule == Check::Boolean {
            assert_eq!((&min, &max), (&None, &None), "a Boolean has no bounds");
        }
        for v in values().into_iter().filter(|&v| same_type(rule, v)) {
            let within = |x: f64| {
                min.as_ref().is_none_or(|m| x >= m.parse::<f64>().unwrap())
                    && max.as_ref().is_none_or(|m| x <= m.parse::<f64>().unwrap())
            };
            let (x, exact) = match v {
                Value::Real(x) => (x, x.is_finite()),
                // i32 -> f64 is exact; the XML writes Integer bounds as integers.
                Value::Integer(n) => (f64::from(n), true),
                Value::Boolean(_) => continue,
            };
            let open_end = matches!(rule, Check::Real { min: Some(Min::Open(a)), .. } if x == a);
            if exact && !open_end {
                assert_eq!(
                    within(x),
                    rule.admits(v),
                    "{rule:?} on {v:?}: min {min:?} max {max:?}"
                );
            } else if rule.admits(v) {
                assert!(
                    within(x),
                    "{rule:?} admits {v:?} outside min {min:?} max {max:?}"
                );
            }
        }
        for b in [&min, &max].into_iter().flatten() {
            if rule.value_type() == ValueType::Integer {
                b.parse::<i32>()
                    .unwrap_or_else(|_| panic!("{rule:?}: Integer bound {b}"));
            }
        }
    }
}

#[test]
fn an_ssp_parameter_set_is_checked_by_the_same_rule_after_the_json_round_trip() {
    let rules = rules();
    let ports = rules
        .iter()
        .enumerate()
        .map(|(k, &rule)| Port {
            name: format!("v{k}").leak(),
            causality: Causality::Parameter,
            value_type: rule.value_type(),
            unit: None,
            start: None,
            check: rule,
        })
        .collect();
    let sent = Interface {
        model_identifier: "Rules",
        ports,
    };
    let back = Interface::from_json(sent.to_json().leak()).unwrap();
    for (k, &rule) in rules.iter().enumerate() {
        let port = &back.ports[k];
        // Debug tells -0 from 0: the bounds come back to the bit.
        assert_eq!(format!("{:?}", port.check), format!("{rule:?}"));
        for v in values() {
            let system = System {
                name: "s",
                description: String::new(),
                components: vec![Component {
                    name: "c",
                    interface: back.clone(),
                }],
                parameter_sets: vec![ParameterSet {
                    name: "p",
                    component: "c",
                    values: vec![(port.name, v)],
                }],
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 1e-3,
            };
            let want = rule
                .validate(port.name, v)
                .map_err(|e| format!("parameter set p, c.{}: {e}", port.name));
            assert_eq!(system.check(), want, "{rule:?} on {v:?}");
        }
    }
}

#[test]
fn a_rule_of_another_type_or_that_admits_nothing_is_refused_at_declaration() {
    let real = |min, max| Check::Real { min, max };
    let cases = [
        (
            Var::parameter("n", "", "an Integer", crate::field!(S: n)).check(Check::POSITIVE),
            "variable n is Integer but its rule (Real",
        ),
        (
            Var::parameter("x", "", "a Real", crate::field!(S: x)).check(Check::int_range(0, 2)),
            "variable x is Real but its rule (Integer",
        ),
        (
            Var::parameter("b", "", "a Boolean", crate::field!(S: b)).check(Check::FINITE),
            "variable b is Boolean but its rule (Real",
        ),
        (
            Var::parameter("x", "", "a Real", crate::field!(S: x))
                .check(Check::range(f64::NAN, 1.0)),
            "variable x: a bound of its rule is not a finite number",
        ),
        (
            Var::parameter("x", "", "a Real", crate::field!(S: x))
                .check(real(None, Some(f64::INFINITY))),
            "variable x: a bound of its rule is not a finite number",
        ),
        (
            Var::parameter("x", "", "a Real", crate::field!(S: x)).check(Check::range(2.0, 1.0)),
            "variable x: its rule admits no value",
        ),
        (
            Var::parameter("x", "", "a Real", crate::field!(S: x))
                .check(real(Some(Min::Open(1.0)), Some(1.0))),
            "variable x: its rule admits no value",
        ),
        (
            Var::parameter("n", "", "an Integer", crate::field!(S: n))
                .check(Check::int_range(3, 1)),
            "variable n: its rule admits no value",
        ),
    ];
    for (var, want) in cases {
        let rule = var.check;
        match description(vec![var]) {
            Ok(_) => panic!("{rule:?} accepted"),
            Err(e) => assert!(e.starts_with(want), "{rule:?}: {e}"),
        }
    }
    // The defaults of each type are rules of that type.
    let d = description(vec![
        Var::parameter("x", "", "a Real", crate::field!(S: x)),
        Var::parameter("n", "", "an Integer", crate::field!(S: n)),
        Var::parameter("b", "", "a Boolean", crate::field!(S: b)),
    ])
    .unwrap();
    let defaults: Vec<Check> = d.variables.iter().map(|v| v.check).collect();
    assert_eq!(
        defaults,
        [Check::FINITE, Check::ANY_INTEGER, Check::Boolean]
    );
}
