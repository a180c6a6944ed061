//! How the runtime reads and writes a variable in the model's state: a pair of plain function
//! pointers, one variant per FMI type.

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

/// A Rust type that is one of the FMI scalar types.
pub trait Scalar: Copy {
    fn access<S>(get: fn(&S) -> Self, set: fn(&mut S, Self)) -> Access<S>;
}

impl Scalar for f64 {
    fn access<S>(get: fn(&S) -> f64, set: fn(&mut S, f64)) -> Access<S> {
        Access::Real { get, set }
    }
}

impl Scalar for i32 {
    fn access<S>(get: fn(&S) -> i32, set: fn(&mut S, i32)) -> Access<S> {
        Access::Integer { get, set }
    }
}

impl Scalar for bool {
    fn access<S>(get: fn(&S) -> bool, set: fn(&mut S, bool)) -> Access<S> {
        Access::Boolean { get, set }
    }
}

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
