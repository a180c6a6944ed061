//! The equations' cache (`robot::EquationsCache`, used by the plant and the feedback-linearization
//! controller across steps): keyed by the variant and every parameter bit for bit, so that any
//! change is a miss that rebuilds the equations, and an equal robot a hit.
//!
//! The parameters are enumerated through serde (by name, as an FMU state stores them), not
//! through `RobotParams::to_array`, the key itself: a field the key left out would show here.
#![allow(non_snake_case)] // the paper's symbols (M, m_s, I_Bz, ...)

use serde_json::Value;
use unicycle_model::params::RobotParams;
use unicycle_model::robot::{EquationsCache, Robot, Variant};

const VARIANTS: [Variant; 2] = [Variant::Printed, Variant::Consistent];

/// Every parameter by name.
fn fields(p: &RobotParams) -> Vec<(String, f64)> {
    match serde_json::to_value(p).unwrap() {
        Value::Object(map) => map
            .into_iter()
            .map(|(k, v)| (k, v.as_f64().expect("a number")))
            .collect(),
        v => panic!("not an object: {v}"),
    }
}

/// `p` with the parameter `name` set to `value`.
fn with_field(p: &RobotParams, name: &str, value: f64) -> RobotParams {
    let mut v = serde_json::to_value(p).unwrap();
    v[name] = Value::from(value);
    let q: RobotParams = serde_json::from_value(v).unwrap();
    assert_eq!(fields(&q).iter().find(|f| f.0 == name).unwrap().1, value);
    q
}

fn refreshed(robot: &Robot) -> EquationsCache {
    let mut c = EquationsCache::default();
    c.refresh(robot);
    c
}

#[test]
fn a_change_of_any_parameter_misses_the_cache() {
    let base = RobotParams::default();
    let names = fields(&base);
    assert_eq!(names.len(), base.to_array().len(), "{names:?}");
    for variant in VARIANTS {
        let robot = Robot::new(variant, base);
        let cache = refreshed(&robot);
        let mut slots = vec![];
        for (name, value) in &names {
            let changed = Robot::new(variant, with_field(&base, name, value * 1.5 + 0.25));
            // The key sees exactly this parameter change, in a slot of its own.
            let (a, b) = (base.to_array(), changed.params.to_array());
            let moved: Vec<usize> = (0..a.len()).filter(|&i| a[i] != b[i]).collect();
            assert_eq!(moved.len(), 1, "{name}: slots {moved:?} of the key");
            slots.push(moved[0]);

            let mut c = cache;
            assert!(
                c.refresh(&changed),
                "{variant:?}: {name} changed, the cache hit"
            );
            assert_eq!(*c.current(), changed.equations(), "{variant:?}: {name}");
            assert_ne!(*c.current(), robot.equations(), "{variant:?}: {name}");
            assert_ne!(c, cache, "{variant:?}: {name}");
            assert!(!c.refresh(&changed), "{variant:?}: {name}, again");
            assert!(c.refresh(&robot), "{variant:?}: {name} changed back");
            assert_eq!(c, cache);
            assert_eq!(*c.current(), *cache.current());
        }
        slots.sort();
        assert_eq!(slots, (0..names.len()).collect::<Vec<_>>());
    }
}

#[test]
fn a_change_of_variant_misses_the_cache() {
    let printed = Robot::new(Variant::Printed, RobotParams::default());
    let consistent = Robot::new(Variant::Consistent, RobotParams::default());
    let mut c = refreshed(&printed);
    assert!(c.refresh(&consistent));
    assert_eq!(*c.current(), consistent.equations());
    assert_ne!(c, refreshed(&printed));
}

#[test]
fn equal_parameters_hit_the_cache() {
    for variant in VARIANTS {
        let robot = Robot::new(variant, with_field(&RobotParams::default(), "L", 0.3));
        let mut c = refreshed(&robot);
        let before = *c.current();
        // Built apart from the first (through serde, as a restored FMU state is).
        let text = serde_json::to_string(&robot).unwrap();
        let same: Robot = serde_json::from_str(&text).unwrap();
        assert!(!c.refresh(&same), "{variant:?}: {text}");
        assert!(!c.refresh(&robot));
        assert_eq!(*c.current(), before);
        assert_eq!(c, refreshed(&same));
    }
    // The default cache holds the default robot's equations.
    let mut c = EquationsCache::default();
    assert!(!c.refresh(&Robot::default()));
    assert_eq!(*c.current(), Robot::default().equations());
}

/// Bit for bit: −0.0 and 0.0 compare equal but are different keys; the same NaN is the same key
/// (where `f64` equality would call every NaN set a miss and rebuild at every step).
#[test]
fn the_key_is_the_bits_of_the_parameters() {
    let zero = RobotParams {
        R: 0.0,
        ..RobotParams::default()
    };
    let mut minus = zero;
    minus.R = -0.0;
    assert_eq!(zero, minus);
    let mut c = refreshed(&Robot::new(Variant::Printed, zero));
    assert!(c.refresh(&Robot::new(Variant::Printed, minus)));
    for k in 0..13 {
        let mut v = RobotParams::default().to_array();
        v[k] = f64::NAN;
        let robot = Robot::new(Variant::Printed, params_from(v));
        assert!(c.refresh(&robot), "NaN at {k}");
        assert!(!c.refresh(&robot), "the same NaN at {k} is the same key");
        assert_eq!(c, refreshed(&robot));
    }
}

/// The parameters from values in declaration order, the order of `to_array`.
fn params_from(v: [f64; 13]) -> RobotParams {
    let p = RobotParams::from_array(v);
    assert_eq!(p.to_array().map(f64::to_bits), v.map(f64::to_bits));
    p
}

/// Two caches compare equal exactly when they hold the equations of the same robot (before, any
/// two caches compared equal).
#[test]
fn caches_are_equal_only_for_the_same_robot() {
    let base = RobotParams::default();
    let default = EquationsCache::default();
    assert_eq!(default, refreshed(&Robot::default()));
    for (name, value) in fields(&base) {
        let other = Robot::new(Variant::Printed, with_field(&base, &name, value * 2.0));
        assert_ne!(refreshed(&other), default, "{name}");
        assert_eq!(refreshed(&other), refreshed(&other), "{name}");
    }
    assert_ne!(refreshed(&Robot::new(Variant::Consistent, base)), default);
}
