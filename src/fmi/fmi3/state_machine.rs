//! The FMI 3.0 Co-Simulation state machine (FMI 3.0 §2.3 "State Machine and Semantics" and
//! §4.2 "State Machine for Co-Simulation"): each state is one bit, each function has the mask
//! of the states the standard's "Allowed Function Calls" lists name it in.
//!
//! The bits are disjoint from FMI 2's (`fmi2::state_machine`), so a serialized FMU state of one
//! edition is refused by the other. This FMU has no event mode, no clocks, no structural
//! parameters and no intermediate update: it enters only Instantiated, InitializationMode,
//! StepMode and Terminated; the other states are named so that the masks read like the
//! standard. Per §2.3.1 ("If any function called in super state FMU State Settable returns
//! fmi3Error, the FMU enters state Terminated"), every error moves to Terminated.

use crate::fmi::adapter::states::edition_states;

edition_states! {
    /// One state of the instance; the discriminant is its bit.
    pub enum State {
        Instantiated = 1 << 16,
        InitializationMode = 1 << 17,
        StepMode = 1 << 18,
        Terminated = 1 << 19,
        /// Never entered (no structural parameters).
        ConfigurationMode = 1 << 20,
        /// Never entered (no structural parameters).
        ReconfigurationMode = 1 << 21,
        /// Never entered (hasEventMode = false).
        EventMode = 1 << 22,
        /// Never entered (providesIntermediateUpdate = false).
        IntermediateUpdateMode = 1 << 23,
    }
}

/// Allowed-state masks, one per function.
pub mod mask {
    use super::State::{self, *};
    /// Super state "FMU State Settable": every state of an instance (SetDebugLogging, Reset,
    /// FreeInstance and the FMU-state functions).
    pub const ANY: u32 = State::mask(&[
        Instantiated,
        InitializationMode,
        StepMode,
        Terminated,
        ConfigurationMode,
        ReconfigurationMode,
        EventMode,
        IntermediateUpdateMode,
    ]);
    pub const SET_DEBUG_LOGGING: u32 = ANY;
    pub const RESET: u32 = ANY;
    pub const FMU_STATE: u32 = ANY;
    pub const ENTER_INITIALIZATION_MODE: u32 = State::mask(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u32 = State::mask(&[InitializationMode]);
    /// Super state "Initialized" (its CS states, as the Reference-FMUs mask).
    pub const TERMINATE: u32 = State::mask(&[StepMode, EventMode, ReconfigurationMode]);
    /// Get{VariableType}: Instantiated, Initialization, Event, Step, Intermediate Update,
    /// Terminated.
    pub const GET: u32 = State::mask(&[
        Instantiated,
        InitializationMode,
        EventMode,
        StepMode,
        IntermediateUpdateMode,
        Terminated,
    ]);
    /// Set{VariableType}: Instantiated, Initialization, Configuration, Reconfiguration, Event,
    /// Step, Intermediate Update (not Terminated).
    pub const SET: u32 = State::mask(&[
        Instantiated,
        InitializationMode,
        ConfigurationMode,
        ReconfigurationMode,
        EventMode,
        StepMode,
        IntermediateUpdateMode,
    ]);
    /// GetNumberOfVariableDependencies, GetVariableDependencies: the states of Get.
    pub const VARIABLE_DEPENDENCIES: u32 = GET;
    pub const DIRECTIONAL_DERIVATIVE: u32 =
        State::mask(&[InitializationMode, EventMode, StepMode, Terminated]);
    pub const ENTER_CONFIGURATION_MODE: u32 = State::mask(&[Instantiated, StepMode, EventMode]);
    pub const EXIT_CONFIGURATION_MODE: u32 = State::mask(&[ConfigurationMode, ReconfigurationMode]);
    pub const ENTER_EVENT_MODE: u32 = State::mask(&[StepMode]);
    pub const ENTER_STEP_MODE: u32 = State::mask(&[EventMode]);
    pub const DISCRETE_STATES: u32 = State::mask(&[EventMode]);
    /// Clocks, intervals and shifts (Initialization and Event Mode; this FMU has no clocks).
    pub const CLOCKS: u32 = State::mask(&[InitializationMode, EventMode]);
    pub const GET_OUTPUT_DERIVATIVES: u32 = State::mask(&[StepMode, IntermediateUpdateMode, Terminated]);
    pub const DO_STEP: u32 = State::mask(&[StepMode]);
}
