//! `kingpin spectra`: the spectra of Figs. 9-11 (S_df, |H_F|, S_F) for one road and speed.
use crate::args::{parse_one_road, parse_one_speed, GridArgs, ModelArgs, PsdProfileArgs};
use crate::messages::spectral_error;
use crate::roads;
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::road::IsoClass;
use kingpin::spectral::Spectral;

/// The spectra of Figs. 9-11 for one road and speed
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "Columns: omega [rad/s], the road PSD at the tire after the footprint filter S_df, \
                  |H_F| and the force PSD S_F. CSV header: omega,S_df,H_F_abs,S_F"
)]
pub struct SpectraArgs {
    /// ISO 8608 road class A..H (or --psd, or --profile)
    #[arg(long, value_name = "CLASS", value_parser = parse_one_road, required_unless_present_any = ["psd", "profile"])]
    pub road: Option<IsoClass>,
    #[command(flatten)]
    pub psd_profile: PsdProfileArgs,
    /// Speed in m/s
    #[arg(long, alias = "speeds", value_name = "V", value_parser = parse_one_speed, allow_negative_numbers = true)]
    pub speed: f64,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Accepted for scripts: CSV is this command's only format
    #[arg(long, hide = true)]
    pub csv: bool,
}

/// The CSV header of `kingpin spectra`.
pub const SPECTRA_HEADER: &str = "omega,S_df,H_F_abs,S_F";

/// The rows of `kingpin spectra` (omega [rad/s], S_df, |H_F|, S_F), unrounded. `vehicle` is
/// the checked parameter set ([`ModelArgs::params_for`]).
pub fn spectra_rows(o: &SpectraArgs, vehicle: &Vehicle) -> Result<Vec<[f64; 4]>, String> {
    let params = vehicle.params;
    let spectral = Spectral::new(&params, o.grid.spectral_options(vehicle)).map_err(spectral_error)?;
    let road = roads::resolve(o.road.map(|c| vec![c]), &o.psd_profile, &params.road)?;
    spectral
        .spectra_psd(&road[0].psd, o.speed)
        .map_err(spectral_error)
}

pub fn spectra(o: &SpectraArgs) -> Result<String, String> {
    let vehicle = o.model.params_for("spectra")?;
    let rows = spectra_rows(o, &vehicle)?;
    let mut s = format!("{SPECTRA_HEADER}\n");
    for [w, sd, h, sf] in rows {
        s.push_str(&format!("{w:.9},{sd:.9e},{h:.9e},{sf:.9e}\n"));
    }
    Ok(s)
}
