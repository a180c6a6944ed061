//! The declaration of one FMU variable.

use crate::number::Num;
use crate::{Access, Causality, Initial, Value, ValueType, Variability};

/// Which values a master may set.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Check {
    /// Any finite number.
    Finite,
    /// Finite and > 0 (masses, lengths, resistances).
    Positive,
    /// Finite and >= 0.
    NonNegative,
    /// Finite and within [min, max].
    Range(f64, f64),
    /// An Integer within [min, max].
    IntRange(i32, i32),
    /// Any value of the type (Booleans).
    Any,
}

pub struct Var<S> {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub check: Check,
    pub access: Access<S>,
}

/// `pub fn $name(name, unit, description, access) -> Var` with the given causality, initial and
/// (when not the type's default) variability.
macro_rules! constructor {
    ($(#[$doc:meta])* $name:ident, $causality:expr, $initial:expr, $variability:expr) => {
        $(#[$doc])*
        pub fn $name(
            name: &'static str,
            unit: &'static str,
            description: &'static str,
            access: Access<S>,
        ) -> Self {
            let mut v = Self::new(name, unit, description, access);
            v.causality = $causality;
            v.initial = $initial;
            if let Some(variability) = $variability {
                v.variability = variability;
            }
            v
        }
    };
}

impl<S> Var<S> {
    fn new(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        access: Access<S>,
    ) -> Self {
        let discrete = !matches!(access, Access::Real { .. });
        Self {
            name,
            description,
            causality: Causality::Local,
            variability: if discrete {
                Variability::Discrete
            } else {
                Variability::Continuous
            },
            initial: None,
            unit: (!unit.is_empty() && !discrete).then_some(unit),
            display_unit: None,
            check: if discrete { Check::Any } else { Check::Finite },
            access,
        }
    }

    constructor! {
        /// A fixed parameter (set before initialization ends).
        parameter, Causality::Parameter, Some(Initial::Exact), Some(Variability::Fixed)
    }
    constructor! {
        /// An input, held constant over each communication step.
        input, Causality::Input, None, None
    }
    constructor! {
        /// An output with a start value a master may set before initialization, which the model
        /// replaces by the value it computes in initialization (FMI initial="approx").
        approx_output, Causality::Output, Some(Initial::Approx), None
    }
    constructor! {
        /// An output computed by the model.
        output, Causality::Output, Some(Initial::Calculated), None
    }

    pub fn check(mut self, check: Check) -> Self {
        self.check = check;
        self
    }

    pub fn display_unit(mut self, unit: &'static str) -> Self {
        self.display_unit = Some(unit);
        self
    }

    pub fn value_type(&self) -> ValueType {
        match self.access {
            Access::Real { .. } => ValueType::Real,
            Access::Integer { .. } => ValueType::Integer,
            Access::Boolean { .. } => ValueType::Boolean,
        }
    }

    pub fn get(&self, state: &S) -> Value {
        match self.access {
            Access::Real { get, .. } => Value::Real(get(state)),
            Access::Integer { get, .. } => Value::Integer(get(state)),
            Access::Boolean { get, .. } => Value::Boolean(get(state)),
        }
    }

    /// Writes `value` after checking its type and range; the state is untouched on error.
    pub fn set(&self, state: &mut S, value: Value) -> Result<(), String> {
        self.validate(value)?;
        self.write_validated(state, value);
        Ok(())
    }

    /// Writes a value [`Var::validate`] accepted (for callers that validate a whole batch first,
    /// so that each value is checked once). A value of the wrong type is ignored.
    pub fn write_validated(&self, state: &mut S, value: Value) {
        match (&self.access, value) {
            (Access::Real { set, .. }, Value::Real(x)) => set(state, x),
            (Access::Integer { set, .. }, Value::Integer(x)) => set(state, x),
            (Access::Boolean { set, .. }, Value::Boolean(x)) => set(state, x),
            _ => debug_assert!(
                false,
                "write_validated: {} got a value of another type",
                self.name
            ),
        }
    }

    /// Whether `value` is admissible for this variable, with the reason if not.
    pub fn validate(&self, value: Value) -> Result<(), String> {
        if self.admits(value) {
            Ok(())
        } else {
            self.refusal(value)
        }
    }

    /// [`Var::validate`]'s verdict without its message, for the path every fmi2Set call takes.
    #[inline]
    pub fn admits(&self, value: Value) -> bool {
        match (self.value_type(), value) {
            (ValueType::Real, Value::Real(x)) => {
                x.is_finite()
                    && match self.check {
                        Check::Positive => x > 0.0,
                        Check::NonNegative => x >= 0.0,
                        Check::Range(lo, hi) => (lo..=hi).contains(&x),
                        _ => true,
                    }
            }
            (ValueType::Integer, Value::Integer(n)) => match self.check {
                Check::IntRange(lo, hi) => (lo..=hi).contains(&n),
                _ => true,
            },
            (ValueType::Boolean, Value::Boolean(_)) => true,
            _ => false,
        }
    }

    /// For a Real: the closed interval of the values [`Var::admits`] (finite ones only, so NaN
    /// and the infinities fall outside). None for the other types.
    pub fn real_interval(&self) -> Option<(f64, f64)> {
        let finite = (-f64::MAX, f64::MAX);
        matches!(self.access, Access::Real { .. }).then_some(match self.check {
            // The smallest positive double: x > 0 is x >= 5e-324.
            Check::Positive => (f64::from_bits(1), f64::MAX),
            Check::NonNegative => (0.0, f64::MAX),
            Check::Range(lo, hi) => (lo.max(finite.0), hi.min(finite.1)),
            Check::Finite | Check::Any | Check::IntRange(..) => finite,
        })
    }

    /// Why `value` is refused (`Ok` where [`Var::admits`] would accept it).
    #[cold]
    fn refusal(&self, value: Value) -> Result<(), String> {
        validate(self.name, self.value_type(), self.check, value)
    }

    /// Minimum and maximum for the XML, as far as an inclusive bound can say it.
    pub fn bounds(&self) -> (Option<f64>, Option<f64>) {
        match self.check {
            Check::Positive | Check::NonNegative => (Some(0.0), None),
            Check::Range(lo, hi) => (Some(lo), Some(hi)),
            Check::IntRange(lo, hi) => (Some(f64::from(lo)), Some(f64::from(hi))),
            Check::Finite | Check::Any => (None, None),
        }
    }

    /// Whether the XML carries a start value (FMI 2.0: not for initial = calculated).
    pub fn has_start(&self) -> bool {
        self.initial != Some(Initial::Calculated)
    }

    /// The FMI 2.0 rules on causality, variability and initial (spec table, also applied by
    /// fmpy's validation and FMIL).
    pub(crate) fn check_declaration(&self) -> Result<(), String> {
        use Causality as C;
        use Variability as V;
        let ok = match self.causality {
            C::Parameter => {
                matches!(self.variability, V::Fixed | V::Tunable)
                    && self.initial == Some(Initial::Exact)
            }
            C::CalculatedParameter => {
                matches!(self.variability, V::Fixed | V::Tunable)
                    && matches!(self.initial, Some(Initial::Calculated | Initial::Approx))
            }
            C::Input => {
                matches!(self.variability, V::Discrete | V::Continuous) && self.initial.is_none()
            }
            C::Output => {
                matches!(self.variability, V::Discrete | V::Continuous) && self.initial.is_some()
            }
            C::Local => self.variability != V::Constant,
        };
        let real = self.value_type() == ValueType::Real;
        if !ok || (!real && self.variability == V::Continuous) {
            return Err(format!(
                "variable {}: illegal causality/variability/initial combination",
                self.name
            ));
        }
        if self.description.is_empty() {
            return Err(format!("variable {} has no description", self.name));
        }
        Ok(())
    }

    /// Whether a master may set this variable in a given phase (FMI 2.0.4 CS state table).
    pub fn settable_before_initialization(&self) -> bool {
        self.variability != Variability::Constant
            && (matches!(self.initial, Some(Initial::Exact | Initial::Approx))
                || self.causality == Causality::Input)
    }

    pub fn settable_in_initialization(&self) -> bool {
        self.variability != Variability::Constant
            && (self.initial == Some(Initial::Exact) || self.causality == Causality::Input)
    }

    pub fn settable_while_stepping(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

fn show(v: Value) -> String {
    match v {
        Value::Real(x) => Num(x).to_string(),
        Value::Integer(x) => format!("{x}"),
        Value::Boolean(x) => format!("{x}"),
    }
}

/// Whether `value` is admissible for variable `name` of type `value_type` under rule `check`,
/// with the reason if not (the rule fmi2Set* applies, and system files' parameter sets too).
pub fn validate(
    name: &str,
    value_type: ValueType,
    check: Check,
    value: Value,
) -> Result<(), String> {
    let refuse = |why: &str| Err(format!("{name} = {} refused: {why}", show(value)));
    match (value_type, value) {
        (ValueType::Real, Value::Real(_))
        | (ValueType::Integer, Value::Integer(_))
        | (ValueType::Boolean, Value::Boolean(_)) => {}
        (t, _) => return Err(format!("{name} is a {t:?} variable")),
    }
    if let Value::Real(x) = value {
        if !x.is_finite() {
            return refuse("not a finite number");
        }
    }
    match (check, value) {
        (Check::Positive, Value::Real(x)) if x <= 0.0 => refuse("must be > 0"),
        (Check::NonNegative, Value::Real(x)) if x < 0.0 => refuse("must be >= 0"),
        (Check::Range(lo, hi), Value::Real(x)) if !(lo..=hi).contains(&x) => {
            refuse(&format!("must lie in [{}, {}]", Num(lo), Num(hi)))
        }
        (Check::IntRange(lo, hi), Value::Integer(x)) if !(lo..=hi).contains(&x) => {
            refuse(&format!("must lie in [{lo}, {hi}]"))
        }
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field;

    #[derive(Default)]
    struct S {
        x: f64,
        n: i32,
        b: bool,
    }

    #[test]
    fn the_fast_admission_test_and_the_refusal_messages_agree() {
        let reals = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            2.0,
            1e308,
            -1e308,
            5e-324,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let real_checks = [
            Check::Finite,
            Check::Positive,
            Check::NonNegative,
            Check::Range(0.5, 2.0),
            Check::Any,
        ];
        let values = reals
            .iter()
            .map(|&x| Value::Real(x))
            .chain([-3, 0, 1, 2, 3, i32::MIN, i32::MAX].map(Value::Integer))
            .chain([true, false].map(Value::Boolean));
        let vars: Vec<Var<S>> = real_checks
            .iter()
            .map(|&c| Var::input("x", "m", "a Real", field!(S: x)).check(c))
            .chain(
                [Check::IntRange(0, 2), Check::Any]
                    .map(|c| Var::parameter("n", "", "an Integer", field!(S: n)).check(c)),
            )
            .chain([Var::parameter("b", "", "a Boolean", field!(S: b))])
            .collect();
        let mut refused = 0;
        for var in &vars {
            for v in values.clone() {
                let (fast, full) = (var.admits(v), var.refusal(v));
                assert_eq!(
                    fast,
                    full.is_ok(),
                    "{} {:?} {v:?}: {full:?}",
                    var.name,
                    var.check
                );
                if let (Some((lo, hi)), Value::Real(x)) = (var.real_interval(), v) {
                    assert_eq!(fast, lo <= x && x <= hi, "{:?} {x:e}", var.check);
                }
                refused += usize::from(!fast);
            }
        }
        // Every variable refuses the two other types, and the rules refuse some of their own.
        assert!(refused > 2 * 7 + 2 * 12 + 12 + 2 * 7, "{refused}");
        let positive = &vars[1];
        assert_eq!(
            positive.validate(Value::Real(0.0)).unwrap_err(),
            "x = 0 refused: must be > 0"
        );
        assert_eq!(
            vars[3].validate(Value::Real(f64::NAN)).unwrap_err(),
            "x = NaN refused: not a finite number"
        );
    }
}
