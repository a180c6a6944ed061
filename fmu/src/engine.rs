//! One FMU instance: the FMI 2.0 co-simulation state machine around a safe [`Model`]. Every
//! method returns `Err(message)` for an illegal call or a refused value; the shims log it through
//! the importer's callback and answer fmi2Error.

use std::path::PathBuf;

use model_description::{Description, Value, ValueType};
use serde::{Deserialize, Serialize};

use crate::logger::Logger;
use crate::{Model, StepOutcome};

/// The states of the FMI 2.0 co-simulation state machine (spec 2.0.4, section 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// After fmi2Discard: the model cannot go on; outputs, status and FMU state remain readable.
    StepFailed,
    Terminated,
    /// After a computation returned fmi2Error: only reset, free, restore a state, or read.
    Error,
}

use Phase::*;

pub(crate) const ANY: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
pub(crate) const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];

/// What an FMU state captures: everything that determines future outputs.
#[derive(Clone, Serialize, Deserialize)]
pub(crate) struct Core<M> {
    pub phase: Phase,
    pub model: M,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// During initialization: whether the outputs reflect the values set so far.
    pub outputs_current: bool,
}

impl<M: Clone> Core<M> {
    fn fresh(defaults: &M) -> Self {
        Self {
            phase: Instantiated,
            model: defaults.clone(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminated: false,
            outputs_current: false,
        }
    }
}

/// Marks a pointer as one of our instances (catches stale and foreign handles early).
pub(crate) const INSTANCE_MAGIC: u64 = 0x5543_4649_4e53_5432; // "UCFINST2"

pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) description: &'static Description<M>,
    pub(crate) log: Logger,
    pub(crate) core: Core<M>,
    pub(crate) resource_dir: Option<PathBuf>,
}

pub(crate) type Result<T> = std::result::Result<T, String>;

fn type_name(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
    }
}

impl<M: Model> Instance<M> {
    pub(crate) fn new(
        description: &'static Description<M>,
        log: Logger,
        resource_dir: Option<PathBuf>,
    ) -> Self {
        Self {
            magic: INSTANCE_MAGIC,
            description,
            log,
            core: Core::fresh(&description.defaults),
            resource_dir,
        }
    }

    pub fn phase(&self) -> Phase {
        self.core.phase
    }

    pub fn model(&self) -> &M {
        &self.core.model
    }

    pub fn resource_dir(&self) -> Option<&std::path::Path> {
        self.resource_dir.as_deref()
    }

    pub(crate) fn require(&self, function: &str, allowed: &[Phase]) -> Result<()> {
        if allowed.contains(&self.core.phase) {
            Ok(())
        } else {
            Err(format!(
                "{function} is not allowed in state {:?} (allowed in: {allowed:?})",
                self.core.phase
            ))
        }
    }

    pub(crate) fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        self.require("fmi2SetupExperiment", &[Instantiated])?;
        if !start.is_finite() {
            return Err(format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            ));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(format!(
                    "fmi2SetupExperiment: tolerance = {tol} must be finite and > 0"
                ));
            }
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!("fmi2SetupExperiment: stopTime = {stop} must be finite and >= startTime = {start}"));
            }
        }
        self.core.start_time = start;
        self.core.time = start;
        self.core.last_successful_time = start;
        self.core.stop_time = stop;
        Ok(())
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Result<()> {
        self.require("fmi2EnterInitializationMode", &[Instantiated])?;
        self.core.phase = InitializationMode;
        self.core.outputs_current = false;
        Ok(())
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> Result<()> {
        self.require("fmi2ExitInitializationMode", &[InitializationMode])?;
        self.initialize_outputs()?;
        self.core.phase = StepComplete;
        Ok(())
    }

    fn initialize_outputs(&mut self) -> Result<()> {
        let start = self.core.start_time;
        if let Err(e) = self.core.model.initialize(start, &self.log) {
            self.core.phase = Error;
            return Err(format!("initialization failed: {e}"));
        }
        self.core.outputs_current = true;
        Ok(())
    }

    pub(crate) fn terminate(&mut self) -> Result<()> {
        self.require("fmi2Terminate", &[StepComplete, StepFailed])?;
        self.core.phase = Terminated;
        Ok(())
    }

    /// Back to the freshly instantiated state, start values included; allowed in every state.
    pub(crate) fn reset(&mut self) {
        self.core = Core::fresh(&self.description.defaults);
    }

    fn variable(&self, vr: u32) -> Result<&'static model_description::Var<M>> {
        self.description.variable(vr).ok_or_else(|| {
            format!(
                "unknown value reference {vr} (this FMU has {} variables, 0..{})",
                self.description.variables.len(),
                self.description.variables.len().saturating_sub(1)
            )
        })
    }

    /// Reads variables of type `ty` into `write(i, value)`.
    pub(crate) fn get(
        &mut self,
        function: &str,
        ty: ValueType,
        vrs: &[u32],
        mut write: impl FnMut(usize, Value),
    ) -> Result<()> {
        self.require(function, READABLE)?;
        if self.core.phase == InitializationMode && !self.core.outputs_current && !vrs.is_empty() {
            self.initialize_outputs()?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let var = self.variable(vr)?;
            if var.value_type() != ty {
                return Err(format!(
                    "{function}: value reference {vr} ({}) is of type {}, not {}",
                    var.name,
                    type_name(var.value_type()),
                    type_name(ty)
                ));
            }
            write(i, var.get(&self.core.model));
        }
        Ok(())
    }

    /// Writes all values or none: every value is checked before the first is applied.
    pub(crate) fn set(
        &mut self,
        function: &str,
        vrs: &[u32],
        value: impl Fn(usize) -> Value,
    ) -> Result<()> {
        self.require(function, &[Instantiated, InitializationMode, StepComplete])?;
        let phase = self.core.phase;
        for (i, &vr) in vrs.iter().enumerate() {
            let value = value(i);
            let var = self.variable(vr)?;
            let allowed = match phase {
                Instantiated => var.settable_before_initialization(),
                InitializationMode => var.settable_in_initialization(),
                _ => var.settable_while_stepping(),
            };
            if !allowed {
                return Err(format!(
                    "{function}: {} ({:?}, {:?}) cannot be set in state {phase:?}",
                    var.name, var.causality, var.variability
                ));
            }
            var.validate(value)
                .map_err(|e| format!("{function}: {e}"))?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.variable(vr)?.set(&mut self.core.model, value(i))?;
        }
        if phase == InitializationMode {
            self.core.outputs_current = false;
        }
        Ok(())
    }

    /// fmi2DoStep. `Ok(true)` when completed, `Ok(false)` when discarded.
    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> Result<bool> {
        self.require("fmi2DoStep", &[StepComplete])?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "fmi2DoStep: communicationStepSize = {h} must be finite and > 0"
            ));
        }
        let now = self.core.time;
        if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
            return Err(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} differs from the FMU's time {now}"
            ));
        }
        if let Some(stop) = self.core.stop_time {
            // stopTimeDefined: the FMU must not be evaluated beyond stopTime (rounding tolerated).
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(format!(
                    "fmi2DoStep({t}, {h}) would end after stopTime = {stop}"
                ));
            }
        }
        match self.core.model.do_step(t, h, &self.log) {
            Ok(StepOutcome::Completed) => {
                self.core.time = t + h;
                self.core.last_successful_time = self.core.time;
                Ok(true)
            }
            Ok(StepOutcome::Discarded { reached, reason }) => {
                self.core.phase = StepFailed;
                self.core.terminated = true;
                self.core.time = reached;
                self.core.last_successful_time = reached;
                self.log.discard(&format!(
                    "fmi2DoStep({t}, {h}) discarded at t = {reached}: {reason}"
                ));
                Ok(false)
            }
            Err(e) => {
                self.core.phase = Error;
                Err(format!("fmi2DoStep({t}, {h}) failed: {e}"))
            }
        }
    }

    pub(crate) fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time
    }

    pub(crate) fn terminated(&self) -> bool {
        self.core.terminated
    }
}
