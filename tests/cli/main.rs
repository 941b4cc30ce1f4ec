//! The `kingpin` command line, run as a process: every subcommand's output, files and errors,
//! and the generated --help reference of docs/cli.md.
//!
//! One test binary for these modules (each was its own before): one link of the library
//! instead of one per file. The allocation-counting tests stay separate binaries
//! (tests/*_alloc.rs, fmi_memory.rs, fmi_no_alloc.rs): a global allocator counts the whole
//! process.

#[path = "../case_support/mod.rs"]
mod case_support;
#[path = "../cli_support/mod.rs"]
mod cli_support;
#[path = "../close_support/mod.rs"]
mod close_support;
#[path = "../road_support/mod.rs"]
mod road_support;

mod cli;
mod cli_parser;
mod cli_reference;
mod conventions;
mod drive_profile;
mod fatigue_cli;
mod mission_cli;
mod psd_cli;
mod realize_cli;
mod road_profile;
mod simulate_cli;
mod stability_cli;
mod vehicle_cli;
