//! FMU states: fmi2GetFMUstate copies the instance's [`Core`] into a box the importer holds as an
//! opaque pointer; serialization writes it in a versioned, checksummed binary format:
//!
//! `"UCFMUSTA"` | format version (u32 LE) | GUID length (u32 LE) | GUID | payload length (u64 LE)
//! | payload (bincode of the core) | FNV-1a 64 of everything before (u64 LE).
//!
//! A buffer from another FMU (other GUID), from another format version, truncated or altered is
//! refused with a message. The checksum catches accidents; since anyone can recompute it, every
//! value a buffer brings passes the same checks as fmi2SetReal / fmi2SetInteger, the values
//! together pass the relations the state machine keeps (times, phase, `terminated`) and the
//! model's own ([`CoSimulation::check_restored`]), and a state that can step (StepComplete) the
//! model's consistency check.

use model_description::{Causality, Num};

use crate::engine::{same_time, Instance, Result};
use crate::logger::Logger;
use crate::machine::{Core, Phase, StateBox};
use crate::CoSimulation;

const FILE_MAGIC: &[u8; 8] = b"UCFMUSTA";
/// 2: the plant's state carries its integrator's last stage. 3: the plant's initial state records
/// which route was set last per coordinate; the switches use_h_max, use_torque_limit,
/// g_from_nominal, mf_sigma_from_spacing and use_projection. 4: the Model Exchange phases; the
/// models hold their derivatives.
const FORMAT_VERSION: u32 = 4;

fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

impl<M: CoSimulation> Instance<M> {
    pub(crate) fn snapshot(&self) -> StateBox<M> {
        StateBox {
            core: self.core.clone(),
        }
    }

    pub(crate) fn serialize(&self, state: &StateBox<M>) -> Result<Vec<u8>> {
        let payload = bincode::serialize(&state.core).map_err(|e| {
            format!(
                "{}: the state cannot be encoded: {e}",
                self.fname("fmi2SerializeFMUstate")
            )
        })?;
        let guid = self.description.guid.as_bytes();
        let mut out = Vec::with_capacity(32 + guid.len() + payload.len());
        out.extend_from_slice(FILE_MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid);
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let sum = fnv1a64(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        Ok(out)
    }

    pub(crate) fn deserialize(&self, bytes: &[u8]) -> Result<StateBox<M>> {
        let bad = |why: &str| Err(format!("{}: {why}", self.fname("fmi2DeSerializeFMUstate")));
        if bytes.len() < FILE_MAGIC.len() + 24 || &bytes[..8] != FILE_MAGIC {
            return bad("not a serialized FMU state of this project");
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a64(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return bad("checksum mismatch: the buffer is truncated or corrupt");
        }
        let mut rest = &body[8..];
        let mut take = |n: usize| -> Result<&[u8]> {
            if rest.len() < n {
                return Err(format!(
                    "{}: buffer too short",
                    self.fname("fmi2DeSerializeFMUstate")
                ));
            }
            let (head, tail) = rest.split_at(n);
            rest = tail;
            Ok(head)
        };
        let version = u32::from_le_bytes(take(4)?.try_into().expect("4 bytes"));
        if version != FORMAT_VERSION {
            return bad(&format!(
                "format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let guid_len = u32::from_le_bytes(take(4)?.try_into().expect("4 bytes")) as usize;
        let guid = take(guid_len)?;
        if guid != self.description.guid.as_bytes() {
            return bad(&format!(
                "the state was saved by another FMU (GUID {}, this one is {})",
                String::from_utf8_lossy(guid),
                self.description.guid
            ));
        }
        let len = u64::from_le_bytes(take(8)?.try_into().expect("8 bytes")) as usize;
        let payload = take(len)?;
        if !rest.is_empty() {
            return bad("trailing bytes after the payload");
        }
        let core: Core<M> = bincode::deserialize(payload).map_err(|_| {
            format!(
                "{}: the payload does not decode as a state of {} (its checksum is right, so it was written so on purpose or by another build)", self.fname("fmi2DeSerializeFMUstate"),
                self.description.info.model_identifier
            )
        })?;
        self.validate(&core).map_err(|e| {
            format!(
                "{}: the state is refused: {e}",
                self.fname("fmi2DeSerializeFMUstate")
            )
        })?;
        Ok(StateBox { core })
    }

    /// The checks a master's values pass, applied to a decoded state.
    fn validate(&self, core: &Core<M>) -> Result<()> {
        for (what, t) in [
            ("time", core.time),
            ("startTime", core.start_time),
            ("lastSuccessfulTime", core.last_successful_time),
            ("stopTime", core.stop_time.unwrap_or(core.start_time)),
        ] {
            if !t.is_finite() {
                return Err(format!("{what} = {} is not finite", Num(t)));
            }
        }
        for var in &self.description.variables {
            var.validate(var.get(&core.model))?;
        }
        relations(core)?;
        if !self.interface.reaches(core.phase) {
            return Err(format!(
                "phase {:?} belongs to the other interface: this instance was instantiated for {:?}",
                core.phase, self.interface
            ));
        }
        let initialized = !matches!(core.phase, Phase::Instantiated | Phase::InitializationMode);
        core.model.check_restored(initialized)?;
        if core.phase == Phase::StepComplete {
            // A state that can step must hold parameters that are consistent as a whole. Its
            // inputs may be anything fmi2SetReal admitted since the last step (the next step
            // answers for them), so the check passes with the inputs as they are or, failing
            // that, with every input at its start value; a state this FMU handed out is never
            // refused for an input the master set.
            let initializes = |model: &mut M| model.initialize(core.start_time, &Logger::silent());
            if initializes(&mut core.model.clone()).is_err() {
                let mut at_start = core.model.clone();
                for var in self.description.variables.iter() {
                    if var.causality == Causality::Input {
                        var.write_validated(&mut at_start, var.get(&self.description.defaults));
                    }
                }
                initializes(&mut at_start)?;
            }
        }
        Ok(())
    }
}

/// What the state machine keeps true of a core (engine.rs: fmi2SetupExperiment, fmi2DoStep):
/// time runs from startTime to at most stopTime, every step ends at the last successful time,
/// time stays at startTime until initialization is over, and only a discarded step (state
/// StepFailed) sets `terminated`. Each refusal names the field, its value and the rule.
fn relations<M>(core: &Core<M>) -> Result<()> {
    let (t, start, last) = (core.time, core.start_time, core.last_successful_time);
    if t < start {
        return Err(format!(
            "time = {} is before startTime = {}: time runs from startTime on",
            Num(t),
            Num(start)
        ));
    }
    if last != t {
        return Err(format!(
            "lastSuccessfulTime = {} differs from time = {}: each step ends at the last successful time",
            Num(last),
            Num(t)
        ));
    }
    if let Some(stop) = core.stop_time {
        if stop < start {
            return Err(format!(
                "stopTime = {} is before startTime = {}: fmi2SetupExperiment refuses that",
                Num(stop),
                Num(start)
            ));
        }
        let integrating = matches!(core.phase, Phase::EventMode | Phase::ContinuousTimeMode);
        if t > stop && !same_time(t, stop) && !integrating {
            return Err(format!(
                "time = {} is after stopTime = {}: no step ends beyond stopTime",
                Num(t),
                Num(stop)
            ));
        }
    }
    let phase = core.phase;
    if matches!(phase, Phase::Instantiated | Phase::InitializationMode) && t != start {
        return Err(format!(
            "time = {} in state {phase:?}: time stays at startTime = {} until the first step",
            Num(t),
            Num(start)
        ));
    }
    let terminated = match phase {
        Phase::StepFailed => Some(true),
        Phase::Terminated | Phase::Error => None,
        _ => Some(false),
    };
    if terminated.is_some_and(|must| must != core.terminated) {
        let rule = if core.terminated {
            "only a discarded step sets it, and that leads to StepFailed"
        } else {
            "the discarded step that leads there sets it"
        };
        return Err(format!(
            "terminated = {} in state {phase:?}: {rule}",
            core.terminated
        ));
    }
    Ok(())
}
