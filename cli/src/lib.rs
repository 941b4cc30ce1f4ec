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
pub mod roads;
pub mod ssv;
pub mod vehicle;

use args::{parse_one_road, parse_seed, parse_speeds, GridArgs, ModelArgs, SnArgs, Speeds, DEFAULT_SEED};
use clap::{Args, Parser, Subcommand};
use commands::analyze::AnalyzeArgs;
use commands::drive::DriveArgs;
use commands::extremes::ExtremesArgs;
use commands::fatigue::FatigueArgs;
use commands::frequencies::FrequenciesArgs;
use commands::realize::RealizeArgs;
use commands::road::RoadCmdArgs;
use commands::simulate::SimulateArgs;
use commands::spectra::SpectraArgs;
use kingpin::road::IsoClass;
use std::ffi::OsString;
use std::path::PathBuf;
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
    Params(ParamsArgs),
    Rainflow(RainflowArgs),
    Fatigue(FatigueArgs),
    Mission(MissionArgs),
    Plot(PlotArgs),
}

/// Rainflow cycles of a load history (ASTM E1049-85) and its damage-equivalent load
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "FILE is a CSV with a header line (one column is counted, F by default) or an RPC \
                  III file (.rsp, .tim, .drv: the channel of that name). Ranges, not amplitudes; the \
                  residue counts as half cycles; DEL = (sum n_i dF_i^k / N_ref)^(1/k). CSV header: \
                  range,mean,count (count 0.5 for a half cycle; with --bins a BxB range-mean \
                  matrix). The summary (cycles, DEL, largest range) goes to stderr."
)]
pub struct RainflowArgs {
    /// The load history
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Column (CSV) or channel (RPC III) to count
    #[arg(long, value_name = "NAME", default_value = kingpin::fatigue::csv::DEFAULT_COLUMN)]
    pub column: String,
    #[command(flatten)]
    pub sn: SnArgs,
    /// Count into a B x B range-mean matrix instead of one row per cycle
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    pub bins: Option<usize>,
    /// Print the cycles as CSV on stdout
    #[arg(long)]
    pub csv: bool,
}

/// Life damage of a mission profile and the rig test duration
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "FILE.toml: life_km, then one [[segment]] per road/speed/load state (road = \"B\", \
                  psd = [S_d0, w] or profile = \"FILE\", a measured profile; speed in m/s; share of life_km, the shares summing to 1; \
                  optional vehicle = \"FILE.toml\"), and an optional [rig] table (segment, 1-based; \
                  scale s, damage ~ s^k). Dirlik damage adds over the segments (Miner). CSV header: \
                  segment,road,v,vehicle,hours,DEL_dirlik,damage_share, and with --time-domain \
                  DEL_rainflow,damage_share_rainflow,rainflow_seconds. The life DEL and the rig hours \
                  go to stderr; --summary-csv FILE writes life_km,DEL_life,rig_segment,rig_hours \
                  (with --time-domain also DEL_life_rainflow,rig_hours_rainflow)."
)]
pub struct MissionArgs {
    /// The mission profile (TOML)
    #[arg(value_name = "FILE.toml")]
    pub file: PathBuf,
    #[command(flatten)]
    pub sn: SnArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Print CSV instead of the text table
    #[arg(long)]
    pub csv: bool,
    /// Write the one-row summary (life_km,DEL_life,rig_segment,rig_hours) to FILE
    #[arg(long = "summary-csv", value_name = "FILE")]
    pub summary_csv: Option<PathBuf>,
    /// Also count F by rainflow in the time domain: a seeded realization of each generated
    /// road (--td-duration long), a measured profile driven through the model at 1 kHz
    #[arg(long = "time-domain")]
    pub time_domain: bool,
    /// Length of each generated road's realization for --time-domain in s
    #[arg(
        long = "td-duration",
        value_name = "S",
        default_value_t = 3600.0,
        allow_negative_numbers = true,
        requires = "time_domain"
    )]
    pub td_duration: f64,
    /// The length of --td-duration in hours (the flag before durations were all in seconds)
    #[arg(
        long = "td-hours",
        value_name = "H",
        hide = true,
        allow_negative_numbers = true,
        requires = "time_domain",
        conflicts_with = "td_duration"
    )]
    pub td_hours: Option<f64>,
    /// Seed of the realizations for --time-domain (segment n uses N + n - 1)
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SEED, value_parser = parse_seed, allow_negative_numbers = true, requires = "time_domain")]
    pub seed: u64,
}

/// Prints the complete parameter set as a TOML vehicle file, or writes it as SSP 1.0
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "The TOML has one key per paper symbol with the FMU's parameter names (m_S, m_T, I_S, \
                  I_T, m_11 .. L_56, v, g), each with its unit and meaning in a comment, and the road \
                  and band keys (S_d0, Omega_0, w, L_min, L_max, l_op, f_max) in the [road] table. \
                  Edit it, keep only the keys you change, and pass it to any command with --vehicle."
)]
pub struct ParamsArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Write an SSP 1.0 parameter-values file (ssv:ParameterSet, the FMU's names and units)
    /// instead of printing TOML
    #[arg(long, value_name = "OUT.ssv")]
    pub ssv: Option<PathBuf>,
}

/// Writes Figs. 7-14 of the paper and the damage Figs. 15-16 as PNG and SVG files
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "Files (each NAME.png and NAME.svg): fig07_iso_classes (S_d of the ISO 8608 classes, log-log), \
                  fig08_footprint (|H_op|^2), fig09_S_df, fig10_H_F (|H_F|), fig11_S_F (for each speed, \
                  against f in Hz), fig12_3sigma_speed (3 sigma_F against v, roads B, C, D and --road), \
                  fig13_F_t (the first 5 s of the realization of --seed), fig14_3sigma_check (3 sigma_F: \
                  spectral against that realization), fig15_rainflow_matrix (rainflow range-mean matrix of \
                  the whole period of that realization at the first speed, 32x32 cells coloured by cycle count, \
                  log scale), fig16_mission_damage (only with --mission: the damage share of each segment, \
                  Dirlik at --k, as kingpin mission). The font is embedded; nothing is read from \
                  the system. Each file is written as NAME.partial and renamed when all are complete."
)]
pub struct PlotArgs {
    /// Directory to write the figures into (created if missing; its parent must exist)
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    #[command(flatten)]
    pub model: ModelArgs,
    /// ISO 8608 road class A..H of Figs. 9, 11, 13 and 14
    #[arg(long, value_name = "CLASS", default_value = "C", value_parser = parse_one_road)]
    pub road: IsoClass,
    /// Speeds in m/s, comma-separated (at most 10)
    #[arg(long, alias = "speed", value_name = "V,...", default_value = "5,10,15,20,25", value_parser = parse_speeds, allow_negative_numbers = true)]
    pub speeds: Speeds,
    /// Seed of the realization of Figs. 13-14
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SEED, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
    /// Figure size in pixels, WIDTHxHEIGHT (600x400 .. 4000x4000)
    #[arg(long, value_name = "WxH", default_value = "1000x700", value_parser = parse_size, allow_negative_numbers = true)]
    pub size: (u32, u32),
    /// Mission profile (as kingpin mission) whose damage shares Fig. 16 shows; without it Fig. 16
    /// is not written
    #[arg(long, value_name = "FILE")]
    pub mission: Option<PathBuf>,
    /// Slope k of the S-N line N dF^k = C for Fig. 16 (with --mission)
    #[arg(long, value_name = "K", default_value_t = kingpin::fatigue::DEFAULT_K, allow_negative_numbers = true, requires = "mission")]
    pub k: f64,
    /// Cycles N_ref of the life DEL in Fig. 16's title (with --mission)
    #[arg(long = "n-ref", value_name = "N", default_value_t = kingpin::fatigue::DEFAULT_N_REF, allow_negative_numbers = true, requires = "mission")]
    pub n_ref: f64,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || {
        format!(
            "{s:?} is not WIDTHxHEIGHT in pixels between {}x{} and {max}x{max}",
            plot::MIN_SIZE.0,
            plot::MIN_SIZE.1,
            max = plot::MAX_SIZE
        )
    };
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if w < plot::MIN_SIZE.0 || h < plot::MIN_SIZE.1 || w > plot::MAX_SIZE || h > plot::MAX_SIZE {
        return Err(bad());
    }
    Ok((w, h))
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
            Command::Params(_) => "params",
            Command::Rainflow(_) => "rainflow",
            Command::Fatigue(_) => "fatigue",
            Command::Mission(_) => "mission",
            Command::Plot(_) => "plot",
        }
    }
}
