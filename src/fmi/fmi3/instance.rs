//! FMI 3.0's own part of a Co-Simulation instance: the [`Standard`] rules and names (§2.3.1:
//! every error moves to Terminated), the independent variable `time` and the stop-time rule.
//! Everything else is the shared [`adapter::instance::Instance`]. Safe code; `exports.rs`
//! converts pointers.

use super::state_machine::State;
use crate::fmi::adapter::{self, Standard};
use crate::fmi::fmi3::{type_name, TIME_VR};
use crate::fmi::slave::{time_tolerance, Edition, Error, Log, LogSink, Result, Status};
use crate::fmi::vr;

/// FMI 3's names for what the slave's messages mention. No input derivatives: FMI 3.0 has no
/// call to set them, so the inputs are held constant over a step.
pub const FMI3: Edition = Edition {
    exit_initialization_mode: "fmi3ExitInitializationMode",
    type_name,
    input_derivatives: false,
};

/// FMI 3.0 Co-Simulation without event mode.
pub struct Fmi3;

impl Standard for Fmi3 {
    type State = State;
    const NAMES: &'static Edition = &FMI3;
    const NEW_LOG: fn(Box<dyn LogSink>, bool) -> Log = Log::strict;
    const INSTANTIATED: State = State::Instantiated;
    const INITIALIZATION_MODE: State = State::InitializationMode;
    /// No event mode: ExitInitializationMode goes to Step Mode.
    const AFTER_INITIALIZATION: State = State::StepMode;
    const TERMINATED: State = State::Terminated;
    const AFTER_ERROR: Option<State> = Some(State::Terminated);
    /// Every error moves to Terminated already.
    const AFTER_FAILURE: Option<State> = None;
    const AFTER_PANIC: State = State::Terminated;
    const AFTER_PANIC_TEXT: &'static str =
        "the instance is Terminated (fmi3Reset or fmi3SetFMUState to continue)";
    const FMU_STATE: &'static str = "FMUState";
    const SERIALIZED_SIZE_FUNCTION: &'static str = "fmi3SerializedFMUStateSize";
}

pub type Instance = adapter::instance::Instance<Fmi3>;

impl Instance {
    /// fmi3EnterInitializationMode: the experiment (FMI 2's fmi2SetupExperiment) and the mode.
    pub fn enter_initialization_mode(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        self.slave.setup_experiment(start_time, stop_time)?;
        self.set_state(State::InitializationMode);
        Ok(())
    }

    /// Get of Float64 values, `time` (VR 0) among them.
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
        self.set_real_unbatched(vrs, values)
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
}
