//! One instance of either edition: the version-neutral [`Slave`] plus its state-machine state,
//! the FMU states handed out and the panic hook. Safe code; what differs per edition is in
//! that edition's `instance.rs` (an `impl Instance<FmiN>` block) and its [`Standard`].

use super::states::{describe, from_bit, EditionState};
use super::Standard;
use crate::fmi::slave::{Error, LogSink, Result, Slave, Snapshot, Status};

pub struct Instance<E: Standard> {
    pub name: String,
    state: E::State,
    pub slave: Slave,
    /// The FMU states this instance handed out (GetFMUState, DeserializeFMUState) and that
    /// were not freed yet. The exports hand out the boxes' addresses and accept a pointer only
    /// if it is one of them, so freed, foreign or garbage pointers are refused without being
    /// dereferenced; FreeInstance frees whatever is left.
    pub fmu_states: Vec<Box<Snapshot>>,
    /// Test hook: the export of this name panics inside its guard, so that tests can show that
    /// a panic becomes an error status and never unwinds into C. Only Rust code holding the
    /// instance can set it; through the C API it is always `None`, and then it costs one
    /// comparison per call (docs/robustness.md).
    #[doc(hidden)]
    pub panic_in: Option<&'static str>,
}

impl<E: Standard> Instance<E> {
    pub fn new(name: &str, sink: Box<dyn LogSink>, logging_on: bool) -> Instance<E> {
        Instance {
            name: name.to_string(),
            state: E::INSTANTIATED,
            slave: Slave::new(E::NAMES, (E::NEW_LOG)(sink, logging_on)),
            fmu_states: Vec::new(),
            panic_in: None,
        }
    }

    pub fn state(&self) -> E::State {
        self.state
    }

    pub fn set_state(&mut self, s: E::State) {
        self.state = s;
    }

    pub fn log_calls(&self) -> bool {
        self.slave.log.calls()
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        self.slave.log.log(status, category, message)
    }

    pub fn log_error(&self, message: &str) {
        self.slave.log.error(message)
    }

    /// `Illegal call sequence` unless the current state is in `allowed`.
    #[inline]
    pub fn check_state(&self, allowed: u32) -> Result<()> {
        if self.state.bit() & allowed != 0 {
            return Ok(());
        }
        Err(self.illegal_call(allowed))
    }

    #[cold]
    #[inline(never)]
    fn illegal_call(&self, allowed: u32) -> Error {
        Error::new(format!(
            "Illegal call sequence: called in state {}, allowed in {}",
            self.state.name(),
            describe::<E::State>(allowed)
        ))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<()> {
        self.slave.log.set_debug_logging(on, categories)
    }

    /// Stays in InitializationMode on error so that the parameter can be corrected.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.slave.exit_initialization_mode()?;
        self.state = E::AFTER_INITIALIZATION;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        self.state = E::TERMINATED;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<()> {
        self.state = E::INSTANTIATED;
        self.slave.reset();
        Ok(())
    }

    /// None while fixed parameters may be set (before ExitInitializationMode), else the
    /// state's name for the message.
    pub(crate) fn locked(&self) -> Option<&'static str> {
        if self.state == E::INSTANTIATED || self.state == E::INITIALIZATION_MODE {
            return None;
        }
        Some(self.state.name())
    }

    /// The rig's set of inputs is applied in any state the state machine let through; any
    /// other set of reals goes through the slave's checks.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        if self.slave.set_input_batch(vrs, values) {
            return Ok(());
        }
        self.set_real_unbatched(vrs, values)
    }

    /// [`Self::set_real`] after the input batch refused `vrs`.
    pub(crate) fn set_real_unbatched(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let locked = self.locked();
        self.slave.set_real(vrs, values, locked)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        self.slave.get_real(vrs, out)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.slave.get_integer(vrs, out)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        let locked = self.locked();
        self.slave.set_integer(vrs, values, locked)
    }

    /// One Boolean (the C types differ per edition: the adapter converts value by value).
    pub fn get_boolean(&mut self, vr: u32) -> Result<bool> {
        let mut b = [false];
        self.slave.get_boolean(&[vr], &mut b)?;
        Ok(b[0])
    }

    pub fn set_boolean(&mut self, vr: u32, value: bool) -> Result<()> {
        let locked = self.locked();
        self.slave.set_boolean(&[vr], &[value], locked)
    }

    pub fn time(&self) -> f64 {
        self.slave.time()
    }

    /// Enters [`Standard::AFTER_FAILURE`] when the slave says it cannot go on.
    #[inline]
    pub(crate) fn note_failure(&mut self, e: &Error) {
        match E::AFTER_FAILURE {
            Some(s) if e.failed => self.state = s,
            _ => {}
        }
    }

    /// GetFMUState into a new snapshot.
    pub fn snapshot(&self) -> Snapshot {
        self.slave.snapshot(self.state.bit())
    }

    /// GetFMUState into an earlier snapshot, overwritten in place.
    pub fn snapshot_into(&self, into: &mut Snapshot) {
        self.slave.snapshot_into(self.state.bit(), into)
    }

    /// SetFMUState; a refused snapshot leaves the instance as it was.
    pub fn restore(&mut self, s: &Snapshot) -> Result<()> {
        let state = from_bit::<E::State>(s.state).ok_or_else(|| {
            Error::new(format!(
                "FMU state has the state code {} of another FMI edition",
                s.state
            ))
        })?;
        match self.slave.restore(s) {
            Ok(()) => {
                self.state = state;
                Ok(())
            }
            Err(e) => {
                self.note_failure(&e);
                Err(e)
            }
        }
    }
}
