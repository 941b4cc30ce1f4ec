//! The subcommands, one module each: its flags (the `Args` struct clap reads), the function
//! that computes its result as typed rows (for the CLI and for other callers, such as a
//! Python binding, that parse the same flags), and the text it prints. Each command returns
//! its stdout text, or the message of an error (which names the flag or parameter) for stderr.
//!
//! The flag groups that several commands share are in [`crate::args`].

pub mod analyze;
pub mod compress;
pub mod drive;
pub mod extremes;
pub mod fatigue;
pub mod frequencies;
pub mod frf;
pub mod iterate;
pub mod mission;
pub mod noise;
pub mod params;
pub mod plot;
pub mod rainflow;
pub mod realize;
pub mod rig;
pub mod road;
pub mod simulate;
pub mod spectra;

use crate::Command;

/// Runs `cmd`: its stdout text, or the error message for stderr.
pub fn run(cmd: &Command) -> Result<String, String> {
    match cmd {
        Command::Frequencies(a) => frequencies::frequencies(a),
        Command::Analyze(a) => analyze::analyze(a),
        Command::Spectra(a) => spectra::spectra(a),
        Command::Extremes(a) => extremes::extremes(a),
        Command::Realize(a) => realize::realize(a),
        Command::Road(a) => road::road(a),
        Command::Drive(a) => drive::drive(a),
        Command::Simulate(a) => simulate::simulate(a),
        Command::Rig(a) => rig::rig(a),
        Command::Params(a) => params::params(a),
        Command::Rainflow(a) => rainflow::rainflow(a),
        Command::Fatigue(a) => fatigue::fatigue(a),
        Command::Mission(a) => mission::mission(a),
        Command::Plot(a) => plot::plot(a),
        Command::Noise(a) => noise::noise(a),
        Command::Frf(a) => frf::frf(a),
        Command::Iterate(a) => iterate::iterate(a),
        Command::Compress(a) => compress::compress(a),
    }
}
