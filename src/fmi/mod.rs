//! The FMI edge: the only module with `unsafe` code.
//!
//! Layers: importer → an edition adapter ([`fmi2`]: C ABI with pointer checks, panic guard,
//! the standard's state machine and function names) → [`slave::Slave`] (version-neutral, safe:
//! parameters, inputs, the prepared model, calculated values, snapshot, logging) →
//! [`engine::Engine`] ([`crate::sim::Simulator`] or [`crate::realize::Playback`]) and
//! [`crate::spectral`] (calculated parameters). [`variables`] is the one table all of it,
//! `modelDescription.xml` ([`model_description`]), the C header ([`vr`]) and the documentation
//! ([`doc_html`]) derive from.

pub mod codegen;
pub mod doc_html;
pub mod engine;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod model_description;
pub mod model_description3;
pub mod slave;
// Generated (fmu-gen): kept exactly as written so the drift test can compare it.
#[rustfmt::skip]
pub mod table_gen;
pub mod variables;
pub mod vr;

/// The FMI 2 paths of before the edition split (`kingpin::fmi::exports::fmi2DoStep`, ...).
pub use fmi2::{exports, instance, state_machine};
