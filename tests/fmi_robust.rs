//! Robustness of the FMI 2.0 edge, driven through the exported C functions (issue 5):
//! the state machine, bad input, FMU state, threads, panics and a state-machine fuzzer.
//! What each part shows, and the long runs under AddressSanitizer and valgrind, are described
//! in docs/robustness.md.

#[path = "fmi_threads/mod.rs"]
mod fmi_threads;
#[path = "fmu_harness/mod.rs"]
mod fmu_harness;
#[path = "fuzz_support/mod.rs"]
mod fuzz_support;

#[path = "fmi_robust/bad_input.rs"]
mod bad_input;
#[path = "fmi_robust/fuzz.rs"]
mod fuzz;
#[path = "fmi_robust/inputs.rs"]
mod inputs;
#[path = "fmi_robust/panic.rs"]
mod panic;
#[path = "fmi_robust/state_restore.rs"]
mod state_restore;
#[path = "fmi_robust/state_table.rs"]
mod state_table;
#[path = "fmi_robust/threads.rs"]
mod threads;
