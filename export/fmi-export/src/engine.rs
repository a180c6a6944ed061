//! One FMU instance: the FMI 2.0 state machine of its interface around a safe [`CoSimulation`]
//! model (the Model Exchange half is in `continuous.rs`). The shims have checked the state against the table in `legal.rs` before any method
//! here runs; every method returns `Err(message)` for a refused argument or value, which the shims
//! log through the importer's callback and answer with fmi2Error.

use std::collections::HashMap;

use crate::logger::Logger;
pub use crate::machine::Phase;
use crate::machine::{Core, Interface, StateBox, Version};
use crate::tables::{Tabled, Tables};
use crate::{CoSimulation, StepOutcome};
use model_description::{Description, Num, Value, ValueType};

use Phase::*;

pub struct Instance<M: CoSimulation> {
    pub(crate) description: &'static Description<M>,
    pub(crate) log: Logger,
    pub(crate) core: Core<M>,
    /// The FMU states this instance handed out, by the address the importer holds: a pointer is
    /// looked up here, never dereferenced, so a freed or foreign one is refused safely. Freed
    /// with the instance (fmi2FreeInstance frees all memory of the instance).
    pub(crate) states: HashMap<usize, Box<StateBox<M>>>,
    pub(crate) tables: Tables<M>,
    /// fmi2Instantiate's fmuType: which state machine this instance follows.
    pub(crate) interface: Interface,
    /// Which version's functions it answers.
    pub(crate) version: Version,
    /// FMI 3.0 co-simulation's earlyReturnAllowed: a fall inside a step returns early (fmi3OK,
    /// earlyReturn) instead of fmi3Discard.
    pub(crate) early_return: bool,
    /// By value reference: what it is to fmi2GetDirectionalDerivative.
    pub(crate) roles: Vec<crate::roles::Role>,
    /// fmi2GetDirectionalDerivative's copy of the model that carries the seed (made at the first
    /// call; not part of the FMU state).
    pub(crate) scratch: Option<Box<M>>,
    /// By value reference: whether the model computes the value from others (an output that is
    /// not a state, a derivative), so that a read of it after a set needs an evaluation first.
    computed: Vec<bool>,
}

pub(crate) type Result<T> = std::result::Result<T, String>;

/// Why [`Instance::get`] refused a call, without text on the usual path.
pub(crate) enum GetRefused {
    /// The vr at this index of the call is unknown or of another type.
    At(usize),
    /// The outputs could not be computed yet in initialization mode: the model's message.
    Said(String),
}

fn type_name(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
    }
}

/// Whether the master may set `var` in state `phase` (FMI 2.0 sections 3.2.3 and 4.2.4, the
/// tables of which variables fmi2Set* may change in which state): in ContinuousTimeMode only
/// continuous inputs.
fn settable<M>(var: &model_description::Var<M>, phase: Phase) -> bool {
    match phase {
        Instantiated => var.settable_before_initialization(),
        InitializationMode => var.settable_in_initialization(),
        ContinuousTimeMode => {
            var.causality == model_description::Causality::Input
                && var.variability == model_description::Variability::Continuous
        }
        _ => var.settable_while_stepping(),
    }
}

/// [`Instance::computed`] of a description.
fn computed_values<M>(description: &Description<M>) -> Vec<bool> {
    let states = &description.structure.states;
    (0..description.variables.len())
        .map(|vr| {
            let v = &description.variables[vr];
            (v.causality == model_description::Causality::Output && !states.contains(&vr))
                || v.derivative_of.is_some()
        })
        .collect()
}

impl<M: CoSimulation> Instance<M> {
    pub(crate) fn new(
        description: &'static Description<M>,
        log: Logger,
        interface: Interface,
        version: Version,
    ) -> Self {
        Self {
            description,
            log,
            core: Core::fresh(&description.defaults),
            states: HashMap::new(),
            tables: Tables::of(description, settable),
            interface,
            version,
            early_return: false,
            roles: crate::roles::roles(description),
            scratch: None,
            computed: computed_values(description),
        }
    }

    /// The name of the function this instance's version calls for `fmi2`, for messages.
    pub(crate) fn fname(&self, fmi2: &'static str) -> &'static str {
        match self.version {
            Version::Fmi2 => fmi2,
            Version::Fmi3 => crate::legal::fmi3_name(fmi2),
        }
    }

    pub(crate) fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        if !start.is_finite() {
            return Err(format!(
                "{}: startTime = {} is not finite",
                self.fname("fmi2SetupExperiment"),
                Num(start)
            ));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(format!(
                    "{}: tolerance = {} must be finite and > 0",
                    self.fname("fmi2SetupExperiment"),
                    Num(tol)
                ));
            }
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!(
                    "{}: stopTime = {} must be finite and >= startTime = {}",
                    self.fname("fmi2SetupExperiment"),
                    Num(stop),
                    Num(start)
                ));
            }
        }
        if let Some(tol) = tolerance {
            self.core.model.set_tolerance(tol);
        }
        self.core.start_time = start;
        self.core.time = start;
        self.core.last_successful_time = start;
        self.core.stop_time = stop;
        Ok(())
    }

    pub(crate) fn enter_initialization_mode(&mut self) {
        self.core.phase = InitializationMode;
        self.core.outputs_current = false;
    }

    /// fmi2ExitInitializationMode: a model that cannot initialize leaves the instance in the
    /// error state (FMI 2.0.4: fmi2Error from this call).
    pub(crate) fn exit_initialization_mode(&mut self) -> Result<()> {
        let start = self.core.start_time;
        if let Err(e) = self.core.model.initialize(start, &self.log) {
            self.core.phase = Error;
            return Err(format!("initialization failed: {e}"));
        }
        self.core.outputs_current = true;
        self.core.phase = match self.interface {
            Interface::CoSimulation => StepComplete,
            Interface::ModelExchange => EventMode,
        };
        Ok(())
    }

    /// The outputs during initialization mode, computed on a copy: a read that cannot be computed
    /// yet (inconsistent parameters the master may still correct) is refused and changes nothing.
    #[cold]
    #[inline(never)]
    fn update_initial_outputs(&mut self, function: &str) -> Result<()> {
        let mut model = self.core.model.clone();
        model
            .initialize(self.core.start_time, &self.log)
            .map_err(|e| {
                format!("{function}: the outputs cannot be computed yet (the instance stays in initialization mode): {e}")
            })?;
        self.core.model = model;
        self.core.outputs_current = true;
        Ok(())
    }

    /// Whether a read of `vrs` includes a value the model computes (unknown references are
    /// refused by the read itself).
    #[cold]
    fn reads_computed(&self, vrs: &[u32]) -> bool {
        vrs.iter()
            .any(|&vr| self.computed.get(vr as usize).copied().unwrap_or(false))
    }

    /// Makes the values that depend on what was set since they were computed current: in
    /// initialization mode on a copy ([`Instance::update_initial_outputs`]), while stepping or
    /// integrating by [`CoSimulation::evaluate`] at the FMU's time. After a discarded step, in
    /// Terminated and in Error nothing can be set, and the values stay as they are.
    #[cold]
    #[inline(never)]
    pub(crate) fn bring_up_to_date(&mut self, function: &str) -> Result<()> {
        match self.core.phase {
            InitializationMode => self.update_initial_outputs(function),
            StepComplete | EventMode | ContinuousTimeMode => {
                self.core.model.evaluate(self.core.time).map_err(|e| {
                    format!(
                        "{function}: the values at t = {} cannot be computed: {e}",
                        Num(self.core.time)
                    )
                })?;
                self.core.outputs_current = true;
                Ok(())
            }
            _ => Ok(()),
        }
    }

    pub(crate) fn terminate(&mut self) {
        self.core.phase = Terminated;
    }

    /// Back to the freshly instantiated state, start values included; allowed in every state.
    /// The FMU states handed out stay valid (they belong to the instance, not to its phase).
    pub(crate) fn reset(&mut self) {
        self.core = Core::fresh(&self.description.defaults);
    }

    pub(crate) fn variable(&self, vr: u32) -> Result<&'static model_description::Var<M>> {
        self.description.variable(vr).ok_or_else(|| {
            format!(
                "unknown value reference {vr} (this FMU has {} variables, 0..{})",
                self.description.variables.len(),
                self.description.variables.len().saturating_sub(1)
            )
        })
    }

    /// fmi2Get* of the model-side type `T` (`convert` gives the importer's value): one lookup per
    /// value in the instance's table. Outputs not yet computed in initialization are computed
    /// first. A refusal carries no text: [`Instance::refuse_read`] makes it on the cold side.
    #[inline]
    pub(crate) fn get<T: Tabled, C>(
        &mut self,
        function: &str,
        vrs: &[u32],
        out: &mut [C],
        convert: impl Fn(T) -> C,
    ) -> std::result::Result<(), GetRefused> {
        if !self.core.outputs_current && self.reads_computed(vrs) {
            self.bring_up_to_date(function).map_err(GetRefused::Said)?;
        }
        T::tables(&self.tables)
            .0
            .read(&self.core.model, vrs, out, convert)
            .map_err(GetRefused::At)
    }

    /// Why a get of type `ty` refused `vr`: unknown, or of another type, by name.
    #[cold]
    #[inline(never)]
    pub(crate) fn refuse_read(&self, function: &str, ty: ValueType, vr: u32) -> String {
        match self.variable(vr) {
            Err(unknown) => unknown,
            Ok(var) => format!(
                "{function}: value reference {vr} ({}) is of type {}, not {}",
                var.name,
                type_name(var.value_type()),
                type_name(ty)
            ),
        }
    }

    /// fmi2Set* of the model-side type `T` (`convert` turns the importer's value into it): writes
    /// all values or none, every value checked (the state allows setting the variable, the value
    /// passes its rule) against the instance's table before the first is applied. A refusal is
    /// the index of the value: [`Instance::refuse_set`] makes its message on the cold side.
    #[inline]
    pub(crate) fn set<T: Tabled, C: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[C],
        convert: impl Fn(C) -> T,
    ) -> std::result::Result<(), usize> {
        let phase = self.core.phase;
        T::tables(&self.tables)
            .1
            .apply(phase, &mut self.core.model, vrs, values, convert)?;
        if !vrs.is_empty() {
            self.core.outputs_current = false;
        }
        Ok(())
    }

    /// Why the table refused `value` for `vr`: the message made from the declaration.
    #[cold]
    #[inline(never)]
    pub(crate) fn refuse_set(&self, function: &str, vr: u32, value: Value) -> String {
        let phase = self.core.phase;
        let var = match self.variable(vr) {
            Ok(var) => var,
            Err(unknown) => return unknown,
        };
        if !settable(var, phase) {
            return format!(
                "{function}: {} ({:?}, {:?}) cannot be set in state {phase:?}",
                var.name, var.causality, var.variability
            );
        }
        match var.validate(value) {
            Err(e) => format!("{function}: {e}"),
            // Not reached: the tables hold the intervals `Check::judge` compares against (tested
            // in model_description).
            Ok(()) => format!("{function}: {} refused", var.name),
        }
    }

    /// fmi2DoStep and fmi3DoStep. `Ok(true)` when completed, `Ok(false)` when discarded (FMI
    /// 3.0 with earlyReturnAllowed: returned early; logged as an event then, not a discard). A
    /// refused argument leaves the instance as it was.
    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> Result<bool> {
        self.check_step(t, h)?;
        match self.core.model.do_step(t, h, &self.log) {
            Ok(StepOutcome::Completed) => {
                self.core.time = t + h;
                self.core.last_successful_time = self.core.time;
                self.core.outputs_current = true;
                Ok(true)
            }
            Ok(StepOutcome::Discarded { reached, reason }) => {
                self.core.outputs_current = true;
                self.core.phase = StepFailed;
                self.core.terminated = true;
                self.core.time = reached;
                self.core.last_successful_time = reached;
                let log = match self.early_return {
                    true => Logger::event,
                    false => Logger::discard,
                };
                log(
                    &self.log,
                    &format!(
                        "{}({}, {}) discarded at t = {}: {reason}",
                        self.fname("fmi2DoStep"),
                        Num(t),
                        Num(h),
                        Num(reached)
                    ),
                );
                Ok(false)
            }
            Err(e) => {
                self.core.phase = Error;
                Err(format!(
                    "{}({}, {}) failed: {e}",
                    self.fname("fmi2DoStep"),
                    Num(t),
                    Num(h)
                ))
            }
        }
    }

    /// The arguments of fmi2DoStep against the FMU's time and stopTime.
    fn check_step(&self, t: f64, h: f64) -> Result<()> {
        // Only on a refusal: formatting it every step cost ~2,300 instructions per fmi2DoStep.
        let call = || {
            format!(
                "{}(currentCommunicationPoint = {}, communicationStepSize = {})",
                self.fname("fmi2DoStep"),
                Num(t),
                Num(h)
            )
        };
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "{}: communicationStepSize must be finite and > 0",
                call()
            ));
        }
        let now = self.core.time;
        if !t.is_finite() || !same_time(t, now) {
            return Err(format!(
                "{}: currentCommunicationPoint differs from the FMU's time {} by more than \
                 the rounding of t = k*h ({} units in the last place)",
                call(),
                Num(now),
                TIME_ULPS
            ));
        }
        let end = t + h;
        if !end.is_finite() {
            return Err(format!(
                "{}: the step's end t + h = {} is not finite",
                call(),
                Num(end)
            ));
        }
        if end == t {
            return Err(format!(
                "{}: the step does not advance time (t + h == t in double precision)",
                call()
            ));
        }
        if let Some(stop) = self.core.stop_time {
            // stopTimeDefined: the FMU must not be evaluated beyond stopTime.
            if end > stop && !same_time(end, stop) {
                return Err(format!(
                    "{}: the step would end at {}, after stopTime = {}",
                    call(),
                    Num(end),
                    Num(stop)
                ));
            }
        }
        Ok(())
    }

    pub(crate) fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time
    }

    pub(crate) fn terminated(&self) -> bool {
        self.core.terminated
    }
}

/// How many units in the last place of t two communication times may differ: what computing
/// t = t0 + k*h instead of summing t += h (or the other way round) produces.
pub(crate) const TIME_ULPS: u32 = 4;

/// Whether `a` and `b` are the same communication time up to [`TIME_ULPS`] rounding steps.
pub(crate) fn same_time(a: f64, b: f64) -> bool {
    let scale = a.abs().max(b.abs());
    (a - b).abs() <= f64::from(TIME_ULPS) * ulp(scale)
}

/// The gap between `x >= 0` and the next larger double.
fn ulp(x: f64) -> f64 {
    if x.is_finite() {
        f64::from_bits(x.to_bits() + 1) - x
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::same_time;

    #[test]
    fn communication_times_match_to_a_few_ulps_not_a_fraction_of_t() {
        assert!(same_time(0.0, 0.0));
        assert!(same_time(0.1 + 0.2, 0.3));
        assert!(!same_time(3.15e7 + 0.005, 3.15e7));
        assert!(!same_time(3.15e7 - 0.009, 3.15e7));
        assert!(!same_time(1.7e9 + 0.5, 1.7e9));
        // t0 + k*h against the running sum, one rounding apart.
        let (t0, h) = (3.15e7, 1e-3);
        assert!(same_time(t0 + 7.0 * h, (t0 + 6.0 * h) + h));
    }
}
