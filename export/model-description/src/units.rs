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

/// A unit without display units.
const fn si(name: &'static str, base: [i8; 8]) -> UnitDefinition {
    UnitDefinition {
        name,
        base,
        display: &[],
    }
}

#[rustfmt::skip]
const UNITS: &[UnitDefinition] = &[
    // Dimensionless numbers: ratios, tolerances, gains of the adaptive law.
    si("1", [0, 0, 0, 0, 0, 0, 0, 0]),
    UnitDefinition { name: "rad", base: [0, 0, 0, 0, 0, 0, 0, 1], display: &[("deg", DEG)] },
    UnitDefinition { name: "rad/s", base: [0, 0, -1, 0, 0, 0, 0, 1], display: &[("deg/s", DEG)] },
    si("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1]),
    si("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
    si("V", [1, 2, -3, -1, 0, 0, 0, 0]),
    si("V/s", [1, 2, -4, -1, 0, 0, 0, 0]),
    si("A", [0, 0, 0, 1, 0, 0, 0, 0]),
    si("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
    si("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    si("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
    si("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    si("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    si("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
    si("1/s2", [0, 0, -2, 0, 0, 0, 0, 0]),
    si("Ohm", [1, 2, -3, -2, 0, 0, 0, 0]),
    si("N.m/A", [1, 2, -2, -1, 0, 0, 0, 0]),
    si("V.s/rad", [1, 2, -2, -1, 0, 0, 0, -1]),
    si("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1]),
    si("V.s2/rad", [1, 2, -1, -1, 0, 0, 0, -1]),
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
