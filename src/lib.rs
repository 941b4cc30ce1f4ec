//! Tractor-semitrailer kingpin load: the 9-DOF pitch-plane model of the paper
//! "Application of Modelling and Simulation in Durability Tests of Vehicles and Their
//! Components", its spectral analysis, and an FMI 2.0 Co-Simulation edge.
//!
//! The numerical core (`model`, `road`, `spectral`) is safe Rust; `unsafe` lives only in the
//! FMI edge, where every unsafe operation sits in its own `unsafe` block (also inside an
//! `unsafe fn`) with a `SAFETY` comment that names what makes it sound (the importer's
//! contract: `fmi::adapter::ffi`).
#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod compress;
pub mod drive;
pub mod fatigue;
pub mod fmi;
pub mod io;
pub mod model;
pub mod poster_rig;
pub mod prepared;
pub mod realize;
pub mod rig;
pub mod road;
pub mod sim;
pub mod spectral;

/// The complex number type of the whole crate (transmittances, line spectra, modal forms).
pub type C64 = num_complex::Complex<f64>;
