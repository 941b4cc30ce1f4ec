//! The FMI 2.0 Co-Simulation state machine (§4.2.4) as the Reference-FMUs implement it: each
//! state is one bit, each function has the mask of the states it may be called in.

/// One state of the slave; the discriminant is its bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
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

impl State {
    pub fn name(self) -> &'static str {
        match self {
            State::StartAndEnd => "StartAndEnd",
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepInProgress => "StepInProgress",
            State::StepFailed => "StepFailed",
            State::StepCanceled => "StepCanceled",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }
    pub fn bit(self) -> u32 {
        self as u32
    }
    pub fn from_bit(bit: u32) -> Option<State> {
        ALL.iter().copied().find(|s| s.bit() == bit)
    }
}

const ALL: [State; 10] = [
    State::StartAndEnd,
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::Fatal,
];

/// Names of the states in a mask, for messages.
pub fn describe(mask: u32) -> String {
    ALL.iter()
        .filter(|s| mask & s.bit() != 0)
        .map(|s| s.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Allowed-state masks, one per function (FMI 2.0 §4.2.4, Reference-FMUs `fmi2Functions.c`).
pub mod mask {
    use super::State::*;
    const fn m(states: &[super::State]) -> u32 {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i] as u32;
            i += 1;
        }
        bits
    }
    pub const ANY_INSTANCE: u32 = m(&[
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
    pub const FREE_INSTANCE: u32 = m(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const SETUP_EXPERIMENT: u32 = m(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: u32 = m(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u32 = m(&[InitializationMode]);
    pub const TERMINATE: u32 = m(&[StepComplete, StepFailed]);
    pub const RESET: u32 = FREE_INSTANCE;
    pub const GET: u32 = m(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const SET_REAL: u32 = m(&[Instantiated, InitializationMode, StepComplete]);
    pub const SET_INTEGER: u32 = m(&[Instantiated, InitializationMode, StepComplete]);
    pub const SET_OTHER: u32 = SET_INTEGER;
    pub const FMU_STATE: u32 = FREE_INSTANCE;
    pub const GET_DIRECTIONAL_DERIVATIVE: u32 = GET;
    pub const SET_REAL_INPUT_DERIVATIVES: u32 = m(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_REAL_OUTPUT_DERIVATIVES: u32 =
        m(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const DO_STEP: u32 = m(&[StepComplete]);
    pub const CANCEL_STEP: u32 = m(&[StepInProgress]);
    pub const GET_STATUS: u32 = m(&[StepComplete, StepInProgress, StepFailed, Terminated]);
}
