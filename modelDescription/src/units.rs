//! The units the project's FMUs use, with their SI base-unit exponents and display units.

/// One `<Unit>` of UnitDefinitions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDefinition {
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i8; 8],
    /// (name, factor): display value = factor · value.
    pub display: &'static [(&'static str, f64)],
}

pub(crate) const BASE_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

const DEG: f64 = 57.295_779_513_082_32;

const UNITS: &[UnitDefinition] = &[
    // Dimensionless numbers: ratios, tolerances, gains of the adaptive law.
    UnitDefinition {
        name: "1",
        base: [0, 0, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "rad",
        base: [0, 0, 0, 0, 0, 0, 0, 1],
        display: &[("deg", DEG)],
    },
    UnitDefinition {
        name: "rad/s",
        base: [0, 0, -1, 0, 0, 0, 0, 1],
        display: &[("deg/s", DEG)],
    },
    UnitDefinition {
        name: "rad/s2",
        base: [0, 0, -2, 0, 0, 0, 0, 1],
        display: &[],
    },
    UnitDefinition {
        name: "N.m",
        base: [1, 2, -2, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "V",
        base: [1, 2, -3, -1, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "A",
        base: [0, 0, 0, 1, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "kg",
        base: [1, 0, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "m",
        base: [0, 1, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "kg.m2",
        base: [1, 2, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "m/s2",
        base: [0, 1, -2, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "s",
        base: [0, 0, 1, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "1/s",
        base: [0, 0, -1, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "1/s2",
        base: [0, 0, -2, 0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "Ohm",
        base: [1, 2, -3, -2, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "N.m/A",
        base: [1, 2, -2, -1, 0, 0, 0, 0],
        display: &[],
    },
    UnitDefinition {
        name: "V.s/rad",
        base: [1, 2, -2, -1, 0, 0, 0, -1],
        display: &[],
    },
    UnitDefinition {
        name: "N.m.s/rad",
        base: [1, 2, -1, 0, 0, 0, 0, -1],
        display: &[],
    },
    UnitDefinition {
        name: "V.s2/rad",
        base: [1, 2, -1, -1, 0, 0, 0, -1],
        display: &[],
    },
];

/// The definition of unit `name`, if the project knows it.
pub fn unit_definition(name: &str) -> Option<&'static UnitDefinition> {
    UNITS.iter().find(|u| u.name == name)
}

pub(crate) fn is_display_unit(name: &str) -> bool {
    UNITS
        .iter()
        .any(|u| u.display.iter().any(|(d, _)| *d == name))
}
