//! The FMI 2.0 Co-Simulation adapter: the C ABI ([`exports`]), the state machine of §4.2.4
//! ([`state_machine`]) and its rules and names in messages ([`instance::Fmi2`],
//! [`instance::FMI2`]). The instance, guard and FMU-state handling are shared with FMI 3
//! (`crate::fmi::adapter`); everything else is the version-neutral slave (`crate::fmi::slave`).

#[allow(unsafe_code)]
pub mod exports;
pub mod instance;
pub mod state_machine;
