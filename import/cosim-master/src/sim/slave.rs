//! The co-simulation calls the master makes (named as in FMI 2.0; an FMI 3.0 slave maps each to
//! its FMI 3.0 function), as a trait: the master loop is tested with
//! mock slaves and run with real FMUs ([`crate::fmu::FmuSlave`]).

pub use crate::status::Status;

pub trait Slave {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Status;
    fn enter_initialization_mode(&mut self) -> Status;
    fn exit_initialization_mode(&mut self) -> Status;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status;
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status;
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status;
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status;
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status;
    fn do_step(&mut self, t: f64, h: f64) -> Status;
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime); None if the call does not succeed. FMI 3.0:
    /// the lastSuccessfulTime of the last fmi3DoStep (None before one).
    fn last_successful_time(&mut self) -> Option<f64>;
    /// fmi2GetBooleanStatus(fmi2Terminated); None if the call does not succeed. FMI 3.0: the
    /// terminateSimulation of the last fmi3DoStep (None before one).
    fn terminated(&mut self) -> Option<bool>;
    fn terminate(&mut self) -> Status;
    /// The FMU's major FMI version (2 or 3): it names the calls in the master's messages.
    fn fmi_version(&self) -> u8 {
        2
    }
}
