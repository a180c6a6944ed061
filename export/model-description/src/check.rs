//! A variable's admission rule: which values fmi2Set* accepts. One [`Check`] per variable, of the
//! variable's own type; everything that says what a variable admits is computed from that value
//! alone, each by an exhaustive match: the verdict ([`Check::judge`], [`Check::admits`]), the
//! refusal message ([`Check::validate`]), the closed intervals the runtime's setter tables compare
//! against ([`Check::real_interval`], [`Check::integer_interval`], [`Check::boolean_interval`]),
//! the XML's min and max ([`Check::bounds`]) and the rule an SSP parameter set is checked by (the
//! interface JSON carries the `Check` itself).

use serde::{Deserialize, Serialize};

use crate::number::Num;
use crate::{Value, ValueType};

/// The lower end of a Real rule.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Min {
    /// x >= the bound.
    Closed(f64),
    /// x > the bound.
    Open(f64),
}

impl Min {
    pub fn bound(self) -> f64 {
        match self {
            Min::Closed(a) | Min::Open(a) => a,
        }
    }
}

/// Which values a master may set.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Check {
    /// A finite Real, above `min` and at most `max` where they are given.
    Real { min: Option<Min>, max: Option<f64> },
    /// An Integer within `min ..= max` where they are given.
    Integer { min: Option<i32>, max: Option<i32> },
    /// Either Boolean.
    Boolean,
}

/// Why a rule refuses a value: the verdict without its text, so that judging costs no
/// allocation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Why {
    /// The value is not of the rule's type.
    OtherType,
    /// A Real that is NaN or infinite.
    NotFinite,
    /// A value of the right type outside the rule's interval.
    Outside,
}

/// The closed interval of finite doubles a Real rule admits (empty when lo > hi).
fn real_closed(min: Option<Min>, max: Option<f64>) -> (f64, f64) {
    let lo = match min {
        None => -f64::MAX,
        Some(Min::Closed(a)) => a.max(-f64::MAX),
        // The next double up: x > 0 is x >= 5e-324.
        Some(Min::Open(a)) => a.next_up().max(-f64::MAX),
    };
    (lo, max.map_or(f64::MAX, |b| b.min(f64::MAX)))
}

fn integer_closed(min: Option<i32>, max: Option<i32>) -> (i32, i32) {
    (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX))
}

/// A value as the messages write it.
pub(crate) fn show(v: Value) -> String {
    match v {
        Value::Real(x) => Num(x).to_string(),
        Value::Integer(x) => format!("{x}"),
        Value::Boolean(x) => format!("{x}"),
    }
}

impl Check {
    /// Any finite Real (a Real's default).
    pub const FINITE: Check = Check::Real {
        min: None,
        max: None,
    };
    /// Finite and > 0 (masses, lengths, resistances).
    pub const POSITIVE: Check = Check::Real {
        min: Some(Min::Open(0.0)),
        max: None,
    };
    /// Finite and >= 0.
    pub const NON_NEGATIVE: Check = Check::Real {
        min: Some(Min::Closed(0.0)),
        max: None,
    };
    /// Any Integer (an Integer's default).
    pub const ANY_INTEGER: Check = Check::Integer {
        min: None,
        max: None,
    };

    /// Finite and within [lo, hi].
    pub const fn range(lo: f64, hi: f64) -> Check {
        Check::Real {
            min: Some(Min::Closed(lo)),
            max: Some(hi),
        }
    }

    /// An Integer within [lo, hi].
    pub const fn int_range(lo: i32, hi: i32) -> Check {
        Check::Integer {
            min: Some(lo),
            max: Some(hi),
        }
    }

    /// The rule a variable of type `t` has unless it declares another.
    pub fn default_for(t: ValueType) -> Check {
        match t {
            ValueType::Real => Check::FINITE,
            ValueType::Integer => Check::ANY_INTEGER,
            ValueType::Boolean => Check::Boolean,
        }
    }

    /// The type of the values the rule is about.
    pub fn value_type(&self) -> ValueType {
        match self {
            Check::Real { .. } => ValueType::Real,
            Check::Integer { .. } => ValueType::Integer,
            Check::Boolean => ValueType::Boolean,
        }
    }

    /// For a Real rule: the closed interval of the values it admits (finite ones only, so NaN
    /// and the infinities fall outside). [`Check::judge`] compares against this very interval.
    pub fn real_interval(&self) -> Option<(f64, f64)> {
        match *self {
            Check::Real { min, max } => Some(real_closed(min, max)),
            Check::Integer { .. } | Check::Boolean => None,
        }
    }

    /// For an Integer rule: the closed interval of the values it admits.
    pub fn integer_interval(&self) -> Option<(i32, i32)> {
        match *self {
            Check::Integer { min, max } => Some(integer_closed(min, max)),
            Check::Real { .. } | Check::Boolean => None,
        }
    }

    /// For the Boolean rule: both values (false < true), so that a setter table treats every
    /// type alike.
    pub fn boolean_interval(&self) -> Option<(bool, bool)> {
        match self {
            Check::Boolean => Some((false, true)),
            Check::Real { .. } | Check::Integer { .. } => None,
        }
    }

    /// The verdict on `value`, with the reason of a refusal.
    #[inline]
    pub fn judge(&self, value: Value) -> Result<(), Why> {
        match (*self, value) {
            (Check::Real { min, max }, Value::Real(x)) => {
                let (lo, hi) = real_closed(min, max);
                if lo <= x && x <= hi {
                    Ok(())
                } else if x.is_finite() {
                    Err(Why::Outside)
                } else {
                    Err(Why::NotFinite)
                }
            }
            (Check::Integer { min, max }, Value::Integer(n)) => {
                let (lo, hi) = integer_closed(min, max);
                if lo <= n && n <= hi {
                    Ok(())
                } else {
                    Err(Why::Outside)
                }
            }
            (Check::Boolean, Value::Boolean(_)) => Ok(()),
            (Check::Real { .. }, Value::Integer(_) | Value::Boolean(_))
            | (Check::Integer { .. }, Value::Real(_) | Value::Boolean(_))
            | (Check::Boolean, Value::Real(_) | Value::Integer(_)) => Err(Why::OtherType),
        }
    }

    pub fn admits(&self, value: Value) -> bool {
        self.judge(value).is_ok()
    }

    /// The verdict on `value` for variable `name`, with the message of a refusal.
    pub fn validate(&self, name: &str, value: Value) -> Result<(), String> {
        self.judge(value)
            .map_err(|why| self.refusal(name, value, why))
    }

    /// The message for a value [`Check::judge`] refused for `why`.
    #[cold]
    pub fn refusal(&self, name: &str, value: Value, why: Why) -> String {
        match why {
            Why::OtherType => format!("{name} is a {:?} variable", self.value_type()),
            Why::NotFinite => format!("{name} = {} refused: not a finite number", show(value)),
            Why::Outside => format!("{name} = {} refused: {}", show(value), self.requirement()),
        }
    }

    /// What a value of the rule's type must satisfy, as the refusal says it.
    pub fn requirement(&self) -> String {
        match *self {
            Check::Real {
                min: None,
                max: None,
            } => "must be a finite number".into(),
            Check::Real {
                min: Some(Min::Open(a)),
                max: None,
            } => format!("must be > {}", Num(a)),
            Check::Real {
                min: Some(Min::Closed(a)),
                max: None,
            } => format!("must be >= {}", Num(a)),
            Check::Real {
                min: None,
                max: Some(b),
            } => format!("must be <= {}", Num(b)),
            Check::Real {
                min: Some(Min::Closed(a)),
                max: Some(b),
            } => format!("must lie in [{}, {}]", Num(a), Num(b)),
            Check::Real {
                min: Some(Min::Open(a)),
                max: Some(b),
            } => format!("must lie in ({}, {}]", Num(a), Num(b)),
            Check::Integer {
                min: None,
                max: None,
            } => "must be an Integer".into(),
            Check::Integer {
                min: Some(a),
                max: None,
            } => format!("must be >= {a}"),
            Check::Integer {
                min: None,
                max: Some(b),
            } => format!("must be <= {b}"),
            Check::Integer {
                min: Some(a),
                max: Some(b),
            } => format!("must lie in [{a}, {b}]"),
            Check::Boolean => "must be a Boolean".into(),
        }
    }

    /// Minimum and maximum for the XML. FMI bounds are inclusive, so an open lower end is
    /// written as its bound (x > 0 as min="0": the nearest an inclusive bound can say it).
    pub fn bounds(&self) -> (Option<Value>, Option<Value>) {
        match *self {
            Check::Real { min, max } => (min.map(|m| Value::Real(m.bound())), max.map(Value::Real)),
            Check::Integer { min, max } => (min.map(Value::Integer), max.map(Value::Integer)),
            Check::Boolean => (None, None),
        }
    }

    /// What makes the rule unusable as a declaration: a bound that is not a finite number, or
    /// no value admitted at all.
    pub(crate) fn problem(&self) -> Option<&'static str> {
        match *self {
            Check::Real { min, max } => {
                if min
                    .map(Min::bound)
                    .into_iter()
                    .chain(max)
                    .any(|b| !b.is_finite())
                {
                    return Some("a bound of its rule is not a finite number");
                }
                let (lo, hi) = real_closed(min, max);
                (lo > hi).then_some("its rule admits no value")
            }
            Check::Integer { min, max } => {
                let (lo, hi) = integer_closed(min, max);
                (lo > hi).then_some("its rule admits no value")
            }
            Check::Boolean => None,
        }
    }
}

#[cfg(test)]
#[path = "check_tests.rs"]
mod tests;
