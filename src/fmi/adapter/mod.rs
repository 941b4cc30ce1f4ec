//! What the edition adapters (`fmi2/`, `fmi3/`) share: the instance around the slave with its
//! state, FMU-state handles and test hooks ([`instance`]), the panic guard and the C-side
//! conversions ([`ffi`]), the FMU-state functions ([`fmu_states`]) and the state-machine
//! machinery ([`states`]). An edition supplies its C signatures, its [`states::EditionState`]
//! table with the masks of its standard, and a [`Standard`]: the few rules and names in which
//! the editions differ.

#[allow(unsafe_code)]
pub mod ffi;
#[allow(unsafe_code)]
pub mod fmu_states;
pub mod instance;
pub mod states;

use crate::fmi::slave::{Edition, Log, LogSink};
use states::EditionState;

/// One FMI edition as the shared adapter code sees it (implemented by a marker type).
pub trait Standard: 'static {
    type State: EditionState;
    /// The names in the slave's messages.
    const NAMES: &'static Edition;
    /// The log of a new instance (the editions differ in when warnings are on).
    const NEW_LOG: fn(Box<dyn LogSink>, bool) -> Log;

    const INSTANTIATED: Self::State;
    const INITIALIZATION_MODE: Self::State;
    /// Where ExitInitializationMode leads: Co-Simulation's step state (FMI 2 StepComplete,
    /// FMI 3 StepMode); a Model Exchange edition's Event Mode.
    const AFTER_INITIALIZATION: Self::State;
    const TERMINATED: Self::State;
    /// Where a refused call leaves the instance: unchanged (`None`) or in this state.
    const AFTER_ERROR: Option<Self::State>;
    /// Where a failed slave (`Error::failed`, after a restore cut short) leaves the instance
    /// when the edition does not move there after every error anyway.
    const AFTER_FAILURE: Option<Self::State>;
    /// Where a caught panic leaves the instance, and the end of its message.
    const AFTER_PANIC: Self::State;
    const AFTER_PANIC_TEXT: &'static str;

    /// The standard's spelling of an FMU state ("FMUstate" / "FMUState").
    const FMU_STATE: &'static str;
    /// The function that tells a serialized FMU state's size.
    const SERIALIZED_SIZE_FUNCTION: &'static str;
}
