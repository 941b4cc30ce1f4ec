//! `kingpin analyze`: sigma_F and F_stat +- 3 sigma_F, eqs. (67)-(70), for every road x speed.
#![allow(non_snake_case)]

use crate::args::{parse_speeds, CsvArgs, GridArgs, ModelArgs, RoadArgs, Speeds};
use crate::messages::{spectral_error, warn};
use crate::numbers::label_width;
use crate::roads::{csv_field, NamedRoad};
use crate::vehicle::Vehicle;
use clap::Args;
use kingpin::model::Road;
use kingpin::road::RoadPsd;
use kingpin::spectral::{AnalysisRow, Spectral};

/// sigma_F and F_stat +- 3 sigma_F, eqs. (67)-(70), for every road x speed
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "CSV header: road,v,sigma_F,three_sigma_F,F_stat,F_max,F_min"
)]
pub struct AnalyzeArgs {
    #[command(flatten)]
    pub road: RoadArgs,
    /// Speeds in m/s, comma-separated
    #[arg(long, alias = "speed", value_name = "V,...", default_value = "5,10,15,20,25", value_parser = parse_speeds, allow_negative_numbers = true)]
    pub speeds: Speeds,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    #[command(flatten)]
    pub output: CsvArgs,
}

/// The --csv header of `kingpin analyze`.
pub const ANALYZE_HEADER: &str = "road,v,sigma_F,three_sigma_F,F_stat,F_max,F_min";

/// The numbers of a row of `kingpin analyze`, in the order of [`ANALYZE_HEADER`] after the road.
pub fn analyze_values(r: &AnalysisRow) -> [f64; 6] {
    [r.v, r.sigma_F, r.three_sigma_F(), r.F_stat, r.F_max(), r.F_min()]
}

/// The rows of `kingpin analyze` (the table of its --csv): one per road x speed, road-major,
/// each with its road's label. `vehicle` is the checked parameter set
/// ([`ModelArgs::params_for`]); `warning` receives each of the command's warnings.
pub fn analyze_rows(
    o: &AnalyzeArgs,
    vehicle: &Vehicle,
    warning: &mut dyn FnMut(String),
) -> Result<Vec<(String, AnalysisRow)>, String> {
    let speeds = &o.speeds;
    let spectral =
        Spectral::new(&vehicle.params, o.grid.spectral_options(vehicle)).map_err(spectral_error)?;
    let roads = o.road.roads(&vehicle.params.road)?;
    let rows: Vec<(String, AnalysisRow)> = analysis_rows(&spectral, &roads, speeds, &vehicle.params.road)?
        .into_iter()
        .enumerate()
        .map(|(i, r)| (roads[i / speeds.len()].label.clone(), r))
        .collect();
    for (label, r) in rows.iter().filter(|(_, r)| r.F_min() < 0.0) {
        warning(format!(
            "road {label} at {} m/s: F_min = F_stat - 3 sigma_F = {:.0} N < 0: the fifth wheel \
             would have to pull the kingpin down, which it cannot; the linear model's extreme is not valid there",
            r.v,
            r.F_min()
        ));
    }
    Ok(rows)
}

/// The rows of roads x speeds, road-major: formula roads in one pass over the grid
/// ([`Spectral::analyze`]), a tabulated one (a measured profile) road by road, its rows
/// carrying the vehicle's road `base`.
fn analysis_rows(
    spectral: &Spectral,
    roads: &[NamedRoad],
    speeds: &[f64],
    base: &Road,
) -> Result<Vec<AnalysisRow>, String> {
    let formula: Option<Vec<Road>> = roads
        .iter()
        .map(|r| match &r.psd {
            RoadPsd::Formula(road) => Some(*road),
            RoadPsd::Tabulated(_) => None,
        })
        .collect();
    if let Some(road_specs) = formula {
        return spectral.analyze(&road_specs, speeds).map_err(spectral_error);
    }
    let mut rows = Vec::new();
    for r in roads {
        for &v in speeds {
            rows.push(AnalysisRow {
                road: *base,
                v,
                sigma_F: spectral.sigma_F_psd(&r.psd, v).map_err(spectral_error)?,
                F_stat: spectral.model.statics.F_stat,
            });
        }
    }
    Ok(rows)
}

pub fn analyze(o: &AnalyzeArgs) -> Result<String, String> {
    let vehicle = o.model.params_for("analyze")?;
    let mut warnings = Vec::new();
    let rows = analyze_rows(o, &vehicle, &mut |w| warnings.push(w))?;
    let s = analyze_text(&rows, &o.output);
    for w in warnings {
        warn("analyze", &w);
    }
    Ok(s)
}

/// The text table or the CSV of `rows`.
fn analyze_text(rows: &[(String, AnalysisRow)], output: &CsvArgs) -> String {
    let csv = output.csv;
    let w = label_width("road", rows.iter().map(|(label, _)| label.as_str()));
    let mut s = String::new();
    if csv {
        s.push_str(ANALYZE_HEADER);
        s.push('\n');
    } else {
        s.push_str(&format!(
            "{:<w$}  v [m/s]  sigma_F [N]  3sigma_F [N]  F_stat [N]  F_max [N]  F_min [N]\n",
            "road"
        ));
    }
    for (label, r) in rows {
        let road = if csv { csv_field(label) } else { label.clone() };
        let [v, forces @ ..] = analyze_values(r);
        if output.full_precision {
            s.push_str(&format!("{road},{v:?}"));
            for x in forces {
                s.push_str(&format!(",{x:?}"));
            }
        } else if csv {
            s.push_str(&format!("{road},{v}"));
            for x in forces {
                s.push_str(&format!(",{x:.6}"));
            }
        } else {
            // The widths of the header's columns sigma_F .. F_min.
            s.push_str(&format!("{road:<w$}  {v:>7}"));
            for (x, width) in forces.into_iter().zip([11, 12, 10, 9, 9]) {
                s.push_str(&format!("  {x:>width$.1}"));
            }
        }
        s.push('\n');
    }
    s
}
