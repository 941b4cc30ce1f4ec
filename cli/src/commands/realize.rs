//! `kingpin realize`: a drive file for the rig, the IDFT realization of section 3.2.13 on a
//! seeded road (road and kingpin force over time), as CSV or RPC III.
#![allow(non_snake_case)]

use crate::args::{DriveFileArgs, GeneratedRoadArgs, ModelArgs, TimeStepArgs};
use crate::messages::realize_error;
use crate::output::{self, Format as DriveFormat, Shape, TimeHistory, Written};
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::io::drive_file::DriveFile;
use kingpin::io::drive_rpc3::DriveRpc3;
use kingpin::io::rpc3::ChannelInfo;
use kingpin::model::Params;
use kingpin::realize::RealizeOptions;

/// Writes a drive file for the rig: road and kingpin force over time
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "The IDFT realization of section 3.2.13 on a seeded road, over [0, duration). \
                  CSV header: t,zeta_1,F,F_total. RPC III (a FILE ending in .rsp, .tim or .drv, or \
                  --format rpc3): channels zeta_1..zeta_6 [m], F and F_total [N], SHORT_INTEGER \
                  scaled to each channel's peak, FLOATING_POINT with --rpc-float. A duration above \
                  1/df = 51.25 s sets df = 1/duration, so the load never repeats."
)]
pub struct RealizeArgs {
    #[command(flatten)]
    pub road: GeneratedRoadArgs,
    /// Length of the file in s [default: 1/df]
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    #[command(flatten)]
    pub step: TimeStepArgs,
    /// Spectral line spacing in Hz [default: 20/1025]
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub df: Option<f64>,
    /// Highest spectral line in Hz [default: 20, or the vehicle file's road.f_max]
    #[arg(long = "f-max", value_name = "HZ", allow_negative_numbers = true)]
    pub f_max: Option<f64>,
    /// Road amplitudes: deterministic sqrt(2 S_df dw) or rayleigh-distributed
    #[arg(long, value_name = "KIND", default_value = "deterministic", value_parser = parse_amplitudes)]
    pub amplitudes: kingpin::realize::Amplitudes,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub file: DriveFileArgs,
}

fn parse_amplitudes(s: &str) -> Result<kingpin::realize::Amplitudes, String> {
    match s {
        "deterministic" => Ok(kingpin::realize::Amplitudes::Deterministic),
        "rayleigh" => Ok(kingpin::realize::Amplitudes::Rayleigh),
        other => Err(format!("{other:?} is not deterministic or rayleigh")),
    }
}

/// `realize`'s CSV drive file: t, ζ_1, F, F_total in the format of [`DriveFile`].
struct RealizeCsv {
    file: DriveFile,
    j: u64,
}

impl TimeHistory for RealizeCsv {
    fn channels(&self) -> Vec<ChannelInfo> {
        realize_csv_channels()
    }
    fn dt(&self) -> f64 {
        self.file.dt
    }
    fn rows(&self) -> u64 {
        self.file.rows()
    }
    fn rewind(&mut self) -> Result<(), String> {
        self.j = 0;
        Ok(())
    }
    fn next_row(&mut self, row: &mut [f64]) -> Result<(), String> {
        row.copy_from_slice(&self.file.row(self.j)[1..]);
        self.j += 1;
        Ok(())
    }
    fn csv_row_bytes(&self) -> u64 {
        DriveFile::csv_row_bytes(self.file.duration)
    }
    fn write_csv_row(&self, w: &mut dyn std::io::Write, j: u64, _row: &[f64]) -> std::io::Result<()> {
        self.file.write_csv_row(w, j)
    }
}

/// The CSV columns after t (`kingpin::io::drive_file::HEADER`).
fn realize_csv_channels() -> Vec<ChannelInfo> {
    [("zeta_1", "m"), ("F", "N"), ("F_total", "N")]
        .iter()
        .map(|(n, u)| ChannelInfo::new(n, u))
        .collect()
}

/// `realize`'s RPC III drive file: ζ_1..ζ_6, F, F_total.
struct RealizeRpc3 {
    file: DriveRpc3,
    j: u64,
}

impl TimeHistory for RealizeRpc3 {
    fn channels(&self) -> Vec<ChannelInfo> {
        DriveRpc3::channel_info()
    }
    fn dt(&self) -> f64 {
        self.file.dt
    }
    fn rows(&self) -> u64 {
        self.file.rows()
    }
    fn rewind(&mut self) -> Result<(), String> {
        self.j = 0;
        Ok(())
    }
    fn next_row(&mut self, row: &mut [f64]) -> Result<(), String> {
        row.copy_from_slice(&self.file.row(self.j));
        self.j += 1;
        Ok(())
    }
}

/// The inputs of `kingpin realize`: the parameter set at the road and speed of the flags, and
/// the realization options (df as given: [`DriveFile::checked`] refines it for the duration).
/// `vehicle` is the checked parameter set ([`ModelArgs::params_for`]).
pub fn realize_inputs(o: &RealizeArgs, vehicle: &Vehicle) -> Result<(Params, RealizeOptions), String> {
    let d = RealizeOptions::default();
    let opts = RealizeOptions {
        f_max: o.f_max.unwrap_or(vehicle.f_max),
        df: o.df.unwrap_or(d.df),
        seed: o.road.seed,
        amplitudes: o.amplitudes,
    };
    let mut params = vehicle.params;
    o.road.apply(&mut params, "realize")?;
    Ok((params, opts))
}

pub fn realize(o: &RealizeArgs) -> Result<String, String> {
    let vehicle = o.model.params_for("realize")?;
    let (params, opts) = realize_inputs(o, &vehicle)?;
    let format = o.file.format()?;
    let (df, set_by) = check_size(o, &opts, format)?;
    let (written, F_stat) = write_file(o, &params, &opts, format, &set_by)?;
    Ok(format!(
        "{}, df = {df:.9e} Hz (period {} s), F_stat = {F_stat:.1} N\n",
        written.summary(),
        1.0 / df,
    ))
}

/// Refuses a file over 1 GB before the lines are made (its size is known from the flags): the
/// line spacing df for the duration, and what sets the file's length, for the messages.
fn check_size(o: &RealizeArgs, opts: &RealizeOptions, format: DriveFormat) -> Result<(f64, String), String> {
    let (checked, duration) = DriveFile::checked(opts, o.duration, o.step.dt).map_err(realize_error)?;
    let rows = DriveFile::row_count(duration, o.step.dt);
    let (channels, csv_row_bytes) = match format {
        DriveFormat::Csv => (realize_csv_channels(), DriveFile::csv_row_bytes(duration)),
        DriveFormat::Rpc3 => (DriveRpc3::channel_info(), 0),
    };
    let set_by = match o.duration {
        Some(_) => format!("--duration {duration} s and --dt {} s", o.step.dt),
        None => format!("--dt {} s over one period 1/df = {duration} s", o.step.dt),
    };
    o.file.check_size(&Shape {
        channels: &channels,
        rows,
        dt: o.step.dt,
        csv_row_bytes,
        set_by: set_by.clone(),
    })?;
    Ok((checked.df, set_by))
}

/// Realizes the road and F and writes them in `format`: what was written, and F_stat.
fn write_file(
    o: &RealizeArgs,
    params: &Params,
    opts: &RealizeOptions,
    format: DriveFormat,
    set_by: &str,
) -> Result<(Written, f64), String> {
    match format {
        DriveFormat::Csv => {
            let file = DriveFile::new(params, opts, o.duration, o.step.dt).map_err(realize_error)?;
            let F_stat = file.F_stat;
            let mut h = RealizeCsv { file, j: 0 };
            Ok((output::write("realize", &o.file, &mut h, set_by)?, F_stat))
        }
        DriveFormat::Rpc3 => {
            let file = DriveRpc3::new(params, opts, o.duration, o.step.dt).map_err(realize_error)?;
            let F_stat = file.F_stat;
            let mut h = RealizeRpc3 { file, j: 0 };
            Ok((output::write("realize", &o.file, &mut h, set_by)?, F_stat))
        }
    }
}
