//! The FMI 3.0 Co-Simulation edge, driven through its exported C functions: the
//! state machine of the standard, equality with FMI 2 in every road source and mode, the error
//! of FMI 3's held inputs, bad input, FMU state, panics and threads.

#[path = "close_support/mod.rs"]
mod close_support;
#[path = "fmi_threads/mod.rs"]
mod fmi_threads;
#[path = "fmu_harness/mod.rs"]
mod fmu_harness;
#[path = "fuzz_support/mod.rs"]
mod fuzz_support;

#[path = "fmi3/calls.rs"]
mod calls;
#[path = "fmi3/equivalence.rs"]
mod equivalence;
#[path = "fmi3/fuzz.rs"]
mod fuzz;
#[path = "fmi3/fuzz_calls.rs"]
mod fuzz_calls;
#[path = "fmi3/fuzz_fmu_state.rs"]
mod fuzz_fmu_state;
#[path = "fmi3/panic.rs"]
mod panic;
#[path = "fmi3/robust.rs"]
mod robust;
#[path = "fmi3/state_restore.rs"]
mod state_restore;
#[path = "fmi3/state_table.rs"]
mod state_table;
#[path = "fmi3/threads.rs"]
mod threads;
