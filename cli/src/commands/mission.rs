//! `kingpin mission`: the life damage of a mission profile, segment by segment, its life DEL
//! and the rig test duration (the profile file and its evaluation are [`crate::mission`]).
use crate::args::{parse_seed, GridArgs, ModelArgs, SnArgs, DEFAULT_SEED};
use crate::messages::fatigue_error;
use crate::mission::{
    evaluate, DefaultVehicle, Mission, MissionResult, TimeDomain, HEADER, SUMMARY_HEADER,
    TIME_DOMAIN_COLUMNS, TIME_DOMAIN_SUMMARY_COLUMNS,
};
use crate::numbers::label_width;
use crate::output::write_atomically;
use crate::roads::csv_field;
use clap::Args;
use kingpin::fatigue::spectral::csv_number;
use kingpin::fatigue::SnOptions;
use std::path::PathBuf;

/// Life damage of a mission profile and the rig test duration
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "FILE.toml: life_km, then one [[segment]] per road/speed/load state (road = \"B\", \
                  psd = [S_d0, w] or profile = \"FILE\", a measured profile; speed in m/s; share of life_km, the shares summing to 1; \
                  optional vehicle = \"FILE.toml\", relative to the mission file), and an optional [rig] table \
                  (segment, 1-based; scale s, damage ~ s^k). The segments without a vehicle of their own have \
                  the set of --vehicle (a path as typed, relative to the working directory) or --preset \
                  (default corrected); their vehicle column is that path as typed, or the preset name. \
                  Dirlik damage adds over the segments (Miner). CSV header: \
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
    pub model: ModelArgs,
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

/// The S-N line and the time-domain options of the flags, checked before any file is read.
fn options(o: &MissionArgs) -> Result<(SnOptions, Option<TimeDomain>), String> {
    let sn = o.sn.options();
    sn.validate().map_err(|e| fatigue_error(e, None))?;
    o.grid.validate()?;
    if let Some(h) = o.td_hours.filter(|h| !(h.is_finite() && *h > 0.0)) {
        return Err(format!("--td-hours: {h} is not a duration > 0 in h"));
    }
    if !(o.td_duration.is_finite() && o.td_duration > 0.0) {
        return Err(format!(
            "--td-duration: {} is not a duration > 0 in s",
            o.td_duration
        ));
    }
    let td = o.time_domain.then_some(TimeDomain {
        // --td-hours, the old spelling in hours, stays for scripts.
        seconds: o.td_hours.map_or(o.td_duration, |h| h * 3600.0),
        seed: o.seed,
    });
    Ok((sn, td))
}

/// The parameter set of the segments without a vehicle file of their own: --vehicle (named by
/// its path as given) or --preset (named by the preset), else the corrected set; checked by the
/// stability rule as a segment's vehicle file is, the message naming --vehicle.
pub fn default_vehicle(model: &ModelArgs) -> Result<DefaultVehicle, String> {
    let vehicle = model.vehicle()?;
    vehicle.check_stable().map_err(|e| model.vehicle_error(&e))?;
    let name = match (&model.vehicle, model.preset) {
        (Some(path), _) => path.display().to_string(),
        (None, p) => crate::vehicle::preset_name(p.unwrap_or(kingpin::model::Preset::Corrected)).to_string(),
    };
    Ok(DefaultVehicle { name, vehicle })
}

/// The mission profile of `kingpin mission` and its evaluation (the rows of its table, the
/// life DEL and the rig hours), after the command's checks. `given` replaces the set of
/// --vehicle/--preset (the Python module's `Vehicle` object); it is checked by the stability
/// rule here.
pub fn mission_result(
    o: &MissionArgs,
    given: Option<DefaultVehicle>,
) -> Result<(Mission, MissionResult), String> {
    let (sn, td) = options(o)?;
    let default = match given {
        Some(d) => {
            d.vehicle.check_stable()?;
            d
        }
        None => default_vehicle(&o.model)?,
    };
    let m = Mission::load(&o.file)?;
    let r =
        evaluate(&m, &default, sn, &o.grid, td.as_ref()).map_err(|e| format!("{}: {e}", o.file.display()))?;
    Ok((m, r))
}

/// `kingpin mission`: per segment hours, DEL and damage share; the life DEL and the rig hours.
pub fn mission(o: &MissionArgs) -> Result<String, String> {
    let (m, r) = mission_result(o, None)?;
    if let Some(path) = &o.summary_csv {
        let row = summary_csv(&m, &r, o.time_domain);
        write_atomically(path, row.as_bytes()).map_err(|e| format!("--summary-csv: {e}"))?;
    }
    print_report(&m, &r, &o.sn.options());
    Ok(if o.csv {
        mission_csv(&r, o.time_domain)
    } else {
        mission_text(&r, o.time_domain)
    })
}

/// The one-row summary of --summary-csv: life_km, the life DEL and the rig (with the
/// time-domain columns when `time_domain`).
fn summary_csv(m: &Mission, r: &MissionResult, time_domain: bool) -> String {
    let opt = |x: Option<f64>| x.map_or(String::new(), csv_number);
    let rig_text = r.rig.map_or(",".to_string(), |(seg, hours)| {
        format!("{seg},{}", csv_number(hours))
    });
    let mut row = format!(
        "{SUMMARY_HEADER}{}\n{},{},{rig_text}",
        if time_domain {
            format!(",{TIME_DOMAIN_SUMMARY_COLUMNS}")
        } else {
            String::new()
        },
        csv_number(m.life_km),
        csv_number(r.del_life),
    );
    if let Some((del, rig)) = r.rainflow {
        row.push_str(&format!(",{},{}", csv_number(del), opt(rig)));
    }
    row.push('\n');
    row
}

/// The life DEL and the rig hours, on stderr.
fn print_report(m: &Mission, r: &MissionResult, sn: &SnOptions) {
    eprintln!(
        "kingpin mission: life {} km in {:.1} h: DEL_life = {:.1} N (Dirlik, k = {}, N_ref = {})",
        m.life_km,
        r.segments.iter().map(|s| s.hours).sum::<f64>(),
        r.del_life,
        sn.k,
        sn.n_ref
    );
    if let Some((del, _)) = r.rainflow {
        eprintln!(
            "kingpin mission: DEL_life = {del:.1} N by rainflow of the time-domain series ({:.1} s counted)",
            r.segments
                .iter()
                .filter_map(|s| s.rainflow.as_ref().map(|x| x.seconds))
                .sum::<f64>()
        );
    }
    match (r.rig, &m.rig) {
        (Some((seg, hours)), Some(rig)) => {
            eprintln!(
                "kingpin mission: the rig replays segment {seg} scaled by {}: {hours:.2} h give the life damage",
                rig.scale
            );
            if let Some((_, Some(h))) = r.rainflow {
                eprintln!("kingpin mission: by rainflow of the time-domain series: {h:.2} h");
            }
        }
        _ => eprintln!("kingpin mission: no [rig] table: no rig duration"),
    }
}

/// The CSV of the segments (with the time-domain columns when `time_domain`).
fn mission_csv(r: &MissionResult, time_domain: bool) -> String {
    let mut s = String::from(HEADER);
    if time_domain {
        s.push(',');
        s.push_str(TIME_DOMAIN_COLUMNS);
    }
    s.push('\n');
    for (i, g) in r.segments.iter().enumerate() {
        s.push_str(&format!(
            "{},{},{},{},{},{},{}",
            i + 1,
            csv_field(&g.label),
            csv_number(g.v),
            csv_field(&g.vehicle),
            csv_number(g.hours),
            csv_number(g.del_dirlik),
            csv_number(g.damage_share)
        ));
        if let Some(x) = &g.rainflow {
            s.push_str(&format!(
                ",{},{},{}",
                csv_number(x.del),
                csv_number(x.damage_share),
                csv_number(x.seconds)
            ));
        }
        s.push('\n');
    }
    s
}

/// The text table of the segments (with the rainflow columns when `time_domain`).
fn mission_text(r: &MissionResult, time_domain: bool) -> String {
    let w = label_width("road", r.segments.iter().map(|g| g.label.as_str()));
    let wv = label_width("vehicle   ", r.segments.iter().map(|g| g.vehicle.as_str()));
    let mut s = format!(
        "segment  {:<w$}  v [m/s]  {:<wv$}     hours  DEL_dirlik [N]  damage share",
        "road", "vehicle"
    );
    if time_domain {
        s.push_str("  DEL_rainflow [N]  share (rainflow)");
    }
    s.push('\n');
    for (i, g) in r.segments.iter().enumerate() {
        s.push_str(&format!(
            "{:>7}  {:<w$}  {:>7}  {:<wv$}  {:>8.1}  {:>14.1}  {:>12.4}",
            i + 1,
            g.label,
            g.v,
            g.vehicle,
            g.hours,
            g.del_dirlik,
            g.damage_share
        ));
        if let Some(x) = &g.rainflow {
            s.push_str(&format!("  {:>16.1}  {:>16.4}", x.del, x.damage_share));
        }
        s.push('\n');
    }
    s
}
