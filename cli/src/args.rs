//! The flag groups that several commands share (the parameter set, the spectral grid, the
//! roads, the S-N line, the time-history file) and the parsers of the values their flags
//! take. The parameter set, the grid and the S-N line resolve here; the roads in
//! [`crate::roads`], the time-history file in [`crate::output`].
use crate::messages::{note, spectral_error};
use crate::output;
use crate::roads::{self, parse_psd};
use crate::vehicle::{self, Vehicle};
use clap::Args;
use kingpin::fatigue::SnOptions;
use kingpin::model::{Params, Preset};
use kingpin::road::IsoClass;
use kingpin::spectral::SpectralOptions;
use std::path::PathBuf;

/// Comma-separated lists, parsed whole (an alias, so clap does not take them as repeated flags).
pub type Classes = Vec<IsoClass>;
pub type Speeds = Vec<f64>;

/// The seed of every `--seed` left out: the FMU's default `seed` (its modelDescription.xml start
/// value), so a run without one is reproduced by the FMU as it comes.
pub const DEFAULT_SEED: u64 = 1;

/// Which parameter set the command computes with.
#[derive(Debug, Args, Clone)]
pub struct ModelArgs {
    /// Parameter preset: corrected (default; section 4.1 with k_14 = k_15 = k_16 = 2.5e6 N/m)
    /// or paper-as-printed
    #[arg(long, value_name = "NAME", value_parser = parse_preset)]
    pub preset: Option<Preset>,
    /// Vehicle file (TOML; `kingpin params` prints a complete one): the keys it sets replace
    /// those of its base preset
    #[arg(long, value_name = "FILE", conflicts_with = "preset")]
    pub vehicle: Option<PathBuf>,
}

impl ModelArgs {
    /// The parameter set: the vehicle file, else the preset, else the corrected set.
    pub fn vehicle(&self) -> Result<Vehicle, String> {
        match &self.vehicle {
            Some(path) => vehicle::load(path).map_err(|e| format!("--vehicle: {e}")),
            None => Ok(Vehicle::from_preset(self.preset.unwrap_or(Preset::Corrected))),
        }
    }

    pub fn params(&self) -> Result<Params, String> {
        Ok(self.vehicle()?.params)
    }

    /// `message` about the parameter set, as the errors of the vehicle file say it.
    pub(crate) fn vehicle_error(&self, message: &str) -> String {
        match &self.vehicle {
            Some(path) => format!("--vehicle: {}: {message}", path.display()),
            None => message.to_string(),
        }
    }

    /// For a command whose output does not depend on the damping: says on stderr when the set
    /// breaks the stability rule, which the commands that compute a response enforce.
    pub(crate) fn note_if_unstable(&self, cmd: &str, v: &Vehicle, why: &str) {
        if let Err(e) = v.check_stable() {
            eprintln!("kingpin {cmd}: note: {}; {why}", self.vehicle_error(&e));
        }
    }

    /// The parameter set of a command that takes S_d0 from --road and v from --speed(s): says
    /// so on stderr when the vehicle file holds other values (they stay the FMU's start values).
    pub fn params_for(&self, cmd: &str) -> Result<Vehicle, String> {
        let v = self.vehicle()?;
        v.check_stable().map_err(|e| self.vehicle_error(&e))?;
        let base = v.base.params();
        for (key, flag, mine, theirs) in [
            ("v", "--speed(s)", v.params.v, base.v),
            ("road.S_d0", "--road", v.params.road.S_d0, base.road.S_d0),
        ] {
            if v.set.iter().any(|k| k == key) && mine.to_bits() != theirs.to_bits() {
                let file = self
                    .vehicle
                    .as_deref()
                    .map_or(String::new(), |p| p.display().to_string());
                note(
                    cmd,
                    &format!("{key} = {mine:?} of {file} is not used here: {cmd} takes it from {flag}"),
                );
            }
        }
        Ok(v)
    }
}

/// The spectral grid of eqs. (67)-(69).
#[derive(Debug, Args, Clone)]
pub struct GridArgs {
    /// Upper end of the analysis band in Hz [default: 20, or the vehicle file's road.f_max]
    #[arg(long = "f-max", value_name = "HZ", allow_negative_numbers = true)]
    pub f_max: Option<f64>,
    /// Number of trapezoid nodes over 0..f-max [default: 20001]
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub points: Option<usize>,
}

impl GridArgs {
    /// Refuses a bad --f-max or --points before any file is read (mission evaluates its
    /// segments with the grid and would otherwise blame the segment).
    pub fn validate(&self) -> Result<(), String> {
        let d = SpectralOptions::default();
        SpectralOptions {
            f_max: self.f_max.unwrap_or(d.f_max),
            n_points: self.points.unwrap_or(d.n_points),
        }
        .validate()
        .map_err(spectral_error)
    }

    /// The grid; f_max defaults to the vehicle file's road.f_max.
    pub fn spectral_options(&self, vehicle: &Vehicle) -> SpectralOptions {
        let d = SpectralOptions::default();
        SpectralOptions {
            f_max: self.f_max.unwrap_or(vehicle.f_max),
            n_points: self.points.unwrap_or(d.n_points),
        }
    }
}

/// `--csv` and its number format, for the tables that can be read back exactly.
#[derive(Debug, Args, Clone)]
pub struct CsvArgs {
    /// Print CSV instead of the text table
    #[arg(long)]
    pub csv: bool,
    /// CSV numbers in the shortest form that reads back to the same double, instead of 6 decimals
    #[arg(long, requires = "csv")]
    pub full_precision: bool,
}

/// The seeded generated road of realize and simulate: a class or a formula PSD, the speed and
/// the seed of the random phases.
#[derive(Debug, Args, Clone)]
pub struct GeneratedRoadArgs {
    /// ISO 8608 road class A..H (or --psd)
    #[arg(long, value_name = "CLASS", value_parser = parse_one_road, required_unless_present = "psd")]
    pub road: Option<IsoClass>,
    /// Road PSD of eq. (63): S_d0 in m^3/rad at Omega_0 = 1 rad/m and the exponent w, instead of
    /// a class (the band stays [L_min, L_max])
    #[arg(long, value_name = "S_d0,w", value_parser = parse_psd, conflicts_with = "road", allow_hyphen_values = true)]
    pub psd: Option<roads::PsdSpec>,
    /// Speed in m/s
    #[arg(long, alias = "speeds", value_name = "V", value_parser = parse_one_speed, allow_negative_numbers = true)]
    pub speed: f64,
    /// Seed of the random phases (an integer 0..2147483647, as the FMU's seed)
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SEED, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
}

/// The road of analyze and extremes: classes, a formula PSD or a measured profile.
#[derive(Debug, Args, Clone)]
pub struct RoadArgs {
    /// ISO 8608 road classes A..H, comma-separated [default: B,C,D]
    #[arg(long, value_name = "CLASSES", value_parser = parse_roads)]
    pub road: Option<Classes>,
    #[command(flatten)]
    pub psd_profile: PsdProfileArgs,
}

/// The roads other than a class: `--psd S_d0,w` or `--profile FILE`.
#[derive(Debug, Args, Clone)]
pub struct PsdProfileArgs {
    /// Road PSD of eq. (63): S_d0 in m^3/rad at Omega_0 = 1 rad/m and the exponent w, instead of
    /// a class (the band stays [L_min, L_max]); rows are labelled psd(S_d0,w)
    #[arg(long, value_name = "S_d0,w", value_parser = parse_psd, conflicts_with = "road", allow_hyphen_values = true)]
    pub psd: Option<roads::PsdSpec>,
    #[command(flatten)]
    pub profile: ProfileArgs,
}

/// A measured profile as the road.
#[derive(Debug, Args, Clone)]
#[command(
    mut_arg("track_offset", |a| a.requires("profile")),
    mut_arg("track_width", |a| a.requires("profile"))
)]
pub struct ProfileArgs {
    /// Measured road profile, CSV with the header x,z [m], ASCII columns x z (.txt, .dat, .asc)
    /// or OpenCRG (.crg): its Welch PSD
    /// estimate (as `kingpin road`, each segment's linear trend removed) is the road, interpolated log-log between bins and 0 outside the band it resolves
    /// within [L_min, L_max]; rows are labelled profile(NAME)
    #[arg(long, value_name = "FILE", conflicts_with_all = ["road", "psd"])]
    pub profile: Option<PathBuf>,
    /// Use the fitted line S_d0 (Omega/Omega_0)^-w of the profile over [L_min, L_max] instead of
    /// its estimate; rows are labelled fit(NAME)
    #[arg(long = "use-fit", requires = "profile")]
    pub use_fit: bool,
    /// Interpolate the profile linearly onto a uniform grid of DX m (else x must be uniform)
    #[arg(long, value_name = "DX", requires = "profile", allow_negative_numbers = true)]
    pub resample: Option<f64>,
    /// Welch segment length in m, rounded to an even number of samples [default: 4096 dx m
    /// (204.8 m at dx = 0.05 m), or the profile's largest power of two of samples times dx]
    #[arg(long, value_name = "M", requires = "profile", allow_negative_numbers = true)]
    pub segment: Option<f64>,
    /// The track of an OpenCRG profile, given only with --profile.
    #[command(flatten)]
    pub track: CrgTrackArgs,
}

/// The measured profile that `road` and `drive` read.
#[derive(Debug, Args, Clone)]
pub struct MeasuredProfileArgs {
    /// Measured road profile: CSV with the header x,z [m] or ASCII columns x z (.txt, .dat,
    /// .asc), x uniformly spaced, or OpenCRG (.crg)
    #[arg(long, value_name = "FILE")]
    pub profile: PathBuf,
    /// Interpolate the profile linearly onto a uniform grid of DX m (else x must be uniform)
    #[arg(long, value_name = "DX", allow_negative_numbers = true)]
    pub resample: Option<f64>,
}

/// The track of an OpenCRG profile that `road` and `drive` read.
#[derive(Debug, Args, Clone)]
pub struct CrgTrackArgs {
    /// OpenCRG (.crg) only: the lateral offset of the track from the reference line in m
    /// (positive to the left) [default: 0]
    #[arg(long = "track-offset", value_name = "M", allow_negative_numbers = true)]
    pub track_offset: Option<f64>,
    /// OpenCRG (.crg) only: the mean of the two wheel tracks W m apart, at +-W/2 (what a
    /// pitch-plane model sees), instead of one track
    #[arg(
        long = "track-width",
        value_name = "W",
        conflicts_with = "track_offset",
        allow_negative_numbers = true
    )]
    pub track_width: Option<f64>,
}

/// The sample interval `--dt` of the commands that write a time history (`noise`, `realize`,
/// `drive`, `simulate`): one flag, one default. A command whose step means more than this help
/// says sets its own text with `#[command(mut_arg("dt", |a| a.help(...)))]`.
#[derive(Debug, Args, Clone, Copy)]
pub struct TimeStepArgs {
    /// Time step in s
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.001,
        allow_negative_numbers = true
    )]
    pub dt: f64,
}

impl TimeStepArgs {
    /// `--dt` when it is a time step > 0 (finite), else the error naming the flag.
    pub fn checked(&self) -> Result<f64, String> {
        if self.dt.is_finite() && self.dt > 0.0 {
            Ok(self.dt)
        } else {
            Err(format!("--dt: {} is not a time step > 0 in s", self.dt))
        }
    }
}

/// The time-history file of `realize`, `drive` and `simulate` (output.rs: one set of rules).
pub type DriveFileArgs = output::TimeHistoryArgs;

/// The S-N line N dF^k = C and the reference cycle count of the damage-equivalent load.
#[derive(Debug, Args, Clone)]
pub struct SnArgs {
    /// Slope k of the S-N line N dF^k = C
    #[arg(long, value_name = "K", default_value_t = kingpin::fatigue::DEFAULT_K, allow_negative_numbers = true)]
    pub k: f64,
    /// Cycles N_ref of the damage-equivalent load
    #[arg(long = "n-ref", value_name = "N", default_value_t = kingpin::fatigue::DEFAULT_N_REF, allow_negative_numbers = true)]
    pub n_ref: f64,
}

impl SnArgs {
    pub fn options(&self) -> SnOptions {
        SnOptions {
            k: self.k,
            n_ref: self.n_ref,
        }
    }
}

fn parse_preset(s: &str) -> Result<Preset, String> {
    Preset::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = Preset::NAMES.iter().map(|(n, _)| *n).collect();
        format!("unknown preset {s:?} ({})", names.join(", "))
    })
}

fn parse_roads(s: &str) -> Result<Vec<IsoClass>, String> {
    s.split(',')
        .map(|r| IsoClass::from_letter(r).ok_or_else(|| format!("{r:?} is not an ISO 8608 class A..H")))
        .collect()
}

pub(crate) fn parse_one_road(s: &str) -> Result<IsoClass, String> {
    match parse_roads(s)?[..] {
        [road] => Ok(road),
        _ => Err(format!("{s:?}: takes exactly one class")),
    }
}

pub(crate) fn parse_speeds(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(|x| match x.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
            _ => Err(format!("{x:?} is not a speed > 0 in m/s")),
        })
        .collect()
}

pub(crate) fn parse_one_speed(s: &str) -> Result<f64, String> {
    match parse_speeds(s)?[..] {
        [v] => Ok(v),
        _ => Err(format!("{s:?}: takes exactly one value")),
    }
}

/// Seeds are 0..=2^31-1, the FMU's `seed` range, so a CLI run can be reproduced in the FMU.
pub(crate) fn parse_seed(s: &str) -> Result<u64, String> {
    let max = kingpin::realize::MAX_SEED;
    match s.parse::<u64>() {
        Ok(n) if n <= max => Ok(n),
        _ => Err(format!("{s:?} is not an integer 0..{max} (the FMU's seed range)")),
    }
}
