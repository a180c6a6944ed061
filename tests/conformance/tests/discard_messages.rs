//! When the plant's integrator cannot get through a communication step because `h_max` is too
//! small (the step limit is hit, or a step of h_max does not advance t), fmi2DoStep answers
//! fmi2Discard with a message that names h_max, its value and the least value that can get
//! past, and writes every number shortest round-trip (no 300-digit expansion of a tiny time).
#![forbid(unsafe_code)]

use conformance::*;

/// The plant with `use_h_max` and `h_max`, set up at `start` and initialized, after one fmi2DoStep(start, h):
/// its status and the messages logged by the step.
fn step_with(h_max: f64, start: f64, h: f64) -> (Status, Vec<LogRecord>) {
    let (api, vars) = api_and_vars("UnicyclePlant");
    let inst = instantiate(&api, "h_max");
    let s = inst.set_boolean(&[vars.vr("use_h_max")], &[true]);
    expect(&inst, s, Status::Ok, "use_h_max");
    let s = inst.set_real(&[vars.vr("h_max"), vars.vr("beta")], &[h_max, 0.05]);
    expect(&inst, s, Status::Ok, "h_max, beta");
    initialize_over(&inst, start, None);
    inst.log().unwrap().clear();
    let s = inst.do_step(start, h, false);
    (s, inst.log().unwrap().take())
}

/// The longest run of characters that make up a number in `message`.
fn longest_number(message: &str) -> usize {
    let number = |c: char| c.is_ascii_digit() || c == '.';
    message
        .split(|c| !number(c))
        .map(str::len)
        .max()
        .unwrap_or(0)
}

/// The value after "h_max must be at least " in `message`.
fn suggested(message: &str) -> f64 {
    let tail = message
        .split("h_max must be at least ")
        .nth(1)
        .unwrap_or_else(|| panic!("no suggested h_max in {message:?}"));
    let value = tail.split(" s").next().unwrap();
    value
        .parse()
        .unwrap_or_else(|_| panic!("{value:?} in {message:?}"))
}

#[test]
fn a_too_small_h_max_is_named_with_its_value_and_what_would_work() {
    // (h_max, start time, step, what stops the integrator, its words)
    let cases: &[(f64, f64, f64, &str)] = &[
        (1e-300, 0.0, 1e-3, "integrator steps"),
        (1e-12, 0.0, 1e-3, "integrator steps"),
        (5e-324, 0.0, 1e-3, "integrator steps"),
        (1e-300, 1.0, 1e-3, "below the resolution of t"),
        (1e-20, 3.15e7, 1e-3, "below the resolution of t"),
    ];
    for &(h_max, start, h, words) in cases {
        let (s, log) = step_with(h_max, start, h);
        let what = format!("h_max = {h_max:e}, t = {start}, h = {h}");
        assert_eq!(s, Status::Discard, "{what}: {log:?}");
        let message = log
            .iter()
            .find(|r| r.category == "logStatusDiscard")
            .map(|r| r.message.clone())
            .unwrap_or_else(|| panic!("{what}: no discard message: {log:?}"));
        println!("{what}: {message}");
        for want in [
            format!("h_max = {h_max:e} s"),
            words.to_string(),
            "or use_h_max = false for no limit".to_string(),
        ] {
            assert!(
                message.contains(&want),
                "{what}: {want:?} not in {message:?}"
            );
        }
        assert!(
            longest_number(&message) <= 24 && message.len() < 400,
            "{what}: a number of {} characters in a message of {}: {message:?}",
            longest_number(&message),
            message.len()
        );
        // The least h_max that can get past: the step shared out over the step limit, or the
        // resolution of t. Twice it completes the step.
        let least = suggested(&message);
        let expected = (h / 100_000.0).max(1e-14 * (start + h));
        assert!(
            (least - expected).abs() <= 1e-12 * expected,
            "{what}: suggests {least:e}, expected {expected:e}"
        );
        let (s, log) = step_with(2.0 * least, start, h);
        assert_eq!(
            s,
            Status::Ok,
            "{what}: h_max = 2 * {least:e} does not complete: {log:?}"
        );
    }
}

#[test]
fn an_h_max_large_enough_for_the_step_is_not_blamed() {
    // 1e-5 s: a hundred integrator steps per 1 ms communication step, well within the limit.
    let (s, log) = step_with(1e-5, 0.0, 1e-3);
    assert_eq!(s, Status::Ok, "{log:?}");
}
