//! The FMI 3.0 terminalsAndIcons/terminalsAndIcons.xml of a description: terminals that group the
//! signals tools connect as one bus, matched by member name (`matchingRule="bus"`), so a plant's
//! `robot_state` terminal (its state outputs) plugs into a controller's (the same names as
//! inputs), and the controller's `torque_commands` or `voltage_commands` into the plant's.

use std::fmt::Write;

use crate::xml::escape;
use crate::{Causality, Description};

/// The terminals: name, description, the member names (variables of that name, if declared as
/// input or output, are members).
const TERMINALS: &[(&str, &str, &[&str])] = &[
    (
        "robot_state",
        "The robot's state: the angles theta, psi, beta, xi and their rates",
        &[
            "theta",
            "psi",
            "beta",
            "xi",
            "theta_dot",
            "psi_dot",
            "beta_dot",
            "xi_dot",
        ],
    ),
    (
        "torque_commands",
        "The wheel torques of the torque strategy",
        &["T_theta", "T_psi"],
    ),
    (
        "voltage_commands",
        "The motor voltages of the voltage strategy",
        &["v1", "v2"],
    ),
];

/// The document; `None` when no terminal has a member.
pub fn terminals_and_icons<S>(d: &Description<S>) -> Option<String> {
    let mut body = String::new();
    for (name, description, members) in TERMINALS {
        let found: Vec<&str> = members
            .iter()
            .copied()
            .filter(|m| {
                d.variables.iter().any(|v| {
                    v.name == *m && matches!(v.causality, Causality::Input | Causality::Output)
                })
            })
            .collect();
        if found.is_empty() {
            continue;
        }
        let _ = writeln!(
            body,
            r#"    <Terminal name="{name}" matchingRule="bus" description="{}">"#,
            escape(description)
        );
        for m in found {
            let _ = writeln!(
                body,
                r#"      <TerminalMemberVariable variableName="{m}" memberName="{m}" variableKind="signal"/>"#
            );
        }
        let _ = writeln!(body, "    </Terminal>");
    }
    if body.is_empty() {
        return None;
    }
    Some(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  <Terminals>\n{body}  </Terminals>\n</fmiTerminalsAndIcons>\n"
    ))
}
