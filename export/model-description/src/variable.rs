//! The declaration of one FMU variable.

use crate::structure::Known;
use crate::{Access, Causality, Check, Initial, Value, ValueType, Variability};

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
    /// For a derivative: the name of its continuous state (FMI `derivative=`).
    pub derivative_of: Option<&'static str>,
    /// What the value depends on while the model runs (states and inputs); `None` = everything.
    pub depends: Option<Vec<Known>>,
    /// The parameters its initial value depends on besides those of its run-time dependencies
    /// (for a state: what sets its initial value).
    pub initial_depends: Option<Vec<Known>>,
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
        let check = Check::default_for(value_type(&access));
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
            check,
            access,
            derivative_of: None,
            depends: None,
            initial_depends: None,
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

    /// A continuous state that is not an output: a local whose initial value the model computes
    /// (FMI initial="calculated"); a [`Var::derivative`] names it.
    pub fn state(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        access: Access<S>,
    ) -> Self {
        let mut v = Self::new(name, unit, description, access);
        v.initial = Some(Initial::Calculated);
        v
    }

    /// The derivative of the continuous state `state` (a local computed from the state and the
    /// inputs; FMI initial="calculated").
    pub fn derivative(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        access: Access<S>,
        state: &'static str,
    ) -> Self {
        let mut v = Self::new(name, unit, description, access);
        v.initial = Some(Initial::Calculated);
        v.derivative_of = Some(state);
        v
    }

    /// What the value depends on while the model runs: states and inputs (the ModelStructure's
    /// `dependencies`); `&[]` for none.
    pub fn depends_on(mut self, knowns: &[Known]) -> Self {
        self.depends = Some(knowns.to_vec());
        self
    }

    /// The parameters its initial value depends on besides its run-time dependencies' (the
    /// InitialUnknowns' `dependencies`).
    pub fn initially_depends_on(mut self, knowns: &[Known]) -> Self {
        self.initial_depends = Some(knowns.to_vec());
        self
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
        value_type(&self.access)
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

    /// Whether `value` is admissible for this variable, with the reason if not (its rule's
    /// [`Check::validate`]).
    pub fn validate(&self, value: Value) -> Result<(), String> {
        self.check.validate(self.name, value)
    }

    /// [`Var::validate`]'s verdict without its message.
    pub fn admits(&self, value: Value) -> bool {
        self.check.admits(value)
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
        if self.check.value_type() != self.value_type() {
            return Err(format!(
                "variable {} is {:?} but its rule ({:?}) is for {:?} values",
                self.name,
                self.value_type(),
                self.check,
                self.check.value_type()
            ));
        }
        if let Some(problem) = self.check.problem() {
            return Err(format!(
                "variable {}: {problem} ({:?}: {})",
                self.name,
                self.check,
                self.check.requirement()
            ));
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

fn value_type<S>(access: &Access<S>) -> ValueType {
    match access {
        Access::Real { .. } => ValueType::Real,
        Access::Integer { .. } => ValueType::Integer,
        Access::Boolean { .. } => ValueType::Boolean,
    }
}
