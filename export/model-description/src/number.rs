//! How every message of the project writes a real number: the shortest text that reads back as
//! the same f64, with an exponent when plain digits would be long (1e308, 1e-300, 5e-324, never
//! hundreds of digits).

use std::fmt;

/// `format!("{}", Num(x))`: `x` as the shortest round-trip decimal, in exponent form outside
/// 1e-4 <= |x| < 1e15.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&a) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Num;

    #[test]
    fn shortest_round_trip_with_an_exponent_for_extremes() {
        let cases = [
            (1e308, "1e308"),
            (1e-300, "1e-300"),
            (5e-324, "5e-324"),
            (-1.7e9, "-1700000000"),
            (3.15e7, "31500000"),
            (0.1, "0.1"),
            (1.0 / 3.0, "0.3333333333333333"),
            (2.5e-5, "2.5e-5"),
            (0.0, "0"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for (x, text) in cases {
            assert_eq!(Num(x).to_string(), text);
            if x.is_finite() {
                assert_eq!(Num(x).to_string().parse::<f64>().unwrap(), x);
            }
        }
    }
}
