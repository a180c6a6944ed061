//! The Model Exchange half of the engine, and the directional derivatives of both interfaces:
//! the states and derivatives are declared variables (the description's structure lists them in
//! order), read and written through their accessors; the model computes them in
//! [`CoSimulation::evaluate`], its event indicators and the stop condition in [`ModelExchange`].
//! The shims (`me_shims.rs`) have checked the state against `legal.rs` before any method runs.

use model_description::{Num, Value};

use crate::engine::{Instance, Result};
use crate::machine::{Interface, Phase};
use crate::ModelExchange;

/// What fmi2NewDiscreteStates and fmi2CompletedIntegratorStep report.
pub(crate) struct Stop {
    pub terminate: bool,
}

impl<M: ModelExchange> Instance<M> {
    fn check_count(&self, function: &str, what: &str, n: usize, expected: usize) -> Result<()> {
        if n != expected {
            return Err(format!(
                "{function}: {what} = {n}, but this FMU has {expected}"
            ));
        }
        Ok(())
    }

    /// fmi2ExitInitializationMode of either interface; a Model Exchange instance also passes the
    /// model's own check of what its declared states can hold (else it goes to Error).
    pub(crate) fn exit_initialization(&mut self) -> Result<()> {
        self.exit_initialization_mode()?;
        if self.interface == Interface::ModelExchange {
            if let Err(e) = self.core.model.check_model_exchange() {
                self.core.phase = Phase::Error;
                return Err(format!("initialization failed: in Model Exchange {e}"));
            }
        }
        Ok(())
    }

    /// fmi2SetTime: finite, not before startTime. Beyond stopTime is allowed: an integrator with
    /// error control (CVode) evaluates the right-hand side past the last output point.
    pub(crate) fn set_time(&mut self, t: f64) -> Result<()> {
        let start = self.core.start_time;
        if !t.is_finite() || t < start {
            return Err(format!(
                "fmi2SetTime: time = {} must be finite and >= startTime = {}",
                Num(t),
                Num(start)
            ));
        }
        if t != self.core.time {
            self.core.time = t;
            self.core.last_successful_time = t;
            self.core.outputs_current = false;
        }
        Ok(())
    }

    /// fmi2SetContinuousStates: every value passes its state's rule, or none is written.
    pub(crate) fn set_continuous_states(&mut self, x: &[f64]) -> Result<()> {
        let states = &self.description.structure.states;
        self.check_count("fmi2SetContinuousStates", "nx", x.len(), states.len())?;
        for (i, (&vr, &v)) in states.iter().zip(x).enumerate() {
            let var = &self.description.variables[vr];
            if !v.is_finite() {
                return Err(format!(
                    "fmi2SetContinuousStates: x[{i}] ({}) = {} is not finite",
                    var.name,
                    Num(v)
                ));
            }
            var.validate(Value::Real(v))
                .map_err(|e| format!("fmi2SetContinuousStates: x[{i}]: {e}"))?;
        }
        for (&vr, &v) in states.iter().zip(x) {
            self.description.variables[vr].write_validated(&mut self.core.model, Value::Real(v));
        }
        self.core.outputs_current = false;
        Ok(())
    }

    fn read_reals(&self, vrs: impl Iterator<Item = usize>, out: &mut [f64]) {
        for (o, vr) in out.iter_mut().zip(vrs) {
            if let Value::Real(v) = self.description.variables[vr].get(&self.core.model) {
                *o = v;
            }
        }
    }

    /// fmi2GetContinuousStates.
    pub(crate) fn continuous_states(&self, out: &mut [f64]) -> Result<()> {
        let states = &self.description.structure.states;
        self.check_count("fmi2GetContinuousStates", "nx", out.len(), states.len())?;
        self.read_reals(states.iter().copied(), out);
        Ok(())
    }

    /// fmi2GetNominalsOfContinuousStates: 1 for every state (angles in rad, rates in rad/s).
    pub(crate) fn nominals(&self, out: &mut [f64]) -> Result<()> {
        let n = self.description.structure.states.len();
        self.check_count("fmi2GetNominalsOfContinuousStates", "nx", out.len(), n)?;
        out.fill(1.0);
        Ok(())
    }

    /// fmi2GetDerivatives at the time, states and inputs set last.
    pub(crate) fn derivatives(&mut self, out: &mut [f64]) -> Result<()> {
        let n = self.description.structure.derivatives.len();
        self.check_count("fmi2GetDerivatives", "nx", out.len(), n)?;
        if !self.core.outputs_current {
            self.bring_up_to_date("fmi2GetDerivatives")?;
        }
        let d = &self.description.structure.derivatives;
        self.read_reals(d.iter().map(|u| u.vr), out);
        Ok(())
    }

    /// fmi2GetEventIndicators, at the values set last (an indicator may be a computed value).
    pub(crate) fn event_indicators(&mut self, out: &mut [f64]) -> Result<()> {
        let n = self.description.event_indicators;
        self.check_count("fmi2GetEventIndicators", "ni", out.len(), n)?;
        if !self.core.outputs_current && n > 0 {
            self.bring_up_to_date("fmi2GetEventIndicators")?;
        }
        self.core.model.event_indicators(self.core.time, out);
        Ok(())
    }

    pub(crate) fn enter_event_mode(&mut self) {
        self.core.phase = Phase::EventMode;
    }

    pub(crate) fn enter_continuous_time_mode(&mut self) {
        self.core.phase = Phase::ContinuousTimeMode;
    }

    /// fmi2NewDiscreteStates and fmi2CompletedIntegratorStep: whether the model must stop here
    /// (logged with its reason, as a discarded step is in co-simulation).
    pub(crate) fn check_stop(&mut self, function: &str) -> Stop {
        let reason = self.core.model.must_stop(self.core.time);
        if let Some(reason) = &reason {
            self.log.discard(&format!(
                "{function} at t = {}: terminateSimulation: {reason}",
                Num(self.core.time)
            ));
        }
        Stop {
            terminate: reason.is_some(),
        }
    }

    /// fmi2GetDirectionalDerivative: the derivatives of the unknowns `unknowns` (derivatives and
    /// outputs) along the seed `seed` of the knowns `knowns` (in Model Exchange the states and
    /// the inputs; in co-simulation the inputs, at the communication point), from the model's
    /// exact [`ModelExchange::tangent`].
    pub(crate) fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<()> {
        const F: &str = "fmi2GetDirectionalDerivative";
        let structure = &self.description.structure;
        let name = |vr: u32| {
            self.description
                .variable(vr)
                .map_or("an unknown value reference", |v| v.name)
        };
        for (i, &vr) in knowns.iter().enumerate() {
            let state = structure.states.contains(&(vr as usize));
            let input = structure.inputs.contains(&(vr as usize));
            let ok = input || (state && self.interface == Interface::ModelExchange);
            if !ok {
                let what = match self.interface {
                    Interface::ModelExchange => "a continuous state or an input",
                    Interface::CoSimulation => "an input (the knowns of co-simulation)",
                };
                return Err(format!(
                    "{F}: vKnown_ref[{i}] = {vr} ({}) is not {what}",
                    name(vr)
                ));
            }
            if !seed[i].is_finite() {
                return Err(format!(
                    "{F}: dvKnown[{i}] (seed of {}) = {} is not finite",
                    name(vr),
                    Num(seed[i])
                ));
            }
        }
        let real = |vr: u32| {
            self.description
                .variable(vr)
                .is_some_and(|v| v.value_type() == model_description::ValueType::Real)
        };
        if let Some((i, &vr)) = knowns.iter().enumerate().find(|(_, &vr)| !real(vr)) {
            return Err(format!(
                "{F}: vKnown_ref[{i}] = {vr} ({}) is not a Real",
                name(vr)
            ));
        }
        for (i, &vr) in unknowns.iter().enumerate() {
            if !structure.is_unknown(vr as usize) || !real(vr) {
                return Err(format!(
                    "{F}: vUnknown_ref[{i}] = {vr} ({}) is neither a Real derivative nor a Real output",
                    name(vr)
                ));
            }
        }
        if !self.core.outputs_current {
            self.bring_up_to_date(F)?;
        }
        let variables = &self.description.variables;
        let mut direction = self.core.model.clone();
        for &vr in structure.states.iter().chain(&structure.inputs) {
            variables[vr].write_validated(&mut direction, Value::Real(0.0));
        }
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let var = &variables[vr as usize];
            let sum = match var.get(&direction) {
                Value::Real(v) => v + dv,
                _ => dv,
            };
            var.write_validated(&mut direction, Value::Real(sum));
        }
        let tangent = self
            .core
            .model
            .tangent(self.core.time, &direction)
            .map_err(|e| format!("{F} at t = {}: {e}", Num(self.core.time)))?;
        for (o, &vr) in out.iter_mut().zip(unknowns) {
            *o = match variables[vr as usize].get(&tangent) {
                Value::Real(v) => v,
                _ => 0.0,
            };
        }
        if let Some(i) = out.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{F}: the derivative of {} is not finite",
                name(unknowns[i])
            ));
        }
        Ok(())
    }
}
