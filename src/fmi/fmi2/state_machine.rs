//! The FMI 2.0 Co-Simulation state machine (§4.2.4) as the Reference-FMUs implement it: each
//! state is one bit, each function has the mask of the states it may be called in.

use crate::fmi::adapter::states::edition_states;

edition_states! {
    /// One state of the slave; the discriminant is its bit.
    pub enum State {
        StartAndEnd = 1 << 0,
        Instantiated = 1 << 1,
        InitializationMode = 1 << 2,
        StepComplete = 1 << 3,
        /// Never entered: fmi2DoStep always completes synchronously.
        StepInProgress = 1 << 4,
        StepFailed = 1 << 5,
        StepCanceled = 1 << 6,
        Terminated = 1 << 7,
        Error = 1 << 8,
        Fatal = 1 << 9,
    }
}

/// Allowed-state masks, one per function (FMI 2.0 §4.2.4, Reference-FMUs `fmi2Functions.c`).
pub mod mask {
    use super::State::{self, *};
    pub const ANY_INSTANCE: u32 = State::mask(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepInProgress,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const SET_DEBUG_LOGGING: u32 = ANY_INSTANCE;
    /// Every instance state but StepInProgress (fmi2DoStep never returns pending).
    pub const FREE_INSTANCE: u32 = ANY_INSTANCE & !(StepInProgress as u32);
    pub const SETUP_EXPERIMENT: u32 = State::mask(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: u32 = State::mask(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u32 = State::mask(&[InitializationMode]);
    pub const TERMINATE: u32 = State::mask(&[StepComplete, StepFailed]);
    pub const RESET: u32 = FREE_INSTANCE;
    /// The getters: every state of FreeInstance's set once initialization has begun.
    pub const GET: u32 = FREE_INSTANCE & !(Instantiated as u32);
    pub const SET_REAL: u32 = State::mask(&[Instantiated, InitializationMode, StepComplete]);
    pub const SET_INTEGER: u32 = SET_REAL;
    pub const SET_OTHER: u32 = SET_INTEGER;
    pub const FMU_STATE: u32 = FREE_INSTANCE;
    pub const GET_DIRECTIONAL_DERIVATIVE: u32 = GET;
    pub const SET_REAL_INPUT_DERIVATIVES: u32 = SET_REAL;
    pub const GET_REAL_OUTPUT_DERIVATIVES: u32 = GET & !(InitializationMode as u32);
    pub const DO_STEP: u32 = State::mask(&[StepComplete]);
    pub const CANCEL_STEP: u32 = State::mask(&[StepInProgress]);
    pub const GET_STATUS: u32 = State::mask(&[StepComplete, StepInProgress, StepFailed, Terminated]);
}
