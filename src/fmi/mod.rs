//! The FMI 2.0 Co-Simulation edge: the only module with `unsafe` code.
//!
//! Call flow: importer → `exports` (C ABI: pointer checks, panic guard, state check) →
//! [`instance::Instance`] (safe: parameters, inputs, state machine, logging) →
//! [`crate::sim::Simulator`] (time-domain integration) and [`crate::spectral`] (calculated
//! parameters). [`variables`] reads the one variable table, compiled in as static data
//! ([`table_gen`], with the GUID); [`vr`] holds its value references as Rust constants.
//!
//! Those two files are written by `fmu-gen` (workspace member `tools/`, package kingpin-tools),
//! which also writes `modelDescription.xml`, `include/kingpin_fmu.h` and the documentation
//! from the same table; the library does not depend on it.

pub mod engine;
#[allow(unsafe_code)]
pub mod exports;
pub mod fmu_state;
pub mod instance;
pub mod model_description;
pub mod state_machine;
// Generated (fmu-gen): kept exactly as written so the drift test can compare it.
#[rustfmt::skip]
pub mod table_gen;
pub mod variable;
pub mod variables;
pub mod vr;
