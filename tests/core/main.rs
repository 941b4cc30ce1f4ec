//! The numerical core against the paper, independent references and its own invariants: model,
//! spectral, extremes, time-domain integration, realizations, fatigue, RPC III and road readers.
//!
//! One test binary for these modules (each was its own before): one link of the library
//! instead of one per file. The allocation-counting tests stay separate binaries
//! (tests/*_alloc.rs, fmi_memory.rs, fmi_no_alloc.rs): a global allocator counts the whole
//! process.

#[path = "../case_support/mod.rs"]
mod case_support;
#[path = "../close_support/mod.rs"]
mod close_support;
#[path = "../fuzz_support/mod.rs"]
mod fuzz_support;

mod crg_fuzz;
mod crg_reader;
mod extremes;
mod fatigue_spectral;
mod model_paper;
mod moments_reference;
mod params_validation;
mod profile_fuzz;
mod rainflow;
mod realize_errors;
mod realize_reference;
mod realize_seeds;
mod realize_sigma;
mod realize_stream;
mod realize_time_domain;
mod rpc3;
mod sim_exact;
mod sim_nonlinear;
mod sim_sine;
mod spectral;
mod stability;
mod value_references;
