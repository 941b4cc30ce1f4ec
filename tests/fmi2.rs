//! Robustness of the FMI 2.0 edge, driven through the exported C functions:
//! the state machine, bad input, FMU state, threads, panics and a state-machine fuzzer.
//! What each part shows, and the long runs under AddressSanitizer and valgrind, are described
//! in docs/robustness.md.

#[path = "close_support/mod.rs"]
mod close_support;
#[path = "fmi_threads/mod.rs"]
mod fmi_threads;
#[path = "fmu_harness/mod.rs"]
mod fmu_harness;
#[path = "fuzz_support/mod.rs"]
mod fuzz_support;

#[path = "fmi2/bad_input.rs"]
mod bad_input;
#[path = "fmi2/fuzz.rs"]
mod fuzz;
#[path = "fmi2/inputs.rs"]
mod inputs;
#[path = "fmi2/panic.rs"]
mod panic;
#[path = "fmi2/state_restore.rs"]
mod state_restore;
#[path = "fmi2/state_table.rs"]
mod state_table;
#[path = "fmi2/threads.rs"]
mod threads;
