//! One FMI 3.0 Co-Simulation instance: the version-neutral [`Slave`] plus what is FMI 3's own:
//! its state machine, the independent variable `time`, the stop-time rule, the FMU states
//! handed out and the names in messages. Safe code; `exports.rs` converts pointers.

use super::state_machine::{describe, State};
use crate::fmi::fmi3::{type_name, TIME_VR};
use crate::fmi::slave::{time_tolerance, Edition, Error, Log, LogSink, Result, Slave, Snapshot, Status};
use crate::fmi::vr;

/// FMI 3's names for what the slave's messages mention. No input derivatives: FMI 3.0 has no
/// call to set them, so the inputs are held constant over a step.
pub const FMI3: Edition = Edition {
    exit_initialization_mode: "fmi3ExitInitializationMode",
    type_name,
    input_derivatives: false,
};

pub struct Instance {
    pub name: String,
    state: State,
    pub slave: Slave,
    /// The FMU states this instance handed out and not freed yet (as in FMI 2: pointers are
    /// compared with these boxes, never dereferenced before).
    pub fmu_states: Vec<Box<Snapshot>>,
    /// Test hook, as in `fmi2::instance::Instance::panic_in`.
    #[doc(hidden)]
    pub panic_in: Option<&'static str>,
}

impl Instance {
    pub fn new(name: &str, sink: Box<dyn LogSink>, logging_on: bool) -> Instance {
        Instance {
            name: name.to_string(),
            state: State::Instantiated,
            slave: Slave::new(&FMI3, Log::strict(sink, logging_on)),
            fmu_states: Vec::new(),
            panic_in: None,
        }
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn set_state(&mut self, s: State) {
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
            describe(allowed)
        ))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<()> {
        self.slave.log.set_debug_logging(on, categories)
    }

    /// fmi3EnterInitializationMode: the experiment (FMI 2's fmi2SetupExperiment) and the mode.
    pub fn enter_initialization_mode(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        self.slave.setup_experiment(start_time, stop_time)?;
        self.state = State::InitializationMode;
        Ok(())
    }

    /// To Step Mode (no event mode).
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.slave.exit_initialization_mode()?;
        self.state = State::StepMode;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<()> {
        self.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<()> {
        self.state = State::Instantiated;
        self.slave.reset();
        Ok(())
    }

    /// None while fixed parameters may be set (before fmi3ExitInitializationMode).
    fn locked(&self) -> Option<&'static str> {
        match self.state {
            State::Instantiated | State::InitializationMode => None,
            s => Some(s.name()),
        }
    }

    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        if !vrs.contains(&TIME_VR) {
            return self.slave.get_real(vrs, out);
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            if *vr == TIME_VR {
                *o = self.slave.time();
            } else {
                self.slave
                    .get_real(std::slice::from_ref(vr), std::slice::from_mut(o))?;
            }
        }
        Ok(())
    }

    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.slave.get_integer(vrs, out)
    }

    #[inline]
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        // The rig's set of inputs (time is no input, so the batch refuses it too).
        const _: () = assert!(TIME_VR.wrapping_sub(vr::KINGPIN_VR_zeta_1) as usize >= crate::model::NZETA);
        if self.slave.set_input_batch(vrs, values) {
            return Ok(());
        }
        if vrs.contains(&TIME_VR) {
            return Err(Error::new(format!(
                "value reference {TIME_VR} is time, the independent variable: it cannot be set"
            )));
        }
        let locked = self.locked();
        self.slave.set_real(vrs, values, locked)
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

    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        let locked = self.locked();
        self.slave.set_integer(vrs, values, locked)
    }

    /// fmi3DoStep. FMI 3.0 §2.3.2 (stopTime): "If the environment tries to compute past
    /// stopTime, the FMU has to return fmi3Error" (up to the communication-point tolerance).
    pub fn do_step(&mut self, t_c: f64, h: f64) -> Result<Status> {
        if let Some(stop) = self.slave.stop_time() {
            let end = t_c + h;
            if end > stop + time_tolerance(stop) {
                return Err(Error::new(format!(
                    "the step from {t_c} over h = {h} s ends at {end}, past stopTime = {stop}"
                )));
            }
        }
        self.slave.do_step(t_c, h)
    }

    pub fn time(&self) -> f64 {
        self.slave.time()
    }

    pub fn snapshot(&self, into: Option<&mut Snapshot>) -> Option<Snapshot> {
        self.slave.snapshot(self.state.bit(), into)
    }

    /// fmi3SetFMUState (allowed in every state, also after an error, in Terminated).
    pub fn restore(&mut self, s: &Snapshot) -> Result<()> {
        let state = State::from_bit(s.state).ok_or_else(|| {
            Error::new(format!(
                "FMU state has the state code {} of another FMI edition",
                s.state
            ))
        })?;
        self.slave.restore(s)?;
        self.state = state;
        Ok(())
    }
}
