//! The FMI 3.0 Co-Simulation adapter (no event mode): the C ABI ([`exports`]), the state
//! machine of FMI 3.0 §2.3/§4.2 ([`state_machine`]) and the names in messages
//! ([`instance::FMI3`]). Everything else is the version-neutral slave (`crate::fmi::slave`),
//! shared with `fmi2/`.

#[allow(unsafe_code)]
pub mod exports;
pub mod instance;
pub mod state_machine;
