//! The Model Exchange half of the engine, and the directional derivatives of both interfaces:
//! the states and derivatives are declared variables (the description's structure lists them in
//! order), read and written through their accessors; the model computes them in
//! [`CoSimulation::evaluate`], its event indicators and the stop condition in [`ModelExchange`].
//! The shims (`me_shims.rs`) have checked the state against `legal.rs` before any method runs.

use model_description::{Num, Value};

use crate::engine::{Instance, Result};
use crate::machine::{Interface, Phase};
use crate::roles::Role;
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
                "{}: time = {} must be finite and >= startTime = {}",
                self.fname("fmi2SetTime"),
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
        self.check_count(
            self.fname("fmi2SetContinuousStates"),
            "nx",
            x.len(),
            states.len(),
        )?;
        for (i, (&vr, &v)) in states.iter().zip(x).enumerate() {
            let var = &self.description.variables[vr];
            if !v.is_finite() {
                return Err(format!(
                    "{}: x[{i}] ({}) = {} is not finite",
                    self.fname("fmi2SetContinuousStates"),
                    var.name,
                    Num(v)
                ));
            }
            var.validate(Value::Real(v))
                .map_err(|e| format!("{}: x[{i}]: {e}", self.fname("fmi2SetContinuousStates")))?;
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
        self.check_count(
            self.fname("fmi2GetContinuousStates"),
            "nx",
            out.len(),
            states.len(),
        )?;
        self.read_reals(states.iter().copied(), out);
        Ok(())
    }

    /// fmi2GetNominalsOfContinuousStates: 1 for every state (angles in rad, rates in rad/s).
    pub(crate) fn nominals(&self, out: &mut [f64]) -> Result<()> {
        let n = self.description.structure.states.len();
        self.check_count(
            self.fname("fmi2GetNominalsOfContinuousStates"),
            "nx",
            out.len(),
            n,
        )?;
        out.fill(1.0);
        Ok(())
    }

    /// fmi2GetDerivatives at the time, states and inputs set last.
    pub(crate) fn derivatives(&mut self, out: &mut [f64]) -> Result<()> {
        let n = self.description.structure.derivatives.len();
        self.check_count(self.fname("fmi2GetDerivatives"), "nx", out.len(), n)?;
        if !self.core.outputs_current {
            self.bring_up_to_date(self.fname("fmi2GetDerivatives"))?;
        }
        let d = &self.description.structure.derivatives;
        self.read_reals(d.iter().map(|u| u.vr), out);
        Ok(())
    }

    /// fmi2GetEventIndicators, at the values set last (an indicator may be a computed value).
    pub(crate) fn event_indicators(&mut self, out: &mut [f64]) -> Result<()> {
        let n = self.description.event_indicators;
        self.check_count(self.fname("fmi2GetEventIndicators"), "ni", out.len(), n)?;
        if !self.core.outputs_current && n > 0 {
            self.bring_up_to_date(self.fname("fmi2GetEventIndicators"))?;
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
    /// exact [`ModelExchange::tangent`] on the instance's scratch copy of the model.
    pub(crate) fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<()> {
        let roles = &self.roles;
        let role = |vr: u32| roles.get(vr as usize).copied().unwrap_or(Role::Other);
        for (i, &vr) in knowns.iter().enumerate() {
            let ok = match role(vr) {
                Role::Input => true,
                Role::State | Role::StateOutput => self.interface == Interface::ModelExchange,
                _ => false,
            };
            if !ok || !seed[i].is_finite() {
                return Err(self.refuse_directional(unknowns, knowns, seed));
            }
        }
        if unknowns
            .iter()
            .any(|&vr| !matches!(role(vr), Role::Unknown | Role::StateOutput))
        {
            return Err(self.refuse_directional(unknowns, knowns, seed));
        }
        // The tangent is computed from the states and inputs themselves: the values need not be
        // brought up to date first, except in initialization mode, where the model is initialized
        // (on a copy) only when a value is computed.
        if self.core.phase == Phase::InitializationMode && !self.core.outputs_current {
            self.bring_up_to_date(self.fname("fmi2GetDirectionalDerivative"))?;
        }
        let variables = &self.description.variables;
        let structure = &self.description.structure;
        // The scratch copy: made once, then only its states and inputs are rewritten (the
        // tangent reads nothing else of it).
        let mut direction = self
            .scratch
            .take()
            .unwrap_or_else(|| Box::new(self.core.model.clone()));
        for &vr in structure.states.iter().chain(&structure.inputs) {
            variables[vr].write_validated(&mut direction, Value::Real(0.0));
        }
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let var = &variables[vr as usize];
            if let Value::Real(v) = var.get(&direction) {
                var.write_validated(&mut direction, Value::Real(v + dv));
            }
        }
        let result = self.core.model.tangent(self.core.time, &mut direction);
        for (o, &vr) in out.iter_mut().zip(unknowns) {
            if let Value::Real(v) = variables[vr as usize].get(&direction) {
                *o = v;
            }
        }
        self.scratch = Some(direction);
        result.map_err(|e| {
            format!(
                "{} at t = {}: {e}",
                self.fname("fmi2GetDirectionalDerivative"),
                Num(self.core.time)
            )
        })?;
        if let Some(i) = out.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{}: the derivative of {} is not finite",
                self.fname("fmi2GetDirectionalDerivative"),
                variables[unknowns[i] as usize].name
            ));
        }
        Ok(())
    }

    /// Why fmi2GetDirectionalDerivative refused its arguments: the first bad reference or seed,
    /// by name.
    #[cold]
    #[inline(never)]
    fn refuse_directional(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> String {
        let f = self.fname("fmi2GetDirectionalDerivative");
        let (known, dv, unknown) = match self.version {
            crate::machine::Version::Fmi2 => ("vKnown_ref", "dvKnown", "vUnknown_ref"),
            crate::machine::Version::Fmi3 => ("knowns", "seed", "unknowns"),
        };
        let name = |vr: u32| {
            self.description
                .variable(vr)
                .map_or("an unknown value reference", |v| v.name)
        };
        let role = |vr: u32| self.roles.get(vr as usize).copied().unwrap_or(Role::Other);
        for (i, &vr) in knowns.iter().enumerate() {
            let what = match (role(vr), self.interface) {
                (Role::Input, _) | (Role::State | Role::StateOutput, Interface::ModelExchange) => {
                    None
                }
                (_, Interface::ModelExchange) => Some("a Real continuous state or input"),
                (_, Interface::CoSimulation) => Some("a Real input (the knowns of co-simulation)"),
            };
            if let Some(what) = what {
                return format!("{f}: {known}[{i}] = {vr} ({}) is not {what}", name(vr));
            }
            if !seed[i].is_finite() {
                return format!(
                    "{f}: {dv}[{i}] (seed of {}) = {} is not finite",
                    name(vr),
                    Num(seed[i])
                );
            }
        }
        for (i, &vr) in unknowns.iter().enumerate() {
            if !matches!(role(vr), Role::Unknown | Role::StateOutput) {
                return format!(
                    "{f}: {unknown}[{i}] = {vr} ({}) is neither a Real derivative nor a Real output",
                    name(vr)
                );
            }
        }
        format!("{f}: refused")
    }
}
