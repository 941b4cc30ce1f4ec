//! The FMI 2.0 Co-Simulation adapter: the C ABI ([`exports`]), the state machine of §4.2.4
//! ([`state_machine`]) and the names in messages ([`instance::FMI2`]). Everything else is the
//! version-neutral slave (`crate::fmi::slave`).

#[allow(unsafe_code)]
pub mod exports;
pub mod instance;
pub mod state_machine;
