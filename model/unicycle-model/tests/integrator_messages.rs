//! The integrator's errors write times and step sizes shortest round-trip with an exponent for
//! the extremes: `{}` of an f64 would spell h = 1e-300 with three hundred zeros.

use unicycle_model::integrator::IntegratorError;

#[test]
fn integrator_errors_write_tiny_and_huge_numbers_short() {
    type E = IntegratorError<String>;
    let cases = [
        (
            E::StepSizeUnderflow { t: 0.5, h: 1e-300 },
            "step size underflow at t = 0.5 (h = 1e-300)",
        ),
        (
            E::TooManySteps {
                t: 4.94e-319,
                steps: 100_000,
            },
            "more than 100000 steps, stopped at t = 4.94e-319",
        ),
        (
            E::NonFiniteErrorEstimate {
                t: 1e300,
                h: 5e-324,
            },
            "non-finite error estimate at t = 1e300 (h = 5e-324)",
        ),
        (
            E::Rhs {
                t: 2.5e-7,
                error: "singular".into(),
            },
            "right-hand side failed at t = 2.5e-7: singular",
        ),
        (
            E::InvalidInterval {
                t0: 0.25,
                t1: -1e-310,
            },
            "invalid interval [0.25, -1e-310]",
        ),
    ];
    for (error, text) in cases {
        assert_eq!(error.to_string(), text);
    }
}
