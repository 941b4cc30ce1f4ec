//! `kingpin drive`: a measured profile through the time-domain model, a drive file of the
//! axles' road and F (CSV or RPC III).
use crate::args::{
    parse_one_speed, CrgTrackArgs, DriveFileArgs, MeasuredProfileArgs, ModelArgs, TimeStepArgs,
};
use crate::output::{self, Shape, TimeHistory};
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::drive::{DriveOptions, ProfileDrive};
use kingpin::io::drive_rpc3::DriveRpc3;
use kingpin::io::rpc3::ChannelInfo;
use kingpin::road::profile::LongitudinalProfile;

/// Runs a measured profile through the time-domain model: a drive file of the axles' road and F
#[derive(Debug, Args)]
#[command(
    long_about = None,
    mut_arg("dt", |a| a.help("Time step of the rows in s (the road is followed in substeps of at most 1/(50 f_top))")),
    after_help = "Axle k sees the profile at x_s + v t - a_k (a_k its distance behind axle 1, eqs. \
                  26-30), averaged over the footprint 2 l_op (eqs. 64-65 in the space domain). The \
                  run starts at rest in static equilibrium with axle 1 at x_s = first x + l_op; \
                  the profile is ramped in by a raised cosine over its first 10 m and ends when \
                  axle 1 reaches the last x - l_op. The profile's least-squares line (a grade) is \
                  removed first unless --keep-trend; a profile whose spacing cannot resolve the \
                  band [L_min, L_max] is refused (the rule of `kingpin road`). The time-domain \
                  model follows the road in substeps of at most 1/(50 f_top), f_top = max(f_max, \
                  20 Hz) (f_max of the vehicle file), so --dt only sets where F is written. CSV header: \
                  t,zeta_1,zeta_2,zeta_3,zeta_4,zeta_5,zeta_6,F,F_total (shortest round-trip \
                  numbers). RPC III (FILE ending in .rsp, .tim or .drv, or --format rpc3): \
                  channels zeta_1..zeta_6, F, F_total."
)]
pub struct DriveArgs {
    #[command(flatten)]
    pub measured: MeasuredProfileArgs,
    #[command(flatten)]
    pub track: CrgTrackArgs,
    /// Speed in m/s
    #[arg(long, alias = "speeds", value_name = "V", value_parser = parse_one_speed, allow_negative_numbers = true)]
    pub speed: f64,
    #[command(flatten)]
    pub step: TimeStepArgs,
    /// Drive the profile with its least-squares line (grade) kept, as measured
    #[arg(long = "keep-trend")]
    pub keep_trend: bool,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub file: DriveFileArgs,
}

/// `kingpin drive`: the profile through the time-domain model, CSV or RPC III, atomically.
pub fn drive(o: &DriveArgs) -> Result<String, String> {
    let vehicle = o.model.params_for("drive")?;
    o.file.format()?;
    let mut set_by = String::new();
    let run = drive_run(o, &vehicle, &mut |profile| {
        set_by = drive_set_by(o, profile);
        check_drive_size(o, profile)
    })?;
    let mut h = DriveHistory { run: &run, j: 0 };
    let written = output::write("drive", &o.file, &mut h, &set_by)?;
    Ok(format!(
        "{} at {} m/s, F_stat = {:.1} N\n",
        written.summary(),
        run.v,
        run.F_stat
    ))
}

/// The run of `kingpin drive`: the profile of --profile through the time-domain model (with
/// the vehicle's nonlinear options), after the command's checks; `before_run` sees the profile
/// once it is read and checked, before it is driven. `vehicle` is the checked parameter set
/// ([`ModelArgs::params_for`]).
pub fn drive_run(
    o: &DriveArgs,
    vehicle: &Vehicle,
    before_run: &mut dyn FnMut(&LongitudinalProfile) -> Result<(), String>,
) -> Result<ProfileDrive, String> {
    o.step.checked().map_err(|e| format!("drive: {e}"))?;
    let profile = o.measured.load(&o.track).map_err(|e| format!("drive: {e}"))?;
    let opts = DriveOptions {
        keep_trend: o.keep_trend,
        ..DriveOptions::new(o.step.dt, vehicle.f_max)
    };
    kingpin::drive::check_band(&profile, &vehicle.params)
        .map_err(|e| format!("drive: --profile {}: {e}", o.measured.profile.display()))?;
    before_run(&profile)?;
    kingpin::drive::drive_nonlinear(&profile, &vehicle.params, &vehicle.nonlinear, o.speed, &opts)
        .map_err(|e| format!("drive: --profile {}: {e}", o.measured.profile.display()))
}

/// What sets the length of a drive file, for the size message.
fn drive_set_by(o: &DriveArgs, profile: &LongitudinalProfile) -> String {
    format!(
        "the {} m of --profile at --speed {} m/s and --dt {} s",
        crate::numbers::time_text(profile.z.len().saturating_sub(1) as u64, profile.dx),
        o.speed,
        o.step.dt
    )
}

/// Refuses a drive file over 1 GB before the profile is driven: the run has at most one row
/// per dt over the profile's length at the speed.
fn check_drive_size(o: &DriveArgs, profile: &LongitudinalProfile) -> Result<(), String> {
    let rows = (profile.length() / o.speed / o.step.dt)
        .ceil()
        .min(u64::MAX as f64) as u64
        + 1;
    let channels = DriveRpc3::channel_info();
    o.file.check_size(&Shape {
        channels: &channels,
        rows,
        dt: o.step.dt,
        csv_row_bytes: Shape::default_csv_row_bytes(channels.len(), rows, o.step.dt),
        set_by: drive_set_by(o, profile),
    })
}

/// The drive's rows as a time history: ζ_1..ζ_6, F, F_total (`kingpin::drive::COLUMNS`
/// after t).
struct DriveHistory<'a> {
    run: &'a ProfileDrive,
    j: usize,
}

impl TimeHistory for DriveHistory<'_> {
    fn channels(&self) -> Vec<ChannelInfo> {
        DriveRpc3::channel_info()
    }
    fn dt(&self) -> f64 {
        self.run.dt
    }
    fn rows(&self) -> u64 {
        self.run.rows.len() as u64
    }
    fn rewind(&mut self) -> Result<(), String> {
        self.j = 0;
        Ok(())
    }
    fn next_row(&mut self, row: &mut [f64]) -> Result<(), String> {
        row.copy_from_slice(&self.run.rows[self.j][1..]);
        self.j += 1;
        Ok(())
    }
}
