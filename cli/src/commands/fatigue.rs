//! `kingpin fatigue`: the spectral fatigue of F, the narrow-band, Dirlik and
//! Tovo-Benasciutti DEL (and with --c the damage) from S_F for every road x speed.
use crate::args::{parse_speeds, GridArgs, ModelArgs, RoadArgs, SnArgs, Speeds};
use crate::messages::{fatigue_error, spectral_error};
use crate::numbers::label_width;
use crate::roads::csv_field;
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::fatigue::spectral::{fatigue_table_psd, FatigueOptions, FatigueRow};
use kingpin::road::RoadPsd;
use kingpin::spectral::Spectral;

/// Spectral fatigue of F: narrow-band, Dirlik and Tovo-Benasciutti DEL from S_F
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "From the spectral moments m0, m1, m2, m4 of S_F (the band and quadrature of \
                  sigma_F); the cycles of --duration. CSV header: \
                  road,v,k,n_ref,duration,nu_p,DEL_nb,DEL_dirlik,DEL_tb, and with --c the damage \
                  over the duration: D_nb,D_dirlik,D_tb."
)]
pub struct FatigueArgs {
    #[command(flatten)]
    pub road: RoadArgs,
    /// Speeds in m/s, comma-separated
    #[arg(long, alias = "speed", value_name = "V,...", default_value = "5,10,15,20,25", value_parser = parse_speeds, allow_negative_numbers = true)]
    pub speeds: Speeds,
    #[command(flatten)]
    pub sn: SnArgs,
    /// Duration in s whose cycles the DEL and the damage count
    #[arg(long, value_name = "S", default_value_t = kingpin::fatigue::spectral::DEFAULT_DURATION, allow_negative_numbers = true)]
    pub duration: f64,
    /// C of the S-N line N dF^k = C in N^k: adds the damage columns
    #[arg(long = "c", alias = "C", value_name = "C", allow_negative_numbers = true)]
    pub c: Option<f64>,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Print CSV instead of the text table (numbers in the shortest form that reads back to
    /// the same double)
    #[arg(long)]
    pub csv: bool,
}

/// The rows of `kingpin fatigue` (the table of its --csv): one per road x speed, with the
/// options they were computed with. `vehicle` is the checked parameter set
/// ([`ModelArgs::params_for`]).
pub fn fatigue_rows(o: &FatigueArgs, vehicle: &Vehicle) -> Result<(FatigueOptions, Vec<FatigueRow>), String> {
    let params = vehicle.params;
    let spectral = Spectral::new(&params, o.grid.spectral_options(vehicle)).map_err(spectral_error)?;
    let roads: Vec<(String, RoadPsd)> = o
        .road
        .roads(&params.road)?
        .into_iter()
        .map(|r| (r.label, r.psd))
        .collect();
    let opts = FatigueOptions {
        sn: o.sn.options(),
        duration: o.duration,
        c: o.c,
    };
    let rows = fatigue_table_psd(&spectral, &roads, &o.speeds, &opts).map_err(|e| fatigue_error(e, None))?;
    Ok((opts, rows))
}

/// `kingpin fatigue`: the spectral DEL (and damage) table of roads x speeds.
pub fn fatigue(o: &FatigueArgs) -> Result<String, String> {
    let vehicle = o.model.params_for("fatigue")?;
    let (opts, rows) = fatigue_rows(o, &vehicle)?;
    Ok(if o.csv {
        fatigue_csv(&opts, &rows)
    } else {
        fatigue_text(&opts, &rows)
    })
}

/// The CSV of `rows` (numbers in the shortest form that reads back to the same double).
fn fatigue_csv(opts: &FatigueOptions, rows: &[FatigueRow]) -> String {
    let mut s = FatigueRow::header(opts);
    s.push('\n');
    for r in rows {
        // The label may hold a comma (psd(S_d0,w)): quote it as the other tables do.
        let row = r.csv_row();
        let rest = &row[r.road.len()..];
        s.push_str(&csv_field(&r.road));
        s.push_str(rest);
        s.push('\n');
    }
    s
}

/// The text table of `rows`, the options in its header line.
fn fatigue_text(opts: &FatigueOptions, rows: &[FatigueRow]) -> String {
    let w = label_width("road", rows.iter().map(|r| r.road.as_str()));
    let mut s = format!(
        "{:<w$}  v [m/s]  nu_p [Hz]  DEL_nb [N]  DEL_dirlik [N]  DEL_tb [N]   (k = {}, N_ref = {}, {} s)\n",
        "road", opts.sn.k, opts.sn.n_ref, opts.duration
    );
    for r in rows {
        let d = &r.del;
        s.push_str(&format!(
            "{:<w$}  {:>7}  {:>9.3}  {:>10.1}  {:>14.1}  {:>10.1}",
            r.road,
            r.v,
            d.nu_p,
            d.del_nb(),
            d.del_dirlik(),
            d.del_tb()
        ));
        if let Some([nb, dk, tb]) = r.damage {
            s.push_str(&format!("   D = {nb:.4e} / {dk:.4e} / {tb:.4e}"));
        }
        s.push('\n');
    }
    s
}
