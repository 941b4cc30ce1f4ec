//! `kingpin rig`: the virtual 6-poster rig. A drive file (the commanded poster displacements)
//! through servo-hydraulic posters under the vehicle (`kingpin::poster_rig`, docs/rig.md); the
//! response file holds F, F_total, N_1..N_6 and the posters' actual displacements.
#![allow(non_snake_case)]

use crate::args::{parse_one_speed, DriveFileArgs, ModelArgs};
use crate::output::{self, TimeHistory};
use clap::Args;
use kingpin::io::rig_drive::{self, TimeChannels};
use kingpin::io::rpc3::ChannelInfo;
use kingpin::model::NZETA;
use kingpin::poster_rig::{self, Actuator, PosterDynamics, Posters, Rig, RigDrive};
use std::path::PathBuf;

/// A drive file through the virtual 6-poster rig: the vehicle on servo-hydraulic posters
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "The drive (CSV t,zeta_1,... with uniform t, or RPC III: a FILE ending in .rsp, .tim \
                  or .drv) commands the six posters under the axles: channels zeta_1..zeta_6, one \
                  per poster; or zeta_1 alone with --speed, poster k then commanded with zeta_1 \
                  delayed by theta_k = a_k/v (the FMU's road_source 2), flat at its first value \
                  before. A file without zeta_* channels is taken by position (six channels, or \
                  one with --speed). The command is linear between samples; each poster is \
                  y'' + 2 zeta w0 y' + w0^2 y = w0^2 u (w0 = 2 pi f0, unit DC gain), solved \
                  exactly, and its displacement y and velocity y' are the road of the time-domain \
                  model (substeps of at most 1/(50 f_top), f_top = max(f_max, 20 Hz, f0)), with \
                  the vehicle file's [nonlinear] options (and --tire-liftoff). The run starts at \
                  rest in static equilibrium on the first values; F is the dynamic force \
                  (F_total = F_stat + F), one row per sample of the drive, at its time step. \
                  Output channels (CSV after t, or RPC III): F, F_total, N_1..N_6 [N] (total tire \
                  forces), zeta_1..zeta_6 [m] (the posters' actual displacements)."
)]
pub struct RigArgs {
    /// The drive file: CSV (t,zeta_1,...) or RPC III (.rsp, .tim, .drv)
    #[arg(long, value_name = "FILE")]
    pub drive: PathBuf,
    /// The posters' natural frequency in Hz and damping ratio, or `ideal` (the posters follow
    /// the command exactly)
    #[arg(long, value_name = "f0,zeta", default_value = "15,0.7", value_parser = parse_actuator, allow_hyphen_values = true)]
    pub actuator: PosterDynamics,
    /// Speed in m/s: a one-channel drive (zeta_1) is delayed by a_k/v to the other posters
    #[arg(long, alias = "speeds", value_name = "V", value_parser = parse_one_speed, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Tires may lift off (as [nonlinear] tire_liftoff = true in the vehicle file)
    #[arg(long = "tire-liftoff")]
    pub tire_liftoff: bool,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub file: DriveFileArgs,
}

/// `f0,zeta` (both finite and > 0) or `ideal`.
fn parse_actuator(s: &str) -> Result<PosterDynamics, String> {
    if s.trim() == "ideal" {
        return Ok(PosterDynamics::Ideal);
    }
    let parts: Vec<&str> = s.split(',').collect();
    let [f0, zeta] = parts[..] else {
        return Err(format!(
            "{s:?} is not f0,zeta (two numbers: Hz and the damping ratio) or ideal"
        ));
    };
    let num = |x: &str, what: &str| {
        x.trim()
            .parse::<f64>()
            .map_err(|_| format!("{x:?} is not a number ({what})"))
    };
    let (f0, zeta) = (num(f0, "f0 in Hz")?, num(zeta, "the damping ratio zeta")?);
    Actuator::new(f0, zeta).map(PosterDynamics::Servo)
}

/// The rig of `kingpin rig` at t = 0, after the command's checks: the drive read and its
/// channels chosen, the vehicle loaded.
pub fn prepare(o: &RigArgs) -> Result<Rig, String> {
    let vehicle = o.model.params_for("rig")?;
    o.file.format()?;
    let mut nl = vehicle.nonlinear;
    if o.tire_liftoff {
        nl.tire_liftoff = true;
    }
    let file = o.drive.display().to_string();
    let read = rig_drive::read(&o.drive).map_err(|e| format!("--drive: {e}"))?;
    let (posters, channels) = drive_channels(&read, o.speed, &file)?;
    let drive = RigDrive::new(read.dt, channels).map_err(|e| format!("--drive: {file}: {e}"))?;
    Rig::new(&vehicle.params, &nl, drive, posters, o.actuator, vehicle.f_max).map_err(|e| {
        if e.starts_with("f_top") {
            format!("--actuator: {e}")
        } else {
            format!("--drive: {file}: {e}")
        }
    })
}

/// The drive's channels in poster order, and how they command the posters (the rules of the
/// --help text).
fn drive_channels(
    read: &TimeChannels,
    speed: Option<f64>,
    file: &str,
) -> Result<(Posters, Vec<Vec<f64>>), String> {
    let names: Vec<String> = (1..=NZETA).map(|k| format!("zeta_{k}")).collect();
    let present: Vec<&String> = names.iter().filter(|n| read.channel(n).is_some()).collect();
    let by_name = !present.is_empty();
    match speed {
        None => {
            if by_name {
                let columns = names
                    .iter()
                    .map(|n| {
                        read.channel(n).map(<[f64]>::to_vec).ok_or_else(|| {
                            let hint = if present.len() == 1 && present[0] == "zeta_1" {
                                " (a one-channel drive needs --speed for the axle delays)"
                            } else {
                                ""
                            };
                            format!("--drive: {file}: channel {n} is missing: six posters need zeta_1..zeta_6{hint}")
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                return Ok((Posters::Six, columns));
            }
            match read.columns.len() {
                NZETA => Ok((Posters::Six, read.columns.clone())),
                1 => Err(format!(
                    "--drive: {file}: one channel: --speed is needed for the axle delays (or give six channels)"
                )),
                n => Err(format!(
                    "--drive: {file}: {n} channels ({}), none named zeta_1..zeta_6: the rig takes six, or one with --speed",
                    read.names.join(", ")
                )),
            }
        }
        Some(v) => {
            if by_name {
                let Some(front) = read.channel("zeta_1") else {
                    return Err(format!(
                        "--drive: {file}: channel zeta_1 is missing: --speed delays zeta_1 to the other posters"
                    ));
                };
                if let Some(extra) = present.iter().find(|n| n.as_str() != "zeta_1") {
                    return Err(format!(
                        "--speed: {file} has its own {extra}: with --speed every poster is commanded from zeta_1 alone; \
                         drop --speed to use the file's six channels"
                    ));
                }
                return Ok((Posters::FrontDelayed { v }, vec![front.to_vec()]));
            }
            match read.columns.len() {
                1 => Ok((Posters::FrontDelayed { v }, read.columns.clone())),
                n => Err(format!(
                    "--speed: {file} has {n} channels ({}), none named zeta_1: --speed takes a one-channel drive",
                    read.names.join(", ")
                )),
            }
        }
    }
}

/// The response as a time history (the channels of `poster_rig::CHANNELS`).
struct RigHistory {
    rig: Rig,
}

impl TimeHistory for RigHistory {
    fn channels(&self) -> Vec<ChannelInfo> {
        poster_rig::CHANNELS
            .iter()
            .map(|(n, u)| ChannelInfo::new(n, u))
            .collect()
    }
    fn dt(&self) -> f64 {
        self.rig.dt()
    }
    fn rows(&self) -> u64 {
        self.rig.rows() as u64
    }
    fn rewind(&mut self) -> Result<(), String> {
        self.rig.rewind()
    }
    fn next_row(&mut self, row: &mut [f64]) -> Result<(), String> {
        row.copy_from_slice(&self.rig.next_row()?.values());
        Ok(())
    }
}

/// `kingpin rig`: the response file, atomically.
pub fn rig(o: &RigArgs) -> Result<String, String> {
    let rig = prepare(o)?;
    let options = rig.active_options();
    let actuator = match o.actuator {
        PosterDynamics::Servo(a) => format!("posters f0 = {} Hz, zeta = {}", a.f0, a.zeta),
        PosterDynamics::Ideal => "ideal posters".to_string(),
    };
    let F_stat = rig.F_stat();
    let mut h = RigHistory { rig };
    let set_by = format!("the {} samples of --drive", h.rows());
    let written = output::write("rig", &o.file, &mut h, &set_by)?;
    Ok(format!(
        "{}; {actuator}, F_stat = {F_stat:.1} N, nonlinear options: {}\n",
        written.summary(),
        if options.is_empty() {
            "none".to_string()
        } else {
            options.join(", ")
        }
    ))
}
