//! How the runtime reads and writes a variable in the model's state: a pair of plain function
//! pointers, one variant per FMI type.

use crate::{Check, Value, ValueType};

/// Getter and setter of one variable in the model's state `S`.
pub enum Access<S> {
    Real {
        get: fn(&S) -> f64,
        set: fn(&mut S, f64),
    },
    Integer {
        get: fn(&S) -> i32,
        set: fn(&mut S, i32),
    },
    Boolean {
        get: fn(&S) -> bool,
        set: fn(&mut S, bool),
    },
}

/// A getter and a setter of a `T` in the state `S`.
pub type Accessors<S, T> = (fn(&S) -> T, fn(&mut S, T));

/// A Rust type that is one of the FMI scalar types.
pub trait Scalar: Copy + PartialOrd + 'static {
    const TYPE: ValueType;
    fn access<S>(get: fn(&S) -> Self, set: fn(&mut S, Self)) -> Access<S>;
    /// The getter and setter of `access` if it is of this type.
    fn accessors<S>(access: &Access<S>) -> Option<Accessors<S, Self>>;
    /// The closed interval of values `check` admits, if it is a rule of this type.
    fn interval(check: &Check) -> Option<(Self, Self)>;
    fn value(self) -> Value;
}

/// `impl Scalar` for one Rust type: its FMI type, its [`Access`] and [`Value`] variants and the
/// interval method of [`Check`].
macro_rules! scalar {
    ($t:ty, $variant:ident, $interval:ident) => {
        impl Scalar for $t {
            const TYPE: ValueType = ValueType::$variant;
            fn access<S>(get: fn(&S) -> $t, set: fn(&mut S, $t)) -> Access<S> {
                Access::$variant { get, set }
            }
            // Every variant named, so that a new one cannot be missed; the one of this type
            // is listed twice (first with its accessors).
            #[allow(unreachable_patterns)]
            fn accessors<S>(access: &Access<S>) -> Option<Accessors<S, $t>> {
                match *access {
                    Access::$variant { get, set } => Some((get, set)),
                    Access::Real { .. } | Access::Integer { .. } | Access::Boolean { .. } => None,
                }
            }
            fn interval(check: &Check) -> Option<($t, $t)> {
                check.$interval()
            }
            fn value(self) -> Value {
                Value::$variant(self)
            }
        }
    };
}

scalar!(f64, Real, real_interval);
scalar!(i32, Integer, integer_interval);
scalar!(bool, Boolean, boolean_interval);

impl<S> Access<S> {
    /// The access of the variant that matches the field's type.
    pub fn of<T: Scalar>(get: fn(&S) -> T, set: fn(&mut S, T)) -> Self {
        T::access(get, set)
    }
}

/// Accessors of a field of the state type, whatever its FMI type (f64, i32, bool):
/// `field!(MyState: params.mass)`.
#[macro_export]
macro_rules! field {
    ($state:ty : $($field:ident).+) => {
        $crate::Access::of(|s: &$state| s.$($field).+, |s: &mut $state, v| s.$($field).+ = v)
    };
}

/// Variables named after the fields that hold them, all made by one constructor from one part
/// of the state, so a name cannot drift from its field:
/// `named_fields!(Var::output, MyState: out { v1: "V", "Voltage of motor 1"; })` is
/// `[Var::output("v1", "V", "Voltage of motor 1", field!(MyState: out.v1))]`.
#[macro_export]
macro_rules! named_fields {
    ($make:path, $state:ty : $part:ident { $($f:ident : $unit:literal, $desc:literal;)* }) => {
        [$($make(stringify!($f), $unit, $desc, $crate::field!($state: $part . $f))),*]
    };
}
