//! The FMI edge: the only module with `unsafe` code.
//!
//! Layers: importer → an edition adapter ([`fmi2`], [`fmi3`]: C ABI with pointer checks, the
//! standard's state machine and function names, over the instance, panic guard and FMU-state
//! handling they share in [`adapter`]) → [`slave::Slave`] (version-neutral,
//! safe: parameters, inputs, the prepared model, calculated values, snapshot, logging) →
//! [`engine::Engine`] ([`crate::sim::Simulator`] or [`crate::realize::Playback`]) and
//! [`crate::spectral`] (calculated parameters). [`variables`] reads the one variable table,
//! compiled in as static data ([`table_gen`], with the GUID); [`vr`] holds its value references
//! as Rust constants.
//!
//! Those two files are written by `fmu-gen` (workspace member `tools/`, package kingpin-tools),
//! which also writes both `modelDescription.xml` files (FMI 2.0 and 3.0), `include/kingpin_fmu.h`
//! and the documentation from the same table; the library does not depend on it.

pub mod adapter;
pub mod engine;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod model_description;
pub mod own;
pub mod slave;
// Generated (fmu-gen): kept exactly as written so the drift test can compare it.
#[rustfmt::skip]
pub mod table_gen;
pub mod variable;
pub mod variables;
pub mod vr;
