//! The `kingpin` command line on clap (derive): one definition gives the parser, the `--help`
//! text and (through `tests/cli/readme_cli.rs`) the README's command-line block.
//!
//! Every error, from clap or from our own validation, goes to stderr and exits with status 2;
//! `--help` and `--version` go to stdout with status 0.
#![allow(non_snake_case)]

pub mod args;
pub mod commands;
pub mod messages;
pub mod mission;
pub mod numbers;
pub mod output;
pub mod plot;
pub mod progress;
pub mod rig;
pub mod roads;
pub mod ssv;
pub mod vehicle;

use clap::{Parser, Subcommand};
use commands::analyze::AnalyzeArgs;
use commands::compress::CompressArgs;
use commands::drive::DriveArgs;
use commands::extremes::ExtremesArgs;
use commands::fatigue::FatigueArgs;
use commands::frequencies::FrequenciesArgs;
use commands::frf::FrfArgs;
use commands::iterate::IterateArgs;
use commands::mission::MissionArgs;
use commands::noise::NoiseArgs;
use commands::params::ParamsArgs;
use commands::plot::PlotArgs;
use commands::rainflow::RainflowArgs;
use commands::realize::RealizeArgs;
use commands::rig::RigArgs;
use commands::road::RoadCmdArgs;
use commands::simulate::SimulateArgs;
use commands::spectra::SpectraArgs;
use std::ffi::OsString;
use std::process::ExitCode;

/// Exit status of every usage or input error (clap's own usage errors use it too).
pub const EXIT_USAGE: u8 = 2;

#[derive(Debug, Parser)]
#[command(
    name = "kingpin",
    version,
    about = "Dynamic kingpin (fifth-wheel) force of a tractor-semitrailer on a random road: \
             the 9-DOF model, spectral analysis and drive files of the paper",
    after_help = "Units are SI (m, s, kg, N; speeds in m/s, frequencies in Hz; every duration and \
                  time step in s). --speed and --speeds are one flag: a command that takes a list \
                  takes either, a command that takes one speed takes either with one value. \
                  --seed is 1 where it is not given, as the FMU's seed. Errors are one line on \
                  stderr, `kingpin <COMMAND>: <what>: <why>`, with exit status 2. Run `kingpin \
                  <COMMAND> --help` for the flags of a command; the conventions are in docs/cli.md.",
    subcommand_required = true,
    term_width = 100,
    max_term_width = 100
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    Frequencies(FrequenciesArgs),
    Analyze(AnalyzeArgs),
    Spectra(SpectraArgs),
    Extremes(ExtremesArgs),
    Realize(RealizeArgs),
    Road(RoadCmdArgs),
    Drive(DriveArgs),
    Simulate(SimulateArgs),
    Rig(RigArgs),
    Params(ParamsArgs),
    Rainflow(RainflowArgs),
    Fatigue(FatigueArgs),
    Mission(MissionArgs),
    Plot(PlotArgs),
    Noise(NoiseArgs),
    Frf(FrfArgs),
    Iterate(IterateArgs),
    Compress(CompressArgs),
}

/// Parses `args` (program name first), runs the command, prints its output; the exit status.
/// Every error is one line on stderr, `kingpin <command>: <what>: <why>` (messages.rs).
pub fn main_with<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let args: Vec<OsString> = args.into_iter().map(Into::into).collect();
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version print to stdout with status 0.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            let command = messages::command_of(&args);
            eprintln!("{}", messages::clap_error_line(&e, command.as_deref()));
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let name = cli.command.name();
    match commands::run(&cli.command) {
        Ok(text) => {
            // A closed pipe (`| head`) ends the output quietly, not in a panic.
            use std::io::Write;
            let _ = std::io::stdout().lock().write_all(text.as_bytes());
            ExitCode::SUCCESS
        }
        Err(msg) => {
            eprintln!("{}", messages::error_line(name, &msg));
            ExitCode::from(EXIT_USAGE)
        }
    }
}

impl Command {
    /// The command's name on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            Command::Frequencies(_) => "frequencies",
            Command::Analyze(_) => "analyze",
            Command::Spectra(_) => "spectra",
            Command::Extremes(_) => "extremes",
            Command::Realize(_) => "realize",
            Command::Road(_) => "road",
            Command::Drive(_) => "drive",
            Command::Simulate(_) => "simulate",
            Command::Rig(_) => "rig",
            Command::Params(_) => "params",
            Command::Rainflow(_) => "rainflow",
            Command::Fatigue(_) => "fatigue",
            Command::Mission(_) => "mission",
            Command::Plot(_) => "plot",
            Command::Noise(_) => "noise",
            Command::Frf(_) => "frf",
            Command::Iterate(_) => "iterate",
            Command::Compress(_) => "compress",
        }
    }
}
